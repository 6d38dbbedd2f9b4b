"""The look table against an independent loop over the geometry (coverage, candidates)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from searchopt import looks
from searchopt.forsets import _near_pieces, flown_segments
from searchopt.looks import build_looks

from .helpers import make_problem, ref_covered


def _check_coverage(pr):
    lt = build_looks(pr)
    for c in range(lt.n_cands):
        e = int(lt.slot_epoch[lt.cand_slot[c]])
        want = set(ref_covered(pr, e, tuple(lt.cand_aim[c])))
        assert set(lt.covered(c).tolist()) == want
        assert np.all(np.diff(lt.covered(c)) > 0)  # sorted by element, no repeats
    return lt


@pytest.mark.parametrize("seed", range(4))
def test_coverage_matches_loops_slow_particles(seed):
    # particles that drift little: indexed once by the box of their predicted track
    pr = make_problem(seed, n_agents=3, n_particles=40, scale=1.5)
    slow = pr.part_pos[:1] + 0.05 * (pr.part_pos - pr.part_pos[:1])
    pr = replace(pr, part_pos=slow)
    lt = _check_coverage(pr)
    assert lt.n_cands > 0 and len(lt.cov_el) > 0
    assert looks._cached(pr, "particles-0.75", lambda: None)[1]  # the track-box index was used


@pytest.mark.parametrize("seed", range(3))
def test_coverage_matches_loops_fast_particles(seed):
    # particles that jump across the region between epochs: indexed per epoch instead
    pr = make_problem(seed, n_agents=2, n_particles=30, scale=1.5)
    rng = np.random.default_rng(seed)
    pos = rng.random(pr.part_pos.shape) * [pr.grid.width, pr.grid.height]
    pr = replace(pr, part_pos=pos)
    _check_coverage(pr)
    assert not looks._cached(pr, "particles-0.75", lambda: None)[1]  # per-epoch index


def test_partial_table_is_the_full_table_on_its_nodes():
    pr = make_problem(5, n_agents=3, n_particles=20, scale=1.5)
    full = build_looks(pr)
    for a in range(pr.n_agents):
        r = len(pr.routes(a)) - 1
        part = build_looks(pr, {a: pr.routes(a)[r].nodes})
        fs, ps = full.route_slots(a, r), part.route_slots(a, r)
        assert len(ps) == len(fs)
        assert part.slot_epoch[ps].tolist() == full.slot_epoch[fs].tolist()
        for s_f, s_p in zip(fs, ps, strict=True):
            lo_f, hi_f = full.slot_ptr[s_f], full.slot_ptr[s_f + 1]
            lo_p, hi_p = part.slot_ptr[s_p], part.slot_ptr[s_p + 1]
            np.testing.assert_array_equal(full.cand_aim[lo_f:hi_f], part.cand_aim[lo_p:hi_p])
            for cf, cp in zip(range(lo_f, hi_f), range(lo_p, hi_p), strict=True):
                np.testing.assert_array_equal(full.covered(cf), part.covered(cp))
        # the other agents' nodes get no slots
        assert all(len(part.route_slots(b, 0)) == 0 for b in range(pr.n_agents) if b != a)


def _near_rows(pi, pts, sa, sb, r):
    """The point-to-piece test written on (n, 2) rows (looks.py before its column form)."""
    dp = sb - sa
    dd = np.maximum((dp * dp).sum(1), 1e-18)
    d = dp[pi]
    t = np.clip(((pts - sa[pi]) * d).sum(1) / dd[pi], 0.0, 1.0)
    return ((pts - sa[pi] - t[:, None] * d) ** 2).sum(1) <= (r + looks.TOL) ** 2


@pytest.mark.parametrize("seed", range(3))
def test_near_pieces_exact_distance(seed):
    rng = np.random.default_rng(seed)
    sa, sb = rng.random((7, 2)) * 10, rng.random((7, 2)) * 10
    sb[0] = sa[0]  # a zero-length piece: the distance to its point
    pi = rng.integers(0, 7, 4000)
    pts = rng.random((4000, 2)) * 12 - 1
    # points at exactly r from the piece's start, off its far side: on the boundary of the test
    away = sa[pi[:50]] - sb[pi[:50]]
    norm = np.linalg.norm(away, axis=1, keepdims=True)
    pts[:50] = sa[pi[:50]] + 2.0 * np.where(norm > 0, away / np.maximum(norm, 1e-300), [1.0, 0.0])
    got = _near_pieces(pi, pts, sa, sb, 2.0)
    np.testing.assert_array_equal(got, _near_rows(pi, pts, sa, sb, 2.0))
    assert got[:50].all()  # distance 2 (+ rounding) is inside the tolerant disc
    # independently: the distance to the segment by dense sampling, away from the boundary
    s = np.linspace(0.0, 1.0, 2001)
    curve = sa[pi][:, None, :] + s[None, :, None] * (sb - sa)[pi][:, None, :]
    dist = np.sqrt(((curve - pts[:, None, :]) ** 2).sum(2)).min(1)
    clear = np.abs(dist - 2.0) > 0.01
    np.testing.assert_array_equal(got[clear], dist[clear] <= 2.0)


@pytest.mark.parametrize("seed", range(4))
def test_flown_segments_are_the_route_tree_edges(seed):
    pr = make_problem(seed, n_agents=3, horizon=2 + seed % 2)
    keys, occ, first = flown_segments(pr)
    assert len(set(keys)) == len(keys)  # distinct segments
    xy = pr.graph.positions
    want = []  # (global node, segment end points) from the route tree, node by node
    for a, ag in enumerate(pr.agents):
        pts = [tuple(map(float, ag.position))] + [tuple(map(float, xy[v])) for v in ag.committed]
        want += [(first[a], (*p, *q)) for p, q in zip(pts[:-1], pts[1:], strict=True)]
        for n, node in enumerate(pr.nodes(a)[1:], start=1):
            prev = node.prefix[-2] if len(node.prefix) > 1 else ag.committed[-1]
            seg = (*map(float, xy[prev]), *map(float, xy[node.prefix[-1]]))
            want.append((first[a] + n, seg))
    assert [(g, keys[s]) for g, s in occ] == want
    assert first[-1] == sum(len(pr.nodes(a)) for a in range(pr.n_agents))
