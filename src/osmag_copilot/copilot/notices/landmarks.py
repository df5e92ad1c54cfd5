"""Landmarks: places a text names only to locate another ('the corridor by the stairs',
'E2电梯厅旁边的开水间', 'the washroom next to Priya Raman's office'), and the one of a
shared name's areas nearest them. Read by the notice judge and the goal grounding."""
from __future__ import annotations

import re
from typing import AbstractSet, FrozenSet, List, Sequence, Tuple

from ...map.area import Area, VerticalKind
from ...map.osmag_map import OsmAgMap
from .mentions import BESIDE_AFTER, BESIDE_BEFORE, Mention, canonical, same_on_other_floors
from .segment import CJK_RE


# words that make the next place a landmark locating another ('the corridor by the
# stairs', '通往楼梯的走廊', 'neben dem Aufzug'), and Chinese words after a landmark
_LANDMARK_BEFORE = {"by", "near", "beside", "towards", "toward", "opposite", "behind",
                    "past", "outside", "ausserhalb", "facing", "an", "am", "neben", "bei",
                    "gegenueber", "zum",
                    "zur", "vor", "通往", "靠近",
                    "对面", "前往", "通向", "连接", "去", "到达"}
_LANDMARK_AFTER = {"旁", "旁边", "附近", "门口", "对面", "前", "外", "一侧", "方向", "那一段",
                   "厅", "口",                     # '电梯厅', '电梯口': the hall of it
                   "那", "那头", "那边", "那侧", "这边", "这头", "一头", "门前", "门外",
                   "那段", "之间", "尽头", "边", "隔壁", "边上", "旁的", "外面", "外边", "外侧",
                   "西头", "东头", "南头", "北头", "两头"}
_FILLERS = {"the", "a", "an", "main", "der", "die", "dem", "den", "das", "des", "west",
            "room", "rooms", "raum", "raeume", "raeumen", "房间",
            "east", "north", "south", "small", "side", "big", "old", "new", "front", "back",
            "号", "suite", "套间", "套房", "seminar", "lecture", "meeting", "conference", "hall",
            "教室", "办公室", "实验室", "会议室", "报告厅", "机房", "老师", "教授",
            "office", "offices", "lab", "labs", "classroom", "classrooms"}
# the kind word before a lift's or staircase's own name ('leads to stairwell ST-05')
_SHAFT_WORDS = {"stairwell", "staircase", "stairs", "lift", "elevator", "aufzug",
                "treppenhaus", "电梯", "楼梯间", "楼梯"}
# a German room word ('vor den Seminarräumen 1B-201 bis 1B-207') also stands between
_ROOM_WORD = re.compile(r"\w*(?:raum|raeume|raeumen|zimmer|zimmern)$")
# place names that are also prepositions ('the corridor outside the 1D-103 suite'): one
# followed by another place only locates
PREPOSITION_NAMES = frozenset({"outside", "draussen", "外面"})
# words before a place that holds the place named just before ('1D-103.C in the suite')
_WITHIN = {"in", "inside", "within", "of", "im", "innerhalb"}
_IN_AFTER = {"里", "内", "中", "里面", "里的", "内的"}     # "套间里的 1D-103.C"
_LANDMARK_PAIRS = {("end", "of"), ("next", "to"), ("front", "of"),
                   ("leading", "to"), ("close", "to"), ("in", "front"),
                   ("exit", "to"), ("the", "exit"), ("with", "the"), ("entrance", "to"),
                   ("entrances", "to"), ("door", "to"), ("doors", "to"),
                   ("opening", "onto"), ("opens", "onto"), ("open", "onto"),
                   ("leads", "to"), ("lead", "to"), ("leads", "from"), ("leading", "from"),
                   ("runs", "from"), ("running", "from"), ("runs", "to"), ("running", "to")}


# in an instruction, the place after '去' is the goal: only the words of a place beside
# another (mentions.BESIDE_BEFORE / BESIDE_AFTER) make it a landmark
_BESIDE_PAIRS = {("next", "to"), ("close", "to"), ("in", "front"), ("front", "of")}


def _after_preposition(before: List[str], words: AbstractSet[str],
                       pairs: AbstractSet[Tuple[str, str]]) -> bool:
    """Whether ``before`` ends in a word or a pair of words that makes a landmark."""
    return bool(before and before[-1] in words or
                len(before) == 2 and (before[0], before[1]) in pairs)


def landmarks(words_text: str, found: List[Mention], beside: bool = False) -> List[Mention]:
    """The places of a clause only named to locate another place (dropped when the
    sentence names some other place); with ``beside``, only those named as beside
    another (an instruction's goal may follow 'to')."""
    words = words_text.split()
    before_words, after_words, pairs = (BESIDE_BEFORE, BESIDE_AFTER, _BESIDE_PAIRS) \
        if beside else (_LANDMARK_BEFORE, _LANDMARK_AFTER, _LANDMARK_PAIRS)

    def start_of(i: int) -> int:
        """Where the words before a place start, past sector and floor words, fillers."""
        while i > 0:
            pair = words[max(0, i - 2):i]          # 'next to the C-sector lobby', '2F'
            if len(pair) == 2 and (pair[0] in ("sector", "floor") and len(pair[1]) == 1 or
                                   pair[1] == "sector" and len(pair[0]) == 1):
                i -= 2
            elif words[i - 1] in _FILLERS and not _german_an(i - 1) or \
                    words[i - 1].isdigit() or _ROOM_WORD.match(words[i - 1]) or \
                    words[i - 1] in _SHAFT_WORDS:
                i -= 1
            else:
                break
        return i

    def _german_an(k: int) -> bool:
        """'an der Lobby': the German preposition, not the English article."""
        return words[k] == "an" and k + 1 < len(words) and words[k + 1] in ("der", "dem", "den")

    def landmark(m: Mention) -> bool:
        i, j = start_of(m.start), m.end
        if i > 1 and words[i - 1].isascii() and words[i - 1].isalpha() and \
                words[i - 2] in ("the", "der", "die", "dem", "den") and \
                not _after_preposition(words[max(0, i - 2):i], before_words, pairs):
            i = start_of(i - 1)                    # an adjective: 'next to the dry labs'
        elif i > 1 and words[i - 1].isascii() and words[i - 1].isalpha() and \
                words[i - 2] in before_words:
            i -= 1                                 # 'beside B corridor', 'near VIP room 1B-109'
        while j < len(words) - 1 and words[j] in _FILLERS:
            j += 1
        before = words[max(0, i - 2):i]
        after = words[j:j + 1]
        again = before in (["and", "to"], ["or", "to"], ["und", "zu"]) and any(   # 'leads to
            _after_preposition(words[max(0, k - 2):k], before_words, pairs)    # X and to Y'
            for k in range(1, i - 1))
        return bool(_after_preposition(before, before_words, pairs) or again or
                    after and after[0] in after_words or
                    not beside and (_container(m) or m.phrase in PREPOSITION_NAMES and
                                    any(0 <= q.start - m.end <= 1 for q in found)))

    def _container(m: Mention) -> bool:
        """A place holding a room that the clause names right after it ('1D-103 套间里的
        1D-103.C', '1D-103 suite, room 1D-103.C') or right before it with 'in' ('1D-103.C
        in the 1D-103 suite')."""
        return m.kind in ("name", "room_number") and len(m.areas) > 1 and any(
            q.kind in ("name", "room_number") and q.areas and q.areas < m.areas and
            (0 <= q.start - m.end <= 4 and (q.phrase.startswith(m.phrase + " ") or
                                            _IN_AFTER & set(words[m.end:q.start])) or
             0 <= m.start - q.end <= 2 and words[q.end] in _WITHIN) for q in found)

    marks = [m for m in found if m.kind != "floor" and landmark(m)]
    return marks + [q for q in found if q not in marks and any(   # 'Priya Raman 办公室 旁边'
        _just_before(words, q, m) and (q.kind in ("occupant", "name", "room_number") and
                                       m.kind in ("usage", "alias") or
                                       bool(q.areas & m.areas)) or   # 'E2 客梯门厅': one place
        _just_before(words, m, q) and bool(q.areas & m.areas)      # 'the stairwell ST-05'
        for m in marks)]


# words between a person's name and the room that names the same place ('Tom Kneip 老师
# 1B-212 办公室')
_TITLES = frozenset({"老师", "教授", "博士", "先生", "女士", "的", "prof", "professor", "dr",
                     "herr", "frau", "s"})


def _just_before(words: List[str], q: Mention, m: Mention) -> bool:
    """Whether ``q`` ends where ``m`` starts, but for titles in between."""
    return q.end <= m.start and all(w in _TITLES for w in words[q.end:m.start])


def name_parts(osm_map: OsmAgMap, low: str, found: List[Mention]) -> List[Mention]:
    """Landmarks named by a part of a compound area name ('E2电梯厅旁边的开水间' on
    a map whose hall is '电梯厅 门厅 客梯 E2-F1-01 客梯'): the one to three areas
    whose names hold every word before a landmark word that no mention claims."""
    words = low.split()
    claimed = {i for m in found for i in range(m.start, m.end)}
    out: List[Mention] = []
    for i, w in enumerate(words):
        if w not in _LANDMARK_AFTER or i == 0 or i - 1 in claimed:
            continue
        j = i
        while j > 0 and i - j < 2 and j - 1 not in claimed and \
                re.fullmatch(r"[a-z]\d|[\u3400-\u9fff]{2,}", words[j - 1]):
            j -= 1
        parts = words[j:i]
        if not parts or not any(CJK_RE.match(x) for x in parts):
            continue
        areas = frozenset(a for a, area in osm_map.areas.items()
                          if area.name and all(x in canonical(area.name) for x in parts))
        if 1 <= len(areas) <= 3:
            out.append(Mention(" ".join(parts), "name", areas, False, j, i))
    return out


_BESIDE = 5.0          # metres: an area this close to a landmark is beside it
_NEAR_CLEAR = 15.0     # metres: or the nearest, when the next is at least twice as far


def _gap(osm_map: OsmAgMap, a: str, marks: Sequence[Area]) -> float:
    """Metres from area ``a`` to the nearest of ``marks`` on its floor (any floor for a
    stairwell or lift drawn on one floor: it passes the floors above and below)."""
    area = osm_map.areas[a]
    spans = area.vertical != VerticalKind.NONE
    return min((area.polygon.distance(p.polygon) for p in marks
                if p.level == area.level or spans), default=float("inf"))


def nearest(osm_map: OsmAgMap, m: Mention, near: FrozenSet[str], count: int = 0) -> Mention:
    """A name shared by several areas ('开水间') beside a landmark ('理论与计算研究室
    旁边那间'): the one of them nearest the landmark (the ``count`` nearest, 'the two lifts
    by the corridor')."""
    if m.kind not in ("name", "usage") or len(m.areas) < 2 or not near or \
            m.kind == "name" and len({osm_map.areas[a].name for a in m.areas}) == 1 and \
            len({osm_map.areas[a].level for a in m.areas}) == len(m.areas):
        return m              # one place drawn on each floor ('staircase E1-ST-01')
    marks = [osm_map.areas[a] for a in near if a in osm_map.areas]
    if not marks:
        return m

    levels = {p.level for p in marks}
    # a kind read on another floor than its landmarks ('二楼主走廊（1A-201~1A-211门口）',
    # the kind found on floor 1 before the floor narrows it): its namesakes on theirs
    areas = m.areas if any(osm_map.areas[a].level in levels or
                           osm_map.areas[a].vertical != VerticalKind.NONE for a in m.areas) else \
        frozenset(a for a in same_on_other_floors(osm_map, set(m.areas))
                  if osm_map.areas[a].level in levels)

    def gap(a: str) -> float:
        return _gap(osm_map, a, marks)

    if not areas:
        return m

    def touching(a: str) -> int:
        """How many of the landmarks touch it ('the corridor in front of 2C-201 to 2C-208':
        the one along all of them, not a neighbour touching one)."""
        area = osm_map.areas[a]
        return sum(area.polygon.distance(p.polygon) < 1.0 for p in marks if p.level == area.level)

    along = len(marks) >= 3                  # a row of rooms, not one place's areas
    ranked = sorted(sorted(areas), key=lambda a: (-touching(a) if along else 0, gap(a)))
    first = gap(ranked[0])
    clear = len(ranked) > 1 and first <= _NEAR_CLEAR and gap(ranked[1]) >= 2 * first
    if first > _BESIDE and not clear:        # nothing of it is beside the landmark, nor
        return m                             # clearly the nearest (7 m against 25 m)
    chosen = [a for a in ranked[:max(1, count)] if gap(a) <= max(_BESIDE, first)]
    return Mention(m.phrase, m.kind, frozenset(chosen), m.vague, m.start, m.end, m.level)


# parts of a sector ('the side entrance of C sector next to E1-ST-02', 'C区入口'): with a
# landmark, only the sector's areas by it are meant
_PART_BEFORE = {"entrance", "exit", "end", "corner", "eingang", "ausgang", "ende", "ecke"}
_PART_AFTER = {"entrance", "exit", "入口", "出口", "门口", "尽头", "拐角", "eingang", "ausgang"}


def part_of(low: str, m: Mention) -> bool:
    """Whether a part word names a part of the sector ``m`` ('entrance of C sector',
    'C区入口')."""
    words = low.split()
    before = words[max(0, m.start - 3):m.start]
    after = words[m.end:m.end + 2]
    if after and after[0] in _SIDE_WORDS:
        after = after[1:]                     # 'C-sector side entrance'
    return bool(len(before) >= 2 and before[-1] in ("of", "to", "des", "von") and
                before[-2] in _PART_BEFORE or after and after[0] in _PART_AFTER)


_SIDE_WORDS = {"side", "main", "back", "rear", "front", "north", "south", "east", "west",
               "侧", "东", "西", "南", "北", "后", "前", "主"}


def part_by(osm_map: OsmAgMap, m: Mention, near: FrozenSet[str],
            passages: FrozenSet[str] = frozenset()) -> Mention:
    """A sector named by a part of it beside landmarks: its areas nearest them (within a
    metre, on their floors; its ``passages`` among them, if any: an entrance is a way in),
    or the whole sector when none is so near."""
    marks = [osm_map.areas[a] for a in near if a in osm_map.areas]
    gaps = {a: _gap(osm_map, a, marks) for a in m.areas if a not in near}
    best = min(gaps.values(), default=float("inf"))
    if best > 1.0:
        return m
    by = frozenset(a for a, g in gaps.items() if g <= best + 0.05)
    return Mention(m.phrase, "name", by & passages or by, m.vague, m.start, m.end, m.level)


# words naming the place right outside another ('1D-105 门口', 'in front of 2B-203')
_FRONT_AFTER = {"门口", "门前", "门外", "外面", "外边"}
_FRONT_BEFORE = (("in", "front", "of"), ("outside",), ("vor",), ("vor", "dem"))


def framed(words: List[str], m: Mention, after: AbstractSet[str],
           before: Sequence[Tuple[str, ...]]) -> bool:
    """Whether one of ``after`` follows the place ``m``, or one of the word runs ``before``
    ends right before it (articles and 'room(s)' between them left out)."""
    lead = tuple(w for w in words[max(0, m.start - 4):m.start]
                 if w not in ("the", "room", "rooms"))
    j = m.end + (m.end < len(words) - 1 and words[m.end] in _FILLERS)   # '1B-105 教室门口'
    return j < len(words) and words[j] in after or any(lead[-len(b):] == b for b in before)


def in_front(low: str, m: Mention) -> bool:
    """Whether the clause names the place right outside ``m`` rather than ``m``."""
    return framed(low.split(), m, _FRONT_AFTER, _FRONT_BEFORE)
