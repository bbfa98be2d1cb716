"""Which particles set the time step of the M2 impact, and what local steps would save.

Runs examples/cold-spray-al-ti/in.impact at the given levels (1 rank) with an extra dump
of each atom's own step limit and its kind (columns 11 and 12 of fix axisph's per-atom
array) every 2 ns after contact, and writes docs/timestep.md with docs/data/timestep.json
and docs/figures/timestep_limits.png:

* the global step and the kind of limit that sets it;
* how many atoms are within a factor 1.1 and 2 of it, where they are and what they are
  (body, radius, speed, temperature);
* the share of the atoms in each power-of-two band of their limit, and the speed-up that
  individual power-of-two steps could reach at most: N / sum_i 2^-k_i with
  k_i = floor(log2(dt_i / dt_min)) (capped at 6), which ignores the bound on the step ratio
  of neighbours that such schemes need and the cost of their synchronisation.

    python bench/timestep_limits.py [--levels 3] [--from-json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.dump import read_dump
from axisph.materials import load
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, DOCS, FIGURES, IMPACT, checked

KINDS = {0: "none", 1: "signal speed", 2: "acceleration", 3: "contact springs",
         4: "conduction"}
BANDS = 6    # power-of-two bands of the step limit above the smallest
EDGES = np.linspace(1.0, 2.0, 51)    # histogram of own limit / step (the last bin: above)
DUMP_EVERY = 2e-9
JSON = DATA / "timestep.json"


def dumped_deck(folder: Path) -> Path:
    """in.impact with a dump of the step limits every DUMP_EVERY after contact."""
    text = IMPACT.read_text()
    anchor = 'if "${restart} > 0"'
    if anchor not in text:
        raise SystemExit(f"{IMPACT} has no line starting with {anchor}: update this script")
    extra = ("dump lim all custom 1 limits.dump id type x y vx vy d_temp d_rho "
             "f_sph[11] f_sph[12]\n"
             f"dump_modify lim time yes every/time {DUMP_EVERY:g} first yes "
             "format float %.12g\n")
    deck = folder / "in.limits"
    deck.write_text(text.replace(anchor, extra + anchor, 1))
    return deck


def frame_row(frame, rho0: dict[int, float]) -> dict:
    """The statistics of one dump frame."""
    limit, kind, body = frame["f_sph[11]"], frame["f_sph[12]"].astype(int), frame["type"]
    dtmin = float(np.min(limit))
    ratio = limit / dtmin
    bands = np.minimum(np.floor(np.log2(ratio)).astype(int), BANDS)
    share = [float(np.mean(bands == k)) for k in range(BANDS + 1)]
    speedup = len(limit) / float(np.sum(2.0 ** -bands))
    # each atom at exactly its own limit: the work of a step of each, against N steps
    continuous = len(limit) / float(np.sum(1.0 / ratio))
    near = ratio < 1.1
    speed = np.hypot(frame["vx"], frame["vy"])
    setter = int(np.argmin(limit))
    density = frame["d_rho"] / np.array([rho0[int(t)] for t in body])
    return {
        "time_ns": 1e9 * frame.time, "dt": dtmin, "set_by": KINDS[int(kind[setter])],
        "setter": {"body": int(body[setter]), "r_um": 1e6 * float(frame["x"][setter]),
                   "z_um": 1e6 * float(frame["y"][setter]), "speed": float(speed[setter]),
                   "T": float(frame["d_temp"][setter]),
                   "rho_ratio": float(density[setter])},
        "within_1.1": int(np.sum(near)), "within_2": int(np.sum(ratio < 2.0)),
        "near_al": int(np.sum(near & (body == 1))),
        "near_r_um": [1e6 * float(np.min(frame["x"][near])),
                      1e6 * float(np.max(frame["x"][near]))],
        "kinds": {KINDS[k]: int(np.sum(kind == k)) for k in KINDS if np.any(kind == k)},
        "histogram": np.histogram(np.minimum(ratio, EDGES[-1]), EDGES)[0].tolist(),
        "bands": share, "speedup_bound": speedup, "continuous_bound": continuous,
        "atoms": len(limit),
    }


def measure(level: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        start = time.perf_counter()
        result = checked(run_lammps(dumped_deck(folder), {"level": level, "restart": 0},
                                    cwd=folder), f"level {level}")
        wall = time.perf_counter() - start
        frames = read_dump(folder / "limits.dump")
        # the deck's types: 1 the Al particle, 2 the Ti plate
        rho0 = {1: load("Al-paper").rho0, 2: load("Ti-paper").rho0}
        rows = [frame_row(f, rho0) for f in frames]
        steps = thermo_tables(result.output)[-1]["Step"]
    return {"level": level, "wall_s": wall, "steps": int(steps[-1]), "frames": rows}


def figure(runs: list[dict], path: Path) -> None:
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
    centres = 0.5 * (EDGES[1:] + EDGES[:-1])
    for run in runs:
        t = [r["time_ns"] for r in run["frames"]]
        line, = ax1.plot(t, [r["continuous_bound"] for r in run["frames"]], "o-",
                         label=f"level {run['level']}: own steps")
        ax1.plot(t, [r["speedup_bound"] for r in run["frames"]], "s--", color=line.get_color(),
                 label=f"level {run['level']}: power-of-two steps")
        for frame, style in ((run["frames"][len(run["frames"]) // 2], ":"),
                             (run["frames"][-1], "-")):
            counts = np.array(frame["histogram"], dtype=float)
            ax2.plot(centres, counts / counts.sum(), style, color=line.get_color(),
                     label=f"level {run['level']}, {frame['time_ns']:.0f} ns")
    ax1.set_xlabel("time after contact (ns)")
    ax1.set_ylabel("bound of the speed-up of local steps")
    ax1.set_ylim(bottom=1.0)
    ax1.legend(fontsize=8)
    ax2.set_xlabel("own step limit / global step (2: 2 or more)")
    ax2.set_ylabel("share of the atoms")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def page(runs: list[dict]) -> str:
    levels = " ".join(str(r["level"]) for r in runs)
    lines = ["# Which particles set the time step", "",
             (f"Produced by `python bench/timestep_limits.py --levels {levels}` (the M2 impact, "
             "in.impact at its defaults, 1 rank; columns 11 and 12 of fix axisph's per-atom "
             "array dumped every 2 ns after contact)."), "",
             "![time-step limits](figures/timestep_limits.png)", ""]
    for run in runs:
        frames = run["frames"]
        wide = max(1.0 - r["within_2"] / r["atoms"] for r in frames)
        kinds = sorted({r["set_by"] for r in frames})
        lines.append(
            f"- Level {run['level']}: the step is set by the {' and '.join(kinds)} limit at "
            f"every frame; at most {100 * wide:.1f} % of the atoms have a limit above twice "
            f"the step; individual power-of-two steps could save at most a factor "
            f"{max(r['speedup_bound'] for r in frames):.2f}, a step of each atom's own "
            f"{max(r['continuous_bound'] for r in frames):.2f}.")
    best = max(r["continuous_bound"] for run in runs for r in run["frames"])
    if best < 1.5:
        verdict = ("So a few particles do not set the step: the signal-speed limits of most "
                   "atoms lie within a factor 2 of it, and local time stepping could not save "
                   "more than the factor above. A longer step needs a longer limit everywhere "
                   "(kappa1; docs/stability.md), not a local remedy.")
    else:
        verdict = (f"Atoms with limits far above the step hold a share of the work: local "
                   f"time stepping could save up to a factor {best:.2f} (before its costs).")
    lines += ["", verdict, ""]
    for run in runs:
        lines += [(f"## Level {run['level']} ({run['frames'][0]['atoms']} atoms, "
                  f"{run['steps']} steps after contact, {run['wall_s'] / 60:.1f} min)"), "",
                  ("| t (ns) | step (ps) | set by | setter: body, r, z (um), speed (m/s), T (K), "
                  "rho/rho0 | atoms within 1.1 / 2 of the step | of them Al (1.1) | their r "
                  "(um) | bound of the speed-up: power-of-two steps / own steps |"),
                  "|---|---|---|---|---|---|---|---|"]
        for r in run["frames"]:
            s = r["setter"]
            lines.append(
                f"| {r['time_ns']:.0f} | {1e12 * r['dt']:.3f} | {r['set_by']} | "
                f"{'Al' if s['body'] == 1 else 'Ti'}, {s['r_um']:.2f}, {s['z_um']:.2f}, "
                f"{s['speed']:.0f}, {s['T']:.0f}, {s['rho_ratio']:.3f} | "
                f"{r['within_1.1']} / {r['within_2']} | {r['near_al']} | "
                f"{r['near_r_um'][0]:.1f}-{r['near_r_um'][1]:.1f} | "
                f"{r['speedup_bound']:.2f} / {r['continuous_bound']:.2f} |")
        kinds = run["frames"][-1]["kinds"]
        lines += ["", "Kinds of the atoms' own limits at the last frame: "
                  + ", ".join(f"{k} {n}" for k, n in kinds.items()) + ".", ""]
    lines += ["## Method", "",
              ("Each atom's own limit is the smallest of its signal-speed limit "
              "kappa1 h / (|v| + c + c_Pi), its acceleration limit 0.25 sqrt(h / |a|), the "
              "limit of its contact springs and (with explicit conduction) kappa2 h^2 rho c_v "
              "/ lambda; the global step is the smallest over all atoms "
              "(docs/fix_axisph.rst). The bound of the speed-up counts the work of a scheme "
              "in which every atom takes the largest power-of-two multiple of the global "
              "step within its own limit (at most 2^6): N / sum_i 2^-k_i. Real schemes of "
              "individual steps also keep the steps of neighbours within a small ratio "
              "(Saitoh and Makino 2009, ApJ 697 L99) and synchronise the forces at each "
              "level, so they reach less."), ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[3])
    parser.add_argument("--from-json", action="store_true",
                        help=f"write the page from {JSON.relative_to(DOCS.parent)}")
    args = parser.parse_args()
    if args.from_json:
        runs = json.loads(JSON.read_text())
    else:
        runs = [measure(level) for level in args.levels]
        JSON.write_text(json.dumps(runs, indent=1))
    figure(runs, FIGURES / "timestep_limits.png")
    (DOCS / "timestep.md").write_text(page(runs))
    print(f"wrote {DOCS / 'timestep.md'}")


if __name__ == "__main__":
    main()
