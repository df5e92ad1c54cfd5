# Blind test5 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Prof. Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: en, text: "Bring the documents to Sören Schwertfeger's upstairs office.", from: E1-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "把这个箱子送到1D-105", goal: [E1d-F1-13]}
- {map: paper, language: mixed, text: "帮我送到 Mars Lab 二楼那间", goal: [E1d-F2-13]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket zu Herrn Kneip, Raum 1B-212.", goal: [E1b-F2-07]}
- {map: paper, language: en, text: "deliver to rm 1b110 thx", goal: [E1b-F1-06]}
- {map: paper, language: mixed, text: "送到 Xie Fujing 老师一楼的 office", goal: [E1b-F1-04]}
- {map: paper, language: en, text: "Take these boxes to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Please go to the VIP conference room on the second floor.", goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "送到一楼D区的会议室", goal: [E1d-F1-07]}
- {map: paper, language: en, text: "Take this to the swimming pool.", goal: []}
- {map: paper, language: zh, text: "送去三楼咖啡厅", goal: []}
- {map: paper, language: mixed, text: "请送到 classroom 1B-205", goal: [E1b-F2-10]}
- {map: paper, language: de, text: "Bitte zum Büro von Jiajie Zhang bringen.", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "送到楼下的报告厅1C-101", from: E1d-F2-COR-01, goal: [E1a-F1-01]}
# ---------------------------------------------------------------- utm
- {map: utm, language: en, text: "Deliver to 1A-209.", goal: [E1c-F2-05]}
- {map: utm, language: zh, text: "送到Tom Kneip老师一楼的实验室", goal: [E1b-F1-07]}
- {map: utm, language: mixed, text: "送到 Fujing Xie 的 office，楼上那间", from: E1b-F1-COR-01, goal: [E1b-F2-04]}
- {map: utm, language: zh, text: "去二楼大厅等我", goal: [E1-F2-COR-01]}
- {map: utm, language: en, text: "Bring the plant to the B-sector balcony on the first floor.", goal: [E1b-F1-BAL]}
- {map: utm, language: zh, text: "送到1D-203C", goal: [E1d-F2-10]}
- {map: utm, language: en, text: "Bring this to the printer room on the third floor.", goal: []}
- {map: utm, language: mixed, text: "把报告送到 Soeren 老师的办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: utm, language: en, text: "rm 1A-108 pls", goal: [E1c-F1-09]}
- {map: utm, language: zh, text: "送到二楼D区的会议室", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Take my bag to the gym, please.", goal: []}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte bringen Sie die Unterlagen zu Frau Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Paket für Herrn Jonas Weber, bitte.", goal: [SBb-F1-04]}
- {map: demo, language: en, text: "Take this to the embedded systems lab.", goal: [SBb-F2-07]}
- {map: demo, language: zh, text: "送到二楼的服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: en, text: "Go to the nearest washroom.", from: SBc-F2-COR, goal: [SBc-F2-04]}
- {map: demo, language: mixed, text: "帮我把咖啡杯送回 kitchen", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Deliver this to Ravi Menon upstairs.", from: SBa-F1-COR, goal: [SBb-F2-08]}
- {map: demo, language: de, text: "Zu Tomas Herrera bitte.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到 Akiko Sato 楼下的办公室", from: SBb-F2-COR, goal: [SBa-F1-04]}
- {map: demo, language: en, text: "Bring it to the library.", goal: []}
- {map: demo, language: de, text: "Bitte in den Besprechungsraum im Obergeschoss des B-Sektors.", goal: [SBb-F2-03]}
- {map: demo, language: zh, text: "送到2C-208储藏室", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Take this to the main hall.", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "送到三楼的会议室", goal: []}
- {map: demo, language: de, text: "Bitte zum Labor für Mensch-Roboter-Interaktion.", goal: [SBc-F2-06]}
- {map: demo, language: en, text: "Bring the cables to the networking lab", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bitte das Tablett zur Mensa bringen.", goal: []}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到B区走廊边上的开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "送到北边E2客梯旁那个开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "把样品送到E1d-F1-14湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "请送到会议室", goal: ["会议室"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-05 dry lab", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "把毛巾送到淋浴间", goal: ["淋浴"]}
- {map: cad, language: zh, text: "送到E2-F1-14微型教室", goal: ["E2-F1-14 微型教室"]}
- {map: cad, language: zh, text: "送去打印室", goal: []}
- {map: cad, language: zh, text: "送到理论与计算研究室E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: zh, text: "把这盆花放到阳台上", goal: ["阳台"]}
- {map: cad, language: mixed, text: "帮忙送到 E1c-F1-08 teaching lab", goal: ["E1c-F1-08 教学实验室"]}
- {map: cad, language: zh, text: "送到二楼的开水间", goal: []}
- {map: cad, language: en, text: "Take this to the air-conditioning room next to the meeting room.", goal: ["E1d-F1-02 空调机房"]}
- {map: cad, language: zh, text: "送到E1d-F1-10办公室", goal: ["E1d-F1-10 办公室"]}
