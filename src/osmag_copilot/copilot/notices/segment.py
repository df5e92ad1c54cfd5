"""Stage 1 of reading a notice: normalising and segmenting text in English, German, Chinese.

- :func:`fold`: full-width forms to ASCII (NFKC), case folding, German umlauts and ß to
  ``oe``/``ae``/``ue``/``ss`` (:func:`fold_plain` gives ``o``/``a``/``u``);
- :func:`words`: the text as space-separated words; runs of Chinese characters are cut
  into words by jieba (loaded lazily, once per process; :func:`add_words` adds a map's
  Chinese names to its dictionary), and Chinese is set apart from Latin letters and digits;
- :func:`sentences` and :func:`clauses`: sentence ends (``.!?;`` and ``。！？；``), blank
  lines and newline bullets; clauses at commas (``,，、``), en/de conjunctions and the
  Chinese ``但/而/并/且``.
"""
from __future__ import annotations

import re
import threading
import unicodedata
from functools import lru_cache
from typing import Any, Dict, Iterable, List, Optional

# and the Turkish letters of names written on this campus ('Yılmaz', 'Şahin')
_TURKISH = {"ı": "i", "ş": "s", "ğ": "g", "ç": "c"}
_UMLAUTS = str.maketrans({"ä": "ae", "ö": "oe", "ü": "ue", "ß": "ss", **_TURKISH})
_PLAIN = str.maketrans({"ä": "a", "ö": "o", "ü": "u", "ß": "ss", **_TURKISH})
CJK = "\u3400-\u4dbf\u4e00-\u9fff\uf900-\ufaff"
_CJK_RUN = re.compile(f"[{CJK}]+")
CJK_RE = re.compile(f"[{CJK}]")          # one Chinese character
_HAS_CJK = CJK_RE
_JIEBA: Optional[Any] = None
_LOCK = threading.Lock()
_ADDED: set = set()


def fold(text: str) -> str:
    """Full-width to ASCII, lower case, umlauts to ``oe``/``ae``/``ue``/``ss``."""
    return unicodedata.normalize("NFKC", text).casefold().translate(_UMLAUTS)


def fold_plain(text: str) -> str:
    """Like :func:`fold` with umlauts to their base letter (``Küche`` -> ``kuche``)."""
    return unicodedata.normalize("NFKC", text).casefold().translate(_PLAIN)


def has_cjk(text: str) -> bool:
    return bool(_HAS_CJK.search(text))


def _jieba() -> Any:
    """jieba, imported and initialised once per process."""
    global _JIEBA
    if _JIEBA is None:
        with _LOCK:
            if _JIEBA is None:
                import logging
                import jieba  # type: ignore[import]  # python3-jieba
                jieba.setLogLevel(logging.WARNING)
                jieba.initialize()
                _JIEBA = jieba
    return _JIEBA


_TAGS: Optional[Dict[str, str]] = None


def word_tag(word: str) -> str:
    """The part of speech jieba's dictionary gives a Chinese word ('a' adjective, 'b'
    distinguishing word, 'n' noun, 'v' verb, ...; '' when unknown). The table is loaded
    once per process."""
    global _TAGS
    if _TAGS is None:
        _jieba()                                     # takes the lock itself
        with _LOCK:
            if _TAGS is None:
                import jieba.posseg  # type: ignore[import]  # python3-jieba
                _TAGS = jieba.posseg.dt.word_tag_tab
    return _TAGS.get(word, "") if _TAGS is not None else ""


# the Unicode Character Database's Mandarin readings (Debian's unicode-data), for matching
# a person named in Chinese ('张佳杰') with a map's pinyin occupant ('Jiajie Zhang')
UNIHAN_READINGS = "/usr/share/unicode/Unihan_Readings.txt.bz2"
_READINGS: Optional[Dict[str, str]] = None


def _readings() -> Dict[str, str]:
    """Character -> its first Mandarin reading without tones, read once per process (an
    empty table, and so no pinyin matching, when the file is absent)."""
    global _READINGS
    if _READINGS is None:
        with _LOCK:
            if _READINGS is None:
                table: Dict[str, str] = {}
                try:
                    import bz2
                    with bz2.open(UNIHAN_READINGS, "rt", encoding="utf-8") as f:
                        for line in f:
                            if "\tkMandarin\t" in line:
                                code, _, reading = line.rstrip("\n").split("\t")
                                plain = unicodedata.normalize("NFD", reading.split()[0])
                                table[chr(int(code[2:], 16))] = "".join(
                                    c for c in plain if not unicodedata.combining(c))
                except (OSError, ValueError, EOFError):
                    table = {}
                _READINGS = table
    return _READINGS


def pinyin(word: str) -> List[str]:
    """The syllables of a Chinese word without tones ('张佳杰' -> zhang, jia, jie), or []
    when a character has no reading."""
    table = _readings()
    out = [table.get(c, "") for c in word]
    return out if all(out) else []


def add_words(names: Iterable[str]) -> None:
    """Chinese names of a map as words of jieba's dictionary (each run kept whole)."""
    runs = {r for n in names for r in _CJK_RUN.findall(fold(n)) if len(r) >= 2}
    new = runs - _ADDED
    if not new:
        return
    jb = _jieba()
    for r in sorted(new):
        jb.add_word(r, freq=100000)
    _ADDED.update(new)


def cut_cjk(run: str) -> List[str]:
    """Words of a run of Chinese characters."""
    if len(run) <= 1:
        return [run]
    return [w for w in _jieba().cut(run, HMM=False) if w.strip()]


def words(text: str) -> str:
    """Folded text as single-spaced words: punctuation to spaces (CJK kept), Chinese
    runs cut by jieba and set apart from Latin letters and digits."""
    low = fold(text)
    low = re.sub(rf"[^0-9a-z{CJK}]+", " ", low)
    if _HAS_CJK.search(low):
        low = _CJK_RUN.sub(lambda m: " " + " ".join(cut_cjk(m.group(0))) + " ", low)
    return " ".join(low.split())


_CJK_SPACE = re.compile(f"(?<=[{CJK}]) (?=[{CJK}])")


@lru_cache(maxsize=8192)            # every cue list's search of a sentence asks for it
def compact(text: str) -> str:
    """Words with the spaces between Chinese characters removed (for cue matching)."""
    return _CJK_SPACE.sub("", text) if " " in text else text


_SENTENCE_RE = re.compile(r"\u2029|(?<=[.!?;])(?<![^\d:]\d\.)(?<![^\d:]\d\d\.)\s+|"
                          r"(?<=[。！？；!?;])|\n\s*\n|"
                          r"\n(?=\s*(?:\d+\s*[.)、]|[-*•·]\s|[（(]?\d+[)）]))|(?<!\d)\s+-\s+(?!\d)|"
                          r"\n(?=\s*[【\[])|(?<=[】\]])\s*\n|"
                          r"(?<=[\u2600-\u27bf\U0001f300-\U0001faff])[\ufe0f\s]*\n|"
                          r"\n(?=\s*(?:[\u2600-\u27bf\U0001f300-\U0001faff]|\d\ufe0f?\u20e3))|"
                          r"(?<=[：:])[ \t]*\n|(?<=[" + CJK + r"])[ \t]*\n(?=\s*[" + CJK + r"])|"
                          r"(?<=[" + CJK + r"])[ \t]*\n(?=\s*[A-Za-z0-9]{1,4}-[A-Za-z0-9-]*\d)|"
                          r"(?<=[:;]\))\s*\n|(?<=[:;]D)\s*\n|(?<=\^_\^)\s*\n")
# 'and'/'und' split clauses, but not 'first and second', 'B and C', '1 und 2' (a list)
_PAIR = r"(?:first|second|third|fourth|ground|1st|2nd|3rd|4th|[a-z]|\d+|erste\w*|zweite\w*)"
_CLAUSE_RE = re.compile(r",(?!\s*[A-Za-z]\s*(?:,|\band\b|\bund\b|\bor\b))|[，：]|:(?=\s)|——|"
                        r"(?<=[" + CJK + r"])[～~]+(?=\s)|"              # '都不要进去～ 走廊…'

                        r"\b(?:but|while|whereas|aber|sondern|während|jedoch)\b|"
                        rf"(?<!\w)(?<!\b[a-z] )(?<!- )(?:and|und)\b(?!\s+{_PAIR}\b)|"
                        r"(?<=[" + CJK + r"])(?:但|而且|而|并且|并|且|"
                        r"另外|此外)", re.IGNORECASE)


_WRAPS_A_NUMBER = re.compile(r"(?:,|\b(?:im|am|vom|bis|zum|zur|ab|seit|den|dem|der|die|das|"
                             r"und|oder|to|the|on|from|until))\s*$", re.IGNORECASE)
# the start of a list or newsletter item ('3. Facilities: …', '- Kitchen: …', '(2)')
ITEM = re.compile(r"^\s*(?:\d+\s*[.)、](?!\d)|[-•*]\s|[（(]\d+[)）])")    # not a date '10.9.'


def _unwrapped(text: str) -> str:
    """A line that starts with a number and a dot ('2. Stock', '8. Mai') after a line that
    ends in a comma or a word the number belongs to ('im', 'am', 'vom', 'bis') is the same
    sentence wrapped, not a list item."""
    lines = text.split("\n")
    out = lines[:1]
    for before, line in zip(lines, lines[1:]):
        wrapped = re.match(r"\s*\d+\.(?:\d+\.?)?[\s,]", line) and \
            _WRAPS_A_NUMBER.search(before) and \
            not ITEM.match(before)
        out.append(" " + line.lstrip() if wrapped else "\n" + line)
    return "".join(out)


# German abbreviations written with a space ('u. a.', 'z. B.', 'd. h.'): one word
_SPACED_ABBREVIATIONS = re.compile(r"\b(?:u\. ?a|z\. ?b|d\. ?h|u\. ?u|o\. ?ä)\.(?=\s|,)",
                                   re.IGNORECASE)
# abbreviations whose full stop ends no sentence ('ca. 16:30', 'z.B.', 'Do., 10.7.')
_ABBREVIATIONS = re.compile(r"\b(?:ca|approx|e\.g|i\.e|z\.b|bzw|inkl|ggf|evtl|usw|etc|nr|no|dr|"
                            r"prof|st|mo|di|mi|do|fr|sa|so|mon|tue|wed|thu|fri|sat|sun|vs|u\.a)"
                            r"\.(?=\s|,)", re.IGNORECASE)
# a number naming a floor, a room or a lift ends a sentence with its full stop (not the
# German ordinal of '2. OG')
_NUMBER_AT_END = re.compile(r"\b((?:floor|level|ebene|etage|room|raum|lift|elevator|aufzug|"
                            r"sector)\s+\d{1,3})\.\s+(?=[A-Z])"
                            r"(?!(?:og|stock|etage|obergeschoss)\b)", re.IGNORECASE)
_STOP = "\u2024"                    # a one-dot leader stands for an abbreviation's dot
_ELLIPSIS_RANGE = re.compile(r"(?<=\d)\s*(?:\.{2,}|…)\s*(?=[A-Za-z]{0,3}-?\d)")


def sentences(text: str) -> List[str]:
    """The sentences of a text (kept as written)."""
    guarded = _SPACED_ABBREVIATIONS.sub(lambda m: m.group(0).replace(" ", ""),
                                        _unwrapped(text))
    guarded = _ABBREVIATIONS.sub(lambda m: m.group(0)[:-1] + _STOP, guarded)
    guarded = _ELLIPSIS_RANGE.sub(" ~ ", guarded)   # '(1D-101 ... 1D-108)': one range
    guarded = _NUMBER_AT_END.sub(lambda m: m.group(1) + ".\u2029", guarded)  # 'floor 2. Floor'
    guarded = _DASHED.sub(r" (\1) ", guarded)    # 'the 2nd floor - all sectors - is closed'

    return [p.strip().replace(_STOP, ".") for p in _SENTENCE_RE.split(guarded)
            if p and p.strip()]


_BRACKETED = re.compile(r"[(（][^()（）]{0,120}[)）]")
# a pair of dashes around an aside (within a paragraph), the sentence going on after it in
# lower case ('nobody - person or robot - may enter'): a bracket, not two sentence breaks
_DASHED = re.compile(r"(?<=\w)[ \t]+[-–—][ \t]+(?!but\b|aber\b|however\b|jedoch\b)"
                     r"((?:[^\n.!?;:()\-–—]|(?<=\w)-(?=\w)|\n(?![ \t]*[\n\-–—•*]))"
                     r"{1,120}?)[ \t]+[-–—][ \t]+"
                     r"(?=[a-zäöü])")


def clauses(sentence: str) -> List[str]:
    """The clauses of a sentence (a bracketed list stays in its clause: 'the C sector
    (corridor, offices, labs and kitchen) is closed')."""
    guarded = _BRACKETED.sub(_guard, sentence)
    return [_UNGUARD_RE.sub(lambda g: _UNGUARD[g.group(0)], c)
            for c in _CLAUSE_RE.split(guarded) if c and c.strip()]


def _guard(bracket: "re.Match[str]") -> str:
    """A bracketed text with its clause breaks as private characters."""
    return _GUARD_RE.sub(lambda g: _GUARD[g.group(0)], bracket.group(0))


# what splits clauses, kept inside brackets as private characters
_GUARD = {",": "\ue000", "，": "\ue001", "、": "\ue002", "and": "\ue003", "und": "\ue004",
          "And": "\ue005", "Und": "\ue006"}
_UNGUARD = {v: k for k, v in _GUARD.items()}
_GUARD_RE = re.compile(r",|，|、|\b(?:and|und|And|Und)\b")
_UNGUARD_RE = re.compile("[\ue000-\ue006]")


__all__ = ["CJK_RE", "fold", "fold_plain", "has_cjk", "pinyin", "add_words", "cut_cjk", "words",
           "compact",            "sentences", "clauses", "CJK", "ITEM"]
