# Set-up and entry points. `make demo` and `make test` each install what they need
# (Debian packages), build the catkin workspace and run.
SHELL := /bin/bash
PY := /usr/bin/python3
# The catkin workspace lives beside the clone, never inside it: rosrun searches the
# package's source folder with `find -L`, and a workspace inside it (which links back to
# the source) makes every executable non-unique and the search loop.
WS ?= $(abspath $(CURDIR)/..)/.$(notdir $(CURDIR)).ws
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
APT_PACKAGES := catkin ros-message-generation ros-message-runtime ros-std-msgs \
  ros-geometry-msgs ros-nav-msgs ros-sensor-msgs ros-std-srvs ros-visualization-msgs \
  ros-move-base-msgs ros-actionlib-msgs libactionlib-msgs-dev python3-rospy python3-actionlib python3-rostest \
  python3-roslaunch python3-rosmaster python3-rostopic python3-rosservice python3-rosnode rosbash python3-std-msgs python3-geometry-msgs \
  python3-nav-msgs python3-sensor-msgs python3-std-srvs python3-visualization-msgs python3-jieba unicode-data \
  python3-move-base-msgs python3-actionlib-msgs python3-shapely python3-numpy python3-lxml \
  python3-skimage python3-scipy python3-matplotlib python3-jsonschema python3-dateutil \
  python3-yaml python3-pil python3-tf2-msgs ros-tf2-msgs python3-tf2-ros python3-rosgraph-msgs python3-requests python3-pytest python3-hypothesis python3-tqdm \
  python3-diagnostic-updater python3-diagnostic-msgs ros-diagnostic-msgs python3-rosbag python3-numba \
  mypy flake8
DEMO_OUT ?= $(CURDIR)/demo_out
DEMO_PORT ?= 11321

.PHONY: deps build env check demo demo-core test bench screenshot clean

deps:
	@dpkg -s $(APT_PACKAGES) >/dev/null 2>&1 || { \
	  $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends \
	    $(APT_PACKAGES); }

build: deps
	@mkdir -p $(WS)/src
	@ln -sfn $(CURDIR) $(WS)/src/osmag_copilot
	@echo "catkin_make in $(WS) (log: $(WS)/build.log)"
	@cd $(WS) && catkin_make -DPYTHON_EXECUTABLE=$(PY) >$(WS)/build.log 2>&1 || \
	  { tail -40 $(WS)/build.log; exit 1; }

# `eval "$$(make -s env)"`: source the workspace (after `make build`)
env:
	@echo "source $(WS)/devel/setup.bash"

demo: build
	@mkdir -p $(DEMO_OUT)
	source $(WS)/devel/setup.bash && export ROS_HOSTNAME=localhost \
	  ROS_MASTER_URI=http://127.0.0.1:$(DEMO_PORT) && \
	  roslaunch -p $(DEMO_PORT) osmag_copilot demo.launch out:=$(DEMO_OUT) 2>&1 | \
	  tee $(DEMO_OUT)/demo.log | grep --line-buffered -E "demo:|copilot:|ERROR|FATAL"
	@grep -q "demo: SUCCESS" $(DEMO_OUT)/demo.log

demo-core: build
	source $(WS)/devel/setup.bash && $(PY) scripts/osmag_demo --out $(DEMO_OUT)

# Static checks: types (mypy.ini) and style (.flake8), both must be clean.
check: deps
	mypy
	flake8 src scripts test tools

# Every test runs cold: a fresh HOME, ROS_HOME and cache directory, removed afterwards,
# so no d_ij cache, events file, experience or fleet state of an earlier run can help.
test: build check
	@set -e; cold=$$(mktemp -d -t osmag_copilot_test.XXXXXX); trap 'rm -rf "$$cold"' EXIT; \
	  mkdir -p $$cold/home $$cold/ros $$cold/cache; \
	  export HOME=$$cold/home ROS_HOME=$$cold/ros XDG_CACHE_HOME=$$cold/cache \
	    OSMAG_COPILOT_CACHE=$$cold/cache/osmag_copilot ROS_HOSTNAME=localhost \
	    ROS_MASTER_URI=http://127.0.0.1:11411 MPLCONFIGDIR=$$cold/mpl; \
	  echo "make test: cold HOME, ROS_HOME and caches in $$cold"; \
	  source $(WS)/devel/setup.bash; \
	  $(PY) -m pytest -q -p no:cacheprovider test; \
	  shopt -s nullglob; for t in test/*.test; do rostest $$t; done

# Optional (not in make test: rviz and its Qt/OGRE stack take minutes to install): the demo
# with rviz under Xvfb, a screenshot to docs/images/rviz_demo.png.
SCREENSHOT_PACKAGES := rviz xvfb imagemagick x11-apps xauth
screenshot: build
	@dpkg -s $(SCREENSHOT_PACKAGES) >/dev/null 2>&1 || { $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends \
	    $(SCREENSHOT_PACKAGES); }
	WS=$(WS) tools/rviz_screenshot.sh

bench: build
	source $(WS)/devel/setup.bash && $(PY) -m osmag_copilot bench-plan \
	  ../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm --routes 50 --json

clean:
	rm -rf $(WS) $(DEMO_OUT) .ws
