<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_testing</name>
  <version>0.1.0</version>
  <description>Test-only helpers of the PROM-Net stack: synthetic footage, a box-world camera and a copy-last fixture
    model. Nothing a robot runs depends on it.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>prom_common</exec_depend>
  <exec_depend>prom_predictor</exec_depend>
  <exec_depend>mpc_planner</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
