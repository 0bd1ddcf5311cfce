time: {start: 0, end: 2, fps: 10}
frames:
  - name: B
    joint: {type: prismatic, axis: x, coordinate: q, motion: {keyframes: [[0, 0], [1, sinh(0.7/deg)], [2, 0]], interpolation: quintic}}
