# expect: 3:28 
# why: yaml-cpp starts a new document after a complete flow root; a stray comma there is content after the document, not a second document (issue 11)
{name: bad, duration_s: 10},
