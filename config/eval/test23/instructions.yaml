# Blind test23 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Prof. Schwertfeger's office.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "把这个快递送到1B-112，谢谢", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "送到楼上D区的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: de, text: "Bitte die Unterlagen ins Mars Lab im Erdgeschoss bringen.", goal: [E1d-F1-13]}
- {map: paper, language: mixed, text: "帮我送个 package 到 robotics training lab，谢啦", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "deliver to room 1D203A pls", goal: [E1d-F2-08]}
- {map: paper, language: en, text: "Take the coffee to the cafeteria on the 3rd floor.", goal: []}
- {map: paper, language: zh, text: "送到 Fujing Xie 老师二楼的办公室", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Bring the poster tube to the VIP conference room downstairs.", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: paper, language: zh, text: "去一楼大厅等我", goal: [E1-F1-COR-01]}
- {map: paper, language: de, text: "Bring das bitte in Raum 1A-209.", goal: [E1c-F2-05]}
- {map: paper, language: mixed, text: "送到 Jiajie Zhang 的 office", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Deliver to the gym reception.", goal: []}
- {map: paper, language: zh, text: "送到1D-108", goal: [E1d-F1-06]}
- {map: paper, language: en, text: "drop it at classroom 1B-307", goal: []}
- {map: utm, language: zh, text: "把样品送到D区二楼1D-205", goal: [E1d-F2-13]}
- {map: utm, language: en, text: "Bring this to Tom Kneip's office on the ground floor.", goal: [E1b-F1-07]}
- {map: utm, language: de, text: "Bitte zum Besprechungsraum 1D-201.", goal: [E1d-F2-07]}
- {map: utm, language: mixed, text: "去2楼 lobby", goal: [E1-F2-COR-01]}
- {map: utm, language: en, text: "Deliver this to the dean's office.", goal: []}
- {map: utm, language: zh, text: "送到隔壁的1B-108", from: E1b-F1-06, goal: [E1b-F1-05]}
- {map: utm, language: zh, text: "送到地下停车场", goal: []}
- {map: utm, language: en, text: "pls take it to E1c F2 09", goal: [E1c-F2-09]}
- {map: utm, language: mixed, text: "送到 Mars Lab 楼下那间", from: E1d-F2-13, goal: [E1d-F1-13]}
- {map: utm, language: de, text: "Bring es ins Klassenzimmer 1B-205.", goal: [E1b-F2-10]}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte ins Computer-Vision-Labor bringen.", goal: [SBc-F1-06]}
- {map: demo, language: de, text: "Paket für Jonas Weber, Raum 1B-104", goal: [SBb-F1-04]}
- {map: demo, language: zh, text: "送到二楼的储藏室", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Deliver to the kitchen on the second floor.", goal: []}
- {map: demo, language: mixed, text: "送到 embedded systems lab 那边", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Please wait for me in the main hall.", goal: [SB-F1-LOBBY]}
- {map: demo, language: de, text: "Zum Büro von Tomas Herrera, bitte.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "把文件送到楼上的会议室", from: SBa-F1-COR, goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "Take it to the server room downstairs.", from: SBb-F2-COR, goal: [SBb-F1-UT]}
- {map: demo, language: mixed, text: "Deliver to 2C206 HRI lab 谢谢", goal: [SBc-F2-06]}
- {map: demo, language: en, text: "Bring the box to Prof. Müller.", goal: []}
- {map: demo, language: de, text: "Bitte zur Mensa.", goal: []}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "把这箱试剂送到E1d-F1-14湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: en, text: "Deliver to the meeting room.", goal: ["会议室"]}
- {map: cad, language: mixed, text: "送到 E2-F1-13 micro classroom", goal: ["E2-F1-13 微型教室"]}
- {map: cad, language: zh, text: "送去开水间", goal: ["开水间"]}
- {map: cad, language: en, text: "Bring it to the gym.", goal: []}
- {map: cad, language: zh, text: "送到E1d-F1-10办公室", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: de, text: "Bitte zum Hörsaal mit 363 Plätzen.", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到三楼的实验室", goal: []}
- {map: cad, language: mixed, text: "E1b F1 07 理论与计算研究室 pls", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: en, text: "Take this to the teaching lab E1c-F1-08.", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: zh, text: "送到E1d-F1-5干实验室", goal: ["E1d-F1-05 测试实验研究室（干）"]}
