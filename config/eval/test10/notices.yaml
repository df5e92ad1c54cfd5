# Blind test10 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t10-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-02-09 09:10
  subject: "Room 1D-104 unavailable on Tuesday"
  text: |
    Dear colleagues,
    the lab exhaust contractor will replace the fume hood in room 1D-104 (ground floor, D sector)
    on Tuesday 10 February from 9:00 to 17:00. The room must stay empty while they work.
    If you expect deliveries for 1D-104 that day, they will be held in meeting room 1D-101
    and can be picked up there after 17:00.
    Thanks,
    Facility Management / 后勤保障处
  relevant: true
  hard: [E1d-F1-04]
  window: [2026-02-10 09:00, 2026-02-10 17:00]
- id: t10-p20
  map: paper
  category: closure
  language: en
  send_time: 2026-02-09 12:30
  subject: "CORRECTION - fume hood replacement room"
  text: |
    Correction to this morning's mail: the fume hood will be replaced in room 1D-106, not in 1D-104.
    1D-104 stays open as normal. Date and time are unchanged (Tue 10 Feb, 9:00-17:00), and
    deliveries are still held in 1D-101. Sorry for the confusion!
  relevant: true
  hard: [E1d-F1-05]
  window: [2026-02-10 09:00, 2026-02-10 17:00]
  before: [t10-p01]
  lifted: [E1d-F1-04]
- id: t10-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2026-02-09 10:00
  subject: "1B-202、1B-204 改造施工通知"
  text: |
    各位老师、同学：
    信息学院 1B-202、1B-204 两个房间将进行墙面及电路改造，施工时间为2月11日（周三）8:00 至
    2月13日（周五）18:00，施工期间上述房间禁止进入。B区二楼走廊及其他房间正常使用，不受影响。
    基建处
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03]
  window: [2026-02-11 08:00, 2026-02-13 18:00]
- id: t10-p03
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-02-09 16:40
  subject: "保洁通知 Cleaning"
  text: |
    【保洁通知 Cleaning】
    明天早上 7:00–9:00 D区一楼主走廊 (E1d 1F main corridor) 打蜡 floor waxing 🧽
    期间地面湿滑，请勿通行 ⚠️
    两边的办公室 9 点以后正常进出～
    谢谢配合 🙏
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2026-02-10 07:00, 2026-02-10 09:00]
- id: t10-p04
  map: paper
  category: crowd
  language: en
  send_time: 2026-02-10 14:00
  subject: "Open Lab Day - Thursday afternoon"
  text: |
    Hi all,
    this Thursday (12 Feb) from 14:00 to 17:00 about 120 high-school visitors will walk through the
    B-sector corridor on the ground floor, stopping at the classrooms 1B-101 to 1B-107 on the way.
    Nothing is closed, but if you can, please route carts and delivery robots around the B-sector
    ground-floor corridor during the visit (e.g. through the main lobby).
    Cheers, SIST Outreach Office
  relevant: true
  soft: [E1b-F1-COR-01]
  window: [2026-02-12 14:00, 2026-02-12 17:00]
- id: t10-p05
  map: paper
  category: vertical
  language: en
  send_time: 2026-02-09 11:20
  subject: "Elevator E1-P2 annual inspection"
  text: |
    Notice from Building Services: the passenger elevator E1-P2 in the B sector is due for its annual
    safety inspection on Wednesday, 11 Feb, 13:00-16:00, and will be switched off for that time.
    The two elevators at the main lobby (E1-P1 and E1-S1) are not affected.
  relevant: true
  hard: [E1-P2]
  window: [2026-02-11 13:00, 2026-02-11 16:00]
- id: t10-p06
  map: paper
  category: vertical
  language: zh
  send_time: 2026-02-09 08:30
  subject: "关于E2-P3、E2-P4电梯停运的通知"
  text: |
    D区的两部电梯（E2-P3、E2-P4）因更换曳引钢丝绳，自2月10日（周二）上午8:00起停止运行，
    预计2月13日（周五）18:00恢复。需要上下楼的货物请改用B区的 E1-P2 电梯。
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2026-02-10 08:00, 2026-02-13 18:00]
- id: t10-p07
  map: paper
  category: end
  language: mixed
  send_time: 2026-02-12 10:40
  subject: "Update 电梯"
  text: |
    【Update 电梯】E2-P3 已经修好 back in service ✅
    E2-P4 还在换钢丝绳，仍然停用 until Fri 18:00
    上下楼请继续用 E1-P2 🙏
  relevant: true
  hard: [E2-P4]
  window: [2026-02-12 10:40, 2026-02-13 18:00]
  before: [t10-p06]
  lifted: [E2-P3]
- id: t10-p08
  map: paper
  category: network
  language: en
  send_time: 2026-02-10 17:00
  subject: "[IT] Wireless upgrade, D sector 2nd floor, Thursday night"
  text: |
    Dear users,
    IT Services will replace the wireless access points on the second floor of the D sector on
    Thursday 12 February from 21:00 until 01:00 on Friday. During this window there will be no Wi-Fi
    in the D-sector 2F corridors, offices and labs; wired ports are not affected. The first floor
    and the B and C sectors keep normal coverage.
    IT Services Helpdesk
  relevant: true
  soft: [E1d-F2]
  window: [2026-02-12 21:00, 2026-02-13 01:00]
- id: t10-p09
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-02-09 13:00
  subject: "博士学位论文答辩公告"
  text: |
    答辩人：王子涵
    论文题目：面向大规模室内场景的层次化地图表示
    时间：2月13日（周五）14:00
    地点：1B-109 VIP会议室
    欢迎感兴趣的师生旁听。
  relevant: false
- id: t10-p10
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-02-10 11:30
  subject: "Canteen 2 - Spring Festival menu"
  text: |
    Canteen 2 will serve dumplings and nian gao all week. On New Year's Eve (Mon 16 Feb) the canteen
    closes at 13:30; it reopens on 24 Feb. Takeaway boxes are free this week. Happy Year of the Horse!
  relevant: false
- id: t10-p11
  map: paper
  category: crowd
  language: de
  send_time: 2026-02-09 15:00
  subject: "Besuch der Delegation aus Aachen - Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,
    am Mittwoch, den 11.02., besucht unsere Delegation von 10:00 bis 12:00 Uhr das Mars Lab im
    Obergeschoss (Raum 1D-205). Während der Führung bitte das Labor nicht betreten; den Flur vor dem
    Labor im Obergeschoss bitte nach Möglichkeit freihalten.
    Mit freundlichen Grüßen
    Katrin Müller
  relevant: true
  hard: [E1d-F2-13]
  soft: [E1d-F2-COR-01]
  window: [2026-02-11 10:00, 2026-02-11 12:00]
- id: t10-p12
  map: paper
  category: security
  language: zh
  send_time: 2026-02-10 09:00
  subject: "消防疏散演练通知"
  text: |
    2月12日（周四）10:00—10:30 信息学院E1楼将开展消防疏散演练。演练期间全楼电梯暂停使用，
    请大家听到警报后经楼梯疏散至楼前广场集合。
    保卫处
  relevant: true
  hard: [elevators]
  window: [2026-02-12 10:00, 2026-02-12 10:30]
- id: t10-p13
  map: paper
  category: security
  language: en
  send_time: 2026-02-10 08:30
  subject: "Room 1D-103.C sealed"
  text: |
    Following an attempted break-in last night, room 1D-103.C has been sealed by Campus Security for
    the investigation until further notice. Please do not enter. The neighbouring offices 1D-103.B and
    1D-103.D and the rest of the 1D-103 suite are accessible as usual.
    - Campus Security
  relevant: true
  hard: [E1d-F1-10]
  window: [2026-02-10 08:30, open]
- id: t10-p14
  map: paper
  category: end
  language: zh
  send_time: 2026-02-16 09:15
  subject: "1D-103.C 解除封闭"
  text: |
    1D-103.C 现场勘查已结束，即日起解除封闭，恢复正常使用。
    ——保卫处
  relevant: true
  before: [t10-p13]
  lifted: [E1d-F1-10]
- id: t10-p15
  map: paper
  category: weather
  language: mixed
  send_time: 2026-02-10 11:00
  subject: "大风预警 Strong wind warning"
  text: |
    ⚠️ 大风蓝色预警 Strong wind warning
    今天下午13:00起，B区一楼、二楼阳台 (balconies 1F & 2F) 临时关闭，不要出去
    预计明天中午12点解除
    物业
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  window: [2026-02-10 13:00, 2026-02-11 12:00]
- id: t10-p25
  map: paper
  category: end
  language: zh
  send_time: 2026-02-11 12:10
  subject: "阳台开放情况"
  text: |
    大风预警已解除。一楼阳台即日起恢复开放；二楼阳台检查时发现栏杆松动，继续关闭，
    维修完成后另行通知。
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2026-02-11 12:10, open]
  before: [t10-p15]
  lifted: [E1b-F1-BAL]
- id: t10-p16
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-02-11 09:00
  subject: "Your SIST account password expires in 7 days"
  text: |
    Dear user, the password of your SIST account will expire on 18 Feb 2026. Please change it on the
    self-service portal before then. Never share your password; IT staff will never ask for it.
  relevant: false
- id: t10-p17
  map: paper
  category: negative
  language: en
  send_time: 2026-02-11 09:30
  subject: "Water leak repair - B sector ground floor"
  text: |
    Plumbers will fix the leaking pipe behind the shower room on the ground floor of the B sector today
    between 10:00 and 14:00. Only the shower room itself (E1b-F1-SHOWER) will be closed. The B-sector
    main corridor, the restrooms and the classrooms next to it are NOT affected and stay open.
  relevant: true
  hard: [E1b-F1-SHOWER]
  window: [2026-02-11 10:00, 2026-02-11 14:00]
- id: t10-p18
  map: paper
  category: closure
  language: zh
  send_time: 2026-02-09 17:30
  subject: "补考考场安排"
  text: |
    补考安排：2月11日（周三）8:30–11:30，1A-103 至 1A-107 号房间作为补考考场，考试期间非考务人员禁止
    进入考场；C区一楼走廊请保持安静，运送车辆和机器人尽量绕行。
    教务处
  relevant: true
  hard: [E1c-F1-02, E1c-F1-07, E1c-F1-03, E1c-F1-08, E1c-F1-04]
  soft: [E1c-F1-COR-01]
  window: [2026-02-11 08:30, 2026-02-11 11:30]
- id: t10-p19
  map: paper
  category: network
  language: en
  send_time: 2026-02-11 15:00
  subject: "Core switch upgrade tonight"
  text: |
    Heads-up: tonight from 22:00 until 2 am the core switch serving the whole first floor of the E1
    building (all sectors) will be upgraded. Wired and wireless network on the first floor will drop
    several times. The second floor hangs on a different switch and is not affected.
  relevant: true
  soft: [E1-F1]
  window: [2026-02-11 22:00, 2026-02-12 02:00]
- id: t10-p21
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-02-12 10:00
  subject: "关于2025年度个人所得税综合所得汇算的提醒"
  text: |
    各位教职工：2025年度个税汇算将于3月1日开始，请提前在个人所得税App中核对专项附加扣除信息。
    如有疑问请联系人力资源处 薪酬科。
  relevant: false
- id: t10-p22
  map: paper
  category: service
  language: mixed
  send_time: 2026-02-12 08:50
  subject: "饮水机换滤芯"
  text: |
    二楼大厅饮水机 water dispenser 今天上午更换滤芯，饮水机周围拉了警戒线（只占很小一块），
    请从旁边绕过去，大厅其余部分正常通行。
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2026-02-12 08:50, 2026-02-12 12:00]
- id: t10-p23
  map: paper
  category: maintenance
  language: en
  send_time: 2026-02-09 08:00
  subject: "Facility Management Weekly - week 7"
  text: |
    FACILITY MANAGEMENT WEEKLY (9-15 Feb)
    1) Mon 9 Feb: the lost-and-found box moves from the lobby desk to the security office.
    2) Wed 11 Feb, 18:00-21:00: the women's restroom in the D sector on the ground floor
       (E1d-F1-WR) is closed for tile repair.
    3) Thu 12 Feb: window cleaning on the outside of the building - no indoor impact.
    4) Fri 13 Feb: the parking barrier at Gate 2 is tested between 7:00 and 8:00.
    Have a good week!
  relevant: true
  hard: [E1d-F1-WR]
  window: [2026-02-11 18:00, 2026-02-11 21:00]
- id: t10-p24
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-02-12 16:00
  subject: "新春游园会 Spring Festival Fair"
  text: |
    🧧 新春游园会 Spring Festival Fair
    明天（2/13）12:00–13:30 在一楼大厅 (lobby 1F) 举办，人会很多，
    送货小车和机器人请尽量绕行～ 二楼大厅不受影响 😊
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2026-02-13 12:00, 2026-02-13 13:30]
- id: t10-p26
  map: paper
  category: foreign
  language: en
  send_time: 2026-02-09 14:00
  subject: "Library reading area closed"
  text: |
    The Library's 3rd-floor reading area is closed for carpet replacement from 10 to 14 February.
    Study seats on the 2nd floor of the Library remain available.
  relevant: false
- id: t10-p27
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-02-10 10:00
  subject: "Einladung: Gastvortrag Prof. Schneider"
  text: |
    Einladung zum Gastvortrag von Prof. Schneider (RWTH Aachen): "Lebenslange Kartierung in
    dynamischen Gebäuden", Donnerstag, 12.02., 15:00 Uhr, Hörsaal 1C-101.
    Alle Interessierten sind herzlich willkommen!
  relevant: false
- id: t10-p28
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-02-12 17:00
  subject: "教室地毯清洗"
  text: |
    周六（2月14日）9:00–15:00 对 1B-201、1B-203 两间教室进行地毯深度清洗，清洗及晾干期间教室关闭。
    1B-205、1B-207 照常开放。
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09]
  window: [2026-02-14 09:00, 2026-02-14 15:00]
- id: t10-p29
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-02-10 12:00
  subject: "二楼D区会议室暂停使用"
  text: |
    二楼D区会议室更换投影和音响系统，今天下午2点至6点暂停使用，已有预约已取消。
    一楼D区会议室正常使用，如需开会请改订一楼。
  relevant: true
  hard: [E1d-F2-07]
  window: [2026-02-10 14:00, 2026-02-10 18:00]
- id: t10-p30
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-02-13 09:30
  subject: "Parking permits 2026"
  text: |
    Reminder: staff parking permits for 2026 must be renewed online by 28 February.
    Old stickers stay valid until 15 March.
  relevant: false
- id: t10-p31
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-02-11 14:30
  subject: "研究生学业奖学金申请"
  text: |
    2026年春季学期研究生学业奖学金申请即日开始，请于2月27日前在研究生系统提交材料，
    纸质版交至学院研究生办公室。
  relevant: false
- id: t10-p32
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-02-13 17:45
  subject: "失物招领 Lost & found"
  text: |
    有人在 1B-105 教室捡到一个黑色 AirPods 盒子 🎧，失主请到一楼大厅服务台认领～
    Someone found black AirPods in 1B-105, pick them up at the lobby desk.
  relevant: false
# ---------------------------------------------------------------- utm
- id: t10-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-02-10 09:40
  subject: "更换门锁"
  text: |
    Tom Kneip 老师二楼的办公室今天下午 14:00–16:00 更换智能门锁，期间无法进出，
    有快递请先放到一楼大厅服务台。
  relevant: true
  hard: [E1b-F2-07]
  window: [2026-02-10 14:00, 2026-02-10 16:00]
- id: t10-u02
  map: utm
  category: maintenance
  language: en
  send_time: 2026-02-11 07:50
  subject: "Pest control today"
  text: |
    Pest control will treat Jiajie Zhang's office today (Wednesday) from 12:00 to 15:00.
    Nobody should go in until 15:00 because of the ventilation time. The neighbouring offices are fine.
  relevant: true
  hard: [E1b-F1-06]
  window: [2026-02-11 12:00, 2026-02-11 15:00]
- id: t10-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-02-12 18:00
  subject: "配电房检修 Power maintenance"
  text: |
    配电房检修 Power maintenance
    本周日 Sun 15 Feb 06:00–12:00，E1 楼所有电梯停运 (all elevators out of service)。
    照明和网络不受影响。
  relevant: true
  hard: [elevators]
  window: [2026-02-15 06:00, 2026-02-15 12:00]
- id: t10-u04
  map: utm
  category: end
  language: en
  send_time: 2026-02-15 10:15
  subject: "Elevators running again"
  text: |
    Update: the power maintenance finished ahead of schedule. All elevators are running again as of 10:15.
  relevant: true
  before: [t10-u03]
  lifted: [E1-P1, E1-S1, E1-P2, E2-P3, E2-P4]
- id: t10-u05
  map: utm
  category: network
  language: zh
  send_time: 2026-02-10 16:00
  subject: "无线网络调试"
  text: |
    明天（2/11）上午 9:00–11:30 对C区一楼双号房间（1A-104 至 1A-108）进行无线网络调试，
    期间 Wi-Fi 可能时断时续。单号房间不受影响。
    网络信息中心
  relevant: true
  soft: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  window: [2026-02-11 09:00, 2026-02-11 11:30]
- id: t10-u06
  map: utm
  category: cleaning
  language: en
  send_time: 2026-02-13 08:05
  subject: "WET FLOOR"
  text: |
    WET FLOOR - C sector, 2nd floor main corridor.
    Mopping in progress, keep off until 11:00. The rooms along it can be reached again after 11.
  relevant: true
  hard: [E1c-F2-COR-01]
  window: [2026-02-13 08:05, 2026-02-13 11:00]
- id: t10-u07
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-02-09 12:00
  subject: "Visitor parking for the Spring Gala"
  text: |
    For the Spring Gala on Friday evening, visitor cars can park in lot P3 behind the gym free of charge.
    Please register licence plates with the admin office by Thursday noon.
  relevant: false
- id: t10-u08
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-02-10 08:00
  subject: "学术讲座预告"
  text: |
    题目：基于大语言模型的机器人任务规划
    报告人：李明 教授
    时间：2月12日（周四）15:30
    地点：二楼报告厅 1C-201
  relevant: false
- id: t10-u09
  map: utm
  category: crowd
  language: zh
  send_time: 2026-02-11 17:00
  subject: "学院年度大会"
  text: |
    2月13日（周五）9:00–11:30 在二楼报告厅（1C-201）召开学院年度大会，会前会后二楼大厅人员密集，
    请物流车、配送机器人在此期间避开二楼大厅。一楼大厅不受影响。
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2026-02-13 09:00, 2026-02-13 11:30]
- id: t10-u10
  map: utm
  category: renovation
  language: mixed
  send_time: 2026-02-09 14:20
  subject: "1D-203 套间 flooring"
  text: |
    D区二楼 1D-203 套间 (203.A–203.E) 从 2/10 8:00 到 2/12 18:00 更换地板 flooring，整个套间封闭。
    例外：203.A（Schwertfeger 老师办公室）已经提前做完，可以正常进出。
  relevant: true
  hard: [E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2026-02-10 08:00, 2026-02-12 18:00]
- id: t10-u11
  map: utm
  category: end
  language: zh
  send_time: 2026-02-11 17:30
  subject: "1D-203 套间施工进展"
  text: |
    1D-203 套间进展：203.B、203.C 地板已铺好，今天起开放；203.D、203.E 继续施工到明天（2/12）18:00。
  relevant: true
  hard: [E1d-F2-11, E1d-F2-12]
  window: [2026-02-11 17:30, 2026-02-12 18:00]
  before: [t10-u10]
  lifted: [E1d-F2-09, E1d-F2-10]
- id: t10-u12
  map: utm
  category: security
  language: en
  send_time: 2026-02-12 12:00
  subject: "Campus Security exercise on Saturday"
  text: |
    Campus Security will hold an exercise on Saturday 14 Feb from 08:00 to 12:00. The grounds around
    the SIST building are closed to all traffic during that time, delivery robots included.
    Indoor areas are not affected.
  relevant: true
  hard: [outside]
  window: [2026-02-14 08:00, 2026-02-14 12:00]
- id: t10-u13
  map: utm
  category: weather
  language: zh
  send_time: 2026-02-09 07:30
  subject: "寒潮降温提醒"
  text: |
    受寒潮影响，本周三起气温将下降8–10℃，最低气温零下2℃，请大家注意添衣保暖，
    实验室注意关好门窗，防止水管冻裂。
  relevant: false
- id: t10-u14
  map: utm
  category: maintenance
  language: en
  send_time: 2026-02-10 18:30
  subject: "2F B-sector men's restroom out of order"
  text: |
    The men's restroom on the 2nd floor of the B sector is out of order. From tomorrow morning (7:00) it
    will be closed until the repair is done. Please use the men's restroom in the C sector on the same floor.
  relevant: true
  hard: [E1b-F2-MR]
  window: [2026-02-11 07:00, open]
- id: t10-u19
  map: utm
  category: end
  language: en
  send_time: 2026-02-13 15:00
  subject: "Restroom reopened"
  text: |
    Good news: the men's restroom on 2F of the B sector has been repaired and is open again.
  relevant: true
  before: [t10-u14]
  lifted: [E1b-F2-MR]
- id: t10-u15
  map: utm
  category: foreign
  language: zh
  send_time: 2026-02-10 10:30
  subject: "生命学院电梯维修"
  text: |
    生命科学与技术学院（SLST）2号楼东侧电梯2月11日至12日维修保养，请该楼师生使用西侧电梯。
  relevant: false
- id: t10-u16
  map: utm
  category: maintenance
  language: de
  send_time: 2026-02-10 13:00
  subject: "Wartung Klimaanlage 1B-205"
  text: |
    Hallo zusammen,
    die Klimaanlage im Seminarraum 1B-205 wird am Donnerstag (12.02.) gewartet. Der Raum ist von 8 bis
    12 Uhr gesperrt. Der Nachbarraum 1B-207 ist frei und kann für Besprechungen genutzt werden.
    Gruß, Jonas
  relevant: true
  hard: [E1b-F2-10]
  window: [2026-02-12 08:00, 2026-02-12 12:00]
- id: t10-u17
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-02-12 09:15
  subject: "统一身份认证 password 过期提醒"
  text: |
    【IT】您的统一身份认证 password 将于 3 天后过期，请登录 ids 系统修改。
    如忘记密码，可凭校园卡到信息中心 helpdesk 重置。
  relevant: false
- id: t10-u18
  map: utm
  category: negative
  language: zh
  send_time: 2026-02-13 09:00
  subject: "E1-P1 电梯更换按钮面板"
  text: |
    E1-P1 电梯今天 10:00–12:00 更换按钮面板，暂停使用。旁边的 E1-S1 电梯不受影响，可正常使用。
  relevant: true
  hard: [E1-P1]
  window: [2026-02-13 10:00, 2026-02-13 12:00]
- id: t10-u20
  map: utm
  category: maintenance
  language: en
  send_time: 2026-02-16 08:00
  subject: "Facilities newsletter - week of 16 Feb"
  text: |
    Facilities newsletter - week of 16 February
    * Mon 16 Feb: cleaning staff are on holiday until 24 Feb; bins will be emptied twice a week.
    * Wed 18 Feb, 09:00-12:00: the second-floor balconies are closed for railing repair.
    * Fri 20 Feb: fire extinguishers in all offices are checked (no access restrictions).
    Happy Spring Festival!
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2026-02-18 09:00, 2026-02-18 12:00]
- id: t10-u21
  map: utm
  category: vertical
  language: en
  send_time: 2026-02-11 08:00
  subject: "Stairwell E1-ST-05 repainting"
  text: |
    Stairwell E1-ST-05 in the B sector is being repainted from Wednesday to Friday.
    Please use the other stairs or the elevators.
  relevant: false
- id: t10-u22
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-02-13 11:00
  subject: "New printer driver"
  text: |
    IT has pushed a new driver for the shared Ricoh printers. If printing fails after Monday, restart your
    laptop once. Mac users: install the package from the software portal.
  relevant: false
# ---------------------------------------------------------------- demo
- id: t10-d01
  map: demo
  category: closure
  language: de
  send_time: 2026-02-09 09:00
  subject: "Serverraum 1B-190 gesperrt"
  text: |
    Wegen der jährlichen Brandschutzprüfung ist der Serverraum 1B-190 am Dienstag, 10.02., von 9 bis
    15 Uhr nicht zugänglich. Das Büro 1B-101 (Daniel Okafor), durch das man zum Serverraum kommt,
    bleibt geöffnet.
  relevant: true
  hard: [SBb-F1-UT]
  window: [2026-02-10 09:00, 2026-02-10 15:00]
- id: t10-d02
  map: demo
  category: vertical
  language: en
  send_time: 2026-02-10 08:00
  subject: "Elevator 2 out of service Wed-Thu"
  text: |
    Elevator 2 will be out of service on Wednesday and Thursday (11-12 Feb, 8:00-18:00) while its control
    unit is modernised. Elevator 1 right next to it remains in normal operation.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2026-02-11 08:00, 2026-02-12 18:00]
- id: t10-d03
  map: demo
  category: end
  language: de
  send_time: 2026-02-12 14:30
  subject: "Aufzug 2 wieder in Betrieb"
  text: |
    Aufzug 2 ist ab sofort wieder in Betrieb - die Arbeiten wurden früher als geplant abgeschlossen.
  relevant: true
  before: [t10-d02]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t10-d04
  map: demo
  category: cleaning
  language: en
  send_time: 2026-02-12 10:00
  subject: "Floor care, A sector 2nd floor"
  text: |
    Floor care: the main corridor of the A sector on the 2nd floor will be stripped and waxed on Friday
    13 Feb from 18:00 to 22:00. Do not walk or drive on it during that time. The A-sector corridor on the
    ground floor is not affected.
  relevant: true
  hard: [SBa-F2-COR]
  window: [2026-02-13 18:00, 2026-02-13 22:00]
- id: t10-d05
  map: demo
  category: network
  language: zh
  send_time: 2026-02-10 11:00
  subject: "C区二楼无线网络中断"
  text: |
    网络实验室（2C-202）本周三 14:00–16:00 升级核心交换机，期间C区二楼无线网络中断，
    实验室本身照常开放。
  relevant: true
  soft: [SBc-F2]
  window: [2026-02-11 14:00, 2026-02-11 16:00]
- id: t10-d06
  map: demo
  category: crowd
  language: de
  send_time: 2026-02-10 15:00
  subject: "Besuchergruppe am Donnerstag"
  text: |
    Liebe Kolleg*innen,
    am Donnerstag (12.02.) zwischen 13 und 15 Uhr führen wir eine Besuchergruppe von ca. 40 Personen
    durch die Haupthalle und den Flur im B-Bereich (EG). Gesperrt wird nichts, aber bitte meiden Sie diese
    Bereiche in der Zeit nach Möglichkeit. Danke!
    Lukas Brandt
  relevant: true
  soft: [SB-F1-LOBBY, SBb-F1-COR]
  window: [2026-02-12 13:00, 2026-02-12 15:00]
- id: t10-d07
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-02-09 08:15
  subject: "Speiseplan der Cafeteria"
  text: |
    Speiseplan KW 7: Montag Linseneintopf, Dienstag Käsespätzle, Mittwoch Fisch mit Kartoffelsalat,
    Donnerstag vegetarisches Curry, Freitag Schnitzel. Guten Appetit!
  relevant: false
- id: t10-d08
  map: demo
  category: renovation
  language: en
  send_time: 2026-02-11 16:00
  subject: "Painting in Lena's office"
  text: |
    Painters will repaint Lena Hoffmann's office on the second floor on Monday 16 and Tuesday 17 February
    (8:00-17:00 both days). Her ground-floor office is not affected, so please send anything for her there.
  relevant: true
  hard: [SBb-F2-06]
  window: [2026-02-16 08:00, 2026-02-17 17:00]
- id: t10-d09
  map: demo
  category: closure
  language: mixed
  send_time: 2026-02-11 09:30
  subject: "1B-102 漏水 water leak"
  text: |
    Mei Chen 老师楼下的办公室 (1B-102) 天花板漏水 water leak，暂时封闭 until further notice，请勿进入。
  relevant: true
  hard: [SBb-F1-02]
  window: [2026-02-11 09:30, open]
- id: t10-d10
  map: demo
  category: end
  language: zh
  send_time: 2026-02-16 10:00
  subject: "1B-102 恢复使用"
  text: |
    1B-102 天花板漏水已修复，房间恢复正常使用。
  relevant: true
  before: [t10-d09]
  lifted: [SBb-F1-02]
- id: t10-d11
  map: demo
  category: security
  language: en
  send_time: 2026-02-11 12:00
  subject: "Fire drill on Friday"
  text: |
    Fire drill: Friday 13 Feb, 11:00-11:20. When the alarm sounds both elevators are sent to the ground
    floor and locked. Leave the building through stairwells A and C; the assembly point is on the lawn in
    front of the main entrance.
  relevant: true
  hard: [elevators]
  window: [2026-02-13 11:00, 2026-02-13 11:20]
- id: t10-d12
  map: demo
  category: weather
  language: de
  send_time: 2026-02-12 13:00
  subject: "Sturmwarnung"
  text: |
    Sturmwarnung: Das Campusgelände rund um das Gebäude wird heute ab 16 Uhr bis morgen früh 8 Uhr
    gesperrt (Gefahr durch herabfallende Äste). Innerhalb des Gebäudes gibt es keine Einschränkungen.
  relevant: true
  hard: [outside]
  window: [2026-02-12 16:00, 2026-02-13 08:00]
- id: t10-d29
  map: demo
  category: end
  language: de
  send_time: 2026-02-13 06:30
  subject: "Entwarnung"
  text: |
    Entwarnung: Der Sturm hat nachgelassen, die Sperrung des Außengeländes ist aufgehoben.
  relevant: true
  before: [t10-d12]
  lifted: [outside]
- id: t10-d13
  map: demo
  category: security
  language: zh
  send_time: 2026-02-10 10:20
  subject: "紧急通知：B区二楼临时封锁"
  text: |
    紧急通知：2B-207 嵌入式系统实验室门口发现可疑包裹，B区二楼走廊已临时封锁，请勿进入，
    等待安保人员处理。二楼A区与C区之间暂时无法经B区通行，请改走一楼。
  relevant: true
  hard: [SBb-F2-COR, SBb-F2-07]
  window: [2026-02-10 10:20, open]
- id: t10-d14
  map: demo
  category: end
  language: mixed
  send_time: 2026-02-10 12:05
  subject: "B区二楼 reopened"
  text: |
    ✅ 可疑包裹已排除，B区二楼走廊 reopened
    ❗ 2B-207 实验室 still closed，等安保检查完再开放
  relevant: true
  hard: [SBb-F2-07]
  window: [2026-02-10 12:05, open]
  before: [t10-d13]
  lifted: [SBb-F2-COR]
- id: t10-d15
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-02-12 09:00
  subject: "Performance review forms"
  text: |
    Reminder from HR: annual performance review forms are due on 20 February. Please book a slot with your
    supervisor and upload the signed form to the HR portal.
  relevant: false
- id: t10-d16
  map: demo
  category: renovation
  language: en
  send_time: 2026-02-09 10:30
  subject: "Carpet replacement 2A-201 to 2A-204"
  text: |
    Carpet replacement in rooms 2A-201 to 2A-204 (A sector, 2nd floor) on Tuesday 10 Feb from 08:00 to 17:00.
    The rooms will be closed; the corridor stays open.
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  window: [2026-02-10 08:00, 2026-02-10 17:00]
- id: t10-d17
  map: demo
  category: renovation
  language: en
  send_time: 2026-02-09 16:00
  subject: "Correction: carpet replacement moved to Wednesday"
  text: |
    Correction: the carpet replacement in 2A-201 to 2A-204 has been moved to Wednesday 11 Feb
    (same hours, 08:00-17:00). On Tuesday the rooms are open as usual.
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  window: [2026-02-11 08:00, 2026-02-11 17:00]
  before: [t10-d16]
- id: t10-d18
  map: demo
  category: negative
  language: de
  send_time: 2026-02-11 08:30
  subject: "Sanierung der Toiletten"
  text: |
    Sanierung der Toiletten: Betroffen ist ausschließlich das WC im A-Bereich im 1. OG (Raum 2A-205),
    gesperrt von Donnerstag 12.02., 7 Uhr, bis Freitag 13.02., 17 Uhr. Die Toiletten im Erdgeschoss
    sowie im B- und C-Bereich sind nicht betroffen.
  relevant: true
  hard: [SBa-F2-05]
  window: [2026-02-12 07:00, 2026-02-13 17:00]
- id: t10-d19
  map: demo
  category: cleaning
  language: mixed
  send_time: 2026-02-10 15:30
  subject: "今晚打蜡 floor waxing tonight"
  text: |
    📢 今晚 tonight 20:00 到明早 6:00，C区一楼走廊 floor waxing 打蜡，禁止通行 🚫
    C区二楼走廊不受影响
  relevant: true
  hard: [SBc-F1-COR]
  window: [2026-02-10 20:00, 2026-02-11 06:00]
- id: t10-d20
  map: demo
  category: service
  language: en
  send_time: 2026-02-10 16:30
  subject: "New coffee machine"
  text: |
    The coffee machine in the ground-floor kitchen will be replaced on Wednesday between 10:00 and 11:00.
    The kitchen is closed during the installation. Sorry for the caffeine gap!
  relevant: true
  hard: [SBc-F1-08]
  window: [2026-02-11 10:00, 2026-02-11 11:00]
- id: t10-d21
  map: demo
  category: maintenance
  language: en
  send_time: 2026-02-09 07:45
  subject: "FACILITIES BULLETIN - 9 to 15 February"
  text: |
    FACILITIES BULLETIN - 9 to 15 February
    - Tue 10 Feb: recycling bins get new colour-coded lids (no disruption).
    - Thu 12 Feb, 9:00-12:00: new video-conferencing equipment is installed in meeting room 2B-203;
      the room is closed.
    - Fri 13 Feb: quarterly fire-extinguisher check in all offices; you may be asked to open your door.
    - Sat 14 Feb: the bicycle racks by the entrance get a new coat of paint.
  relevant: true
  hard: [SBb-F2-03]
  window: [2026-02-12 09:00, 2026-02-12 12:00]
- id: t10-d22
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-02-10 09:30
  subject: "Guest talk 周四"
  text: |
    Akiko Sato 老师周四 15:00 在 2A-208 教室做 guest talk："Human-aware navigation"，欢迎参加 👏
  relevant: false
- id: t10-d23
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-02-13 12:00
  subject: "Sekretariat über Neujahr"
  text: |
    Zum chinesischen Neujahrsfest ist das Sekretariat vom 16. bis 20.02. nur per E-Mail erreichbar.
    Wir wünschen allen ein frohes Jahr des Pferdes!
  relevant: false
- id: t10-d24
  map: demo
  category: crowd
  language: en
  send_time: 2026-02-12 17:30
  subject: "Graduation photos in the main hall"
  text: |
    Graduation photos: on Saturday 14 Feb from 10:00 to 12:00 the photographer sets up lights and a backdrop
    across the main hall. Please do NOT pass through the main hall during the shoot - use the side doors
    at the ends of the A- and C-sector corridors to get in and out.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2026-02-14 10:00, 2026-02-14 12:00]
- id: t10-d25
  map: demo
  category: foreign
  language: de
  send_time: 2026-02-09 13:30
  subject: "Bibliothek geschlossen"
  text: |
    Die Bibliothek im Nachbargebäude (Gebäude 7) bleibt wegen Umbau vom 10. bis 20.02. geschlossen.
    Fernleihen können per E-Mail bestellt werden.
  relevant: false
- id: t10-d26
  map: demo
  category: maintenance
  language: mixed
  send_time: 2026-02-13 09:00
  subject: "2B-290 UPS 更换"
  text: |
    2楼 server room 2B-290 今天 10:00–10:30 更换 UPS，机房禁止进入；
    B区二楼 Wi-Fi 可能短暂中断 (B sector 2F only)。
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2]
  window: [2026-02-13 10:00, 2026-02-13 10:30]
- id: t10-d27
  map: demo
  category: closure
  language: de
  send_time: 2026-02-12 11:00
  subject: "Stromabschaltung A-Bereich EG"
  text: |
    Stromabschaltung: Am Samstag, 14.02., von 8 bis 14 Uhr ist der gesamte A-Bereich im Erdgeschoss wegen
    Arbeiten an der Unterverteilung gesperrt. Der A-Bereich im 1. OG ist nicht betroffen.
  relevant: true
  hard: [SBa-F1]
  window: [2026-02-14 08:00, 2026-02-14 14:00]
- id: t10-d28
  map: demo
  category: renovation
  language: en
  send_time: 2026-02-11 13:00
  subject: "Scaffolding in the C-sector corridor, 2nd floor"
  text: |
    Scaffolding for a ceiling repair will stand in the eastern half of the C-sector corridor on the second
    floor from Thursday 8:00 until Friday noon. The corridor is blocked there - do not try to pass.
  relevant: true
  hard: [SBc-F2-COR]
  window: [2026-02-12 08:00, 2026-02-13 12:00]
- id: t10-d30
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-02-12 15:00
  subject: "Team lunch Friday"
  text: |
    Hi team, lunch on Friday is at the Italian place across the street, 12:30. Reply by Thursday so I can
    book a table. - Sara
  relevant: false
- id: t10-d31
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-02-13 16:00
  subject: "组会时间调整"
  text: |
    下周一的组会改到周三下午两点，地点仍在 2A-203 会议室，请大家准备好进度汇报。
  relevant: false
# ---------------------------------------------------------------- cad
- id: t10-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-02-09 17:00
  subject: "湿实验室危化品盘点"
  text: |
    通知：2月10日（周二）9:00–12:00 对湿实验室 E1d-F1-13 进行危化品盘点，期间禁止无关人员及设备进入。
    隔壁的湿实验室 E1d-F1-14 照常使用。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  window: [2026-02-10 09:00, 2026-02-10 12:00]
- id: t10-c02
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-02-10 18:00
  subject: "开水间除垢"
  text: |
    B区东头（E1b-F1-07 旁边）的开水间明天（周三）上午 8:00–11:00 除垢保养，暂停使用；
    E2 微型教室那边的开水间正常供水。
  relevant: true
  hard: ["-7"]
  window: [2026-02-11 08:00, 2026-02-11 11:00]
- id: t10-c03
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-09 10:00
  subject: "学术报告"
  text: |
    学术报告：《室内定位与语义地图》
    报告人：张伟 研究员
    时间：2月12日（周四）14:00–15:30
    地点：E1a-F1-01 报告厅
  relevant: false
- id: t10-c04
  map: cad
  category: crowd
  language: zh
  send_time: 2026-02-11 10:00
  subject: "全院大会"
  text: |
    本周五（2/13）9:00–11:00 在报告厅（363人）举行新学期全院大会，散场前后大厅人流量大，
    请配送机器人尽量避开大厅。
  relevant: true
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-02-13 09:00, 2026-02-13 11:00]
- id: t10-c05
  map: cad
  category: renovation
  language: zh
  send_time: 2026-02-09 11:00
  subject: "教学实验室更换实验台"
  text: |
    E1c-F1-05、E1c-F1-06 两间教学实验室更换实验台，2月11日 8:00 至 2月14日 17:00 封闭施工，
    请勿进入。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  window: [2026-02-11 08:00, 2026-02-14 17:00]
- id: t10-c18
  map: cad
  category: renovation
  language: zh
  send_time: 2026-02-10 10:00
  subject: "更正：施工房间"
  text: |
    更正：更换实验台的房间为 E1c-F1-04 和 E1c-F1-05，E1c-F1-06 不施工，正常使用。
    时间不变（2月11日 8:00 至 2月14日 17:00）。
  relevant: true
  hard: ["E1c-F1-04", "E1c-F1-05 教学实验室"]
  window: [2026-02-11 08:00, 2026-02-14 17:00]
  before: [t10-c05]
  lifted: ["E1c-F1-06 教学实验室"]
- id: t10-c06
  map: cad
  category: maintenance
  language: mixed
  send_time: 2026-02-10 09:00
  subject: "Dry labs ventilation check"
  text: |
    D区 dry labs 测试实验研究室（干）E1d-F1-03 ~ E1d-F1-06 通风系统检修 ventilation check，
    本周四 9:00–17:00，四间实验室全部关闭。湿实验室 (13/14) 不受影响。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  window: [2026-02-12 09:00, 2026-02-12 17:00]
- id: t10-c07
  map: cad
  category: end
  language: zh
  send_time: 2026-02-12 16:30
  subject: "通风检修进展"
  text: |
    干实验室通风检修进展：E1d-F1-03、E1d-F1-04 已完成，现在就可以进入；
    E1d-F1-05、E1d-F1-06 需要延长到明天（周五）中午12点。
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  window: [2026-02-12 16:30, 2026-02-13 12:00]
  before: [t10-c06]
  lifted: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）"]
- id: t10-c08
  map: cad
  category: network
  language: zh
  send_time: 2026-02-09 15:00
  subject: "微型教室更换无线AP"
  text: |
    E2 一层 E2-F1-08 到 E2-F1-12 这几间微型教室明晚（周二）19:00–23:00 更换无线AP，Wi-Fi 会断。
    其他微型教室不受影响。
  relevant: true
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室", "E2-F1-11", "E2-F1-12"]
  window: [2026-02-10 19:00, 2026-02-10 23:00]
- id: t10-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-09 11:30
  subject: "食堂春节供餐安排"
  text: |
    春节期间（2月15日–2月23日）一食堂正常供应早午餐，二食堂暂停营业。除夕当晚一食堂提供年夜饭，
    需提前在企业微信报名。
  relevant: false
- id: t10-c10
  map: cad
  category: security
  language: zh
  send_time: 2026-02-10 14:00
  subject: "阳台门禁故障"
  text: |
    B区阳台门禁故障，为安全起见阳台门已临时锁闭，恢复时间另行通知。
  relevant: true
  hard: ["阳台"]
  window: [2026-02-10 14:00, open]
- id: t10-c11
  map: cad
  category: end
  language: zh
  send_time: 2026-02-13 11:00
  subject: "阳台恢复开放"
  text: |
    阳台门禁已修好，即日起恢复开放。
  relevant: true
  before: [t10-c10]
  lifted: ["阳台"]
- id: t10-c12
  map: cad
  category: cleaning
  language: mixed
  send_time: 2026-02-11 13:00
  subject: "女卫生间 deep cleaning"
  text: |
    D区女卫生间（靠近办公室 E1d-F1-08）今天 14:00–15:00 deep cleaning 深度保洁，暂停使用。
    旁边的男卫生间照常开放。
  relevant: true
  hard: ["女卫生间"]
  window: [2026-02-11 14:00, 2026-02-11 15:00]
- id: t10-c13
  map: cad
  category: closure
  language: zh
  send_time: 2026-02-12 09:00
  subject: "会议室布置年会会场"
  text: |
    D区会议室今天下午布置年会会场，13:00 起封闭至晚上 21:00，期间请勿进入。
  relevant: true
  hard: ["会议室"]
  window: [2026-02-12 13:00, 2026-02-12 21:00]
- id: t10-c14
  map: cad
  category: foreign
  language: zh
  send_time: 2026-02-10 08:40
  subject: "物质学院电梯停运"
  text: |
    物质科学与技术学院（SPST）大楼一层货梯2月11日停运一天，请该楼师生改用客梯。
  relevant: false
- id: t10-c15
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-02-13 10:30
  subject: "淋浴间热水器故障"
  text: |
    淋浴间热水器故障，维修师傅正在处理，预计下午3点前修好，在此之前淋浴间暂停使用。
  relevant: true
  hard: ["淋浴"]
  window: [2026-02-13 10:30, 2026-02-13 15:00]
- id: t10-c16
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-12 14:00
  subject: "工会春节慰问品领取"
  text: |
    工会春节慰问品已到，请各位会员于2月13日（周五）前到 E1d-F1-10 办公室领取，领取时请签字。
  relevant: false
- id: t10-c17
  map: cad
  category: negative
  language: en
  send_time: 2026-02-11 16:00
  subject: "Window cleaning, south facade"
  text: |
    Window cleaners will work on the outside of the south facade on Thursday, in front of the offices
    E1d-F1-08 to E1d-F1-12. Nothing inside is closed; you may just see ropes outside your windows.
  relevant: false
- id: t10-c19
  map: cad
  category: maintenance
  language: mixed
  send_time: 2026-02-10 16:00
  subject: "停电检修 power cut"
  text: |
    ⚡ 停电检修 power cut
    今晚 22:00 – 明天凌晨 2:00
    理论与计算研究室 E1b-F1-07 和 E1b-F1-08 两间停电，请勿进入
    走廊照明正常
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2026-02-10 22:00, 2026-02-11 02:00]
- id: t10-c22
  map: cad
  category: end
  language: mixed
  send_time: 2026-02-11 00:40
  subject: "Update 00:40"
  text: |
    Update 00:40：E1b-F1-08 已提前恢复供电 ✅ 可以进了
    E1b-F1-07 还在检修，still closed until 2:00
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室"]
  window: [2026-02-11 00:40, 2026-02-11 02:00]
  before: [t10-c19]
  lifted: ["E1b-F1-08 理论与计算研究室"]
- id: t10-c20
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-12 11:20
  subject: "快递群消息"
  text: |
    @所有人 今天的顺丰和京东快递已经到了📦
    在一楼收发室，下班前来拿哈
  relevant: false
- id: t10-c21
  map: cad
  category: closure
  language: zh
  send_time: 2026-02-11 09:00
  subject: "补考考场"
  text: |
    期末补考：2月12日（周四）13:30–15:30 E2-F1-13、E2-F1-14 两间微型教室作为考场，考试期间禁止入内。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  window: [2026-02-12 13:30, 2026-02-12 15:30]
- id: t10-c23
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-13 15:00
  subject: "春节期间空调温度调整"
  text: |
    春节假期期间中央空调温度统一设定为20℃，如需加班的实验室请提前向物业报备。
  relevant: false
- id: t10-c24
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-02-14 07:30
  subject: "报告厅座椅清洗"
  text: |
    E1a-F1-01 报告厅今天 8:00–12:00 座椅清洗，报告厅关闭。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  window: [2026-02-14 08:00, 2026-02-14 12:00]
- id: t10-c25
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-02-13 18:00
  subject: "春节值班安排"
  text: |
    春节值班表已发到群文件，请值班老师按时到岗，值班室电话 2068 7777。
  relevant: false
