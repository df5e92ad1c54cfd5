# World of the demo building (maps/demo_building.osm) for stage_sim / `simulate`.
# Format: docs/SIMULATOR.md. The true building: every passage open except these.
resolution: 0.05
closed_passages:
  - SBa-F2-08_to_SBa-F2-COR          # a door on floor 2 found locked
obstacles:
  - {level: "1", x: 20.0, y: 11.0, width: 0.6, depth: 0.6}   # a cart in corridor A
lidar: {range_max: 6.0, beams: 360, fov_deg: 360, noise_std: 0.01, rate: 10, seed: 0}
elevator_ride_time: 10.0
cmd_vel_timeout: 0.5
robot:
  name: robot0
  start: {area: SB-F1-LOBBY, yaw: 1.5708}
  # radius: the copilot's clearance setting unless given here
  max_vel_x: 0.8
  max_vel_theta: 1.5
  acc_lim_x: 1.0
  acc_lim_theta: 2.5
