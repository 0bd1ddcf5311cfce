frames:
  - name: A
    parent: B
