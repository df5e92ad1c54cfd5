# Blind test3 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: v-p01-vip-visit
  map: paper
  category: closure
  language: en
  send_time: 2025-07-07 08:40
  subject: "Delegation visit Tue afternoon - 1B-109 reserved and closed"
  text: |
    Dear colleagues,

    A delegation from the municipal science commission will visit SIST on Tuesday, 8 July.
    The VIP conference room 1B-109 (ground floor, B sector) is closed to everyone except the
    hosting team from 13:00 to 17:00. Please do not enter or pass through the room during
    that time. The B sector corridor and the classrooms next door remain open as usual.

    Thank you,
    Dean's Office
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-08 13:00, 2025-07-08 17:00]

- id: v-p02-1d103-reno
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 10:15
  subject: "关于1D-103套间内部分房间装修的通知"
  text: |
    各位老师、同学：
    因隔墙改造，一楼D区1D-103套间内的1D-103.B、1D-103.C、1D-103.D三间将于
    7月9日（周三）8:00至7月11日（周五）18:00施工，施工期间禁止入内，请勿在门口堆放物品。
    施老师办公室1D-103.A及1D-103.E不在施工范围内，正常使用。
    如有疑问请联系后勤保障部 王工 1380xxxx。
    后勤保障部
  relevant: true
  hard: [E1d-F1-09, E1d-F1-10, E1d-F1-11]
  window: [2025-07-09 08:00, 2025-07-11 18:00]

- id: v-p03-b2-waxing
  map: paper
  category: cleaning
  language: mixed
  send_time: 2025-07-08 16:30
  subject: "【保洁】B区二楼走廊打蜡 floor waxing tonight"
  text: |
    Hi all, 今晚 7/10 (Thu) 19:00 开始对B区二楼主走廊做 floor waxing，
    预计到明早 7/11 07:00 结束。打蜡期间地面湿滑，严禁通行，包括推车和机器人。
    二楼教室1B-201~1B-209 can still be reached via the other side during daytime tomorrow.
    物业保洁组 Lily
  relevant: true
  hard: [E1b-F2-COR-01]
  window: [2025-07-10 19:00, 2025-07-11 07:00]

- id: v-p04-lobby-openday
  map: paper
  category: crowd
  language: en
  send_time: 2025-07-09 09:05
  subject: "Campus Open Day this Saturday - lobby will be busy"
  text: |
    This Saturday (12 July) from 9:00 to 15:00 we welcome prospective students and parents.
    The registration desk is set up in the ground-floor lobby, so expect lots of people there.
    If you move equipment or carts, please use other routes if you can. Nothing is closed.
    Admissions Office
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-12 09:00, 2025-07-12 15:00]

- id: v-p05-elevator-annual
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-07 14:00
  subject: "电梯年度检验停运通知"
  text: |
    接市特种设备检验所通知，本楼全部电梯将于7月8日（周二）9:00—12:00进行年度检验，
    检验期间所有电梯停止运行，请大家提前安排，需上下楼的同事请走楼梯。
    给您带来的不便敬请谅解。
    物业服务中心
  relevant: true
  hard: [elevators]
  window: [2025-07-08 09:00, 2025-07-08 12:00]

- id: v-p06-d-elevators
  map: paper
  category: vertical
  language: mixed
  send_time: 2025-07-09 08:10
  subject: "D区电梯 E2-P3 / E2-P4 维修"
  text: |
    各位好，D区的两部电梯（E2-P3、E2-P4）今天起停运维修，暂定到修好为止 (until the repair is done).
    请改用B区的电梯 E1-P2。Sorry for the inconvenience!
    —— 物业 张师傅
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-09 08:10, open]

- id: v-p07-d-elevator-partial-end
  map: paper
  category: end
  language: zh
  send_time: 2025-07-10 17:20
  subject: "D区电梯部分恢复"
  text: |
    更新：D区电梯E2-P3已修复，现已恢复正常运行。
    E2-P4仍需等待配件，继续停运，恢复时间另行通知。
    物业 张师傅
  relevant: true
  before: [v-p06-d-elevators]
  lifted: [E2-P3]
  hard: [E2-P4]
  window: [2025-07-10 17:20, open]

- id: v-p08-wifi-d1
  map: paper
  category: network
  language: en
  send_time: 2025-07-08 11:00
  subject: "Wi-Fi access point replacement in 1D-105 and 1D-101"
  text: |
    Hello,
    IT Services will replace the wireless access points in the Mars Lab (1D-105) and in the
    meeting room 1D-101 on Wednesday 9 July between 14:00 and 16:00. Wireless coverage in those
    two rooms will drop out several times. Wired ports are not affected. The rest of the
    D sector keeps normal Wi-Fi.
    Best regards, IT Services Helpdesk
  relevant: true
  soft: [E1d-F1-13, E1d-F1-07]
  window: [2025-07-09 14:00, 2025-07-09 16:00]

- id: v-p09-seminar
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 12:00
  subject: "SIST Seminar: Continual learning for legged robots (Thu 10 July, 1B-103)"
  text: |
    Speaker: Prof. Marta Kowalska (ETH Zurich)
    Time: Thursday, 10 July, 15:00-16:30
    Venue: Classroom 1B-103
    Abstract: Legged robots deployed for months must keep learning without forgetting ...
    All are welcome. Coffee and snacks will be served.
  relevant: false

- id: v-p10-canteen
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 07:30
  subject: "本周食堂菜单（7月7日—7月11日）"
  text: |
    一食堂本周特色：
    周一 红烧肉、番茄炒蛋；周二 宫保鸡丁；周三 清蒸鲈鱼；周四 麻婆豆腐；周五 糖醋排骨。
    二楼清真窗口暑期暂停营业，7月14日恢复。
    餐饮中心
  relevant: false

- id: v-p11-password
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 09:30
  subject: "【IT】统一身份认证密码到期提醒 password expiry"
  text: |
    您好，您的统一身份认证 (SSO) 密码将于7月15日到期，请登录 ids.shanghaitech.edu.cn 修改。
    Please reset your password before 15 July, otherwise Eduroam / VPN / email will stop working.
    信息中心 IT Services
  relevant: false

- id: v-p12-security-1a106
  map: paper
  category: security
  language: zh
  send_time: 2025-07-08 13:45
  subject: "保卫处：1A-106 机器人实训室临时封闭"
  text: |
    因1A-106机器人实训室发生设备丢失，现场需保留调查，即日起该实训室临时封闭，
    除保卫处人员外任何人（含机器人）不得进入，解封时间另行通知。
    相邻的1A-104、1A-108照常开放。如有线索请联系保卫处 021-2068xxxx。
  relevant: true
  hard: [E1c-F1-08]
  window: [2025-07-08 13:45, open]

- id: v-p13-typhoon
  map: paper
  category: weather
  language: en
  send_time: 2025-07-10 15:00
  subject: "Typhoon warning: outdoor areas and balconies closed"
  text: |
    The Shanghai Meteorological Service has issued an orange typhoon warning.
    From Thursday 10 July 18:00 until the all-clear, the outdoor areas around the building and
    the B sector balconies on both floors are off limits. Please bring in anything you keep on
    the balconies before 17:30. Indoor corridors are not affected.
    Campus Safety Office
  relevant: true
  hard: [outside, E1b-F1-BAL, E1b-F2-BAL]
  window: [2025-07-10 18:00, open]

- id: v-p14-typhoon-end
  map: paper
  category: end
  language: en
  send_time: 2025-07-12 08:00
  subject: "All-clear: typhoon warning lifted"
  text: |
    The typhoon warning was lifted at 07:30 this morning. Outdoor areas and the balconies are
    open again. Please report fallen branches or damage to the property office. Thanks!
    Campus Safety Office
  relevant: true
  before: [v-p13-typhoon]
  lifted: [outside, E1b-F1-BAL, E1b-F2-BAL]

- id: v-p15-d1-firedrill
  map: paper
  category: security
  language: zh
  send_time: 2025-07-09 10:00
  subject: "D区一楼消防疏散演练通知"
  text: |
    定于7月11日（周五）10:00—10:40在D区一楼开展消防疏散演练。
    演练期间D区一楼各房间及走廊实行临时管制，除演练人员外禁止进入；
    疏散集合点为楼外东侧草坪，请勿在集合点停放车辆。
    D区二楼及B区、C区不参加本次演练，正常办公。
    安全管理办公室
  relevant: true
  hard: [E1d-F1]
  window: [2025-07-11 10:00, 2025-07-11 10:40]

- id: v-p16-slst
  map: paper
  category: foreign
  language: zh
  send_time: 2025-07-07 16:00
  subject: "生命学院大楼三楼走廊封闭"
  text: |
    生命科学与技术学院（SLST）大楼三楼东侧走廊因管道改造，7月8日至7月12日封闭，
    请前往SLST 3楼实验室的同学绕行西侧楼梯。
    SLST 实验室管理中心
  relevant: false

- id: v-p17-overnight-2f
  map: paper
  category: time
  language: mixed
  send_time: 2025-07-08 18:00
  subject: "1D-206 & 1D-208 overnight experiment"
  text: |
    通知：D区二楼 1D-206、1D-208 今晚做通宵激光实验，23:00 到明天 (7/9) 早上 6:00，
    门口会挂警示牌，实验期间 no entry，机器人也不要进。白天正常。
    — Chen Yuxuan (PhD student, Optics group)
  relevant: true
  hard: [E1d-F2-05, E1d-F2-06]
  window: [2025-07-08 23:00, 2025-07-09 06:00]

- id: v-p18-leak-clarify
  map: paper
  category: negative
  language: en
  send_time: 2025-07-09 12:30
  subject: "Clarification: water leak was NOT in the SIST building"
  text: |
    Several people asked about yesterday's message on a water leak. The leak was in the
    SPST building. All corridors and rooms of the SIST building, including the B sector on both
    floors, are open and not affected. Sorry for the confusion.
    Facilities
  relevant: false

- id: v-p19-odd-rooms-furniture
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 11:20
  subject: "C区一楼单号教室更换桌椅"
  text: |
    暑期教室改造：C区一楼单号房间1A-101至1A-109（即1A-101、103、105、107、109）
    将于7月8日8:30—17:30集中更换桌椅，搬运期间房间内禁止进入。
    双号房间（1A-104、1A-106、1A-108）不受影响。
    教务处 教室管理科
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05]
  window: [2025-07-08 08:30, 2025-07-08 17:30]

- id: v-p20-graduation-photo
  map: paper
  category: crowd
  language: zh
  send_time: 2025-07-10 09:00
  subject: "毕业合影排队提醒"
  text: |
    明天（7月11日）下午14:00-16:00，研究生毕业合影在B区二楼走廊排队候场，
    人会比较多。走廊不封闭，但请运送物品的同事和配送机器人尽量绕行，谢谢配合～
    研究生会
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-07-11 14:00, 2025-07-11 16:00]

- id: v-p21-newsletter
  map: paper
  category: maintenance
  language: en
  send_time: 2025-07-07 09:00
  subject: "SIST Weekly - 7 July 2025"
  text: |
    SIST WEEKLY, issue 27

    1) Parking: from Monday 14 July the north parking lot needs a new permit sticker.
       Pick yours up at the security desk.
    2) Maintenance: the ventilation in the D sector second-floor washroom area will be
       serviced on Wednesday 9 July from 10:00 to 12:00; the washrooms stay usable. The meeting room 1D-201 will be used
       as the technicians' tool store that morning, so it is closed 10:00-12:00 too.
    3) Congratulations to the Mars Lab for their best paper award at RSS!
    4) Reminder: the summer schedule of the shuttle bus starts on 21 July.
  relevant: true
  hard: [E1d-F2-07]
  window: [2025-07-09 10:00, 2025-07-09 12:00]

- id: v-p22-1d104-collect
  map: paper
  category: service
  language: en
  send_time: 2025-07-07 15:40
  subject: "1D-104 closed Tuesday - pick up your samples in 1D-106"
  text: |
    Room 1D-104 will be closed all day on Tuesday 8 July (08:00-20:00) for a safety inspection
    of the fume hoods. The samples stored there have been moved: please collect them from the
    fridge in room 1D-106. Do not enter 1D-104 during the inspection.
    Lab Safety Team
  relevant: true
  hard: [E1d-F1-04]
  window: [2025-07-08 08:00, 2025-07-08 20:00]

- id: v-p23-hr
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-11 10:00
  subject: "人力资源处：2025年度教职工体检安排"
  text: |
    各位教职工：2025年度体检将于7月21日至7月25日在校医院进行，请登录人事系统预约时段，
    体检前一天晚上10点后禁食。人力资源处
  relevant: false

- id: v-p24-stairs-paint
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-08 08:00
  subject: "B区楼梯间粉刷"
  text: |
    B区两个楼梯间（靠近1B-101和1B-112两侧）7月9日全天粉刷，楼梯暂停使用，
    上下楼请乘坐电梯E1-P2。
    物业
  relevant: false

- id: v-u01-carpet-d1
  map: utm
  category: closure
  language: zh
  send_time: 2025-07-07 11:30
  subject: "D区一楼主走廊铺地毯"
  text: |
    各位，今天下午2点到4点D区一楼主走廊铺设地毯，期间请勿通行🙏
    去Mars Lab 1D-105的同学请稍等，4点以后就可以走了。
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-07 14:00, 2025-07-07 16:00]

- id: v-u02-carpet-done
  map: utm
  category: end
  language: zh
  send_time: 2025-07-07 15:10
  subject: "地毯铺设提前完成"
  text: |
    更新：D区一楼走廊地毯已经铺好了，提前恢复通行，谢谢大家配合！
  relevant: true
  before: [v-u01-carpet-d1]
  lifted: [E1d-F1-COR-01]

- id: v-u03-lobby-deepclean
  map: utm
  category: cleaning
  language: mixed
  send_time: 2025-07-08 17:00
  subject: "明早大厅深度清洁 Lobby deep cleaning"
  text: |
    明早 7/9 6:00–8:00 一楼大厅 (main lobby, ground floor) 深度清洁 deep cleaning，
    地面湿滑，请勿通行。Please use the C sector corridor entrance instead.
    二楼大厅不清洁。
    物业保洁
  relevant: true
  hard: [E1-F1-COR-01]
  window: [2025-07-09 06:00, 2025-07-09 08:00]

- id: v-u04-ac-d2
  map: utm
  category: maintenance
  language: en
  send_time: 2025-07-07 09:20
  subject: "Air-conditioning service: 1D-201 and the 1D-203 suite"
  text: |
    Dear all,
    the air-conditioning units in the meeting room 1D-201 and in all rooms of the 1D-203 suite
    (1D-203.A to 1D-203.E) will be serviced on Tuesday 8 July, 9:00 to 17:00. Technicians will
    work on ladders inside the rooms; please keep out. Prof. Schwertfeger's group has been
    informed. The D sector corridor on the 2nd floor stays open.
    Facilities Management
  relevant: true
  hard: [E1d-F2-07, E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2025-07-08 09:00, 2025-07-08 17:00]

- id: v-u05-wifi-b2-night
  map: utm
  category: network
  language: zh
  send_time: 2025-07-08 15:00
  subject: "信息中心：B区二楼无线网络升级"
  text: |
    尊敬的用户：
    信息中心将于7月9日（周三）22:00至7月10日（周四）02:00对E1楼B区二楼无线网络进行升级，
    期间B区二楼（1B-201至1B-212）无线信号会间断，有线网络不受影响。
    其他区域网络正常。给您带来不便，敬请谅解。
  relevant: true
  soft: [E1b-F2]
  window: [2025-07-09 22:00, 2025-07-10 02:00]

- id: v-u06-s1-elevator
  map: utm
  category: vertical
  language: en
  send_time: 2025-07-09 13:00
  subject: "Service elevator E1-S1 out of order"
  text: |
    The small service elevator E1-S1 in the C sector is out of order (door sensor fault) and
    stays out of service until the repair is done. The passenger elevator E1-P1 right next to
    it works normally, please use that one.
  relevant: true
  hard: [E1-S1]
  window: [2025-07-09 13:00, open]

- id: v-u07-talk-1d101
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-08 10:00
  subject: "学术报告：多机器人协同SLAM（7月10日 1D-101）"
  text: |
    报告人：刘洋 博士（浙江大学）
    时间：7月10日（周四）10:00-11:30
    地点：D区一楼会议室1D-101
    欢迎感兴趣的师生参加。
  relevant: false

- id: v-u08-library
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-07 08:00
  subject: "Library summer opening hours"
  text: |
    From 7 July to 31 August the library is open Mon-Fri 8:30-21:00 and Sat 9:00-17:00.
    The library is closed on Sundays. Book returns are possible at the self-service machine.
  relevant: false

- id: v-u09-admission-f2
  map: utm
  category: crowd
  language: mixed
  send_time: 2025-07-10 18:30
  subject: "周六招生咨询会 @ 二楼大厅"
  text: |
    周六 7/12 上午 9:00-12:00 在二楼大厅 (2F lobby) 办招生咨询会，家长和学生很多。
    不封路，but 运东西的推车和 robot 请尽量走别的通道，谢谢！
    一楼大厅不受影响。
    招生办 Xiaoming
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2025-07-12 09:00, 2025-07-12 12:00]

- id: v-u10-kneip-lab-sealed
  map: utm
  category: security
  language: zh
  send_time: 2025-07-08 08:30
  subject: "1B-112门禁故障，房间暂时封闭"
  text: |
    Kneip老师实验室（一楼1B-112）门禁系统故障，门无法正常上锁。
    为保证设备安全，保卫处暂时封闭该房间，修复前禁止入内。二楼1B-212正常。
    保卫处
  relevant: true
  hard: [E1b-F1-07]
  window: [2025-07-08 08:30, open]

- id: v-u11-firedrill-b
  map: utm
  category: security
  language: en
  send_time: 2025-07-08 12:00
  subject: "Fire drill in B sector, Thursday 10:00-11:00"
  text: |
    A fire evacuation drill takes place in the B sector on both floors
    on Thursday, 10 July, 10:00-11:00. During the drill robots and carts must not enter the
    B sector. The assembly point is the lawn in front of the main entrance; please keep it clear.
    C and D sectors are not part of the drill.
  relevant: true
  hard: [E1b-F1, E1b-F2]
  window: [2025-07-10 10:00, 2025-07-10 11:00]

- id: v-u12-gym
  map: utm
  category: foreign
  language: en
  send_time: 2025-07-09 09:00
  subject: "Student Center gym closed for floor repair"
  text: |
    The gym on the 2nd floor of the Student Activity Center is closed from 10 to 13 July for
    floor repair. The swimming pool stays open.
  relevant: false

- id: v-u13-marslab-reno
  map: utm
  category: renovation
  language: zh
  send_time: 2025-07-07 09:00
  subject: "二楼Mars Lab（1D-205）改造施工"
  text: |
    各位：二楼Mars Lab 1D-205 自7月7日（周一）8:00起进行改造施工，预计7月18日18:00完工，
    施工期间禁止进入。一楼的Mars Lab（1D-105）不受影响，实验请暂时安排在一楼。
    Mars Lab 管理员 小周
  relevant: true
  hard: [E1d-F2-13]
  window: [2025-07-07 08:00, 2025-07-18 18:00]

- id: v-u14-parking
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-10 11:00
  subject: "停车场划线 parking lot re-painting"
  text: |
    本周六 7/12 地下停车场 B2 层重新划线，车辆请停到地面停车场 P3。
    Underground parking level B2 is closed on Saturday for line painting.
  relevant: false

- id: v-u15-exam-b2
  map: utm
  category: time
  language: en
  send_time: 2025-07-08 16:00
  subject: "Final exam Wednesday morning - 1B-203, 1B-205, 1B-207"
  text: |
    Final exams take place in classrooms 1B-203, 1B-205 and 1B-207 on Wednesday 9 July,
    9:00-11:30. No one may enter these classrooms during the exam, robots included.
    Please also avoid the B sector corridor on the second floor during that time if you can,
    to keep it quiet. The classroom 1B-201 is not used for the exam.
    Academic Affairs Office
  relevant: true
  hard: [E1b-F2-09, E1b-F2-10, E1b-F2-11]
  soft: [E1b-F2-COR-01]
  window: [2025-07-09 09:00, 2025-07-09 11:30]

- id: v-u16-rainstorm
  map: utm
  category: weather
  language: zh
  send_time: 2025-07-08 11:00
  subject: "暴雨预警：室外区域积水"
  text: |
    气象台发布暴雨黄色预警，预计今天中午12点到明早8点有强降雨，楼外道路和广场可能积水。
    室外区域请勿通行，室内正常。
    安全管理办公室
  relevant: true
  hard: [outside]
  window: [2025-07-08 12:00, 2025-07-09 08:00]

- id: v-u17-canteen-card
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-11 14:00
  subject: "校园卡系统升级"
  text: |
    7月12日（周六）凌晨0:00-4:00校园卡系统升级，期间食堂、超市暂停刷卡消费，请使用支付宝或微信支付。
    一卡通中心
  relevant: false

- id: v-u18-mailroom-move
  map: utm
  category: service
  language: mixed
  send_time: 2025-07-07 13:00
  subject: "收发室临时搬迁 mailroom moved"
  text: |
    各位老师同学：原1B-104收发室自7月8日起关闭装修两周（至7月22日18:00），
    装修期间不要进入。快递请到1B-102临时收发点领取 (parcels: please pick up in 1B-102)。
    工作时间不变：9:00-17:00。
  relevant: true
  hard: [E1b-F1-03]
  window: [2025-07-08 08:00, 2025-07-22 18:00]

- id: v-u19-inspection-postponed
  map: utm
  category: negative
  language: en
  send_time: 2025-07-09 17:00
  subject: "Elevator inspection postponed - all elevators run normally"
  text: |
    The elevator inspection that was planned for this week has been postponed to August.
    All elevators in the building operate normally this week. No action needed.
  relevant: false

- id: v-u20-ccor-moving
  map: utm
  category: closure
  language: mixed
  send_time: 2025-07-09 16:00
  subject: "C区一楼主走廊 设备搬运"
  text: |
    明天 7/10 13:00-15:00 C区一楼主走廊 moving heavy equipment (大型仪器进场)，走廊封闭，
    请从一楼大厅绕行。The lobby stays open.
    设备处 Li Wei
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-07-10 13:00, 2025-07-10 15:00]

- id: v-u21-printer
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-10 09:30
  subject: "New colour printer in 1A-106"
  text: |
    A new colour printer is installed in the robotics training lab 1A-106. Use your student
    card to print. The old printer in 1B-104 will be removed next week.
  relevant: false

- id: v-d01-1a103-umbau
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 08:15
  subject: "Besprechungsraum 1A-103 am Dienstag gesperrt"
  text: |
    Liebe Kolleginnen und Kollegen,
    der Besprechungsraum 1A-103 im Sektor A (Erdgeschoss) ist am Dienstag, 8.7., ganztaegig
    wegen Umbauarbeiten gesperrt. Bitte weicht fuer Meetings auf den Besprechungsraum 1B-103 aus.
    Viele Gruesse
    Lena Hoffmann
  relevant: true
  hard: [SBa-F1-03]
  window: [2025-07-08 00:00, 2025-07-08 23:59]

- id: v-d02-all-elevators-power
  map: demo
  category: vertical
  language: en
  send_time: 2025-07-09 10:00
  subject: "Power shutdown Saturday: elevators out of service"
  text: |
    Due to work on the main switchboard, the power to the elevators will be shut off on
    Saturday 12 July from 07:00 to 13:00. All elevators are out of service during that time.
    Lights and network stay on.
    Building Services
  relevant: true
  hard: [elevators]
  window: [2025-07-12 07:00, 2025-07-12 13:00]

- id: v-d03-aufzug1-zurueck
  map: demo
  category: end
  language: de
  send_time: 2025-07-12 11:05
  subject: "Aufzug 1 wieder in Betrieb"
  text: |
    Kurze Info: Aufzug 1 (SB-E1) laeuft schon wieder. Aufzug 2 (SB-E2) bleibt noch bis
    15:00 Uhr ausser Betrieb, weil der Techniker die Steuerung tauscht.
    Gruss, Haustechnik (J. Weber)
  relevant: true
  before: [v-d02-all-elevators-power]
  lifted: [SB-E1-F1, SB-E1-F2]
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2025-07-12 11:05, 2025-07-12 15:00]

- id: v-d04-server-room
  map: demo
  category: network
  language: en
  send_time: 2025-07-08 14:20
  subject: "Network switch replacement in server room 1B-190 (Thu evening)"
  text: |
    Hi all,
    on Thursday 10 July from 18:00 to 21:00 we replace the core switch in the ground-floor
    server room 1B-190. The server room is locked for everyone but IT during the work.
    Wi-Fi in the whole B sector on the ground floor will be patchy in that window; the first
    floor and sectors A and C are not affected.
    Cheers, Noah (IT)
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1]
  window: [2025-07-10 18:00, 2025-07-10 21:00]

- id: v-d05-robotics-openlab
  map: demo
  category: crowd
  language: zh
  send_time: 2025-07-09 09:30
  subject: "机器人实验室开放日"
  text: |
    7月11日（周五）13:30-17:00，一楼C区机器人实验室（1C-102）举办开放日，
    参观人员会在C区一楼走廊排队。走廊不封闭，但请配送机器人尽量绕行。
    二楼各实验室不受影响。
    Priya Raman
  relevant: true
  soft: [SBc-F1-COR]
  window: [2025-07-11 13:30, 2025-07-11 17:00]

- id: v-d06-wax-a2
  map: demo
  category: cleaning
  language: en
  send_time: 2025-07-10 12:00
  subject: "Floor waxing - A sector corridor, 2nd floor - Fri night"
  text: |
    Cleaning crew will wax the A sector corridor on the second floor from Friday 11 July 20:00
    to Saturday 12 July 06:00. Do NOT walk or drive on the wet floor. The offices along the
    corridor (2A-201 to 2A-208) cannot be reached during that time.
  relevant: true
  hard: [SBa-F2-COR]
  window: [2025-07-11 20:00, 2025-07-12 06:00]

- id: v-d07-suspicious-package
  map: demo
  category: security
  language: en
  send_time: 2025-07-08 10:42
  subject: "SECURITY ALERT - kitchen 1C-108 cordoned off"
  text: |
    A suspicious package was found in the kitchen 1C-108. Security has cordoned off the kitchen
    and the ground-floor C sector corridor until the police have checked it.
    Do not enter. Staff in C sector offices: leave via the A sector side. Further info follows.
  relevant: true
  hard: [SBc-F1-08, SBc-F1-COR]
  window: [2025-07-08 10:42, open]

- id: v-d08-package-allclear
  map: demo
  category: end
  language: en
  send_time: 2025-07-08 12:15
  subject: "All clear - kitchen and C corridor open again"
  text: |
    Update: the package was a forgotten lunch box. The kitchen 1C-108 and the C sector corridor
    are open again. Thanks for your patience.
  relevant: true
  before: [v-d07-suspicious-package]
  lifted: [SBc-F1-08, SBc-F1-COR]

- id: v-d09-sommerfest
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 13:00
  subject: "Sommerfest am 25. Juli - Anmeldung"
  text: |
    Hallo zusammen,
    unser Sommerfest findet am Freitag, 25. Juli, ab 17 Uhr statt. Bitte tragt euch bis
    Mittwoch in die Liste ein (Salat, Kuchen, Getraenke). Veggie-Optionen gibt es natuerlich.
    Sofia & Jonas
  relevant: false

- id: v-d10-farewell
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-09 15:00
  subject: "Farewell coffee for Mei Chen - Friday 16:00, 2B-203"
  text: |
    Mei is leaving us after five great years! Join us for coffee and cake in the meeting room
    2B-203 on Friday at 16:00. Card for signing is in 1B-102.
  relevant: false

- id: v-d11-coffee
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-10 08:30
  subject: "茶水间新咖啡机"
  text: |
    好消息：一楼茶水间1C-108换了新咖啡机☕，支持扫码付款。用完请清理奶泡管，谢谢！
  relevant: false

- id: v-d12-laser-2b207
  map: demo
  category: time
  language: en
  send_time: 2025-07-08 17:45
  subject: "Laser experiment in 2B-207 - Wed 14:00-16:00"
  text: |
    The embedded systems lab (2B-207) runs a class 4 laser test on Wednesday 9 July from
    14:00 to 16:00. The door is interlocked; no entry for people or robots. Before 14:00 and
    after 16:00 the lab is open as usual.
  relevant: true
  hard: [SBb-F2-07]
  window: [2025-07-09 14:00, 2025-07-09 16:00]

- id: v-d13-paint-2c
  map: demo
  category: renovation
  language: zh
  send_time: 2025-07-10 16:00
  subject: "二楼C区房间刷墙（周末）"
  text: |
    本周末（7月12日8:00至7月13日18:00）二楼C区2C-201至2C-205房间墙面粉刷，
    期间房间内禁止进入，油漆未干请勿触碰。2C-206人机交互实验室和2C-208储藏室照常使用，
    C区二楼走廊可以正常通行。
    后勤 陈师傅
  relevant: true
  hard: [SBc-F2-01, SBc-F2-02, SBc-F2-03, SBc-F2-04, SBc-F2-05]
  window: [2025-07-12 08:00, 2025-07-13 18:00]

- id: v-d14-teppich-2a
  map: demo
  category: renovation
  language: de
  send_time: 2025-07-07 16:30
  subject: "Teppichwechsel in 2A-201 und 2A-202"
  text: |
    Hallo,
    in den Bueros 2A-201 (Hana Novak) und 2A-202 (Omar Haddad) wird von Mittwoch 9.7. 8 Uhr
    bis Donnerstag 10.7. 12 Uhr der Teppich gewechselt. Die Raeume sind in dieser Zeit nicht
    zugaenglich. Der Flur im Sektor A bleibt offen.
    Facility Management
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02]
  window: [2025-07-09 08:00, 2025-07-10 12:00]

- id: v-d15-rain-grounds
  map: demo
  category: weather
  language: en
  send_time: 2025-07-08 07:00
  subject: "Heavy rain - grounds partly flooded"
  text: |
    After last night's storm some paths on the campus grounds are flooded. Please avoid the
    outdoor paths if possible today until about 18:00; they are not closed. Indoor areas are fine.
  relevant: true
  soft: [outside]
  window: [2025-07-08 07:00, 2025-07-08 18:00]

- id: v-d16-hitze
  map: demo
  category: weather
  language: de
  send_time: 2025-07-09 07:30
  subject: "Hitzewarnung"
  text: |
    Der DWD meldet fuer heute bis zu 36 Grad. Bitte genug trinken, Fenster tagsueber schliessen.
    Wasserflaschen gibt es kostenlos in der Kueche 1C-108.
  relevant: false

- id: v-d17-cable-a1
  map: demo
  category: maintenance
  language: en
  send_time: 2025-07-07 17:10
  subject: "Cable works in the A sector corridor (ground floor) Tuesday"
  text: |
    Electricians will lay new cables in the ground-floor A sector corridor on Tuesday 8 July,
    09:00-15:00. The corridor is blocked by open ceiling panels and ladders: no passage.
    For deliveries please use the B sector corridor instead; it is not affected.
    A sector staff (1A-101 to 1A-108) please plan accordingly.
  relevant: true
  hard: [SBa-F1-COR]
  window: [2025-07-08 09:00, 2025-07-08 15:00]

- id: v-d18-stairs-a
  map: demo
  category: vertical
  language: zh
  send_time: 2025-07-08 09:00
  subject: "A区楼梯间粉刷"
  text: |
    7月9日至7月10日A区楼梯间粉刷，楼梯暂停使用，上下楼请走C区楼梯或乘电梯。
  relevant: false

- id: v-d19-science-center
  map: demo
  category: foreign
  language: en
  send_time: 2025-07-10 10:00
  subject: "Science Center lobby closed Friday"
  text: |
    The lobby of the Science Center (building SC, across the road) is closed on Friday 11 July
    for an exhibition set-up. Use the side entrance of the Science Center.
  relevant: false

- id: v-d20-newsletter
  map: demo
  category: crowd
  language: en
  send_time: 2025-07-07 09:00
  subject: "Building newsletter - week 28"
  text: |
    BUILDING NEWS - WEEK 28

    * New colleague: welcome to Elif Yilmaz, who joins us in office 1C-105!
    * Poster session: on Thursday 10 July, 13:00-17:00, the main hall (1B-100) hosts the summer
      poster session. It will be crowded; please avoid passing through the hall with carts or
      robots if you can.
    * The printer in 2B-203 has been repaired.
    * Reminder: the fire alarm test for next month will be announced separately.
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2025-07-10 13:00, 2025-07-10 17:00]

- id: v-d21-washroom-2b
  map: demo
  category: closure
  language: en
  send_time: 2025-07-08 08:05
  subject: "Washroom 2B-205 closed today"
  text: |
    The washroom 2B-205 is closed today (Tue 8 July) until 17:00 because of a burst pipe.
    Please use the washrooms 2A-205 or 2C-204 instead.
  relevant: true
  hard: [SBb-F2-05]
  window: [2025-07-08 08:05, 2025-07-08 17:00]

- id: v-d22-negative-1c106
  map: demo
  category: negative
  language: de
  send_time: 2025-07-09 12:00
  subject: "Korrektur: Labor 1C-106 bleibt offen"
  text: |
    Korrektur zur Mail von heute Morgen: Das Computer-Vision-Labor 1C-106 bleibt geoeffnet!
    Gestrichen wird morgen (Do 10.7., 8-16 Uhr) nur das Buero 1C-105 von Elif Yilmaz,
    das in dieser Zeit nicht betreten werden darf.
  relevant: true
  hard: [SBc-F1-05]
  window: [2025-07-10 08:00, 2025-07-10 16:00]

- id: v-d23-vpn
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2025-07-11 09:00
  subject: "VPN client update 请更新"
  text: |
    IT提醒：VPN客户端需要更新到 v5.2，旧版本7月20日后无法连接。
    Download link on the intranet. Fragen an Noah Fischer (1C-107).
  relevant: false

- id: v-d24-lab-storage
  map: demo
  category: service
  language: zh
  send_time: 2025-07-10 14:30
  subject: "网络实验室设备清点"
  text: |
    7月11日（周五）9:00-12:00 二楼网络实验室2C-202进行资产清点，期间实验室暂停开放，请勿进入。
    需要借用的设备已提前放到二楼2C-208储藏室，请到储藏室领取。
    Marco Bianchi
  relevant: true
  hard: [SBc-F2-02]
  window: [2025-07-11 09:00, 2025-07-11 12:00]

- id: v-d25-wifi-2f-sector
  map: demo
  category: network
  language: mixed
  send_time: 2025-07-11 16:00
  subject: "二楼B区 Wi-Fi 升级 (Sat night)"
  text: |
    周六晚 7/12 23:00 到周日 7/13 01:30，二楼B区 Wi-Fi access points firmware upgrade，
    B区二楼 Wi-Fi 会断几次。一楼和二楼A区、C区不受影响。
  relevant: true
  soft: [SBb-F2]
  window: [2025-07-12 23:00, 2025-07-13 01:30]

- id: v-c01-boiler-e2
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-07 09:40
  subject: "E2一楼开水间开水器检修"
  text: |
    E2一楼电梯厅旁边的开水间明天（7月8日）9:00-11:00更换开水器，期间停止供水并禁止入内。
    需要打水请到E1 B区那边的开水间，不受影响。
    物业
  relevant: true
  hard: ["-1"]
  window: [2025-07-08 09:00, 2025-07-08 11:00]

- id: v-c02-hall-363
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-08 10:00
  subject: "E1a-F1-01报告厅 开学典礼彩排"
  text: |
    7月10日（周四）14:00-17:30 在E1a-F1-01报告厅（363人）举行典礼彩排，
    报告厅门口及大厅会有大量人员聚集。大厅不封闭，请送货车辆及机器人尽量避开大厅。
    报告厅内部彩排期间谢绝无关人员进入。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2025-07-10 14:00, 2025-07-10 17:30]

- id: v-c03-wet-labs
  map: cad
  category: renovation
  language: mixed
  send_time: 2025-07-07 14:30
  subject: "湿实验室 E1d-F1-13 / E1d-F1-14 通风改造"
  text: |
    Dear all，两间测试实验研究室（湿）E1d-F1-13 和 E1d-F1-14 从7月9日 8:00 到 7月12日 18:00
    做通风橱 (fume hood) 改造，施工期间 no entry。
    干实验室 E1d-F1-03~06 照常开放。
    实验室安全办公室
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  window: [2025-07-09 08:00, 2025-07-12 18:00]

- id: v-c04-micro-classrooms
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-09 11:00
  subject: "E2一楼部分微型教室暂停使用"
  text: |
    因线上考试，E2一楼微型教室E2-F1-13、E2-F1-14、E2-F1-16、E2-F1-17
    于7月10日8:00-12:00暂停使用，考试期间考场内禁止进入。
    E2-F1-15空调机房不受影响，E2-F1-08、E2-F1-09等其他微型教室正常上课。
    教务处
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室", "E2-F1-17 微型教室"]
  window: [2025-07-10 08:00, 2025-07-10 12:00]

- id: v-c05-passenger-lift
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-08 08:20
  subject: "E2客梯停运"
  text: |
    E2电梯厅的两部客梯今日起停运检修，修好之前请勿使用，去二楼请走E1大厅的货梯或无障碍电梯。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2025-07-08 08:20, open]

- id: v-c06-lift-back
  map: cad
  category: end
  language: zh
  send_time: 2025-07-11 16:00
  subject: "E2客梯恢复运行"
  text: |
    E2两部客梯检修完毕，已恢复运行，感谢大家的耐心。
  relevant: true
  before: [v-c05-passenger-lift]
  lifted: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]

- id: v-c07-wifi-theory
  map: cad
  category: network
  language: mixed
  send_time: 2025-07-09 14:00
  subject: "理论与计算研究室 Wi-Fi 割接"
  text: |
    信息中心通知：7/10（周四）19:00-22:00 对E1b-F1-07、E1b-F1-08两间理论与计算研究室进行
    无线网络割接 (AP migration)，期间 Wi-Fi 不稳定，有线不受影响。
  relevant: true
  soft: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2025-07-10 19:00, 2025-07-10 22:00]

- id: v-c08-cleaning-toilet
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-08 06:50
  subject: "残卫/清洁间消毒"
  text: |
    今天上午7:30-9:00残卫和清洁间进行消毒，地面湿滑，请勿进入。
  relevant: true
  hard: ["残卫 清洁间"]
  window: [2025-07-08 07:30, 2025-07-08 09:00]

- id: v-c09-balcony-wind
  map: cad
  category: weather
  language: zh
  send_time: 2025-07-10 12:00
  subject: "大风天气 阳台关闭"
  text: |
    受台风外围影响，今天下午起风力较大，阳台即时关闭，风停前禁止进入。室内其他区域正常。
    安保部
  relevant: true
  hard: ["阳台"]
  window: [2025-07-10 12:00, open]

- id: v-c10-lecture
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 10:30
  subject: "讲座：大模型与具身智能"
  text: |
    主讲人：王建国 教授
    时间：7月9日 19:00
    地点：E1a-F1-01 报告厅
    欢迎全校师生参加，无需报名。
  relevant: false

- id: v-c11-dry-lab-range
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-10 09:00
  subject: "干实验室地面翻新"
  text: |
    通知：E1d-F1-03至E1d-F1-05测试实验研究室（干）周六（7月12日）8:00-20:00地面翻新，
    请提前把仪器从地上挪开，施工期间禁止入内。E1d-F1-06 不在本次范围内，下周另行安排。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）"]
  window: [2025-07-12 08:00, 2025-07-12 20:00]

- id: v-c12-offices-d
  map: cad
  category: security
  language: zh
  send_time: 2025-07-09 18:30
  subject: "D区办公室门锁更换"
  text: |
    保卫处：今晚22:00至明早6:00更换E1d-F1-08至E1d-F1-12办公室门锁，期间这几间办公室禁止进入。
    E1d-F1-07不涉及。
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09", "E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  window: [2025-07-09 22:00, 2025-07-10 06:00]

- id: v-c13-meeting
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 09:10
  subject: "组会 group meeting 改到会议室"
  text: |
    大家好，本周组会改到周四下午3点，地点会议室，please bring your slides. Pizza provided 🍕
    —— 刘老师课题组
  relevant: false

- id: v-c14-ahu
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-07 15:00
  subject: "空调机房检修"
  text: |
    7月8日（周二）13:00-17:00，E1d-F1-02空调机房和E2-F1-15空调机房进行季度检修，
    非工作人员禁止进入。检修期间空调可能短暂停机。
  relevant: true
  hard: ["E1d-F1-02 空调机房", "E2-F1-15 空调机房"]
  window: [2025-07-08 13:00, 2025-07-08 17:00]

- id: v-c15-foreign-e3
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-09 08:00
  subject: "E3楼报告厅装修"
  text: |
    E3楼（生命学院）一楼报告厅7月10日至8月31日装修，期间不能预约。
    本楼E1a-F1-01报告厅不受影响。
  relevant: false

- id: v-c16-teaching-labs
  map: cad
  category: time
  language: zh
  send_time: 2025-07-10 20:00
  subject: "教学实验室 本周六夜间设备调试"
  text: |
    E1c-F1-05、E1c-F1-06两间教学实验室周六（7月12日）晚20:00到周日凌晨2:00进行设备调试，
    带电作业，禁止入内。E1c-F1-01 和 E1c-F1-08 照常。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  window: [2025-07-12 20:00, 2025-07-13 02:00]

- id: v-c17-shower
  map: cad
  category: closure
  language: en
  send_time: 2025-07-08 12:00
  subject: "Shower room closed until repair"
  text: |
    The shower room is closed until the water heater is repaired. Please do not enter.
    You can use the showers in the gym in the meantime.
  relevant: true
  hard: ["淋浴"]
  window: [2025-07-08 12:00, open]

- id: v-c18-salary
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-10 10:00
  subject: "7月工资发放时间调整"
  text: |
    财务处通知：7月工资将于7月14日发放，比往常推迟一天，请知悉。
  relevant: false

- id: v-c19-e1b-rooms
  map: cad
  category: closure
  language: mixed
  send_time: 2025-07-11 09:00
  subject: "E1b-F1-04 ~ E1b-F1-06 搬家 moving day"
  text: |
    下周一前我们组搬家：今天(7/11) 13:00-18:00 E1b-F1-04, E1b-F1-05, E1b-F1-06 三间屋里全是箱子，
    请不要进，robot 也进不去 😂 箱子会暂放在E1b-F1-10，但那间不锁，可以正常进出。
  relevant: true
  hard: ["E1b-F1-04", "E1b-F1-05", "E1b-F1-06"]
  window: [2025-07-11 13:00, 2025-07-11 18:00]

- id: v-c20-e2-wc
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-09 07:00
  subject: "保洁联系人变更"
  text: |
    自7月14日起，本楼一楼保洁联系人改为李阿姨（电话 139xxxx5521），卫生间缺纸、垃圾满溢等问题请直接联系她。
    原联系人王阿姨调往E3楼。
  relevant: false

- id: v-c21-firedrill
  map: cad
  category: security
  language: zh
  send_time: 2025-07-11 08:00
  subject: "E2微型教室区消防演练"
  text: |
    今天10:00-10:30 在E2一楼微型教室区做消防疏散演练，参加人员统一到E2门厅集合点名。
    演练期间E2-F1-04至E2-F1-10各微型教室禁止进入。E1楼不参加。
  relevant: true
  hard: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室", "E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2025-07-11 10:00, 2025-07-11 10:30]
