# Blind test9 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring these documents to Prof. Schwertfeger's office on the ground floor.", goal: [E1d-F1-08]}
- {map: paper, language: zh, text: "帮我把这个快递送到 Mars Lab 二楼那间。", goal: [E1d-F2-13]}
- {map: paper, language: mixed, text: "把这个 box 送去 1B-112，谢谢", goal: [E1b-F1-07]}
- {map: paper, language: en, text: "deliver to room 1d-203b pls", goal: [E1d-F2-09]}
- {map: paper, language: zh, text: "送到楼上 Tom Kneip 老师的办公室", from: E1b-F1-COR-01, goal: [E1b-F2-07]}
- {map: paper, language: de, text: "Bitte bring das Paket in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: en, text: "Take the coffee pot to the meeting room on the second floor.", goal: [E1d-F2-07, E1b-F2-12]}
- {map: paper, language: zh, text: "请把外卖送到三楼的休息室", goal: []}
- {map: paper, language: en, text: "Drop this off at the gym reception, please.", goal: []}
- {map: paper, language: zh, text: "送到 Xie Fujing 老师那里", goal: [E1b-F1-04, E1b-F2-04]}
- {map: paper, language: de, text: "Bring das bitte zu Herrn Zhang Jiajie, Raum 1B-110.", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Bring the projector remote to classroom 1B-205.", goal: [E1b-F2-10]}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "把这盒零件送到机器人实训实验室", goal: [E1c-F1-08]}
- {map: utm, language: en, text: "Take this down to the Mars Lab downstairs.", from: E1d-F2-COR-01, goal: [E1d-F1-13]}
- {map: utm, language: mixed, text: "送到 1A-211 room 就行", goal: [E1c-F2-06]}
- {map: utm, language: en, text: "For Soren Schwertfeger, room 1D 203 A", goal: [E1d-F2-08]}
- {map: utm, language: zh, text: "帮忙送到校医院", goal: []}
- {map: utm, language: en, text: "Bring it to the lecture hall 1C-201.", goal: [E1a-F2-01]}
- {map: utm, language: zh, text: "送到二楼的VIP会议室", goal: [E1b-F2-12]}
- {map: utm, language: en, text: "Please deliver this to the mail room in building E3.", goal: []}
- {map: utm, language: zh, text: "送到1D-104", goal: [E1d-F1-04]}
- {map: utm, language: mixed, text: "pls send to 1b-2O4 (B区二楼)", goal: [E1b-F2-03]}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Take this to Jonas Weber.", goal: [SBb-F1-04]}
- {map: demo, language: de, text: "Bitte bring das zu Frau Lindqvist ins Obergeschoss.", goal: [SBc-F2-03]}
- {map: demo, language: zh, text: "送到一楼的厨房", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Bring the soap refill to the nearest washroom.", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: zh, text: "把这个交给 Ravi Menon，他在楼下", from: SBb-F2-COR, goal: [SBa-F1-02]}
- {map: demo, language: mixed, text: "送到 networking lab 2C-202", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bring die Unterlagen ins Büro von Tomas Herrera.", goal: [SBc-F1-03]}
- {map: demo, language: en, text: "deliver to room 2-B-207", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Bring this to the cafeteria on the third floor.", goal: []}
- {map: demo, language: zh, text: "送到二楼的会议室", goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: de, text: "Bitte zum Büro von Herrn Müller bringen.", goal: []}
- {map: demo, language: en, text: "Bring this to the main hall.", goal: [SB-F1-LOBBY]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把样品送到湿实验室 E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "把水壶送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到 B 区理论与计算研究室旁边那个开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "把这些资料送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: mixed, text: "bring 这个 to E2-F1-16 微型教室", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到会议室", goal: ["会议室"]}
- {map: cad, language: zh, text: "送到E1d-F1-O9办公室", goal: ["办公室 E1d-F1-09"]}
- {map: cad, language: zh, text: "送到三楼的图书馆", goal: []}
- {map: cad, language: en, text: "Please take this to the accessible toilet.", goal: ["残卫 清洁间"]}
- {map: cad, language: zh, text: "送到E1d-F1-04的干实验室", goal: ["E1d-F1-04 测试实验研究室（干）"]}
- {map: cad, language: en, text: "Bring it to micro classroom E2-F1-06.", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
