# The seed's two-link manipulator under PD control with gravity compensation (forward dynamics,
# RK4 with a 1 ms step): each joint gets
#   tau_i = kp (r_i - theta_i) + kd (r_i' - theta_i') + g_i(theta)
# where g(theta) = RNEA(theta, 0, 0) is the torque that holds the arm still against its weight
# (gravity -9.81 e2). The reference r(t) is the ghosted arm, scripted; its angles ref1, ref2 and
# their exact rates ref1_dot, ref2_dot are read by the force laws. The curved arrows are the
# torques the controller applies (sign and size), the straight ones the links' weights m_i g.
name: two_link_pd
title: Two-link arm, PD tracking with gravity compensation
description: Forward dynamics under tau = kp e + kd e' + g(theta) following a ghosted reference
parameters:
  a1: 1.0
  a2: 0.8
  m1: 2.0
  m2: 1.2
  kp: 60
  kd: 14
time: {start: 0, end: 10, fps: 30, figure: 0.2}
simulation: {integrator: rk4, step: 0.001}
frames:
  - name: F1
    label: "F_1"
    joint:
      type: revolute
      axis: z
      coordinate: theta1
      motion:
        simulate: -pi/2
        force: "kp*(ref1 - theta1) + kd*(ref1_dot - theta1_dot) + gravity(theta1)"
    inertia: {mass: m1, com: [a1/2, 0, 0], tensor: [0, m1*a1^2/12, m1*a1^2/12]}
  - name: F2
    label: "F_2"
    parent: F1
    position: [a1, 0, 0]
    joint:
      type: revolute
      axis: z
      coordinate: theta2
      motion:
        simulate: 0
        force: "kp*(ref2 - theta2) + kd*(ref2_dot - theta2_dot) + gravity(theta2)"
    inertia: {mass: m2, com: [a2/2, 0, 0], tensor: [0, m2*a2^2/12, m2*a2^2/12]}
  - name: R1
    joint: {type: revolute, axis: z, coordinate: ref1, motion: "-0.5 + 0.7*sin(0.9*t)"}
  - name: R2
    parent: R1
    position: [a1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: ref2, motion: "1.2 + 0.6*sin(1.4*t)"}
points:
  - {name: O, frame: I}
  - {name: Q, frame: F2, position: [a2, 0, 0]}
  - {name: Qr, frame: R2, position: [a2, 0, 0], label: "Q_ref"}
bodies:
  - {frame: R1, shape: link, to: [a1, 0, 0], width: 0.09, color: [0.29, 0.47, 0.76, 0.25]}
  - {frame: R2, shape: link, to: [a2, 0, 0], width: 0.07, color: [0.88, 0.54, 0.18, 0.25]}
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
  - {frame: F2, shape: link, to: [a2, 0, 0], width: 0.07, color: "#e08a2e"}
show:
  frames: [I]
  points: [O, Q]
  traces: [Q, Qr]
  torques: [theta1, theta2]
  gravity_forces: [F1, F2]
  torque_scale: 0.08
  force_scale: 0.02
