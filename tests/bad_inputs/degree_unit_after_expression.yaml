# A unit converts the number before it: an offset of a sum in degrees is written (EXPR)*deg.
frames:
  - name: A
    joint: {type: revolute, coordinate: q, motion: "(45 + 15) deg + 0.4*sin(t)"}
