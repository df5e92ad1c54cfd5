# Blind test12 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Prof. Schwertfeger's office on the second floor.", goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "把这个送到楼下那间 Mars Lab", from: E1d-F2-COR-01, goal: [E1d-F1-13]}
- {map: paper, language: de, text: "Bitte bringen Sie das Paket zu Herrn Kneip, Raum 1B-112.", goal: [E1b-F1-07]}
- {map: paper, language: mixed, text: "送到 1d-103b 谢谢", goal: [E1d-F1-09]}
- {map: paper, language: zh, text: "请送到一楼的VIP会议室", goal: [E1b-F1-12]}
- {map: paper, language: en, text: "Take this to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: mixed, text: "送到 Xie Fujing 老师办公室，楼上那间", from: E1b-F1-COR-01, goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Deliver these towels to the swimming pool.", goal: []}
- {map: paper, language: mixed, text: "Jiajie Zhang 的办公室，帮我送一下这份文件", goal: [E1b-F1-06]}
- {map: paper, language: de, text: "Bitte zum Besprechungsraum 1D-201 bringen.", goal: [E1d-F2-07]}
- {map: paper, language: zh, text: "把饭盒送到食堂", goal: []}
- {map: paper, language: en, text: "Bring the toner to room 1A-2O7 please", goal: [E1c-F2-04]}
- {map: paper, language: zh, text: "送到二楼大厅，有人在那儿等", goal: [E1-F2-COR-01]}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "把样品送到 1D-105", goal: [E1d-F1-13]}
- {map: utm, language: en, text: "Take this to Soren Schwerfeger's office downstairs.", from: E1d-F2-COR-01, goal: [E1d-F1-08]}
- {map: utm, language: mixed, text: "送去 1B-203 classroom，放讲台上", goal: [E1b-F2-09]}
- {map: utm, language: zh, text: "送到D区二楼的会议室", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Take this to the meeting room.", from: E1d-F1-COR-01, goal: [E1d-F1-07, E1d-F2-07]}
- {map: utm, language: zh, text: "送到健身房", goal: []}
- {map: utm, language: en, text: "Bring the box to Tom Kneips office upstairs", from: E1b-F1-COR-01, goal: [E1b-F2-07]}
- {map: utm, language: mixed, text: "1A 109 教室，送一下 thanks", goal: [E1c-F1-05]}
- {map: utm, language: de, text: "Bitte zum Hörsaal 1C-101 bringen.", goal: [E1a-F1-01]}
- {map: utm, language: zh, text: "送到二楼B区阳台", goal: [E1b-F2-BAL]}
- {map: utm, language: zh, text: "送到 1D-305 房间", goal: []}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte zu Frau Hoffmann im Obergeschoss.", goal: [SBb-F2-06]}
- {map: demo, language: en, text: "Bring it to Lena Hoffmann.", from: SBa-F1-COR, goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到服务器机房，一楼那个", goal: [SBb-F1-UT]}
- {map: demo, language: en, text: "Drop the milk in the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: de, text: "Bitte zum Labor für Mensch-Roboter-Interaktion.", goal: [SBc-F2-06]}
- {map: demo, language: mixed, text: "送到 Mei Chen 楼上的 office", from: SBb-F1-COR, goal: [SBc-F2-07]}
- {map: demo, language: en, text: "Take it to the nearest washroom.", from: SBc-F2-COR, goal: [SBc-F2-04]}
- {map: demo, language: de, text: "Bitte in die Bibliothek bringen.", goal: []}
- {map: demo, language: mixed, text: "2C208 storage room 放一下", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Drop this at Tomas Herrera's office.", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到打印室", goal: []}
- {map: demo, language: de, text: "Zum Netzwerklabor im ersten Stock, bitte.", goal: [SBc-F2-02]}
- {map: demo, language: zh, text: "送到一楼B区的会议室", goal: [SBb-F1-03]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到 B区那边的开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "送到 E1d-F1-14 湿实验室", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: mixed, text: "送去 E1c-F1-05 teaching lab", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到会议室", goal: ["会议室"]}
- {map: cad, language: en, text: "Bring this to the women's restroom in D sector.", goal: ["女卫生间"]}
- {map: cad, language: zh, text: "把毛巾送到淋浴间", goal: ["淋浴"]}
- {map: cad, language: zh, text: "送到 E2-F1-16 微型教室", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到图书馆", goal: []}
- {map: cad, language: mixed, text: "E1d-F1-11 office 送个快递", goal: ["E1d-F1-11 办公室"]}
- {map: cad, language: en, text: "Take it to the dry test lab E1d-F1-O6.", goal: ["E1d-F1-06 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到三楼的办公室", goal: []}
- {map: cad, language: zh, text: "送到理论与计算研究室 E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
