# Blind test8 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t8-p01
  map: paper
  category: closure
  language: zh
  send_time: 2025-12-08 09:12
  subject: 【通知】1D-105 大型设备搬入
  text: |
    各位老师、同学：
    因 Mars Lab（1D-105）本周二（12月9日）有大型设备搬入，当天 9:00–17:00 该房间禁止进入，
    搬运期间门口会有工人和叉车。送到 Mars Lab 的快递当天请放在隔壁 1D-104 门口，由实验室同学统一领取。
    一楼 D 区主走廊正常通行。
    谢谢配合！  —— 学院实验室管理办公室
  relevant: true
  hard: [E1d-F1-13]
  window: [2025-12-09 09:00, 2025-12-09 17:00]
- id: t8-p02
  map: paper
  category: renovation
  language: en
  send_time: 2025-12-08 10:30
  subject: Renovation of B-sector offices, 2nd floor
  text: |
    Dear colleagues,
    From Wednesday 10 December until Friday 19 December the even-numbered rooms 1B-202 to 1B-206
    on the second floor will be renovated (new flooring and lighting). The rooms are closed to all
    staff and equipment during this period. The B-sector corridor on the second floor stays open,
    and the classrooms on the odd-numbered side (1B-203, 1B-205) are not affected.
    Best regards,
    Facility Management
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03, E1b-F2-04]
  window: [2025-12-10 08:00, 2025-12-19 18:00]
- id: t8-p03
  map: paper
  category: cleaning
  language: mixed
  send_time: 2025-12-11 16:05
  subject: 周末地面打蜡 Floor waxing this weekend
  text: |
    物业通知 / Property notice:
    本周六晚 20:00 至周日早 6:00（Dec 13 20:00 – Dec 14 06:00），C 区一楼主走廊 (C sector main corridor, 1F)
    进行地面打蜡，地面湿滑，期间禁止通行 no entry。请提前安排。
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-12-13 20:00, 2025-12-14 06:00]
- id: t8-p04
  map: paper
  category: crowd
  language: en
  send_time: 2025-12-09 08:40
  subject: Poster session in the ground-floor lobby on Thursday
  text: |
    Hi all,
    the SIST graduate poster session takes place in the first-floor lobby this Thursday (11 Dec),
    13:00 to 16:00. About 40 posters and a lot of visitors are expected. Nothing is closed, but
    if you are moving carts or equipment please use other routes where possible.
    Cheers, GSA events team
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-12-11 13:00, 2025-12-11 16:00]
- id: t8-p05
  map: paper
  category: vertical
  language: zh
  send_time: 2025-12-08 14:00
  subject: E2 电梯年检
  text: |
    接上级通知，12月10日（周三）全天对 E2 的两部电梯（E2-P3、E2-P4）进行年度检验，检验期间停止运行。
    E1 的电梯（E1-P1、E1-P2、E1-S1）不受影响，请需要上下楼的人员和物流车改乘 E1 电梯。
    后勤保障处
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-12-10 00:00, 2025-12-10 23:59]
- id: t8-p06
  map: paper
  category: end
  language: zh
  send_time: 2025-12-10 18:10
  subject: E2 电梯年检进展
  text: |
    补充通知：E2-P3 已通过检验，现已恢复运行。
    E2-P4 需要更换一个门机部件，预计 12月12日（周五）中午 12 点前继续停用，请继续使用 E1 电梯或 E2-P3。
  relevant: true
  before: [t8-p05]
  lifted: [E2-P3]
  hard: [E2-P4]
  window: [2025-12-10 18:10, 2025-12-12 12:00]
- id: t8-p07
  map: paper
  category: network
  language: en
  send_time: 2025-12-08 17:20
  subject: '[IT] Wi-Fi access point replacement - D sector, 2nd floor corridors'
  text: |
    Dear users,
    IT Services will replace the wireless access points in the D-sector corridors on the second floor
    (the main corridor and the two small side corridors COR-02 and COR-03) on Tuesday 9 December
    from 10:00 to 15:00. Wi-Fi coverage in these corridors may drop for several minutes at a time.
    Offices are covered by their own APs and are not affected.
    IT Services Helpdesk
  relevant: true
  soft: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
  window: [2025-12-09 10:00, 2025-12-09 15:00]
- id: t8-p08
  map: paper
  category: closure
  language: de
  send_time: 2025-12-08 11:47
  subject: Vorführung im Mars Lab (2. OG) am Mittwoch
  text: |
    Liebe Kolleginnen und Kollegen,
    unsere Besuchergruppe vom KIT bekommt am Mittwoch, den 10.12., von 14:00 bis 16:00 Uhr eine
    Roboter-Vorführung im Mars Lab im oberen Stockwerk (Raum 1D-205). Waehrend der Vorfuehrung ist
    der Raum gesperrt, bitte nicht betreten und keine Lieferungen dorthin schicken.
    Das Mars Lab im Erdgeschoss (1D-105) ist davon nicht betroffen.
    Viele Gruesse, Jörg Mueller
  relevant: true
  hard: [E1d-F2-13]
  window: [2025-12-10 14:00, 2025-12-10 16:00]
- id: t8-p09
  map: paper
  category: irrelevant
  language: de
  send_time: 2025-12-09 09:05
  subject: Einladung zum Vortrag "Semantische Karten für mobile Roboter"
  text: |
    Hallo zusammen,
    im Rahmen unseres Besuchs haelt Prof. Dr. Katrin Böhm am Donnerstag, 11.12., um 10 Uhr einen
    Vortrag im Besprechungsraum 1D-201. Alle Interessierten sind herzlich eingeladen, Kaffee gibt es danach.
  relevant: false
- id: t8-p10
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-12-08 07:30
  subject: 第二食堂本周特色菜单
  text: |
    本周二食堂推出冬季特色：周一 羊肉汤，周二 麻辣香锅，周三 腊味煲仔饭，周四 酸菜鱼，周五 饺子宴。
    欢迎师生品尝！
  relevant: false
- id: t8-p11
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-12-08 08:00
  subject: Reminder - your campus account password expires soon
  text: |
    Your ShanghaiTech account password will expire in 7 days. Please reset it at the self-service
    portal before 15 December. Do not reply to this email.
  relevant: false
- id: t8-p12
  map: paper
  category: security
  language: zh
  send_time: 2025-12-10 15:30
  subject: 外宾接待安保通知
  text: |
    明天（12月11日）上午 9:00 至 12:00，1B-109 VIP 会议室有外宾来访座谈。
    届时会议室门口设安保岗位，无关人员及设备一律不得进入该会议室。
    一楼 B 区主走廊照常通行，不设管制。
    保卫处
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-12-11 09:00, 2025-12-11 12:00]
- id: t8-p13
  map: paper
  category: weather
  language: en
  send_time: 2025-12-10 19:00
  subject: Strong wind warning for Thursday
  text: |
    The Pudong weather bureau has issued a strong wind warning from Thursday 00:00 until Friday noon.
    Both B-sector balconies (1st and 2nd floor) are closed for the duration, doors will be locked.
    Please also avoid unnecessary trips across the outdoor areas around the building.
    Campus Safety Office
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  soft: [outside]
  window: [2025-12-11 00:00, 2025-12-12 12:00]
- id: t8-p14
  map: paper
  category: security
  language: mixed
  send_time: 2025-12-09 11:00
  subject: 消防演练 Fire drill - Fri 12 Dec
  text: |
    各位好 Dear all,
    学院将于 12月12日（周五）15:00–15:30 进行消防疏散演练 fire evacuation drill。
    演练期间所有电梯停止运行 (all elevators will be stopped)，人员从楼梯疏散。
    疏散人流主要经过一楼 B 区主走廊，期间请尽量不要在该走廊推车或运送物品。
    集合点：楼外南侧空地 (assembly point outside, south side)。
  relevant: true
  hard: [elevators]
  soft: [E1b-F1-COR-01]
  window: [2025-12-12 15:00, 2025-12-12 15:30]
- id: t8-p15
  map: paper
  category: closure
  language: zh
  send_time: 2025-12-08 16:40
  subject: 【更正】设备搬入时间和房间
  text: |
    更正上午的通知：设备搬入改为 12月10日（周三）9:00–17:00，搬入的房间是 1D-107，不是 1D-105。
    1D-105（Mars Lab）周二周三都正常开放。快递仍请放在 1D-104 门口。
    给大家带来不便，抱歉！
  relevant: true
  before: [t8-p01]
  lifted: [E1d-F1-13]
  hard: [E1d-F1-14]
  window: [2025-12-10 09:00, 2025-12-10 17:00]
- id: t8-p16
  map: paper
  category: service
  language: mixed
  send_time: 2025-12-12 10:00
  subject: 年终资产盘点 Year-end asset inventory
  text: |
    年终固定资产盘点安排：
    - 下周一至周三（12月15日–17日）每天 9:00–18:00，请把需盘点的开发板、传感器等送到 1A-106 robotics training lab 登记；
    - 盘点期间隔壁 1A-108 作为临时库房，锁门，禁止进入。
    资产管理科 Asset Office
  relevant: true
  hard: [E1c-F1-09]
  window: [2025-12-15 09:00, 2025-12-17 18:00]
- id: t8-p17
  map: paper
  category: maintenance
  language: en
  send_time: 2025-12-09 13:15
  subject: Restrooms D sector 2F out of order
  text: |
    Due to a burst pipe, the men's and women's restrooms in the D sector on the second floor
    (E1d-F2-MR / E1d-F2-WR) are closed from now until the repair is done. Water on the floor,
    please keep out. Use the restrooms in the C or B sector meanwhile.
  relevant: true
  hard: [E1d-F2-MR, E1d-F2-WR]
  window: [2025-12-09 13:15, open]
- id: t8-p18
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-12-09 08:20
  subject: Parking lot P2 re-striping on Saturday
  text: |
    Parking lot P2 (behind the gym) will be re-striped on Saturday 13 Dec. Please move your car
    to P3 by Friday evening. Cars left in P2 may be towed.
  relevant: false
- id: t8-p19
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-12-10 09:00
  subject: 关于开展 2025 年度考核工作的通知
  text: |
    各部门：根据学校安排，2025 年度考核工作即日启动，请各位教职工于 12月19日前在人事系统提交述职报告。
    人力资源处
  relevant: false
- id: t8-p20
  map: paper
  category: time
  language: zh
  send_time: 2025-12-09 08:30
  subject: D区一楼走廊天花板渗水
  text: |
    紧急通知：D 区一楼 1D-103 套间外面那段小走廊（E1d-F1-COR-03）天花板渗水，已拉警戒线，
    即日起封闭，恢复时间另行通知。D 区主走廊不受影响，请绕行主走廊。
  relevant: true
  hard: [E1d-F1-COR-03]
  window: [2025-12-09 08:30, open]
- id: t8-p21
  map: paper
  category: foreign
  language: en
  send_time: 2025-12-10 11:00
  subject: Library closed for inventory
  text: |
    The university library (building L1) will be closed on 15-16 December for the annual stock-taking.
    Book returns can be dropped at the self-service box at the library entrance.
  relevant: false
- id: t8-p22
  map: paper
  category: end
  language: en
  send_time: 2025-12-12 14:00
  subject: 'Re: D sector 1F ceiling leak - corridor reopened'
  text: |
    Update: the leak above the small corridor outside the 1D-103 suite has been fixed and the
    ceiling panels replaced. The corridor (E1d-F1-COR-03) is open again as of now.
    Thanks for your patience.
  relevant: true
  before: [t8-p20]
  lifted: [E1d-F1-COR-03]
- id: t8-p23
  map: paper
  category: vertical
  language: en
  send_time: 2025-12-08 09:00
  subject: Facility Management Newsletter - week 50
  text: |
    FACILITY MANAGEMENT NEWSLETTER, WEEK 50

    1) Recycling (from Mon 15 Dec): new sorting bins will be placed on every floor. Please separate
       paper, plastic and residual waste.
    2) Elevator overhaul (Thu 11 Dec, 13:00-17:00): elevator E1-P1 next to the C-sector lobby will be
       out of service. E1-P2 and E1-S1 remain in operation.
    3) Heating check (Fri 12 Dec, morning): technicians will check the radiators in the offices;
       each visit takes about 10 minutes, no need to leave your office.

    Have a good week!
  relevant: true
  hard: [E1-P1]
  window: [2025-12-11 13:00, 2025-12-11 17:00]
- id: t8-p24
  map: paper
  category: crowd
  language: zh
  send_time: 2025-12-10 12:00
  subject: 社团招新摆摊（B区二楼）
  text: |
    同学们好！机器人协会周四、周五（12月11–12日）中午 11:30–13:30 在 B 区二楼主走廊摆摊招新，
    走廊里人会比较多，路过的同学和送货的小车请尽量绕行，感谢理解～
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-12-11 11:30, 2025-12-12 13:30]
- id: t8-p25
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-12-11 10:00
  subject: 'Guest lecture: Learning-based SLAM, 1B-103'
  text: |
    Guest lecture by Dr. Wang Hao (ETH Zurich) on learning-based SLAM, Monday 15 Dec 14:00,
    classroom 1B-103. Open to all students; no registration needed.
  relevant: false
- id: t8-p26
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-12-08 15:00
  subject: 实验室安全培训 Lab safety training
  text: |
    新入学研究生实验室安全培训 lab safety training 定于 12月12日 14:00 在 1D-101 会议室举行，
    请各课题组通知新生准时参加并签到。
  relevant: false
# ---------------------------------------------------------------- utm
- id: t8-u01
  map: utm
  category: renovation
  language: zh
  send_time: 2025-12-08 10:00
  subject: 二楼阳台栏杆加固
  text: |
    通知：12月9日（周二）至 12月12日（周五）对二楼的阳台进行栏杆加固施工，施工期间阳台封闭，禁止进入。
    一楼阳台不施工，可正常使用。
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-12-09 08:00, 2025-12-12 18:00]
- id: t8-u02
  map: utm
  category: network
  language: en
  send_time: 2025-12-09 16:00
  subject: IoT Wi-Fi outage C sector ground floor (night)
  text: |
    Hello,
    the IoT network (SSID ShanghaiTech-IoT) will be unavailable in the whole C sector on the
    first floor from Wednesday 10 Dec 22:00 to Thursday 11 Dec 02:00 while the switch is replaced.
    Connected devices (robots, sensors) may lose their link there. Second floor not affected.
    -- Network Operations
  relevant: true
  soft: [E1c-F1]
  window: [2025-12-10 22:00, 2025-12-11 02:00]
- id: t8-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2025-12-11 17:00
  subject: 周六停电 Power cut Saturday - all elevators stopped
  text: |
    因配电房检修，12月13日（周六）8:00–12:00 大楼停电，所有电梯 all elevators 停止运行。
    请勿在此期间安排需要上下楼的运送。
  relevant: true
  hard: [elevators]
  window: [2025-12-13 08:00, 2025-12-13 12:00]
- id: t8-u04
  map: utm
  category: end
  language: mixed
  send_time: 2025-12-13 10:30
  subject: 'Re: 周六停电 - 电梯已恢复'
  text: |
    检修提前完成，10:30 起已恢复供电，所有电梯恢复正常运行。Elevators are back, thanks!
  relevant: true
  before: [t8-u03]
  lifted: [E1-P1, E1-P2, E1-S1, E2-P3, E2-P4]
- id: t8-u05
  map: utm
  category: crowd
  language: en
  send_time: 2025-12-10 09:30
  subject: Robot competition Saturday - corridor closed
  text: |
    The RoboMaster campus qualifier takes place in the robotics training lab (1A-106) on Saturday
    13 Dec, 09:00-12:00. Only registered teams may enter the lab. The C-sector main corridor on the
    first floor will be fenced off for the spectators' queue; do not pass the barriers.
    Please use the side corridor E1c-F1-COR-02 to reach the rest of the C sector instead.
  relevant: true
  hard: [E1c-F1-08, E1c-F1-COR-01]
  window: [2025-12-13 09:00, 2025-12-13 12:00]
- id: t8-u06
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-12-09 17:45
  subject: 卫生间及淋浴间深度清洁
  text: |
    保洁通知：明天（12月10日）14:00–16:00 对 B 区一楼的男女卫生间（E1b-F1-MR、E1b-F1-WR）和淋浴间进行深度清洁消毒，
    期间暂停使用。二楼卫生间正常。
  relevant: true
  hard: [E1b-F1-MR, E1b-F1-WR, E1b-F1-SHOWER]
  window: [2025-12-10 14:00, 2025-12-10 16:00]
- id: t8-u07
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-12-08 12:00
  subject: 'Seminar: Certifiable localization (Tue 16:00, 1D-201)'
  text: |
    Speaker: Prof. Laurent Kneip. Title: Certifiable globally optimal localization.
    Tuesday 9 December, 16:00-17:00, meeting room 1D-201. Snacks provided.
  relevant: false
- id: t8-u08
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-12-09 10:00
  subject: 图书馆寒假借阅安排
  text: |
    寒假期间图书馆可延长借阅至 3 月 1 日，请需要借书的同学于 1 月 10 日前办理。
  relevant: false
- id: t8-u09
  map: utm
  category: closure
  language: zh
  send_time: 2025-12-10 08:15
  subject: 1D-103.C 激光标定
  text: |
    今天（周三）10:00–18:00 一楼 1D-103 实验室套间里的 1D-103.C 在做激光雷达标定，有 class 3R 激光，
    请勿进入 .C 房间。套间里其他房间（包括 1D-103.A Schwertfeger 老师办公室）照常使用。
  relevant: true
  hard: [E1d-F1-10]
  window: [2025-12-10 10:00, 2025-12-10 18:00]
- id: t8-u10
  map: utm
  category: security
  language: en
  send_time: 2025-12-10 16:20
  subject: Card readers offline - 1B-110 and 1B-112 locked tomorrow
  text: |
    Dear Prof. Kneip, dear Dr. Zhang,
    the access control upgrade will take the card readers of 1B-110 and 1B-112 (ground floor) offline
    tomorrow, Thursday 11 Dec, 08:00-20:00. Both doors will stay locked; nobody (including delivery
    robots) can get in. The offices upstairs are not affected.
    Security Office
  relevant: true
  hard: [E1b-F1-06, E1b-F1-07]
  window: [2025-12-11 08:00, 2025-12-11 20:00]
- id: t8-u11
  map: utm
  category: negative
  language: zh
  send_time: 2025-12-11 09:10
  subject: 澄清：电梯正常运行
  text: |
    近日群里有传言说 E1 电梯本周停运，特此澄清：本周所有电梯均正常运行，没有任何检修安排。
    周六停电的安排以另行通知为准。
  relevant: false
- id: t8-u12
  map: utm
  category: time
  language: en
  send_time: 2025-12-08 18:00
  subject: Evening painting works B sector 1F
  text: |
    Painting of the small side corridor of the B sector, ground floor (E1b-F1-COR-03),
    from Tuesday 9 to Thursday 11 December, every evening 19:00-23:00. The corridor is closed
    while painters are working. Daytime use is normal.
  relevant: true
  hard: [E1b-F1-COR-03]
  window: [2025-12-09 19:00, 2025-12-11 23:00]
- id: t8-u13
  map: utm
  category: weather
  language: zh
  send_time: 2025-12-12 06:10
  subject: 暴雨预警
  text: |
    气象台发布暴雨黄色预警，今天 6 点至 20 点楼外道路和广场严重积水。
    机器人、推车等一律不得外出，楼内不受影响。
  relevant: true
  hard: [outside]
  window: [2025-12-12 06:00, 2025-12-12 20:00]
- id: t8-u14
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-12-09 14:00
  subject: 2025-2026 学年奖学金申请 Scholarship application
  text: |
    研究生院通知：2025-2026 学年奖学金 scholarship 申请已开放，截止 12月20日，请登录 e-campus 提交材料。
  relevant: false
- id: t8-u15
  map: utm
  category: maintenance
  language: zh
  send_time: 2025-12-11 10:42
  subject: 群消息转发
  text: |
    ⚠️⚠️ 二楼 1A-205 空调漏水了
    地上一滩水 💦
    大家尽量绕一下 🙏 修好再通知
  relevant: true
  soft: [E1c-F2-03]
  window: [2025-12-11 10:42, open]
- id: t8-u16
  map: utm
  category: end
  language: zh
  send_time: 2025-12-12 09:05
  subject: 群消息转发
  text: |
    1A-205 空调修好了 ✅ 地也拖干了，可以正常走了 👍
  relevant: true
  before: [t8-u15]
  lifted: [E1c-F2-03]
- id: t8-u17
  map: utm
  category: service
  language: en
  send_time: 2025-12-12 11:00
  subject: Mars Lab 2F floor replacement - parcels at lobby reception
  text: |
    The floor of the Mars Lab on the second floor (1D-205) will be replaced from Monday 15 Dec to
    Wednesday 17 Dec; the room is closed. Parcels for the lab will be held at the reception desk in the
    first-floor lobby - please collect them there.
  relevant: true
  hard: [E1d-F2-13]
  window: [2025-12-15 08:00, 2025-12-17 18:00]
- id: t8-u18
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-12-10 13:00
  subject: Xmas party Friday!
  text: |
    Hi everyone! Our lab Christmas party is on Friday 19 Dec from 18:00 in meeting room 1D-201.
    Bring a small gift (< 50 RMB) for the gift exchange :)
  relevant: false
- id: t8-u19
  map: utm
  category: crowd
  language: zh
  send_time: 2025-12-11 15:00
  subject: 校园开放日参观
  text: |
    本周六（12月13日）9:00–16:00 校园开放日，参观团会在二楼大厅集合和讲解，人流较大。
    请各位尽量避开二楼大厅，非必要不要在此期间穿行。
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2025-12-13 09:00, 2025-12-13 16:00]
- id: t8-u20
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-12-12 12:00
  subject: 自动售货机上新
  text: |
    一楼大厅自动售货机已补货，新增热饮和关东煮，支持微信支付宝付款。
  relevant: false
# ---------------------------------------------------------------- demo
- id: t8-d01
  map: demo
  category: closure
  language: de
  send_time: 2025-12-08 09:30
  subject: Küche 1C-108 gesperrt
  text: |
    Liebe Alle,
    die Küche im C-Sektor (1C-108) ist wegen einer Reparatur der Spülmaschine ab sofort bis
    Freitag, 12.12., 16:00 Uhr gesperrt. Bitte nutzt solange die Kaffeeecke im Foyer.
    Danke! Euer Hausdienst
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-12-08 09:30, 2025-12-12 16:00]
- id: t8-d02
  map: demo
  category: vertical
  language: de
  send_time: 2025-12-08 13:00
  subject: Wartung Aufzug 1
  text: |
    Am Dienstag, 9.12., wird Aufzug 1 von 8 bis 12 Uhr gewartet und steht auf keiner Etage zur Verfügung.
    Aufzug 2 fährt wie gewohnt.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-12-09 08:00, 2025-12-09 12:00]
- id: t8-d03
  map: demo
  category: vertical
  language: en
  send_time: 2025-12-11 07:05
  subject: URGENT - both elevators out of service
  text: |
    Both elevators are out of service since this morning after a power surge.
    They will stay off until further notice. Please use the stairwells; deliveries between floors
    are suspended.
  relevant: true
  hard: [elevators]
  window: [2025-12-11 07:00, open]
- id: t8-d04
  map: demo
  category: end
  language: en
  send_time: 2025-12-12 09:00
  subject: 'Update: Elevator 2 back in service'
  text: |
    Good news: Elevator 2 has been repaired and is running again as of 09:00.
    Elevator 1 still needs a spare part and remains out of service until further notice.
  relevant: true
  before: [t8-d03]
  lifted: [SB-E2-F1, SB-E2-F2]
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-12-12 09:00, open]
- id: t8-d05
  map: demo
  category: renovation
  language: en
  send_time: 2025-12-08 11:00
  subject: Renovation C sector, 2nd floor
  text: |
    Dear all,
    the C sector on the second floor will be renovated from Monday 15 to Friday 19 December
    (08:00-18:00). The whole C sector upstairs is closed during that time. The C sector on the
    ground floor is NOT affected.
    Facility Management
  relevant: true
  hard: [SBc-F2]
  window: [2025-12-15 08:00, 2025-12-19 18:00]
- id: t8-d06
  map: demo
  category: renovation
  language: en
  send_time: 2025-12-09 10:15
  subject: 'CORRECTION: Renovation C sector, 2nd floor'
  text: |
    Correction to yesterday's message: the renovation starts already on Wednesday 10 December
    (still ending Friday 19 December, 18:00), and it only affects the two labs upstairs, 2C-202
    (networking lab) and 2C-206 (HRI lab). The corridor and the offices in the C sector stay open.
    Sorry for the confusion.
  relevant: true
  before: [t8-d05]
  hard: [SBc-F2-02, SBc-F2-06]
  window: [2025-12-10 08:00, 2025-12-19 18:00]
- id: t8-d07
  map: demo
  category: network
  language: de
  send_time: 2025-12-09 15:40
  subject: WLAN-Umstellung B-Sektor Obergeschoss
  text: |
    Hallo zusammen,
    am Mittwoch, 10.12., zwischen 18 und 20 Uhr stellen wir das WLAN im B-Sektor im Obergeschoss
    auf neue Controller um. In diesem Bereich kann es zu kurzen Verbindungsabbrüchen kommen.
    Das Erdgeschoss ist nicht betroffen.
    Gruß, IT-Team
  relevant: true
  soft: [SBb-F2]
  window: [2025-12-10 18:00, 2025-12-10 20:00]
- id: t8-d08
  map: demo
  category: crowd
  language: en
  send_time: 2025-12-10 12:30
  subject: Open day in the main hall on Saturday
  text: |
    This Saturday (13 Dec) from 10:00 to 15:00 we host the open day in the main hall (1B-100).
    Expect lots of visitors and families. Nothing is closed, but please avoid the main hall if you can.
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2025-12-13 10:00, 2025-12-13 15:00]
- id: t8-d09
  map: demo
  category: security
  language: en
  send_time: 2025-12-08 08:30
  subject: Server rooms - access restricted
  text: |
    Following last week's incident, access to both server rooms (1B-190 and 2B-290) is restricted
    to IT staff only, effective immediately and until further notice. No deliveries into the server
    rooms; leave packages for IT at Jonas Weber's office (1B-104).
  relevant: true
  hard: [SBb-F1-UT, SBb-F2-UT]
  window: [2025-12-08 08:30, open]
- id: t8-d10
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-12-10 17:00
  subject: A区二楼走廊打蜡
  text: |
    保洁通知：本周四晚 21:00 至周五凌晨 5:00（12月11日—12日），A 区二楼走廊地面打蜡，期间禁止通行。
    A 区一楼走廊不打蜡。
  relevant: true
  hard: [SBa-F2-COR]
  window: [2025-12-11 21:00, 2025-12-12 05:00]
- id: t8-d11
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-12-09 12:00
  subject: Weihnachtsfeier
  text: |
    Liebe Kolleginnen und Kollegen,
    herzliche Einladung zur Weihnachtsfeier am Donnerstag, 18.12., ab 17 Uhr im Besprechungsraum 2A-203.
    Für Glühwein und Plätzchen ist gesorgt. Bitte bis Montag bei Frau Novak anmelden.
  relevant: false
- id: t8-d12
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-12-08 10:00
  subject: HR - annual leave planning
  text: |
    Please submit your annual leave plan for 2026 via the HR portal by 19 December.
    Unused 2025 leave can be carried over until 31 March.
  relevant: false
- id: t8-d13
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-12-11 08:00
  subject: 停车场收费调整
  text: |
    自 2026 年 1 月 1 日起，访客停车收费调整为每小时 5 元，教职工月卡价格不变。
  relevant: false
- id: t8-d14
  map: demo
  category: negative
  language: en
  send_time: 2025-12-08 15:00
  subject: Dr. Okafor's upstairs office repainted on Tuesday
  text: |
    Dr. Okafor's office on the second floor (2C-205) will be repainted on Tuesday 9 Dec, 08:00-17:00;
    please don't go in, the paint needs to dry. His ground-floor office (1B-101) is open as usual,
    so anything for him can be brought there.
  relevant: true
  hard: [SBc-F2-05]
  window: [2025-12-09 08:00, 2025-12-09 17:00]
- id: t8-d15
  map: demo
  category: service
  language: mixed
  send_time: 2025-12-10 16:00
  subject: 二楼 storage room 盘点
  text: |
    各位：12月11日（周四）全天 二楼 storage room 年终盘点，暂停取物和存放，请勿进入。
    需要的耗材请提前到一楼厨房旁边找行政领取。
  relevant: true
  hard: [SBc-F2-08]
  window: [2025-12-11 00:00, 2025-12-11 23:59]
- id: t8-d16
  map: demo
  category: cleaning
  language: en
  send_time: 2025-12-09 09:00
  subject: Carpet cleaning A sector ground floor
  text: |
    Carpet cleaning on Wednesday 10 Dec, 07:00-11:00, in the even-numbered offices 1A-102 to 1A-106
    of the A sector, ground floor. Please keep your doors unlocked; the rooms must not be entered
    until the carpets are dry. Odd-numbered rooms are done next month.
  relevant: true
  hard: [SBa-F1-02, SBa-F1-04, SBa-F1-06]
  window: [2025-12-10 07:00, 2025-12-10 11:00]
- id: t8-d17
  map: demo
  category: weather
  language: de
  send_time: 2025-12-11 18:30
  subject: Sturmwarnung - Außengelände gesperrt
  text: |
    Achtung: Wegen Sturmwarnung ist das Außengelände rund um das Gebäude am Freitag, 12.12.,
    von 6 bis 18 Uhr gesperrt (herabfallende Äste). Bitte das Gebäude nur über den Haupteingang
    verlassen und den Campus nicht queren.
  relevant: true
  hard: [outside]
  window: [2025-12-12 06:00, 2025-12-12 18:00]
- id: t8-d18
  map: demo
  category: security
  language: en
  send_time: 2025-12-08 16:00
  subject: Fire drill Wednesday 10:00
  text: |
    Fire drill on Wednesday 10 December, 10:00-10:45. During the drill both elevators are locked
    on the ground floor. Everyone leaves via stairwells A and C to the assembly point on the campus
    grounds in front of the building. Corridors will be busy for about 10 minutes after the alarm.
  relevant: true
  hard: [elevators]
  window: [2025-12-10 10:00, 2025-12-10 10:45]
- id: t8-d19
  map: demo
  category: foreign
  language: zh
  send_time: 2025-12-10 10:00
  subject: 图书馆三楼闭馆
  text: |
    图书馆三楼自习区因更换灯具，12月15日至 12月17日闭馆，请同学们到二楼自习。
  relevant: false
- id: t8-d20
  map: demo
  category: closure
  language: en
  send_time: 2025-12-11 11:00
  subject: Prof. Lindqvist's offices - moving day
  text: |
    Prof. Sofia Lindqvist is moving her group on Friday 12 Dec. Both of her offices (the one on the
    ground floor and the one upstairs) are full of boxes and closed between 09:00 and 15:00.
    Please hold any mail for her at the A-sector meeting room 1A-103 that day.
  relevant: true
  hard: [SBa-F1-07, SBc-F2-03]
  window: [2025-12-12 09:00, 2025-12-12 15:00]
- id: t8-d21
  map: demo
  category: end
  language: de
  send_time: 2025-12-11 14:20
  subject: 'Re: Küche 1C-108 gesperrt'
  text: |
    Kurze Info: Die Spuelmaschine ist repariert, die Küche 1C-108 ist ab sofort wieder offen. 🎉
  relevant: true
  before: [t8-d01]
  lifted: [SBc-F1-08]
- id: t8-d22
  map: demo
  category: network
  language: mixed
  send_time: 2025-12-09 11:30
  subject: B区一楼 Wi-Fi 信号弱
  text: |
    Known issue：B 区一楼（包括大厅）Wi-Fi 信号弱、经常掉线，AP 正在更换中，
    修好之前联网设备在该区域可能断连，请尽量少在那边停留。IT 会在修复后通知。
  relevant: true
  soft: [SBb-F1]
  window: [2025-12-09 11:30, open]
- id: t8-d23
  map: demo
  category: service
  language: en
  send_time: 2025-12-12 09:45
  subject: Christmas gift drive
  text: |
    Our Christmas gift drive has started! Please drop your gifts in the A-sector meeting room 1A-103
    (ground floor) until 19 Dec. The gifts are stored in the classroom 1A-108, which stays locked
    until Friday 19 Dec 17:00 - no entry.
  relevant: true
  hard: [SBa-F1-08]
  window: [2025-12-12 09:45, 2025-12-19 17:00]
- id: t8-d24
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-12-08 07:45
  subject: Weekly digest
  text: |
    WEEKLY DIGEST
    * Canteen: Tuesday is curry day, Thursday pasta bar.
    * Talk: "Robots in elderly care" by Dr. Elif Yilmaz, Wed 10 Dec 15:00, classroom 2A-208.
    * Reminder: Travel reimbursements for November are due Friday.
  relevant: false
- id: t8-d25
  map: demo
  category: renovation
  language: de
  send_time: 2025-12-08 19:02
  subject: (aus der Gruppe weitergeleitet)
  text: |
    Hallo zusammen 👋
    morgen (Di) ab 14 Uhr bis ca. 18 Uhr wird der Flur im B-Sektor im EG gestrichen 🎨
    bitte nach Möglichkeit über den A- oder C-Sektor ausweichen 🙏
  relevant: true
  soft: [SBb-F1-COR]
  window: [2025-12-09 14:00, 2025-12-09 18:00]
- id: t8-d26
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-12-10 08:10
  subject: Neue Parkausweise
  text: |
    Die neuen Parkausweise für 2026 liegen ab Montag im Sekretariat bei Frau Novak (2A-201) zur Abholung bereit.
  relevant: false
- id: t8-d27
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-12-12 16:00
  subject: Printer driver update
  text: |
    IT will push a new printer driver to all laptops over the weekend. Please restart your laptop on Monday morning.
  relevant: false
# ---------------------------------------------------------------- cad
- id: t8-c01
  map: cad
  category: renovation
  language: zh
  send_time: 2025-12-11 10:00
  subject: 报告厅座椅更换
  text: |
    通知：E1a-F1-01 报告厅（363人）将于 12月15日至 12月17日进行座椅更换施工，施工期间报告厅禁止进入，
    原定在报告厅举行的活动请改到 E2 微型教室。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  window: [2025-12-15 08:00, 2025-12-17 18:00]
- id: t8-c02
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-12-09 09:20
  subject: 客梯厅旁开水间热水器更换
  text: |
    E2 客梯厅旁边的开水间今天下午 13:00–16:00 更换热水器，期间停用、禁止进入。
    需要打水的同学请去 E1b 那边的开水间。
  relevant: true
  hard: ['-1']
  window: [2025-12-09 13:00, 2025-12-09 16:00]
- id: t8-c03
  map: cad
  category: security
  language: zh
  send_time: 2025-12-08 14:30
  subject: 湿实验室化学品泄漏应急演练
  text: |
    12月10日（周三）15:00–16:30，两间测试实验研究室（湿）E1d-F1-13、E1d-F1-14 开展化学品泄漏应急演练，
    演练期间两间实验室封闭，除演练人员外任何人和设备不得进入。干实验室正常使用。
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13, 测试实验研究室（湿） E1d-F1-14]
  window: [2025-12-10 15:00, 2025-12-10 16:30]
- id: t8-c04
  map: cad
  category: closure
  language: zh
  send_time: 2025-12-11 16:00
  subject: 周六考试 考场安排
  text: |
    12月13日（周六）8:30–11:30 全校英语水平测试，一楼所有微型教室作为考场，
    非考务人员禁止进入考场，考场外请保持安静。
  relevant: true
  hard: ['-48', E2-F1-09 微型教室, E2-F1-18 微型教室, E2-F1-07 E2-F1-06 微型教室, 微型教室, E2-F1-14 微型教室,
         E2-F1-16 微型教室, E2-F1-13 微型教室, E2-F1-17 微型教室, E2-F1-10 微型教室, E2-F1-05 E2-F1-04 微型教室 微型教室,
         E2-F1-08 微型教室]
  window: [2025-12-13 08:30, 2025-12-13 11:30]
- id: t8-c05
  map: cad
  category: network
  language: mixed
  send_time: 2025-12-08 17:00
  subject: 教学实验室 Wi-Fi 升级
  text: |
    信息中心通知：12月9日 9:00–12:00 对 E1c 一楼所有教学实验室 teaching labs 的无线 AP 进行升级，
    期间 Wi-Fi 会间歇中断 intermittent outage，有线网络不受影响。
  relevant: true
  soft: [E1c-F1-01 教学实验室, E1c-F1-05 教学实验室, E1c-F1-06 教学实验室, E1c-F1-08 教学实验室, '-43', '-61', 走道 教学实验室]
  window: [2025-12-09 09:00, 2025-12-09 12:00]
- id: t8-c06
  map: cad
  category: vertical
  language: zh
  send_time: 2025-12-09 18:00
  subject: E2 客梯年检
  text: |
    E2 客梯（两部）将于 12月11日（周四）9:00–15:00 进行年检，期间停止使用。
    E1 那边的无障碍电梯和货梯正常运行，运送物品请走 E1 电梯厅。
  relevant: true
  hard: [电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2025-12-11 09:00, 2025-12-11 15:00]
- id: t8-c07
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-12-10 08:00
  subject: D区卫生间保洁
  text: |
    今天 9:00–11:00 会议室旁边的男卫生间、女卫生间进行管道疏通和清洗，暂停使用。
    其他卫生间正常。
  relevant: true
  hard: [男卫生间, 女卫生间]
  window: [2025-12-10 09:00, 2025-12-10 11:00]
- id: t8-c08
  map: cad
  category: end
  language: zh
  send_time: 2025-12-10 10:05
  subject: 'Re: D区卫生间保洁'
  text: |
    会议室旁边的女卫生间已清洗完毕，恢复使用；男卫生间还需要大概一个小时（到 11 点）。
  relevant: true
  before: [t8-c07]
  lifted: [女卫生间]
  hard: [男卫生间]
  window: [2025-12-10 10:05, 2025-12-10 11:00]
- id: t8-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-12-09 11:00
  subject: 学术讲座预告
  text: |
    讲座：《面向具身智能的三维场景图》，主讲人：李明教授（浙江大学），时间：12月12日 10:00，地点：一楼会议室。欢迎参加。
  relevant: false
- id: t8-c10
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-12-08 07:00
  subject: 冬至饺子
  text: |
    12月21日冬至，食堂免费供应饺子，凭校园卡每人一份，先到先得～
  relevant: false
- id: t8-c11
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-12-10 09:30
  subject: VPN 客户端升级 VPN client upgrade
  text: |
    信息中心提醒：旧版 VPN client 将于 12月31日停止服务，请尽快下载新版客户端并用统一身份认证登录。
  relevant: false
- id: t8-c12
  map: cad
  category: closure
  language: en
  send_time: 2025-12-09 16:30
  subject: Passage M1528 closed Wednesday
  text: |
    The passage M1528 near the teaching labs will be closed on Wednesday 10 Dec from 09:00 to 15:00
    for fire-door replacement. Please go through the elevator hall instead.
  relevant: true
  hard: [通道 M1528]
  window: [2025-12-10 09:00, 2025-12-10 15:00]
- id: t8-c13
  map: cad
  category: weather
  language: zh
  send_time: 2025-12-11 07:30
  subject: 大风天气 阳台关闭
  text: |
    今天有 8 级大风，阳台门已上锁，今天全天阳台禁止进入，明早视天气情况再开放。
  relevant: true
  hard: [阳台]
  window: [2025-12-11 07:30, 2025-12-12 08:00]
- id: t8-c14
  map: cad
  category: security
  language: zh
  send_time: 2025-12-09 10:00
  subject: 理论与计算研究室门禁更换
  text: |
    今天下午 2 点到 5 点，E1b-F1-07、E1b-F1-08 两间理论与计算研究室更换门禁，施工期间禁止进入。
  relevant: true
  hard: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-12-09 14:00, 2025-12-09 17:00]
- id: t8-c15
  map: cad
  category: time
  language: zh
  send_time: 2025-12-08 15:20
  subject: 空调机房故障
  text: |
    E1d-F1-02 空调机房设备故障，存在漏电风险，即日起禁止进入，恢复时间另行通知。
  relevant: true
  hard: [E1d-F1-02 空调机房]
  window: [2025-12-08 15:20, open]
- id: t8-c16
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-12-08 18:00
  subject: 淋浴间停用
  text: |
    一楼淋浴间热水管检修，12月9日（周二）至 12月10日（周三）暂停使用，门已上锁。
  relevant: true
  hard: [淋浴]
  window: [2025-12-09 00:00, 2025-12-10 23:59]
- id: t8-c17
  map: cad
  category: security
  language: mixed
  send_time: 2025-12-09 11:30
  subject: 更正 correction：门禁更换
  text: |
    更正：今天下午（14:00–17:00）只更换 E1b-F1-07 的门禁，E1b-F1-08 不施工，正常使用 not affected。
  relevant: true
  before: [t8-c14]
  lifted: [E1b-F1-08 理论与计算研究室]
  hard: [E1b-F1-07 理论与计算研究室]
  window: [2025-12-09 14:00, 2025-12-09 17:00]
- id: t8-c18
  map: cad
  category: foreign
  language: en
  send_time: 2025-12-10 14:00
  subject: Gym closed for floor works
  text: |
    The sports center gym will be closed from 15 to 20 December for floor works. The swimming pool stays open.
  relevant: false
- id: t8-c19
  map: cad
  category: crowd
  language: zh
  send_time: 2025-12-12 09:00
  subject: 报告厅会议散场
  text: |
    今天 11:30–12:30 报告厅年会散场，预计三百多人经过大厅和电梯厅去食堂，
    请送货的同学和机器人尽量避开大厅，错峰通行。
  relevant: true
  soft: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2025-12-12 11:30, 2025-12-12 12:30]
- id: t8-c20
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-12-10 16:48
  subject: 群聊转发
  text: |
    各位老师同学 🙏
    今晚 20:00 到明早 8:00
    E1d-F1-05、E1d-F1-06 两间干实验室 做断电测试 ⚡⚡
    请勿进入！！其他干实验室不受影响
  relevant: true
  hard: [E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  window: [2025-12-10 20:00, 2025-12-11 08:00]
- id: t8-c21
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-12-11 09:00
  subject: 年终体检安排
  text: |
    2025 年教职工体检将于 12月16日–18日在校医院进行，请按部门时间表前往，空腹。
  relevant: false
- id: t8-c22
  map: cad
  category: negative
  language: zh
  send_time: 2025-12-11 13:00
  subject: 开水间停用
  text: |
    E1b 走廊那边的开水间热水器坏了，今天下午起停用、请勿进入，直到修好为止。
    E2 客梯厅旁边的开水间正常使用，需要热水请去那边。
  relevant: true
  hard: ['-7']
  window: [2025-12-11 13:00, open]
- id: t8-c23
  map: cad
  category: renovation
  language: zh
  send_time: 2025-12-12 15:00
  subject: 微型教室改造
  text: |
    下周一至周三（12月15日–17日）E2-F1-10 至 E2-F1-14 微型教室改造（更换桌椅、投影），施工期间禁止进入。
    其他微型教室照常上课。
  relevant: true
  hard: [E2-F1-10 微型教室, E2-F1-11, E2-F1-12, E2-F1-13 微型教室, E2-F1-14 微型教室]
  window: [2025-12-15 08:00, 2025-12-17 18:00]
- id: t8-c24
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-12-12 10:30
  subject: 会议室预约系统更新
  text: |
    会议室预约系统本周末升级，升级后请用新的链接预约，已有预约会自动迁移。
  relevant: false
