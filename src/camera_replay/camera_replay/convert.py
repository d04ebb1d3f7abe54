"""`convert IN OUT`: footage → rosbag2 (video, image folder or ARM folder in; mcap by default, sqlite3 on request;
raw images, or jpeg/png CompressedImage), or rosbag2 (raw or compressed) → video (FFV1 .avi/.mkv lossless,
mp4v .mp4)."""
from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Iterable, Iterator
from dataclasses import replace
from pathlib import Path

from prom_common.cli import run_cli
from prom_common.image_encoding import COMPRESSIONS

from camera_replay.bagio import STORAGES, write_bag
from camera_replay.errors import ConvertError, SourceError
from camera_replay.frames import OUTPUT_ENCODINGS, Frame, convert_encoding
from camera_replay.sources import SOURCES, SourceOptions, detect_kind, open_source

VIDEO_CODECS = {'.avi': 'FFV1', '.mkv': 'FFV1', '.mp4': 'mp4v'}


def _converted(frames: Iterable[Frame], encoding: str) -> Iterator[Frame]:
    for frame in frames:
        try:
            image, enc = convert_encoding(frame.image, frame.encoding, encoding)
        except ValueError as e:
            raise ConvertError(f'{frame.clip}: {e}') from None
        yield replace(frame, image=image, encoding=enc)


def write_video(frames: Iterable[Frame], out: Path, fps: float) -> int:
    """Frames → a video file; the codec follows the suffix (VIDEO_CODECS). Returns the frames written."""
    import cv2

    codec = VIDEO_CODECS.get(out.suffix.lower())
    if codec is None:
        raise ConvertError(f"cannot write video '{out}': use one of {', '.join(VIDEO_CODECS)}")
    if out.exists():
        raise ConvertError(f'{out} exists already: choose a new output path or remove it')
    writer = None
    count = 0
    try:
        for frame in frames:
            image, encoding = frame.image, frame.encoding
            if encoding == 'rgb8':
                image, encoding = convert_encoding(image, encoding, 'bgr8')
            if encoding not in ('mono8', 'bgr8', '8UC1', '8UC3'):
                raise ConvertError(f"cannot write '{encoding}' frames to a video: use --encoding mono8 or bgr8")
            if writer is None:
                writer = cv2.VideoWriter(str(out), cv2.VideoWriter.fourcc(*codec), fps,
                                         (frame.width, frame.height), isColor=image.ndim == 3)
                if not writer.isOpened():
                    raise ConvertError(f'OpenCV cannot write {codec} video {out}')
            writer.write(image)
            count += 1
    except BaseException:
        if writer is not None:
            writer.release()
        out.unlink(missing_ok=True)   # no half-written video left behind
        raise
    if writer is not None:
        writer.release()
    return count


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='convert', description=__doc__)
    p.add_argument('input', type=Path, help='video, image folder, ARM folder, or rosbag2 (folder, .mcap, .db3)')
    p.add_argument('output', type=Path, help='bag folder to create, or a video file (.avi .mkv .mp4) for a bag input')
    p.add_argument('--storage', choices=STORAGES, default='mcap', help='bag storage (default: mcap, as in Jazzy)')
    p.add_argument('--compression', choices=COMPRESSIONS, default=None,
                   help='write sensor_msgs/CompressedImage on <topic>/compressed, as robots record (default: raw)')
    p.add_argument('--topic', default='', help='image topic: written to (default /camera/image_raw) or read from a '
                   "bag (default: its only image topic); camera_info goes beside it")
    p.add_argument('--kind', choices=('auto', *SOURCES), default='auto', help='kind of input (default: detect)')
    p.add_argument('--select', default='', help="ARM folders: fnmatch pattern on '<env>/<type>/<video>'")
    p.add_argument('--fps', type=float, default=None, help="frame rate (default: the input's own)")
    p.add_argument('--encoding', choices=OUTPUT_ENCODINGS, default='passthrough', help='convert frames first')
    p.add_argument('--frame-id', default='', help='header.frame_id of a written bag (default: camera_optical_frame '
                   "or the manifest's)")
    p.add_argument('--start-time', type=float, default=None,
                   help='stamp of the first frame of a written bag, seconds since the epoch (default: now)')
    return p


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    if args.fps is not None and not args.fps > 0:
        raise ConvertError(f'--fps {args.fps:g} is not a frame rate: give a positive number')
    kind = detect_kind(args.input) if args.kind == 'auto' else args.kind
    source = open_source(args.input, kind, SourceOptions(topic=args.topic if kind == 'bag' else '',
                                                         select=args.select), args.fps)
    if warning := getattr(source, 'warning', ''):   # e.g. a bag cut off mid-write, read up to the damage
        print(f'convert: warning: {warning}', file=sys.stderr)
    frames = _converted(source.frames(), args.encoding)
    started = time.monotonic()
    if kind == 'bag':
        count = write_video(frames, args.output, source.fps)
        what = f'video {args.output}'
    else:
        if args.output.suffix.lower() in VIDEO_CODECS:
            raise SourceError(f'{args.input} is not a rosbag2: only a bag converts to a video (give a bag '
                              'folder as output to record this footage)')
        start = time.time_ns() if args.start_time is None else round(args.start_time * 1e9)
        camera = source.camera
        frame_id = args.frame_id or (camera.frame_id if camera is not None else '') or 'camera_optical_frame'
        count = write_bag(frames, args.output, storage=args.storage, topic=args.topic or '/camera/image_raw',
                          start_ns=start, frame_id=frame_id, camera=camera, compression=args.compression or '')
        what = f'{args.storage} bag {args.output}'
    if count == 0:
        raise ConvertError(f'{args.input}: no frames were converted')
    print(f'wrote {count} frames of {source.description} to {what} in {time.monotonic() - started:.2f} s')
    return 0


def cli() -> int:
    return run_cli(main)


if __name__ == '__main__':
    raise SystemExit(cli())
