# Blind test13 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t13-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-05-04 08:40
  subject: "1D-101 meeting room unavailable on Tuesday"
  text: |
    Dear colleagues,

    the meeting room 1D-101 on the ground floor of the D sector will be closed on
    Tuesday 5 May from 08:00 to 18:00 while the new video conferencing system is
    installed. Cables will run loose across the floor inside the room, so please do
    not enter it during the work. If you had booked 1D-101 for that day, your booking
    has been moved to the VIP conference room 1B-109, which is available as usual.

    Best regards,
    Wang Lei, Facility Management
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-05-05 08:00, 2026-05-05 18:00]
- id: t13-p02
  map: paper
  category: closure
  language: en
  send_time: 2026-05-04 13:15
  subject: "CORRECTION: video conferencing installation - wrong room number"
  text: |
    Apologies, this morning's message had the wrong room number.
    The video conferencing installation on Tuesday 5 May (08:00-18:00) takes place in
    the meeting room one floor up, 1D-201 - NOT in 1D-101. Room 1D-101 can be used
    normally on Tuesday. Bookings for 1D-201 have been moved to 1B-109.

    Wang Lei, FM
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-05-05 08:00, 2026-05-05 18:00]
  before: [t13-p01]
  lifted: [E1d-F1-07]
- id: t13-p03
  map: paper
  category: renovation
  language: zh
  send_time: 2026-05-04 10:00
  subject: "B区一楼部分房间翻新通知"
  text: |
    各位老师、同学：

    因教学条件改善工程需要，B区一楼 1B-104 至 1B-108 之间的双号房间将于
    5月5日（周二）早上8点起进行墙面和地面翻新，工期预计到5月15日（周五）18:00。
    施工期间上述房间内禁止进入；同一区间的单号教室照常上课。
    B区一楼走廊不受影响，可正常通行。

    信息学院综合办公室
  relevant: true
  hard: [E1b-F1-03, E1b-F1-04, E1b-F1-05]
  soft: []
  window: [2026-05-05 08:00, 2026-05-15 18:00]
- id: t13-p04
  map: paper
  category: end
  language: zh
  send_time: 2026-05-08 17:30
  subject: "回复：B区一楼部分房间翻新通知"
  text: |
    各位好，
    1B-104 和 1B-106 的翻新已经提前完工，今天起恢复使用。
    1B-108 还要继续铺地板，仍然不能进入，预计下周五（5月15日）18点前完工。

    > 原通知：B区一楼 1B-104 至 1B-108 之间的双号房间将于5月5日起进行墙面和地面翻新……
  relevant: true
  hard: [E1b-F1-05]
  soft: []
  window: [2026-05-08 17:30, 2026-05-15 18:00]
  before: [t13-p03]
  lifted: [E1b-F1-03, E1b-F1-04]
- id: t13-p05
  map: paper
  category: cleaning
  language: en
  send_time: 2026-05-04 16:00
  subject: "FLOOR WAXING - 2nd floor lobby - tonight"
  text: |
    FLOOR WAXING
    2nd floor lobby (the open area in front of the lifts)
    Tonight, Mon 4 May, 20:00 - 02:00
    Floor wet and slippery. No walking, no trolleys, no robots.
    The ground floor lobby is NOT affected.
    -- Cleaning team
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2026-05-04 20:00, 2026-05-05 02:00]
- id: t13-p06
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-05-05 09:30
  subject: "【通知】周三下午 SIST Career Fair @ 一楼大厅"
  text: |
    Hi all，
    本周三（5月6日）13:30–17:00 在一楼大厅举办 SIST Career Fair，预计 30+ 家企业设摊，
    人会非常多 😅
    大厅不封闭，但是通行会比较困难。如果只是路过，please try to avoid the lobby，
    可以走 C 区的走廊绕一下。
    Thanks！
    学生会 Student Union
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-05-06 13:30, 2026-05-06 17:00]
- id: t13-p07
  map: paper
  category: vertical
  language: en
  send_time: 2026-05-06 08:05
  subject: "Lift maintenance in the D sector - Thursday morning"
  text: |
    Please note: the two passenger lifts in the D sector (the pair opening onto the
    D-sector main corridor) will be serviced on Thursday 7 May from 09:00 to 12:00
    and cannot be used during that time.
    The lifts at the main lobby and the lift at the end of the B corridor run
    normally. Goods for the D sector upstairs should be taken up with the lobby lifts.

    Building Services
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-05-07 09:00, 2026-05-07 12:00]
- id: t13-p08
  map: paper
  category: end
  language: en
  send_time: 2026-05-07 11:50
  subject: "RE: Lift maintenance in the D sector - Thursday morning"
  text: |
    Update: lift E2-P3 has passed its inspection and is back in service.
    E2-P4 needs a new door sensor and stays out of service until the repair is done
    (we expect the part early next week). Sorry for the inconvenience.

    > Please note: the two passenger lifts in the D sector (the pair opening onto the
    > D-sector main corridor) will be serviced on Thursday 7 May from 09:00 to 12:00 ...
  relevant: true
  hard: [E2-P4]
  soft: []
  window: [2026-05-07 11:50, open]
  before: [t13-p07]
  lifted: [E2-P3]
- id: t13-p09
  map: paper
  category: network
  language: zh
  send_time: 2026-05-07 10:20
  subject: "无线网络维护通知"
  text: |
    信息中心通知：
    5月8日（周五）14:00–16:30 将更换B区二楼主走廊的无线AP，期间该走廊 Wi-Fi 信号会时断时续。
    其他区域及楼层网络不受影响。给您带来的不便，敬请谅解。
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01]
  window: [2026-05-08 14:00, 2026-05-08 16:30]
- id: t13-p10
  map: paper
  category: security
  language: en
  send_time: 2026-05-05 10:40
  subject: "Office 1B-212 sealed off"
  text: |
    After an attempted break-in last night, Prof. Kneip's office upstairs in the
    B sector (1B-212) is sealed off for the police until further notice. Nobody may
    enter, including cleaning staff and delivery robots.
    Prof. Kneip's ground floor office 1B-112 is not affected - please leave his mail
    and parcels there.

    Campus Security
  relevant: true
  hard: [E1b-F2-07]
  soft: []
  window: [2026-05-05 10:40, open]
- id: t13-p11
  map: paper
  category: end
  language: mixed
  send_time: 2026-05-08 09:00
  subject: "1B-212 已解封 / released"
  text: |
    警方已完成取证，1B-212 办公室今天上午起解除封闭，恢复正常使用。
    The police have finished; office 1B-212 is released and can be accessed as normal again.
    保卫处 Campus Security
  relevant: true
  hard: []
  soft: []
  before: [t13-p10]
  lifted: [E1b-F2-07]
- id: t13-p12
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-05-04 11:00
  subject: "SIST Seminar: Active SLAM in dynamic environments"
  text: |
    Speaker: Dr. Lisa Meyer (ETH Zurich)
    Time: Wednesday 6 May, 16:00-17:30
    Venue: meeting room 1D-201
    Abstract: We present an active SLAM approach that ... All welcome; coffee and
    snacks will be provided.
  relevant: false
- id: t13-p13
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-05-04 07:30
  subject: "本周第二食堂菜单"
  text: |
    第二食堂本周特色菜：
    周一 红烧肉　周二 麻婆豆腐　周三 清蒸鲈鱼　周四 糖醋里脊
    周五晚间供应小火锅，欢迎品尝！
  relevant: false
- id: t13-p14
  map: paper
  category: foreign
  language: zh
  send_time: 2026-05-05 14:00
  subject: "生命学院大楼停水通知"
  text: |
    因地下管道维修，生命科学与技术学院大楼5月6日（周三）9:00-15:00 停水，
    一楼至三楼所有实验室请提前储水，实验用纯水系统同时暂停。
    后勤保障处
  relevant: false
- id: t13-p15
  map: paper
  category: crowd
  language: de
  send_time: 2026-05-05 18:20
  subject: "Besuch der Delegation aus Aachen am Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Mittwoch, 6. Mai, besucht uns eine Delegation der RWTH Aachen (ca. 25 Personen).
    Von 10:00 bis 11:30 Uhr fuehren wir die Gruppe durch den Hauptflur des D-Bereichs
    im Erdgeschoss zu den Laboren. Der Flur bleibt offen, es wird aber eng - bitte
    meiden Sie ihn in dieser Zeit nach Moeglichkeit.
    Die anschliessende Praesentation findet im VIP-Konferenzraum 1B-109 statt.

    Viele Gruesse
    Joerg Schaefer, International Office
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-05-06 10:00, 2026-05-06 11:30]
- id: t13-p16
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-05-06 19:00
  subject: "Abendessen mit unseren Gaesten"
  text: |
    Hallo zusammen,
    das Abendessen mit der Delegation findet am Donnerstag um 19 Uhr im Restaurant am
    Zhangjiang-Platz statt. Gebt mir bitte bis morgen Mittag Bescheid, ob ihr kommt.
    Gruesse, Jörg
  relevant: false
- id: t13-p17
  map: paper
  category: weather
  language: en
  send_time: 2026-05-08 15:00
  subject: "Typhoon warning - balconies closed, outdoor transport suspended"
  text: |
    Due to the yellow typhoon warning issued this afternoon, the balconies of the
    B sector on both floors are closed from 18:00 today until the warning is lifted;
    the balcony doors will be locked.
    Outdoor transport between buildings, including robot deliveries across the
    campus grounds, is suspended for the same period.
    Indoor corridors and rooms are not affected.

    Emergency Management Office
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL, outdoor]
  soft: []
  window: [2026-05-08 18:00, open]
- id: t13-p18
  map: paper
  category: end
  language: zh
  send_time: 2026-05-10 08:30
  subject: "台风黄色预警解除"
  text: |
    台风黄色预警已于今天早上7点解除。
    B区一楼、二楼阳台恢复开放，校园内室外运输（含机器人配送）恢复正常。
    应急管理办公室
  relevant: true
  hard: []
  soft: []
  before: [t13-p17]
  lifted: [E1b-F1-BAL, E1b-F2-BAL, outdoor]
- id: t13-p19
  map: paper
  category: security
  language: mixed
  send_time: 2026-05-06 16:00
  subject: "Fire drill 消防演练 - Thu 7 May 15:00"
  text: |
    各位：
    Fire drill this Thursday, 7 May, 15:00–15:30.
    警报响起后，B区人员请经 B区一楼主走廊 撤离到一楼大厅，再从正门出去。
    During the drill the B-sector ground floor main corridor and the main lobby are
    evacuation routes: no carts, no robots, nothing parked there —— 请务必保持畅通。
    集合点 Assembly point: 楼前草坪 the lawn in front of the main entrance.
    安全办 Safety Office
  relevant: true
  hard: [E1b-F1-COR-01, E1-F1-COR-01]
  soft: []
  window: [2026-05-07 15:00, 2026-05-07 15:30]
- id: t13-p20
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-05-04 09:10
  subject: "Action required: your password expires in 7 days"
  text: |
    Dear user, your campus account password will expire in 7 days. Please change it
    on the IT self-service portal. Reminder: IT staff will never ask for your
    password by email or WeChat.
  relevant: false
- id: t13-p21
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-05-07 12:00
  subject: "停车场 re-painting this Saturday"
  text: |
    Dear all，
    行政楼地下停车场 B1 层周六（May 9）重新划线，当天请停到体育馆旁边的地面停车场。
    Thanks for your understanding!
    保卫处
  relevant: false
- id: t13-p22
  map: paper
  category: maintenance
  language: en
  send_time: 2026-05-04 08:00
  subject: "Facility News - week 19"
  text: |
    FACILITY NEWS, week of 4 May

    1) Mon 4 May, afternoon: the coffee machine in the staff pantry is descaled.
    2) Wed 6 May, 19:00-23:00: the ceiling lights in the C-sector ground floor main
       corridor are replaced. A scissor lift will stand in the corridor and the
       corridor is closed to all traffic during the work - please use the lobby or
       the path outside instead.
    3) Fri 8 May: window cleaning of the lecture hall 1C-101 from the outside; the
       lecture hall stays in use.
    4) Reminder: please do not block fire doors with boxes.

    Your FM team
  relevant: true
  hard: [E1c-F1-COR-01]
  soft: []
  window: [2026-05-06 19:00, 2026-05-06 23:00]
- id: t13-p23
  map: paper
  category: time
  language: zh
  send_time: 2026-05-06 07:50
  subject: "转发：C区一楼走廊换灯"
  text: |
    【更新】刚跟物业确认，今晚C区一楼主走廊换灯只到 21:30 就结束，比原来说的早，
    21:30 以后走廊就可以正常走了。开始时间不变。

    ---- 转发的消息 ----
    > Wed 6 May, 19:00-23:00: the ceiling lights in the C-sector ground floor main
    > corridor are replaced ... the corridor is closed to all traffic during the work
  relevant: true
  hard: [E1c-F1-COR-01]
  soft: []
  window: [2026-05-06 19:00, 2026-05-06 21:30]
  before: [t13-p22]
- id: t13-p24
  map: paper
  category: negative
  language: en
  send_time: 2026-05-07 09:00
  subject: "Saturday power cut - SIST building not affected"
  text: |
    The planned power cut on Saturday 9 May (08:00-12:00) only concerns the library
    and the gymnasium. The SIST building, including all lifts and the server room,
    is NOT affected and operates normally.
  relevant: false
- id: t13-p25
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-05-05 08:30
  subject: "B区二楼卫生间临时关闭"
  text: |
    后勤通知：
    B区二楼的卫生间和淋浴间因下水管道堵塞，今天（5月5日）10:00 至 17:00 封闭维修，
    暂停使用。请使用一楼或C区、D区的卫生间。B区二楼走廊正常通行。
    谢谢配合！
  relevant: true
  hard: [E1b-F2-WR, E1b-F2-MR, E1b-F2-SHOWER]
  soft: []
  window: [2026-05-05 10:00, 2026-05-05 17:00]
- id: t13-p26
  map: paper
  category: closure
  language: en
  send_time: 2026-05-06 12:00
  subject: "Board meeting - VIP room on the 2nd floor"
  text: |
    On Friday 8 May from 09:00 to 12:00 the university board meets in the VIP
    conference room on the second floor. The room is restricted during the meeting:
    badge access only, no service robots inside.
    The VIP room downstairs (1B-109) stays open as usual for the department lunch.

    President's Office
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2026-05-08 09:00, 2026-05-08 12:00]
- id: t13-p27
  map: paper
  category: cleaning
  language: en
  send_time: 2026-05-07 17:00
  subject: "Pest control - D sector, 2nd floor, Saturday"
  text: |
    Pest control will treat the D sector on the 2nd floor on Saturday 9 May from
    08:00 to 14:00. All rooms and corridors of the D sector on the 2nd floor are
    closed during the treatment and the airing afterwards.
    The D sector on the ground floor is not affected. The rest of the 2nd floor
    (B and C sectors, lobby) stays open.

    Facility Management
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-05-09 08:00, 2026-05-09 14:00]
- id: t13-p28
  map: paper
  category: end
  language: en
  send_time: 2026-05-09 12:10
  subject: "D sector 2nd floor reopened"
  text: |
    The treatment finished early and the rooms have been aired. The D sector on the
    2nd floor is open again from now on.
    FM
  relevant: true
  hard: []
  soft: []
  before: [t13-p27]
  lifted: [E1d-F2]
- id: t13-p29
  map: paper
  category: closure
  language: zh
  send_time: 2026-05-08 10:00
  subject: "张佳杰老师办公室搬家"
  text: |
    各位同学：
    张佳杰老师的办公室（B区一楼）本周六5月9日 9:00-16:00 搬家，门口和室内都会堆满纸箱，
    期间请不要进入该办公室送件。快递和文件请放到一楼大厅前台代收，周一再转交。
  relevant: true
  hard: [E1b-F1-06]
  soft: []
  window: [2026-05-09 09:00, 2026-05-09 16:00]
- id: t13-p30
  map: paper
  category: closure
  language: en
  send_time: 2026-05-05 15:30
  subject: "Classroom 1A-205 closed Wednesday morning (2nd floor, C sector)"
  text: |
    The classroom 1A-205 on the 2nd floor of the C sector is closed on Wednesday
    6 May from 08:00 to 12:00 for the installation of a new projector.
    All other rooms on the 2nd floor and the C-sector corridor remain open as usual.
  relevant: true
  hard: [E1c-F2-03]
  soft: []
  window: [2026-05-06 08:00, 2026-05-06 12:00]
- id: t13-p31
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-05-06 09:15
  subject: "B区东头楼梯间 handrail 更换"
  text: |
    各位：
    B区东头的楼梯间（就是二楼 Tom Kneip 老师 1B-212 办公室旁边那个）周四、周五
    （5月7日-8日）每天 8:00–18:00 更换扶手，楼梯间全封闭。
    Please use the other stairwells or the lifts. B区走廊本身不受影响。
  relevant: true
  hard: [E1-ST-06]
  soft: []
  window: [2026-05-07 08:00, 2026-05-08 18:00]
- id: t13-p32
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-05-05 12:30
  subject: "学术讲座：大模型时代的机器人"
  text: |
    讲座时间：5月8日（周五）14:00-15:30
    地点：一楼报告厅 1C-101
    主讲人：李明 教授
    欢迎全校师生参加，现场提供同声传译。
  relevant: false
- id: t13-p33
  map: paper
  category: security
  language: mixed
  send_time: 2026-05-06 18:40
  subject: "Mars Lab 楼上 laser calibration，请勿进入"
  text: |
    Hi everyone,
    明天（5月7日）13:00–17:00 我们在楼上的 Mars Lab（1D-205）做 Class 3B 激光雷达标定，
    laser safety 原因，期间实验室门口会挂警示牌，任何人 / 任何机器人都不要进去。
    楼下的 Mars Lab（1D-105）正常开放，有事可以去楼下找我们。
    —— Mars Lab, Soeren's group
  relevant: true
  hard: [E1d-F2-13]
  soft: []
  window: [2026-05-07 13:00, 2026-05-07 17:00]
- id: t13-p34
  map: paper
  category: renovation
  language: de
  send_time: 2026-05-07 08:20
  subject: "Teppichaustausch in der Buerosuite 1D-103"
  text: |
    Liebe Kolleginnen und Kollegen,

    in der Buerosuite 1D-103 im Erdgeschoss (Raeume 1D-103.A bis 1D-103.E, u. a. das
    Buero von Prof. Sören Schwertfeger) wird am Freitag, 8. Mai, ab 7 Uhr der Teppich
    ausgetauscht. Die fuenf Bueros und der kleine Flur, der sie verbindet, sind bis
    voraussichtlich 17 Uhr gesperrt. Der Besprechungsraum 1D-101 und der Hauptflur
    des D-Bereichs sind nicht betroffen.

    Mit freundlichen Gruessen
    Gebaeudemanagement
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12, E1d-F1-COR-03]
  soft: []
  window: [2026-05-08 07:00, 2026-05-08 17:00]
- id: t13-p35
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-05-06 14:10
  subject: "New drinking water dispensers"
  text: |
    On Thursday the drinking water dispensers (in the ground floor lobby and in the
    B-sector corridor on the 2nd floor) will be swapped for new models. Each swap
    takes about ten minutes and does not block any corridor. Please report leaks to
    the FM hotline.
  relevant: false
# ---------------------------------------------------------------- utm
- id: t13-u01
  map: utm
  category: vertical
  language: en
  send_time: 2026-05-04 09:20
  subject: "Two lobby lifts out of service Tue-Wed"
  text: |
    Dear all,
    the two lifts side by side at the west end of the main lobby (next to room
    E1c-F1-10, close to the lecture hall) will be out of service from Tuesday
    5 May 08:00 to Wednesday 6 May 18:00 for the replacement of their control units.
    The lift at the east end of the lobby (towards the B corridor) and the two lifts
    in the D sector are not affected.

    Building Services
  relevant: true
  hard: [E1-P1, E1-S1]
  soft: []
  window: [2026-05-05 08:00, 2026-05-06 18:00]
- id: t13-u02
  map: utm
  category: end
  language: mixed
  send_time: 2026-05-06 10:00
  subject: "RE: Two lobby lifts out of service —— S1 已恢复"
  text: |
    Update：大厅西头两部电梯里的 S1 那部 control unit 已经换好，今天上午起恢复运行 ✅
    P1 还在调试，continues to be out of service until Monday 11 May 12:00.
    Sorry for the delay！

    > the two lifts side by side at the west end of the main lobby ... will be out of
    > service from Tuesday 5 May 08:00 to Wednesday 6 May 18:00
  relevant: true
  hard: [E1-P1]
  soft: []
  window: [2026-05-06 10:00, 2026-05-11 12:00]
  before: [t13-u01]
  lifted: [E1-S1]
- id: t13-u03
  map: utm
  category: renovation
  language: zh
  send_time: 2026-05-05 11:00
  subject: "C区二楼教室改造施工"
  text: |
    各位师生：
    C区二楼 1A-201 至 1A-205 号房间自5月6日（周三）早上8点起进行智慧教室改造，
    施工期间上述房间全部封闭，直至另行通知。原定在这些房间的课程已调整到B区教室，
    请留意教务系统。C区二楼走廊保持开放。
    教务处
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03, E1c-F2-07]
  soft: []
  window: [2026-05-06 08:00, open]
- id: t13-u04
  map: utm
  category: end
  language: zh
  send_time: 2026-05-08 16:00
  subject: "C区二楼改造进展：1A-204 恢复使用"
  text: |
    各位好：
    C区二楼改造中，1A-204 已先行完工，自即日起恢复使用；
    1A-201、1A-203、1A-205 仍在施工，继续封闭，开放时间另行通知。
    教务处
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-05-08 16:00, open]
  before: [t13-u03]
  lifted: [E1c-F2-07]
- id: t13-u05
  map: utm
  category: cleaning
  language: en
  send_time: 2026-05-06 15:45
  subject: "Lecture hall 1C-101 - carpet cleaning overnight Thursday"
  text: |
    The carpet of the lecture hall 1C-101 will be shampooed on Thursday night.
    The hall is closed from Thursday 7 May 18:00 until Friday 8 May 07:00; the
    carpet needs to dry, so please keep out completely, robots included.
    The lobby in front of the hall is open as usual.

    Cleaning Services
  relevant: true
  hard: [E1a-F1-01]
  soft: []
  window: [2026-05-07 18:00, 2026-05-08 07:00]
- id: t13-u06
  map: utm
  category: crowd
  language: zh
  send_time: 2026-05-08 09:00
  subject: "今天下午讲座散场提醒"
  text: |
    今天（5月8日）报告厅的全校讲座预计 15:30 结束，届时约300人会经一楼大厅离开大楼。
    15:30–16:00 大厅人流密集，请各课题组尽量不要在这段时间安排机器人经过大厅，
    大厅本身不封闭。
    学院办公室
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-05-08 15:30, 2026-05-08 16:00]
- id: t13-u07
  map: utm
  category: network
  language: mixed
  send_time: 2026-05-05 17:20
  subject: "Wi-Fi upgrade in 1A-207 / 1A-209"
  text: |
    Dear all,
    周四（5月7日）09:00–11:00 IT 在 C区二楼 1A-207 和 1A-209 两间教室更换 AP，
    期间这两间教室内 eduroam 和 ShanghaiTech Wi-Fi 都不可用。
    Other rooms on that floor are fine. 有问题请联系 IT helpdesk.
  relevant: true
  hard: []
  soft: [E1c-F2-04, E1c-F2-05]
  window: [2026-05-07 09:00, 2026-05-07 11:00]
- id: t13-u08
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-05-04 10:30
  subject: "Library: overdue books reminder"
  text: |
    Dear reader, the following items are overdue: "Probabilistic Robotics"
    (due 30 April). Please return them at the library service desk or renew online.
  relevant: false
- id: t13-u09
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-05-05 09:00
  subject: "工会春季健步走活动报名"
  text: |
    各位教职工：
    学校工会将于5月16日（周六）上午举办春季健步走活动，路线环绕校园一周。
    请于5月12日前在OA系统报名，参加者可领取纪念T恤一件。
  relevant: false
- id: t13-u10
  map: utm
  category: foreign
  language: en
  send_time: 2026-05-06 08:30
  subject: "SPST building: fume hood test, evacuate 2nd floor labs"
  text: |
    Fume hood airflow tests will be carried out in the School of Physical Science and
    Technology (SPST) building on Thursday 7 May, 10:00-12:00. The 2nd floor labs of
    the SPST building must be evacuated during the tests.
  relevant: false
- id: t13-u11
  map: utm
  category: security
  language: mixed
  send_time: 2026-05-05 14:20
  subject: "可疑包裹 / suspicious package - C区侧门"
  text: |
    紧急通知 URGENT：
    C区一楼侧门（楼梯间旁边那个出口）里面的小过道发现一个无人认领的包裹，
    保卫处已拉警戒线。The short passage inside the C-sector side exit is closed
    until further notice —— 请走大厅正门进出 use the main entrance.
  relevant: true
  hard: [E1c-F1-COR-02]
  soft: []
  window: [2026-05-05 14:20, open]
- id: t13-u12
  map: utm
  category: end
  language: en
  send_time: 2026-05-05 16:05
  subject: "All clear - C-sector side exit"
  text: |
    All clear: the package near the C-sector side exit belonged to a courier and was
    harmless. The cordon has been removed and the passage is open again.
    Campus Security
  relevant: true
  hard: []
  soft: []
  before: [t13-u11]
  lifted: [E1c-F1-COR-02]
- id: t13-u13
  map: utm
  category: weather
  language: zh
  send_time: 2026-05-07 05:50
  subject: "暴雨橙色预警：暂停室外配送"
  text: |
    气象台发布暴雨橙色预警。今天（5月7日）06:00 至 20:00 校园内暂停一切室外运输，
    配送机器人请不要出楼。
    另：D区一楼后门进来的那段小过道有雨水倒灌，地面湿滑，能绕开的话请尽量绕开。
    其他室内区域正常。
    后勤保障处
  relevant: true
  hard: [outdoor]
  soft: [E1d-F1-COR-02]
  window: [2026-05-07 06:00, 2026-05-07 20:00]
- id: t13-u14
  map: utm
  category: cleaning
  language: en
  send_time: 2026-05-07 13:00
  subject: "Deep cleaning of even-numbered rooms, C sector ground floor"
  text: |
    On Saturday 9 May from 09:00 to 15:00 the cleaning contractor will deep-clean
    all even-numbered rooms along the C-sector ground floor corridor, including the
    robotics training lab. The rooms are closed while the floors dry; the corridor
    itself and the odd-numbered rooms are not affected.
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  soft: []
  window: [2026-05-09 09:00, 2026-05-09 15:00]
- id: t13-u15
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-05-06 20:15
  subject: "Robotics club meetup 周四晚上"
  text: |
    Hey guys 👋
    Robotics club meetup this Thursday 19:00 @ 1A-106（机器人实训室），
    这次主题是 ROS 2 navigation，pizza provided 🍕 欢迎带朋友来！
  relevant: false
- id: t13-u16
  map: utm
  category: negative
  language: zh
  send_time: 2026-05-04 15:00
  subject: "东侧大厅电梯年检取消"
  text: |
    原定本周进行的大厅东头电梯（B区走廊尽头那部）年检经与检测单位协商推迟到六月，
    本周该电梯正常运行，不停用。特此说明。
    设备科
  relevant: false
- id: t13-u17
  map: utm
  category: time
  language: en
  send_time: 2026-05-05 16:40
  subject: "Exam desks stored in the C-sector toilet hallway"
  text: |
    From tomorrow morning (Wednesday 6 May, 07:00) until Friday 8 May at 17:00 the
    exam desks will be stored in the small hallway in front of the C-sector ground
    floor toilets. The hallway is blocked during that time; please use the toilets in
    the B sector meanwhile. The C-sector main corridor is not affected.
  relevant: true
  hard: [E1c-F1-COR-03]
  soft: []
  window: [2026-05-06 07:00, 2026-05-08 17:00]
- id: t13-u18
  map: utm
  category: service
  language: en
  send_time: 2026-05-06 17:30
  subject: "Water delivery - 2nd floor lobby Thursday morning"
  text: |
    Thursday 7 May, 08:00-10:00: the new water bottles for the whole building are
    delivered to the 2nd floor lobby and unpacked there. Pallets will stand in front
    of the lifts, so the area will be crowded and narrow - please avoid it if you can.
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-05-07 08:00, 2026-05-07 10:00]
- id: t13-u19
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-05-07 10:10
  subject: "Gastvortrag im Hoersaal 1C-101"
  text: |
    Liebe Studierende,
    am Montag, 11. Mai, haelt Prof. Dr. Katrin Mueller (TU München) um 14 Uhr einen
    Gastvortrag zum Thema "Semantische Karten fuer mobile Roboter" im Hoersaal 1C-101.
    Der Vortrag ist oeffentlich, eine Anmeldung ist nicht noetig.
  relevant: false
- id: t13-u20
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-05-08 11:30
  subject: "校园班车时刻调整"
  text: |
    自5月11日起，地铁站至校园的班车早高峰加开 7:40、8:10 两班，
    晚班末班车推迟至 22:30。详见校园APP。
  relevant: false
# ---------------------------------------------------------------- demo
- id: t13-d01
  map: demo
  category: vertical
  language: de
  send_time: 2026-05-04 08:15
  subject: "Wartung Aufzug 1 am Dienstag"
  text: |
    Liebe Kolleginnen und Kollegen,

    Aufzug 1 wird am Dienstag, 5. Mai, von 8:00 bis 16:00 Uhr gewartet und ist in
    dieser Zeit auf beiden Etagen ausser Betrieb. Aufzug 2 faehrt normal - bitte
    nutzen Sie ihn fuer Transporte ins Obergeschoss.

    Ihre Haustechnik
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-05-05 08:00, 2026-05-05 16:00]
- id: t13-d02
  map: demo
  category: end
  language: de
  send_time: 2026-05-05 14:05
  subject: "Aufzug 1 wieder in Betrieb"
  text: |
    Kurze Info: Die Wartung ist frueher fertig geworden. Aufzug 1 ist seit 14 Uhr
    wieder in Betrieb.
    Haustechnik
  relevant: true
  hard: []
  soft: []
  before: [t13-d01]
  lifted: [SB-E1-F1, SB-E1-F2]
- id: t13-d03
  map: demo
  category: vertical
  language: en
  send_time: 2026-05-07 09:00
  subject: "Both elevators off on Saturday morning"
  text: |
    Both elevators of the building will be shut down on Saturday 9 May from 06:00 to
    10:00 for the annual safety inspection by the authorities. There is no way to
    reach the 2nd floor without stairs during that time.

    Building Management
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-05-09 06:00, 2026-05-09 10:00]
- id: t13-d04
  map: demo
  category: end
  language: en
  send_time: 2026-05-09 08:30
  subject: "Elevator 2 released early"
  text: |
    Elevator 2 has passed the inspection and is running again as of now.
    Elevator 1 is still being inspected and stays off until 10:00 as announced.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-05-09 08:30, 2026-05-09 10:00]
  before: [t13-d03]
  lifted: [SB-E2-F1, SB-E2-F2]
- id: t13-d05
  map: demo
  category: renovation
  language: de
  send_time: 2026-05-05 10:30
  subject: "Malerarbeiten im Obergeschoss, Bereich A"
  text: |
    Hallo zusammen,

    von Mittwoch, 6. Mai, 7 Uhr bis Freitag, 8. Mai, 18 Uhr werden im Obergeschoss
    im Bereich A die Raeume 2A-201 bis 2A-204 gestrichen. Die Raeume sind in dieser
    Zeit gesperrt; bitte raeumt eure Schreibtische bis Dienstagabend frei.
    Der Flur im Bereich A, die Toilette 2A-205 und die uebrigen Bueros bleiben
    zugaenglich.

    Viele Gruesse
    Lukas Brandt (Hausverwaltung)
  relevant: true
  hard: [SBa-F2-01, SBa-F2-02, SBa-F2-03, SBa-F2-04]
  soft: []
  window: [2026-05-06 07:00, 2026-05-08 18:00]
- id: t13-d06
  map: demo
  category: network
  language: mixed
  send_time: 2026-05-06 09:40
  subject: "二楼 server room 空调维修 + Wi-Fi 提醒"
  text: |
    各位好，
    今天 13:00–17:00 维修二楼的 server room（2B-290）的精密空调，机房门会一直开着，
    里面有梯子和工具，非维修人员（包括机器人）请勿进入。一楼的机房不受影响。
    维修期间交换机会重启几次，二楼 B 区走廊的 Wi-Fi 会断断续续，
    please avoid relying on Wi-Fi there this afternoon.
    IT Service Desk
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2-COR]
  window: [2026-05-06 13:00, 2026-05-06 17:00]
- id: t13-d07
  map: demo
  category: crowd
  language: en
  send_time: 2026-05-06 11:00
  subject: "Open Lab Day at the robotics lab - Friday afternoon"
  text: |
    Hi everyone,
    on Friday 8 May, 14:00-17:00, the robotics lab (1C-102) holds its Open Lab Day.
    We expect school groups queuing at the C-sector end of the ground floor corridor,
    right outside the lab. The corridor stays open, but it will be packed - please
    avoid it if you can. The A and B corridors are free as usual.
  relevant: true
  hard: []
  soft: [SBc-F1-COR]
  window: [2026-05-08 14:00, 2026-05-08 17:00]
- id: t13-d08
  map: demo
  category: cleaning
  language: de
  send_time: 2026-05-07 15:30
  subject: "Eingangshalle wird gewachst - Freitagnacht"
  text: |
    Achtung: Die Eingangshalle im Erdgeschoss wird von Freitag, 8. Mai, 19:00 Uhr bis
    Samstag, 9. Mai, 06:00 Uhr gewachst und darf in dieser Zeit nicht betreten oder
    befahren werden. Bitte benutzt den Seiteneingang am A-Flur.
    Reinigungsdienst
  relevant: true
  hard: [SB-F1-LOBBY]
  soft: []
  window: [2026-05-08 19:00, 2026-05-09 06:00]
- id: t13-d09
  map: demo
  category: closure
  language: en
  send_time: 2026-05-06 16:20
  subject: "Noah Fischer's office closed Thursday"
  text: |
    Noah Fischer's office will be closed all day on Thursday 7 May (08:00-18:00)
    for a mould inspection; the inspectors need the room empty and the door shut.
    Noah will work from the meeting room 1B-103 that day - deliveries for him can go
    there.
  relevant: true
  hard: [SBc-F1-07]
  soft: []
  window: [2026-05-07 08:00, 2026-05-07 18:00]
- id: t13-d10
  map: demo
  category: renovation
  language: zh
  send_time: 2026-05-05 17:45
  subject: "陈美老师二楼办公室更换地毯"
  text: |
    各位：
    Mei Chen（陈美）老师楼上的办公室 5月7日（周四）全天更换地毯，8:00-18:00 办公室内
    不能进入。陈老师当天在一楼的办公室办公，找她或者送文件请去一楼。
  relevant: true
  hard: [SBc-F2-07]
  soft: []
  window: [2026-05-07 08:00, 2026-05-07 18:00]
- id: t13-d11
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-05-04 12:10
  subject: "Kaffeekueche - bitte Tassen spuelen"
  text: |
    Liebe alle,
    in der Kueche (1C-108) stapeln sich wieder die Tassen. Bitte spuelt euer Geschirr
    selbst oder raeumt es in die Spuelmaschine. Ab naechster Woche gibt es einen
    Putzplan an der Kuehlschranktuer. Danke!
    Jonas
  relevant: false
- id: t13-d12
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-05-05 09:05
  subject: "Reminder: travel reimbursement deadline"
  text: |
    Dear colleagues, please submit all travel reimbursement forms for April by
    Friday 8 May. Late claims will be processed in the next cycle. - HR Office
  relevant: false
- id: t13-d13
  map: demo
  category: foreign
  language: de
  send_time: 2026-05-06 07:55
  subject: "Sperrung im Nachbargebaeude"
  text: |
    Im Nachbargebaeude (Gebaeude SC, Mensa-Trakt) ist wegen eines Rohrbruchs der
    komplette Keller bis auf Weiteres gesperrt. Unser Gebaeude ist nicht betroffen.
  relevant: false
- id: t13-d14
  map: demo
  category: network
  language: en
  send_time: 2026-05-05 13:30
  subject: "Wi-Fi interference test in the networking lab"
  text: |
    The networking lab (2C-202) runs a Wi-Fi interference experiment on Wednesday
    6 May, 10:00-12:00. During the experiment Wi-Fi will be unreliable inside the lab
    and in the C-sector corridor on the 2nd floor. Wired connections are not affected.
    No access restrictions apply.
  relevant: true
  hard: []
  soft: [SBc-F2-02, SBc-F2-COR]
  window: [2026-05-06 10:00, 2026-05-06 12:00]
- id: t13-d15
  map: demo
  category: security
  language: de
  send_time: 2026-05-05 08:50
  subject: "Embedded-Systems-Labor gesperrt"
  text: |
    Sicherheitshinweis:
    Nach einem ueberhitzten Lithium-Akku gestern Abend ist das Embedded-Systems-Labor
    im Obergeschoss (2B-207) ab sofort bis auf Weiteres gesperrt, bis die
    Brandschutzbeauftragte den Raum freigegeben hat. Bitte das Labor nicht betreten.
    Die anderen Raeume im Bereich B sind normal nutzbar.
  relevant: true
  hard: [SBb-F2-07]
  soft: []
  window: [2026-05-05 08:50, open]
- id: t13-d16
  map: demo
  category: end
  language: de
  send_time: 2026-05-08 10:30
  subject: "AW: Embedded-Systems-Labor gesperrt"
  text: |
    Das Labor 2B-207 wurde heute von der Brandschutzbeauftragten geprueft und ist ab
    sofort wieder freigegeben.

    > Nach einem ueberhitzten Lithium-Akku ... ist das Embedded-Systems-Labor im
    > Obergeschoss (2B-207) ab sofort bis auf Weiteres gesperrt
  relevant: true
  hard: []
  soft: []
  before: [t13-d15]
  lifted: [SBb-F2-07]
- id: t13-d17
  map: demo
  category: weather
  language: en
  send_time: 2026-05-07 12:40
  subject: "Flooding on the campus grounds"
  text: |
    Heavy rain has flooded the paths around the building. Robot deliveries between
    buildings are suspended today from 13:00 until 20:00; nothing should leave the
    building on wheels. Inside the building everything is dry and open.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-05-07 13:00, 2026-05-07 20:00]
- id: t13-d18
  map: demo
  category: closure
  language: en
  send_time: 2026-05-08 16:00
  subject: "Entire 2nd floor closed on Sunday"
  text: |
    On Sunday 10 May from 07:00 to 19:00 the whole 2nd floor - all three sectors,
    including offices, labs and corridors - is closed for the upgrade of the fire
    alarm system. The ground floor is open as usual.
  relevant: true
  hard: [SB-F2]
  soft: []
  window: [2026-05-10 07:00, 2026-05-10 19:00]
- id: t13-d19
  map: demo
  category: negative
  language: en
  send_time: 2026-05-05 11:15
  subject: "A-sector corridors are NOT closed"
  text: |
    Contrary to what was said in the coffee kitchen, the A-sector corridors are not
    closed this week. The only work in the A sector is the painting of the meeting
    room 1A-103 tonight (Tuesday 5 May, 18:00-22:00); please keep out of that room
    during the painting.
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-05-05 18:00, 2026-05-05 22:00]
- id: t13-d20
  map: demo
  category: time
  language: zh
  send_time: 2026-05-05 15:00
  subject: "今晚A区一楼走廊地面打磨"
  text: |
    通知：今晚22点到明早凌晨2点，A区一楼走廊进行地面打磨，粉尘大、地面有电线，
    走廊全程封闭，禁止通行。A区二楼走廊不受影响。
    物业
  relevant: true
  hard: [SBa-F1-COR]
  soft: []
  window: [2026-05-05 22:00, 2026-05-06 02:00]
- id: t13-d21
  map: demo
  category: time
  language: mixed
  send_time: 2026-05-05 18:30
  subject: "更正 Correction：A区一楼走廊打磨改期"
  text: |
    更正 / correction：
    今晚 A区一楼走廊的地面打磨取消了 —— postponed to Thursday night (7 May)，
    时间一样，22:00 到第二天凌晨 2:00，届时走廊全程封闭。今晚可以正常通行。
    Sorry for the confusion! 物业
  relevant: true
  hard: [SBa-F1-COR]
  soft: []
  window: [2026-05-07 22:00, 2026-05-08 02:00]
  before: [t13-d20]
- id: t13-d22
  map: demo
  category: service
  language: en
  send_time: 2026-05-05 16:10
  subject: "Kitchen closed Wednesday morning - new appliances"
  text: |
    The kitchen on the ground floor (1C-108) gets a new fridge and dishwasher on
    Wednesday 6 May. It is closed from 09:00 to 12:00 while the old appliances are
    removed and the new ones connected. The C corridor is not blocked; the delivery
    comes in through the C-sector entrance.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-05-06 09:00, 2026-05-06 12:00]
- id: t13-d23
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-05-06 11:45
  subject: "WeChat 群消息"
  text: |
    🚧🚧 @所有人
    A区二楼走廊今天下午 2:00 开始刷墙
    should be done by 5 pm 🙏
    期间请勿通行 ⚠️ 油漆未干别碰墙
    一楼不受影响 👍
  relevant: true
  hard: [SBa-F2-COR]
  soft: []
  window: [2026-05-06 14:00, 2026-05-06 17:00]
- id: t13-d24
  map: demo
  category: end
  language: de
  send_time: 2026-05-07 17:10
  subject: "Malerarbeiten Bereich A: zwei Raeume wieder frei"
  text: |
    Kurzes Update zu den Malerarbeiten im Obergeschoss: 2A-201 und 2A-202 sind fertig
    und ab sofort wieder nutzbar. 2A-203 und 2A-204 bleiben wie angekuendigt bis
    Freitag, 18 Uhr, gesperrt.
    Lukas
  relevant: true
  hard: [SBa-F2-03, SBa-F2-04]
  soft: []
  window: [2026-05-07 17:10, 2026-05-08 18:00]
  before: [t13-d05]
  lifted: [SBa-F2-01, SBa-F2-02]
- id: t13-d25
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-05-06 09:00
  subject: "年度体检安排"
  text: |
    各位教职工：2026年度体检定于5月18日至22日在校医院进行，
    请按部门时间表前往，体检前一天晚上10点后请勿进食。人事处
  relevant: false
- id: t13-d26
  map: demo
  category: security
  language: de
  send_time: 2026-05-07 14:00
  subject: "Raeumungsuebung am Freitag"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Freitag, 8. Mai, findet um 10:00 Uhr eine Raeumungsuebung statt. Alle Personen
    aus dem Obergeschoss verlassen das Gebaeude ueber das Treppenhaus A und den Flur
    im Bereich A im Erdgeschoss. Bitte haltet diesen Weg von 10:00 bis 10:20 Uhr
    komplett frei - keine Wagen, keine Roboter. Die Eingangshalle wird nicht benutzt.

    Sicherheitsbeauftragter Jonas Weber
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2, SBa-F1-COR]
  soft: []
  window: [2026-05-08 10:00, 2026-05-08 10:20]
- id: t13-d27
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-05-04 14:30
  subject: "Kolloquium am Donnerstag"
  text: |
    Am Donnerstag um 16 Uhr stellt Hana Novak im Seminarraum 1A-108 ihre
    Promotionsergebnisse vor. Alle sind herzlich eingeladen; im Anschluss gibt es
    Kuchen.
  relevant: false
- id: t13-d28
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-05-08 12:20
  subject: "Pizza leftovers"
  text: |
    There is leftover pizza from the Open Lab Day in the kitchen - help yourselves
    before it goes cold! :)  - Priya
  relevant: false
- id: t13-d29
  map: demo
  category: maintenance
  language: en
  send_time: 2026-05-06 08:10
  subject: "Broken window in Akiko Sato's upstairs office"
  text: |
    A window pane in Akiko Sato's office on the 2nd floor (2B-209) cracked overnight
    and there is glass on the floor. The room is closed until the glazier has
    replaced the pane - we don't have a date yet. Her ground floor office 1A-104 is
    fine and she will work there meanwhile.
  relevant: true
  hard: [SBb-F2-09]
  soft: []
  window: [2026-05-06 08:10, open]
- id: t13-d30
  map: demo
  category: maintenance
  language: de
  send_time: 2026-05-07 11:20
  subject: "Sprinkleranlage: Bereich C im EG am Samstag gesperrt"
  text: |
    Am Samstag, 9. Mai, wird von 7 bis 13 Uhr die Sprinkleranlage im Bereich C des
    Erdgeschosses geprueft. Der gesamte C-Bereich im EG (Flur, Bueros, Labore, Kueche
    und Treppenhaus C) ist in dieser Zeit gesperrt. Der C-Bereich im Obergeschoss ist
    nicht betroffen.
  relevant: true
  hard: [SBc-F1]
  soft: []
  window: [2026-05-09 07:00, 2026-05-09 13:00]
# ---------------------------------------------------------------- cad
- id: t13-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-05-04 09:30
  subject: "湿实验室 E1d-F1-13 化学品清点"
  text: |
    各位老师同学：
    5月5日（周二）9:00-11:00 安全办对测试实验研究室（湿）E1d-F1-13 进行危化品清点，
    清点期间该实验室禁止进入。隔壁的湿实验室 E1d-F1-14 照常使用。
    实验室与设备管理处
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13]
  soft: []
  window: [2026-05-05 09:00, 2026-05-05 11:00]
- id: t13-c02
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-05-05 16:30
  subject: "E2门厅旁开水间更换热水器"
  text: |
    明天（5月6日）9:00-15:00 更换 E2 客梯门厅旁边那间开水间的热水器，施工期间该开水间关闭，
    地上有水管和工具，请勿进入。
    需要打开水的同学请去 E1b 东头（理论与计算研究室那边）的开水间，那间正常供应。
    后勤
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2026-05-06 09:00, 2026-05-06 15:00]
- id: t13-c03
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-05-05 14:00
  subject: "报告厅地毯清洗（今晚至明早）"
  text: |
    今晚 21:00 至明天凌晨 3:00 对 E1a-F1-01 报告厅进行地毯深度清洗，
    期间报告厅关闭，任何人员、设备不得入内。明天早上8点的课程不受影响。
    物业保洁部
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  soft: []
  window: [2026-05-05 21:00, 2026-05-06 03:00]
- id: t13-c04
  map: cad
  category: crowd
  language: zh
  send_time: 2026-05-07 08:45
  subject: "今天下午学术报告散场提醒"
  text: |
    今天14:00报告厅有院士报告，363个座位已全部约满。
    预计16:00-16:30散场，届时大量听众会经过一楼大厅（无障碍电梯、货梯那边的大厅）离开，
    请尽量避开大厅，不要在这段时间安排运输。大厅不封闭。
  relevant: true
  hard: []
  soft: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2026-05-07 16:00, 2026-05-07 16:30]
- id: t13-c05
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-05-05 10:15
  subject: "干实验室 E1d-F1-03 ~ E1d-F1-06 ventilation upgrade"
  text: |
    Dear all，
    从 5月6日（周三）8:00 开始，E1d 的四间测试实验研究室（干）E1d-F1-03 到 E1d-F1-06
    进行 ventilation upgrade / 通风系统改造，预计 5月12日 18:00 完工。
    施工期间这四间干实验室 closed，请提前把样品和设备移走。
    湿实验室（E1d-F1-13、E1d-F1-14）not affected，正常使用。
    Lab Safety Office
  relevant: true
  hard: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）, E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  soft: []
  window: [2026-05-06 08:00, 2026-05-12 18:00]
- id: t13-c06
  map: cad
  category: end
  language: zh
  send_time: 2026-05-08 17:00
  subject: "回复：干实验室通风改造进度"
  text: |
    进度更新：E1d-F1-03 和 E1d-F1-04 两间干实验室的通风改造已完成并通过检测，即日起恢复使用。
    E1d-F1-05、E1d-F1-06 仍在施工，按原计划 5月12日 18:00 完工，继续关闭。
  relevant: true
  hard: [E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  soft: []
  window: [2026-05-08 17:00, 2026-05-12 18:00]
  before: [t13-c05]
  lifted: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）]
- id: t13-c07
  map: cad
  category: network
  language: zh
  send_time: 2026-05-06 10:00
  subject: "理论与计算研究室交换机升级"
  text: |
    网络中心通知：5月7日（周四）12:00-14:00 升级 E1b-F1-07、E1b-F1-08 两间理论与计算研究室的
    接入交换机，期间这两间房间内有线网和 Wi-Fi 均会中断。房间可以正常进出。
  relevant: true
  hard: []
  soft: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2026-05-07 12:00, 2026-05-07 14:00]
- id: t13-c08
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-05-04 08:10
  subject: "微型教室调课通知"
  text: |
    本周四第3-4节《线性代数》习题课由 E2-F1-09 微型教室调整到 E2-F1-13 微型教室，
    请同学们相互转告。教务处
  relevant: false
- id: t13-c09
  map: cad
  category: foreign
  language: zh
  send_time: 2026-05-06 13:00
  subject: "创意与艺术学院大楼电梯停运"
  text: |
    创意与艺术学院大楼 2号、3号电梯 5月7日 8:00-17:00 检修停运，请该楼师生走楼梯或使用1号电梯。
  relevant: false
- id: t13-c10
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-05-06 11:30
  subject: "群消息转发"
  text: |
    @所有人 🙏
    阳台今天下午在刷防水涂料 😷 味道很大
    2点到6点 别去阳台哈 ❌
    paint should be dry by 6 pm, 之后就 OK 了 👌
  relevant: true
  hard: [阳台]
  soft: []
  window: [2026-05-06 14:00, 2026-05-06 18:00]
- id: t13-c11
  map: cad
  category: weather
  language: zh
  send_time: 2026-05-07 07:20
  subject: "暴雨漏水：通道 M1528 地面湿滑"
  text: |
    昨夜暴雨，E2 和 E1c 之间的通道 M1528 顶棚漏水，地面有积水，已放置接水桶。
    今天维修前（预计 18:00 前修好）请尽量绕行，确需通过请慢行。
    其他区域未受影响。
  relevant: true
  hard: []
  soft: [通道 M1528]
  window: [2026-05-07 07:20, 2026-05-07 18:00]
- id: t13-c12
  map: cad
  category: security
  language: zh
  send_time: 2026-05-07 09:10
  subject: "E1d 办公室门禁系统升级"
  text: |
    保卫处通知：
    5月8日（周五）13:00-17:00 对 E1d-F1-08 至 E1d-F1-12 这几间办公室的门禁系统进行升级，
    升级期间门锁处于锁闭状态，无法出入，请相关老师提前安排工作。
    E1d 会议室和实验室门禁不受影响。
  relevant: true
  hard: [办公室 E1d-F1-08, 办公室 E1d-F1-09, E1d-F1-10 办公室, E1d-F1-11 办公室, 办公室 E1d-F1-12]
  soft: []
  window: [2026-05-08 13:00, 2026-05-08 17:00]
- id: t13-c13
  map: cad
  category: end
  language: zh
  send_time: 2026-05-08 15:40
  subject: "门禁升级提前完成"
  text: |
    E1d-F1-08 至 E1d-F1-12 办公室门禁升级已提前完成，15:30 起恢复正常刷卡出入。
    感谢各位老师配合！保卫处
  relevant: true
  hard: []
  soft: []
  before: [t13-c12]
  lifted: [办公室 E1d-F1-08, 办公室 E1d-F1-09, E1d-F1-10 办公室, E1d-F1-11 办公室, 办公室 E1d-F1-12]
- id: t13-c14
  map: cad
  category: maintenance
  language: en
  send_time: 2026-05-06 15:00
  subject: "Shower room closed Thursday and Friday"
  text: |
    The shower room next to the accessible toilet and cleaning room will be re-tiled
    on Thursday 7 and Friday 8 May (08:00-18:00 both days). The shower is closed
    for the whole period. The accessible toilet stays open.
  relevant: true
  hard: [淋浴]
  soft: []
  window: [2026-05-07 08:00, 2026-05-08 18:00]
- id: t13-c15
  map: cad
  category: closure
  language: zh
  send_time: 2026-05-04 16:00
  subject: "会议室5月6日闭门评审"
  text: |
    各位：
    5月6日（周三）8:30-17:30 学科评估专家组在 E1d 的会议室闭门评审，
    会议期间会议室谢绝打扰，送茶水、资料的机器人也请不要进入，资料请交给门口的会务人员。
    学院办公室
  relevant: true
  hard: [会议室]
  soft: []
  window: [2026-05-06 08:30, 2026-05-06 17:30]
- id: t13-c16
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-05-04 12:00
  subject: "教工羽毛球赛报名"
  text: |
    学院工会羽毛球赛将于5月23日在体育馆举行，设男双、女双、混双三个项目，
    即日起至5月15日报名，每人限报两项。
  relevant: false
- id: t13-c17
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-05-08 10:00
  subject: "邮件系统升级"
  text: |
    信息中心将于5月9日（周六）凌晨0:00-4:00 升级邮件系统，期间邮件收发可能延迟，
    网页版邮箱暂停访问。其他网络服务不受影响。
  relevant: false
- id: t13-c18
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-05-05 13:20
  subject: "Found: USB stick in teaching lab E1c-F1-05"
  text: |
    A black 64 GB USB stick was found in the teaching lab E1c-F1-05 after Monday's
    class. The owner can collect it at the office of the teaching lab center
    (weekdays 9:00-17:00).
  relevant: false
- id: t13-c19
  map: cad
  category: closure
  language: zh
  send_time: 2026-05-07 16:30
  subject: "教学实验室设备搬入"
  text: |
    5月8日（周五）8:00-12:00 新实验台搬入 E1c-F1-01 和 E1c-F1-03 之间那间没有门牌号的教学实验室，
    期间该实验室禁止进入。E1c-F1-01、E1c-F1-03 两间教学实验室照常上课。
    教学实验中心
  relevant: true
  hard: ["-43"]
  soft: []
  window: [2026-05-08 08:00, 2026-05-08 12:00]
- id: t13-c20
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-05-06 17:00
  subject: "E1d-F1-02 空调机房漏水维修"
  text: |
    E1d-F1-02 空调机房冷凝水管漏水，从明天早上8点起进行维修，直到修好为止，
    期间该机房禁止进入。其他空调机房（E2-F1-15 等）正常运行，不受影响。
    设备科
  relevant: true
  hard: [E1d-F1-02 空调机房]
  soft: []
  window: [2026-05-07 08:00, open]
- id: t13-c21
  map: cad
  category: time
  language: zh
  send_time: 2026-05-05 11:40
  subject: "更正：会议室闭门评审改期"
  text: |
    更正：原定5月6日（周三）在 E1d 会议室进行的专家闭门评审改为 5月7日（周四），
    时间不变（8:30-17:30），地点不变。周三会议室可正常预约使用。
    学院办公室
  relevant: true
  hard: [会议室]
  soft: []
  window: [2026-05-07 08:30, 2026-05-07 17:30]
  before: [t13-c15]
- id: t13-c22
  map: cad
  category: end
  language: mixed
  send_time: 2026-05-08 11:15
  subject: "E1d-F1-02 AC room 修好了"
  text: |
    Update：E1d-F1-02 空调机房的漏水已经修好 ✅
    repair is done, the room is back to normal，维修围挡已撤除。
    设备科 Facilities
  relevant: true
  hard: []
  soft: []
  before: [t13-c20]
  lifted: [E1d-F1-02 空调机房]
- id: t13-c23
  map: cad
  category: negative
  language: zh
  send_time: 2026-05-06 08:00
  subject: "E2微型教室烟感检测说明"
  text: |
    本周五对 E2 一楼各微型教室的烟感探头进行例行检测，检测人员只在天花板上作业，
    不封闭教室，也不占用走廊，上课和通行均不受影响，无需绕行。
  relevant: false
- id: t13-c24
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-05-07 17:30
  subject: "Fire evacuation drill 疏散演练 - Fri 10:00"
  text: |
    各位：
    明天（5月8日）10:00–10:15 E2 微型教室的学生进行 fire evacuation drill，
    约200名学生会经过 E2 一楼的走廊和 E2 客梯门厅撤离到室外。
    走廊和门厅不封闭，but it will be very crowded —— 这段时间请尽量别安排机器人经过。
    安全办
  relevant: true
  hard: []
  soft: [微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏, 电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2026-05-08 10:00, 2026-05-08 10:15]
- id: t13-c25
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-05-08 14:00
  subject: "开水器统一除垢"
  text: |
    本周六（5月9日）上午对开水间（E2门厅旁、E1b东头各一间）的开水器统一除垢，
    期间暂停供应开水约两小时。开水间房间不封闭，可正常进出。
  relevant: false
- id: t13-c26
  map: cad
  category: service
  language: zh
  send_time: 2026-05-06 18:00
  subject: "E2门厅安装智能快递柜"
  text: |
    5月7日（周四）9:00-11:00 在 E2 客梯门厅安装智能快递柜，安装期间门厅整片围挡，禁止通行，
    请从大厅（无障碍电梯那边）进出大楼。安装完成后快递统一放快递柜。
    后勤
  relevant: true
  hard: [电梯厅 门厅 客梯 E2-F1-01 客梯]
  soft: []
  window: [2026-05-07 09:00, 2026-05-07 11:00]
# ---------------------------------------------------------------- more (mixed maps)
- id: t13-p36
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-05-06 10:30
  subject: "HR: updated parental leave policy"
  text: |
    Dear colleagues, the updated parental leave policy has been approved and is
    effective from 1 June. Details and the application form are available on the
    HR page of the intranet. Questions: hr@ (ext. 1234).
  relevant: false
- id: t13-u21
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-05-07 09:40
  subject: "PhD defense 博士论文答辩 - 1D-201"
  text: |
    欢迎旁听！
    PhD thesis defense of Zhou Yifan: "Hierarchical semantic maps for indoor robots"
    时间 Time：5月12日（周二）9:30
    地点 Venue：1D-201 meeting room
  relevant: false
- id: t13-u22
  map: utm
  category: foreign
  language: zh
  send_time: 2026-05-04 17:00
  subject: "图书馆三楼自习区装修"
  text: |
    图书馆三楼东侧自习区 5月5日至5月20日装修，期间暂停开放，
    请同学们前往二楼或四楼自习区。图书馆
  relevant: false
- id: t13-u23
  map: utm
  category: maintenance
  language: en
  send_time: 2026-05-04 08:30
  subject: "FM weekly bulletin - 4 to 8 May"
  text: |
    FM WEEKLY BULLETIN

    * Tue 5 May: new door closers for the classrooms 1B-201 and 1B-203. The rooms
      stay in use; expect some drilling noise.
    * Wed 6 May, 12:00-13:30: both D-sector lifts get their ropes lubricated and are
      out of service during that slot. Please use the lift at the east end of the
      lobby.
    * Thu 7 May: the gardeners trim the hedges outside the main entrance; the
      entrance stays open.
    * Reminder: the FM hotline is now ext. 5555.
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-05-06 12:00, 2026-05-06 13:30]
- id: t13-d31
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-05-08 08:40
  subject: "Fahrradkeller wird aufgeraeumt"
  text: |
    Hallo zusammen,
    naechste Woche raeumt die Hausverwaltung den Fahrradkeller im Nachbargebaeude auf.
    Bitte markiert eure Raeder bis Freitag mit einem Zettel, unmarkierte Raeder werden
    entfernt. Danke, Lukas
  relevant: false
- id: t13-d32
  map: demo
  category: cleaning
  language: en
  send_time: 2026-05-04 07:45
  subject: "Facility newsletter - week of 4 May"
  text: |
    Good morning! This week in the building:

    - Mon 4 May: the outside windows of the A sector are cleaned from a lift
      platform. Nothing changes inside.
    - Thu 7 May, 07:00-09:00: the scrubbing machine cleans the B-sector corridor on
      the ground floor. The corridor stays passable along one side, but it is wet and
      narrow - please avoid it if you can.
    - Fri 8 May: fire extinguishers in all offices are checked; no access
      restrictions.
    - Next week: more on the planned lobby refurbishment.

    Your Facility Team
  relevant: true
  hard: []
  soft: [SBb-F1-COR]
  window: [2026-05-07 07:00, 2026-05-07 09:00]
- id: t13-c27
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-05-07 08:30
  subject: "统一身份认证密码重置提醒"
  text: |
    尊敬的用户：根据学校信息安全要求，请于5月31日前登录统一身份认证平台重置密码，
    新密码需包含大小写字母和数字。信息中心不会通过电话向您索要密码。
  relevant: false
