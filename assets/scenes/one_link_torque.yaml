# Inverse dynamics of the seed's one-link manipulator: the link is scripted to swing,
# theta1(t) = -pi/2 + 1.1 sin(1.6 t + 0.6) (not simulated), and the curved arrow is the joint torque
# the motion needs, tau_1 = (I_C + m1 (a1/2)^2) theta1'' + m1 g (a1/2) cos(theta1), from the
# recursive Newton-Euler algorithm at each instant: it grows where the link must be accelerated
# or held out sideways against its weight m_1 g, and turns its sign as the swing does.
name: one_link_torque
title: One-link manipulator, the torque a scripted swing needs
description: Inverse dynamics - tau_1 = I_O theta1'' + m1 g l cos(theta1) drawn as it changes
parameters:
  a1: 1.0
  m1: 1.5
time: {start: 0, end: 4, fps: 30, figure: 0.55}
frames:
  - name: F1
    label: "F_1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "-pi/2 + 1.1*sin(1.6*t + 0.6)"}
    inertia: {mass: m1, com: [a1/2, 0, 0], tensor: [0, m1*a1^2/12, m1*a1^2/12]}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
show:
  frames: [I]
  points: [O, P]
  traces: [P]
  torques: [theta1]
  gravity_forces: [F1]
  centre_of_mass: true
  torque_scale: 0.25
  force_scale: 0.03
camera: {margin: 0.22}
