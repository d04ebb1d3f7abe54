"""`psnr_plot`: the paper's Fig. 5 — per-frame PSNR between two equal-length videos from two environments.

    psnr_plot VIDEO_A VIDEO_B --out fig5.png
    psnr_plot --dataset DIR --environments atrium_day pavement [airstrip ...] [--trajectory-type straight] --out f.png

The second form pairs the videos of the first environment with those of each other one that have the same
<trajectory_type>/<name> (as the `arm` preset names them) and plots every pair (at most --max-pairs per
environment). Frames are compared at --size (default: the first video's own size), grey unless --rgb. A low PSNR
between environments shows the dataset is diverse.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from prom_common.errors import DatasetLayoutError, VideoDecodeError
from prom_common.footage import find_videos, read_frames


def psnr_per_frame(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(T,) PSNR in dB of uint8 frame sequences a, b (T, ...), over their common length; inf where identical."""
    n = min(len(a), len(b))
    diff = a[:n].astype(np.float64) - b[:n].astype(np.float64)
    mse = (diff ** 2).reshape(n, -1).mean(axis=1)
    with np.errstate(divide='ignore'):
        return 10.0 * np.log10(255.0 ** 2 / mse)


def _size_of(path: Path) -> tuple[int, int]:
    _, _, original = read_frames(path, (16, 16), grey=True)
    return original


def pair_videos(root: Path, env_a: str, env_b: str, trajectory_type: str | None) -> list[tuple[Path, Path]]:
    videos = find_videos(root)
    rel = {p.relative_to(root).as_posix(): p for p in videos}
    pairs = []
    for name, path in sorted(rel.items()):
        env, rest = name.split('/', 1)
        if env != env_a or (trajectory_type and rest.split('/')[0] != trajectory_type):
            continue
        other = rel.get(f'{env_b}/{rest}')
        if other is not None:
            pairs.append((path, other))
    if not pairs:
        envs = sorted({n.split('/')[0] for n in rel})
        raise DatasetLayoutError(f'no videos of {env_a!r} and {env_b!r} share a <trajectory_type>/<name> in {root} '
                                 f'(environments there: {", ".join(envs)})')
    return pairs


def plot(curves: list[tuple[str, np.ndarray]], out: Path, title: str) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    for label, values in curves:
        ax.plot(np.arange(len(values)), np.where(np.isfinite(values), values, np.nan), label=label, linewidth=1.2)
    ax.set_xlabel('frame')
    ax.set_ylabel('PSNR (dB)')
    ax.set_title(title)
    ax.grid(alpha=0.3)
    if len(curves) <= 8:
        ax.legend(fontsize=7)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='psnr_plot', description="Per-frame PSNR between two videos (paper's Fig. 5).")
    p.add_argument('videos', nargs='*', type=Path, help='two videos (files or frame folders)')
    p.add_argument('--dataset', type=Path, help='an ARM-layout folder; with --environments')
    p.add_argument('--environments', nargs='+', metavar='ENV',
                   help='the reference environment, then one or more to compare with it')
    p.add_argument('--trajectory-type', help='only this trajectory type (dataset mode)')
    p.add_argument('--max-pairs', type=int, default=4)
    p.add_argument('--size', default=None, help='compare at WIDTHxHEIGHT (default: the first video size)')
    p.add_argument('--offset', type=int, default=0, help='compare frame k of A with frame k + OFFSET of B '
                   '(psnr_plot A A --offset 1: how much one video changes from frame to frame)')
    p.add_argument('--rgb', action='store_true', help='compare colour frames (default grey)')
    p.add_argument('--out', type=Path, required=True, help='PNG to write; the values go next to it as .json')
    return p


def main_cli(argv: list[str]) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.dataset is not None:
        if not args.environments or len(args.environments) < 2:
            parser.error('--dataset needs --environments ENV_A ENV_B [ENV_C ...]')
        reference, others = args.environments[0], args.environments[1:]
        pairs = [p for env in others
                 for p in pair_videos(args.dataset, reference, env, args.trajectory_type)[:max(1, args.max_pairs)]]
        title = f'PSNR between {reference} and {", ".join(others)}'
    elif len(args.videos) == 2:
        pairs = [(args.videos[0], args.videos[1])]
        title = f'PSNR between {args.videos[0].name} and {args.videos[1].name}'
    else:
        parser.error('give two videos, or --dataset DIR --environments ENV_A ENV_B')
    for a, b in pairs:
        for path in (a, b):
            if not path.exists():
                raise VideoDecodeError(f'{path} does not exist')
    if args.size:
        w, h = (int(v) for v in args.size.lower().split('x'))
        size = (w, h)
    else:
        size = _size_of(pairs[0][0])
    curves = []
    report = []
    for a, b in pairs:
        fa, _, _ = read_frames(a, size, grey=not args.rgb)
        fb, _, _ = read_frames(b, size, grey=not args.rgb)
        fb = fb[max(args.offset, 0):]
        if len(fa) != len(fb):
            print(f'psnr_plot: note: {a} has {len(fa)} frames, {b} {len(fb)}; comparing the first '
                  f'{min(len(fa), len(fb))}', file=sys.stderr)
        values = psnr_per_frame(fa, fb)
        label = f'{a.parent.parent.name} vs {b.parent.parent.name}: {a.parent.name}/{a.name}'
        curves.append((label, values))
        finite = values[np.isfinite(values)]
        mean = float(finite.mean()) if len(finite) else math.inf
        report.append({'a': str(a), 'b': str(b), 'frames': len(values), 'mean_psnr_db': mean,
                       'psnr_db': [float(v) if math.isfinite(v) else None for v in values]})
        print(f'{a} vs {b}: {len(values)} frames, mean PSNR {mean:.2f} dB')
    plot(curves, args.out, title)
    args.out.with_suffix('.json').write_text(json.dumps({'size': list(size), 'grey': not args.rgb,
                                                         'pairs': report}, indent=1))
    print(f'wrote {args.out}')
    return 0


def main() -> int:
    from prom_common.cli import run_cli
    return run_cli(main_cli)


if __name__ == '__main__':
    sys.exit(main())
