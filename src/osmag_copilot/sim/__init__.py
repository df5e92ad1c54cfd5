"""The stage-style simulator core (pure Python): world, LiDAR, kinematics, move_base."""
from .move_base import Goal, GoalStatus, MoveBase, MoveBaseParams
from .simulator import DriveOutcome, SimError, Simulator
from .world import LidarSpec, RobotSpec, WorldConfig, load_world, parse_world

__all__ = ["DriveOutcome", "Goal", "GoalStatus", "LidarSpec", "MoveBase", "MoveBaseParams",
           "RobotSpec", "SimError", "Simulator", "WorldConfig", "load_world", "parse_world"]
