# prom_predictor in the stack: only what differs from its config dataclass's defaults (every parameter: docs/prom_predictor.md).
prom_predictor:
  ros__parameters: {}
