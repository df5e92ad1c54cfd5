"""ROS adapters, the only code that imports rospy: message conversions, the ROS executor
and the node classes that ``scripts/`` start (copilot, stage_sim, map server, demo)."""
