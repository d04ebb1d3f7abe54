<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>camera_replay</name>
  <version>0.1.0</version>
  <description>Replays recorded footage (video files, image folders, ARM dataset folders, rosbag2) as a live sensor_msgs/Image camera topic, and converts footage to rosbag2.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- build: setup.py uses prom_common.entry_scripts -->
  <depend>prom_common</depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <!-- rosbags (pure-Python rosbag2 reader/writer) has no rosdep key: it comes from pip (requirements.txt) -->

  <test_depend>prom_testing</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
