# Blind test20 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the second floor.", goal: [E1b-F2-07]}
- {map: paper, language: zh, text: "把这个快递送到1D-103.A", goal: [E1d-F1-08]}
- {map: paper, language: en, text: "Take these documents to Soren Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "送到Mars Lab去", goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: de, text: "Bitte bring das Paket in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把咖啡送到 room 1B 106, thx", goal: [E1b-F1-04]}
- {map: paper, language: en, text: "Deliver this box to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到楼上的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: en, text: "Bring this to the cafeteria, please.", goal: []}
- {map: paper, language: zh, text: "麻烦送到1C-101", goal: [E1a-F1-01]}
- {map: paper, language: de, text: "Bring bitte die Unterlagen zu Frau Fujing Xie ins Büro 1B-206.", goal: [E1b-F2-04]}
- {map: paper, language: mixed, text: "送到 Jiajie Zhang 的 office", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Please deliver to room 1B-115.", goal: []}
- {map: paper, language: zh, text: "送到二楼大厅", goal: [E1-F2-COR-01]}
- {map: paper, language: en, text: "Drop the box in any classroom on the ground floor of the B sector.", goal: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]}
- {map: paper, language: mixed, text: "把 poster 送到 E1 三楼 lobby", goal: []}
- {map: utm, language: en, text: "Send the toolbox to room 1A106.", goal: [E1c-F1-08]}
- {map: utm, language: zh, text: "把这份文件送到高老师办公室", goal: []}
- {map: utm, language: de, text: "Liefere das bitte an Tom Kneip.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: utm, language: mixed, text: "送到 1D-201 meeting room, 开会要用", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Bring it to the lobby downstairs.", from: E1-F2-COR-01, goal: [E1-F1-COR-01]}
- {map: utm, language: zh, text: "请把样品送到二楼的Mars实验室 1D205", goal: [E1d-F2-13]}
- {map: utm, language: en, text: "Deliver to the printer room on 2F.", goal: []}
- {map: utm, language: de, text: "Zum Besprechungsraum 1D-101, bitte.", goal: [E1d-F1-07]}
- {map: utm, language: zh, text: "送到Fujing Xie老师那里", goal: [E1b-F1-04, E1b-F2-04]}
- {map: demo, language: en, text: "Bring the parcel to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到计算机视觉实验室", goal: [SBc-F1-06]}
- {map: demo, language: de, text: "Bitte zum Büro von Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: mixed, text: "送到二楼的 embedded systems lab", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Deliver the milk to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: zh, text: "送到楼下的教室", from: SBa-F2-COR, goal: [SBa-F1-08]}
- {map: demo, language: en, text: "Take this to the main hall.", goal: [SB-F1-LOBBY]}
- {map: demo, language: de, text: "Bring das zu Tomas Herrera", goal: [SBc-F1-03]}
- {map: demo, language: en, text: "Bring two coffees to the gym.", goal: []}
- {map: demo, language: zh, text: "送到2C206", goal: [SBc-F2-06]}
- {map: demo, language: mixed, text: "给 Mei Chen 送个快递, 她在二楼的 office", goal: [SBc-F2-07]}
- {map: demo, language: en, text: "Deliver to Professor Wang's office.", goal: []}
- {map: demo, language: de, text: "Bring die Kabel ins Netzwerklabor.", goal: [SBc-F2-02]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to micro-classroom E2-F1-16.", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送桶装水到kaishuijian", goal: ["开水间"]}
- {map: cad, language: en, text: "Bring this to E2-F1-04.", goal: ["E2-F1-05 E2-F1-04 微型教室 微型教室"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-13 wet lab", goal: ["测试实验研究室（湿） E1d-F1-13"]}
- {map: cad, language: de, text: "Bitte ins Besprechungszimmer (会议室).", goal: ["会议室"]}
- {map: cad, language: en, text: "Take this to the second floor lounge.", goal: []}
- {map: cad, language: zh, text: "送到E1c-F1-05教学实验室", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: en, text: "Drop it in the theory and computation lab E1b-F1-08.", goal: ["E1b-F1-08 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到健身房", goal: []}
- {map: cad, language: mixed, text: "送到 E1d F1 10 office", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: de, text: "Bring das Paket in die Mensa.", goal: []}
