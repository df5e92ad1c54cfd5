#!/usr/bin/python3
"""Reliability: kill -9 a process writing experience records, N times; count corrupt files.

    /usr/bin/python3 tools/kill_writes.py [--kills 100] [--dir DIR]

Each round starts a writer (a loop of ExperienceStore.record), waits until it has written,
kills it with SIGKILL at a random moment and reads the store back. Prints one JSON line:
kills, corrupt (files that failed to load), lost (records that disappeared), records.
"""
import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from osmag_copilot.copilot.memory.experience import ExperienceError  # noqa: E402
from osmag_copilot.copilot.memory.experience_store import ExperienceStore  # noqa: E402

WRITER = """import sys
sys.path.insert(0, {src!r})
from datetime import datetime
from osmag_copilot.copilot.memory.experience_store import ExperienceStore
s = ExperienceStore({path!r})
i = 0
while True:
    s.record('p%d' % (i % 50), i % 3 != 0, datetime(2025, 1, 1), 'x' * 200)
    i += 1
"""


def count(path: str) -> int:
    exp = ExperienceStore(path).experience()
    return sum(len(v) for v in exp.records.values())


def run(kills: int, directory: str, seed: int = 0) -> dict:
    rng = random.Random(seed)
    path = os.path.join(directory, "experience.json")
    code = WRITER.format(src=str(ROOT / "src"), path=path)
    corrupt = lost = 0
    last = 0
    for _ in range(kills):
        p = subprocess.Popen([sys.executable, "-c", code])
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline:            # let it write at least once
            try:
                if count(path) > last:
                    break
            except ExperienceError:
                break
            time.sleep(0.01)
        time.sleep(rng.uniform(0.0, 0.05))
        os.kill(p.pid, signal.SIGKILL)
        p.wait()
        try:
            now = count(path)
        except ExperienceError:
            corrupt += 1
            continue
        lost += max(0, last - now)
        last = now
    return {"kills": kills, "corrupt": corrupt, "lost": lost, "records": last}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--kills", type=int, default=100)
    ap.add_argument("--dir", default=None)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        doc = run(args.kills, args.dir or tmp)
    print(json.dumps(doc))
    return 0 if doc["corrupt"] == 0 and doc["lost"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
