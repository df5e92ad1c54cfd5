# Floor 2 of the demo building; the west door of room SBa-F2-08 is locked, its east door
# is open. Used by the simulator's unit tests and rostest suites.
closed_passages: [SBa-F2-08_to_SBa-F2-COR]
lidar: {seed: 1}
robot:
  name: robot0
  start: {x: 4.0, y: 11.5, yaw: 0.0, level: "2"}
