# A VA-MRMP planning problem (problems/problem_file.h).
robots:
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [-3, -3]
    goal: [-3, 3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [-1, -3]
    goal: [-1, 3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [1, -3]
    goal: [1, 3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [3, -3]
    goal: [3, 3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [-3, 3]
    goal: [-3, -3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [-1, 3]
    goal: [-1, -3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [1, 3]
    goal: [1, -3]
  - model: mobile_sphere
    radius: 0.25
    lower: [-5, -5]
    upper: [5, 5]
    base: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
    start: [3, 3]
    goal: [3, -3]
world:
  collision_objects: []
