"""What the stack runs, in one place: the launch file and the `stack` runner both build their nodes from `nodes()`.

camera_replay (or a camera driver, with use_camera:=false) → prom_predictor → mpc_planner, each with its parameter
file from this package's config/. `sim:=true` replaces the replay by the prom_sim closed loop (camera, /clock, takes
/cmd_vel); the planner then follows simulated time, gets the simulator's speed limit and goal distance, and takes
each episode's goal from prom_sim/goal (in the odometry frame) on its goal_pose. Where the shell exports this
package's Fast DDS profile (config/fastdds.xml, as scripts/env.sh does), camera_replay gets the camera's
(config/fastdds_camera.xml: a shared-memory segment that holds 24 whole 1280×720 frames; fastdds_camera.xml says
why), and a profile of the user's own is left alone.
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from prom_common.errors import ConfigError

PACKAGE = 'prom_bringup'


@dataclass(frozen=True)
class Argument:
    default: str
    description: str
    choices: tuple[str, ...] = ()


ARGUMENTS: dict[str, Argument] = {
    'source': Argument('', 'Footage for camera_replay to play: video, image folder, ARM folder or rosbag2'),
    'sim': Argument('false', 'Run the prom_sim closed loop instead of the replay', ('true', 'false')),
    'use_camera': Argument('true', 'Start camera_replay (false: a camera driver publishes /camera/*)',
                           ('true', 'false')),
    'model': Argument('', "prom_predictor's model card ('' = the shipped model)"),
    'wait_for_subscribers': Argument('1', 'camera_replay holds its first frame until this many subscribers match '
                                          '/camera/image_raw (1: prom_predictor; more for your own listeners)'),
}


@dataclass(frozen=True)
class NodeSpec:
    """One node of the stack: `ros2 run <package> <executable>` named `name`, its YAML, then `overrides` on top,
    topic remappings (from → to), and environment variables its process gets on top of the shell's."""

    package: str
    executable: str
    name: str
    params_file: Path
    overrides: dict[str, Any] = field(default_factory=dict)
    remaps: dict[str, str] = field(default_factory=dict)
    env: dict[str, str] = field(default_factory=dict)


def config_dir() -> Path:
    """This package's installed config/ (share/prom_bringup/config)."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory(PACKAGE)) / 'config'


PROFILE_VARIABLES = ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE')   # Fast DDS 2.x, 3.x


def camera_profile(config: Path, environ: Mapping[str, str] = os.environ) -> dict[str, str]:
    """The environment that gives the camera's process config/fastdds_camera.xml where `environ` exports this
    package's config/fastdds.xml (a segment belongs to its publisher: only the camera's needs to be large); {} where
    it exports none, or a profile of the user's own."""
    exported = {Path(environ[name]).resolve() for name in PROFILE_VARIABLES if environ.get(name)}
    if exported != {(config / 'fastdds.xml').resolve()}:
        return {}
    return dict.fromkeys(PROFILE_VARIABLES, str(config / 'fastdds_camera.xml'))


def resolve(values: Mapping[str, str]) -> dict[str, str]:
    """Launch arguments given as name → text, completed with the defaults; ConfigError for an unknown name or a value
    outside an argument's choices."""
    unknown = sorted(set(values) - set(ARGUMENTS))
    if unknown:
        raise ConfigError(f"unknown argument {unknown[0]!r} (the stack takes {', '.join(ARGUMENTS)})")
    out = {name: str(values.get(name, a.default)) for name, a in ARGUMENTS.items()}
    for name, a in ARGUMENTS.items():
        if a.choices and out[name].lower() not in a.choices:
            raise ConfigError(f"{name}:={out[name]} is not one of {', '.join(a.choices)}")
        out[name] = out[name].lower() if a.choices else out[name]
    if not out['wait_for_subscribers'].isdigit():
        raise ConfigError(f"wait_for_subscribers:={out['wait_for_subscribers']} is not a whole number >= 0")
    return out


def _yaml_parameters(path: Path, node: str) -> dict[str, Any]:
    doc = yaml.safe_load(path.read_text()) or {}
    return dict((doc.get(node) or {}).get('ros__parameters') or {})


def sim_planner_overrides(config: Path) -> dict[str, Any]:
    """What the planner needs to plan for the simulated robot: no faster than prom_sim drives it, towards the goal
    prom_sim sets (goal_distance ahead of the ego's start; sideways by up to ±0.3 m, chosen per episode)."""
    from prom_sim.config import SimNodeConfig
    from prom_sim.robot import MAX_SPEED

    sim = _yaml_parameters(config / 'prom_sim.yaml', 'prom_sim')
    return {'vx_max': MAX_SPEED, 'goal_x': float(sim.get('goal_distance', SimNodeConfig().goal_distance))}


def nodes(values: Mapping[str, str], config: Path | None = None) -> list[NodeSpec]:
    """The nodes the stack starts for these launch arguments."""
    args = resolve(values)
    config = config or config_dir()
    sim = args['sim'] == 'true'

    def spec(package: str, overrides: dict[str, Any] | None = None, remaps: dict[str, str] | None = None,
             env: dict[str, str] | None = None) -> NodeSpec:
        return NodeSpec(package, 'node', package, config / f'{package}.yaml', overrides or {}, remaps or {},
                        env or {})

    out = []
    if sim:
        out.append(spec('prom_sim'))
    elif args['use_camera'] == 'true':
        replay: dict[str, Any] = {'source': args['source']} if args['source'] else {}
        out.append(spec('camera_replay', {**replay, 'wait_for_subscribers': int(args['wait_for_subscribers'])},
                        env=camera_profile(config)))
    predictor: dict[str, Any] = {'model': args['model']} if args['model'] else {}
    out.append(spec('prom_predictor', {**predictor, **({'use_sim_time': True} if sim else {})}))
    if sim:   # each episode's goal, in the odometry frame, as prom_sim sets it
        out.append(spec('mpc_planner', {'use_sim_time': True, **sim_planner_overrides(config)},
                        {'goal_pose': '/prom_sim/goal'}))
    else:
        out.append(spec('mpc_planner'))
    return out
