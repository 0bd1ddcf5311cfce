# A differential-drive robot seen from above (xy ground plane). Wheel speeds w_l(t), w_r(t):
# v = r (w_r + w_l) / 2, omega = r (w_r - w_l) / b, integrated with RK4. Its ICR lies on the
# wheel axle line, at distance v / omega from the centre.
name: diff_drive
title: Differential-drive robot and its ICR
description: Nonholonomic kinematics integrated from the wheel speeds; ICR on the axle line
parameters:
  r: 0.1
  b: 0.5
time: {start: 0, end: 8, fps: 30, figure: 6.0}
frames:
  - name: robot
    label: "B"
    joint:
      type: diff_drive
      wheel_radius: r
      track: b
      left: "6 + 2*sin(0.6*t)"
      right: "9"
      initial: [0, 0, 0]
  - name: left
    parent: robot
    position: [0, b/2, 0]
    joint: {type: revolute, axis: y, motion: {follow: robot.left_wheel}}
  - name: right
    parent: robot
    position: [0, -b/2, 0]
    joint: {type: revolute, axis: y, motion: {follow: robot.right_wheel}}
points:
  - {name: C, frame: robot, label: "C"}
  - {name: F, frame: robot, position: [0.3, 0, 0], label: "F"}
bodies:
  - {frame: robot, shape: box, size: [0.5, 0.36, 0.1], position: [0.05, 0, 0.1], color: [0.55, 0.70, 0.92, 1]}
  - {frame: left, shape: cylinder, radius: r, length: 0.05, rotation: {axis: x, angle: 90 deg}, color: [0.25, 0.25, 0.28, 1]}
  - {frame: right, shape: cylinder, radius: r, length: 0.05, rotation: {axis: x, angle: 90 deg}, color: [0.25, 0.25, 0.28, 1]}
show:
  frames: [I, robot]
  frame_size: 0.3
  points: [C, F]
  velocity: [C, F]
  icr: [robot]
  traces: [C]
  scale: {velocity: 1.2}
camera: {focus: robot}
# A mobile robot's instantaneous centre of rotation, by the name robotics gives it.
labels: {icr.robot: "ICR"}
