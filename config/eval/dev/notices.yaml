# Dev split: written without reading the rules; the rules are tuned on it.
# Notices are assumed to be received in the week of Monday 2025-07-07.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:

# ---------------------------------------------------------------- paper
- id: d-p-01
  map: paper
  category: closure
  language: en
  send_time: 2025-07-07 09:10
  subject: "Lab safety inspection - 1D-104 and 1D-106 sealed"
  text: |
    Dear colleagues,

    as part of the annual lab safety inspection, rooms 1D-104 and 1D-106
    (ground floor, D sector) will be sealed from Tuesday 8 July 08:00 until
    Thursday 10 July 18:00. Nobody may enter during this period, including
    cleaning staff and delivery robots. Please move anything you need out
    of these rooms before Monday evening.

    Thanks,
    Lab Safety Office, SIST
  relevant: true
  hard: [E1d-F1-04, E1d-F1-05]
  soft: []
  window: [2025-07-08 08:00, 2025-07-10 18:00]

- id: d-p-02
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 14:30
  subject: "1B-202、1B-204 办公室翻新施工通知"
  text: |
    各位老师、同学：
    1号楼B区二楼 1B-202、1B-204 两间办公室将进行翻新（墙面粉刷、更换地板），
    施工时间：7月9日（周三）08:00 至 7月18日（周五）18:00，施工期间两间办公室禁止进入。
    另：建材临时堆放在两间办公室门口的B区二楼侧走廊（通往5号楼梯那一段），
    该段通道狭窄，请尽量不要经过。
    给大家带来的不便敬请谅解。
    后勤保障处
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03]
  soft: [E1b-F2-COR-03]
  window: [2025-07-09 08:00, 2025-07-18 18:00]

- id: d-p-03
  map: paper
  category: cleaning
  language: mixed
  send_time: 2025-07-08 10:05
  subject: "【保洁通知】一楼大厅打蜡 floor waxing"
  text: |
    【保洁通知 Cleaning notice】
    本周三（7/9）晚 19:00–23:00 对1号楼一楼大厅（lobby）进行地面打蜡 floor waxing，
    期间大厅禁止通行。进出大楼请走D区东侧门（D区一楼侧走廊出口）。
    Lobby closed Wed 19:00-23:00, please use the D sector east door.
    物业 保洁组
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2025-07-09 19:00, 2025-07-09 23:00]

- id: d-p-04
  map: paper
  category: vertical
  language: en
  send_time: 2025-07-08 16:40
  subject: "E2 elevators annual inspection on Thursday"
  text: |
    Hi all,
    the two E2 elevators in the D sector (P3 and P4) will be out of service
    on Thursday 10 July from 13:00 to 17:00 for the annual inspection by the
    Special Equipment Inspection Institute.
    The E1 elevators in the main lobby are NOT affected and run as usual.
    Best regards,
    Building Management
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2025-07-10 13:00, 2025-07-10 17:00]

- id: d-p-05
  map: paper
  category: end
  language: en
  send_time: 2025-07-10 15:20
  subject: "Update: E2 elevators"
  text: |
    Update on today's elevator inspection: E2-P3 passed and is back in
    service. E2-P4 failed the door-sensor test and remains out of service
    until tomorrow (Friday) 12:00, when the part is replaced.
  relevant: true
  before: [d-p-04]
  lifted: [E2-P3]
  hard: [E2-P4]
  soft: []
  window: [2025-07-10 15:20, 2025-07-11 12:00]

- id: d-p-06
  map: paper
  category: network
  language: zh
  send_time: 2025-07-07 11:00
  subject: "无线网络升级通知（D区二楼）"
  text: |
    信息中心通知：
    定于7月8日（周二）22:00 至次日（周三）02:00，对信息学院1号楼D区二楼的无线AP进行固件升级，
    升级期间该区域 Wi-Fi（ShanghaiTech、eduroam）将间断性中断，有线网络不受影响。
    如有疑问请联系 IT 服务台 x2333。
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2025-07-08 22:00, 2025-07-09 02:00]

- id: d-p-07
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-07-09 09:30
  subject: "Mars Lab open house 周五下午"
  text: |
    大家好～ Mars Lab open house 本周五 14:00-17:00 在 1D-105（一楼）举行，
    欢迎来玩！预计参观者会比较多，D区一楼主走廊会很挤，路过的话麻烦尽量绕行 :)
    Visitors expected, D sector 1F main corridor will be crowded.
  relevant: true
  hard: []
  soft: [E1d-F1-13, E1d-F1-COR-01]
  window: [2025-07-11 14:00, 2025-07-11 17:00]

- id: d-p-08
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 08:45
  subject: "SIST Seminar: Lifelong mapping with topometric graphs"
  text: |
    SIST Seminar Series
    Speaker: Dr. Anna Kowalczyk (TU Munich)
    Title: Lifelong mapping with topometric graphs
    Time: Wednesday 9 July, 10:00-11:30
    Venue: meeting room 1D-201
    Coffee and snacks will be provided. All are welcome!
  relevant: false

- id: d-p-09
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 07:50
  subject: "第二食堂本周特色菜"
  text: |
    第二食堂本周特色菜：周一 红烧狮子头，周二 酸菜鱼，周三 葱油拌面，
    周四 小龙虾（限量），周五 糖醋排骨。晚餐营业时间延长至20:30。
  relevant: false

- id: d-p-10
  map: paper
  category: weather
  language: zh
  send_time: 2025-07-10 09:00
  subject: "台风预警：室外区域及阳台暂停使用"
  text: |
    【防汛防台】受台风"丹娜丝"影响，预计7月10日夜间至11日上午有大风和强降雨。
    自7月10日（周四）18:00 起至7月11日（周五）12:00，学院楼外室外区域禁止人员及设备进入，
    各楼层阳台门上锁，禁止进入阳台。请各实验室检查门窗，收好室外设备。
    安全保卫处
  relevant: true
  hard: [outdoor, E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2025-07-10 18:00, 2025-07-11 12:00]

- id: d-p-11
  map: paper
  category: security
  language: en
  send_time: 2025-07-11 10:12
  subject: "URGENT: 2F lobby cordoned off"
  text: |
    URGENT - an unattended bag was reported in the 2nd floor lobby, in front
    of the E1 elevators. Campus security has cordoned off the 2F lobby.
    Do not enter until security has cleared the area; we will send an
    all-clear message.
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2025-07-11 10:12, open]

- id: d-p-12
  map: paper
  category: foreign
  language: zh
  send_time: 2025-07-08 13:00
  subject: "生命学院大楼一楼大厅封闭"
  text: |
    生命科学与技术学院（SLST）大楼一楼大厅因吊顶维修，7月9日至7月12日封闭，
    请从该楼北门进出。信息学院大楼不受影响。
  relevant: false

- id: d-p-13
  map: paper
  category: negative
  language: en
  send_time: 2025-07-10 17:05
  subject: "Carpet cleaning 1A-201 / 1A-203 on Saturday"
  text: |
    Carpet deep-cleaning will take place on Saturday 12 July 08:00-12:00 in
    rooms 1A-201 and 1A-203 (2nd floor). Please keep out of these two rooms
    while the carpet dries.
    The corridor in front of the rooms and the 2F lobby remain open as usual.
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02]
  soft: []
  window: [2025-07-12 08:00, 2025-07-12 12:00]

- id: d-p-14
  map: paper
  category: time
  language: zh
  send_time: 2025-07-11 16:00
  subject: "机器人实训室（1A-106）下周整周封闭"
  text: |
    各位同学：机器人实训室 1A-106 下周（7月14日周一 00:00 至 7月18日周五 23:59）
    进行设备搬迁和重新布线，整周封闭，课程改为线上。有问题请联系实训室管理员刘老师。
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2025-07-14 00:00, 2025-07-18 23:59]

- id: d-p-15
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 10:30
  subject: "Action required: your SIST account password expires in 7 days"
  text: |
    Dear user,
    the password of your SIST account will expire on 14 July 2025. Please
    change it at https://passport.example.edu before then. IT will never ask
    you for your password by e-mail.
    IT Service Desk
  relevant: false

- id: d-p-16
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 09:15
  subject: "暑期行政值班安排 Summer admin duty roster"
  text: |
    学院办公室暑期值班安排 / Summer duty roster:
    7月14日起，行政办公室工作日 9:00-16:00 有人值班，报销材料请在周二、周四提交。
    Reimbursement documents on Tue/Thu only. 联系人：Wang Li, ext. 2108。
  relevant: false

- id: d-p-17
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-09 08:20
  subject: "B区6号楼梯扶手维修"
  text: |
    B区主走廊尽头的6号楼梯（E1-ST-06）7月9日全天进行扶手焊接维修，楼梯封闭，
    上下楼请使用5号楼梯或电梯。
  relevant: false

- id: d-p-18
  map: paper
  category: maintenance
  language: en
  send_time: 2025-07-08 08:30
  subject: "Sprinkler maintenance - B sector ground floor corridor"
  text: |
    Fire sprinkler maintenance in the main corridor of the B sector, ground
    floor, on Wednesday 9 July 09:00-11:30. Ladders and tools will block the
    corridor; it is closed for the duration of the works. Offices stay
    accessible before 09:00 and after 11:30.
  relevant: true
  hard: [E1b-F1-COR-01]
  soft: []
  window: [2025-07-09 09:00, 2025-07-09 11:30]

- id: d-p-19
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-09 12:00
  subject: "地下车库B1划线施工"
  text: |
    地下车库B1层周末（7月12日-13日）重新划线，期间B1停车位暂停使用，
    请将车辆停放至地面P3停车场。
  relevant: false

- id: d-p-20
  map: paper
  category: service
  language: mixed
  send_time: 2025-07-07 12:10
  subject: "快递代收点调整 parcel pickup"
  text: |
    通知：本周起快递统一放在一楼大厅服务台，请凭取件码自取。
    Parcels are now held at the front desk in the ground floor lobby, pick up with your code.
  relevant: false

- id: d-p-21
  map: paper
  category: closure
  language: en
  send_time: 2025-07-09 17:45
  subject: "Water leak in 1D-203.A"
  text: |
    Hi,
    there is a water leak from the ceiling in 1D-203.A (Prof. Schwertfeger's
    office, 2nd floor). The room is closed until the repair is done - the
    plumbers will first have to open the ceiling. Please don't send anything
    there in the meantime.
    Facilities
  relevant: true
  hard: [E1d-F2-08]
  soft: []
  window: [2025-07-09 17:45, open]

# ---------------------------------------------------------------- utm
- id: d-u-01
  map: utm
  category: renovation
  language: zh
  send_time: 2025-07-07 08:30
  subject: "1A-209、1A-211 教室改造"
  text: |
    C区二楼 1A-209、1A-211 两间教室即日起改造施工，至7月25日（周五）18:00结束，
    施工期间两间教室禁止进入。C区二楼主走廊不封闭，正常通行，白天噪音较大敬请谅解。
  relevant: true
  hard: [E1c-F2-05, E1c-F2-06]
  soft: []
  window: [2025-07-07 08:30, 2025-07-25 18:00]

- id: d-u-02
  map: utm
  category: crowd
  language: en
  send_time: 2025-07-09 15:00
  subject: "Graduation photos in the lobby on Saturday"
  text: |
    Dear all,
    the graduation photo session will take place in the ground floor lobby on
    Saturday 12 July, 09:00-12:00. It will get busy - please avoid the lobby
    if you can and use the side entrance of the B sector instead.
    Congratulations to all graduates!
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2025-07-12 09:00, 2025-07-12 12:00]

- id: d-u-03
  map: utm
  category: vertical
  language: zh
  send_time: 2025-07-10 10:00
  subject: "周日全部电梯停运检修"
  text: |
    因配电房检修，本楼全部电梯将于7月13日（周日）06:00–12:00 停止运行，
    请大家合理安排，提前搬运物品。
    物业服务中心
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-07-13 06:00, 2025-07-13 12:00]

- id: d-u-04
  map: utm
  category: end
  language: zh
  send_time: 2025-07-13 10:45
  subject: "电梯已恢复运行"
  text: |
    配电检修提前完成，本楼所有电梯已于10:40恢复正常运行。谢谢配合！
  relevant: true
  before: [d-u-03]
  lifted: [elevators]
  hard: []
  soft: []

- id: d-u-05
  map: utm
  category: network
  language: mixed
  send_time: 2025-07-08 17:30
  subject: "Wi-Fi outage 1F B区 周四上午"
  text: |
    IT notice: 周四（7/10）09:00-12:00 更换B区一楼交换机，
    1F B sector classrooms 1B-101 ~ 1B-107 以及B区一楼主走廊 Wi-Fi 不可用。
    其他区域不受影响。Sorry for the inconvenience.
  relevant: true
  hard: []
  soft: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11, E1b-F1-COR-01]
  window: [2025-07-10 09:00, 2025-07-10 12:00]

- id: d-u-06
  map: utm
  category: cleaning
  language: en
  send_time: 2025-07-07 18:00
  subject: "KEEP OUT - floor resealing"
  text: |
    KEEP OUT
    Floor stripping and resealing in progress
    2F, D sector main corridor
    Tue 8 July, 06:00 - 10:00
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2025-07-08 06:00, 2025-07-08 10:00]

- id: d-u-07
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 11:20
  subject: "Industry talk in the VIP conference room"
  text: |
    Reminder: industry talk by a guest from an autonomous-driving start-up,
    Thursday 10 July 15:00, VIP conference room 1B-109. Registration via the
    student office; about 25 seats.
  relevant: false

- id: d-u-08
  map: utm
  category: time
  language: zh
  send_time: 2025-07-09 14:00
  subject: "B区一楼周末断电改造"
  text: |
    【停电通知】B区一楼配电改造，停电时间：7月11日（周五）20:00 至 7月14日（周一）07:00。
    停电期间B区一楼整层（含P2电梯厅）禁止进入，门禁、照明均不可用。
    请提前关闭实验设备电源。
  relevant: true
  hard: [E1b-F1]
  soft: []
  window: [2025-07-11 20:00, 2025-07-14 07:00]

- id: d-u-09
  map: utm
  category: foreign
  language: en
  send_time: 2025-07-10 09:40
  subject: "Library elevator maintenance"
  text: |
    The passenger elevator of the University Library will be under
    maintenance from Monday 14 July to Wednesday 16 July. Please use the
    staircase or the freight elevator at the library's north side.
  relevant: false

- id: d-u-10
  map: utm
  category: security
  language: zh
  send_time: 2025-07-08 10:00
  subject: "1D-103 套间门禁改造"
  text: |
    保卫处通知：D区一楼 1D-103 套间（1D-103.A 至 1D-103.E 及套间内部走廊）
    门禁系统改造，施工时间7月9日（周三）22:00 至 7月10日（周四）06:00，
    期间套间封闭，任何人员不得进入。
  relevant: true
  hard: [E1d-F1-COR-03, E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2025-07-09 22:00, 2025-07-10 06:00]

- id: d-u-11
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-07 09:00
  subject: "研究生学位论文查重通知"
  text: |
    各位研究生：2025年冬季学位申请的论文查重将于7月21日开始，
    请于7月18日前在系统中提交终稿。详情见研究生院网站。
  relevant: false

- id: d-u-12
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-11 08:00
  subject: "暑期班车时刻表 Summer shuttle schedule"
  text: |
    暑期校车时刻调整：7月14日起，张江—徐汇线 每天 07:40、17:40 各一班。
    Summer shuttle bus: Zhangjiang - Xuhui, 07:40 and 17:40 daily from 14 July.
  relevant: false

- id: d-u-13
  map: utm
  category: closure
  language: en
  send_time: 2025-07-08 12:00
  subject: "West side corridor closed for painting"
  text: |
    The small side corridor by the west staircase in the C sector (ground
    floor, the one with the exit to the outside) will be closed for painting
    on Wednesday 9 July, 13:00-18:00. Please use the main C sector corridor
    instead.
  relevant: true
  hard: [E1c-F1-COR-02]
  soft: []
  window: [2025-07-09 13:00, 2025-07-09 18:00]

- id: d-u-14
  map: utm
  category: weather
  language: zh
  send_time: 2025-07-07 07:30
  subject: "高温预警"
  text: |
    气象台发布高温橙色预警，今天最高气温37℃。请大家注意防暑降温，多喝水，
    尽量避免中午外出。办公楼空调已提前开启。
  relevant: false

- id: d-u-15
  map: utm
  category: maintenance
  language: mixed
  send_time: 2025-07-07 16:10
  subject: "HVAC 空调检修 1D-201 & 1D-202"
  text: |
    空调检修通知 / HVAC maintenance:
    周二（7/8）10:00–15:00，D区二楼会议室 1D-201 及 1D-202 空调检修，工人需进出作业，
    两个房间暂停使用。Both rooms unavailable during the works.
  relevant: true
  hard: [E1d-F2-07, E1d-F2-03]
  soft: []
  window: [2025-07-08 10:00, 2025-07-08 15:00]

- id: d-u-16
  map: utm
  category: service
  language: zh
  send_time: 2025-07-09 16:30
  subject: "无偿献血活动"
  text: |
    校医院联合血液中心于7月11日（周五）09:00-15:00 在二楼大厅设置献血点，
    现场会有排队和休息区，路过二楼大厅请注意避让，尽量绕行。
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2025-07-11 09:00, 2025-07-11 15:00]

- id: d-u-17
  map: utm
  category: vertical
  language: en
  send_time: 2025-07-11 11:00
  subject: "E1 passenger elevators P1 and P2 - rope replacement"
  text: |
    The passenger elevators P1 and P2 next to the main lobby will get new
    hoisting ropes from Monday 14 July 08:00 until Tuesday 15 July 18:00
    and are out of service during that time.
    The service elevator S1 is not affected and can be used for goods.
  relevant: true
  hard: [E1-P1, E1-P2]
  soft: []
  window: [2025-07-14 08:00, 2025-07-15 18:00]

- id: d-u-18
  map: utm
  category: maintenance
  language: en
  send_time: 2025-07-07 09:30
  subject: "Facilities Weekly #27"
  text: |
    SIST Facilities Weekly - week 28

    1. Canteen 2 extends dinner hours to 20:30 this week.
    2. Carpet replacement in rooms 1B-102 and 1B-104 (ground floor, B sector)
       on Thursday 10 July, 08:00-18:00. Both rooms are closed that day.
    3. The bicycle shed next to the east gate gets a new roof; please park
       your bikes at the south gate until Friday.
    4. Reminder: recycle your old batteries in the box at the student office.

    Have a good week!
  relevant: true
  hard: [E1b-F1-02, E1b-F1-03]
  soft: []
  window: [2025-07-10 08:00, 2025-07-10 18:00]

# ---------------------------------------------------------------- demo
- id: d-d-01
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 08:15
  subject: "Wasserschaden im Besprechungsraum 1B-103"
  text: |
    Sehr geehrte Kolleginnen und Kollegen,

    wegen eines Wasserschadens ist der Besprechungsraum 1B-103 ab sofort
    bis auf Weiteres gesperrt. Die Trocknungsgeraete laufen; bitte den Raum
    nicht betreten. Besprechungen bitte nach 1A-103 verlegen.

    Mit freundlichen Gruessen
    Gebaeudemanagement
  relevant: true
  hard: [SBb-F1-03]
  soft: []
  window: [2025-07-07 08:15, open]

- id: d-d-02
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-07 13:00
  subject: "Wartung Aufzug 2"
  text: |
    Hallo zusammen,
    Aufzug 2 wird am Mittwoch, 09.07., von 08:00 bis 16:00 Uhr gewartet und
    ist in dieser Zeit auf allen Etagen außer Betrieb. Aufzug 1 steht wie
    gewohnt zur Verfügung.
    Viele Grüße, Haustechnik
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2025-07-09 08:00, 2025-07-09 16:00]

- id: d-d-03
  map: demo
  category: end
  language: en
  send_time: 2025-07-10 11:30
  subject: "1B-103 open again"
  text: |
    Good news: the meeting room 1B-103 is dry again and can be used as
    normal from now on. Thanks for your patience.
  relevant: true
  before: [d-d-01]
  lifted: [SBb-F1-03]
  hard: []
  soft: []

- id: d-d-04
  map: demo
  category: renovation
  language: en
  send_time: 2025-07-07 15:00
  subject: "New windows in 2A-201 to 2A-204"
  text: |
    Dear all,
    new windows will be fitted in rooms 2A-201 through 2A-204 (second floor,
    A sector). The rooms are closed from Wednesday 9 July 07:00 until
    Friday 11 July 19:00. Clara Dubois, Hana Novak and Omar Haddad, please
    work from the library or from home on those days; the 2A-203 meeting
    room is not bookable.
    Facility Management
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  soft: []
  window: [2025-07-09 07:00, 2025-07-11 19:00]

- id: d-d-05
  map: demo
  category: end
  language: en
  send_time: 2025-07-10 17:30
  subject: "Window works: 2A-201 and 2A-202 done"
  text: |
    Quick update on the window works: 2A-201 and 2A-202 are finished and
    open again. 2A-203 and 2A-204 stay closed until Friday 19:00 as planned.
  relevant: true
  before: [d-d-04]
  lifted: [SBa-F2-01, SBa-F2-02]
  hard: [SBa-F2-03, SBa-F2-04]
  soft: []
  window: [2025-07-10 17:30, 2025-07-11 19:00]

- id: d-d-06
  map: demo
  category: network
  language: en
  send_time: 2025-07-08 09:00
  subject: "Wi-Fi dropouts in the C sector, 2nd floor"
  text: |
    The networking lab (2C-202) is rewiring the access points of the C wing
    on the second floor on Thursday 10 July, 13:00-15:00. Expect Wi-Fi
    dropouts in the whole C sector on floor 2 during that time. Wired ports
    keep working.
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2025-07-10 13:00, 2025-07-10 15:00]

- id: d-d-07
  map: demo
  category: cleaning
  language: de
  send_time: 2025-07-09 10:00
  subject: "Grundreinigung Teekueche und C-Flur EG"
  text: |
    Am Samstag, 12.07., findet von 7 bis 11 Uhr die Grundreinigung der
    Teekueche (1C-108) und des Flurs im C-Bereich im Erdgeschoss statt.
    Bitte in dieser Zeit nicht betreten, der Boden ist nass.
  relevant: true
  hard: [SBc-F1-08, SBc-F1-COR]
  soft: []
  window: [2025-07-12 07:00, 2025-07-12 11:00]

- id: d-d-08
  map: demo
  category: crowd
  language: mixed
  send_time: 2025-07-08 14:20
  subject: "Robotics lab demo day 周四"
  text: |
    Hi all，robotics lab (1C-102) demo day 周四 7/10 10:00-16:00，
    会有很多访客和小朋友，C区一楼走廊请尽量避开～ Thanks!
  relevant: true
  hard: []
  soft: [SBc-F1-02, SBc-F1-COR]
  window: [2025-07-10 10:00, 2025-07-10 16:00]

- id: d-d-09
  map: demo
  category: service
  language: en
  send_time: 2025-07-11 15:10
  subject: "Leftover cake"
  text: |
    Thanks everyone for coming to Akiko's farewell! There is leftover cake
    in the fridge in the kitchen (1C-108) - help yourselves.
  relevant: false

- id: d-d-10
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 09:05
  subject: "Erinnerung: Reisekostenabrechnungen"
  text: |
    Liebe Kolleginnen und Kollegen,
    bitte reichen Sie Ihre Reisekostenabrechnungen fuer Juni bis Freitag,
    11.07., im Sekretariat ein (Frau Hoffmann). Spaeter eingereichte Belege
    koennen erst im August bearbeitet werden.
  relevant: false

- id: d-d-11
  map: demo
  category: security
  language: en
  send_time: 2025-07-08 07:45
  subject: "Server rooms: access restricted"
  text: |
    After last night's attempted break-in, access to the server rooms
    1B-190 and 2B-290 is restricted to IT staff until further notice.
    Deliveries for the server rooms go to the IT office instead.
  relevant: true
  hard: [SBb-F1-UT, SBb-F2-UT]
  soft: []
  window: [2025-07-08 07:45, open]

- id: d-d-12
  map: demo
  category: weather
  language: de
  send_time: 2025-07-10 08:00
  subject: "Unwetterwarnung Donnerstag/Freitag"
  text: |
    Unwetterwarnung: Von Donnerstag 14 Uhr bis Freitag 08 Uhr werden
    Starkregen und Sturmböen erwartet. Das Außengelände des Campus ist
    in dieser Zeit gesperrt. Der Haupteingang über die Eingangshalle bleibt
    geöffnet.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2025-07-10 14:00, 2025-07-11 08:00]

- id: d-d-13
  map: demo
  category: time
  language: zh
  send_time: 2025-07-09 18:00
  subject: "人机交互实验室设备搬运（周五夜间）"
  text: |
    C区二楼人机交互实验室（2C-206）将于7月11日（周五）21:00 至 7月12日（周六）凌晨03:00
    搬运大型设备，期间实验室及C区二楼走廊临时堆放货物，禁止通行。
  relevant: true
  hard: [SBc-F2-06, SBc-F2-COR]
  soft: []
  window: [2025-07-11 21:00, 2025-07-12 03:00]

- id: d-d-14
  map: demo
  category: foreign
  language: de
  send_time: 2025-07-10 12:30
  subject: "Mensa Gebaeude SC geschlossen"
  text: |
    Die Mensa im Gebaeude SC bleibt am Freitag, 11.07., wegen einer
    Betriebsfeier geschlossen. Die Cafeteria am Nordcampus hat normal
    geoeffnet.
  relevant: false

- id: d-d-15
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-08 16:00
  subject: "VPN certificate renewal"
  text: |
    The VPN client certificates expire on 31 July. Please install the new
    certificate from the IT portal before then; instructions are attached.
  relevant: false

- id: d-d-16
  map: demo
  category: negative
  language: en
  send_time: 2025-07-07 17:20
  subject: "Painting works in corridor A, ground floor"
  text: |
    Painters will be working in the A sector corridor on the ground floor on
    Tuesday 8 July, 09:00-17:00; the corridor is closed during that time.
    Corridor B and the main hall are not affected.
  relevant: true
  hard: [SBa-F1-COR]
  soft: []
  window: [2025-07-08 09:00, 2025-07-08 17:00]

- id: d-d-17
  map: demo
  category: vertical
  language: mixed
  send_time: 2025-07-09 11:00
  subject: "消防联动测试 fire alarm test"
  text: |
    消防联动测试 / fire alarm test：7月10日（周四）09:30–10:00，
    测试期间所有电梯将迫降至一楼并停止使用，all elevators out of service。
    警报响起属正常测试，无需疏散。
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-07-10 09:30, 2025-07-10 10:00]

- id: d-d-18
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-07 12:00
  subject: "工会羽毛球比赛报名"
  text: |
    工会将于7月19日（周六）在体育馆举办羽毛球比赛，欢迎报名，截止时间7月15日。
  relevant: false

- id: d-d-19
  map: demo
  category: maintenance
  language: de
  send_time: 2025-07-10 16:45
  subject: "Lueftungswartung 1B-104 und 1B-102"
  text: |
    Am Montag, 14.07., wird von 7 bis 19 Uhr die Lueftungsanlage im Buero
    von Jonas Weber (1B-104) und im Raum 1B-102 gewartet. Beide Raeume sind
    in dieser Zeit nicht zugaenglich. Frau Chen, bitte weichen Sie an diesem
    Tag in Ihr Buero im 2. OG aus.
  relevant: true
  hard: [SBb-F1-04, SBb-F1-02]
  soft: []
  window: [2025-07-14 07:00, 2025-07-14 19:00]

- id: d-d-20
  map: demo
  category: closure
  language: en
  send_time: 2025-07-09 09:00
  subject: "B sector, floor 2 closed on Saturday"
  text: |
    Electrical safety testing: the whole B sector on the second floor,
    including the elevator landings on that floor, is closed on Saturday
    12 July from 08:00 to 20:00.
  relevant: true
  hard: [SBb-F2]
  soft: []
  window: [2025-07-12 08:00, 2025-07-12 20:00]

- id: d-d-21
  map: demo
  category: crowd
  language: de
  send_time: 2025-07-10 14:00
  subject: "Tag der offenen Tür - Eingangshalle"
  text: |
    Am Samstag ist Tag der offenen Tür. Die Eingangshalle (1B-100) wird
    zwischen 10 und 15 Uhr sehr voll sein. Lieferungen bitte ueber den
    Seiteneingang am A-Flur im Erdgeschoss.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2025-07-12 10:00, 2025-07-12 15:00]

# ---------------------------------------------------------------- cad
- id: d-c-01
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-08 15:40
  subject: "测试实验研究室（湿）E1d-F1-13 封闭"
  text: |
    紧急通知：E1d-F1-13 湿实验室发生少量化学品泄漏，已完成初步处置。
    即日起该实验室封闭，待环境检测合格后另行通知开放。
    实验室与设备处
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2025-07-08 15:40, open]

- id: d-c-02
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-09 09:00
  subject: "B区开水间除垢"
  text: |
    B区开水间（E1b-F1-07 理论与计算研究室旁边那间）本周四（7月10日）14:00-16:00
    进行开水器除垢清洗，地面湿滑，暂停使用。需要打水请去E2电梯厅那边的开水间。
  relevant: true
  hard: ["-7"]
  soft: []
  window: [2025-07-10 14:00, 2025-07-10 16:00]

- id: d-c-03
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-07 10:00
  subject: "E2-F1-08 至 E2-F1-12 微型教室更换桌椅"
  text: |
    各位老师：E2 一楼 E2-F1-08 至 E2-F1-12 微型教室将更换桌椅并重新布置电源，
    时间为 7月8日 08:00 至 7月11日 18:00，期间上述教室封闭，课程已调整至其他教室。
    教务处
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室", E2-F1-11, E2-F1-12]
  soft: []
  window: [2025-07-08 08:00, 2025-07-11 18:00]

- id: d-c-04
  map: cad
  category: crowd
  language: mixed
  send_time: 2025-07-09 17:00
  subject: "毕业典礼彩排 rehearsal 周五上午"
  text: |
    周五（7/11）09:00-11:30 报告厅（E1a-F1-01，363人）毕业典礼 rehearsal，
    学生在大厅集合，lobby 会很拥挤，没事请绕行大厅～
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2025-07-11 09:00, 2025-07-11 11:30]

- id: d-c-05
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-08 11:00
  subject: "E2 客梯年检"
  text: |
    E2 客梯（E2-F1-01 电梯厅）将于7月9日（周三）09:00-12:00 进行年度检验，
    检验期间电梯厅设置围挡，禁止通行。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2025-07-09 09:00, 2025-07-09 12:00]

- id: d-c-06
  map: cad
  category: network
  language: zh
  send_time: 2025-07-09 10:30
  subject: "C区教学实验室无线网络割接"
  text: |
    网络信息中心：定于7月10日（周四）20:00-23:00 对 E1c 一楼教学实验室
    E1c-F1-01、E1c-F1-03、E1c-F1-04、E1c-F1-05 的无线网络进行割接，
    期间上述房间 Wi-Fi 信号中断，其余区域不受影响。
  relevant: true
  hard: []
  soft: ["E1c-F1-01 教学实验室", E1c-F1-03, E1c-F1-04, "E1c-F1-05 教学实验室"]
  window: [2025-07-10 20:00, 2025-07-10 23:00]

- id: d-c-07
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-08 08:00
  subject: "组会时间调整"
  text: |
    本周组会改到周三下午两点，地点不变（E1b-F1-08 理论与计算研究室），
    请大家准备好进度汇报PPT。——李老师课题组
  relevant: false

- id: d-c-08
  map: cad
  category: weather
  language: zh
  send_time: 2025-07-09 16:00
  subject: "暴雨预警 阳台关闭"
  text: |
    气象台发布暴雨黄色预警。自今晚20:00起至明天（7月10日）中午12:00，
    一楼阳台门关闭，禁止进入阳台，请各办公室收好阳台上的物品。
  relevant: true
  hard: [阳台]
  soft: []
  window: [2025-07-09 20:00, 2025-07-10 12:00]

- id: d-c-09
  map: cad
  category: security
  language: zh
  send_time: 2025-07-07 16:00
  subject: "D区办公室门禁读卡器更换"
  text: |
    保卫处：7月8日（周二）13:00-17:00 更换D区办公室 E1d-F1-08 至 E1d-F1-12 的门禁读卡器，
    施工期间上述办公室门锁定，无法进出，请提前安排。
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09", "E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2025-07-08 13:00, 2025-07-08 17:00]

- id: d-c-10
  map: cad
  category: end
  language: zh
  send_time: 2025-07-10 12:00
  subject: "部分微型教室恢复使用"
  text: |
    更新：E2-F1-08、E2-F1-09、E2-F1-10 微型教室桌椅已更换完毕，即日起恢复使用；
    E2-F1-11、E2-F1-12 仍在施工，按原计划至7月11日 18:00。
  relevant: true
  before: [d-c-03]
  lifted: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  hard: [E2-F1-11, E2-F1-12]
  soft: []
  window: [2025-07-10 12:00, 2025-07-11 18:00]

- id: d-c-11
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-08 09:30
  subject: "物质学院大厅封闭"
  text: |
    物质科学与技术学院（SPST）一楼大厅7月9日至7月10日进行地面维修，
    大厅封闭，请从侧门进出。
  relevant: false

- id: d-c-12
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 10:20
  subject: "邮箱密码即将过期"
  text: |
    【信息中心】您的邮箱密码将于7月15日过期，请登录统一身份认证平台修改密码。
    信息中心不会以任何形式索要您的密码，谨防钓鱼邮件。
  relevant: false

- id: d-c-13
  map: cad
  category: negative
  language: zh
  send_time: 2025-07-10 09:00
  subject: "关于“一楼大厅封闭”的说明"
  text: |
    关于群里流传的"一楼大厅明天封闭"的消息，特此说明：明天只是大厅内空调机房的设备检修，
    工人从机房内部作业，大厅和电梯厅正常开放，无障碍电梯和货梯正常运行，不影响通行。
  relevant: false

- id: d-c-14
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-10 15:00
  subject: "D区会议室风管维修"
  text: |
    7月12日（周六）全天，对 E1d-F1-02 空调机房及隔壁会议室的风管进行维修，
    两处房间当天不可进入，会议室预约已取消。
  relevant: true
  hard: ["E1d-F1-02 空调机房", 会议室]
  soft: []
  window: [2025-07-12 00:00, 2025-07-12 23:59]

- id: d-c-15
  map: cad
  category: cleaning
  language: mixed
  send_time: 2025-07-11 17:00
  subject: "教学实验室打蜡 floor waxing"
  text: |
    周日（7/13）08:00-12:00 给 E1c-F1-06 隔壁那间没有编号的教学实验室打蜡 (floor waxing)，
    打蜡期间请勿进入。Other teaching labs are not affected.
  relevant: true
  hard: ["-61"]
  soft: []
  window: [2025-07-13 08:00, 2025-07-13 12:00]

- id: d-c-16
  map: cad
  category: time
  language: zh
  send_time: 2025-07-11 10:00
  subject: "干实验室设备安装（下周一至周三）"
  text: |
    下周一（7月14日）08:00 起至周三（7月16日）20:00，E1d-F1-05、E1d-F1-06 两间
    测试实验研究室（干）安装大型测试设备，期间两间实验室禁止无关人员进入。
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2025-07-14 08:00, 2025-07-16 20:00]

- id: d-c-17
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-09 13:30
  subject: "地面停车场划线 parking"
  text: |
    Parking notice: 本周六地面停车场重新划线，请勿停车，周日恢复。
    Please do not park on the surface lot on Saturday.
  relevant: false

- id: d-c-18
  map: cad
  category: service
  language: zh
  send_time: 2025-07-07 11:30
  subject: "桶装水领取"
  text: |
    本周桶装饮用水统一放在 E2-F1-03 丙类储藏间，各办公室自行领取，领取时请登记。
  relevant: false

- id: d-c-19
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-09 12:00
  subject: "周四下午考试：E2-F1-13 至 E2-F1-18"
  text: |
    7月10日（周四）13:30-16:00 在 E2-F1-13 至 E2-F1-18 各微型教室举行期末补考，
    考场非考生禁止进入；考试期间请勿在 E2 一楼走廊逗留、喧哗，尽量不要经过。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室", "E2-F1-17 微型教室", "E2-F1-18 微型教室"]
  soft: ["微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏"]
  window: [2025-07-10 13:30, 2025-07-10 16:00]

- id: d-c-20
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-07-10 10:40
  subject: "Printer in E1b-F1-08 out of toner"
  text: |
    FYI the printer in E1b-F1-08 is out of toner again. I've ordered a new
    cartridge, should arrive Monday. Use the one in the student office till then.
  relevant: false

- id: d-c-21
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-07 17:30
  subject: "通道 M1528 临时封闭"
  text: |
    通道 M1528 明天（7月8日）09:00-12:00 更换防火门，临时封闭。
    去 E1c-F1-01 教学实验室请走另一侧的走道（教学实验室那边），该走道正常通行。
  relevant: true
  hard: [通道 M1528]
  soft: []
  window: [2025-07-08 09:00, 2025-07-08 12:00]

- id: d-c-22
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-07 08:30
  subject: "【一周物业简报】第28周"
  text: |
    【一周物业简报】
    1. 一楼各饮水机本周三更换滤芯，更换期间请使用开水间。
    2. 本周五（7月11日）10:00-15:00 更换 E1c-F1-07、E1c-F1-09 两间房的窗帘，房间暂停使用。
    3. 周末地面停车场划线，请勿停车。
    4. 垃圾分类检查周二进行，请各办公室配合。
  relevant: true
  hard: [E1c-F1-07, E1c-F1-09]
  soft: []
  window: [2025-07-11 10:00, 2025-07-11 15:00]
