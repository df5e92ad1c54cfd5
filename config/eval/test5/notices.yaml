# Blind test5 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:

# ---------------------------------------------------------------- paper
- id: t5-p01
  map: paper
  category: closure
  language: en
  send_time: 2025-09-15 09:10
  subject: "Closure of VIP Conference Room 1B-109 on Tuesday"
  text: |
    Dear colleagues,

    due to the visit of a university delegation, the VIP conference room 1B-109
    (ground floor, B sector) will be closed on Tuesday, 16 September, from 08:00
    to 18:00. Only protocol staff may enter during this time.

    Catering and parcels for the delegation should be left at the front desk in
    the main lobby, not in front of the room.

    Thank you for your understanding.
    SIST General Office
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2025-09-16 08:00, 2025-09-16 18:00]

- id: t5-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2025-09-15 10:30
  subject: "关于D区二楼部分房间墙面翻新的通知"
  text: |
    各位老师、同学：

    为改善办公环境，学院将对D区二楼双号房间（1D-202至1D-208）进行墙面翻新及地面更换，
    施工时间为9月17日（周三）至9月26日（周五）。施工期间上述房间禁止入内，室内物品请于
    9月16日前自行整理打包。

    D区二楼走廊保持通行，地面铺有保护膜，请注意脚下。
    如有疑问请联系院办王老师（分机8123）。

    学院综合办公室
    2025年9月15日
  relevant: true
  hard: [E1d-F2-03, E1d-F2-04, E1d-F2-05, E1d-F2-06]
  soft: []
  window: [2025-09-17 00:00, 2025-09-26 23:59]

- id: t5-p03
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-09-16 08:15
  subject: "【社团招新】Club Fair this Thursday!"
  text: |
    Hi all 👋 本周四（9/18）中午12:00-14:00 学生会社团招新 will take place in the
    一楼大厅 (E1 main lobby)，大概有二十多个摊位，人会非常多。
    去C区/D区的老师同学请尽量绕开大厅，走B区一楼走廊过去。Thanks for your cooperation~
    —— SIST Student Union
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2025-09-18 12:00, 2025-09-18 14:00]

- id: t5-p04
  map: paper
  category: vertical
  language: zh
  send_time: 2025-09-15 14:00
  subject: "E2电梯年检停运通知"
  text: |
    各位：
    根据特种设备年检安排，D区的两部E2客梯（P3号、P4号梯）将于9月16日（周二）晚20:00
    至9月17日（周三）早6:00停止运行。
    停运期间上下楼请使用E1大厅的电梯。给大家带来的不便敬请谅解。
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2025-09-16 20:00, 2025-09-17 06:00]

- id: t5-p05
  map: paper
  category: end
  language: zh
  send_time: 2025-09-17 06:40
  subject: "E2电梯年检情况更新"
  text: |
    更新：E2的P3号梯已通过年检，现已恢复运行。
    P4号梯检测中发现曳引钢丝绳磨损超标，需要更换，继续停用，预计本周五（9/19）18:00前修复。
    请大家暂时使用P3号梯或E1大厅电梯。
  relevant: true
  before: [t5-p04]
  hard: [E2-P4]
  soft: []
  window: [2025-09-17 06:40, 2025-09-19 18:00]
  lifted: [E2-P3]

- id: t5-p06
  map: paper
  category: network
  language: en
  send_time: 2025-09-16 11:00
  subject: "Wi-Fi access point replacement in B-sector classrooms"
  text: |
    Dear users,

    IT Services will replace the wireless access points in the classrooms
    1B-101 to 1B-107 (ground floor, B sector) on Wednesday, 17 September,
    between 13:00 and 17:00. Wireless coverage in these classrooms will be
    unavailable or unstable during the work. The offices in the same number
    range and the B-sector corridor keep their normal Wi-Fi.

    Wired network ports are not affected.

    IT Services Helpdesk
  relevant: true
  hard: []
  soft: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2025-09-17 13:00, 2025-09-17 17:00]

- id: t5-p07
  map: paper
  category: cleaning
  language: zh
  send_time: 2025-09-15 16:00
  subject: "今晚大厅及C区走廊打蜡"
  text: |
    【保洁通知】今晚（9月15日）22:00至明早7:00，对E1一楼大厅及C区一楼主走廊进行地面打蜡养护，
    地面未干前禁止通行（含推车、送货机器人）。需要加班的老师请从D区一楼侧门进出。
  relevant: true
  hard: [E1-F1-COR-01, E1c-F1-COR-01]
  soft: []
  window: [2025-09-15 22:00, 2025-09-16 07:00]

- id: t5-p08
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-09-16 10:00
  subject: "SIST Seminar: Continual SLAM for Long-Term Autonomy"
  text: |
    Speaker: Dr. Hannah Kowalski (ETH Zurich)
    Time: Thursday, 18 September, 15:00-16:30
    Venue: Meeting room 1D-101
    Host: Prof. Sören Schwertfeger

    Abstract: Robots that operate for months in the same building must keep
    their maps consistent while the world changes around them...

    All are welcome. Coffee and snacks will be served after the talk.
  relevant: false

- id: t5-p09
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-09-15 11:30
  subject: "第二食堂本周特色菜单"
  text: |
    本周二食堂特色菜：
    周一 红烧狮子头 / 清炒时蔬
    周二 黑椒牛柳 / 番茄炒蛋
    周三 酸菜鱼（限量200份）
    周四 咖喱鸡饭
    周五 自选麻辣烫
    清真窗口照常营业，晚餐供应至19:30。欢迎品尝！
  relevant: false

- id: t5-p10
  map: paper
  category: crowd
  language: de
  send_time: 2025-09-16 09:00
  subject: "Besuch der Delegation aus München im Mars Lab"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Mittwoch, den 17.09., besucht unsere Delegation aus München von 10:00 bis
    12:00 Uhr das Mars Lab (Raum 1D-105, Erdgeschoss, D-Sektor). Während des
    Besuchs bitten wir darum, das Labor nicht zu betreten. Den Flur vor dem Labor
    bitte nach Möglichkeit freihalten – dort finden kurze Vorführungen statt.

    Mit freundlichen Grüßen
    Katrin Mueller (im Auftrag von Prof. Schwertfeger)
  relevant: true
  hard: [E1d-F1-13]
  soft: [E1d-F1-COR-01]
  window: [2025-09-17 10:00, 2025-09-17 12:00]

- id: t5-p11
  map: paper
  category: security
  language: zh
  send_time: 2025-09-17 17:40
  subject: "安保通知：Kneip老师课题组房间临时封闭"
  text: |
    各位老师同学：
    因Kneip老师课题组实验室近日发生设备丢失事件，保卫处已对该课题组在一楼和二楼的两间实验室
    门禁进行锁闭。即日起除保卫处及课题组授权人员外，任何人员和设备不得进入，直至调查结束另行通知。
    如有线索请联系保卫处。
  relevant: true
  hard: [E1b-F1-07, E1b-F2-07]
  soft: []
  window: [2025-09-17 17:40, open]

- id: t5-p12
  map: paper
  category: weather
  language: zh
  send_time: 2025-09-18 07:30
  subject: "关于防御台风的紧急通知"
  text: |
    受今年第18号台风影响，预计9月19日（周五）傍晚至20日（周六）上午本市将出现大风和强降雨。
    1. 9月19日18:00起至9月20日12:00，学院所有通往室外的出入口关闭，禁止在室外活动及通行；
    2. 楼内通行正常，请大家离开前关好门窗；
    3. 有户外实验的课题组请提前收回设备。
    学院安全工作小组
  relevant: true
  hard: [outside]
  soft: []
  window: [2025-09-19 18:00, 2025-09-20 12:00]

- id: t5-p13
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-09-15 09:00
  subject: "Action required: your SIST account password expires soon"
  text: |
    Dear user,
    your SIST unified account password will expire in 7 days. Please reset it at
    the identity portal before 22 September. Passwords must contain at least 12
    characters. IT staff will never ask for your password by email.
    IT Services
  relevant: false

- id: t5-p14
  map: paper
  category: negative
  language: en
  send_time: 2025-09-18 10:00
  subject: "Power maintenance in the SLST building - no impact on SIST"
  text: |
    Dear all,
    the campus power office will carry out maintenance on the transformer of the
    SLST building on Saturday 20 September, 08:00-14:00. The SIST building (E1),
    including all corridors, labs and elevators, is NOT affected and will operate
    normally.
    Facilities Management
  relevant: false

- id: t5-p15
  map: paper
  category: foreign
  language: zh
  send_time: 2025-09-17 12:00
  subject: "图书馆三楼自习区闭馆通知"
  text: |
    因书架调整，图书馆三楼自习区9月20日（周六）闭馆一天，二楼、四楼阅览室正常开放。
    请读者提前取走存放在三楼储物柜的物品。
    图书馆
  relevant: false

- id: t5-p16
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-09-18 13:00
  subject: "C区一楼走廊空调管道检修"
  text: |
    通知：9月19日（周五）9:00-16:00，维修公司将对C区一楼主走廊吊顶内的空调管道进行检修。
    施工范围为走廊南段（1A-108门口至走廊南端），将搭设脚手架，该段禁止通行；
    走廊北段（靠近1A-101、3号楼梯一侧）可以正常通行。请各位注意安全。
  relevant: true
  hard: [E1c-F1-COR-01]
  soft: []
  window: [2025-09-19 09:00, 2025-09-19 16:00]

- id: t5-p17
  map: paper
  category: closure
  language: en
  send_time: 2025-09-19 09:00
  subject: "Lecture hall 1C-101 reserved as exam venue on Saturday"
  text: |
    Hello everyone,
    on Saturday 20 September, 08:00-17:00, lecture hall 1C-101 will serve as the
    venue of the PhD qualifying exam. The hall is strictly closed to everyone
    except candidates and invigilators; no equipment, carts or robots may enter.
    The lobby in front of the hall stays open, but please keep the noise down.
    Graduate Office
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2025-09-20 08:00, 2025-09-20 17:00]

- id: t5-p18
  map: paper
  category: renovation
  language: en
  send_time: 2025-09-15 08:00
  subject: "SIST Weekly Newsletter - Week 38"
  text: |
    Hello SIST,
    here is what's happening this week:

    1. Welcome! 42 new PhD students join us this semester. Orientation is on
       Tuesday 16 Sep, 14:00, in lecture hall 1C-101.
    2. Canteen: the second canteen opens a new noodle counter from Wednesday.
    3. Facilities: the second-floor B-sector main corridor will be repainted from
       Thursday 18 Sep 18:00 until Friday 19 Sep 08:00. The corridor is closed
       overnight; the classrooms along it can still be reached from the 2F lobby.
    4. Talks: Wed 17 Sep 16:00, "Foundation models for robot navigation",
       meeting room 1D-201.
    5. Lost & found: items left in classrooms are kept at the front desk of the
       1F lobby - please collect them by Friday.

    Have a good week!
  relevant: true
  hard: [E1b-F2-COR-01]
  soft: []
  window: [2025-09-18 18:00, 2025-09-19 08:00]

- id: t5-p19
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-09-17 15:00
  subject: "签约仪式 - 2F lobby closed Thursday afternoon"
  text: |
    各位：明天（9月18日）下午14:00-16:30 学院与合作企业在二楼大厅举行签约仪式。
    仪式期间二楼大厅拉警戒线，禁止通行 (no entry, including delivery robots)。
    需要往返D区二楼的请经一楼再乘D区E2电梯上楼。谢谢配合！
    院办
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2025-09-18 14:00, 2025-09-18 16:30]

- id: t5-p20
  map: paper
  category: end
  language: en
  send_time: 2025-09-19 16:00
  subject: "Update: Kneip group rooms accessible again"
  text: |
    Dear colleagues,
    the Security Office has completed its investigation. Access control for
    Prof. Tom Kneip's two lab rooms (1st and 2nd floor) is back to normal as of
    now. Thank you for your patience.
  relevant: true
  before: [t5-p11]
  hard: []
  soft: []
  lifted: [E1b-F1-07, E1b-F2-07]

- id: t5-p21
  map: paper
  category: time
  language: zh
  send_time: 2025-09-16 12:00
  subject: "【更新】D区二楼翻新工期延长"
  text: |
    接供应商通知，墙面材料到货延迟。D区二楼双号房间翻新工程开工时间不变（9月17日），
    完工时间延后至10月10日。期间相关房间仍禁止入内，请大家相互转告。
  relevant: true
  before: [t5-p02]
  hard: [E1d-F2-03, E1d-F2-04, E1d-F2-05, E1d-F2-06]
  soft: []
  window: [2025-09-17 00:00, 2025-10-10 23:59]

- id: t5-p22
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-09-16 14:30
  subject: "9月工资条已发放"
  text: |
    各位教职工：9月份工资条已上传至人事系统，请登录查看。如对个税扣除有疑问，
    请于9月25日前联系人事处薪酬科（行政楼305）。
  relevant: false

- id: t5-p23
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-09-17 09:20
  subject: "P3地下车库划线 Parking re-marking"
  text: |
    本周六（9/20）8:00-17:00 P3地下车库B2层重新划线，请勿停放车辆 — please park on
    B1 or in the surface lot instead. 给大家带来不便，敬请谅解。
    Campus Parking Office
  relevant: false

- id: t5-p24
  map: paper
  category: service
  language: en
  send_time: 2025-09-17 09:00
  subject: "Showers in B sector out of order"
  text: |
    A water pipe burst overnight in the B-sector shower rooms. The floor is
    flooded, and the shower rooms on the 1st and 2nd floor are taped off until
    the plumber has finished the repair. The washrooms next to them are not
    affected.
    Building Services
  relevant: true
  hard: [E1b-F1-SHOWER, E1b-F2-SHOWER]
  soft: []
  window: [2025-09-17 09:00, open]

- id: t5-p25
  map: paper
  category: network
  language: mixed
  send_time: 2025-09-19 14:00
  subject: "周六Wi-Fi调试 - Mars Lab & 1D-107"
  text: |
    Hi all，本周六（9/20）09:00-12:00 网络中心会在一楼的 Mars Lab（1D-105）和隔壁 1D-107
    更换 AP 并调试交换机，期间 Wi-Fi 会断断续续 (intermittent)，有线网络也可能短暂中断。
    楼上的 Mars Lab（1D-205）不受影响。
  relevant: true
  hard: []
  soft: [E1d-F1-13, E1d-F1-14]
  window: [2025-09-20 09:00, 2025-09-20 12:00]

- id: t5-p26
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-09-16 18:00
  subject: "Group meeting moved"
  text: |
    Hi team, this week's group meeting moves from Thursday to Friday 10:00,
    same place (Sören's office, 1D-203.A). Please send me your slides by
    Thursday evening. - Fujing
  relevant: false

- id: t5-p27
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-09-18 18:00
  subject: "消防设施年度检测通知"
  text: |
    9月20日（周六）8:30-12:00，消防检测单位将对C区一楼单号房间（1A-101至1A-111）进行烟感、
    喷淋检测，检测期间房间内禁止人员及设备进入。C区走廊、一楼大厅及电梯不受影响，正常使用。
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05, E1c-F1-06]
  soft: []
  window: [2025-09-20 08:30, 2025-09-20 12:00]

- id: t5-p28
  map: paper
  category: security
  language: zh
  send_time: 2025-09-16 16:00
  subject: "E1楼消防疏散演练通知"
  text: |
    定于9月19日（周五）15:00-15:30在E1楼举行消防疏散演练。警报响起后，请全体人员沿疏散指示
    从最近的安全出口撤离至楼前广场集合。演练期间全部电梯停止运行，请勿乘坐。
    保卫处
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-09-19 15:00, 2025-09-19 15:30]

- id: t5-p29
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-09-17 10:00
  subject: "D区一楼周日停电检修"
  text: |
    因配电柜改造，9月21日（周日）全天D区一楼停电，D区一楼全部区域（含走廊、实验室、办公室）
    封闭，禁止进入。D区二楼供电正常，可经二楼大厅进入。
    后勤保障部
  relevant: true
  hard: [E1d-F1]
  soft: []
  window: [2025-09-21 00:00, 2025-09-21 23:59]

- id: t5-p30
  map: paper
  category: irrelevant
  language: de
  send_time: 2025-09-17 19:00
  subject: "Programm fuer die Besuchergruppe am Donnerstag"
  text: |
    Liebe Teilnehmende,
    am Donnerstag fahren wir um 8:30 Uhr mit dem Bus zum Bund. Treffpunkt ist die
    Hotel-Lobby. Das Abendessen findet um 19 Uhr im Restaurant "Lao Zheng Xing"
    statt. Bitte denkt an eure Reisepaesse.
    Viele Gruesse, Katrin
  relevant: false

- id: t5-p31
  map: paper
  category: vertical
  language: en
  send_time: 2025-09-15 13:00
  subject: "Stairwell painting, B sector"
  text: |
    The staircase at the west end of the B sector (E1-ST-05) will be repainted
    on Tuesday and Wednesday, 16-17 September. Please use the other staircases
    during these two days. Elevators and corridors are not affected.
  relevant: false

# ---------------------------------------------------------------- utm
- id: t5-u01
  map: utm
  category: closure
  language: en
  send_time: 2025-09-15 08:30
  subject: "1A-106 closed for equipment installation"
  text: |
    Hi everyone,
    the robotics training lab (1A-106) will be closed from today 09:00 until
    Wednesday 17 Sep, 18:00, while the new manipulator cells are installed.
    Crates are stacked inside and in the doorway - please don't enter.
    Training sessions move to 1A-108 for this period.
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2025-09-15 09:00, 2025-09-17 18:00]

- id: t5-u02
  map: utm
  category: vertical
  language: zh
  send_time: 2025-09-15 15:00
  subject: "E1-S1电梯保养"
  text: |
    物业通知：9月16日（周二）9:00-11:30 对E1-S1电梯进行月度保养，期间停用。
    E1-P1、E1-P2及D区E2电梯正常运行。
  relevant: true
  hard: [E1-S1]
  soft: []
  window: [2025-09-16 09:00, 2025-09-16 11:30]

- id: t5-u03
  map: utm
  category: vertical
  language: en
  send_time: 2025-09-18 16:00
  subject: "All elevators shut down on Sunday morning"
  text: |
    Due to the annual test of the building's emergency power system, ALL
    elevators in the SIST building (E1 and E2 groups) will be out of service on
    Sunday 21 September from 07:00 to 13:00. Please plan deliveries accordingly.
    Facilities Management
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-09-21 07:00, 2025-09-21 13:00]

- id: t5-u04
  map: utm
  category: end
  language: mixed
  send_time: 2025-09-21 11:00
  subject: "电梯测试进度 update"
  text: |
    各位早上好，the emergency power test finished early for the E1 group:
    E1-P1 和 E1-P2 已恢复运行。E1-S1 和 D区的 E2-P3 / E2-P4 仍按原计划停到 13:00。
  relevant: true
  before: [t5-u03]
  hard: [E1-S1, E2-P3, E2-P4]
  soft: []
  window: [2025-09-21 11:00, 2025-09-21 13:00]
  lifted: [E1-P1, E1-P2]

- id: t5-u05
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-09-16 17:00
  subject: "D区二楼走廊地毯清洗"
  text: |
    保洁部通知：9月17日（周三）18:00-21:00 清洗D区二楼主走廊地毯，清洗后地面较湿，
    建议大家尽量绕行，如需通过请慢行。
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01]
  window: [2025-09-17 18:00, 2025-09-17 21:00]

- id: t5-u06
  map: utm
  category: network
  language: en
  send_time: 2025-09-17 12:00
  subject: "Wi-Fi interruption: 1F lobby and C-sector corridor"
  text: |
    Network Services will upgrade the wireless controller firmware on Thursday
    18 September, 07:00-09:00. During this window Wi-Fi will drop repeatedly in
    the 1F main lobby and in the C-sector main corridor on the 1st floor. Other
    areas are not affected.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1c-F1-COR-01]
  window: [2025-09-18 07:00, 2025-09-18 09:00]

- id: t5-u07
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-09-15 14:00
  subject: "学术报告：大模型驱动的具身导航"
  text: |
    报告人：李明远 博士（上海人工智能实验室）
    时间：9月18日（周四）14:00-15:30
    地点：D区一楼会议室 1D-101
    欢迎感兴趣的师生参加。
  relevant: false

- id: t5-u08
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-09-16 10:30
  subject: "Lost your key card?"
  text: |
    Replacement key cards can be picked up at the security desk in the E1 main
    lobby, Monday to Friday 09:00-17:00. Please bring your staff or student ID.
    A fee of 20 RMB applies.
  relevant: false

- id: t5-u09
  map: utm
  category: renovation
  language: mixed
  send_time: 2025-09-15 11:00
  subject: "1D-103 suite renovation (from 22 Sep)"
  text: |
    Dear all / 各位老师：
    1D-103 套间（1D-103.A 至 1D-103.E 五个小房间）将于下周一9月22日起装修，工期约两周（至10月5日）。
    During the renovation there is no access to any of the five rooms。
    本周内仍可正常使用，请在周五前把个人物品搬走。
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2025-09-22 00:00, 2025-10-05 23:59]

- id: t5-u10
  map: utm
  category: crowd
  language: zh
  send_time: 2025-09-17 09:00
  subject: "新生见面会通知"
  text: |
    本周五（9月19日）18:30在报告厅1C-101举行2025级研究生新生见面会，预计21:30结束。
    入场和散场时一楼大厅人流密集，活动期间（18:30-21:30）送货车辆和机器人请尽量避开一楼大厅。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2025-09-19 18:30, 2025-09-19 21:30]

- id: t5-u11
  map: utm
  category: weather
  language: en
  send_time: 2025-09-16 08:00
  subject: "Heavy rain this afternoon"
  text: |
    The weather service has issued a blue rainstorm warning for this afternoon.
    From 13:00 to about 19:00 the paths around the building may be flooded;
    please avoid going outside if you can. Indoor areas are not affected.
  relevant: true
  hard: []
  soft: [outside]
  window: [2025-09-16 13:00, 2025-09-16 19:00]

- id: t5-u12
  map: utm
  category: weather
  language: zh
  send_time: 2025-09-15 12:00
  subject: "高温天气提醒"
  text: |
    据气象台预报，今明两天本市最高气温将达37℃。请大家注意防暑降温，多喝水，
    实验室空调请勿调得过低，离开时随手关闭。
  relevant: false

- id: t5-u13
  map: utm
  category: security
  language: zh
  send_time: 2025-09-16 16:00
  subject: "9月17日上午临时通行管控"
  text: |
    因上级领导来访，9月17日（周三）9:30-11:30，E1一楼大厅和B区一楼走廊实行临时管控，
    届时禁止无关人员及机器人、推车通过。前往D区的请从室外绕行至D区侧门。
    保卫处
  relevant: true
  hard: [E1-F1-COR-01, E1b-F1-COR-01]
  soft: []
  window: [2025-09-17 09:30, 2025-09-17 11:30]

- id: t5-u14
  map: utm
  category: maintenance
  language: mixed
  send_time: 2025-09-17 08:00
  subject: "二楼C区 1A-204 / 1A-206 空调漏水维修"
  text: |
    明天（周四 9/18）10:00-15:00，物业会在 1A-204 和 1A-206 处理空调冷凝水漏水，
    室内搭梯子作业，please do not enter these two rooms。同侧的 1A-208 不受影响。
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08]
  soft: []
  window: [2025-09-18 10:00, 2025-09-18 15:00]

- id: t5-u15
  map: utm
  category: negative
  language: en
  send_time: 2025-09-16 18:30
  subject: "Correction: carpet cleaning only on 2F"
  text: |
    Small correction to today's cleaning notice: the carpet cleaning tomorrow
    evening (18:00-21:00) concerns only the 2nd-floor D-sector corridor. The
    1st-floor D-sector corridor and the E2 elevators are NOT affected and can be
    used as usual.
  relevant: true
  before: [t5-u05]
  hard: []
  soft: [E1d-F2-COR-01]
  window: [2025-09-17 18:00, 2025-09-17 21:00]

- id: t5-u16
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-09-15 10:00
  subject: "关于本学期退补选的提醒"
  text: |
    同学们好：本学期研究生课程退补选将于9月19日（周五）17:00截止，请登录教务系统完成操作，
    逾期不再受理。
    教务处
  relevant: false

- id: t5-u17
  map: utm
  category: closure
  language: en
  send_time: 2025-09-17 14:00
  subject: "Balconies on the 2nd floor closed for railing inspection"
  text: |
    Starting Thursday 18 September, 08:00, the balconies of the second floor
    will be closed while the railings are inspected and re-anchored. They will
    reopen once the inspection is done; we will inform you. The first-floor
    balcony remains open.
  relevant: true
  hard: [E1b-F2-BAL]
  soft: []
  window: [2025-09-18 08:00, open]

- id: t5-u18
  map: utm
  category: closure
  language: zh
  send_time: 2025-09-18 09:00
  subject: "D区一楼西侧小走廊暂停通行"
  text: |
    D区一楼西头靠8号楼梯的那段小走廊（通往卫生间和侧门）门禁控制器故障，门无法正常打开，
    即日起暂停通行，维修完成后另行通知。
  relevant: true
  hard: [E1d-F1-COR-02]
  soft: []
  window: [2025-09-18 09:00, open]

- id: t5-u19
  map: utm
  category: end
  language: zh
  send_time: 2025-09-19 10:00
  subject: "D区一楼西侧小走廊恢复通行"
  text: |
    D区一楼西头小走廊的门禁控制器已更换完毕，现已恢复正常通行。
  relevant: true
  before: [t5-u18]
  hard: []
  soft: []
  lifted: [E1d-F1-COR-02]

- id: t5-u20
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-09-17 10:00
  subject: "一楼大厅咖啡车 new menu"
  text: |
    大厅咖啡车本周上新：桂花拿铁 Osmanthus Latte ¥18、冷萃乌龙 ¥16。
    Opening hours 8:00-16:00，周末休息。扫码点单可免排队～
  relevant: false

# ---------------------------------------------------------------- demo
- id: t5-d01
  map: demo
  category: closure
  language: de
  send_time: 2025-09-15 09:30
  subject: "Sperrung Besprechungsraum 1B-103"
  text: |
    Liebe Kolleginnen und Kollegen,

    wegen des Einbaus neuer Medientechnik ist der Besprechungsraum 1B-103 von
    Dienstag, 16.09., 8:00 Uhr bis Donnerstag, 18.09., 17:00 Uhr gesperrt.
    Bitte weichen Sie auf den Besprechungsraum 2B-203 im 1. OG aus.

    Viele Gruesse
    Ihre Haustechnik
  relevant: true
  hard: [SBb-F1-03]
  soft: []
  window: [2025-09-16 08:00, 2025-09-18 17:00]

- id: t5-d02
  map: demo
  category: renovation
  language: en
  send_time: 2025-09-16 10:00
  subject: "Refurbishment of rooms 2A-201 to 2A-204"
  text: |
    Dear colleagues,

    from Thursday 18 September, 08:00, the rooms 2A-201 to 2A-204 (A sector,
    upper floor) will be refurbished. They are closed until further notice.
    Moving boxes and furniture will partly block the A-sector corridor upstairs;
    please avoid that corridor where possible. The other A-sector rooms upstairs
    remain accessible.

    Facility Management
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  soft: [SBa-F2-COR]
  window: [2025-09-18 08:00, open]

- id: t5-d03
  map: demo
  category: crowd
  language: de
  send_time: 2025-09-17 11:00
  subject: "Tag der offenen Tuer am Samstag"
  text: |
    Am Samstag, 20.09., findet von 10 bis 16 Uhr unser Tag der offenen Tür statt.
    In der Haupthalle (Foyer) und im Flur des B-Sektors im Erdgeschoss rechnen wir
    mit vielen Besucherinnen und Besuchern. Bitte meiden Sie diese Bereiche nach
    Möglichkeit. Die Labore bleiben für Besucher geschlossen; im Obergeschoss
    läuft der Betrieb ganz normal.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY, SBb-F1-COR]
  window: [2025-09-20 10:00, 2025-09-20 16:00]

- id: t5-d04
  map: demo
  category: vertical
  language: en
  send_time: 2025-09-16 07:15
  subject: "Elevator E2 out of service"
  text: |
    Elevator E2 is out of service from now on because of a faulty door sensor.
    It will stay off until the repair is done. Elevator E1 is working normally.
    Building Services
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2025-09-16 07:15, open]

- id: t5-d05
  map: demo
  category: end
  language: de
  send_time: 2025-09-18 11:20
  subject: "Aufzug E2 wieder in Betrieb"
  text: |
    Hallo zusammen,
    der Aufzug E2 ist seit heute 11 Uhr repariert und wieder in Betrieb.
    Danke für Ihre Geduld!
    Haustechnik
  relevant: true
  before: [t5-d04]
  hard: []
  soft: []
  lifted: [SB-E2-F1, SB-E2-F2]

- id: t5-d06
  map: demo
  category: network
  language: en
  send_time: 2025-09-16 15:00
  subject: "Planned network outage on the upper floor, Wednesday night"
  text: |
    Dear all,
    the core switch in server room 2B-290 will be replaced on Wednesday 17 Sep
    from 22:00 until Thursday 18 Sep 02:00. During this time the Wi-Fi on the
    entire upper floor will be unavailable. The ground floor keeps working
    normally.
    IT Team
  relevant: true
  hard: []
  soft: [SB-F2]
  window: [2025-09-17 22:00, 2025-09-18 02:00]

- id: t5-d07
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-09-17 14:00
  subject: "C区一楼走廊打蜡通知"
  text: |
    保洁通知：本周四（9月18日）20:00至周五（9月19日）6:00，对C区一楼走廊进行打蜡，
    打蜡期间走廊禁止通行。C区二楼不受影响。请C区一楼的老师在20:00前离开办公室。
  relevant: true
  hard: [SBc-F1-COR]
  soft: []
  window: [2025-09-18 20:00, 2025-09-19 06:00]

- id: t5-d08
  map: demo
  category: weather
  language: de
  send_time: 2025-09-17 08:00
  subject: "Unwetterwarnung - Aussenbereich meiden"
  text: |
    Der Wetterdienst warnt vor Sturmböen und Starkregen ab heute 14:00 Uhr bis
    morgen, Donnerstag, 8:00 Uhr. In dieser Zeit bleiben die Außentüren
    geschlossen; das Campusgelände darf nicht befahren werden (auch nicht von
    Lieferrobotern). Innerhalb des Gebäudes gibt es keine Einschränkungen.
  relevant: true
  hard: [outside]
  soft: []
  window: [2025-09-17 14:00, 2025-09-18 08:00]

- id: t5-d09
  map: demo
  category: security
  language: en
  send_time: 2025-09-15 12:00
  subject: "Fire drill on Tuesday morning"
  text: |
    Reminder: a fire drill will take place on Tuesday 16 September between 10:00
    and 10:20. When the alarm sounds, leave the building via the nearest exit and
    gather on the lawn in front of the main entrance. Both elevators will be
    stopped for the duration of the drill.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-09-16 10:00, 2025-09-16 10:20]

- id: t5-d10
  map: demo
  category: security
  language: mixed
  send_time: 2025-09-16 09:30
  subject: "Security notice 安全提醒 - networking lab 2C-202"
  text: |
    Dear all，昨晚 networking lab（2C-202）发现有人未经授权进入。
    From today on 该实验室只允许持卡授权人员进入，until further notice。
    所有寄给实验室的包裹请放在 2C-208 storage 门口，由实验室同学自取。
    Security Office
  relevant: true
  hard: [SBc-F2-02]
  soft: []
  window: [2025-09-16 09:30, open]

- id: t5-d11
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-09-15 14:00
  subject: "Einladung zum Kolloquium"
  text: |
    Liebe Kolleginnen und Kollegen,
    am Donnerstag um 16 Uhr spricht Dr. Jonas Weber im Seminarraum 1A-108 über
    "Lernbasierte Greifplanung". Im Anschluss gibt es Kaffee und Kuchen.
    Wir freuen uns auf zahlreiches Erscheinen!
  relevant: false

- id: t5-d12
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-09-18 08:30
  subject: "New coffee machine in the kitchen"
  text: |
    Hi all, the coffee machine in the kitchen 1C-108 has been replaced. Please
    empty the drip tray after use and don't put milk in the water tank. Coffee
    beans are in the cupboard on the left. Enjoy!
  relevant: false

- id: t5-d13
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-09-16 11:00
  subject: "2025年度教职工体检安排"
  text: |
    各位老师：今年体检安排在9月22日至9月26日，地点为校医院二楼体检中心，
    请空腹前往，并携带工作证。具体时间段请在人事系统预约。
  relevant: false

- id: t5-d14
  map: demo
  category: foreign
  language: de
  send_time: 2025-09-17 09:00
  subject: "Wartung der Aufzuege im Gebaeude SD"
  text: |
    Im Nachbargebäude SD werden am Freitag, 19.09., beide Aufzüge ganztägig
    gewartet. Bitte benutzen Sie dort die Treppen. Unser Gebäude SB ist davon
    nicht betroffen.
  relevant: false

- id: t5-d15
  map: demo
  category: closure
  language: zh
  send_time: 2025-09-17 16:30
  subject: "B区一楼门禁读卡器更换"
  text: |
    9月19日（周五）9:00-12:00，B区一楼 1B-101 至 1B-104 房间更换门禁读卡器，
    施工期间房门拆下，房间禁止进入，下午恢复正常。B区走廊正常通行。
  relevant: true
  hard: [SBb-F1-01, SBb-F1-02, SBb-F1-03, SBb-F1-04]
  soft: []
  window: [2025-09-19 09:00, 2025-09-19 12:00]

- id: t5-d16
  map: demo
  category: renovation
  language: en
  send_time: 2025-09-18 12:00
  subject: "Floor sealing in sector C, ground floor, this weekend"
  text: |
    Dear all,
    from Saturday 20 Sep 08:00 to Sunday 21 Sep 20:00 the floors in sector C on
    the ground floor will be sealed. During this time the whole C sector on the
    ground floor (corridor, offices, labs, washroom and kitchen) is closed.
    Sector C upstairs is not affected; you can reach it with the elevators.
  relevant: true
  hard: [SBc-F1]
  soft: []
  window: [2025-09-20 08:00, 2025-09-21 20:00]

- id: t5-d17
  map: demo
  category: closure
  language: de
  send_time: 2025-09-16 13:00
  subject: "Klausur im Hoersaal 2A-208 am Donnerstag"
  text: |
    Am Donnerstag, 18.09., findet von 9:00 bis 11:00 Uhr im Hörsaal 2A-208
    (1. OG, A-Sektor) eine Klausur statt. Der Raum darf während der Prüfung nicht
    betreten werden. Auf dem Flur davor bitte Ruhe halten und - wenn es sich
    vermeiden lässt - nicht mit Geräten oder Robotern durchfahren.
    Prüfungsamt
  relevant: true
  hard: [SBa-F2-08]
  soft: [SBa-F2-COR]
  window: [2025-09-18 09:00, 2025-09-18 11:00]

- id: t5-d18
  map: demo
  category: end
  language: en
  send_time: 2025-09-21 12:00
  subject: "Sector C ground floor: partial reopening"
  text: |
    Good news: the sealing in the C-sector corridor and in the offices has dried
    faster than expected. As of now the corridor, the offices 1C-101, 1C-103,
    1C-105 and 1C-107 and the washroom 1C-104 are open again. The robotics lab
    (1C-102), the computer vision lab (1C-106) and the kitchen (1C-108) stay
    closed until 20:00 as planned.
  relevant: true
  before: [t5-d16]
  hard: [SBc-F1-02, SBc-F1-06, SBc-F1-08]
  soft: []
  window: [2025-09-21 12:00, 2025-09-21 20:00]
  lifted: [SBc-F1-COR, SBc-F1-01, SBc-F1-03, SBc-F1-05, SBc-F1-07, SBc-F1-04]

- id: t5-d19
  map: demo
  category: maintenance
  language: zh
  send_time: 2025-09-16 08:30
  subject: "嵌入式系统实验室通风维修"
  text: |
    各位：9月17日（周三）13:00-17:00，后勤将对二楼嵌入式系统实验室的通风系统进行维修，
    期间实验室禁止进入。隔壁 Lena Hoffmann 老师和 Ravi Menon 老师的办公室不受影响。
  relevant: true
  hard: [SBb-F2-07]
  soft: []
  window: [2025-09-17 13:00, 2025-09-17 17:00]

- id: t5-d20
  map: demo
  category: closure
  language: en
  send_time: 2025-09-15 17:00
  subject: "Office move - Dr. Mei Chen"
  text: |
    Hi all,
    Dr. Mei Chen is moving from her ground-floor office to her office upstairs
    tomorrow (Tue 16 Sep) between 14:00 and 17:00. Her old office is off-limits
    while the movers are there, and the B-sector corridor on the ground floor
    will be partly blocked by boxes - please avoid it if you can.
  relevant: true
  hard: [SBb-F1-02]
  soft: [SBb-F1-COR]
  window: [2025-09-16 14:00, 2025-09-16 17:00]

- id: t5-d21
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-09-18 09:00
  subject: "Passwortaenderung bis 30.09. erforderlich"
  text: |
    Sehr geehrte Nutzerinnen und Nutzer,
    aus Sicherheitsgründen müssen alle Passwörter bis zum 30.09. geändert werden.
    Bitte nutzen Sie dazu das Self-Service-Portal. Bei Problemen wenden Sie sich
    an den IT-Support (Durchwahl 4711).
  relevant: false

- id: t5-d22
  map: demo
  category: service
  language: zh
  send_time: 2025-09-15 10:00
  subject: "快递代收点调整"
  text: |
    即日起，楼内快递代收点由C区二楼储藏室调整到一楼大厅（1B-100）前台，领取时间为工作日
    9:00-18:00。请大家凭取件码到大厅领取。
  relevant: false

- id: t5-d23
  map: demo
  category: time
  language: en
  send_time: 2025-09-17 16:00
  subject: "Tonight: emergency generator test"
  text: |
    Tonight from 23:00 until 01:30 the emergency generator will be tested. The
    server room 1B-190 and the B-sector corridor on the ground floor are closed
    during the test (cables across the floor). The A- and C-sector corridors are
    not affected.
  relevant: true
  hard: [SBb-F1-UT, SBb-F1-COR]
  soft: []
  window: [2025-09-17 23:00, 2025-09-18 01:30]

- id: t5-d24
  map: demo
  category: network
  language: de
  send_time: 2025-09-18 09:00
  subject: "WLAN-Stoerung im A-Sektor (EG)"
  text: |
    Seit heute Morgen ist das WLAN im gesamten A-Sektor im Erdgeschoss gestört
    (Access Point defekt). Bis zur Behebung ist mit Verbindungsabbrüchen zu
    rechnen. Das Obergeschoss ist nicht betroffen.
    IT-Support
  relevant: true
  hard: []
  soft: [SBa-F1]
  window: [2025-09-18 09:00, open]

- id: t5-d25
  map: demo
  category: end
  language: zh
  send_time: 2025-09-19 15:00
  subject: "A区一楼无线网络已恢复"
  text: |
    A区一楼的WLAN故障已排除，损坏的AP已更换，网络现已恢复正常。
  relevant: true
  before: [t5-d24]
  hard: []
  soft: []
  lifted: [SBa-F1]

- id: t5-d26
  map: demo
  category: negative
  language: en
  send_time: 2025-09-17 10:30
  subject: "Water supply interruption in building SC"
  text: |
    Please note: the water supply in building SC will be interrupted on Thursday
    from 09:00 to 13:00. The kitchen and washrooms in our building (SB) are not
    affected.
  relevant: false

- id: t5-d27
  map: demo
  category: crowd
  language: mixed
  send_time: 2025-09-18 17:00
  subject: "机器人比赛 Robot Competition - Fri afternoon"
  text: |
    明天（9/19 周五）13:00-18:00 在二楼 HRI lab（2C-206）和门口的C区二楼走廊举办机器人比赛。
    比赛场地用隔离带围起来，非参赛设备（包括送货机器人）严禁进入 C区二楼走廊。
    C区一楼不受影响。Come and watch!
  relevant: true
  hard: [SBc-F2-06, SBc-F2-COR]
  soft: []
  window: [2025-09-19 13:00, 2025-09-19 18:00]

- id: t5-d28
  map: demo
  category: cleaning
  language: mixed
  send_time: 2025-09-19 11:00
  subject: "Deep cleaning: all washrooms upstairs 周六上午"
  text: |
    周六（9/20）07:00-11:00 保洁公司 will deep-clean all washrooms on the upper floor
    (A, B and C sector)。清洁期间卫生间关闭，地面有清洁剂，请勿进入。楼下卫生间正常开放。
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2025-09-20 07:00, 2025-09-20 11:00]

- id: t5-d29
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-09-17 15:00
  subject: "周五下午茶"
  text: |
    本周五15:30在A区一楼会议室（1A-103）举办部门下午茶，欢迎大家带上杯子来聊聊天～
    Sofia 会带瑞典肉桂卷！
  relevant: false

# ---------------------------------------------------------------- cad
- id: t5-c01
  map: cad
  category: closure
  language: zh
  send_time: 2025-09-15 11:00
  subject: "E1d-F1-13湿实验室封闭通知"
  text: |
    今天上午E1d-F1-13测试实验研究室（湿）发生少量化学试剂泄漏，已做初步处理。
    即日起该实验室封闭，任何人员及设备不得进入，待环境检测合格后另行通知开放。
    实验室安全管理办公室
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2025-09-15 11:00, open]

- id: t5-c02
  map: cad
  category: end
  language: zh
  send_time: 2025-09-18 15:00
  subject: "E1d-F1-13实验室恢复开放"
  text: |
    经第三方检测，E1d-F1-13湿实验室空气及台面检测合格，即日起恢复正常使用。
  relevant: true
  before: [t5-c01]
  hard: []
  soft: []
  lifted: ["测试实验研究室（湿） E1d-F1-13"]

- id: t5-c03
  map: cad
  category: renovation
  language: zh
  send_time: 2025-09-16 10:00
  subject: "D区干实验室改造施工通知"
  text: |
    9月22日至9月30日，D区测试实验研究室（干）E1d-F1-03、E1d-F1-04、E1d-F1-05三间进行通风和
    配电改造，施工期间禁止入内。同类的E1d-F1-06不在施工范围内，可正常使用。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）"]
  soft: []
  window: [2025-09-22 00:00, 2025-09-30 23:59]

- id: t5-c04
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-09-15 15:00
  subject: "报告厅地面清洗打蜡"
  text: |
    保洁通知：9月16日（周二）晚21:00-23:30，对一楼报告厅（363座）进行地面清洗打蜡，
    期间禁止进入。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2025-09-16 21:00, 2025-09-16 23:30]

- id: t5-c05
  map: cad
  category: service
  language: zh
  send_time: 2025-09-15 09:00
  subject: "北侧开水间热水器更换"
  text: |
    9月16日（周二）10:00-12:00更换北侧开水间（E2客梯厅旁边那间）的电热水器，施工期间开水间
    门口堆放工具，禁止进入。打水请到B区走廊的开水间。
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2025-09-16 10:00, 2025-09-16 12:00]

- id: t5-c06
  map: cad
  category: crowd
  language: zh
  send_time: 2025-09-17 10:00
  subject: "周四迎新咨询活动"
  text: |
    9月18日（周四）12:00-13:30在一楼大厅（货梯、无障碍电梯所在的大厅）举办新生咨询活动，
    摆放桌椅，人流较多，机器人及推车请尽量绕行。
  relevant: true
  hard: []
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2025-09-18 12:00, 2025-09-18 13:30]

- id: t5-c07
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-09-16 14:00
  subject: "空调机房检修"
  text: |
    明天（9/17）8:00-17:00检修D区空调机房（E1d-F1-02），门口堆放设备和配件，禁止进入。
    旁边的会议室正常使用。
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2025-09-17 08:00, 2025-09-17 17:00]

- id: t5-c08
  map: cad
  category: vertical
  language: zh
  send_time: 2025-09-16 18:00
  subject: "E2客梯维保"
  text: |
    9月17日（周三）9:00-11:00 E2客梯维保，E2-F1-01电梯厅（门厅）拉警戒线，禁止通行，
    请从大厅主入口进出。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2025-09-17 09:00, 2025-09-17 11:00]

- id: t5-c09
  map: cad
  category: network
  language: mixed
  send_time: 2025-09-17 15:00
  subject: "教学实验室 Wi-Fi AP更换"
  text: |
    本周五（9/19）14:00-16:00，网络中心 will replace the wireless APs in 教学实验室
    E1c-F1-05 and E1c-F1-06。期间 Wi-Fi 信号中断，有线网络正常。
  relevant: true
  hard: []
  soft: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  window: [2025-09-19 14:00, 2025-09-19 16:00]

- id: t5-c10
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-09-16 09:30
  subject: "课题组组会通知"
  text: |
    各位同学：本周组会改到周四下午2点，地点仍在理论与计算研究室（E1b-F1-08），
    请张伟、陈思雨两位同学准备汇报。
  relevant: false

- id: t5-c11
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-09-17 11:00
  subject: "关于报销材料提交的通知"
  text: |
    财务处通知：9月份差旅报销材料请于9月26日前提交至学院财务秘书，逾期将顺延至下月处理。
    发票抬头请写全称“上海科技大学”。
  relevant: false

- id: t5-c12
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-09-18 10:00
  subject: "VPN客户端升级 reminder"
  text: |
    IT提醒：校外访问请在本周内把 VPN 客户端升级到 5.2 版本，旧版本从9月22日起无法连接。
    Download link 见信息门户。
  relevant: false

- id: t5-c13
  map: cad
  category: security
  language: zh
  send_time: 2025-09-15 13:00
  subject: "B区阳台封闭通知"
  text: |
    近日B区阳台发现楼上坠落物品，存在安全隐患。即日起B区阳台封闭，禁止人员进入，
    直至加装防护网后另行通知。
    保卫处
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2025-09-15 13:00, open]

- id: t5-c14
  map: cad
  category: negative
  language: zh
  send_time: 2025-09-16 09:00
  subject: "D区办公室停电通知"
  text: |
    9月17日（周三）9:00-12:00，D区办公室（E1d-F1-08至E1d-F1-12）因线路检修停电，
    请提前保存电脑文件。走廊照明和门禁不受影响，正常通行。
  relevant: false

- id: t5-c15
  map: cad
  category: closure
  language: zh
  send_time: 2025-09-17 17:00
  subject: "D区女卫生间维修"
  text: |
    9月18日（周四）全天，D区办公室旁的女卫生间进行管道维修，暂停使用，禁止进入。
    旁边的男卫生间正常使用。
  relevant: true
  hard: ["女卫生间"]
  soft: []
  window: [2025-09-18 00:00, 2025-09-18 23:59]

- id: t5-c16
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-09-18 10:00
  subject: "淋浴间暂停使用"
  text: |
    B区淋浴间热水管漏水，即日起暂停使用并封闭，维修完成后恢复。
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2025-09-18 10:00, open]

- id: t5-c17
  map: cad
  category: crowd
  language: zh
  send_time: 2025-09-16 11:00
  subject: "B区走廊研究生海报展"
  text: |
    9月18日（周四）9:00-17:00，理论与计算研究室在B区走廊举办研究生海报展，走廊两侧摆放展板，
    人员较多。机器人、推车请尽量绕行（可走大厅）。
  relevant: true
  hard: []
  soft: ["room_248"]
  window: [2025-09-18 09:00, 2025-09-18 17:00]

- id: t5-c18
  map: cad
  category: foreign
  language: zh
  send_time: 2025-09-19 10:00
  subject: "生命学院E3楼实验室停水"
  text: |
    9月20日（周六）8:00-18:00，生命科学与技术学院E3楼一楼、二楼实验室停水检修，
    E3楼南门临时关闭，请从北门进出。
  relevant: false

- id: t5-c19
  map: cad
  category: service
  language: zh
  send_time: 2025-09-15 10:30
  subject: "开水间饮水机滤芯更换完毕"
  text: |
    两个开水间的饮水机滤芯已于今早更换完毕，水质检测合格，可放心饮用。
  relevant: false

- id: t5-c20
  map: cad
  category: closure
  language: zh
  send_time: 2025-09-19 08:00
  subject: "今天下午E1b-F1-10/11搬运设备"
  text: |
    今天（9/19）13:00-17:00 E1b-F1-10、E1b-F1-11 两间搬运大型设备，房间内禁止进入；
    门口B区走廊会临时堆放纸箱，建议绕行。
  relevant: true
  hard: ["E1b-F1-10", "E1b-F1-11"]
  soft: ["room_248"]
  window: [2025-09-19 13:00, 2025-09-19 17:00]

- id: t5-c21
  map: cad
  category: time
  language: zh
  send_time: 2025-09-19 09:00
  subject: "【更新】D区干实验室改造提前开工"
  text: |
    原定9月22日开工的D区干实验室改造（E1d-F1-03/04/05）提前到9月20日（周六）开工，
    完工日期不变（9月30日）。请相关老师周五下班前清空实验台。
  relevant: true
  before: [t5-c03]
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）"]
  soft: []
  window: [2025-09-20 00:00, 2025-09-30 23:59]

- id: t5-c22
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-09-17 14:00
  subject: "Visiting scholar talk on Friday"
  text: |
    Prof. Anna Lindgren (KTH) will give an informal talk on "Tactile sensing for
    manipulation" on Friday 19 Sep at 10:00 in the D-sector meeting room (会议室).
    Everyone is welcome.
  relevant: false

- id: t5-c23
  map: cad
  category: negative
  language: mixed
  send_time: 2025-09-16 15:00
  subject: "报告厅投影仪维修 - hall stays open"
  text: |
    明天（9/17）14:00-16:00 技术人员维修报告厅 E1a-F1-01 的投影仪 (projector repair)。
    报告厅照常开放，进出不受影响。
  relevant: false

- id: t5-c24
  map: cad
  category: weather
  language: zh
  send_time: 2025-09-16 07:40
  subject: "暴雨：E2门厅入口积水"
  text: |
    今天早上暴雨，E2客梯门厅入口处积水，保洁正在处理，预计中午12点前处理完毕。
    期间请尽量从大厅主入口（货梯一侧）进出。
  relevant: true
  hard: []
  soft: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2025-09-16 07:40, 2025-09-16 12:00]
