# Blind test21 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please take these forms to Tom Kneip's office.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这箱零件送到Mars Lab", goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: zh, text: "送到楼上D区的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: de, text: "Bitte das Paket in Raum 1B-109 abgeben.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我送到 1D 203A，Soeren 的 office", goal: [E1d-F2-08]}
- {map: paper, language: en, text: "Deliver this to the cafeteria on the third floor.", goal: []}
- {map: paper, language: zh, text: "去一楼大厅等我", goal: [E1-F1-COR-01]}
- {map: paper, language: en, text: "bring the toolbox to the robotics trainig lab pls", goal: [E1c-F1-08]}
- {map: paper, language: de, text: "Bring das bitte zur Dusche im B-Sektor, Erdgeschoss.", goal: [E1b-F1-SHOWER]}
- {map: paper, language: zh, text: "送到1A-205教室", goal: [E1c-F2-03]}
- {map: paper, language: en, text: "Go to the gym and wait there.", goal: []}
- {map: paper, language: mixed, text: "qing song dao Jiajie Zhang laoshi de bangongshi, thx", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Take this downstairs to the VIP conference room.", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: paper, language: zh, text: "送到1B-301", goal: []}
- {map: paper, language: de, text: "Zum Besprechungsraum 1D-201, bitte.", goal: [E1d-F2-07]}
- {map: demo, language: en, text: "Bring the coffee to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "把这个送到二楼的服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: de, text: "Bitte zur Küche im Erdgeschoss bringen.", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "送去 computer vision lab 谢谢", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "Deliver to room 2C-209.", goal: []}
- {map: demo, language: zh, text: "送到Mei Chen老师二楼的办公室", goal: [SBc-F2-07]}
- {map: demo, language: en, text: "Take it to the HRI lab", goal: [SBc-F2-06]}
- {map: demo, language: de, text: "Bitte an Tomas Herrera liefern", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到楼上的教室", from: SBa-F1-COR, goal: [SBa-F2-08]}
- {map: demo, language: en, text: "Please bring this to the library.", goal: []}
- {map: demo, language: mixed, text: "1B-103 meeting room, pls 送过去", goal: [SBb-F1-03]}
- {map: demo, language: zh, text: "送到Priya Raman的办公室", goal: [SBc-F1-01]}
- {map: demo, language: en, text: "Drop this at any washroom on the second floor.", goal: [SBa-F2-05, SBb-F2-05, SBc-F2-04]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to teaching lab E1c-F1-08.", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: zh, text: "把样品送到E1d-F1-14湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: mixed, text: "送到 E2-F1-16 micro classroom", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: de, text: "Bitte zum Konferenzraum (会议室).", goal: ["会议室"]}
- {map: cad, language: en, text: "Deliver to the gym reception.", goal: []}
- {map: cad, language: zh, text: "送去二楼的办公室E1d-F2-08", goal: []}
- {map: cad, language: en, text: "Bring it to the dry test lab E1d-F1-06", goal: ["E1d-F1-06 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到E1dF1-11办公室", goal: ["E1d-F1-11 办公室"]}
- {map: cad, language: de, text: "Zum Raum E1b-F1-12 bitte.", goal: ["E1b-F1-12"]}
- {map: cad, language: mixed, text: "song dao kaishuijian, hot water refill", goal: ["开水间"]}
- {map: cad, language: en, text: "Deliver to the parking garage.", goal: []}
- {map: utm, language: en, text: "Please deliver to Fujing Xie's office on the second floor.", goal: [E1b-F2-04]}
- {map: utm, language: zh, text: "送到1D-105", goal: [E1d-F1-13]}
- {map: utm, language: de, text: "Bitte zum Hörsaal 1C-101.", goal: [E1a-F1-01]}
- {map: utm, language: mixed, text: "送到 1A-209 classroom", goal: [E1c-F2-05]}
- {map: utm, language: en, text: "Take it to the swimming pool", goal: []}
- {map: utm, language: zh, text: "送到楼下的机器人实训室", from: E1c-F2-COR-01, goal: [E1c-F1-08]}
- {map: utm, language: en, text: "Bring it to room 1D-203 C", goal: [E1d-F2-10]}
- {map: utm, language: de, text: "Liefere das an das Büro von Herrn Schwertfeger im Erdgeschoss.", goal: [E1d-F1-08]}
- {map: utm, language: zh, text: "送到五楼会议室", goal: []}
- {map: utm, language: mixed, text: "pls take 这个 to the D sector main corridor 一楼", goal: [E1d-F1-COR-01]}
