# Blind test6 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: zh, text: "请把这个包裹送到 Jiajie Zhang 老师的办公室", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Bring these papers up to Prof. Schwertfeger's office upstairs, please.", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: mixed, text: "送到 1b-112 谢谢", goal: [E1b-F1-07]}
- {map: paper, language: de, text: "Bitte bringen Sie das in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: zh, text: "把这箱零件送到Mars Lab", goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: en, text: "take this to the robotics trainig lab", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "把矿泉水送到二楼1D201会议室", goal: [E1d-F2-07]}
- {map: paper, language: en, text: "Deliver the towels to the swimming pool.", goal: []}
- {map: paper, language: zh, text: "送到楼下大厅", from: E1b-F2-COR-01, goal: [E1-F1-COR-01]}
- {map: paper, language: de, text: "Paket fuer Herrn Fujing Xie, sein Buero im ersten Stock (nicht EG).", goal: [E1b-F2-04]}
- {map: paper, language: mixed, text: "帮我送到 Tom Kneip 的 office", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这份材料送到教务处", goal: []}
- {map: paper, language: en, text: "Please drop the exam sheets in classroom 1B-205 on the second floor.", goal: [E1b-F2-10]}
# ---------------------------------------------------------------- utm
- {map: utm, language: en, text: "Please bring the charger to room 1D-103.C", goal: [E1d-F1-10]}
- {map: utm, language: zh, text: "送到二层D区1D-206", goal: [E1d-F2-05]}
- {map: utm, language: zh, text: "把花盆送到二楼阳台", goal: [E1b-F2-BAL]}
- {map: utm, language: zh, text: "把这个送到一楼索伦老师（Sören）办公室", goal: [E1d-F1-08]}
- {map: utm, language: en, text: "Drop this off in the C-sector main corridor on the ground floor.", goal: [E1c-F1-COR-01]}
- {map: utm, language: en, text: "Bring the box to ground-floor classroom 1B-107.", goal: [E1b-F1-11]}
- {map: utm, language: zh, text: "送到校医院", goal: []}
- {map: utm, language: mixed, text: "送到 1A-209 room", goal: [E1c-F2-05]}
- {map: utm, language: en, text: "Take it to Fujing Xie's office downstairs", from: E1b-F2-COR-01, goal: [E1b-F1-04]}
- {map: utm, language: en, text: "Bring the printer paper to the lobby on the second floor", goal: [E1-F2-COR-01]}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte bring das zu Frau Hoffmann ins Erdgeschoss.", goal: [SBa-F1-01]}
- {map: demo, language: en, text: "Deliver this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: en, text: "Take the milk to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Zum Buero von Tomas Herrera, bitte.", goal: [SBc-F1-03]}
- {map: demo, language: mixed, text: "送到 embedded systems lab", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "bring to room 2c206", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "送到楼上 Ravi Menon 的办公室", from: SBa-F1-COR, goal: [SBb-F2-08]}
- {map: demo, language: de, text: "Bitte die Buecher in die Bibliothek bringen.", goal: []}
- {map: demo, language: zh, text: "送到A区二楼的会议室", goal: [SBa-F2-03]}
- {map: demo, language: en, text: "Bring this to the washroom next to Priya Raman's office", goal: [SBc-F1-04]}
- {map: demo, language: de, text: "Paket für Noah Fischer", goal: [SBc-F1-07]}
- {map: demo, language: en, text: "Deliver to Dr. Müller in the chemistry lab", goal: []}
- {map: demo, language: zh, text: "送到一楼的大堂", goal: [SB-F1-LOBBY]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到E2电梯厅旁边的那个开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "把投影仪送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: mixed, text: "送到 E1d-F1-13 wet lab", goal: [测试实验研究室（湿） E1d-F1-13]}
- {map: cad, language: zh, text: "把样品送到湿实验室 E1d-F1-14", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: zh, text: "把茶水送到会议室", goal: [会议室]}
- {map: cad, language: en, text: "Bring it to micro classroom E2-F1-13", goal: [E2-F1-13 微型教室]}
- {map: cad, language: zh, text: "送到E2-F1-06微型教室", goal: [E2-F1-07 E2-F1-06 微型教室]}
- {map: cad, language: zh, text: "送到三楼的会议室", goal: []}
- {map: cad, language: zh, text: "送到 E1d-F1-09 办公室", goal: [办公室 E1d-F1-09]}
- {map: cad, language: mixed, text: "把毛巾送到淋浴间 shower", goal: [淋浴]}
- {map: cad, language: zh, text: "送到理论与计算研究室E1b-F1-07", goal: [E1b-F1-07 理论与计算研究室]}
- {map: cad, language: en, text: "Take this to the gym", goal: []}
- {map: cad, language: en, text: "Bring the reagents to dry lab E1d-F1-05", goal: [E1d-F1-05 测试实验研究室（干）]}
