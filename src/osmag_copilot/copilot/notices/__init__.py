"""Reading a notice: segmenting, place mentions, roles, categories, windows, ends.

The offline judge (:class:`.event_judge.EventJudge`) reads a notice through this
pipeline; see docs/COPILOT.md, "Reading a notice".
"""
