# Blind test2 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Tom Kneip.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: zh, text: "把这箱传感器送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: mixed, text: "送到1d103a 给 Sören", goal: [E1d-F1-08]}
- {map: paper, language: en, text: "Take these handouts to the VIP conference room on the second floor.", goal: [E1b-F2-12]}
- {map: paper, language: zh, text: "请送到1D-201会议室", goal: [E1d-F2-07]}
- {map: paper, language: en, text: "deliver to Fujing Xei in 1B-206 pls", goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "送到机器人实训实验室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Take this to the cafeteria on the 3rd floor.", goal: []}
- {map: paper, language: mixed, text: "帮我把咖啡送到 Jiajie Zhang 办公室", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "送到楼下的贵宾会议室", from: E1b-F2-COR-01, goal: [E1b-F1-12]}
- {map: paper, language: en, text: "room 1A 209 please", goal: [E1c-F2-05]}
- {map: paper, language: zh, text: "送到B区二楼的教室，随便哪间都行", goal: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]}
- {map: paper, language: mixed, text: "送到 Prof. Wang Hao 的办公室", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "送到 1A-106", goal: [E1c-F1-08]}
- {map: utm, language: en, text: "Bring the box to Soeren Schwertfeger's office upstairs.", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: utm, language: mixed, text: "把样品送到一楼 Mars Lab (1D-105)", goal: [E1d-F1-13]}
- {map: utm, language: en, text: "Go to the meeting room of the D sector on the ground floor.", goal: [E1d-F1-07]}
- {map: utm, language: zh, text: "送到1B-103教室", goal: [E1b-F1-09]}
- {map: utm, language: zh, text: "把药送到校医院", goal: []}
- {map: utm, language: en, text: "Deliver to Tom Kneip, 2nd floor", goal: [E1b-F2-07]}
- {map: utm, language: mixed, text: "1c-201 lecture hall 送一箱矿泉水", goal: [E1a-F2-01]}
- {map: utm, language: en, text: "bring it to classroom 1B 207", goal: [E1b-F2-11]}
- {map: utm, language: zh, text: "送到五楼502室", goal: []}
- {map: utm, language: zh, text: "把横幅送到一楼大厅", goal: [E1-F1-COR-01]}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte zu Lena Hoffmann im zweiten Stock bringen.", goal: [SBb-F2-06]}
- {map: demo, language: mixed, text: "送到 Ravi Menon 楼下的办公室", from: SBb-F2-COR, goal: [SBa-F1-02]}
- {map: demo, language: en, text: "Take it to the networking lab", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Paket fuer Tomas Herrera (1C-103)", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到服务器机房", goal: [SBb-F1-UT, SBb-F2-UT]}
- {map: demo, language: mixed, text: "把牛奶放到 kitchen 厨房", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "bring this to the nearest washroom", from: SBa-F1-COR, goal: [SBa-F1-05]}
- {map: demo, language: zh, text: "送到2B-207嵌入式实验室", goal: [SBb-F2-07]}
- {map: demo, language: en, text: "Deliver to Prof. Zhang Wei's office", goal: []}
- {map: demo, language: de, text: "Bring das bitte in die Cafeteria im dritten Stock.", goal: []}
- {map: demo, language: mixed, text: "送给 Akiko Sato，她在一楼", goal: [SBa-F1-04]}
- {map: demo, language: en, text: "drop this off in the main hall", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "送到人机交互实验室 (HRI lab)", goal: [SBc-F2-06]}
- {map: demo, language: zh, text: "去楼上的会议室", from: SBa-F1-COR, goal: [SBa-F2-03, SBb-F2-03]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到E1b理论与计算研究室那边的开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "把投影仪送到报告厅", goal: [E1a-F1-01 报告厅（363人）]}
- {map: cad, language: mixed, text: "送到 E1d-F1-13 wet lab", goal: [测试实验研究室（湿） E1d-F1-13]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: zh, text: "去淋浴间", goal: [淋浴]}
- {map: cad, language: en, text: "Take this to teaching lab E1c-F1-05.", goal: [E1c-F1-05 教学实验室]}
- {map: cad, language: zh, text: "送到三楼的E1d-F3-01", goal: []}
- {map: cad, language: zh, text: "送到E2-F1-09微型教室", goal: [E2-F1-09 微型教室]}
- {map: cad, language: en, text: "bring it to office E1d-F1-11", goal: [E1d-F1-11 办公室]}
- {map: cad, language: zh, text: "送到E1b-F1-07理论计算研究室", goal: [E1b-F1-07 理论与计算研究室]}
- {map: cad, language: en, text: "Bring this to the library.", goal: []}
- {map: cad, language: zh, text: "送到阳台", goal: [阳台]}
- {map: cad, language: en, text: "Take these spare filters to the E1d-F1-02 air-conditioning plant room", goal: [E1d-F1-02 空调机房]}
- {map: cad, language: mixed, text: "把示波器送到教学实验室, any one is fine", goal: ["-43", "-61", E1c-F1-01 教学实验室, E1c-F1-05 教学实验室, E1c-F1-06 教学实验室, E1c-F1-08 教学实验室]}
