"""Instance and plan files: strict schemas, one-line errors with the JSON path (issue 7, part 1)."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from searchopt import schema
from searchopt.cli import main
from searchopt.config import InputError
from searchopt.plan import Plan
from searchopt.problem import HorizonProblem

from .conftest import make_problem
from .hostile import (
    BASE,
    ROOT,
    hostile_cases,
    plan_mutations,
    run_case,
    run_cli,
    verdict,
)

INST = ROOT / "models" / "instances"


def base_doc() -> dict[str, Any]:
    return json.loads(BASE.read_text())


def mutate(doc: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    """doc with the dotted path (``agents.1.position``) set to value (``DEL``: removed)."""
    d = copy.deepcopy(doc)
    keys = [int(k) if k.lstrip("-").isdigit() else k for k in path.split(".")]
    node = d
    for k in keys[:-1]:
        node = node[k]
    if value == "DEL":
        del node[keys[-1]]
    else:
        node[keys[-1]] = value
    return d


# (mutation path, value, expected JSON path in the error, a word of the reason). Every instance
# case named in issue 7, then the ones a careful reader adds.
NAN, INF = float("nan"), float("inf")
PROBLEM_CASES = [
    ("horizon", 0, "horizon", "greater than or equal to 1"),
    ("horizon", -1, "horizon", "greater than or equal to 1"),
    ("horizon", INF, "horizon", "valid integer"),  # 1e400 in the file
    ("horizon", "2", "horizon", "valid integer"),
    ("horizon", 2.7, "horizon", "valid integer"),
    ("horizon", 2.0, "horizon", "valid integer"),
    ("horizon", True, "horizon", "valid integer"),
    ("horizon", 40, "horizon", "paths"),  # the candidate-path count explodes: refused by estimate
    ("speed_km_s", 0, "speed_km_s", "greater than 0"),
    ("speed_km_s", -0.05, "speed_km_s", "greater than 0"),
    ("speed_km_s", NAN, "speed_km_s", "finite"),
    ("speed_km_s", INF, "speed_km_s", "finite"),
    ("sensor.period_s", 0, "sensor.period_s", "greater than 0"),
    ("sensor.period_s", -15, "sensor.period_s", "greater than 0"),
    ("sensor.period_s", NAN, "sensor.period_s", "finite"),
    ("sensor.period_s", 1e12, "sensor.period_s", "no measurement epoch"),
    ("sensor.period_s", 1e-6, "sensor.period_s", "epochs"),
    ("grid.cell_km", 0, "grid.cell_km", "greater than 0"),
    ("grid.cell_km", 1e-9, "grid.cell_km", "cells"),
    ("grid.width_km", 1e12, "grid.cell_km", "cells"),  # 1.16 TiB never allocated
    ("agents.1.position", [1.0, 1.0, 1.0], "agents[1].position", "at most 2 items"),
    ("agents.1.position", [NAN, 1.0], "agents[1].position[0]", "finite"),
    ("agents.1.position", [50.0, 1.0], "agents[1].position", "outside the region"),
    ("agents.0.committed", [], "agents[0].committed", "at least 1 item"),
    ("agents.0.committed", [999], "agents[0].committed[0]", "not an active vertex"),
    ("agents.0.committed", [1.0], "agents[0].committed[0]", "valid integer"),
    ("agents.0.previous", 999, "agents[0].previous", "not in graph.positions"),
    ("agents.0.last_aim", [-5.0, 1.0], "agents[0].last_aim", "outside the region"),
    ("agents.0.zz", 1, "agents[0].zz", "unknown key"),
    ("agents", [], "agents", "at least 1 item"),
    ("sensor.p_detect", -0.5, "sensor.p_detect", "greater than 0"),
    ("sensor.p_detect", 1.5, "sensor.p_detect", "less than or equal to 1"),
    ("sensor.r_fov_km", -0.5, "sensor.r_fov_km", "greater than 0"),
    ("sensor.r_fov_km", 5.0, "sensor.r_fov_km", "FOV lies inside FOR"),
    ("sensor.range_falloff", 1.0, "sensor.range_falloff", "less than 1"),
    ("sensor.slew_km", 0, "sensor.slew_km", "greater than 0"),
    ("sensor.zz", 1, "sensor.zz", "unknown key"),
    ("cells.index.0", -1, "cells.index[0]", "greater than or equal to 0"),
    ("cells.index.0", 10**6, "cells.index[0]", "not in the grid"),
    ("cells.index.0", "3", "cells.index[0]", "valid integer"),
    ("cells.weight.0", -0.1, "cells.weight[0]", "greater than or equal to 0"),
    ("cells.weight.0", NAN, "cells.weight[0]", "finite"),
    ("cells.weight.0", 5.0, "cells.weight", "total mass"),
    ("cells.weight", [], "cells.weight", "entries"),
    ("particles.weight.0", -1.0, "particles.weight[0]", "greater than or equal to 0"),
    ("particles.track", [0], "particles.track", "entries"),
    ("particles.track.0", 0.5, "particles.track[0]", "valid integer"),
    ("particles.position.0.0", [1.0], "particles.position[0][0][1]", "Field required"),
    ("particles.position.1.0", [99.0, 1.0], "particles.position[1][0]", "outside the region"),
    ("fixed_looks.epoch.0", 999, "fixed_looks.epoch[0]", "beyond the predicted epochs"),
    ("fixed_looks.epoch.0", -1, "fixed_looks.epoch[0]", "greater than or equal to 0"),
    ("fixed_looks.p_d.0", 1.5, "fixed_looks.p_d[0]", "less than or equal to 1"),
    ("fixed_looks.aim", [], "fixed_looks", "entries"),
    ("graph.edges.0", [0, 0], "graph.edges[0]", "itself"),
    ("graph.edges.0", [0, 99], "graph.edges[0]", "not in graph.positions"),
    ("graph.active", [True], "graph.active", "entries"),
    ("graph.active.0", 1, "graph.active[0]", "valid boolean"),
    ("graph.positions.0", [-3.0, 1.0], "graph.positions[0]", "outside the region"),
    ("objective", "max", "objective", "'rate' or 'reward'"),
    ("format", "x", "format", "not a searchopt.horizon-problem"),
    ("version", 2, "version", "unsupported version"),
    ("version", "1", "version", "unsupported version"),
    ("grid", "DEL", "grid", "Field required"),
    ("zz", {}, "zz", "unknown key"),
    ("t0_s", -1.0, "t0_s", "greater than or equal to 0"),
    ("derived.candidate_paths.0", [[0, 1]], "derived.candidate_paths[0]", "disagrees"),
    ("derived.route_epochs.0.0", [0, 7], "derived.route_epochs[0][0]", "disagrees"),
]


@pytest.mark.parametrize(("path", "value", "where", "why"), PROBLEM_CASES)
def test_problem_mutation_is_refused_with_its_json_path(
    path: str, value: Any, where: str, why: str
) -> None:
    doc = mutate(base_doc(), path, value)
    with pytest.raises(schema.SchemaError) as e:
        HorizonProblem.from_dict(doc, file="inst.json")
    assert e.value.file == "inst.json"
    assert e.value.field == where, str(e.value)
    assert why in e.value.reason, str(e.value)
    assert "\n" not in str(e.value)


def test_particles_for_one_epoch_only() -> None:
    doc = base_doc()
    doc["particles"]["position"] = doc["particles"]["position"][:1]
    with pytest.raises(schema.SchemaError, match=r"particles\.position: predicted for 1 epochs"):
        HorizonProblem.from_dict(doc, file="inst.json")


def test_duplicated_cell_indices_are_refused() -> None:
    doc = base_doc()
    i = doc["cells"]["index"]
    doc["cells"]["index"] = [i[0], i[0], *i[2:]]
    with pytest.raises(schema.SchemaError) as e:
        HorizonProblem.from_dict(doc, file="inst.json")
    assert e.value.field == "cells.index[1]" and "appears twice" in e.value.reason


def test_deep_nesting_and_bad_json_are_one_line() -> None:
    for text, why in [
        ("[" * 100_000 + "]" * 100_000, "nested too deeply"),
        ('{"format": ', "invalid JSON"),
    ]:
        with pytest.raises(schema.SchemaError, match=why):
            schema.parse_json(text, "x.json")


def test_file_size_is_capped_before_reading(tmp_path: Path) -> None:
    from searchopt.limits import Limits

    f = tmp_path / "big.json"
    f.write_text(" " * 2000 + "{}")
    with pytest.raises(schema.SchemaError, match="2,002 bytes, more than the limit of 1,000"):
        schema.read_json(f, Limits(max_file_bytes=1000))
    assert schema.read_json(f, None) == {}


# ---- the library and round trips ----------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(p.stem for p in INST.glob("*.json")))
def test_library_instances_validate_and_round_trip(name: str) -> None:
    pr = HorizonProblem.load(INST / f"{name}.json")
    again = HorizonProblem.from_dict(json.loads(json.dumps(pr.to_dict())))
    assert np.array_equal(again.part_pos, pr.part_pos)
    assert np.array_equal(again.cell_w, pr.cell_w)
    assert again.to_dict() == pr.to_dict()


def test_generated_problem_round_trips_and_no_particles_is_padded() -> None:
    pr = make_problem(3, n_agents=2, n_fixed=2, slew=1.0, last_aim=True)
    again = HorizonProblem.from_dict(json.loads(json.dumps(pr.to_dict())))
    assert again.to_dict() == pr.to_dict()
    d = pr.to_dict()
    d["particles"] = {"weight": [], "track": [], "position": []}
    d["fixed_looks"] = {"epoch": [], "aim": [], "p_d": []}
    del d["derived"]
    # the cell weights alone still sum to < 1; no particle epochs are needed for them
    bare = HorizonProblem.from_dict(d)
    assert bare.n_epochs == bare.required_epochs and bare.part_pos.shape[1] == 0


def test_schema_error_is_an_input_error_and_a_value_error() -> None:
    with pytest.raises(InputError):
        HorizonProblem.from_dict({"format": "x"})
    with pytest.raises(ValueError, match="format"):
        Plan.from_dict({"format": "x"})


# ---- plans --------------------------------------------------------------------------------------
def base_plan() -> dict[str, Any]:
    return {
        "format": "searchopt.plan",
        "version": 1,
        "agents": [{"path": [1, 2], "aims": [[1.0, 1.0], None, [2.0, 2.5]]}],
    }


PLAN_CASES = [
    ("agents.0.path", [4.9, 1.9], "agents[0].path[0]", "valid integer"),
    ("agents.0.path", ["1", 2], "agents[0].path[0]", "valid integer"),
    ("agents.0.path", [-1, 2], "agents[0].path[0]", "greater than or equal to 0"),
    ("agents.0.path", [], "agents[0].path", "at least 1 item"),
    ("agents.0.aims.0", [1.0], "agents[0].aims[0][1]", "Field required"),
    ("agents.0.aims.0", [NAN, 1.0], "agents[0].aims[0][0]", "finite"),
    ("agents.0.aims.0", ["1", 1.0], "agents[0].aims[0][0]", "valid number"),
    ("agents.0.aims", None, "agents[0].aims", "valid list"),
    ("agents.0.zz", 1, "agents[0].zz", "unknown key"),
    ("agents", [], "agents", "at least 1 item"),
    ("zz", 1, "zz", "unknown key"),
    ("format", "searchopt.horizon-problem", "format", "not a searchopt.plan"),
    ("version", 1.0, "version", "unsupported version"),
]


@pytest.mark.parametrize(("path", "value", "where", "why"), PLAN_CASES)
def test_plan_mutation_is_refused_with_its_json_path(
    path: str, value: Any, where: str, why: str
) -> None:
    with pytest.raises(schema.SchemaError) as e:
        Plan.from_doc(mutate(base_plan(), path, value), "plan.json")
    assert (e.value.file, e.value.field) == ("plan.json", where), str(e.value)
    assert why in e.value.reason, str(e.value)


def test_valid_plan_reads() -> None:
    p = Plan.from_dict(base_plan())
    assert p.agents[0].path == (1, 2) and p.agents[0].aims == ((1.0, 1.0), None, (2.0, 2.5))


# ---- the published JSON Schema files ------------------------------------------------------------
def test_committed_json_schemas_are_current() -> None:
    """`python -m searchopt.schema models/schema` regenerates them; they must match."""
    for name, text in schema.json_schemas().items():
        committed = (ROOT / "models" / "schema" / name).read_text(encoding="utf-8")
        assert committed == text, f"models/schema/{name} is stale: rerun the command"


def test_json_schema_agrees_with_the_models_on_an_instance() -> None:
    s = json.loads((ROOT / "models" / "schema" / "horizon-problem.schema.json").read_text())
    assert s["additionalProperties"] is False
    assert set(s["required"]) <= set(base_doc())
    assert s["properties"]["horizon"] == {"minimum": 1, "title": "Horizon", "type": "integer"}


# ---- through the CLI: the fault is reported against the right file ------------------------------
def test_instance_fault_is_blamed_on_the_instance_not_the_plan(tmp_path: Path) -> None:
    plan = tmp_path / "plan.json"
    assert main(["solve", str(BASE), "--solver", "coupled", "--out", str(plan)]) == 0
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(mutate(base_doc(), "sensor.p_detect", -0.5)))
    code, out, err = run_cli(["evaluate", str(bad), str(plan)])
    assert code == 2 and err.startswith(f"searchopt: error: {bad}: sensor.p_detect: ")
    assert verdict(code, out, err, str(bad)) == "refused"


def test_hostile_instances_through_the_cli(tmp_path: Path) -> None:
    """The hostile run (tests/hostile.py) with `solve --solver coupled` and `evaluate`: every
    case is refused with one line naming the instance, or accepted with a sane result."""
    plan = tmp_path / "plan.json"
    assert main(["solve", str(BASE), "--solver", "coupled", "--out", str(plan)]) == 0
    # a third of the full run (python tests/hostile.py runs all and milp too)
    cases = hostile_cases(base_doc())[::3]
    assert len(cases) >= 154
    bad: list[str] = []
    kinds = {"refused": 0, "accepted": 0}
    for k, (case, text) in enumerate(cases):
        f = tmp_path / f"c{k}.json"
        f.write_text(text)
        for label, v in run_case(f, plan, ("coupled",)):
            if v in kinds:
                kinds[v] += 1
            else:
                bad.append(f"{case} {label}: {v}")
    assert not bad, "\n".join(bad[:20])
    assert kinds["refused"] > kinds["accepted"] > 0


def test_hostile_plans_through_evaluate(tmp_path: Path) -> None:
    plan = tmp_path / "plan.json"
    assert main(["solve", str(BASE), "--solver", "coupled", "--out", str(plan)]) == 0
    doc = json.loads(plan.read_text())
    bad = []
    for k, (case, text) in enumerate(plan_mutations(doc)):
        f = tmp_path / f"p{k}.json"
        f.write_text(text)
        v = verdict(*run_cli(["evaluate", str(BASE), str(f), "--json"]), blame=str(f))
        if v not in ("refused", "accepted"):
            bad.append(f"{case}: {v}")
    assert not bad, "\n".join(bad[:20])
