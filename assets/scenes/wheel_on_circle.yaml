# A wheel of radius r rolling without slipping on the outside of a fixed circle of radius
# R = 2 r: the ICR is the contact point K, the centre C goes round at R + r, and a rim point
# traces an epicycloid with two cusps (a nephroid). The wheel turns anticlockwise (phi' > 0), and so does
# its centre, at psi' = r / (R + r) phi'.
name: wheel_on_circle
title: Wheel rolling on a circle, ICR and epicycloid
description: Rolling outside a circle - the ICR is the contact point; a rim point traces an epicycloid
parameters:
  R: 0.8
  r: 0.4
  w: pi
time: {start: 0, end: 6, fps: 30, figure: 1.5}
frames:
  - name: W
    label: "W"
    joint: {type: rolling_on_circle, radius: r, circle_radius: R, side: outside, coordinate: phi, motion: "w*t"}
points:
  - {name: O, frame: I, label: "O"}
  - {name: C, frame: W, label: "C"}
  - {name: P, frame: W, position: [-r, 0, 0], label: "P"}
  - {name: Q, frame: W, position: [0, r, 0], label: "Q"}
bodies:
  - {frame: I, shape: cylinder, radius: R, length: 0.02, position: [0, 0, -0.05], color: [0.80, 0.81, 0.84]}
  - {frame: W, shape: cylinder, radius: r, length: 0.04, color: [0.80, 0.84, 0.90]}
  - {frame: W, shape: link, to: [-r, 0, 0], width: 0.02, position: [0, 0, 0.03], color: grey}
  - {frame: W, shape: link, to: [0, r, 0], width: 0.02, position: [0, 0, 0.03], color: grey}
show:
  frames: []
  points: [O, C, P, Q]
  velocity: [C, P, Q]
  icr: [W]
  centrodes: [W]
  traces: [P]
  grid: false
  scale: {velocity: 0.2}
