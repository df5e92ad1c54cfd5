"""A failed door stays known for the rest of the mission, with or without the cost
evaluator, and replans that learn a new closed door do not exhaust ``max_replans``."""
from collections import Counter
from datetime import datetime

from osmag_copilot.copilot.builder import build_copilot
from osmag_copilot.copilot.mission.loop import Drive, ErrorCode
from osmag_copilot.copilot.settings import Settings

START, GOAL = "SBa-F1-COR", "SBc-F1-08"     # two routes: the outdoor one and B sector


class Doors:
    """A robot whose first ``closed`` distinct doors asked for (not those of the start or
    the goal room) are locked."""

    def __init__(self, m, closed: int) -> None:
        self.m, self.closed, self.locked = m, closed, set()
        self.ends = {m.resolve_area(START), m.resolve_area(GOAL)}
        self.tries: Counter = Counter()
        a = m.areas[m.resolve_area(START)]
        self.here = (*a.anchor(), a.level)

    def pose(self):
        return self.here

    def restrict(self, areas, passages):
        pass

    def go(self, wp):
        if wp.passage is not None:
            self.tries[wp.passage] += 1
            p = self.m.passages[wp.passage]
            lockable = not {p.from_area, p.to_area} & self.ends
            if wp.passage in self.locked or (lockable and len(self.locked) < self.closed):
                self.locked.add(wp.passage)
                return Drive(False, "the door is closed")
        self.here = (wp.x, wp.y, wp.level)
        return Drive(True, length_m=1.0)


def copilot(m, **kw):
    return build_copilot(m, Settings(experience_file="", events_file="", **kw),
                         now=datetime(2025, 3, 3, 9))


def test_a_failed_door_is_not_retried_in_the_mission_without_the_cost_evaluator(demo_map):
    robot = Doors(demo_map, closed=2)
    res = copilot(demo_map, use_cost_evaluator=False).run("", robot, goal_area=GOAL)
    assert res.success, res.message
    assert len(robot.locked) == 2 and all(robot.tries[d] == 1 for d in robot.locked)
    assert res.replans == 2


def test_new_closed_doors_do_not_exhaust_the_replans(demo_map):
    """Two locked doors, one replan allowed: each replan learned a door, so the mission
    goes on and arrives (the old bound gave up after the second)."""
    robot = Doors(demo_map, closed=2)
    res = copilot(demo_map, use_cost_evaluator=False, max_replans=1).run(
        "", robot, goal_area=GOAL)
    assert res.success, res.message
    assert res.replans == 2 and all(robot.tries[d] == 1 for d in robot.locked)


def test_fruitless_replans_still_give_up(demo_map):
    """A goal pose that is never reached: the mission ends, it does not loop."""
    class Stuck(Doors):
        def go(self, wp):
            return Drive(False, "blocked") if wp.passage is None else super().go(wp)
    res = copilot(demo_map, max_replans=1).run("", Stuck(demo_map, 0), goal_area=GOAL)
    assert not res.success and res.error_code is ErrorCode.MOVE_BASE_FAILURE
