# The scene of the picture docs/annotations/title_caption.png (docs/scene-format.md, "Annotations"), also
# a golden-image test (tests/golden/annotation_title_caption.png).
name: annotation_title_caption
parameters: {a1: 1.0, a2: 0.7}
time: {start: 0, end: 2, figure: 0.5}
frames:
  - {name: F1, label: "F_1", joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.5 + 0.3*t"}}
  - {name: F2, label: "F_2", parent: F1, position: [a1, 0, 0], joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.9 - 0.2*t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
  - {name: Q, frame: F2, position: [a2, 0, 0]}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.07, color: "#4a78c2"}
  - {frame: F2, shape: link, to: [a2, 0, 0], width: 0.06, color: "#8796aa"}
show: {frames: [I], points: [O, P, Q], grid: false}
camera: {margin: 0.2}
annotations:
  - {type: title, text: "Two-link arm"}
  - {type: caption, text: 'Fig. 1: the arm at t = 0.5 "s"'}
