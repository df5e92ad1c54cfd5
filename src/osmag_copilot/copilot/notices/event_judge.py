"""The offline judge of notifications: relevant or not, which areas, hard or soft, when.

Sentence by sentence (:mod:`.notice_semantics` says what each category of sentence
means): a sentence restricts the places of this map it names, hard or soft by its
category; weather restricts the outdoor areas; the end of an event (a reopening, a
cancellation, completed works) lifts the places it names from the tracked events. A
category word ("the elevators") stands for the
places of that category the notice names specifically ("elevator E2"), else for all of
them; a floor narrows the other places of its sentence. Clauses about a place that stays
available, about a facility outside this map, or naming a place only vaguely ("some
classrooms") restrict nothing.
"""
from __future__ import annotations

import re
from dataclasses import replace
from datetime import datetime, timedelta
from typing import (AbstractSet, Callable, Dict, FrozenSet, List, Optional, Sequence, Set,
                    Tuple)

from ...map.area import AreaType, VerticalKind
from . import notice_semantics as ns
from ..memory.events import Event
from ..judges import Judgement, PlaceRole
from .mentions import (USAGE_WORDS, Mention, PlaceLexicon, canonical, count_before,
                       find_mentions, storeys_from_ground)
from ..messages import Message
from .profile import RobotProfile
from .extent import (ALL_FLOORS, BETWEEN, PARITY, PART_NOUNS, PLACE_NOUNS, WHOLE, by_parity,
                     floor_qualifiers, qualify_floors, scope_areas, sector_qualifies,
                     sectors_of)
from .references import (APPOSED, apposed, each_of_part, learn_references, listed, moved_to,
                         resolve_references)
from .landmarks import (PREPOSITION_NAMES, in_front, landmarks, name_parts, nearest, part_by,
                        part_of)
from .segment import CJK_RE, ITEM, clauses, compact, sentences, word_tag
from .time_window import (END_OF_DAY, FURTHER_NOTICE, first_day, has_end_clock, has_time,
                          names_a_day, time_window)

UNIVERSAL = r"\b(?:the )?(?:whole|entire) building\b|\b(?:all|every) (?:areas?|rooms?|" \
            r"places?|floors?)\b"


def _body(text: str) -> str:
    """The text without its mail header lines (send time, date, subject); a 'Time:' line
    is the event's ('Time: Thu Nov 5, 10:00-16:00'), kept."""
    return re.sub(r"^\s*(?:send time|date|subject)\s*:.*$", " ", text,
                  flags=re.IGNORECASE | re.MULTILINE)


def _sentences(text: str) -> List[str]:
    return sentences(_body(text))


_clauses = clauses


# a social gathering ('farewell party', 'Weihnachtsfeier', '聚会'): in a room, not in the way
_PARTY = re.compile(r"part(?:y|ies)|farewell|get together|feier|聚会|欢送|聚餐|茶话会")


# a closure said not to happen ('the kitchen will NOT be closed', '不会封闭', 'wird nicht gesperrt')
_NOT_CLOSED = re.compile(r"\b(?:will|shall|wird|werden)\s+(?:\w+\s+)?(?:not|no longer|nicht|nicht "
                         r"mehr)\s+(?:be\s+)?(?:closed|blocked|locked|shut|gesperrt|geschlossen)|"
                         r"(?:不会|不再)(?:封闭|关闭)|(?:暂不|不再)(?:施工|装修|封闭)")
# categories of works or events a notice can say hinder no one ('只在报告厅内部进行，不影响
# 大厅和走道通行'); a closure or a ban it cannot
_WORKS_ONLY = frozenset({"works", "renovation", "cleaning", "crowd"})


# a request for another time than the restriction's ('东西今晚带走哦', 'please clear your
# desks tonight'): no part of its window
_REQUEST_THEN = re.compile(r"(?:请|please|bitte)[^，,。；;]*?(?:今晚|今天|tonight|today|heute)|"
                           r"(?:今晚|今天|tonight|today|heute)[^，,。；;]*?(?:带走|收回|拿走|搬走|取走)",
                           re.IGNORECASE)


def _without_requests(text: str) -> str:
    """``text`` without its clauses that ask the reader to do something at another time
    and restrict nothing themselves."""
    parts = re.split(r"(?<=[，,；;])", text)
    kept = [p for p in parts if not (_REQUEST_THEN.search(p) and
                                     not ns.restricting_cue(_norm(p)))]
    return "".join(kept) if kept else text


def _norm(text: str) -> str:
    return canonical(text)


# kinds of room a notice may name by number one by one ('the classrooms 1D104, 1D106')
_ROOM_KINDS = {"classroom", "classrooms", "office", "offices", "room", "rooms", "lab", "labs",
               "laboratory", "laboratories", "教室", "办公室", "实验室", "房间", "raum", "raeume",
               "buero", "bueros", "labor", "labore"}


def _narrow(m: Mention, specific: List[Mention]) -> Mention:
    """A category ('the elevators') or a place standing for several areas ('the Mars
    Lab') that the notice also names more precisely ('elevator E2', '1D-105') stands for
    the precise places only."""
    if m.kind not in ("usage", "alias") and len(m.areas) < 2 or m.kind == "room_number":
        return m                          # a room number (or a range of them) is precise
    named = [s.areas for s in specific if s.areas and s.areas <= m.areas and
             (m.kind in ("usage", "alias") or s.areas < m.areas)]
    if not named and m.kind in ("usage", "alias") and m.phrase in _ROOM_KINDS:
        # 'some classrooms ... the 4 classrooms are 1D104, 1D106, ...': rooms the map
        # does not tag with the kind, named one by one, are the rooms the kind means
        named = [s.areas for s in specific if s.kind == "room_number" and s.areas]
    if not named:
        return m
    return Mention(m.phrase, m.kind, frozenset().union(*named), m.vague, m.start, m.end,
                   m.level)


def _floors_in_context(read: List[Tuple[str, List[Mention]]], subject: bool = False
                       ) -> List[Tuple[str, List[Mention]]]:
    """A sentence naming only floors (or a subject line naming only floors and sectors:
    'waxing – D sector, 2nd floor') while other sentences name places there: they only
    say where those are."""
    named = frozenset().union(*(p.areas for _, ps in read for p in ps
                                if p.kind not in ("floor", "sector", "universal")))
    out = []
    for i, (sentence, places) in enumerate(read):
        kinds = ("floor", "sector") if i == 0 and subject else ("floor",)
        if places and all(p.kind in kinds or i == 0 and subject and PARITY.match(p.phrase)
                          for p in places) and \
                all(p.areas & named for p in places) and not WHOLE.search(sentence):
            places = []
        out.append((sentence, places))
    return out


# words that refer back to the places of the sentence before ('Both rooms are closed',
# 'Die Räume sind gesperrt', '上述房间禁止进入')
_ANAPHORA = {"both", "these", "those", "they", "them", "it", "rooms", "room", "area",
             "areas", "beide", "beiden", "diese", "dieser", "diesen", "sie", "raeume", "raum",
             "bereich", "该", "上述", "这些", "此", "两间", "该区域", "房间", "期间", "dort", "there"}
# a demonstrative: a sentence referring back with a floor means that floor of the places
# named before ('on the 2nd floor of those two wings', 'im Obergeschoss dieser Bereiche')
_DEMONSTRATIVE = {"these", "those", "both", "beide", "beiden", "diese", "dieser", "diesen",
                  "上述", "这些", "这两个", "那两个"}
# 'other' of a use, not of places ('closed to any other use')
_OTHER_USE = re.compile(r"\b(?:any|all|every) other (?:use|uses|purpose|purposes|events?|"
                        r"bookings?|activities)\b|\bandere\w* (?:nutzung\w*|zwecke\w*)\b|"
                        r"\bother (?:people|persons|visitors|staff|students)\b|"   # of people
                        r"\bandere\w* (?:personen|leute|besucher\w*)\b|"
                        r"(?:其他|其它) ?(?:人员|人|同学|老师|师生)")
# words of a sentence about the places other than those named before ('the other two stay
# closed', '其余房间照常'): it does not refer back to them
_OTHERS = {"other", "others", "remaining", "rest", "übrigen", "uebrigen", "anderen", "其余",
           "其他", "其它", "另外", "剩下"}


# a sentence keeping the rest of a partly ended closure ('The others stay closed until
# 17:00', '其余房间仍然封闭至下午5点', 'die anderen bleiben bis 17 Uhr gesperrt')
_STAYS = re.compile(r"\b(?:stay|stays|remain|remains)\s+(?:\w+\s+)?(?:closed|shut|blocked|"
                    r"locked|out of (?:service|order))\b|\bbleib\w*\s+(?:\w+\s+){0,4}"
                    r"(?:gesperrt|geschlossen|zu|ausser betrieb)\b|(?:仍然?|依然|继续|还)"
                    r"(?:在|处于)?(?:封闭|关闭|停用|施工|维修|检修|做|进行|打扫|清洁|保洁)")


def _rest_kept(text: str) -> Optional[str]:
    """The sentence of ``text`` that keeps the other places closed, if any."""
    return next((s for s in _sentences(text) if _OTHERS & set(_norm(s).split()) and
                 (_STAYS.search(_norm(s)) or _STAYS.search(compact(_norm(s))))), None)


# demonstratives and counts between a wing code and its kind ('E1c 那几间教学实验室')
_POINTING = {"那", "这", "那几间", "这几间", "那些", "这些", "几间", "那几个", "这几个", "两间", "的那",
             "那两间", "这两间", "those", "these", "the"}


def _restricted_roles(place: str, hard: Set[str], soft: Set[str], category: str
                      ) -> List[PlaceRole]:
    """The restricted roles of places an end keeps or a correction moves (no phrase of
    their own: ``place`` names them)."""
    return [PlaceRole(place, tuple(sorted(areas)), "restricted", strength, category)
            for areas, strength in ((hard, ns.HARD), (soft, ns.SOFT)) if areas]


_TIME_WORDS = frozenset({"von", "bis", "ab", "am", "um", "uhr", "from", "to", "until", "till",
                         "on", "at", "today", "tomorrow", "heute", "morgen",
                         *ns.WEEKDAYS})


def _follow_up(sentence: str) -> bool:
    """An order with no place of its own right after a sentence naming places ('Please
    do not enter.', 'Bitte nicht betreten.', '请勿进入。'): it is about those places."""
    whole = _norm(sentence)
    first = _norm(_clauses(sentence)[0]) if sentence.strip() else ""
    for low, words in ((whole, whole.split()),            # the sentence, or its first clause
                       (first, [w for w in first.split()     # with its times not counted
                                if not re.fullmatch(r"[\d:.~–-]+", w)]),
                       (whole, [w for w in whole.split()     # or the sentence without its
                                if not re.fullmatch(r"[\d:.~–-]+", w) and   # times ('Von
                                w not in _TIME_WORDS] if not CJK_RE.search(whole)  # Dienstag
                        else whole.split())):                # 20 Uhr bis …'; not '13 号')
        if len(words) <= 12 and (ns.find(ns.PROHIBITION.cues, low) or
                                 ns.find(ns.CLOSURE.cues, low) or
                                 len(words) <= 8 and ns.find(ns.AVOIDANCE.cues, low)):
            return True
    return any(len(_norm(c).split()) <= 6 and ns.find(ns.PROHIBITION.cues, _norm(c))
               for c in _clauses(sentence)[1:])     # '工人要搬梯子进出，这段时间请勿进入，…'


# a demonstrative of a time, not of a place ('in dieser Zeit', 'during these hours')
_OF_TIME = re.compile(r"\b(?:diese[rnms]?|these|those|this|beide[nr]?|both)\s+(?:zeit|zeiten|time|"
                      r"times|period|periods|hours|stunden|tage[n]?|days|week|weeks|woche[n]?|"
                      r"zeitraum)\b")


# a word defined as the rooms named after it ('考场为1B-101、1B-103', 'exam rooms are
# 1A-101 and 1A-102', 'Prüfungsräume: 1A-101, 1A-102'): a later sentence opening with it
# means them
_DEFINES = re.compile(r"(?P<zh>[\u4e00-\u9fff]{2,4}?)(?:\s*(?:rooms?|venues?))?\s*"
                      r"(?:为|是|设在|安排在|[:：])\s*[A-Za-z]?\d?[A-Za-z]?-?\d|"
                      r"\b(?P<en>[A-Za-z]+ (?:rooms?|venues?|halls?))\s*(?:are|is|will be|:)\s*"
                      r"(?:in\s+)?(?:rooms?\s+)?[0-9A-Za-z]{1,3}-\d|"
                      r"\b(?P<de>\w+(?:räume|raeume|raum|säle|saele|saal))\s*(?:sind|ist|:)\s*"
                      r"(?:\w+\s+)?[0-9A-Za-z]{1,3}-\d", re.IGNORECASE)


def _defined_word(sentence: str) -> Optional[str]:
    """The word a sentence defines as the rooms it names, if any."""
    m = _DEFINES.search(sentence)
    return (m.group("zh") or m.group("en") or m.group("de")).lower() if m else None


def _opens_with(sentence: str, word: str) -> bool:
    """Whether a sentence speaks first of ``word`` (within its first few words)."""
    return word in sentence.lower()[:len(word) + 8]


def _kind_named_before(words: Set[str], last: List[Mention],
                       before: List[Tuple[str, List[Mention]]]) -> Optional[List[Mention]]:
    """A kind word of a sentence naming no place ('das Labor') that the places of the
    sentence before are not of: the rooms of the latest earlier sentence naming them with
    that kind (a word ending in it: 'Robotik-Trainingslabor 1A-106'), if any."""
    if words & _ROOM_WORDS and not any(p.kind in ("name", "room_number") for p in last):
        for _, places in reversed(before):    # 'the two exam rooms' after a corridor: the
            rooms = [p for p in places if p.kind in ("name", "room_number")]   # rooms
            if rooms:                                                  # named before it
                return rooms
        return None
    group = next((g for g in _USAGE_SETS if words & g), None)
    if group is None or any(p.phrase in group for p in last):
        return None
    tails = [w for w in group if len(w) >= 4 and " " not in w]
    for sentence, places in reversed(before):
        rooms = [p for p in places if p.kind in ("name", "room_number")]
        if rooms and any(t.endswith(w) for t in _norm(sentence).split() for w in tails):
            return rooms
    return None


_USAGE_SETS = tuple(frozenset(g) for g in USAGE_WORDS)
# words for rooms as such ('the two exam rooms', 'diese Räume', '这两间房间')
_ROOM_WORDS = frozenset({"rooms", "raeume", "zimmer", "房间", "这两间", "两间"})


def _anaphora(read: List[Tuple[str, List[Mention]]], text: str,
              located: FrozenSet[str] = frozenset(),
              qualify: Optional[Callable[[str, List[Mention]], List[Mention]]] = None
              ) -> List[Tuple[str, List[Mention]]]:
    """A sentence naming no place that refers back ('Both rooms are closed that day.')
    stands for the places of the sentence before it in the same paragraph or item; one
    that names its own sector (``located``: 'die Teeküche im A-Sektor', none
    there) does not refer back."""
    out: List[Tuple[str, List[Mention]]] = []
    last: List[Mention] = []
    defined: Dict[str, List[Mention]] = {}   # words defined as rooms ('考场为 1B-101')
    opened = False                        # the sentence before ends with a colon: a header
    for sentence, places in read:         # ('1C-101 报告厅布置考场：' then its times)
        low = _norm(sentence)
        words = set(low.split())
        pointing = bool(_DEMONSTRATIVE & set(_OF_TIME.sub(" ", low).split()))   # not 'in dieser
        #                                                                           Zeit'
        if places and last and pointing and qualify is not None and \
                all(p.kind == "floor" for p in places):
            places = qualify(sentence, list(last))   # 'on the 2nd floor of those two wings'
        word = next((w for w in defined if _opens_with(sentence, w)), None)
        if places:
            last = places
            named = [p for p in places if p.kind in ("name", "room_number")]
            term = _defined_word(sentence)
            if term and named:                        # (the rooms, not a corridor beside)
                defined[term] = named
        elif word is not None and not ITEM.match(sentence):
            places = list(defined[word])  # '考场自13:00起封闭', '考试期间考场禁止…': those rooms
        elif (back := _kind_named_before(words, last, out)) is not None:
            places = back                 # 'Das Labor selbst ist gesperrt' after
            #                               'das Robotik-Trainingslabor 1A-106 …; der Flur …'
        elif last and not ITEM.match(sentence) and \
                (_ANAPHORA & words or _follow_up(sentence) or
                 opened and ns.restricting_cue(low)) and \
                not _OTHERS & set(_OTHER_USE.sub(" ", low).split()) and \
                sentence not in located and \
                not re.search(r"\n\s*\n|\n\s*\d+\s*[.)、]", sentence):
            precise = [p for p in last if p.kind in ("name", "room_number", "occupant") or
                       p.kind in ("usage", "alias") and len(p.areas) <= 2]
            rooms = [p for p in precise if p.kind in ("name", "room_number")]
            precise = [p for p in precise if p.kind != "occupant" or not rooms or any(
                p.areas & q.areas for q in rooms) or set(p.phrase.split()) & PLACE_NOUNS]
            roomed = frozenset().union(*(q.areas for q in rooms))
            precise = [replace(p, areas=p.areas & roomed) if p.kind == "occupant" and
                       p.areas & roomed else p for p in precise]   # his rooms named there
            #             'Aisha Bello will defend … in 2B-203. The room is closed': a person
            places = precise or list(last)
            if pointing and qualify is not None:
                places = qualify(sentence, places)   # 'on the 2nd floor of those two wings
        out.append((sentence, places))
        opened = bool(re.search(r"[:：]\s*$", sentence))
        if re.search(r"\n\s*$", sentence):
            last = []
    return out


# the categories that close or ban by themselves (a later polite request does not soften
# them; it softens an event such as a drill's flow or a crowd), and the words of a polite
# request ('请尽量不要', 'if possible', 'nach Möglichkeit')
_BANS = frozenset({"closure", "prohibition"})
_HEDGED = re.compile(r"尽量|最好|非必要|如非必要|\bif (?:at all )?possible\b|\bwhere possible\b|"
                     r"\btry (?:not )?to\b|\bif you can\b|\bmoeglichst\b|"
                     r"\bnach moeglichkeit\b|\bwenn moeglich\b")


def _to_the_event_end(own: Tuple[datetime, datetime], event: Tuple[datetime, datetime]
                      ) -> bool:
    """Whether a restriction's own window is a start clock only ('考场自13:00起', 'ab 9:30
    Uhr': that clock to the end of the day) on the day of the notice's event, before its
    end: it then runs to the event's end."""
    start, end = own
    return end.time() == END_OF_DAY and start.time() != datetime.min.time() and \
        start.date() == event[0].date() == event[1].date() and start < event[1] and \
        event[1].time() != END_OF_DAY


def _taught_by_body(roles: List[PlaceRole], summary: List[PlaceRole],
                    refs: Dict[str, FrozenSet[str]]) -> List[PlaceRole]:
    """A kind word the subject restricts that the body then names in apposition to a
    precise place ('明早VIP会议室封闭' over '1B-109 VIP会议室有接待'): that place only."""
    heads = {id(r) for r in summary if r.kind in ("usage", "alias")}
    out = []
    for r in roles:
        meant = refs.get(APPOSED + r.place) if id(r) in heads else None
        if meant and not meant >= set(r.areas):
            r = replace(r, areas=tuple(sorted(meant)))
        out.append(r)
    return out


def _strengths(roles: List[PlaceRole]) -> Tuple[Set[str], Set[str]]:
    """The hard and the soft places of the restricted roles (a place hard once is hard)."""
    hard = {a for r in roles if r.role == "restricted" and r.strength == ns.HARD
            for a in r.areas}
    soft = {a for r in roles if r.role == "restricted" and r.strength == ns.SOFT
            for a in r.areas} - hard
    return hard, soft


def _narrowed_in_notice(read: List[Tuple[str, List[Mention]]]
                        ) -> List[Tuple[str, List[Mention]]]:
    """'the corridor' after 'the A sector corridor on the ground floor': a kind word
    stands for the narrowest set of its places the notice names with it (unless its
    sentence says every floor: 'the washrooms of D sector on both floors')."""
    narrowest: dict = {}
    named = [p for _, places in read for p in places if p.areas]
    for p in named:
        if p.kind in ("usage", "alias"):
            for q in named:                  # 'the corridor' after 'the D sector corridor'
                within = q.areas <= p.areas or q.phrase == p.phrase and \
                    frozenset() < q.areas & p.areas < p.areas   # '这几间微型教室' of a range
                if within and (q.phrase.rstrip("s") == p.phrase.rstrip("s") or
                               q.kind in ("usage", "alias") and
                               q.phrase != p.phrase and q.phrase.endswith(p.phrase)):
                    #                          (and a compound: 'den Flur' after 'Hauptflur')
                    best = narrowest.get(p.phrase)
                    if best is None or len(q.areas) < len(best):
                        narrowest[p.phrase] = q.areas
    out = []
    for sentence, places in read:
        fixed = []
        every_floor = bool(ALL_FLOORS.search(_norm(sentence)))
        for p in places:
            best = narrowest.get(p.phrase)
            if p.kind in ("usage", "alias") and best is not None and \
                    frozenset() < best & p.areas < p.areas and not every_floor:
                p = Mention(p.phrase, p.kind, best, p.vague, p.start, p.end, p.level)
            fixed.append(p)
        out.append((sentence, fixed))
    return out


_QUOTED = re.compile(r"[“\"「『](?P<q>[^”\"」』\n]{2,80})[”\"」』]")


def _unquoted(sentence: str) -> str:
    """The sentence without quoted statements: a notice quoting a rumour or a sign
    ('关于"一楼大厅明天封闭"的消息') reports those words; it does not say them. A quoted
    name ('经“通道 M1528”疏散') stays: it holds no cue of its own."""
    return _QUOTED.sub(lambda m: " " if ns.restricting_cue(_norm(m.group("q"))) or
                       ns.end_cue(_norm(m.group("q"))) else f" {m.group('q')} ", sentence)


def _weather_restricts(sentence: str) -> bool:
    """Weather restricts the outdoor areas only when a clause naming it also says so
    (a warning, a closure, a request to avoid); a weather word in an unrelated clause
    ('despite the rain, ...') restricts nothing."""
    for clause in clauses(sentence):
        low = _norm(clause)
        if ns.find(ns.WEATHER.cues, low) and (
                ns.find(ns.WARNING, low) or any(ns.find(c.cues, low) for c in ns.RESTRICTING)):
            return True
    return False


def _named_in(low: str, places: Sequence[Mention]) -> List[Mention]:
    """The places whose phrase a normalised clause holds as whole words."""
    padded = f" {low} "
    return [p for p in places if p.phrase and f" {p.phrase} " in padded]


# a clause saying only these places are (still) used ('只使用E2-F1-13、E2-F1-14两间教室',
# 'only 1A-101 and 1A-102 will be used', 'nur noch 1A-101 wird genutzt'): kept, not ended
_ONLY_USED = re.compile(r"(?:只|仅)(?:使用|用|保留|安排)|\bonly\b[^,;.]{0,40}\b(?:used|needed|kept)\b|"
                        r"\bnur (?:noch )?[^,;.]{0,40}\b(?:genutzt|benutzt|gebraucht)\b")


def _without_only_used(sentence: str, places: List[Mention]) -> List[Mention]:
    """An end sentence's places without those of a clause saying only they are used."""
    kept = [p for c in _clauses(sentence) if _ONLY_USED.search(compact(_norm(c)))
            and not ns.end_cue(_norm(c)) for p in _named_in(_norm(c), places)]
    return [p for p in places if p not in kept] if kept and len(kept) < len(places) else places


def _beside_a_service(said: str, clause: str, places: Sequence[Mention] = ()) -> bool:
    """Whether the comma-separated part of ``said`` holding ``clause`` names a service
    ('hot water in the kitchen and the washrooms … suspended': the clause is the service's;
    not the place's own name: 'the server room is closed')."""
    part = next((seg for seg in re.split(r"[，,；;]", said)
                 if seg.strip() and clause.strip() and clause.strip() in seg), None)
    return part is not None and ns.read(_norm(part), _blank(part, places)).service is not None


# a clause giving the cause ('因供水管网检修，…', 'Wegen …', 'Due to …'): why, not where
_CAUSE = re.compile(r"^\s*(?:因为?|由于|鉴于|wegen\b|aufgrund\b|due to\b|because of\b|"
                    r"owing to\b)", re.IGNORECASE)


def _shared_out(parts: List[Tuple[str, List[Mention]]]) -> List[Tuple[str, List[Mention]]]:
    """Clauses with their places, a place named twice in the sentence ('淋浴间热水器故障，…，
    在此之前淋浴间暂停使用') given to its clauses one mention each, in order."""
    used: Set[int] = set()
    out = []
    for clause, ps in parts:
        low, mine = f" {_norm(clause)} ", []    # type: Tuple[str, List[Mention]]
        for p in ps:
            if id(p) in used:
                continue
            if len([q for q in mine if q.phrase == p.phrase]) < low.count(f" {p.phrase} "):
                mine.append(p)
                used.add(id(p))
        out.append((clause, mine))
    return out


# a kind word right before another ('大厅的三部电梯', 'the lobby elevators'): it says where
# those are; between them only '的' or a count with its measure word
_BETWEEN_KINDS = r"\s*(?:的)?\s*(?:(?:[一二两三四五六七八九十]|\d+)\s*(?:部|个|台|间|座)\s*)?"


def _raw(phrase: str) -> str:
    """A normalised phrase as a pattern on the written text (its words apart or joined)."""
    return r"[\s\-]*".join(re.escape(w) for w in phrase.split())


# words after 'outside' that make it a preposition ('right outside his door'), not the
# outdoor area
_DOORS = {"his", "her", "their", "its", "my", "our", "your", "door", "doors", "room",
          "office", "lab", "entrance", "seiner", "ihrer", "der", "dem", "门口"}


def _before_a_door(low: str, m: Mention) -> bool:
    """Whether the place name ``m`` is 'outside' before a door or a room's owner."""
    words = low.split()
    rest = [w for w in words[m.end:m.end + 3] if w != "the"]
    return m.phrase in PREPOSITION_NAMES and bool(rest) and rest[0] in _DOORS


# a floor said to be meant whole ('二楼全层', '整层封闭', 'the whole 2nd floor is closed')
_WHOLE_FLOOR = re.compile(r"全层|整层|整个楼层|全楼层|\b(?:whole|entire) (?:\w+ )?(?:floor|level)\b"
                          r"(?=\s*(?:[-–—(,.:;]|is\b|are\b|will\b|$))|\bganze[nrs]? (?:etage|"
                          r"stockwerk|geschoss)\b|"    # 'no Wi-Fi anywhere on the second floor'
                          r"\b(?:anywhere|everywhere) (?:on|in|across) (?:the )?(?:\w+ )?"
                          r"(?:floor|level)\b|\bueberall (?:im|auf|in) (?:dem |der )?(?:\w+ )?"
                          r"(?:floor \d+|stock|etage|geschoss)\b")
# after a corridor: it is the one in front of the room named before
_BEFORE_IT = re.compile(r"^(?:\w+ ){0,2}?(?:in front of (?:it|them)|outside (?:it|them)|davor|"
                        r"vor (?:ihm|ihr|ihnen|dem raum))\b")
_FROM_NOW = re.compile(r"\bfrom now\b|\b(?:immediately|with immediate effect)\b|\bab sofort\b|"
                       r"即日起|从现在起|现在起", re.IGNORECASE)
# the keys that mark, among a notice's references, that it named another building, and
# the places it keeps open but asks to avoid
_ELSEWHERE = "@elsewhere"
_SOFT_ONLY = "@soft-only"        # places said to be open but better avoided: never hard


def _blank(text: str, places: Sequence[Mention]) -> str:
    """Normalised ``text`` with its place phrases blanked (for service/facility words)."""
    out = _norm(text)
    for p in sorted(places, key=lambda p: -len(p.phrase)):
        if p.phrase:
            out = re.sub(rf"\b{re.escape(p.phrase)}\b", "_", out)
    return out


# modifiers that quantify rather than qualify a kind ('所有卫生间', '各实验室')
_QUANTIFIERS = {"所有", "全部", "各", "整个", "全体", "其他", "其它", "主要", "部分", "每个",
                "男女"}


# words a floor mention holds once normalised ('floor 2', '2f', 'upstairs', '楼上')
_FLOOR_HINT = re.compile(r"floor|level|storey|stairs|\df\b|楼上|楼下")


def _bare(low: str, places: Sequence[Mention]) -> bool:
    """A clause that is only a place of a list ('2A-202'), not a statement about it."""
    words = len(low.split()) - sum(p.end - p.start for p in places)
    return words <= 1


def _of_vague(low: str, m: Mention, found: Sequence[Mention]) -> bool:
    """A sector or floor that only says where a vague mention is ('two offices in B
    sector are closed': which two, the notice does not say)."""
    words = low.split()
    return m.kind in ("sector", "floor") and any(
        v.vague and 0 < m.start - v.end <= 2 and
        set(words[v.end:m.start]) <= {"in", "of", "on", "im", "the", "der", "dem"}
        for v in found)


def _sub_kind(low: str, m: Mention) -> bool:
    """A Chinese kind word after an adjective or a distinguishing word ('湿实验室', '大型
    会议室'): a narrower kind, which the map's places of that kind need not be."""
    words = low.split()
    if m.kind not in ("usage", "alias") or m.start == 0 or not CJK_RE.match(m.phrase):
        return False
    before = words[m.start - 1]
    tag = word_tag(before)          # '主走廊' (one-character 'b'): the kind itself
    return bool(CJK_RE.match(before)) and before not in _QUANTIFIERS and \
        (tag == "a" or tag == "b" and len(before) >= 2)


_ORGANISATION = re.compile(f"^\\s*{ns.ORGANISATION_ZH}(?:通知|发布|提醒|\\s*[:：]|\\s*$)")


def _organisation(clause: str, m: Mention) -> bool:
    """A kind word that starts the name of an office ('实验室与设备处通知'): a sender,
    not a place."""
    if m.kind not in ("usage", "alias") or not CJK_RE.match(m.phrase):
        return False
    text = compact(_norm(clause))
    at = text.find(m.phrase.replace(" ", ""))
    return at >= 0 and bool(_ORGANISATION.match(text[at + len(m.phrase.replace(" ", "")):]))


# the people of a place, or going to it ('E2 微型教室的学生', '去 D区的同学'): the place
# says where they are from or go, not a place restricted
_PEOPLE_ZH = re.compile(r"^的(?:老师|同学|学生|师生|员工|人员|工作人员|同事|用户|住户|访客)")


def _people_of(clause: str, m: Mention) -> bool:
    """A place named only for the people who belong to it or go to it."""
    text = _norm(clause)
    at = re.search(r"\s*".join(map(re.escape, m.phrase.split())), text)
    if at is not None and m.kind == "occupant" and \
            re.search(r"(?:\b(?:for|fuer)|[为给替帮])\s*$", text[:at.start()]):
        return True                   # '为 Fujing Xie 老师搬运': the person served, not a place
    if at is not None and m.kind in ("occupant", "name") and re.match(
            r"\s*(?:s\s+)?(?:robots?|team|members|group|students|staff|people|colleagues|"
            r"equipment|mitglieder|gruppe|roboter)\b", text[at.end():]):
        return True                   # 'while the Mars Lab robots are moved in': its people
    return at is not None and bool(_PEOPLE_ZH.match(re.sub(r"\s+", "", text[at.end():])))


# what a room is made into ('zu einem Besprechungsraum umgebaut', 'converted into a
# meeting room', '改造成研讨室', '为建设研讨室'): what it becomes, not another place
_INTO_BEFORE = re.compile(r"(?:\b(?:converted|turned|made|transformed|rebuilt|changed) into|"
                          r"(?:改造|改建|改装|改)(?:成|为)|为建设|为新建)"
                          r"(?:\s+(?:a|an|the|new|neue[nmrs]?))*\s*$")
_ZU_BEFORE = re.compile(r"\bzu(?:m|r|\s+(?:einem|einer))(?:\s+neue[nmrs]?)?\s*$")
_ZU_AFTER = re.compile(r"^\s*(?:\w+\s+){0,2}(?:umgebaut|umgewandelt|umfunktioniert|ausgebaut)")


def _made_into(clause: str, m: Mention) -> bool:
    """A kind word naming what a room is made into, not a place of its own."""
    if m.kind not in ("usage", "alias"):
        return False
    text = _norm(clause)
    at = re.search(r"\s*".join(map(re.escape, m.phrase.split())), text)
    return at is not None and (bool(_INTO_BEFORE.search(compact(text[:at.start()]))) or bool(
        _ZU_BEFORE.search(text[:at.start()]) and _ZU_AFTER.match(text[at.end():])))


# a reply or forward restates the subject of an earlier notice ('Re: kitchen closed')
_REPLY = re.compile(r"^\s*(?:re|aw|fw|fwd|wg|update|nachtrag)\b\s*[:：]?|^\s*(?:回复|转发|更新)",
                    re.IGNORECASE)


# where a reply or forward quotes the older message: a '>' line, a forwarded or original
# message's banner, a quoting line ('On Mon, … wrote:', 'Am … schrieb …:', '在…写道：'), or
# the older mail's header ('From:', 'Von:', '发件人：')
_QUOTE = re.compile(r"^\s*>|^\s*-{2,}\s*(?:forwarded|original|weitergeleitete|urspr\w*)\b|"
                    r"^\s*-*\s*(?:原始邮件|转发的?(?:消息|邮件))|^\s*(?:on|am)\b.{0,100}"
                    r"\b(?:wrote|schrieb)\b.{0,40}$|^.{0,100}写道\s*[:：]\s*$|"
                    r"^\s*(?:from|von|发件人)\s*[:：]", re.IGNORECASE | re.MULTILINE)


_BUT = re.compile(r"^[\s,，;；—–-]*(?:but|aber|jedoch|however|但是?|不过|只是)", re.IGNORECASE)


def _after(sentence: str, clause: str) -> str:
    """The rest of ``sentence`` after its ``clause`` ('' if the clause is not in it)."""
    at = sentence.find(clause)
    return sentence[at + len(clause):] if at >= 0 else ""


def _open_but_avoid(sentence: str, clause: str) -> bool:
    """An open place that the rest of its sentence, after a 'but', asks to avoid ('走廊不封闭，
    但请尽量绕行', 'it stays open, but it will be packed - please avoid it'): soft, not
    unaffected."""
    rest = _after(sentence, clause)
    if not _BUT.match(rest):
        return False
    reading = ns.read(_norm(_BUT.sub("", rest)))
    asked = {"crowd", "avoidance", "cleaning"} & set(reading.cues)   # (a wet floor there)
    return reading.effect_of(False)[0] == ns.SOFT and bool(asked)


# a building named by a letter code ('Building SA', 'im Gebäude A'; not 'Building B sector')
_LETTER_BUILDING = re.compile(r"\b(?:[Bb]uilding|[Gg]eb(?:ä|ae)ude) ([A-Z]{1,3}\d*)\b"
                              r"(?!\s*(?:[Ss]ector|[Ss]ektor|[Ww]ing|[Bb]ereich|区))")
# a forward pointing at the message it carries ('FYI, see below', 'siehe unten', '见下')
_SEE_BELOW = re.compile(r"\bsee (?:below|the (?:mail|message) below)\b|\bsiehe unten\b|"
                        r"\b(?:notice|mail|e-?mail|message) below\b|"
                        r"\bthe following (?:notice|mail|e-?mail|message)\b|\bunten ?stehende\w*\b|"
                        r"见下|如下所示|详见下方|下面(?:的|这条|这个)?(?:通知|邮件|消息)|"
                        r"以下(?:通知|邮件)|下方(?:的)?(?:通知|邮件)", re.IGNORECASE)


def newest_part(text: str) -> str:
    """A reply's or forward's own text, above the older message it quotes (the whole
    text when it quotes none)."""
    m = _QUOTE.search(text)
    if m and not text[:m.start()].strip() and text[m.start():].lstrip().startswith(">"):
        return "\n".join(line for line in text.splitlines()    # '> the question' above the
                         if not line.lstrip().startswith(">"))    # answer: the answer
    return text[:m.start()] if m else text


def _lighter(last: List[PlaceRole], roles: List[PlaceRole]) -> Set[str]:
    """The areas only ``last``'s soft roles restrict (when ``last`` is soft only)."""
    if any(r.strength == ns.HARD for r in last):
        return set()
    others = {a for r in roles if r not in last and r.role == "restricted" for a in r.areas}
    return {a for r in last for a in r.areas} - others


def _kept_open(roles: List[PlaceRole], role: str) -> Set[str]:
    """Particular areas the notice names in ``role`` (unaffected: they stay open, so a
    broader closure leaves them out; alternative: to be used instead, so a broader
    restriction leaves them out), at any time (no window of their own)."""
    return {a for r in roles if r.role == role and r.start is None
            and _precise(r.kind, r.areas) for a in r.areas}


def _open_parts(roles: List[PlaceRole]) -> Set[str]:
    """The areas of a floor or sector the notice says is not affected ('Floor 1 is not
    affected', 'A区一楼不受影响'), at any time: broader restrictions leave them out."""
    return {a for r in roles if r.role == "unaffected" and r.start is None and
            r.kind in ("floor", "sector") for a in r.areas}


def _kept_out_parts(r: PlaceRole, parts: Set[str]) -> PlaceRole:
    """A broad restricted mention (a kind, a sector, a floor) without the parts said
    to stay open, unless nothing of it would be left."""
    if r.role != "restricted" or r.kind in ("name", "room_number", "occupant") or \
            not set(r.areas) - parts:
        return r
    return replace(r, areas=tuple(a for a in r.areas if a not in parts))


def _kept_out(r: PlaceRole, open_: Set[str], instead: Set[str]) -> PlaceRole:
    """A restricted mention without the places the notice keeps open: one naming more
    than them ('the 2nd floor', 'E2-F1-13 至 E2-F1-17', the Mars Lab on both floors)
    loses them all; a broad one naming only them loses the alternatives and, if hard,
    the unaffected ('the hall is not closed, but crowded': soft); a precise one naming
    only them keeps them (the notice says both)."""
    if r.role != "restricted":
        return r
    kept = open_ | instead
    if set(r.areas) - kept:
        return replace(r, areas=tuple(a for a in r.areas if a not in kept))
    if not _precise(r.kind, r.areas):
        return replace(r, areas=tuple(a for a in r.areas if a not in instead and
                                      not (a in open_ and r.strength == ns.HARD)))
    return r


def _soft_in(r: PlaceRole, capped: AbstractSet[str]) -> List[PlaceRole]:
    """A hard restriction with the places a notice keeps open but asks to avoid made soft."""
    if r.role != "restricted" or r.strength != ns.HARD or not capped & set(r.areas):
        return [r]
    rest = tuple(a for a in r.areas if a not in capped)
    return ([replace(r, areas=rest)] if rest else []) + \
        [replace(r, areas=tuple(a for a in r.areas if a in capped), strength=ns.SOFT)]


def _precise(kind: str, areas: Sequence[str]) -> bool:
    """A mention naming particular places: a name, a room number, an occupant, or a
    kind narrowed to at most two areas."""
    return kind in ("name", "room_number", "occupant") or \
        kind in ("usage", "alias") and len(areas) <= 2


# closing a room's fittings in Chinese ('离开前关闭实验室空调、门窗'): the room only locates them
_FITTING_ZH = re.compile("(?:关闭|关掉|关上|关好)[^，。；]{0,12}?(?:空调|灯|门窗|窗户|窗|电源|电脑|水龙头)"
                         "(?!机房)")


def _about_parts(low: str) -> bool:
    """A clause asking for a part or fitting of the building to be closed ('windows in
    the labs must be closed'): its places only say where those are."""
    words = [w for w in low.split() if w not in BETWEEN and w != "please"]
    return bool(words) and words[0] in PART_NOUNS and \
        ns.restricting_cue(low) in ("closed", "shut", "close", "schliessen", "geschlossen",
                                    "schliesst", "关闭") or \
        bool(_FITTING_ZH.search(compact(low)))           # '离开前关闭实验室空调、门窗'


def _without_parts(sentence: str) -> str:
    """The sentence without its clauses asking for parts of the building to be closed
    ('… meiden und Fenster schließen'): their cue is about the windows."""
    parts = _clauses(sentence)
    kept = [c for c in parts if not _about_parts(_norm(c))]
    return " , ".join(kept) if len(kept) < len(parts) else sentence


def _clock_within_day(day: Tuple[datetime, datetime], clock: Tuple[datetime, datetime]
                      ) -> Optional[Tuple[datetime, datetime]]:
    """``clock`` when ``day`` is whole days (dates read without a time: '周六', '下周一至周三')
    in which it starts."""
    def dates_only(w: Tuple[datetime, datetime]) -> bool:   # ends at a day's end
        return w[1].time() == END_OF_DAY

    whole = dates_only(day) and not dates_only(clock) and clock[1] <= day[1] + timedelta(days=1)
    return clock if whole and datetime.combine(day[0].date(), datetime.min.time()) <= \
        clock[0] <= day[1] and \
        clock != day else None          # '周六 … 晚20:00到周日凌晨2:00' starts that day


def _overlapping(window: Tuple[datetime, datetime],
                 windows: Dict[Tuple[datetime, datetime], Tuple[Set[str], Set[str]]]
                 ) -> Tuple[datetime, datetime]:
    """The key of ``windows`` that overlaps ``window`` (merged into it: two readings of
    one restriction's time), else ``window`` itself."""
    for key in list(windows):
        if key[0] <= window[1] and window[0] <= key[1]:
            merged = (min(key[0], window[0]), max(key[1], window[1]))
            inner = _clock_within_day(key, window) or _clock_within_day(window, key)
            if inner:                    # 'today ...; 6:00-20:00 ...': the clock time holds
                merged = inner
            if merged != key:
                windows[merged] = windows.pop(key)
            return merged
    return window


class EventJudge:
    """Rules over one map's place lexicon; deterministic and explainable."""

    def __init__(self, lexicon: PlaceLexicon, profile: RobotProfile = RobotProfile()
                 ) -> None:
        self.lexicon = lexicon
        self.profile = profile
        m = lexicon.map
        self.all_leaves = frozenset(m.leaf_ids)
        self.outdoor = frozenset(a for a in m.leaf_ids
                                 if m.areas[a].area_type is AreaType.OUTSIDE)
        self.stairs = frozenset(a for a in m.leaf_ids
                                if m.areas[a].vertical is VerticalKind.STAIRS)
        self.levels = frozenset(str(lv) for a in m.leaf_ids for lv in m.levels_of(a))
        self.vertical = frozenset(a for a in m.leaf_ids
                                  if m.areas[a].vertical is not VerticalKind.NONE)
        kind = find_mentions(lexicon, "corridor")
        self.corridors = frozenset(a for a in m.leaf_ids if m.areas[a].area_type is
                                   AreaType.CORRIDOR) | (kind[0].areas if kind else frozenset())
        lobby = find_mentions(lexicon, "lobby")
        self.passages = self.corridors | (lobby[0].areas if lobby else frozenset())
        balcony = find_mentions(lexicon, "balcony")       # places open to the weather
        self.exposed = balcony[0].areas if balcony else frozenset()
        # building codes the map's names start with ('E1d-F1-13', 'SBa-F1-01': e1, sb)
        self.codes = frozenset(c.lower() for a in m.areas.values()
                               for c in re.findall(r"^([A-Za-z]+\d*)", a.name or ""))
        self.numbers = frozenset(re.sub(r"^[a-z]+", "", c) for c in self.codes) - {""}

    def judge(self, msg: Message, now: datetime, events: Sequence[Event] = ()
              ) -> Judgement:
        """The rules' reading of one message against the tracked ``events``."""
        if msg.is_time_update:
            return self._time_update(msg)
        msg = replace(msg, subject=storeys_from_ground(self.lexicon, msg.subject),
                      text=storeys_from_ground(self.lexicon, self._newest(msg.text)))
        whole = msg.subject + "\n" + msg.text
        offered = self._alternatives(whole)
        specific = [p for p in find_mentions(self.lexicon, whole)
                    if p.kind in ("name", "room_number", "occupant") and
                    not (p.areas and p.areas <= offered)]
        hard: Set[str] = set()
        soft: Set[str] = set()
        lifted: Set[str] = set()
        named: List[str] = []
        cues: List[str] = []
        seen: List[str] = []                  # why named places were not restricted
        restricting: List[str] = []            # sentences that restricted a place
        roles: List[PlaceRole] = []            # every place named, with its role
        refs: Dict[str, FrozenSet[str]] = {}
        read = [(s, self._places(s, specific, roles, msg.send_time or now, refs))
                for s in _sentences(("" if _REPLY.match(msg.subject) else msg.subject) +
                                    "\n\n" + msg.text)]
        denial = ns.find(ns.DENIAL, _norm(whole), asserted=False)
        alarm_test = ns.find(ns.ALARM_TEST, _norm(whole), asserted=False)
        located = _floors_in_context(read, bool(msg.subject))
        dated: Optional[str] = None           # a newsletter item's last sentence with a date
        item = False
        located_own = frozenset(s for s, _ in located if any(   # "die Teeküche im A-Sektor"
            m.kind == "sector" for m in find_mentions(self.lexicon, s)))
        headline = set(_sentences(msg.subject)) if not _REPLY.match(msg.subject) else set()
        summary: List[PlaceRole] = []         # the roles the subject restricted
        last: List[PlaceRole] = []            # the roles the sentence before restricted
        before: List[Mention] = []            # and its places
        ended_before = False                  # whether that sentence ended its places
        held = frozenset(a for ev in events for a in (*ev.areas, *ev.soft_areas))
        for sentence, places in _anaphora(self._on_the_notice_floor(_narrowed_in_notice(located),
                                                                    whole),
                                          msg.text, located_own,
                                          self._on_its_floor):
            if last and all(p in before for p in places) and \
                    ns.find(ns.UNRESTRICTED, _norm(sentence)) and \
                    not find_mentions(self.lexicon, sentence):     # none of its own
                soft -= _lighter(last, roles)  # '… checked by the contractor. There are no
                roles = [r for r in roles if r not in last]    # access restrictions.'
            if ended_before and places and all(p in before for p in places) and \
                    all(q.vague for q in find_mentions(self.lexicon, sentence)):
                continue     # back to places just ended ('Labs 1A-204 and 1A-206 reopened.
            last, before, ended_before = [], places, False  # … both labs: a broken bottle')
            if ITEM.search(sentence):
                dated, item = None, True      # a new newsletter item
            if item and has_time(sentence):
                dated = sentence
            if denial and ns.find(ns.REPORTED, _norm(sentence), asserted=False):
                seen.append(f"a denied report ({denial})")
                continue
            said = _without_parts(_unquoted(sentence))    # 'Fenster schließen': no place
            reading = ns.read(_norm(said), _blank(said, places))
            if alarm_test and ns.ALARM_WORDS.match(reading.cues.get("safety", "")):
                reading = replace(reading, cues={k: v for k, v in reading.cues.items()
                                                 if k != "safety"})   # 'the sirens sound
            if places and reading.service:
                seen.append(f"{reading.service} is a service")
            if reading.end:
                places = _without_only_used(sentence, places)   # '只使用 13、14，16、17 取消'
                ended = self._ended(places, sentence, held) if not reading.service or \
                    ns.find(ns.NETWORK, reading.service) else set()   # '投影仪已修好': the
                #                                        projector's end, not the room's
                if ended:
                    lifted |= ended
                    named += [p.phrase for p in places]
                    cues.append(f"end: {reading.end}")
                    ended_before = True        # the places it ended, not a new restriction
                continue
            ended, places = self._clause_ends(said, places)   # '…, P3 is back'
            if ended:
                lifted |= ended
                cues.append("end: a clause")
            for target, areas, why in self._clause_restrictions(said, sentence, places,
                                                                reading):
                (hard if target == ns.HARD else soft).update(areas)
                restricting.append(sentence)
                added = self._restricted(msg, now, sentence, places, areas, target, why,
                                         dated)
                roles += added
                last += added
                if sentence in headline:
                    summary += added
                named += [p.phrase for p in places] if areas is not self.outdoor else \
                    ["the outdoor areas"]
                cues.append(why)
        if summary:                          # 'D区一楼配电检修，走廊夜间封闭' over a body that
            if _ELSEWHERE in refs:         # 'SPST lecture hall closed' over a body about the
                kinds = {id(r) for r in summary if r.kind in ("usage", "alias")}   # SPST
                roles = [r for r in roles if id(r) not in kinds]      # building's: elsewhere
                hard, soft = _strengths(roles)
            taught = _taught_by_body(roles, summary, refs)    # ('VIP会议室封闭' over '1B-109
            if taught != roles:                               # VIP会议室 … 封闭': that one)
                roles = taught
                hard, soft = _strengths(roles)
            roles, hard, soft = self._summarised(roles, summary, hard, soft)   # closes one
        ours = ns.own_building_unaffected(_norm(whole), self.profile.site_names)
        if ours and hard | soft:              # 'Our own building is not affected': the
            seen.append(f"this building is not affected ({ours})")   # places are elsewhere
            roles = [r for r in roles if r.role != "restricted"]
            hard, soft = set(), set()
        unhindered = ns.find(ns.PASSAGE_UNAFFECTED, _norm(whole), asserted=False)
        if unhindered and hard | soft and all(r.category in _WORKS_ONLY for r in roles
                                              if r.role == "restricted"):
            seen.append(f"the works hinder no one ({unhindered})")    # '不影响通行'
            roles = [r for r in roles if r.role != "restricted"]
            hard, soft = set(), set()
        if not self.profile.stairs and hard | soft and hard | soft <= self.stairs:
            # kept: the notice restricts the map, though no route of this robot changes
            cues.append("stairs only (this robot takes no stairs, so no route of it changes)")
        open_, instead = _kept_open(roles, "unaffected"), _kept_open(roles, "alternative")
        venues = self._superseded(roles, whole)
        parts = {a for a in _open_parts(roles)     # (not a lift serving several floors)
                 if len(self.lexicon.map.levels_of(a)) == 1}
        if open_ or instead or venues or parts:   # 'the 2nd floor is closed; room 201 is
            roles = [_kept_out(_kept_out_parts(r, parts), open_, instead)   # open'
                     for r in roles if r not in venues]
            roles = [r for r in roles if r.areas]
            hard, soft = _strengths(roles)
        capped = refs.get(_SOFT_ONLY, frozenset()) & hard   # '不封闭，但请尽量绕行'
        if capped:
            roles = [r for role in roles for r in _soft_in(role, capped)]
            hard, soft = hard - capped, soft | capped
        soft -= hard
        tracked = {a for ev in events for a in (*ev.areas, *ev.soft_areas)}
        correction = ns.find(ns.CORRECTION, _norm(whole), asserted=False)
        correction = correction or ns.rescheduled(_norm(whole))
        if open_ & tracked and correction:
            lifted |= open_ & tracked      # 'Correction: … 2C-207 is not affected'
            if not hard | soft:            # '… in room 1D-106, not in 1D-104': the new room
                hard, soft, was = self._new_places(specific, roles, events, lifted, tracked)
                if was is not None:        # in its own window, else in the corrected one's
                    restricting.append(_body(msg.subject + "\n" + msg.text))
                    named.append("the corrected places")
                    cues.append("a correction's new place")
                    timed = has_time(whole)
                    roles += [replace(r, start=None if timed else was.start,
                                      end=None if timed else was.end)
                              for r in _restricted_roles("the corrected places", hard, soft,
                                                         "correction")]
        lifted -= hard | soft
        kept = _rest_kept(msg.text) if lifted and not hard | soft else None
        if kept and (has_time(kept) or re.search(r"\d:\d\d|\d\s*(?:点|uhr)", kept.lower())):
            # 'The others stay closed until 17:00': the rest
            for ev in events:              # of each event partly lifted, in its new window
                if lifted & set(ev.areas + ev.soft_areas):
                    hard |= set(ev.areas) - lifted
                    soft |= set(ev.soft_areas) - lifted - set(ev.areas)
            lifted |= hard | soft
            restricting.append(kept)
            cues.append("the rest stays restricted")
            roles += _restricted_roles("the others", hard, soft, "closure")
        moved = self._rescheduled(msg, events, bool(correction and not (hard | soft) and
                                                    not (lifted - open_)),
                                  frozenset().union(*(p.areas for p in specific)) |
                                  (frozenset().union(*(r.areas for r in roles)) & tracked))
        said_open = {a for r in roles if r.role == "unaffected" for a in r.areas}
        if moved is not None and set(moved.areas) | set(moved.soft_areas) <= said_open and \
                not ns.rescheduled(_norm(whole)):   # 'Korrektur: … NICHT betroffen; der Flur
            lifted = set(moved.areas) | set(moved.soft_areas)   # ist am Dienstag normal
            moved = None                                        # nutzbar': denied
        if moved is not None:              # 'Correction: the closure is on Thursday'
            lifted = set(moved.areas) | set(moved.soft_areas)
            freed = {a for r in roles if r.role == "unaffected" for a in r.areas} & lifted
            freed = freed if freed < lifted else set()   # a part it now leaves open
            hard = set(moved.areas) - freed              # ('Der Flur im EG bleibt frei')
            soft = set(moved.soft_areas) - set(moved.areas) - freed
            body = _body(msg.subject + "\n" + msg.text)
            restricting.append(" ".join(t for t in _sentences(body) if has_time(t) and
                                        not ns.available(_norm(t))) or body)
            named.append(f"the places of {moved.name}")    # (not 'on Tuesday … open')
            cues.append(f"a new time for {moved.name}")
            roles += _restricted_roles(moved.name, hard, soft, "correction")
        old = moved
        if moved is None and correction and hard | soft and \
                not ns.find(ns.ADDED, _norm(whole), asserted=False):
            old = self._restated(hard | soft, events)   # '更正：2A-201 施工改到周四'
            if old is not None and _NOT_CLOSED.search(compact(_norm(msg.text))):
                lifted |= (hard | soft) & set(old.areas + old.soft_areas)   # '推迟，暂不
                cues.append(f"{old.name} does not happen")                  # 施工': off
                roles = [r for r in roles if r.role != "restricted"]
                hard, soft, old = set(), set(), None
            elif old is not None:
                lifted |= (hard | soft) & set(old.areas + old.soft_areas)
                cues.append(f"a new time for {old.name}")
        if old is not None:
            roles = self._at_old_times(roles, old, whole, msg, now)
        if lifted & tracked:         # an end lifts what was restricted, not its landmarks
            lifted &= tracked        # ('the corridor outside the 1D-103 suite is open')
        verdict = self._verdict(msg, now, (hard, soft, lifted), named, cues, seen,
                                restricting)
        return self._by_window(msg, now, verdict, roles)

    @staticmethod
    def _summarised(roles: List[PlaceRole], summary: List[PlaceRole], hard: Set[str],
                    soft: Set[str]) -> Tuple[List[PlaceRole], Set[str], Set[str]]:
        """A subject that names a sector, a floor or a range of rooms over a body
        restricting a part of it (its corridor; '1A-201 ~ 1A-205' over 'rooms 1A-201,
        1A-203, 1A-205') summarises the body: the rest of it stays open."""
        broad = {id(r) for r in summary if r.kind in ("sector", "floor") or   # or a range
                 " to " in f" {r.place} "}                                # (by identity:
        body = {a for r in roles if r.role == "restricted" and id(r) not in broad   # the body
                for a in r.areas}                                   # may name it alike)
        wide = {a for r in summary if id(r) in broad for a in r.areas}
        ranges_only = all(r.kind not in ("sector", "floor") for r in summary if id(r) in broad)
        if not body or not body < wide or ranges_only and len(body) < 2:
            return roles, hard, soft       # (a range over one room: an abbreviated list)
        extra = wide - body
        roles = [replace(r, areas=tuple(a for a in r.areas if a not in extra))
                 if id(r) in broad else r for r in roles]
        return [r for r in roles if r.areas], hard - extra, soft - extra

    # --- the parts of a reading --------------------------------------------------------
    def _places(self, sentence: str, specific: List[Mention], role_log: List[PlaceRole],
                sent: Optional[datetime] = None,
                refs: Optional[Dict[str, FrozenSet[str]]] = None) -> List[Mention]:
        """The places a sentence names: not vague, not in a clause about a place that
        stays available or about a facility outside this map. The places of a clause
        with another role (the alternative, unaffected, where something is) and the
        landmarks go to ``role_log``."""
        out: List[Mention] = []
        parts = self._qualifiers_joined(_clauses(sentence))
        lows = [_norm(c) for c in parts]
        ends = ns.end_cue(_norm(sentence))     # '已修复，现恢复正常使用': an end, not 'as usual'
        given = ["location" if re.search(r"[?？]\s*$", c) else ns.role(low)   # a question
                 for c, low in zip(parts, lows)]              # ('D sector?'): it only asks
        avoided = [r == "unaffected" and _open_but_avoid(sentence, c)
                   for r, c in zip(given, parts)]
        roles = [None if r == "unaffected" and (ends or avoid) else r
                 for r, avoid in zip(given, avoided)]
        spread: Set[int] = set()
        for i in range(len(parts) - 2, -1, -1):      # 'X and Y are not affected'
            if roles[i] is None and roles[i + 1] == "unaffected" and \
                    not ns.rejected(lows[i + 1]) and \
                    not self._denies_own(parts[i + 1], lows[i + 1]) and \
                    not ns.restricting_cue(lows[i]) and \
                    not ns.find(ns.ONLY_AFFECTS, lows[i], asserted=False) and \
                    (not ns.find(ns.SERVICES, lows[i + 1], asserted=False) or
                     ns.KEPT_SERVICE.search(lows[i + 1])) and \
                    not (i + 1 in spread and not _bare(lows[i + 1], find_mentions(
                        self.lexicon, parts[i + 1]))):
                roles[i] = roles[i + 1]              # (not past a place it reached that says
                spread.add(i)                        # more: '调整为 06 和 08，05 不再盘点，正常开放')
        marks: List[bool] = []
        counts: List[int] = []                       # 'the two lifts': how many are meant
        parted: List[bool] = []                      # a sector named by a part of it
        fronts: List[bool] = []                      # a place named by what is before it
        refs = {} if refs is None else refs          # what the notice's kind words named
        local: Optional[List[Mention]] = None        # the sentence's own precise places
        headed = False                               # 'SPST building: room 1D-101 closed'
        away = ns.other_school(sentence, self.profile.site_names + tuple(self.codes),
                               self.numbers)         # 'the SPST meeting room 1D-101'
        away_rx = re.compile(rf"(?<!\w){re.escape(away.lower())}(?!\w)") if away else None
        for clause, low, why, avoid in zip(parts, lows, roles, avoided):
            if headed:
                continue
            found, resolved = resolve_references(
                low, each_of_part(low, find_mentions(self.lexicon, clause)), refs)
            found = [m for m in self._kind_located_by_kind(clause, found)
                     if not _before_a_door(low, m)]
            if not why and _about_parts(low):
                why = "location"                  # 'windows in the labs must be closed'
            if why:
                when = time_window(clause, sent, sent or datetime.now())[:2] \
                    if has_time(clause) else (None, None)
                said = qualify_floors(sectors_of(low, [p for p in found if not p.vague],
                                                 self.lexicon), self.lexicon)
                said = apposed(low, said, refs, restricting=False)
                learn_references(said, refs, resolved)
                if why == "alternative":
                    said = [] if ns.foreign(_blank(clause, found)) else moved_to(low, said)
                role_log += [PlaceRole(p.phrase, tuple(sorted(p.areas)), why, start=when[0],
                                       end=when[1],
                                       kind=p.kind)
                             for p in said if p.areas and (
                                 p.kind != "floor" or why == "unaffected" and
                                 all(q.kind == "floor" for q in said))]   # 'Floor 1 is …'
            facility = self._foreign(_blank(clause, found))
            if self._other_building(low, clause) or \
                    away_rx is not None and away_rx.search(clause.lower()) or \
                    facility and (re.search(r"gebaeude|building|楼", facility) or re.match(
                        r"\s*[:：]", _after(sentence, clause))):   # 'Dormitory 5: lift …'
                refs[_ELSEWHERE] = frozenset()    # the notice is about another building:
                headed = bool(re.match(r"\s*[:：]", _after(sentence, clause)))
                continue                          # its later clauses with no precise place
            if why or facility or self._other_floor(low) or \
                    _ELSEWHERE in refs and not any(   # of this map are about it too (a
                        p.kind in ("name", "room_number", "occupant") for p in found):   # sector
                continue                                  # or floor is the other building's)
            other = [p for p in found if _sub_kind(low, p) or _organisation(clause, p) or
                     _of_vague(low, p, found) or _people_of(clause, p) or
                     _made_into(clause, p)]
            found = sectors_of(low, [p for p in found if not p.vague and p not in other and
                                     not (p.kind not in ("name", "room_number", "occupant") and
                                          any(o.start - 1 <= p.end <= o.start for o in other))],
                               self.lexicon)
            found = by_parity(low, found, self.lexicon)
            found = self._coded(low, apposed(low, floor_qualifiers(low, found), refs))
            learn_references(found, refs, resolved)
            if avoid:
                refs[_SOFT_ONLY] = refs.get(_SOFT_ONLY, frozenset()).union(
                    *(p.areas for p in found))
            found = [self._before_it(p, low, refs) for p in found]   # 'the corridor in front
            found = found + name_parts(self.lexicon.map, low, found)   # of it
            located = listed(low.split(), found, landmarks(low, found), adjacent=False)
            if local is None:
                local = [q for q in find_mentions(self.lexicon, sentence)
                         if q.kind in ("name", "room_number", "occupant")]
            for p in found:
                if (p.phrase, p.start) in resolved:   # 'this room': the one named before
                    out.append(p)
                    marks.append(False)
                    parted.append(False)
                    fronts.append(False)
                    counts.append(0)
                    continue
                part = p.kind == "sector" and part_of(low, p)
                narrowed = p if part else _narrow(p, local)   # the sentence's own places
                wide = p.kind not in ("sector", "floor")  # a sector: by its own sentence
                out.append(narrowed if narrowed is not p or not wide else _narrow(p, specific))
                marks.append(p in located)
                counts.append(count_before(low.split(), p.start))
                parted.append(part)
                fronts.append(p in located and in_front(low, p))
        if any(marks) and not all(m for m, p in zip(marks, out) if p.kind != "floor"):
            near = frozenset().union(*(p.areas for p, m in zip(out, marks) if m))
            role_log += [PlaceRole(p.phrase, tuple(sorted(p.areas)), "location")
                         for p, m in zip(out, marks) if m]
            out = [part_by(self.lexicon.map, p, near, self.corridors) if part else
                   nearest(self.lexicon.map, p, near, count)
                   for p, m, part, count in zip(out, marks, parted, counts) if not m]
        elif any(fronts) and all(m for m, p in zip(marks, out) if p.kind != "floor"):
            out = [self._in_front_of(p) if front else p   # '1D-105 门口可能会有人围观'
                   for p, front in zip(out, fronts)]
        elif any(parted):                 # 'C-sector side entrance cordoned off': no
            out = [Mention(p.phrase, "name", p.areas & self.corridors, p.vague, p.start,
                           p.end, p.level) if part and p.areas & self.corridors else p
                   for p, part in zip(out, parted)]     # landmark: the sector's corridors
        out = sector_qualifies(out, sentence)
        whole = self._whole_floors(parts, lows)      # '二楼全层停电，整层封闭，电梯只停一楼': the
        kept = [Mention(p.phrase, "name", p.areas, p.vague, p.start, p.end, p.level)   # floor
                for p in out if p.kind == "floor" and p.level in whole]    # whole, qualifying
        out = [p for p in out if not (p.kind == "floor" and p.level in whole)]      # nothing
        every = re.search(UNIVERSAL, _norm(sentence))
        if every:
            scope = None if "building" in every.group(0) else self._scope(sentence)
            out.append(Mention(every.group(0), "sector", scope) if scope else
                       Mention("the whole building", "universal", self.all_leaves))
        return qualify_floors(out, self.lexicon) + kept

    def _on_its_floor(self, sentence: str, places: List[Mention]) -> List[Mention]:
        """Places a sentence refers back to, on the floor it names (if one)."""
        floors = [m for m in find_mentions(self.lexicon, sentence) if m.kind == "floor"]
        return qualify_floors(places + floors, self.lexicon) if floors else places

    def _whole_floors(self, parts: List[str], lows: List[str]) -> Set[Optional[str]]:
        """The levels of the floors a sentence says are meant whole ('二楼全层', '整层封闭'
        after '二楼…', 'the whole 2nd floor is closed')."""
        whole: Set[Optional[str]] = set()
        last: Set[Optional[str]] = set()
        for clause, low in zip(parts, lows):
            found = find_mentions(self.lexicon, clause)
            if any(m.kind == "sector" for m in found):   # 'D区二楼整层': the sector's floor
                last = set()
                continue
            floors: Set[Optional[str]] = {m.level for m in found if m.kind == "floor"}
            if _WHOLE_FLOOR.search(low):
                whole |= floors or last
            last = floors or last
        return whole

    def _on_the_notice_floor(self, read: List[Tuple[str, List[Mention]]], whole: str
                             ) -> List[Tuple[str, List[Mention]]]:
        """A notice whose floors are all one floor ('B区一楼 1B-101 … 考场外的 B区走廊'): a
        kind of several floors in a sentence naming no floor is that floor's (not lifts
        and stairs, which serve every floor; a floor said to be unaffected, an alternative
        or a location does not count)."""
        if not any(p.kind == "floor" for p in find_mentions(self.lexicon, whole)):
            return read                        # (the whole text's mentions: cached)
        floors = [[p.level for p in find_mentions(self.lexicon, s) if p.kind == "floor"]
                  if _FLOOR_HINT.search(_norm(s)) else [] for s, _ in read]
        levels = {lv for f, (s, _) in zip(floors, read) for lv in f    # not 'Floor 1 is not
                  if not any(ns.role(_norm(c)) for c in _clauses(s))}  # affected'
        if len(levels) != 1:
            return read
        level = next(iter(levels))
        out = []
        for (sentence, places), own in zip(read, floors):
            if not own and not ALL_FLOORS.search(_norm(sentence)):
                places = [self._on_level(p, level) for p in places]
            out.append((sentence, places))
        return out

    def _on_level(self, m: Mention, level: str) -> Mention:
        """A kind mention of several floors narrowed to ``level``, when it has areas there."""
        osm_map = self.lexicon.map
        if m.kind not in ("usage", "alias") or m.areas & self.vertical:
            return m
        there = frozenset(a for a in m.areas if osm_map.areas[a].level == level)
        return replace(m, areas=there) if there and there != m.areas else m

    def _newest(self, text: str) -> str:
        """Only a reply's or forward's own part holds ('The corridor is open again. > …
        the corridor is closed'), when it names a place of this map; else the quoted
        message is its subject ('FYI, see below')."""
        own = newest_part(text)
        if _SEE_BELOW.search(own):     # 'FYI, see below. The lab next door is fine.': the
            return text                # forwarded message is what the notice is about
        return own if own != text and find_mentions(self.lexicon, own) else text

    def _foreign(self, blanked: str) -> Optional[str]:
        """A facility outside this map the clause names, not one of the map's own
        numbered buildings ('SIST building 1' of a map whose names start with E1)."""
        facility = ns.foreign(blanked)
        numbers = set(re.findall(r"\d+", facility or ""))
        return None if numbers and numbers <= self.numbers else facility

    def _kind_located_by_kind(self, clause: str, found: List[Mention]) -> List[Mention]:
        """The places of a clause without the kind words that only locate the next one,
        which then stands for those of its kind touching them, if any do."""
        low = clause.lower()
        kinds = [m for m in found if m.kind in ("usage", "alias")]
        swap: Dict[int, Optional[Mention]] = {}
        for p, q in zip(kinds, kinds[1:]):
            if q.start - p.end <= 2 and not p.areas & q.areas and re.search(
                    _raw(p.phrase) + _BETWEEN_KINDS + _raw(q.phrase), low):
                near = self._touching(q.areas, p.areas)
                swap[id(p)] = None
                swap[id(q)] = replace(q, areas=near) if near else q
        kept = [swap.get(id(m), m) for m in found]
        return [m for m in kept if m is not None]

    def _touching(self, areas: FrozenSet[str], near: FrozenSet[str]) -> FrozenSet[str]:
        """The ``areas`` whose polygons touch one of ``near`` on its floor."""
        osm_map = self.lexicon.map
        return frozenset(a for a in areas for b in near
                         if osm_map.areas[a].level == osm_map.areas[b].level and
                         osm_map.areas[a].polygon.distance(osm_map.areas[b].polygon) < 0.5)

    def _qualifiers_joined(self, parts: List[str]) -> List[str]:
        """Clauses that are only a sector or floor joined to the clause after them ('C
        sector, 2nd floor main corridor'): they say where its places are."""
        out: List[str] = []
        for part in parts:
            if out and (self._only_where(out[-1]) or self._sector_then_floor(out[-1], part)):
                out[-1] = out[-1] + " " + part
            else:
                out.append(part)
        return out

    def _sector_then_floor(self, before: str, clause: str) -> bool:
        """Whether a clause ending with a sector is followed by one opening with a floor
        ('in D sector, 2nd floor (rooms 1D-201 to 1D-208)'): one place, said in two."""
        if not re.match(r"\W*(?:floor \d|(?:ground|first|second|third|\d+(?:st|nd|rd|th)) "
                        r"floor)", _norm(clause)):
            return False
        last = find_mentions(self.lexicon, before)
        first = find_mentions(self.lexicon, clause)
        return bool(last and first) and last[-1].kind == "sector" and \
            last[-1].end == len(_norm(before).split()) and first[0].kind == "floor" and \
            first[0].start == 0

    def _only_where(self, clause: str) -> bool:
        """Whether every word of a clause is a sector or floor it names."""
        words = _norm(clause).split()
        if not words or len(words) > 6:          # a short clause, or no need to look
            return False
        found = find_mentions(self.lexicon, clause)
        return bool(found) and all(m.kind in ("sector", "floor") for m in found) and \
            sum(m.end - m.start for m in found) >= len(words)

    def _superseded(self, roles: List[PlaceRole], whole: str) -> List[PlaceRole]:
        """Restrictions the notice itself narrows: the room where a crowd's event is held
        when another clause names the passages the crowd fills ('在报告厅召开大会，会后大厅
        人员密集': only the passages are to be avoided), and every outdoor area for a
        weather word when it closes the places open to the weather it means ('大风预警…
        阳台临时关闭')."""
        restricted = [r for r in roles if r.role == "restricted"]
        crowd = [r for r in restricted if r.category == "crowd" and r.strength == ns.SOFT]
        out: List[PlaceRole] = []
        if any(set(r.areas) <= self.passages for r in crowd):
            crowded = [c for c in map(_norm, _clauses(whole)) if ns.find(ns.CROWD.cues, c) or
                       ns.find(ns.AVOIDANCE.cues, c)]      # (or asked to be avoided by name:
            out = [r for r in crowd if not set(r.areas) & self.passages and   # '避开报告厅')
                   not any(f" {r.place} " in f" {c} " for c in crowded)]
        if any(r.areas and set(r.areas) <= self.exposed for r in restricted):
            out += [r for r in restricted if r.category == "weather" and
                    frozenset(r.areas) == self.outdoor]
        return out

    def _before_it(self, m: Mention, low: str, refs: Dict[str, FrozenSet[str]]) -> Mention:
        """A corridor said to be in front of the room named before ('the corridor wall in
        front of it', 'auf dem Flur davor'): the corridors by that room."""
        if m.kind not in ("usage", "alias") or not m.areas <= self.corridors:
            return m
        after = " ".join(low.split()[m.end:m.end + 5])
        last = [areas for key, areas in refs.items() if key.startswith("#")]
        if not last or not _BEFORE_IT.match(after):
            return m
        by = self._in_front_of(Mention(m.phrase, "name", last[-1], False, m.start, m.end))
        return Mention(m.phrase, m.kind, by.areas & m.areas, m.vague, m.start, m.end,
                       m.level) if by.areas & m.areas else m

    def _in_front_of(self, m: Mention) -> Mention:
        """The passages right outside a place ('1D-105 门口', 'in front of 2B-203'): the
        corridors its doors open onto or touching it on its floor, or the place itself
        when none does."""
        osm_map = self.lexicon.map
        doors = {osm_map.passages[pid].other(r) for r in m.areas for pid in osm_map.passages_of(r)}
        touching = frozenset(doors & self.corridors) or self._touching(self.corridors, m.areas)
        return Mention(m.phrase, "name", touching, m.vague, m.start, m.end, m.level) \
            if touching and len(m.areas) <= 3 else m

    @staticmethod
    def _new_places(specific: List[Mention], roles: List[PlaceRole], events: Sequence[Event],
                    lifted: AbstractSet[str], tracked: AbstractSet[str]
                    ) -> Tuple[Set[str], Set[str], Optional[Event]]:
        """(hard, soft, the event corrected): the precise places a correction names with
        no role of their own when it lifts a tracked place ('the fume hood will be
        replaced in room 1D-106, not in 1D-104'), with the strength the lifted place had."""
        said = {a for r in roles for a in r.areas}
        new = {a for p in specific for a in p.areas} - said - set(tracked)
        ev = max((e for e in events if lifted & set(e.areas + e.soft_areas)),
                 key=lambda e: e.start, default=None)
        if not new or ev is None:
            return set(), set(), None
        return (new, set(), ev) if lifted & set(ev.areas) else (set(), new, ev)

    @staticmethod
    def _rescheduled(msg: Message, events: Sequence[Event], correcting: bool,
                     named: AbstractSet[str] = frozenset()) -> Optional[Event]:
        """The tracked event a correction that restricts nothing but gives a new time
        moves ('Correction: the closure is on Thursday, not Wednesday'; 'the works in
        2A-201 to 2A-204 have been moved to Wednesday; on Tuesday the rooms are open'):
        the latest one of those whose places it names (``named``), when it names none
        and speaks of a restriction (not 'the talk is on Thursday')."""
        text = msg.subject + " " + msg.text
        if named:                          # all of them places of one tracked event
            events = [e for e in events if named <= set(e.areas + e.soft_areas)]
        if not correcting or not events or not (has_time(text) or has_end_clock(text)) or \
                not named and not any(
                ns.find(cat.cues, _norm(text), asserted=False) for cat in ns.RESTRICTING):
            return None                    # ('封闭时间改为周四': of the closure's time)
        if _NOT_CLOSED.search(compact(_norm(msg.text))):
            return None                    # 'postponed, so it will NOT be closed': no new time
        return max(events, key=lambda e: e.start)

    @staticmethod
    def _restated(restricted: Set[str], events: Sequence[Event]) -> Optional[Event]:
        """The latest tracked event holding every place a correction restricts: the
        correction gives those places a new time, replacing the old one."""
        same = [e for e in events if restricted <= set(e.areas + e.soft_areas)]
        return max(same, key=lambda e: e.start) if same else None

    def _at_old_times(self, roles: List[PlaceRole], old: Event, whole: str, msg: Message,
                      now: datetime) -> List[PlaceRole]:
        """A correction's restrictions on the corrected event's day when it names only a
        clock ('the closure is from 13:00 to 16:00, not in the morning'), and at its clock
        when it names only a day and says the time is the same ('改到周四，时间不变')."""
        body = time_window(_body(whole), msg.send_time, now)[:2]
        same_clock = ns.find(ns.SAME_TIME, _norm(whole), asserted=False)
        day_named = names_a_day(_body(whole))
        out = []
        for r in roles:
            if r.role == "restricted":
                start, end = (r.start, r.end) if r.start and r.end else body
                if same_clock and start.time() == datetime.min.time() and \
                        end.time() == END_OF_DAY:
                    start = datetime.combine(start.date(), old.start.time())
                    end = start + (old.end - old.start)
                elif not day_named and start.date() != old.start.date():
                    shift = old.start.date() - start.date()
                    start, end = start + shift, end + shift
                r = replace(r, start=start, end=end)
            out.append(r)
        return out

    def _alternatives(self, text: str) -> FrozenSet[str]:
        """The places named in a notice's clauses that offer an alternative ('use the side
        corridor E1c-F1-COR-02 instead') or stay open ('our second Mars Lab room (1D-205)
        is open as usual'): a kind word of the notice never stands for them ('Robot
        competition - corridor closed')."""
        out: Set[str] = set()
        for sentence in _sentences(text):
            for clause in _clauses(sentence):
                if ns.role(_norm(clause)) in ("alternative", "unaffected"):
                    out.update(a for m in find_mentions(self.lexicon, clause)
                               if m.kind in ("name", "room_number", "occupant") for a in m.areas)
        return frozenset(out)

    def _scope(self, sentence: str) -> Optional[FrozenSet[str]]:
        """The sector and floor a sentence names ('sector B on the second floor (all
        rooms and the corridor)'): where its 'all rooms' are; None when it names neither."""
        found = [m for m in find_mentions(self.lexicon, sentence) if m.kind in ("sector", "floor")]
        return (scope_areas(found, self.lexicon) or None) if found else None

    def _coded(self, low: str, found: List[Mention]) -> List[Mention]:
        """'E2客梯', 'the E1c lifts': a building or wing code right before a kind word
        narrows it to the places whose names carry that code."""
        words = low.split()
        out = []
        for m in found:
            i = m.start - 1
            while i > 0 and (words[i] == "的" or words[i] in _POINTING):
                i -= 1                          # 'E1c 那几间教学实验室', 'the E1c lifts'
            code = words[i] if m.kind in ("usage", "alias") and i >= 0 else ""
            if re.fullmatch(r"[a-z]\d[a-z]?", code):
                names = self.lexicon.map.areas
                rx = re.compile(rf"(?<![a-z0-9]){code}(?![0-9])", re.IGNORECASE)
                coded = frozenset(a for a in m.areas if rx.search(names[a].name or ""))
                if coded:
                    m = Mention(m.phrase, m.kind, coded, m.vague, m.start, m.end, m.level)
            out.append(m)
        return out

    def _other_floor(self, low: str) -> bool:
        """A clause about a floor this map does not hold ('二楼实验室' on a one-floor map):
        its places are elsewhere."""
        floors = {int(n) for n in re.findall(r"\bfloor (\d+)\b", low)}
        return bool(floors) and min(floors) > len(self.levels)   # floors counted from 1

    def _denies_own(self, clause: str, low: str) -> bool:
        """Whether a clause denies a restriction of a precise place of its own ('Z 不施工'):
        what it says is of that place, not of the clauses before it."""
        return any(ns.find(cat.cues, low, asserted=False) and not ns.find(cat.cues, low)
                   for cat in ns.RESTRICTING) and \
            any(m.kind in ("name", "room_number", "occupant")
                for m in find_mentions(self.lexicon, clause))

    def _other_building(self, low: str, clause: str) -> bool:
        """A clause about a building by a code the map's names do not start with ('E3楼',
        'building E3', 'Gebäude E3'), or about another school's building: its places are
        elsewhere."""
        codes = re.findall(r"\b([a-z]\d+) ?(?:楼|号楼|building|gebaeude)|"
                           r"\b(?:building|gebaeude) ([a-z]\d+)\b", low)
        own = [n.lower() for n in self.profile.site_names]
        codes += [("", m.group(1)) for m in _LETTER_BUILDING.finditer(clause)   # 'Building
                  if not any(n in clause[max(0, m.start() - 24):m.start()].lower()  # SA', not
                             for n in own)]                  # 'SIST Building B sector'
        codes = [(a.lower(), b.lower()) for a, b in codes]
        named = {a or b for a, b in codes}
        return bool(named) and not named & self.codes or \
            ns.other_school(clause, self.profile.site_names + tuple(self.codes),
                            self.numbers) is not None

    def _clause_ends(self, said: str, places: List[Mention]
                     ) -> Tuple[Set[str], List[Mention]]:
        """(areas lifted, places left) of a sentence some of whose clauses end a
        restriction of their own places and hold no restricting cue ('P4 is still out of
        service until Thursday, P3 is back')."""
        lifted: Set[str] = set()
        left = list(places)
        for clause in _clauses(said):
            low = _norm(clause)
            mine = _named_in(low, left)
            r = ns.read(low, _blank(clause, mine))
            if mine and r.end and not r.effect_of(False)[0] and len(mine) < len(left):
                lifted |= self._ended(mine, clause)
                left = [p for p in left if p not in mine]
        return lifted, left

    def _clause_restrictions(self, said: str, sentence: str, places: List[Mention],
                             reading: ns.Reading) -> List[Tuple[str, FrozenSet[str], str]]:
        """The sentence's restrictions, clause by clause when its places stand in
        clauses that each hold a cue of their own ('Wegen Umbauarbeiten im Serverraum
        2B-290 …, im gesamten B-Sektor … kein WLAN': works in the one, no Wi-Fi in the
        other); else the sentence's reading for all its places."""
        parts = [(c, _named_in(_norm(c), places)) for c in _clauses(said)]
        if reading.service:                # a service in one clause, the room in another
            parts = _shared_out(parts)
        if any(not ps and not _CAUSE.match(c) and ns.read(_norm(c)).effect_of(False)[0] ==
               ns.HARD for c, ps in parts):
            return self._restrictions(sentence, places, reading)   # '…检修，走廊内会架设梯子，
        causes = bool(reading.service) and all(      # the service only in the cause clause
            _CAUSE.match(c) for c, _ in parts if ns.find(ns.SERVICES, _norm(c), asserted=False))
        parts = [(c, ps) for c, ps in parts if ps]                 # 检修期间禁止通行': for all
        if len(parts) == 1 and causes:            # '因供水管网检修，…停水，卫生间
            clause, ps = parts[0]                 # （…）暂停使用': the rooms' own clause
            own = ns.read(_norm(clause), _blank(clause, ps))
            if own.effect_of(False)[0] and not own.service and \
                    not _beside_a_service(said, clause, ps):
                return self._restrictions(clause, ps, own)
        owned = {id(p) for _, ps in parts for p in ps}
        if len(parts) < 2 or len(owned) < len(places) or sum(len(ps) for _, ps in parts) \
                != len(owned):
            return self._restrictions(sentence, places, reading)
        readings = [ns.read(_norm(c), _blank(c, ps)) for c, ps in parts]
        apart = [bool(r.service) or not _beside_a_service(said, c, ps)
                 for (c, ps), r in zip(parts, readings)]
        if not all(r.effect_of(False)[0] and ok or r.service and (
                ns.find(ns.NETWORK, r.service) or not r.effect_of(False)[0])
                   for r, ok in zip(readings, apart)) or \
                not any(r.effect_of(False)[0] or r.service and ns.find(ns.NETWORK, r.service)
                        for r in readings):   # ('淋浴间热水器故障，…淋浴间暂停使用': the room;
            return self._restrictions(sentence, places, reading)   # not 'hot water in X and Y')
        out: List[Tuple[str, FrozenSet[str], str]] = []
        asked: Set[str] = set()            # what a later clause asks softly to avoid
        for (clause, ps), r in reversed(list(zip(parts, readings))):
            mine = self._restrictions(clause, ps, r)
            if not _BANS & set(r.cues):    # an event there, no ban: the request's strength
                mine = [(t, a - asked if t == ns.HARD else a, w) for t, a, w in mine]
            if _HEDGED.search(compact(_norm(clause))):
                asked |= {x for t, a, _ in mine if t == ns.SOFT for x in a}
            out = [m for m in mine if m[1]] + out   # ('疏散人流经过B区主走廊，请尽量不要在该走廊…')
        return out

    def _restrictions(self, sentence: str, places: List[Mention], reading: ns.Reading
                      ) -> List[Tuple[str, FrozenSet[str], str]]:
        """(hard or soft, areas, why) of one sentence."""
        out: List[Tuple[str, FrozenSet[str], str]] = []
        if reading.stay_in and self.outdoor:
            out.append((ns.HARD, self.outdoor, f"stay in: {reading.stay_in}"))
        elif reading.weather and self.outdoor and _weather_restricts(sentence):
            out.append((ns.SOFT, self.outdoor, f"weather: {reading.weather}"))
        vertical = [p for p in places if p.areas and p.areas <= self.vertical]
        for group, only_vertical in ((vertical, True),
                                     ([p for p in places if p not in vertical], False)):
            if not group:
                continue
            effect, why = reading.effect_of(only_vertical)
            outdoors = frozenset().union(*(p.areas for p in group)) <= self.outdoor
            if effect == ns.HARD and why.startswith("safety") and reading.weather and \
                    outdoors and not reading.stay_in:    # 'after the storm paths are flooded'
                effect, why = ns.SOFT, f"weather: {reading.weather}"
            if effect == ns.SOFT and not self._needs(why):
                effect = None
            if effect == ns.SOFT and why.startswith("crowd") and _PARTY.search(why) and \
                    not frozenset().union(*(p.areas for p in group)) & self.passages:
                effect = None            # a party inside a meeting room keeps to the room
            if effect is None and not only_vertical and self.profile.networked and \
                    reading.service and ns.find(ns.NETWORK, reading.service):
                effect, why = ns.SOFT, f"network: {reading.service} (a networked robot)"
            if effect is not None:
                out.append((effect, frozenset().union(*(p.areas for p in group)), why))
        return out

    def _restricted(self, msg: Message, now: datetime, sentence: str,
                    places: List[Mention], areas: FrozenSet[str], strength: str, why: str,
                    dated: Optional[str] = None) -> List[PlaceRole]:
        """The restricted places of one sentence, each with the window of the sentence
        or, without a date of its own, of the last dated sentence of its item ('3.
        Facilities: … repainted from Thursday 18:00 … The corridor is closed overnight')
        (else none: the notice's window holds)."""
        start = end = None
        if has_time(sentence) or dated:
            start, end = self._window(msg, now, [sentence if has_time(sentence) else
                                                 str(dated)])[:2]
        category = why.split(":")[0]
        named = [p for p in places if p.areas and p.areas <= areas] or \
            [Mention("the outdoor areas", "usage", areas)]
        return [PlaceRole(p.phrase, tuple(sorted(p.areas)), "restricted", strength,
                          category, start, end, p.kind) for p in named]

    def _by_window(self, msg: Message, now: datetime, verdict: Judgement,
                   roles: List[PlaceRole]) -> Judgement:
        """Each restriction in its own window: restricted places whose sentences carry
        different dates ('the corridor is closed on Tuesday; on Friday a party in the
        lobby') become one event per window. Places of sentences with no date of their
        own hold in the notice's window (its subject and first dated sentence)."""
        ev = verdict.event
        if ev is None:
            return replace(verdict, mentions=tuple(roles))
        text = _body(msg.subject + "\n" + msg.text)
        body = time_window(text, msg.send_time, now)[:2]
        clocked = has_time(text)         # (no default day: a correction's corrected window)
        roles = [replace(r, start=timed[0], end=timed[1]) if r.role == "restricted" and
                 r.start and r.end and clocked and
                 (timed := _clock_within_day((r.start, r.end), body))
                 else r for r in roles]  # 'closed Tuesday' + 'on Tuesday, 8:00-17:00'
        general = body
        dated = [(r.start, r.end) for r in roles if r.role == "restricted" and r.start and r.end]
        if dated:                  # 'Während der Reinigung …': the dated restriction's time
            general = dated[0]
        windows: Dict[Tuple[datetime, datetime], Tuple[Set[str], Set[str]]] = {}
        for r in roles:
            if r.role == "restricted":
                key = _overlapping((r.start, r.end) if r.start and r.end else general,
                                   windows)
                hard, soft = windows.setdefault(key, (set(), set()))
                (hard if r.strength == ns.HARD else soft).update(r.areas)
        if len(windows) == 1:
            (s, e), = windows
            own = all(r.start and r.end for r in roles if r.role == "restricted")
            if (own or ev.start <= s and e <= ev.end) and (s, e) != (ev.start, ev.end):
                ev = replace(ev, start=s, end=e)   # the sentences' own (narrower) window
                verdict = replace(verdict, event=ev)
        if len(windows) < 2:
            return replace(verdict, mentions=tuple(
                replace(r, start=ev.start, end=ev.end)
                if r.role == "restricted" and r.start is None else r for r in roles))
        events = [replace(ev, name=ev.name if i == 0 else f"{ev.name}#{i + 1}", start=s,
                          end=e, areas=tuple(sorted(h)), soft_areas=tuple(sorted(so - h)),
                          reason=f"{ev.reason}; this part {s:%Y-%m-%d %H:%M} to "
                                 f"{e:%Y-%m-%d %H:%M}")
                  for i, ((s, e), (h, so)) in enumerate(windows.items())]
        return replace(verdict, event=events[0], more_events=tuple(events[1:]),
                       mentions=tuple(replace(r, start=general[0], end=general[1])
                                      if r.role == "restricted" and r.start is None else r
                                      for r in roles))

    def _needs(self, why: str) -> bool:
        """Whether a soft cue matters to this robot (its profile)."""
        kind = why.split(":")[0]
        return not (kind == "cleaning" and not self.profile.wheeled or
                    kind == "crowd" and not self.profile.carries_payload)

    def _ended(self, places: List[Mention], sentence: str = "",
               held: AbstractSet[str] = frozenset()) -> Set[str]:
        """Areas an end sentence lifts: the places it names, never the whole building.
        An end naming no place ("the closure is lifted") lifts nothing: which event it
        means is a guess, and a guess may not open a closed area; nor does a bare kind
        word in the singular ("the corridor closure is lifted"): it stands for every
        place of its kind, only one of which a tracked event may mean, unless the kind has
        two places and the tracked events (``held``) hold just one of them ('Die Lobby ist
        wieder offen' after the ground-floor lobby's closure). A plural kind ("the
        elevators are back in service") names them all."""
        low = _norm(sentence)
        out: Set[str] = set()
        for p in places:
            if p.kind == "universal":
                continue
            if p.kind not in ("usage", "alias") or len(p.areas) == 1 or \
                    p.phrase.endswith("s") or self._narrowed(p) or \
                    re.search(rf"(?:所有|全部|各|\ball|\balle|\bevery)\s*{re.escape(p.phrase)}",
                              low) or \
                    re.search(rf"\b(?:sector [a-z]|[a-z] sector|floor \d+)\s+{re.escape(p.phrase)}",
                              low):            # 'B区阳台恢复开放': the sector's, named as such
                out |= p.areas
                continue
            if len(p.areas) <= 2 and len(p.areas & held) == 1:   # (a kind of two, near
                out |= p.areas & held                              # a name: 'the lobby')
        return out

    def _narrowed(self, m: Mention) -> bool:
        """A kind word the notice narrowed ('the D sector ground-floor corridor',
        'D区一楼走廊'): particular places, not every place of the kind."""
        whole = self.lexicon.phrases.get(tuple(m.phrase.split()))
        return whole is not None and len(m.areas) < len(whole[1])

    def _verdict(self, msg: Message, now: datetime,
                 areas: Tuple[Set[str], Set[str], Set[str]], named: List[str],
                 cues: List[str], seen: List[str], restricting: Sequence[str] = ()
                 ) -> Judgement:
        hard, soft, lifted = areas
        where = ", ".join(dict.fromkeys(named))
        what = "; ".join(dict.fromkeys(cues))
        if not hard and not soft:
            if lifted:
                what, where = what or "a correction", where or "the places it corrects"
                return Judgement(True, f"{what} at {where}: lifted", lifts=tuple(sorted(
                    lifted)), named=tuple(dict.fromkeys(named)))
            why = "names no place of this map together with a disruption that blocks " \
                  "passage"
            return Judgement(False, why + (f" ({'; '.join(dict.fromkeys(seen))})"
                                           if seen else ""))
        start, end, how = self._window(msg, now, restricting)
        reason = f"{what} at {where}; window {how}"
        summary = msg.subject or (_sentences(msg.text)[0][:160] if msg.text.strip() else msg.id)
        event = Event(msg.id, summary, start, end, tuple(sorted(hard)), tuple(sorted(soft)),
                      msg.id, reason)
        return Judgement(True, reason, event, named=tuple(dict.fromkeys(named)),
                         lifts=tuple(sorted(lifted)))

    @staticmethod
    def _window(msg: Message, now: datetime, restricting: Sequence[str]
                ) -> Tuple[datetime, datetime, str]:
        """The window of the restricting sentences when they carry a date or time of
        their own, else of the subject and the first dated sentence, else the send day."""
        own = _without_requests(" ".join(dict.fromkeys(restricting)))
        body = _body(msg.subject + "\n" + msg.text)
        items = any(ITEM.match(line) for line in body.splitlines())   # a newsletter's
        if own and has_time(own):
            if not first_day(own):              # a clock time; the day is the notice's
                own = first_day(body) + " " + own
            start, end, how = time_window(own, msg.send_time, now)
            whole = time_window(body, msg.send_time, now)
            if whole[1] - whole[0] >= FURTHER_NOTICE and end - start < timedelta(days=1) \
                    and end.time() == END_OF_DAY:    # 'from today …; we will inform you'
                if whole[0].date() == start.date():
                    start = max(start, whole[0])     # from the send time, as the notice reads
                return start, start + FURTHER_NOTICE, f"from {start:%Y-%m-%d %H:%M}: " \
                                                      f"{whole[2]}"
            if end - start >= FURTHER_NOTICE and start.time() == datetime.min.time() and \
                    whole[0].date() == start.date() and whole[0] > start and not items:
                return whole[0], end, how        # 'from Thursday 08:00 … It will stay closed
            #                                      until further notice': from 08:00
            if not has_end_clock(own) and _to_the_event_end((start, end), whole[:2]) and \
                    not items:                   # (not another newsletter item's clock)
                return start, whole[1], f"from {start:%b %d %H:%M} to the end of " \
                                        f"{whole[2]}"           # '考场自13:00
            return start, end, how                 # 起封闭' before an exam at 13:30-15:30
        started = next((t for t in _sentences(body) if _FROM_NOW.search(t) and
                        ns.restricting_cue(_norm(t))), None)
        whole = time_window(body, msg.send_time, now)
        if started is not None:                 # 'So it is stopped from now, until the repair
            start, end, how = time_window(started, msg.send_time, now)   # is done. Technician
            if whole[1] - whole[0] >= FURTHER_NOTICE > end - start:      # maybe Wednesday.'
                return start, start + FURTHER_NOTICE, f"from {start:%Y-%m-%d %H:%M}: {whole[2]}"
            return start, end, how
        return whole

    def _time_update(self, msg: Message) -> Judgement:
        """A time update's weather limits the outdoor areas (soft: it tells no one to
        stay in)."""
        weather = _norm(msg.weather)
        cue = ns.find(ns.WEATHER.cues, weather)
        if not (self.outdoor and cue):
            return Judgement(True, f"time update {msg.clock:%Y-%m-%d %H:%M}"
                             + (f", weather {msg.weather}" if msg.weather else ""),
                             clock=msg.clock)
        assert msg.clock is not None
        event = Event(f"weather:{weather}", f"weather: {msg.weather}", msg.clock,
                      msg.clock.replace(hour=23, minute=59, second=59), (),
                      tuple(sorted(self.outdoor)), msg.id,
                      f"weather: {cue} limits the outdoor areas")
        return Judgement(True, event.reason, event, clock=msg.clock)


__all__ = ["EventJudge", "UNIVERSAL"]
