# Blind test25 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这份文件送到1D-101会议室，谢谢", goal: [E1d-F1-07]}
- {map: paper, language: de, text: "Bitte bring die Unterlagen zu Sören Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: mixed, text: "送去 Mars Lab，一楼那个", goal: [E1d-F1-13]}
- {map: paper, language: en, text: "Deliver the lunch boxes to the cafeteria.", goal: []}
- {map: paper, language: zh, text: "送到楼上的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07, E1b-F2-12]}
- {map: paper, language: en, text: "take the coffee to room 1b209 pls", goal: [E1b-F2-12]}
- {map: paper, language: mixed, text: "帮我送到 Xie Fujing 老师的 office", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: de, text: "Bitte zum Robotik-Trainingslabor im Erdgeschoss.", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Go to the VIP conference room on the second floor.", goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "送到1C-101", goal: [E1a-F1-01]}
- {map: paper, language: en, text: "Bring the keys to the gym.", goal: []}
- {map: paper, language: mixed, text: "放到 1D-103.C 就行, thx", goal: [E1d-F1-10]}
- {map: paper, language: zh, text: "送到二楼大厅", goal: [E1-F2-COR-01]}
- {map: paper, language: de, text: "Paket für Raum 1A-111, bitte.", goal: [E1c-F1-06]}
- {map: paper, language: zh, text: "把快递送到王老师办公室", goal: []}
- {map: utm, language: en, text: "Drop this at classroom 1B-205.", goal: [E1b-F2-10]}
- {map: utm, language: zh, text: "送到B区一楼随便哪个教室都行", goal: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]}
- {map: utm, language: de, text: "Bitte zu Raum 1C201.", goal: [E1a-F2-01]}
- {map: utm, language: mixed, text: "pls send to Mars lab 二楼", goal: [E1d-F2-13]}
- {map: utm, language: en, text: "Deliver to the printer room on the third floor.", goal: []}
- {map: utm, language: zh, text: "送到1A106实训室", goal: [E1c-F1-08]}
- {map: utm, language: en, text: "Bring it downstairs to the meeting room.", from: E1d-F2-COR-01, goal: [E1d-F1-07, E1b-F1-12]}
- {map: utm, language: zh, text: "送到食堂二楼", goal: []}
- {map: utm, language: de, text: "Bitte zu Tom Kneips Büro im Erdgeschoss.", goal: [E1b-F1-07]}
- {map: utm, language: mixed, text: "Send to 1D 204 谢谢", goal: [E1d-F2-04]}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到机器人实验室", goal: [SBc-F1-02]}
- {map: demo, language: de, text: "Bitte in die Küche im Erdgeschoss.", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "送到 2B-207 embedded lab", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Take the box to the server room upstairs.", from: SBb-F1-COR, goal: [SBb-F2-UT]}
- {map: demo, language: zh, text: "送到二楼的会议室", goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "deliver to Thomas Herrera", goal: [SBc-F1-03]}
- {map: demo, language: de, text: "Zur Bibliothek, bitte.", goal: []}
- {map: demo, language: zh, text: "送到陈美老师办公室", goal: [SBb-F1-02, SBc-F2-07]}
- {map: demo, language: en, text: "Deliver to room 3C-301.", goal: []}
- {map: demo, language: mixed, text: "放到 lobby 就好", goal: [SB-F1-LOBBY]}
- {map: demo, language: en, text: "Bring it to the computer-vision lab.", goal: [SBc-F1-06]}
- {map: demo, language: de, text: "Zum Büro von Akiko Sato im Obergeschoss.", goal: [SBb-F2-09]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to micro classroom E2-F1-16.", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到E1d-F1-10办公室", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: mixed, text: "把样品送到 wet lab E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: en, text: "Bring the tea to the meeting room.", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到二楼的会议室", goal: []}
- {map: cad, language: de, text: "Bitte zum Trockenlabor E1d-F1-03.", goal: ["E1d-F1-03 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到开水间", goal: ["开水间"]}
- {map: cad, language: en, text: "Drop this at E1b-F1-12.", goal: ["E1b-F1-12"]}
- {map: cad, language: mixed, text: "送到 E2 entrance hall 门厅", goal: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]}
- {map: cad, language: en, text: "Deliver to the cafeteria on the ground floor.", goal: []}
- {map: cad, language: zh, text: "送到E1c-F1-08教学实验室", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: mixed, text: "送到 E1b-F1-09 room please", goal: []}
