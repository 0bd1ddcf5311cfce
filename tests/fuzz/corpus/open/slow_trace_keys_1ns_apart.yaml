# kinviz figure ./scene.yaml -o ./out/figure.png --size 198x137 --transparent --scale 2
name: generated
parameters:
  p1: -1.35594
time: {start: -0.395439, end: 0.713349, fps: 26, figure: 0.300474}
frames:
  - name: F1
    position: [0.514794, -0.919396, 0]
    joint: {type: rolling, radius: 0.264698, coordinate: q1, motion: "p1"}
  - name: F2
    parent: F1
    position: [0.5753, 0.271899, 0]
    joint: {type: revolute, axis: [1, 1, 0], coordinate: q2, motion: "(p1 * -0.102308 + 0.740448*sin(0.737638*t))"}
  - name: F3
    parent: F1
    joint: {type: revolute, axis: z, coordinate: theta_3, motion: {keyframes: [[-0.39543908475737699, 1.27691], [-0.39543908375737696, -1.0715], [-0.24321033127924685, 0.790689]]}}
  - name: link4
    label: "link4"
    parent: F3
    position: [-0.152046, 0.424969, -0.143148]
    joint: {type: free, sequence: zyx, coordinates: [q4, q5, q6, theta_7, q8, q9], motion: ["0.648114 + 0.278728*sin(0.485108*t)", "t", "(-0.631326 + 1.06019*sin(1.83165*t) / 0.623842 + 0.815144*sin(0.759628*t))", "pi/1", "p1", {keyframes: [[-0.39543908475737699, 1.6959], [0.024230909647839582, 1.72283]], interpolation: quintic}]}
    inertia: {mass: 0.613127}
points:
  - {name: P_1, frame: "F3", position: [-0.684829, -0.967754, 0]}
  - {name: P_2, frame: "I", position: [0.87519, 0.194018, 0]}
  - {name: P_3, frame: "link4", position: [-0.577178, -0.140188, 0], label: "P_3'"}
bodies:
  - {frame: "F1", shape: sphere, radius: 0.0219065}
  - {frame: "F2", shape: cylinder, radius: 0.250724, length: 0.460849, color: red}
  - {frame: "F3", shape: sphere, radius: 0.255262}
  - {frame: "link4", shape: box, size: [0.306583, 0.307808, 0.12222]}
show:
  frames: ["F1", "F3", "link4"]
  frame_size: 0.47223
  points: ["P_2", "P_3"]
  velocity: ["P_1", "P_2"]
  acceleration: ["P_1"]
  angular_velocity: ["F2", "F3"]
  traces: ["P_1", "P_2", "P_3"]
  grid: false
  gravity_forces: all
  centre_of_mass: true
styles:
  traces: {P_1: {width: 2.61833, dash: [6, 3], opacity: 0.307699, tail: 0.5}}
  points: {P_1: {color: red, width: 6.59643}}
camera: {projection: orthographic, azimuth: 79.5187, elevation: 12.9118, focus: "F1"}
