# A spatial 6-DOF serial arm with UR5 dimensions (standard Denavit-Hartenberg parameters):
# each frame is placed by the previous link's Tz(d) Tx(a) Rx(alpha), then turns about its z.
# Inertias: the UR5's published link masses; centres of mass and inertia tensors (about the
# centre of mass, in the link's frame) of solid cylinders along each link. Gravity -z.
name: spatial_arm
title: Spatial 6-DOF arm (UR5 dimensions)
description: Forward kinematics of a six-joint arm; tool velocity, angular velocity and screw axis
parameters:
  d1: 0.089159
  a2: -0.425
  a3: -0.39225
  d4: 0.10915
  d5: 0.09465
  d6: 0.0823
time: {start: 0, end: 6, fps: 30, figure: 1.5}
frames:
  - name: L1
    label: "1"
    joint: {type: revolute, axis: z, coordinate: q1, motion: "0.6*sin(0.5*t)"}
    inertia: {mass: 3.7, com: [0, 0, 0.03], tensor: [0.00777, 0.00777, 0.00666]}
  - name: L2
    label: "2"
    parent: L1
    position: [0, 0, d1]
    rotation: {axis: x, angle: 90 deg}
    joint: {type: revolute, axis: z, coordinate: q2, motion: "-1.2 + 0.3*sin(0.7*t)"}
    inertia: {mass: 8.393, com: [a2/2, 0, 0], tensor: [0.0151074, 0.133886, 0.133886]}
  - name: L3
    label: "3"
    parent: L2
    position: [a2, 0, 0]
    joint: {type: revolute, axis: z, coordinate: q3, motion: "1.3 + 0.4*sin(0.9*t)"}
    inertia: {mass: 2.275, com: [a3/2, 0, 0], tensor: [0.00284375, 0.030554, 0.030554]}
  - name: L4
    label: "4"
    parent: L3
    position: [a3, 0, d4]
    joint: {type: revolute, axis: z, coordinate: q4, motion: "-1.6 + 0.3*sin(t)"}
    inertia: {mass: 1.219, com: [0, 0, 0], tensor: [0.00163295, 0.00163295, 0.00123424]}
  - name: L5
    label: "5"
    parent: L4
    rotation: {axis: x, angle: 90 deg}
    position: [0, 0, 0]
    joint: {type: revolute, axis: z, coordinate: q5, motion: "-1.57 + 0.5*sin(0.8*t)"}
    inertia: {mass: 1.219, com: [0, 0, 0], tensor: [0.00163295, 0.00163295, 0.00123424]}
  - name: L6
    label: "6"
    parent: L5
    position: [0, 0, d5]
    rotation: {axis: x, angle: -90 deg}
    joint: {type: revolute, axis: z, coordinate: q6, motion: "0.8*t"}
    inertia: {mass: 0.1879, com: [0, 0, 0.02], tensor: [0.00013153, 0.00013153, 0.00015032]}
  - name: tool
    label: "E"
    parent: L6
    position: [0, 0, d6]
points:
  - {name: E, frame: tool, label: "E"}
bodies:
  - {frame: L1, shape: cylinder, radius: 0.06, length: 0.12, position: [0, 0, 0.03], color: [0.6, 0.65, 0.72, 1]}
  - {frame: L2, shape: link, to: [a2, 0, 0], width: 0.06, color: [0.35, 0.55, 0.85, 1]}
  - {frame: L3, shape: link, to: [a3, 0, 0], width: 0.05, color: [0.35, 0.55, 0.85, 1]}
  - {frame: L4, shape: cylinder, radius: 0.045, length: 0.1, color: [0.6, 0.65, 0.72, 1]}
  - {frame: L5, shape: cylinder, radius: 0.045, length: 0.1, color: [0.6, 0.65, 0.72, 1]}
  - {frame: L6, shape: cylinder, radius: 0.04, length: 0.06, color: [0.9, 0.55, 0.25, 1]}
show:
  frames: [I, tool]
  frame_size: 0.15
  points: [E]
  velocity: [E]
  angular_velocity: [tool]
  screw_axis: [tool]
  traces: [E]
  grid: true
  planar: false
  scale: {velocity: 0.5, angular_velocity: 0.15}
camera: {projection: perspective, azimuth: -50, elevation: 25}
