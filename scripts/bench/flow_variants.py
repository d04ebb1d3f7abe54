#!/usr/bin/env python3
"""How much is there to win at the near horizons? Optical-flow extrapolation (prom_predictor.baselines.OpticalFlow)
by DIS preset and by the number of frame pairs its flow is averaged over, scored as `evaluate` scores (the same
windows, SSIM and PSNR per horizon) on a dataset's test part. The `optical_flow` baseline is ultrafast, 1 pair.

    source scripts/env.sh && python scripts/bench/flow_variants.py --data data/arm_paper   # 1,128 windows, ~3 min
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from prom_common.cli import run_cli
from prom_predictor.baselines import OpticalFlow
from prom_predictor.data import DataSpec, load_splits
from prom_predictor.evaluate import score

VARIANTS = [('ultrafast', 1), ('fast', 1), ('medium', 1), ('ultrafast', 2), ('ultrafast', 3), ('ultrafast', 5),
            ('medium', 3)]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--data', required=True, help='footage the footage reader reads (a prom_sim dataset here)')
    parser.add_argument('--split', default='trajectory')
    parser.add_argument('--cache-dir', default='', help="the footage reader's cache of decoded, resized frames")
    parser.add_argument('--out', type=Path, help='JSON of the per-horizon means (default: print only)')
    args = parser.parse_args(argv)
    spec = DataSpec(root=args.data, split=args.split, cache_dir=args.cache_dir)
    splits = load_splits(spec, None)
    predictors = [OpticalFlow(spec.n_out, name=f'{preset}_{pairs}', pairs=pairs, preset=preset)
                  for preset, pairs in VARIANTS]
    result = score(predictors, spec, splits.test)  # type: ignore[arg-type]
    models = result['models']
    print(f"{result['n_windows']} test windows of {args.data} ({args.split} split); DIS preset_pairs by horizon")
    for metric in ('psnr', 'ssim'):
        print(f'\n{metric}   ' + ' '.join(f'{(k + 1) / 10:>7.1f}s' for k in range(spec.n_out)))
        for name, m in models.items():
            print(f'{name:12s}' + ' '.join(f'{v:8.4f}' for v in m[metric]))
    if args.out:
        args.out.write_text(json.dumps({'command': 'python scripts/bench/flow_variants.py ' + ' '.join(argv),
                                        'n_windows': result['n_windows'],
                                        'models': {n: {k: m[k] for k in ('psnr', 'ssim')} for n, m in models.items()}},
                                       indent=1) + '\n')
        print(f'written: {args.out}', file=sys.stderr)
    return 0


if __name__ == '__main__':
    raise SystemExit(run_cli(main))
