# Blind test10 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please take this parcel to Prof. Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "把这份文件送到楼上 Sören 老师的办公室", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "麻烦送到 1d103c", goal: [E1d-F1-10]}
- {map: paper, language: en, text: "Drop the toner off at room 1B 205.", goal: [E1b-F2-10]}
- {map: paper, language: zh, text: "送到二楼D区的会议室", goal: [E1d-F2-07]}
- {map: paper, language: mixed, text: "麻烦送去 VIP conference room，一楼那个", goal: [E1b-F1-12]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket ins Mars Lab im Erdgeschoss.", goal: [E1d-F1-13]}
- {map: paper, language: en, text: "Go to the nearest restroom.", from: E1b-F1-COR-01, goal: [E1b-F1-WR, E1b-F1-MR]}
- {map: paper, language: en, text: "Bring the coffee to the third-floor pantry.", goal: []}
- {map: paper, language: zh, text: "送到 Tom Kneip 老师楼下的办公室", from: E1b-F2-COR-01, goal: [E1b-F1-07]}
- {map: paper, language: en, text: "take it to Fujing Xies office on the 2nd flor pls", goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "把零件送到机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到 1C-101 大报告厅", goal: [E1a-F1-01]}
- {map: paper, language: zh, text: "送到 1B-115 房间", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: en, text: "Please bring the keys to Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "送到1A-209", goal: [E1c-F2-05]}
- {map: utm, language: mixed, text: "把 poster 送到一楼 lobby", goal: [E1-F1-COR-01]}
- {map: utm, language: en, text: "Take this box to classroom 1B-107.", goal: [E1b-F1-11]}
- {map: utm, language: zh, text: "送到三号楼的咖啡厅", goal: []}
- {map: utm, language: en, text: "Deliver to meeting room 1D-201.", goal: [E1d-F2-07]}
- {map: utm, language: zh, text: "送到楼上的大厅", from: E1-F1-COR-01, goal: [E1-F2-COR-01]}
- {map: utm, language: mixed, text: "送到 Mars Lab 二楼那间", goal: [E1d-F2-13]}
- {map: utm, language: en, text: "bring to room 1a106", goal: [E1c-F1-08]}
- {map: utm, language: de, text: "Bitte zu Herrn Kneip ins Büro im ersten Stock.", goal: [E1b-F2-07]}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Take this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte zu Herrn Okafor ins Büro im Obergeschoss.", goal: [SBc-F2-05]}
- {map: demo, language: zh, text: "送到机器人实验室", goal: [SBc-F1-02]}
- {map: demo, language: en, text: "Bring the cables to the networking lab.", goal: [SBc-F2-02]}
- {map: demo, language: mixed, text: "送去二楼的 storage room", goal: [SBc-F2-08]}
- {map: demo, language: zh, text: "去最近的洗手间", from: SBa-F2-COR, goal: [SBa-F2-05]}
- {map: demo, language: en, text: "Bring it to the print room on floor 2.", goal: []}
- {map: demo, language: de, text: "Zum Serverraum im Erdgeschoss, bitte.", goal: [SBb-F1-UT]}
- {map: demo, language: en, text: "Deliver this to Tomas Herera", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到2B-209", goal: [SBb-F2-09]}
- {map: demo, language: en, text: "Take this to the meeting room right below this one.", from: SBb-F2-03, goal: [SBb-F1-03]}
- {map: demo, language: zh, text: "送到三楼 Mei Chen 的办公室", goal: []}
- {map: demo, language: de, text: "Bitte in die Küche bringen.", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "送到 Ravi Menon 楼上的 office", from: SBa-F1-02, goal: [SBb-F2-08]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "帮忙把水壶拿去开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到 E2 这边的开水间", from: "E2-F1-08 微型教室", goal: ["-1"]}
- {map: cad, language: zh, text: "送到湿实验室 E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: mixed, text: "deliver to 会议室 pls", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到E1d-F1-10办公室", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: zh, text: "送到 E2-F1-09 微型教室", goal: ["E2-F1-09 微型教室"]}
- {map: cad, language: zh, text: "送到二楼的 E1d-F2-13", goal: []}
- {map: cad, language: en, text: "Take this to the teaching lab E1c-F1-01.", goal: ["E1c-F1-01 教学实验室"]}
- {map: cad, language: zh, text: "把毛巾放到淋浴间", goal: ["淋浴"]}
- {map: cad, language: zh, text: "送到图书馆", goal: []}
- {map: cad, language: zh, text: "送到理论与计算研究室 E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到 E1b-F1-O5", goal: ["E1b-F1-05"]}
- {map: cad, language: zh, text: "送到D区的男卫生间", goal: ["男卫生间"]}
