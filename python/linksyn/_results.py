"""``linksyn.Results``: the results of ``Problem.synth``, a view over the exact text of
``results.json`` (the contract ``linksyn.results/1``) with numpy arrays for coordinates."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Union

import numpy as np


class Solution:
    """One sized mechanism of an alternative (a ``solutions[]`` entry of results.json).

    ``nodes`` maps each node name to its coordinates at the precision positions, an array of
    shape ``(precision_positions, 2)``; ``trajectories`` (when the motion was analysed)
    holds the sampled continuous motion: ``input_deg`` of shape ``(samples,)`` and
    ``positions`` mapping each node name to an array of shape ``(samples, 2)``.
    """

    def __init__(self, data: Dict[str, Any]) -> None:
        self.data = data
        self.rank: int = data["rank"]
        self.fitness: float = data["fitness"]
        self.size: float = data["size"]
        self.violations: Dict[str, float] = dict(data["violations"])
        self.bodies: List[Dict[str, Any]] = data["bodies"]
        self.joints: List[Dict[str, Any]] = data["joints"]
        self.node_names: List[str] = [n["name"] for n in data["nodes"]]
        self.nodes: Dict[str, np.ndarray] = {
            n["name"]: np.asarray(n["positions"], dtype=float).reshape(-1, 2)
            for n in data["nodes"]
        }
        self.input_joint: str = data["input"]["joint"]
        self.input_angles_deg = np.asarray(data["input"]["angles_deg"], dtype=float)
        self.branches: List[int] = data.get("branches", [])
        self.variables: Dict[str, float] = {k: v for k, v in data.get("variables", [])}
        self.defects: List[str] = data.get("defects", [])
        self.min_transmission_deg: Optional[float] = data.get("min_transmission_deg")
        self.min_transmission_at: Optional[Dict[str, Any]] = data.get("min_transmission_at")
        self.space_violation_continuous: Optional[float] = data.get(
            "space_violation_continuous"
        )
        traj = data.get("trajectories")
        self.trajectory_input_deg: Optional[np.ndarray] = None
        self.trajectories: Optional[Dict[str, np.ndarray]] = None
        if traj is not None:
            self.trajectory_input_deg = np.asarray(traj["input_deg"], dtype=float)
            self.trajectories = {
                name: np.asarray(p, dtype=float).reshape(-1, 2)
                for name, p in zip(self.node_names, traj["positions"])
            }

    def ground_nodes(self) -> List[str]:
        """The nodes on the ground (the fixed pivots)."""
        return [n for b in self.bodies if b["role"] == "ground" for n in b["nodes"]]

    def __repr__(self) -> str:
        return (
            f"Solution(rank={self.rank}, fitness={self.fitness:.6g}, "
            f"defects={len(self.defects)})"
        )


class Alternative:
    """One topology of the number synthesis and what the sizing made of it (an
    ``alternatives[]`` entry): ``status`` is ``"sized"``, ``"not-decomposable"`` or
    ``"no-real-solution"``; ``edges`` is an integer array of shape ``(joints, 2)``;
    ``bounds`` are the violations the precision positions force."""

    def __init__(self, data: Dict[str, Any]) -> None:
        self.data = data
        self.id: int = data["id"]
        self.links: int = data["links"]
        self.joints: int = data["joints"]
        self.status: str = data["status"]
        self.bounds: Dict[str, float] = dict(data["bounds"])
        self.reason: Optional[str] = data.get("reason")
        self.edges = np.asarray(data.get("edges", []), dtype=np.int64).reshape(-1, 2)
        self.socs: List[Dict[str, Any]] = data.get("socs", [])
        self.forced: List[str] = data.get("forced", [])
        self.evaluations: int = data.get("evaluations", 0)
        self.solutions: List[Solution] = [Solution(s) for s in data["solutions"]]

    @property
    def best(self) -> Optional[Solution]:
        """The best solution (rank 1), or None."""
        return self.solutions[0] if self.solutions else None

    def solution(self, rank: int = 1) -> Solution:
        """The solution of this rank (from 1)."""
        for s in self.solutions:
            if s.rank == rank:
                return s
        raise KeyError(
            f"alternative {self.id} ({self.status}) has no solution of rank {rank} "
            f"({len(self.solutions)} solutions)"
        )

    def __repr__(self) -> str:
        return (
            f"Alternative(id={self.id}, links={self.links}, status={self.status!r}, "
            f"solutions={len(self.solutions)})"
        )


class Results:
    """The results of a synthesis, ranked best first, mirroring ``results.json``.

    ``to_json()`` gives the file's text byte for byte (as ``linksyn synth`` writes it for
    the same problem and seed); the attributes mirror its fields. Read a file written by
    the CLI with ``Results.load(path)``.
    """

    def __init__(self, text: str) -> None:
        self._text = text
        data = json.loads(text)
        self.schema: str = data["schema"]
        self.problem: str = data["problem"]
        self.precision_positions: int = data["precision_positions"]
        self.l_min: float = data["l_min"]
        self.characteristic_length: float = data.get("characteristic_length", 0.0)
        self.units: str = data.get("units", "")
        self.seed: int = data.get("seed", 0)
        self.complete: bool = data.get("complete", True)
        self.problem_sha256: Optional[str] = data.get("problem_sha256")
        self.alternatives: List[Alternative] = [Alternative(a) for a in data["alternatives"]]

    @classmethod
    def load(cls, path: Union[str, os.PathLike]) -> "Results":
        """Reads a ``results.json``."""
        with open(path, encoding="utf-8") as f:
            return cls(f.read())

    def to_json(self) -> str:
        """The text of ``results.json``."""
        return self._text

    def to_dict(self) -> Dict[str, Any]:
        """A fresh copy of the results as plain Python data."""
        return json.loads(self._text)

    def save(self, path: Union[str, os.PathLike]) -> None:
        """Writes ``results.json`` (the same bytes as ``to_json()``)."""
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(self._text)

    def alternative(self, id: int) -> Alternative:
        """The alternative with this occurrence id."""
        for a in self.alternatives:
            if a.id == id:
                return a
        raise KeyError(f"no alternative {id} in the results")

    @property
    def sized(self) -> List[Alternative]:
        """The alternatives with solutions, best first."""
        return [a for a in self.alternatives if a.solutions]

    @property
    def best(self) -> Optional[Alternative]:
        """The best alternative (the first of the ranking) if it has a solution."""
        return self.sized[0] if self.sized else None

    def __repr__(self) -> str:
        return (
            f"Results(problem={self.problem!r}, seed={self.seed}, "
            f"alternatives={len(self.alternatives)}, sized={len(self.sized)}, "
            f"complete={self.complete})"
        )
