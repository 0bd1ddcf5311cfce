# A bob so heavy that gravity's torque overflows: the simulated angle's acceleration is -inf.
name: heavy_pendulum
time: {start: 0, end: 2}
frames:
  - name: P
    joint: {type: revolute, axis: z, coordinate: theta, motion: {simulate: -40 deg, rate: 0}}
bodies:
  - {frame: P, shape: sphere, radius: 0.08, position: [1, 0, 0], mass: 1e308}
