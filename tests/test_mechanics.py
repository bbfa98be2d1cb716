"""Elastic-plastic mechanics against analytic limits."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from axisph.dump import read_dump
from axisph.materials import load, pair_coeff_keywords
from axisph.thermo import thermo
from conftest import EXAMPLES, preamble, run_deck, run_text

AL = load("Al-paper")
JC = AL.johnson_cook
AL_K, AL_MU, AL_RHO = AL.bulk_modulus, AL.shear_modulus, AL.rho0
# pair_coeff keywords of the Al: elastic, of constant yield 0.3 GPa (case M1), Johnson-Cook
AL_ELASTIC = pair_coeff_keywords(AL, conduction=False, elastic=True)
AL_M1 = pair_coeff_keywords(AL, conduction=False, yield_stress=0.3e9)
AL_JC = pair_coeff_keywords(AL, conduction=False)
C_L = np.sqrt((AL_K + 4.0 * AL_MU / 3.0) / AL_RHO)
PLATE = EXAMPLES / "elastic-impact" / "in.plate_impact"
SPHERE = EXAMPLES / "elastic-impact" / "in.sphere_wall"


def wave_front(frame, column, dx, plateau):
    """Axial position of the half-plateau point of -sig_zz in the upper disc, and the
    mean -sig_zz between 1 um above the interface and 1.5 um behind that front."""
    sel = np.abs(frame["x"] - column) < 0.6 * dx
    z, s = frame["y"][sel], -frame["f_sph[4]"][sel]
    up = z > 0
    order = np.argsort(z[up])
    z, s = z[up][order], s[up][order]
    k = int(np.argmax(s < 0.5 * plateau))
    front = float(np.interp(0.5 * plateau, [s[k], s[k - 1]], [z[k], z[k - 1]]))
    inner = (z > 1e-6) & (z < front - 1.5e-6)
    return front, float(np.mean(s[inner]))


@pytest.mark.parametrize("geometry,column", [("axisymmetric", 0.125e-6), ("planar", 10.125e-6)])
def test_elastic_plate_impact(tmp_path: Path, geometry: str, column: float) -> None:
    v = 10.0
    run_deck(PLATE, tmp_path, dx=0.25e-6, v=v, geometry=geometry, dump="plate.dump")
    frames = read_dump(tmp_path / "plate.dump")
    plateau = AL_RHO * C_L * v
    fronts = []
    for f in frames:
        if 0.45e-9 < f.time < 1.3e-9:
            front, level = wave_front(f, column, 0.25e-6, plateau)
            fronts.append((f.time, front))
            # the stress plateau behind the front is rho c_L v (measured within 0.5 %)
            if f.time > 0.7e-9:
                assert level == pytest.approx(plateau, rel=0.03)
    t, z = np.array(fronts).T
    speed = np.polyfit(t, z, 1)[0]
    assert speed == pytest.approx(C_L, rel=0.02)


HEL_DECK = preamble("0.1e-6", (0, 10, -200, 200), boundary="p f p", skin="0.02e-6", check=True,
                    atoms="create_atoms 1 box\n"
                          "region upper block INF INF 0 INF INF INF\n"
                          "group upper region upper\n"
                          "group lower subtract all upper") + f"""
fix sph all axisph planar 0.1e-6
pair_style axisph
pair_coeff 1 1 {AL_M1}
velocity upper set 0 -100 0 units box
velocity lower set 0 100 0 units box
variable done equal time>=2.5e-9
fix stop all halt 1 v_done > 0 error continue
run 100000
write_dump all custom hel.dump id x y f_sph[4] d_epsp modify format float %.10g time yes
"""


def test_hugoniot_elastic_limit(tmp_path: Path) -> None:
    # uniaxial strain (x periodic, planar): the elastic precursor carries (K + 4mu/3) Y / (2 mu)
    result = run_text(HEL_DECK, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    f = read_dump(tmp_path / "hel.dump")[-1]
    elastic = f["d_epsp"] == 0.0
    hel = (AL_K + 4.0 * AL_MU / 3.0) * 0.3e9 / (2.0 * AL_MU)
    precursor = np.max(-f["f_sph[4]"][elastic])
    assert precursor == pytest.approx(hel, rel=0.05)
    # behind it the material has yielded: the plastic wave is slower than c_L
    plastic = f["y"][(f["d_epsp"] > 0) & (f["y"] > 0)]
    assert plastic.max() < 0.95 * C_L * f.time


def sphere_rest(spacing: str = "0.4e-6", cells: int = 30, skin: str = "0.08e-6") -> str:
    """A sphere of Al of 10 um radius at 200 C, at rest, for 20 ns."""
    head = preamble(spacing, (0, cells, -cells, cells), skin=skin, check=True,
                    atoms="region ball sphere 0 0 0 10e-6 units box\n"
                          "create_atoms 1 region ball")
    return head + f"""
fix sph all axisph axisymmetric {spacing} temp 473.15
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords(AL)} tref 293.15
compute vmax all reduce max vx vy
variable done equal time>=20e-9
fix stop all halt 1 v_done > 0 error continue
thermo_style custom step time c_vmax[1] c_vmax[2] f_sph[3]
run 100000
print "vmax $(c_vmax[1]) $(c_vmax[2]) pressure $(f_sph[3])"
"""


SPHERE_REST = sphere_rest()


def test_hot_sphere_stays_at_rest(tmp_path: Path) -> None:
    # a body at 200 C with T0 = 20 C starts at its zero-pressure density and stays put
    result = run_text(SPHERE_REST, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    line = [x for x in result.output.splitlines() if x.startswith("vmax")][-1].split()
    assert abs(float(line[1])) < 0.1 and abs(float(line[2])) < 0.1


UNIFORM = preamble("0.25e-6", (0, 40, -40, 40), skin="0.05e-6", check=True) + """
fix sph all axisph axisymmetric 0.25e-6
pair_style axisph momentum {form}
pair_coeff 1 1 """ + AL_ELASTIC + """
set group all d_rho 2727
run 0
dump d all custom 5 uni.dump id x y vx vy f_sph[3] f_sph[4] f_sph[5] f_sph[7]
dump_modify d format float %.15g
run 5
"""


# shepard: exact to round-off; conservative: the r-weighted sum carries the lattice error
# of the kernel's second moment (8.6e-4 for h = 2 spacings), which the lattice takes up
# as a static strain of that order (measured: v_r 7e-4 of p/(rho c_L), p uniform to 2e-3)
@pytest.mark.parametrize("form,tol", [("conservative", 5e-3), ("shepard", 5e-3)])
def test_uniform_compression_next_to_axis(tmp_path: Path, form: str, tol: float) -> None:
    result = run_text(UNIFORM.format(form=form), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    f = read_dump(tmp_path / "uni.dump")[-1]
    # far from the free surfaces (the release has not arrived), the axis included
    inner = (f["x"] < 6e-6) & (np.abs(f["y"]) < 4e-6)
    pressure = AL_K * (1.0 - AL_RHO / 2727.0)
    vscale = pressure / (AL_RHO * C_L)
    assert np.max(np.abs(f["vx"][inner])) < tol * vscale
    assert np.max(np.abs(f["f_sph[3]"][inner] - pressure)) < tol * pressure
    assert np.max(np.abs(f["f_sph[7]"][inner])) < tol * pressure


FILAMENT = preamble("0.4e-6", (0, 20, 0, 40), skin="0.08e-6",
                    atoms="region line block 10 11 0 40 -0.5 0.5\n"
                          "create_atoms 1 region line") + """
fix sph all axisph planar 0.4e-6 dtmax 1e-13
pair_style axisph {correction}
pair_coeff 1 1 """ + AL_ELASTIC + """
variable vz atom 1e7*(y-8e-6)
velocity all set 0 v_vz 0 units box
dump d all custom 1 line.dump id y d_rho
dump_modify d format float %.15g
run 1
"""


@pytest.mark.parametrize("correction", ["", "correction 0.2", "correction 1e-12"])
def test_filament_stretch_rate_is_exact(tmp_path: Path, correction: str) -> None:
    # a single row of particles stretched along itself, v_z = a z: its moment matrix has
    # no transverse part, and the bounded correction still gives eps_zz = a exactly
    result = run_text(FILAMENT.format(correction=correction), tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    f = read_dump(tmp_path / "line.dump")[-1]
    assert len(f["id"]) == 40
    rate = (1.0 - f["d_rho"] / AL_RHO) / 1e-13
    assert np.max(np.abs(rate / 1e7 - 1.0)) < 1e-6


DISC_ATOMS = "region disc sphere 0 0 0 5e-6 units box\ncreate_atoms 1 region disc"
ROTATION = preamble("0.25e-6", (-24, 24, -24, 24), skin="0.05e-6", check=True,
                    atoms=DISC_ATOMS) + """
timestep 2e-11
fix sph all axisph planar 0.25e-6 motion none dtmax 2e-11
pair_style axisph
pair_coeff 1 1 """ + AL_ELASTIC + """
set group all d_szz 1e8
set group all d_srr -0.5e8
set group all d_szr 0.3e8
fix spin all move rotate 0 0 0 0 0 1 {period}
dump d all custom 1 rot.dump id x y f_sph[8]
dump_modify d every/time {quarter} first yes time yes format float %.15g
variable done equal time>={quarter}
fix stop all halt 1 v_done > 0 error continue
run 100000
"""


def test_rigid_rotation_keeps_von_mises(tmp_path: Path) -> None:
    # a quarter turn of a pre-stressed disc (motion prescribed by fix move): the Jaumann
    # rate must leave the stress invariants unchanged beyond 2h from the surface
    period = 2.0 * np.pi * 5e-6 / 200.0
    deck = ROTATION.format(period=period, quarter=0.25 * period)
    result = run_text(deck, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    frames = read_dump(tmp_path / "rot.dump")
    first, last = frames[0], frames[-1]
    assert last.time == pytest.approx(0.25 * period, rel=0.02)
    r = np.hypot(first["x"], first["y"])
    inner = r < 5e-6 - 1.0e-6
    vm0 = first["f_sph[8]"][inner]
    vm1 = last["f_sph[8]"][inner]
    assert np.max(np.abs(vm1 - vm0) / vm0) < 1e-3


JC_DECK = preamble("1e-6", (0, 12, 0, 12), skin="0.2e-6") + f"""
fix sph all axisph planar 1e-6 dtmax 1e-15
pair_style axisph
pair_coeff 1 1 {AL_JC}
variable ep atom 0.002*(x/1e-6)^3
variable rate atom exp(2.302585093*(floor(y/1e-6)-4))
variable t atom 250+60*(floor(y/1e-6))+3*floor(x/1e-6)
set group all d_epsp v_ep
set group all d_epsdotp v_rate
set group all d_temp v_t
run 0
write_dump all custom jc.dump id x y d_epsp d_epsdotp d_temp f_sph[10] modify format float %.15g
"""


def johnson_cook(ep, rate, temp, a=JC.A, b=JC.B, n=JC.n, c=JC.C, m=JC.m, tm=JC.Tm,
                 troom=JC.Troom, rate0=JC.epsdot0):
    hard = a + b * ep**n
    rf = np.where(rate > rate0, 1.0 + c * np.log(np.maximum(rate, 1e-300) / rate0), 1.0)
    ts = np.clip((temp - troom) / (tm - troom), 0.0, 1.0)
    y = hard * rf * (1.0 - ts**m)
    return np.where(temp >= tm, 0.0, y)


def test_johnson_cook_yield_matches_formula(tmp_path: Path) -> None:
    result = run_text(JC_DECK, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    f = read_dump(tmp_path / "jc.dump")[0]
    ep, rate, temp = f["d_epsp"], f["d_epsdotp"], f["d_temp"]
    # the grid covers rates below and above epsdot0, T from below Troom to above Tm
    assert rate.min() < JC.epsdot0 < rate.max() and temp.min() < JC.Troom and temp.max() > JC.Tm
    expected = johnson_cook(ep, rate, temp)
    assert np.allclose(f["f_sph[10]"], expected, rtol=1e-12, atol=1e-3)
    assert np.all(f["f_sph[10]"][temp >= JC.Tm] == 0.0)
    # thermal softening really acts: at 600 K the yield stress is well below the cold one
    warm = (temp > 590) & (temp < 620)
    assert np.all(f["f_sph[10]"][warm] < 0.75 * johnson_cook(ep[warm], rate[warm], JC.Troom))


def test_sphere_on_wall_energy_and_timestep(tmp_path: Path) -> None:
    # 550 m/s at 0.5 um with the default viscosity switch: the energy error of the explicit
    # step falls with it (measured 3.2 % of the impact energy at kappa1 0.3, 0.5 % at 0.15,
    # 0.1 % at 0.075)
    heights = {}
    for kappa1 in (0.15, 0.075):
        result = run_deck(SPHERE, tmp_path, dx=0.5e-6, kappa1=kappa1, dump=f"s{kappa1}.dump")
        energies = thermo(result.output, ["f_sph[4]", "f_sph[6]"])
        e0, e1 = energies["f_sph[6]"][0], energies["f_sph[6]"][-1]
        ke0 = energies["f_sph[4]"][0]
        # kinetic + internal energy within 1 % of the initial kinetic energy over 40 ns
        assert abs(e1 - e0) < 0.01 * ke0
        # the height of the upper sphere over the plane of symmetry z = 0 (its rim jet and
        # the spall on the axis move its lowest particles)
        last = read_dump(tmp_path / f"s{kappa1}.dump")[-1]
        heights[kappa1] = float(np.max(last["y"][last["type"] == 1]))
    # halving kappa1 moves the final height by less than 0.5 % of the diameter
    assert abs(heights[0.15] - heights[0.075]) < 0.005 * 20e-6


def test_too_large_a_step_stops_with_a_clear_error(tmp_path: Path) -> None:
    # the impact of in.sphere_wall at the largest step kappa1 = 1 stays bounded but its energy
    # error reaches 2.7 % of the kinetic energy within 5 ns (0.2 % at kappa1 0.6); a watchdog
    # tolerance of 1 % stops it with a message that names the step, while the default step
    # runs through
    from axisph.runner import run_lammps

    deck = tmp_path / "in.sphere_wall"
    deck.write_text(SPHERE.read_text().replace("temp ${temp}", "temp ${temp} energy 0.01"))
    for kappa1 in (1.0, 0.3):
        folder = tmp_path / f"k{kappa1}"
        folder.mkdir()
        result = run_lammps(deck, {"dx": 0.5e-6, "kappa1": kappa1, "tend": 5e-9}, cwd=folder)
        if kappa1 == 0.3:
            assert result.returncode == 0, result.output[-2000:]
            continue
        assert result.returncode != 0
        assert result.error is not None
        assert "Fix axisph: energy drift" in result.error and "at step" in result.error
        assert "its step too large (kappa1 = 1)" in result.error


PAIR_PATHS = preamble("0.4e-6", (0, 40, 0, 30), types=2, skin="0.08e-6",
                      atoms="region low block 0 40 0 15 -0.5 0.5\n"
                            "region high block 0 40 15 30 -0.5 0.5\n"
                            "create_atoms 2 region low\n"
                            "create_atoms 1 region high") + """
fix sph all axisph axisymmetric 0.4e-6 dtmax 2e-12
pair_style axisph artstress {eps} 4 loop {loop}
pair_coeff 1 1 """ + pair_coeff_keywords(AL) + """
pair_coeff 2 2 """ + pair_coeff_keywords("Ti-paper") + """
pair_coeff 1 2 contact
set type 1 d_rho 2650
set type 2 d_rho 4650
variable vr atom 20*sin(y/1.3e-6)
variable vz atom -30-20*cos(x/1.7e-6)
velocity all set v_vr v_vz 0 units box
variable t atom 293.15+50*sin(x/2e-6)
set group all d_temp v_t
dump d all custom 10 paths.dump id x y vx vy d_temp d_rho d_szz d_srr d_szr
dump_modify d format float %.17g
run 10
"""


def test_vectorised_and_pairwise_loops_agree(tmp_path: Path) -> None:
    # the momentum pairs of one body away from the axis run in a vectorised loop, those
    # next to the axis one by one, and every pair with loop scalar: the two forms must give
    # the same state up to round-off, with and without the artificial stress (the Al block
    # is in tension, the Ti block compressed)
    frames = {}
    for eps in (0.0, 0.3):
        for loop in ("vector", "scalar"):
            run = tmp_path / f"{loop}{eps}"
            run.mkdir()
            result = run_text(PAIR_PATHS.format(eps=eps, loop=loop), run)
            assert result.returncode == 0, result.output[-2000:]
            frames[eps, loop] = read_dump(run / "paths.dump")[-1]
    a = frames[0.0, "vector"]
    assert len(a["id"]) == 1200
    # the state moved: velocities and stresses differ from their initial values
    assert np.max(np.abs(a["d_szr"])) > 1e5
    for eps in (0.0, 0.3):
        a, b = frames[eps, "vector"], frames[eps, "scalar"]
        for c in ("x", "y", "vx", "vy", "d_temp", "d_rho", "d_szz", "d_srr", "d_szr"):
            scale = np.max(np.abs(a[c]))
            assert np.max(np.abs(a[c] - b[c])) <= 1e-10 * scale, (eps, c)
    # the artificial stress acts in the tensile block
    a, b = frames[0.0, "vector"], frames[0.3, "vector"]
    assert np.max(np.abs(a["vy"] - b["vy"])) > 1e-6 * np.max(np.abs(a["vy"]))


CAVITATION = preamble("0.5e-6", (0, 16, 0, 16), skin="0.1e-6",
                      atoms="create_atoms 1 box\n"
                            "region inner block 3.1e-6 4.9e-6 3.1e-6 4.9e-6 INF INF units box\n"
                            "group inner region inner") + """
fix sph all axisph planar 0.5e-6 temp 600 motion none dtmax 1e-12 energy 0
pair_style axisph
pair_coeff 1 1 """ + AL_M1 + """ {pmin}
variable vx atom 1e8*(x-4e-6)
variable vy atom 1e8*(y-4e-6)
velocity all set v_vx v_vy 0 units box
dump d inner custom 1 cav.dump id d_rho d_temp f_sph[3] f_sph[8] f_sph[9] f_sph[10]
dump_modify d format float %.17g sort id
run 2000
"""


def mie_pressure(rho, temp, k=AL_K, gamma=AL.gruneisen, cv=AL.cv, rho0=AL_RHO, t0=293.15):
    return k * (1.0 - rho0 / rho) + gamma * rho * cv * (temp - t0)


def cavitation_density(temp, pmin):
    """The density where the equation of state gives pmin, by bisection."""
    lo, hi = np.full_like(temp, 1000.0), np.full_like(temp, 4000.0)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        below = mie_pressure(mid, temp) < pmin
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return 0.5 * (lo + hi)


def test_cavitation_follows_the_separation_law_and_the_first_law(tmp_path: Path) -> None:
    # fixed particles with the velocity field v = a (x - x0): the inner ones see exactly
    # div v = 2a, material points stretched through cavitation to full separation
    pmin, voids = -1e9, 0.1
    frames = {}
    for name, keyword in (("cut", f"pmin {pmin} {voids}"), ("plain", "")):
        work = tmp_path / name
        work.mkdir()
        result = run_text(CAVITATION.format(pmin=keyword), work)
        assert result.returncode == 0, result.output[-2000:]
        frames[name] = read_dump(work / "cav.dump")
    cut = frames["cut"]
    rho = np.array([f["d_rho"] for f in cut])
    temp = np.array([f["d_temp"] for f in cut])
    p = np.array([f["f_sph[3]"] for f in cut])
    e = np.array([f["f_sph[9]"] for f in cut])
    assert rho.shape == (2001, 16)
    # continuity down to the separation density rho_c / (1 + voids), where it stops
    rho_c = cavitation_density(temp, pmin)
    rho_sep = rho_c / (1.0 + voids)
    stretched = rho[:-1] * (1.0 - 2e8 * 1e-12)
    held = np.maximum(stretched, np.minimum(rho[:-1], rho_sep[:-1]))
    assert np.allclose(rho[1:], np.where(stretched < rho_sep[:-1], held, stretched), rtol=1e-12)
    assert np.allclose(rho[-1], rho_sep[-1], rtol=1e-12)
    assert np.all(rho[-1] > rho[0] * (1.0 - 2e8 * 1e-12) ** 2000)
    # the pressure: the equation of state down to pmin, then pmin (1 - void share / voids)
    share = rho_c / rho - 1.0
    cavitated = rho < rho_c
    expected = np.where(cavitated, pmin * np.maximum(1.0 - share / voids, 0.0),
                        mie_pressure(rho, temp))
    assert np.allclose(p, expected, rtol=1e-9, atol=1e-6 * abs(pmin))
    assert cavitated[-1].all() and np.all(p >= pmin) and np.all(p[-1] == 0.0)
    assert np.any((p > 0.9 * pmin) & (p < 0.1 * pmin))     # passed through the softening
    # cavitated matrix: no deviatoric stress, no yield stress
    last = cut[-1]
    assert np.all(last["f_sph[8]"] == 0.0) and np.all(last["f_sph[10]"] == 0.0)
    # first law in every step within cavitation: de = -p d(1/rho), with
    # e = e_cold(max(rho, rho_c(T))) + C_V (T - T0) (measured: to 1e-11)
    steps = cavitated[:-1] & cavitated[1:]
    work = -p[:-1] * (1.0 / rho[1:] - 1.0 / rho[:-1])
    assert np.allclose((e[1:] - e[:-1])[steps], work[steps], rtol=1e-8, atol=1e-6)
    assert work[steps].sum() > 0.0
    matrix = np.maximum(rho, rho_c)
    energy = 0.5 * AL_K / AL_RHO * (1.0 - AL_RHO / matrix) ** 2 + AL.cv * (temp - 293.15)
    assert np.allclose(e[cavitated], energy[cavitated], rtol=1e-9)
    # opening the voids heats by the work of the tension; once separated, nothing changes
    separated = p == 0.0
    assert np.all(temp[-1] > temp[np.argmax(cavitated[:, 0]), 0])
    assert np.all(np.diff(temp, axis=0)[separated[:-1] & separated[1:]] == 0.0)
    assert np.all(np.diff(rho, axis=0)[separated[:-1] & separated[1:]] == 0.0)
    # without the cutoff the same stretch puts the material under tens of GPa of tension
    assert np.all(frames["plain"][-1]["f_sph[3]"] < 20 * pmin)


STRETCH = CAVITATION.replace("dtmax 1e-12", "dtmax {dt}").replace(
    "1e8*", "{rate}*").replace("run 2000", "set group all d_rho 2900\nrun {steps}").replace(
    "custom 1 cav.dump", "custom {steps} cav.dump")


def test_a_step_from_compression_into_cavitation_keeps_the_energy_of_its_path(
        tmp_path: Path) -> None:
    # compressed to 6.6 GPa and stretched by 5 % per step: one step crosses from the
    # equation of state into cavitation; its work is split at the cavitation density,
    # else the compressed pressure works over the whole volume change of the step.
    # Steps of 1e-12 s against steps of 1e-14 s, to the same time.
    temps = {}
    for name, dt, steps in (("coarse", 1e-12, 20), ("fine", 1e-14, 2000)):
        work = tmp_path / name
        work.mkdir()
        result = run_text(STRETCH.format(pmin="pmin -1e9 0.1", dt=dt, rate=2.5e10,
                                         steps=steps), work)
        assert result.returncode == 0, result.output[-2000:]
        first, last = read_dump(work / "cav.dump")
        assert np.all(first["f_sph[3]"] > 6e9) and np.all(last["f_sph[3]"] == 0.0)
        temps[name] = last["d_temp"]
    # measured: 5.5 K apart, first order in the step (2.2 K with steps of 3e-13 s, 0.9 K
    # with 1e-13 s); unsplit, 34 K too cold
    assert np.all(np.abs(temps["coarse"] - temps["fine"]) < 10.0)


DISC = preamble("0.25e-6", (-60, 60, -60, 60), skin="0.05e-6", check=True,
                atoms=DISC_ATOMS) + f"""
fix sph all axisph planar 0.25e-6 temp 600 kappa1 0.15
pair_style axisph
pair_coeff 1 1 {AL_M1} pmin -1e9 0.1
variable vx atom 1e8*x
variable vy atom 1e8*y
velocity all set v_vx v_vy 0 units box
compute pmin all reduce min f_sph[3]
variable done equal time>=5e-9
fix stop all halt 1 v_done > 0 error continue
thermo_style custom step time f_sph[4] f_sph[6] c_pmin
thermo_modify format float %.12g
thermo 50
run 100000
"""


def test_cavitating_disc_keeps_energy(tmp_path: Path) -> None:
    # a hot disc flung apart at 500 m/s: its core cavitates and tears apart; the viscous
    # heat that enters cavitated particles must expand their matrix too, or kinetic plus
    # internal energy grows
    result = run_text(DISC, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    rows = thermo(result.output, ["Step", "Time", "f_sph[4]", "f_sph[6]", "c_pmin"])
    time, kinetic, total, pmin = (rows[c] for c in ("Time", "f_sph[4]", "f_sph[6]", "c_pmin"))
    assert time[-1] > 4e-9
    assert np.all(pmin >= -1e9) and np.min(pmin) < -0.9e9
    # measured: +0.30 % of the initial kinetic energy
    assert np.max(np.abs(total - total[0])) < 0.01 * kinetic[0]


LONE = preamble("0.5e-6", (0, 40, 0, 12),
                atoms=("region blk block 0 10 0 10 INF INF\n"
                       "create_atoms 1 region blk\n"
                       "{lone}")) + """
fix sph all axisph planar 0.5e-6
pair_style axisph
pair_coeff 1 1 """ + pair_coeff_keywords(AL) + """
velocity all set 0 -10 0 units box
{push}
thermo_style custom step f_sph[1]
thermo_modify format float %.17g
thermo 1
run 3
"""


def test_a_particle_alone_does_not_set_the_time_step(tmp_path: Path) -> None:
    # a particle with no neighbour of any body flies freely: its speed (20 km/s) must not
    # shorten the step of the block, which it would as a signal speed |v| + c
    steps = {}
    for name, lone, push in (
            ("block", "", ""),
            ("with lone", ("create_atoms 1 single 17.5e-6 2.5e-6 0 units box\n"
                           "group lone id 101"),
             "velocity lone set -2e4 0 0 units box")):
        run = tmp_path / name.replace(" ", "_")
        run.mkdir()
        result = run_text(LONE.format(lone=lone, push=push), run)
        assert result.returncode == 0, result.output[-2000:]
        rows = [line.split() for line in result.output.splitlines()]
        steps[name] = [float(r[1]) for r in rows if len(r) == 2 and r[0] in "0123"]
    assert len(steps["block"]) == 4
    assert steps["with lone"] == pytest.approx(steps["block"], rel=1e-12)
