"""`predict`: run a model card over a whole clip, and see and score what it predicts beside copy-last and optical flow.

    predict --model models/prom_net_paper --video clip.mp4 --out runs/clip --horizon 5 10
    predict --model models/prom_net_paper --video frames/ --fps 15 --out runs/frames.avi   # a folder of images
    predict --model models/prom_net_paper --bag robot_bag --topic /camera/image_raw --out runs/bag   # raw/compressed

The footage is read by prom_common.footage at the model's frame size (grey or RGB, as the card says) and resampled
to the model's frame period from the container's frame rate (a bag's: its stamps), as the node resamples a camera by
stamps (stream.FrameStream). Every window of n_in frames with n_out true frames after it is predicted by the model
(through an inference backend, as the node runs it), copy-last and optical flow (prom_predictor.baselines);
`model_fallback` is what the node publishes with its default fallback_to_copy_last: the model, with copy-last at the
horizons where, on the footage so far, copy-last has scored better (the same online self-evaluation). Writes:
`<out>.mp4` (or `.avi` when --out ends so): per --horizon k a row input t | model t+k | truth t+k, labelled, at the
model's frame rate; `<out>_filmstrip.png`: the window with the most motion, rows inputs / truth / model / optical
flow; `<out>.json`: per-horizon mean SSIM and PSNR of the three over every window, and the table is printed.
"""
from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import Any

import numpy as np
from prom_common.cli import run_cli
from prom_common.footage import IMAGE_FOLDER_FPS, is_bag, read_frames

from prom_predictor import metrics
from prom_predictor.baselines import CopyLast, OpticalFlow, Predictor
from prom_predictor.config import PredictorConfig
from prom_predictor.errors import ConfigError
from prom_predictor.filmstrip import filmstrip
from prom_predictor.inference import AUTO, BACKENDS, MODEL_FREE, REFERENCE, open_backend
from prom_predictor.model_card import ModelCard, load_card
from prom_predictor.self_eval import SelfEvaluator, hold_last
from prom_predictor.stream import FrameStream

VIDEO_CODECS = {'.mp4': 'mp4v', '.avi': 'MJPG'}
LABEL_HEIGHT = 18  # pixels of the caption strip above each tile
PREDICTORS = ('model', 'model_fallback', 'copy_last', 'optical_flow')


def resample(count: int, fps: float, frame_period: float) -> tuple[list[int], int]:
    """The source frame on each tick of the model's frame grid, chosen as the node chooses it for a camera played at
    `fps` (stream.FrameStream), and how many ticks repeated the previous frame (footage slower than the model)."""
    stream = FrameStream(1, frame_period, max_gap=count / fps + 1.0)   # the clip has no gaps
    indices, held = [], 0
    for i in range(count):
        for tick in stream.push(round(i * 1e9 / fps), np.array(i)).ticks:   # the frame's index stands in for it
            indices.append(int(tick.frame))
            held += tick.held
    return indices, held


def output_paths(out: str) -> tuple[Path, str]:
    """(the video, the prefix of the other files): `runs/clip` → runs/clip.mp4, `runs/clip.avi` → runs/clip.avi."""
    path = Path(out)
    if path.suffix.lower() in VIDEO_CODECS:
        return path, str(path.with_suffix(''))
    return Path(out + '.mp4'), out


class Scores:
    """Per-window, per-horizon SSIM and PSNR of each predictor; means over the finite ones (PSNR is +inf where a
    prediction is exact, as in `evaluate`)."""

    def __init__(self) -> None:
        self.ssim: dict[str, list[np.ndarray]] = {name: [] for name in PREDICTORS}
        self.psnr: dict[str, list[np.ndarray]] = {name: [] for name in PREDICTORS}

    def add(self, name: str, predicted: np.ndarray, truth: np.ndarray) -> None:
        """predicted, truth (n_out, C, H, W) in [0, 1]."""
        self.psnr[name].append(metrics.psnr(predicted, truth).mean(axis=-1))            # (n_out,), mean over C
        if min(truth.shape[-2:]) >= 11:
            self.ssim[name].append(metrics.ssim(predicted, truth).mean(axis=-1))

    def means(self, name: str) -> dict[str, list[float | None]]:
        return {'ssim': _finite_means(self.ssim[name]), 'psnr': _finite_means(self.psnr[name])}


def _finite_means(rows: list[np.ndarray]) -> list[float | None]:
    if not rows:
        return []
    table = np.stack(rows)                                                              # (windows, n_out)
    return [round(float(col[np.isfinite(col)].mean()), 4) if np.isfinite(col).any() else None for col in table.T]


# ---- pictures -----------------------------------------------------------------------------------------------------

def tile(frame: np.ndarray, scale: int, label: str) -> np.ndarray:
    """(C, H, W) in [0, 1] → BGR uint8 (LABEL_HEIGHT + scale·H, scale·W) with `label` above the picture."""
    import cv2

    pixels = (np.clip(frame.transpose(1, 2, 0), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    bgr = cv2.cvtColor(pixels, cv2.COLOR_GRAY2BGR) if pixels.shape[2] == 1 else cv2.cvtColor(pixels, cv2.COLOR_RGB2BGR)
    big = cv2.resize(bgr, (bgr.shape[1] * scale, bgr.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
    caption = np.zeros((LABEL_HEIGHT, big.shape[1], 3), np.uint8)
    cv2.putText(caption, label, (4, LABEL_HEIGHT - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1,
                cv2.LINE_AA)
    return np.concatenate([caption, big])


def side_by_side(rows: list[list[tuple[np.ndarray, str]]], scale: int) -> np.ndarray:
    """Rows of (frame, label) tiles → one BGR picture, with even sides (as video encoders want)."""
    picture = np.concatenate([np.concatenate([tile(f, scale, label) for f, label in row], axis=1) for row in rows])
    h, w = picture.shape[:2]
    return np.pad(picture, ((0, h % 2), (0, w % 2), (0, 0)))


class VideoOut:
    """An OpenCV writer that opens at the first picture (its size is known then)."""

    def __init__(self, path: Path, fps: float) -> None:
        self.path, self.fps = path, fps
        self._writer: Any = None

    def write(self, picture: np.ndarray) -> None:
        import cv2

        if self._writer is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            codec = VIDEO_CODECS[self.path.suffix.lower()]
            self._writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter.fourcc(*codec), self.fps,
                                           (picture.shape[1], picture.shape[0]))
            if not self._writer.isOpened():
                raise ConfigError(f'OpenCV cannot write {codec} video to {self.path}: try --out ending in .avi')
        self._writer.write(picture)

    def close(self) -> None:
        if self._writer is not None:
            self._writer.release()


# ---- the run ------------------------------------------------------------------------------------------------------

def read_footage(args: argparse.Namespace, card: ModelCard) -> tuple[np.ndarray, float, dict[str, Any]]:
    """The footage at the model's size, (T, C, H, W) uint8, its frame rate, and what to record about it."""
    path = Path(args.bag or args.video)
    if args.bag and not is_bag(path):
        raise ConfigError(f'--bag {path}: not a rosbag2 (a folder with metadata.yaml, or a .mcap / .db3 file)')
    frames, container_fps, original = read_frames(path, (card.width, card.height), card.channels == 1,
                                                  topic=args.topic or '')
    fps = args.fps or container_fps or (IMAGE_FOLDER_FPS if path.is_dir() else 0.0)
    if not fps > 0:
        raise ConfigError(f'{path}: the container gives no frame rate; pass it with --fps')
    fps_from = 'option' if args.fps else 'bag stamps' if args.bag else 'container' if container_fps else \
        'image folder default'
    return frames, fps, {'path': str(path), 'fps': fps, 'fps_from': fps_from, 'frames': len(frames),
                         'original_size': list(original)}


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='predict', description=__doc__.split('\n')[0])
    p.add_argument('--model', required=True, help='model card (card.json or its folder)')
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--video', help='a video file, or a folder of images (in name order)')
    src.add_argument('--bag', help='a rosbag2 (folder, .mcap or .db3): Image or CompressedImage on --topic')
    p.add_argument('--topic', help="the bag's image topic, raw or its /compressed (default: the bag's only one)")
    p.add_argument('--fps', type=float, default=0.0, help="the footage's frame rate, if not the container's "
                   f'(image folders: {IMAGE_FOLDER_FPS:g})')
    p.add_argument('--horizon', type=int, nargs='+', metavar='K',
                   help="steps ahead shown in the video, 1 … the model's n_out (default: n_out)")
    p.add_argument('--out', required=True, help='output prefix: <out>.mp4 (or <out>.avi), <out>_filmstrip.png, '
                   '<out>.json')
    p.add_argument('--backend', default=REFERENCE, choices=[AUTO, *(b for b in BACKENDS if b not in MODEL_FREE)],
                   help='inference backend the model runs on (default: float32 ONNX Runtime, the reference)')
    p.add_argument('--threads', type=int, default=2)
    p.add_argument('--scale', type=int, default=0, help='tile magnification in the video (default: tiles ≥ 192 px)')
    return p


def _main(argv: list[str]) -> int:
    p = _parser()
    args = p.parse_args(argv)
    card = load_card(args.model)
    horizons = sorted(set(args.horizon or [card.n_out]))
    if not all(1 <= k <= card.n_out for k in horizons):
        raise ConfigError(f'--horizon {" ".join(map(str, args.horizon))}: {card.id} predicts 1 … {card.n_out} steps '
                          f'of {card.frame_period:g} s')
    if args.scale < 0 or args.threads < 1:
        raise ConfigError('--scale must be ≥ 0 and --threads ≥ 1')
    frames, fps, footage = read_footage(args, card)
    ticks, held = resample(len(frames), fps, card.frame_period)
    grid = frames[ticks]                                                                # (N, C, H, W) uint8
    n_in, n_out, period = card.n_in, card.n_out, card.frame_period
    windows = len(grid) - n_in - n_out + 1
    if windows < 1:
        raise ConfigError(f'{footage["path"]}: {len(grid)} frames at the model\'s {period:g} s period '
                          f'({len(grid) * period:.1f} s); {card.id} needs at least {n_in + n_out} '
                          f'({(n_in + n_out) * period:.1f} s): use a longer clip')
    backend, choice = open_backend(args.backend, card, args.threads)
    if choice:
        print(f'predict: backend {choice}', file=sys.stderr)
    baselines: dict[str, Predictor] = {'copy_last': CopyLast(n_out), 'optical_flow': OpticalFlow(n_out)}
    defaults = PredictorConfig()
    evaluator = SelfEvaluator(n_out, defaults.stats_window)   # the node's fallback, replayed in time order
    fell_back = np.zeros(n_out)
    video_path, prefix = output_paths(args.out)
    scale = args.scale or max(1, -(-192 // card.height))
    video = VideoOut(video_path, 1.0 / period)
    scores = Scores()
    unit = grid.astype(np.float32) / 255.0
    motion = np.abs(unit[n_in + n_out - 1:] - unit[n_in - 1:len(unit) - n_out]).mean(axis=(1, 2, 3))
    strip_at = int(np.argmax(motion))                                                   # the window that moves most
    strip_rows: list[np.ndarray] = []
    from tqdm import tqdm

    try:
        for w in tqdm(range(windows), desc='predict', unit='window', file=sys.stderr, disable=None):
            inputs, truth = unit[w:w + n_in], unit[w + n_in:w + n_in + n_out]            # (n_in | n_out, C, H, W)
            predicted = {'model': backend.predict(np.ascontiguousarray(inputs[None]))[0][0]}
            newest = w + n_in - 1                                                       # its tick on the grid
            evaluator.observe(0, newest, inputs[-1])
            evaluator.score()
            holding = evaluator.fallback_horizons(defaults.fallback_min_scores)
            fell_back += holding
            predicted['model_fallback'] = hold_last(predicted['model'], holding, inputs[-1])
            evaluator.add_prediction(0, newest, predicted['model'], inputs[-1])
            predicted |= {name: b.predict(inputs[None])[0] for name, b in baselines.items()}
            for name, frames_ahead in predicted.items():
                scores.add(name, np.clip(frames_ahead, 0.0, 1.0), truth)
            video.write(side_by_side([[(inputs[-1], f'input t={(w + n_in - 1) * period:.1f} s'),
                                       (predicted['model'][k - 1], f'{card.name} +{k * period:g} s'),
                                       (truth[k - 1], f'truth +{k * period:g} s')] for k in horizons], scale))
            if w == strip_at:
                strip_rows = [inputs, truth, predicted['model'], predicted['optical_flow']]
    finally:
        video.close()
    import cv2

    strip_path = Path(prefix + '_filmstrip.png')
    strip_path.parent.mkdir(parents=True, exist_ok=True)
    picture = filmstrip(*strip_rows)
    if not cv2.imwrite(str(strip_path), picture):
        raise ConfigError(f'OpenCV cannot write {strip_path}')
    result: dict[str, Any] = {
        'command': shlex.join(['predict', *argv]),
        'model': {'id': card.id, 'card': str(card.root / 'card.json'), 'backend': backend.name, 'n_in': n_in,
                  'n_out': n_out, 'frame_period': period, 'size': [card.width, card.height],
                  'channels': card.channels},
        'footage': footage | {'resampled_frames': len(grid), 'held_ticks': held},
        'windows': windows,
        'horizons_s': [round((k + 1) * period, 6) for k in range(n_out)],
        'scores': {name: scores.means(name) for name in PREDICTORS},
        'fallback_share': [round(float(f) / windows, 4) for f in fell_back],
        'filmstrip_window_start_s': round(strip_at * period, 6),
        'outputs': {'video': str(video_path), 'video_horizons': horizons, 'filmstrip': str(strip_path)},
    }
    result['model_beats'] = {other: [None if m is None or o is None else m > o for m, o in
                                     zip(result['scores']['model']['ssim'], result['scores'][other]['ssim'],
                                         strict=True)] for other in PREDICTORS[2:]}
    json_path = Path(prefix + '.json')
    json_path.write_text(json.dumps(result, indent=2) + '\n')
    print(report(result))
    print(f'wrote {video_path} (input | {card.name} | truth at +{", +".join(f"{k * period:g}" for k in horizons)} s), '
          f'{strip_path} (inputs / truth / {card.name} / optical flow), {json_path}')
    return 0


def report(result: dict[str, Any]) -> str:
    """The per-horizon table a user reads: SSIM then PSNR, one row per predictor."""
    f, m = result['footage'], result['model']
    head = '| | ' + ' | '.join(f'{h:g} s' for h in result['horizons_s']) + ' |'
    lines = [f"predict: {f['path']}: {f['frames']} frames at {f['fps']:g} fps → {f['resampled_frames']} at the "
             f"model's {m['frame_period']:g} s period ({f['held_ticks']} repeated); {result['windows']} windows; "
             f"model {m['id']} on {m['backend']}", '']
    for key, title, fmt in (('ssim', 'SSIM ↑', '{:.3f}'), ('psnr', 'PSNR dB ↑', '{:.2f}')):
        lines += [f'{title}', '', head, '|---|' + '---:|' * len(result['horizons_s'])]
        for name, s in result['scores'].items():
            lines.append(f'| {name} | ' + ' | '.join('—' if v is None else fmt.format(v) for v in s[key]) + ' |')
        lines.append('')
    return '\n'.join(lines)


if __name__ == '__main__':
    sys.exit(main())
