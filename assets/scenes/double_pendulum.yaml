# Two double pendulums released from almost the same state (the second link's angles differ by
# 0.001 rad), unforced and undamped, driven by forward dynamics (RK4, 1 ms). For a few seconds the
# ghosted one follows the other exactly; then they part: the motion is chaotic. Each link is a
# uniform bar of mass m and length a; theta is measured from e1 (hanging: -pi/2).
name: double_pendulum
title: Double pendulum (forward dynamics, chaos)
description: Two double pendulums from initial angles 0.001 rad apart part after a few seconds
parameters:
  a: 1.0
  m: 1.0
time: {start: 0, end: 12, fps: 30, figure: 6}
simulation: {integrator: rk4, step: 0.001}
frames:
  - name: A1
    label: "1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: {simulate: pi/2 + 0.8}}
  - name: A2
    label: "2"
    parent: A1
    position: [a, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: {simulate: 0.6}}
  - name: B1
    joint: {type: revolute, axis: z, coordinate: ghost1, motion: {simulate: pi/2 + 0.8}}
  - name: B2
    parent: B1
    position: [a, 0, 0]
    joint: {type: revolute, axis: z, coordinate: ghost2, motion: {simulate: 0.601}}
points:
  - {name: O, frame: I}
  - {name: Q, frame: A2, position: [a, 0, 0]}
  - {name: G, frame: B2, position: [a, 0, 0], label: "Q'"}
bodies:
  - {frame: A1, shape: link, to: [a, 0, 0], width: 0.07, mass: m, color: "#4a78c2"}
  - {frame: A2, shape: link, to: [a, 0, 0], width: 0.07, mass: m, color: "#8796aa"}
  - {frame: B1, shape: link, to: [a, 0, 0], width: 0.07, mass: m, color: [0.29, 0.47, 0.76, 0.3]}
  - {frame: B2, shape: link, to: [a, 0, 0], width: 0.07, mass: m, color: [0.53, 0.59, 0.67, 0.3]}
show:
  frames: [I]
  points: [O, Q, G]
  traces: [Q, G]
# The last second and a half of each path, fading out: the two tails part and the chaos reads
# (the whole 12 s of both would be a tangle).
styles:
  traces:
    Q: {tail: 1.5, width: 2.6}
    G: {tail: 1.5, width: 2.6, opacity: 0.45}
