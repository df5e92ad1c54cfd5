"""The README demo (scripts/osmag_demo) plans by elevator and writes restricted maps."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_demo_runs_and_writes_maps(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "osmag_demo"), "--out",
                          str(tmp_path)], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert "SB-E" in out.stdout and "STA" not in out.stdout and "STC" not in out.stdout
    for level in ("1", "2"):
        assert (tmp_path / f"restricted_level{level}.pgm").stat().st_size > 1000
        assert (tmp_path / f"restricted_level{level}.yaml").exists()
    assert "arrived in SBc-F2-06 on level 2" in out.stdout      # driven to the lab
    assert "FAILED" not in out.stdout and " 0 collisions" in out.stdout
