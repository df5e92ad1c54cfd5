"""Figure titles read whole: long text wrapped at words and cut at a word (or a list
item) with "…", never in the middle of a name."""
from osmag_copilot.harness.figures import TITLE_LINES, TITLE_WIDTH, shorten, wrap_title

NAMES = [f"SBb-F1-ROOM-{i:02d}" for i in range(80)]


def test_shorten_keeps_short_text_and_cuts_long_text_at_an_item():
    assert shorten("arrived  in\nSBa-F1-01", 80) == "arrived in SBa-F1-01"
    text = "avoid " + ", ".join(NAMES)
    out = shorten(text, 100)
    assert len(out) <= 100 and out.endswith("…")
    assert out[:-1].rsplit(" ", 1)[-1] in NAMES                # no name cut in half
    assert text.startswith(out[:-1])


def test_wrap_title_wraps_every_paragraph_and_bounds_it():
    title = "asked: 'bring this to Lena Hoffmann'\nfailed (code 2): avoid " + \
        ", ".join(NAMES)
    lines = wrap_title(title).split("\n")
    assert lines[0] == "asked: 'bring this to Lena Hoffmann'"
    assert 1 < len(lines) <= 1 + TITLE_LINES
    assert all(len(line) <= TITLE_WIDTH for line in lines)
    assert lines[-1].endswith("…")
    words = " ".join(lines[1:]).replace(" …", "").replace(",", "").split()
    assert all(w in NAMES or not w.startswith("SBb") for w in words)   # names whole
