# A six-axis arm with the UR5's dimensions (assets/scenes/spatial_arm.yaml) drawn with the test
# robots' meshes (tools/gen-robot-meshes): a joint housing (binary STL, 7920 triangles) at each
# joint, tubes (ASCII STL) along the two long links, two fingers (OBJ) at the tool and a wheel
# (COLLADA in millimetres, Y up) turning on its axle beside the base. About 48,000 triangles.
name: mesh_arm
title: Six-axis arm drawn with meshes
parameters:
  d1: 0.089159
  a2: -0.425
  a3: -0.39225
  d4: 0.10915
  d5: 0.09465
  d6: 0.0823
  h: 0.12
time: {start: 0, end: 6, fps: 30, figure: 1.5}
frames:
  - name: L1
    joint: {type: revolute, axis: z, coordinate: q1, motion: "0.6*sin(0.5*t)"}
  - name: L2
    parent: L1
    position: [0, 0, d1]
    rotation: {axis: x, angle: 90 deg}
    joint: {type: revolute, axis: z, coordinate: q2, motion: "-1.2 + 0.3*sin(0.7*t)"}
  - name: L3
    parent: L2
    position: [a2, 0, 0]
    joint: {type: revolute, axis: z, coordinate: q3, motion: "1.3 + 0.4*sin(0.9*t)"}
  - name: L4
    parent: L3
    position: [a3, 0, d4]
    joint: {type: revolute, axis: z, coordinate: q4, motion: "-1.6 + 0.3*sin(t)"}
  - name: L5
    parent: L4
    rotation: {axis: x, angle: 90 deg}
    joint: {type: revolute, axis: z, coordinate: q5, motion: "-1.57 + 0.5*sin(0.8*t)"}
  - name: L6
    parent: L5
    position: [0, 0, d5]
    rotation: {axis: x, angle: -90 deg}
    joint: {type: revolute, axis: z, coordinate: q6, motion: "0.8*t"}
  - name: tool
    parent: L6
    position: [0, 0, d6]
  - name: W
    position: [0.35, 0.35, 0.2]
    rotation: {axis: x, angle: 90 deg}
    joint: {type: revolute, axis: z, coordinate: w, motion: "2*t"}
points:
  - {name: E, frame: tool}
bodies:
  - {frame: L1, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: h, position: [0, 0, 0.03], color: [0.6, 0.65, 0.72, 1]}
  - {frame: L2, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: h, color: [0.6, 0.65, 0.72, 1]}
  - {frame: L2, shape: mesh, file: ../../assets/robots/meshes/tube.stl, scale: [0.08, 0.08, -a2], rotation: {axis: y, angle: -90 deg}, color: [0.35, 0.55, 0.85, 1]}
  - {frame: L3, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: [0.1, 0.1, 0.1], color: [0.6, 0.65, 0.72, 1]}
  - {frame: L3, shape: mesh, file: ../../assets/robots/meshes/tube.stl, scale: [0.07, 0.07, -a3], rotation: {axis: y, angle: -90 deg}, color: [0.35, 0.55, 0.85, 1]}
  - {frame: L4, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: [0.09, 0.09, 0.1], color: [0.6, 0.65, 0.72, 1]}
  - {frame: L5, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: [0.09, 0.09, 0.1], color: [0.6, 0.65, 0.72, 1]}
  - {frame: L6, shape: mesh, file: ../../assets/robots/meshes/housing.stl, scale: [0.08, 0.08, 0.06], color: [0.9, 0.55, 0.25, 1]}
  - {frame: tool, shape: mesh, file: ../../assets/robots/meshes/finger.obj, scale: [0.02, 0.04, 0.07], position: [0.025, 0, 0], color: [0.3, 0.3, 0.35, 1]}
  - {frame: tool, shape: mesh, file: ../../assets/robots/meshes/finger.obj, scale: [0.02, 0.04, 0.07], position: [-0.025, 0, 0], color: [0.3, 0.3, 0.35, 1]}
  - {frame: W, shape: mesh, file: ../../assets/robots/meshes/wheel.dae, scale: 0.3, color: [0.25, 0.25, 0.28, 1]}
show:
  frames: [I, tool, W]
  frame_size: 0.15
  points: [E]
  velocity: [E]
  traces: [E]
  grid: true
  planar: false
  scale: {velocity: 0.5}
camera: {projection: perspective, azimuth: -50, elevation: 25}
