# Blind test18 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office on the ground floor.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "把这个快递送到 Sören Schwertfger 老师的办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: de, text: "Bitte bring die Unterlagen in den VIP-Konferenzraum im Obergeschoss.", goal: [E1b-F2-12]}
- {map: paper, language: mixed, text: "送到 1D-201 meeting room 谢谢", goal: [E1d-F2-07]}
- {map: paper, language: zh, text: "去楼上的 Mars Lab 送一下这个盒子", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "deliver to room 1b 106 pls", goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "送到健身房前台", goal: []}
- {map: paper, language: en, text: "Take these boxes to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: de, text: "Bring das Paket bitte zu Fujing Xie.", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: mixed, text: "把 coffee 送到 lobby, 2楼那个", goal: [E1-F2-COR-01]}
- {map: paper, language: en, text: "Drop this at the cafeteria on the 3rd floor.", goal: []}
- {map: paper, language: zh, text: "送到一楼大厅", goal: [E1-F1-COR-01]}
- {map: paper, language: en, text: "bring it to room 1A-208", goal: [E1c-F2-09]}
- {map: paper, language: de, text: "Zum Hörsaal 1C-101, bitte.", goal: [E1a-F1-01]}
- {map: paper, language: mixed, text: "送到 Zhang Jiajie laoshi 的 office", goal: [E1b-F1-06]}
- {map: utm, language: zh, text: "送到 1B-112", goal: [E1b-F1-07]}
- {map: utm, language: en, text: "Take this to classroom 1B-205.", goal: [E1b-F2-10]}
- {map: utm, language: mixed, text: "去 E1d 二楼 1D-206 送个 package", goal: [E1d-F2-05]}
- {map: utm, language: de, text: "Bitte zum Druckerraum im Erdgeschoss bringen.", goal: []}
- {map: utm, language: zh, text: "送到楼下的VIP会议室", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: utm, language: en, text: "deliver to 1d203a", goal: [E1d-F2-08]}
- {map: utm, language: en, text: "Bring it to the library, please.", goal: []}
- {map: utm, language: zh, text: "送到一楼的火星实验室", goal: [E1d-F1-13]}
- {map: utm, language: mixed, text: "Please 送到 1A-113", goal: []}
- {map: utm, language: de, text: "Liefere das an Raum 1D-108.", goal: [E1d-F1-06]}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bitte in die Küche bringen.", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "送到 main hall 前台就行", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "给 Mei Chen 老师送一份文件，她在楼上的办公室", from: SBb-F1-COR, goal: [SBc-F2-07]}
- {map: demo, language: en, text: "deliver to room 2b207", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Take it to the gym.", goal: []}
- {map: demo, language: de, text: "Zum Besprechungsraum im A-Bereich im Erdgeschoss, bitte.", goal: [SBa-F1-03]}
- {map: demo, language: zh, text: "送到3楼的会议室", goal: []}
- {map: demo, language: mixed, text: "Please drop at 计算机视觉实验室 (CV lab)", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "deliver to the storage room on floor 1", goal: []}
- {map: demo, language: zh, text: "送到 Marco Bianchi 的办公室", goal: [SBa-F1-06, SBc-F2-01]}
- {map: demo, language: de, text: "Bring das zum Büro von Herrn Weber.", goal: [SBb-F1-04]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Take this to the meeting room.", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到 E2-F1-09 微型教室", goal: ["E2-F1-09 微型教室"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-10 office", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: en, text: "Please bring the samples to wet lab E1d-F1-14.", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "去淋浴间", goal: ["淋浴"]}
- {map: cad, language: de, text: "Bitte zum Hörsaal mit 363 Plätzen.", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to the robotics training lab.", goal: []}
- {map: cad, language: zh, text: "song dao E2-F1-16 weixing jiaoshi", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: mixed, text: "送到 E1b-F1-08 理论与计算 room", goal: ["E1b-F1-08 理论与计算研究室"]}
- {map: cad, language: en, text: "Bring it to room E2-F1-30.", goal: []}
- {map: cad, language: zh, text: "随便送到一间测试实验研究室（干）就行", goal: ["E1d-F1-05 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-03 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]}
