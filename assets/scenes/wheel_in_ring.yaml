# A wheel of radius r rolling without slipping inside a fixed ring of radius R = 3 r: its ICR is
# the contact point K on the ring, the centre C goes round at R - r, and a rim point traces a
# hypocycloid with three cusps (a deltoid). The fixed centrode is the ring, the moving one the
# wheel's rim. The wheel turns clockwise (phi' < 0), so its centre goes anticlockwise.
name: wheel_in_ring
title: Wheel rolling inside a ring, ICR and hypocycloid
description: Rolling inside a circle - the ICR is the contact point; a rim point traces a deltoid
parameters:
  R: 1.2
  r: 0.4
  w: 2*pi/3
time: {start: 0, end: 6, fps: 30, figure: 1.0}
frames:
  - name: W
    label: "W"
    joint: {type: rolling_on_circle, radius: r, circle_radius: R, side: inside, coordinate: phi, motion: "-w*t"}
points:
  - {name: O, frame: I, label: "O"}
  - {name: C, frame: W, label: "C"}
  - {name: P, frame: W, position: [r, 0, 0], label: "P"}
  - {name: Q, frame: W, position: [0, r, 0], label: "Q"}
bodies:
  - {frame: I, shape: cylinder, radius: R + 0.07, length: 0.02, position: [0, 0, -0.08], color: [0.45, 0.47, 0.52]}
  - {frame: I, shape: cylinder, radius: R, length: 0.02, position: [0, 0, -0.05], color: [0.95, 0.95, 0.96]}
  - {frame: W, shape: cylinder, radius: r, length: 0.04, color: [0.80, 0.84, 0.90]}
  - {frame: W, shape: link, to: [r, 0, 0], width: 0.025, position: [0, 0, 0.03], color: grey}
  - {frame: W, shape: link, to: [0, r, 0], width: 0.025, position: [0, 0, 0.03], color: grey}
show:
  frames: []
  points: [O, C, P, Q]
  velocity: [C, P, Q]
  icr: [W]
  centrodes: [W]
  traces: [P]
  grid: false
  scale: {velocity: 0.22}
