# Blind test14 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the second floor.", goal: [E1b-F2-07]}
- {map: paper, language: zh, text: "把这份文件送到1D-103.A", goal: [E1d-F1-08]}
- {map: paper, language: mixed, text: "帮我把这张 poster 送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Take these chairs to the VIP conference room.", goal: [E1b-F1-12, E1b-F2-12]}
- {map: paper, language: zh, text: "送到二楼大厅", goal: [E1-F2-COR-01]}
- {map: paper, language: en, text: "Deliver to Fujing Xei in room 1b106", goal: [E1b-F1-04]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket zu Herrn Schwertfeger ins Obergeschoss.", goal: [E1d-F2-08]}
- {map: paper, language: en, text: "Take this to the swimming pool.", goal: []}
- {map: paper, language: zh, text: "把这个送到院长办公室", goal: []}
- {map: paper, language: mixed, text: "把样品送到 robotics training lab (1A-106)", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Bring the projector to classroom 1B-205, please.", goal: [E1b-F2-10]}
- {map: paper, language: zh, text: "请把快递送到楼下的会议室", from: E1d-F2-COR-01, goal: [E1d-F1-07, E1b-F1-12]}
- {map: utm, language: en, text: "Can you take this to Jiajie Zhang?", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "送到1B-212", goal: [E1b-F2-07]}
- {map: utm, language: en, text: "bring it to room 1D205 pls", goal: [E1d-F2-13]}
- {map: utm, language: mixed, text: "送到一楼 lobby 就行", goal: [E1-F1-COR-01]}
- {map: utm, language: zh, text: "请送到1A-209教室", goal: [E1c-F2-05]}
- {map: utm, language: en, text: "Take this to the print room on floor 2.", goal: []}
- {map: utm, language: zh, text: "送到楼下的1D-104", from: E1d-F2-COR-01, goal: [E1d-F1-04]}
- {map: utm, language: en, text: "Deliver to the classroom upstairs, 1B-203.", from: E1b-F1-COR-01, goal: [E1b-F2-09]}
- {map: utm, language: de, text: "Bitte zum Büro von Prof. Kneip im Erdgeschoss.", goal: [E1b-F1-07]}
- {map: utm, language: zh, text: "送到Schwertfeger老师办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: utm, language: en, text: "Bring this box to room 1D-310.", goal: []}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann upstairs.", from: SBa-F1-COR, goal: [SBb-F2-06]}
- {map: demo, language: de, text: "Bitte bringen Sie das zu Frau Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: en, text: "Take the toner to the server room on the ground floor.", goal: [SBb-F1-UT]}
- {map: demo, language: zh, text: "送到厨房", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "帮我送到 computer vision lab", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "Bring these paper towels to the nearest washroom.", from: SBc-F2-COR, goal: [SBc-F2-04]}
- {map: demo, language: de, text: "Bring das bitte in den Lagerraum oben.", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "deliver to 2C-206", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "送到楼下Akiko Sato的办公室", from: SBb-F2-COR, goal: [SBa-F1-04]}
- {map: demo, language: en, text: "Take it to the Dean's office.", goal: []}
- {map: demo, language: de, text: "Bitte in die Bibliothek bringen.", goal: []}
- {map: demo, language: mixed, text: "送到 main hall", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "请送到二楼Marco Bianchi那里", goal: [SBc-F2-01]}
- {map: demo, language: en, text: "Deliver to Tomas Herera", goal: [SBc-F1-03]}
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到最近的开水间", from: E1b-F1-10, goal: ["-7"]}
- {map: cad, language: zh, text: "送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: zh, text: "送到E1d-F1-13", goal: [测试实验研究室（湿） E1d-F1-13]}
- {map: cad, language: mixed, text: "送到 wet lab E1d-F1-14", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: en, text: "Take this to the dry test lab E1d-F1-04.", goal: [E1d-F1-04 测试实验研究室（干）]}
- {map: cad, language: zh, text: "送到微型教室E2-F1-13", goal: [E2-F1-13 微型教室]}
- {map: cad, language: zh, text: "送到院长办公室", goal: []}
- {map: cad, language: en, text: "Bring this to the 3D printing room.", goal: []}
- {map: cad, language: zh, text: "送到E1d-F1-09办公室", goal: [办公室 E1d-F1-09]}
- {map: cad, language: mixed, text: "送到 E1c-F1-8 teaching lab", goal: [E1c-F1-08 教学实验室]}
- {map: cad, language: zh, text: "送到淋浴间", goal: [淋浴]}
- {map: cad, language: zh, text: "送到E2-F1-06", goal: [E2-F1-07 E2-F1-06 微型教室]}
