time: {start: 0, end: 2, fps: 10}
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: {keyframes: [[0, 0], [1, 1e16], [2, 0]], interpolation: quintic}}
