"""References between the places a notice names: apposition ('VIP 会议室（1B-109）'), lists
('1A-101, 1A-102 and 1A-104'), demonstratives ('该会议室', 'these two labs': what the notice
named before) and moves ('the meetings held in 2A-203 move to 1A-103')."""
from __future__ import annotations

import re
from typing import Dict, FrozenSet, List, Optional, Set, Tuple

from .landmarks import PREPOSITION_NAMES, framed
from .mentions import USAGE_WORDS, Mention
from .segment import CJK_RE, compact


_CONJUNCTIONS = {"and", "or", "to", "und", "oder", "bis", "和", "及", "与", "或", "至", "到",
                 "以及", "还有", "plus", "with", "mit", "samt", "sowie", "also", "auch", "incl",
                 "inkl", "包括", "包含"}


def listed(words: List[str], found: List[Mention], seed: List[Mention],
           adjacent: bool = True) -> List[Mention]:
    """``seed`` with the precise places listed with it ('1A-101, 1A-102 and 1A-104':
    next to each other, or with one conjunction between; unless ``adjacent``, only room
    numbers, or two names of one place ('Mars Lab 1D-105'), next to each other)."""
    precise = sorted((q for q in found if q.kind in ("room_number", "name", "occupant")),
                     key=lambda q: q.start)
    chain = list(seed)
    grown = True
    while grown:
        grown = False
        for q in precise:
            if q in chain:
                continue
            if any((adjacent or q.kind == c.kind == "room_number" or q.areas & c.areas) and
                   (q.start == c.end or q.end == c.start) or
                   q.start == c.end + 1 and words[c.end] in _CONJUNCTIONS or
                   q.end + 1 == c.start and words[q.end] in _CONJUNCTIONS for c in chain):
                chain.append(q)
                grown = True
    return chain


# the key prefix of what apposition first taught a kind word (refs[APPOSED + word])
APPOSED = "="


def apposed(low: str, found: List[Mention],
            refs: Optional[Dict[str, FrozenSet[str]]] = None,
            restricting: bool = True) -> List[Mention]:
    """'E2-F1-13 至 E2-F1-17 的微型教室', '1B-202 的办公室', 'VIP 会议室（1B-109）', '1B-109
    VIP 会议室': a kind word beside precise places describes them; it stands for those of
    them that are of its kind (nothing more). ``refs`` learns what each such kind word
    described, for a later 'this room' ('该会议室'), and, in a clause that may restrict
    (``restricting``), what it first described (under ``APPOSED``)."""
    words = low.split()
    out = []
    along: List[Mention] = []
    for m in found:
        if m.kind in ("usage", "alias"):
            before = [q for q in found if q.kind in ("room_number", "name") and
                      not _locating(words, q) and
                      (q.end == m.start or q.start == m.end or q.end + 1 == m.start and
                       (words[q.end] in ("的", "of", "the") or
                        words[q.end] not in _CONJUNCTIONS and
                        (CJK_RE.match(words[q.end]) or
                         re.fullmatch(r"[a-z]{2,4}", words[q.end]))))]
            if before:
                before = listed(words, found, before)
                described = frozenset().union(*(q.areas for q in before))
                if refs is not None:
                    refs[m.phrase] = described               # the newest, and the first
                    if restricting:
                        refs.setdefault(APPOSED + m.phrase, described)
                inside = described & m.areas
                after = all(q.start >= m.end for q in before)
                if not inside and m.phrase in _PASSAGES and after:
                    along.extend(before)     # 'corridor (1D-101 … 1D-108)': rooms along it
                elif not inside:
                    continue
                else:
                    m = Mention(m.phrase, m.kind, inside, m.vague, m.start, m.end, m.level)
        out.append(m)
    return [m for m in out if m not in along]


# kind words of passages (the corridor groups of USAGE_WORDS): rooms named in apposition
# after one are the rooms along it
_PASSAGES = {w for group in USAGE_WORDS if {"corridor", "main corridor"} & set(group)
             for w in group}


# words saying precise places only locate the kind beside them ('走廊（2A-201至2A-208门前）',
# 'the corridor in front of rooms 1A-201 to 1A-211'): the part of it by them, not them
_BY_AFTER = {"门口", "门前", "门外", "旁", "旁边", "附近", "对面", "外", "外面", "隔壁", "边上"}
_BY_BEFORE = (("in", "front", "of"), ("outside",), ("next", "to"), ("vor",), ("by",),
              ("along",), ("entlang",))


def _locating(words: List[str], q: Mention) -> bool:
    """Precise places named as where a part of another place is (before a 'by' word)."""
    return framed(words, q, _BY_AFTER, _BY_BEFORE) or \
        q.phrase in PREPOSITION_NAMES                 # a place name that is a preposition


# words pointing back at a place named before ('该会议室', '这几段走廊', 'these rooms')
_DEMONSTRATIVES = {"这", "该", "此", "这些", "那", "那些", "上述", "以上", "这个", "那个",
                   "这段", "那段", "这条", "那条", "这间", "那间", "这片", "那片",
                   "these", "this", "those", "said", "above", "diese", "dieser", "diesen",
                   "dieses", "jene", "jenen"}
_MEASURES = {"几段", "段", "间", "个", "两个", "几个", "几间", "两间", "些", "条", "几条", "部",
             "两部", "处", "几处", "two", "zwei", "beiden", "both"}


def _referring(words: List[str], m: Mention) -> bool:
    """A kind word after a demonstrative ('该会议室', '这 几段 走廊', 'these rooms')."""
    i = m.start - 1
    if i >= 1 and words[i] in _MEASURES:
        i -= 1
    return i >= 0 and words[i] in _DEMONSTRATIVES


def _just_named(words: List[str], m: Mention, found: List[Mention]
                ) -> Optional[FrozenSet[str]]:
    """The precise places named right before the demonstrative of the kind word ``m``
    ('1B-101 to 1B-105, these rooms'), when the kind holds them."""
    i = m.start - 1
    if i >= 1 and words[i] in _MEASURES:
        i -= 1
    before = [q for q in found if q.kind in ("name", "room_number") and i - 1 <= q.end <= i]
    areas = frozenset().union(*(q.areas for q in before)) if before else frozenset()
    return areas if areas and areas & m.areas else None


def resolve_references(low: str, found: List[Mention], refs: Dict[str, FrozenSet[str]]
                       ) -> Tuple[List[Mention], Set[Tuple[str, int]]]:
    """A clause's places with each kind word after a demonstrative standing for what the
    notice named with it before ('VIP 会议室 1B-209 … 该会议室': 1B-209). Returns the
    places and the (phrase, start) of those resolved."""
    words = low.split()
    out: List[Mention] = []
    resolved: Set[Tuple[str, int]] = set()
    for m in found:
        if m.kind in ("usage", "alias") and _referring(words, m):
            kin = [areas for key, areas in refs.items()     # precise places of its kind
                   if key.startswith("#") and areas <= m.areas]
            several = m.phrase.endswith("s") or words[m.start - 1] in _MEASURES
            just = _just_named(words, m, found)     # 'E2-F1-08 到 E2-F1-12 这几间微型教室'
            alike = [areas for key, areas in refs.items()    # the same kind in other words
                     if key[:1] not in "#@=" and key != m.phrase and areas < m.areas]
            meant = just or refs.get(m.phrase) or (frozenset().union(*kin) if several and kin
                                                   else kin[-1] if kin else
                                                   alike[-1] if alike else None)
            if meant:
                resolved.add((m.phrase, m.start))
                m = Mention(m.phrase, m.kind, meant, False, m.start, m.end, m.level)
        elif m.kind in ("usage", "alias") and _repeated(words, m, refs):
            resolved.add((m.phrase, m.start))      # '1B-109 VIP 会议室 … 期间会议室谢绝进入'
            m = Mention(m.phrase, m.kind, refs[m.phrase], False, m.start, m.end, m.level)
        out.append(m)
    return out, resolved


# words before a kind word that make it other places than those named with it before
_NOT_THE_SAME = {"other", "others", "another", "all", "every", "each", "any", "remaining",
                 "其他", "其它", "其余", "所有", "全部", "各", "每个", "别的", "另", "另外",
                 "andere", "anderen", "alle", "jeder", "jede", "some", "其他的"}


def _repeated(words: List[str], m: Mention, refs: Dict[str, FrozenSet[str]]) -> bool:
    """A kind word said again, bare and singular, after apposition named its place (one
    of its kind, or one the map does not tag with it: '1B-109 VIP 会议室 … 会议室全程封闭')."""
    meant = refs.get(m.phrase)
    return bool(meant) and meant is not None and \
        (meant < m.areas or meant == refs.get(APPOSED + m.phrase) and not meant & m.areas) and \
        not m.phrase.endswith("s") and \
        not (m.start > 0 and words[m.start - 1] in _NOT_THE_SAME | _MEASURES)


def each_of_part(low: str, found: List[Mention]) -> List[Mention]:
    """'C 区一楼各走廊', 'jeder Flur im 2. OG': 'each' before a kind word with a sector or
    floor in its clause means all of that kind there (a place, not a vague mention)."""
    if not any(m.kind in ("sector", "floor") for m in found):
        return found
    words = low.split()
    return [Mention(m.phrase, m.kind, m.areas, False, m.start, m.end, m.level)
            if m.vague and m.start > 0 and words[m.start - 1] in ("各", "每个", "每条")
            else m for m in found]


def learn_references(found: List[Mention], refs: Dict[str, FrozenSet[str]],
                     resolved: Set[Tuple[str, int]]) -> None:
    """What each kind word of a clause stood for, unless apposition taught it already,
    and its precise places (keys '#…', newest last)."""
    for m in found:
        if m.kind in ("usage", "alias") and (m.phrase, m.start) not in resolved:
            refs.setdefault(m.phrase, m.areas)
        elif m.kind in ("name", "room_number", "occupant") and m.areas:
            refs.pop("#" + m.phrase, None)
            refs["#" + m.phrase] = m.areas


# an alternative by moving: the places after it are where things go, those before it
# where they were ('the meetings held in 2A-203 move to 1A-103', '原定在该会议室的会议请改到…')
_MOVED_TO = re.compile(r"\b(?:moved?|moves|moving|relocated?|relocating|shifted) to\b|"
                       r"\bverlegt (?:nach|in|ins)\b|改到|改在|移至|搬到|改至|迁至|挪到")


def moved_to(low: str, places: List[Mention]) -> List[Mention]:
    """The places of an alternative clause after its 'moved to' (all when it has none)."""
    words = low.split()
    m = _MOVED_TO.search(low)
    if m is not None:
        at = len(low[:m.start()].split())
    else:
        m = _MOVED_TO.search(compact(low))   # a Chinese cue cut into words by jieba
        if m is None:
            return places
        at = next((i for i in range(len(words) + 1)
                   if len(compact(" ".join(words[:i]))) >= m.start()), len(words))
    return [p for p in places if p.start >= at] or places


__all__ = ["listed", "apposed", "resolve_references", "each_of_part", "learn_references",
           "moved_to"]
