"""Two-body contact and the cold-spray impact: regression, no adhesion, key numbers."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from axisph.dump import merge_resumed_dump, read_dump
from axisph.impact import key_numbers
from axisph.impedance import impedance_match
from axisph.runner import run_lammps
from axisph.thermo import parse_log, thermo_tables
from conftest import EXAMPLES, REFERENCE, run_deck

IMPACT = EXAMPLES / "cold-spray-al-ti" / "in.impact"
SPHERE = EXAMPLES / "elastic-impact" / "in.sphere_wall"
REGRESSION = REFERENCE / "impact_M2_level1_6ns.npz"
COLUMNS = ("x", "y", "vx", "vy", "d_rho", "d_temp", "d_epsp", "f_sph[4]")


def test_impact_regression(tmp_path: Path) -> None:
    # 6 ns after contact: two builds that differ in round-off only (another vector width,
    # other fused multiply-adds) differ there by 1e-9 of a column's largest value; by 10 ns
    # the differences have grown to 1e-6 to 1e-4 (the flow is chaotic), a change of the model
    # shows at 1e-4 and more
    run_deck(IMPACT, tmp_path, level=1, tend=6e-9, tdump=6e-9, dump="impact.dump")
    frame = read_dump(tmp_path / "impact.dump")[-1]
    assert frame.time == pytest.approx(6e-9, rel=0.02)
    current = {c: frame[c] for c in COLUMNS}
    if os.environ.get("AXISPH_REGENERATE"):
        np.savez_compressed(REGRESSION, id=frame["id"], **current)
    ref = np.load(REGRESSION)
    assert np.array_equal(ref["id"], frame["id"])
    for c in COLUMNS:
        scale = np.max(np.abs(ref[c]))
        assert np.max(np.abs(current[c] - ref[c])) <= 1e-6 * scale, c


def test_impact_key_numbers_level1(tmp_path: Path) -> None:
    result = run_deck(IMPACT, tmp_path, level=1, dump="impact.dump")
    log = parse_log(result.output)
    axis = read_dump(tmp_path / "impact.dump.axis")
    numbers = key_numbers(read_dump(tmp_path / "impact.dump"), log, axis=axis)
    # the axis dump every 0.5 ns: nine frames from 8 to 12 ns, all of them of atoms within
    # 1.5 spacings of the axis
    window = [f for f in axis if 8e-9 - 1e-10 <= f.time <= 12e-9 + 1e-10]
    assert len(window) == 9
    assert all(np.max(f["x"]) < 1.5 * log["dx"] for f in window)
    # energy of the two-body impact within 1 % of the impact energy, no interpenetration
    assert abs(numbers["energy_error_of_KE0"]) < 0.01
    assert numbers["max_penetration_dx"] <= 1.0
    # the paper's bounds on the physics at this coarse level: strong compression at the
    # interface, thermal softening in the hot layer, a plastic layer at the interface
    assert -2.5 < numbers["sig_zz_axis_interface_10ns_GPa"] < -0.5
    # (its mean over 8-12 ns at this level: about -0.5 GPa, the paper's -1.6 at level 8)
    assert -2.5 < numbers["sig_zz_axis_interface_8_12ns_GPa"] < -0.3
    assert numbers["vm_layer_over_rest_20ns"] < 0.8
    assert numbers["epsp_layer_20ns"] > 2.0 * numbers["epsp_rest_20ns"]
    assert 200.0 < numbers["T_max_rstar_20ns_C"] < 660.0
    # the bulk of the plate stays cold (its surface layer heats by contact, see the docs)
    last = read_dump(tmp_path / "impact.dump")[-1]
    ti = last["type"] == 2
    assert np.median(last["d_temp"][ti]) - 273.15 < 2.0


@pytest.mark.parametrize("cstiff", [0.5, 1.0, 2.0])
def test_m1_axis_stress_near_impedance_match(tmp_path: Path, cstiff: float) -> None:
    # case M1 (constant yield, no conduction): in the first fraction of a nanosecond the
    # axis is in uniaxial strain, whose stress is the 1d two-wave impedance match of Al on
    # Ti (4.885 GPa). The contact acts from the moment the surfaces touch: the column next
    # to the axis takes a spike in the first 0.15 ns (measured up to 1.4-1.7 times the
    # match at levels 1-3), then the axis carries about the match (0.98 of it on average
    # over 0.15-0.6 ns at level 1, 0.80 at levels 2 and 3 as the release from the edge of
    # the contact arrives); so with half and twice the penalty stiffness (0.97, 0.92)
    result = run_deck(IMPACT, tmp_path, level=1, case="M1", conduction="no", tend=1e-9,
                      tdump=0.05e-9, dump="early.dump", restart=0, cstiff=cstiff)
    dx = parse_log(result.output)["dx"]
    frames = read_dump(tmp_path / "early.dump")
    window = [float(-f["f_sph[4]"][f["x"] < 1.5 * dx].min()) for f in frames
              if 0.15e-9 <= f.time <= 0.6e-9]
    assert 0.85 < np.mean(window) / impedance_match(550.0) < 1.15


def test_m1_paper_contact_has_no_spike(tmp_path: Path) -> None:
    # the paper's stress-based contact (-var contact stress) starts from the stresses of the
    # touching rows: no spring, no step-loaded overshoot; its largest compression on the
    # axis in the first nanosecond stays below the 1d match (0.90 of it at level 1)
    result = run_deck(IMPACT, tmp_path, level=1, case="M1", conduction="no", tend=1e-9,
                      tdump=0.05e-9, dump="early.dump", restart=0, contact="stress")
    dx = parse_log(result.output)["dx"]
    peak = max(float(-f["f_sph[4]"][f["x"] < 1.5 * dx].min())
               for f in read_dump(tmp_path / "early.dump"))
    assert 0.5 < peak / impedance_match(550.0) < 1.0
    bad = run_lammps(IMPACT, {"level": 1, "contact": "glue"}, cwd=tmp_path)
    assert "ERROR: contact must be penalty or stress, got glue" in bad.output
    assert bad.returncode != 0


def test_contact_does_not_stick(tmp_path: Path) -> None:
    # two elastic spheres meet at 2 x 20 m/s (Hertz contact time about 34 ns): they bounce
    # apart, and once apart nothing pulls them back (no adhesion, eq. 15)
    run_deck(SPHERE, tmp_path, dx=0.5e-6, v=20.0, strength="elastic", tend=70e-9, tdump=35e-9,
             dump="spheres.dump")
    frames = read_dump(tmp_path / "spheres.dump")
    last = frames[-1]
    upper, lower = last["type"] == 1, last["type"] == 2
    gap = last["y"][upper].min() - last["y"][lower].max()
    assert last["vy"][upper].mean() > 10.0 and last["vy"][lower].mean() < -10.0
    assert gap > 0.0


def test_resumed_impact_appends_no_frame_twice(tmp_path: Path) -> None:
    """Resumed by hand with the same dump name, the deck drops the frames written after the
    restart file before it appends: the dump has the frames of an uninterrupted run."""
    common = {"level": 1, "tdump": 1e-9, "restart": 40, "dump": "impact.dump"}
    straight, killed = tmp_path / "straight", tmp_path / "killed"
    straight.mkdir()
    killed.mkdir()
    run_deck(IMPACT, straight, tend=8e-9, **common)
    run_deck(IMPACT, killed, tend=5e-9, **common)
    newer = max("ab", key=lambda s: (killed / f"impact.restart.{s}").stat().st_mtime_ns)
    second = run_deck(IMPACT, killed, tend=8e-9, resume=newer, **common)
    assert "axisph trim-dump:" in second.output
    steps = [f.step for f in read_dump(killed / "impact.dump")]
    assert steps == [f.step for f in read_dump(straight / "impact.dump")]
    assert len(set(steps)) == len(steps)


# the tensile cutoff softens a cavitating particle (its pressure falls to zero as it
# stretches): that amplifies the round-off of another summation order by about 1e4 in 3 ns
@pytest.mark.parametrize("tension,tolerance", [("none", 1e-10), ("cutoff", 1e-6)])
def test_killed_impact_resumes_from_its_restart_file(tmp_path: Path, tension: str,
                                                      tolerance: float) -> None:
    """The impact deck writes restart files; a run that stopped at 5 ns continues from the
    newer one (-var resume) to the state of an uninterrupted run."""
    common = {"level": 1, "tdump": 1e-9, "restart": 50, "tension": tension}
    straight = tmp_path / "straight"
    killed = tmp_path / "killed"
    straight.mkdir()
    killed.mkdir()
    whole = run_deck(IMPACT, straight, tend=8e-9, dump="impact.dump", **common)
    first = run_deck(IMPACT, killed, tend=5e-9, dump="impact.dump", **common)
    newer = max("ab", key=lambda s: (killed / f"impact.restart.{s}").stat().st_mtime_ns)
    second = run_deck(IMPACT, killed, tend=8e-9, dump="resumed.dump", resume=newer, **common)
    assert "heat of viscosity and sliding restored" in second.output
    # the two logs one after the other read as the log of the uninterrupted run (rows
    # after the restart file replaced, heat totals carried over), the dumps merged as its dump
    joined, plain = parse_log(first.output + second.output), parse_log(whole.output)
    # every row of the uninterrupted run is in the joined log; the resumed part adds the
    # row of the step of its restart file
    tj, tp = joined["thermo"].time, plain["thermo"].time
    shared = np.isin(tj, tp)
    assert np.array_equal(tj[shared], tp) and np.count_nonzero(~shared) <= 1
    assert np.allclose(joined["thermo"].total[shared], plain["thermo"].total, rtol=1e-10,
                       atol=0.0)
    assert joined["viscous_share"] == pytest.approx(plain["viscous_share"], rel=1e-10)
    assert joined["sliding_share"] == pytest.approx(plain["sliding_share"], rel=1e-10)
    restart_time = float(parse_log(second.output)["thermo"].time[0])
    assert 0.0 < restart_time < 5e-9 + common["tdump"]
    merge_resumed_dump(killed / "impact.dump", killed / "resumed.dump", restart_time)
    frames = read_dump(killed / "impact.dump")
    assert [f.time for f in frames] == pytest.approx(
        [f.time for f in read_dump(straight / "impact.dump")], rel=1e-12)
    a = read_dump(straight / "impact.dump")[-1]
    b = frames[-1]
    assert a.time == pytest.approx(b.time, rel=1e-12)
    ia, ib = np.argsort(a["id"]), np.argsort(b["id"])
    assert np.array_equal(a["id"][ia], b["id"][ib])
    for c in COLUMNS:
        scale = np.max(np.abs(a[c]))
        # the restart rebalances the ranks' boxes: round-off of the summation order only
        assert np.max(np.abs(a[c][ia] - b[c][ib])) <= tolerance * scale, c


def test_artificial_stress_keeps_energy(tmp_path: Path) -> None:
    """With the artificial stress (the deck's default) kinetic plus internal energy stays
    within 1 % of the impact energy, and the stress changes the run."""
    result = run_deck(IMPACT, tmp_path, level=1, tend=20e-9, tdump=20e-9, restart=0,
                      dump="impact.dump")
    log = parse_log(result.output)
    thermo = log["thermo"]
    assert abs(thermo.total[-1] - thermo.total[0]) < 0.01 * thermo.kinetic[0]
    plain = tmp_path / "plain"
    plain.mkdir()
    run_deck(IMPACT, plain, level=1, artstress=0, tend=20e-9, tdump=20e-9, restart=0,
             dump="impact.dump")
    a = read_dump(tmp_path / "impact.dump")[-1]
    b = read_dump(plain / "impact.dump")[-1]
    assert np.max(np.abs(a["y"] - b["y"])) > 1e-3 * 0.4e-6


def test_impact_deck_rejects_an_unknown_balance_weight(tmp_path: Path) -> None:
    result = run_lammps(IMPACT, {"level": 1, "weight": "atoms"}, cwd=tmp_path)
    assert "ERROR: weight must be none or time, got atoms" in result.output
    assert result.returncode != 0


def test_each_atom_reports_its_step_limit(tmp_path: Path) -> None:
    """Columns 11 and 12 of the per-atom array: each atom's own step limit and its kind;
    the smallest over the atoms is the step of the fix (f_sph[1]) at every thermo step;
    at level 1 the signal speed sets it (the contact springs' limit is longer)."""
    deck = tmp_path / "in.limits"
    deck.write_text(IMPACT.read_text().replace(
        'if "${restart} > 0"',
        "dump lim all custom 20 limits.dump id type f_sph[11] f_sph[12]\n"
        "dump_modify lim format float %.17g\n"
        'if "${restart} > 0"', 1))
    result = run_lammps(deck, {"level": 1, "tend": 2e-9, "restart": 0}, cwd=tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    steps = dict(zip(table["Step"].astype(int), table["f_sph[1]"]))
    frames = read_dump(tmp_path / "limits.dump")
    assert len(frames) >= 5
    for frame in frames:
        limit, kind = frame["f_sph[11]"], frame["f_sph[12]"]
        assert np.all(limit > 0.0) and np.all(np.isin(kind, (1, 2, 3, 4)))
        assert np.min(limit) == pytest.approx(steps[frame.step], rel=1e-14)
        assert kind[np.argmin(limit)] == 1


@pytest.mark.parametrize(("flags", "message"), [
    (["--level", "9"], "--level must be 1 to 8, got 9"),
    (["--np", "0"], "--np must be at least 1, got 0"),
    (["--var", "hfac"], "--var takes NAME=VALUE"),
])
def test_impact_runner_names_bad_arguments(tmp_path: Path, flags: list[str],
                                           message: str) -> None:
    # the runner stops before it makes its output folder or starts LAMMPS
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, str(EXAMPLES / "cold-spray-al-ti" / "run.py"),
                           "--out", str(out), *flags], capture_output=True, text=True,
                          check=False, timeout=60)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert not out.exists()
