# Frame styles (docs/scene-format.md, "Styles"): A in the default x/y/z colours, B as a
# one-colour triad, C as a ghost (faded, dashed, one colour).
name: style_frames
time: {start: 0, end: 1, figure: 0}
frames:
  - {name: A, joint: {type: revolute, axis: z, coordinate: qa, motion: "0.3"}}
  - {name: B, position: [1.3, 0, 0], joint: {type: revolute, axis: z, coordinate: qb, motion: "0.3"}}
  - {name: C, position: [2.6, 0, 0], joint: {type: revolute, axis: z, coordinate: qc, motion: "0.3"}}
show:
  frames: [A, B, C]
  frame_size: 0.7
  grid: false
styles:
  frames: {B: {triad: single, color: teal}, C: {ghost: true}}
