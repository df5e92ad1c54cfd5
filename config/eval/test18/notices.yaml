# Blind test18 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t18-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-08-24 08:15
  subject: "1D-106 locked Tue-Wed (laser interlock recertification)"
  text: |
    Dear colleagues,

    the laser lab 1D-106 on the ground floor of the D sector will be locked
    from Tuesday 25 August 08:00 until Wednesday 26 August 18:00 while the
    safety interlocks are recertified by the external inspector. Nobody may
    enter during this time - this includes the delivery robot.

    The neighbouring room 1D-104 is not affected and stays open as usual.

    Best regards,
    Lab Safety Office
  relevant: true
  hard: [E1d-F1-05]
  soft: []
  window: [2026-08-25 08:00, 2026-08-26 18:00]
- id: t18-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2026-08-24 09:30
  subject: "【通知】E1 B区二楼 1B-204 房间翻新"
  text: |
    各位老师、同学：

    1B-204 房间将于 8月26日（周三）8:00 起进行墙面翻新和地板更换，预计
    8月29日（周六）18:00 完工。施工期间该房间禁止进入。
    隔壁的 1B-202 和 1B-206 正常使用，不受影响。施工时噪音较大，敬请谅解。

    后勤保障处
  relevant: true
  hard: [E1b-F2-03]
  soft: []
  window: [2026-08-26 08:00, 2026-08-29 18:00]
- id: t18-p03
  map: paper
  category: time
  language: zh
  send_time: 2026-08-25 16:20
  subject: "关于1B-204翻新的补充通知（开工时间调整）"
  text: |
    补充通知：因地板材料到货延迟，1B-204 的翻新开工时间推迟到
    8月27日（周四）早上8点，完工时间不变，仍为周六18:00。
    给大家带来不便，抱歉。
  relevant: true
  hard: [E1b-F2-03]
  soft: []
  window: [2026-08-27 08:00, 2026-08-29 18:00]
  before: [t18-p02]
- id: t18-p04
  map: paper
  category: cleaning
  language: en
  send_time: 2026-08-24 16:40
  subject: "floor waxing tonight - B sector corridor 1F"
  text: |
    hi all, cleaning crew will wax the floor of the B sector main corridor
    on the 1st floor tonight from 20:00, done ~23:00 but it stays wet and
    slippery until about midnight. try to walk around if you can, thx!
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-08-24 20:00, 2026-08-25 00:00]
- id: t18-p05
  map: paper
  category: crowd
  language: de
  send_time: 2026-08-24 11:02
  subject: "Einladung: Promotionsverteidigung am Donnerstag"
  text: |
    Liebe Kolleginnen und Kollegen,

    herzliche Einladung zur Verteidigung von Frau Li am Donnerstag, 27.08.,
    14:00 bis ca. 16:30 Uhr im VIP-Konferenzraum 1B-109. Anschließend gibt
    es einen kleinen Empfang im selben Raum bis 18:00 Uhr.
    Bitte während der Verteidigung nicht stören und nicht hineingehen.
    Externe Gäste werden um 13:45 in der Lobby abgeholt.

    Viele Grüße
    Sekretariat
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-08-27 14:00, 2026-08-27 18:00]
- id: t18-p06
  map: paper
  category: negative
  language: en
  send_time: 2026-08-25 10:10
  subject: "RE: water shut-off Wednesday - does it affect E1?"
  text: |
    > Will the washrooms on the 1st floor of E1 (B sector) be closed
    > during tomorrow's water shut-off?

    No. The shut-off on Wednesday only concerns building E3. All E1
    washrooms, including the ones in the B sector, are NOT affected and
    remain in normal use.

    Facilities Help Desk
  relevant: false
- id: t18-p07
  map: paper
  category: network
  language: mixed
  send_time: 2026-08-24 14:05
  subject: "【网络维护】D区2F Wi-Fi AP replacement"
  text: |
    各位好，IT 这边通知一下：
    8月25日 (Tue) 10:00-12:00 E1d 二楼 (D sector 2F) 整层更换 Wi-Fi AP，
    期间 no WiFi，有线网络不受影响。Please plan accordingly, 谢谢配合！
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-08-25 10:00, 2026-08-25 12:00]
- id: t18-p08
  map: paper
  category: vertical
  language: zh
  send_time: 2026-08-25 17:45
  subject: "B区电梯年检停用"
  text: |
    【电梯年检】E1 B区电梯定于 8月26日（周三）9:00-15:00 进行年度检验，
    检验期间停止使用。上下楼请走楼梯，C区电梯正常运行。
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-08-26 09:00, 2026-08-26 15:00]
- id: t18-p09
  map: paper
  category: end
  language: en
  send_time: 2026-08-26 11:20
  subject: "1D-106 reopened"
  text: |
    Good news - the interlock recertification in 1D-106 finished early.
    The lab is reopened as of now. Thanks for your patience.
  relevant: true
  before: [t18-p01]
  lifted: [E1d-F1-05]
- id: t18-p10
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-08-25 13:30
  subject: "失物招领"
  text: |
    有同学在 1D-101 会议室捡到一把黑色折叠伞和一个 32G 的 U 盘，
    失主请到 E1 一楼大厅前台认领～
  relevant: false
- id: t18-p11
  map: paper
  category: foreign
  language: de
  send_time: 2026-08-24 15:00
  subject: "Rundmail: Sperrung 2. Stock Gebäude S1 (Life Science)"
  text: |
    Liebe alle,
    im Gebäude S1 (School of Life Science) ist der 2. Stock vom 25.08. bis
    28.08. wegen Umbau komplett gesperrt. Die Aufzüge in S1 halten dort
    nicht. Das SIST-Gebäude ist davon nicht betroffen.
    Gruß, Campus Services
  relevant: false
- id: t18-p12
  map: paper
  category: security
  language: en
  send_time: 2026-08-25 09:00
  subject: "Security sweep Thursday morning - lobby and C corridor"
  text: |
    To all E1 occupants,

    Campus security will carry out a sweep with sniffer dogs on Thursday
    27 August from 07:00 to 08:30. During this time the ground floor lobby
    and the C sector main corridor must be kept completely clear.
    Please use the B sector entrance if you arrive early.

    Campus Security Office
  relevant: true
  hard: [E1-F1-COR-01, E1c-F1-COR-01]
  soft: []
  window: [2026-08-27 07:00, 2026-08-27 08:30]
- id: t18-p13
  map: paper
  category: maintenance
  language: mixed
  send_time: 2026-08-25 17:30
  subject: "AC maintenance in 1D-203 offices 明天下午"
  text: |
    各位, tomorrow (Wed) 13:00-16:00 空调维保在 1D-203.A 到 1D-203.E
    这五间 (Prof. Schwertfeger 组的办公室)。工人要搬梯子进出,
    这段时间请勿进入, 桌面东西先收一下 thx
  relevant: true
  hard: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-08-26 13:00, 2026-08-26 16:00]
- id: t18-p14
  map: paper
  category: crowd
  language: zh
  send_time: 2026-08-26 09:15
  subject: "新生报到安排"
  text: |
    2026级研究生新生报到将于 8月29日（周六）8:30-12:00 在 E1 一楼大厅进行，
    届时人流量较大，非报到人员请尽量绕行。
    研究生办公室
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-08-29 08:30, 2026-08-29 12:00]
- id: t18-p15
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-08-26 10:00
  subject: "SIST Seminar: Event cameras for fast SLAM"
  text: |
    SIST Seminar Series
    Speaker: Dr. A. Moreau (ETH Zurich)
    Time: Friday 28 August, 15:00-16:00
    Venue: classroom 1B-201
    Coffee and cookies will be served. All are welcome!
  relevant: false
- id: t18-p16
  map: paper
  category: weather
  language: zh
  send_time: 2026-08-26 18:00
  subject: "台风防御紧急通知"
  text: |
    【台风预警】受台风影响，预计8月27日至28日有强风暴雨。
    即日起 B区一楼及二楼阳台禁止进入，直至另行通知；室外区域也请尽量避免前往。
    请各办公室关好门窗，贵重设备远离窗边。
    安全保卫处
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  soft: [outdoor]
  window: [2026-08-26 18:00, open]
- id: t18-p17
  map: paper
  category: end
  language: zh
  send_time: 2026-08-28 17:30
  subject: "台风预警解除"
  text: |
    台风已过境，预警解除。B区阳台恢复开放，室外活动恢复正常。
    如发现树枝、积水等情况请联系物业 6888。
  relevant: true
  before: [t18-p16]
  lifted: [E1b-F1-BAL, E1b-F2-BAL, outdoor]
- id: t18-p18
  map: paper
  category: closure
  language: de
  send_time: 2026-08-25 12:00
  subject: "Hörsaal 1C-101 am Freitag gesperrt"
  text: |
    Hallo zusammen,
    der Hörsaal 1C-101 ist am Freitag, 28.08., von 8 bis 20 Uhr wegen des
    Aufbaus für die Nachklausur gesperrt. Bitte keine Lieferungen dorthin.
    Danke!
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-08-28 08:00, 2026-08-28 20:00]
- id: t18-p19
  map: paper
  category: negative
  language: de
  send_time: 2026-08-27 08:50
  subject: "Korrektur: Sperrung 1C-101 entfällt"
  text: |
    Korrektur zu meiner Mail vom Dienstag: Die Nachklausur findet online
    statt, die Sperrung des Hörsaals 1C-101 am Freitag entfällt also.
    Der Hörsaal kann ganz normal genutzt werden.
  relevant: true
  before: [t18-p18]
  lifted: [E1a-F1-01]
- id: t18-p20
  map: paper
  category: cleaning
  language: de
  send_time: 2026-08-25 08:30
  subject: "Teppichreinigung Seminarräume 1B-101 / 1B-103"
  text: |
    Am Mittwoch, 26.08., werden die Teppiche in den Seminarräumen 1B-101 und
    1B-103 shampooniert. Von 10 bis 14 Uhr bitte die Räume nicht betreten,
    bis der Boden trocken ist. Die Übung von 10 Uhr findet in 1B-105 statt.
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: []
  window: [2026-08-26 10:00, 2026-08-26 14:00]
- id: t18-p21
  map: paper
  category: service
  language: mixed
  send_time: 2026-08-26 15:40
  subject: "家具搬运 furniture delivery for Mars Lab 1D-205"
  text: |
    FYI 明天 Thu 27 Aug 9-11am 新桌子送到 Mars Lab 1D-205,
    搬运工会占用 D区2楼走廊 (D sector 2F corridor) 和 D区一楼两部电梯,
    能避开就避开一下 :)
  relevant: true
  hard: []
  soft: [E1d-F2-13, E1d-F2-COR-01, E2-P3, E2-P4]
  window: [2026-08-27 09:00, 2026-08-27 11:00]
- id: t18-p22
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-08-27 11:05
  subject: "今日午餐 menu + 咖啡机"
  text: |
    今天二食堂 lunch: 红烧肉 / tomato pasta / 麻婆豆腐 / salad bar
    另外 E1 lobby 的咖啡机已经修好了, 大家可以继续薅羊毛了 ☕
  relevant: false
- id: t18-p23
  map: paper
  category: foreign
  language: en
  send_time: 2026-08-27 14:30
  subject: "Network outage - Building E3, 2nd floor"
  text: |
    Dear users,
    due to a fibre cut, the wired and wireless network on the 2nd floor of
    building E3 will be unavailable on Friday 28 August 09:00-13:00.
    Buildings E1 and E2 are not affected.
    IT Services
  relevant: false
- id: t18-p24
  map: paper
  category: renovation
  language: en
  send_time: 2026-08-24 10:45
  subject: "Renovation of teaching labs 1A-105 and 1A-107"
  text: |
    Please note that the teaching labs 1A-105 and 1A-107 (C sector, ground
    floor) will be renovated from Thursday 27 Aug 08:00 continuously until
    Saturday 29 Aug 18:00. The rooms are closed for the whole period.
    Lab courses move to 1A-109.
  relevant: true
  hard: [E1c-F1-03, E1c-F1-04]
  soft: []
  window: [2026-08-27 08:00, 2026-08-29 18:00]
- id: t18-p25
  map: paper
  category: negative
  language: zh
  send_time: 2026-08-27 16:00
  subject: "答疑：周六大厅是否封闭？"
  text: |
    有老师问周六的展板活动是否需要封闭二楼大厅——不需要。
    二楼大厅周六正常通行，只是在电梯口放一块展板，不影响任何人经过。
  relevant: false
- id: t18-p26
  map: paper
  category: time
  language: en
  send_time: 2026-08-26 12:10
  subject: "UPDATE: security sweep moved to Friday"
  text: |
    Update to our notice of 25 August: the security sweep is moved from
    Thursday to Friday 28 August, same time (07:00-08:30). The ground floor
    lobby and the C sector main corridor must be kept clear during that time.
    On Thursday there are no restrictions.
  relevant: true
  hard: [E1-F1-COR-01, E1c-F1-COR-01]
  soft: []
  window: [2026-08-28 07:00, 2026-08-28 08:30]
  before: [t18-p12]
- id: t18-p27
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-08-27 10:30
  subject: "D区一楼配电检修，走廊夜间封闭"
  text: |
    因配电柜检修，E1 D区一楼主走廊将于 8月28日（周五）22:00 至次日（周六）02:00
    停电施工，期间走廊禁止通行。D区一楼各房间请提前做好数据备份。
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-08-28 22:00, 2026-08-29 02:00]
- id: t18-p28
  map: paper
  category: vertical
  language: en
  send_time: 2026-08-27 09:20
  subject: "Fire door inspection - all stairwells closed Saturday morning"
  text: |
    All stairwells of building E1 will be closed on Saturday 29 August from
    10:00 to 12:00 for the annual fire door inspection. Please use the lifts
    during this time.
  relevant: true
  hard: [stairs]
  soft: []
  window: [2026-08-29 10:00, 2026-08-29 12:00]
- id: t18-p29
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-08-28 09:00
  subject: "SIST-Wochenrückblick KW 35"
  text: |
    Liebe Alle, hier die Neuigkeiten der Woche:
    1. Die Gruppe von Tom Kneip (1B-112) begrüßt einen neuen Postdoc.
    2. Die Kaffeerunde findet weiterhin jeden Dienstag um 15 Uhr in 1D-101 statt.
    3. Erinnerung: Reisekostenabrechnungen für Juli bis 31.08. einreichen.
    4. Der Mars Lab hat ein Paper auf der IROS - Glückwunsch!
    Schönes Wochenende!
  relevant: false
- id: t18-p30
  map: paper
  category: end
  language: mixed
  send_time: 2026-08-29 00:35
  subject: "D区1楼走廊 reopened"
  text: |
    配电检修已提前完成 (finished at 00:30), D区一楼主走廊 now reopened,
    不用等到 2 点了。Thanks all.
  relevant: true
  before: [t18-p27]
  lifted: [E1d-F1-COR-01]
- id: t18-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-08-24 08:05
  subject: "1A-101 教室明天封闭（阅卷）"
  text: |
    通知：C区一楼 1A-101 教室 8月25日（周二）8:00-22:00 用于补考阅卷，
    全天封闭，无关人员及机器人请勿进入。
  relevant: true
  hard: [E1c-F1-01]
  soft: []
  window: [2026-08-25 08:00, 2026-08-25 22:00]
- id: t18-u02
  map: utm
  category: crowd
  language: en
  send_time: 2026-08-27 15:00
  subject: "Graduate re-examination on Saturday - classrooms 1B-201 to 1B-207"
  text: |
    Dear all,
    the graduate re-examination takes place on Saturday 29 August,
    08:30-11:30, in classrooms 1B-201, 1B-203, 1B-205 and 1B-207.
    Only candidates and invigilators may enter the exam rooms.
    Please keep noise to a minimum on the 2nd floor of the B sector.
    Academic Affairs
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]
  soft: []
  window: [2026-08-29 08:30, 2026-08-29 11:30]
- id: t18-u03
  map: utm
  category: network
  language: de
  send_time: 2026-08-25 14:00
  subject: "WLAN-Ausfall Bereich E1b am Mittwoch früh"
  text: |
    Hallo zusammen,
    wegen eines Firmware-Updates fällt das WLAN im gesamten Bereich E1b
    (auf beiden Stockwerken) am Mittwoch, 26.08., von 06:00 bis 07:30 aus.
    LAN funktioniert weiter.
    Grüße, IT
  relevant: true
  hard: []
  soft: [E1b-F1, E1b-F2]
  window: [2026-08-26 06:00, 2026-08-26 07:30]
- id: t18-u04
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-08-25 19:40
  subject: "组会时间调整"
  text: |
    Kneip 老师组（1B-112）本周组会从周三上午改到周四下午 2 点，地点不变，
    请大家准备好进展汇报。
  relevant: false
- id: t18-u05
  map: utm
  category: maintenance
  language: en
  send_time: 2026-08-26 08:40
  subject: "Sprinkler pipe repair in 1D-207 and 1D-208 tomorrow"
  text: |
    Hi everyone,
    a leaking sprinkler pipe has to be replaced in rooms 1D-207 and 1D-208
    (2nd floor, D sector). Both rooms will be closed tomorrow, Thursday
    27 August, from 09:00 to 17:00. Please take laptops home tonight.
  relevant: true
  hard: [E1d-F2-14, E1d-F2-06]
  soft: []
  window: [2026-08-27 09:00, 2026-08-27 17:00]
- id: t18-u06
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-08-24 13:30
  subject: "C区电梯 maintenance this afternoon"
  text: |
    各位, C区的两部电梯 (next to the lobby) 今天下午 2-5点 停用维修,
    please take the stairs or B区电梯. sorry for the short notice!
  relevant: true
  hard: [E1-S1, E1-P1]
  soft: []
  window: [2026-08-24 14:00, 2026-08-24 17:00]
- id: t18-u07
  map: utm
  category: end
  language: zh
  send_time: 2026-08-24 16:10
  subject: "C区电梯已恢复"
  text: |
    C区两部电梯已修好，提前恢复使用。
  relevant: true
  before: [t18-u06]
  lifted: [E1-S1, E1-P1]
- id: t18-u08
  map: utm
  category: foreign
  language: en
  send_time: 2026-08-26 09:30
  subject: "Library 3F closed for shelving work"
  text: |
    The 3rd floor reading room of the University Library will be closed from
    Wednesday 26 to Friday 28 August for re-shelving. The group study rooms on
    the 2nd floor remain available.
    University Library
  relevant: false
- id: t18-u09
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-08-27 17:00
  subject: "保洁通知：一楼大厅打蜡"
  text: |
    8月28日（周五）18:00-20:00 E1 一楼大厅地面打蜡，期间大厅禁止通行，
    请从 C区走廊绕行。谢谢配合！
    物业保洁部
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-08-28 18:00, 2026-08-28 20:00]
- id: t18-u10
  map: utm
  category: security
  language: de
  send_time: 2026-08-24 17:15
  subject: "Delegationsbesuch Dienstag - Sicherheitsbereich"
  text: |
    Sehr geehrte Damen und Herren,
    anlässlich des Besuchs einer Regierungsdelegation sind am Dienstag,
    25.08., von 9 bis 12 Uhr der VIP-Konferenzraum 1B-109 sowie der
    Hauptflur des B-Bereichs im Erdgeschoss Sicherheitsbereich und gesperrt.
    Mit freundlichen Grüßen
    Büro des Dekans
  relevant: true
  hard: [E1b-F1-12, E1b-F1-COR-01]
  soft: []
  window: [2026-08-25 09:00, 2026-08-25 12:00]
- id: t18-u11
  map: utm
  category: negative
  language: en
  send_time: 2026-08-25 15:30
  subject: "RE: Wi-Fi outage Wednesday - D sector?"
  text: |
    > Does the Wi-Fi outage on Wednesday morning also hit the D sector?

    No - only the E1b area is affected. The D sector and the lobby keep
    full Wi-Fi coverage all day.
  relevant: false
- id: t18-u12
  map: utm
  category: weather
  language: en
  send_time: 2026-08-26 08:00
  subject: "Heavy rain warning - outdoor paths may flood"
  text: |
    The Meteorological Bureau has issued a rainstorm warning for this
    afternoon. The outdoor paths around E1 are likely to flood between
    12:00 and 18:00. All outdoor robot deliveries are suspended during
    that time; indoor deliveries continue.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-08-26 12:00, 2026-08-26 18:00]
- id: t18-u13
  map: utm
  category: service
  language: mixed
  send_time: 2026-08-27 18:20
  subject: "灭虫 pest control Saturday"
  text: |
    Pest control 灭虫 this Sat 29 Aug 9:00 开始, in 1B-110 (Jiajie Zhang office)
    和 1B-108。喷药后两小时内请勿进入, so both rooms closed until 13:00.
  relevant: true
  hard: [E1b-F1-06, E1b-F1-05]
  soft: []
  window: [2026-08-29 09:00, 2026-08-29 13:00]
- id: t18-u14
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-08-28 12:40
  subject: "lost grey hoodie"
  text: |
    has anyone seen a grey Uniqlo hoodie? I think I left it in the 1D-101
    meeting room or in the lobby yesterday. pls msg me, thanks!!
  relevant: false
- id: t18-u15
  map: utm
  category: renovation
  language: zh
  send_time: 2026-08-24 09:00
  subject: "1D-107 改造施工通知"
  text: |
    D区一楼 1D-107 将改造为新实验室，施工时间 8月24日 8:00 至 9月4日 18:00，
    施工期间房间封闭。1D-105 和 1D-108 正常使用。
  relevant: true
  hard: [E1d-F1-14]
  soft: []
  window: [2026-08-24 08:00, 2026-09-04 18:00]
- id: t18-u16
  map: utm
  category: time
  language: mixed
  send_time: 2026-08-27 10:00
  subject: "1D-107 施工 delayed"
  text: |
    Update: 1D-107 的施工 delayed, 完工时间 postponed 到 9月11日 18:00,
    房间继续封闭。sorry!
  relevant: true
  hard: [E1d-F1-14]
  soft: []
  window: [2026-08-24 08:00, 2026-09-11 18:00]
  before: [t18-u15]
- id: t18-u17
  map: utm
  category: crowd
  language: zh
  send_time: 2026-08-26 14:00
  subject: "校友午餐会"
  text: |
    本周五（8月28日）12:00-13:30 在 E1 二楼大厅举办校友午餐会，
    现场人流较多，经过请注意避让。欢迎在校师生参加！
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-08-28 12:00, 2026-08-28 13:30]
- id: t18-u18
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-08-24 07:30
  subject: "Mensa-Speiseplan KW 35"
  text: |
    Montag: Gongbao-Hähnchen, Reis
    Dienstag: Nudelsuppe mit Rind
    Mittwoch: Vegetarisches Curry
    Donnerstag: Jiaozi
    Freitag: Fisch mit Gemüse
    Guten Appetit!
  relevant: false
- id: t18-u19
  map: utm
  category: closure
  language: en
  send_time: 2026-08-26 16:50
  subject: "FW: Mars Lab 1D-105 closed Thu/Fri"
  text: |
    ---------- Forwarded message ----------
    From: Mars Lab safety officer
    Subject: Mars Lab closure

    Mars Lab (1D-105) will be closed from Thursday 27 August 08:00 until
    Friday 28 August 18:00 for calibration with a radioactive source.
    No entry for anyone, including robots.
    ---------------------------------------
    FYI - please reschedule your deliveries.
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-08-27 08:00, 2026-08-28 18:00]
- id: t18-u20
  map: utm
  category: negative
  language: zh
  send_time: 2026-08-28 10:15
  subject: "周日停电不涉及E1"
  text: |
    群里有人问周日 E1 是否停电：不停。周日停电的是 E3 楼，
    E1 全楼（包括 D区实验室）正常供电、正常开放。
  relevant: false
- id: t18-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-08-24 08:30
  subject: "Robotics lab 1C-102 closed this week"
  text: |
    Hello all,
    because of a high-voltage test rig, the robotics lab 1C-102 is closed
    from today (Monday) 08:30 until Friday 28 August 18:00. No entry, no
    deliveries - parcels for the lab go to Priya Raman's office 1C-101.
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-08-24 08:30, 2026-08-28 18:00]
- id: t18-d02
  map: demo
  category: maintenance
  language: de
  send_time: 2026-08-24 12:00
  subject: "USV-Tausch im Serverraum 1B-190"
  text: |
    Liebe Kolleginnen und Kollegen,
    im Serverraum 1B-190 wird die USV ausgetauscht. Von Dienstag, 25.08.,
    20:00 Uhr bis Mittwoch, 26.08., 06:00 Uhr ist der Zutritt verboten.
    Kurze Netzunterbrechungen sind möglich.
    IT-Abteilung
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-08-25 20:00, 2026-08-26 06:00]
- id: t18-d03
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-08-25 17:00
  subject: "二楼A区走廊洗地"
  text: |
    明天（周三）早上 7:00-9:00 二楼 A区走廊洗地，地面湿滑，请小心慢行，能绕就绕。
  relevant: true
  hard: []
  soft: [SBa-F2-COR]
  window: [2026-08-26 07:00, 2026-08-26 09:00]
- id: t18-d04
  map: demo
  category: crowd
  language: en
  send_time: 2026-08-26 11:00
  subject: "Open Lab Day on Saturday"
  text: |
    Join us for Open Lab Day on Saturday 29 August, 10:00-16:00!
    The human-robot interaction lab (2C-206) and the networking lab (2C-202)
    will be open to visitors, and we expect a lot of people in the C sector
    corridor on floor 2. Refreshments in the kitchen on floor 1.
  relevant: true
  hard: []
  soft: [SBc-F2-06, SBc-F2-02, SBc-F2-COR]
  window: [2026-08-29 10:00, 2026-08-29 16:00]
- id: t18-d05
  map: demo
  category: network
  language: mixed
  send_time: 2026-08-26 16:30
  subject: "IT notice: 2F B区 Wi-Fi"
  text: |
    IT notice: 2F B区 Wi-Fi AP replacement, Thu 27 Aug 14:00-16:00,
    信号会断断续续, 有线不受影响。
  relevant: true
  hard: []
  soft: [SBb-F2]
  window: [2026-08-27 14:00, 2026-08-27 16:00]
- id: t18-d06
  map: demo
  category: vertical
  language: de
  send_time: 2026-08-25 08:05
  subject: "Aufzug 1 außer Betrieb"
  text: |
    Aufzug 1 ist ab sofort wegen Wartung außer Betrieb, voraussichtlich bis
    Freitag, 28.08., 17:00 Uhr. Bitte Aufzug 2 benutzen.
    Haustechnik
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-08-25 08:05, 2026-08-28 17:00]
- id: t18-d07
  map: demo
  category: time
  language: de
  send_time: 2026-08-28 11:30
  subject: "AW: Aufzug 1 außer Betrieb - Verlängerung"
  text: |
    Nachtrag: Das Ersatzteil für Aufzug 1 kommt erst am Montag. Der Aufzug
    bleibt bis Montag, 31.08., 12:00 Uhr außer Betrieb.

    > Aufzug 1 ist ab sofort wegen Wartung außer Betrieb, voraussichtlich
    > bis Freitag, 28.08., 17:00 Uhr. Bitte Aufzug 2 benutzen.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-08-25 08:05, 2026-08-31 12:00]
  before: [t18-d06]
- id: t18-d08
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-08-24 10:00
  subject: "Kitchen fridge clean-out Friday"
  text: |
    Friendly reminder: please label your food in the kitchen fridge (1C-108).
    Unlabelled items will be thrown away on Friday afternoon.
  relevant: false
- id: t18-d09
  map: demo
  category: foreign
  language: zh
  send_time: 2026-08-25 09:10
  subject: "物质学院大楼B区2楼装修"
  text: |
    转发：物质科学与技术学院（SPST）大楼 B区2楼 8月25日至30日装修封闭，
    请前往该楼办事的同学改走 A区。
  relevant: false
- id: t18-d10
  map: demo
  category: security
  language: en
  send_time: 2026-08-26 13:12
  subject: "URGENT: main hall cordoned off"
  text: |
    URGENT: a suspicious unattended package was found in the main hall.
    The hall is cordoned off until further notice while police investigate.
    Use the side entrances in the A and C sectors.
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2026-08-26 13:12, open]
- id: t18-d11
  map: demo
  category: end
  language: en
  send_time: 2026-08-26 14:40
  subject: "All clear - main hall open again"
  text: |
    All clear: the package was a forgotten lunch box. The main hall is open
    again. Thank you for your cooperation.
  relevant: true
  before: [t18-d10]
  lifted: [SB-F1-LOBBY]
- id: t18-d12
  map: demo
  category: renovation
  language: zh
  send_time: 2026-08-25 10:30
  subject: "A区一楼办公室更换地毯"
  text: |
    各位老师：
    A区一楼 1A-104（佐藤老师办公室）和 1A-106（Bianchi 老师办公室）将于
    8月27日（周四）8:00 至 8月28日（周五）18:00 更换地毯，两间房间暂时不能进入。
    佐藤老师期间在 2B-209 办公，Bianchi 老师在 2C-201 办公。
  relevant: true
  hard: [SBa-F1-04, SBa-F1-06]
  soft: []
  window: [2026-08-27 08:00, 2026-08-28 18:00]
- id: t18-d13
  map: demo
  category: negative
  language: de
  send_time: 2026-08-25 14:20
  subject: "Klarstellung Teppicharbeiten A-Bereich"
  text: |
    Zur Klarstellung: Die Teppicharbeiten betreffen nur die Büros 1A-104
    und 1A-106. Der Besprechungsraum 1A-103, der Flur im A-Bereich und die
    Toiletten dort bleiben ganz normal offen.
  relevant: false
- id: t18-d14
  map: demo
  category: weather
  language: mixed
  send_time: 2026-08-27 18:00
  subject: "台风橙色预警 Typhoon warning Friday"
  text: |
    Typhoon warning 台风橙色预警: 周五 8月28日 全天 all outdoor activities
    suspended, 机器人也不要出楼. Indoor work as usual.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-08-28 00:00, 2026-08-28 23:59]
- id: t18-d15
  map: demo
  category: service
  language: en
  send_time: 2026-08-25 16:00
  subject: "Furniture delivery to 2B-206 on Wednesday"
  text: |
    Movers will bring new shelves into Lena Hoffmann's office 2B-206 on
    Wednesday 26 August between 10:00 and 12:00. The office can't be
    entered then, and the B sector corridor on floor 2 will be partly
    blocked by boxes.
  relevant: true
  hard: [SBb-F2-06]
  soft: [SBb-F2-COR]
  window: [2026-08-26 10:00, 2026-08-26 12:00]
- id: t18-d16
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-08-26 09:00
  subject: "Vortrag: SLAM in dynamischen Umgebungen"
  text: |
    Herzliche Einladung zum Vortrag von Dr. Noah Fischer
    "SLAM in dynamischen Umgebungen" am Donnerstag, 27.08., 16 Uhr
    im Klassenraum 1A-108. Im Anschluss Kaffee in der Küche 1C-108.
  relevant: false
- id: t18-d17
  map: demo
  category: closure
  language: zh
  send_time: 2026-08-24 15:30
  subject: "储藏室盘点封闭"
  text: |
    C区二楼储藏室 2C-208 将于 8月27日（周四）8:00-18:00 进行资产盘点，期间封闭。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-08-27 08:00, 2026-08-27 18:00]
- id: t18-d18
  map: demo
  category: crowd
  language: de
  send_time: 2026-08-24 07:45
  subject: "Klausur heute in 2A-208"
  text: |
    Heute, Montag 24.08., 9-11 Uhr: Klausur Robotik II im Klassenraum 2A-208.
    Bitte nicht betreten und im Flur des A-Bereichs im Obergeschoss leise sein.
  relevant: true
  hard: [SBa-F2-08]
  soft: [SBa-F2-COR]
  window: [2026-08-24 09:00, 2026-08-24 11:00]
- id: t18-d19
  map: demo
  category: maintenance
  language: en
  send_time: 2026-08-27 16:45
  subject: "Plumbing repair: washrooms 1C-104 and 2C-204"
  text: |
    The washrooms 1C-104 and 2C-204 will be out of order tomorrow, Friday
    28 August, 13:00-17:00, for plumbing repairs. Please use the washrooms
    in the A sector.
  relevant: true
  hard: [SBc-F1-04, SBc-F2-04]
  soft: []
  window: [2026-08-28 13:00, 2026-08-28 17:00]
- id: t18-d20
  map: demo
  category: end
  language: mixed
  send_time: 2026-08-28 16:20
  subject: "1C-104 fixed / 2C-204 还在修"
  text: |
    Update: 1C-104 洗手间 fixed, 已恢复使用。2C-204 还在修, closed until 19:00 today.
  relevant: true
  hard: [SBc-F2-04]
  soft: []
  window: [2026-08-28 13:00, 2026-08-28 19:00]
  before: [t18-d19]
  lifted: [SBc-F1-04]
- id: t18-d21
  map: demo
  category: foreign
  language: en
  send_time: 2026-08-27 08:00
  subject: "Xuhui campus: Building 3 lobby closed"
  text: |
    For colleagues travelling to the Xuhui campus: the lobby of Building 3
    there is closed on Thursday and Friday for renovation; use the north door.
  relevant: false
- id: t18-d22
  map: demo
  category: network
  language: zh
  send_time: 2026-08-24 18:00
  subject: "C区二楼 Wi-Fi 可能不稳定"
  text: |
    网络实验室（2C-202）明天（周二）13:00-18:00 做交换机压力测试，
    整个 C区二楼 的 Wi-Fi 可能不稳定，请尽量使用有线网络。
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-08-25 13:00, 2026-08-25 18:00]
- id: t18-d23
  map: demo
  category: negative
  language: en
  send_time: 2026-08-26 10:20
  subject: "CANCELLED: storage room stocktake"
  text: |
    The stocktake in storage room 2C-208 planned for Thursday has been
    called off. The room stays open as usual.
  relevant: true
  before: [t18-d17]
  lifted: [SBc-F2-08]
- id: t18-d24
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-08-27 12:30
  subject: "厨房微波炉坏了"
  text: |
    一楼厨房（1C-108）左边那台微波炉坏了，已报修，先用右边那台哈
  relevant: false
- id: t18-d25
  map: demo
  category: vertical
  language: zh
  send_time: 2026-08-27 13:00
  subject: "A区楼梯间粉刷"
  text: |
    A区楼梯间 8月29日（周六）9:00-17:00 粉刷墙面，一楼和二楼楼梯口都封闭，
    请改用 C区楼梯或电梯。
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  soft: []
  window: [2026-08-29 09:00, 2026-08-29 17:00]
- id: t18-c01
  map: cad
  category: crowd
  language: zh
  send_time: 2026-08-24 10:00
  subject: "2026级开学典礼"
  text: |
    学院 2026 级新生开学典礼定于 8月26日（周三）14:00-17:00 在 E1a-F1-01 报告厅举行，
    预计满座（363人）。典礼期间报告厅谢绝无关人员进入，请勿打扰。
    学生工作办公室
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-08-26 14:00, 2026-08-26 17:00]
- id: t18-c02
  map: cad
  category: closure
  language: en
  send_time: 2026-08-24 09:05
  subject: "Wet lab E1d-F1-13 closed after chemical spill"
  text: |
    Dear all,
    after a small solvent spill this morning, the wet lab E1d-F1-13 is
    closed from now until Thursday 27 August 18:00 for decontamination.
    The other wet lab E1d-F1-14 is not affected.
    EHS Office
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-08-24 09:05, 2026-08-27 18:00]
- id: t18-c03
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-08-24 13:50
  subject: "残卫及清洁间消毒"
  text: |
    今天（周一）15:00-16:00 对一楼残卫和清洁间进行消毒，期间暂停使用，请勿进入。
  relevant: true
  hard: ["残卫 清洁间"]
  soft: []
  window: [2026-08-24 15:00, 2026-08-24 16:00]
- id: t18-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-08-24 17:20
  subject: "微型教室 E2-F1-13 / E2-F1-14 renovation"
  text: |
    Renovation notice 装修通知:
    E2-F1-13 和 E2-F1-14 两间微型教室 from Tue 25 Aug 8:00 to Fri 28 Aug 18:00
    更换桌椅和投影, rooms closed. 课程临时调到 E2-F1-12。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-08-25 08:00, 2026-08-28 18:00]
- id: t18-c05
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-08-25 08:20
  subject: "空调机房 E2-F1-15 检修"
  text: |
    E2-F1-15 空调机房 8月25日（今天）9:00-17:00 进行年度检修，
    机房内有高压作业，禁止无关人员进入。检修期间附近微型教室空调可能短暂停止。
  relevant: true
  hard: ["E2-F1-15 空调机房"]
  soft: []
  window: [2026-08-25 09:00, 2026-08-25 17:00]
- id: t18-c06
  map: cad
  category: vertical
  language: zh
  send_time: 2026-08-26 17:00
  subject: "E2 客梯停运检修"
  text: |
    E2-F1-01 电梯厅的客梯将于 8月27日（周四）9:00-12:00 停运检修，
    电梯厅内放置工具，请勿进入。可使用无障碍电梯/货梯。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-08-27 09:00, 2026-08-27 12:00]
- id: t18-c07
  map: cad
  category: network
  language: de
  send_time: 2026-08-25 15:10
  subject: "WLAN-Wartung Mittwoch 9-10 Uhr"
  text: |
    Kurze Info: Am Mittwoch, 26.08., von 9 bis 10 Uhr wird das WLAN im
    Besprechungsraum (会议室) und in den Büros E1d-F1-10 und E1d-F1-11
    gewartet. In dieser Zeit gibt es dort kein WLAN.
  relevant: true
  hard: []
  soft: ["会议室", "E1d-F1-10 办公室", "E1d-F1-11 办公室"]
  window: [2026-08-26 09:00, 2026-08-26 10:00]
- id: t18-c08
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-08-25 12:10
  subject: "失物招领：手表"
  text: |
    保洁阿姨在淋浴间捡到一块黑色运动手表，已交到一楼门厅值班室，失主速领。
  relevant: false
- id: t18-c09
  map: cad
  category: foreign
  language: en
  send_time: 2026-08-26 08:30
  subject: "Life Science building: lecture hall closed"
  text: |
    Please note that the large lecture hall in the School of Life Science
    and Technology building is closed all week for seat replacement.
    Courses have been moved; check the timetable.
  relevant: false
- id: t18-c10
  map: cad
  category: end
  language: zh
  send_time: 2026-08-26 15:30
  subject: "E1d-F1-13 湿实验室重新开放"
  text: |
    E1d-F1-13 湿实验室清理及检测已完成，空气指标合格，自即刻起重新开放。
  relevant: true
  before: [t18-c02]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
- id: t18-c11
  map: cad
  category: security
  language: zh
  send_time: 2026-08-25 11:40
  subject: "阳台栏杆松动，暂时封闭"
  text: |
    【安全提示】一楼阳台栏杆发现松动，存在安全隐患，即日起封闭，直至维修完毕另行通知。
    请大家不要到阳台上去。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-08-25 11:40, open]
- id: t18-c12
  map: cad
  category: negative
  language: en
  send_time: 2026-08-25 09:30
  subject: "RE: micro classroom renovation - which rooms?"
  text: |
    > Is E2-F1-12 also closed this week?

    No. The renovation only concerns E2-F1-13 and E2-F1-14. E2-F1-12 and
    E2-F1-16 are open and classes take place there as scheduled.
  relevant: false
- id: t18-c13
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-08-27 10:00
  subject: "Poster session 周五 in corridor M1528"
  text: |
    周五 Fri 28 Aug 13:00-17:00 研究生 poster session 在通道 M1528 举行,
    预计人很多, passing through is possible but slow. 欢迎围观！
  relevant: true
  hard: []
  soft: ["通道 M1528"]
  window: [2026-08-28 13:00, 2026-08-28 17:00]
- id: t18-c14
  map: cad
  category: weather
  language: en
  send_time: 2026-08-27 07:40
  subject: "Rain leak in the corridor by the teaching labs"
  text: |
    Last night's rainstorm caused a leak in the roof above the corridor
    (走道) next to the teaching labs. There are buckets and wet patches on
    the floor until the roof is repaired. Walk carefully or take another way.
  relevant: true
  hard: []
  soft: ["走道 教学实验室"]
  window: [2026-08-27 07:40, open]
- id: t18-c15
  map: cad
  category: service
  language: de
  send_time: 2026-08-26 14:30
  subject: "Sperrmüllabholung Büros E1d-F1-08 und -09"
  text: |
    Hallo, am Donnerstag, 27.08., holt der Hausdienst zwischen 10 und 12 Uhr
    alte Möbel aus den Büros E1d-F1-08 und E1d-F1-09 ab. Dort stehen dann
    Möbel und Rollwagen herum - bitte nur wenn nötig hinein.
  relevant: true
  hard: []
  soft: ["办公室 E1d-F1-08", "办公室 E1d-F1-09"]
  window: [2026-08-27 10:00, 2026-08-27 12:00]
- id: t18-c16
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-08-24 16:00
  subject: "Reading group: probabilistic robotics"
  text: |
    Our reading group meets every Thursday at 4pm in E1b-F1-07 (theory and
    computation room). This week: chapter 7, Monte Carlo localization.
    Snacks welcome!
  relevant: false
- id: t18-c17
  map: cad
  category: time
  language: zh
  send_time: 2026-08-25 18:30
  subject: "开学典礼时间调整"
  text: |
    【时间调整】原定 8月26日 14:00 开始的开学典礼改为 15:00-18:00，
    地点仍为 E1a-F1-01 报告厅，典礼期间请勿进入。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-08-26 15:00, 2026-08-26 18:00]
  before: [t18-c01]
- id: t18-c18
  map: cad
  category: closure
  language: mixed
  send_time: 2026-08-25 13:00
  subject: "E1c-F1-05 / E1c-F1-06 教学实验室 closed Thu-Fri"
  text: |
    Hi all, E1c-F1-05 教学实验室 和 E1c-F1-06 教学实验室 will be closed
    for exam setup, 从周四 8/27 8:00 到周五 8/28 18:00。
    Please do not enter, 机器人也不要送东西进去。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-08-27 08:00, 2026-08-28 18:00]
- id: t18-c19
  map: cad
  category: maintenance
  language: en
  send_time: 2026-08-25 16:15
  subject: "Shower room out of order Wednesday morning"
  text: |
    The shower room (淋浴) on the ground floor will be out of order on
    Wednesday 26 August from 09:00 to 12:00 while the plumber replaces
    the drain. Please do not enter.
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2026-08-26 09:00, 2026-08-26 12:00]
- id: t18-c20
  map: cad
  category: foreign
  language: zh
  send_time: 2026-08-27 09:00
  subject: "行政中心一楼大厅装修"
  text: |
    行政中心一楼大厅 8月27日至9月3日装修，办事请走行政中心东侧门。
    信息学院大楼不受影响。
  relevant: false
- id: t18-c21
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-08-28 08:00
  subject: "Newsletter Woche 35"
  text: |
    Neuigkeiten aus dem Erdgeschoss:
    - Im Büro E1d-F1-12 gibt es eine neue Kaffeemaschine (Spenden erwünscht).
    - Das Team im Raum E1b-F1-12 sucht eine:n HiWi für Datensammlung.
    - Die Bücher im Besprechungsraum (会议室) dürfen ausgeliehen werden.
    Schönes Wochenende!
  relevant: false
- id: t18-c22
  map: cad
  category: negative
  language: zh
  send_time: 2026-08-26 17:40
  subject: "更正：E1c-F1-06 不再封闭"
  text: |
    更正：E1c-F1-06 教学实验室的考试布置取消，该实验室周四周五正常开放；
    E1c-F1-05 教学实验室照旧封闭（8/27 8:00 至 8/28 18:00）。
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-08-27 08:00, 2026-08-28 18:00]
  before: [t18-c18]
  lifted: ["E1c-F1-06 教学实验室"]
- id: t18-c23
  map: cad
  category: cleaning
  language: en
  send_time: 2026-08-28 15:00
  subject: "Carpet cleaning in lecture hall E1a-F1-01 on Saturday"
  text: |
    The carpet in lecture hall E1a-F1-01 will be shampooed on Saturday
    29 August starting at 08:00. The work ends around 14:00, but please
    stay out until the carpet is dry, about 16:00.
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-08-29 08:00, 2026-08-29 16:00]
- id: t18-c24
  map: cad
  category: end
  language: mixed
  send_time: 2026-08-28 11:00
  subject: "阳台 reopened"
  text: |
    阳台 railing 已经修好并通过检查, balcony reopened from now. 注意安全～
  relevant: true
  before: [t18-c11]
  lifted: ["阳台"]
- id: t18-c25
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-08-24 09:40
  subject: "会议室预约系统更新"
  text: |
    即日起一楼会议室改为在 OA 系统上预约，不再使用纸质登记表。
    预约链接见附件。
  relevant: false
