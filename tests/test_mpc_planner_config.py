"""ros2_ws/config/mpc_planner.yaml: every parameter it sets exists, has the right type, and passes validation; the
node starts with it. The launch file's sim:=true overrides match what prom_sim simulates."""
from __future__ import annotations

import ast

import yaml
from mpc_planner.config import PlannerConfig
from prom_common.params import from_values, param_fields
from prom_sim.robot import MAX_SPEED
from ros_harness import REPO, NodeProcess

CONFIG = REPO / 'ros2_ws' / 'config' / 'mpc_planner.yaml'
LAUNCH = REPO / 'ros2_ws' / 'launch' / 'prom_stack.launch.py'


def test_yaml_sets_every_parameter_to_a_valid_value():
    values = yaml.safe_load(CONFIG.read_text())['mpc_planner']['ros__parameters']
    assert set(values) == {f.name for f in param_fields(PlannerConfig)}
    from_values(PlannerConfig, values)   # raises ConfigError with the reason otherwise


def test_node_starts_with_the_yaml(probe):
    with NodeProcess('mpc_planner', args=['--ros-args', '--params-file', str(CONFIG)]) as node:
        assert probe.wait_until(lambda: 'mpc_planner' in probe.node_names() or not node.running(), timeout=30)
        assert node.running(), node.output()
        assert node.interrupt() == 0, node.output()


def test_launch_sim_branch_gives_the_planner_prom_sims_speed_limit_and_goal():
    tree = ast.parse(LAUNCH.read_text())
    [overrides] = [ast.literal_eval(node.value) for node in ast.walk(tree) if isinstance(node, ast.Assign)
                   and any(getattr(t, 'id', None) == 'SIM_PLANNER' for t in node.targets)]
    sim = yaml.safe_load((REPO / 'ros2_ws' / 'config' / 'prom_sim.yaml').read_text())['prom_sim']['ros__parameters']
    assert overrides['vx_max'] == MAX_SPEED          # faster plans than the simulator drives would be fiction
    assert overrides['goal_x'] == sim['goal_distance']
    values = yaml.safe_load(CONFIG.read_text())['mpc_planner']['ros__parameters']
    from_values(PlannerConfig, {**values, **overrides})
    nodes = [call for call in ast.walk(tree) if isinstance(call, ast.Call) and getattr(call.func, 'id', None) == 'Node']
    planners = [call for call in nodes
                if any(k.arg == 'package' and ast.literal_eval(k.value) == 'mpc_planner' for k in call.keywords)]
    used = [any(isinstance(n, ast.Name) and n.id == 'SIM_PLANNER' for n in ast.walk(call)) for call in planners]
    assert sorted(used) == [False, True]             # one planner for replay/camera, one with the sim overrides
