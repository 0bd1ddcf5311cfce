robot:
  urdf: urdf_gripper.xml
  motion:
    left_finger_joint: "0.02 + 0.02*sin(t)"
    left_fingr_joint: 0.01
