# Blind test16 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
- id: t16-p01
  map: paper
  category: closure
  language: en
  send_time: 2026-07-13 08:40
  subject: "Meeting room 1D-101 unavailable on Tuesday"
  text: |
    Dear colleagues,

    the meeting room 1D-101 on the ground floor of D sector will be closed
    on Tuesday, 14 July, from 09:00 to 17:00 while the new video-conference
    system is installed. Cables will be lying around, so please do not enter.

    Meetings already booked there are moved to the VIP conference room 1B-109.

    Best regards,
    SIST Facility Office
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-07-14 09:00, 2026-07-14 17:00]
- id: t16-p02
  map: paper
  category: time
  language: zh
  send_time: 2026-07-13 16:05
  subject: "【更正】1D-101会议室施工时间调整"
  text: |
    各位老师：

    今天上午通知的1D-101会议室视频会议系统安装，因供应商排期原因，
    改为7月15日（周三）13:00-20:00进行，周二会议室照常使用。
    施工期间请勿进入，谢谢配合！

    学院综合办
  relevant: true
  hard: [E1d-F1-07]
  soft: []
  window: [2026-07-15 13:00, 2026-07-15 20:00]
  before: [t16-p01]
- id: t16-p03
  map: paper
  category: renovation
  language: zh
  send_time: 2026-07-13 10:12
  subject: "D区二楼小房间刷墙"
  text: |
    各位老师同学好～D区二楼 1D-203.B、1D-203.C、1D-203.D、1D-203.E 这四间
    本周三早上8点到周五下午6点翻新刷墙，期间请勿进入，油漆味比较大，
    东西请提前收好🙏 1D-203.A 不刷，正常使用。
  relevant: true
  hard: [E1d-F2-09, E1d-F2-10, E1d-F2-11, E1d-F2-12]
  soft: []
  window: [2026-07-15 08:00, 2026-07-17 18:00]
- id: t16-p04
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-07-13 11:30
  subject: "Reading group moves to 1B-103"
  text: |
    Hi all, small change: this week's SLAM reading group (Thursday 4 pm)
    will be in classroom 1B-103 instead of 1B-101, because 1B-101's
    projector is being picked up by IT for replacement next month.
    Snacks as usual. -- Yiwen
  relevant: false
- id: t16-p05
  map: paper
  category: crowd
  language: mixed
  send_time: 2026-07-14 09:20
  subject: "PhD defense 周四下午 in 1D-201"
  text: |
    【答辩通知 / PhD Defense】
    时间 Time: 7月16日（周四）14:00-17:30
    地点 Venue: 1D-201 meeting room (D区二楼会议室)
    Candidate: Wang Lei, "Topometric maps for multi-floor robot navigation"
    答辩结束后在会议室内有茶歇, expect ~40 people. 欢迎旁听！
  relevant: true
  hard: []
  soft: [E1d-F2-07]
  window: [2026-07-16 14:00, 2026-07-16 17:30]
- id: t16-p06
  map: paper
  category: security
  language: en
  send_time: 2026-07-14 17:45
  subject: "Mars Lab access restricted Wed-Fri"
  text: |
    Due to the new access-control readers being commissioned, the Mars Lab
    (1D-105) will be badge-only and closed to visitors, couriers and
    delivery robots from Wednesday 15 July 08:00 until Friday 17 July 20:00.
    Parcels for the lab: please leave them with Prof. Schwertfeger's office
    1D-103.A next door.
  relevant: true
  hard: [E1d-F1-13]
  soft: []
  window: [2026-07-15 08:00, 2026-07-17 20:00]
- id: t16-p07
  map: paper
  category: network
  language: de
  send_time: 2026-07-14 12:00
  subject: "WLAN-Arbeiten im C-Bereich, Erdgeschoss"
  text: |
    Liebe Kolleginnen und Kollegen,

    am Donnerstag, den 16.07., werden zwischen 10:00 und 12:00 Uhr die
    WLAN-Access-Points im Hauptflur des C-Bereichs (EG) sowie in der
    Eingangshalle im Erdgeschoss getauscht. In dieser Zeit ist dort mit
    Verbindungsabbrüchen zu rechnen. Die Eingangshalle im 2. OG ist nicht
    betroffen.

    Viele Grüße
    IT-Service
  relevant: true
  hard: []
  soft: [E1c-F1-COR-01, E1-F1-COR-01]
  window: [2026-07-16 10:00, 2026-07-16 12:00]
- id: t16-p08
  map: paper
  category: vertical
  language: zh
  send_time: 2026-07-13 18:30
  subject: "B区电梯E1-P2维保停运"
  text: |
    通知：B区电梯 E1-P2 将于7月14日（周二）全天进行年度维保，停止运行。
    上下楼请走B区楼梯 E1-ST-05 或使用大厅电梯。给大家带来不便，敬请谅解。
    ——物业服务中心
  relevant: true
  hard: [E1-P2]
  soft: []
  window: [2026-07-14 00:00, 2026-07-14 23:59]
- id: t16-p09
  map: paper
  category: end
  language: en
  send_time: 2026-07-14 16:30
  subject: "E1-P2 back in service"
  text: |
    Good news: the maintenance of lift E1-P2 (B sector) finished earlier than
    planned. The lift is back in normal operation as of now.
    Property Management
  relevant: true
  before: [t16-p08]
  lifted: [E1-P2]
- id: t16-p10
  map: paper
  category: cleaning
  language: mixed
  send_time: 2026-07-15 15:10
  subject: "【保洁】1F lobby floor waxing tonight"
  text: |
    【保洁通知 Cleaning notice】
    今晚 tonight 20:00-23:00 一楼大厅 1F lobby 地面打蜡 floor waxing，
    期间禁止通行 no walking through, 请从侧门进出。
    二楼大厅 2F lobby 不受影响 / not included.
  relevant: true
  hard: [E1-F1-COR-01]
  soft: []
  window: [2026-07-15 20:00, 2026-07-15 23:00]
- id: t16-p11
  map: paper
  category: irrelevant
  language: zh
  send_time: 2026-07-15 12:47
  subject: "失物招领"
  text: |
    在1A-106机器人实训室门口捡到一张校园卡，姓名：李*涵，
    已交到一楼大厅前台，请失主尽快领取～
  relevant: false
- id: t16-p12
  map: paper
  category: foreign
  language: en
  send_time: 2026-07-13 09:05
  subject: "SLST building: ground-floor corridor closed"
  text: |
    To all SLST staff: the ground-floor corridor of the SLST building
    (School of Life Science and Technology), wing B, will be closed on
    Wednesday 15 July for epoxy floor coating. Please use wing A.
    This notice concerns the SLST building only.
  relevant: false
- id: t16-p13
  map: paper
  category: weather
  language: zh
  send_time: 2026-07-16 17:00
  subject: "台风“海鸥”防御通知"
  text: |
    各位师生：
    根据气象部门预报，台风“海鸥”将于明天（7月17日）起影响我市。
    自7月17日零时起，学院室外区域一律关闭，请勿在室外逗留，
    直至另行通知。请关好门窗，收好室外物品。
    学院安全办公室
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-07-17 00:00, open]
- id: t16-p14
  map: paper
  category: end
  language: mixed
  send_time: 2026-07-19 07:30
  subject: "台风警报解除 / Typhoon warning lifted"
  text: |
    台风“海鸥”已过境，预警解除。室外区域恢复开放。
    The typhoon warning has been lifted; outdoor areas are open again.
    Please watch out for fallen branches. 注意安全！
  relevant: true
  before: [t16-p13]
  lifted: [outdoor]
- id: t16-p15
  map: paper
  category: negative
  language: en
  send_time: 2026-07-15 10:00
  subject: "Clarification: fire alarm test is NOT in SIST"
  text: |
    Several of you asked about Thursday's fire alarm test. It takes place in
    the SPST building only. The SIST building, including the 1F lobby and
    all lifts, is NOT affected and operates normally.
  relevant: false
- id: t16-p16
  map: paper
  category: maintenance
  language: de
  send_time: 2026-07-13 14:22
  subject: "Wartung der Klimaanlage 1B-104 und 1B-106"
  text: |
    Hallo zusammen,

    die Klimageräte in den Räumen 1B-104 und 1B-106 (Büro Fujing Xie)
    werden am Mittwoch, 15.07., von 9 bis 15 Uhr gewartet. Die Räume
    bitte in dieser Zeit nicht betreten. Ausweichmöglichkeit: 1B-108.

    Gruß, Haustechnik
  relevant: true
  hard: [E1b-F1-03, E1b-F1-04]
  soft: []
  window: [2026-07-15 09:00, 2026-07-15 15:00]
- id: t16-p17
  map: paper
  category: service
  language: en
  send_time: 2026-07-16 18:00
  subject: "Catering trolleys in B sector main corridor"
  text: |
    For tomorrow's industry luncheon, the caterer will park food trolleys
    along the B sector main corridor on the ground floor from 11:00 to
    13:00 on Friday 17 July. The corridor stays passable but will be
    narrow -- please avoid it if you can.
  relevant: true
  hard: []
  soft: [E1b-F1-COR-01]
  window: [2026-07-17 11:00, 2026-07-17 13:00]
- id: t16-p18
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2026-07-13 07:55
  subject: "本周食堂菜单 Menu of the week"
  text: |
    本周一食堂 Canteen 1 menu:
    周一 Mon：红烧肉 braised pork / 番茄炒蛋
    周二 Tue：宫保鸡丁 Kung Pao chicken
    周三 Wed：素食日 vegetarian day
    Lunch boxes pre-ordered by SIST staff can be picked up at the 1F lobby
    front desk 11:30-12:30. 祝用餐愉快！
  relevant: false
- id: t16-p19
  map: paper
  category: crowd
  language: zh
  send_time: 2026-07-13 07:50
  subject: "期末考试考场安排"
  text: |
    【考试通知】今天（7月13日，周一）9:00-11:00《数字电路》期末考试，
    考场：1B-201、1B-203、1B-205。
    考试期间非考生禁止进入考场，B区二楼走廊请勿大声喧哗。
    1B-207 不作考场，正常上课。
  relevant: true
  hard: [E1b-F2-08, E1b-F2-09, E1b-F2-10]
  soft: []
  window: [2026-07-13 09:00, 2026-07-13 11:00]
- id: t16-p20
  map: paper
  category: renovation
  language: en
  send_time: 2026-07-14 08:00
  subject: "SIST Weekly #28"
  text: |
    SIST WEEKLY -- issue 28

    1. New coffee machine: a new bean-to-cup machine has been installed in
       the 2F lobby. Cups are free for the first week.
    2. Lab refurbishment: from Wednesday 15 July, rooms 1A-109 and 1A-111
       on the ground floor are closed for refurbishment until further
       notice. Students using these rooms please move to 1A-107.
    3. Seminar: Friday 10:00 in 1D-101, "Semantic maps for service robots".
    4. Reminder: submit your travel reimbursements by 31 July.
  relevant: true
  hard: [E1c-F1-05, E1c-F1-06]
  soft: []
  window: [2026-07-15 00:00, open]
- id: t16-p21
  map: paper
  category: maintenance
  language: zh
  send_time: 2026-07-14 10:40
  subject: "D区一楼主走廊地面维修"
  text: |
    各位：D区一楼主走廊部分地砖松动，定于7月16日（周四）13:00-17:00维修，
    维修期间走廊封闭，请绕行C区。
    物业
  relevant: true
  hard: [E1d-F1-COR-01]
  soft: []
  window: [2026-07-16 13:00, 2026-07-16 17:00]
- id: t16-p22
  map: paper
  category: negative
  language: mixed
  send_time: 2026-07-15 16:20
  subject: "Re: D区一楼主走廊地面维修 -- cancelled"
  text: |
    各位，原定周四的走廊维修取消了 (cancelled)，地砖昨晚已经临时处理好了，
    D区一楼主走廊正常通行 as usual. Sorry for the confusion!

    > 各位：D区一楼主走廊部分地砖松动，定于7月16日（周四）13:00-17:00维修，
    > 维修期间走廊封闭，请绕行C区。
  relevant: true
  before: [t16-p21]
  lifted: [E1d-F1-COR-01]
- id: t16-p23
  map: paper
  category: security
  language: en
  send_time: 2026-07-16 09:30
  subject: "Delegation visit Friday -- restricted areas"
  text: |
    Dear all,
    a government delegation will visit SIST on Friday 17 July. From 14:00 to
    16:00 the VIP conference room 1B-109 and the B sector main corridor on
    the ground floor are restricted to accredited persons only. The guests
    will arrive through the main lobby, which stays open.
    Thank you for your understanding.
    Dean's Office
  relevant: true
  hard: [E1b-F1-12, E1b-F1-COR-01]
  soft: []
  window: [2026-07-17 14:00, 2026-07-17 16:00]
- id: t16-p24
  map: paper
  category: irrelevant
  language: de
  send_time: 2026-07-16 13:02
  subject: "Regenschirm vergessen?"
  text: |
    Hi, im Büro von Tom Kneip (1B-112) steht seit Montag ein schwarzer
    Regenschirm, der niemandem gehört. Wer ihn vermisst, bitte einfach
    bei ihm abholen. LG Anna
  relevant: false
- id: t16-p25
  map: paper
  category: network
  language: zh
  send_time: 2026-07-16 20:15
  subject: "网络中心：E1楼二层B区交换机升级"
  text: |
    网络信息中心通知：
    7月18日（周六）10:00-18:00 对信息学院E1楼二层B区的核心交换机进行升级，
    期间该区域有线及无线网络将中断。一层及其他区域不受影响。
  relevant: true
  hard: []
  soft: [E1b-F2]
  window: [2026-07-18 10:00, 2026-07-18 18:00]
- id: t16-p26
  map: paper
  category: closure
  language: mixed
  send_time: 2026-07-13 21:10
  subject: "明天D区二楼封闭"
  text: |
    @所有人 明天 (Tue 14 July) D区二楼全部封闭一整天，fire sprinkler test 消防喷淋测试，
    东西今晚带走哦。一楼D区 not affected，照常。
  relevant: true
  hard: [E1d-F2]
  soft: []
  window: [2026-07-14 00:00, 2026-07-14 23:59]
- id: t16-p27
  map: paper
  category: foreign
  language: zh
  send_time: 2026-07-14 14:30
  subject: "物质学院1D-101会议室暂停使用"
  text: |
    物质科学与技术学院（SPST）各位老师：
    本院大楼1D-101会议室因漏水，7月15日（周三）暂停使用，
    预约会议请改到1D-203。本通知仅适用于物质学院大楼。
  relevant: false
- id: t16-p28
  map: paper
  category: end
  language: en
  send_time: 2026-07-16 09:00
  subject: "Lab refurbishment update: 1A-109 reopened"
  text: |
    Quick update on the refurbishment announced in SIST Weekly #28:
    room 1A-109 is finished and reopened as of this morning.
    Room 1A-111 remains closed until Friday 17 July, 18:00.
  relevant: true
  before: [t16-p20]
  lifted: [E1c-F1-05]
  hard: [E1c-F1-06]
  soft: []
  window: [2026-07-16 09:00, 2026-07-17 18:00]
- id: t16-p29
  map: paper
  category: irrelevant
  language: en
  send_time: 2026-07-17 11:15
  subject: "Your parcels are at the front desk"
  text: |
    Hi, the courier dropped a big batch of parcels today. Everything addressed
    to D sector (Mars Lab, 1D-103.x offices) is waiting at the 1F lobby
    front desk. Please pick them up before 18:00. Thanks!
  relevant: false
- id: t16-p30
  map: paper
  category: vertical
  language: de
  send_time: 2026-07-15 08:10
  subject: "Treppenhaus E1-ST-01 am Samstag gesperrt"
  text: |
    Liebe alle,
    das Treppenhaus E1-ST-01 wird am Samstag, 18.07., frisch gestrichen und
    ist deshalb von 8 bis 16 Uhr auf beiden Etagen gesperrt. Bitte die
    Aufzüge oder die anderen Treppenhäuser benutzen.
  relevant: true
  hard: [E1-ST-01]
  soft: []
  window: [2026-07-18 08:00, 2026-07-18 16:00]
- id: t16-u01
  map: utm
  category: maintenance
  language: zh
  send_time: 2026-07-13 09:30
  subject: "C区一楼电路检修"
  text: |
    各位老师同学：
    因配电箱更换，7月16日（周四）8:30-17:30 C区一楼 1A-104、1A-106（机器人实训室）、
    1A-108 三间停电检修，检修期间房间关闭，请勿进入。
    其他房间供电正常。
    后勤保障处
  relevant: true
  hard: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
  soft: []
  window: [2026-07-16 08:30, 2026-07-16 17:30]
- id: t16-u02
  map: utm
  category: irrelevant
  language: en
  send_time: 2026-07-14 14:50
  subject: "cake!!"
  text: |
    hey guys, there's leftover birthday cake in the Mars Lab (1D-105), come
    grab a piece before it's gone :)
  relevant: false
- id: t16-u03
  map: utm
  category: vertical
  language: mixed
  send_time: 2026-07-14 11:00
  subject: "大厅电梯年检 Lobby lifts inspection"
  text: |
    Dear all / 各位：
    Lobby lifts E1-P1 and E1-S1 will be 停用 on Wed 15 July 13:00-15:00 for the
    annual inspection 年检. 请使用D区电梯 E2-P3 / E2-P4 or the stairs.
    Sorry for the inconvenience.
  relevant: true
  hard: [E1-P1, E1-S1]
  soft: []
  window: [2026-07-15 13:00, 2026-07-15 15:00]
- id: t16-u04
  map: utm
  category: foreign
  language: de
  send_time: 2026-07-15 07:45
  subject: "Kantine 2 heute geschlossen"
  text: |
    Info für alle: Die Kantine 2 im Studentenzentrum bleibt heute wegen eines
    Wasserrohrbruchs geschlossen. Kantine 1 hat normal geöffnet.
  relevant: false
- id: t16-u05
  map: utm
  category: cleaning
  language: zh
  send_time: 2026-07-14 08:20
  subject: "B区二楼主走廊拖地"
  text: |
    保洁提醒：今天（周二）下午2点到4点，B区二楼主走廊全面清洗拖地，
    地面湿滑，请尽量绕行，注意安全！
  relevant: true
  hard: []
  soft: [E1b-F2-COR-01]
  window: [2026-07-14 14:00, 2026-07-14 16:00]
- id: t16-u06
  map: utm
  category: crowd
  language: en
  send_time: 2026-07-15 17:20
  subject: "Robotics summer camp visit tomorrow morning"
  text: |
    Heads-up: about 60 high-school students from the robotics summer camp will
    visit us tomorrow, Thursday 16 July, 9:00-12:00. They will gather in the
    1F lobby and do hands-on sessions in the robotics training lab (1A-106).
    Expect crowds in both places.
  relevant: true
  hard: []
  soft: [E1-F1-COR-01, E1c-F1-08]
  window: [2026-07-16 09:00, 2026-07-16 12:00]
- id: t16-u07
  map: utm
  category: negative
  language: zh
  send_time: 2026-07-15 09:10
  subject: "关于停水的说明"
  text: |
    澄清一下：昨天群里转发的停水通知只涉及学生宿舍5号楼和6号楼，
    E1楼各层卫生间、淋浴间都正常使用，不受影响。
  relevant: false
- id: t16-u08
  map: utm
  category: network
  language: en
  send_time: 2026-07-16 15:40
  subject: "Wi-Fi AP replacement in 1D-103.A-E"
  text: |
    IT will replace the Wi-Fi access points in offices 1D-103.A, 1D-103.B,
    1D-103.C, 1D-103.D and 1D-103.E on Friday 17 July, 09:00-11:30.
    There will be no wireless network in these rooms during the works.
    Wired ports keep working.
  relevant: true
  hard: []
  soft: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2026-07-17 09:00, 2026-07-17 11:30]
- id: t16-u09
  map: utm
  category: end
  language: zh
  send_time: 2026-07-16 14:05
  subject: "C区一楼检修提前完成"
  text: |
    各位：C区一楼配电箱更换已提前完成，1A-104、1A-106、1A-108 已恢复供电，
    房间即刻恢复开放。感谢配合！
  relevant: true
  before: [t16-u01]
  lifted: [E1c-F1-07, E1c-F1-08, E1c-F1-09]
- id: t16-u10
  map: utm
  category: security
  language: mixed
  send_time: 2026-07-17 10:25
  subject: "紧急 Urgent: suspicious package"
  text: |
    URGENT 紧急通知：A suspicious package was found in staircase E1-ST-03.
    保卫处已封锁该楼梯间以及C区一楼主走廊 (C sector main corridor, 1F)，
    until further notice 直至另行通知. 请勿靠近！
  relevant: true
  hard: [E1-ST-03, E1c-F1-COR-01]
  soft: []
  window: [2026-07-17 10:25, open]
- id: t16-u11
  map: utm
  category: end
  language: en
  send_time: 2026-07-17 12:40
  subject: "All clear -- E1-ST-03 reopened"
  text: |
    All clear. The package turned out to be a forgotten lab delivery.
    Staircase E1-ST-03 and the C sector main corridor on the ground floor
    are open again. Thanks for your patience. -- Campus Security
  relevant: true
  before: [t16-u10]
  lifted: [E1-ST-03, E1c-F1-COR-01]
- id: t16-u12
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2026-07-13 12:00
  subject: "SIST 周报 Weekly digest"
  text: |
    本周要闻 This week:
    - 欢迎新同学 Welcome to our 8 new PhD students!
    - Jiajie Zhang 的办公室仍在 1B-110，电话换了新号码 ext. 6612。
    - 1D-201 会议室可以在线预约了 (booking system link in the intranet).
    - 下周五 deadline for the summer poster abstracts.
  relevant: false
- id: t16-u13
  map: utm
  category: renovation
  language: de
  send_time: 2026-07-13 15:00
  subject: "Renovierung Büros 1B-206 und 1B-212"
  text: |
    Sehr geehrte Damen und Herren,

    in der Woche vom 20. bis 24. Juli werden die Büros 1B-206 (Fujing Xie)
    und 1B-212 (Tom Kneip) im 2. Obergeschoss renoviert (Boden und Wände),
    jeweils montags bis freitags von 8 bis 18 Uhr. Die Räume sind in dieser
    Zeit nicht zugänglich.

    Mit freundlichen Grüßen
    Gebäudemanagement
  relevant: true
  hard: [E1b-F2-04, E1b-F2-07]
  soft: []
  window: [2026-07-20 08:00, 2026-07-24 18:00]
- id: t16-u14
  map: utm
  category: time
  language: en
  send_time: 2026-07-17 09:45
  subject: "Postponed: renovation of 1B-206 / 1B-212"
  text: |
    Update on the office renovation: the contractor is delayed, so the works
    in 1B-206 and 1B-212 are postponed by one week to 27-31 July, again
    8:00-18:00. Next week both offices can be used as normal.
  relevant: true
  hard: [E1b-F2-04, E1b-F2-07]
  soft: []
  window: [2026-07-27 08:00, 2026-07-31 18:00]
  before: [t16-u13]
- id: t16-u15
  map: utm
  category: service
  language: zh
  send_time: 2026-07-14 16:30
  subject: "D区二楼饮水机更换"
  text: |
    明天（周三）上午9:00-11:00 供应商来更换D区二楼的饮水机，
    D区二楼各条走廊都会有推车和桶装水临时堆放，大家尽量避开，谢谢～
  relevant: true
  hard: []
  soft: [E1d-F2-COR-01, E1d-F2-COR-02, E1d-F2-COR-03]
  window: [2026-07-15 09:00, 2026-07-15 11:00]
- id: t16-u16
  map: utm
  category: weather
  language: en
  send_time: 2026-07-18 06:50
  subject: "Heavy rain: outdoor paths flooded"
  text: |
    Due to the overnight rainstorm the paths around the building are
    flooded. All outdoor areas are closed today until 18:00. Please enter
    and leave the building through the underground garage.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-07-18 06:50, 2026-07-18 18:00]
- id: t16-u17
  map: utm
  category: foreign
  language: zh
  send_time: 2026-07-16 10:00
  subject: "生命学院B楼电梯维修"
  text: |
    生命科学与技术学院B楼1号电梯7月17日维修停运一天，请B楼师生走楼梯。
    信息学院大楼电梯不受影响。
  relevant: false
- id: t16-u18
  map: utm
  category: crowd
  language: zh
  send_time: 2026-07-16 11:00
  subject: "本周六招生咨询日"
  text: |
    【招生咨询日】7月18日（周六）9:00-16:00 学院在一楼大厅设咨询台，
    预计接待考生及家长三百余人，大厅人流较大，请各位老师同学错峰通行。
    二楼大厅没有活动。
  relevant: true
  hard: []
  soft: [E1-F1-COR-01]
  window: [2026-07-18 09:00, 2026-07-18 16:00]
- id: t16-u19
  map: utm
  category: negative
  language: en
  send_time: 2026-07-17 14:10
  subject: "Correction: Sunday power cut is NOT in our building"
  text: |
    Correction to the mail forwarded this morning: the power cut on Sunday
    19 July affects the SPST and SLST buildings only. The SIST building is
    NOT affected -- all rooms, lifts and corridors stay in normal use.
  relevant: false
- id: t16-u20
  map: utm
  category: irrelevant
  language: de
  send_time: 2026-07-15 13:30
  subject: "Kolloquium am Freitag"
  text: |
    Einladung zum Institutskolloquium: Freitag, 17.07., 10:00 Uhr im
    Besprechungsraum 1D-201. Vortrag: "Lebenslanges Lernen für mobile
    Roboter". Kaffee und Kekse gibt es ab 9:45 Uhr. Alle sind willkommen!
  relevant: false
- id: t16-d01
  map: demo
  category: closure
  language: de
  send_time: 2026-07-13 07:40
  subject: "Besprechungsraum 1A-103 heute gesperrt"
  text: |
    Guten Morgen,
    wegen eines Wasserschadens ist der Besprechungsraum 1A-103 heute,
    Montag 13.07., ganztägig gesperrt. Termine bitte in den Raum 1B-103
    verlegen.
    Danke, Hausverwaltung
  relevant: true
  hard: [SBa-F1-03]
  soft: []
  window: [2026-07-13 00:00, 2026-07-13 23:59]
- id: t16-d02
  map: demo
  category: end
  language: de
  send_time: 2026-07-13 15:20
  subject: "AW: Besprechungsraum 1A-103 heute gesperrt"
  text: |
    Update: Der Wasserschaden ist behoben, der Raum ist getrocknet.
    1A-103 kann ab sofort wieder genutzt werden.

    > wegen eines Wasserschadens ist der Besprechungsraum 1A-103 heute,
    > Montag 13.07., ganztägig gesperrt.
  relevant: true
  before: [t16-d01]
  lifted: [SBa-F1-03]
- id: t16-d03
  map: demo
  category: vertical
  language: en
  send_time: 2026-07-13 17:00
  subject: "Elevator 1 out of service Tuesday morning"
  text: |
    Elevator 1 (SB-E1) will be out of service on both floors on Tuesday
    14 July from 08:00 to 12:00 for a brake inspection. Elevator 2 runs
    normally. Thank you for your patience.
  relevant: true
  hard: [SB-E1-F1, SB-E1-F2]
  soft: []
  window: [2026-07-14 08:00, 2026-07-14 12:00]
- id: t16-d04
  map: demo
  category: network
  language: de
  send_time: 2026-07-14 10:30
  subject: "Netzwerkwartung B-Bereich 2. OG"
  text: |
    Hallo zusammen,

    am Mittwoch, 15.07., von 18:00 bis 22:00 Uhr tauschen wir die Switches
    im Serverraum 2B-290. In dieser Zeit ist das Netzwerk (LAN und WLAN)
    im gesamten B-Bereich im 2. OG gestört. Den Serverraum selbst darf
    während der Arbeiten nur das IT-Team betreten.

    Viele Grüße, eure IT
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2]
  window: [2026-07-15 18:00, 2026-07-15 22:00]
- id: t16-d05
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-07-14 16:45
  subject: "Kitchen etiquette"
  text: |
    Friendly reminder: please don't leave your dirty dishes in the sink of
    the kitchen (1C-108). The dishwasher is there for a reason :)
    Also, whoever owns the blue lunchbox in the fridge -- it's growing.
  relevant: false
- id: t16-d06
  map: demo
  category: cleaning
  language: mixed
  send_time: 2026-07-15 12:00
  subject: "厨房 deep cleaning 周四"
  text: |
    各位，厨房 kitchen 1C-108 周四 (16 July) 14:00-18:00 deep cleaning，
    期间 closed，冰箱里的东西请提前拿走～ 咖啡去 main hall 那台机器买吧。
  relevant: true
  hard: [SBc-F1-08]
  soft: []
  window: [2026-07-16 14:00, 2026-07-16 18:00]
- id: t16-d07
  map: demo
  category: crowd
  language: en
  send_time: 2026-07-14 09:00
  subject: "Summer school poster session"
  text: |
    Dear all,
    the poster session of our robotics summer school takes place in the
    main hall (1B-100) on Friday 17 July, 13:00-17:00. We expect around
    150 participants, so the hall will be very crowded.
    Everyone is welcome to drop by!
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-07-17 13:00, 2026-07-17 17:00]
- id: t16-d08
  map: demo
  category: foreign
  language: de
  send_time: 2026-07-14 08:15
  subject: "Hörsaal 1 im MI-Gebäude gesperrt"
  text: |
    Liebe Studierende,
    der Hörsaal 1 im Mathematik/Informatik-Gebäude ist diese Woche wegen
    Bauarbeiten gesperrt. Die Vorlesungen finden im Hörsaal 2 statt.
    Unser Gebäude ist davon nicht betroffen.
  relevant: false
- id: t16-d09
  map: demo
  category: renovation
  language: de
  send_time: 2026-07-13 11:00
  subject: "Umbau Robotik- und CV-Labor"
  text: |
    Liebe Kolleginnen und Kollegen,

    vom 15.07. bis 17.07., jeweils 7:00-17:00 Uhr, werden das Robotiklabor
    (1C-102) und das Computer-Vision-Labor (1C-106) im EG umgebaut
    (neue Labortische, Elektroinstallation). Zutritt nur für die
    Handwerker. Das Büro von Elif Yilmaz (1C-105) dazwischen ist normal
    erreichbar.
  relevant: true
  hard: [SBc-F1-02, SBc-F1-06]
  soft: []
  window: [2026-07-15 07:00, 2026-07-17 17:00]
- id: t16-d10
  map: demo
  category: security
  language: zh
  send_time: 2026-07-13 19:00
  subject: "服务器机房门禁更换"
  text: |
    安全通知：一楼服务器机房 1B-190 明天（7月14日）起更换门禁系统，
    机房只限IT人员刷卡进入，其他人员和机器人一律不得进入，直至另行通知。
  relevant: true
  hard: [SBb-F1-UT]
  soft: []
  window: [2026-07-14 00:00, open]
- id: t16-d11
  map: demo
  category: negative
  language: en
  send_time: 2026-07-15 09:40
  subject: "Washrooms are open"
  text: |
    To clear up the confusion: the water outage notice that went around
    yesterday was for the chemistry building. All washrooms in our
    building, e.g. 2B-205 and 1C-104, are open and working as usual.
  relevant: false
- id: t16-d12
  map: demo
  category: maintenance
  language: mixed
  send_time: 2026-07-15 17:30
  subject: "C区二楼走廊换灯"
  text: |
    明天 Thursday 16 July 9:00-12:00 C区二楼走廊 (C sector main corridor, 2F)
    更换天花板灯 ceiling lights，地上有梯子 ladders，请绕行 please take another route.
  relevant: true
  hard: [SBc-F2-COR]
  soft: []
  window: [2026-07-16 09:00, 2026-07-16 12:00]
- id: t16-d13
  map: demo
  category: irrelevant
  language: de
  send_time: 2026-07-13 10:00
  subject: "Vortrag Dr. Haddad"
  text: |
    Hallo zusammen, am Dienstag um 16 Uhr hält Dr. Omar Haddad im
    Besprechungsraum 2A-203 einen kurzen Vortrag über sein Sabbatical in
    Japan. Kommt gerne vorbei!
  relevant: false
- id: t16-d14
  map: demo
  category: service
  language: en
  send_time: 2026-07-14 13:10
  subject: "Movers on floor 2, B sector, Wednesday"
  text: |
    Lena Hoffmann is moving into her new second office 2B-206. The movers
    will carry furniture through the B sector corridor on floor 2 on
    Wednesday 15 July, 10:00-12:00. Please avoid the corridor and the
    office during that time if possible. Her office 1A-101 is not affected.
  relevant: true
  hard: []
  soft: [SBb-F2-06, SBb-F2-COR]
  window: [2026-07-15 10:00, 2026-07-15 12:00]
- id: t16-d15
  map: demo
  category: time
  language: de
  send_time: 2026-07-16 08:30
  subject: "Postersession verschoben"
  text: |
    Achtung, Terminänderung: Die Postersession der Sommerschule in der
    Eingangshalle (1B-100) beginnt am Freitag erst um 15:00 Uhr und dauert
    bis 19:00 Uhr.
  relevant: true
  hard: []
  soft: [SB-F1-LOBBY]
  window: [2026-07-17 15:00, 2026-07-17 19:00]
  before: [t16-d07]
- id: t16-d16
  map: demo
  category: weather
  language: en
  send_time: 2026-07-17 16:00
  subject: "Storm warning for the weekend"
  text: |
    The weather service has issued a severe storm warning. The campus
    grounds around the building are closed from Saturday 18 July 12:00
    until Sunday 19 July 08:00. Please stay inside and keep windows closed.
  relevant: true
  hard: [outdoor]
  soft: []
  window: [2026-07-18 12:00, 2026-07-19 08:00]
- id: t16-d17
  map: demo
  category: vertical
  language: zh
  send_time: 2026-07-15 14:00
  subject: "A区楼梯刷漆"
  text: |
    通知：A区楼梯（一楼和二楼）7月16日（周四）8:00-17:00 刷漆封闭，
    请走C区楼梯或乘电梯。C区楼梯正常开放。
  relevant: true
  hard: [SB-STA-F1, SB-STA-F2]
  soft: []
  window: [2026-07-16 08:00, 2026-07-16 17:00]
- id: t16-d18
  map: demo
  category: foreign
  language: en
  send_time: 2026-07-16 12:30
  subject: "Building 5 lift outage"
  text: |
    FYI: both elevators in Building 5 (physics) are out of order until
    Monday. If you have meetings over there, use the stairs. Our own
    elevators work fine.
  relevant: false
- id: t16-d19
  map: demo
  category: irrelevant
  language: zh
  send_time: 2026-07-16 17:40
  subject: "失物招领：耳机"
  text: |
    在二楼嵌入式系统实验室（2B-207）桌上捡到一副白色无线耳机，
    已放在 Aisha Bello 老师办公室 2B-201，失主请去认领。
  relevant: false
- id: t16-d20
  map: demo
  category: end
  language: mixed
  send_time: 2026-07-16 16:00
  subject: "Lab renovation update 实验室施工进度"
  text: |
    Update: 机器人实验室 Robotics lab 1C-102 已完工，reopens now，可以正常使用了。
    Computer vision lab 1C-106 继续施工 until Friday 17.07 17:00，请勿进入。
  relevant: true
  before: [t16-d09]
  lifted: [SBc-F1-02]
  hard: [SBc-F1-06]
  soft: []
  window: [2026-07-16 16:00, 2026-07-17 17:00]
- id: t16-d21
  map: demo
  category: crowd
  language: de
  send_time: 2026-07-13 08:05
  subject: "Klausur heute im Raum 2A-208"
  text: |
    Heute, Montag 13.07., findet von 10 bis 12 Uhr die Klausur
    "Robotik II" im Klassenraum 2A-208 statt. Der Prüfungsraum darf
    während der Klausur nicht betreten werden. Im Flur davor bitte leise
    sein.
  relevant: true
  hard: [SBa-F2-08]
  soft: []
  window: [2026-07-13 10:00, 2026-07-13 12:00]
- id: t16-d22
  map: demo
  category: closure
  language: en
  send_time: 2026-07-15 11:20
  subject: "Floor 2, A sector closed on Sunday"
  text: |
    Dear all,
    because of electrical works, the whole A sector on floor 2 (offices
    2A-201 to 2A-207, meeting room 2A-203, classroom 2A-208 and the
    corridor) will be closed on Sunday 19 July from 07:00 to 19:00.
    Floor 1 is not affected.
    Facility Management
  relevant: true
  hard: [SBa-F2]
  soft: []
  window: [2026-07-19 07:00, 2026-07-19 19:00]
- id: t16-d23
  map: demo
  category: irrelevant
  language: en
  send_time: 2026-07-17 08:00
  subject: "SB Newsletter -- July"
  text: |
    SB NEWSLETTER, July edition
    * Welcome: Ivan Petrov joined us as a postdoc, office 2A-207.
    * Lab news: the human-robot interaction lab (2C-206) received its new
      mobile manipulator.
    * Kitchen: new coffee beans in 1C-108, donated by Marco Bianchi.
    * Sports: the table-tennis tournament sign-up sheet hangs next to the
      main hall entrance.
  relevant: false
- id: t16-d24
  map: demo
  category: negative
  language: de
  send_time: 2026-07-17 13:00
  subject: "Elektroarbeiten am Sonntag entfallen"
  text: |
    Liebe alle,
    die für Sonntag angekündigten Elektroarbeiten im A-Bereich des 2. OG
    entfallen. Alle Räume dort sind am Sonntag wie gewohnt zugänglich.
    Ein neuer Termin wird rechtzeitig bekannt gegeben.
  relevant: true
  before: [t16-d22]
  lifted: [SBa-F2]
- id: t16-d25
  map: demo
  category: network
  language: zh
  send_time: 2026-07-16 19:30
  subject: "网络实验室压力测试"
  text: |
    各位好，网络实验室（2C-202）明天（周五）14:00-18:00 做无线网络压力测试，
    C区二楼的 Wi-Fi 可能不稳定，有需要的话请用有线网络。
  relevant: true
  hard: []
  soft: [SBc-F2]
  window: [2026-07-17 14:00, 2026-07-17 18:00]
- id: t16-c01
  map: cad
  category: closure
  language: zh
  send_time: 2026-07-13 09:00
  subject: "报告厅7月15日闭门布场"
  text: |
    各位老师：
    为筹备7月16日毕业典礼，E1a-F1-01 报告厅将于7月15日（周三）全天闭门布置会场，
    期间不对外开放，请勿进入。
    学生工作办公室
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-07-15 00:00, 2026-07-15 23:59]
- id: t16-c02
  map: cad
  category: crowd
  language: zh
  send_time: 2026-07-15 18:00
  subject: "明日毕业典礼温馨提示"
  text: |
    明天（7月16日）9:00-12:00 在报告厅举行毕业典礼，届时报告厅及一楼大厅
    人流密集，请非参会人员尽量绕行。
  relevant: true
  hard: []
  soft: ["E1a-F1-01 报告厅（363人）", "无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅"]
  window: [2026-07-16 09:00, 2026-07-16 12:00]
- id: t16-c03
  map: cad
  category: maintenance
  language: zh
  send_time: 2026-07-14 08:30
  subject: "D区空调机房检修"
  text: |
    E1d-F1-02 空调机房 7月14日 10:00-16:00 进行机组检修，
    机房内有高压设备，禁止无关人员进入。D区测试实验研究室空调可能短暂停机。
  relevant: true
  hard: ["E1d-F1-02 空调机房"]
  soft: []
  window: [2026-07-14 10:00, 2026-07-14 16:00]
- id: t16-c04
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-07-14 11:20
  subject: "Seminar 今天下午 in 会议室"
  text: |
    Hi all，今天下午2点在一楼会议室有个 invited talk: "LiDAR SLAM in the wild"，
    speaker from ETH, 欢迎大家来听～ coffee provided.
  relevant: false
- id: t16-c05
  map: cad
  category: renovation
  language: en
  send_time: 2026-07-13 07:30
  subject: "Dry test labs refurbishment this week"
  text: |
    Dear lab users,
    the dry test labs E1d-F1-03, E1d-F1-04, E1d-F1-05 and E1d-F1-06
    (测试实验研究室（干）) will be refurbished from Monday 13 July 08:00 to
    Friday 17 July 18:00. No access during this period. Please store your
    equipment in the wet labs E1d-F1-13 / E1d-F1-14 if needed.
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2026-07-13 08:00, 2026-07-17 18:00]
- id: t16-c06
  map: cad
  category: cleaning
  language: zh
  send_time: 2026-07-13 16:40
  subject: "开水间除垢"
  text: |
    保洁通知：明天（周二）10:00-11:00 一楼两个开水间都要做开水器除垢清洁，
    期间暂停使用，地面有水，请勿进入。
  relevant: true
  hard: ["开水间"]
  soft: []
  window: [2026-07-14 10:00, 2026-07-14 11:00]
- id: t16-c07
  map: cad
  category: foreign
  language: zh
  send_time: 2026-07-15 08:00
  subject: "图书馆周末闭馆"
  text: |
    图书馆通知：因系统升级，图书馆本周六、周日（7月18日-19日）闭馆两天，
    自习请前往各学院自习室。
  relevant: false
- id: t16-c08
  map: cad
  category: network
  language: mixed
  send_time: 2026-07-15 10:15
  subject: "Wi-Fi upgrade 微型教室 E2-F1-08 ~ E2-F1-10"
  text: |
    IT notice: 周四 Thursday 16 July 14:00-17:00 upgrading the Wi-Fi APs in
    微型教室 E2-F1-08, E2-F1-09 and E2-F1-10. 期间这三间教室 no wireless network.
    其他微型教室 not affected.
  relevant: true
  hard: []
  soft: ["E2-F1-08 微型教室", "E2-F1-09 微型教室", "E2-F1-10 微型教室"]
  window: [2026-07-16 14:00, 2026-07-16 17:00]
- id: t16-c09
  map: cad
  category: security
  language: zh
  send_time: 2026-07-13 20:00
  subject: "理论与计算研究室项目评审"
  text: |
    各位：7月14日（周二）9:00-12:00 E1b-F1-07、E1b-F1-08 理论与计算研究室
    进行涉密项目评审，期间禁止无关人员及送货机器人进入，快递请放前台。
  relevant: true
  hard: ["E1b-F1-07 理论与计算研究室", "E1b-F1-08 理论与计算研究室"]
  soft: []
  window: [2026-07-14 09:00, 2026-07-14 12:00]
- id: t16-c10
  map: cad
  category: weather
  language: en
  send_time: 2026-07-16 18:30
  subject: "Typhoon: balcony closed"
  text: |
    With typhoon Haiou approaching, the balcony (阳台) on the ground floor
    is closed from now on until further notice. Please do not open the
    balcony door; the furniture out there has been tied down.
  relevant: true
  hard: ["阳台"]
  soft: []
  window: [2026-07-16 18:30, open]
- id: t16-c11
  map: cad
  category: end
  language: zh
  send_time: 2026-07-19 09:00
  subject: "阳台恢复开放"
  text: |
    台风已过境，一楼阳台检查完毕，即日起恢复开放。
  relevant: true
  before: [t16-c10]
  lifted: ["阳台"]
- id: t16-c12
  map: cad
  category: irrelevant
  language: zh
  send_time: 2026-07-14 07:50
  subject: "淋浴间热水器报修"
  text: |
    一楼淋浴间的热水器坏了，已经报修，维修师傅周三来。
    这两天只有冷水，大家将就一下😅
  relevant: false
- id: t16-c13
  map: cad
  category: crowd
  language: de
  send_time: 2026-07-16 12:00
  subject: "Klausur in den Lehrlaboren am Freitag"
  text: |
    Am Freitag, 17.07., schreiben die Bachelorstudierenden von 9 bis 11 Uhr
    ihre Laborklausur in den Lehrlaboren E1c-F1-05 und E1c-F1-06
    (教学实验室). Während der Klausur ist der Zutritt zu beiden Räumen
    untersagt. Das Lehrlabor E1c-F1-08 steht wie gewohnt zur Verfügung.
  relevant: true
  hard: ["E1c-F1-05 教学实验室", "E1c-F1-06 教学实验室"]
  soft: []
  window: [2026-07-17 09:00, 2026-07-17 11:00]
- id: t16-c14
  map: cad
  category: negative
  language: mixed
  send_time: 2026-07-13 12:30
  subject: "Wet labs are NOT part of the refurbishment"
  text: |
    Just to be clear: 湿实验室 wet labs E1d-F1-13 and E1d-F1-14
    (测试实验研究室（湿）) are NOT included in this week's dry-lab refurbishment，
    照常开放 open as usual.
  relevant: false
- id: t16-c15
  map: cad
  category: service
  language: zh
  send_time: 2026-07-14 15:00
  subject: "D区办公室搬家"
  text: |
    明天（周三）13:30-17:00 搬家公司会来 E1d-F1-10、E1d-F1-11 两间办公室搬运家具，
    门口会堆放纸箱，大家经过时注意，尽量别往那边走。
  relevant: true
  hard: []
  soft: ["E1d-F1-10 办公室", "E1d-F1-11 办公室"]
  window: [2026-07-15 13:30, 2026-07-15 17:00]
- id: t16-c16
  map: cad
  category: time
  language: mixed
  send_time: 2026-07-16 17:10
  subject: "Dry labs refurbishment 延期"
  text: |
    Update: 干实验室 refurbishment (E1d-F1-03 ~ E1d-F1-06) 原定7月13日至17日，
    因材料延误 extended until Sunday 19 July 18:00. 期间依然禁止进入。
  relevant: true
  hard: ["E1d-F1-03 测试实验研究室（干）", "E1d-F1-04 测试实验研究室（干）", "E1d-F1-05 测试实验研究室（干）", "E1d-F1-06 测试实验研究室（干）"]
  soft: []
  window: [2026-07-13 08:00, 2026-07-19 18:00]
  before: [t16-c05]
- id: t16-c17
  map: cad
  category: foreign
  language: en
  send_time: 2026-07-17 09:20
  subject: "SPST lecture hall closed"
  text: |
    Notice from SPST: the 300-seat lecture hall in the SPST building is
    closed on Saturday for a projector replacement. Our SIST lecture hall
    E1a-F1-01 is in a different building and is not affected.
  relevant: false
- id: t16-c18
  map: cad
  category: maintenance
  language: de
  send_time: 2026-07-14 09:50
  subject: "Wasserleck im Putzraum"
  text: |
    Hallo,
    im Raum "残卫 / 清洁间" (barrierefreies WC mit Putzraum) tropft eine
    Wasserleitung. Der Raum ist ab sofort bis auf Weiteres gesperrt, der
    Boden ist nass. Bitte die anderen Toiletten benutzen.
    Haustechnik
  relevant: true
  hard: ["残卫 清洁间"]
  soft: []
  window: [2026-07-14 09:50, open]
- id: t16-c19
  map: cad
  category: closure
  language: zh
  send_time: 2026-07-13 10:30
  subject: "E2区部分微型教室暑期封闭"
  text: |
    教务处通知：自7月13日起，E2-F1-13、E2-F1-14 两间微型教室暑期封闭，
    用于设备更新，开学前不再开放。其他微型教室可正常预约。
  relevant: true
  hard: ["E2-F1-13 微型教室", "E2-F1-14 微型教室"]
  soft: []
  window: [2026-07-13 00:00, open]
- id: t16-c20
  map: cad
  category: end
  language: en
  send_time: 2026-07-16 11:45
  subject: "E2-F1-14 reopened for the summer school"
  text: |
    Following the request of the summer school organisers, micro-classroom
    E2-F1-14 is reopened from today. E2-F1-13 stays closed for the
    equipment upgrade until the new semester.
  relevant: true
  before: [t16-c19]
  lifted: ["E2-F1-14 微型教室"]
  hard: ["E2-F1-13 微型教室"]
  soft: []
  window: [2026-07-16 11:45, open]
- id: t16-c21
  map: cad
  category: irrelevant
  language: en
  send_time: 2026-07-15 14:00
  subject: "Meeting room booking now online"
  text: |
    From this week on, the ground-floor meeting room (会议室) can only be
    booked through the new online system. Paper booking sheets on the door
    will be removed. Questions? Ask the front desk in the lobby.
  relevant: false
- id: t16-c22
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2026-07-17 19:05
  subject: "pizza!"
  text: |
    组会剩了好多 pizza 🍕，放在靠近报告厅那个开水间的桌子上了，
    help yourselves，明早之前吃完哈～
  relevant: false
- id: t16-c23
  map: cad
  category: cleaning
  language: en
  send_time: 2026-07-16 16:30
  subject: "Lecture hall carpet cleaning Saturday"
  text: |
    After the graduation ceremony the carpet of the lecture hall E1a-F1-01
    will be shampooed on Saturday 18 July, 08:00-14:00. The hall is closed
    during the cleaning and the floor will stay wet for a few hours.
  relevant: true
  hard: ["E1a-F1-01 报告厅（363人）"]
  soft: []
  window: [2026-07-18 08:00, 2026-07-18 14:00]
- id: t16-c24
  map: cad
  category: negative
  language: zh
  send_time: 2026-07-17 10:00
  subject: "关于“东侧通道封闭”的说明"
  text: |
    群里有人问东侧通道（通道 M1528）是不是封了——没有封闭！
    门口放的是给实验室送的设备箱子，今天中午前会搬走，通道正常通行。
  relevant: false
- id: t16-c25
  map: cad
  category: vertical
  language: zh
  send_time: 2026-07-17 15:30
  subject: "E2门厅客梯维保"
  text: |
    物业通知：7月18日（周六）9:00-15:00 E2门厅两部客梯进行维保，
    电梯厅设置围挡，禁止通行。请从E1大厅进出，E1大厅的无障碍电梯和货梯正常运行。
  relevant: true
  hard: ["电梯厅 门厅 客梯 E2-F1-01 客梯"]
  soft: []
  window: [2026-07-18 09:00, 2026-07-18 15:00]
