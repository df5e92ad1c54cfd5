"""A glossary of place words: Chinese words and German compound parts in English.

Grounding instructions (:mod:`..grounding_words`) glosses the instruction's words into
English; the notice reader's lexicon (:mod:`.mentions`) writes the map's English lab and
room names in Chinese from the same table ('embedded systems lab' -> 嵌入式系统实验室).
"""
from __future__ import annotations

from typing import Dict, List, Optional, Sequence, Tuple

# Chinese words of places and their parts, in English (the map's labels may be either)
ZH_GLOSS: Dict[str, Tuple[str, ...]] = {
    "厨房": ("kitchen",), "茶水间": ("kitchen", "pantry", "tea"),
    "会议室": ("meeting", "conference", "room"), "报告厅": ("lecture", "hall", "auditorium"),
    "图书馆": ("library",), "实验室": ("lab", "laboratory"), "实训室": ("training", "lab", "room"),
    "机器人": ("robotics", "robot"), "计算机": ("computer",), "视觉": ("vision",),
    "服务器": ("server",), "机房": ("server", "room"), "淋浴": ("shower",),
    "淋浴间": ("shower", "room"), "淋浴室": ("shower", "room"), "浴室": ("shower",),
    "办公室": ("office",), "教室": ("classroom",), "大厅": ("lobby", "hall"),
    "走廊": ("corridor",), "卫生间": ("toilet", "restroom", "washroom"),
    "洗手间": ("toilet", "restroom", "washroom"), "厕所": ("toilet", "restroom"),
    "电梯": ("elevator", "lift"), "楼梯": ("stairs",), "阳台": ("balcony",), "健身房": ("gym",),
    "咖啡厅": ("cafe", "cafeteria"), "食堂": ("canteen", "cafeteria"),
    "餐厅": ("cafeteria", "canteen", "dining"), "仓库": ("storage", "store"),
    "储藏室": ("storage", "store", "room"), "打印室": ("print", "printer", "room"),
    "储物室": ("storage", "room"), "杂物间": ("storage", "room"),
    "资料室": ("archive", "room"), "档案室": ("archive", "room"), "复印室": ("copy", "room"),
    "配电室": ("electrical", "room"), "配电间": ("electrical", "room"),
    "更衣室": ("changing", "room"), "母婴室": ("nursing", "room"), "快递柜": ("parcel", "locker"),
    "休息室": ("lounge",), "前台": ("reception",), "研究室": ("research", "room"),
    "讨论室": ("discussion", "room"), "传感器": ("sensor",), "智能": ("intelligent",),
    "移动": ("mobile",), "研讨室": ("seminar", "room"), "演播室": ("studio",),
    "网络": ("network", "networking"), "人机": ("human", "robot"), "交互": ("interaction",),
    "人机交互": ("human", "robot", "interaction"), "嵌入式": ("embedded",),
    "系统": ("system", "systems"), "贵宾": ("vip",), "存储": ("storage",),
    "储藏": ("storage",), "储物间": ("storage",), "机器": ("robot",), "火星": ("mars",),
}
# parts of German compounds, in English ('Serverraum' -> server room)
DE_PARTS: Dict[str, Tuple[str, ...]] = {
    "raum": ("room",), "zimmer": ("room",), "kueche": ("kitchen",), "buero": ("office",),
    "labor": ("lab",), "saal": ("hall",), "halle": ("hall",), "toilette": ("toilet",),
    "treppe": ("stairs",), "aufzug": ("elevator",), "besprechung": ("meeting",),
    "konferenz": ("conference",), "server": ("server",),
    "kantine": ("canteen", "cafeteria"), "mensa": ("canteen", "cafeteria"),
    "bibliothek": ("library",), "dusche": ("shower",), "lager": ("storage",),
    "drucker": ("printer",), "seminar": ("seminar",), "cafeteria": ("cafeteria",),
    "tee": ("tea",), "mensch": ("human",), "roboter": ("robot",), "robotik": ("robotics",),
    "interaktion": ("interaction",), "netzwerk": ("network", "networking"),
    "netz": ("network",), "eingebettete": ("embedded",), "systeme": ("systems",),
    "bildverarbeitung": ("vision",), "sehen": ("vision",), "hoer": ("lecture",),
}


def in_chinese(words: Sequence[str]) -> Optional[str]:
    """An English label's words written in Chinese from :data:`ZH_GLOSS` ('networking
    lab' -> 网络实验室), or None when a word has no entry. Longest glossed runs first."""
    out: List[str] = []
    i = 0
    while i < len(words):
        for k in (3, 2, 1):
            run = tuple(words[i:i + k])
            if len(run) < k:
                continue
            key = next((zh for zh, en in ZH_GLOSS.items() if en == run), None) if k > 1 \
                else _one_word(run[0])
            if key:
                out.append(key)
                i += k
                break
        else:
            return None
    return "".join(out)


def _one_word(word: str) -> Optional[str]:
    """The Chinese word whose first English gloss is ``word`` (the shortest), else one
    glossing it at all."""
    first = sorted((zh for zh, en in ZH_GLOSS.items() if en[0] == word), key=len)
    if first:
        return first[0]
    some = sorted((zh for zh, en in ZH_GLOSS.items() if word in en),
                  key=lambda zh: (len(ZH_GLOSS[zh]), len(zh)))
    return some[0] if some else None
