# A six-axis arm read from its URDF (assets/robots/ur5.urdf: the UR5's published DH dimensions
# and link masses), annotated like any kinviz scene: the URDF's joints moved by name, the tool
# point's velocity and the joint torques that the scripted motion needs under gravity (RNEA
# from the URDF's <inertial> elements).
name: ur5_urdf
title: UR5 from its URDF - tool velocity and joint torques
description: A URDF robot annotated as a kinviz scene; torques of a scripted motion from its inertias
time: {start: 0, end: 6, fps: 30, figure: 1.5}
robot:
  urdf: ../robots/ur5.urdf
  motion:
    shoulder_pan_joint: "0.6*sin(0.5*t)"
    shoulder_lift_joint: "-1.2 + 0.3*sin(0.7*t)"
    elbow_joint: "1.3 + 0.4*sin(0.9*t)"
    wrist_1_joint: "-1.6 + 0.3*sin(t)"
    wrist_2_joint: "-1.57 + 0.5*sin(0.8*t)"
    wrist_3_joint: "0.8*t"
points:
  - {name: E, frame: tool0, label: "E"}
show:
  frames: [I, tool0]
  frame_size: 0.15
  points: [E]
  velocity: [E]
  traces: [E]
  torques: [shoulder_lift_joint, elbow_joint]
  grid: true
  scale: {velocity: 0.5}
labels:
  torque.shoulder_lift_joint: "tau_2"
  torque.elbow_joint: "tau_3"
camera: {projection: perspective, azimuth: -50, elevation: 25}
