frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: {keyframes: [[0, 0], [1, 1.7e308], [2, -1.7e308]], interpolation: quintic}}
