"""The MPPI cycle's vectorised parts against plain per-sample references: what they were made fast from."""
import numpy as np
from mpc_planner.config import PlannerConfig
from mpc_planner.critics import fast_arccos
from mpc_planner.data import ObstacleCostMap, RobotState
from mpc_planner.optimizer import KnotNoise, Optimizer, rollout

RNG = np.random.default_rng(3)


def test_rollout_is_euler_integration_along_the_heading_at_the_start_of_each_step():
    vx = RNG.uniform(-0.1, 0.5, (30, 7)).astype(np.float32)
    wz = RNG.uniform(-1.5, 1.5, (30, 7)).astype(np.float32)
    batch = rollout(vx, wz, 0.1)
    for n in range(7):
        x = y = yaw = 0.0
        for k in range(30):
            x, y, yaw = x + 0.1 * vx[k, n] * np.cos(yaw), y + 0.1 * vx[k, n] * np.sin(yaw), yaw + 0.1 * wz[k, n]
            assert np.allclose([batch.x[k, n], batch.y[k, n], batch.yaw[k, n]], [x, y, yaw], atol=1e-5)
    assert np.allclose(batch.cos_yaw, np.cos(batch.yaw), atol=1e-6)
    assert np.allclose(batch.sin_yaw, np.sin(batch.yaw), atol=1e-6)


def test_clip_keeps_every_sample_within_the_limits_and_the_change_limit_as_clipping_step_by_step_would():
    u = RNG.normal(0.0, 2.0, (2, 30, 500)).astype(np.float32)
    reference = u.copy()
    now, low, high, change = (0.7, -2.0), (-0.1, -1.5), (0.5, 1.5), (0.1, 0.3)
    Optimizer.clip(u, now, low, high, change)
    for q in range(2):
        previous = np.full(500, min(max(now[q], low[q]), high[q]), dtype=np.float32)
        for k in range(30):   # the change limit first, then the limits: the obvious order
            step = np.clip(np.clip(reference[q, k], previous - change[q], previous + change[q]), low[q], high[q])
            assert np.array_equal(u[q, k], step.astype(np.float32))
            previous = u[q, k]
    assert u[0].min() >= -0.1 and u[0].max() <= 0.5


def test_knot_noise_keeps_the_standard_deviation_of_every_step_and_is_smooth():
    knots = RNG.standard_normal((2, 31, 5)).astype(np.float32)
    assert np.array_equal(KnotNoise(30, 1)(knots)[:, :30], knots[:, :30])   # every step its own draw
    interpolate = KnotNoise(30, 4)
    assert interpolate.knots == 9
    noise = interpolate(knots[:, :9])
    assert noise.shape == (2, 30, 5)
    assert np.allclose(noise[:, ::4], knots[:, :8])                            # on a knot: its draw
    # halfway between two knots: their mean, scaled back to unit variance (by √2)
    assert np.allclose(noise[:, 2::4], (knots[:, :8] + knots[:, 1:9])[:, :noise[:, 2::4].shape[1]] / np.sqrt(2))
    optimizer = Optimizer(PlannerConfig(samples=20000, vx_std=0.2, wz_std=0.4, vx_min=-5.0, vx_max=5.0, wz_max=10.0,
                                        ax_max=20.0, az_max=50.0, turn_primitives=False), [], 30, 0.1)
    vx, wz = optimizer.sample(RobotState())
    assert np.allclose(vx[:, 2:].std(axis=1), 0.2, rtol=0.05) and np.allclose(wz[:, 2:].std(axis=1), 0.4, rtol=0.05)
    # neighbouring steps are correlated (independent noise: 0), so candidates do not chatter
    assert np.corrcoef(vx[10, 2:], vx[11, 2:])[0, 1] > 0.5


def test_fast_arccos_is_within_7e_5_rad_of_arccos():
    x = np.linspace(-1.0, 1.0, 100001, dtype=np.float32)
    assert np.abs(fast_arccos(x) - np.arccos(x.astype(np.float64))).max() < 7e-5
    assert np.allclose(fast_arccos(np.float32([1.0, -1.0, 0.0, 1.0000001])), [0.0, np.pi, np.pi / 2, 0.0], atol=7e-5)


def test_cost_map_lookup_reads_the_cell_under_each_point_and_zero_off_the_grid():
    cost = RNG.uniform(0.0, 1.0, (4, 20, 20)).astype(np.float32)
    cost_map = ObstacleCostMap(0.0, 0.1, cost, origin=-1.0, resolution=0.1)
    x = RNG.uniform(-1.5, 1.5, (4, 300)).astype(np.float32)
    y = RNG.uniform(-1.5, 1.5, (4, 300)).astype(np.float32)
    steps = np.array([3, 0, 2, 2])
    looked_up = cost_map.lookup(x, y, steps)
    for k in range(4):
        for n in range(300):
            col, row = int(np.floor((x[k, n] + 1.0) / 0.1)), int(np.floor((y[k, n] + 1.0) / 0.1))
            inside = 0 <= col < 20 and 0 <= row < 20
            assert looked_up[k, n] == (cost[steps[k], row, col] if inside else 0.0)
    filled = ObstacleCostMap.zeros(0.0, 0.1, 4, 20, origin=-1.0, resolution=0.1)
    filled.cost[...] = cost   # filled in place, as build_cost_map fills it
    np.testing.assert_array_equal(filled.lookup(x, y, steps), looked_up)
    assert np.shares_memory(filled.cost, filled._bordered)   # read where it was written: no copy of the map
