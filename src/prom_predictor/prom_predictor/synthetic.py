"""Moving-squares clips: a stand-in dataset for smoke tests and for checking an install without any video.

A bright square crosses a static textured background at constant velocity, bouncing off the borders; its centre is
the mover's pixel position. The clips are `prom_common.footage.Video`s, so they go through the same window sampler as
simulated or real video.
"""
from __future__ import annotations

import numpy as np
from prom_common.footage import Video


def moving_squares(n_videos: int, n_frames: int, size: int = 64, channels: int = 1, seed: int = 0,
                   fps: float = 30.0) -> list[Video]:
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:size, 0:size]
    background = (40 + 30 * np.sin(xx / 5.0) * np.cos(yy / 7.0)).astype(np.float32)  # (H, W), static texture
    side = max(2, size // 8)
    videos = []
    for k in range(n_videos):
        pos = rng.uniform(side, size - side, 2)  # top-left corner (u, v)
        vel = rng.uniform(-1.0, 1.0, 2) * size / 64
        frames = np.empty((n_frames, channels, size, size), np.uint8)
        centres = np.empty((n_frames, 2))
        for t in range(n_frames):
            img = background.copy()
            u0, v0 = pos.round().astype(int)
            img[v0:v0 + side, u0:u0 + side] = 230.0
            frames[t] = img.astype(np.uint8)[None]
            centres[t] = (u0 + (side - 1) / 2, v0 + (side - 1) / 2)  # centre of the drawn pixels
            pos = pos + vel
            for a in range(2):  # bounce off the borders
                if not 0 <= pos[a] <= size - side:
                    vel[a] = -vel[a]
                    pos[a] = np.clip(pos[a], 0, size - side)
        goal = [float(k % 4), 0.0]
        videos.append(Video(name=f'squares/g{k % 4}/clip_{k:03d}', environment='squares',
                            trajectory_type=f'g{k % 4}', frames=frames, fps=fps, meta={'goal': goal},
                            mover_px=centres))
    return videos
