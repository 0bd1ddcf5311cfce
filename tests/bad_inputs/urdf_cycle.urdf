<?xml version="1.0"?>
<robot name="bad">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="a"/>
  <link name="b"/>
  <joint name="j0" type="fixed">
    <parent link="base"/>
    <child link="a"/>
  </joint>
  <joint name="j1" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="b"/>
    <child link="base"/>
  </joint>
</robot>
