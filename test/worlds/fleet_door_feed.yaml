# Two robots on floor 2 of the demo building; the west door of room SBa-F2-08 is locked
# the building's door feed says so (test/fleet_doors.test).
closed_passages: [SBa-F2-08_to_SBa-F2-COR]
lidar: {seed: 1}
door_feed: true             # stage_sim publishes the doors' true states on /door_states
robots:
  - name: robot0
    start: {x: 4.0, y: 11.5, yaw: 0.0, level: "2"}
  - name: robot1
    start: {x: 6.0, y: 11.5, yaw: 0.0, level: "2"}
