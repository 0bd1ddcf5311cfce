# The four-bar linkage of four_bar.yaml left to itself under gravity: no coordinate is scripted.
# The crank angle theta2 is simulated from rest at 0.6 rad; theta3 and theta4 move with it
# under the loop constraint B + BC = D + DC, which enters the equations of motion with Lagrange
# multipliers (the KKT system of docs/dynamics.md, "Closed loops"). The state is projected back
# onto the constraint after every 1 ms RK4 step, so the loop stays closed to 1e-12 m; with no
# damping and no torque the energy stays constant. One degree of freedom: the mechanism rocks
# like a compound pendulum, the coupler point K tracing part of its coupler curve. The arrows at
# C are the loop's reactions from the Lagrange multipliers: F_43, the force of the rocker 4 on
# the coupler 3, and F_34 = -F_43 on the rocker.
name: four_bar_dynamics
title: Four-bar linkage under gravity (forward dynamics)
description: Closed loop under forward dynamics, constraint forces by Lagrange multipliers
parameters:
  a: 0.4   # crank AB
  b: 1.0   # coupler BC
  c: 0.8   # rocker DC
  d: 1.0   # ground AD
time: {start: 0, end: 8, fps: 30, figure: 0.55}
simulation: {integrator: rk4, step: 0.001}
frames:
  - name: crank
    label: "2"
    joint: {type: revolute, axis: z, coordinate: theta2, motion: {simulate: 0.6, rate: 0}}
  - name: coupler
    label: "3"
    parent: crank
    position: [a, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: -0.008}}
  - name: rocker
    label: "4"
    position: [d, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 1.369}}
loops:
  - name: coupler_rocker
    a: {frame: coupler, position: [b, 0, 0]}
    b: {frame: rocker, position: [c, 0, 0]}
    components: [x, y]
points:
  - {name: A, frame: I}
  - {name: B, frame: crank, position: [a, 0, 0]}
  - {name: C, frame: rocker, position: [c, 0, 0]}
  - {name: D, frame: I, position: [d, 0, 0]}
  - {name: K, frame: coupler, position: [0.5, 0.35, 0], label: "K"}
bodies:
  - {frame: crank, shape: link, to: [a, 0, 0], width: 0.07, mass: 0.5, color: "#d9534f"}
  - {frame: coupler, shape: link, to: [b, 0, 0], width: 0.06, mass: 1.0, color: "#4a78c2"}
  - {frame: coupler, shape: link, from: [0, 0, 0], to: [0.5, 0.35, 0], width: 0.04, mass: 0.3, color: "#4a78c2"}
  - {frame: coupler, shape: link, from: [b, 0, 0], to: [0.5, 0.35, 0], width: 0.04, mass: 0.3, color: "#4a78c2"}
  - {frame: rocker, shape: link, to: [c, 0, 0], width: 0.07, mass: 0.8, color: "#5cb85c"}
show:
  frames: []
  points: [A, B, C, D, K]
  velocity: [B, C, K]
  traces: [K]
  scale: {velocity: 0.12}
  constraint_reactions: true
  force_scale: 0.02
camera: {target: [0.45, 0.3, 0], half_height: 0.95}
