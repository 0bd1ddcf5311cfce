# Watt II six-bar: the four-bar A-B-C-D (crank 2, coupler 3, rocker 4) drives a second four-bar
# D-E-F-G through the ternary rocker 4 (coupler 5, output 6), both loops solved by Newton's
# method. Six links have 15 instant centres: 7 primary ones at the pins, the other 8 found by
# Kennedy's construction, each where two lines of three centres meet.
name: six_bar
title: Six-bar linkage, the 15 instant centres by Kennedy's construction
description: Watt II six-bar; primary centres at the pins, secondary ones by Kennedy's theorem
parameters:
  a: 0.4   # crank AB
  b: 1.0   # coupler BC
  c: 0.8   # rocker DC
  d: 1.0   # ground AD
  f: 0.8   # coupler EF
  g: 0.7   # output GF
  w: 1.2
time: {start: 0, end: 5.236, fps: 30, figure: 0.4}
frames:
  - name: crank
    label: "2"
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.6 + w*t"}
  - name: coupler
    label: "3"
    parent: crank
    position: [a, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: -0.008}}
  - name: rocker
    label: "4"
    position: [d, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 1.369}}
  - name: link5
    label: "5"
    parent: rocker
    position: [0.5, -0.3, 0]
    joint: {type: revolute, axis: z, coordinate: theta5, motion: {solve: -1.047}}
  - name: output
    label: "6"
    position: [2.0, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta6, motion: {solve: 1.351}}
loops:
  - name: coupler_rocker
    a: {frame: coupler, position: [b, 0, 0]}
    b: {frame: rocker, position: [c, 0, 0]}
  - name: link5_output
    a: {frame: link5, position: [f, 0, 0]}
    b: {frame: output, position: [g, 0, 0]}
points:
  - {name: A, frame: I}
  - {name: B, frame: crank, position: [a, 0, 0]}
  - {name: C, frame: rocker, position: [c, 0, 0]}
  - {name: D, frame: I, position: [d, 0, 0]}
  - {name: E, frame: rocker, position: [0.5, -0.3, 0]}
  - {name: F, frame: output, position: [g, 0, 0]}
  - {name: G, frame: I, position: [2.0, 0, 0]}
bodies:
  - {frame: crank, shape: link, to: [a, 0, 0], width: 0.07, color: "#d9534f"}
  - {frame: coupler, shape: link, to: [b, 0, 0], width: 0.06, color: "#4a78c2"}
  - {frame: rocker, shape: link, to: [c, 0, 0], width: 0.07, color: "#5cb85c"}
  - {frame: rocker, shape: link, to: [0.5, -0.3, 0], width: 0.05, color: "#5cb85c"}
  - {frame: rocker, shape: link, from: [c, 0, 0], to: [0.5, -0.3, 0], width: 0.04, color: "#5cb85c"}
  - {frame: link5, shape: link, to: [f, 0, 0], width: 0.06, color: "#9b59b6"}
  - {frame: output, shape: link, to: [g, 0, 0], width: 0.07, color: "#e69f00"}
annotations:
  - {type: pin, at: A}
  - {type: pin, at: D}
  - {type: pin, at: G}
show:
  frames: []
  points: [A, B, C, D, E, F, G]
  velocity: [B]
  traces: []
  scale: {velocity: 0.3}
camera: {target: [0.3, 1.85, 0], half_height: 2.25}
graphical:
  instant_centres: [I, crank, coupler, rocker, link5, output]
