"""A route around what blocks the straight path to the goal, as Nav2's planner server gives MPPI a path to follow.

MPPI looks 3 s ahead. An obstacle parked on the straight path, or one driving down it, is a local minimum at that
range: every way round costs more within the horizon than waiting. While the path ahead is blocked (more than
`max_occupancy` of it in collision both now and at the plan's end), Dijkstra on the cost map's grid finds the
cheapest way round, and the critics steer for a point `lookahead` metres along it instead of for the goal.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from mpc_planner.data import ObstacleCostMap
from mpc_planner.optimizer import to_frame

INFLATION_PENALTY = 10.0   # a cell at full inflation cost is this many times longer to cross than a free one
BLOCKED = 1e6              # edge length into a cell in collision: used only if there is no other way


def to_map(points: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """(P, 2) points in the robot frame now → the cost map's frame, whose pose seen from now is `frame`."""
    x, y, _ = to_frame(points[:, 0], points[:, 1], np.zeros(len(points)), frame)
    return np.column_stack([x, y])


def from_map(points: np.ndarray, frame: np.ndarray) -> np.ndarray:
    c, s = np.cos(frame[2]), np.sin(frame[2])
    return np.column_stack([frame[0] + c * points[:, 0] - s * points[:, 1],
                            frame[1] + s * points[:, 0] + c * points[:, 1]])


class RoutePlanner:
    """Shortest paths on one cost map grid (G × G cells, 8-connected), for the layers a plan starts and ends in."""

    def __init__(self, max_occupancy: float, lookahead: float, robot_radius: float) -> None:
        self.max_occupancy = max_occupancy
        self.lookahead = lookahead
        self.robot_radius = robot_radius
        self._edges: tuple[int, np.ndarray, np.ndarray, np.ndarray] | None = None   # G, sources, targets, lengths

    def blocked(self, cost_map: ObstacleCostMap, frame: np.ndarray, start: np.ndarray, goal: np.ndarray,
                layers: tuple[int, int]) -> bool:
        """Whether more than max_occupancy of the straight path start → goal (robot frame now) lies in collision in
        both layers; points off the grid count as free."""
        length = float(np.hypot(*(goal - start)))
        if self.max_occupancy >= 1.0 or length < 1e-6:
            return False
        s = np.arange(0.0, length, cost_map.resolution)[:, None]
        path = to_map(start + s * (goal - start) / length, frame)                            # (P, 2)
        x, y = np.repeat(path[None, :, 0], 2, axis=0), np.repeat(path[None, :, 1], 2, axis=0)
        cost = cost_map.lookup(x, y, np.array(layers))                                        # (2, P)
        return bool(((cost >= 1.0).mean(axis=1) > self.max_occupancy).all())

    def carrot(self, cost_map: ObstacleCostMap, frame: np.ndarray, goal: np.ndarray,
               layers: tuple[int, int]) -> np.ndarray | None:
        """The point `lookahead` along the cheapest route from the robot (the origin now) to the goal, or to where
        the straight line to it leaves the grid; robot frame now. None when there is no route."""
        G = cost_map.cost.shape[1]
        cost = np.maximum(cost_map.cost[layers[0]], cost_map.cost[layers[1]])                 # (G, G)
        robot, target = to_map(np.array([[0.0, 0.0], goal]), frame)
        start = self._cell(robot, cost_map)
        if start is None:
            return None
        half = -cost_map.origin - cost_map.resolution
        reach = np.max(np.abs(target))
        if reach > half:                                        # the goal is off the grid: aim where its line leaves
            target = robot + (target - robot) * self._exit(robot, target, half)
        end = self._cell(target, cost_map)
        if end is None:
            return None
        # the robot's own cells are free: a plan must be able to leave where the robot is
        rows, cols = np.mgrid[0:G, 0:G]
        own = np.hypot(rows - start[0], cols - start[1]) * cost_map.resolution <= self.robot_radius
        cost = np.where(own, 0.0, cost)
        sources, targets, lengths = self._grid(G)
        into = cost.reshape(-1)[targets]
        weight = np.where(into >= 1.0, BLOCKED, lengths * (1.0 + INFLATION_PENALTY * into))
        graph = csr_matrix((weight, (sources, targets)), shape=(G * G, G * G))
        _, previous = dijkstra(graph, indices=start[0] * G + start[1], return_predecessors=True)
        cells = [end[0] * G + end[1]]
        while cells[-1] != start[0] * G + start[1]:
            before = previous[cells[-1]]
            if before < 0:
                return None
            cells.append(int(before))
        ij = np.array(cells[::-1])
        route = cost_map.origin + (np.column_stack([ij % G, ij // G]) + 0.5) * cost_map.resolution   # (P, 2) x, y
        walked = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(route, axis=0).T))])
        i = int(np.searchsorted(walked, self.lookahead))
        if i >= len(route):
            return goal if reach <= half else from_map(route[-1:], frame)[0]
        return from_map(route[i:i + 1], frame)[0]

    @staticmethod
    def _cell(xy: np.ndarray, cost_map: ObstacleCostMap) -> tuple[int, int] | None:
        G = cost_map.cost.shape[1]
        col, row = np.floor((xy - cost_map.origin) / cost_map.resolution).astype(int)
        return (int(row), int(col)) if 0 <= row < G and 0 <= col < G else None

    @staticmethod
    def _exit(robot: np.ndarray, target: np.ndarray, half: float) -> float:
        """Fraction of robot → target at which the segment leaves the square |x|, |y| ≤ half."""
        d = target - robot
        fractions = [(np.sign(d[i]) * half - robot[i]) / d[i] for i in range(2) if abs(d[i]) > 1e-9]
        return float(min(f for f in fractions if f >= 0.0))

    def _grid(self, G: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if self._edges is None or self._edges[0] != G:
            rows, cols = np.mgrid[0:G, 0:G]
            sources, targets, lengths = [], [], []
            for dr, dc in ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)):
                r, c = rows + dr, cols + dc
                ok = (r >= 0) & (r < G) & (c >= 0) & (c < G)
                sources.append((rows * G + cols)[ok])
                targets.append((r * G + c)[ok])
                lengths.append(np.full(int(ok.sum()), np.hypot(dr, dc)))
            self._edges = (G, np.concatenate(sources), np.concatenate(targets), np.concatenate(lengths))
        return self._edges[1], self._edges[2], self._edges[3]
