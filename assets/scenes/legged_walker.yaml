# A planar compass-gait walker: the hip vaults over the stance foot, which is the stance leg's
# instantaneous centre of rotation (its velocity is zero); each step the feet switch. Step
# k = floor(t/T), phase tau = mod(t, T)/T, stance angle alpha = beta (2 tau - 1), step length
# s = 2 L sin(beta). The swing leg shortens a little to clear the ground.
name: legged_walker
title: Legged walker - the stance foot is the pivot
description: Hip vaults over the stance foot (its ICR); feet switch every step
parameters:
  L: 1.0
  beta: 0.35
  T: 0.8
  s: 2*L*sin(beta)
  lift: 0.08
time: {start: 0, end: 4.8, fps: 30, figure: 1.5}
frames:
  - name: hip
    label: "H"
    joint:
      type: planar
      coordinates: [hip_x, hip_y, hip_theta]
      motion:
        - "floor(t/T)*s + L*sin(beta*(2*mod(t, T)/T - 1))"
        - "L*cos(beta*(2*mod(t, T)/T - 1))"
        - "0"
  - name: legA
    label: "A"
    parent: hip
    joint: {type: revolute, axis: z, coordinate: qA, motion: "-(1 - 2*mod(floor(t/T), 2))*beta*(2*mod(t, T)/T - 1)"}
  - name: shinA
    label: "A"
    parent: legA
    joint: {type: prismatic, axis: y, coordinate: liftA, motion: "lift*sin(pi*mod(t, T)/T)*mod(floor(t/T), 2)"}
  - name: legB
    label: "B"
    parent: hip
    joint: {type: revolute, axis: z, coordinate: qB, motion: "(1 - 2*mod(floor(t/T), 2))*beta*(2*mod(t, T)/T - 1)"}
  - name: shinB
    label: "B"
    parent: legB
    joint: {type: prismatic, axis: y, coordinate: liftB, motion: "lift*sin(pi*mod(t, T)/T)*(1 - mod(floor(t/T), 2))"}
points:
  - {name: H, frame: hip, label: "H"}
  - {name: FA, frame: shinA, position: [0, -L, 0], label: "F_A"}
  - {name: FB, frame: shinB, position: [0, -L, 0], label: "F_B"}
bodies:
  - {frame: hip, shape: sphere, radius: 0.07, color: [0.3, 0.32, 0.36, 1]}
  - {frame: legA, shape: link, to: [0, -0.5, 0], width: 0.06, color: "#4a78c2"}
  - {frame: shinA, shape: link, from: [0, -0.45, 0], to: [0, -1, 0], width: 0.045, color: "#4a78c2"}
  - {frame: legB, shape: link, to: [0, -0.5, 0], width: 0.06, color: "#8796aa"}
  - {frame: shinB, shape: link, from: [0, -0.45, 0], to: [0, -1, 0], width: 0.045, color: "#8796aa"}
show:
  frames: []
  points: [H, FA, FB]
  velocity: [H, FA, FB]
  icr: [shinA, shinB]
  traces: [H]
  scale: {velocity: 0.3}
