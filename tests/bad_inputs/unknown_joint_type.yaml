frames:
  - name: A
    joint: {type: revolut}
