"""Drawings of linksyn results with matplotlib (an optional dependency:
``pip install matplotlib``; imported only when a function here is called).

Every function takes an optional ``ax`` (a matplotlib Axes; a new figure when None) and
returns the Axes, so plots compose in a notebook.
"""

from __future__ import annotations

from typing import Any, Iterable, Optional, Sequence

import numpy as np


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    _, ax = plt.subplots(figsize=(7, 5))
    return ax


def _space(ax: Any, problem: Any) -> None:
    polygon = None if problem is None else problem.allowed_space
    if polygon:
        p = np.asarray(polygon + [polygon[0]], dtype=float)
        ax.fill(p[:, 0], p[:, 1], color="#2a9d8f", alpha=0.08, zorder=0)
        ax.plot(p[:, 0], p[:, 1], color="#2a9d8f", lw=0.8, ls="--", label="allowed space")


def mechanism(
    solution: Any,
    position: int = 0,
    *,
    problem: Any = None,
    ax: Any = None,
    title: Optional[str] = None,
) -> Any:
    """Draws ``solution`` (a ``linksyn.Solution``) at precision position ``position``:
    each moving body as the polygon of its nodes, the ground pivots as triangles, the
    joints as circles, the guided points as stars; with ``problem`` the allowed space."""
    ax = _axes(ax)
    _space(ax, problem)
    at = {name: xy[position] for name, xy in solution.nodes.items()}
    joints = {j["node"] for j in solution.joints}
    colours = iter(["#264653", "#e76f51", "#8a5a44", "#6d597a", "#e9c46a", "#457b9d"] * 4)
    for body in solution.bodies:
        pts = np.asarray([at[n] for n in body["nodes"]])
        if body["role"] == "ground" or len(pts) < 2:
            continue
        colour = next(colours)
        if len(pts) > 2:
            ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.25, zorder=1)
            pts = np.vstack([pts, pts[:1]])
        ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2.2, zorder=2)
    ground = solution.ground_nodes()
    for n in ground:
        ax.plot(*at[n], marker="^", ms=11, color="k", zorder=3)
    for n, xy in at.items():
        if n in joints:
            ax.plot(*xy, marker="o", ms=6, mfc="white", mec="k", zorder=4)
        else:
            ax.plot(*xy, marker="*", ms=12, color="#d62828", zorder=4)
        ax.annotate(n, xy, textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title or f"solution {solution.rank}, position {position}")
    return ax


def trajectories(
    solution: Any,
    nodes: Optional[Iterable[str]] = None,
    *,
    problem: Any = None,
    ax: Any = None,
    title: Optional[str] = None,
) -> Any:
    """Draws the continuous paths of ``nodes`` (default: every node that moves) along the
    analysed motion, with the nodes' precision positions marked; with ``problem`` also the
    allowed space and the prescribed positions of the guided nodes."""
    ax = _axes(ax)
    _space(ax, problem)
    if solution.trajectories is None:
        raise ValueError("this solution has no analysed motion (no trajectories)")
    ground = set(solution.ground_nodes())
    names = list(nodes) if nodes is not None else [n for n in solution.node_names if n not in ground]
    for n in names:
        path = solution.trajectories[n]
        line = ax.plot(path[:, 0], path[:, 1], lw=1.2, label=n)[0]
        pp = solution.nodes[n]
        ax.plot(pp[:, 0], pp[:, 1], "o", ms=4, color=line.get_color())
    if problem is not None:
        for name, points in problem.guided_positions:
            p = np.asarray(points)
            ax.plot(p[:, 0], p[:, 1], "x", ms=9, color="k", label=f"{name} prescribed")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(title or f"trajectories of solution {solution.rank}")
    return ax


def sweep(
    values: Sequence[float],
    penalties: Sequence[float],
    *,
    xlabel: str = "parameter",
    ax: Any = None,
    title: Optional[str] = None,
) -> Any:
    """Plots the best fitness (penalty) of a series of syntheses against the parameter
    that was varied."""
    ax = _axes(ax)
    ax.plot(values, penalties, "o-", color="#264653")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("best fitness (penalty)")
    ax.grid(alpha=0.3)
    ax.set_title(title or "best penalty")
    return ax
