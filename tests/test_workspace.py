"""The workspace as a ROS 2 user meets it: colcon sees every package with its ROS build type, `ros2 run` targets exist,
and every node starts, joins the graph and exits cleanly on Ctrl-C."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from prom_testing.harness import NodeProcess, executable

REPO = Path(__file__).resolve().parents[1]

PACKAGES = {
    'prom_msgs': 'ros.ament_cmake',
    'prom_common': 'ros.ament_python',
    'camera_replay': 'ros.ament_python',
    'prom_predictor': 'ros.ament_python',
    'mpc_planner': 'ros.ament_python',
    'prom_sim': 'ros.ament_python',
    'prom_bench': 'ros.ament_python',
    'prom_bringup': 'ros.ament_python',
    'prom_testing': 'ros.ament_python',
}

# package -> (node name in the graph, parameters it needs to start)
NODES: dict[str, tuple[str, dict]] = {
    'camera_replay': ('camera_replay', {'source': REPO / 'src/camera_replay/test/data/images', 'loop': True}),
    'prom_predictor': ('prom_predictor', {}),
    'mpc_planner': ('mpc_planner', {}),
    'prom_sim': ('prom_sim', {'width': 64, 'height': 48}),
}


def test_colcon_sees_every_package_with_its_ros_build_type():
    out = subprocess.run(['colcon', 'list'], cwd=REPO / 'ros2_ws', capture_output=True, text=True,
                         env=os.environ.copy(), check=True).stdout
    found = {line.split('\t')[0]: line.split('\t')[2].strip('()') for line in out.splitlines() if line}
    assert found == PACKAGES


@pytest.mark.parametrize('package', sorted(NODES))
def test_node_starts_joins_graph_and_exits_cleanly_on_sigint(package, probe):
    name, params = NODES[package]
    assert os.access(executable(package), os.X_OK)
    with NodeProcess(package, params=params) as node:
        joined = probe.wait_until(lambda: name in probe.node_names() or not node.running(), timeout=30)
        assert node.running(), f'{package} node exited early:\n{node.output()}'
        assert joined, f'{package} node never appeared in the ROS graph:\n{node.output()}'
        assert node.interrupt() == 0, node.output()
