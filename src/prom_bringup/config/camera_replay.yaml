# camera_replay in the stack: only what differs from ReplayConfig's defaults (every parameter: docs/camera_replay.md).
# `source` and `wait_for_subscribers` come from the launch arguments of the same names.
camera_replay:
  ros__parameters: {}
