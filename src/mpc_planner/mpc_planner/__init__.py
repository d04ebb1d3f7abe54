"""Sampling-based MPC (MPPI, Nav2-style critics) that plans cmd_vel around obstacles predicted in future camera
frames.
"""
