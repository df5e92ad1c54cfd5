# Blind test17 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please take this parcel to Tom Kneip's office on the first floor.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "把这箱资料送到 1D-201 会议室", goal: [E1d-F2-07]}
- {map: paper, language: de, text: "Bitte bring das Paket zu Sören Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: mixed, text: "帮我送个 package 到二楼的 Mars Lab", goal: [E1d-F2-13]}
- {map: paper, language: zh, text: "送到楼上的贵宾会议室", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: en, text: "Deliver the toner to room 1B204", goal: [E1b-F2-03]}
- {map: paper, language: en, text: "Bring the coffee to the cafeteria on 2F", goal: []}
- {map: paper, language: mixed, text: "把这个盒子送去 robotics training lab", goal: [E1c-F1-08]}
- {map: paper, language: zh, text: "送到隔壁的1D-106", from: E1d-F1-04, goal: [E1d-F1-05]}
- {map: paper, language: de, text: "Lieferung an Raum 1A-205, bitte.", goal: [E1c-F2-03]}
- {map: paper, language: zh, text: "送到 Fujing Xie 老师办公室", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: mixed, text: "Please deliver to 1C-101 那个大房间", goal: [E1a-F1-01]}
- {map: paper, language: en, text: "Drop these chalk boxes in any classroom on the second floor.", goal: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]}
- {map: paper, language: zh, text: "送到三楼的 1D-305", goal: []}
- {map: paper, language: zh, text: "请把这台服务器送到机房", goal: []}
- {map: paper, language: en, text: "Drop this at the gym", goal: []}
- {map: utm, language: zh, text: "把快递送到 1A-103", goal: [E1c-F1-02]}
- {map: utm, language: en, text: "Deliver to the D sector main corridor on the first floor", goal: [E1d-F1-COR-01]}
- {map: utm, language: de, text: "Bitte zum Aufzug E1-P1 bringen", goal: [E1-P1]}
- {map: utm, language: mixed, text: "送去二楼 lobby", goal: [E1-F2-COR-01]}
- {map: utm, language: zh, text: "送到Tom Kneip二楼的办公室", goal: [E1b-F2-07]}
- {map: utm, language: en, text: "Take it to room 1B 105", goal: [E1b-F1-10]}
- {map: utm, language: zh, text: "送到图书馆", goal: []}
- {map: utm, language: de, text: "Bring das bitte ins Büro von Frau Xie im Erdgeschoss", goal: [E1b-F1-04]}
- {map: utm, language: en, text: "Deliver this to the D-sector meeting room downstairs", from: E1d-F2-COR-01, goal: [E1d-F1-07]}
- {map: utm, language: mixed, text: "把这个送到 1D-103.E please", goal: [E1d-F1-12]}
- {map: utm, language: zh, text: "送到四号楼的实验室", goal: []}
- {map: demo, language: en, text: "Bring this to Lena Hoffmann", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte zum Büro von Jonas Weber", goal: [SBb-F1-04]}
- {map: demo, language: zh, text: "送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: mixed, text: "把 parcel 放到 kitchen", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Deliver to the computer vision lab", goal: [SBc-F1-06]}
- {map: demo, language: de, text: "Bitte ins Lager im 2. Stock", goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Take the box to Tomas Herrera's office", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到楼上的会议室", from: SBa-F1-COR, goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "Deliver to the library", goal: []}
- {map: demo, language: mixed, text: "送到 HRI lab 那边", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "送到 Mei Chen 二楼办公室", goal: [SBc-F2-07]}
- {map: demo, language: de, text: "Bring das zu Herrn Müller", goal: []}
- {map: demo, language: en, text: "Bring it to room 2A 204", goal: [SBa-F2-04]}
- {map: demo, language: en, text: "Take this to the third floor washroom", goal: []}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to the meeting room", goal: ["会议室"]}
- {map: cad, language: zh, text: "帮我放到开水间", goal: ["开水间"]}
- {map: cad, language: mixed, text: "Take it to E1d-F1-13 湿实验室", goal: ["测试实验研究室（湿） E1d-F1-13"]}
- {map: cad, language: de, text: "Bitte zum Büro E1d-F1-10", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: zh, text: "送到 E2-F1-09 微型教室", goal: ["E2-F1-09 微型教室"]}
- {map: cad, language: en, text: "Bring to the shower room", goal: ["淋浴"]}
- {map: cad, language: zh, text: "送到 E1cF1-05 教学实验室", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: en, text: "Deliver to Soeren Schwertfeger's office", goal: []}
- {map: cad, language: zh, text: "送到二楼的会议室", goal: []}
- {map: cad, language: mixed, text: "送到 balcony (阳台)", goal: ["阳台"]}
- {map: cad, language: de, text: "Bitte in den Raum E2-F1-06", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: en, text: "Bring to room E2-F1-04", goal: ["E2-F1-05 E2-F1-04 微型教室 微型教室"]}
- {map: cad, language: zh, text: "送到体育馆", goal: []}
