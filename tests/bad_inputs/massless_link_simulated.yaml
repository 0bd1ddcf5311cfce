time: {start: 0, end: 1, fps: 10}
simulation: {integrator: rk4, step: 0.001}
frames:
  - name: A1
    joint: {type: revolute, axis: z, coordinate: theta1, motion: {simulate: 0.8}}
  - name: A2
    parent: A1
    position: [1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: {simulate: 0.6}}
bodies:
  - {frame: A1, shape: link, to: [1, 0, 0], width: 0.07, mass: 1}
  - {frame: A2, shape: link, to: [1, 0, 0], width: 0.07, mass: 0}
