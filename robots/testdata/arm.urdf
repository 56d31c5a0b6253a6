<?xml version="1.0"?>
<!-- A small arm with every joint kind the loader supports: revolute about a
     tilted axis, prismatic along a skew axis, continuous, a mimic joint and
     fixed links (one rotated, one translated), spheres on most links. -->
<robot name="test_arm">
  <link name="world"/>
  <link name="base">
    <collision><geometry><sphere radius="0.1"/></geometry><origin xyz="0 0 0.05"/></collision>
  </link>
  <link name="l1">
    <collision><geometry><sphere radius="0.05"/></geometry><origin xyz="0 0 0.1"/></collision>
    <collision><geometry><sphere radius="0.05"/></geometry><origin xyz="0.02 0.01 0.2"/></collision>
  </link>
  <link name="l2">
    <collision><geometry><sphere radius="0.04"/></geometry><origin xyz="0.1 0 0"/></collision>
    <collision><geometry><mesh filename="package://meshes/l2.stl" scale="0.001 0.001 0.001"/></geometry><origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/></collision>
  </link>
  <link name="l3">
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0.1 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0.15 0.01"/></collision>
  </link>
  <link name="l4">
    <collision><geometry><sphere radius="0.02"/></geometry><origin xyz="0.05 0 0"/></collision>
  </link>
  <link name="tool_mount"/>
  <link name="tool">
    <collision><geometry><sphere radius="0.02"/></geometry><origin xyz="0 0 0.03"/></collision>
    <collision><geometry><sphere radius="0.02"/></geometry><origin xyz="0.01 0.02 0.05"/></collision>
  </link>
  <link name="finger">
    <collision><geometry><sphere radius="0.01"/></geometry><origin xyz="0 0.01 0.02"/></collision>
  </link>
  <link name="twin">
    <collision><geometry><sphere radius="0.01"/></geometry><origin xyz="0 -0.01 0.02"/></collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/><origin xyz="0 0 0.5" rpy="0 0 0.3"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.02 0 0.25" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0.2 0.9 0.1"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2"/><child link="l3"/><origin xyz="0.15 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="1 1 0"/><limit lower="-0.1" upper="0.2" effort="1" velocity="1"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="l3"/><child link="l4"/><origin xyz="0 0.2 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <parent link="l4"/><child link="tool_mount"/><origin xyz="0.1 0 0"/>
  </joint>
  <joint name="tool_turn" type="fixed">
    <parent link="tool_mount"/><child link="tool"/><origin xyz="0 0 0.02" rpy="0 0 0.7"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="tool"/><child link="finger"/><origin xyz="0 0.02 0.06"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <joint name="twin_joint" type="prismatic">
    <parent link="tool"/><child link="twin"/><origin xyz="0 -0.02 0.06"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="j4" multiplier="0.01" offset="0.02"/>
  </joint>
</robot>
