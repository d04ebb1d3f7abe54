"""The closed-loop benchmark: does planning on predicted frames beat simpler obstacle sources? (ROS-free)"""
