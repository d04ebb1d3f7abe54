# prom_sim in the stack: only what differs from its config dataclass's defaults (every parameter: docs/prom_sim.md).
prom_sim:
  ros__parameters: {}
