"""Figures take a SimulationResult (or its Frame) and an optional axes, and return the Figure."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from searchopt import plots
from searchopt.config import load_scenario
from searchopt.resources import scenario_path
from searchopt.simulation import simulate


def test_snapshot_at_a_mid_mission_time_and_into_given_axes(tmp_path) -> None:  # type: ignore[no-untyped-def]
    sc = load_scenario(scenario_path("small"))
    res = simulate(sc, seed=1, snapshot_at=120.0)
    fr = res.frame
    assert fr is not None and fr.t == 120.0  # the first epoch at or after the asked time
    assert fr.agents.shape == (sc.uav.agents, 2) and len(fr.particles) == len(fr.w_part)
    fig = plots.snapshot(res)
    assert isinstance(fig, Figure)
    own = Figure()
    ax = own.add_subplot()
    assert plots.snapshot(fr, ax=ax) is own
    assert plots.cdp_plot(res, ax=own.add_subplot()) is own
    plots.save(plots.cdp_plot(res), tmp_path / "c.png")
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"
    end = simulate(sc, seed=1)
    assert end.frame is not None and end.frame.t == end.cdp_t[-1]
    np.testing.assert_array_equal(end.cdp, res.cdp)  # the frame's instant changes nothing else
