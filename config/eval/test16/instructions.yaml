# Blind test16 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the ground floor.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "麻烦把这箱资料送到1D-103.A", goal: [E1d-F1-08]}
- {map: paper, language: de, text: "Bitte bring das Paket zu Sören Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: mixed, text: "送到二楼的 VIP conference room，谢谢", goal: [E1b-F2-12]}
- {map: paper, language: mixed, text: "这个送到楼上的 Mars Lab 哈", from: E1d-F1-13, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Take this to room 1A-101.", goal: [E1c-F1-01]}
- {map: paper, language: zh, text: "送到1C-201", goal: [E1a-F2-01]}
- {map: paper, language: en, text: "Deliver the extra chairs to one of the classrooms on the second floor of B sector.", goal: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]}
- {map: paper, language: de, text: "Bring bitte die Unterlagen ins Robotik-Trainingslabor.", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "pls bring to rom 1d-204", goal: [E1d-F2-04]}
- {map: paper, language: zh, text: "送到 Fujing Xie 老师办公室，二楼那间", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Deliver the lunch boxes to the cafeteria on the third floor.", goal: []}
- {map: paper, language: zh, text: "送到1B-111教室", goal: []}
- {map: paper, language: de, text: "Bitte zum Büro von Professor Müller bringen.", goal: []}
- {map: paper, language: mixed, text: "bring this to the 2F 大厅 lobby", goal: [E1-F2-COR-01]}
- {map: utm, language: en, text: "Bring a coffee to Jiajie Zhang, please.", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "送到D区一楼会议室", goal: [E1d-F1-07]}
- {map: utm, language: mixed, text: "送到楼下的 VIP conference room", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: utm, language: de, text: "Paket für das Mars Lab im Erdgeschoss", goal: [E1d-F1-13]}
- {map: utm, language: zh, text: "送到1D-103E", goal: [E1d-F1-12]}
- {map: utm, language: en, text: "Drop this at 1A206", goal: [E1c-F2-08]}
- {map: utm, language: zh, text: "送到学院咖啡厅", goal: []}
- {map: utm, language: en, text: "Please take the parcel to Tom Kneips office upstairs", from: E1b-F1-COR-01, goal: [E1b-F2-07]}
- {map: utm, language: de, text: "Zum Raum 1D-209 bitte", goal: []}
- {map: utm, language: mixed, text: "1D-208 那间 office，thanks", goal: [E1d-F2-06]}
- {map: demo, language: en, text: "Bring the parcel to Mei Chen's office on floor 2.", goal: [SBc-F2-07]}
- {map: demo, language: de, text: "Bitte zu Jonas Weber bringen.", goal: [SBb-F1-04]}
- {map: demo, language: zh, text: "送到机器人实验室", goal: [SBc-F1-02]}
- {map: demo, language: en, text: "Deliver the milk to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Die Festplatten bitte in den Serverraum im Erdgeschoss.", goal: [SBb-F1-UT]}
- {map: demo, language: mixed, text: "送到 HRI lab", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "把这个送到 Lena Hoffmann 的办公室", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: en, text: "Bring to 2A204", goal: [SBa-F2-04]}
- {map: demo, language: de, text: "Bring das bitte nach oben in den Besprechungsraum vom A-Bereich.", from: SBa-F1-COR, goal: [SBa-F2-03]}
- {map: demo, language: en, text: "Deliver to room 3C-301.", goal: []}
- {map: demo, language: zh, text: "送到王老师办公室", goal: []}
- {map: demo, language: mixed, text: "these boxes go to the storage room 储藏室 on 2F", goal: [SBc-F2-08]}
- {map: demo, language: zh, text: "送一箱卫生纸到二楼洗手间", goal: [SBa-F2-05, SBb-F2-05, SBc-F2-04]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Bring this to the meeting room.", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到E1d-F1-13湿实验室", goal: ["测试实验研究室（湿） E1d-F1-13"]}
- {map: cad, language: de, text: "Bitte zum Büro E1d-F1-09.", goal: ["办公室 E1d-F1-09"]}
- {map: cad, language: mixed, text: "送到 E2-F1-06 micro classroom", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: en, text: "Take it to teaching lab E1c-F1-08.", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: zh, text: "送到理论与计算研究室 E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到E1c-F1-02", goal: []}
- {map: cad, language: en, text: "Deliver to Prof. Schwertfeger's office.", goal: []}
- {map: cad, language: de, text: "Zum Raum E1b-F1-09, bitte.", goal: []}
- {map: cad, language: mixed, text: "E1d-F1-12 office 送个快递", goal: ["办公室 E1d-F1-12"]}
- {map: cad, language: en, text: "bring to E1dF1-05 dry lab", goal: ["E1d-F1-05 测试实验研究室（干）"]}
