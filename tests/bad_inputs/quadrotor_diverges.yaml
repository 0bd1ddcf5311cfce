# Found by the generated fuzz target: a quadrotor whose flight diverges (was exit 1, a rotation with non-finite entries)
name: generated
parameters:
  p1: -0.3182
  p2: 0.634845
  p3: -0.836652
time: {start: 0.0662937, end: 2.20913, fps: 28}
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    mass: 0.962089
    inertia: [2.3e-3, 2.3e-3, 4e-3]
    arm: 1e300
    drag: 0.02
    max_thrust: 3.98042
    start: {position: [0.0938241, 0.855488, 0.676772]}
    rotors: ["mass*gravity/4", "mass*gravity/4 + -0.124194", "mass*gravity/4", "mass*gravity/4"]
simulation: {step: 0.002}
points:
  - {name: P, frame: "body", position: [0.100479, -0.881823, 0.0843271]}
bodies:
  - {frame: "body", shape: cylinder, radius: 0.192732, length: 0.187622, color: teal}
show:
  planar: false
  frames: []
  frame_size: 0.158723
  points: ["P"]
  velocity: ["P"]
  traces: []
styles:
  traces: {P: {width: 1.02722, dash: [6, 3], opacity: 0.705585, tail: 0.5}}
  points: {P: {color: red, width: 13.6174}}
  ghost: {opacity: 0.35, dash: [6, 4], times: true}
labels: {velocity.P: "v_1"}
panels:
  title: "Panels"
  list:
    - {time: 0.0662937, caption: "t_0"}
    - {time: 1.13771, caption: "t_1"}
