"""`catkin_make install` gives a working install space: the package and its sub-packages,
the node scripts without path hacks, and the prompts and maps found under share/."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROBE = ("import osmag_copilot, osmag_copilot.resources as r\n"
         "from osmag_copilot.copilot.llm.llm_copilot import prompts_dir\n"
         "import osmag_copilot.ros.copilot_node, osmag_copilot.ros.stage_sim_node\n"
         "print(osmag_copilot.__file__)\nprint(prompts_dir())\n"
         "print(r.find('maps', 'demo_building.osm'))\n")


@pytest.mark.skipif(shutil.which("catkin_make") is None, reason="catkin is not installed")
def test_install_space_finds_package_prompts_and_maps(tmp_path):
    ws = tmp_path / "ws"
    (ws / "src").mkdir(parents=True)
    (ws / "src" / "osmag_copilot").symlink_to(ROOT)
    prefix = tmp_path / "install"
    build = subprocess.run(["catkin_make", "-C", str(ws), "install",
                            "-DPYTHON_EXECUTABLE=/usr/bin/python3",
                            f"-DCMAKE_INSTALL_PREFIX={prefix}"], cwd=ws, capture_output=True,
                           text=True, timeout=600, check=False)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    env = {"HOME": os.environ.get("HOME", "/tmp"), "PATH": "/usr/bin:/bin"}
    out = subprocess.run(["bash", "-c", f"source {prefix}/setup.bash && cd / && "
                          f"/usr/bin/python3 -c \"{PROBE}\""], env=env, capture_output=True,
                         text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    package, prompts, maps = out.stdout.split()
    assert package.startswith(str(prefix / "lib"))
    assert prompts == str(prefix / "share" / "osmag_copilot" / "prompts")
    assert maps == str(prefix / "share" / "osmag_copilot" / "maps")
    node = (prefix / "lib" / "osmag_copilot" / "copilot_node").read_text(encoding="utf-8")
    assert "sys.path" not in node and 'run("copilot", "osmag_copilot.ros.copilot_node")' in node
