"""Contact from the moment the surfaces touch, axial momentum at the axis, the zero-pressure
start in any deck order, the energy watchdog."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from axisph.dump import read_dump
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from conftest import EXAMPLES, run_deck, run_text

IMPACT = EXAMPLES / "cold-spray-al-ti" / "in.impact"
AL = ("rho0 2700 cv 880 conduction 209 eos mie 73e9 2.0 shear 24.8e9 "
      "strength johnson/cook 148.4e6 345.5e6 0.183 0.001 0.895 903 293.15 1.0")
TWO_PI = 2.0 * np.pi

SPHERE = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq 0.5e-6 origin 0.5 0.5 0.0
region box block 0 60 -60 60 -0.5 0.5
create_box 1 box
region ball sphere 0 0 0 10e-6 units box
create_atoms 1 region ball
neighbor 0.1e-6 bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric 0.5e-6
pair_style axisph {pair}
pair_coeff 1 1 {material}
{state}
variable pz equal mass(all)*vcm(all,y)
variable mc equal mass(all)*6400
thermo_style custom step time v_pz v_mc
thermo_modify format float %.12g
thermo 100
run 1100
"""


RING = "region ring block 4e-6 6e-6 -3e-6 5e-6 -0.5 0.5 units box\n"


@pytest.mark.parametrize("pair", ["", "momentum shepard", "viscosity monaghan 1 2 0.01",
                                  "viscosity cullen 1 2 0.01",
                                  "artstress 0 4", "artcond 1"])
@pytest.mark.parametrize("state", [RING + "set region ring d_temp 354",
                                   RING + "set region ring d_rho 2750"])
def test_isolated_body_keeps_its_axial_momentum(tmp_path: Path, pair: str, state: str) -> None:
    # a free sphere at rest with a hot or compressed ring off the axis: the waves reach the
    # particles next to the axis (and their mirror images) within a few ns; over 50 ns
    # the axial momentum stays at round-off of m c
    result = run_text(SPHERE.format(pair=pair, material=AL, state=state), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert table["Time"][-1] > 50e-9
    assert np.max(np.abs(table["v_pz"])) < 1e-12 * table["v_mc"][0]



def test_isolated_body_keeps_its_axial_momentum_shepard_cullen(tmp_path: Path) -> None:
    # the Shepard momentum form with the cullen switch, hot ring (with the compressed ring
    # this pair of options drifts by more than the watchdog's 5 % within 6 ns: the Shepard
    # form does not conserve energy exactly and cullen damps less)
    pair = "momentum shepard viscosity cullen 1 2 0.01"
    result = run_text(SPHERE.format(pair=pair, material=AL,
                                    state=RING + "set region ring d_temp 354"), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert table["Time"][-1] > 50e-9
    assert np.max(np.abs(table["v_pz"])) < 1e-12 * table["v_mc"][0]


HOT = SPHERE.replace("run 1100", """
compute pmax all reduce max f_sph[3]
compute pmin all reduce min f_sph[3]
compute vmax all reduce max vy
thermo_style custom step c_pmax c_pmin c_vmax
run 200""")


@pytest.mark.parametrize("before,pair", [("", ""), ("balance 1.0 shift x 5 1.1", ""),
                                         ("run 0", ""), ("", "viscosity cullen 1 2 0.01")])
def test_hot_body_starts_at_zero_pressure_in_any_deck_order(tmp_path: Path, before: str,
                                                            pair: str) -> None:
    # the zero-pressure density follows the temperature set after commands that initialise
    # LAMMPS (balance, run 0): the hot sphere starts and stays at rest without pressure
    # (at 293 K density it would carry Gamma rho C_V dT = 0.86 GPa)
    state = before + "\nset group all d_temp 473.15"
    result = run_text(HOT.format(pair=pair, material=AL, state=state), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert np.max(np.abs(table["c_pmax"])) < 1e3 and np.max(np.abs(table["c_pmin"])) < 1e3
    assert np.max(np.abs(table["c_vmax"])) < 1e-6


BLOCKS = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq 0.5e-6 origin 0.5 0.5 0.0
region box block -5 40 -40 40 -0.5 0.5
create_box 2 box
region top block 0 20 2 22 -0.5 0.5
region bot block 0 20 -20 0 -0.5 0.5
create_atoms 1 region top
create_atoms 2 region bot
group top type 1
group bot type 2
neighbor 0.1e-6 bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph planar 0.5e-6 temp 400
pair_style axisph {pair}
pair_coeff 1 1 {material}
pair_coeff 2 2 {material}
velocity top set 0 -{v} 0 units box
compute vtop top reduce ave vy
compute vbot bot reduce ave vy
compute temp all property/atom d_temp
compute ttop top reduce max c_temp
compute tbot bot reduce max c_temp
compute ytop top reduce min y
compute ybot bot reduce max y
variable gap equal c_ytop-c_ybot
thermo_style custom step time c_vtop c_vbot c_ttop c_tbot v_gap f_sph[6] f_sph[13]
thermo_modify format float %.12g
thermo 10
run {steps}
"""


def test_contact_starts_when_the_surfaces_touch(tmp_path: Path) -> None:
    # two blocks one spacing apart (particle surfaces 0.5 um apart) close at 100 m/s: until
    # the rows are one spacing apart nothing slows the block or heats either one
    result = run_text(BLOCKS.format(pair="", material=AL, v=100.0, steps=400), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    t = thermo_tables(result.output)[-1]
    before = t["v_gap"] > 0.5e-6 + 1e-9
    assert np.count_nonzero(before) > 5
    assert np.allclose(t["c_vtop"][before], -100.0, rtol=1e-9, atol=0.0)
    assert np.all(t["c_ttop"][before] - 400.0 < 1e-9) and np.all(t["c_tbot"][before] - 400.0 < 1e-9)
    assert np.all(t["f_sph[13]"][before] == 0.0)
    # the contact then stops the block (the surface rows do not pass through each other)
    after = t["v_gap"] < 0.5e-6
    assert np.any(after) and np.min(t["v_gap"]) > 0.3e-6
    assert t["c_vtop"][-1] > -90.0


def test_elastic_bodies_bounce_without_viscosity(tmp_path: Path) -> None:
    # no viscosity at all: the contact alone passes the momentum of the block to the equal
    # one at rest (an elastic collision exchanges their velocities) and lets go
    material = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9"
    result = run_text(BLOCKS.format(pair="viscosity monaghan 0 0 0.01", material=material, v=20.0,
                                    steps=3000), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    t = thermo_tables(result.output)[-1]
    assert t["c_vbot"][-1] < -17.0 and abs(t["c_vtop"][-1]) < 3.0 and t["v_gap"][-1] > 0.5e-6


@pytest.mark.parametrize("art", ["artstress 0 4", ""])
def test_elastic_bodies_without_viscosity_keep_their_energy(tmp_path: Path, art: str) -> None:
    # the same bounce at the reference temperature (no thermal pressure): kinetic plus
    # internal energy stays within 1 % of the kinetic energy over 143 ns, with the default
    # artificial stress too (its work over each kick is its force times the mean of the
    # velocities before and after it; booked with those before alone, the blocks lost a
    # quarter of their kinetic energy)
    material = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9"
    text = BLOCKS.format(pair=f"viscosity monaghan 0 0 0.01 {art}", material=material,
                         v=20.0, steps=3000).replace("f_sph[6] f_sph[13]",
                                                     "f_sph[6] f_sph[13] f_sph[4]")
    result = run_text(text.replace("temp 400", "temp 293.15 energy 1"), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    t = thermo_tables(result.output)[-1]
    energy = t["f_sph[6]"]
    assert abs(energy[-1] - energy[0]) < 0.01 * t["f_sph[4]"][0]


@pytest.mark.parametrize("geometry", ["planar", "axisymmetric"])
def test_damped_contact_heats_by_the_work_of_its_forces(tmp_path: Path, geometry: str) -> None:
    # the blocks meet at 20 m/s with the contact damped at 0.3 of critical: the damping
    # forces are pairwise, so the axial momentum stays at round-off of m v (mirror images
    # included), and the heat they give is the kinetic energy they take, so the energy
    # changes no more than without damping; without damping no contact heat at all
    material = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9"
    runs = {}
    for zeta in (0.0, 0.3):
        text = BLOCKS.format(pair="", material=material, v=20.0, steps=2000)
        text = text.replace("axisph planar", f"axisph {geometry}").replace(
            "velocity top", f"pair_coeff 1 2 contact damping {zeta}\n"
            "variable pz equal mass(all)*vcm(all,y)\nvelocity top").replace(
            "f_sph[6] f_sph[13]", "f_sph[6] f_sph[13] f_sph[4] f_sph[10] f_sph[15] v_pz")
        result = run_text(text, tmp_path, name=f"in.{zeta}")
        assert result.returncode == 0, result.output[-2000:]
        runs[zeta] = thermo_tables(result.output)[-1]
    plain, damped = runs[0.0], runs[0.3]
    kinetic = damped["f_sph[4]"][0]
    # apart, the damped contact does nothing: the block moves at its speed, nothing heats
    apart = damped["v_gap"] > 0.5e-6 + 1e-9
    assert np.count_nonzero(apart[:20]) == 20
    assert np.allclose(damped["c_vtop"][:20], -20.0, rtol=1e-12, atol=0.0)
    assert np.all(damped["f_sph[10]"][:20] == 0.0)
    assert np.all(plain["f_sph[10]"] == 0.0)
    heat = damped["f_sph[10]"][-1]
    assert 0.01 * kinetic < heat < 0.2 * kinetic
    assert np.all(np.diff(damped["f_sph[10]"]) >= 0.0)
    # the drift (a share of the kinetic energy here)
    assert abs(damped["f_sph[15]"][-1]) < 0.005
    assert abs(damped["f_sph[15]"][-1]) < abs(plain["f_sph[15]"][-1]) + 0.002
    pz = damped["v_pz"]
    assert np.max(np.abs(pz - pz[0])) < 1e-12 * abs(pz[0])
    # the damped blocks part slower
    assert damped["c_vbot"][-1] > plain["c_vbot"][-1]


def test_no_heating_before_contact_in_the_impact(tmp_path: Path) -> None:
    # M2 at level 1 to just before the first geometric contact: no particle of either body
    # warmer (or colder) than its start by more than 1 K
    run_deck(IMPACT, tmp_path, level=1, tend=0.0, tdump=1e-9, dump="contact.dump",
             restart=0, v=550.0)
    frame = read_dump(tmp_path / "contact.dump")[0]
    # the clock starts at the first contact, the frame is the first step after it: the
    # rows that touched in that step are the only ones to have warmed (adiabatic
    # compression of the first contact); all others must be at their start temperature
    al, ti = frame["type"] == 1, frame["type"] == 2
    away = frame["y"] > 0.5e-6
    assert np.max(np.abs(frame["d_temp"][al & away] - 473.15)) < 1.0
    assert np.max(np.abs(frame["d_temp"][ti & (frame["y"] < -0.5e-6)] - 273.15)) < 1.0


def test_every_run_reports_its_energy_change(tmp_path: Path) -> None:
    result = run_text(HOT.format(pair="", material=AL, state="set group all d_temp 473.15"),
                      tmp_path)
    lines = [line for line in result.output.splitlines()
             if line.startswith("Fix axisph energy: change")]
    assert len(lines) == 1 and "% of the reference energy" in lines[0]


def test_energy_watchdog_stops_a_run_that_gains_energy(tmp_path: Path) -> None:
    # the paper's Shepard heat flux gains heat at a hot spot next to the axis
    deck = (SPHERE.replace("fix sph all axisph axisymmetric 0.5e-6",
                           "fix sph all axisph axisymmetric 0.5e-6 energy 0.01")
            .format(pair="heatflux shepard", material=AL,
                    state="region spot block 0 1e-6 -1e-6 1e-6 -0.5 0.5 units box\n"
                          "set region spot d_temp 2000"))
    result = run_text(deck, tmp_path)
    assert result.returncode != 0
    assert "energy drift" in result.error and "tolerance 1 %" in result.error


TORN = SPHERE.replace("fix sph all axisph axisymmetric 0.5e-6",
                      "fix sph all axisph axisymmetric 0.5e-6 torn {torn}").replace(
    "thermo_style custom step time v_pz v_mc",
    "compute vmax all reduce max vy\n"
    "thermo_style custom step time f_sph[4] f_sph[6] f_sph[17] f_sph[18] c_vmax").replace(
    "run 1100", "run 200")
HOLE = ("region hole block 4e-6 5e-6 -0.5e-6 0.5e-6 -0.5 0.5 units box\n"
        "set region hole d_rho 1200")


@pytest.mark.parametrize("torn", ["stop", "erode"])
def test_torn_particles_carry_no_stress(tmp_path: Path, torn: str) -> None:
    # an elastic sphere at rest whose particles in a ring are stretched to 0.44 rho0: by
    # default the run stops naming the tear; with torn erode those particles are torn,
    # keep their density and pull on nothing, so the sphere stays at rest with its energy
    deck = TORN.format(torn=torn, pair="",
                       material=AL.split(" strength")[0] + " strength elastic",
                       state=HOLE)
    result = run_text(deck, tmp_path)
    if torn == "stop":
        assert result.returncode != 0
        assert "torn apart" in result.output and "torn erode" in result.output
        return
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert np.all(table["f_sph[18]"][1:] == 4) and np.all(table["f_sph[17]"][1:] == 4)
    assert np.all(table["f_sph[4]"] == 0.0) and np.all(table["c_vmax"] == 0.0)
    assert np.all(table["f_sph[6]"] == table["f_sph[6]"][0])
    assert "4 particles torn at the end of the run" in result.output


def test_a_torn_particle_is_a_free_fragment(tmp_path: Path) -> None:
    # the torn ring of the test above set moving and hot: in no pair, it keeps its velocity
    # and temperature (no force, no conduction) and its Shepard sum is its own term alone
    state = (HOLE + "\ngroup hole region hole\nvelocity hole set 0 50 0 units box\n"
             "set group hole d_temp 600\n"
             "dump d all custom 200 torn.dump id x y vx vy d_temp d_rho mass f_sph[2]\n"
             "dump_modify d format float %.15g")
    deck = TORN.format(torn="erode", pair="", material=AL.split(" strength")[0]
                       + " strength elastic", state=state)
    result = run_text(deck, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    frame = read_dump(tmp_path / "torn.dump")[-1]
    hole = frame["d_rho"] < 1300.0
    assert np.count_nonzero(hole) == 4
    assert np.all(frame["vy"][hole] == 50.0) and np.all(frame["vx"][hole] == 0.0)
    assert np.all(frame["d_temp"][hole] == 600.0)
    h = 2.0 * 0.5e-6
    w0 = 10.0 / (7.0 * np.pi * h * h)
    own = w0 * frame["mass"][hole] / (frame["d_rho"][hole] * frame["x"][hole])
    assert np.allclose(frame["f_sph[2]"][hole], own, rtol=1e-12)
    # the rest of the body sees a hole: its particles next to the ring miss the torn ones
    rest = ~hole & (frame["x"] > 2e-6) & (frame["x"] < 8e-6) & (np.abs(frame["y"]) < 1e-6)
    assert frame["f_sph[2]"][rest].min() < 0.95


LONE = (SPHERE.replace("region ball sphere 0 0 0 10e-6 units box",
                       "region ball sphere 0 0 0 5e-6 units box")
        .replace("create_atoms 1 region ball",
                 "create_atoms 1 region ball\ncreate_atoms 1 single 10e-6 28e-6 0 units box")
        .replace("thermo_style custom step time v_pz v_mc",
                 "thermo_style custom step time atoms f_sph[6]\nthermo_modify lost ignore")
        .replace("run 1100", "run 300"))


@pytest.mark.parametrize("outside", ["stop", "remove"])
def test_a_fragment_leaving_the_box(tmp_path: Path, outside: str) -> None:
    # a lone particle flying out of the top of the box at 1 km/s: by default the run stops
    # naming it; with outside remove it leaves, and the energy balance counts what it took
    state = ("region far block 8e-6 12e-6 26e-6 30e-6 -0.5 0.5 units box\n"
             "group far region far\nvelocity far set 0 1000 0 units box\n"
             f"fix_modify sph outside {outside}")
    deck = LONE.format(pair="", material=AL.split(" strength")[0] + " strength elastic",
                       state=state)
    result = run_text(deck, tmp_path)
    if outside == "stop":
        assert result.returncode != 0
        assert "left the box" in result.output and "outside remove" in result.output
        return
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    atoms = table["Atoms"]
    assert atoms[0] - 1 == atoms[-1]
    assert "1 atoms left the box in this run and were removed" in result.output
    # the fragment carried nearly all the kinetic energy; the balance with it removed holds
    # to the rest sphere's round-off
    line = next(x for x in result.output.splitlines() if x.startswith("Fix axisph energy"))
    percent = float(line.split("(")[1].split("%")[0])
    assert abs(percent) < 0.01
    assert table["f_sph[6]"][-1] < 0.01 * table["f_sph[6]"][0]


def test_isolated_body_with_free_fragments_keeps_its_axial_momentum(tmp_path: Path) -> None:
    # torn erode: the torn ring of the tests above (in no pair) inside a sphere whose
    # compressed ring sends waves past it; over 50 ns the axial momentum stays at round-off
    deck = SPHERE.replace("fix sph all axisph axisymmetric 0.5e-6",
                          "fix sph all axisph axisymmetric 0.5e-6 torn erode")
    state = RING + "set region ring d_rho 2750\n" + HOLE
    result = run_text(deck.format(pair="", material=AL, state=state), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    assert "4 particles torn at the end of the run" in result.output
    table = thermo_tables(result.output)[-1]
    assert table["Time"][-1] > 50e-9
    assert np.max(np.abs(table["v_pz"])) < 1e-12 * table["v_mc"][0]


def test_viscous_heat_per_atom_sums_to_the_total(tmp_path: Path) -> None:
    # the compressed ring sends waves through the free sphere: the per-atom tally of the
    # viscosity's heat (d_qvisc, per mass) summed over 2 pi r m is vector element 9
    deck = SPHERE.format(pair="", material=AL, state=RING + "set region ring d_rho 2750").replace(
        "thermo_style custom step time v_pz v_mc",
        "variable q atom mass*d_qvisc\ncompute q all reduce sum v_q\n"
        "variable qsum equal 2*PI*c_q\n"
        "thermo_style custom step time f_sph[9] v_qsum").replace("run 1100", "run 300")
    result = run_text(deck, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert table["f_sph[9]"][-1] > 0.0
    assert np.allclose(table["v_qsum"], table["f_sph[9]"], rtol=1e-10, atol=0.0)


def test_artificial_stress_work_is_stored_not_heat(tmp_path: Path) -> None:
    # a free elastic sphere whose ring is stretched (below rho0: in tension): with the
    # artificial stress (the default) its work (d_qart, per mass) is not zero and is part
    # of the internal energy, so the energy drift stays that of the same run without it
    elastic = AL.split(" strength")[0] + " strength elastic"
    drifts = {}
    for pair in ("artstress 0 4", ""):
        deck = SPHERE.format(pair=pair, material=elastic,
                             state=RING + "set region ring d_rho 2650").replace(
            "thermo_style custom step time v_pz v_mc",
            "variable q atom mass*d_qart\ncompute q all reduce sum v_q\n"
            "variable qsum equal 2*PI*c_q\n"
            "thermo_style custom step time f_sph[4] f_sph[15] v_qsum").replace("run 1100",
                                                                            "run 400")
        result = run_text(deck, tmp_path)
        assert result.returncode == 0, result.output[-2000:]
        table = thermo_tables(result.output)[-1]
        drifts[pair] = np.max(np.abs(table["f_sph[15]"]))
        work = np.max(np.abs(table["v_qsum"]))
        assert work == 0.0 if pair else work > 1e-2 * np.max(table["f_sph[4]"])
    assert drifts[""] <= drifts["artstress 0 4"]


def test_artificial_conductivity_moves_heat_and_keeps_energy(tmp_path: Path) -> None:
    # a free elastic sphere without conduction whose ring is hot (and at rest at its
    # zero-pressure density): without the artificial conductivity nothing happens; with it
    # heat flows from the ring to its neighbours (the ring cools, the coldest particle
    # warms) and the energy drift stays below 1e-4 of the heat that would even out the
    # temperatures (the watchdog's reference)
    elastic = AL.replace("conduction 209", "conduction 0").split(" strength")[0] + \
        " strength elastic"
    tables = {}
    for pair in ("artcond 1", "artcond 0"):
        deck = SPHERE.format(pair=pair, material=elastic,
                             state=RING + "set region ring d_temp 393.15").replace(
            "thermo_style custom step time v_pz v_mc",
            "variable t atom d_temp\ncompute tmax all reduce max v_t\n"
            "compute tmin all reduce min v_t\n"
            "thermo_style custom step time f_sph[15] c_tmax c_tmin").replace(
            "run 1100", "run 400")
        result = run_text(deck, tmp_path)
        assert result.returncode == 0, result.output[-2000:]
        tables[pair] = thermo_tables(result.output)[-1]
    on, off = tables["artcond 1"], tables["artcond 0"]
    assert np.all(off["c_tmax"] == 393.15) and np.all(off["c_tmin"] == 293.15)
    assert on["c_tmax"][-1] < 393.15 - 10.0 and on["c_tmin"][-1] > 293.15
    assert np.max(np.abs(on["f_sph[15]"])) < 1e-4


TWO_MATERIALS = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq 0.5e-6 origin 0.5 0.5 0.0
region box block 0 30 -30 30 -0.5 0.5
create_box 2 box
region ball sphere 0 0 0 8e-6 units box
create_atoms 1 region ball
region top block INF INF 0 INF -0.5 0.5 units box
set region top type 2
neighbor 0.1e-6 bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric 0.5e-6 energy 0.1
pair_style axisph viscosity monaghan 0 0 0.01 artcond {artcond}
pair_coeff 1 1 {al}
pair_coeff 2 2 {al2}
pair_coeff 1 2 same
region ring block 2e-6 4e-6 -2e-6 2e-6 -0.5 0.5 units box
set region ring d_rho 2750
dump d all custom 10 t.dump id d_temp f_sph[3]
dump_modify d format float %.17g
run 100
"""


def test_artificial_conductivity_moves_no_heat_at_equal_temperatures(tmp_path: Path) -> None:
    # one elastic body of two materials with different specific heats, without viscosity,
    # at its reference temperature, with pressure jumps (a compressed ring across the
    # boundary of the materials): its temperatures stay within 0.05 K of the start (the
    # round-off of the energy update), and the artificial conductivity, driven by
    # temperature differences, changes them by less than 0.1 K (driven by the jump of
    # c_v T at the materials' boundary it would move 58 K in 100 steps); without viscosity
    # the compressed ring's energy drifts by about 5 % of the reference energy in these 100
    # steps (4 % without the artificial stress; the axis, docs/verification-energy.md), hence
    # the watchdog's wider tolerance
    elastic = AL.split(" strength")[0] + " strength elastic"
    al2 = elastic.replace("cv 880", "cv 500")
    temps = {}
    for artcond in (1, 0):
        folder = tmp_path / str(artcond)
        folder.mkdir()
        result = run_text(TWO_MATERIALS.format(al=elastic, al2=al2, artcond=artcond), folder)
        assert result.returncode == 0, result.output[-2000:]
        frames = read_dump(folder / "t.dump")
        assert np.ptp(frames[-1]["f_sph[3]"]) > 1e8
        temps[artcond] = [f["d_temp"][np.argsort(f["id"])] for f in frames]
    for on, off in zip(temps[1], temps[0]):
        assert np.max(np.abs(off - 293.15)) < 0.05
        assert np.max(np.abs(on - off)) < 0.1



COMPRESSED = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0.0
region box block {xlo} 30e-6 -15e-6 15e-6 -0.5 0.5 units box
create_box 1 box
region ball sphere {centre} 0 0 8e-6 units box
create_atoms 1 region ball
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph {geometry} {dx} energy 1 kappa1 {kappa1}
pair_style axisph viscosity monaghan 0 0 0.01
pair_coeff 1 1 {material}
region ring block {inner} {outer} -2e-6 2e-6 -0.5 0.5 units box
set region ring d_rho 2750
thermo_style custom step time f_sph[15]
thermo_modify format float %.10g norm no
run {steps}
"""


SQUEEZE = """
units si
dimension 2
atom_style atomic
boundary f f p
lattice sq 0.4e-6 origin 0.5 0.5 0
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
neighbor 0.08e-6 bin
fix sph all axisph {geometry} 0.4e-6 kappa1 {kappa1} energy 1
pair_style axisph
pair_coeff * * rho0 2700 cv 880 eos mie 73e9 2 shear 24.8e9
velocity all ramp vy 100 -100 y 0 3.2e-6 units box
thermo_style custom step f_sph[15]
thermo_modify format float %.10g
thermo {steps}
dump d all custom {steps} squeeze.dump id d_qvisc
run {steps}
"""


@pytest.mark.parametrize("geometry", ["planar", "axisymmetric"])
def test_squeezed_block_keeps_its_energy_with_the_viscosity(tmp_path: Path,
                                                           geometry: str) -> None:
    # an elastic block of 8 x 8 particles squeezed from rest at +-100 m/s, every particle
    # within the support of a free surface or the axis; the viscosity turns a third of the
    # kinetic energy into heat within five steps. Over 0.45 ns the energy error is 0.54 %
    # (planar) and 0.51 % (axisymmetric) of the kinetic energy at kappa1 0.3 and 0.035 %,
    # 0.010 % at 0.03, with the kinetic energy of the mean velocity of each kick and the
    # viscous heat over the kick; with the velocities after the kick and the heat of
    # those before it, 8.1 % and 7.6 % at 0.3, falling only as the step (0.65 %, 0.58 %);
    # no particle's viscous heat is negative
    drift = {}
    for kappa1, steps in ((0.3, 12), (0.03, 120)):
        folder = tmp_path / f"k{kappa1}"
        folder.mkdir()
        result = run_text(SQUEEZE.format(geometry=geometry, kappa1=kappa1, steps=steps), folder)
        assert result.returncode == 0, result.output[-2000:]
        drift[kappa1] = abs(thermo_tables(result.output)[-1]["f_sph[15]"][-1])
        heat = read_dump(folder / "squeeze.dump")[-1]["d_qvisc"]
        assert heat.min() >= 0.0 and heat.max() > 0.0
    assert drift[0.3] < 0.01
    assert drift[0.03] < drift[0.3] / 12.0


@pytest.mark.parametrize("geometry", ["planar", "axisymmetric"])
def test_inviscid_energy_error_away_from_the_axis_is_that_of_the_time_step(
        tmp_path: Path, geometry: str) -> None:
    # an elastic disc (planar) or torus (axisymmetric, at r = 12-28 um, no mirror images)
    # with a ring compressed by 1.85 % and no viscosity: the scheme conserves kinetic plus
    # internal energy but for the error of the time integration, so that sixteen times
    # shorter steps over the same 5 ns leave less than a fifth of the drift (measured
    # 0.03 and 0.04); a force that is not the adjoint of the strain rate leaves a drift that
    # does not shrink with the step (at the axis, where the mirror images are exact for
    # uniform states but not the adjoint: 3.2 % and 2.2 % of the ring's stored energy)
    place = ({"xlo": -15e-6, "centre": 0.0, "inner": 2e-6, "outer": 4e-6}
             if geometry == "planar" else
             {"xlo": 0.0, "centre": 20e-6, "inner": 19e-6, "outer": 21e-6})
    material = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9 strength elastic"
    drift = {}
    for kappa1, steps in ((0.3, 100), (0.01875, 1600)):
        deck = COMPRESSED.format(geometry=geometry, kappa1=kappa1, steps=steps, dx="0.5e-6",
                                 skin="0.1e-6", material=material, **place)
        result = run_text(deck, tmp_path, name=f"in.{kappa1}")
        assert result.returncode == 0, result.output[-2000:]
        drift[kappa1] = thermo_tables(result.output)[-1]["f_sph[15]"][-1]
    assert 1e-3 < abs(drift[0.3]) < 0.03
    assert abs(drift[0.01875]) < 0.2 * abs(drift[0.3])

PUSHED = (SPHERE.replace("region ball sphere 0 0 0 10e-6 units box",
                         "region ball sphere 0 0 0 5e-6 units box")
          .replace("create_atoms 1 region ball",
                   "create_atoms 1 region ball\ncreate_atoms 1 single 10e-6 25e-6 0 units box")
          .replace("thermo_style custom step time v_pz v_mc",
                   "thermo_style custom step time atoms\nthermo_modify lost ignore")
          .replace("run 1100", "run 400"))


@pytest.mark.parametrize("pushed", ["lone", "body"])
def test_only_a_lone_fast_fragment_leaves_with_outside_remove(tmp_path: Path,
                                                               pushed: str) -> None:
    # everything starts at rest; a force drives the lone particle, or the whole sphere, out
    # of the top of the box at far more than 3 times the speed at the start (1 m/s): the
    # lone fragment is removed, the sphere's particles (among neighbours) stop the run
    group = ("region far block 8e-6 12e-6 23e-6 27e-6 -0.5 0.5 units box\ngroup far region far"
             if pushed == "lone" else "group far region ball")
    state = (f"{group}\nfix push far addforce 0 3e-3 0\n"
             "fix_modify sph outside remove")
    deck = PUSHED.format(pair="", material=AL.split(" strength")[0] + " strength elastic",
                         state=state)
    result = run_text(deck, tmp_path)
    if pushed == "body":
        assert result.returncode != 0
        assert "left the box" in result.output and "times the largest speed" in result.output
        return
    assert result.returncode == 0, result.output[-2000:]
    atoms = thermo_tables(result.output)[-1]["Atoms"]
    assert atoms[0] - 1 == atoms[-1]


@pytest.mark.parametrize("speed", [1000, 1500])
def test_converged_rings_with_their_area_keep_the_bodies_apart(tmp_path: Path,
                                                               speed: int) -> None:
    """The same scene with pair_style axisph ringarea 1.5: an Al ring converged on the axis
    to less than 2/3 of its start radius weighs in the Ti's overlap with its own area
    m / (1.5 rho0 r) instead of D^2, and the gradient of that overlap pushes it away from the
    axis. The bodies stay apart (to 40 ns: the other body's share of a kernel sum at most
    0.46 and 0.47, energy drift +0.18 and +0.46 %; with the default the share reaches the
    embed check's 0.85 at 4.7 and 3.2 ns)."""
    result = run_lammps(EXAMPLES / "stability-map" / "in.map",
                        {"v": speed, "ringarea": 1.5, "tend": 10e-9, "tdump": 10e-9},
                        cwd=tmp_path, timeout=300)
    assert result.returncode == 0, result.output[-2000:]
    tables = [t for t in thermo_tables(result.output) if "f_sph[12]" in t]
    assert max(float(np.max(t["f_sph[12]"])) for t in tables) < 0.6
    drift = re.findall(r"drift \S+ \((\S+) % of the reference", result.output)
    assert abs(float(drift[-1])) < 1.0
    # no Ti particle of the two columns next to the axis above the lowest Al particle there
    frame = read_dump(tmp_path / "map.dump")[-1]
    near = frame["x"] < 2.0 * 10e-6 / 38    # the spacing of level 2
    al, ti = near & (frame["type"] == 1), near & (frame["type"] == 2)
    assert al.any() and ti.any()
    assert frame["y"][ti].max() < frame["y"][al].min()


def test_bodies_passing_through_each_other_on_the_axis_are_named(tmp_path: Path) -> None:
    """Al on Ti at 1000 m/s with the default contact (docs/stability.md): Al rings converge
    on the axis and push into the Ti there; the stop says so, with the area m / (rho r) of
    the converged rings (about r0 / r spacings squared)."""
    result = run_lammps(EXAMPLES / "stability-map" / "in.map", {"v": 1000, "tdump": 1e-9},
                        cwd=tmp_path, timeout=300)
    assert result.returncode != 0
    message = re.search(r"is inside another body at step \d+ .*?; it lies ([\d.]+) spacings "
                        r"from the axis, where rings have converged: a particle within its "
                        r"support has the area m / \(rho r\) of ([\d.]+) spacings squared",
                        result.error)
    assert message, result.error[-1500:]
    assert float(message.group(1)) < 4.0 and float(message.group(2)) > 2.0
