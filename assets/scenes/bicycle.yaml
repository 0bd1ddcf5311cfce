# Car-like (bicycle) model: rear-axle speed v(t) and steering angle delta(t), wheelbase L:
# x' = v cos(theta), y' = v sin(theta), theta' = v tan(delta) / L. The ICR is where the rear
# axle line meets the front wheel's axle line. Seen from above.
name: bicycle
title: Bicycle (car-like) model and its ICR
description: Kinematic bicycle integrated with RK4; the front wheel steers and both wheels spin
parameters:
  L: 1.0
  r: 0.2
time: {start: 0, end: 8, fps: 30, figure: 2.5}
frames:
  - name: car
    label: "B"
    joint:
      type: bicycle
      wheel_radius: r
      wheelbase: L
      speed: "1.2"
      steering: "0.45*sin(0.7*t)"
      initial: [0, 0, 0]
  - name: rear
    parent: car
    joint: {type: revolute, axis: y, motion: {follow: car.rear_wheel}}
  - name: fork
    parent: car
    position: [L, 0, 0]
    joint: {type: revolute, axis: z, coordinate: delta, motion: {follow: car.steer}}
  - name: front
    parent: fork
    joint: {type: revolute, axis: y, motion: {follow: car.front_wheel}}
points:
  - {name: R, frame: car, label: "R"}
  - {name: F, frame: fork, label: "F"}
bodies:
  - {frame: car, shape: link, to: [L, 0, 0], width: 0.06, position: [0, 0, 0.25], color: [0.55, 0.70, 0.92, 1]}
  - {frame: rear, shape: cylinder, radius: r, length: 0.06, rotation: {axis: x, angle: 90 deg}, color: [0.25, 0.25, 0.28, 1]}
  - {frame: front, shape: cylinder, radius: r, length: 0.06, rotation: {axis: x, angle: 90 deg}, color: [0.25, 0.25, 0.28, 1]}
show:
  frames: [I, car, fork]
  frame_size: 0.3
  points: [R, F]
  velocity: [R, F]
  icr: [car]
  traces: [R, F]
  scale: {velocity: 0.5}
camera: {focus: car}
# A mobile robot's instantaneous centre of rotation, by the name robotics gives it.
labels: {icr.car: "ICR"}
