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


def rollout(vx: np.ndarray, wz: np.ndarray, model_dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(K, N) controls → (K, N) x, y, yaw after each step, starting from the origin."""
    yaw = accumulate(wz * model_dt)                                      # after each step
    yaw_start = yaw - wz * model_dt                                      # at the start of each step
    step = vx * model_dt
    return accumulate(step * np.cos(yaw_start)), accumulate(step * np.sin(yaw_start)), yaw


def accumulate(u: np.ndarray) -> np.ndarray:
    """Cumulative sum over the steps (axis 0, in place): one vector add per step over all samples, 3× faster than
    np.cumsum, which does not vectorise."""
    for k in range(1, len(u)):
        np.add(u[k - 1], u[k], out=u[k])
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


PRIMITIVE_TURNS = (0.5, 1.0, 1.5)   # s of turning at the limit before driving on, in the turn primitives


class Optimizer:
    """Samples in float32 (enough for metres and seconds over a 1 s horizon, half the memory traffic)."""

    def __init__(self, config: PlannerConfig, critics: Iterable[Critic], horizon: int, model_dt: float) -> None:
        self.config = config
        self.critics = list(critics)
        self.horizon = horizon
        self.model_dt = model_dt
        self.rng = np.random.default_rng(config.seed)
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
        c, N, K = self.config, self.config.samples, self.horizon
        noise = self.rng.standard_normal((2, K, N), dtype=np.float32)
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
        from now[q] (in place). Both quantities step together: half the calls, each over all their samples (ufuncs:
        np.clip's wrapper costs more than the work)."""
        column = (lambda values: np.array(values, dtype=np.float32)[:, None])   # noqa: E731   (Q, 1)
        lo, hi, change = column(low), column(high), column(max_change)
        start = [min(max(n, a), b) for n, a, b in zip(now, low, high, strict=True)]
        previous = np.repeat(column(start), u.shape[2], axis=1)                      # (Q, N)
        for k in range(u.shape[1]):   # K steps
            step = u[:, k]
            np.minimum(step, previous + change, out=step)
            np.maximum(step, previous - change, out=step)
            np.minimum(step, hi, out=step)
            np.maximum(step, lo, out=step)
            previous = step
        return u

    def optimize(self, state: RobotState, goal: np.ndarray, forecast: ObstacleForecast | None,
                 cost_map: ObstacleCostMap | None, forecast_frame: np.ndarray, forecast_steps: np.ndarray,
                 path_start: np.ndarray | None = None) -> Plan:
        """One MPPI cycle. `forecast_frame`: the robot's pose at the forecast's stamp, in the current robot frame;
        `forecast_steps`: (K,) forecast step matching each horizon step's time."""
        vx, wz = self.sample(state)                                      # (K, N) each
        x, y, yaw = rollout(vx, wz, self.model_dt)
        forecast_x, forecast_y, forecast_yaw = to_frame(x, y, yaw, forecast_frame.astype(np.float32))
        data = CriticData(batch=Trajectories(vx, wz, x, y, yaw), state=state, model_dt=self.model_dt,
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
        px, py, pyaw = rollout(controls[:, :1], controls[:, 1:], self.model_dt)
        return Plan(controls, np.concatenate([px, py, pyaw], axis=-1), self.model_dt)
