# kinviz render ./scene.yaml -o ./out/frames --frames 0:2 --quiet --size 186x199 --hide annotations
name: generated
time: {start: 0, end: 0.658009, fps: 19, figure: 0.577763}
frames:
  - name: F1
    position: [-0.141272, 0.266223, 0]
    rotation: {axis: z, angle: -59.2302 deg}
    inertia: {mass: 2.79633, com: [-0.375608, 0.48033, 0.259636], tensor: [0.0867948, 0.0619804, 0.111581]}
  - name: F2
    position: [0.616318, 0.51615, 0]
    joint: {type: spherical, sequence: xyz, coordinates: [q1, q2, theta_3], motion: ["min((1.32761*t - -73.9707 deg), -0.865702)", "0.703843 + 0.564208*sin(1.08706*t)", "-0.0659735 + 0.301646*sin(3.11644*t)"]}
    inertia: {mass: 2.52598, com: [0.283742, 0.244503, 0], tensor: [0.0396281, 0.0431424, 0.0620779]}
  - name: B_3
    position: [-0.089385, 0.141179, 0]
    joint: {type: spherical, sequence: zyx, coordinates: [q4, theta_5, q6], motion: [{keyframes: [[0, -1.736], [0.21408283340980161, -0.328954], [0.21408283440980161, -0.592573], [0.53469343621580412, 1.37878]]}, {keyframes: [[0, 0.757507]], interpolation: cubic}, "sin(t)"]}
    inertia: {mass: 2.57295, com: [0.253588, 0.0401481, 0]}
points:
  - {name: P_1, frame: "B_3", position: [0.641576, 0.201527, 0]}
bodies:
  - {frame: "F1", shape: link, to: [-0.689466, -0.271188, 0.453443], width: 0.0564652, color: "#4a78c2"}
  - {frame: "B_3", shape: link, to: [0.619605, 0.0534176, 0], width: 0.0194249, color: grey}
show:
  frames: []
  points: ["P_1"]
  acceleration: []
  traces: ["P_1"]
  icr: ["F2"]
  grid: true
  torques: []
  gravity_forces: all
annotations:
  - {type: title, text: "A mechanism, v_P and omega_B"}
  - {type: pin, at: "P_1"}
  - {type: text, text: 'l = 0.75 "m"', at: "F2"}
