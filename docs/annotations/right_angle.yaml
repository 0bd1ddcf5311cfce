# The scene of the picture docs/annotations/right_angle.png (docs/scene-format.md, "Annotations"), also
# a golden-image test (tests/golden/annotation_right_angle.png).
name: annotation_right_angle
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
show: {frames: [], points: [O, P, Q], velocity: [P], scale: {velocity: 0.5}, grid: false}
annotations:
  - {type: right_angle, from: v(P), to: [P, O]}
  - {type: right_angle, from: F1.x, to: F1.y, at: O, size: 0.12}
