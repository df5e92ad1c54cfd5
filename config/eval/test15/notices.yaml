# Blind test15 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t15-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-06-29 08:40
  subject: "Mars Lab 1D-105 closed Tue-Wed (equipment installation)"
  text: |
    Dear all,

    the vendor will install the new motion-capture system in the Mars Lab (1D-105)
    on Tuesday and Wednesday. The lab is closed from Tuesday 08:00 until Wednesday
    18:00. Our lab meetings move to the meeting room 1D-101, which stays open as
    usual. Deliveries for the lab please leave at Prof. Schwertfeger's office 1D-103.A.

    Thanks,
    Mars Lab admin
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-06-30 08:00, 2026-07-01 18:00]
- id: t15-p02
  map: paper
  category: closure
  language: zh
  send_time: 2026-06-29 10:05
  subject: "【通知】1B-109 贵宾会议室 7月2日上午暂停使用"
  text: |
    各位老师：
    因学院接待外宾，B区一楼 1B-109 贵宾会议室（VIP会议室）7月2日（周四）8:00-12:00
    暂停对外开放，期间请勿进入，也不接受预约。二楼的 1B-209 会议室不受影响，可正常预约使用。
    学院办公室
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-07-02 08:00, 2026-07-02 12:00]
- id: t15-p03
  map: paper
  category: renovation
  language: de
  send_time: 2026-06-29 11:20
  subject: "Renovierung Seminarräume 1A-201, 1A-203, 1A-205"
  text: |
    Liebe Kolleginnen und Kollegen,

    ab Mittwoch (1. Juli), 8:00 Uhr, werden die Räume 1A-201, 1A-203 und 1A-205 im
    2. Stock (C-Sektor) renoviert (Boden und Beleuchtung). Die Räume sind bis auf
    Weiteres gesperrt. Der Flur davor bleibt begehbar. Lehrveranstaltungen werden in
    den Raum 1A-207 verlegt.

    Viele Grüße
    Facility Management
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-07-01 08:00, open]
- id: t15-p04
  map: paper
  category: time
  language: mixed
  send_time: 2026-06-30 09:15
  subject: "Re: Renovierung 1A-201/203/205 — 完工时间更新"
  text: |
    Update: 施工队刚确认 the renovation of 1A-201, 1A-203 and 1A-205 will be finished
    by Friday 3 July 18:00. 周六起三间房恢复正常使用。Start time unchanged (Wed 08:00).

    > ab Mittwoch (1. Juli), 8:00 Uhr, werden die Räume 1A-201, 1A-203 und 1A-205 im
    > 2. Stock (C-Sektor) renoviert ... Die Räume sind bis auf Weiteres gesperrt.
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
  soft: []
  window: [2026-07-01 08:00, 2026-07-03 18:00]
  before: [t15-p03]
- id: t15-p05
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-06-30 16:30
  subject: "D区二楼主走廊空调检修"
  text: |
    【物业通知】
    明天（7月1日 周三）9:00-12:00 对D区二楼主走廊的吊顶空调进行检修，走廊内会架设梯子，
    检修期间禁止通行。一楼D区走廊不受影响。给您带来不便，敬请谅解。
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2026-07-01 09:00, 2026-07-01 12:00]
- id: t15-p06
  map: paper
  category: cleaning
  language: en
  send_time: 2026-07-03 17:00
  subject: "Floor waxing in the ground-floor lobby on Saturday"
  text: |
    Hi all,
    the cleaning company will wax the floor of the ground-floor lobby tomorrow
    (Sat 4 July) from 07:00 to 11:00. The floor will be wet and slippery; if you
    have to cross it, walk along the walls and be careful. The lifts next to the
    lobby keep running.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-07-04 07:00, 2026-07-04 11:00]
- id: t15-p07
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-07-01 12:00
  subject: "毕业合影 Graduation photos — 周五下午 1F 大厅"
  text: |
    各位同学 / Dear students,
    毕业合影定于 7月3日 周五 14:00-17:00 在一楼大厅 (1F lobby) 进行，届时人会很多 —
    expect big crowds and a photographer's stage in the lobby.
    集合点 assembly point: 大厅内 E1-P1 电梯旁边。
    学位服 gowns can be picked up from 1B-102 before 13:30.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-07-03 14:00, 2026-07-03 17:00]
- id: t15-p08
  map: paper
  category: network
  language: de
  send_time: 2026-06-30 14:00
  subject: "WLAN-Ausfall im 2. Stock, Sektor D (Mittwochnachmittag)"
  text: |
    Hallo zusammen,

    wegen Austausch der Access Points fällt am Mittwoch, 1.7., von 13:00 bis 16:00 Uhr
    das WLAN in den Räumen 1D-202, 1D-204, 1D-206 und 1D-208 aus. Das kabelgebundene
    Netz im Besprechungsraum 1D-201 funktioniert weiterhin.

    IT-Service
  relevant: true
  hard: []
  soft: [E1d-F2-03, E1d-F2-04, E1d-F2-05, E1d-F2-06]
  window: [2026-07-01 13:00, 2026-07-01 16:00]
- id: t15-p09
  map: paper
  category: vertical
  language: zh
  send_time: 2026-06-29 17:45
  subject: "电梯年检通知（E2-P3）"
  text: |
    明天（6/30 周二）9:00-11:30 D区 E2-P3 号电梯进行年度检验，停止运行。
    上下楼请使用旁边的 E2-P4 电梯或 E1-ST-08 楼梯。
  relevant: true
  hard: [E2-P3]
  soft: []
  window: [2026-06-30 09:00, 2026-06-30 11:30]
- id: t15-p10
  map: paper
  category: end
  language: en
  send_time: 2026-06-30 10:40
  subject: "Lift E2-P3 back in service"
  text: |
    Good news: the annual inspection of lift E2-P3 finished early. The lift is back
    in normal operation as of now (10:40). Thanks for your patience.
  relevant: true
  hard: []
  soft: []
  before: [t15-p09]
  lifted: [E2-P3]
- id: t15-p11
  map: paper
  category: negative
  language: zh
  send_time: 2026-07-01 09:30
  subject: "关于周五消防演练的说明"
  text: |
    群里有同学问：本周五的消防演练只在生命学院大楼进行，我们信息学院D区不参与，
    1D-101 会议室和 Mars Lab 照常使用，不用疏散，也不用关门。
  relevant: false
- id: t15-p12
  map: paper
  category: security
  language: en
  send_time: 2026-07-01 15:10
  subject: "Restricted access: B-sector 2F corridor during delegation visit (Thu)"
  text: |
    Dear colleagues,

    on Thursday 2 July from 13:30 to 16:00 a government delegation will visit the
    B sector. During that time the B-sector corridor on the 2nd floor (E1b-F2-COR-01)
    is restricted to badge holders accompanied by security staff: no carts, robots or
    deliveries. The VIP room 1B-209 is reserved for the delegation and closed to
    everybody else in that period.

    Campus Security Office
  relevant: true
  hard: [E1b-F2-COR-01, E1b-F2-12]
  soft: []
  window: [2026-07-02 13:30, 2026-07-02 16:00]
- id: t15-p13
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-06-30 12:20
  subject: "Lost & found: black umbrella in 1B-105"
  text: |
    Someone left a black folding umbrella in classroom 1B-105 after this morning's
    lecture. It's now at the front desk in the lobby, right next to lift E1-P1.
    Please pick it up before Friday.
  relevant: false
- id: t15-p14
  map: paper
  category: foreign
  language: zh
  send_time: 2026-07-02 08:10
  subject: "【转发】生命学院大楼 B区二楼 停电通知"
  text: |
    转发自生命科学与技术学院（SLST）：
    7月3日（周五）8:00-12:00，生命学院大楼B区二楼配电改造，整层停电，
    B区二楼各实验室请提前做好准备，期间请勿进入。
    —— 本通知与信息学院大楼无关，仅供知悉。
  relevant: false
- id: t15-p15
  map: paper
  category: weather
  language: en
  send_time: 2026-07-02 16:00
  subject: "Typhoon warning: balconies and outdoor areas"
  text: |
    The Shanghai Meteorological Service has issued a yellow typhoon warning.
    From today 18:00 until Friday (3 July) 12:00:
    - the B-sector balconies on both floors are closed and their doors locked;
    - please stay off the outdoor areas around the building (no outdoor deliveries);
    - the main entrance in the lobby stays open, but expect a wet, slippery floor there.
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL, outdoor]
  soft: [E1-F1-COR-01]
  window: [2026-07-02 18:00, 2026-07-03 12:00]
- id: t15-p16
  map: paper
  category: service
  language: zh
  send_time: 2026-06-30 17:20
  subject: "桶装水配送时间调整"
  text: |
    各位老师：
    送水公司明天（周三）上午 9:00-11:00 将在D区一楼主走廊集中卸货，走廊会临时堆放水桶，
    通行请注意避让。二楼不受影响。
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-07-01 09:00, 2026-07-01 11:00]
- id: t15-p17
  map: paper
  category: crowd
  language: de
  send_time: 2026-06-29 13:00
  subject: "Klausur Robotik I — Räume 1B-101 und 1B-103"
  text: |
    Liebe Studierende,

    die Klausur "Robotik I" findet am Freitag, 3. Juli, von 9:00 bis 11:00 Uhr in den
    Räumen 1B-101 und 1B-103 statt. Während der Prüfung ist der Zutritt zu den Räumen
    nur für Prüfungsteilnehmer erlaubt. Im Hauptflur des B-Sektors bitte Ruhe bewahren
    und möglichst keine Transporte durchführen.

    Die Klausureinsicht ist nächste Woche im Büro von Prof. Kneip (1B-112).
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-07-03 09:00, 2026-07-03 11:00]
- id: t15-p18
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-07-01 10:00
  subject: "Seminar: Semantic SLAM with osmAG — 周四 15:00 @ 1D-201"
  text: |
    Speaker: Dr. Li (TUM)
    Time: 7月2日 周四 15:00-16:00
    Venue: 1D-201 meeting room（二楼D区）
    欢迎大家参加，茶歇 provided. Zoom link will be shared in the group.
  relevant: false
- id: t15-p19
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-07-02 18:30
  subject: "C区一楼教室地毯清洗"
  text: |
    通知：本周六（7月4日）8:00-17:00 对 1A-107、1A-109、1A-111 三间教室进行地毯清洗，
    期间教室封闭。桌椅会临时堆放在C区一楼主走廊靠墙一侧，走廊变窄，通过时请小心。
    机器人实训室 1A-106 不受影响。
  relevant: true
  hard: [E1c-F1-04, E1c-F1-05, E1c-F1-06]
  soft: [E1c-F1-COR-01]
  window: [2026-07-04 08:00, 2026-07-04 17:00]
- id: t15-p20
  map: paper
  category: maintenance
  language: en
  send_time: 2026-06-29 15:40
  subject: "FW: Planned power cut 1B-202 / 1B-204 / 1B-206"
  text: |
    ---------- Forwarded message ----------
    From: Campus Facilities
    Date: Mon, 29 Jun 2026
    Subject: Planned power cut

    Electrical maintenance will take place on Wednesday 1 July, 12:00-14:00.
    Rooms 1B-202, 1B-204 and 1B-206 (Prof. Fujing Xie) will be without power and
    closed to visitors while the electricians work. Other rooms on the B-sector
    second floor are not affected.
    ----------

    FYI - please save your work before noon. /Jing
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03, E1b-F2-04]
  soft: []
  window: [2026-07-01 12:00, 2026-07-01 14:00]
- id: t15-p21
  map: paper
  category: end
  language: zh
  send_time: 2026-07-01 14:05
  subject: "回复：FW: Planned power cut 1B-202 / 1B-204 / 1B-206"
  text: |
    1B-202 和 1B-204 已经恢复供电，可以正常进入了。
    1B-206 谢老师办公室的线路还在修，电工说大概 16:00 前搞定，这期间先别进去。

    > Rooms 1B-202, 1B-204 and 1B-206 (Prof. Fujing Xie) will be without power and
    > closed to visitors while the electricians work.
  relevant: true
  hard: [E1b-F2-04]
  soft: []
  window: [2026-07-01 12:00, 2026-07-01 16:00]
  before: [t15-p20]
  lifted: [E1b-F2-02, E1b-F2-03]
- id: t15-p22
  map: paper
  category: network
  language: en
  send_time: 2026-07-02 11:00
  subject: "Network switch replacement - robotics training lab & C corridor (tonight)"
  text: |
    IT will replace the network switches for the C sector ground floor tonight
    (Thursday) 19:00-22:00. Wi-Fi in the robotics training lab (1A-106) and along
    the C-sector main corridor will drop out intermittently. Rooms upstairs are
    not affected.
  relevant: true
  hard: []
  soft: [E1c-F1-08, E1c-F1-COR-01]
  window: [2026-07-02 19:00, 2026-07-02 22:00]
- id: t15-p23
  map: paper
  category: negative
  language: en
  send_time: 2026-06-29 18:10
  subject: "CANCELLED: Mars Lab closure Tue-Wed"
  text: |
    Update to this morning's mail: the motion-capture vendor has postponed the
    installation to August, so the Mars Lab (1D-105) stays open as usual on Tuesday
    and Wednesday. Sorry for the noise.
  relevant: true
  hard: []
  soft: []
  before: [t15-p01]
  lifted: [E1d-F1-13]
- id: t15-p24
  map: paper
  category: vertical
  language: mixed
  send_time: 2026-07-02 09:00
  subject: "楼梯扶手维修 Stair handrail repair (E1-ST-05 / E1-ST-06)"
  text: |
    明天 7/3 (Fri) 08:30-17:30 维修B区两部楼梯 E1-ST-05 和 E1-ST-06 的扶手,
    both staircases closed. 请使用电梯 E1-P2 or the stairs in the C sector. Thanks!
  relevant: true
  hard: [E1-ST-05, E1-ST-06]
  soft: []
  window: [2026-07-03 08:30, 2026-07-03 17:30]
- id: t15-p25
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-06-29 11:45
  subject: "Mensa-Speiseplan KW 27"
  text: |
    Hallo zusammen, hier der Speiseplan der Mensa für diese Woche:
    Mo: Kung-Pao-Hähnchen / Tofu
    Di: Nudeln mit Rindfleisch
    Mi: Dumpling-Tag
    Do: Curry
    Fr: BBQ
    Bestellungen für Gruppenessen bitte bis 10 Uhr am Empfang in der Lobby oder im
    Sekretariat 1D-102 abgeben.
  relevant: false
- id: t15-p26
  map: paper
  category: renovation
  language: zh
  send_time: 2026-06-29 09:00
  subject: "信息学院行政周报（6月29日-7月5日）"
  text: |
    各位老师、同学，本周事项如下：
    一、D区一楼 1D-106、1D-108 装修工程继续进行，即日起至 7月10日 18:00，两间房间封闭，请勿进入。
    二、图书角新到一批机器人学教材，欢迎到 1B-102 借阅。
    三、7月3日（周五）下午 学院教职工大会在 1C-101 召开，请各位老师准时参加。
    四、暑期办公时间调整为 8:30-17:00。
    学院办公室
  relevant: true
  hard: [E1d-F1-05, E1d-F1-06]
  soft: []
  window: [2026-06-29 09:00, 2026-07-10 18:00]
- id: t15-p27
  map: paper
  category: security
  language: en
  send_time: 2026-07-04 10:15
  subject: "URGENT: suspicious bag in staircase E1-ST-01"
  text: |
    Security alert: an unattended bag was found in staircase E1-ST-01 (south-west
    corner, next to the lecture hall 1C-101). The staircase is cordoned off on both
    floors until campus police have checked it. Please do not use it. The lecture
    hall itself is not affected - enter it from the lobby side.
  relevant: true
  hard: [E1-ST-01]
  soft: []
  window: [2026-07-04 10:15, open]
- id: t15-p28
  map: paper
  category: time
  language: de
  send_time: 2026-07-01 08:30
  subject: "Änderung: Klausur Robotik I jetzt 13-15 Uhr"
  text: |
    Achtung, Terminänderung! Die Klausur "Robotik I" am Freitag, 3. Juli, beginnt nicht
    um 9:00, sondern erst um 13:00 Uhr und endet um 15:00 Uhr. Die Räume bleiben 1B-101
    und 1B-103. Alle anderen Hinweise (Ruhe im Hauptflur des B-Sektors, keine Transporte)
    gelten weiterhin.
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-07-03 13:00, 2026-07-03 15:00]
  before: [t15-p17]
- id: t15-p29
  map: paper
  category: foreign
  language: en
  send_time: 2026-06-30 08:00
  subject: "SPST building: meeting room 1D-101 closed this week"
  text: |
    From the School of Physical Science and Technology office:
    due to water damage, the SPST meeting room 1D-101 and the adjacent corridor in the
    SPST building are closed until Friday. SIST colleagues who booked it for joint
    meetings, please use the SPST seminar room 2-101 instead.
  relevant: false
- id: t15-p30
  map: paper
  category: end
  language: mixed
  send_time: 2026-07-04 12:40
  subject: "All clear / 警报解除: E1-ST-01"
  text: |
    校警已检查完毕，是一个学生忘记拿的书包 (just a forgotten backpack).
    Staircase E1-ST-01 重新开放 — reopened on both floors. 谢谢大家配合！
  relevant: true
  hard: []
  soft: []
  before: [t15-p27]
  lifted: [E1-ST-01]
- id: t15-u01
  map: utm
  category: closure
  language: zh
  send_time: 2026-06-29 08:15
  subject: "1A-101、1A-103 今天下午关闭"
  text: |
    今天（周一）13:00-18:00，C区一楼 1A-101 和 1A-103 两间教室布置考场，暂时关闭，请勿进入。
    需要自习的同学可以去 1A-105。
  relevant: true
  hard: [E1c-F1-01, E1c-F1-02]
  soft: []
  window: [2026-06-29 13:00, 2026-06-29 18:00]
- id: t15-u02
  map: utm
  category: vertical
  language: de
  send_time: 2026-06-29 09:05
  subject: "Aufzug E1-S1 außer Betrieb"
  text: |
    Der Aufzug E1-S1 an der Lobby ist seit heute früh defekt und bis auf Weiteres
    außer Betrieb. Bitte die Aufzüge E1-P1 oder E1-P2 benutzen. Der Techniker ist
    informiert.
  relevant: true
  hard: [E1-S1]
  soft: []
  window: [2026-06-29 09:05, open]
- id: t15-u03
  map: utm
  category: end
  language: en
  send_time: 2026-07-01 16:20
  subject: "Lift E1-S1 repaired"
  text: |
    The technician replaced the door sensor - lift E1-S1 has been working again since
    16:00 today. Thanks for using the other lifts in the meantime.
  relevant: true
  hard: []
  soft: []
  before: [t15-u02]
  lifted: [E1-S1]
- id: t15-u04
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-07-02 10:00
  subject: "Campus Open Day 开放日 — Saturday"
  text: |
    Dear all / 各位，
    本周六 7月4日 9:00-16:00 is Campus Open Day. 访客 groups will walk through the
    ground-floor lobby and the B-sector main corridor (1F) every 20 minutes — expect
    crowds there. 咨询台 info desk is next to lift E1-P1. 二楼照常，no visitors upstairs.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1b-F1-COR-01]
  window: [2026-07-04 09:00, 2026-07-04 16:00]
- id: t15-u05
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-06-30 15:00
  subject: "失物招领：U盘"
  text: |
    在 1D-103.A（Sören 老师办公室）门口捡到一个黑色U盘，上面贴着"thesis"标签。
    失主请到 1D-102 秘书处领取。
  relevant: false
- id: t15-u06
  map: utm
  category: network
  language: en
  send_time: 2026-06-30 13:30
  subject: "Wi-Fi AP upgrade - D sector, 2nd floor (tonight)"
  text: |
    Tonight (Tue 30 June) 20:00-23:00 IT upgrades all Wi-Fi access points in the
    D sector on the 2nd floor (rooms 1D-201 to 1D-208, including the offices, the
    Mars Lab 1D-205 and the corridors). Expect no wireless connectivity there.
    The D sector ground floor is unaffected.
  relevant: true
  hard: []
  soft: [E1d-F2]
  window: [2026-06-30 20:00, 2026-06-30 23:00]
- id: t15-u07
  map: utm
  category: cleaning
  language: de
  send_time: 2026-07-03 09:00
  subject: "Fensterreinigung Klassenräume 2. Stock (Samstag)"
  text: |
    Am Samstag, 4. Juli, werden von 8 bis 12 Uhr die Fenster in den Klassenräumen
    1B-201, 1B-203, 1B-205 und 1B-207 gereinigt. Die Räume sind in dieser Zeit
    gesperrt. Der VIP-Raum 1B-209 ist erst nächste Woche dran.
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10, E1b-F2-11]
  soft: []
  window: [2026-07-04 08:00, 2026-07-04 12:00]
- id: t15-u08
  map: utm
  category: foreign
  language: mixed
  send_time: 2026-07-01 11:30
  subject: "FYI: 行政楼 elevator maintenance"
  text: |
    Forwarding from 后勤: the elevators in the Administration Building (行政楼) will be
    under maintenance on 7/2, 9:00-17:00. 去行政楼办事的老师请走楼梯。
    SIST building not affected.
  relevant: false
- id: t15-u09
  map: utm
  category: weather
  language: zh
  send_time: 2026-07-01 13:40
  subject: "暴雨预警"
  text: |
    气象台发布暴雨橙色预警，今天 14:00-20:00 有强降雨。
    一楼大厅入口处地面湿滑，已铺防滑垫，请慢行；
    室外区域请尽量不要停留，快递小车和配送机器人暂停室外配送。
  relevant: true
  hard: [outdoor]
  soft: [E1-F1-COR-01]
  window: [2026-07-01 14:00, 2026-07-01 20:00]
- id: t15-u10
  map: utm
  category: security
  language: en
  send_time: 2026-07-01 17:00
  subject: "Access control upgrade, D sector offices 1D-103.B-E"
  text: |
    Tomorrow (Thursday) 10:00-15:00 the card readers of the offices 1D-103.B,
    1D-103.C, 1D-103.D and 1D-103.E will be replaced. The doors stay locked during
    the work - no entry, no deliveries. Prof. Schwertfeger's office 1D-103.A keeps
    its old reader and is accessible as usual.
  relevant: true
  hard: [E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2026-07-02 10:00, 2026-07-02 15:00]
- id: t15-u11
  map: utm
  category: negative
  language: mixed
  send_time: 2026-06-30 18:00
  subject: "辟谣：D区走廊 tomorrow is NOT closed"
  text: |
    群里传的"明天D区一楼走廊封闭"是误会 — that notice was for the SPST building.
    我们楼D区一楼、二楼走廊明天正常通行, no closure at all.
  relevant: false
- id: t15-u12
  map: utm
  category: renovation
  language: en
  send_time: 2026-06-29 07:50
  subject: "Lecture hall 1C-201 renovation this week"
  text: |
    The lecture hall 1C-201 on the 2nd floor will be renovated (new seats and
    projector) from Monday 29 June 08:00 to Sunday 5 July 18:00. The hall is closed.
    Courses are moved to the lecture hall 1C-101 downstairs, which is unaffected.
  relevant: true
  hard: [E1a-F2-01]
  soft: []
  window: [2026-06-29 08:00, 2026-07-05 18:00]
- id: t15-u13
  map: utm
  category: time
  language: zh
  send_time: 2026-07-03 16:00
  subject: "1C-201 报告厅装修延期"
  text: |
    因座椅到货延迟，二楼 1C-201 报告厅装修工程延期至 7月12日（周日）18:00 结束，
    期间继续封闭。一楼 1C-101 不受影响。
  relevant: true
  hard: [E1a-F2-01]
  soft: []
  window: [2026-06-29 08:00, 2026-07-12 18:00]
  before: [t15-u12]
- id: t15-u14
  map: utm
  category: service
  language: de
  send_time: 2026-07-02 08:00
  subject: "Lieferung neuer Kaffeemaschinen - D-Sektor Hauptflur"
  text: |
    Heute zwischen 10 und 11 Uhr liefert der Caterer die neuen Kaffeemaschinen.
    Der Hauptflur im D-Sektor (Erdgeschoss) ist in dieser Zeit durch Paletten
    blockiert. Bitte über die Lobby ausweichen.
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-07-02 10:00, 2026-07-02 11:00]
- id: t15-u15
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-07-03 12:00
  subject: "SIST Weekly #27"
  text: |
    Hi everyone, here is this week's digest:
    1. Colloquium "Robots that read notices" - Friday 16:00, VIP conference room 1B-209.
    2. Welcome to our new PhD students in the Mars Lab (1D-105)!
    3. Ping-pong tournament results are posted on the board next to lift E2-P4.
    4. Reminder: submit travel reimbursements by 10 July.
    Have a nice weekend!
  relevant: false
- id: t15-u16
  map: utm
  category: crowd
  language: zh
  send_time: 2026-06-29 16:00
  subject: "期末考试安排（B区一楼）"
  text: |
    7月2日（周四）8:00-10:00 期末考试在 1B-101、1B-103、1B-105、1B-107 进行。
    考试期间考场禁止入内，送货请避开。考生请携带学生证。
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: []
  window: [2026-07-02 08:00, 2026-07-02 10:00]
- id: t15-u17
  map: utm
  category: maintenance
  language: mixed
  send_time: 2026-06-30 10:00
  subject: "消防喷淋检查 sprinkler inspection — 1B-110 & 1B-112"
  text: |
    明天 (Wed 1 July) 14:00-15:30 消防公司 will check the sprinklers in Jiajie Zhang 老师
    (1B-110) 和 Tom Kneip 老师 (1B-112) 的办公室。期间办公室 closed，请勿入内。
    Fujing Xie's office 1B-106 was already done last week.
  relevant: true
  hard: [E1b-F1-06, E1b-F1-07]
  soft: []
  window: [2026-07-01 14:00, 2026-07-01 15:30]
- id: t15-u18
  map: utm
  category: closure
  language: en
  send_time: 2026-07-03 11:00
  subject: "Room 1D-207 closed - water leak"
  text: |
    A pipe above room 1D-207 (2nd floor, D sector) is leaking. The room is closed
    with immediate effect until further notice. Buckets are in place; please don't
    move them. The Mars Lab 1D-205 next to it is dry and open.
  relevant: true
  hard: [E1d-F2-14]
  soft: []
  window: [2026-07-03 11:00, open]
- id: t15-u19
  map: utm
  category: foreign
  language: de
  send_time: 2026-07-02 14:30
  subject: "Weitergeleitet: Sperrung im Gebäude der School of Creativity and Art"
  text: |
    Zur Info: Im Gebäude der SCA (School of Creativity and Art) ist der
    Ausstellungsraum im Erdgeschoss vom 2. bis 6. Juli wegen Aufbauarbeiten gesperrt,
    ebenso der Lastenaufzug dort. Unser Gebäude ist nicht betroffen.
  relevant: false
- id: t15-u20
  map: utm
  category: end
  language: zh
  send_time: 2026-07-04 09:30
  subject: "1D-207 已恢复使用"
  text: |
    1D-207 上方水管已修复，地面已清理干燥，房间即日起恢复开放。感谢大家理解。
  relevant: true
  hard: []
  soft: []
  before: [t15-u18]
  lifted: [E1d-F2-14]
- id: t15-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-06-29 09:00
  subject: "Kitchen 1C-108 closed on Tuesday"
  text: |
    Hi all,
    the kitchen (1C-108) on the ground floor will be closed all day tomorrow,
    Tuesday 30 June, for a dishwasher replacement. Please use the water dispenser in
    the B-sector corridor in the meantime.
    Thanks - Facilities
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-06-30 00:00, 2026-06-30 23:59]
- id: t15-d02
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-07-03 15:00
  subject: "二楼A区走廊打蜡"
  text: |
    明天（周六）8:00-14:00 二楼A区主走廊打蜡，期间禁止通行，请勿穿行。
    B区、C区走廊正常开放。
  relevant: true
  hard: [SBa-F2-COR]
  soft: []
  window: [2026-07-04 08:00, 2026-07-04 14:00]
- id: t15-d03
  map: demo
  category: network
  language: de
  send_time: 2026-06-30 16:00
  subject: "Wartung Serverraum 1B-190 / WLAN-Einschränkungen"
  text: |
    Am Mittwoch, 1. Juli, 18:00-22:00 Uhr wird der Serverraum 1B-190 gewartet. Der
    Raum darf in dieser Zeit nur vom IT-Team betreten werden. Im gesamten B-Sektor des
    Erdgeschosses (inkl. Eingangshalle) ist das WLAN in dieser Zeit instabil.
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1]
  window: [2026-07-01 18:00, 2026-07-01 22:00]
- id: t15-d04
  map: demo
  category: vertical
  language: en
  send_time: 2026-07-01 17:30
  subject: "Elevator E2 out of service Thursday"
  text: |
    Elevator E2 will be out of service on Thursday 2 July from 08:00 to 17:00 for a
    cable replacement (both floors). Elevator E1 right next to it works normally;
    please use E1.
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2026-07-02 08:00, 2026-07-02 17:00]
- id: t15-d05
  map: demo
  category: time
  language: mixed
  send_time: 2026-07-02 15:30
  subject: "E2 电梯维修延长 — extended until Friday noon"
  text: |
    更新：E2 电梯换钢丝绳比预期复杂, the work is extended until tomorrow
    (Fri 3 July) 12:00. E1 电梯正常使用。
  relevant: true
  hard: [SB-E2-F1, SB-E2-F2]
  soft: []
  window: [2026-07-02 08:00, 2026-07-03 12:00]
  before: [t15-d04]
- id: t15-d06
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-07-01 10:30
  subject: "Card for Akiko"
  text: |
    Akiko Sato is leaving us at the end of July :( There's a farewell card going
    around - it is currently in Mei Chen's office (1B-102). Please sign it by Friday
    and pass it on to Jonas Weber in 1B-104.
  relevant: false
- id: t15-d07
  map: demo
  category: crowd
  language: zh
  send_time: 2026-06-30 09:00
  subject: "明日企业招聘会"
  text: |
    7月1日（周三）10:00-16:00 企业招聘会在一楼大厅（1B-100）举行，约 20 家公司摆展位，
    人流量较大，请大家尽量绕行。签到台设在 E1 电梯旁边。
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-07-01 10:00, 2026-07-01 16:00]
- id: t15-d08
  map: demo
  category: security
  language: de
  send_time: 2026-06-29 10:00
  subject: "Zutrittsbeschränkung HRI-Labor 2C-206"
  text: |
    Ab sofort ist das Labor für Mensch-Roboter-Interaktion (2C-206) wegen eines
    vertraulichen Industrieprojekts bis auf Weiteres nur für Projektmitglieder
    zugänglich. Lieferungen bitte bei Mei Chen (2C-207) abgeben.
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-06-29 10:00, open]
- id: t15-d09
  map: demo
  category: renovation
  language: mixed
  send_time: 2026-06-29 08:00
  subject: "Office renovation 2A-202 & 2A-204 本周"
  text: |
    Dear colleagues,
    本周一 (29 June) 8:00 到周五 (3 July) 18:00, the offices of Omar Haddad (2A-202)
    and Clara Dubois (2A-204) will be renovated — 刷墙、换地板. No entry during the works.
    Omar 和 Clara 临时在 2A-203 会议室办公，mail for them please to 2A-203.
  relevant: true
  hard: [SBa-F2-02, SBa-F2-04]
  soft: []
  window: [2026-06-29 08:00, 2026-07-03 18:00]
- id: t15-d10
  map: demo
  category: negative
  language: en
  send_time: 2026-06-29 16:00
  subject: "Re: Kitchen 1C-108 closed on Tuesday - CANCELLED"
  text: |
    Correction: the dishwasher delivery was postponed, so the kitchen 1C-108 will
    NOT be closed tomorrow. Business as usual.

    > the kitchen (1C-108) on the ground floor will be closed all day tomorrow,
    > Tuesday 30 June, for a dishwasher replacement.
  relevant: true
  hard: []
  soft: []
  before: [t15-d01]
  lifted: [SBc-F1-08]
- id: t15-d11
  map: demo
  category: maintenance
  language: zh
  send_time: 2026-07-01 14:00
  subject: "A区洗手间维修"
  text: |
    明天（周四）9:00-12:00，A区一楼 1A-105 和二楼 2A-205 洗手间水管维修，暂停使用。
    请使用 B区二楼 2B-205 或 C区一楼 1C-104 洗手间。
  relevant: true
  hard: [SBa-F1-05, SBa-F2-05]
  soft: []
  window: [2026-07-02 09:00, 2026-07-02 12:00]
- id: t15-d12
  map: demo
  category: foreign
  language: en
  send_time: 2026-06-30 11:00
  subject: "Library building: elevator E1 out of order"
  text: |
    Message from the library: elevator E1 in the library building is out of order
    until Friday, and the ground-floor reading room there is closed for inventory.
    Our own building is not affected.
  relevant: false
- id: t15-d13
  map: demo
  category: weather
  language: de
  send_time: 2026-07-03 11:30
  subject: "Unwetterwarnung heute Nachmittag"
  text: |
    Der Wetterdienst warnt vor schweren Gewittern heute von 12:00 bis 20:00 Uhr.
    Bitte den Außenbereich meiden; Lieferungen zwischen den Gebäuden werden
    ausgesetzt. Innen bleibt alles geöffnet.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-07-03 12:00, 2026-07-03 20:00]
- id: t15-d14
  map: demo
  category: end
  language: zh
  send_time: 2026-07-03 17:30
  subject: "雷暴预警解除"
  text: |
    气象台已解除雷暴预警，室外区域恢复正常，楼间配送即时恢复。
  relevant: true
  hard: []
  soft: []
  before: [t15-d13]
  lifted: [outdoor]
- id: t15-d15
  map: demo
  category: service
  language: mixed
  send_time: 2026-06-29 15:00
  subject: "Catering 午餐会 — 1B-103 Tuesday"
  text: |
    明天 Tue 30 June 11:30-13:30, the catering service sets up a lunch buffet in the
    meeting room 1B-103 for the project review. 会议室 not available during that time.
    送餐小车会在一楼B区走廊来回, so the B corridor on 1F may be busy.
  relevant: true
  hard: [SBb-F1-03]
  soft: [SBb-F1-COR]
  window: [2026-06-30 11:30, 2026-06-30 13:30]
- id: t15-d16
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-06-30 19:00
  subject: "读书会 本周四"
  text: |
    本周四晚 19:00 读书会在 2A-203 会议室，这期读《机器人学导论》第三章，欢迎来玩～
    零食放在 1C-108 厨房，自取。
  relevant: false
- id: t15-d17
  map: demo
  category: crowd
  language: en
  send_time: 2026-06-30 10:00
  subject: "PhD defense - Wed 14:00, meeting room 2B-203"
  text: |
    Aisha Bello will defend her PhD thesis on Wednesday 1 July, 14:00-17:00, in the
    meeting room 2B-203. The room is closed to any other use during the defense.
    Many guests are expected, so the B-sector corridor on the 2nd floor will be
    crowded, especially during the break.
  relevant: true
  hard: [SBb-F2-03]
  soft: [SBb-F2-COR]
  window: [2026-07-01 14:00, 2026-07-01 17:00]
- id: t15-d18
  map: demo
  category: network
  language: en
  send_time: 2026-07-01 18:00
  subject: "Wi-Fi interference test - C sector 2F (Thu afternoon)"
  text: |
    Heads-up from the networking lab (2C-202): on Thursday 2 July, 13:00-18:00, we
    run a radio interference experiment. Wi-Fi in the whole C sector on the 2nd floor
    will be unreliable. The ground floor and the A/B sectors are not affected.
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-07-02 13:00, 2026-07-02 18:00]
- id: t15-d19
  map: demo
  category: vertical
  language: de
  send_time: 2026-06-29 12:00
  subject: "Treppenhaus A gesperrt (Malerarbeiten)"
  text: |
    Das Treppenhaus im A-Sektor (beide Etagen) wird von heute 18:00 Uhr bis morgen,
    Dienstag, 8:00 Uhr gestrichen und ist gesperrt. Bitte das Treppenhaus im
    C-Sektor oder die Aufzüge benutzen.
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  soft: []
  window: [2026-06-29 18:00, 2026-06-30 08:00]
- id: t15-d20
  map: demo
  category: cleaning
  language: en
  send_time: 2026-07-02 12:00
  subject: "Carpet cleaning - Lena Hoffmann's offices (Sat)"
  text: |
    On Saturday 4 July, 09:00-13:00, the carpets in both of Lena Hoffmann's offices
    (1A-101 and 2B-206) will be shampooed. The rooms stay closed while the carpets
    are wet. The other offices will be done next month.
  relevant: true
  hard: [SBa-F1-01, SBb-F2-06]
  soft: []
  window: [2026-07-04 09:00, 2026-07-04 13:00]
- id: t15-d21
  map: demo
  category: negative
  language: de
  send_time: 2026-07-01 08:00
  subject: "Hinweis zu den Bauarbeiten nebenan"
  text: |
    Wegen der Baustelle am Nachbargebäude gab es Nachfragen: Unser Gebäude ist nicht
    betroffen. Alle Räume im C-Sektor, inkl. Küche 1C-108 und Robotiklabor 1C-102,
    bleiben ganz normal geöffnet. Es ist lediglich etwas Baulärm zu erwarten.
  relevant: false
- id: t15-d22
  map: demo
  category: closure
  language: mixed
  send_time: 2026-06-30 17:00
  subject: "FW: 储藏室 2C-208 inventory — closed Wed/Thu"
  text: |
    ---- 转发 Forwarded ----
    Storage room 2C-208 will be closed from Wednesday 1 July 08:00 to Thursday
    2 July 18:00 for the annual 固定资产盘点 (asset inventory).
    需要取东西的请今天之前取走。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-07-01 08:00, 2026-07-02 18:00]
- id: t15-d23
  map: demo
  category: end
  language: en
  send_time: 2026-07-01 12:00
  subject: "Renovation update: 2A-204 done"
  text: |
    Quick update: Clara Dubois's office 2A-204 is finished and reopened; Clara has
    moved back in. Omar Haddad's office 2A-202 is still being renovated until Friday
    18:00 as planned.
  relevant: true
  hard: [SBa-F2-02]
  soft: []
  window: [2026-06-29 08:00, 2026-07-03 18:00]
  before: [t15-d09]
  lifted: [SBa-F2-04]
- id: t15-d24
  map: demo
  category: irrelevant
  language: mixed
  send_time: 2026-07-02 09:30
  subject: "Lost: blue bottle 蓝色水杯"
  text: |
    有人看到我的蓝色水杯吗？Probably left it in classroom 1A-108 or the robotics lab
    1C-102 yesterday. 找到请放到 Noah Fischer 办公室 1C-107, thx!
  relevant: false
- id: t15-d25
  map: demo
  category: security
  language: zh
  send_time: 2026-06-29 14:00
  subject: "周五消防疏散演练"
  text: |
    本周五（7月3日）15:00-15:30 全楼举行消防疏散演练。演练期间所有电梯停用，请走楼梯疏散；
    楼梯间和一楼大厅人员密集，请注意安全。
  relevant: true
  hard: [elevators]
  soft: [stairs, SB-F1-LOBBY]
  window: [2026-07-03 15:00, 2026-07-03 15:30]
- id: t15-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-06-29 17:00
  subject: "报告厅（363人）周二封闭调试"
  text: |
    各位：
    E1a-F1-01 报告厅（363人）明天（6月30日 周二）8:00-18:00 进行舞台灯光与音响调试，
    全天封闭，请勿进入。原定在报告厅的讲座改到 E2 微型教室 E2-F1-13 举行。
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-06-30 08:00, 2026-06-30 18:00]
- id: t15-c02
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-06-30 18:00
  subject: "Workshop 明天：registration in the 大厅"
  text: |
    Reminder for tomorrow (Wed 1 July), 08:00-17:30:
    - 注册签到 registration desk in the main hall (大厅, near the accessible lift) — long
      queues expected all day, 请尽量绕行.
    - Workshop sessions in the lecture hall 报告厅（363人）E1a-F1-01. Participants only,
      no entry for others during the sessions.
    茶歇 coffee is served in the room itself.
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-07-01 08:00, 2026-07-01 17:30]
- id: t15-c03
  map: cad
  category: renovation
  language: de
  send_time: 2026-06-29 08:00
  subject: "Umbau Mikroklassenzimmer E2-F1-08 bis E2-F1-10"
  text: |
    Liebe Lehrende,
    die Mikroklassenzimmer E2-F1-08, E2-F1-09 und E2-F1-10 werden ab Dienstag,
    30. Juni, 8:00 Uhr bis Sonntag, 5. Juli, 18:00 Uhr umgebaut (neue Medientechnik).
    Die Räume sind in dieser Zeit gesperrt. E2-F1-11 und E2-F1-12 stehen als
    Ausweichräume zur Verfügung.
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2026-06-30 08:00, 2026-07-05 18:00]
- id: t15-c04
  map: cad
  category: maintenance
  language: en
  send_time: 2026-07-01 16:00
  subject: "AC plant room E1d-F1-02 maintenance (Thu)"
  text: |
    The HVAC contractor will service the air-conditioning plant room E1d-F1-02 on
    Thursday 2 July, 09:00-16:00. The room will be locked and the contractor's
    equipment staged inside. The neighbouring meeting room (会议室) and the dry test
    labs are not affected; the air conditioning in the D wing may just be weaker
    during the day.
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-07-02 09:00, 2026-07-02 16:00]
- id: t15-c05
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-06-30 09:00
  subject: "开水间清洗消毒"
  text: |
    今天下午 14:00-15:00 对一楼两个开水间进行清洗消毒，期间暂停使用，请勿入内，
    打水请错开时间。
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-06-30 14:00, 2026-06-30 15:00]
- id: t15-c06
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-06-29 11:00
  subject: "Reading group - Theory & Computation room E1b-F1-07"
  text: |
    Our weekly reading group meets on Thursday 2 July at 16:00 in E1b-F1-07
    (理论与计算研究室). This week: "Probabilistic Robotics", chapter 4.
    Snacks will be in E1b-F1-08. Everyone welcome!
  relevant: false
- id: t15-c07
  map: cad
  category: network
  language: mixed
  send_time: 2026-07-02 14:00
  subject: "网络升级 Wi-Fi upgrade — 干实验室 E1d-F1-03 ~ 06"
  text: |
    明天 Fri 3 July 18:00-23:00，IT 将升级测试实验研究室（干）E1d-F1-03、04、05、06 的无线网络。
    During the upgrade Wi-Fi in these four labs will be down.
    湿实验室 E1d-F1-13/14 不受影响。
  relevant: true
  hard: []
  soft: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  window: [2026-07-03 18:00, 2026-07-03 23:00]
- id: t15-c08
  map: cad
  category: security
  language: zh
  send_time: 2026-06-30 10:20
  subject: "【紧急】湿实验室暂停进入"
  text: |
    安全办通知：测试实验研究室（湿）E1d-F1-13、E1d-F1-14 发现化学试剂泄漏风险，
    即刻起暂停进入，直至另行通知。
    隔壁办公室 E1d-F1-10、E1d-F1-11 可正常办公，但请关好门窗。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13", "测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-06-30 10:20, open]
- id: t15-c09
  map: cad
  category: end
  language: en
  send_time: 2026-07-01 09:00
  subject: "Wet labs: E1d-F1-13 reopened, E1d-F1-14 still closed"
  text: |
    Update from the safety office: the wet lab E1d-F1-13 has been checked and is
    reopened. The wet lab E1d-F1-14 stays closed until Thursday 2 July 12:00 while
    its fume hood is replaced.
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-14"]
  soft: []
  window: [2026-06-30 10:20, 2026-07-02 12:00]
  before: [t15-c08]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
- id: t15-c10
  map: cad
  category: foreign
  language: de
  send_time: 2026-07-01 10:00
  subject: "Weitergeleitet: Sperrung im SLST-Gebäude"
  text: |
    Zur Information: Im Gebäude der School of Life Science and Technology (SLST) ist
    der Hörsaal im Erdgeschoss vom 1. bis 3. Juli gesperrt, ebenso der Lastenaufzug.
    Das SIST-Gebäude ist davon nicht betroffen; unser Hörsaal E1a-F1-01 bleibt offen.
  relevant: false
- id: t15-c11
  map: cad
  category: weather
  language: mixed
  send_time: 2026-07-02 15:00
  subject: "台风 warning — 阳台 closed"
  text: |
    台风 approaching. From today 16:00 until tomorrow (Fri) 10:00 the 阳台 (balcony
    next to E1b-F1-07) is closed and locked. 请关好所有窗户, especially in the
    理论与计算研究室. Indoor areas open as normal.
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-07-02 16:00, 2026-07-03 10:00]
- id: t15-c12
  map: cad
  category: vertical
  language: zh
  send_time: 2026-06-29 10:00
  subject: "E2 门厅客梯维保"
  text: |
    7月1日（周三）9:00-17:00 E2 门厅两部客梯维保，停止运行。
    电梯厅内设围挡，门厅通道变窄，请慢行、靠边通过。
    大厅的货梯和无障碍电梯正常运行。
  relevant: true
  hard: []
  soft: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  window: [2026-07-01 09:00, 2026-07-01 17:00]
- id: t15-c13
  map: cad
  category: time
  language: en
  send_time: 2026-06-29 16:30
  subject: "Micro-classroom works start Wednesday instead"
  text: |
    Change of plan for the micro-classroom renovation (E2-F1-08 to E2-F1-10): the
    contractor will start on Wednesday 1 July at 08:00, not on Tuesday. The end
    (Sunday 5 July, 18:00) stays the same. The rooms can be used normally on Tuesday.
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2026-07-01 08:00, 2026-07-05 18:00]
  before: [t15-c03]
- id: t15-c14
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-07-01 12:30
  subject: "失物招领"
  text: |
    今天上午在男卫生间洗手台捡到一串钥匙（挂着一个小熊），已交到 E1d-F1-10 办公室，
    请失主前来认领。
  relevant: false
- id: t15-c15
  map: cad
  category: crowd
  language: de
  send_time: 2026-06-30 12:00
  subject: "Praktische Prüfungen in den Lehrlaboren (Freitag)"
  text: |
    Am Freitag, 3. Juli, finden von 8:00 bis 11:00 Uhr die praktischen Prüfungen in
    den Lehrlaboren E1c-F1-01, E1c-F1-05, E1c-F1-06 und E1c-F1-08 statt. Zutritt nur
    für Prüflinge. Die Räume E1c-F1-03, E1c-F1-04 und E1c-F1-07 sind nicht betroffen.
  relevant: true
  hard: ["E1c-F1-01 教学实验室", "E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室", "E1c-F1-08 教学实验室"]
  soft: []
  window: [2026-07-03 08:00, 2026-07-03 11:00]
- id: t15-c16
  map: cad
  category: negative
  language: en
  send_time: 2026-07-03 10:00
  subject: "Water shutdown Saturday - not our building"
  text: |
    Some of you asked about the water shutdown on Saturday: it only concerns the
    dormitory area. The boiling-water rooms (开水间), the washrooms and the shower
    in the SIST building work normally.
  relevant: false
- id: t15-c17
  map: cad
  category: service
  language: zh
  send_time: 2026-07-02 08:30
  subject: "保洁车临时停放"
  text: |
    今天（周四）14:00-16:00 保洁公司在 通道 M1528 临时停放清洁车和物料，通道变窄，
    请注意避让，推车请走大厅。
  relevant: true
  hard: []
  soft: ["通道 M1528"]
  window: [2026-07-02 14:00, 2026-07-02 16:00]
- id: t15-c18
  map: cad
  category: maintenance
  language: mixed
  send_time: 2026-06-30 15:30
  subject: "Office lights repair 办公室 E1d-F1-08 / 09"
  text: |
    明天 Wed 1 July 9:00-11:00 electricians will repair the ceiling lights in
    办公室 E1d-F1-08 和 E1d-F1-09。期间办公室 closed (ladders!).
    E1d-F1-12 办公室 next door is fine.
  relevant: true
  hard: ["办公室 E1d-F1-08", "办公室 E1d-F1-09"]
  soft: []
  window: [2026-07-01 09:00, 2026-07-01 11:00]
- id: t15-c19
  map: cad
  category: closure
  language: en
  send_time: 2026-07-01 11:00
  subject: "D-wing meeting room (会议室) closed Friday afternoon"
  text: |
    The meeting room (会议室) in the D wing, next to the AC plant room, is closed on
    Friday 3 July from 13:00 to 18:00 for a board meeting. Please do not enter or
    deliver anything there during that time.
  relevant: true
  hard: ["会议室"]
  soft: []
  window: [2026-07-03 13:00, 2026-07-03 18:00]
- id: t15-c20
  map: cad
  category: irrelevant
  language: de
  send_time: 2026-07-03 08:00
  subject: "SIST-Newsletter Juli"
  text: |
    Liebe Alle,
    - Am Montag, 6. Juli, hält Prof. Wang einen Vortrag im Hörsaal E1a-F1-01 (报告厅).
    - Die Mikroklassenzimmer in E2 werden ab September auch für Tutorien genutzt.
    - Kaffee gibt es ab sofort auch im 开水间 neben dem Haupteingang.
    - Fundsachen bitte im Büro E1d-F1-11 abgeben.
  relevant: false
- id: t15-c21
  map: cad
  category: end
  language: mixed
  send_time: 2026-06-30 15:00
  subject: "报告厅 reopened early"
  text: |
    灯光调试 finished early — 报告厅 E1a-F1-01 从 15:00 起重新开放 (reopened).
    今天的讲座 stays in E2-F1-13 anyway.
  relevant: true
  hard: []
  soft: []
  before: [t15-c01]
  lifted: ["E1a-F1-01 报告厅（363人）"]
- id: t15-c22
  map: cad
  category: network
  language: en
  send_time: 2026-06-29 13:00
  subject: "Network cabinet replacement in E1b-F1-11 / E1b-F1-12"
  text: |
    On Tuesday 30 June, 10:00-12:00, IT replaces the network cabinets located in
    rooms E1b-F1-11 and E1b-F1-12. Expect Wi-Fi outages in both rooms. The theory &
    computation rooms E1b-F1-07 and E1b-F1-08 are on a different switch and are not
    affected.
  relevant: true
  hard: []
  soft: ["E1b-F1-11", "E1b-F1-12"]
  window: [2026-06-30 10:00, 2026-06-30 12:00]
- id: t15-c23
  map: cad
  category: cleaning
  language: mixed
  send_time: 2026-07-03 18:00
  subject: "大厅 floor polishing Sunday morning"
  text: |
    周日 5 July 06:00-09:00 大厅 (main hall, between the accessible lift and the
    E1d-F1-01 entrance) floor polishing — 禁止通行.
    请绕行 通道 M1528 或从 E2 门厅进出。
  relevant: true
  hard: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  soft: []
  window: [2026-07-05 06:00, 2026-07-05 09:00]
- id: t15-c24
  map: cad
  category: foreign
  language: zh
  send_time: 2026-06-30 16:00
  subject: "【转】岳阳路校区 1号楼 电梯停运"
  text: |
    转自岳阳路校区后勤：7月1日-7月3日 岳阳路校区1号楼货梯、客梯检修停运，
    报告厅暂停使用。张江校区不受影响。
  relevant: false
- id: t15-c25
  map: cad
  category: negative
  language: mixed
  send_time: 2026-07-02 17:00
  subject: "Cancelled: 会议室 closure Friday"
  text: |
    The board meeting on Friday has moved online — 会议室周五下午不再封闭，可以正常使用。
  relevant: true
  hard: []
  soft: []
  before: [t15-c19]
  lifted: ["会议室"]
