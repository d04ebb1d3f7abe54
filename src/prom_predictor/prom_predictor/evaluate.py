"""`evaluate`: score predictors per horizon on a test split — MSE, PSNR, SSIM and foreground-position error.

    evaluate --data /work/data/paper --split trajectory --model prom_net=/work/runs/prom_net_traj \
             --model fc_lstm=/work/runs/fc_lstm_traj --out docs/results/prom_net_trajectory [--part val]

writes `<out>.json` (every number), `<out>.md` (the tables) and the plots (SSIM, PSNR, position against horizon, a
filmstrip). The baselines (copy-last, optical flow) are always scored beside the models. `--part val` scores the
validation part instead of the test part; the split (kind, seed, fractions) and the frame period are the first
model's own, from its checkpoint or card, unless given. With `--backend NAME` (repeat, or `all`) each model card runs
through that inference backend as the node would, and each backend's per-horizon SSIM and PSNR are compared with
float32 ONNX Runtime's (`accuracy_gate`: the bound a backend must keep for `backend:=auto` to choose it). The
position estimator (a still camera: the centroid of the foreground against each video's median background, on true
and predicted frames alike; a moving camera: the foreground blob nearest the crosser's projected true pose, against
the window's inputs warped to each predicted frame's view) is described in docs/prom_net.md ("Evaluation")."""
from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import Any, cast

import numpy as np
from prom_common.cli import run_cli

from prom_predictor import metrics
from prom_predictor.baselines import BASELINES, BackendPredictor, Predictor, load_predictor
from prom_predictor.data import DEFAULT_HELD_OUT_GOAL, SPLITS, DataSpec, load_splits, make_windows
from prom_predictor.errors import ConfigError
from prom_predictor.inference import BACKENDS, PSNR_TOLERANCE_DB, REFERENCE, SSIM_TOLERANCE, load_backend
from prom_predictor.model_card import ModelCard, load_card

FG_THRESHOLD = 0.1  # of the [0, 1] grey range
FG_MIN_PIXELS = 3


def background(frames: np.ndarray) -> np.ndarray:
    """Static-camera background: per-pixel median over the video. frames (T, C, H, W) uint8 → (C, H, W) in [0, 1]."""
    return np.median(frames[::3], axis=0).astype(np.float32) / 255.0


def moving_camera(videos: list[Any]) -> bool:
    """Whether the footage is a moving camera's: every video's manifest has the ego's motion and the camera."""
    return bool(videos) and all(v.meta.get('ego') and v.meta.get('camera') for v in videos)


def moving_backgrounds(inputs: np.ndarray, motion: np.ndarray, camera: Any, frame_period: float, n_out: int
                       ) -> np.ndarray:
    """Moving-camera background of each predicted frame: the per-pixel median of the window's input frames, each
    warped through the ground plane from where it was seen to where the camera is for that predicted frame (poses
    from the window's motion: odometry between the inputs, then the plan). inputs (B, n_in, C, H, W) in [0, 1],
    motion (B, n_in + n_out, 2) → (B, n_out, C, H, W)."""
    from prom_common.floor_warp import future_poses, warp

    B, n_in, C, H, W = inputs.shape
    camera = camera.scaled_to(W, H)
    out = np.empty((B, n_out, C, H, W), np.float32)
    for b in range(B):
        steps = np.concatenate([motion[b, :n_in - 1], motion[b, n_in:n_in + n_out]])    # frame j → j + 1
        poses = np.concatenate([np.zeros((1, 3)), future_poses(steps, frame_period)])  # in frame 0's robot frame
        seen = [np.ascontiguousarray(inputs[b, j].transpose(1, 2, 0)) for j in range(n_in)]
        for k in range(n_out):
            target = poses[n_in + k]
            views = []
            for j in range(n_in):
                c, s_ = np.cos(poses[j, 2]), np.sin(poses[j, 2])
                dx, dy = target[0] - poses[j, 0], target[1] - poses[j, 1]
                move = (c * dx + s_ * dy, c * dy - s_ * dx, target[2] - poses[j, 2])     # target seen from j
                views.append(warp(seen[j], camera, move).reshape(H, W, C))
            out[b, k] = np.median(np.stack(views), axis=0).transpose(2, 0, 1)
    return out


def nearest_blob(frames: np.ndarray, bg: np.ndarray, near: np.ndarray, threshold: float = FG_THRESHOLD
                 ) -> np.ndarray:
    """Centroid (u, v) of the foreground blob nearest to `near` in each frame: on a moving camera the foreground
    holds more than the crosser (a second crosser, the parallax of what stands up from the floor), so the blob that
    is the crosser is the one nearest its true position, the association a tracker makes. frames (..., C, H, W),
    bg of the same shape, near (..., 2) → (..., 2), NaN where near is unknown or no blob of FG_MIN_PIXELS exists."""
    import cv2

    diff = np.abs(frames - bg).mean(axis=-3)                                  # (..., H, W)
    flat, where = diff.reshape(-1, *diff.shape[-2:]), near.reshape(-1, 2)
    out = np.full((len(flat), 2), np.nan)
    for i, (d, p) in enumerate(zip(flat, where, strict=True)):
        if not np.isfinite(p).all():
            continue
        n, _, stats, centroids = cv2.connectedComponentsWithStats((d > threshold).astype(np.uint8), connectivity=8)
        blobs = centroids[1:][stats[1:, cv2.CC_STAT_AREA] >= FG_MIN_PIXELS]
        if len(blobs):
            out[i] = blobs[np.argmin(np.hypot(*(blobs - p).T))]
    return out.reshape(*near.shape)


def foreground_position(frames: np.ndarray, bg: np.ndarray, threshold: float = FG_THRESHOLD) -> np.ndarray:
    """Centroid (u, v) of the foreground of each frame. frames (..., C, H, W) in [0, 1], bg (C, H, W) → (..., 2),
    NaN where fewer than FG_MIN_PIXELS pixels differ from the background by more than `threshold`."""
    diff = np.abs(frames - bg).mean(axis=-3)  # (..., H, W)
    weight = np.where(diff > threshold, diff, 0.0)
    total = weight.sum(axis=(-2, -1))
    count = (weight > 0).sum(axis=(-2, -1))
    h, w = diff.shape[-2:]
    v, u = np.mgrid[0:h, 0:w]
    with np.errstate(invalid='ignore', divide='ignore'):
        cu = (weight * u).sum(axis=(-2, -1)) / total
        cv = (weight * v).sum(axis=(-2, -1)) / total
    out = np.stack([cu, cv], axis=-1)
    out[count < FG_MIN_PIXELS] = np.nan
    return out


def position_error(pred: np.ndarray, target: np.ndarray, bg: np.ndarray,
                   threshold: float = FG_THRESHOLD) -> tuple[np.ndarray, np.ndarray]:
    """Pixel distance between the foreground centroids of predicted and true frames, and whether the predicted one
    was found. pred/target (..., C, H, W) → (...,) distance (NaN where either is missing), (...,) found."""
    p = foreground_position(pred, bg, threshold)
    t = foreground_position(target, bg, threshold)
    return np.linalg.norm(p - t, axis=-1), np.isfinite(p[..., 0])


def score(predictors: list[Predictor], spec: DataSpec, videos: list[Any], batch: int = 32,
          threshold: float = FG_THRESHOLD) -> dict[str, Any]:
    """Per-horizon means of every metric for each predictor over every test window; also the filmstrip window."""
    source = make_windows(videos, spec, spec.test_step)
    # A moving camera (every video with the manifest's ego motion and camera): the background of each predicted
    # frame is warped from the window's inputs, and the truth is the crosser's projected pose; a still camera: each
    # video's median, the same estimator on the true frame (its own bias cancels).
    moving = moving_camera(videos)
    backgrounds = [] if moving else [background(v.frames) for v in videos]
    acc: dict[str, dict[str, list[np.ndarray]]] = {p.name: {k: [] for k in ('mse', 'psnr', 'ssim', 'pos', 'found')}
                                                   for p in predictors}
    visible: list[np.ndarray] = []
    estimator_vs_pose: list[np.ndarray] = []
    motion = []
    environment = np.array([videos[source.locate(i)[0]].environment for i in range(len(source))])
    for start in range(0, len(source), batch):
        idx = list(range(start, min(start + batch, len(source))))
        windows = np.stack([source[i] for i in idx]).astype(np.float32) / 255.0  # (B, n_in + n_out, C, H, W)
        motion_of_windows = np.stack([source.motion(i) for i in idx])            # (B, n_in + n_out, 2)
        inputs, target = windows[:, :spec.n_in], windows[:, spec.n_in:]
        poses = np.stack([source.positions(i) for i in idx])[:, spec.n_in:]  # (B, n_out, 2) from the manifest
        if moving:
            bg = moving_backgrounds(inputs, motion_of_windows, source.camera(idx[0]), source.frame_period(idx[0]),
                                    spec.n_out)                                   # (B, n_out, C, H, W)
        else:
            bg = np.stack([backgrounds[source.locate(i)[0]] for i in idx])[:, None]  # (B, 1, C, H, W)
        true_pos = (nearest_blob(target, bg, poses, threshold) if moving
                    else foreground_position(target, bg, threshold))  # (B, n_out, 2)
        visible.append(np.isfinite(poses[..., 0]) if moving else np.isfinite(true_pos[..., 0]))
        estimator_vs_pose.append(np.linalg.norm(true_pos - poses, axis=-1).ravel())
        last_pos = foreground_position(inputs[:, -1], bg[:, 0], threshold)  # (B, 2), for the filmstrip's choice
        motion.append(np.linalg.norm(true_pos[:, -1] - last_pos, axis=-1))
        for p in predictors:
            pred = np.clip(p.predict(inputs, motion_of_windows), 0.0, 1.0)
            a = acc[p.name]
            a['mse'].append(metrics.mse(pred, target).mean(axis=-1))  # (B, n_out), mean over channels
            a['psnr'].append(metrics.psnr(pred, target).mean(axis=-1))
            a['ssim'].append(metrics.ssim(pred, target).mean(axis=-1))
            if moving:   # against the crosser's true pose, projected through the camera model
                found_pos = nearest_blob(pred, np.broadcast_to(bg, pred.shape), poses, threshold)
                dist, found = np.linalg.norm(found_pos - poses, axis=-1), np.isfinite(found_pos[..., 0])
            else:
                dist, found = position_error(pred, target, bg, threshold)
            a['pos'].append(dist)
            a['found'].append(found)
    seen = np.concatenate(visible)  # (N, n_out): the mover is visible in the true frame
    results: dict[str, Any] = {}
    for name, a in acc.items():
        cat = {k: np.concatenate(v) for k, v in a.items()}
        results[name] = {
            'mse': _mean(cat['mse']), 'psnr': _mean(cat['psnr']), 'ssim': _mean(cat['ssim']),
            'position_error_px': _mean(np.where(seen, cat['pos'], np.nan)),
            'position_miss_rate': [round(float(1 - cat['found'][seen[:, h], h].mean()), 4) if seen[:, h].any()
                                   else None for h in range(seen.shape[1])],
        }
    by_environment = {}
    if len(set(environment)) > 1:   # the paper's Fig. 8/9: each environment on its own
        for env in sorted(set(environment)):
            rows = environment == env
            by_environment[str(env)] = {
                'n_windows': int(rows.sum()),
                'models': {name: {k: _mean(np.concatenate(a[k])[rows]) for k in ('ssim', 'psnr')}
                           for name, a in acc.items()}}
    gaps = np.concatenate(estimator_vs_pose)
    gaps = gaps[np.isfinite(gaps)]
    moves = np.concatenate(motion)
    film = int(np.nanargmax(np.where(np.isfinite(moves), moves, -1.0))) if len(moves) else 0
    return {'models': results, 'n_windows': len(source), 'filmstrip_window': film,
            'mover_visible_rate': round(float(seen.mean()), 4),
            'position_truth': 'projected_pose' if moving else 'true_frame', 'by_environment': by_environment,
            'estimator_vs_manifest_px': {'median': _round(np.median(gaps)) if len(gaps) else None,
                                         'p90': _round(np.percentile(gaps, 90)) if len(gaps) else None,
                                         'n': int(len(gaps))}}


def _round(x: float) -> float:
    return round(float(x), 4)


def _mean(per_window: np.ndarray) -> list[float | None]:
    """(N, n_out) → per-horizon mean over the finite entries (PSNR is +inf on identical frames: kept out)."""
    out: list[float | None] = []
    for h in range(per_window.shape[1]):
        col = per_window[:, h]
        col = col[np.isfinite(col)]
        out.append(_round(col.mean()) if len(col) else None)
    return out


# ---- backends -----------------------------------------------------------------------------------------------------

def backend_predictors(name: str, card: ModelCard, backends: list[str], threads: int) -> list[Predictor]:
    """One predictor `<name>@<backend>` per backend, the reference first (every other one is compared with it)."""
    names = [REFERENCE, *(b for b in backends if b != REFERENCE)]
    return [BackendPredictor(load_backend(b, card, threads), card, f'{name}@{b}') for b in names]


def accuracy_gate(reference: dict[str, Any], candidate: dict[str, Any]) -> dict[str, Any]:
    """A backend's per-horizon mean SSIM and PSNR minus the reference's (score()'s per-model results), and whether
    every difference is within SSIM_TOLERANCE and PSNR_TOLERANCE_DB. A horizon where one has a PSNR and the other
    none (all frames identical to the truth) fails."""
    def deltas(key: str) -> list[float | None]:
        return [None if (c is None) != (r is None) else 0.0 if c is None else round(c - r, 4)
                for c, r in zip(candidate[key], reference[key], strict=True)]

    ssim, psnr = deltas('ssim'), deltas('psnr')
    known_ssim, known_psnr = [d for d in ssim if d is not None], [d for d in psnr if d is not None]
    passed = (len(known_ssim) == len(ssim) and len(known_psnr) == len(psnr)
              and all(abs(d) <= SSIM_TOLERANCE for d in known_ssim)
              and all(abs(d) <= PSNR_TOLERANCE_DB for d in known_psnr))
    return {'ssim_delta': ssim, 'psnr_delta_db': psnr,
            'worst_ssim_delta': max(known_ssim, key=abs, default=None),
            'worst_psnr_delta_db': max(known_psnr, key=abs, default=None),
            'tolerance': {'ssim': SSIM_TOLERANCE, 'psnr_db': PSNR_TOLERANCE_DB}, 'passed': passed}


def backend_report(result: dict[str, Any], model: str) -> dict[str, dict[str, Any]]:
    """The accuracy gate of every `<model>@<backend>` in score()'s result against `<model>@<REFERENCE>`."""
    scored = {key.partition('@')[2]: m for key, m in result['models'].items() if key.partition('@')[0] == model}
    return {name: accuracy_gate(scored[REFERENCE], m) | {'split': result.get('split', '')}
            for name, m in scored.items() if name != REFERENCE}


def backend_markdown(result: dict[str, Any]) -> str:
    """The backends' accuracy against float32 ONNX Runtime, as a table per backend."""
    lines = [f'Backends against float32 {REFERENCE} on the **{result["split"]}** split ({result["n_windows"]} '
             f'held-out windows), per horizon; gate: |ΔSSIM| ≤ {SSIM_TOLERANCE}, |ΔPSNR| ≤ {PSNR_TOLERANCE_DB} dB '
             'at every horizon.', '',
             '| backend | ΔSSIM per horizon | ΔPSNR dB per horizon | worst ΔSSIM / ΔPSNR | gate |',
             '|---|---|---|---|---|']
    for name, g in result['backends'].items():
        cell = ' '.join('—' if d is None else f'{d:+.4f}' for d in g['ssim_delta'])
        cell_p = ' '.join('—' if d is None else f'{d:+.2f}' for d in g['psnr_delta_db'])
        lines.append(f"| {name} | {cell} | {cell_p} | {g['worst_ssim_delta']:+.4f} / {g['worst_psnr_delta_db']:+.2f} "
                     f"| {'passed' if g['passed'] else 'failed'} |")
    return '\n'.join(lines) + '\n'


# ---- reports ------------------------------------------------------------------------------------------------------

METRICS = (('ssim', 'SSIM ↑', '{:.3f}'), ('psnr', 'PSNR dB ↑', '{:.2f}'), ('mse', 'MSE ↓', '{:.4f}'),
           ('position_error_px', 'position error px ↓', '{:.2f}'))


def markdown(result: dict[str, Any]) -> str:
    n_out = len(next(iter(result['models'].values()))['ssim'])
    period = result['data']['frame_period']
    head = '| model | ' + ' | '.join(f'{(h + 1) * period:.1f} s' for h in range(n_out)) + ' |'
    rule = '|---|' + '---:|' * n_out
    part = {'test': 'test', 'val': 'validation'}[result.get('part', 'test')]
    videos = result.get('videos', result.get('test_videos', []))
    lines = [f'Split **{result["split"]}**: {result["n_windows"]} {part} windows from {len(videos)} '
             f'videos; horizon k is k × {period} s ahead.', '']
    for key, title, fmt in METRICS:
        lines += [f'**{title}**', '', head, rule]
        for name, m in result['models'].items():
            cells = ['—' if v is None else fmt.format(v) for v in m[key]]
            lines.append(f'| {name} | ' + ' | '.join(cells) + ' |')
        lines.append('')
    lines.append('Position-miss rate (no foreground found in the prediction where the mover is visible): ' + ', '.join(
        f'{name} {np.mean([r for r in m["position_miss_rate"] if r is not None]):.2f}'
        for name, m in result['models'].items()) + '.')
    for key, title, fmt in METRICS[:2]:
        if not result.get('by_environment'):
            break
        lines += ['', f'**{title} per environment** (windows: ' + ', '.join(
            f'{env} {e["n_windows"]}' for env, e in result['by_environment'].items()) + ')', '',
                  '| environment | model | ' + head.removeprefix('| model | '), '|---' + rule]
        for env, e in result['by_environment'].items():
            for name, m in e['models'].items():
                cells = ['—' if v is None else fmt.format(v) for v in m[key]]
                lines.append(f'| {env} | {name} | ' + ' | '.join(cells) + ' |')
    floor = result.get('estimator_vs_manifest_px', {})
    if result.get('position_truth') == 'projected_pose':
        lines += ['', 'Moving camera: the position error is measured against the crosser\'s true pose projected '
                  'through the camera model: the centroid of the foreground blob nearest to it, the foreground of '
                  'each predicted frame against the window\'s inputs warped to its planned view (median); the same '
                  'estimator on the true frames lies '
                  f"{floor.get('median') or float('nan'):.2f} px (median; 90th percentile "
                  f"{floor.get('p90') or float('nan'):.2f} px) from that pose."]
    return '\n'.join(lines) + '\n'


def plot_curves(result: dict[str, Any], key: str, ylabel: str, path: Path) -> None:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.5), dpi=120)
    period = result['data']['frame_period']
    for name, m in result['models'].items():
        ys = [np.nan if v is None else v for v in m[key]]
        ax.plot([(h + 1) * period for h in range(len(ys))], ys, marker='o', label=name)
    ax.set_xlabel('horizon (s)')
    ax.set_ylabel(ylabel)
    ax.set_title(f'{ylabel} vs horizon, {result["split"]} split' + (
        ', validation' if result.get('part') == 'val' else ''))
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_environments(result: dict[str, Any], path: Path) -> None:
    """SSIM against horizon in each environment, one panel each (the paper's Fig. 8)."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    envs = result['by_environment']
    period = result['data']['frame_period']
    fig, axes = plt.subplots(1, len(envs), figsize=(3.2 * len(envs), 3.0), dpi=120, sharey=True, squeeze=False)
    for ax, (env, e) in zip(axes[0], envs.items(), strict=True):
        for name, m in e['models'].items():
            ys = [np.nan if v is None else v for v in m['ssim']]
            ax.plot([(h + 1) * period for h in range(len(ys))], ys, marker='o', markersize=3, label=name)
        ax.set_title(f'{env} ({e["n_windows"]} windows)', fontsize=9)
        ax.set_xlabel('horizon (s)')
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel('SSIM')
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_filmstrip(inputs: np.ndarray, target: np.ndarray, preds: dict[str, np.ndarray], period: float,
                   path: Path) -> None:
    """Rows: ground truth, then each model; columns: the last input frame, then the predicted horizons."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    rows = [('ground truth', np.concatenate([inputs[-1:], target]))]
    rows += [(name, np.concatenate([inputs[-1:], p])) for name, p in preds.items()]
    n_cols = len(rows[0][1])
    fig, axes = plt.subplots(len(rows), n_cols, figsize=(1.2 * n_cols, 1.3 * len(rows)), dpi=120, squeeze=False)
    for r, (name, frames) in enumerate(rows):
        for c in range(n_cols):
            ax = axes[r][c]
            img = frames[c].transpose(1, 2, 0)
            ax.imshow(img[..., 0] if img.shape[-1] == 1 else img, cmap='gray', vmin=0, vmax=1)
            ax.set_xticks([])
            ax.set_yticks([])
            if r == 0:
                ax.set_title('input t' if c == 0 else f'+{c * period:.1f} s', fontsize=7)
            if c == 0:
                ax.set_ylabel(name, fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def add_ego_warp(predictors: list[Predictor], spec: DataSpec, videos: list[Any]) -> None:
    """On moving-camera footage (manifest `ego` and `camera`): the ego-warp baseline beside copy-last, and the warp
    given to the models that composite against it. One camera for all the videos."""
    from prom_predictor.ego_warp import EgoWarp

    if not moving_camera(videos):
        if any(getattr(p, 'needs_warp', False) for p in predictors):
            raise ConfigError('an ego-warp model needs moving-camera footage with a camera model in its manifest')
        return
    cameras = {json.dumps(v.meta['camera'], sort_keys=True) for v in videos}
    if len(cameras) > 1:
        raise ConfigError(f'the test videos have {len(cameras)} different cameras: the ego warp takes one')
    source = make_windows(videos, spec, spec.test_step)
    camera = source.camera(0)
    assert camera is not None
    warp = EgoWarp(camera, source.frame_period(0), spec.n_out)
    for p in predictors:
        if hasattr(p, 'warp'):
            p.warp = warp
    predictors.append(warp)


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def trained_data(path: str) -> dict[str, Any]:
    """The data record a model was trained with (a card's training.data, a checkpoint's data); {} if none."""
    from prom_predictor.train import load_checkpoint, run_checkpoint

    p = Path(path)
    if (p.is_dir() and (p / 'card.json').is_file()) or p.suffix == '.json':
        card = load_card(p, verify=False)
        return dict(card.training.get('data', {}), frame_period=card.frame_period)
    p = run_checkpoint(p)
    return dict(load_checkpoint(p).get('data', {})) if p.is_file() else {}


def trained_on(recorded: dict[str, Any], spec: DataSpec, synthetic: int | None) -> bool:
    """Whether `spec.root` is the data of a training record (its source, or a manifest sha256 from before)."""
    from prom_predictor.data import data_source

    want = dict(recorded.get('source') or {})
    if 'manifest_sha256' in recorded:
        want.setdefault('manifest_sha256', recorded['manifest_sha256'])
    if not want:
        return str(recorded.get('root', '')) == spec.root
    found = data_source(spec, synthetic)
    keys = [k for k in ('manifest_sha256', 'listing_sha256') if k in want] or ['kind', 'videos']
    return all(found.get(k) == want.get(k) for k in keys)


# evaluate's split options: dest -> (DataSpec field, default when no model records one)
SPLIT_OPTIONS = {'split': ('split', 'auto'), 'split_seed': ('seed', 0), 'test_fraction': ('test_fraction', 0.25),
                 'val_fraction': ('val_fraction', 0.15), 'held_out_goal': ('held_out_goal', DEFAULT_HELD_OUT_GOAL),
                 'frame_period': ('frame_period', DataSpec.frame_period), 'topic': ('topic', DataSpec.topic)}


def _main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog='evaluate', description=__doc__.split('\n')[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--data', help='footage folder (as train reads it)')
    src.add_argument('--synthetic', type=int, metavar='N', help='N moving-squares clips instead (smoke tests)')
    p.add_argument('--topic', help="the bags' image topic (default: the first model's, else each bag's only one)")
    p.add_argument('--part', choices=('test', 'val'), default='test',
                   help='score the test part, or the validation part (model choices are made on this one)')
    p.add_argument('--split', choices=SPLITS, help="default: the first model's, else auto")
    p.add_argument('--held-out-goal', help="x,y in metres (default: the first model's, else 0.5,-0.5)")
    p.add_argument('--split-seed', type=int, help="default: the first model's, else 0")
    p.add_argument('--test-fraction', type=float, help="default: the first model's, else 0.25")
    p.add_argument('--val-fraction', type=float, help="default: the first model's, else 0.15 (0 for a model "
                   'trained before there was a validation split)')
    p.add_argument('--frame-period', type=float, help="seconds between model frames (default: the first model's, "
                   'else 0.1)')
    p.add_argument('--model', action='append', default=[], metavar='NAME=PATH',
                   help='a trained model: a run folder (its best.pt), a checkpoint or a model card (repeat)')
    p.add_argument('--test-step', type=int, default=DataSpec.test_step, help='source frames between test windows')
    p.add_argument('--fg-threshold', type=float, default=FG_THRESHOLD)
    p.add_argument('--backend', action='append', default=[], choices=[*BACKENDS, 'all'],
                   help="run each model card through this inference backend (repeat; 'all': every backend its card "
                   'has files for) and compare it with float32 onnxruntime')
    p.add_argument('--threads', type=int, default=2)
    p.add_argument('--out', required=True, help='output prefix: <out>.json, <out>.md, <out>_*.png')
    args = p.parse_args(argv)

    import torch

    from prom_predictor.train import parse_goal

    torch.set_num_threads(args.threads)
    predictors: list[Predictor] = []
    shapes: list[tuple[int, int, int, int]] = []  # (n_in, n_out, size, channels) of each model
    for item in args.model:
        name, sep, path = item.partition('=')
        if not sep or not name or not path:
            raise ConfigError(f'--model takes NAME=PATH, got {item!r}')
        if args.backend:
            if not (Path(path).is_dir() or path.endswith('.json')):
                raise ConfigError(f'--backend runs model cards: {path} is not a card (export the checkpoint first)')
            card = load_card(path)
            wanted = [b for b in BACKENDS if b == REFERENCE or b in card.backends] if 'all' in args.backend \
                else args.backend
            predictors += backend_predictors(name, card, wanted, args.threads)
            shapes.append((card.n_in, card.n_out, card.height, card.channels))
        else:
            predictor = load_predictor(name, path)
            predictors.append(predictor)
            cfg = cast(Any, predictor.model).cfg
            shapes.append((cfg.n_in, cfg.n_out, cfg.height, cfg.channels))
    n_in, n_out, size, channels = shapes[0] if shapes else (10, 10, 64, 1)
    predictors += [make(n_out) for make in BASELINES.values()]
    # The split is the first model's own, so that its validation and test parts are the ones it was kept from.
    recorded = trained_data(args.model[0].partition('=')[2]) if args.model else {}
    root = args.data or f'synthetic:{args.synthetic}'
    if recorded and not trained_on(recorded, DataSpec(root=root), args.synthetic):
        # other data than the model's: its split settings mean nothing here (its frame period still does)
        recorded = {'frame_period': recorded['frame_period']} if 'frame_period' in recorded else {}
        print(f'{root} is not the data the first model was trained on: its split settings are not used')
    recorded.setdefault('val_fraction', 0.0 if 'split' in recorded else SPLIT_OPTIONS['val_fraction'][1])
    chosen = {field: getattr(args, dest) if getattr(args, dest) is not None else recorded.get(field, default)
              for dest, (field, default) in SPLIT_OPTIONS.items()}
    goal = chosen['held_out_goal']
    chosen['held_out_goal'] = parse_goal(goal) if isinstance(goal, str) else (float(goal[0]), float(goal[1]))
    spec = DataSpec(root=root, height=size, width=size, grey=channels == 1,
                    n_in=n_in, n_out=n_out, test_step=args.test_step, **chosen)
    splits = load_splits(spec, args.synthetic)
    videos = splits.part(args.part)
    add_ego_warp(predictors, spec, videos)
    spec = DataSpec(**{**spec.__dict__, 'split': splits.split})
    result = score(predictors, spec, videos, threshold=args.fg_threshold)
    result = {'split': splits.split, 'part': args.part, 'data': spec.to_json(), 'videos': [v.name for v in videos],
              'models_from': {item.partition('=')[0]: item.partition('=')[2] for item in args.model},
              'command': shlex.join(['evaluate', *argv]), **result}
    if args.backend:
        result['backends'] = {name: report for item in args.model
                              if (report := backend_report(result, name := item.partition('=')[0]))}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix('.json').write_text(json.dumps(result, indent=2) + '\n')
    out.with_suffix('.md').write_text(markdown(result) + ''.join(
        '\n' + backend_markdown(dict(result, backends=r)) for r in result.get('backends', {}).values()))
    plot_curves(result, 'ssim', 'SSIM', out.with_name(out.name + '_ssim.png'))
    plot_curves(result, 'psnr', 'PSNR (dB)', out.with_name(out.name + '_psnr.png'))
    plot_curves(result, 'position_error_px', 'position error (px)', out.with_name(out.name + '_position.png'))
    if result['by_environment']:
        plot_environments(result, out.with_name(out.name + '_environments.png'))
    source = make_windows(videos, spec, spec.test_step)
    window = source[result['filmstrip_window']].astype(np.float32)[None] / 255.0
    motion = source.motion(result['filmstrip_window'])[None]
    preds = {p.name: p.predict(window[:, :n_in], motion)[0] for p in predictors}
    plot_filmstrip(window[0, :n_in], window[0, n_in:], preds, spec.frame_period,
                   out.with_name(out.name + '_filmstrip.png'))
    print(out.with_suffix('.md').read_text())
    return 0


if __name__ == '__main__':
    sys.exit(main())
