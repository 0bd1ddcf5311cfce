name: k
frmes:
  - name: A
