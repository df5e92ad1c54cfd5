# Dev split: written without reading the rules; the rules are tuned on it.
# Third independent set (instructions2): written blind, from the map files only.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the second floor.", goal: [E1b-F2-07]}
- {map: paper, language: zh, text: "把这份文件送到Soeren老师办公室", from: E1d-F1-COR-01, goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: mixed, text: "麻烦送到 1B-110，谢谢", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Take the coffee to the VIP conference room upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "去楼下的Mars实验室送个包裹", from: E1d-F2-COR-01, goal: [E1d-F1-13]}
- {map: paper, language: en, text: "deliver to room 1a 106 pls", goal: [E1c-F1-08]}
- {map: paper, language: mixed, text: "把电池送到 robotics training lab", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Bring this towel to the swimming pool.", goal: []}
- {map: paper, language: zh, text: "送到1D-103B房间", goal: [E1d-F1-09]}
- {map: paper, language: mixed, text: "送到 Fujing Xie 一楼的办公室", goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "把快递送到张三教授办公室", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "把投影仪送到D区二楼会议室", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Jiajie Zhang's office, please.", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "送到1A-209", goal: [E1c-F2-05]}
- {map: utm, language: en, text: "Take these handouts to classroom 1B 207.", goal: [E1b-F2-11]}
- {map: utm, language: zh, text: "送去三楼的打印室", goal: []}
- {map: utm, language: mixed, text: "去二楼 lobby 等我", from: E1c-F1-COR-01, goal: [E1-F2-COR-01]}
- {map: utm, language: en, text: "Bring the package to Tom Kniep", goal: [E1b-F1-07, E1b-F2-07]}
- {map: utm, language: zh, text: "把话筒送到一楼1C-101报告厅", goal: [E1a-F1-01]}
- {map: utm, language: en, text: "Deliver the plant to the balcony on this floor.", from: E1b-F2-COR-01, goal: [E1b-F2-BAL]}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte bring das Paket zu Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: en, text: "Take this to Lena Hoffmann's office upstairs.", from: SBa-F1-COR, goal: [SBb-F2-06]}
- {map: demo, language: zh, text: "送到Mei Chen老师那里", goal: [SBb-F1-02, SBc-F2-07]}
- {map: demo, language: en, text: "Bring the milk to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Zum Buero von Tomas Herrera, bitte.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "把网线送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: en, text: "Take this to room 2b-203", goal: [SBb-F2-03]}
- {map: demo, language: zh, text: "送到健身房", goal: []}
- {map: demo, language: de, text: "Bitte zum Besprechungsraum im Erdgeschoss, A-Sektor.", goal: [SBa-F1-03]}
- {map: demo, language: mixed, text: "送到 main hall 就行", goal: [SB-F1-LOBBY]}
- {map: demo, language: en, text: "Bring it to Akiko Sato downstairs.", from: SBb-F2-COR, goal: [SBa-F1-04]}
- {map: demo, language: en, text: "Deliver to room 3C-301.", goal: []}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个水壶送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到湿实验室E1d-F1-14", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: zh, text: "把矿泉水送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: mixed, text: "送到 E2-F1-16 微型教室，for the exam", goal: [E2-F1-16 微型教室]}
- {map: cad, language: zh, text: "送到干实验室 E1d-F1-05", goal: [E1d-F1-05 测试实验研究室（干）]}
- {map: cad, language: en, text: "Please take this to the meeting room.", goal: [会议室]}
- {map: cad, language: zh, text: "把样品送到E1b-F1-07理论与计算研究室", goal: [E1b-F1-07 理论与计算研究室]}
- {map: cad, language: zh, text: "毛巾送到淋浴间", goal: [淋浴]}
- {map: cad, language: zh, text: "送到E1d-F1-09办公室", goal: [办公室 E1d-F1-09]}
- {map: cad, language: en, text: "Bring this to the cafeteria.", goal: []}
- {map: cad, language: zh, text: "送去E2-F1-04微型教室", goal: [E2-F1-05 E2-F1-04 微型教室 微型教室]}
