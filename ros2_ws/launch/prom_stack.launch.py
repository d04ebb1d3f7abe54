"""The PROM-Net stack on a ROS 2 Jazzy install:  ros2 launch ros2_ws/launch/prom_stack.launch.py source:=<footage>

camera_replay (or your camera driver, with use_camera:=false) → prom_predictor → mpc_planner, each node with its
parameter file from ros2_ws/config/. `sim:=true` replaces the replay by the prom_sim closed-loop simulator (which
publishes the camera and /clock and takes /cmd_vel); the planner then gets prom_sim's speed limit and goal distance
(SIM_PLANNER; what multi-episode runs still lack is in docs/mpc_planner.md). Needs `launch` and `launch_ros`, which a
ROS install has; the PyPI wheels used by `make demo` do not, so scripts/demo.sh starts the same executables by path.
"""
from pathlib import Path

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import LaunchConfiguration, PythonExpression
from launch_ros.actions import Node

CONFIG = Path(__file__).resolve().parents[1] / 'config'
# mpc_planner overrides under sim:=true: prom_sim clips the ego's speed to 0.3 m/s (prom_sim.robot.MAX_SPEED), and its
# goal is goal_distance (config/prom_sim.yaml) ahead of the ego's start, sideways by up to ±0.3 m chosen per episode.
SIM_PLANNER = {'vx_max': 0.3, 'goal_x': 3.5, 'goal_y': 0.0}


def generate_launch_description() -> LaunchDescription:
    source = LaunchConfiguration('source')
    sim = LaunchConfiguration('sim')
    use_camera = LaunchConfiguration('use_camera')
    sim_time = PythonExpression(["'", sim, "' == 'true'"])
    replay_wanted = PythonExpression(["'", use_camera, "' == 'true' and '", sim, "' != 'true'"])
    return LaunchDescription([
        DeclareLaunchArgument('source', default_value='', description='Footage for camera_replay to play'),
        DeclareLaunchArgument('sim', default_value='false', description='Run the prom_sim closed loop instead'),
        DeclareLaunchArgument('use_camera', default_value='true',
                              description='Start camera_replay (false: a real camera driver publishes /camera/*)'),
        Node(package='camera_replay', executable='node', name='camera_replay', output='screen',
             parameters=[str(CONFIG / 'camera_replay.yaml'), {'source': source}],
             condition=IfCondition(replay_wanted)),
        Node(package='prom_sim', executable='node', name='prom_sim', output='screen',
             parameters=[str(CONFIG / 'prom_sim.yaml')], condition=IfCondition(sim)),
        Node(package='prom_predictor', executable='node', name='prom_predictor', output='screen',
             parameters=[str(CONFIG / 'prom_predictor.yaml'), {'use_sim_time': sim_time}]),
        Node(package='mpc_planner', executable='node', name='mpc_planner', output='screen',
             parameters=[str(CONFIG / 'mpc_planner.yaml')], condition=UnlessCondition(sim)),
        Node(package='mpc_planner', executable='node', name='mpc_planner', output='screen',
             parameters=[str(CONFIG / 'mpc_planner.yaml'), {'use_sim_time': True, **SIM_PLANNER}],
             condition=IfCondition(sim)),
    ])


