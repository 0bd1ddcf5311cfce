# A crowded picture for label placement: a car with Ackermann steering seen from above, the
# velocity of every wheel and of the rear axle's centre, the car's ICR with its construction
# lines to every point, the car's triad and the path of the rear axle's centre. Used by the
# label placement tests and the label ink census (bench/label_ink_census.cpp).
name: crowded_car
title: Ackermann car, construction lines to the ICR
parameters:
  L: 2.6
  w: 1.6
  r: 0.33
  delta: 0.55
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
      steering: "delta + 0.15*sin(2*t)"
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
  - {name: M, frame: car, label: "M"}
  - {name: N, frame: car, position: [L, 0, 0], label: "N"}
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
  frames: [car]
  frame_size: 0.9
  points: [M, N, RL, RR, FL, FR]
  velocity: [M, N, RL, RR, FL, FR]
  icr: [car]
  traces: [M]
  grid: false
  scale: {velocity: 0.45}
