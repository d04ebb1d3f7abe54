"""The PROM-Net stack on a ROS 2 install:  ros2 launch prom_bringup stack.launch.py source:=<footage>  (or sim:=true)

The nodes come from prom_bringup.stack, the description `ros2 run prom_bringup stack` runs too.
"""
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from prom_bringup.stack import ARGUMENTS, nodes


def _nodes(context, *args, **kwargs):
    values = {name: LaunchConfiguration(name).perform(context) for name in ARGUMENTS}
    return [Node(package=n.package, executable=n.executable, name=n.name, output='screen',
                 parameters=[str(n.params_file), n.overrides],
                 remappings=list(n.remaps.items()), additional_env=n.env) for n in nodes(values)]


def generate_launch_description() -> LaunchDescription:
    return LaunchDescription([
        *(DeclareLaunchArgument(name, default_value=a.default, description=a.description)
          for name, a in ARGUMENTS.items()),
        OpaqueFunction(function=_nodes),
    ])
