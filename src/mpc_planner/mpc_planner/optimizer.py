"""MPPI in the manner of nav2_mppi_controller: one cycle reads "shift the warm start, sample noise around it, clip to
the limits, roll out, score with the critics, weight by softmax after subtracting the minimum cost, average".

Motion model: unicycle (differential drive), Euler steps of `model_dt`: yaw advances by w·dt, the position by
v·dt along the yaw at the start of the step.
"""
from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from mpc_planner.config import PlannerConfig
from mpc_planner.critics import Critic, CriticData
from mpc_planner.data import ObstacleCostMap, ObstacleForecast, Plan, RobotState, Trajectories


def rollout(vx: np.ndarray, wz: np.ndarray, model_dt: float) -> Trajectories:
    """(K, N) controls → their poses after each step, starting from the origin. Each heading's cos and sin are taken
    once: at the end of step k for the goal-angle critic, at the start of step k + 1 for the position."""
    yaw = accumulate(wz * model_dt)                                      # after each step
    cos, sin = np.cos(yaw), np.sin(yaw)
    step = vx * model_dt
    xy = np.zeros((2,) + step.shape, dtype=step.dtype)                   # (2, K, N) x and y moves, then positions
    xy[0, 0] = step[0]                                                   # step 0 starts at yaw 0
    np.multiply(step[1:], cos[:-1], out=xy[0, 1:])
    np.multiply(step[1:], sin[:-1], out=xy[1, 1:])
    accumulate(xy, axis=1)
    return Trajectories(vx, wz, xy[0], xy[1], yaw, cos, sin)


def accumulate(u: np.ndarray, axis: int = 0) -> np.ndarray:
    """Cumulative sum over the steps (`axis`, in place): one vector add per step over all samples, 3× faster than
    np.cumsum, which does not vectorise."""
    steps = np.moveaxis(u, axis, 0)
    for k in range(1, len(steps)):
        np.add(steps[k - 1], steps[k], out=steps[k])
    return u


def to_frame(x: np.ndarray, y: np.ndarray, yaw: np.ndarray, frame: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses in the current robot frame → the frame whose pose in the current one is `frame` (x, y, yaw)."""
    c, s = np.cos(frame[2]), np.sin(frame[2])
    dx, dy = x - frame[0], y - frame[1]
    return c * dx + s * dy, c * dy - s * dx, yaw - frame[2]


def relative_pose(pose: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """(3,) pose → the same pose seen from `frame` (both in one common frame)."""
    return np.array(to_frame(pose[0], pose[1], pose[2], frame))


class KnotNoise:
    """Gaussian noise drawn at knots `every` steps apart and interpolated linearly between them over K steps, each
    step's weights normalised so that its noise keeps a unit standard deviation. every = 1: independent at each
    step. Step k = s·j + r lies between knots j and j + 1 (s = every), so the interpolation is s multiply-adds over all
    segments at once: no matrix product, which would wake BLAS threads that spin beside other processes."""

    def __init__(self, horizon: int, every: int) -> None:
        self.horizon, self.every = horizon, every
        self.segments = -(-horizon // every)                            # S: the last knot is S
        frac = np.arange(every) / every
        norm = np.sqrt((1.0 - frac) ** 2 + frac ** 2)
        self.left = ((1.0 - frac) / norm).astype(np.float32)           # (s,) weight of knot j
        self.right = (frac / norm).astype(np.float32)                  # (s,) weight of knot j + 1

    @property
    def knots(self) -> int:
        return self.segments + 1

    def __call__(self, knots: np.ndarray) -> np.ndarray:
        """(Q, S + 1, N) noise at the knots → (Q, K, N) at the steps."""
        Q, _, N = knots.shape
        out = np.empty((Q, self.segments, self.every, N), dtype=np.float32)
        for r in range(self.every):
            np.multiply(knots[:, :-1], self.left[r], out=out[:, :, r])
            out[:, :, r] += self.right[r] * knots[:, 1:]
        return out.reshape(Q, -1, N)[:, :self.horizon]


PRIMITIVE_TURNS = (0.5, 1.0, 1.5)   # s of turning at the limit before driving on, in the turn primitives


class Optimizer:
    """Samples in float32 (enough for metres and seconds over a 1 s horizon, half the memory traffic)."""

    def __init__(self, config: PlannerConfig, critics: Iterable[Critic], horizon: int, model_dt: float) -> None:
        self.config = config
        self.critics = list(critics)
        self.horizon = horizon
        self.model_dt = model_dt
        self.rng = np.random.default_rng(config.seed)
        self.noise = KnotNoise(horizon, config.noise_knot_steps)
        self.vx = np.zeros(horizon, dtype=np.float32)    # (K,) the warm start: last cycle's optimum
        self.wz = np.zeros(horizon, dtype=np.float32)

    def reset(self) -> None:
        self.vx[:] = 0.0
        self.wz[:] = 0.0

    def shift(self, elapsed: float) -> None:
        """Move the warm start `elapsed` seconds on (linear interpolation; the last control is held)."""
        if elapsed <= 0:
            return
        t = np.arange(self.horizon) * self.model_dt
        self.vx = np.interp(t + elapsed, t, self.vx).astype(np.float32)
        self.wz = np.interp(t + elapsed, t, self.wz).astype(np.float32)

    def sample(self, state: RobotState) -> tuple[np.ndarray, np.ndarray]:
        """(K, N) vx and wz around the warm start, within the velocity and acceleration limits. Sample 0 is the warm
        start itself and sample 1 is "brake as hard as allowed", so both are always on the table; with
        `turn_primitives`, so are six "turn hard left or right, then go" manoeuvres. Noise around the warm start
        almost never draws those, and they are the way out when something comes at the robot or blocks its way."""
        c, N = self.config, self.config.samples
        noise = self.noise(self.rng.standard_normal((2, self.noise.knots, N), dtype=np.float32))   # (2, K, N)
        vx, wz = noise[0], noise[1]
        vx *= np.float32(c.vx_std)
        vx += self.vx[:, None]
        wz *= np.float32(c.wz_std)
        wz += self.wz[:, None]
        vx[:, 0], wz[:, 0] = self.vx, self.wz
        vx[:, 1], wz[:, 1] = 0.0, 0.0
        if c.turn_primitives and N >= 2 + 2 * len(PRIMITIVE_TURNS):   # turn hard one way, then drive on at full speed
            for j, (side, turn_s) in enumerate((s, d) for s in (1.0, -1.0) for d in PRIMITIVE_TURNS):
                turning = int(round(turn_s / self.model_dt))
                wz[:turning, 2 + j], wz[turning:, 2 + j] = side * c.wz_max, 0.0
                vx[:turning, 2 + j], vx[turning:, 2 + j] = 0.0, c.vx_max
        self.clip(noise, (state.v, state.w), (c.vx_min, -c.wz_max), (c.vx_max, c.wz_max),
                  (c.ax_max * self.model_dt, c.az_max * self.model_dt))
        return vx, wz

    @staticmethod
    def clip(u: np.ndarray, now: tuple[float, ...], low: tuple[float, ...], high: tuple[float, ...],
             max_change: tuple[float, ...]) -> np.ndarray:
        """(Q, K, N) controls, quantity q within [low[q], high[q]] and changing by at most max_change[q] per step,
        from now[q] (in place). The limits are applied once over the batch, then the change step by step, both
        quantities together: within the limits, the change limit cannot leave them (each step lies between the
        previous one and a value within them), so the order is immaterial."""
        column = (lambda values: np.array(values, dtype=np.float32)[:, None])   # noqa: E731   (Q, 1)
        lo, hi, change = column(low), column(high), column(max_change)
        np.clip(u, lo[:, :, None], hi[:, :, None], out=u)
        start = [min(max(n, a), b) for n, a, b in zip(now, low, high, strict=True)]
        previous = np.repeat(column(start), u.shape[2], axis=1)                      # (Q, N)
        for k in range(u.shape[1]):   # K steps
            step = u[:, k]
            np.minimum(step, previous + change, out=step)
            np.maximum(step, previous - change, out=step)
            previous = step
        return u

    def optimize(self, state: RobotState, goal: np.ndarray, forecast: ObstacleForecast | None,
                 cost_map: ObstacleCostMap | None, forecast_frame: np.ndarray, forecast_steps: np.ndarray,
                 path_start: np.ndarray | None = None) -> Plan:
        """One MPPI cycle. `forecast_frame`: the robot's pose at the forecast's stamp, in the current robot frame;
        `forecast_steps`: (K,) forecast step matching each horizon step's time."""
        vx, wz = self.sample(state)                                      # (K, N) each
        batch = rollout(vx, wz, self.model_dt)
        forecast_x, forecast_y, forecast_yaw = to_frame(batch.x, batch.y, batch.yaw, forecast_frame.astype(np.float32))
        data = CriticData(batch=batch, state=state, model_dt=self.model_dt,
                          goal=goal.astype(np.float32), forecast=forecast, cost_map=cost_map, forecast_x=forecast_x,
                          forecast_y=forecast_y, forecast_yaw=forecast_yaw, forecast_steps=forecast_steps,
                          path_start=np.zeros(2, np.float32) if path_start is None else path_start.astype(np.float32))
        costs = np.zeros(vx.shape[1])
        for critic in self.critics:
            costs += critic.score(data)
        weights = np.exp(-(costs - costs.min()) / self.config.temperature)   # (N,)
        weights = (weights / weights.sum()).astype(np.float32)
        self.vx, self.wz = vx @ weights, wz @ weights                    # (K,) each
        controls = np.stack([self.vx, self.wz], axis=-1).astype(np.float64)   # (K, 2)
        poses = rollout(controls[:, :1], controls[:, 1:], self.model_dt)
        return Plan(controls, np.concatenate([poses.x, poses.y, poses.yaw], axis=-1), self.model_dt)
