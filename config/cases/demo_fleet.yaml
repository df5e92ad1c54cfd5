# A fleet case on the project's building (maps/demo_building.osm): the west door of
# classroom 2A-208 is locked and nobody has announced it; chairs go to the classroom from
# the A sector's offices on floor 2. experiment --fleet N spreads the trials over N
# robots: sharing the fleet's experience, only the first robot should meet the locked door.
name: demo_fleet
map: null
instruction: "please bring these chairs to classroom 2A-208"
floor: "2"
messages:
  - id: clock
    body: "Date: [Mar 3, 2025]\nTime: [10:00 AM]\nWeather: [Sunny]"
closed_areas: []
closed_passages:
  - SBa-F2-08_to_SBa-F2-COR
trials:
  - [SBa-F2-01, SBa-F2-08]
  - [SBa-F2-02, SBa-F2-08]
  - [SBa-F2-03, SBa-F2-08]
  - [SBa-F2-04, SBa-F2-08]
  - [SBa-F2-06, SBa-F2-08]
  - [SBa-F2-07, SBa-F2-08]
timeout_s: 900
configs: [ours, no_monitor, no_cost_evaluator, move_base_cleared, move_base_kept]
