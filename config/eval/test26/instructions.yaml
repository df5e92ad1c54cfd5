# Blind test26 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to room 1B-106.", goal: [E1b-F1-04]}
- {map: paper, language: zh, text: "把这个快递送到Soeren老师的办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: de, text: "Bitte bring die Unterlagen in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把咖啡送到 Mars Lab 楼上那间", from: E1d-F1-COR-01, goal: [E1d-F2-13]}
- {map: paper, language: en, text: "take this to 1D103B pls", goal: [E1d-F1-09]}
- {map: paper, language: zh, text: "送到机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Deliver the toner to the printer room on the 3rd floor.", goal: []}
- {map: paper, language: zh, text: "送去一楼D区的会议室", goal: [E1d-F1-07]}
- {map: paper, language: de, text: "Paket für Tom Kneip, bitte in sein Büro.", goal: [E1b-F1-07, E1b-F2-07]}
- {map: paper, language: en, text: "bring it to room 1A-208", goal: [E1c-F2-09]}
- {map: paper, language: mixed, text: "Please 送到 Jiajie Zhang 的 office, thanks", goal: [E1b-F1-06]}
- {map: paper, language: en, text: "Can you drop this at the cafeteria?", goal: []}
- {map: paper, language: zh, text: "送到1C-201", goal: [E1a-F2-01]}
- {map: paper, language: en, text: "Bring the keys to the classroom next door.", from: E1b-F1-09, goal: [E1b-F1-08, E1b-F1-10]}
- {map: paper, language: de, text: "Bring das bitte zu Fujing Xie ins Büro im Obergeschoss.", goal: [E1b-F2-04]}
- {map: utm, language: en, text: "Deliver this to the D sector meeting room upstairs.", from: E1d-F1-COR-01, goal: [E1d-F2-07]}
- {map: utm, language: zh, text: "送到索伦老师办公室（Schwertfeger）", goal: [E1d-F1-08, E1d-F2-08]}
- {map: utm, language: mixed, text: "把 lunch box 送到 1B 112", goal: [E1b-F1-07]}
- {map: utm, language: de, text: "Bitte zum Raum 1D-207.", goal: [E1d-F2-14]}
- {map: utm, language: en, text: "Take this to the gym.", goal: []}
- {map: utm, language: zh, text: "送到二楼的VIP会议室", goal: [E1b-F2-12]}
- {map: utm, language: en, text: "bring it to the mars lab on the ground floor", goal: [E1d-F1-13]}
- {map: utm, language: zh, text: "送去食堂", goal: []}
- {map: utm, language: de, text: "Lieferung an Zimmer 1A-113", goal: []}
- {map: utm, language: mixed, text: "送到 room 1D-103.C 谢谢", goal: [E1d-F1-10]}
- {map: demo, language: en, text: "Please take this to Lena Hoffmann.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的服务器机房", goal: [SBb-F2-UT]}
- {map: demo, language: de, text: "Bitte ins Computer-Vision-Labor bringen.", goal: [SBc-F1-06]}
- {map: demo, language: mixed, text: "送到 kitchen 谢谢", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Bring the chairs to the storage room on the ground floor.", goal: []}
- {map: demo, language: zh, text: "把文件送到Akiko的办公室", goal: [SBa-F1-04, SBb-F2-09]}
- {map: demo, language: en, text: "Deliver to room 2B207", goal: [SBb-F2-07]}
- {map: demo, language: de, text: "Bring das Paket zum Besprechungsraum im B-Bereich, Erdgeschoss.", goal: [SBb-F1-03]}
- {map: demo, language: zh, text: "送到大厅", goal: [SB-F1-LOBBY]}
- {map: demo, language: en, text: "Drop this at the meeting room downstairs.", from: SBa-F2-COR, goal: [SBa-F1-03, SBb-F1-03]}
- {map: demo, language: mixed, text: "please 送到 Priya 的办公室 1C-101", goal: [SBc-F1-01]}
- {map: demo, language: en, text: "Take the flowers to the cafeteria on the 3rd floor.", goal: []}
- {map: demo, language: zh, text: "送到王教授办公室", goal: []}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Deliver to the wet test lab E1d-F1-14.", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: zh, text: "送到 E1d-F1-10 办公室", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: mixed, text: "送到 D区 meeting room 会议室", goal: ["会议室"]}
- {map: cad, language: en, text: "Deliver to the gym reception.", goal: []}
- {map: cad, language: de, text: "Bitte zum Mikroklassenzimmer E2-F1-17.", goal: ["E2-F1-17 微型教室"]}
- {map: cad, language: zh, text: "送到理论与计算研究室E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: en, text: "bring this to the lecture hall", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: zh, text: "送到二楼会议室", goal: []}
- {map: cad, language: mixed, text: "把 sample 送到干实验室 E1d-F1-05", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: de, text: "Bring den Schlüssel zum Raum E1c-F1-09.", goal: [E1c-F1-09]}
- {map: cad, language: en, text: "Take it to the shower room", goal: ["淋浴"]}
