<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_common</name>
  <version>0.1.0</version>
  <description>What every node of the PROM-Net stack shares: one configuration path (dataclass to ROS parameters with
    descriptors and validation), the Jazzy node runner, command-line error handling, the pinhole camera model, image
    encodings, stamps, and the footage reader (videos, image folders, rosbag2 raw or compressed).</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <!-- rosbags (pure-Python rosbag2 reader/writer, for bags.py) has no rosdep key: it comes from pip
       (requirements.txt) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
