# A VA-MRMP planning problem (problems/problem_file.h).
robots:
  - model: panda
    base: {position: [0.600000024, 0, 0], orientation: [0, 0, 1, -4.37113883e-08]}
    start: [2.50276923, 0.417763114, -2.02811027, -2.43419862, 0.649464846, 1.77995181, 2.31206059]
    goal: [-2.06130815, 1.15073979, 1.80480361, -2.33947325, -0.338867426, 0.797997475, -2.1534307]
  - model: panda
    base: {position: [-0.600000024, -5.24536681e-08, 0], orientation: [0, 0, 8.74227766e-08, 1]}
    start: [-1.20581126, -0.156608105, 2.00420547, -2.25128126, -0.966969728, 0.383058697, 1.04325747]
    goal: [-2.36254549, 0.316565394, 2.72441792, -1.1291337, -0.221641541, 0.103809267, 1.4760592]
  - model: panda
    base: {position: [-2.6226834e-08, 0.600000024, 1.79999995], orientation: [0.707106785, -0.707106777, 3.09086189e-08, -3.09086193e-08]}
    start: [0.0678911209, 1.53764236, -2.75302434, -0.90057826, -1.01167893, 2.32607484, 1.97227788]
    goal: [-1.0092566, -0.90394634, 0.708320141, -1.92089522, 1.43881345, 3.04002142, -2.25762868]
  - model: panda
    base: {position: [7.15492865e-09, -0.600000024, 1.79999995], orientation: [0.707106662, 0.707106901, -3.09086243e-08, -3.09086139e-08]}
    start: [-1.4673171, -1.19230938, 0.853767395, -1.27035689, -1.99309111, 1.7457056, 1.04616666]
    goal: [-0.585883379, 0.137976408, 1.10967183, -0.870451927, 1.62812734, 0.988381803, -2.78554296]
world:
  collision_objects:
    - id: cylinder0
      primitives: [{type: cylinder, dimensions: [1.79999995, 0.0250000004]}]
      primitive_poses: [{position: [0.474999994, 0.474999994, 0.899999976], orientation: [0, 0, 0, 1]}]
    - id: cylinder1
      primitives: [{type: cylinder, dimensions: [1.79999995, 0.0250000004]}]
      primitive_poses: [{position: [-0.474999994, 0.474999994, 0.899999976], orientation: [0, 0, 0, 1]}]
    - id: cylinder2
      primitives: [{type: cylinder, dimensions: [1.79999995, 0.0250000004]}]
      primitive_poses: [{position: [-0.474999994, -0.474999994, 0.899999976], orientation: [0, 0, 0, 1]}]
    - id: cylinder3
      primitives: [{type: cylinder, dimensions: [1.79999995, 0.0250000004]}]
      primitive_poses: [{position: [0.474999994, -0.474999994, 0.899999976], orientation: [0, 0, 0, 1]}]
    - id: cylinder4
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0, 0.474999994, 0.200000003], orientation: [-0, -0.707106781, 0, 0.707106781]}]
    - id: cylinder5
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [-0.474999994, 0, 0.200000003], orientation: [0.707106781, 0, 0, 0.707106781]}]
    - id: cylinder6
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0, -0.474999994, 0.200000003], orientation: [0, 0.707106781, 0, 0.707106781]}]
    - id: cylinder7
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0.474999994, 0, 0.200000003], orientation: [-0.707106781, 0, 0, 0.707106781]}]
    - id: cylinder8
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0, 0.474999994, 1.60000002], orientation: [-0, -0.707106781, 0, 0.707106781]}]
    - id: cylinder9
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [-0.474999994, 0, 1.60000002], orientation: [0.707106781, 0, 0, 0.707106781]}]
    - id: cylinder10
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0, -0.474999994, 1.60000002], orientation: [0, 0.707106781, 0, 0.707106781]}]
    - id: cylinder11
      primitives: [{type: cylinder, dimensions: [0.949999988, 0.0199999996]}]
      primitive_poses: [{position: [0.474999994, 0, 1.60000002], orientation: [-0.707106781, 0, 0, 0.707106781]}]
