"""``searchopt report STORE --out DIR``: report.md and one self-contained report.html.

The report holds the sections the store's kind allows (computed in :mod:`.analysis`,
:mod:`.mission`, :mod:`.gaps` and :mod:`.comparison`): paper Tables 1-2 with 95% CIs and
Kaplan-Meier restricted means, CDP(t) curves, the calibration of the belief (mission); optimality
gaps and their parts (gap); the solver comparison (gap, solvers); and provenance. Plots are PNGs,
written beside report.md and embedded in report.html as base64, so the HTML opens with no network
and references no URL.
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from ..config import InputError
from .export import load


@dataclass
class Figure:
    name: str  # file stem
    png: bytes
    caption: str


@dataclass
class Section:
    title: str
    blocks: list[Any] = field(default_factory=list)  # str (paragraph) | DataFrame | Figure | Code


@dataclass
class Code:
    text: str
    lang: str = ""


# ---- cell formatting ---------------------------------------------------------------------------
def _cell(v: Any) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e6):
            return f"{v:.3e}"
        return f"{v:.4g}" if abs(v) < 100 else f"{v:.0f}"
    return str(v)


def md_table(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        out.append("| " + " | ".join(_cell(v).replace("|", "\\|") for v in row) + " |")
    return "\n".join(out)


def html_table(df: pd.DataFrame) -> str:
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in df.columns)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(_cell(v))}</td>" for v in row) + "</tr>"
        for row in df.itertuples(index=False)
    )
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


# ---- rendering ---------------------------------------------------------------------------------
_TEMPLATE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{{ title|e }}</title>
<style>
body { font-family: sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem;
       color: #222; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.85rem; }
th, td { border: 1px solid #bbb; padding: 0.2rem 0.45rem; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
figure { margin: 1rem 0; } figcaption { font-size: 0.85rem; color: #555; }
img { max-width: 100%; } pre { background: #f6f6f6; padding: 0.6rem; overflow-x: auto;
font-size: 0.8rem; } nav li { display: inline; margin-right: 1rem; }
</style></head><body>
<h1>{{ title|e }}</h1>
<nav><ul>{% for s in sections %}<li><a href="#s{{ loop.index }}">{{ s.title|e }}</a></li>
{% endfor %}</ul></nav>
{% for s in sections %}<section id="s{{ loop.index }}"><h2>{{ s.title|e }}</h2>
{% for b in s.blocks %}{{ b }}
{% endfor %}</section>
{% endfor %}</body></html>
"""


def _html_block(b: Any) -> str:
    if isinstance(b, pd.DataFrame):
        return html_table(b)
    if isinstance(b, Figure):
        data = base64.b64encode(b.png).decode()
        return (
            f'<figure><img alt="{html.escape(b.name)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{html.escape(b.caption)}</figcaption></figure>"
        )
    if isinstance(b, Code):
        return f"<pre>{html.escape(b.text)}</pre>"
    return f"<p>{html.escape(str(b))}</p>"


def _md_block(b: Any) -> str:
    if isinstance(b, pd.DataFrame):
        return md_table(b)
    if isinstance(b, Figure):
        return f"![{b.caption}](plots/{b.name}.png)\n\n*{b.caption}*"
    if isinstance(b, Code):
        return f"```{b.lang}\n{b.text.rstrip()}\n```"
    return str(b)


def render(title: str, sections: list[Section]) -> tuple[str, str]:
    """(markdown, html) of the sections."""
    import jinja2

    md = [f"# {title}", ""]
    for s in sections:
        md += [f"## {s.title}", ""]
        for b in s.blocks:
            md += [_md_block(b), ""]
    env = jinja2.Environment(autoescape=False)
    doc = env.from_string(_TEMPLATE).render(
        title=title,
        sections=[
            {"title": s.title, "blocks": [_html_block(b) for b in s.blocks]} for s in sections
        ],
    )
    return "\n".join(md), doc


def _atomic(path: Path, write: Callable[[str], object]) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def build(tables: dict[str, pd.DataFrame]) -> tuple[str, list[Section]]:
    """The report's title and sections from the store's tables."""
    from . import analysis, comparison, gaps, mission, pairs

    meta = dict(zip(tables["meta"]["key"], tables["meta"]["value"], strict=True))
    kind = meta.get("kind", "?")
    title = f"Experiment report: {meta.get('spec_name', '?')} ({kind})"
    sections: list[Section] = [analysis.overview(tables, meta)]
    extra: Section | None = None  # the paired comparisons (pairs.py), where the store has them
    if kind == "mission":
        sections += mission.mission_sections(tables)
        extra = pairs.mission_pairs(tables)
    elif kind == "gap":
        sections += gaps.gap_sections(tables)
        extra = pairs.gap_run_section(tables)
    elif kind == "solvers":
        sections += comparison.solver_sections(tables)
    if extra is not None:
        sections.append(extra)
    sections.append(analysis.provenance(tables, meta))
    return title, sections


def _bytes_writer(data: bytes) -> Callable[[str], object]:
    return lambda tmp: Path(tmp).write_bytes(data)


def write_report(store: str | Path, out_dir: str | Path) -> tuple[Path, Path]:
    tables = load(store)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(out, "--out", "exists and is not a directory")
    title, sections = build(tables)
    md, doc = render(title, sections)
    (out / "plots").mkdir(parents=True, exist_ok=True)
    for s in sections:
        for b in s.blocks:
            if isinstance(b, Figure):
                _atomic(out / "plots" / f"{b.name}.png", _bytes_writer(b.png))
    _atomic(out / "report.md", lambda t: Path(t).write_text(md, encoding="utf-8"))
    _atomic(out / "report.html", lambda t: Path(t).write_text(doc, encoding="utf-8"))
    return out / "report.md", out / "report.html"


def spec_block(meta: dict[str, str]) -> Code:
    return Code(meta.get("spec_text", ""), "toml")


def runs_table(meta: dict[str, str]) -> pd.DataFrame:
    runs = json.loads(meta.get("runs", "[]"))
    return pd.DataFrame(
        [
            {
                "run": i + 1,
                "executor": r.get("executor"),
                "workers": r.get("workers"),
                "tasks run": r.get("tasks_run"),
                "failed": r.get("failed"),
                "wall s": r.get("wall_s"),
                "git commit": str(r.get("git_commit", ""))[:12],
                "machine": r.get("machine"),
            }
            for i, r in enumerate(runs)
        ]
    )
