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
