# A crowded picture for label placement: a wheel rolling inside a ring with five rim points,
# each with its velocity, the wheel's ICR at the contact point with its construction lines, and
# both centrodes. Used by the label placement tests and the label ink census
# (bench/label_ink_census.cpp).
name: crowded_wheel_ring
title: Wheel in a ring, five rim points
parameters:
  R: 1.2
  r: 0.4
  w: 2*pi/3
time: {start: 0, end: 3, fps: 30, figure: 0.4}
frames:
  - name: W
    label: "W"
    joint: {type: rolling_on_circle, radius: r, circle_radius: R, side: inside, coordinate: phi, motion: "-w*t"}
points:
  - {name: C, frame: W, label: "C"}
  - {name: P1, frame: W, position: [r, 0, 0], label: "P_1"}
  - {name: P2, frame: W, position: [0.1236068, 0.3804226, 0], label: "P_2"}
  - {name: P3, frame: W, position: [-0.3236068, 0.2351141, 0], label: "P_3"}
  - {name: P4, frame: W, position: [-0.3236068, -0.2351141, 0], label: "P_4"}
  - {name: P5, frame: W, position: [0.1236068, -0.3804226, 0], label: "P_5"}
bodies:
  - {frame: I, shape: cylinder, radius: R + 0.07, length: 0.02, position: [0, 0, -0.08], color: [0.45, 0.47, 0.52]}
  - {frame: I, shape: cylinder, radius: R, length: 0.02, position: [0, 0, -0.05], color: [0.95, 0.95, 0.96]}
  - {frame: W, shape: cylinder, radius: r, length: 0.04, color: [0.80, 0.84, 0.90]}
show:
  frames: []
  points: [C, P1, P2, P3, P4, P5]
  velocity: [C, P1, P2, P3, P4, P5]
  icr: [W]
  centrodes: [W]
  traces: [P1]
  grid: false
  scale: {velocity: 0.22}
