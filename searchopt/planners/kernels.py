"""Compiled loops of the sensor scheduler on one route (eqs 11-14), when numba is installed.

The schedulers in :mod:`.schedule` spend their time in numpy calls on a handful of candidates
per epoch (a route has about 15 epochs of about 20 tasks); :mod:`._jit` runs the same loops
compiled. They compute the same doubles in the same order as the numpy code, so the plans are
the same bit for bit (tests/test_kernels.py checks both on many random tables):

* a task's reward (11) is P_D times the sum of u over its covered elements, summed as
  ``np.add.reduceat`` sums one segment: the first value plus numpy's pairwise sum of the
  rest (numpy's ``pairwise_sum``: plain below 8 values, 8 interleaved partial sums up to 128,
  halves above);
* update (12) multiplies the covered mass by 1 - P_D, and taking a task out divides by it.

numba is imported, and the loops compiled or loaded from numba's disk cache, on the first
call of :func:`compiled` (about 0.9 s once per process), not when searchopt is imported.
Without numba, or with the environment variable ``SEARCHOPT_NUMBA=0`` (:data:`AVAILABLE`
False), the planners use the numpy code: the same plans, without numba's per-process start
(worth it for one short decoupled run; docs/DECISIONS.md, "Planners").
"""

from __future__ import annotations

from functools import cache
from types import ModuleType

from ..jit import AVAILABLE as AVAILABLE  # the one gate (searchopt.jit)


@cache  # a dict lookup, not an import statement, per call (a dozen per replan)
def compiled() -> ModuleType:
    """The compiled loops (greedy, improve, apply_all, route_rewards): module :mod:`._jit`."""
    from . import _jit

    return _jit


@cache  # a dict lookup, not an import statement, per call (a dozen per replan)
def compiled_tasks() -> ModuleType:
    """The compiled task builder of one route (``path_tasks``) and the cloud centres' sums
    (``cloud_sums``): module :mod:`._jit_tasks`."""
    from . import _jit_tasks

    return _jit_tasks


@cache  # a dict lookup, not an import statement, per call (a dozen per replan)
def compiled_for() -> ModuleType:
    """The compiled FOR(P) element sets (``segment_particles``): :mod:`._jit_for`."""
    from . import _jit_for

    return _jit_for


@cache  # a dict lookup, not an import statement, per call (a dozen per replan)
def compiled_plan() -> ModuleType:
    """One agent's decoupled step in one call (``agent_step``): :mod:`._jit_plan`."""
    from . import _jit_plan

    return _jit_plan
