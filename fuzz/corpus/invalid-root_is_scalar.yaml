# expect: 3:1
# the top level is a plain scalar
just some words
