# Blind test17 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t17-p01
  map: paper
  category: closure
  language: zh
  send_time: 2026-08-03 10:12
  subject: "【通知】1D-104 地面施工"
  text: |
    各位老师同学好：
    明天（8月4日，周二）9:00-17:00，D区一楼 1D-104 实验室进行环氧地坪施工，期间禁止任何人员及设备进入。
    如有快递请放在D区主走廊靠近电梯的位置，不要放进房间。谢谢配合！
    —— 学院物业
  relevant: true
  hard: [E1d-F1-04]
  soft: []
  window: [2026-08-04 09:00, 2026-08-04 17:00]
- id: t17-p02
  map: paper
  category: renovation
  language: en
  send_time: 2026-08-03 14:05
  subject: "Renovation of VIP conference room 1B-109"
  text: |
    Dear colleagues,

    The VIP conference room 1B-109 (B sector, ground floor) will be renovated
    (new ceiling panels and AV system) from Wednesday 5 August until Friday
    7 August, 18:00. The room is a construction site during this period and must
    not be entered.

    Meetings already booked there have been moved to the VIP conference room
    1B-209 one floor up. The B-sector corridor stays open.

    Best regards,
    SIST General Affairs Office
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-08-05 00:00, 2026-08-07 18:00]
- id: t17-p03
  map: paper
  category: time
  language: mixed
  send_time: 2026-08-04 09:31
  subject: "Update: 1B-109 renovation 推迟一天"
  text: |
    Update from General Affairs: 施工队周三来不了, so the 1B-109 renovation
    starts on Thursday 6 Aug instead. End time 不变，still Friday 18:00.
    周三 1B-109 可以照常使用。
  relevant: true
  before: [t17-p02]
  hard: [E1b-F1-12]
  soft: []
  window: [2026-08-06 00:00, 2026-08-07 18:00]
- id: t17-p04
  map: paper
  category: cleaning
  language: de
  send_time: 2026-08-03 16:40
  subject: "Nassreinigung Hauptflur D-Bereich EG"
  text: |
    Hallo zusammen,
    am Dienstag, 4. August, wird von 6:00 bis 8:00 Uhr der Hauptflur des
    D-Bereichs im Erdgeschoss (E1d-F1-COR-01) nass gereinigt. Der Boden ist in
    dieser Zeit rutschig; bitte wenn möglich einen anderen Weg nehmen.
    Viele Grüße, Hausmeisterei
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-08-04 06:00, 2026-08-04 08:00]
- id: t17-p05
  map: paper
  category: crowd
  language: en
  send_time: 2026-08-04 17:20
  subject: "Make-up exam on Thursday, rooms 1B-201 / 1B-203 / 1B-205"
  text: |
    Hi all,
    the make-up final exam for CS101 takes place on Thursday 6 August,
    13:00-15:30, in classrooms 1B-201, 1B-203 and 1B-205 (B sector, 2nd floor).
    During this time nobody except candidates and invigilators may enter these
    three rooms. Expect lots of students waiting in the 2F B-sector corridor in
    the same period.
    Thanks, Teaching Affairs
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10]
  soft: [E1b-F2-COR-01]
  window: [2026-08-06 13:00, 2026-08-06 15:30]
- id: t17-p06
  map: paper
  category: network
  language: zh
  send_time: 2026-08-04 08:15
  subject: "无线网络改造通知"
  text: |
    信息中心通知：8月5日（周三）10:00-12:00 对 E1c 二楼 1A-201、1A-203、1A-205
    三个房间的无线AP进行更换，期间上述房间Wi-Fi中断，有线网络不受影响。
    给大家带来不便敬请谅解。
  relevant: true
  hard: []
  soft: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  window: [2026-08-05 10:00, 2026-08-05 12:00]
- id: t17-p07
  map: paper
  category: vertical
  language: en
  send_time: 2026-08-04 15:00
  subject: "Lift E1-P2 annual inspection"
  text: |
    Notice: lift E1-P2 in the B sector will be out of service for its annual
    safety inspection on Wednesday 5 August, 08:30-11:30.
    Please use lift E1-P1 next to the lobby or the stairs during this time.
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-08-05 08:30, 2026-08-05 11:30]
- id: t17-p08
  map: paper
  category: end
  language: zh
  send_time: 2026-08-05 10:42
  subject: "E1-P2 电梯已恢复"
  text: |
    B区 E1-P2 电梯年检提前结束，现已恢复正常运行。
  relevant: true
  before: [t17-p07]
  lifted: [E1-P2]
- id: t17-p09
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-08-05 09:00
  subject: "学术报告：面向室内导航的拓扑地图"
  text: |
    报告题目：面向室内导航的拓扑地图表示
    报告人：李博士（某研究院）
    时间：8月6日（周四）14:00-15:30
    地点：D区二楼 1D-201 会议室
    欢迎感兴趣的老师和同学参加，现场提供茶歇。
  relevant: false
- id: t17-p10
  map: paper
  category: foreign
  language: en
  send_time: 2026-08-03 11:30
  subject: "FW: Water supply interruption - SLST building"
  text: |
    ---------- Forwarded message ----------
    From: SLST Facilities
    Subject: Water supply interruption

    Due to pipe repairs, the water supply in the School of Life Science and
    Technology building (all floors) will be interrupted on Tuesday 4 August
    from 09:00 to 15:00. Labs on the 2nd floor corridor there will be closed.
    ---------------------------------------
    FYI only, this does not concern our building.
  relevant: false
- id: t17-p11
  map: paper
  category: closure
  language: de
  send_time: 2026-08-04 10:05
  subject: "Sperrung Besprechungsraum 1D-101 am Donnerstag"
  text: |
    Liebe Kolleginnen und Kollegen,
    wegen einer Möbellieferung ist der Besprechungsraum 1D-101 im Erdgeschoss
    am Donnerstag, 6. August, den ganzen Tag gesperrt. Bitte in dieser Zeit
    keine Termine dort ansetzen.
    Beste Grüße, Sekretariat Mars Lab
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-08-06 00:00, 2026-08-06 23:59]
- id: t17-p12
  map: paper
  category: negative
  language: de
  send_time: 2026-08-05 16:22
  subject: "AW: Sperrung Besprechungsraum 1D-101 am Donnerstag"
  text: |
    Kurze Entwarnung: Der Lieferant hat abgesagt, die Lieferung wird auf einen
    späteren, noch unbekannten Termin verschoben. Die Sperrung von 1D-101 am
    Donnerstag entfällt, der Raum kann normal genutzt werden.

    > wegen einer Möbellieferung ist der Besprechungsraum 1D-101 im Erdgeschoss
    > am Donnerstag, 6. August, den ganzen Tag gesperrt.
  relevant: true
  before: [t17-p11]
  lifted: [E1d-F1-07]
- id: t17-p13
  map: paper
  category: security
  language: zh
  send_time: 2026-08-06 18:30
  subject: "关于8月7日来访接待的安保安排"
  text: |
    各位：
    8月7日（周五）9:00-12:00 有上级领导来访，座谈地点在D区二楼 1D-201 会议室。
    该时段会议室实行安保管控，除接待人员外任何人不得进入，机器人配送暂停进入该房间。
    D区二楼走廊可正常通行。
    学院办公室
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-08-07 09:00, 2026-08-07 12:00]
- id: t17-p14
  map: paper
  category: maintenance
  language: en
  send_time: 2026-08-03 08:50
  subject: "A/C maintenance 1D-203.B, 1D-203.C, 1D-203.D this afternoon"
  text: |
    Hello,
    technicians will service the ceiling air-conditioning units in rooms
    1D-203.B, 1D-203.C and 1D-203.D this afternoon (Monday), 13:00-17:00.
    They work on ladders, so please keep out of these rooms until they are done.
    Rooms 1D-203.A and 1D-203.E are not affected.
    Facility team
  relevant: true
  hard: [E1d-F2-09, E1d-F2-10, E1d-F2-11]
  soft: []
  window: [2026-08-03 13:00, 2026-08-03 17:00]
- id: t17-p15
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-08-05 12:47
  subject: "Found: black umbrella"
  text: |
    someone left a black umbrella in the 2F lobby near the stairs this morning.
    I put it in 1A-208, come pick it up anytime :)
  relevant: false
- id: t17-p16
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-08-04 11:20
  subject: "Open house tonight @ robotics training lab"
  text: |
    各位同学～ robotics training lab (1A-106) 今晚 18:30-21:00 open house！
    会有 demo 和 pizza 🍕，预计人会比较多，C区一楼主走廊也会挤，
    机器人小车路过的话尽量绕一下 C 区走廊哈。
  relevant: true
  hard: []
  soft: [E1c-F1-08, E1c-F1-COR-01]
  window: [2026-08-04 18:30, 2026-08-04 21:00]
- id: t17-p17
  map: paper
  category: weather
  language: zh
  send_time: 2026-08-04 20:10
  subject: "台风橙色预警"
  text: |
    【紧急】受台风影响，自8月5日（周三）起至另行通知，请全体师生尽量留在室内，
    楼外区域禁止停留，送餐、快递机器人一律不得外出作业。
    楼内各区域正常开放。
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-08-05 00:00, open]
- id: t17-p18
  map: paper
  category: end
  language: zh
  send_time: 2026-08-07 07:55
  subject: "台风预警解除"
  text: |
    台风预警已于今晨解除，室外活动恢复正常，机器人可恢复室外配送。
    （回复：台风橙色预警）
  relevant: true
  before: [t17-p17]
  lifted: [outdoor]
- id: t17-p19
  map: paper
  category: service
  language: en
  send_time: 2026-08-06 16:00
  subject: "Pest control service on Saturday"
  text: |
    A pest control company will treat the shower room E1b-F1-SHOWER and the room
    E1b-F1-DR on Saturday 8 August from 09:00. Both rooms must stay closed until
    14:00 for ventilation. Other rooms in the B sector are not treated.
  relevant: true
  hard: [E1b-F1-SHOWER, E1b-F1-DR]
  soft: []
  window: [2026-08-08 09:00, 2026-08-08 14:00]
- id: t17-p20
  map: paper
  category: negative
  language: zh
  send_time: 2026-08-04 13:00
  subject: "关于网络改造范围的说明"
  text: |
    有同学问D区会不会断网：本周的网络改造只涉及 E1c 二楼，
    E1d 一楼、二楼的网络和Wi-Fi完全不受影响，请放心使用。
  relevant: false
- id: t17-p21
  map: paper
  category: foreign
  language: mixed
  send_time: 2026-08-06 09:40
  subject: "转发：岳阳路校区 elevator maintenance"
  text: |
    转发一下：岳阳路校区 1号楼 elevator maintenance 8/7-8/8，那边的同事注意。
    我们张江这边的 E1 楼 不受影响。
  relevant: false
- id: t17-p22
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-08-03 12:00
  subject: "Kuchen im 1B-102!"
  text: |
    Hi zusammen, ich habe heute Geburtstag – es gibt Kuchen im 1B-102,
    ab 15 Uhr, solange der Vorrat reicht. Kommt vorbei!
  relevant: false
- id: t17-p23
  map: paper
  category: maintenance
  language: mixed
  send_time: 2026-08-05 17:45
  subject: "消防喷淋维修 - stairs E1-ST-05 / E1-ST-06"
  text: |
    Dear all，明天8/6 (Thu) 09:00-11:00 B区两个楼梯间 E1-ST-05 和 E1-ST-06
    做消防喷淋管维修，楼梯间封闭 no access。上下楼请用 E1-P2 电梯。
  relevant: true
  hard: [E1-ST-05, E1-ST-06]
  soft: []
  window: [2026-08-06 09:00, 2026-08-06 11:00]
- id: t17-p24
  map: paper
  category: closure
  language: en
  send_time: 2026-08-03 08:00
  subject: "SIST Facilities Weekly - week 32"
  text: |
    SIST FACILITIES WEEKLY (3-9 August)

    1. Lecture hall 1C-101: closed Monday to Wednesday (3-5 Aug) while the
       stage is rebuilt. Please do not enter.
    2. The coffee machine in the 1F lobby has been replaced - new card reader.
    3. Reminder: group seminar of the Mars Lab on Thursday in 1D-201.
    4. Lost & found is now kept at the reception in the 1F lobby.

    Have a good week!
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-08-03 00:00, 2026-08-05 23:59]
- id: t17-p25
  map: paper
  category: end
  language: en
  send_time: 2026-08-05 11:45
  subject: "Re: SIST Facilities Weekly - lecture hall 1C-101 reopened"
  text: |
    Good news: the stage works in lecture hall 1C-101 finished early.
    The hall is open again as of now.

    > 1. Lecture hall 1C-101: closed Monday to Wednesday (3-5 Aug) while the
    >    stage is rebuilt.
  relevant: true
  before: [t17-p24]
  lifted: [E1a-F1-01]
- id: t17-p26
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-08-06 15:10
  subject: "周六D区二楼走廊打蜡"
  text: |
    保洁通知：本周六（8月8日）全天，D区二楼走廊 E1d-F2-COR-01、E1d-F2-COR-02 地面打蜡，
    地面湿滑，请大家尽量绕行，小心慢走。办公室和实验室正常开放。
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01, E1d-F2-COR-02]
  window: [2026-08-08 00:00, 2026-08-08 23:59]
- id: t17-p27
  map: paper
  category: time
  language: de
  send_time: 2026-08-04 07:30
  subject: "AW: Nassreinigung Hauptflur D-Bereich EG"
  text: |
    Nachtrag: Die Reinigung dauert heute länger, voraussichtlich bis 10:00 Uhr.
    Bitte den Flur bis dahin weiterhin meiden, wenn es geht.

    > am Dienstag, 4. August, wird von 6:00 bis 8:00 Uhr der Hauptflur des
    > D-Bereichs im Erdgeschoss (E1d-F1-COR-01) nass gereinigt.
  relevant: true
  before: [t17-p04]
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-08-04 06:00, 2026-08-04 10:00]
- id: t17-p28
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-08-07 09:05
  subject: "group meeting 改时间"
  text: |
    Hi all, 今天下午 Tom Kneip 组的 group meeting 改到 15:00，地点还是 1B-112，
    记得带 slides，零食我来准备 😄
  relevant: false
- id: t17-p29
  map: paper
  category: network
  language: en
  send_time: 2026-08-07 17:30
  subject: "Network switch replacement, B sector 2F, Sunday"
  text: |
    IT Services: on Sunday 9 August, 08:00-20:00, the network switches serving
    the whole B sector on the 2nd floor (E1b-F2) will be replaced. Wi-Fi and
    wired network will be unreliable in all B-sector 2F rooms and corridors.
    The 1st floor and the other sectors are not affected.
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-08-09 08:00, 2026-08-09 20:00]
- id: t17-p30
  map: paper
  category: security
  language: zh
  send_time: 2026-08-08 10:00
  subject: "Mars Lab 激光实验安全提示"
  text: |
    明天（8月9日，周日）10:00-18:00 Mars Lab 在 1D-205 进行大功率激光实验，
    门口会放警示牌，实验期间严禁无关人员及机器人进入 1D-205。
    隔壁 1D-206、1D-207 正常使用。
  relevant: true
  hard: [E1d-F2-13]
  soft: []
  window: [2026-08-09 10:00, 2026-08-09 18:00]
- id: t17-d01
  map: demo
  category: cleaning
  language: en
  send_time: 2026-08-03 09:15
  subject: "Kitchen 1C-108 closed tomorrow"
  text: |
    Hi everyone,
    the kitchen (1C-108) will be closed all day tomorrow, Tuesday 4 August, for a
    deep clean of the grease trap and the floor. Please take your lunch boxes out
    of the fridge tonight. The washroom next door (1C-104) stays open.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-08-04 00:00, 2026-08-04 23:59]
- id: t17-d02
  map: demo
  category: vertical
  language: de
  send_time: 2026-08-03 13:40
  subject: "Aufzug E2 außer Betrieb"
  text: |
    Achtung: Aufzug E2 ist ab heute, Montag 3. August, 14:00 Uhr bis auf Weiteres
    außer Betrieb (Steuerung defekt) – auf beiden Etagen. Bitte Aufzug E1 oder
    die Treppenhäuser benutzen.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2026-08-03 14:00, open]
- id: t17-d03
  map: demo
  category: end
  language: de
  send_time: 2026-08-06 09:15
  subject: "Aufzug E2 wieder in Betrieb"
  text: |
    Der Aufzug E2 ist repariert und seit heute früh wieder in Betrieb.
    Danke für eure Geduld!
  relevant: true
  before: [t17-d02]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t17-d04
  map: demo
  category: network
  language: zh
  send_time: 2026-08-04 16:30
  subject: "二楼B区网络设备升级"
  text: |
    网络中心通知：
    8月5日（周三）22:00 至 8月6日（周四）02:00 对二楼服务器机房 2B-290 内的核心交换机升级。
    1. 施工期间机房仅限网络中心人员进入；
    2. 二楼B区（整个区域）Wi-Fi 和有线网络将中断约4小时。
    一楼及A区、C区不受影响。
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2]
  window: [2026-08-05 22:00, 2026-08-06 02:00]
- id: t17-d05
  map: demo
  category: crowd
  language: en
  send_time: 2026-08-03 17:00
  subject: "Open Day this Saturday"
  text: |
    Dear all,
    our building hosts the summer Open Day on Saturday 8 August, 10:00-16:00.
    Visitor registration is in the main hall (1B-100) and the tour starts through
    the A-sector corridor on the ground floor, so both will be very crowded.
    Labs on the 2nd floor are not part of the tour.
    Communications Office
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY, SBa-F1-COR]
  window: [2026-08-08 10:00, 2026-08-08 16:00]
- id: t17-d06
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-08-06 11:00
  subject: "Farewell party for Lena 🎉"
  text: |
    Lena Hoffmann 下周就要回德国啦～ farewell party 周五 16:00 在 2A-203 meeting room，
    有蛋糕和奶茶，大家有空来玩！礼物 card 放在 1A-101 她办公室门口签名。
  relevant: false
- id: t17-d07
  map: demo
  category: renovation
  language: zh
  send_time: 2026-08-03 10:00
  subject: "办公室装修通知（1C-101）"
  text: |
    Priya Raman 老师办公室（1C-101）8月4日至8月7日重新装修（刷墙、换地毯），
    期间房间内堆放材料，请勿进入，也不要往里面送快递。
    Priya 老师这几天临时在二楼会议室 2A-203 办公，有事请去那里找她。
  relevant: true
  hard: [SBc-F1-01]
  soft: []
  window: [2026-08-04 00:00, 2026-08-07 23:59]
- id: t17-d08
  map: demo
  category: maintenance
  language: en
  send_time: 2026-08-04 14:20
  subject: "Stairwell C lighting replacement"
  text: |
    The lighting in stairwell C will be replaced on Wednesday 5 August,
    09:00-12:00. The stairwell is closed on both floors during the works.
    Stairwell A and both elevators are available as usual.
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-08-05 09:00, 2026-08-05 12:00]
- id: t17-d09
  map: demo
  category: foreign
  language: de
  send_time: 2026-08-04 08:30
  subject: "WG: Bibliothek – Aufzug gesperrt"
  text: |
    -----Weitergeleitete Nachricht-----
    Von: Bibliotheksverwaltung
    Der Aufzug der Universitätsbibliothek ist vom 4. bis 6. August gesperrt.
    Der Lesesaal im 2. OG ist nur über die Treppe erreichbar.
    -----
    Nur zur Info, betrifft unser Gebäude nicht.
  relevant: false
- id: t17-d10
  map: demo
  category: negative
  language: en
  send_time: 2026-08-05 10:10
  subject: "Clarification: fire drill on Thursday"
  text: |
    Several people asked: the fire drill on Thursday 6 August only concerns the
    Student Center. Our building is NOT part of the drill; all rooms, corridors,
    stairs and elevators stay in normal use.
  relevant: false
- id: t17-d11
  map: demo
  category: security
  language: mixed
  send_time: 2026-08-05 18:05
  subject: "Server room 1B-190 access restricted Thu"
  text: |
    Reminder: 周四 (Aug 6) 09:00-17:00 外部 audit 检查 server room 1B-190，
    only IT staff with badge may enter. 机器人和其他人都不要进去，谢谢～
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-08-06 09:00, 2026-08-06 17:00]
- id: t17-d12
  map: demo
  category: weather
  language: zh
  send_time: 2026-08-04 11:50
  subject: "暴雨黄色预警"
  text: |
    气象台发布暴雨黄色预警：今天（8月4日）14:00-20:00 有强降雨。
    该时段请勿前往室外，户外机器人配送暂停。
    大厅（1B-100）门口地面可能湿滑，经过时请注意。
  relevant: true
  hard: [outdoor]
  soft: [SB-F1-LOBBY]
  window: [2026-08-04 14:00, 2026-08-04 20:00]
- id: t17-d13
  map: demo
  category: time
  language: en
  send_time: 2026-08-06 14:30
  subject: "Re: Open Day this Saturday -> moved to Sunday"
  text: |
    Change of plan: the Open Day moves to Sunday 9 August, same hours
    (10:00-16:00), same places (main hall and A-sector corridor, ground floor).
    Saturday is a normal day.

    > our building hosts the summer Open Day on Saturday 8 August, 10:00-16:00.
  relevant: true
  before: [t17-d05]
  hard: []
  soft: [SB-F1-LOBBY, SBa-F1-COR]
  window: [2026-08-09 10:00, 2026-08-09 16:00]
- id: t17-d14
  map: demo
  category: cleaning
  language: de
  send_time: 2026-08-04 17:10
  subject: "Grundreinigung Waschräume 2. OG"
  text: |
    Am Mittwoch, 5. August, werden die Waschräume 2A-205 und 2B-205 von
    7:00 bis 9:00 Uhr grundgereinigt und sind in dieser Zeit gesperrt.
    Bitte den Waschraum 2C-204 benutzen.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05]
  soft: []
  window: [2026-08-05 07:00, 2026-08-05 09:00]
- id: t17-d15
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-08-05 15:35
  subject: "失物招领"
  text: |
    今天在二楼人机交互实验室（2C-206）门口捡到一张校园卡，姓名：王*，
    已交到一楼大厅 1B-100 前台，失主请尽快领取。
  relevant: false
- id: t17-d16
  map: demo
  category: crowd
  language: zh
  send_time: 2026-08-05 08:20
  subject: "考试安排：2A-208"
  text: |
    教务通知：8月6日（周四）9:00-11:30，2A-208 教室进行补考。
    考试期间无关人员（包括送货机器人）禁止进入考场；
    二楼A区走廊请保持安静，尽量不要在走廊停留。
  relevant: true
  hard: [SBa-F2-08]
  soft: [SBa-F2-COR]
  window: [2026-08-06 09:00, 2026-08-06 11:30]
- id: t17-d17
  map: demo
  category: service
  language: en
  send_time: 2026-08-03 18:00
  subject: "Office move tomorrow: 2B-202 -> 2C-205"
  text: |
    Heads-up: the moving company will move Lukas Brandt's furniture from 2B-202
    to 2C-205 tomorrow, Tuesday 4 August, 10:00-15:00. Boxes and trolleys will
    partly block the B- and C-sector corridors on the 2nd floor during the move,
    so pass through there only if you have to.
  relevant: true
  hard: []
  soft: [SBb-F2-COR, SBc-F2-COR]
  window: [2026-08-04 10:00, 2026-08-04 15:00]
- id: t17-d18
  map: demo
  category: end
  language: mixed
  send_time: 2026-08-06 08:30
  subject: "1C-101 装修 finished"
  text: |
    Update: Priya 办公室 1C-101 的装修 finished early，今天起恢复正常使用，
    快递可以直接送到她办公室了。
  relevant: true
  before: [t17-d07]
  lifted: [SBc-F1-01]
- id: t17-d19
  map: demo
  category: maintenance
  language: zh
  send_time: 2026-08-05 16:00
  subject: "停水检修通知"
  text: |
    8月7日（周五）08:00-12:00 一楼给水管道检修，
    C区一楼卫生间 1C-104 和 A区一楼卫生间 1A-105 暂停使用，请使用二楼卫生间。
  relevant: true
  hard: [SBc-F1-04, SBa-F1-05]
  soft: []
  window: [2026-08-07 08:00, 2026-08-07 12:00]
- id: t17-d20
  map: demo
  category: negative
  language: zh
  send_time: 2026-08-06 10:20
  subject: "更正：停水检修范围"
  text: |
    更正昨天的通知：周五的停水只影响 C区一楼卫生间 1C-104，
    A区一楼卫生间 1A-105 不受影响，照常开放。时间不变（08:00-12:00）。
  relevant: true
  before: [t17-d19]
  lifted: [SBa-F1-05]
  hard: [SBc-F1-04]
  soft: []
  window: [2026-08-07 08:00, 2026-08-07 12:00]
- id: t17-d21
  map: demo
  category: foreign
  language: en
  send_time: 2026-08-07 08:45
  subject: "FW: Chemistry building main lift out of service"
  text: |
    Forwarding for colleagues who teach over there: the main lift in the
    Chemistry building (Building 5) is out of service from 7 to 12 August.
    The lab wing on its 2nd floor is reachable by stairs only.
  relevant: false
- id: t17-d22
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-08-03 09:50
  subject: "Einladung: Vortrag im Computer-Vision-Labor"
  text: |
    Liebe Alle,
    am Dienstag, 4. August, um 15:00 Uhr hält Noah Fischer im Computer-Vision-Labor
    (1C-106) einen kurzen Vortrag über Tiefenschätzung. Kaffee gibt es vorher in
    der Küche 1C-108. Alle sind herzlich eingeladen.
  relevant: false
- id: t17-d23
  map: demo
  category: closure
  language: mixed
  send_time: 2026-08-05 12:50
  subject: "URGENT: embedded systems lab 2B-207 closed"
  text: |
    天花板漏水 water leaking from the ceiling in the embedded systems lab (2B-207)!
    The lab is closed from 13:00 today until further notice. 请不要进去，
    设备已经断电。隔壁 2B-208 没有漏水，正常。
  relevant: true
  hard: [SBb-F2-07]
  soft: []
  window: [2026-08-05 13:00, open]
- id: t17-d24
  map: demo
  category: time
  language: zh
  send_time: 2026-08-06 11:30
  subject: "2B-207 漏水维修进展"
  text: |
    物业回复：2B-207 漏水点已找到，预计 8月7日（周五）18:00 修复完成，届时实验室重新开放。
    在此之前仍然禁止进入。
  relevant: true
  before: [t17-d23]
  hard: [SBb-F2-07]
  soft: []
  window: [2026-08-05 13:00, 2026-08-07 18:00]
- id: t17-d25
  map: demo
  category: vertical
  language: en
  send_time: 2026-08-07 16:15
  subject: "Stairwell A closed Sunday morning"
  text: |
    The fire doors of stairwell A are being repaired on Sunday 9 August,
    08:00-12:00. Stairwell A is closed on both floors in that period.
    Both elevators and stairwell C remain available.
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  soft: []
  window: [2026-08-09 08:00, 2026-08-09 12:00]
- id: t17-c01
  map: cad
  category: renovation
  language: zh
  send_time: 2026-08-03 09:30
  subject: "报告厅舞台灯光改造"
  text: |
    【通知】E1a-F1-01 报告厅（363人）将于8月4日（周二）全天进行舞台灯光改造，
    报告厅封闭，禁止入内。原定活动请改至其他场地。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-08-04 00:00, 2026-08-04 23:59]
- id: t17-c02
  map: cad
  category: crowd
  language: zh
  send_time: 2026-08-05 12:00
  subject: "新生见面会"
  text: |
    8月6日（周四）14:00-17:00 在报告厅（363人）举行暑期学校开营仪式，
    预计三百余人参加。届时报告厅以及 E2 门厅、电梯厅人员密集，请尽量避开。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2026-08-06 14:00, 2026-08-06 17:00]
- id: t17-c03
  map: cad
  category: vertical
  language: mixed
  send_time: 2026-08-04 18:20
  subject: "货梯 maintenance 周三上午"
  text: |
    明天 (Wed 8/5) 9:00-11:00 货梯和无障碍电梯 scheduled maintenance，
    停止使用，请用 E2 那边的客梯。
  relevant: true
  hard: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  soft: []
  window: [2026-08-05 09:00, 2026-08-05 11:00]
- id: t17-c04
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-08-03 13:30
  subject: "开水间清洗消毒"
  text: |
    今天下午 15:00-16:00 一楼所有开水间进行清洗消毒，暂停使用，请勿进入。
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-08-03 15:00, 2026-08-03 16:00]
- id: t17-c05
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-08-04 10:00
  subject: "Seminar: SLAM in the wild"
  text: |
    Talk: "SLAM in the wild - lessons from field robots"
    Thursday 6 August, 10:00, 会议室 (1st floor, D wing).
    Everyone welcome, snacks provided.
  relevant: false
- id: t17-c06
  map: cad
  category: network
  language: en
  send_time: 2026-08-03 17:30
  subject: "Wi-Fi AP replacement in teaching labs"
  text: |
    IT will replace the Wi-Fi access points in the teaching labs E1c-F1-01,
    E1c-F1-05 and E1c-F1-06 on Tuesday 4 August, 13:00-18:00.
    Expect no wireless coverage in these labs during that time.
    The other teaching labs (E1c-F1-08 and the lab next to the walkway) are not affected.
  relevant: true
  hard: []
  soft: ["E1c-F1-01 教学实验室", "E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  window: [2026-08-04 13:00, 2026-08-04 18:00]
- id: t17-c07
  map: cad
  category: security
  language: zh
  send_time: 2026-08-05 16:20
  subject: "紧急：湿实验室化学品泄漏"
  text: |
    紧急通知：E1d-F1-13 湿实验室发生少量化学试剂泄漏，正在应急处置。
    即日起 E1d-F1-13、E1d-F1-14 两间湿实验室禁止入内，直至另行通知。
    D区干实验室（E1d-F1-03 至 E1d-F1-06）不受影响。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-08-05 16:20, open]
- id: t17-c08
  map: cad
  category: end
  language: zh
  send_time: 2026-08-06 10:00
  subject: "湿实验室部分恢复开放"
  text: |
    更新：E1d-F1-13 已完成通风和检测，现恢复开放。
    E1d-F1-14 仍需进一步清理，继续关闭至 8月7日（周五）18:00。
  relevant: true
  before: [t17-c07]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
  hard: ["测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-08-05 16:20, 2026-08-07 18:00]
- id: t17-c09
  map: cad
  category: foreign
  language: de
  send_time: 2026-08-06 13:00
  subject: "WG: Sperrung Labor SPST"
  text: |
    Zur Info: Im Gebäude der School of Physical Science and Technology (SPST)
    ist das Reinraumlabor im Erdgeschoss vom 7. bis 9. August gesperrt.
    Unser SIST-Gebäude ist davon nicht betroffen.
  relevant: false
- id: t17-c10
  map: cad
  category: renovation
  language: de
  send_time: 2026-08-03 07:45
  subject: "Umbau Mikroklassenräume E2-F1-13 und E2-F1-14"
  text: |
    Guten Morgen,
    von Montag, 3. August, bis Freitag, 7. August, werden die Mikroklassenräume
    E2-F1-13 und E2-F1-14 umgebaut (neue Tische, Medientechnik). Die beiden Räume
    sind in dieser Zeit gesperrt.
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-08-03 00:00, 2026-08-07 23:59]
- id: t17-c11
  map: cad
  category: negative
  language: zh
  send_time: 2026-08-03 11:10
  subject: "微型教室改造范围说明"
  text: |
    说明：本周微型教室改造不涉及 E2-F1-12 和 E2-F1-16，这两间教室照常上课，
    暑期学校的小组讨论仍在原教室进行。
  relevant: false
- id: t17-c12
  map: cad
  category: vertical
  language: en
  send_time: 2026-08-06 17:00
  subject: "Passenger lifts stopped Saturday morning"
  text: |
    Power test: the passenger lifts (客梯) in the E2 lift lobby will be stopped on
    Saturday 8 August from 07:00 to 10:00, and the lobby around them is closed
    for the electricians. Please use the freight lift instead.
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-08-08 07:00, 2026-08-08 10:00]
- id: t17-c13
  map: cad
  category: weather
  language: zh
  send_time: 2026-08-06 19:00
  subject: "台风防范：阳台门锁闭"
  text: |
    台风“桑达”明天影响上海。8月7日（周五）全天，一楼阳台门将锁闭，
    请勿前往阳台，阳台上的物品请今晚收回室内。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-08-07 00:00, 2026-08-07 23:59]
- id: t17-c14
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-08-05 09:20
  subject: "开水间饮水机 filter 已更换"
  text: |
    FYI 开水间的饮水机 filter 已经全部换新，water quality report 见附件，
    大家可以放心喝水～
  relevant: false
- id: t17-c15
  map: cad
  category: service
  language: en
  send_time: 2026-08-05 15:45
  subject: "Plumbing service in washrooms next to teaching lab E1c-F1-06"
  text: |
    A plumber will repair the drains in the men's and women's washrooms next to
    teaching lab E1c-F1-06 (the 男卫生间 女卫生间 block in the C wing) on
    Thursday 6 August, 10:00-12:00. These washrooms are closed during the repair.
    The accessible toilet (残卫) and the washrooms in the D wing remain open.
  relevant: true
  hard: ["男卫生间 女卫生间"]
  soft: []
  window: [2026-08-06 10:00, 2026-08-06 12:00]
- id: t17-c16
  map: cad
  category: crowd
  language: de
  send_time: 2026-08-04 12:30
  subject: "Prüfungen in den Mikroklassenräumen am Mittwoch"
  text: |
    Am Mittwoch, 5. August, finden von 9:00 bis 11:00 Uhr Prüfungen in den
    Mikroklassenräumen E2-F1-08, E2-F1-09 und E2-F1-10 statt.
    Bitte die Räume während der Prüfung nicht betreten.
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2026-08-05 09:00, 2026-08-05 11:00]
- id: t17-c17
  map: cad
  category: time
  language: zh
  send_time: 2026-08-06 16:40
  subject: "回复：微型教室改造延期"
  text: |
    接施工方通知，E2-F1-13、E2-F1-14 微型教室改造延期，
    预计 8月9日（周日）18:00 完工，在此之前两间教室继续封闭。
  relevant: true
  before: [t17-c10]
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-08-03 00:00, 2026-08-09 18:00]
- id: t17-c18
  map: cad
  category: closure
  language: en
  send_time: 2026-08-05 11:00
  subject: "Offices E1d-F1-10 and E1d-F1-11 closed Friday"
  text: |
    The old carpet in offices E1d-F1-10 and E1d-F1-11 will be removed on
    Friday 7 August. Both offices are closed that whole day; please do not
    leave deliveries inside. Office E1d-F1-12 is not affected.
  relevant: true
  hard: ["E1d-F1-10 办公室", "E1d-F1-11 办公室"]
  soft: []
  window: [2026-08-07 00:00, 2026-08-07 23:59]
- id: t17-c19
  map: cad
  category: negative
  language: mixed
  send_time: 2026-08-06 09:10
  subject: "Re: Offices E1d-F1-10 and E1d-F1-11 closed Friday"
  text: |
    Sorry 更正一下：周五只有 E1d-F1-11 封闭，E1d-F1-10 的地毯上个月已经换过了，
    so E1d-F1-10 is open as usual.
  relevant: true
  before: [t17-c18]
  lifted: ["E1d-F1-10 办公室"]
  hard: ["E1d-F1-11 办公室"]
  soft: []
  window: [2026-08-07 00:00, 2026-08-07 23:59]
- id: t17-c20
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-08-03 18:30
  subject: "空调机房设备检修"
  text: |
    明天（8月4日）08:00-12:00 对 D区 E1d-F1-02 空调机房进行设备检修，
    检修期间禁止入内。旁边会议室正常使用，可能略有噪音。
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-08-04 08:00, 2026-08-04 12:00]
- id: t17-c21
  map: cad
  category: foreign
  language: zh
  send_time: 2026-08-04 09:40
  subject: "转发：物质学院报告厅封闭"
  text: |
    转发物质学院通知：物质学院（SPST）报告厅 8月5日-8月6日 座椅更换，暂停使用。
    注意不是我们信息学院的报告厅，我们的报告厅照常开放。
  relevant: false
- id: t17-c22
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-08-07 14:15
  subject: "Fundsache: Laptop-Netzteil"
  text: |
    Hallo, ich habe im Raum E1b-F1-05 ein Lenovo-Netzteil gefunden.
    Es liegt jetzt bei mir in E1b-F1-06. Einfach vorbeikommen.
  relevant: false
- id: t17-c23
  map: cad
  category: end
  language: en
  send_time: 2026-08-04 10:35
  subject: "Re: AC plant room maintenance finished"
  text: |
    The maintenance in AC plant room E1d-F1-02 finished at 10:30, earlier than
    planned. The room is accessible again.
  relevant: true
  before: [t17-c20]
  lifted: ["E1d-F1-02 空调机房"]
- id: t17-c24
  map: cad
  category: cleaning
  language: de
  send_time: 2026-08-07 15:30
  subject: "Bodenpflege im Gang beim Lehrlabor"
  text: |
    Am Samstag, 8. August, wird von 8:00 bis 12:00 Uhr der Gang beim Lehrlabor
    (走道 教学实验室) gewachst. Der Boden ist rutschig – bitte möglichst meiden.
    Die Lehrlabore selbst sind offen.
  relevant: true
  hard: []
  soft: ["走道 教学实验室"]
  window: [2026-08-08 08:00, 2026-08-08 12:00]
- id: t17-c25
  map: cad
  category: network
  language: mixed
  send_time: 2026-08-05 17:00
  subject: "理论与计算研究室 network re-wiring"
  text: |
    通知：8月6日 09:00-18:00 E1b-F1-07、E1b-F1-08 两间理论与计算研究室
    network cable re-wiring，有线网断开，Wi-Fi 信号也会比较弱，
    需要跑大任务的同学请提前安排。
  relevant: true
  hard: []
  soft: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2026-08-06 09:00, 2026-08-06 18:00]
- id: t17-u01
  map: utm
  category: closure
  language: en
  send_time: 2026-08-03 08:30
  subject: "Room 1A-109 closed this afternoon"
  text: |
    Room 1A-109 will be closed this afternoon (Monday 3 August) from 13:00 to
    18:00 while new lab benches are assembled. Please do not enter.
  relevant: true
  hard: [E1c-F1-05]
  soft: []
  window: [2026-08-03 13:00, 2026-08-03 18:00]
- id: t17-u02
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-08-03 19:00
  subject: "一楼大厅洗地"
  text: |
    保洁提醒：明早（8月4日）7:00-9:00 一楼大厅机器洗地，地面湿滑，
    请大家注意安全，能绕行的尽量绕行。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-08-04 07:00, 2026-08-04 09:00]
- id: t17-u03
  map: utm
  category: vertical
  language: zh
  send_time: 2026-08-04 16:00
  subject: "D区电梯更换钢丝绳"
  text: |
    通知：8月5日（周三）全天，D区电梯 E2-P3、E2-P4 更换钢丝绳，停止运行。
    上下楼请走 D区楼梯 E1-ST-08 或 E1-ST-09。
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-08-05 00:00, 2026-08-05 23:59]
- id: t17-u04
  map: utm
  category: time
  language: mixed
  send_time: 2026-08-05 11:10
  subject: "Re: D区电梯更换钢丝绳 - 15:00 结束"
  text: |
    Update: E2-P3 / E2-P4 的钢丝绳更换进展顺利，will finish at 15:00 today
    instead of end of day. 15:00 之后可以正常使用。
  relevant: true
  before: [t17-u03]
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-08-05 00:00, 2026-08-05 15:00]
- id: t17-u05
  map: utm
  category: network
  language: de
  send_time: 2026-08-05 14:00
  subject: "WLAN-Arbeiten 2. OG Sektor D"
  text: |
    Hinweis der IT: Am Freitag, 7. August, von 8:00 bis 12:00 Uhr wird das WLAN
    im gesamten Sektor D im 2. OG (E1d-F2) erneuert. In dieser Zeit ist dort mit
    Verbindungsabbrüchen zu rechnen.
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-08-07 08:00, 2026-08-07 12:00]
- id: t17-u06
  map: utm
  category: foreign
  language: en
  send_time: 2026-08-06 08:05
  subject: "FW: SEM building lift maintenance"
  text: |
    FYI - forwarded from the School of Entrepreneurship and Management:
    both lifts in the SEM building will be maintained on 7 August, 09:00-17:00.
    Nothing changes in the SIST buildings.
  relevant: false
- id: t17-u07
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-08-03 15:20
  subject: "答疑时间调整"
  text: |
    同学们好，本周 Jiajie Zhang 老师的答疑时间调整为周三下午 14:00-16:00，
    地点仍在 1B-110 办公室，欢迎带问题来。
  relevant: false
- id: t17-u08
  map: utm
  category: crowd
  language: en
  send_time: 2026-08-04 09:00
  subject: "Career fair on Thursday, 2F lobby"
  text: |
    The summer career fair takes place on Thursday 6 August, 10:00-16:00.
    Company booths will fill the 2F lobby and continue into the C-sector corridor
    on the 2nd floor (E1c-F2-COR-01). Expect big crowds there.
  relevant: true
  hard: []
  soft: [E1-F2-COR-01, E1c-F2-COR-01]
  window: [2026-08-06 10:00, 2026-08-06 16:00]
- id: t17-u09
  map: utm
  category: renovation
  language: zh
  send_time: 2026-08-03 07:30
  subject: "B区一楼阳台防水施工"
  text: |
    物业通知：今天（8月3日，周一）起至8月8日（周六），B区一楼阳台（E1b-F1-BAL）进行防水层施工，
    施工期间阳台封闭，禁止进入。
  relevant: true
  hard: [E1b-F1-BAL]
  soft: []
  window: [2026-08-03 00:00, 2026-08-08 23:59]
- id: t17-u10
  map: utm
  category: negative
  language: de
  send_time: 2026-08-03 10:30
  subject: "Balkon 2. OG nicht betroffen"
  text: |
    Kurze Klarstellung: Die Abdichtungsarbeiten betreffen nur den Balkon im
    Erdgeschoss. Der Balkon im 2. OG (E1b-F2-BAL) ist NICHT betroffen und kann
    normal genutzt werden.
  relevant: false
- id: t17-u11
  map: utm
  category: security
  language: mixed
  send_time: 2026-08-03 16:45
  subject: "1B-212 access card only"
  text: |
    Hi all，Tom Kneip 教授的 lab 1B-212 新到一批贵重设备，from 8/4 开始
    access card only，until further notice。机器人 deliveries 请不要送进房间，
    放在门口签收即可。
  relevant: true
  hard: [E1b-F2-07]
  soft: []
  window: [2026-08-04 00:00, open]
- id: t17-u12
  map: utm
  category: maintenance
  language: en
  send_time: 2026-08-03 17:40
  subject: "Sprinkler check in 1A-104, 1A-106, 1A-108"
  text: |
    Fire sprinkler inspection on Tuesday 4 August, 09:00-15:00, in rooms 1A-104,
    1A-106 and 1A-108 on the ground floor. The technicians go from room to room;
    please do not enter these rooms during the inspection window.
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  soft: []
  window: [2026-08-04 09:00, 2026-08-04 15:00]
- id: t17-u13
  map: utm
  category: end
  language: zh
  send_time: 2026-08-07 09:00
  subject: "B区一楼阳台提前开放"
  text: |
    B区一楼阳台防水施工已提前完成，今天起恢复开放。
  relevant: true
  before: [t17-u09]
  lifted: [E1b-F1-BAL]
- id: t17-u14
  map: utm
  category: weather
  language: en
  send_time: 2026-08-08 21:00
  subject: "Heavy rain alert Sunday"
  text: |
    Heavy rain and strong wind are forecast for Sunday 9 August. From 12:00 to
    20:00 all outdoor areas are off-limits for delivery robots. Indoor deliveries
    continue as normal.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-08-09 12:00, 2026-08-09 20:00]
- id: t17-u15
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-08-03 08:10
  subject: "Newsletter KW 32"
  text: |
    Newsletter der Woche:
    1. Neue Kaffeemaschine im Raum 1D-202 – bitte sauber halten.
    2. Vortrag am Donnerstag, 16:00 Uhr, im VIP-Konferenzraum 1B-209.
    3. Fundsachen bitte an der Rezeption in der Lobby abgeben.
    4. Die Sommerpause der Mensa endet am 10. August.
  relevant: false
- id: t17-u16
  map: utm
  category: service
  language: zh
  send_time: 2026-08-05 18:10
  subject: "搬运服务通知"
  text: |
    明天（8月6日）13:00-15:00 搬家公司为 Fujing Xie 老师搬运实验设备，
    1B-206 门口及 B区二楼走廊 E1b-F2-COR-01 会临时堆放箱子，请尽量绕行。
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01]
  window: [2026-08-06 13:00, 2026-08-06 15:00]
- id: t17-u17
  map: utm
  category: closure
  language: mixed
  send_time: 2026-08-06 12:00
  subject: "E1d-F1-SE / E1d-F1-WE closed Saturday"
  text: |
    Notice: 周六 8/8 08:00-18:00 更换消防门 (fire door replacement)，
    E1d-F1-SE 和 E1d-F1-WE closed, 请勿通行。
  relevant: true
  hard: [E1d-F1-SE, E1d-F1-WE]
  soft: []
  window: [2026-08-08 08:00, 2026-08-08 18:00]
- id: t17-u18
  map: utm
  category: foreign
  language: zh
  send_time: 2026-08-07 10:30
  subject: "转发：岳阳路校区停电"
  text: |
    转发：岳阳路校区 8月8日 09:00-13:00 计划停电，涉及该校区 2号楼、3号楼。
    张江校区不停电。
  relevant: false
- id: t17-u19
  map: utm
  category: cleaning
  language: en
  send_time: 2026-08-06 18:45
  subject: "Deep cleaning D-sector corridors, Friday evening"
  text: |
    The D-sector corridors E1d-F1-COR-02 and E1d-F1-COR-03 on the ground floor
    will be deep-cleaned on Friday 7 August, 18:00-22:00. The floor will be
    slippery; please avoid them if you can. The main D-sector corridor is not
    included.
  relevant: true
  hard: []
  soft: [E1d-F1-COR-02, E1d-F1-COR-03]
  window: [2026-08-07 18:00, 2026-08-07 22:00]
- id: t17-u20
  map: utm
  category: negative
  language: zh
  send_time: 2026-08-07 11:20
  subject: "更正：只更换 E1d-F1-SE 的消防门"
  text: |
    更正：经确认 E1d-F1-WE 的消防门不需要更换，周六照常通行；
    只有 E1d-F1-SE 封闭，时间不变（08:00-18:00）。
  relevant: true
  before: [t17-u17]
  lifted: [E1d-F1-WE]
  hard: [E1d-F1-SE]
  soft: []
  window: [2026-08-08 08:00, 2026-08-08 18:00]
