# Blind test4 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# paper
- {map: paper, language: en, text: "Please bring this package to Sören Schwertfeger's office on the ground floor.", goal: [E1d-F1-08]}
- {map: paper, language: zh, text: "把这份文件送到 Fujing Xie 二楼的办公室", goal: [E1b-F2-04]}
- {map: paper, language: mixed, text: "帮我把 poster 送去 1b 109 VIP room", goal: [E1b-F1-12]}
- {map: paper, language: zh, text: "送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Drop the chairs at the D sector meeting room downstairs.", from: E1d-F2-COR-01, goal: [E1d-F1-07]}
- {map: paper, language: zh, text: "请送到机器人实训实验室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Take these markers to room 1A-2O9 (second floor, C sector).", goal: [E1c-F2-05]}
- {map: paper, language: mixed, text: "把快递送到 Tom Kneip 的 office，一楼那间", goal: [E1b-F1-07]}
- {map: paper, language: en, text: "Bring the coffee to the cafeteria on the third floor.", goal: []}
- {map: paper, language: zh, text: "送到 1D-103.C", goal: [E1d-F1-10]}
# utm
- {map: utm, language: zh, text: "把这箱书送到张佳杰老师办公室", goal: [E1b-F1-06]}
- {map: utm, language: en, text: "Deliver to the VIP conference room upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: utm, language: mixed, text: "请送到一楼 lobby", goal: [E1-F1-COR-01]}
- {map: utm, language: zh, text: "送到 1D-207", goal: [E1d-F2-14]}
- {map: utm, language: en, text: "Bring the projector to room 1C-101.", goal: [E1a-F1-01]}
- {map: utm, language: zh, text: "把这个送到 1B 二零五 教室", goal: [E1b-F2-10]}
- {map: utm, language: en, text: "Take this to Prof. Kneip, 2nd floor.", goal: [E1b-F2-07]}
- {map: utm, language: zh, text: "送到游泳馆", goal: []}
- {map: utm, language: mixed, text: "send to the D区 meeting room on this floor", from: E1d-F2-COR-02, goal: [E1d-F2-07]}
# demo
- {map: demo, language: en, text: "Bring this to Akiko Sato.", goal: [SBa-F1-04, SBb-F2-09]}
- {map: demo, language: en, text: "Bring this to Akiko Sato's office upstairs.", from: SBa-F1-COR, goal: [SBb-F2-09]}
- {map: demo, language: de, text: "Bitte das Paket zu Herrn Herrera bringen.", goal: [SBc-F1-03]}
- {map: demo, language: de, text: "Bring die Kiste ins Labor fuer Mensch-Roboter-Interaktion.", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "把这个送到服务器机房", goal: [SBb-F1-UT, SBb-F2-UT]}
- {map: demo, language: zh, text: "送到二楼的服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: mixed, text: "帮忙送到最近的 washroom", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: en, text: "Deliver to the kitchen.", goal: [SBc-F1-08]}
- {map: demo, language: zh, text: "送到 Mei Chen 二楼办公室", goal: [SBc-F2-07]}
- {map: demo, language: de, text: "Bitte in die Tiefgarage bringen.", goal: []}
- {map: demo, language: en, text: "Take the toner to room 2b-2O7, the embeded systems lab.", goal: [SBb-F2-07]}
- {map: demo, language: mixed, text: "请送到 main hall", goal: [SB-F1-LOBBY]}
# cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: zh, text: "把样品送到 E1d-F1-14 湿实验室", goal: [测试实验研究室（湿） E1d-F1-14]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: mixed, text: "帮我送到 E1c-F1-05 teaching lab", goal: [E1c-F1-05 教学实验室]}
- {map: cad, language: zh, text: "送到 E2-F1-16 微型教室", goal: [E2-F1-16 微型教室]}
- {map: cad, language: zh, text: "把这箱纸送到 E1d-F1-12 办公室", goal: [办公室 E1d-F1-12]}
- {map: cad, language: en, text: "Bring this to the E1d-F1-04 dry test lab.", goal: [E1d-F1-04 测试实验研究室（干）]}
- {map: cad, language: zh, text: "送到二楼的开水间", goal: []}
- {map: cad, language: zh, text: "送到淋浴间", goal: [淋浴]}
- {map: cad, language: zh, text: "送到食堂", goal: []}
