"""Words for grounding instructions in any language a map uses (en, de, zh).

- :func:`relative_step`: relative floor words ('upstairs', 'one floor down', '楼上',
  '楼下', 'oben', 'nach unten') as +1 / -1 / 0;
- :func:`label_match`: the areas whose labels (name, usage, alias, occupant) the
  instruction's words cover best, after glossing Chinese words and German compound parts
  into English, folding transliterations (ö / oe / o) and allowing small typos. It serves
  where the notice reader's exact phrases (:mod:`.notices.mentions`) find no place or only
  a generic one ('计算机视觉实验室', 'Serverraum', 'Soren Schwertfegers office').
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from difflib import SequenceMatcher
from typing import FrozenSet, List, Optional, Set, Tuple

from ..map.osmag_map import OsmAgMap
from .notices.glossary import DE_PARTS, ZH_GLOSS
from .notices.segment import CJK, words as normalize_text

_UP = re.compile(r"\bupstairs\b|\b(?:one |a )?(?:floor|level|storey) (?:up|above|higher)\b|"
                 r"\bup (?:one |a )?(?:floor|level)\b|\b(?:the )?(?:floor|level) above\b|"
                 r"楼上|上一?层|上一?楼|\boben\b|\bnach oben\b|\bstock (?:hoeher|höher)\b|"
                 r"\b(?:right |directly |just )?(?:above|over) (?:this|that|it|us|here|me)\b|"
                 r"\bdarueber\b|\bdarüber\b|\büber uns\b|\bueber uns\b|正上方|"
                 r"\boberen (?:stockwerk|stock|etage|geschoss)\b|\bupper (?:floor|level)\b",
                 re.IGNORECASE)
_DOWN = re.compile(r"\bdownstairs\b|\b(?:one |a )?(?:floor|level|storey) (?:down|below|"
                   r"lower)\b|\bdown (?:one |a )?(?:floor|level)\b|\b(?:the )?(?:floor|"
                   r"level) below\b|楼下|下一?层|下一?楼|\bunten\b|\bnach unten\b|"
                   r"\b(?:right |directly |just )?(?:below|beneath|under(?:neath)?) (?:this|that|"
                   r"it|us|here|me)\b|\bdarunter\b|\bunter uns\b|正下方|"
                   r"\bunteren (?:stockwerk|stock|etage|geschoss)\b|\blower (?:floor|level)\b",
                   re.IGNORECASE)

# words that alone name no place ('room 3D-301': a room of some number)
GENERIC = frozenset({"room", "area", "space", "zone", "place", "floor", "level", "building",
                     "hall", "raum", "zimmer", "房间", "地方"})
_PERSON = re.compile(r"老师|教授|先生|女士|同学|博士|院长|校长|主任|书记|处长|所长|"   # titles too
                     r"\bprof\b|\bdr\b|\bherrn?\b|\bfrau\b|"
                     r"\bmr\b|\bms\b|\bmrs\b|\bdekans?\b|\bdirektors?\b|"
                     r"\b(?!(?:wo)?men'|children'|ladies')[a-z]+'s\b",
                     re.IGNORECASE)                 # not "the women's toilet"
_KINDS = ("occupant", "name", "alias", "usage")


_SAME_FLOOR = re.compile(r"\b(?:this|the same|same|my|our) (?:floor|level|storey)\b|"
                         r"同一层|同层|本层|这一?层|这层楼|同一楼层|本楼层|"
                         r"\b(?:dieser|diesem|derselben|demselben|gleichen) (?:etage|stock|"
                         r"stockwerk|geschoss|ebene)\b", re.IGNORECASE)


def same_floor(text: str) -> bool:
    """'on this floor', '同一层', 'auf dieser Etage': the robot's own floor."""
    return bool(_SAME_FLOOR.search(normalize_text(text)) or _SAME_FLOOR.search(text.lower()))


def relative_step(text: str) -> int:
    """+1 for a relative word up, -1 down, 0 for none (or both)."""
    up, down = bool(_UP.search(text)), bool(_DOWN.search(text))
    return 0 if up == down else 1 if up else -1


def skeleton(word: str) -> str:
    """A transliteration-proof form: 'soeren', 'sören', 'soren' -> 'soren'."""
    return word.replace("oe", "o").replace("ae", "a").replace("ue", "u")


def _de_parts(word: str) -> List[str]:
    """English words of a German compound's known parts (empty if it has none)."""
    out: List[str] = []
    for tail, english in DE_PARTS.items():
        if word.endswith(tail) and len(word) > len(tail) + 2:
            head = word[:-len(tail)].rstrip("s")
            out += list(english) + list(DE_PARTS.get(head, (head,)))
    return out


def query_words(text: str) -> Set[str]:
    """The instruction's words, glossed and folded (see the module docstring)."""
    out: Set[str] = set()
    for w in normalize_text(text).split():
        out.add(w)
        out.update(ZH_GLOSS.get(w, ()))
        if re.fullmatch(f"[{CJK}]+", w) and len(w) > 2 and w not in ZH_GLOSS:
            for k, v in ZH_GLOSS.items():      # a word jieba kept whole: its known parts
                if k in w:
                    out.update(v)
        if re.fullmatch("[a-z]+", w):
            out.update(DE_PARTS.get(w, ()))    # a German word of a place alone ('Labor')
            out.update(_de_parts(w))
            if w.endswith("s") and len(w) > 4:
                out.add(w[:-1])                # 'Schwertfegers office'
    return {skeleton(w) for w in out}


def _label_words(text: str) -> Tuple[str, ...]:
    text = re.sub(r"[（(][^）)]*[）)]", " ", text)          # '报告厅（363人）'
    return tuple(skeleton(w) for w in normalize_text(text).split()
                 if not re.search(r"\d", w))


def _close(a: str, b: str) -> bool:
    if a == b:
        return True
    if len(a) < 4 or len(b) < 4 or a[0] != b[0] or re.search(f"[{CJK}]", a + b):
        return False                   # a typo keeps the first letter ('upstairs')
    return SequenceMatcher(None, a, b).ratio() >= 0.8


@dataclass(frozen=True)
class LabelMatch:
    """Areas whose label the instruction covers: ``matched`` of its words (``exact``
    of them spelt as in the map)."""

    label: str
    kind: str
    areas: FrozenSet[str]
    matched: int
    coverage: float
    exact: int = 0


def label_match(osm_map: OsmAgMap, text: str) -> Optional[LabelMatch]:
    """The best-covered label of the map, or None (nothing but generic words matched;
    a person asked for and no occupant matched)."""
    query = query_words(text)
    best: Optional[LabelMatch] = None
    for area in osm_map.areas.values():
        for kind in _KINDS:
            label = getattr(area, kind, None)
            if not label:
                continue
            words = _label_words(label)
            if not words:
                continue
            hits = [w for w in words if any(_close(w, q) for q in query)]
            cover = len(hits) / len(words)
            if not hits or all(w in GENERIC for w in hits) or \
                    (cover < 1 and (len(hits) < 2 or cover < 0.66)):
                continue
            leaves = frozenset(osm_map.leaves_under(area.id)) or frozenset({area.id})
            cand = LabelMatch(label, kind, leaves, len(hits), cover,
                              sum(w in query for w in hits))
            if best is None or _rank(cand) > _rank(best):
                best = cand
            elif _rank(cand) == _rank(best):      # 'shower' on two floors: both
                best = LabelMatch(best.label, best.kind, best.areas | leaves,
                                  best.matched, best.coverage, best.exact)
    if best is not None and _PERSON.search(text) and best.kind != "occupant":
        return None
    return best


def asks_for_person(text: str) -> bool:
    """'王老师', 'Prof. X', "Anna's office": the instruction names a person."""
    return bool(_PERSON.search(text))


def _rank(m: LabelMatch) -> Tuple[int, int, float, int]:
    return m.matched, m.exact, m.coverage, int(m.kind == "occupant")
