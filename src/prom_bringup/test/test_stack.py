"""The stack's one description: which nodes each set of launch arguments starts, with which parameters, and the
parameter files hold only valid values that differ from the defaults."""
from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest
import yaml
from prom_bringup.runner import command, parse
from prom_bringup.stack import ARGUMENTS, PROFILE_VARIABLES, camera_profile, nodes, resolve
from prom_common.errors import ConfigError
from prom_common.params import flatten, from_values, param_fields

HERE = Path(__file__).resolve().parents[1]
CONFIG = HERE / 'config'
CONFIGS = {'camera_replay': 'camera_replay.config:ReplayConfig',
           'prom_predictor': 'prom_predictor.config:PredictorConfig',
           'mpc_planner': 'mpc_planner.config:PlannerConfig',
           'prom_sim': 'prom_sim.config:SimNodeConfig'}


def _config_class(path: str) -> type:
    module, name = path.split(':')
    return getattr(importlib.import_module(module), name)


def _names(values: dict[str, str]) -> list[str]:
    return [n.name for n in nodes(values, CONFIG)]


def test_replay_predictor_planner_by_default_the_sim_in_place_of_the_replay_with_sim_true():
    assert _names({'source': 'data/x'}) == ['camera_replay', 'prom_predictor', 'mpc_planner']
    assert _names({'use_camera': 'false'}) == ['prom_predictor', 'mpc_planner']
    assert _names({'sim': 'true'}) == ['prom_sim', 'prom_predictor', 'mpc_planner']
    [replay, predictor, planner] = nodes({'source': 'data/x', 'model': 'm/card.json'}, CONFIG)
    assert replay.overrides == {'source': 'data/x', 'wait_for_subscribers': 1}   # prom_predictor misses no frame
    assert predictor.overrides == {'model': 'm/card.json'}
    assert planner.overrides == {} and planner.params_file == CONFIG / 'mpc_planner.yaml'


def test_the_camera_gets_the_camera_profile_where_the_stacks_own_profile_is_exported(monkeypatch):
    ours = {name: str(CONFIG / 'fastdds.xml') for name in PROFILE_VARIABLES}
    camera = dict.fromkeys(PROFILE_VARIABLES, str(CONFIG / 'fastdds_camera.xml'))
    assert (CONFIG / 'fastdds_camera.xml').is_file()
    assert camera_profile(CONFIG, ours) == camera
    assert camera_profile(CONFIG, {'FASTRTPS_DEFAULT_PROFILES_FILE': str(CONFIG / 'fastdds.xml')}) == camera
    assert camera_profile(CONFIG, {}) == {}, 'Fast DDS defaults stay the defaults'
    mine = {**ours, 'FASTRTPS_DEFAULT_PROFILES_FILE': '/etc/my_fastdds.xml'}
    assert camera_profile(CONFIG, mine) == {}, "a profile of the user's own is left alone"
    # only the camera's process: a segment holds what its publisher sends, the other nodes send small messages
    for name, path in ours.items():
        monkeypatch.setenv(name, path)
    replay, predictor, planner = nodes({'source': 'data/x'}, CONFIG)
    assert replay.env == camera and predictor.env == {} and planner.env == {}
    monkeypatch.setenv('FASTRTPS_DEFAULT_PROFILES_FILE', '/etc/my_fastdds.xml')
    assert nodes({'source': 'data/x'}, CONFIG)[0].env == {}


def test_sim_planner_follows_sim_time_and_drives_no_faster_than_the_simulated_robot():
    from mpc_planner.config import PlannerConfig
    from prom_sim.config import SimNodeConfig
    from prom_sim.robot import MAX_SPEED

    _, predictor, planner = nodes({'sim': 'TRUE'}, CONFIG)
    assert predictor.overrides == {'use_sim_time': True}
    assert planner.overrides == {'use_sim_time': True, 'vx_max': MAX_SPEED, 'goal_x': SimNodeConfig().goal_distance}
    from prom_common.params import from_values as check
    check(PlannerConfig, {k: v for k, v in planner.overrides.items() if k != 'use_sim_time'})
    assert planner.remaps == {'goal_pose': '/prom_sim/goal'}, "each episode's goal, in the odometry frame"
    assert nodes({}, CONFIG)[2].remaps == {}


def test_a_changed_sim_goal_distance_reaches_the_planner(tmp_path):
    for f in CONFIG.iterdir():
        (tmp_path / f.name).write_text(f.read_text())
    (tmp_path / 'prom_sim.yaml').write_text('prom_sim:\n  ros__parameters:\n    goal_distance: 5.0\n')
    assert nodes({'sim': 'true'}, tmp_path)[2].overrides['goal_x'] == 5.0


def test_bad_arguments_are_refused_with_the_reason():
    with pytest.raises(ConfigError, match="unknown argument 'sorce'"):
        resolve({'sorce': 'x'})
    with pytest.raises(ConfigError, match='not one of true, false'):
        resolve({'sim': 'yes'})
    with pytest.raises(ConfigError, match='not a whole number'):
        resolve({'wait_for_subscribers': '-1'})
    with pytest.raises(ConfigError, match='not name:=value'):
        parse(['source=x'])
    assert parse(['source:=a:=b', 'sim:=true']) == {'source': 'a:=b', 'sim': 'true'}


def test_the_runner_starts_what_ros2_run_would_with_the_file_and_overrides():
    [replay, *_] = nodes({'source': '123'}, CONFIG)
    cmd = command(replay)
    assert cmd[0].endswith('camera_replay/lib/camera_replay/node')
    assert cmd[1:] == ['--ros-args', '-r', '__node:=camera_replay', '--params-file', str(CONFIG / 'camera_replay.yaml'),
                       '-p', 'source:="123"', '-p', 'wait_for_subscribers:=1']   # "123" stays a string


@pytest.mark.parametrize('package', sorted(CONFIGS))
def test_each_parameter_file_sets_valid_values_that_differ_from_the_defaults(package):
    cls = _config_class(CONFIGS[package])
    # a group's parameters (a critic's `goal.cost_weight`) nest in YAML: dotted names, as rclpy reads them
    values = flatten(yaml.safe_load((CONFIG / f'{package}.yaml').read_text())[package]['ros__parameters'])
    fields = {f.name: f for f in param_fields(cls)}
    for name, value in values.items():
        assert name in fields, f'{package}.yaml sets {name}, which {cls.__name__} does not have'
        default = fields[name].default
        assert value != (list(default) if isinstance(default, tuple) else default), \
            f'{package}.yaml repeats the default of {name}: a changed default would be silently overridden'
    # ConfigError with the reason otherwise (camera_replay's source comes from the launch argument)
    from_values(cls, {**values, **({'source': 'footage'} if package == 'camera_replay' else {})})


def test_the_launch_file_takes_its_nodes_and_arguments_from_the_stack_description():
    tree = ast.parse((HERE / 'launch' / 'stack.launch.py').read_text())
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module == 'prom_bringup.stack'
                for a in n.names}
    assert imported == {'ARGUMENTS', 'nodes'}
    literals = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    assert not literals & {'camera_replay', 'prom_predictor', 'mpc_planner', 'prom_sim', *ARGUMENTS}
