# Dev split: written without reading the rules; the rules are tuned on it.
# Set 3 (writer 3): delivery instructions.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: zh, text: "把这个包裹送到 Schwertfeger 老师二楼的办公室", goal: [E1d-F2-08]}
- {map: paper, language: en, text: "Please bring these documents to Sören Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: mixed, text: "帮我把这箱电池送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "deliver to room 1b-106 pls", goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "请送到B区一楼的VIP会议室", goal: [E1b-F1-12]}
- {map: paper, language: en, text: "Take this box to the robotics trainig lab.", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到游泳馆", goal: []}
- {map: paper, language: mixed, text: "把 coffee 送去 1A 209, thx", goal: [E1c-F2-05]}
- {map: paper, language: en, text: "Bring the poster down to Fujing Xie's office on the floor below.", from: E1b-F2-COR-01, goal: [E1b-F1-04]}
- {map: paper, language: mixed, text: "送到 E3 building 的 3D 打印室", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "送到 Tom Kneip 老师一楼的办公室", goal: [E1b-F1-07]}
- {map: utm, language: en, text: "Jiajie Zhang's office, please.", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "请把打印纸送到 1D-201 会议室", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Drop it off at the D sector meeting room on the ground floor.", goal: [E1d-F1-07]}
- {map: utm, language: mixed, text: "送到二楼 lobby", goal: [E1-F2-COR-01]}
- {map: utm, language: zh, text: "送到三楼 1D-305", goal: []}
- {map: utm, language: en, text: "bring it to classroom 1B-2O7", goal: [E1b-F2-11]}
- {map: utm, language: zh, text: "送到同一层的淋浴间", from: E1b-F2-COR-01, goal: [E1b-F2-SHOWER]}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte das Paket zu Lena Hoffmann ins Obergeschoss bringen.", goal: [SBb-F2-06]}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Zur Teeküche bitte.", goal: [SBc-F1-08]}
- {map: demo, language: zh, text: "送到网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: en, text: "Take the cables to the storage room upstairs.", from: SBb-F1-COR, goal: [SBc-F2-08]}
- {map: demo, language: de, text: "Bring das bitte zu Herrn Fischer.", goal: [SBc-F1-07]}
- {map: demo, language: mixed, text: "送到 Tomas Herrera 的 office", goal: [SBc-F1-03]}
- {map: demo, language: en, text: "Deliver to the nearest washroom.", from: SBc-F2-COR, goal: [SBc-F2-04]}
- {map: demo, language: de, text: "Bitte zum Fitnessraum im Keller.", goal: []}
- {map: demo, language: zh, text: "送到二楼服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: en, text: "Bring this to Dr. Müller in 2A.", goal: []}
- {map: demo, language: de, text: "Bitte zu Raum 2C-206 (HRI-Labor) bringen.", goal: [SBc-F2-06]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ['-1', '-7']}
- {map: cad, language: zh, text: "送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: zh, text: "送到 E1d-F1-13 湿实验室", goal: [测试实验研究室（湿） E1d-F1-13]}
- {map: cad, language: mixed, text: "送到 E1b-F1-08 theory 理论与计算研究室", goal: [E1b-F1-08 理论与计算研究室]}
- {map: cad, language: zh, text: "送到阳台", goal: [阳台]}
- {map: cad, language: zh, text: "放到淋浴间门口", goal: [淋浴]}
- {map: cad, language: mixed, text: "送到 E2-F1-16 micro classroom", goal: [E2-F1-16 微型教室]}
- {map: cad, language: zh, text: "送到 E1d-F1-11 办公室", goal: [E1d-F1-11 办公室]}
- {map: cad, language: en, text: "Take this to the cafeteria.", goal: []}
- {map: cad, language: zh, text: "送到 E1c-F1-09", goal: [E1c-F1-09]}
- {map: cad, language: zh, text: "送到 E2-F1-06 微型教室", goal: [E2-F1-07 E2-F1-06 微型教室]}
- {map: cad, language: en, text: "Bring the samples to the dry test lab E1d-F1-03.", goal: [E1d-F1-03 测试实验研究室（干）]}
