<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_bringup</name>
  <version>0.1.0</version>
  <description>The PROM-Net stack as a whole: its launch file, its parameter files, and `stack`, a runner for machines
    without `ros2 launch` that starts the same nodes from the same description.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- build: setup.py uses prom_common.entry_scripts -->
  <depend>prom_common</depend>
  <exec_depend>camera_replay</exec_depend>
  <exec_depend>prom_predictor</exec_depend>
  <exec_depend>mpc_planner</exec_depend>
  <exec_depend>prom_sim</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- for `ros2 launch prom_bringup stack.launch.py` (a ROS install has them; the PyPI wheels do not) -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
