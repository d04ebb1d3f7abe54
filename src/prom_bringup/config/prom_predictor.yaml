# prom_predictor in the stack: only what differs from its config dataclass's defaults (every parameter: docs/prom_predictor.md).
# No model file, optical-flow extrapolation instead: `backend: optical_flow` (its frames: the model_free.* parameters).
# A camera that publishes sensor_msgs/CompressedImage only (camera/image_raw/compressed): replace {} by
#   image_transport: compressed
# A model conditioned on the robot's motion (`model:=` an ego-motion-aware card) also reads odom, mpc/velocity_plan and,
# to warp through the ground plane, camera/camera_info with the camera's mounting: camera_height, camera_pitch,
# camera_x_offset, the same parameters as mpc_planner's (defaults: prom_sim's camera); set them here and there alike.
prom_predictor:
  ros__parameters: {}
