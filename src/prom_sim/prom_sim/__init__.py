"""MuJoCo recreation of the PROM-Net paper's virtual setup: dataset generation in the ARM layout and a closed-
loop benchmark environment.
"""
import prom_common  # noqa: F401 - first of all: a stop signal during the node's imports is kept (prom_common.signals)
from prom_sim.gl import use_offscreen_backend_if_headless

use_offscreen_backend_if_headless()  # before any module of the package imports mujoco
