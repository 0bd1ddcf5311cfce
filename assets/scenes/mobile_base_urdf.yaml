# A differential-drive base read from its URDF (assets/robots/diff_drive.urdf) on a kinviz mobile
# base: constant wheel speeds drive it round a circle, the URDF's continuous wheel joints follow
# the base's wheel angles, and its ICR lies on the wheel axle line at v / omega from the centre.
name: mobile_base_urdf
title: Mobile base from its URDF driving a circle, with its ICR
description: A URDF robot on a diff_drive base; constant wheel speeds give a circle about the ICR
parameters:
  r: 0.1
  b: 0.44
time: {start: 0, end: 6, fps: 30, figure: 2.0}
frames:
  - name: base
    label: "B"
    joint: {type: diff_drive, wheel_radius: r, track: b, left: 3, right: 6, initial: [0, 0, 0]}
robot:
  urdf: ../robots/diff_drive.urdf
  parent: base
  motion:
    left_wheel_joint: {follow: base.left_wheel}
    right_wheel_joint: {follow: base.right_wheel}
points:
  - {name: C, frame: base, label: "C"}
  - {name: F, frame: base, position: [0.2, 0, 0], label: "F"}
show:
  frames: [I, base]
  frame_size: 0.3
  points: [C, F]
  velocity: [C, F]
  icr: [base]
  traces: [C]
  planar: true
  scale: {velocity: 0.6}
