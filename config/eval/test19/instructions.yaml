# Blind test19 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这份文件送到 Sören Schwertfeger 老师一楼的办公室", goal: [E1d-F1-08]}
- {map: paper, language: de, text: "Bring bitte die Unterlagen in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把 poster 送到 1D201 meeting room，谢谢", goal: [E1d-F2-07]}
- {map: paper, language: en, text: "Deliver the coffee to the cafeteria on the second floor.", goal: []}
- {map: paper, language: zh, text: "送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Take these markers to classroom 1B-105.", goal: [E1b-F1-10]}
- {map: paper, language: zh, text: "把钥匙送到机器人实训实验室", goal: [E1c-F1-08]}
- {map: paper, language: mixed, text: "送到 Fujing Xie 的 office，二楼那间", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Go to the lobby on the ground floor and wait there.", goal: [E1-F1-COR-01]}
- {map: paper, language: de, text: "Bitte zum Büro von Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "送到1D-103E办公室", goal: [E1d-F1-12]}
- {map: paper, language: en, text: "Bring this to room 1B-115.", goal: []}
- {map: paper, language: mixed, text: "把这箱水送到楼下的 D 区 meeting room", from: E1d-F2-COR-01, goal: [E1d-F1-07]}
- {map: paper, language: zh, text: "送到 Tom Kenip 老师一楼的办公室", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "把这个送到 1D-109", goal: []}
- {map: paper, language: en, text: "Drop the chalk boxes in any classroom on the ground floor.", goal: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]}
- {map: demo, language: en, text: "Deliver to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bring das Paket bitte ins Robotik-Labor.", goal: [SBc-F1-02]}
- {map: demo, language: zh, text: "送到二楼的会议室", goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "Take it to the server room upstairs.", from: SBb-F1-COR, goal: [SBb-F2-UT]}
- {map: demo, language: mixed, text: "送到 Jonas Weber 的 office", goal: [SBb-F1-04]}
- {map: demo, language: en, text: "Bring the cake to the kitchen please.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Zum Büro von Tomas Herrera, bitte.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到三楼的储藏室", goal: []}
- {map: demo, language: en, text: "Please deliver this to the networking lab, 2C202.", goal: [SBc-F2-02]}
- {map: demo, language: en, text: "Drop this at the front desk of the fitness room.", goal: []}
- {map: demo, language: zh, text: "把这个送到嵌入式系统实验室", goal: [SBb-F2-07]}
- {map: demo, language: mixed, text: "Bring it to 大厅 main hall", goal: [SB-F1-LOBBY]}
- {map: demo, language: de, text: "Bitte zu Frau Yilmaz ins Büro.", goal: [SBc-F1-05]}
- {map: demo, language: de, text: "Bitte ins Büro von Herrn Schmidt bringen.", goal: []}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Bring the samples to wet lab E1d-F1-13.", goal: ["测试实验研究室（湿） E1d-F1-13"]}
- {map: cad, language: zh, text: "把这箱A4纸送到 E2-F1-09 微型教室", goal: ["E2-F1-09 微型教室"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-04 dry lab", goal: ["E1d-F1-04 测试实验研究室（干）"]}
- {map: cad, language: en, text: "Take this to the library.", goal: []}
- {map: cad, language: mixed, text: "Please bring the kettle to the kaishuijian.", goal: ["开水间"]}
- {map: cad, language: en, text: "Bring it to room E2-F1-06.", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: de, text: "Bitte zum Besprechungsraum.", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到二楼的理论与计算研究室", goal: []}
- {map: cad, language: mixed, text: "Go to 淋浴 shower room", goal: ["淋浴"]}
- {map: cad, language: en, text: "Deliver the chairs to the teaching lab E1c-F1-08.", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: zh, text: "送到E1d-F1-10办公室", goal: ["E1d-F1-10 办公室"]}
- {map: utm, language: zh, text: "把快递送到 Mars 实验室", goal: [E1d-F1-13, E1d-F2-13]}
- {map: utm, language: en, text: "Bring it to 1A-106.", goal: [E1c-F1-08]}
- {map: utm, language: de, text: "Bring das bitte ins Klassenzimmer 1B-207.", goal: [E1b-F2-11]}
- {map: utm, language: mixed, text: "送到 2F 的 VIP conference room", goal: [E1b-F2-12]}
- {map: utm, language: en, text: "Deliver to the Dean's office.", goal: []}
- {map: utm, language: zh, text: "送到一楼B区的淋浴间", goal: [E1b-F1-SHOWER]}
- {map: utm, language: en, text: "Take this upstairs to Soeren's office.", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: utm, language: zh, text: "去三楼的打印室", goal: []}
- {map: utm, language: mixed, text: "Bring 这个 to classroom 1B101", goal: [E1b-F1-08]}
- {map: utm, language: en, text: "Please bring it to the balcony on the second floor.", goal: [E1b-F2-BAL]}
