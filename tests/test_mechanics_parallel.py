"""The two-body impact does not depend on the rank count, newton, or a restart."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from axisph.dump import read_dump
from axisph.materials import load, number
from conftest import EXAMPLES, run_deck, run_text

SPHERE = EXAMPLES / "elastic-impact" / "in.sphere_wall"
COLUMNS = ("x", "y", "vx", "vy", "d_temp", "d_epsp")


def by_start(frames):
    """Frames reordered by the atoms' positions in the first frame (ids depend on ranks)."""
    first = frames[0]
    order = np.argsort(first["id"])
    key = np.lexsort((np.round(first["y"][order] * 1e12), np.round(first["x"][order] * 1e12)))
    ids = first["id"][order][key]
    out = []
    for f in frames:
        index = {int(i): k for k, i in enumerate(f["id"])}
        rows = np.array([index[int(i)] for i in ids])
        out.append({c: f[c][rows] for c in COLUMNS})
    return out


def worst(a, b):
    err = 0.0
    for fa, fb in zip(a, b):
        for c in COLUMNS:
            scale = max(np.max(np.abs(fa[c])), 1e-300)
            err = max(err, float(np.max(np.abs(fa[c] - fb[c])) / scale))
    return err


@pytest.mark.parametrize("nprocs,newton,artstress,cdamp",
                         [(2, "on", 0.0, 0.0), (2, "off", 0.0, 0.0), (1, "off", 0.0, 0.0),
                          (2, "on", 0.3, 0.0), (4, "on", 0.0, 0.0), (8, "on", 0.0, 0.0),
                          (2, "on", 0.3, 0.1), (2, "off", 0.3, 0.1)])
def test_impact_independent_of_ranks_and_newton(tmp_path: Path, nprocs: int, newton: str,
                                                artstress: float, cdamp: float) -> None:
    # (the damped contact and the artificial stress exchange sums of their own)
    common = {"dx": 0.5e-6, "tend": 6e-9, "tdump": 2e-9, "artstress": artstress,
              "cdamp": cdamp}
    run_deck(SPHERE, tmp_path, dump="ref.dump", **common)
    run_deck(SPHERE, tmp_path, nprocs=nprocs, dump="other.dump", newton=newton, **common)
    a = by_start(read_dump(tmp_path / "ref.dump"))
    b = by_start(read_dump(tmp_path / "other.dump"))
    assert len(a) == len(b) == 4
    # not bitwise: the summation order differs, and the switches of the model (eq. 15
    # contact gating, viscosity of approaching pairs only, yield) turn round-off into
    # O(1e-7) jumps that then grow (measured: 7.9e-5 of the field maximum after 6 ns)
    assert worst(a, b) < 1e-3


# the variables of in.sphere_wall at their defaults (Johnson-Cook Al-paper)
JOHNSON_COOK = " ".join(number(v) for v in load("Al-paper").johnson_cook.values())
RESTART_VARIABLES = f"""
variable dx index 0.5e-6
variable kappa1 index 0.3
variable alpha index 1.0
variable visc index {{visc}}
variable artstress index 0.3
variable qmin index 0.0025
variable cdamp index 0
variable temp index 293.15
variable strength index "johnson/cook {JOHNSON_COOK}"
"""


STATE = ("fix sph_STATE all property/atom d_rho d_temp d_szz d_srr d_szr d_epsp d_epsdotp"
         " d_contact d_estore d_rhostart d_valpha d_vdiv d_qvisc d_qart"
         " rmass ghost yes\n")
DATA_SETUP = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
comm_style tiled
"""


def split_sphere_deck(visc: str = "balsara"):
    """The sphere deck up to its output, and its style commands (to re-declare on resume)."""
    deck = Path(SPHERE).read_text().replace("index balsara", f"index {visc}")
    head = deck.split("compute     zmin")[0]
    styles = "\n".join(line for line in head.splitlines()
                       if line.startswith(("fix         sph", "pair_style", "pair_coeff")))
    return head, styles


def compare_last_frames(tmp_path: Path, step_straight: int, step_resumed: int, tol: float):
    a = read_dump(tmp_path / "straight.dump")[-1]
    b = read_dump(tmp_path / "resumed.dump")[-1]
    assert (a.step, b.step) == (step_straight, step_resumed)
    ia, ib = np.argsort(a["id"]), np.argsort(b["id"])
    assert np.array_equal(a["id"][ia], b["id"][ib])
    for c in ("x", "y", "vx", "vy", "d_temp", "d_epsp", "d_rho", "f_sph[4]"):
        scale = max(np.max(np.abs(a[c])), 1e-300)
        assert np.max(np.abs(a[c][ia] - b[c][ib])) <= tol * scale, c


OUT = ("dump d all custom 20 {name} id x y vx vy d_temp d_epsp d_rho f_sph[4]\n"
       "dump_modify d format float %.15g\n")


@pytest.mark.parametrize("ranks,visc", [((1, 1), "balsara"), ((2, 2), "balsara"),
                                        ((2, 1), "balsara"), ((1, 1), "cullen"),
                                        ((2, 1), "cullen")])
def test_impact_restart_continues(tmp_path: Path, ranks, visc: str) -> None:
    """write_restart in the middle of the impact (contact starts near step 36) and read_restart
    (also on another rank count) continue as the uninterrupted run; the memory of the
    cullen switch (its share and last divergence per atom) goes with the restart file."""
    head, styles = split_sphere_deck(visc)
    straight = head + "run 80\n" + OUT.format(name="straight.dump") + "run 60\n"
    first = head + "run 80\nwrite_restart half.restart\n"
    second = (RESTART_VARIABLES.format(visc=visc) + "read_restart half.restart\n"
              "neighbor 0.2e-6 bin\n"
              "neigh_modify every 1 delay 0 check yes\n" + styles + "\n"
              + OUT.format(name="resumed.dump") + "run 60\n")
    for text, name, n in ((straight, "in.straight", ranks[0]), (first, "in.first", ranks[0]),
                          (second, "in.second", ranks[1])):
        result = run_text(text, tmp_path, nprocs=n, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
    # to round-off: the resumed run builds its neighbour lists at other steps than the
    # straight one (and another rank count sums in another order), so its pairs come in
    # another order
    compare_last_frames(tmp_path, 140, 140, 1e-10)


def test_impact_data_file_continues(tmp_path: Path) -> None:
    """write_data keeps the per-atom state (density, temperature, stress, plastic strain,
    mass); read_data into a predefined state fix continues as the uninterrupted run."""
    head, styles = split_sphere_deck()
    straight = head + "run 80\n" + OUT.format(name="straight.dump") + "run 60\n"
    first = head + "run 80\nwrite_data half.data\n"
    second = (RESTART_VARIABLES.format(visc="balsara") + DATA_SETUP + STATE
              + "read_data half.data fix sph_STATE NULL sph_STATE\n"
              "neighbor 0.2e-6 bin\nneigh_modify every 1 delay 0 check yes\n"
              + styles + "\n" + OUT.format(name="resumed.dump") + "run 60\n")
    for text, name in ((straight, "in.straight"), (first, "in.first"), (second, "in.second")):
        result = run_text(text, tmp_path, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
    compare_last_frames(tmp_path, 140, 60, 1e-12)
