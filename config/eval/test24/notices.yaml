# Blind test24 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t24-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-12-07 08:40
  subject: "1D-101 closed tomorrow (furniture replacement)"
  text: |
    Dear colleagues,

    the D-sector meeting room 1D-101 on the ground floor will be closed
    tomorrow, Tuesday 8 December, from 08:00 to 18:00 while the old tables
    and chairs are replaced. Please move your meetings to 1D-201 upstairs,
    which can be booked as usual.

    Thanks,
    SIST Facility Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-12-08 08:00, 2026-12-08 18:00]
- id: t24-p02
  map: paper
  category: renovation
  language: zh
  send_time: 2026-12-07 10:12
  subject: "【施工通知】B区一楼1B-104、1B-106装修"
  text: |
    各位老师、同学：

    因内部装修，B区一楼 1B-104、1B-106 两间房间将于
    12月9日（周三）08:00 至 12月11日（周五）18:00 封闭施工，
    施工期间请勿进入。谢富晶老师（1B-106）在此期间临时在家办公。

    B区主走廊保持正常通行，施工材料堆放在楼外，不占用走廊。
    给大家带来不便，敬请谅解。

    信息学院 综合办公室
  relevant: true
  hard: [E1b-F1-03, E1b-F1-04]
  soft: []
  window: [2026-12-09 08:00, 2026-12-11 18:00]
- id: t24-p03
  map: paper
  category: vertical
  language: de
  send_time: 2026-12-07 09:30
  subject: "Wartung Aufzug E1-P2 am Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,

    der Aufzug E1-P2 im B-Bereich wird am Mittwoch, den 9.12., von
    09:00 bis 12:00 Uhr gewartet und steht in dieser Zeit nicht zur
    Verfügung. Bitte benutzen Sie den Aufzug E1-P1 an der Lobby.

    Mit freundlichen Grüßen
    Gebäudemanagement SIST
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-12-09 09:00, 2026-12-09 12:00]
- id: t24-p04
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-12-08 17:00
  subject: "【保洁 Cleaning】D区一楼走廊打蜡 floor waxing"
  text: |
    Hi all，明天（周三 12/9）晚上 19:00-22:00 保洁公司会给
    D区一楼主走廊 (E1d-F1-COR-01) 做 floor waxing，地面会很滑，
    please detour if possible～ 二楼D区这次不做。
    有问题找物业小王 ext. 6021
  relevant: true
  hard: []
  soft: [E1d-F1-COR-01]
  window: [2026-12-09 19:00, 2026-12-09 22:00]
- id: t24-p05
  map: paper
  category: crowd
  language: en
  send_time: 2026-12-08 09:00
  subject: "Final exam CS110 - rooms 1B-101 and 1B-103, Thursday"
  text: |
    Dear students,

    the CS110 final exam takes place on Thursday, 10 Dec, 14:00-16:00 in
    classrooms 1B-101 and 1B-103. Check-in starts at 13:30 in the B-sector
    main corridor on the ground floor, so expect a queue there.

    Nobody except students and invigilators may enter the two exam rooms
    from 13:30 until the end of the exam. Deliveries to these rooms are not
    possible during that time.

    Teaching Affairs Office
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09]
  soft: [E1b-F1-COR-01]
  window: [2026-12-10 13:30, 2026-12-10 16:00]
- id: t24-p06
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-12-07 11:00
  subject: "本周食堂菜单 & 圣诞贺卡领取"
  text: |
    【本周食堂特色菜】
    周一 红烧狮子头 / 周二 番茄牛腩 / 周三 腌笃鲜 / 周四 糖醋小排 / 周五 咖喱鸡

    另：学院定制圣诞贺卡已到，可于本周工作时间到一楼大厅前台领取，每人两张，先到先得。
  relevant: false
- id: t24-p07
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-08 14:20
  subject: "Seminar: Lifelong SLAM in changing buildings (Thu 15:00, 1D-201)"
  text: |
    MARS Lab seminar series

    Speaker: Dr. Hanna Vogt (TU Munich)
    Title: Lifelong SLAM in changing buildings
    Time: Thursday, 10 December, 15:00
    Room: meeting room 1D-201 (E1 D sector, 2nd floor)

    Coffee and cookies will be served. All welcome!
  relevant: false
- id: t24-p08
  map: paper
  category: foreign
  language: de
  send_time: 2026-12-09 08:15
  subject: "Baustelle im SPST-Gebäude"
  text: |
    Hallo zusammen,

    zur Info: Im Gebäude der School of Physical Science (SPST) ist ab heute
    der Raum 1B-104 sowie der Flur im Erdgeschoss, B-Bereich, wegen
    Bauarbeiten bis Freitag gesperrt. Wer dort Termine hat, bitte
    umplanen. Das SIST-Gebäude ist davon nicht betroffen.

    Gruß, Jonas
  relevant: false
- id: t24-p09
  map: paper
  category: network
  language: en
  send_time: 2026-12-09 16:30
  subject: "Wi-Fi access point replacement - C sector ground floor, Friday"
  text: |
    Hello,

    IT will replace the Wi-Fi access points in the C-sector main corridor
    (ground floor) and in the robotics training lab 1A-106 on Friday,
    11 December, 10:00-15:00. Expect connection drop-outs in both areas
    during the works; wired ports are not affected.

    IT Services
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01, E1c-F1-08]
  window: [2026-12-11 10:00, 2026-12-11 15:00]
- id: t24-p10
  map: paper
  category: security
  language: zh
  send_time: 2026-12-08 18:30
  subject: "Mars Lab（1D-105）门禁系统更换"
  text: |
    通知：

    保卫处将于12月10日（周四）全天为一楼 1D-105 Mars Lab 更换门禁系统，
    期间实验室门保持锁闭，任何人员不得进入，快递请改送至 D区一楼前台代收。
    二楼的 1D-205 不受影响，正常使用。

    保卫处
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-12-10 00:00, 2026-12-10 23:59]
- id: t24-p11
  map: paper
  category: time
  language: zh
  send_time: 2026-12-07 16:05
  subject: "更正：1D-101 家具更换时间调整"
  text: |
    各位：

    今早通知的 1D-101 会议室家具更换改期，不在明天（周二）进行，
    改为 12月9日（周三）13:00-18:00，届时会议室关闭。
    周二 1D-101 照常开放，已有的预约不受影响。

    设施办公室
  relevant: true
  before: [t24-p01]
  hard: [E1d-F1-07]
  soft: []
  window: [2026-12-09 13:00, 2026-12-09 18:00]
- id: t24-p12
  map: paper
  category: end
  language: mixed
  send_time: 2026-12-10 11:30
  subject: "Update: 1B-104 装修完成 reopened，1B-106 继续施工"
  text: |
    Update：1B-104 的装修已经提前完成，from now on 正常开放使用。
    1B-106 还在施工，仍然关闭 until Friday (12/11) 18:00，请继续不要进入。
    Thanks for your patience!
  relevant: true
  before: [t24-p02]
  lifted: [E1b-F1-03]
  hard: [E1b-F1-04]
  soft: []
  window: [2026-12-10 11:30, 2026-12-11 18:00]
- id: t24-p13
  map: paper
  category: negative
  language: zh
  send_time: 2026-12-09 19:10
  subject: "辟谣：一楼大厅周五不停电"
  text: |
    群里有同学转发“周五E1一楼大厅停电封闭”的消息，经与物业核实，该消息不实。
    本周五一楼大厅及各出入口正常开放，请大家不要再转发。
  relevant: false
- id: t24-p14
  map: paper
  category: vertical
  language: en
  send_time: 2026-12-07 12:10
  subject: "Staircase E1-ST-05 closed (handrail repair)"
  text: |
    Staircase E1-ST-05 in the B sector (next to room 1B-104) is closed
    from today 13:00 until tomorrow, Tuesday, 12:00 for handrail repair.
    Please use staircase E1-ST-06 at the other end of the B-sector corridor.
  relevant: true
  hard: [E1-ST-05]
  soft: []
  window: [2026-12-07 13:00, 2026-12-08 12:00]
- id: t24-p15
  map: paper
  category: weather
  language: mixed
  send_time: 2026-12-08 15:40
  subject: "暴雨黄色预警 Heavy rain warning"
  text: |
    【暴雨黄色预警 / Heavy rain warning】
    今晚 18:00 至明天（周三）10:00 有强降雨。
    - B区一楼、二楼阳台（E1b-F1-BAL / E1b-F2-BAL）关闭，请勿进入；
    - outdoor areas 可能积水，robots and scooters please avoid going outside if possible.
    请大家注意安全，关好窗户。
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  soft: [outdoor]
  window: [2026-12-08 18:00, 2026-12-09 10:00]
- id: t24-p16
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-12-09 12:00
  subject: "Fundsache: schwarzer Regenschirm"
  text: |
    Hallo,
    nach dem Meeting gestern wurde im VIP-Konferenzraum 1B-109 ein
    schwarzer Regenschirm liegen gelassen. Er kann bei Jiajie Zhang im
    Büro 1B-110 abgeholt werden.
    Viele Grüße
  relevant: false
- id: t24-p17
  map: paper
  category: foreign
  language: en
  send_time: 2026-12-09 09:05
  subject: "Library: elevator 2 out of service Wed-Fri"
  text: |
    Dear library users,

    elevator 2 in the university library building will be out of service
    from Wednesday 9 Dec to Friday 11 Dec because of a control board
    replacement. Please use elevator 1 or the main staircase in the library.

    University Library
  relevant: false
- id: t24-p18
  map: paper
  category: service
  language: zh
  send_time: 2026-12-09 17:45
  subject: "新设备进场：1A-106 机器人实训室"
  text: |
    各位老师同学：

    明天（周四）上午 9:00-11:00 新的机械臂设备将送达 1A-106 机器人实训室，
    安装期间实训室暂停使用，请勿进入。
    C区一楼主走廊届时会有搬运推车通过，请尽量避让。

    实验室管理中心
  relevant: true
  hard: [E1c-F1-08]
  soft: [E1c-F1-COR-01]
  window: [2026-12-10 09:00, 2026-12-10 11:00]
- id: t24-p19
  map: paper
  category: crowd
  language: en
  send_time: 2026-12-07 18:00
  subject: "SIST Weekly - 7 December"
  text: |
    SIST WEEKLY  |  Week of 7 December

    1. Christmas tree lighting
       Join us on Friday, 11 Dec, 17:30-19:00 in the E1 ground-floor lobby.
       About 200 guests are expected, so the lobby will be very crowded
       during the event.

    2. Canteen winter hours
       From this week the canteen opens at 07:00 for breakfast.

    3. Talk in 1B-209
       Monday 14 Dec, 10:00: invited talk on embodied AI in the VIP
       conference room 1B-209. Registration online.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-12-11 17:30, 2026-12-11 19:00]
- id: t24-p20
  map: paper
  category: closure
  language: zh
  send_time: 2026-12-10 09:40
  subject: "转发：关于1B-209贵宾会议室周末暂停开放的通知"
  text: |
    ---------- 转发的邮件 ----------
    发件人：学院办公室
    主题：关于1B-209贵宾会议室周末暂停开放的通知

    各位老师：
    因音视频系统调试，二楼 1B-209 贵宾会议室将于 12月12日（周六）
    至 12月13日（周日）全天封闭，暂停一切预约。
    周末如需开会，请使用 1B-109（一楼贵宾会议室）。

    学院办公室
  relevant: true
  hard: [E1b-F2-12]
  soft: []
  window: [2026-12-12 00:00, 2026-12-13 23:59]
- id: t24-p21
  map: paper
  category: end
  language: en
  send_time: 2026-12-08 10:20
  subject: "Re: Staircase E1-ST-05 closed (handrail repair)"
  text: |
    Good news: the handrail repair finished early and staircase E1-ST-05 is
    open again since 10:00 this morning.

    > Staircase E1-ST-05 in the B sector (next to room 1B-104) is closed
    > from today 13:00 until tomorrow, Tuesday, 12:00 for handrail repair.
  relevant: true
  before: [t24-p14]
  lifted: [E1-ST-05]
- id: t24-p22
  map: paper
  category: cleaning
  language: de
  send_time: 2026-12-10 15:00
  subject: "Teppichreinigung Besprechungsraum 1D-201"
  text: |
    Liebe alle,

    am Samstag, 12.12., wird der Teppich im Besprechungsraum 1D-201
    (D-Bereich, Obergeschoss) von 08:00 bis 14:00 Uhr grundgereinigt.
    Der Raum ist in dieser Zeit nass und darf nicht betreten werden.

    Danke und schönes Wochenende!
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-12-12 08:00, 2026-12-12 14:00]
- id: t24-p23
  map: paper
  category: network
  language: mixed
  send_time: 2026-12-07 09:10
  subject: "D区二楼 network re-cabling 今天下午"
  text: |
    @所有人 今天下午 14:00-17:00 IT 要给 D区二楼 1D-203.A 到 1D-203.E 这几间
    office 重新布线 (network re-cabling)，Wi-Fi 和有线都会断。
    走廊不受影响。有急事请提前下载好文件。
  relevant: true
  hard: []
  soft: [E1d-F2-08, E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  window: [2026-12-07 14:00, 2026-12-07 17:00]
- id: t24-p24
  map: paper
  category: negative
  language: en
  send_time: 2026-12-10 08:00
  subject: "Hot water outage tomorrow - E1 showers not affected"
  text: |
    Hi all,

    the hot water outage tomorrow (Friday) only concerns the student
    dormitories. The shower rooms in E1 (B sector, ground floor and 2nd
    floor) work normally and stay open.

    Facility Office
  relevant: false
- id: t24-p25
  map: paper
  category: closure
  language: zh
  send_time: 2026-12-08 11:00
  subject: "1A-108 周四上午暂停使用"
  text: |
    通知：C区一楼 1A-108 因设备调试，12月10日（周四）08:00-12:00 暂停使用，
    请勿进入。其余时间正常。
  relevant: true
  hard: [E1c-F1-09]
  soft: []
  window: [2026-12-10 08:00, 2026-12-10 12:00]
- id: t24-p26
  map: paper
  category: negative
  language: mixed
  send_time: 2026-12-09 14:00
  subject: "【取消 Cancelled】1A-108 周四封闭取消"
  text: |
    Hi all，设备调试改到寒假进行，所以 1A-108 周四上午的封闭 is cancelled，
    room is available as usual，已有的课程和预约照常。Sorry for the confusion!
  relevant: true
  before: [t24-p25]
  lifted: [E1c-F1-09]
- id: t24-p27
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-11 10:30
  subject: "Lost: blue water bottle"
  text: |
    hi, did anyone find a blue thermos bottle (with a MARS sticker)? I think
    I left it in classroom 1B-205 after the lecture yesterday. Please ping me
    or drop it at 1D-203.A. thx!
  relevant: false
- id: t24-p28
  map: paper
  category: crowd
  language: zh
  send_time: 2026-12-08 10:00
  subject: "企业招聘会 · 二楼大厅"
  text: |
    同学们好！

    2026冬季企业招聘会将于12月9日（周三）13:00-17:00 在 E1 二楼大厅举行，
    共有30余家企业参展，预计人流较多，二楼大厅会比较拥挤，请合理安排路线。
    签到台设在 1B-201 教室门口，简历可现场投递。

    就业指导中心
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-12-09 13:00, 2026-12-09 17:00]
- id: t24-p29
  map: paper
  category: security
  language: de
  send_time: 2026-12-09 10:00
  subject: "Evakuierungsübung am Donnerstag, 10.12."
  text: |
    Sehr geehrte Damen und Herren,

    am Donnerstag, 10.12., findet von 10:00 bis 10:30 Uhr eine
    Evakuierungsübung im Gebäude E1 statt. Die Treppenhäuser E1-ST-02 und
    E1-ST-03 werden für die Evakuierung genutzt und müssen in dieser Zeit
    vollständig freigehalten werden. Alle Aufzüge werden während der Übung
    stillgelegt.

    Sammelplatz ist der Sportplatz gegenüber dem Gebäude.

    Ihre Sicherheitsabteilung
  relevant: true
  hard: [E1-ST-02, E1-ST-03, elevators]
  soft: []
  window: [2026-12-10 10:00, 2026-12-10 10:30]
- id: t24-p30
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-12-11 16:00
  subject: "IT newsletter: VPN certificate renewal"
  text: |
    IT NEWS - December

    * VPN certificates expire on 31 Dec. Renew yours on the IT portal; no
      on-site work is needed.
    * The IT helpdesk in 1A-103 keeps its usual hours (Mon-Fri 09:00-17:00).
    * Reminder: printers on the 2nd floor now need your campus card.
  relevant: false
- id: t24-d01
  map: demo
  category: closure
  language: en
  send_time: 2026-12-07 07:50
  subject: "Kitchen 1C-108 closed this week (pest control)"
  text: |
    Dear all,

    the kitchen 1C-108 in the C sector (ground floor) is closed from today,
    Monday 7 Dec, 08:00 until Friday 11 Dec, 18:00 for pest control.
    Please do not enter. Hot water and coffee are available from the
    machine in the main hall.

    Building Services
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-12-07 08:00, 2026-12-11 18:00]
- id: t24-d02
  map: demo
  category: renovation
  language: de
  send_time: 2026-12-07 09:00
  subject: "Renovierung der Büros 2A-206 und 2A-207"
  text: |
    Liebe Kolleginnen und Kollegen,

    die Büros 2A-206 (Yuki Tanaka) und 2A-207 (Ivan Petrov) im
    A-Bereich, 2. Etage, werden vom 8.12. (Dienstag) 8:00 Uhr bis zum
    10.12. (Donnerstag) 18:00 Uhr renoviert (Boden und Anstrich). Die
    Räume sind in dieser Zeit nicht zugänglich.

    Frau Tanaka und Herr Petrov sitzen währenddessen im Besprechungsraum
    2A-203. Post bitte dorthin.

    Viele Grüße
    Facility Management
  relevant: true
  hard: [SBa-F2-06, SBa-F2-07]
  soft: []
  window: [2026-12-08 08:00, 2026-12-10 18:00]
- id: t24-d03
  map: demo
  category: network
  language: zh
  send_time: 2026-12-07 14:00
  subject: "【网络维护】1B-190 机房核心交换机升级"
  text: |
    各位老师：

    网络中心将于 12月8日（周二）20:00-23:00 对一楼 1B-190 服务器机房的核心交换机进行升级。
    1. 维护期间机房内施工，非工作人员禁止入内；
    2. 一楼B区（含大厅、电梯厅）Wi-Fi 将中断，其他区域不受影响。

    网络中心
  relevant: true
  hard: [SBb-F1-UT]
  soft: [SBb-F1]
  window: [2026-12-08 20:00, 2026-12-08 23:00]
- id: t24-d04
  map: demo
  category: vertical
  language: mixed
  send_time: 2026-12-07 16:30
  subject: "Elevator SB-E1 年检 annual inspection"
  text: |
    各位好，周三 12/9 09:00-12:00 电梯 SB-E1 做 annual inspection，
    一楼和二楼都停用 (out of service on both floors)。
    SB-E2 正常运行，please use SB-E2 instead. 谢谢配合！
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-12-09 09:00, 2026-12-09 12:00]
- id: t24-d05
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-12-07 10:00
  subject: "Office hours - Dr. Mei Chen"
  text: |
    Hi everyone, my office hours this week are on Tuesday 14:00-15:30 in my
    office 2C-207 (not in 1B-102). Feel free to drop by with questions about
    the project reports. - Mei
  relevant: false
- id: t24-d06
  map: demo
  category: crowd
  language: en
  send_time: 2026-12-08 11:00
  subject: "Open Lab Day - Robotics Lab 1C-102, Friday afternoon"
  text: |
    Hello all,

    the robotics lab (1C-102) opens its doors to visitors on Friday,
    11 December, 14:00-17:00. School groups will tour the lab in waves, and
    the C-sector corridor on the ground floor will be busy with visitors
    waiting to enter. Registration is online only.

    See you there!
  relevant: true
  hard: []
  soft: [SBc-F1-02, SBc-F1-COR]
  window: [2026-12-11 14:00, 2026-12-11 17:00]
- id: t24-d07
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-12-09 09:00
  subject: "二楼A区卫生间深度清洁"
  text: |
    保洁通知：明天（周四）10:00-12:00 对二楼A区卫生间 2A-205 进行深度清洁，
    期间暂停使用，请前往二楼B区卫生间 2B-205。谢谢！
  relevant: true
  hard: [SBa-F2-05]
  soft: []
  window: [2026-12-10 10:00, 2026-12-10 12:00]
- id: t24-d08
  map: demo
  category: foreign
  language: de
  send_time: 2026-12-08 08:30
  subject: "Bibliothek: Aufzug außer Betrieb"
  text: |
    Hallo zusammen,

    der Aufzug in der Hauptbibliothek (Nachbargebäude) ist bis einschließlich
    Freitag außer Betrieb. Rückgaben bitte am Eingang im Erdgeschoss der
    Bibliothek abgeben.

    Bibliotheksteam
  relevant: false
- id: t24-d09
  map: demo
  category: weather
  language: en
  send_time: 2026-12-09 20:00
  subject: "Gale warning tomorrow - campus grounds closed to robots"
  text: |
    WEATHER ALERT

    A gale warning is in force for tomorrow, Thursday 10 Dec, 06:00-20:00.
    During this time the campus grounds are closed to delivery robots,
    e-scooters and bicycles. Indoor routes are not affected.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-12-10 06:00, 2026-12-10 20:00]
- id: t24-d10
  map: demo
  category: service
  language: mixed
  send_time: 2026-12-08 08:00
  subject: "今天 workshop catering，B区二楼走廊"
  text: |
    FYI 今天 (Tue) 11:30-13:30 给 2B-203 的 workshop 送 catering，
    餐车会停在 B区二楼走廊，走廊会比较挤，please avoid if possible。
    2B-203 里面正常开会，no restriction。
  relevant: true
  hard: []
  soft: [SBb-F2-COR]
  window: [2026-12-08 11:30, 2026-12-08 13:30]
- id: t24-d11
  map: demo
  category: security
  language: zh
  send_time: 2026-12-09 15:00
  subject: "保卫处通知：2C-208 储藏室暂时封闭"
  text: |
    今天下午发现二楼C区 2C-208 储藏室门锁被撬，保卫处已封存现场。
    即日起该储藏室禁止任何人进入，恢复时间另行通知。
    如有物品需要取用，请联系保卫处。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-12-09 15:00, open]
- id: t24-d12
  map: demo
  category: end
  language: en
  send_time: 2026-12-09 12:15
  subject: "Kitchen 1C-108 reopened"
  text: |
    Pest control finished ahead of schedule - the kitchen 1C-108 is open
    again from today noon. Please throw away any food left in the fridge
    before Monday. Thanks!
  relevant: true
  before: [t24-d01]
  lifted: [SBc-F1-08]
- id: t24-d13
  map: demo
  category: time
  language: de
  send_time: 2026-12-08 17:20
  subject: "Verschiebung: Aufzugsprüfung SB-E1"
  text: |
    Hallo zusammen,

    die Prüfung des Aufzugs SB-E1 findet nicht wie angekündigt am Mittwoch
    statt, sondern am Freitag, 11.12., von 13:00 bis 16:00 Uhr. Am Mittwoch
    fährt SB-E1 ganz normal. Am Freitag bitte SB-E2 benutzen.

    Gruß, Haustechnik
  relevant: true
  before: [t24-d04]
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-12-11 13:00, 2026-12-11 16:00]
- id: t24-d14
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-12-09 11:30
  subject: "失物招领"
  text: |
    有同学在一楼大厅捡到一张校园卡（姓名：陈**），以及一个灰色耳机盒，
    已交到大厅前台，请失主带证件领取。
  relevant: false
- id: t24-d15
  map: demo
  category: negative
  language: en
  send_time: 2026-12-10 09:00
  subject: "Fire alarm test in the Admin building - Science Building NOT affected"
  text: |
    Dear all,

    the fire alarm test this afternoon takes place in the Administration
    building only. The Science Building is not affected: all corridors,
    elevators and staircases operate normally, and no evacuation is planned.

    Safety Office
  relevant: false
- id: t24-d16
  map: demo
  category: maintenance
  language: mixed
  send_time: 2026-12-08 16:00
  subject: "A区二楼走廊 wall painting 周四"
  text: |
    【维修通知】周四 Dec 10 08:00-17:00 A区二楼走廊墙面 painting，
    走廊会变窄 and there will be paint smell，请尽量绕行 (avoid if possible)。
    办公室正常使用。
  relevant: true
  hard: []
  soft: [SBa-F2-COR]
  window: [2026-12-10 08:00, 2026-12-10 17:00]
- id: t24-d17
  map: demo
  category: negative
  language: de
  send_time: 2026-12-08 07:30
  subject: "Änderung: Renovierung 2A-207 entfällt"
  text: |
    Kurze Korrektur zu meiner Mail von gestern: Die Renovierung von Büro
    2A-207 (Ivan Petrov) entfällt, der Raum bleibt normal nutzbar.
    Nur 2A-206 (Yuki Tanaka) wird wie angekündigt von heute 8:00 Uhr bis
    Donnerstag 18:00 Uhr renoviert.

    Facility Management
  relevant: true
  before: [t24-d02]
  lifted: [SBa-F2-07]
  hard: [SBa-F2-06]
  soft: []
  window: [2026-12-08 08:00, 2026-12-10 18:00]
- id: t24-d18
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-12-10 13:00
  subject: "CV lab group meeting moved"
  text: |
    Hi team, this week's group meeting moves from Thursday to Wednesday
    next week, same time, still in 1C-106. Slides by Tuesday evening please.
  relevant: false
- id: t24-d19
  map: demo
  category: crowd
  language: zh
  send_time: 2026-12-07 15:00
  subject: "期末考试：1A-108 教室"
  text: |
    教务通知：
    12月9日（周三）14:00-16:00 在一楼 1A-108 教室举行期末考试，
    考试期间除考生和监考老师外禁止进入教室；
    A区一楼走廊请保持安静，非必要请绕行。
  relevant: true
  hard: [SBa-F1-08]
  soft: [SBa-F1-COR]
  window: [2026-12-09 14:00, 2026-12-09 16:00]
- id: t24-d20
  map: demo
  category: foreign
  language: mixed
  send_time: 2026-12-10 10:00
  subject: "FYI 徐汇校区 network maintenance"
  text: |
    转一下：徐汇校区 (Xuhui campus) 今晚 22:00-次日 02:00 network maintenance，
    那边 A 栋和 B 栋 Wi-Fi 会断。不影响我们这栋楼。
  relevant: false
- id: t24-d21
  map: demo
  category: vertical
  language: en
  send_time: 2026-12-07 17:00
  subject: "Staircase C closed Tuesday evening"
  text: |
    Staircase C (C sector, both floors) will be closed tomorrow, Tuesday
    8 Dec, from 18:00 to 21:00 for lighting repair. Staircase A and both
    elevators remain available.
  relevant: true
  hard: [SB-STC-F1, SB-STC-F2]
  soft: []
  window: [2026-12-08 18:00, 2026-12-08 21:00]
- id: t24-d22
  map: demo
  category: time
  language: zh
  send_time: 2026-12-09 18:00
  subject: "更正：2A-205 卫生间清洁时间"
  text: |
    更正：明天二楼A区卫生间 2A-205 的深度清洁改为下午 14:00-16:00，
    上午正常开放。给大家带来不便，抱歉。
  relevant: true
  before: [t24-d07]
  hard: [SBa-F2-05]
  soft: []
  window: [2026-12-10 14:00, 2026-12-10 16:00]
- id: t24-d23
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-12-10 16:00
  subject: "Einladung Weihnachtsfeier"
  text: |
    Liebe alle,

    unsere Weihnachtsfeier findet am Freitag, 18.12., ab 18 Uhr in der Mensa
    statt. Bitte meldet euch bis Mittwoch bei Lukas Brandt (Büro 2B-202) an
    und sagt Bescheid, ob ihr vegetarisch esst.

    Frohe Adventszeit!
  relevant: false
- id: t24-d24
  map: demo
  category: closure
  language: en
  send_time: 2026-12-08 12:00
  subject: "SB Facilities Weekly"
  text: |
    SB FACILITIES WEEKLY

    (1) Server room 2B-290: because of the annual security audit, access to
        2B-290 is closed to everyone except the auditors from Wednesday
        9 Dec, 08:00 to Sunday 13 Dec, 23:59.
    (2) Kitchen menu: the Friday soup is back (pumpkin).
    (3) Parking: the bicycle stands behind the building were repainted.
        The main hall and the lobby entrance are open as usual.
  relevant: true
  hard: [SBb-F2-UT]
  soft: []
  window: [2026-12-09 08:00, 2026-12-13 23:59]
- id: t24-d25
  map: demo
  category: end
  language: mixed
  send_time: 2026-12-11 10:00
  subject: "2C-208 storage 恢复使用"
  text: |
    保卫处通知：2C-208 储藏室的门锁已更换，现场调查 finished，
    from today 恢复正常使用 (access as usual)。谢谢大家配合。
  relevant: true
  before: [t24-d11]
  lifted: [SBc-F2-08]
- id: t24-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-12-07 17:30
  subject: "E1d-F1-13 湿实验室明日封闭"
  text: |
    各位老师、同学：

    明天（12月8日）09:00-17:00 将对 E1d-F1-13 测试实验研究室（湿）进行化学品清理，
    期间实验室封闭，禁止入内。隔壁 E1d-F1-14 湿实验室正常使用。

    实验室安全办公室
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-12-08 09:00, 2026-12-08 17:00]
- id: t24-c02
  map: cad
  category: maintenance
  language: en
  send_time: 2026-12-07 08:15
  subject: "AHU maintenance - plant room E1d-F1-02"
  text: |
    Dear building users,

    the air handling unit in plant room E1d-F1-02 will be serviced from
    Tuesday 8 Dec, 08:00 to Wednesday 9 Dec, 18:00. Only contractors may
    enter the plant room during this time. Ventilation in the D wing may be
    reduced, but all labs and offices remain usable.

    Facility Office
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-12-08 08:00, 2026-12-09 18:00]
- id: t24-c03
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-12-08 09:20
  subject: "开水间除垢通知"
  text: |
    物业通知：明天（周三）14:00-15:30 对一楼所有开水间的开水器进行除垢清洗，
    期间开水间暂停使用，请勿进入，请提前接好热水。
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-12-09 14:00, 2026-12-09 15:30]
- id: t24-c04
  map: cad
  category: crowd
  language: mixed
  send_time: 2026-12-08 10:30
  subject: "Distinguished Lecture @ 报告厅 周四下午"
  text: |
    【Distinguished Lecture】
    Speaker: Prof. Daniela Rus
    Time: 周四 12/10 14:00-16:00，13:30 开始入场
    Venue: E1a-F1-01 报告厅（363人）
    预计满座，入场前门口会排长队，please plan your route accordingly.
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）"]
  window: [2026-12-10 13:30, 2026-12-10 16:00]
- id: t24-c05
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-12-09 11:00
  subject: "Lunch seminar Friday - pizza provided"
  text: |
    Hi all,

    our lunch seminar this Friday (12:00) is in the meeting room (会议室) next
    to the D-wing offices. Topic: "Mapping buildings from CAD drawings".
    Pizza provided - please RSVP by Thursday noon.
  relevant: false
- id: t24-c06
  map: cad
  category: renovation
  language: zh
  send_time: 2026-12-07 08:05
  subject: "E2一楼微型教室翻新"
  text: |
    通知：

    E2 一楼 E2-F1-13、E2-F1-14 两间微型教室自 12月7日（周一）08:00 起
    至 12月11日（周五）18:00 进行翻新施工，期间停止使用，请勿进入。
    原定课程已调至其他教室，详见教务系统。

    教务处
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-12-07 08:00, 2026-12-11 18:00]
- id: t24-c07
  map: cad
  category: network
  language: de
  send_time: 2026-12-08 13:00
  subject: "WLAN-Umbau in den Lehrlaboren E1c-F1-01 und E1c-F1-05"
  text: |
    Hallo zusammen,

    am Mittwoch, 9.12., werden von 9 bis 12 Uhr in den Lehrlaboren
    E1c-F1-01 und E1c-F1-05 neue WLAN-Access-Points montiert. In dieser
    Zeit ist das WLAN in beiden Laboren instabil. Die Labore bleiben geöffnet.

    IT-Service
  relevant: true
  hard: []
  soft: ["E1c-F1-01 教学实验室", "E1c-F1-05 教学实验室"]
  window: [2026-12-09 09:00, 2026-12-09 12:00]
- id: t24-c08
  map: cad
  category: foreign
  language: zh
  send_time: 2026-12-09 07:45
  subject: "物质学院大楼报告厅停电"
  text: |
    转发物质学院通知：物质学院（SPST）大楼一楼报告厅今天全天停电检修，
    原定在该报告厅的讲座改为线上进行。
  relevant: false
- id: t24-c09
  map: cad
  category: vertical
  language: en
  send_time: 2026-12-07 10:30
  subject: "E2 passenger lift lobby closed - lift replacement"
  text: |
    Dear all,

    both passenger lifts in E2 are being replaced. The E2 lift lobby
    (E2-F1-01) is fenced off from Monday 7 Dec, 13:00 until Friday 18 Dec,
    18:00 and cannot be entered.

    Please use the accessible / freight lift at the main hall near
    E1c-F1-10 instead.

    Facility Office
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-12-07 13:00, 2026-12-18 18:00]
- id: t24-c10
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-12-10 12:00
  subject: "本周五组会改为线上"
  text: |
    大家好，本周五下午的组会不在 E1b-F1-07 理论与计算研究室开了，
    改为腾讯会议，会议号稍后发群里。
  relevant: false
- id: t24-c11
  map: cad
  category: security
  language: mixed
  send_time: 2026-12-08 16:40
  subject: "E1d-F1-08 办公室 card reader replacement"
  text: |
    Hi，保卫处周四 (12/10) 09:00-11:00 给 E1d-F1-08 办公室换 card reader，
    期间门无法打开，无法进入，no deliveries please。
    E1d-F1-09 不受影响。
  relevant: true
  hard: ["办公室 E1d-F1-08"]
  soft: []
  window: [2026-12-10 09:00, 2026-12-10 11:00]
- id: t24-c12
  map: cad
  category: weather
  language: zh
  send_time: 2026-12-11 07:30
  subject: "寒潮大风：阳台关闭"
  text: |
    气象台发布寒潮蓝色预警并伴有7级大风。
    即日起一楼阳台关闭，请勿进入，恢复开放时间另行通知。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-12-11 07:30, open]
- id: t24-c13
  map: cad
  category: end
  language: en
  send_time: 2026-12-08 15:10
  subject: "Re: E1d-F1-13 湿实验室明日封闭"
  text: |
    Update: the chemical cleanup in wet lab E1d-F1-13 is finished and the
    lab is open again as of now.
  relevant: true
  before: [t24-c01]
  lifted: ["测试实验研究室（湿） E1d-F1-13"]
- id: t24-c14
  map: cad
  category: time
  language: zh
  send_time: 2026-12-10 17:00
  subject: "E2-F1-13/14 翻新工期延长"
  text: |
    补充通知：因材料到货延迟，E2-F1-13、E2-F1-14 微型教室翻新工期延长至
    12月13日（周日）18:00，期间继续停止使用。
  relevant: true
  before: [t24-c06]
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-12-07 08:00, 2026-12-13 18:00]
- id: t24-c15
  map: cad
  category: negative
  language: en
  send_time: 2026-12-07 12:00
  subject: "Which micro classrooms are affected?"
  text: |
    Several people asked: only E2-F1-13 and E2-F1-14 are being renovated.
    The other micro classrooms, e.g. E2-F1-16, E2-F1-17 and E2-F1-18, are
    NOT affected and can be used as usual.
  relevant: false
- id: t24-c16
  map: cad
  category: service
  language: zh
  send_time: 2026-12-07 18:00
  subject: "桶装水配送"
  text: |
    明天（周二）10:00-12:00 桶装水集中配送，水桶会临时堆放在通道 M1528，
    推车通行比较困难，请尽量绕行。
  relevant: true
  hard: []
  soft: ["通道 M1528"]
  window: [2026-12-08 10:00, 2026-12-08 12:00]
- id: t24-c17
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-12-08 12:30
  subject: "失物招领 Lost & found"
  text: |
    Lost & found：今天在男卫生间 found 一串钥匙（有一个小熊挂件），
    请到 E1d-F1-10 办公室认领。
  relevant: false
- id: t24-c18
  map: cad
  category: closure
  language: en
  send_time: 2026-12-09 09:30
  subject: "Closed-door thesis defences - Friday afternoon"
  text: |
    Dear colleagues,

    the PhD thesis defences on Friday, 11 December are held behind closed
    doors in the theory & computation rooms E1b-F1-07 and E1b-F1-08 from
    13:00 to 18:00. Please do not enter or knock during this time.

    Graduate Office
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-12-11 13:00, 2026-12-11 18:00]
- id: t24-c19
  map: cad
  category: foreign
  language: de
  send_time: 2026-12-10 08:00
  subject: "Stromabschaltung am Campus Xuhui"
  text: |
    Hallo,

    am Samstag wird am Campus Xuhui im Lehrgebäude 3 von 8 bis 14 Uhr der
    Strom abgeschaltet. Die Hörsäle und Labore dort sind geschlossen.
    Unser Campus ist nicht betroffen.
  relevant: false
- id: t24-c20
  map: cad
  category: negative
  language: zh
  send_time: 2026-12-09 18:20
  subject: "取消：E1d-F1-08 门禁更换"
  text: |
    各位好，原定周四上午 E1d-F1-08 办公室的门禁更换取消（推迟到明年），
    周四该办公室正常开放，可以正常送件。
  relevant: true
  before: [t24-c11]
  lifted: ["办公室 E1d-F1-08"]
- id: t24-c21
  map: cad
  category: crowd
  language: en
  send_time: 2026-12-10 14:00
  subject: "Saturday exam - micro classrooms E2-F1-08 to E2-F1-10"
  text: |
    Reminder: the make-up exams on Saturday, 12 Dec, 09:00-11:00 take place
    in micro classrooms E2-F1-08, E2-F1-09 and E2-F1-10. No entry for anyone
    but candidates and invigilators during the exam.
  relevant: true
  hard: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  soft: []
  window: [2026-12-12 09:00, 2026-12-12 11:00]
- id: t24-c22
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-12-11 09:00
  subject: "E1c-F1-08 教学实验室开放预约"
  text: |
    同学们好，E1c-F1-08 教学实验室下周起开放课外实验预约，
    每周二、四晚上 18:30-21:00，欢迎在教学平台报名。
  relevant: false
- id: t24-c23
  map: cad
  category: cleaning
  language: mixed
  send_time: 2026-12-11 17:00
  subject: "残卫 disinfection 周六早上"
  text: |
    【保洁 Cleaning】周六 (12/12) 08:00-10:00 残卫 / 清洁间 做 disinfection，
    期间暂停使用，请勿进入。其他卫生间正常。
  relevant: true
  hard: ["残卫 清洁间"]
  soft: []
  window: [2026-12-12 08:00, 2026-12-12 10:00]
- id: t24-c24
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-12-12 10:00
  subject: "Parcel pick-up point has moved"
  text: |
    Please note: from Monday the parcel pick-up shelf is at the desk next to
    the main hall (大厅), near E1c-F1-10, instead of the D-wing entrance.
    Opening hours unchanged.
  relevant: false
- id: t24-c25
  map: cad
  category: end
  language: zh
  send_time: 2026-12-11 15:20
  subject: "答辩进展：E1b-F1-07 已开放"
  text: |
    各位老师：E1b-F1-07 理论与计算研究室的答辩已提前结束，现已开放；
    E1b-F1-08 的答辩仍在进行中，18:00 前请勿进入。
  relevant: true
  before: [t24-c18]
  lifted: ["E1b-F1-07 理论与计算研究室"]
  hard: ["E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-12-11 15:20, 2026-12-11 18:00]
- id: t24-u01
  map: utm
  category: maintenance
  language: en
  send_time: 2026-12-07 13:00
  subject: "HVAC filter replacement in Mars Lab 1D-205"
  text: |
    Hi all,

    the HVAC filters in the Mars Lab 1D-205 (2nd floor, D sector) will be
    replaced on Wednesday 9 Dec, 09:00-12:00. The lab is closed during the
    work. The ground-floor lab 1D-105 is not affected.

    Thanks, Facilities
  relevant: true
  hard: [E1d-F2-13]
  soft: []
  window: [2026-12-09 09:00, 2026-12-09 12:00]
- id: t24-u02
  map: utm
  category: closure
  language: zh
  send_time: 2026-12-07 15:30
  subject: "1A-204、1A-206 周四上午封闭（布置考场）"
  text: |
    教务通知：12月10日（周四）07:30-12:00 二楼C区 1A-204、1A-206 两间教室
    布置考场，期间封闭，请勿进入。
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08]
  soft: []
  window: [2026-12-10 07:30, 2026-12-10 12:00]
- id: t24-u03
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-12-08 09:00
  subject: "Kolloquium am Donnerstag"
  text: |
    Liebe Kolleginnen und Kollegen,

    herzliche Einladung zum Institutskolloquium am Donnerstag, 10.12., um
    16:00 Uhr im Raum 1B-201. Es spricht Prof. Keller über "Semantische
    Karten für Serviceroboter". Im Anschluss Glühwein im selben Raum.
  relevant: false
- id: t24-u04
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-12-08 10:45
  subject: "E1-S1 电梯故障 out of service"
  text: |
    紧急通知：C区 E1-S1 电梯 stuck，正在维修，out of service until further notice。
    请走 E1-ST-02 楼梯，或者使用大厅旁的 E1-P1 电梯。
  relevant: true
  hard: [E1-S1]
  soft: []
  window: [2026-12-08 10:45, open]
- id: t24-u05
  map: utm
  category: end
  language: mixed
  send_time: 2026-12-09 16:00
  subject: "Re: E1-S1 电梯故障 out of service"
  text: |
    Lift E1-S1 has been repaired and inspected and is back in service.

    > 紧急通知：C区 E1-S1 电梯 stuck，正在维修，out of service until further notice。
  relevant: true
  before: [t24-u04]
  lifted: [E1-S1]
- id: t24-u06
  map: utm
  category: crowd
  language: zh
  send_time: 2026-12-09 08:30
  subject: "社团冬季招新"
  text: |
    本周五（12月11日）12:00-13:30 学生社团在 E1 一楼大厅摆摊冬季招新，
    预计人很多，大厅会比较拥挤，赶时间的同学请走侧门。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-12-11 12:00, 2026-12-11 13:30]
- id: t24-u07
  map: utm
  category: foreign
  language: en
  send_time: 2026-12-08 11:20
  subject: "SLST building: water leak on ground floor"
  text: |
    Due to a burst pipe, the ground-floor corridor and room 1B-104 in the
    SLST (Life Science) building are closed until further notice. Please
    avoid that building's ground floor. Other buildings are not affected.
  relevant: false
- id: t24-u08
  map: utm
  category: network
  language: zh
  send_time: 2026-12-07 08:30
  subject: "D区一楼交换机更换"
  text: |
    网络中心通知：明天（周二）13:00-15:00 更换 D区一楼弱电间交换机，
    届时 1D-101 会议室和 1D-102 的网络会中断，其他房间不受影响。
  relevant: true
  hard: []
  soft: [E1d-F1-07, E1d-F1-03]
  window: [2026-12-08 13:00, 2026-12-08 15:00]
- id: t24-u09
  map: utm
  category: closure
  language: de
  send_time: 2026-12-09 13:00
  subject: "Büro 1B-212 am Freitag geschlossen (Umzug)"
  text: |
    Hallo zusammen,

    wegen des Umzugs ist das Büro von Tom Kneip (1B-212) am Freitag,
    11.12., von 8 bis 18 Uhr geschlossen. Lieferungen bitte erst ab Montag.

    Danke!
  relevant: true
  hard: [E1b-F2-07]
  soft: []
  window: [2026-12-11 08:00, 2026-12-11 18:00]
- id: t24-u10
  map: utm
  category: negative
  language: en
  send_time: 2026-12-10 07:50
  subject: "Water pipe inspection Saturday - offices not affected"
  text: |
    FYI: the water pipe inspection on Saturday takes place in the basement
    car park only. Rooms 1D-201 to 1D-208 and the D-sector corridors are not
    affected and stay open.
  relevant: false
- id: t24-u11
  map: utm
  category: weather
  language: mixed
  send_time: 2026-12-08 20:10
  subject: "B区二楼阳台漏水 water leak"
  text: |
    大雨导致 B区二楼阳台 (E1b-F2-BAL) 漏水，地面很湿很滑，
    旁边走廊 E1b-F2-COR-03 放了几个接水桶，please avoid if possible，
    修好之前先这样，修好再通知。
  relevant: true
  hard: []
  soft: [E1b-F2-BAL, E1b-F2-COR-03]
  window: [2026-12-08 20:10, open]
- id: t24-u12
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-12-10 11:00
  subject: "咖啡角本周新品"
  text: |
    一楼 1B-109 旁边的咖啡角本周上新：桂花拿铁、热红酒（无酒精）。
    扫码点单，满两杯送曲奇一块～
  relevant: false
- id: t24-u13
  map: utm
  category: cleaning
  language: en
  send_time: 2026-12-10 09:30
  subject: "Carpet shampooing in 1B-109 on Saturday"
  text: |
    The carpet in the ground-floor VIP conference room 1B-109 will be
    shampooed on Saturday, 12 Dec, 10:00-16:00. The room is closed during
    the cleaning.
  relevant: true
  hard: [E1b-F1-12]
  soft: []
  window: [2026-12-12 10:00, 2026-12-12 16:00]
- id: t24-u14
  map: utm
  category: time
  language: de
  send_time: 2026-12-11 14:00
  subject: "Teppichreinigung 1B-109 verschoben"
  text: |
    Die Teppichreinigung im VIP-Konferenzraum 1B-109 wird von Samstag auf
    Sonntag, 13.12., verschoben, gleiche Uhrzeit (10 bis 16 Uhr). Am
    Samstag ist der Raum normal nutzbar.
  relevant: true
  before: [t24-u13]
  hard: [E1b-F1-12]
  soft: []
  window: [2026-12-13 10:00, 2026-12-13 16:00]
- id: t24-u15
  map: utm
  category: security
  language: zh
  send_time: 2026-12-09 08:00
  subject: "1D-103.A 门锁故障临时封闭"
  text: |
    保卫处通知：D区一楼 1D-103.A 办公室门锁故障，存在安全隐患，
    自即日（12月9日）起至 12月10日 18:00 临时封闭，请勿进入。
    Schwertfeger 老师这两天在 1D-201 会议室办公。
  relevant: true
  hard: [E1d-F1-08]
  soft: []
  window: [2026-12-09 08:00, 2026-12-10 18:00]
- id: t24-u16
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-12-10 15:00
  subject: "Office hours Prof. Kneip"
  text: |
    Dear students, Prof. Kneip's office hours are every Thursday 16:00-17:00
    in his ground-floor office 1B-112. No appointment needed.
  relevant: false
- id: t24-u17
  map: utm
  category: service
  language: mixed
  send_time: 2026-12-08 18:00
  subject: "家具搬运 furniture delivery 周三上午"
  text: |
    明天周三 9:00-11:00 有 furniture delivery 送到 1B-208 和 1B-210（二楼B区），
    B区二楼主走廊会被推车占用，请尽量绕行。房间本身不受影响。
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01]
  window: [2026-12-09 09:00, 2026-12-09 11:00]
- id: t24-u18
  map: utm
  category: negative
  language: zh
  send_time: 2026-12-09 10:40
  subject: "取消：1A-204、1A-206 周四布置考场"
  text: |
    更正通知：周四考试改在线上进行，原定 1A-204、1A-206 布置考场的封闭取消，
    两间教室周四照常使用。
  relevant: true
  before: [t24-u02]
  lifted: [E1c-F2-07, E1c-F2-08]
- id: t24-u19
  map: utm
  category: renovation
  language: en
  send_time: 2026-12-07 11:00
  subject: "Partition wall works - 1B-102 and neighbouring room"
  text: |
    Hello,

    a new partition wall will be built in room 1B-102 and the adjoining room
    E1b-F1-01 (ground floor, B sector) from Tuesday 8 Dec, 08:00 until
    Thursday 10 Dec, 18:00. Both rooms are closed. The B-sector corridor
    stays open, but expect some noise.

    Facilities
  relevant: true
  hard: [E1b-F1-02, E1b-F1-01]
  soft: []
  window: [2026-12-08 08:00, 2026-12-10 18:00]
- id: t24-u20
  map: utm
  category: foreign
  language: de
  send_time: 2026-12-11 12:00
  subject: "Mensa im Studentenzentrum am Samstag geschlossen"
  text: |
    Info: Die Mensa im Studentenzentrum bleibt am Samstag, 12.12., wegen
    einer Veranstaltung geschlossen. Die Cafeteria in der Bibliothek hat
    geöffnet.
  relevant: false
