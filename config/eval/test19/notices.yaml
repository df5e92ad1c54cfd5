# Blind test19 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t19-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-09-07 08:15
  subject: "1D-101 meeting room unavailable on Tuesday"
  text: |
    Dear colleagues,

    the meeting room 1D-101 on the ground floor of the D sector will be closed
    on Tuesday, 8 September, from 09:00 to 17:00, while the new video-conferencing
    system is being installed. Please book 1D-201 (one floor up, same position)
    for your meetings instead.

    Sorry for the inconvenience.
    SIST Facilities Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-09-08 09:00, 2026-09-08 17:00]
- id: t19-p02
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-09-07 10:02
  subject: "【保洁】B区一楼走廊打蜡"
  text: |
    各位老师同学好～今天下午两点到四点B区一楼主走廊打蜡，地面会比较滑，
    请尽量绕行C区走廊，谢谢配合🙏
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-09-07 14:00, 2026-09-07 16:00]
- id: t19-p03
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-09-07 11:30
  subject: "SIST Seminar: Lifelong SLAM in changing buildings"
  text: |
    SIST Seminar Series

    Speaker: Dr. Anna Keller (ETH Zurich)
    Title: Lifelong SLAM in changing buildings
    Time: Wednesday, 9 September, 15:00-16:00
    Venue: VIP conference room 1B-109
    Host: Prof. Sören Schwertfeger (office 1D-103.A)

    About 20 seats, light refreshments provided. All are welcome.
  relevant: false
- id: t19-p04
  map: paper
  category: renovation
  language: de
  send_time: 2026-09-07 16:40
  subject: "Renovierung Büro 1B-110"
  text: |
    Liebe Kolleginnen und Kollegen,

    im Büro von Jiajie Zhang (1B-110) werden von Dienstag, 8.9., 08:00 Uhr
    durchgehend bis Freitag, 11.9., 18:00 Uhr Boden und Wände erneuert. Der Raum
    ist in dieser Zeit nicht zugänglich. Der Flur vor dem Büro bleibt frei.
    Post und Lieferungen für Herrn Zhang bitte bei Fujing Xie (1B-106) abgeben.

    Viele Grüße
    Gebäudemanagement
  relevant: true
  hard: [E1b-F1-06]
  soft: []
  window: [2026-09-08 08:00, 2026-09-11 18:00]
- id: t19-p05
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-09-08 07:50
  subject: "【电梯保养 Elevator maintenance】E1-P2"
  text: |
    【电梯保养 Elevator maintenance】
    B区电梯 E1-P2 今天 9:00-12:00 停运 out of service.
    请走楼梯 E1-ST-05 或者用 C 区的电梯 E1-P1. Thanks!
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-09-08 09:00, 2026-09-08 12:00]
- id: t19-p06
  map: paper
  category: foreign
  language: zh
  send_time: 2026-09-08 09:10
  subject: "物质学院C楼报告厅检修通知"
  text: |
    各位师生：
    物质科学与技术学院（SPST）C楼一层101报告厅将于9月9日全天封闭检修，
    原定在该报告厅的课程改为线上进行。
    本通知仅适用于物质学院大楼。
    物质学院综合办
  relevant: false
- id: t19-p07
  map: paper
  category: network
  language: en
  send_time: 2026-09-08 13:20
  subject: "Wi-Fi work in the D sector, ground floor, Thursday"
  text: |
    Hi all,

    IT Services will replace the wireless access points in the D sector on
    floor 1 this Thursday (10 Sept) from 10:00 to 15:00. During the work there
    will be no Wi-Fi and only intermittent wired network in the whole D sector
    ground floor (rooms 1D-101 to 1D-108 and the corridors). The second floor
    of the D sector is not affected.

    IT Services helpdesk
  relevant: true
  hard: []
  soft: [E1d-F1]
  window: [2026-09-10 10:00, 2026-09-10 15:00]
- id: t19-p08
  map: paper
  category: negative
  language: mixed
  send_time: 2026-09-08 15:05
  subject: "门禁升级 access control upgrade"
  text: |
    门禁升级 access control upgrade：本周四（9/10）只有 E3 楼的刷卡系统升级。
    E1 楼（信息学院）所有门禁照常 work as normal，1B 教室和 D 区实验室都 not affected，
    不用提前借钥匙～
  relevant: false
- id: t19-p09
  map: paper
  category: crowd
  language: zh
  send_time: 2026-09-08 17:45
  subject: "【考试通知】9月10日概率论补考"
  text: |
    【考试通知】
    9月10日（周四）8:30-10:30 在1B-201、1B-203、1B-205三个教室举行《概率论》补考。
    考试期间教室禁止进入，请无关人员不要在二楼B区主走廊逗留喧哗。
    教务处
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10]
  soft: [E1b-F2-COR-01]
  window: [2026-09-10 08:30, 2026-09-10 10:30]
- id: t19-p10
  map: paper
  category: security
  language: en
  send_time: 2026-09-09 08:05
  subject: "SECURITY: B sector balcony cordoned off"
  text: |
    Security notice

    An unattended package was reported on the balcony of the B sector, ground
    floor. Campus security has cordoned off the balcony (E1b-F1-BAL) and the
    shower room E1b-F1-SHOWER until further notice. Please keep away from both
    and do not touch the package.

    Campus Security, ext. 110
  relevant: true
  hard: [E1b-F1-BAL, E1b-F1-SHOWER]
  soft: []
  window: [2026-09-09 08:05, open]
- id: t19-p11
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-09-09 09:30
  subject: "失物招领"
  text: |
    【失物招领】昨天晚上在1D-205 Mars Lab门口捡到一个黑色双肩包，里面有一台笔记本，
    失主请到1D-103.A找施老师认领～
  relevant: false
- id: t19-p12
  map: paper
  category: time
  language: en
  send_time: 2026-09-09 10:10
  subject: "Update: 1D-101 installation moved to Friday"
  text: |
    Dear colleagues,

    the video-conferencing installation in meeting room 1D-101 could not be done
    yesterday because of a supplier delay. It is now scheduled for Friday,
    11 September, 13:00-18:00. Until then the room can be used normally.

    SIST Facilities Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-09-11 13:00, 2026-09-11 18:00]
  before: [t19-p01]
- id: t19-p13
  map: paper
  category: end
  language: de
  send_time: 2026-09-09 12:00
  subject: "Entwarnung Balkon B-Bereich"
  text: |
    Entwarnung: Das Paket auf dem Balkon im B-Bereich (Erdgeschoss) war harmlos,
    es gehörte einem Lieferdienst. Balkon und Duschraum sind ab sofort wieder
    freigegeben. Danke für eure Geduld!
    Campus-Sicherheit
  relevant: true
  hard: []
  soft: []
  before: [t19-p10]
  lifted: [E1b-F1-BAL, E1b-F1-SHOWER]
- id: t19-p14
  map: paper
  category: maintenance
  language: mixed
  send_time: 2026-09-09 14:30
  subject: "C区一楼 electrical maintenance 明天上午"
  text: |
    Dear all,
    明天 (Thu 10 Sept) 9:00-11:30 物业要检修 C 区一楼的 electrical cabinets，
    机房 E1c-F1-SE 和 E1c-F1-MR 会断电，禁止进入 no entry.
    1A-106 robotics training lab 正常上课，just FYI 可能会闪一下电。
  relevant: true
  hard: [E1c-F1-SE, E1c-F1-MR]
  soft: []
  window: [2026-09-10 09:00, 2026-09-10 11:30]
- id: t19-p15
  map: paper
  category: weather
  language: en
  send_time: 2026-09-10 07:30
  subject: "Typhoon yellow warning - outdoor areas and balconies closed"
  text: |
    Typhoon yellow warning

    Strong wind and heavy rain are expected from 12:00 today until Friday
    morning 08:00. During this period all outdoor areas around the building and
    the balconies of the B sector on both floors are closed. Please stay inside
    and keep windows shut.
  relevant: true
  hard: [outdoor, E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2026-09-10 12:00, 2026-09-11 08:00]
- id: t19-p16
  map: paper
  category: foreign
  language: de
  send_time: 2026-09-10 08:45
  subject: "Bibliothek: Lesesaal am Samstag geschlossen"
  text: |
    Hinweis der Bibliothek: Der Lesesaal im 2. OG des Bibliotheksgebäudes ist am
    Samstag, 12.9., wegen Inventur ganztägig geschlossen. Die Rückgabebox am
    Eingang der Bibliothek ist weiterhin nutzbar.
  relevant: false
- id: t19-p17
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-09-10 11:00
  subject: "D区二楼卫生间深度清洁"
  text: |
    D区二楼卫生间 E1d-F2-WR 今天下午3点-5点深度清洁消毒，暂停使用，
    请大家先用一楼的 E1d-F1-WR，谢谢！
  relevant: true
  hard: [E1d-F2-WR]
  soft: []
  window: [2026-09-10 15:00, 2026-09-10 17:00]
- id: t19-p18
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-09-10 13:15
  subject: "Orientation Day 新生报到 Saturday"
  text: |
    Orientation Day 新生报到 — Sat 12 Sept 9:00-12:00
    一楼大厅 lobby 会摆 registration desks，预计 200+ 新生排队，
    大厅和C区主走廊 C-sector main corridor 会非常拥挤 very crowded.
    1B-101 教室作为 waiting room 使用。
    志愿者请 8:30 到 1B-101 集合。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1c-F1-COR-01, E1b-F1-08]
  window: [2026-09-12 09:00, 2026-09-12 12:00]
- id: t19-p19
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-09-10 16:20
  subject: "SIST Weekly #37"
  text: |
    SIST Weekly #37

    1) Welcome to our new PhD students! Please pick up your key cards at the
       front desk in the lobby.
    2) Congratulations to the Mars Lab (1D-105) for the best paper award.
    3) The VIP conference room 1B-109 can now be booked through the online
       system.
    4) Canteen menu next week: noodles on Monday, dumplings on Thursday.
  relevant: false
- id: t19-p20
  map: paper
  category: end
  language: en
  send_time: 2026-09-11 16:05
  subject: "1D-101 available again"
  text: |
    Good news: the installation in meeting room 1D-101 finished earlier than
    planned. The room is available again from now on, including the new
    video-conferencing system.
  relevant: true
  hard: []
  soft: []
  before: [t19-p12]
  lifted: [E1d-F1-07]
- id: t19-p21
  map: paper
  category: renovation
  language: zh
  send_time: 2026-09-11 09:00
  subject: "【施工通知】D区二楼办公室隔断改造"
  text: |
    各位老师：
    9月12日（周六）8:00 至 9月13日（周日）20:00，D区二楼 1D-203.B、1D-203.C、1D-203.D
    三间办公室进行隔断改造，施工期间禁止进入。施工材料统一堆放在楼外卸货区。
    如有快递请放到 1D-203.A 门口。
    基建处
  relevant: true
  hard: [E1d-F2-09, E1d-F2-10, E1d-F2-11]
  soft: []
  window: [2026-09-12 08:00, 2026-09-13 20:00]
- id: t19-p22
  map: paper
  category: end
  language: mixed
  send_time: 2026-09-13 12:30
  subject: "Re: 【施工通知】D区二楼办公室隔断改造"
  text: |
    施工进度 update：
    1D-203.B 和 1D-203.C 已经完工 finished，现在可以正常进入；
    1D-203.D 还没弄完，继续施工到今晚 20:00，please keep out.

    > 9月12日（周六）8:00 至 9月13日（周日）20:00，D区二楼 1D-203.B、1D-203.C、1D-203.D
    > 三间办公室进行隔断改造，施工期间禁止进入。
  relevant: true
  hard: [E1d-F2-11]
  soft: []
  window: [2026-09-13 12:30, 2026-09-13 20:00]
  before: [t19-p21]
  lifted: [E1d-F2-09, E1d-F2-10]
- id: t19-p23
  map: paper
  category: vertical
  language: zh
  send_time: 2026-09-11 08:00
  subject: "C区楼梯防火门检测"
  text: |
    通知：9月12日（周六）10:00-14:00 对C区楼梯 E1-ST-02、E1-ST-03 的防火门进行检测，
    检测期间两部楼梯暂停通行，上下楼请使用电梯。
  relevant: true
  hard: [E1-ST-02, E1-ST-03]
  soft: []
  window: [2026-09-12 10:00, 2026-09-12 14:00]
- id: t19-p24
  map: paper
  category: negative
  language: en
  send_time: 2026-09-11 17:40
  subject: "CANCELLED: fire door inspection C-sector stairs"
  text: |
    Hi everyone,

    the fire door inspection of the C-sector stairwells (E1-ST-02 and E1-ST-03)
    planned for tomorrow (Saturday) has been cancelled by the contractor. Both
    staircases stay open as usual. A new date will be announced separately.
  relevant: true
  hard: []
  soft: []
  before: [t19-p23]
  lifted: [E1-ST-02, E1-ST-03]
- id: t19-p25
  map: paper
  category: service
  language: mixed
  send_time: 2026-09-12 09:20
  subject: "Pest control 除虫服务 this Sunday"
  text: |
    Pest control 除虫服务：本周日 Sun 13 Sept 10:00-12:00，
    B 区一楼的 E1b-F1-DR 要喷药，喷完通风两个小时，所以 10:00-14:00 都不要进去 please.
    隔壁教室不受影响。
  relevant: true
  hard: [E1b-F1-DR]
  soft: []
  window: [2026-09-13 10:00, 2026-09-13 14:00]
- id: t19-p26
  map: paper
  category: security
  language: zh
  send_time: 2026-09-12 14:00
  subject: "重要来访安保管制"
  text: |
    因有重要来访，9月13日（周日）9:00-11:00，一楼VIP会议室1B-109及B区一楼主走廊实行安保管制，
    无关人员及设备禁止进入。来访路线：正门→大厅→B区主走廊→1B-109。
    保卫处
  relevant: true
  hard: [E1b-F1-12, E1b-F1-COR-01]
  soft: []
  window: [2026-09-13 09:00, 2026-09-13 11:00]
- id: t19-p27
  map: paper
  category: foreign
  language: en
  send_time: 2026-09-12 15:00
  subject: "SLST: cold room B-104 closed on Monday"
  text: |
    Notice from the School of Life Science and Technology:
    the cold room B-104 in the Life Science building will be closed on Monday,
    14 September, for defrosting. Please move your samples to the cold room on
    the third floor of the same building before Sunday evening.
  relevant: false
- id: t19-p28
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-09-13 09:00
  subject: "Stammtisch am Freitag"
  text: |
    Hallo zusammen,
    unser Stammtisch findet nächsten Freitag ab 18 Uhr wieder im Besprechungsraum
    1D-201 statt. Bringt gerne Snacks mit! Wer den Schlüssel hat, bitte bei Sören
    (1D-203.A) melden.
  relevant: false
- id: t19-p29
  map: paper
  category: network
  language: mixed
  send_time: 2026-09-13 10:30
  subject: "Network cutover 网络割接 tonight"
  text: |
    Network cutover 网络割接：
    今晚（周日）22:00 至 明天（周一）02:00，二楼 B 区 (E1b-F2) 所有有线和无线网络中断。
    Wi-Fi and wired network in the whole B sector, 2nd floor, will be down.
    一楼和D区正常。
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-09-13 22:00, 2026-09-14 02:00]
- id: t19-p30
  map: paper
  category: maintenance
  language: en
  send_time: 2026-09-13 11:10
  subject: "Plumbing repair in B-sector washroom, Monday morning"
  text: |
    Dear all,

    plumbers will repair a leaking pipe in the B-sector ground floor washroom
    (E1b-F1-WR) on Monday, 14 September, 08:00-12:00. The washroom is closed
    during the repair. There may be water on the floor of the adjacent corridor
    E1b-F1-COR-03, so please take care there.

    Facilities
  relevant: true
  hard: [E1b-F1-WR]
  soft: [E1b-F1-COR-03]
  window: [2026-09-14 08:00, 2026-09-14 12:00]
- id: t19-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-09-07 08:30
  subject: "Meeting room 2B-203 closed on Wednesday"
  text: |
    Hello everyone,

    a ceiling panel came loose in meeting room 2B-203 over the weekend. The room
    is closed on Wednesday, 9 September, from 08:00 to 18:00 while the ceiling is
    repaired. Please use meeting room 2A-203 instead; the booking calendar has
    been updated.

    Building Services
  relevant: true
  hard: [SBb-F2-03]
  soft: []
  window: [2026-09-09 08:00, 2026-09-09 18:00]
- id: t19-d02
  map: demo
  category: cleaning
  language: de
  send_time: 2026-09-07 09:15
  subject: "Teppichreinigung 1A-103 und Flur A (Ebene 1)"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Dienstag, 8.9., ab 18:00 Uhr wird der Teppich im Besprechungsraum 1A-103
    gereinigt. Bis Mittwoch, 9.9., 07:00 Uhr (inkl. Trocknungszeit) darf der Raum
    nicht betreten werden. Der Flur im A-Bereich auf Ebene 1 wird mitgereinigt und
    ist in dieser Zeit nass – bitte nur vorsichtig und wenn nötig benutzen.

    Danke!
    Hausverwaltung
  relevant: true
  hard: [SBa-F1-03]
  soft: [SBa-F1-COR]
  window: [2026-09-08 18:00, 2026-09-09 07:00]
- id: t19-d03
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-09-07 12:00
  subject: "Lunch talk: self-supervised depth estimation"
  text: |
    The computer vision lab (1C-106) invites you to a lunch talk on
    self-supervised depth estimation, Thursday 12:30 in classroom 1A-108.
    Pizza will be provided - please register with Elif Yilmaz (1C-105) so we can
    order enough.
  relevant: false
- id: t19-d04
  map: demo
  category: vertical
  language: zh
  send_time: 2026-09-08 07:40
  subject: "1号电梯年检通知"
  text: |
    各位同事：
    SB楼1号电梯将于9月8日（周二）8:00至9月9日（周三）18:00进行年度检验，
    检验期间一层、二层均停止使用。2号电梯正常运行，请错峰乘坐。
    物业服务中心
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-09-08 08:00, 2026-09-09 18:00]
- id: t19-d05
  map: demo
  category: network
  language: de
  send_time: 2026-09-08 10:30
  subject: "Netzwartung Mittwochabend – Ebene 2"
  text: |
    Hallo zusammen,

    am Mittwoch, 9.9., von 20:00 bis 23:00 Uhr tauschen wir die Core-Switches im
    Serverraum 2B-290. In dieser Zeit fällt das WLAN auf der gesamten Ebene 2 aus,
    kabelgebundene Anschlüsse ebenfalls. Den Serverraum bitte während der Arbeiten
    nicht betreten. Ebene 1 ist nicht betroffen.

    IT-Team
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SB-F2]
  window: [2026-09-09 20:00, 2026-09-09 23:00]
- id: t19-d06
  map: demo
  category: negative
  language: en
  send_time: 2026-09-08 11:45
  subject: "Kitchen 1C-108 is NOT closed"
  text: |
    Quick rumour check: the kitchen 1C-108 is not closed this week. Only the
    coffee machine is broken (a technician comes on Friday). The kitchen, the
    fridge and the microwave can be used as usual.
  relevant: false
- id: t19-d07
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-09-08 14:00
  subject: "Robotics lab open house 周四下午"
  text: |
    Robotics lab open house 🤖
    周四 Thu 9/10 14:00-17:00 在 1C-102，预计 ~80 visitors，
    一楼 C 区走廊 C-sector corridor 会很挤 crowded，请大家理解～
  relevant: true
  hard: []
  soft: [SBc-F1-02, SBc-F1-COR]
  window: [2026-09-10 14:00, 2026-09-10 17:00]
- id: t19-d08
  map: demo
  category: time
  language: de
  send_time: 2026-09-09 09:00
  subject: "Aufzug 1: Prüfung verlängert"
  text: |
    Update zur Prüfung von Aufzug 1: Es wurde ein defektes Bauteil gefunden.
    Aufzug 1 bleibt deshalb nicht nur bis heute Abend, sondern bis Donnerstag,
    10.9., 12:00 Uhr auf beiden Ebenen außer Betrieb. Aufzug 2 fährt normal.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-09-08 08:00, 2026-09-10 12:00]
  before: [t19-d04]
- id: t19-d09
  map: demo
  category: maintenance
  language: en
  send_time: 2026-09-09 10:20
  subject: "HVAC filter replacement, floor 2, C sector"
  text: |
    Hi,

    on Thursday, 10 September, 08:00-10:00 the HVAC filters in the networking
    lab 2C-202 and in the storage room 2C-208 will be replaced. There will be
    ladders and open ceiling panels, so no entry to these two rooms during that
    time. The corridor stays open.

    Building Services
  relevant: true
  hard: [SBc-F2-02, SBc-F2-08]
  soft: []
  window: [2026-09-10 08:00, 2026-09-10 10:00]
- id: t19-d10
  map: demo
  category: security
  language: de
  send_time: 2026-09-09 13:10
  subject: "Serverraum 1B-190 gesperrt"
  text: |
    Wichtig: Nach einem Einbruchsversuch in der letzten Nacht bleibt der
    Serverraum 1B-190 bis auf Weiteres gesperrt. Zutritt nur in Begleitung des
    Sicherheitsdienstes. Die Lobby und der Flur im B-Bereich sind nicht betroffen.
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-09-09 13:10, open]
- id: t19-d11
  map: demo
  category: foreign
  language: zh
  send_time: 2026-09-09 15:30
  subject: "行政楼2A-203会议室停用"
  text: |
    【行政楼】行政楼二楼 2A-203 会议室因投影仪更换，本周五（9月11日）停用一天，
    请预约了该会议室的老师改用行政楼一楼报告厅。
    （本通知仅针对行政楼）
  relevant: false
- id: t19-d12
  map: demo
  category: cleaning
  language: en
  send_time: 2026-09-10 07:45
  subject: "Deep cleaning of floor-2 washrooms today"
  text: |
    Deep cleaning today 13:00-15:00 of the washrooms on floor 2: 2A-205, 2B-205
    and 2C-204. The cleaners will go from one to the next, but please avoid all
    three during this slot. Washrooms on floor 1 are open as usual.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2026-09-10 13:00, 2026-09-10 15:00]
- id: t19-d13
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-09-10 09:00
  subject: "Kuchen in der Küche!"
  text: |
    Noah hat heute Geburtstag 🎂 – es gibt Kuchen in der Küche 1C-108, ab 15 Uhr.
    Wer mag, kommt einfach vorbei!
  relevant: false
- id: t19-d14
  map: demo
  category: weather
  language: mixed
  send_time: 2026-09-10 11:30
  subject: "暴雨预警 Heavy rain warning this afternoon"
  text: |
    Heavy rain 暴雨预警 this afternoon 14:00-20:00:
    室外 campus grounds 会积水，请不要在户外停留；
    main hall 大厅门口 very wet 地滑，进出请小心。
  relevant: true
  hard: [outdoor]
  soft: [SB-F1-LOBBY]
  window: [2026-09-10 14:00, 2026-09-10 20:00]
- id: t19-d15
  map: demo
  category: closure
  language: zh
  send_time: 2026-09-10 16:00
  subject: "人机交互实验室周五禁止进入"
  text: |
    C区二楼人机交互实验室（2C-206）因激光设备调试，9月11日（周五）全天禁止进入，
    有事请联系隔壁办公室 2C-205 的 Daniel Okafor。
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-09-11 00:00, 2026-09-11 23:59]
- id: t19-d16
  map: demo
  category: service
  language: en
  send_time: 2026-09-11 08:10
  subject: "Furniture delivery to 2A-201 and 2A-202"
  text: |
    Dear colleagues,

    movers will bring new desks to the offices of Hana Novak (2A-201) and Omar
    Haddad (2A-202) today between 10:00 and 12:00. Lift 2 is reserved for the
    movers during this time on both floors - please use lift 1. The A-sector
    corridor on floor 2 will be partly blocked by furniture.

    Thanks, Building Services
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: [SBa-F2-COR]
  window: [2026-09-11 10:00, 2026-09-11 12:00]
- id: t19-d17
  map: demo
  category: end
  language: de
  send_time: 2026-09-11 09:30
  subject: "Serverraum 1B-190 wieder freigegeben"
  text: |
    Kurze Info: Die Schlösser am Serverraum 1B-190 wurden getauscht, die Sperre ist
    aufgehoben. Der Raum ist wieder wie gewohnt mit Berechtigungskarte zugänglich.
  relevant: true
  hard: []
  soft: []
  before: [t19-d10]
  lifted: [SBb-F1-UT]
- id: t19-d18
  map: demo
  category: renovation
  language: en
  send_time: 2026-09-11 11:00
  subject: "Renovation of classroom 1A-108"
  text: |
    Dear all,

    classroom 1A-108 will be renovated starting Saturday, 12 September, 07:00,
    until further notice (expected about two weeks). Classes scheduled there move
    to classroom 2A-208.

    Facilities Management
  relevant: true
  hard: [SBa-F1-08]
  soft: []
  window: [2026-09-12 07:00, open]
- id: t19-d19
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-09-11 13:45
  subject: "Friday happy hour 🍻"
  text: |
    周五 happy hour 🍻 今天 18:00 在 1B-103 meeting room，
    有 snacks 和饮料，大家下班来玩！
  relevant: false
- id: t19-d20
  map: demo
  category: negative
  language: zh
  send_time: 2026-09-11 15:00
  subject: "1A-108教室装修推迟"
  text: |
    各位老师同学：
    原定明天开始的1A-108教室装修因材料未到，推迟，暂不施工。
    下周1A-108正常上课，不用去2A-208了。具体施工时间另行通知。
  relevant: true
  hard: []
  soft: []
  before: [t19-d18]
  lifted: [SBa-F1-08]
- id: t19-d21
  map: demo
  category: maintenance
  language: en
  send_time: 2026-09-12 09:00
  subject: "Fire alarm test on Sunday - no access restrictions"
  text: |
    Please note: on Sunday, 13 September, 09:00-13:00 the fire alarms in the
    C sector (both floors) will be tested. You will hear the alarm several times.
    No evacuation is required and all rooms and corridors remain accessible.
  relevant: false
- id: t19-d22
  map: demo
  category: vertical
  language: de
  send_time: 2026-09-12 10:30
  subject: "Treppenhaus C am Sonntag gesperrt"
  text: |
    Hallo zusammen,
    das Treppenhaus C wird am Sonntag, 13.9., von 08:00 bis 16:00 Uhr gestrichen und
    ist auf beiden Ebenen gesperrt. Bitte Treppenhaus A oder die Aufzüge benutzen.
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-09-13 08:00, 2026-09-13 16:00]
- id: t19-d23
  map: demo
  category: crowd
  language: en
  send_time: 2026-09-12 16:00
  subject: "School visit on Sunday morning"
  text: |
    Heads-up: on Sunday, 13 September, 10:00-12:00 a school group of about 40
    children visits us. They will gather in the main hall and then spend most of
    the time in the robotics lab 1C-102. Expect both to be crowded and noisy.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY, SBc-F1-02]
  window: [2026-09-13 10:00, 2026-09-13 12:00]
- id: t19-d24
  map: demo
  category: time
  language: zh
  send_time: 2026-09-13 07:30
  subject: "C楼梯刷漆改期"
  text: |
    C区楼梯刷漆改期：今天（周日）油漆没到，不施工了，
    改到下周一 9月14日 8:00-16:00，届时一二层C楼梯都封闭。今天C楼梯可以正常走。
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-09-14 08:00, 2026-09-14 16:00]
  before: [t19-d22]
- id: t19-d25
  map: demo
  category: foreign
  language: en
  send_time: 2026-09-13 11:00
  subject: "Mathematics building: lifts out of service Monday"
  text: |
    Message from the Mathematics building management: lifts 1 and 2 of the
    Mathematics building will be out of service on Monday, 14 September, from
    08:00 to 12:00. This does not concern any other building.
  relevant: false
- id: t19-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-09-07 08:20
  subject: "E1d-F1-05 干实验室设备搬入"
  text: |
    各位老师同学：
    9月8日（周二）9:00-18:00，E1d-F1-05 测试实验研究室（干）进行大型设备搬入和安装，
    期间禁止无关人员进入。隔壁 E1d-F1-04、E1d-F1-06 照常使用。
    实验室管理办公室
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）"]
  soft: []
  window: [2026-09-08 09:00, 2026-09-08 18:00]
- id: t19-c02
  map: cad
  category: crowd
  language: zh
  send_time: 2026-09-07 09:40
  subject: "开学典礼 报告厅人员密集提醒"
  text: |
    【温馨提示】9月9日（周三）14:00-17:00 在 E1a-F1-01 报告厅举行信息学院新生开学典礼，
    预计到场三百余人。届时报告厅以及一楼大厅（货梯/无障碍电梯所在的电梯厅）人员密集，
    请非参会人员尽量避开。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-09-09 14:00, 2026-09-09 17:00]
- id: t19-c03
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-09-07 11:00
  subject: "Reading group this Thursday"
  text: |
    Reminder: the reading group meets this Thursday at 19:00 in the meeting room
    (会议室) on the ground floor. This week: "Probabilistic Robotics", chapter 7.
    Tea and snacks from the 开水间 next door, as usual.
  relevant: false
- id: t19-c04
  map: cad
  category: vertical
  language: zh
  send_time: 2026-09-08 08:10
  subject: "E2客梯更换施工"
  text: |
    通知：E2 客梯更换工程将于今天（9月8日）8:30 开始，至9月11日（周五）18:00 结束。
    施工期间 E2-F1-01 电梯厅（门厅）全部围挡封闭，禁止通行。
    上下楼请走 E1 大厅的无障碍电梯或货梯。
    物业
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-09-08 08:30, 2026-09-11 18:00]
- id: t19-c05
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-09-08 09:30
  subject: "开水间清洗消毒"
  text: |
    今天下午14:00-15:00一楼两个开水间清洗消毒，暂停使用，请大家提前接好水哦～
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-09-08 14:00, 2026-09-08 15:00]
- id: t19-c06
  map: cad
  category: renovation
  language: zh
  send_time: 2026-09-08 11:00
  subject: "理论与计算研究室装修"
  text: |
    各位老师：
    E1b-F1-07 和 E1b-F1-08 两间理论与计算研究室将于9月10日8:00至9月25日18:00进行装修，
    期间房间内的老师临时搬到 E1d-F1-10 办公室办公，装修房间禁止进入。
    综合办公室
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-09-10 08:00, 2026-09-25 18:00]
- id: t19-c07
  map: cad
  category: foreign
  language: en
  send_time: 2026-09-08 14:00
  subject: "Lecture hall closure - Building 7, Zhangjiang annex"
  text: |
    Dear all,

    the lecture hall 101 in Building 7 of the Zhangjiang annex campus is closed
    from 9 to 11 September for seat repairs. This notice does NOT concern the SIST
    lecture hall E1a-F1-01, which is open as usual.
  relevant: false
- id: t19-c08
  map: cad
  category: network
  language: de
  send_time: 2026-09-08 16:00
  subject: "WLAN-Ausfall in drei Mikroklassenräumen"
  text: |
    Hallo zusammen,
    am Donnerstag, 10.9., 07:00-09:00 Uhr werden die Access Points in den
    Mikroklassenräumen E2-F1-08, E2-F1-09 und E2-F1-10 getauscht. In dieser Zeit
    gibt es dort kein WLAN. Die Räume selbst bleiben offen.
    IT-Support
  relevant: true
  hard: []
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-09-10 07:00, 2026-09-10 09:00]
- id: t19-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-09-09 08:30
  subject: "阳台绿植认领"
  text: |
    大家好！阳台上那几盆多肉没人管了😂 想养的同学可以直接抱走，
    剩下的周五会搬到会议室窗台，谢谢～
  relevant: false
- id: t19-c10
  map: cad
  category: closure
  language: en
  send_time: 2026-09-09 09:00
  subject: "Shower room closed"
  text: |
    The shower room (淋浴) on the ground floor is closed from now until further
    notice because the floor drain is blocked and water is coming back up. We
    will let you know once it is fixed.
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2026-09-09 09:00, open]
- id: t19-c11
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-09-09 10:45
  subject: "空调机房检修"
  text: |
    9月10日（周四）9:00-12:00 对 E1d-F1-02 空调机房和 E2-F1-15 空调机房进行年度检修，
    检修期间机房断电，禁止入内。各教室空调可能短暂停止。
  relevant: true
  hard: ["E1d-F1-02 空调机房", "E2-F1-15 空调机房"]
  soft: []
  window: [2026-09-10 09:00, 2026-09-10 12:00]
- id: t19-c12
  map: cad
  category: negative
  language: mixed
  send_time: 2026-09-09 13:00
  subject: "Re: 湿实验室是不是关了？"
  text: |
    关于 wet labs 的 rumor 澄清一下：
    E1d-F1-13 和 E1d-F1-14 测试实验研究室（湿）本周 NOT closed，
    只是门禁卡换新 new access cards，正常使用 as usual。
  relevant: false
- id: t19-c13
  map: cad
  category: crowd
  language: en
  send_time: 2026-09-09 15:20
  subject: "Midterm exam Thursday afternoon - micro classrooms"
  text: |
    Midterm exam "Signals and Systems": Thursday, 10 September, 13:30-15:30, in the
    micro classrooms E2-F1-13, E2-F1-14 and E2-F1-16. Do not enter these rooms
    during the exam and please keep the noise down nearby.
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室"]
  soft: []
  window: [2026-09-10 13:30, 2026-09-10 15:30]
- id: t19-c14
  map: cad
  category: time
  language: zh
  send_time: 2026-09-10 08:00
  subject: "空调机房检修时间调整"
  text: |
    更正：原定今天上午的空调机房检修（E1d-F1-02、E2-F1-15）因维保单位人员迟到，
    调整到今天下午14:00-17:00进行，上午机房正常。
  relevant: true
  hard: ["E1d-F1-02 空调机房", "E2-F1-15 空调机房"]
  soft: []
  window: [2026-09-10 14:00, 2026-09-10 17:00]
  before: [t19-c11]
- id: t19-c15
  map: cad
  category: end
  language: mixed
  send_time: 2026-09-10 18:30
  subject: "Shower 淋浴间 fixed"
  text: |
    Update: 淋浴间的地漏 drain 已经修好 fixed，shower room 从现在起恢复使用。
    Thanks for your patience!
  relevant: true
  hard: []
  soft: []
  before: [t19-c10]
  lifted: ["淋浴"]
- id: t19-c16
  map: cad
  category: service
  language: zh
  send_time: 2026-09-11 08:15
  subject: "E2门厅安装快递柜"
  text: |
    9月11日（今天）10:00-12:00 在 E2-F1-01 门厅安装智能快递柜，施工区域局部围挡，
    门厅通行会比较拥挤，请尽量从 E1 大厅绕行。
  relevant: true
  hard: []
  soft: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2026-09-11 10:00, 2026-09-11 12:00]
- id: t19-c17
  map: cad
  category: cleaning
  language: en
  send_time: 2026-09-11 09:00
  subject: "Floor waxing on Saturday morning"
  text: |
    The cleaning team will wax the floors of the passage M1528 and of the corridor
    by the teaching labs (走道) on Saturday, 12 September, 08:00-11:00. The floor
    will be wet and slippery; please avoid these two passages if you can.
  relevant: true
  hard: []
  soft: ["通道 M1528", "走道 教学实验室"]
  window: [2026-09-12 08:00, 2026-09-12 11:00]
- id: t19-c18
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-09-11 11:30
  subject: "教学实验室 workbench replacement this weekend"
  text: |
    Workbench replacement 更换实验台：
    E1c-F1-05 和 E1c-F1-06 两间教学实验室，本周六 9/12 全天到周日 9/13 全天施工，
    no entry 禁止进入。E1c-F1-01、E1c-F1-08 不受影响。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-09-12 00:00, 2026-09-13 23:59]
- id: t19-c19
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-09-11 14:00
  subject: "Fundsache im Besprechungsraum"
  text: |
    Im Besprechungsraum (会议室) wurde gestern ein Schlüsselbund mit rotem Anhänger
    gefunden. Abholen bitte im Büro E1d-F1-11.
  relevant: false
- id: t19-c20
  map: cad
  category: negative
  language: zh
  send_time: 2026-09-12 07:10
  subject: "Re: 教学实验室更换实验台"
  text: |
    补充通知：E1c-F1-06 的实验台到货有问题，本周末该房间不施工了，可以正常使用；
    E1c-F1-05 照原计划施工（周六全天到周日全天）。
    > 原通知：E1c-F1-05 和 E1c-F1-06 两间教学实验室，本周六全天到周日全天施工
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-09-12 07:10, 2026-09-13 23:59]
  before: [t19-c18]
  lifted: ["E1c-F1-06 教学实验室"]
- id: t19-c21
  map: cad
  category: weather
  language: zh
  send_time: 2026-09-12 08:00
  subject: "台风过境 阳台关闭"
  text: |
    受台风影响，9月12日12:00至9月13日08:00阳台关闭，禁止进入，
    请把阳台上的物品提前收进室内。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-09-12 12:00, 2026-09-13 08:00]
- id: t19-c22
  map: cad
  category: closure
  language: en
  send_time: 2026-09-12 10:00
  subject: "E1c-F1-03 and E1c-F1-04 locked over the weekend"
  text: |
    Rooms E1c-F1-03 and E1c-F1-04 will be locked from today 12:00 until Monday
    (14 Sept) 08:00 for the annual equipment inventory. If you need something
    from these rooms, get it before noon.
  relevant: true
  hard: ["E1c-F1-03", "E1c-F1-04"]
  soft: []
  window: [2026-09-12 12:00, 2026-09-14 08:00]
- id: t19-c23
  map: cad
  category: maintenance
  language: en
  send_time: 2026-09-13 09:00
  subject: "Water off this afternoon - two toilets out of use"
  text: |
    Because of a valve replacement, the accessible toilet / cleaning room (残卫 清洁间)
    and the women's toilet (女卫生间) will have no water today 13:00-16:00 and
    cannot be used. The other toilets are not affected.
  relevant: true
  hard: ["残卫 清洁间", "女卫生间"]
  soft: []
  window: [2026-09-13 13:00, 2026-09-13 16:00]
- id: t19-c24
  map: cad
  category: closure
  language: zh
  send_time: 2026-09-13 10:00
  subject: "E1d-F1-07 周一借用"
  text: |
    E1d-F1-07 下周一（9月14日）全天借给外单位做项目评审，禁止入内，
    原定在该房间的组会改到会议室。
  relevant: true
  hard: ["E1d-F1-07"]
  soft: []
  window: [2026-09-14 00:00, 2026-09-14 23:59]
- id: t19-c25
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-09-13 12:00
  subject: "SIST 一周简报 Weekly digest"
  text: |
    SIST 一周简报 Weekly digest
    1. 报告厅 E1a-F1-01 (363 seats) 换了新的无线麦克风 new microphones.
    2. E1d-F1-10 办公室 welcomes our new admin, 王老师.
    3. 微型教室 E2-F1-12 的投影仪 projector 已修好。
    4. 开水间 drinking water test passed ✅
  relevant: false
- id: t19-u01
  map: utm
  category: closure
  language: en
  send_time: 2026-09-07 07:55
  subject: "Classroom 1B-103 closed - broken window"
  text: |
    Good morning,

    a window pane in classroom 1B-103 (ground floor, B sector) cracked last night.
    The classroom is closed from today 10:00 until tomorrow, Tuesday 8 September,
    10:00, while the glass is replaced. The 10:15 lecture today moves to 1B-105.

    Academic Affairs
  relevant: true
  hard: [E1b-F1-09]
  soft: []
  window: [2026-09-07 10:00, 2026-09-08 10:00]
- id: t19-u02
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-09-07 12:10
  subject: "本周食堂菜单 + 售货机补货"
  text: |
    本周食堂特色菜：周一红烧肉，周三麻婆豆腐，周五糖醋小排～
    另外，一楼大厅的自动售货机已经补货，新增了无糖饮料。
  relevant: false
- id: t19-u03
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-09-07 15:00
  subject: "Career fair 招聘会 on Wednesday"
  text: |
    Career fair 秋季招聘会 📢
    Wed 9/9 10:00-16:00 在二楼大厅 2F lobby，30 多家公司摆展位，
    预计 very crowded，路过请慢行～
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-09-09 10:00, 2026-09-09 16:00]
- id: t19-u04
  map: utm
  category: maintenance
  language: de
  send_time: 2026-09-08 08:30
  subject: "Lüftungswartung 1D-104 und 1D-106"
  text: |
    Liebe Kolleginnen und Kollegen,
    am Mittwoch, 9.9., von 13:00 bis 15:00 Uhr wird die Lüftung in den Räumen 1D-104
    und 1D-106 (Erdgeschoss, D-Bereich) gewartet. Die beiden Räume sind in dieser
    Zeit gesperrt. Der Flur bleibt offen.
    Haustechnik
  relevant: true
  hard: [E1d-F1-04, E1d-F1-05]
  soft: []
  window: [2026-09-09 13:00, 2026-09-09 15:00]
- id: t19-u05
  map: utm
  category: negative
  language: en
  send_time: 2026-09-08 10:00
  subject: "Re: Is the Mars Lab closed tomorrow?"
  text: |
    > Someone said the Mars Lab is closed tomorrow, is that true?

    No, the Mars Lab (1D-105 and 1D-205) is open as normal tomorrow. We are only
    moving some old boxes to the storage in the library basement, nothing changes
    in our rooms.
  relevant: false
- id: t19-u06
  map: utm
  category: vertical
  language: zh
  send_time: 2026-09-08 11:20
  subject: "D区电梯维保"
  text: |
    通知：D区电梯 E2-P3、E2-P4 于9月9日（周三）7:00-9:00 进行月度维保，暂停运行。
    请走D区楼梯或者B区电梯。
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-09-09 07:00, 2026-09-09 09:00]
- id: t19-u07
  map: utm
  category: foreign
  language: de
  send_time: 2026-09-08 14:40
  subject: "Sporthalle gesperrt"
  text: |
    Info vom Sportzentrum: Die Sporthalle ist von Mittwoch bis Freitag wegen
    Bodenarbeiten gesperrt. Das Fitnessstudio im selben Gebäude bleibt geöffnet.
  relevant: false
- id: t19-u08
  map: utm
  category: cleaning
  language: en
  send_time: 2026-09-09 07:30
  subject: "Carpet cleaning in Prof. Kneip's offices tonight"
  text: |
    Hi,

    the carpets in Tom Kneip's two offices, 1B-112 and 1B-212, will be shampooed
    tonight (Wednesday) from 18:00 to 21:00. Please don't enter while the machines
    are running.
  relevant: true
  hard: [E1b-F1-07, E1b-F2-07]
  soft: []
  window: [2026-09-09 18:00, 2026-09-09 21:00]
- id: t19-u09
  map: utm
  category: security
  language: zh
  send_time: 2026-09-09 10:00
  subject: "安全检查通知"
  text: |
    接上级通知，今天（9月9日）11:00-13:00 对一楼大厅和C区一楼主走廊进行安全检查，
    检查期间机器人、推车暂停通行，人员请配合检查。
    保卫处
  relevant: true
  hard: [E1-F1-COR-01, E1c-F1-COR-01]
  soft: []
  window: [2026-09-09 11:00, 2026-09-09 13:00]
- id: t19-u10
  map: utm
  category: closure
  language: mixed
  send_time: 2026-09-09 16:30
  subject: "明天 workshop 借用二楼教室"
  text: |
    Hi all，明天 Thu 9/10 全天，二楼 C 区 1A-201、1A-203、1A-205 三间借给 ICRA workshop，
    非参会人员请勿进入 no entry for others. 1A-204 和 1A-206 正常使用。
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-09-10 00:00, 2026-09-10 23:59]
- id: t19-u11
  map: utm
  category: time
  language: en
  send_time: 2026-09-10 08:20
  subject: "Carpet cleaning moved to Friday"
  text: |
    Update: the carpet cleaning in 1B-112 and 1B-212 could not be done last night
    (machine broken). New time: Friday, 11 September, 18:00-21:00.
  relevant: true
  hard: [E1b-F1-07, E1b-F2-07]
  soft: []
  window: [2026-09-11 18:00, 2026-09-11 21:00]
  before: [t19-u08]
- id: t19-u12
  map: utm
  category: network
  language: zh
  send_time: 2026-09-10 09:30
  subject: "C区一楼无线网络升级"
  text: |
    各位老师同学：
    9月11日（周五）8:00-12:00 对C区一楼（E1c-F1）无线网络进行升级，期间该区域没有Wi-Fi，
    有线网络正常。二楼不受影响。
    信息中心
  relevant: true
  hard: []
  soft: [E1c-F1]
  window: [2026-09-11 08:00, 2026-09-11 12:00]
- id: t19-u13
  map: utm
  category: weather
  language: mixed
  send_time: 2026-09-10 12:00
  subject: "高温预警 Heat warning Friday"
  text: |
    高温预警 Heat warning 🌡️
    周五 Fri 9/11 11:00-16:00 室外温度 up to 38°C，户外活动暂停，
    室外配送 outdoor deliveries 也暂停，请待在室内。
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-09-11 11:00, 2026-09-11 16:00]
- id: t19-u14
  map: utm
  category: renovation
  language: en
  send_time: 2026-09-11 08:00
  subject: "Renovation: D-sector washroom, floor 2"
  text: |
    Dear all,

    from Monday, 14 September, 08:00 the washroom E1d-F2-WR and the cleaning
    closet E1d-F2-CL-01 on the second floor of the D sector will be renovated,
    until further notice (about three weeks). Please use the washroom on the
    ground floor (E1d-F1-WR) meanwhile.
  relevant: true
  hard: [E1d-F2-WR, E1d-F2-CL-01]
  soft: []
  window: [2026-09-14 08:00, open]
- id: t19-u15
  map: utm
  category: end
  language: zh
  send_time: 2026-09-11 10:40
  subject: "C区一楼Wi-Fi升级提前完成"
  text: |
    C区一楼无线网络升级已提前完成，Wi-Fi 现已全部恢复正常，感谢大家配合！
  relevant: true
  hard: []
  soft: []
  before: [t19-u12]
  lifted: [E1c-F1]
- id: t19-u16
  map: utm
  category: crowd
  language: en
  send_time: 2026-09-11 14:00
  subject: "Parents' day on Saturday"
  text: |
    Parents' day, Saturday 12 September, 13:00-17:00:
    guided tours will walk through the B-sector main corridor on the ground floor,
    and classrooms 1B-105 and 1B-107 host the information sessions (both will be
    full). Expect a lot of people there. The VIP room 1B-109 is not used.
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01, E1b-F1-10, E1b-F1-11]
  window: [2026-09-12 13:00, 2026-09-12 17:00]
- id: t19-u17
  map: utm
  category: negative
  language: mixed
  send_time: 2026-09-12 09:00
  subject: "Cancelled 取消：D区二楼卫生间装修"
  text: |
    Cancelled 取消 ❌
    原定下周一开始的 D 区二楼卫生间装修推迟到十月，
    所以周一 E1d-F2-WR 和 E1d-F2-CL-01 照常使用 as usual.
  relevant: true
  hard: []
  soft: []
  before: [t19-u14]
  lifted: [E1d-F2-WR, E1d-F2-CL-01]
- id: t19-u18
  map: utm
  category: foreign
  language: en
  send_time: 2026-09-12 11:30
  subject: "Dormitory 5: lift out of service on Sunday"
  text: |
    Message from Student Housing: the lift in Dormitory 5 will be out of service on
    Sunday, 13 September, 09:00-15:00. Residents, please use the stairs.
  relevant: false
- id: t19-u19
  map: utm
  category: closure
  language: de
  send_time: 2026-09-12 16:00
  subject: "VIP-Konferenzraum 1B-209 am Sonntag geschlossen"
  text: |
    Hallo zusammen,
    der VIP-Konferenzraum 1B-209 im zweiten Stock ist am Sonntag, 13.9., von 14:00
    bis 18:00 Uhr für eine vertrauliche Berufungskommission geschlossen. Kein Zutritt,
    auch nicht für Lieferungen. Der Raum 1B-109 darunter ist frei.
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2026-09-13 14:00, 2026-09-13 18:00]
- id: t19-u20
  map: utm
  category: maintenance
  language: zh
  send_time: 2026-09-13 08:30
  subject: "D区一楼走廊换灯管"
  text: |
    今天（周日）13:00-15:00 更换D区一楼主走廊的灯管，梯子会占道，
    请尽量绕行，谢谢～
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-09-13 13:00, 2026-09-13 15:00]
