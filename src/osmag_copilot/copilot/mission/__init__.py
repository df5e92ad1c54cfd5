"""The mission: plan → approve → execute → replan (:mod:`.loop`), and a copilot built in the
background while d_ij is computed (:mod:`.startup`)."""
