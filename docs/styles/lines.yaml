# Styles of points, vectors and traces (docs/scene-format.md, "Styles"): a wide dashed
# position vector, a coloured point, a dashed coloured trace.
name: style_lines
time: {start: 0, end: 2, figure: 2}
frames:
  - {name: A, joint: {type: revolute, axis: z, coordinate: q, motion: "0.2 + 0.6*t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: A, position: [1, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
show:
  points: [P]
  traces: [P]
  grid: false
styles:
  points: {P: {color: purple, width: 12}}
  vectors: {r_OP: {width: 3.5, dash: [10, 5]}}
  traces: {P: {color: teal, width: 3, dash: [6, 3], opacity: 0.8}}
