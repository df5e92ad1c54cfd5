"""The offline judge of notifications: relevant or not, which areas, hard or soft, when.

A notification is relevant when a sentence names a place of this map together with a
disruption (closure, renovation, drill, party or crowding, maintenance, upgrade,
construction ...), or restricts an elevator, stairs or the outdoors for this robot. Clauses
that say a place stays available ("can be accessed", "remains open") restrict nothing;
categories named vaguely ("some classrooms") are not places. Weather in a time update
limits the outdoor areas.
"""
from __future__ import annotations

import re
from datetime import datetime
from typing import List, Optional, Sequence, Set, Tuple

from ..map.area import AreaType
from .events import Event, time_window
from .judges import Judgement
from .mentions import Mention, PlaceLexicon, find_mentions
from .messages import Message

HARD_CUES = (r"clos(?:e|ed|ure|ing)", r"shut(?:\s+down)?", r"renovat\w*", r"construct\w*",
             r"refurbish\w*", r"repair\w*", r"maintenance", r"maintain\w*", r"upgrad\w*",
             r"install\w*", r"drill", r"evacuat\w*", r"fire(?!\s+extinguisher)", r"alarm",
             r"party", r"celebrat\w*", r"ceremony", r"gathering", r"crowd\w*", r"flood\w*",
             r"leak\w*", r"hazard\w*", r"spill\w*", r"out of (?:service|order)",
             r"not available", r"unavailable", r"blocked", r"restricted", r"no entry",
             r"do not enter", r"don t enter", r"forbidden", r"prohibited", r"off limits",
             r"inaccessible", r"disinfect\w*", r"fumigat\w*", r"paint\w*")
SOFT_CUES = (r"busy", r"clean\w*", r"wet floor", r"slippery", r"noisy", r"visit\w*",
             r"tour", r"exhibition", r"queue\w*")
PROHIBIT_CUES = (r"don t (?:take|use|enter|go|cross|arrange)", r"do not (?:take|use|enter|go|"
                 r"cross|arrange)", r"avoid\w*", r"refrain", r"keep (?:away|out)",
                 r"stay (?:away|out)", r"not (?:be )?(?:used|allowed)")
AVAILABLE_CUES = (r"can (?:still )?be (?:accessed|used|reached|entered)", r"remains? open",
                  r"will (?:still )?be open", r"(?:is|are) (?:still )?open", r"available",
                  r"not (?:be )?affected", r"unaffected", r"(?:is|are|remains?) accessible",
                  r"as usual", r"alternative")
UNIVERSAL = r"\b(?:the )?(?:whole|entire) building\b|\b(?:all|every) (?:areas?|rooms?|" \
            r"places?|floors?)\b"
BAD_WEATHER_HARD = r"\b(?:storm\w*|typhoon|hurricane|snow\w*|ic[ey]|hail|flood\w*|blizzard)\b"
BAD_WEATHER_SOFT = r"\b(?:rain\w*|shower\w*|drizzl\w*|wind\w*|fog\w*|wet)\b"


def _any(patterns, text: str) -> Optional[str]:
    for p in patterns:
        m = re.search(rf"\b{p}\b", text)
        if m:
            return m.group(0)
    return None


def _sentences(text: str) -> List[str]:
    text = re.sub(r"^\s*(?:send time|date|time)\s*:.*$", " ", text,
                  flags=re.IGNORECASE | re.MULTILINE)
    parts = re.split(r"(?<=[.!?;])\s+|\n\s*\n|\n(?=\s*\d+\s*[.)])|\s+-\s+", text)
    return [p.strip() for p in parts if p.strip()]


def _clauses(sentence: str) -> List[str]:
    return [c for c in re.split(r",|\band\b|\bbut\b|\bwhile\b|\bwhereas\b", sentence)
            if c.strip()]


def _narrow(m: Mention, specific: List[Mention]) -> Mention:
    if m.kind not in ("usage", "alias"):
        return m
    named = [s.areas for s in specific if s.areas and s.areas <= m.areas]
    if not named:
        return m
    return Mention(m.phrase, m.kind, frozenset().union(*named), m.vague, m.start, m.end,
                   m.level)


def _qualify_floors(places: List[Mention], osm_map) -> List[Mention]:
    """'the B sector corridor on the second floor': the floor narrows the other places;
    a floor alone ('the second floor is closed') stands for the whole floor."""
    floors = {p.level for p in places if p.kind == "floor"}
    others = [p for p in places if p.kind != "floor"]
    if not floors or not others:
        return places
    out = []
    for p in others:
        narrowed = frozenset(a for a in p.areas
                             if floors & set(osm_map.levels_of(a)))
        out.append(Mention(p.phrase, p.kind, narrowed or p.areas, p.vague, p.start, p.end))
    return out


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[^0-9a-z]+", " ", text.lower()).split())


class EventJudge:
    """Rules over one map's place lexicon; deterministic and explainable."""

    def __init__(self, lexicon: PlaceLexicon) -> None:
        self.lexicon = lexicon
        m = lexicon.map
        self.all_leaves = frozenset(m.leaf_ids)
        self.outdoor = frozenset(a for a in m.leaf_ids
                                 if m.areas[a].area_type is AreaType.OUTSIDE)

    def judge(self, msg: Message, now: datetime, events: Sequence[Event] = ()
              ) -> Judgement:
        """The rules' reading of one message (``events`` are not needed by the rules)."""
        if msg.is_time_update:
            return self._time_update(msg)
        hard: Set[str] = set()
        soft: Set[str] = set()
        named: List[str] = []
        cues: List[str] = []
        # "Elevator maintenance ... elevator E2-P4 is out of service": a category the
        # notice also names specifically stands for those places only
        specific = [p for p in find_mentions(self.lexicon, msg.subject + "\n" + msg.text)
                    if p.kind in ("name", "room_number", "occupant")]
        for sentence in _sentences(msg.subject + "\n\n" + msg.text):
            kept = " , ".join(c for c in _clauses(sentence)
                              if not _any(AVAILABLE_CUES, _norm(c)))
            low = _norm(kept)
            cue_hard = _any(HARD_CUES, low) or _any(PROHIBIT_CUES, low)
            cue_soft = _any(SOFT_CUES, low)
            if not (cue_hard or cue_soft):
                continue
            places = _qualify_floors([_narrow(p, specific)
                                      for p in find_mentions(self.lexicon, kept)
                                      if not p.vague], self.lexicon.map)
            if re.search(UNIVERSAL, low):
                places.append(Mention("the whole building", "universal", self.all_leaves))
            if not places:
                continue
            target = hard if cue_hard else soft
            for p in places:
                target.update(p.areas)
                named.append(p.phrase)
            cues.append(cue_hard or cue_soft or "")
        soft -= hard
        if not hard and not soft:
            return Judgement(False, "names no place of this map together with a "
                             "disruption" if not named else "no disruption of a named place")
        body = re.sub(r"^\s*send time\s*:.*$", " ", msg.subject + "\n" + msg.text,
                      flags=re.IGNORECASE | re.MULTILINE)
        start, end, how = time_window(body, msg.send_time, now)
        where = ", ".join(dict.fromkeys(named))
        reason = f"'{', '.join(dict.fromkeys(cues))}' at {where}; window {how}"
        summary = msg.subject or (_sentences(msg.text)[0][:160] if msg.text.strip() else msg.id)
        event = Event(msg.id, summary, start, end, tuple(sorted(hard)), tuple(sorted(soft)),
                      msg.id, reason)
        return Judgement(True, reason, event, named=tuple(dict.fromkeys(named)))

    def _time_update(self, msg: Message) -> Judgement:
        weather = msg.weather.lower()
        areas: Tuple[str, ...]
        soft: Tuple[str, ...]
        if self.outdoor and re.search(BAD_WEATHER_HARD, weather):
            areas, soft = tuple(sorted(self.outdoor)), ()
        elif self.outdoor and re.search(BAD_WEATHER_SOFT, weather):
            areas, soft = (), tuple(sorted(self.outdoor))
        else:
            return Judgement(True, f"time update {msg.clock:%Y-%m-%d %H:%M}"
                             + (f", weather {msg.weather}" if msg.weather else ""),
                             clock=msg.clock)
        assert msg.clock is not None
        event = Event(f"weather:{msg.weather.lower()}", f"weather: {msg.weather}", msg.clock,
                      msg.clock.replace(hour=23, minute=59, second=59), areas, soft, msg.id,
                      f"weather '{msg.weather}' limits the outdoor areas")
        return Judgement(True, event.reason, event, clock=msg.clock)
