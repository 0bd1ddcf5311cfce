robot:
  urdf: urdf_gripper.xml
  motion:
    right_finger_joint: 0.01
