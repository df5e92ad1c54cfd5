"""What a sentence of a notice means for where a robot may go: the categories of notice.

Each category has an effect and cues, general words of that category (never a phrase
taken from one notice); docs/COPILOT.md states the same table.

========================  ======  =========================================================
category                  effect  cues (stems)
========================  ======  =========================================================
closure                   hard    closed, shut, locked, no entry, off limits, restricted...
renovation                hard    renovate, construct, refurbish, rebuild, demolish, build
safety                    hard    drill, evacuate, alarm, fire, leak, spill, flood, hazard
prohibition               hard    do not enter/use/take/go/cross, must not, keep away
outage                    hard    out of service/order, not operating, broken, stopped:
                                  vertical transport only, or a place without a service
crowd                     soft    party, ceremony, reception, exhibition, fair, tour, guests
works                     soft    maintenance, repair, technicians, painters, ladders
cleaning                  soft    cleaning, waxing, polishing, wet floor, slippery
avoidance                 soft    avoid, refrain, stay clear, minimise
weather                   soft    rain, storm, snow, ice, heat, cold, smog, air quality:
                                  the outdoor areas; hard with "stay indoors", "do not go
                                  out"
end                       lifts   reopened, cancelled, completed, back in service (not in
                                  the future tense)
========================  ======  =========================================================

Sentences about a service that does not block passage (network, Wi-Fi, e-mail, printers,
phones, hot water, payroll, software) keep only their closure, renovation, safety and
prohibition cues; a clause naming a facility the map does not hold (canteen, dormitory,
gym, library, stadium, another campus or building) names no place of the map. Clauses
that say a place stays available ("remains open", "works normally") restrict nothing.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, FrozenSet, Optional, Tuple

from .segment import CJK, CJK_RE, compact

HARD, SOFT = "hard", "soft"


@dataclass(frozen=True)
class Category:
    """One kind of notice: its effect and its cue patterns (on normalised text)."""

    name: str
    effect: str
    cues: Tuple[str, ...]


CLOSURE = Category("closure", HARD, (
    r"clos(?:e|ed|es|ure|ures|ing)", r"shut(?:\s+down)?", r"locked", r"no entry",
    r"no access(?! restrictions?)", r"inaccessible", r"not (?:be )?(?:accessible|entered)",
    r"off limits",
    r"out of bounds", r"restricted", r"forbidden", r"prohibited", r"sealed(?: off)?",
    r"cordon\w*", r"barricad\w*", r"fenced off", r"(?<!partly )(?<!partially )blocked",
    r"(?<!partly )(?<!partially )block(?:s|ing)?(?= (?:the|off|access|all|both|this|that|it)\b)",
    r"no (?:through[- ]?traffic|passage|thoroughfare|way through)",
    r"only (?:for )?(?:authori[sz]ed|badge holders)",
    r"only (?:\w+ ){1,3}(?:may|can|are allowed to|is allowed to) (?:enter|use|access|pass)",
    r"(?:authori[sz]ed|registered) (?:\w+ )?only",
    r"(?:authori[sz]ed (?:personnel|persons|staff)|technicians|workers|crews?) only"))
RENOVATION = Category("renovation", HARD, (
    r"renovat\w*", r"construct\w*", r"refurbish\w*", r"rebuil\w*", r"demoli\w*",
    r"remodel\w*", r"build", r"builds", r"being built"))
SAFETY = Category("safety", HARD, (
    r"drills?", r"evacuat\w*", r"alarms?", r"fire(?!\s+(?:extinguisher|door|safety))",
    r"leak\w*", r"spill\w*", r"flood\w*", r"hazard\w*", r"emergenc\w*", r"fumigat\w*",
    r"pest control", r"asbestos", r"toxic"))
PROHIBITION = Category("prohibition", HARD, (
    r"(?:do|must|should|may) not (?:take|use|enter|go|cross|pass|walk|drive)",
    r"don t (?:take|use|enter|go|cross|pass|walk|drive)", r"never (?:enter|use|take)",
    r"keep (?:away|out|off)", r"stay (?:away|out|off)", r"not (?:to )?(?:be )?allowed",
    r"(?:must|has to|have to) be kept (?:completely |fully |entirely )?(?:clear|free)",
    r"keep (?:it|them|this|the \w+) (?:completely |fully |entirely )?clear(?= of| no\b)",
    # a delivery robot told not to deliver there
    r"(?:do|must|should|may) not (?:try to )?(?:deliver|bring|send)",
    r"don t (?:try to )?(?:deliver|bring|send)",
    r"not (?:to )?be used", r"(?<!\bis )(?<!\bare )(?<!\bwas )(?<!\bwere )not used",
    r"(?:cannot|can not|can t|could not) be (?:used|entered|accessed|passed)",
    r"(?:is|are|will be) reserved (?:exclusively |only )?for",    # 'lift 2 is reserved for …'
    # a ban on who or what may pass ('no walking, no trolleys, no robots')
    r"\bno (?:walking|pedestrians|(?:\w+ )?(?:robots?|trolleys?|carts?))\b",
    # nobody may pass, or only a group ('nobody except candidates may enter these rooms')
    r"\b(?:nobody|no one)(?: \w+){0,8}? (?:may|can|should|must|is allowed to|is permitted "
    r"to) (?:\w+ )?(?:enter|use|access|pass|walk|drive|go)\b",
    r"\b(?:nobody|no one) (?:goes |gets |comes |walks )?in\b(?! (?:the|charge|favou?r|time|"
    r"here|there|our|this)\b)"))                      # 'nobody in please', 'nobody goes in'
OUTAGE = Category("outage", HARD, (
    r"out of (?:service|order|operation)", r"outages?",
    r"not (?:be )?(?:in service|in operation|operat\w*|work\w*|running|run|available)",
    r"unavailable", r"stopped", r"suspended",
    r"no (?:\w+ ){1,2}(?:will be|is|are|be) (?:available|in service|in operation|running)",
    r"interrupted", r"broken(?: down)?",
    r"(?:is|are|be|go|goes) down", r"shut down", r"(?:switched|turned|powered) (?:off|down)",
    r"(?:is|are|be) off (?=on|from|between|during|for|until|today|tonight|tomorrow)"))
CROWD = Category("crowd", SOFT, (
    r"part(?:y|ies)", r"celebrat\w*", r"ceremon\w*",
    r"(?<!\bat the )reception(?!\s+desk)",               # not 'kept at the reception'
    r"gathering\w*", r"crowd\w*", r"exhibition\w*", r"fairs?", r"festival\w*",
    r"concerts?", r"tours?", r"touring", r"visitors", r"open day", r"guests",
    r"poster sessions?",
    r"queue\w*", r"busy"))
WORKS = Category("works", SOFT, (
    r"maintenance", r"maintain\w*", r"repair\w*", r"technicians?", r"electricians?",
    r"plumbers?", r"contractors?", r"workers?", r"painters?", r"(?:re)?painting",
    r"ladders?", r"scaffold\w*", r"works? in progress", r"working", r"nois[ey]\w*"))
CLEANING = Category("cleaning", SOFT, (
    r"clean\w*", r"wax\w*", r"polish\w*", r"mop\w*", r"wet floors?",
    r"wet(?! labs?\b| laborator\w*)", r"slippery"))          # not the wet labs
AVOIDANCE = Category("avoidance", SOFT, (
    r"avoid\w*(?! (?:any )?(?:confusion|misunderstandings?|doubts?))",   # not 'to avoid confusion'
    r"refrain\w*", r"stay clear", r"keep clear", r"minimi[sz]e",
    r"(?:partly|partially) (?:block|obstruct)\w*",          # 'boxes will partly block it'
    r"only (?:if|when) (?:you )?(?:have to|must|really need to|(?:it is )?necessary)",
    r"(?:do not|don t) (?:linger|loiter|gather|hang around)",
    # not 'a card going around'
    r"(?:route[sd]?|steer(?:s|ed)?|drive[sn]?|go(?:es)?|walk(?:s|ed)?|detour(?:s|ed)?) "
    r"(?:\w+ ){0,5}around"))
WEATHER = Category("weather", SOFT, (
    r"rain\w*", r"storm\w*", r"thunder\w*", r"lightning", r"typhoons?", r"hurricanes?",
    r"snow\w*", r"ic[ey]", r"hail\w*", r"blizzards?", r"gales?", r"strong winds?",
    r"fog\w*", r"heat(?:wave)?", r"heat wave", r"cold(?! rooms?\b| storage| water| drinks?)",
    r"freez\w*", r"frost\w*", r"smog",
    r"haze", r"air quality", r"pollution", r"(?:high|low|extreme) temperatures?"))
_STAY_IN_EN = (r"stay (?:indoors|inside)", r"remain (?:indoors|inside)",
               # 'all outdoor robot deliveries are suspended'
               r"outdoor (?:\w+ ){0,2}(?:activities|deliveries|delivery|work|trips) (?:\w+ ){0,2}"
               r"(?:suspended|cancelled|canceled|stopped|not allowed)",
               r"not (?:to )?go (?:out|outside|outdoors)", r"don t go (?:out|outside|outdoors)",
               r"no outdoor")
_END_EN = (r"re ?open(?:s|ed|ing)?", r"(?:is|are) open again", r"open again",
           r"back (?:in|into|to) (?:service|operation|use|normal)",
           r"(?:has|have) been (?:cancel+ed|called off|lifted|completed|finished|repaired|"
           r"fixed|restored)", r"cancel+ed", r"called off",
           r"(?:is|are|was|were) (?:now )?(?:complete|completed|finished|over|lifted|restored)",
           r"completed", r"finished",
           r"no longer (?:closed|restricted|in effect)", r"resumed", r"all[- ]clear",
           r"(?:is|are) (?:running|working|operating)(?: normally)? again",
           r"(?:is|are) (?:now )?back\b(?! to)",
           r"(?:is|are|was|were) (?:now )?(?:repaired|fixed)",
           r"(?<!be )(?<!been )(?:repaired|fixed)$",        # a title: 'Lift E2 repaired'
           r"can (?:now )?be (?:accessed|used|entered|reached) again",
           r"entwarnung")
FUTURE = r"\b(?:will|shall|going to)\b"
# a service a place keeps ('the lobby keeps full Wi-Fi coverage')
_KEPT_SERVICE = (r"keeps? (?:its |their )?(?:full |normal )?(?:wi fi |network |power )?"
                 r"(?:coverage|service|access|supply)")
KEPT_SERVICE = re.compile(rf"\b{_KEPT_SERVICE}\b")
_AVAILABLE_EN = (r"can (?:still )?be (?:accessed|used|reached|entered)", r"remains? open",
                 r"stays? open",
                 r"will (?:still )?be open(?![^.]{0,50}\bonly\b)",
                 r"(?:is|are) (?:still )?open(?! again)(?![^.]{0,50}\bonly\b)",   # not '… only'
                 r"(?:is|are|remains?|still) (?:available|bookable)", r"(?:is|are) not used\b",
                 r"not (?:be )?affected", r"unaffected",
                 r"(?:does|do|did|will) not (?:affect|concern|involve|include)\b",  # active voice
                 r"(?:is|are|remains?) accessible", r"as usual",
                 r"(?:works?|runs?|operates?|operating|working|running|open|opened) normally",
                 r"as normal", r"keeps? (?:its|their|working|running|open)",
                 _KEPT_SERVICE,
                 r"(?:is|are) (?:fine|ok|okay|in order)", r"(?:ist|sind) in ordnung",
                 r"not (?:part of|included in|involved in|concerned)", r"(?:is|are) excluded",
                 r"(?:is|are|will be) not (?:used|needed|touched|occupied|blocked) by",
                 r"nicht beteiligt", r"nicht (?:teil|bestandteil)", "不参加", "不参与", "不包括",
                 "不涉及", "不在此次", "不在本次",
                 r"the rest of", r"remaining (?:areas|rooms|floors)", r"der rest", "其余",
                 "其他区域")
# 'wireless' of the network, not of a gadget ('无线耳机', 'wireless mouse')
_GADGETS = r"earphones?|headphones?|headsets?|mouse|mice|keyboards?|chargers?|charging|mic\w*"
_WIRELESS_EN = rf"wireless(?! (?:{_GADGETS}))"
_WIRELESS_ZH = "无线(?!耳机|鼠标|键盘|充电|话筒|麦克风|耳麦)"
_SERVICES_EN = (r"wi ?fi", _WIRELESS_EN, r"network\w*", r"internet", r"e ?mails?", r"printers?",
                r"printing", r"copiers?", r"payroll", r"telephones?", r"phones?", r"hot water",
                r"water supply", r"boilers?", r"software", r"systems?", r"servers?",
                r"websites?", r"portal", r"vpn", r"accounts?", r"projectors?", r"databases?",
                r"(?:copy|coffee|vending|washing) machines?", r"microwaves?", r"fridges?",
                r"water dispensers?", r"photocopiers?")
_FOREIGN_EN = (r"canteens?", r"cafeterias?", r"dining halls?", r"restaurants?",
               r"dormitor(?:y|ies)", r"dorms?", r"residence halls?", r"residences?",
               r"student (?:centre|center)s?", r"gym(?:nasium)?s?", r"stadiums?",
               r"sports? (?:centre|center|field|hall|ground)s?", r"athletic (?:centre|center)s?",
               r"(?:student )?activity (?:centre|center)s?",
               r"swimming pools?", r"(?:badminton|tennis|basketball) courts?",
               r"(?:university )?librar(?:y|ies)", r"clinics?", r"hospitals?", r"car parks?",
               r"parking (?:lot|area|garage)s?", r"administration building", r"other campus\w*",
               r"\w+ campus", r"buildings? (?:no )?\d+", r"(?:no|number) \d+ building",
               r"their (?:own )?building")

# a ban not hedged by 'better' or 'if you can' ('最好也别从那边过' is a request, soft)
_UNHEDGED = "(?<!尽量)(?<!最好)(?<!尽量也)(?<!最好也)(?<!最好还是)(?<!尽量还是)"
# the same categories in German (folded: umlauts as oe/ae/ue) and Chinese: general words
# of each category, never a phrase of one notice
_DE_ZH: Dict[str, Tuple[str, ...]] = {
    "closure": (r"geschlossen", r"schliess(?:t|en|ung\w*)", r"gesperrt", r"sperrung\w*",
                r"abgesperrt", r"kein (?:durchgang|durchkommen)", r"(?<!teilweise )blockiert",
                r"(?<!teilweise )versperrt", r"versiegelt", "封存",
                r"kein zutritt", r"zutritt verboten", r"nicht zugaenglich", r"verschlossen",
                "关闭", "封闭", "封锁", "锁闭", "停止开放", "暂停开放", "不开放", "禁止通行",
                "暂停通行", "停止通行",
                "禁止进入", "禁止入内", "围挡", "隔离", "闭馆", "无法通行", "不能通行", "锁定",
                "上锁", "无法进出", "无法进入", "不能进入", "不能进出",
                "只允许[^，。；]{0,12}进入", "仅限[^，。；]{0,12}进入", "仅允许[^，。；]{0,12}进入",
                r"nur (?:fuer )?(?:befugte|berechtigte)"),
    "renovation": (r"renovier\w*", r"umbau\w*", r"bauarbeiten", r"baustelle\w*",
                   r"sanier\w*", "装修", "翻新", "施工(?!材料|物料|垃圾|废料)", "改造", "拆除", "改建", "扩建"),
    "safety": (r"[a-z]+uebung\w*", r"evakuier\w*",       # a drill, not the tutorial (Übung)
               r"brand(?:\b|alarm\w*|melde\w*|uebung\w*|geruch|gefahr|schaden)",
               r"feueralarm", r"wasserschaden",
               r"gefahr\w*", r"notfall", "演练", "疏散", "火灾", "火警", "漏水", "泄漏",
               "渗水", "积水", "危险", "应急", "有毒", "熏蒸", "消杀", "灭虫", "漏电"),
    "prohibition": (r"nicht (?:zu )?betreten", r"betreten verboten", r"nicht (?:benutzen|benutzt)",
                    r"nicht (?:hinein|herein|rein)(?:gehen|kommen|fahren)", r"nicht eintreten",
                    r"(?:kann|koennen) nicht (?:benutzt|genutzt|betreten|befahren) werden",
                    # access for one group only ('Zutritt nur für Prüflinge')
                    r"zutritt (?:\w+ ){0,5}nur (?:fuer|für)",
                    r"darf (?:\w+ ){0,4}nur (?:vom|von) (?:\w+ ){0,3}betreten werden",
                    r"darf (?:\w+ ){0,6}nur (?:der |die |das |den )?(?:\w+ ){0,2}betreten\b",
                    r"nur (?:fuer|für) (?:\w+ ){1,3}(?:zugaenglich|erlaubt|gestattet)",
                    r"keine (?:\w+ )?roboter",
                    r"niemand (?:\w+ ){0,6}(?:darf|kann|soll) (?:\w+ ){0,8}?(?:betreten|benutzen|"
                    r"nutzen|hinein|rein)\b",
                    r"(?<=darf |kann |soll )niemand (?:\w+ ){0,12}?(?:betreten|benutzen|nutzen|"
                    r"hinein|rein)\b",
                    r"keine (?:\w+ )?(?:lieferung\w*|zustellung\w*|pakete)",
                    "(?:不要|别|请勿|不得)(?:往[^，。；]{0,4})?送",
                    r"verboten", r"untersagt", "禁止", "请勿进入", "请勿通行", "不得进入",
                    "不得通行", "严禁", "勿入", "不要进入", "不要通行", "请勿使用", "不得使用",
                    "(?:请勿|不要|不得)[^，。；]{1,4}进入",          # '请勿开门进入'
                    "闲人免进", "非请勿入",
                    _UNHEDGED + "(?:不要|别|不准|不许|请勿|不得)再?进(?:去|来|门)?(?![行度展一入步])",
                    _UNHEDGED + "(?:不要|别|不准|不许|请勿)(?:走|经过|通过)(?:那里|这里|那边|这边|那儿|这儿|那段|这段)",
                    _UNHEDGED + "(?:不要|别|不准|不许|请勿)去(?![掉除])",   # '别去阳台'
                    "谢绝入内", "谢绝进入", "谢绝[^，。；]{1,12}(?:进入|入内)",
                    "(?:不得|不准|不许|不要|请勿|严禁)入内",
                    # '千万别从 M1528 走' (not the hedged '尽量别从这条走廊过')
                    _UNHEDGED + "(?:别|不要|不准|不许|请勿)从[^，。；]{1,16}(?:走|过|经过|通过)"),
    "outage": (r"ausser betrieb", r"defekt", r"abgeschaltet", r"ausgeschaltet", r"stillgelegt",
               r"nicht zur verfuegung",
               r"kein\w* (?:\w+ )?zur verfuegung", r"gestoert", r"nicht in betrieb", r"ausfall\w*",
               "停用", "停运", "暂停使用", "故障", "停止运行", "无法使用", "不能使用",
               "停止使用", "暂停运行", "中断"),
    "crowd": (r"feier\w*", r"veranstaltung\w*", r"tag der offenen tuer",
              r"(?<!\bam )(?<!\bbeim )empfang",          # not the desk: 'am Empfang'
              r"besucher\w*", r"gaeste\w*",
              r"ausstellung\w*", r"fuehrung\w*", r"andrang", r"(?:sehr |ueber)voll",
              r"packed", r"full of people", r"viele (?:leute|menschen|personen|besucher)",
              r"menschenmenge\w*", r"gedraenge", "人很多", "人员密集", "聚会", "典礼", "仪式", "展览",
              "参观", "访客", "来宾", "嘉宾", "人多", "拥挤", "招聘会", "开放日",
              "晚会", "庆祝", "人流", "排队",
              "排(?:长|很长的)队", "大型活动", "很挤", "挤满", "比较挤", "会挤", "人[会将]?(?:非常|很|较|特别|比较)?多",
              "摊位", "(?:人员|学生|家长|访客|游客|观众|同学|师生)们?(?:会|将)?(?:非常|很|较|特别|比较)多",
              "(?:很多|大量|许多|众多)的?(?:人|学生|家长|访客|游客|观众|同学|师生|参观者|人员)"),
    "works": (r"wartung\w*", r"reparatur\w*", r"handwerker\w*", r"techniker\w*",
              r"geruest\w*", r"malerarbeiten", r"laerm\w*", r"arbeiten", r"(?:ge)?strichen",
              r"streicharbeiten", r"anstrich\w*", "维修", "检修",
              "维护", "保养", "维保", "工人", "梯子", "脚手架", "粉刷", "油漆", "噪音", "作业",
              "安装", "布线", "割接", "调试"),
    "cleaning": (r"reinigung\w*", r"gereinigt", r"gewachst", r"nass", r"rutschig",
                 "清洁", "保洁(?!阿姨|员|人员|工|大姐|师傅|公司)",     # (not the cleaner herself)
                 "打蜡", "拖地", "清洗", "湿滑", "地滑", "消毒", "地面湿",
                 "[很太较]滑"),
    "avoidance": (r"(?:ver)?meide[nt]?", r"umgehen", r"(?:moeglichst|nach moeglichkeit|wenn "
                  r"moeglich) nicht (?:zu )?(?:benutzen|nutzen|betreten|durchqueren|durchfahren|"
                  r"befahren|begehen)", r"(?:moeglichst|nach moeglichkeit|wenn moeglich) keine "
                  r"(?:\w+ )?(?:transporte|fahrten|durchfahrten|wagen|roboter|lieferungen)",
                  r"teilweise (?:blockier|versperr)\w*",
                  r"nur wenn (?:es )?(?:unbedingt )?(?:noetig|notwendig|erforderlich)",
                  "非必要(?:不要|请勿|勿|不)", "绕行", "避开", "避让", "尽量不要",
                  "尽量避免", "绕一下", "绕着走", "绕路",
                  "(?:不要|请勿|勿|别)在[^，。；]{0,30}(?:逗留|停留|聚集|喧哗)",     # not to linger
                  "(?:不要|请勿|勿|别)(?:逗留|停留|聚集)",
                  "避免", "减少(?:通行|逗留|停留)", "绕开", "(?:尽量|最好)(?:也|还是|都)?(?:别|不要)",
                  r"frei ?(?:zu ?)?halten",
                  r"freizuhalten"),
}
_GERMAN_COMPOUND = re.compile(r"^[a-z]")      # German cues also end a compound word


def _compound(cue: str) -> str:
    """'reinigung\\w*' also in 'Grundreinigung', 'wartung' in 'Lüftungswartung'."""
    return r"\w*" + cue if _GERMAN_COMPOUND.match(cue) and " " not in cue else cue


for _cat in (CLOSURE, RENOVATION, SAFETY, PROHIBITION, OUTAGE, CROWD, WORKS, CLEANING,
             AVOIDANCE):
    object.__setattr__(_cat, "cues", _cat.cues + tuple(_compound(c) for c in _DE_ZH[_cat.name]))
WEATHER = Category("weather", SOFT, WEATHER.cues + (
    r"regen\w*", r"sturm\w*", r"gewitter\w*", r"unwetter\w*", r"schnee\w*", r"glatteis",
    r"hitze\w*", r"nebel", "暴雨", "大雨", "台风", "雷电", "雷雨", "降雪", "冰冻", "结冰",
    "高温", "寒潮", "大风", "雾霾", "大雾", "下雨", "降雨", "冰雹"))
STAY_IN: Tuple[str, ...] = _STAY_IN_EN + (
    r"drinnen bleiben", r"nicht ins freie", "留在室内", "不要外出", "避免外出", "减少外出",
    "请勿外出", "(?:暂停|停止)(?:在|于)?(?:户外|室外)", "不得外出", "禁止外出", "不得驶出",
    "(?:请勿|不要|别|不得|禁止)(?:前往|去|到)(?:室外|户外)", "(?:户外|室外)[^，。；]{0,8}(?:暂停|停止|取消)",
    "(?:不要|不得|请勿|禁止|别)(?:出楼|出门|离开大楼)", r"aussen\w* (?:\w+ ){0,2}(?:eingestellt|ausgesetzt)")
END: Tuple[str, ...] = _END_EN + (
    r"wieder (?:(?:fuer alle|fuer alle nutzer\w*|vollstaendig|komplett|uneingeschraenkt|"
    r"normal) )?(?:geoeffnet|offen|in betrieb|freigegeben|frei|verfuegbar|nutzbar|begehbar|"
    r"zugaenglich)", r"wieder (?:genutzt|benutzt|betreten) werden", r"(?:ist|sind) behoben",
    r"entfallen", r"entfaellt",
    r"(?:funktionier\w*|laeuft|laufen|geht|gehen|faehrt|fahren) (?:\w+ ){0,4}wieder",
    "(?:打扫|清扫|清洁|保洁|施工|维修|检修|安装|修)完(?:毕)?了", "已经?(?:装|修|弄|做|处理|铺)好",
    "(?:今天|今日|即日|现在)起(?:正常|恢复|重新)?开放",
    "已经?(?:装|修|弄|做|检|干|打扫|清扫|施工|维修|检修|安装)完(?!成前)", "(?:可以|能)(?:正常)?进(?:去|入|出)?了",
    "(?:现在|已经?)(?:可以|能)(?:正常)?(?:进出|进入|使用|通行)", "现在(?:开放|恢复)", "现已(?:开放|恢复|可(?:以)?(?:正常)?使用)",
    "完工", "竣工", r"aufgehoben", r"abgesagt",
    r"beendet", r"abgeschlossen", "恢复开放", "重新开放", "恢复使用", "恢复正常", "已修复",
    "已完成", "已结束", "已取消", "取消", "解除", "恢复运行", "恢复通行", "已恢复",
    "已?提前(?:结束|完成|完工)", "已(?:提前)?(?:完工|完成|结束|完毕)",
    "已?(?:修好|修复|弄好|处理好|搞定)了", "已修好", "(?:可以|能)正常(?:走|用|使用|通行|进出|进入)了")
FUTURE = r"\b(?:will|shall|going to|wird|werden)\b|将|预计"
AVAILABLE: Tuple[str, ...] = _AVAILABLE_EN + (
    r"nicht betroffen", r"wie gewohnt", r"(?:bleibt|bleiben|weiterhin) (?:offen|geoeffnet|"
    r"nutzbar|zugaenglich|erreichbar|begehbar|passierbar|befahrbar)",
    r"(?:bleibt|bleiben) (?:\w+ ){0,3}frei\b",
    r"normal geoeffnet", r"(?:wird|werden) nicht (?:benutzt|genutzt)\b(?! werden)",
    r"(?:ganz )?normal (?:nutzbar|benutzbar|zugaenglich|begehbar)",
    "不受影响", "照常", "正常开放", "正常使用", "正常运行", "正常(?:上课|办公|营业|工作)",
    "仍可", "仍然开放", "如常", "不影响", "不封闭", "不关闭", "正常通行", "可正常", "可以通行",
    "可通行", "可以正常", "正常通过", r"nicht gesperrt",
    "(?<!恢复)(?<!不)正常$", "(?<!恢复)一切正常",       # '二楼大厅和D区走廊正常': a clause ending so
    r"not (?:be )?closed", r"(?:remains?|stays?) (?:passable|accessible|usable)",
    r"(?:remains?|stays?|are|is) in (?:normal |regular )?use")
# a clause denying any restriction ('no access restrictions', 'keine Einschränkungen',
# '不影响通行'): its places, or with none the soft ones of the sentence before, stay open
UNRESTRICTED = (r"no (?:\w+ )?restrictions?", r"keine (?:\w+ )?einschraenkung\w*",
                "无(?:通行)?限制", "没有(?:任何)?(?:通行)?限制", "不影响(?:正常)?通行")
AVAILABLE += UNRESTRICTED
SERVICES: Tuple[str, ...] = _SERVICES_EN + (
    r"netzwerk\w*", r"wlan", r"drucker\w*", r"warmwasser", r"kaffeemaschine\w*", r"kopierer\w*",
    r"kuehlschrank\w*", r"mikrowelle\w*", "网络", _WIRELESS_ZH, "断网", "邮件",
    "打印", "电话", "系统", "服务器", "网速", "热水", "冷水", "供水")
FOREIGN: Tuple[str, ...] = _FOREIGN_EN + (
    r"mensa", r"wohnheim\w*", r"bibliothek", r"turnhalle", r"parkplatz", "食堂", "宿舍",
    "体育馆", "图书馆", "医院", "停车场", "校医院", "其他校区", "学生活动中心", "活动中心",
    r"verwaltungsgebaeude", r"nachbargebaeude", r"gebaeude \d+", r"(?:deren|ihrem) gebaeude",
    r"(?:other|neighbou?ring|next|adjacent) building", "行政楼", "行政中心楼", "行政大楼",
    "[0-9一二三四五六七八九十]+号楼", "隔壁楼", "对面楼", "其他楼", "另一栋")
WARNING = (r"warn\w*", r"alert\w*", r"expected", r"forecast\w*", r"advisory", r"warnung\w*",
           r"erwartet", "预警", "警报", "预报", "警告")
NETWORK = (r"wi ?fi", _WIRELESS_EN, r"network\w*", r"internet", r"wlan", r"netzwerk\w*",
           "网络", _WIRELESS_ZH, "断网", "网速")
# words that make an order a request: a prohibition with one is avoidance (soft)
HEDGES = (r"if (?:at all )?possible", r"where possible", r"whenever possible",
          r"unless (?:necessary|urgent|needed|essential)", r"if you can", r"wenn moeglich",
          r"moeglichst", r"nach moeglichkeit", r"wenn nicht (?:noetig|notwendig)", "非必要",
          "如非必要", "若非必要", "尽量", "尽可能", "如无必要",
          r"kindly", "避让")                  # a polite request ('robots are kindly asked to')
# a closure for a group of people only ('closed to visitors', 'für Besucher geschlossen',
# '不对外开放'): the building's own robot may still pass
FOR_VISITORS = (r"(?:for|to) (?:the )?(?:visitors|guests|the public|public|outsiders|tourists)",
                r"fuer (?:besucher\w*|gaeste|die oeffentlichkeit|externe|touristen)",
                "不对外", "对外关闭", "对访客", "对游客", "对公众", "谢绝参观")
# a notice denying a rumour ('the message about ... is not true', '辟谣：……消息不实'): the
# sentences that report or deny it restrict nothing
DENIAL = (r"rumou?rs?", r"not true", r"untrue", r"false (?:alarm|report|information|news)",
          r"fake news", r"misinformation", r"geruecht\w*", r"falschmeldung\w*",
          r"stimmt nicht", "辟谣", "不实", "谣言", "假消息", "不属实", "误传", "澄清",
          r"clarif(?:y|ies|ication)", r"klarstellung")
# a test of the alarm ('fire alarm test', 'the sirens will be tested', 'Probealarm',
# '消防报警测试'): its alarm words are no hazard (a drill or a stopped lift it names still is)
ALARM_TEST = (r"(?:alarm|sirens?)(?: \w+){0,4} (?:tests?|tested|testing)\b",
              r"tests? (?:only|of the (?:fire )?alarm\w*)", r"only an? (?:\w+ )?test",
              r"probealarm\w*", r"alarmtest\w*", r"nur (?:ein )?(?:\w+ )?test",
              "(?:警报|警铃|报警|消防联动)[^。；\n]{0,6}测试", "仅为测试", "只是测试", "正常测试")
ALARM_WORDS = re.compile(r"^(?:fire|alarms?|sirens?|brandalarm\w*|feueralarm|火警|警报|报警)$")
# a notice correcting an earlier one ('Correction: …', '更正', 'Korrektur'): what it says
# is not affected after all is no longer restricted
CORRECTION = (r"correct(?:ion|ed|ing)", r"korrektur\w*", r"berichtigung\w*", r"korrigiert\w*",
              "更正", "纠正", "修正", "补充通知", "补充说明", r"nachtrag", r"addendum")
# the weekdays, in English and German (folded), for the patterns of days below
_WEEKDAYS_EN = "monday|tuesday|wednesday|thursday|friday|saturday|sunday"
_WEEKDAYS_DE = "montag|dienstag|mittwoch|donnerstag|freitag|samstag|sonntag"
WEEKDAYS = frozenset(f"{_WEEKDAYS_EN}|{_WEEKDAYS_DE}".split("|"))
# a new time for something announced before ('postponed', 'Terminänderung', '改期'): read
# like a correction; 'starts on Thursday instead' gives a time, not an alternative place
RESCHEDULED = (r"postponed", r"rescheduled", r"brought forward", r"pushed back",
               rf"(?:moved|shifted|changed) to (?:the )?(?:next )?(?:{_WEEKDAYS_EN}|tomorrow|"
               r"next week)\b",
               r"(?:is|are) now (?:scheduled|planned|set) for", r"new (?:date|time)\b",
               r"(?:schedule|time|date) change", r"change of (?:schedule|time|date)",
               r"(?:termin|zeit)aenderung\w*", r"verschoben", r"verschiebung", r"vorverlegt",
               r"verlaengert",
               r"(?:has been|is|was|been) extended", "延长",
               "改期", "延期", "推迟", "延后", "顺延", "提前到", "提前至", "时间调整", "时间变更",
               "时间更改", "时间有变")
_TIME_INSTEAD = re.compile(r"\b(?:start|begin|end|finish|take place|taking place|held|last|"
                           rf"open|clos)\w*(?: \w+){{0,5}}? (?:\d+|{_WEEKDAYS_EN}|today|tomorrow|"
                           r"tonight|morning|afternoon|evening|night)(?: \w+){0,3}? instead\b")
# works said not to hinder anyone ('灯具更换（不影响通行）', 'the works do not affect access')
PASSAGE_UNAFFECTED = ("不影响[^，。；]{0,12}?(?:通行|使用)", "(?:无需|不需要|不用|不必)绕行",
                      "通行(?:均|都)?不受(?:任何)?影响", r"no need to (?:avoid|detour|go around|reroute)",
                      r"kein\w* (?:umweg|umleitung) (?:noetig|notwendig|erforderlich)",
                      r"(?:do|does|will) not (?:affect|hinder|block) (?:access|passage|movement|"
                      r"anyone)", r"no (?:impact|effect) on (?:access|"
                      r"passage|movement)", r"(?:beeintraechtigt|behindert) (?:den )?(?:durchgang|"
                      r"zugang|verkehr) nicht")
# a correction keeping the clock of what it corrects ('same time', 'Zeit unverändert', '时间不变')
SAME_TIME = (r"same time", r"(?:time|times|hours|zeit|uhrzeit|zeiten)\w* (?:\w+ )?(?:unchanged|"
             r"unveraendert|the same|gleich)", "时间不变", "时间照旧", "时间没变", "时间同前", "时间保持不变",
             "时间一样", "时间相同", "同一时间", "同样的时间")
# a correction adding to what it corrects, not replacing it ('also on Thursday', '另外')
ADDED = (r"also", r"additionally", r"in addition", r"as well", r"auch", r"zusaetzlich",
         "也", "另外", "增加", "还要")
REPORTED = DENIAL + (r"(?:it is|it was|was|were|has been) (?:said|claimed|reported)",
                     r"reports? (?:that|say\w*)", r"circulat\w*", r"heisst es",
                     "有消息说", "有消息称", "传言", "据传", "网传", "有人说",
                     r"(?:mail|e mail|message|notice|notification)s? (?:about|regarding)",
                     r"(?:yesterday|earlier|previous|last) s? (?:mail|e mail|message|notice)",
                     "之前的通知", "昨天的通知", "此前通知", "上一条通知",
                     r"(?:mail|e mail|nachricht|rundmail|mitteilung) von (?:gestern|heute morgen|"
                     r"letzter woche)", r"nachfragen")
# roles of a clause's places besides "restricted"
# words of a day or time: a thing 'moved to Wednesday' is rescheduled, not relocated
_DAY_WORDS = (_WEEKDAYS_EN + r"|tomorrow|today|tonight|next|later|\d+\b|" + _WEEKDAYS_DE +
              r"|morgen|naechste\w*|januar|februar|maerz|january|february|march|april|"
              r"may|june|july|august|september|october|november|december")
_DAY_WORDS_ZH = r"\s?(?:周|星期|礼拜|下周|明天|后天|今天|今晚|明晚|下午|上午|晚上|[0-9一二三四五六七八九十]+\s?[月日号点:：])"
ALTERNATIVE = (r"instead(?! of (?:the |in the )?(?:morning|afternoon|evening|night|weekend|"
               + _DAY_WORDS + r"))", r"please use", r"detour", r"alternative\w*",
               r"(?<!evacuation )(?<!escape )(?<!emergency )"     # not 'the evacuation route'
               r"(?:go|walk|drive|pass|detour|route\w*|leave|exit|evacuate) (?:via|through|"
               r"by way of)",
               "从[^，。；]{1,30}绕行", "经(?!过)[^，。；]{1,30}绕行",
               "经[^，。；]{1,12}(?:疏散|撤离)", "沿[^，。；]{1,12}(?:疏散|撤离)",
               "从[^，。；]{1,12}(?:疏散|撤离)",
               "走[^，。；]{1,16}(?:过去|通过|绕过去)", "走(?![廊道])[^，。；]{1,16}绕一下", "绕行(?=\\s?[^，。；！？\\s])",
               "可以走(?![了廊道])",                 # '可以走 C区的走道' (not '可以走了')
               "可经[^，。；]{1,30}(?:通行|通过|前往|过去|进出)",      # '可经B区走廊通行'
               r"(?:moved|move|moves|relocated|postponed) to(?! (?:the )?(?:" + _DAY_WORDS + r"))",
               r"verlegt(?! (?:auf|zum|zur|am|an) (?:den )?(?:" + _DAY_WORDS + r"))",
               r"ausweichen (?:auf|in)",
               "(?:改到|改在|移至|搬到|改至|调整到|调整至|调到|换到|移到)(?!" + _DAY_WORDS_ZH + ")",
               "走(?![廊道])[^，。；]{1,30}绕行",
               r"divert\w*", r"reroute\w*", r"stattdessen", r"ausweich\w*", r"umleitung",
               r"bitte (?:(?:den|die|das) )?(?:(?!nicht\b|kein\w*\b)\w+ ){1,3}(?:benutzen|nutzen)",
               "请走", "改走", "绕行至",
               "绕道", "请使用", "请用", "改用", "可使用", "可走", "改道", "请从", "经由", "请改",
               "改乘", "请乘坐", "可乘坐", "^或者?(?:使用|乘坐|改用|走)",   # (…，或使用…电梯)
               "请[^，。；]{0,4}(?:使用|乘坐|坐|改走|先用)",
               "请(?!勿|不)[^，。；勿不]{0,5}(?:到|去|前往)", "请(?!勿|不)[^，。；勿不]{0,10}走(?!廊|道)",
               r"(?:please )?take the \w+ instead", r"please take (?:the )?", r"use the",
               "疏散至", "疏散到", "撤离至", r"evacuated to", r"evakuiert (?:in|nach|zum|zur)")
_INSTEAD = (r"instead", r"stattdessen", "改为", "改走", "改用", "改乘")
LOCATION = (r"collect\w*", r"pick(?:ed)? up", r"hand(?:ed)? out", r"sign in",
            r"assembly point", r"meeting point", r"sammelplatz", r"treffpunkt", "集合点",
            r"register(?!ed\b)\w*", r"abhol\w*", r"abgeholt", r"ausgegeben", "领取", "取件",
            "签到", "报名", "取回", "登记", "集合", "暂存", "寄存", "(?<!堆)放在", "放到", "放于",
            r"(?:hang|hangs|hung|mounted|located) (?:in|at|on|next to|beside|by)", "挂在", "位于",
            r"(?:sits?|sitting)(?: temporarily)? in", r"sitzt (?:\w+ )?(?:im|in)",   # a person
            r"(?:parcels?|packages?|deliveries|mail|post|pakete?) (?:\w+ ){0,5}(?:at|held|kept|"
            r"stored|left|waiting)\b")

RESTRICTING = (CLOSURE, RENOVATION, SAFETY, PROHIBITION, OUTAGE, CROWD, WORKS, CLEANING,
               AVOIDANCE)
KEPT_WITH_SERVICE = (CLOSURE, RENOVATION, SAFETY, PROHIBITION)


# a cue right after a negation is denied ('not closed', '不封闭', 'nicht gesperrt', 'no
# longer closed'); a cue after 'during' or before '期间' only dates another statement
# ('during the works the Wi-Fi may drop', 'busy after the alarm', '施工期间'): neither
# asserts its category
_NEGATED_EN = re.compile(r"\b(?:not|no|nothing|never|nor|without|nicht|nichts|kein\w*|nie|"
                         r"(?:isn|aren|wasn|won|don|doesn|didn) t)\s+(?:\w+\s+)?$|"
                         r"\b(?:nothing|nichts)\s+(?:\w+\s+){2}$|"   # 'nothing inside is closed'
                         # 'no rooms, corridors or stairwells will be closed'
                         r"\bno\s+(?:\w+\s+){1,6}?(?:will|shall|is|are|gets?)\s+(?:be\s+)?$")
# 'Gesperrt ist nichts.', 'gesperrt ist er nicht' (not '… nicht nur heute')
_DENIED_AFTER = re.compile(r"^\s*(?:ist|sind|wird|werden|is|are)\s+(?:nichts|nothing)\b|"
                           r"^\s*(?:will|shall|does|do)\s+not\s+(?:sound|go off|ring|happen|take "
                           r"place)\b|"                                 # 'the alarm will not sound'
                           r"^\s*(?:ist|sind|wird|werden)\s+(?:\w+\s+){1,2}nicht\b(?!\s+nur)")
_NEGATED_ZH = re.compile(r"(?:不|未|无需|没有|并未|不会|不再|不在|并不|非|不设|未设|不会设|无需设|不用|"
                         r"是否会?|是不是|有没有|会不会)$")     # a question: '是否封闭'
_QUESTION_EN = re.compile(r"\b(?:whether|ob)\s+(?:\w+\s+){0,7}$")   # 'asked whether … is closed'
_REFERENCE_EN = re.compile(r"\b(?:during|throughout|waehrend|after|before)\s+"
                           r"(?:the\s+|der\s+|den\s+|"
                           r"die\s+|these\s+|this\s+)?(?:\w+\s+)?$")
# a German participle, which comes last after a time phrase ('… während der Übung gesperrt')
_DE_PARTICIPLE = re.compile(r"(?:ge|ab|still|ver|zu)\w*(?:t|en)|\w+iert")
_REFERENCE_ZH = re.compile(r"^(?:期间|时期|过程中|进度|进展|已?(?:提前)?(?:结束|完成|完毕|完工))")
# a cue whose object is a time, not a place ('请避开该时段', 'avoid these hours')
_TIME_OBJECT = re.compile(r"^\s*(?:(?:the|this|that|these|those|peak|rush|busy)\s+)*"
                          r"(?:hours?|times?|period|slot)\b|^(?:该|此|这个|这段|上述|高峰)?"
                          r"(?:时段|时间段|时间|高峰期|高峰)")


def _asserted(text: str, m: "re.Match[str]", cjk: bool) -> bool:
    """Whether the cue ``m`` of ``text`` is asserted: not negated, not a reference."""
    before, after = text[:m.start()], text[m.end():]
    if _TIME_OBJECT.match(after):
        return False
    if cjk:
        return not (_NEGATED_ZH.search(before.rstrip()) or
                    _REFERENCE_ZH.search(after.lstrip()))
    order = re.match(r"(?:not|nicht|do|don|must|may|keep|stay|never|no|kein|keine|nobody|"
                     r"niemand)\b", m.group(0))
    if _DENIED_AFTER.match(after):                  # 'Gesperrt ist nichts.'
        return False
    listed = order and re.search(r"\b(?:no|keine?)\s+\w+\s+$", before)  # 'keine Wagen, keine
    verb_last = bool(re.search(r"\bwaehrend\b", before) and _DE_PARTICIPLE.fullmatch(m.group(0)))
    return not (not listed and _NEGATED_EN.search(before) or            # Roboter': one more ban
                _QUESTION_EN.search(before) or
                not order and not verb_last and    # ('während der Übung stillgelegt': the
                _REFERENCE_EN.search(before))      # verb last) 'during the exam, do not
    #                                                         enter': an order holds


def find(patterns: Tuple[str, ...], text: str, asserted: bool = True) -> Optional[str]:
    """The first cue of ``patterns`` in normalised ``text`` (whole words; a Chinese cue
    anywhere in the text with its Chinese words joined). With ``asserted``, a negated
    cue or one that only dates another statement does not count."""
    latin, chinese = _combined(patterns)       # a quick test first: most texts hold none
    joined = compact(text) if chinese is not None else text
    if not (latin is not None and latin.search(text) or
            chinese is not None and chinese.search(joined)):
        return None
    for p in patterns:                         # the first cue in the list's order
        rx, cjk = _compiled(p)
        source = joined if cjk else text
        for m in rx.finditer(source):
            if not asserted or _asserted(source, m, cjk):
                return m.group(0)
    return None


_COMPILED: Dict[str, Tuple["re.Pattern[str]", bool]] = {}
_COMBINED: Dict[Tuple[str, ...], Tuple[Optional["re.Pattern[str]"],
                                       Optional["re.Pattern[str]"]]] = {}


def _combined(patterns: Tuple[str, ...]
              ) -> Tuple[Optional["re.Pattern[str]"], Optional["re.Pattern[str]"]]:
    """One compiled alternation of a cue list's Latin cues (whole words) and one of its
    Chinese cues, compiled once per list."""
    hit = _COMBINED.get(patterns)
    if hit is None:
        latin = [p for p in patterns if not CJK_RE.search(p)]
        chinese = [p for p in patterns if CJK_RE.search(p)]
        hit = _COMBINED[patterns] = (
            re.compile(r"\b(?:" + "|".join(f"(?:{p})" for p in latin) + r")\b") if latin
            else None,
            re.compile("|".join(f"(?:{p})" for p in chinese)) if chinese else None)
    return hit


def _compiled(p: str) -> Tuple["re.Pattern[str]", bool]:
    """A cue's compiled pattern (whole words unless Chinese), compiled once."""
    hit = _COMPILED.get(p)
    if hit is None:
        cjk = bool(CJK_RE.search(p))
        hit = _COMPILED[p] = (re.compile(p if cjk else rf"\b(?:{p})\b"), cjk)
    return hit


@dataclass(frozen=True)
class Reading:
    """What one sentence says: the categories whose cues it holds (name -> cue)."""

    cues: Dict[str, str]
    service: Optional[str] = None
    end: Optional[str] = None
    stay_in: Optional[str] = None
    weather: Optional[str] = None

    def effect_of(self, vertical_only: bool) -> Tuple[Optional[str], str]:
        """(hard, soft, or None; the deciding cue) for places of the sentence; an outage
        counts for vertical transport, or for any place when no service is named."""
        for cat in RESTRICTING:
            cue = self.cues.get(cat.name)
            if cue is None:
                continue
            if cat is OUTAGE and self.service and not vertical_only:
                continue
            if cat.effect == HARD:
                return HARD, f"{cat.name}: {cue}"
        for cat in RESTRICTING:
            cue = self.cues.get(cat.name)
            if cue is not None and cat.effect == SOFT:
                return SOFT, f"{cat.name}: {cue}"
        return None, ""


# a hazard that may happen ('the paved area tends to flood', '可能积水'): a risk, not a fact
_POSSIBLE = re.compile(r"\b(?:may|might|could|tends? to|likely to|kann|koennte)\s+(?:\w+\s+)?"
                       r"(?:be\s+)?(?:flood|leak|spill|drip)\w*|(?:可能|容易)(?:会)?(?:积水|漏水|渗水)")


# categories that restrict by themselves, with no other cue beside them
_BY_THEMSELVES = frozenset({"closure", "prohibition", "outage", "renovation", "safety"})


def _only_referenced(patterns: Tuple[str, ...], text: str) -> Optional[str]:
    """A Chinese cue of ``patterns`` that is not negated and counts as unasserted only
    because a time word follows it ('封闭期间'), else None."""
    joined = compact(text)
    chinese = _combined(patterns)[1]
    if chinese is None or not chinese.search(joined):     # the quick test most texts fail
        return None
    for p in patterns:
        rx, cjk = _compiled(p)
        if not cjk:
            continue
        for m in rx.finditer(joined):
            if not _NEGATED_ZH.search(joined[:m.start()].rstrip()) and \
                    _REFERENCE_ZH.search(joined[m.end():].lstrip()):
                return m.group(0)
    return None


def read(text: str, blanked: str = "") -> Reading:
    """The categories of one normalised sentence (a service, looked for in ``blanked``:
    the text with the map's place names blanked, drops the works, cleaning, crowd and
    avoidance cues, and the outage cue for non-vertical places)."""
    service = find(SERVICES, blanked or text, asserted=False)   # 'during the works, Wi-Fi …'
    visitors = find(FOR_VISITORS, text)
    if visitors:                        # the group named is no crowd cue either
        text = re.sub(re.escape(visitors), " ", text)
    cues: Dict[str, str] = {}
    for cat in RESTRICTING:
        if service and cat not in KEPT_WITH_SERVICE and cat is not OUTAGE:
            continue
        cue = find(cat.cues, text)
        if cue is not None and not (service and _of_service(service, cue, text)):
            cues[cat.name] = cue
    if "prohibition" in cues and find(HEDGES, text):    # 'unless necessary, do not enter'
        cues.setdefault("avoidance", cues.pop("prohibition"))
    if "safety" in cues and _POSSIBLE.search(compact(text)):   # 'tends to flood': a risk
        cues.setdefault("avoidance", cues.pop("safety"))
    if "safety" in cues and "avoidance" in cues and find(HEDGES, text) and \
            not cues.keys() & {"closure", "prohibition", "outage"}:
        cues.pop("safety")                # '疏散人流经过走廊，请尽量不要在该走廊推车': what the
        #                                   notice asks is hedged, the hazard closes nothing
    if not cues.keys() & _BY_THEMSELVES:
        held = _only_referenced(CLOSURE.cues, text)   # '走廊临时封闭，期间请经…绕行' (the
        if held:                                      # comma lost: '封闭期间'): the closure
            cues["closure"] = held                    # is what the sentence says
    if visitors:                        # 'the labs stay closed for visitors': not to staff
        cues.pop("closure", None)
        cues.pop("prohibition", None)
    if "prohibition" in cues and _ACTIVITY_BAN.search(compact(text)):
        cues.pop("prohibition")         # 'eating is not allowed in the classrooms', '禁止吸烟'
        #                                 a ban on an activity there, not on passing
    return Reading(cues, service, end_cue(text), find(STAY_IN, text),
                   find(WEATHER.cues, text))


# a German modal with a passive ('kann … genutzt werden'): no future tense
_MODAL_PASSIVE = re.compile(r"\b(?:kann|koennen|darf|duerfen)\b(?: \w+){0,6}? werden\b")


def end_cue(text: str) -> Optional[str]:
    """The end cue of a normalised sentence: not in the future tense, not the condition
    of an 'until' ('closed until the works are completed' is no end)."""
    tense = _MODAL_PASSIVE.sub(" ", text)   # 'kann ab sofort wieder genutzt werden': now
    end = find(END, text) if not re.search(FUTURE, compact(tense)) else None
    joined = compact(text)
    if end and re.search(rf"(?:\b(?:until|till|bis|before|unless|once)\b|直到|直至|待)"
                         rf"[^,;，；]{{0,60}}{re.escape(end)}", joined):
        return None
    if end and "已" not in joined and re.search(
            rf"(?:下午|上午|晚上|今晚|明天|明日|后天|下周|之后|以后|届时|(?<!\w)\d{{1,2}}点|"
            rf"(?<!\w)\d{{1,2}} \d{{2}})(?:起|后)?\s?{re.escape(compact(end))}", joined):
        return None                # '房间禁止进入，下午恢复正常': the restriction's end time
    if end and not end.endswith("ed") and re.search(
            rf"\b{re.escape(end)}\s+(?:again\s+)?(?:at|from|after|on|by|tomorrow|um|ab|am|"
            rf"morgen)\b(?!\s+(?:now|sofort|jetzt))", text):
        return None                # 'the room is closed …, so it reopens at 12:00'
    moved = rescheduled(text)
    if end and moved and _NEW_DAY.search(compact(text)[compact(text).find(compact(moved)):]):
        return None                # '今晚的打磨取消了 —— postponed to Thursday': a new time
    #                                ('取消 … 推迟到十月': no day this notice sets, so an end)
    return end


# words between a Chinese service and the works on it ('无线信号优化施工', '网络设备升级')
_SERVICE_PARTS = "(?:信号|线路|设备|系统|网络|优化|升级|调试|改造){0,3}"


def _of_service(service: str, cue: str, text: str) -> bool:
    """A cue whose object is a service the sentence names ('网络改造', 'network upgrade
    works', 'WLAN-Umbau'): works on the service, not on the place."""
    joined, c = compact(text), re.escape(compact(cue))
    for p in SERVICES:
        rx, cjk = _compiled(p)
        for m in rx.finditer(joined if cjk else text):
            s = re.escape(compact(m.group(0)))
            if re.search(rf"{s}{_SERVICE_PARTS}\s?{c}" if cjk else rf"{s}\s(?:\w+\s)?{c}",
                         joined):                    # ('无线信号优化施工')
                return True
    return False


def available(text: str) -> bool:
    """A clause saying a place stays usable ("remains open", "works normally")."""
    return find(AVAILABLE, text, asserted=False) is not None


def restricting_cue(text: str) -> Optional[str]:
    """The first restricting cue of any category in ``text``."""
    for cat in RESTRICTING:
        cue = find(cat.cues, text)
        if cue:
            return cue
    return None


# a clause that opens by rejecting a place ('X, not Y', '是 X，不是 Y', 'nicht im Y')
_REJECTED = re.compile(r"^\W*(?:(?:and|but|und|aber) )?(?:not|nicht|而不是|不是|并非|并不是)"
                       r"(?: (?:in|into|at|on|the|im|in der|auf))*\b(?! (?:only|nur)\b)"
                       r"|^\W*(?:而不是|不是|并非|并不是)")


# a clause naming the only places affected ('停水只影响 1C-104', 'betrifft nur 2A-203'):
# never one of those 'not affected' after it
ONLY_AFFECTS = ("(?:只|仅)(?:会)?(?:影响|涉及|针对)", r"only (?:affects?|concerns?|involves?|applies to)",
                r"betrifft nur", r"nur (?:\w+ ){1,4}betroffen")
# a ban on an activity in a place, not on going there
_ACTIVITY_BAN = re.compile(r"\b(?:eating|drinking|smoking|food|drinks|vaping|pets)\s+(?:and \w+ )?"
                           r"(?:is|are)\s+(?:not allowed|prohibited|forbidden|banned)|"
                           r"\b(?:no|kein\w*)\s+(?:eating|smoking|food|drinks|essen|rauchen)\b|"
                           r"\b(?:essen|trinken|rauchen)\s+(?:\w+\s+){0,3}(?:verboten|untersagt|"
                           r"nicht erlaubt)|(?:禁止|不得|请勿|严禁)(?:吸烟|抽烟|饮食|进食|吃东西|带食物)")
# a question someone asked ('有老师询问周五E1大厅是否封闭', 'people asked whether …')
_ASKED = re.compile(r"(?:问|询问)[^，。；]{0,20}(?:会不会|是否|是不是|有没有|吗)|"
                    r"\b(?:asked|asking|wondering|wondered) (?:whether|if)\b|"
                    r"\bfragt\w* (?:ob|nach)\b")


# a day or clock a move goes to ('to Thursday', '改到周四', '7 May', '22:00')
_NEW_DAY = re.compile(rf"(?:{_WEEKDAYS_EN}|tomorrow|tonight|{_WEEKDAYS_DE}|"
                      r"周[一二三四五六日天]|星期|明天|后天|今晚|\d{1,2}\s*(?:月\s*\d{1,2}|日|号)|"
                      r"\d{1,2} \d{2}\b|\d{1,2} (?:january|february|march|april|may|june|july|"
                      r"august|september|october|november|december))")


def rescheduled(text: str) -> Optional[str]:
    """The words of normalised ``text`` giving something announced before a new time
    ('postponed', 'Terminänderung', 'starts on Thursday instead'), or None."""
    found = find(RESCHEDULED, text, asserted=False)
    instead = _TIME_INSTEAD.search(text)
    return found or (instead.group(0) if instead else None)


def rejected(text: str) -> bool:
    """A clause opening by rejecting its places ('…, not the 2nd floor')."""
    return bool(_REJECTED.match(text))


@lru_cache(maxsize=4096)          # the judge asks for a notice's clauses twice
def role(text: str) -> Optional[str]:
    """A clause's role for its places when not restricted: 'unaffected', 'alternative'
    (use X instead) or 'location' (where something is collected), else None."""
    if rejected(text):                        # '…是一楼的 1D-103，不是二楼的 1D-203'
        return "unaffected"
    if _ASKED.search(compact(text)):          # '有同学问D区会不会断网': what was asked only
        return "location"                     # names the place the answer speaks of
    instead = find(ALTERNATIVE, text)
    if instead == "instead" and _TIME_INSTEAD.search(text):
        instead = None                        # 'the renovation starts on Thursday instead'
    if instead and re.match(r"(?:go|walk|pass|drive) ", instead) and find(CROWD.cues, text):
        instead = None                        # '300 visitors will pass through the lobby'
    if instead and find(_INSTEAD, text):      # 'use X to reach the rest of … instead'
        return "alternative"
    if find(AVAILABLE, text, asserted=False):
        return "unaffected"
    if instead:
        return "alternative"
    if find(LOCATION, text):
        return "location"
    return None


# an organisation named after a facility ('Library and Information Center', '图书馆信息中心',
# 'Canteen Management Office', '实验室与设备处'): a sender, not a place; ORGANISATION_ZH is
# the Chinese office words (also read by the event judge)
ORGANISATION_ZH = (f"(?:与|和|及)?[{CJK}]{{0,4}}(?:中心|处(?!理)|部(?!分)|科|办(?!事|理|公)|"
                   f"委员会)")
_ORGANISATION = re.compile(r"^\W*(?:(?:and|&|und)\s+)?(?:\w+\s+){0,2}(?:cent(?:er|re)|office|"
                           r"department|services|service|team|committee|management|"
                           r"verwaltung|abteilung)\b|^\s*" + ORGANISATION_ZH)


# a school of the campus named with its building or a part of it ('生命科学与技术学院（SLST）
# 大楼', '物质学院一楼大厅', 'School of Life Science and Technology building'), and a
# numbered building ('2号楼'): the school's name is kept to tell it from the map's own
_SCHOOL_ZH = re.compile(f"([{CJK}]{{2,12}}?)学院(?=(?:[（(][^）)]{{1,12}}[）)]|\\s?[a-z]{{2,6}})?"
                        f"\\s?[】\\]]?\\s?(?:[a-z0-9]\\s?)?(?:大楼|楼|栋|"
                        f"[0-9一二三四五六七八九十]+\\s?号楼|的|[一二三四五六七八九]楼|[一二三四五六七八九]层|"
                        f"大厅|电梯|楼梯|走廊|门厅|大堂|实验室|教室|报告厅|会议室|卫生间|办公室))")
_SCHOOL_EN = re.compile(r"\bschool of ((?:\w+ ){1,6}?)(?:\(\w+\) )?(?:building|bldg)\b|"
                        r"\bgeb(?:ä|ae)ude (?:der|des) school of ((?:\w+ ){0,6}\w+)")   # German
_NUMBERED_BUILDING = re.compile(f"(?:^|[^{CJK}a-z0-9])([{CJK}]{{0,12}}?)"
                                f"([0-9]+|[一二三四五六七八九十])\\s?号楼(?![梯层])")
# a building named by its use or subject ('the library building', 'the administration
# building', 'Mathematikgebäude', 'Nachbargebäude'); not 'this', 'our', 'the whole' building
_NAMED_BUILDING = re.compile(r"\bthe ((?:[a-z]+ ){0,2}?[a-z]+) (?:building|bldg)\b|"
                             r"\b([a-zäöü]{3,}?)s?geb(?:ä|ae)ude[sn]?\b|"   # genitive too
                             r"^\s*((?:[a-z]+ )?[a-z]+) (?:building|bldg)\s*[:：]")   # a header
_OWN_BUILDING_WORDS = frozenset({"this", "our", "whole", "entire", "same", "main", "haupt",
                                 "gesamt", "a", "the", "its", "their", "sist"})
_LINKS = frozenset({"around", "near", "of", "in", "at", "to", "from", "behind", "next", "by",
                    "beside", "outside", "inside", "into", "onto", "opposite", "across", "for",
                    "and", "or", "with", "entire", "whole", "this", "our"})
# another campus of the university ('岳阳路校区'; not '本校区', '该校区')
_CAMPUS = re.compile(f"(?<![本该我此])([{CJK}]{{2,6}}?)校区")
# a building named by a school's short name ('the SEM building', 'SPST 大楼')
_ACRONYM_BUILDING = re.compile(r"(?<![A-Za-z])([A-Z]{2,5})\s*(?:[(（][^)）]{1,30}[)）]\s*)?"
                               r"(?:building|Building|BUILDING|"   # 'SLST (Life Science) …'
                               r"bldg|大楼|楼(?![层梯])|-?[Gg]eb(?:ä|ae)ude)")
_ZH_DIGITS = "一二三四五六七八九十"


def own_building_unaffected(text: str, site_names: Tuple[str, ...]) -> Optional[str]:
    """The phrase saying the map's own building is not affected ('Our own building is not
    affected', 'Das SIST-Gebäude ist davon nicht betroffen', '本通知与信息学院大楼无关',
    '信息学院大楼不受影响'), in normalised ``text``, or None."""
    own = "|".join(re.escape(n.lower()) for n in site_names if n.strip())
    own = own or "(?!)"
    joined = compact(text)
    m = re.search(r"\b(?:our|this) (?:own )?building (?:is|will be|remains|stays) (?:not|un)\w*|"
                  r"\bunser\w* gebaeude (?:ist|bleibt|wird) (?:davon )?(?:nicht|un)\w*|"
                  # 'FYI only, this does not concern our building', 'betrifft unser Gebäude
                  rf"\b(?:does|do|will) not (?:concern|affect|involve|apply to) (?:our|this) "
                  rf"(?:own )?(?:(?:{own}) )?building\b|"
                  r"\bbetrifft (?:unser\w* gebaeude|uns) nicht\b|"
                  rf"\bbetrifft (?:nicht|keinesfalls) (?:unser\w*|das) (?:(?:{own}) )?gebaeude\b|"
                  r"\bunser\w* gebaeude (?:ist )?(?:nicht|kein\w*) (?:betroffen|beteiligt)|"
                  rf"\b(?:{own})[ -]?(?:gebaeude|building) (?:ist|bleibt|is|remains|stays) "
                  r"(?:davon )?(?:nicht|not|un)\w*", text)
    if m is None:
        m = re.search(rf"(?:与|和|跟)(?:本楼|我院|我们|{own})[^，。；]{{0,8}}(?:无关|没关系|没有关系)|"
                      rf"(?:不涉及|不影响)(?:本楼|我们楼|我院)|"
                      rf"(?:本楼|(?:{own})[^，。；]{{0,4}}楼)(?:均|都)?不受影响", joined)
    return m.group(0) if m else None


def other_school(text: str, site_names: Tuple[str, ...], numbers: FrozenSet[str] = frozenset()
                 ) -> Optional[str]:
    """The building of another school than the map's own (``site_names``) that the
    clause ``text`` (as written) names, or a numbered building ('3号楼') whose number is
    not one of the map's own buildings (``numbers``, 'E1' -> '1'), or None."""
    low = text.lower()
    own = [n.lower() for n in site_names]
    for name in [m.group(1) for m in _SCHOOL_ZH.finditer(low)] + \
            [m.group(1) or m.group(2) for m in _SCHOOL_EN.finditer(low)]:
        if not any(n in name for n in own):
            return name.strip()
    for m in _ACRONYM_BUILDING.finditer(text):
        if m.group(1).lower() not in own:
            return m.group(1)
    for m in _NAMED_BUILDING.finditer(low):         # 'the library building', 'im
        name = (m.group(1) or m.group(2) or m.group(3) or "").strip()   # Mathematikgebäude'
        if name and name.split()[-1] not in _OWN_BUILDING_WORDS and \
                not set(name.split()) & _LINKS and not any(n in name for n in own):
            return m.group(0).strip().rstrip(":：").strip()
    for m in _CAMPUS.finditer(low):                 # '岳阳路校区1号楼': another campus
        if not any(n in m.group(1) for n in own):
            return m.group(0)
    for m in _NUMBERED_BUILDING.finditer(low):
        number = m.group(2) if m.group(2).isdigit() else str(_ZH_DIGITS.index(m.group(2)) + 1)
        if number not in numbers and not any(n in m.group(1) for n in own):
            return m.group(0).strip()       # not '信息学院1号楼D区' nor E1's '1号楼'
    return None


def foreign(text: str) -> Optional[str]:
    """A facility the notice names outside this map (in text with its map places blanked),
    unless it only names an organisation."""
    for p in FOREIGN:
        rx, cjk = _compiled(p)
        source = compact(text) if cjk else text
        for m in rx.finditer(source):
            if not _ORGANISATION.match(source[m.end():]):
                return m.group(0)
    return None


__all__ = ["Category", "Reading", "read", "end_cue", "available", "role", "rejected",
           "foreign", "other_school", "find",
           "HARD", "SOFT"]
