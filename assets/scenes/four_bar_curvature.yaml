# The crank-rocker four-bar of four_bar and the curvature of its coupler's motion: the
# inflection circle (dashed; its points' paths have an inflection, their acceleration is along
# their velocity) through the instant centre P, with the inflection pole W opposite P, the
# second Bresse circle (dotted; zero tangential acceleration), the acceleration pole Q where the
# two meet again (the coupler's point of zero acceleration), and the coupler point K with the
# centre of curvature K0 of its path by Euler-Savary on the line PK and the osculating circle of
# the coupler curve at K.
name: four_bar_curvature
title: Four-bar coupler curve, inflection circle and osculating circle
description: Acceleration pole, inflection and Bresse circles, Euler-Savary centre of curvature
parameters:
  a: 0.4   # crank AB
  b: 1.0   # coupler BC
  c: 0.8   # rocker DC
  d: 1.0   # ground AD
  w: 1.2
time: {start: 0, end: 5.236, fps: 30, figure: 2.6}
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
camera: {target: [0.8, 0.95, 0], half_height: 1.3}   # the circles and poles beside the mechanism
show:
  frames: []
  points: [A, B, C, D, K]
  velocity: [K]
  traces: [K]
  scale: {velocity: 0.3}
graphical:
  curvature: {body: coupler, points: [K]}
