#!/usr/bin/env bash
# The demo with rviz under Xvfb; saves a screenshot of rviz to docs/images/ (make screenshot).
# Needs rviz, xvfb and imagemagick (make screenshot installs them with apt-get).
set -eo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-docs/images/rviz_demo.png}
PORT=${PORT:-11341}
DISP=${DISP:-:97}
TMP=$(mktemp -d)
source .ws/devel/setup.bash
export ROS_HOSTNAME=localhost ROS_MASTER_URI=http://127.0.0.1:$PORT DISPLAY=$DISP
Xvfb "$DISP" -screen 0 1400x900x24 >/dev/null 2>&1 &
XVFB=$!
cleanup() { kill "$LAUNCH" 2>/dev/null || true; sleep 2; kill "$XVFB" 2>/dev/null || true;
            rm -rf "$TMP"; }
trap cleanup EXIT
roslaunch -p "$PORT" osmag_copilot copilot_sim.launch rviz:=true speedup:=3 \
  experience_file:="$TMP/experience.json" events_file:="$TMP/events.json" \
  >"$TMP/launch.log" 2>&1 &
LAUNCH=$!
for _ in $(seq 120); do rosservice list 2>/dev/null | grep -q /copilot/plan && break; sleep 1; done
sleep 8                                           # rviz up, the map drawn
.ws/devel/lib/osmag_copilot/copilot_demo _map:="$PWD/maps/demo_building.osm" \
  _out:="$TMP" >"$TMP/demo.log" 2>&1 &
DEMO=$!
sleep 20                                          # the route is planned, the robot drives
mkdir -p "$(dirname "$OUT")"
import -window root "$OUT"
echo "screenshot: $OUT"
wait "$DEMO" || true
