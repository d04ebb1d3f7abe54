"""prom_sim picks MuJoCo's offscreen GL backend itself on a machine without a display, or says what to set."""
from __future__ import annotations

import os
import subprocess
import sys

from prom_sim.gl import HEADLESS_HINT, choose_backend, render_failure_hint


def test_headless_takes_egl_then_osmesa_and_leaves_a_users_choice_alone():
    both, osmesa_only = {'EGL': 'libEGL.so.1', 'OSMesa': 'libOSMesa.so.8'}.get, {'OSMesa': 'libOSMesa.so.8'}.get
    assert choose_backend({}, both) == 'egl'
    assert choose_backend({}, osmesa_only) == 'osmesa'
    assert choose_backend({}, lambda name: None) is None
    assert choose_backend({'MUJOCO_GL': 'osmesa'}, both) is None
    assert choose_backend({'DISPLAY': ':0'}, both) is None


def test_a_failed_renderer_says_in_one_line_what_to_set():
    assert HEADLESS_HINT in render_failure_hint({})
    assert 'MUJOCO_GL=egl' in render_failure_hint({'MUJOCO_GL': 'glfw'})
    assert '\n' not in render_failure_hint({})


def test_the_simulator_renders_without_a_display_and_without_mujoco_gl_set():
    env = {k: v for k, v in os.environ.items() if k not in ('MUJOCO_GL', 'DISPLAY', 'WAYLAND_DISPLAY')}
    code = ('from prom_sim.env import SimEnv, SimEnvConfig\n'
            'env = SimEnv(SimEnvConfig(width=32, height=24)); obs, _ = env.reset(seed=0); env.close()\n'
            'import os; print(os.environ["MUJOCO_GL"], obs.shape)')
    out = subprocess.run([sys.executable, '-c', code], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] in ('egl', 'osmesa')
