"""fix axisph/wall: a rigid frictionless plane in penalty contact. An elastic sphere bounces
off it as Hertz says, a body resting on it stays at rest,
nothing passes it, and the watchdog sees its work. Also the state across a refix and the
geometry check of restart files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from axisph import bodies, hertz
from axisph.materials import load, pair_coeff_keywords
from axisph.thermo import thermo_tables
from conftest import preamble, run_text

AL = load("Al-paper")
ELASTIC_AL = pair_coeff_keywords(AL, conduction=False, elastic=True)
RADIUS, DX, SPEED = 10e-6, 0.5e-6, 10.0

BOUNCE = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
region box block 0 {xhi} {ylo} {yhi} -0.25e-6 0.25e-6 units box
create_box 2 box
read_data sphere.data add append
{mirror}
group ball type 1
neighbor 0.1e-6 bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric 0.5e-6 energy 0.01
pair_style axisph
pair_coeff 1 1 {al}
pair_coeff 2 2 {al}
{wall}
velocity ball set 0 -10 0 units box
{mirror_velocity}
compute fz ball reduce sum fy
compute ymin all reduce min y
variable force equal 2*PI*c_fz
variable vball equal vcm(ball,y)
variable t equal time
thermo_style custom step time v_force v_vball c_ymin f_sph[15] f_sph[10] f_sph[4]
thermo_modify format float %.12g norm no
thermo 2
fix stop all halt 10 v_t > 4.6e-8 error continue
run 100000000
"""


def bounce(tmp_path: Path, wall: bool, damping: float = 0.0, nprocs: int = 1) -> dict:
    """An elastic Al sphere (ring-packed, R = 10 um, 0.5 um) at 10 m/s on the wall at z = 0
    (or on its mirror image: two spheres meeting on the plane z = 0); its lowest particles
    start a tenth of a spacing before touching. ``damping``: that of the wall."""
    tmp_path.mkdir(exist_ok=True)
    points = bodies.ring_sphere(RADIUS, DX)
    points[:, 1] += 0.6 * DX - points[:, 1].min()
    if not wall:
        points = np.vstack([points, points * np.array([1.0, -1.0])])
    types = np.ones(len(points), dtype=int)
    half = len(points) // 2
    if not wall:
        types[half:] = 2
    box = (0.0, RADIUS + 2e-6, -2 * RADIUS - 4e-6, 2 * RADIUS + 4e-6, -0.25e-6, 0.25e-6)
    lines = ["sphere", "", f"{len(points)} atoms", "2 atom types", "",
             f"{box[0]!r} {box[1]!r} xlo xhi", f"{box[2]!r} {box[3]!r} ylo yhi",
             f"{box[4]!r} {box[5]!r} zlo zhi", "", "Atoms # atomic", ""]
    lines += [f"{k + 1} {t} {float(x)!r} {float(y)!r} 0.0"
              for k, ((x, y), t) in enumerate(zip(points, types))]
    (tmp_path / "sphere.data").write_text("\n".join(lines) + "\n")
    text = BOUNCE.format(xhi=box[1], ylo=box[2], yhi=box[3], al=ELASTIC_AL,
                         wall=(f"fix wall all axisph/wall ylo 0.0 damping {damping!r}"
                               if wall else ""),
                         mirror="" if wall else "group lower type 2",
                         mirror_velocity="" if wall else "velocity lower set 0 10 0 units box")
    result = run_text(text, tmp_path, nprocs=nprocs)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    force = table["v_force"]
    onset = np.nonzero(force >= 0.01 * force.max())[0]
    return {"force_max": force.max(), "restitution": table["v_vball"][-1] / SPEED,
            "duration": table["Time"][onset[-1]] - table["Time"][onset[0]],
            "lowest": table["c_ymin"].min(), "drift": table["f_sph[15]"][-1],
            "transient": np.abs(table["f_sph[15]"]).max(),
            "heat": table["f_sph[10]"], "kinetic": table["f_sph[4]"][0],
            "output": result.output}


def test_sphere_bounces_off_the_wall_as_hertz_says(tmp_path: Path) -> None:
    # Hertz for an Al sphere on a rigid wall at 10 m/s: F_max 12.4 mN, 32.6 ns from 1 % to
    # 1 % of it; at 20 particles per radius the peak force and that time are within 10 %, the
    # sphere rebounds with 97 % of its speed (the rest is ringing, damped by the viscosity)
    # and the centre of no particle comes closer to the plane than a third of a spacing
    r = bounce(tmp_path, wall=True)
    theory = hertz.Hertz(hertz.effective_modulus(
        hertz.youngs_modulus(AL.bulk_modulus, AL.shear_modulus),
        hertz.poisson_ratio(AL.bulk_modulus, AL.shear_modulus)), RADIUS,
        AL.rho0 * 4.0 / 3.0 * math.pi * RADIUS ** 3, SPEED)
    assert abs(r["force_max"] / theory.force_max - 1.0) < 0.10
    assert abs(r["duration"] / theory.duration(0.01) - 1.0) < 0.10
    assert r["restitution"] > 0.97
    assert r["lowest"] > DX / 3
    # the energy lent to the wall's spring comes back: the drift of the symplectic step
    # while the sphere presses (0.34 % of the kinetic energy) vanishes after the rebound
    assert abs(r["drift"]) < 1e-3 and r["transient"] < 1e-2
    assert "Fix axisph energy: change" in r["output"]



def test_damped_wall_heats_by_the_work_of_its_forces(tmp_path: Path) -> None:
    # the same bounce on a wall damped at 0.3 of critical: its heat is the kinetic energy
    # its forces take (no work of another fix: the energy drift is that of the undamped
    # wall), it never decreases and it is nothing before the contact; the contact itself
    # lasts hundreds of the springs' periods, so that force, time and rebound stay close to
    # those of the undamped wall while the springs' own ringing is damped
    plain = bounce(tmp_path / "plain", wall=True)
    damped = bounce(tmp_path / "damped", wall=True, damping=0.3)
    heat = damped["heat"]
    assert np.all(plain["heat"] == 0.0) and heat[0] == 0.0
    assert np.all(np.diff(heat) >= 0.0)
    assert 1e-4 * damped["kinetic"] < heat[-1] < 0.02 * damped["kinetic"]
    assert abs(damped["drift"]) < 1e-3 and damped["transient"] < 1e-2
    assert abs(damped["force_max"] / plain["force_max"] - 1.0) < 0.02
    assert abs(damped["duration"] / plain["duration"] - 1.0) < 0.02
    assert plain["restitution"] - 0.02 < damped["restitution"] <= plain["restitution"]


def test_damped_wall_independent_of_ranks(tmp_path: Path) -> None:
    # the wall's damping is per atom and needs no exchange: 2 ranks give the run of 1 to
    # round-off (measured: 12 digits)
    one = bounce(tmp_path / "one", wall=True, damping=0.3)
    two = bounce(tmp_path / "two", wall=True, damping=0.3, nprocs=2)
    for key in ("force_max", "restitution", "drift"):
        assert two[key] == pytest.approx(one[key], rel=1e-8, abs=1e-12)
    assert np.allclose(two["heat"], one["heat"], rtol=1e-8, atol=0.0)

RESTING = preamble(0.5e-6, (0, 20, 0, 10), skin=0.1e-6, check=True) + f"""
fix sph all axisph axisymmetric 0.5e-6
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords(AL)}
fix wall all axisph/wall ylo 0.0
compute vmax all reduce max vy
compute vmin all reduce min vy
thermo_style custom step c_vmax c_vmin f_wall[1]
thermo_modify format float %.12g
thermo 50
run 300
"""


@pytest.mark.parametrize("damping", ["", " damping 0.3"])
def test_body_resting_on_the_wall_stays_at_rest(tmp_path: Path, damping: str) -> None:
    # a plate whose lowest row touches the plane (centres half a spacing above it) feels
    # no force: it stays at rest to round-off; a damped wall, with no overlap to damp,
    # adds nothing either
    result = run_text(RESTING.replace("axisph/wall ylo 0.0", "axisph/wall ylo 0.0" + damping),
                      tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert np.max(np.abs(table["c_vmax"])) < 1e-9
    assert np.max(np.abs(table["c_vmin"])) < 1e-9
    assert np.max(np.abs(table["f_wall[1]"])) < 1e-12


HARD = preamble(0.5e-6, (0, 40, 0, 50), types=2, skin=0.1e-6, check=True, map_array=True,
                atoms="""region plate block 0 36 0 20 -0.5 0.5
create_atoms 2 region plate
region ball sphere 0 30.2 0 10 side in
create_atoms 1 region ball
group ball type 1""") + f"""
fix sph all axisph axisymmetric 0.5e-6
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords(load("W"))}
pair_coeff 2 2 {pair_coeff_keywords(load("Al6061-T6"))} pmin -1.5e9 0.1
pair_coeff 1 2 contact
fix wall all axisph/wall ylo 0.0
velocity ball set 0 -1500 0 units box
compute ymin all reduce min y
variable t equal time
thermo_style custom step time c_ymin f_wall[1] f_sph[15]
thermo_modify format float %.12g
thermo 10
fix stop all halt 10 v_t > 8e-9 error continue
run 100000000
"""


def test_nothing_passes_the_wall_at_1500_m_s(tmp_path: Path) -> None:
    # a W particle (R = 5 um) hits a 10 um Al plate (with a tensile cutoff: the release
    # waves spall it) on the wall at 1500 m/s: the wall carries the impact, and the centres
    # of the plate's lowest particles stay in front of the plane (in the barrier, closer
    # than a quarter spacing, at the peak)
    result = run_text(HARD, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    assert table["Time"][-1] > 8e-9
    assert table["c_ymin"].min() > 0.0
    assert table["f_wall[1]"].max() > 0.0


def test_redefined_fix_keeps_the_state(tmp_path: Path) -> None:
    # unfix and fix again with the same ID (to change kappa1) continues with the state
    text = preamble(0.4e-6, (0, 8, 0, 8)) + f"""
fix sph all axisph axisymmetric 0.4e-6
pair_style axisph
pair_coeff 1 1 {pair_coeff_keywords(AL)}
set group all d_temp 500
compute tp all property/atom d_temp
compute t all reduce max c_tp
thermo_style custom step c_t
run 0
unfix sph
fix sph all axisph axisymmetric 0.4e-6 kappa1 0.2
run 0
"""
    result = run_text(text, tmp_path)
    assert result.returncode == 0, result.output[-2000:]
    tables = thermo_tables(result.output)
    assert tables[-1]["c_t"][0] == 500.0


def test_restart_in_another_geometry_is_rejected(tmp_path: Path) -> None:
    head = preamble(0.4e-6, (0, 8, 0, 8))
    coeff = f"pair_coeff 1 1 {pair_coeff_keywords(AL)}\n"
    write = head + ("fix sph all axisph axisymmetric 0.4e-6\npair_style axisph\n" + coeff +
                    "run 2\nwrite_restart state.restart\n")
    assert run_text(write, tmp_path).returncode == 0
    planar = "written with geometry axisymmetric and spacing 4e-07; this fix has geometry planar"
    finer = "this fix has geometry axisymmetric and spacing 2e-07"
    for fix, expected in [("planar 0.4e-6", planar), ("axisymmetric 0.2e-6", finer)]:
        read = f"read_restart state.restart\nfix sph all axisph {fix}\nrun 1\n"
        result = run_text(read, tmp_path, name="in.read")
        assert result.returncode != 0
        assert expected in (result.error or ""), result.error


def test_sneddon_sphere_tends_to_hertz_for_small_contacts() -> None:
    """The exact indentation by a sphere approaches Hertz's paraboloid as a / R -> 0,
    its deviation shrinking as (a / R)^2, and is softer than Hertz's at finite a / R."""
    small, double = hertz.sneddon_ratio(0.01), hertz.sneddon_ratio(0.02)
    assert abs(small - 1.0) < 1.0e-4
    assert (double - 1.0) / (small - 1.0) == pytest.approx(4.0, rel=0.01)
    assert hertz.sneddon_ratio(0.2) < 1.0

