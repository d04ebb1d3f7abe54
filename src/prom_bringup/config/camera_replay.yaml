# camera_replay in the stack: only what differs from ReplayConfig's defaults (every parameter: docs/camera_replay.md).
# `source` and `wait_for_subscribers` come from the launch arguments of the same names.
# A robot's bag of sensor_msgs/CompressedImage (<ns>/image_raw/compressed) plays decoded on camera/image_raw; to
# also publish the compressed messages as recorded on camera/image_raw/compressed, replace {} by
#   republish_compressed: true
camera_replay:
  ros__parameters: {}
