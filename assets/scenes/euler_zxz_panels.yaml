# Euler angles z-x-z as a sequence of panels, I -> B' -> B'' -> B: each panel shows the frame
# after one more rotation, with the frame before it faded and the angle just applied as an arc
# from the previous axis to the new one; the arrows between the panels name the rotation. `kinviz figure` draws the panels; `kinviz render` the animation.
name: euler_zxz_panels
title: Euler angles z-x-z, one rotation per panel
description: R_IB = R_z(psi) R_x'(theta) R_z''(phi), each rotation in its own panel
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
# The textbook view: x towards the viewer on the left, y to the right, z up; the plate
# translucent so that no axis or arc hides behind it.
camera: {projection: perspective, azimuth: 40, elevation: 25}
styles: {bodies: {B: {opacity: 0.6}}}
panels:
  title: "z-x-z Euler angles: R_IB = R_z(psi) R_x'(theta) R_z''(phi)"
  hide: [angular_velocity]
  list:
    - {time: 0, frames: [I], caption: "I"}
    - time: 1.05
      frames: ["B'"]
      ghost: [I]
      arrow: "R_z(psi)"
      caption: "B' after psi = 50° about z"
      annotations: [{type: angle, from: I.x, to: "B'.x", label: psi, arrow: true, radius: 0.5}]
    - time: 2.15
      frames: ["B''"]
      ghost: ["B'"]
      arrow: "R_x'(theta)"
      caption: "B'' after theta = 40° about x'"
      annotations:
        - {type: angle, from: "B'.z", to: "B''.z", label: theta, arrow: true, radius: 0.5}
    - time: 3.5
      frames: [B]
      ghost: ["B''"]
      arrow: "R_z''(phi)"
      caption: "B after phi = 60° about z''"
      annotations: [{type: angle, from: "B''.x", to: B.x, label: phi, arrow: true, radius: 0.5}]
