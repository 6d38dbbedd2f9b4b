"""Bounded resources: estimates before anything is built, refusals with the estimate (issue 7)."""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import pytest

from searchopt import limits, schema
from searchopt.cli import main
from searchopt.looks import build_looks
from searchopt.models.jointmodel import build_model
from searchopt.problem import HorizonProblem

from .conftest import make_problem
from .hostile import BASE, ROOT

SMALL = ROOT / "experiments" / "scenarios" / "small.toml"
INST = ROOT / "models" / "instances"


@pytest.mark.parametrize("horizon", [1, 2, 3, 5])
@pytest.mark.parametrize("n_agents", [1, 2, 3])
def test_path_count_is_the_number_of_enumerated_candidate_paths(
    horizon: int, n_agents: int
) -> None:
    pr = make_problem(horizon, n_agents=n_agents, horizon=horizon)
    for a, ag in enumerate(pr.agents):
        prev = ag.committed[-2] if len(ag.committed) > 1 else ag.previous
        n, nodes = limits.count_paths(
            len(pr.graph.positions), pr.graph.edges, ag.committed[-1], prev, horizon
        )
        assert n == len(pr.candidate_paths(a))
        assert nodes == len(pr.nodes(a)) - 1  # every node but the committed root


@pytest.mark.parametrize("name", sorted(p.stem for p in INST.glob("*.json")))
def test_estimates_bound_the_built_sizes_of_the_library(name: str) -> None:
    d = json.loads((INST / f"{name}.json").read_text())
    est = limits.estimate_problem(schema.ProblemDoc.model_validate(d))
    pr = HorizonProblem.from_dict(d)
    lt = build_looks(pr)
    md = build_model(pr, lt)
    assert est.paths == max(len(pr.routes(a)) for a in range(pr.n_agents))
    assert est.cells == pr.n_cells
    assert est.route_epochs >= max(len(r.epochs) for a in range(pr.n_agents) for r in pr.routes(a))
    # upper-ish: never below the real size, not absurdly above it
    assert len(lt.cov_el) <= est.look_entries <= 50 * max(len(lt.cov_el), 1)
    assert len(md.rows) <= est.model_rows <= 100 * max(len(md.rows), 1)
    DEFAULT = limits.DEFAULT
    DEFAULT.check(est)  # the library is well inside the limits


def test_limit_is_refused_with_the_estimate_and_lifted_with_none() -> None:
    d = json.loads(BASE.read_text())
    tight = limits.Limits(max_paths=1)
    with pytest.raises(schema.SchemaError) as e:
        HorizonProblem.from_dict(d, file="f.json", limits=tight)
    assert e.value.field == "horizon"
    assert "2 paths, more than the limit of 1 (--no-limits to override)" in e.value.reason
    assert HorizonProblem.from_dict(d, file="f.json", limits=None).horizon == d["horizon"]


def _scenario(tmp: Path, **subs: str) -> Path:
    """small.toml with `key = value` lines replaced (key may be `section.key`)."""
    text = SMALL.read_text()
    for key, value in subs.items():
        sec, _, k = key.rpartition("__")
        pat = re.compile(rf"^({k}\s*=\s*)[^\n#]*", re.M)
        if sec:
            head = text.index(f"[{sec}]")
            end = text.find("\n[", head + 1)
            end = len(text) if end < 0 else end
            part = pat.sub(rf"\g<1>{value}", text[head:end], count=1)
            if part == text[head:end]:
                part = part.replace(f"[{sec}]", f"[{sec}]\n{k} = {value}", 1)
            text = text[:head] + part + text[end:]
    f = tmp / "sc.toml"
    f.write_text(text)
    return f


SCENARIO_CASES = [
    ({"mission__duration_s": "1e12"}, "mission.duration_s", "epochs"),
    ({"mission__duration_s": "1e7"}, "mission.duration_s", "epochs"),
    ({"sensor__period_s": "1e12"}, "sensor.period_s", "more than the region's side"),
    ({"sensor__period_s": "0.01"}, "sensor.period_s", "epochs"),
    ({"sensor__period_s": "1e-6"}, "mission.duration_s", "epochs"),
    ({"region__width_km": "3000.0", "region__height_km": "3000.0"}, "region", "cells"),
    ({"sensor__fov_diameter_km": "0.005"}, "sensor.fov_diameter_km", "cells"),
    ({"planner__horizon": "40"}, "planner.horizon", "less than or equal to 6"),
]


@pytest.mark.parametrize(("subs", "field", "why"), SCENARIO_CASES)
@pytest.mark.parametrize("command", ["simulate", "instance"])
def test_scenario_beyond_the_limits_ends_at_once_with_exit_2(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    subs: dict,
    field: str,
    why: str,
    command: str,
) -> None:
    sc = _scenario(tmp_path, **subs)
    argv = [command, str(sc)] + (
        ["--out", str(tmp_path / "o.json")] if command == "instance" else []
    )
    t0 = time.perf_counter()
    code = main(argv)
    took = time.perf_counter() - t0
    err = capsys.readouterr().err
    assert code == 2, err
    line = err.strip()
    assert "\n" not in line and line.startswith(f"searchopt: error: {sc}: {field}: "), line
    assert why in line
    assert took < 5.0  # refused from the estimate: nothing was built (inflated by shared load)
    assert not (tmp_path / "o.json").exists()


def test_horizon_40_instance_is_refused_by_the_path_count(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    d = json.loads(BASE.read_text())
    d["horizon"] = 40
    del d["derived"]
    f = tmp_path / "h40.json"
    f.write_text(json.dumps(d))
    t0 = time.perf_counter()
    assert main(["solve", str(f), "--solver", "coupled"]) == 2
    assert time.perf_counter() - t0 < 5.0
    err = capsys.readouterr().err
    assert f"{f}: horizon: horizon 40 gives agents[" in err and "paths, more than the limit" in err


def test_no_limits_flag_anywhere_on_the_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(BASE), "--solver", "coupled", "--no-limits", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["solver"] == "coupled"


def test_hostile_scenario_values_through_instance(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Every number of small.toml set to 1e12, 1e-6, 1e300, 0, -1, nan, inf or 3000: `instance`
    ends promptly with exit 2 and one line, or writes an instance our own schema accepts."""
    lines = SMALL.read_text().splitlines()
    n_ok = n_bad = 0
    for i, line in enumerate(lines):
        m = re.match(r"^(\w+)\s*=\s*([-0-9.e]+)\s*(#.*)?$", line)
        if not m:
            continue
        for val in ("1e12", "1e-6", "1e300", "0", "-1", "nan", "inf", "3000"):
            sc, out = tmp_path / f"s{i}-{val}.toml", tmp_path / "o.json"
            sc.write_text("\n".join([*lines[:i], f"{m.group(1)} = {val}", *lines[i + 1 :]]))
            t0 = time.perf_counter()
            code = main(["instance", str(sc), "--out", str(out)])
            took = time.perf_counter() - t0
            cap = capsys.readouterr()
            assert took < 20.0, (m.group(1), val, took)
            if code == 2:
                n_bad += 1
                assert cap.err.count("\n") == 1 and cap.err.startswith(f"searchopt: error: {sc}: ")
            else:
                n_ok += 1
                assert code == 0, (m.group(1), val, cap.err)
                HorizonProblem.load(out)  # the writer's output passes the reader's schema
                out.unlink()
    assert n_bad > n_ok > 0
