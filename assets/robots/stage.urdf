<?xml version="1.0"?>
<!-- An XY stage: two prismatic axes carrying a rotary table (tools/make-test-robots). -->
<robot name="xy_stage">
  <material name="bed"><color rgba="0.4 0.42 0.45 1.0"/></material>
  <material name="carriage"><color rgba="0.3 0.55 0.8 1.0"/></material>
  <material name="table"><color rgba="0.85 0.6 0.25 1.0"/></material>
  <link name="bed">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="20.0"/>
      <inertia ixx="0.6041666666666666" ixy="0" ixz="0" iyy="1.0708333333333335" iyz="0" izz="1.6666666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.8 0.6 0.05"/></geometry>
      <material name="bed"/>
    </visual>
  </link>
  <link name="x_carriage">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.12053333333333333" ixy="0" ixz="0" iyy="0.013866666666666668" iyz="0" izz="0.13333333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.2 0.6 0.04"/></geometry>
      <material name="carriage"/>
    </visual>
  </link>
  <link name="y_carriage">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.006933333333333334" ixy="0" ixz="0" iyy="0.006933333333333334" iyz="0" izz="0.013333333333333336"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.04"/></geometry>
      <material name="carriage"/>
    </visual>
  </link>
  <link name="table">
    <inertial>
      <origin xyz="0.01 0 0.015" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001675" ixy="0.0001" ixz="0" iyy="0.001675" iyz="0" izz="0.0032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.03"/></geometry>
      <material name="table"/>
    </visual>
  </link>
  <joint name="x_joint" type="prismatic">
    <parent link="bed"/>
    <child link="x_carriage"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="1.0 0 0"/>
    <limit lower="-0.3" upper="0.3" effort="200.0" velocity="0.5"/>
  </joint>
  <joint name="y_joint" type="prismatic">
    <parent link="x_carriage"/>
    <child link="y_carriage"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-0.2" upper="0.2" effort="200.0" velocity="0.5"/>
  </joint>
  <joint name="table_joint" type="revolute">
    <parent link="y_carriage"/>
    <child link="table"/>
    <origin xyz="0 0 0.04" rpy="0 0 0.3"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-3.14" upper="3.14" effort="10.0" velocity="2.0"/>
  </joint>
</robot>
