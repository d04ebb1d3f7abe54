"""What can go wrong in prom_sim, each with a message that says what to do."""
from __future__ import annotations

from prom_common.errors import PromError


class SimError(PromError):
    """Base of prom_sim's errors."""


class PresetError(SimError):
    """An unknown preset or environment, or options a preset cannot honour."""


class OutputError(SimError):
    """The output folder cannot be created or written."""


class RenderError(SimError):
    """MuJoCo cannot render: no usable OpenGL backend (see prom_sim.gl)."""
