# A stroboscopic figure whose instants carry their times (styles: ghost: times).
name: style_strobe
time: {start: 0, end: 1.2, figure: [0, 0.6, 1.2]}
frames:
  - {name: A, joint: {type: revolute, axis: z, coordinate: q, motion: "0.2 + 0.9*t"}}
points:
  - {name: P, frame: A, position: [1, 0, 0]}
bodies:
  - {frame: A, shape: link, to: [1, 0, 0], width: 0.12, color: "#4a78c2"}
show:
  points: [P]
  grid: false
styles:
  ghost: {times: true}
