# Tait-Bryan (Cardan) angles z-y-x: yaw psi about z, pitch theta about the new y', roll phi about
# the new x''. At theta = +-90 deg the first and third axes line up (gimbal lock).
name: tait_bryan_zyx
title: Tait-Bryan angles z-y-x (yaw, pitch, roll)
description: R_IB = R_z(psi) R_y'(theta) R_x''(phi), the three rotations in turn
time: {start: 0, end: 3.5, fps: 30, figure: 3.5}
frames:
  - name: B
    label: "B"
    joint:
      type: spherical
      sequence: zyx
      coordinates: [psi, theta, phi]
      intermediate_frames: true
      motion:
        - {keyframes: [[0, 0], [1, 45 deg]]}
        - {keyframes: [[1.1, 0], [2.1, -30 deg]]}
        - {keyframes: [[2.2, 0], [3.2, 40 deg]]}
bodies:
  - {frame: B, shape: box, size: [1.0, 0.35, 0.12], color: [0.92, 0.62, 0.35, 1]}
  - {frame: B, shape: box, size: [0.25, 1.1, 0.04], position: [0.05, 0, 0], color: [0.92, 0.62, 0.35, 1]}
show:
  frames: [I, "B'", "B''", B]
  frame_size: 0.8
  angular_velocity: [B]
  grid: true
  planar: false
  scale: {angular_velocity: 0.5}
camera: {projection: perspective, azimuth: -100, elevation: 22}
