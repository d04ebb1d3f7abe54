# prom_predictor in the stack: only what differs from its config dataclass's defaults (every parameter: docs/prom_predictor.md).
# No model file, optical-flow extrapolation instead: `backend: optical_flow` (its frames: the model_free.* parameters).
# A camera that publishes sensor_msgs/CompressedImage only (camera/image_raw/compressed): replace {} by
#   image_transport: compressed
prom_predictor:
  ros__parameters: {}
