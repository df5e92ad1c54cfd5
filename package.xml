<?xml version="1.0"?>
<package format="3">
  <name>osmag_copilot</name>
  <version>0.1.0</version>
  <description>
    LiDAR navigation on osmAG (OpenStreetMap Area Graph) maps with an LLM as copilot:
    passage planning with in-area distances, passage costs from experience, and a
    navigation event monitor that restricts where the robot may go.
  </description>
  <maintainer email="dev@osmag-copilot.invalid">osmag_copilot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>rospy</depend>
  <exec_depend>rosgraph</exec_depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>

  <exec_depend>python3-shapely</exec_depend>
  <exec_depend>python3-lxml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-skimage</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-requests</exec_depend>
  <exec_depend>python3-jsonschema</exec_depend>
  <exec_depend>python3-dateutil</exec_depend>
  <exec_depend>python3-jieba</exec_depend>
  <exec_depend>unicode-data</exec_depend>  <!-- Unihan readings: Chinese names in pinyin -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-numba</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
