# Blind test22 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t22-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-11-02 08:15
  subject: "Room 1D-104 closed on Wednesday (equipment audit)"
  text: |
    Dear colleagues,

    the university asset office will carry out the annual equipment audit in
    room 1D-104 on Wednesday, 4 November, from 09:00 to 17:00. The room will be
    locked during the audit and nobody (including the delivery robot) may enter.
    Please move anything you need out of the room by Tuesday evening.

    Best regards,
    SIST Lab Management Office
  relevant: true
  hard: [E1d-F1-04]
  soft: []
  window: [2026-11-04 09:00, 2026-11-04 17:00]
- id: t22-p02
  map: paper
  category: closure
  language: zh
  send_time: 2026-11-02 17:32
  subject: "【通知】明早VIP会议室封闭"
  text: |
    各位老师好：
    明天（11月3日）上午9:00-12:00，1B-109 VIP会议室有校领导接待，会议室全程封闭，请勿进入，
    送快递/送餐的机器人也不要往里送哈。
    如有急件请先送到旁边1B-110张老师办公室代收，谢谢配合！
    ——学院办公室
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-11-03 09:00, 2026-11-03 12:00]
- id: t22-p03
  map: paper
  category: closure
  language: de
  send_time: 2026-11-03 10:05
  subject: "Sperrung Nebenflur D-Sektor, 2. OG, am Donnerstag"
  text: |
    Liebe Kolleginnen und Kollegen,

    wegen einer Materialanlieferung (neue Laborschränke) wird der Nebenflur
    E1d-F2-COR-02 am Donnerstag, 5. November, von 13:00 bis 16:00 Uhr komplett
    gesperrt. Die Büros 1D-203.A bis 1D-203.E sind in dieser Zeit weiterhin über
    den Hauptflur erreichbar.

    Viele Grüße
    Haustechnik SIST
  relevant: true
  hard: [E1d-F2-COR-02]
  soft: []
  window: [2026-11-05 13:00, 2026-11-05 16:00]
- id: t22-p04
  map: paper
  category: renovation
  language: mixed
  send_time: 2026-11-04 11:20
  subject: "Robotics training lab 1A-106 装修通知 / renovation"
  text: |
    各位老师同学好～
    E1c-F1-08 (robotics training lab, 1A-106) 从下周一 Nov 9 开始 renovation，预计两周，
    until Fri Nov 20 下班。期间 lab 完全封闭，所有设备已经搬到二楼。
    施工材料会堆在旁边的 corridor E1c-F1-COR-02，会有粉尘 dust，大家（包括 robot）尽量绕行 pls。
    有问题找 lab manager 小王 ~
  relevant: true
  hard: [E1c-F1-08]
  soft: [E1c-F1-COR-02]
  window: [2026-11-09 00:00, 2026-11-20 18:00]
- id: t22-p05
  map: paper
  category: renovation
  language: en
  send_time: 2026-11-03 14:48
  subject: "Repainting of rooms 1D-206 and 1D-208"
  text: |
    Hello all,

    Rooms 1D-206 and 1D-208 on the second floor will be repainted from Friday
    6 November, 08:00 until Saturday 7 November, 18:00. Because of fresh paint and
    fumes, both rooms are closed for the whole period.

    The meeting room 1D-201 next door is NOT affected and can be booked as usual.

    Facilities Team
  relevant: true
  hard: [E1d-F2-05, E1d-F2-06]
  soft: []
  window: [2026-11-06 08:00, 2026-11-07 18:00]
- id: t22-p06
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-11-03 16:20
  subject: "D区一楼走廊空调检修"
  text: |
    【物业通知】
    11月4日（周三）14:00—17:00，D区一楼主走廊（E1d-F1-COR-01）吊顶内空调管道检修，
    走廊中间会架梯子，可以通行但比较窄，请大家注意安全，尽量从E1d-F1-COR-03绕行。
    给您带来不便敬请谅解。
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-11-04 14:00, 2026-11-04 17:00]
- id: t22-p07
  map: paper
  category: maintenance
  language: en
  send_time: 2026-11-02 09:05
  subject: "Sprinkler inspection 1B-104 / 1B-108 this Thursday"
  text: |
    Dear all,
    the fire sprinkler heads in rooms 1B-104 and 1B-108 will be inspected this
    Thursday between 8 and 11 am. The technicians need the rooms empty: no entry
    and no deliveries during the inspection. Please clear the desks near the
    windows before Wednesday evening.
    Thanks, Building Services
  relevant: true
  hard: [E1b-F1-03, E1b-F1-05]
  soft: []
  window: [2026-11-05 08:00, 2026-11-05 11:00]
- id: t22-p08
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-11-05 12:40
  subject: "B区一楼走廊打蜡"
  text: |
    保洁阿姨说今天下午三点开始给B区一楼主走廊打蜡，大概弄到五点半，地面会很滑，
    大家走路小心点～机器人最好也别从那边过
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-11-05 15:00, 2026-11-05 17:30]
- id: t22-p09
  map: paper
  category: cleaning
  language: en
  send_time: 2026-11-05 10:10
  subject: "SIST Facilities Weekly - Issue 44"
  text: |
    SIST FACILITIES WEEKLY  (week 45)

    1) Lobby deep cleaning: the ground-floor lobby (E1-F1-COR-01) will be closed
       from Saturday 7 Nov, 20:00 until Sunday 8 Nov, 06:00 for machine scrubbing.
       Please enter through the C-sector side door during that time.
    2) New coffee machine: room 1D-102 now has a second coffee machine. Enjoy!
    3) Reminder: bicycles must not be parked inside the building.
    4) The lost & found box has moved to the reception desk of building E3.

    Have a nice weekend!
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-11-07 20:00, 2026-11-08 06:00]
- id: t22-p10
  map: paper
  category: crowd
  language: en
  send_time: 2026-11-04 09:30
  subject: "PhD defense Friday 14:00 in 1D-201 - please keep the room free"
  text: |
    Hi everyone,

    Li Hua will defend her PhD thesis this Friday (6 Nov) from 14:00 to 16:30 in
    the meeting room 1D-201. Please do not enter or deliver anything to the room
    during the defense. We expect about 40 guests, who will gather in the small
    corridor in front of the offices 1D-203.A-E before and after the talk, so
    that corridor will be crowded.

    Cheers, Mars Lab
  relevant: true
  hard: [E1d-F2-07]
  soft: [E1d-F2-COR-03]
  window: [2026-11-06 14:00, 2026-11-06 16:30]
- id: t22-p11
  map: paper
  category: crowd
  language: zh
  send_time: 2026-11-03 08:50
  subject: "期中考试考场安排（E1楼B区一层）"
  text: |
    各位同学：
    《线性代数》期中考试定于11月5日（周四）13:30-15:30举行，考场为1B-101、1B-103、1B-105。
    考场自13:00起封闭，仅考生和监考老师可进入，其他人员请勿进入。
    开考前一楼大厅会有大量考生候考排队，请过往人员尽量绕行。
    教务处
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10]
  soft: [E1-F1-COR-01]
  window: [2026-11-05 13:00, 2026-11-05 15:30]
- id: t22-p12
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-11-05 18:05
  subject: "Mars Lab Open Day 周六 开放日"
  text: |
    Hi all 👋 周六 Nov 7 我们 Mars Lab (1D-105) 有 Open Lab Day，10:00-16:00，
    大概会有 100+ 高中生和家长来参观。lab 里面和 D区一楼 main corridor 会很挤，
    robots 能绕就绕一下哈 🙏
  relevant: true
  hard: []
  soft: [E1d-F1-13, E1d-F1-COR-01]
  window: [2026-11-07 10:00, 2026-11-07 16:00]
- id: t22-p13
  map: paper
  category: security
  language: de
  send_time: 2026-11-03 15:00
  subject: "Sicherheitsmaßnahmen Delegationsbesuch Mittwoch"
  text: |
    Sehr geehrte Damen und Herren,

    anlässlich des Besuchs einer Regierungsdelegation am Mittwoch, 4. November,
    wird der VIP-Konferenzraum 1B-109 ab 08:00 Uhr vom Sicherheitsdienst
    durchsucht und bis 12:00 Uhr versiegelt. In derselben Zeit ist die Lobby im
    Erdgeschoss abgesperrt und nur für die Delegation zugänglich; ein Durchgang
    für Mitarbeitende, Lieferungen und Roboter ist nicht möglich.

    Wir bitten um Ihr Verständnis.
    Abteilung Sicherheit
  relevant: true
  hard: [E1b-F1-12, E1-F1-COR-01]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 12:00]
- id: t22-p14
  map: paper
  category: network
  language: en
  send_time: 2026-11-04 17:45
  subject: "Wi-Fi access point replacement, D sector 2F corridors (Thu)"
  text: |
    Dear users,

    IT Services will replace the Wi-Fi access points in the three D-sector
    corridors on the second floor (E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03)
    on Thursday, 5 November, 09:00-18:00. There will be no wireless coverage in
    these corridors during the work. Wired connections in the offices are not
    affected.

    IT Services Helpdesk
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
  window: [2026-11-05 09:00, 2026-11-05 18:00]
- id: t22-p15
  map: paper
  category: network
  language: zh
  send_time: 2026-11-05 16:30
  subject: "网络割接通知"
  text: |
    信息中心网络割接通知
    因核心交换机升级，定于11月6日（周五）22:00至11月7日（周六）02:00对E1楼一层C区
    进行网络割接，届时C区一层有线网络及无线网络将中断约4小时。
    请相关师生提前做好准备。B区、D区网络不受影响。
  relevant: true
  hard: []
  soft: [E1c-F1]
  window: [2026-11-06 22:00, 2026-11-07 02:00]
- id: t22-p16
  map: paper
  category: vertical
  language: en
  send_time: 2026-11-03 09:40
  subject: "Elevator E1-P2 out of service"
  text: |
    Elevator E1-P2 (B sector) is out of service for repair from today 10:00 until
    further notice. Please use elevators E1-P1 or E1-S1 at the main lobby instead.
    We will inform you when the repair is complete.
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-11-03 10:00, open]
- id: t22-p17
  map: paper
  category: vertical
  language: zh
  send_time: 2026-11-03 17:10
  subject: "E1-ST-08楼梯封闭"
  text: |
    通知：D区E1-ST-08楼梯扶手松动需维修，11月4日（周三）全天封闭（0:00-24:00），
    上下楼请走E1-ST-09楼梯或乘坐电梯。
  relevant: true
  hard: [E1-ST-08]
  soft: []
  window: [2026-11-04 00:00, 2026-11-04 23:59]
- id: t22-p18
  map: paper
  category: weather
  language: en
  send_time: 2026-11-06 11:00
  subject: "Strong wind warning: balconies and outdoor areas closed"
  text: |
    Due to the orange strong-wind warning issued by the Shanghai Meteorological
    Service, both balconies of the B sector (E1b-F1-BAL and E1b-F2-BAL) and all
    outdoor areas around the building are closed from today 18:00 until the
    warning is lifted. Please secure all windows before you leave.
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL, outdoor]
  soft: []
  window: [2026-11-06 18:00, open]
- id: t22-p19
  map: paper
  category: service
  language: zh
  send_time: 2026-11-05 09:15
  subject: "配电检修停电通知"
  text: |
    各位老师：
    因配电箱检修，11月7日（周六）8:00-12:00 1D-105（Mars Lab）和1D-107两个房间停电，
    期间房间上锁，任何人员不得进入，也请不要安排机器人送货。
    停电前请关闭实验设备并保存数据。
    后勤保障部
  relevant: true
  hard: [E1d-F1-13, E1d-F1-14]
  soft: []
  window: [2026-11-07 08:00, 2026-11-07 12:00]
- id: t22-p20
  map: paper
  category: time
  language: en
  send_time: 2026-11-04 08:30
  subject: "RE: Elevator E1-P2 out of service"
  text: |
    Update: the spare part for E1-P2 arrives only tomorrow, so the elevator will
    stay out of service until Thursday 5 November, 18:00.

    > Elevator E1-P2 (B sector) is out of service for repair from today 10:00
    > until further notice. Please use elevators E1-P1 or E1-S1 at the main lobby
    > instead.
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-11-03 10:00, 2026-11-05 18:00]
  before: [t22-p16]
- id: t22-p21
  map: paper
  category: time
  language: zh
  send_time: 2026-11-03 11:00
  subject: "【更正】1D-104设备盘点改期"
  text: |
    更正：原定11月4日（周三）在1D-104进行的资产盘点改到11月5日（周四），时间不变（9:00-17:00），
    周四盘点期间房间仍然封闭。周三1D-104正常使用。
  relevant: true
  hard: [E1d-F1-04]
  soft: []
  window: [2026-11-05 09:00, 2026-11-05 17:00]
  before: [t22-p01]
- id: t22-p22
  map: paper
  category: end
  language: mixed
  send_time: 2026-11-04 15:10
  subject: "E1-ST-08 楼梯 reopened"
  text: |
    Good news: E1-ST-08 扶手 repair 提前完成了，楼梯从现在起恢复开放 ✅ reopened, 大家可以正常走了。
  relevant: true
  hard: []
  soft: []
  before: [t22-p17]
  lifted: [E1-ST-08]
- id: t22-p23
  map: paper
  category: end
  language: de
  send_time: 2026-11-04 10:40
  subject: "Lobby wieder frei - VIP-Raum bleibt bis 14 Uhr gesperrt"
  text: |
    Liebe Kolleginnen und Kollegen,

    die Delegation hat das Gebäude früher als geplant verlassen. Die Lobby ist ab
    sofort wieder für alle offen. Der VIP-Konferenzraum 1B-109 bleibt jedoch für
    die Nachbesprechung bis 14:00 Uhr gesperrt.

    Abteilung Sicherheit
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 14:00]
  before: [t22-p13]
  lifted: [E1-F1-COR-01]
- id: t22-p24
  map: paper
  category: negative
  language: en
  send_time: 2026-11-02 13:25
  subject: "Meeting room 1D-101 is NOT closed this week"
  text: |
    Hi all, several people asked: the booking system showed 1D-101 as "blocked"
    for the whole week. That was a glitch in the calendar sync. The meeting room
    is open and available as usual; nothing is closed there.
  relevant: false
- id: t22-p25
  map: paper
  category: negative
  language: zh
  send_time: 2026-11-04 16:00
  subject: "取消：周四消防喷淋检查"
  text: |
    各位老师：
    原定本周四（11月5日）上午在1B-104、1B-108进行的消防喷淋检查因厂家人员调整取消，
    两个房间周四正常使用，无需清空。新的检查时间另行通知。
    楼宇服务中心
  relevant: true
  hard: []
  soft: []
  before: [t22-p07]
  lifted: [E1b-F1-03, E1b-F1-05]
- id: t22-p26
  map: paper
  category: foreign
  language: de
  send_time: 2026-11-02 11:45
  subject: "Sperrung 3. OG im Gebäude SPST"
  text: |
    Hallo zusammen,

    zur Info: Im Gebäude der School of Physical Science and Technology (SPST)
    ist das gesamte 3. Obergeschoss vom 3. bis 6. November wegen Asbestsanierung
    gesperrt. Das SIST-Gebäude ist davon nicht betroffen.

    Gruß, Martin
  relevant: false
- id: t22-p27
  map: paper
  category: foreign
  language: zh
  send_time: 2026-11-06 08:20
  subject: "转发：学生生活园区5号楼电梯维修"
  text: |
    ---------- 转发的邮件 ----------
    发件人：学生社区管理中心
    各位同学：学生生活园区5号楼东侧电梯将于11月7日至11月9日进行维修，期间停止使用，
    请住在该楼的同学走楼梯。给大家带来不便，敬请谅解。
  relevant: false
- id: t22-p28
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-11-02 15:00
  subject: "SIST Robotics Seminar: SLAM in the wild (Wed 16:00, 1D-201)"
  text: |
    SIST Robotics Seminar
    Speaker: Dr. Anna Keller (ETH Zurich)
    Title: "SLAM in the wild: lessons from ten years of field robotics"
    Time: Wednesday, 4 November, 16:00-17:00
    Venue: meeting room 1D-201 (E1 building, D sector, 2nd floor)
    Host: Prof. Soeren Schwertfeger
    Coffee and cookies will be served. All are welcome!
  relevant: false
- id: t22-p29
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-11-04 21:13
  subject: "失物招领 lost & found"
  text: |
    有人在 1B-107 教室捡到一个黑色 ThinkPad charger 🔌，已经放在 1B-106 Fujing Xie 老师办公室门口的桌子上，
    whoever lost it please pick up 明天之前～
  relevant: false
- id: t22-p30
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-11-06 14:02
  subject: "下午茶 afternoon tea 今天 4pm"
  text: |
    【工会福利】今天 Friday 4pm 在 1D-102 有 afternoon tea 🍰☕，蛋糕和水果，先到先得，
    记得带自己的杯子 bring your own cup！
  relevant: false
- id: t22-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-11-02 10:20
  subject: "紧急：C区二楼1A-204、1A-206临时封闭"
  text: |
    紧急通知！
    今天上午在1A-204闻到刺激性气味，疑似试剂泄漏。为安全起见，1A-204和相邻的1A-206两间实验室
    即刻起封闭，待安全处检查后再开放。请大家不要进入，机器人也暂停往这两间送东西。
    其他房间正常。
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08]
  soft: []
  window: [2026-11-02 10:20, open]
- id: t22-u02
  map: utm
  category: closure
  language: en
  send_time: 2026-11-02 16:00
  subject: "D sector 2nd floor closed on Sunday (electrical safety test)"
  text: |
    Dear building users,

    For a building-wide electrical safety test, the complete D sector on the
    second floor (all offices, labs, meeting room and corridors of E1d-F2) will be
    closed on Sunday, 8 November, from 07:00 to 19:00. Please make sure no
    experiments are running and all personal items are taken out on Saturday.

    Building Management
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-11-08 07:00, 2026-11-08 19:00]
- id: t22-u03
  map: utm
  category: renovation
  language: de
  send_time: 2026-11-02 07:45
  subject: "Umbau Raum 1A-203 diese Woche"
  text: |
    Liebe alle,

    der Raum 1A-203 im 2. OG (C-Sektor) wird von heute, Montag 2.11., 08:00 Uhr
    bis Freitag 6.11., 17:00 Uhr zu einem Besprechungsraum umgebaut und ist in
    dieser Zeit gesperrt. Im Hauptflur des C-Sektors (E1c-F2-COR-01) steht
    teilweise Baumaterial; bitte dort langsam und vorsichtig gehen bzw. den Flur
    nach Möglichkeit meiden.

    Danke für euer Verständnis!
  relevant: true
  hard: [E1c-F2-02]
  soft: [E1c-F2-COR-01]
  window: [2026-11-02 08:00, 2026-11-06 17:00]
- id: t22-u04
  map: utm
  category: maintenance
  language: en
  send_time: 2026-11-02 12:30
  subject: "Ceiling panel replacement, corridor E1b-F2-COR-03 (Tue afternoon)"
  text: |
    Hi,
    on Tuesday 3 November from 13:00 to 17:00 the ceiling panels in the side
    corridor E1b-F2-COR-03 (B sector, 2F) will be replaced. There will be a
    scaffold in the corridor; it stays passable but narrow, so please avoid it if
    you can. Rooms 1B-202 and 1B-204 remain accessible.
    Facilities
  relevant: true
  hard: []
  soft: [E1b-F2-COR-03]
  window: [2026-11-03 13:00, 2026-11-03 17:00]
- id: t22-u05
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-11-03 18:40
  subject: "明天 E1d-F1-SE / E1d-F1-WE electrical cabinet 检修"
  text: |
    各位，明天 Wed Nov 4 8:00-18:00 电工要检修 E1d-F1-SE 和 E1d-F1-WE 两个房间里的 electrical cabinet，
    门会一直开着，但是里面有高压，请勿进入 ⚠️ no entry，robot 也不要进。
  relevant: true
  hard: [E1d-F1-SE, E1d-F1-WE]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 18:00]
- id: t22-u06
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-11-05 15:30
  subject: "二楼大厅地毯清洗"
  text: |
    物业通知：
    本周六（11月7日）8:00-14:00对二楼大厅（E1-F2-COR-01）地毯进行深度清洗，
    清洗及晾干期间禁止通行，预计14点后恢复。
    请大家前往二楼B区、D区时走E1-ST-06或E1-ST-09楼梯。
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2026-11-07 08:00, 2026-11-07 14:00]
- id: t22-u07
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-11-03 09:00
  subject: "Career Fair 招聘会 周四 @ 1C-101"
  text: |
    📢 SIST Career Fair 2026 秋季招聘会
    Time: Thu Nov 5, 10:00-16:00
    Place: 1C-101 报告厅
    预计 30+ companies, 上千学生，报告厅和一楼大厅 lobby 会非常拥挤，非参会人员请尽量避开 🙏
  relevant: true
  hard: []
  soft: [E1a-F1-01, E1-F1-COR-01]
  window: [2026-11-05 10:00, 2026-11-05 16:00]
- id: t22-u08
  map: utm
  category: security
  language: en
  send_time: 2026-11-04 13:15
  subject: "Access control upgrade - offices 1D-203.A to 1D-203.E"
  text: |
    Dear colleagues,

    The card readers of offices 1D-203.A, 1D-203.B, 1D-203.C, 1D-203.D and
    1D-203.E will be replaced from Thursday 5 Nov, 18:00 until Friday 6 Nov,
    09:00. During this time the doors stay locked and badges will not work.
    Nobody can enter these offices; please schedule deliveries for Friday
    morning.

    Campus Security Office
  relevant: true
  hard: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-11-05 18:00, 2026-11-06 09:00]
- id: t22-u09
  map: utm
  category: network
  language: de
  send_time: 2026-11-02 18:20
  subject: "WLAN-Unterbrechung B-Sektor EG, Dienstag Mittag"
  text: |
    Hallo,

    am Dienstag, 3.11., zwischen 12:00 und 14:00 Uhr wird im gesamten B-Sektor
    des Erdgeschosses das WLAN abgeschaltet (Firmware-Update der Controller).
    Kabelgebundene Anschlüsse funktionieren weiter.

    IT-Service
  relevant: true
  hard: []
  soft: [E1b-F1]
  window: [2026-11-03 12:00, 2026-11-03 14:00]
- id: t22-u10
  map: utm
  category: vertical
  language: zh
  send_time: 2026-11-02 14:00
  subject: "D区电梯年检停运"
  text: |
    特种设备年检通知
    D区E2-P3、E2-P4两部电梯定于11月3日（周二）至11月4日（周三）进行年度检验，
    检验期间两部电梯全天停运。上下楼请走E1-ST-09楼梯，或使用大厅的E1-P1、E1-S1电梯。
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-11-03 00:00, 2026-11-04 23:59]
- id: t22-u11
  map: utm
  category: vertical
  language: en
  send_time: 2026-11-05 11:30
  subject: "All elevators stopped Saturday morning (fire lift test)"
  text: |
    Please note: all elevators of the E1 building will be stopped on Saturday,
    7 November, from 06:00 to 10:00 for the annual fire-service lift test.
    The stairs can be used as normal.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-11-07 06:00, 2026-11-07 10:00]
- id: t22-u12
  map: utm
  category: weather
  language: mixed
  send_time: 2026-11-05 13:10
  subject: "暴雨 heavy rain - 门口积水"
  text: |
    外面暴雨 heavy rain 🌧️，楼门口和外面的路全是积水 flooded，
    robots 今天别出楼了，预计到 18:00 雨才停。楼里面一切正常。
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-11-05 13:10, 2026-11-05 18:00]
- id: t22-u13
  map: utm
  category: service
  language: en
  send_time: 2026-11-04 10:00
  subject: "Air-conditioning service in C sector ground-floor rooms (Friday)"
  text: |
    Dear occupants of rooms 1A-101, 1A-103, 1A-105, 1A-107, 1A-109 and 1A-111,

    the HVAC contractor will service the fan-coil units inside your rooms on
    Friday 6 November between 09:00 and 12:00. The rooms will be closed while the
    technicians work (no entry, no deliveries). Rooms on the other side of the
    corridor (1A-104 to 1A-108) are not affected.

    Facilities Management
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05, E1c-F1-06]
  soft: []
  window: [2026-11-06 09:00, 2026-11-06 12:00]
- id: t22-u14
  map: utm
  category: time
  language: zh
  send_time: 2026-11-04 09:45
  subject: "D区二楼封闭时间调整"
  text: |
    各位老师：
    11月8日（周日）D区二楼电气安全测试时间调整为9:00-15:00（原定7:00-19:00），
    封闭范围不变，仍为D区二楼全部区域。
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-11-08 09:00, 2026-11-08 15:00]
  before: [t22-u02]
- id: t22-u15
  map: utm
  category: end
  language: en
  send_time: 2026-11-03 16:05
  subject: "1A-204 and 1A-206 reopened"
  text: |
    Hi all, the safety office has checked both labs: it was a broken bottle of
    cleaning agent, no hazardous leak. Labs 1A-204 and 1A-206 are open again as
    of now. Thanks for your patience.
  relevant: true
  hard: []
  soft: []
  before: [t22-u01]
  lifted: [E1c-F2-07, E1c-F2-08]
- id: t22-u16
  map: utm
  category: end
  language: zh
  send_time: 2026-11-03 17:30
  subject: "E2-P4已恢复运行"
  text: |
    E2-P4电梯今天已检验合格，现已恢复运行；E2-P3按计划明天（11月4日）继续检验，
    明天仍停运，请大家继续绕行。
  relevant: true
  hard: [E2-P3]
  soft: []
  window: [2026-11-03 00:00, 2026-11-04 23:59]
  before: [t22-u10]
  lifted: [E2-P4]
- id: t22-u17
  map: utm
  category: negative
  language: de
  send_time: 2026-11-02 17:05
  subject: "Korrektur: Flur E1b-F2-COR-03 NICHT betroffen"
  text: |
    Korrektur zu meiner Mail von heute Mittag: Die Deckenplatten werden doch
    nicht im Flur E1b-F2-COR-03 getauscht, sondern nur im Lagerraum der Firma.
    Der Flur ist am Dienstag also ganz normal nutzbar, es gibt kein Gerüst.
  relevant: true
  hard: []
  soft: []
  before: [t22-u04]
  lifted: [E1b-F2-COR-03]
- id: t22-u18
  map: utm
  category: foreign
  language: en
  send_time: 2026-11-03 12:00
  subject: "FW: Elevator maintenance in building E3"
  text: |
    ---------- Forwarded message ----------
    From: E3 Building Management
    Dear all, elevator No. 2 in building E3 will be under maintenance on
    Thursday 5 Nov, 09:00-17:00. Please use elevator No. 1 or the stairs.
  relevant: false
- id: t22-u19
  map: utm
  category: foreign
  language: mixed
  send_time: 2026-11-06 19:30
  subject: "张江实验室 building 周末停电"
  text: |
    FYI：张江实验室 Zhangjiang Lab 那边的 building 2 本周末 Sat-Sun 整栋停电，
    我们在那边的服务器 cluster 会 down，跟 SIST 楼没关系哈。
  relevant: false
- id: t22-u20
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-11-04 12:10
  subject: "周五组会+披萨"
  text: |
    大家好，本周五（11月6日）中午12点组会在1D-201开，会后有披萨🍕，
    请各位同学准备好本周进展slides。Soeren老师会参加。
  relevant: false
- id: t22-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-11-02 09:10
  subject: "Meeting room 2A-203 unavailable on Wednesday"
  text: |
    Hi all,

    meeting room 2A-203 is reserved for faculty hiring interviews on Wednesday,
    4 November, 08:00-18:00. The room will be closed to everyone else that day,
    and please do not send the robot there with deliveries or catering.
    For your own meetings please book 2B-203 instead.

    Thanks,
    Department Office
  relevant: true
  hard: [SBa-F2-03]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 18:00]
- id: t22-d02
  map: demo
  category: closure
  language: de
  send_time: 2026-11-03 07:55
  subject: "Serverraum 1B-190 ab sofort gesperrt"
  text: |
    Liebe Kolleginnen und Kollegen,

    heute Nacht hat der Brandmelder im Serverraum 1B-190 ausgelöst. Der Raum
    ist ab sofort bis auf Weiteres gesperrt, bis die Feuerwehr die Ursache
    geklärt hat. Das Büro 1B-101 (Daniel Okafor), durch das man zum Serverraum
    gelangt, bleibt normal geöffnet.

    Viele Grüße
    Haustechnik
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-11-03 07:55, open]
- id: t22-d03
  map: demo
  category: closure
  language: zh
  send_time: 2026-11-05 16:40
  subject: "周六二楼C区封闭（消防演练准备）"
  text: |
    各位老师同学：
    为准备下周的消防演练，11月7日（周六）全天二楼C区（含走廊、各办公室、实验室和储藏室）封闭，
    请勿进入。二楼A区、B区不受影响。
    安全办公室
  relevant: true
  hard: [SBc-F2]
  soft: []
  window: [2026-11-07 00:00, 2026-11-07 23:59]
- id: t22-d04
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-11-02 10:30
  subject: "Kitchen 1C-108 厨房翻新"
  text: |
    Dear all / 各位：
    一楼 kitchen 1C-108 从 Nov 3 (Tue) 08:00 到 Nov 6 (Fri) 18:00 翻新 renovation，期间关闭。
    咖啡机暂时搬到 1B-103 meeting room，微波炉在 2C-208 旁边 ☕
    Sorry for the inconvenience!
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-11-03 08:00, 2026-11-06 18:00]
- id: t22-d05
  map: demo
  category: maintenance
  language: en
  send_time: 2026-11-02 15:20
  subject: "Fume hood maintenance, robotics lab 1C-102"
  text: |
    Dear lab members,
    the fume hoods in the robotics lab (1C-102) will be serviced on Tuesday,
    3 November, 13:00-16:00. The lab is closed during this time. Please pause all
    experiments and do not let the delivery robot in.
    Lab Safety Officer
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-11-03 13:00, 2026-11-03 16:00]
- id: t22-d06
  map: demo
  category: maintenance
  language: de
  send_time: 2026-11-04 12:00
  subject: "Lüftungswartung Flur A-Sektor 2. OG"
  text: |
    Hallo zusammen,
    am Donnerstag, 5.11., von 9 bis 12 Uhr wird die Lüftung im Flur des
    A-Sektors im 2. OG gewartet. Im Flur stehen Leitern, Durchgang ist möglich,
    aber bitte nur mit Vorsicht; wer kann, nimmt einen anderen Weg.
    Grüße, Technik
  relevant: true
  hard: []
  soft: [SBa-F2-COR]
  window: [2026-11-05 09:00, 2026-11-05 12:00]
- id: t22-d07
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-11-03 18:00
  subject: "明早大厅洗地"
  text: |
    保洁通知：明天早上7点到9点一楼大厅（1B-100）洗地，地面湿滑，请小心慢行～
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-11-04 07:00, 2026-11-04 09:00]
- id: t22-d08
  map: demo
  category: cleaning
  language: en
  send_time: 2026-11-03 10:15
  subject: "2nd floor washrooms closed Friday afternoon"
  text: |
    Deep cleaning of all washrooms on the second floor (2A-205, 2B-205, 2C-204)
    on Friday 6 November, 14:00-15:30. The washrooms will be closed. Washrooms
    on the ground floor stay open.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2026-11-06 14:00, 2026-11-06 15:30]
- id: t22-d09
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-11-04 14:25
  subject: "PhD welcome party 周四 main hall"
  text: |
    🎉 New PhD students welcome party!
    周四 Thu Nov 5, 17:00-19:30, 一楼 main hall，有 food & drinks，预计 150 人左右，
    大厅会很挤 crowded，机器人经过的话请慢一点或者绕开~
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-11-05 17:00, 2026-11-05 19:30]
- id: t22-d10
  map: demo
  category: crowd
  language: de
  send_time: 2026-11-04 08:05
  subject: "Klausur Robotik I am Freitag - 1A-108"
  text: |
    Liebe Studierende, liebe Mitarbeitende,

    die Klausur „Robotik I" findet am Freitag, 6.11., von 10:00 bis 12:00 Uhr im
    Seminarraum 1A-108 statt. Der Raum darf während der Prüfung nicht betreten
    werden. Ab 9:30 Uhr warten ca. 80 Studierende im Flur des A-Sektors im EG;
    dort wird es bis Prüfungsende sehr voll sein.

    Prüfungsamt
  relevant: true
  hard: [SBa-F1-08]
  soft: [SBa-F1-COR]
  window: [2026-11-06 09:30, 2026-11-06 12:00]
- id: t22-d11
  map: demo
  category: security
  language: zh
  send_time: 2026-11-04 20:15
  subject: "二楼服务器机房门禁故障"
  text: |
    安全提醒：二楼服务器机房（2B-290）门禁系统故障，门无法正常上锁。
    即日起至维修完成前，机房禁止任何人员及机器人进入，保卫处已安排巡查。
    2B-201办公室不受影响。
  relevant: true
  hard: [SBb-F2-UT]
  soft: []
  window: [2026-11-04 20:15, open]
- id: t22-d12
  map: demo
  category: network
  language: en
  send_time: 2026-11-03 17:00
  subject: "No Wi-Fi on the 2nd floor Wednesday evening"
  text: |
    Hello,

    the networking lab (2C-202) together with IT will reconfigure the wireless
    controllers. On Wednesday 4 November, 20:00-23:00, there will be no Wi-Fi
    anywhere on the second floor. The ground floor is not affected.

    IT / Networking Lab
  relevant: true
  hard: []
  soft: [SB-F2]
  window: [2026-11-04 20:00, 2026-11-04 23:00]
- id: t22-d13
  map: demo
  category: network
  language: mixed
  send_time: 2026-11-02 16:45
  subject: "A区一楼走廊 Wi-Fi AP 更换"
  text: |
    明天 Tue Nov 3 10:00-11:30 IT 要换 A区一楼走廊的 Wi-Fi AP，那段 corridor signal 会断，
    机器人尽量别在那边跑 / robots should avoid it if possible. 办公室里有线网不受影响。
  relevant: true
  hard: []
  soft: [SBa-F1-COR]
  window: [2026-11-03 10:00, 2026-11-03 11:30]
- id: t22-d14
  map: demo
  category: vertical
  language: zh
  send_time: 2026-11-02 11:50
  subject: "1号电梯停用维修"
  text: |
    通知：1号电梯（SB-E1）因曳引机故障，今天（11月2日）13:00起停用维修，预计11月6日（周五）18:00恢复。
    期间请使用2号电梯或A区、C区楼梯。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-11-02 13:00, 2026-11-06 18:00]
- id: t22-d15
  map: demo
  category: vertical
  language: en
  send_time: 2026-11-05 09:40
  subject: "Stairwell C closed this weekend"
  text: |
    The stairwell in the C sector (both floors) will be closed for repainting the
    handrails from Saturday 7 Nov 08:00 to Sunday 8 Nov 20:00. Please use
    stairwell A or the elevators.
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-11-07 08:00, 2026-11-08 20:00]
- id: t22-d16
  map: demo
  category: weather
  language: de
  send_time: 2026-11-05 10:30
  subject: "Sturmwarnung: Außenbereich gesperrt"
  text: |
    Achtung: Wegen einer Sturmwarnung ist das Campusgelände rund um das Gebäude
    von Donnerstag, 5.11., 14:00 Uhr bis Freitag, 6.11., 08:00 Uhr gesperrt.
    Der Haupteingang über die Lobby bleibt geöffnet, im Gebäude gibt es keine
    Einschränkungen.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-11-05 14:00, 2026-11-06 08:00]
- id: t22-d17
  map: demo
  category: service
  language: en
  send_time: 2026-11-06 15:10
  subject: "Water supply interruption on Monday morning - ground floor washrooms"
  text: |
    Dear all,
    due to work on the main water pipe, the ground-floor washrooms 1A-105 and
    1C-104 will be out of service next Monday (9 November) from 08:00 to 12:00.
    The washrooms will be locked. Please use the washrooms on the second floor.
    Facility Services
  relevant: true
  hard: [SBa-F1-05, SBc-F1-04]
  soft: []
  window: [2026-11-09 08:00, 2026-11-09 12:00]
- id: t22-d18
  map: demo
  category: time
  language: mixed
  send_time: 2026-11-05 17:20
  subject: "Fwd: 1号电梯停用维修 - 延期 delayed"
  text: |
    Update：零件没到 spare part delayed，1号电梯 SB-E1 的维修延期，now expected back Monday Nov 9, 12:00。
    ---------- Forwarded message ----------
    通知：1号电梯（SB-E1）因曳引机故障，今天（11月2日）13:00起停用维修，预计11月6日（周五）18:00恢复。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-11-02 13:00, 2026-11-09 12:00]
  before: [t22-d14]
- id: t22-d19
  map: demo
  category: end
  language: zh
  send_time: 2026-11-03 15:30
  subject: "1B-190机房已恢复开放"
  text: |
    各位：经消防部门检查，1B-190服务器机房的报警为烟感探头误报，机房现已恢复正常，可以正常进入。
  relevant: true
  hard: []
  soft: []
  before: [t22-d02]
  lifted: [SBb-F1-UT]
- id: t22-d20
  map: demo
  category: end
  language: en
  send_time: 2026-11-07 09:50
  subject: "2nd floor C sector partially reopened"
  text: |
    Update on today's closure: the fire-drill preparation only needs the storage
    room 2C-208. The rest of the C sector on the second floor (corridor, offices
    and labs) is open again as of now. 2C-208 stays closed until the end of today.
    (Stairwell C remains closed this weekend anyway for the handrail painting, see
    the separate notice.)
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-11-07 00:00, 2026-11-07 23:59]
  before: [t22-d03]
  lifted: [SBc-F2-COR, SBc-F2-01, SBc-F2-02, SBc-F2-03, SBc-F2-04, SBc-F2-05, SBc-F2-06, SBc-F2-07]
- id: t22-d21
  map: demo
  category: negative
  language: de
  send_time: 2026-11-05 08:30
  subject: "Reinigung der Toiletten am Freitag entfällt"
  text: |
    Hallo zusammen,
    die für Freitagnachmittag angekündigte Grundreinigung der Toiletten im 2. OG
    (2A-205, 2B-205, 2C-204) entfällt, weil die Reinigungsfirma ausfällt. Die
    Toiletten bleiben also ganz normal geöffnet.
    Gruß, Hausverwaltung
  relevant: true
  hard: []
  soft: []
  before: [t22-d08]
  lifted: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
- id: t22-d22
  map: demo
  category: negative
  language: en
  send_time: 2026-11-06 10:00
  subject: "Clarification: Saturday closure does NOT affect the ground floor"
  text: |
    Several people asked about Saturday: the fire-drill preparation does NOT
    affect the lobby or stairwell A. Deliveries on the ground floor
    and in the A and B sectors of the second floor continue as normal.
  relevant: false
- id: t22-d23
  map: demo
  category: foreign
  language: zh
  send_time: 2026-11-04 09:20
  subject: "北楼报告厅施工"
  text: |
    转发：北楼（行政楼）一层报告厅从11月4日起施工两周，期间北楼西门封闭。
    与本楼无关，仅供参考。
  relevant: false
- id: t22-d24
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-11-03 13:40
  subject: "Found: blue umbrella"
  text: |
    Someone left a blue umbrella in meeting room 1A-103 after yesterday's group
    meeting. You can pick it up from Ravi Menon in office 1A-102.
  relevant: false
- id: t22-d25
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-11-02 12:00
  subject: "HRI lab 招募 user study 被试"
  text: |
    HRI lab (2C-206) 招募 user study 被试 participants！每人约 45 分钟，报酬 50 元 💰，
    时间 Nov 3-6 任选，报名请填问卷 link 或直接来 2C-206 找 Mei Chen 老师（2C-207）。
  relevant: false
- id: t22-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-11-02 17:00
  subject: "E1d-F1-13湿实验室明日封闭"
  text: |
    各位老师同学：
    明天（11月3日）9:00-15:00，E1d-F1-13测试实验研究室（湿）进行危化品入库和清点，
    期间实验室封闭，除危化品管理员外任何人不得进入，机器人也请不要进入。
    隔壁E1d-F1-14正常使用。
    实验室安全与设备管理处
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-11-03 09:00, 2026-11-03 15:00]
- id: t22-c02
  map: cad
  category: closure
  language: en
  send_time: 2026-11-03 09:00
  subject: "Lecture hall E1a-F1-01 closed Thursday afternoon"
  text: |
    Dear all,

    the 363-seat lecture hall E1a-F1-01 will be closed on Thursday, 5 November,
    from 12:00 to 18:00 for the rehearsal of the graduation ceremony (stage,
    lighting and sound setup). Please do not enter the hall during that time.

    Events Office
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-11-05 12:00, 2026-11-05 18:00]
- id: t22-c03
  map: cad
  category: renovation
  language: zh
  send_time: 2026-11-02 08:05
  subject: "E2-F1-11、E2-F1-12改造施工"
  text: |
    【施工公告】
    为建设研讨室，E2-F1-11、E2-F1-12两间房于11月2日（周一）8:00至11月13日（周五）18:00进行改造施工，
    施工期间封闭，禁止无关人员进入。周边微型教室正常上课，施工方将尽量降低噪音。
    基建处
  relevant: true
  hard: ["E2-F1-11", "E2-F1-12"]
  soft: []
  window: [2026-11-02 08:00, 2026-11-13 18:00]
- id: t22-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-11-04 15:45
  subject: "一楼会议室 周末 upgrade"
  text: |
    Hi 各位，一楼会议室这周末要换地毯 + 投影 upgrade，
    from Fri Nov 6 18:00 到 Sun Nov 8 22:00 closed，期间不能预约也不能进哦。
    下周一恢复 booking ✅
  relevant: true
  hard: ["会议室"]
  soft: []
  window: [2026-11-06 18:00, 2026-11-08 22:00]
- id: t22-c05
  map: cad
  category: maintenance
  language: en
  send_time: 2026-11-03 11:20
  subject: "HVAC plant room maintenance on Wednesday"
  text: |
    Hello,

    on Wednesday 4 November, 08:30-16:30, the air-handling units in the plant
    rooms E1d-F1-02 and E2-F1-15 will be overhauled. The doors will be propped
    open for the technicians, but the rooms are a work zone: keep out, and no
    robot access.

    Facilities Management
  relevant: true
  hard: ["E1d-F1-02 空调机房", "E2-F1-15 空调机房"]
  soft: []
  window: [2026-11-04 08:30, 2026-11-04 16:30]
- id: t22-c06
  map: cad
  category: maintenance
  language: de
  send_time: 2026-11-02 14:30
  subject: "Wartung der Heißwasserspender (开水间) am Dienstag"
  text: |
    Hallo zusammen,
    am Dienstag, 3.11., von 14 bis 16 Uhr werden die Heißwasserspender in beiden
    Teeküchen (开水间) im Erdgeschoss entkalkt. Bitte die Räume in dieser Zeit
    nicht betreten, es wird mit Entkalkungsmittel gearbeitet.
    Danke!
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-11-03 14:00, 2026-11-03 16:00]
- id: t22-c07
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-11-04 17:30
  subject: "淋浴间、残卫深度清洁"
  text: |
    保洁通知：11月5日（周四）10:00-11:00 对一楼淋浴间和残卫（无障碍卫生间/清洁间）进行深度清洁消毒，
    期间暂停使用，请勿进入，谢谢配合！
  relevant: true
  hard: ["淋浴", "残卫 清洁间"]
  soft: []
  window: [2026-11-05 10:00, 2026-11-05 11:00]
- id: t22-c08
  map: cad
  category: cleaning
  language: en
  send_time: 2026-11-05 14:00
  subject: "Floor waxing in teaching labs E1c-F1-05 and E1c-F1-06 (Saturday)"
  text: |
    Dear colleagues,
    the floors of the teaching labs E1c-F1-05 and E1c-F1-06 will be waxed on
    Saturday 7 November from 09:00. The wax needs to dry, so please keep out of
    both labs until 15:00. Teaching lab E1c-F1-08 is not affected.
    Cleaning Services
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-11-07 09:00, 2026-11-07 15:00]
- id: t22-c09
  map: cad
  category: crowd
  language: zh
  send_time: 2026-11-02 10:00
  subject: "研究生英语期中考试考场安排"
  text: |
    各位同学：
    研究生英语期中考试安排在11月4日（周三）8:00-10:00，考场为E2-F1-13、E2-F1-14、E2-F1-16、E2-F1-17
    四间微型教室。考试期间非考生及无关人员禁止进入考场，请保持安静。
    研究生院
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室", "E2-F1-17 微型教室"]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 10:00]
- id: t22-c10
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-11-04 19:00
  subject: "明天 orientation 大厅签到"
  text: |
    提醒 reminder：明天 Thu Nov 5 13:30-15:00 新生 orientation 在一楼大厅签到 check-in，
    电梯厅那一片会排很长的队 long queue，robot 送东西最好避开这个时间段 🙏
  relevant: true
  hard: []
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-11-05 13:30, 2026-11-05 15:00]
- id: t22-c11
  map: cad
  category: security
  language: en
  send_time: 2026-11-04 16:10
  subject: "Laser safety: no entry to wet lab E1d-F1-14"
  text: |
    LASER SAFETY NOTICE
    A class-4 laser experiment will run in the wet test lab E1d-F1-14
    continuously from Thursday 5 Nov, 09:00 until Friday 6 Nov, 18:00. The door
    interlock will be active and the warning light on. Unauthorised persons and
    robots must not enter. Neighbouring lab E1d-F1-13 can be used normally.
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-11-05 09:00, 2026-11-06 18:00]
- id: t22-c12
  map: cad
  category: network
  language: zh
  send_time: 2026-11-05 11:00
  subject: "E1b-F1-07/08网络改造"
  text: |
    信息中心通知：11月6日（周五）9:00-17:00对E1b-F1-07、E1b-F1-08两间理论与计算研究室进行网络布线改造，
    期间无线信号不稳定、有线网络间断。房间可正常使用。
  relevant: true
  hard: []
  soft: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2026-11-06 09:00, 2026-11-06 17:00]
- id: t22-c13
  map: cad
  category: weather
  language: zh
  send_time: 2026-11-04 18:30
  subject: "大风预警：阳台关闭"
  text: |
    气象台发布大风蓝色预警，为安全起见，一楼阳台11月5日（周四）至11月6日（周五）关闭，
    请勿在阳台逗留、晾晒物品。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-11-05 00:00, 2026-11-06 23:59]
- id: t22-c14
  map: cad
  category: service
  language: en
  send_time: 2026-11-05 12:15
  subject: "Power cut offices E1d-F1-08 to E1d-F1-12 on Sunday morning"
  text: |
    Dear colleagues,

    because of switchgear servicing, the offices E1d-F1-08, E1d-F1-09,
    E1d-F1-10, E1d-F1-11 and E1d-F1-12 will have no power on Sunday 8 November
    from 07:00 to 12:00. The offices will be locked during the work; please do
    not schedule robot deliveries to them that morning.

    Power & Utilities
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09", "E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2026-11-08 07:00, 2026-11-08 12:00]
- id: t22-c15
  map: cad
  category: time
  language: de
  send_time: 2026-11-04 10:30
  subject: "AW: Hörsaal E1a-F1-01 am Donnerstag gesperrt - neue Zeiten"
  text: |
    Korrektur: Die Generalprobe im Hörsaal E1a-F1-01 beginnt bereits um 10:00 Uhr
    und dauert bis 20:00 Uhr. Der Hörsaal ist am Donnerstag also von 10 bis 20 Uhr
    gesperrt.

    > the 363-seat lecture hall E1a-F1-01 will be closed on Thursday, 5 November,
    > from 12:00 to 18:00 for the rehearsal of the graduation ceremony
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-11-05 10:00, 2026-11-05 20:00]
  before: [t22-c02]
- id: t22-c16
  map: cad
  category: end
  language: zh
  send_time: 2026-11-03 13:20
  subject: "E1d-F1-13已恢复开放"
  text: |
    E1d-F1-13危化品入库提前完成，实验室现已恢复开放，大家可以正常进出了。
  relevant: true
  hard: []
  soft: []
  before: [t22-c01]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
- id: t22-c17
  map: cad
  category: negative
  language: en
  send_time: 2026-11-03 15:40
  subject: "Test labs E1d-F1-03 and E1d-F1-04 are open as usual"
  text: |
    To avoid confusion: the maintenance work in the plant room next door does NOT
    affect the dry test labs E1d-F1-03 and E1d-F1-04. Both labs stay open and
    deliveries can go ahead as normal.
  relevant: false
- id: t22-c18
  map: cad
  category: negative
  language: zh
  send_time: 2026-11-03 12:00
  subject: "考场调整：E2-F1-16、E2-F1-17不再作为考场"
  text: |
    因报名人数减少，明天（11月4日）研究生英语期中考试只使用E2-F1-13、E2-F1-14两间教室，
    E2-F1-16、E2-F1-17取消考场安排，正常使用。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-11-04 08:00, 2026-11-04 10:00]
  before: [t22-c09]
  lifted: ["E2-F1-16 微型教室", "E2-F1-17 微型教室"]
- id: t22-c19
  map: cad
  category: foreign
  language: en
  send_time: 2026-11-02 13:00
  subject: "FW: Lecture hall renovation in building E3"
  text: |
    ---------- Forwarded message ----------
    The lecture hall on the ground floor of building E3 will be renovated from
    2 to 20 November and is closed during this period. Classes have been moved
    to other buildings.
  relevant: false
- id: t22-c20
  map: cad
  category: foreign
  language: zh
  send_time: 2026-11-05 08:45
  subject: "生命学院B座停电通知"
  text: |
    转自生命科学与技术学院：11月7日（周六）8:00-18:00 生命学院大楼B座全楼停电，
    请B座各实验室提前做好准备。信息学院大楼不受影响。
  relevant: false
- id: t22-c21
  map: cad
  category: foreign
  language: mixed
  send_time: 2026-11-06 16:20
  subject: "FYI 科学会堂 event 周末封路"
  text: |
    FYI 周末张江科学会堂有 marathon event，海科路 Sat 6:00-12:00 封路 road closed，
    外卖和快递可能会晚到 delivery delays，楼里一切正常。
  relevant: false
- id: t22-c22
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-11-02 11:00
  subject: "第45周食堂菜单"
  text: |
    本周食堂菜单：
    周一 红烧肉、清炒时蔬  周二 宫保鸡丁  周三 番茄牛腩  周四 清蒸鲈鱼  周五 麻辣香锅
    二楼清真窗口照常营业。
  relevant: false
- id: t22-c23
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-11-03 16:30
  subject: "Reading group Thursday 15:00 in the 1F meeting room"
  text: |
    Hi all, our reading group meets again this Thursday at 15:00 in the meeting
    room on the ground floor. This week: "Scene graphs for robot navigation".
    Snacks welcome!
  relevant: false
- id: t22-c24
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-11-06 09:10
  subject: "Fundsache: Schlüsselbund im Hörsaal"
  text: |
    Im Hörsaal E1a-F1-01 wurde gestern ein Schlüsselbund mit rotem Anhänger
    gefunden. Er kann im Büro E1d-F1-10 abgeholt werden.
  relevant: false
- id: t22-c25
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-11-04 09:00
  subject: "开水间 filter 已更换"
  text: |
    开水间饮水机的 filter 滤芯已经换好了 ✅，水质检测 OK，大家放心用～ any problem 找物业。
  relevant: false
