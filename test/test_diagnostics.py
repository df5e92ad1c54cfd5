#!/usr/bin/python3
"""The copilot's health window: an LLM fallback keeps the status degraded for a minute."""
from collections import deque

import pytest

diagnostics = pytest.importorskip("osmag_copilot.ros.diagnostics",
                                  reason="the ROS diagnostics module needs rospy and "
                                         "diagnostic_updater")


def test_a_fallback_before_the_first_sample_stays_degraded_for_the_window():
    seen = deque([(0.0, 0.0)], maxlen=600)              # the node started at t=0, none yet
    fell_back_within = diagnostics.fell_back_within
    assert fell_back_within(seen, 1.0, 1.0, window=60.0)        # it fell back in second 1
    assert fell_back_within(seen, 2.0, 1.0, window=60.0)        # and is still degraded
    assert fell_back_within(seen, 59.0, 1.0, window=60.0)
    assert not fell_back_within(seen, 61.5, 1.0, window=60.0)   # a minute with none: ready


def test_no_fallback_is_never_degraded_and_a_new_one_is():
    seen = deque([(0.0, 0.0)], maxlen=600)
    fell_back_within = diagnostics.fell_back_within
    assert not any(fell_back_within(seen, float(t), 0.0, window=60.0) for t in range(1, 70))
    assert fell_back_within(seen, 70.0, 1.0, window=60.0)
