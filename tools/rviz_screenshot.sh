#!/usr/bin/env bash
# The demo with rviz under Xvfb; saves a screenshot of rviz to docs/images/ (make screenshot).
# Needs rviz, xvfb and imagemagick (make screenshot installs them with apt-get).
# Env: OUT (the PNG), PORT (the ROS master's, 11341), DISP (Xvfb's display, :97), SHOT_AREA
# (shoot once the robot's `area` is this one, SBa-F1-COR: the demo's last corridor, so the
# robot, its scan, the route and the labels show together; "" shoots SHOT_WAIT s after the
# instruction), SHOT_WAIT (s, 60: the latest shot), LOGS (a directory to keep the logs in).
set -eo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-docs/images/rviz_demo.png}
PORT=${PORT:-11341}
DISP=${DISP:-:97}
SHOT_AREA=${SHOT_AREA-SBa-F1-COR}
SHOT_WAIT=${SHOT_WAIT:-60}
TMP=$(mktemp -d)
WS=${WS:-$(dirname "$PWD")/.$(basename "$PWD").ws}    # as the Makefile
source "$WS/devel/setup.bash"
export ROS_HOSTNAME=localhost ROS_MASTER_URI=http://127.0.0.1:$PORT DISPLAY=$DISP
Xvfb "$DISP" -screen 0 1400x900x24 >/dev/null 2>&1 &
XVFB=$!
cleanup() { kill "${AREA_ECHO:-}" 2>/dev/null || true; kill "$LAUNCH" 2>/dev/null || true
            sleep 2; kill "$XVFB" 2>/dev/null || true
            [ -z "${LOGS:-}" ] || { mkdir -p "$LOGS"; cp "$TMP"/*.log "$TMP"/*.csv "$LOGS" || :; }
            rm -rf "$TMP"; }
trap cleanup EXIT
roslaunch -p "$PORT" osmag_copilot copilot_sim.launch rviz:=true speedup:=3 \
  experience_file:="$TMP/experience.json" events_file:="$TMP/events.json" \
  >"$TMP/launch.log" 2>&1 &
LAUNCH=$!
for _ in $(seq 120); do rosservice list 2>/dev/null | grep -q /copilot/plan && break; sleep 1; done
sleep 8                                           # rviz up, the map drawn
"$WS/devel/lib/osmag_copilot/copilot_demo" _map:="$PWD/maps/demo_building.osm" \
  _out:="$TMP" >"$TMP/demo.log" 2>&1 &
DEMO=$!
PYTHONUNBUFFERED=1 rostopic echo -p /area >"$TMP/area.csv" 2>/dev/null &  # on each change
AREA_ECHO=$!
for _ in $(seq $((SHOT_WAIT * 5))); do       # the route is planned, the robot drives
  [ -n "$SHOT_AREA" ] && grep -q ",$SHOT_AREA\$" "$TMP/area.csv" && { sleep 2; break; }
  sleep 0.2
done
[ -z "$SHOT_AREA" ] || grep -q ",$SHOT_AREA\$" "$TMP/area.csv" ||
  echo "screenshot: the robot did not reach $SHOT_AREA within $SHOT_WAIT s; shot anyway" >&2
mkdir -p "$(dirname "$OUT")"
import -window root "$OUT"
echo "screenshot: $OUT"
wait "$DEMO" || true
