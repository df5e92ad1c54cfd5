# A demo case on the project's building (maps/demo_building.osm): the B sector main
# corridor on floor 1 is closed for painting; deliveries from floor-1 rooms to Lena
# Hoffmann's office (SBa-F1-01) must go round by the outside.
name: demo_painting
map: null                      # null: the map given on the command line
instruction: "please bring this document to Lena Hoffmann"
floor: "1"
messages:
  - id: painting
    send_time: "2025-03-03 08:00"
    subject: "Corridor closed"
    body: "The B sector main corridor on the first floor is closed today for floor painting."
  - id: clock
    body: "Date: [Mar 3, 2025]\nTime: [10:00 AM]\nWeather: [Sunny]"
closed_areas: [SBb-F1-COR]      # scored: no odometry sample may lie here
closed_passages:                # doors closed in the simulated world
  - SBb-F1-COR_to_SBc-F1-COR
  - SBa-F1-COR_to_SBb-F1-COR
trials:                         # [start area, goal area]
  - [SB-F1-LOBBY, SBa-F1-01]
  - [SBc-F1-03, SBa-F1-01]
  - [SBc-F1-07, SBa-F1-01]
timeout_s: 1200
