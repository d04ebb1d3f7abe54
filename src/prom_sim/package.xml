<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo recreation of the PROM-Net paper's virtual setup: dataset generation in the ARM layout and a closed-loop benchmark environment.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- build: setup.py uses prom_common.entry_scripts -->
  <depend>prom_common</depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- MuJoCo has no rosdep key: `pip install mujoco` (requirements.txt pins it). -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
