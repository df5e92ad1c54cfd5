# Blind test26 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t26-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-12-21 08:15
  subject: "1D-101 closed Tuesday (external audit)"
  text: |
    Dear colleagues,

    the D-sector meeting room 1D-101 on the ground floor will be closed on
    Tuesday, 22 December, from 09:00 to 17:00 for the external financial audit.
    Please do not enter, and move your meetings to 1D-201 upstairs, which is
    free all day.

    Thanks,
    Admin Office E1
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-12-22 09:00, 2026-12-22 17:00]
- id: t26-p02
  map: paper
  category: time
  language: en
  send_time: 2026-12-21 16:45
  subject: "RE: 1D-101 closed Tuesday (external audit) - new end time"
  text: |
    Small update: the auditors need more time, so 1D-101 stays closed on Tuesday
    until 19:00 (not 17:00). Start is still 09:00.

    > the D-sector meeting room 1D-101 on the ground floor will be closed on
    > Tuesday, 22 December, from 09:00 to 17:00 for the external financial audit.
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-12-22 09:00, 2026-12-22 19:00]
  before: [t26-p01]
- id: t26-p03
  map: paper
  category: renovation
  language: zh
  send_time: 2026-12-21 10:02
  subject: "【通知】B区二楼淋浴间翻新"
  text: |
    各位老师、同学：
    B区二楼淋浴间（E1b-F2-SHOWER）将于本周三（12月23日）开始翻新，预计周五（12月25日）18:00完工。
    施工期间淋浴间关闭，请勿进入，可临时使用B区一楼淋浴间。
    给大家带来不便，敬请谅解。
    ——E1楼宇管理
  relevant: true
  hard: [E1b-F2-SHOWER]
  soft: []
  window: [2026-12-23 00:00, 2026-12-25 18:00]
- id: t26-p04
  map: paper
  category: maintenance
  language: de
  send_time: 2026-12-21 14:30
  subject: "Wartung Lüftung Raum 1B-104"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Donnerstag, 24.12., wird von 8:00 bis 12:00 Uhr die Lüftungsanlage in
    Raum 1B-104 gewartet. Der Raum darf in dieser Zeit nicht betreten werden
    (Deckenplatten offen, Leiter im Raum).

    Viele Grüße
    Haustechnik
  relevant: true
  hard: [E1b-F1-03]
  soft: []
  window: [2026-12-24 08:00, 2026-12-24 12:00]
- id: t26-p05
  map: paper
  category: end
  language: zh
  send_time: 2026-12-24 10:40
  subject: "1B-104 通风维护已完成"
  text: |
    1B-104 的通风维护提前完成了，房间现在可以正常使用。谢谢大家配合！
  relevant: true
  hard: []
  soft: []
  before: [t26-p04]
  lifted: [E1b-F1-03]
- id: t26-p06
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-12-22 07:50
  subject: "C区一楼走廊打蜡 floor waxing"
  text: |
    各位早～ 今天 9:00-11:30 一楼C区 main corridor 打蜡 (floor waxing)，地面很滑 slippery!!
    去实验室请从D区那边绕一下 🙏
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01]
  window: [2026-12-22 09:00, 2026-12-22 11:30]
- id: t26-p07
  map: paper
  category: crowd
  language: en
  send_time: 2026-12-22 09:10
  subject: "CS101 final exam - Wed 23 Dec, 1B-101 & 1B-103"
  text: |
    Hi all,
    the CS101 final exam takes place on Wednesday 23 Dec, 13:00-15:00, in
    classrooms 1B-101 and 1B-103 (ground floor, B sector). Nobody may enter the
    exam rooms during the exam. About 150 students will queue in the B sector
    main corridor from 12:30, so expect it to be crowded there.
    Teaching Office
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-12-23 12:30, 2026-12-23 15:00]
- id: t26-p08
  map: paper
  category: security
  language: zh
  send_time: 2026-12-22 11:00
  subject: "安保通知：Mars Lab 设备安全检查"
  text: |
    接保卫处通知，12月24日（周四）19:00 至 12月25日（周五）07:00，对D区一楼 1D-105（Mars Lab）进行设备安全检查。
    检查期间该实验室封闭，非授权人员及机器人一律不得进入。二楼 1D-205 不受影响。
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-12-24 19:00, 2026-12-25 07:00]
- id: t26-p09
  map: paper
  category: network
  language: en
  send_time: 2026-12-22 15:20
  subject: "[IT] Wi-Fi AP replacement, D sector 2F"
  text: |
    Dear users,
    on Wednesday (23 Dec) between 10:00 and 14:00 we will replace all wireless
    acces points on the 2nd floor of the D sector. Wi-Fi will be unavailable or
    unstable on that whole floor during the works. Wired network is not affected.
    IT Services
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-12-23 10:00, 2026-12-23 14:00]
- id: t26-p10
  map: paper
  category: vertical
  language: de
  send_time: 2026-12-23 08:05
  subject: "Aufzug E2-P3 heute außer Betrieb"
  text: |
    Hallo zusammen, der Aufzug E2-P3 ist heute wegen der TÜV-Prüfung bis ca. 16 Uhr
    außer Betrieb. Bitte nehmt solange den Aufzug E2-P4 daneben.
  relevant: true
  hard: [E2-P3]
  soft: []
  window: [2026-12-23 08:05, 2026-12-23 16:00]
- id: t26-p11
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-12-23 13:40
  subject: "ST-08 楼梯封闭 tomorrow"
  text: |
    Stair E1-ST-08 明天(周四)全天封闭 —— painting the handrails 刷扶手油漆.
    请走 E1-ST-09 or 电梯. thx
  relevant: true
  hard: [E1-ST-08]
  soft: []
  window: [2026-12-24 00:00, 2026-12-24 23:59]
- id: t26-p12
  map: paper
  category: weather
  language: en
  send_time: 2026-12-23 17:00
  subject: "Weather warning: strong wind and freezing rain on Thursday"
  text: |
    Shanghai Meteorological Service has issued a yellow warning for strong wind
    and freezing rain on Thursday, 24 December. From 06:00 to 20:00 on Thursday
    all outdoor areas around E1 are off-limits for robots and deliveries, and the
    balconies of the B sector (ground floor and 2F) will be locked.
    Please keep windows closed.
    Campus Safety Office
  relevant: true
  hard: [outdoor, E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2026-12-24 06:00, 2026-12-24 20:00]
- id: t26-p13
  map: paper
  category: service
  language: zh
  send_time: 2026-12-23 09:30
  subject: "家具配送 1A-104"
  text: |
    【后勤】明天（12/24）14:00-16:00 有新家具送到C区一楼 1A-104，搬运期间该房间不能进入。
    C区一楼主走廊会临时堆放纸箱和推车，通行会比较挤，请尽量绕行。
  relevant: true
  hard: [E1c-F1-07]
  soft: [E1c-F1-COR-01]
  window: [2026-12-24 14:00, 2026-12-24 16:00]
- id: t26-p14
  map: paper
  category: negative
  language: en
  send_time: 2026-12-22 10:00
  subject: "Water shut-off Thursday - which floors?"
  text: |
    Several people asked: the water shut-off on Thursday morning concerns ONLY the
    3rd floor of E1 (pipe replacement above 1B-308). The ground floor and the 2nd
    floor are NOT affected, so the washrooms and showers in the B sector work
    normally.
  relevant: false
- id: t26-p15
  map: paper
  category: cleaning
  language: de
  send_time: 2026-12-21 11:20
  subject: "Teppichreinigung Besprechungsraum 1D-201"
  text: |
    Hallo,
    der Besprechungsraum 1D-201 (D-Bereich, obere Etage) wird am Samstag, 26.12.,
    von 9 bis 15 Uhr nass shampooniert. Der Raum ist in dieser Zeit gesperrt,
    bitte nicht betreten.
    Gebäudereinigung
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-12-26 09:00, 2026-12-26 15:00]
- id: t26-p16
  map: paper
  category: negative
  language: zh
  send_time: 2026-12-23 16:00
  subject: "取消：1D-201 地毯清洗"
  text: |
    通知：原定12月26日（周六）对D区1D-201会议室进行的地毯清洗取消（清洁公司人手不足，改期另行通知）。
    周六会议室正常开放。
  relevant: true
  hard: []
  soft: []
  before: [t26-p15]
  lifted: [E1d-F2-07]
- id: t26-p17
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-21 12:00
  subject: "Lost & found: black umbrella"
  text: |
    Someone left a black umbrela and a blue thermos in classroom 1B-207 after
    Friday's lecture. They are now at the front desk in the E1 lobby. Please
    collect them before the holidays.
  relevant: false
- id: t26-p18
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-12-22 18:30
  subject: "讲座预告 | 基于osmAG的室内导航"
  text: |
    【学术讲座】
    题目：基于层次化区域图（osmAG）的室内机器人导航
    主讲人：Sören Schwertfeger 教授
    时间：12月24日（周四）14:00-15:30
    地点：E1 D区 1D-201 会议室
    欢迎感兴趣的老师同学参加！
  relevant: false
- id: t26-p19
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-12-24 09:00
  subject: "Frohe Weihnachten / Abwesenheit"
  text: |
    Liebe alle,
    ich wünsche euch frohe Weihnachten! Mein Büro 1B-112 ist vom 24.12. bis 04.01.
    nicht besetzt. Post und Pakete bitte im Sekretariat abgeben.
    Tom
  relevant: false
- id: t26-p20
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-12-25 10:00
  subject: "失物招领 Lost & Found"
  text: |
    在 1A-106 robotics training lab 捡到一个黑色U盘 (USB stick, 64GB)，已交到 E1 大厅 front desk，失主请尽快认领～
  relevant: false
- id: t26-p21
  map: paper
  category: foreign
  language: en
  send_time: 2026-12-22 13:00
  subject: "SLST building: 2F corridor closed Wednesday"
  text: |
    Notice from the School of Life Science and Technology: the 2nd floor corridor
    of the SLST building will be closed on Wednesday 23 Dec, 08:00-18:00, for floor
    resurfacing. Labs can be reached via the east stairs. This does not concern
    the SIST buildings.
  relevant: false
- id: t26-p22
  map: paper
  category: foreign
  language: zh
  send_time: 2026-12-24 08:30
  subject: "物质学院B区电梯维修"
  text: |
    【物质学院楼宇通知】物质学院大楼B区一楼1号电梯12月25日-27日维修，期间停止使用，请走楼梯。
  relevant: false
- id: t26-p23
  map: paper
  category: closure
  language: zh
  send_time: 2026-12-24 15:00
  subject: "D区1D-103实验隔间激光校准，禁止入内"
  text: |
    各位：
    12月25日（周五）至12月27日（周日）在D区一楼 1D-103.B、1D-103.C、1D-103.D、1D-103.E
    四个实验隔间进行激光雷达标定，存在激光危害，全程禁止入内（包括机器人）。
    1D-103.A（Schwertfeger老师办公室）不受影响，可以正常进出。
  relevant: true
  hard: [E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2026-12-25 00:00, 2026-12-27 23:59]
- id: t26-p24
  map: paper
  category: network
  language: mixed
  send_time: 2026-12-24 11:10
  subject: "Network cabling 1B-202 / 1B-204 周六"
  text: |
    Hi all，周六 (Dec 26) 9:00-12:00 在 1B-202 和 1B-204 做网线施工 network cabling，
    网络会断，门会开着但地上有线，please avoid these two rooms.
  relevant: true
  hard: []
  soft: [E1b-F2-02, E1b-F2-03]
  window: [2026-12-26 09:00, 2026-12-26 12:00]
- id: t26-p25
  map: paper
  category: renovation
  language: en
  send_time: 2026-12-25 09:00
  subject: "E1 Weekly #51"
  text: |
    E1 WEEKLY - 25 Dec 2026

    1) Repainting: rooms 1A-207 and 1A-209 (2nd floor, C sector) will be
       repainted from Monday 28 Dec to Wednesday 30 Dec. Both rooms are closed
       during that time.
    2) The new coffee machine next to the E1 lobby is working - enjoy!
    3) Photo contest: send your best campus pictures to the newsletter team by 31 Dec.
    4) Reminder: the VIP conference room 1B-109 can now be booked online.
  relevant: true
  hard: [E1c-F2-04, E1c-F2-05]
  soft: []
  window: [2026-12-28 00:00, 2026-12-30 23:59]
- id: t26-p26
  map: paper
  category: crowd
  language: zh
  send_time: 2026-12-25 16:20
  subject: "周六研究生开放日 E1大厅"
  text: |
    明天（周六 12/26）9:00-12:00 E1 一楼大厅举办研究生招生开放日，预计来访 300 人左右，
    大厅会非常拥挤，送货机器人请尽量避开大厅。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-12-26 09:00, 2026-12-26 12:00]
- id: t26-p27
  map: paper
  category: end
  language: de
  send_time: 2026-12-26 11:00
  subject: "AW: Lasertests 1D-103 - Teilfreigabe"
  text: |
    Kurzes Update: Die Kalibrierung in 1D-103.B und 1D-103.C ist abgeschlossen,
    beide Kabinen sind wieder frei. In 1D-103.D und 1D-103.E wird noch gemessen,
    die bleiben bis Sonntag 18 Uhr gesperrt.
    Gruß, Mars Lab
  relevant: true
  hard: [E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2026-12-26 11:00, 2026-12-27 18:00]
  before: [t26-p23]
  lifted: [E1d-F1-09, E1d-F1-10]
- id: t26-p28
  map: paper
  category: time
  language: zh
  send_time: 2026-12-22 20:10
  subject: "转发：CS101期末考试时间调整"
  text: |
    ---------- 转发的邮件 ----------
    发件人：教学办
    各位同学：CS101 期末考试时间调整为 12月23日（周三）14:00-16:00，地点不变（1B-101、1B-103）。
    考生请于 13:30 起在B区一楼走廊候考，考试期间考场禁止进入。
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-12-23 13:30, 2026-12-23 16:00]
  before: [t26-p07]
- id: t26-p29
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-26 09:00
  subject: "Secret Santa parcels"
  text: |
    Hi lab, reminder: Jiajie (1B-110) is collecting the Secret Santa presents.
    Please drop yours at his office before Sunday noon. Opening is Monday after
    the group meeting in 1D-101!
  relevant: false
- id: t26-p30
  map: paper
  category: maintenance
  language: en
  send_time: 2026-12-27 10:00
  subject: "Fire extinguisher inspection - C sector ground floor, Monday"
  text: |
    On Monday 28 Dec, 09:00-11:00, the fire safety contractor will inspect and
    replace fire extinguishers in all corridors of the C sector ground floor.
    Expect workers and trolleys in the corridors; please pass carefully.
    Rooms are not affected and remain open.
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01, E1c-F1-COR-02, E1c-F1-COR-03]
  window: [2026-12-28 09:00, 2026-12-28 11:00]
- id: t26-u01
  map: utm
  category: closure
  language: mixed
  send_time: 2026-12-21 09:00
  subject: "【紧急】1B-108 漏水 water leak"
  text: |
    紧急通知 URGENT：B区一楼 1B-108 天花板漏水 (ceiling leak)，即日起关闭 until further notice.
    请勿进入，物业正在处理。
  relevant: true
  hard: [E1b-F1-05]
  soft: []
  window: [2026-12-21 09:00, open]
- id: t26-u02
  map: utm
  category: end
  language: en
  send_time: 2026-12-24 17:30
  subject: "1B-108 reopened"
  text: |
    Good news: the leak in 1B-108 has been repaird and the ceiling panels are back.
    The room is open again from now on. Thanks for your patience!
  relevant: true
  hard: []
  soft: []
  before: [t26-u01]
  lifted: [E1b-F1-05]
- id: t26-u03
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-12-21 13:00
  subject: "D区卫生间深度保洁"
  text: |
    保洁通知：12月22日（周二）14:00-16:00 对D区一楼、二楼卫生间进行深度保洁消毒
    （E1d-F1-MR、E1d-F1-WR、E1d-F2-MR、E1d-F2-WR），期间暂停使用，请使用B区或C区卫生间。
  relevant: true
  hard: [E1d-F1-MR, E1d-F1-WR, E1d-F2-MR, E1d-F2-WR]
  soft: []
  window: [2026-12-22 14:00, 2026-12-22 16:00]
- id: t26-u04
  map: utm
  category: vertical
  language: en
  send_time: 2026-12-21 17:00
  subject: "Lift E1-P2 annual inspection"
  text: |
    Dear all, the lift E1-P2 in the B sector will be out of service on Wednesday
    23 Dec, 13:00-17:00, for its annual safety inspection. Stairs E1-ST-05 and
    E1-ST-06 remain open.
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-12-23 13:00, 2026-12-23 17:00]
- id: t26-u05
  map: utm
  category: time
  language: zh
  send_time: 2026-12-22 18:00
  subject: "更正：E1-P2电梯年检时间"
  text: |
    更正一下：B区 E1-P2 电梯年检改到周三上午 9:00-12:00，下午正常使用。
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-12-23 09:00, 2026-12-23 12:00]
  before: [t26-u04]
- id: t26-u06
  map: utm
  category: network
  language: de
  send_time: 2026-12-22 08:30
  subject: "Netzwerkumstellung C-Bereich EG heute Mittag"
  text: |
    Hallo,
    heute (Di, 22.12.) zwischen 12:00 und 13:30 stellen wir die Switches im
    C-Bereich, Erdgeschoss, um. In dieser Zeit ist das WLAN im gesamten C-Bereich
    EG gestört.
    IT-Service
  relevant: true
  hard: []
  soft: [E1c-F1]
  window: [2026-12-22 12:00, 2026-12-22 13:30]
- id: t26-u07
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-12-22 12:00
  subject: "Chrismas Market 圣诞集市 @ E1 2F"
  text: |
    🎄 Christmas Market 圣诞集市 🎄
    Thu 24 Dec 16:00-20:00 | E1 二楼大厅 2F lobby
    手作、热红酒、抽奖 —— 摊位很多，人会很挤，robots please keep away from the 2F lobby during the market!
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-12-24 16:00, 2026-12-24 20:00]
- id: t26-u08
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-12-22 14:00
  subject: "Seminar: LiDAR localization in large buildings"
  text: |
    Speaker: Fujing Xie
    Time: Wednesday 23 Dec, 15:00
    Room: 1B-209 (VIP conference room)
    Coffee and cookies will be served. All welcome.
  relevant: false
- id: t26-u09
  map: utm
  category: foreign
  language: zh
  send_time: 2026-12-23 09:00
  subject: "图书馆三楼自习区关闭"
  text: |
    图书馆通知：因期末考试周座位调整，图书馆三楼自习区12月24日至27日关闭，二楼自习区正常开放。
  relevant: false
- id: t26-u10
  map: utm
  category: renovation
  language: de
  send_time: 2026-12-22 16:00
  subject: "Malerarbeiten Raum 1D-204 am Freitag"
  text: |
    Liebe Nutzer, am Freitag, 25.12., wird Raum 1D-204 ganztägig gestrichen.
    Bitte den Raum an diesem Tag nicht betreten und Wertsachen vorher mitnehmen.
  relevant: true
  hard: [E1d-F2-04]
  soft: []
  window: [2026-12-25 00:00, 2026-12-25 23:59]
- id: t26-u11
  map: utm
  category: negative
  language: mixed
  send_time: 2026-12-23 10:30
  subject: "更正 Correction: 刷墙房间是 1D-206"
  text: |
    更正 correction：周五刷墙的是 1D-206，不是 1D-204！昨天邮件写错了 sorry。
    1D-204 周五照常使用，1D-206 全天不能进入。

    > Liebe Nutzer, am Freitag, 25.12., wird Raum 1D-204 ganztägig gestrichen.
  relevant: true
  hard: [E1d-F2-05]
  soft: []
  window: [2026-12-25 00:00, 2026-12-25 23:59]
  before: [t26-u10]
  lifted: [E1d-F2-04]
- id: t26-u12
  map: utm
  category: security
  language: en
  send_time: 2026-12-23 15:00
  subject: "Security drill - D sector ground floor corridor"
  text: |
    Campus Security will run a suspicious-package drill on Thursday 24 Dec from
    10:00 to 10:30. The D sector main corridor on the ground floor will be
    cordoned off for the duration. Please use the C sector corridor to reach the lobby.
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-12-24 10:00, 2026-12-24 10:30]
- id: t26-u13
  map: utm
  category: end
  language: zh
  send_time: 2026-12-24 10:20
  subject: "演练结束"
  text: |
    各位，安保演练已提前结束，D区一楼走廊解除封锁，恢复通行。
  relevant: true
  hard: []
  soft: []
  before: [t26-u12]
  lifted: [E1d-F1-COR-01]
- id: t26-u14
  map: utm
  category: weather
  language: zh
  send_time: 2026-12-24 07:00
  subject: "寒潮预警：室外结冰"
  text: |
    【寒潮预警】今天气温 -4℃，室外路面结冰严重。今天全天送货机器人不要去室外，包裹统一放在E1一楼大厅前台。
  relevant: true
  hard: [outside]
  soft: []
  window: [2026-12-24 07:00, 2026-12-24 23:59]
- id: t26-u15
  map: utm
  category: service
  language: de
  send_time: 2026-12-24 10:00
  subject: "Befüllung der Getränkeautomaten"
  text: |
    Am Freitag, 25.12., werden zwischen 9 und 10 Uhr die Getränkeautomaten in der
    Eingangshalle (Lobby, Erdgeschoss) befüllt. Paletten und Hubwagen stehen im
    Weg - bitte den Bereich in dieser Zeit möglichst meiden.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-12-25 09:00, 2026-12-25 10:00]
- id: t26-u16
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-12-25 12:00
  subject: "Christmas dinner tonight 圣诞晚餐"
  text: |
    今晚 18:00 食堂二楼 Christmas dinner！火鸡 turkey + 饺子，凭校园卡免费。
    食堂不在E1楼，大家别走错了哈。
  relevant: false
- id: t26-u17
  map: utm
  category: maintenance
  language: en
  send_time: 2026-12-25 14:00
  subject: "Ceiling lights replacement 1A-201 / 1A-203"
  text: |
    Facilities will replace the ceiling lights in rooms 1A-201 and 1A-203
    (C sector, 2nd floor) on Monday 28 Dec from 08:30 to 12:00. Ladders will be in
    the rooms, so please stay out until the work is finished. 1A-205 next door is
    not affected.
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02]
  soft: []
  window: [2026-12-28 08:30, 2026-12-28 12:00]
- id: t26-u18
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-12-26 10:00
  subject: "周一组会提醒"
  text: |
    提醒：周一（12/28）上午10点组会照常在 1D-201 开，记得带电脑，Tom Kneip 老师也会来。
  relevant: false
- id: t26-u19
  map: utm
  category: negative
  language: de
  send_time: 2026-12-26 15:00
  subject: "Keine Sperrung: VIP-Raum 1B-109"
  text: |
    Hallo zusammen, es kursiert das Gerücht, dass der VIP-Konferenzraum 1B-109
    nächste Woche gesperrt sei. Das stimmt nicht - der Raum ist ganz normal
    nutzbar. Gesperrt ist nur der Konferenzraum im Gebäude E3.
  relevant: false
- id: t26-u20
  map: utm
  category: closure
  language: en
  send_time: 2026-12-27 09:00
  subject: "1B-206 closed Mon-Tue (equipment move)"
  text: |
    Hi everyone, Fujing's lab 1B-206 on the 2nd floor will be closed on Monday 28
    and Tuesday 29 December while we move the equipment to the new racks.
    Her office downstairs (1B-106) is unaffected.
  relevant: true
  hard: [E1b-F2-04]
  soft: []
  window: [2026-12-28 00:00, 2026-12-29 23:59]
- id: t26-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-12-21 08:30
  subject: "Server room 1B-190 - restricted Tuesday"
  text: |
    IT notice: the UPS batteries in the server room 1B-190 (ground floor, B sector)
    will be replaced on Tuesday 22 Dec, 08:00-18:00. The room is closed to everyone
    except IT staff during that time.
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-12-22 08:00, 2026-12-22 18:00]
- id: t26-d02
  map: demo
  category: maintenance
  language: de
  send_time: 2026-12-21 09:45
  subject: "Heizungswartung 2A-202 und 2A-204"
  text: |
    Sehr geehrte Damen und Herren,

    am Mittwoch, den 23.12., werden von 9:00 bis 11:30 Uhr die Heizkörper in den
    Büros 2A-202 (Hr. Haddad) und 2A-204 (Fr. Dubois) gewartet. Die beiden Büros
    sind in diesem Zeitraum nicht zugänglich.

    Mit freundlichen Grüßen
    Facility Management
  relevant: true
  hard: [SBa-F2-02, SBa-F2-04]
  soft: []
  window: [2026-12-23 09:00, 2026-12-23 11:30]
- id: t26-d03
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-12-21 15:00
  subject: "一楼C区走廊及厨房清洁"
  text: |
    本周四（12/24）下午 2 点到 4 点，对一楼C区走廊和厨房（1C-108）进行地面深度清洗。
    厨房暂停使用；走廊可以通行但地面湿滑，请小心慢行。
  relevant: true
  hard: [SBc-F1-08]
  soft: [SBc-F1-COR]
  window: [2026-12-24 14:00, 2026-12-24 16:00]
- id: t26-d04
  map: demo
  category: crowd
  language: en
  send_time: 2026-12-21 17:30
  subject: "PhD defence Wed 23 Dec, 2B-203"
  text: |
    You are warmly invited to the PhD defence of Mr. Li Wei in meeting room 2B-203
    on Wednesday 23 Dec, 14:00-16:30. Please do not enter the room during the
    defence. Guests will gather in the 2F B sector corridor from 13:30 and until
    the end, so it will be crowded there.
  relevant: true
  hard: [SBb-F2-03]
  soft: [SBb-F2-COR]
  window: [2026-12-23 13:30, 2026-12-23 16:30]
- id: t26-d05
  map: demo
  category: network
  language: mixed
  send_time: 2026-12-22 08:00
  subject: "Network upgrade 网络升级 2F C区"
  text: |
    【网络升级 Network upgrade】
    时间 Time：12/24 (Thu) 10:00-15:00
    范围 Scope：networking lab 2C-202 + 二楼C区走廊 AP (2F C sector corridor)
    期间 Wi-Fi 不稳定 unstable Wi-Fi，有线网正常。
  relevant: true
  hard: []
  soft: [SBc-F2-02, SBc-F2-COR]
  window: [2026-12-24 10:00, 2026-12-24 15:00]
- id: t26-d06
  map: demo
  category: vertical
  language: de
  send_time: 2026-12-22 10:10
  subject: "Aufzug 2 defekt"
  text: |
    Hallo, Aufzug 2 (SB-E2) ist seit heute früh defekt und bleibt voraussichtlich
    bis Freitag 12 Uhr außer Betrieb. Aufzug 1 fährt normal. Techniker ist bestellt.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2026-12-22 10:10, 2026-12-25 12:00]
- id: t26-d07
  map: demo
  category: end
  language: zh
  send_time: 2026-12-24 16:00
  subject: "2号电梯已修复"
  text: |
    2号电梯（SB-E2）已经修好，今天下午起恢复运行，比预计提前。
  relevant: true
  hard: []
  soft: []
  before: [t26-d06]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t26-d08
  map: demo
  category: weather
  language: en
  send_time: 2026-12-22 16:00
  subject: "Snow expected Wednesday night"
  text: |
    Heavy snow is expected on Wednesday night. From Wednesday 22:00 until Thursday
    10:00 robots must not go outside; the grounds crew will clear the paths from
    06:00 on Thursday. Deliveries will be collected at the main hall meanwhile.
  relevant: true
  hard: [outside]
  soft: []
  window: [2026-12-23 22:00, 2026-12-24 10:00]
- id: t26-d09
  map: demo
  category: security
  language: zh
  send_time: 2026-12-22 19:00
  subject: "外宾参观 人机交互实验室"
  text: |
    各位老师：12月23日（周三）上午9:00-12:00有外宾参观二楼人机交互实验室（2C-206），涉及保密设备，
    非邀请人员及机器人不得进入该实验室。同层其他办公室不受影响。
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-12-23 09:00, 2026-12-23 12:00]
- id: t26-d10
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-12-23 08:00
  subject: "Bakery order for Christmas"
  text: |
    Hi all, Mei Chen (office 1B-102) is collecting ordres for Christmas stollen
    and cookies from the campus bakery. Put your name on the list on her door by
    Wednesday 17:00. Pickup on Thursday in the kitchen.
  relevant: false
- id: t26-d11
  map: demo
  category: foreign
  language: de
  send_time: 2026-12-23 09:30
  subject: "Gebäude SA: Treppenhaus C gesperrt"
  text: |
    Info aus dem Nachbargebäude SA: Dort ist das Treppenhaus C vom 23.12. bis 27.12.
    wegen Malerarbeiten gesperrt. Unser Gebäude (SB) ist nicht betroffen.
  relevant: false
- id: t26-d12
  map: demo
  category: negative
  language: en
  send_time: 2026-12-23 11:00
  subject: "Fire alarm test Thursday - no evacuation"
  text: |
    Reminder: the fire alarm system test on Thursday 24 Dec, 10:00-10:15, covers
    the 2nd floor (B and C sector) only. The A sector on the ground floor is not
    included this time. This is a sound test only: nobody has to leave their
    rooms, and all rooms and corridors stay open.
  relevant: false
- id: t26-d13
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-12-23 14:00
  subject: "1A-103 换地毯 new carpet"
  text: |
    Dear all / 各位：
    1A-103 meeting room 将更换地毯 (new carpet)。时间：Sat 26 Dec – Mon 28 Dec 18:00。
    期间会议室关闭 closed, meetings please move to 2A-203 楼上会议室。
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-12-26 00:00, 2026-12-28 18:00]
- id: t26-d14
  map: demo
  category: time
  language: zh
  send_time: 2026-12-24 09:00
  subject: "回复：1A-103 换地毯 —— 推迟一天"
  text: |
    各位，地毯供应商延误，1A-103 换地毯推迟一天：改为 12月27日（周日）至 12月29日（周二）18:00。
    周六会议室还可以用。

    > 1A-103 meeting room 将更换地毯 (new carpet)。时间：Sat 26 Dec – Mon 28 Dec 18:00。
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-12-27 00:00, 2026-12-29 18:00]
  before: [t26-d13]
- id: t26-d15
  map: demo
  category: service
  language: en
  send_time: 2026-12-24 10:30
  subject: "Chair delivery to 2C-208 - corridor blocked Friday 9-10"
  text: |
    40 new chairs will be delivered to the storage room 2C-208 on Friday 25 Dec.
    Between 09:00 and 10:00 the pallets will block the C sector corridor on the
    2nd floor; it cannot be passed during that hour.
  relevant: true
  hard: [SBc-F2-COR]
  soft: []
  window: [2026-12-25 09:00, 2026-12-25 10:00]
- id: t26-d16
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-12-24 12:00
  subject: "失物招领：校园卡"
  text: |
    在一楼大厅（1B-100）捡到一张校园卡，持卡人 Jonas Weber，请到 1B-104 办公室领取。
  relevant: false
- id: t26-d17
  map: demo
  category: closure
  language: de
  send_time: 2026-12-24 14:00
  subject: "Labor für eingebettete Systeme geschlossen"
  text: |
    Liebe Studierende,
    wegen der Jahresinventur bleibt das Labor für eingebettete Systeme (2B-207)
    ab Montag, 28.12., bis auf Weiteres geschlossen. Wir informieren euch, sobald
    es wieder öffnet.
  relevant: true
  hard: [SBb-F2-07]
  soft: []
  window: [2026-12-28 00:00, open]
- id: t26-d18
  map: demo
  category: crowd
  language: zh
  send_time: 2026-12-25 08:30
  subject: "圣诞茶话会 一楼大厅"
  text: |
    🎄今天下午 15:00-17:00 在一楼大厅（main hall）举行圣诞茶话会，欢迎大家来吃点心！
    届时大厅人会很多，机器人请绕行。
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-12-25 15:00, 2026-12-25 17:00]
- id: t26-d19
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-12-25 09:00
  subject: "SB-Newsletter Dezember"
  text: |
    SB-NEWSLETTER 12/2026
    • Frohe Weihnachten an alle!
    • Die Sprechstunde von Dr. Lena Hoffmann findet ab Januar in 2B-206 statt (statt 1A-101).
    • Neue Drucker stehen im Lager 2C-208 bereit und werden im Januar verteilt.
    • Das Robotik-Labor (1C-102) sucht studentische Hilfskräfte.
  relevant: false
- id: t26-d20
  map: demo
  category: end
  language: en
  send_time: 2026-12-24 15:00
  subject: "Kitchen open again - corridor still wet"
  text: |
    Update: the cleaning of the kitchen 1C-108 finished earlier than planned, so the
    kitchen is open again. The C sector corridor on the ground floor stays wet
    until 16:00, please be careful.
  relevant: true
  hard: []
  soft: [SBc-F1-COR]
  window: [2026-12-24 15:00, 2026-12-24 16:00]
  before: [t26-d03]
  lifted: [SBc-F1-08]
- id: t26-d21
  map: demo
  category: foreign
  language: en
  send_time: 2026-12-25 11:00
  subject: "Main library closed 25-27 Dec"
  text: |
    The main library will be closed from 25 to 27 December for the Christmas break.
    Book returns can be placed in the drop box at the library entrance.
  relevant: false
- id: t26-d22
  map: demo
  category: negative
  language: zh
  send_time: 2026-12-26 09:00
  subject: "澄清：2A-205 卫生间正常使用"
  text: |
    澄清一下：群里转发的"2楼A区卫生间停用"说的是隔壁 SA 楼的，本楼 2A-205 卫生间一切正常，可以使用。
  relevant: false
- id: t26-d23
  map: demo
  category: maintenance
  language: mixed
  send_time: 2026-12-26 10:00
  subject: "Washroom 1A-105 水管维修 Monday"
  text: |
    Plumbing repair 水管维修 in washroom 1A-105, Mon 28 Dec 8:00-12:00, 暂停使用 closed.
    请用 1C-104 or 楼上的 2A-205.
  relevant: true
  hard: [SBa-F1-05]
  soft: []
  window: [2026-12-28 08:00, 2026-12-28 12:00]
- id: t26-d24
  map: demo
  category: network
  language: en
  send_time: 2026-12-26 13:00
  subject: "[IT] Wi-Fi firmware update - whole 2nd floor"
  text: |
    Planned maintenance: the Wi-Fi controllers for the entire 2nd floor will get a
    firmware update from Sunday 27 Dec 22:00 to Monday 28 Dec 06:00. Wireless
    connectivity on the 2nd floor will drop repeatedly during this window.
    The ground floor is not affected.
  relevant: true
  hard: []
  soft: [SB-F2]
  window: [2026-12-27 22:00, 2026-12-28 06:00]
- id: t26-d25
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-12-27 08:00
  subject: "Erinnerung: Seminar im Robotik-Labor"
  text: |
    Kurze Erinnerung: Morgen (Montag) um 10 Uhr stellt Tomás Herrera im
    Robotik-Labor 1C-102 seine Ergebnisse vor. Alle sind herzlich eingeladen,
    Kaffee gibt's auch.
  relevant: false
- id: t26-c01
  map: cad
  category: crowd
  language: zh
  send_time: 2026-12-21 09:00
  subject: "学院年终大会 报告厅"
  text: |
    全院师生：
    学院年终总结大会定于 12月23日（周三）14:00-17:00 在 E1a-F1-01 报告厅举行，13:30 开始入场。
    报告厅 363 座预计坐满，会前会后报告厅内及门口会非常拥挤。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）"]
  window: [2026-12-23 13:30, 2026-12-23 17:00]
- id: t26-c02
  map: cad
  category: closure
  language: en
  send_time: 2026-12-21 10:00
  subject: "Wet lab E1d-F1-13 closed Tue-Wed"
  text: |
    After a small chemical spill, the wet test lab E1d-F1-13 will be closed on
    Tuesday 22 and Wednesday 23 December for decontamination. Do not enter.
    The neighbouring wet lab E1d-F1-14 stays open.
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-12-22 00:00, 2026-12-23 23:59]
- id: t26-c03
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-12-21 11:30
  subject: "空调机房检修"
  text: |
    D区 E1d-F1-02 空调机房明天（周二）上午 9:00-12:00 设备检修，机房内有高压作业，闲人免进。
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-12-22 09:00, 2026-12-22 12:00]
- id: t26-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-12-21 14:00
  subject: "E2 微型教室 smart board installation"
  text: |
    E2一楼微型教室 E2-F1-08 和 E2-F1-09 安装新 smart boards，施工时间 12/22 (Tue) – 12/24 (Thu)，
    施工期间请勿进入 no entry during works. 其他微型教室正常上课。
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室"]
  soft: []
  window: [2026-12-22 00:00, 2026-12-24 23:59]
- id: t26-c05
  map: cad
  category: network
  language: de
  send_time: 2026-12-21 16:00
  subject: "WLAN-Arbeiten im Besprechungsraum D-Bereich"
  text: |
    Hallo zusammen,
    am Donnerstag, 24.12., von 13 bis 15 Uhr wird im Besprechungsraum (会议室) im
    D-Bereich ein neuer WLAN-Access-Point montiert. In dieser Zeit bitte möglichst
    keine Termine dort, das WLAN fällt aus.
  relevant: true
  hard: []
  soft: ["会议室"]
  window: [2026-12-24 13:00, 2026-12-24 15:00]
- id: t26-c06
  map: cad
  category: vertical
  language: zh
  send_time: 2026-12-22 08:00
  subject: "E2门厅电梯厅围挡施工"
  text: |
    【通知】今天（12/22）8:30-17:00 E2 门厅电梯厅围挡施工，客梯停用，门厅区域禁止通行。
    进出请走 E1 大厅。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-12-22 08:30, 2026-12-22 17:00]
- id: t26-c07
  map: cad
  category: cleaning
  language: en
  send_time: 2026-12-22 09:00
  subject: "Deep cleaning: shower and accessible toilet, Wed"
  text: |
    The cleaning team will deep-clean the shower room (淋浴) and the accessible
    toilet / cleaning room (残卫 清洁间) in the B sector on Wednesday 23 Dec,
    10:00-12:00. Both will be closed during cleaning.
  relevant: true
  hard: ["淋浴", "残卫 清洁间"]
  soft: []
  window: [2026-12-23 10:00, 2026-12-23 12:00]
- id: t26-c08
  map: cad
  category: security
  language: mixed
  send_time: 2026-12-22 11:00
  subject: "保卫处 security audit 理论与计算研究室"
  text: |
    保卫处通知 Security notice：周四 (12/24) 20:00-23:00 对 E1b-F1-07 和 E1b-F1-08 理论与计算研究室的服务器
    进行安全检查 security audit，期间禁止入内 no entry.
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-12-24 20:00, 2026-12-24 23:00]
- id: t26-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-12-22 12:30
  subject: "Python 助教答疑"
  text: |
    同学们，本周五中午 12:00-13:30 在 E1c-F1-05 教学实验室有 Python 助教答疑，有问题的同学带电脑来。
  relevant: false
- id: t26-c10
  map: cad
  category: foreign
  language: en
  send_time: 2026-12-22 15:00
  subject: "SLST wet lab 12 closed"
  text: |
    From the SLST facility team: wet lab 12 on the first floor of the SLST building
    is closed until 30 Dec because of a fume hood failure. SIST labs are not affected.
  relevant: false
- id: t26-c11
  map: cad
  category: negative
  language: zh
  send_time: 2026-12-23 08:00
  subject: "停水范围说明"
  text: |
    说明：昨天通知的 12/24 停水只涉及 E2 二楼，一楼的微型教室、卫生间、开水间都不受影响，正常使用。
  relevant: false
- id: t26-c12
  map: cad
  category: weather
  language: de
  send_time: 2026-12-23 10:00
  subject: "Sturmwarnung - Balkon gesperrt"
  text: |
    Wegen der Sturmwarnung ist der Balkon (阳台) im B-Bereich ab sofort bis
    Freitag, 25.12., 12:00 Uhr gesperrt. Bitte die Balkontür geschlossen halten.
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-12-23 10:00, 2026-12-25 12:00]
- id: t26-c13
  map: cad
  category: time
  language: en
  send_time: 2026-12-23 12:00
  subject: "RE: Wet lab E1d-F1-13 closed Tue-Wed"
  text: |
    Update: decontamination takes one more day. E1d-F1-13 remains closed until
    Thursday 24 Dec, 18:00.

    > After a small chemical spill, the wet test lab E1d-F1-13 will be closed on
    > Tuesday 22 and Wednesday 23 December for decontamination.
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-12-23 12:00, 2026-12-24 18:00]
  before: [t26-c02]
- id: t26-c14
  map: cad
  category: end
  language: zh
  send_time: 2026-12-23 16:00
  subject: "E2-F1-08 已完工开放"
  text: |
    E2-F1-08 微型教室的白板已装好，现在开放使用。E2-F1-09 还在施工，到明天（周四）18:00 前仍禁止进入。
  relevant: true
  hard: ["E2-F1-09 微型教室"]
  soft: []
  window: [2026-12-23 16:00, 2026-12-24 18:00]
  before: [t26-c04]
  lifted: ["E2-F1-08 微型教室"]
- id: t26-c15
  map: cad
  category: service
  language: mixed
  send_time: 2026-12-23 17:00
  subject: "实验家具配送 E1d-F1-04 Friday"
  text: |
    Lab furniture delivery 实验家具配送 to E1d-F1-04 测试实验研究室（干）：Fri 12/25 9:00-11:00。
    搬运期间房间不能进入，门口会堆纸箱。E1d-F1-03 不受影响。
  relevant: true
  hard: ["E1d-F1-04 测试实验研究室（干）"]
  soft: []
  window: [2026-12-25 09:00, 2026-12-25 11:00]
- id: t26-c16
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-12-24 09:00
  subject: "Merry Christmas - cookies!"
  text: |
    Merry Christmas everyone! There is a box of cookies on the table next to the
    D sector meeting room (会议室). Help yourselves :)
  relevant: false
- id: t26-c17
  map: cad
  category: crowd
  language: de
  send_time: 2026-12-24 10:00
  subject: "Klausur in den Mikroklassenräumen E2-F1-13/14/16"
  text: |
    Am Samstag, 26.12., findet von 9 bis 11 Uhr eine Klausur in den
    Mikroklassenräumen E2-F1-13, E2-F1-14 und E2-F1-16 statt. Während der Prüfung
    bitte die Räume nicht betreten und im Flur leise sein.
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室"]
  soft: []
  window: [2026-12-26 09:00, 2026-12-26 11:00]
- id: t26-c18
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-12-24 14:00
  subject: "请假说明"
  text: |
    各位同学：我下周（12/28-1/1）休假，办公室 E1d-F1-08 无人，有事请发邮件。——王老师
  relevant: false
- id: t26-c19
  map: cad
  category: foreign
  language: zh
  send_time: 2026-12-25 09:00
  subject: "岳阳路校区报告厅维修"
  text: |
    【岳阳路校区】学术报告厅 12月26日至28日 维修，期间活动改到二号楼会议室。本通知仅适用于岳阳路校区。
  relevant: false
- id: t26-c20
  map: cad
  category: negative
  language: en
  send_time: 2026-12-23 18:00
  subject: "RE: WLAN-Arbeiten im Besprechungsraum D-Bereich - cancelled"
  text: |
    Quick note in English for everyone: the Wi-Fi work in the D sector meeting room
    (会议室) on Thursday is cancelled, the access point hasn't arrived. The room can
    be used normally.

    > am Donnerstag, 24.12., von 13 bis 15 Uhr wird im Besprechungsraum (会议室) im
    > D-Bereich ein neuer WLAN-Access-Point montiert.
  relevant: true
  hard: []
  soft: []
  before: [t26-c05]
  lifted: ["会议室"]
- id: t26-c21
  map: cad
  category: maintenance
  language: en
  send_time: 2026-12-25 11:00
  subject: "Lighting repair E1c-F1-01 and E1c-F1-03 (Monday)"
  text: |
    Electricians will repair the ceiling lighting in teaching lab E1c-F1-01 and
    room E1c-F1-03 on Monday 28 Dec, 08:00-12:00. Please keep out of both rooms
    during the repair. E1c-F1-04 is not affected.
  relevant: true
  hard: ["E1c-F1-01 教学实验室", "E1c-F1-03"]
  soft: []
  window: [2026-12-28 08:00, 2026-12-28 12:00]
- id: t26-c22
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-12-25 15:00
  subject: "失物招领 Lost & Found AirPods"
  text: |
    Lost & Found 失物招领：年终大会后在报告厅 E1a-F1-01 捡到一副 AirPods，已交到 E1d-F1-10 办公室，
    失主请来认领 please come pick them up.
  relevant: false
- id: t26-c23
  map: cad
  category: closure
  language: zh
  send_time: 2026-12-26 09:00
  subject: "E1d-F1-05、E1d-F1-06 实验室关闭"
  text: |
    因设备搬迁，D区 E1d-F1-05、E1d-F1-06 测试实验研究室（干）自 12月28日（周一）起关闭，开放时间另行通知。
    E1d-F1-03、E1d-F1-04 正常开放。
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2026-12-28 00:00, open]
- id: t26-c24
  map: cad
  category: network
  language: zh
  send_time: 2026-12-26 11:00
  subject: "教学实验室网络割接"
  text: |
    信息中心通知：12月27日（周日）全天对C区教学实验室 E1c-F1-05、E1c-F1-06、E1c-F1-08 进行网络割接，
    期间网络时断时续。
  relevant: true
  hard: []
  soft: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室", "E1c-F1-08 教学实验室"]
  window: [2026-12-27 00:00, 2026-12-27 23:59]
- id: t26-c25
  map: cad
  category: negative
  language: de
  send_time: 2026-12-27 09:00
  subject: "Klarstellung: Hörsaal E1a-F1-01 NICHT gesperrt"
  text: |
    Klarstellung: Der Hörsaal (报告厅 E1a-F1-01) ist am Montag NICHT gesperrt.
    Die Sperrung in der Rundmail von gestern betrifft nur den Hörsaal im Gebäude E3.
  relevant: false
