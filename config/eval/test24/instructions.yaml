# Blind test24 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Soeren Schwertfeger's office.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "把这箱打印纸送到1B-104", goal: [E1b-F1-03]}
- {map: paper, language: de, text: "Bitte bring die Unterlagen in den VIP-Konferenzraum im oberen Stockwerk.", goal: [E1b-F2-12]}
- {map: paper, language: mixed, text: "送到 Mars Lab，一楼那个", goal: [E1d-F1-13]}
- {map: paper, language: en, text: "Deliver these batteries to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到楼上的D区会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: en, text: "take this to room 1D103A pls", goal: [E1d-F1-08]}
- {map: paper, language: de, text: "Bring das Paket bitte zur Cafeteria im Erdgeschoss.", goal: []}
- {map: paper, language: mixed, text: "麻烦送到 Xie Fujing 老师的 office", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: en, text: "Drop these handouts in a classroom on the second floor.", goal: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]}
- {map: paper, language: zh, text: "送到 1A-111 房间", goal: [E1c-F1-06]}
- {map: paper, language: en, text: "Bring the coffee to the gym, please.", goal: []}
- {map: paper, language: zh, text: "送到二楼大厅", goal: [E1-F2-COR-01]}
- {map: paper, language: de, text: "Bitte zum Büro von Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: paper, language: mixed, text: "送到四楼的 server room", goal: []}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bitte das Paket in den Serverraum im Erdgeschoss bringen.", goal: [SBb-F1-UT]}
- {map: demo, language: mixed, text: "送到楼上 A 区的 meeting room", from: SBa-F1-COR, goal: [SBa-F2-03]}
- {map: demo, language: en, text: "deliver to rm 2C206", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "把牛奶送到厨房", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Take it to the embedded systems lab.", goal: [SBb-F2-07]}
- {map: demo, language: de, text: "Zum Büro von Herrn Okafor, bitte.", goal: [SBb-F1-01, SBc-F2-05]}
- {map: demo, language: zh, text: "送到三楼的会议室", goal: []}
- {map: demo, language: en, text: "Drop this at the main hall.", goal: [SB-F1-LOBBY]}
- {map: demo, language: mixed, text: "帮忙送到 Tomas Herrera 的 office", goal: [SBc-F1-03]}
- {map: demo, language: en, text: "Deliver the books to the library on the ground floor.", goal: []}
- {map: demo, language: zh, text: "送到二楼储藏室", goal: [SBc-F2-08]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Bring this kettle to the boiling water room.", goal: ["开水间"]}
- {map: cad, language: zh, text: "送到 E1d-F1-05 干实验室", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: mixed, text: "deliver to 微型教室 E2-F1-16", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: en, text: "Deliver to the gym reception.", goal: []}
- {map: cad, language: de, text: "Bitte zum Besprechungsraum bringen.", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到 E2-F1-06 教室", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: en, text: "to room E1b F1 11", goal: ["E1b-F1-11"]}
- {map: cad, language: zh, text: "送去二楼的办公室", goal: []}
- {map: cad, language: mixed, text: "放到 shower 淋浴间那边就行", goal: ["淋浴"]}
- {map: cad, language: en, text: "Take the samples to wet lab E1d-F1-14.", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "送到E1d-F1-12办公室", goal: ["办公室 E1d-F1-12"]}
- {map: utm, language: en, text: "Bring it to room 1D-304.", goal: []}
- {map: utm, language: zh, text: "送到C区一楼主走廊", goal: [E1c-F1-COR-01]}
- {map: utm, language: de, text: "Bitte zum Büro von Tom Kneip im Erdgeschoss.", goal: [E1b-F1-07]}
- {map: utm, language: mixed, text: "送到楼下的 VIP conference room", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: utm, language: zh, text: "送到学生食堂", goal: []}
- {map: utm, language: en, text: "Deliver to room 1C-201.", goal: [E1a-F2-01]}
- {map: utm, language: zh, text: "送到 1A208", goal: [E1c-F2-09]}
- {map: utm, language: de, text: "Bring es bitte ins Labor von Professor Müller.", goal: []}
- {map: utm, language: en, text: "Leave it at the Mars lab upstairs.", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: utm, language: mixed, text: "帮我送到 Jiajie Zhang 的 office 1B110", goal: [E1b-F1-06]}
