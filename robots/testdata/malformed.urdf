<?xml version="1.0"?>
<robot name="broken">
  <link name="a">
    <collision><geometry><sphere radius="0.1"/></geometry>
</robot>
