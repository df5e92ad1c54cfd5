"""fleet_robots: starts stage_sim and, for every robot its world file lists, a map server
and a copilot in the robot's namespace (launch/fleet_sim.launch runs it).

roslaunch cannot loop over a file's robots, so this node reads the world file and starts
the nodes through roslaunch's own API (``roslaunch.scriptapi``): they are roslaunch
processes, stopped with it. Per robot ``NAME``: ``/NAME/osmag_map_server`` and
``/NAME/copilot`` (``~fleet`` set, notifications from ``/notifications``, its local copy in
``~state_dir/NAME_*.json``). docs/FLEET.md.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Dict, List

import roslaunch
import rospy
import yaml

from ..copilot.messages import log_safe
from ..errors import OsmAgError
from ..map.loader import load
from ..sim import load_world


def _set_params(ns: str, params: Dict[str, Any]) -> None:
    for k, v in params.items():
        rospy.set_param(f"{ns}/{k}", v)


def _yaml(path: str) -> Dict[str, Any]:
    try:
        doc = yaml.safe_load(Path(path).read_text(encoding="utf-8")) or {}
    except (OSError, yaml.YAMLError) as err:
        raise OsmAgError(f"cannot read {path}: {err}") from err
    if not isinstance(doc, dict):
        raise OsmAgError(f"{path}: not a mapping")
    return doc


class FleetRobots:
    """The processes of one simulated fleet."""

    def __init__(self) -> None:
        p = lambda name, default=None: rospy.get_param("~" + name, default)  # noqa: E731
        self.map_path, self.world_path = str(p("map")), str(p("world"))
        osm_map = load(self.map_path)
        world = load_world(self.world_path, osm_map)
        self.names = [r.name for r in world.robots]
        state_dir = Path(str(p("state_dir", "~/.ros/osmag_copilot/fleet"))).expanduser()
        state_dir.mkdir(parents=True, exist_ok=True)
        copilot_yaml, move_base_yaml = str(p("copilot_yaml")), str(p("move_base_yaml"))
        self.launch = roslaunch.scriptapi.ROSLaunch()
        self.launch.start()
        self.processes: List[Any] = []
        for name in self.names:              # stage_sim reads NAME/move_base/* on start
            _set_params(f"/{name}/move_base", _yaml(move_base_yaml))
        _set_params("/stage_sim", {"map": self.map_path, "world": self.world_path,
                                   "speedup": str(p("speedup", "1.0")), "namespaced": True,
                                   "strict": bool(p("strict", True))})
        self._start("stage_sim", "stage_sim", "/", required=True)
        for name in self.names:
            _set_params(f"/{name}/osmag_map_server", {"map": self.map_path,
                                                      "resolution": float(p("resolution",
                                                                            0.05))})
            self._start("osmag_map_server", "osmag_map_server", f"/{name}")
            params = _yaml(copilot_yaml)
            params.update(map=self.map_path, llm=str(p("llm", "offline")), fleet="/fleet",
                          robot_name=name, base_frame=f"{name}/base_link",
                          experience_file=str(state_dir / f"{name}_outbox.json"),
                          events_file=str(state_dir / f"{name}_events.json"),
                          failure_validity_s=float(p("failure_validity_s", 600.0)),
                          clear_events=bool(p("clear_events", False)),
                          clock_anchor=str(p("clock_anchor", "")))
            _set_params(f"/{name}/copilot", params)
            self._start("copilot_node", "copilot", f"/{name}",
                        remap=[("notifications", "/notifications")],
                        respawn=bool(p("copilot_respawn", False)))
        rospy.loginfo(f"fleet_robots: {len(self.names)} robots {self.names} on "
                      f"{self.map_path}")

    def _start(self, node_type: str, name: str, ns: str, required: bool = False,
               remap: Any = None, respawn: bool = False) -> None:
        node = roslaunch.core.Node("osmag_copilot", node_type, name=name, namespace=ns,
                                   output="screen", required=required, respawn=respawn,
                                   remap_args=remap or [])
        self.processes.append(self.launch.launch(node))

    def spin(self) -> None:
        """Until shutdown; a required process (stage_sim) that died ends the fleet."""
        while not rospy.is_shutdown():
            if self.processes and not self.processes[0].is_alive():
                rospy.logfatal("fleet_robots: stage_sim died")
                break
            time.sleep(0.5)
        self.launch.stop()


def main() -> int:
    rospy.init_node("fleet_robots")
    try:
        node = FleetRobots()
    except (OsmAgError, KeyError, ValueError) as err:
        rospy.logfatal(f"fleet_robots: {log_safe(str(err))}")
        return 1
    node.spin()
    return 0
