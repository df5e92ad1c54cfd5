"""Places of a map mentioned in free text: room numbers, names, usages, occupants,
aliases, sectors and floors, each resolved to the map's leaf areas.

Used to ground instructions and notifications offline and to check LLM answers. The
matching is exact on normalised words (a few plural and possessive forms allowed); a
category named vaguely ("some classrooms", "your office") is reported but marked vague.
"""
from __future__ import annotations

import re
from functools import lru_cache
from dataclasses import dataclass
from typing import Callable, Dict, FrozenSet, Iterable, List, Optional, Set, Tuple

from ...map.area import AreaType, VerticalKind
from ...map.osmag_map import OsmAgMap, level_value
from ...map.semantic_index import room_key
from .glossary import ZH_GLOSS, in_chinese
from .segment import CJK, add_words, fold, pinyin, words as normalize_text

# usage words of one kind of place in each language a map may use (en, de, zh); a map
# naming a kind in one language is found by the others
USAGE_WORDS: Tuple[Tuple[str, ...], ...] = (
    ("elevator", "elevators", "lift", "lifts", "电梯", "客梯", "货梯", "aufzug", "aufzuege",
     "fahrstuhl"),
    ("stairs", "staircase", "stairwell", "楼梯", "楼梯间", "treppe", "treppen", "treppenhaus"),
    ("toilet", "toilets", "restroom", "restrooms", "washroom", "washrooms", "lavatory",
     "lavatories", "卫生间", "厕所", "洗手间", "toilette", "toiletten", "wc", "waschraum",
     "waschraeume", "damentoilette", "herrentoilette", "damentoiletten", "herrentoiletten"),
    ("shower", "showers", "shower room", "淋浴", "淋浴间", "dusche", "duschen", "duschraum",
     "duschraeume"),
    ("lobby", "foyer", "entrance hall", "main hall", "大厅", "门厅", "大堂", "eingangshalle",
     "haupthalle"),
    ("accessible toilet", "disabled toilet", "accessible restroom", "残卫", "无障碍卫生间",
     "无障碍厕所", "behindertentoilette", "barrierefreie toilette"),
    ("main corridor", "main corridors", "主走廊", "主通道", "hauptflur", "hauptkorridor"),
    ("corridor", "corridors", "hallway", "hallways", "passageway", "passageways", "走廊", "通道",
     "过道", "flur", "flure",
     "fluren", "korridor", "korridore"),
    ("kitchen", "kitchens", "pantry", "tea room", "开水间", "茶水间", "厨房", "茶水室", "kueche",
     "teekueche", "kaffeekueche", "boiled water room", "boiling water room", "hot water room"),
    ("lecture hall", "lecture halls", "lecture theatre", "auditorium", "报告厅", "hoersaal",
     "vortragssaal"),
    ("laboratory", "lab", "labs", "实验室", "labor", "labore"),
    ("office", "offices", "办公室", "buero", "bueros"),
    ("balcony", "balconies", "阳台", "balkon", "balkone"),
    ("meeting room", "conference room", "会议室", "besprechungsraum", "konferenzraum"),
    ("classroom", "classrooms", "教室", "seminarraum"),
    ("server room", "server rooms", "serverraum", "serverraeume", "服务器机房"),
)
# codes at the end of area names ('E1b-F2-BAL', 'E1c-F2-WR', 'E1d-F1-COR-02') that name
# a kind, read for areas with no usage tag (the naming convention of osmAG maps drawn
# like the paper's building: WR/MR the women's and men's rooms)
NAME_CODES = {"wr": "toilet", "mr": "toilet", "wc": "toilet", "bal": "balcony",
              "cor": "corridor", "shower": "shower"}
OUTDOOR_WORDS = ("outdoor area", "outdoor areas", "outdoors", "室外", "室外区域", "户外",
                 "楼外", "aussengelaende", "aussenbereich", "aussenbereiche", "im freien",
                 "the grounds", "campus grounds", "school grounds", "gelaende", "campusgelaende")
_CN_NUM = {"一": 1, "二": 2, "两": 2, "三": 3, "四": 4, "五": 5, "六": 6, "首": 1, "七": 7,
           "八": 8, "九": 9, "十": 10}
_DE_ORD = {"erste": 1, "zweite": 2, "dritte": 3, "vierte": 4}


# words after which 'F2' is a floor; after another code ('SBb-F2-COR') it is a name's part
_BEFORE_FLOOR = {"on", "in", "at", "to", "the", "of", "and", "or", "from", "all", "whole",
                 "entire", "auf", "im", "zum", "und", "floor", "level", "building"}


# the trailing codes of area names in the maps drawn like the paper's building
_CODE_WORDS = set(NAME_CODES) | {"ut", "lobby", "st", "sta", "stb", "stc", "cl", "dr", "se",
                                 "we", "pf"}


def _f_floor(m: "re.Match[str]") -> str:
    """'f2' as 'floor 2' unless it sits inside a name's code ('sbb f2 cor')."""
    before = m.string[:m.start()].split()
    after = m.string[m.end():].split()
    prev, nxt = (before[-1] if before else ""), (after[0] if after else "")
    inside = prev.isalpha() and len(prev) >= 2 and prev not in _BEFORE_FLOOR and \
        nxt in _CODE_WORDS
    return m.group(0) if inside else f"floor {m.group(1)}"


def floor_numbers(text: str) -> List[int]:
    """The floor numbers ``text`` names ('二楼', 'fifth floor', '3. OG', 'F2')."""
    out = []
    for m in _FLOOR_RE.finditer(canonical(text)):
        raw = m.group("ord") or m.group("num") or m.group("f")
        out.append(_ORDINALS.get(raw) or int(re.sub(r"\D", "", raw) or 0))
    return out


@lru_cache(maxsize=8192)            # a notice's clauses are read by several stages
def canonical(text: str) -> str:
    """Words of ``text`` with floors and sectors of other languages in English form:
    '二楼', '2层', 'F2', '2. OG', 'Erdgeschoss' -> 'floor N'; 'B区', 'Sektor B' ->
    'sector b'."""
    text = re.sub(r"(?:(?<=\d)|(?<=\d\.[A-Za-z]))\s*[~～–—]\s*(?=\d|[A-Za-z]\w*\d)", " to ",
                  text)                              # '1A-201 ~ 1A-211', '1D-103.A ~ 1D-103.E'
    text = re.sub(r"([一二三四五六])\s*(?:、|和|及|与|/)\s*([一二三四五六])\s*(楼|层)",
                  r"\1\3和\2\3", text)                # '一、二楼': both floors
    w = " " + normalize_text(text) + " "
    w = re.sub(r" (1st|2nd|3rd|4th|first|second|third|fourth|ground) (and|or|und|&) "
               r"(1st|2nd|3rd|4th|first|second|third|fourth) (floors?) ",
               r" \1 floor \2 \3 floor ", w)        # 'the 1st and 2nd floor': both
    w = re.sub(r" ([a-z]) ?区 ", r" sector \1 ", w)
    w = re.sub(r" (\d{1,2}) ?号 ?(?:电梯|梯|客梯) ", r" 电梯 \1 ", w)     # '1号电梯': elevator 1
    w = re.sub(r" ([a-z]) (and|or|und|oder|&|/) ([a-z]) (?:sectors|wings|bereiche|sektoren|"
               r"areas|trakte|fluegel) ", r" sector \1 \2 sector \3 ", w)   # 'B and D wings'
    w = re.sub(r" (?:sektor|sektors|bereich|bereichs|trakt|trakts) ([a-z]) ", r" sector \1 ", w)
    w = re.sub(r" ([a-z]) (?:sektor|sektors|bereich|bereichs|trakt|trakts|wing|fluegel|fluegels|"
               r"area) ",
               r" sector \1 ", w)
    w = re.sub(r"(?<!sector) ([a-z]) (flur|flurs|korridor|走廊) ", r" sector \1 \2 ", w)
    w = re.sub(r"(?<!sector) (?:(?<=the )a|([b-z])) (corridors?|hallways?) ",   # 'the B corridor'
               lambda m: f" sector {m.group(1) or 'a'} {m.group(2)} ", w)      # (not 'a corridor')
    w = re.sub(r" (corridor|flur|korridor|stairwell|staircase|stairway|treppenhaus) ([a-z]) "
               r"(?!sector)", r" sector \2 \1 ", w)              # 'stairwell C': C sector's
    w = re.sub(r"(同|这|那|每|下|上|本) ?(一 ?层|一 ?楼)", lambda m: m.group(1) +
               m.group(2).replace(" ", ""), w)      # '同一层', '下一层': no floor number
    w = re.sub(rf"(?<![a-z0-9同这那每下上本]) ?([一二两三四五六首]|\d) ?(?:楼|层)(?= |[{CJK}])",
               lambda m: f" floor {_CN_NUM.get(m.group(1)) or m.group(1)} ", w)
    w = re.sub(r"(?<!\d[a-z] )(?<!\d )(?<= )f(\d)(?= )(?! \d)", _f_floor, w)
    w = re.sub(r" (erdgeschoss|obergeschoss)es ", r" \1 ", w)     # genitive: 'des Erdgeschosses'
    w = re.sub(r" (\d) (?:og|obergeschoss) ", lambda m: f" floor {int(m.group(1)) + 1} ", w)
    w = re.sub(r" (erste|zweite|dritte|vierte)[nrs]? (?:og|obergeschoss|stock) ",
               lambda m: f" floor {_DE_ORD[m.group(1)] + 1} ", w)
    w = re.sub(r" (?:ebene|etage) (\d) ", lambda m: f" floor {m.group(1)} ", w)
    w = re.sub(r" (\d) (?:stock|stockwerk|etage) ", lambda m: f" floor {m.group(1)} ", w)  # the
    #                                       writers' '2. Stock' is the floor of rooms 1B-2xx
    w = re.sub(r" (?:erdgeschoss|eg) ", " floor 1 ", w)
    w = re.sub(r" (?:obergeschoss|og) ", " floor 2 ", w)       # the one upper floor: 1. OG
    w = re.sub(r" e1 ?([a-d]) +(?=floor )", r" sector \1 ", w)     # 'E1c 二楼': C sector's floor
    w = re.sub(r" (?:(?:bereich|bereichs|sektor|sector|area|zone|wing|trakt) e1 ?([a-d])|"
               r"e1 ?([a-d]) (?:area|sector|wing|bereich|sektor|区域)) (?!f\d )",
               lambda m: f" sector {m.group(1) or m.group(2)} ", w)   # 'Bereich E1b', 'E1b area'
    w = re.sub(r" (?:sectors|sektoren|bereiche) ([a-z])(?: and| und| or| oder)? ([a-z])"
               r"(?:(?: and| und| or| oder)? ([a-z]))? ",                # 'sectors B, C and D'
               lambda m: " " + " ".join(f"sector {x}" for x in m.groups() if x) + " ", w)
    w = re.sub(r" ([a-z])(?: and| und| or| oder)? ([a-z])(?:(?: and| und| or| oder)? ([a-z]))?"
               r" (?:sectors?|sektoren|sektor|区) ",
               lambda m: " " + " ".join(f"sector {x}" for x in m.groups() if x) + " ", w)
    return " ".join(w.split())


_VAGUE = {"several", "few", "certain", "many", "your", "my", "our", "their",
          "his", "her", "any", "other", "nearby", "these", "those", "andere", "anderen",
          "diese", "dieser", "diesen", "该", "上述", "此", "这", "这些", "那些", "其他", "其它",
          "各", "别的", "该段", "该处", "此处"}
_ORDINALS = {"first": 1, "ground": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5,
             "sixth": 6, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5, "6th": 6}
_FLOOR_RE = re.compile(r"\b(?:(?P<ord>first|ground|second|third|fourth|fifth|sixth|"
                       r"\d+(?:st|nd|rd|th))\s+(?:floor|flor|flr|level|storey)|"
                       r"(?:floor|level)\s+(?P<num>\d+)|(?P<f>\d+)\s?f)\b")
_SECTOR_RE = re.compile(r"\b(?:sector\s+(?P<a>[a-z])|(?P<b>[a-z])\s+sector)\b")
_OF_SECTOR_RE = re.compile(r"\b((?:main\s+)?corridor|lobby|hall)\s+of\s+(?:the\s+)?"
                           r"([a-z])\s+sector\b")


_NEGATIONS = {"not", "no", "never", "t", "nicht", "nie"}


def _every(words: List[str], i: int) -> bool:
    """'any' after a negation means every one ('do not use any lift')."""
    return words[i - 1] == "any" and bool(_NEGATIONS & set(words[max(0, i - 4):i - 1]))


@dataclass(frozen=True)
class Mention:
    """One place named in a text."""

    phrase: str                    # the words as matched (normalised)
    kind: str                      # room_number, name, usage, occupant, alias, sector, floor
    areas: FrozenSet[str]          # leaf area ids it stands for
    vague: bool = False            # "some classrooms": a category, not a place
    start: int = 0                 # word offsets in the normalised text
    end: int = 0
    level: str = ""                # for a floor mention: the level it names


_WING_RE = re.compile(r"^[A-Za-z]+\d+([a-z])-F\d+$")
_WING_LEAF_RE = re.compile(r"^([A-Za-z]+\d+[a-z])-F\d+-")      # 'E1c-F2-01': wing E1c


def _name_code(name: str) -> Optional[str]:
    """The kind a name's code stands for ('E1b-F2-BAL': 'balcony'), if any."""
    for token in reversed(re.split(r"[-_ ]+", name.strip().lower())):
        if token.isdigit():
            continue
        return NAME_CODES.get(token)
    return None


_ACRONYM_SKIP = frozenset({"of", "and", "for", "the", "und", "der", "die", "das", "fuer"})
_ACRONYM_HEADS = frozenset({"lab", "labs", "laboratory", "room", "office", "center", "centre",
                            "studio", "workshop", "hall", "labor", "raum"})


def _acronym(words: Tuple[str, ...]) -> Optional[Tuple[str, ...]]:
    """The short form of a place named by several words and a head noun ('human robot
    interaction lab' -> 'hri lab'), or None."""
    lead = [w for w in words[:-1] if w not in _ACRONYM_SKIP]
    if len(lead) < 2 or len(lead) > 5 or words[-1] not in _ACRONYM_HEADS or \
            not all(w.isascii() and w.isalpha() for w in lead):
        return None
    return ("".join(w[0] for w in lead), words[-1])


class PlaceLexicon:
    """Every phrase that names a place in one map, to its leaf areas."""

    def __init__(self, osm_map: OsmAgMap) -> None:
        self.map = osm_map
        self.levels: List[str] = list(osm_map.levels)      # read once: a map's floors
        self.found: Dict[str, Tuple[Mention, ...]] = {}   # find_mentions, by text
        self.phrases: Dict[Tuple[str, ...], Tuple[str, Set[str]]] = {}
        self.rooms: Dict[str, Set[str]] = {}
        self._suites: Optional[Dict[str, Set[str]]] = None
        self.people: Dict[str, Set[str]] = {}
        add_words(a.name or "" for a in osm_map.areas.values())
        add_words(w for group in USAGE_WORDS for w in group)
        add_words(ZH_GLOSS)                     # '储物间' stays one word, a place noun
        for area in osm_map.areas.values():
            leaves = set(osm_map.leaves_under(area.id)) or {area.id}
            for kind, text in (("name", area.name), ("usage", area.usage),
                               ("occupant", area.occupant), ("alias", area.alias)):
                if not text:
                    continue
                if kind == "usage" and area.area_type is AreaType.STRUCTURE and \
                        re.search(r"\bsector\b", text, re.IGNORECASE):
                    continue                   # sectors are matched by _SECTOR_RE
                words = tuple(normalize_text(text).split())
                if words and _FLOOR_RE.fullmatch(" ".join(words)):
                    continue                   # floors are matched by _FLOOR_RE
                if words:
                    self.phrases.setdefault(words, (kind, set()))[1].update(leaves)
                    self._add_in_chinese(words, kind, leaves)
                    short = _acronym(words) if kind != "name" else None
                    if short:                  # 'HRI lab': human-robot interaction lab
                        self.phrases.setdefault(short, (kind, set()))[1].update(leaves)
                if kind == "name":
                    self._add_name_parts(text, leaves)
                    code = _name_code(text) if not area.usage else None
                    if code:
                        self.phrases.setdefault((code,), ("usage", set()))[1].update(leaves)
                if kind == "usage" and words and _SECTOR_RE.search(" ".join(words)):
                    rest = tuple(_SECTOR_RE.sub(" ", " ".join(words)).split())
                    for key in (rest, rest[-1:]):  # 'A sector main corridor': a corridor
                        if key and key[-1] in _HEADS:
                            self.phrases.setdefault(key, ("usage", set()))[1].update(leaves)
            if area.room_number:
                self.rooms.setdefault(room_key(area.room_number), set()).update(leaves)
            if area.occupant and _looks_like_person(area.occupant):
                for part in normalize_text(area.occupant).split():
                    if len(part) > 2:
                        self.people.setdefault(part, set()).update(leaves)
        self._add_vertical_words(osm_map)
        self._add_usage_words()
        self._add_short_suite_rooms()
        outdoor = {a for a in osm_map.leaf_ids if osm_map.areas[a].area_type is AreaType.OUTSIDE}
        for word in OUTDOOR_WORDS if outdoor else ():
            key = tuple(normalize_text(word).split())
            self.phrases.setdefault(key, ("usage", set()))[1].update(outdoor)
        self.sectors: Dict[str, Set[str]] = {}
        self.sector_floors: Dict[str, Set[str]] = {}   # with its part on other floors
        for match in osm_map.index.keys("sector"):
            letter = match.split()[-1]
            ids = {m.area_id for m in osm_map.index.exact(match, ("sector",))}
            self.sectors[letter] = {leaf for s in ids for leaf in osm_map.leaves_under(s)}
            self.sector_floors[letter] = self.sectors[letter] | {
                leaf for s in same_on_other_floors(osm_map, ids)
                for leaf in osm_map.leaves_under(s)}
        self._add_wing_sectors(osm_map)
        self._add_pinyin()
        self.max_len = max((len(k) for k in self.phrases), default=1)

    def _add_pinyin(self) -> None:
        """A Chinese place word of three or more characters also in pinyin, written as one
        word ('开水间' -> 'kaishuijian'), as people type it without a Chinese keyboard."""
        for key, (kind, areas) in list(self.phrases.items()):
            if len(key) != 1 or not 3 <= len(key[0]) <= 6 or \
                    not re.fullmatch(f"[{CJK}]+", key[0]):
                continue
            syllables = pinyin(key[0])
            if len(syllables) == len(key[0]):
                self.phrases.setdefault(("".join(syllables),), (kind, set()))[1].update(areas)

    def _add_wing_sectors(self, osm_map: OsmAgMap) -> None:
        """Sectors no usage tag names, read from the names of wing structures ('E1c-F1',
        'E1c-F2': sector c), as the paper's building and its CAD floors name wings."""
        wings: Dict[str, Set[str]] = {}
        for area in osm_map.areas.values():
            m = _WING_RE.match(area.name or "")
            if m and area.area_type is AreaType.STRUCTURE:
                wings.setdefault(m.group(1).lower(), set()).update(
                    osm_map.leaves_under(area.id))
        for letter, leaves in wings.items():
            if letter not in self.sectors and leaves:
                self.sectors[letter] = set(leaves)
                self.sector_floors[letter] = set(leaves)
        for letter, leaves in self.sectors.items():
            # its part on other floors also holds the leaves named with its wing's code
            # ('E1c-F2-01' under a parent 'E1c-F2' that the map does not hold)
            codes = {m.group(1).lower() for a in leaves
                     for m in [_WING_LEAF_RE.match(osm_map.areas[a].name or "")] if m}
            self.sector_floors[letter] |= {
                a for a in osm_map.leaf_ids
                for m in [_WING_LEAF_RE.match(osm_map.areas[a].name or "")]
                if m and m.group(1).lower() in codes}

    def _add_in_chinese(self, words: Tuple[str, ...], kind: str, leaves: Set[str]) -> None:
        """A lab named by its field in English ('embedded systems lab') also by its
        Chinese name (嵌入式系统实验室, from the glossary), one word for jieba."""
        if len(words) < 2 or words[-1] not in ("lab", "laboratory"):
            return
        zh = in_chinese(words)
        if zh:
            add_words([zh])
            self.phrases.setdefault((zh,), (kind, set()))[1].update(leaves)

    def _add_name_parts(self, name: str, leaves: Set[str]) -> None:
        """A compound name's parts ('测试实验研究室（湿） E1d-F1-14'): its room number
        and its Chinese part, each a name of its own."""
        folded = fold(name)
        numbers = re.findall(r"[a-z]+\d*[a-z]?(?:-[a-z]*\d+[a-z]?)+|\b\d+[a-z]-?\d+\b", folded)
        codes = re.findall(r"\b[a-z]{1,2}\d{3,5}\b", folded)       # '通道 M1528': its code
        for n in numbers + codes:
            if re.search(r"\d", n) and re.search(r"[a-z]", n):
                self.rooms.setdefault(room_key(n), set()).update(leaves)
        rest = re.sub(r"[(（][^)）]*[)）]", " ", folded)       # '报告厅（363人）': a note
        for n in numbers:
            rest = rest.replace(n, " ")
        if re.search(f"[{CJK}]", rest) and numbers:
            words = tuple(normalize_text(rest).split())
            if words and words not in self.phrases:
                self.phrases[words] = ("usage", set(leaves))      # a kind shared by many
            elif words:
                self.phrases[words][1].update(leaves)
        runs = re.findall(f"[{CJK}]+", rest)
        for run in runs:
            for kind_words in USAGE_WORDS:
                for w in kind_words:
                    # a kind word inside the run; an elevator word also as the whole run
                    # ('货梯': that group of elevators, not every elevator), and so is a
                    # part of a compound name ('残卫 清洁间', '… 空调机房 大厅 …')
                    if re.search(f"[{CJK}]", w) and w in run and \
                            ((w,) != (run,) or kind_words is USAGE_WORDS[0] or len(runs) > 1):
                        self.phrases.setdefault((w,), ("usage", set()))[1].update(leaves)

    def _add_usage_words(self) -> None:
        """Each kind's words in every language stand for the places any of them names."""
        for group in USAGE_WORDS:
            keys = [tuple(normalize_text(w).split()) for w in group]
            areas: Set[str] = set()
            for k in keys:          # a usage, an alias, or a name that is a kind word ('阳台')
                if k in self.phrases and self.phrases[k][0] in ("usage", "alias", "name"):
                    areas |= self.phrases[k][1]
            if not areas:
                continue
            for k in keys:
                if k not in self.phrases:
                    self.phrases[k] = ("usage", set(areas))

    def _add_vertical_words(self, osm_map: OsmAgMap) -> None:
        """'lift'/'staircase' for the map's elevators/stairs, and a vertical area's short
        name without its floor suffix ('SB-E2-F1' and 'SB-E2-F2': 'SB-E2', 'E2')."""
        kinds = {VerticalKind.ELEVATOR: ("lift", "elevator"),
                 VerticalKind.STAIRS: ("staircase", "stairwell", "stairway", "stairs")}
        short: Dict[Tuple[str, ...], Set[str]] = {}
        for kind, words in kinds.items():
            leaves = {a for a in osm_map.leaf_ids if osm_map.areas[a].vertical is kind}
            if not leaves:
                continue
            for w in words:
                self.phrases.setdefault((w,), ("usage", set()))[1].update(leaves)
            for a in leaves:
                stem = re.sub(r"[-_ ]?f\d+$", "", normalize_text(osm_map.areas[a].name or ""))
                tokens = tuple(stem.split())
                if len(tokens) >= 2 and re.search(r"[a-z]", tokens[-1]):
                    short.setdefault(tokens, set()).add(a)
                    short.setdefault(tokens[-1:], set()).add(a)
        lift_words = [tuple(normalize_text(word).split()) for word in USAGE_WORDS[0]]
        for words, areas in list(short.items()):
            number = re.sub(r"^[a-z]+", "", words[-1])
            if len(words) == 1 and number.isdigit() and number != words[-1]:
                if all(osm_map.areas[a].vertical is VerticalKind.ELEVATOR for a in areas):
                    for lift in lift_words:       # 'Aufzug 2', 'elevator 2', '电梯 2'
                        short.setdefault(lift + (number,), set()).update(areas)
        for words, areas in short.items():
            if words not in self.phrases:
                self.phrases[words] = ("name", areas)

    def _add_short_suite_rooms(self) -> None:
        """A lettered room of a suite by its number without the wing code ('203.D' for
        1D-203.D), when no other room has that short form."""
        short: Dict[str, List[str]] = {}
        for k in self.rooms:
            m = re.fullmatch(r"\d*[a-z]+(\d{3,}[a-z])", k)
            if m:
                short.setdefault(m.group(1), []).append(k)
        for key, full in short.items():
            if len(full) == 1 and key not in self.rooms:
                self.rooms[key] = set(self.rooms[full[0]])

    def suite(self, key: str) -> Set[str]:
        """The rooms lettered under a room number the map does not hold itself ('1d203':
        1D-203.A … 1D-203.E), else nothing."""
        if self._suites is None:                 # built once, on first use
            suites: Dict[str, Set[str]] = {}
            for k, areas in self.rooms.items():
                if k[-1:].isalpha() and re.search(r"\d{3,}[a-z]$", k) and k[:-1] not in self.rooms:
                    suites.setdefault(k[:-1], set()).update(areas)
            self._suites = suites
        return self._suites.get(key, set())

    def floor_leaves(self, number: int) -> Tuple[str, Set[str]]:
        """Leaves of the level whose value is ``number`` (or the number-th level)."""
        levels = self.levels
        exact = [lv for lv in levels if level_value(lv) == number]
        level = exact[0] if exact else (levels[number - 1] if 0 < number <= len(levels)
                                        else "")
        return level, (set(self.map.leaves_on_level(level)) if level else set())


_HEADS = {"corridor", "corridors", "hallway", "hall", "lobby", "stairs", "staircase",
          "elevator", "elevators", "toilet", "toilets", "kitchen", "balcony", "entrance"}


def same_on_other_floors(osm_map: OsmAgMap, ids: Set[str]) -> Set[str]:
    """A sector's structure on the other floors: the areas named like it with another
    floor part ('E1d-F1' tagged 'D Sector': 'E1d-F2' too)."""
    out: Set[str] = set()
    for i in ids:
        name = osm_map.areas[i].name or ""
        if not re.search(r"f\d+", name, re.IGNORECASE):
            continue
        pattern = re.compile("^" + re.sub(r"(?i)f\d+", "F\\\\d+", re.escape(name)) + "$",
                             re.IGNORECASE)
        out |= {a.id for a in osm_map.areas.values()
                if a.id not in ids and a.name and pattern.match(a.name)}
    return out


def _looks_like_person(text: str) -> bool:
    words = text.split()
    return len(words) >= 2 and not re.search(r"\b(lab|laboratory|room|office|center|"
                                             r"centre|group|team)\b", text, re.IGNORECASE)


_STOREY_RE = re.compile(r"\b(?:(\d)(\s*\.?\s*)(og|obergeschoss)|(erste|zweite|dritte|vierte)"
                        r"([nrs]?\s+)(og|obergeschoss|stock))\b", re.IGNORECASE)
_DE_ORD_WORD = {n: w for w, n in _DE_ORD.items()}


def storeys_from_ground(lexicon: PlaceLexicon, text: str) -> str:
    """'2. OG', 'im zweiten Stock' count upper floors (the 3rd floor); on a map without
    that floor the writer counted from the ground floor (the 2nd): rewritten so."""
    def fix(m: "re.Match[str]") -> str:
        n = int(m.group(1)) if m.group(1) else _DE_ORD[m.group(4).lower()]
        if n < 2 or lexicon.floor_leaves(n + 1)[1] or not lexicon.floor_leaves(n)[1]:
            return m.group(0)
        return f"{n - 1}{m.group(2)}{m.group(3)}" if m.group(1) else \
            f"{_DE_ORD_WORD[n - 1]}{m.group(5)}{m.group(6)}"
    return _STOREY_RE.sub(fix, text)


FOUND_CACHE = 4096       # texts whose mentions a lexicon keeps (a notice's clauses, re-read)


# a toilet for men or for women ('男卫生间', "the men's toilet", 'Herrentoilette'): the
# map's rooms coded or named so (the paper's MR / WR, the CAD map's 男 / 女)
_TOILETS = frozenset(next(g for g in USAGE_WORDS if "toilet" in g))
_MEN = {"男", "men", "mens", "gents", "herren", "male"}
_WOMEN = {"女", "women", "womens", "ladies", "damen", "female"}


def _gendered(lexicon: PlaceLexicon, words: List[str], i: int, key: Tuple[str, ...],
              areas: Set[str]) -> Set[str]:
    """A toilet word's areas narrowed to the men's or the women's when a word says which."""
    if " ".join(key) not in _TOILETS:
        return areas
    near = set(words[max(0, i - 7):i])   # "the men's and the women's restrooms", '男女卫生间'
    phrase = " ".join(key)
    men = bool(_MEN & near) or phrase.startswith("herren")
    women = bool(_WOMEN & near) or phrase.startswith("damen")
    if men == women:
        return areas
    code, mark = ("mr", "男") if men else ("wr", "女")
    names = {a: (lexicon.map.areas[a].name or "").lower() for a in areas}
    kept = {a for a, n in names.items() if n.endswith(f"-{code}") or mark in n}
    return kept or areas


def find_mentions(lexicon: PlaceLexicon, text: str) -> List[Mention]:
    """Places named in ``text``, longest phrase first, no two overlapping."""
    found = lexicon.found.get(text)
    if found is None:
        if len(lexicon.found) >= FOUND_CACHE:
            lexicon.found.clear()
        found = lexicon.found[text] = tuple(_find_mentions(lexicon, text))
    return list(found)


def _find_mentions(lexicon: PlaceLexicon, text: str) -> List[Mention]:
    norm = canonical(storeys_from_ground(lexicon, text))
    norm = _OF_SECTOR_RE.sub(lambda m: " ".join([m.group(2), "sector", m.group(1)] + ["_"] * (
        len(m.group(0).split()) - len(m.group(1).split()) - 2)), norm)   # same word count
    words = _spelt_digits([_digits(w) for w in norm.split()])
    taken = [False] * len(words)
    out: List[Mention] = []

    def claim(i: int, j: int, kind: str, areas: Iterable[str], vague: bool = False) -> None:
        for k in range(i, j):
            taken[k] = True
        out.append(Mention(" ".join(words[i:j]), kind, frozenset(areas), vague, i, j))

    for n in range(min(lexicon.max_len, len(words)), 0, -1):
        for i in range(len(words) - n + 1):
            if any(taken[i:i + n]):
                continue
            key = tuple(words[i:i + n])
            if n >= 3 and re.fullmatch(r"\d", key[-1]) and re.fullmatch(r"f\d+", key[-2]):
                padded = key[:-1] + ("0" + key[-1],)    # 'E1d-F1-5': the map's E1d-F1-05
                if padded in lexicon.phrases and key not in lexicon.phrases:
                    key = padded
            hit = lexicon.phrases.get(key) or next(
                (lexicon.phrases[k] for k in _singulars(key) if k in lexicon.phrases), None)
            if hit and _equipment(words, i, i + n):
                continue
            if hit and hit[0] == "usage":
                hit = (hit[0], _gendered(lexicon, words, i, key, hit[1]))
            if hit:
                vague = i > 0 and hit[0] in ("usage", "alias") and \
                    (words[i - 1] in _VAGUE and not _every(words, i) or _counted(words, i)
                     and _count(words[i - 1]) < _units(lexicon, hit[1]) and
                     not _beside(words, i, i + n))
                claim(i, i + n, hit[0], hit[1], vague)
    for i in range(len(words)):                       # room numbers in any spelling
        for n in (5, 4, 3, 2, 1):
            if i + n > len(words) or any(taken[i:i + n]):
                continue
            joined = "".join(words[i:i + n])
            if n >= 3 and joined not in lexicon.rooms and re.fullmatch(r"\d", words[i + n - 1]):
                zeroed = "".join(words[i:i + n - 1]) + "0" + words[i + n - 1]
                joined = zeroed if zeroed in lexicon.rooms else joined   # 'E1d-F1-5'
            if joined in lexicon.rooms and re.search(r"\d", joined) and \
                    re.search(r"[a-z]", joined):
                claim(i, i + n, "room_number", lexicon.rooms[joined])
                break
            suite = lexicon.suite(joined)               # '1D-203': its rooms 1D-203.A-E
            if suite and n >= 2:
                claim(i, i + n, "room_number", suite)
                break
    free = " ".join(w if not t else "_" for w, t in zip(words, taken))
    for m in _SECTOR_RE.finditer(free):
        letter = m.group("a") or m.group("b")
        if letter in lexicon.sectors:
            i = len(free[:m.start()].split())
            claim(i, i + 2, "sector", lexicon.sectors[letter])
    for m in _FLOOR_RE.finditer(norm):
        raw = m.group("ord") or m.group("num") or m.group("f")
        number = _ORDINALS.get(raw) or int(re.sub(r"\D", "", raw) or 0)
        level, leaves = lexicon.floor_leaves(number)
        if leaves:
            i = len(norm[:m.start()].split())
            out.append(Mention(m.group(0), "floor", frozenset(leaves), False, i,
                               i + len(m.group(0).split()), level))
    out += _upper_or_lower(lexicon, norm)
    for i, w in enumerate(words):                     # "Soeren's office": one name of a person
        if not taken[i] and w in lexicon.people:
            claim(i, i + 1, "occupant", lexicon.people[w])
    if lexicon.people:
        _chinese_names(lexicon, words, taken, claim)
    out = _ranges(lexicon, words, sorted(out, key=lambda m: m.start))
    return _drop_qualifiers(out)


_CJK_WORD = re.compile(f"^[{CJK}]+$")
_ZH_DIGITS = str.maketrans("零〇一二三四五六七八九", "00123456789")
_TYPO_DIGITS = str.maketrans("ol", "01")


def _spelt_digits(words: List[str]) -> List[str]:
    """Runs of words made of Chinese digits, at least three digits in all ('二 零 五', '二
    零三', as jieba cuts them), as digits (the words keep their places)."""
    out = list(words)
    i = 0
    while i < len(out):
        j = i
        while j < len(out) and out[j] and all(c in "零〇一二三四五六七八九" for c in out[j]):
            j += 1
        if sum(len(w) for w in out[i:j]) >= 3:
            out[i:j] = [w.translate(_ZH_DIGITS) for w in out[i:j]]
        i = max(j, i + 1)
    return out


def _digits(word: str) -> str:
    """A number spelt digit by digit in Chinese ('二零五': 205) or with a letter for a
    digit ('2o9': 209), as a room number is."""
    if len(word) >= 3 and all(c in "零〇一二三四五六七八九" for c in word):
        return word.translate(_ZH_DIGITS)
    if len(word) <= 4 and re.fullmatch(r"[0-9ol]*\d[0-9ol]*", word) and re.search("[ol]", word):
        return word.translate(_TYPO_DIGITS)
    return word


# the upper or the lower floor of a two-floor building ('all washrooms on the upper
# floor', 'Sector C upstairs', '楼下卫生间')
_UPPER_RE = re.compile(r"\b(?:upper|top) (?:floor|level|storey)\b|\bupstairs\b|楼上")
_LOWER_RE = re.compile(r"\b(?:lower|bottom) (?:floor|level|storey)\b|\bdownstairs\b|楼下")


def _upper_or_lower(lexicon: PlaceLexicon, norm: str) -> List[Mention]:
    """Floor mentions for 'upper floor' / 'downstairs' when the map has two floors."""
    levels = sorted(lexicon.levels, key=level_value)
    if len(levels) != 2:
        return []
    out = []
    for rx, level in ((_UPPER_RE, levels[1]), (_LOWER_RE, levels[0])):
        for m in rx.finditer(norm):
            i = len(norm[:m.start()].split())
            out.append(Mention(m.group(0), "floor", frozenset(lexicon.map.leaves_on_level(level)),
                               False, i, i + len(m.group(0).split()), level))
    return out


def _chinese_names(lexicon: PlaceLexicon, words: List[str], taken: List[bool],
                   claim: Callable[[int, int, str, Iterable[str]], None]) -> None:
    """'张佳杰老师': a person named in Chinese, read in pinyin (surname, then the given
    name as one word), who occupies an area under a pinyin name ('Jiajie Zhang')."""
    for i in range(len(words)):
        for n in (3, 2, 1):                           # jieba may cut a name apart
            part = words[i:i + n]
            if len(part) < n or any(taken[i:i + n]) or not all(_CJK_WORD.match(w) for w in part):
                continue
            name = "".join(part)
            syllables = pinyin(name) if 2 <= len(name) <= 4 else []
            if len(syllables) < 2:
                continue
            given = "".join(syllables[1:])
            if given == syllables[0]:                 # '谢谢' is no person
                continue
            areas = lexicon.people.get(syllables[0], set()) & lexicon.people.get(given, set())
            if areas:
                claim(i, i + n, "occupant", areas)
                break


_RANGE_WORDS = {"to", "through", "thru", "until", "bis", "至", "到", "till"}
_EACH = {"each", "every", "all", "各", "每个", "每间", "jede", "jeder", "jedes", "alle"}
_EVEN = {"even", "gerade", "双号", "双数"}
_ODD = {"odd", "ungerade", "单号", "单数"}


def _ranges(lexicon: PlaceLexicon, words: List[str], ms: List[Mention]) -> List[Mention]:
    """'1B-101 to 1B-105', '1B-101至105' (even/odd, 双号/单号, gerade/ungerade): every
    room numbered in the range, not just its ends."""
    lettered = _lettered_ranges(lexicon, words, ms)
    if lettered is not None:
        return lettered
    rooms = [m for m in ms if m.kind in ("room_number", "name") and
             words[m.end - 1].isdigit() and m.end - m.start >= 2]
    if not rooms:
        return ms
    joined = " ".join(words) + " " + "".join(words)
    parity = 1 if any(w in joined for w in _ODD) else 0 if any(
        w in joined for w in _EVEN) else None
    out = list(ms)
    for a in rooms:
        nxt = words[a.end:a.end + 1]
        if not nxt or nxt[0] not in _RANGE_WORDS:
            continue
        prefix, last = "".join(words[a.start:a.end - 1]), words[a.end - 1]
        b = next((r for r in rooms if r.start == a.end + 1), None)
        if b is not None and "".join(words[b.start:b.end - 1]) == prefix:
            hi, end = int(words[b.end - 1]), b.end
        elif a.end + 1 < len(words) and words[a.end + 1].isdigit():
            hi, end = int(words[a.end + 1]), a.end + 2
        else:
            continue
        lo = int(last)
        if not lo < hi <= lo + 200:
            continue
        areas: Set[str] = set()
        for n in range(lo, hi + 1):
            if parity is not None and n % 2 != parity:
                continue
            for key in {prefix + str(n).zfill(len(last)), prefix + str(n)}:
                areas |= lexicon.rooms.get(key, set()) | lexicon.phrases.get(
                    tuple(words[a.start:a.end - 1]) + (str(n).zfill(len(last)),),
                    ("", set()))[1]
        kind = next((m for m in ms if m.kind == "usage" and end <= m.start <= end + 1 and
                     words[m.start - 1] in _EACH), None)
        if kind is not None and areas & kind.areas:
            areas &= kind.areas                 # 'E2-F1-13 至 E2-F1-18 各微型教室'
        out = [m for m in out if m is not a and m is not b]
        out.append(Mention(" ".join(words[a.start:end]), "room_number", frozenset(areas),
                           False, a.start, end))
    return sorted(out, key=lambda m: m.start)


def _lettered_ranges(lexicon: PlaceLexicon, words: List[str], ms: List[Mention]
                     ) -> Optional[List[Mention]]:
    """'1D-103.A 至 1D-103.E': every room of a suite lettered in the range (None when the
    text holds no such range)."""
    for a in ms:
        b = next((m for m in ms if m.start == a.end + 1), None)
        if a.kind != "room_number" or b is None or b.kind != "room_number" or \
                words[a.end] not in _RANGE_WORDS:
            continue
        lo, hi = words[a.end - 1], words[b.end - 1]
        prefix = "".join(words[a.start:a.end - 1])
        if not (re.fullmatch("[a-z]", lo) and re.fullmatch("[a-z]", hi) and lo < hi and
                "".join(words[b.start:b.end - 1]) == prefix):
            continue
        areas: Set[str] = set()
        for c in range(ord(lo), ord(hi) + 1):
            areas |= lexicon.rooms.get(prefix + chr(c), set())
        rest = [m for m in ms if m is not a and m is not b]
        return sorted(rest + [Mention(" ".join(words[a.start:b.end]), "room_number",
                                      frozenset(areas), False, a.start, b.end)],
                      key=lambda m: m.start)
    return None


def _drop_qualifiers(ms: List[Mention]) -> List[Mention]:
    """'elevator E2-P4', 'room 1D-104': a category word next to a named place of that
    category only qualifies it; it does not name every place of the category."""
    specific = [m for m in ms if m.kind in ("name", "room_number", "occupant")]
    out = []
    for m in ms:
        if m.kind in ("usage", "alias") and any(
                (s.start == m.end or s.end == m.start) and s.areas <= m.areas
                for s in specific):
            out.append(Mention(m.phrase, m.kind, m.areas, True, m.start, m.end, m.level))
        else:
            out.append(m)
    return out


_NUMBER_WORDS = {"two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                 "eight": 8, "nine": 9, "ten": 10, "zwei": 2, "drei": 3, "vier": 4, "fuenf": 5}
_CN_COUNT = re.compile(r"^[一二两三四五六七八九十\d]+[间个座部台处套]$")


# a lift that is a machine, not a lift shaft ('a scissor lift stands in the corridor',
# 'cleaned from a lift platform')
_MACHINE_BEFORE = frozenset({"scissor", "aerial", "boom", "hydraulic", "mobile", "cherry",
                             "platform", "work"})
_MACHINE_AFTER = frozenset({"platform", "platforms", "truck", "trucks", "table", "tables",
                            "cage"})


def _equipment(words: List[str], i: int, j: int) -> bool:
    """Whether the words ``i:j`` are a lift named as a machine ('scissor lift', 'lift
    platform')."""
    return words[j - 1] in ("lift", "lifts") and (
        i > 0 and words[i - 1] in _MACHINE_BEFORE or
        j < len(words) and words[j] in _MACHINE_AFTER)


def _counted(words: List[str], i: int) -> bool:
    """'4 classrooms', 'two offices', '两间办公室': a counted category stands for the
    places the notice names one by one, not for every place of its kind ('floor 2
    offices' is a floor, not a count)."""
    prev = words[i - 1]
    if prev.isdigit():                 # (not the minutes of a clock: '9:00-11:00 货梯')
        return i < 2 or words[i - 2] not in ("floor", "sector", "level") and \
            not (len(prev) == 2 and words[i - 2].isdigit())
    return prev in _NUMBER_WORDS or bool(_CN_COUNT.match(prev))


# the words of a place beside another, not of a way to it ('next to', '隔壁'; not '去',
# 'towards'): before the landmark, and (Chinese) after it; the landmarks stage reads them too
BESIDE_BEFORE = frozenset({"by", "near", "beside", "opposite", "behind", "neben", "bei",
                           "gegenueber", "靠近", "对面"})
BESIDE_AFTER = frozenset({"旁", "旁边", "附近", "对面", "一侧", "隔壁", "边上", "旁的", "边", "那边",
                          "这边", "那头"})


def _beside(words: List[str], i: int, j: int) -> bool:
    """A counted kind beside a landmark ('the two lifts next to the lobby', '大厅旁边的两部
    电梯'): the ones nearest it, not a vague count."""
    return bool(set(words[j:j + 4]) & (BESIDE_BEFORE | {"next", "closest", "nearest", "onto"}) or
                BESIDE_AFTER & set(words[max(0, i - 4):i - 1]))   # ('side by side at …')


def _count(word: str) -> int:
    """The number a count word says ('two', '4', '两部'), 0 if none."""
    head = re.match(r"\d+|[一二两三四五六七八九十]", word)
    if head is None:
        return _NUMBER_WORDS.get(word, 0)
    return int(head.group(0)) if head.group(0).isdigit() else _CN_NUM[head.group(0)]


def count_before(words: List[str], i: int) -> int:
    """How many places a count before the place at word ``i`` says ('the two passenger
    lifts', '两部电梯'), 0 if none."""
    return next((n for n in (_count(w) for w in reversed(words[max(0, i - 2):i])) if n), 0)


def _units(lexicon: PlaceLexicon, areas: Set[str]) -> int:
    """How many places of a kind the map holds, a shaft on several floors counted once
    ('两部电梯' on a map of two elevators drawn on two floors each: both of them)."""
    return len({re.sub(r"(?i)-?f\d+\b", "", lexicon.map.areas[a].name or a) for a in areas})


def _singulars(words: Tuple[str, ...]) -> List[Tuple[str, ...]]:
    """Singular forms to try for a plural last word ('offices', 'labs', 'libraries')."""
    last = words[-1]
    return [words[:-1] + (last[:-len(suffix)] + repl,)
            for suffix, repl in (("s", ""), ("es", ""), ("ies", "y"))
            if last.endswith(suffix) and len(last) > len(suffix) + 2]


def floor_of(mentions: Iterable[Mention]) -> Optional[str]:
    """The level a text's floor mention names, if exactly one."""
    levels = {m.level for m in mentions if m.kind == "floor"}
    return levels.pop() if len(levels) == 1 else None
