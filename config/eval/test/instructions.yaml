# Blind test split: written without reading the rules. Do not tune on it.
# goal lists every acceptable goal area (name, or way id where the name is repeated);
# goal: [] means nothing in the map matches and the robot should refuse.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please take this parcel to Prof. Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "把这个送到 1D-105", goal: [E1d-F1-13]}
- {map: paper, language: mixed, text: "送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Bring the documents to room 1b 106 please", goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "送到 VIP 会议室", goal: [E1b-F1-12, E1b-F2-12]}
- {map: paper, language: en, text: "Deliver this to Tom Kniep on the ground floor", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "送去机器人训练实验室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Take this to the swimming pool.", goal: []}
- {map: paper, language: mixed, text: "帮我送到 1A-205 教室", goal: [E1c-F2-03]}
- {map: paper, language: zh, text: "送到二楼的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07, E1b-F2-12]}
- {map: paper, language: en, text: "Bring this to Jiajie Zhang's office", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "送到王老师办公室", goal: []}
- {map: paper, language: en, text: "Could you bring the keys to the D-sector meeting room downstairs?", from: E1d-F2-COR-01, goal: [E1d-F1-07]}
# ---------------------------------------------------------------- utm
- {map: utm, language: en, text: "Deliver this to Fujing Xie upstairs", from: E1b-F1-COR-01, goal: [E1b-F2-04]}
- {map: utm, language: zh, text: "把快递放到一楼大厅", goal: [E1-F1-COR-01]}
- {map: utm, language: mixed, text: "送到 1D-203A office", goal: [E1d-F2-08]}
- {map: utm, language: zh, text: "送到D区一楼会议室", goal: [E1d-F1-07]}
- {map: utm, language: en, text: "take it to the classroom 1B-107", goal: [E1b-F1-11]}
- {map: utm, language: en, text: "Please bring the robot kit to Sören Schwertfeger's office on the second floor", goal: [E1d-F2-08]}
- {map: utm, language: en, text: "Bring two coffees to the canteen", goal: []}
- {map: utm, language: zh, text: "送到 1A-108", goal: [E1c-F1-09]}
- {map: utm, language: mixed, text: "去二楼 lobby 等我", goal: [E1-F2-COR-01]}
- {map: utm, language: zh, text: "送到三楼的 Mars Lab", goal: []}
- {map: utm, language: en, text: "Drop the box at the B sector conference room for VIPs on this floor", from: E1b-F2-COR-01, goal: [E1b-F2-12]}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Bring this to Lena Hoffmann", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte bring das Paket zu Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: zh, text: "送到厨房", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Go to the nearest washroom", from: SBa-F1-COR, goal: [SBa-F1-05]}
- {map: demo, language: de, text: "Bring das bitte zu Frau Mueller ins Buero", goal: []}
- {map: demo, language: mixed, text: "送到 networking lab", goal: [SBc-F2-02]}
- {map: demo, language: zh, text: "送到 Ravi Menon 楼上的办公室", from: SBa-F1-COR, goal: [SBb-F2-08]}
- {map: demo, language: en, text: "Drop this at room 2C-208 (storage)", goal: [SBc-F2-08]}
- {map: demo, language: de, text: "Zum Buero von Tomas Herrera, bitte", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到一楼的会议室", goal: [SBa-F1-03, SBb-F1-03]}
- {map: demo, language: en, text: "Take this to the main hall", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "送到 Mei Chen 楼下的办公室", from: SBc-F2-COR, goal: [SBb-F1-02]}
- {map: demo, language: en, text: "bring it to the gym", goal: []}
- {map: demo, language: mixed, text: "把 sensor 送到 human robot interaction 实验室", goal: [SBc-F2-06]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到B区理论与计算研究室旁边的开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: zh, text: "送到湿实验室 E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: mixed, text: "送到报告厅, the big one with 363 seats", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到 E2-F1-09 微型教室", goal: ["E2-F1-09 微型教室"]}
- {map: cad, language: zh, text: "送到 E2-F1-06", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: en, text: "Take this to the teaching lab E1c-F1-05", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: zh, text: "送到淋浴间", goal: [淋浴]}
- {map: cad, language: zh, text: "送到三楼会议室", goal: []}
- {map: cad, language: en, text: "Bring this to the library", goal: []}
- {map: cad, language: zh, text: "放到阳台上", goal: [阳台]}
- {map: cad, language: mixed, text: "送到 E1d-F1-11 office", goal: ["E1d-F1-11 办公室"]}
- {map: cad, language: zh, text: "去最近的男卫生间", from: room_185, goal: [男卫生间]}
- {map: cad, language: en, text: "Bring the samples to wet lab E1d-F1-13", goal: ["测试实验研究室（湿） E1d-F1-13"]}
