# Blind test6 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t6-p01
  map: paper
  category: closure
  language: zh
  send_time: 2025-10-13 08:30
  subject: 【物业】1B-109贵宾会议室周二关闭
  text: |
    各位老师、同学：
    因音视频系统调试，信息学院E1楼一层1B-109贵宾会议室（VIP conference room）将于10月14日（周二）全天关闭，
    调试期间禁止任何人员及设备进入。原定在该会议室召开的会议请改至D区一层1D-101会议室。
    给大家带来不便，敬请谅解。
    SIST物业服务中心
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2025-10-14 00:00, 2025-10-14 23:59]
- id: t6-p02
  map: paper
  category: renovation
  language: mixed
  send_time: 2025-10-13 10:12
  subject: "Renovation: classrooms 1B-101 ~ 1B-105 (1F)"
  text: |
    Dear all,
    B区一楼 rooms 1B-101 至 1B-105 将于 10月15日(周三) 8:00 到 10月17日(周五) 18:00 进行墙面及地面翻新，
    施工区域围挡，非施工人员 please do NOT enter.
    1B-106（Fujing Xie 办公室）及以后的房间不受影响，可正常使用。
    Thanks, 基建处 Wang Lei
  relevant: true
  hard: [E1b-F1-08, E1b-F1-02, E1b-F1-09, E1b-F1-03, E1b-F1-10]
  soft: []
  window: [2025-10-15 08:00, 2025-10-17 18:00]
- id: t6-p03
  map: paper
  category: cleaning
  language: en
  send_time: 2025-10-14 16:40
  subject: Floor waxing tonight – D sector ground floor main corridor
  text: |
    Hello everyone,
    the cleaning contractor will strip and wax the floor of the main corridor of the D sector on the ground floor
    (the one in front of the Mars Lab and the 1D-103 suite) on Wednesday night, from 19:00 until 06:00 on Thursday morning.
    The wax needs the whole night to cure, so nobody – and nothing with wheels – may walk or drive on it.
    The D sector upstairs is cleaned next month, nothing changes there this week.
    Facility Management
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2025-10-15 19:00, 2025-10-16 06:00]
- id: t6-p04
  map: paper
  category: crowd
  language: zh
  send_time: 2025-10-14 09:00
  subject: 期中考试考场安排（周四下午）
  text: |
    教务通知：
    10月16日（周四）13:30-15:30 期中考试在一层 1B-103、1B-105、1B-107 三间教室进行。
    考试期间考场内禁止无关人员进入；考场外的B区一层主走廊请保持安静，非必要请绕行。
    考生请提前15分钟到场。
  relevant: true
  hard: [E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: [E1b-F1-COR-01]
  window: [2025-10-16 13:30, 2025-10-16 15:30]
- id: t6-p05
  map: paper
  category: vertical
  language: en
  send_time: 2025-10-13 17:05
  subject: E2 elevators – maintenance Tuesday morning
  text: |
    Dear colleagues,
    both E2 lifts (P3 and P4, next to the D sector) will be serviced on Tuesday 14 Oct, 9:00–12:00.
    Please use the E1 elevators in the C / B sector instead – they run normally.
    Building services
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2025-10-14 09:00, 2025-10-14 12:00]
- id: t6-p06
  map: paper
  category: vertical
  language: zh
  send_time: 2025-10-15 11:00
  subject: 电梯年检：周六全楼电梯停运
  text: |
    接上级通知，10月18日（周六）8:00-17:00 对E1/E2全部电梯进行年度安全检验，检验期间所有电梯停止运行。
    请需要搬运设备的实验室提前安排。楼梯正常开放。
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-10-18 08:00, 2025-10-18 17:00]
- id: t6-p07
  map: paper
  category: end
  language: zh
  send_time: 2025-10-18 13:20
  subject: 电梯年检进度更新
  text: |
    更新：E1的三部电梯（P1、P2、S1）已检验完毕，现已恢复运行。
    E2的P3、P4两部仍在检验中，预计17:00前完成，请继续暂停使用。
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2025-10-18 13:20, 2025-10-18 17:00]
  before: [t6-p06]
  lifted: [E1-P1, E1-P2, E1-S1]
- id: t6-p08
  map: paper
  category: network
  language: mixed
  send_time: 2025-10-15 15:30
  subject: "[IT] D区一层 Wi-Fi AP 更换"
  text: |
    IT 通知：10/16 (周四) 10:00-16:00 更换 E1 楼 D 区一层全部无线AP，期间该区域 Wi-Fi (ShanghaiTech / eduroam) 会断开，
    有线网络不受影响。二楼 D 区及其他区域 Wi-Fi 正常。
    有问题请联系 it-help，分机 8888。
  relevant: true
  hard: []
  soft: [E1d-F1]
  window: [2025-10-16 10:00, 2025-10-16 16:00]
- id: t6-p09
  map: paper
  category: security
  language: en
  send_time: 2025-10-15 11:25
  subject: URGENT – ground floor suite 1D-103 cordoned off
  text: |
    Security notice: an unattended package was found in front of Prof. Schwertfeger's office on the ground floor.
    The whole 1D-103 suite (rooms 1D-103.A to 1D-103.E) is cordoned off until the police have cleared it.
    Do not enter the suite. The D sector corridor stays open.
    Campus Security
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2025-10-15 11:25, open]
- id: t6-p10
  map: paper
  category: end
  language: en
  send_time: 2025-10-15 14:02
  subject: "RE: URGENT – ground floor suite 1D-103 cordoned off"
  text: |
    All clear. The package belonged to a courier. Suite 1D-103 is open again, sorry for the disruption.
    Campus Security
  relevant: true
  before: [t6-p09]
  lifted: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
- id: t6-p11
  map: paper
  category: weather
  language: zh
  send_time: 2025-10-14 18:00
  subject: 台风“桦加沙”防御提示
  text: |
    气象台发布台风橙色预警，预计10月15日（周三）至16日（周四）有强风暴雨。
    期间：1）校园室外道路暂停一切无人车、配送机器人运行；2）E1楼一、二层阳台关闭，请勿外出。
    室内区域正常开放。
    后勤保障处
  relevant: true
  hard: [outside, E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2025-10-15 00:00, 2025-10-16 23:59]
- id: t6-p12
  map: paper
  category: security
  language: mixed
  send_time: 2025-10-13 09:45
  subject: 消防演练 Fire drill Fri 10:00
  text: |
    本周五 10/17 10:00-10:30 全楼 fire drill。警报响起后请经楼梯疏散到楼外集合点，
    演练期间 elevators 禁止使用。一层和二层大厅会有大量人员经过，请其他人员及设备尽量不要在大厅停留。
    Thank you for your cooperation!  -- SIST 安全办
  relevant: true
  hard: [elevators]
  soft: [E1-F1-COR-01, E1-F2-COR-01]
  window: [2025-10-17 10:00, 2025-10-17 10:30]
- id: t6-p13
  map: paper
  category: renovation
  language: en
  send_time: 2025-10-13 07:50
  subject: Painting works – balconies, second floor
  text: |
    Hi all, painters will be working on the balconies of the second floor from today until Wednesday evening (6 pm).
    Fresh paint and scaffolding: keep off. The ground floor balcony is not part of the job and stays open.
  relevant: true
  hard: [E1b-F2-BAL]
  soft: []
  window: [2025-10-13 07:50, 2025-10-15 18:00]
- id: t6-p14
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-10-14 17:30
  subject: 门禁改造（A区一层双号房间）
  text: |
    保卫处通知：10月15日（周三）9:00-11:30，一层所有双号的1A房间更换门禁锁具，施工期间房门拆下，禁止进入。
    单号房间不受影响。
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  soft: []
  window: [2025-10-15 09:00, 2025-10-15 11:30]
- id: t6-p15
  map: paper
  category: time
  language: en
  send_time: 2025-10-14 08:05
  subject: "MARS LAB 1D-205: KEEP OUT until 14:00"
  text: |
    LASER CALIBRATION IN PROGRESS – 1D-205 (Mars Lab, 2nd floor). Class 3B laser, eye hazard.
    Do not open the door until 2 pm today. Ground floor Mars Lab room is fine.
  relevant: true
  hard: [E1d-F2-13]
  soft: []
  window: [2025-10-14 08:05, 2025-10-14 14:00]
- id: t6-p16
  map: paper
  category: crowd
  language: de
  send_time: 2025-10-13 12:10
  subject: Besuch der Delegation aus München am Mittwoch
  text: |
    Liebe Kolleginnen und Kollegen,
    am Mittwoch, 15.10., besucht uns eine Gruppe von ca. 25 Studierenden der TU München. Von 9:30 bis 12:00 Uhr
    findet eine Führung durch das Robotik-Trainingslabor (1A-106) statt. Wir bitten darum, den Hauptflur im
    C-Bereich des Erdgeschosses in dieser Zeit möglichst freizuhalten und das Labor nur wenn nötig zu betreten.
    Der Empfang findet anschließend im Raum 1D-101 statt.
    Viele Grüße, Soeren Schwertfeger
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01, E1c-F1-08]
  window: [2025-10-15 09:30, 2025-10-15 12:00]
- id: t6-p17
  map: paper
  category: irrelevant
  language: de
  send_time: 2025-10-14 19:30
  subject: Programm für Donnerstagabend
  text: |
    Hallo zusammen,
    am Donnerstag treffen wir uns um 18:30 vor dem Hotel und fahren gemeinsam zum Abendessen in die Innenstadt (Xintiandi).
    Bitte denkt an eure Fahrkarten. Rückfahrt gegen 22 Uhr.
    Grüße, Jonas (Reiseleitung)
  relevant: false
- id: t6-p18
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-10-13 11:00
  subject: "Seminar: SLAM in dynamic environments (Thu 14:00, 1B-201)"
  text: |
    You are cordially invited to the SIST robotics seminar.
    Speaker: Dr. Li Na (ETH Zurich). Title: Long-term SLAM in dynamic environments.
    Time: Thursday 16 Oct, 14:00–15:30. Venue: classroom 1B-201. Coffee and cookies provided.
  relevant: false
- id: t6-p19
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-10-13 10:30
  subject: 第二食堂本周特色菜单
  text: |
    本周二食堂推出秋季特色菜：糖醋小排、蟹粉豆腐、桂花糖藕。周三晚餐加开面食窗口。欢迎品尝！
  relevant: false
- id: t6-p20
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-10-14 09:15
  subject: "[IT] 统一身份认证密码到期提醒 / password expiry"
  text: |
    您的统一身份认证 (SSO) 密码将于 7 天后过期，请登录 https://ids.shanghaitech.edu.cn 修改。
    Your SSO password expires in 7 days. Please change it via the portal. IT 服务台
  relevant: false
- id: t6-p21
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-10-15 08:40
  subject: 2025年度教职工体检安排
  text: |
    人力资源处：今年体检安排在10月20日至24日，地点为浦东某体检中心，请在OA系统预约时段，空腹前往。
  relevant: false
- id: t6-p22
  map: paper
  category: foreign
  language: zh
  send_time: 2025-10-14 13:00
  subject: 生命学院E3楼二层走廊封闭
  text: |
    E3楼（生命科学与技术学院）二层东侧走廊因管道改造于10月15日-17日封闭，请E3楼师生绕行。
  relevant: false
- id: t6-p23
  map: paper
  category: negative
  language: en
  send_time: 2025-10-16 09:10
  subject: "Correction: water shut-off is in building E2, not E1"
  text: |
    Apologies – yesterday's mail about the water shut-off and the closed corridors referred to building E2 (the admin wing).
    Building E1, including the D sector labs and all corridors on both floors, is NOT affected and remains fully accessible.
  relevant: false
- id: t6-p24
  map: paper
  category: cleaning
  language: mixed
  send_time: 2025-10-13 18:00
  subject: SIST Weekly 学院周报 第7期
  text: |
    本周要闻 / This week:
    1. 【讲座】10/14 (Tue) 19:00 "AI for Science" 讲座，1B-201 教室，欢迎参加。
    2. 【保洁】10/16 (Thu) 07:00-09:00 二楼大厅（电梯厅）深度清洁、地面打蜡，期间请勿通行。
    3. 【活动】10/18 (Sat) 羽毛球友谊赛，体育馆，报名截止周五。
    4. 【提醒】食堂周日晚间窗口暂停一周。
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2025-10-16 07:00, 2025-10-16 09:00]
- id: t6-p25
  map: paper
  category: service
  language: zh
  send_time: 2025-10-14 15:20
  subject: 快递收发点临时调整
  text: |
    通知：B区一层1B-108收发室因搬迁，10月15日至16日暂停使用并关闭。期间快递统一在一层大厅临时收发点领取、投递。
    搬迁后新的收发室位置另行通知。
  relevant: true
  hard: [E1b-F1-05]
  soft: []
  window: [2025-10-15 00:00, 2025-10-16 23:59]
- id: t6-p26
  map: paper
  category: maintenance
  language: en
  send_time: 2025-10-16 07:55
  subject: Ceiling leak in 1D-106
  text: |
    There's water coming through the ceiling in 1D-106 (ground floor, D sector). Room is closed until the repair is done.
    Buckets in place – please don't move them. Neighbouring rooms 1D-104 and 1D-108 are dry and open.
  relevant: true
  hard: [E1d-F1-05]
  soft: []
  window: [2025-10-16 07:55, open]
- id: t6-p27
  map: paper
  category: closure
  language: zh
  send_time: 2025-10-16 16:00
  subject: B区一层主走廊周五封闭
  text: |
    因消防管道检修，10月17日（周五）8:00-20:00 B区一层主走廊封闭，设置围挡，禁止通行。
    往来B区请乘电梯到二楼，经B区二层走廊绕行。给大家带来不便，敬请谅解。
  relevant: true
  hard: [E1b-F1-COR-01]
  soft: []
  window: [2025-10-17 08:00, 2025-10-17 20:00]
- id: t6-p28
  map: paper
  category: irrelevant
  language: de
  send_time: 2025-10-15 20:05
  subject: Vortrag morgen um 10 Uhr
  text: |
    Liebe Gruppe, kleine Erinnerung: morgen um 10 Uhr hält Prof. Kneip einen Vortrag über visuelle Odometrie
    im Besprechungsraum 1D-201. Bitte pünktlich sein, danach gibt es Mittagessen in der Mensa.
  relevant: false
# ---------------------------------------------------------------- utm
- id: t6-u01
  map: utm
  category: closure
  language: en
  send_time: 2025-10-14 12:30
  subject: 1A-111 closed Thursday (air quality testing)
  text: |
    Room 1A-111 (ground floor, C sector, last room at the end) will be sealed on Thursday 16 Oct for the whole day for
    air quality / asbestos sampling. No entry. Students booked in 1A-111 have been moved to 1A-109.
  relevant: true
  hard: [E1c-F1-06]
  soft: []
  window: [2025-10-16 00:00, 2025-10-16 23:59]
- id: t6-u02
  map: utm
  category: renovation
  language: zh
  send_time: 2025-10-13 08:10
  subject: 二层1D-203套间吊顶改造
  text: |
    各位：二楼D区1D-203套间（203.A~203.E）自今日起至10月24日（周五）18:00进行吊顶及照明改造，
    施工期间禁止进入。D区二层走廊和1D-205不受影响，可正常通行。
    有疑问请联系总务 陈工 138xxxx1234
  relevant: true
  hard: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2025-10-13 08:10, 2025-10-24 18:00]
- id: t6-u03
  map: utm
  category: crowd
  language: mixed
  send_time: 2025-10-15 21:00
  subject: Hackathon this Friday night 通宵
  text: |
    Hi all~ 本周五 10/17 20:00 到周六 10/18 早上 8:00 在二楼 1B-203 和 1B-205 举办 24h hackathon 的 final round，
    两个教室只对参赛队开放 (no entry for others pls)。
    B区二楼走廊会有很多人拿外卖、走动，路过的同学/机器人尽量绕一下 🙏
    -- 学生会科技部
  relevant: true
  hard: [E1b-F2-09, E1b-F2-10]
  soft: [E1b-F2-COR-01]
  window: [2025-10-17 20:00, 2025-10-18 08:00]
- id: t6-u04
  map: utm
  category: vertical
  language: zh
  send_time: 2025-10-14 16:00
  subject: E1客梯保养
  text: |
    明天（10月15日）13:00-15:00，E1楼P1、P2两部客梯例行保养，暂停使用。
    E1-S1货梯及E2的两部电梯正常运行，请大家错峰使用。
  relevant: true
  hard: [E1-P1, E1-P2]
  soft: []
  window: [2025-10-15 13:00, 2025-10-15 15:00]
- id: t6-u05
  map: utm
  category: end
  language: zh
  send_time: 2025-10-15 15:10
  subject: 回复：E1客梯保养
  text: |
    P1号客梯保养完毕，已恢复使用。
    P2号客梯保养中发现钢丝绳磨损，需要更换，预计周五（10月17日）下班前停用，请继续使用其他电梯。
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2025-10-15 15:10, 2025-10-17 18:00]
  before: [t6-u04]
  lifted: [E1-P1]
- id: t6-u06
  map: utm
  category: network
  language: en
  send_time: 2025-10-13 14:00
  subject: Wi-Fi outage tonight, B sector 2nd floor
  text: |
    Network Operations: all wireless access points on the 2nd floor of the B sector (rooms 1B-2xx and corridors) will be
    replaced on Tue 14 Oct from 22:00 until Wed 15 Oct 02:00. Wi-Fi will be unavailable there during the work.
    Wired ports keep working. Other floors/sectors are not affected.
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2025-10-14 22:00, 2025-10-15 02:00]
- id: t6-u07
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-10-13 16:45
  subject: 二楼电梯厅地面打蜡
  text: |
    保洁通知：明早（周二）6:30-8:00 二楼电梯厅/大厅地面打蜡，地面湿滑，禁止通行。一楼大厅照常。
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2025-10-14 06:30, 2025-10-14 08:00]
- id: t6-u08
  map: utm
  category: security
  language: en
  send_time: 2025-10-16 10:40
  subject: Office sealed – ground floor, B sector
  text: |
    By order of Campus Security, Prof. Tom Kneip's office on the ground floor is sealed following a break-in last night.
    Nobody may enter until further notice; the police may still collect evidence. His office upstairs is not involved.
  relevant: true
  hard: [E1b-F1-07]
  soft: []
  window: [2025-10-16 10:40, open]
- id: t6-u09
  map: utm
  category: time
  language: zh
  send_time: 2025-10-14 09:30
  subject: 1B-110 甲醛治理
  text: |
    张佳杰老师办公室（1B-110）从现在起进行甲醛治理，喷涂后需密闭，至10月16日（周四）中午12点前请勿开门进入。
  relevant: true
  hard: [E1b-F1-06]
  soft: []
  window: [2025-10-14 09:30, 2025-10-16 12:00]
- id: t6-u10
  map: utm
  category: weather
  language: en
  send_time: 2025-10-14 15:05
  subject: Flooding around building E1
  text: |
    After this afternoon's rainstorm the paths and the square around building E1 are under water. Stay off the outdoor
    areas until the water has drained – we will send an all-clear. Inside the building everything is normal.
  relevant: true
  hard: [outside]
  soft: []
  window: [2025-10-14 15:05, open]
- id: t6-u11
  map: utm
  category: foreign
  language: mixed
  send_time: 2025-10-13 13:00
  subject: 学生活动中心电梯维修 / SAC elevator repair
  text: |
    学生活动中心 (Student Activity Center) 1号电梯 10/14-10/15 维修停运，请走楼梯或使用2号电梯。
  relevant: false
- id: t6-u12
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-10-15 08:00
  subject: Parking lot P3 resurfacing
  text: |
    The staff parking lot P3 (west gate) will be resurfaced on the weekend of 18–19 Oct. Please park in P1 or P2.
  relevant: false
- id: t6-u13
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-10-13 09:00
  subject: 学术报告：多机器人协同SLAM
  text: |
    报告题目：多机器人协同SLAM的最新进展
    报告人：李明 教授（浙江大学）
    时间：10月15日（周三）15:00
    地点：D区一层1D-101会议室
    欢迎感兴趣的师生参加！
  relevant: false
- id: t6-u14
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-10-16 11:00
  subject: "VPN 证书更新 / VPN certificate renewal"
  text: |
    学校 VPN 客户端证书将于 10/20 更新，届时请重新下载 EasyConnect 配置文件。No action needed before that.
  relevant: false
- id: t6-u15
  map: utm
  category: negative
  language: zh
  send_time: 2025-10-16 17:00
  subject: 关于明日B区二层停电的说明
  text: |
    补充说明：明天（周五）上午B区二层的停电只涉及实验室插座回路，走廊照明、电梯和网络都不受影响，通行正常，
    各办公室也可以正常进出。请提前保存好实验数据。
  relevant: false
- id: t6-u16
  map: utm
  category: service
  language: en
  send_time: 2025-10-15 09:20
  subject: 1D-204 closed – leave deliveries at 1D-202
  text: |
    Hi, room 1D-204 (2nd floor) is closed today and tomorrow while we move the server racks. Please do not go in.
    Any parcels or deliveries for 1D-204 should be left in 1D-202, our student office next door. Thanks! – Mars Lab admin
  relevant: true
  hard: [E1d-F2-04]
  soft: []
  window: [2025-10-15 09:20, 2025-10-16 23:59]
- id: t6-u17
  map: utm
  category: maintenance
  language: en
  send_time: 2025-10-17 08:15
  subject: AC repair in 1D-101 this morning
  text: |
    FYI the air conditioning in the ground floor meeting room 1D-101 gets repaired this morning 9–11. Ladders and tools
    in the room, so it's off limits. Meetings can use 1D-201 upstairs.
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2025-10-17 09:00, 2025-10-17 11:00]
- id: t6-u18
  map: utm
  category: end
  language: zh
  send_time: 2025-10-17 16:30
  subject: 1D-203套间施工提前完成
  text: |
    好消息：二楼1D-203套间吊顶改造已提前完工并通过验收，即日起恢复正常使用。感谢大家的理解与配合！
  relevant: true
  before: [t6-u02]
  lifted: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
- id: t6-u19
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-10-17 18:00
  subject: 研究生会周报
  text: |
    1. 10月20日起研究生学位论文开题报告开始提交，请在系统中上传。
    2. 本周末组织滴水湖骑行活动，周六9点学校南门集合。
    3. 图书馆三楼自习室延长开放至23:00。
  relevant: false
# ---------------------------------------------------------------- demo
- id: t6-d01
  map: demo
  category: closure
  language: en
  send_time: 2025-10-13 09:05
  subject: Meeting room 1A-103 unavailable Tuesday
  text: |
    Dear all, the A-sector meeting room on the ground floor (1A-103) gets a new carpet on Tuesday, 8:00–17:00.
    The room is closed. Please book 1B-103 instead.
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2025-10-14 08:00, 2025-10-14 17:00]
- id: t6-d02
  map: demo
  category: renovation
  language: de
  send_time: 2025-10-13 07:30
  subject: Umbau Büros 2B-201 bis 2B-204
  text: |
    Liebe Mitarbeitende,
    von Montag, 13.10., bis Freitag, 17.10., werden die Räume 2B-201 bis 2B-204 im 2. OG (B-Sektor) jeweils von 7 bis 17 Uhr
    umgebaut. Der Zutritt ist in dieser Zeit verboten. Als Ausweichbesprechungsraum steht 2A-203 zur Verfügung.
    Frau Bello und Herr Brandt arbeiten diese Woche im Homeoffice.
    Ihr Gebäudemanagement
  relevant: true
  hard: [SBb-F2-01, SBb-F2-02, SBb-F2-03, SBb-F2-04]
  soft: []
  window: [2025-10-13 07:00, 2025-10-17 17:00]
- id: t6-d03
  map: demo
  category: crowd
  language: de
  send_time: 2025-10-15 10:00
  subject: Herbstfest im Foyer am Freitag
  text: |
    Hallo zusammen! Am Freitag (17.10.) feiern wir ab 16 Uhr bis ca. 20 Uhr unser Herbstfest in der Eingangshalle (1B-100).
    Es wird voll – wer nicht mitfeiert, meidet die Halle bitte nach Möglichkeit. Brezn und Radler gibt's für alle! 🥨
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2025-10-17 16:00, 2025-10-17 20:00]
- id: t6-d04
  map: demo
  category: vertical
  language: zh
  send_time: 2025-10-15 17:20
  subject: 1号电梯周四检修
  text: |
    各位好，SB楼1号电梯（靠近服务器机房那部）10月16日（周四）9:00-16:00检修停运，2号电梯正常运行，请大家使用2号电梯。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2025-10-16 09:00, 2025-10-16 16:00]
- id: t6-d05
  map: demo
  category: vertical
  language: en
  send_time: 2025-10-13 08:00
  subject: Both elevators out of service
  text: |
    Due to a power supply fault both elevators in building SB are out of service until further notice.
    We are working with the vendor. The stairs in the A and C sectors are open.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-10-13 08:00, open]
- id: t6-d06
  map: demo
  category: end
  language: en
  send_time: 2025-10-13 15:30
  subject: "Update: elevator 2 running again"
  text: |
    Update on this morning's outage: elevator 2 is back in service. Elevator 1 stays out of service until the spare part
    arrives (expected Wednesday noon).
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2025-10-13 15:30, 2025-10-15 12:00]
  before: [t6-d05]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t6-d07
  map: demo
  category: network
  language: mixed
  send_time: 2025-10-14 18:30
  subject: "C区二楼 Wi-Fi 不稳定 (interference test)"
  text: |
    大家好，networking lab (2C-202) 明天 周三 14:00-17:00 做 2.4G/5G 干扰测试，
    C 区二楼整层的 Wi-Fi 会时断时续，建议联网设备这段时间避开。一楼不受影响。
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2025-10-15 14:00, 2025-10-15 17:00]
- id: t6-d08
  map: demo
  category: cleaning
  language: de
  send_time: 2025-10-14 11:00
  subject: Grundreinigung Küche und WC im C-Bereich
  text: |
    Am Mittwoch, 15.10., von 18:00 bis 22:00 Uhr werden die Teeküche (1C-108) und das WC (1C-104) im C-Bereich des
    Erdgeschosses grundgereinigt. Der Boden ist nass – bitte nicht betreten. Die Toiletten im A-Bereich sind geöffnet.
  relevant: true
  hard: [SBc-F1-08, SBc-F1-04]
  soft: []
  window: [2025-10-15 18:00, 2025-10-15 22:00]
- id: t6-d09
  map: demo
  category: security
  language: en
  send_time: 2025-10-16 09:00
  subject: New access policy for server rooms
  text: |
    Following the audit, both server rooms (1B-190 and 2B-290) are restricted to IT staff with a badge, effective
    immediately and until further notice. Robots and visitors must not enter. Deliveries for IT go to Lukas Brandt's office.
  relevant: true
  hard: [SBb-F1-UT, SBb-F2-UT]
  soft: []
  window: [2025-10-16 09:00, open]
- id: t6-d10
  map: demo
  category: weather
  language: zh
  send_time: 2025-10-13 20:00
  subject: 大风预警
  text: |
    气象部门发布大风黄色预警。10月14日（周二）全天暂停室外配送，机器人请勿出楼，校园道路上可能有掉落的树枝。
    楼内一切正常。
  relevant: true
  hard: [outside]
  soft: []
  window: [2025-10-14 00:00, 2025-10-14 23:59]
- id: t6-d11
  map: demo
  category: security
  language: de
  send_time: 2025-10-14 08:30
  subject: Feueralarmprobe Donnerstag
  text: |
    Am Donnerstag, 16.10., findet zwischen 10:00 und 10:45 Uhr eine Feueralarmprobe im gesamten Gebäude statt.
    Während der Übung dürfen die Aufzüge nicht benutzt werden. Sammelplatz ist vor dem Haupteingang draußen.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2025-10-16 10:00, 2025-10-16 10:45]
- id: t6-d12
  map: demo
  category: maintenance
  language: en
  send_time: 2025-10-15 13:00
  subject: Pest control – A sector, ground floor, Saturday
  text: |
    Pest control will treat the A sector of the ground floor (offices 1A-101 to 1A-108, the corridor and the stairwell)
    on Saturday 18 Oct, 08:00–14:00. No entry during treatment. The A sector upstairs and all other sectors are not affected.
  relevant: true
  hard: [SBa-F1]
  soft: []
  window: [2025-10-18 08:00, 2025-10-18 14:00]
- id: t6-d13
  map: demo
  category: renovation
  language: zh
  send_time: 2025-10-14 10:00
  subject: Priya Raman老师办公室换地毯
  text: |
    Priya Raman 老师的办公室（C区一楼）周三、周四两天更换地毯，早8点到晚6点，期间请勿进入，有事请发邮件联系。
  relevant: true
  hard: [SBc-F1-01]
  soft: []
  window: [2025-10-15 08:00, 2025-10-16 18:00]
- id: t6-d14
  map: demo
  category: cleaning
  language: en
  send_time: 2025-10-16 12:00
  subject: Window cleaning Friday – 2nd floor A sector
  text: |
    The window cleaners will do all odd-numbered rooms on the second floor of the A sector on Friday morning, 8–12.
    Please keep out of those rooms while they're on the ladders. Even-numbered rooms follow next week.
  relevant: true
  hard: [SBa-F2-01, SBa-F2-03, SBa-F2-05, SBa-F2-07]
  soft: []
  window: [2025-10-17 08:00, 2025-10-17 12:00]
- id: t6-d15
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-10-13 09:30
  subject: Speiseplan Mensa KW 42
  text: |
    Montag: Käsespätzle | Dienstag: Currywurst mit Pommes | Mittwoch: Gemüselasagne | Donnerstag: Schweinebraten
    Freitag: Backfisch. Guten Appetit!
  relevant: false
- id: t6-d16
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-10-14 14:00
  subject: New travel reimbursement form
  text: |
    HR reminder: from November, travel expenses must be filed with the new online form. Paper forms are no longer accepted.
  relevant: false
- id: t6-d17
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-10-15 09:00
  subject: 周四讲座：人机交互中的信任
  text: |
    周四下午3点在A区一楼教室（1A-108）举办讲座“人机交互中的信任问题”，主讲人 Yuki Tanaka。欢迎参加。
  relevant: false
- id: t6-d18
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2025-10-16 16:00
  subject: 停车场 parking 收费调整
  text: |
    自11月1日起，SB楼地面停车场 parking fee 调整为 5元/小时，教职工月卡不变。
  relevant: false
- id: t6-d19
  map: demo
  category: foreign
  language: en
  send_time: 2025-10-14 07:45
  subject: Library elevator out of order
  text: |
    The elevator in the library building is out of order today. Book returns can be made at the ground floor desk.
  relevant: false
- id: t6-d20
  map: demo
  category: negative
  language: de
  send_time: 2025-10-15 16:00
  subject: "Reinigung Dienstag: nur Gebäude SA"
  text: |
    Zur Klarstellung: die Grundreinigung der Flure am kommenden Dienstag betrifft ausschließlich das Nachbargebäude SA.
    Im Gebäude SB sind alle Flure, Büros und Aufzüge ganz normal nutzbar.
  relevant: false
- id: t6-d21
  map: demo
  category: service
  language: en
  send_time: 2025-10-13 16:00
  subject: Coffee machine swap in the C kitchen
  text: |
    The ground-floor kitchen 1C-108 is closed tomorrow (Tue) 10:00–12:00 while the new coffee machine is installed.
    In the meantime free coffee is served in meeting room 1B-103. Mugs can be collected in the storage room 2C-208.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2025-10-14 10:00, 2025-10-14 12:00]
- id: t6-d22
  map: demo
  category: end
  language: zh
  send_time: 2025-10-18 11:30
  subject: A区一楼灭虫提前结束
  text: |
    A区一楼灭虫作业已提前完成，通风完毕，现在可以正常通行和进入办公室。
  relevant: true
  before: [t6-d12]
  lifted: [SBa-F1]
- id: t6-d23
  map: demo
  category: closure
  language: en
  send_time: 2025-10-14 17:00
  subject: Film shooting Wednesday, B corridor 2nd floor
  text: |
    A film crew is shooting the university image video on Wednesday 13:00–18:00 in the B-sector corridor on the 2nd floor.
    The corridor will be fenced off – do NOT pass the barrier. Offices in sector A and C on that floor can be reached as usual
    through their own corridors; the lobby downstairs is not used by the crew.
  relevant: true
  hard: [SBb-F2-COR]
  soft: []
  window: [2025-10-15 13:00, 2025-10-15 18:00]
- id: t6-d24
  map: demo
  category: time
  language: de
  send_time: 2025-10-16 15:00
  subject: Wartung Serverraum 1B-190 heute Nacht
  text: |
    Heute Nacht von 23:00 bis morgen früh 03:00 Uhr wird der Serverraum 1B-190 im Erdgeschoss gewartet und ist gesperrt.
    Das WLAN im Gebäude ist davon nicht betroffen. Bei Problemen: Jonas Weber, 1B-104.
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2025-10-16 23:00, 2025-10-17 03:00]
- id: t6-d25
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-10-17 17:00
  subject: SB Friday newsletter
  text: |
    * Welcome to our new PhD students Elif Yilmaz and Noah Fischer (C sector)!
    * The robotics lab (1C-102) won the best demo award at IROS – congratulations.
    * Reminder: submit your timesheets by Monday.
    * Book club meets next Thursday in the kitchen at 17:30.
  relevant: false
- id: t6-d26
  map: demo
  category: network
  language: de
  send_time: 2025-10-13 11:15
  subject: WLAN-Ausfall im A-Sektor, 2. OG
  text: |
    Liebe Kolleg*innen, am Dienstag zwischen 9 und 11 Uhr wird im A-Sektor im 2. OG der WLAN-Controller getauscht.
    In dieser Zeit gibt es dort kein WLAN (Flur, Büros, Seminarraum 2A-208). Das Erdgeschoss ist nicht betroffen.
    Gruesse, Ivan Petrov (IT)
  relevant: true
  hard: []
  soft: [SBa-F2]
  window: [2025-10-14 09:00, 2025-10-14 11:00]
# ---------------------------------------------------------------- cad
- id: t6-c01
  map: cad
  category: closure
  language: zh
  send_time: 2025-10-13 08:45
  subject: 报告厅周三封闭维修
  text: |
    E1a-F1-01 报告厅（363座）因座椅更换，10月15日（周三）全天封闭，禁止进入。原定活动改至会议室举行。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  soft: []
  window: [2025-10-15 00:00, 2025-10-15 23:59]
- id: t6-c02
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-10-14 08:20
  subject: 开水间开水器更换
  text: |
    E2电梯厅旁边的开水间今天9:00-12:00更换开水器，期间关闭，地上有管线，请勿进入。
    需要打水的同学请到另一个开水间（B区、阳台附近那个），正常供应。
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2025-10-14 09:00, 2025-10-14 12:00]
- id: t6-c03
  map: cad
  category: renovation
  language: mixed
  send_time: 2025-10-13 09:30
  subject: D区一层 干实验室 改造 (dry labs renovation)
  text: |
    各位老师：D区一层所有“测试实验研究室（干）”(E1d-F1-03 / 04 / 05 / 06) 从 10/14 到 10/31 进行改造，
    施工期间 no entry。湿实验室 E1d-F1-13、E1d-F1-14 照常使用，请从走廊正常进出。
  relevant: true
  hard: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）, E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  soft: []
  window: [2025-10-14 00:00, 2025-10-31 23:59]
- id: t6-c04
  map: cad
  category: crowd
  language: zh
  send_time: 2025-10-15 12:00
  subject: 新生入学教育 大厅人流提醒
  text: |
    明天（10月16日）下午13:30-14:30 报告厅举办研究生入学教育，散场前后一层大厅（无障碍电梯、货梯所在的电梯厅一带）人员密集，
    请大家尽量避开该区域。报告厅只对参会人员开放。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  soft: ["-23"]
  window: [2025-10-16 13:30, 2025-10-16 14:30]
- id: t6-c05
  map: cad
  category: vertical
  language: zh
  send_time: 2025-10-14 16:10
  subject: E2客梯保养
  text: |
    明天（周三）上午9点到12点，E2电梯厅的两部客梯进行保养，电梯厅设围栏，暂停通行。
    E1那边的无障碍电梯和货梯正常使用。
  relevant: true
  hard: ["-22"]
  soft: []
  window: [2025-10-15 09:00, 2025-10-15 12:00]
- id: t6-c06
  map: cad
  category: network
  language: mixed
  send_time: 2025-10-14 10:00
  subject: "理论与计算研究室 AP 更换 / Wi-Fi down"
  text: |
    IT: 10/15 (Wed) 9:00-18:00 更换 E1b-F1-07、E1b-F1-08 两间理论与计算研究室的无线AP，这两间房 Wi-Fi 不可用，
    有线网正常。其他房间不受影响。
  relevant: true
  hard: []
  soft: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-10-15 09:00, 2025-10-15 18:00]
- id: t6-c07
  map: cad
  category: security
  language: zh
  send_time: 2025-10-15 14:35
  subject: 【紧急】E1d-F1-13湿实验室化学品泄漏
  text: |
    紧急通知：E1d-F1-13 测试实验研究室（湿）发生少量化学品泄漏，现已封锁，另行通知前任何人不得进入。
    隔壁 E1d-F1-14 湿实验室通风正常，可以继续使用。请勿在门口聚集。
    实验室安全办公室
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13]
  soft: []
  window: [2025-10-15 14:35, open]
- id: t6-c08
  map: cad
  category: end
  language: zh
  send_time: 2025-10-16 09:00
  subject: E1d-F1-13湿实验室解除封锁
  text: |
    经检测，E1d-F1-13 湿实验室空气质量已达标，即日起解除封锁，恢复正常使用。
  relevant: true
  before: [t6-c07]
  lifted: [测试实验研究室（湿） E1d-F1-13]
- id: t6-c09
  map: cad
  category: weather
  language: zh
  send_time: 2025-10-15 07:00
  subject: 暴雨 阳台积水
  text: |
    昨夜暴雨，一楼阳台严重积水、地面湿滑，今天全天禁止进入，待排水完成后另行通知。
  relevant: true
  hard: [阳台]
  soft: []
  window: [2025-10-15 07:00, open]
- id: t6-c10
  map: cad
  category: security
  language: mixed
  send_time: 2025-10-16 10:00
  subject: 消防演练 fire drill 周五15:00
  text: |
    周五 10/17 15:00-15:30 消防演练：报告厅人员将经“通道 M1528”疏散，该通道届时人很多，请勿在通道内停留或通行（尽量）。
    集合点在一层大厅，演练结束后正常。
  relevant: true
  hard: []
  soft: [通道 M1528]
  window: [2025-10-17 15:00, 2025-10-17 15:30]
- id: t6-c11
  map: cad
  category: closure
  language: zh
  send_time: 2025-10-16 17:00
  subject: 教学实验室周六停电检修
  text: |
    10月18日（周六）8:00-18:00，E1c-F1-01、05、06、08 四间教学实验室停电检修，实验室锁门，禁止进入。
    其余教学实验室不受影响。
  relevant: true
  hard: [E1c-F1-01 教学实验室, E1c-F1-05 教学实验室, E1c-F1-06 教学实验室, E1c-F1-08 教学实验室]
  soft: []
  window: [2025-10-18 08:00, 2025-10-18 18:00]
- id: t6-c12
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-10-13 15:00
  subject: 卫生间消毒
  text: |
    今晚（周一）20:00-22:00 对残卫、清洁间和淋浴间进行消毒，期间暂停使用，请勿进入。
  relevant: true
  hard: [残卫 清洁间, 淋浴]
  soft: []
  window: [2025-10-13 20:00, 2025-10-13 22:00]
- id: t6-c13
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-10-14 11:30
  subject: D区会议室空调维修
  text: |
    D区一层会议室（E1d-F1-07 旁边那间）空调漏水，10月15日8:00-13:00维修，会议室关闭。
    当天上午的组会请改到 E2-F1-12 举行。
  relevant: true
  hard: [会议室]
  soft: []
  window: [2025-10-15 08:00, 2025-10-15 13:00]
- id: t6-c14
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-10-13 11:00
  subject: 食堂秋季新品
  text: |
    一食堂本周推出酸菜鱼、小龙虾拌面等新品，周五中午水果免费供应。
  relevant: false
- id: t6-c15
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-10-14 09:30
  subject: 组会通知
  text: |
    本周组会改在周四上午10点，D区一层会议室，每人汇报10分钟，请提前准备PPT。
  relevant: false
- id: t6-c16
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-10-15 10:00
  subject: 邮箱系统迁移 Email migration
  text: |
    学校邮箱将于 10/25 迁移至新平台 (Exchange Online)，迁移期间约 2 小时无法收发邮件，请提前备份重要邮件。
  relevant: false
- id: t6-c17
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-10-16 08:30
  subject: 研究生奖学金申请
  text: |
    2025-2026学年研究生学业奖学金开始申请，截止日期10月31日，请在研究生系统提交材料。
  relevant: false
- id: t6-c18
  map: cad
  category: foreign
  language: zh
  send_time: 2025-10-14 14:00
  subject: E3楼开水间停水
  text: |
    E3楼一层开水间因水管维修，10月15日全天停止供水，请E3楼的同学到二楼打水。
  relevant: false
- id: t6-c19
  map: cad
  category: negative
  language: zh
  send_time: 2025-10-15 18:30
  subject: 关于停电通知的更正
  text: |
    更正：昨天通知的“周五D区停电”仅涉及D区二楼，一楼各实验室、办公室、走廊照常，通行不受任何影响。
  relevant: false
- id: t6-c20
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-10-16 08:10
  subject: D区女卫生间漏水
  text: |
    D区一层女卫生间（男卫生间隔壁那间）水管漏水，维修完成前暂停使用，请使用其他卫生间。
  relevant: true
  hard: [女卫生间]
  soft: []
  window: [2025-10-16 08:10, open]
- id: t6-c21
  map: cad
  category: time
  language: mixed
  send_time: 2025-10-15 16:00
  subject: 微型教室地面施工 tonight
  text: |
    Notice: E2-F1-09、E2-F1-10 两间微型教室 今晚 22:00 到明早 06:00 做环氧地坪，地面未干前禁止进入。
    明天早上第一节课照常。
  relevant: true
  hard: [E2-F1-09 微型教室, E2-F1-10 微型教室]
  soft: []
  window: [2025-10-15 22:00, 2025-10-16 06:00]
- id: t6-c22
  map: cad
  category: renovation
  language: zh
  send_time: 2025-10-13 14:30
  subject: B区换窗施工
  text: |
    B区一层E1b-F1-04至E1b-F1-06三间房间本周四、周五（10/16-10/17）8:30-17:30更换外窗，施工期间禁止入内。
    E1b-F1-07、08理论与计算研究室不受影响。
  relevant: true
  hard: [E1b-F1-04, E1b-F1-05, E1b-F1-06]
  soft: []
  window: [2025-10-16 08:30, 2025-10-17 17:30]
- id: t6-c23
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-10-17 17:30
  subject: 学院周报（第7期）
  text: |
    【喜报】我院学生在全国大学生机器人大赛中获一等奖。
    【讲座】下周二14:00 会议室 “大模型与机器人” 讲座。
    【提醒】请各实验室于10月24日前提交安全自查表。
  relevant: false
- id: t6-c24
  map: cad
  category: crowd
  language: en
  send_time: 2025-10-16 11:00
  subject: Career fair in the micro classrooms, Friday
  text: |
    The SIST career fair takes place on Friday 17 Oct, 10:00–16:00, in the E2 micro classrooms E2-F1-13, E2-F1-14 and E2-F1-16.
    Company booths are set up inside those three rooms – please do not enter them unless you are visiting the fair.
    The other micro classrooms are used as normal.
  relevant: true
  hard: [E2-F1-13 微型教室, E2-F1-14 微型教室, E2-F1-16 微型教室]
  soft: []
  window: [2025-10-17 10:00, 2025-10-17 16:00]
