# A crowded picture for label placement: a labelled stroboscope of a two-link arm, five instants
# each with its time, the elbow and tip points with their velocities at the last instant and the
# tip's path. Used by the label placement tests and the label ink census
# (bench/label_ink_census.cpp).
name: crowded_strobe
title: Two-link arm, stroboscope
parameters:
  a1: 1.0
  a2: 0.8
time: {start: 0, end: 2, fps: 30, figure: [0, 0.5, 1.0, 1.5, 2.0]}
frames:
  - name: F1
    label: "F_1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.2 + 0.7*t"}
  - name: F2
    label: "F_2"
    parent: F1
    position: [a1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.3 + 0.5*t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0], label: "P"}
  - {name: E, frame: F2, position: [a2, 0, 0], label: "E"}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
  - {frame: F2, shape: link, to: [a2, 0, 0], width: 0.075, color: "#6c8cbf"}
show:
  frames: [I]
  frame_size: 0.3
  points: [O, P, E]
  velocity: [P, E]
  traces: [E]
  grid: false
  scale: {velocity: 0.3}
styles:
  ghost: {times: true}
