"""Hertz's elastic impact: an elastic Al sphere (R = 10 um) on a thick Ti plate at 10 and
50 m/s and on a rigid frictionless wall at 10 m/s, at several resolutions.

    python bench/hertz.py [--dx 0.25e-6 0.125e-6 0.0625e-6] [--np 2] [--json FILE]
    python bench/hertz.py --from-json docs/data/hertz.json    (rewrite the page only)
    python bench/hertz.py --dx 0.0625e-6 --only 'Al on rigid wall, 10 m/s' --append
    python bench/hertz.py --wall-study [--dx ...]   (the rigid wall at 2-50 m/s, two stiffnesses)

Each run measures the largest contact force F_max (2 pi times the axial force on the
sphere's particles), the contact time from the first to the last instant of F >= 1 % of
F_max, the restitution coefficient (rebound over impact speed of the sphere's centre of
mass), the share of the impulse delivered before the particle surfaces touch (the
lowest sphere particle one spacing above the highest plate particle: the sphere moves
rigidly until then) and the energy drift of fix axisph, and compares them with Hertz's
theory (axisph.hertz). The plate (radius and depth 25 um, 2.5 times the sphere's radius)
rests on two held rows; the rigid wall is fix axisph/wall.
One more run at the second resolution has the artificial viscosity off. Writes
docs/data/hertz.json and docs/verification-contact.md.

With --wall-study the sphere hits the rigid wall at 2, 10, 30 and 50 m/s (Hertz's contact
radius 0.056 to 0.20 of the sphere's) at each spacing, with the wall's default penalty
stiffness and with three times that (at the spacings above the finest; the stiffer wall
shows what the penalty's own compliance, which shrinks with the spacing, takes from the
force); its rows go to docs/data/hertz-wall-study.json and a table of the page.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import tempfile
from pathlib import Path

import numpy as np
from axisph import bodies, hertz
from axisph.materials import load, pair_coeff_keywords
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, DOCS, checked

RADIUS = 10e-6
PLATE = 25e-6
# the scenes: name, speed, the plate's radius and depth (0: the rigid wall), pair style
# keywords, pair_coeff 1 2 contact keywords
SCENES = [
    ("Al on Ti plate, 10 m/s", 10.0, PLATE, "", ""),
    ("Al on Ti plate, 50 m/s", 50.0, PLATE, "", ""),
    ("Al on rigid wall, 10 m/s", 10.0, 0.0, "", ""),
]
NO_VISCOSITY = ("Al on Ti plate, 10 m/s, no viscosity", 10.0, PLATE, "viscosity 0 0 0.01", "")
# the contact damped, run with --only
DAMPED = ("Al on Ti plate, 10 m/s, contact damping 0.1", 10.0, PLATE, "", "damping 0.1")
# a larger plate (radius and depth), run with --only: how much the plate's finite size
# stiffens the contact
LARGE_PLATE = 40e-6
LARGE = ("Al on Ti plate, 50 m/s, plate 40 um", 50.0, LARGE_PLATE, "", "")
# every scene --only can name
EXTRA = SCENES + [NO_VISCOSITY, DAMPED, LARGE]
# the wall study: impact speeds and the wall's penalty stiffness scales
WALL_SPEEDS = (2.0, 10.0, 30.0, 50.0)
WALL_STIFFNESS = (1.0, 3.0)
WALL_STUDY_JSON = DATA / "hertz-wall-study.json"
# runs of the wall at 10 m/s and the coarsest spacing with one setting changed: name,
# fix axisph keywords, pair style keywords
WALL_VARIANTS = [("time step kappa1 0.1", "kappa1 0.1", ""),
                 ("no artificial viscosity", "", "viscosity 0 0 0.01")]

DECK = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0.0
region box block 0 {xhi} {ylo} {yhi} -0.5 0.5 units box
create_box 2 box
{sphere}
{lower}
group ball type 1
group lower type 2
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric {dx} energy 0.02{fix}
pair_style axisph {pair}
pair_coeff 1 1 {al}
pair_coeff 2 2 {other}
pair_coeff 1 2 contact {contact}
balance 1.05 shift x 10 1.05
{support}
velocity ball set 0 -{v} 0 units box
compute fz ball reduce sum fy
compute ymin ball reduce min y
{below}
variable force equal 2*PI*c_fz
variable vball equal vcm(ball,y)
variable t equal time
thermo_style custom step time v_force v_vball c_ymin v_ymax f_sph[15] f_sph[9]
thermo_modify format float %.12g norm no
thermo 5
fix stop all halt 10 v_t > {tend} error continue
run 100000000
"""

PLATE_REGION = """region plate block 0 {plate} -{plate} 0 -0.5 0.5 units box
create_atoms 2 region plate"""
# the plate rests on its two lowest rows; the wall is a rigid frictionless plane at z = 0,
# where a row of particles centred half a spacing below would touch the sphere
PLATE_SUPPORT = """region base block INF INF INF {base} -0.5 0.5 units box
group base region base
fix hold base setforce NULL 0.0 NULL"""
PLATE_TOP = """compute top lower reduce max y
variable ymax equal c_top"""
WALL_SUPPORT = "fix wall ball axisph/wall ylo 0.0 stiffness {stiffness}"
WALL_TOP = "variable ymax equal {top}"


# the sphere on the square lattice (its surface a staircase), moved up half a spacing
LATTICE_SPHERE = """region ball sphere 0 {zc} 0 {radius} units box
create_atoms 1 region ball
displace_atoms all move 0 {shift} 0 units box"""
# or on half-circles about its centre (axisph.bodies.ring_sphere), from a data file
RING_SPHERE = "read_data sphere.data add append"


def sphere_points(dx: float) -> np.ndarray:
    """The particles of the ring-packed sphere, its lowest one at z = dx."""
    points = bodies.ring_sphere(RADIUS, dx)
    return points + np.array([0.0, dx - points[:, 1].min()])


def deck(dx: float, speed: float, plate: float, pair: str, packing: str,
         contact: str = "", stiffness: float = 1.0, fix: str = "") -> str:
    """The deck of one run; the sphere's lowest particles start half a spacing above the
    height where they touch (one spacing above the plate's top particles, half a spacing
    above the wall); plate is the plate's radius and depth (0: the rigid wall),
    stiffness scales the rigid wall's penalty; fix holds keywords of fix axisph."""
    al, ti = load("Al-paper"), load("Ti-paper")
    zc = RADIUS + 0.4 * dx
    tend = 1.25 * hertz_of(speed, plate).duration() + 0.5 * dx / speed
    sphere = (RING_SPHERE if packing == "rings" else
              LATTICE_SPHERE.format(zc=zc, radius=RADIUS, shift=0.5 * dx))
    return DECK.format(
        dx=dx, xhi=(plate or RADIUS) + 4 * dx,
        ylo=-plate - 4 * dx, yhi=zc + RADIUS + 8 * dx,
        sphere=sphere, lower=PLATE_REGION.format(plate=plate) if plate else "",
        skin=0.4 * dx, pair=pair, contact=contact, fix=f" {fix}" if fix else "",
        al=pair_coeff_keywords(al, conduction=False, elastic=True),
        other=pair_coeff_keywords(ti if plate else al, conduction=False, elastic=True),
        support=(PLATE_SUPPORT.format(base=-plate + 2 * dx) if plate
                 else WALL_SUPPORT.format(stiffness=stiffness)),
        below=PLATE_TOP if plate else WALL_TOP.format(top=-0.5 * dx), v=speed, tend=tend)


def hertz_of(speed: float, plate: float) -> hertz.Hertz:
    """Hertz's impact of the scene: sphere on the Ti half-space or on a rigid wall."""
    al, ti = load("Al-paper"), load("Ti-paper")
    e_al = hertz.youngs_modulus(al.bulk_modulus, al.shear_modulus)
    nu_al = hertz.poisson_ratio(al.bulk_modulus, al.shear_modulus)
    if plate:
        modulus = hertz.effective_modulus(
            e_al, nu_al, hertz.youngs_modulus(ti.bulk_modulus, ti.shear_modulus),
            hertz.poisson_ratio(ti.bulk_modulus, ti.shear_modulus))
    else:
        modulus = hertz.effective_modulus(e_al, nu_al)
    mass = al.rho0 * 4.0 / 3.0 * math.pi * RADIUS ** 3
    return hertz.Hertz(modulus, RADIUS, mass, speed)


def crossing(t: np.ndarray, f: np.ndarray, level: float, first: bool) -> float:
    """The first (or last) time at which f reaches level, interpolated linearly."""
    above = np.nonzero(f >= level)[0]
    k = above[0] if first else above[-1]
    j = k - 1 if first else k + 1
    if j < 0 or j >= len(f):
        return float(t[k])
    return float(t[j] + (level - f[j]) * (t[k] - t[j]) / (f[k] - f[j]))


def measure(output: str, dx: float, speed: float) -> dict:
    """The contact numbers of one run from its thermo output."""
    table = thermo_tables(output)[-1]
    t, force, vball = table["Time"], table["v_force"], table["v_vball"]
    fmax = float(np.max(force))
    # the sphere moves rigidly until the surfaces touch (centres one spacing apart)
    gap0 = table["c_ymin"][0] - table["v_ymax"][0]
    t_touch = (gap0 - dx) / speed
    v_touch = float(np.interp(t_touch, t, vball))
    impulse = vball[-1] - vball[0]
    every = max(1, len(t) // 400)
    return {
        "history": [[float(a - t_touch), float(b)] for a, b in zip(t[::every], force[::every])],
        "force_max": fmax,
        "duration": crossing(t, force, 0.01 * fmax, False) - crossing(t, force, 0.01 * fmax,
                                                                        True),
        "restitution": float(vball[-1] / -vball[0]),
        "impulse_before_touch": float((v_touch - vball[0]) / impulse),
        "force_at_end": float(force[-1] / fmax),
        "energy_drift": float(table["f_sph[15]"][-1]),
        "viscous_heat": float(table["f_sph[9]"][-1]),
        "time": float(t[-1]),
    }


def run_scene(dx: float, scene: tuple, nprocs: int, packing: str,
              stiffness: float = 1.0, fix: str = "") -> dict:
    name, speed, plate, pair, contact = scene
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "in.hertz"
        text = deck(dx, speed, plate, pair, packing, contact, stiffness, fix)
        path.write_text(text)
        if packing == "rings":
            lo = -plate - 4 * dx
            bodies.write_atoms(Path(tmp) / "sphere.data", sphere_points(dx), 1, 2,
                               (0.0, RADIUS + 4 * dx, lo, 2 * RADIUS + 8 * dx, -0.5 * dx,
                                0.5 * dx))
        result = checked(run_lammps(path, nprocs=nprocs, cwd=tmp, timeout=None), name)
    row = measure(result.output, dx, speed)
    theory = hertz_of(speed, plate)
    kinetic = 0.5 * theory.mass * speed ** 2
    row.update(scene=name, dx=dx, packing=packing, seconds=result.loop_time, kinetic=kinetic,
               force_hertz=theory.force_max, duration_hertz=theory.duration(0.01),
               speed=speed, stiffness=stiffness,
               contact_radius_hertz=theory.contact_radius, delta_hertz=theory.delta_max)
    return row


def wall_study(spacings: list[float], nprocs: int) -> list[dict]:
    """The ring sphere on the rigid wall at each speed and spacing, with the default
    stiffness and (above the finest spacing) the stiffer wall."""
    rows = []
    finest = min(spacings)
    for dx, speed, stiffness in itertools.product(sorted(spacings, reverse=True), WALL_SPEEDS,
                                                  WALL_STIFFNESS):
        if stiffness != 1.0 and dx == finest and len(spacings) > 1:
            continue
        scene = (f"Al on rigid wall, {speed:g} m/s", speed, 0.0, "", "")
        r = run_scene(dx, scene, nprocs, "rings", stiffness)
        del r["history"]
        rows.append(r)
        print(f"wall {speed:4g} m/s stiffness {stiffness:g} dx {dx:.4g}: "
              f"F/Hertz {r['force_max'] / r['force_hertz']:.4f} "
              f"t/Hertz {r['duration'] / r['duration_hertz']:.4f} {r['seconds']:.0f} s",
              flush=True)
    return rows


def wall_variants(dx: float, nprocs: int) -> list[dict]:
    """The wall at 10 m/s with the default settings and with each of WALL_VARIANTS."""
    rows = []
    for variant, fix, pair in [("default", "", "")] + WALL_VARIANTS:
        r = run_scene(dx, ("Al on rigid wall, 10 m/s", 10.0, 0.0, pair, ""), nprocs, "rings",
                      1.0, fix)
        del r["history"]
        r["variant"] = variant
        rows.append(r)
        print(f"wall 10 m/s {variant} dx {dx:.4g}: F/Hertz {r['force_max'] / r['force_hertz']:.4f}"
              f" t/Hertz {r['duration'] / r['duration_hertz']:.4f}", flush=True)
    return rows


def uniaxial_stiffening(strain: float) -> float:
    """How much stiffer the model is than linear elasticity in uniaxial compression by
    the engineering strain e (the density-based pressure K e is linear in it, the Jaumann
    rate gives the deviator of the logarithmic strain -ln(1 - e)): the ratio of the axial
    stresses minus 1, for the Al of the sphere."""
    al = load("Al-paper")
    shear = al.longitudinal_modulus - al.bulk_modulus
    model = al.bulk_modulus * strain - shear * math.log(1.0 - strain)
    return model / (al.longitudinal_modulus * strain) - 1.0


def wall_study_lines(study: dict) -> list[str]:
    """The page's section on the wall study."""
    rows = [r for r in study["rows"] if "variant" not in r]
    variants = [r for r in study["rows"] if "variant" in r]
    commands = study.get("commands", [study.get("command")])
    lines = [
        "",
        "## The difference from Hertz follows the strain",
        "",
        ("The ring sphere on the rigid wall at four speeds; a_max / R is Hertz's contact "
         "radius over the sphere's, the measure of the strain (Hertz's peak pressure is "
         "(2 / pi) E* a_max / R, and his theory is the limit of small a_max / R). "
         "'wall x3': the wall's penalty three times as stiff."),
        "",
        ("| speed (m/s) | a_max / R | dx (um) | a_max / dx | F_max / Hertz | t_c / Hertz "
         "| F_max / Hertz, wall x3 | t_c / Hertz, wall x3 | e | visc. |"),
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    key = {(r["speed"], r["dx"], r["stiffness"]): r for r in rows}
    for speed in sorted({r["speed"] for r in rows}):
        for dx in sorted({r["dx"] for r in rows}, reverse=True):
            base = key.get((speed, dx, 1.0))
            if base is None:
                continue
            stiff = key.get((speed, dx, WALL_STIFFNESS[-1]))
            extra = (f"{stiff['force_max'] / stiff['force_hertz']:.4f} | "
                     f"{stiff['duration'] / stiff['duration_hertz']:.4f}" if stiff else "- | -")
            lines.append(
                f"| {speed:g} | {base['contact_radius_hertz'] / RADIUS:.3f} | {dx * 1e6:g} | "
                f"{base['contact_radius_hertz'] / dx:.1f} | "
                f"{base['force_max'] / base['force_hertz']:.4f} | "
                f"{base['duration'] / base['duration_hertz']:.4f} | {extra} | "
                f"{base['restitution']:.4f} | {100 * base['viscous_heat'] / base['kinetic']:.2f} % |")
    lines += ["", *wall_study_findings(rows, variants), "",
              "Made with " + ", then ".join(f"`{c}`" for c in commands) + "."]
    return lines


def wall_study_findings(rows: list[dict], variants: list[dict]) -> list[str]:
    """What the wall study shows, from its rows and the variant runs."""
    out = []
    spacings = sorted({r["dx"] for r in rows})
    stiff = [r for r in rows if r["stiffness"] != 1.0]
    if stiff and len(spacings) > 2:
        coarse, middle = spacings[-1], spacings[-2]
        change = [abs(a["force_max"] / b["force_max"] - 1.0) for a in stiff for b in stiff
                  if a["speed"] == b["speed"] and a["dx"] == middle and b["dx"] == coarse
                  and a["speed"] >= 10.0]
        if change:
            out.append(
                f"- With the stiffer wall, F_max at {middle * 1e6:g} and {coarse * 1e6:g} um "
                f"differs by at most {100 * max(change):.1f} % at 10 m/s and above: there the "
                "discretisation has converged and what is left is the difference of the model "
                "from Hertz's theory. The default wall is softer by its penalty's compliance "
                "(a contact layer of one spacing as stiff as the material), which shrinks "
                "with the spacing: the default's F_max rises towards the stiffer wall's as "
                "the spacing falls.")
    finest = [r for r in rows if r["dx"] == spacings[0] and r["stiffness"] == 1.0]
    if finest:
        pairs = ", ".join(
            f"{100 * (r['force_max'] / r['force_hertz'] - 1.0):+.1f} % at {r['speed']:g} m/s "
            f"(a_max / R = {r['contact_radius_hertz'] / RADIUS:.3f})"
            for r in sorted(finest, key=lambda r: r["speed"]))
        out.append(
            f"- At {spacings[0] * 1e6:g} um the default wall's F_max differs from Hertz's "
            f"by {pairs}.")
    same = [r for r in rows if r["stiffness"] == 1.0 and (
        (r["speed"] == 2.0 and r["dx"] == spacings[0])
        or (r["speed"] == 10.0 and len(spacings) > 1 and r["dx"] == spacings[1]))]
    longitudinal = load("Al-paper").longitudinal_modulus
    if len(same) == 2:
        def penalty_share(r: dict) -> float:
            # the default wall's overlap under Hertz's peak pressure, dx p0 / M, over
            # Hertz's approach
            theory = hertz_of(r["speed"], 0.0)
            return r["dx"] * theory.peak_pressure / longitudinal / theory.delta_max

        slow, fast = sorted(same, key=lambda r: r["speed"])
        out.append(
            f"- Two runs with the same a_max / dx ({slow['contact_radius_hertz'] / slow['dx']:.1f}"
            f" and {fast['contact_radius_hertz'] / fast['dx']:.1f}) and the same overlap "
            "of the wall's penalty under Hertz's peak pressure relative to his approach "
            f"({100 * penalty_share(slow):.2f} % and {100 * penalty_share(fast):.2f} %): "
            f"{slow['speed']:g} m/s at {slow['dx'] * 1e6:g} um, F_max "
            f"{slow['force_max'] / slow['force_hertz']:.4f} of Hertz's; {fast['speed']:g} m/s "
            f"at {fast['dx'] * 1e6:g} um, {fast['force_max'] / fast['force_hertz']:.4f}: "
            "the discretisation is alike, the strain is not, and the difference follows "
            "the strain.")
    if variants:
        base = next(r for r in variants if r["variant"] == "default")
        changed = "; ".join(
            f"{r['variant']}: {r['force_max'] / r['force_hertz']:.4f}, "
            f"{r['duration'] / r['duration_hertz']:.4f}"
            for r in variants if r["variant"] != "default")
        out.append(
            f"- Not the step or the viscosity: at {base['dx'] * 1e6:g} um and 10 m/s F_max / "
            f"Hertz and t_c / Hertz are {base['force_max'] / base['force_hertz']:.4f}, "
            f"{base['duration'] / base['duration_hertz']:.4f} with the defaults; {changed} "
            "(the viscosity lowers the force; it does not add to it).")
    ratios = sorted({round(r["contact_radius_hertz"] / RADIUS, 4) for r in rows})
    if ratios:
        sneddon = [100 * (hertz.sneddon_ratio(a) - 1.0) for a in ratios]
        modulus = hertz_of(10.0, 0.0).modulus
        strains = [2.0 / math.pi * modulus * a / longitudinal for a in ratios]
        stiff = [100 * uniaxial_stiffening(e) for e in strains]
        out.append(
            "- Not the shape of the gap: a spherical gap instead of Hertz's paraboloid "
            "(Sneddon's exact indentation by a rigid sphere) changes the force at a given "
            f"approach by {min(sneddon):+.2f} % to {max(sneddon):+.2f} % at these a_max / R. "
            "Nor, by itself, the model's finite-strain elasticity: in uniaxial compression "
            "by Hertz's peak pressure over the longitudinal modulus (strain "
            f"{min(strains):.3f} to {max(strains):.3f}) the model's stress exceeds the "
            f"linear one by {min(stiff):.1f} % to {max(stiff):.1f} %, while an F_max "
            "higher by 3 % needs an effective modulus higher by 8 % (F_max grows as "
            "E*^(2/5)). The cause of the rest is not found; without a finite-strain "
            "reference solution of this impact the difference stays unexplained.")
    return out


def write_page(rows: list[dict], commands: list[str]) -> None:
    lines = [
        "# Contact verification: Hertz's elastic impact",
        "",
        "An elastic Al sphere (R = 10 um, the Al and Ti of `python/axisph/data/materials.json`,",
        "no yield, no conduction) hits a thick Ti plate or a rigid frictionless wall; the",
        "penalty contact of `pair_style axisph` with its defaults against Hertz's theory",
        "(`python/axisph/hertz.py`). F_max is the largest contact force, t_c the time from",
        "the first to the last instant of F >= 1 % of F_max; e the restitution coefficient;",
        "'before touch' the share of the impulse delivered before the particle surfaces",
        "touch; drift the energy drift of fix axisph (kinetic + internal + contact) over",
        "the kinetic energy; 'visc.' the heat of the artificial viscosity over it.",
        "",
        ("| scene | particles | dx (um) | F_max / Hertz | t_c / Hertz | e | before touch "
         "| drift | visc. | run (s) |"),
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['scene']} | {r['packing']} | {r['dx'] * 1e6:g} | "
            f"{r['force_max'] / r['force_hertz']:.4f} | "
            f"{r['duration'] / r['duration_hertz']:.4f} | {r['restitution']:.4f} | "
            f"{100 * r['impulse_before_touch']:.2f} % | {100 * r['energy_drift']:.2f} % | "
            f"{100 * r['viscous_heat'] / r['kinetic']:.2f} % | {r['seconds']:.0f} |")
    lines += ["", *findings(rows)]
    theory = [("Al on Ti plate, 10 m/s", hertz_of(10.0, PLATE)),
              ("Al on Ti plate, 50 m/s", hertz_of(50.0, PLATE)),
              ("Al on rigid wall, 10 m/s", hertz_of(10.0, 0.0))]
    lines += [
        "",
        "Hertz's numbers (E* from K and G of the materials):",
        "",
        "| scene | E* (GPa) | delta_max (nm) | a_max (um) | F_max (mN) | t_c 1 %-1 % (ns) |",
        "|---|---|---|---|---|---|",
    ]
    for name, h in theory:
        lines.append(f"| {name} | {h.modulus / 1e9:.2f} | {h.delta_max * 1e9:.1f} | "
                     f"{h.contact_radius * 1e6:.3f} | {h.force_max * 1e3:.3f} | "
                     f"{h.duration(0.01) * 1e9:.2f} |")
    figure(rows)
    lines += [
        "",
        "![Contact force against Hertz](figures/hertz_force.png)",
    ]
    if WALL_STUDY_JSON.exists():
        lines += wall_study_lines(json.loads(WALL_STUDY_JSON.read_text()))
    lines += [
        "",
        "## Method",
        "",
        "The sphere's lowest particles start 1.5 spacings above the plate's top ones",
        "(1 spacing above the wall); until the surfaces touch the sphere moves rigidly, so the instant of",
        "touching is (gap - dx) / v with the gap of the particle centres at the start. The",
        "force is 2 pi times the sum of the axial forces on the sphere's particles (per",
        "radian in axisymmetric mode), written every 5 steps. The plate, 25 um in radius",
        "and depth, rests on its two lowest rows (axial force held at zero); its finite",
        "size and its elastic waves are part of the measured numbers (a larger plate in",
        "the findings above), and the waves carry away a few per cent of the energy",
        "(Hunter's estimate 1.04 (v/c)^0.6: 2 % at 10 m/s), which lowers e. The rigid",
        "wall is `fix axisph/wall ylo 0` (docs/fix_axisph_wall.rst); the sphere touches it",
        "when its lowest particles are half a spacing above the plane.",
        "",
        "## How these were made",
        "",
        *(f"- `{command}`" for command in commands),
    ]
    (DOCS / "verification-contact.md").write_text("\n".join(lines) + "\n")


def findings(rows: list[dict]) -> list[str]:
    """What the table shows, from its rows: the deviations from Hertz per packing at its
    finest spacing, the restitution and the impulse before touching."""
    out = []
    for packing in ("rings", "lattice"):
        mine = [r for r in rows if r["packing"] == packing]
        if not mine:
            continue
        # the finest run of each scene
        last = [min((r for r in mine if r["scene"] == name), key=lambda r: r["dx"])
                for name in dict.fromkeys(r["scene"] for r in mine)]
        force = [r["force_max"] / r["force_hertz"] - 1.0 for r in last]
        span = [r["duration"] / r["duration_hertz"] - 1.0 for r in last]
        spacings = ", ".join(sorted({f"{r['dx'] * 1e6:g}" for r in last}))
        out.append(f"- {packing}: at the finest spacing of each scene ({spacings} um) F_max "
                   f"is {100 * min(force):+.1f} % to {100 * max(force):+.1f} % and t_c "
                   f"{100 * min(span):+.1f} % to {100 * max(span):+.1f} % from Hertz's.")
    if any(r["packing"] == "lattice" for r in rows):
        out.append("- The square-lattice sphere ends in a staircase with a flat bottom row "
                   "a few spacings wide; while Hertz's approach delta_max (table below) is "
                   "below a spacing that row, not a sphere, meets the target: the measured "
                   "contact is not Hertz's and does not approach it at these spacings (at 50 "
                   "m/s, where delta_max is 2-4 spacings, it comes within 3 %). The "
                   "ring-packed sphere (`axisph.bodies.ring_sphere`) has a round surface.")
    damped = [(r, b) for r in rows if r["scene"] == DAMPED[0] for b in rows
              if b["scene"] == SCENES[0][0] and b["dx"] == r["dx"] and b["packing"] == r["packing"]]
    if damped:
        change = max(abs(r[k] / b[k] - 1.0) for r, b in damped
                     for k in ("force_max", "duration", "restitution"))
        al = load("Al-paper")
        springs = [r["duration"] * math.sqrt(2.0 * al.longitudinal_modulus
                                             / al.rho0) / (2.0 * math.pi * r["dx"])
                   for r, _ in damped]
        spacings = ", ".join(f"{r['dx'] * 1e6:g}" for r, _ in damped)
        out.append(f"- With the contact damped at {DAMPED[4].split()[-1]} of critical "
                   f"F_max, t_c and e change by at most {100 * change:.2f} % ({spacings} um): "
                   f"the contact lasts {min(springs):.0f}-{max(springs):.0f} periods of the "
                   "contact springs, whose own oscillation is what the damping takes.")
    larger = [(r, b) for r in rows if r["scene"] == LARGE[0] for b in rows
              if b["scene"] == SCENES[1][0] and b["dx"] == r["dx"]
              and b["packing"] == r["packing"]]
    if larger:
        cells = "; ".join(
            f"{r['dx'] * 1e6:g} um: F_max {r['force_max'] / r['force_hertz']:.4f} against "
            f"{b['force_max'] / b['force_hertz']:.4f}, t_c {r['duration'] / r['duration_hertz']:.4f}"
            f" against {b['duration'] / b['duration_hertz']:.4f} of Hertz's, e "
            f"{r['restitution']:.4f} against {b['restitution']:.4f}" for r, b in larger)
        out.append(f"- The plate's finite size: a plate of {LARGE_PLATE * 1e6:g} um instead of "
                   f"{PLATE * 1e6:g} um (radius and depth) at 50 m/s: {cells}. A larger plate "
                   "does not bring the contact closer to Hertz's half-space: what its base "
                   "and rim reflect back into the sphere within the contact (the elastic "
                   "waves cross 25 um in 4 ns, the contact lasts 29 ns) is part of the "
                   "measured contact at either size.")
    e = [r["restitution"] for r in rows]
    before = max(r["impulse_before_touch"] for r in rows)
    out.append(f"- Restitution {min(e):.3f} to {max(e):.4f} (lowest at 50 m/s, where the "
               "plate's elastic waves take the energy Hunter's estimate below gives); "
               f"impulse before the surfaces touch at most {100 * before:.2f} %; without "
               "the artificial viscosity the bodies bounce as with it.")
    return out


def figure(rows: list[dict]) -> None:
    """The force histories of the finest runs of each scene against Hertz's."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(SCENES), figsize=(4.2 * len(SCENES), 3.4))
    for ax, (name, speed, plate, *_) in zip(axes, SCENES):
        t, f = hertz_of(speed, plate).history()
        ax.plot(t * 1e9, f * 1e3, "k-", lw=2, label="Hertz")
        for r in rows:
            if r["scene"] == name and "history" in r:
                h = np.array(r["history"])
                ax.plot(h[:, 0] * 1e9, h[:, 1] * 1e3, lw=1,
                        label=f"{r['packing']}, dx {r['dx'] * 1e6:g} um")
        ax.set_xlim(-2, t[-1] * 1e9 * 1.15)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("time from touching (ns)")
        ax.set_ylabel("contact force (mN)")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(DOCS / "figures" / "hertz_force.png", dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, nargs="+", default=[0.25e-6, 0.125e-6, 0.0625e-6])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--json", type=Path, default=DATA / "hertz.json")
    parser.add_argument("--packing", choices=["rings", "lattice"], nargs="+",
                        default=["rings"], help="the sphere's particles (see axisph.bodies)")
    parser.add_argument("--from-json", type=Path)
    parser.add_argument("--only", choices=[name for name, *_ in EXTRA],
                        help="run this scene alone")
    parser.add_argument("--append", action="store_true",
                        help="add the rows to those of --json instead of replacing them")
    parser.add_argument("--wall-variants", action="store_true",
                        help="the wall at 10 m/s and the largest --dx with the settings of "
                        "WALL_VARIANTS, added to the wall study's rows")
    parser.add_argument("--wall-study", action="store_true",
                        help="the rigid wall at several speeds and two stiffnesses "
                        f"(writes {WALL_STUDY_JSON.relative_to(DATA.parent.parent)})")
    args = parser.parse_args()
    command = "python bench/hertz.py " + " ".join(
        ["--dx", *(f"{d:g}" for d in args.dx), "--np", str(args.np), "--packing",
         *args.packing] + ([f"--only '{args.only}'"] if args.only else [])
        + (["--append"] if args.append else []))
    if args.wall_study or args.wall_variants:
        flag = "--wall-study" if args.wall_study else "--wall-variants"
        command = (f"python bench/hertz.py {flag} --dx "
                   + " ".join(f"{d:g}" for d in args.dx) + f" --np {args.np}")
        if args.wall_study:
            study = {"commands": [command], "rows": wall_study(args.dx, args.np)}
        else:
            study = json.loads(WALL_STUDY_JSON.read_text())
            study = {"commands": study.get("commands", [study.get("command")]) + [command],
                     "rows": [r for r in study["rows"] if "variant" not in r]
                     + wall_variants(max(args.dx), args.np)}
        WALL_STUDY_JSON.write_text(json.dumps(study, indent=1) + "\n")
        saved = json.loads(args.json.read_text())
        write_page(saved["rows"], saved.get("commands", [saved.get("command")]))
        return
    if args.from_json:
        saved = json.loads(args.from_json.read_text())
        write_page(saved["rows"], saved.get("commands", [saved.get("command")]))
        return
    rows, commands = [], [command]
    if args.append and args.json.exists():
        saved = json.loads(args.json.read_text())
        rows, commands = saved["rows"], saved.get("commands", [saved.get("command")]) + commands
    for packing, dx in itertools.product(args.packing, args.dx):
        scenes = SCENES + ([NO_VISCOSITY] if dx == args.dx[min(1, len(args.dx) - 1)] else [])
        if args.only:
            scenes = [scene for scene in EXTRA if scene[0] == args.only]
        for scene in scenes:
            rows.append(run_scene(dx, scene, args.np, packing))
            r = rows[-1]
            print(f"{r['scene']:40s} dx {dx:.4g}: F/Hertz {r['force_max'] / r['force_hertz']:.4f}"
                  f" t/Hertz {r['duration'] / r['duration_hertz']:.4f} e {r['restitution']:.4f}"
                  f" before {r['impulse_before_touch']:.4f} drift {r['energy_drift']:.4f}"
                  f" {r['seconds']:.0f} s", flush=True)
    args.json.write_text(json.dumps({"commands": commands, "rows": rows}, indent=1) + "\n")
    write_page(rows, commands)


if __name__ == "__main__":
    main()
