# Blind test2 split: written without reading the rules. Do not tune on it.
maps:
  paper: ../../../../shared/data/shanghaitech/2F_ShanghaiTech_merge.osm
  utm: ../../../../shared/data/maps/xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-as-Copilot__2F_ShanghaiTech_merge_utm.osm
  demo: ../../../maps/demo_building.osm
  cad: ../../../../eval_maps/SIST-F1_texted.osm
notices:
# ---------------------------------------------------------------- paper
- id: u-p-vip-reception
  map: paper
  category: closure
  language: zh
  send_time: 2025-07-07 09:12
  subject: 【外事办】7月8日下午1B-109贵宾会议室接待外宾
  text: |
    各位老师、同学：
    7月8日（周二）13:00-17:00，学院在1B-109贵宾会议室接待来访代表团。
    接待期间该会议室封闭使用，无关人员及设备请勿进入。
    茶歇物资请于12:30前到1B-101教室门口领取。
    谢谢配合！
    学院外事办公室
  relevant: true
  hard: [E1b-F1-12]
  window: [2025-07-08 13:00, 2025-07-08 17:00]

- id: u-p-lab-fitout-2f
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-07 10:05
  subject: 1B-202、1B-204实验室装修施工通知
  text: |
    因实验室改造，B区二楼1B-202、1B-204两间实验室将进行装修施工，
    施工时间：7月9日8:00 至 7月11日18:00（连续施工，夜间设备留在现场）。
    施工区域设有围挡，禁止进入。走廊可正常通行，但请注意地面物料。
    如有疑问请联系基建处 王工 138****2231。
  relevant: true
  hard: [E1b-F2-02, E1b-F2-03]
  window: [2025-07-09 08:00, 2025-07-11 18:00]

- id: u-p-wax-b-corridor
  map: paper
  category: cleaning
  language: en
  send_time: 2025-07-08 16:40
  subject: Floor waxing tomorrow evening - B sector main corridor (ground floor)
  text: |
    Dear all,
    the cleaning contractor will strip and re-wax the floor of the B sector main corridor on the
    ground floor on Wednesday 9 July from 19:00 until 23:00. The floor will be wet and slippery -
    please do not walk or push trolleys through it during that time.
    To get from the lobby to the D sector please go through the C sector corridor instead.
    Facility Management
  relevant: true
  hard: [E1b-F1-COR-01]
  window: [2025-07-09 19:00, 2025-07-09 23:00]

- id: u-p-open-lab-day
  map: paper
  category: crowd
  language: en
  send_time: 2025-07-07 11:30
  subject: Open Lab Day at the Robotics Training Lab (1A-106) this Thursday
  text: |
    Hi everyone! This Thursday (10 July) 14:00-17:00 the robotics training lab in 1A-106 opens its
    doors for high-school visitors. We expect around 120 guests queuing in the C sector corridor
    on the first floor. Colleagues are kindly asked to use other routes during that time if they can.
    Snacks for helpers are in 1A-104. See you there :)
  relevant: true
  soft: [E1c-F1-08, E1c-F1-COR-01]
  window: [2025-07-10 14:00, 2025-07-10 17:00]

- id: u-p-elevator-inspection
  map: paper
  category: vertical
  language: zh
  send_time: 2025-07-07 14:00
  subject: 关于信息学院大楼电梯年检停运的通知
  text: |
    接特种设备检测所通知，7月12日（周六）9:00-15:00对信息学院大楼（E1、E2）全部电梯进行年度检验，
    检验期间所有电梯停止运行，请需要上下楼的师生走楼梯，搬运大件物品请改期。
    物业服务中心
  relevant: true
  hard: [elevators]
  window: [2025-07-12 09:00, 2025-07-12 15:00]

- id: u-p-e2-lift-fault
  map: paper
  category: vertical
  language: mixed
  send_time: 2025-07-08 08:35
  subject: E2 两部电梯故障停用 / E2 elevators out of order
  text: |
    各位：今早 E2 的两台电梯 (E2-P3 和 E2-P4) 出现门机故障，已停用，维修时间待厂家确认，恢复时间另行通知。
    E1 的电梯正常运行，请大家去 D区的同学先走 E1 电梯再从一楼走廊过去。
    Both E2 lifts are out of order until further notice, E1 lifts are fine.
  relevant: true
  hard: [E2-P3, E2-P4]
  window: [2025-07-08 08:35, open]

- id: u-p-e2-lift-partial
  map: paper
  category: end
  language: en
  send_time: 2025-07-09 15:20
  subject: "Update: E2-P3 back in service, E2-P4 still down"
  text: |
    Quick update on the E2 elevators: E2-P3 was repaired this afternoon and is back in normal service.
    E2-P4 remains out of order until the replacement door motor arrives (expected next week).
    Please keep using E2-P3 or the E1 elevators.
  relevant: true
  before: [u-p-e2-lift-fault]
  lifted: [E2-P3]
  hard: [E2-P4]
  window: [2025-07-09 15:20, open]

- id: u-p-wifi-d-2f
  map: paper
  category: network
  language: zh
  send_time: 2025-07-09 09:00
  subject: 【信息中心】D区二楼无线AP更换
  text: |
    信息中心将于7月10日（周四）14:00-16:00更换D区二楼（1D-201至1D-208及走廊）的无线AP，
    期间该区域Wi-Fi（ShanghaiTech、eduroam）将间断不可用，有线网络不受影响。
    给大家带来不便，敬请谅解。
  relevant: true
  soft: [E1d-F2]
  window: [2025-07-10 14:00, 2025-07-10 16:00]

- id: u-p-lobby-cordon
  map: paper
  category: security
  language: en
  send_time: 2025-07-09 11:20
  subject: URGENT - ground floor lobby cordoned off
  text: |
    Security notice: an unattended bag was found in the ground floor lobby of the SIST building.
    The lobby is cordoned off with immediate effect until the police give the all clear.
    Do NOT enter the lobby. Use the side entrances of the B and D sectors.
    Campus Security
  relevant: true
  hard: [E1-F1-COR-01]
  window: [2025-07-09 11:20, open]

- id: u-p-lobby-allclear
  map: paper
  category: end
  language: zh
  send_time: 2025-07-09 12:45
  subject: 一楼大厅警戒解除
  text: |
    经警方确认，一楼大厅的可疑物品为遗失的个人物品，警戒已于12:40解除，大厅恢复正常通行。
    感谢大家的配合。 保卫处
  relevant: true
  before: [u-p-lobby-cordon]
  lifted: [E1-F1-COR-01]

- id: u-p-typhoon-balconies
  map: paper
  category: weather
  language: zh
  send_time: 2025-07-07 16:10
  subject: 台风“丹娜丝”防御提示
  text: |
    受台风“丹娜丝”影响，预计7月7日夜间至9日上午有大风暴雨。
    自7月7日18:00起至7月9日12:00，学院各楼层阳台一律关闭，请勿在阳台堆放物品或停留；
    室外区域请尽量减少走动。
    请各实验室关好门窗，检查排水。
  relevant: true
  hard: [E1b-F1-BAL, E1b-F2-BAL]
  soft: [outside]
  window: [2025-07-07 18:00, 2025-07-09 12:00]

- id: u-p-fire-drill
  map: paper
  category: vertical
  language: mixed
  send_time: 2025-07-08 10:00
  subject: 消防疏散演练 Fire evacuation drill - Fri 11 July
  text: |
    本周五 (7月11日) 15:00-15:30 信息学院大楼进行消防疏散演练。
    警铃响起后请所有人员经楼梯疏散，演练期间电梯全部停用 (all elevators will be stopped)。
    集合点：大楼北侧室外广场。楼梯间人多，请注意安全。
  relevant: true
  hard: [elevators]
  soft: [stairs]
  window: [2025-07-11 15:00, 2025-07-11 15:30]

- id: u-p-aircon-1a105
  map: paper
  category: negative
  language: zh
  send_time: 2025-07-10 08:20
  subject: 1A-105空调维修
  text: |
    今天9:00-11:30维修人员在1A-105教室内维修空调，教室暂停使用。
    仅在室内作业，C区走廊及其他教室不受影响，可以正常使用。
  relevant: true
  hard: [E1c-F1-03]
  window: [2025-07-10 09:00, 2025-07-10 11:30]

- id: u-p-c2f-ceiling-night
  map: paper
  category: time
  language: en
  send_time: 2025-07-09 17:00
  subject: Overnight cabling work, C sector 2nd floor corridors
  text: |
    Network cabling will be pulled through the ceiling of the C sector corridors on the 2nd floor
    from Thursday 22:00 until Friday 05:00. Scaffolding and ladders will stand in the corridors;
    the corridors are closed to all traffic during this time. The rooms along them (1A-201 to 1A-211)
    cannot be reached overnight, so please fetch what you need before 22:00.
  relevant: true
  hard: [E1c-F2-COR-01, E1c-F2-COR-02, E1c-F2-COR-03]
  window: [2025-07-10 22:00, 2025-07-11 05:00]

- id: u-p-canteen
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-07 07:30
  subject: 本周食堂菜单
  text: |
    二食堂本周推荐：周一 红烧狮子头；周二 酸菜鱼；周三 糖醋小排；周四 咖喱鸡饭；周五 麻辣香锅。
    周三晚餐延长至20:30。欢迎品尝！
  relevant: false

- id: u-p-seminar-1d101
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-08 09:00
  subject: "Seminar: Semantic SLAM with osmAG maps - 1D-101"
  text: |
    You are cordially invited to the MARS lab seminar on Wednesday 9 July, 10:00-11:00 in meeting
    room 1D-101. Speaker: Dr. Li Ming (TUM). Coffee will be served. All welcome!
  relevant: false

- id: u-p-password
  map: paper
  category: irrelevant
  language: mixed
  send_time: 2025-07-07 13:00
  subject: "[IT] 统一身份认证密码到期提醒 Password expiry"
  text: |
    您的统一身份认证密码将于7天内过期，请登录 ids.shanghaitech.edu.cn 修改密码。
    Your password expires in 7 days, please reset it via the IDS portal. 信息中心不会通过邮件索取您的密码。
  relevant: false

- id: u-p-parking
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-08 15:00
  subject: 2025年下半年车辆通行证办理
  text: |
    2025年下半年校园车辆通行证即日起开始办理，请于7月31日前在“一网通办”提交申请，
    地下车库B2层将于7月15日起施划新车位。
  relevant: false

- id: u-p-library-foreign
  map: paper
  category: foreign
  language: zh
  send_time: 2025-07-09 08:00
  subject: 图书馆一楼暑期闭馆通知
  text: |
    图书馆一楼自习区7月10日至8月20日暑期闭馆，进行书架更换。二楼以上正常开放。
  relevant: false

- id: u-p-parcel-locker
  map: paper
  category: service
  language: zh
  send_time: 2025-07-09 16:00
  subject: 一楼大厅快递柜搬迁
  text: |
    7月10日（周四）9:00-11:00 一楼大厅快递柜搬迁，大厅东侧设施工围挡，请勿穿行，绕行C区走廊。
    搬迁期间快递请到1D-102领取。
  relevant: true
  hard: [E1-F1-COR-01]
  window: [2025-07-10 09:00, 2025-07-10 11:00]

- id: u-p-newsletter-week28
  map: paper
  category: closure
  language: en
  send_time: 2025-07-07 08:00
  subject: SIST Weekly - week 28
  text: |
    SIST WEEKLY | 7-13 July 2025
    1) Mon 7 July, 16:00: PhD thesis defence of Wang Hao, 1D-201. Everyone welcome.
    2) Tue 8 July: the carpet in Prof. Jiajie Zhang's office (1B-110) will be replaced, 08:00-12:00.
       The office is closed during the work - please don't drop anything there that morning.
    3) The canteen introduces a new vegetarian counter.
    4) Reminder: submit your travel reimbursements before 15 July.
  relevant: true
  hard: [E1b-F1-06]
  window: [2025-07-08 08:00, 2025-07-08 12:00]

- id: u-p-door-locks-even
  map: paper
  category: renovation
  language: zh
  send_time: 2025-07-10 10:00
  subject: 1A区二楼双号房间更换门锁
  text: |
    7月11日（周五）上午8:30-12:00，将为1A区二楼双号房间（1A-204、1A-206、1A-208）更换智能门锁，
    更换期间房门拆卸，请勿进入。单号房间不受影响。
  relevant: true
  hard: [E1c-F2-07, E1c-F2-08, E1c-F2-09]
  window: [2025-07-11 08:30, 2025-07-11 12:00]

- id: u-p-exams-1b
  map: paper
  category: closure
  language: en
  send_time: 2025-07-07 17:30
  subject: Summer term exams - rooms 1B-101 to 1B-105
  text: |
    Dear colleagues,
    the summer term make-up exams take place on Tuesday 8 July, 08:30-11:30, in rooms 1B-101 to 1B-105.
    Only candidates and invigilators may enter these rooms. No deliveries please.
    The exam office remains in 1B-108 as usual.
    Academic Affairs
  relevant: true
  hard: [E1b-F1-08, E1b-F1-02, E1b-F1-09, E1b-F1-03, E1b-F1-10]
  window: [2025-07-08 08:30, 2025-07-08 11:30]

# ---------------------------------------------------------------- utm
- id: u-u-marslab-laser
  map: utm
  category: closure
  language: en
  send_time: 2025-07-08 18:00
  subject: "DO NOT ENTER: 1D-205 laser test"
  text: |
    *** LASER EXPERIMENT IN PROGRESS ***
    Mars Lab, room 1D-205 (2nd floor)
    Wed 9 July, 10:00 - 17:30
    Class 4 laser - DO NOT ENTER. Knock and wait.
  relevant: true
  hard: [E1d-F2-13]
  window: [2025-07-09 10:00, 2025-07-09 17:30]

- id: u-u-reno-1d106-108
  map: utm
  category: renovation
  language: zh
  send_time: 2025-07-07 08:30
  subject: D区一楼1D-106至1D-108装修
  text: |
    通知：D区一楼 1D-106 至 1D-108 三间房自7月7日起进行装修改造，预计7月25日完工。
    施工期间上述房间禁止入内，施工垃圾暂存于室外，D区主走廊正常通行。
    后勤保障部
  relevant: true
  hard: [E1d-F1-05, E1d-F1-14, E1d-F1-06]
  window: [2025-07-07 08:30, 2025-07-25 18:00]

- id: u-u-wax-c-night
  map: utm
  category: cleaning
  language: mixed
  send_time: 2025-07-08 15:10
  subject: 今晚C区一楼走廊打蜡 floor waxing tonight
  text: |
    各位老师同学，今晚 20:00 - 明早 06:00 C区一楼主走廊 (C sector main corridor) 打蜡，地面湿滑，请勿通行！
    一楼大厅 lobby 不打蜡，正常使用。 Thx～ 保洁 陈阿姨
  relevant: true
  hard: [E1c-F1-COR-01]
  window: [2025-07-08 20:00, 2025-07-09 06:00]

- id: u-u-graduation-photo
  map: utm
  category: crowd
  language: zh
  send_time: 2025-07-09 12:00
  subject: 毕业合影 7/10 16:00 一楼大厅
  text: |
    2025届硕士毕业生合影定于7月10日16:00-17:00在一楼大厅进行，届时人员较多，
    不参加合影的老师同学请尽量绕行，谢谢理解～
  relevant: true
  soft: [E1-F1-COR-01]
  window: [2025-07-10 16:00, 2025-07-10 17:00]

- id: u-u-vip-cordon-b
  map: utm
  category: crowd
  language: en
  send_time: 2025-07-10 17:45
  subject: Delegation visit Friday - B sector corridor closed 10:00-11:00
  text: |
    During the ministry delegation's visit on Friday 11 July, the B sector main corridor on the
    ground floor will be closed with barriers from 10:00 to 11:00. Security staff will not let anyone
    pass. Please use the D sector corridor to reach the east side of the building.
  relevant: true
  hard: [E1b-F1-COR-01]
  window: [2025-07-11 10:00, 2025-07-11 11:00]

- id: u-u-c-lifts-repair
  map: utm
  category: vertical
  language: zh
  send_time: 2025-07-07 10:40
  subject: C区电梯维修通知
  text: |
    C区客梯E1-P1、货梯E1-S1因控制柜故障暂停使用，维修完成前请勿乘坐。
    B区E1-P2及E2电梯运行正常。
  relevant: true
  hard: [E1-P1, E1-S1]
  window: [2025-07-07 10:40, open]

- id: u-u-c-lifts-partial
  map: utm
  category: end
  language: mixed
  send_time: 2025-07-08 17:05
  subject: 货梯E1-S1已恢复 / service lift back
  text: |
    货梯 E1-S1 已修好，恢复使用 (service lift is back in operation)。
    客梯 E1-P1 还在等配件，继续停用，具体恢复时间再通知。
  relevant: true
  before: [u-u-c-lifts-repair]
  lifted: [E1-S1]
  hard: [E1-P1]
  window: [2025-07-08 17:05, open]

- id: u-u-net-1d103
  map: utm
  category: network
  language: en
  send_time: 2025-07-09 18:20
  subject: "[IT] Network upgrade in 1D-103.A - 1D-103.E, Friday morning"
  text: |
    Dear users,
    on Friday 11 July between 09:00 and 12:00 we will replace the switches serving rooms
    1D-103.A to 1D-103.E (ground floor, D sector). Wired and wireless network in these rooms will be
    interrupted several times. Other rooms of the D sector are not affected.
    IT Service Desk
  relevant: true
  soft: [E1d-F1-08, E1d-F1-09, E1d-F1-10, E1d-F1-11, E1d-F1-12]
  window: [2025-07-11 09:00, 2025-07-11 12:00]

- id: u-u-balcony-leak
  map: utm
  category: weather
  language: en
  send_time: 2025-07-08 07:50
  subject: Balcony 2F B sector closed after storm
  text: |
    Last night's rainstorm flooded the balcony of the B sector on the 2nd floor and water is still
    standing. The balcony is closed until the drain is cleared. The rest of the B sector 2F is not
    affected.
  relevant: true
  hard: [E1b-F2-BAL]
  window: [2025-07-08 07:50, open]

- id: u-u-access-d1-night
  map: utm
  category: security
  language: zh
  send_time: 2025-07-09 10:00
  subject: D区一楼门禁系统升级（跨夜）
  text: |
    保卫处将于7月9日22:00至7月10日02:00升级D区一楼门禁系统。
    升级期间D区一楼整层锁闭，禁止人员及设备进入；D区二楼不受影响，正常使用。
  relevant: true
  hard: [E1d-F1]
  window: [2025-07-09 22:00, 2025-07-10 02:00]

- id: u-u-health-check
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-07 09:30
  subject: 【人力资源处】2025年教职工体检安排
  text: |
    2025年度教职工体检将于7月14日-7月18日在校医院进行，请登录人事系统预约时段，体检前一天晚上10点后禁食。
  relevant: false

- id: u-u-lecture-1c101
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 11:00
  subject: "Distinguished lecture: Robots in the wild, 1C-101"
  text: |
    Prof. Anna Keller (ETH) will give a distinguished lecture on Thursday 10 July, 15:00, in lecture
    hall 1C-101. Registration is not required. Light refreshments afterwards in the foyer of the hall.
  relevant: false

- id: u-u-canteen-bbq
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-10 09:00
  subject: 周五 BBQ night @ 一食堂
  text: |
    This Friday 一食堂 summer BBQ night, 17:30-20:00，羊肉串 买五送一，vegetarian options available！
  relevant: false

- id: u-u-gym-foreign
  map: utm
  category: foreign
  language: en
  send_time: 2025-07-07 12:00
  subject: Sports Center gym closed for floor replacement
  text: |
    The gym on the ground floor of the Sports Center will be closed 7-20 July for floor replacement.
    The swimming pool remains open.
  relevant: false

- id: u-u-moving-1b2xx
  map: utm
  category: time
  language: zh
  send_time: 2025-07-10 12:30
  subject: 今天下午B区二楼搬运设备
  text: |
    今天（7/10）下午14:00开始在1B-208到1B-212之间的房间搬运实验设备，预计16:30结束。
    搬运期间上述房间及门口禁止通行，请大家配合。
  relevant: true
  hard: [E1b-F2-05, E1b-F2-12, E1b-F2-06, E1b-F2-07]
  window: [2025-07-10 14:00, 2025-07-10 16:30]

- id: u-u-electrician-1a2
  map: utm
  category: negative
  language: mixed
  send_time: 2025-07-11 08:00
  subject: 1A-207、1A-209 电路检修 electrical repair
  text: |
    今天 9:00-12:00 电工在 1A-207 和 1A-209 室内检修电路，两间教室暂停使用。
    楼下的 1A-107、1A-109 不受影响 (rooms downstairs not affected)，走廊正常通行。
  relevant: true
  hard: [E1c-F2-04, E1c-F2-05]
  window: [2025-07-11 09:00, 2025-07-11 12:00]

- id: u-u-reno-1d-done
  map: utm
  category: end
  language: en
  send_time: 2025-07-11 16:00
  subject: Renovation of 1D-106 to 1D-108 completed early
  text: |
    Good news: the renovation works in rooms 1D-106, 1D-107 and 1D-108 have been completed ahead of
    schedule. The rooms are open again from today.
  relevant: true
  before: [u-u-reno-1d106-108]
  lifted: [E1d-F1-05, E1d-F1-14, E1d-F1-06]

- id: u-u-water-dispenser
  map: utm
  category: service
  language: zh
  send_time: 2025-07-07 17:00
  subject: 二楼大厅饮水机更换
  text: |
    明天（7月8日）10:00-11:00更换二楼大厅饮水机，工人搬运设备，请尽量不要在大厅停留或经过。
    更换期间临时饮水点设在1A-201门口。
  relevant: true
  soft: [E1-F2-COR-01]
  window: [2025-07-08 10:00, 2025-07-08 11:00]

- id: u-u-newsletter-pest
  map: utm
  category: cleaning
  language: mixed
  send_time: 2025-07-07 08:10
  subject: 后勤周报 Facilities weekly 07/07
  text: |
    本周后勤动态 / This week:
    1. 7/8 周二 饮用水水质检测报告已在OA公布，欢迎查阅。
    2. 7/12 周六 8:00-12:00 D区一楼主走廊 (D sector main corridor) 灭虫消杀 pest control，喷药期间禁止进入。
    3. 绿化：楼前草坪修剪，7/9 上午。
    4. 失物招领请到一楼大厅服务台。
  relevant: true
  hard: [E1d-F1-COR-01]
  window: [2025-07-12 08:00, 2025-07-12 12:00]

- id: u-u-summer-school-queue
  map: utm
  category: crowd
  language: en
  send_time: 2025-07-11 09:00
  subject: Summer school registration Monday - queue in B sector 2F
  text: |
    Summer school registration takes place next Monday... correction: THIS Saturday 12 July 09:00-11:00
    in classrooms 1B-201 and 1B-203. Queues are expected in the B sector corridor on the 2nd floor;
    if possible please avoid it during registration.
  relevant: true
  soft: [E1b-F2-COR-01]
  window: [2025-07-12 09:00, 2025-07-12 11:00]

# ---------------------------------------------------------------- demo
- id: u-d-hoffmann-water
  map: demo
  category: closure
  language: de
  send_time: 2025-07-07 10:15
  subject: Wasserschaden im Büro 1A-101 (Frau Hoffmann)
  text: |
    Liebe Kolleginnen und Kollegen,
    wegen eines Wasserschadens ist das Büro von Frau Lena Hoffmann im EG (Raum 1A-101) ab sofort bis
    auf Weiteres gesperrt. Bitte nicht betreten, die Trocknungsgeräte laufen. Post für Frau Hoffmann
    bitte im Sekretariat 1A-102 abgeben.
    Viele Grüße, Haustechnik
  relevant: true
  hard: [SBa-F1-01]
  window: [2025-07-07 10:15, open]

- id: u-d-hoffmann-reopen
  map: demo
  category: end
  language: de
  send_time: 2025-07-11 09:40
  subject: "Re: Wasserschaden im Büro 1A-101 - wieder freigegeben"
  text: |
    Hallo zusammen, das Büro 1A-101 ist getrocknet und wieder freigegeben. Frau Hoffmann ist ab
    heute wieder dort erreichbar. Danke fuer eure Geduld!
  relevant: true
  before: [u-d-hoffmann-water]
  lifted: [SBa-F1-01]

- id: u-d-reno-2c
  map: demo
  category: renovation
  language: en
  send_time: 2025-07-07 09:00
  subject: "Renovation, C sector 2nd floor: rooms 2C-201 to 2C-205"
  text: |
    From Tuesday 8 July 07:00 to Friday 18 July 19:00 rooms 2C-201 to 2C-205 on the second floor
    (C sector) will be renovated. The rooms are closed for the whole period, including the washroom
    2C-204. Please use the washroom in the B sector (2B-205) instead. Rooms 2C-206 to 2C-208 stay open
    and can be reached through the C sector corridor as usual.
  relevant: true
  hard: [SBc-F2-01, SBc-F2-02, SBc-F2-03, SBc-F2-04, SBc-F2-05]
  window: [2025-07-08 07:00, 2025-07-18 19:00]

- id: u-d-carpet-a2
  map: demo
  category: cleaning
  language: zh
  send_time: 2025-07-08 14:00
  subject: A区二楼走廊地毯清洗
  text: |
    7月9日（周三）18:00-21:00 清洗A区二楼走廊地毯，清洗期间及之后两小时内地毯潮湿，请勿通行。
    注：地毯晾干时间到23:00。A区一楼不受影响。
  relevant: true
  hard: [SBa-F2-COR]
  window: [2025-07-09 18:00, 2025-07-09 23:00]

- id: u-d-sommerfest
  map: demo
  category: crowd
  language: de
  send_time: 2025-07-08 12:00
  subject: Einladung zum Sommerfest am Freitag!
  text: |
    Liebe alle, am Freitag, 11.7., feiern wir ab 16 Uhr bis ca. 22 Uhr unser Sommerfest in der
    Haupthalle (Foyer, 1B-100). Es wird voll! Wer nicht mitfeiert, meidet das Foyer bitte nach
    Moeglichkeit. Getraenke werden in der Kueche 1C-108 gekuehlt.
  relevant: true
  soft: [SB-F1-LOBBY]
  window: [2025-07-11 16:00, 2025-07-11 22:00]

- id: u-d-lifts-modernisation
  map: demo
  category: vertical
  language: de
  send_time: 2025-07-07 07:45
  subject: Aufzuege ausser Betrieb - Modernisierung
  text: |
    Ab heute (Mo 7.7.) sind beide Aufzuege (Aufzug 1 und Aufzug 2) wegen Modernisierung ausser Betrieb.
    Die Arbeiten dauern voraussichtlich bis Ende Juli. Wir informieren, sobald ein Aufzug wieder faehrt.
  relevant: true
  hard: [elevators]
  window: [2025-07-07 07:45, open]

- id: u-d-lift2-back
  map: demo
  category: end
  language: de
  send_time: 2025-07-10 13:30
  subject: Aufzug 2 wieder in Betrieb
  text: |
    Kurze Info: Aufzug 2 (SB-E2) faehrt seit heute Mittag wieder auf beiden Etagen.
    Aufzug 1 bleibt weiterhin gesperrt, bis die Modernisierung abgeschlossen ist.
  relevant: true
  before: [u-d-lifts-modernisation]
  lifted: [SB-E2-F1, SB-E2-F2]
  hard: [SB-E1-F1, SB-E1-F2]
  window: [2025-07-10 13:30, open]

- id: u-d-switch-2b
  map: demo
  category: network
  language: zh
  send_time: 2025-07-09 16:30
  subject: 【IT】B区二楼机房交换机更换
  text: |
    7月10日（周四）20:00-23:00 更换B区二楼服务器机房（2B-290）核心交换机，
    机房施工期间禁止进入；B区二楼全部房间及走廊无线网络中断约3小时，一楼不受影响。
  relevant: true
  hard: [SBb-F2-UT]
  soft: [SBb-F2]
  window: [2025-07-10 20:00, 2025-07-10 23:00]

- id: u-d-exam-papers
  map: demo
  category: security
  language: en
  send_time: 2025-07-08 08:00
  subject: Meeting room 2A-203 sealed (exam papers)
  text: |
    The meeting room 2A-203 is used as a secure store for exam papers and is sealed from now until
    Friday 11 July 12:00. No entry for anyone except the exam office. Meetings booked there have been
    moved to 2B-203.
  relevant: true
  hard: [SBa-F2-03]
  window: [2025-07-08 08:00, 2025-07-11 12:00]

- id: u-d-storm-outside
  map: demo
  category: weather
  language: de
  send_time: 2025-07-07 15:00
  subject: Unwetterwarnung - Aussengelaende
  text: |
    Der Wetterdienst warnt vor Sturmboeen bis 100 km/h. Das Aussengelaende des Campus ist von heute
    18:00 bis Mittwoch 08:00 nicht zu befahren (auch nicht mit Lieferfahrzeugen oder Robotern).
    Im Gebaeude gibt es keine Einschraenkungen.
  relevant: true
  hard: [outside]
  window: [2025-07-07 18:00, 2025-07-09 08:00]

- id: u-d-kitchen-gas
  map: demo
  category: negative
  language: zh
  send_time: 2025-07-10 08:45
  subject: C区一楼厨房燃气检修
  text: |
    今天10:00-12:00对C区一楼厨房（1C-108）燃气管道进行检修，期间厨房禁止进入。
    隔壁的计算机视觉实验室（1C-106）和C区走廊不受影响，正常使用。
  relevant: true
  hard: [SBc-F1-08]
  window: [2025-07-10 10:00, 2025-07-10 12:00]

- id: u-d-floor-seal-night
  map: demo
  category: time
  language: en
  send_time: 2025-07-09 14:00
  subject: Tonight - floor sealing, B sector corridor 1st floor
  text: |
    Tonight from 23:00 until 04:00 tomorrow morning the floor of the B sector corridor on the first
    floor will be sealed. Do not enter until 04:00. The main hall stays open as usual.
  relevant: true
  hard: [SBb-F1-COR]
  window: [2025-07-09 23:00, 2025-07-10 04:00]

- id: u-d-mensa
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-07 08:00
  subject: Mensa-Speiseplan KW 28
  text: |
    Mo: Kaesespaetzle | Di: Currywurst mit Pommes | Mi: Gemuesecurry (vegan) | Do: Schnitzel | Fr: Fisch.
    Guten Appetit!
  relevant: false

- id: u-d-farewell-sato
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-09 10:00
  subject: Farewell coffee for Akiko
  text: |
    Hi all, Akiko Sato is leaving us at the end of the month :( Join us for a farewell coffee in the
    kitchen (1C-108) on Friday at 15:00. Cake provided!
  relevant: false

- id: u-d-it-password
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-08 10:00
  subject: 邮箱密码重置提醒
  text: |
    近期发现钓鱼邮件冒充IT部门要求重置密码，请勿点击不明链接。如需重置密码请访问 it-selfservice 门户。
  relevant: false

- id: u-d-parking
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-10 11:00
  subject: Parking garage P2 - new barrier system
  text: |
    From Monday 14 July the parking garage P2 uses licence plate recognition. Please register your
    plate in the portal by Friday. Visitor tickets remain available at the gate.
  relevant: false

- id: u-d-library-foreign
  map: demo
  category: foreign
  language: de
  send_time: 2025-07-08 09:30
  subject: Bibliothek im Gebaeude SA geschlossen
  text: |
    Die Bibliothek im Gebaeude SA (nicht SB!) bleibt am Mittwoch, 9.7., wegen Inventur ganztags geschlossen.
  relevant: false

- id: u-d-film-shoot
  map: demo
  category: crowd
  language: en
  send_time: 2025-07-08 17:00
  subject: Film shoot Thursday morning - A sector corridor ground floor blocked
  text: |
    The university's image film will be shot in the A sector corridor on the ground floor on Thursday
    10 July, 09:00-13:00. The crew will block the corridor completely - passing is not permitted
    while the camera is running. Offices 1A-101 to 1A-107 can be reached only before 09:00 and after 13:00.
  relevant: true
  hard: [SBa-F1-COR]
  window: [2025-07-10 09:00, 2025-07-10 13:00]

- id: u-d-parcel-shelf
  map: demo
  category: service
  language: mixed
  send_time: 2025-07-07 16:00
  subject: 快递架拆除 / parcel shelves removed in main hall
  text: |
    明天 7/8 上午 9:00-12:00 拆除大厅 (main hall) 的快递架，大厅封闭施工，请勿进入。
    这期间快递集中放在 1B-103 会议室，请大家去那里领取 please pick up your parcels in 1B-103.
  relevant: true
  hard: [SB-F1-LOBBY]
  window: [2025-07-08 09:00, 2025-07-08 12:00]

- id: u-d-newsletter
  map: demo
  category: renovation
  language: mixed
  send_time: 2025-07-07 08:30
  subject: SB Building News 第28周
  text: |
    【SB Building News · KW28】
    ① Lunch talk 周三 12:15 in 2B-203: "LLMs for facility management", pizza provided.
    ② 周二 7/8 Mei Chen 的办公室 (2C-207) 刷墙 painting, 9:00-17:00，油漆未干期间请勿进入。
    ③ 新同事 Noah Fischer 入职，办公室 1C-107，欢迎！
    ④ Reminder: 周五下班前关闭实验室空调。
  relevant: true
  hard: [SBc-F2-07]
  window: [2025-07-08 09:00, 2025-07-08 17:00]

- id: u-d-wifi-labs
  map: demo
  category: network
  language: en
  send_time: 2025-07-10 15:00
  subject: Wi-Fi maintenance in two labs on Friday
  text: |
    On Friday 11 July from 13:00 to 15:00 the access points in the embedded systems lab (2B-207) and in
    the human-robot interaction lab (2C-206) will be updated. Expect Wi-Fi drop-outs in these two labs;
    the networking lab is not affected.
  relevant: true
  soft: [SBb-F2-07, SBc-F2-06]
  window: [2025-07-11 13:00, 2025-07-11 15:00]

- id: u-d-sprinkler-2c208
  map: demo
  category: maintenance
  language: zh
  send_time: 2025-07-11 08:15
  subject: 2C-208储藏室喷淋检修
  text: |
    今天（周五）13:00-15:00 检修C区二楼储藏室（2C-208）消防喷淋，储藏室内及门口放置梯子，禁止进入。
  relevant: true
  hard: [SBc-F2-08]
  window: [2025-07-11 13:00, 2025-07-11 15:00]

- id: u-d-washrooms-2og
  map: demo
  category: renovation
  language: de
  send_time: 2025-07-09 11:00
  subject: Sanierung aller Waschraeume im 2. OG
  text: |
    Vom 14. bis 18. Juli - Korrektur: bereits ab Samstag, 12.7., 07:00 bis Sonntag 13.7., 20:00 - werden
    alle Waschraeume im 2. OG saniert und sind gesperrt. Die Waschraeume im EG bleiben geoeffnet.
  relevant: true
  hard: [SBa-F2-05, SBb-F2-05, SBc-F2-04]
  window: [2025-07-12 07:00, 2025-07-13 20:00]

- id: u-d-lift2-inspection
  map: demo
  category: maintenance
  language: en
  send_time: 2025-07-11 17:00
  subject: Short inspection of elevator 2 on Saturday morning
  text: |
    Elevator 2 will be inspected by TUeV on Saturday 12 July, 08:00-09:30. It cannot be used during
    the inspection. (Elevator 1 is still out of service for the modernisation.)
  relevant: true
  before: [u-d-lifts-modernisation, u-d-lift2-back]
  hard: [SB-E2-F1, SB-E2-F2]
  window: [2025-07-12 08:00, 2025-07-12 09:30]

# ---------------------------------------------------------------- cad
- id: u-c-hall-rehearsal
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-08 09:00
  subject: E1a-F1-01报告厅 毕业典礼彩排
  text: |
    7月10日（周四）8:00-20:00，E1a-F1-01报告厅（363人）进行学位授予仪式彩排及舞台搭建，
    非工作人员一律禁止入内。礼服请到会议室领取。
  relevant: true
  hard: [E1a-F1-01 报告厅（363人）]
  window: [2025-07-10 08:00, 2025-07-10 20:00]

- id: u-c-hall-lecture
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-09 10:00
  subject: 学术报告：具身智能的机遇与挑战
  text: |
    报告人：李华 教授（清华大学）
    时间：7月11日（周五）14:00-15:30
    地点：E1a-F1-01 报告厅
    欢迎全院师生参加！
  relevant: false

- id: u-c-kettle-east
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-07 11:00
  subject: 开水间除垢清洗
  text: |
    明天（7月8日）9:00-11:00对E1b理论与计算研究室那一侧的开水间进行除垢清洗，期间暂停使用，请勿进入。
    E2微型教室那边的开水间正常供应热水。
  relevant: true
  hard: ["-7"]
  window: [2025-07-08 09:00, 2025-07-08 11:00]

- id: u-c-barrierfree-lift
  map: cad
  category: vertical
  language: mixed
  send_time: 2025-07-08 13:00
  subject: 无障碍电梯/货梯 检修 lift maintenance
  text: |
    7/9 周三 9:00-12:00 无障碍电梯和货梯 (E1c-F1-10 电梯厅) 保养检修，停止使用。
    E2 客梯 (E2-F1-01) 正常运行，请改乘客梯。
  relevant: true
  hard: [无障碍电梯 货梯 E1c-F1-10 电梯厅 空调机房 大厅 E1d-F1-01 电梯厅]
  window: [2025-07-09 09:00, 2025-07-09 12:00]

- id: u-c-e2-lift-stop
  map: cad
  category: vertical
  language: zh
  send_time: 2025-07-09 08:10
  subject: E2客梯故障停用
  text: |
    E2-F1-01电梯厅客梯今早出现故障困人（已解救），现已停用检修，恢复时间另行通知。
    请需要上楼的同学走楼梯或使用E1c电梯厅的无障碍电梯。
  relevant: true
  hard: [电梯厅 门厅 客梯 E2-F1-01 客梯]
  window: [2025-07-09 08:10, open]

- id: u-c-e2-lift-back
  map: cad
  category: end
  language: zh
  send_time: 2025-07-10 17:30
  subject: E2客梯恢复运行
  text: |
    经维保单位检修及特检院复检，E2客梯已于今天17:00恢复运行。感谢大家的耐心！
  relevant: true
  before: [u-c-e2-lift-stop]
  lifted: [电梯厅 门厅 客梯 E2-F1-01 客梯]

- id: u-c-dry-labs-reno
  map: cad
  category: renovation
  language: zh
  send_time: 2025-07-07 09:40
  subject: 测试实验研究室（干）改造施工
  text: |
    E1d-F1-03 至 E1d-F1-06 四间测试实验研究室（干）自7月8日8:00起至7月12日18:00进行通风系统改造，
    施工期间禁止进入。两间湿实验室（E1d-F1-13、E1d-F1-14）照常使用。
  relevant: true
  hard: [E1d-F1-03 测试实验研究室（干）, E1d-F1-04 测试实验研究室（干）, E1d-F1-05 测试实验研究室（干）, E1d-F1-06 测试实验研究室（干）]
  window: [2025-07-08 08:00, 2025-07-12 18:00]

- id: u-c-micro-showcase
  map: cad
  category: crowd
  language: zh
  send_time: 2025-07-10 10:00
  subject: 微型教室课程展示
  text: |
    明天（7/11）13:30-16:30 本科生课程项目展示在E2-F1-04至E2-F1-10几间微型教室进行，
    参观人员较多，各教室门口会排队，无关人员和设备请尽量避开这一片。
  relevant: true
  soft: [E2-F1-05 E2-F1-04 微型教室 微型教室, E2-F1-07 E2-F1-06 微型教室, E2-F1-08 微型教室, E2-F1-09 微型教室, E2-F1-10 微型教室]
  window: [2025-07-11 13:30, 2025-07-11 16:30]

- id: u-c-net-theory
  map: cad
  category: network
  language: mixed
  send_time: 2025-07-08 16:00
  subject: "[信息中心] 理论与计算研究室 网络改造"
  text: |
    7/9 14:00-18:00 对 E1b-F1-07、E1b-F1-08 两间理论与计算研究室进行网络改造 (cabling + new AP)，
    期间 Wi-Fi 和有线网络均可能中断。其他房间不受影响。
  relevant: true
  soft: [E1b-F1-07 理论与计算研究室, E1b-F1-08 理论与计算研究室]
  window: [2025-07-09 14:00, 2025-07-09 18:00]

- id: u-c-balcony-lock
  map: cad
  category: security
  language: zh
  send_time: 2025-07-09 19:00
  subject: 阳台门禁故障 暂时锁闭
  text: |
    一楼阳台门禁读卡器故障，为安全起见阳台门暂时锁闭，维修完成前请勿进入阳台。
  relevant: true
  hard: [阳台]
  window: [2025-07-09 19:00, open]

- id: u-c-m1528-leak
  map: cad
  category: weather
  language: zh
  send_time: 2025-07-07 20:30
  subject: 暴雨漏水 通道M1528暂停通行
  text: |
    受今晚暴雨影响，通道M1528顶部漏水，地面积水湿滑，现已拉警戒线，禁止通行，雨停并清理完毕后恢复。
    教学实验室请从走道一侧进入。
  relevant: true
  hard: [通道 M1528]
  window: [2025-07-07 20:30, open]

- id: u-c-ladies-room
  map: cad
  category: negative
  language: mixed
  send_time: 2025-07-10 07:50
  subject: 女卫生间维修 (会议室旁)
  text: |
    今天 8:00-12:00 维修会议室旁边、E1d 办公室那头的女卫生间，暂停使用 closed。
    旁边的男卫生间正常使用，其他卫生间也不受影响。
  relevant: true
  hard: [女卫生间]
  window: [2025-07-10 08:00, 2025-07-10 12:00]

- id: u-c-shower-night
  map: cad
  category: time
  language: zh
  send_time: 2025-07-08 15:00
  subject: 淋浴间管道疏通（夜间）
  text: |
    今晚22:00至明早6:00疏通淋浴间下水管道，期间淋浴间关闭，请勿进入。
  relevant: true
  hard: [淋浴]
  window: [2025-07-08 22:00, 2025-07-09 06:00]

- id: u-c-canteen
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 07:00
  subject: 食堂暑期营业时间调整
  text: |
    暑期（7月7日-8月31日）食堂营业时间调整为：早餐7:00-8:30，午餐11:00-12:30，晚餐17:00-18:30。
  relevant: false

- id: u-c-dorm-wifi
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-10 20:00
  subject: 宿舍区 Wi-Fi 账号升级
  text: |
    宿舍区 campus Wi-Fi 将于 7/14 升级为 802.1X 认证，请提前在 self-service portal 绑定设备。教学楼不受影响。
  relevant: false

- id: u-c-e3-foreign
  map: cad
  category: foreign
  language: zh
  send_time: 2025-07-08 08:00
  subject: E3楼电梯停运
  text: |
    E3楼（生命学院）1号、2号电梯7月8日-7月9日维保停运，请前往E3的师生提前安排。
  relevant: false

- id: u-c-storage-inventory
  map: cad
  category: service
  language: zh
  send_time: 2025-07-09 09:20
  subject: 丙类储藏间物资清点
  text: |
    7月10日（周四）9:00-12:00 对E2-F1-03丙类储藏间进行物资清点，清点期间储藏间及门口堆放物资，禁止进入。
    需要领用耗材的老师请到会议室找资产管理员登记领取。
  relevant: true
  hard: [微型教室 微型教室 女卫生间 男卫生间 E2-F1-03 丙类储藏]
  window: [2025-07-10 09:00, 2025-07-10 12:00]

- id: u-c-teaching-lab-disinfect
  map: cad
  category: cleaning
  language: zh
  send_time: 2025-07-11 10:00
  subject: 教学实验室消杀
  text: |
    本周六（7/12）8:00-14:00 对E1c-F1-01、E1c-F1-05、E1c-F1-06、E1c-F1-08四间教学实验室进行熏蒸消杀，
    熏蒸期间门窗封闭，严禁入内。未编号的教学实验室不做消杀，可以正常使用。
  relevant: true
  hard: [E1c-F1-01 教学实验室, E1c-F1-05 教学实验室, E1c-F1-06 教学实验室, E1c-F1-08 教学实验室]
  window: [2025-07-12 08:00, 2025-07-12 14:00]

- id: u-c-ahu-e2f115
  map: cad
  category: maintenance
  language: en
  send_time: 2025-07-09 14:30
  subject: Air handling unit service - E2-F1-15
  text: |
    The air handling unit in plant room E2-F1-15 will be serviced on Thursday 10 July from 13:00
    until the repair is done (probably late afternoon). Technicians only. The micro classrooms next door
    stay in use, although they may be a bit warm.
  relevant: true
  hard: [E2-F1-15 空调机房]
  window: [2025-07-10 13:00, open]

- id: u-c-newsletter
  map: cad
  category: closure
  language: zh
  send_time: 2025-07-07 08:20
  subject: 学院一周简讯（7.7-7.13）
  text: |
    【学院一周简讯】
    1. 7月8日（周二）10:00 会议室召开安全工作例会，请各课题组安全员参加。
    2. 7月9日（周三）全天，E1d-F1-07 更换地板，房间关闭，请勿入内。
    3. 暑期校车时刻表已更新，详见校园网。
    4. 开水间热水器夜间（23:00后）将自动断电节能。
  relevant: true
  hard: [E1d-F1-07]
  window: [2025-07-09 00:00, 2025-07-09 23:59]

- id: u-c-heat-warning
  map: cad
  category: irrelevant
  language: en
  send_time: 2025-07-11 11:00
  subject: Heat warning - stay hydrated
  text: |
    The weather bureau issued an orange heat warning for Saturday (up to 38°C). Please drink enough
    water and avoid outdoor activities around noon. Indoor areas are air-conditioned as usual.
  relevant: false

- id: u-c-wet-lab-sign
  map: cad
  category: closure
  language: en
  send_time: 2025-07-10 12:00
  subject: "E1d-F1-13 wet lab: chemical spill - KEEP OUT"
  text: |
    KEEP OUT. Minor chemical spill in wet lab E1d-F1-13 (测试实验研究室（湿）). Cleaning in progress,
    re-entry only after EHS clearance. Wet lab E1d-F1-14 next door is fine.
  relevant: true
  hard: [测试实验研究室（湿） E1d-F1-13]
  window: [2025-07-10 12:00, open]

# ---------------------------------------------------------------- more irrelevant ones
- id: u-p-coffee-machine
  map: paper
  category: irrelevant
  language: en
  send_time: 2025-07-10 14:10
  subject: New coffee machine in the D sector
  text: |
    Good news for caffeine lovers: a new coffee machine has been installed next to meeting room 1D-101.
    It accepts campus cards. Please rinse your cups, the cleaning staff will thank you.
  relevant: false

- id: u-p-lost-found
  map: paper
  category: irrelevant
  language: zh
  send_time: 2025-07-11 09:30
  subject: 失物招领：1B-105教室捡到U盘
  text: |
    昨天在1B-105教室捡到一个黑色U盘（32G），失主请到一楼大厅服务台认领，认领时请说明U盘内容。
  relevant: false

- id: u-u-mars-group-meeting
  map: utm
  category: irrelevant
  language: mixed
  send_time: 2025-07-09 20:15
  subject: "Mars Lab group meeting 周四 moved to 1D-205"
  text: |
    Hi all，本周四 group meeting 改到 1D-205 开，10:00 开始，每人 5 min update。
    Pizza 我来订 :) —— Hao
  relevant: false

- id: u-u-visa-office
  map: utm
  category: irrelevant
  language: en
  send_time: 2025-07-08 14:30
  subject: International office - residence permit renewals
  text: |
    Dear international staff and students, the international office will process residence permit
    renewals on Tuesday and Thursday afternoons in July. Please bring your passport and a photo.
  relevant: false

- id: u-u-typhoon-over
  map: utm
  category: irrelevant
  language: zh
  send_time: 2025-07-10 08:00
  subject: 台风预警解除后的卫生提示
  text: |
    台风已远离上海，请各课题组自查实验室窗户、空调外机是否有损坏，如有问题请报修至后勤热线。
    今天起正常上班上课。
  relevant: false

- id: u-d-hr-holiday
  map: demo
  category: irrelevant
  language: de
  send_time: 2025-07-10 09:15
  subject: Urlaubsantraege fuer August
  text: |
    Liebe Kolleginnen und Kollegen, bitte reicht eure Urlaubsantraege fuer August bis zum 18.7. im
    HR-Portal ein. Bei Fragen: Frau Dubois, Raum 2A-204.
  relevant: false

- id: u-d-reading-group
  map: demo
  category: irrelevant
  language: zh
  send_time: 2025-07-08 18:30
  subject: 读书会 周四晚 2B-203
  text: |
    本周四19:00在2B-203会议室举办读书会，本期共读《机器人学导论》第三章，欢迎大家带零食参加～
  relevant: false

- id: u-c-bus-schedule
  map: cad
  category: irrelevant
  language: zh
  send_time: 2025-07-07 18:00
  subject: 暑期班车时刻调整
  text: |
    暑期（7月7日起）交通班车调整为每日两班：8:00 从人民广场发车，17:30 从校园东门返程。
  relevant: false

- id: u-c-printer
  map: cad
  category: irrelevant
  language: mixed
  send_time: 2025-07-11 14:00
  subject: 打印机 driver 更新
  text: |
    各位老师：E1d 办公室共享打印机驱动已更新，如无法打印请重新安装 driver（内网下载）。有问题找 IT 小刘 分机 8123。
  relevant: false

- id: u-d-cv-lab-demo
  map: demo
  category: irrelevant
  language: en
  send_time: 2025-07-11 10:30
  subject: CV lab demo session (1C-106) - all welcome
  text: |
    The computer vision lab (1C-106) shows its latest demos on Friday 14:00-15:00 inside the lab.
    Drop by anytime; no registration needed.
  relevant: false

