# Blind test9 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:

# ---------------------------------------------------------------- paper
- id: t9-p01
  map: paper
  category: closure
  language: zh
  send_time: 2026-01-12 16:40
  subject: '【物业】1D-105 门禁更换，明日暂停进出'
  text: |
    各位老师、同学：
    因D区一楼 Mars Lab（1D-105）门禁读卡器损坏，物业将于1月13日（周二）9:00—15:00更换门禁及门锁。施工期间该房间无法进出，也请不要在门口放置快递。
    同一走廊的1D-107以及1D-103各办公室不受影响，可正常使用。
    带来不便，敬请谅解。
    信息学院楼宇物业服务中心
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-01-13 09:00, 2026-01-13 15:00]

- id: t9-p02
  map: paper
  category: renovation
  language: en
  send_time: 2026-01-12 10:15
  subject: 'New flooring in classrooms 1B-105 and 1B-107 (Wed-Fri)'
  text: |
    Dear all,
    Facilities will replace the floor covering in the two ground-floor classrooms 1B-105 and 1B-107. Work starts Wednesday 14 January at 07:00 and finishes Friday 16 January at 19:00; both rooms stay locked for that whole period and the furniture will be stacked inside.
    Classes scheduled there have been moved to 1B-201 and 1B-203 upstairs by the Academic Affairs Office. The lobby and the other classrooms (1B-101, 1B-103) are not affected.
    Best regards,
    Zhou Ming, Facilities Office
  relevant: true
  hard: [E1b-F1-10, E1b-F1-11]
  soft: []
  window: [2026-01-14 07:00, 2026-01-16 19:00]

- id: t9-p27
  map: paper
  category: time
  language: en
  send_time: 2026-01-13 17:30
  subject: 'UPDATE - flooring in 1B-105/1B-107 postponed by one week'
  text: |
    Hi everyone,
    quick update on yesterday's message: the flooring contractor cannot deliver the material in time, so the work in 1B-105 and 1B-107 moves to next week - Wednesday 21 January 07:00 to Friday 23 January 19:00. This week both classrooms are open and lessons take place as normal.
    Sorry for the back-and-forth!
    Zhou Ming
  relevant: true
  hard: [E1b-F1-10, E1b-F1-11]
  soft: []
  window: [2026-01-21 07:00, 2026-01-23 19:00]
  before: [t9-p02]

- id: t9-p03
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-01-12 15:05
  subject: '今晚 E1c 二楼主走廊 floor waxing'
  text: |
    Hi all 👋
    今晚（周一 1/12）22:00 到明早 6:00，保洁会给 E1c 二楼主走廊（1A-201 ~ 1A-211 门口这条）做 floor waxing 打蜡，地面会很滑，期间请勿通行 🚫
    二楼大厅和 D 区走廊正常，需要过去的请走大厅那边。
    Thanks～ 保洁组 小王
  relevant: true
  hard: [E1c-F2-COR-01]
  soft: []
  window: [2026-01-12 22:00, 2026-01-13 06:00]

- id: t9-p04
  map: paper
  category: crowd
  language: en
  send_time: 2026-01-14 11:00
  subject: 'SIST Open Day on Saturday - busy ground-floor lobby'
  text: |
    Dear colleagues,
    This Saturday, 17 January, SIST welcomes prospective students and their families. Between 09:30 and 12:00 around 200 visitors will gather in the ground-floor lobby of E1 for registration and the welcome talk. The lobby stays open, but it will be very crowded, so if you need to get in or out during that time please use the D-sector entrance instead.
    The second floor is not part of the programme.
    Kind regards,
    Admissions Office
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-01-17 09:30, 2026-01-17 12:00]

- id: t9-p05
  map: paper
  category: vertical
  language: zh
  send_time: 2026-01-13 09:00
  subject: 'D区两部电梯年检通知（1月15日）'
  text: |
    各位师生：
    根据特种设备年检安排，1月15日（周四）8:30至17:00，检测单位将对D区走廊旁的两部电梯（E2-P3、E2-P4）进行年度检验，检验期间两部电梯均停止运行。
    E1大厅的三部电梯照常运行，需要上下楼的老师同学请移步大厅乘梯。
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-01-15 08:30, 2026-01-15 17:00]

- id: t9-p06
  map: paper
  category: end
  language: zh
  send_time: 2026-01-15 12:10
  subject: '【更新】E2-P3 已恢复运行'
  text: |
    更新：E2-P3 年检已完成并合格，现已恢复使用。
    E2-P4 检验时发现钢丝绳需要更换，今天无法恢复，预计明天（1月16日）18:00前修好，在此之前请勿使用 E2-P4。
    物业
  relevant: true
  hard: [E2-P4]
  soft: []
  window: [2026-01-15 12:10, 2026-01-16 18:00]
  before: [t9-p05]
  lifted: [E2-P3]

- id: t9-p07
  map: paper
  category: network
  language: en
  send_time: 2026-01-12 14:20
  subject: 'Wi-Fi access points replaced in 1D-203.A - 1D-203.E (Tue afternoon)'
  text: |
    Hello,
    IT Services will swap the wireless access points in the offices 1D-203.A to 1D-203.E (D sector, 2nd floor) on Tuesday 13 January between 13:00 and 16:00. Expect the Wi-Fi in these rooms to drop several times during the work; wired ports keep working. The access points in the corridor and in the meeting room 1D-201 are not touched.
    IT Services Helpdesk
  relevant: true
  hard: []
  soft: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2026-01-13 13:00, 2026-01-13 16:00]

- id: t9-p17
  map: paper
  category: network
  language: mixed
  send_time: 2026-01-12 18:05
  subject: 'Correction 更正: AP replacement is on the 1st floor'
  text: |
    Sorry，更正一下下午的通知：明天（周二）13:00–16:00 更换无线 AP 的是一楼的 1D-103.A ~ 1D-103.E，不是二楼的 1D-203.x。二楼那几间的 Wi-Fi 正常。
    Time unchanged. — IT Helpdesk
  relevant: true
  hard: []
  soft: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2026-01-13 13:00, 2026-01-13 16:00]
  before: [t9-p07]
  lifted: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]

- id: t9-p08
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-01-13 08:30
  subject: 'Talk: Continual mapping for long-lived robots - Thu 14:00, 1D-101'
  text: |
    The Mobile Autonomous Robotic Systems Lab invites you to a talk by Dr. Anna Kowalski (University of Bremen) on Thursday 15 January, 14:00-15:00, in the meeting room 1D-101. Coffee and cookies afterwards. Everyone welcome!
  relevant: false

- id: t9-p09
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-01-12 11:00
  subject: '第二食堂本周特色菜单'
  text: |
    本周（1月12日—1月16日）二食堂午餐特色：周一 红烧狮子头，周二 酸菜鱼，周三 咖喱鸡饭，周四 腌笃鲜，周五 麻辣香锅。晚餐时段延长至19:30。欢迎品尝！
    后勤餐饮中心
  relevant: false

- id: t9-p10
  map: paper
  category: crowd
  language: de
  send_time: 2026-01-12 13:30
  subject: 'Besuch einer Delegation aus München am Mittwoch'
  text: |
    Liebe Kolleginnen und Kollegen,
    am Mittwoch, 14.01., begrüßen wir eine Delegation von ca. 25 Personen der TU München. Von 10:00 bis 11:30 Uhr findet der Empfang im VIP-Konferenzraum 1B-109 im Erdgeschoss statt; die Gruppe sammelt sich vorher im Flur des B-Bereichs davor. Wir bitten darum, diesen Flur in der Zeit möglichst nicht zu benutzen.
    Der anschließende Laborrundgang im Obergeschoss betrifft den normalen Betrieb nicht.
    Viele Grüße
    Jürgen Hoess, International Office
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-01-14 10:00, 2026-01-14 11:30]

- id: t9-p11
  map: paper
  category: cleaning
  language: en
  send_time: 2026-01-14 16:00
  subject: 'Pest control in Prof. Kneip''s ground-floor office'
  text: |
    Hi all,
    following the mouse sighting last week, a pest-control company will treat Prof. Tom Kneip's office on the ground floor on Thursday 15 January from 18:00. The room must stay closed until Friday 16 January 08:00 - nobody (and no robot) may enter during that time. His second-floor office is not treated.
    Thanks, Building Management
  relevant: true
  hard: [E1b-F1-07]
  soft: []
  window: [2026-01-15 18:00, 2026-01-16 08:00]

- id: t9-p12
  map: paper
  category: security
  language: zh
  send_time: 2026-01-14 15:30
  subject: '【保卫处】1B-209 签约仪式前安保检查'
  text: |
    各位：
    因明天上午在B区二楼VIP会议室（1B-209）举行合作签约仪式，保卫处将于今晚20:00至明天凌晨2:00对该会议室及其门前的B区二楼走廊进行安保检查，期间禁止任何人员和设备进入上述区域。
    二楼其它区域不受影响。
    保卫处
  relevant: true
  hard: [E1b-F2-12, E1b-F2-COR-01]
  soft: []
  window: [2026-01-14 20:00, 2026-01-15 02:00]

- id: t9-p13
  map: paper
  category: weather
  language: en
  send_time: 2026-01-16 07:45
  subject: 'Gale warning - B-sector balconies closed'
  text: |
    Good morning,
    the Pudong weather bureau has issued a yellow gale warning for today. Until the warning is lifted, the balconies of B sector on both floors are closed and their doors will be locked. Please also make sure the windows in your offices are shut.
    Building Management
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2026-01-16 07:45, open]

- id: t9-p14
  map: paper
  category: weather
  language: zh
  send_time: 2026-01-13 10:00
  subject: '寒潮蓝色预警，请注意保暖'
  text: |
    气象台发布寒潮蓝色预警，预计1月15日至16日最低气温降至-2℃。请各位注意防寒保暖，离开实验室前关闭门窗、检查水管。校园各建筑正常开放。
    校园安全办公室
  relevant: false

- id: t9-p15
  map: paper
  category: foreign
  language: en
  send_time: 2026-01-14 09:00
  subject: 'Library closed Saturday for stock-taking'
  text: |
    The University Library will be closed on Saturday 17 January for its annual stock-taking. The 24-hour study room on the library ground floor remains open via the side door. Books due that day can be returned on Monday without penalty.
  relevant: false

- id: t9-p16
  map: paper
  category: negative
  language: zh
  send_time: 2026-01-15 17:00
  subject: '关于"E1大厅周五封闭"传言的说明'
  text: |
    有老师询问周五E1大厅是否封闭。特此说明：周五的校友返校活动在行政中心举行，E1一楼大厅及各出入口周五全天正常开放，不设任何管制。
    学院办公室
  relevant: false

- id: t9-p18
  map: paper
  category: renovation
  language: zh
  send_time: 2026-01-12 08:00
  subject: '1C-101 报告厅座椅更换'
  text: |
    各位老师：
    自1月12日（周一）8:00起至1月16日（周五）18:00，施工方将更换一楼报告厅（1C-101）的全部座椅，施工期间报告厅全程封闭，原定课程和讲座已改到其他教室。
    报告厅外的一楼大厅不受影响。
    教务处
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-01-12 08:00, 2026-01-16 18:00]

- id: t9-p19
  map: paper
  category: cleaning
  language: en
  send_time: 2026-01-12 09:30
  subject: 'Facility Management Newsletter - January, week 3'
  text: |
    Dear E1 residents,
    here is what's coming up:
    1) Wed 14 Jan - the drinking-water dispensers on both floors get new filters. Each dispenser is off for about 10 minutes; no other impact.
    2) Thu 15 Jan, 12:00 - lunchtime info session on energy saving in the lab, meeting room 1D-201. Pizza provided, please register.
    3) Fri 16 Jan, 09:00-11:00 - carpet shampooing in the VIP conference room 1B-209 on the 2nd floor. The room is closed during the cleaning and needs about an hour to dry, so it reopens at 12:00.
    4) From Mon 19 Jan - the mail room in the admin building changes its opening hours to 09:00-17:00.
    Have a good week!
    Facility Management Team
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2026-01-16 09:00, 2026-01-16 12:00]

- id: t9-p20
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-01-12 20:15
  subject: '微信群消息 - Mars Lab'
  text: |
    【Mars Lab 🤖 群】
    @所有人 明天（周二）下午 2 点到 5 点新机械臂到货 🦾
    会搬进 1D-205，门口那段走廊会堆纸箱 📦📦
    二楼 D 区走廊会比较挤，机器人先别往这边跑哈 😂🙏
    一楼的 1D-105 不受影响
  relevant: true
  hard: []
  soft: [E1d-F2-13, E1d-F2-COR-01]
  window: [2026-01-13 14:00, 2026-01-13 17:00]

- id: t9-p21
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-01-13 09:10
  subject: '[IT] Your SIST account password expires in 7 days'
  text: |
    Dear user,
    the password of your SIST unified account will expire on 20 January 2026. Please change it in the self-service portal before then. If you have forgotten it, you can reset it with your registered phone number or at the IT service desk (open 09:00-17:00). Never share your password - IT will never ask for it by e-mail.
  relevant: false

- id: t9-p22
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-01-14 14:00
  subject: '人事处：2026年教职工体检安排'
  text: |
    2026年度教职工健康体检将于1月19日至1月30日在校医院进行，请在人事系统中预约时间段，体检当天需空腹。如有疑问请联系人事处陈老师（分机2231）。
  relevant: false

- id: t9-p23
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-01-15 10:00
  subject: 'Einladung: Vortrag über robuste Innenraumlokalisierung am Freitag'
  text: |
    Liebe alle,
    am Freitag, 16.01., um 15:00 Uhr hält Dr. Katrin Schäfer (Universität Freiburg) einen Vortrag über robuste Innenraumlokalisierung im Besprechungsraum 1D-201. Im Anschluss gibt es Kaffee und Gelegenheit zur Diskussion. Wir freuen uns auf zahlreiches Erscheinen!
    Gruß, Felix Brückner (Gastwissenschaftler)
  relevant: false

- id: t9-p24
  map: paper
  category: service
  language: zh
  send_time: 2026-01-12 09:45
  subject: '本周快递代收点调整'
  text: |
    各位老师同学，本周起快递和外卖统一放在E1一楼大厅服务台代收，请于每天18:00前自取，服务台旁会放置取件架。
    物业服务中心
  relevant: false

- id: t9-p25
  map: paper
  category: security
  language: en
  send_time: 2026-01-13 11:30
  subject: 'Fire evacuation drill - Thursday 15 January, 10:00'
  text: |
    Dear all,
    building E1 will hold its annual fire evacuation drill on Thursday 15 January at 10:00. When the alarm sounds, please leave via the nearest staircase. All elevators will be recalled to the ground floor and stay out of service until the all-clear at about 10:40 - do not try to use them.
    Labs running experiments that cannot be interrupted should contact the Safety Office in advance.
    Safety Office
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-01-15 10:00, 2026-01-15 10:40]

- id: t9-p26
  map: paper
  category: closure
  language: zh
  send_time: 2026-01-15 16:20
  subject: 'B区一楼小走廊地砖更换（周末）'
  text: |
    通知：B区一楼通往1B-102、1B-104及卫生间的那段小走廊地砖破损，定于1月16日（周五）18:00至1月18日（周日）22:00更换，期间该走廊封闭，禁止通行。
    B区主走廊（1B-101至1B-112一侧）及大厅不受影响。
    物业服务中心
  relevant: true
  hard: [E1b-F1-COR-03]
  soft: []
  window: [2026-01-16 18:00, 2026-01-18 22:00]

# ---------------------------------------------------------------- utm
- id: t9-u01
  map: utm
  category: closure
  language: en
  send_time: 2026-01-12 12:00
  subject: 'Electrical safety inspection - odd-numbered rooms 1A-103 to 1A-109'
  text: |
    To all users of the C-sector ground floor:
    on Tuesday 13 January, 08:00-18:00, the electrical safety inspectors will check the odd-numbered rooms 1A-103 to 1A-109. Power in these rooms will be switched off and the doors kept closed; please do not enter while the inspection is running.
    1A-101, 1A-111 and the even-numbered rooms keep their power and are open as usual.
    Campus Facilities
  relevant: true
  hard: [E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05]
  soft: []
  window: [2026-01-13 08:00, 2026-01-13 18:00]

- id: t9-u02
  map: utm
  category: maintenance
  language: zh
  send_time: 2026-01-12 17:00
  subject: '1A 二楼双号房间更换灯具'
  text: |
    各位老师同学：
    1月14日（周三）9:00—12:00，电工将更换1A二楼所有双号房间的灯具，施工期间房间内有梯子和工具，请勿进入。单号房间照常使用。
    物业维修班
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08, E1c-F2-09]
  soft: []
  window: [2026-01-14 09:00, 2026-01-14 12:00]

- id: t9-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-01-12 10:00
  subject: '全楼电梯停运 All elevators out of service - Sat 17 Jan'
  text: |
    各位 / Dear all,
    因配电柜年度检修，本周六（1月17日）6:00–14:00 E1 和 E2 所有电梯停运，包括大厅三部和 D 区两部。
    Due to maintenance of the main power cabinet, ALL elevators (lobby and D sector) will be out of service on Saturday 17 January from 06:00 to 14:00. Please plan any moves between floors accordingly.
    物业 Facilities
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-01-17 06:00, 2026-01-17 14:00]

- id: t9-u04
  map: utm
  category: end
  language: en
  send_time: 2026-01-17 12:30
  subject: 'Elevators running again'
  text: |
    Good news: the power cabinet work finished early. All elevators in E1 and E2 are back in normal operation as of 12:30 today. Thank you for your patience.
    Facilities
  relevant: true
  hard: []
  soft: []
  before: [t9-u03]
  lifted: [elevators]

- id: t9-u05
  map: utm
  category: network
  language: zh
  send_time: 2026-01-13 16:00
  subject: '网络中心：一楼大厅及B区一楼走廊无线网络升级'
  text: |
    各位用户：
    网络信息中心定于1月14日（周三）19:00—23:00对E1一楼大厅及B区一楼走廊的无线AP进行固件升级，届时上述区域无线网络将间歇性中断，有线网络不受影响。二楼各区域网络正常。
    网络信息中心
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1b-F1-COR-01]
  window: [2026-01-14 19:00, 2026-01-14 23:00]

- id: t9-u06
  map: utm
  category: cleaning
  language: en
  send_time: 2026-01-13 14:55
  subject: 'WET FLOOR (sign, D sector ground floor)'
  text: |
    CAUTION - WET FLOOR
    D sector ground-floor corridor (1D-101 ... 1D-108) being mopped.
    Today 15:00-15:45. KEEP OFF.
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-01-13 15:00, 2026-01-13 15:45]

- id: t9-u07
  map: utm
  category: crowd
  language: zh
  send_time: 2026-01-14 10:00
  subject: '期末考试期间B区一楼注意事项'
  text: |
    各位老师同学：
    1月16日（周五）14:00—16:00，B区一楼1B-101、1B-103、1B-105、1B-107四间教室作为期末考场。考试期间考场内禁止无关人员及设备进入；考场外的B区一楼走廊请保持安静，推车、机器人请尽量绕行。
    教务处
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: [E1b-F1-COR-01]
  window: [2026-01-16 14:00, 2026-01-16 16:00]

- id: t9-u08
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-01-15 09:00
  subject: 'New parking fees from 1 February'
  text: |
    From 1 February 2026 the underground car park below the admin building introduces new monthly fees for staff vehicles (RMB 150) and new hourly rates for visitors. Existing annual permits stay valid until they expire. Apply for a permit in the campus app under "Parking".
  relevant: false

- id: t9-u09
  map: utm
  category: foreign
  language: zh
  send_time: 2026-01-13 13:00
  subject: '生命学院大楼3楼停电通知'
  text: |
    因线路改造，生命科学与技术学院大楼3楼将于1月15日（周四）9:00—15:00停电，请相关实验室提前做好冰箱、培养箱的应急准备。
  relevant: false

- id: t9-u10
  map: utm
  category: renovation
  language: mixed
  send_time: 2026-01-13 17:45
  subject: '1D-206 / 1D-208 装修 from tomorrow'
  text: |
    Hi all,
    1D-206 和 1D-208 两间要加隔断墙 (new partition walls)，from tomorrow morning (Wed 14 Jan) 8:00 开始施工，until the work is done —— 预计两周左右。施工期间两间房禁止进入。
    D 区二楼走廊和 1D-201 会议室不受影响，照常使用。
    Thanks, 王工 (Facilities)
  relevant: true
  hard: [E1d-F2-05, E1d-F2-06]
  soft: []
  window: [2026-01-14 08:00, open]

- id: t9-u11
  map: utm
  category: security
  language: en
  send_time: 2026-01-15 10:20
  subject: 'URGENT - C-sector side entrance cordoned off'
  text: |
    Campus Security: an unattended package was found at the side entrance of C sector next to stairwell E1-ST-02 (ground floor). The entrance area there is cordoned off until further notice. Do not approach it.
    The main lobby entrance remains open.
  relevant: true
  hard: [E1c-F1-COR-02]
  soft: []
  window: [2026-01-15 10:20, open]

- id: t9-u12
  map: utm
  category: end
  language: en
  send_time: 2026-01-15 12:40
  subject: 'All clear - C-sector side entrance open again'
  text: |
    Update from Campus Security: the package has been checked and was harmless (a forgotten lab delivery). The cordon at the C-sector side entrance has been removed and the area is open again. Thanks for keeping away.
  relevant: true
  hard: []
  soft: []
  before: [t9-u11]
  lifted: [E1c-F1-COR-02]

- id: t9-u13
  map: utm
  category: weather
  language: zh
  send_time: 2026-01-15 12:30
  subject: '暴雨预警：室外暂停机器人配送'
  text: |
    气象台发布暴雨黄色预警，今天下午起校园道路积水严重。即日13:00起至明天（1月16日）早上8:00，所有配送机器人、推车暂停在室外运行，楼内配送不受影响。
    后勤保障处
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-01-15 13:00, 2026-01-16 08:00]

- id: t9-u14
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-01-14 18:00
  subject: 'TA office hours change'
  text: |
    Hi CS101 同学们，本周 TA office hours 改到周四 15:00–17:00，地点还是 1A-208。有作业问题也可以在 Piazza 上问。
    —— 李明 (TA)
  relevant: false

- id: t9-u15
  map: utm
  category: time
  language: zh
  send_time: 2026-01-14 17:10
  subject: '今晚1A-104、1A-106设备通电调试'
  text: |
    紧急通知：今晚22:00至明天凌晨2:00，设备厂商将在一楼1A-104和1A-106（机器人实训实验室）进行高压设备通电调试，存在触电危险，调试期间禁止任何人员进入这两个房间。
    实验室与设备管理处
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08]
  soft: []
  window: [2026-01-14 22:00, 2026-01-15 02:00]

- id: t9-u16
  map: utm
  category: negative
  language: en
  send_time: 2026-01-13 11:00
  subject: 'Clarification about the painting works'
  text: |
    Several people asked whether yesterday's notice about painting on "floor 2" concerns E1. It does not - the painting is in the E3 building. All corridors and rooms in E1 remain open as usual.
  relevant: false

- id: t9-u17
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-01-16 09:10
  subject: '1D-104 filter replacement - closed until 3 pm'
  text: |
    各位，D区一楼的 1D-104 今天更换 HEPA filter，房间暂时封闭，should be done by 3 pm。其它房间正常。
  relevant: true
  hard: [E1d-F1-04]
  soft: []
  window: [2026-01-16 09:10, 2026-01-16 15:00]

- id: t9-u18
  map: utm
  category: service
  language: en
  send_time: 2026-01-13 15:00
  subject: 'Flu vaccination on Wednesday - meeting room 1D-201'
  text: |
    The campus clinic offers free flu shots on Wednesday 14 January, 09:00-12:00, in the meeting room 1D-201 (D sector, 2nd floor). We expect a queue along the D-sector corridor on the 2nd floor - if you don't need a shot, please avoid that corridor during the morning.
    Campus Clinic & HR
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01]
  window: [2026-01-14 09:00, 2026-01-14 12:00]

- id: t9-u19
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-01-16 11:00
  subject: 'Abendessen mit den Gästen aus Aachen'
  text: |
    Liebe Kolleginnen und Kollegen,
    das gemeinsame Abendessen mit unseren Gästen der RWTH Aachen findet heute um 18:30 Uhr im Restaurant "Jiangnan" am Südtor statt. Bitte gebt bis 14 Uhr Bescheid, ob ihr kommt.
    Grüße, Sabine
  relevant: false

- id: t9-u20
  map: utm
  category: renovation
  language: zh
  send_time: 2026-01-14 09:30
  subject: '周六D区二楼整体封闭（喷淋管道改造）'
  text: |
    各位：
    1月17日（周六）8:00至18:00，D区二楼整层（1D-201至1D-208、1D-203各办公室及走廊）进行喷淋管道改造，整个区域封闭，禁止进入。
    D区一楼、E1二楼大厅及B区二楼不受影响。
    物业服务中心
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-01-17 08:00, 2026-01-17 18:00]

# ---------------------------------------------------------------- demo
- id: t9-d01
  map: demo
  category: renovation
  language: de
  send_time: 2026-01-12 14:00
  subject: 'Malerarbeiten im Flur, Bereich C, 1. OG'
  text: |
    Liebe Kolleginnen und Kollegen,
    am Donnerstag, 15.01., werden von 7:00 bis 13:00 Uhr die Wände im Flur des Bereichs C im 1. Obergeschoss (vor den Räumen 2C-201 bis 2C-208) gestrichen. Der Flur ist in dieser Zeit gesperrt, bitte nicht betreten. Termine in den Büros dort bitte entsprechend planen.
    Der Flur im Erdgeschoss ist nicht betroffen.
    Viele Grüße
    Haustechnik
  relevant: true
  hard: [SBc-F2-COR]
  soft: []
  window: [2026-01-15 07:00, 2026-01-15 13:00]

- id: t9-d02
  map: demo
  category: vertical
  language: en
  send_time: 2026-01-13 09:05
  subject: 'Lift E2 out of service'
  text: |
    Lift E2 in B sector broke down this morning. It is out of service from 09:00 until the repair is completed - the technician is waiting for a spare part. Lift E1 next to it runs normally.
    Building Services
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2026-01-13 09:00, open]

- id: t9-d03
  map: demo
  category: end
  language: en
  send_time: 2026-01-15 11:05
  subject: 'Lift E2 repaired'
  text: |
    Hi all, the spare part arrived and lift E2 has been back in service since 11:00 today. Both lifts are running normally again.
    Building Services
  relevant: true
  hard: []
  soft: []
  before: [t9-d02]
  lifted: [SB-E2-F1, SB-E2-F2]

- id: t9-d04
  map: demo
  category: network
  language: en
  send_time: 2026-01-13 12:00
  subject: 'Network maintenance - Wi-Fi down in B sector, ground floor (Wed evening)'
  text: |
    Dear colleagues,
    on Wednesday 14 January, 18:00-21:00, we will upgrade the core switch in the server room 1B-190. During this window the wireless network will be unavailable in the whole B sector on the ground floor, including the main hall. Sectors A and C and everything upstairs keep their Wi-Fi.
    IT Operations
  relevant: true
  hard: []
  soft: [SBb-F1]
  window: [2026-01-14 18:00, 2026-01-14 21:00]

- id: t9-d05
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-01-13 16:30
  subject: 'A区二楼走廊打蜡'
  text: |
    通知：1月14日（周三）早上7:00—9:00，保洁公司将对A区二楼走廊（2A-201至2A-208门前）进行打蜡，期间禁止通行。9点后可正常使用，A区一楼不受影响。
  relevant: true
  hard: [SBa-F2-COR]
  soft: []
  window: [2026-01-14 07:00, 2026-01-14 09:00]

- id: t9-d06
  map: demo
  category: crowd
  language: de
  send_time: 2026-01-14 15:00
  subject: 'Neujahrsempfang im Foyer am Freitag'
  text: |
    Liebe alle,
    zum Neujahrsempfang am Freitag, 16.01., ab 17:00 Uhr (Ende ca. 20:00 Uhr) erwarten wir rund 120 Gäste im Foyer (Main Hall, 1B-100). Das Foyer bleibt begehbar, wird aber sehr voll sein. Wer in dieser Zeit das Gebäude betreten oder verlassen möchte, nutzt bitte den Seiteneingang im Bereich A.
    Herzliche Grüße
    Lena Hoffmann
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-01-16 17:00, 2026-01-16 20:00]

- id: t9-d07
  map: demo
  category: crowd
  language: en
  send_time: 2026-01-14 09:40
  subject: 'Robot demo for the ministry visit - barrier in the C-sector corridor'
  text: |
    For the ministry visit on Thursday 15 January, the robotics lab (1C-102) will run a live demo in the C-sector corridor on the ground floor from 14:00 to 16:00. The corridor will be closed off with barrier tape; please do not pass the barrier during the demo.
    The upstairs corridor is not affected.
  relevant: true
  hard: [SBc-F1-COR]
  soft: []
  window: [2026-01-15 14:00, 2026-01-15 16:00]

- id: t9-d08
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-01-12 09:00
  subject: '关于2026年春节放假安排的通知'
  text: |
    根据学校安排，2026年春节假期为2月15日至2月23日，2月24日（周二）正常上班。放假前请各部门做好安全检查，关闭电源和门窗。
    人事处
  relevant: false

- id: t9-d09
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-01-12 08:30
  subject: 'Speiseplan der Kantine - KW 3'
  text: |
    Montag: Linsensuppe / Schnitzel mit Kartoffelsalat
    Dienstag: Gemüsecurry
    Mittwoch: Spaghetti Bolognese
    Donnerstag: Fischfilet mit Reis
    Freitag: Maultaschen
    Vegetarische Alternative täglich. Guten Appetit! Ihr Kantinenteam
  relevant: false

- id: t9-d10
  map: demo
  category: cleaning
  language: en
  send_time: 2026-01-14 16:45
  subject: 'Ground-floor kitchen closed Thursday morning'
  text: |
    Hi everyone,
    the kitchen in C sector on the ground floor will be deep-cleaned on Thursday 15 January from 08:00 to 12:00 and is closed during that time. Meanwhile the coffee machine is set up in meeting room 1B-103 - help yourselves there.
    Cheers, Office Management
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-01-15 08:00, 2026-01-15 12:00]

- id: t9-d11
  map: demo
  category: closure
  language: mixed
  send_time: 2026-01-15 17:20
  subject: '二楼储藏室 inventory - Friday'
  text: |
    Dear all / 各位，明天（周五 1/16）9:00–17:00 二楼的储藏室 (storage room) 做年度盘点 annual inventory，房门锁闭，不接收任何物品，请勿进入。有急需的东西请今天下班前拿走。Thx! 行政 Amy
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-01-16 09:00, 2026-01-16 17:00]

- id: t9-d12
  map: demo
  category: maintenance
  language: zh
  send_time: 2026-01-13 10:30
  subject: '2B-290 机房 UPS 更换'
  text: |
    各位：
    信息中心将于今天（1月13日）20:00至明天（1月14日）凌晨4:00更换B区二楼机房（2B-290）的UPS电源，施工期间机房禁止入内。
    一楼机房1B-190不受影响。
  relevant: true
  hard: [SBb-F2-UT]
  soft: []
  window: [2026-01-13 20:00, 2026-01-14 04:00]

- id: t9-d13
  map: demo
  category: maintenance
  language: de
  send_time: 2026-01-16 15:00
  subject: 'Neuverkabelung im Büro von Jonas Weber (Montag)'
  text: |
    Hallo zusammen,
    am Montag, 19.01., wird das Büro von Jonas Weber von 8 bis 17 Uhr komplett neu verkabelt. Bitte das Büro in dieser Zeit nicht betreten; Jonas arbeitet solange im Besprechungsraum nebenan.
    Danke! IT-Team
  relevant: true
  hard: [SBb-F1-04]
  soft: []
  window: [2026-01-19 08:00, 2026-01-19 17:00]

- id: t9-d14
  map: demo
  category: renovation
  language: en
  send_time: 2026-01-12 11:20
  subject: 'New carpet in Dr. Mei Chen''s upstairs office'
  text: |
    Dear all,
    Dr. Mei Chen's office on the second floor will get a new carpet on Tuesday 13 January, 13:00-17:00. The room will be emptied and must not be entered while the glue dries.
    Thanks, Facilities
  relevant: true
  hard: [SBc-F2-07]
  soft: []
  window: [2026-01-13 13:00, 2026-01-13 17:00]

- id: t9-d15
  map: demo
  category: renovation
  language: en
  send_time: 2026-01-12 15:40
  subject: 'Correction: carpet work is in 1B-102, not upstairs'
  text: |
    Apologies - the new carpet on Tuesday (13:00-17:00) goes into Mei Chen's ground-floor office 1B-102, not into her office upstairs. 2C-207 is not affected. Same rules: please keep out while the glue dries.
    Facilities
  relevant: true
  hard: [SBb-F1-02]
  soft: []
  window: [2026-01-13 13:00, 2026-01-13 17:00]
  before: [t9-d14]
  lifted: [SBc-F2-07]

- id: t9-d16
  map: demo
  category: maintenance
  language: zh
  send_time: 2026-01-14 17:00
  subject: 'B区二楼喷淋系统检测'
  text: |
    各位老师：
    1月16日（周五）9:00—18:00，消防维保单位将对B区二楼走廊及2B-201至2B-209各房间的喷淋头逐一检测，检测人员会进出各房间，走廊内会放置梯子，请大家尽量避开该区域。
    B区二楼机房和两部电梯不在检测范围内。
    物业
  relevant: true
  hard: []
  soft: [SBb-F2-COR, SBb-F2-01, SBb-F2-02, SBb-F2-03, SBb-F2-04, SBb-F2-05, SBb-F2-06, SBb-F2-07, SBb-F2-08, SBb-F2-09]
  window: [2026-01-16 09:00, 2026-01-16 18:00]

- id: t9-d17
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-01-15 08:00
  subject: 'IT: password reset portal has moved'
  text: |
    The self-service password reset page has moved to a new address. Bookmarks to the old page stop working on 31 January. If you have trouble logging in after a reset, clear your browser cache or call the helpdesk (ext. 4400).
  relevant: false

- id: t9-d18
  map: demo
  category: weather
  language: en
  send_time: 2026-01-16 07:30
  subject: 'Icy ramp at the C-sector entrance - robots stay indoors'
  text: |
    Morning all,
    freezing rain overnight has left the ramp and the paths outside the building icy. Until the caretaker has gritted them (expected by 11:00), delivery robots must not drive outdoors. Indoors everything is normal.
    Caretaker team
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-01-16 07:30, 2026-01-16 11:00]

- id: t9-d19
  map: demo
  category: foreign
  language: de
  send_time: 2026-01-13 08:15
  subject: 'Heizungsausfall im Nachbargebäude SC'
  text: |
    Im Nachbargebäude SC fällt am Dienstag, 13.01., von 9 bis 14 Uhr wegen Wartungsarbeiten die Heizung aus. Die Seminarräume dort werden in dieser Zeit nicht beheizt. Unser Gebäude SB ist nicht betroffen.
  relevant: false

- id: t9-d20
  map: demo
  category: negative
  language: en
  send_time: 2026-01-12 16:00
  subject: 'Fire alarm test Tuesday - no evacuation'
  text: |
    Please note: on Tuesday 13 January between 10:00 and 10:15 the fire alarm sirens will be tested. This is a test only - nobody needs to leave the building, the lifts keep running and all rooms and corridors remain accessible.
  relevant: false

- id: t9-d21
  map: demo
  category: closure
  language: en
  send_time: 2026-01-12 10:00
  subject: 'Water leak - rooms 1A-101, 1A-102 and 1A-104 closed'
  text: |
    A pipe burst above the A-sector ground floor overnight. Rooms 1A-101, 1A-102 and 1A-104 are closed until further notice while the water damage is assessed; drying equipment is running inside. Please do not enter.
    The A-sector corridor itself is dry and open.
    Building Services
  relevant: true
  hard: [SBa-F1-01, SBa-F1-02, SBa-F1-04]
  soft: []
  window: [2026-01-12 10:00, open]

- id: t9-d22
  map: demo
  category: end
  language: de
  send_time: 2026-01-15 14:30
  subject: 'Wasserschaden: 1A-101 und 1A-102 wieder freigegeben'
  text: |
    Liebe Kolleginnen und Kollegen,
    die Räume 1A-101 und 1A-102 sind getrocknet und ab sofort wieder nutzbar. Raum 1A-104 bleibt bis auf Weiteres gesperrt, dort laufen die Trocknungsgeräte noch.
    Haustechnik
  relevant: true
  hard: [SBa-F1-04]
  soft: []
  window: [2026-01-15 14:30, open]
  before: [t9-d21]
  lifted: [SBa-F1-01, SBa-F1-02]

- id: t9-d23
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-01-13 21:30
  subject: 'WeChat - HRI lab user study'
  text: |
    【HRI lab 2C-206】
    大家好～明天（周三）上午 10:00–12:00 我们在 C 区二楼走廊做 user study 👥👥
    麻烦大家尽量别从这条走廊过 🙏
    实在要过的话请慢一点、别出声 🤫
    2C-206 实验室里面正常
    Thanks!! 😊
  relevant: true
  hard: []
  soft: [SBc-F2-COR]
  window: [2026-01-14 10:00, 2026-01-14 12:00]

- id: t9-d24
  map: demo
  category: security
  language: de
  send_time: 2026-01-14 11:00
  subject: 'Zutritt zum Serverraum 1B-190 ab sofort nur mit Begleitung'
  text: |
    Nach einem Vorfall am Wochenende gilt ab sofort bis auf Weiteres: Der Serverraum 1B-190 im Erdgeschoss darf nur noch in Begleitung des Sicherheitsdienstes betreten werden. Unbegleiteter Zutritt - auch für Lieferroboter - ist untersagt.
    Der Serverraum im Obergeschoss (2B-290) ist davon nicht betroffen.
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-01-14 11:00, open]

- id: t9-d25
  map: demo
  category: time
  language: en
  send_time: 2026-01-12 17:30
  subject: 'Scaffolding in the A-sector ground-floor corridor (Tue-Thu)'
  text: |
    Heads-up: from tomorrow morning (Tuesday 13 January, 07:00) until Thursday evening (15 January, 19:00) there will be scaffolding in the A-sector corridor on the ground floor, outside rooms 1A-105 to 1A-108. There is a narrow gap to get past, but please avoid the corridor where you can.
    Building Services
  relevant: true
  hard: []
  soft: [SBa-F1-COR]
  window: [2026-01-13 07:00, 2026-01-15 19:00]

- id: t9-d26
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-01-14 10:20
  subject: '学术讲座：多机器人协同规划'
  text: |
    本周四（1月15日）15:00，在一楼教室1A-108举行学术讲座《多机器人协同规划的新进展》，主讲人：Priya Raman 博士。欢迎感兴趣的老师和同学参加。
  relevant: false

- id: t9-d27
  map: demo
  category: cleaning
  language: en
  send_time: 2026-01-16 16:00
  subject: 'Facility Management Newsletter - next week (19-23 Jan)'
  text: |
    Dear SB building users,
    a few things for next week:
    * Mon 19 Jan - new recycling bins for paper and plastic will be placed next to every kitchen and washroom. Nothing for you to do.
    * Wed 21 Jan, 06:00-10:00 - the stone floor of the main hall (1B-100) will be polished. The main hall is closed during the polishing; please use the entrances in sectors A or C.
    * Fri 23 Jan - the fire extinguishers in all offices will be checked. The technician will knock; no access restrictions.
    * Reminder: the bike racks outside will be repainted at the end of the month, exact date to follow.
    Facility Management
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2026-01-21 06:00, 2026-01-21 10:00]

- id: t9-d28
  map: demo
  category: closure
  language: zh
  send_time: 2026-01-15 10:00
  subject: '周日二楼全层停电，禁止进入'
  text: |
    各位同事：
    因高压配电改造，1月18日（周日）8:00—20:00 SB楼二楼全层（A、B、C三个区）停电，期间二楼所有房间和走廊封闭，禁止人员及机器人进入，电梯只运行到一楼。
    一楼各区正常开放。
    行政办公室
  relevant: true
  hard: [SB-F2]
  soft: []
  window: [2026-01-18 08:00, 2026-01-18 20:00]

- id: t9-d29
  map: demo
  category: cleaning
  language: de
  send_time: 2026-01-16 12:00
  subject: 'Grundreinigung aller Flure - Samstagnacht'
  text: |
    Hallo zusammen,
    in der Nacht von Samstag auf Sonntag (17./18.01.) werden von 22:00 bis 4:00 Uhr sämtliche Flure des Gebäudes - in allen drei Bereichen, im Erdgeschoss wie im Obergeschoss - nass gereinigt und versiegelt. Die Flure dürfen in dieser Zeit nicht betreten werden. Büros und Labore selbst sind nicht betroffen.
    Reinigungsdienst
  relevant: true
  hard: [SBa-F1-COR, SBb-F1-COR, SBc-F1-COR, SBa-F2-COR, SBb-F2-COR, SBc-F2-COR]
  soft: []
  window: [2026-01-17 22:00, 2026-01-18 04:00]

# ---------------------------------------------------------------- cad
- id: t9-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-01-12 11:15
  subject: '紧急：E1d-F1-13 湿实验室封闭'
  text: |
    紧急通知：
    今天上午E1d-F1-13测试实验研究室（湿）发生少量试剂泄漏，现场已初步处置。为确保安全，该实验室即刻起封闭，直至环境检测合格后另行通知。
    相邻的E1d-F1-14湿实验室及各干实验室经检测不受影响，可正常使用。
    实验室安全办公室
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-01-12 11:15, open]

- id: t9-c02
  map: cad
  category: end
  language: zh
  send_time: 2026-01-15 09:30
  subject: 'E1d-F1-13 湿实验室解除封闭'
  text: |
    经第三方检测，E1d-F1-13测试实验研究室（湿）空气及台面检测均合格，即日起解除封闭，恢复正常使用。感谢各位配合。
    实验室安全办公室
  relevant: true
  hard: []
  soft: []
  before: [t9-c01]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]

- id: t9-c03
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-01-13 09:00
  subject: '一楼开水间除垢'
  text: |
    各位老师同学：
    1月14日（周三）14:00—16:00，物业将对一楼两处开水间的开水器进行除垢清洗，期间开水间暂停使用，地面有清洗液，请勿进入。如需饮水请到二楼。
    物业服务中心
  relevant: true
  hard: ["-1", "-7"]
  soft: []
  window: [2026-01-14 14:00, 2026-01-14 16:00]

- id: t9-c04
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-01-15 09:20
  subject: 'B区开水间漏水维修'
  text: |
    B区理论与计算研究室旁边的开水间水管漏水，地面有积水，维修师傅正在处理，预计下午3点前修好，修好前请不要进入。另一处开水间（E2电梯厅那边）正常使用。
  relevant: true
  hard: ["-7"]
  soft: []
  window: [2026-01-15 09:20, 2026-01-15 15:00]

- id: t9-c05
  map: cad
  category: crowd
  language: zh
  send_time: 2026-01-14 16:00
  subject: '周五报告厅学术年会，大厅人流较大'
  text: |
    各位老师同学：
    1月16日（周五）14:00—17:00，学院学术年会在一楼报告厅（363人）举行，会前签到和茶歇都设在报告厅门口的大厅，届时人流较大。大厅不封闭，但请大家尽量避开大厅，走其他通道。
    学院办公室
  relevant: true
  hard: []
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-01-16 14:00, 2026-01-16 17:00]

- id: t9-c06
  map: cad
  category: network
  language: mixed
  send_time: 2026-01-14 10:00
  subject: 'IT notice: 微型教室 E2-F1-04 ~ E2-F1-10 Wi-Fi upgrade'
  text: |
    Dear all，1月15日（周四）12:00–14:00 IT will upgrade the wireless APs in the micro classrooms 微型教室 E2-F1-04 to E2-F1-10. Wi-Fi 会断断续续 during this time；有线网络不受影响。E2-F1-11 以后的教室不受影响。
    —— IT Service Desk
  relevant: true
  hard: []
  soft: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室", "E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-01-15 12:00, 2026-01-15 14:00]

- id: t9-c07
  map: cad
  category: renovation
  language: zh
  send_time: 2026-01-16 10:00
  subject: '下周E1c-F1-05、E1c-F1-06教学实验室更换实验台'
  text: |
    各位老师：
    1月19日（下周一）8:00至1月23日（周五）18:00，E1c-F1-05、E1c-F1-06两间教学实验室更换实验台，施工期间全程封闭，相关实验课已调整。
    E1c-F1-07、E1c-F1-08照常上课。
    教学实验中心
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-01-19 08:00, 2026-01-23 18:00]

- id: t9-c08
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-01-13 15:00
  subject: '讲座预告：大模型驱动的机器人导航'
  text: |
    1月16日（周五）10:00，在一楼报告厅举办学术讲座"大模型驱动的机器人导航"，主讲人：张教授。欢迎全院师生参加，无需报名。
  relevant: false

- id: t9-c09
  map: cad
  category: foreign
  language: zh
  send_time: 2026-01-12 13:00
  subject: '行政中心地下停车场B2层封闭'
  text: |
    因地坪施工，行政中心地下停车场B2层将于1月13日至1月20日封闭，请车主将车辆停放至B1层或地面停车场。
    保卫处
  relevant: false

- id: t9-c10
  map: cad
  category: service
  language: zh
  send_time: 2026-01-14 12:00
  subject: '失物招领'
  text: |
    今天上午在一楼淋浴间捡到黑色手表一块，已交到E1d-F1-09办公室，请失主带有效证件前往认领（工作日9:00—17:00）。
  relevant: false

- id: t9-c11
  map: cad
  category: weather
  language: zh
  send_time: 2026-01-16 08:00
  subject: '大风预警：一楼阳台临时关闭'
  text: |
    今日有7—8级大风，一楼阳台即日起临时关闭，门已上锁，待大风预警解除后再开放。请勿在阳台放置物品。
    物业
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-01-16 08:00, open]

- id: t9-c12
  map: cad
  category: crowd
  language: zh
  send_time: 2026-01-15 08:30
  subject: 'E2一侧微型教室期末答辩'
  text: |
    今天（1月15日）13:30—17:30，E2-F1-13至E2-F1-18各微型教室进行课程期末答辩，答辩期间请勿进入上述微型教室，也不要在门口逗留。
    教务办
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室", "E2-F1-17 微型教室", "E2-F1-18 微型教室"]
  soft: []
  window: [2026-01-15 13:30, 2026-01-15 17:30]

- id: t9-c13
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-01-13 17:00
  subject: 'E1d-F1-02 空调机房检修'
  text: |
    1月14日（周三）9:00—11:00，空调维保单位检修E1d-F1-02空调机房，需要经由隔壁E1d-F1-03测试实验研究室（干）搬运设备，检修期间这两个房间都禁止进入。其他干实验室不受影响。
  relevant: true
  hard: ["E1d-F1-02 空调机房", "E1d-F1-03 测试实验研究室（干）"]
  soft: []
  window: [2026-01-14 09:00, 2026-01-14 11:00]

- id: t9-c14
  map: cad
  category: closure
  language: zh
  send_time: 2026-01-12 15:00
  subject: 'D区一楼办公室天花板渗水，暂停使用'
  text: |
    各位老师：
    D区一楼E1d-F1-08至E1d-F1-12五间办公室天花板出现渗水，为安全起见，即日起上述办公室暂停使用、禁止进入，恢复时间另行通知。
    会议室和各测试实验研究室不受影响。
    物业服务中心
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09", "E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2026-01-12 15:00, open]

- id: t9-c15
  map: cad
  category: end
  language: zh
  send_time: 2026-01-13 16:00
  subject: '【更新】E1d-F1-08、09办公室恢复使用'
  text: |
    更新：E1d-F1-08、E1d-F1-09两间办公室已完成防水处理，现已恢复使用；E1d-F1-10、E1d-F1-11、E1d-F1-12仍需更换吊顶，继续封闭至本周五（1月16日）18:00。
    物业服务中心
  relevant: true
  hard: ["E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2026-01-13 16:00, 2026-01-16 18:00]
  before: [t9-c14]
  lifted: ["办公室 E1d-F1-08", "办公室 E1d-F1-09"]

- id: t9-c16
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-01-15 11:00
  subject: 'Reminder: travel reimbursement deadline 20 January'
  text: |
    Dear colleagues,
    please submit all travel reimbursement claims for 2025 through the finance system by 20 January. Claims submitted later will be charged to the 2026 budget. Questions: Finance Office, ext. 2010.
  relevant: false

- id: t9-c17
  map: cad
  category: security
  language: zh
  send_time: 2026-01-13 18:30
  subject: '保卫处：理论与计算研究室今晚现场勘查'
  text: |
    因近期发生财物失窃，保卫处将于今晚22:00至明早7:00对B区E1b-F1-07、E1b-F1-08两间理论与计算研究室进行现场勘查和监控调取，期间两间研究室禁止任何人员进入，请勿移动室内物品。
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-01-13 22:00, 2026-01-14 07:00]

- id: t9-c18
  map: cad
  category: negative
  language: zh
  send_time: 2026-01-14 09:00
  subject: '澄清：教学实验室施工在二楼'
  text: |
    有同学问一楼教学实验室是否施工。说明一下：本周的施工在E1c二楼，一楼E1c-F1-01至E1c-F1-09各教学实验室照常开放、照常上课，不受任何影响。
  relevant: false

- id: t9-c19
  map: cad
  category: time
  language: zh
  send_time: 2026-01-15 17:00
  subject: '今晚淋浴间、残卫管道疏通'
  text: |
    今晚23:00至明天凌晨2:00，物业将对一楼淋浴间和残卫（清洁间）进行管道疏通，期间禁止进入，明早正常开放。
  relevant: true
  hard: ["淋浴", "残卫 清洁间"]
  soft: []
  window: [2026-01-15 23:00, 2026-01-16 02:00]

- id: t9-c20
  map: cad
  category: closure
  language: mixed
  send_time: 2026-01-14 12:40
  subject: '群消息：通道 M1528 搬设备'
  text: |
    🚧🚧🚧
    今天下午 1:30–3:00 在通道 M1528 搬 heavy equipment（两台大机柜）
    这段时间千万别从 M1528 走！！
    要过的话走教学实验室旁边那条走道 👉
    🙏 thx
  relevant: true
  hard: ["通道 M1528"]
  soft: []
  window: [2026-01-14 13:30, 2026-01-14 15:00]

- id: t9-c21
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-01-12 17:00
  subject: 'Arduino workshop 报名'
  text: |
    Hi 同学们，E1c-F1-08 教学实验室 this Saturday 下午 2 点有 Arduino 入门 workshop，名额 30 人，报名请扫群里的二维码 📱 先到先得～
  relevant: false

- id: t9-c22
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-01-16 14:00
  subject: 'E2电梯厅地面打蜡'
  text: |
    今天18:00—20:00，保洁将对E2客梯电梯厅（门厅）地面进行打蜡，期间禁止通行，请从其他出入口进出。
    物业服务中心
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-01-16 18:00, 2026-01-16 20:00]
