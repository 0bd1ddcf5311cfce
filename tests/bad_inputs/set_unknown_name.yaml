parameters:
  a1: 1
frames:
  - name: A
    position: [a1, 0, 0]
