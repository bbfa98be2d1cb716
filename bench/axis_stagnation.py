"""The particle's axis column at the centre of the impact, at 550, 1000 and 1500 m/s.

    python bench/axis_stagnation.py [--speeds 550 1000 1500] [--tend 5e-9] [--level 2]

Runs examples/stability-map/in.map (Al on Ti, the map's defaults) at each speed to --tend
after contact, or to its stop, with a dump every 0.5 ns, and follows the Al particles of
the axis column at the interface (r < 1 um, within 1 um of the lowest Al particle there):
their temperatures, the spread of their axial velocities, their fastest inward radial
velocity and the smallest radius any of them reaches. The runs that stop on the embed check
(docs/stability.md) show where the column goes before. Writes
docs/data/axis_stagnation.json for bench/stability_report.py.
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
from common import DATA, EXAMPLES

DECK = EXAMPLES / "stability-map" / "in.map"
COLUMN = 1e-6
AL = 1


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


def run(speed: float, tend: float, level: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        result = run_lammps(DECK, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": tend, "tdump": 0.5e-9,
                                       "level": level})
        error = next((ln for ln in result.output.splitlines() if ln.startswith("ERROR")), "")
        stop = re.search(r"\(t = (\S+?)\)", error)
        return {"v": speed, "stopped_ns": 1e9 * float(stop.group(1)) if stop else None,
                "error": error, "rows": column_rows(Path(tmp) / "map.dump")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+", default=[550.0, 1000.0, 1500.0])
    parser.add_argument("--tend", type=float, default=5e-9)
    parser.add_argument("--level", type=int, default=2)
    args = parser.parse_args()
    runs = [run(v, args.tend, args.level) for v in args.speeds]
    command = ("python bench/axis_stagnation.py --speeds "
               + " ".join(f"{v:g}" for v in args.speeds) + f" --tend {args.tend:g} "
               f"--level {args.level}")
    out = DATA / "axis_stagnation.json"
    out.write_text(json.dumps({"command": command, "level": args.level, "runs": runs},
                              indent=1))
    for r in runs:
        for row in r["rows"]:
            print(f"{r['v']:6g} m/s {row['t_ns']:5.2f} ns  T max {row['T_max_K']:6.0f} K  "
                  f"median {row['T_median_K']:6.0f} K  vz spread {row['vz_spread_m_s']:5.0f}  "
                  f"vr min {row['vr_min_m_s']:6.0f}  r min {row['r_min_um']:.3f} um")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
