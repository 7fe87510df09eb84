# machine:
#   name: none
