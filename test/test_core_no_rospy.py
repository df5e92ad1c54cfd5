"""The core imports and runs without rospy (habit 1 of STYLE.md)."""
import subprocess
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"


def test_core_imports_with_rospy_blocked():
    code = ("import sys; sys.modules['rospy'] = None; sys.modules['actionlib'] = None\n"
            "import pkgutil, importlib, osmag_copilot\n"
            "for m in pkgutil.walk_packages(osmag_copilot.__path__, 'osmag_copilot.'):\n"
            "    if not m.name.endswith('__main__') and \\\n"
            "            not m.name.startswith('osmag_copilot.ros'):\n"
            "        importlib.import_module(m.name)\n"
            "print('ok')")
    out = subprocess.run([sys.executable, "-c", code], cwd=SRC, capture_output=True,
                         text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_no_core_module_mentions_rospy():
    paths = [p for p in (SRC / "osmag_copilot").rglob("*.py") if "ros" not in p.parts[-2:-1]]
    assert any(p.parent.name == "sim" for p in paths)
    for path in paths:
        text = path.read_text()
        assert "import rospy" not in text and "from rospy" not in text, path
