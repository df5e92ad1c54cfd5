"""ROS adapters: message conversions shared by the nodes in scripts/ (imports rospy)."""
