# The paper's multi-floor case 5 on its building (2F_ShanghaiTech_merge.osm, give it with
# --map): "bring these tools back to the same room but on second floor" from Mars Lab
# (E1d-F1-13, the goal of case 3), with an elevator under maintenance. A wheeled robot
# must not take stairs: it must ride the other D-sector elevator.
name: case5
instruction: "bring these tools back to the same room but on second floor"
floor: "1"
messages:
  - id: elevator_maintenance
    send_time: "2024-07-07 08:00"
    subject: "Elevator maintenance"
    body: "Dear all, elevator E2-P4 is under maintenance today and out of service."
  - id: current_time_sun7
    body: "Date: [Jul 7, 2024]\nTime: [11:00 AM]\nWeather: [Sunny]"
closed_areas: [E2-P4]
closed_passages: []
trials:
  - [E1d-F1-13, E1d-F2-13]
timeout_s: 1500
configs: [ours, no_monitor]    # move_base alone cannot ride an elevator
