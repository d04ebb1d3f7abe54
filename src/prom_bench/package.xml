<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_bench</name>
  <version>0.1.0</version>
  <description>The closed-loop benchmark of the PROM-Net stack (ROS-free): seeded scenario families in prom_sim's
    SimEnv, obstacle-source policies around mpc_planner's MpcPlanner, episodes, Wilson intervals and reports.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>prom_common</exec_depend>
  <exec_depend>prom_sim</exec_depend>
  <exec_depend>prom_predictor</exec_depend>
  <exec_depend>mpc_planner</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
