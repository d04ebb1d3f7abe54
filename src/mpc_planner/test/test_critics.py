"""One test per critic: each must prefer, among hand-made samples, the one a driver would choose; and which
critics score."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from mpc_planner.config import ALL_CRITICS, PlannerConfig
from mpc_planner.critics import CriticConfig, CriticData, GoalCritic, SmoothnessCritic, make_critics
from mpc_planner.data import ObstacleForecast, RobotState
from mpc_planner.errors import UnknownComponentError
from mpc_planner.obstacles import build_cost_map
from mpc_planner.optimizer import rollout
from prom_common.errors import ConfigError
from prom_common.params import from_values, param_fields

K, DT = 10, 0.1
CONFIG = PlannerConfig()


def critic_input(controls: dict[str, tuple[float, float]], goal=(2.0, 0.0), forecast=None, state=None,
                 jitter: dict[str, float] | None = None) -> tuple[CriticData, list[str]]:
    """Samples with constant (v, w) each (plus an optional alternating wobble of v), named for the assertions."""
    names = list(controls)
    state = state or RobotState()
    vx = np.array([[controls[n][0]] * K for n in names], dtype=np.float32).T    # (K, N), time-major
    wz = np.array([[controls[n][1]] * K for n in names], dtype=np.float32).T
    for name, amount in (jitter or {}).items():
        vx[:, names.index(name)] += amount * np.array([(-1) ** k for k in range(K)], dtype=np.float32)
    batch = rollout(vx, wz, DT)
    cost_map = None if forecast is None else build_cost_map(forecast.points, forecast.stamp, forecast.frame_period,
                                                            CONFIG)
    data = CriticData(batch=batch, state=state, model_dt=DT,
                      goal=np.array(goal, dtype=np.float32), forecast=forecast, cost_map=cost_map, forecast_x=batch.x,
                      forecast_y=batch.y, forecast_yaw=batch.yaw, forecast_steps=np.arange(K),
                      path_start=np.zeros(2, np.float32))
    return data, names


def scores(critic_name: str, data: CriticData, names: list[str]) -> dict[str, float]:
    (critic,) = make_critics(replace(CONFIG, critics=[critic_name])).values()
    cost = critic.score(data)
    assert cost.shape == (len(names),)
    return dict(zip(names, cost.tolist(), strict=True))


def wall_ahead(x: float) -> ObstacleForecast:
    """A row of obstacle points across the path at distance x, at every future step."""
    wall = np.column_stack([np.full(21, x), np.linspace(-0.5, 0.5, 21)])
    return ObstacleForecast(0.0, DT, [wall] * K, np.zeros(K), np.zeros(K))


def test_a_critic_scores_when_named_in_critics_and_enabled_with_its_own_settings():
    assert CONFIG.critics == ALL_CRITICS and len(ALL_CRITICS) == 7
    assert all(isinstance(getattr(CONFIG, name), CriticConfig) for name in ALL_CRITICS)
    config = replace(CONFIG, critics=['smoothness', 'goal', 'goal_angle'],
                     goal_angle=replace(CONFIG.goal_angle, enabled=False), goal=replace(CONFIG.goal, cost_weight=7.0))
    critics = make_critics(config)
    assert list(critics) == ['smoothness', 'goal'], 'in the order of critics; the disabled one left out'
    assert isinstance(critics['smoothness'], SmoothnessCritic) and isinstance(critics['goal'], GoalCritic)
    assert critics['goal'].config.cost_weight == 7.0
    with pytest.raises(UnknownComponentError, match='twirling'):
        make_critics(replace(CONFIG, critics=['goal', 'twirling']))


def test_each_critic_owns_its_parameters_named_after_it():
    names = {f.name: f for f in param_fields(PlannerConfig)}
    for critic in ALL_CRITICS:
        assert {f'{critic}.enabled', f'{critic}.cost_weight'} <= set(names)
    assert names['critics'].spec.read_only, 'chosen at start-up; <name>.enabled switches one at run time'
    config = from_values(PlannerConfig, {'obstacles': {'collision_cost': 500}, 'goal_angle.threshold_to_consider': 1})
    assert config.obstacles.collision_cost == 500.0 and config.goal_angle.threshold_to_consider == 1.0
    with pytest.raises(ConfigError, match="'path_align.cost_weight'.*below the minimum"):
        from_values(PlannerConfig, {'path_align.cost_weight': -1.0})
    with pytest.raises(ConfigError, match='critics: unknown twirling'):
        from_values(PlannerConfig, {'critics': ['goal', 'twirling']})
    with pytest.raises(ConfigError, match='critics: goal named more than once'):
        from_values(PlannerConfig, {'critics': ['goal', 'smoothness', 'goal']})


def test_goal_critic_prefers_driving_toward_the_goal_and_faster():
    data, names = critic_input({'toward': (0.5, 0.0), 'slow': (0.2, 0.0), 'away': (-0.1, 0.0), 'turn': (0.5, 1.5)})
    s = scores('goal', data, names)
    assert s['toward'] < s['slow'] < s['away'] and s['toward'] < s['turn']


def test_obstacles_critic_charges_a_collision_and_nothing_for_a_clear_path():
    data, names = critic_input({'into': (0.5, 0.0), 'stop': (0.0, 0.0), 'short': (0.1, 0.0)},
                               forecast=wall_ahead(0.5))
    s = scores('obstacles', data, names)
    assert s['into'] >= CONFIG.obstacles.collision_cost        # reaches 0.5 m within the 1 s horizon
    assert s['stop'] < s['short'] < CONFIG.obstacles.collision_cost   # the nearer to the inflated wall, the dearer
    assert s['stop'] >= 0.0


def test_obstacles_critic_without_a_forecast_costs_nothing():
    data, names = critic_input({'a': (0.5, 0.0), 'b': (0.0, 1.0)})
    assert set(scores('obstacles', data, names).values()) == {0.0}


def test_area_growth_critic_prefers_slowing_or_turning_away_from_a_looming_obstacle():
    looming = ObstacleForecast(0.0, DT, [np.zeros((0, 2))] * K, np.linspace(0.1, 1.0, K), np.full(K, 0.0))
    data, names = critic_input({'toward': (0.5, 0.0), 'slower': (0.2, 0.0), 'stop': (0.0, 0.0),
                                'turn_away': (0.5, 1.5)}, forecast=looming)
    s = scores('area_growth', data, names)
    assert s['toward'] > s['slower'] > s['stop'] == 0.0
    assert s['turn_away'] < s['toward']


def test_smoothness_critic_prefers_steady_controls_close_to_the_current_velocity():
    data, names = critic_input({'steady': (0.3, 0.0), 'wobbly': (0.3, 0.0), 'jump': (0.5, 0.0)},
                               state=RobotState(0.3, 0.0), jitter={'wobbly': 0.1})
    s = scores('smoothness', data, names)
    assert s['steady'] == 0.0 and s['wobbly'] > 0.0 and s['jump'] > 0.0


def test_prefer_forward_critic_charges_reversing_only():
    data, names = critic_input({'forward': (0.4, 0.0), 'still': (0.0, 0.5), 'reverse': (-0.1, 0.0)})
    s = scores('prefer_forward', data, names)
    assert s['forward'] == 0.0 and s['still'] == 0.0 and s['reverse'] > 0.0


def test_path_align_critic_prefers_staying_on_the_line_to_the_goal():
    data, names = critic_input({'along': (0.3, 0.0), 'veer': (0.3, 1.0), 'stop': (0.0, 0.0)})
    s = scores('path_align', data, names)
    assert s['along'] == pytest.approx(0.0, abs=1e-6) and s['stop'] == pytest.approx(0.0, abs=1e-6)
    assert s['veer'] > 0.1


def test_goal_angle_critic_prefers_turning_toward_a_goal_behind_to_reversing_onto_it():
    data, names = critic_input({'turn_round': (0.0, 1.5), 'reverse': (-0.1, 0.0), 'away': (0.3, 0.0)},
                               goal=(-2.0, 0.0))
    s = scores('goal_angle', data, names)
    assert s['turn_round'] < s['reverse'] and s['turn_round'] < s['away']
    near, names = critic_input({'any': (0.0, 1.0)}, goal=(0.1, 0.0))
    assert scores('goal_angle', near, names)['any'] == pytest.approx(0.0), 'at the goal the heading is free'
