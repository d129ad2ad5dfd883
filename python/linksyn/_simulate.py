"""``linksyn.simulate``: drive one solution of a results file through its motion."""

from __future__ import annotations

import hashlib
from typing import Any, Dict, List, Optional

import numpy as np

from ._native import simulate_json
from ._results import Results


class Motion:
    """The motion analysis of one solution, as ``linksyn simulate`` computes it.

    ``input_deg`` (shape ``(samples,)``) are the input joint's angles along the sampled
    motion; ``positions`` (shape ``(nodes, samples, 2)``) the nodes' coordinates there, in
    the order of ``node_names``; ``trajectory(name)`` one node's ``(samples, 2)`` path.
    ``input_angles_deg`` (one per precision position) are the input angles that reach the
    precision positions; ``defects`` the branch, order and dead-point defects (empty: none);
    ``min_transmission_deg`` / ``min_transmission_joint`` / ``min_transmission_input_deg``
    the smallest transmission angle along the motion and where it occurs;
    ``space_violation_continuous`` the largest joint distance outside the allowed space
    (0 when no problem was given).
    """

    def __init__(self, data: Dict[str, Any], node_names: List[str]) -> None:
        self.node_names = node_names
        self.input_deg = np.asarray(data["input_deg"], dtype=float)
        self.positions = np.asarray(data["positions"], dtype=float).reshape(
            len(node_names), len(self.input_deg), 2
        )
        self.input_angles_deg = np.asarray(data["input_angles_deg"], dtype=float)
        self.defects: List[str] = data["defects"]
        self.min_transmission_deg: Optional[float] = data["min_transmission_deg"]
        self.min_transmission_joint: Optional[str] = data["min_transmission_joint"]
        self.min_transmission_input_deg: Optional[float] = data["min_transmission_input_deg"]
        self.space_violation_continuous: float = data["space_violation_continuous"]

    def trajectory(self, node: str) -> np.ndarray:
        """The ``(samples, 2)`` path of one node."""
        return self.positions[self.node_names.index(node)]

    def __repr__(self) -> str:
        return f"Motion(samples={len(self.input_deg)}, defects={len(self.defects)})"


def simulate(
    results: Results, alternative: int, solution: int = 1, problem: Optional[Any] = None
) -> Motion:
    """Drives solution ``solution`` (its rank, from 1) of alternative ``alternative`` (its
    occurrence id) through its motion, from the results alone, as ``linksyn simulate``
    does; with ``problem`` (a ``linksyn.Problem``) the allowed space is checked along the
    motion too (refused, as by the CLI, when it is not the problem the results were made
    from)."""
    if problem is not None:
        _check_problem_of(results, problem)
    polygon = None if problem is None else problem.allowed_space
    data = simulate_json(results.to_json(), alternative, solution, polygon)
    names = results.alternative(alternative).solution(solution).node_names
    return Motion(data, names)


def _check_problem_of(results: Results, problem: Any) -> None:
    if problem.name != results.problem:
        raise ValueError(
            f"{problem.file}: this is problem {problem.name!r}, but the results are of "
            f"problem {results.problem!r}"
        )
    digest = hashlib.sha256(problem.source.encode("utf-8")).hexdigest()
    if results.problem_sha256 is not None and digest != results.problem_sha256:
        raise ValueError(
            f"{problem.file}: the file differs from the one the results were made from "
            f"(SHA-256 {results.problem_sha256})"
        )
