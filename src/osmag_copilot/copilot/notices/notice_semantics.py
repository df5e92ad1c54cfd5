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
from typing import Dict, Optional, Tuple

HARD, SOFT = "hard", "soft"


@dataclass(frozen=True)
class Category:
    """One kind of notice: its effect and its cue patterns (on normalised text)."""

    name: str
    effect: str
    cues: Tuple[str, ...]


CLOSURE = Category("closure", HARD, (
    r"clos(?:e|ed|es|ure|ures|ing)", r"shut(?:\s+down)?", r"locked", r"no entry",
    r"no access", r"inaccessible", r"not (?:be )?(?:accessible|entered)", r"off limits",
    r"out of bounds", r"restricted", r"forbidden", r"prohibited", r"sealed(?: off)?",
    r"cordon\w*", r"barricad\w*", r"fenced off", r"blocked"))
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
    r"keep (?:away|out)", r"stay (?:away|out)", r"not (?:be )?(?:used|allowed)"))
OUTAGE = Category("outage", HARD, (
    r"out of (?:service|order|operation)", r"outages?",
    r"not (?:be )?(?:in service|in operation|operat\w*|work\w*|running|run|available)",
    r"unavailable", r"stopped", r"suspended", r"interrupted", r"broken(?: down)?",
    r"(?:is|are|be|go|goes) down", r"shut down"))
CROWD = Category("crowd", SOFT, (
    r"part(?:y|ies)", r"celebrat\w*", r"ceremon\w*", r"reception(?!\s+desk)",
    r"gathering\w*", r"crowd\w*", r"exhibition\w*", r"fairs?", r"festival\w*",
    r"concerts?", r"tours?", r"touring", r"visitors?", r"open day", r"guests?",
    r"queue\w*", r"busy"))
WORKS = Category("works", SOFT, (
    r"maintenance", r"maintain\w*", r"repair\w*", r"technicians?", r"electricians?",
    r"plumbers?", r"contractors?", r"workers?", r"painters?", r"(?:re)?painting",
    r"ladders?", r"scaffold\w*", r"works? in progress", r"working", r"nois[ey]\w*"))
CLEANING = Category("cleaning", SOFT, (
    r"clean\w*", r"wax\w*", r"polish\w*", r"mop\w*", r"wet floors?", r"wet", r"slippery"))
AVOIDANCE = Category("avoidance", SOFT, (
    r"avoid\w*", r"refrain\w*", r"stay clear", r"keep clear", r"minimi[sz]e"))
WEATHER = Category("weather", SOFT, (
    r"rain\w*", r"storm\w*", r"thunder\w*", r"lightning", r"typhoons?", r"hurricanes?",
    r"snow\w*", r"ic[ey]", r"hail\w*", r"blizzards?", r"gales?", r"strong winds?",
    r"fog\w*", r"heat(?:wave)?", r"heat wave", r"cold", r"freez\w*", r"frost\w*", r"smog",
    r"haze", r"air quality", r"pollution", r"(?:high|low|extreme) temperatures?"))
STAY_IN = (r"stay (?:indoors|inside)", r"remain (?:indoors|inside)",
           r"not (?:to )?go (?:out|outside|outdoors)", r"don t go (?:out|outside|outdoors)",
           r"no outdoor")
END = (r"re ?open(?:s|ed|ing)?", r"(?:is|are) open again", r"open again",
       r"back (?:in|into|to) (?:service|operation|use|normal)",
       r"(?:has|have) been (?:cancel+ed|called off|lifted|completed|finished|repaired|"
       r"fixed|restored)", r"cancel+ed", r"called off",
       r"(?:is|are|was|were) (?:now )?(?:complete|completed|finished|over|lifted|restored)",
       r"no longer (?:closed|restricted|in effect)", r"resumed")
FUTURE = r"\b(?:will|shall|going to)\b"
AVAILABLE = (r"can (?:still )?be (?:accessed|used|reached|entered)", r"remains? open",
             r"will (?:still )?be open", r"(?:is|are) (?:still )?open(?! again)",
             r"(?:is|are|remains?|still) available", r"not (?:be )?affected", r"unaffected",
             r"(?:is|are|remains?) accessible", r"as usual", r"normally")
SERVICES = (r"wi ?fi", r"wireless", r"network\w*", r"internet", r"e ?mails?", r"printers?",
            r"printing", r"copiers?", r"payroll", r"telephones?", r"phones?", r"hot water",
            r"water supply", r"boilers?", r"software", r"systems?", r"servers?",
            r"websites?", r"portal", r"vpn", r"accounts?", r"projectors?", r"databases?")
FOREIGN = (r"canteens?", r"cafeterias?", r"dining halls?", r"restaurants?",
           r"dormitor(?:y|ies)", r"dorms?", r"residence halls?", r"residences?",
           r"student (?:centre|center)s?", r"gym(?:nasium)?s?", r"stadiums?",
           r"sports? (?:centre|center|field|hall|ground)s?", r"athletic (?:centre|center)s?",
           r"swimming pools?", r"(?:badminton|tennis|basketball) courts?",
           r"(?:university )?librar(?:y|ies)", r"clinics?", r"hospitals?", r"car parks?",
           r"parking (?:lot|area|garage)s?", r"administration building", r"other campus\w*",
           r"\w+ campus", r"buildings? (?:no )?\d+", r"(?:no|number) \d+ building")

RESTRICTING = (CLOSURE, RENOVATION, SAFETY, PROHIBITION, OUTAGE, CROWD, WORKS, CLEANING,
               AVOIDANCE)
KEPT_WITH_SERVICE = (CLOSURE, RENOVATION, SAFETY, PROHIBITION)


def find(patterns: Tuple[str, ...], text: str) -> Optional[str]:
    """The first cue of ``patterns`` in normalised ``text`` (whole words)."""
    for p in patterns:
        m = re.search(rf"\b(?:{p})\b", text)
        if m:
            return m.group(0)
    return None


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


def read(text: str, blanked: str = "") -> Reading:
    """The categories of one normalised sentence (a service, looked for in ``blanked``:
    the text with the map's place names blanked, drops the works, cleaning, crowd and
    avoidance cues, and the outage cue for non-vertical places)."""
    service = find(SERVICES, blanked or text)
    cues: Dict[str, str] = {}
    for cat in RESTRICTING:
        if service and cat not in KEPT_WITH_SERVICE and cat is not OUTAGE:
            continue
        cue = find(cat.cues, text)
        if cue is not None:
            cues[cat.name] = cue
    end = find(END, text) if not re.search(FUTURE, text) else None
    return Reading(cues, service, end, find(STAY_IN, text), find(WEATHER.cues, text))


def available(text: str) -> bool:
    """A clause saying a place stays usable ("remains open", "works normally")."""
    return find(AVAILABLE, text) is not None


def foreign(text: str) -> Optional[str]:
    """A facility the notice names outside this map (in text with its map places blanked)."""
    return find(FOREIGN, text)


__all__ = ["Category", "Reading", "read", "available", "foreign", "find", "HARD", "SOFT"]
