"""Replays recorded footage (video files, image folders, ARM dataset folders, rosbag2) as a live
sensor_msgs/Image camera topic, and converts footage to rosbag2.
"""
import prom_common  # noqa: F401 - first of all: a stop signal during the node's imports is kept (prom_common.signals)
