# Blind test13 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the ground floor.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "请把这份文件送给 Fujing Xie，她的办公室在二楼。", goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "送到 1D-103.B", goal: [E1d-F1-09]}
- {map: paper, language: en, text: "take the box to room 1d103c pls", goal: [E1d-F1-10]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket ins Mars Lab im Obergeschoss.", goal: [E1d-F2-13]}
- {map: paper, language: mixed, text: "把这个 projector 送到 1B-105 教室", goal: [E1b-F1-10]}
- {map: paper, language: en, text: "Deliver the flowers to the VIP conference room upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "把这本书送到 Schwertfeger 教授的办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: en, text: "Bring a coffee to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到楼下D区的会议室", from: E1d-F2-COR-01, goal: [E1d-F1-07]}
- {map: paper, language: en, text: "Bring these keys to the gym reception.", goal: []}
- {map: paper, language: zh, text: "送到三楼的 1B-305", goal: []}
- {map: paper, language: en, text: "Deliver this envelope to Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: paper, language: de, text: "Bitte zum Hoersaal 1C-101 bringen.", goal: [E1a-F1-01]}
- {map: paper, language: mixed, text: "帮我送到 Sören Schwertfeger 楼上的 office", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: mixed, text: "把这台 switch 送到 D 区的 server room", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: en, text: "Please take this to room 1A-207.", goal: [E1c-F2-04]}
- {map: utm, language: zh, text: "送到1A 209", goal: [E1c-F2-05]}
- {map: utm, language: mixed, text: "帮我送到 lecture hall 二楼那层，1C-201", goal: [E1a-F2-01]}
- {map: utm, language: en, text: "Bring it to the lobby on the second floor.", goal: [E1-F2-COR-01]}
- {map: utm, language: zh, text: "送到一楼大厅", goal: [E1-F1-COR-01]}
- {map: utm, language: en, text: "Deliver to Fujing Xei's office downstairs.", from: E1b-F2-COR-01, goal: [E1b-F1-04]}
- {map: utm, language: zh, text: "送到校医院", goal: []}
- {map: utm, language: en, text: "Bring the chairs to the balcony on this floor.", from: E1b-F2-COR-01, goal: [E1b-F2-BAL]}
- {map: utm, language: mixed, text: "送到楼上那间 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: utm, language: en, text: "Take the printer paper to room 1A-111.", goal: [E1c-F1-06]}
- {map: utm, language: zh, text: "请送到1D-208", goal: [E1d-F2-06]}
- {map: utm, language: en, text: "Take this to room 1A-213.", goal: []}
- {map: utm, language: zh, text: "送到二楼的 VIP 会议室", goal: [E1b-F2-12]}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte bring das zu Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: de, text: "Paket fuer Lena Hoffmann, ihr Buero im Obergeschoss.", goal: [SBb-F2-06]}
- {map: demo, language: en, text: "Take this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到 robotics lab", goal: [SBc-F1-02]}
- {map: demo, language: mixed, text: "送到楼上的 server room", from: SBb-F1-COR, goal: [SBb-F2-UT]}
- {map: demo, language: en, text: "Bring the cake to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Bitte zum Lagerraum im 2. Stock.", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "deliver to room 2c-206", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "把咖啡送到 Mei Chen 楼下的办公室", from: SBc-F2-COR, goal: [SBb-F1-02]}
- {map: demo, language: en, text: "Bring this to the roof terrace on the 3rd floor.", goal: []}
- {map: demo, language: de, text: "Bitte zur Bibliothek bringen.", goal: []}
- {map: demo, language: en, text: "Take the soap refill to the nearest washroom.", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: zh, text: "送到会议室 2B-203", goal: [SBb-F2-03]}
- {map: demo, language: en, text: "Deliver to Tomas Herrera", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到人机交互实验室", goal: [SBc-F2-06]}
- {map: demo, language: de, text: "Bring die Unterlagen bitte zu Herrn Fischer.", goal: [SBc-F1-07]}
- {map: demo, language: mixed, text: "把 HDMI 线送到 A 区一楼的 classroom", goal: [SBa-F1-08]}
- {map: demo, language: de, text: "Bitte bring das zu Frau Schmidt.", goal: []}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: zh, text: "送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到 E2 客梯门厅旁边的开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "把样品送到湿实验室 E1d-F1-14", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: mixed, text: "送到 E1d-F1-05 dry lab", goal: [E1d-F1-05 测试实验研究室（干）]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: zh, text: "送到微型教室 E2-F1-13", goal: [E2-F1-13 微型教室]}
- {map: cad, language: en, text: "Take this to room E2-F1-06.", goal: [E2-F1-07 E2-F1-06 微型教室]}
- {map: cad, language: zh, text: "送到三楼的院长办公室", goal: []}
- {map: cad, language: zh, text: "送到 E1c-F1-01 和 E1c-F1-03 中间那间没有门牌号的教学实验室", goal: ["-43"]}
- {map: cad, language: en, text: "Bring the box to the theory and computation office E1b-F1-08.", goal: [E1b-F1-08 理论与计算研究室]}
- {map: cad, language: zh, text: "送到 e1b f1 12", goal: [E1b-F1-12]}
- {map: cad, language: zh, text: "送到 E1d-F1-11 办公室", goal: [E1d-F1-11 办公室]}
- {map: cad, language: zh, text: "送到一楼的咖啡厅", goal: []}
- {map: cad, language: mixed, text: "把拖把送到残卫旁边的 cleaning room", goal: [残卫 清洁间]}
- {map: cad, language: en, text: "Take the towels to the shower room.", goal: [淋浴]}
