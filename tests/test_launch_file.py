"""The launch file for ROS 2 installs names only executables and parameter files that exist in this workspace.

`launch` is not on PyPI, so the file cannot be run here; this checks what can be checked without it."""
from __future__ import annotations

import ast
from pathlib import Path

from ros_harness import REPO, executable

LAUNCH = REPO / 'ros2_ws' / 'launch' / 'prom_stack.launch.py'


def _node_calls() -> list[dict[str, ast.expr]]:
    tree = ast.parse(LAUNCH.read_text())
    return [{k.arg: k.value for k in call.keywords if k.arg}
            for call in ast.walk(tree)
            if isinstance(call, ast.Call) and getattr(call.func, 'id', None) == 'Node']


def test_every_launched_node_is_built_and_has_its_parameter_file():
    calls = _node_calls()
    assert {ast.literal_eval(c['package']) for c in calls} == {'camera_replay', 'prom_sim', 'prom_predictor',
                                                                'mpc_planner'}
    for c in calls:
        package, name = ast.literal_eval(c['package']), ast.literal_eval(c['executable'])
        assert executable(package, name).is_file()
        assert (Path(REPO) / 'ros2_ws' / 'config' / f'{package}.yaml').is_file()
