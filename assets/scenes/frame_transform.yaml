# Frames and vectors: I_r_OP = I_r_OB + R_IB B_r_BP, drawn head to tail, with the homogeneous
# transformation T_IB = [R_IB I_r_OB; 0 1] moving and turning frame B.
name: frame_transform
title: Frames I and B, r_OP = r_OB + r_BP
description: Translation plus rotation of a body frame; position vectors head to tail
parameters:
  bx: 1.2
  by: 0.6
time: {start: 0, end: 4, fps: 30, figure: 0.8}
frames:
  - name: B
    label: "B"
    joint:
      type: planar
      coordinates: [x_B, y_B, phi]
      motion: ["bx + 0.3*sin(0.8*t)", "by + 0.2*sin(1.1*t)", "0.5 + 0.3*sin(0.7*t)"]
points:
  - {name: O, frame: I}
  - {name: B, frame: B}
  - {name: P, frame: B, position: [0.8, 0.35, 0]}
vectors:
  - {from: O, to: B, label: "_I r_OB"}
  - {from: B, to: P, label: "_B r_BP", in: B}
  - {from: O, to: P, label: "_I r_OP"}
bodies:
  - {frame: B, shape: box, size: [1.1, 0.6, 0.05], position: [0.45, 0.15, -0.05], color: [0.82, 0.87, 0.95]}
show:
  frames: [I, B]
  frame_size: 0.4
  points: [O, P]
  grid: true
