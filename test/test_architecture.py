"""The package's layout holds: imports only go down, no private names cross modules, the
scripts only start node classes, and the public API is importable."""
import ast
from pathlib import Path
from typing import Dict, Iterator, Tuple

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "osmag_copilot"
# rank of each layer: a module may import only lower ranks or its own package
RANK = {"errors": 0, "resources": 0, "map": 1, "planning": 2, "sim": 3, "copilot": 3,
        "harness": 4, "ros": 5, "cli": 6, "__main__": 7}
FORBIDDEN = {("copilot", "sim"), ("sim", "copilot"), ("harness", "ros"), ("harness", "cli"),
             ("ros", "cli")}


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path: Path) -> Iterator[Tuple[str, Tuple[str, ...], int]]:
    """(absolute module, imported names, line) of every in-package import of a file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    me = _module_name(path)
    package = me if path.name == "__init__.py" else me.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = tuple(a.name for a in node.names)
            if target == "osmag_copilot" or target.startswith("osmag_copilot."):
                yield target, names, node.lineno
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("osmag_copilot."):
                    yield a.name, (), node.lineno


def _modules() -> Dict[Path, str]:
    return {p: _module_name(p) for p in PKG.rglob("*.py")}


def test_imports_only_go_down():
    bad = []
    for path, name in _modules().items():
        src = _layer(name)
        if src == "__init__":
            continue                                  # the package's face re-exports
        for target, names, line in _imports(path):
            dst = _layer(target)
            if target in ("osmag_copilot.msg", "osmag_copilot.srv"):
                continue                              # the generated messages
            if target == "osmag_copilot":             # "from .. import m": modules by name
                dst = min((_layer(f"osmag_copilot.{n}") for n in names),
                          key=lambda layer: -RANK.get(layer, 99))
            if dst == src:
                continue
            if (src, dst) in FORBIDDEN or RANK.get(dst, 99) >= RANK.get(src, -1):
                bad.append(f"{path.relative_to(ROOT)}:{line}: {src} imports {target}")
    assert not bad, "\n".join(bad)


# inside copilot/: sub-packages by concern, each may import only lower ranks
COPILOT_RANK = {"memory": 1, "messages": 2, "clock": 3, "judges": 3, "notices": 4,
                "grounding_words": 5, "navigation_event_monitor": 5, "passage_cost": 6,
                "llm": 7, "mission": 7, "settings": 8, "builder": 9}


def _copilot_part(module: str) -> str:
    parts = module.split(".")
    return parts[2] if len(parts) > 2 and parts[1] == "copilot" else ""


def test_copilot_sub_packages_import_only_down():
    bad, unranked = [], set()
    for path, name in _modules().items():
        src = _copilot_part(name)
        if not src:
            continue
        if src not in COPILOT_RANK:
            unranked.add(src)
            continue
        for target, _names, line in _imports(path):
            dst = _copilot_part(target)
            if not dst or dst == src:
                continue
            if COPILOT_RANK.get(dst, 99) >= COPILOT_RANK[src]:
                bad.append(f"{path.relative_to(ROOT)}:{line}: {src} imports {target}")
    assert not unranked, f"copilot modules without a rank: {sorted(unranked)}"
    assert not bad, "\n".join(bad)


def test_no_private_name_is_imported_across_modules():
    bad = [f"{p.relative_to(ROOT)}:{line}: {n} from {t}"
           for p in _modules() for t, names, line in _imports(p)
           for n in names if n.startswith("_") and n != "__version__"]
    assert not bad, "\n".join(bad)


def test_no_private_attribute_of_another_object_is_used():
    """``other._x`` (not ``self._x``) reaches into another module's privates."""
    import re
    pattern = re.compile(r"\b(?!self\b|cls\b)[A-Za-z_]\w*\._[a-z]\w*")
    public = {"os._exit"}                      # the standard library's, public despite '_'
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)}" for p in _modules()
           for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
           for m in pattern.finditer(line.split("#")[0]) if m.group(0) not in public]
    assert not bad, "\n".join(bad)


def test_the_rule_checker_sees_an_upward_import(tmp_path):
    """The check above can fail: an upward import in a planning module is reported."""
    fake = PKG / "planning" / "_probe_upward.py"
    fake.write_text("from ..copilot.mission import Copilot\n", encoding="utf-8")
    try:
        with pytest.raises(AssertionError, match="planning imports osmag_copilot.copilot"):
            test_imports_only_go_down()
    finally:
        fake.unlink()


def test_scripts_only_start_node_classes():
    for script in (ROOT / "scripts").iterdir():
        text = script.read_text(encoding="utf-8")
        assert text.startswith("#!/usr/bin/python3\n"), script
        assert "sys.path" not in text and "noqa" not in text, script
        code = [ln for ln in text.splitlines()[1:] if ln.strip() and
                not ln.startswith(('"""', "import sys"))]
        assert len(code) <= 3 and any(ln.startswith("from osmag_copilot.") for ln in code), \
            script


def test_public_api_names_what_a_user_needs():
    import osmag_copilot as oc
    for name in ("load", "OsmAgMap", "PassagePlanner", "PlanRequest", "Settings",
                 "build_copilot", "build_planner", "Copilot", "Executor", "MissionResult",
                 "parse_message"):
        assert name in oc.__all__ and hasattr(oc, name), name
    assert sorted(oc.__all__) == oc.__all__


def test_the_readme_example_runs(monkeypatch, capsys):
    """The README's Python API example, as written there."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(ROOT)
    exec(compile(code, "README.md", "exec"), {})
    assert capsys.readouterr().out.strip().splitlines()[-1].startswith("True SBa-F1-01")
