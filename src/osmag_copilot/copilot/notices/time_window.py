"""When a notification's event holds: its time window, read from the text.

Relative to the send time (or now):

- dates: "July 7", "7th July 2025", "2025-07-07", "today", "tonight", "tomorrow";
  weekdays ("on Monday", "from Monday to Wednesday next week") when no date is written;
  a date after "before"/"by" is a deadline, not part of the window (when others remain);
- a range of dates covers whole days: first 00:00 to last 23:59:59;
- clock ranges on one day: "from 9:00 to 11:00", "between 14:00 and 16:00";
  a start alone: "from 18:00", "after 6 pm" (to the end of that day);
- durations: "for two weeks starting July 7", "about 8 hours", "the next three days";
- "until July 15" / "until Friday": from the send time to the end of that day;
  "until further notice": open-ended (:data:`FURTHER_NOTICE`, ended by a reopening);
- nothing of these: from the send time for :data:`DEFAULT_DURATION`.
"""
from __future__ import annotations

import re
import unicodedata
from datetime import datetime, time, timedelta
from functools import lru_cache
from typing import List, Optional, Tuple

from dateutil import parser as dateparser

DEFAULT_DURATION = timedelta(days=1)     # a notice without any date or duration
END_OF_WORK = "18:00"                      # '下班', 'close of business': the working day's end
FURTHER_NOTICE = timedelta(days=365)     # "until further notice": until a reopening
END_OF_DAY = time(23, 59, 59)

_MONTHS = ("january|february|march|april|may|june|july|august|september|october|"
           "november|december|jan|feb|mar|apr|jun|jul|aug|sep|sept|oct|nov|dec")
_WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
_DATE_RE = re.compile(rf"\b(?:(?P<m1>{_MONTHS})\.?\s+(?P<d1>\d{{1,2}})(?:st|nd|rd|th)?"
                      rf"(?:\s*\([a-z]+\))?(?:,?\s+(?P<y1>\d{{4}}))?|"
                      rf"(?P<d2>\d{{1,2}})(?:st|nd|rd|th)?\s+(?:of\s+)?(?P<m2>{_MONTHS})"
                      rf"(?:,?\s+(?P<y2>\d{{4}}))?|"
                      rf"(?P<iso>\d{{4}}-\d{{2}}-\d{{2}}))\b", re.IGNORECASE)
_WEEKDAY_RE = re.compile(rf"\b(?P<w>{'|'.join(_WEEKDAYS)})s?\b", re.IGNORECASE)
_CLOCK = r"\d{1,2}(?::\d{2})?\s*(?:am|pm|a\.m\.|p\.m\.)?"
_CLOCK_RANGE_RE = re.compile(rf"\b(?:from\s+|between\s+)?(?P<a>{_CLOCK})\s*"
                             rf"(?:to|until|till|and|-|–)\s*(?:(?:about|around|approx\w*)\s+)?"
                             rf"(?P<b>{_CLOCK})", re.IGNORECASE)
_CLOCK_UNTIL_RE = re.compile(r"\b(?:until|till|to)\s+(?P<b>\d{1,2}:\d{2})", re.IGNORECASE)
# an end time with no start ('today until 20:00', 'bis 18 Uhr', '17:00前')
_CLOCK_END_RE = re.compile(r"\b(?:until|till|before|by)\s+(?:(?:about|around|approx\w*|ca|circa|"
                           r"etwa|gegen)\.?\s+)?(?P<b>\d{1,2}(?::\d{2}|\s*[ap]m\b)"
                           r"(?:\s*[ap]m\b)?)|"
                           r"(?P<c>\d{1,2}:\d{2})\s*(?:前|为止|之前)", re.IGNORECASE)
_CLOCK_FROM_RE = re.compile(rf"\b(?:from|after|starting at|as of)\s+(?P<a>{_CLOCK})",
                            re.IGNORECASE)
_DURATION_RE = re.compile(r"\b(?:about|around|approximately|roughly|for|last(?:s)?|"
                          r"lasting|next)?\s*(?P<n>\d+(?:\.\d+)?|one|two|three|four|five|"
                          r"six|seven|eight|nine|ten|half\s+a|a)\s+(?P<u>hour|hours|day|"
                          r"days|week|weeks|minute|minutes)\b", re.IGNORECASE)
_UNTIL_RE = re.compile(rf"\b(?:until|till|through|up to)\s*(?:(?:{'|'.join(_WEEKDAYS)})\s*,?\s*)?$",
                       re.IGNORECASE)               # 'until Friday 19 Dec'
_DEADLINE_RE = re.compile(r"\b(?:before|by)\s*$", re.IGNORECASE)
_FURTHER_RE = re.compile(r"\buntil\s+(?:further|next)\s+notice\b|\bindefinitely\b|"
                         r"\bwe will (?:inform|notify|let) you\b|\bwir informieren\b",
                         re.IGNORECASE)
# an open end tied to a condition: 'until the repair is done', '待修复后', 'bis zur Reparatur'
_CONDITION_RE = re.compile(
    r"\b(?:until|till)\b(?![^.]*\d)[^.]{0,50}?\b(?:done|complete|completed|finished|"
    r"repaired|cleared|fixed|resolved|restored|over|all[- ]clear|reparatur|behebung|"
    r"checked|inspected|investigated|"
    r"freigabe|lifted|cancel+ed|withdrawn|removed)\b|"
    r"\bbis\b[^.\n\d]{0,40}\baufgehoben\b|(?:解除)(?:之前|前|为止)|"
    r"\bbis zur (?:reparatur|behebung|freigabe|klaerung)\b|"
    r"\bbis\b[^.\n\d]{0,40}\b(?:geprueft|geprüft|repariert|behoben|erledigt|abgeschlossen)\b|"
    r"待.{0,12}(?:修复|处理完毕|完成|合格|解除)|(?:修复|处理完毕)(?:之前|前|为止)|"
    r"待[^，。；\d]{0,12}(?:检查|排查|检测|确认|查明)(?:后|完毕|结束)|"
    r"(?:直到|直至)[^，。；\d]{0,12}(?:完成|修复|结束|恢复|处理完毕|解除)"
    r"(?!\s*[（(]\s*(?:约|大约)?\s*\d)|(?:完成|修好)(?:之前|前|为止)|"
    r"(?:修复|修好|完成)后(?:恢复|再开放|开放|另行通知)|"
    r"\bsobald\b[^.\n]{0,40}\bwieder\b|(?:等待|等候)[^，。；\d]{0,12}(?:处理|排除|确认|检查|排查)|"
    r"\bpending\b[^.\d]{0,30}\b(?:inspection|clearance|investigation|repair|check)\b",
    re.IGNORECASE)
_WORDS = {"one": 1, "a": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
          "seven": 7, "eight": 8, "nine": 9, "ten": 10, "half a": 0.5}
_UNITS = {"minute": 60, "hour": 3600, "day": 86400, "week": 604800}


def _date_of(m: "re.Match[str]", base: datetime) -> Optional[datetime]:
    try:
        if m.group("iso"):
            return datetime.fromisoformat(m.group("iso"))
        month = m.group("m1") or m.group("m2")
        day = int(m.group("d1") or m.group("d2"))
        year = int(m.group("y1") or m.group("y2") or base.year)
        return dateparser.parse(f"{month} {day} {year}")
    except (ValueError, OverflowError):
        return None


def _weekdays(text: str, base: datetime) -> List[Tuple[datetime, int]]:
    """Weekday names as the next such day on or after ``base`` ('next week': the week
    after base's week), with their offsets in the text; each on or after the one named
    before it ('from Monday to Friday', sent on a Thursday: the next week's)."""
    out: List[Tuple[datetime, int]] = []
    next_week = bool(re.search(r"\bnext week\b", text, re.IGNORECASE))
    monday = base.date() - timedelta(days=base.weekday())
    for m in _WEEKDAY_RE.finditer(text):
        wd = _WEEKDAYS.index(m.group("w").lower())
        if next_week:
            day = monday + timedelta(days=7 + wd)
        else:
            day = base.date() + timedelta(days=(wd - base.weekday()) % 7)
        if out and day < out[-1][0].date():
            day += timedelta(days=7)
        out.append((datetime.combine(day, time()), m.start()))
    return out


def _dates(text: str, base: datetime) -> Tuple[List[datetime], Optional[datetime]]:
    """The window's dates, and a date the window lasts "until" (if any)."""
    found: List[Tuple[datetime, int]] = []
    for m in _DATE_RE.finditer(text):
        d = _date_of(m, base)
        if d is not None:
            found.append((d, m.start()))
    if not found:
        found = _weekdays(text, base)
    low = text.lower()
    day0 = datetime.combine(base.date(), time())
    for pattern, day in ((r"\btoday\b|\btonight\b|\bthis (?:morning|afternoon|evening)\b",
                          day0), (r"\btomorrow\b", day0 + timedelta(days=1))):
        hit = re.search(pattern, low)
        if hit:
            found.append((day, hit.start()))
    first_at = min((at for _, at in found), default=-1)      # '关闭到明早': 'to' first
    until = [d for d, at in found if _UNTIL_RE.search(text[max(0, at - 24):at]) or
             at == first_at and re.search(r"\bto\s*$", text[max(0, at - 6):at])]
    kept = [d for d, at in found if not _DEADLINE_RE.search(text[max(0, at - 8):at])]
    dates = sorted(set(kept or [d for d, _ in found]) - set(until))
    return dates, (max(until) if until else None)


def _duration(text: str) -> Optional[timedelta]:
    best = None
    for m in _DURATION_RE.finditer(text):
        n = m.group("n").lower()
        value = _WORDS[n] if n in _WORDS else float(n)
        unit = m.group("u").lower().rstrip("s")
        d = timedelta(seconds=float(value) * _UNITS[unit])
        best = d if best is None or d > best else best
    return best


def _clock(text: str, day: datetime) -> Optional[datetime]:
    if not (":" in text or re.search(r"am|pm", text, re.IGNORECASE)):
        return None                             # "1 and 2", "5 to 7" are not times
    try:
        return dateparser.parse(text.replace(".", ""), default=day)
    except (ValueError, OverflowError):
        return None


_LATE = ("afternoon", "evening", "tonight", "night")


def _hours(m: "re.Match[str]", text: str) -> Tuple[str, str]:
    """A range's two ends as clock times: '2 to 4 pm' takes the end's 'pm' for both;
    bare hours beside a part of the day ('this morning 9-11', 'afternoon 2-5') are
    hours of it."""
    a, b = m.group("a").strip(), m.group("b").strip()
    suffix = re.search(r"(am|pm|a\.m\.|p\.m\.)$", b, re.IGNORECASE)
    if suffix and not re.search(r":|am|pm|m\.$", a, re.IGNORECASE):
        return f"{a} {suffix.group(1)}", b
    bare = re.fullmatch(r"\d{1,2}", a) and re.fullmatch(r"\d{1,2}", b)
    before = re.search(r"\b(?P<p>morning|afternoon|evening|tonight|night)[\s,:]*(?:from|"
                       r"between)?\s*$", text[max(0, m.start() - 30):m.start()], re.IGNORECASE)
    part = before or re.match(r"\s*(?:in the\s+)?(?P<p>morning|afternoon|evening|night)\b",
                              text[m.end():], re.IGNORECASE)
    if bare and part and int(a) < 24 and int(b) < 24:
        late = 12 if part.group("p").lower() in _LATE else 0
        ha, hb = (h + late if h < 12 and late else h for h in (int(a), int(b)))
        return f"{ha % 24}:00", f"{hb % 24}:00"
    return a, b


def _clock_range(text: str, day: datetime) -> Optional[Tuple[datetime, datetime]]:
    for m in _CLOCK_RANGE_RE.finditer(text):
        a, b = _hours(m, text)
        ta, tb = _clock(a, day), _clock(b, day)
        if ta is None or tb is None:
            continue
        if tb <= ta and a.endswith("pm") and ta.hour >= 12 and \
                not re.search(r"[ap]\.?m\.?$", m.group("a").strip(), re.IGNORECASE):
            ta -= timedelta(hours=12)           # '11 to 1 pm': from 11 am ('8 pm to 2 am' not)
        if tb <= ta:                            # '22:00-02:00' ends the next day
            tb += timedelta(hours=12) if tb.hour < 12 and ta.hour < 12 else timedelta(days=1)
        return ta, tb
    for m in _CLOCK_FROM_RE.finditer(text):
        ta = _clock(m.group("a"), day)
        if ta is None:
            continue
        later = _CLOCK_UNTIL_RE.search(text, m.end(), m.end() + 160)  # 'from 14:00 … until 16:30'
        tb = _clock(later.group("b"), day) if later else None
        if tb is not None and tb > ta:
            return ta, tb
        return ta, datetime.combine(day.date(), END_OF_DAY)
    return None


def _clock_end(text: str, day: datetime) -> Optional[datetime]:
    """The end time of a day's restriction that states no start ('until 20:00')."""
    m = _CLOCK_END_RE.search(text)
    return _clock(m.group("b") or m.group("c"), day) if m else None


_EN_MONTHS = ("January", "February", "March", "April", "May", "June", "July", "August",
              "September", "October", "November", "December")
_DE_MONTHS = {"januar": 1, "jaenner": 1, "februar": 2, "maerz": 3, "april": 4, "mai": 5,
              "juni": 6, "juli": 7, "august": 8, "september": 9, "oktober": 10,
              "november": 11, "dezember": 12}
_ZH_WEEKDAY = {"一": "monday", "二": "tuesday", "三": "wednesday", "四": "thursday",
               "五": "friday", "六": "saturday", "日": "sunday", "天": "sunday"}
_DE_SHORT = {"mo": "montag", "di": "dienstag", "mi": "mittwoch", "do": "donnerstag",
             "fr": "freitag", "sa": "samstag", "so": "sonntag"}
_DE_WEEKDAY = {"montag": "monday", "dienstag": "tuesday", "mittwoch": "wednesday",
               "donnerstag": "thursday", "freitag": "friday", "samstag": "saturday",
               "sonntag": "sunday"}
_ZH_NUM = {"零": 0, "一": 1, "二": 2, "两": 2, "三": 3, "四": 4, "五": 5, "六": 6, "七": 7,
           "八": 8, "九": 9, "十": 10}


def _zh_number(text: str) -> int:
    """'8', '十二', '二十' as a number."""
    if text.isdigit():
        return int(text)
    if "十" in text:
        a, _, b = text.partition("十")
        return (_ZH_NUM.get(a, 1) if a else 1) * 10 + (_ZH_NUM.get(b, 0) if b else 0)
    return _ZH_NUM.get(text, 0)


def _zh_clock(m: "re.Match[str]", last: List[int]) -> str:
    """'下午3点半' -> 15:30; a time without 上午/下午 right after one in the afternoon
    ('下午3点到5点') is in the afternoon too (``last``: the previous hour)."""
    part, hour, half = m.group("part") or "", _zh_number(m.group("h")), m.group("mm")
    minute = 30 if half == "半" else (int(half.rstrip("分")) if half and half != "半" else 0)
    if part in ("下午", "晚上", "傍晚", "晚") and hour < 12:
        hour += 12
    if part == "中午" and hour < 11:
        hour += 12
    if not part and last and last[-1] >= 12 and hour < 12 and hour + 12 > last[-1]:
        hour += 12
    last.append(hour)
    return f" {hour:02d}:{minute:02d} "


def _both_hours(m: "re.Match[str]") -> str:
    """'下午 2-5点' -> '下午2点到下午5点': the part of the day holds for both hours."""
    part = m.group(1) or ""
    return f"{part}{m.group(2)}点到{part}{m.group(3)}点"


def _zh_pm_clocks(m: "re.Match[str]") -> str:
    """'下午 1:30' -> 13:30, and an end right after it earlier than 12 ('下午 1:30–3:00')
    in the afternoon too."""
    hour = int(m.group(2))
    start = hour + (12 if hour < 12 else 0)
    out = f" {start}:{m.group(3)} "
    if m.group(5) is not None:
        end = int(m.group(5))
        if end < 12 and end + 12 > start:
            end += 12
        out += f" to {end}:{m.group(6)} "
    return out


@lru_cache(maxsize=4096)            # a pure rewrite, asked for again and again per notice
def english(text: str) -> str:
    """Chinese and German date and time forms rewritten in the English forms read below:
    '7月8日' -> 'July 8', '周一至周五' -> 'monday to friday', '下午3点半' -> '15:30',
    '至'/'bis' -> 'to'/'until', '8. Juli' -> 'July 8', 'ab 8 Uhr' -> 'from 08:00',
    '直至另行通知'/'bis auf Weiteres' -> 'until further notice'."""
    t: str = unicodedata.normalize("NFKC", text)
    t = re.sub(r"(?<=\d )may(?= [a-z])", "might", t)     # 'on floor 2 may drop': no 2 May
    hours: List[int] = []
    t = re.sub(r"(?:(\d{4})\s*年\s*)?(\d{1,2})\s*月\s*(\d{1,2})\s*[日号]?",
               lambda m: f" {_EN_MONTHS[int(m.group(2)) - 1]} {int(m.group(3))}"
               f"{', ' + m.group(1) if m.group(1) else ''} "
               if 1 <= int(m.group(2)) <= 12 else m.group(0), t)
    t = re.sub(r"(?:周|星期|礼拜)([一二三四五六日天])", lambda m: f" {_ZH_WEEKDAY[m.group(1)]} ", t)
    t = re.sub(r"明早|明晨|明天早上", " tomorrow 早上", t)             # '到明早8点'
    t = re.sub(r"今晚(?=\s*[\d一二两三四五六七八九十])", " today 晚", t)   # '到今晚10点'
    t = re.sub(r"明晚(?=\s*[\d一二两三四五六七八九十])", " tomorrow 晚", t)
    t = re.sub(r"(tomorrow 早上|明天|tomorrow)([^,，。；\d]{0,12}?)(?:(?:再|重新|恢复)(?:开放|使用|"
               r"通行)|恢复|修好|修复)",
               r" until \1 ", t)                 # '明早视天气情况再开放', '预计明天恢复': its end
    t = re.sub(r"\b(?:expected|should be|will be)\s+(?:back|fixed|repaired|reopened|open again)"
               r"\s+(tomorrow|on \w+day)\b", r" until \1 ", t, flags=re.IGNORECASE)
    t = re.sub(r"(上午|下午|晚上|傍晚|中午|早上|早晨|凌晨)?\s*(\d{1,2})\s*[-–~～至到]\s*(\d{1,2})\s*[点點时]",
               _both_hours, t)                          # '下午 2-5点': both in the afternoon
    t = re.sub(r"(?P<part>上午|下午|晚上|傍晚|中午|早上|早晨|凌晨|早|晚)?\s*(?P<h>\d{1,2}|[一二两三四五六七八九十]+)"
               r"\s*[点點时](?P<mm>半|\d{1,2}分?)?", lambda m: _zh_clock(m, hours), t)
    t = re.sub(r"(上午|早上|凌晨)\s*(\d{1,2}:\d{2})", r" \2 ", t)
    t = re.sub(r"(下午|晚上|傍晚)\s*(\d{1,2}):(\d{2})(?:(\s*[-–—~～至到]\s*)(\d{1,2}):(\d{2}))?",
               _zh_pm_clocks, t)                # '下午 1:30–3:00': both ends afternoon
    t = re.sub(r"直至另行通知|另行通知|另行通知为止|恢复时间另行通知|暂定无限期|bis auf weiteres|"
               r"(?:修好|修复|处理好|恢复)后?再(?:行)?通知",
               " until further notice ", t, flags=re.IGNORECASE)
    # a time given up for another: 'beginnt nicht um 9:00, sondern erst um 13:00', 'finish at
    # 15:00 instead of end of day', '原定5月6日的评审改为5月7日': the new one
    t = re.sub(r"\b(?:not|nicht)\s+(?:at|um)\s+\d{1,2}(?::\d{2})?(?:\s*uhr)?\s*,?\s*"
               r"(?:but|sondern)\s+(?:only\s+|erst\s+)?", " ", t, flags=re.IGNORECASE)
    t = re.sub(r"\b(?:not only|nicht nur)\s+(?:until|till|bis)\s+[^,;.]{1,30}?,?\s*"
               r"(?:but|sondern)\s+(?:also\s+|auch\s+)?", " ", t,
               flags=re.IGNORECASE)                 # 'nicht nur bis heute Abend, sondern bis …'
    t = re.sub(rf"\b(?:instead of|rather than|statt|anstatt)\s+(?:the\s+|on\s+|at\s+|am\s+|"
               rf"um\s+)?(?:end of (?:the )?day|\d{{1,2}}:\d{{2}}|(?:{'|'.join(_WEEKDAYS)})\b|"
               rf"(?:morning|afternoon|evening)\b)", " ", t, flags=re.IGNORECASE)
    t = re.sub(r"原(?:定|计划|本|先)[^，。；]*?(?=改为|改到|改在|调整为|调整到|推迟到|推迟至|延期到|"
               r"延期至|顺延到|顺延至)", " ", t)
    # 'starts at 17:00 and ends at 21:00', 'beginnt am Freitag erst um 15:00': from then
    t = re.sub(r"\b(?:starts?|starting|begins?|beginning|beginnt|startet)\b([^.;:\d]{0,30}?)\s*"
               r"(?:\berst\s+|\bonly\s+)?\b(?:at|um|ab)\s+(?=\d)",
               lambda m: f" {m.group(1)} from ", t, flags=re.IGNORECASE)
    # '(Ende ca. 20:00 Uhr)', 'ends at about 21:00', 'will finish at 15:00': the end
    t = re.sub(r"\b(?:ende|endet|ends?|ending|finish(?:es)?)\s+"
               r"(?:(?:ca|gegen|um|at|about|around|approx|by)\.?\s+)*"
               r"(?=\d{1,2}(?::\d{2}|\s*uhr))", " until ", t, flags=re.IGNORECASE)
    t = re.sub(r"\b(?:ca|approx|circa|etwa)\.?\s+(?=\d)|(?:大约|约)(?=\s*\d)", " ", t,
               flags=re.IGNORECASE)                      # 'bis ca. 16:30', '约 8:30'
    t = re.sub(r"\b(?:noon|midday|mittag)\b|中午(?!\s*\d)", " 12:00 ", t, flags=re.IGNORECASE)
    # '大概 20 分钟弄完', 'in etwa 30 Minuten': a duration; '下班前（约 18:00）': that clock
    t = re.sub(r"(?:大概|大约|差不多)?\s*(\d{1,3})\s*(分钟|個?小时|个小时|minuten|stunden)",
               lambda m: f" about {m.group(1)} "
               f"{'minutes' if m.group(2).lower() in ('分钟', 'minuten') else 'hours'} ", t,
               flags=re.IGNORECASE)
    t = re.sub(r"下班前\s*[（(]\s*(\d{1,2}:\d{2})\s*[)）]", r" \1 前", t)
    t = re.sub(r"下班(?:前|时)?(?!\s*[（(]?\s*\d)|\b(?:close|end) of (?:the )?(?:business|working|"
               r"work) ?day\b|\bclose of business\b|\b(?:dienstschluss|feierabend)\b",
               f" {END_OF_WORK} ", t, flags=re.IGNORECASE)     # 'until Fri Nov 20 下班'
    t = re.sub(r"\b(?:(?:and|und)\s+)?(?:einschliesslich|einschließlich|inklusive|including|"
               r"inclusive)\s+", " ", t,
               flags=re.IGNORECASE)                      # 'bis einschließlich Donnerstag'
    t = re.sub(r"(?<![\d/.])\b(\d{1,2})/(\d{1,2})\b(?![/\d])",      # '7/10': July 10
               lambda m: f" {_EN_MONTHS[int(m.group(1)) - 1]} {int(m.group(2))} "
               if 1 <= int(m.group(1)) <= 12 and 1 <= int(m.group(2)) <= 31 else m.group(0), t)
    t = re.sub(r"今天|今日|今晚|今早|今晨", " today ", t)
    t = re.sub(rf"(\buntil|\bto|到|至)\s*tomorrow 早上(?!\s*(?:\d|(?:{_MONTHS})\b))",
               r" \1 tomorrow 08:00 ", t, flags=re.IGNORECASE)     # '到明早' with no hour
    t = re.sub(rf"\b(until|till|to|bis)\s+(tomorrow|{'|'.join(_WEEKDAYS)})\s+morning\b",
               r"\1 \2 08:00", t, flags=re.IGNORECASE)   # 'until tomorrow morning'

    t = re.sub(r"(\d{1,2}:\d{2})\s*(?:开始|起)", r" from \1 ", t)     # '14:00开始 … 16:30结束'
    t = re.sub(r"(\d{1,2}:\d{2})\s*(?:结束|为止|止)", r" until \1 ", t)
    t = re.sub(r"次日|第二天|翌日|隔天", " the next day ", t)
    t = re.sub(r"明天|明日|明早|明晨", " tomorrow ", t)
    t = re.sub(r"(?:自|从)?即日(?=\s*(?:from\s+)?\d{1,2}:\d{2})", " today ", t)   # "即日13:00起"
    t = re.sub(r"即日起|即日|自即日起", " from now ", t)
    t = re.sub(r"下周", " next week ", t)
    t = re.sub(r"(?<=\d)\s*[日号]", " ", t)
    t = re.sub(r"(?<=[\d)）a-zA-Z])\s*[~～]|[~～](?=\s*\d)", " to ", t)
    t = re.sub(r"至|到|—|–", " to ", t)
    t = re.sub(r"[~～]", " ", t)                # '大家好～明天…': a flourish, not a range
    t = re.sub(rf"\b(?:{'|'.join(_WEEKDAYS)}),?\s+(\d{{1,2}})\s*(-|to|until)\s*"   # 'Monday 15
               rf"(?:(?:{'|'.join(_WEEKDAYS)}),?\s+)(\d{{1,2}})\s+(?=(?:{_MONTHS})\b)",  # to Friday
               r"\1 \2 \3 ", t, flags=re.IGNORECASE)                               # 19 Dec'
    t = re.sub(r"\bab (?:sofort|jetzt)\b|\bsofort\b", " from now ", t, flags=re.IGNORECASE)
    t = re.sub(rf"\b(\d{{1,2}})\s*(?:-|to)\s*(\d{{1,2}})\s+({_MONTHS})\b",         # '24-26 Nov'
               lambda m: f"{m.group(3)} {m.group(1)} to {m.group(3)} {m.group(2)}"
               if int(m.group(1)) < int(m.group(2)) <= 31 else m.group(0), t, flags=re.IGNORECASE)
    t = re.sub(rf"\b({_MONTHS})\.?\s+(\d{{1,2}})(?:\s*\(\s*[a-z]+\s*\))?\s*(-|to|until|through)\s*"
               r"(\d{1,2})\b"
               r"(?!\s*(?::|\.\d|am|pm|a\.m|p\.m|uhr|h\b|o'clock))",   # 'Oct 15-16'
               lambda m: f"{m.group(1)} {m.group(2)} {'to' if m.group(3) == '-' else m.group(3)} "
               f"{m.group(1)} {m.group(4)}" if int(m.group(2)) < int(m.group(4)) <= 31
               else m.group(0), t, flags=re.IGNORECASE)
    t = re.sub(r"\b(\d{1,2})\.\s*(bis|und|-|–)\s*(\d{1,2})\.\s*(" + "|".join(_DE_MONTHS) +
               r")\b", r"\1. \4 \2 \3. \4", t.replace("ä", "ae"),
               flags=re.IGNORECASE)                       # 'vom 20. bis 24. Juli': both
    t = re.sub(r"(\d{1,2})\.\s*(" + "|".join(_DE_MONTHS) + r")\b(?!\s+\d{1,2}\b)",
               lambda m: f" {_EN_MONTHS[_DE_MONTHS[m.group(2).lower()] - 1]} {m.group(1)} ",
               t.replace("ä", "ae"), flags=re.IGNORECASE)
    t = re.sub(r"\b(\d{1,2})\./(\d{1,2})\.(\d{1,2})\.",            # '9./10.7.': July 9 to 10
               lambda m: f" {_EN_MONTHS[int(m.group(3)) - 1]} {int(m.group(1))} to "
               f"{_EN_MONTHS[int(m.group(3)) - 1]} {int(m.group(2))} "
               if 1 <= int(m.group(3)) <= 12 else m.group(0), t)
    t = re.sub(r"\b(\d{1,2})\.(\d{1,2})\.(\d{4})?(?!\d)",             # '10.7.', '10.7.2025'
               lambda m: f" {_EN_MONTHS[int(m.group(2)) - 1]} {int(m.group(1))}"
               f"{', ' + m.group(3) if m.group(3) else ''} "
               if 1 <= int(m.group(2)) <= 12 and 1 <= int(m.group(1)) <= 31 else m.group(0), t)
    t = re.sub(r"\b(mo|di|mi|do|fr|sa|so)\.(?=\s|,)", lambda m: " " + _DE_WEEKDAY[
        _DE_SHORT[m.group(1).lower()]] + " ", t, flags=re.IGNORECASE)
    t = re.sub(r"\b(" + "|".join(_DE_WEEKDAY) + r")s?\b",
               lambda m: f" {_DE_WEEKDAY[m.group(1).lower()]} ", t, flags=re.IGNORECASE)
    t = re.sub(r"\b(\d{1,2})\s+(until|bis|to|-|und)\s+(\d{1,2})\s*uhr\b",
               lambda m: f" {int(m.group(1)):02d}:00 to {int(m.group(3)):02d}:00 ", t,
               flags=re.IGNORECASE)
    t = re.sub(r"\b(\d{1,2})(?::(\d{2}))?\s*uhr\b",
               lambda m: f" {int(m.group(1)):02d}:{m.group(2) or '00'} ", t, flags=re.IGNORECASE)
    t = re.sub(r"\b(?:until|till|to|bis)\s+(?:about\s+|around\s+|ca\.?\s+|etwa\s+)?"
               r"(?:midnight|mitternacht)\b|(?:到|至)(?:午夜|半夜|零点|凌晨0点)", " until 23:59 ", t,
               flags=re.IGNORECASE)                   # 'until about midnight': the day's end
    t = re.sub(r"\bzwischen\b", " between ", t, flags=re.IGNORECASE)
    t = re.sub(r"\bund\b", " and ", t, flags=re.IGNORECASE)
    t = re.sub(r"\bab\b", " from ", t, flags=re.IGNORECASE)
    t = re.sub(r"\bbis\b", " until ", t, flags=re.IGNORECASE)
    t = re.sub(r"\bvon\b", " from ", t, flags=re.IGNORECASE)
    t = re.sub(r"\bheute\b", " today ", t, flags=re.IGNORECASE)
    t = re.sub(r"(?<!guten )(?<!am )(?<!jeden )(?<!heute )\bmorgen\b", " tomorrow ", t,
               flags=re.IGNORECASE)           # not the greeting, not 'am Morgen': the morning
    t = re.sub(r"\b(from|after|since)\s+(\d{1,2}:\d{2})\s+(today|tonight|tomorrow)\b",
               r" \3 \1 \2 ", t, flags=re.IGNORECASE)     # 'from 12:00 today': today from 12:00
    t = re.sub(r"(\d{1,2}:\d{2})\s+(tomorrow|the next day)(?:\s+morning)?",
               r" \2 \1 ", t,
               flags=re.IGNORECASE)                       # '04:00 tomorrow morning'
    t = re.sub(r"(^|[^\d\s:])(\s*)\bto\s+(?=\d{1,2}:\d{2})", r"\1\2 until ", t)   # '封闭至下午5点'
    weekday = "|".join(_WEEKDAYS)
    t = re.sub(rf"\b(\d{{1,2}})(?:st|nd|rd|th)?(\s+(?:and|&|or)\s+(?:(?:{weekday})\s+)?)"
               rf"(?=\d{{1,2}}(?:st|nd|rd|th)?\s+(?:of\s+)?({_MONTHS})\b)",
               lambda m: f"{m.group(1)} {m.group(3)}{m.group(2)}", t,
               flags=re.IGNORECASE)                      # 'Monday 16 and Tuesday 17 February'
    t = _old_time_dropped(t)
    t = re.sub(r"\b(moved|postponed|rescheduled|put off|pushed back|verschoben|verlegt)\s+"
               r"(?:to|until|auf)\b", r"\1 on", t, flags=re.IGNORECASE)   # not 'until'
    day = rf"(?:(?:{'|'.join(_WEEKDAYS)})\b(?:[ ,]+(?:{_MONTHS})\s+\d{{1,2}}\b)?|" \
          rf"(?:{_MONTHS})\s+\d{{1,2}}\b|\d{{1,2}}\s+(?:{_MONTHS})\b)"
    t = re.sub(rf"[,，]?\s*(?:\b(?:and|but|und|aber)\s+)?(?:\bnot|\bnicht|而?不是|并非)\s*"
               rf"(?:(?:on|am)\s+)?{day}", " ", t,
               flags=re.IGNORECASE)         # 'on Thursday, not Wednesday': not a range
    # '直到周五活动结束（约 18:00）', 'until the end of the event (about 18:00)': that clock
    t = re.sub(rf"\b(?:to|until)\s+((?:{'|'.join(_WEEKDAYS)})\s*)?[^,，。；()]{{0,24}}?"
               rf"(?:结束|完成|完工|完毕|end\w*|over|finish\w*|done)\s*\(\s*(?:about\s+)?"
               rf"(\d{{1,2}}:\d{{2}})\s*\)", lambda m: f" until {m.group(1) or ''} {m.group(2)} ",
               t, flags=re.IGNORECASE)
    t = _later_end(t)
    return re.sub(r"(?<=[\u3400-\u9fff])(?=\d)|(?<=\d)(?=[\u3400-\u9fff])", " ", t)   # '每天8:00'


_MOVED_TO = re.compile(r"\b(?:moved|postponed|rescheduled|put off|pushed back|verschoben|"
                       r"verlegt)\s+(?:to|until|auf)\b|(?:改到|改在|推迟到|推迟至|延期到|延期至|顺延到|"
                       r"顺延至)", re.IGNORECASE)
_OLD_DAY = re.compile(rf"{_DATE_RE.pattern}|\b(?:{'|'.join(_WEEKDAYS)})\b|\b(?:today|tonight)\b|"
                      r"今天|今晚|今日", re.IGNORECASE)


def _old_time_dropped(text: str) -> str:
    """In a sentence that moves something to a new time ('今晚的打磨取消了 —— postponed to
    Thursday', 'the Tuesday works are moved to Thursday'), the days before the move are
    its old time: dropped."""
    out = []
    for part in re.split(r"(?<=[.。;；!?！？\n])", text):
        m = _MOVED_TO.search(part)
        out.append(_OLD_DAY.sub(" ", part[:m.start()]) + part[m.start():] if m else part)
    return "".join(out)


def _later_end(t: str) -> str:
    """'done ~23:00 but it stays wet until midnight': the restriction lasts to the later
    end, the earlier 'until' dropped."""
    stays = _STAYS_UNTIL.search(t)
    if stays is None:
        return t
    return re.sub(r"\buntil\s+\d{1,2}:\d{2}", " ", t[:stays.start()]) + t[stays.start():]


_STAYS_UNTIL = re.compile(r"\b(?:stays?|remains?|bleibt|bleiben|still)\b[^.;]{0,40}?\s+until\s+"
                          r"\d{1,2}:\d{2}", re.IGNORECASE)
_ANCHOR_RE = re.compile(rf"{_DATE_RE.pattern}|\b(?P<wd>{'|'.join(_WEEKDAYS)})\b|"
                        r"\b(?P<rel>today|tonight|tomorrow|the next day)\b", re.IGNORECASE)


def _dated_clocks(text: str, base: datetime) -> List[Tuple[datetime, datetime]]:
    """(day, day at its clock time) of each day (a date, a weekday, today, tomorrow,
    the next day) followed closely by a clock time, in text order."""
    out: List[Tuple[datetime, datetime]] = []
    day0 = datetime.combine(base.date(), time())
    date_end = -10
    anchors = list(_ANCHOR_RE.finditer(text))
    for i, m in enumerate(anchors):
        if m.group("wd") and m.start() - date_end <= 4:
            continue                            # 'July 25 (Friday)': the same day
        if not (m.group("wd") or m.group("rel")):
            date_end = m.end()
        if m.group("wd"):
            wd = _WEEKDAYS.index(m.group("wd").lower())
            d: Optional[datetime] = day0 + timedelta(days=(wd - base.weekday()) % 7)
        elif m.group("rel"):
            rel = m.group("rel").lower()
            d = day0 + timedelta(days=1) if rel == "tomorrow" else \
                (out[-1][0] + timedelta(days=1) if out else day0 + timedelta(days=1)) \
                if rel == "the next day" else day0
        else:
            d = _date_of(m, base)
        same = m.group("wd") is None and m.group("rel") is None   # 'July 25 (Friday)'
        stop = next((a.start() for a in anchors[i + 1:]
                     if not (same and a.group("wd") and a.start() - m.end() <= 4)), len(text))
        c = re.match(r"[^0-9:]{0,24}?(\d{1,2}):(\d{2})|[^0-9:]{0,24}?\b(\d{1,2})\s*([ap])\.?m\b",
                     text[m.end():stop], re.IGNORECASE)           # not the next day's clock
        if d is not None and c:
            hh, mm = (int(c.group(1)), int(c.group(2))) if c.group(1) else \
                (int(c.group(3)) % 12 + (12 if c.group(4).lower() == "p" else 0), 0)
            if hh < 24 and mm < 60:
                out.append((d, d.replace(hour=hh, minute=mm)))
    return out


def _timed_range(text: str, base: datetime) -> Optional[Tuple[datetime, datetime]]:
    """'July 8 22:00 to the next day 02:00', 'Thursday 14:00 until Friday 08:00': a
    start and an end each with its own day and clock time."""
    timed = _dated_clocks(text, base)
    days = {d.date() for d, _ in timed}
    if len(timed) < 2 or len(days) < 2:
        return None
    start, end = timed[0][1], timed[-1][1]
    return (start, end) if end > start else None


def first_day(text: str) -> str:
    """The first day a text names (a date, weekday, today, tomorrow), as written in
    English form, or ''."""
    m = _ANCHOR_RE.search(english(text))
    return m.group(0) if m else ""


@lru_cache(maxsize=4096)
def has_time(text: str) -> bool:
    """Whether a text names a date, weekday or clock time of its own (a relative day,
    'today', does not count: a notice's dated subject says which day it means)."""
    t = english(text)
    return bool(_DATE_RE.search(t) or _WEEKDAY_RE.search(t) or _CLOCK_RANGE_RE.search(t) and
                re.search(r":\d\d|am|pm", t, re.IGNORECASE) or _CLOCK_FROM_RE.search(t) or
                _FURTHER_RE.search(t))


def has_end_clock(text: str) -> bool:
    """Whether a text names a clock time something lasts until ('will finish at 15:00')."""
    return bool(_CLOCK_UNTIL_RE.search(english(text)))


def names_a_day(text: str) -> bool:
    """Whether a text names a day (a date, a weekday, today or tomorrow), not only a clock."""
    t = english(text)
    return bool(_DATE_RE.search(t) or _WEEKDAY_RE.search(t) or
                re.search(r"\b(?:today|tomorrow|tonight)\b", t, re.IGNORECASE))


def time_window(text: str, sent: Optional[datetime], now: datetime
                ) -> Tuple[datetime, datetime, str]:
    """(start, end, how it was read) of what a notification announces; an end weekday
    before the start weekday is the next week's ('from Monday until Friday', sent on a
    Friday)."""
    start, end, how = _window(text, sent, now)
    if start - timedelta(days=7) < end < start and _WEEKDAY_RE.search(english(text)):
        end += timedelta(days=7)
        how = f"{start:%Y-%m-%d %H:%M} to {end:%Y-%m-%d %H:%M} (the next such weekday)"
    return start, end, how


# an expected end of a repair by a clock ('预计下午3点前修好', 'should be fixed by 15:00')
_REPAIR_BY = re.compile(r"(\d{1,2}):(\d{2})\s*(?:前|之前|以前)\s*(?:修好|修复|完成|完工|处理好)|"
                        r"\b(?:fixed|repaired|done|completed|finished) by (\d{1,2}):(\d{2})\b")


def _open_start(text: str, dates: List[datetime], base: datetime) -> datetime:
    """The start of an open-ended window: its date and clock ('from July 8, 9:00 until
    further notice', 'from tomorrow morning 8:00 … until the work is done'), else now."""
    start = dates[0] if dates else base
    since = _clock_range(text, start) if dates else None
    clocks = re.findall(r"\b(\d{1,2}):(\d{2})\b", text) if dates else []
    if since:
        start = since[0]              # 'from July 8, 9:00 until further notice'
    elif len(clocks) == 1 and int(clocks[0][0]) < 24:   # 'Starting Thursday, 08:00'
        start = start.replace(hour=int(clocks[0][0]), minute=int(clocks[0][1]))
    elif start.date() == base.date() and start < base:
        start = base                  # since this morning ... until further notice
    return start


def _window(text: str, sent: Optional[datetime], now: datetime
            ) -> Tuple[datetime, datetime, str]:
    base = sent or now
    original, text = text, english(text)
    dates, until = _dates(text, base)
    duration = _duration(text)
    if _FURTHER_RE.search(text):
        start = _open_start(text, dates, base)
        return start, start + FURTHER_NOTICE, f"from {start:%Y-%m-%d %H:%M} until further " \
                                              f"notice"
    if _CONDITION_RE.search(text) or _CONDITION_RE.search(original):
        start = _open_start(text, dates, base)
        by = _REPAIR_BY.search(original) or _REPAIR_BY.search(text)
        hour, minute = (int(g) for g in by.groups() if g is not None) if by else (99, 0)
        if hour < 24 and minute < 60 and not dates:   # '预计下午3点前修好，修好前请不要进入'
            end = start.replace(hour=hour, minute=minute)
            if end > start:
                return start, end, f"until {end:%Y-%m-%d %H:%M} (the expected repair)"
        return start, start + FURTHER_NOTICE, "until a condition is met (open)"
    if re.search(r"\bfrom now\b", text, re.IGNORECASE) and dates:
        clocks = _dated_clocks(text, base)
        end = clocks[-1][1] if clocks else datetime.combine(dates[-1].date(), END_OF_DAY)
        if end > base:
            return base, end, f"from now to {end:%Y-%m-%d %H:%M}"
    timed = _timed_range(text, base)
    if timed:
        return timed[0], timed[1], f"{timed[0]:%Y-%m-%d %H:%M} to {timed[1]:%Y-%m-%d %H:%M}"
    if until is not None and not dates:
        ends = [c for d, c in _dated_clocks(text, base) if d.date() == until.date()]
        end = ends[-1] if ends and ends[-1] > base else datetime.combine(until.date(), END_OF_DAY)
        return base, end, f"until {end:%Y-%m-%d %H:%M}"     # 'until Dec 19 17:00': its clock
    if dates:
        first, last = dates[0], max(dates[-1], until or dates[-1])   # '… until Friday 17.10.'
        if last.date() == first.date():
            rng = _clock_range(text, first)
            if rng:
                return rng[0], rng[1], f"{first:%b %d} {rng[0]:%H:%M}-{rng[1]:%H:%M}"
            stop = _clock_end(text, first)
            if stop is not None and stop.hour < 12 and re.search(r"\btonight\b", text,
                                                                 re.IGNORECASE):
                stop += timedelta(days=1)       # 'tonight until 2 am': the next morning
            if stop is not None and stop > max(first, base):    # 'today until 20:00'
                deadline = re.search(r"\b(?:before|by)\s+\S*\d|\d{1,2}:\d{2}\s*(?:前|之前)",
                                     text, re.IGNORECASE)
                start = base if deadline else max(first, base)   # '明早8点前完成': from now
                return start, stop, f"{start:%Y-%m-%d %H:%M} until {stop:%H:%M}"
        if last.date() > first.date():
            rng = _clock_range(text, first)     # 'July 8 to July 11, daily 8:00-18:00'
            if rng and rng[1].date() == last.date() == first.date() + timedelta(days=1):
                return rng[0], rng[1], f"{rng[0]:%Y-%m-%d %H:%M} to {rng[1]:%Y-%m-%d %H:%M}"
            if rng and rng[1].date() == first.date():
                end = datetime.combine(last.date(), rng[1].time())
                return rng[0], end, f"{rng[0]:%Y-%m-%d %H:%M} to {end:%Y-%m-%d %H:%M} " \
                                    f"(daily hours)"
        last_day = (until or last).date()
        ends = [c for d, c in _dated_clocks(text, base) if d.date() == last_day]
        if last_day > first.date() and ends:         # '… until Friday 5 pm': its clock ends it
            return first, ends[-1], f"{first:%Y-%m-%d %H:%M} to {ends[-1]:%Y-%m-%d %H:%M}"
        end = datetime.combine((until or last).date(), END_OF_DAY)
        if len(dates) == 1 and duration is not None and duration > timedelta(days=1):
            end = first + duration
        return first, end, f"{first:%Y-%m-%d} to {end:%Y-%m-%d %H:%M}"
    rng = _clock_range(text, base)
    if rng and rng[1] > base:            # 'this afternoon from 13:00 to about 19:00'
        return rng[0], rng[1], f"{rng[0]:%Y-%m-%d %H:%M} to {rng[1]:%H:%M} (the send day)"
    stop = _clock_end(text, datetime.combine(base.date(), time()))
    if stop is not None and stop > base:  # 'works finished by 15:00': the send day
        return base, stop, f"{base:%Y-%m-%d %H:%M} until {stop:%H:%M} (the send day)"
    start = base
    end = start + (duration or DEFAULT_DURATION)
    how = f"no date: from {'the send time' if sent else 'now'} for " \
          f"{'the stated duration' if duration else 'a default day'}"
    return start, end, how


__all__ = ["DEFAULT_DURATION", "FURTHER_NOTICE", "time_window"]
