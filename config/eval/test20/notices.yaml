# Blind test20 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t20-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-09-21 10:15
  subject: "Mars Lab 1D-105 closed tomorrow for laser calibration"
  text: |
    Hi all,

    tomorrow (Tuesday) from 9:00 to 17:00 we will be calibrating the high-power
    laser scanner in the Mars Lab, room 1D-105 on the ground floor of the D sector.
    It is a class 3B laser, so nobody may enter the room while the red warning
    light is on - and that includes the delivery robot.

    The meeting room 1D-101 right next door is not affected and can be used as usual.

    Thanks,
    Mars Lab admin
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-09-22 09:00, 2026-09-22 17:00]
- id: t20-p02
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-09-21 08:05
  subject: ""
  text: |
    【报修】B区一楼淋浴间（E1b-F1-SHOWER）下水道堵了，地上积水挺严重的，物业今天上午开始疏通。
    今天起暂停使用，修好后另行通知🙏 大家这几天先去二楼的淋浴间吧
  relevant: true
  hard: [E1b-F1-SHOWER]
  soft: []
  window: [2026-09-21 08:05, open]
- id: t20-p03
  map: paper
  category: end
  language: zh
  send_time: 2026-09-24 11:20
  subject: ""
  text: |
    B区一楼淋浴间已经疏通完毕，地面也清理干净了，即日起恢复使用～谢谢大家这几天的耐心！
  relevant: true
  before: [t20-p02]
  lifted: [E1b-F1-SHOWER]
- id: t20-p04
  map: paper
  category: crowd
  language: en
  send_time: 2026-09-21 16:00
  subject: "Make-up midterm exam - Wednesday 23 September"
  text: |
    Dear students,

    the make-up midterm for CS110 will take place this Wednesday, 23 September,
    13:30-15:30, in classrooms 1B-101 and 1B-103 (E1 building, ground floor,
    B sector). Please arrive 15 minutes early and bring your student ID.

    The invigilators have asked that no robots or delivery carts enter the exam
    rooms during the exam, and that the B sector main corridor in front of the
    rooms is kept as quiet and empty as possible.

    Teaching Affairs Office
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-09-23 13:30, 2026-09-23 15:30]
- id: t20-p05
  map: paper
  category: time
  language: en
  send_time: 2026-09-22 09:10
  subject: "CORRECTION: make-up midterm time"
  text: |
    Sorry, the time in yesterday's mail was wrong. The make-up midterm in
    1B-101 and 1B-103 on Wednesday starts at 14:00 and ends at 16:30.
    Everything else stays the same (same rooms, no robots in the rooms,
    quiet corridor).
  relevant: true
  before: [t20-p04]
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-09-23 14:00, 2026-09-23 16:30]
- id: t20-p06
  map: paper
  category: renovation
  language: de
  send_time: 2026-09-22 11:00
  subject: "Renovierung Besprechungsraum 1D-201"
  text: |
    Liebe Kolleginnen und Kollegen,

    der Besprechungsraum 1D-201 (2. Etage, D-Bereich) wird ab Donnerstag, 24.09.,
    neu gestrichen und bekommt einen neuen Teppichboden. Der Raum ist von Donnerstag
    bis einschließlich Mittwoch, 30.09., komplett gesperrt.

    Als Ausweichraum steht der VIP-Konferenzraum 1B-209 zur Verfügung, Buchung bitte
    wie immer über das Sekretariat.

    Viele Grüße
    Facility Management
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-09-24 00:00, 2026-09-30 23:59]
- id: t20-p07
  map: paper
  category: network
  language: mixed
  send_time: 2026-09-23 17:45
  subject: "【网络通知 Network Notice】E1 B区二楼 Wi-Fi upgrade"
  text: |
    各位好，IT will upgrade the Wi-Fi access points in E1 B区二楼 (B sector, 2F) this Friday night.
    时间 Time: 9月25日(周五) 22:00 – 9月26日(周六) 06:00
    影响 Impact: B区二楼所有教室、办公室和走廊 Wi-Fi 会时断时续 (wired network not affected).
    C区、D区 not affected.
    如有问题请联系 IT helpdesk 8888，谢谢！
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-09-25 22:00, 2026-09-26 06:00]
- id: t20-p08
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-09-22 12:40
  subject: ""
  text: |
    失物招领：今天上午在1B-103教室捡到一个黑色保温杯，杯身上贴着小熊贴纸，已经交到一楼大厅前台了，失主请带证件去领取～
  relevant: false
- id: t20-p09
  map: paper
  category: foreign
  language: en
  send_time: 2026-09-21 09:00
  subject: "Library reading room closure"
  text: |
    The 3rd-floor reading room of the University Library will be closed from
    22 to 26 September for carpet replacement. Study seats on the 2nd floor of
    the library remain available. This notice concerns the Library building only.
  relevant: false
- id: t20-p10
  map: paper
  category: negative
  language: en
  send_time: 2026-09-23 10:00
  subject: "Re: furniture delivery - is 1B-106 affected?"
  text: |
    Hi, to answer the question from the group chat: no. The furniture delivery
    this week goes to building E3. Room 1B-106 and the rest of the B sector
    ground floor are NOT affected. Business as usual.
  relevant: false
- id: t20-p11
  map: paper
  category: vertical
  language: zh
  send_time: 2026-09-21 13:30
  subject: "【电梯年检通知】E1-P1 客梯"
  text: |
    各位师生：
    根据特种设备检验安排，E1大厅旁的客梯 E1-P1 将于明天（9月22日，周二）9:00-12:00 停运，进行年度检验。
    检验期间请使用B区的 E1-P2 电梯或走楼梯。给大家带来不便，敬请谅解。
    物业服务中心
  relevant: true
  hard: [E1-P1]
  soft: []
  window: [2026-09-22 09:00, 2026-09-22 12:00]
- id: t20-p12
  map: paper
  category: security
  language: mixed
  send_time: 2026-09-23 09:30
  subject: "【安保通知 Security Notice】VIP visit Thursday"
  text: |
    明天 (Thu, 9/24) 14:00-17:00 有重要外宾来访, the VIP conference room 1B-109 will be used for the meeting.
    会议期间 1B-109 仅限受邀人员进入, and please do not linger in the B sector main corridor on 1F (B区一楼主走廊) —
    security staff will be on duty there. Robots / delivery carts 请尽量绕行.
    Thanks for your cooperation! 保卫处
  relevant: true
  hard: [E1b-F1-12]
  soft: [E1b-F1-COR-01]
  window: [2026-09-24 14:00, 2026-09-24 17:00]
- id: t20-p13
  map: paper
  category: cleaning
  language: en
  send_time: 2026-09-24 15:00
  subject: "Floor waxing - E1 ground-floor lobby, Saturday morning"
  text: |
    Dear all,

    the cleaning team will strip and wax the floor of the E1 ground-floor lobby
    this Saturday (26 Sept) from 07:00 to 11:00. The floor will be wet and
    slippery; please avoid walking through the lobby if you can and use the
    entrance via the C sector corridor instead. The second-floor lobby is not
    included in this round.

    Building services
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-09-26 07:00, 2026-09-26 11:00]
- id: t20-p14
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-09-22 16:00
  subject: "Einladung Lesekreis \"Probabilistic Robotics\""
  text: |
    Hallo zusammen,

    unser Lesekreis trifft sich diesen Donnerstag um 15:00 im Besprechungsraum 1D-101,
    diesmal Kapitel 7 (Lokalisierung). Kaffee und Kekse sind da. Wer keine Zeit hat:
    die Folien kommen danach ins Wiki.

    Gruß, Fujing
  relevant: false
- id: t20-p15
  map: paper
  category: closure
  language: zh
  send_time: 2026-09-22 10:30
  subject: "转发：关于E1 D区二楼走廊临时封闭的通知"
  text: |
    @所有人 请注意下面的通知，搬运期间二楼D区后面那两段走廊不能走。

    ---------- 转发的邮件 ----------
    发件人：物业服务中心
    主题：关于E1 D区二楼走廊临时封闭的通知

    各位师生：
    因实验设备进场搬运，E1 D区二楼走廊（E1d-F2-COR-02、E1d-F2-COR-03）将于9月23日8:00至9月25日18:00临时封闭，
    期间请经D区二楼走廊 E1d-F2-COR-01 绕行。
    特此通知。
    ----------------------------------
  relevant: true
  hard: [E1d-F2-COR-02, E1d-F2-COR-03]
  soft: []
  window: [2026-09-23 08:00, 2026-09-25 18:00]
- id: t20-p16
  map: paper
  category: weather
  language: en
  send_time: 2026-09-23 07:30
  subject: "Typhoon warning - outdoor areas and balconies closed"
  text: |
    A typhoon warning has been issued for Pudong. From today 12:00 until tomorrow
    (Thursday) 20:00 all outdoor areas around the E1 building are closed, and the
    B sector balconies on the first and second floor (E1b-F1-BAL, E1b-F2-BAL) will
    be locked. Please stay indoors and keep the windows shut.
  relevant: true
  hard: [outdoor, E1b-F1-BAL, E1b-F2-BAL]
  soft: []
  window: [2026-09-23 12:00, 2026-09-24 20:00]
- id: t20-p17
  map: paper
  category: service
  language: zh
  send_time: 2026-09-24 09:00
  subject: "【停水通知】E1 C区"
  text: |
    各位老师、同学：
    因供水管网检修，9月26日（周六）8:00-14:00 E1 C区停水，C区一楼、二楼卫生间（E1c-F1-WR、E1c-F2-WR）暂停使用，
    请使用B区的卫生间。恢复供水后不再另行通知。
    物业服务中心
  relevant: true
  hard: [E1c-F1-WR, E1c-F2-WR]
  soft: []
  window: [2026-09-26 08:00, 2026-09-26 14:00]
- id: t20-p18
  map: paper
  category: end
  language: mixed
  send_time: 2026-09-24 16:10
  subject: ""
  text: |
    台风信号已解除 Typhoon signal lifted ☀️ 室外区域 and B区一二楼阳台 are open again from now on, 保安已经开锁了。
    Please still watch out for fallen branches outside.
  relevant: true
  before: [t20-p16]
  lifted: [outdoor, E1b-F1-BAL, E1b-F2-BAL]
- id: t20-p19
  map: paper
  category: maintenance
  language: de
  send_time: 2026-09-23 14:00
  subject: "Wartung Lüftung im Robotik-Trainingslabor 1A-106"
  text: |
    Hallo,

    am Freitag (25.09.) von 13 bis 17 Uhr wird die Lüftungsanlage im
    Robotik-Trainingslabor (Raum 1A-106) gewartet. Der Raum ist in dieser Zeit
    gesperrt, bitte keine Lieferungen dorthin. Das Nachbarzimmer 1A-104 ist
    nicht betroffen.

    Danke!
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2026-09-25 13:00, 2026-09-25 17:00]
- id: t20-p20
  map: paper
  category: negative
  language: zh
  send_time: 2026-09-22 19:05
  subject: "【取消】D区二楼走廊封闭取消"
  text: |
    原定9月23日至25日的D区二楼走廊（COR-02、COR-03）临时封闭取消。
    设备供应商推迟发货，搬运时间待定，届时另行通知。走廊照常通行。
  relevant: true
  before: [t20-p15]
  lifted: [E1d-F2-COR-02, E1d-F2-COR-03]
- id: t20-p21
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-09-24 18:00
  subject: "SIST Open Day 开放日 this Saturday"
  text: |
    SIST Open Day 开放日 🎉 This Saturday 9/26, 9:00–12:00.
    约300名高中生和家长 will visit E1. 参观路线: 一楼大厅 → B区一楼主走廊 → 教室参观.
    大厅和B区一楼走廊人会非常多, please avoid these two areas if possible during the morning.
    Volunteers 请8:30到大厅集合。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1b-F1-COR-01]
  window: [2026-09-26 09:00, 2026-09-26 12:00]
- id: t20-p22
  map: paper
  category: foreign
  language: zh
  send_time: 2026-09-25 08:45
  subject: "【停电通知】物质学院S3楼二楼"
  text: |
    因电力改造，物质学院S3楼二楼将于9月26日（周六）全天停电，请S3楼二楼各实验室提前做好设备断电保护。
    其他楼宇不受影响。
  relevant: false
- id: t20-p23
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-09-25 10:00
  subject: "SIST Weekly #38"
  text: |
    SIST Weekly #38

    1) Mid-Autumn Festival: mooncakes will be handed out by your group
       secretaries today - no queue at the front desk this year.
    2) There is a new espresso machine in the 2F lobby. Enjoy!
    3) Talk: "Topological maps for service robots", Tuesday 29 Sept, 10:00,
       VIP conference room 1B-209. Everyone welcome.
    4) Lost & found: a grey umbrella was left in 1B-105, ask at the front desk.

    Happy holidays!
  relevant: false
- id: t20-p24
  map: paper
  category: network
  language: en
  send_time: 2026-09-25 16:30
  subject: "Network maintenance - E1 D sector ground floor, Sunday morning"
  text: |
    IT Services will replace the core switch serving the D sector ground floor
    on Sunday 27 September, 08:00-12:00. Wi-Fi and wired network in all
    D sector ground-floor rooms and corridors will be unavailable during that
    time. The second floor and the B and C sectors are not affected.
  relevant: true
  hard: []
  soft: [E1d-F1]
  window: [2026-09-27 08:00, 2026-09-27 12:00]
- id: t20-p25
  map: paper
  category: renovation
  language: zh
  send_time: 2026-09-21 11:30
  subject: "B区一楼办公室翻新通知"
  text: |
    各位老师：
    B区一楼 1B-102、1B-104 两间办公室从明天（9/22）起进行墙面翻新和地板更换，预计本周五（9/25）完工，
    施工期间两间房间禁止进入。B区主走廊正常通行，不受影响。
    谢谢配合！
  relevant: true
  hard: [E1b-F1-02, E1b-F1-03]
  soft: []
  window: [2026-09-22 00:00, 2026-09-25 23:59]
- id: t20-p26
  map: paper
  category: vertical
  language: en
  send_time: 2026-09-23 19:00
  subject: "Stairwell E1-ST-05 closed tomorrow"
  text: |
    The handrail in stairwell E1-ST-05 (B sector) came loose and will be
    replaced tomorrow, Thursday 24 Sept, 08:30-16:00. The stairwell is closed
    while the work is going on. Stairwell E1-ST-06 at the other end of the
    B sector stays open, please use that one.
  relevant: true
  hard: [E1-ST-05]
  soft: []
  window: [2026-09-24 08:30, 2026-09-24 16:00]
- id: t20-p27
  map: paper
  category: time
  language: zh
  send_time: 2026-09-21 18:20
  subject: "【更正】E1-P1 电梯年检时间调整"
  text: |
    检验单位临时调整了时间：E1-P1 客梯年检由明天上午改为9月23日（周三）13:00-17:00，
    明天上午电梯正常运行。其他安排不变，检验期间请使用 E1-P2 或楼梯。
  relevant: true
  before: [t20-p11]
  hard: [E1-P1]
  soft: []
  window: [2026-09-23 13:00, 2026-09-23 17:00]
- id: t20-p28
  map: paper
  category: closure
  language: mixed
  send_time: 2026-09-24 20:30
  subject: ""
  text: |
    Hi all, 明天(周五) 9:00–18:00 Mars Lab 二楼 1D-205 有 LiDAR 激光测试, 门口会挂警示牌,
    nobody in please, 包括送货机器人 🤖. Prof. Schwertfeger's office 1D-203.A 就在旁边, 不受影响, 可以正常送件.
  relevant: true
  hard: [E1d-F2-13]
  soft: []
  window: [2026-09-25 09:00, 2026-09-25 18:00]
- id: t20-p29
  map: paper
  category: negative
  language: de
  send_time: 2026-09-23 08:30
  subject: "Kurze Klarstellung: 1D-101 ist NICHT betroffen"
  text: |
    Hallo zusammen,

    es gab mehrere Nachfragen zur Mail von gestern: Die Renovierung betrifft
    ausschließlich das 2. Stockwerk. Der Besprechungsraum 1D-101 im Erdgeschoss
    ist davon nicht betroffen und bleibt wie gewohnt buchbar.

    Viele Grüße
    Facility Management
  relevant: false
- id: t20-p30
  map: paper
  category: end
  language: en
  send_time: 2026-09-22 14:30
  subject: "Re: Mars Lab 1D-105 closed tomorrow for laser calibration"
  text: |
    Calibration went faster than expected, we are done. 1D-105 is open again
    from now on, the warning light is off.

    > tomorrow (Tuesday) from 9:00 to 17:00 we will be calibrating the high-power
    > laser scanner in the Mars Lab, room 1D-105 on the ground floor of the D sector.
  relevant: true
  before: [t20-p01]
  lifted: [E1d-F1-13]
- id: t20-u01
  map: utm
  category: closure
  language: en
  send_time: 2026-09-21 15:40
  subject: "Room 1A-111 closed after small chemical spill"
  text: |
    Dear colleagues,

    after a small solvent spill this afternoon, room 1A-111 (C sector, ground floor)
    is closed until further notice while the safety office checks the air quality.
    Please do not enter, and do not send deliveries there. Room 1A-109 next door
    has been checked and is fine to use.

    Lab safety office
  relevant: true
  hard: [E1c-F1-06]
  soft: []
  window: [2026-09-21 15:40, open]
- id: t20-u02
  map: utm
  category: end
  language: zh
  send_time: 2026-09-23 10:00
  subject: "1A-111 恢复开放"
  text: |
    经安全办检测，1A-111 房间空气质量已达标，即日起恢复开放，可以正常进出和收发快递。
    感谢大家配合。
  relevant: true
  before: [t20-u01]
  lifted: [E1c-F1-06]
- id: t20-u03
  map: utm
  category: renovation
  language: de
  send_time: 2026-09-24 09:00
  subject: "Renovierung Büros 1D-204 und 1D-206"
  text: |
    Liebe Mitarbeitende,

    die Büros 1D-204 und 1D-206 (2. Etage, D-Bereich) werden renoviert, und zwar
    von Montag, 28.09., bis Freitag, 09.10. In dieser Zeit sind beide Räume
    gesperrt. Der Flur bleibt frei begehbar.

    Bitte räumen Sie persönliche Gegenstände bis Sonntag aus.
  relevant: true
  hard: [E1d-F2-04, E1d-F2-05]
  soft: []
  window: [2026-09-28 00:00, 2026-10-09 23:59]
- id: t20-u04
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-09-22 08:30
  subject: "空调维修 AC repair 1A-201 / 1A-203"
  text: |
    通知: AC repair in rooms 1A-201 和 1A-203 (C区二楼) today 周二 14:00-18:00.
    师傅会拆吊顶, 两间房 closed during the repair, 请勿进入. Sorry for the inconvenience!
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02]
  soft: []
  window: [2026-09-22 14:00, 2026-09-22 18:00]
- id: t20-u05
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-09-24 17:00
  subject: "【保洁通知】D区一楼走廊打蜡"
  text: |
    明天（9月25日，周五）晚上19:00-22:00 对D区一楼主走廊进行深度清洁和打蜡，地面湿滑，请大家尽量绕行，小心慢行。
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-09-25 19:00, 2026-09-25 22:00]
- id: t20-u06
  map: utm
  category: crowd
  language: en
  send_time: 2026-09-22 13:00
  subject: "Career talk in 1C-101 - Thursday evening"
  text: |
    Hi everyone,

    the autumn career talk with alumni from several robotics companies will be
    held this Thursday, 18:30-21:00, in room 1C-101. We expect more than 200
    students, and there will be a registration queue in the ground-floor lobby
    from 18:00. Please avoid the lobby and 1C-101 during the event if you can.

    Student Career Center
  relevant: true
  hard: []
  soft: [E1a-F1-01, E1-F1-COR-01]
  window: [2026-09-24 18:00, 2026-09-24 21:00]
- id: t20-u07
  map: utm
  category: security
  language: mixed
  send_time: 2026-09-25 09:20
  subject: "【保卫处】1B-210 失窃 theft"
  text: |
    各位老师同学: 昨晚 room 1B-210 (B区二楼) 发生失窃, police are investigating.
    现场需要保护, 1B-210 禁止进入 until further notice. 其他房间正常使用.
    有线索请联系保卫处 6688.
  relevant: true
  hard: [E1b-F2-06]
  soft: []
  window: [2026-09-25 09:20, open]
- id: t20-u08
  map: utm
  category: network
  language: de
  send_time: 2026-09-25 11:00
  subject: "WLAN-Ausfall im gesamten 2. Stock am Samstagabend"
  text: |
    Hallo zusammen,

    wegen eines Firmware-Updates der Access Points fällt das WLAN im gesamten
    2. Stock (alle Bereiche) am Samstag von 20:00 bis Sonntag 02:00 aus.
    Das Erdgeschoss ist nicht betroffen.

    IT-Service
  relevant: true
  hard: []
  soft: [E1-F2]
  window: [2026-09-26 20:00, 2026-09-27 02:00]
- id: t20-u09
  map: utm
  category: vertical
  language: en
  send_time: 2026-09-21 08:50
  subject: "Lift E2-P3 out of service"
  text: |
    Lift E2-P3 in the D sector is out of service from now on until further notice
    because of a faulty door sensor. A technician has been called. Please use
    lift E2-P4 next to it in the meantime.
  relevant: true
  hard: [E2-P3]
  soft: []
  window: [2026-09-21 08:50, open]
- id: t20-u10
  map: utm
  category: time
  language: zh
  send_time: 2026-09-22 10:00
  subject: "E2-P3 电梯维修进度"
  text: |
    更新：E2-P3 电梯门感应器配件已到，预计9月23日（周三）17:00前修好恢复运行，在此之前仍然停用，请继续使用 E2-P4。
  relevant: true
  before: [t20-u09]
  hard: [E2-P3]
  soft: []
  window: [2026-09-21 08:50, 2026-09-23 17:00]
- id: t20-u11
  map: utm
  category: weather
  language: en
  send_time: 2026-09-26 07:40
  subject: "Roof leak above the 2F lobby"
  text: |
    Because of last night's heavy rain, water is dripping from the ceiling of
    the 2F lobby. We have put buckets and warning signs there; the floor is wet.
    Please avoid the 2F lobby if possible until the roof has been repaired.
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-09-26 07:40, open]
- id: t20-u12
  map: utm
  category: service
  language: zh
  send_time: 2026-09-25 15:00
  subject: "【停电通知】B区一楼教室"
  text: |
    因配电柜改造，9月27日（周日）6:00-10:00 B区一楼教室（1B-101、1B-103、1B-105、1B-107）停电，
    门禁同时失效，四间教室将锁闭，请勿进入。办公室和走廊照明不受影响。
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: []
  window: [2026-09-27 06:00, 2026-09-27 10:00]
- id: t20-u13
  map: utm
  category: negative
  language: en
  send_time: 2026-09-22 17:00
  subject: "Wednesday fire drill - no evacuation, nothing closed"
  text: |
    Just to be clear: Wednesday's fire drill is a tabletop exercise for the
    floor wardens only. There is no evacuation, the alarm will not sound and
    no rooms, corridors or stairwells will be closed.
  relevant: false
- id: t20-u14
  map: utm
  category: negative
  language: de
  send_time: 2026-09-26 10:00
  subject: "Abgesagt: Renovierung 1D-204 / 1D-206"
  text: |
    Die für Montag angekündigte Renovierung der Büros 1D-204 und 1D-206 ist
    abgesagt, die Baufirma hat keine Kapazität. Beide Räume bleiben normal
    nutzbar, Sie müssen nichts ausräumen. Ein neuer Termin folgt.
  relevant: true
  before: [t20-u03]
  lifted: [E1d-F2-04, E1d-F2-05]
- id: t20-u15
  map: utm
  category: foreign
  language: zh
  send_time: 2026-09-23 12:00
  subject: "E3楼学术会议通知"
  text: |
    9月24日（周四）下午E3楼一楼报告厅将举办学术会议，届时E3一楼大厅人流较多，请在E3楼办公的老师注意。
  relevant: false
- id: t20-u16
  map: utm
  category: foreign
  language: mixed
  send_time: 2026-09-24 14:00
  subject: "SPST building 2F corridor closed"
  text: |
    FYI 物质学院(SPST) building 二楼走廊 closed tomorrow for painting, 9:00-17:00.
    不影响 SIST 大楼. 去SPST送东西的同学请走三楼.
  relevant: false
- id: t20-u17
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-09-25 11:30
  subject: "Mid-Autumn dinner menu"
  text: |
    The canteen's Mid-Autumn dinner tonight: braised pork, steamed fish,
    taro with osmanthus, and of course mooncakes (lotus and egg yolk).
    The group secretaries will also bring a box of mooncakes to the VIP
    conference room 1B-109 at 16:00 for the faculty tea.
  relevant: false
- id: t20-u18
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-09-23 20:00
  subject: ""
  text: |
    本周组会改到周四下午三点，地点 1D-203.B，记得带上这周的实验结果，PPT 不用太长～
  relevant: false
- id: t20-u19
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-09-24 10:00
  subject: "学术报告 Seminar: Event cameras for SLAM"
  text: |
    学术报告 Seminar
    Title: Event cameras for SLAM
    Speaker: Dr. Li (visiting from Zhejiang University)
    时间 Time: Friday 9/25, 14:00
    地点 Venue: 1C-201
    欢迎参加 all are welcome!
  relevant: false
- id: t20-u20
  map: utm
  category: closure
  language: en
  send_time: 2026-09-25 17:30
  subject: "D sector corridor E1d-F1-COR-02 closed Saturday"
  text: |
    Contractors will install new cable trays in corridor E1d-F1-COR-02
    (D sector, ground floor) tomorrow, Saturday, from 10:00 to 16:00. There will
    be ladders and open ceiling panels, so the corridor is closed. The D sector
    main corridor E1d-F1-COR-01 stays open.
  relevant: true
  hard: [E1d-F1-COR-02]
  soft: []
  window: [2026-09-26 10:00, 2026-09-26 16:00]
- id: t20-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-09-21 09:30
  subject: "Robotics lab 1C-102 closed Tue-Wed (safety certification)"
  text: |
    Hello all,

    the robotics lab (1C-102) will be closed on Tuesday and Wednesday this week,
    from Tuesday 08:00 until Wednesday 18:00, while the external inspector
    certifies the new robot arm cell. During the certification the arm will be
    moving at full speed without the fence interlock, so nobody - human or
    robot - may enter the lab.

    Priya's office 1C-101 and the C sector corridor are not affected.

    Cheers,
    Robotics lab
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-09-22 08:00, 2026-09-23 18:00]
- id: t20-d02
  map: demo
  category: closure
  language: de
  send_time: 2026-09-21 13:00
  subject: "Serverraum 1B-190 ab sofort gesperrt"
  text: |
    Liebe alle,

    wegen der Installation neuer Racks ist der Serverraum 1B-190 im Erdgeschoss
    ab sofort bis auf Weiteres gesperrt. Zutritt nur für das IT-Team mit
    Begleitung. Pakete für die IT bitte am Empfang in der Lobby abgeben.

    IT-Team
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-09-21 13:00, open]
- id: t20-d03
  map: demo
  category: closure
  language: zh
  send_time: 2026-09-23 16:00
  subject: "储藏室 2C-208 资产清点"
  text: |
    各位：明天（9月24日，周四）财务处在C区二楼储藏室 2C-208 进行固定资产清点，储藏室全天封闭，
    请不要往里面放东西，也不要让机器人送货进去。谢谢！
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-09-24 00:00, 2026-09-24 23:59]
- id: t20-d04
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-09-24 11:00
  subject: "Classroom 2A-208 翻新 renovation"
  text: |
    Dear all / 各位老师同学:
    A区二楼 classroom 2A-208 will be renovated from Monday 28 Sept to 10月9日 (new projector, desks and flooring).
    施工期间教室关闭, all classes moved to 1A-108 on the ground floor.
    课表已更新，请查看教务系统。
  relevant: true
  hard: [SBa-F2-08]
  soft: []
  window: [2026-09-28 00:00, 2026-10-09 23:59]
- id: t20-d05
  map: demo
  category: maintenance
  language: en
  send_time: 2026-09-23 09:00
  subject: "Kitchen 1C-108 closed Thursday 10-14"
  text: |
    The plumber is coming tomorrow (Thursday) to replace the dishwasher drain in
    the kitchen 1C-108. The kitchen will be closed from 10:00 to 14:00. Please
    take your lunch out of the fridge before 10 if you need it.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-09-24 10:00, 2026-09-24 14:00]
- id: t20-d06
  map: demo
  category: maintenance
  language: de
  send_time: 2026-09-22 15:00
  subject: "Prüfung Rauchmelder 1C-106 und 1C-107"
  text: |
    Hallo,

    morgen (Mittwoch) zwischen 9 und 11 Uhr prüft die Haustechnik die Rauchmelder
    im Computer-Vision-Labor (1C-106) und im Büro von Noah Fischer (1C-107).
    Die beiden Räume sind in dieser Zeit nicht zugänglich.

    Gruß, Haustechnik
  relevant: true
  hard: [SBc-F1-06, SBc-F1-07]
  soft: []
  window: [2026-09-23 09:00, 2026-09-23 11:00]
- id: t20-d07
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-09-22 08:00
  subject: ""
  text: |
    保洁阿姨说今天（周二）下午14:00-15:30 要对A区一楼卫生间 1A-105 做深度清洁消毒，这段时间暂停使用，大家去C区的卫生间哈
  relevant: true
  hard: [SBa-F1-05]
  soft: []
  window: [2026-09-22 14:00, 2026-09-22 15:30]
- id: t20-d08
  map: demo
  category: cleaning
  language: en
  send_time: 2026-09-24 12:00
  subject: "Carpet shampooing - B sector corridor, 2nd floor"
  text: |
    On Saturday 26 September, 09:00-13:00, the carpet in the B sector main
    corridor on the 2nd floor will be shampooed. The carpet will be damp for a
    few hours; please avoid the corridor if possible and use the A or C sector
    corridors to get around.
  relevant: true
  hard: []
  soft: [SBb-F2-COR]
  window: [2026-09-26 09:00, 2026-09-26 13:00]
- id: t20-d09
  map: demo
  category: crowd
  language: en
  send_time: 2026-09-23 11:00
  subject: "Robot Demo Day in the main hall - Friday"
  text: |
    Join us for Robot Demo Day this Friday from 10:00 to 16:00 in the main hall!
    All labs will show their robots, and we expect several hundred visitors,
    so the hall will be very crowded all day. If you just need to pass through,
    please use another route.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-09-25 10:00, 2026-09-25 16:00]
- id: t20-d10
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-09-21 17:00
  subject: "期中考试 Midterm exams Wednesday"
  text: |
    同学们好 / Dear students,
    期中考试 midterm exams on 周三 (9/23) 9:00-11:00 in classrooms 1A-108 and 2A-208.
    考试期间 no entry to the two classrooms, A区一楼和二楼走廊请保持安静 (please keep the A sector corridors quiet).
    Good luck! 教务处
  relevant: true
  hard: [SBa-F1-08, SBa-F2-08]
  soft: [SBa-F1-COR, SBa-F2-COR]
  window: [2026-09-23 09:00, 2026-09-23 11:00]
- id: t20-d11
  map: demo
  category: security
  language: de
  send_time: 2026-09-24 10:25
  subject: "DRINGEND: Verdächtiges Paket im Besprechungsraum 2B-203"
  text: |
    Achtung! Im Besprechungsraum 2B-203 wurde ein herrenloses Paket gefunden.
    Der Sicherheitsdienst hat den Raum und den Korridor des B-Bereichs im
    2. Stock abgesperrt. Bitte bis zur Entwarnung fernbleiben. Die Aufzüge
    fahren weiterhin.
  relevant: true
  hard: [SBb-F2-03, SBb-F2-COR]
  soft: []
  window: [2026-09-24 10:25, open]
- id: t20-d12
  map: demo
  category: end
  language: en
  send_time: 2026-09-24 11:40
  subject: "All clear - 2B-203"
  text: |
    All clear: the "suspicious package" in 2B-203 was a forgotten lunch box.
    The meeting room and the B sector corridor on the 2nd floor are open again.
    Thank you for your patience.
  relevant: true
  before: [t20-d11]
  lifted: [SBb-F2-03, SBb-F2-COR]
- id: t20-d13
  map: demo
  category: network
  language: zh
  send_time: 2026-09-23 18:00
  subject: "【网络割接】C区二楼"
  text: |
    各位好，明天（周四）20:00-23:00 网络实验室 2C-202 进行核心交换机割接，期间C区二楼所有房间和走廊的Wi-Fi会不稳定，
    有线网络也可能中断几分钟。A区、B区不受影响。
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-09-24 20:00, 2026-09-24 23:00]
- id: t20-d14
  map: demo
  category: vertical
  language: en
  send_time: 2026-09-21 12:00
  subject: "Elevator E1 monthly maintenance - Tuesday"
  text: |
    Elevator E1 will be out of service for its monthly maintenance tomorrow,
    Tuesday 22 September, 13:00-15:00, on both floors. Elevator E2 right
    beside it runs as normal.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-09-22 13:00, 2026-09-22 15:00]
- id: t20-d15
  map: demo
  category: vertical
  language: zh
  send_time: 2026-09-24 08:30
  subject: "C区楼梯封闭通知"
  text: |
    C区楼梯（一楼至二楼）扶手松动需要更换，9月25日（周五）全天封闭，请走A区楼梯或乘坐电梯。
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-09-25 00:00, 2026-09-25 23:59]
- id: t20-d16
  map: demo
  category: time
  language: mixed
  send_time: 2026-09-24 19:00
  subject: "Update: C区楼梯 repair postponed"
  text: |
    Update 更新: C区楼梯扶手更换 postponed to 周六 9/26, only 8:00-12:00.
    周五楼梯正常开放. A区楼梯 and elevators 不受影响.
  relevant: true
  before: [t20-d15]
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-09-26 08:00, 2026-09-26 12:00]
- id: t20-d17
  map: demo
  category: weather
  language: de
  send_time: 2026-09-24 09:40
  subject: "Unwetterwarnung - Außenbereich gesperrt"
  text: |
    Für heute Nachmittag ist ein schweres Gewitter mit Sturmböen angekündigt.
    Der gesamte Außenbereich um das Gebäude ist von heute 14:00 bis morgen
    (Freitag) 08:00 gesperrt. Fahrräder bitte rechtzeitig in Sicherheit bringen.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-09-24 14:00, 2026-09-25 08:00]
- id: t20-d18
  map: demo
  category: service
  language: en
  send_time: 2026-09-25 10:00
  subject: "Water supply interruption Saturday - 2nd floor washrooms"
  text: |
    Due to work on the rising main, there will be no water on the 2nd floor on
    Saturday 26 September from 06:00 to 12:00. All 2nd-floor washrooms (2A-205,
    2B-205, 2C-204) will be closed during that time. The ground-floor washrooms
    are not affected.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2026-09-26 06:00, 2026-09-26 12:00]
- id: t20-d19
  map: demo
  category: end
  language: zh
  send_time: 2026-09-22 18:00
  subject: "机器人实验室提前开放"
  text: |
    好消息：1C-102 机器人实验室的安全认证今天就顺利完成了，从现在起实验室恢复开放，明天可以正常使用。
  relevant: true
  before: [t20-d01]
  lifted: [SBc-F1-02]
- id: t20-d20
  map: demo
  category: negative
  language: mixed
  send_time: 2026-09-23 17:30
  subject: "Kitchen closure 取消 cancelled"
  text: |
    The plumber called - 他周四来不了. So the kitchen 1C-108 closure tomorrow is cancelled, 厨房照常开放.
    We'll tell you the new date later.
  relevant: true
  before: [t20-d05]
  lifted: [SBc-F1-08]
- id: t20-d21
  map: demo
  category: negative
  language: en
  send_time: 2026-09-23 19:30
  subject: "The sign on 1A-103 is outdated"
  text: |
    Someone asked about the "CLOSED" sign on meeting room 1A-103: it is left
    over from last month. The room is NOT closed and can be booked as usual.
    I'll take the sign down tomorrow.
  relevant: false
- id: t20-d22
  map: demo
  category: foreign
  language: zh
  send_time: 2026-09-22 11:00
  subject: "行政中心A楼三楼会议室装修"
  text: |
    行政中心A楼三楼会议室9月23日至30日装修，期间行政会议改到A楼二楼小会议室召开。本楼不受影响。
  relevant: false
- id: t20-d23
  map: demo
  category: foreign
  language: en
  send_time: 2026-09-25 14:00
  subject: "Sports Center pool closed"
  text: |
    The swimming pool at the Sports Center is closed from 26 September to
    8 October for water treatment. The gym on the ground floor of the Sports
    Center stays open.
  relevant: false
- id: t20-d24
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-09-25 09:00
  subject: ""
  text: |
    中秋节快乐 Happy Mid-Autumn! 🥮 Lena Hoffmann 在她办公室 1A-101 门口放了一盒月饼, help yourself~
  relevant: false
- id: t20-d25
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-09-22 17:20
  subject: "Fundsache: Schlüsselbund"
  text: |
    Im Besprechungsraum 1B-103 wurde ein Schlüsselbund mit einem blauen
    Anhänger gefunden. Er liegt jetzt am Empfang in der Lobby.
  relevant: false
- id: t20-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-09-21 10:40
  subject: "【紧急】E1d-F1-13 湿实验室封闭"
  text: |
    各位老师同学：
    今天上午 E1d-F1-13 测试实验研究室（湿）发生少量试剂泄漏，目前已疏散。即日起该实验室封闭，等待安全办检测，
    开放时间另行通知。隔壁的 E1d-F1-14 湿实验室经检查无异常，可以正常使用。
    实验室安全办公室
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-09-21 10:40, open]
- id: t20-c02
  map: cad
  category: end
  language: en
  send_time: 2026-09-23 15:00
  subject: "Wet lab E1d-F1-13 reopened"
  text: |
    The safety office has finished the air and surface tests in wet lab
    E1d-F1-13. Everything is within limits, so the lab is open again from now on.
    Thanks for your patience.
  relevant: true
  before: [t20-c01]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
- id: t20-c03
  map: cad
  category: closure
  language: mixed
  send_time: 2026-09-21 14:00
  subject: "报告厅 E1a-F1-01 closed for stage equipment installation"
  text: |
    Dear all, 报告厅 E1a-F1-01 (363 seats) will be closed from 9/22 (Tue) 08:00 to 9/23 (Wed) 20:00
    for installation of the new stage lighting and sound system. 施工期间禁止进入, 有高空作业.
    原定在报告厅的活动请改到会议室. Thanks!
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-09-22 08:00, 2026-09-23 20:00]
- id: t20-c04
  map: cad
  category: crowd
  language: zh
  send_time: 2026-09-23 10:00
  subject: "新生大会通知"
  text: |
    2026级研究生新生大会将于9月25日（周五）14:00-16:30 在 E1a-F1-01 报告厅举行，预计到场约350人。
    13:30起 E1c-F1-10 电梯厅/大厅一带会有签到队伍，人流密集，非参会人员请尽量避开报告厅和大厅。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-09-25 13:30, 2026-09-25 16:30]
- id: t20-c05
  map: cad
  category: crowd
  language: en
  send_time: 2026-09-22 16:00
  subject: "Quiz in micro-classrooms E2-F1-13 and E2-F1-14, Thursday morning"
  text: |
    Hi all,

    the Linear Algebra quiz will be held on Thursday 24 September, 08:30-10:30,
    in micro-classrooms E2-F1-13 and E2-F1-14. No entry to these two rooms
    during the quiz, please - no deliveries, no robots. Micro-classroom E2-F1-16
    is free for self-study as usual.

    Course TAs
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-09-24 08:30, 2026-09-24 10:30]
- id: t20-c06
  map: cad
  category: renovation
  language: zh
  send_time: 2026-09-24 16:00
  subject: "理论与计算研究室地面翻新"
  text: |
    各位老师：
    E1b-F1-07、E1b-F1-08 两间理论与计算研究室将于本周六、周日（9月26日—27日）进行地面翻新，
    施工期间两间房间禁止进入，请于周五下班前把桌下的物品收好。
    谢谢配合！
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-09-26 00:00, 2026-09-27 23:59]
- id: t20-c07
  map: cad
  category: maintenance
  language: en
  send_time: 2026-09-22 10:00
  subject: "AC plant room E2-F1-15 - maintenance tomorrow"
  text: |
    Tomorrow (Wednesday) from 09:00 to 17:00 technicians will service the
    air-handling unit in plant room E2-F1-15. The plant room is off limits
    during the work. The micro-classrooms around it (E2-F1-14, E2-F1-16) are
    not affected, but it may be a bit noisy.
  relevant: true
  hard: ["E2-F1-15 空调机房"]
  soft: []
  window: [2026-09-23 09:00, 2026-09-23 17:00]
- id: t20-c08
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-09-22 08:30
  subject: ""
  text: |
    【温馨提示】今天（周二）13:00-15:00 保洁对一楼两个开水间进行清洗消毒，期间开水间暂停使用，请提前接好水～
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-09-22 13:00, 2026-09-22 15:00]
- id: t20-c09
  map: cad
  category: security
  language: de
  send_time: 2026-09-25 08:00
  subject: "Trockenlabor E1d-F1-05 gesperrt"
  text: |
    Liebe Kolleginnen und Kollegen,

    aus dem Trockenlabor E1d-F1-05 wurden in der Nacht zwei Oszilloskope
    entwendet. Der Raum ist bis auf Weiteres für die Ermittlungen des
    Sicherheitsdienstes gesperrt. Die Nachbarlabore E1d-F1-04 und E1d-F1-06
    sind normal zugänglich.

    Sicherheitsdienst
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）"]
  soft: []
  window: [2026-09-25 08:00, open]
- id: t20-c10
  map: cad
  category: network
  language: mixed
  send_time: 2026-09-24 13:00
  subject: "Wi-Fi 改造 E2 micro classrooms"
  text: |
    【IT通知】This Saturday 9/26, 9:00-17:00, 我们将在 micro classrooms E2-F1-08, E2-F1-09, E2-F1-10 更换无线AP.
    这三间教室 Wi-Fi will be unstable. 其他教室 not affected.
  relevant: true
  hard: []
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-09-26 09:00, 2026-09-26 17:00]
- id: t20-c11
  map: cad
  category: vertical
  language: en
  send_time: 2026-09-22 18:00
  subject: "Freight and accessible lifts at E1c-F1-10 out of service Wednesday"
  text: |
    The freight lift and the accessible lift in the E1c-F1-10 lift lobby will be
    out of service tomorrow (Wednesday) from 10:00 to 16:00 for their annual
    inspection; the lift lobby in front of them will be fenced off. The
    passenger lifts in the E2-F1-01 entrance hall are running normally.
  relevant: true
  hard: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  soft: []
  window: [2026-09-23 10:00, 2026-09-23 16:00]
- id: t20-c12
  map: cad
  category: time
  language: zh
  send_time: 2026-09-23 17:00
  subject: "报告厅施工延期"
  text: |
    接上一则通知：报告厅 E1a-F1-01 的灯光音响安装进度延误，封闭时间延长至9月24日（周四）18:00，其他不变。
  relevant: true
  before: [t20-c03]
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-09-22 08:00, 2026-09-24 18:00]
- id: t20-c13
  map: cad
  category: weather
  language: zh
  send_time: 2026-09-23 07:45
  subject: "台风预警：阳台关闭"
  text: |
    受台风影响，今天12:00至明天（周四）20:00 一楼阳台关闭并上锁，请勿在阳台停留或晾晒物品。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-09-23 12:00, 2026-09-24 20:00]
- id: t20-c14
  map: cad
  category: service
  language: en
  send_time: 2026-09-24 11:00
  subject: "No hot water in the shower room on Friday"
  text: |
    The water heater for the shower room will be replaced on Friday 25 September.
    The shower room is closed from 08:00 to 20:00 that day. Toilets and the
    boiled-water rooms are not affected.
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2026-09-25 08:00, 2026-09-25 20:00]
- id: t20-c15
  map: cad
  category: negative
  language: zh
  send_time: 2026-09-22 09:30
  subject: ""
  text: |
    提醒一下：E1c-F1-05 教学实验室门口贴的"暂停使用"是上学期留下的，实验室现在是正常开放的，大家忽略就好，今天会撕掉。
  relevant: false
- id: t20-c16
  map: cad
  category: negative
  language: mixed
  send_time: 2026-09-25 18:00
  subject: "Floor renovation 取消 - E1b-F1-07 / E1b-F1-08"
  text: |
    Update: 本周末 E1b-F1-07、E1b-F1-08 的地面翻新 is cancelled, 施工队改到国庆后, date TBD.
    Both rooms stay open this weekend, 东西不用收了.
  relevant: true
  before: [t20-c06]
  lifted: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
- id: t20-c17
  map: cad
  category: foreign
  language: en
  send_time: 2026-09-21 11:00
  subject: "S3 building 2F corridor closed"
  text: |
    The 2nd-floor corridor of the SPST S3 building will be closed on
    Wednesday 23 September for ceiling repair. Staff in S3 please use the
    east staircase. No other buildings are affected.
  relevant: false
- id: t20-c18
  map: cad
  category: foreign
  language: zh
  send_time: 2026-09-24 09:30
  subject: "生命学院L楼实验室断电"
  text: |
    生命科学与技术学院L楼一楼实验室9月26日8:00-18:00停电检修，请L楼各课题组提前转移冰箱内样品。
  relevant: false
- id: t20-c19
  map: cad
  category: foreign
  language: de
  send_time: 2026-09-23 13:00
  subject: "Bibliothek: Lesesaal im 3. Stock geschlossen"
  text: |
    Der Lesesaal im 3. Stock der Universitätsbibliothek bleibt vom 24. bis
    27. September wegen Wartung der Klimaanlage geschlossen. Die übrigen
    Etagen der Bibliothek sind geöffnet.
  relevant: false
- id: t20-c20
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-09-23 12:00
  subject: "Seminar Thursday in the meeting room"
  text: |
    Reminder: this Thursday at 16:00 Prof. Kneip's group presents its recent
    work on event-based odometry in the meeting room (会议室). Coffee from 15:45.
  relevant: false
- id: t20-c21
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-09-24 18:30
  subject: ""
  text: |
    失物招领：今天下午在 E2-F1-16 微型教室捡到一个32G的U盘（银色），已交到一楼值班室，失主请带证件领取。
  relevant: false
- id: t20-c22
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-09-25 08:00
  subject: "食堂中秋特供菜单"
  text: |
    中秋佳节，一食堂今日特供：桂花糖藕、清蒸鲈鱼、红烧狮子头、鲜肉月饼（限量500个）。
    另外，学院在E1a-F1-01 报告厅门口放了月饼券，今天下班前可以自取。
  relevant: false
- id: t20-c23
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-09-21 09:15
  subject: "SIST Teaching Newsletter - week 4"
  text: |
    Teaching newsletter, week 4

    * Digital Circuits lab sessions continue in teaching lab E1c-F1-01 on
      Tuesdays and Thursdays; bring your own breadboard.
    * The "Intro to Robotics" guest lecture on 29 September will be in the
      lecture hall E1a-F1-01. Registration opens next week.
    * Office hours of the TAs are now posted on the door of E1d-F1-11.
    * Reminder: eating is not allowed in the micro-classrooms.
  relevant: false
- id: t20-c24
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-09-22 20:15
  subject: ""
  text: |
    TA office hours 这周改到周三 3-5pm, 地点 E1d-F1-10 办公室, 有问题直接来找我 :)
  relevant: false
- id: t20-c25
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-09-26 10:00
  subject: "Lab coat rule in teaching labs"
  text: |
    A friendly reminder that lab coats and safety glasses are required in
    teaching labs E1c-F1-06 and E1c-F1-08 from next week on. Spare coats are
    available from the lab technician in E1c-F1-07.
  relevant: false
