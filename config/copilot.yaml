# Parameters of copilot_node (loaded into /copilot by the launch files). Every value here
# is the default of osmag_copilot.copilot.settings.Settings (the copilot) or of
# osmag_copilot.ros.executor.NodeSettings (the node's ROS side); a test keeps them equal.
# The launch files override map, llm and experience_file.

# --- the LLM backend (Settings) ---
llm: offline                  # offline | openai:MODEL | deepseek:MODEL |
                              # ollama:[URL:]MODEL | llamacpp:[URL:]MODEL |
                              # openai-compatible:URL:MODEL | replay:FILE
record: ""                    # a cassette file to record every LLM exchange to
temperature: 0.0
max_tokens: 1024
llm_timeout: 30.0             # s per LLM request
llm_retries: 3                # retries on 429, 5xx and network errors
prompts_dir: ""               # "": the package's prompts/ (source checkout or install space)
trust_llm_alone: false        # false: the LLM may add restrictions, never drop the rules' ones
# --- the robot and the building (Settings) ---
clearance: 0.25               # m kept from walls: d_ij, rendered grids, simulated robot
floor_height: 3.0             # m per floor where the map has no height tags
elevator_penalty: 0.0         # cost added per elevator ride
stairs_ok: false              # a wheeled robot: never stairs
# --- the robot profile, for reading notices (Settings; docs/COPILOT.md) ---
networked: true               # needs the network: network/Wi-Fi works in named areas are soft
wheeled: true                 # on wheels: wet or slippery floors are soft
carries_payload: true         # carries things: crowds in named areas are soft
site_names: "SIST,信息,information science"   # the building's own names: other schools' buildings are elsewhere
# --- passage costs pc_i and d_soft (Settings) ---
d_soft: 10.0                  # m added to edges in areas to try to avoid
soft_detour: 1.5              # route around areas to try to avoid when at most this x as costly (0: d_soft only)
cost_base: 10.0               # pc_i of a door with no experience
cost_likely_open: 0.0         # pc_i of automatic doors, openings, doors last passed
cost_failure: 40.0            # pc_i added by one fresh failure (several add up)
cost_max: 100.0               # pc_i never exceeds this
failure_half_life_h: 24.0     # old door failures weigh half as much after this long
# --- the mission loop (Settings) ---
approval_rounds: 6            # plans offered to the NavigationEventMonitor per route
max_replans: 12               # route replans after failed passages before giving up
use_monitor: true             # false: the ablation without NavigationEventMonitor
use_cost_evaluator: true      # false: the ablation with distance-only costs
failure_validity_s: 0.0       # a failed door is infeasible this long for every plan (0: this mission)
# --- experience (Settings) ---
experience_file: ~/.ros/osmag_copilot/experience.json   # "" keeps it in memory only
events_file: ~/.ros/osmag_copilot/events.json   # tracked events, reloaded on restart; "": memory
clear_events: false           # true: set events_file aside at start (kept as FILE.cleared-TIME), none restored
robot_name: ""                # written into each experience record
# --- the node's ROS side (NodeSettings) ---
map_frame: map
base_frame: base_link
move_base: move_base          # the move_base action to drive
restrict_service: restrict_map  # the map server's restriction service
reset_service: reset_map      # the map server's service that gives the full map back
keep_restricted: false        # true: leave the route's restricted map after a mission
map_topic: map                # where the restricted map is seen published
waypoint_timeout: 300.0       # s (ROS time) per passage before giving it up
map_settle: 0.2               # s (wall) after the restricted map is published
nominal_speed: 0.6            # m/s for the ETA in the feedback
level: ""                     # the robot's floor until /level says ("": the first)
move_base_silence: 10.0       # s (wall) without move_base status: the mission fails, no door blamed
clock_anchor: ""              # under simulated time: the calendar at sim time 0 ("": wall now)
fleet: ""                     # the fleet node's namespace, e.g. /fleet ("": a lone robot; docs/FLEET.md)
fleet_timeout: 3.0            # s (wall) without a fleet state: navigate on the local copy, degraded
startup_timeout: 120.0        # s (wall) a navigate goal or plan waits for a first start's d_ij
ride_elevator: ride_elevator  # the RideElevator action (stage_sim, or a real elevator bridge)
set_level_service: set_level  # the map server's floor switch after a ride
initialpose_topic: initialpose  # where the pose is re-published after a ride (AMCL)
ride_timeout: 120.0           # s (wall) for one elevator ride
