"""Synthetic footage with known pixels, for tests, benchmarks and demos: lossless videos (FFV1), PNG folders, ARM
folders with a manifest, rosbag2 of raw or compressed images as a robot records them. Every frame of `frames` differs
from the others (its index is written into its first pixels)."""
from __future__ import annotations

import json
from pathlib import Path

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
