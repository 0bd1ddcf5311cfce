# Body styles (docs/scene-format.md, "Styles"): a translucent orange bar and a ghost bar.
name: style_bodies
time: {start: 0, end: 1, figure: 0}
frames:
  - {name: A, joint: {type: revolute, axis: z, coordinate: qa, motion: "0.4"}}
  - {name: B, position: [1.4, 0, 0], joint: {type: revolute, axis: z, coordinate: qb, motion: "0.4"}}
bodies:
  - {name: solid, frame: A, shape: link, to: [1, 0, 0], width: 0.16, color: orange}
  - {name: ghost, frame: B, shape: link, to: [1, 0, 0], width: 0.16, color: blue}
show:
  frames: [A, B]
  frame_size: 0.4
  grid: false
styles:
  bodies: {solid: {opacity: 0.5}, ghost: {ghost: true}}
  frames: {B: {ghost: true}}
