# expect: 1:1
# no document at all
# nothing but comments
