<?xml version="1.0"?>
<!-- A differential-drive base: two continuous wheel joints and a swivel caster (tools/make-test-robots). x forward, y left, z up. -->
<robot name="diff_drive_base">
  <material name="chassis"><color rgba="0.3 0.47 0.75 1.0"/></material>
  <material name="tyre"><color rgba="0.15 0.15 0.17 1.0"/></material>
  <material name="caster"><color rgba="0.6 0.6 0.62 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.05 0 0.14" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.144" ixy="0" ixz="0" iyy="0.2644" iyz="0" izz="0.3796"/>
    </inertial>
    <visual>
      <origin xyz="-0.05 0 0.14" rpy="0 0 0"/>
      <geometry><box size="0.5 0.36 0.12"/></geometry>
      <material name="chassis"/>
    </visual>
  </link>
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002106666666666667" ixy="0" ixz="0" iyy="0.002106666666666667" iyz="0" izz="0.004000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
      <material name="tyre"/>
    </visual>
  </link>
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002106666666666667" ixy="0" ixz="0" iyy="0.002106666666666667" iyz="0" izz="0.004000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
      <material name="tyre"/>
    </visual>
  </link>
  <link name="caster_swivel">
    <inertial>
      <origin xyz="-0.02 0 -0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.291666666666668e-05" ixy="0" ixz="0" iyy="5.291666666666668e-05" iyz="0" izz="2.2499999999999998e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
      <material name="caster"/>
    </visual>
  </link>
  <link name="caster_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.333333333333333e-05" ixy="0" ixz="0" iyy="4.333333333333333e-05" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
      <material name="tyre"/>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.22 0.1" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
  </joint>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.22 0.1" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
  </joint>
  <joint name="caster_swivel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="caster_swivel"/>
    <origin xyz="-0.25 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
  </joint>
  <joint name="caster_wheel_joint" type="continuous">
    <parent link="caster_swivel"/>
    <child link="caster_wheel"/>
    <origin xyz="-0.04 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
  </joint>
</robot>
