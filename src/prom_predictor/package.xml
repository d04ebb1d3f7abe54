<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>prom_predictor</name>
  <version>0.1.0</version>
  <description>PROM-Net: a light ConvLSTM encoder-decoder that predicts the next frames of a camera stream; model, training, evaluation, export and the ROS node.</description>
  <maintainer email="maintainers@prom-net.dev">PROM-Net stack maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>prom_msgs</exec_depend>
  <!-- build: setup.py uses prom_common.entry_scripts -->
  <depend>prom_common</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <!-- not in rosdep: onnxruntime, torch (CPU 2.13.0) and safetensors come from pip (requirements.txt) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
