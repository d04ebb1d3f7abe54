# mpc_planner in the stack: only what differs from its config dataclass's defaults (every parameter: docs/mpc_planner.md).
mpc_planner:
  ros__parameters: {}
