# Dev split: written without reading the rules; the rules are tuned on it.
# Third independent set (notices2): written blind, from the map files only.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: e-w2-p01
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 08:40
  subject: B区一楼单号教室墙面翻新
  text: |
    各位老师、同学：
    因暑期维修安排，信息学院1B-103到1B-107的单号教室将于7月8日（周二）至7月11日（周五）每天8:00-18:00进行墙面翻新及刷漆，施工期间教室封闭，禁止入内。
    B区一楼主走廊正常通行，1B-101、1B-109不受影响。
    如有借用需求请联系教务办。
    后勤保障部
  relevant: true
  hard: [E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2025-07-08 08:00, 2025-07-11 18:00]
- id: e-w2-p02
  map: paper
  category: cleaning
  language: en
  send_time: 2025-07-10 16:05
  subject: Floor waxing – D sector, 2nd floor, Saturday night
  text: |
    Dear colleagues,
    the cleaning contractor will strip and re-wax the floors of all corridors of the D sector on the second floor
    from Saturday 12 July, 20:00 until Sunday 13 July, 06:00. The wax needs the whole night to cure;
    please do not walk (or drive carts/robots) on it. The D sector ground floor is not affected.
    Thanks, Facility Management
  relevant: true
  hard: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
  window: [2025-07-12 20:00, 2025-07-13 06:00]
- id: e-w2-p03
  map: paper
  category: crowd
  language: mixed
  send_time: 2025-07-09 11:20
  subject: 【招生开放日】Sat 7/12 一楼大厅
  text: |
    Hi all，本周六（7月12日）9:00-16:00 学院在E1一楼大厅举办本科招生开放日，预计有较多家长和学生。
    大厅不封闭，但人流量大，请大家 if possible 从C区主走廊绕行，谢谢配合～
    —— 学生事务中心
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-12 09:00, 2025-07-12 16:00]
- id: e-w2-p04
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-07 17:30
  subject: D区电梯年检通知
  text: |
    通知：7月9日（周三）9:00-17:00，D区（E1d）电梯厅的两部电梯（P3、P4号）进行年度安全检验，届时暂停使用。
    需要上下楼的同学请改乘B区或C区电梯。给大家带来不便，敬请谅解。
    物业服务中心
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-09 09:00, 2025-07-09 17:00]
- id: e-w2-p05
  map: paper
  category: end
  language: zh
  send_time: 2025-07-09 15:30
  subject: 【更新】D区电梯年检进度
  text: |
    更新：D区P3号电梯已检验合格，现已恢复运行。
    P4号电梯检验中发现门机需要调整，将继续停用至明天（7月10日）中午12点。请大家继续改乘其他电梯。
  relevant: true
  before: [e-w2-p04]
  lifted: [E2-P3]
  hard: [E2-P4]
  window: [2025-07-09 15:30, 2025-07-10 12:00]
- id: e-w2-p06
  map: paper
  category: network
  language: en
  send_time: 2025-07-07 10:12
  subject: "[IT] Wireless AP replacement in the Mars Lab rooms"
  text: |
    Hello,
    on Tuesday 8 July between 14:00 and 17:00 the IT office will replace the wireless access points in the Mars Lab rooms
    (1D-105 on the ground floor and 1D-205 upstairs). There will be no Wi-Fi coverage in these two rooms during the work;
    wired ports are not affected. The rest of the D sector keeps its Wi-Fi.
    Best, SIST IT Support
  relevant: true
  soft: [E1d-F1-13, E1d-F2-13]
  window: [2025-07-08 14:00, 2025-07-08 17:00]
- id: e-w2-p07
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-08 09:00
  subject: 学术报告：多机器人协同定位
  text: |
    报告题目：多机器人协同定位中的不确定性建模
    报告人：王磊 博士（苏黎世联邦理工学院）
    时间：2025年7月10日（周四）14:00-15:30
    地点：1B-109 VIP会议室
    欢迎感兴趣的师生参加！
  relevant: false
- id: e-w2-p08
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-07 07:30
  subject: Canteen weekly menu 7–11 July
  text: |
    This week at Canteen No.2:
    Mon – braised pork, tomato egg noodles; Tue – Sichuan hotpot day; Wed – vegetarian buffet;
    Thu – dumplings; Fri – western set (pasta / grilled chicken). The 2nd floor window is closed for summer.
    Enjoy your meal!
  relevant: false
- id: e-w2-p09
  map: paper
  category: security
  language: mixed
  send_time: 2025-07-10 12:00
  subject: 门禁系统升级 Access control upgrade（C区二楼）
  text: |
    安保处通知 / Security Office:
    7月10日（周四）22:00 至 7月11日（周五）06:00，C区二楼 1A-201 至 1A-211 的单号房间进行门禁系统升级。
    升级期间上述房间门锁全部锁闭，任何人员及设备 must NOT enter. 双号房间（1A-204/206/208）正常。
    如遇紧急情况请拨打安保值班电话 6688。
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03, E1c-F2-04, E1c-F2-05, E1c-F2-06]
  window: [2025-07-10 22:00, 2025-07-11 06:00]
- id: e-w2-p10
  map: paper
  category: weather
  language: zh
  send_time: 2025-07-10 17:45
  subject: 台风“丹娜丝”防御通知
  text: |
    【紧急】受台风影响，上海中心气象台已发布台风橙色预警。
    即日18:00起，学院室外区域暂停一切户外活动，室外配送机器人一律停在室内；B区一、二楼阳台门上锁，禁止进入阳台。
    解除时间另行通知。请各实验室关好门窗。
  relevant: true
  hard: [outside, E1b-F1-BAL, E1b-F2-BAL]
  window: [2025-07-10 18:00, open]
- id: e-w2-p11
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-08 08:15
  subject: "Reminder: your SIST account password expires soon"
  text: |
    Dear user, your SIST domain password will expire in 7 days. Please change it at https://passport.example.edu
    before 15 July to avoid losing access to email and VPN. IT staff will never ask for your password.
  relevant: false
- id: e-w2-p12
  map: paper
  category: security
  language: en
  send_time: 2025-07-08 15:00
  subject: Fire drill – Wednesday 9 July, 10:00
  text: |
    A building-wide fire drill will be held on Wednesday, 9 July, starting at 10:00 (approx. 30 minutes).
    When the alarm sounds, leave via the nearest staircase. Elevators will be switched to fire mode and must not be
    used from 10:00 to 10:30. The assembly point is the square in front of the library.
    Safety Committee
  relevant: true
  hard: [elevators]
  window: [2025-07-09 10:00, 2025-07-09 10:30]
- id: e-w2-p13
  map: paper
  category: maintenance
  language: zh
  send_time: 2025-07-07 14:20
  subject: D区会议室空调检修
  text: |
    各位好，
    7月8日（周二）13:00-17:30 维修班组将对D区一楼1D-101、二楼1D-201两间会议室的空调进行检修，期间会议室锁闭，请勿预约。
    维修工具和配件暂存在1D-104门口登记处领取/归还，不影响D区走廊通行。
  relevant: true
  hard: [E1d-F1-07, E1d-F2-07]
  window: [2025-07-08 13:00, 2025-07-08 17:30]
- id: e-w2-p14
  map: paper
  category: foreign
  language: en
  send_time: 2025-07-09 09:30
  subject: E1 3rd floor closed for renovation
  text: |
    Please note that the entire 3rd floor of building E1 (rooms 1A-3xx to 1D-3xx) is closed for renovation from
    14 July to 29 August. Affected groups have been informed individually. Ground floor and 2nd floor stay open as usual.
  relevant: false
- id: e-w2-p15
  map: paper
  category: renovation
  language: mixed
  send_time: 2025-07-07 09:10
  subject: SIST Weekly 第27期 | 本周要闻
  text: |
    SIST Weekly · 第27期
    1）【讲座】7月11日（周五）15:00，1D-201会议室，Prof. Lee: "Learning-based SLAM"，欢迎参加。
    2）【施工】7月8日（周二）8:00-18:00，B区二楼阳台做防水，全天封闭，请勿进入。
    3）【生活】E1b一楼淋浴间热水器更换，7月9日全天无热水。
    4）【招聘】助教岗位开放申请，截止7月20日。
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-07-08 08:00, 2025-07-08 18:00]
- id: e-w2-p16
  map: paper
  category: cleaning
  language: en
  send_time: 2025-07-07 11:00
  subject: Carpet cleaning in the VIP conference room 1B-109
  text: |
    Hi all, the carpet of the VIP conference room (1B-109, ground floor) will be shampooed on Wednesday 9 July
    from 08:00 to 12:00. The room is closed during that time and needs to dry; please keep out.
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-09 08:00, 2025-07-09 12:00]
- id: e-w2-p17
  map: paper
  category: time
  language: zh
  send_time: 2025-07-08 16:40
  subject: 改期：1B-109地毯清洗
  text: |
    更正：原定7月9日（周三）上午的1B-109 VIP会议室地毯清洗因设备原因改到7月10日（周四）8:00-12:00，周三会议室可正常使用。
    周四上午会议室封闭，请勿进入。
  relevant: true
  before: [e-w2-p16]
  hard: [E1b-F1-12]
  window: [2025-07-10 08:00, 2025-07-10 12:00]
- id: e-w2-p18
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 13:00
  subject: 地下停车场划线施工
  text: |
    校园地下停车场B2层于7月8日-7月9日重新划线，期间B2层暂停停车，请车主将车辆停放至B1层或地面停车场。
    保卫处
  relevant: false
- id: e-w2-p19
  map: paper
  category: service
  language: zh
  send_time: 2025-07-10 08:30
  subject: 快递集中领取点调整
  text: |
    同学们好～本周五（7/11）起，信息学院快递统一放在E1一楼大厅服务台，凭取件码领取，领取时间 9:00-18:00。
    原C区二楼的临时快递架撤除。没有其他区域调整哦。
  relevant: false
- id: e-w2-p20
  map: paper
  category: crowd
  language: zh
  send_time: 2025-07-09 17:00
  subject: 期末补考考场安排
  text: |
    7月11日（周五）8:30-11:30，1A-101、1A-103、1A-105三间教室作为补考考场，考试期间非考生不得进入考场。
    考场所在的C区一楼主走廊请大家保持安静，尽量绕行，勿在门口逗留。
    教务处
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02, E1c-F1-03]
  soft: [E1c-F1-COR-01]
  window: [2025-07-11 08:30, 2025-07-11 11:30]
- id: e-w2-p21
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-11 10:00
  subject: 2025-2026学年奖学金申请开始
  text: |
    2025-2026学年研究生学业奖学金申请现已开放，请于7月25日前在研究生系统中提交材料。
    咨询：研究生办公室 1B-102，工作日9:00-17:00。
  relevant: false
# ---------------------------------------------------------------- utm
- id: e-w2-u01
  map: utm
  category: closure
  language: en
  send_time: 2025-07-07 10:00
  subject: Restrooms C sector 2F out of order
  text: |
    Due to a burst pipe, both restrooms on the 2nd floor of the C sector are closed from now on until the repair is done.
    Please use the restrooms in the B sector on the same floor in the meantime.
    Sorry for the inconvenience – Building Services
  relevant: true
  hard: [E1c-F2-WR, E1c-F2-MR]
  window: [2025-07-07 10:00, open]
- id: e-w2-u02
  map: utm
  category: end
  language: zh
  send_time: 2025-07-09 14:10
  subject: C区二楼卫生间已恢复使用
  text: |
    C区二楼男女卫生间水管已修复，现恢复正常使用。感谢大家的耐心！
  relevant: true
  before: [e-w2-u01]
  lifted: [E1c-F2-WR, E1c-F2-MR]
- id: e-w2-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2025-07-10 09:00
  subject: 全楼电梯停运 – power maintenance this Sunday
  text: |
    Dear all / 各位老师同学：
    因配电房高压设备年度维护，本周日（7月13日）06:00-12:00 全楼所有电梯停运 (all elevators out of service)。
    请提前安排好实验设备的搬运。楼梯正常开放。
    物业 & Facility Office
  relevant: true
  hard: [elevators]
  window: [2025-07-13 06:00, 2025-07-13 12:00]
- id: e-w2-u04
  map: utm
  category: network
  language: zh
  send_time: 2025-07-08 17:20
  subject: B区二楼无线网络中断通知
  text: |
    信息中心通知：为更换B区二楼弱电间交换机，7月9日（周三）12:00-14:00 B区二楼全部区域无线网络（SIST-WiFi、eduroam）将中断，有线网络同时中断约10分钟。
    一楼及其他区域不受影响。
  relevant: true
  soft: [E1b-F2]
  window: [2025-07-09 12:00, 2025-07-09 14:00]
- id: e-w2-u05
  map: utm
  category: renovation
  language: en
  send_time: 2025-07-07 08:05
  subject: Lecture hall 1C-101 – ceiling works (7–18 July)
  text: |
    The ceiling of the lecture hall 1C-101 on the ground floor is being replaced from Monday 7 July, 08:00, until Friday
    18 July, 18:00. The hall is fenced off as a construction site – no entry. Lectures move to 1C-201 upstairs, which
    remains fully in use.
  relevant: true
  hard: [E1a-F1-01]
  window: [2025-07-07 08:00, 2025-07-18 18:00]
- id: e-w2-u06
  map: utm
  category: crowd
  language: zh
  send_time: 2025-07-08 10:30
  subject: 毕业合影安排
  text: |
    2025届毕业生合影定于7月10日（周四）14:00-15:30在E1二楼大厅进行，届时大厅人员较多，请过往师生及设备尽量绕行，感谢理解！
    拍照结束后请同学们带走个人物品。
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2025-07-10 14:00, 2025-07-10 15:30]
- id: e-w2-u07
  map: utm
  category: crowd
  language: mixed
  send_time: 2025-07-10 18:00
  subject: VIP visit Fri 11 July – 1B-209
  text: |
    明天（7月11日 周五）9:30-11:00 有领导来访 1B-209 VIP conference room。
    届时 1B-209 由保卫处设置警戒，no one may enter except the delegation；B区二楼走廊人员较多，请大家尽量 avoid，不要在走廊逗留。
    Thx!
  relevant: true
  hard: [E1b-F2-12]
  soft: [E1b-F2-COR-01, E1b-F2-COR-03]
  window: [2025-07-11 09:30, 2025-07-11 11:00]
- id: e-w2-u08
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-07 09:45
  subject: 关于2025年暑期休假安排的通知
  text: |
    各部门：根据学校安排，2025年暑期教职工集中休假时间为7月28日至8月22日，请各部门做好值班安排，并于7月18日前将值班表报人力资源处。
  relevant: false
- id: e-w2-u09
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-09 08:50
  subject: "Group seminar today 16:00, 1D-201"
  text: |
    Hi team, reminder: our weekly group seminar is today at 16:00 in the D sector meeting room 1D-201 (2F).
    Xu Ming will present his progress on LiDAR place recognition. Snacks provided :)
  relevant: false
- id: e-w2-u10
  map: utm
  category: cleaning
  language: zh
  send_time: 2025-07-08 12:00
  subject: C区一楼走廊打蜡
  text: |
    通知：7月9日（周三）21:00-23:30，保洁公司对C区一楼所有走廊进行打蜡养护，地面湿滑，期间禁止通行。
    一楼大厅不在打蜡范围内，正常通行。
  relevant: true
  hard: [E1c-F1-COR-01, E1c-F1-COR-02, E1c-F1-COR-03]
  window: [2025-07-09 21:00, 2025-07-09 23:30]
- id: e-w2-u11
  map: utm
  category: weather
  language: en
  send_time: 2025-07-08 13:40
  subject: Rainstorm warning this afternoon
  text: |
    The Shanghai Meteorological Service has issued a yellow rainstorm warning for this afternoon and evening.
    From 15:00 to 21:00 today all outdoor areas around SIST may be flooded – outdoor deliveries are suspended,
    robots and carts stay inside. Indoor areas are not affected.
  relevant: true
  hard: [outside]
  window: [2025-07-08 15:00, 2025-07-08 21:00]
- id: e-w2-u12
  map: utm
  category: maintenance
  language: mixed
  send_time: 2025-07-07 16:00
  subject: E1-S1 货梯保养
  text: |
    明天（7/8）9:00-11:30 C区的 E1-S1 号电梯进行季度保养，暂停使用。
    旁边的 E1-P1 客梯 not affected，正常运行，搬运小件物品请走 P1。
  relevant: true
  hard: [E1-S1]
  window: [2025-07-08 09:00, 2025-07-08 11:30]
- id: e-w2-u13
  map: utm
  category: foreign
  language: zh
  send_time: 2025-07-09 10:20
  subject: 图书馆闭馆通知
  text: |
    因消防系统改造，校图书馆将于7月12日至7月14日闭馆，期间暂停借还服务，自助还书机照常使用。
  relevant: false
- id: e-w2-u14
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-11 17:00
  subject: 暑期校车 shuttle bus timetable
  text: |
    From 14 July 暑期班车时刻调整：
    张江站 → 校园 7:40 / 8:20 / 9:00；校园 → 张江站 17:10 / 17:50 / 18:30。
    Weekend shuttle cancelled. 详见校园App。
  relevant: false
- id: e-w2-u15
  map: utm
  category: security
  language: en
  send_time: 2025-07-10 16:20
  subject: URGENT – rooms 1D-103.A to 1D-103.E closed
  text: |
    A suspicious unattended package was found near room 1D-103.C. Security has closed the whole office suite 1D-103
    (rooms 1D-103.A to 1D-103.E, ground floor) until further notice while police check the item.
    Do not enter these rooms. The D sector corridor stays open but please keep distance from the suite doors.
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2025-07-10 16:20, open]
- id: e-w2-u16
  map: utm
  category: end
  language: en
  send_time: 2025-07-10 19:05
  subject: "Update: 1D-103.A–C reopened"
  text: |
    Update from Security: the package turned out to be harmless. Rooms 1D-103.A, 1D-103.B and 1D-103.C are open again.
    1D-103.D and 1D-103.E stay closed until tomorrow 10:00 for cleaning of the area where the item was opened.
  relevant: true
  before: [e-w2-u15]
  lifted: [E1d-F1-08, E1d-F1-09, E1d-F1-10]
  hard: [E1d-F1-11, E1d-F1-12]
  window: [2025-07-10 19:05, 2025-07-11 10:00]
- id: e-w2-u17
  map: utm
  category: negative
  language: zh
  send_time: 2025-07-08 11:30
  subject: 辟谣：D区二楼未停电
  text: |
    今天群里有消息说E1d二楼要停电封闭，经物业核实，该消息不实。D区二楼所有房间和走廊今明两天均正常开放、正常供电，请大家放心。
  relevant: false
- id: e-w2-u18
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-07 15:15
  subject: ROS2 workshop @ robotics training lab 1A-106
  text: |
    机器人实训室（1A-106）本周四 19:00-21:00 举办 ROS2 入门 workshop，限 20 人，报名请扫码。
    活动在实训室内进行，不占用走廊。Bring your own laptop!
  relevant: false
# ---------------------------------------------------------------- demo
- id: e-w2-d01
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 11:00
  subject: Teekueche 1C-108 gesperrt
  text: |
    Liebe Kolleginnen und Kollegen,
    wegen eines Wasserschadens ist die Teeküche im C-Sektor (Raum 1C-108, Erdgeschoss) ab sofort bis auf Weiteres gesperrt.
    Bitte betreten Sie den Raum nicht. Kaffee gibt es vorübergehend im Besprechungsraum 1B-103.
    Viele Grüße, Haustechnik
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-07-07 11:00, open]
- id: e-w2-d02
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-07 08:30
  subject: Wartung Aufzug 2 heute Nachmittag
  text: |
    Hallo zusammen, heute (Mo 7.7.) von 14:00 bis 16:00 Uhr wird Aufzug 2 (SB-E2) gewartet und ist ausser Betrieb.
    Aufzug 1 faehrt normal. Danke fuer Ihr Verstaendnis!
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2025-07-07 14:00, 2025-07-07 16:00]
- id: e-w2-d03
  map: demo
  category: network
  language: de
  send_time: 2025-07-08 15:00
  subject: WLAN-Unterbrechung B-Sektor 2. OG (Nacht Mi/Do)
  text: |
    Wegen Umbauarbeiten im Serverraum 2B-290 gibt es in der Nacht von Mittwoch auf Donnerstag (9./10.7.), 18:00 bis 02:00 Uhr,
    im gesamten B-Sektor im 2. OG kein WLAN. Andere Sektoren und das Erdgeschoss sind nicht betroffen.
    IT-Service
  relevant: true
  soft: [SBb-F2]
  window: [2025-07-09 18:00, 2025-07-10 02:00]
- id: e-w2-d04
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 12:30
  subject: Sommerfest – Anmeldung bis Freitag
  text: |
    Unser Sommerfest findet am 18. Juli ab 17 Uhr im Biergarten am See statt. Bitte tragt euch bis Freitag in die Liste ein
    (vegetarisch/vegan angeben). Es gibt Grillwuerstchen, Salate und Musik. Wir freuen uns auf euch!
  relevant: false
- id: e-w2-d05
  map: demo
  category: renovation
  language: en
  send_time: 2025-07-07 09:00
  subject: Repainting 2A-201 to 2A-204 (Mon–Wed)
  text: |
    Rooms 2A-201 to 2A-204 (A sector, 2nd floor) will be repainted from Monday 7 July 13:00 to Wednesday 9 July 17:00.
    Please do not enter – fresh paint and ladders. The meetings normally held in 2A-203 move to 1A-103 on the ground floor.
    Hana, Omar and Clara will work from home.
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  window: [2025-07-07 13:00, 2025-07-09 17:00]
- id: e-w2-d06
  map: demo
  category: crowd
  language: zh
  send_time: 2025-07-10 10:00
  subject: 机器人实验室开放日（周六）
  text: |
    本周六（7月12日）10:00-15:00，C区一楼机器人实验室（1C-102）面向中学生开放参观，预计参观人数约200人。
    实验室及C区一楼走廊人员密集，请配送机器人和推车尽量避开，必要时可以通行但请慢行。
  relevant: true
  soft: [SBc-F1-02, SBc-F1-COR]
  window: [2025-07-12 10:00, 2025-07-12 15:00]
- id: e-w2-d07
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-07-07 18:00
  subject: 二楼卫生间深度清洁
  text: |
    明早（7月8日 周二）7:00-8:30，保洁对二楼所有卫生间进行深度清洁消毒，期间暂停使用，门口放置警示牌，请勿进入。
    一楼卫生间正常使用。
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  window: [2025-07-08 07:00, 2025-07-08 08:30]
- id: e-w2-d08
  map: demo
  category: maintenance
  language: mixed
  send_time: 2025-07-09 14:00
  subject: 1B-190 server room UPS更换
  text: |
    IT notice：7月10日（周四）22:00 至 7月11日（周五）04:00 更换一楼机房 1B-190 的UPS电池，期间机房禁止进入 (authorised staff only)。
    施工期间B区一楼走廊和大厅的 Wi-Fi 可能间歇性中断，建议机器人尽量不要在这两处停留。
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1-COR, SB-F1-LOBBY]
  window: [2025-07-10 22:00, 2025-07-11 04:00]
- id: e-w2-d09
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-08 10:00
  subject: "HR: updated travel reimbursement policy"
  text: |
    Dear staff, from 1 August travel expenses must be submitted within 30 days via the new online form.
    Paper receipts are still required for amounts above 500 CNY. Questions: hr-office@example.edu
  relevant: false
- id: e-w2-d10
  map: demo
  category: weather
  language: zh
  send_time: 2025-07-08 05:50
  subject: 暴雨积水：暂停室外配送
  text: |
    今天（7月8日）凌晨起持续强降雨，园区室外道路多处积水。6:00-20:00 暂停所有室外配送，机器人不得驶出大楼。
    楼内配送照常。
  relevant: true
  hard: [outside]
  window: [2025-07-08 06:00, 2025-07-08 20:00]
- id: e-w2-d11
  map: demo
  category: end
  language: de
  send_time: 2025-07-10 09:15
  subject: "Re: Teekueche 1C-108 gesperrt"
  text: |
    Kurzes Update: der Wasserschaden in der Teeküche 1C-108 ist behoben, der Raum ist ab sofort wieder offen. Danke fuer eure Geduld!
  relevant: true
  before: [e-w2-d01]
  lifted: [SBc-F1-08]
- id: e-w2-d12
  map: demo
  category: security
  language: en
  send_time: 2025-07-10 17:00
  subject: Badge reader replacement, A sector ground floor offices (Fri)
  text: |
    On Friday 11 July from 13:00 to 16:00 the badge readers of the A sector ground-floor offices (1A-101, 1A-102, 1A-104,
    1A-106 and 1A-107) will be replaced. These offices will be locked and cannot be entered during the work.
    The meeting room 1A-103, the washroom and the classroom 1A-108 remain open.
  relevant: true
  hard: [SBa-F1-01, SBa-F1-02, SBa-F1-04, SBa-F1-06, SBa-F1-07]
  window: [2025-07-11 13:00, 2025-07-11 16:00]
- id: e-w2-d13
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-09 09:00
  subject: 讲座：具身智能前沿
  text: |
    讲座预告：7月11日（周五）10:00，2A-208 教室，主讲人 Ivan Petrov 教授，题目“具身智能与大模型”。欢迎参加，无需报名。
  relevant: false
- id: e-w2-d14
  map: demo
  category: vertical
  language: mixed
  send_time: 2025-07-08 17:30
  subject: 明天两部电梯全部停运 both elevators out tomorrow
  text: |
    Dear all，明天（7月9日 周三）8:00-20:00 大楼两部电梯（1号、2号）更换控制柜，全天停运。
    Please plan deliveries between floors accordingly / 跨楼层配送请提前安排。
  relevant: true
  hard: [elevators]
  window: [2025-07-09 08:00, 2025-07-09 20:00]
- id: e-w2-d15
  map: demo
  category: end
  language: mixed
  send_time: 2025-07-09 16:45
  subject: "Update: 2号电梯已恢复"
  text: |
    Update：2号电梯 (Elevator 2) 已调试完成，现已恢复运行。
    1号电梯控制柜仍在调试，预计明天（周四）中午12:00恢复，在此之前请勿使用。
  relevant: true
  before: [e-w2-d14]
  lifted: [SB-E2-F1, SB-E2-F2]
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-07-09 16:45, 2025-07-10 12:00]
- id: e-w2-d16
  map: demo
  category: closure
  language: zh
  send_time: 2025-07-08 09:30
  subject: C区二楼部分区域施工封闭
  text: |
    因管线改造，7月9日（周三）8:00 至 7月12日（周六）18:00，C区二楼 2C-205 至 2C-208 四个房间封闭施工，禁止进入。
    同层的 2C-201 至 2C-204 正常办公，C区二楼走廊可以正常通行。
    Daniel Okafor、Mei Chen 老师期间临时在 2B-203 办公。
  relevant: true
  hard: [SBc-F2-05, SBc-F2-06, SBc-F2-07, SBc-F2-08]
  window: [2025-07-09 08:00, 2025-07-12 18:00]
- id: e-w2-d17
  map: demo
  category: foreign
  language: en
  send_time: 2025-07-11 08:00
  subject: D sector annex closed next week
  text: |
    The D sector annex (rooms 1D-101 to 1D-120) will be closed all next week for the move of the chemistry group.
    Access via the east bridge is blocked. All other sectors are open as usual.
  relevant: false
- id: e-w2-d18
  map: demo
  category: crowd
  language: de
  send_time: 2025-07-07 16:00
  subject: Empfang im Foyer – Dienstag 17 bis 20 Uhr
  text: |
    Am Dienstag, 8. Juli, findet von 17 bis 20 Uhr ein Empfang fuer die Gaeste der Konferenz im Foyer (Haupthalle) statt.
    Das Foyer wird in dieser Zeit abgesperrt und darf nicht durchquert werden. Bitte benutzen Sie die Korridore der Sektoren A und C.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2025-07-08 17:00, 2025-07-08 20:00]
- id: e-w2-d19
  map: demo
  category: time
  language: mixed
  send_time: 2025-07-08 12:10
  subject: 更正 Correction – Empfang/reception ends 22:00
  text: |
    更正 / correction：今晚大厅（main hall）的 reception 延长到 22:00 结束，17:00 起大厅封闭直到结束，请勿穿行。其余安排不变。
  relevant: true
  before: [e-w2-d18]
  hard: [SB-F1-LOBBY]
  window: [2025-07-08 17:00, 2025-07-08 22:00]
- id: e-w2-d20
  map: demo
  category: service
  language: en
  send_time: 2025-07-10 08:45
  subject: Parcel sorting on Friday morning
  text: |
    This Friday (11 July), 10:00–12:00, the mail room team will sort the summer parcel delivery. Parcels can be collected
    in meeting room 1B-103. The B sector ground-floor corridor will be busy with trolleys during that time – please avoid it
    if you can. The lobby is not affected.
  relevant: true
  soft: [SBb-F1-COR]
  window: [2025-07-11 10:00, 2025-07-11 12:00]
- id: e-w2-d21
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-09 13:00
  subject: Parkplatzvergabe Wintersemester
  text: |
    Die Antraege fuer Dauerparkplaetze im Wintersemester koennen ab sofort bis 31.7. im Portal gestellt werden.
    Stellplaetze werden nach Entfernung des Wohnorts vergeben.
  relevant: false
- id: e-w2-d22
  map: demo
  category: negative
  language: zh
  send_time: 2025-07-11 11:00
  subject: 说明：A区二楼走廊不封闭
  text: |
    关于下周A区二楼办公室搬家：搬家只在各办公室内部进行，A区二楼走廊和楼梯不封闭、不受影响，大家正常通行即可。具体时间另行通知。
  relevant: false
# ---------------------------------------------------------------- cad
- id: e-w2-c01
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-07 09:20
  subject: 一楼开水间饮水机更换
  text: |
    各位：本周二至周四（7月8日-7月10日）一楼两个开水间更换饮水机及净水设备，三天全天停用并封闭施工，请勿进入。
    饮用水可到E1a报告厅门口的临时饮水点领取。
  relevant: true
  hard: ["-1", "-7"]
  window: [2025-07-08 00:00, 2025-07-10 23:59]
- id: e-w2-c02
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-07 15:00
  subject: 报告厅舞台搭建
  text: |
    E1a-F1-01 报告厅（363人）因毕业典礼舞台搭建，7月9日（周三）8:00 至 7月11日（周五）18:00 封闭，施工人员以外禁止入内。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  window: [2025-07-09 08:00, 2025-07-11 18:00]
- id: e-w2-c03
  map: cad
  category: crowd
  language: mixed
  send_time: 2025-07-09 18:30
  subject: 微型教室 exam 7/10 上午
  text: |
    明天（7/10）8:00-12:00 E2-F1-13 至 E2-F1-17 的微型教室用作 English exam 考场，考试期间考场禁止进入。
    （E2-F1-15 是空调机房，不是考场。）考场外请保持安静，勿大声喧哗。
  relevant: true
  hard: [E2-F1-13 微型教室, E2-F1-14 微型教室, E2-F1-16 微型教室, E2-F1-17 微型教室]
  window: [2025-07-10 08:00, 2025-07-10 12:00]
- id: e-w2-c04
  map: cad
  category: maintenance
  language: zh
  send_time: 2025-07-08 08:00
  subject: 空调机房检修
  text: |
    暖通班组今天（7/8）10:00-16:00 对 E1d-F1-02 空调机房和 E2-F1-15 空调机房进行例行检修，机房门敞开、地面有管件，非工作人员禁止进入。
    检修期间 D 区部分房间空调可能短暂停机。
  relevant: true
  hard: [E1d-F1-02 空调机房, E2-F1-15 空调机房]
  window: [2025-07-08 10:00, 2025-07-08 16:00]
- id: e-w2-c05
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-07 13:10
  subject: E2客梯停运
  text: |
    E2 门厅的客梯（E2-F1-01）因钢丝绳更换，自即日起停运，直到维修完成为止。
    E1c 电梯厅的无障碍电梯和货梯正常运行，请改乘。
  relevant: true
  hard: [电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2025-07-07 13:10, open]
- id: e-w2-c06
  map: cad
  category: end
  language: zh
  send_time: 2025-07-11 10:30
  subject: E2客梯恢复运行
  text: |
    E2-F1-01 客梯钢丝绳已更换完毕并通过检验，即日起恢复运行。谢谢大家配合。
  relevant: true
  before: [e-w2-c05]
  lifted: [电梯厅 门厅 客梯 E2-F1-01 客梯]
- id: e-w2-c07
  map: cad
  category: network
  language: mixed
  send_time: 2025-07-08 16:30
  subject: D区办公室 Wi-Fi AP upgrade
  text: |
    Hi all，信息中心将于 7/9（周三）9:00-12:00 更换 E1d-F1-08 到 E1d-F1-12 这五间办公室的 Wi-Fi AP，
    期间这几间办公室 no wireless signal，有线网正常。测试实验研究室不受影响。
  relevant: true
  soft: [办公室 E1d-F1-08, 办公室 E1d-F1-09, E1d-F1-10 办公室, E1d-F1-11 办公室, 办公室 E1d-F1-12]
  window: [2025-07-09 09:00, 2025-07-09 12:00]
- id: e-w2-c08
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-07 10:40
  subject: 湿实验室通风改造
  text: |
    实验室与设备处通知：E1d-F1-13、E1d-F1-14 两间测试实验研究室（湿）7月8日至7月18日进行通风橱改造施工，施工期间封闭，除施工方外禁止进入。
    同区的测试实验研究室（干）E1d-F1-03 至 E1d-F1-06 正常使用，不受影响。
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13, 测试实验研究室（湿） E1d-F1-14]
  window: [2025-07-08 08:00, 2025-07-18 18:00]
- id: e-w2-c09
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 08:00
  subject: 暑期小学期教学实验室排课
  text: |
    暑期小学期《数字电路实验》安排在 E1c-F1-05 教学实验室，每周一、三 13:30-16:30，请选课同学准时参加，并提前在教学平台预习。
  relevant: false
- id: e-w2-c10
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-07-09 11:00
  subject: "IT: self-service password reset now available"
  text: |
    You can now reset your campus account password yourself at the self-service portal with SMS verification.
    No need to visit the IT desk anymore. Two-factor login will become mandatory on 1 September.
  relevant: false
- id: e-w2-c11
  map: cad
  category: security
  language: zh
  send_time: 2025-07-09 08:10
  subject: 理论与计算研究室 设备失窃
  text: |
    保卫处通报：昨夜 E1b-F1-07、E1b-F1-08 两间理论与计算研究室发生设备失窃，警方正在现场取证。
    两间研究室即日起封锁，至另行通知前任何人员和设备不得进入。其余房间照常使用，请各单位加强门锁管理。
  relevant: true
  hard: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-07-09 08:10, open]
- id: e-w2-c12
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-10 07:30
  subject: 残卫维修+清洁
  text: |
    今天上午（7/10）9:00-11:00 一楼无障碍卫生间（残卫，含清洁间）更换扶手并彻底清洁，暂停使用。保洁工具临时放在淋浴间旁边。
  relevant: true
  hard: [残卫 清洁间]
  window: [2025-07-10 09:00, 2025-07-10 11:00]
- id: e-w2-c13
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-10 14:00
  subject: E1c-F1-01 教学实验室 开放参观
  text: |
    明天（周五）14:00-16:00 E1c-F1-01 教学实验室接待夏令营参观，约80名中学生，实验室内人员较多。
    不封闭，但请配送机器人尽量避开该实验室，如需送货请16:00后再来。
  relevant: true
  soft: [E1c-F1-01 教学实验室]
  window: [2025-07-11 14:00, 2025-07-11 16:00]
- id: e-w2-c14
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-08 13:30
  subject: E1d 二楼实验室封闭
  text: |
    E1d-F2-13、E1d-F2-14（二楼湿实验室）7月9日起封闭一周进行设备搬迁，请相关课题组提前做好安排。
  relevant: false
- id: e-w2-c15
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-09 19:00
  subject: 周四组会 @ 会议室
  text: |
    Hi all，周四下午 14:00 组会在一楼会议室，Zhang Wei 和 Li Na present。Please bring your slides，会议室已订好，其他人照常使用走廊。
  relevant: false
- id: e-w2-c16
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-10 12:30
  subject: 教学实验室更换桌椅
  text: |
    本周六（7/12）8:00-20:00，E1c-F1-05、E1c-F1-06、E1c-F1-08 三间教学实验室更换实验桌椅，期间封闭，禁止进入。
    E1c-F1-01 教学实验室正常上课，不受影响。旧桌椅统一堆放到丙类储藏，请勿挪动。
  relevant: true
  hard: [E1c-F1-05 教学实验室, E1c-F1-06 教学实验室, E1c-F1-08 教学实验室]
  window: [2025-07-12 08:00, 2025-07-12 20:00]
- id: e-w2-c17
  map: cad
  category: weather
  language: en
  send_time: 2025-07-10 17:50
  subject: Typhoon – balcony closed
  text: |
    Because of the approaching typhoon the ground-floor balcony will be locked from 18:00 today until the typhoon warning
    is lifted. Please bring any equipment stored on the balcony inside before 18:00. Windows in the labs must be closed.
  relevant: true
  hard: [阳台]
  window: [2025-07-10 18:00, open]
- id: e-w2-c18
  map: cad
  category: time
  language: zh
  send_time: 2025-07-11 15:00
  subject: 报告厅封闭延长
  text: |
    补充通知：因舞台拆除需要时间，E1a-F1-01 报告厅封闭时间延长至 7 月 13 日（周日）22:00。周一起恢复正常使用。
  relevant: true
  before: [e-w2-c02]
  hard: [E1a-F1-01 报告厅（363人）]
  window: [2025-07-09 08:00, 2025-07-13 22:00]
- id: e-w2-c19
  map: cad
  category: closure
  language: mixed
  send_time: 2025-07-07 07:50
  subject: 一楼周报 Weekly digest
  text: |
    本周一楼事项 / This week on F1:
    • 7/9（周三）淋浴间热水器维修，全天只有冷水。
    • 7/10（周四）8:00-18:00 通道 M1528 临时堆放实验物资，通道无法通行，请绕行大厅。
    • 7/11（周五）下午会议室有外校交流，欢迎旁听。
    • Reminder: 离开实验室请关灯关空调。
  relevant: true
  hard: [通道 M1528]
  window: [2025-07-10 08:00, 2025-07-10 18:00]
- id: e-w2-c20
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-11 09:00
  subject: 开水间水质检测结果
  text: |
    上周对一楼两个开水间饮水机的水质抽检结果已出，各项指标均合格，请大家放心饮用。检测报告张贴在开水间门口。
  relevant: false
