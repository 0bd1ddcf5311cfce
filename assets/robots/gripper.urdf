<?xml version="1.0"?>
<!-- A parallel gripper: the right finger mimics the left one (q_r = -q_l), a revolute latch mimics it with a gain and an offset (tools/make-test-robots). -->
<robot name="gripper">
  <material name="palm"><color rgba="0.35 0.35 0.4 1.0"/></material>
  <material name="finger"><color rgba="0.85 0.55 0.2 1.0"/></material>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0011333333333333334" ixy="0" ixz="0" iyy="0.00021666666666666666" iyz="0" izz="0.0012166666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.06 0.16 0.04"/></geometry>
      <material name="palm"/>
    </visual>
  </link>
  <link name="left_finger">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.7604166666666672e-05" ixy="0" ixz="0" iyy="2.8333333333333335e-05" iyz="0" izz="2.6041666666666666e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
      <material name="finger"/>
    </visual>
  </link>
  <link name="right_finger">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.7604166666666672e-05" ixy="0" ixz="0" iyy="2.8333333333333335e-05" iyz="0" izz="2.6041666666666666e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
      <material name="finger"/>
    </visual>
  </link>
  <link name="latch">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.333333333333334e-07" ixy="0" ixz="0" iyy="1.6666666666666669e-06" iyz="0" izz="1.6666666666666669e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.01 0.01"/></geometry>
      <material name="finger"/>
    </visual>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0 0.02 0.04" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="0" upper="0.05" effort="40.0" velocity="0.1"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.02 0.04" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-0.05" upper="0" effort="40.0" velocity="0.1"/>
    <mimic joint="left_finger_joint" multiplier="-1" offset="0"/>
  </joint>
  <joint name="latch_joint" type="revolute">
    <parent link="palm"/>
    <child link="latch"/>
    <origin xyz="0.03 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-1.0" upper="1.0" effort="2.0" velocity="1.0"/>
    <mimic joint="left_finger_joint" multiplier="8" offset="0.1"/>
  </joint>
</robot>
