# Blind test15 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
instructions:
- {map: paper, language: en, text: "Please bring this parcel to room 1B-112.", goal: [E1b-F1-07]}
- {map: paper, language: zh, text: "把这箱文件送到 Soeren Schwertfeger 老师的办公室", goal: [E1d-F1-08, E1d-F2-08]}
- {map: paper, language: de, text: "Bitte bring das Paket in den VIP-Konferenzraum im Erdgeschoss.", goal: [E1b-F1-12]}
- {map: paper, language: mixed, text: "帮我把这个送到 Mars Lab on the 2nd floor，谢谢", goal: [E1d-F2-13]}
- {map: paper, language: en, text: "Take this lunch box to the cafeteria, please.", goal: []}
- {map: paper, language: zh, text: "送到楼上的VIP会议室", from: E1b-F1-COR-01, goal: [E1b-F2-12]}
- {map: paper, language: en, text: "bring the coffee to Tom Kenip's office on the first floor", goal: [E1b-F1-07]}
- {map: paper, language: de, text: "Lieferung für Fujing Xie, ihr Büro im Obergeschoss.", goal: [E1b-F2-04]}
- {map: paper, language: zh, text: "把这台机械臂送到机器人实训室", goal: [E1c-F1-08]}
- {map: paper, language: en, text: "Bring the printer paper to room 1A-109.", goal: [E1c-F1-05]}
- {map: paper, language: mixed, text: "song dao 1D103.B, xiexie", goal: [E1d-F1-09]}
- {map: paper, language: zh, text: "送到三楼的 1D-301 房间", goal: []}
- {map: paper, language: en, text: "Drop this off at the library front desk.", goal: []}
- {map: paper, language: de, text: "Bring bitte die Unterlagen in den Hörsaal 1C-101.", goal: [E1a-F1-01]}
- {map: paper, language: en, text: "Take these handouts to the classroom next door.", from: E1b-F1-09, goal: [E1b-F1-08, E1b-F1-10]}
- {map: utm, language: zh, text: "把快递送到 1D-201 会议室", goal: [E1d-F2-07]}
- {map: utm, language: en, text: "Please deliver this to Jiajie Zhang.", goal: [E1b-F1-06]}
- {map: utm, language: de, text: "Bitte zum Büro von Tom Kneip im Obergeschoss.", goal: [E1b-F2-07]}
- {map: utm, language: mixed, text: "送到 1B205 classroom", goal: [E1b-F2-10]}
- {map: utm, language: en, text: "Bring the backup disks to the server room.", goal: []}
- {map: utm, language: zh, text: "送到楼下的 Mars Lab", from: E1d-F2-COR-01, goal: [E1d-F1-13]}
- {map: utm, language: en, text: "Deliver the flowers to 1D 205", goal: [E1d-F2-13]}
- {map: utm, language: zh, text: "送到E3楼二楼的实验室", goal: []}
- {map: utm, language: mixed, text: "Package for 1D-103.A, Prof. Schwertfeger 的办公室", goal: [E1d-F1-08]}
- {map: utm, language: de, text: "Bring das zum Raum 1A-111.", goal: [E1c-F1-06]}
- {map: demo, language: en, text: "Take this to Lena Hoffmann's office.", goal: [SBa-F1-01, SBb-F2-06]}
- {map: demo, language: zh, text: "送到二楼的网络实验室", goal: [SBc-F2-02]}
- {map: demo, language: de, text: "Bitte in die Küche bringen.", goal: [SBc-F1-08]}
- {map: demo, language: en, text: "Deliver to the computer vision lab.", goal: [SBc-F1-06]}
- {map: demo, language: mixed, text: "送去 embedded systems lab, 谢谢", goal: [SBb-F2-07]}
- {map: demo, language: zh, text: "送到健身房前台", goal: []}
- {map: demo, language: en, text: "Bring the package to Tomas Herrera.", goal: [SBc-F1-03]}
- {map: demo, language: de, text: "Paket für Jonas Weber", goal: [SBb-F1-04]}
- {map: demo, language: zh, text: "把这个送到楼上的储藏室", from: SBc-F1-COR, goal: [SBc-F2-08]}
- {map: demo, language: en, text: "Please deliver to the cafeteria on the 3rd floor.", goal: []}
- {map: demo, language: zh, text: "送到一楼的会议室", goal: [SBa-F1-03, SBb-F1-03]}
- {map: demo, language: mixed, text: "Bring to 人机交互实验室 please", goal: [SBc-F2-06]}
- {map: demo, language: en, text: "Take this to the main hall.", goal: [SB-F1-LOBBY]}
- {map: cad, language: zh, text: "送到报告厅", goal: ["E1a-F1-01 报告厅（363人）"]}
- {map: cad, language: en, text: "Bring this to the meeting room in the D wing.", goal: ["会议室"]}
- {map: cad, language: de, text: "Bitte zum Büro E1d-F1-10.", goal: ["E1d-F1-10 办公室"]}
- {map: cad, language: mixed, text: "送到 E2-F1-16 micro classroom", goal: ["E2-F1-16 微型教室"]}
- {map: cad, language: zh, text: "送到湿实验室 E1d-F1-14", goal: ["测试实验研究室（湿） E1d-F1-14"]}
- {map: cad, language: en, text: "Please take this to the dean's office.", goal: []}
- {map: cad, language: zh, text: "送到理论与计算研究室 E1b-F1-07", goal: ["E1b-F1-07 理论与计算研究室"]}
- {map: cad, language: de, text: "Bring das bitte in die Cafeteria im dritten Stock.", goal: []}
- {map: cad, language: en, text: "Take the samples to the dry test lab E1d-F1-05.", goal: ["E1d-F1-05 测试实验研究室（干）"]}
- {map: cad, language: zh, text: "送到E1c F1 05 教学实验室", goal: ["E1c-F1-05 教学实验室"]}
- {map: cad, language: mixed, text: "送到 E1d-F1-15 office 谢谢", goal: []}
- {map: cad, language: en, text: "Bring the thermos to the boiling water room.", goal: ["开水间"]}
