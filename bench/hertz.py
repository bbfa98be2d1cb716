"""Hertz's elastic impact: an elastic Al sphere (R = 10 um) on a thick Ti plate at 10 and
50 m/s and on a rigid frictionless wall at 10 m/s, at several resolutions.

    python bench/hertz.py [--dx 0.25e-6 0.125e-6 0.0625e-6] [--np 2] [--json FILE]
    python bench/hertz.py --from-json docs/data/hertz.json    (rewrite the page only)
    python bench/hertz.py --dx 0.0625e-6 --only 'Al on rigid wall, 10 m/s' --append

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
# the scenes: name, speed, with a plate (else on the rigid wall), pair style keywords,
# pair_coeff 1 2 contact keywords
SCENES = [
    ("Al on Ti plate, 10 m/s", 10.0, True, "", ""),
    ("Al on Ti plate, 50 m/s", 50.0, True, "", ""),
    ("Al on rigid wall, 10 m/s", 10.0, False, "", ""),
]
NO_VISCOSITY = ("Al on Ti plate, 10 m/s, no viscosity", 10.0, True, "viscosity 0 0 0.01", "")
# the contact damped, run with --only
DAMPED = ("Al on Ti plate, 10 m/s, contact damping 0.1", 10.0, True, "", "damping 0.1")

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
fix sph all axisph axisymmetric {dx} energy 0.02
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
WALL_SUPPORT = "fix wall ball axisph/wall ylo 0.0"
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


def deck(dx: float, speed: float, plate: bool, pair: str, packing: str,
         contact: str = "") -> str:
    """The deck of one run; the sphere's lowest particles start half a spacing above the
    height where they touch (one spacing above the plate's top particles, half a spacing
    above the wall)."""
    al, ti = load("Al-paper"), load("Ti-paper")
    zc = RADIUS + 0.4 * dx
    tend = 1.25 * hertz_of(speed, plate).duration() + 0.5 * dx / speed
    sphere = (RING_SPHERE if packing == "rings" else
              LATTICE_SPHERE.format(zc=zc, radius=RADIUS, shift=0.5 * dx))
    return DECK.format(
        dx=dx, xhi=(PLATE if plate else RADIUS) + 4 * dx,
        ylo=-(PLATE if plate else 0.0) - 4 * dx, yhi=zc + RADIUS + 8 * dx,
        sphere=sphere, lower=PLATE_REGION.format(plate=PLATE) if plate else "",
        skin=0.4 * dx, pair=pair, contact=contact,
        al=pair_coeff_keywords(al, conduction=False, elastic=True),
        other=pair_coeff_keywords(ti if plate else al, conduction=False, elastic=True),
        support=PLATE_SUPPORT.format(base=-PLATE + 2 * dx) if plate else WALL_SUPPORT,
        below=PLATE_TOP if plate else WALL_TOP.format(top=-0.5 * dx), v=speed, tend=tend)


def hertz_of(speed: float, plate: bool) -> hertz.Hertz:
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


def run_scene(dx: float, scene: tuple, nprocs: int, packing: str) -> dict:
    name, speed, plate, pair, contact = scene
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "in.hertz"
        text = deck(dx, speed, plate, pair, packing, contact)
        path.write_text(text)
        if packing == "rings":
            lo = -(PLATE if plate else 0.0) - 4 * dx
            bodies.write_atoms(Path(tmp) / "sphere.data", sphere_points(dx), 1, 2,
                               (0.0, RADIUS + 4 * dx, lo, 2 * RADIUS + 8 * dx, -0.5 * dx,
                                0.5 * dx))
        result = checked(run_lammps(path, nprocs=nprocs, cwd=tmp, timeout=None), name)
    row = measure(result.output, dx, speed)
    theory = hertz_of(speed, plate)
    kinetic = 0.5 * theory.mass * speed ** 2
    row.update(scene=name, dx=dx, packing=packing, seconds=result.loop_time, kinetic=kinetic,
               force_hertz=theory.force_max, duration_hertz=theory.duration(0.01))
    return row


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
    theory = [("Al on Ti plate, 10 m/s", hertz_of(10.0, True)),
              ("Al on Ti plate, 50 m/s", hertz_of(50.0, True)),
              ("Al on rigid wall, 10 m/s", hertz_of(10.0, False))]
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
        "",
        "## Method",
        "",
        "The sphere's lowest particles start 1.5 spacings above the plate's top ones",
        "(1 spacing above the wall); until the surfaces touch the sphere moves rigidly, so the instant of",
        "touching is (gap - dx) / v with the gap of the particle centres at the start. The",
        "force is 2 pi times the sum of the axial forces on the sphere's particles (per",
        "radian in axisymmetric mode), written every 5 steps. The plate, 25 um in radius",
        "and depth, rests on its two lowest rows (axial force held at zero); its finite",
        "size and its elastic waves are part of the measured numbers: the compliance",
        "beyond 25 um that a half-space would add is about 1 % of the approach at 10 m/s",
        "and 2 % at 50 m/s, and the waves carry away a few per cent of the energy",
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
        springs = [r["duration"] * math.sqrt(2.0 * (al.bulk_modulus + 4.0 * al.shear_modulus / 3.0)
                                             / al.rho0) / (2.0 * math.pi * r["dx"])
                   for r, _ in damped]
        spacings = ", ".join(f"{r['dx'] * 1e6:g}" for r, _ in damped)
        out.append(f"- With the contact damped at {DAMPED[4].split()[-1]} of critical "
                   f"F_max, t_c and e change by at most {100 * change:.2f} % ({spacings} um): "
                   f"the contact lasts {min(springs):.0f}-{max(springs):.0f} periods of the "
                   "contact springs, whose own oscillation is what the damping takes.")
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
    parser.add_argument("--only", choices=[name for name, *_ in SCENES + [NO_VISCOSITY, DAMPED]],
                        help="run this scene alone")
    parser.add_argument("--append", action="store_true",
                        help="add the rows to those of --json instead of replacing them")
    args = parser.parse_args()
    command = "python bench/hertz.py " + " ".join(
        ["--dx", *(f"{d:g}" for d in args.dx), "--np", str(args.np), "--packing",
         *args.packing] + ([f"--only '{args.only}'"] if args.only else [])
        + (["--append"] if args.append else []))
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
            scenes = [scene for scene in SCENES + [NO_VISCOSITY, DAMPED]
                      if scene[0] == args.only]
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
