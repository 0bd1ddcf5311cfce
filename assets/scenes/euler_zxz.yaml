# Euler angles z-x-z: frame B is turned about z by psi, about the new x' by theta, about the new
# z'' by phi, one rotation after the other; the intermediate frames B' and B'' are shown as
# faded, dashed ghosts in one colour, so the final frame B and the inertial I stand out.
name: euler_zxz
title: Euler angles z-x-z
description: R_IB = R_z(psi) R_x'(theta) R_z''(phi), the three rotations in turn
time: {start: 0, end: 3.5, fps: 30, figure: 3.5}
frames:
  - name: B
    label: "B"
    joint:
      type: spherical
      sequence: zxz
      coordinates: [psi, theta, phi]
      intermediate_frames: true
      motion:
        - {keyframes: [[0, 0], [1, 50 deg]]}
        - {keyframes: [[1.1, 0], [2.1, 40 deg]]}
        - {keyframes: [[2.2, 0], [3.2, 60 deg]]}
bodies:
  - {frame: B, shape: box, size: [0.9, 0.5, 0.12], color: [0.55, 0.70, 0.92, 1]}
show:
  frames: [I, "B'", "B''", B]
  frame_size: 0.8
  angular_velocity: [B]
  grid: true
  planar: false
  scale: {angular_velocity: 0.5}
camera: {projection: perspective, azimuth: -55, elevation: 22}
styles:
  frames: {"B'": {ghost: true}, "B''": {ghost: true}}
  ghost: {opacity: 0.55}
