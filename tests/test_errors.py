"""Bad input stops with one clear ERROR line naming the problem."""

from __future__ import annotations

from pathlib import Path

import pytest
from axisph.materials import pair_coeff_keywords
from axisph.thermo import thermo
from conftest import preamble, run_text


def box(dim: int = 2, bnd: str = "f f p", lo: int = 0) -> str:
    return preamble("0.4e-6", (lo, 8, 0, 8), types=2, skin="0.08e-6", boundary=bnd,
                    origin="0.5 0.5 0", dimension=dim)


FIX = "fix sph all axisph axisymmetric 0.4e-6\n"
PAIR = "pair_style axisph\n"
COEFFS = (f"pair_coeff 1 1 {pair_coeff_keywords('Al-paper', mechanics=False)}\n"
          f"pair_coeff 2 2 {pair_coeff_keywords('Ti-paper', mechanics=False)}\n")
RUN = "run 1\n"


def deck(fix=FIX, pair=PAIR, coeffs=COEFFS, run=RUN, dim=2, bnd="f f p", lo=0):
    return box(dim, bnd, lo) + fix + pair + coeffs + run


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
    "damping above 0.5": (deck(coeffs=COEFFS + "pair_coeff 1 2 contact damping 0.6\n"),
                          "damping must be in [0,0.5], got 0.6"),
    "negative damping": (deck(coeffs=COEFFS + "pair_coeff 1 2 contact damping -0.1\n"),
                         "damping must be in [0,0.5], got -0.1"),
    "damping of the stress contact": (
        deck(coeffs=COEFFS + "pair_coeff 1 2 contact stress damping 0.1\n"),
        "stiffness, friction and damping need the penalty contact, got stress"),
    "zero hfac": (deck(pair="pair_style axisph hfac 0\n"), "hfac must be > 0"),
    "negative hfac": (deck(pair="pair_style axisph hfac -2\n"), "hfac must be > 0"),
    "unknown heatflux": (deck(pair="pair_style axisph heatflux fast\n"),
                         "heatflux must be conservative or shepard, got fast"),
    "unknown pair keyword": (deck(pair="pair_style axisph speed 2\n"),
                             "Unknown pair_style axisph keyword: speed"),
    "pair keyword without value": (deck(pair="pair_style axisph hfac\n"), "hfac"),
    "negative eta": (deck(pair="pair_style axisph eta -1\n"), "eta must be >= 0"),
    "ringarea below 1": (deck(pair="pair_style axisph ringarea 0.5\n"),
                         "ringarea needs c >= 1 (0: off), got 0.5"),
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
    "dimension 3": (box(dim=3).replace("lattice sq", "lattice sc")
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

MAT = "pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 shear 24.8e9 {extra}\n"


def mech(extra="", pair=PAIR, fix=FIX):
    return deck(coeffs=MAT.format(extra=extra), pair=pair, fix=fix)


CASES.update({
    "negative shear": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 shear -1\n"),
                       "shear modulus must be >= 0"),
    "zero bulk modulus": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 0 2\n"),
                          "bulk modulus K must be > 0"),
    "negative Grueneisen": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 -2\n"),
                            "Grueneisen coefficient must be >= 0"),
    "negative Poisson ratio": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 1e9 2 "
                                           "shear 10e9\n"), "Poisson ratio"),
    "unknown eos": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos ideal 1 2\n"),
                    "unknown eos ideal"),
    "eos values missing": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9\n"),
                           "eos"),
    "shear without eos": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 shear 1e9\n"),
                          "shear needs an equation of state"),
    "pmin without eos": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 pmin -1e9 0.1\n"),
                         "pmin needs an equation of state"),
    "positive pmin": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 "
                                  "pmin 1e9 0.1\n"),
                      "pmin must be a tension (<= 0), got 1000000000"),
    "pmin value missing": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 pmin\n"),
                           "pmin (tensile cutoff)"),
    "pmin voids missing": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 "
                                       "pmin -1e9\n"), "pmin (void volume of separation)"),
    "zero pmin voids": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 "
                                    "pmin -1e9 0\n"), "pmin void volume must be > 0, got 0"),
    "strength without shear": (deck(coeffs="pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 "
                                           "strength constant 1e8\n"),
                               "a strength model needs eos and shear > 0"),
    "unknown strength": (mech("strength plastic 1"), "unknown strength model plastic"),
    "negative yield": (mech("strength constant -1"), "yield stress must be >= 0"),
    "johnson/cook missing values": (mech("strength johnson/cook 1e8 1e8 0.2"), "johnson/cook"),
    "johnson/cook Tm below Troom": (mech("strength johnson/cook 1e8 1e8 0.2 0.01 1 200 293.15 1"),
                                    "Tm = 200 must exceed Troom = 293.15"),
    "johnson/cook zero n": (mech("strength johnson/cook 1e8 1e8 0 0.01 1 900 293.15 1"),
                            "n and m must be > 0"),
    "johnson/cook zero epsdot0": (mech("strength johnson/cook 1e8 1e8 0.2 0.01 1 900 293.15 0"),
                                  "epsdot0 must be > 0"),
    "some materials without eos": (deck(coeffs="pair_coeff 1 1 rho0 2700 cv 880 eos mie 73e9 2\n"
                                               "pair_coeff 2 2 rho0 4500 cv 533\n"),
                                   "materials have an equation of state"),
    "bad momentum form": (mech(pair="pair_style axisph momentum fast\n"),
                          "momentum must be conservative or shepard, got fast"),
    "negative viscosity": (mech(pair="pair_style axisph viscosity -1 2 0.01\n"),
                           "viscosity needs alpha, beta >= 0 and eps > 0"),
    "viscosity values missing": (mech(pair="pair_style axisph viscosity 1\n"), "viscosity"),
    "unknown viscosity": (mech(pair="pair_style axisph viscosity sharp 1 2 0.01\n"),
                          "unknown viscosity sharp (use balsara, monaghan, cullen)"),
    "fmin of the paper's viscosity": (
        mech(pair="pair_style axisph viscosity monaghan 1 2 0.01 fmin 0.1\n"),
        "viscosity monaghan has no option fmin"),
    "decay of balsara": (mech(pair="pair_style axisph viscosity 1 2 0.01 decay 0.1\n"),
                         "viscosity balsara has no option decay"),
    "zero decay": (mech(pair="pair_style axisph viscosity cullen 1 2 0.01 decay 0\n"),
                   "viscosity decay 0: cullen: decay must be > 0, got 0"),
    "fmin above 1": (mech(pair="pair_style axisph viscosity cullen 1 2 0.01 fmin 2\n"),
                     "viscosity fmin 2: cullen: fmin must be in [0,1], got 2"),
    "bad torn": (mech(fix="fix sph all axisph axisymmetric 0.4e-6 torn later\n"),
                 "torn must be erode or stop, got later"),
    "kappa1 zero": (mech(fix="fix sph all axisph axisymmetric 0.4e-6 kappa1 0\n"),
                    "kappa1 must be in (0,1]"),
    "bad rhoratio": (mech(fix="fix sph all axisph axisymmetric 0.4e-6 rhoratio 2 0.5\n"),
                     "rhoratio needs 0 < lo < 1 < hi"),
    "motion group missing": (mech(fix="fix sph all axisph axisymmetric 0.4e-6 motion walls\n"),
                             "motion group walls does not exist"),
})

STATE = "fix sph_STATE all property/atom d_rho d_temp d_szz d_srr d_szr d_epsp {last}\n"
CASES.update({
    "state fix of another style": (deck(fix="fix sph_STATE all nve\n" + FIX),
                                   "fix sph_STATE exists and is not a fix property/atom"),
    "state fix without rmass": (deck(fix=STATE.format(last="d_epsdotp ghost yes") + FIX),
                                "fix sph_STATE must define rmass"),
    "state fix without ghost": (deck(fix=STATE.format(last="d_epsdotp rmass") + FIX),
                                "must be defined with 'ghost yes'"),
    "state fix lacks a property": (deck(fix=STATE.format(last="rmass ghost yes") + FIX),
                                   "per-atom property d_epsdotp is missing"),
    "second integrator": (deck(fix=FIX + "fix nve all nve\n"),
                          "fix nve (nve) integrates some of them too"),
    "second integrator on the motion group": (
        deck(fix="group left region box\nfix sph all axisph axisymmetric 0.4e-6 motion left\n"
                 "fix move left move linear 0 0 NULL\n"), "fix move (move) integrates"),
    "deforming box": (deck(fix=FIX + "fix squeeze all deform 1 y scale 0.9\n"),
                      "does not support fix squeeze (deform)"),
    "unknown heat scheme": (deck(fix="fix sph all axisph planar 0.4e-6 heat implicit\n"),
                            "heat must be explicit, subcycle or rkl2, got implicit"),
    "no step limit at all": (deck(coeffs="pair_coeff * * rho0 2700 cv 880\n"),
                             "no time step limit applies (no mechanics, no conduction)"),
    "negative artstress": (mech(pair="pair_style axisph artstress -1 4\n"),
                           "artstress needs eps >= 0 and n > 0, got -1 4"),
    "unknown loop form": (mech(pair="pair_style axisph loop fast\n"),
                          "loop must be vector or scalar, got fast"),
    "zero correction limit": (mech(pair="pair_style axisph correction 0\n"),
                              "correction needs 0 < qmin <= 1, got 0"),
    "correction limit above 1": (mech(pair="pair_style axisph correction 1.5\n"),
                                 "correction needs 0 < qmin <= 1, got 1.5"),
    "embed below one half": (mech(fix="fix sph all axisph axisymmetric 0.4e-6 embed 0.4\n"),
                             "embed must be in (0.5,1], got 0.4"),
    "atom leaves the box": (mech(extra="\nvelocity all set 2000 0 0 units box\nrun 400")
                            .replace("run 1\n", ""), "left the box at step"),
    "atom inside another body": (mech(extra="\ncreate_atoms 2 single 1.6e-6 1.6e-6 0 units box"),
                                 "is inside another body at step 0"),
    "units metal": (deck().replace("units si", "units metal"),
                    ("without force or energy conversion factors (si, cgs, micro, nano), got units"
                     " metal")),
})

# set-ups the fix can see are inconsistent (each stops at the start of the run)
SPHERE_STYLE = deck().replace("atom_style atomic", "atom_style sphere")
TRICLINIC = deck().replace("region box block 0 8 0 8 -0.5 0.5",
                           "region box prism 0 8 0 8 -0.5 0.5 1 0 0")
CASES.update({
    "duplicated atoms": (deck(fix="create_atoms 1 box\n" + FIX), "an atom created twice?"),
    "atom created twice between runs": (
        deck(run="run 1\ncreate_atoms 1 single 0.2e-6 0.2e-6 0 units box\nrun 1\n"),
        "an atom created twice?"),
    "spacing ten times the lattice": (deck(fix=FIX.replace("0.4e-6", "4e-6")),
                                      "do not match the spacing 4e-06 of fix axisph"),
    "spacing far below the lattice": (deck(fix=FIX.replace("0.4e-6", "1e-30")),
                                      "does not match the particles' spacing"),
    "masses of atom_style sphere": (SPHERE_STYLE, "masses of the atom style"),
    "triclinic box": (TRICLINIC, "requires an orthogonal box, this box is triclinic"),
    "shrink-wrapped box": (deck(bnd="f s p"), "the lower boundary of y is shrink-wrapped"),
    "fix group not all atoms": (deck(fix="region half block 0 4 INF INF INF INF\n"
                                         "group half region half\n"
                                         "fix sph half axisph axisymmetric 0.4e-6\n"),
                                "the group must be all"),
    "minimize": (mech().replace("run 1\n", "minimize 1e-6 1e-6 10 10\n"),
                 "does not support minimize"),
    "negative plastic strain": (mech().replace("run 1", "set group all d_epsp -1\nrun 1"),
                                "has d_epsp = -1 (must be finite and >= 0)"),
    "infinite stress": (mech().replace("run 1", "set group all d_szr 1e300\nrun 1"),
                        "has d_szr = 1e+300 (must be finite"),
    "negative temperature set": (deck(run="set group all d_temp -5\nrun 1\n"),
                             "must be finite and > 0"),
    "hfac below the spacing": (deck(pair="pair_style axisph hfac 0.4\n"),
                               "too short to reach the neighbours"),
    "refix with another ID": (deck(run="run 0\nunfix sph\nfix other all axisph axisymmetric "
                                       "0.4e-6\nrun 1\n"),
                              "define fix axisph with ID sph to continue with it"),
    "wall face twice": (mech().replace("run 1", "fix w all axisph/wall ylo 0 ylo 1\nrun 1"),
                        "face ylo given twice"),
    "wall unknown keyword": (mech().replace("run 1", "fix w all axisph/wall ylo 0 glue 1\nrun 1"),
                             "Unknown fix axisph/wall keyword: glue"),
    "wall damping above 0.5": (mech().replace("run 1", "fix w all axisph/wall ylo 0 damping 0.6\n"
                                                     "run 1"),
                               "damping must be in [0,0.5], got 0.6"),
    "negative wall damping": (mech().replace("run 1", "fix w all axisph/wall ylo 0 damping -0.1\n"
                                                    "run 1"),
                              "damping must be in [0,0.5], got -0.1"),
    "wall damping without value": (mech().replace("run 1", "fix w all axisph/wall ylo 0 damping"
                                                         "\nrun 1"),
                                   "fix axisph/wall damping"),
    "wall without faces": (mech().replace("run 1", "fix w all axisph/wall stiffness 2\nrun 1"),
                           "needs at least one face"),
    "wall in a heat-only scene": (deck(run="fix w all axisph/wall ylo 0\nrun 1\n"),
                                  "needs materials with an equation of state"),
    "atom behind the wall": (mech().replace("run 1", "fix w all axisph/wall ylo 1e-6\nrun 1"),
                             "starts behind the ylo wall"),
    "cylinder wall": (mech().replace("run 1", "fix w all axisph/wall xhi 3e-6\nrun 1"),
                      "is a cylinder in axisymmetric mode"),
    "wall on a periodic side": (mech().replace("run 1", "fix w all axisph/wall ylo 0\nrun 1")
                                .replace("boundary f f p", "boundary f p p"),
                                "face ylo of a periodic dimension"),
})


def test_error_cases_are_distinct() -> None:
    """Every case is a different input and expects its own message."""
    decks = [text for text, _ in CASES.values()]
    assert len(set(decks)) == len(decks) == len(CASES)
    print(f"{len(CASES)} distinct bad-input cases")


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input(tmp_path: Path, name: str) -> None:
    text, expected = CASES[name]
    result = run_text(text, tmp_path)
    assert result.returncode != 0, f"{name}: LAMMPS did not stop\n{result.output[-1500:]}"
    assert result.error is not None, result.output[-1500:]
    assert expected in result.error, f"{name}: {result.error}"



@pytest.mark.parametrize("geometry", ["axisymmetric", "planar"])
def test_eta_zero_conducts_with_finite_temperatures(tmp_path: Path, geometry: str) -> None:
    """eta = 0 (no regularisation of the conduction weight) is legal: a hot spot spreads,
    every temperature stays finite and the heat stays what it was."""
    run = ("region hot block 3 5 3 5 -0.5 0.5\nset region hot d_temp 393.15\n"
           "variable heat equal f_sph[7]\nrun 0\nvariable start equal ${heat}\n"
           "compute st all property/atom d_temp\ncompute tmax all reduce max c_st\n"
           "thermo_style custom step c_tmax v_heat\nrun 200\n"
           'print "check $(c_tmax) $(v_heat/v_start)"\n')
    text = deck(fix=FIX.replace("axisymmetric", geometry), pair="pair_style axisph eta 0\n",
                run=run)
    result = run_text(text, tmp_path)
    assert result.returncode == 0, result.output[-1500:]
    line = [x for x in result.output.splitlines() if x.startswith("check ")][-1].split()
    tmax, heat = float(line[1]), float(line[2])
    assert 293.15 < tmax < 393.0
    assert heat == pytest.approx(1.0, abs=1e-9)


def test_a_lone_particle_on_another_body_is_not_embedded(tmp_path: Path) -> None:
    """A particle of body 2 in the top row of body 1 between two of its atoms (a jet
    particle flung onto the plate: its own body gives only its own term) is not inside body
    1: the other body gives it 0.67 of a full kernel sum, below the embed limit, though 0.85
    of its own total (what the check measured before); one spacing below the surface it is
    inside and the run stops."""
    head = preamble("0.4e-6", (0, 8, 0, 12), types=2, skin="0.08e-6", origin="0.5 0.5 0",
                    atoms="region plate block 0 8 0 8 -0.5 0.5\ncreate_atoms 1 region plate")
    run = ("group lone type 2\ncompute w lone reduce max f_sph[2]\n"
           "thermo_style custom step f_sph[12] c_w\nthermo_modify format float %.6g\nrun 0\n")
    surface = run_text(head + "create_atoms 2 single 1.6e-6 3.0e-6 0 units box\n" + FIX
                       + PAIR + MAT.format(extra="") + run, tmp_path, name="in.surface")
    assert surface.returncode == 0, surface.output[-1500:]
    table = thermo(surface.output, ["f_sph[12]", "c_w"])
    part, total = table["f_sph[12]"][-1], table["c_w"][-1]
    assert 0.5 < part < 0.85 < part / total
    inside = run_text(head + "create_atoms 2 single 1.6e-6 2.6e-6 0 units box\n" + FIX
                      + PAIR + MAT.format(extra="") + run, tmp_path, name="in.inside")
    assert "is inside another body at step 0" in inside.output
    assert "the contact is too soft" in inside.output
    assert "rings have converged" not in inside.output


def test_a_dump_every_time_below_the_step_is_warned_of_once(tmp_path: Path) -> None:
    """LAMMPS writes a dump every/time whose interval is below the step at irregular steps,
    and can stop writing it when the step changes: fix axisph warns once for that dump, and
    not for one whose interval is longer than the step."""
    run = ("dump short all custom 1 short.dump id x y\ndump_modify short every/time 1e-13\n"
           "dump long all custom 1 long.dump id x y\ndump_modify long every/time 1e-9\n"
           "run 5\nrun 5\n")
    result = run_text(deck(coeffs=MAT.format(extra=""), run=run), tmp_path)
    assert result.returncode == 0, result.output[-1500:]
    warned = [x for x in result.output.splitlines() if "is written every" in x]
    assert len(warned) == 1, warned
    assert warned[0].startswith("WARNING: Fix axisph: dump short is written every 1e-13 ")
    assert "less than the step" in warned[0]
