# A crowded picture for label placement: a slider-crank stroboscope, five instants each labelled
# with its crank angle (styles ghost label: theta), the ghost sliders overlapping along the slide.
# Used by the label placement tests and the label ink census (bench/label_ink_census.cpp).
name: crowded_slider_strobe
title: Slider-crank mechanism
description: Crank, connecting rod and slider closed by a loop constraint
parameters:
  r: 0.3
  l: 1.0
  w: 2.0
time: {start: 0, end: 3.1416, fps: 30, figure: [0, 0.25, 0.5, 0.75, 1.0]}
frames:
  - name: crank
    label: "2"
    joint: {type: revolute, axis: z, coordinate: theta, motion: "w*t"}
  - name: rod
    label: "3"
    parent: crank
    position: [r, 0, 0]
    joint: {type: revolute, axis: z, coordinate: phi, motion: {solve: 0}}
  - name: slider
    label: "4"
    joint: {type: prismatic, axis: x, coordinate: s, motion: {solve: 1.3}}
loops:
  - name: rod_slider
    a: {frame: rod, position: [l, 0, 0]}
    b: {frame: slider}
points:
  - {name: O, frame: I}
  - {name: A, frame: crank, position: [r, 0, 0]}
  - {name: B, frame: slider}
bodies:
  - {frame: crank, shape: link, to: [r, 0, 0], width: 0.07, color: "#d9534f"}
  - {frame: rod, shape: link, to: [l, 0, 0], width: 0.05, color: "#4a78c2"}
  - {frame: slider, shape: box, size: [0.28, 0.16, 0.08], color: "#5cb85c"}
annotations:
  - {type: slider_guide, frame: slider, hatched: true}
  - {type: pin, at: O}
  - {type: angle, coordinate: theta, radius: 0.2}
show:
  frames: []
  points: [O, A, B]
  velocity: [A, B]
  icr: [rod]
  traces: []
  scale: {velocity: 0.3}
styles:
  ghost: {label: theta}
