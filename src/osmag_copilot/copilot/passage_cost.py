"""PassageCostEvaluator: the goal area of an instruction, and a passage cost pc_i per door.

Offline (no model): the goal is grounded in the map's semantic index; pc_i follows the
paper's scheme: base 10, 0 for doors likely open (automatic doors, openings, a door whose
last traversal succeeded), and more for doors that failed, old failures weighing less
(half-life).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import datetime
from typing import Dict, List, Optional, Tuple

from shapely.errors import ShapelyError

from ..errors import OsmAgError
from .memory.experience import Experience
from .grounding_words import (LabelMatch, asks_for_person, label_match, relative_step,
                              same_floor)
from .judges import GoalGrounder, GoalGrounding
from .notices.landmarks import landmarks, name_parts, nearest
from .notices.mentions import (Mention, PlaceLexicon, canonical, find_mentions,
                               floor_numbers, floor_of)
from ..map.osmag_map import OsmAgMap, level_value
from ..map.passage import PassageType

_SPECIFIC = {"occupant": 0, "room_number": 0, "name": 0, "alias": 1, "usage": 2,
             "sector": 3, "floor": 4}
# a usage tag that names a sector ('B Sector' on the paper map's E1b-F1): a sector
_SECTOR_WORDS = re.compile(r"^(?:sector [a-z]|[a-z] sector)$")


def _rank(m: Mention) -> int:
    """How specific a mention is (lower first): a sector's usage tag ranks as a sector, so
    'any classroom in the B sector' goes to a classroom there, not to the sector."""
    if m.kind == "usage" and _SECTOR_WORDS.match(m.phrase):
        return _SPECIFIC["sector"]
    return _SPECIFIC.get(m.kind, 5)


_SAME = re.compile(r"\bsame (?:room|place|area|office|lab)\b", re.IGNORECASE)


class GroundingError(OsmAgError):
    """An instruction names no area of the map."""


@dataclass(frozen=True)
class CostParams:
    base: float = 10.0
    likely_open: float = 0.0
    failure: float = 40.0           # one fresh failure; several add up
    max_cost: float = 100.0
    half_life_h: float = 24.0


def passage_costs(osm_map: OsmAgMap, experience: Experience, now: datetime,
                  p: CostParams = CostParams()) -> Dict[str, float]:
    """pc_i of every passage."""
    out: Dict[str, float] = {}
    for pid, passage in osm_map.passages.items():
        w = experience.failure_weight(pid, now, p.half_life_h)
        if w > 0:
            out[pid] = min(p.max_cost, max(p.base, p.failure * w))
        elif passage.passage_type in (PassageType.AUTOMATIC, PassageType.OPENING) or \
                experience.last_success(pid) is not None or passage.inter_floor:
            out[pid] = p.likely_open
        else:
            out[pid] = p.base
    return out


def ground_goal(osm_map: OsmAgMap, instruction: str, current_area: Optional[str] = None,
                lexicon: Optional[PlaceLexicon] = None) -> GoalGrounding:
    """The one leaf area an instruction sends the robot to, with an explanation."""
    lexicon = lexicon or PlaceLexicon(osm_map)
    missing = _missing_floor(osm_map, instruction)
    counted = _stock_floor(osm_map, instruction, missing)
    if missing is not None and counted is None:
        raise GroundingError(f"the map has no floor {missing} ({instruction!r}); its floors "
                             f"are {', '.join(osm_map.levels)}")
    mentions = _not_denied(instruction, find_mentions(lexicon, instruction))
    code = _ROOM_CODE.search(instruction)
    if code and not any(m.kind in ("name", "room_number") for m in mentions):
        raise GroundingError(f"no area of the map is {code.group(0)} ({instruction!r}): "
                             f"a room code names one room, not its kind")
    level = counted or floor_of(mentions) or relative_level(osm_map, instruction,
                                                            current_area)
    if _SAME.search(instruction):
        if current_area is None:
            raise GroundingError("'the same room' needs the robot's current area (--from)")
        return _same_room(osm_map, current_area, level)
    places = [m for m in mentions if m.kind != "floor" and not m.vague] or \
        [m for m in mentions if m.kind != "floor"]
    if places and all(_rank(m) >= _SPECIFIC["sector"] for m in places):
        places += [m for m in mentions if m.vague and m.kind in ("usage", "alias")
                   and m not in places]    # 'any classroom in the B sector': one there
    located = _beside(osm_map, instruction, mentions, places)  # 'the washroom next to X'
    beside, places = located is not places, located
    step = relative_step(instruction) if not floor_of(mentions) else 0
    labelled = label_match(osm_map, instruction)
    if labelled is not None and _SECTOR_WORDS.match(" ".join(labelled.label.lower().split())) \
            and any(_rank(m) < _SPECIFIC["sector"] for m in places):
        labelled = None                    # 'the B-sector balcony': a balcony, not the sector
    if not places:
        if labelled is not None:
            return _labelled_goal(osm_map, labelled, current_area, level, step)
        return _fuzzy_goal(osm_map, instruction, current_area, level)
    best = min(places, key=lambda m: (_rank(m), len(m.areas)))
    if labelled is not None and not beside and _SPECIFIC.get(best.kind, 5) >= 1 and \
            labelled.matched > len(best.phrase.split()) and \
            (labelled.areas & best.areas or best.kind in ("usage", "alias")):
        # 'VIP会议室', 'computer vision lab': a label covers more than the generic word
        if labelled.exact < labelled.matched or not places[1:]:
            return _labelled_goal(osm_map, labelled, current_area, level, step)
        best = Mention(labelled.label, labelled.kind, labelled.areas)
    if best.kind in ("usage", "alias") and asks_for_person(instruction) and not beside:
        try:        # "王磊老师办公室": a person's office, not any office
            return _fuzzy_goal(osm_map, instruction, current_area, level, strict=True)
        except GroundingError:
            raise GroundingError(f"no occupant of the map is the person named in "
                                 f"{instruction!r}") from None
    best = _within(osm_map, _marked(osm_map, best, instruction), places, level)
    explicit = counted or floor_of(mentions)
    if explicit and best.kind in ("usage", "alias") and not beside and \
            not any(explicit in osm_map.levels_of(a) for a in best.areas):
        raise GroundingError(f"no {best.phrase} of the map is on floor {explicit} "
                             f"({instruction!r}): there is one on "
                             f"{', '.join(sorted({osm_map.areas[a].level for a in best.areas}))}")
    if _SPECIFIC.get(best.kind, 5) >= 1 and len(best.areas) > 1 and not beside:
        # "the computer vison lab": a generic word matched, a misspelt name may be meant
        try:
            fuzzy = _fuzzy_goal(osm_map, instruction, current_area, level, strict=True)
        except GroundingError:
            fuzzy = None
        if fuzzy is not None:
            return fuzzy
    return choose_goal(osm_map, best, current_area, level, step)


# a room code of the kinds the maps use ('E1d-F1-20', '1D-205', '2A-203')
_ROOM_CODE = re.compile(r"(?<![\w-])(?:[A-Za-z]\d+[a-z]?-F\d+-\d+|\d[A-Za-z]-\d{3})(?![\w-])")


def _beside(osm_map: OsmAgMap, instruction: str, mentions: List[Mention],
            places: List[Mention]) -> List[Mention]:
    """'the washroom next to Priya Raman's office', 'E2电梯厅旁边的开水间': a place named
    beside another only locates the goal, which is the one of its areas nearest it."""
    low = canonical(instruction)
    marks = landmarks(low, mentions + name_parts(osm_map, low, mentions), beside=True)
    rest = [m for m in places if m not in marks]
    if not marks or not rest:
        return places
    precise = [m for m in marks if m.kind in ("occupant", "name", "room_number")]
    near = frozenset().union(*(m.areas for m in precise or marks))
    return [nearest(osm_map, m, near) for m in rest]


_DENYING = {"not", "nicht", "kein", "keine", "不是", "非", "不在", "而不是"}


def _not_denied(instruction: str, mentions: List[Mention]) -> List[Mention]:
    """An instruction's floors without those it denies ('im ersten Stock (nicht EG)',
    'upstairs, not the ground floor')."""
    words = canonical(instruction).split()
    return [m for m in mentions if not (m.kind == "floor" and 0 < m.start <= len(words) and
                                        words[m.start - 1] in _DENYING)]


def _missing_floor(osm_map: OsmAgMap, instruction: str) -> Optional[int]:
    """A floor the instruction names that the map does not hold ('送到三楼 …' on a
    two-floor map, '二楼' on a one-floor CAD map): the goal cannot be there."""
    values = {level_value(lv) for lv in osm_map.levels}
    for n in floor_numbers(instruction):
        if n not in values and not 0 < n <= len(osm_map.levels):
            return n
    return None


def _stock_floor(osm_map: OsmAgMap, instruction: str, missing: Optional[int]
                 ) -> Optional[str]:
    """'im zweiten Stock' is read as the 2nd upper floor (the 3rd); people also count
    'Stock' from the ground floor: when the map lacks the upper reading, the level
    below it."""
    if missing is None or not re.search(r"\bstock(?:werk)?\b", instruction.lower()):
        return None
    return next((lv for lv in osm_map.levels if level_value(lv) == missing - 1), None)


def _labelled_goal(osm_map: OsmAgMap, lm: LabelMatch, current: Optional[str],
                   level: Optional[str], step: int) -> GoalGrounding:
    """The goal a covered label names (:func:`label_match`), its spelling explained."""
    g = choose_goal(osm_map, Mention(lm.label, lm.kind, lm.areas), current, level, step)
    if lm.exact == lm.matched:
        return g
    return GoalGrounding(g.goal_area, g.explanation + f" (close spelling: {lm.exact} of "
                         f"{lm.matched} words as in the map)", g.alternatives)


def relative_level(osm_map: OsmAgMap, text: str, current: Optional[str]) -> Optional[str]:
    """'upstairs' / 'downstairs': the level above / below the robot's area; 'on this
    floor', '同一层': its own level."""
    step = relative_step(text)
    if not current or current not in osm_map.areas:
        return None
    if not step:
        return osm_map.areas[current].level if same_floor(text) else None
    levels = sorted(osm_map.levels, key=level_value)
    here = osm_map.areas[current].level
    if here not in levels:
        return None
    i = levels.index(here) + step
    return levels[i] if 0 <= i < len(levels) else None


def _marked(osm_map: OsmAgMap, best: Mention, instruction: str) -> Mention:
    """'一间测试实验研究室（干）': of a kind several areas share, those whose names carry
    the instruction's bracketed mark ('（干）', not '（湿）')."""
    marks = re.findall(r"[（(]([^）)]{1,8})[）)]", instruction)
    if not marks or len(best.areas) < 2:
        return best
    keep = frozenset(a for a in best.areas
                     if any(re.search(rf"[（(]{re.escape(x)}[）)]", osm_map.areas[a].name or "")
                            for x in marks))
    return Mention(best.phrase, best.kind, keep, best.vague, best.start, best.end) \
        if keep and keep != best.areas else best


def _within(osm_map: OsmAgMap, best: Mention, places: List[Mention],
            level: Optional[str]) -> Mention:
    """'the meeting room in the D sector': a place narrowed by the sectors named with
    it, where they overlap (and keep an area on the floor asked for)."""
    areas = best.areas
    for other in places:
        both = areas & other.areas
        if level and not any(level in osm_map.levels_of(a) for a in both):
            continue
        if other is not best and other.kind == "sector" and both:
            areas = both
    return best if areas == best.areas else Mention(best.phrase, best.kind, areas,
                                                    best.vague, best.start, best.end)


def choose_goal(osm_map: OsmAgMap, m: Mention, current: Optional[str],
                level: Optional[str], step: int = 0) -> GoalGrounding:
    """The candidate on ``level``; else, with a relative ``step`` (+1 up, -1 down) and
    the robot's area, the nearest floor that way holding one; else the robot's floor,
    then the lowest."""
    cands = sorted(m.areas)
    on = [a for a in cands if level and level in osm_map.levels_of(a)]
    if not on and step and current in osm_map.areas:
        at = level_value(osm_map.areas[current].level)
        way = [a for a in cands if (level_value(osm_map.areas[a].level) - at) * step > 0]
        if way:
            near = min(abs(level_value(osm_map.areas[a].level) - at) for a in way)
            on = [a for a in way if abs(level_value(osm_map.areas[a].level) - at) == near]
    if not on and step and current not in osm_map.areas and len(cands) > 1:
        top = (max if step > 0 else min)(level_value(osm_map.areas[a].level) for a in cands)
        on = [a for a in cands if level_value(osm_map.areas[a].level) == top]   # 'the upper
    cands = on or cands                                      # floor' with no robot's area
    if len(cands) > 1:
        here = osm_map.areas[current].level if current else None
        same = [a for a in cands if here and here in osm_map.levels_of(a)]
        pool = same or [a for a in cands if osm_map.areas[a].level ==
                        min((osm_map.areas[c].level for c in cands), key=level_value)]
        if current and len(pool) > 1:
            cx, cy = osm_map.areas[current].anchor()
            pool.sort(key=lambda a: (osm_map.areas[a].anchor()[0] - cx) ** 2 +
                      (osm_map.areas[a].anchor()[1] - cy) ** 2)
        cands = pool + [a for a in cands if a not in pool]
    goal = cands[0]
    area = osm_map.areas[goal]
    what = {"occupant": "occupied by", "room_number": "room number", "name": "named",
            "alias": "known as", "usage": "used as", "sector": "in"}.get(m.kind, m.kind)
    explanation = f"'{m.phrase}' -> {osm_map.display(goal)} ({what} " \
                  f"{_label(area, m.kind)}, level {area.level})"
    alts = tuple(osm_map.display(a) for a in cands[1:6])
    if alts:
        explanation += f"; also matching: {', '.join(alts)}"
    return GoalGrounding(goal, explanation, alts)


def _label(area, kind: str) -> str:
    return {"occupant": area.occupant, "room_number": area.room_number, "alias": area.alias,
            "usage": area.usage}.get(kind) or area.name


def _same_room(osm_map: OsmAgMap, current: str, level: Optional[str]) -> GoalGrounding:
    here = osm_map.areas[current]
    if level is None or level == here.level:
        return GoalGrounding(current, f"'the same room' is the robot's area "
                             f"{osm_map.display(current)}")
    best, overlap = None, 0.0
    for a in osm_map.leaves_on_level(level):
        try:
            inter = osm_map.areas[a].polygon.intersection(here.polygon).area
        except ShapelyError:
            continue
        if inter > overlap:
            best, overlap = a, inter
    if best is None or overlap < 0.3 * here.polygon.area:
        raise GroundingError(f"no area on level {level} lies where "
                             f"{osm_map.display(current)} is")
    return GoalGrounding(best, f"'the same room' on level {level}: "
                         f"{osm_map.display(best)} covers {overlap / here.polygon.area:.0%} "
                         f"of {osm_map.display(current)}'s footprint")


def _same_numbers(asked: List[str], key: str) -> bool:
    """A close spelling keeps the numbers asked for: a room number is read exactly."""
    have = re.findall(r"\d+", key)
    return not asked or not have or set(asked) <= set(have)


def _fuzzy_goal(osm_map: OsmAgMap, instruction: str, current: Optional[str],
                level: Optional[str], strict: bool = False) -> GoalGrounding:
    tail = re.split(r"\b(?:to|into|towards|at|in)\b", instruction, flags=re.IGNORECASE)[-1]
    tail = re.sub(r"^\s*(?:the|a|an)\s+", "", tail.strip(" .!?"), flags=re.IGNORECASE)
    kinds = ("occupant", "name", "room_number") if strict else \
        ("name", "room_number", "occupant", "usage", "alias", "sector")
    hits = osm_map.index.fuzzy(tail, kinds, cutoff=0.85 if strict else 0.8) if tail else []
    asked = re.findall(r"\d+", tail)
    hits = [h for h in hits if _same_numbers(asked, h[1].key)]   # 'E1d-F1-15' is not -14
    if not hits:
        raise GroundingError(f"no area of the map is named in {instruction!r}")
    ratio, match = hits[0]
    leaves = set(osm_map.leaves_under(match.area_id)) or {match.area_id}
    m = Mention(match.key, match.kind, frozenset(leaves))
    g = choose_goal(osm_map, m, current, level)
    return GoalGrounding(g.goal_area, g.explanation + f" (close spelling of '{tail}', "
                         f"{ratio:.0%})", g.alternatives)


@dataclass(frozen=True)
class Evaluation:
    """The PassageCostEvaluator's answer: the goal and pc_i of every passage."""

    goal: GoalGrounding
    costs: Dict[str, float]

    @property
    def degraded(self) -> bool:
        return self.goal.degraded


class OfflineGoalGrounder:
    """The goal from the map's semantic index; adds no passage costs."""

    def __init__(self, osm_map: OsmAgMap, lexicon: Optional[PlaceLexicon] = None) -> None:
        self.map = osm_map
        self.lexicon = lexicon or PlaceLexicon(osm_map)

    def ground(self, instruction: str, current_area: Optional[str],
               experience: Experience, now: datetime
               ) -> Tuple[GoalGrounding, Dict[str, float]]:
        return ground_goal(self.map, instruction, current_area, self.lexicon), {}


class PassageCostEvaluator:
    """pc_i from door types and experience; the goal from a :class:`GoalGrounder`
    (offline by default; an LLM grounder may also name pc_i, which win)."""

    def __init__(self, osm_map: OsmAgMap, experience: Optional[Experience] = None,
                 grounder: Optional[GoalGrounder] = None,
                 params: CostParams = CostParams()) -> None:
        self.map, self.params = osm_map, params
        self.experience = experience or Experience()
        self.grounder: GoalGrounder = grounder or OfflineGoalGrounder(osm_map)

    def costs(self, now: Optional[datetime] = None) -> Dict[str, float]:
        """pc_i of every passage from door types and experience alone (no goal)."""
        return passage_costs(self.map, self.experience, now or datetime.now(), self.params)

    def evaluate(self, instruction: str, current_area: Optional[str] = None,
                 now: Optional[datetime] = None) -> Evaluation:
        now = now or datetime.now()
        costs = passage_costs(self.map, self.experience, now, self.params)
        goal, extra = self.grounder.ground(instruction, current_area, self.experience, now)
        return Evaluation(goal, {**costs, **extra})
