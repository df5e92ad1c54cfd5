# The project's own evaluation set for the PassageCostEvaluator's goal grounding.
# Written before tuning; the paper's instructions are not in it.
# Each instruction: map (a key of `maps`), text, from (the robot's area, optional) and
# goal: the areas that are a correct answer (any one of them).
maps:
  paper: ../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  demo: ../../maps/demo_building.osm
instructions:
# occupants
- {map: paper, text: "Please take this parcel to Fujing Xie's office on the first floor.", goal: [E1b-F1-04]}
- {map: paper, text: "Bring the charger to Tom Kneip, he is upstairs.", from: E1-F1-COR-01, goal: [E1b-F2-07]}
- {map: paper, text: "Deliver these papers to Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: paper, text: "Go to Soeren Schwertfeger's office on the second floor.", goal: [E1d-F2-08]}
- {map: paper, text: "Could you drop the box at the Mars Lab downstairs?", from: E1-F2-COR-01, goal: [E1d-F1-13]}
- {map: demo, text: "Take the keys to Mei Chen on the second floor.", goal: [SBc-F2-07]}
- {map: demo, text: "Bring this letter to Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, text: "Please carry the monitor to Noah Fischer's office.", goal: [SBc-F1-07]}
- {map: demo, text: "Deliver the coffee to Tomás Herrera.", goal: [SBc-F1-03]}
- {map: demo, text: "Deliver the coffee to Tomas Herrera.", goal: [SBc-F1-03]}
- {map: demo, text: "Go to Ivan Petrov.", goal: [SBa-F2-07]}
- {map: demo, text: "Bring the documents to Lena Hoffmann on the first floor.", goal: [SBa-F1-01]}
- {map: demo, text: "Bring the documents to Lena Hoffmann upstairs.", from: SB-F1-LOBBY, goal: [SBb-F2-06]}
- {map: demo, text: "Visit Akiko Sato's office on the second floor.", goal: [SBb-F2-09]}
# room numbers in any spelling
- {map: paper, text: "Go to room 1B-109.", goal: [E1b-F1-12]}
- {map: paper, text: "go to 1b109 please", goal: [E1b-F1-12]}
- {map: paper, text: "Take the chairs to room 1D 101.", goal: [E1d-F1-07]}
- {map: paper, text: "Bring the projector to 1B-205.", goal: [E1b-F2-10]}
- {map: demo, text: "Take this to room 2C-206.", goal: [SBc-F2-06]}
- {map: demo, text: "Go to 1a103.", goal: [SBa-F1-03]}
- {map: demo, text: "Drive to room 2 B 207.", goal: [SBb-F2-07]}
- {map: demo, text: "Please go to room 1C-106 and wait there.", goal: [SBc-F1-06]}
# usages and names
- {map: paper, text: "Bring the tools to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, text: "Go to the VIP conference room on the second floor.", goal: [E1b-F2-12]}
- {map: paper, text: "Go to the meeting room in the D sector.", from: E1-F1-COR-01, goal: [E1d-F1-07]}
- {map: paper, text: "Take the water bottles to the meeting room in the D sector on the second floor.", goal: [E1d-F2-07]}
- {map: demo, text: "Take the laptop to the computer vision lab.", goal: [SBc-F1-06]}
- {map: demo, text: "Bring the robot arm to the human-robot interaction lab.", goal: [SBc-F2-06]}
- {map: demo, text: "Go to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, text: "Put the boxes in the storage room.", goal: [SBc-F2-08]}
- {map: demo, text: "Go to the meeting room in the B sector on the first floor.", goal: [SBb-F1-03]}
- {map: demo, text: "Go to the meeting room in the A sector upstairs.", from: SBa-F1-COR, goal: [SBa-F2-03]}
- {map: demo, text: "Deliver the spare disks to the server room on the second floor.", goal: [SBb-F2-UT]}
- {map: demo, text: "Bring the cables to the networking lab.", goal: [SBc-F2-02]}
- {map: demo, text: "Go to the embedded systems lab.", goal: [SBb-F2-07]}
# the lobby, waiting, same room elsewhere
- {map: paper, text: "Wait for me in the lobby.", from: E1b-F1-04, goal: [E1-F1-COR-01]}
- {map: paper, text: "Wait for me in the lobby on the second floor.", goal: [E1-F2-COR-01]}
- {map: demo, text: "Wait for me in the lobby.", from: SBc-F2-03, goal: [SB-F1-LOBBY]}
- {map: demo, text: "Meet me in the main hall.", goal: [SB-F1-LOBBY]}
- {map: paper, text: "Bring these tools back to the same room but on the second floor.", from: E1b-F1-07, goal: [E1b-F2-07]}
- {map: demo, text: "Take this to the same room on the second floor.", from: SBa-F1-03, goal: [SBa-F2-03]}
- {map: demo, text: "Go to the same room upstairs.", from: SBc-F1-01, goal: [SBc-F2-01]}
- {map: paper, text: "Go to the same room downstairs.", from: E1d-F2-13, goal: [E1d-F1-13]}
- {map: demo, text: "Bring it to the classroom upstairs.", from: SBa-F1-08, goal: [SBa-F2-08]}
