"""The statistics of the reports: t-intervals, Kaplan-Meier restricted mean, Wilson intervals,
shifted geometric means and Dolan-Moré performance profiles. Plain numpy/scipy, no pandas."""

from __future__ import annotations

import math

import numpy as np
from scipy import stats

Array = np.ndarray
Z95 = 1.959963984540054


def mean_ci(x: Array) -> tuple[float, float]:
    """Mean and the half-width of its 95% Student-t interval (nan half-width for n < 2)."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return math.nan, math.nan
    if len(x) < 2:
        return float(x.mean()), math.nan
    h = stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x))
    return float(x.mean()), float(h)


def wilson(k: Array, n: Array) -> tuple[Array, Array]:
    """95% Wilson score interval (lo, hi) of the proportion k / n, elementwise."""
    k, n = np.asarray(k, float), np.asarray(n, float)
    p = np.where(n > 0, k / np.maximum(n, 1), np.nan)
    z2 = Z95**2
    den = 1 + z2 / n
    mid = (p + z2 / (2 * n)) / den
    half = Z95 * np.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / den
    return mid - half, mid + half


def kaplan_meier(time: Array, event: Array) -> tuple[Array, Array, Array, Array]:
    """Distinct event times t_j, S(t_j), at-risk n_j and events d_j (right censoring)."""
    time, event = np.asarray(time, float), np.asarray(event, bool)
    t = np.unique(time[event])
    n = np.array([(time >= tj).sum() for tj in t], float)
    d = np.array([((time == tj) & event).sum() for tj in t], float)
    s = np.cumprod(1.0 - d / n) if len(t) else np.zeros(0)
    return t, s, n, d


def rmst(time: Array, event: Array, tau: float) -> tuple[float, float]:
    """Restricted mean survival time int_0^tau S(t) dt of the Kaplan-Meier estimate, and the
    half-width of its 95% interval from Greenwood's variance,
    Var = sum_{t_j <= tau} A_j^2 d_j / (n_j (n_j - d_j)),  A_j = int_{t_j}^tau S(t) dt."""
    t, s, n, d = kaplan_meier(time, event)
    keep = t <= tau
    t, s, n, d = t[keep], s[keep], n[keep], d[keep]
    knots = np.concatenate([[0.0], t, [tau]])
    level = np.concatenate([[1.0], s])  # S on [knots[i], knots[i+1])
    area = level * np.diff(knots)
    total = float(area.sum())
    tail = np.cumsum(area[::-1])[::-1][1:]  # A_j: area from t_j to tau
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = np.where(n > d, tail**2 * d / (n * (n - d)), 0.0)
    return total, float(Z95 * math.sqrt(terms.sum())) if len(t) else 0.0


def shifted_geomean(x: Array, shift: float = 1.0) -> float:
    """exp(mean(log(x + shift))) - shift: the usual solver-benchmark mean of times."""
    x = np.asarray(x, float)
    return float(np.exp(np.mean(np.log(x + shift))) - shift) if len(x) else math.nan


def performance_profile(times: Array, taus: Array) -> Array:
    """Dolan-Moré profile: rho[s, k] = share of problems where solver s's time is within
    taus[k] times the best solver's. ``times`` is (problems, solvers), inf where unsolved;
    problems no solver solved are counted as failures for every solver."""
    times = np.asarray(times, float)
    best = times.min(axis=1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(np.isfinite(times), times / np.maximum(best, 1e-12), np.inf)
    return np.array([[(ratio[:, s] <= tau).mean() for tau in taus] for s in range(times.shape[1])])
