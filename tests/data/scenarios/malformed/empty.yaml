# expect: 1:1 
# why: an empty document is not a scenario
