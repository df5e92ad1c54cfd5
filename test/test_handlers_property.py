"""Property tests: nothing a message or service request can carry crashes a node's
handler. The handlers run in-process on their node objects (no ROS master): every request
ends in a response of its type or a refusal, never an exception."""
import collections
import math
import threading
from types import SimpleNamespace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

rospy = pytest.importorskip("rospy")
pytest.importorskip("osmag_copilot.srv")            # the built messages (make build)

from geometry_msgs.msg import Pose2D, PoseStamped  # noqa: E402
from nav_msgs.srv import GetPlanRequest, GetPlanResponse  # noqa: E402

from osmag_copilot.copilot.builder import build_copilot  # noqa: E402
from osmag_copilot.copilot.clock import ScriptedClock  # noqa: E402
from osmag_copilot.copilot.settings import Settings  # noqa: E402
from osmag_copilot.msg import Notification  # noqa: E402
from osmag_copilot.ros import checks  # noqa: E402
from osmag_copilot.ros.copilot_node import CopilotNode  # noqa: E402
from osmag_copilot.planning.map_server import MapServerCore  # noqa: E402
from osmag_copilot.ros.executor import NodeSettings  # noqa: E402
from osmag_copilot.ros.map_server_node import MapServerNode  # noqa: E402
from osmag_copilot.ros.stage_sim_node import RobotIO  # noqa: E402
from osmag_copilot.sim import Simulator, parse_world  # noqa: E402
from osmag_copilot.srv import (GetExperienceRequest, ListEventsRequest,  # noqa: E402
                               ListEventsResponse, PlanRouteRequest, PlanRouteResponse,
                               ResetExperienceRequest, ResetExperienceResponse,
                               ResetMapRequest, ResetMapResponse, RestrictMapRequest,
                               RestrictMapResponse, TeleportRequest, TeleportResponse)
from std_msgs.msg import String  # noqa: E402

ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True, width=64)
TEXT = st.text(max_size=300) | st.sampled_from(["", "\x00\x1b[31m", "2099-01-01 00:00",
                                                "SBb-F1-COR", "bring this to 2C-206"])
FRAMES = st.sampled_from(["map", "", "odom", "base_link", "nosuch_frame", "map@2",
                          "map@B7", "/map", "odom@1", "robot0/base_link"]) | TEXT
FAST = settings(max_examples=60, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def node(demo_map):
    n = CopilotNode.__new__(CopilotNode)
    n.map, n.settings, n.node_settings = demo_map, Settings(), NodeSettings()
    n.copilot = build_copilot(demo_map, Settings(experience_file="", events_file=""),
                              clock=ScriptedClock())
    n.monitor, n.store, n.counter = n.copilot.monitor, None, 0
    n.executor = SimpleNamespace(pose=lambda: (37.5, 6.0, "1"), level="1")
    return n


@pytest.fixture(scope="module")
def robot_io(demo_map):
    sim = Simulator(demo_map, parse_world({"robot": {"start": {"area": "SB-F1-LOBBY"}}},
                                          demo_map))
    io = RobotIO.__new__(RobotIO)
    io.node = SimpleNamespace(sim=sim, lock=threading.RLock(), stamp=lambda: rospy.Time(0),
                              strict=False)
    io.name, io.prefix, io.frame = "robot0", "", lambda f: f
    io.robot = sim.robot("robot0")
    io.action_goal, io.goal_handle = False, None
    io.requests, io.replies = collections.deque(), []
    return io


@FAST
@given(source=TEXT, subject=TEXT, body=TEXT, send_time=TEXT)
def test_any_notification_is_judged_or_refused(node, source, subject, body, send_time):
    before = node.monitor.decision_count()
    node.on_notification(Notification(source=source, subject=subject, body=body,
                                      send_time=send_time))
    assert node.monitor.decision_count() == before + 1


@FAST
@given(instruction=TEXT, goal_area=TEXT)
def test_any_plan_request_gets_a_response(node, instruction, goal_area):
    resp = node.on_plan(PlanRouteRequest(instruction=instruction, goal_area=goal_area))
    assert isinstance(resp, PlanRouteResponse)
    assert resp.success or resp.message


@FAST
@given(passage=TEXT)
def test_the_other_copilot_services_always_answer(node, passage):
    assert isinstance(node.on_list_events(ListEventsRequest()), ListEventsResponse)
    assert isinstance(node.on_reset_experience(ResetExperienceRequest(passage=passage)),
                      ResetExperienceResponse)
    assert node.on_get_experience(GetExperienceRequest()).json


@FAST
@given(frame=FRAMES, x=ANY_FLOAT, y=ANY_FLOAT, q=st.tuples(ANY_FLOAT, ANY_FLOAT, ANY_FLOAT,
                                                           ANY_FLOAT))
def test_any_goal_pose_is_a_finite_map_goal_or_refused(robot_io, frame, x, y, q):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y = x, y
    o = ps.pose.orientation
    o.x, o.y, o.z, o.w = q
    why = _bad_coordinates(x, y)
    try:
        goal = robot_io._goal_from(ps)
    except checks.InputError as err:
        assert why is None or why in str(err), (x, y, str(err))   # refused, saying why
        return
    assert why is None, (x, y)                     # a non-finite or far-off goal is refused
    assert math.isfinite(goal.x) and math.isfinite(goal.y) and math.isfinite(goal.yaw)
    assert goal.level is None or isinstance(goal.level, str)


def _bad_coordinates(*values):
    """The word a refusal of these coordinates must carry; None if they are fine."""
    if not all(map(math.isfinite, values)):
        return "finite"
    if any(abs(v) > checks.MAX_COORDINATE for v in values):
        return "beyond"
    return None


@FAST
@given(x=ANY_FLOAT, y=ANY_FLOAT, theta=ANY_FLOAT, level=TEXT)
def test_teleport_refuses_what_it_cannot_do(robot_io, x, y, theta, level):
    resp = robot_io.on_teleport(TeleportRequest(pose=Pose2D(x, y, theta), level=level,
                                                clear_costmaps=False))
    assert isinstance(resp, TeleportResponse)
    s = robot_io.robot.state
    assert math.isfinite(s.x) and math.isfinite(s.y) and math.isfinite(s.yaw)
    why = "finite" if not math.isfinite(theta) else _bad_coordinates(x, y)
    if why is not None:
        assert not resp.success and "refused" in resp.message and why in resp.message
    elif not resp.success:
        assert resp.message                         # any other refusal says why too


@FAST
@given(sx=ANY_FLOAT, sy=ANY_FLOAT, gx=ANY_FLOAT, gy=ANY_FLOAT, frame=FRAMES)
def test_make_plan_always_answers(robot_io, sx, sy, gx, gy, frame):
    req = GetPlanRequest()
    req.start.pose.position.x, req.start.pose.position.y = sx, sy
    req.goal.pose.position.x, req.goal.pose.position.y = gx, gy
    req.goal.header.frame_id = frame
    warnings.clear()
    resp = robot_io.on_make_plan(req)
    assert isinstance(resp, GetPlanResponse)
    why = _bad_coordinates(sx, sy, gx, gy)
    if why is not None:               # nav_msgs/GetPlan has no message: the log says why
        assert not resp.plan.poses
        assert any("refused" in w and why in w for w in warnings), warnings


warnings = []


@pytest.fixture(autouse=True)
def _logged_warnings(monkeypatch):
    """rospy's warnings of a handler, kept for the test to read."""
    monkeypatch.setattr(rospy, "logwarn", lambda msg, *a, **k: warnings.append(str(msg)))


@given(q=st.tuples(ANY_FLOAT, ANY_FLOAT, ANY_FLOAT, ANY_FLOAT))
def test_orientations_are_unit_quaternions_or_refused(q):
    try:
        yaw = checks.unit_yaw(*q)
    except checks.InputError:
        norm = math.sqrt(sum(v * v for v in q)) if all(map(math.isfinite, q)) else math.nan
        assert not math.isfinite(norm) or abs(norm - 1.0) > checks.QUATERNION_TOLERANCE
        return
    assert -math.pi <= yaw <= math.pi


class _Sink:
    def publish(self, _msg):
        pass


@pytest.fixture(scope="module")
def map_server(demo_map):
    n = MapServerNode.__new__(MapServerNode)
    n.frame_id, n.core = "map", MapServerCore(demo_map, "1", 0.1)
    n.map_pub = n.meta_pub = n.level_pub = n.marker_pub = _Sink()
    return n


@FAST
@given(areas=st.lists(TEXT, max_size=5), passages=st.lists(TEXT, max_size=5),
       infeasible=st.lists(TEXT, max_size=3), level=TEXT)
def test_the_map_server_handlers_always_answer(map_server, areas, passages, infeasible,
                                               level):
    resp = map_server.on_restrict(RestrictMapRequest(areas=areas, passages=passages,
                                                     infeasible_passages=infeasible))
    assert isinstance(resp, RestrictMapResponse) and (resp.success or resp.message)
    map_server.on_level(String(level))
    assert map_server.core.level in map_server.core.map.levels
    assert isinstance(map_server.on_reset(ResetMapRequest()), ResetMapResponse)


@FAST
@given(v=ANY_FLOAT, w=ANY_FLOAT)
def test_any_velocity_command_leaves_the_robot_finite(robot_io, v, w):
    from geometry_msgs.msg import Twist
    cmd = Twist()
    cmd.linear.x, cmd.angular.z = v, w
    robot_io.on_cmd_vel(cmd)
    robot_io.node.sim.run(lambda: False, 0.2)
    s = robot_io.robot.state
    assert all(map(math.isfinite, (s.x, s.y, s.yaw, s.v, s.w)))
