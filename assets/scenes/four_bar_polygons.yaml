# The crank-rocker four-bar of four_bar with its velocity and acceleration polygons: the
# velocity image bck of the coupler BCK is the coupler turned by 90 degrees and scaled by its
# angular speed; each edge of the acceleration polygon is its normal part -omega^2 r (towards
# the first point) and its tangential part alpha x r.
name: four_bar_polygons
title: Four-bar linkage, velocity and acceleration polygons
description: The four-bar's velocity image and acceleration polygon, from the exact kinematics
parameters:
  a: 0.4   # crank AB
  b: 1.0   # coupler BC
  c: 0.8   # rocker DC
  d: 1.0   # ground AD
  w: 1.2
time: {start: 0, end: 5.236, fps: 30, figure: 0.6}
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
  - {frame: crank, shape: link, to: [a, 0, 0], width: 0.07, color: "#d9534f"}
  - {frame: coupler, shape: link, to: [b, 0, 0], width: 0.06, color: "#4a78c2"}
  - {frame: coupler, shape: link, from: [0, 0, 0], to: [0.5, 0.35, 0], width: 0.04, color: "#4a78c2"}
  - {frame: coupler, shape: link, from: [b, 0, 0], to: [0.5, 0.35, 0], width: 0.04, color: "#4a78c2"}
  - {frame: rocker, shape: link, to: [c, 0, 0], width: 0.07, color: "#5cb85c"}
annotations:
  - {type: pin, at: A}
  - {type: pin, at: D}
show:
  frames: []
  points: [A, B, C, D, K]
  velocity: [B, C, K]
  traces: [K]
  scale: {velocity: 0.3}
graphical:
  polygons:
    links:
      - {body: crank, points: [A, B]}
      - {body: coupler, points: [B, C, K]}
      - {body: rocker, points: [D, C]}
