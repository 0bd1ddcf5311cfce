# A frame at 1e15: the ground grid's step (0.1) is below a double's spacing there (0.125), and
# adding it never reached the grid's end (a figure took all memory).
time: {start: 0, end: 1, fps: 15}
frames:
  - name: F1
    position: [-1e15, 1e15, 0]
show:
  frames: [F1]
