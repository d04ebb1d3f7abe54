"""MuJoCo recreation of the PROM-Net paper's virtual setup: dataset generation in the ARM layout and a closed-
loop benchmark environment.
"""
from prom_sim.gl import use_offscreen_backend_if_headless

use_offscreen_backend_if_headless()  # before any module of the package imports mujoco
