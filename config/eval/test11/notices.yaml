# Blind test11 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:

# ---------------------------------------------------------------- paper
- id: t11-p01
  map: paper
  category: renovation
  language: zh
  send_time: 2026-03-09 09:12
  subject: 【设备处】1D-105 Mars Lab 地面施工通知
  text: |
    各位老师、同学：
    因实验室地面环氧自流平施工，信息学院1号楼 D 区一楼 1D-105（Mars Lab）将于 3月10日（周二）08:00 至 3月11日（周三）20:00 封闭，施工期间任何人员及机器人不得进入，地面未干透前请勿踩踏。
    施工期间 Mars Lab 同学可临时使用同层 1D-101 会议室办公。二楼的 1D-205 不受影响。
    设备与资产处
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-03-10 08:00, 2026-03-11 20:00]

- id: t11-p02
  map: paper
  category: end
  language: zh
  send_time: 2026-03-11 16:45
  subject: 1D-105 地面施工已完工
  text: |
    各位好，1D-105 地面施工今天下午已提前完成并通过验收，地面已干，即刻恢复正常使用。借用的 1D-101 会议室请在今晚前归还。谢谢配合！
  relevant: true
  before: [t11-p01]
  lifted: [E1d-F1-13]

- id: t11-p03
  map: paper
  category: cleaning
  language: en
  send_time: 2026-03-09 08:05
  subject: Facilities Weekly - Week 11 (9-15 March)
  text: |
    Dear colleagues,
    here is what Facility Management has planned for this week:
    1. Canteen 2 - Monday 9 March: breakfast service starts at 7:30 instead of 7:00 because of a staff training.
    2. Floor care - Thursday 12 March, 20:00 until Friday 13 March, 06:00: the main corridor of B sector on the ground floor of SIST building 1 will be stripped and re-waxed. The corridor is closed during the works and stays slippery until it is dry. The B sector corridor on the 2nd floor is not affected.
    3. Parking - Friday 13 March: line marking in parking lot P3, please park in P1.
    4. Reminder - the lost & found box has moved to the security office at the north gate.
    Have a good week,
    Facility Management Team
  relevant: true
  hard: [E1b-F1-COR-01]
  soft: []
  window: [2026-03-12 20:00, 2026-03-13 06:00]

- id: t11-p04
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-03-10 17:20
  subject: 【提醒】周四 Industry Partner Day 人流提示
  text: |
    Hi all，周四（3/12）14:00-17:00 学院在 1B-109 VIP conference room 举办 Industry Partner Day。签到、茶歇和 poster session 都设在一楼大厅（lobby），预计 150+ 人。
    这段时间大厅会非常拥挤，非参会人员和送货机器人请尽量不要穿过大厅，可以走 C 区一楼主走廊绕行。
    谢谢理解～ SIST 学院办公室
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-03-12 14:00, 2026-03-12 17:00]

- id: t11-p05
  map: paper
  category: vertical
  language: en
  send_time: 2026-03-11 10:00
  subject: Elevator shutdown - annual safety inspection, Saturday
  text: |
    To all occupants of SIST Building 1:
    On Saturday, 14 March, all elevators of the building (the three lobby elevators and the two D sector elevators) will be taken out of service from 08:30 to about 16:00 for the statutory annual inspection by the municipal special equipment inspection institute. Please use the staircases. Goods that need an elevator should be moved on Friday.
    Building Management
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-03-14 08:30, 2026-03-14 16:00]

- id: t11-p06
  map: paper
  category: vertical
  language: zh
  send_time: 2026-03-10 08:30
  subject: D区电梯故障停运
  text: |
    紧急通知：D区的两部电梯（E2-P3、E2-P4）今早出现门机故障，已停运，维保公司正在排查，修好之前请不要使用。大厅的三部电梯运行正常，请绕到大厅乘梯。
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-03-10 08:30, open]

- id: t11-p07
  map: paper
  category: end
  language: mixed
  send_time: 2026-03-11 16:20
  subject: "Re: D区电梯故障停运 - update"
  text: |
    Update：E2-P3 已修好，下午 4 点起恢复运行 ✅
    E2-P4 的 door motor 还在等配件，继续停用到 3月13日（周五）18:00，期间请使用 E2-P3 或大厅电梯。
  relevant: true
  hard: [E2-P4]
  soft: []
  window: [2026-03-11 16:20, 2026-03-13 18:00]
  before: [t11-p06]
  lifted: [E2-P3]

- id: t11-p08
  map: paper
  category: network
  language: en
  send_time: 2026-03-10 15:30
  subject: "[IT Services] Wi-Fi outage D sector 2F, Wed 10:00-12:00"
  text: |
    Dear users,
    we will replace the wireless access points in D sector, 2nd floor (all rooms 1D-201 to 1D-208 and the corridors in between) on Wednesday 11 March between 10:00 and 12:00. During this time Wi-Fi will drop out repeatedly in that part of the building; wired ports are not affected. D sector on the ground floor and all other sectors keep normal Wi-Fi.
    IT Services Helpdesk
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-03-11 10:00, 2026-03-11 12:00]

- id: t11-p09
  map: paper
  category: network
  language: zh
  send_time: 2026-03-12 15:00
  subject: 今晚C区一楼教室无线网络割接
  text: |
    各位：
    今晚 10 点到凌晨 2 点，网络中心将对 C 区一楼单号房间（1A-101 至 1A-111）的无线 AP 进行割接，期间这些房间 Wi-Fi 中断。双号房间和走廊不受影响。
    如有晚间实验请提前安排。
    信息中心
  relevant: true
  hard: []
  soft: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-04, E1c-F1-05, E1c-F1-06]
  window: [2026-03-12 22:00, 2026-03-13 02:00]

- id: t11-p10
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-03-09 11:00
  subject: "SIST Seminar: Learning-based SLAM in Dynamic Scenes"
  text: |
    Speaker: Prof. Hannah Liu (TU Delft)
    Time: Thursday 12 March 2026, 16:00-17:30
    Venue: 1D-201 meeting room
    Abstract: Most SLAM systems assume a static world. This talk presents recent work on separating moving objects from the map in real time.
    All are welcome. Coffee and cookies will be served.
  relevant: false

- id: t11-p11
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-03-09 10:30
  subject: 第二食堂本周特色菜单
  text: |
    本周（3.9-3.15）二食堂推出春季时令菜：周一 腌笃鲜，周二 清炒马兰头，周三 香椿炒蛋，周四 酱鸭，周五 荠菜大馄饨。晚餐窗口延长至 20:00，欢迎品尝！
    后勤保障部
  relevant: false

- id: t11-p12
  map: paper
  category: foreign
  language: zh
  send_time: 2026-03-10 09:40
  subject: 生命学院大楼停电检修通知
  text: |
    因配电柜改造，生命科学与技术学院（SLST）大楼 L 区 1-3 层将于 3月12日 8:00-14:00 停电，期间该楼电梯停运，请相关课题组提前做好冰箱、培养箱等设备的保护措施。
  relevant: false

- id: t11-p13
  map: paper
  category: security
  language: en
  send_time: 2026-03-09 14:05
  subject: SECURITY ALERT - 2nd floor balcony B sector cordoned off
  text: |
    Campus Security: an unattended package was found on the balcony of B sector, 2nd floor. The balcony has been cordoned off and the police are on their way. Until further notice nobody may enter that balcony. The ground-floor balcony and the B sector corridors remain open. Please do not touch unattended items.
  relevant: true
  hard: [E1b-F2-BAL]
  soft: []
  window: [2026-03-09 14:05, open]

- id: t11-p14
  map: paper
  category: end
  language: en
  send_time: 2026-03-09 16:40
  subject: All clear - B sector 2F balcony reopened
  text: |
    Update from Campus Security: the package on the 2F balcony turned out to be a lab delivery that a courier had left there. The cordon has been removed and the balcony is open again. Thank you for your patience.
  relevant: true
  before: [t11-p13]
  lifted: [E1b-F2-BAL]

- id: t11-p15
  map: paper
  category: closure
  language: de
  send_time: 2026-03-09 18:30
  subject: Sperrung 1A-106 fuer unsere Roboter-Demo
  text: |
    Liebe Kolleginnen und Kollegen,
    fuer den Aufbau unserer Demo (Besuchergruppe der TU Muenchen) ist das robotics training lab, Raum 1A-106, am Mittwoch, den 11.03., von 9:00 bis 17:00 Uhr gesperrt. Bitte in dieser Zeit keine Lieferungen in den Raum schicken. Der C-Flur davor bleibt frei.
    Viele Gruesse
    Joerg Bauer (TUM)
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2026-03-11 09:00, 2026-03-11 17:00]

- id: t11-p16
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-03-10 12:15
  subject: Abendessen am Donnerstag
  text: |
    Hallo zusammen, am Donnerstag gehen wir gemeinsam essen. Treffpunkt 18:30 an der Bushaltestelle vor dem Haupttor, der Tisch im Restaurant "Lao Shanghai" ist reserviert. Bitte bis Mittwoch Bescheid geben, ob ihr dabei seid.
    Gruesse, Anja
  relevant: false

- id: t11-p17
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-03-11 09:00
  subject: 1D-203 套间空调检修
  text: |
    Schwertfeger 老师课题组各位：
    物业定于 3月13日（周五）9:00-12:00 对二楼 1D-203 套间（A、B、C、D、E 五个小间）的风机盘管进行检修，检修人员需逐间作业，期间请勿进入，也不要安排机器人往里面送东西。外面的 D 区走廊正常通行。
  relevant: true
  hard: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-03-13 09:00, 2026-03-13 12:00]

- id: t11-p18
  map: paper
  category: crowd
  language: en
  send_time: 2026-03-12 09:10
  subject: Open Lab Day this Saturday - expect visitors
  text: |
    Hi everyone,
    on Saturday 14 March from 10:00 to 15:00 about 300 high-school students and parents will walk along the C sector main corridor on the ground floor and look into the teaching labs through the glass walls. The corridor will be packed; staff and delivery robots are kindly asked to avoid it if possible. The lobby stays open as usual, and the upper floor is not part of the tour.
    Thanks, Admissions Office
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01]
  window: [2026-03-14 10:00, 2026-03-14 15:00]

- id: t11-p19
  map: paper
  category: weather
  language: mixed
  send_time: 2026-03-12 11:30
  subject: ⚠️暴雨橙色预警
  text: |
    【物业群转发】⚠️⚠️
    气象台发布暴雨橙色预警！
    今天 14:00 起至明天（3/13）早上 8:00：
    1️⃣ 室外区域禁止 robot / AGV 外出送货
    2️⃣ 一楼 B 区阳台排水慢、会积水，请勿进入
    3️⃣ 二楼阳台有顶棚，不受影响
    请大家关好门窗🙏
  relevant: true
  hard: [outside, E1b-F1-BAL]
  soft: []
  window: [2026-03-12 14:00, 2026-03-13 08:00]

- id: t11-p20
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-03-10 08:00
  subject: "Action required: your SIST account password expires soon"
  text: |
    Dear user, the password of your ShanghaiTech account will expire in 7 days. Please change it via the self-service portal before 17 March. IT staff will never ask for your password by email.
    IT Services
  relevant: false

- id: t11-p21
  map: paper
  category: time
  language: de
  send_time: 2026-03-10 09:05
  subject: "KORREKTUR: Sperrung 1A-106 erst am Donnerstag"
  text: |
    Kleine Korrektur zu meiner Mail von gestern: Die Demo wurde verschoben, der Raum 1A-106 ist daher nicht am Mittwoch, sondern am Donnerstag, 12.03., gesperrt - Uhrzeit unveraendert (9-17 Uhr). Am Mittwoch ist der Raum ganz normal nutzbar.
    Sorry fuer das Durcheinander! Joerg
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2026-03-12 09:00, 2026-03-12 17:00]
  before: [t11-p15]

- id: t11-p22
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-03-12 10:30
  subject: 【更正】1D-203 空调检修范围
  text: |
    更正昨天的通知：周五（3/13）上午 9:00-12:00 检修的只有 1D-203 的 C、D、E 三个小间。A 间和 B 间的盘管上个月已经换过，这次不用进去，可以正常使用。
  relevant: true
  hard: [E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-03-13 09:00, 2026-03-13 12:00]
  before: [t11-p17]
  lifted: [E1d-F2-08, E1d-F2-09]

- id: t11-p23
  map: paper
  category: renovation
  language: en
  send_time: 2026-03-12 17:00
  subject: Projector installation, rooms 1B-201 to 1B-205, Monday morning
  text: |
    Please note that new laser projectors and screens will be installed in rooms 1B-201 through 1B-205 (2nd floor, B sector) on Monday, 16 March, 08:00-12:00. The rooms are closed during the installation - no access for people or robots, ladders and cables on the floor. Classes are moved to 1B-101 to 1B-107 on the ground floor. 1B-206 and the rooms after it are not affected.
  relevant: true
  hard: [E1b-F2-08, E1b-F2-02, E1b-F2-09, E1b-F2-03, E1b-F2-10]
  soft: []
  window: [2026-03-16 08:00, 2026-03-16 12:00]

- id: t11-p24
  map: paper
  category: negative
  language: zh
  send_time: 2026-03-11 08:40
  subject: 关于"一楼大厅周三封闭"的说明
  text: |
    近日有老师询问本周三一楼大厅是否封闭。经核实，周三封闭施工的是 E3 楼的大厅，信息学院 1 号楼一楼大厅周三正常开放，不受影响，特此说明。
  relevant: false

- id: t11-p25
  map: paper
  category: end
  language: mixed
  send_time: 2026-03-12 20:10
  subject: 预警降级 update
  text: |
    暴雨预警已降为黄色 🌧️
    室外 area 已恢复正常，robot 可以照常出门送货了。
    但一楼 B 区阳台还有积水，保洁正在清理，清理完毕之前继续禁止进入 ❌
  relevant: true
  hard: [E1b-F1-BAL]
  soft: []
  window: [2026-03-12 20:10, open]
  before: [t11-p19]
  lifted: [outside]

- id: t11-p26
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-03-13 09:30
  subject: 2026 年度教职工体检安排
  text: |
    各位教职工：2026 年度体检将于 4 月 7 日至 4 月 18 日在校医院进行，请于 3 月 20 日前在 OA 系统预约。体检前一天晚上 10 点后请禁食。
    人力资源处
  relevant: false

- id: t11-p27
  map: paper
  category: foreign
  language: en
  send_time: 2026-03-10 13:00
  subject: SEM building - ground floor corridor closed
  text: |
    The ground-floor corridor of the School of Entrepreneurship and Management (SEM) building will be closed on Wednesday 11 March from 9:00 to 18:00 for ceiling repairs. Please use the north entrance of SEM. Other buildings are not affected.
  relevant: false

- id: t11-p28
  map: paper
  category: maintenance
  language: en
  send_time: 2026-03-11 13:30
  subject: Fire extinguisher inspection on Thursday
  text: |
    On Thursday 12 March a contractor will check all fire extinguishers in SIST building 1 (they hang in the staircases E1-ST-05 and E1-ST-06 and next to the lobby elevators). Nothing will be closed and no room needs to be entered. Please do not move the extinguishers.
  relevant: false

- id: t11-p29
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-03-13 10:00
  subject: 今晚D区一楼主走廊打蜡
  text: |
    通知：今晚 20:00-23:30 保洁公司对 D 区一楼主走廊（从大厅过去的那条）做打蜡保养，期间走廊禁止通行，地面未干请勿踩踏。
    只涉及这一条主走廊，D 区一楼的办公室、实验室以及二楼均照常使用。
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-03-13 20:00, 2026-03-13 23:30]

# ---------------------------------------------------------------- utm
- id: t11-u01
  map: utm
  category: closure
  language: en
  send_time: 2026-03-09 17:45
  subject: 1B-212 closed Tuesday afternoon - laser safety test
  text: |
    Dear all,
    Prof. Kneip's lab on the second floor (1B-212) will be closed on Tuesday, 10 March from 13:00 to 18:00 for a class 4 laser safety acceptance test. Nobody may enter during the test and the door will be locked; please hold any deliveries for the lab until Wednesday. His office downstairs (1B-112) is open as usual.
    Best, lab safety officer
  relevant: true
  hard: [E1b-F2-07]
  soft: []
  window: [2026-03-10 13:00, 2026-03-10 18:00]

- id: t11-u02
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-03-11 14:00
  subject: 大厅电梯夜间年检 / lobby elevators overnight
  text: |
    各位老师同学：
    大厅的三部电梯（E1-P1、E1-P2、E1-S1）将于今晚 22:00 至明天（3/12）早上 05:00 停用，进行 annual inspection。D 区的两部电梯（E2-P3/E2-P4）照常运行，夜间需要上下楼请走 D 区。
    Thanks for your understanding!
  relevant: true
  hard: [E1-P1, E1-P2, E1-S1]
  soft: []
  window: [2026-03-11 22:00, 2026-03-12 05:00]

- id: t11-u03
  map: utm
  category: end
  language: zh
  send_time: 2026-03-12 01:30
  subject: 大厅电梯年检进度
  text: |
    值班通报：E1-P1 和 E1-S1 两部已检验完毕，现已恢复运行；E1-P2 还在做载荷试验，仍按原计划停到早上 5 点。
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-03-12 01:30, 2026-03-12 05:00]
  before: [t11-u02]
  lifted: [E1-P1, E1-S1]

- id: t11-u04
  map: utm
  category: renovation
  language: zh
  send_time: 2026-03-09 16:00
  subject: 二楼大厅吊顶维修
  text: |
    因二楼大厅吊顶渗水，物业将于 3月10日（周二）08:00 起搭设脚手架维修，预计 3月12日（周四）17:00 完工。脚手架夜间不拆，期间二楼大厅禁止通行（含机器人）。
    去 B 区二楼请乘 E1-P2 电梯直接到 B 区走廊。
    物业服务中心
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2026-03-10 08:00, 2026-03-12 17:00]

- id: t11-u05
  map: utm
  category: end
  language: en
  send_time: 2026-03-12 15:10
  subject: 2F lobby reopened
  text: |
    Good news: the ceiling repair in the 2nd-floor lobby finished ahead of schedule. The scaffolding came down at 15:00 and the lobby is open again for everyone, robots included.
  relevant: true
  before: [t11-u04]
  lifted: [E1-F2-COR-01]

- id: t11-u06
  map: utm
  category: cleaning
  language: mixed
  send_time: 2026-03-12 16:30
  subject: 保洁通知 | Floor waxing C区一楼双号房间
  text: |
    保洁通知 / Cleaning notice
    3/13（周五）18:00-21:00 给 C 区一楼双号房间打蜡（1A-104 ~ 1A-108），waxing 期间请勿进入，门会贴封条。单号房间、C 区走廊照常。
    Please keep out until the floor is dry. 谢谢！
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  soft: []
  window: [2026-03-13 18:00, 2026-03-13 21:00]

- id: t11-u07
  map: utm
  category: network
  language: en
  send_time: 2026-03-11 17:00
  subject: Network maintenance - lecture hall 1C-101, Thursday morning
  text: |
    IT Services will upgrade the network switch that serves room 1C-101 and the small room next to it (E1a-F1-02) on Thursday 12 March, 07:00-08:30. Wi-Fi and wired network will be unavailable in these two rooms during the work. The lobby and the corridors are not affected.
  relevant: true
  hard: []
  soft: [E1a-F1-01, E1a-F1-02]
  window: [2026-03-12 07:00, 2026-03-12 08:30]

- id: t11-u08
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-03-09 12:00
  subject: Parking lot P2 closed Saturday
  text: |
    Parking lot P2 (next to the sports centre) will be closed on Saturday 14 March, 07:00-19:00, for line painting. Cars left there will be towed. Please use P1 or P4.
    Campus Services
  relevant: false

- id: t11-u09
  map: utm
  category: foreign
  language: mixed
  send_time: 2026-03-10 10:20
  subject: SPST 3号楼 fire drill
  text: |
    各位好，物质学院（SPST）3 号楼将于 3/11 15:00 进行 fire drill，届时 3 号楼全楼疏散，电梯停用约 30 分钟。其他楼宇不参与。
  relevant: false

- id: t11-u10
  map: utm
  category: security
  language: zh
  send_time: 2026-03-12 10:00
  subject: 1号楼消防疏散演练通知
  text: |
    定于 3月13日（周五）10:00-10:30 在信息学院 1 号楼进行消防疏散演练。
    演练期间：
    - 全楼所有电梯停止使用；
    - 楼内人员经楼梯疏散至楼外大草坪集合点，点名后返回。
    请各实验室提前做好准备。
    保卫处
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-03-13 10:00, 2026-03-13 10:30]

- id: t11-u11
  map: utm
  category: crowd
  language: zh
  send_time: 2026-03-11 18:00
  subject: 博士学位论文答辩 - 谢富晶
  text: |
    各位老师、同学：
    谢富晶（Fujing Xie）博士学位论文答辩定于 3月12日（周四）9:30-12:00 在一楼 1B-109 VIP 会议室举行。答辩闭门进行，期间会议室谢绝任何人员和机器人进入。
    答辩前后旁听的同学会在一楼大厅等候，人比较多，路过的同学请尽量从 B 区走廊绕行。
  relevant: true
  hard: [E1b-F1-12]
  soft: [E1-F1-COR-01]
  window: [2026-03-12 09:30, 2026-03-12 12:00]

- id: t11-u12
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-03-13 12:00
  subject: Library extended opening hours
  text: |
    During the mid-term period (16-29 March) the university library will stay open until 24:00 on weekdays. Self-study rooms on the 3rd floor of the library can be booked via the app.
  relevant: false

- id: t11-u13
  map: utm
  category: maintenance
  language: en
  send_time: 2026-03-10 11:20
  subject: Water leak in 1A-205 - room closed
  text: |
    A pipe in the ceiling of room 1A-205 (2nd floor, C sector) is leaking. The room is closed until the repair is done; there are buckets on the floor and the ceiling panels are open. The neighbouring rooms 1A-203 and 1A-207 are dry and can be used normally.
  relevant: true
  hard: [E1c-F2-03]
  soft: []
  window: [2026-03-10 11:20, open]

- id: t11-u14
  map: utm
  category: end
  language: zh
  send_time: 2026-03-13 11:00
  subject: 1A-205 漏水已修复
  text: |
    1A-205 吊顶水管已于今天上午更换完毕，天花板已复原，地面已清理，房间即日起恢复使用。
  relevant: true
  before: [t11-u13]
  lifted: [E1c-F2-03]

- id: t11-u15
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-03-10 14:30
  subject: 研究生国家奖学金申请提醒
  text: |
    2025-2026 学年研究生国家奖学金申请系统已开放，请符合条件的同学于 3月20日 17:00 前在研究生系统提交材料，逾期不予受理。
    研究生院
  relevant: false

- id: t11-u16
  map: utm
  category: service
  language: en
  send_time: 2026-03-10 16:00
  subject: Parcel pick-up moved to 1A-201 on Wednesday morning
  text: |
    Dear colleagues,
    the floor of the ground-floor lobby will be polished on Wednesday 11 March from 06:00 to 12:00. The lobby is closed for the whole time, also for delivery robots. During these hours the couriers will hand out parcels in room 1A-201 (2nd floor, C sector); please collect yours there. From 12:00 the front desk in the lobby is back.
    Building reception
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-03-11 06:00, 2026-03-11 12:00]

- id: t11-u17
  map: utm
  category: security
  language: mixed
  send_time: 2026-03-10 15:00
  subject: 门禁系统升级 access control upgrade
  text: |
    【保卫处】今晚 21:00-23:00 门禁系统升级，D 区二楼所有门禁将 locked，刷卡无效，D 区二楼整片区域（走廊和房间）都进不去，robot 也无法通行。
    D 区一楼及其他区域不受影响。
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-03-10 21:00, 2026-03-10 23:00]

- id: t11-u18
  map: utm
  category: weather
  language: en
  send_time: 2026-03-13 08:30
  subject: Strong wind this weekend - close your windows
  text: |
    The weather service expects gusts of up to force 8 on Saturday and Sunday. Please close the windows of your offices and labs before leaving on Friday and take loose items off the window sills. No changes to building access are planned.
  relevant: false

- id: t11-u19
  map: utm
  category: renovation
  language: mixed
  send_time: 2026-03-10 17:30
  subject: 1A-209 装修 from tomorrow morning
  text: |
    Hi all，from tomorrow morning 8 点起，二楼 C 区 1A-209 开始装修，工期两周，到 3月25日 18:00 结束。装修期间 1A-209 禁止入内。
    二楼其他房间和走廊 normal。
  relevant: true
  hard: [E1c-F2-05]
  soft: []
  window: [2026-03-11 08:00, 2026-03-25 18:00]

- id: t11-u20
  map: utm
  category: foreign
  language: zh
  send_time: 2026-03-12 13:00
  subject: 行政楼电梯停运
  text: |
    行政中心（行政楼）2 号电梯于 3月13日 全天停运更换钢丝绳，请前往行政楼办事的师生使用 1 号电梯或楼梯。
  relevant: false

# ---------------------------------------------------------------- demo
- id: t11-d01
  map: demo
  category: closure
  language: de
  send_time: 2026-03-09 08:40
  subject: Besprechungsraum 2A-203 am Dienstag gesperrt
  text: |
    Liebe Kolleg*innen,
    der Besprechungsraum 2A-203 im ersten Stock (A-Bereich) wird am Dienstag, 10.03., von 8:00 bis 20:00 Uhr neu gestrichen und ist in dieser Zeit gesperrt. Als Ausweichraum steht 2B-203 zur Verfügung, bitte dort buchen.
    Danke und viele Grüße
    Hausverwaltung
  relevant: true
  hard: [SBa-F2-03]
  soft: []
  window: [2026-03-10 08:00, 2026-03-10 20:00]

- id: t11-d02
  map: demo
  category: maintenance
  language: en
  send_time: 2026-03-10 16:10
  subject: Ground floor kitchen closed Thursday morning
  text: |
    Hi all, the sink and the coffee machine in the kitchen on the ground floor are being replaced on Thursday (12 March) between 09:00 and 13:00. The kitchen will be closed during that time - plumbers at work, water off. Please get your coffee from the canteen.
    Cheers, Facilities
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-03-12 09:00, 2026-03-12 13:00]

- id: t11-d03
  map: demo
  category: network
  language: en
  send_time: 2026-03-11 10:00
  subject: "[IT] Server migration tonight - B sector upstairs Wi-Fi"
  text: |
    Dear colleagues,
    tonight from 8 pm until 2 am we are migrating the servers in server room 2B-290. The access points of the B sector upstairs (floor 2) hang on that rack, so Wi-Fi in the whole upstairs B sector - offices, meeting room, lab and corridor - will be unreliable. A and C sectors are on a different switch and are not affected.
    IT Operations
  relevant: true
  hard: []
  soft: [SBb-F2]
  window: [2026-03-11 20:00, 2026-03-12 02:00]

- id: t11-d04
  map: demo
  category: vertical
  language: de
  send_time: 2026-03-09 10:15
  subject: Aufzug 1 ausser Betrieb
  text: |
    Hallo zusammen,
    Aufzug 1 (SB-E1) ist seit heute Morgen defekt und bleibt bis zur Reparatur ausser Betrieb. Aufzug 2 faehrt normal, bitte diesen benutzen.
    Haustechnik
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-03-09 10:15, open]

- id: t11-d05
  map: demo
  category: end
  language: de
  send_time: 2026-03-11 14:00
  subject: Aufzug 1 wieder in Betrieb
  text: |
    Kurze Info: Der Techniker hat heute Mittag die Steuerplatine von Aufzug 1 getauscht, der Aufzug faehrt seit 13:30 wieder zwischen EG und 1. OG. Danke fuer eure Geduld!
  relevant: true
  before: [t11-d04]
  lifted: [SB-E1-F1, SB-E1-F2]

- id: t11-d06
  map: demo
  category: cleaning
  language: en
  send_time: 2026-03-12 12:00
  subject: Deep cleaning - A sector ground floor, Saturday
  text: |
    On Saturday 14 March, 07:00-15:00, the cleaning contractor will deep-clean the entire A sector on the ground floor: offices 1A-101 to 1A-108, the washroom and the A corridor. Please keep out of this area while the machines are running. The A sector upstairs is not affected; use the elevators in B sector to get there.
  relevant: true
  hard: [SBa-F1]
  soft: []
  window: [2026-03-14 07:00, 2026-03-14 15:00]

- id: t11-d07
  map: demo
  category: crowd
  language: en
  send_time: 2026-03-11 09:30
  subject: Robotics lab open house Friday afternoon
  text: |
    The robotics lab (1C-102) opens its doors to visitors this Friday, 13 March, 14:00-16:30. We expect a full lab and long queues along the C sector corridor on the ground floor. If you can, please avoid the lab and the ground-floor C corridor during that time - or come and join us!
  relevant: true
  hard: []
  soft: [SBc-F1-02, SBc-F1-COR]
  window: [2026-03-13 14:00, 2026-03-13 16:30]

- id: t11-d08
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-03-09 09:00
  subject: Reisekostenabrechnung bis 31.03.
  text: |
    Liebe Alle, bitte reicht eure Reisekostenabrechnungen fuer Januar und Februar bis spaetestens 31. Maerz bei Frau Chen ein. Spaeter eingereichte Belege koennen leider nicht mehr erstattet werden.
    LG, Verwaltung
  relevant: false

- id: t11-d09
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-03-12 15:30
  subject: "HR: new remote-work policy"
  text: |
    Dear staff, the updated remote-work policy takes effect on 1 April. Each team may agree on up to two home-office days per week. The policy document and an FAQ are on the intranet.
    Human Resources
  relevant: false

- id: t11-d10
  map: demo
  category: security
  language: en
  send_time: 2026-03-10 07:50
  subject: Office 1B-101 sealed after break-in
  text: |
    Campus Security: last night someone broke into Dr. Daniel Okafor's ground-floor office, 1B-101. The police have sealed the room for evidence collection; it stays closed until further notice. Please do not enter or deliver anything there. His second office upstairs (2C-205) is not affected.
  relevant: true
  hard: [SBb-F1-01]
  soft: []
  window: [2026-03-10 07:50, open]

- id: t11-d11
  map: demo
  category: end
  language: en
  send_time: 2026-03-12 09:00
  subject: 1B-101 released
  text: |
    The police have finished their work and the seal on office 1B-101 has been removed. The room can be used again from now on. The lock has been replaced; new keys are at the reception.
  relevant: true
  before: [t11-d10]
  lifted: [SBb-F1-01]

- id: t11-d12
  map: demo
  category: renovation
  language: zh
  send_time: 2026-03-09 13:00
  subject: 二楼 C 区储藏室改造
  text: |
    各位：二楼 C 区的储藏室（2C-208）将于本周二（3/10）上午 8 点至周五（3/13）下午 6 点更换货架，期间封闭。要存放的物品请先放到一楼 1B-103 会议室门口的临时柜子里。C 区二楼其他房间正常使用。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-03-10 08:00, 2026-03-13 18:00]

- id: t11-d13
  map: demo
  category: network
  language: mixed
  send_time: 2026-03-12 09:45
  subject: Networking lab RF 测试
  text: |
    Hi 各位，今天下午 2 点到 5 点 networking lab（2C-202）做 RF 干扰测试：
    - 测试期间实验室内禁止进入（有屏蔽帐篷和线缆）
    - 二楼 C 区走廊 Wi-Fi 会断断续续，robot 最好别走那条走廊
    其他区域没影响。
  relevant: true
  hard: [SBc-F2-02]
  soft: [SBc-F2-COR]
  window: [2026-03-12 14:00, 2026-03-12 17:00]

- id: t11-d14
  map: demo
  category: vertical
  language: en
  send_time: 2026-03-10 11:00
  subject: Both elevators off on Sunday morning
  text: |
    Because of work on the main power distribution, both elevators will be switched off on Sunday, 15 March, from 06:00 to 10:00. During that time the two staircases are the only way between the floors.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-03-15 06:00, 2026-03-15 10:00]

- id: t11-d15
  map: demo
  category: time
  language: en
  send_time: 2026-03-12 14:20
  subject: "CHANGE: elevator shutdown moved to Sunday afternoon"
  text: |
    Correction to Tuesday's notice: the power company has moved the work, so both elevators will now be off on Sunday 15 March from 12:00 to 16:00 instead of in the morning. In the morning they run normally.
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-03-15 12:00, 2026-03-15 16:00]
  before: [t11-d14]

- id: t11-d16
  map: demo
  category: crowd
  language: de
  send_time: 2026-03-10 18:00
  subject: Besuchergruppe am Mittwochvormittag
  text: |
    Liebe Kolleginnen und Kollegen,
    morgen (Mittwoch, 11.03.) zwischen 10 und 12 Uhr führen wir eine Besuchergruppe aus München durch die Eingangshalle und den B-Flur im Erdgeschoss. Es wird dort etwas voller - wenn möglich, bitte diese Bereiche meiden. Gesperrt ist nichts.
    Danke! Lukas Brandt
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY, SBb-F1-COR]
  window: [2026-03-11 10:00, 2026-03-11 12:00]

- id: t11-d17
  map: demo
  category: weather
  language: en
  send_time: 2026-03-11 19:00
  subject: Heavy rain tomorrow - no outdoor runs
  text: |
    The forecast for tomorrow, Thursday 12 March, is heavy rain with local flooding from early morning until the evening. From 06:00 to 20:00 there will be no outdoor deliveries: robots and carts stay inside the building. Indoor areas are not affected.
  relevant: true
  hard: [outside]
  soft: []
  window: [2026-03-12 06:00, 2026-03-12 20:00]

- id: t11-d18
  map: demo
  category: foreign
  language: en
  send_time: 2026-03-13 10:00
  subject: Workshop building closed Friday afternoon
  text: |
    The mechanical workshop building (Building 7, behind the car park) is closed this afternoon from 13:00 for a safety audit. Orders will be processed again on Monday.
  relevant: false

- id: t11-d19
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-03-11 12:00
  subject: Python 入门培训报名
  text: |
    本周五 14:00-16:00 在一楼 1A-108 教室举办 Python 数据分析入门培训，名额 30 人，有兴趣的同事请在周四前回复报名。
  relevant: false

- id: t11-d20
  map: demo
  category: maintenance
  language: de
  send_time: 2026-03-12 16:00
  subject: Wartung Toiletten 1. OG - Montag früh
  text: |
    Hallo zusammen,
    am Montag, 16.03., werden von 7 bis 9 Uhr alle Toiletten im 1. OG gewartet. Das Wasser wird abgestellt und die Räume sind gesperrt. Die Toiletten im Erdgeschoss können normal benutzt werden.
    Viele Gruesse, Haustechnik
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2026-03-16 07:00, 2026-03-16 09:00]

- id: t11-d21
  map: demo
  category: end
  language: mixed
  send_time: 2026-03-14 11:05
  subject: A区一楼保洁进度 update
  text: |
    📢 保洁进度 update
    1A-101 到 1A-104 这四间已经打扫完了，可以正常进出 👍
    其他房间和 A 区走廊还在做，按原计划 15:00 结束。
  relevant: true
  hard: [SBa-F1-05, SBa-F1-06, SBa-F1-07, SBa-F1-08, SBa-F1-COR]
  soft: []
  window: [2026-03-14 11:05, 2026-03-14 15:00]
  before: [t11-d06]
  lifted: [SBa-F1-01, SBa-F1-02, SBa-F1-03, SBa-F1-04]

- id: t11-d22
  map: demo
  category: closure
  language: en
  send_time: 2026-03-10 10:30
  subject: A corridor upstairs blocked this afternoon
  text: |
    Heads-up: new furniture for Ivan Petrov's office (2A-207) is delivered today between 13:00 and 15:00. The movers will stack pallets in the A sector corridor upstairs, right outside his door, so that corridor is blocked for that time. The B and C corridors upstairs are clear.
  relevant: true
  hard: [SBa-F2-COR]
  soft: []
  window: [2026-03-10 13:00, 2026-03-10 15:00]

- id: t11-d23
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-03-13 11:30
  subject: "Mensa: Sonderaktion naechste Woche"
  text: |
    Die Mensa bietet ab Montag eine "Deutsche Woche" an: Bratwurst, Spätzle und Apfelstrudel. Die Oeffnungszeiten bleiben unveraendert (11-13:30 Uhr).
  relevant: false

- id: t11-d24
  map: demo
  category: negative
  language: en
  send_time: 2026-03-10 13:45
  subject: Fire alarm test Wednesday - nothing closes
  text: |
    The fire alarm system will be tested on Wednesday 11 March between 10:00 and 10:15. You will hear the siren several times. This is an acoustic test only: there is no evacuation, no area is closed and both elevators keep running.
  relevant: false

- id: t11-d25
  map: demo
  category: service
  language: zh
  send_time: 2026-03-09 15:20
  subject: 一楼大厅地面翻新 / 快递临时领取点
  text: |
    各位同事：
    一楼大厅（main hall，1B-100）将于 3月10日 07:00 至 3月11日 19:00 进行地面翻新，施工期间禁止通行。
    施工期间快递统一放在一楼 B 区 1B-103 会议室，请到那里领取。进出大楼请走 A 区或 C 区的侧门。
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2026-03-10 07:00, 2026-03-11 19:00]

- id: t11-d26
  map: demo
  category: closure
  language: de
  send_time: 2026-03-09 14:30
  subject: "KORREKTUR: gesperrt ist 1A-103, nicht 2A-203"
  text: |
    Korrektur zu heute Morgen: Gestrichen wird am Dienstag der Besprechungsraum 1A-103 im Erdgeschoss, nicht 2A-203. Der Raum 2A-203 kann ganz normal genutzt werden. Die Zeit bleibt 8-20 Uhr.
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-03-10 08:00, 2026-03-10 20:00]
  before: [t11-d01]
  lifted: [SBa-F2-03]

- id: t11-d27
  map: demo
  category: end
  language: mixed
  send_time: 2026-03-11 12:30
  subject: 大厅提前开放 lobby reopened
  text: |
    大厅地面翻新提前完工 🎉 今天 12:00 起 main hall 恢复通行。
    不过快递这周还是放在 1B-103，周五之后再搬回大厅前台。
  relevant: true
  before: [t11-d25]
  lifted: [SB-F1-LOBBY]

- id: t11-d28
  map: demo
  category: foreign
  language: de
  send_time: 2026-03-12 08:15
  subject: Wasserrohrbruch im Nachbargebaeude
  text: |
    Zur Info: Im Nachbargebaeude (Haus C, Mathematik) gab es heute Nacht einen Wasserrohrbruch im Erdgeschoss, dort ist der Flur bis auf Weiteres gesperrt. Unser Gebaeude ist nicht betroffen.
  relevant: false

# ---------------------------------------------------------------- cad
- id: t11-c01
  map: cad
  category: renovation
  language: zh
  send_time: 2026-03-09 09:30
  subject: 报告厅音响改造封闭通知
  text: |
    因音响及灯光系统改造，E1a-F1-01 报告厅（363 座）将于 3月10日（周二）7:00-22:00 全天封闭，原定在报告厅的课程已调整到 E2 微型教室，请相互转告。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-03-10 07:00, 2026-03-10 22:00]

- id: t11-c02
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-03-12 14:00
  subject: 周六 E2 微型教室地面清洗
  text: |
    保洁安排：3月14日（周六）9:00-17:00 对 E2-F1-13 至 E2-F1-17 的微型教室进行地面清洗、打蜡，期间这些教室禁止进入。E2-F1-15 是空调机房，不在本次范围内；其余微型教室照常开放。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室", "E2-F1-16 微型教室", "E2-F1-17 微型教室"]
  soft: []
  window: [2026-03-14 09:00, 2026-03-14 17:00]

- id: t11-c03
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-03-10 09:00
  subject: E2 电梯厅旁开水间热水器更换
  text: |
    今天 14:00-16:00 更换 E2 电梯厅旁边那间开水间的电热水器，施工期间该开水间封闭，请勿进入。B 区理论与计算研究室旁边的开水间正常供水，可以去那边打水。
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2026-03-10 14:00, 2026-03-10 16:00]

- id: t11-c04
  map: cad
  category: network
  language: mixed
  send_time: 2026-03-10 16:30
  subject: 理论与计算研究室 Wi-Fi AP 更换
  text: |
    Dear all，明天（3/11）10:00-11:30 更换 E1b-F1-07 和 E1b-F1-08 两间理论与计算研究室的 AP，期间 Wi-Fi 信号不稳定，wired 网口正常。其他房间不受影响。
  relevant: true
  hard: []
  soft: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  window: [2026-03-11 10:00, 2026-03-11 11:30]

- id: t11-c05
  map: cad
  category: vertical
  language: zh
  send_time: 2026-03-11 17:00
  subject: E2 客梯保养
  text: |
    明天（3月12日）上午 9:00-11:00 对 E2 电梯厅的客梯进行例行保养，保养期间客梯停用。E1 那边的无障碍电梯和货梯正常运行，请绕行使用。
  relevant: true
  hard: ["-22"]
  soft: []
  window: [2026-03-12 09:00, 2026-03-12 11:00]

- id: t11-c06
  map: cad
  category: end
  language: zh
  send_time: 2026-03-12 10:15
  subject: E2 客梯已恢复
  text: |
    E2 客梯保养已提前完成，10:10 起恢复使用。
  relevant: true
  before: [t11-c05]
  lifted: ["-22"]

- id: t11-c07
  map: cad
  category: renovation
  language: zh
  send_time: 2026-03-10 11:00
  subject: D区湿实验室通风柜安装
  text: |
    各课题组：3月11日（周三）8:00 至 3月13日（周五）18:00，在测试实验研究室（湿）E1d-F1-13 和 E1d-F1-14 安装通风柜，期间两间湿实验室禁止进入，请提前移走实验样品。干实验室（E1d-F1-03 至 06）不受影响。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-03-11 08:00, 2026-03-13 18:00]

- id: t11-c08
  map: cad
  category: end
  language: mixed
  send_time: 2026-03-12 15:40
  subject: 通风柜安装进度 update
  text: |
    Update：E1d-F1-14 的通风柜已经装好并通过验收，14 号湿实验室现在开放 ✅
    13 号还在接排风管，仍然封闭到周五 18:00。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-03-12 15:40, 2026-03-13 18:00]
  before: [t11-c07]
  lifted: ["测试实验研究室（湿） E1d-F1-14"]

- id: t11-c09
  map: cad
  category: closure
  language: zh
  send_time: 2026-03-09 11:00
  subject: 阳台暂停开放
  text: |
    经安全检查发现 B 区阳台栏杆松动，即日起阳台暂停开放，待栏杆加固完成后另行通知。请勿在阳台堆放物品。
  relevant: true
  hard: [阳台]
  soft: []
  window: [2026-03-09 11:00, open]

- id: t11-c10
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-03-10 08:30
  subject: 学院党政联席会议通知
  text: |
    定于 3月12日（周四）14:00 在会议室召开学院党政联席会议，请各位委员准时参加。会议材料已发至邮箱。
  relevant: false

- id: t11-c11
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-03-09 16:00
  subject: 英语角活动
  text: |
    本周三 19:00-20:30 在 E2-F1-09 微型教室举办英语角，主题 "Travel stories"，欢迎大家参加，现场有饮料。
  relevant: false

- id: t11-c12
  map: cad
  category: foreign
  language: zh
  send_time: 2026-03-11 09:00
  subject: 图书馆三楼自习区装修
  text: |
    图书馆三楼东侧自习区 3月16日-3月27日 进行装修改造，期间暂停开放，请同学们前往二楼自习区。
  relevant: false

- id: t11-c13
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-03-11 15:00
  subject: D区卫生间深度保洁
  text: |
    明天（3/12）晚上 19:00-21:00 对 D 区办公室旁边的男卫生间、女卫生间进行深度保洁和消毒，期间暂停使用。C 区教学实验室旁边那组卫生间照常开放。
  relevant: true
  hard: [女卫生间, 男卫生间]
  soft: []
  window: [2026-03-12 19:00, 2026-03-12 21:00]

- id: t11-c14
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-03-13 10:30
  subject: 今晚报告厅讲座散场提醒
  text: |
    今晚 19:00 报告厅有一场满座（363 人）的 public lecture，预计 21:00 左右散场。
    20:45-21:15 报告厅外面的 E1 大厅和无障碍电梯、货梯那边的电梯厅会很拥挤，请 robot 和推车尽量避开这段时间经过。
  relevant: true
  hard: []
  soft: ["-23"]
  window: [2026-03-13 20:45, 2026-03-13 21:15]

- id: t11-c15
  map: cad
  category: network
  language: zh
  send_time: 2026-03-10 10:00
  subject: 通道 M1528 无线信号故障
  text: |
    通道 M1528 上方的 AP 故障，目前该通道内 Wi-Fi 基本没有信号，备件到货前无法修复。在修好之前，依赖无线网络的设备（包括送货机器人）请尽量不要走这条通道。
  relevant: true
  hard: []
  soft: ["通道 M1528"]
  window: [2026-03-10 10:00, open]

- id: t11-c16
  map: cad
  category: end
  language: mixed
  send_time: 2026-03-12 11:20
  subject: M1528 AP 已更换
  text: |
    AP 备件今天到了，M1528 通道的 AP 已更换，Wi-Fi signal 恢复正常 👌 机器人可以照常走了。
  relevant: true
  before: [t11-c15]
  lifted: ["通道 M1528"]

- id: t11-c17
  map: cad
  category: security
  language: zh
  send_time: 2026-03-11 08:10
  subject: E1d-F1-10 办公室暂时封存
  text: |
    保卫处通知：E1d-F1-10 办公室昨夜门锁被撬，现场需保留取证，至 3月13日（周五）12:00 前封存，任何人员不得进入，快递和机器人配送请暂停。隔壁 E1d-F1-09、E1d-F1-11 办公室正常使用。
  relevant: true
  hard: ["E1d-F1-10 办公室"]
  soft: []
  window: [2026-03-11 08:10, 2026-03-13 12:00]

- id: t11-c18
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-03-09 08:20
  subject: 饮水机水质检测
  text: |
    本周二（3/10）上午对开水间（两处：E2 电梯厅旁、B 区理论与计算研究室旁）的饮水机进行水质抽检，检测结果出来之前请暂勿直接饮用，建议自带饮用水。开水间可正常进出。
  relevant: false

- id: t11-c19
  map: cad
  category: closure
  language: zh
  send_time: 2026-03-09 12:40
  subject: E1c-F1-05 教学实验室设备搬运
  text: |
    今天下午 E1c-F1-05 教学实验室搬运新到的实验台，门口和室内堆满箱子，请勿进入，预计下午 3 点前搬完。
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-03-09 12:40, 2026-03-09 15:00]

- id: t11-c20
  map: cad
  category: time
  language: zh
  send_time: 2026-03-09 14:50
  subject: 【更正】搬运时间延长
  text: |
    更正：E1c-F1-05 实验台搬运因排队等货梯延误，完成时间推迟到今天 17:30，在此之前请继续不要进入。
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-03-09 12:40, 2026-03-09 17:30]
  before: [t11-c19]

- id: t11-c21
  map: cad
  category: renovation
  language: zh
  send_time: 2026-03-13 16:00
  subject: 淋浴间防水维修
  text: |
    淋浴间地面渗水，物业将于下周一（3/16）8:00 起重做防水层，工期约两周，计划 3月27日 18:00 完工，期间淋浴间关闭。旁边的残卫和清洁间不受影响。
  relevant: true
  hard: [淋浴]
  soft: []
  window: [2026-03-16 08:00, 2026-03-27 18:00]

- id: t11-c22
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-03-09 09:00
  subject: 三八节慰问品领取
  text: |
    工会三八节慰问品已到，请女教职工于今天 14:00-16:00 到会议室领取，凭工卡登记。
  relevant: false

- id: t11-c23
  map: cad
  category: end
  language: zh
  send_time: 2026-03-13 09:00
  subject: 阳台恢复开放
  text: |
    阳台栏杆已于 3月12日 加固完毕并通过验收，自今天（3月13日）起恢复开放。
  relevant: true
  before: [t11-c09]
  lifted: [阳台]

- id: t11-c24
  map: cad
  category: closure
  language: mixed
  send_time: 2026-03-11 16:00
  subject: 周四 lab exam 提醒
  text: |
    周四（3/12）13:00-16:00 E1c-F1-01 和 E1c-F1-06 两间教学实验室进行 lab exam：
    ❗ 考试期间两间实验室严禁进入（包括 robot 送货）
    🤫 外面那条走道（走道 教学实验室）请保持安静，能绕就尽量绕开
    其他教学实验室正常上课。
  relevant: true
  hard: ["E1c-F1-01 教学实验室", "E1c-F1-06 教学实验室"]
  soft: ["走道 教学实验室"]
  window: [2026-03-12 13:00, 2026-03-12 16:00]

- id: t11-c25
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-03-12 09:00
  subject: eduroam certificate update
  text: |
    IT notice: the eduroam server certificate will be renewed on 18 March. If your laptop or phone asks you to trust a new certificate for radius.shanghaitech.edu.cn, please accept it. No network outage is expected.
  relevant: false

- id: t11-c26
  map: cad
  category: negative
  language: zh
  send_time: 2026-03-12 11:00
  subject: 干实验室通风检测说明
  text: |
    说明：本周五的通风系统检测只在屋顶风机处进行，D 区干实验室（E1d-F1-03 至 E1d-F1-06）和走廊均正常使用，无需清场。
  relevant: false

- id: t11-c27
  map: cad
  category: foreign
  language: mixed
  send_time: 2026-03-10 13:30
  subject: SLST cleanroom 停用
  text: |
    生命学院 SLST 大楼 3F 的 cleanroom 3/11-3/13 停用维护，需要用 cleanroom 的同学请改约下周。
  relevant: false
