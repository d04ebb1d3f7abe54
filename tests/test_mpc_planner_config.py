"""ros2_ws/config/mpc_planner.yaml: every parameter it sets exists, has the right type, and passes validation; the
node starts with it."""
from __future__ import annotations

import yaml
from mpc_planner.config import PlannerConfig
from prom_common.params import from_values, param_fields
from ros_harness import REPO, NodeProcess

CONFIG = REPO / 'ros2_ws' / 'config' / 'mpc_planner.yaml'


def test_yaml_sets_every_parameter_to_a_valid_value():
    values = yaml.safe_load(CONFIG.read_text())['mpc_planner']['ros__parameters']
    assert set(values) == {f.name for f in param_fields(PlannerConfig)}
    from_values(PlannerConfig, values)   # raises ConfigError with the reason otherwise


def test_node_starts_with_the_yaml(probe):
    with NodeProcess('mpc_planner', args=['--ros-args', '--params-file', str(CONFIG)]) as node:
        assert probe.wait_until(lambda: 'mpc_planner' in probe.node_names() or not node.running(), timeout=30)
        assert node.running(), node.output()
        assert node.interrupt() == 0, node.output()
