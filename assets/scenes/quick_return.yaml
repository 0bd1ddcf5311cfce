# Crank and slotted lever quick-return: crank OA driven, the block at A pinned to the crank and
# sliding in the slotted lever, which turns about C below O. The block slides along a turning
# link, so the acceleration of A has a Coriolis part 2 omega x v_rel besides the lever's normal
# and tangential parts and the sliding part: the acceleration polygon draws them one by one.
name: quick_return
title: Quick-return mechanism, velocity and acceleration polygons
description: Crank and slotted lever; Coriolis acceleration of the sliding block
parameters:
  r: 0.3   # crank OA
  d: 0.6   # O above the lever's pivot C
  L: 1.2   # lever CB
  w: 1.5
time: {start: 0, end: 4.1888, fps: 30, figure: 0.5}
frames:
  - name: crank
    label: "2"
    position: [0, d, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "w*t"}
  - name: lever
    label: "4"
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 1.107}}
  - name: block
    label: "3"
    parent: lever
    joint: {type: prismatic, axis: x, coordinate: s, motion: {solve: 0.671}}
loops:
  - name: block_on_crank
    a: {frame: block}
    b: {frame: crank, position: [r, 0, 0]}
points:
  - {name: C, frame: I}
  - {name: O, frame: I, position: [0, d, 0]}
  - {name: A, frame: crank, position: [r, 0, 0]}
  - {name: B, frame: lever, position: [L, 0, 0]}
bodies:
  - {frame: lever, shape: link, to: [L, 0, 0], width: 0.06, color: "#5cb85c"}
  - {frame: crank, shape: link, to: [r, 0, 0], width: 0.07, color: "#d9534f"}
  - {frame: block, shape: box, size: [0.16, 0.09, 0.05], color: "#4a78c2"}
annotations:
  - {type: pin, at: O}
  - {type: pin, at: C}
show:
  frames: []
  points: [C, O, A, B]
  velocity: [A, B]
  traces: []
  scale: {velocity: 0.3}
graphical:
  polygons:
    links:
      - {body: crank, points: [O, A]}
      - {body: lever, points: [C, B]}
    sliding:
      - {point: A, on: lever}
  instant_centres: [I, crank, block, lever]
