# move_base parameters of stage_sim's built-in move_base (load under <robot ns>/move_base).
# Names as in move_base / costmap_2d / global_planner / base_local_planner.
planner_frequency: 0.0        # 0: plan once, replan when the path is blocked
planner_patience: 5.0
controller_frequency: 10.0
controller_patience: 15.0
oscillation_timeout: 20.0     # 0 disables
oscillation_distance: 0.5
recovery_behavior_enabled: true
conservative_reset_dist: 3.0
global_costmap:
  # inflation_radius: the robot's clearance + 0.30 m unless set here
  cost_scaling_factor: 10.0
  obstacle_range: 5.5
  raytrace_range: 6.0
  update_frequency: 5.0
  clearing: true
  marking: true
  track_unknown_space: true
GlobalPlanner:
  cost_factor: 3.0
  default_tolerance: 0.0
  allow_unknown: false
TrajectoryPlannerROS:
  max_vel_x: 0.8
  max_vel_theta: 1.5
  acc_lim_x: 1.0
  acc_lim_theta: 2.5
  xy_goal_tolerance: 0.2
  yaw_goal_tolerance: 0.3
  sim_time: 1.5
  vx_samples: 6
  vtheta_samples: 15
