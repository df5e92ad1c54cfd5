"""The extent of a place a notice names: a sector on its floors ('B区二楼', 'on both
floors', 'including the main hall'), a floor qualifying the places of its clause or naming
nothing ('一楼报告厅', 'the 2nd floor windows'), and the shafts a floor of a sector holds."""
from __future__ import annotations

import re
from typing import FrozenSet, List

from ...map.area import VerticalKind
from ...map.osmag_map import OsmAgMap
from .glossary import ZH_GLOSS
from .landmarks import part_of
from .mentions import USAGE_WORDS, Mention, PlaceLexicon, canonical, same_on_other_floors
from . import notice_semantics as ns
from .segment import CJK_RE, word_tag


# words saying a sector or floor is meant whole ('the whole C sector', 'B区一楼整层')
WHOLE = re.compile(r"\b(?:whole|entire|gesamte\w*|ganze\w*)\b(?! (?:day|days|week|weekend|"
                   r"night|morning|afternoon|evening|time|period|tag|woche|nacht|vormittag|"
                   r"nachmittag|zeit)\b)|整层|全层|整个(?!上午|下午|晚上|白天|周末|期间|时段)|"
                   r"全部区域|所有区域")    # not 'for the whole day


def sector_qualifies(places: List[Mention], sentence: str = "") -> List[Mention]:
    """'rooms 1D-104 and 1D-106 (ground floor, D sector)': beside precise places a
    sector only says where they are (unless the sentence says it is meant whole, or that
    it includes them: 'im C-Sektor (Räume 2C-201 bis 2C-208 inkl. Flur)')."""
    low = canonical(sentence)
    if WHOLE.search(low) or WHOLE.search(sentence) or INCLUDING.search(low):
        return places
    if any(p.kind in ("name", "room_number", "occupant") for p in places):
        return [p for p in places if p.kind != "sector"]
    return places


# a count with its measure word after a place ('包括大厅三部和D区两部'): the place only says
# where that many things of the clause's kind are
_COUNTED = re.compile(r"[一二两三四五六七八九十几\d]+(?:部|台|个|座|处)")


def counted_at(words: List[str], m: Mention) -> bool:
    """Whether a count of things follows the place ``m`` ('D 区两部'; not '2C-205 至
    2C-208 四个房间', where the count is of the places named)."""
    after = words[m.end + 1] if m.end + 1 < len(words) else ""
    return m.end < len(words) and bool(_COUNTED.fullmatch(words[m.end])) and \
        not (CJK_RE.match(after) and after not in ("和", "及", "与", "以及", "或"))


def by_sector(found: List[Mention], lexicon: PlaceLexicon) -> List[Mention]:
    """'the B sector corridor', 'B区二楼教室': a sector narrows the other places of its
    clause to those inside it (on any floor: a floor of the clause picks one), and then
    names no place of its own; a kind right beside it with none inside it ('die Teeküche
    im A-Sektor', on a map whose only kitchen is in C) is not in this map, and neither
    names a place."""
    sectors = [m for m in found if m.kind == "sector"]
    inside = frozenset().union(*(frozenset(lexicon.sector_floors.get(
        s.phrase.replace("sector", "").strip(), ())) | s.areas for s in sectors))
    others = [m for m in found if m.kind not in ("sector", "floor") and m.areas & inside]
    precise = [m for m in found if m.kind in ("name", "room_number", "occupant")]
    if sectors and precise and not others:
        return [m for m in found if m.kind != "sector"]     # 'D区 1D-201': a qualifier
    if sectors and not others:
        beside = [m for m in found if m.kind in ("usage", "alias") and any(
            0 <= m.start - s.end <= 3 or 0 <= s.start - m.end <= 3 for s in sectors)]
        if beside:
            return [m for m in found if m.kind != "sector" and m not in beside]
    if not sectors or not others:
        return found
    out = []
    for m in found:
        if m.kind == "sector":
            continue
        if m.kind != "floor" and m.areas & inside:
            m = Mention(m.phrase, m.kind, m.areas & inside, m.vague, m.start, m.end, m.level)
        out.append(m)
    return out


# 'B sector (including the main hall)': the sector is meant whole, the place is a part
INCLUDING = re.compile(r"\b(?:including|incl|inkl|inklusive|einschliesslich|samt)\b|包括|包含|"
                       r"(?<!\S)含(?=\s)")          # 'C区（含走廊、办公室）'


# 'on both floors', '各楼层': a sector on every floor it spans
ALL_FLOORS = re.compile(r"\b(?:both|all|every|each) (?:floors?|levels?|storeys?|stories)\b|"
                        r"\b(?:allen|beiden) (?:etagen|stockwerken|geschossen)\b|"
                        r"两层|各层|各楼层|每层|所有楼层|全部楼层|每一层")


def on_all_floors(found: List[Mention], lexicon: PlaceLexicon) -> List[Mention]:
    """The sectors of a clause saying 'on both floors' with their parts on every floor."""
    return [Mention(m.phrase, m.kind, frozenset(lexicon.sector_floors.get(
        m.phrase.replace("sector", "").strip(), m.areas)) | m.areas, m.vague, m.start, m.end,
        m.level) if m.kind == "sector" else m for m in found]


def includes_a_place(low: str, found: List[Mention]) -> bool:
    """'including the main hall': an including word right before a place (not '包括送货机器人',
    'including carts')."""
    m = INCLUDING.search(low)
    if m is None:
        return False
    at = len(low[:m.end()].split())
    return any(at <= p.start <= at + 3 and p.kind not in ("sector", "floor") for p in found)


def floor_with_examples(low: str, found: List[Mention]) -> List[Mention]:
    """'the whole 2nd floor (including offices, labs and corridors)': the floor is meant
    whole, the kinds after the including word are examples of its parts, not a narrowing
    (with a sector, 'B区一楼（包括大厅）', the including word adds a place)."""
    m = INCLUDING.search(low)
    if m is None or any(p.kind == "sector" for p in found):
        return found
    at = len(low[:m.start()].split())
    if not any(p.kind == "floor" and p.end <= at for p in found):
        return found
    return [p for p in found if not (p.start >= at and p.kind in ("usage", "alias"))]


def sectors_of(low: str, found: List[Mention], lexicon: PlaceLexicon) -> List[Mention]:
    """A clause's places with its sectors read: on all floors when it says so, narrowing
    its other places unless it includes them ('B sector, including the hall')."""
    found = floor_with_examples(low, found)
    words = low.split()
    found = [m for m in found if not counted_at(words, m)]     # '包括大厅三部和D区两部'
    if ALL_FLOORS.search(low):
        found = on_all_floors(found, lexicon)
    narrowed = by_sector(found, lexicon)
    whole = includes_a_place(low, found) or WHOLE.search(low)   # the sector stays, whole
    # ('D区二楼整层（1D-201至1D-208及走廊）封闭': the places only list its parts), and so
    # does a sector named by a part of it ('the entrance of C sector next to 1C-105')
    narrowed += [m for m in found if m.kind == "sector" and m not in narrowed and
                 (whole or part_of(low, m))]
    return narrowed


PLACE_NOUNS = {w for group in USAGE_WORDS for w in group} | {
    "hall", "halls", "room", "rooms", "area", "areas", "door", "doors", "entrance", "exit",
    "wing", "门", "侧门", "大门", "入口", "出口", "区域", "房间", "halle", "raum", "raeume",
    "eingang", "ausgang", "bereich"}


# parts and fittings of a building: a floor or sector right before one ('the 2nd floor
# windows', '二楼的窗户') only says where they are, and they are not places
# words for 'a place' as such: after a floor they mean the floor's places ('二楼全部区域')
SOME_PLACE = {"区域", "area", "areas", "bereich", "bereiche", "范围", "部分", "地方", "places",
              "房间", "rooms", "raeume", "zimmer"}


PART_NOUNS = {"window", "windows", "wall", "walls", "ceiling", "ceilings", "light",
              "lights", "lighting", "carpet", "carpets", "glass", "facade", "roof", "pipes",
              "窗", "窗户", "玻璃", "墙", "墙面", "天花板", "灯", "照明", "地毯", "管道",
              "fenster", "wand", "waende", "decke", "beleuchtung", "teppich", "dach"}


BETWEEN = {"all", "the", "of", "its", "所有", "全部", "的", "alle", "aller"}


def floor_qualifiers(words_text: str, found: List[Mention]) -> List[Mention]:
    """'一楼大厅', 'the ground floor hall': a floor (or sector) right before a place noun
    qualifies that place; when the place is not in this map, or is a part of the
    building ('the 2nd floor windows'), the floor names nothing."""
    words = words_text.split()
    out = []
    for m in found:
        if m.kind in ("floor", "sector"):
            i = m.end
            while i < len(words):
                nxt = next((o for o in found if o.start == i and o.kind in ("floor", "sector")),
                           None)                 # 'B区二楼东头的储物间': past the floor
                if nxt is not None:
                    i = nxt.end
                elif words[i] in BETWEEN or words[i] in _SIDES:
                    i += 1
                else:
                    break
            noun = words[i] if i < len(words) else ""
            unnamed = not any(o.start == i for o in found)
            later = any(o.start >= i and o.kind not in ("floor", "sector") for o in found)
            unknown = (noun in ZH_GLOSS or unknown_noun(noun)) and \
                not _EQUIPMENT & set(words[i:i + 3])   # a room word of no map, not the
            #                                          area's network kit ('核心交换机')
            placeish = (noun in PLACE_NOUNS or unknown) and \
                noun not in SOME_PLACE          # '一楼报告厅'; '二楼全部区域': the floor
            foreign = unknown and noun not in PLACE_NOUNS
            owner = any(o.kind == "occupant" and m.start - 2 <= o.end <= m.start
                        for o in found)        # "Prof. Kneip's ground-floor office"
            floored = m.kind == "sector" and any(o.kind == "floor" and m.end <= o.start < i
                                                 for o in found)   # 'D区二楼办公室': both
            if noun in PART_NOUNS or placeish and unnamed and not later and not owner and (
                    m.kind == "floor" or foreign or floored):   # '二楼全部房间及走廊': the
                continue                                         # corridors too
            if m.kind == "floor" and (_locates_unknown(words, m, found) or
                                      _destination(words, m)):
                continue
        out.append(m)
    return out


# a floor something is sent to ('both elevators are sent to the ground floor and locked',
# '电梯迫降至一楼'): where it goes, not which of them is meant
_SENT = {"sent", "moved", "brought", "returned", "lowered", "taken", "driven", "parked",
         "go", "goes", "run", "runs", "gefahren", "geschickt", "迫降", "降", "返回", "回到",
         "停靠", "停"}
_TO = {"to", "down", "zum", "zur", "ins", "in", "至", "到", "于", "在"}


def _destination(words: List[str], m: Mention) -> bool:
    """Whether the floor ``m`` is where something is sent."""
    lead = [w for w in words[max(0, m.start - 4):m.start] if w not in ("the", "das", "den")]
    return len(lead) >= 2 and lead[-1] in _TO and lead[-2] in _SENT or \
        bool(lead) and lead[-1] in _STOP_AT      # '电梯只停一楼'


_STOP_AT = {"停", "停靠", "迫降", "只停"}           # Chinese verbs taking the floor as object


_LOCATING = {"on", "in", "im", "auf", "at", "am"}
# sides and ends of a floor or sector ('B区二楼东头的储物间'): the place after them is meant
_SIDES = {"东头", "西头", "南头", "北头", "东侧", "西侧", "南侧", "北侧", "东边", "西边", "尽头",
          "东面", "西面", "一侧", "那头", "这头"}
_GENERIC = {"room", "rooms", "area", "areas", "raum", "raeume", "place", "places", "zimmer"}


def _locates_unknown(words: List[str], floor: Mention, found: List[Mention]) -> bool:
    """'the print room on floor 2', 'der Serverraum im 1. OG': a floor after a particular
    place noun that the map does not hold only says where that place is (not the whole
    floor); 'the rooms on floor 2' means the floor's rooms."""
    i = floor.start - 1
    if i < 1 or words[i] not in _LOCATING or any(o.start <= i - 1 < o.end for o in found):
        return False
    head = words[i - 1]
    compound = head.endswith(("raum", "zimmer", "room")) and head not in _GENERIC
    placeish = head in PLACE_NOUNS or compound
    modifier = i >= 2 and words[i - 2] not in BETWEEN | {"a", "an", "every", "each", "jeder",
                                                         "die", "der", "das", "den"}
    return placeish and (compound or head not in _GENERIC or modifier)


# the network kit of an area: works on it take the area's network down, so the floor or
# sector before it stands for the area ('二层B区的核心交换机'; not '二楼的饮水机', a machine
# the floor only locates)
_EQUIPMENT = frozenset({"交换机", "服务器", "路由器", "机柜", "网络", "无线", "有线", "基站"})


def unknown_noun(word: str) -> bool:
    """A Chinese noun no map phrase holds ('报告厅' where the map names it otherwise): a
    floor right before it qualifies a place, it does not stand for the whole floor."""
    return bool(CJK_RE.match(word)) and word_tag(word).startswith("n") and \
        not ns.restricting_cue(word) and not ns.find(ns.SERVICES, word, asserted=False) and \
        word not in PART_NOUNS


def qualify_floors(places: List[Mention], lexicon: PlaceLexicon) -> List[Mention]:
    """'the B sector corridor on the second floor': the floor narrows the other places;
    a floor alone ('the second floor is closed') stands for the whole floor."""
    floors = {p.level for p in places if p.kind == "floor"}
    others = [p for p in places if p.kind != "floor"]
    if not floors or not others:
        return places
    out = []
    osm_map = lexicon.map
    for p in others:
        areas = p.areas
        if p.kind == "sector":               # 'D区二楼': the sector's part on that floor
            areas = frozenset(lexicon.sector_floors.get(p.phrase.replace("sector", "")
                                                        .strip(), set())) or areas
        narrowed = frozenset(a for a in areas if floors & set(osm_map.levels_of(a)) and not (
            p.kind == "sector" and shaft(osm_map, a) and osm_map.areas[a].level not in floors))
        if not narrowed and p.kind in ("usage", "alias", "name"):
            # 'D sector main corridor' tagged on floor 1 only, named with '2F': the
            # area named like it on that floor
            narrowed = frozenset(a for a in same_on_other_floors(osm_map, set(p.areas))
                                 if floors & set(osm_map.levels_of(a)))
        out.append(Mention(p.phrase, p.kind, narrowed or p.areas, p.vague, p.start, p.end))
    return out


def shaft(osm_map: OsmAgMap, area: str) -> bool:
    """An elevator or a staircase that is one area on several floors: a sector on a floor
    holds it only on the floor its own level tag names ('D区二楼': not the D shafts tagged
    on floor 1)."""
    return osm_map.areas[area].vertical is not VerticalKind.NONE and \
        len(osm_map.levels_of(area)) > 1


__all__ = ["WHOLE", "sector_qualifies", "counted_at", "by_sector", "INCLUDING", "ALL_FLOORS",
           "on_all_floors",
           "includes_a_place", "floor_with_examples", "sectors_of", "PLACE_NOUNS",
           "SOME_PLACE", "PART_NOUNS",
           "BETWEEN", "floor_qualifiers", "unknown_noun", "qualify_floors", "shaft", "PARITY",
           "scope_areas", "by_parity"]


# 'all odd-numbered rooms on the second floor of the A sector', 'A区二楼双号房间': the
# numbered rooms of the clause's sector or floor whose number has that parity
PARITY = re.compile(r"\b(?P<w>odd|even|ungerade\w*|gerade\w*)(?: numbered| nummerierte\w*)? "
                    r"(?:rooms?|offices?|labs?|raeume\w*|zimmer|buero\w*)\b|"
                    r"(?P<z>单号|双号|单数|双数)(?:房间|办公室|实验室|教室)?")


def scope_areas(scope: List[Mention], lexicon: PlaceLexicon) -> FrozenSet[str]:
    """The areas all of ``scope`` (sectors with every floor they span, floors, kinds)
    hold: 'sector B on the second floor' is the B sector's second floor."""
    return frozenset.intersection(*(frozenset(p.areas) | (frozenset(lexicon.sector_floors.get(
        p.phrase.replace("sector", "").strip(), ())) if p.kind == "sector" else frozenset())
        for p in scope))


def by_parity(low: str, found: List[Mention], lexicon: PlaceLexicon) -> List[Mention]:
    """Rooms with a parity of their numbers ('单号教室', 'odd-numbered rooms on the second
    floor of the A sector', '双号的1A房间'): the numbered rooms of the clause's kind (else
    of its sector and floor) with that parity, and a room-number prefix of the clause
    ('1A'), as one mention in place of the kind, sector and floor (a range with a parity
    is read by the mentions)."""
    m = PARITY.search(low) or PARITY.search(low.replace(" ", ""))
    scope = [p for p in found if p.kind in ("sector", "floor", "usage", "alias")]
    if m is None or not scope or any(p.kind == "room_number" for p in found):
        return found
    odd = (m.group("w") or m.group("z")).startswith(("odd", "ungerade", "单"))
    areas = scope_areas(scope, lexicon)
    prefixes = tuple(w for w in low.split() if re.fullmatch(r"\d[a-z]", w))

    def numbered(area: str) -> bool:
        number = re.sub(r"[^0-9a-z]", "", (lexicon.map.areas[area].room_number or "").lower())
        digits = re.search(r"(\d+)\D*$", number)
        return digits is not None and int(digits.group(1)) % 2 == (1 if odd else 0) and \
            (not prefixes or number.startswith(prefixes))

    rooms = Mention(m.group(0), "room_number", frozenset(a for a in areas if numbered(a)),
                    False, min(p.start for p in scope), max(p.end for p in scope))
    return sorted([p for p in found if p not in scope] + [rooms], key=lambda p: p.start)
