"""The particle's axis column at the centre of the impact, at 550, 1000 and 1500 m/s.

    python bench/axis_stagnation.py [--speeds 550 1000 1500] [--tend 5e-9] [--level 2]
                                    [--variants]

Runs examples/stability-map/in.map (Al on Ti, the map's defaults) at each speed to --tend
after contact, or to its stop, with a dump every 0.5 ns, and follows the Al particles of
the axis column at the interface (r < 1 um, within 1 um of the lowest Al particle there):
their temperatures, the spread of their axial velocities, their fastest inward radial
velocity and the smallest radius any of them reaches. The runs that stop on the embed check
(docs/stability.md) show where the column goes before. --variants also runs 1000 and
1500 m/s to 40 ns with other settings of pair_style axisph (VARIANTS): whether each
stops, the largest share of an atom's kernel sum from the other body (the embed check
stops a run above 0.85) and the plate particles inside the particle on the axis at the
end. Writes docs/data/axis_stagnation.json for bench/stability_report.py.
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
from pathlib import Path

import numpy as np
from axisph.dump import read_dump
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, EXAMPLES
from stability_map import axis_mixing, spacing_of

DECK = EXAMPLES / "stability-map" / "in.map"
COLUMN = 1e-6
AL = 1
# the pair style of in.map and the variants run against it
PAIR_STYLE = "pair_style  axisph viscosity 1.0 2.0 0.01"
VARIANTS = {
    "default (Balsara switch, h = 2 dx)": PAIR_STYLE,
    "no switch (viscosity monaghan)": "pair_style  axisph viscosity monaghan 1.0 2.0 0.01",
    "Cullen-Dehnen switch": "pair_style  axisph viscosity cullen 1.0 2.0 0.01",
    "viscosity alpha 2, beta 4": "pair_style  axisph viscosity 2.0 4.0 0.01",
    "momentum shepard": PAIR_STYLE + " momentum shepard",
    "h = 1.6 dx": PAIR_STYLE + " hfac 1.6",
    "h = 2.5 dx": PAIR_STYLE + " hfac 2.5",
}


def column_rows(dump: Path) -> list[dict]:
    rows = []
    for frame in read_dump(dump)[1:]:
        x, y = frame["x"], frame["y"]
        near = (frame["type"] == AL) & (x < COLUMN)
        sel = near & (y < y[near].min() + COLUMN)
        temp = frame["d_temp"][sel]
        rows.append({
            "t_ns": 1e9 * frame.time,
            "particles": int(sel.sum()),
            "T_max_K": float(temp.max()),
            "T_median_K": float(np.median(temp)),
            "vz_spread_m_s": float(frame["vy"][sel].std()),
            "vr_min_m_s": float(frame["vx"][sel].min()),
            "r_min_um": float(1e6 * x[sel].min()),
        })
    return rows


def stop_of(output: str) -> tuple[str, float | None]:
    """The error line of a run and the time (ns) it names, if it stopped."""
    error = next((ln for ln in output.splitlines() if ln.startswith("ERROR")), "")
    stop = re.search(r"\(t = (\S+?)\)", error)
    return error, 1e9 * float(stop.group(1)) if stop else None


def run(speed: float, tend: float, level: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        result = run_lammps(DECK, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": tend, "tdump": 0.5e-9,
                                       "level": level})
        error, stopped = stop_of(result.output)
        return {"v": speed, "stopped_ns": stopped, "error": error,
                "rows": column_rows(Path(tmp) / "map.dump")}


def variant(name: str, speed: float, level: int) -> dict:
    """in.map at ``speed`` to 40 ns with the pair style of VARIANTS[name]."""
    text = DECK.read_text()
    assert PAIR_STYLE + "\n" in text, "in.map's pair style changed"
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.map"
        deck.write_text(text.replace(PAIR_STYLE + "\n", VARIANTS[name] + "\n"))
        result = run_lammps(deck, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": 40e-9, "level": level})
        _, stopped = stop_of(result.output)
        tables = [t for t in thermo_tables(result.output) if "f_sph[12]" in t]
        embedded = max(float(np.max(t["f_sph[12]"])) for t in tables) if tables else None
        drift = re.findall(r"drift \S+ \((\S+) % of the reference", result.output)
        mixed = (axis_mixing(Path(tmp) / "map.dump", spacing_of(result.output))
                 if stopped is None else None)
        return {"variant": name, "v": speed, "stopped_ns": stopped, "embedded_max": embedded,
                "energy_drift_percent": float(drift[-1]) if drift else None,
                "axis_mixed": mixed}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+", default=[550.0, 1000.0, 1500.0])
    parser.add_argument("--tend", type=float, default=5e-9)
    parser.add_argument("--level", type=int, default=2)
    parser.add_argument("--variants", action="store_true")
    args = parser.parse_args()
    runs = [run(v, args.tend, args.level) for v in args.speeds]
    variants = [variant(name, v, args.level) for v in (1000.0, 1500.0) for name in VARIANTS
                ] if args.variants else []
    command = ("python bench/axis_stagnation.py --speeds "
               + " ".join(f"{v:g}" for v in args.speeds) + f" --tend {args.tend:g} "
               f"--level {args.level}" + (" --variants" if args.variants else ""))
    out = DATA / "axis_stagnation.json"
    out.write_text(json.dumps({"command": command, "level": args.level, "runs": runs,
                               "variants": variants}, indent=1))
    for r in variants:
        print(f"{r['v']:6g} m/s {r['variant']:36s} stopped {r['stopped_ns']} embedded "
              f"{r['embedded_max']} mixed {r['axis_mixed']} drift {r['energy_drift_percent']}")
    for r in runs:
        for row in r["rows"]:
            print(f"{r['v']:6g} m/s {row['t_ns']:5.2f} ns  T max {row['T_max_K']:6.0f} K  "
                  f"median {row['T_median_K']:6.0f} K  vz spread {row['vz_spread_m_s']:5.0f}  "
                  f"vr min {row['vr_min_m_s']:6.0f}  r min {row['r_min_um']:.3f} um")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
