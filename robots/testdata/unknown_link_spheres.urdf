<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"/>
  <link name="ghost"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="bg" type="fixed"><parent link="base"/><child link="ghost"/></joint>
</robot>
