"""The sensor tasks of one chosen path (decoupled GBMPS, 3.1 step 5), as a LookTable.

The decoupled planner scores paths by FOR(P) (eq 17) and needs tasks only on the path it
chooses. :func:`path_table` builds them with the compiled loops of :mod:`._jit_tasks` when
numba is installed: the same candidates, order, coverage and P_D as
``build_looks(pr, {a: route.nodes})`` (tests/test_pathtasks.py compares both on random and
paper problems), at a few tens of microseconds instead of build_looks' fixed cost of about
half a millisecond per call. Without numba it is that build_looks call.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..looks import LookTable, _cached, _cell_discs, build_looks
from ..problem import HorizonProblem
from ..sensor import TOL, within_sq
from . import kernels

Array = np.ndarray


def path_table(pr: HorizonProblem, a: int, r: int) -> LookTable:
    """The look table of route r of agent a alone (the other nodes get no slots)."""
    if not kernels.AVAILABLE:
        return build_looks(pr, {a: pr.routes(a)[r].nodes})
    fixed = task_arguments(pr)
    tree = pr.nodes(a)
    route = pr.routes(a)[r]
    nodes = sorted(route.nodes)  # build_looks numbers slots in node order
    sizes = [len(tree[n].epochs) for n in nodes]
    if list(route.nodes) == nodes:  # a child comes after its parent: the route's own rows
        epoch = np.array(route.epochs, np.int64)  # writeable copies: the kernel's types
        uav = np.array(route.uav, float).reshape(-1, 2)
    else:
        epoch = np.array([e for n in nodes for e in tree[n].epochs], np.int64)
        uav = np.concatenate(
            [np.zeros((0, 2))]
            + [
                np.asarray(tree[n].uav[:k], float).reshape(-1, 2)
                for n, k in zip(nodes, sizes, strict=True)
            ]
        )
    slot_ptr, aims, _, cov_ptr, cov_el = kernels.compiled_tasks().path_tasks(uav, epoch, *fixed)
    if pr.sensor.constant_pd:  # p_d's np.full, without the gather it ignores
        pd = np.full(len(aims), pr.sensor.p_detect, float)
    else:
        cand_slot = np.repeat(np.arange(len(epoch)), slot_ptr[1:] - slot_ptr[:-1])
        pd = np.asarray(pr.sensor.p_d(uav[cand_slot], aims), float)
    ids = np.arange(len(epoch))
    ids.setflags(write=False)
    node_slots = list(_cached(pr, "no-slots", lambda: _no_slots(pr)))
    own = list(node_slots[a])
    at = np.cumsum([0, *sizes]).tolist()
    for i, n in enumerate(nodes):
        own[n] = ids[at[i] : at[i + 1]]
    node_slots[a] = tuple(own)
    slot_node = np.repeat(np.asarray(nodes, int), sizes)
    return LookTable(
        pr,
        np.full(len(epoch), a),
        slot_node,
        epoch,
        uav,
        slot_ptr,
        aims,
        pd,
        cov_ptr,
        cov_el,
        pr.weights,
        tuple(node_slots),
    )


def task_arguments(pr: HorizonProblem) -> tuple[Any, ...]:
    """``path_tasks``' arguments that do not depend on the path (kept with the problem)."""
    out: tuple[Any, ...] = _cached(pr, "path-tasks", lambda: _per_problem(pr))
    return out


def _per_problem(pr: HorizonProblem) -> tuple[Any, ...]:
    """The kernel's arguments that do not depend on the path."""
    if pr.required_epochs > pr.n_epochs:
        raise ValueError(f"routes need {pr.required_epochs} epochs, particles have {pr.n_epochs}")
    g, s = pr.grid, pr.sensor
    disc_ptr, disc = _cell_discs(g, s.r_fov)
    radii = np.array([s.r_for + TOL, within_sq(s.r_for), s.r_fov + TOL, within_sq(s.r_fov)])
    grid = np.array([g.nx, g.ny, g.dx, g.dy], float)
    live = np.flatnonzero(pr.part_w > 0)
    cc, box = centres_and_boxes(pr)
    pos = np.ascontiguousarray(pr.part_pos, float)
    return (grid, radii, disc_ptr, disc, cc, pos, live, pr.weights, box)


def _no_slots(pr: HorizonProblem) -> tuple[tuple[Array, ...], ...]:
    """[agent][node] -> no slot: the node slots of a table of one path, before its own."""
    empty = np.zeros(0, int)
    return tuple(tuple(empty for _ in pr.nodes(b)) for b in range(pr.n_agents))


def cloud_centres(pr: HorizonProblem) -> Array:
    """``pr.cloud_centres`` (the same doubles), its sums compiled when every track is one run
    of particles (as the belief stores them); else, or once computed, the property itself."""
    return centres_and_boxes(pr)[0]


def centres_and_boxes(pr: HorizonProblem) -> tuple[Array, Array]:
    """:func:`cloud_centres` and every particle's box over the epochs, (2, particle, xy): the
    least and greatest position (``part_pos.min(0)``, ``.max(0)``), from the sums' reads."""
    pos = np.ascontiguousarray(pr.part_pos, float)
    track = pr.part_track
    if "cloud_centres" not in vars(pr) and len(pr.part_w) and pr.part_w.sum() > 0:
        box = np.empty((2, len(track), 2))
        w = np.ascontiguousarray(pr.part_w, float)
        # per run of the sorted tracks (np.unique's order) the sums over the weights' sum, as
        # HorizonProblem.cloud_centres, in one compiled call (``_jit_plan.cloud_runs``)
        runs, out = kernels.compiled_plan().cloud_runs(pos, w, np.ascontiguousarray(track), box)
        if runs:
            return out, box
    if pr.n_epochs == 0:
        return pr.cloud_centres, np.zeros((2, len(pr.part_w), 2))
    return pr.cloud_centres, np.stack([pos.min(0), pos.max(0)])
