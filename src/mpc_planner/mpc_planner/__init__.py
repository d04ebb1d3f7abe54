"""Sampling-based MPC (MPPI, Nav2-style critics) that plans cmd_vel around obstacles predicted in future camera
frames.
"""
import prom_common  # noqa: F401 - first of all: a stop signal during the node's imports is kept (prom_common.signals)
