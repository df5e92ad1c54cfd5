# Blind test8 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# paper
- {map: paper, language: en, text: "Please bring this to Soeren's office on the second floor.", goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "把这个快递送到楼下的 Mars Lab", from: E1d-F2-COR-01, goal: [E1d-F1-13]}
- {map: paper, language: en, text: "Deliver to room 1b-206 please", goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "送到 1A106 机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket zu Tom Kneip ins Büro im Erdgeschoss.", goal: [E1b-F1-07]}
- {map: paper, language: en, text: "Take these handouts to the VIP conference room upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "送到最近的会议室", from: E1d-F1-COR-01, goal: [E1d-F1-07]}
- {map: paper, language: mixed, text: "帮我送到 Fujing Xie 的 office，在2楼", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Bring it to the swimming pool.", goal: []}
- {map: paper, language: zh, text: "送到三楼 1D-305", goal: []}
- {map: paper, language: en, text: "deliver to Jiajie Zhangs offce", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "麻烦送去 1D-103.B 房间", goal: [E1d-F1-09]}
- {map: paper, language: de, text: "Bitte zum Hoersaal 1C-101 bringen.", goal: [E1a-F1-01]}
# utm
- {map: utm, language: zh, text: "送到一楼大厅", goal: [E1-F1-COR-01]}
- {map: utm, language: en, text: "Take this to room 1A-209.", goal: [E1c-F2-05]}
- {map: utm, language: zh, text: "把打印纸送到 1D 203 A", goal: [E1d-F2-08]}
- {map: utm, language: mixed, text: "送到 B sector 二楼的 classroom 1B-207", goal: [E1b-F2-11]}
- {map: utm, language: en, text: "bring the batteries to the robotics training lab", goal: [E1c-F1-08]}
- {map: utm, language: zh, text: "送到 Schwertfeger 老师办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: utm, language: en, text: "Take this to the cafeteria.", goal: []}
- {map: utm, language: zh, text: "送到 1D-206", goal: [E1d-F2-05]}
- {map: utm, language: mixed, text: "send to 二楼 D 区 meeting room", goal: [E1d-F2-07]}
# demo
- {map: demo, language: de, text: "Bringen Sie bitte den Brief zu Frau Hoffmann im Obergeschoss.", goal: [SBb-F2-06]}
- {map: demo, language: de, text: "Paket für Jonas Weber, bitte.", goal: [SBb-F1-04]}
- {map: demo, language: en, text: "Bring this coffee to Ravi Menon.", goal: [SBa-F1-02, SBb-F2-08]}
- {map: demo, language: en, text: "Take it to Ravi's office downstairs.", from: SBb-F2-COR, goal: [SBa-F1-02]}
- {map: demo, language: zh, text: "送到计算机视觉实验室", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "Go to the nearest washroom.", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: de, text: "Bitte zum Serverraum im Erdgeschoss.", goal: [SBb-F1-UT]}
- {map: demo, language: en, text: "Take this to 2C206", goal: [SBc-F2-06]}
- {map: demo, language: mixed, text: "送到 Tomas Herrera 的 office", goal: [SBc-F1-03]}
- {map: demo, language: en, text: "Deliver this to the gym.", goal: []}
- {map: demo, language: de, text: "Bitte zur Mensa bringen.", goal: []}
- {map: demo, language: zh, text: "送到二楼储藏室", goal: [SBc-F2-08]}
# cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ['-1', '-7']}
- {map: cad, language: zh, text: "送到 E1b 那边的开水间", goal: ['-7']}
- {map: cad, language: zh, text: "送到湿实验室 E1d-F1-14", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: zh, text: "把签到表送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: mixed, text: "送到 E1d-F1-05 dry lab", goal: [E1d-F1-05 测试实验研究室（干）]}
- {map: cad, language: en, text: "Deliver to the micro classroom E2-F1-16.", goal: [E2-F1-16 微型教室]}
- {map: cad, language: zh, text: "送到理论与计算研究室 E1b-F1-07", goal: [E1b-F1-07 理论与计算研究室]}
- {map: cad, language: zh, text: "送到三楼的开水间", goal: []}
- {map: cad, language: en, text: "Bring this to the server room.", goal: []}
- {map: cad, language: zh, text: "送到 E1d-F1-12 办公室", goal: [办公室 E1d-F1-12]}
- {map: cad, language: zh, text: "送到淋浴间", goal: [淋浴]}
