<?xml version="1.0"?>
<!-- arm.urdf with the tip's mesh file missing (coverage error tests). -->
<robot name="coverage_arm">
  <link name="base">
    <collision><geometry><mesh filename="cube.stl" scale="0.2 0.2 0.2"/></geometry><origin xyz="-0.1 -0.1 -0.1"/></collision>
    <collision><geometry><sphere radius="0.17320508075688773"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tip">
    <collision><geometry><mesh filename="missing.stl"/></geometry><origin xyz="-0.01 -0.01 -0.01"/></collision>
    <collision><geometry><sphere radius="0.005"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tool"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="tip"/><origin xyz="0.05 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="fixed_tool" type="fixed">
    <parent link="tip"/><child link="tool"/><origin xyz="0 0 0.02"/>
  </joint>
</robot>
