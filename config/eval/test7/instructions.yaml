# Blind test7 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Fujing Xie's office upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "把这份文件送到 Soeren 老师一楼的办公室", from: E1-F1-COR-01, goal: [E1d-F1-08]}
- {map: paper, language: mixed, text: "送到 1D-203A, thx", from: E1d-F2-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: en, text: "Take the toolbox to the Mars Lab.", from: E1-F1-COR-01, goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: de, text: "Bring bitte die Kaffeekanne in den VIP-Konferenzraum im Erdgeschoss.", from: E1-F2-COR-01, goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把 poster 送到 1b 107 教室", from: E1-F1-COR-01, goal: [E1b-F1-11]}
- {map: paper, language: en, text: "Deliver to room 1A-204 please", from: E1-F1-COR-01, goal: [E1c-F2-07]}
- {map: paper, language: en, text: "Take the keys to the swimming pool.", from: E1-F1-COR-01, goal: []}
- {map: paper, language: zh, text: "送到 D 区二楼的会议室", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: en, text: "Bring this to Tom Kneip, he sits on the same floor as me.", from: E1b-F2-COR-01, goal: [E1b-F2-07]}
- {map: paper, language: de, text: "Bitte zum Buero von Herrn Schwertfeger im Obergeschoss bringen.", from: E1-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "帮我把饭送到食堂", from: E1b-F1-COR-01, goal: []}
- {map: paper, language: en, text: "drop this off at the robotics trainig lab", from: E1b-F1-COR-01, goal: [E1c-F1-08]}
# ---------------------------------------------------------------- utm
- {map: utm, language: mixed, text: "送到 Jiajie Zhang 老师办公室", from: E1-F1-COR-01, goal: [E1b-F1-06]}
- {map: utm, language: en, text: "Bring the charger to room 1B 204", from: E1b-F1-COR-01, goal: [E1b-F2-03]}
- {map: utm, language: en, text: "Please bring these samples to 1d-105.", from: E1-F2-COR-01, goal: [E1d-F1-13]}
- {map: utm, language: zh, text: "把这个拿到楼下的 VIP 会议室", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: utm, language: en, text: "Deliver the exam papers to classroom 1B-205", from: E1-F1-COR-01, goal: [E1b-F2-10]}
- {map: utm, language: zh, text: "送到打印室", from: E1-F1-COR-01, goal: []}
- {map: utm, language: mixed, text: "请送到 Tom Kneip 的 office, 二楼那个", from: E1b-F1-COR-01, goal: [E1b-F2-07]}
- {map: utm, language: en, text: "Take this to the lobby on the second floor", from: E1d-F1-COR-01, goal: [E1-F2-COR-01]}
- {map: utm, language: zh, text: "送到三楼 1D-305", from: E1d-F2-COR-01, goal: []}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", from: SBb-F1-COR, goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann upstairs", from: SBa-F1-COR, goal: [SBb-F2-06]}
- {map: demo, language: de, text: "Bitte bringen Sie das Paket zu Herrn Weber.", from: SB-F1-LOBBY, goal: [SBb-F1-04]}
- {map: demo, language: de, text: "Bitte die Milch in die Kueche bringen.", from: SBa-F2-COR, goal: [SBc-F1-08]}
- {map: demo, language: zh, text: "把这些箱子送到二楼的储藏室", from: SB-F1-LOBBY, goal: [SBc-F2-08]}
- {map: demo, language: zh, text: "把这个送到 2C-206", from: SBa-F1-COR, goal: [SBc-F2-06]}
- {map: demo, language: mixed, text: "帮我送到 networking lab", from: SBb-F2-COR, goal: [SBc-F2-02]}
- {map: demo, language: en, text: "Take this to Tomas Herrera", from: SB-F1-LOBBY, goal: [SBc-F1-03]}
- {map: demo, language: en, text: "Take this to the nearest washroom", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: zh, text: "送到 Ravi Menon 楼下的办公室", from: SBb-F2-COR, goal: [SBa-F1-02]}
- {map: demo, language: en, text: "Deliver to the cafeteria on floor 3", from: SB-F1-LOBBY, goal: []}
- {map: demo, language: de, text: "Bitte ins Buero von Frau Yılmaz.", from: SBb-F1-COR, goal: [SBc-F1-05]}
- {map: demo, language: zh, text: "送到一楼服务器机房", from: SBb-F2-COR, goal: [SBb-F1-UT]}
- {map: demo, language: en, text: "bring it to the meeting room on this floor", from: SBa-F2-COR, goal: [SBa-F2-03, SBb-F2-03]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到 E2 电梯厅旁边的开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "把样品送到 E1d-F1-14 湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "送到 D 区会议室", goal: ["会议室"]}
- {map: cad, language: mixed, text: "送到 E2-F1-06 micro classroom", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: zh, text: "送到淋浴间", goal: ["淋浴"]}
- {map: cad, language: zh, text: "送到 E1d 一楼的干实验室 E1d-F1-05", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: en, text: "Bring it to the library", goal: []}
- {map: cad, language: zh, text: "送到阳台", goal: ["阳台"]}
- {map: cad, language: en, text: "Deliver to the women's toilet in the D sector", goal: ["女卫生间"]}
- {map: cad, language: zh, text: "送到 E1b-F1-08 理论与计算研究室", goal: ["E1b-F1-08 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到 E1d-F1-15", goal: []}
