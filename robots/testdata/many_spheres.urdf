<?xml version="1.0"?>
<!-- A column and a boom of 35 spheres each: loaded with max_group_spheres = 1
     it has 71 groups and 1225 self-collision group pairs, more than the 64
     the collision kernels list at a time, so their chunked paths are tested
     (robots/collision_test). The boom folds down onto the column. -->
<robot name="many_spheres">
  <link name="world"/>
  <link name="column">
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.000"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.020"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.040"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.060"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.080"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.100"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.120"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.140"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.160"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.180"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.200"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.220"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.240"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.260"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.280"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.300"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.320"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.340"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.360"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.380"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.400"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.420"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.440"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.460"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.480"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.500"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.520"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.540"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.560"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.580"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.600"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.620"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.640"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.660"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0 0 0.680"/></collision>
  </link>
  <link name="turret">
    <collision><geometry><sphere radius="0.05"/></geometry><origin xyz="0 0 0"/></collision>
  </link>
  <link name="boom">
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.100 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.120 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.140 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.160 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.180 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.200 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.220 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.240 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.260 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.280 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.300 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.320 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.340 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.360 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.380 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.400 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.420 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.440 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.460 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.480 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.500 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.520 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.540 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.560 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.580 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.600 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.620 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.640 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.660 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.680 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.700 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.720 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.740 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.760 0 0"/></collision>
    <collision><geometry><sphere radius="0.03"/></geometry><origin xyz="0.780 0 0"/></collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="column"/><origin xyz="0 0 0"/>
  </joint>
  <joint name="yaw" type="revolute">
    <parent link="column"/><child link="turret"/><origin xyz="0 0 0.75"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="turret"/><child link="boom"/><origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="2.6" effort="1" velocity="1"/>
  </joint>
</robot>
