"""The one gate of every compiled loop: numba installed and ``SEARCHOPT_NUMBA`` not ``0``.

The compiled loops compute the same doubles in the same order as the numpy code beside them, so
results are the same bit for bit either way; numba only saves time (and costs its import, about
0.9 s once per process, on the first compiled call; docs/DECISIONS.md, "Planners").
"""

from __future__ import annotations

import os
import sys
from functools import cache
from importlib.util import find_spec
from types import ModuleType

AVAILABLE = os.environ.get("SEARCHOPT_NUMBA", "1") != "0" and find_spec("numba") is not None


def started() -> bool:
    """True once numba is on and imported in this process (by a compiled planner).

    Loops that are cheap in numpy too (the particle prediction: about 1 ms per replan) are
    compiled only then: numba's own start, its import and first compile of anything (most of
    the 0.9 s above), would cost a coupled one-hour mission (115 replans) more than they save.
    """
    return AVAILABLE and "numba" in sys.modules


@cache  # a dict lookup per call, not an import statement
def compiled_walk() -> ModuleType:
    """The compiled random-walk prediction of the particles (``walk``): :mod:`._jit_walk`."""
    from . import _jit_walk

    return _jit_walk


@cache  # a dict lookup per call, not an import statement
def compiled_routes() -> ModuleType:
    """The compiled route tree below an agent's committed stretch (``tree``):
    :mod:`._jit_routes`."""
    from . import _jit_routes

    return _jit_routes


@cache  # a dict lookup per call, not an import statement
def compiled_graph() -> ModuleType:
    """The compiled loops of G_k (``vertex_pairs``, ``survivors``): :mod:`._jit_graph`."""
    from . import _jit_graph

    return _jit_graph


@cache  # a dict lookup per call, not an import statement
def compiled_forsets() -> ModuleType:
    """The compiled cells inside FOR(P) of flown segments (``segment_cells``):
    :mod:`._jit_forsets`."""
    from . import _jit_forsets

    return _jit_forsets
