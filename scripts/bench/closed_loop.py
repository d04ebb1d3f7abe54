#!/usr/bin/env python3
"""Closed-loop benchmark: does planning on PROM-Net's predicted frames beat simpler obstacle sources?

The same seeded episodes of one scenario family (prom_sim.scenarios) for every policy (prom_bench.policies), in
SimEnv with the camera and noisy odometry the node publishes; no ROS. Each finished episode is appended to
docs/results/closed_loop/<environment>-<family>[-what its settings change].jsonl (committed), so a stopped run
resumes where it stopped.

    source scripts/env.sh && python scripts/bench/closed_loop.py --family ahead --quick      # a smoke run
    python scripts/bench/closed_loop.py --family ahead --episodes 100 --workers 2

Writes docs/results/closed_loop.json (an entry per environment and family), .md and .png, and docs/closed_loop.md
and the README: the planner's defaults only; an ablation (other planner settings, --without-critics,
--no-fallback) writes its own --out.
"""
from __future__ import annotations

import argparse
import datetime
import json
import shlex
import sys
import time
from pathlib import Path

from mpc_planner.config import ALL_CRITICS
from prom_bench.episodes import EXTRAPOLATIONS, BenchConfig, Episode, logged, models_of, run
from prom_bench.policies import POLICIES
from prom_bench.report import entry, markdown, merge, plot, readme_table, update_doc
from prom_common.cli import run_cli
from prom_common.errors import ConfigError
from prom_predictor.config import DEFAULT_MODEL
from prom_predictor.model_card import load_card
from prom_sim.scenarios import FAMILIES

REPO = Path(__file__).resolve().parents[2]
SHIPPED_MODEL = REPO / DEFAULT_MODEL   # the node's default model
DEFAULT_OUT = REPO / 'docs' / 'results' / 'closed_loop.json'
DOC = REPO / 'docs' / 'closed_loop.md'
README = REPO / 'README.md'


def names(text: str, allowed: tuple[str, ...] | list[str], what: str) -> list[str]:
    chosen = [p.strip() for p in text.split(',') if p.strip()]
    unknown = [p for p in chosen if p not in allowed]
    if unknown:
        raise ConfigError(f"unknown {what} {', '.join(unknown)}: choose from {', '.join(allowed)}")
    return chosen


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--family', default=BenchConfig.family, choices=sorted(FAMILIES))
    parser.add_argument('--environment', default=BenchConfig.environment, help='prom_sim environment (look)')
    parser.add_argument('--model', default=str(SHIPPED_MODEL), help='model card of mpc_prom_net')
    parser.add_argument('--ego-model', default=BenchConfig.ego_model,
                        help='mpc_prom_net_ego: the model card (export) of an ego-motion-aware PROM-Net')
    parser.add_argument('--episodes', type=int, default=BenchConfig.episodes)
    parser.add_argument('--seed', type=int, default=BenchConfig.seed, help='first seed; episodes use seed, seed+1..')
    parser.add_argument('--max-steps', type=int, default=BenchConfig.max_steps, help='0.1 s steps per episode')
    parser.add_argument('--policies', default='',
                        help='comma-separated subset of ' + ', '.join(POLICIES) + ' (default: all; mpc_prom_net_ego '
                        'with --ego-model)')
    parser.add_argument('--threads', type=int, default=BenchConfig.threads, help='ONNX Runtime threads per worker')
    parser.add_argument('--workers', type=int, default=1, help='processes running episodes (same results)')
    parser.add_argument('--without-critics', default='', metavar='A,B',
                        help='leave these mpc_planner critics out of every MPC policy (an ablation)')
    parser.add_argument('--no-fallback', action='store_true',
                        help="the predicted-frame policies without the predictor node's fallback_to_copy_last (an "
                        'ablation; the node and the benchmark have it on)')
    parser.add_argument('--obstacle-extrapolation', default=BenchConfig.extrapolation,
                        choices=EXTRAPOLATIONS,
                        help="every MPC policy's mpc_planner obstacle_extrapolation (default: the planner's; "
                        'another is an ablation, logged apart)')
    parser.add_argument('--background-compensation', action=argparse.BooleanOptionalAction,
                        default=BenchConfig.compensation,
                        help="every MPC policy's mpc_planner background_compensation (default: the planner's, off; "
                        'on is an ablation, logged apart: the camera frames and predictions without motion get a '
                        'background warped by the ego-motion)')
    parser.add_argument('--min-obstacle-height', type=float, default=BenchConfig.min_obstacle_height, metavar='M',
                        help="every MPC policy's mpc_planner min_obstacle_height (default: the planner's; another is "
                        'an ablation, logged apart)')
    parser.add_argument('--detour-patience', type=float, default=BenchConfig.detour_patience, metavar='S',
                        help="every MPC policy's mpc_planner detour_patience (default: the planner's; another is "
                             'logged apart)')
    parser.add_argument('--quick', action='store_true', help='a smoke run: 3 episodes, 150 steps, not recorded')
    parser.add_argument('--report-only', action='store_true',
                        help='run nothing: report the episodes the log already has (each policy with its own count)')
    parser.add_argument('--log', default=None, help='per-episode log to resume from (default docs/results/'
                        'closed_loop/<environment>-<family>[-what the settings change].jsonl, '
                        'prom_bench.episodes.LOG_REFERENCE; --quick: none)')
    parser.add_argument('--out', default=str(DEFAULT_OUT), help='results JSON (.md and .png beside it)')
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.max_steps < 1:
        raise ConfigError('--episodes and --max-steps must be at least 1')
    policies = names(args.policies or ','.join(p for p in POLICIES if p != 'mpc_prom_net_ego' or args.ego_model),
                     POLICIES, 'policy')
    if 'mpc_prom_net_ego' in policies and not args.ego_model:
        raise ConfigError('mpc_prom_net_ego needs --ego-model (the model card of an ego-motion-aware PROM-Net, '
                          'from export)')
    without = tuple(names(args.without_critics, ALL_CRITICS, 'critic'))
    config = BenchConfig(family=args.family, environment=args.environment, episodes=3 if args.quick else args.episodes,
                         seed=args.seed, max_steps=150 if args.quick else args.max_steps, threads=args.threads,
                         without_critics=without, ego_model=args.ego_model,
                         fallback=not args.no_fallback, extrapolation=args.obstacle_extrapolation,
                         compensation=args.background_compensation, min_obstacle_height=args.min_obstacle_height,
                         detour_patience=args.detour_patience)
    if not args.quick:
        config.check_out(args.out, DEFAULT_OUT)   # it and the README hold the planner's defaults
    card = load_card(args.model)
    ego_card = load_card(args.ego_model) if args.ego_model and 'mpc_prom_net_ego' in policies else None
    log = None if args.quick else Path(args.log or REPO / 'docs' / 'results' / 'closed_loop' / config.log_name)
    if log is not None:
        log.parent.mkdir(parents=True, exist_ok=True)

    def progress(e: Episode) -> None:
        print(f'{e.family} {e.policy:22s} seed {e.seed:3d}: {e.outcome:9s} t={e.time_s:5.1f} s '
              f'clearance {e.min_clearance_m:+.2f} m ({e.wall_s:.1f} s wall)', flush=True)

    started = time.perf_counter()
    print(f'{config.family} ({FAMILIES[config.family].description}), model {card.id}', flush=True)
    if args.report_only:
        if log is None or not log.is_file():
            raise ConfigError(f'--report-only: no episode log at {log}')
        found = logged(log, config, models_of(policies, card, ego_card))
        episodes = {p: [e for (q, _), e in sorted(found.items()) if q == p] for p in policies}
        episodes = {p: rows for p, rows in episodes.items() if rows}
        if not episodes:
            raise ConfigError(f'--report-only: the log {log} has no episodes of these policies (and models)')
    else:
        episodes = run(config, card, policies, args.workers, log, progress)
    new = entry(config, episodes, shlex.join(['python', 'scripts/bench/closed_loop.py', *argv]),
                datetime.datetime.now(datetime.UTC).strftime('%Y-%m-%d %H:%M UTC'),
                round(time.perf_counter() - started, 1),
                {'id': card.id, 'name': card.name, 'frame_period_s': card.frame_period, 'n_in': card.n_in,
                 'n_out': card.n_out, **({'ego_model': ego_card.id}
                                         if ego_card is not None and 'mpc_prom_net_ego' in episodes else {})})
    results = merge(Path(args.out), new) if not args.quick else {'benchmark': 'closed_loop', 'runs': [new]}
    table = markdown(results)
    print(table)
    if args.quick:
        return 0
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=1) + '\n')
    out.with_suffix('.md').write_text(table)
    plot(results, out.with_suffix('.png'))
    if out.resolve() == DEFAULT_OUT.resolve():
        update_doc(DOC, table)
        update_doc(README, readme_table(results) + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(run_cli(main))
