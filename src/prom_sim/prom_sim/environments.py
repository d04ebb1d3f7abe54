"""The look of each environment: floor texture, lights, background props, mover colours, clutter, motion jitter.

A registry keyed by name (`ENVIRONMENTS`). `sim_lab` recreates the paper's Gazebo setup (plain grey ground, daylight);
the other four are modelled on the ARM dataset's environments. Textures are made here with numpy from a fixed
per-environment seed, so an environment looks the same in every video (as a real place does) and every run.
"""
from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np

from .errors import PresetError

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Light:
    pos: tuple[float, float, float]
    dir: tuple[float, float, float] = (0.0, 0.0, -1.0)
    diffuse: tuple[float, float, float] = (0.6, 0.6, 0.6)
    kind: str = 'directional'  # 'directional' | 'spot'
    castshadow: bool = False
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    cutoff: float = 60.0


@dataclass(frozen=True)
class Prop:
    """A static box in the background (pillar, wall, kerb); never in the movers' way."""
    pos: tuple[float, float, float]
    size: tuple[float, float, float]  # half-sizes
    rgba: RGBA
    emission: float = 0.0  # self-lit (a lit window wall at night)


@dataclass(frozen=True)
class EnvironmentStyle:
    name: str
    floor_texture: Callable[[np.random.Generator], np.ndarray]  # -> (S, S, 3) uint8 RGB
    floor_tile_m: float  # one texture repeat covers this many metres
    sky: tuple[tuple[float, float, float], tuple[float, float, float]]
    ambient: tuple[float, float, float]
    headlight: tuple[float, float, float]
    lights: tuple[Light, ...]
    mover_rgba: RGBA  # chosen to contrast in luminance with the floor (the predictor sees grey frames)
    mover_accent_rgba: RGBA
    props: tuple[Prop, ...] = ()
    shadows: bool = False
    clutter: int = 0  # small moving debris (mocap bodies)
    motion_jitter: float = 0.0  # std of multiplicative noise on the mover's wheel speeds
    description: str = ''
    texture_size: int = field(default=512)

    def texture_png(self) -> bytes:
        seed = int.from_bytes(hashlib.sha256(self.name.encode()).digest()[:4], 'little')
        rgb = self.floor_texture(np.random.default_rng(seed))
        ok, png = cv2.imencode('.png', cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        assert ok
        return png.tobytes()


# ---- textures ---------------------------------------------------------------------------------------------------

def _smooth_noise(rng: np.random.Generator, size: int, cells: int) -> np.ndarray:
    """Tileable value noise in [0, 1]: random values on a cells×cells grid, upsampled smoothly with wrap-around."""
    grid = rng.random((cells, cells)).astype(np.float32)
    tiled = np.tile(grid, (3, 3))
    big = cv2.resize(tiled, (3 * size, 3 * size), interpolation=cv2.INTER_CUBIC)
    return np.clip(big[size:2 * size, size:2 * size], 0.0, 1.0)


def _to_rgb(grey: np.ndarray, tint: tuple[float, float, float]) -> np.ndarray:
    rgb = np.clip(grey[..., None] * np.asarray(tint, dtype=np.float32)[None, None, :], 0.0, 1.0)
    return (rgb * 255.0 + 0.5).astype(np.uint8)


def _lab_floor(rng: np.random.Generator) -> np.ndarray:
    s = 512
    g = 0.72 + 0.03 * _smooth_noise(rng, s, 16)
    g[::128, :] = 0.6  # faint 1 m grid as on Gazebo's ground plane
    g[:, ::128] = 0.6
    return _to_rgb(g, (1.0, 1.0, 1.0))


def _atrium_floor(rng: np.random.Generator) -> np.ndarray:
    s = 512
    g = 0.78 + 0.05 * _smooth_noise(rng, s, 8) + 0.02 * _smooth_noise(rng, s, 64)
    return _to_rgb(g, (1.0, 0.96, 0.88))  # polished beige stone


def _night_floor(rng: np.random.Generator) -> np.ndarray:
    s = 512
    g = 0.62 + 0.06 * _smooth_noise(rng, s, 8) + 0.03 * _smooth_noise(rng, s, 64)
    return _to_rgb(g, (1.0, 0.96, 0.88))


def _pavement_floor(rng: np.random.Generator) -> np.ndarray:
    s = 512
    g = 0.80 + 0.06 * _smooth_noise(rng, s, 128)
    tile = 64  # 8×8 tiles per texture repeat
    g[::tile, :] = 0.55
    g[1::tile, :] = 0.55
    g[:, ::tile] = 0.55
    g[:, 1::tile] = 0.55
    # Tree-canopy shadows baked into the ground: large soft dark blobs.
    canopy = _smooth_noise(rng, s, 6) * 0.7 + _smooth_noise(rng, s, 24) * 0.3
    shade = np.clip((canopy - 0.55) * 6.0, 0.0, 1.0)
    g = g * (1.0 - 0.45 * shade)
    return _to_rgb(g, (1.0, 0.97, 0.93))


def _asphalt_floor(rng: np.random.Generator) -> np.ndarray:
    s = 512
    grain = rng.random((s, s)).astype(np.float32)
    g = 0.22 + 0.10 * grain + 0.06 * _smooth_noise(rng, s, 16)
    g[:, 250:262] = 0.85  # a painted runway line
    return _to_rgb(g, (1.0, 1.0, 1.02))


# ---- the registry -------------------------------------------------------------------------------------------------

_DARK_MOVER: RGBA = (0.08, 0.08, 0.09, 1.0)
_DARK_ACCENT: RGBA = (0.15, 0.12, 0.10, 1.0)
_BRIGHT_MOVER: RGBA = (0.95, 0.90, 0.55, 1.0)
_BRIGHT_ACCENT: RGBA = (1.0, 1.0, 1.0, 1.0)

ENVIRONMENTS: dict[str, EnvironmentStyle] = {
    'sim_lab': EnvironmentStyle(
        name='sim_lab', floor_texture=_lab_floor, floor_tile_m=4.0,
        sky=((0.75, 0.80, 0.88), (0.55, 0.62, 0.72)), ambient=(0.35, 0.35, 0.35), headlight=(0.25, 0.25, 0.25),
        lights=(Light(pos=(0.0, 0.0, 6.0), dir=(0.3, 0.2, -1.0), diffuse=(0.6, 0.6, 0.6)),),
        mover_rgba=_DARK_MOVER, mover_accent_rgba=_DARK_ACCENT,
        description="the paper's virtual setup: Gazebo-like grey ground plane with a 1 m grid, daylight"),
    'atrium_day': EnvironmentStyle(
        name='atrium_day', floor_texture=_atrium_floor, floor_tile_m=3.0,
        sky=((0.95, 0.95, 0.97), (0.85, 0.86, 0.90)), ambient=(0.45, 0.45, 0.45), headlight=(0.25, 0.25, 0.25),
        lights=(Light(pos=(1.0, 0.0, 8.0), dir=(0.0, 0.0, -1.0), diffuse=(0.45, 0.45, 0.45)),),
        mover_rgba=_DARK_MOVER, mover_accent_rgba=(0.55, 0.10, 0.08, 1.0),
        props=(Prop((5.0, 2.5, 1.5), (0.25, 0.25, 1.5), (0.90, 0.90, 0.88, 1.0)),
               Prop((5.0, -2.5, 1.5), (0.25, 0.25, 1.5), (0.90, 0.90, 0.88, 1.0)),
               Prop((7.0, 0.0, 1.5), (0.1, 6.0, 1.5), (0.80, 0.82, 0.85, 1.0))),
        description='atrium in daylight: smooth bright floor, bright diffuse light, pillars and a glass wall'),
    'atrium_night': EnvironmentStyle(
        name='atrium_night', floor_texture=_night_floor, floor_tile_m=3.0,
        sky=((0.08, 0.08, 0.12), (0.03, 0.03, 0.05)), ambient=(0.22, 0.22, 0.24), headlight=(0.06, 0.06, 0.06),
        lights=(Light(pos=(1.2, 1.5, 2.6), dir=(0.0, -0.3, -1.0), diffuse=(0.55, 0.50, 0.40), kind='spot',
                      castshadow=True, cutoff=70.0, attenuation=(0.6, 0.05, 0.0)),
                Light(pos=(2.2, -1.2, 2.6), dir=(-0.2, 0.3, -1.0), diffuse=(0.35, 0.35, 0.40), kind='spot',
                      castshadow=True, cutoff=70.0, attenuation=(0.6, 0.05, 0.0)),
                Light(pos=(0.3, -0.2, 2.8), dir=(0.3, 0.0, -1.0), diffuse=(0.20, 0.20, 0.22), kind='spot',
                      castshadow=False, cutoff=80.0),
                Light(pos=(3.5, 0.5, 2.8), dir=(0.0, 0.0, -1.0), diffuse=(0.30, 0.28, 0.25), kind='spot',
                      castshadow=False, cutoff=75.0, attenuation=(0.6, 0.05, 0.0))),
        mover_rgba=_DARK_MOVER, mover_accent_rgba=(0.10, 0.12, 0.20, 1.0),
        props=(Prop((5.0, 2.5, 1.5), (0.25, 0.25, 1.5), (0.50, 0.50, 0.50, 1.0)),
               Prop((5.0, -2.5, 1.5), (0.25, 0.25, 1.5), (0.50, 0.50, 0.50, 1.0)),
               Prop((6.0, 0.0, 1.5), (0.1, 8.0, 1.5), (0.45, 0.45, 0.52, 1.0), emission=0.9)),
        shadows=True,
        description='atrium at night: dim ambient, several spot lights, multiple shadows of different intensity'),
    'pavement': EnvironmentStyle(
        name='pavement', floor_texture=_pavement_floor, floor_tile_m=4.0,
        sky=((0.70, 0.82, 0.95), (0.45, 0.60, 0.85)), ambient=(0.45, 0.45, 0.45), headlight=(0.2, 0.2, 0.2),
        lights=(Light(pos=(-2.0, 2.0, 6.0), dir=(0.4, -0.3, -1.0), diffuse=(0.55, 0.55, 0.5), castshadow=True),),
        mover_rgba=_DARK_MOVER, mover_accent_rgba=(0.05, 0.25, 0.10, 1.0),
        props=(Prop((6.0, 0.0, 1.0), (0.2, 8.0, 1.0), (0.62, 0.55, 0.48, 1.0)),
               Prop((3.5, 3.2, 0.08), (3.0, 0.12, 0.08), (0.65, 0.65, 0.62, 1.0))),
        shadows=True,
        description='pavement: bright tiled ground with tree-canopy shadows, a kerb and a building wall'),
    'airstrip': EnvironmentStyle(
        name='airstrip', floor_texture=_asphalt_floor, floor_tile_m=6.0,
        sky=((0.80, 0.85, 0.92), (0.60, 0.70, 0.85)), ambient=(0.40, 0.40, 0.40), headlight=(0.25, 0.25, 0.25),
        lights=(Light(pos=(0.0, 0.0, 8.0), dir=(0.2, 0.4, -1.0), diffuse=(0.6, 0.6, 0.58)),),
        mover_rgba=_BRIGHT_MOVER, mover_accent_rgba=_BRIGHT_ACCENT,
        clutter=6, motion_jitter=0.25,
        description='airstrip: coarse dark asphalt, open sky, jittery motion, small moving clutter'),
}

PAPER_ENVIRONMENT = 'sim_lab'
ARM_ENVIRONMENTS = ('atrium_day', 'atrium_night', 'pavement', 'airstrip')


def environment(name: str) -> EnvironmentStyle:
    try:
        return ENVIRONMENTS[name]
    except KeyError:
        raise PresetError(f'unknown environment {name!r}: choose one of {", ".join(sorted(ENVIRONMENTS))}') from None
