# The project's own evaluation set for the NavigationEventMonitor's offline judge.
# Written before the rules were tuned; none of the paper's notices is in it.
#
# Each notice: id, map (a key of `maps`), category, send_time, subject, text and labels:
#   relevant: does the notice restrict this robot's navigation?
#   hard / soft: areas to avoid / try to avoid (area names or ids; a parent stands for
#                its leaves; "elevators" / "stairs" / "outdoor" stand for every such leaf)
#   window: [start, end] ISO local times, end "open" for "until further notice"
#   before: ids of notices received first (an end notice ends their events)
#   lifted: areas no longer restricted once this notice is read
# Dates: 2025-07-04 is a Friday; 2025-07-07 a Monday.
maps:
  paper: ../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  demo: ../../maps/demo_building.osm
notices:
# ---------------------------------------------------------------- closures, no entry
- id: p-close-room
  map: paper
  category: closure
  send_time: 2025-07-04 09:00
  subject: Room 1B-109 closed on Monday
  text: The VIP conference room 1B-109 will be closed all day on July 7 for a private board meeting.
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-07 00:00, 2025-07-07 23:59:59]
- id: p-no-entry-corridor
  map: paper
  category: closure
  send_time: 2025-07-04 09:00
  subject: No entry to the C sector main corridor
  text: Due to a structural inspection finding, there is no entry to the C sector main corridor from 8:00 to 18:00 on July 8.
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-07-08 08:00, 2025-07-08 18:00]
- id: p-closed-until-notice
  map: paper
  category: closure
  send_time: 2025-07-04 09:00
  subject: Mars Lab closed
  text: The Mars Lab (1D-105) is closed until further notice after a water pipe burst. Staff should work from home.
  relevant: true
  hard: [E1d-F1-13]
  window: [2025-07-04 09:00, open]
- id: p-closed-lobby-second
  map: paper
  category: closure
  send_time: 2025-07-04 09:00
  subject: Second floor lobby not accessible
  text: The lobby on the second floor will not be accessible on Saturday, July 5, because the glass railing is being replaced.
  relevant: true
  hard: [E1-F2-COR-01]
  window: [2025-07-05 00:00, 2025-07-05 23:59:59]
- id: p-office-locked
  map: paper
  category: closure
  send_time: 2025-07-04 09:00
  subject: Office of Tom Kneip locked during travel
  text: Tom Kneip's office will be locked and off limits to visitors and delivery robots until July 18 while he is travelling.
  relevant: true
  hard: [E1b-F1-07]
  window: [2025-07-04 09:00, 2025-07-18 23:59:59]
- id: d-close-kitchen
  map: demo
  category: closure
  send_time: 2025-07-04 09:00
  subject: Kitchen closed
  text: The kitchen 1C-108 is closed today for pest control. Please do not enter.
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
- id: d-close-sector-floor
  map: demo
  category: closure
  send_time: 2025-07-04 09:00
  subject: A sector, second floor, closed on Monday
  text: On Monday the A sector on the second floor will be closed to everyone while the fire doors are tested.
  relevant: true
  hard: [SBa-F2]
  window: [2025-07-07 00:00, 2025-07-07 23:59:59]
- id: d-no-entry-lab
  map: demo
  category: closure
  send_time: 2025-07-04 09:00
  subject: Restricted access to the networking lab
  text: Access to the networking lab is restricted from 13:00 to 16:00 on July 4 during a laser experiment. No entry without goggles and training.
  relevant: true
  hard: [SBc-F2-02]
  window: [2025-07-04 13:00, 2025-07-04 16:00]
- id: d-closed-one-open-other
  map: demo
  category: closure
  send_time: 2025-07-04 09:00
  subject: Meeting rooms
  text: Meeting room 2B-203 is closed for the day. Meeting room 2A-203 remains open as usual.
  relevant: true
  hard: [SBb-F2-03]
  window: [2025-07-04 09:00, 2025-07-05 09:00]
# ---------------------------------------------------------------- renovation, construction
- id: p-renovate-classrooms
  map: paper
  category: renovation
  send_time: 2025-07-04 09:00
  subject: Classroom renovation this summer
  text: Classrooms 1B-101, 1B-103 and 1B-105 will be renovated from July 10 to August 20, 2025. Items left in them must be collected before July 9.
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10]
  window: [2025-07-10 00:00, 2025-08-20 23:59:59]
- id: p-construction-corridor
  map: paper
  category: renovation
  send_time: 2025-07-04 09:00
  subject: Construction work in the D sector main corridor
  text: Construction of a new ventilation shaft will take place in the D sector main corridor for two weeks starting July 7. The corridor is closed to all traffic.
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-07 00:00, 2025-07-21 00:00]
- id: p-refurbish-meeting
  map: paper
  category: renovation
  send_time: 2025-07-04 09:00
  subject: Refurbishment of meeting room 1D-201
  text: The meeting room 1D-201 on the second floor is being refurbished (new floor and furniture) from July 7 to July 11.
  relevant: true
  hard: [E1d-F2-07]
  window: [2025-07-07 00:00, 2025-07-11 23:59:59]
- id: d-renovate-washrooms
  map: demo
  category: renovation
  send_time: 2025-07-04 09:00
  subject: Washroom renovation
  text: The washrooms 1A-105 and 1C-104 will be renovated next week, from July 7 to July 11.
  relevant: true
  hard: [SBa-F1-05, SBc-F1-04]
  window: [2025-07-07 00:00, 2025-07-11 23:59:59]
- id: d-construction-corridor
  map: demo
  category: renovation
  send_time: 2025-07-04 09:00
  subject: Building works in the B sector corridor, first floor
  text: Contractors will build a new partition wall in the B sector main corridor on the first floor. Work runs from 7:00 to 19:00 on July 5.
  relevant: true
  hard: [SBb-F1-COR]
  window: [2025-07-05 07:00, 2025-07-05 19:00]
# ---------------------------------------------------------------- safety, drills
- id: p-evacuation-drill
  map: paper
  category: safety
  send_time: 2025-07-04 09:00
  subject: Evacuation exercise in the D sector
  text: An evacuation exercise will be held in the D sector on July 9 from 10:00 to 11:30. Everyone will leave the D sector when the alarm sounds.
  relevant: true
  hard: [E1d-F1]
  window: [2025-07-09 10:00, 2025-07-09 11:30]
- id: d-gas-leak
  map: demo
  category: safety
  send_time: 2025-07-04 09:00
  subject: Gas leak in the kitchen
  text: A gas leak was detected in the kitchen. Keep away from the kitchen until the technicians declare it safe.
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-07-04 09:00, 2025-07-05 09:00]
- id: d-spill-lab
  map: demo
  category: safety
  send_time: 2025-07-04 09:00
  subject: Chemical spill
  text: There was a chemical spill in the embedded systems lab this morning. The lab is sealed off today.
  relevant: true
  hard: [SBb-F2-07]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
# ---------------------------------------------------------------- crowds and events
- id: p-reception-lobby
  map: paper
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Welcome reception for new students
  text: A welcome reception for new students will take place in the lobby on July 7 from 15:00 to 17:00. Expect many people.
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-07 15:00, 2025-07-07 17:00]
- id: p-exhibition-corridor
  map: paper
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Poster exhibition
  text: The annual poster exhibition will be set up in the B sector main corridor all day on July 8. Visitors are welcome.
  relevant: true
  soft: [E1b-F1-COR-01]
  window: [2025-07-08 00:00, 2025-07-08 23:59:59]
- id: p-open-day
  map: paper
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Campus open day
  text: On Saturday, July 5, high school visitors will tour the robotics training lab and the Mars Lab in groups of twenty.
  relevant: true
  soft: [E1c-F1-08, E1d-F1-13]
  window: [2025-07-05 00:00, 2025-07-05 23:59:59]
- id: d-party-lobby
  map: demo
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Farewell party in the main hall
  text: Join us for a farewell party in the main hall on Friday afternoon from 16:00 to 18:00.
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2025-07-04 16:00, 2025-07-04 18:00]
- id: d-career-fair
  map: demo
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Career fair
  text: The career fair on July 9 fills the A sector main corridor on the first floor with company booths. It will be crowded between 10:00 and 15:00.
  relevant: true
  soft: [SBa-F1-COR]
  window: [2025-07-09 10:00, 2025-07-09 15:00]
- id: d-ceremony-classroom
  map: demo
  category: crowd
  send_time: 2025-07-04 09:00
  subject: Award ceremony
  text: The award ceremony will be held in classroom 2A-208 on Tuesday. About 80 guests are expected.
  relevant: true
  soft: [SBa-F2-08]
  window: [2025-07-08 00:00, 2025-07-08 23:59:59]
# ---------------------------------------------------------------- works and maintenance nearby, cleaning
- id: p-maintenance-corridor
  map: paper
  category: maintenance
  send_time: 2025-07-04 09:00
  subject: Ceiling light maintenance
  text: Electricians will replace ceiling lights in the B sector main corridor on July 7. Ladders will stand in the corridor; please pass with care.
  relevant: true
  soft: [E1b-F1-COR-01]
  window: [2025-07-07 00:00, 2025-07-07 23:59:59]
- id: p-repair-door
  map: paper
  category: maintenance
  send_time: 2025-07-04 09:00
  subject: Door repair near the lobby
  text: Maintenance staff will repair the automatic door between the lobby and the C sector main corridor this afternoon from 13:00 to 15:00.
  relevant: true
  soft: [E1-F1-COR-01, E1c-F1-COR-01]
  window: [2025-07-04 13:00, 2025-07-04 15:00]
- id: p-cleaning-lobby
  map: paper
  category: cleaning
  send_time: 2025-07-04 09:00
  subject: Deep cleaning
  text: The cleaning company will wax the floor of the first floor lobby on Sunday, July 6. The floor will be wet and slippery.
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-06 00:00, 2025-07-06 23:59:59]
- id: d-maintenance-corridor
  map: demo
  category: maintenance
  send_time: 2025-07-04 09:00
  subject: Air conditioning maintenance
  text: Technicians will service the air conditioning units in the C sector main corridor on the second floor on July 8 between 9:00 and 12:00.
  relevant: true
  soft: [SBc-F2-COR]
  window: [2025-07-08 09:00, 2025-07-08 12:00]
- id: d-cleaning-corridors
  map: demo
  category: cleaning
  send_time: 2025-07-04 09:00
  subject: Carpet cleaning tonight
  text: The carpets of the A sector main corridor and the B sector main corridor on the first floor will be cleaned tonight.
  relevant: true
  soft: [SBa-F1-COR, SBb-F1-COR]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
- id: d-painting-works
  map: demo
  category: maintenance
  send_time: 2025-07-04 09:00
  subject: Painting works
  text: Painters are working in the B sector main corridor on the second floor this week. Mind the ladders.
  relevant: true
  soft: [SBb-F2-COR]
# ---------------------------------------------------------------- weather
- id: p-rain
  map: paper
  category: weather
  send_time: 2025-07-04 09:00
  subject: Heavy rain this afternoon
  text: Heavy rain is forecast for this afternoon. Outdoor paths will be slippery.
  relevant: true
  soft: [outdoor]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
- id: p-typhoon
  map: paper
  category: weather
  send_time: 2025-07-04 09:00
  subject: Typhoon warning
  text: A typhoon will reach the city on July 6. Everyone should stay indoors and not go outside on that day.
  relevant: true
  hard: [outdoor]
  window: [2025-07-06 00:00, 2025-07-06 23:59:59]
- id: d-heat
  map: demo
  category: weather
  send_time: 2025-07-04 09:00
  subject: Extreme heat warning
  text: An extreme heat warning is in effect today with temperatures above 38 degrees. Limit time outdoors.
  relevant: true
  soft: [outdoor]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
- id: d-snow
  map: demo
  category: weather
  send_time: 2025-12-10 07:00
  subject: Snowstorm
  text: Because of the snowstorm, do not go out onto the campus grounds today; the paths have not been cleared.
  relevant: true
  hard: [outdoor]
  window: [2025-12-10 00:00, 2025-12-10 23:59:59]
- id: d-air
  map: demo
  category: weather
  send_time: 2025-12-10 07:00
  subject: Poor air quality
  text: Air quality is poor today because of smog. Avoid spending time outside.
  relevant: true
  soft: [outdoor]
  window: [2025-12-10 00:00, 2025-12-10 23:59:59]
# ---------------------------------------------------------------- vertical transport
- id: p-named-elevator
  map: paper
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Elevator maintenance
  text: Elevator E1-P2 will be out of service for maintenance on July 7 from 9:00 to 17:00.
  relevant: true
  hard: [E1-P2]
  window: [2025-07-07 09:00, 2025-07-07 17:00]
- id: p-all-elevators
  map: paper
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Annual lift inspection
  text: All elevators in the building will be stopped on Saturday for the annual safety inspection.
  relevant: true
  hard: [elevators]
  window: [2025-07-05 00:00, 2025-07-05 23:59:59]
- id: p-power-lifts
  map: paper
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Power cut on Sunday
  text: The power will be cut on Sunday from 8:00 to 12:00 to connect a new transformer. The lifts will not operate during this time.
  relevant: true
  hard: [elevators]
  window: [2025-07-06 08:00, 2025-07-06 12:00]
- id: p-stairs-closed
  map: paper
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Staircase closed
  text: Staircase E1-ST-05 is closed today for repainting. Please use the other staircases.
  # relabelled (issue 22): the robot profile takes no stairs, so a stairs closure does not
  # restrict it (the later writers' convention)
  relevant: false
- id: d-named-elevator
  map: demo
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Elevator E2 out of order
  text: Elevator E2 is out of order until further notice. Elevator E1 works normally.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2025-07-04 09:00, open]
- id: d-unnamed-elevator
  map: demo
  category: vertical
  send_time: 2025-07-04 09:00
  subject: Lift outage
  text: The lift is out of service today because of a broken motor.
  relevant: true
  hard: [elevators]
  window: [2025-07-04 00:00, 2025-07-04 23:59:59]
# ---------------------------------------------------------------- not in this map
- id: p-canteen
  map: paper
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Canteen closed on Monday
  text: The canteen on the first floor of the student centre will be closed on Monday for deep cleaning.
  relevant: false
- id: p-dormitory-drill
  map: paper
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Fire drill in the dormitories
  text: A fire drill will take place in dormitory buildings 3 and 4 on July 8 at 20:00. All residents must evacuate to the sports field.
  relevant: false
- id: p-stadium
  map: paper
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Stadium closed
  text: The sports centre and swimming pool will be closed from July 7 to July 13 for renovation.
  relevant: false
- id: p-other-campus
  map: paper
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Lobby works at the Zhangjiang campus
  text: The lobby of the administration building at the Zhangjiang campus will be closed on July 9.
  relevant: false
- id: d-gym
  map: demo
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Gym closed
  text: The gym on the ground floor of the residence hall is closed this weekend.
  relevant: false
- id: d-library
  map: demo
  category: foreign
  send_time: 2025-07-04 09:00
  subject: Library hours
  text: The university library will close at 17:00 on July 4 for stocktaking.
  relevant: false
# ---------------------------------------------------------------- services that do not block passage
- id: p-wifi
  map: paper
  send_time: 2025-07-04 09:00
  subject: Wi-Fi maintenance
  text: The Wi-Fi network in the B sector and the lobby will be upgraded on July 7. Wireless access will be interrupted for several hours.
  # relabelled (issue 22): a networked robot needs the Wi-Fi, so the areas are soft
  category: network
  relevant: true
  soft: [E1b-F1, E1-F1-COR-01]
  window: [2025-07-07 00:00, 2025-07-07 23:59]
- id: p-printer
  map: paper
  category: service
  send_time: 2025-07-04 09:00
  subject: Printer out of order
  text: The printer in classroom 1B-101 is out of order. A technician will replace it next week.
  relevant: false
- id: p-payroll
  map: paper
  category: service
  send_time: 2025-07-04 09:00
  subject: Payroll system maintenance
  text: The payroll system will be unavailable on Saturday from 8:00 to 20:00 for maintenance.
  relevant: false
- id: p-email
  map: paper
  category: service
  send_time: 2025-07-04 09:00
  subject: Email migration
  text: Email accounts of the Mars Lab will be migrated to the new server tonight; email may be unavailable for two hours.
  relevant: false
- id: d-hot-water
  map: demo
  category: service
  send_time: 2025-07-04 09:00
  subject: Hot water suspended
  text: Hot water in the kitchen 1C-108 and the washrooms will be suspended on July 7 from 9:00 to 12:00 while the boiler is serviced.
  relevant: false
- id: d-network-server-room
  map: demo
  send_time: 2025-07-04 09:00
  subject: Network switch replacement
  text: The network switches in the server room 1B-190 will be replaced on Saturday. Internet access in the B sector will be down for about four hours.
  # relabelled (issue 22): a networked robot needs the network, so the B sector is soft
  category: network
  relevant: true
  soft: [SBb-F1, SBb-F2]
  window: [2025-07-05 00:00, 2025-07-05 23:59]
- id: d-phones
  map: demo
  category: service
  send_time: 2025-07-04 09:00
  subject: Telephone outage
  text: Office telephones on the second floor will not work on Monday morning because the telephone system is being upgraded.
  relevant: false
# ---------------------------------------------------------------- a place named, no disruption
- id: p-award
  map: paper
  category: negative
  send_time: 2025-07-04 09:00
  subject: Congratulations
  text: Congratulations to the Mars Lab for winning the best paper award at the robotics conference.
  relevant: false
- id: p-lost-found
  map: paper
  category: negative
  send_time: 2025-07-04 09:00
  subject: Lost and found
  text: A black umbrella was found in the VIP conference room 1B-109. Please collect it at the front desk in the lobby.
  relevant: false
- id: p-seminar-moved
  map: paper
  category: negative
  send_time: 2025-07-04 09:00
  subject: Group meeting moved
  text: The weekly group meeting of Soeren Schwertfeger's group moves to meeting room 1D-101 from next Monday at 10:00.
  relevant: false
- id: d-new-staff
  map: demo
  category: negative
  send_time: 2025-07-04 09:00
  subject: New colleague
  text: Please welcome Priya Raman, who joins us this week. Her office is 1C-101 in the C sector.
  relevant: false
- id: d-coffee
  map: demo
  category: negative
  send_time: 2025-07-04 09:00
  subject: New coffee machine
  text: A new coffee machine has been installed in the kitchen. Enjoy!
  relevant: false
- id: d-parcel
  map: demo
  category: negative
  send_time: 2025-07-04 09:00
  subject: Parcels
  text: Parcels are now delivered to the reception desk in the main hall instead of the offices.
  relevant: false
# ---------------------------------------------------------------- ends of events
- id: p-reopened-lab
  map: paper
  category: end
  send_time: 2025-07-05 12:00
  subject: Mars Lab reopened
  text: The Mars Lab has reopened; the repairs are complete and staff may return.
  before: [p-closed-until-notice]
  relevant: true
  lifted: [E1d-F1-13]
- id: p-drill-cancelled
  map: paper
  category: end
  send_time: 2025-07-05 12:00
  subject: Evacuation exercise cancelled
  text: The evacuation exercise in the D sector planned for July 9 has been cancelled.
  before: [p-evacuation-drill]
  relevant: true
  lifted: [E1d-F1]
- id: d-corridor-works-done
  map: demo
  category: end
  send_time: 2025-07-05 12:00
  subject: Works completed
  text: The partition wall works in the B sector main corridor on the first floor are completed and the corridor is open again.
  before: [d-construction-corridor]
  relevant: true
  lifted: [SBb-F1-COR]
- id: d-elevator-back
  map: demo
  category: end
  send_time: 2025-07-05 12:00
  subject: Elevator E2 back in service
  text: Elevator E2 has been repaired and is back in service.
  before: [d-named-elevator]
  relevant: true
  lifted: [SB-E2-F1, SB-E2-F2]
# ---------------------------------------------------------------- time windows
- id: p-weekday-window
  map: paper
  category: time
  send_time: 2025-07-04 09:00
  subject: Corridor closed on Wednesday
  text: The D sector main corridor will be closed on Wednesday between 14:00 and 16:00 for floor polishing.
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-09 14:00, 2025-07-09 16:00]
- id: p-until-date
  map: paper
  category: time
  send_time: 2025-07-04 09:00
  subject: Classroom closed
  text: Classroom 1B-107 stays closed until July 15 while the projector ceiling mount is rebuilt.
  relevant: true
  hard: [E1b-F1-11]
  window: [2025-07-04 09:00, 2025-07-15 23:59:59]
- id: d-from-time
  map: demo
  category: time
  send_time: 2025-07-04 09:00
  subject: Lobby closed this evening
  text: The main hall will be closed from 18:00 today for the installation of new lighting.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2025-07-04 18:00, 2025-07-04 23:59:59]
- id: d-duration
  map: demo
  category: time
  send_time: 2025-07-04 09:00
  subject: Storage room closed
  text: The storage room 2C-208 is closed for the next three days during an inventory check.
  relevant: true
  hard: [SBc-F2-08]
  window: [2025-07-04 09:00, 2025-07-07 09:00]
- id: d-weekday-range
  map: demo
  category: time
  send_time: 2025-07-04 09:00
  subject: Classroom closed next week
  text: Classroom 1A-108 will be closed from Monday to Wednesday next week for exams preparation.
  relevant: true
  hard: [SBa-F1-08]
  window: [2025-07-07 00:00, 2025-07-09 23:59:59]
