<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>mpc_planner</name>
  <version>0.1.0</version>
  <description>Sampling-based MPC (MPPI, Nav2-style critics) that plans cmd_vel around obstacles predicted in future camera frames.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>prom_msgs</exec_depend>
  <!-- build: setup.py uses prom_common.entry_scripts -->
  <depend>prom_common</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
