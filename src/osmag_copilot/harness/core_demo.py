"""Demo on the project's own building with the core only: plan, render, drive, print.

Plans a wheeled robot's route from the lobby to the human-robot interaction lab on floor 2
(no stairs, so by elevator), renders the restricted occupancy grid of every floor the
route crosses (only the chosen areas free, only the chosen passages open), prints the
route, then drives it passage by passage in the in-process simulator on that restricted
map (move_base goals at each door, an elevator ride between the floors).
"""
import argparse
from pathlib import Path


from ..copilot.builder import build_planner
from ..copilot.settings import Settings
from .. import resources
from ..map.loader import load
from ..planning.occupancy_grid import render_level, write_map_server
from ..planning.passage_planner import PlanRequest
from ..sim import Goal, Simulator, parse_world


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--map", default=str(resources.find("maps", "demo_building.osm") /
                                         "demo_building.osm"))
    ap.add_argument("--from", dest="start", default="SB-F1-LOBBY")
    ap.add_argument("--to", default="human-robot interaction lab",
                    help="area name, room number or occupant")
    ap.add_argument("--out", default="demo_out", help="directory for the PGM/YAML maps")
    ap.add_argument("--no-sim", action="store_true", help="do not drive the route")
    args = ap.parse_args()

    m = load(args.map)
    start = m.resolve_area(args.start)
    hits = {x.area_id for x in m.index.exact(args.to)}
    goal = hits.pop() if len(hits) == 1 else m.resolve_area(args.to)
    settings = Settings()
    planner = build_planner(m, settings)
    res = planner.plan(PlanRequest(goal_area=goal, start_area=start, no_stairs=True))
    print(f"map: {args.map} ({len(m.leaf_ids)} leaf areas, {len(m.passages)} passages)")
    print(f"from {m.display(start)} to {m.display(goal)} "
          f"({m.areas[goal].occupant or m.areas[goal].usage})")
    if not res.found:
        print(f"no route: {res.reason}")
        return 1
    print(f"route: {res.length_m:.1f} m, {len(res.passages)} passages ({res.reason})")
    for i, w in enumerate(res.waypoints):
        what = m.display_passage(w.passage) if w.passage else "goal"
        print(f"  {i:2d}. level {w.level}  ({w.x:7.2f}, {w.y:6.2f})  {what}")
    print("areas: " + " -> ".join(m.display(a) for a in res.areas))
    out = Path(args.out)
    for level in sorted({w.level for w in res.waypoints}):
        grid = render_level(m, level, areas=res.areas, passages=res.passages)
        pgm, yml = write_map_server(grid, str(out / f"restricted_level{level}"))
        free = int((grid.data == 0).sum())
        print(f"restricted map level {level}: {pgm} + {yml.name} "
              f"({grid.width}x{grid.height}, {free * grid.resolution ** 2:.0f} m2 free)")
    return 0 if args.no_sim else drive(m, start, res, settings)


def drive(m, start: str, res, settings: Settings) -> int:
    """Drive the route's waypoints in the simulator, restricted to the route."""
    x, y = m.areas[start].anchor()
    level = m.areas[start].level
    sim = Simulator(m, parse_world({"robot": {"start": {"x": x, "y": y, "level": level}}}, m,
                                   settings.clearance))
    sim.restrict("robot0", res.areas, res.passages)
    print("driving the route in the simulator (restricted map):")
    total = 0.0
    for i, w in enumerate(res.waypoints):
        robot = sim.robots["robot0"]
        if w.level == robot.state.level and \
                (w.x - robot.state.x) ** 2 + (w.y - robot.state.y) ** 2 < 0.04:
            continue                               # already there (the elevator's floor)
        out = sim.drive("robot0", Goal(w.x, w.y, None, w.level))
        total += out.length_m
        what = m.display_passage(w.passage) if w.passage else "goal"
        print(f"  {i:2d}. {'reached' if out.reached else 'FAILED '} {what:28s} "
              f"{out.length_m:5.1f} m  {out.sim_s:5.1f} s sim  {out.wall_s:4.2f} s wall"
              + ("" if out.reached else f"  ({out.reason})"))
        if not out.reached:
            return 1
    robot = sim.robots["robot0"]
    print(f"arrived in {m.display(robot.area)} on level {robot.state.level}: {total:.1f} m "
          f"in {sim.time:.0f} s simulated, {robot.collisions} collisions")
    return 0
