# Dev split: written without reading the rules; the rules are tuned on it.
# Set 3 (writer 3). Notices received in the week of 2025-07-07 (Monday).
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: w-s3-paper-01
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 08:40
  subject: 【后勤】E1 D区一楼 1D-103 套间地板翻新通知
  text: |
    各位老师、同学：
    因地板起翘，后勤将于7月8日（周二）8:00至7月10日（周四）18:00对 E1 D区一楼
    1D-103.A 至 1D-103.E 五间办公室进行地板翻新。施工期间上述房间禁止进入，
    包括送餐、送货机器人。
    Schwertfeger 老师课题组施工期间临时在 1D-101 会议室办公，快递请送到 1D-101。
    D区一楼主走廊正常通行。
    给大家带来不便，敬请谅解。
    信息学院后勤办公室
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2025-07-08 08:00, 2025-07-10 18:00]
- id: w-s3-paper-02
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-07-07 10:05
  subject: Summer Robotics Camp opening ceremony 开营仪式
  text: |
    Dear all,
    SIST Summer Robotics Camp 开营仪式 will be held in 报告厅 1C-101 on Wednesday
    9 July, 9:00-11:30. 约300名中学生会在一楼大堂 (lobby) 签到排队, 8:30 开始.
    请大家这段时间尽量不要从大堂经过, 机器人送货也请尽量避开 lobby 和报告厅.
    Thanks for your understanding!
    -- Camp organising team
  relevant: true
  soft: [E1-F1-COR-01, E1a-F1-01]
  window: [2025-07-09 08:30, 2025-07-09 11:30]
- id: w-s3-paper-03
  map: paper
  category: cleaning
  language: en
  send_time: 2025-07-07 14:20
  subject: Floor waxing - B sector 2nd floor main corridor, Thu night
  text: |
    Dear colleagues,
    The cleaning contractor will strip and re-wax the main corridor of B sector on the
    2nd floor on Thursday 10 July from 20:00 until 02:00 the next morning. The floor will be
    wet and slippery: do not walk or drive on it during this time. Please use the side
    corridor E1b-F2-COR-03 to reach the classrooms 1B-201 to 1B-209.
    Facility Management
  relevant: true
  hard: [E1b-F2-COR-01]
  window: [2025-07-10 20:00, 2025-07-11 02:00]
- id: w-s3-paper-04
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-08 09:10
  subject: D区电梯 E2-P3 / E2-P4 例行保养
  text: |
    通知：7月9日（周三）13:00–17:00 对D区两部电梯（E2-P3、E2-P4）进行季度保养，
    保养期间该两部电梯停运。C区、B区电梯（E1-P1、E1-S1、E1-P2）正常运行，
    请需要上下楼的同学和机器人改乘C区或B区电梯。
    物业 电梯班组
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-09 13:00, 2025-07-09 17:00]
- id: w-s3-paper-05
  map: paper
  category: end
  language: zh
  send_time: 2025-07-09 15:40
  subject: 回复：D区电梯保养——E2-P3 已恢复
  text: |
    补充通知：E2-P3 保养已完成，现已恢复使用。
    E2-P4 检查中发现曳引绳需更换，继续停用，预计明天（7月10日）中午12点前修好。
    请暂时不要使用 E2-P4。
  relevant: true
  before: [w-s3-paper-04]
  lifted: [E2-P3]
  hard: [E2-P4]
  window: [2025-07-09 15:40, 2025-07-10 12:00]
- id: w-s3-paper-06
  map: paper
  category: network
  language: mixed
  send_time: 2025-07-08 16:30
  subject: "[IT] C区二楼教室 Wi-Fi AP 更换"
  text: |
    Hi all,
    IT 将于 7/10 (Thu) 10:00-12:00 更换 C区二楼单号教室 (1A-201, 1A-203, 1A-205,
    1A-207, 1A-209, 1A-211) 的无线 AP, 期间这些房间 WiFi 中断, 有线网络不受影响.
    双号房间 (1A-204 ~ 1A-208) 不受影响.
    如有问题请联系 it-helpdesk@shanghaitech.edu.cn
  relevant: true
  soft: [E1c-F2-01, E1c-F2-02, E1c-F2-03, E1c-F2-04, E1c-F2-05, E1c-F2-06]
  window: [2025-07-10 10:00, 2025-07-10 12:00]
- id: w-s3-paper-07
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 11:00
  subject: 第二食堂本周菜单
  text: |
    本周二食堂特色菜：周一 红烧狮子头，周二 酸菜鱼，周三 麻婆豆腐，周四 糖醋排骨，
    周五 自助小火锅。早餐新增豆浆油条套餐 6 元。欢迎品尝！
  relevant: false
- id: w-s3-paper-08
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 09:30
  subject: "Action required: password expiry"
  text: |
    Your ShanghaiTech unified account password will expire in 7 days. Please change it at
    the self-service portal before Monday 14 July to keep access to e-mail and eGate.
    IT Services
  relevant: false
- id: w-s3-paper-09
  map: paper
  category: security
  language: en
  send_time: 2025-07-08 13:05
  subject: URGENT - B sector 2F balcony cordoned off
  text: |
    An unattended suitcase was found on the balcony of B sector, 2nd floor. Campus security
    has cordoned off the balcony. Nobody may enter until the police have cleared it. The
    B sector corridor and the classrooms next to it remain open.
    Campus Security Office
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-07-08 13:05, open]
- id: w-s3-paper-10
  map: paper
  category: end
  language: en
  send_time: 2025-07-08 15:50
  subject: "All clear: B sector 2F balcony"
  text: |
    Update: the suitcase on the B sector 2F balcony belonged to a visiting student and has
    been returned. The cordon has been removed and the balcony is open again.
    Campus Security Office
  relevant: true
  before: [w-s3-paper-09]
  lifted: [E1b-F2-BAL]
- id: w-s3-paper-11
  map: paper
  category: security
  language: zh
  send_time: 2025-07-09 17:00
  subject: 7月11日消防疏散演练
  text: |
    各位师生：
    根据年度安全计划，E1 大楼将于 7月11日（周五）10:00-10:30 进行消防疏散演练。
    演练开始后所有电梯停止运行（消防迫降），请通过楼梯疏散到北侧草坪集合点。
    演练期间请勿乘坐电梯。
    保卫处
  relevant: true
  hard: [elevators]
  window: [2025-07-11 10:00, 2025-07-11 10:30]
- id: w-s3-paper-12
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 08:15
  subject: "Seminar: Continual SLAM in changing environments"
  text: |
    SIST Seminar
    Speaker: Dr. Li Wenhao (TU München)
    Time: 7月10日 Thursday 15:00-16:30
    Venue: 1D-201 meeting room (D区二楼会议室)
    欢迎感兴趣的同学参加, 茶歇提供.
  relevant: false
- id: w-s3-paper-13
  map: paper
  category: maintenance
  language: en
  send_time: 2025-07-07 17:45
  subject: SIST Building Weekly - week 28
  text: |
    SIST BUILDING WEEKLY
    1) Mon 7 July: new recycling bins have been placed next to every lift lobby. Please
       separate plastic and paper.
    2) Tue 8 July, 14:00-16:00: plumbers will repair the drain in the shower room of B sector,
       1st floor. The shower room is closed during the repair.
    3) Wed 9 July: the bicycle parking north of E1 is repainted; please park at the south racks.
    4) Fri 11 July: ice-cream afternoon for all staff in the 2F lobby, 15:00.
    Have a good week!
  relevant: true
  hard: [E1b-F1-SHOWER]
  window: [2025-07-08 14:00, 2025-07-08 16:00]
- id: w-s3-paper-14
  map: paper
  category: closure
  language: mixed
  send_time: 2025-07-07 16:00
  subject: B区一楼双号房间搬家 moving day
  text: |
    各位好, 7月8日周二全天 (8:00-20:00) B区一楼双号房间 1B-102, 1B-104, 1B-106, 1B-108
    搬家, 门口和房间里会堆很多纸箱, 搬家公司要求 no entry, 机器人请勿进入这几间.
    单号教室 (1B-101 ~ 1B-107) 照常上课. 纸箱回收统一放在 1B-112 门口, 谢谢!
  relevant: true
  hard: [E1b-F1-02, E1b-F1-03, E1b-F1-04, E1b-F1-05]
  window: [2025-07-08 08:00, 2025-07-08 20:00]
- id: w-s3-paper-15
  map: paper
  category: foreign
  language: zh
  send_time: 2025-07-08 12:00
  subject: 图书馆三楼自习区暂停开放
  text: |
    因空调改造，图书馆三楼自习区 7月8日至7月15日 暂停开放，请同学们前往图书馆二楼自习。
    图书馆
  relevant: false
- id: w-s3-paper-16
  map: paper
  category: weather
  language: en
  send_time: 2025-07-10 11:30
  subject: Typhoon "Danas" - outdoor areas and balconies closed
  text: |
    Typhoon signal yellow has been issued for Pudong. From today 18:00 until tomorrow
    (Friday) 12:00 all outdoor areas around the building are closed, and the balconies
    on the first and second floors of B sector will be locked. Please close your windows
    before you leave. Indoor corridors and rooms are not affected.
    Emergency Management Office
  relevant: true
  hard: [outside, E1b-F1-BAL, E1b-F2-BAL]
  window: [2025-07-10 18:00, 2025-07-11 12:00]
- id: w-s3-paper-17
  map: paper
  category: negative
  language: zh
  send_time: 2025-07-09 08:00
  subject: D区二楼局部走廊吊顶维修
  text: |
    7月9日 9:00-15:00 维修 D区二楼 1D-206、1D-208 门前那段走廊（E1d-F2-COR-02）的吊顶，
    该段走廊搭脚手架，禁止通行。D区二楼主走廊 E1d-F2-COR-01 及 1D-201 会议室不受影响，
    可正常使用。
  relevant: true
  hard: [E1d-F2-COR-02]
  window: [2025-07-09 09:00, 2025-07-09 15:00]
- id: w-s3-paper-18
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-09 10:00
  subject: HR reminder - summer leave applications
  text: |
    Dear staff, please submit your summer leave applications in the HR system by Friday
    18 July. Leave that is not registered cannot be carried over. Thank you, HR Office.
  relevant: false
- id: w-s3-paper-19
  map: paper
  category: end
  language: mixed
  send_time: 2025-07-09 12:30
  subject: "Update 1D-103 地板翻新: A/B 已完工"
  text: |
    Update: 1D-103.A 和 1D-103.B 地板已完工, 今天下午起可以正常进入.
    1D-103.C / D / E 还在施工, 仍按原计划到周四 (7/10) 18:00.
    Schwertfeger 老师的快递之后可以直接送回 1D-103.A.
  relevant: true
  before: [w-s3-paper-01]
  lifted: [E1d-F1-08, E1d-F1-09]
  hard: [E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2025-07-09 12:30, 2025-07-10 18:00]
# ---------------------------------------------------------------- utm
- id: w-s3-utm-01
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-07-07 09:00
  subject: C区一楼主走廊打蜡
  text: |
    今天（周一）18:00-21:00 保洁对 C区一楼主走廊打蜡，地面湿滑，禁止通行。
    去 1A-101 ~ 1A-111 的同学请从 C区二号走廊（E1c-F1-COR-02）绕行。
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-07-07 18:00, 2025-07-07 21:00]
- id: w-s3-utm-02
  map: utm
  category: crowd
  language: mixed
  send_time: 2025-07-07 12:10
  subject: 毕业合影 graduation photo @ lobby
  text: |
    2025届硕士毕业合影 Tue 8 July 15:00-16:30 在 E1 一楼大堂, 大约200人 + 摄影架.
    大家这段时间如果可以的话 please avoid the 1F lobby, 送货机器人也尽量绕开.
    楼梯和电梯正常使用.
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-08 15:00, 2025-07-08 16:30]
- id: w-s3-utm-03
  map: utm
  category: vertical
  language: en
  send_time: 2025-07-08 08:30
  subject: Annual inspection of service elevator E1-S1
  text: |
    The service elevator E1-S1 in C sector will be inspected by the municipal safety
    authority on Wednesday 9 July, 09:00-12:00, and cannot be used. The passenger
    elevator E1-P1 right next to it is NOT affected and runs normally.
    Property Management
  relevant: true
  hard: [E1-S1]
  window: [2025-07-09 09:00, 2025-07-09 12:00]
- id: w-s3-utm-04
  map: utm
  category: network
  language: zh
  send_time: 2025-07-08 11:00
  subject: C区一楼双号房间交换机升级（夜间断网）
  text: |
    网络中心定于 7月8日 22:00 至 7月9日 06:00 升级 C区一楼双号房间
    （1A-104、1A-106、1A-108）的接入交换机和无线AP，期间网络和WiFi中断。
    单号房间不受影响。
  relevant: true
  soft: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  window: [2025-07-08 22:00, 2025-07-09 06:00]
- id: w-s3-utm-05
  map: utm
  category: end
  language: mixed
  send_time: 2025-07-07 20:15
  subject: "Re: C区一楼主走廊打蜡 - done early"
  text: |
    打蜡 already finished, 地面已经干了, C区一楼主走廊现在可以正常通行. Thanks!
  relevant: true
  before: [w-s3-utm-01]
  lifted: [E1c-F1-COR-01]
- id: w-s3-utm-06
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-07 15:00
  subject: 2025-2026学年停车证办理
  text: |
    新学年机动车停车证即日起开始办理，请教职工于7月31日前登录后勤服务平台提交申请，
    逾期未办理者9月起车辆无法进入校园。
  relevant: false
- id: w-s3-utm-07
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 10:00
  subject: "Invitation: Industry talk in 1B-109"
  text: |
    You are cordially invited to an industry talk by the CTO of a local robotics start-up on
    Thursday 10 July, 14:00-15:00, in the VIP conference room 1B-109. About 20 guests are
    expected; there are no changes to building access.
  relevant: false
- id: w-s3-utm-08
  map: utm
  category: renovation
  language: en
  send_time: 2025-07-07 07:50
  subject: Renovation of the 2nd floor washrooms
  text: |
    Dear all,
    Starting today, Monday 7 July, the washrooms on the second floor of B, C and D sector
    will be renovated one after another. All three are closed from 08:00 today until the
    work is done. Please use the washrooms on the first floor.
    Facility Management
  relevant: true
  hard: [E1b-F2-WR, E1c-F2-WR, E1d-F2-WR]
  window: [2025-07-07 08:00, open]
- id: w-s3-utm-09
  map: utm
  category: security
  language: zh
  send_time: 2025-07-09 18:00
  subject: Mars Lab 1D-105 激光雷达标定（禁止入内）
  text: |
    明天（7月10日）14:00-17:00 Mars Lab 在 1D-105 进行高功率激光标定，门口拉警戒线，
    严禁任何人员和机器人入内。1D-205 的 Mars Lab 二楼实验室照常开放。
  relevant: true
  hard: [E1d-F1-13]
  window: [2025-07-10 14:00, 2025-07-10 17:00]
- id: w-s3-utm-10
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 21:30
  subject: Mars Lab group meeting 改地点
  text: |
    本周 group meeting 改到周五 (7/11) 10:00, 地点 1D-201 meeting room, 不在 1D-205 了.
    请大家准备 5 min update. --Soeren
  relevant: false
- id: w-s3-utm-11
  map: utm
  category: end
  language: en
  send_time: 2025-07-11 16:20
  subject: "Washroom renovation: B sector 2F reopened"
  text: |
    Good news: the renovation of the B sector washroom on the second floor is finished and
    it is open again. The C and D sector washrooms on the second floor remain closed until
    their renovation is done.
  relevant: true
  before: [w-s3-utm-08]
  lifted: [E1b-F2-WR]
  hard: [E1c-F2-WR, E1d-F2-WR]
  window: [2025-07-11 16:20, open]
- id: w-s3-utm-12
  map: utm
  category: crowd
  language: zh
  send_time: 2025-07-09 09:00
  subject: 周四晚考试，B区二楼请保持安静
  text: |
    7月10日（周四）18:30-20:30 在 1B-201、1B-203 举行补考。考试期间请保持 B区二楼走廊安静，
    送货机器人如非必要请绕行 B区二楼主走廊。谢谢配合！ 教务处
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-07-10 18:30, 2025-07-10 20:30]
- id: w-s3-utm-13
  map: utm
  category: foreign
  language: en
  send_time: 2025-07-09 12:00
  subject: Gym closure - Student Activity Center
  text: |
    The gym on the ground floor of the Student Activity Center is closed from 10 to 13 July
    for floor replacement. The swimming pool stays open.
  relevant: false
- id: w-s3-utm-14
  map: utm
  category: weather
  language: zh
  send_time: 2025-07-09 11:40
  subject: 暴雨橙色预警
  text: |
    气象台发布暴雨橙色预警。今天 12:00-20:00 楼外道路和广场积水严重，禁止在室外通行，
    室外快递柜暂停投递。楼内各区域不受影响。
  relevant: true
  hard: [outside]
  window: [2025-07-09 12:00, 2025-07-09 20:00]
- id: w-s3-utm-15
  map: utm
  category: end
  language: mixed
  send_time: 2025-07-09 10:45
  subject: "E1-S1 inspection 提前结束"
  text: |
    FYI E1-S1 货梯 inspection 已经提前通过, 10:45 起恢复正常使用.
  relevant: true
  before: [w-s3-utm-03]
  lifted: [E1-S1]
# ---------------------------------------------------------------- demo
- id: w-s3-demo-01
  map: demo
  category: renovation
  language: de
  send_time: 2025-07-07 08:15
  subject: Malerarbeiten Flur A-Sektor EG
  text: |
    Liebe Kolleginnen und Kollegen,
    wegen Malerarbeiten ist der Flur im A-Sektor im Erdgeschoss (vor den Räumen 1A-101 bis
    1A-108) am 9./10.7. gesperrt, jeweils ab 8 Uhr bis 17 Uhr. Die Büros selbst bleiben
    zugänglich über die Seitentür. Bitte nutzen Sie den Weg über den B-Sektor.
    Viele Grüße
    Ihr Facility Management
  relevant: true
  hard: [SBa-F1-COR]
  window: [2025-07-09 08:00, 2025-07-10 17:00]
- id: w-s3-demo-02
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-07 16:30
  subject: Beide Aufzüge außer Betrieb ab Di., 14 Uhr
  text: |
    Wegen Arbeiten an der Hauptverteilung sind ab Dienstag, 8.7., 14 Uhr beide Aufzüge
    (Aufzug 1 und Aufzug 2 im B-Sektor) außer Betrieb, voraussichtlich bis einschließlich
    Donnerstag. Bitte benutzen Sie die Treppenhäuser A und C.
  relevant: true
  hard: [elevators]
  window: [2025-07-08 14:00, 2025-07-10 23:59]
- id: w-s3-demo-03
  map: demo
  category: end
  language: de
  send_time: 2025-07-09 10:00
  subject: "AW: Aufzüge - Aufzug 1 wieder in Betrieb"
  text: |
    Kurzes Update: Aufzug 1 läuft seit heute früh wieder normal. Aufzug 2 bleibt leider
    bis einschließlich Freitag gesperrt, weil ein Ersatzteil fehlt.
  relevant: true
  before: [w-s3-demo-02]
  lifted: [SB-E1-F1, SB-E1-F2]
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2025-07-09 10:00, 2025-07-11 23:59]
- id: w-s3-demo-04
  map: demo
  category: cleaning
  language: de
  send_time: 2025-07-08 12:00
  subject: Grundreinigung Teeküche 1C-108
  text: |
    Die Teeküche 1C-108 wird in der Nacht von Mittwoch auf Donnerstag (über Nacht, 20 bis
    6 Uhr) grundgereinigt. Bitte bis Mi. 18 Uhr alle Lebensmittel aus dem Kühlschrank
    nehmen. Während der Reinigung darf die Küche nicht betreten werden.
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-07-09 20:00, 2025-07-10 06:00]
- id: w-s3-demo-05
  map: demo
  category: network
  language: de
  send_time: 2025-07-09 09:20
  subject: WLAN-Ausfall OG, C-Sektor
  text: |
    Hallo zusammen,
    am Do., 10.7., ab 14 Uhr bis ca. 16:30 wird im Obergeschoss im C-Sektor (Räume 2C-201
    bis 2C-208 inkl. Flur) die WLAN-Infrastruktur getauscht. In dieser Zeit gibt es dort
    kein WLAN. Kabelgebundenes Netz funktioniert weiterhin.
    Gruß, IT-Service
  relevant: true
  soft: [SBc-F2]
  window: [2025-07-10 14:00, 2025-07-10 16:30]
- id: w-s3-demo-06
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 10:30
  subject: Speiseplan Kantine KW 28
  text: |
    Mo.: Käsespätzle / Di.: Schnitzel mit Pommes / Mi.: Gemüsecurry (vegan) /
    Do.: Fischfilet mit Kartoffelsalat / Fr.: Currywurst. Guten Appetit!
  relevant: false
- id: w-s3-demo-07
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-08 08:00
  subject: Passwortänderung erforderlich
  text: |
    Sehr geehrte Nutzerinnen und Nutzer, aus Sicherheitsgründen müssen alle Passwörter bis
    einschließlich Freitag, 11.7., geändert werden. Bitte melden Sie sich dazu im
    Self-Service-Portal an. Ihr IT-Service
  relevant: false
- id: w-s3-demo-08
  map: demo
  category: crowd
  language: de
  send_time: 2025-07-09 14:00
  subject: Tag der offenen Tür - Sa. 12.7.
  text: |
    Am Samstag, 12.7., findet von 10 bis 15 Uhr der Tag der offenen Tür statt. Führungen
    gehen durch das Netzwerklabor (2C-202) und das HRI-Labor (2C-206); im Flur des
    C-Sektors im OG wird es voll. Bitte planen Sie Lieferungen nach Möglichkeit außerhalb
    dieser Zeit oder meiden Sie diesen Bereich.
  relevant: true
  soft: [SBc-F2-COR, SBc-F2-02, SBc-F2-06]
  window: [2025-07-12 10:00, 2025-07-12 15:00]
- id: w-s3-demo-09
  map: demo
  category: security
  language: de
  send_time: 2025-07-08 07:45
  subject: Wasserschaden Serverraum 2B-290 - Bereich gesperrt
  text: |
    Achtung: Im Serverraum 2B-290 (OG, B-Sektor) ist heute Nacht Wasser ausgetreten. Der
    Serverraum und der Flur im B-Sektor OG sind ab sofort abgesperrt, bis die Reparatur
    abgeschlossen ist. Bitte nicht betreten - Stromschlaggefahr!
    Haustechnik
  relevant: true
  hard: [SBb-F2-UT, SBb-F2-COR]
  window: [2025-07-08 07:45, open]
- id: w-s3-demo-10
  map: demo
  category: end
  language: de
  send_time: 2025-07-08 17:10
  subject: "Update Wasserschaden: Flur wieder frei"
  text: |
    Der Flur im B-Sektor OG ist getrocknet und wieder freigegeben. Der Serverraum 2B-290
    bleibt weiterhin gesperrt, bis die Elektrik geprüft wurde.
  relevant: true
  before: [w-s3-demo-09]
  lifted: [SBb-F2-COR]
  hard: [SBb-F2-UT]
  window: [2025-07-08 17:10, open]
- id: w-s3-demo-11
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 11:20
  subject: WC 1A-105 gesperrt (Rohrbruch)
  text: |
    Die Toilette 1A-105 im EG ist wegen eines Rohrbruchs bis auf Weiteres gesperrt.
    Bitte benutzen Sie die Toiletten 1C-104 im C-Sektor. Der Flur davor ist nicht
    betroffen.
  relevant: true
  hard: [SBa-F1-05]
  window: [2025-07-07 11:20, open]
- id: w-s3-demo-12
  map: demo
  category: weather
  language: de
  send_time: 2025-07-11 09:00
  subject: Unwetterwarnung
  text: |
    Der DWD warnt vor schweren Gewittern mit Sturmböen. Von Fr. 11.7. ab 15 Uhr bis Sa.
    6 Uhr bitte das Außengelände nach Möglichkeit meiden und Fenster schließen.
  relevant: true
  soft: [outside]
  window: [2025-07-11 15:00, 2025-07-12 06:00]
- id: w-s3-demo-13
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-09 13:00
  subject: Betriebsausflug am 25.7.
  text: |
    Liebe Kolleg:innen, unser Betriebsausflug findet am Freitag, 25.7., statt. Treffpunkt
    ist um 9 Uhr am Hauptbahnhof. Bitte tragt euch bis Mo. in die Liste bei Frau Hoffmann
    (1A-101) ein.
  relevant: false
- id: w-s3-demo-14
  map: demo
  category: time
  language: de
  send_time: 2025-07-08 15:30
  subject: Sommerempfang - Aufbau in der Eingangshalle
  text: |
    Für den Sommerempfang wird die Eingangshalle (1B-100) am Mittwoch ab 14 Uhr aufgebaut.
    Der Durchgang durch die Halle ist bis Mitternacht gesperrt; bitte den Nebeneingang
    im A-Sektor benutzen.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2025-07-09 14:00, 2025-07-10 00:00]
- id: w-s3-demo-15
  map: demo
  category: closure
  language: en
  send_time: 2025-07-07 13:00
  subject: Meeting rooms 1A-103 and 2A-203 unavailable Tuesday morning
  text: |
    Hi everyone, the meeting rooms 1A-103 and 2A-203 get new furniture on Tuesday 8 July
    between 9:00 and 13:00 and are closed. Please book 1B-103 instead; it is free all day.
  relevant: true
  hard: [SBa-F1-03, SBa-F2-03]
  window: [2025-07-08 09:00, 2025-07-08 13:00]
- id: w-s3-demo-16
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-08 09:00
  subject: Lunch talk - Priya Raman
  text: |
    Join us for a lunch talk by Priya Raman on "Tactile sensing for grasping" on Wednesday
    12:00-13:00 in meeting room 1B-103. Sandwiches provided. No registration needed.
  relevant: false
- id: w-s3-demo-17
  map: demo
  category: crowd
  language: en
  send_time: 2025-07-08 17:00
  subject: Career fair Thursday - main hall
  text: |
    The career fair takes place on Thursday 10 July from 10:00 to 16:00 in the main hall.
    Company booths will also line the B sector corridor on the ground floor. The corridor
    stays open, but it will be busy: please avoid it if you can and use the upper floor.
  relevant: true
  soft: [SB-F1-LOBBY, SBb-F1-COR]
  window: [2025-07-10 10:00, 2025-07-10 16:00]
- id: w-s3-demo-18
  map: demo
  category: renovation
  language: zh
  send_time: 2025-07-07 09:40
  subject: 二楼A区办公室装修
  text: |
    通知：7月7日（周一）至7月11日（周五）每天 8:00-18:00，二楼A区 2A-201 至 2A-204
    进行装修，上述房间禁止进入。A区二楼走廊可以通行，但请注意施工材料。
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  window: [2025-07-07 08:00, 2025-07-11 18:00]
- id: w-s3-demo-19
  map: demo
  category: vertical
  language: mixed
  send_time: 2025-07-07 14:10
  subject: Stairwell A 扶手维修
  text: |
    Stairwell A (A区楼梯, 一楼到二楼) 7/8 全天更换扶手, 楼梯封闭, 请走 C区楼梯.
    电梯不受影响 elevators are running normally.
  relevant: false
- id: w-s3-demo-20
  map: demo
  category: end
  language: en
  send_time: 2025-07-09 16:00
  subject: 2A-201 to 2A-204 renovation finished early
  text: |
    The renovation of rooms 2A-201 to 2A-204 has been finished ahead of schedule. All four
    rooms are open again from now on. Thank you for your patience!
  relevant: true
  before: [w-s3-demo-18]
  lifted: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
- id: w-s3-demo-21
  map: demo
  category: network
  language: zh
  send_time: 2025-07-08 18:00
  subject: 一楼实验室无线网络调试
  text: |
    7月9日（周三）9:00-12:00 网络组在一楼 C区机器人实验室（1C-102）和计算机视觉实验室
    （1C-106）调试无线网络，期间 Wi-Fi 信号不稳定，可能断线。
  relevant: true
  soft: [SBc-F1-02, SBc-F1-06]
  window: [2025-07-09 09:00, 2025-07-09 12:00]
- id: w-s3-demo-22
  map: demo
  category: cleaning
  language: mixed
  send_time: 2025-07-07 08:00
  subject: SB Building Newsletter 本周简讯
  text: |
    【本周简讯 Weekly digest】
    ① 7/7 Mon: 1C-108 厨房新咖啡机到了, 欢迎使用 new coffee machine!
    ② 7/9 Wed 15:00-17:00: B区一楼主走廊抛光 floor polishing, 期间禁止通行, 请从二楼绕行.
    ③ 7/11 Fri 16:00: Mei Chen 生日 party @ 2B-203, cake for everyone.
    ④ 7/12 Sat: 周六大楼空调停机检修, 请带好个人物品.
  relevant: true
  hard: [SBb-F1-COR]
  window: [2025-07-09 15:00, 2025-07-09 17:00]
- id: w-s3-demo-23
  map: demo
  category: foreign
  language: en
  send_time: 2025-07-10 08:30
  subject: Parking garage of building SC closed
  text: |
    The underground parking garage of building SC (Science Center) is closed on Friday for
    line painting. Please use the open-air parking lot P3.
  relevant: false
- id: w-s3-demo-24
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-10 10:00
  subject: 人事处：暑期值班安排
  text: |
    各部门请于7月15日前将暑期值班表报送人事处，值班期间请保持手机畅通。
  relevant: false
# ---------------------------------------------------------------- cad
- id: w-s3-cad-01
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-08 08:10
  subject: E1d-F1-13 湿实验室漏水封闭
  text: |
    紧急通知：测试实验研究室（湿）E1d-F1-13 昨夜水管漏水，即日起封闭，直至维修完成。
    隔壁 E1d-F1-14 湿实验室不受影响，可正常使用。
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13]
  window: [2025-07-08 08:10, open]
- id: w-s3-cad-02
  map: cad
  category: cleaning
  language: mixed
  send_time: 2025-07-08 16:00
  subject: 开水间除垢 descaling
  text: |
    各位, 明天 7/9 14:00-15:00 一楼两个开水间的开水器都要除垢 (descaling), 期间开水间
    暂停使用且禁止进入, 地上会有清洗液. 需要热水的请去二楼. Thx!
  relevant: true
  hard: ['-1', '-7']
  window: [2025-07-09 14:00, 2025-07-09 15:00]
- id: w-s3-cad-03
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-09 10:00
  subject: 报告厅毕业典礼彩排
  text: |
    7月10日（周四）14:00-17:00 在 E1a-F1-01 报告厅（363人）进行毕业典礼彩排，届时报告厅内
    人员密集、设备较多。非必要请勿进入报告厅，送货请尽量安排在彩排结束后。
  relevant: true
  soft: [E1a-F1-01 报告厅（363人）]
  window: [2025-07-10 14:00, 2025-07-10 17:00]
- id: w-s3-cad-04
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-08 17:30
  subject: 货梯（无障碍电梯）检修
  text: |
    7月9日 8:00-12:00 对 E1c 电梯厅的货梯/无障碍电梯进行检修，期间停止使用。
    E2 侧客梯正常运行，运送大件物品请改日或走客梯。
  relevant: true
  hard: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: w-s3-cad-05
  map: cad
  category: end
  language: zh
  send_time: 2025-07-09 11:05
  subject: 货梯检修完毕
  text: |
    货梯检修已于 11:00 完成，现恢复正常使用。
  relevant: true
  before: [w-s3-cad-04]
  lifted: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
- id: w-s3-cad-06
  map: cad
  category: renovation
  language: mixed
  send_time: 2025-07-07 09:15
  subject: E2 微型教室 E2-F1-04 ~ E2-F1-08 投影更换 + 刷墙
  text: |
    Dear all, 7/7 (Mon) 到 7/9 (Wed) 每天 9:00-18:00, 微型教室 E2-F1-04 ~ E2-F1-08
    更换投影仪和刷墙, 房间内有梯子和油漆, 禁止进入. 上课请改到 E2-F1-13 ~ E2-F1-17.
  relevant: true
  hard: [E2-F1-05 E2-F1-04 微型教室 微型教室, E2-F1-07 E2-F1-06 微型教室, E2-F1-08 微型教室]
  window: [2025-07-07 09:00, 2025-07-09 18:00]
- id: w-s3-cad-07
  map: cad
  category: network
  language: zh
  send_time: 2025-07-09 15:00
  subject: 理论与计算研究室无线AP更换
  text: |
    7月10日 9:00-11:00 更换 E1b-F1-07、E1b-F1-08 两间理论与计算研究室的无线AP，期间这两间
    无线网络中断，请提前保存工作。其他房间不受影响。
  relevant: true
  soft: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-07-10 09:00, 2025-07-10 11:00]
- id: w-s3-cad-08
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 14:00
  subject: 学术沙龙（会议室）
  text: |
    本周三 16:00 在一楼会议室举办青年教师学术沙龙，主题“具身智能的机遇与挑战”，
    欢迎参加，现场提供茶点。
  relevant: false
- id: w-s3-cad-09
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-08 09:00
  subject: 暑期小学期 lab schedule 教学实验室
  text: |
    暑期小学期 EE111 lab sessions: 周二/周四 13:30-16:30 在 E1c-F1-01、E1c-F1-06 教学实验室.
    请助教提前 15 min 到场开机. 选课名单见 Blackboard.
  relevant: false
- id: w-s3-cad-10
  map: cad
  category: security
  language: zh
  send_time: 2025-07-10 10:20
  subject: 【紧急】E1c-F1-05 教学实验室化学品泄漏
  text: |
    E1c-F1-05 教学实验室发生少量化学试剂泄漏，现已封闭，任何人员不得进入，等待进一步通知。
    相邻的 E1c-F1-06 教学实验室学生已疏散至报告厅，课程改在报告厅继续。
  relevant: true
  hard: [E1c-F1-05 教学实验室]
  window: [2025-07-10 10:20, open]
- id: w-s3-cad-11
  map: cad
  category: end
  language: zh
  send_time: 2025-07-10 15:30
  subject: E1c-F1-05 解除封闭
  text: |
    经安全处检测，E1c-F1-05 教学实验室泄漏已处理完毕，空气检测合格，即时解除封闭。
  relevant: true
  before: [w-s3-cad-10]
  lifted: [E1c-F1-05 教学实验室]
- id: w-s3-cad-12
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-08 10:00
  subject: 通道 M1528 打蜡
  text: |
    今晚 19:00-23:00 对通道 M1528 地面打蜡，期间禁止通行。教学实验室一侧的走道照常通行，
    请绕行。
  relevant: true
  hard: [通道 M1528]
  window: [2025-07-08 19:00, 2025-07-08 23:00]
- id: w-s3-cad-13
  map: cad
  category: foreign
  language: en
  send_time: 2025-07-09 08:00
  subject: Library 3F closed
  text: |
    The third floor of the university library is closed on Thursday and Friday for
    shelf relocation. The ground floor service desk remains open.
  relevant: false
- id: w-s3-cad-14
  map: cad
  category: time
  language: mixed
  send_time: 2025-07-08 13:30
  subject: 阳台 balcony 防水施工
  text: |
    FYI: 一楼阳台 waterproofing 施工 from Wed 9 Jul 09:00 until Fri 11 Jul noon, 阳台门锁上,
    请勿进入.
  relevant: true
  hard: [阳台]
  window: [2025-07-09 09:00, 2025-07-11 12:00]
- id: w-s3-cad-15
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-07 10:30
  subject: 残卫及清洁间改造
  text: |
    为改善无障碍设施，7月7日至7月18日对一楼残卫及清洁间进行改造，改造期间封闭。
    请使用男卫生间、女卫生间。保洁工具临时存放在淋浴间旁。
  relevant: true
  hard: [残卫 清洁间]
  window: [2025-07-07 08:00, 2025-07-18 18:00]
- id: w-s3-cad-16
  map: cad
  category: closure
  language: mixed
  send_time: 2025-07-07 18:00
  subject: D区一楼周报 Weekly notes
  text: |
    D区一楼本周事项:
    1. 7/8 (Tue) 开水间滤芯更换, 9:00 前完成, 不影响使用.
    2. 7/10 (Thu) 10:00-12:00 新设备进场: E1d-F1-04、E1d-F1-05 测试实验研究室（干）门口堆放
       设备箱, 这两间禁止进入. E1d-F1-06 照常使用.
    3. 7/11 (Fri) 安全检查, 请各实验室负责人 (lab managers) 在场.
  relevant: true
  hard: [E1d-F1-04 测试实验研究室（干）, E1d-F1-05 测试实验研究室（干）]
  window: [2025-07-10 10:00, 2025-07-10 12:00]
# ---------------------------------------------------------------- extra
- id: w-s3-utm-16
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-10 09:30
  subject: 快递柜 relocation 通知
  text: |
    Hi all, 丰巢快递柜下周一 (7/14) 起从 E1 南门搬到 E2 北侧, 取件码不变.
    If you have questions pls contact 后勤 front desk.
  relevant: false
- id: w-s3-cad-17
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-10 13:00
  subject: 行政楼电梯维修
  text: |
    行政楼 A 座 1号、2号电梯 7月11日 全天维修，请前往行政楼办事的老师走楼梯或改日办理。
  relevant: false
- id: w-s3-demo-25
  map: demo
  category: negative
  language: de
  send_time: 2025-07-10 07:30
  subject: Bauarbeiten Nachbargebäude - SB nicht betroffen
  text: |
    Ab Mo. 14.7. wird im Nachbargebäude SC die Fassade saniert. Es kann laut werden.
    Unser Gebäude SB, die Eingangshalle und alle Zugänge sind nicht betroffen.
  relevant: false
