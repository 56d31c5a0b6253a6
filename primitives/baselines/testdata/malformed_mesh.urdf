<?xml version="1.0"?>
<!-- A two-link arm whose base link's mesh file is not a mesh: for the FCL backend's error tests. -->
<robot name="malformed_mesh">
  <link name="base">
    <collision>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="malformed.stl"/></geometry>
    </collision>
  </link>
  <link name="arm">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
    <collision>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
