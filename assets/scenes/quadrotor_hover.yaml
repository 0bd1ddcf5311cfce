# A quadrotor under its rigid-body Newton-Euler dynamics (docs/dynamics.md, "Quadrotor"): a
# body of 0.5 kg with four rotors pushing along z_B, held at (0, 0, 1) by the position and
# attitude controller written below as expressions of its state. At hover each rotor carries
# m g / 4; the thrust arrows f_1 ... f_4 are equal and the body stays put.
name: quadrotor_hover
title: "Quadrotor hovering (Newton-Euler dynamics)"
description: "Rigid-body quadrotor held at hover by its controller: thrusts sum to m g"
parameters:
  arm: 0.3
  spin: 30
  kp: 4      # position loop: natural frequency 2 rad/s, critically damped (wn^2, 2 zeta wn)
  kd: 4
  kR: 144    # attitude loop: 12 rad/s
  kw: 24
time: {start: 0, end: 4, fps: 30, figure: 2}
simulation: {step: 0.001}
frames:
  - name: body
    label: "B"
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
  - {name: rotor1, label: "R_1", parent: body, position: [arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor2, label: "R_2", parent: body, position: [0, arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
  - {name: rotor3, label: "R_3", parent: body, position: [-arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor4, label: "R_4", parent: body, position: [0, -arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
quadrotors:
  - frame: body
    mass: 0.5
    inertia: [2.3e-3, 2.3e-3, 4.0e-3]
    arm: arm
    drag: 0.02
    start: {position: [0, 0, 1]}
    let:
      # The desired force F = m (-k_p e_r - k_d e_v - I_g) on C, PD on the position error ...
      Fx: "mass*(-kp*x - kd*x_dot)"
      Fy: "mass*(-kp*y - kd*y_dot)"
      Fz: "mass*(gravity - kp*(z - 1) - kd*z_dot)"
      # ... asks for z_B along F: the desired z-y-x angles at yaw 0, z_d = F / |F|
      pitch_d: "atan2(Fx, Fz)"
      roll_d: "atan2(-Fy, sqrt(Fx^2 + Fz^2))"
    # u1 = F . z_B
    thrust: "Fx*R13 + Fy*R23 + Fz*R33"
    # u2 = I_C (-k_R e_R - k_w e_w) + B_omega x I_C B_omega, e_R the attitude error on SO(3)
    torque:
      - "Ixx*(-kR*attitude_error(x, 0, pitch_d, roll_d) - kw*(omega_x)) + (Izz - Iyy)*omega_y*omega_z"
      - "Iyy*(-kR*attitude_error(y, 0, pitch_d, roll_d) - kw*omega_y) + (Ixx - Izz)*omega_z*omega_x"
      - "Izz*(-kR*attitude_error(z, 0, pitch_d, roll_d) - kw*omega_z) + (Iyy - Ixx)*omega_x*omega_y"
points:
  - {name: C, frame: body, label: "C"}
bodies:
  - {frame: body, shape: box, size: [0.16, 0.16, 0.06], color: [0.3, 0.32, 0.36, 1]}
  - {frame: body, shape: link, from: [-0.3, 0, 0], to: [0.3, 0, 0], width: 0.03, color: [0.3, 0.32, 0.36, 1]}
  - {frame: body, shape: link, from: [0, -0.3, 0], to: [0, 0.3, 0], width: 0.03, color: [0.3, 0.32, 0.36, 1]}
  - {frame: rotor1, shape: box, size: [0.26, 0.03, 0.01], color: [0.85, 0.3, 0.25, 1]}
  - {frame: rotor2, shape: box, size: [0.26, 0.03, 0.01], color: [0.25, 0.5, 0.85, 1]}
  - {frame: rotor3, shape: box, size: [0.26, 0.03, 0.01], color: [0.85, 0.3, 0.25, 1]}
  - {frame: rotor4, shape: box, size: [0.26, 0.03, 0.01], color: [0.25, 0.5, 0.85, 1]}
show:
  frames: [I, body]
  frame_size: 0.3
  points: [C]
  velocity: [C]
  traces: [C]
  grid: true
  planar: false
  scale: {velocity: 0.35}
camera: {projection: perspective, azimuth: -60, elevation: 30, fov: 35, focus: body}
