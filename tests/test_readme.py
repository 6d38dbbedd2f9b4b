"""The README's library example runs as written (issue 6: the front door)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def _library_block() -> str:
    text = README.read_text(encoding="utf-8")
    section = text.split("## Using it as a library", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1
    return blocks[0]


def test_block_uses_only_top_level_names() -> None:
    tree = ast.parse(_library_block())
    imports = [n for n in ast.walk(tree) if isinstance(n, ast.Import | ast.ImportFrom)]
    assert [(type(n).__name__, [a.name for a in n.names]) for n in imports] == [
        ("Import", ["searchopt"])
    ]
    used = {
        n.attr
        for n in ast.walk(tree)
        if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id == "so"
    }
    import searchopt

    assert used <= set(searchopt.__all__), used - set(searchopt.__all__)


def test_block_runs(capsys) -> None:  # type: ignore[no-untyped-def]
    exec(compile(_library_block(), str(README), "exec"), {})
    out = capsys.readouterr().out
    for name in ("decoupled", "coupled", "sequential-exact", "milp", "cpsat"):
        assert re.search(rf"^{name} ", out, re.M), name
    assert "HorizonProblem(" in out and "SimulationResult(" in out
    assert len(out) < 3000  # short reprs, no array dumps
