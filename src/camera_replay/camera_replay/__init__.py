"""Replays recorded footage (video files, image folders, ARM dataset folders, rosbag2) as a live
sensor_msgs/Image camera topic, and converts footage to rosbag2.
"""
