frames:
  - name: A
  - name: A
