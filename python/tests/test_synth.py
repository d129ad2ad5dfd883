"""Problem.synth: the CLI's results.json byte for byte, the report, Ctrl-C."""

from __future__ import annotations

import _thread
import json
import signal
import threading
from pathlib import Path

import pytest

import linksyn
from conftest import LIMIT, SEED


def test_to_json_is_the_cli_results_file(
    flap_tab_results: linksyn.Results, cli_flap_tab_dir: Path
) -> None:
    cli_bytes = (cli_flap_tab_dir / "results.json").read_bytes()
    assert flap_tab_results.to_json().encode("utf-8") == cli_bytes


def test_results_mirror_the_file(flap_tab_results: linksyn.Results) -> None:
    r = flap_tab_results
    data = r.to_dict()
    assert r.schema == "linksyn.results/1" and r.seed == SEED and r.complete
    assert len(r.alternatives) == LIMIT
    assert [a.id for a in r.alternatives] == [a["id"] for a in data["alternatives"]]
    sized = r.sized
    assert len(sized) == sum(a["status"] == "sized" for a in data["alternatives"]) > 0
    best = r.best.best
    first = data["alternatives"][0]["solutions"][0]
    assert best.fitness == first["fitness"]
    for node in first["nodes"]:
        arr = best.nodes[node["name"]]
        assert arr.shape == (3, 2)
        assert arr.tolist() == node["positions"]
    assert best.trajectories is not None
    samples = len(best.trajectory_input_deg)
    assert all(p.shape == (samples, 2) for p in best.trajectories.values())
    assert r.alternative(r.best.id) is r.best
    with pytest.raises(KeyError):
        r.alternative(10_000)


def test_out_writes_the_cli_files(
    flap_tab_results: linksyn.Results, py_flap_tab_dir: Path, cli_flap_tab_dir: Path
) -> None:
    # results.json, report.html, best.png and every drawing, byte for byte (the CLI's
    # journal.jsonl is its resume log, which the package does not keep).
    cli_files = {p.name for p in cli_flap_tab_dir.iterdir()} - {"journal.jsonl"}
    assert {p.name for p in py_flap_tab_dir.iterdir()} == cli_files
    assert {"results.json", "report.html", "best.png"} <= cli_files
    for name in sorted(cli_files):
        assert (py_flap_tab_dir / name).read_bytes() == (cli_flap_tab_dir / name).read_bytes(), name
    assert (py_flap_tab_dir / "results.json").read_text() == flap_tab_results.to_json()


def test_limit_gives_the_first_alternatives(
    flap_tab: linksyn.Problem, flap_tab_results: linksyn.Results
) -> None:
    r = flap_tab.synth(seed=SEED, limit=8, progress=False)
    assert len(r.alternatives) == 8
    full = {a.id: a.data for a in flap_tab_results.alternatives}
    assert all(a.data == full[a.id] for a in r.alternatives)


def test_jobs_do_not_change_the_results(flap_tab: linksyn.Problem) -> None:
    one = flap_tab.synth(seed=3, jobs=1, limit=8, progress=False)
    two = flap_tab.synth(seed=3, jobs=2, limit=8, progress=False)
    assert one.to_json() == two.to_json()
    with pytest.raises(ValueError, match="jobs=0"):
        flap_tab.synth(jobs=0)


def test_ctrl_c_raises_keyboard_interrupt_with_partial_results(
    flap_tab: linksyn.Problem, flap_tab_results: linksyn.Results
) -> None:
    # Simulates Ctrl-C (SIGINT's flag, as the terminal would set it) while sizing, early
    # (the run takes seconds): the alternative in progress finishes, the rest are not begun.
    # Python's own SIGINT handler is installed for the test: a process started in the
    # background by a shell inherits SIGINT ignored, and interrupt_main then does nothing.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as caught:
            flap_tab.synth(seed=SEED, jobs=1, limit=LIMIT, progress=False)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert isinstance(caught.value, linksyn.Interrupted)
    partial = caught.value.results
    assert not partial.complete
    assert 0 < len(partial.alternatives) < LIMIT
    # What finished is what the uninterrupted run has for those alternatives.
    full = {a.id: a.data for a in flap_tab_results.alternatives}
    assert all(a.data == full[a.id] for a in partial.alternatives)
    json.loads(partial.to_json())


def test_the_gil_is_released_while_sizing(flap_tab: linksyn.Problem) -> None:
    # Another Python thread keeps running during synth: it records a tick every 10 ms, and
    # ticks fall strictly inside the call (none could if synth held the GIL throughout).
    import time

    ticks: list = []
    done = threading.Event()

    def tick() -> None:
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        t0 = time.monotonic()
        flap_tab.synth(seed=SEED, jobs=1, limit=LIMIT, progress=False)
        t1 = time.monotonic()
    finally:
        done.set()
        ticker.join()
    inside = [t for t in ticks if t0 + 0.2 < t < t1 - 0.2]
    assert t1 - t0 > 0.5, "the run is too short to tell"
    assert len(inside) > 5
