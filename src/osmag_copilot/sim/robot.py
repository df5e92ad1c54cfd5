"""Unicycle kinematics with acceleration limits, and collisions that stop the robot."""
from __future__ import annotations

import math
from dataclasses import dataclass

from .world import RobotSpec, TrueLevel


@dataclass
class RobotState:
    """Ground-truth pose (map frame), level and body velocity of one robot."""

    x: float
    y: float
    yaw: float
    level: str
    v: float = 0.0
    w: float = 0.0


def _approach(current: float, target: float, max_delta: float) -> float:
    return current + max(-max_delta, min(max_delta, target - current))


def wrap(angle: float) -> float:
    """Angle in [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


def footprint_free(level: TrueLevel, x: float, y: float, radius: float) -> bool:
    """True when a disc of ``radius`` at (x, y) overlaps no solid cell by more than half a
    cell (clearance is measured between cell centres, as the costmap's inflation is)."""
    return level.clearance_at(x, y) + 0.5 * level.resolution >= radius


def step(state: RobotState, cmd_v: float, cmd_w: float, dt: float, spec: RobotSpec,
         level: TrueLevel) -> bool:
    """Integrate one tick in place; returns False (and stops) when the move would collide.

    Velocities follow the command within the acceleration and speed limits. A pose that
    would overlap a wall is refused: the robot keeps its place and only turns.
    """
    v_target = max(-0.2, min(spec.max_vel_x, cmd_v))        # reverse only to back off
    w_target = max(-spec.max_vel_theta, min(spec.max_vel_theta, cmd_w))
    state.v = _approach(state.v, v_target, spec.acc_lim_x * dt)
    state.w = _approach(state.w, w_target, spec.acc_lim_theta * dt)
    yaw1 = state.yaw + state.w * dt
    if abs(state.w) > 1e-9:
        r = state.v / state.w
        nx = state.x + r * (math.sin(yaw1) - math.sin(state.yaw))
        ny = state.y - r * (math.cos(yaw1) - math.cos(state.yaw))
    else:
        nx = state.x + state.v * dt * math.cos(state.yaw)
        ny = state.y + state.v * dt * math.sin(state.yaw)
    moved = abs(nx - state.x) + abs(ny - state.y) > 0.0
    if moved and not footprint_free(level, nx, ny, spec.radius) and \
            level.clearance_at(nx, ny) <= level.clearance_at(state.x, state.y):
        state.v = 0.0
        state.yaw = wrap(yaw1)
        return False
    state.x, state.y, state.yaw = nx, ny, wrap(yaw1)
    return True
