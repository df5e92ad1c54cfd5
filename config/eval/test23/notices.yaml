# Blind test23 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t23-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-11-23 08:40
  subject: "1D-101 meeting room unavailable on Tuesday"
  text: |
    Dear all,

    meeting room 1D-101 (sector D, ground floor) will be closed on Tuesday,
    24 November, from 09:00 to 17:00 for a closed-door thesis committee session.
    Please do not enter the room or drop deliveries there during that time.
    All other bookings for that day have been moved to 1D-201 upstairs.

    Best regards,
    SIST General Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-11-24 09:00, 2026-11-24 17:00]
- id: t23-p02
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-11-24 16:20
  subject: "【物业】D区一楼主走廊打蜡通知"
  text: |
    各位老师、同学：
    物业定于明天（11月25日，周三）早上8:00至10:30对D区一楼主走廊进行地面打蜡，
    施工期间走廊禁止通行，请从C区绕行。给大家带来的不便敬请谅解。
    ——信息学院物业服务中心
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-11-25 08:00, 2026-11-25 10:30]
- id: t23-p03
  map: paper
  category: renovation
  language: de
  send_time: 2026-11-23 10:15
  subject: "Malerarbeiten im Büro 1B-112"
  text: |
    Liebe Kolleginnen und Kollegen,

    das Büro von Prof. Kneip (1B-112) wird von Mittwoch, 25.11., 8:00 Uhr
    bis Freitag, 27.11., 18:00 Uhr neu gestrichen. Der Raum ist in dieser Zeit
    nicht zugänglich. Pakete und Post bitte im Nachbarbüro 1B-110 abgeben.

    Viele Grüße
    Gebäudemanagement SIST
  relevant: true
  hard: [E1b-F1-07]
  soft: []
  window: [2026-11-25 08:00, 2026-11-27 18:00]
- id: t23-p04
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-11-25 18:30
  subject: "CS101 期末考试 final exam reminder"
  text: |
    【重要 Important】
    CS101 final exam 明天 Thursday 26 Nov 13:00-15:00
    考场 rooms: 1B-101, 1B-103, 1B-105
    考生12:30开始在B区一楼主走廊排队入场 (students queue in the B sector
    main corridor from 12:30).
    考试期间考场禁止任何无关人员进入, please keep quiet near the rooms!!
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10]
  soft: [E1b-F1-COR-01]
  window: [2026-11-26 12:30, 2026-11-26 15:00]
- id: t23-p05
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-11-24 09:02
  subject: "Lost & found: umbrella + mouse"
  text: |
    Hi all,
    after Monday's group meeting in the VIP conference room (1B-109) someone left
    a black umbrella and a grey Logitech mouse. Both are now at the front desk
    in the ground floor lobby. Please pick them up before Friday :)
    Cheers, Xiaoming
  relevant: false
- id: t23-p06
  map: paper
  category: vertical
  language: zh
  send_time: 2026-11-25 15:40
  subject: "电梯维保停运通知"
  text: |
    接电梯维保单位通知，11月26日（星期四）上午9:00-12:00，E1-P1、E1-P2两部电梯
    停运保养，请大家改走楼梯。E1-S1电梯正常运行，行动不便的同学请使用E1-S1。
  relevant: true
  hard: [E1-P1, E1-P2]
  soft: []
  window: [2026-11-26 09:00, 2026-11-26 12:00]
- id: t23-p07
  map: paper
  category: network
  language: mixed
  send_time: 2026-11-24 11:10
  subject: "IT: D区二楼 Wi-Fi AP 更换"
  text: |
    Dear all / 各位，
    IT will replace the Wi-Fi access points on the whole 2nd floor of sector D
    (D区二楼整层) on Wed 25 Nov, 14:00-17:00. 期间无线网络会断断续续，
    有线网络不受影响。
    Thanks for your patience! / 感谢理解！
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-11-25 14:00, 2026-11-25 17:00]
- id: t23-p08
  map: paper
  category: negative
  language: en
  send_time: 2026-11-23 13:25
  subject: "RE: Is the VIP room closed this week?"
  text: |
    > Heard that 1B-109 is blocked all week for the accreditation visit?

    No - the accreditation panel meets in the admin building on the main campus.
    The VIP conference room 1B-109 is open as usual and can be booked normally.
    Sorry for the confusion.
  relevant: false
- id: t23-p09
  map: paper
  category: foreign
  language: zh
  send_time: 2026-11-26 08:05
  subject: "物质学院报告厅停电通知"
  text: |
    各位：
    因配电改造，物质科学与技术学院（SPST）1号楼一楼报告厅11月27日8:00-18:00停电，
    期间报告厅关闭，相关讲座改为线上进行。
  relevant: false
- id: t23-p10
  map: paper
  category: time
  language: en
  send_time: 2026-11-23 17:50
  subject: "Update: 1D-101 closure on Tuesday - new hours"
  text: |
    Small update to this morning's mail: the closed session in 1D-101 on Tuesday
    now starts at 10:00 (not 09:00) and will run until 19:00. The room stays
    off-limits during that time.
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-11-24 10:00, 2026-11-24 19:00]
  before: [t23-p01]
- id: t23-p11
  map: paper
  category: end
  language: zh
  send_time: 2026-11-26 11:05
  subject: "电梯已恢复运行"
  text: |
    各位老师同学，E1-P1、E1-P2电梯保养已提前完成，现已恢复正常使用。谢谢配合！
  relevant: true
  hard: []
  soft: []
  before: [t23-p06]
  lifted: [E1-P1, E1-P2]
- id: t23-p12
  map: paper
  category: security
  language: de
  send_time: 2026-11-26 14:00
  subject: "Sicherheitshinweis: Delegationsbesuch am Freitag"
  text: |
    Sehr geehrte Damen und Herren,

    wegen des Besuchs einer Regierungsdelegation sind am Freitag, 27.11., von
    9:30 bis 11:30 Uhr der VIP-Konferenzraum 1B-109 sowie die Lobby im
    Erdgeschoss gesperrt. Zutritt nur für angemeldete Personen.
    Lieferungen bitte in dieser Zeit über den Seiteneingang von Sektor D.

    Campus-Sicherheitsdienst
  relevant: true
  hard: [E1b-F1-12, E1-F1-COR-01]
  soft: []
  window: [2026-11-27 09:30, 2026-11-27 11:30]
- id: t23-p13
  map: paper
  category: maintenance
  language: en
  send_time: 2026-11-24 08:15
  subject: "Water shut-off: 2F sector B restrooms"
  text: |
    Plumbing maintenance notice:
    the men's and women's restrooms on the 2nd floor of sector B will be closed on
    Wednesday 25 Nov, 13:00-16:00 (valve replacement). The restrooms on the
    1st floor remain open.
  relevant: true
  hard: [E1b-F2-MR, E1b-F2-WR]
  soft: []
  window: [2026-11-25 13:00, 2026-11-25 16:00]
- id: t23-p14
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-11-25 10:00
  subject: "Seminar: Long-term SLAM | 学术报告"
  text: |
    【学术报告 Seminar】
    Speaker: Dr. Li (TU München)
    Title: Long-term SLAM in changing environments
    Time: Fri 27 Nov 15:00-16:30
    Venue: 1D-201 meeting room (D区二楼会议室)
    欢迎各位老师同学参加！Coffee & snacks provided.
  relevant: false
- id: t23-p15
  map: paper
  category: weather
  language: zh
  send_time: 2026-11-27 07:30
  subject: "大风降温预警"
  text: |
    【安全提醒】气象台发布大风蓝色预警，今天（周五）全天阵风7-8级。
    请大家关好门窗，B区二楼阳台今天全天关闭，请勿前往。
    楼外区域也请尽量减少逗留。
  relevant: true
  hard: [E1b-F2-BAL]
  soft: [outside]
  window: [2026-11-27 00:00, 2026-11-27 23:59]
- id: t23-p16
  map: paper
  category: cleaning
  language: en
  send_time: 2026-11-26 17:00
  subject: "Carpet deep-cleaning in 1B-201 and 1B-203 on Saturday"
  text: |
    Facilities will deep-clean the carpets in classrooms 1B-201 and 1B-203 on
    Saturday 28 Nov from 08:00 to 14:00. The carpets need time to dry, so please
    stay out of both rooms until Sunday 08:00.
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09]
  soft: []
  window: [2026-11-28 08:00, 2026-11-29 08:00]
- id: t23-p17
  map: paper
  category: foreign
  language: en
  send_time: 2026-11-23 09:30
  subject: "Library closed on Sunday for inventory"
  text: |
    The university library will be closed on Sunday 29 Nov for the annual
    inventory, including the self-study room on the library's ground floor.
    Book returns can be made at the drop box outside.
  relevant: false
- id: t23-p18
  map: paper
  category: crowd
  language: zh
  send_time: 2026-11-27 09:00
  subject: "周六学院开放日，一楼大厅人流较大"
  text: |
    本周六（11月28日）9:00-16:00学院开放日，一楼大厅设签到台和展位，
    预计参观人数较多，请推车和机器人尽量避开大厅。
    D区实验室参观路线：一楼大厅 → D区一楼主走廊 → 1D-105 Mars Lab，沿线人员较多。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1d-F1-COR-01, E1d-F1-13]
  window: [2026-11-28 09:00, 2026-11-28 16:00]
- id: t23-p19
  map: paper
  category: end
  language: en
  send_time: 2026-11-27 16:30
  subject: "1B-112 painting finished early"
  text: |
    Good news: the painting in Prof. Kneip's office 1B-112 finished today.
    The room is accessible again as of now; parcels held in 1B-110 can be collected.
  relevant: true
  hard: []
  soft: []
  before: [t23-p03]
  lifted: [E1b-F1-07]
- id: t23-p20
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-11-24 10:30
  subject: "D区一楼男卫生间维修"
  text: |
    通知：D区一楼男卫生间小便池漏水，定于11月26日（周四）10:00-15:00维修，
    维修期间关闭，请使用二楼卫生间。
  relevant: true
  hard: [E1d-F1-MR]
  soft: []
  window: [2026-11-26 10:00, 2026-11-26 15:00]
- id: t23-p21
  map: paper
  category: negative
  language: mixed
  send_time: 2026-11-25 17:45
  subject: "取消 Cancelled: D区一楼男卫生间维修"
  text: |
    各位，周四的D区一楼男卫生间维修取消了（配件没到）。
    The restroom stays OPEN on Thursday, 正常使用。新时间另行通知。
  relevant: true
  hard: []
  soft: []
  before: [t23-p20]
  lifted: [E1d-F1-MR]
- id: t23-p22
  map: paper
  category: service
  language: de
  send_time: 2026-11-23 15:00
  subject: "Möbellieferung für Raum 1A-106"
  text: |
    Hallo zusammen,
    am Dienstag (24.11.) zwischen 13 und 15 Uhr werden neue Tische für das
    Robotik-Trainingslabor 1A-106 geliefert. Der Hauptflur in Sektor C
    (Erdgeschoss) ist dann teilweise mit Paletten zugestellt - bitte vorsichtig
    und wenn möglich meiden. Das Labor selbst ist in der Zeit gesperrt.
    Danke!
  relevant: true
  hard: [E1c-F1-08]
  soft: [E1c-F1-COR-01]
  window: [2026-11-24 13:00, 2026-11-24 15:00]
- id: t23-p23
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-11-26 11:40
  subject: "二食堂周五菜单"
  text: |
    二食堂本周五特色菜：红烧狮子头、番茄牛腩、清炒时蔬，欢迎品尝～
    另：C区二楼开水间的饮水机已更换滤芯，可放心饮用。
  relevant: false
- id: t23-p24
  map: paper
  category: closure
  language: mixed
  send_time: 2026-11-28 20:10
  subject: "周日 1A-201 ~ 1A-205 closed for RoboMaster setup"
  text: |
    各位同学，
    RoboMaster campus league 将在周日(11/29)布置场地,
    rooms 1A-201, 1A-203, 1A-205 (C区二楼) closed 07:00-22:00，非工作人员请勿入内。
    C区二楼走廊照常通行 (corridor is NOT affected)。
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-11-29 07:00, 2026-11-29 22:00]
- id: t23-p25
  map: paper
  category: renovation
  language: zh
  send_time: 2026-11-23 11:00
  subject: "1D-203.A 办公室装修前拆除施工"
  text: |
    各位老师：
    1D-203.A办公室将于下周重新装修，本周先进行拆除作业，
    施工时间：11月26日8:00 至 11月27日18:00，期间该办公室封闭。
    1D-203各办公室门前的小走廊会有噪音和粉尘，请尽量绕行。
    不便之处，敬请谅解。
  relevant: true
  hard: [E1d-F2-08]
  soft: [E1d-F2-COR-03]
  window: [2026-11-26 08:00, 2026-11-27 18:00]
- id: t23-p26
  map: paper
  category: security
  language: en
  send_time: 2026-11-25 21:30
  subject: "Security: C sector back corridor locked tonight"
  text: |
    Campus security: a person without a campus card was seen in the ground floor
    C sector corridor this evening. Security is patrolling the building.
    The short back corridor of sector C that leads from staircase E1-ST-02 to the
    side exit will be locked from 22:00 tonight until 07:00 tomorrow morning.
    Nothing else changes; the main entrance stays open.
  relevant: true
  hard: [E1c-F1-COR-02]
  soft: []
  window: [2026-11-25 22:00, 2026-11-26 07:00]
- id: t23-p27
  map: paper
  category: network
  language: en
  send_time: 2026-11-27 10:20
  subject: "Network maintenance Saturday night - ground floor"
  text: |
    Dear colleagues,
    the core switch serving the ground floor of sectors B, C and D will be
    upgraded from Saturday 28 Nov 23:00 to Sunday 29 Nov 03:00. Wired and
    wireless network on the whole ground floor of these sectors will be down.
    The 2nd floor is on a different switch and is not affected.
    IT Services
  relevant: true
  hard: []
  soft: [E1b-F1, E1c-F1, E1d-F1]
  window: [2026-11-28 23:00, 2026-11-29 03:00]
- id: t23-p28
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-11-28 08:30
  subject: "楼梯 E1-ST-08 刷漆 stair painting"
  text: |
    D区楼梯 E1-ST-08 今天 Sat 9:00-17:00 扶手刷漆 (painting the handrails),
    禁止通行 no access!! Please use E1-ST-09 instead, 谢谢。
  relevant: true
  hard: [E1-ST-08]
  soft: []
  window: [2026-11-28 09:00, 2026-11-28 17:00]
- id: t23-p29
  map: paper
  category: foreign
  language: de
  send_time: 2026-11-24 13:00
  subject: "Sperrung im Gebäude der SLST"
  text: |
    Kurze Info weitergeleitet von der Life-Science-Fakultät (SLST):
    In deren Gebäude ist der Aufzug im Flur vor Raum 1B-101 bis Montag gesperrt.
    Das betrifft NICHT unser SIST-Gebäude.
  relevant: false
- id: t23-p30
  map: paper
  category: end
  language: zh
  send_time: 2026-11-29 12:30
  subject: "1A-201提前开放"
  text: |
    更新：RoboMaster场地布置进度比预期快，1A-201现已开放，可以正常使用。
    1A-203、1A-205仍封闭至今晚22:00。
  relevant: true
  hard: [E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-11-29 07:00, 2026-11-29 22:00]
  before: [t23-p24]
  lifted: [E1c-F2-01]
- id: t23-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-11-23 09:10
  subject: "1A-104、1A-107教室周二关闭"
  text: |
    各位同学：
    因实验设备搬迁，C区一楼1A-104、1A-107两间教室11月24日（周二）8:00-20:00关闭，
    当天课程改至1A-109上课。
    教务办
  relevant: true
  hard: [E1c-F1-07, E1c-F1-04]
  soft: []
  window: [2026-11-24 08:00, 2026-11-24 20:00]
- id: t23-u02
  map: utm
  category: cleaning
  language: en
  send_time: 2026-11-23 16:00
  subject: "Lobby deep cleaning Wednesday early morning"
  text: |
    The ground floor lobby will be deep-cleaned on Wednesday 25 Nov from 06:00 to
    08:00. The floor will be wet; please walk carefully along the sides.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-11-25 06:00, 2026-11-25 08:00]
- id: t23-u03
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-11-24 09:45
  subject: "Kaffeemaschine wieder da"
  text: |
    Hallo zusammen, die Kaffeemaschine im Flur von Sektor D im 2. OG ist repariert
    und steht wieder neben dem Besprechungsraum 1D-201. Bitte Kaffeepulver nicht
    im Waschbecken entsorgen!
  relevant: false
- id: t23-u04
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-11-24 14:30
  subject: "喷淋系统检测 sprinkler inspection 1D-104 / 1D-106"
  text: |
    Facility notice 物业通知:
    Sprinkler inspection in rooms 1D-104 and 1D-106 on Thu 26 Nov 10:00-11:30,
    两个房间检测期间关闭 closed.
    D区一楼主走廊可能有梯子 ladders in the D sector main corridor, 请小心通过。
  relevant: true
  hard: [E1d-F1-04, E1d-F1-05]
  soft: [E1d-F1-COR-01]
  window: [2026-11-26 10:00, 2026-11-26 11:30]
- id: t23-u05
  map: utm
  category: foreign
  language: en
  send_time: 2026-11-25 08:00
  subject: "Admin building lobby closed Thursday (filming)"
  text: |
    FYI: the lobby of the Administration Building will be closed on Thursday
    26 Nov, 09:00-12:00, for filming of the university promo video. Please use the
    north entrance of the Administration Building.
  relevant: false
- id: t23-u06
  map: utm
  category: vertical
  language: de
  send_time: 2026-11-25 11:20
  subject: "Aufzug E1-S1 außer Betrieb"
  text: |
    Der Aufzug E1-S1 ist ab sofort bis auf Weiteres außer Betrieb (Türsensor defekt).
    Bitte die Aufzüge E1-P1 oder E1-P2 benutzen. Wir informieren, sobald die
    Reparatur abgeschlossen ist.
  relevant: true
  hard: [E1-S1]
  soft: []
  window: [2026-11-25 11:20, open]
- id: t23-u07
  map: utm
  category: end
  language: en
  send_time: 2026-11-27 09:00
  subject: "E1-S1 back in service"
  text: |
    The door sensor of lift E1-S1 has been replaced. The lift is back in service.
  relevant: true
  hard: []
  soft: []
  before: [t23-u06]
  lifted: [E1-S1]
- id: t23-u08
  map: utm
  category: crowd
  language: zh
  send_time: 2026-11-26 12:00
  subject: "学院年度海报展"
  text: |
    学院年度研究生海报展将于11月27日（周五）13:00-17:00在二楼大厅举行，
    届时人员密集，请大家（以及送货机器人）尽量绕行。
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-11-27 13:00, 2026-11-27 17:00]
- id: t23-u09
  map: utm
  category: negative
  language: mixed
  send_time: 2026-11-26 18:00
  subject: "澄清 Clarification: 海报展范围"
  text: |
    几位同学问到：poster session 只在二楼大厅。
    一楼大厅和各楼层走廊 are NOT affected，正常通行。
  relevant: false
- id: t23-u10
  map: utm
  category: network
  language: zh
  send_time: 2026-11-23 14:00
  subject: "B区一楼教室无线网络优化施工"
  text: |
    网络中心通知：11月24日（周二）10:00-12:00对B区一楼1B-101、1B-103、1B-105、1B-107
    四间教室进行无线信号优化施工，期间教室内Wi-Fi中断，有线网络正常。
  relevant: true
  hard: []
  soft: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2026-11-24 10:00, 2026-11-24 12:00]
- id: t23-u11
  map: utm
  category: renovation
  language: en
  send_time: 2026-11-24 17:00
  subject: "Sector B ground floor balcony re-tiling"
  text: |
    The balcony of sector B on the ground floor will be re-tiled starting Thursday
    26 Nov, 08:00. It will stay closed until further notice.
  relevant: true
  hard: [E1b-F1-BAL]
  soft: []
  window: [2026-11-26 08:00, open]
- id: t23-u12
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-11-25 16:30
  subject: "失物招领"
  text: |
    今天下午在1A-208教室捡到一副白色蓝牙耳机，失主请到C区一楼教务办认领。
  relevant: false
- id: t23-u13
  map: utm
  category: time
  language: de
  send_time: 2026-11-24 07:30
  subject: "Korrektur: Sperrung 1A-104 / 1A-107 verschoben"
  text: |
    Korrektur zur gestrigen Mitteilung: Die Sperrung der Räume 1A-104 und 1A-107
    wird auf Mittwoch, 25.11., 8:00-20:00 Uhr verschoben. Heute (Dienstag)
    finden die Kurse dort normal statt.
  relevant: true
  hard: [E1c-F1-07, E1c-F1-04]
  soft: []
  window: [2026-11-25 08:00, 2026-11-25 20:00]
  before: [t23-u01]
- id: t23-u14
  map: utm
  category: weather
  language: en
  send_time: 2026-11-25 06:45
  subject: "Heavy rain warning"
  text: |
    Heavy rain warning for Pudong today. The paths around the building tend to
    flood; please avoid outdoor areas from now until 20:00 if you can.
    Umbrella stands are placed at the main entrance.
  relevant: true
  hard: []
  soft: [outside]
  window: [2026-11-25 06:45, 2026-11-25 20:00]
- id: t23-u15
  map: utm
  category: service
  language: mixed
  send_time: 2026-11-26 09:30
  subject: "自动售货机更换 vending machine replacement"
  text: |
    Vending machine replacement in front of meeting room 1D-201, Fri 27 Nov 10:00-12:00.
    D区二楼主走廊会有工人和搬运车 (workers and trolleys in the D sector 2F main
    corridor)，请注意避让。1D-201 会议室正常使用。
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01]
  window: [2026-11-27 10:00, 2026-11-27 12:00]
- id: t23-u16
  map: utm
  category: closure
  language: en
  send_time: 2026-11-27 18:00
  subject: "Mars Lab closed over the weekend (laser calibration)"
  text: |
    Mars Lab rooms 1D-105 and 1D-205 are closed all weekend (Saturday 28 and
    Sunday 29 Nov) for laser scanner calibration. Laser safety: do not enter.
  relevant: true
  hard: [E1d-F1-13, E1d-F2-13]
  soft: []
  window: [2026-11-28 00:00, 2026-11-29 23:59]
- id: t23-u17
  map: utm
  category: foreign
  language: zh
  send_time: 2026-11-28 10:00
  subject: "创艺学院展厅布展"
  text: |
    创意与艺术学院（SCA）一楼展厅本周末布展，11月28日-29日展厅及其门前走廊封闭，
    请勿进入。
  relevant: false
- id: t23-u18
  map: utm
  category: cleaning
  language: de
  send_time: 2026-11-28 15:00
  subject: "Grundreinigung Toiletten Sektor C, EG"
  text: |
    Am Sonntag, 29.11., werden die Damen- und Herrentoilette in Sektor C im
    Erdgeschoss von 9 bis 12 Uhr grundgereinigt und sind in dieser Zeit gesperrt.
  relevant: true
  hard: [E1c-F1-WR, E1c-F1-MR]
  soft: []
  window: [2026-11-29 09:00, 2026-11-29 12:00]
- id: t23-u19
  map: utm
  category: security
  language: en
  send_time: 2026-11-23 12:00
  subject: "Access control: Prof. Schwertfeger's offices"
  text: |
    After the recent equipment theft, Prof. Schwertfeger's offices 1D-103.A and
    1D-203.A are card-access only from today. Delivery robots must not enter them
    unescorted until further notice; leave parcels at the front desk instead.
  relevant: true
  hard: [E1d-F1-08, E1d-F2-08]
  soft: []
  window: [2026-11-23 12:00, open]
- id: t23-u20
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-11-29 19:00
  subject: "SIST Weekly 本周简讯 #48"
  text: |
    SIST Weekly 本周简讯
    1) 1D-101 会议室新投影仪已安装完毕 - new projector installed.
    2) Next Monday seminar in 1B-109 VIP conference room, 14:00, 欢迎参加。
    3) 二食堂 new menu from December.
    4) 12月1日起一楼大厅咖啡车营业时间延长到 19:00.
  relevant: false
- id: t23-d01
  map: demo
  category: closure
  language: de
  send_time: 2026-11-23 08:00
  subject: "Besprechungsraum 1A-103 am Dienstag gesperrt"
  text: |
    Liebe alle,
    der Besprechungsraum 1A-103 ist am Dienstag, 24.11., ganztägig gesperrt
    (vertraulicher Workshop mit einem externen Partner). Bitte keine Lieferungen
    in den Raum.
    Danke, Lena
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-11-24 00:00, 2026-11-24 23:59]
- id: t23-d02
  map: demo
  category: maintenance
  language: en
  send_time: 2026-11-23 10:30
  subject: "UPS battery replacement in server room 1B-190"
  text: |
    Hi everyone,
    the UPS batteries in server room 1B-190 will be replaced on Wednesday 25 Nov,
    09:00-13:00. No access except for the technicians. Daniel's office 1B-101 next
    door stays open, but expect some noise.
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-11-25 09:00, 2026-11-25 13:00]
- id: t23-d03
  map: demo
  category: cleaning
  language: mixed
  send_time: 2026-11-24 07:50
  subject: "Kitchen 1C-108 厨房 deep clean today"
  text: |
    Kitchen 1C-108 厨房今天 deep cleaning, closed 10:00-12:00 (cleaning + 地面晾干 drying).
    Please use the coffee machine in the main hall meanwhile.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-11-24 10:00, 2026-11-24 12:00]
- id: t23-d04
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-11-24 12:15
  subject: "Anmeldung Weihnachtsfeier"
  text: |
    Servus zusammen,
    bitte tragt euch bis Freitag für die Weihnachtsfeier in die Liste ein.
    Die Liste hängt an der Tür von Mei Chen (Raum 1B-102).
    Glühwein gibt's wie immer!
  relevant: false
- id: t23-d05
  map: demo
  category: crowd
  language: en
  send_time: 2026-11-25 09:00
  subject: "Open lab afternoon on Thursday"
  text: |
    Open lab afternoon: the robotics lab (1C-102) and the computer vision lab
    (1C-106) show demos on Thursday 26 Nov, 14:00-17:00. Expect lots of visitors in
    both labs and in the ground floor corridor of sector C.
  relevant: true
  hard: []
  soft: [SBc-F1-COR, SBc-F1-02, SBc-F1-06]
  window: [2026-11-26 14:00, 2026-11-26 17:00]
- id: t23-d06
  map: demo
  category: vertical
  language: zh
  send_time: 2026-11-25 14:20
  subject: "1号电梯检修停用"
  text: |
    各位同事：
    1号电梯本周四、周五停用检修（11月26日8:00至11月27日18:00），
    请使用2号电梯或A、C两侧的楼梯。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-11-26 08:00, 2026-11-27 18:00]
- id: t23-d07
  map: demo
  category: network
  language: de
  send_time: 2026-11-24 16:00
  subject: "WLAN-Arbeiten 2. OG Sektor C"
  text: |
    Hinweis der IT: Am Mittwoch, 25.11., von 8 bis 10 Uhr werden im gesamten
    Sektor C im 2. OG (Flur und alle Räume) die WLAN-Access-Points getauscht.
    In dieser Zeit ist mit Verbindungsabbrüchen zu rechnen.
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-11-25 08:00, 2026-11-25 10:00]
- id: t23-d08
  map: demo
  category: negative
  language: en
  send_time: 2026-11-26 08:30
  subject: "Lift 2 is running normally"
  text: |
    Just to be clear after yesterday's mail: only lift 1 is being inspected.
    Lift 2 is NOT affected and runs normally on both floors.
  relevant: false
- id: t23-d09
  map: demo
  category: foreign
  language: mixed
  send_time: 2026-11-26 10:00
  subject: "Mensa Garching 食堂 closed Friday"
  text: |
    FYI 转发: Mensa Garching is closed on Friday 27 Nov (kitchen inspection),
    食堂周五不开. Also the big lecture hall in the Maschinenwesen building is
    blocked for exams all day. 与我们楼无关，just for your lunch planning.
  relevant: false
- id: t23-d10
  map: demo
  category: time
  language: de
  send_time: 2026-11-23 15:30
  subject: "Änderung: Workshop in 1A-103 erst ab 13 Uhr"
  text: |
    Kleine Änderung zu heute Morgen: Der Workshop in 1A-103 beginnt am Dienstag erst
    um 13:00 Uhr. Der Raum ist daher nur von 13:00 bis 18:00 Uhr gesperrt,
    vormittags kann er normal genutzt werden.
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-11-24 13:00, 2026-11-24 18:00]
  before: [t23-d01]
- id: t23-d11
  map: demo
  category: renovation
  language: en
  send_time: 2026-11-23 11:45
  subject: "New flooring in office 2A-206"
  text: |
    Yuki Tanaka's office 2A-206 gets a new floor from Thursday 26 Nov 07:00 until
    Saturday 28 Nov 12:00. The office is closed during the works; Yuki sits in
    2A-202 with Omar in the meantime.
  relevant: true
  hard: [SBa-F2-06]
  soft: []
  window: [2026-11-26 07:00, 2026-11-28 12:00]
- id: t23-d12
  map: demo
  category: service
  language: zh
  send_time: 2026-11-27 08:10
  subject: "大厅家具搬运"
  text: |
    今天上午10:00-11:30一楼大厅（main hall, 1B-100）有家具搬运，入口处堆放纸箱，
    请推车和机器人注意避让。
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-11-27 10:00, 2026-11-27 11:30]
- id: t23-d13
  map: demo
  category: security
  language: mixed
  send_time: 2026-11-25 19:00
  subject: "安全提醒 Security: storage room 2C-208 sealed"
  text: |
    Security alert 安全提醒:
    The lock of storage room 2C-208 储藏室 was found broken this afternoon.
    Room is sealed 已封存 pending investigation, until further notice. No entry please.
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-11-25 19:00, open]
- id: t23-d14
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-11-25 11:00
  subject: "Reading group Friday"
  text: |
    Reading group this Friday, 16:00, in meeting room 2B-203.
    Paper: "Neural fields for SLAM". Cookies courtesy of Sara Costa!
  relevant: false
- id: t23-d15
  map: demo
  category: weather
  language: de
  send_time: 2026-11-26 06:30
  subject: "Glatteis-Warnung"
  text: |
    Achtung Glatteis! Die Außenwege auf dem Campusgelände sind heute bis ca.
    12 Uhr spiegelglatt. Der Haupteingang wird gestreut; bitte die übrigen
    Außenbereiche meiden.
  relevant: true
  hard: []
  soft: [outside]
  window: [2026-11-26 06:30, 2026-11-26 12:00]
- id: t23-d16
  map: demo
  category: end
  language: mixed
  send_time: 2026-11-27 15:00
  subject: "1号电梯 lift 1 back in service"
  text: |
    1号电梯检修完成 - lift 1 is back in service, 已恢复正常使用。Thanks!
  relevant: true
  hard: []
  soft: []
  before: [t23-d06]
  lifted: [SB-E1-F1, SB-E1-F2]
- id: t23-d17
  map: demo
  category: closure
  language: en
  send_time: 2026-11-26 13:00
  subject: "Sector A washrooms closed Friday morning"
  text: |
    The washrooms in sector A (1A-105 on the ground floor and 2A-205 upstairs)
    are closed on Friday 27 Nov, 08:00-12:00, for repairs.
    Please use the washrooms in sector C.
  relevant: true
  hard: [SBa-F1-05, SBa-F2-05]
  soft: []
  window: [2026-11-27 08:00, 2026-11-27 12:00]
- id: t23-d18
  map: demo
  category: crowd
  language: zh
  send_time: 2026-11-27 17:30
  subject: "周六考试，A区教室禁止进入"
  text: |
    明天（11月28日，周六）9:00-12:00在1A-108和2A-208教室举行研究生入学考试，
    考场禁止进入；A区一、二楼走廊请保持安静，勿逗留。
  relevant: true
  hard: [SBa-F1-08, SBa-F2-08]
  soft: [SBa-F1-COR, SBa-F2-COR]
  window: [2026-11-28 09:00, 2026-11-28 12:00]
- id: t23-d19
  map: demo
  category: foreign
  language: de
  send_time: 2026-11-28 09:00
  subject: "Physik-Gebäude: Haupteingang gesperrt"
  text: |
    Zur Info: Im Physik-Departement ist der Haupteingang samt Foyer am Wochenende
    wegen Bauarbeiten gesperrt. Unser Gebäude ist davon nicht betroffen.
  relevant: false
- id: t23-d20
  map: demo
  category: maintenance
  language: de
  send_time: 2026-11-24 09:00
  subject: "Heizungswartung 2C-202 und 2C-206"
  text: |
    Liebe Kolleg:innen,
    am Donnerstag, 26.11., von 13 bis 16 Uhr werden die Heizkörper im
    Netzwerklabor (2C-202) und im HRI-Labor (2C-206) gewartet.
    Beide Räume sind in dieser Zeit gesperrt.
  relevant: true
  hard: [SBc-F2-02, SBc-F2-06]
  soft: []
  window: [2026-11-26 13:00, 2026-11-26 16:00]
- id: t23-d21
  map: demo
  category: end
  language: en
  send_time: 2026-11-26 15:10
  subject: "Networking lab open again"
  text: |
    Heating work in the networking lab 2C-202 is done - the lab is open again.
    The HRI lab 2C-206 stays closed until 16:00 as planned.
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-11-26 13:00, 2026-11-26 16:00]
  before: [t23-d20]
  lifted: [SBc-F2-02]
- id: t23-d22
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-11-28 11:00
  subject: "失物招领：钥匙"
  text: |
    在B区二楼走廊捡到一串钥匙（带蓝色挂绳），已交到2B-202 Lukas的办公室，请失主前去认领。
  relevant: false
- id: t23-d23
  map: demo
  category: negative
  language: mixed
  send_time: 2026-11-24 18:00
  subject: "Cancelled: flooring in 2A-206 地板更换取消"
  text: |
    Hi all, the flooring works in 2A-206 are cancelled (supplier delay).
    地板更换取消，Yuki的办公室照常开放 - the office stays open this week.
  relevant: true
  hard: []
  soft: []
  before: [t23-d11]
  lifted: [SBa-F2-06]
- id: t23-d24
  map: demo
  category: network
  language: en
  send_time: 2026-11-27 12:00
  subject: "Switch replacement in server room 2B-290 on Saturday"
  text: |
    We replace the network switch in server room 2B-290 on Saturday 28 Nov,
    10:00-14:00. The server room is closed during the work, and Wi-Fi on the whole
    2nd floor will be intermittent.
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SB-F2]
  window: [2026-11-28 10:00, 2026-11-28 14:00]
- id: t23-d25
  map: demo
  category: cleaning
  language: de
  send_time: 2026-11-28 18:00
  subject: "Nassreinigung der Flure im EG"
  text: |
    Am Sonntag, 29.11., werden von 7 bis 9 Uhr die Flure im Erdgeschoss
    (Sektoren A, B und C) nass gereinigt. Rutschgefahr - bitte vorsichtig gehen.
  relevant: true
  hard: []
  soft: [SBa-F1-COR, SBb-F1-COR, SBc-F1-COR]
  window: [2026-11-29 07:00, 2026-11-29 09:00]
- id: t23-c01
  map: cad
  category: crowd
  language: zh
  send_time: 2026-11-23 09:00
  subject: "学院年度大会通知"
  text: |
    各位老师、同学：
    学院年度大会定于本周三（11月25日）14:00-17:30在E1a-F1-01报告厅举行，
    预计约350人参加，13:30开始签到。签到期间一楼大厅（E1d-F1-01）人流密集，
    请送货机器人和推车避开报告厅及大厅。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-11-25 13:30, 2026-11-25 17:30]
- id: t23-c02
  map: cad
  category: closure
  language: zh
  send_time: 2026-11-23 10:20
  subject: "E1d-F1-13湿实验室化学品清点，暂停开放"
  text: |
    通知：E1d-F1-13测试实验研究室（湿）将进行化学品年度清点，
    11月24日9:00至11月26日18:00关闭，非实验室人员禁止入内。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-11-24 09:00, 2026-11-26 18:00]
- id: t23-c03
  map: cad
  category: cleaning
  language: mixed
  send_time: 2026-11-24 08:00
  subject: "开水间 cleaning today"
  text: |
    今天 10:00-11:00 开水间 descaling & cleaning，
    楼里两个开水间都暂停使用 (both hot-water rooms closed)。请提前接好水~
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-11-24 10:00, 2026-11-24 11:00]
- id: t23-c04
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-11-24 12:00
  subject: "《机器学习》答疑课照常"
  text: |
    同学们好，本周四下午在E2-F1-09微型教室的《机器学习》答疑课照常进行，
    欢迎带着作业问题来。助教：王同学
  relevant: false
- id: t23-c05
  map: cad
  category: maintenance
  language: en
  send_time: 2026-11-24 15:00
  subject: "AHU maintenance in plant room E1d-F1-02"
  text: |
    Air handling unit maintenance in the AC plant room E1d-F1-02 on Thursday
    26 Nov, 09:00-12:00. Plant room closed. The meeting room next door is not
    affected and can be used as usual.
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-11-26 09:00, 2026-11-26 12:00]
- id: t23-c06
  map: cad
  category: vertical
  language: zh
  send_time: 2026-11-25 08:30
  subject: "E2客梯维保，电梯厅封闭"
  text: |
    E2栋两部客梯将于11月27日（周五）8:00-12:00维保，
    期间E2-F1-01电梯厅（含门厅）封闭，请从E1大厅的货梯/无障碍电梯上下楼。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-11-27 08:00, 2026-11-27 12:00]
- id: t23-c07
  map: cad
  category: network
  language: zh
  send_time: 2026-11-25 10:00
  subject: "E2微型教室区无线网络升级"
  text: |
    网络中心通知：11月26日（周四）19:00-22:00对E2一楼走廊（E2-F1-03一带）
    以及E2-F1-08、E2-F1-09、E2-F1-10三间微型教室的无线网络进行升级，期间信号中断。
  relevant: true
  hard: []
  soft: ["微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏", "E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-11-26 19:00, 2026-11-26 22:00]
- id: t23-c08
  map: cad
  category: negative
  language: zh
  send_time: 2026-11-25 11:30
  subject: "E1d-F1-14正常开放"
  text: |
    补充说明：本次化学品清点只涉及E1d-F1-13，
    E1d-F1-14测试实验研究室（湿）不受影响，正常开放。
  relevant: false
- id: t23-c09
  map: cad
  category: foreign
  language: en
  send_time: 2026-11-25 13:00
  subject: "Zhangjiang Lab lecture hall closed"
  text: |
    Forwarded: the lecture hall of Zhangjiang Laboratory (Haike Road) is closed on
    Friday for stage repairs. The joint workshop moves to their meeting room 3.
  relevant: false
- id: t23-c10
  map: cad
  category: time
  language: zh
  send_time: 2026-11-25 16:00
  subject: "【时间调整】年度大会推迟"
  text: |
    各位：原定今天14:00的学院年度大会推迟至15:00开始，18:30结束，
    14:30开始签到。地点不变（E1a-F1-01报告厅）。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-11-25 14:30, 2026-11-25 18:30]
  before: [t23-c01]
- id: t23-c11
  map: cad
  category: renovation
  language: zh
  send_time: 2026-11-23 14:00
  subject: "教学实验室改造施工"
  text: |
    即日起E1c-F1-05、E1c-F1-06两间教学实验室进行改造施工，
    施工区域封闭，恢复时间另行通知。相关实验课临时调整到E1c-F1-08。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-11-23 14:00, open]
- id: t23-c12
  map: cad
  category: end
  language: mixed
  send_time: 2026-11-27 17:00
  subject: "E1c-F1-05 reopened / E1c-F1-06 仍封闭"
  text: |
    Update: E1c-F1-05 改造完成 finished, reopened from now.
    E1c-F1-06 仍在施工 still closed until further notice.
  relevant: true
  hard: ["E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-11-23 14:00, open]
  before: [t23-c11]
  lifted: ["E1c-F1-05 教学实验室"]
- id: t23-c13
  map: cad
  category: security
  language: en
  send_time: 2026-11-26 07:40
  subject: "Balcony locked after break-in attempt"
  text: |
    Security notice: after a break-in attempt last night, the balcony (阳台) of the
    B wing is locked and off-limits until further notice.
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-11-26 07:40, open]
- id: t23-c14
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-11-26 12:30
  subject: "Lunch talk 午餐讲座 Friday"
  text: |
    午餐讲座 lunch talk this Friday 12:00 in the D-wing 会议室,
    topic: robot learning from demonstration. Pizza provided, 欢迎参加!
  relevant: false
- id: t23-c15
  map: cad
  category: service
  language: zh
  send_time: 2026-11-26 16:00
  subject: "B区走廊更换灯具"
  text: |
    明天（11月27日）9:00-11:00更换B区走廊（E1b-F1-04至E1b-F1-12一段）的灯具，
    走廊内有梯子，请小心通行，机器人尽量绕行。
  relevant: true
  hard: []
  soft: ["room_248"]
  window: [2026-11-27 09:00, 2026-11-27 11:00]
- id: t23-c16
  map: cad
  category: crowd
  language: zh
  send_time: 2026-11-27 08:00
  subject: "新生见面会"
  text: |
    今天12:00-13:30在E1d-F1-07举办研究生新生见面会（含自助午餐），
    人会比较多，送餐以外的机器人请勿进入。
  relevant: true
  hard: []
  soft: ["E1d-F1-07"]
  window: [2026-11-27 12:00, 2026-11-27 13:30]
- id: t23-c17
  map: cad
  category: foreign
  language: zh
  send_time: 2026-11-27 09:30
  subject: "二号学生活动中心暂停开放"
  text: |
    转发：二号学生活动中心因消防整改，11月28日至11月30日暂停开放，
    一楼排练厅和二楼会议室的预约全部取消。
  relevant: false
- id: t23-c18
  map: cad
  category: weather
  language: mixed
  send_time: 2026-11-27 07:00
  subject: "暴雨 heavy rain: 大厅入口进水"
  text: |
    暴雨 heavy rain this morning - E1d-F1-01 大厅入口 water ingress,
    大厅地面湿滑 floor slippery, 请绕行 until 12:00. 物业正在处理。
  relevant: true
  hard: []
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-11-27 07:00, 2026-11-27 12:00]
- id: t23-c19
  map: cad
  category: cleaning
  language: en
  send_time: 2026-11-27 14:00
  subject: "Disinfection: shower room and accessible toilet"
  text: |
    On Sunday 29 Nov, 08:00-10:00, the shower room (淋浴) and the accessible
    toilet / cleaning closet (残卫 清洁间) will be disinfected. Both are closed
    during that time.
  relevant: true
  hard: ["淋浴", "残卫 清洁间"]
  soft: []
  window: [2026-11-29 08:00, 2026-11-29 10:00]
- id: t23-c20
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-11-28 10:00
  subject: "本周小结"
  text: |
    本周小结：
    1. E2-F1-12的投影仪已修好；
    2. 理论与计算研究室下周组会改到周二下午；
    3. 开水间饮水机已换新滤芯；
    4. 请大家离开会议室时随手关灯。
  relevant: false
- id: t23-c21
  map: cad
  category: closure
  language: en
  send_time: 2026-11-28 16:00
  subject: "Dry labs E1d-F1-03 / E1d-F1-04 closed Monday"
  text: |
    The dry labs E1d-F1-03 and E1d-F1-04 will be closed on Monday 30 Nov,
    08:00-18:00, for an equipment audit. Please do not enter.
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）"]
  soft: []
  window: [2026-11-30 08:00, 2026-11-30 18:00]
- id: t23-c22
  map: cad
  category: negative
  language: mixed
  send_time: 2026-11-28 17:30
  subject: "更正 Correction: only E1d-F1-04 closed on Monday"
  text: |
    更正 Correction: on Monday only E1d-F1-04 is closed for the audit.
    E1d-F1-03 is NOT affected，正常使用。Sorry!
  relevant: true
  hard: ["E1d-F1-04 测试实验研究室（干）"]
  soft: []
  window: [2026-11-30 08:00, 2026-11-30 18:00]
  before: [t23-c21]
  lifted: ["E1d-F1-03 测试实验研究室（干）"]
- id: t23-c23
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-11-24 11:00
  subject: "女卫生间水管维修"
  text: |
    通知：靠近大厅的那间女卫生间（单独的一间，不是E2那边的）水管维修，
    11月25日（周三）13:00-15:00关闭，请使用其他卫生间。
  relevant: true
  hard: ["女卫生间"]
  soft: []
  window: [2026-11-25 13:00, 2026-11-25 15:00]
- id: t23-c24
  map: cad
  category: time
  language: de
  send_time: 2026-11-26 10:00
  subject: "Aufzugswartung E2 verschoben"
  text: |
    Die Wartung der Personenaufzüge in E2 wird von Freitag auf Samstag, 28.11.,
    8:00-12:00 Uhr verschoben. Die Aufzugshalle E2-F1-01 ist dann gesperrt;
    am Freitag ist alles normal geöffnet.
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-11-28 08:00, 2026-11-28 12:00]
  before: [t23-c06]
- id: t23-c25
  map: cad
  category: end
  language: zh
  send_time: 2026-11-26 20:00
  subject: "阳台恢复开放"
  text: |
    保卫处通知：阳台门锁已更换，今晚起恢复开放。
  relevant: true
  hard: []
  soft: []
  before: [t23-c13]
  lifted: ["阳台"]
