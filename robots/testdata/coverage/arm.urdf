<?xml version="1.0"?>
<!-- Two cubes for the coverage tests (sphere_coverage_lib_test.cc): "base",
     the cube [-0.1, 0.1]^3 (cube.stl is the unit cube, scaled by 0.2 and
     moved by -0.1), with one sphere through its corners; "tip", the cube
     [-0.01, 0.01]^3 at the joint, turning about z inside the base's sphere,
     with one small sphere; "tool", a frame with neither mesh nor spheres. -->
<robot name="coverage_arm">
  <link name="base">
    <collision><geometry><mesh filename="cube.stl" scale="0.2 0.2 0.2"/></geometry><origin xyz="-0.1 -0.1 -0.1"/></collision>
    <collision><geometry><sphere radius="0.17320508075688773"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tip">
    <collision><geometry><mesh filename="cube.stl" scale="0.02 0.02 0.02"/></geometry><origin xyz="-0.01 -0.01 -0.01"/></collision>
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
