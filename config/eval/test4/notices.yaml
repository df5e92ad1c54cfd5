# Blind test4 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: x-p01
  map: paper
  category: closure
  language: zh
  send_time: 2025-07-07 09:12
  subject: 关于1B-109 VIP会议室临时关闭的通知
  text: |
    各位老师、同学：
    因接待设备调试，E1 B区一楼 VIP 会议室（1B-109）将于7月8日（周二）全天关闭，任何人员及设备不得进入。
    原定在该会议室的会议请改到 D 区一楼会议室 1D-101 召开，1D-101 正常开放。
    感谢配合！  学院办公室
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-08 00:00, 2025-07-08 23:59]
- id: x-p02
  map: paper
  category: cleaning
  language: mixed
  send_time: 2025-07-07 15:40
  subject: 【物业】D区二楼走廊打蜡 floor waxing
  text: |
    Dear all，物业将于本周三 7/9 晚上 19:00 至周四 7/10 早上 7:00 对 E1 D区 2F 全部走廊进行打蜡 (floor waxing)。
    打蜡期间地面湿滑，走廊拉警戒线，请勿踩踏，手推车/机器人禁止通行。D区一楼不受影响。
  relevant: true
  hard: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
  window: [2025-07-09 19:00, 2025-07-10 07:00]
- id: x-p03
  map: paper
  category: crowd
  language: en
  send_time: 2025-07-07 10:05
  subject: SIST Open Day - Thursday afternoon
  text: |
    Hi everyone,
    This Thursday (July 10) from 13:00 to 17:00 we host about 200 high-school visitors for the SIST Open Day.
    The welcome desk will be set up in the ground-floor lobby of E1. It will get crowded there, so if you
    can, please use other routes between sectors during that time. The lobby stays open.
    Cheers, Outreach team
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-10 13:00, 2025-07-10 17:00]
- id: x-p04
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-07 16:30
  subject: 电梯年度检测停运通知
  text: |
    接特种设备检测所通知，信息学院大楼（E1/E2）全部电梯将于7月10日（周四）9:00-12:00 进行年度检测，期间所有电梯停止运行。
    请需要上下楼的人员走楼梯，搬运重物请避开该时段。
  relevant: true
  hard: [elevators]
  window: [2025-07-10 09:00, 2025-07-10 12:00]
- id: x-p05
  map: paper
  category: end
  language: zh
  send_time: 2025-07-10 10:20
  subject: 部分电梯已恢复运行
  text: |
    补充通知：E1 C区客梯 E1-P1 已提前完成检测，现已恢复运行。其余电梯仍在检测中，预计12点前恢复，请继续走楼梯。
  relevant: true
  before: [x-p04]
  lifted: [E1-P1]
- id: x-p06
  map: paper
  category: network
  language: mixed
  send_time: 2025-07-08 08:45
  subject: "[IT] 无线AP更换 - B区二楼教室"
  text: |
    IT 服务中心：7月9日 9:00-12:00 更换 B区二楼单号教室（1B-201、1B-203、1B-205、1B-207）的无线 AP，
    期间这几间教室 Wi-Fi 会断断续续，有线网络正常。走廊和双号房间不受影响。如有问题请联系 it@shanghaitech.edu.cn
  relevant: true
  soft: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]
  window: [2025-07-09 09:00, 2025-07-09 12:00]
- id: x-p07
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 11:00
  subject: "Seminar: Active SLAM in unstructured environments"
  text: |
    Speaker: Dr. Wang Lei (TU Munich). Time: Wed July 9, 15:00-16:30. Venue: 1D-201 meeting room.
    Coffee and cookies will be served. All are welcome!
  relevant: false
- id: x-p08
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 07:30
  subject: 第二食堂本周菜单
  text: 本周二食堂推出夏季特惠：周一红烧肉，周二糖醋排骨，周三凉面自选……暑期营业时间 7:00-19:00。
  relevant: false
- id: x-p09
  map: paper
  category: security
  language: zh
  send_time: 2025-07-08 17:02
  subject: Mars Lab 激光实验 禁止入内
  text: |
    Mars Lab 通知：7月9日下午 14:00-18:00 在一楼 1D-105 进行大功率激光雷达标定实验，门口设警示灯，
    实验期间无关人员及机器人一律不得进入。二楼 1D-205 的 Mars Lab 房间照常使用。
  relevant: true
  hard: [E1d-F1-13]
  window: [2025-07-09 14:00, 2025-07-09 18:00]
- id: x-p10
  map: paper
  category: renovation
  language: mixed
  send_time: 2025-07-07 13:20
  subject: 二楼阳台防水施工 / balcony waterproofing
  text: |
    施工通知：即日起至7月18日（周五）18:00，对二楼的所有阳台进行防水层施工，阳台封闭，禁止进入。
    Balconies on the 2nd floor are closed until Fri 18 July 18:00. 一楼阳台不受影响。
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-07-07 13:20, 2025-07-18 18:00]
- id: x-p11
  map: paper
  category: time
  language: en
  send_time: 2025-07-07 08:00
  subject: SIST Weekly Newsletter #27
  text: |
    1) Welcome to our new postdocs! A welcome lunch is on Wednesday in the 1D-101 meeting room.
    2) Facilities: the washroom in C sector on the ground floor will be closed for pipe repair on Friday
       (July 11) from 08:00 until 13:00. Please use the washroom in B sector meanwhile.
    3) Reminder: submit your travel reimbursements by July 20.
    4) Lost & found: a black umbrella was left in 1A-105; pick it up at the front desk in the lobby.
  relevant: true
  hard: [E1c-F1-WR]
  window: [2025-07-11 08:00, 2025-07-11 13:00]
- id: x-p12
  map: paper
  category: weather
  language: zh
  send_time: 2025-07-09 12:00
  subject: 台风"丹娜丝"防御提示
  text: |
    据气象台预报，台风将于今晚到明天上午影响浦东。7月9日18:00至7月10日12:00，楼外区域禁止人员、车辆及机器人活动，
    请关好门窗。楼内各区域正常使用。
  relevant: true
  hard: [outdoor]
  window: [2025-07-09 18:00, 2025-07-10 12:00]
- id: x-p13
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-07-08 09:30
  subject: 消防疏散演练 Fire drill 7/11
  text: |
    7月11日（周五）10:00-10:30 E1 楼举行消防疏散演练。警报响起后，C区一楼人员沿 C 区一楼各走廊疏散至楼前广场集合。
    演练期间这几段走廊人流较大，请尽量不要在此通行。集合点：楼外广场。
  relevant: true
  soft: [E1c-F1-COR-01, E1c-F1-COR-02, E1c-F1-COR-03]
  window: [2025-07-11 10:00, 2025-07-11 10:30]
- id: x-p14
  map: paper
  category: foreign
  language: en
  send_time: 2025-07-08 14:10
  subject: Library 3F closed for shelving
  text: The 3rd floor of the university library will be closed July 9-11 for re-shelving. Study rooms on 2F remain open.
  relevant: false
- id: x-p15
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-07 09:00
  subject: "[IT] 统一身份认证密码到期提醒 password expiry"
  text: 您的 ShanghaiTech 统一身份认证密码将在7天后过期，请登录 ids.shanghaitech.edu.cn 修改 / please reset your password.
  relevant: false
- id: x-p16
  map: paper
  category: end
  language: en
  send_time: 2025-07-10 05:30
  subject: "Re: D sector 2F floor waxing - finished early"
  text: |
    Good morning, the floor waxing of the D sector 2nd floor corridors finished ahead of schedule.
    The corridors are dry and open again as of now.
  relevant: true
  before: [x-p02]
  lifted: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
- id: x-p17
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-07-08 08:10
  subject: 1D-103 套间空调检修
  text: |
    D区一楼 1D-103 套间（1D-103.A 至 1D-103.E）空调漏水，自7月8日9点起进行检修，室内有梯子和工具，禁止进入，直到维修完成另行通知。
    D区走廊不受影响。
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2025-07-08 09:00, open]
# ---------------------------------------------------------------- utm
- id: x-u01
  map: utm
  category: closure
  language: zh
  send_time: 2025-07-07 17:45
  subject: 地面开槽施工
  text: |
    因布设网线，7月8日8:00至7月9日18:00，C区一楼 1A-104 至 1A-108 的双号房间（1A-104、1A-106、1A-108）地面开槽，
    房间封闭，禁止入内。单号房间照常。
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  window: [2025-07-08 08:00, 2025-07-09 18:00]
- id: x-u02
  map: utm
  category: crowd
  language: en
  send_time: 2025-07-08 11:00
  subject: Summer internship fair - B sector 2F
  text: |
    Dear colleagues, the summer internship fair takes place in the main corridor of B sector on the second floor
    on Wednesday July 9, 09:00-16:00. Company booths will line the corridor. It is not closed, but we kindly
    ask you to avoid passing through with carts if you can.
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-07-09 09:00, 2025-07-09 16:00]
- id: x-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2025-07-08 16:00
  subject: E2 电梯保养 elevator service
  text: |
    7月10日 8:30-11:30 E2 两部电梯（P3、P4）例行保养，暂停使用。E1 的电梯正常运行，请改乘 E1 电梯。
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-10 08:30, 2025-07-10 11:30]
- id: x-u04
  map: utm
  category: network
  language: zh
  send_time: 2025-07-11 10:00
  subject: C区二楼网络割接
  text: |
    信息中心将于7月12日（周六）22:00 至7月13日（周日）02:00 对 C区二楼交换机进行割接，期间 C区二楼无线网络中断。
  relevant: true
  soft: [E1c-F2-WE, E1c-F2-01, E1c-F2-02, E1c-F2-03, E1c-F2-04, E1c-F2-05, E1c-F2-06, E1c-F2-WR, E1c-F2-MR, E1c-F2-07, E1c-F2-08, E1c-F2-SE, E1c-F2-10, E1a-F2-02, E1a-F2-01, E1c-F2-COR-01, E1c-F2-COR-03, E1-F2-COR-01, E1c-F2-COR-02, E1c-F2-09]
  window: [2025-07-12 22:00, 2025-07-13 02:00]
- id: x-u05
  map: utm
  category: cleaning
  language: en
  send_time: 2025-07-08 09:00
  subject: Deep cleaning - D sector washrooms
  text: |
    The washrooms of D sector on both floors will be deep-cleaned on Tuesday July 8 from 14:00 to 16:00.
    Floors will be wet and the doors locked. Please use the washrooms in B sector.
  relevant: true
  hard: [E1d-F1-WR, E1d-F2-WR]
  window: [2025-07-08 14:00, 2025-07-08 16:00]
- id: x-u06
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-07 08:30
  subject: 地下停车场划线
  text: 7月12日地下停车场 B1 重新划线，当天请将车辆停放至地面停车场。
  relevant: false
- id: x-u07
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-07 14:00
  subject: HR - annual health check registration
  text: Registration for the annual staff health check is open until July 18. Please sign up on the HR portal.
  relevant: false
- id: x-u08
  map: utm
  category: negative
  language: mixed
  send_time: 2025-07-08 13:00
  subject: 1B-104 装修 / B区一楼走廊正常通行
  text: |
    7月9日至7月11日 1B-104 内部装修，房间封闭。施工材料从室外直接运入，B区一楼走廊 (B sector main corridor) 不受影响，正常通行。
  relevant: true
  hard: [E1b-F1-03]
  window: [2025-07-09 00:00, 2025-07-11 23:59]
- id: x-u09
  map: utm
  category: security
  language: zh
  send_time: 2025-07-10 15:00
  subject: 外宾来访安保通知
  text: |
    7月11日9:30-11:00 有外宾在 B区二楼 VIP 会议室 1B-209 座谈。届时 B区二楼走廊及该会议室设安保警戒，禁止无关人员和机器人通行。
    B区一楼不受影响。
  relevant: true
  hard: [E1b-F2-COR-01, E1b-F2-12]
  window: [2025-07-11 09:30, 2025-07-11 11:00]
- id: x-u10
  map: utm
  category: time
  language: en
  send_time: 2025-07-07 16:00
  subject: Water leak in E1a-F1-02
  text: |
    There is a water leak from the ceiling in room E1a-F1-02 (next to the lecture hall, ground floor).
    The room is closed until further notice. Please do not enter.
  relevant: true
  hard: [E1a-F1-02]
  window: [2025-07-07 16:00, open]
- id: x-u11
  map: utm
  category: end
  language: zh
  send_time: 2025-07-10 11:30
  subject: E1a-F1-02 漏水已修复
  text: E1a-F1-02 顶棚漏水已修复，房间已清理完毕，即日起恢复使用。
  relevant: true
  before: [x-u10]
  lifted: [E1a-F1-02]
- id: x-u12
  map: utm
  category: renovation
  language: mixed
  send_time: 2025-07-07 10:00
  subject: D区二楼 1D-202/1D-204 装修
  text: |
    Renovation 通知：7月7日至7月25日，D区二楼 1D-202 和 1D-204 两个房间进行装修，房间封闭。
    请绕行 D 区主走廊，走廊可以正常通过，噪音较大敬请谅解。
  relevant: true
  hard: [E1d-F2-03, E1d-F2-04]
  window: [2025-07-07 10:00, 2025-07-25 23:59]
- id: x-u13
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 10:00
  subject: "CS101 make-up lecture in 1A-201"
  text: The make-up lecture for CS101 is on Thursday 10 July, 10:00-11:40 in room 1A-201. Attendance is optional.
  relevant: false
- id: x-u14
  map: utm
  category: weather
  language: en
  send_time: 2025-07-08 06:50
  subject: Heavy rain warning today
  text: |
    Orange rainstorm warning today until 20:00. The area around the building entrance is flooded in places.
    Delivery robots and carts should avoid going outside if possible. Indoor areas are fine.
  relevant: true
  soft: [outdoor]
  window: [2025-07-08 06:50, 2025-07-08 20:00]
- id: x-u15
  map: utm
  category: maintenance
  language: zh
  send_time: 2025-07-08 09:20
  subject: 1B-112 电路检修
  text: 今天下午13:00-15:00 对 Kneip 老师办公室（1B-112）电路进行检修，届时断电，请勿进入。
  relevant: true
  hard: [E1b-F1-07]
  window: [2025-07-08 13:00, 2025-07-08 15:00]
- id: x-u16
  map: utm
  category: foreign
  language: zh
  send_time: 2025-07-09 09:00
  subject: 行政楼电梯维修
  text: 行政中心楼 2 号电梯7月10日维修停运，请前往行政楼办事的老师走楼梯或乘坐1号电梯。
  relevant: false
# ---------------------------------------------------------------- demo
- id: x-d01
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 08:15
  subject: Sperrung Flur Sektor A, 1. OG
  text: |
    Liebe Kolleginnen und Kollegen,
    wegen Arbeiten am Bodenbelag ist der Flur im Sektor A im 1. OG von Dienstag, 8.7., 7 Uhr bis Mittwoch, 9.7., 17 Uhr
    gesperrt. Bitte nicht betreten! Die Bueros 2A-201 bis 2A-207 erreichen Sie in dieser Zeit nicht ueber den Flur.
    Der Flur im Erdgeschoss ist nicht betroffen.
    Viele Gruesse, Haustechnik
  relevant: true
  hard: [SBa-F2-COR]
  window: [2025-07-08 07:00, 2025-07-09 17:00]
- id: x-d02
  map: demo
  category: crowd
  language: en
  send_time: 2025-07-08 12:00
  subject: Final exam in 1A-108
  text: |
    The final exam of "Robot Kinematics" takes place in classroom 1A-108 on Thursday, 9:00-11:00.
    Around 60 students will wait in the A sector corridor on the ground floor before 9:00. Please try to avoid
    that corridor between 8:30 and 9:15.
  relevant: true
  soft: [SBa-F1-COR]
  window: [2025-07-10 08:30, 2025-07-10 09:15]
- id: x-d03
  map: demo
  category: vertical
  language: zh
  send_time: 2025-07-07 14:00
  subject: 两部电梯同时停运
  text: 因电梯控制柜升级，7月8日（周二）10:00-16:00 楼内两部电梯（1号梯、2号梯）全部停运，请走 A 区或 C 区楼梯。
  relevant: true
  hard: [elevators]
  window: [2025-07-08 10:00, 2025-07-08 16:00]
- id: x-d04
  map: demo
  category: end
  language: de
  send_time: 2025-07-08 13:05
  subject: "Aufzug 2 wieder in Betrieb"
  text: |
    Kurze Info: Aufzug 2 (E2) faehrt wieder. Aufzug 1 bleibt bis 16 Uhr ausser Betrieb.
  relevant: true
  before: [x-d03]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: x-d05
  map: demo
  category: network
  language: mixed
  send_time: 2025-07-09 10:00
  subject: Server room 1B-190 维护 / WLAN outage B sector EG
  text: |
    IT: 7/10 (Thu) 20:00 - 23:30 服务器机房 1B-190 UPS 维护。During this time Wi-Fi in B sector ground floor
    (including the main hall) will be down. 2楼 B区不受影响。
  relevant: true
  soft: [SBb-F1]
  window: [2025-07-10 20:00, 2025-07-10 23:30]
- id: x-d06
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-07-07 18:00
  subject: 茶水间深度清洁
  text: |
    7月8日早上 6:00-8:00 对 C区一楼厨房（1C-108）进行深度清洁并消杀，期间厨房关闭。
    清洁车会停在 C区一楼走廊，走廊地面可能有水，请尽量绕行。
  relevant: true
  hard: [SBc-F1-08]
  soft: [SBc-F1-COR]
  window: [2025-07-08 06:00, 2025-07-08 08:00]
- id: x-d07
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 09:00
  subject: Speiseplan Kantine KW 28
  text: Mo Schnitzel, Di Linsensuppe, Mi Kaesespaetzle, Do Fisch, Fr Pizza. Guten Appetit!
  relevant: false
- id: x-d08
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-08 15:00
  subject: Office hours moved
  text: Prof. Lena Hoffmann's office hours move from Tuesday to Thursday 14:00-15:00 this week (room 1A-101).
  relevant: false
- id: x-d09
  map: demo
  category: security
  language: en
  send_time: 2025-07-09 08:30
  subject: Robotics lab - moving robot tests, do not enter
  text: |
    Today 10:00-17:00 the robotics lab (1C-102) runs tests with fast mobile manipulators. The door is locked and
    nobody - person or robot - may enter. The computer vision lab 1C-106 next door is NOT affected.
  relevant: true
  hard: [SBc-F1-02]
  window: [2025-07-09 10:00, 2025-07-09 17:00]
- id: x-d10
  map: demo
  category: renovation
  language: mixed
  send_time: 2025-07-10 11:00
  subject: 2C-201 ~ 2C-205 刷墙 painting
  text: |
    下周一至周五（7/14-7/18）每天 8:00-18:00，C区二楼 2C-201 到 2C-205 的房间刷墙，请勿入内。
    Marco, Sofia and Daniel: please work from 2C-206 or home next week. 2C-206 ~ 2C-208 不受影响。
  relevant: true
  hard: [SBc-F2-01, SBc-F2-02, SBc-F2-03, SBc-F2-04, SBc-F2-05]
  window: [2025-07-14 08:00, 2025-07-18 18:00]
- id: x-d11
  map: demo
  category: crowd
  language: zh
  send_time: 2025-07-09 16:00
  subject: 大厅晚宴
  text: |
    7月10日 17:00-21:00 在一楼大厅（1B-100 main hall）举办合作伙伴晚宴，人员较多，请尽量从其他通道绕行，大厅不封闭。
    嘉宾签到处设在 B区一楼会议室 1B-103。
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2025-07-10 17:00, 2025-07-10 21:00]
- id: x-d12
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-08 09:00
  subject: Feueralarmprobe Mittwoch
  text: |
    Am Mittwoch, 9. Juli, findet von 10:00 bis 10:20 Uhr eine Feueralarmprobe statt. Waehrend des Alarms
    duerfen die Aufzuege nicht benutzt werden. Sammelplatz ist vor dem Haupteingang.
  relevant: true
  hard: [elevators]
  window: [2025-07-09 10:00, 2025-07-09 10:20]
- id: x-d13
  map: demo
  category: weather
  language: en
  send_time: 2025-07-11 07:00
  subject: Storm warning - stay indoors
  text: |
    Severe thunderstorm expected from 14:00 to 19:00 today. The campus grounds are off limits for all vehicles
    and delivery robots during this time.
  relevant: true
  hard: [outdoor]
  window: [2025-07-11 14:00, 2025-07-11 19:00]
- id: x-d14
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-07 11:30
  subject: 年度体检安排
  text: 人事处：2025年度教职工体检安排在7月15日-7月17日，请在人事系统中预约时间段。
  relevant: false
- id: x-d15
  map: demo
  category: time
  language: zh
  send_time: 2025-07-08 10:40
  subject: 2A-205 洗手间故障
  text: A区二楼洗手间（2A-205）水管爆裂，已关闭，直到修好为止。请使用 2B-205 的洗手间。
  relevant: true
  hard: [SBa-F2-05]
  window: [2025-07-08 10:40, open]
- id: x-d16
  map: demo
  category: service
  language: mixed
  send_time: 2025-07-07 12:00
  subject: 快递领取点变更 parcel pickup
  text: 即日起快递统一放在 2C-208 储藏室，请自行领取 / parcels can be collected in storage room 2C-208 from now on.
  relevant: false
- id: x-d17
  map: demo
  category: negative
  language: de
  send_time: 2025-07-10 16:00
  subject: "Bauarbeiten Sektor C, Erdgeschoss"
  text: |
    Am Freitag, 11.7., wird von 8 bis 12 Uhr die Decke im Flur von Sektor C im Erdgeschoss geoeffnet. Der Flur ist
    in dieser Zeit gesperrt. Die Sektoren A und B sowie das 1. OG sind nicht betroffen.
  relevant: true
  hard: [SBc-F1-COR]
  window: [2025-07-11 08:00, 2025-07-11 12:00]
# ---------------------------------------------------------------- cad
- id: x-c01
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-07 09:30
  subject: 报告厅毕业典礼
  text: |
    7月9日（周三）14:00-17:00 在 E1a-F1-01 报告厅（363人）举行研究生毕业典礼，典礼前后报告厅门口人员密集，请尽量绕行。
  relevant: true
  soft: [E1a-F1-01 报告厅（363人）]
  window: [2025-07-09 14:00, 2025-07-09 17:00]
- id: x-c02
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-07 20:00
  subject: 开水间除垢
  text: 物业：7月8日 7:00-9:00 对一楼所有开水间的开水器除垢清洗，开水间暂停使用，地面湿滑请勿进入。
  relevant: true
  hard: ["-1", "-7"]
  window: [2025-07-08 07:00, 2025-07-08 09:00]
- id: x-c03
  map: cad
  category: security
  language: mixed
  send_time: 2025-07-08 15:20
  subject: "紧急：E1d-F1-13 化学品泄漏 chemical spill"
  text: |
    E1d-F1-13 测试实验研究室（湿）发生少量试剂泄漏，已封闭处理，禁止进入，直到安全员确认后另行通知。
    隔壁 E1d-F1-14 湿实验室不受影响，可正常使用。
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13]
  window: [2025-07-08 15:20, open]
- id: x-c04
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-09 17:00
  subject: 货梯维修
  text: |
    E1c/E1d 之间的无障碍电梯（货梯）7月10日 13:00-17:00 更换钢丝绳，停止使用。
    E2 门厅的客梯正常运行，搬运货物请改走 E2 客梯。
  relevant: true
  hard: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2025-07-10 13:00, 2025-07-10 17:00]
- id: x-c05
  map: cad
  category: network
  language: zh
  send_time: 2025-07-08 18:00
  subject: 微型教室网络改造
  text: 7月9日 8:00-12:00 对 E2-F1-08、E2-F1-09、E2-F1-10 三间微型教室进行无线网络改造，期间无线信号不稳定。
  relevant: true
  soft: [E2-F1-08 微型教室, E2-F1-09 微型教室, E2-F1-10 微型教室]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: x-c06
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-07 10:30
  subject: 理论与计算研究室装修
  text: |
    E1b-F1-07 和 E1b-F1-08 两间理论与计算研究室自7月7日起进行吊顶改造，预计7月11日完工，施工期间禁止入内。
  relevant: true
  hard: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-07-07 10:30, 2025-07-11 23:59]
- id: x-c07
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 08:00
  subject: 暑期教学实验室课程安排
  text: 暑期学校课程安排：周一至周四上午在 E1c-F1-05 教学实验室上课，下午在 E1c-F1-06 教学实验室实验，请同学们准时到场。
  relevant: false
- id: x-c08
  map: cad
  category: crowd
  language: mixed
  send_time: 2025-07-09 19:00
  subject: 考试期间请保持安静 exam quiet zone
  text: |
    7/10 周四 9:00-11:00 E2-F1-13 至 E2-F1-17 的微型教室进行期末考试 (final exam)，请勿在门口逗留，
    机器人和推车请尽量不要经过这些教室。E2-F1-15 空调机房不受影响。
  relevant: true
  soft: [E2-F1-13 微型教室, E2-F1-14 微型教室, E2-F1-16 微型教室, E2-F1-17 微型教室]
  window: [2025-07-10 09:00, 2025-07-10 11:00]
- id: x-c09
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-10 08:00
  subject: 空调机房检修
  text: 今天 9:00-11:30 检修 D区 E1d-F1-02 空调机房，机房门打开，设备带电，闲人免进。
  relevant: true
  hard: [E1d-F1-02 空调机房]
  window: [2025-07-10 09:00, 2025-07-10 11:30]
- id: x-c10
  map: cad
  category: end
  language: zh
  send_time: 2025-07-10 16:30
  subject: 理论与计算研究室提前完工
  text: E1b-F1-07、E1b-F1-08 理论与计算研究室吊顶改造已提前完工，即日起恢复正常使用。
  relevant: true
  before: [x-c06]
  lifted: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
- id: x-c11
  map: cad
  category: security
  language: zh
  send_time: 2025-07-11 07:40
  subject: 通道临时封闭
  text: 保卫处：今天 8:00-10:00 通道 M1528 临时封闭进行安检设备安装，禁止通行，请改走教学实验室旁边的走道。
  relevant: true
  hard: [通道 M1528]
  window: [2025-07-11 08:00, 2025-07-11 10:00]
- id: x-c12
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-07-09 09:00
  subject: New printing system
  text: The new campus printing system goes live on Monday. Please install the new driver from the IT portal.
  relevant: false
- id: x-c13
  map: cad
  category: cleaning
  language: mixed
  send_time: 2025-07-08 11:00
  subject: 残卫/清洁间 消毒 disinfection
  text: 7/8 下午 15:00-15:40 残卫 清洁间 做消毒 disinfection，期间关闭，请使用女卫生间旁边的卫生间。
  relevant: true
  hard: [残卫 清洁间]
  window: [2025-07-08 15:00, 2025-07-08 15:40]
- id: x-c14
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-08 12:00
  subject: 图书馆自习室维修
  text: 图书馆二楼自习室7月9日起维修一周，请同学们到图书馆一楼或三楼自习。
  relevant: false
- id: x-c15
  map: cad
  category: time
  language: zh
  send_time: 2025-07-09 13:00
  subject: 淋浴间停用
  text: 一楼淋浴间热水器损坏，即日起停用，恢复时间另行通知。
  relevant: true
  hard: [淋浴]
  window: [2025-07-09 13:00, open]
- id: x-c16
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-10 09:00
  subject: 学术讲座预告
  text: 7月15日下午2点，E1a-F1-01 报告厅（363人）举办"大模型与机器人"学术讲座，欢迎师生参加。
  relevant: false
- id: x-c17
  map: cad
  category: weather
  language: zh
  send_time: 2025-07-09 07:00
  subject: 暴雨 阳台积水
  text: 暴雨预警，今天 8:00 到 20:00 一楼阳台积水严重，已拉警戒线，禁止进入。室内其他区域正常。
  relevant: true
  hard: [阳台]
  window: [2025-07-09 08:00, 2025-07-09 20:00]
# ---------------------------------------------------------------- more paper
- id: x-p18
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-09 10:00
  subject: 组会时间调整
  text: 本周五组会改到 1D-201 会议室下午3点召开，请大家准备好周报。——Sören 组秘书
  relevant: false
- id: x-p19
  map: paper
  category: service
  language: mixed
  send_time: 2025-07-08 12:30
  subject: 饮用水配送 / water delivery
  text: |
    本周起桶装水统一放在 B区一楼前台 (lobby front desk)，需要的同学自取。搬运期间 7月9日 9:00-9:30 B区一楼主走廊会有搬运车，
    请尽量避开。
  relevant: true
  soft: [E1b-F1-COR-01]
  window: [2025-07-09 09:00, 2025-07-09 09:30]
- id: x-p20
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-10 17:00
  subject: Parking permits 2025/26
  text: Applications for 2025/26 campus parking permits open on Monday July 14. Apply via the security office portal.
  relevant: false
- id: x-p21
  map: paper
  category: closure
  language: zh
  send_time: 2025-07-11 16:00
  subject: 周末 D区二楼封闭
  text: |
    7月12日（周六）8:00 至 7月13日（周日）20:00，E1 D区二楼整层进行消防喷淋改造，D区二楼全部封闭，禁止进入。
    D区一楼正常开放。
  relevant: true
  hard: [E1d-F2]
  window: [2025-07-12 08:00, 2025-07-13 20:00]
# ---------------------------------------------------------------- more utm
- id: x-u17
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-07 09:45
  subject: 新生入学材料 onboarding docs
  text: 新入学研究生请于7月18日前将 onboarding 材料交到学院办公室（B区一楼），逾期不候。
  relevant: false
- id: x-u18
  map: utm
  category: maintenance
  language: en
  send_time: 2025-07-09 18:30
  subject: Overnight work in the 2F lobby
  text: |
    The ceiling lights in the 2nd floor lobby will be replaced tonight from 22:00 until 03:00 tomorrow. A scaffold
    stands in the middle of the lobby; the area is closed. Please use the C sector corridor to get around.
  relevant: true
  hard: [E1-F2-COR-01]
  window: [2025-07-09 22:00, 2025-07-10 03:00]
- id: x-u19
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-10 12:00
  subject: 失物招领
  text: 有同学在 1A-203 捡到一个蓝色水杯，请失主到一楼大厅前台认领。
  relevant: false
- id: x-u20
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-07-10 18:00
  subject: B区一楼地毯清洗
  text: 7月11日 12:00-14:00 清洗 B区一楼 1B-101、1B-103、1B-105、1B-107 四间教室的地毯，教室内放置风机，请勿进入。走廊正常。
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2025-07-11 12:00, 2025-07-11 14:00]
# ---------------------------------------------------------------- more demo
- id: x-d18
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-09 14:00
  subject: Vortrag im Besprechungsraum 2A-203
  text: Am Donnerstag um 16 Uhr haelt Jonas Weber einen Vortrag ueber Schwarmrobotik im Besprechungsraum 2A-203. Alle sind eingeladen!
  relevant: false
- id: x-d19
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-10 09:30
  subject: IT - VPN certificate renewal
  text: Your VPN certificate expires on July 31. Please renew it in the self-service portal; no action is needed on lab PCs.
  relevant: false
- id: x-d20
  map: demo
  category: network
  language: zh
  send_time: 2025-07-07 19:00
  subject: 网络实验室无线测试
  text: 网络实验室（2C-202）7月8日全天进行无线干扰测试，2C-202 及 C区二楼走廊 Wi-Fi 可能不稳定，联网设备请尽量避开。
  relevant: true
  soft: [SBc-F2-02, SBc-F2-COR]
  window: [2025-07-08 00:00, 2025-07-08 23:59]
- id: x-d21
  map: demo
  category: end
  language: mixed
  send_time: 2025-07-09 11:00
  subject: 2A-205 washroom 已修好
  text: 2A-205 洗手间水管已经修好了，恢复使用。Thanks for your patience!
  relevant: true
  before: [x-d15]
  lifted: [SBa-F2-05]
- id: x-d22
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-11 10:00
  subject: 周五下午茶
  text: 本周五 15:30 在 1C-108 厨房有下午茶，欢迎大家来吃蛋糕～
  relevant: false
# ---------------------------------------------------------------- more cad
- id: x-c18
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 09:00
  subject: 微型教室预约系统上线
  text: 微型教室 booking 系统已上线，E2 一楼各微型教室请在系统里预约使用。
  relevant: false
- id: x-c19
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-10 19:30
  subject: E1d-F1 办公室搬家
  text: |
    7月11日 9:00-18:00 D区 E1d-F1-08、E1d-F1-09 两间办公室搬家，门口堆放家具，禁止通行进入。E1d-F1-10 办公室不受影响。
  relevant: true
  hard: [办公室 E1d-F1-08, 办公室 E1d-F1-09]
  window: [2025-07-11 09:00, 2025-07-11 18:00]
- id: x-c20
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-11 08:30
  subject: 暑期安全培训
  text: 所有进入测试实验研究室的同学须于7月18日前完成线上实验室安全培训并通过考试。
  relevant: false
- id: x-c21
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-07 12:00
  subject: 教学实验室开放日
  text: |
    7月8日 9:00-12:00 E1c-F1-01 教学实验室面向中学生开放参观，走道 教学实验室 一带人较多，请大家尽量绕行，谢谢！
  relevant: true
  soft: [E1c-F1-01 教学实验室, 走道 教学实验室]
  window: [2025-07-08 09:00, 2025-07-08 12:00]
- id: x-u21
  map: utm
  category: end
  language: mixed
  send_time: 2025-07-10 10:15
  subject: "Re: E2 电梯保养 - P3 back in service"
  text: E2 的 P3 电梯已保养完毕，恢复运行 (P3 is back)。P4 still under maintenance until 11:30, 请继续改乘 E1 电梯或 P3。
  relevant: true
  before: [x-u03]
  lifted: [E2-P3]
- id: x-c22
  map: cad
  category: negative
  language: zh
  send_time: 2025-07-09 08:00
  subject: 男卫生间维修（仅限独立那间）
  text: |
    今天 10:00-12:00 维修独立的那间男卫生间，期间关闭。男女卫生间相邻的那一组、以及理论与计算研究室旁的男卫生间不受影响，可正常使用。
  relevant: true
  hard: [男卫生间]
  window: [2025-07-09 10:00, 2025-07-09 12:00]
