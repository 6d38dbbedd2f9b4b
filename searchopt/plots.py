"""Figures of a simulated run: the search display (paper Figure 3) and the CDP curve.

Matplotlib's object API with the Agg canvas is used directly, so importing this module never
selects or opens a display backend.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from .simulation import Frame, SimulationResult

if TYPE_CHECKING:
    from matplotlib.axes import Axes

Array = np.ndarray
DPI = 150
# Particles whose weight fell below this fraction of the heaviest one are not drawn (Figure 3).
PARTICLE_FRACTION = 0.25


def _figure(w: float, h: float) -> Figure:
    fig = Figure(figsize=(w, h), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save(fig: Figure, path: str | Path) -> None:
    """Write a figure as PNG."""
    fig.savefig(str(path), format="png", dpi=DPI)


def _axes(ax: Axes | None, w: float, h: float) -> tuple[Figure, Axes]:
    if ax is not None:
        fig = ax.get_figure()
        assert isinstance(fig, Figure)
        return fig, ax
    fig = _figure(w, h)
    return fig, fig.add_subplot()


def snapshot(frame: Frame | SimulationResult, ax: Axes | None = None) -> Figure:
    """The search display at one instant of a run (Figure 3); returns the Figure.

    Belief grid as an image, particles as black dots (light ones hidden), graph G_k, agents as
    solid circles, waypoints as diamonds joined by dashed lines, open circles for the FOV
    footprints of the tasks scheduled on the immediate edge, each agent's FOR, the truth target.
    A :class:`SimulationResult` is drawn at its frame (``simulate(..., snapshot_at=...)``).
    """
    fr = frame.frame if isinstance(frame, SimulationResult) else frame
    if fr is None:
        raise ValueError("the result holds no frame")
    g = fr.graph
    w, h = fr.region
    fig, ax = _axes(ax, 8.0, 7.0)
    img = np.asarray(fr.w_grid, float).reshape(fr.grid_shape)
    # the cells tile R exactly; vmax above the maximum keeps unsearched cells mid-blue
    im = ax.imshow(
        img,
        origin="lower",
        extent=(0, w, 0, h),
        cmap="Blues",
        vmin=0.0,
        vmax=1.6 * max(float(img.max()), 0.05 / img.size),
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
    if len(fr.w_part):
        show = fr.w_part >= PARTICLE_FRACTION * float(fr.w_part.max())
        ax.scatter(
            fr.particles[show, 0], fr.particles[show, 1], s=2.5, color="black", lw=0, zorder=3
        )

    colours = [f"C{i}" for i in range(10)]
    r_for, r_fov = fr.r_for, fr.r_fov
    handles: list[Line2D] = []
    for j, (p, way, aims) in enumerate(zip(fr.agents, fr.waypoints, fr.aims, strict=True)):
        c = colours[(j + 1) % len(colours)]
        handles.append(
            Line2D([], [], marker="o", ls="", color=c, mec="black", ms=8, label=f"UAV {j + 1}")
        )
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

    ax.scatter(
        [fr.truth[0]],
        [fr.truth[1]],
        marker="*",
        s=220,
        color="gold",
        edgecolor="black",
        lw=0.8,
        zorder=9,
    )
    detected = f", detected at T* = {fr.t_detect:.0f} s" if fr.t_detect is not None else ""
    ax.set_title(
        f"{fr.scenario}: {fr.planner}, M = {len(fr.agents)}  |  t = {fr.t:.0f} s, "
        f"CDP = {fr.cdp:.3f}{detected}",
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
    return fig


def cdp_plot(result: SimulationResult, ax: Axes | None = None) -> Figure:
    """CDP against mission time, T* marked; returns the Figure."""
    fig, ax = _axes(ax, 7.0, 4.2)
    # entry (t + T, c) is the CDP after the look taken during [t, t + T): steps-pre puts each
    # rise at the look's start, so a detection's jump sits on T*
    ax.plot(result.cdp_t, result.cdp, color="C0", lw=1.8, drawstyle="steps-pre", label="CDP")
    t_detect = result.t_detect_s
    if t_detect is not None:
        ax.axvline(t_detect, color="C3", ls="--", lw=1.2, label=f"$T^*$ = {t_detect:.0f} s")
    ax.set_xlim(0, max(float(result.cdp_t.max()) if len(result.cdp_t) else 1.0, 1.0))
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("cumulative detection probability")
    ax.set_title(f"CDP vs time ({result.planner}, M = {result.agents})", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    return fig
