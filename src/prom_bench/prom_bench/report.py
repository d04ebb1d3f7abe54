"""Results of the closed-loop benchmark: one JSON for every family run so far, a Markdown table, a plot.

docs/results/closed_loop.json holds one entry per (environment, family); a new run of a family replaces its entry
and keeps the others, so the families can be run one at a time (each takes minutes to hours on two cores).
"""
from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import Any

from prom_bench.episodes import (
    HIT_MARGIN,
    HIT_RANGE,
    HIT_STEPS,
    OUT_OF_VIEW_DEG,
    BenchConfig,
    Episode,
    collided_out_of_view,
    summarise,
)

RESULTS_BEGIN, RESULTS_END = '<!-- closed_loop results -->', '<!-- /closed_loop results -->'


def entry(config: BenchConfig, episodes: dict[str, list[Episode]], command: str, date: str, wall_s: float,
          model: dict[str, Any]) -> dict[str, Any]:
    most = max(len(rows) for rows in episodes.values())
    return {'family': config.family, 'environment': config.environment, 'episodes': most,
            'seeds': f'{config.seed}..{config.seed + most - 1}', 'max_steps': config.max_steps,
            'without_critics': list(config.without_critics), 'fallback': config.fallback,
            'planner': config.planner, 'command': command,
            'date': date, 'wall_s': wall_s,
            'model': model,
            'policies': {name: {'summary': summarise(rows),
                                'episodes': [{**asdict(e), 'success': e.success} for e in rows]}
                         for name, rows in episodes.items()}}


def merge(path: Path, new: dict[str, Any]) -> dict[str, Any]:
    """The results file with `new` in place of the earlier entry of the same environment and family."""
    old = json.loads(path.read_text()) if path.is_file() else {}
    runs = [r for r in old.get('runs', []) if (r.get('environment'), r.get('family'))
            != (new['environment'], new['family'])]
    return {'benchmark': 'closed_loop', 'runs': sorted([*runs, new], key=lambda r: (r['environment'], r['family']))}


def _cell(summary: dict[str, Any], key: str) -> str:
    low, high = summary[f'{key}_95']
    return f"{summary[f'{key}_rate']:.0%} [{low:.0%}, {high:.0%}]"


def success_table(results: dict[str, Any], environment: str) -> list[str]:
    """Policies × families of one environment: success [95 % interval] / collision rate."""
    runs = [r for r in results['runs'] if r['environment'] == environment]
    policies = list(dict.fromkeys(p for r in runs for p in r['policies']))
    counts = ', '.join(f"{r['family']}: {r['episodes']} episodes" for r in runs)
    lines = [f'**{environment}** — success [95 % interval] / collisions, per family ({counts}; {settings(runs)}):',
             '',
             '| policy | ' + ' | '.join(f"`{r['family']}`" for r in runs) + ' |', '|---|' + '---|' * len(runs)]
    for name in policies:
        cells = []
        for r in runs:
            s = r['policies'].get(name, {}).get('summary')
            fewer = '' if s is None or s['episodes'] == r['episodes'] else f" (n = {s['episodes']})"
            cells.append('–' if s is None else f"{_cell(s, 'success')} / {s['collision_rate']:.0%}{fewer}")
        lines.append(f'| `{name}` | ' + ' | '.join(cells) + ' |')
    return lines + ['']


def settings(runs: list[dict[str, Any]]) -> str:
    """The mpc_planner settings the runs were made with (an entry written before they were recorded has only its
    obstacle_extrapolation)."""
    seen = {tuple(sorted(r.get('planner', {'obstacle_extrapolation': r.get('obstacle_extrapolation'),
                                           'the rest': 'not recorded'}).items())) for r in runs}
    return ' | '.join(', '.join(f'{k}: {v}' for k, v in one) for one in sorted(seen, key=str))


def readme_table(results: dict[str, Any]) -> str:
    """The success tables alone, for the README."""
    lines: list[str] = []
    for environment in sorted({r['environment'] for r in results['runs']}):
        lines += success_table(results, environment)
    return '\n'.join(lines)


def markdown(results: dict[str, Any]) -> str:
    """One table per environment: policies × families, success and collision rates with Wilson 95 % intervals."""
    lines: list[str] = []
    for environment in sorted({r['environment'] for r in results['runs']}):
        runs = [r for r in results['runs'] if r['environment'] == environment]
        policies = list(dict.fromkeys(p for r in runs for p in r['policies']))
        lines += success_table(results, environment)
        lines += ['Mean time to goal (s, successful episodes) / mean minimum clearance (m):', '',
                  '| policy | ' + ' | '.join(f"`{r['family']}`" for r in runs) + ' |', '|---|' + '---|' * len(runs)]
        for name in policies:
            cells = []
            for r in runs:
                s = r['policies'].get(name, {}).get('summary')
                t = '–' if s is None or s['mean_time_to_goal_s'] is None else f"{s['mean_time_to_goal_s']:.1f}"
                c = '–' if s is None or s['mean_min_clearance_m'] is None else f"{s['mean_min_clearance_m']:.2f}"
                cells.append(f'{t} / {c}')
            lines.append(f'| `{name}` | ' + ' | '.join(cells) + ' |')
        lines.append('')
        lines += [f'Episodes by outcome: goal / collision (of them, with the crosser\'s centre beyond the camera\'s '
                  f'±{OUT_OF_VIEW_DEG:.0f}°) / time-out:', '',
                  '| policy | ' + ' | '.join(f"`{r['family']}`" for r in runs) + ' |', '|---|' + '---|' * len(runs)]
        for name in policies:
            cells = []
            for r in runs:
                cells.append(outcome_cell(r['policies'][name]) if name in r['policies'] else '–')
            lines.append(f'| `{name}` | ' + ' | '.join(cells) + ' |')
        lines.append('')
        lines += rate_table(runs, 'forecast_hit_rate',
                            f'Forecast hit rate (a crosser in view within {HIT_RANGE:g} m: step k put an obstacle '
                            f'within {HIT_MARGIN} m of where it truly was k frames later):')
        lines += rate_table(runs, 'forecast_precision',
                            f'Forecast precision (of the obstacle points within {HIT_RANGE:g} m at step k, the share '
                            f'within {HIT_MARGIN} m of a crosser where it truly was k frames later; the rest are '
                            'phantoms):')
    lines += ['Commands:', '']
    lines += [f"- `{r['command']}` ({r['date']}, {r['wall_s']:.0f} s wall, model `{r['model']['id']}`"
              + (f", ego model `{r['model']['ego_model']}`" if 'ego_model' in r['model'] else '') + ')'
              for r in results['runs']]
    return '\n'.join(lines) + '\n'


def outcome_cell(policy: dict[str, Any]) -> str:
    """'goals / collisions (out of view) / time-outs', counted over a policy's episodes in a results entry."""
    episodes = policy['episodes']
    count = (lambda outcome: sum(e['outcome'] == outcome for e in episodes))   # noqa: E731
    out = sum(collided_out_of_view(e['outcome'], e['bearing_at_closest_deg']) for e in episodes)
    return f"{count('goal')} / {count('collision')} ({out}) / {count('timeout')}"


def rate_table(runs: list[dict[str, Any]], key: str, title: str) -> list[str]:
    """Family × policy rows of a per-horizon rate of the summaries (`key`), for the policies that have it."""
    rated = [(r['family'], name, p['summary'].get(key)) for r in runs for name, p in r['policies'].items()
             if p['summary'].get(key)]
    if not rated:
        return []
    lines = [title, '', '| family | policy | ' + ' | '.join(f'k = {k}' for k in HIT_STEPS) + ' |',
             '|---|---|' + '---|' * len(HIT_STEPS)]
    for fam, name, rate in rated:
        cells = ['–' if rate[f'h{k}'] is None else f"{rate[f'h{k}']:.0%}" for k in HIT_STEPS]
        lines.append(f'| `{fam}` | `{name}` | ' + ' | '.join(cells) + ' |')
    return [*lines, '']


def plot(results: dict[str, Any], path: Path) -> None:
    """Success rate with its 95 % interval, one group of bars per family (of the environment with the most
    families run, the first of those)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    environments = [r['environment'] for r in results['runs']]
    shown = max(environments, key=environments.count)
    runs = [r for r in results['runs'] if r['environment'] == shown]
    policies = list(dict.fromkeys(p for r in runs for p in r['policies']))
    width = 0.8 / max(1, len(policies))
    fig, ax = plt.subplots(figsize=(max(6.0, 1.6 * len(runs)), 3.6))
    for i, name in enumerate(policies):
        xs, ys, low, high = [], [], [], []
        for j, r in enumerate(runs):
            s = r['policies'].get(name, {}).get('summary')
            if s is None:
                continue
            xs.append(j + (i - (len(policies) - 1) / 2) * width)
            ys.append(s['success_rate'])
            low.append(s['success_rate'] - s['success_95'][0])
            high.append(s['success_95'][1] - s['success_rate'])
        ax.bar(xs, ys, width, yerr=[low, high], capsize=2, label=name)
    ax.set_xticks(range(len(runs)), [r['family'] for r in runs])
    ax.set_ylabel('success rate (95 % interval)')
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, ncol=2, loc='lower left')
    ax.set_title(f"closed loop, {runs[0]['environment']}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def update_doc(doc: Path, table: str) -> None:
    """Put the results table between the markers of `doc` (so the doc always shows the committed JSON)."""
    if not doc.is_file():
        return
    text = doc.read_text()
    if RESULTS_BEGIN in text and RESULTS_END in text:
        head, rest = text.split(RESULTS_BEGIN, 1)
        doc.write_text(f'{head}{RESULTS_BEGIN}\n{table}{RESULTS_END}{rest.split(RESULTS_END, 1)[1]}')
