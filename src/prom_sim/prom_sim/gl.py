"""MuJoCo's offscreen GL backend, chosen before mujoco is imported when the user has chosen none.

MuJoCo reads MUJOCO_GL once, on import; unset, it tries GLFW, which needs a display. Headless (no DISPLAY or
WAYLAND_DISPLAY: a robot over ssh, CI) prom_sim takes EGL if libEGL is installed, else OSMesa; with neither,
`HEADLESS_HINT` is the one line that says what to set or install.
"""
from __future__ import annotations

import ctypes.util
import os
from collections.abc import Callable, MutableMapping

OFFSCREEN = (('egl', 'EGL'), ('osmesa', 'OSMesa'))   # MUJOCO_GL value, library it needs, in order of preference
HEADLESS_HINT = ('no display and MUJOCO_GL is not set: set MUJOCO_GL=egl (Debian: apt-get install libegl1) or '
                 'MUJOCO_GL=osmesa (apt-get install libosmesa6)')


def headless(environ: MutableMapping[str, str]) -> bool:
    return not (environ.get('DISPLAY') or environ.get('WAYLAND_DISPLAY'))


def choose_backend(environ: MutableMapping[str, str],
                   find_library: Callable[[str], str | None] = ctypes.util.find_library) -> str | None:
    """The MUJOCO_GL value to use: None when the user set one, a display exists, or no offscreen library is found."""
    if environ.get('MUJOCO_GL') or not headless(environ):
        return None
    return next((backend for backend, library in OFFSCREEN if find_library(library)), None)


def use_offscreen_backend_if_headless(environ: MutableMapping[str, str] = os.environ) -> None:
    backend = choose_backend(environ)
    if backend is not None:
        environ['MUJOCO_GL'] = backend


def render_failure_hint(environ: MutableMapping[str, str] = os.environ) -> str:
    """What to add to a failure to create MuJoCo's renderer: the setting or library that is missing."""
    backend = environ.get('MUJOCO_GL', '')
    if headless(environ) and backend not in dict(OFFSCREEN):
        return f' ({HEADLESS_HINT})' if not backend else \
            f' (MUJOCO_GL={backend!r} needs a display; {HEADLESS_HINT.split(": ", 1)[1]})'
    return f' (MUJOCO_GL={backend!r}: is its library installed?)'
