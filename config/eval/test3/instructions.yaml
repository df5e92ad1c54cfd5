# Blind test3 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# --- paper ---
- {map: paper, language: en, text: "Please bring this box to Tom Kneip's office.", from: E1-F1-COR-01, goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: mixed, text: "把这份文件送到 Soren Schwertfeger 一楼的办公室", from: E1c-F1-COR-01, goal: [E1d-F1-08]}
- {map: paper, language: mixed, text: "麻烦送到 1d-103e，谢谢", goal: [E1d-F1-12]}
- {map: paper, language: en, text: "Take the parcel up to the VIP conference room one floor up.", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "请把这个送到楼上的Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: zh, text: "送去机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Deliver this to room 1A-209 please", goal: [E1c-F2-05]}
- {map: paper, language: zh, text: "送到游泳馆", goal: []}
- {map: paper, language: mixed, text: "帮我把这个给 Fujing Xie，她在二楼", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Bring the coffee to the meeting room in the D sector on the ground floor.", goal: [E1d-F1-07]}
- {map: paper, language: zh, text: "把样品送到1D206", goal: [E1d-F2-05]}
- {map: paper, language: en, text: "Drop this off at the cafeteria.", goal: []}
# --- utm ---
- {map: utm, language: mixed, text: "送到 Zhang Jiajie 老师那里", goal: [E1b-F1-06]}
- {map: utm, language: en, text: "Take this to classroom 1B-107.", goal: [E1b-F1-11]}
- {map: utm, language: mixed, text: "送到一楼 lobby 前台", goal: [E1-F1-COR-01]}
- {map: utm, language: zh, text: "送到二楼1A-206", goal: [E1c-F2-08]}
- {map: utm, language: en, text: "Bring the toolbox to room 1B-115.", goal: []}
- {map: utm, language: zh, text: "把这个拿到1C-201", goal: [E1a-F2-01]}
- {map: utm, language: en, text: "Please deliver to the Mars lab.", from: E1d-F2-COR-01, goal: [E1d-F2-13, E1d-F1-13]}
- {map: utm, language: mixed, text: "送到 Tom Kneip 的 office，楼下那间", from: E1b-F2-COR-01, goal: [E1b-F1-07]}
- {map: utm, language: zh, text: "送到1D-203.A", goal: [E1d-F2-08]}
- {map: utm, language: en, text: "Take it to the rooftop garden.", goal: []}
# --- demo ---
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte bring das zu Herrn Weber.", goal: [SBb-F1-04]}
- {map: demo, language: de, text: "Bitte zu Tomas Herrera bringen, danke", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到机器人实验室", goal: [SBc-F1-02]}
- {map: demo, language: en, text: "Deliver to the networking lab", goal: [SBc-F2-02]}
- {map: demo, language: mixed, text: "把这个给 Ravi Menon，他在楼上", from: SBa-F1-COR, goal: [SBb-F2-08]}
- {map: demo, language: zh, text: "送到二楼的储藏室", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "the nearest washroom please", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: de, text: "Paket fuer Frau Novak, Buero 2A-201", goal: [SBa-F2-01]}
- {map: demo, language: en, text: "Take this to room 2B-210.", goal: []}
- {map: demo, language: zh, text: "送到会议室", from: SBb-F1-COR, goal: [SBb-F1-03, SBa-F1-03, SBa-F2-03, SBb-F2-03]}
- {map: demo, language: mixed, text: "送到 Akiko Sato 楼下的办公室", from: SBb-F2-COR, goal: [SBa-F1-04]}
- {map: demo, language: en, text: "Bring these to the human robot interaction lab", goal: [SBc-F2-06]}
- {map: demo, language: de, text: "Bring das bitte in die Bibliothek.", goal: []}
- {map: demo, language: en, text: "Take it to the server room on the ground floor.", goal: [SBb-F1-UT]}
# --- cad ---
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到E2电梯厅那边的开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-14 wet lab 湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "把试剂送到E1d-F1-05干实验室", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到会议室", goal: ["会议室"]}
- {map: cad, language: en, text: "Bring this to micro classroom E2-F1-16", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到E2-F1-06微型教室", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: zh, text: "送到淋浴间", goal: ["淋浴"]}
- {map: cad, language: en, text: "Take it to the library.", goal: []}
- {map: cad, language: zh, text: "送到女卫生间", goal: ["女卫生间", "男卫生间 女卫生间", "微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏"]}
- {map: cad, language: en, text: "Deliver to room E1b-F1-12", goal: ["E1b-F1-12"]}
- {map: cad, language: zh, text: "送到理论与计算研究室E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到E1c-F1-1教学实验室", goal: ["E1c-F1-01 教学实验室"]}
- {map: cad, language: zh, text: "送到门卫室", goal: []}
