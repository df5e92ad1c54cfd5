# Dev split: written without reading the rules; the rules are tuned on it.
# goal: acceptable goal areas (names, or way ids where a name is ambiguous); [] = nothing matches, refuse.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
# ---------------------------------------------------------------- paper
- {map: paper, language: en, text: "Please bring this parcel to Prof. Schwertfeger.", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: zh, text: "把这份文件送到楼上的 Mars Lab", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: mixed, text: "送到 1B-110，给 Zhang Jiajie", goal: [E1b-F1-06]}
- {map: paper, language: zh, text: "去二楼的VIP会议室", goal: [E1b-F2-12]}
- {map: paper, language: en, text: "take the coffee to room 1D-203B pls", goal: [E1d-F2-09]}
- {map: paper, language: zh, text: "把毛巾送到健身房", goal: []}
- {map: paper, language: en, text: "Bring the box downstairs to Fujing Xie.", from: E1b-F2-COR-01, goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "送到机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Deliver this to the meeting room on the ground floor of the D sector.", goal: [E1d-F1-07]}
- {map: paper, language: mixed, text: "帮我把 adapter 送到 Tom Kneip 一楼的办公室", goal: [E1b-F1-07]}
- {map: paper, language: en, text: "Bring this to room 3D-301 on the third floor.", goal: []}
# ---------------------------------------------------------------- utm
- {map: utm, language: zh, text: "送到 1A-208", goal: [E1c-F2-09]}
- {map: utm, language: en, text: "Bring it to room 1C-101.", goal: [E1a-F1-01]}
- {map: utm, language: zh, text: "送到楼下大厅", from: E1c-F2-COR-01, goal: [E1-F1-COR-01]}
- {map: utm, language: en, text: "Deliver this to Soren Schwertfegers office on the 2nd floor", goal: [E1d-F2-08]}
- {map: utm, language: zh, text: "送到教室 1B-205", goal: [E1b-F2-10]}
- {map: utm, language: en, text: "please drop the towels at the shower room upstairs", from: E1b-F1-COR-01, goal: [E1b-F2-SHOWER]}
- {map: utm, language: zh, text: "送到王磊老师办公室", goal: []}
- {map: utm, language: mixed, text: "这个送去 Mars Lab", goal: [E1d-F1-13, E1d-F2-13]}
# ---------------------------------------------------------------- demo
- {map: demo, language: de, text: "Bitte bring das Paket zu Lena Hoffmann in den zweiten Stock.", goal: [SBb-F2-06]}
- {map: demo, language: en, text: "Take this to Ravi Menon.", goal: [SBa-F1-02, SBb-F2-08]}
- {map: demo, language: zh, text: "把牛奶送到厨房", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "nearest washroom please", from: SBc-F1-COR, goal: [SBc-F1-04]}
- {map: demo, language: de, text: "Zum Serverraum im Erdgeschoss, bitte.", goal: [SBb-F1-UT]}
- {map: demo, language: zh, text: "把这些样品送到计算机视觉实验室", goal: [SBc-F1-06]}
- {map: demo, language: en, text: "deliver to Tomas Herera", goal: [SBc-F1-03]}
- {map: demo, language: mixed, text: "送去 2C-208 storage room", goal: [SBc-F2-08]}
- {map: demo, language: de, text: "Bring das bitte in die Cafeteria im 3. Stock.", goal: []}
- {map: demo, language: zh, text: "送到楼上的会议室", from: SBa-F1-COR, goal: [SBa-F2-03, SBb-F2-03]}
- {map: demo, language: en, text: "Bring the visitor badges to the main hall.", goal: [SB-F1-LOBBY]}
- {map: demo, language: zh, text: "把合同送给 Elif Yilmaz", goal: [SBc-F1-05]}
# ---------------------------------------------------------------- cad
- {map: cad, language: zh, text: "请把水壶送到E2那边的开水间", goal: ["-1"]}
- {map: cad, language: zh, text: "送到开水间", from: E1b-F1-05, goal: ["-1", "-7"]}
- {map: cad, language: zh, text: "把话筒送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到 E2-F1-06 微型教室", goal: ["E2-F1-07 E2-F1-06 微型教室"]}
- {map: cad, language: zh, text: "送到会议室", goal: [会议室]}
- {map: cad, language: mixed, text: "把 samples 送到湿实验室 E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "把换洗衣服送到淋浴间", goal: [淋浴]}
- {map: cad, language: zh, text: "送去图书馆", goal: []}
- {map: cad, language: en, text: "Bring this to E1d-F1-03, the dry test lab.", goal: ["E1d-F1-03 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到E1c-F1-5教学实验室", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: en, text: "Take it to room E1b-F1-09.", goal: []}
- {map: cad, language: zh, text: "送到 E1c-F1-06 隔壁那间没编号的教学实验室", goal: ["-61"]}
