# expect: 3:1 
# why: a stray comma made yaml-cpp yield empty documents forever: the reader hung (fuzzer, issue 11)
, name: bad
duration_s: 10
