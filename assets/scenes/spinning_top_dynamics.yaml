# The spinning top of spinning_top.yaml, now heavy and left to itself: the three z-x-z Euler
# angles (precession psi, nutation theta, spin phi) are not scripted but follow the equations
# of motion under gravity (forward dynamics, RK4 at 0.5 ms). A solid cone of mass m, radius r
# and height h on its tip: centre of mass at l = 3h/4 on its axis, I3 = 3/10 m r^2 about the
# axis, 3/20 m r^2 + 3/80 m h^2 across it at the centre of mass. Released tilted by theta0 with
# spin only (no precession rate), it falls a little, precesses and nods: the symmetry axis S
# traces the cusps of the nutation. Set wp0 to the slow steady-precession rate
#   wp0 = (I3 w3 - sqrt(I3^2 w3^2 - 4 I1 m g l cos theta0)) / (2 I1 cos theta0)
# (I1 = I1c + m l^2 about the tip, w3 = ws0 + wp0 cos theta0 the spin) and it precesses steadily
# without nodding. The energy and the angular momenta about the vertical and about the symmetry
# axis stay constant (docs/dynamics.md, "Spinning top").
name: spinning_top_dynamics
title: Heavy spinning top (forward dynamics)
description: Precession and nutation of a heavy symmetric top from its equations of motion
parameters:
  m: 1.0
  r: 0.4
  h: 0.9
  theta0: 30 deg
  ws0: 120     # spin rate phi' at the start (rad/s)
  wp0: 0       # precession rate psi' at the start (rad/s)
time: {start: 0, end: 8, fps: 30, figure: 8}
simulation: {integrator: rk4, step: 0.0005}
frames:
  - name: top
    label: "B"
    joint:
      type: spherical
      sequence: zxz
      coordinates: [psi, theta, phi]
      intermediate_frames: true
      motion:
        - {simulate: 0, rate: wp0}
        - {simulate: theta0, rate: 0}
        - {simulate: 0, rate: ws0}
    inertia:
      mass: m
      com: [0, 0, 3*h/4]
      tensor: [3/20*m*r^2 + 3/80*m*h^2, 3/20*m*r^2 + 3/80*m*h^2, 3/10*m*r^2]
points:
  - {name: O, frame: I}
  - {name: S, frame: top, position: [0, 0, h], label: "S"}
  - {name: E, frame: top, position: [r, 0, h], label: "E"}
bodies:
  - {frame: top, shape: cone, radius: r, length: h, position: [0, 0, h], rotation: {axis: x, angle: 180 deg}, color: [0.85, 0.45, 0.35, 1]}
  - {frame: top, shape: cylinder, radius: r, length: 0.08, position: [0, 0, h], color: [0.85, 0.45, 0.35, 1]}
  - {frame: top, shape: cylinder, radius: 0.03, length: 0.4, position: [0, 0, h + 0.15], color: grey}
show:
  frames: [I]
  frame_size: 0.6
  points: [S]
  angular_velocity: ["top'"]
  traces: [S]
  grid: true
  planar: false
  scale: {angular_velocity: 0.15}
camera: {projection: perspective, eye: [1.6, -2.6, 1.5], target: [0, 0, 0.45], fov: 35}
