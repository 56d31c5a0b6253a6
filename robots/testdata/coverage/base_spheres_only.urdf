<?xml version="1.0"?>
<!-- Spheres for arm.urdf's base only: "tip" has a mesh but no sphere. -->
<robot name="coverage_arm">
  <link name="base">
    <collision><geometry><sphere radius="0.2"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
</robot>
