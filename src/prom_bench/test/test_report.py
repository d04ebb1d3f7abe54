"""The results file keeps one entry per environment and family, and the tables show every policy × family with
its interval."""
from __future__ import annotations

import json

from prom_bench.episodes import BenchConfig, Episode
from prom_bench.report import entry, markdown, merge, plot, readme_table


def episodes(outcomes: str, policy: str) -> list[Episode]:
    names = {'G': 'goal', 'C': 'collision', 'T': 'timeout'}
    return [Episode(policy, seed, names[o], 15.0, 0.3, 0.0, 3.5, 0.1, 1.0, family='ahead')
            for seed, o in enumerate(outcomes)]


def run_entry(family: str, outcomes: dict[str, str]) -> dict:
    config = BenchConfig(family=family, episodes=len(next(iter(outcomes.values()))))
    return entry(config, {p: episodes(o, p) for p, o in outcomes.items()}, 'cmd', 'today', 1.0, {'id': 'm'})


def test_a_family_rerun_replaces_its_entry_and_keeps_the_others(tmp_path):
    path = tmp_path / 'closed_loop.json'
    results = merge(path, run_entry('ahead', {'mpc_oracle': 'GGGG'}))
    path.write_text(json.dumps(results))
    results = merge(path, run_entry('side', {'mpc_oracle': 'GCGT'}))
    path.write_text(json.dumps(results))
    results = merge(path, run_entry('ahead', {'mpc_oracle': 'GGGC', 'straight': 'CCCC'}))
    assert [r['family'] for r in results['runs']] == ['ahead', 'side']
    assert results['runs'][0]['policies']['mpc_oracle']['summary']['success_rate'] == 0.75
    table = markdown(results)
    assert '| `mpc_oracle` | 75% [30%, 95%] / 25% | 50% [15%, 85%] / 25% |' in table
    assert '| `straight` | 0% [0%, 49%] / 100% | – |' in table
    assert '| `mpc_oracle` | 3 / 1 (0) / 0 | 2 / 1 (0) / 1 |' in table, 'goals / collisions (out of view) / time-outs'
    assert readme_table(results) in table
    plot(results, tmp_path / 'closed_loop.png')
    assert (tmp_path / 'closed_loop.png').stat().st_size > 1000


def test_each_table_says_which_planner_settings_its_episodes_ran_on():
    held = entry(BenchConfig(family='ahead', episodes=2, extrapolation='hold', detour_patience=0.0),
                 {'mpc_oracle': episodes('GG', 'mpc_oracle')}, 'cmd', 'today', 1.0, {'id': 'm'})
    table = readme_table({'runs': [held]})
    assert 'obstacle_extrapolation: hold' in table and 'detour_patience: 0.0' in table
    older = {**held, 'obstacle_extrapolation': 'constant_velocity'}
    del older['planner']   # an entry written before the settings were recorded
    assert 'obstacle_extrapolation: constant_velocity, the rest: not recorded)' in readme_table({'runs': [older]})
