"""Rank-count and newton independence, restart round trips, reference dumps."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from axisph.dump import read_dump
from axisph.materials import pair_coeff_keywords
from axisph.thermo import thermo_tables
from conftest import EXAMPLES, REFERENCE, preamble, run_deck, run_text

H1 = EXAMPLES / "heat-source" / "in.h1"
H3 = EXAMPLES / "thermal-contact" / "in.h3"


def by_position(frame):
    """Atom order by position: create_atoms numbers atoms differently on different rank counts."""
    return np.lexsort((np.round(frame["y"] * 1e12), np.round(frame["x"] * 1e12)))


def max_rel_diff(a, b, column="d_temp"):
    """Largest difference of a column between two dumps, relative to its largest value;
    atoms are matched by position (the heat-only decks do not move them)."""
    fa, fb = read_dump(a), read_dump(b)
    assert len(fa) == len(fb)
    worst = 0.0
    for x, y in zip(fa, fb):
        assert x.step == y.step
        ia, ib = by_position(x), by_position(y)
        assert np.array_equal(x["x"][ia], y["x"][ib]) and np.array_equal(x["y"][ia], y["y"][ib])
        diff = np.max(np.abs(x[column][ia] - y[column][ib]))
        worst = max(worst, float(diff / np.max(np.abs(x[column]))))
    return worst


@pytest.mark.parametrize("deck,dx", [(H1, 0.8e-6), (H3, 0.4e-6)])
def test_two_ranks_match_one(tmp_path: Path, deck: Path, dx: float) -> None:
    run_deck(deck, tmp_path, dx=dx, dump="serial.dump")
    run_deck(deck, tmp_path, nprocs=2, dx=dx, dump="mpi.dump")
    assert max_rel_diff(tmp_path / "serial.dump", tmp_path / "mpi.dump") < 1e-10


def test_newton_off_matches_on(tmp_path: Path) -> None:
    run_deck(H3, tmp_path, dx=0.4e-6, dump="on.dump", newton="on")
    run_deck(H3, tmp_path, nprocs=2, dx=0.4e-6, dump="off.dump", newton="off")
    assert max_rel_diff(tmp_path / "on.dump", tmp_path / "off.dump") < 1e-10


SETUP = preamble("0.4e-6", (0, 10, -20, 20), types=2, skin="0.08e-6", map_array=True,
                 origin="0.5 0.5 0",
                 atoms="region al block 0 10 0 20 -0.5 0.5\n"
                       "region ti block 0 10 -20 0 -0.5 0.5\n"
                       "create_atoms 1 region al\n"
                       "create_atoms 2 region ti")
STYLES = f"""
fix sph all axisph axisymmetric 0.4e-6 dtmax 5e-10
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords("Al-paper", mechanics=False)}
pair_coeff 2 2 {pair_coeff_keywords("Ti-paper", mechanics=False)}
pair_coeff 1 2 contact conductivity harmonic
"""
INIT = """
set type 1 d_temp 473.15
set type 2 d_temp 273.15
"""
OUTPUT = """
dump d all custom 10 {name} id type x y d_temp d_rho mass
dump_modify d format float %.15g
"""


@pytest.mark.parametrize("ranks", [(1, 1), (2, 2), (2, 1)])
def test_restart_continues_identically(tmp_path: Path, ranks) -> None:
    straight = SETUP + STYLES + INIT + "run 20\n" + OUTPUT.format(name="straight.dump") + "run 20\n"
    first = SETUP + STYLES + INIT + "run 20\nwrite_restart half.restart\n"
    second = ("read_restart half.restart\nneighbor 0.08e-6 bin\n" + STYLES
              + OUTPUT.format(name="resumed.dump") + "run 20\n")
    for text, name, n in ((straight, "in.straight", 1), (first, "in.first", ranks[0]),
                          (second, "in.second", ranks[1])):
        result = run_text(text, tmp_path, nprocs=n, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
    for column in ("d_temp", "mass", "d_rho"):
        assert max_rel_diff(tmp_path / "straight.dump", tmp_path / "resumed.dump", column) < 1e-12


def test_restart_keeps_the_simulated_time(tmp_path: Path) -> None:
    # the step is held at dtmax: LAMMPS's restart header alone would put the clock back to
    # the last change of the step (here 0)
    clock = "thermo_style custom step time\nthermo_modify format float %.15g\nthermo 20\n"
    first = SETUP + STYLES + INIT + clock + "run 20\nwrite_restart half.restart\nrun 20\n"
    second = "read_restart half.restart\nneighbor 0.08e-6 bin\n" + STYLES + clock + "run 20\n"
    tables = []
    for text, name in ((first, "in.first"), (second, "in.second")):
        result = run_text(text, tmp_path, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
        tables.append(thermo_tables(result.output)[-1])
    straight, resumed = tables
    assert list(resumed["Step"]) == [20, 40] and list(straight["Step"]) == [20, 40]
    assert resumed["Time"][0] == pytest.approx(20 * 5e-10, rel=1e-12)
    assert np.array_equal(resumed["Time"], straight["Time"])


def test_restart_with_atoms_brought_together_resumes(tmp_path: Path) -> None:
    """A state the run brought about, two lone atoms beside the bodies at one place (as
    fragments flying through each other are), is resumed from its restart file as the run
    itself went on (LAMMPS refuses create_atoms after read_restart; the checksum of fix
    axisph refuses atoms changed or deleted)."""
    setup = preamble("0.4e-6", (0, 20, -20, 20), types=2, skin="0.08e-6", map_array=True,
                     origin="0.5 0.5 0",
                     atoms="region al block 0 10 0 20 -0.5 0.5\n"
                           "region ti block 0 10 -20 0 -0.5 0.5\n"
                           "create_atoms 1 region al\n"
                           "create_atoms 2 region ti\n"
                           "create_atoms 1 single 6.2e-6 0.2e-6 0 units box\n"
                           "create_atoms 1 single 6.2e-6 2.2e-6 0 units box")
    together = "set atom $(count(all)) y 0.2e-6\n"
    first = setup + STYLES + INIT + "run 5\n" + together + "run 5\nwrite_restart two.restart\n"
    result = run_text(first, tmp_path, name="in.first")
    assert result.returncode == 0 and not result.error, result.output[-2000:]
    second = "read_restart two.restart\nneighbor 0.08e-6 bin\n" + STYLES + "run 5\n"
    resumed = run_text(second, tmp_path, name="in.second")
    assert resumed.returncode == 0 and not resumed.error, resumed.output[-2000:]


REGRESSION = REFERENCE / "h3_axisymmetric_0.4um.dump"


def test_regression_h3(tmp_path: Path) -> None:
    run_deck(H3, tmp_path, dx=0.4e-6, dump="h3.dump", nout=2)
    if os.environ.get("AXISPH_REGENERATE"):
        REGRESSION.parent.mkdir(exist_ok=True)
        shutil.copy(tmp_path / "h3.dump", REGRESSION)
    assert max_rel_diff(REGRESSION, tmp_path / "h3.dump") < 1e-12


# every kind of sub-model: Johnson-Cook Al with a tensile cutoff, Zerilli-Armstrong Ti, a
# non-default artificial conductivity
MECH_STYLES = f"""
fix sph all axisph axisymmetric 0.4e-6
pair_style axisph viscosity 0.8 1.6 0.02 heatflux conservative interface linear artcond 0.5
pair_coeff 1 1 {pair_coeff_keywords("Al-paper")} pmin -1e9 0.1
pair_coeff 2 2 {pair_coeff_keywords("Ti-paper", elastic=True)} tref 273.15 &
    strength zerilli/armstrong 65e6 0 890e6 0.0028 0.000115 0 0.5 1.0 1933
pair_coeff 1 2 contact conductivity harmonic
"""
MECH_OUTPUT = """
dump d all custom 10 {name} id type x y vx vy d_temp d_rho d_szz d_epsp
dump_modify d format float %.15g
"""


def test_restart_keeps_pair_coefficients(tmp_path: Path) -> None:
    """Materials with every kind of sub-model come back from the restart file: the run
    resumed without pair_style and pair_coeff continues as the uninterrupted one."""
    setup = SETUP.replace("region al block 0 10 0 20", "region al block 0 10 1 20")
    init = INIT + "group top type 1\nvelocity top set 0 -200 0 units box\n"
    straight = (setup + MECH_STYLES + init + "run 30\n" + MECH_OUTPUT.format(name="straight.dump")
                + "run 30\n")
    first = setup + MECH_STYLES + init + "run 30\nwrite_restart half.restart\n"
    second = ("read_restart half.restart\nneighbor 0.08e-6 bin\n"
              "fix sph all axisph axisymmetric 0.4e-6\n" + MECH_OUTPUT.format(name="resumed.dump")
              + "run 30\n")
    for text, name in ((straight, "in.straight"), (first, "in.first"), (second, "in.second")):
        result = run_text(text, tmp_path, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
    a, b = read_dump(tmp_path / "straight.dump"), read_dump(tmp_path / "resumed.dump")
    assert len(a) == len(b) == 4
    assert np.max(a[-1]["d_epsp"]) > 0.0
    for fa, fb in zip(a, b):
        for column in ("x", "vy", "d_temp", "d_rho", "d_szz", "d_epsp"):
            scale = max(np.max(np.abs(fa[column])), 1e-300)
            assert np.max(np.abs(fa[column] - fb[column])) <= 1e-12 * scale, column


@pytest.mark.parametrize("ranks", [(1, 1), (1, 2)])
def test_damaged_restart_file_is_refused(tmp_path: Path, ranks) -> None:
    """One flipped bit in an atom's temperature in the restart file stops the resumed run
    with the checksum error; the intact file reads back on either rank count."""
    marker = 345.67890123456789
    first = (SETUP + STYLES + INIT + f"set atom 7 d_temp {marker!r}\n"
             + "write_restart intact.restart\n")
    result = run_text(first, tmp_path, nprocs=ranks[0], name="in.first")
    assert result.returncode == 0, result.output[-2000:]
    data = bytearray((tmp_path / "intact.restart").read_bytes())
    where = data.find(np.float64(marker).tobytes())
    assert where > 0 and data.find(np.float64(marker).tobytes(), where + 1) < 0
    data[where] ^= 0x01    # the lowest bit of the mantissa: 345.678901234567... changes by 6e-14
    (tmp_path / "damaged.restart").write_bytes(bytes(data))
    second = ("read_restart {name}\nneighbor 0.08e-6 bin\n" + STYLES + "run 0\n")
    intact = run_text(second.format(name="intact.restart"), tmp_path, nprocs=ranks[1],
                      name="in.intact")
    assert intact.returncode == 0, intact.output[-2000:]
    damaged = run_text(second.format(name="damaged.restart"), tmp_path, nprocs=ranks[1],
                       name="in.damaged")
    assert damaged.returncode != 0
    assert "does not match the checksum written with it" in damaged.output
