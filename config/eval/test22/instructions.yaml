# Blind test22 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip's office.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这箱资料送到1D-103.A", goal: [E1d-F1-08]}
- {map: paper, language: zh, text: "送到二楼D区的会议室，谢谢", goal: [E1d-F2-07]}
- {map: paper, language: de, text: "Bitte bring das Paket in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把这个 package 送到 robotics training lab", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Take this to the meeting room upstairs.", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: paper, language: zh, text: "送去Mars Lab", goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: en, text: "deliver to room 1b109 pls", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "送到 Xie Fujing 老师的 office", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: en, text: "Deliver this to the cafeteria on the third floor.", goal: []}
- {map: paper, language: zh, text: "送到3楼的打印室", goal: []}
- {map: paper, language: de, text: "Bring die Unterlagen zu Raum 1A-205.", goal: [E1c-F2-03]}
- {map: paper, language: en, text: "Drop these exam sheets at any classroom in the B sector on the 2nd floor.", goal: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]}
- {map: paper, language: mixed, text: "送到楼下 Jiajie Zhang 的 office", from: E1b-F2-COR-01, goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Bring the flowers to the dean's office on the 5th floor.", goal: []}
- {map: utm, language: zh, text: "把样品送到1A-106", goal: [E1c-F1-08]}
- {map: utm, language: en, text: "Bring a coffee to Soeren Schwertfeger's office on the 2nd floor.", goal: [E1d-F2-08]}
- {map: utm, language: de, text: "Bitte zum Büro von Sören Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: utm, language: zh, text: "送到校医院", goal: []}
- {map: utm, language: mixed, text: "去 1C-101 报告厅送 water bottles", goal: [E1a-F1-01]}
- {map: utm, language: en, text: "Bring it downstairs to room 1A-109.", from: E1c-F2-COR-01, goal: [E1c-F1-05]}
- {map: utm, language: zh, text: "送到1D-2O5", goal: [E1d-F2-13]}
- {map: utm, language: en, text: "Deliver to the fitness room reception.", goal: []}
- {map: utm, language: zh, text: "送到2楼B区的贵宾会议室", goal: [E1b-F2-12]}
- {map: utm, language: mixed, text: "please 送到 E1b-F3-06", goal: []}
- {map: demo, language: en, text: "Please take this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bitte bring das zum Büro von Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: mixed, text: "把这个 box 送到楼上的 meeting room", from: SBa-F1-COR, goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "deliver to 2b207 embeded lab", goal: [SBb-F2-07]}
- {map: demo, language: zh, text: "送到三楼的会议室", goal: []}
- {map: demo, language: de, text: "Das Paket bitte in die Küche im Erdgeschoss.", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Bring the toner cartridges to the storage room.", goal: [SBc-F2-08]}
- {map: demo, language: zh, text: "送到计算机视觉实验室", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "Take this to Prof. Wang's office.", goal: []}
- {map: demo, language: mixed, text: "送去 main hall 就行", goal: [SB-F1-LOBBY]}
- {map: demo, language: de, text: "Zu Tomas Herrera, bitte.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到楼下的服务器机房", from: SBb-F2-COR, goal: [SBb-F1-UT]}
- {map: cad, language: zh, text: "把这些试剂送到E1d-F1-13湿实验室", goal: ["测试实验研究室（湿） E1d-F1-13"]}
- {map: cad, language: en, text: "Deliver the chairs to the lecture hall.", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到会议室", goal: ["会议室"]}
- {map: cad, language: mixed, text: "把 projector 送到 E2-F1-10 微型教室", goal: ["E2-F1-10 微型教室"]}
- {map: cad, language: en, text: "Bring this kettle to the boiled-water room.", goal: ["开水间"]}
- {map: cad, language: zh, text: "送到E1c-F1-06教学实验室", goal: ["E1c-F1-06 教学实验室"]}
- {map: cad, language: en, text: "Take this to the library front desk.", goal: []}
- {map: cad, language: zh, text: "送到二楼E1d-F2-08办公室", goal: []}
- {map: cad, language: de, text: "Bitte zum Büro E1d-F1-11.", goal: ["E1d-F1-11 办公室"]}
- {map: cad, language: en, text: "deliver to E1b F1 08 theory lab", goal: ["E1b-F1-08 理论与计算研究室"]}
- {map: cad, language: mixed, text: "送到 E2-F1-06 classroom", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: zh, text: "送到理论与计算研究室", goal: ["E1b-F1-08 理论与计算研究室", "E1b-F1-07 理论与计算研究室", "理论与计算研究室 理论与计算研究室", "男卫生间 理论与计算研究室"]}
