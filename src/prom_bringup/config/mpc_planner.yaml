# mpc_planner in the stack: only what differs from its config dataclass's defaults (every parameter: docs/mpc_planner.md).
# A critic's parameters nest under its name, e.g. `goal_angle: {enabled: false}`.
mpc_planner:
  ros__parameters:
    # a command one cycle after each prediction, not up to a control period later (scripts/bench/end_to_end.py)
    plan_on_prediction: true
