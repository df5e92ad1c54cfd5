# Blind test7 split: written without reading the rules. Do not tune on it.
# Written in the week of Mon 2025-11-17. Windows are local time; "open" = until further
# notice / until the repair is done. Stairs-only closures are marked relevant: false,
# because this robot cannot take stairs anyway.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t7-p01
  map: paper
  category: cleaning
  language: en
  send_time: 2025-11-17 08:30
  subject: "SIST Facilities Weekly - week 47"
  text: |
    Dear colleagues,

    here is what Facility Management has planned for building 1 this week:

    1. Tue 18 Nov, 10:00-10:20 - fire alarm test on the 2nd floor. The alarm will
       sound a few times; NO evacuation is needed, you can keep working.
    2. Thu 20 Nov, 22:00 until Fri 21 Nov, 06:00 - floor polishing of the ground-floor
       main lobby (in front of the E1 lifts). The lobby is closed to all traffic during the
       night work. If you need to get in or out, please use the D-sector entrance.
    3. Fri 21 Nov - the canteen on campus switches to winter opening hours (11:00-13:30,
       17:00-19:00).
    4. Mon 24 Nov - the visitor parking lot P2 will be re-painted; please park elsewhere.

    Thanks for your understanding,
    SIST Facility Management
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2025-11-20 22:00, 2025-11-21 06:00]

- id: t7-p02
  map: paper
  category: closure
  language: zh
  send_time: 2025-11-17 14:12
  subject: "【实验室通知】1D-105 激光雷达标定"
  text: |
    各位老师、同学：

    Mars Lab 将于本周三（11月19日）9:00-18:00 在 1D-105 实验室内进行激光雷达和相机的联合标定，
    标定期间实验室内有激光设备运行，除本组人员外任何人（包括送货机器人）一律不得进入。
    实验室门外的走廊可以正常通行。二楼的 1D-205 不受影响，照常使用。

    给大家带来不便，敬请谅解。
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2025-11-19 09:00, 2025-11-19 18:00]

- id: t7-p03
  map: paper
  category: crowd
  language: en
  send_time: 2025-11-18 16:40
  subject: "Campus Open Day this Saturday - please read"
  text: |
    Hi everyone,

    on Saturday (22 Nov) about 300 high-school students and their parents will visit SIST
    for the Open Day, 09:30 to 15:00.

    - The welcome talks take place in the VIP conference room 1B-109 on the ground floor.
      The room is closed to everybody else that day - please do not enter, not even for
      deliveries.
    - Tour groups will gather in the ground-floor lobby and walk along the main corridor
      of the B sector. Please avoid these two areas during the day if you can; they stay
      open, but it will be very crowded.
    - Lab tours in the D sector are upstairs only and will be guided by volunteers.

    Best,
    Student Affairs Office
  relevant: true
  hard: [E1b-F1-12]
  soft: [E1-F1-COR-01, E1b-F1-COR-01]
  window: [2025-11-22 09:30, 2025-11-22 15:00]

- id: t7-p04
  map: paper
  category: vertical
  language: mixed
  send_time: 2025-11-17 17:05
  subject: "【电梯维保】D区 E2 电梯年检 / E2 lift inspection"
  text: |
    各位好：
    D区电梯厅的两部 E2 电梯将于 11月18日（周二）13:00-17:00 进行年度检验，期间两部电梯全部停用。
    E1 的电梯（大厅和B区那几部）正常运行，please use the E1 lifts instead.
    The two E2 lifts in the D sector will be out of service Tue 18 Nov 13:00-17:00 for the
    annual inspection.
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2025-11-18 13:00, 2025-11-18 17:00]

- id: t7-p05
  map: paper
  category: end
  language: mixed
  send_time: 2025-11-18 16:30
  subject: "Re: 【电梯维保】E2 电梯 update"
  text: |
    更新：E2-P3 已经检验完毕，恢复使用 ✅
    E2-P4 检验时发现钢丝绳磨损，需要更换，继续停用，预计周四（11/20）下班前（18:00）修好。
    P4 is still out of service until Thursday 18:00, P3 is back.
  relevant: true
  hard: [E2-P4]
  soft: []
  window: [2025-11-18 16:30, 2025-11-20 18:00]
  before: [t7-p04]
  lifted: [E2-P3]

- id: t7-p06
  map: paper
  category: network
  language: en
  send_time: 2025-11-17 11:20
  subject: "[IT] Wi-Fi access point replacement, D sector 2F"
  text: |
    Dear users,

    on Wednesday 19 Nov from 10:00 to 14:00 IT will replace the wireless access points in
    the main corridor of the D sector on the 2nd floor and in the small offices
    1D-203.A to 1D-203.E. During this time there will be no Wi-Fi coverage in these areas;
    wired connections are not affected. The D sector on the ground floor is not part of
    this work.

    Regards,
    SIST IT Support
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01, E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2025-11-19 10:00, 2025-11-19 14:00]

- id: t7-p07
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-11-17 09:40
  subject: "SIST 学术讲座：多机器人协同建图"
  text: |
    讲座题目：面向大规模室内环境的多机器人协同建图
    主讲人：李明远 研究员
    时间：2025年11月20日（周四）14:00-15:30
    地点：信息学院 1D-101 会议室
    欢迎感兴趣的老师和同学参加！
  relevant: false

- id: t7-p08
  map: paper
  category: security
  language: en
  send_time: 2025-11-17 19:55
  subject: "Security notice - ground floor balcony locked"
  text: |
    Following an attempted break-in last night, the balcony of the B sector on the ground
    floor has been locked with immediate effect until further notice. Access is only
    possible with an escort from the security office (ext. 6688). Please do not leave
    anything on the balcony.

    Campus Security
  relevant: true
  hard: [E1b-F1-BAL]
  soft: []
  window: [2025-11-17 19:55, open]

- id: t7-p09
  map: paper
  category: crowd
  language: de
  send_time: 2025-11-18 09:15
  subject: "Workshop mit der TUM-Delegation am Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Mittwoch, den 19.11., besucht uns eine Delegation der TU München. Von 10:00 bis
    12:00 Uhr findet im VIP-Konferenzraum 1B-209 (2. Stock) ein Workshop statt. Bitte
    betreten Sie den Raum waehrend des Workshops nicht.
    Vor dem Raum werden sich in den Pausen viele Leute aufhalten - bitte meiden Sie nach
    Moeglichkeit den Hauptflur des B-Sektors im 2. Stock. Der Flur bleibt aber offen.

    Viele Gruesse
    Katrin Mueller (im Namen der Delegation)
  relevant: true
  hard: [E1b-F2-12]
  soft: [E1b-F2-COR-01]
  window: [2025-11-19 10:00, 2025-11-19 12:00]

- id: t7-p10
  map: paper
  category: weather
  language: zh
  send_time: 2025-11-20 15:00
  subject: "【气象预警】明日强对流天气"
  text: |
    接气象台预警，11月21日（周五）全天本区域有强对流天气，伴有大风和短时强降水。
    1. 明天全天室外区域禁止人员和机器人通行，请尽量不要在楼外走动；
    2. 二楼 B 区阳台的门将上锁，明天不开放；
    3. 各楼层室内走廊和大厅不受影响，正常通行。
    后勤保障部
  relevant: true
  hard: [outdoor, E1b-F2-BAL]
  soft: []
  window: [2025-11-21 00:00, 2025-11-21 23:59]

- id: t7-p11
  map: paper
  category: foreign
  language: en
  send_time: 2025-11-17 10:00
  subject: "Gym closed for floor refinishing"
  text: |
    The gym in the Student Activity Center will be closed from 18 Nov to 25 Nov for floor
    refinishing. The swimming pool remains open as usual.
  relevant: false

- id: t7-p12
  map: paper
  category: end
  language: en
  send_time: 2025-11-21 10:30
  subject: "Balcony (ground floor, B sector) open again"
  text: |
    Update from Campus Security: the locks on the ground-floor balcony door have been
    replaced. The balcony is open again and no escort is needed any more.
  relevant: true
  hard: []
  soft: []
  before: [t7-p08]
  lifted: [E1b-F1-BAL]

- id: t7-p13
  map: paper
  category: renovation
  language: zh
  send_time: 2025-11-18 11:00
  subject: "E1c 一楼房间更换地胶"
  text: |
    各位老师：
    E1c 一楼 1A-101 至 1A-105 号房间将于 11月20日（周四）8:00 至 11月21日（周五）18:00 更换地胶，
    施工期间上述房间禁止入内。
    请这几间房的老师同学在周三下班前把个人物品搬到 1A-108 暂存，1A-108 正常开放。
    C区走廊照常通行。
    基建处
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-07, E1c-F1-03]
  soft: []
  window: [2025-11-20 08:00, 2025-11-21 18:00]

- id: t7-p14
  map: paper
  category: cleaning
  language: en
  send_time: 2025-11-18 15:22
  subject: "floor waxing tonight 2F"
  text: |
    🧹 Hi all!
    Cleaning team will wax the floor of the main corridor in the B sector on 2F tonight,
    19:00-23:00 ⚠️
    Wet floor - pls don't walk or drive through 🚫🤖
    The classrooms 1B-201 / 203 / 205 / 207 can still be reached from the lobby side doors 🚪
    Thx!
  relevant: true
  hard: [E1b-F2-COR-01]
  soft: []
  window: [2025-11-18 19:00, 2025-11-18 23:00]

- id: t7-p15
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-11-19 09:00
  subject: "【HR】2025 年度考核 / annual review"
  text: |
    各位老师：
    2025 年度考核表 (annual performance review form) 请于 11月28日前 提交至人事处
    （行政楼 305）。电子版请发到 hr@shanghaitech.edu.cn。
    谢谢！
  relevant: false

- id: t7-p16
  map: paper
  category: network
  language: zh
  send_time: 2025-11-20 17:30
  subject: "【网络中心】周六凌晨核心交换机升级"
  text: |
    各位用户：
    信息中心定于 11月22日（周六）00:00-06:00 对 1 号楼二层 B 区和 D 区的无线网络设备进行升级，
    期间上述区域 Wi-Fi 中断。一楼及二楼 C 区不受影响。
    如有问题请联系 it@shanghaitech.edu.cn
  relevant: true
  hard: []
  soft: [E1b-F2, E1d-F2]
  window: [2025-11-22 00:00, 2025-11-22 06:00]

- id: t7-p17
  map: paper
  category: maintenance
  language: en
  send_time: 2025-11-17 16:00
  subject: "DANGER - HIGH VOLTAGE WORK"
  text: |
    DANGER - HIGH VOLTAGE WORK
    Room 1D-102 closed
    Tue 18.11.  09:00 - 12:00
    Authorised personnel only.
  relevant: true
  hard: [E1d-F1-03]
  soft: []
  window: [2025-11-18 09:00, 2025-11-18 12:00]

- id: t7-p18
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-11-17 07:50
  subject: "第二食堂本周菜单"
  text: |
    周一：红烧狮子头、清炒时蔬
    周二：宫保鸡丁、番茄蛋汤
    周三：糖醋排骨、麻婆豆腐
    周四：清蒸鲈鱼、蒜蓉西兰花
    周五：羊肉串（清真窗口）
    祝大家用餐愉快！
  relevant: false

- id: t7-p19
  map: paper
  category: time
  language: en
  send_time: 2025-11-18 12:10
  subject: "Overnight cable works, ground floor D sector"
  text: |
    Dear all,
    the main corridor of the D sector on the ground floor (in front of rooms 1D-101 to
    1D-108) will be closed from Wednesday 19 Nov 23:00 to Thursday 20 Nov 05:30 for the
    installation of a new cable tray. The offices can be reached again from 05:30.
    Facility Management
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2025-11-19 23:00, 2025-11-20 05:30]

- id: t7-p20
  map: paper
  category: negative
  language: en
  send_time: 2025-11-19 08:45
  subject: "Clarification: fire drill on Thursday"
  text: |
    Several people asked: the fire drill on Thursday morning concerns building E3 only.
    SIST building 1 (all sectors, both floors) is NOT affected - no evacuation, no closed
    doors, lifts run normally.
  relevant: false

- id: t7-p21
  map: paper
  category: crowd
  language: zh
  send_time: 2025-11-19 18:20
  subject: "周五咖啡交流会 ☕"
  text: |
    大家好！本周五（11/21）12:00-13:30 在一楼大厅举行学院咖啡交流会 ☕🍰
    届时大厅人会比较多，大厅不封闭，但请大家尽量避开大厅，可以从 C 区走廊绕行。
    欢迎大家来喝咖啡聊天～
    学院工会
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2025-11-21 12:00, 2025-11-21 13:30]

- id: t7-p22
  map: paper
  category: time
  language: en
  send_time: 2025-11-19 10:05
  subject: "CORRECTION: overnight cable works moved to Thursday night"
  text: |
    Correction to yesterday's notice: the cable tray installation in the ground-floor
    D-sector corridor has been moved by one day. It will now take place from Thursday
    20 Nov 23:00 to Friday 21 Nov 05:30.
    Tonight (Wednesday) the corridor stays open as normal.
    Sorry for the confusion - Facility Management
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2025-11-20 23:00, 2025-11-21 05:30]
  before: [t7-p19]

- id: t7-p23
  map: paper
  category: renovation
  language: de
  send_time: 2025-11-20 09:30
  subject: "Umbau im Buero von Prof. Kneip"
  text: |
    Hallo zusammen,

    wegen Umbauarbeiten ist das Buero von Prof. Kneip im Erdgeschoss vom 24.11. bis
    einschliesslich 28.11. gesperrt. Bitte dort nichts abgeben und auch keine Roboter
    hineinschicken. Sein Buero im Obergeschoss (1B-212) ist weiterhin normal erreichbar,
    Post bitte dorthin.

    Danke und Gruesse
    Jonas
  relevant: true
  hard: [E1b-F1-07]
  soft: []
  window: [2025-11-24 00:00, 2025-11-28 23:59]

- id: t7-p24
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-11-18 08:00
  subject: "Your SIST account password expires in 7 days"
  text: |
    Dear user,
    your SIST account password will expire on 25 Nov 2025. Please reset it at
    https://ids.shanghaitech.edu.cn before that date. If you need help, visit the IT
    service desk in the library, ground floor.
    IT Support
  relevant: false

- id: t7-p25
  map: paper
  category: service
  language: en
  send_time: 2025-11-17 13:00
  subject: "Parcel pick-up point for the D sector this week"
  text: |
    Because the mail room is being moved, parcels for the D sector can be collected this
    week in the 2nd floor meeting room 1D-201, daily 14:00-16:00. The meeting room can be
    booked as usual outside these hours.
  relevant: false

- id: t7-p26
  map: paper
  category: vertical
  language: zh
  send_time: 2025-11-18 17:45
  subject: "C区楼梯扶手维修"
  text: |
    C区靠 1A-111 一侧的楼梯间明天（11月19日）全天进行扶手维修，楼梯封闭，
    请走其它楼梯或乘坐电梯。电梯和走廊不受影响。
  relevant: false

- id: t7-p27
  map: paper
  category: security
  language: mixed
  send_time: 2025-11-20 16:10
  subject: "明天下午 2F VIP room 校务会"
  text: |
    各位，明天（周五 11/21）下午 2F 的 VIP conference room 有校务会，14:00-17:00 禁止进入，
    门口有保安值守。
    需要送茶歇/资料的请在 13:45 之前送到，之后一律不让进。
    二楼其它房间和走廊正常使用。
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2025-11-21 14:00, 2025-11-21 17:00]

- id: t7-p28
  map: paper
  category: irrelevant
  language: de
  send_time: 2025-11-21 11:00
  subject: "Abschlusstreffen TUM-Delegation"
  text: |
    Liebe alle,
    das Abschlusstreffen mit der TUM-Delegation findet am Freitag um 16 Uhr im
    Besprechungsraum 1D-201 statt. Es ist ein kleines Treffen mit acht Personen, es gibt
    keinerlei Einschraenkungen im Gebaeude. Wer Lust hat, ist herzlich eingeladen!
    Katrin
  relevant: false

- id: t7-p29
  map: paper
  category: maintenance
  language: mixed
  send_time: 2025-11-19 13:35
  subject: "Soeren 老师办公室空调漏水"
  text: |
    @所有人 Soeren Schwertfeger 老师二楼的办公室 (1D-203.A) 空调漏水，地上全是水 💧
    物业说今天修不好，修好之前别进去，机器人也别往里送东西了，快递先放 Soeren 一楼的办公室。
  relevant: true
  hard: [E1d-F2-08]
  soft: []
  window: [2025-11-19 13:35, open]
# ---------------------------------------------------------------- utm
- id: t7-u01
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-11-17 10:30
  subject: "保洁通知：D区二楼打蜡"
  text: |
    各位老师同学：
    保洁部定于 11月18日（周二）晚 20:00-22:00 对 D 区二楼主走廊及 1D-201 会议室进行地面打蜡，
    打蜡期间地面湿滑，请勿通行，也请不要安排机器人经过。
    一楼 D 区走廊和 1D-101 会议室照常使用，不受影响。
    物业保洁部
  relevant: true
  hard: [E1d-F2-COR-01, E1d-F2-07]
  soft: []
  window: [2025-11-18 20:00, 2025-11-18 22:00]

- id: t7-u02
  map: utm
  category: vertical
  language: en
  send_time: 2025-11-19 14:00
  subject: "Annual lift inspection - Monday 24 Nov"
  text: |
    Dear building users,

    the annual safety inspection of ALL lifts in building 1 (lobby lifts, B-sector lift and
    the two lifts in the D sector) will take place on Monday 24 Nov, 08:00-12:00. No lift
    will be available during this time. Please plan deliveries between floors before 08:00
    or after 12:00.

    Building Services
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-11-24 08:00, 2025-11-24 12:00]

- id: t7-u03
  map: utm
  category: end
  language: en
  send_time: 2025-11-24 11:10
  subject: "Lifts back in service"
  text: |
    Good news: the inspection finished early. All lifts in building 1 are back in service
    as of 11:10.
  relevant: true
  hard: []
  soft: []
  before: [t7-u02]
  lifted: [elevators]

- id: t7-u04
  map: utm
  category: network
  language: mixed
  send_time: 2025-11-17 15:45
  subject: "C区一楼单号房间 Wi-Fi 故障"
  text: |
    IT 通知：E1c 一楼 odd-numbered rooms（1A-101 ~ 1A-111 单号）的 AP 故障，
    维修完成前这些房间 Wi-Fi 信号很不稳定。维修时间待定（等备件）。
    Robots: 请尽量不要在这些房间里长时间停留。双号房间和 C 区走廊信号正常。
  relevant: true
  hard: []
  soft: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05, E1c-F1-06]
  window: [2025-11-17 15:45, open]

- id: t7-u05
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-11-18 12:00
  subject: "SIST year-end party - registration closes Friday"
  text: |
    Reminder: registration for the SIST year-end party (19 Dec, Grand Hall of the
    conference center) closes this Friday, 21 Nov. Sign up via the form in the staff
    portal. Plus-ones welcome!
  relevant: false

- id: t7-u06
  map: utm
  category: security
  language: zh
  send_time: 2025-11-19 17:00
  subject: "保卫处：外宾来访临时管制"
  text: |
    各位：
    11月20日（周四）上午有外宾来访。09:00-11:30 一楼大厅及 B 区一楼主走廊实行临时管制，
    非工作人员及各类机器人禁止通行。需要进出大楼的请走 D 区入口。
    保卫处
  relevant: true
  hard: [E1-F1-COR-01, E1b-F1-COR-01]
  soft: []
  window: [2025-11-20 09:00, 2025-11-20 11:30]

- id: t7-u07
  map: utm
  category: crowd
  language: en
  send_time: 2025-11-20 18:00
  subject: "Exam tomorrow in 1B-201 and 1B-203"
  text: |
    The midterm exam of CS101 takes place tomorrow (Fri 21 Nov) 09:00-11:00 in the
    classrooms 1B-201 and 1B-203. Nobody may enter the exam rooms during the exam.
    Please keep the 2nd floor corridor of the B sector quiet and avoid it if at all
    possible.
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09]
  soft: [E1b-F2-COR-01]
  window: [2025-11-21 09:00, 2025-11-21 11:00]

- id: t7-u08
  map: utm
  category: renovation
  language: mixed
  send_time: 2025-11-20 10:00
  subject: "E1d 二楼双号房间换窗 window replacement"
  text: |
    各位老师：
    E1d 二楼所有双号房间（1D-202 到 1D-208）下周一至周三（11月24日-26日）更换窗户，
    施工期间禁止入内 (no entry during the works)。
    单号房间和走廊正常使用。
    基建处
  relevant: true
  hard: [E1d-F2-03, E1d-F2-04, E1d-F2-05, E1d-F2-06]
  soft: []
  window: [2025-11-24 00:00, 2025-11-26 23:59]

- id: t7-u09
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-11-19 09:10
  subject: "地下车库划线施工"
  text: |
    车主请注意：11月22日（周六）地下车库 B2 层重新划线，请于周五晚 20:00 前将车辆移出 B2，
    可临时停放在地面停车场。
  relevant: false

- id: t7-u10
  map: utm
  category: maintenance
  language: en
  send_time: 2025-11-18 08:20
  subject: "Restrooms closed - ground floor, B sector"
  text: |
    Due to a leaking pipe, the men's and the women's restrooms on the ground floor of the
    B sector are closed until the repair is done. The accessible restroom next to them
    and the shower room remain open.
    Sorry for the inconvenience.
  relevant: true
  hard: [E1b-F1-MR, E1b-F1-WR]
  soft: []
  window: [2025-11-18 08:20, open]

- id: t7-u11
  map: utm
  category: end
  language: zh
  send_time: 2025-11-20 10:15
  subject: "Re: 外宾来访临时管制 - 部分解除"
  text: |
    外宾已提前离开大厅，一楼大厅的管制现在解除，恢复正常通行。
    B 区一楼主走廊仍管制到 11:30（外宾在 B 区参观）。
  relevant: true
  hard: [E1b-F1-COR-01]
  soft: []
  window: [2025-11-20 10:15, 2025-11-20 11:30]
  before: [t7-u06]
  lifted: [E1-F1-COR-01]

- id: t7-u12
  map: utm
  category: foreign
  language: zh
  send_time: 2025-11-18 14:30
  subject: "E2 三楼停电检修"
  text: |
    E2 三楼配电箱检修，11月19日 13:00-15:00 三楼全层停电，请提前保存好工作。
  relevant: false

- id: t7-u13
  map: utm
  category: weather
  language: en
  send_time: 2025-11-19 07:30
  subject: "Heavy rain this afternoon"
  text: |
    Heavy rain is forecast for this afternoon. The outdoor paths around building 1 will
    be flooded and slippery. Delivery robots must stay indoors from 12:00 to 20:00 today.
    All indoor corridors are fine.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2025-11-19 12:00, 2025-11-19 20:00]

- id: t7-u14
  map: utm
  category: time
  language: en
  send_time: 2025-11-17 10:05
  subject: "Room 1B-204 locked today"
  text: |
    Network cabinet work in 1B-204 today until 15:30 - the room is locked, no entry.
  relevant: true
  hard: [E1b-F2-03]
  soft: []
  window: [2025-11-17 10:05, 2025-11-17 15:30]

- id: t7-u15
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-11-18 10:00
  subject: "Seminar: LiDAR SLAM in the wild"
  text: |
    MARS Lab seminar
    "LiDAR SLAM in the wild - lessons from 3 years of campus mapping"
    Speaker: Dr. Wei Chen
    Thursday 20 Nov, 15:00, meeting room 1D-201
    Coffee and cookies provided.
  relevant: false

- id: t7-u16
  map: utm
  category: negative
  language: zh
  send_time: 2025-11-20 12:00
  subject: "E3 电梯维修不影响 1 号楼"
  text: |
    澄清一下：本周的电梯维修只在 E3 楼进行，1 号楼所有电梯（包括 D 区的两部）运行正常，
    不受影响。
  relevant: false

- id: t7-u17
  map: utm
  category: closure
  language: mixed
  send_time: 2025-11-18 18:30
  subject: "明天拍宣传片"
  text: |
    明天（周三）15:00-17:00 学院宣传片在 Zhang Jiajie 老师的办公室拍摄，
    请勿打扰，人和机器人都不要进去～ 走廊可以正常走。
  relevant: true
  hard: [E1b-F1-06]
  soft: []
  window: [2025-11-19 15:00, 2025-11-19 17:00]

- id: t7-u18
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-11-21 09:30
  subject: "Mars Lab group meeting moved"
  text: |
    各位，本周的 group meeting 改到下周一 10:00，地点还是 1D-205 的小桌子那边。
    Please update your slides.
  relevant: false
# ---------------------------------------------------------------- demo
- id: t7-d01
  map: demo
  category: renovation
  language: de
  send_time: 2025-11-17 09:05
  subject: "Malerarbeiten im Besprechungsraum 1A-103"
  text: |
    Sehr geehrte Damen und Herren,

    wegen Malerarbeiten ist der Besprechungsraum 1A-103 von Dienstag, 18.11., 08:00 Uhr
    bis Mittwoch, 19.11., 17:00 Uhr gesperrt. Bitte weichen Sie fuer Besprechungen in den
    Raum 1B-103 aus, der fuer diese Zeit freigehalten wird.

    Mit freundlichen Gruessen
    Ihr Gebaeudemanagement
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2025-11-18 08:00, 2025-11-19 17:00]

- id: t7-d02
  map: demo
  category: vertical
  language: en
  send_time: 2025-11-18 16:00
  subject: "Both lifts out of service Thursday"
  text: |
    Dear all,
    on Thursday 20 Nov, 09:00-16:00, both lifts of the SB building (lift 1 and lift 2)
    will be out of service on both floors for the replacement of the control units.
    Please carry heavy items upstairs before 09:00.
    Facility Team
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-11-20 09:00, 2025-11-20 16:00]

- id: t7-d03
  map: demo
  category: end
  language: en
  send_time: 2025-11-20 12:40
  subject: "Re: Both lifts out of service Thursday - update"
  text: |
    Update 12:40: lift 1 is running again.
    Lift 2 stays out of service - a spare part is missing. Expected back tomorrow (Fri)
    at noon.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2025-11-20 12:40, 2025-11-21 12:00]
  before: [t7-d02]
  lifted: [SB-E1-F1, SB-E1-F2]

- id: t7-d04
  map: demo
  category: crowd
  language: de
  send_time: 2025-11-19 11:00
  subject: "Abschiedsfeier fuer Noah am Freitag 🎉"
  text: |
    Liebe Kolleg*innen,

    am Freitag (21.11.) feiern wir ab 15 Uhr bis ca. 18 Uhr in der Kueche im C-Sektor
    (Erdgeschoss) den Abschied von Noah Fischer. Es wird eng: In der Kueche und auf dem
    Flur des C-Sektors im Erdgeschoss werden viele Leute stehen - bitte, wenn moeglich,
    ausweichen. Gesperrt ist nichts.
    Kuchenspenden sind willkommen! 🎂

    Elif
  relevant: true
  hard: []
  soft: [SBc-F1-08, SBc-F1-COR]
  window: [2025-11-21 15:00, 2025-11-21 18:00]

- id: t7-d05
  map: demo
  category: network
  language: en
  send_time: 2025-11-18 10:30
  subject: "Network maintenance Wednesday evening"
  text: |
    Hi,
    IT will do maintenance on the core switch in the server room on the second floor
    (2B-290) on Wednesday 19 Nov, 18:00-22:00.
    - The server room door will be open and technicians are working inside: please do not
      enter the server room.
    - The Wi-Fi on the whole second floor may drop several times during the evening.
    The ground floor network is not affected.
    IT Helpdesk
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SB-F2]
  window: [2025-11-19 18:00, 2025-11-19 22:00]

- id: t7-d06
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-11-18 14:00
  subject: "A区一楼走廊打蜡"
  text: |
    保洁通知：
    今天（11月18日 周二）18:00 起对 A 区一楼走廊进行拖地打蜡，约两小时（到 20:00），
    地面湿滑，禁止通行。需要去 A 区一楼办公室的请稍后再去，经过的请从 B 区绕行。
  relevant: true
  hard: [SBa-F1-COR]
  soft: []
  window: [2025-11-18 18:00, 2025-11-18 20:00]

- id: t7-d07
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-11-17 08:00
  subject: "Speiseplan KW 47"
  text: |
    Montag: Schnitzel mit Kartoffelsalat
    Dienstag: Gemuese-Curry (vegan)
    Mittwoch: Kaesespaetzle
    Donnerstag: Fischstaebchen
    Freitag: Currywurst mit Pommes
    Guten Appetit! Ihr Kantinenteam
  relevant: false

- id: t7-d08
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-11-17 11:00
  subject: "Travel reimbursement deadline"
  text: |
    Friendly reminder from Finance: please submit all travel reimbursement forms for
    2025 by 30 November. Late forms cannot be processed this year.
  relevant: false

- id: t7-d09
  map: demo
  category: security
  language: mixed
  send_time: 2025-11-17 16:20
  subject: "⚠️ 2楼 storage room 门锁坏了"
  text: |
    ⚠️ 保安通知
    二楼 storage room (2C-208) 的门锁坏了，里面有贵重设备，until further notice 禁止进入。
    如确实需要取东西，请到一楼 lobby 前台登记领钥匙，由保安陪同。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2025-11-17 16:20, open]

- id: t7-d10
  map: demo
  category: time
  language: zh
  send_time: 2025-11-20 09:00
  subject: "一楼机房 UPS 更换（跨夜）"
  text: |
    各位：
    一楼服务器机房（1B-190）UPS 更换安排在 11月21日（周五）22:00 至 11月22日（周六）04:00。
    期间机房禁止进入；B 区一楼走廊部分区域会堆放设备，请尽量绕行，走廊不封闭。
    二楼机房不受影响。
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1-COR]
  window: [2025-11-21 22:00, 2025-11-22 04:00]

- id: t7-d11
  map: demo
  category: renovation
  language: en
  send_time: 2025-11-19 15:00
  subject: "Office refurbishment 2A-201 to 2A-204"
  text: |
    Dear colleagues,
    rooms 2A-201 to 2A-204 will be refurbished from Monday 24 Nov to Wednesday 26 Nov
    (new carpets and lighting). The rooms are closed during this time. The occupants are
    temporarily relocated to the meeting room 2B-203 - please bring mail and deliveries
    there.
    Facility Team
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  soft: []
  window: [2025-11-24 00:00, 2025-11-26 23:59]

- id: t7-d12
  map: demo
  category: renovation
  language: en
  send_time: 2025-11-20 11:30
  subject: "Correction: refurbishment 2A-201 to 2A-203 only"
  text: |
    Correction to yesterday's mail: the refurbishment (24-26 Nov) covers rooms 2A-201 to
    2A-203 only. Clara Dubois' office 2A-204 is NOT refurbished and stays open.
    Everything else as announced.
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03]
  soft: []
  window: [2025-11-24 00:00, 2025-11-26 23:59]
  before: [t7-d11]
  lifted: [SBa-F2-04]

- id: t7-d13
  map: demo
  category: weather
  language: de
  send_time: 2025-11-19 16:45
  subject: "Sturmwarnung fuer Donnerstag"
  text: |
    Achtung, Sturmwarnung! Am Donnerstag, 20.11., ist das gesamte Aussengelaende von
    10:00 bis 18:00 Uhr gesperrt. Bitte bleiben Sie im Gebaeude. Der Haupteingang bleibt
    offen, die Eingangshalle kann normal genutzt werden.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2025-11-20 10:00, 2025-11-20 18:00]

- id: t7-d14
  map: demo
  category: closure
  language: zh
  send_time: 2025-11-19 09:20
  subject: "今天下午面试，请勿打扰"
  text: |
    Priya Raman 老师办公室今天（11/19）下午 2 点到 4 点有面试，
    请勿打扰，机器人不要进去送东西，快递请放到隔壁厨房门口的桌子上。
  relevant: true
  hard: [SBc-F1-01]
  soft: []
  window: [2025-11-19 14:00, 2025-11-19 16:00]

- id: t7-d15
  map: demo
  category: maintenance
  language: en
  send_time: 2025-11-20 14:00
  subject: "Pest control - sector B, 2nd floor, Saturday"
  text: |
    Pest control will treat sector B on the second floor (all rooms and the corridor) on
    Saturday 22 Nov, 08:00-14:00. Do not enter the treated area during this time. Sector B
    on the ground floor and sectors A and C on the second floor are not affected.
  relevant: true
  hard: [SBb-F2]
  soft: []
  window: [2025-11-22 08:00, 2025-11-22 14:00]

- id: t7-d16
  map: demo
  category: crowd
  language: mixed
  send_time: 2025-11-19 20:15
  subject: "[WeChat] SB building 群"
  text: |
    Mei Chen：各位 📢 明天（周四）上午 9点-12点 embedded systems lab 搬设备 🚚
    Mei Chen：2B 走廊会有很多箱子 📦 大家尽量别走那边
    Mei Chen：lab 门口完全堵住了，别进 lab 🙏🙏
    Lukas Brandt：收到 👍
  relevant: true
  hard: [SBb-F2-07]
  soft: [SBb-F2-COR]
  window: [2025-11-20 09:00, 2025-11-20 12:00]

- id: t7-d17
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-11-18 09:00
  subject: "Python 入门讲座"
  text: |
    本周五下午 3 点在 1A-108 教室有 Python 入门讲座，约 20 人，欢迎参加！
  relevant: false

- id: t7-d18
  map: demo
  category: foreign
  language: en
  send_time: 2025-11-18 13:15
  subject: "SC building lobby closed"
  text: |
    The lobby of the new Science Centre (building SC) is closed from 18 to 21 Nov for the
    installation of an art exhibition. Please use the north entrance of SC.
  relevant: false

- id: t7-d19
  map: demo
  category: end
  language: de
  send_time: 2025-11-21 15:30
  subject: "Lagerraum 2C-208 wieder offen"
  text: |
    Hallo zusammen,
    das Schloss des Lagerraums 2C-208 wurde ausgetauscht. Die Sperrung ist aufgehoben,
    der Raum kann wieder normal genutzt werden.
    Gruss, Sicherheitsdienst
  relevant: true
  hard: []
  soft: []
  before: [t7-d09]
  lifted: [SBc-F2-08]

- id: t7-d20
  map: demo
  category: negative
  language: en
  send_time: 2025-11-18 08:30
  subject: "Fire alarm test on Wednesday - SA building only"
  text: |
    Heads-up: the fire alarm test on Wednesday morning is for the SA building only.
    There will be no alarms, no evacuation and no lift recall in SB.
  relevant: false

- id: t7-d21
  map: demo
  category: maintenance
  language: zh
  send_time: 2025-11-19 17:00
  subject: "二楼卫生间管道维修"
  text: |
    明天（11月20日）14:00-16:00 二楼所有卫生间管道维修，暂停使用，请勿进入。
    一楼卫生间正常使用。
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2025-11-20 14:00, 2025-11-20 16:00]

- id: t7-d22
  map: demo
  category: security
  language: en
  send_time: 2025-11-21 09:00
  subject: "Fire drill - Tuesday 25 Nov"
  text: |
    A fire drill will be held on Tuesday 25 Nov from 10:00 to 10:30. When the alarm
    sounds, the lifts are recalled to the ground floor and cannot be used until the end of
    the drill. Everybody leaves the building by the stairs and gathers outside in front of
    the main entrance. Corridors and rooms are not closed.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-11-25 10:00, 2025-11-25 10:30]

- id: t7-d23
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-11-19 12:30
  subject: "Lost and found"
  text: |
    A black umbrella and a blue water bottle were found in the main hall. You can collect
    them at the reception desk in the main hall, Mon-Fri 09:00-17:00.
  relevant: false

- id: t7-d24
  map: demo
  category: closure
  language: en
  send_time: 2025-11-20 17:00
  subject: "Film shooting in the main hall on Saturday"
  text: |
    A film crew will shoot a promotional video in the main hall on Saturday 22 Nov,
    10:00-16:00. The hall will be cordoned off and nobody may pass through it. Please use
    the corridors of sector A or sector C to get from one side of the building to the
    other.
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2025-11-22 10:00, 2025-11-22 16:00]

- id: t7-d25
  map: demo
  category: cleaning
  language: de
  send_time: 2025-11-18 10:10
  subject: "Teppichreinigung im Buero von Frau Hoffmann"
  text: |
    Hallo,
    am Donnerstag (20.11.) wird von 08:00 bis 11:00 Uhr der Teppich im Buero von Lena
    Hoffmann im Obergeschoss gereinigt. Bitte das Buero in dieser Zeit nicht betreten.
    Ihr Buero im Erdgeschoss ist nicht betroffen.
  relevant: true
  hard: [SBb-F2-06]
  soft: []
  window: [2025-11-20 08:00, 2025-11-20 11:00]

- id: t7-d26
  map: demo
  category: service
  language: zh
  send_time: 2025-11-17 12:00
  subject: "咖啡机更换"
  text: |
    C区一楼厨房的咖啡机明天（周二）上午 10 点到 12 点更换新机器，安装期间厨房关闭，请勿进入。
    二楼没有厨房，想喝咖啡的同学可以去 A 区一楼会议室旁边的自动售货机。
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2025-11-18 10:00, 2025-11-18 12:00]
# ---------------------------------------------------------------- cad
- id: t7-c01
  map: cad
  category: closure
  language: zh
  send_time: 2025-11-18 10:40
  subject: "【安全】E1d-F1-13 湿实验室试剂泄漏"
  text: |
    各位老师、同学：
    今天上午 E1d-F1-13 测试实验研究室（湿）发生少量试剂泄漏，目前已封闭处理，
    在另行通知前任何人员及机器人不得进入。
    隔壁的 E1d-F1-14 湿实验室经检测未受影响，可以正常使用。
    实验室与设备管理处
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2025-11-18 10:40, open]

- id: t7-c02
  map: cad
  category: end
  language: zh
  send_time: 2025-11-20 16:50
  subject: "E1d-F1-13 湿实验室恢复开放"
  text: |
    经环保公司检测，E1d-F1-13 湿实验室已清理完毕，空气检测合格，
    自即日起恢复开放，感谢大家的配合。
  relevant: true
  hard: []
  soft: []
  before: [t7-c01]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]

- id: t7-c03
  map: cad
  category: crowd
  language: zh
  send_time: 2025-11-18 09:30
  subject: "周四新生学术报告会"
  text: |
    11月20日（周四）14:00-17:00 在报告厅（363座）举行新生学术报告会。
    1. 报告期间报告厅内禁止机器人进入；
    2. 开场前和散场时报告厅门口的大厅、电梯厅人员密集，请机器人尽量避开大厅，大厅不封闭；
    3. E2 那边的电梯厅不受影响。
    学院办公室
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2025-11-20 14:00, 2025-11-20 17:00]

- id: t7-c04
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-11-18 17:00
  subject: "开水间除垢"
  text: |
    明天（周三）上午 9:00-11:00 对 E2 电梯厅旁边的开水间进行开水器除垢，
    期间暂停使用，请勿进入。B 区那边的开水间正常供应开水。
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2025-11-19 09:00, 2025-11-19 11:00]

- id: t7-c05
  map: cad
  category: closure
  language: zh
  send_time: 2025-11-19 15:00
  subject: "周五考试考场安排"
  text: |
    各位同学：
    11月21日（周五）全天 E2 一楼微型教室 E2-F1-04 至 E2-F1-10 作为期中考试考场，
    非考试人员禁止进入考场。E2-F1-11 及以后的教室正常上课。
    教务处
  relevant: true
  hard: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室", "E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2025-11-21 00:00, 2025-11-21 23:59]

- id: t7-c06
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-11-19 11:00
  subject: "组会时间调整"
  text: |
    理论与计算研究室本周四下午的组会改到 15:00 开始，地点不变，请大家准时参加。
  relevant: false

- id: t7-c07
  map: cad
  category: network
  language: mixed
  send_time: 2025-11-18 16:00
  subject: "IT: E1d 一楼办公室 AP 更换"
  text: |
    IT 通知：明天（11/19）10:00-12:00 更换 E1d 一楼办公室 E1d-F1-08 ~ E1d-F1-12 的无线 AP，
    期间这几间办公室 no Wi-Fi。有线网络不受影响。
  relevant: true
  hard: []
  soft: ["办公室 E1d-F1-08", "办公室 E1d-F1-09", "E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  window: [2025-11-19 10:00, 2025-11-19 12:00]

- id: t7-c08
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-11-17 17:30
  subject: "E2 一楼空调机房设备检修"
  text: |
    E2 一楼空调机房明天（11月18日）8:30-17:30 进行设备检修，非维修人员禁止入内。
    其它空调机房不涉及。
  relevant: true
  hard: ["E2-F1-15 空调机房"]
  soft: []
  window: [2025-11-18 08:30, 2025-11-18 17:30]

- id: t7-c09
  map: cad
  category: renovation
  language: zh
  send_time: 2025-11-20 14:20
  subject: "B区阳台防水施工"
  text: |
    B 区阳台下周一至周五（11月24日-28日）进行防水施工，施工期间阳台封闭。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2025-11-24 00:00, 2025-11-28 23:59]

- id: t7-c10
  map: cad
  category: maintenance
  language: en
  send_time: 2025-11-17 09:10
  subject: "Shower room closed"
  text: |
    The shower room in the B sector is closed until further notice - there is water on the
    floor and the drain is blocked. The toilets next to it are fine.
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2025-11-17 09:10, open]

- id: t7-c11
  map: cad
  category: foreign
  language: zh
  send_time: 2025-11-18 08:00
  subject: "一食堂二楼装修"
  text: |
    一食堂二楼 11月22日-12月6日 装修，暂停营业，请同学们到一楼或二食堂就餐。
  relevant: false

- id: t7-c12
  map: cad
  category: closure
  language: zh
  send_time: 2025-11-18 11:30
  subject: "教学实验室资产盘点"
  text: |
    本周四（11月20日）9:00-16:00 对 E1c 一楼教学实验室 E1c-F1-05 和 E1c-F1-06 进行资产盘点，
    盘点期间不得入内。E1c-F1-08 教学实验室照常上课。
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2025-11-20 09:00, 2025-11-20 16:00]

- id: t7-c13
  map: cad
  category: time
  language: mixed
  send_time: 2025-11-19 09:45
  subject: "D区会议室投影仪维修"
  text: |
    今天 D 区的小会议室（E1d-F1-02 空调机房隔壁那间）投影仪维修 until 16:00，
    维修期间不能使用，也请不要进去。
  relevant: true
  hard: ["会议室"]
  soft: []
  window: [2025-11-19 09:45, 2025-11-19 16:00]

- id: t7-c14
  map: cad
  category: crowd
  language: zh
  send_time: 2025-11-21 17:00
  subject: "下周一早上迎新"
  text: |
    下周一（11/24）早上 8:00-8:30 在 E2 电梯厅门厅迎接新同学，人会很多，
    麻烦大家（包括送货机器人）尽量绕一下，不封闭～ 🙏
  relevant: true
  hard: []
  soft: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2025-11-24 08:00, 2025-11-24 08:30]

- id: t7-c15
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-11-17 10:00
  subject: "统一身份认证密码重置提醒"
  text: |
    您的统一身份认证密码将于 7 天后过期，请登录 ids.shanghaitech.edu.cn 修改密码。
    如忘记密码，请携带校园卡到信息中心服务台办理。
  relevant: false

- id: t7-c16
  map: cad
  category: cleaning
  language: en
  send_time: 2025-11-17 18:00
  subject: "Deep cleaning - D sector toilets"
  text: |
    Deep cleaning of the men's and women's toilets in the D sector (next to the offices
    E1d-F1-08 to E1d-F1-12) on Tuesday 18 Nov, 13:00-15:00. Both toilets are closed during
    the cleaning. The toilets in the E1c and E2 areas are open.
  relevant: true
  hard: ["女卫生间", "男卫生间"]
  soft: []
  window: [2025-11-18 13:00, 2025-11-18 15:00]

- id: t7-c17
  map: cad
  category: renovation
  language: zh
  send_time: 2025-11-20 10:00
  subject: "E1b-F1-10 / E1b-F1-11 打通改造"
  text: |
    各位老师：
    E1b-F1-10 和 E1b-F1-11 两间房将打通改造，11月24日（周一）开工，12月5日（周五）完工。
    施工期间两间房禁止进入，施工人员从室外直接进出，B 区走廊正常通行。
    隔壁 E1b-F1-12 不受影响。
  relevant: true
  hard: ["E1b-F1-10", "E1b-F1-11"]
  soft: []
  window: [2025-11-24 00:00, 2025-12-05 23:59]

- id: t7-c18
  map: cad
  category: service
  language: zh
  send_time: 2025-11-17 09:00
  subject: "本周快递临时存放点"
  text: |
    本周快递临时存放在 E1d-F1-07，每天 14:00-17:00 可以领取，请大家及时取件。
  relevant: false

- id: t7-c19
  map: cad
  category: closure
  language: zh
  send_time: 2025-11-19 10:30
  subject: "更正：资产盘点房间调整"
  text: |
    更正：周四（11月20日）9:00-16:00 的资产盘点房间调整为 E1c-F1-06 和 E1c-F1-08 两间教学实验室，
    E1c-F1-05 不再盘点，正常开放。
    之前通知有误，抱歉。
  relevant: true
  hard: ["E1c-F1-06 教学实验室", "E1c-F1-08 教学实验室"]
  soft: []
  window: [2025-11-20 09:00, 2025-11-20 16:00]
  before: [t7-c12]
  lifted: ["E1c-F1-05 教学实验室"]

- id: t7-c20
  map: cad
  category: negative
  language: zh
  send_time: 2025-11-20 08:30
  subject: "本周消防演练范围"
  text: |
    通知：本周五的消防演练只在 E2 二楼进行。一楼（包括电梯厅、大厅和报告厅）不受影响，
    正常通行。
  relevant: false

- id: t7-c21
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-11-21 12:00
  subject: "微型教室 booking system"
  text: |
    从下周起 E2 微型教室的预约统一走新的 booking system，
    老系统 12月1日 停用。有问题联系教务处 王老师。
  relevant: false

- id: t7-c22
  map: cad
  category: crowd
  language: zh
  send_time: 2025-11-17 13:00
  subject: "理论与计算研究室搬家"
  text: |
    各位：
    E1b-F1-07 理论与计算研究室 今天 14:00-17:00 搬家，门口和房间里全是箱子，禁止进入。
    B 区走廊会有推车来回，不封闭，但请尽量别走。
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室"]
  soft: ["room_248"]
  window: [2025-11-17 14:00, 2025-11-17 17:00]
