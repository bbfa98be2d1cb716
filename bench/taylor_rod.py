"""Taylor's rod on a rigid wall: an OFHC copper rod (L0 = 25.4 mm, D0 = 7.62 mm) at
190 m/s on fix axisph/wall, at several resolutions; the final length and foot diameter
against the experiment, and the temperature of the impact face against the layers behind
it.

    python bench/taylor_rod.py [--cells 10 20 40] [--artcond 0.1 0] [--damping 0] [--np 2]
                               [--json FILE] [--append]
    python bench/taylor_rod.py --from-json docs/data/taylor-rod.json    (rewrite the page)

--cells: particles across the rod's radius (dx = 3.81 mm / cells); --artcond: the artificial
conductivity alpha_u of pair_style axisph (0.1 is its default, 0 none); --damping: that of
the wall (fix axisph/wall damping, default 0); --append: add the rows to those of the JSON
file (the page shows all). The run stops when the
kinetic energy has fallen below 1 % of its start (the rod is at rest but for its elastic
ringing) or at 150 us. Measured: the final length (top to bottom surface), the foot
diameter (twice the largest radius of the bottom row plus a spacing), the temperature of
the axis column in the rows next to the wall, the largest temperature and where it is,
the heat of the viscosity over the kinetic energy, the energy drift, the run time.
Writes docs/data/taylor-rod.json and docs/verification-taylor.md.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
from axisph.dump import read_dump
from axisph.materials import load, pair_coeff_keywords
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, DOCS, checked

LENGTH, DIAMETER, SPEED = 25.4e-3, 7.62e-3, 190.0
# Johnson and Cook 1983 / Johnson and Holmquist 1988 (OFHC copper, 190 m/s)
EXPERIMENT = {"length": 16.21e-3, "foot": 13.56e-3}

DECK = """
units si
dimension 2
atom_style atomic
boundary f f p
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0.0
region box block 0 {xhi} {ylo} {yhi} -0.5 0.5 units box
create_box 1 box
region rod block 0 {radius} 0 {length} -0.5 0.5 units box
create_atoms 1 region rod
displace_atoms all move 0 {shift} 0 units box
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric {dx}
pair_style axisph artcond {artcond}
pair_coeff 1 1 {cu}
balance 1.05 shift x 10 1.05
fix wall all axisph/wall ylo 0.0 damping {damping}
velocity all set 0 -{v} 0 units box
variable t equal time
variable ke equal f_sph[4]
thermo_style custom step time f_sph[4] f_sph[9] f_sph[15] f_sph[17] f_wall[1]
thermo_modify format float %.10g norm no
thermo 200
fix stop all halt 100 v_ke < {kestop} error continue
fix late all halt 100 v_t > 1.5e-4 error continue
run 100000000
write_dump all custom final.dump id x y vx vy d_temp d_epsp modify format float %.10g
"""


def deck(cells: int, artcond: float = 0.1, damping: float = 0.0) -> tuple[str, float]:
    dx = 0.5 * DIAMETER / cells
    cu = load("OFHC-Cu")
    mass = cu.rho0 * np.pi * (0.5 * DIAMETER) ** 2 * LENGTH
    text = DECK.format(dx=dx, xhi=2.5 * DIAMETER, ylo=-4 * dx, yhi=LENGTH + 4 * dx,
                       radius=0.5 * DIAMETER, length=LENGTH, shift=0.5 * dx, skin=0.4 * dx,
                       cu=pair_coeff_keywords(cu), v=SPEED, artcond=artcond, damping=damping,
                       kestop=0.01 * 0.5 * mass * SPEED ** 2)
    return text, dx


def measure(folder: Path, output: str, dx: float) -> dict:
    frame = read_dump(folder / "final.dump")[-1]
    x, y, temp = frame["x"], frame["y"], frame["d_temp"]
    bottom = y < y.min() + 0.5 * dx
    # the layers of one spacing from the wall, over the inner quarter of the rod's diameter
    # (r < D0 / 4): the mean temperature of each
    inner = x < 0.25 * DIAMETER
    layer = np.floor((y - y.min()) / dx + 0.5).astype(int)
    layers = [float(temp[inner & (layer == k)].mean()) for k in range(6)]
    table = thermo_tables(output)[-1]
    ke0 = table["f_sph[4]"][0]
    hottest = int(np.argmax(temp))
    return {
        "length": float(y.max() - y.min() + dx),
        "foot": float(2.0 * x[bottom].max() + dx),
        "face_layers": layers,
        "tmax": float(temp.max()),
        "tmax_at": [float(x[hottest]), float(y[hottest])],
        "epsp_max": float(frame["d_epsp"].max()),
        "viscous_heat": float(table["f_sph[9]"][-1] / ke0),
        "energy_drift": float(table["f_sph[15]"][-1]),
        "time": float(table["Time"][-1]),
        "eroded": int(table["f_sph[17]"][-1]),
        "particles": len(x),
    }


def run(cells: int, artcond: float, damping: float, nprocs: int) -> dict:
    text, dx = deck(cells, artcond, damping)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "in.taylor"
        path.write_text(text)
        result = checked(run_lammps(path, nprocs=nprocs, cwd=tmp, timeout=None), "taylor rod")
        row = measure(Path(tmp), result.output, dx)
    row.update(cells=cells, artcond=artcond, damping=damping, dx=dx,
               seconds=result.loop_time)
    return row


def skin(row: dict) -> bool:
    """A hot skin: the layer at the wall more than twice as far above the second layer
    as the second is above the third (a resolved gradient changes slowly over a layer)."""
    t = row["face_layers"]
    return t[0] - t[1] > 2.0 * abs(t[1] - t[2]) + 5.0


def skin_verdict(rows: list[dict]) -> str:
    """Whether the finest of the rows (by spacing) has a hot skin, and whether the first
    layer's excess over the second shrinks with the spacing."""
    excess = [r["face_layers"][0] - r["face_layers"][1] for r in rows]
    if not skin(rows[-1]):
        return "no skin beyond the resolved gradient"
    if len(rows) > 1 and excess[-1] < 0.8 * excess[0]:
        return ("the layer at the wall hotter than the gradient behind it gives, by an excess "
                "that shrinks with the spacing")
    return "a hot skin of one particle layer at the wall, which does not shrink with the spacing"


def findings(rows: list[dict]) -> str:
    """What the rows of one artificial conductivity show: length and foot against the
    experiment at the finest spacing, the viscous heat with the spacing, the layers at the
    wall and where the hottest particle sits."""
    fine = max(rows, key=lambda r: r["cells"])
    where = ", ".join(f"{r['tmax_at'][0] / r['dx']:.1f}" for r in rows)
    return (
        f"With artcond {fine['artcond']:g}, wall damping {fine.get('damping', 0.0):g}: at "
        f"{fine['cells']} cells the final length is "
         f"{100 * (fine['length'] / EXPERIMENT['length'] - 1):+.1f} % and the foot "
         f"{100 * (fine['foot'] / EXPERIMENT['foot'] - 1):+.1f} % from the experiment; the "
         "heat of the viscosity falls with the spacing ("
         + ", ".join(f"{100 * r['viscous_heat']:.1f} %" for r in rows) + "). The layer at "
         "the wall is hotter than the one behind it by "
         + ", ".join(f"{r['face_layers'][0] - r['face_layers'][1]:.0f}" for r in rows)
         + " K, while the second is hotter than the third by "
         + ", ".join(f"{r['face_layers'][1] - r['face_layers'][2]:.0f}" for r in rows)
         + " K: " + skin_verdict(rows) + ". The layer at the wall reaches "
         + ", ".join(f"{r['face_layers'][0]:.0f}" for r in rows) + " K"
         + (", changing by " + ", ".join(f"{b['face_layers'][0] - a['face_layers'][0]:+.0f}"
                                         for a, b in zip(rows, rows[1:]))
            + " K from one spacing to the next" if len(rows) > 1 else "")
         + ". The hottest particle sits in the impact face at "
         f"r / dx = {where} and reaches " + ", ".join(f"{r['tmax']:.0f}" for r in rows)
         + " K.")


def group_key(row: dict) -> tuple:
    """Rows by artificial conductivity (largest first), wall damping, then spacing."""
    return (-row.get("artcond", 0.0), row.get("damping", 0.0), row["cells"])


def damping_effect(rows: list[dict]) -> str:
    """What the wall's damping changes against the undamped wall at the same spacing and
    artificial conductivity."""
    pairs = [(a, b) for a in rows for b in rows
             if a.get("damping", 0.0) == 0.0 and b.get("damping", 0.0) > 0.0
             and a["cells"] == b["cells"] and a.get("artcond") == b.get("artcond")]
    if not pairs:
        return ""
    layers = max(abs(x - y) for a, b in pairs
                 for x, y in zip(a["face_layers"][:3], b["face_layers"][:3]))
    length = max(abs(a["length"] - b["length"]) for a, b in pairs)
    foot = max(abs(a["foot"] - b["foot"]) for a, b in pairs)
    return (f"The damped wall changes the temperatures of the first three layers by at most "
            f"{layers:.0f} K, the final length by at most {length * 1e3:.2f} mm and the foot "
            f"by at most {foot * 1e3:.2f} mm against the undamped wall at the same spacing: "
            "the face's heat does not come from the ringing of the wall's springs.\n")


def write_page(rows: list[dict], commands: list[str]) -> None:
    lines = [
        "# Taylor's rod on a rigid wall",
        "",
        "An OFHC copper rod (L0 = 25.4 mm, D0 = 7.62 mm, Johnson-Cook, the OFHC-Cu of",
        "`python/axisph/data/materials.json`) hits a rigid frictionless wall",
        "(`fix axisph/wall`) at 190 m/s; everything else at the defaults of `pair_style",
        "axisph` and `fix axisph`, with its artificial conductivity (*artcond*, default 0.1)",
        "and without it (0), on an undamped wall and on one damped at 0.1 of critical",
        "(`fix axisph/wall ... damping 0.1`). Experiment (Johnson and Cook 1983; Johnson and",
        (f"Holmquist 1988): final length {EXPERIMENT['length'] * 1e3:.2f} mm, foot diameter "
         f"{EXPERIMENT['foot'] * 1e3:.2f} mm."),
        "",
        ("| artcond | wall damping | cells across R | dx (mm) | particles | L_f (mm) | "
         "foot (mm) | T face layer 1, 2, 3 (K) | T max (K) at (r, z) mm | eps_p max | "
         "visc. heat / KE0 | drift | run (s) |"),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in sorted(rows, key=group_key):
        t = r["face_layers"]
        lines.append(
            f"| {r.get('artcond', 0.0):g} | {r.get('damping', 0.0):g} | {r['cells']} | {r['dx'] * 1e3:.4g} | {r['particles']} | {r['length'] * 1e3:.2f} | "
            f"{r['foot'] * 1e3:.2f} | {t[0]:.0f}, {t[1]:.0f}, {t[2]:.0f} | {r['tmax']:.0f} at "
            f"({r['tmax_at'][0] * 1e3:.2f}, {r['tmax_at'][1] * 1e3:.2f}) | {r['epsp_max']:.2f} | "
            f"{100 * r['viscous_heat']:.1f} % | {100 * r['energy_drift']:.2f} % | "
            f"{r['seconds']:.0f} |")
    lines += [
        "",
        "'T face layer k' is the mean temperature of the particles of the k-th layer of",
        "one spacing counted from the wall, within r < D0 / 4, at the end of the run; a",
        "numerical hot skin shows as a first layer far hotter than the second. The drift is the",
        "energy drift of fix axisph over the largest kinetic energy; the viscous heat is",
        "that of the artificial viscosity (Balsara's switch, its default floor).",
        "",
        *[findings(sorted((r for r in rows if group_key(r)[:2] == g), key=group_key)) + "\n"
          for g in dict.fromkeys(group_key(r)[:2] for r in sorted(rows, key=group_key))],
        damping_effect(rows),
        "",
        "## How these were made",
        "",
        *[f"- `{command}`" for command in commands],
    ]
    (DOCS / "verification-taylor.md").write_text("\n".join(lines) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, nargs="+", default=[10, 20, 40])
    parser.add_argument("--artcond", type=float, nargs="+", default=[0.1, 0.0])
    parser.add_argument("--damping", type=float, nargs="+", default=[0.0])
    parser.add_argument("--append", action="store_true")
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--json", type=Path, default=DATA / "taylor-rod.json")
    parser.add_argument("--from-json", type=Path)
    args = parser.parse_args()
    if args.from_json:
        saved = json.loads(args.from_json.read_text())
        write_page(saved["rows"], commands_of(saved))
        return
    command = ("python bench/taylor_rod.py --cells " + " ".join(map(str, args.cells))
               + " --artcond " + " ".join(f"{a:g}" for a in args.artcond)
               + (" --damping " + " ".join(f"{d:g}" for d in args.damping)
                  if args.damping != [0.0] else "") + f" --np {args.np}"
               + (" --append" if args.append else ""))
    saved = (json.loads(args.json.read_text()) if args.append and args.json.exists()
             else {"rows": []})
    rows = saved["rows"]
    commands = [*commands_of(saved), command] if args.append else [command]
    for artcond in args.artcond:
        for damping in args.damping:
            for cells in args.cells:
                rows.append(run(cells, artcond, damping, args.np))
                report(rows[-1])
    args.json.write_text(json.dumps({"commands": commands, "rows": rows}, indent=1) + "\n")
    write_page(rows, commands)


def commands_of(saved: dict) -> list[str]:
    """The commands that made the rows of a saved JSON file."""
    return saved.get("commands", [saved["command"]] if "command" in saved else [])


def report(r: dict) -> None:
    print(f"artcond {r['artcond']:g} damping {r['damping']:g} cells {r['cells']}: "
          f"L {r['length'] * 1e3:.2f} mm foot {r['foot'] * 1e3:.2f} mm "
          f"face {[round(t) for t in r['face_layers'][:3]]} tmax {r['tmax']:.0f} "
          f"visc {r['viscous_heat']:.3f} drift {r['energy_drift']:.4f} "
          f"{r['seconds']:.0f} s", flush=True)

if __name__ == "__main__":
    main()
