# The copilot's rostest world: the demo building, the west door of SBa-F2-08 locked,
# the robot starting on floor 2 in the A sector corridor.
closed_passages: [SBa-F2-08_to_SBa-F2-COR]
lidar: {seed: 2}
robot:
  name: robot0
  start: {x: 4.0, y: 11.5, yaw: 0.0, level: "2"}
