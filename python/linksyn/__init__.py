"""linksyn: topological and dimensional synthesis of planar linkages, from Python.

The same library as the ``linksyn`` command (Pucheta & Cardona's method: atlas, number
synthesis, decomposition, sizing, motion analysis), with the same results::

    import linksyn
    problem = linksyn.Problem.from_toml("examples/flap-tab.toml")
    results = problem.synth(seed=1)
    best = results.best.best                       # the best alternative's best solution
    linksyn.plot.mechanism(best, problem=problem)  # needs matplotlib

``Results.to_json()`` is byte for byte the ``results.json`` of ``linksyn synth`` for the
same problem and seed. Long calls release the GIL; Ctrl-C in ``synth`` raises
``linksyn.Interrupted`` (a KeyboardInterrupt) with the partial results.
"""

from __future__ import annotations

from . import plot
from ._errors import Interrupted, ProblemError
from ._native import Problem, __version__, atlas
from ._results import Alternative, Results, Solution
from ._simulate import Motion, simulate

__all__ = [
    "Alternative",
    "Interrupted",
    "Motion",
    "Problem",
    "ProblemError",
    "Results",
    "Solution",
    "__version__",
    "atlas",
    "plot",
    "simulate",
]
