# The scene of the picture docs/annotations/slider_guide.png (docs/scene-format.md,
# "Annotations"), also a golden-image test (tests/golden/annotation_slider_guide.png).
name: annotation_slider_guide
parameters: {r: 0.3, l: 1.0}
time: {start: 0, end: 3.1416, figure: 0.6}
frames:
  - {name: crank, joint: {type: revolute, axis: z, coordinate: theta, motion: "2*t"}}
  - {name: rod, parent: crank, position: [r, 0, 0], joint: {type: revolute, axis: z, coordinate: phi, motion: {solve: 0}}}
  - {name: slider, joint: {type: prismatic, axis: x, coordinate: s, motion: {solve: 1.3}}}
loops:
  - {name: rod_slider, a: {frame: rod, position: [l, 0, 0]}, b: {frame: slider}}
points:
  - {name: O, frame: I}
  - {name: A, frame: crank, position: [r, 0, 0]}
  - {name: B, frame: slider}
bodies:
  - {frame: crank, shape: link, to: [r, 0, 0], width: 0.07, color: "#d9534f"}
  - {frame: rod, shape: link, to: [l, 0, 0], width: 0.05, color: "#4a78c2"}
  - {frame: slider, shape: box, size: [0.28, 0.16, 0.08], color: "#5cb85c"}
show: {frames: [], points: [O, A, B], grid: false}
annotations:
  - {type: slider_guide, frame: slider, hatched: true}
  - {type: pin, at: O}
