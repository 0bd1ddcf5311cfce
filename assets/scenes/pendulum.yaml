# A pendulum swinging by itself: the angle is not scripted but follows the equation of motion
# I_O theta'' = -m g l cos(theta) from its initial value and rate (forward dynamics, RK4 with a
# 1 ms step). A uniform rod of mass m_rod and length l carries a bob of mass m_bob at its end;
# theta is measured from e1, so the pendulum hangs at theta = -90 deg; it starts at -40 deg.
name: pendulum
title: Pendulum (forward dynamics)
description: A pendulum released at 50 degrees from the vertical swings under gravity alone
parameters:
  l: 1.0
  m_rod: 0.3
  m_bob: 1.0
  r_bob: 0.08
time: {start: 0, end: 6, fps: 30, figure: 0.4}
simulation: {integrator: rk4, step: 0.001}
frames:
  - name: P
    label: "P"
    joint:
      type: revolute
      axis: z
      coordinate: theta
      motion: {simulate: -40 deg, rate: 0}
points:
  - {name: O, frame: I}
  - {name: B, frame: P, position: [l, 0, 0]}
bodies:
  - {frame: P, shape: link, to: [l, 0, 0], width: 0.04, mass: m_rod, color: "#8796aa"}
  - {frame: P, shape: sphere, radius: r_bob, position: [l, 0, 0], mass: m_bob, color: "#4a78c2"}
show:
  frames: [I]
  points: [O, B]
  velocity: [B]
  acceleration: [B]
  traces: [B]
  scale: {velocity: 0.25, acceleration: 0.05}
