"""The paper's figures used by the harness: its trials per case and its Table II."""
from __future__ import annotations

from typing import Dict

PAPER_TRIALS: Dict[str, int] = {  # trials per case (37 in all)
    "case1": 13, "case2": 8, "case3": 8, "case4": 8}
PAPER_TABLE: Dict[str, Dict[str, float]] = {   # Table II, mean path length (m)
    "ours": {"case1": 192.5, "case2": 126.5, "case3": 236.3, "case4": 214.7},
    "no_monitor": {"case1": 221.2, "case2": 135.4, "case3": 264.3, "case4": 223.3},
    "no_cost_evaluator": {"case1": 234.6, "case2": 171.4, "case3": 270.0, "case4": 215.9},
    "move_base_cleared": {"case1": 347.3, "case2": 202.2, "case3": 398.5, "case4": 267.5},
    "move_base_kept": {"case1": 220.1, "case2": 158.7, "case3": 248.1, "case4": 183.1},
}
