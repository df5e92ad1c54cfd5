# Blind test21 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t21-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-10-12 08:30
  subject: "1D-101 unavailable on Tuesday"
  text: |
    Dear all,

    the D-sector meeting room 1D-101 on the ground floor is reserved exclusively for the
    accreditation panel on Tuesday, 13 October, from 9:00 to 17:00. The room will be locked
    during that time - please do not enter and do not have anything delivered there.
    Coffee and snacks for the panel will be picked up from the lobby instead.

    Thanks,
    SIST Dean's Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-10-13 09:00, 2026-10-13 17:00]
- id: t21-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2026-10-12 09:10
  subject: "关于E1D二楼主走廊地面翻新的通知"
  text: |
    各位老师、同学：

    E1D二楼主走廊（D区二楼电梯口至1D-208一段）将进行地面翻新施工，
    施工时间为10月14日（周三）8:00至10月16日（周五）18:00，期间连续施工，该走廊禁止通行。
    二楼D区各办公室人员请经B区走廊和二楼大厅绕行。

    给大家带来不便，敬请谅解。
    后勤保障处
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2026-10-14 08:00, 2026-10-16 18:00]
- id: t21-p03
  map: paper
  category: time
  language: zh
  send_time: 2026-10-13 16:00
  subject: "【更正】E1D二楼走廊翻新时间调整"
  text: |
    更正通知：因地板材料未能按时到货，E1D二楼主走廊的翻新施工推迟，
    改为10月15日（周四）8:00开始，至10月17日（周六）12:00结束。
    施工期间该走廊仍然禁止通行，其余安排不变。
    后勤保障处
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2026-10-15 08:00, 2026-10-17 12:00]
  before: [t21-p02]
- id: t21-p04
  map: paper
  category: end
  language: mixed
  send_time: 2026-10-17 12:30
  subject: "D区2F走廊 done"
  text: |
    D区2F走廊的 floor work 已经 finished 了，现在可以正常通行 👍
    thanks everyone for your patience～
  relevant: true
  lifted: [E1d-F2-COR-01]
  before: [t21-p02, t21-p03]
- id: t21-p05
  map: paper
  category: cleaning
  language: de
  send_time: 2026-10-12 07:50
  subject: "Bodenreinigung Eingangshalle EG"
  text: |
    Liebe Kolleginnen und Kollegen,

    heute zwischen 12:00 und 14:00 Uhr wird die Eingangshalle (Lobby) im Erdgeschoss
    nass gewischt und anschließend gewachst. Bitte meiden Sie den Bereich nach Möglichkeit,
    es besteht Rutschgefahr.

    Viele Grüße
    Ihr Facility-Team
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-10-12 12:00, 2026-10-12 14:00]
- id: t21-p06
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-10-12 11:00
  subject: "SLAM reading group this Thursday"
  text: |
    Hi all, the SLAM reading group meets again this Thursday at 15:00 in 1B-109.
    This week: "Gaussian splatting for mapping". Bring your own paper copy or laptop.
    Cheers, Yiming
  relevant: false
- id: t21-p07
  map: paper
  category: crowd
  language: en
  send_time: 2026-10-13 09:00
  subject: "Midterm exam Linear Algebra - Thursday"
  text: |
    Dear colleagues,
    the Linear Algebra midterm takes place on Thursday, 15 Oct, 13:00-15:00 in classrooms
    1B-101, 1B-103 and 1B-105. Seating starts at 12:30, so from 12:30 until 15:00 nobody
    except students and invigilators may enter these three rooms. Students will queue in the
    B-sector main corridor on the ground floor during that time, so expect it to be crowded.
    Teaching Affairs Office
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10]
  soft: [E1b-F1-COR-01]
  window: [2026-10-15 12:30, 2026-10-15 15:00]
- id: t21-p08
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-10-13 10:20
  subject: "1A-106机器人实训室空调检修"
  text: |
    通知：10月14日（周三）9:00-12:00，维修人员将对1A-106（机器人实训室）的空调进行检修，
    期间实训室暂停使用，请勿进入。已预约的课程请改到下午。
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2026-10-14 09:00, 2026-10-14 12:00]
- id: t21-p09
  map: paper
  category: network
  language: en
  send_time: 2026-10-13 14:00
  subject: "AP replacement, C sector 2F corridor"
  text: |
    IT Services: on Friday 16 Oct between 10:00 and 16:00 we will replace the Wi-Fi access
    points in the C-sector main corridor on the second floor. Wireless coverage in that
    corridor will be patchy during the work. The rooms along the corridor have their own
    access points and are not affected.
  relevant: true
  hard: []
  soft: [E1c-F2-COR-01]
  window: [2026-10-16 10:00, 2026-10-16 16:00]
- id: t21-p10
  map: paper
  category: vertical
  language: de
  send_time: 2026-10-13 17:30
  subject: "Wartung Aufzug E1-P2"
  text: |
    Hallo zusammen,
    der Aufzug E1-P2 im B-Sektor wird am Mittwoch, 14.10., von 8:00 bis 12:00 Uhr gewartet
    und ist in dieser Zeit außer Betrieb. Bitte nutzen Sie die Aufzüge E1-P1 oder E1-S1 an der Lobby.
    Gruß, Haustechnik
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-10-14 08:00, 2026-10-14 12:00]
- id: t21-p11
  map: paper
  category: foreign
  language: zh
  send_time: 2026-10-12 15:00
  subject: "物质学院大楼一楼大厅封闭"
  text: |
    转发：物质科学与技术学院（SPST）大楼一楼大厅将于10月15日全天封闭进行吊顶维修，
    请前往SPST的师生从侧门进出。
  relevant: false
- id: t21-p12
  map: paper
  category: negative
  language: en
  send_time: 2026-10-14 08:00
  subject: "Clarification: fire alarm test"
  text: |
    Quick clarification regarding yesterday's mail about the fire-alarm test: the test only
    concerns the SLST building. The E1 lobby and all SIST rooms are NOT affected, no areas
    in our building will be closed.
  relevant: false
- id: t21-p13
  map: paper
  category: weather
  language: zh
  send_time: 2026-10-14 11:00
  subject: "台风防御通知"
  text: |
    据气象台预报，台风将于10月15日夜间至16日影响上海。学校要求：
    1. 自10月15日20:00起至10月17日0:00，暂停一切室外活动，请勿在楼外通行或停留；
    2. E1B一楼阳台门窗于同一时段关闭上锁，禁止进入阳台；
    3. 请各实验室检查门窗。
    校园安全办公室
  relevant: true
  hard: [outside, E1b-F1-BAL]
  soft: []
  window: [2026-10-15 20:00, 2026-10-17 00:00]
- id: t21-p14
  map: paper
  category: security
  language: mixed
  send_time: 2026-10-14 13:00
  subject: "【安保通知 Security notice】VIP visit 10/15"
  text: |
    各位好 / Dear all,
    10月15日上午有领导来访 (VIP visit)。9:00-11:30 期间 1B-109 VIP会议室 和 一楼大厅
    will be under security control，无关人员及机器人 please stay out.
    谢谢配合 Thank you!
  relevant: true
  hard: [E1b-F1-12, E1-F1-COR-01]
  soft: []
  window: [2026-10-15 09:00, 2026-10-15 11:30]
- id: t21-p15
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-10-14 16:00
  subject: "Fundsache"
  text: |
    Im Raum 1D-203.A wurde ein schwarzer Regenschirm gefunden. Er kann bei Prof. Schwertfeger
    abgeholt werden.
  relevant: false
- id: t21-p16
  map: paper
  category: service
  language: en
  send_time: 2026-10-15 08:10
  subject: "Water cut - D sector 2F washrooms"
  text: |
    Facilities: the water supply to the D-sector washrooms on the second floor
    (E1d-F2-MR and E1d-F2-WR) will be cut today from 09:00 to 13:00 for pipe repairs.
    Both washrooms are closed during that time. Please use the B-sector washrooms.
  relevant: true
  hard: [E1d-F2-MR, E1d-F2-WR]
  soft: []
  window: [2026-10-15 09:00, 2026-10-15 13:00]
- id: t21-p17
  map: paper
  category: crowd
  language: zh
  send_time: 2026-10-15 10:00
  subject: "今天下午学院大会"
  text: |
    提醒：今天下午16:00在1C-101报告厅召开学院全体大会，预计约400人参加。
    15:30至18:00期间报告厅以及一楼大厅人流很大，请尽量避开。
  relevant: true
  hard: []
  soft: [E1a-F1-01, E1-F1-COR-01]
  window: [2026-10-15 15:30, 2026-10-15 18:00]
- id: t21-p18
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-10-15 18:00
  subject: "Deep cleaning tonight"
  text: |
    Deep cleaning tonight: B区一楼 1B-101 和 1B-103 两间教室 打蜡，
    20:00-23:00 no entry pls，地面未干 🙏
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: []
  window: [2026-10-15 20:00, 2026-10-15 23:00]
- id: t21-p19
  map: paper
  category: negative
  language: zh
  send_time: 2026-10-16 09:00
  subject: "回复：关于E1D一楼门禁系统升级"
  text: |
    > 请问周五1D-105（Mars Lab）能进吗？门禁升级会不会影响？

    可以的。门禁升级已经在上周全部完成，本周五没有任何施工，D区一楼所有房间正常开放。
  relevant: false
- id: t21-p20
  map: paper
  category: closure
  language: en
  send_time: 2026-10-16 10:00
  subject: "Fwd: Lab 1D-107 sealed"
  text: |
    FYI, see below. Mars Lab next door (1D-105) is fine.

    ---------- Forwarded message ----------
    From: Facility Office
    Subject: Lab 1D-107 sealed

    After a small solvent spill this morning, room 1D-107 is sealed with immediate effect
    until further notice. Do not enter the room. We will inform you when it is released.
  relevant: true
  hard: [E1d-F1-14]
  soft: []
  window: [2026-10-16 10:00, open]
- id: t21-p21
  map: paper
  category: end
  language: de
  send_time: 2026-10-18 09:00
  subject: "Raum 1D-107 wieder freigegeben"
  text: |
    Die Reinigung in Raum 1D-107 ist abgeschlossen, der Raum ist ab sofort wieder freigegeben.
  relevant: true
  lifted: [E1d-F1-14]
  before: [t21-p20]
- id: t21-p22
  map: paper
  category: maintenance
  language: en
  send_time: 2026-10-16 14:00
  subject: "Lighting inspection D sector 1F"
  text: |
    On Saturday 17 Oct from 8:00 to 12:00 electricians will inspect the lighting in the
    D-sector ground-floor corridor E1d-F1-COR-02 (the one by staircase E1-ST-08). Ladders will
    block half of the corridor, please avoid it if you can.
  relevant: true
  hard: []
  soft: [E1d-F1-COR-02]
  window: [2026-10-17 08:00, 2026-10-17 12:00]
- id: t21-p23
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-10-12 12:00
  subject: "本周食堂菜单及咖啡角新品"
  text: |
    本周食堂菜单已更新：周一红烧肉、周二清蒸鲈鱼、周三咖喱鸡……
    另外一楼大厅咖啡角周三起推出南瓜拿铁，欢迎品尝！
  relevant: false
- id: t21-p24
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-10-16 16:30
  subject: "E1-ST-09 楼梯 closed this weekend"
  text: |
    各位，E1-ST-09 楼梯（D区靠近电梯那个）这周末要换 handrail，
    10/17 - 10/18 两天全天封闭，pls use E1-ST-08 instead.
  relevant: true
  hard: [E1-ST-09]
  soft: []
  window: [2026-10-17 00:00, 2026-10-18 23:59]
- id: t21-p25
  map: paper
  category: security
  language: de
  send_time: 2026-10-13 08:00
  subject: "Räumungsübung D-Sektor"
  text: |
    Sehr geehrte Damen und Herren,
    am Donnerstag, 15.10., findet von 10:00 bis 10:30 Uhr eine Räumungsübung im gesamten
    D-Sektor (EG und 1. OG) statt. Während der Übung darf der D-Sektor nicht betreten werden.
    Sammelpunkt ist der Platz vor dem Haupteingang.
    Sicherheitsbeauftragter SIST
  relevant: true
  hard: [E1d-F1, E1d-F2]
  soft: []
  window: [2026-10-15 10:00, 2026-10-15 10:30]
- id: t21-p26
  map: paper
  category: foreign
  language: en
  send_time: 2026-10-15 12:00
  subject: "Library closure - Xuhui site"
  text: |
    Please note: the reading room of our Xuhui teaching site (319 Yueyang Road) is closed on
    Saturday 17 Oct for stocktaking. The Pudong campus library is not affected.
  relevant: false
- id: t21-p27
  map: paper
  category: renovation
  language: zh
  send_time: 2026-10-12 17:00
  subject: "E1C二楼教室墙面粉刷"
  text: |
    通知：E1C二楼1A-204、1A-206两间教室将于10月13日至10月23日进行墙面粉刷改造，
    施工期间两间教室关闭。施工材料暂时堆放在C区二楼主走廊1A-208门口附近，
    同一时段经过该走廊请注意避让、尽量绕行。
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08]
  soft: [E1c-F2-COR-01]
  window: [2026-10-13 00:00, 2026-10-23 23:59]
- id: t21-p28
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-10-17 10:00
  subject: "SIST Weekly | 本周要闻"
  text: |
    SIST Weekly 第7期
    1) Prof. Kneip 组的 paper 被 ICRA 接收，congrats!
    2) 1B-112 的 office hours 从周二改到周四 14:00-15:00
    3) 周五原定在 1B-109 的 movie night 改期到下周，具体时间另行通知
    4) Mars Lab 招聘 RA，有兴趣请联系 1D-105
  relevant: false
- id: t21-p29
  map: paper
  category: network
  language: de
  send_time: 2026-10-17 15:00
  subject: "Netzwerkwartung B-Sektor 1. OG"
  text: |
    Netzwerkwartung: Am Sonntag, 18.10., zwischen 6:00 und 9:00 Uhr werden die Switches
    im B-Sektor getauscht. Betroffen sind kabelgebundenes Netz und WLAN im gesamten
    B-Sektor im 1. OG. Das Erdgeschoss ist nicht betroffen.
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-10-18 06:00, 2026-10-18 09:00]
- id: t21-p30
  map: paper
  category: negative
  language: en
  send_time: 2026-10-16 20:00
  subject: "CANCELLED: lighting inspection Saturday"
  text: |
    Update: the lighting inspection in the D-sector ground-floor corridor planned for
    Saturday morning is cancelled, the contractor cannot come. The corridor can be used
    as normal. A new date will follow.
  relevant: true
  lifted: [E1d-F1-COR-02]
  before: [t21-p22]
- id: t21-d01
  map: demo
  category: closure
  language: de
  send_time: 2026-10-12 08:00
  subject: "Sperrung Besprechungsraum 1A-103"
  text: |
    Liebe alle,
    der Besprechungsraum 1A-103 im EG ist heute ab 13:00 Uhr bis morgen, Dienstag 13.10.,
    10:00 Uhr wegen Umbau der Medientechnik gesperrt. Ausweichraum ist 1B-103.
    Beste Grüße, Empfang
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-10-12 13:00, 2026-10-13 10:00]
- id: t21-d02
  map: demo
  category: cleaning
  language: en
  send_time: 2026-10-12 10:00
  subject: "Carpet shampooing tonight, 2F A sector"
  text: |
    Housekeeping will shampoo the carpet in the A-sector corridor on the 2nd floor tonight
    from 19:00 to 22:00. The floor will stay damp until about midnight - please avoid the
    corridor until then if possible.
  relevant: true
  hard: []
  soft: [SBa-F2-COR]
  window: [2026-10-12 19:00, 2026-10-13 00:00]
- id: t21-d03
  map: demo
  category: vertical
  language: zh
  send_time: 2026-10-12 14:00
  subject: "1号电梯年检停运"
  text: |
    通知：SB楼1号电梯（SB-E1）将于10月13日（周二）全天进行年度检验，停止运行。
    请使用2号电梯或楼梯。
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-10-13 00:00, 2026-10-13 23:59]
- id: t21-d04
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-10-12 16:00
  subject: "Cake time"
  text: |
    Cake time! 🎂 今天 Mei 生日，下午三点 kitchen 1C-108 集合～ 有 cheesecake
  relevant: false
- id: t21-d05
  map: demo
  category: network
  language: en
  send_time: 2026-10-13 08:30
  subject: "Core switch upgrade Wednesday night"
  text: |
    IT notice: we will upgrade the core switch in server room 1B-190 on Wednesday 14 Oct
    from 22:00 until Thursday 15 Oct 02:00. During this time Wi-Fi on the whole ground floor
    will be unstable, and access to 1B-190 itself is restricted to IT staff.
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SB-F1]
  window: [2026-10-14 22:00, 2026-10-15 02:00]
- id: t21-d06
  map: demo
  category: foreign
  language: de
  send_time: 2026-10-13 09:00
  subject: "WG: Sperrung Gebäude C, Campus Garching"
  text: |
    Zur Info, weitergeleitet von unserer Partneruniversität:
    Das Gebäude C am Campus Garching ist vom 14. bis 16.10. wegen Bauarbeiten komplett
    gesperrt. Betroffen sind auch die Besprechungsräume und Aufzüge dort.
  relevant: false
- id: t21-d07
  map: demo
  category: crowd
  language: zh
  send_time: 2026-10-13 11:00
  subject: "实验室开放日"
  text: |
    10月16日（周五）14:00-17:00 在主楼大厅（1B-100）举办实验室开放日，
    届时参观人流较多，请机器人尽量绕行大厅。
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-10-16 14:00, 2026-10-16 17:00]
- id: t21-d08
  map: demo
  category: maintenance
  language: en
  send_time: 2026-10-13 15:00
  subject: "Fume hood service - robotics lab"
  text: |
    The fume hood in the robotics lab 1C-102 will be serviced on Thursday 15 Oct from 8:00
    to 11:00. The lab is closed to everyone except the technicians during that time.
    The computer vision lab 1C-106 is not affected.
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-10-15 08:00, 2026-10-15 11:00]
- id: t21-d09
  map: demo
  category: end
  language: en
  send_time: 2026-10-12 17:45
  subject: "Re: Sperrung Besprechungsraum 1A-103"
  text: |
    Good news - the AV installation in 1A-103 finished early, the room is open again
    from now on.
  relevant: true
  lifted: [SBa-F1-03]
  before: [t21-d01]
- id: t21-d10
  map: demo
  category: security
  language: de
  send_time: 2026-10-14 07:30
  subject: "Zutrittskontrolle Serverraum 2B-290"
  text: |
    Sicherheitshinweis: Heute von 9 bis 12 Uhr gilt wegen eines externen Audits eine strenge
    Zutrittskontrolle für den Serverraum 2B-290 - kein Zutritt ohne Begleitung.
    Der Flur im B-Sektor im OG bleibt normal begehbar.
  relevant: true
  hard: [SBb-F2-UT]
  soft: []
  window: [2026-10-14 09:00, 2026-10-14 12:00]
- id: t21-d11
  map: demo
  category: negative
  language: zh
  send_time: 2026-10-14 09:00
  subject: "澄清"
  text: |
    澄清一下：昨天群里转的“二楼C区走廊封闭”是隔壁楼的通知，
    我们楼二楼C区走廊正常通行，不受影响。
  relevant: false
- id: t21-d12
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-10-14 10:00
  subject: "【施工通知】2A-205 washroom renovation"
  text: |
    【施工通知】2A-205 洗手间 renovation，10/15 - 10/21 期间关闭 closed。
    临时请用 2B-205，sorry for the inconvenience。
  relevant: true
  hard: [SBa-F2-05]
  soft: []
  window: [2026-10-15 00:00, 2026-10-21 23:59]
- id: t21-d13
  map: demo
  category: weather
  language: en
  send_time: 2026-10-14 17:00
  subject: "Heavy rain warning Thursday"
  text: |
    The weather service has issued a heavy rain warning for Thursday. The outdoor paths around
    the building may flood - please avoid the outside areas on Thursday 15 Oct between 6:00
    and 20:00 where possible.
  relevant: true
  hard: []
  soft: [outside]
  window: [2026-10-15 06:00, 2026-10-15 20:00]
- id: t21-d14
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-10-15 09:00
  subject: "Kolloquium am Freitag"
  text: |
    Herzliche Einladung: Dr. Clara Dubois spricht am Freitag um 16 Uhr in 2A-208 über
    "Taktile Sensorik für Greifroboter". Alle sind willkommen!
  relevant: false
- id: t21-d15
  map: demo
  category: time
  language: de
  send_time: 2026-10-15 10:50
  subject: "Verlängerung: Wartung Robotiklabor 1C-102"
  text: |
    Kurze Info: Die Wartung des Abzugs im Robotiklabor 1C-102 dauert länger als geplant.
    Das Labor bleibt heute voraussichtlich bis 15:00 Uhr gesperrt.
  relevant: true
  hard: [SBc-F1-02]
  soft: []
  window: [2026-10-15 08:00, 2026-10-15 15:00]
  before: [t21-d08]
- id: t21-d16
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-10-15 16:00
  subject: "保洁通知"
  text: |
    保洁通知：本周六（10月17日）上午9点到11点，一楼C区走廊和茶水间（1C-108）进行深度清洁，
    地面湿滑，请尽量避开。
  relevant: true
  hard: []
  soft: [SBc-F1-COR, SBc-F1-08]
  window: [2026-10-17 09:00, 2026-10-17 11:00]
- id: t21-d17
  map: demo
  category: service
  language: en
  send_time: 2026-10-15 17:30
  subject: "Kitchen closed Friday for fridge repair"
  text: |
    The fridge in the kitchen 1C-108 is broken. The kitchen will be closed on Friday 16 Oct
    from 10:00 to 14:00 while the technician repairs it. Please don't have lunch boxes
    delivered there - the meeting room 2B-203 can be used for lunch instead.
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-10-16 10:00, 2026-10-16 14:00]
- id: t21-d18
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-10-16 08:00
  subject: "Found: blue water bottle"
  text: |
    Found a blue water bottle in meeting room 2B-203 yesterday. It's now on Aisha Bello's
    desk in 2B-201.
  relevant: false
- id: t21-d19
  map: demo
  category: closure
  language: zh
  send_time: 2026-10-16 09:30
  subject: "人机交互实验室关闭通知"
  text: |
    人机交互实验室（2C-206）因设备搬迁，将于10月16日12:00至10月19日9:00关闭，请勿进入。
    隔壁的网络实验室2C-202不受影响，照常开放。
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-10-16 12:00, 2026-10-19 09:00]
- id: t21-d20
  map: demo
  category: foreign
  language: mixed
  send_time: 2026-10-16 11:00
  subject: "FYI 别的楼"
  text: |
    FYI 别的楼的通知：Building SA 的二楼 corridor 10/17 封闭，和我们 SB 楼没关系，don't worry
  relevant: false
- id: t21-d21
  map: demo
  category: vertical
  language: de
  send_time: 2026-10-16 13:00
  subject: "Treppenhaus A gesperrt am Samstag"
  text: |
    Das Treppenhaus A (SB-STA) wird am Samstag, 17.10., von 8:00 bis 16:00 Uhr neu gestrichen
    und ist in dieser Zeit auf beiden Etagen gesperrt. Treppenhaus C bleibt offen.
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  soft: []
  window: [2026-10-17 08:00, 2026-10-17 16:00]
- id: t21-d22
  map: demo
  category: negative
  language: en
  send_time: 2026-10-16 15:00
  subject: "Correction: stairwell A stays open"
  text: |
    Correction to today's note: the painting of stairwell A has been postponed indefinitely.
    Stairwell A stays open this weekend.
  relevant: true
  lifted: [SB-STA-F1, SB-STA-F2]
  before: [t21-d21]
- id: t21-d23
  map: demo
  category: crowd
  language: mixed
  send_time: 2026-10-17 08:00
  subject: "周日 kids workshop 提醒"
  text: |
    提醒一下：10/18 周日 10:00-15:00 在 1A-108 classroom 有 kids robotics workshop，
    大概 40 个小朋友，教室和 A 区一楼走廊会很挤，机器人尽量别过去～
  relevant: true
  hard: []
  soft: [SBa-F1-08, SBa-F1-COR]
  window: [2026-10-18 10:00, 2026-10-18 15:00]
- id: t21-d24
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-10-17 10:00
  subject: "组会地点变更"
  text: |
    下周一组会改到2A-203开，由Ivan Petrov主持，请大家提前准备进展汇报。
  relevant: false
- id: t21-d25
  map: demo
  category: end
  language: zh
  send_time: 2026-10-18 18:00
  subject: "2A-205洗手间恢复开放"
  text: |
    2A-205洗手间改造提前完工，即日起恢复开放。
  relevant: true
  lifted: [SBa-F2-05]
  before: [t21-d12]
- id: t21-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-10-12 09:00
  subject: "E1d-F1-13湿实验室关闭"
  text: |
    各位：E1d-F1-13 测试实验研究室（湿）因通风系统故障，自即日起关闭，
    恢复时间另行通知。请勿进入。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-10-12 09:00, open]
- id: t21-c02
  map: cad
  category: end
  language: zh
  send_time: 2026-10-15 14:00
  subject: "E1d-F1-13恢复使用"
  text: |
    E1d-F1-13 湿实验室的通风系统已修复并通过检测，实验室即日起恢复使用。
  relevant: true
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
  before: [t21-c01]
- id: t21-c03
  map: cad
  category: crowd
  language: en
  send_time: 2026-10-12 10:00
  subject: "Career fair Wednesday"
  text: |
    The autumn career fair takes place in the lecture hall E1a-F1-01 (363 seats) on
    Wednesday 14 Oct, 13:00-17:00. Expect heavy traffic in the hall and in the main lobby
    in front of it during the fair.
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-10-14 13:00, 2026-10-14 17:00]
- id: t21-c04
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-10-12 11:00
  subject: "开水间更换滤芯"
  text: |
    今天下午开水间热水器更换滤芯，约30分钟，期间请勿接水。给大家带来不便请谅解。
  relevant: false
- id: t21-c05
  map: cad
  category: renovation
  language: mixed
  send_time: 2026-10-12 15:00
  subject: "E2 微型教室 smart board 安装"
  text: |
    本周 E2-F1-13 和 E2-F1-14 两间微型教室装修，安装 new smart boards，
    10/13 - 10/17 rooms closed，上课请改到其他教室。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-10-13 00:00, 2026-10-17 23:59]
- id: t21-c06
  map: cad
  category: maintenance
  language: de
  send_time: 2026-10-13 08:00
  subject: "Wartung Klimaanlage E1d-F1-02"
  text: |
    Heute, Dienstag 13.10., wird von 9 bis 15 Uhr die Klimaanlage im Technikraum E1d-F1-02
    (空调机房) gewartet; der Raum ist gesperrt. Im benachbarten Konferenzraum (会议室) kann
    es laut werden, er bleibt aber geöffnet.
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-10-13 09:00, 2026-10-13 15:00]
- id: t21-c07
  map: cad
  category: network
  language: en
  send_time: 2026-10-13 09:30
  subject: "Network upgrade E2 micro-classrooms"
  text: |
    On Thursday 15 Oct from 8:00 to 18:00 the network in the micro-classrooms E2-F1-08,
    E2-F1-09 and E2-F1-10 will be upgraded. Wi-Fi will be off in those rooms.
  relevant: true
  hard: []
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-10-15 08:00, 2026-10-15 18:00]
- id: t21-c08
  map: cad
  category: foreign
  language: zh
  send_time: 2026-10-13 12:00
  subject: "生命学院报告厅维修"
  text: |
    转发：生命科学与技术学院（SLST）一楼报告厅将于10月14日封闭维修，
    原定在该报告厅的讲座改至线上进行。
  relevant: false
- id: t21-c09
  map: cad
  category: security
  language: en
  send_time: 2026-10-13 16:00
  subject: "Offices E1d-F1-08 / -09 locked"
  text: |
    Following the laptop thefts last week, the offices E1d-F1-08 and E1d-F1-09 will be
    locked from today 18:00 until Monday 19 Oct 08:00. Robot deliveries to these two
    offices are suspended; please leave parcels at office E1d-F1-10 instead.
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09"]
  soft: []
  window: [2026-10-13 18:00, 2026-10-19 08:00]
- id: t21-c10
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-10-14 07:40
  subject: "淋浴间消毒"
  text: |
    今天10:00-11:30，保洁将对一楼淋浴间和残卫清洁间进行消毒，期间暂停使用，请勿进入。
  relevant: true
  hard: ["淋浴", "残卫 清洁间"]
  soft: []
  window: [2026-10-14 10:00, 2026-10-14 11:30]
- id: t21-c11
  map: cad
  category: negative
  language: de
  send_time: 2026-10-14 09:00
  subject: "Klarstellung Bürosperrung"
  text: |
    Zur Klarstellung: Die Sperrung betrifft nur die Büros E1d-F1-08 und E1d-F1-09.
    Die Büros E1d-F1-10 und E1d-F1-11 sind ganz normal zugänglich.
  relevant: false
- id: t21-c12
  map: cad
  category: vertical
  language: mixed
  send_time: 2026-10-14 11:00
  subject: "E2 客梯 maintenance"
  text: |
    E2 客梯 maintenance：明天 10/15 9:00-12:00 停用，电梯厅那边暂时不要过去，请走楼梯。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-10-15 09:00, 2026-10-15 12:00]
- id: t21-c13
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-10-14 14:00
  subject: "Theory group seminar"
  text: |
    Reminder: the theory & computation group (理论与计算研究室, E1b-F1-07 / E1b-F1-08)
    holds its weekly seminar on Friday at 10:00. Snacks provided!
  relevant: false
- id: t21-c14
  map: cad
  category: closure
  language: en
  send_time: 2026-10-14 16:30
  subject: "Teaching lab E1c-F1-05 closed Thu/Fri"
  text: |
    The teaching lab E1c-F1-05 will be closed on Thursday 15 Oct and Friday 16 Oct for the
    annual equipment inventory. The neighbouring labs E1c-F1-04 and E1c-F1-06 remain open.
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-10-15 00:00, 2026-10-16 23:59]
- id: t21-c15
  map: cad
  category: time
  language: zh
  send_time: 2026-10-15 07:30
  subject: "更正：E1c-F1-05盘点时间"
  text: |
    更正：E1c-F1-05 教学实验室的设备盘点只需一天，仅10月15日（周四）8:00-18:00关闭，
    周五正常开放。
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-10-15 08:00, 2026-10-15 18:00]
  before: [t21-c14]
- id: t21-c16
  map: cad
  category: weather
  language: zh
  send_time: 2026-10-15 12:00
  subject: "台风预警：阳台封闭"
  text: |
    台风预警：请于今晚18:00前关闭并锁好B区一楼阳台门。
    今晚18:00起至明天（16日）24:00，阳台禁止进入。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-10-15 18:00, 2026-10-17 00:00]
- id: t21-c17
  map: cad
  category: service
  language: de
  send_time: 2026-10-15 15:00
  subject: "Damentoilette außer Betrieb"
  text: |
    Die Damentoilette (女卫生间) im Erdgeschoss ist wegen eines Rohrbruchs außer Betrieb und
    bis auf Weiteres gesperrt. Die Toiletten im E2-Bereich sind nicht betroffen.
  relevant: true
  hard: ["女卫生间"]
  soft: []
  window: [2026-10-15 15:00, open]
- id: t21-c18
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-10-15 18:00
  subject: "happy hour cancelled"
  text: |
    周五在阳台的 happy hour cancelled 了 due to typhoon 🌀，改到下周五，同样时间～
  relevant: false
- id: t21-c19
  map: cad
  category: foreign
  language: en
  send_time: 2026-10-16 09:00
  subject: "SEM building: micro-classrooms closed"
  text: |
    Forwarded from the School of Entrepreneurship and Management: the micro-classrooms in
    the SEM building, including rooms E2-101 to E2-110, are closed on Saturday for
    electrical work. This concerns the SEM building only.
  relevant: false
- id: t21-c20
  map: cad
  category: crowd
  language: zh
  send_time: 2026-10-16 10:00
  subject: "周六研究生考试"
  text: |
    本周六（10月17日）8:30-11:30，E2区微型教室 E2-F1-04、E2-F1-05、E2-F1-06、E2-F1-07 作为研究生考试考场，
    考场禁止进入；E2走廊请保持安静，尽量避免穿行。
  relevant: true
  hard: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室"]
  soft: ["微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏"]
  window: [2026-10-17 08:30, 2026-10-17 11:30]
- id: t21-c21
  map: cad
  category: renovation
  language: de
  send_time: 2026-10-16 11:00
  subject: "Renovierung Büros E1d-F1-11 und E1d-F1-12"
  text: |
    Vorankündigung: Die Büros E1d-F1-11 und E1d-F1-12 werden vom 19.10. bis einschließlich
    30.10. renoviert und sind in dieser Zeit nicht zugänglich. Die Kolleginnen und Kollegen
    ziehen vorübergehend in den Konferenzraum (会议室) um.
  relevant: true
  hard: ["E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2026-10-19 00:00, 2026-10-30 23:59]
- id: t21-c22
  map: cad
  category: end
  language: en
  send_time: 2026-10-16 17:00
  subject: "Ladies' restroom reopened"
  text: |
    The pipe has been fixed - the ladies' restroom (女卫生间) on the ground floor is open again.
  relevant: true
  lifted: ["女卫生间"]
  before: [t21-c17]
- id: t21-c23
  map: cad
  category: negative
  language: zh
  send_time: 2026-10-16 20:00
  subject: "研究生考试取消"
  text: |
    通知：原定本周六上午在E2-F1-04至E2-F1-07的研究生考试取消（已改为线上进行），
    相关教室和E2走廊均正常使用。
  relevant: true
  lifted: ["E2-F1-05 E2-F1-04 微型教室 微型教室", "E2-F1-07 E2-F1-06 微型教室", "微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏"]
  before: [t21-c20]
- id: t21-c24
  map: cad
  category: maintenance
  language: mixed
  send_time: 2026-10-17 10:00
  subject: "风井 inspection 今天下午"
  text: |
    今天下午 14:00-16:00 风井 inspection，维修通道 M1528 临时封闭，pls do not enter.
  relevant: true
  hard: ["通道 M1528"]
  soft: []
  window: [2026-10-17 14:00, 2026-10-17 16:00]
- id: t21-c25
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-10-18 10:00
  subject: "SIST-Wochenrückblick"
  text: |
    SIST-Wochenrückblick:
    1) Der neue Wasserspender im 开水间 ist installiert.
    2) Das Lehrlabor E1c-F1-01 hat zehn neue Oszilloskope bekommen.
    3) Herzlichen Glückwunsch an das Siegerteam des Hackathons im Konferenzraum (会议室)!
  relevant: false
- id: t21-u01
  map: utm
  category: vertical
  language: en
  send_time: 2026-10-12 08:00
  subject: "Lift E2-P3 out of service this week"
  text: |
    The lift E2-P3 in the D sector is out of service from today, Monday 12 Oct, until
    Friday 16 Oct (end of day) for cable replacement. The lift E2-P4 right next to it works
    normally.
  relevant: true
  hard: [E2-P3]
  soft: []
  window: [2026-10-12 08:00, 2026-10-16 23:59]
- id: t21-u02
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-10-12 13:00
  subject: "二楼大厅地面打蜡"
  text: |
    今晚19:00-21:00，E1二楼大厅（电梯厅）地面打蜡，期间请勿踩踏、禁止通行。
  relevant: true
  hard: [E1-F2-COR-01]
  soft: []
  window: [2026-10-12 19:00, 2026-10-12 21:00]
- id: t21-u03
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-10-12 15:00
  subject: "Einladung Doktorandenstammtisch"
  text: |
    Einladung zum Doktorandenstammtisch am Donnerstag ab 18 Uhr! Treffpunkt ist das Foyer
    von E1 im EG, danach gehen wir gemeinsam zum Restaurant.
  relevant: false
- id: t21-u04
  map: utm
  category: network
  language: mixed
  send_time: 2026-10-13 09:00
  subject: "IT 通知：B区二楼网络割接"
  text: |
    IT 通知：10/14（周三）14:00-17:00 B区二楼（1B-201 ~ 1B-212 及走廊）网络割接，
    Wi-Fi 和有线网络都会中断，please plan accordingly.
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-10-14 14:00, 2026-10-14 17:00]
- id: t21-u05
  map: utm
  category: crowd
  language: en
  send_time: 2026-10-13 11:00
  subject: "Open house Saturday"
  text: |
    Open house for prospective students on Saturday 17 Oct, 9:00-12:00. The tour groups
    will walk through the B-sector main corridor on the ground floor and visit the
    classrooms 1B-101, 1B-103, 1B-105 and 1B-107. The labs are not part of the tour.
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01, E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  window: [2026-10-17 09:00, 2026-10-17 12:00]
- id: t21-u06
  map: utm
  category: foreign
  language: zh
  send_time: 2026-10-13 14:00
  subject: "创艺楼三楼停电"
  text: |
    转发：创艺楼三楼10月14日9:00-12:00停电检修，三楼走廊和会议室暂停使用。
  relevant: false
- id: t21-u07
  map: utm
  category: closure
  language: de
  send_time: 2026-10-14 08:00
  subject: "Raum 1A-101 gesperrt"
  text: |
    Der Raum 1A-101 ist wegen Schimmelbefalls ab sofort bis Freitag, 16.10., 18:00 Uhr
    gesperrt. Bitte nicht betreten.
  relevant: true
  hard: [E1c-F1-01]
  soft: []
  window: [2026-10-14 08:00, 2026-10-16 18:00]
- id: t21-u08
  map: utm
  category: negative
  language: en
  send_time: 2026-10-14 10:00
  subject: "Re: Raum 1A-101 gesperrt"
  text: |
    Just to avoid confusion: the mould issue is only in 1A-101. The C-sector corridor on
    the ground floor and room 1A-103 next door are fine and open as usual.
  relevant: false
- id: t21-u09
  map: utm
  category: renovation
  language: zh
  send_time: 2026-10-14 12:00
  subject: "1C-201改造通知"
  text: |
    通知：E1A二楼1C-201及其两个前厅（E1a-F2-PF2、E1a-F2-PF3）自10月15日起进行改造，
    预计至11月13日完工，施工期间全部关闭。
  relevant: true
  hard: [E1a-F2-01, E1a-F2-PF2, E1a-F2-PF3]
  soft: []
  window: [2026-10-15 00:00, 2026-11-13 23:59]
- id: t21-u10
  map: utm
  category: security
  language: en
  send_time: 2026-10-14 15:00
  subject: "Area cordoned off - B sector"
  text: |
    Campus security: due to an ongoing investigation, the staircase E1-ST-05 and the side
    corridor E1b-F1-COR-03 are cordoned off from now until 20:00 today. Do not enter.
  relevant: true
  hard: [E1-ST-05, E1b-F1-COR-03]
  soft: []
  window: [2026-10-14 15:00, 2026-10-14 20:00]
- id: t21-u11
  map: utm
  category: weather
  language: de
  send_time: 2026-10-15 07:00
  subject: "Unwetterwarnung"
  text: |
    Unwetterwarnung: Wegen Starkregens bitte heute bis 22:00 Uhr alle Außenbereiche rund um
    das Gebäude meiden, soweit möglich.
  relevant: true
  hard: []
  soft: [outside]
  window: [2026-10-15 07:00, 2026-10-15 22:00]
- id: t21-u12
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-10-15 10:00
  subject: "【失物招领】"
  text: |
    【失物招领】在1B-206（Fujing Xie老师办公室）门口捡到校园卡一张，失主请到1B-206领取。
  relevant: false
- id: t21-u13
  map: utm
  category: time
  language: en
  send_time: 2026-10-15 12:00
  subject: "Update: 1A-101 reopens earlier"
  text: |
    Update on 1A-101: the mould remediation is going faster than expected. The room stays
    closed only until today, Thursday 15 Oct, 18:00 instead of Friday.
  relevant: true
  hard: [E1c-F1-01]
  soft: []
  window: [2026-10-14 08:00, 2026-10-15 18:00]
  before: [t21-u07]
- id: t21-u14
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-10-15 16:00
  subject: "D区一楼换灯管"
  text: |
    明天 10/16 上午 9-11 点 D区一楼 1D-103 办公区（1D-103.A ~ E）走廊换灯管，
    workers 会在 E1d-F1-COR-03 架梯子，请尽量绕行；办公室正常使用。
  relevant: true
  hard: []
  soft: [E1d-F1-COR-03]
  window: [2026-10-16 09:00, 2026-10-16 11:00]
- id: t21-u15
  map: utm
  category: service
  language: zh
  send_time: 2026-10-16 08:00
  subject: "B区二楼淋浴间暂停开放"
  text: |
    B区二楼淋浴间（E1b-F2-SHOWER）热水系统故障，即日起暂停开放，维修完成后另行通知。
  relevant: true
  hard: [E1b-F2-SHOWER]
  soft: []
  window: [2026-10-16 08:00, open]
- id: t21-u16
  map: utm
  category: end
  language: de
  send_time: 2026-10-17 09:00
  subject: "Dusche B-Sektor wieder offen"
  text: |
    Die Dusche im B-Sektor im 1. OG ist repariert und ab sofort wieder geöffnet.
  relevant: true
  lifted: [E1b-F2-SHOWER]
  before: [t21-u15]
- id: t21-u17
  map: utm
  category: foreign
  language: de
  send_time: 2026-10-16 12:00
  subject: "WG: Aufzugssperrung Tongji"
  text: |
    Weitergeleitet zur Info: An der Tongji-Universität ist im Gebäude A der Aufzug vom
    17. bis 19.10. gesperrt. Wer dort Termine hat, bitte die Treppe nutzen.
  relevant: false
- id: t21-u18
  map: utm
  category: negative
  language: zh
  send_time: 2026-10-16 14:00
  subject: "关于“E1大厅周末封闭”的说明"
  text: |
    关于群里转发的“E1大厅周末封闭”：那是去年的旧通知，请忽略。本周末E1一楼大厅正常开放。
  relevant: false
- id: t21-u19
  map: utm
  category: closure
  language: en
  send_time: 2026-10-17 08:00
  subject: "Weekend facility digest"
  text: |
    Weekend facility digest
    (1) Room 1D-208 is closed on Sunday 18 Oct from 8:00 to 18:00 while the Mars Lab robots
        are moved in. Please keep out.
    (2) The coffee machine in the lobby has been repaired.
    (3) Reminder: 1D-201 meeting room bookings now go through the new booking system.
  relevant: true
  hard: [E1d-F2-06]
  soft: []
  window: [2026-10-18 08:00, 2026-10-18 18:00]
- id: t21-u20
  map: utm
  category: end
  language: mixed
  send_time: 2026-10-18 19:00
  subject: "1C-201 改造 update"
  text: |
    1C-201 改造 update：前厅 E1a-F2-PF2 的临时围挡已拆除，reopened 可以通行了；
    1C-201 本身和 E1a-F2-PF3 继续关闭 until 11/13。
  relevant: true
  lifted: [E1a-F2-PF2]
  hard: [E1a-F2-01, E1a-F2-PF3]
  soft: []
  window: [2026-10-15 00:00, 2026-11-13 23:59]
  before: [t21-u09]
