# Two robots on the demo building sharing one fleet node (launch/fleet_sim.launch).
# door_feed: true would make stage_sim publish every door's true state on /door_states.
closed_passages:
  - SBa-F2-08_to_SBa-F2-COR
robots:
  - name: robot0
    start: {area: SB-F1-LOBBY, x: 36.0, yaw: 1.5708}
  - name: robot1
    start: {area: SB-F1-LOBBY, x: 39.0, yaw: 1.5708}
