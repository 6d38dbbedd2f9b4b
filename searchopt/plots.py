"""Figures of a simulated run: the search display (paper Figure 3) and the CDP curve.

Matplotlib's object API with the Agg canvas is used directly, so importing this module never
selects or opens a display backend.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

if TYPE_CHECKING:
    from .simulation import Agent, Simulator

Array = np.ndarray
DPI = 150
# Particles whose weight fell below this fraction of the heaviest one are not drawn (Figure 3).
PARTICLE_FRACTION = 0.25


def _figure(w: float, h: float) -> Figure:
    fig = Figure(figsize=(w, h), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: str | Path) -> None:
    fig.savefig(str(path), format="png", dpi=DPI)


def _immediate(sim: Simulator, ag: Agent) -> tuple[Array, Array]:
    """Waypoints still ahead (V, 2) and the aims scheduled on the edge being flown (L, 2)."""
    pts = np.asarray(ag.route_pts, float).reshape(-1, 2)
    if len(pts) < 2 or ag.plan is None:
        way = sim.graph.positions[list(ag.committed)]
        return np.asarray(way, float).reshape(-1, 2), np.zeros((0, 2))
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    nxt = int(np.searchsorted(cum, ag.flown + 1e-9, side="right"))
    nxt = min(nxt, len(pts) - 1)
    step = sim.sc.uav.speed_km_s * sim.sensor.period
    j0 = max(sim.k - ag.plan_k, 0)
    aims = [
        q
        for j, q in enumerate(ag.plan.aims)
        if j >= j0 and q is not None and j * step < cum[nxt] - 1e-9
    ]
    return pts[nxt:], np.asarray(aims, float).reshape(-1, 2)


def snapshot(sim: Simulator, path: str | Path) -> None:
    """The search display at the simulator's current instant, written as a PNG (Figure 3).

    Belief grid as an image, particles as black dots (light ones hidden), graph G_k, agents as
    solid circles, waypoints as diamonds joined by dashed lines, open circles for the FOV
    footprints of the tasks scheduled on the immediate edge, each agent's FOR, the truth target.
    """
    b, g, sc = sim.belief, sim.graph, sim.sc
    w, h = sc.region.width_km, sc.region.height_km
    fig = _figure(8.0, 7.0)
    ax = fig.add_subplot()
    img = np.asarray(b.w_grid, float).reshape(b.grid.ny, b.grid.nx)
    # the cells tile R exactly; vmax above the maximum keeps unsearched cells mid-blue
    im = ax.imshow(
        img,
        origin="lower",
        extent=(0, b.grid.width, 0, b.grid.height),
        cmap="Blues",
        vmin=0.0,
        vmax=1.6 * max(float(img.max()), 0.05 / b.grid.n),
        interpolation="nearest",
        zorder=0,
    )
    fig.colorbar(im, ax=ax, shrink=0.85, pad=0.02, label="grid cell probability")

    # graph G_k
    act = np.asarray(g.active, bool)
    if len(g.edges):
        seg = g.positions[np.asarray(g.edges)]
        for (x0, y0), (x1, y1) in seg:
            ax.plot([x0, x1], [y0, y1], color="0.55", lw=0.6, zorder=1)
    ax.scatter(g.positions[act, 0], g.positions[act, 1], s=9, color="0.4", zorder=2)

    # particles above the display threshold
    if len(b.w_part):
        show = b.w_part >= PARTICLE_FRACTION * float(b.w_part.max())
        ax.scatter(b.pos[show, 0], b.pos[show, 1], s=2.5, color="black", lw=0, zorder=3)

    colours = [f"C{i}" for i in range(10)]
    r_for, r_fov = sc.r_for, sc.r_fov
    handles: list[Line2D] = []
    for j, ag in enumerate(sim.agents):
        c = colours[(j + 1) % len(colours)]
        handles.append(
            Line2D([], [], marker="o", ls="", color=c, mec="black", ms=8, label=f"UAV {j + 1}")
        )
        way, aims = _immediate(sim, ag)
        p = np.asarray(ag.position, float)
        line = np.vstack([p[None], way])
        ax.plot(line[:, 0], line[:, 1], ls="--", lw=1.3, color=c, zorder=4)
        ax.scatter(
            way[:, 0], way[:, 1], marker="D", s=36, color=c, edgecolor="black", lw=0.6, zorder=5
        )
        for q in aims:
            ax.add_patch(Circle(tuple(q), r_fov, fill=False, ec=c, lw=1.2, zorder=6))
        ax.add_patch(Circle(tuple(p), r_for, fill=False, ec=c, lw=1.0, ls=":", zorder=4))
        ax.scatter([p[0]], [p[1]], s=90, color=c, edgecolor="black", lw=0.8, zorder=7)
        ax.annotate(
            str(j + 1),
            (float(p[0]), float(p[1])),
            xytext=(6, 6),
            textcoords="offset points",
            fontsize=8,
            color="black",
            zorder=8,
        )

    t = sim.cdp[-1][0] if sim.cdp else sim.k * sim.sensor.period
    ax.scatter(
        [sim.truth[0]],
        [sim.truth[1]],
        marker="*",
        s=220,
        color="gold",
        edgecolor="black",
        lw=0.8,
        zorder=9,
    )
    detected = f", detected at T* = {sim.t_detect:.0f} s" if sim.t_detect is not None else ""
    ax.set_title(
        f"{sc.name}: {sim.spec.name}, M = {sim.m}  |  t = {t:.0f} s, "
        f"CDP = {sim.belief.cdp:.3f}{detected}",
        fontsize=10,
    )
    ax.set_xlim(0, w)
    ax.set_ylim(0, h)
    ax.set_aspect("equal")
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    k = "0.25"
    handles += [
        Line2D([], [], marker="D", ls="--", color=k, mec="black", ms=5, label="waypoints"),
        Line2D(
            [], [], marker="o", ls="", mfc="none", mec=k, ms=8, label="FOV tasks (immediate edge)"
        ),
        Line2D([], [], ls=":", color=k, label="FOR"),
        Line2D(
            [],
            [],
            marker="o",
            ls="",
            color="black",
            ms=2.5,
            label=f"particles (w \u2265 {PARTICLE_FRACTION:.0%} of max)",
        ),
        Line2D(
            [],
            [],
            marker="o",
            ls="-",
            color="0.55",
            mfc="0.4",
            mec="0.4",
            ms=3,
            lw=0.6,
            label="graph $G_k$",
        ),
        Line2D([], [], marker="*", ls="", color="gold", mec="black", ms=12, label="target"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8, frameon=False)
    _save(fig, path)


def _series(sim_or_series: Any) -> Array:
    return np.asarray(getattr(sim_or_series, "cdp", sim_or_series), float).reshape(-1, 2)


def cdp_plot(
    sim_or_series: Simulator | Sequence[tuple[float, float]],
    path: str | Path,
    t_detect: float | None = None,
) -> None:
    """CDP against mission time (a simulator's ``.cdp`` or (t_s, cdp) pairs), T* marked."""
    s = _series(sim_or_series)
    fig = _figure(7.0, 4.2)
    ax = fig.add_subplot()
    # entry (t + T, c) is the CDP after the look taken during [t, t + T): steps-pre puts each
    # rise at the look's start, so a detection's jump sits on T*
    ax.plot(s[:, 0], s[:, 1], color="C0", lw=1.8, drawstyle="steps-pre", label="CDP")
    if t_detect is not None:
        ax.axvline(t_detect, color="C3", ls="--", lw=1.2, label=f"$T^*$ = {t_detect:.0f} s")
    ax.set_xlim(0, max(float(s[:, 0].max()) if len(s) else 1.0, 1.0))
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("cumulative detection probability")
    spec, m = getattr(sim_or_series, "spec", None), getattr(sim_or_series, "m", None)
    ax.set_title(
        "CDP vs time" + (f" ({spec.name}, M = {m})" if spec is not None else ""), fontsize=10
    )
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    _save(fig, path)
