# A crowded picture for label placement: a three-link arm with the velocity sum drawn link by
# link (v_Q = v_P + omega x r_PQ, v_E = v_Q + omega x r_QE, head to tail), every frame's triad,
# the joint angles and the wrist's trace. Used by the label placement tests and the label ink
# census (bench/label_ink_census.cpp).
name: crowded_three_link
title: Three-link arm, velocity sum link by link
parameters:
  a1: 1.0
  a2: 0.8
  a3: 0.55
time: {start: 0, end: 4, fps: 30, figure: 1.3}
frames:
  - name: F1
    label: "F_1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "pi/8 + 0.5*sin(0.9*t)"}
  - name: F2
    label: "F_2"
    parent: F1
    position: [a1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "pi/4 + 0.6*sin(1.2*t)"}
  - name: F3
    label: "F_3"
    parent: F2
    position: [a2, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: "-pi/4 + 0.5*sin(1.6*t)"}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0], label: "P"}
  - {name: Q, frame: F2, position: [a2, 0, 0], label: "Q"}
  - {name: E, frame: F3, position: [a3, 0, 0], label: "E"}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
  - {frame: F2, shape: link, to: [a2, 0, 0], width: 0.075, color: "#6c8cbf"}
  - {frame: F3, shape: link, to: [a3, 0, 0], width: 0.06, color: "#8796aa"}
show:
  frames: [I, F1, F2, F3]
  frame_size: 0.25
  points: [O, P, Q, E]
  velocity: [P, Q, E]
  velocity_sum: [{point: Q, base: P, frame: F2}, {point: E, base: Q, frame: F3}]
  traces: [Q]
  scale: {velocity: 0.55}
annotations:
  - {type: pin, at: O}
  - {type: angle, coordinate: theta1}
  - {type: angle, coordinate: theta2}
