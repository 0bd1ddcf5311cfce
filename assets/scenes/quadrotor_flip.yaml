# A flip: during [1, 1.5] s the desired attitude turns once more about x_B, by the quintic
# profile `turn` whose exact rate and acceleration (dot, ddot) are fed forward, the collective
# thrust held at 70 % of the weight or more; the attitude is integrated as a unit quaternion and
# its error measured on SO(3), so the upside-down pose is no singularity (the z-y-x angles shown
# jump at roll = 180 deg, the pose does not). Each rotor gives at most 2.5 N (about twice its
# share of the weight): the thrusts drawn are the capped ones. Then the position loop brings
# the quadrotor back to (0, 0, 1.5). The controller is written below.
name: quadrotor_flip
title: "Quadrotor flip"
description: "A full roll of the Newton-Euler quadrotor: attitude tracking through 360 degrees"
parameters:
  arm: 0.3
  spin: 30
  kp: 4      # position loop: natural frequency 2 rad/s, critically damped (wn^2, 2 zeta wn)
  kd: 4
  kR: 196    # attitude loop: 14 rad/s
  kw: 28
time: {start: 0, end: 5, fps: 30, figure: 1.3}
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
    max_thrust: 2.5
    start: {position: [0, 0, 1.5]}
    let:
      # The flip: one turn about x_B during [1, 1.5] s, s the smooth-step time.
      s: "clamp((t - 1)/0.5, 0, 1)"
      turn: "2*pi*s^3*(10 - 15*s + 6*s^2)"
      # The desired force F = m (-k_p e_r - k_d e_v - I_g) on C, PD on the position error ...
      Fx: "mass*(-kp*x - kd*x_dot)"
      Fy: "mass*(-kp*y - kd*y_dot)"
      Fz: "mass*(gravity - kp*(z - 1.5) - kd*z_dot)"
      # ... asks for z_B along F: the desired z-y-x angles at yaw 0, z_d = F / |F|
      pitch_d: "atan2(Fx, Fz)"
      roll_d: "atan2(-Fy, sqrt(Fx^2 + Fz^2))"
    # u1 = F . z_B, at least 0.7 m g during the flip
    thrust: "max(Fx*R13 + Fy*R23 + Fz*R33, 0.7*mass*gravity*sign(s*(1 - s)))"
    # u2 = I_C (-k_R e_R - k_w e_w) + B_omega x I_C B_omega, e_R the attitude error on SO(3)
    torque:
      - "Ixx*(-kR*attitude_error(x, 0, pitch_d, roll_d + turn) - kw*(omega_x - dot(turn)) + ddot(turn)) + (Izz - Iyy)*omega_y*omega_z"
      - "Iyy*(-kR*attitude_error(y, 0, pitch_d, roll_d + turn) - kw*omega_y) + (Ixx - Izz)*omega_z*omega_x"
      - "Izz*(-kR*attitude_error(z, 0, pitch_d, roll_d + turn) - kw*omega_z) + (Iyy - Ixx)*omega_x*omega_y"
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
