# Blind test14 split: written without reading the rules. Do not tune on it.
# Extra keys used by this set (all optional):
#   windows: several separate intervals of one restriction (window is then their envelope)
#   items:   per-item restrictions of a newsletter, each with its own hard/soft/window
#            (top-level hard/soft are their union, window their envelope)
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t14-p01
  map: paper
  category: renovation
  language: en
  send_time: 2026-06-01 08:30
  subject: "Ceiling works - B-wing rear corridor, ground floor (3-5 June)"
  text: |
    Dear colleagues,

    From Wednesday 3 June to Friday 5 June our contractor will replace the
    ceiling panels in the short rear corridor of the B wing on the ground floor
    (the passage behind the washrooms that leads to stairwell ST-05 and to rooms
    1B-102 / 1B-104). The passage will be fenced off every day from 08:00 to
    18:00; it is open again in the evenings.

    The B-wing main corridor and the balcony are not affected.

    Kind regards,
    Campus Facilities Management - SIST
  relevant: true
  hard: [E1b-F1-COR-03]
  soft: []
  window: [2026-06-03 08:00, 2026-06-05 18:00]
  windows: [[2026-06-03 08:00, 2026-06-03 18:00], [2026-06-04 08:00, 2026-06-04 18:00], [2026-06-05 08:00, 2026-06-05 18:00]]
- id: t14-p02
  map: paper
  category: crowd
  language: zh
  send_time: 2026-06-01 12:10
  subject: 毕业季合影活动提醒
  text: |
    各位老师、同学：
    6月4日（周四）14:00—17:00，学院将在E1一楼大厅举办毕业季合影及签名墙活动，届时大厅人员较多。
    请大家尽量避开大厅，可经B区走廊或C区走廊通行。活动期间大厅不封闭。
    学院学生会
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-06-04 14:00, 2026-06-04 17:00]
- id: t14-p03
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-06-01 17:00
  subject: 【电梯维保】D区电梯 6/2 上午停用
  text: |
    各位好，
    6月2日（周二）9:00-12:00，D区的两部电梯（就是1D-101会议室旁边那两部）进行年检 annual inspection，期间停止运行。
    大厅附近的电梯 operate normally，不受影响。
    如有重物需要上下楼，请提前安排。
    —— 物业 Property Management
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2026-06-02 09:00, 2026-06-02 12:00]
- id: t14-p04
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-06-01 09:40
  subject: "SIST Seminar: Event cameras for SLAM (Thu 4 June, 1B-209)"
  text: |
    SIST Seminar Series

    Speaker: Dr. Hannah Okoye, ETH Zurich
    Title: Event cameras for fast and robust SLAM
    Time: Thursday 4 June, 15:00-16:30
    Venue: VIP conference room 1B-209

    Coffee and cookies will be served from 14:45. All welcome.
  relevant: false
- id: t14-p05
  map: paper
  category: network
  language: en
  send_time: 2026-06-01 13:20
  subject: "Planned Wi-Fi work: C-wing ground-floor corridor, Thu 4 June 13:00-16:00"
  text: |
    Hello all,

    IT Services will replace the wireless access points mounted along the main
    corridor of the C wing on the ground floor (outside rooms 1A-101 to 1A-111)
    on Thursday 4 June, 13:00-16:00. During that time Wi-Fi coverage in that
    corridor will drop out repeatedly. The corridor itself stays open; the wired
    ports in the teaching rooms are not affected and all other corridors keep
    normal coverage.

    IT Services Helpdesk
  relevant: true
  soft: [E1c-F1-COR-01]
  window: [2026-06-04 13:00, 2026-06-04 16:00]
- id: t14-p06
  map: paper
  category: end
  language: mixed
  send_time: 2026-06-02 11:40
  subject: "Re: 【电梯维保】D区电梯 - update"
  text: |
    更新 update：D区电梯 E2-P4 已检验完毕，恢复运行 ✅
    另一部 E2-P3 发现钢丝绳磨损，需要更换配件，继续停用至 6月3日 18:00。
    Sorry for the inconvenience.
    —— 物业
  relevant: true
  before: [t14-p03]
  lifted: [E2-P4]
  hard: [E2-P3]
  window: [2026-06-02 11:40, 2026-06-03 18:00]
- id: t14-p07
  map: paper
  category: cleaning
  language: en
  send_time: 2026-06-02 16:00
  subject: "floor waxing tomorrow evening 2F D area"
  text: |
    Dear teachers and students,

    Tomorrow (Wednesday) evening cleaning company will do the floor waxing for
    second floor D area main corridor and also the small corridor in front of
    offices 1D-203.A to 1D-203.E. Time is from 19:00 to 23:00. Floor will be
    very slippery, please don't walk on it and no trolley. Before 19:00 you can
    use offices normal.

    Thank you for understand.
    Cleaning team
  relevant: true
  hard: [E1d-F2-COR-01, E1d-F2-COR-03]
  window: [2026-06-03 19:00, 2026-06-03 23:00]
- id: t14-p08
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-06-01 07:30
  subject: 第二食堂本周特色菜单
  text: |
    第二食堂本周特色菜：
    周一 红烧狮子头；周二 清蒸鲈鱼；周三 麻辣香锅；周四 番茄牛腩；周五 扬州炒饭。
    周六、周日晚餐时间调整为 17:00-19:00。欢迎品尝！
  relevant: false
- id: t14-p09
  map: paper
  category: security
  language: mixed
  send_time: 2026-06-03 09:00
  subject: 保卫处 Security Notice：Mars Lab 设备转运
  text: |
    各位：
    因贵重实验设备转运，6月5日（周五）20:00 至 6月6日（周六）06:00，一楼 Mars Lab（1D-105）实行安保管控，
    除安保人员及实验室负责人外，任何人员和机器人不得进入该房间。
    楼上的 Mars Lab 1D-205 不在管控范围内，正常使用。
    Security Office 保卫处
  relevant: true
  hard: [E1d-F1-13]
  window: [2026-06-05 20:00, 2026-06-06 06:00]
- id: t14-p10
  map: paper
  category: weather
  language: en
  send_time: 2026-06-02 14:00
  subject: "Typhoon warning - outdoor areas and balconies closed from 18:00 today"
  text: |
    Due to the typhoon warning issued for Pudong this afternoon, all outdoor
    areas around the SIST building as well as the B-wing balconies on both
    floors are closed from today (Tuesday 2 June) 18:00 until the warning is
    lifted. Please keep the balcony doors shut and do not send robots or carts
    outside.

    Campus Safety Office
  relevant: true
  hard: [outside, E1b-F1-BAL, E1b-F2-BAL]
  window: [2026-06-02 18:00, open]
- id: t14-p11
  map: paper
  category: end
  language: zh
  send_time: 2026-06-04 09:00
  subject: 台风预警解除：室外区域恢复开放
  text: |
    各位老师同学：
    台风预警已于今晨解除，楼外区域及一楼阳台即日起恢复开放。
    二楼阳台因有积水和碎玻璃需要清理，继续关闭至明天（6月5日）中午12点。
    谢谢配合！
    物业服务中心
  relevant: true
  before: [t14-p10]
  lifted: [outside, E1b-F1-BAL]
  hard: [E1b-F2-BAL]
  window: [2026-06-04 09:00, 2026-06-05 12:00]
- id: t14-p12
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-06-02 08:50
  subject: "HR reminder: summer leave requests"
  text: |
    Dear staff members,

    please submit your annual leave requests for July and August through the HR
    portal by 15 June. Requests submitted later may not be approved in time.

    Best regards,
    Human Resources Office
  relevant: false
- id: t14-p13
  map: paper
  category: foreign
  language: en
  send_time: 2026-06-01 16:45
  subject: "SLST building: atrium closed 3-4 June"
  text: |
    The ground-floor atrium of the School of Life Science and Technology (SLST)
    building will be closed on 3 and 4 June for an exhibition set-up. Please use
    the north entrance of the SLST building. Other buildings are not concerned.
  relevant: false
- id: t14-p14
  map: paper
  category: closure
  language: de
  send_time: 2026-06-01 11:00
  subject: "Roboter-Vorführung im Seminarraum 1B-105"
  text: |
    Liebe Kolleginnen und Kollegen,

    unsere Gruppe aus Bremen zeigt am Donnerstag, 4. Juni, von 10:00 bis 12:00 Uhr
    im Seminarraum 1B-105 (Erdgeschoss, B-Flügel) einen Laufroboter. Der Raum ist
    in dieser Zeit gesperrt, bitte nicht betreten - auch nicht mit Lieferrobotern.
    Die Handouts liegen zum Abholen im Nachbarraum 1B-107 bereit.

    Viele Grüße
    Jörg Mähler (Gastgruppe Bremen)
  relevant: true
  hard: [E1b-F1-10]
  window: [2026-06-04 10:00, 2026-06-04 12:00]
- id: t14-p15
  map: paper
  category: time
  language: de
  send_time: 2026-06-02 09:30
  subject: "Korrektur: Vorführung erst am Freitag"
  text: |
    Kleine Korrektur zu meiner Mail von gestern: Die Vorfuehrung in 1B-105 findet
    nicht am Donnerstag, sondern am Freitag, 5. Juni, statt. Uhrzeit (10-12 Uhr)
    und Raum bleiben gleich; am Donnerstag ist der Raum frei.

    Gruss, J. Maehler
  relevant: true
  before: [t14-p14]
  hard: [E1b-F1-10]
  window: [2026-06-05 10:00, 2026-06-05 12:00]
- id: t14-p16
  map: paper
  category: maintenance
  language: en
  send_time: 2026-06-01 09:00
  subject: "Facilities Bulletin - Week 23 (1-7 June)"
  text: |
    SIST FACILITIES BULLETIN - WEEK 23

    1) Mon 1 June - fire extinguisher inspection in all offices. Inspectors
       knock and enter briefly; no areas are closed.
    2) Tue 2 June 22:00 - Wed 3 June 02:00 - electrical work on the main
       distribution board behind the ground-floor lobby. The lobby is closed
       during this time and the main entrance is locked; please enter through
       the D-wing side entrance.
    3) Thu 4 June - the vending machines (in the ground-floor lobby and next to
       the 2F lobby) get restocked and new card readers. No disruption.
    4) Fri 5 June 12:00-13:30 - carpet shampooing in meeting room 1D-201
       (2F, D wing). Please do not enter the room until the carpet is dry.

    Questions: facilities office, ext. 8800
  relevant: true
  hard: [E1-F1-COR-01, E1d-F2-07]
  window: [2026-06-02 22:00, 2026-06-05 13:30]
  items:
  - {hard: [E1-F1-COR-01], window: [2026-06-02 22:00, 2026-06-03 02:00]}
  - {hard: [E1d-F2-07], window: [2026-06-05 12:00, 2026-06-05 13:30]}
- id: t14-p17
  map: paper
  category: end
  language: en
  send_time: 2026-06-03 00:45
  subject: "Lobby reopened - electrical work finished early"
  text: |
    Night shift update: the electrical work behind the ground-floor lobby was
    finished at 00:40. The lobby and the main entrance are open again.
    (The carpet cleaning in 1D-201 on Friday goes ahead as planned.)
  relevant: true
  before: [t14-p16]
  lifted: [E1-F1-COR-01]
  hard: [E1d-F2-07]
  window: [2026-06-05 12:00, 2026-06-05 13:30]
- id: t14-p18
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-06-02 10:30
  subject: 【IT】统一身份认证 password reset reminder
  text: |
    各位用户：
    统一身份认证 (SSO) 密码将于 6月10日 过期，请尽快登录 my.shanghaitech 修改 password。
    本次操作不影响校园网 Wi-Fi 接入。
    IT Service Desk
  relevant: false
- id: t14-p19
  map: paper
  category: negative
  language: zh
  send_time: 2026-06-02 11:00
  subject: 二楼B区消防检查说明
  text: |
    6月3日（周三）上午，消防部门将对E1二楼B区进行例行消防检查，检查人员会进入各办公室和教室查看设施，每间约十分钟。
    检查期间不封闭任何走廊、教室或电梯，大家可正常通行和使用。
    安全管理办公室
  relevant: false
- id: t14-p20
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-06-02 20:15
  subject: 保洁群通知
  text: |
    📢【保洁通知】
    明天 6/3 上午 8:00-10:00
    一楼 C区 主走廊 深度清洁 + 打蜡 🧽🧽
    ⚠️ 地面湿滑 请勿通行 no entry!!
    C区教室明天上午没有课 😊
    大厅 正常 不影响
    谢谢大家配合 🙏
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2026-06-03 08:00, 2026-06-03 10:00]
- id: t14-p21
  map: paper
  category: crowd
  language: en
  send_time: 2026-06-01 15:30
  subject: "Open Lab Day - robotics training lab, Fri 5 June"
  text: |
    Hi everyone,

    the robotics training lab (1A-106) opens its doors to high-school visitors
    on Friday 5 June, 14:00-18:00. We expect around 150 guests queuing along
    the C-wing corridor on the ground floor. Nothing is closed, but if you can,
    please route carts and delivery robots around the C corridor and the lab
    during that time.

    Thanks! - the lab coordinators
  relevant: true
  soft: [E1c-F1-08, E1c-F1-COR-01]
  window: [2026-06-05 14:00, 2026-06-05 18:00]
- id: t14-p22
  map: paper
  category: security
  language: en
  send_time: 2026-06-02 10:00
  subject: "Door lock batteries - even-numbered rooms 1B-202 to 1B-212"
  text: |
    Security will replace the batteries of the electronic door locks in all
    even-numbered rooms from 1B-202 to 1B-212 (2nd floor, B wing) on Thursday
    4 June between 09:00 and 11:00. These rooms will be locked and cannot be
    entered while the technician works. The odd-numbered classrooms on the other
    side of the corridor are not concerned.
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03, E1b-F2-04, E1b-F2-05, E1b-F2-06, E1b-F2-07]
  window: [2026-06-04 09:00, 2026-06-04 11:00]
- id: t14-p23
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-06-03 08:15
  subject: "Parking lot P2: line repainting on Saturday"
  text: |
    Parking lot P2 (east of the sports hall) will be closed on Saturday 6 June
    from 07:00 to 15:00 while the parking lines are repainted. Please park in
    P1 or P4 on that day.
  relevant: false
- id: t14-p24
  map: paper
  category: vertical
  language: en
  send_time: 2026-06-01 10:20
  subject: "lift near 1B-109 stopped"
  text: |
    Dear all,
    the lift beside B corridor, near VIP room 1B-109, have problem with door
    sensor, it closes on people. So it is stopped from now, until the repair is
    done. Technician come maybe Wednesday. Other lifts are working normal,
    please use them.
    Property management
  relevant: true
  hard: [E1-P2]
  window: [2026-06-01 10:20, open]
- id: t14-p25
  map: paper
  category: end
  language: zh
  send_time: 2026-06-04 15:00
  subject: B区电梯已恢复使用
  text: |
    各位：
    1B-109 旁边的那部电梯门感应器已于今天下午修好，经测试运行正常，即日起恢复使用。
    物业服务中心
  relevant: true
  before: [t14-p24]
  lifted: [E1-P2]
- id: t14-p26
  map: paper
  category: renovation
  language: zh
  send_time: 2026-06-01 18:00
  subject: 装修施工
  text: |
    明天早上起1D-106和1D-108装修施工至6月12日闲人免进
  relevant: true
  hard: [E1d-F1-05, E1d-F1-06]
  window: [2026-06-02 08:00, 2026-06-12 23:59]
- id: t14-p27
  map: paper
  category: foreign
  language: mixed
  send_time: 2026-06-03 10:00
  subject: 【SLST 生命学院】B栋电梯 maintenance
  text: |
    生命学院 SLST B栋的两部电梯 6/4（周四）全天 maintenance，停止使用，请走楼梯或使用 A栋电梯。
    Sorry for any inconvenience.
    SLST 楼宇管理
  relevant: false
- id: t14-p28
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-06-02 15:10
  subject: 紧急 urgent：楼梯间焊接扶手
  text: |
    各位注意：1B-212（Kneip 老师办公室）旁边的那个楼梯间，6月3日（周三）14:00-17:00 焊接扶手，
    一楼到二楼整段楼梯间封闭，有火花和烟，please keep away。
    其他楼梯正常。
  relevant: true
  hard: [E1-ST-06]
  window: [2026-06-03 14:00, 2026-06-03 17:00]
- id: t14-p29
  map: paper
  category: closure
  language: zh
  send_time: 2026-06-01 19:30
  subject: 办公室搬家，请勿进入
  text: |
    张佳杰老师办公室6月2日（周二）上午9点到12点搬家，门口堆放纸箱，房间内请勿进入，送件请下午再来。
    谢谢！
  relevant: true
  hard: [E1b-F1-06]
  window: [2026-06-02 09:00, 2026-06-02 12:00]
- id: t14-u01
  map: utm
  category: closure
  language: mixed
  send_time: 2026-06-02 09:15
  subject: 设备进场通知 - 二楼D区
  text: |
    各位老师同学：
    因大型实验设备进场，6月3日（周三）13:00-17:00，二楼D区 1D-207 大实验室以及门口的D区主走廊禁止通行（forklift in operation，叉车作业）。
    配件暂存在 1D-208，需要领取的同学请 17:00 以后到 1D-208 找王老师。
    谢谢配合！Thanks!
  relevant: true
  hard: [E1d-F2-14, E1d-F2-COR-01]
  window: [2026-06-03 13:00, 2026-06-03 17:00]
- id: t14-u02
  map: utm
  category: network
  language: en
  send_time: 2026-06-01 15:00
  subject: "Wi-Fi outage tonight, 2nd floor B and D wings (23:00 - 02:00)"
  text: |
    Dear users,

    tonight (Monday 1 June) from 23:00 until 2 am the wireless controller serving
    the 2nd floor of the B wing and the D wing will be upgraded. Wi-Fi will be
    unavailable on the 2nd floor of those two wings. The ground floor and the
    C wing are not affected.

    Devices and robots that depend on Wi-Fi should avoid these areas during the
    upgrade.

    Network Operations Centre
  relevant: true
  soft: [E1b-F2, E1d-F2]
  window: [2026-06-01 23:00, 2026-06-02 02:00]
- id: t14-u03
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-06-01 10:00
  subject: 学术报告：多机器人协同定位
  text: |
    报告题目：多机器人协同定位与建图
    主讲人：李明 教授（浙江大学）
    时间：6月3日（周三）14:00-15:30
    地点：E1 1D-101 会议室
    欢迎感兴趣的师生参加。
  relevant: false
- id: t14-u04
  map: utm
  category: crowd
  language: en
  send_time: 2026-06-01 08:00
  subject: "Career Fair in the ground-floor lobby - Wed 3 June"
  text: |
    The SIST Career Fair takes place in the ground-floor lobby on Wednesday
    3 June from 10:00 to 16:00. Company booths will line the walls; the walkway
    stays open but will be very busy. Delivery robots and carts: please avoid
    the lobby if you can.

    Career Development Office
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2026-06-03 10:00, 2026-06-03 16:00]
- id: t14-u05
  map: utm
  category: security
  language: zh
  send_time: 2026-06-02 09:00
  subject: 监控安装施工
  text: |
    6月2日晚22点至次日凌晨5点B区一楼主走廊安装监控设置围挡禁止通行
  relevant: true
  hard: [E1b-F1-COR-01]
  window: [2026-06-02 22:00, 2026-06-03 05:00]
- id: t14-u06
  map: utm
  category: end
  language: zh
  send_time: 2026-06-03 15:20
  subject: 二楼D区走廊恢复通行
  text: |
    各位：
    设备已全部进场，二楼D区主走廊自15:20起恢复通行。
    1D-207 内部还要安装调试，至6月5日（周五）18:00前仍禁止进入。
  relevant: true
  before: [t14-u01]
  lifted: [E1d-F2-COR-01]
  hard: [E1d-F2-14]
  window: [2026-06-03 15:20, 2026-06-05 18:00]
- id: t14-u07
  map: utm
  category: vertical
  language: en
  send_time: 2026-06-02 16:30
  subject: "Lobby lifts out of service Thursday morning"
  text: |
    Dear colleagues,

    the two lifts next to the main lobby on the ground floor (the pair on the
    C-wing side) will be out of service on Thursday 4 June from 07:00 to 11:00
    for rope replacement. The lift between the lobby and the B corridor keeps
    running, and the D-wing lifts are not affected either.

    Building Services
  relevant: true
  hard: [E1-P1, E1-S1]
  window: [2026-06-04 07:00, 2026-06-04 11:00]
- id: t14-u08
  map: utm
  category: end
  language: en
  send_time: 2026-06-04 10:30
  subject: "Update: one lobby lift back"
  text: |
    Update on the lobby lifts: lift P1 is back in service as of 10:30.
    Lift S1 still needs a final load test and stays off until 14:00 today.
  relevant: true
  before: [t14-u07]
  lifted: [E1-P1]
  hard: [E1-S1]
  window: [2026-06-04 10:30, 2026-06-04 14:00]
- id: t14-u09
  map: utm
  category: foreign
  language: en
  send_time: 2026-06-03 12:00
  subject: "Student Center cafeteria closed on Saturday"
  text: |
    The cafeteria on the ground floor of the Student Center will be closed on
    Saturday 6 June for a kitchen inspection. Canteen 1 keeps its normal hours.
  relevant: false
- id: t14-u10
  map: utm
  category: foreign
  language: zh
  send_time: 2026-06-02 17:40
  subject: 物质学院二楼走廊打蜡
  text: |
    物质学院（SPST）大楼二楼走廊6月3日晚19:00-23:00打蜡，请勿通行，给大家带来不便敬请谅解。
    物质学院综合办
  relevant: false
- id: t14-u11
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-06-05 08:10
  subject: 二楼B区教室地面清洗
  text: |
    今天保洁对E1b二楼所有教室（1B-201、1B-203、1B-205、1B-207）进行地面清洗，下午3点前完成，完成前教室请勿进入。
    1B-209 VIP会议室不清洗，正常使用。
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]
  window: [2026-06-05 08:10, 2026-06-05 15:00]
- id: t14-u12
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-06-02 12:30
  subject: "Reminder：lab safety training 本周五"
  text: |
    Reminder：本周五（6/5）14:00 lab safety training @ 1D-201 会议室，
    请各课题组派一名同学参加，签到 required。
  relevant: false
- id: t14-u13
  map: utm
  category: maintenance
  language: en
  send_time: 2026-06-03 11:05
  subject: "Re: Re: water leak in 1B-106 / 1B-108"
  text: |
    Update (Wednesday): leaking is now only in 1B-108. 1B-106 is dry and open
    again, Fujing can use it. 1B-108 keep closed until plumber finish the pipe,
    maybe Friday, we will inform.

    > On Mon, 1 Jun 2026, Facility wrote:
    > Please everybody avoid room 1B-106 and 1B-108, water come from ceiling.
    > Buckets on floor.
  relevant: true
  hard: [E1b-F1-05]
  lifted: [E1b-F1-04]
  window: [2026-06-03 11:05, open]
- id: t14-u14
  map: utm
  category: renovation
  language: mixed
  send_time: 2026-06-02 13:00
  subject: 【施工通知】E1c 一楼教室 renovation
  text: |
    【施工通知】
    E1c 一楼 1A-101 ~ 1A-105 教室 renovation（换地板 + 刷墙），6月8日（周一）起至6月19日（周五）封闭，工期内禁止进入。
    Classes are moved to 1A-201 ~ 1A-205 upstairs.
    基建处
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03, E1c-F1-07]
  window: [2026-06-08 00:00, 2026-06-19 23:59]
- id: t14-u15
  map: utm
  category: renovation
  language: zh
  send_time: 2026-06-04 10:00
  subject: 更正：E1c一楼施工范围
  text: |
    更正：1A-104 不在本次施工范围内，6月8日至19日照常使用；1A-101、1A-103、1A-105 按原计划封闭。
    基建处
  relevant: true
  before: [t14-u14]
  lifted: [E1c-F1-07]
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03]
  window: [2026-06-08 00:00, 2026-06-19 23:59]
- id: t14-u16
  map: utm
  category: weather
  language: en
  send_time: 2026-06-04 07:30
  subject: "Weather alert: heavy rain this afternoon"
  text: |
    Heavy rain and strong wind are forecast for this afternoon, 13:00-20:00.
    The paths around the building will be flooded in places. Please avoid
    sending robots or carts outdoors during that period if at all possible;
    indoor routes between the wings are fine.
  relevant: true
  soft: [outside]
  window: [2026-06-04 13:00, 2026-06-04 20:00]
- id: t14-u17
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-06-03 17:00
  subject: "Grillabend am Freitag"
  text: |
    Hallo zusammen,

    am Freitag um 18 Uhr treffen wir uns vor dem Haupteingang und gehen dann
    gemeinsam zum Grillabend an der Mensa. Bitte bis Donnerstag bei Katrin
    Schoeller anmelden.

    Bis dann!
  relevant: false
- id: t14-u18
  map: utm
  category: time
  language: mixed
  send_time: 2026-06-01 14:20
  subject: 1C-101 报告厅 exam setup
  text: |
    1C-101 报告厅布置考场 exam setup：
    6/2（Tue）和 6/4（Thu）8:00-10:00，以及 6/6（Sat）13:00-15:00 封闭，no entry。
    其余时间正常开放。
    教务处
  relevant: true
  hard: [E1a-F1-01]
  window: [2026-06-02 08:00, 2026-06-06 15:00]
  windows: [[2026-06-02 08:00, 2026-06-02 10:00], [2026-06-04 08:00, 2026-06-04 10:00], [2026-06-06 13:00, 2026-06-06 15:00]]
- id: t14-u19
  map: utm
  category: service
  language: zh
  send_time: 2026-06-02 08:00
  subject: 快递代收点调整
  text: |
    自6月2日起，E1楼快递统一放在一楼大厅的快递柜，请勿再寄放到1B-102。取件码会短信通知。
    收发室
  relevant: false
- id: t14-u20
  map: utm
  category: end
  language: mixed
  send_time: 2026-06-05 16:00
  subject: 1B-108 漏水 fixed
  text: |
    1B-108 漏水 fixed ✅
    水管已更换，房间也清理干净了，reopened from now.
  relevant: true
  before: [t14-u13]
  lifted: [E1b-F1-05]
- id: t14-u21
  map: utm
  category: service
  language: en
  send_time: 2026-06-04 13:10
  subject: "Lost & found"
  text: |
    A black umbrella and a USB stick were found in classroom 1B-203 yesterday.
    Please collect them at the reception desk in the ground-floor lobby.
  relevant: false
- id: t14-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-06-01 09:10
  subject: "Meeting room 1B-103 closed Tuesday afternoon"
  text: |
    Meeting room 1B-103 (ground floor, sector B) is closed on Tuesday 2 June
    from 13:00 to 17:00 while the new video-conferencing system is installed.
    Meetings booked in that slot have been moved to 2B-203.

    Office Management
  relevant: true
  hard: [SBb-F1-03]
  window: [2026-06-02 13:00, 2026-06-02 17:00]
- id: t14-d02
  map: demo
  category: crowd
  language: de
  send_time: 2026-06-01 13:00
  subject: "Besuchergruppe in der Eingangshalle am Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Mittwoch, 3. Juni, empfangen wir von 9:30 bis 11:00 Uhr eine
    Besuchergruppe aus Stuttgart in der Eingangshalle (1B-100). Die Halle bleibt
    offen, wird aber voll sein. Bitte meiden Sie die Halle nach Möglichkeit; der
    Seiteneingang im Sektor C ist frei.

    Beste Grüße
    Sekretariat
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2026-06-03 09:30, 2026-06-03 11:00]
- id: t14-d03
  map: demo
  category: vertical
  language: de
  send_time: 2026-06-02 10:00
  subject: "Wartung Aufzug 2 am Donnerstag"
  text: |
    Aufzug 2 wird am Donnerstag, 4. Juni, von 8 bis 16 Uhr gewartet und steht in
    dieser Zeit auf beiden Etagen nicht zur Verfügung. Aufzug 1 fährt normal.

    Haustechnik
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2026-06-04 08:00, 2026-06-04 16:00]
- id: t14-d04
  map: demo
  category: end
  language: de
  send_time: 2026-06-04 13:15
  subject: "Aufzug 2 wieder in Betrieb"
  text: |
    Die Wartung wurde früher abgeschlossen: Aufzug 2 ist seit 13:10 Uhr wieder
    in Betrieb.

    Haustechnik
  relevant: true
  before: [t14-d03]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t14-d05
  map: demo
  category: network
  language: en
  send_time: 2026-06-02 11:30
  subject: "Wireless interference experiment - Wi-Fi unreliable in sector C upstairs"
  text: |
    Hi all,

    the networking lab (2C-202) will run a wireless interference experiment on
    Wednesday 3 June, 10:00-15:00. During the experiment Wi-Fi in sector C of
    the second floor will be unreliable. The lab itself is open as usual, and
    sector C downstairs is not affected.

    Networking Lab
  relevant: true
  soft: [SBc-F2]
  window: [2026-06-03 10:00, 2026-06-03 15:00]
- id: t14-d06
  map: demo
  category: cleaning
  language: en
  send_time: 2026-06-01 14:00
  subject: "Floor waxing tonight - A-sector corridor, ground floor"
  text: |
    Floor waxing of the A-sector main corridor on the ground floor tonight from
    20:00 until 2 am. Do not walk or drive on the floor during this time.
    The A-sector corridor upstairs is not being waxed.

    Cleaning Services
  relevant: true
  hard: [SBa-F1-COR]
  window: [2026-06-01 20:00, 2026-06-02 02:00]
- id: t14-d07
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-06-02 12:00
  subject: "Reading group this Thursday"
  text: |
    Lena Hoffmann's reading group meets on Thursday 4 June at 16:00 in meeting
    room 1A-103. This week: Probabilistic Robotics, chapter 7. Snacks welcome!
  relevant: false
- id: t14-d08
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-06-03 15:00
  subject: 厨房翻新 kitchen refurbishment
  text: |
    各位同事：
    一楼C区的厨房（1C-108）从6月8日（周一）起翻新 refurbishment，until further notice，期间不能使用。
    咖啡机临时放在 1A-103 会议室，可以去那里取咖啡。
  relevant: true
  hard: [SBc-F1-08]
  window: [2026-06-08 00:00, open]
- id: t14-d09
  map: demo
  category: security
  language: mixed
  send_time: 2026-06-02 17:30
  subject: "Security notice：服务器机房门禁升级"
  text: |
    Security notice：
    二楼服务器机房 2B-290 门禁系统升级，6月4日（周四）全天禁止进入。
    由于机房只能经过 2B-201 办公室进出，2B-201 当天也不开放。
    Thanks for your cooperation.
  relevant: true
  hard: [SBb-F2-UT, SBb-F2-01]
  window: [2026-06-04 00:00, 2026-06-04 23:59]
- id: t14-d10
  map: demo
  category: crowd
  language: en
  send_time: 2026-06-02 09:00
  subject: "Robotics lab open house - Friday"
  text: |
    Robotics lab open house on Friday 5 June, 15:00-18:00, in 1C-102. We expect
    many guests in the C-sector corridor on the ground floor. Nothing is closed,
    but delivery robots are kindly asked to stay away from the corridor and the
    lab during the event.
  relevant: true
  soft: [SBc-F1-COR, SBc-F1-02]
  window: [2026-06-05 15:00, 2026-06-05 18:00]
- id: t14-d11
  map: demo
  category: foreign
  language: de
  send_time: 2026-06-03 09:00
  subject: "Mensa im Gebäude SA am Freitag geschlossen"
  text: |
    Die Mensa im Nachbargebäude SA bleibt am Freitag, 5. Juni, wegen einer
    Hygienekontrolle geschlossen. Gebäude SB ist nicht betroffen.
  relevant: false
- id: t14-d12
  map: demo
  category: weather
  language: en
  send_time: 2026-06-03 10:00
  subject: "Storm warning Thursday evening - outdoor areas closed"
  text: |
    Storm warning for Thursday 4 June: all outdoor areas around the building are
    closed from 17:00 to 23:00. Please use the indoor connections between the
    sectors.
  relevant: true
  hard: [outside]
  window: [2026-06-04 17:00, 2026-06-04 23:00]
- id: t14-d13
  map: demo
  category: vertical
  language: de
  send_time: 2026-06-03 11:00
  subject: "Treppenhaus Sektor A gesperrt (8. Juni)"
  text: |
    Das Treppenhaus im Sektor A (Erdgeschoss und 1. OG) wird am Montag, 8. Juni,
    von 7 bis 15 Uhr neu gestrichen und ist in dieser Zeit gesperrt. Das
    Treppenhaus im Sektor C bleibt offen.
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  window: [2026-06-08 07:00, 2026-06-08 15:00]
- id: t14-d14
  map: demo
  category: closure
  language: en
  send_time: 2026-06-02 14:30
  subject: "Office clearance Wednesday afternoon"
  text: |
    Ravi Menon's upstairs office is being cleared out on Wednesday afternoon
    (3 June, 13:00-17:00) before his move. Please do not enter the office. The
    removal boxes will be stacked along the corridor wall in front of it, so
    the corridor will be narrow there - please avoid it if you can.
  relevant: true
  hard: [SBb-F2-08]
  soft: [SBb-F2-COR]
  window: [2026-06-03 13:00, 2026-06-03 17:00]
- id: t14-d15
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-06-01 08:00
  subject: "Erinnerung: Passwortänderung"
  text: |
    Bitte ändern Sie Ihr Passwort im Uni-Portal bis zum 15. Juni. Das WLAN ist
    davon nicht betroffen.

    IT-Service
  relevant: false
- id: t14-d16
  map: demo
  category: maintenance
  language: mixed
  send_time: 2026-06-02 09:40
  subject: 维修通知 Maintenance notice
  text: |
    维修通知 Maintenance notice：
    今天下午 2点-4点，一楼两个卫生间（1A-105 在A区楼梯旁边，1C-104 在C区）水管维修，暂停使用。
    二楼卫生间正常 open。
  relevant: true
  hard: [SBa-F1-05, SBc-F1-04]
  window: [2026-06-02 14:00, 2026-06-02 16:00]
- id: t14-d17
  map: demo
  category: end
  language: zh
  send_time: 2026-06-02 15:30
  subject: 卫生间维修进度
  text: |
    1A-105 卫生间已修好，恢复使用；
    1C-104 还在等配件，预计明天中午12点前修好，期间继续停用。
  relevant: true
  before: [t14-d16]
  lifted: [SBa-F1-05]
  hard: [SBc-F1-04]
  window: [2026-06-02 15:30, 2026-06-03 12:00]
- id: t14-d18
  map: demo
  category: time
  language: en
  send_time: 2026-06-04 09:00
  subject: "Correction: storm closure starts at 15:00"
  text: |
    Correction to yesterday's storm notice: the closure of the outdoor areas
    starts at 15:00 today, not at 17:00. It still ends at 23:00.
  relevant: true
  before: [t14-d12]
  hard: [outside]
  window: [2026-06-04 15:00, 2026-06-04 23:00]
- id: t14-d19
  map: demo
  category: service
  language: de
  send_time: 2026-06-01 10:30
  subject: "Neue Parkausweise abholen"
  text: |
    Die neuen Parkausweise für das Sommersemester liegen ab Dienstag am Empfang
    in der Eingangshalle zum Abholen bereit. Bitte Dienstausweis mitbringen.
  relevant: false
- id: t14-d20
  map: demo
  category: negative
  language: en
  send_time: 2026-06-02 16:00
  subject: "Fire alarm TEST Wednesday 10:00-10:30 (no evacuation)"
  text: |
    On Wednesday 3 June between 10:00 and 10:30 the fire alarm sirens in sector A
    on both floors will sound several times. This is a test only: there is no
    evacuation, and all corridors, rooms and lifts stay in normal use.
  relevant: false
- id: t14-d21
  map: demo
  category: security
  language: en
  send_time: 2026-06-03 08:30
  subject: "Fire drill Thursday 11:00"
  text: |
    Fire drill on Thursday 4 June at 11:00.

    All occupants of the second floor will leave through the stairwell in
    sector C and then along the C-sector corridor on the ground floor to the
    east exit. From 11:00 to 11:20 robots are kindly asked to keep clear of
    this evacuation route (the C stairwell and the C corridor downstairs).
    Both lifts will be stopped during the drill, 11:00-11:20.

    Safety Officer
  relevant: true
  hard: [elevators]
  soft: [SB-STC-F1, SB-STC-F2, SBc-F1-COR]
  window: [2026-06-04 11:00, 2026-06-04 11:20]
- id: t14-d22
  map: demo
  category: end
  language: de
  send_time: 2026-06-04 16:00
  subject: "Zugangskontrolle Serverraum - Stand"
  text: |
    Die Arbeiten an der Zugangskontrolle sind fast fertig: Büro 2B-201 ist ab
    sofort wieder zugänglich. Der Serverraum 2B-290 bleibt bis Freitag, 5. Juni,
    12 Uhr gesperrt.
  relevant: true
  before: [t14-d09]
  lifted: [SBb-F2-01]
  hard: [SBb-F2-UT]
  window: [2026-06-04 16:00, 2026-06-05 12:00]
- id: t14-d23
  map: demo
  category: closure
  language: en
  send_time: 2026-06-01 16:00
  subject: "Carpet replacement - sector B, second floor, this weekend"
  text: |
    Carpet replacement in sector B on the second floor from Saturday 6 June
    08:00 to Sunday 7 June 20:00. The whole B sector upstairs - corridor,
    offices, meeting room 2B-203 and the lift landings - is closed. The lifts
    will not stop on the second floor during this time.
  relevant: true
  hard: [SBb-F2]
  window: [2026-06-06 08:00, 2026-06-07 20:00]
- id: t14-d24
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-06-03 09:30
  subject: 人事处通知
  text: |
    6月份工资条已发放至个人邮箱，如有疑问请联系人事处。
  relevant: false
- id: t14-d25
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-06-04 09:45
  subject: farewell party 🎉
  text: |
    🎉🎉 Mei Chen 下周回国啦～
    今天下午4点在 2A-203 会议室 farewell party 🍰🥤
    欢迎大家来玩！
  relevant: false
- id: t14-d26
  map: demo
  category: renovation
  language: en
  send_time: 2026-06-03 14:00
  subject: "Update: weekend carpet works, sector B upstairs - smaller area"
  text: |
    Update on the weekend carpet works in sector B on the second floor: after
    the final survey, only the B-sector corridor and the offices 2B-201 to
    2B-204 get new carpet. All other rooms of sector B upstairs stay open.
    Dates and times are unchanged (Saturday 08:00 - Sunday 20:00).
  relevant: true
  before: [t14-d23]
  hard: [SBb-F2-COR, SBb-F2-01, SBb-F2-02, SBb-F2-03, SBb-F2-04]
  lifted: [SB-E1-F2, SB-E2-F2, SBb-F2-UT, SBb-F2-05, SBb-F2-06, SBb-F2-07, SBb-F2-08, SBb-F2-09]
  window: [2026-06-06 08:00, 2026-06-07 20:00]
- id: t14-d27
  map: demo
  category: maintenance
  language: zh
  send_time: 2026-06-04 11:00
  subject: 停电检修通知
  text: |
    停电检修通知：
    6月6日（周六）7:00-13:00 二楼全层停电检修，整层封闭，电梯只停一楼。
    一楼正常使用。
    物业
  relevant: true
  hard: [SB-F2]
  window: [2026-06-06 07:00, 2026-06-06 13:00]
- id: t14-d28
  map: demo
  category: closure
  language: mixed
  send_time: 2026-06-03 16:20
  subject: ⚠️ Laser experiment 激光实验
  text: |
    ⚠️ Laser experiment 激光实验
    明天（6/4）9:00-12:00 在二楼C区的 HRI lab（2C-206）进行，实验室门会锁上，禁止进入。
    C区走廊和其他房间不受影响。
  relevant: true
  hard: [SBc-F2-06]
  window: [2026-06-04 09:00, 2026-06-04 12:00]
- id: t14-d29
  map: demo
  category: renovation
  language: de
  send_time: 2026-06-04 08:20
  subject: "Malerarbeiten im Büro 2A-204"
  text: |
    Liebe Kolleg*innen,

    das Büro von Clara Dubois (2A-204) wird am Dienstag, 9. Juni, zwischen 8 und
    14 Uhr gestrichen. Bitte in dieser Zeit nichts dorthin liefern; Post bitte
    bei Hana Novak in 2A-201 abgeben.

    Danke!
  relevant: true
  hard: [SBa-F2-04]
  window: [2026-06-09 08:00, 2026-06-09 14:00]
- id: t14-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-06-01 10:00
  subject: 报告厅考试使用通知
  text: |
    报告厅（E1a-F1-01，363座）6月3日（周三）用作期末考试考场。
    考试时段 8:30-11:30、13:30-16:30 禁止无关人员及机器人进入，中午可正常进出取物。
    教务处
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  window: [2026-06-03 08:30, 2026-06-03 16:30]
  windows: [[2026-06-03 08:30, 2026-06-03 11:30], [2026-06-03 13:30, 2026-06-03 16:30]]
- id: t14-c02
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-06-01 16:00
  subject: 开水间清洗
  text: |
    明天下午两点到四点E2微型教室那边的开水间清洗消毒暂停使用
  relevant: true
  hard: ["-1"]
  window: [2026-06-02 14:00, 2026-06-02 16:00]
- id: t14-c03
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-06-02 19:00
  subject: 机器人社团例会
  text: |
    机器人社团本周四晚7点在 E2-F1-09 微型教室开例会，欢迎新成员参加！
  relevant: false
- id: t14-c04
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-06-03 09:30
  subject: 【HVAC retrofit】干实验室通风系统改造
  text: |
    【HVAC retrofit 通风系统改造】
    E1d-F1-03、E1d-F1-04、E1d-F1-05、E1d-F1-06 四间测试实验研究室（干）将于 6月8日 8:00 至 6月12日 18:00 进行通风管道改造，施工期间禁止进入。
    湿实验室 E1d-F1-13 / E1d-F1-14 不受影响，正常使用。
    Facility Office 设施办
  relevant: true
  hard: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）, E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  window: [2026-06-08 08:00, 2026-06-12 18:00]
- id: t14-c05
  map: cad
  category: crowd
  language: zh
  send_time: 2026-06-02 10:00
  subject: 毕业答辩期间请绕行大厅
  text: |
    6月4日（周四）14:00-16:00 报告厅举行本科毕业答辩，报告厅外的一楼大厅会有较多同学候场。
    请机器人尽量绕行大厅；答辩期间报告厅内请勿进入。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  soft: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2026-06-04 14:00, 2026-06-04 16:00]
- id: t14-c06
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-06-02 18:00
  subject: D区卫生间管道疏通
  text: |
    明天（6月3日）上午9点到11点，D区办公室（E1d-F1-08 ~ E1d-F1-12）附近的男卫生间和女卫生间进行管道疏通，暂停使用。
    请使用 E1b 或 E1c 那边的卫生间。
  relevant: true
  hard: ["-73", "-35"]
  window: [2026-06-03 09:00, 2026-06-03 11:00]
- id: t14-c07
  map: cad
  category: end
  language: zh
  send_time: 2026-06-10 17:00
  subject: 通风改造进度
  text: |
    通风改造进度：E1d-F1-03、E1d-F1-04 已完工，即日起恢复使用；
    E1d-F1-05、E1d-F1-06 继续施工至6月12日18:00。
  relevant: true
  before: [t14-c04]
  lifted: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）]
  hard: [E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  window: [2026-06-10 17:00, 2026-06-12 18:00]
- id: t14-c08
  map: cad
  category: network
  language: zh
  send_time: 2026-06-02 14:00
  subject: 网络中心：E2无线AP更换
  text: |
    网络中心通知：6月3日（周三）9:00-12:00 更换 E2-F1-13 到 E2-F1-17 这几间房的无线AP，
    期间这几间房 Wi-Fi 时断时续，有线网络不受影响。
  relevant: true
  soft: [E2-F1-13 微型教室, E2-F1-14 微型教室, E2-F1-15 空调机房, E2-F1-16 微型教室, E2-F1-17 微型教室]
  window: [2026-06-03 09:00, 2026-06-03 12:00]
- id: t14-c09
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-06-01 09:00
  subject: 【教务 Academic Affairs】final exam schedule
  text: |
    【教务 Academic Affairs】
    2025-2026 春季学期 final exam schedule 已发布，请登录教务系统查看考场安排。
  relevant: false
- id: t14-c10
  map: cad
  category: foreign
  language: zh
  send_time: 2026-06-03 14:30
  subject: 创艺学院报告厅布展
  text: |
    创艺学院B楼一层报告厅6月5日全天封闭布展，请勿入内。
  relevant: false
- id: t14-c11
  map: cad
  category: closure
  language: en
  send_time: 2026-06-02 17:00
  subject: "teaching lab closed tomorrow morning"
  text: |
    Teaching lab E1c-F1-05 and E1c-F1-06 is closed tomorrow 9 to 12 o'clock
    because chemical spill cleaning, please no entering. Lab E1c-F1-08 still
    open for class as normal.
  relevant: true
  hard: [E1c-F1-05 教学实验室, E1c-F1-06 教学实验室]
  window: [2026-06-03 09:00, 2026-06-03 12:00]
- id: t14-c12
  map: cad
  category: security
  language: mixed
  send_time: 2026-06-02 17:45
  subject: 保卫处 Security：门禁故障
  text: |
    保卫处 Security：
    E1b-F1-07 理论与计算研究室门禁故障，为安全起见，今天18:00起锁闭，until the repair is done，请勿进入。
  relevant: true
  hard: [E1b-F1-07 理论与计算研究室]
  window: [2026-06-02 18:00, open]
- id: t14-c13
  map: cad
  category: end
  language: zh
  send_time: 2026-06-05 10:30
  subject: 门禁已修复
  text: |
    E1b-F1-07 门禁已修复，恢复正常使用。
    保卫处
  relevant: true
  before: [t14-c12]
  lifted: [E1b-F1-07 理论与计算研究室]
- id: t14-c14
  map: cad
  category: weather
  language: zh
  send_time: 2026-06-02 14:30
  subject: 台风期间阳台关闭
  text: |
    受台风影响，E1b 一楼阳台自今天18:00起关闭，至另行通知。请勿在阳台停留或放置物品。
  relevant: true
  hard: [阳台]
  window: [2026-06-02 18:00, open]
- id: t14-c15
  map: cad
  category: end
  language: mixed
  send_time: 2026-06-04 08:00
  subject: 阳台 reopened
  text: |
    台风已过境 ☀️ 阳台 reopened，即日起恢复开放。
  relevant: true
  before: [t14-c14]
  lifted: [阳台]
- id: t14-c16
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-06-01 15:00
  subject: 会议室预约已满
  text: |
    6月3日下午D区会议室召开学院党委会议，会议室当天已约满，请勿再预约。
  relevant: false
- id: t14-c17
  map: cad
  category: crowd
  language: zh
  send_time: 2026-06-04 10:30
  subject: 🎓 毕业纪念品发放
  text: |
    🎓🎁 毕业纪念品发放
    今天 12:00-13:30
    领取地点：E2-F1-04 微型教室
    排队估计会一直排到 E2 电梯门厅 😂
    大家错峰来领哈～
    送餐/送货的机器人小车麻烦绕开门厅 🙏🙏
  relevant: true
  soft: [电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2026-06-04 12:00, 2026-06-04 13:30]
- id: t14-c18
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-06-03 16:00
  subject: 空调机房检修
  text: |
    6月4日（周四）9:00-15:00 E1d-F1-02 空调机房检修，机房内禁止入内。
    检修期间D区会议室空调会停两小时，但会议室可正常使用。
  relevant: true
  hard: [E1d-F1-02 空调机房]
  window: [2026-06-04 09:00, 2026-06-04 15:00]
- id: t14-c19
  map: cad
  category: time
  language: mixed
  send_time: 2026-06-01 12:00
  subject: 淋浴间 cleaning schedule
  text: |
    淋浴间 cleaning schedule：
    本周二（6/2）和周四（6/4）早上 7:00-8:00 深度清洁，这两个时段关闭，其余时间 open as usual。
  relevant: true
  hard: [淋浴]
  window: [2026-06-02 07:00, 2026-06-04 08:00]
  windows: [[2026-06-02 07:00, 2026-06-02 08:00], [2026-06-04 07:00, 2026-06-04 08:00]]
- id: t14-c20
  map: cad
  category: end
  language: mixed
  send_time: 2026-06-03 11:45
  subject: "Update：报告厅下午开放"
  text: |
    Update：上午考试已结束，下午的考试 moved to E2 微型教室，报告厅下午不再封闭，open from now。
  relevant: true
  before: [t14-c01]
  lifted: [E1a-F1-01 报告厅（363人）]
- id: t14-c21
  map: cad
  category: security
  language: zh
  send_time: 2026-06-04 09:00
  subject: 消防演练通知
  text: |
    消防演练通知：
    6月5日（周五）10:00-10:30 E2 区域进行消防演练，疏散路线经过通道 M1528 和 E2 电梯门厅，届时人员较多，请机器人避让。
    E1c 教学实验室及报告厅不参加演练，不受影响。
  relevant: true
  soft: [通道 M1528, 电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2026-06-05 10:00, 2026-06-05 10:30]
- id: t14-c22
  map: cad
  category: renovation
  language: zh
  send_time: 2026-06-03 13:00
  subject: 转发：E1b一楼粉刷墙面（更新）
  text: |
    转发更新：E1b-F1-12 这次不刷了，只封 E1b-F1-10 和 E1b-F1-11，时间不变（6月4日 8:00-18:00）。

    —— 原通知 ——
    E1b-F1-10、E1b-F1-11、E1b-F1-12 三间 6月4日 粉刷墙面，8:00-18:00 封闭，请勿进入。
  relevant: true
  hard: [E1b-F1-10, E1b-F1-11]
  window: [2026-06-04 08:00, 2026-06-04 18:00]
- id: t14-c23
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-06-02 11:20
  subject: "Printer out of toner"
  text: |
    The printer in office E1d-F1-08 is out of toner; new cartridges arrive on
    Thursday. Until then please print in the E1b office.
  relevant: false
- id: t14-c24
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-06-01 14:00
  subject: 研究生院：学业奖学金申请
  text: |
    研究生院通知：2026年度学业奖学金申请截止日期为6月15日，请登录研究生系统提交材料。
  relevant: false
- id: t14-c25
  map: cad
  category: negative
  language: zh
  send_time: 2026-06-03 17:30
  subject: E1b一楼灯具更换（不影响通行）
  text: |
    6月4日晚19:00-21:00 E1b 一楼理论与计算研究室门口走廊的灯具更换，施工只在吊顶上方进行，
    不设围挡，走廊及各研究室正常通行，不受影响。
  relevant: false
