"""Stability map of the cold-spray scene: time-step factors, velocity, size, materials.

Runs examples/stability-map/in.map one parameter at a time around the paper's
scene (Al on Ti, 550 m/s, 20 um, level 2, kappa1 = 0.3, kappa2 = 0.1) and
records for each run: whether it reached the end (40 ns after contact, scaled
with the diameter), the first sign of trouble, the energy error, the hottest
particle, how far an atom got into the other body (the largest share of its
kernel sum from the other body), and the run time.

Writes docs/data/stability_map.json and docs/figures/stability_map.png;
bench/stability_report.py puts them into docs/stability.md.

    python bench/stability_map.py [--level 2] [--jobs 2]
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.dump import read_dump
from axisph.materials import load
from axisph.runner import run_lammps
from axisph.scene import REMOVED, SUPPORT
from axisph.thermo import thermo_tables
from common import DATA, EXAMPLES, FIGURES

DECK = EXAMPLES / "stability-map" / "in.map"
RESULT = DATA / "stability_map.json"
FIGURE = FIGURES / "stability_map.png"
# the thermo columns of in.map
COLUMNS = ("Step", "Time", "f_sph[1]", "f_sph[4]", "f_sph[5]", "f_sph[6]", "c_tmax", "c_ymin",
           "f_sph[12]", "f_sph[15]")

BASE = {"pair": "AlTi", "v": 550.0, "diameter": 20e-6, "kappa1": 0.3, "kappa2": 0.1,
        "cstiff": 1.0, "cdamp": 0.0, "ringarea": 0.0}
SWEEPS = {
    "kappa1": [0.2, 0.3, 0.4, 0.5, 0.6],
    "kappa2": [0.05, 0.1, 0.2, 0.3, 0.4],
    "v": [300.0, 550.0, 800.0, 1000.0, 1500.0],
    "diameter": [5e-6, 20e-6, 50e-6],
    "pair": ["AlTi", "CuAl", "AlSteel", "WTi"],
}
# beyond the one-at-a-time sweeps: the speeds at which the default contact lets the bodies
# pass through each other on the axis, with a penalty contact twice as stiff, damped at
# 0.1 of critical, or with the converged rings' own areas in the overlap (ringarea 1.5)
EXTRA = [{"v": 1000.0, "cstiff": 2.0}, {"v": 1500.0, "cstiff": 2.0},
         {"v": 1000.0, "cdamp": 0.1}, {"v": 1500.0, "cdamp": 0.1},
         {"v": 1000.0, "ringarea": 1.5}, {"v": 1500.0, "ringarea": 1.5}]
# melting temperature of the particle material (Johnson-Cook T_m; Cu and W: the sets of
# in.map)
AL_TM = load("Al-paper").johnson_cook.Tm
MELT = {"AlTi": AL_TM, "CuAl": 1356.0, "AlSteel": AL_TM, "WTi": 1723.0}


def configurations():
    seen, out = set(), []
    for key, values in SWEEPS.items():
        for value in values:
            cfg = dict(BASE, **{key: value})
            ident = tuple(sorted(cfg.items()))
            if ident not in seen:
                seen.add(ident)
                out.append(cfg)
    return out + [dict(BASE, **extra) for extra in EXTRA]


def spacing_of(output: str) -> float | None:
    """The particle spacing the deck prints with its scene."""
    info = re.search(r"axisph map: .* dx (\S+) t0", output)
    return float(info.group(1)) if info else None


def analyse(cfg, output: str, wall: float, dump: Path | None = None):
    tables = [t for t in thermo_tables(output) if tuple(t) == COLUMNS]
    data = (np.concatenate([np.column_stack([t[c] for c in COLUMNS]) for t in tables])
            if tables else np.zeros((0, len(COLUMNS))))
    # keep the rows after the clock reset at the first contact
    back = np.where(np.diff(data[:, 1]) < 0.0)[0] if len(data) else []
    if len(back):
        data = data[back[-1] + 1:]
    error = next((line.strip() for line in output.splitlines() if "ERROR" in line), None)
    out = dict(cfg, wall=wall, error=error, rows=len(data))
    if len(data) == 0:
        out.update(status="failed before contact", trouble=error or "no output")
        return out
    t, tmax, embedded = data[:, 1], data[:, 6], data[:, 8]
    # fix axisph's energy drift over its reference (the kinetic energy at contact), the
    # energy of removed fragments included
    energy = data[:, 9]
    removed = REMOVED.findall(output.split("axisph map:", 1)[-1])
    out["removed"] = int(removed[-1][0]) if removed else 0
    out.update(t_end_ns=float(t[-1] * 1e9), energy_error=float(energy[-1]),
               energy_error_max=float(np.max(np.abs(energy))), tmax_K=float(np.max(tmax)),
               tmax_over_tm=float(np.max(tmax) / MELT[cfg["pair"]]),
               embedded_max=float(np.max(embedded)))
    signs = []
    over = np.where(np.abs(energy) > 0.01)[0]
    if len(over):
        signs.append((t[over[0]], "energy error > 1 %"))
    melt = np.where(tmax > MELT[cfg["pair"]])[0]
    if len(melt):
        signs.append((t[melt[0]], "an atom above the particle's T_m"))
    inside = np.where(embedded > 0.6)[0]
    if len(inside):
        signs.append((t[inside[0]], "an atom with > 0.6 of its kernel sum from the other body"))
    # the particle through the plate (D/2 thick) to the rigid base, within a kernel support:
    # the plate's remainder under it is squeezed into a film
    dx = spacing_of(output)
    if dx:
        through = np.where(data[:, 7] + 0.5 * cfg["diameter"] < SUPPORT * dx)[0]
        out["through_plate"] = bool(len(through))
        if len(through):
            signs.append((t[through[0]], ("the particle through the plate, within a "
                                          "kernel support of the rigid base")))
    signs.sort()
    trouble = [f"{what} at {when * 1e9:.1f} ns" for when, what in signs]
    if out["removed"]:
        trouble.append(f"{out['removed']} fragment particle(s) left the box and were removed")
    mixed = axis_mixing(dump, dx) if (dump and dx) else 0
    if mixed:
        out["axis_mixed"] = mixed
        trouble.append(f"at the end {mixed} plate particle(s) of the two columns next to the "
                       "axis lie above the particle's lowest atom there (the bodies "
                       "interpenetrate on the axis)")
    if error:
        trouble.append(error.replace("ERROR: ", "")[:160])
    out.update(status="stopped" if error else "completed",
               trouble="; ".join(trouble) if trouble else "none")
    return out


def axis_mixing(dump: Path, dx: float) -> int:
    """The plate particles of the two columns next to the axis (r < 2 dx) that lie above
    the lowest particle atom of those columns in the last frame: bodies that passed into
    each other on the axis."""
    frames = read_dump(dump) if dump.is_file() else []
    if not frames:
        return 0
    f = frames[-1]
    near = f["x"] < 2.0 * dx
    part, plate = near & (f["type"] == 1), near & (f["type"] == 2)
    if not (part.any() and plate.any()):
        return 0
    return int(np.count_nonzero(f["y"][plate] > f["y"][part].min()))


def run_one(cfg, level: int, work: Path, deck: Path):
    tag = "-".join(f"{k}_{v:g}" if isinstance(v, (int, float)) else f"{k}_{v}"
                   for k, v in cfg.items())
    run_dir = work / tag
    run_dir.mkdir()
    scale = cfg["diameter"] / 20e-6
    variables = dict(cfg, level=level, tend=40e-9 * scale, tdump=40e-9 * scale, dump="map.dump")
    start = time.perf_counter()
    res = run_lammps(deck, variables, nprocs=1, cwd=run_dir)
    wall = time.perf_counter() - start
    out = analyse(cfg, res.output, wall, run_dir / "map.dump")
    print(f"{tag}: {out['status']}, {wall:.0f} s, trouble: {out['trouble']}", flush=True)
    return out


def label_of(key, value):
    if key == "diameter":
        return f"{value * 1e6:g} um"
    return f"{value:g}" if isinstance(value, float) else str(value)


def colour(run) -> str:
    if run["status"] != "completed":
        return "tab:red"
    return "tab:green" if run["trouble"] == "none" else "tab:orange"


def plot(result) -> None:
    runs = result["runs"]

    def find(cfg):
        return next(r for r in runs if all(r[c] == v for c, v in cfg.items()))

    panels = [(key, [(label_of(key, v), find(dict(BASE, **{key: v}))) for v in values])
              for key, values in SWEEPS.items()]
    fig, axes = plt.subplots(1, len(panels), figsize=(16, 3.8))
    for ax, (title, entries) in zip(axes, panels):
        xs = list(range(len(entries)))
        energies = [abs(run.get("energy_error", np.nan)) * 100 for _, run in entries]
        ax.bar(xs, [e if np.isfinite(e) else 0.0 for e in energies],
               color=[colour(run) for _, run in entries])
        ax.axhline(1.0, color="gray", ls="--", lw=0.8)
        ax.set_xticks(xs)
        ax.set_xticklabels([label for label, _ in entries], fontsize=8)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("|energy error| (% of KE0)")
    fig.suptitle("stability map (green: clean, orange: completed with a warning sign, "
                 "red: stopped)", fontsize=9)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=2)
    parser.add_argument("--jobs", type=int, default=2, help="single-rank runs at a time")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(lambda c: run_one(c, args.level, Path(tmp), DECK),
                             configurations()))
    result = {"command": f"python bench/stability_map.py --level {args.level} --jobs {args.jobs}",
              "level": args.level, "base": BASE, "runs": runs}
    RESULT.parent.mkdir(parents=True, exist_ok=True)
    RESULT.write_text(json.dumps(result, indent=1))
    plot(result)
    print(f"wrote {RESULT} and {FIGURE}")


if __name__ == "__main__":
    main()
