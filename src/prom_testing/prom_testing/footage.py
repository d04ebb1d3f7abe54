"""Synthetic footage with known pixels, for tests, benchmarks and demos: lossless videos (FFV1), PNG folders, ARM
folders with a manifest, rosbag2 of raw or compressed images as a robot records them. Every frame of `frames` differs
from the others (its index is written into its first pixels)."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from prom_common.footage import MANIFEST_FORMAT


def frames(count: int, width: int = 32, height: int = 24, channels: int = 3, seed: int = 0) -> list[np.ndarray]:
    """`count` random uint8 frames, (H, W) for channels=1 else (H, W, C); frame i starts with pixels i//256, i%256."""
    rng = np.random.default_rng(seed)
    shape = (height, width) if channels == 1 else (height, width, channels)
    out = []
    for i in range(count):
        image = rng.integers(0, 256, shape, dtype=np.uint8)
        image.reshape(-1)[:2] = (i // 256, i % 256)
        out.append(image)
    return out


def write_video(path: Path, images: list[np.ndarray], fps: float = 30.0, codec: str = 'FFV1') -> Path:
    """A video of `images` (FFV1 .avi is lossless: they decode back exactly, as 3-channel BGR)."""
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    height, width = images[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*codec), fps, (width, height),
                             isColor=images[0].ndim == 3)
    if not writer.isOpened():
        raise RuntimeError(f'OpenCV cannot write {codec} to {path}')
    for image in images:
        writer.write(image)
    writer.release()
    return path


def write_image_folder(folder: Path, images: list[np.ndarray]) -> Path:
    import cv2

    folder.mkdir(parents=True, exist_ok=True)
    for i, image in enumerate(images):
        cv2.imwrite(str(folder / f'frame_{i:05d}.png'), image)
    return folder


def write_arm_folder(root: Path, videos: dict[str, list[np.ndarray]], fps: float = 30.0,
                     camera_k: list[float] | None = None) -> Path:
    """An ARM-layout folder: `videos` maps '<environment>/<trajectory_type>/<name>.avi' to frames; with `camera_k`,
    a prom-arm-manifest/1 manifest.json carrying those intrinsics too."""
    entries = []
    for relative, images in videos.items():
        write_video(root / relative, images, fps)
        height, width = images[0].shape[:2]
        env, kind, _ = relative.split('/')
        entries.append({'path': relative, 'environment': env, 'trajectory_type': kind, 'fps': fps,
                        'frames': len(images), 'width': width, 'height': height,
                        'camera': {'width': width, 'height': height, 'K': camera_k, 'D': [0.0] * 5,
                                   'distortion_model': 'plumb_bob', 'frame_id': 'camera_optical_frame'}})
    if camera_k is not None:
        (root / 'manifest.json').write_text(json.dumps({'format': MANIFEST_FORMAT, 'videos': entries}, indent=1))
    return root


def write_bag(path: Path, images: list[np.ndarray], fps: float = 30.0, *, compression: str = '',
              topic: str = '/camera/image_raw', start_ns: int = 1_700_000_000_000_000_000,
              stamps_ns: list[int] | None = None, storage: str = 'mcap') -> Path:
    """A rosbag2 of `images` (grey as mono8, colour as bgr8) stamped start_ns + i / fps (or `stamps_ns`), received
    at their stamps, CameraInfo beside them: raw Image on `topic`, or with `compression` ('jpeg', 'png')
    CompressedImage on `topic`/compressed, as image_transport's compressed plugin records it."""
    from prom_common.bags import write_bag as write

    stamps = stamps_ns if stamps_ns is not None else [start_ns + round(i * 1e9 / fps) for i in range(len(images))]
    write(((image, 'mono8' if image.ndim == 2 else 'bgr8', stamp) for image, stamp in zip(images, stamps, strict=True)),
          path, storage=storage, topic=topic, compression=compression)
    return path


def merge_bags(out: Path, bags: list[Path]) -> Path:
    """One bag at `out` holding every topic of `bags` (such as two cameras, each written by `write_bag`)."""
    from prom_common.bags import typestore
    from rosbags.rosbag2 import Reader, StoragePlugin, Writer

    store = typestore()
    with Writer(out, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for bag in bags:
            with Reader(bag) as reader:
                copied = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=store) for c in reader.connections}
                for connection, stamp, raw in reader.messages():
                    writer.write(copied[connection.id], stamp, raw)
    return out


def scene(count: int, width: int = 320, height: int = 240, seed: int = 0) -> list[np.ndarray]:
    """`count` BGR frames of camera-like footage: a smooth textured background panning one pixel a frame, a square
    moving across it, and a little sensor noise. Compresses and decodes like real footage, unlike `frames`."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:height, 0:width + count].astype(np.float32)
    background = 96 + 60 * np.sin(xx / 23.0) * np.cos(yy / 17.0)          # (H, W + count)
    out = []
    for i in range(count):
        grey = background[:, i:i + width].copy()
        x = (i * 3) % max(1, width - 40)
        grey[height // 3:height // 3 + 40, x:x + 40] = 220
        grey += rng.normal(0, 2, grey.shape)
        image = np.clip(grey, 0, 255).astype(np.uint8)
        bgr = np.stack([image, (image * 0.8).astype(np.uint8), (255 - image)], axis=-1)
        bgr.reshape(-1)[:2] = (i // 256, i % 256)
        out.append(bgr)
    return out


EGO_COLUMNS = ['t', 'x', 'y', 'yaw', 'odom_x', 'odom_y', 'odom_yaw', 'odom_v', 'odom_w', 'cmd_v', 'cmd_w']
EGO_DRIVES = {'straight': (0.3, 0.0), 'left': (0.2, 0.8), 'right': (0.2, -0.8), 'turn': (0.05, 1.5)}   # (v, w)


def floor_view(camera: Any, pose: tuple[float, float, float]) -> np.ndarray:
    """(H, W) uint8: a smooth floor texture as a camera on a robot at `pose` (x, y, yaw in the world) sees it; a flat
    grey sky above the horizon."""
    from prom_testing.boxes import floor_under_pixels

    H, W = camera.height, camera.width
    _, (wx, wy) = floor_under_pixels(camera, pose)
    image = 128 + 80 * np.sin(4.0 * wx) * np.cos(3.0 * wy)
    return np.where(np.isfinite(image), image, 128).reshape(H, W).astype(np.uint8)


def write_ego_folder(root: Path, count: int = 40, width: int = 64, height: int = 48, fps: float = 10.0) -> Path:
    """A moving-camera ARM folder as prom_sim's ego preset writes it (manifest format 2: each video's camera with its
    mounting, and the ego's per-frame pose, odometry and command): a textured floor seen from a robot driving each
    of EGO_DRIVES at constant (v, w), one video each, `count` frames."""
    from prom_common.camera import CameraModel
    from prom_common.floor_warp import future_poses
    from prom_common.footage import camera_to_manifest

    camera = CameraModel.from_fov(width, height, 100.0, position=(0.0, 0.0, 0.3), pitch=0.1396,
                                  frame_id='camera_optical_frame')
    entries = []
    for kind, (v, w) in EGO_DRIVES.items():
        poses = np.vstack([np.zeros((1, 3)), future_poses(np.tile([v, w], (count - 1, 1)), 1.0 / fps)])
        relative = f'floor/{kind}/{kind}_0.avi'
        write_video(root / relative, [cv2_bgr(floor_view(camera, tuple(p))) for p in poses], fps)
        rows = [[i / fps, *p, *p, v, w, v, w] for i, p in enumerate(poses.tolist())]
        entries.append({'path': relative, 'environment': 'floor', 'trajectory_type': kind, 'fps': fps,
                        'frames': count, 'width': width, 'height': height,
                        'camera': camera_to_manifest(camera, 'ego base_link'),
                        'ego': {'driver': kind, 'columns': EGO_COLUMNS, 'frames': rows}})
    (root / 'manifest.json').write_text(json.dumps({'format': MANIFEST_FORMAT, 'preset': 'test_ego', 'seed': 0,
                                                    'videos': entries}, indent=1))
    return root


def cv2_bgr(grey: np.ndarray) -> np.ndarray:
    return np.repeat(grey[:, :, None], 3, axis=2)
