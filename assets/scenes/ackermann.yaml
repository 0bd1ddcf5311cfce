# A car with Ackermann steering seen from above: rear axle (the frame's origin), wheelbase L,
# track w. The speed v of the rear axle's centre M and the steering angle delta (of a virtual
# wheel at the front axle's centre) give the ICR on the rear axle line at R = L / tan(delta);
# each front wheel is steered perpendicular to the line from the ICR to it,
# tan(delta_inner) = L / (R - w/2), tan(delta_outer) = L / (R + w/2), so no wheel slips: every
# wheel's velocity is perpendicular to its line from the ICR.
name: ackermann
title: Ackermann steering and the ICR on the rear axle line
description: Car-like base - both front wheel angles from the geometry, every wheel velocity perpendicular to its line from the ICR
parameters:
  L: 2.6
  w: 1.6
  r: 0.33
  delta: 0.7
time: {start: 0, end: 2.4, fps: 30, figure: 1.2}
frames:
  - name: car
    label: "B"
    joint:
      type: ackermann
      wheel_radius: r
      wheelbase: L
      track: w
      speed: "1.5"
      steering: delta
      initial: [0, -L/tan(delta), 0]
  - name: FLs
    parent: car
    position: [L, w/2, 0]
    joint: {type: revolute, axis: z, coordinate: delta_l, motion: {follow: car.steer_left}}
  - name: FRs
    parent: car
    position: [L, -w/2, 0]
    joint: {type: revolute, axis: z, coordinate: delta_r, motion: {follow: car.steer_right}}
points:
  - {name: O, frame: I, label: "O"}   # the centre of the turn (constant steering), not drawn
  - {name: M, frame: car, label: "M"}
  - {name: RL, frame: car, position: [0, w/2, 0], label: "A"}
  - {name: RR, frame: car, position: [0, -w/2, 0], label: "B"}
  - {name: FL, frame: car, position: [L, w/2, 0], label: "C"}
  - {name: FR, frame: car, position: [L, -w/2, 0], label: "D"}
bodies:
  - {frame: car, shape: box, size: [L + 1.0, w - 0.45, 0.1], position: [L/2, 0, 0.05], color: [0.62, 0.74, 0.92, 1]}
  - {frame: car, shape: link, from: [0, -w/2, 0], to: [0, w/2, 0], width: 0.06, position: [0, 0, 0.12], color: [0.30, 0.32, 0.36, 1]}
  - {frame: car, shape: link, from: [L, -w/2, 0], to: [L, w/2, 0], width: 0.06, position: [0, 0, 0.12], color: [0.30, 0.32, 0.36, 1]}
  - {frame: car, shape: box, size: [2*r, 0.22, 0.1], position: [0, w/2, 0.15], color: [0.2, 0.2, 0.23, 1]}
  - {frame: car, shape: box, size: [2*r, 0.22, 0.1], position: [0, -w/2, 0.15], color: [0.2, 0.2, 0.23, 1]}
  - {frame: FLs, shape: box, size: [2*r, 0.22, 0.1], position: [0, 0, 0.15], color: [0.2, 0.2, 0.23, 1]}
  - {frame: FRs, shape: box, size: [2*r, 0.22, 0.1], position: [0, 0, 0.15], color: [0.2, 0.2, 0.23, 1]}
show:
  frames: []
  points: [M, RL, RR, FL, FR]
  velocity: [M, RL, RR, FL, FR]
  icr: [car]
  traces: [M]
  grid: false
  scale: {velocity: 0.45}
# A mobile robot's instantaneous centre of rotation, by the name robotics gives it.
labels: {icr.car: "ICR"}
