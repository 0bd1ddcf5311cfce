# A bob of 1e308 kg: the simulated pendulum's acceleration is not finite at the start (found by
# fuzz_smoke: the message had no file name).
name: heavy
frames:
  - name: P
    joint: {type: revolute, axis: z, coordinate: theta, motion: {simulate: -0.698132}}
bodies:
  - {frame: P, shape: sphere, radius: 0.1, position: [1, 0, 0], mass: 1e308}
