<?xml version="1.0"?>
<!-- Spheres for arm.urdf with one on "tool", which has no mesh. -->
<robot name="coverage_arm">
  <link name="base">
    <collision><geometry><sphere radius="0.2"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tip">
    <collision><geometry><sphere radius="0.02"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tool">
    <collision><geometry><sphere radius="0.01"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="tip"/><origin xyz="0.05 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="fixed_tool" type="fixed">
    <parent link="tip"/><child link="tool"/><origin xyz="0 0 0.02"/>
  </joint>
</robot>
