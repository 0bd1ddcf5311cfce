# A spinning top: precession psi about I's z, constant nutation theta about x', fast spin phi
# about the top's own axis z''. Its angular velocity composes:
# I_omega_IB = psi_dot e_z + phi_dot e_z''  (I_omega_IC = I_omega_IB + I_omega_BC).
name: spinning_top
title: Spinning top - composition of angular velocities
description: Precession plus spin, omega = psi_dot e_z + phi_dot e_z''
parameters:
  wp: 0.8
  ws: 6.0
  tilt: 25 deg
time: {start: 0, end: 7.85, fps: 30, figure: 1.0}
frames:
  - name: top
    label: "B"
    joint:
      type: spherical
      sequence: zxz
      coordinates: [psi, theta, phi]
      intermediate_frames: true
      motion: ["wp*t", "tilt", "ws*t"]
points:
  - {name: O, frame: I}
  - {name: S, frame: top, position: [0, 0, 0.9], label: "S"}
  - {name: E, frame: top, position: [0.35, 0, 0.75], label: "E"}
bodies:
  - {frame: top, shape: cone, radius: 0.4, length: 0.9, position: [0, 0, 0.9], rotation: {axis: x, angle: 180 deg}, color: [0.85, 0.45, 0.35, 1]}
  - {frame: top, shape: cylinder, radius: 0.4, length: 0.08, position: [0, 0, 0.9], color: [0.85, 0.45, 0.35, 1]}
  - {frame: top, shape: cylinder, radius: 0.03, length: 0.4, position: [0, 0, 1.05], color: grey}
show:
  frames: [I]
  frame_size: 0.6
  points: [S, E]
  angular_velocity: [top, "top''"]
  velocity: [E]
  traces: [S]
  grid: true
  planar: false
  scale: {angular_velocity: 0.15, velocity: 0.3}
camera: {projection: perspective, azimuth: -60, elevation: 20}
