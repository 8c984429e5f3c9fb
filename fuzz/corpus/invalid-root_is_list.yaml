# expect: 3:1
# the top level is a list
- format: triflock/1
- arena: {}
