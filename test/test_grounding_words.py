"""Grounding instructions in Chinese and German, relative floor words, typos and
refusals (made-up instructions on the demo building)."""
import pytest

from osmag_copilot.copilot.grounding_words import label_match, query_words, relative_step
from osmag_copilot.copilot.passage_cost import GroundingError, ground_goal


@pytest.mark.parametrize("text,step", [
    ("take it upstairs", 1), ("one floor down please", -1), ("送到楼上", 1),
    ("放到楼下的会议室", -1), ("Bring es nach oben", 1), ("unten im Labor", -1),
    ("go to the kitchen", 0), ("up and down the stairs", 0),
])
def test_relative_floor_words(text, step):
    assert relative_step(text) == step


def test_query_words_gloss_chinese_and_german_compounds():
    assert {"kitchen"} <= query_words("请把这个送到厨房")
    assert {"server", "room"} <= query_words("Zum Serverraum, bitte")
    assert "soren" in query_words("Sören") and "soren" in query_words("Soeren")


@pytest.mark.parametrize("text,frm,goal", [
    ("请把牛奶拿到厨房去", None, "SBc-F1-08"),                  # no spaces, Chinese usage
    ("样品请送计算机视觉实验室", None, "SBc-F1-06"),             # a name glossed word by word
    ("Take the slides to the computer vison lab", None, "SBc-F1-06"),   # a typo
    ("Bring die Tassen in die Kueche", None, "SBc-F1-08"),     # German usage
    ("送到网络实验室", None, "SBc-F2-02"),                        # a lab's field, glossed
    ("送到人机交互实验室", None, "SBc-F2-06"),
    ("Bring die Kiste ins Labor fuer Mensch-Roboter-Interaktion.", None, "SBc-F2-06"),
    ("请把文件送到陈美老师办公室", "SBb-F1-COR", "SBb-F1-02"),      # a name in pinyin
    ("把这个送到 2B 二零三", None, "SBb-F2-03"),                  # digits spelt in Chinese
    ("the washroom on this floor", "SBa-F2-COR", "SBa-F2-05"),  # the robot's own floor
    ("送到同一层的会议室", "SBb-F2-COR", "SBb-F2-03"),
    ("Bitte zu Lena Hoffmann im zweiten Stock bringen.", "SBa-F1-COR", "SBb-F2-06"),
])
def test_instructions_in_other_languages(demo_map, text, frm, goal):
    g = ground_goal(demo_map, text, demo_map.resolve_area(frm) if frm else None)
    assert demo_map.display(g.goal_area) == goal, g.explanation


@pytest.mark.parametrize("text", ["把椅子搬到楼上会议室", "chairs to the meeting room one "
                                  "floor up", "Stühle bitte nach oben in den Besprechungsraum"])
def test_relative_floor_chooses_the_floor_above(demo_map, text):
    here = demo_map.resolve_area("SBa-F1-COR")
    g = ground_goal(demo_map, text, here)
    assert demo_map.areas[g.goal_area].level == "2", g.explanation
    assert "meeting room" in (demo_map.areas[g.goal_area].usage or ""), g.explanation


@pytest.mark.parametrize("text", ["送到游泳池", "Bring it to the swimming pool",
                                  "送到李雷老师办公室", "Take this to room 9Z-999"])
def test_nothing_in_the_map_is_a_refusal(demo_map, text):
    with pytest.raises(GroundingError):
        ground_goal(demo_map, text)


def test_a_generic_word_alone_matches_no_label(demo_map):
    assert label_match(demo_map, "the room on the floor") is None


@pytest.mark.parametrize("text", ["送到三楼的会议室", "Take it to the meeting room on the "
                                  "fifth floor", "Bitte in den Besprechungsraum im 3. OG"])
def test_a_floor_the_map_lacks_is_a_refusal(demo_map, text):
    with pytest.raises(GroundingError, match="no floor"):
        ground_goal(demo_map, text)


@pytest.mark.parametrize("text", ["Bring this to the washroom next to Priya Raman's office",
                                  "把这个送到Priya Raman办公室旁边的卫生间"])
def test_a_place_beside_another_is_the_goal_nearest_it(demo_map, text):
    """The person's office only locates the goal: the washroom beside it, not the office."""
    g = ground_goal(demo_map, text)
    assert demo_map.display(g.goal_area) == "SBc-F1-04", g.explanation


def test_a_place_after_to_is_still_the_goal(demo_map):
    g = ground_goal(demo_map, "Bring this to Priya Raman's office")
    assert demo_map.display(g.goal_area) == "SBc-F1-01", g.explanation
