<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <visual>
      <geometry><mesh filename="meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
