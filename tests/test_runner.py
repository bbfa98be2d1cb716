"""run_lammps: output streamed line by line, the log, loop times, a given build of the plugin."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import axisph
import pytest
from axisph.materials import pair_coeff_keywords
from axisph.runner import Progress, parse_loops, run_lammps
from conftest import preamble

TWO_RUNS = preamble("1e-6", (0, 8, 0, 8)) + f"""
fix sph all axisph axisymmetric 1e-6
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords("Al-paper", mechanics=False)}
thermo 1
run 3
run 4
plugin list
"""


def test_output_goes_to_log_and_callback_as_it_arrives(tmp_path: Path) -> None:
    deck = tmp_path / "in.runs"
    deck.write_text(TWO_RUNS)
    seen = []
    log = tmp_path / "out.log"

    def on_line(line: str) -> None:
        # the log holds every line up to this one when the callback sees it
        seen.append((line, log.read_text()))

    result = run_lammps(deck, cwd=tmp_path, log=log, on_line=on_line)
    assert result.ok, result.output[-2000:]
    assert log.read_text() == result.output
    assert "".join(line for line, _ in seen) == result.output
    assert all(text.endswith(line) for line, text in seen)
    loops = result.loops
    assert [loop.steps for loop in loops] == [3, 4]
    assert result.loop_time == pytest.approx(sum(loop.seconds for loop in loops), abs=0.0)
    assert parse_loops(result.output) == loops
    # the private copy of the deck is gone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.runs", "out.log"]


def test_error_line_is_reported(tmp_path: Path) -> None:
    deck = tmp_path / "in.bad"
    deck.write_text("units si\nfix sph all axisph planar 1e-6\n")
    result = run_lammps(deck, cwd=tmp_path)
    assert not result.ok and result.returncode != 0
    assert result.error is not None and result.error.startswith("ERROR")


def test_given_build_of_the_plugin_is_run(tmp_path: Path) -> None:
    build = tmp_path / "build"
    build.mkdir()
    shutil.copy(axisph.plugin_path(), build / "axisphplugin.so")
    deck = tmp_path / "in.runs"
    deck.write_text(TWO_RUNS)
    result = run_lammps(deck, cwd=tmp_path, plugin=build, nprocs=2)
    assert result.ok, result.output[-2000:]
    assert f"Loaded 1 plugins from {build.resolve()}" in result.output
    assert axisph.plugin_dir() not in result.output
    assert "pair style plugin axisph" in result.output
    with pytest.raises(FileNotFoundError):
        run_lammps(deck, cwd=tmp_path, plugin=tmp_path / "nothing")


def test_plugin_named_by_the_environment_is_run(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    # AXISPH_PLUGIN selects a build for every run of the scripts, as for axisph.launch
    build = tmp_path / "build"
    build.mkdir()
    shutil.copy(axisph.plugin_path(), build / "axisphplugin.so")
    deck = tmp_path / "in.runs"
    deck.write_text(TWO_RUNS)
    monkeypatch.setenv("AXISPH_PLUGIN", str(build / "axisphplugin.so"))
    result = run_lammps(deck, cwd=tmp_path)
    assert result.ok, result.output[-2000:]
    assert f"Loaded 1 plugins from {build.resolve()}" in result.output
    monkeypatch.setenv("AXISPH_PLUGIN", str(tmp_path / "nothing"))
    with pytest.raises(FileNotFoundError):
        run_lammps(deck, cwd=tmp_path)


def test_run_past_its_timeout_is_killed(tmp_path: Path) -> None:
    deck = tmp_path / "in.long"
    deck.write_text(TWO_RUNS.replace("run 3\nrun 4\n", "run 100000000\n"))
    with pytest.raises(subprocess.TimeoutExpired):
        run_lammps(deck, cwd=tmp_path, nprocs=2, timeout=2.0)


def test_progress_counts_from_the_contact_and_extrapolates_the_time_left(
        monkeypatch: pytest.MonkeyPatch) -> None:
    clock = iter([0.0, 100.0, 200.0, 300.0])
    monkeypatch.setattr("axisph.runner.time.perf_counter", lambda: next(clock))
    seen: list[str] = []
    progress = Progress(40e-9, seen.append, start="axisph contact:", every=0.0)
    progress("   Step          Time       f_sph[1]\n")
    progress("       0   -1e-09   1.0\n")          # before the contact: no line
    progress("axisph contact: kinetic0 1e-6\n")   # clock 0
    progress("   Step          Time       f_sph[1]\n")
    progress("       0   0   1.0\n")              # clock 100: the count's first row
    progress("     100   1e-08   1.0\n")          # clock 200: 10 ns in 100 s
    progress("     200   2e-08   1.0\n")          # clock 300
    assert seen[0] == "first contact: clock reset to 0"
    assert seen[1] == "t = 0 ns of 40 ns (0.0 %), 100 s so far"
    assert seen[2] == "t = 10 ns of 40 ns (25.0 %), 200 s so far, about 600 s left"
    assert seen[3] == "t = 20 ns of 40 ns (50.0 %), 300 s so far, about 300 s left"


def test_progress_of_a_resumed_run_starts_at_once() -> None:
    seen: list[str] = []
    progress = Progress(40e-9, seen.append, every=1e9)
    progress("Step Time\n")
    progress("5000 3.2e-08\n")
    progress("5100 3.3e-08\n")                 # within ``every`` of the last line
    assert len(seen) == 1 and seen[0].startswith("t = 32 ns of 40 ns (80.0 %)")
