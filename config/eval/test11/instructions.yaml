# Blind test11 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Sören Schwertfeger's office on the second floor.", from: E1d-F1-COR-01, goal: [E1d-F2-08]}
- {map: paper, language: zh, text: "把这箱样品送到 Mars 实验室", goal: [E1d-F1-13, E1d-F2-13]}
- {map: paper, language: zh, text: "送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "take these forms to room 1b-106 pls", goal: [E1b-F1-04]}
- {map: paper, language: mixed, text: "帮我把 poster 送去 1D201 meeting room", goal: [E1d-F2-07]}
- {map: paper, language: de, text: "Bitte bring das Paket zu Herrn Kneip, sein Büro ist im Erdgeschoss.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "送到一楼的 VIP 会议室", goal: [E1b-F1-12]}
- {map: paper, language: en, text: "Deliver the batteries to the robotics training lab.", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Bring the keys to the gym on the third floor.", goal: []}
- {map: paper, language: zh, text: "把咖啡送到张佳杰老师那里", goal: [E1b-F1-06]}
- {map: paper, language: mixed, text: "麻烦送到 Fujing Xie 的 office，二楼那间", goal: [E1b-F2-04]}
- {map: paper, language: en, text: "Please drop this off in room 1A-211.", goal: [E1c-F2-06]}
- {map: paper, language: de, text: "Bitte zu Prof. Schwertfeger bringen, er sitzt unten.", from: E1d-F2-COR-01, goal: [E1d-F1-08]}
- {map: paper, language: en, text: "Bring this to room 1D-209.", goal: []}
- {map: paper, language: zh, text: "送到 1D-103C", goal: [E1d-F1-10]}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "送到二楼大厅", goal: [E1-F2-COR-01]}
- {map: utm, language: en, text: "Bring the toolbox to the balcony upstairs.", from: E1b-F1-COR-01, goal: [E1b-F2-BAL]}
- {map: utm, language: zh, text: "送到 1C-101", goal: [E1a-F1-01]}
- {map: utm, language: en, text: "Bring this to room 1D-103 E", goal: [E1d-F1-12]}
- {map: utm, language: zh, text: "请送到 Tom Knepi 老师的办公室", goal: [E1b-F1-07, E1b-F2-07]}
- {map: utm, language: mixed, text: "帮忙把 charger 拿到一楼 C 区 main corridor", goal: [E1c-F1-COR-01]}
- {map: utm, language: en, text: "Deliver the lunch boxes to the cafeteria.", goal: []}
- {map: utm, language: zh, text: "送到 B 区二楼 1B-208", goal: [E1b-F2-05]}
- {map: utm, language: en, text: "Take it to classroom 1B-107.", goal: [E1b-F1-11]}
- {map: utm, language: zh, text: "送到楼下的会议室", from: E1d-F2-COR-01, goal: [E1d-F1-07, E1b-F1-12]}
- {map: utm, language: zh, text: "送到三楼服务器机房", goal: []}
- {map: utm, language: mixed, text: "送去 Jiajie Zhang 的 office 1B-110", goal: [E1b-F1-06]}
# ---------------------------------------------------------------- demo
- {map: demo, language: en, text: "Bring this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: de, text: "Bitte zu Frau Hoffmann im ersten Stock bringen.", goal: [SBb-F2-06]}
- {map: demo, language: en, text: "Bring the soap refills to the nearest washroom.", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: zh, text: "送到厨房", goal: [SBc-F1-08]}
- {map: demo, language: mixed, text: "把这个 HDD 送到 2 楼 server room", goal: [SBb-F2-UT]}
- {map: demo, language: de, text: "Bring das bitte ins Computer-Vision-Labor.", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "Take this to Tomas Herera", goal: [SBc-F1-03]}
- {map: demo, language: zh, text: "送到楼上的储藏室", from: SBc-F1-COR, goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Deliver to room 2B-207", goal: [SBb-F2-07]}
- {map: demo, language: de, text: "Bitte in die Cafeteria im 3. OG.", goal: []}
- {map: demo, language: en, text: "Please bring the printouts to the print room on floor 2.", goal: []}
- {map: demo, language: mixed, text: "送到 main hall 就行", goal: [SB-F1-LOBBY]}
- {map: demo, language: de, text: "Paket für Jonas Weber, bitte.", goal: [SBb-F1-04]}
- {map: demo, language: en, text: "take this to the classroom downstairs", from: SBa-F2-COR, goal: [SBa-F1-08]}
- {map: demo, language: zh, text: "把文件送到二楼 B 区的会议室", goal: [SBb-F2-03]}
- {map: demo, language: zh, text: "送到人机交互实验室", goal: [SBc-F2-06]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把这个送到开水间", goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-14 wet lab", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "送到 E1d-F1-05 干实验室", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到会议室", goal: ["会议室"]}
- {map: cad, language: zh, text: "把毛巾放到淋浴间", goal: ["淋浴"]}
- {map: cad, language: en, text: "Bring it to micro classroom E2-F1-16.", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到女卫生间", goal: ["女卫生间", "-63", "-48"]}
- {map: cad, language: zh, text: "送到 E1d-F1-09 办公室", goal: ["办公室 E1d-F1-09"]}
- {map: cad, language: zh, text: "送到三楼的图书馆", goal: []}
- {map: cad, language: zh, text: "送到阳台", goal: ["阳台"]}
- {map: cad, language: mixed, text: "送去 E1b-F1-O8 理论计算室 thx", goal: ["E1b-F1-08 理论与计算研究室"]}
- {map: cad, language: zh, text: "送到 B 区理论与计算研究室旁边的开水间", goal: ["-7"]}
- {map: cad, language: zh, text: "送到 E1d-F1-20 实验室", goal: []}
- {map: cad, language: en, text: "Take the samples to the wet lab E1d-F1-13.", goal: ["测试实验研究室（湿） E1d-F1-13"]}
