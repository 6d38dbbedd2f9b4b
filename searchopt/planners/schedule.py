"""Sensor schedulers S(P) for one agent on its route tree (eqs 13, 14, 16).

``u`` is the remaining undetected mass per element, w_i prod(1 - P_D) over the looks already
planned (earlier agents, eq 15, and earlier epochs, eq 12); a task's reward is
P_D * sum of u over what it covers (11). Three methods:

* ``tree_greedy``: chronological greedy down the route tree; prefixes shared by several paths are
  scheduled once. Respects the slew limit. Used to score every candidate path (coupled, 3.1).
* ``assignment``: exact when every task covers exactly one element, P_D is constant and there is
  no slew limit. Then the schedule is a bipartite matching of epochs to looks "element i, m-th
  time" worth u_i P_D (1 - P_D)^(m-1); the values fall with m (concavity), so a maximum-weight
  assignment (scipy's linear_sum_assignment, a min-cost flow) takes the looks in order.
* ``improve``: coordinate ascent on one route: re-choose each epoch's task given all the others
  until no epoch improves (a local optimum under single-task changes; the paper's branch and
  bound plays this role).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..looks import LookTable

Array = np.ndarray


def _feasible(lt: LookTable, lo: int, hi: int, last: Array | None, gap: int) -> Array:
    return lt.problem.sensor.slew_ok(lt.cand_aim[lo:hi], last, gap)


def greedy_slots(
    lt: LookTable, slots: Array, u: Array, last: Array | None, last_e: int
) -> tuple[Array, float, Array | None, int]:
    """Chronological greedy over ``slots`` (u updated in place): best feasible task per epoch."""
    ch = np.full(len(slots), -1)
    acc = 0.0
    slew = lt.problem.sensor.slew_km
    ptr = lt.slot_ptr
    for k, s in enumerate(np.asarray(slots).tolist()):
        lo, hi = int(ptr[s]), int(ptr[s + 1])
        if hi == lo:
            continue
        g = lt.slot_gains(u, lo, hi)
        if slew is not None and last is not None:  # else every task is feasible
            g[~_feasible(lt, lo, hi, last, int(lt.slot_epoch[s]) - last_e)] = -1.0
        j = int(g.argmax())
        gj = float(g[j])
        if gj > 0:
            c = lo + j
            ch[k] = c
            acc += gj
            lt.apply(u, c)
            last, last_e = lt.cand_aim[c], int(lt.slot_epoch[s])
    return ch, acc, last, last_e


def tree_greedy(lt: LookTable, a: int, u0: Array, own: bool = False) -> tuple[Array, list[Array]]:
    """Chronological greedy on every route of agent a: (rewards per route, choices per route).

    Shared prefixes are scheduled once. A choice array holds one candidate id (or -1, idle) per
    route slot. ``own``: the rewards of the looks after the tree's root only (the root, the
    committed stretch, is scheduled once before any branch: eq 18 as written).
    """
    pr = lt.problem
    nodes = pr.nodes(a)
    children: list[list[int]] = [[] for _ in nodes]
    for n, nd in enumerate(nodes):
        if nd.parent >= 0:
            children[nd.parent].append(n)
    last0 = pr.agents[a].last_aim
    node_choice: dict[int, Array] = {}
    node_reward: dict[int, float] = {}
    stack = [(0, u0.copy(), None if last0 is None else np.asarray(last0, float), -1, 0.0)]
    while stack:
        n, u, last, last_e, acc = stack.pop()
        ch, got, last, last_e = greedy_slots(lt, lt.node_slots[a][n], u, last, last_e)
        node_choice[n], node_reward[n] = ch, acc + got
        kids = children[n]
        for i, kid in enumerate(kids):
            stack.append((kid, u if i == len(kids) - 1 else u.copy(), last, last_e, acc + got))
    routes = pr.routes(a)
    rewards = np.array([node_reward[r.nodes[-1]] for r in routes])
    if own:
        rewards = rewards - node_reward[0]
    choices = [np.concatenate([node_choice[n] for n in r.nodes]) for r in routes]
    return rewards, choices


def assignment_applies(lt: LookTable, slots: Array) -> bool:
    """True when the exact assignment method is valid on these slots."""
    pr = lt.problem
    if pr.sensor.slew_km is not None or not pr.sensor.constant_pd:
        return False
    if len(slots) == 0:  # no epoch: the empty schedule is trivially exact
        return True
    slots = np.asarray(slots)
    s0, s1 = int(slots[0]), int(slots[-1])
    if s1 - s0 + 1 == len(slots) and (slots[1:] - slots[:-1] == 1).all():  # a run of slots:
        lo, hi = int(lt.slot_ptr[s0]), int(lt.slot_ptr[s1 + 1])  # a run of candidates
        return bool((lt.cov_ptr[lo + 1 : hi + 1] - lt.cov_ptr[lo:hi] == 1).all())
    c = lt.slot_cands(slots)
    return bool(np.all(lt.cov_ptr[c + 1] - lt.cov_ptr[c] == 1))


def assignment(lt: LookTable, slots: Array, u0: Array) -> tuple[float, Array]:
    """Exact schedule on a route whose every task covers one element (see module docstring)."""
    ids = [np.arange(lt.slot_ptr[s], lt.slot_ptr[s + 1]) for s in slots]
    if not any(len(i) for i in ids):
        return 0.0, np.full(len(slots), -1)
    cand = np.concatenate(ids)
    row = np.repeat(np.arange(len(slots)), [len(i) for i in ids])
    el = lt.cov_el[lt.cov_ptr[cand]]
    elems, col_el = np.unique(el, return_inverse=True)
    k_max = np.bincount(col_el, minlength=len(elems))  # looks element i can get at most
    col0 = np.concatenate([[0], np.cumsum(k_max)[:-1]])
    p = lt.problem.sensor.p_detect
    value = np.zeros((len(slots), int(k_max.sum())))
    for m in range(int(k_max.max())):
        ok = m < k_max[col_el]
        value[row[ok], col0[col_el[ok]] + m] = u0[el[ok]] * p * (1 - p) ** m
    r, c = linear_sum_assignment(value, maximize=True)
    choice = np.full(len(slots), -1)
    total = 0.0
    col_owner = np.repeat(np.arange(len(elems)), k_max)
    for ri, ci in zip(r, c, strict=True):
        if value[ri, ci] > 0:
            hit = np.flatnonzero((row == ri) & (col_el == col_owner[ci]))
            choice[ri] = cand[hit[0]]
            total += value[ri, ci]
    return float(total), choice


def schedule_value(lt: LookTable, choice: Array, u0: Array) -> float:
    u = u0.copy()
    for c in choice[choice >= 0]:
        lt.apply(u, int(c))
    return float(u0.sum() - u.sum())


def improve(
    lt: LookTable, a: int, slots: Array, choice: Array, u0: Array, max_passes: int = 4
) -> Array:
    """Coordinate ascent over the epochs of one route (slew-feasible moves only)."""
    choice = choice.copy()
    slew = lt.problem.sensor.slew_km
    last0 = lt.problem.agents[a].last_aim
    u = u0.copy()
    for c in choice[choice >= 0]:
        lt.apply(u, int(c))
    sl = np.asarray(slots, int)
    bounds = list(zip(lt.slot_ptr[sl].tolist(), lt.slot_ptr[sl + 1].tolist(), strict=True))
    for _ in range(max_passes):
        changed = False
        for k, (lo, hi) in enumerate(bounds):
            if hi == lo:
                continue
            old = int(choice[k])
            if old >= 0:  # take the task out: undo (12) on what it covers
                if lt.cand_pd[old] >= 1.0:
                    u = u0.copy()
                    for j, c in enumerate(choice):
                        if c >= 0 and j != k:
                            lt.apply(u, int(c))
                else:
                    u[lt.covered(old)] /= lt.cand_miss[old]
            g = lt.slot_gains(u, lo, hi)
            if slew is not None:
                g[~_neighbours_ok(lt, slots, choice, k, lo, hi, last0)] = -1.0
            j = int(g.argmax())
            cur = float(g[old - lo]) if old >= 0 else 0.0
            new = lo + j if float(g[j]) > cur + 1e-12 else old
            changed |= new != old
            choice[k] = new
            if new >= 0:
                lt.apply(u, new)
        if not changed:
            break
    return choice


def _neighbours_ok(
    lt: LookTable,
    slots: Array,
    choice: Array,
    k: int,
    lo: int,
    hi: int,
    last0: tuple[float, float] | None,
) -> Array:
    sensor = lt.problem.sensor
    ok = np.ones(hi - lo, bool)
    e = int(lt.slot_epoch[slots[k]])
    before = [j for j in range(k) if choice[j] >= 0]
    if before:
        j = before[-1]
        prev, pe = lt.cand_aim[choice[j]], int(lt.slot_epoch[slots[j]])
    else:
        prev, pe = (None if last0 is None else np.asarray(last0)), -1
    ok &= sensor.slew_ok(lt.cand_aim[lo:hi], prev, e - pe)
    after = [j for j in range(k + 1, len(choice)) if choice[j] >= 0]
    if after:
        j = after[0]
        nxt, ne = lt.cand_aim[choice[j]], int(lt.slot_epoch[slots[j]])
        ok &= sensor.slew_ok(lt.cand_aim[lo:hi], nxt, ne - e)
    return ok
