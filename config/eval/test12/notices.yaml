# Blind test12 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: t12-p-lobby-lifts-west
  map: paper
  category: vertical
  language: en
  send_time: 2026-04-06 10:15
  subject: "Lift inspection - west end of the ground-floor lobby"
  text: |
    Dear colleagues,

    the two passenger lifts at the west end of the main lobby, right by the
    entrance to C sector (lift P1 and lift S1), will be taken out of service on
    Tuesday 7 April from 09:00 to 16:00 for the annual safety inspection.
    Lift P2 at the other end of the lobby (towards B sector) and the two lifts
    in D sector are not part of this inspection and run normally.

    Thank you for your patience,
    Building Management Office
  relevant: true
  hard: [E1-P1, E1-S1]
  soft: []
  window: [2026-04-07 09:00, 2026-04-07 16:00]
- id: t12-p-lobby-lifts-update
  map: paper
  category: end
  language: zh
  send_time: 2026-04-07 13:40
  subject: "【电梯检修进度】大厅西头电梯"
  text: |
    【电梯检修进度】
    大厅西头的 S1 电梯已经检完，现已恢复使用。
    P1 还要更换门机板，今天下班前（约 18:00）修好，期间继续停用，请大家先坐 P2。
    物业 张工
  relevant: true
  hard: [E1-P1]
  soft: []
  window: [2026-04-07 13:40, 2026-04-07 18:00]
  before: [t12-p-lobby-lifts-west]
  lifted: [E1-S1]
- id: t12-p-d1-wax
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-04-07 17:05
  subject: "D区一楼主走廊打蜡通知"
  text: |
    各位老师、同学：
    定于4月8日（周三）晚 20:00 至次日（周四）早 6:00，对信息学院1号楼 D区一楼主走廊进行打蜡养护。
    施工期间地面湿滑，请勿通行，机器人及推车也请勿进入。
    D区二楼走廊及 1D-101 会议室不在本次施工范围内。
    后勤保障处
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-04-08 20:00, 2026-04-09 06:00]
- id: t12-p-marslab-laser
  map: paper
  category: closure
  language: en
  send_time: 2026-04-06 14:20
  subject: "Mars Lab (ground floor) locked on Thursday"
  text: |
    Hi all,
    quick heads-up from Soeren's group: the Mars Lab room on the ground floor will
    be locked all day on Thursday 9 April while we calibrate the new laser scanner
    rig. Eye-safety issue, so really nobody goes in, delivery robots included.
    Our second Mars Lab room upstairs (1D-205) is open as usual, so please drop
    packages there instead.
    Cheers, Yuxiang
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-04-09 00:00, 2026-04-09 23:59]
- id: t12-p-tum-tour
  map: paper
  category: crowd
  language: de
  send_time: 2026-04-07 09:30
  subject: "Besuch der Delegation aus Muenchen am Mittwoch"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Mittwoch, den 8. April, führen wir zwischen 14:00 und 15:30 Uhr eine Gruppe
    von etwa 25 Gästen der TU München durch das Gebäude. Die Führung geht durch den
    Hauptflur im Bereich B auf Ebene 2 (vor den Seminarräumen 1B-201 bis 1B-207).
    Bitte meiden Sie den Flur in dieser Zeit nach Möglichkeit – gesperrt ist er nicht.
    Die Abschlussrunde findet danach im VIP-Konferenzraum 1B-209 statt.

    Viele Grüße
    Katrin Möller, International Office
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01]
  window: [2026-04-08 14:00, 2026-04-08 15:30]
- id: t12-p-ap-1a-odd
  map: paper
  category: network
  language: mixed
  send_time: 2026-04-08 16:00
  subject: "【IT】C区一楼教室无线AP更换"
  text: |
    各位好，
    IT 中心将于 4月9日（周四）10:00–12:00 更换 C区一楼 1A-101 ~ 1A-105 单号教室内的无线 AP，
    期间这几间教室 Wi-Fi 断开，有线网正常。C区走廊的 AP 不动。
    如有问题请联系 it-help@shanghaitech.edu.cn
    IT Service Desk
  relevant: true
  hard: []
  soft: [E1c-F1-01, E1c-F1-02, E1c-F1-03]
  window: [2026-04-09 10:00, 2026-04-09 12:00]
- id: t12-p-canteen
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-04-06 11:00
  subject: "【食堂】春季新菜上线"
  text: |
    本周二起食堂推出春季新菜：香椿炒蛋、腌笃鲜、青团。
    二食堂三楼西餐厅周五起延长营业至 21:00。欢迎品尝！
  relevant: false
- id: t12-p-seminar
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-04-06 08:45
  subject: "SIST Seminar: Lifelong mapping with hierarchical area graphs"
  text: |
    Speaker: Dr. Li Wen (TU Delft)
    Time: Wednesday 8 April, 15:00-16:30
    Venue: meeting room 1D-101
    Coffee and snacks provided. All welcome.
  relevant: false
- id: t12-p-firedrill
  map: paper
  category: security
  language: en
  send_time: 2026-04-08 09:00
  subject: "Fire evacuation drill - Friday 10 April"
  text: |
    To all occupants of SIST Building 1,

    a fire evacuation drill will take place on Friday 10 April. The alarm will
    sound at 10:00; the drill is expected to be over by 10:30.

    - Leave via the nearest staircase and exit. Do NOT use any lift during the drill.
    - The ground-floor lobby is the main evacuation route. Keep it completely
      clear: no trolleys, no delivery robots, no parked equipment in the lobby
      between 10:00 and 10:30.
    - Assembly point: the lawn in front of the main entrance. Wardens will count
      people there.

    Safety & Security Office
  relevant: true
  hard: [elevators, E1-F1-COR-01]
  soft: []
  window: [2026-04-10 10:00, 2026-04-10 10:30]
- id: t12-p-balconies-2f
  map: paper
  category: renovation
  language: zh
  send_time: 2026-04-06 15:30
  subject: "二楼阳台防水施工"
  text: |
    二楼阳台防水施工：自 4月7日（周二）8:00 起至 4月10日（周五）18:00，
    二楼所有阳台连续封闭施工，禁止进入。一楼阳台正常开放。
  relevant: true
  hard: [E1b-F2-BAL]
  soft: []
  window: [2026-04-07 08:00, 2026-04-10 18:00]
- id: t12-p-balconies-end
  map: paper
  category: end
  language: zh
  send_time: 2026-04-09 11:20
  subject: "【提前完工】二楼阳台恢复开放"
  text: |
    二楼阳台防水已于今天上午完工并验收，即日起恢复开放，感谢大家配合。
  relevant: true
  hard: []
  soft: []
  window: [2026-04-09 11:20, open]
  before: [t12-p-balconies-2f]
  lifted: [E1b-F2-BAL]
- id: t12-p-ceiling-d2
  map: paper
  category: renovation
  language: en
  send_time: 2026-04-06 16:40
  subject: "Ceiling repair, D sector, 2nd floor"
  text: |
    On Thursday 9 April, 08:00-17:00, contractors will replace damaged ceiling
    panels in the D-sector corridor on floor 2, in the section outside rooms
    1D-202 to 1D-206. Scaffolding will block the corridor there, so there is no
    through traffic during the works.
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2026-04-09 08:00, 2026-04-09 17:00]
- id: t12-p-ceiling-d2-date
  map: paper
  category: time
  language: mixed
  send_time: 2026-04-08 10:05
  subject: "Correction / 更正：D区二楼吊顶维修改期"
  text: |
    Correction / 更正：
    D区二楼走廊吊顶维修 改到 4月10日（周五）进行，时间不变 08:00–17:00，施工范围不变。
    周四（4月9日）走廊正常通行。Sorry for the confusion.
  relevant: true
  hard: [E1d-F2-COR-01]
  soft: []
  window: [2026-04-10 08:00, 2026-04-10 17:00]
  before: [t12-p-ceiling-d2]
- id: t12-p-kneip-move
  map: paper
  category: closure
  language: de
  send_time: 2026-04-07 08:15
  subject: "Hinweis fuer die Gaeste aus Darmstadt"
  text: |
    Hallo zusammen,
    das Büro von Prof. Kneip im Erdgeschoss (Raum 1B-112) ist wegen des Umzugs bis
    einschließlich Freitag, 10.4., nicht zugänglich – der Raum steht voller
    Umzugskartons. Die Besprechungen finden stattdessen in seinem Raum im
    1. Obergeschoss (1B-212) statt.
    Gruß, Tobias Sommer
  relevant: true
  hard: [E1b-F1-07]
  soft: []
  window: [2026-04-07 08:15, 2026-04-10 23:59]
- id: t12-p-security-lobby-night
  map: paper
  category: security
  language: zh
  send_time: 2026-04-09 17:30
  subject: "安保处：一楼大厅门禁系统升级"
  text: |
    安保处通知：本周六（4月11日）22:00 至周日（4月12日）凌晨 2:00 升级一楼大厅门禁与监控系统。
    期间一楼大厅封闭，任何人员和设备不得通行。二楼大厅不受影响。
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-04-11 22:00, 2026-04-12 02:00]
- id: t12-p-hr-leave
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-04-06 09:40
  subject: "HR reminder: May Day leave plans"
  text: |
    Dear all, please submit your annual leave plans for the May Day holiday by
    15 April through the HR portal. Questions: hr@shanghaitech.edu.cn
  relevant: false
- id: t12-p-garage
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-04-07 10:20
  subject: "地下车库划线"
  text: |
    地下车库 B 区 4月8日夜间重新划线，请相关车主当天 20:00 前把车挪到地面停车场。
  relevant: false
- id: t12-p-slst
  map: paper
  category: foreign
  language: en
  send_time: 2026-04-07 15:10
  subject: "SLST building: corridor closed Wednesday"
  text: |
    Please note: in the SLST (Life Science) building, the 2nd-floor corridor outside
    lab 2-114 will be closed on Wednesday 8 April for a chemical spill clean-up.
    Use the west staircase of the SLST building.
  relevant: false
- id: t12-p-coffee-spill
  map: paper
  category: cleaning
  language: zh
  send_time: 2026-04-08 15:20
  subject: "群消息：B区一楼走廊洒咖啡"
  text: |
    ‼️ 1B-105 教室门口（B区一楼走廊）刚洒了一大片咖啡☕️ 地很滑
    保洁阿姨在路上了 大概 20 分钟弄完
    大家先绕一下吧🙏
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-04-08 15:20, 2026-04-08 15:40]
- id: t12-p-fm-newsletter
  map: paper
  category: renovation
  language: en
  send_time: 2026-04-06 09:00
  subject: "Facility Management Newsletter - Week 15"
  text: |
    Facility Management Newsletter - Week 15

    1) Mon 6 Apr: new recycling stations have been set up (in the lobby, next to
       lift P2, and at the D-sector side entrance). Please separate paper and plastic.
    2) Wed 8 Apr, 09:00-11:30: painting of the C-sector main corridor on floor 2.
       The corridor is closed while the painters are working; the classrooms
       along it can be used again after 11:30.
    3) Thu 9 Apr: the drinking fountains will be descaled (no disruption).
    4) Reminder: the bicycle parking on the north side moves to the new shelter
       from next Monday.

    Have a good week! - FM Team
  relevant: true
  hard: [E1c-F2-COR-01]
  soft: []
  window: [2026-04-08 09:00, 2026-04-08 11:30]
- id: t12-p-even-b2
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-04-07 14:00
  subject: "B区二楼双号房间更换灯管"
  text: |
    B区二楼双号房间（1B-202 到 1B-212）本周四（4月9日）9:00–12:00 更换 LED 灯管，
    房间内有人字梯，请勿入内。单号教室和走廊照常使用。
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03, E1b-F2-04, E1b-F2-05, E1b-F2-06, E1b-F2-07]
  soft: []
  window: [2026-04-09 09:00, 2026-04-09 12:00]
- id: t12-p-training-workshop
  map: paper
  category: negative
  language: en
  send_time: 2026-04-07 10:00
  subject: "Workshop in the robotics training lab - no impact on others"
  text: |
    There is a workshop in the robotics training lab (1A-106) on Thursday afternoon,
    14:00-17:00. It is a closed session for registered students, but it does not
    affect anyone else: the C-sector corridor and the neighbouring rooms are open
    as normal, and deliveries to the lab are welcome.
  relevant: false
- id: t12-p-stair-1b110
  map: paper
  category: vertical
  language: en
  send_time: 2026-04-06 13:00
  subject: "Stairwell next to 1B-110 closed for repainting"
  text: |
    The stairwell next to room 1B-110 (Jiajie Zhang's office) will be repainted on
    Tue 7 and Wed 8 April and is closed on both floors. Please use the stairs at
    the west end of B sector or the lifts. The B-sector corridor itself stays open.
  relevant: false
- id: t12-p-rain
  map: paper
  category: weather
  language: en
  send_time: 2026-04-09 08:00
  subject: "Weather alert: thunderstorms this afternoon"
  text: |
    Heavy thunderstorms are expected this afternoon (Thu 9 April) from about 13:00
    until 20:00. The paved area outside the building entrances tends to flood.
    Please avoid going outside with equipment, carts or robots if at all possible.
    Inside the building nothing is affected.
  relevant: true
  hard: []
  soft: [outside]
  window: [2026-04-09 13:00, 2026-04-09 20:00]
- id: t12-p-fwd-av
  map: paper
  category: closure
  language: mixed
  send_time: 2026-04-08 08:30
  subject: "FW: 会议室设备安装"
  text: |
    王老师您好：
    1D-201 的投影和会议系统周一已经装好了，二楼会议室现在可以正常用。
    工人今天（周三）改去楼下 1D-101 安装，今天全天封闭，请不要进去。
    李

    ---------- Forwarded message ----------
    From: 资产处 Asset Office
    Date: 2026-04-03
    Subject: 会议室设备安装
    二楼 D区会议室 1D-201 4月6日至8日安装会议系统，期间封闭。
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-04-08 08:30, 2026-04-08 23:59]
  lifted: [E1d-F2-07]
- id: t12-p-password
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-04-09 07:00
  subject: "【IT】Password expiry reminder"
  text: |
    您的统一身份认证密码将于 4月12日过期，请登录 ids.shanghaitech.edu.cn 修改。
    Your password expires on 12 April; please change it at ids.shanghaitech.edu.cn.
    This is an automated message.
  relevant: false
- id: t12-p-poster
  map: paper
  category: crowd
  language: de
  send_time: 2026-04-08 12:00
  subject: "Posterausstellung im Foyer Ebene 2"
  text: |
    Posterausstellung der Gastgruppe: Donnerstag, 9.4., 13:00–17:00 Uhr im Foyer auf
    Ebene 2 (1. OG). Im Foyer stehen Stellwände, der Durchgang ist eng. Wer kann,
    nimmt bitte einen anderen Weg. Das Foyer im Erdgeschoss ist frei.
  relevant: true
  hard: []
  soft: [E1-F2-COR-01]
  window: [2026-04-09 13:00, 2026-04-09 17:00]
- id: t12-p-extinguishers
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-04-06 16:00
  subject: "Fire extinguisher inspection Tuesday"
  text: |
    On Tuesday the fire extinguishers (in the lobby, beside lifts E2-P3/E2-P4 and
    at both ends of the B-sector corridor) will be checked and tagged by the
    contractor. There are no access restrictions.
  relevant: false
- id: t12-p-exam-b1
  map: paper
  category: crowd
  language: zh
  send_time: 2026-04-08 18:30
  subject: "期中考试考场安排（B区一楼）"
  text: |
    4月10日（周五）12:00–13:30 在 B区一楼 1B-101、1B-103、1B-105、1B-107 四间教室举行期中考试。
    考场禁止无关人员和设备进入。
    考场外的 B区走廊请保持安静，非考试人员尽量不要经过。
    教务处
  relevant: true
  hard: [E1b-F1-08, E1b-F1-09, E1b-F1-10, E1b-F1-11]
  soft: [E1b-F1-COR-01]
  window: [2026-04-10 12:00, 2026-04-10 13:30]
- id: t12-p-kneip-end
  map: paper
  category: end
  language: de
  send_time: 2026-04-09 14:00
  subject: "Umzug Prof. Kneip erledigt"
  text: |
    Der Umzug ist schneller gegangen als gedacht: Raum 1B-112 im Erdgeschoss ist ab
    sofort wieder frei zugänglich. Danke!
    Tobias
  relevant: true
  hard: []
  soft: []
  window: [2026-04-09 14:00, open]
  before: [t12-p-kneip-move]
  lifted: [E1b-F1-07]
- id: t12-p-marslab-meeting
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-04-10 09:00
  subject: "Mars Lab 组会地点调整"
  text: |
    本周五下午的组会改到 1D-205 开，时间不变 16:00。带好电脑，会后聚餐。
  relevant: false
# ---------------------------------------------------------------- utm
- id: t12-u-elev-all
  map: utm
  category: vertical
  language: zh
  send_time: 2026-04-06 09:10
  subject: "【电梯年检通知】"
  text: |
    【电梯年检通知】
    4月8日（周三）9:00–11:30，特检院对我楼全部电梯进行年度检验，届时所有电梯停止运行。
    请需要搬运物品的老师提前安排。
    物业服务中心
  relevant: true
  hard: [elevators]
  soft: []
  window: [2026-04-08 09:00, 2026-04-08 11:30]
- id: t12-u-elev-partial
  map: utm
  category: end
  language: zh
  send_time: 2026-04-08 10:50
  subject: "电梯年检进度"
  text: |
    电梯年检进度：大厅的 P1、S1 和 B区的 P2 三部已检验合格，恢复运行。
    D区两部（E2-P3、E2-P4）还在检，预计 12:30 前恢复，请继续走其他电梯。
  relevant: true
  hard: [E2-P3, E2-P4]
  soft: []
  window: [2026-04-08 10:50, 2026-04-08 12:30]
  before: [t12-u-elev-all]
  lifted: [E1-P1, E1-S1, E1-P2]
- id: t12-u-d1-tiles
  map: utm
  category: closure
  language: en
  send_time: 2026-04-07 07:45
  subject: "Floor tile replacement - D sector, ground floor"
  text: |
    Starting today (Tue 7 April) at 08:00, the main corridor of D sector on the
    ground floor is closed until the repair is finished.
    Couriers and delivery robots: parcels for D-sector offices will be held at the
    lobby reception desk; recipients please pick them up there.
    The D-sector corridor upstairs is not affected.
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-04-07 08:00, open]
- id: t12-u-d1-tiles-end
  map: utm
  category: end
  language: en
  send_time: 2026-04-09 15:10
  subject: "Re: Floor tile replacement - D sector, ground floor"
  text: |
    The tile work is done and the floor has been cleaned. The D-sector ground-floor
    corridor is open again as of now. Parcel pick-up at the lobby reception ends today.

    > Starting today (Tue 7 April) at 08:00, the main corridor of D sector on the
    > ground floor is closed until the repair is finished.
  relevant: true
  hard: []
  soft: []
  window: [2026-04-09 15:10, open]
  before: [t12-u-d1-tiles]
  lifted: [E1d-F1-COR-01]
- id: t12-u-wifi-2f
  map: utm
  category: network
  language: mixed
  send_time: 2026-04-08 17:00
  subject: "IT Service Notice｜无线网络升级"
  text: |
    时间：4月9日（周四）22:00 – 4月10日（周五）01:00
    范围：二楼 B区主走廊、C区主走廊 的 Wi-Fi AP firmware upgrade
    影响：期间无线信号时断时续；有线网络和一楼不受影响。
    IT Service Desk
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01, E1c-F2-COR-01]
  window: [2026-04-09 22:00, 2026-04-10 01:00]
- id: t12-u-scaffold-1b210
  map: utm
  category: renovation
  language: en
  send_time: 2026-04-07 11:30
  subject: "Scaffolding at the stairwell by 1B-210"
  text: |
    From Wed 8 April 08:00 until Fri 10 April 12:00 there will be scaffolding in
    the stairwell by room 1B-210 and on the floor-2 corridor right in front of the
    stairwell door. No passage at that point of the B-sector corridor on floor 2.
    Floor 1 is not affected.
  relevant: true
  hard: [E1-ST-06, E1b-F2-COR-01]
  soft: []
  window: [2026-04-08 08:00, 2026-04-10 12:00]
- id: t12-u-scaffold-partial
  map: utm
  category: end
  language: mixed
  send_time: 2026-04-09 09:15
  subject: "Update：1B-210 旁脚手架"
  text: |
    Update：走廊上的脚手架昨晚已经拆了，二楼 B区走廊可以正常通行。
    楼梯间里面的脚手架还在，楼梯间继续封闭到周五 12:00。
  relevant: true
  hard: [E1-ST-06]
  soft: []
  window: [2026-04-09 09:15, 2026-04-10 12:00]
  before: [t12-u-scaffold-1b210]
  lifted: [E1b-F2-COR-01]
- id: t12-u-training-epoxy
  map: utm
  category: closure
  language: zh
  send_time: 2026-04-06 16:00
  subject: "机器人实训实验室地坪施工"
  text: |
    机器人实训实验室（1A-106）将于 4月7日（周二）13:00–17:00 进行环氧地坪施工，
    施工期间禁止入内，请勿送件。
  relevant: true
  hard: [E1c-F1-08]
  soft: []
  window: [2026-04-07 13:00, 2026-04-07 17:00]
- id: t12-u-training-corr
  map: utm
  category: closure
  language: zh
  send_time: 2026-04-07 09:00
  subject: "更正：地坪施工房间"
  text: |
    更正：昨天的通知写错了房间。周二下午做环氧地坪的是 1A-108，不是机器人实训实验室。
    1A-106 正常使用；1A-108 13:00–17:00 禁止入内。
  relevant: true
  hard: [E1c-F1-09]
  soft: []
  window: [2026-04-07 13:00, 2026-04-07 17:00]
  before: [t12-u-training-epoxy]
  lifted: [E1c-F1-08]
- id: t12-u-defense-crowd
  map: utm
  category: crowd
  language: mixed
  send_time: 2026-04-09 12:00
  subject: "明天 thesis defense 散场提醒"
  text: |
    各位：明天（4月10日）下午 1C-101 报告厅有 thesis defense 专场，大约 14:00 散场，
    届时一楼大厅会很挤。14:00–14:30 期间请尽量别走大厅，D区的同学可以从 D区侧门进出。
    Thanks!
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-04-10 14:00, 2026-04-10 14:30]
- id: t12-u-c2-clean
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-04-09 16:00
  subject: "二楼C区单号教室深度保洁"
  text: |
    本周六（4月11日）8:00–18:00 对二楼 C区 1A-201 至 1A-211 单号教室进行深度保洁（打蜡），
    地面未干前请勿进入。双号房间和走廊不受影响。
  relevant: true
  hard: [E1c-F2-01, E1c-F2-02, E1c-F2-03, E1c-F2-04, E1c-F2-05, E1c-F2-06]
  soft: []
  window: [2026-04-11 08:00, 2026-04-11 18:00]
- id: t12-u-c2-clean-partial
  map: utm
  category: end
  language: mixed
  send_time: 2026-04-11 13:00
  subject: "Update 保洁进度"
  text: |
    Update 保洁进度：1A-201、1A-203、1A-205 已经干了，可以正常进出；
    1A-207、1A-209、1A-211 下午继续，18:00 前还是不要进。
  relevant: true
  hard: [E1c-F2-04, E1c-F2-05, E1c-F2-06]
  soft: []
  window: [2026-04-11 13:00, 2026-04-11 18:00]
  before: [t12-u-c2-clean]
  lifted: [E1c-F2-01, E1c-F2-02, E1c-F2-03]
- id: t12-u-visa
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-04-07 10:00
  subject: "International Office: residence permit renewal"
  text: |
    Dear international students and staff, if your residence permit expires before
    30 June, please book an appointment with the International Office by 17 April.
  relevant: false
- id: t12-u-sca
  map: utm
  category: foreign
  language: zh
  send_time: 2026-04-07 14:30
  subject: "创意与艺术学院大楼一层走廊封闭"
  text: |
    创意与艺术学院（SCA）大楼一层走廊 4月8日全天封闭施工，前往该楼的师生请从北门绕行。
  relevant: false
- id: t12-u-vip
  map: utm
  category: security
  language: en
  send_time: 2026-04-08 18:00
  subject: "Security notice - VIP visit Thursday 9 April"
  text: |
    On Thursday 9 April, 10:00-12:00, the VIP conference room 1B-109 and the
    B-sector main corridor on the ground floor will be cordoned off. Security
    guards at both ends; no unauthorised persons, carts or robots may enter.
    Upstairs, the VIP room 1B-209 is not used and remains bookable.
  relevant: true
  hard: [E1b-F1-12, E1b-F1-COR-01]
  soft: []
  window: [2026-04-09 10:00, 2026-04-09 12:00]
- id: t12-u-fm-weekly
  map: utm
  category: cleaning
  language: en
  send_time: 2026-04-06 08:30
  subject: "FM Weekly, 6 April"
  text: |
    FM Weekly, 6 April
    * Mon 6 Apr: lost & found items have moved to the lobby reception desk (ground floor).
    * Wed 8 Apr, 19:00-23:00: window cleaning at the east end of D sector, floor 2.
      Rooms 1D-207 and 1D-208 must be kept clear and closed during this time.
    * Fri 10 Apr: power supply test in SIST Building 2 - not our building.
    * Reminder: please do not block the fire doors.
  relevant: true
  hard: [E1d-F2-14, E1d-F2-06]
  soft: []
  window: [2026-04-08 19:00, 2026-04-08 23:00]
- id: t12-u-mr-2f
  map: utm
  category: maintenance
  language: zh
  send_time: 2026-04-07 15:00
  subject: "D区二楼会议室设备维修"
  text: |
    D区二楼会议室的投影仪和音响 4月8日（周三）9:00–12:00 维修，期间会议室不能使用，请勿进入。
    一楼会议室照常使用。
  relevant: true
  hard: [E1d-F2-07]
  soft: []
  window: [2026-04-08 09:00, 2026-04-08 12:00]
- id: t12-u-neg-water
  map: utm
  category: negative
  language: en
  send_time: 2026-04-09 09:30
  subject: "Clarification: Saturday water outage"
  text: |
    Clarification: the water outage announced for Saturday concerns the Life Science
    building only. SIST Building 1 is NOT affected - all toilets, showers and
    corridors are in normal use.
  relevant: false
- id: t12-u-formaldehyde
  map: utm
  category: closure
  language: zh
  send_time: 2026-04-07 12:30
  subject: "群消息：1D-103 小办公室除甲醛"
  text: |
    各位老师同学📢
    1D-103 那一排小办公室（A 到 E）今晚 19:00 到明早 7:00 做除甲醛处理🧪
    门上会贴封条，千万别进去❌
    外面的小走廊可以正常走👌
  relevant: true
  hard: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  soft: []
  window: [2026-04-07 19:00, 2026-04-08 07:00]
- id: t12-u-carpet-3pm
  map: utm
  category: time
  language: en
  send_time: 2026-04-07 09:40
  subject: "1B-202 fresh carpet glue"
  text: |
    Room 1B-202 has fresh carpet glue - strong fumes. Keep out this morning; it
    should be aired out by 3 pm today.
    -- lab admin
  relevant: true
  hard: [E1b-F2-02]
  soft: []
  window: [2026-04-07 09:40, 2026-04-07 15:00]
- id: t12-u-campuscard
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-04-08 11:00
  subject: "校园卡系统升级"
  text: |
    校园卡系统将于 4月11日（周六）0:00–6:00 升级，期间无法充值和刷卡消费，门禁不受影响。
  relevant: false
- id: t12-u-parking
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-04-09 13:00
  subject: "Parking lot P3 resurfacing"
  text: |
    Parking lot P3 north of the sports centre will be closed on Friday 10 April for
    resurfacing. Please park in P1 or P2.
  relevant: false
- id: t12-u-balcony-1f
  map: utm
  category: closure
  language: zh
  send_time: 2026-04-09 10:30
  subject: "一楼B区阳台临时堆放活动物资"
  text: |
    一楼 B区阳台 4月9日（周四）14:00 起临时堆放活动物资，直到周五活动结束（约 18:00），期间阳台不能通行。
    二楼阳台不受影响。
  relevant: true
  hard: [E1b-F1-BAL]
  soft: []
  window: [2026-04-09 14:00, 2026-04-10 18:00]
- id: t12-u-library
  map: utm
  category: irrelevant
  language: zh
  send_time: 2026-04-06 12:00
  subject: "图书馆清明后开放时间"
  text: |
    图书馆自 4月7日起恢复正常开放时间 8:00–22:00，自习室预约系统同步开放。
  relevant: false
- id: t12-u-classroom-talk
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-04-08 08:00
  subject: "本周四 1B-203 讲座"
  text: |
    本周四 19:00 在 1B-203 classroom 有 "How to write a good paper" 讲座，
    speaker 是 Prof. Chen，欢迎旁听。不需要报名。
  relevant: false
# ---------------------------------------------------------------- demo
- id: t12-d-aufzug1
  map: demo
  category: vertical
  language: de
  send_time: 2026-04-07 16:30
  subject: "Aufzug 1 ausser Betrieb"
  text: |
    Liebe Alle,
    Aufzug 1 im Bereich B ist ab morgen früh (Mittwoch, 8.4., 7:00 Uhr) wegen eines
    defekten Türantriebs außer Betrieb – bis auf Weiteres. Aufzug 2 direkt daneben
    fährt normal.
    Haustechnik
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-04-08 07:00, open]
- id: t12-d-aufzug1-end
  map: demo
  category: end
  language: de
  send_time: 2026-04-10 11:15
  subject: "Entwarnung: Aufzug 1 wieder in Betrieb"
  text: |
    Aufzug 1 ist seit heute 11 Uhr repariert und wieder in Betrieb. Danke für eure Geduld!
  relevant: true
  hard: []
  soft: []
  window: [2026-04-10 11:00, open]
  before: [t12-d-aufzug1]
  lifted: [SB-E1-F1, SB-E1-F2]
- id: t12-d-ups
  map: demo
  category: maintenance
  language: en
  send_time: 2026-04-08 14:00
  subject: "UPS replacement in the floor-2 server room"
  text: |
    The UPS in the floor-2 server room (2B-290) will be replaced on Thursday 9 April
    from 22:00 until Friday 02:00. Only IT staff may enter the server room.
    Wi-Fi in the B-sector corridor on floor 2 may drop for a few minutes at a time
    while the work is going on.
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2-COR]
  window: [2026-04-09 22:00, 2026-04-10 02:00]
- id: t12-d-okafor-move
  map: demo
  category: closure
  language: en
  send_time: 2026-04-06 12:00
  subject: "Office move - Daniel Okafor"
  text: |
    Daniel Okafor is moving his upstairs office this Tuesday and Wednesday (7-8 April).
    Boxes and furniture will be stacked inside and in the doorway, so please do not
    try to deliver anything there. His ground-floor office (1B-101) is not affected.
  relevant: true
  hard: [SBc-F2-05]
  soft: []
  window: [2026-04-07 00:00, 2026-04-08 23:59]
- id: t12-d-okafor-end
  map: demo
  category: end
  language: en
  send_time: 2026-04-08 12:10
  subject: "Re: Office move - Daniel Okafor"
  text: |
    Update: the move finished early. Daniel's upstairs office is clear and can be
    accessed again from now on.
  relevant: true
  hard: []
  soft: []
  window: [2026-04-08 12:10, open]
  before: [t12-d-okafor-move]
  lifted: [SBc-F2-05]
- id: t12-d-a-renov
  map: demo
  category: renovation
  language: de
  send_time: 2026-04-09 10:00
  subject: "Renovierung Erdgeschoss, Bereich A"
  text: |
    Von Montag, 13.4., 8:00 Uhr bis Freitag, 17.4., 18:00 Uhr werden die Räume
    1A-101 bis 1A-104 im Erdgeschoss renoviert und sind gesperrt.
    Der Flur im Bereich A, der Waschraum und der Seminarraum 1A-108 bleiben zugänglich.
  relevant: true
  hard: [SBa-F1-01, SBa-F1-02, SBa-F1-03, SBa-F1-04]
  soft: []
  window: [2026-04-13 08:00, 2026-04-17 18:00]
- id: t12-d-c2-wax
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-04-07 10:30
  subject: "二楼C区走廊打蜡"
  text: |
    二楼C区走廊定于4月8日（周三）18:00–21:00 打蜡，期间禁止通行。
    一楼C区走廊不打蜡，正常通行。
  relevant: true
  hard: [SBc-F2-COR]
  soft: []
  window: [2026-04-08 18:00, 2026-04-08 21:00]
- id: t12-d-openhouse
  map: demo
  category: crowd
  language: en
  send_time: 2026-04-08 09:00
  subject: "Open House this Saturday"
  text: |
    Open House this Saturday (11 April), 10:00-16:00! Expect lots of visitors in the
    main hall on the ground floor. Nothing is closed, but please route around the
    main hall where you can, especially with carts.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-04-11 10:00, 2026-04-11 16:00]
- id: t12-d-kitchen-plumbing
  map: demo
  category: maintenance
  language: en
  send_time: 2026-04-07 17:00
  subject: "Plumbing work on Wednesday"
  text: |
    Plumbing work on Wednesday 8 April from 08:00: the ground-floor kitchen (1C-108)
    and the C-sector washroom on the ground floor (1C-104) will be closed until the
    plumbers are finished.
  relevant: true
  hard: [SBc-F1-08, SBc-F1-04]
  soft: []
  window: [2026-04-08 08:00, open]
- id: t12-d-kitchen-partial
  map: demo
  category: end
  language: mixed
  send_time: 2026-04-08 15:30
  subject: "Re: Plumbing work 进度"
  text: |
    Kitchen 1C-108 已经修好了，可以用了 🎉
    1C-104 洗手间还在等一个零件，明天中午 12 点前仍然关闭。
  relevant: true
  hard: [SBc-F1-04]
  soft: []
  window: [2026-04-08 15:30, 2026-04-09 12:00]
  before: [t12-d-kitchen-plumbing]
  lifted: [SBc-F1-08]
- id: t12-d-mensa
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-04-06 10:00
  subject: "Speiseplan KW 15"
  text: |
    Speiseplan der Mensa, KW 15: Mo Spätzle mit Linsen, Di Maultaschen,
    Mi vegetarisches Curry, Do Schnitzel, Fr Fisch. Guten Appetit!
  relevant: false
- id: t12-d-hr
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-04-06 15:00
  subject: "Travel expense claims"
  text: |
    Reminder: travel expense claims for March must be submitted by Friday 10 April.
  relevant: false
- id: t12-d-wlan-c1
  map: demo
  category: network
  language: de
  send_time: 2026-04-08 15:00
  subject: "WLAN-Wartung Bereich C, Erdgeschoss"
  text: |
    WLAN-Wartung im Bereich C im Erdgeschoss: Donnerstag, 9.4., 7:00 bis 9:00 Uhr.
    In dieser Zeit ist das WLAN im gesamten Bereich C (EG) nicht verfügbar.
    Das Obergeschoss ist nicht betroffen.
  relevant: true
  hard: []
  soft: [SBc-F1]
  window: [2026-04-09 07:00, 2026-04-09 09:00]
- id: t12-d-hri-shoot
  map: demo
  category: closure
  language: zh
  send_time: 2026-04-08 11:00
  subject: "二楼人机交互实验室拍摄宣传片"
  text: |
    二楼人机交互实验室 4月9日（周四）14:00–17:00 拍摄宣传片，请勿进入。
  relevant: true
  hard: [SBc-F2-06]
  soft: []
  window: [2026-04-09 14:00, 2026-04-09 17:00]
- id: t12-d-storage
  map: demo
  category: service
  language: mixed
  send_time: 2026-04-06 13:30
  subject: "库房盘点 Inventory check"
  text: |
    库房盘点 Inventory check：2C-208 储藏室 4月7日（周二）全天盘点，禁止进出。
    需要领取耗材的同事请到 1B-103 会议室，10:00–16:00 有人值班发放。
  relevant: true
  hard: [SBc-F2-08]
  soft: []
  window: [2026-04-07 00:00, 2026-04-07 23:59]
- id: t12-d-waschraeume-og
  map: demo
  category: cleaning
  language: de
  send_time: 2026-04-07 18:00
  subject: "Grundreinigung der Waschräume im Obergeschoss"
  text: |
    Grundreinigung aller Waschräume im Obergeschoss am Mittwoch, 8.4., von 6:00 bis
    8:00 Uhr. Die Waschräume sind in dieser Zeit gesperrt.
    Im Erdgeschoss wird nicht gereinigt.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  soft: []
  window: [2026-04-08 06:00, 2026-04-08 08:00]
- id: t12-d-storm
  map: demo
  category: weather
  language: en
  send_time: 2026-04-10 08:10
  subject: "Storm warning (orange) today"
  text: |
    Storm warning (orange) for today, Friday 10 April, 12:00-20:00. The campus
    grounds around the building are closed: do not go outside, no outdoor deliveries.
    Entrances stay unlocked for emergencies only.
  relevant: true
  hard: [outside]
  soft: []
  window: [2026-04-10 12:00, 2026-04-10 20:00]
- id: t12-d-nachbar
  map: demo
  category: foreign
  language: de
  send_time: 2026-04-06 17:00
  subject: "Nachbargebaeude SD: Flur gesperrt"
  text: |
    Im Nachbargebäude SD ist der Flur im 2. OG am Dienstag wegen Bodenarbeiten
    gesperrt. Bitte dort die Treppe Ost benutzen.
  relevant: false
- id: t12-d-embedded-lock
  map: demo
  category: security
  language: zh
  send_time: 2026-04-07 09:00
  subject: "嵌入式系统实验室门禁故障"
  text: |
    二楼 B区嵌入式系统实验室（2B-207）门禁故障，门一直锁着打不开，
    维修预计周五（4月10日）18:00 前完成。期间请勿送件到该实验室。
  relevant: true
  hard: [SBb-F2-07]
  soft: []
  window: [2026-04-07 09:00, 2026-04-10 18:00]
- id: t12-d-flur-a
  map: demo
  category: closure
  language: de
  send_time: 2026-04-06 10:00
  subject: "Sperrung Flure Bereich A"
  text: |
    Am Donnerstag, 9.4., von 8:00 bis 17:00 Uhr sind die Flure im Bereich A gesperrt
    (Erdgeschoss und Obergeschoss), da neue Brandschutztüren eingebaut werden.
  relevant: true
  hard: [SBa-F1-COR, SBa-F2-COR]
  soft: []
  window: [2026-04-09 08:00, 2026-04-09 17:00]
- id: t12-d-flur-a-korr
  map: demo
  category: closure
  language: de
  send_time: 2026-04-08 14:30
  subject: "AW: Sperrung Flure Bereich A"
  text: |
    Kleine Korrektur: Die Brandschutztüren werden nur im Obergeschoss eingebaut.
    Der Flur im Erdgeschoss bleibt am Donnerstag frei. Zeit unverändert.

    > Am Donnerstag, 9.4., von 8:00 bis 17:00 Uhr sind die Flure im Bereich A gesperrt
    > (Erdgeschoss und Obergeschoss), da neue Brandschutztüren eingebaut werden.
  relevant: true
  hard: [SBa-F2-COR]
  soft: []
  window: [2026-04-09 08:00, 2026-04-09 17:00]
  before: [t12-d-flur-a]
  lifted: [SBa-F1-COR]
- id: t12-d-fm-news
  map: demo
  category: renovation
  language: en
  send_time: 2026-04-06 08:00
  subject: "Facilities update - week of 6 April"
  text: |
    Facilities update - week of 6 April
    1. Tuesday 7 April, 20:00-23:00: floor sealing in classroom 1A-108 (ground floor,
       A sector). The classroom is closed during this time.
    2. Lost & found: unclaimed items are now kept at the main hall reception desk -
       pick them up there.
    3. Thursday 9 April: the bike racks outside the main entrance get a new roof.
    4. New coffee beans in the ground-floor kitchen!
  relevant: true
  hard: [SBa-F1-08]
  soft: []
  window: [2026-04-07 20:00, 2026-04-07 23:00]
- id: t12-d-vpn
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-04-08 09:30
  subject: "【信息中心】VPN 客户端升级"
  text: |
    VPN 客户端 4月10日起强制升级至 v5.2，旧版本将无法登录，请提前下载安装。
  relevant: false
- id: t12-d-lueftung-neg
  map: demo
  category: negative
  language: de
  send_time: 2026-04-09 16:00
  subject: "Klarstellung Lueftungswartung"
  text: |
    Zur Klarstellung: Die Lüftungswartung am Samstag findet nur auf dem Dach statt.
    Alle Flure, Büros und Labore sind normal zugänglich, auch der Serverraum.
  relevant: false
- id: t12-d-og-strom
  map: demo
  category: closure
  language: de
  send_time: 2026-04-09 12:00
  subject: "Stromabschaltung im gesamten Obergeschoss"
  text: |
    Stromabschaltung im gesamten Obergeschoss: Samstag, 11.4., 6:00 bis 10:00 Uhr.
    Das ganze Obergeschoss (alle Bereiche A, B und C) ist in dieser Zeit gesperrt;
    die Aufzüge halten dort nicht. Das Erdgeschoss ist nicht betroffen.
  relevant: true
  hard: [SB-F2]
  soft: []
  window: [2026-04-11 06:00, 2026-04-11 10:00]
- id: t12-d-f1-corridors
  map: demo
  category: cleaning
  language: zh
  send_time: 2026-04-10 10:00
  subject: "一楼所有走廊打蜡"
  text: |
    本周日（4月12日）20:00 至下周一（4月13日）凌晨 2:00，一楼所有走廊（A、B、C 三个区）打蜡，禁止通行。
    大厅和二楼不打蜡。
  relevant: true
  hard: [SBa-F1-COR, SBb-F1-COR, SBc-F1-COR]
  soft: []
  window: [2026-04-12 20:00, 2026-04-13 02:00]
- id: t12-d-fahrrad
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-04-07 12:00
  subject: "Neue Fahrradstellplaetze"
  text: |
    Ab nächster Woche gibt es 40 neue Fahrradstellplätze am Parkplatz Nord.
    Bitte keine Fahrräder mehr am Zaun abstellen.
  relevant: false
- id: t12-d-team-meeting
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-04-08 08:30
  subject: "Team meeting moved to 2A-203"
  text: |
    Hi team, this Thursday's 10:00 meeting moves to meeting room 2A-203 upstairs.
    Same agenda, bring your slides.
  relevant: false
# ---------------------------------------------------------------- cad
- id: t12-c-kaishui-e2
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-04-06 09:30
  subject: "E2 电梯厅旁开水间更换热水器"
  text: |
    E2 电梯厅旁边的开水间周二（4月7日）8:00–18:00 更换电热水器，停止供水，施工期间请勿进入。
    B区那边的开水间正常供应开水。
    后勤
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2026-04-07 08:00, 2026-04-07 18:00]
- id: t12-c-kaishui-e2-date
  map: cad
  category: time
  language: zh
  send_time: 2026-04-06 17:20
  subject: "【更正】开水间施工日期"
  text: |
    【更正】E2 电梯厅旁开水间换热水器的时间改为 4月8日（周三）8:00–18:00，周二正常使用。
    施工地点不变。
  relevant: true
  hard: ["-1"]
  soft: []
  window: [2026-04-08 08:00, 2026-04-08 18:00]
  before: [t12-c-kaishui-e2]
- id: t12-c-hall-crowd
  map: cad
  category: crowd
  language: zh
  send_time: 2026-04-08 10:00
  subject: "招生宣讲会散场提醒"
  text: |
    4月9日（周四）14:00–17:00 报告厅（363人）举办招生宣讲会，17:00 散场时大厅人流量很大。
    17:00–17:30 请大家尽量避开大厅，可以走 C区的走道。
  relevant: true
  hard: []
  soft: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-04-09 17:00, 2026-04-09 17:30]
- id: t12-c-wetlab-13
  map: cad
  category: closure
  language: mixed
  send_time: 2026-04-07 16:00
  subject: "E1d-F1-13 wet lab 应急演练"
  text: |
    E1d-F1-13 wet lab（测试实验研究室（湿））明天 4月8日 9:00–11:00 做化学品泄漏应急演练，禁止进入。
    另一间湿实验室 E1d-F1-14 照常开放。
  relevant: true
  hard: ["测试实验研究室（湿） E1d-F1-13"]
  soft: []
  window: [2026-04-08 09:00, 2026-04-08 11:00]
- id: t12-c-drylabs
  map: cad
  category: renovation
  language: zh
  send_time: 2026-04-08 12:00
  subject: "D区干实验室更换通风橱"
  text: |
    D区 E1d-F1-03 至 E1d-F1-06 四间测试实验研究室（干）从 4月9日（周四）8:00 起更换通风橱，
    施工期间禁止入内，完工时间另行通知。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2026-04-09 08:00, open]
- id: t12-c-drylabs-partial
  map: cad
  category: end
  language: mixed
  send_time: 2026-04-10 16:30
  subject: "通风橱 update"
  text: |
    通风橱 update：E1d-F1-03、E1d-F1-04 已装完并验收，可以进了。
    E1d-F1-05 和 06 还要干到明天（周六）中午 12 点，继续禁止入内。
  relevant: true
  hard: ["E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2026-04-10 16:30, 2026-04-11 12:00]
  before: [t12-c-drylabs]
  lifted: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）"]
- id: t12-c-toilets-d
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-04-07 18:00
  subject: "D区卫生间消毒"
  text: |
    D区一楼男、女卫生间 4月8日（周三）7:00–9:00 消毒保洁，暂停使用。
    其他区域的卫生间正常使用。
  relevant: true
  hard: ["男卫生间", "女卫生间"]
  soft: []
  window: [2026-04-08 07:00, 2026-04-08 09:00]
- id: t12-c-e2-wifi
  map: cad
  category: network
  language: mixed
  send_time: 2026-04-08 09:00
  subject: "【IT】E2 微型教室 Wi-Fi 改造"
  text: |
    【IT】E2 微型教室 E2-F1-08 ~ E2-F1-12 Wi-Fi 改造：4月9日 13:00–16:00，期间这几间教室无线网络中断。
    E2 电梯厅和其他微型教室不受影响。
  relevant: true
  hard: []
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室", "E2-F1-11", "E2-F1-12"]
  window: [2026-04-09 13:00, 2026-04-09 16:00]
- id: t12-c-balcony
  map: cad
  category: closure
  language: zh
  send_time: 2026-04-06 14:00
  subject: "阳台封闭"
  text: |
    阳台栏杆松动，即日起封闭，修好之前禁止进入，恢复时间另行通知。
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-04-06 14:00, open]
- id: t12-c-balcony-end
  map: cad
  category: end
  language: zh
  send_time: 2026-04-09 10:00
  subject: "阳台恢复开放"
  text: |
    阳台栏杆已加固完毕并通过安全检查，今天起恢复开放。
  relevant: true
  hard: []
  soft: []
  window: [2026-04-09 10:00, open]
  before: [t12-c-balcony]
  lifted: ["阳台"]
- id: t12-c-exam-c05
  map: cad
  category: closure
  language: zh
  send_time: 2026-04-06 18:00
  subject: "E1c-F1-05 上机考试"
  text: |
    4月7日（周二）14:00–16:00 E1c-F1-05 教学实验室进行上机考试，考试期间禁止无关人员及机器人进入。
    其他教学实验室正常上课。
  relevant: true
  hard: ["E1c-F1-05 教学实验室"]
  soft: []
  window: [2026-04-07 14:00, 2026-04-07 16:00]
- id: t12-c-canteen
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-04-06 11:30
  subject: "一食堂本周特价"
  text: |
    一食堂本周特价：周三红烧肉半价，周五水果免费，欢迎大家光临。
  relevant: false
- id: t12-c-spst
  map: cad
  category: foreign
  language: zh
  send_time: 2026-04-07 08:30
  subject: "物质学院实验楼走廊封闭"
  text: |
    物质科学与技术学院（SPST）实验楼 3 楼走廊通风改造，4月8日至10日封闭，请该楼师生走东侧楼梯。
  relevant: false
- id: t12-c-talk
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-04-07 09:00
  subject: "Distinguished lecture: Robots in the wild"
  text: |
    Distinguished lecture by Prof. Maria Keller, "Robots in the wild",
    Friday 10 April 10:00 in the lecture hall E1a-F1-01. No registration required.
  relevant: false
- id: t12-c-theory-b
  map: cad
  category: closure
  language: zh
  send_time: 2026-04-07 11:00
  subject: "B区理论与计算研究室更换地毯"
  text: |
    B区理论与计算研究室 E1b-F1-07 和 E1b-F1-08 本周四（4月9日）更换地毯，全天禁止入内。
    其余理论与计算研究室不受影响。
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-04-09 00:00, 2026-04-09 23:59]
- id: t12-c-m1528
  map: cad
  category: closure
  language: zh
  send_time: 2026-04-09 14:00
  subject: "通道 M1528 门禁维修"
  text: |
    通道 M1528 门禁维修：4月10日（周五）20:00 至 4月11日（周六）凌晨 2:00，通道锁闭，禁止通行。
  relevant: true
  hard: ["通道 M1528"]
  soft: []
  window: [2026-04-10 20:00, 2026-04-11 02:00]
- id: t12-c-shower
  map: cad
  category: maintenance
  language: mixed
  send_time: 2026-04-06 08:30
  subject: "淋浴间 water heater 故障"
  text: |
    淋浴间 water heater 坏了，维修前暂停使用 until further notice，请勿进入（地面有积水）。
  relevant: true
  hard: ["淋浴"]
  soft: []
  window: [2026-04-06 08:30, open]
- id: t12-c-shower-end
  map: cad
  category: end
  language: en
  send_time: 2026-04-10 09:00
  subject: "Shower room open again"
  text: |
    The water heater in the shower room has been replaced and the floor is dry;
    the shower room is open again.
  relevant: true
  hard: []
  soft: []
  window: [2026-04-10 09:00, open]
  before: [t12-c-shower]
  lifted: ["淋浴"]
- id: t12-c-hall-night
  map: cad
  category: security
  language: zh
  send_time: 2026-04-10 17:00
  subject: "保卫处：夜间安保巡检"
  text: |
    保卫处：4月11日（周六）23:00 至 4月12日（周日）5:00 进行夜间安保巡检，大厅大门关闭，
    期间大厅禁止人员和机器人通行。
  relevant: true
  hard: ["无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  soft: []
  window: [2026-04-11 23:00, 2026-04-12 05:00]
- id: t12-c-fm-items
  map: cad
  category: maintenance
  language: en
  send_time: 2026-04-06 08:00
  subject: "Facility Management - items for this week"
  text: |
    Facility Management - items for this week
    (1) Tuesday 7 April, 09:00-12:00: the small meeting room in D sector (会议室, next
        to the dry labs) gets a new AV system and is closed during the installation.
    (2) Lost and found now lives at the desk in the E2 lift lobby (电梯厅 E2-F1-01).
    (3) Wednesday: new water dispensers in both 开水间 - no interruption.
    (4) Reminder: cycling inside the building is not allowed.
  relevant: true
  hard: ["会议室"]
  soft: []
  window: [2026-04-07 09:00, 2026-04-07 12:00]
- id: t12-c-wechat-glue
  map: cad
  category: cleaning
  language: mixed
  send_time: 2026-04-08 10:40
  subject: "群消息：走道补地胶"
  text: |
    🚧🚧 E1c-F1-07 门口那一小段走道在补地胶
    今天下午 3 点前别走那里哈
    其他走道没问题 👍
    @所有人
  relevant: true
  hard: ["走道 教学实验室"]
  soft: []
  window: [2026-04-08 10:40, 2026-04-08 15:00]
- id: t12-c-e2-hall-floor
  map: cad
  category: renovation
  language: zh
  send_time: 2026-04-08 16:00
  subject: "E2 电梯厅地面翻新"
  text: |
    E2 电梯厅（门厅）地面石材翻新，4月9日（周四）9:00–15:00 封闭，两部客梯在一楼不停靠。
    去 E2 微型教室请走通道 M1528。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-04-09 09:00, 2026-04-09 15:00]
- id: t12-c-hr
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-04-07 13:00
  subject: "HR: health insurance cards"
  text: |
    The new health insurance cards can be collected at the HR office in the
    administration building from 8 April, 9:00-17:00.
  relevant: false
- id: t12-c-neg-water
  map: cad
  category: negative
  language: zh
  send_time: 2026-04-09 09:00
  subject: "说明：周五D区停水范围"
  text: |
    说明：本周五 D区停水只是关闭湿实验室（E1d-F1-13、E1d-F1-14）水龙头的供水，
    实验室和走廊照常开放，不需要绕行。
  relevant: false
- id: t12-c-lockers
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-04-09 18:00
  subject: "快递柜系统升级"
  text: |
    提醒：快递柜（位于大厅东侧和 E2 电梯厅门口）本周六 9:00–11:00 系统升级，暂停取件。
  relevant: false
- id: t12-c-hall-rehearsal
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-04-08 14:00
  subject: "报告厅彩排"
  text: |
    本周四晚上 19:00 报告厅有毕业典礼彩排，只在报告厅内部进行，不影响大厅和走道通行。
  relevant: false
- id: t12-c-d-office-cabling
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-04-09 16:20
  subject: "D区办公室网络布线"
  text: |
    今晚 22:00 到凌晨 2 点，D区 E1d-F1-10、E1d-F1-11、E1d-F1-12 三间办公室重新布网线，
    门开着、地上有线缆，请不要进入。其他办公室不受影响。
  relevant: true
  hard: ["E1d-F1-10 办公室", "E1d-F1-11 办公室", "办公室 E1d-F1-12"]
  soft: []
  window: [2026-04-09 22:00, 2026-04-10 02:00]
