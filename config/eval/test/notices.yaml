# Blind test split: written without reading the rules. Do not tune on it.
# Conventions used by the writer (decided blind):
# - window: [start, end] in local time; "open" = until further notice / until repaired.
#   A notice without a start time starts at its send_time. "all day" = 00:00 to next day 00:00.
#   Recurring restrictions (e.g. every night Mon-Wed) get the outer span.
# - Stairs are never listed: the robot cannot take stairs, so a stairs-only notice is irrelevant.
# - Wi-Fi / network works in named areas are soft; crowds where people are asked to use other
#   routes are soft; wet floors, closures, construction and locked rooms are hard.
# - End notices are relevant (they change where the robot may drive), list what they lift and
#   any restriction that stays.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t-p01
  map: paper
  category: closure
  language: zh
  send_time: 2025-07-07 16:20
  subject: "1B-109 VIP会议室明日封闭"
  text: |
    各位老师、同学：
    因接待活动布场，B区一楼 VIP 会议室（1B-109）7月8日（周二）全天封闭，期间请勿进入。
    如需开会请改约 D 区 1D-101 会议室。谢谢配合！
    学院办公室
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-08 00:00, 2025-07-09 00:00]
- id: t-p02
  map: paper
  category: renovation
  language: mixed
  send_time: 2025-07-07 10:05
  subject: "【施工通知】D区二楼主走廊翻新 / Corridor renovation E1d 2F"
  text: |
    Dear all,
    D区二楼主走廊（电梯 E2-P3/E2-P4 出来的那段）将于 7月9日（周三）至 7月18日（周五）进行地面及吊顶翻新，
    施工期间该走廊全天封闭。Please plan your deliveries to the 2F D-sector offices before Wednesday.
    Sorry for the inconvenience.
    基建处 Facility Management
  relevant: true
  hard: [E1d-F2-COR-01]
  window: [2025-07-09 00:00, 2025-07-19 00:00]
- id: t-p03
  map: paper
  category: cleaning
  language: en
  send_time: 2025-07-10 11:00
  subject: "Floor waxing - ground floor lobby, Saturday evening"
  text: |
    Hello everyone,
    the cleaning contractor will strip and wax the floor of the main lobby on the ground floor
    (the entrance hall by the lifts) on Saturday 12 July from 18:00 to 23:00. The floor will be
    wet and slipery and the hall is closed durign that time. The side entrances of the B and
    D sectors stay open.
    Building Services
  relevant: true
  hard: [E1-F1-COR-01]
  window: [2025-07-12 18:00, 2025-07-12 23:00]
- id: t-p04
  map: paper
  category: crowd
  language: zh
  send_time: 2025-07-08 09:30
  subject: "夏令营开营仪式（一楼大厅）"
  text: |
    通知：2025 信息学院优秀大学生夏令营开营仪式将于 7月10日（周四）14:00-16:00 在一楼大厅举行，
    届时约 300 名营员聚集，大厅人流较大。请各位老师同学尽量绕行，经 B 区或 D 区侧门进出。
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-10 14:00, 2025-07-10 16:00]
- id: t-p05
  map: paper
  category: vertical
  language: en
  send_time: 2025-07-07 14:00
  subject: "Scheduled lift maintenance - D sector (E2-P3, E2-P4)"
  text: |
    Dear colleagues,
    the two passenger lifts in the D sector (E2-P3 and E2-P4) will be serviced on Wednesday
    9 July between 09:00 and 12:00 and cannot be used. The lifts in the lobby (E1-P1, E1-S1) and
    the B-sector lift E1-P2 are NOT affected.
    Thank you, Facilities
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-09 09:00, 2025-07-09 12:00]
- id: t-p06
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-08 17:45
  subject: "【物业通知】全楼电梯年检"
  text: |
    【物业通知】根据特种设备年检安排，7月11日（周五）8:30-11:30 信息学院1号楼全部电梯暂停运行，
    请需上下楼的师生走楼梯。给您带来不便，敬请谅解。
  relevant: true
  hard: [elevators]
  window: [2025-07-11 08:30, 2025-07-11 11:30]
- id: t-p07
  map: paper
  category: vertical
  language: en
  send_time: 2025-07-10 07:50
  subject: "D-sector lifts out of order"
  text: |
    Both lifts in the D sector (E2-P3 and E2-P4) are out of order since early this morning
    because of water in the shaft pit. Technicians are on their way. Until further notice please
    use the lifts in the lobby.
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-10 07:50, open]
- id: t-p08
  map: paper
  category: end
  language: zh
  send_time: 2025-07-10 15:30
  subject: "更新：E2-P3 已恢复"
  text: |
    更新：D区电梯 E2-P3 已修复，恢复运行；E2-P4 仍在维修，修好之前继续停用，请大家耐心等待。
  relevant: true
  hard: [E2-P4]
  window: [2025-07-10 15:30, open]
  before: [t-p07]
  lifted: [E2-P3]
- id: t-p09
  map: paper
  category: network
  language: mixed
  send_time: 2025-07-07 11:20
  subject: "IT Notice: B区一楼教室 AP 更换"
  text: |
    各位好，
    IT 将于 7月8日（周二）20:00-23:00 更换 B区一楼教室 1B-101、1B-103、1B-105、1B-107 的无线 AP，
    期间 eduroam / ShanghaiTech WiFi 信号中断。Wired network is not affected.
    —— 信息中心 IT Service Desk
  relevant: true
  soft: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2025-07-08 20:00, 2025-07-08 23:00]
- id: t-p10
  map: paper
  category: security
  language: en
  send_time: 2025-07-07 09:40
  subject: "Access restriction - Mars Lab 1D-105"
  text: |
    Effective immediately, the Mars Lab test room 1D-105 (ground floor, D sector) is a restricted
    area while the new laser equipment is being calibrated. Badge access only; visitors, delivery
    staff and delivery robots must not enter until further notice. The lab's second-floor room
    1D-205 is not affected.
    -- Lab safety officer
  relevant: true
  hard: [E1d-F1-13]
  window: [2025-07-07 09:40, open]
- id: t-p11
  map: paper
  category: closure
  language: zh
  send_time: 2025-07-08 12:00
  subject: "补考考场安排"
  text: |
    7月9日（周三）8:00-12:00 期末补考在 1B-101 至 1B-105 举行，考试期间上述房间禁止无关人员进入，
    请勿在门口逗留、喧哗。教务处
  relevant: true
  hard: [E1b-F1-08, E1b-F1-02, E1b-F1-09, E1b-F1-03, E1b-F1-10]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: t-p12
  map: paper
  category: maintenance
  language: en
  send_time: 2025-07-08 16:00
  subject: "Pest control - even-numbered rooms, B sector ground floor"
  text: |
    Pest control will treat all even-numbered rooms on the ground floor of the B sector
    (1B-102 up to 1B-112) on Thursday 10 July, 13:00-17:00. Please keep the doors closed and do
    not enter these rooms during the treatment and for one hour afterwards.
  relevant: true
  hard: [E1b-F1-02, E1b-F1-03, E1b-F1-04, E1b-F1-05, E1b-F1-06, E1b-F1-07]
  window: [2025-07-10 13:00, 2025-07-10 18:00]
- id: t-p13
  map: paper
  category: renovation
  language: mixed
  send_time: 2025-07-07 08:30
  subject: "Waterproofing works on the 2F balconies / 二楼阳台防水施工"
  text: |
    The balconies of the second floor will get a new waterproof layer this week (7-13 July).
    施工期间禁止进入二楼阳台。一楼阳台不受影响。
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-07-07 08:30, 2025-07-14 00:00]
- id: t-p14
  map: paper
  category: weather
  language: en
  send_time: 2025-07-08 18:00
  subject: "Typhoon Danas - outdoor areas closed"
  text: |
    Due to typhoon Danas the Shanghai Meteorological Service has issued an orange warning.
    From Wednesday 9 July 12:00 all outdoor areas around the SIST building are closed and the
    external doors will be locked until further notice. Please stay indoors.
  relevant: true
  hard: [outdoor]
  window: [2025-07-09 12:00, open]
- id: t-p15
  map: paper
  category: weather
  language: zh
  send_time: 2025-07-07 07:30
  subject: "高温天气提醒"
  text: |
    气象台发布高温橙色预警，本周最高气温 38°C。请大家减少午间外出，多喝水，注意防暑。
    办公室空调请设定在 26°C 以上，节约用电。
  relevant: false
- id: t-p16
  map: paper
  category: security
  language: mixed
  send_time: 2025-07-08 10:00
  subject: "【消防演习 Fire Drill】7月10日 C区"
  text: |
    【消防演习 Fire Drill】
    7月10日（周四）10:00-10:30 信息学院1号楼 C 区举行消防疏散演习。
    演习期间全楼电梯停止使用 (all lifts stopped)，请走楼梯疏散到室外集合点。
    C区一、二楼走廊届时人员密集，请勿在走廊停留或推车通过。
    保卫处 Security Office
  relevant: true
  hard: [elevators]
  soft: [E1c-F1-COR-01, E1c-F1-COR-02, E1c-F1-COR-03, E1c-F2-COR-01, E1c-F2-COR-02, E1c-F2-COR-03]
  window: [2025-07-10 10:00, 2025-07-10 10:30]
- id: t-p17
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 12:00
  subject: "Seminar: Long-term SLAM in the wild"
  text: |
    Seminar: Long-term SLAM in the wild
    Thu 10 July, 15:00, meeting room 1D-101
    Speaker: Dr. Li Wei (TU Munich)
    Coffee and snacks after the talk. All welcome!
  relevant: false
- id: t-p18
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 08:00
  subject: "第二食堂本周菜单"
  text: |
    第二食堂本周菜单：
    周一 红烧肉、番茄炒蛋；周二 宫保鸡丁、清炒时蔬；周三 糖醋排骨；周四 麻婆豆腐；周五 鱼香肉丝。
    素食窗口每天供应。
  relevant: false
- id: t-p19
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-08 09:10
  subject: "Reminder: timesheets and travel reimbursement"
  text: |
    Dear all, please submit your June timesheets and travel reimbursement forms to HR (Ms. Zhou,
    admin office) by Friday 11 July. Late forms will be processed next month. Best, HR
  relevant: false
- id: t-p20
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-09 13:00
  subject: "邮箱密码到期提醒"
  text: |
    您的邮箱密码即将过期，请于 7月15日前登录统一身份认证平台重置密码。
    信息中心不会通过邮件索要密码，请勿点击陌生链接。
  relevant: false
- id: t-p21
  map: paper
  category: foreign
  language: zh
  send_time: 2025-07-07 15:00
  subject: "生命学院 B1 停车场施工"
  text: |
    生命学院（SLST）大楼 B1 停车场 7月8日至7月20日 施工封闭，请改停 P2 停车场。
  relevant: false
- id: t-p22
  map: paper
  category: time
  language: en
  send_time: 2025-07-09 15:00
  subject: "Night works - rear corridor of the 1D-103 office suite"
  text: |
    Cable pulling in the rear corridor that serves offices 1D-103.A to 1D-103.E (ground floor,
    D sector) from Friday 11 July 22:00 until Saturday 12 July 06:00. The corridor will be
    blocked with cable drums during that time.
  relevant: true
  hard: [E1d-F1-COR-03]
  window: [2025-07-11 22:00, 2025-07-12 06:00]
- id: t-p23
  map: paper
  category: negative
  language: zh
  send_time: 2025-07-07 13:10
  subject: "B区一楼主走廊地面维修"
  text: |
    7月8日（周二）9:00-11:00 B区一楼主走廊地面破损维修，期间封闭。
    B区二楼及一楼大厅不受影响，照常通行。
  relevant: true
  hard: [E1b-F1-COR-01]
  window: [2025-07-08 09:00, 2025-07-08 11:00]
- id: t-p24
  map: paper
  category: renovation
  language: en
  send_time: 2025-07-11 17:00
  subject: "SIST Weekly - 11 July"
  text: |
    SIST Weekly, 11 July
    1) Congratulations to the Mars Lab for the best paper award at ICRA!
    2) Renovation: meeting room 1D-201 (2nd floor, D sector) will be closed for renovation from
       Monday 14 July for two weeks, until Friday 25 July. Please book 1D-101 instead.
    3) Summer BBQ: Friday 18 July, 18:00, at the staff canteen terrace. Sign up with Ms. Zhou.
    4) There is a new coffee machine in the 2F lobby. Enjoy!
  relevant: true
  hard: [E1d-F2-07]
  window: [2025-07-14 00:00, 2025-07-26 00:00]
- id: t-p25
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-07-09 10:12
  subject: "群消息"
  text: |
    @所有人 1D-104 的门禁坏了，门现在打不开，物业说下午派人来修，修好之前大家先别往里送东西了🙏
  relevant: true
  hard: [E1d-F1-04]
  window: [2025-07-09 10:12, open]
- id: t-p26
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-10 09:00
  subject: "P2停车场周末重新划线"
  text: |
    P2 停车场本周六（7月12日）重新划线，当天请勿在 P2 停车，可临时停放在 P3。
  relevant: false
- id: t-p27
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-11 18:00
  subject: "SIST Newsletter 第27期"
  text: |
    SIST Newsletter 第27期
    1. 祝贺 Prof. Kneip 团队获得 IROS 2025 best student paper finalist！
    2. 暑期图书馆开放时间调整为 9:00-21:00。
    3. 学院羽毛球比赛 (badminton tournament) 报名截止 7月18日，地点：体育馆。
    4. 新生 orientation 志愿者招募中，欢迎报名。
  relevant: false
# ---------------------------------------------------------------- utm
- id: t-u01
  map: utm
  category: closure
  language: en
  send_time: 2025-07-07 17:30
  subject: "C-sector ground floor corridor closed on Tuesday"
  text: |
    Due to ceiling repairs after last week's leak, the main corridor of the C sector on the
    ground floor (in front of teaching labs 1A-101 to 1A-111) will be closed on Tuesday 8 July
    from 07:00 to 19:00. Please plan deliveries to these labs for another day.
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-07-08 07:00, 2025-07-08 19:00]
- id: t-u02
  map: utm
  category: renovation
  language: zh
  send_time: 2025-07-07 09:00
  subject: "C区二楼实验室装修通知"
  text: |
    通知：C区二楼教学实验室 1A-201、1A-203、1A-205 自即日起进行装修改造，预计 7月25日完工，
    施工期间禁止入内。1A-207、1A-209 正常上课。
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  window: [2025-07-07 09:00, 2025-07-26 00:00]
- id: t-u03
  map: utm
  category: cleaning
  language: mixed
  send_time: 2025-07-08 16:40
  subject: "保洁通知 Floor waxing D区一楼主走廊"
  text: |
    各位老师：D区一楼主走廊（E1d-F1-COR-01）定于 7月9日（周三）19:00-22:00 打蜡 (floor waxing)，
    地面湿滑，期间禁止通行。Thanks!
    物业保洁部
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-09 19:00, 2025-07-09 22:00]
- id: t-u04
  map: utm
  category: end
  language: mixed
  send_time: 2025-07-09 21:10
  subject: "D区一楼走廊已恢复通行"
  text: |
    打蜡提前完成，D区一楼主走廊 is open again，可以正常通行了。
  relevant: true
  before: [t-u03]
  lifted: [E1d-F1-COR-01]
- id: t-u05
  map: utm
  category: crowd
  language: en
  send_time: 2025-07-08 11:00
  subject: "Career fair in the lobby, Thursday"
  text: |
    The SIST summer career fair takes place in the ground-floor lobby on Thursday 10 July from
    09:00 to 17:00. About 40 company booths will be set up and we expect heavy foot trafic.
    If you can, please avoid passing through the lobby during the fair; the B-sector and
    D-sector side entrances are open as usual.
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-10 09:00, 2025-07-10 17:00]
- id: t-u06
  map: utm
  category: vertical
  language: mixed
  send_time: 2025-07-09 08:45
  subject: "E1-P1 电梯故障停用"
  text: |
    大厅的 E1-P1 电梯今早卡门，已报修，维修完成前停用。
    Please use E1-S1 next to it or the B-sector lift E1-P2.
    物业
  relevant: true
  hard: [E1-P1]
  window: [2025-07-09 08:45, open]
- id: t-u07
  map: utm
  category: end
  language: en
  send_time: 2025-07-09 16:20
  subject: "E1-P1 back in service"
  text: |
    The lobby lift E1-P1 has been repaired and is back in service. Thanks for your patience.
  relevant: true
  before: [t-u06]
  lifted: [E1-P1]
- id: t-u08
  map: utm
  category: network
  language: en
  send_time: 2025-07-10 10:00
  subject: "Network upgrade - 1D-203 office suite, Monday"
  text: |
    On Monday 14 July from 08:00 to 12:00 the network switches serving the office suite 1D-203
    (rooms 1D-203.A to 1D-203.E, second floor, D sector) will be replaced. Wi-Fi and wired network
    in these rooms will be unavailable during that time.
    IT Service Desk
  relevant: true
  soft: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2025-07-14 08:00, 2025-07-14 12:00]
- id: t-u09
  map: utm
  category: network
  language: zh
  send_time: 2025-07-08 14:00
  subject: "无线网络割接通知"
  text: |
    信息中心将于 7月9日（周三）23:00 至 7月10日（周四）02:00 对1号楼一楼大厅及 B区一楼主走廊的无线网络进行割接，
    期间 WiFi 中断，有线网络不受影响。
  relevant: true
  soft: [E1-F1-COR-01, E1b-F1-COR-01]
  window: [2025-07-09 23:00, 2025-07-10 02:00]
- id: t-u10
  map: utm
  category: security
  language: zh
  send_time: 2025-07-10 18:00
  subject: "重要来访安保管控"
  text: |
    因重要外宾来访，7月11日（周五）9:00-12:00 B区二楼 VIP 会议室（1B-209）实行安保管控，
    除工作人员外任何人员及设备（含送货机器人）不得进入；B区二楼走廊请尽量避让，保持通畅。
    保卫处
  relevant: true
  hard: [E1b-F2-12]
  soft: [E1b-F2-COR-01]
  window: [2025-07-11 09:00, 2025-07-11 12:00]
- id: t-u11
  map: utm
  category: maintenance
  language: en
  send_time: 2025-07-09 12:00
  subject: "Power shutdown - D sector, 2nd floor, Saturday"
  text: |
    Because of switchgear replacement the entire D sector on the second floor will be without
    power on Saturday 12 July from 08:00 to 18:00. Lights, access control and automatic doors
    will be off. Please do not enter the D sector 2F during this time; the first floor is not
    affected.
  relevant: true
  hard: [E1d-F2]
  window: [2025-07-12 08:00, 2025-07-12 18:00]
- id: t-u12
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-07 10:00
  subject: "Parking permits 2025/26"
  text: |
    Parking permits for the 2025/26 academic year can be renewed online from 14 July.
    Please bring your car registration to the security office if your plate number changed.
  relevant: false
- id: t-u13
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-08 08:30
  subject: "学术报告：Learning-based locomotion"
  text: |
    学术报告：7月9日（周三）14:00，1A-106 机器人训练实验室。
    报告人：张教授；题目：Learning-based locomotion。欢迎参加！
  relevant: false
- id: t-u14
  map: utm
  category: foreign
  language: en
  send_time: 2025-07-09 09:00
  subject: "Library lift out of service"
  text: |
    The lift in the north wing of the library building is out of service until 18 July.
    Please use the stairs or the lift in the south wing of the library.
  relevant: false
- id: t-u15
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-10 12:00
  subject: "【通知】暑期 shuttle bus 时刻表调整"
  text: |
    各位师生：自 7月14日起暑期校车 (shuttle bus) 改为每 30 分钟一班，首班 7:30，末班 21:00，
    详见附件 timetable。
  relevant: false
- id: t-u16
  map: utm
  category: service
  language: en
  send_time: 2025-07-09 09:15
  subject: "Furniture delivery to 1B-206 / 1B-208 on Thursday"
  text: |
    New desks will be delivered to offices 1B-206 (Fujing Xie) and 1B-208 on Thursday 10 July
    between 13:00 and 16:00. During the delivery, pallets will partly block the B-sector corridor
    on the second floor - please try to avoid it. Old furniture will be collected from the
    second-floor lobby by the lifts, which stays open.
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-07-10 13:00, 2025-07-10 16:00]
- id: t-u17
  map: utm
  category: time
  language: zh
  send_time: 2025-07-07 10:30
  subject: "B区一楼卫生间走廊夜间管道检修"
  text: |
    本周一至周三（7月7日-7月9日）每晚 22:00 至次日 06:00，B区一楼卫生间那段走廊（E1b-F1-COR-03）进行管道检修，
    夜间封闭，白天正常通行。
  relevant: true
  hard: [E1b-F1-COR-03]
  window: [2025-07-07 22:00, 2025-07-10 06:00]
- id: t-u18
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 15:00
  subject: "All-hands meeting Friday"
  text: |
    Reminder: the quarterly all-hands meeting is on Friday 11 July at 16:00 in meeting room 1D-201.
    Agenda attached. Please be on time.
  relevant: false
- id: t-u19
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-07-08 08:00
  subject: "卫生间深度清洁"
  text: |
    今天（7月8日）14:00-15:00 C区一楼卫生间（E1c-F1-WR、E1c-F1-MR）深度清洁，暂停使用；
    清洁车会停在卫生间外面的小走廊，请尽量不要经过。
  relevant: true
  hard: [E1c-F1-WR, E1c-F1-MR]
  soft: [E1c-F1-COR-03]
  window: [2025-07-08 14:00, 2025-07-08 15:00]
- id: t-u20
  map: utm
  category: negative
  language: en
  send_time: 2025-07-07 18:00
  subject: "Drilling noise from the SPST construction site"
  text: |
    Heads-up: there will be loud drilling at the SPST construction site next door on Tuesday.
    The SIST building itself is not affected: all corridors, lifts and entrances are open as usual.
  relevant: false
- id: t-u21
  map: utm
  category: renovation
  language: en
  send_time: 2025-07-11 10:00
  subject: "Closure of the D-sector ground-floor main corridor, 14 July - 1 August"
  text: |
    From Monday 14 July to Friday 1 August the main corridor of the D sector on the ground floor
    will be closed for floor replacement. The D-sector offices can be reached via the D-sector
    side door from outside (use the outdoor path around the building) and the rear corridor.
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-14 00:00, 2025-08-02 00:00]
- id: t-u22
  map: utm
  category: vertical
  language: zh
  send_time: 2025-07-07 16:00
  subject: "B区楼梯扶手更换"
  text: |
    B区楼梯 E1-ST-05、E1-ST-06 扶手更换，7月8日-7月9日暂停使用，请走 C 区楼梯或乘电梯。
  relevant: false
# ---------------------------------------------------------------- demo
- id: t-d01
  map: demo
  category: closure
  language: en
  send_time: 2025-07-07 15:00
  subject: "Main hall closed Tuesday morning"
  text: |
    The main hall (lobby 1B-100) will be closed on Tuesday 8 July from 07:00 to 10:00 for the
    set-up of the exhibition. Please enter the building through the A-sector or C-sector doors.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2025-07-08 07:00, 2025-07-08 10:00]
- id: t-d02
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-07 12:00
  subject: "Wartung Aufzug E1"
  text: |
    Liebe Kolleginnen und Kollegen,
    am Mittwoch, 9. Juli, ist der Aufzug E1 von 8 bis 12 Uhr wegen Wartungsarbeiten ausser Betrieb.
    Aufzug E2 steht wie gewohnt zur Verfuegung.
    Viele Gruesse, Haustechnik
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: t-d03
  map: demo
  category: end
  language: de
  send_time: 2025-07-09 10:40
  subject: "Aufzug E1 wieder in Betrieb"
  text: |
    Die Wartung ist früher fertig geworden - Aufzug E1 fährt wieder. Danke für Ihre Geduld!
  relevant: true
  before: [t-d02]
  lifted: [SB-E1-F1, SB-E1-F2]
- id: t-d04
  map: demo
  category: renovation
  language: de
  send_time: 2025-07-10 09:00
  subject: "Renovierung Räume 2C-201 bis 2C-205"
  text: |
    Von Montag, 14. Juli, bis Freitag, 18. Juli, werden die Räume 2C-201 bis 2C-205 im 2. OG
    (Sektor C) renoviert. Die Räume sind in dieser Zeit gesperrt. Der Flur bleibt begehbar.
  relevant: true
  hard: [SBc-F2-01, SBc-F2-02, SBc-F2-03, SBc-F2-04, SBc-F2-05]
  window: [2025-07-14 00:00, 2025-07-19 00:00]
- id: t-d05
  map: demo
  category: cleaning
  language: de
  send_time: 2025-07-07 13:00
  subject: "Bodenreinigung Flur Sektor A (EG)"
  text: |
    Heute von 17 bis 19 Uhr wird der Flur im Sektor A im Erdgeschoss nass gereinigt.
    Rutschgefahr - bitte nicht betreten.
  relevant: true
  hard: [SBa-F1-COR]
  window: [2025-07-07 17:00, 2025-07-07 19:00]
- id: t-d06
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-08 10:00
  subject: "Betriebsausflug am 18. Juli"
  text: |
    Hallo zusammen, unser Betriebsausflug findet am Freitag, 18. Juli statt. Bitte meldet euch
    bis Mittwoch bei Clara Dubois (2A-204) an. Es gibt Kaffee und Kuchen!
  relevant: false
- id: t-d07
  map: demo
  category: vertical
  language: zh
  send_time: 2025-07-08 17:00
  subject: "电梯例行保养"
  text: |
    各位同事：7月10日（周四）6:00-8:00 大楼所有电梯进行例行保养，暂停使用。
  relevant: true
  hard: [elevators]
  window: [2025-07-10 06:00, 2025-07-10 08:00]
- id: t-d08
  map: demo
  category: network
  language: mixed
  send_time: 2025-07-07 18:30
  subject: "Server room 1B-190 upgrade / B区一楼 WiFi 中断"
  text: |
    Hi all，明天（7月8日）12:00-13:00 我们会升级一楼 server room 1B-190 的核心交换机。
    期间 B区一楼 WiFi 会中断 about one hour。机房施工，闲人免进。
    —— IT
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1]
  window: [2025-07-08 12:00, 2025-07-08 13:00]
- id: t-d09
  map: demo
  category: crowd
  language: en
  send_time: 2025-07-09 09:00
  subject: "Open Lab Day - Thursday afternoon"
  text: |
    On Thursday 10 July from 14:00 to 17:00 the robotics lab (1C-102) and the computer vison
    lab (1C-106) open their doors to visitors. The ground-floor corridor of sector C will be
    busy - please use other routes if you can.
  relevant: true
  soft: [SBc-F1-COR, SBc-F1-02, SBc-F1-06]
  window: [2025-07-10 14:00, 2025-07-10 17:00]
- id: t-d10
  map: demo
  category: security
  language: zh
  send_time: 2025-07-08 10:00
  subject: "2C-206 门禁升级"
  text: |
    通知：二楼人机交互实验室（2C-206）自 7月9日起更换门禁系统，需刷卡进入，机器人和访客暂时无法进入，
    恢复时间另行通知。
  relevant: true
  hard: [SBc-F2-06]
  window: [2025-07-09 00:00, open]
- id: t-d11
  map: demo
  category: weather
  language: en
  send_time: 2025-07-11 07:15
  subject: "Flooding - outdoor paths closed today"
  text: |
    After last night's heavy rain the paths around the building are flooded, especially at the
    A-sector exit. All outdoor paths are closed today until 18:00. Please stay inside the building.
  relevant: true
  hard: [outdoor]
  window: [2025-07-11 07:15, 2025-07-11 18:00]
- id: t-d12
  map: demo
  category: weather
  language: de
  send_time: 2025-07-07 08:00
  subject: "Hitzewarnung"
  text: |
    Hitzewarnung für diese Woche: Bitte halten Sie tagsüber die Fenster geschlossen und trinken
    Sie ausreichend Wasser.
  relevant: false
- id: t-d13
  map: demo
  category: vertical
  language: zh
  send_time: 2025-07-10 08:30
  subject: "电梯 E1、E2 停用"
  text: |
    因配电房故障，大楼两部电梯（E1、E2）目前均停用，维修完成前请走楼梯。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2, SB-E2-F1, SB-E2-F2]
  window: [2025-07-10 08:30, open]
- id: t-d14
  map: demo
  category: end
  language: zh
  send_time: 2025-07-10 14:00
  subject: "更新：E2 电梯已恢复"
  text: |
    更新：E2 电梯已恢复运行；E1 仍在维修，修好前继续停用。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-07-10 14:00, open]
  before: [t-d13]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t-d15
  map: demo
  category: renovation
  language: en
  send_time: 2025-07-11 12:00
  subject: "Washrooms on the 2nd floor closed 14-16 July"
  text: |
    All washrooms on the second floor (sectors A, B and C) will be closed from Monday 14 July to
    Wednesday 16 July for pipe renovation. Please use the ground-floor washrooms.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  window: [2025-07-14 00:00, 2025-07-17 00:00]
- id: t-d16
  map: demo
  category: time
  language: zh
  send_time: 2025-07-09 16:00
  subject: "A区一楼走廊夜间更换灯具"
  text: |
    7月11日（周五）23:00 至 7月12日（周六）5:00，A区一楼走廊更换灯具并搭设脚手架，期间禁止通行。
  relevant: true
  hard: [SBa-F1-COR]
  window: [2025-07-11 23:00, 2025-07-12 05:00]
- id: t-d17
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-08 11:40
  subject: "厨房咖啡机坏了"
  text: |
    厨房（1C-108）的咖啡机坏了，已报修，这两天大家先自带咖啡哈 ☕
  relevant: false
- id: t-d18
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-07 09:30
  subject: "Guest lecture: Safe human-robot interaction"
  text: |
    Guest lecture by Dr. Elif Yilmaz: "Safe human-robot interaction".
    Wednesday 9 July, 10:00, classroom 1A-108. Everyone is welcome.
  relevant: false
- id: t-d19
  map: demo
  category: foreign
  language: de
  send_time: 2025-07-07 14:30
  subject: "Sperrung Tiefgarage Gebäude Nord"
  text: |
    Die Tiefgarage im Gebäude Nord ist vom 8. bis 10. Juli wegen Bauarbeiten gesperrt.
    Bitte nutzen Sie den Parkplatz P1.
  relevant: false
- id: t-d20
  map: demo
  category: negative
  language: mixed
  send_time: 2025-07-08 09:00
  subject: "2B-207 搬家"
  text: |
    Embedded systems lab 2B-207 本周四（7月10日）9:00-17:00 搬家，搬家期间实验室不要进；
    B区二楼走廊会堆放纸箱，请尽量绕开。A区和C区 not affected。
  relevant: true
  hard: [SBb-F2-07]
  soft: [SBb-F2-COR]
  window: [2025-07-10 09:00, 2025-07-10 17:00]
- id: t-d21
  map: demo
  category: network
  language: de
  send_time: 2025-07-09 11:00
  subject: "Wartung Serverraum 2B-290 - WLAN-Störung"
  text: |
    Am Donnerstag, 10. Juli, wird der Serverraum 2B-290 gewartet. Zwischen 9 und 11 Uhr ist das
    WLAN im 2. OG, Sektor B, gestoert.
  relevant: true
  soft: [SBb-F2]
  window: [2025-07-10 09:00, 2025-07-10 11:00]
- id: t-d22
  map: demo
  category: closure
  language: zh
  send_time: 2025-07-10 17:00
  subject: "二楼C区周六封闭"
  text: |
    7月12日（周六）全天，二楼 C 区进行消防设施检测，整个区域封闭；A区、B区照常开放。
  relevant: true
  hard: [SBc-F2]
  window: [2025-07-12 00:00, 2025-07-13 00:00]
- id: t-d23
  map: demo
  category: service
  language: en
  send_time: 2025-07-07 11:00
  subject: "Repainting of office 1B-102 - mail held in 1B-103"
  text: |
    Mei Chen's ground-floor office 1B-102 will be repainted on Tuesday and Wednesday (8-9 July).
    Please do not enter. Mail and parcels for her will be held in meeting room 1B-103 next door.
  relevant: true
  hard: [SBb-F1-02]
  window: [2025-07-08 00:00, 2025-07-10 00:00]
- id: t-d24
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-09 08:00
  subject: "Neue Passwortrichtlinie"
  text: |
    Ab 1. August müssen Passwörter mindestens 14 Zeichen lang sein. Bitte ändern Sie Ihr
    Passwort rechtzeitig im Self-Service-Portal. Ihr IT-Team
  relevant: false
- id: t-d25
  map: demo
  category: closure
  language: mixed
  send_time: 2025-07-10 16:30
  subject: "SBb-F1-COR ceiling repair 周五下午"
  text: |
    Friday 11 July 13:00-17:00 B区一楼主走廊吊顶维修，corridor closed。
    往返 A 区和 C 区请走室外 (outdoor path between the A and C entrances) 或者走二楼。
  relevant: true
  hard: [SBb-F1-COR]
  window: [2025-07-11 13:00, 2025-07-11 17:00]
- id: t-d26
  map: demo
  category: vertical
  language: zh
  send_time: 2025-07-07 17:20
  subject: "C区楼梯间粉刷"
  text: |
    7月8日（周二）C区楼梯间墙面粉刷，暂停使用，请走 A 区楼梯或乘电梯。
  relevant: false
# ---------------------------------------------------------------- cad
- id: t-c01
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-07 15:30
  subject: "报告厅暂停开放"
  text: |
    各位老师同学：E1a-F1-01 报告厅（363人）7月8日（周二）全天布场，暂停开放，请勿进入。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  window: [2025-07-08 00:00, 2025-07-09 00:00]
- id: t-c02
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-07 09:30
  subject: "B区一楼走廊打蜡"
  text: |
    保洁通知：7月8日（周二）18:00-21:00 对 E1b 一楼走廊（E1b-F1-04 ~ E1b-F1-12 门口这条）进行打蜡，
    地面湿滑，期间禁止通行。
  relevant: true
  hard: [room_248]
  window: [2025-07-08 18:00, 2025-07-08 21:00]
- id: t-c03
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-08 17:20
  subject: "开水间热水器维修"
  text: |
    明天（7月9日）上午 8:00-12:00，B区理论与计算研究室旁边的开水间更换热水器，暂停使用。
    E2 那边的开水间正常供水。
  relevant: true
  hard: ["-7"]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: t-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2025-07-10 10:00
  subject: "湿实验室 renovation 7/14-7/25"
  text: |
    Dear all，测试实验研究室（湿）E1d-F1-13 和 E1d-F1-14 will be renovated from 14 July to 25 July（通风柜改造）。
    施工期间两间实验室封闭，please move your samples out by Friday.
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  window: [2025-07-14 00:00, 2025-07-26 00:00]
- id: t-c05
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-07 18:00
  subject: "E2客梯电梯厅围挡施工"
  text: |
    E2 客梯（E2-F1-01）7月8日至7月11日更换电梯，电梯厅及门厅设置围挡，禁止通行。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2025-07-08 00:00, 2025-07-12 00:00]
- id: t-c06
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-08 12:00
  subject: "毕业典礼 大厅人流提醒"
  text: |
    7月9日（周三）13:30-15:00 报告厅举行研究生毕业典礼，一楼大厅（电梯厅一带）人员密集，请大家尽量饶行。
  relevant: true
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2025-07-09 13:30, 2025-07-09 15:00]
- id: t-c07
  map: cad
  category: network
  language: zh
  send_time: 2025-07-07 16:00
  subject: "E2 微型教室无线网改造"
  text: |
    信息中心将于 7月8日-7月9日 每天 9:00-17:00 对 E2-F1-04 至 E2-F1-18 房间进行无线网络改造，
    期间上述房间 WiFi 不稳定，请提前下载好上课资料。
  relevant: true
  soft: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室", "E2-F1-08 微型教室",
         "E2-F1-09 微型教室", "E2-F1-10 微型教室", "E2-F1-11", "E2-F1-12", "E2-F1-13 微型教室",
         "E2-F1-14 微型教室", "E2-F1-15 空调机房", "E2-F1-16 微型教室", "E2-F1-17 微型教室",
         "E2-F1-18 微型教室"]
  window: [2025-07-08 09:00, 2025-07-09 17:00]
- id: t-c08
  map: cad
  category: security
  language: zh
  send_time: 2025-07-09 11:30
  subject: "阳台禁止进入"
  text: |
    安全提示：阳台栏杆松动，即日起禁止进入，修复后另行通知。
  relevant: true
  hard: [阳台]
  window: [2025-07-09 11:30, open]
- id: t-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-08 10:30
  subject: "电路实验课调整"
  text: |
    E1c-F1-05 教学实验室周三下午的电路实验课调至 E1c-F1-06 上课，请同学们相互转告。
  relevant: false
- id: t-c10
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-09 09:00
  subject: "食堂通知"
  text: |
    食堂通知：本周五晚餐提前至 17:00 开始供应，18:30 结束。
  relevant: false
- id: t-c11
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-07 11:00
  subject: "物质学院3号楼大厅封闭"
  text: |
    物质学院（SPST）3号楼一楼大厅 7月8日-7月10日封闭施工，请从侧门进出。
  relevant: false
- id: t-c12
  map: cad
  category: end
  language: mixed
  send_time: 2025-07-11 10:00
  subject: "阳台已恢复开放 balcony reopened"
  text: |
    栏杆已经修好并通过验收，balcony is open again. 谢谢大家配合！
  relevant: true
  before: [t-c08]
  lifted: [阳台]
- id: t-c13
  map: cad
  category: time
  language: zh
  send_time: 2025-07-09 09:00
  subject: "干实验室夜间断电检修"
  text: |
    7月10日（周四）22:00 至 7月11日（周五）06:00，测试实验研究室（干）E1d-F1-03、E1d-F1-04、E1d-F1-05、E1d-F1-06
    断电检修，期间禁止入内。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）",
         "E1d-F1-06 测试实验研究室（干）"]
  window: [2025-07-10 22:00, 2025-07-11 06:00]
- id: t-c14
  map: cad
  category: negative
  language: zh
  send_time: 2025-07-07 17:00
  subject: "淋浴间及残卫管道维修"
  text: |
    7月8日（周二）8:00-12:00 淋浴间及残卫（清洁间）管道维修，暂停使用。男、女卫生间正常使用，不受影响。
  relevant: true
  hard: [淋浴, "残卫 清洁间"]
  window: [2025-07-08 08:00, 2025-07-08 12:00]
- id: t-c15
  map: cad
  category: closure
  language: en
  send_time: 2025-07-10 08:20
  subject: "Meeting room closed today (carpet)"
  text: |
    The small meeting room next to the air-conditioning plant room E1d-F1-02 is closed today
    until 17:00 for carpet replacement. Please book another room.
  relevant: true
  hard: [会议室]
  window: [2025-07-10 08:20, 2025-07-10 17:00]
- id: t-c16
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-11 12:30
  subject: "E2开水间停水"
  text: |
    E2 电梯厅那边的开水间今天下午停水检修，13:00-17:00 暂停使用，打水请去 B 区。
  relevant: true
  hard: ["-1"]
  window: [2025-07-11 13:00, 2025-07-11 17:00]
- id: t-c17
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-08 14:00
  subject: "年度考核表提交"
  text: |
    请各位老师于 7月11日前将年度考核表提交至人事处（行政楼 3 楼）。
  relevant: false
- id: t-c18
  map: cad
  category: renovation
  language: mixed
  send_time: 2025-07-08 15:00
  subject: "走道改造 / please use 通道 M1528"
  text: |
    7月9日-7月11日，E1c-F1-03 和 E1c-F1-07 之间的那段走道改造，封闭施工。
    去 E1c-F1-01 请改走 通道 M1528 (use passage M1528 instead)。
  relevant: true
  hard: ["走道 教学实验室"]
  window: [2025-07-09 00:00, 2025-07-12 00:00]
- id: t-c19
  map: cad
  category: weather
  language: zh
  send_time: 2025-07-08 19:00
  subject: "台风“丹娜丝”防御通知"
  text: |
    受台风“丹娜丝”影响，7月9日（周三）全天阳台关闭，请关好门窗，阳台上的物品请及时收回。
  relevant: true
  hard: [阳台]
  window: [2025-07-09 00:00, 2025-07-10 00:00]
- id: t-c20
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-10 10:30
  subject: "E2走廊保洁拖地"
  text: |
    周五（7月11日）12:00-13:30 微型教室那条 E2 走廊保洁拖地，地面湿滑，请暂时不要通行。
  relevant: true
  hard: ["微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏"]
  window: [2025-07-11 12:00, 2025-07-11 13:30]
- id: t-c21
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-07-09 10:00
  subject: "VPN certificates expire on 31 July"
  text: |
    IT Service: VPN client certificates expire on 31 July. Please renew yours via the
    self-service portal before then.
  relevant: false
- id: t-c22
  map: cad
  category: maintenance
  language: mixed
  send_time: 2025-07-09 14:00
  subject: "空调机房 E1d-F1-02 检修"
  text: |
    7/10 全天 E1d-F1-02 空调机房检修 (AC maintenance)，机房内有高压设备，非工作人员禁止进入。
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  window: [2025-07-10 00:00, 2025-07-11 00:00]
- id: t-c23
  map: cad
  category: service
  language: zh
  send_time: 2025-07-10 16:00
  subject: "保密评审 禁止入内"
  text: |
    7月11日（周五）9:00-17:30，E1b-F1-07、E1b-F1-08 理论与计算研究室进行保密项目评审，除评审人员外禁止入内，
    送件请交到一楼大厅服务台代收。
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2025-07-11 09:00, 2025-07-11 17:30]
- id: t-c24
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-09 17:00
  subject: "【讲座】AI for Science"
  text: |
    【讲座】7月10日（周四）19:00 报告厅，“AI for Science” talk by Prof. Li Ming，欢迎参加！
  relevant: false
