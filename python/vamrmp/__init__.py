"""VA-MRMP from Python: SIMD multi-robot collision checking and planning.

    import vamrmp
    problem = vamrmp.scenario("cage-4").task(seed=1)
    result = vamrmp.plan(problem, planner="composite_rrt_connect", seed=1)
    assert result.solved and vamrmp.check_solution(problem, result.paths)

Everything is implemented in C++ (the compiled extension ``vamrmp._vamrmp``)
and documented in its docstrings: ``help(vamrmp.Team)``. Configurations and
paths are numpy float32 arrays: a path is one (T, dof) array per robot on the
1/128 time grid.
"""

from vamrmp._vamrmp import (  # noqa: F401  (the public API)
    Conflict,
    Environment,
    Mount,
    PathSet,
    PlanResult,
    Problem,
    RobotModel,
    Scenario,
    Team,
    check_solution,
    default_planner_params,
    flying_sphere,
    load_robot,
    mobile_sphere,
    panda,
    plan,
    planner_parameters,
    planners,
    robot_data_path,
    save_html,
    scenario,
    ur5,
    validation_backends,
)

__all__ = [
    "Conflict",
    "Environment",
    "Mount",
    "PathSet",
    "PlanResult",
    "Problem",
    "RobotModel",
    "Scenario",
    "Team",
    "check_solution",
    "default_planner_params",
    "flying_sphere",
    "load_robot",
    "mobile_sphere",
    "panda",
    "plan",
    "planner_parameters",
    "planners",
    "robot_data_path",
    "save_html",
    "scenario",
    "ur5",
    "validation_backends",
]
