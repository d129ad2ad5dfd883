"""linksyn.simulate: the motion from the results alone, against the pipeline's own
analysis stored in results.json and the CLI's `simulate --csv`."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import linksyn
from conftest import FLAP_TAB, run_cli


def test_shapes_and_agreement_with_the_results(
    flap_tab: linksyn.Problem, flap_tab_results: linksyn.Results
) -> None:
    alt = flap_tab_results.best
    sol = alt.best
    motion = linksyn.simulate(flap_tab_results, alt.id, sol.rank, problem=flap_tab)
    samples = len(motion.input_deg)
    assert samples > 10
    assert motion.positions.shape == (len(sol.node_names), samples, 2)
    assert motion.input_angles_deg.shape == (flap_tab.precision_positions,)
    assert motion.trajectory(sol.node_names[0]).shape == (samples, 2)
    # The readback reproduces the motion the synthesis analysed.
    np.testing.assert_array_equal(motion.input_deg, sol.trajectory_input_deg)
    for name in sol.node_names:
        np.testing.assert_array_equal(motion.trajectory(name), sol.trajectories[name])
    assert motion.defects == sol.defects
    assert motion.min_transmission_deg == sol.min_transmission_deg
    assert motion.space_violation_continuous == sol.space_violation_continuous
    # The motion passes through the precision positions: the guided nodes' prescribed points.
    for node, points in flap_tab.guided_positions:
        path = motion.trajectory(node)
        for p in points:
            assert np.min(np.hypot(*(path - np.asarray(p)).T)) < 0.05


def test_matches_cli_csv(
    cli: Path, cli_flap_tab_dir: Path, flap_tab_results: linksyn.Results, tmp_path: Path
) -> None:
    alt = flap_tab_results.best
    csv = tmp_path / "motion.csv"
    run_cli(cli, "simulate", str(cli_flap_tab_dir / "results.json"), "--alternative",
            str(alt.id), "--solution", "1", "--problem", str(FLAP_TAB), "--csv", str(csv))
    table = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    motion = linksyn.simulate(flap_tab_results, alt.id, 1)
    np.testing.assert_array_equal(table[:, 0], motion.input_deg)
    for k in range(len(motion.node_names)):
        np.testing.assert_array_equal(table[:, 1 + 2 * k : 3 + 2 * k], motion.positions[k])


def test_unknown_alternative(flap_tab_results: linksyn.Results) -> None:
    with pytest.raises(KeyError):
        linksyn.simulate(flap_tab_results, 10_000, 1)


def test_refuses_another_problem(flap_tab: linksyn.Problem, flap_tab_results: linksyn.Results) -> None:
    changed = linksyn.Problem.from_str(flap_tab.source.replace("seed = 1", "seed = 2"), "other.toml")
    with pytest.raises(ValueError, match="differs from the one the results were made from"):
        linksyn.simulate(flap_tab_results, flap_tab_results.best.id, 1, problem=changed)
    renamed = linksyn.Problem.from_str(flap_tab.source.replace('name = "flap-tab"', 'name = "x"'), "x.toml")
    with pytest.raises(ValueError, match="results are of problem 'flap-tab'"):
        linksyn.simulate(flap_tab_results, flap_tab_results.best.id, 1, problem=renamed)
