"""Tensile instability: does tension pair up particles, and does artificial stress help?

* Spall: the symmetric elastic plate impact at 300 m/s (in.plate_impact) puts
  the middle of the plates under several GPa of tension when the release
  waves from the free rear faces meet there.
* The cold-spray impact (in.impact, M2) at one level with and without the
  artificial stress (pair_style axisph artstress eps 4).

For each run: the fraction of particles with a neighbour of the same body
closer than 0.2 local spacings (python/axisph/pairing.py) at every dump, where
they are, the energy error and the key numbers of the impact.

Writes docs/data/tensile.json and docs/figures/tensile_pairing.png;
bench/stability_report.py puts them into docs/stability.md.

    python bench/tensile_study.py [--level 3] [--eps 0.3] [--np 2]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.dump import read_dump
from axisph.impact import HEADLINE, key_numbers
from axisph.pairing import pairing
from axisph.runner import run_lammps
from axisph.thermo import parse_log
from common import DATA, FIGURES, IMPACT, PLATE

RESULT = DATA / "tensile.json"
FIGURE = FIGURES / "tensile_pairing.png"
KEYS = (*HEADLINE, "epsp_layer_20ns", "energy_error_of_KE0", "viscous_heat_of_KE0")


def spall(work: Path):
    dx = 0.25e-6
    res = run_lammps(PLATE, {"dx": dx, "v": 300, "tout": 0.5e-9, "nout": 14,
                             "dump": "plate.dump"}, cwd=work)
    if not res.ok:
        return {"failed": res.error or "stopped"}
    frames = read_dump(work / "plate.dump")
    rows = pairing(frames, dx, None)
    tension = [float(np.max(f["f_sph[4]"])) for f in frames]
    return {"dx": dx, "v": 300.0, "rows": rows, "max_tension_GPa": max(tension) / 1e9,
            "time": res.loop_time}


def impact(work: Path, level: int, eps: float, nprocs: int):
    run_dir = work / f"impact-eps{eps:g}"
    run_dir.mkdir()
    res = run_lammps(IMPACT, {"level": level, "artstress": eps, "restart": 0,
                              "dump": "impact.dump"}, nprocs=nprocs, cwd=run_dir)
    if not res.ok:
        return {"eps": eps, "failed": res.error or "stopped"}
    log = parse_log(res.output)
    frames = read_dump(run_dir / "impact.dump")
    numbers = key_numbers(frames, log, axis=read_dump(run_dir / "impact.dump.axis"))
    rows = pairing(frames, log["dx"], 1, support=4.0 * log["dx"])
    return {"eps": eps, "level": level, "wall": res.wall, "rows": rows,
            "numbers": {k: float(numbers[k]) for k in KEYS}}


def plot(result) -> None:
    fig, ax = plt.subplots(figsize=(6, 4))
    for run in result["impact"]:
        if "rows" not in run:
            continue
        t = [r["time"] * 1e9 for r in run["rows"]]
        ax.plot(t, [100 * r["fraction"] for r in run["rows"]], "o-",
                label=f"impact level {run['level']}, artstress {run['eps']:g}")
    if "rows" in result["spall"]:
        t = [r["time"] * 1e9 for r in result["spall"]["rows"]]
        ax.plot(t, [100 * r["fraction"] for r in result["spall"]["rows"]], "s--",
                label="plate spall, 300 m/s")
    ax.set_xlabel("time (ns)")
    ax.set_ylabel("paired Al particles (%)")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--eps", type=float, default=0.3)
    parser.add_argument("--np", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        result = {"command": f"python bench/tensile_study.py --level {args.level} "
                  f"--eps {args.eps:g} --np {args.np}",
                  "spall": spall(work),
                  "impact": [impact(work, args.level, eps, args.np) for eps in (0.0, args.eps)]}
    RESULT.parent.mkdir(parents=True, exist_ok=True)
    RESULT.write_text(json.dumps(result, indent=1))
    plot(result)
    print(json.dumps({k: v for k, v in result.items() if k != "spall"}, indent=1)[:3000])
    print(f"wrote {RESULT} and {FIGURE}")


if __name__ == "__main__":
    main()
