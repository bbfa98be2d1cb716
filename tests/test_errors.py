"""Bad input stops with one clear ERROR line naming the problem."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import run_text

BOX = """
units si
dimension {dim}
atom_style atomic
boundary {bnd}
lattice sq 0.4e-6 origin 0.5 0.5 0
region box block {lo} 8 0 8 -0.5 0.5
create_box 2 box
create_atoms 1 box
neighbor 0.08e-6 bin
"""
FIX = "fix sph all axisph axisymmetric 0.4e-6\n"
PAIR = "pair_style axisph\n"
COEFFS = ("pair_coeff 1 1 rho0 2700 cv 880 conduction 209\n"
          "pair_coeff 2 2 rho0 4500 cv 533 conduction 21.9\n")
RUN = "run 1\n"


def deck(fix=FIX, pair=PAIR, coeffs=COEFFS, run=RUN, dim=2, bnd="f f p", lo=0):
    return BOX.format(dim=dim, bnd=bnd, lo=lo) + fix + pair + coeffs + run


CASES = {
    "missing rho0": (deck(coeffs="pair_coeff * * cv 880 conduction 209\n"), "needs keyword rho0"),
    "missing cv": (deck(coeffs="pair_coeff * * rho0 2700\n"), "needs keyword cv"),
    "missing value": (deck(coeffs="pair_coeff 1 1 cv 880 rho0\n"), "rho0"),
    "negative conductivity": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 conduction -1\n"),
                              "conduction must be >= 0"),
    "zero cv": (deck(coeffs="pair_coeff * * rho0 2700 cv 0\n"), "cv must be > 0"),
    "negative rho0": (deck(coeffs="pair_coeff * * rho0 -2700 cv 880\n"), "rho0 must be > 0"),
    "bad number": (deck(coeffs="pair_coeff * * rho0 abc cv 880\n"), "abc"),
    "unknown material keyword": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 color red\n"),
                                 "Unknown pair_coeff axisph keyword: color"),
    "type 2 not set": (deck(coeffs="pair_coeff 1 1 rho0 2700 cv 880\n"), "pair coeffs are not set"),
    "contact on one type": (deck(coeffs=COEFFS + "pair_coeff 1 1 contact\n"),
                            "needs two different types"),
    "unknown contact keyword": (deck(coeffs=COEFFS + "pair_coeff 1 2 contact glue 1\n"),
                                "Unknown pair_coeff axisph contact keyword: glue"),
    "unknown interface rule": (deck(coeffs=COEFFS + "pair_coeff 1 2 contact conductivity mean\n"),
                               "unknown interface conductivity rule mean"),
    "zero hfac": (deck(pair="pair_style axisph hfac 0\n"), "hfac must be > 0"),
    "negative hfac": (deck(pair="pair_style axisph hfac -2\n"), "hfac must be > 0"),
    "unknown heatflux": (deck(pair="pair_style axisph heatflux fast\n"),
                         "heatflux must be conservative or shepard, got fast"),
    "unknown pair keyword": (deck(pair="pair_style axisph speed 2\n"),
                             "Unknown pair_style axisph keyword: speed"),
    "pair keyword without value": (deck(pair="pair_style axisph hfac\n"), "hfac"),
    "negative eta": (deck(pair="pair_style axisph eta -1\n"), "eta must be >= 0"),
    "zero spacing": (deck(fix="fix sph all axisph axisymmetric 0\n"), "spacing must be > 0"),
    "negative spacing": (deck(fix="fix sph all axisph planar -1e-6\n"), "spacing must be > 0"),
    "bad geometry": (deck(fix="fix sph all axisph spherical 0.4e-6\n"),
                     "geometry must be axisymmetric or planar, got spherical"),
    "fix arguments missing": (deck(fix="fix sph all axisph\n"), "fix axisph"),
    "unknown fix keyword": (deck(fix="fix sph all axisph planar 0.4e-6 speed 2\n"),
                            "Unknown fix axisph keyword: speed"),
    "kappa2 above 1": (deck(fix="fix sph all axisph planar 0.4e-6 kappa2 2\n"),
                       "kappa2 must be in (0,1]"),
    "negative temp": (deck(fix="fix sph all axisph planar 0.4e-6 temp -5\n"), "temp must be > 0"),
    "dimension 3": (BOX.format(dim=3, bnd="f f p", lo=0).replace("lattice sq", "lattice sc")
                    + FIX, "requires dimension 2"),
    "periodic radius": (deck(bnd="p f p"), "x is the radius and cannot be periodic"),
    "atoms at r < 0": (deck(lo=-4), "must be > 0"),
    "no state fix": (deck(fix=""), "Pair style axisph requires fix axisph"),
    "no pair style": (deck(pair="", coeffs=""), "Fix axisph requires pair_style axisph"),
    "two state fixes": (deck(fix=FIX + "fix sph2 all axisph planar 0.4e-6\n"),
                        "Only one fix axisph may be defined"),
    "unstable conduction step": (deck(fix="fix sph all axisph axisymmetric 0.4e-6 kappa2 0.5\n"),
                                 "unstable conduction step at atom"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input(tmp_path: Path, name: str) -> None:
    text, expected = CASES[name]
    result = run_text(text, tmp_path)
    assert result.returncode != 0, f"{name}: LAMMPS did not stop\n{result.output[-1500:]}"
    assert result.error is not None, result.output[-1500:]
    assert expected in result.error, f"{name}: {result.error}"

