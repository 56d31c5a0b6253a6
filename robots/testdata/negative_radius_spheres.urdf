<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"/>
  <link name="l1">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><geometry><sphere radius="-0.02"/></geometry></collision>
  </link>
  <joint name="j1" type="fixed"><parent link="base"/><child link="l1"/></joint>
</robot>
