# The scene of the picture docs/annotations/joint_angle.png (docs/scene-format.md, "Annotations"), also
# a golden-image test (tests/golden/annotation_joint_angle.png).
name: annotation_joint_angle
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
annotations:
  - {type: angle, coordinate: theta1, radius: 0.35}
  - {type: angle, coordinate: theta2, radius: 0.3, label: "theta_2"}
