"""Shared fixtures: the project's demo building and the paper's data in ../shared."""
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
try:                                   # a built, sourced workspace: its package (with msgs)
    import osmag_copilot  # noqa: F401
except ImportError:                    # a plain checkout: the core from src/
    sys.path.insert(0, str(ROOT / "src"))

SHARED = Path(os.environ.get("OSMAG_SHARED_DATA", ROOT.parent / "shared" / "data"))
PAPER_MAP = SHARED / "shanghaitech" / "2F_ShanghaiTech_merge.osm"
DEMO_MAP = ROOT / "maps" / "demo_building.osm"


@pytest.fixture(autouse=True)
def _cache_dir(tmp_path, monkeypatch):
    """Every test gets its own d_ij cache directory and its own HOME, so default
    experience and events files (~/.ros/osmag_copilot/...) never touch the user's."""
    monkeypatch.setenv("OSMAG_COPILOT_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("HOME", str(tmp_path / "home"))


def ros_package_dir():
    """The package folder rospack finds (a sourced workspace with ROS), else None."""
    import shutil
    import subprocess
    if shutil.which("rospack") is None or shutil.which("roscore") is None:
        return None
    out = subprocess.run(["rospack", "find", "osmag_copilot"], capture_output=True,
                         text=True, check=False)
    return Path(out.stdout.strip()) if out.returncode == 0 else None


NOT_SOURCED = ("osmag_copilot is not on ROS_PACKAGE_PATH (source the workspace's "
               "devel/setup.bash that `make build` makes)")


def shared(path: Path) -> Path:
    if not path.exists():
        pytest.skip(f"shared data {path} is not present (set OSMAG_SHARED_DATA)")
    return path


@pytest.fixture(scope="session")
def demo_map():
    from osmag_copilot import load
    return load(DEMO_MAP)


@pytest.fixture(scope="session")
def paper_map():
    from osmag_copilot import load
    return load(shared(PAPER_MAP))


@pytest.fixture(scope="session")
def demo_planner(demo_map, tmp_path_factory):
    from osmag_copilot.planning.distance_table import load_or_compute
    from osmag_copilot.planning.passage_planner import PassagePlanner
    table = load_or_compute(demo_map, cache_dir=tmp_path_factory.mktemp("dij"))
    return PassagePlanner(demo_map, table)


@pytest.fixture(scope="session")
def paper_planner(paper_map, tmp_path_factory):
    from osmag_copilot.planning.distance_table import load_or_compute
    from osmag_copilot.planning.passage_planner import PassagePlanner
    table = load_or_compute(paper_map, cache_dir=tmp_path_factory.mktemp("dij"))
    return PassagePlanner(paper_map, table)


def osm(nodes, ways, root=True):
    """Build osmAG XML from {id: (lat, lon)} or {id: {"x":..,"y":..}} and way tuples
    (id, [refs], {tags})."""
    out = ["<?xml version='1.0' encoding='UTF-8'?>", "<osm version='0.6'>"]
    first = True
    for nid, c in nodes.items():
        attrs = (f"x='{c['x']}' y='{c['y']}'" if isinstance(c, dict)
                 else f"lat='{c[0]}' lon='{c[1]}'")
        tag = "<tag k='name' v='root'/>" if first and root else ""
        out.append(f"<node id='{nid}' {attrs}>{tag}</node>")
        first = False
    for wid, refs, tags in ways:
        body = "".join(f"<nd ref='{r}'/>" for r in refs)
        body += "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items())
        out.append(f"<way id='{wid}'>{body}</way>")
    out.append("</osm>")
    return "\n".join(out)


def metric_osm(points, ways):
    """Like :func:`osm` but from metric x/y (UTM-style attributes), root at the first."""
    return osm({k: {"x": x, "y": y} for k, (x, y) in points.items()}, ways)


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def build_xml(areas, passages, close=True):
    """areas: [(name, ring, tags)], passages: [(name, a, b, from, to, tags)] -> XML text
    with x/y node attributes (metres), a root node at (0, 0)."""
    points = {-1: (0.0, 0.0)}
    ways = []
    ids = iter(range(-2, -100000, -1))

    def node(p):
        nid = next(ids)
        points[nid] = p
        return nid

    for name, ring, tags in areas:
        refs = [node(p) for p in ring]
        if close:
            refs.append(refs[0])
        ways.append((next(ids), refs, {"osmAG:type": "area", "name": name, "level": "1",
                                       "osmAG:areaType": "room", **tags}))
    for name, a, b, frm, to, tags in passages:
        refs = [node(p) for p in (a, b) if p is not None]
        ways.append((next(ids), refs, {"osmAG:type": "passage", "name": name, "level": "1",
                                       "osmAG:from": frm, "osmAG:to": to, **tags}))
    return metric_osm(points, ways)


def replay(monitor, msg):
    """Receive a scripted message as the harness does: its time moves the scripted clock."""
    from osmag_copilot.copilot.clock import replay as replay_all
    return replay_all(monitor.time, monitor.receive, [msg])[0]
