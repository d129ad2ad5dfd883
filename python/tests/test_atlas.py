"""linksyn.atlas against the literature's counts and the CLI's graph6 files."""

from __future__ import annotations

from pathlib import Path

import pytest

import linksyn
from conftest import run_cli


@pytest.mark.parametrize("links,chains,mechanisms", [(4, 1, 1), (6, 2, 5), (8, 16, 71)])
def test_one_dof_counts(links: int, chains: int, mechanisms: int) -> None:
    # 1-DOF chains 1, 2, 16 and mechanisms 1, 5, 71 (the Watt and Stephenson six-bars,
    # the 16 eight-bar chains; Tsai's tables).
    atlas = linksyn.atlas(1, links)
    assert (len(atlas["chains"]), len(atlas["mechanisms"])) == (chains, mechanisms)
    assert atlas["joints"] == (3 * (links - 1) - 1) // 2
    for c in atlas["chains"]:
        assert len(c["edges"]) == atlas["joints"]
    for m in atlas["mechanisms"]:
        assert all(t == "revolute" for _, _, t in m["edges"])


def test_graph6_is_the_cli_s(cli: Path, tmp_path: Path) -> None:
    chains, mechs = tmp_path / "c.g6", tmp_path / "m.g6"
    run_cli(cli, "atlas", "--dof", "1", "--links", "8", "--graph6", str(chains),
            "--mechanisms-graph6", str(mechs))
    atlas = linksyn.atlas(1, 8)
    assert [c["graph6"] for c in atlas["chains"]] == chains.read_text().split()
    assert [m["graph6"] for m in atlas["mechanisms"]] == mechs.read_text().split()


def test_bad_link_count() -> None:
    with pytest.raises(ValueError):
        linksyn.atlas(1, 5)
