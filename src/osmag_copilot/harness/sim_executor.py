"""The in-process simulator as the mission loop's executor (tests and experiments)."""
from __future__ import annotations

import math
from typing import Tuple

from ..copilot.mission.loop import Drive
from ..planning.passage_planner import Waypoint
from ..sim import Goal, Simulator


class SimExecutor:
    """Drives one simulated robot: its pose, its restricted map and its move_base."""

    def __init__(self, sim: Simulator, robot: str = "robot0", timeout_s: float = 600.0
                 ) -> None:
        self.sim, self.name, self.timeout_s = sim, robot, timeout_s

    def pose(self) -> Tuple[float, float, str]:
        s = self.sim.robots[self.name].state
        return s.x, s.y, s.level

    def restrict(self, areas: Tuple[str, ...], passages: Tuple[str, ...]) -> None:
        self.sim.restrict(self.name, areas, passages)

    def go(self, waypoint: Waypoint) -> Drive:
        x, y, level = self.pose()
        if level == waypoint.level and math.dist((x, y), (waypoint.x, waypoint.y)) < 0.2:
            return Drive(True, "already there")
        out = self.sim.drive(self.name, Goal(waypoint.x, waypoint.y, None, waypoint.level),
                             self.timeout_s)
        return Drive(out.reached, out.reason, out.length_m,
                     fault=not out.reached and out.reason.startswith("timeout"))
