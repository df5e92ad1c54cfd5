# Parameters of copilot_node (loaded into /copilot by the launch files).
llm: offline                  # offline | openai:MODEL | deepseek:MODEL |
                              # openai-compatible:URL:MODEL | replay:FILE
record: ""                    # a cassette file to record every LLM exchange to
temperature: 0.0
max_tokens: 1024
llm_timeout: 30.0             # s per LLM request
llm_retries: 3                # retries on 429, 5xx and network errors
experience_file: ~/.ros/osmag_copilot/experience.json   # shared by every robot using it
robot_name: ""                # written into each experience record
failure_half_life_h: 24.0     # old door failures weigh half as much after this long
approval_rounds: 6            # plans offered to the NavigationEventMonitor per route
max_replans: 12               # route replans after failed passages before giving up
use_monitor: true             # false: the ablation without NavigationEventMonitor
use_cost_evaluator: true      # false: the ablation with distance-only costs
stairs_ok: false              # a wheeled robot: never stairs
d_soft: 10.0                  # m added to edges in areas to try to avoid
move_base: move_base          # the move_base action to drive
restrict_service: restrict_map  # the map server's restriction service
map_frame: map
base_frame: base_link
waypoint_timeout: 300.0       # s (ROS time) per passage before giving it up
map_settle: 0.2               # s (wall) after the restricted map is published
map_topic: map                # where the restricted map is seen published
nominal_speed: 0.6            # m/s for the ETA in the feedback
floor_height: 3.0
