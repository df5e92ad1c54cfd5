# Blind test25 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t25-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-12-14 09:12
  subject: "1D-101 meeting room unavailable on Tuesday"
  text: |
    Dear colleagues,

    the meeting room 1D-101 (ground floor, D sector) will be closed on Tuesday,
    15 December, from 09:00 to 17:00 while the new video-conference system is
    installed. Please do not enter the room during the works.

    If you had a booking, please move your meeting to 1D-201 upstairs, which is
    free all day.

    Thanks,
    SIST Admin Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-12-15 09:00, 2026-12-15 17:00]
- id: t25-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2026-12-14 10:30
  subject: "【施工通知】1B-104 室内装修"
  text: |
    各位老师、同学：

    因实验室改造需要，信息学院1号楼B区一楼 1B-104 房间将进行室内装修，
    施工时间为12月15日（周二）08:00 至 12月18日（周五）18:00。
    施工期间该房间禁止无关人员进入，请大家注意绕行。
    隔壁的 1B-102 不受影响，可正常使用。

    如有疑问请联系物业（分机 8123）。
    学院综合办
  relevant: true
  hard: [E1b-F1-03]
  soft: []
  window: [2026-12-15 08:00, 2026-12-18 18:00]
- id: t25-p03
  map: paper
  category: vertical
  language: de
  send_time: 2026-12-14 16:05
  subject: "Wartung Aufzug E1-P2 am Mittwoch"
  text: |
    Hallo zusammen,

    am Mittwoch, den 16.12., wird der Aufzug E1-P2 (am Eingang zum B-Sektor)
    von 08:00 bis 12:00 Uhr gewartet und ist in dieser Zeit außer Betrieb.
    Bitte nutzt den Aufzug E1-P1 in der Lobby oder das Treppenhaus.

    Viele Grüße
    Haustechnik
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-12-16 08:00, 2026-12-16 12:00]
- id: t25-p04
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-12-15 11:20
  subject: "地面打蜡 floor waxing - D区一楼"
  text: |
    【物业通知 / Property Notice】
    本周四（12月17日）19:00-23:00 对 D区一楼主走廊 进行地面打蜡，地面湿滑，请尽量避开。
    This Thursday (Dec 17) 19:00-23:00 the main corridor of D sector, 1st floor,
    will be waxed. Floor will be slippery - please avoid it if you can.
    D区各房间可以正常进出，注意脚下。
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-12-17 19:00, 2026-12-17 23:00]
- id: t25-p05
  map: paper
  category: crowd
  language: en
  send_time: 2026-12-14 14:40
  subject: "PhD defense + reception, Wed afternoon"
  text: |
    Hi all,
    Li Wei's PhD defense is on Wednesday (Dec 16) 14:00-17:00 in the VIP
    conference room 1B-109. About 60 guests are expected, and there will be a
    small reception with coffee in the B-sector main corridor right outside the
    room during the same time. Expect it to be crowded there.
    Everybody is welcome!
    -- Lab secretary
  relevant: true
  hard: []
  soft: [E1b-F1-12, E1b-F1-COR-01]
  window: [2026-12-16 14:00, 2026-12-16 17:00]
- id: t25-p06
  map: paper
  category: crowd
  language: zh
  send_time: 2026-12-16 17:45
  subject: "期末考试考场安排（12月18日上午）"
  text: |
    同学们好，
    《线性代数》期末考试定于12月18日（周五）08:00-11:00 举行，考场为：
      1B-101、1B-103、1B-105、1B-107
    考试期间以上教室禁止非考试人员进入。
    请携带学生证，提前15分钟到场。答疑安排在 1B-109 之后另行通知。
    教务处
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: []
  window: [2026-12-18 08:00, 2026-12-18 11:00]
- id: t25-p07
  map: paper
  category: security
  language: en
  send_time: 2026-12-15 09:00
  subject: "Access control upgrade - D sector stairwells locked Friday"
  text: |
    Security Office notice

    On Friday 18 December, 10:00-12:00, the card readers of both D-sector
    stairwells (E1-ST-08 and E1-ST-09) will be replaced. The stairwell doors
    will be locked during this time. The D-sector lifts work as usual.

    We apologise for the inconvenience.
  relevant: true
  hard: [E1-ST-08, E1-ST-09]
  soft: []
  window: [2026-12-18 10:00, 2026-12-18 12:00]
- id: t25-p08
  map: paper
  category: network
  language: zh
  send_time: 2026-12-15 18:02
  subject: "C区一楼无线网络升级"
  text: |
    信息中心通知：
    12月16日（周三）13:00-17:00 将对1号楼C区一楼的无线AP进行更换升级，
    期间C区一楼 Wi-Fi 信号会间断，有线网络不受影响。请提前做好准备。
    给大家带来不便，敬请谅解。
  relevant: true
  hard: []
  soft: [E1c-F1]
  window: [2026-12-16 13:00, 2026-12-16 17:00]
- id: t25-p09
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-14 11:00
  subject: "This week's canteen menu"
  text: |
    Canteen menu, week of Dec 14:
    Mon - braised pork, tofu soup
    Tue - noodles day
    Wed - dumplings (vegetarian option)
    Thu - hot pot set
    Fri - Western day: pasta and salad
    Paper copies of the menu are on the table in the lobby next to lift E1-P1.
  relevant: false
- id: t25-p10
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-12-15 08:31
  subject: "失物招领"
  text: |
    昨天下午在 1D-201 会议室捡到一把黑色折叠伞和一个保温杯，
    失主请到 1D-103.A 门口的架子上自取，谢谢～
  relevant: false
- id: t25-p11
  map: paper
  category: foreign
  language: de
  send_time: 2026-12-15 13:15
  subject: "Stromabschaltung im Gebäude SLST"
  text: |
    Liebe Kolleginnen und Kollegen,

    wegen Arbeiten an der Hauptverteilung wird im Gebäude der School of Life
    Science and Technology (SLST) am Donnerstag, 17.12., von 07:00 bis 10:00 Uhr
    der Strom abgeschaltet. Die Aufzüge und Labore dort sind in dieser Zeit
    nicht nutzbar.

    Das SIST-Gebäude ist davon nicht betroffen.

    Campus Facility Management
  relevant: false
- id: t25-p12
  map: paper
  category: negative
  language: en
  send_time: 2026-12-16 09:50
  subject: "Re: Is the Mars Lab closed?"
  text: |
    > Heard the Mars Lab is closed this week because of the move?

    No - that was last semester. Mars Lab (1D-105) is open as normal this week,
    nothing is closed. Come by any time.
  relevant: false
- id: t25-p13
  map: paper
  category: time
  language: zh
  send_time: 2026-12-17 15:20
  subject: "【延期】1B-104 装修工期延长"
  text: |
    各位：
    接施工方通知，1B-104 室内装修工期需延长一天，
    完工时间由12月18日（周五）18:00 推迟至 12月19日（周六）18:00。
    在此期间请继续勿进入该房间。
    学院综合办
  relevant: true
  hard: [E1b-F1-03]
  soft: []
  window: [2026-12-15 08:00, 2026-12-19 18:00]
  before: [t25-p02]
- id: t25-p14
  map: paper
  category: end
  language: en
  send_time: 2026-12-15 12:40
  subject: "1D-101 available again from 13:00"
  text: |
    Good news - the video-conference installation in 1D-101 finished early.
    The room can be used again from 13:00 today.
    SIST Admin Office
  relevant: true
  lifted: [E1d-F1-07]
  before: [t25-p01]
- id: t25-p15
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-12-16 10:05
  subject: "电梯年检 Elevator inspection - E2-P3 / E2-P4"
  text: |
    各位同事 Dear all,
    D区的两部电梯 E2-P3 和 E2-P4 将于 12月17日（周四）09:00-16:00 进行年度检验，
    期间停止使用。Please use the stairs E1-ST-09 or the lifts in the main lobby.
    谢谢配合 / Thanks for your understanding.
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-12-17 09:00, 2026-12-17 16:00]
- id: t25-p16
  map: paper
  category: weather
  language: zh
  send_time: 2026-12-18 14:10
  subject: "寒潮大风预警"
  text: |
    据气象台预报，今天傍晚起有强冷空气和8级大风，
    自今天18:00至明天（12月19日）中午12:00，室外区域暂停一切配送和非必要活动，
    请大家尽量待在室内。楼内各区域正常开放。
    后勤保障部
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-12-18 18:00, 2026-12-19 12:00]
- id: t25-p17
  map: paper
  category: service
  language: en
  send_time: 2026-12-15 16:30
  subject: "Furniture moving in D sector, Wednesday morning"
  text: |
    Hi,
    the moving company will empty rooms 1D-106 and 1D-108 on Wednesday
    (16 Dec) from 09:00 to 12:00. Please keep out of both rooms while they
    carry the furniture. Boxes and trolleys will stand in the D-sector main
    corridor, so it will be narrow - pass only if you must.
    The meeting room 1D-101 is not affected.
  relevant: true
  hard: [E1d-F1-05, E1d-F1-06]
  soft: [E1d-F1-COR-01]
  window: [2026-12-16 09:00, 2026-12-16 12:00]
- id: t25-p18
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-12-16 08:15
  subject: "[Seminar] SLAM in the wild - 周四下午 1C-101"
  text: |
    SIST Seminar Series
    Speaker: Dr. Anna Keller (ETH Zurich)
    Title: SLAM in the wild - 野外环境下的定位与建图
    Time: 12月17日（周四）15:00-16:30
    Venue: 1C-101
    欢迎感兴趣的老师同学参加 / All welcome, no registration needed.
  relevant: false
- id: t25-p19
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-12-16 19:40
  subject: "二楼 1D-203 各办公室空调检修"
  text: |
    通知：
    12月17日（周四）14:00-16:00，物业将对 D区二楼 1D-203.A、1D-203.B、
    1D-203.C、1D-203.D、1D-203.E 五间办公室的空调进行检修，
    期间需要搬动桌椅，请勿进入以上房间。门外走廊可正常通行。
  relevant: true
  hard: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-12-17 14:00, 2026-12-17 16:00]
- id: t25-p20
  map: paper
  category: closure
  language: de
  send_time: 2026-12-16 12:00
  subject: "Mars Lab Donnerstag gesperrt (Laserkalibrierung)"
  text: |
    Hi,

    wegen der Kalibrierung des neuen Lasertrackers sind beide Räume des
    Mars Lab (1D-105 im EG und 1D-205 im 1. OG) am Donnerstag, 17.12.,
    von 10 bis 15 Uhr gesperrt. Bitte nicht betreten, auch nicht kurz!

    Gruß, Sören
  relevant: true
  hard: [E1d-F1-13, E1d-F2-13]
  soft: []
  window: [2026-12-17 10:00, 2026-12-17 15:00]
- id: t25-p21
  map: paper
  category: renovation
  language: en
  send_time: 2026-12-16 15:25
  subject: "Fwd: Seat repair in lecture hall 1C-101 this weekend"
  text: |
    FYI, see below.

    ---------- Forwarded message ---------
    From: Facilities Management
    Date: Wed, Dec 16, 2026
    Subject: Seat repair in lecture hall 1C-101 this weekend

    Dear users,
    the broken seats in lecture hall 1C-101 will be replaced this weekend.
    The hall will be closed from Saturday 19 December 08:00 until Sunday
    20 December 18:00. Please do not schedule any events there.
    Regards,
    Facilities Management
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-12-19 08:00, 2026-12-20 18:00]
- id: t25-p22
  map: paper
  category: time
  language: en
  send_time: 2026-12-18 10:10
  subject: "Re: Fwd: Seat repair in lecture hall 1C-101 this weekend"
  text: |
    Update from facilities: they only need Saturday. The hall is closed on
    Saturday 19 Dec 08:00-18:00 and open again on Sunday as usual.

    > the broken seats in lecture hall 1C-101 will be replaced this weekend.
    > The hall will be closed from Saturday 19 December 08:00 until Sunday
    > 20 December 18:00.
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-12-19 08:00, 2026-12-19 18:00]
  before: [t25-p21]
- id: t25-p23
  map: paper
  category: crowd
  language: en
  send_time: 2026-12-14 17:00
  subject: "SIST Weekly #48"
  text: |
    SIST WEEKLY - issue 48

    1) Christmas tree decoration party: Friday 18 Dec, 15:00-18:00 in the
       2nd floor lobby. Music, snacks, lots of people - the 2F lobby will be
       busy during that time.
    2) New vending machine next to the 1F lobby entrance - it takes WeChat Pay.
    3) Reminder: the PhD colloquium moves to room 1D-201 from January on.
    4) Photo of the week: the Mars Lab robot dog in the snow.
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-12-18 15:00, 2026-12-18 18:00]
- id: t25-p24
  map: paper
  category: security
  language: zh
  send_time: 2026-12-17 16:50
  subject: "外宾来访安保管控"
  text: |
    各位老师：
    12月19日（周六）09:00-17:00 有外宾代表团在 B区二楼 VIP会议室（1B-209）会谈，
    届时该会议室实行门禁管控，无关人员及设备（包括配送机器人）禁止进入。
    B区二楼其他房间不受影响。
    保卫处
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2026-12-19 09:00, 2026-12-19 17:00]
- id: t25-p25
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-17 21:03
  subject: "charger"
  text: |
    anyone seen a white usb-c charger? think i left it in 1B-206 yesterday
    afternoon, or maybe in the 2F lobby. pls ping me
  relevant: false
- id: t25-p26
  map: paper
  category: network
  language: mixed
  send_time: 2026-12-18 17:30
  subject: "周日二楼 Wi-Fi AP replacement"
  text: |
    Hi all，信息中心周日（12/20）09:00-18:00 在1号楼二楼全层更换无线AP，
    whole 2nd floor Wi-Fi will be on and off. 一楼不受影响。
    有急事请用有线或者手机热点 thx
  relevant: true
  hard: []
  soft: [E1-F2]
  window: [2026-12-20 09:00, 2026-12-20 18:00]
- id: t25-p27
  map: paper
  category: end
  language: zh
  send_time: 2026-12-17 13:05
  subject: "电梯年检进展"
  text: |
    各位：
    E2-P3 电梯已通过年检，现已恢复使用。
    E2-P4 检验中发现钢丝绳需要更换，将继续停用至明天（12月18日）12:00。
    请大家继续使用 E2-P3 或楼梯。
  relevant: true
  hard: [E2-P4]
  soft: []
  window: [2026-12-17 13:05, 2026-12-18 12:00]
  before: [t25-p15]
  lifted: [E2-P3]
- id: t25-p28
  map: paper
  category: negative
  language: de
  send_time: 2026-12-17 09:30
  subject: "ABGESAGT: Sperrung der Treppenhäuser D-Sektor am Freitag"
  text: |
    Liebe Alle,

    der Austausch der Kartenleser in den Treppenhäusern E1-ST-08 und E1-ST-09
    wurde abgesagt, weil die Ersatzteile nicht geliefert wurden. Die
    Treppenhäuser bleiben am Freitag ganz normal offen.

    Sicherheitsbüro
  relevant: true
  before: [t25-p07]
  lifted: [E1-ST-08, E1-ST-09]
- id: t25-p29
  map: paper
  category: foreign
  language: zh
  send_time: 2026-12-16 10:40
  subject: "物质学院大楼电梯停运通知"
  text: |
    物质科学与技术学院（SPST）大楼2号电梯因故障维修，
    12月16日至12月18日停运，请前往该楼的老师同学走楼梯。
    本通知仅适用于SPST大楼。
  relevant: false
- id: t25-p30
  map: paper
  category: cleaning
  language: en
  send_time: 2026-12-18 16:00
  subject: "Lobby carpet cleaning Sunday morning"
  text: |
    Dear building users,
    the carpet in the ground floor main lobby will be deep-cleaned on Sunday
    20 December from 06:00 to 10:00. The lobby is closed during cleaning.
    Please enter the building through the C sector side entrance and use the
    C sector main corridor instead.
    Property Management
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-12-20 06:00, 2026-12-20 10:00]
- id: t25-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-12-14 15:10
  subject: "【紧急】1A-204 实验室暂停开放"
  text: |
    各位同学：
    因辐射安全检查需要，C区二楼 1A-204 实验室自即日起暂停开放，
    恢复时间另行通知。未经允许请勿进入。
    实验室安全办公室
  relevant: true
  hard: [E1c-F2-07]
  soft: []
  window: [2026-12-14 15:10, open]
- id: t25-u02
  map: utm
  category: end
  language: zh
  send_time: 2026-12-18 09:20
  subject: "1A-204 实验室恢复开放"
  text: |
    各位同学：
    1A-204 实验室辐射安全检查已结束，结果合格，即日起恢复正常开放。
    感谢配合！
    实验室安全办公室
  relevant: true
  lifted: [E1c-F2-07]
  before: [t25-u01]
- id: t25-u03
  map: utm
  category: renovation
  language: en
  send_time: 2026-12-14 12:00
  subject: "Repainting - short corridor by 1B-202 / 1B-204"
  text: |
    Hello everyone,
    the short side corridor on the 2nd floor of B sector (the one leading to
    1B-202, 1B-204 and the restrooms) will be repainted from Tuesday 15 Dec
    18:00 until Thursday 17 Dec 08:00. The corridor is closed while the
    paint dries. The rooms behind it can't be reached during that time.
  relevant: true
  hard: [E1b-F2-COR-03]
  soft: []
  window: [2026-12-15 18:00, 2026-12-17 08:00]
- id: t25-u04
  map: utm
  category: maintenance
  language: de
  send_time: 2026-12-14 08:45
  subject: "Lüftungswartung Raum 1C-201"
  text: |
    Sehr geehrte Damen und Herren,

    am Dienstag, 15. Dezember 2026, wird die Lüftungsanlage im Raum 1C-201
    gewartet. Der Raum ist von 13:00 bis 17:00 Uhr gesperrt.
    Lehrveranstaltungen in diesem Zeitraum werden nach 1C-101 verlegt.

    Mit freundlichen Grüßen
    Gebäudemanagement
  relevant: true
  hard: [E1a-F2-01]
  soft: []
  window: [2026-12-15 13:00, 2026-12-15 17:00]
- id: t25-u05
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-12-15 10:00
  subject: "Open Lab Day 开放日 @ 1A-106"
  text: |
    机器人实训实验室 robotics training lab (1A-106) 周四 12/17 14:00-17:00 Open Lab Day!
    预计有两百多名中学生来参观，C区一楼走廊 will be very crowded.
    请同事们那段时间尽量别从那边走～
  relevant: true
  hard: []
  soft: [E1c-F1-08, E1c-F1-COR-01]
  window: [2026-12-17 14:00, 2026-12-17 17:00]
- id: t25-u06
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-12-15 09:15
  subject: "Reminder: reimbursement deadline"
  text: |
    Friendly reminder: all 2026 reimbursement forms must be handed in by
    Friday 18 Dec. Drop them in the box at the door of 1D-104, or give them
    to Ms. Zhou in person. Late forms go into next year's budget.
  relevant: false
- id: t25-u07
  map: utm
  category: foreign
  language: de
  send_time: 2026-12-16 07:55
  subject: "Baustelle Zufahrt Gebäude E4"
  text: |
    Hinweis: Die Zufahrt und der Vorplatz von Gebäude E4 sind ab Mittwoch
    bis Ende Januar wegen Bauarbeiten gesperrt. Lieferungen für E4 bitte über
    den Nordeingang. Für das E1-Gebäude ändert sich nichts.
  relevant: false
- id: t25-u08
  map: utm
  category: vertical
  language: zh
  send_time: 2026-12-15 07:40
  subject: "E1-S1 货梯故障停用"
  text: |
    紧急通知：大厅的 E1-S1 电梯今早出现故障，已停止使用，
    维修完成时间待定，另行通知。请使用 E1-P1 或 E1-P2。
  relevant: true
  hard: [E1-S1]
  soft: []
  window: [2026-12-15 07:40, open]
- id: t25-u09
  map: utm
  category: weather
  language: en
  send_time: 2026-12-15 07:05
  subject: "Heavy rain today - slippery entrance"
  text: |
    Heavy rain all day today (Tue 15 Dec). Water is coming in at the outside
    door of the B sector main corridor, the floor there is wet and slippery.
    Outdoor paths are also flooded in places. Please take care and avoid these
    spots where possible until the rain stops tonight (around 22:00).
  relevant: true
  hard: []
  soft: [outside, E1b-F1-COR-01]
  window: [2026-12-15 07:05, 2026-12-15 22:00]
- id: t25-u10
  map: utm
  category: network
  language: de
  send_time: 2026-12-16 11:30
  subject: "Netzwerkarbeiten D-Sektor, 1. OG (2F)"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Donnerstag, 17.12., zwischen 19:00 und 23:00 Uhr werden im gesamten
    D-Sektor im 1. Obergeschoss (2F) neue Netzwerkswitches eingebaut.
    WLAN und LAN fallen dort zeitweise aus. Bitte speichert eure Arbeit.

    IT-Service
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-12-17 19:00, 2026-12-17 23:00]
- id: t25-u11
  map: utm
  category: negative
  language: mixed
  send_time: 2026-12-16 12:10
  subject: "澄清: 今晚网络维护 NOT in our building"
  text: |
    大家好，有同学问今晚的网络维护——那是 E3/E5 楼的，
    SIST 1号楼所有楼层 Wi-Fi 正常，not affected，不用担心。
  relevant: false
- id: t25-u12
  map: utm
  category: time
  language: en
  send_time: 2026-12-15 13:30
  subject: "Repainting postponed by one day"
  text: |
    Update: the painters can only start one day later. The side corridor on
    2F B sector (to 1B-202/1B-204) is now closed from Wednesday 16 Dec 18:00
    until Friday 18 Dec 08:00 instead.
  relevant: true
  hard: [E1b-F2-COR-03]
  soft: []
  window: [2026-12-16 18:00, 2026-12-18 08:00]
  before: [t25-u03]
- id: t25-u13
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-12-16 20:20
  subject: "读书会"
  text: |
    本周五晚上7点在 1D-201 会议室有读书会，这次读《人月神话》，
    带上零食就行，欢迎随时来～
  relevant: false
- id: t25-u14
  map: utm
  category: security
  language: en
  send_time: 2026-12-17 10:25
  subject: "URGENT: suspicious package - B sector 1F"
  text: |
    URGENT from Campus Security:
    An unattended package was found in front of office 1B-112. The B sector
    main corridor on the ground floor and office 1B-112 are cordoned off until
    further notice. Do not enter. The lobby is not affected.
  relevant: true
  hard: [E1b-F1-07, E1b-F1-COR-01]
  soft: []
  window: [2026-12-17 10:25, open]
- id: t25-u15
  map: utm
  category: end
  language: mixed
  send_time: 2026-12-17 11:40
  subject: "All clear 解除警戒"
  text: |
    All clear - 包裹是快递员放错的，已处理。
    B区一楼走廊和 1B-112 已恢复开放 / reopened. Thanks for your patience.
    Campus Security 保卫处
  relevant: true
  lifted: [E1b-F1-07, E1b-F1-COR-01]
  before: [t25-u14]
- id: t25-u16
  map: utm
  category: cleaning
  language: de
  send_time: 2026-12-17 17:00
  subject: "Teppichreinigung Besprechungsraum 1D-201"
  text: |
    Hallo,
    am Samstag, 19.12., wird der Teppich im Besprechungsraum 1D-201
    gereinigt (08:00-14:00). Der Raum ist in dieser Zeit gesperrt und danach
    noch etwas feucht. Der Flur davor bleibt frei.
    Gruß, Hausverwaltung
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-12-19 08:00, 2026-12-19 14:00]
- id: t25-u17
  map: utm
  category: service
  language: zh
  send_time: 2026-12-17 18:30
  subject: "一楼大厅安装快递柜"
  text: |
    明天（12月18日，周五）10:00-12:00 工人将在一楼大厅安装智能快递柜，
    大厅部分区域会被占用，请通行时注意避让。
    电梯正常运行。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-12-18 10:00, 2026-12-18 12:00]
- id: t25-u18
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-12-18 11:02
  subject: "谁订了 1B-109?"
  text: |
    谁订了明天下午的 1B-109 呀？我们组想 book it for a rehearsal,
    如果你们只用一会儿可以共享吗 😂
  relevant: false
- id: t25-u19
  map: utm
  category: foreign
  language: en
  send_time: 2026-12-19 09:00
  subject: "Library closed on Sunday"
  text: |
    The university library will be closed on Sunday 20 December for the
    annual stock-taking. The self-service return box at the library entrance
    remains available.
  relevant: false
- id: t25-u20
  map: utm
  category: maintenance
  language: en
  send_time: 2026-12-16 16:45
  subject: "Sprinkler inspection 1D-102 / 1D-104 / 1D-106"
  text: |
    Dear occupants,
    the fire sprinkler heads in rooms 1D-102, 1D-104 and 1D-106 will be
    inspected on Friday 18 December between 14:00 and 16:00. Please keep
    these rooms free and stay out while the technicians work. Other D-sector
    rooms are not affected.
  relevant: true
  hard: [E1d-F1-03, E1d-F1-04, E1d-F1-05]
  soft: []
  window: [2026-12-18 14:00, 2026-12-18 16:00]
- id: t25-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-12-14 08:20
  subject: "Robotics lab 1C-102 closed Mon-Tue (arm safety test)"
  text: |
    Hi everyone,
    because of the safety certification of the new 7-DoF arm, the robotics lab
    1C-102 is closed today and tomorrow (Mon 14 Dec 09:00 - Tue 15 Dec 18:00).
    Only the two certification engineers may be inside.
    Priya (1C-101) has the key if you need something urgent.
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-12-14 09:00, 2026-12-15 18:00]
- id: t25-d02
  map: demo
  category: renovation
  language: de
  send_time: 2026-12-14 09:30
  subject: "Renovierung Teeküche 1C-108"
  text: |
    Liebe Kolleginnen und Kollegen,

    die Teeküche 1C-108 im Erdgeschoss wird ab Dienstag, 15.12., 08:00 Uhr
    bis Samstag, 19.12., 17:00 Uhr renoviert (neue Spüle und Schränke).
    In dieser Zeit ist die Küche geschlossen. Kaffee gibt es vorübergehend
    im Besprechungsraum 1B-103.

    Danke für euer Verständnis!
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-12-15 08:00, 2026-12-19 17:00]
- id: t25-d03
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-12-15 16:00
  subject: "一楼大厅地面打蜡，暂停通行"
  text: |
    物业通知：
    12月16日（周三）20:00-23:00 对一楼大厅（主厅）进行地面打蜡，
    打蜡期间大厅禁止通行，请从A区或C区的楼梯上下楼。
    谢谢配合！
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2026-12-16 20:00, 2026-12-16 23:00]
- id: t25-d04
  map: demo
  category: vertical
  language: mixed
  send_time: 2026-12-15 10:10
  subject: "Elevator E1 maintenance 周四上午"
  text: |
    Dear all / 各位同事：
    Elevator E1 will be under maintenance on Thursday 12/17, 09:00-12:00.
    E1 电梯周四上午停用（一楼和二楼都不停靠），E2 电梯正常使用。
    Sorry for the inconvenience.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-12-17 09:00, 2026-12-17 12:00]
- id: t25-d05
  map: demo
  category: network
  language: en
  send_time: 2026-12-16 14:00
  subject: "Network switch replacement B sector (night)"
  text: |
    IT notice:
    we will replace the core switches in the server rooms 1B-190 and 2B-290
    during the night from Thursday 17 Dec 22:00 to Friday 18 Dec 02:00.
    Wi-Fi and wired network in B sector (both floors) will be down for most of
    this time. A and C sectors keep their connection.
  relevant: true
  hard: []
  soft: [SBb-F1, SBb-F2]
  window: [2026-12-17 22:00, 2026-12-18 02:00]
- id: t25-d06
  map: demo
  category: crowd
  language: zh
  send_time: 2026-12-16 09:00
  subject: "2A-208 期末考试安排"
  text: |
    各位同学：
    《机器人学导论》期末考试将于12月18日（周五）13:30-16:30 在 2A-208 教室进行。
    考试期间教室禁止无关人员进入，考生会在A区二楼走廊候考，走廊人较多，请其他人尽量绕行。
    课程组
  relevant: true
  hard: [SBa-F2-08]
  soft: [SBa-F2-COR]
  window: [2026-12-18 13:30, 2026-12-18 16:30]
- id: t25-d07
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-12-17 11:45
  subject: "cake!!"
  text: |
    It's Mei's birthday - there's cake in meeting room 1B-103 at 3pm,
    come grab a piece :)
  relevant: false
- id: t25-d08
  map: demo
  category: foreign
  language: de
  send_time: 2026-12-15 08:05
  subject: "Heizungsausfall im Nachbargebäude NB"
  text: |
    Info: Im Nachbargebäude NB ist seit heute Nacht die Heizung ausgefallen.
    Die Seminarräume NB-101 bis NB-105 bleiben bis Mittwoch geschlossen.
    Unser Gebäude ist nicht betroffen.
  relevant: false
- id: t25-d09
  map: demo
  category: negative
  language: zh
  send_time: 2026-12-16 10:30
  subject: "关于周三大厅打蜡的补充说明"
  text: |
    补充说明：周三晚上的打蜡只涉及一楼大厅，
    二楼各区域、B区走廊以及两部电梯都不受影响，可以正常使用。
  relevant: false
- id: t25-d10
  map: demo
  category: time
  language: en
  send_time: 2026-12-15 16:20
  subject: "Re: Robotics lab 1C-102 closed - extended"
  text: |
    Quick update: the certification takes longer than planned.
    1C-102 stays closed until Wednesday 16 Dec 12:00.

    > the robotics lab 1C-102 is closed today and tomorrow
    > (Mon 14 Dec 09:00 - Tue 15 Dec 18:00).
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-12-14 09:00, 2026-12-16 12:00]
  before: [t25-d01]
- id: t25-d11
  map: demo
  category: end
  language: mixed
  send_time: 2026-12-18 12:30
  subject: "茶水间 1C-108 reopened"
  text: |
    好消息 good news：1C-108 茶水间提前完工，now open again!
    新咖啡机已经装好，欢迎使用～
  relevant: true
  lifted: [SBc-F1-08]
  before: [t25-d02]
- id: t25-d12
  map: demo
  category: security
  language: en
  send_time: 2026-12-17 15:00
  subject: "Badge readers C sector 2F - Saturday"
  text: |
    Security notice:
    On Saturday 19 Dec from 10:00 to 14:00 the badge readers on all doors of
    C sector, 2nd floor, will be replaced. The whole C sector on the 2nd floor
    will be locked during this time (offices, labs, corridor).
    C sector on the ground floor is not affected.
  relevant: true
  hard: [SBc-F2]
  soft: []
  window: [2026-12-19 10:00, 2026-12-19 14:00]
- id: t25-d13
  map: demo
  category: weather
  language: de
  send_time: 2026-12-18 08:30
  subject: "Sturmwarnung Freitag/Samstag"
  text: |
    Achtung: Der Wetterdienst warnt vor Sturmböen ab heute 12:00 Uhr bis
    morgen (Samstag) 08:00 Uhr. Bitte haltet euch in dieser Zeit nicht auf dem
    Campusgelände im Freien auf; auch Lieferungen über das Außengelände
    werden ausgesetzt. Im Gebäude ist alles normal.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-12-18 12:00, 2026-12-19 08:00]
- id: t25-d14
  map: demo
  category: service
  language: zh
  send_time: 2026-12-14 18:00
  subject: "2C-208 储藏室清理"
  text: |
    大家好，
    明天（12月15日）09:00-17:00 搬运公司会清理二楼 2C-208 储藏室，
    期间储藏室不能进入，C区二楼走廊会临时堆放纸箱，比较窄，能绕就绕一下。
    2C-207 陈老师办公室照常。
  relevant: true
  hard: [SBc-F2-08]
  soft: [SBc-F2-COR]
  window: [2026-12-15 09:00, 2026-12-15 17:00]
- id: t25-d15
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-12-14 13:00
  subject: "Weihnachtsessen - bitte eintragen"
  text: |
    Hallo zusammen,
    unser Weihnachtsessen findet am 23.12. im Restaurant "Lao Shanghai" in
    der Stadt statt. Bitte tragt euch bis Mittwoch in die Liste ein - sie
    hängt an der Tür von Büro 2A-204 (Clara).
    Frohe Grüße!
  relevant: false
- id: t25-d16
  map: demo
  category: maintenance
  language: en
  send_time: 2026-12-15 14:25
  subject: "Washroom 2A-205 out of order"
  text: |
    The washroom 2A-205 on the second floor is out of order because of a
    broken pipe and is closed until further notice. Please use washroom
    2B-205 in B sector in the meantime.
    Facilities
  relevant: true
  hard: [SBa-F2-05]
  soft: []
  window: [2026-12-15 14:25, open]
- id: t25-d17
  map: demo
  category: end
  language: zh
  send_time: 2026-12-17 09:10
  subject: "2A-205 卫生间已修好"
  text: |
    2A-205 卫生间水管已修复，今天起恢复使用。谢谢大家耐心等待。
  relevant: true
  lifted: [SBa-F2-05]
  before: [t25-d16]
- id: t25-d18
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-12-16 17:10
  subject: "HRI lab demo for visitors 周五上午"
  text: |
    Friday 12/18 10:00-12:00 人机交互实验室 HRI lab (2C-206) 有访客参观 demo，
    大约 40 visitors，C区二楼走廊会比较拥挤，please avoid if possible.
  relevant: true
  hard: []
  soft: [SBc-F2-06, SBc-F2-COR]
  window: [2026-12-18 10:00, 2026-12-18 12:00]
- id: t25-d19
  map: demo
  category: foreign
  language: en
  send_time: 2026-12-16 08:40
  subject: "Parking garage P2 closed"
  text: |
    The underground parking garage P2 under the sports centre is closed on
    Thursday 17 Dec for line painting. Please park in P1 or at the east gate.
  relevant: false
- id: t25-d20
  map: demo
  category: negative
  language: de
  send_time: 2026-12-16 15:45
  subject: "Abgesagt: Aufzugswartung E1 am Donnerstag"
  text: |
    Hallo,
    die für Donnerstagvormittag angekündigte Wartung des Aufzugs E1 wird
    abgesagt - der Techniker ist krank. Der Aufzug fährt ganz normal.
    Ein neuer Termin kommt im Januar.
  relevant: true
  before: [t25-d04]
  lifted: [SB-E1-F1, SB-E1-F2]
- id: t25-d21
  map: demo
  category: cleaning
  language: en
  send_time: 2026-12-18 15:30
  subject: "Deep cleaning A sector ground floor corridor"
  text: |
    Cleaning team: Saturday morning (19 Dec) 08:00-11:00 we deep-clean the A
    sector main corridor on the ground floor. The floor will be wet - walk
    carefully or avoid it. Offices stay accessible.
  relevant: true
  hard: []
  soft: [SBa-F1-COR]
  window: [2026-12-19 08:00, 2026-12-19 11:00]
- id: t25-d22
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-12-17 14:02
  subject: "快递到了"
  text: |
    陈老师，您的快递到了，我先放在 1B-102 您办公室门口了哈
  relevant: false
- id: t25-d23
  map: demo
  category: vertical
  language: en
  send_time: 2026-12-14 17:20
  subject: "Staircase C closed Tuesday afternoon"
  text: |
    Staircase C (next to the C sector corridor) will be closed on Tuesday
    15 Dec from 13:00 to 17:00 for handrail repairs, on both floors.
    Staircase A and the elevators remain available.
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-12-15 13:00, 2026-12-15 17:00]
- id: t25-d24
  map: demo
  category: network
  language: zh
  send_time: 2026-12-15 20:00
  subject: "网络实验室无线干扰实验"
  text: |
    各位好，明天（周三）14:00-18:00 我们在 2C-202 网络实验室做无线干扰实验，
    C区二楼 Wi-Fi 可能会不稳定，需要联网的设备请尽量避开C区二楼。
    给大家添麻烦了！ —— 网络实验室
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-12-16 14:00, 2026-12-16 18:00]
- id: t25-d25
  map: demo
  category: closure
  language: mixed
  send_time: 2026-12-14 19:00
  subject: "Building Newsletter 楼宇周报 - Week 51"
  text: |
    Building Newsletter 楼宇周报 Week 51
    1. 计算机视觉实验室 Computer vision lab 1C-106 will be closed all day on
       Thursday 12/17 (laser projector installation). 周四全天关闭。
    2. New plants in the main hall 大厅新添绿植，欢迎拍照。
    3. Seminar: "Sim2Real" in meeting room 1A-103, Wed 16:00. 欢迎参加。
    4. 请大家离开办公室时关灯 please switch off lights.
  relevant: true
  hard: [SBc-F1-06]
  soft: []
  window: [2026-12-17 00:00, 2026-12-17 23:59]
- id: t25-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-12-14 10:00
  subject: "报告厅（E1a-F1-01）12月16日全天封闭布场"
  text: |
    各位老师、同学：
    因学院年度学术论坛布场需要，E1a-F1-01 报告厅（363座）将于
    12月16日（周三）08:00-22:00 封闭，期间谢绝进入。
    原定在报告厅的课程改至 E2 一楼微型教室，具体教室另行通知。
    学院办公室
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-12-16 08:00, 2026-12-16 22:00]
- id: t25-c02
  map: cad
  category: crowd
  language: zh
  send_time: 2026-12-15 11:30
  subject: "学术论坛主旨报告（12月17日晚）"
  text: |
    SIST 年度学术论坛主旨报告将于12月17日（周四）19:00-21:00 在报告厅举行，
    预计满座（363人），入场和散场时报告厅及门口大厅（电梯厅）人流密集，
    请非参会人员这段时间尽量避开。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-12-17 19:00, 2026-12-17 21:00]
- id: t25-c03
  map: cad
  category: maintenance
  language: en
  send_time: 2026-12-14 13:40
  subject: "Fume hood maintenance in dry labs E1d-F1-04 / E1d-F1-05"
  text: |
    Dear lab users,
    the fume hoods in the dry test labs E1d-F1-04 and E1d-F1-05 will be
    serviced on Wednesday 16 December, 09:00-15:00. Both labs are closed
    during the service. The neighbouring dry lab E1d-F1-06 stays open.
    Lab Safety Team
  relevant: true
  hard: ["E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）"]
  soft: []
  window: [2026-12-16 09:00, 2026-12-16 15:00]
- id: t25-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-12-14 08:00
  subject: "E2 微型教室 E2-F1-13 / E2-F1-14 renovation"
  text: |
    各位：E2 一楼微型教室 E2-F1-13 和 E2-F1-14 从今天（12/14）08:00 开始翻新 renovation，
    预计 12/20（周日）18:00 完工。施工期间两间教室 closed，
    其他微型教室照常上课。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-12-14 08:00, 2026-12-20 18:00]
- id: t25-c05
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-12-14 17:30
  subject: "开水间除垢清洗"
  text: |
    后勤通知：明天（12月15日）14:00-16:00 对一楼各开水间的开水器进行除垢清洗，
    期间开水间暂停使用，请勿进入。
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-12-15 14:00, 2026-12-15 16:00]
- id: t25-c06
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-12-15 12:15
  subject: "Lost water bottle"
  text: |
    Lost: a blue Thermos bottle, probably left in the hot water room (开水间)
    next to the B-wing corridor, Monday afternoon. If you find it, please put
    it on the shelf in E1b-F1-07. Thanks!
  relevant: false
- id: t25-c07
  map: cad
  category: security
  language: zh
  send_time: 2026-12-16 16:10
  subject: "湿实验室化学品安全检查"
  text: |
    各位老师：
    校安全检查组将于12月18日（周五）09:00-11:30 对湿实验室 E1d-F1-13、E1d-F1-14
    进行危化品专项检查，检查期间两间实验室封闭，除陪同人员外禁止进入。
    干实验室不在本次检查范围。
    实验室与设备管理处
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-12-18 09:00, 2026-12-18 11:30]
- id: t25-c08
  map: cad
  category: network
  language: mixed
  send_time: 2026-12-15 15:00
  subject: "网络布线 cabling in E1c-F1-05 / E1c-F1-06"
  text: |
    IT 通知 IT notice：
    周三 12/16 18:00-22:00 在教学实验室 E1c-F1-05 和 E1c-F1-06 进行网络布线 network cabling，
    期间两间实验室网络中断，Wi-Fi unstable。上课不受影响，只是没网。
  relevant: true
  hard: []
  soft: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  window: [2026-12-16 18:00, 2026-12-16 22:00]
- id: t25-c09
  map: cad
  category: negative
  language: zh
  send_time: 2026-12-16 11:00
  subject: "周四停电范围说明"
  text: |
    有老师询问：周四的计划停电只涉及 E6 楼和变电站附近，
    本楼 E1d-F1-07 及 D区各办公室均不在停电范围内，照常办公。
  relevant: false
- id: t25-c10
  map: cad
  category: foreign
  language: en
  send_time: 2026-12-17 08:10
  subject: "SLST building: elevator B out of service"
  text: |
    Elevator B in the SLST building (School of Life Science) is out of service
    until Monday. Please use elevator A or the stairs in that building.
  relevant: false
- id: t25-c11
  map: cad
  category: time
  language: zh
  send_time: 2026-12-16 09:40
  subject: "E2 微型教室翻新提前完工"
  text: |
    接施工方通知，E2-F1-13、E2-F1-14 两间微型教室的翻新工程进度较快，
    完工时间由12月20日（周日）提前至12月18日（周五）18:00。
    完工前两间教室仍然封闭。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-12-14 08:00, 2026-12-18 18:00]
  before: [t25-c04]
- id: t25-c12
  map: cad
  category: closure
  language: de
  send_time: 2026-12-17 10:15
  subject: "Besprechungsraum D-Flügel Freitagvormittag gesperrt"
  text: |
    Hallo zusammen,
    der Besprechungsraum (会议室) im D-Flügel neben dem Technikraum
    E1d-F1-02 ist am Freitag, 18.12., von 08:00 bis 12:00 Uhr wegen der
    Installation eines neuen Beamers gesperrt.
    Besprechungen bitte in dieser Zeit in E1b-F1-12 abhalten.
  relevant: true
  hard: ["会议室"]
  soft: []
  window: [2026-12-18 08:00, 2026-12-18 12:00]
- id: t25-c13
  map: cad
  category: weather
  language: en
  send_time: 2026-12-16 18:30
  subject: "Freezing rain - balcony closed"
  text: |
    Due to the freezing rain forecast, the balcony (阳台) of the B wing will
    be closed from Thursday 17 Dec 00:00 until Friday 18 Dec 12:00. The tiles
    get icy and very slippery. The offices along the balcony are open as usual.
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-12-17 00:00, 2026-12-18 12:00]
- id: t25-c14
  map: cad
  category: end
  language: zh
  send_time: 2026-12-18 11:05
  subject: "湿实验室检查结束"
  text: |
    今天上午的危化品检查已提前结束，E1d-F1-13、E1d-F1-14 两间湿实验室现已恢复正常使用。
  relevant: true
  lifted: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  before: [t25-c07]
- id: t25-c15
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-12-16 21:14
  subject: "今晚自习"
  text: |
    今晚有人在 E2-F1-09 自习吗？I left my notes there this afternoon,
    帮我看一眼在不在桌上 plz 🙏
  relevant: false
- id: t25-c16
  map: cad
  category: service
  language: en
  send_time: 2026-12-16 17:00
  subject: "Vending machine installation in the E2 entrance hall"
  text: |
    Two new vending machines will be installed in the E2 entrance / lift hall
    (E2-F1-01) on Thursday 17 Dec, 10:00-12:00. Part of the hall will be
    blocked by the delivery pallets, so please pass with care. The passenger
    lifts keep running.
  relevant: true
  hard: []
  soft: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2026-12-17 10:00, 2026-12-17 12:00]
- id: t25-c17
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-12-14 09:05
  subject: "本周组会安排"
  text: |
    本周组会：周二下午3点，地点 E1b-F1-07 理论与计算研究室。
    汇报人：小王、小李。请提前把PPT发群里。
  relevant: false
- id: t25-c18
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-12-18 18:20
  subject: "E1c 卫生间深度保洁"
  text: |
    保洁通知：
    12月19日（周六）07:00-08:30 对 E1c 教学实验室区（E1c-F1-06 旁边）的男女卫生间进行深度保洁，
    期间卫生间关闭。E2 的卫生间照常开放。
  relevant: true
  hard: ["男卫生间 女卫生间"]
  soft: []
  window: [2026-12-19 07:00, 2026-12-19 08:30]
- id: t25-c19
  map: cad
  category: foreign
  language: de
  send_time: 2026-12-17 12:30
  subject: "Zhangjiang-Campus: Gebäude H gesperrt"
  text: |
    Zur Info: Auf dem Zhangjiang-Campus ist Gebäude H wegen eines
    Wasserschadens bis 21.12. komplett gesperrt. Betrifft nur Gebäude H.
  relevant: false
- id: t25-c20
  map: cad
  category: negative
  language: en
  send_time: 2026-12-15 10:45
  subject: "Fume hood service postponed to January"
  text: |
    Correction: the fume hood service in E1d-F1-04 and E1d-F1-05 announced for
    Wednesday is postponed to January. Both dry labs stay open as usual this
    week.
  relevant: true
  before: [t25-c03]
  lifted: ["E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）"]
- id: t25-c21
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-12-17 20:00
  subject: "Final exam 期末考试 E2-F1-08 / 09 / 10"
  text: |
    《程序设计》期末考试 Final exam：12/18（周五）09:00-11:00，
    考场 E2-F1-08、E2-F1-09、E2-F1-10 微型教室。
    考试期间非考生禁止进入考场 no entry for non-candidates；走廊里请保持安静。
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2026-12-18 09:00, 2026-12-18 11:00]
- id: t25-c22
  map: cad
  category: renovation
  language: zh
  send_time: 2026-12-17 14:30
  subject: "E1d-F1-08、E1d-F1-09 办公室墙面粉刷"
  text: |
    各位老师：
    12月19日（周六）08:00 至 12月20日（周日）20:00 对 D区办公室 E1d-F1-08、E1d-F1-09
    进行墙面粉刷，期间请勿进入，贵重物品请提前收好。
    E1d-F1-10 及其他办公室不受影响。
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09"]
  soft: []
  window: [2026-12-19 08:00, 2026-12-20 20:00]
- id: t25-c23
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-12-14 16:00
  subject: "SIST Weekly - 14 Dec"
  text: |
    SIST Weekly
    * Seminar Tue 16:00 in the lecture hall E1a-F1-01: "Efficient LLM inference".
    * Fresh towels are now available at the shower room (淋浴) in the B wing.
    * The theory & computation group (E1b-F1-08) welcomes two new postdocs.
    * Canteen: hot pot special on Thursday.
  relevant: false
- id: t25-c24
  map: cad
  category: maintenance
  language: en
  send_time: 2026-12-16 13:20
  subject: "AC plant room E1d-F1-02 maintenance"
  text: |
    Maintenance of the air-conditioning unit in plant room E1d-F1-02 on
    Thursday 17 Dec, 13:00-17:00. Do not enter the plant room during the work.
    The meeting room (会议室) next door remains available and the AC in the
    offices keeps running.
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-12-17 13:00, 2026-12-17 17:00]
- id: t25-c25
  map: cad
  category: vertical
  language: de
  send_time: 2026-12-18 09:15
  subject: "Eingangshalle E1 Samstag gesperrt (Aufzüge)"
  text: |
    Liebe Nutzerinnen und Nutzer,
    am Samstag, 19.12., werden von 09:00 bis 13:00 Uhr der barrierefreie
    Aufzug und der Lastenaufzug in der großen Eingangshalle (Aufzugshalle bei
    E1c-F1-10 / E1d-F1-01) geprüft. Die Halle ist in dieser Zeit komplett
    abgesperrt. Bitte den Eingang über E2 (Halle E2-F1-01) nutzen.
  relevant: true
  hard: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  soft: []
  window: [2026-12-19 09:00, 2026-12-19 13:00]
