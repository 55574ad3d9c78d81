# Every scenario of the catalog given on the command line (the symlink-loop test's catalog).
name: all-of-catalog
scenarios: all
controllers: [dob]
