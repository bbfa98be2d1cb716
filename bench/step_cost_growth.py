"""What makes a step of the impact cost more late in the run than just after contact.

    python bench/step_cost_growth.py --restart DIR/impact.restart.a --late-tend 31.66e-9
        [--level 8] [--early-tend 0.05e-9]

Two 2-rank runs of in.impact at one level, each sampled rank by rank with perf:

* early: from the start to --early-tend after contact (the approach and the first steps
  of the impact);
* late: resumed from a restart file of a run of the same level (copied into a folder of
  its own) to --late-tend after contact.

For each: LAMMPS's loop time and timer breakdown, the neighbour count per atom and the
neighbour-list builds per step of its last run, the atoms, ghosts and neighbours per rank, and the perf
samples per step of each function in the plugin, LAMMPS and libm on each rank. Prints the
functions whose samples per step grew most and writes
docs/data/step-cost-growth-level<L>.json, which bench/performance.py puts on
docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np
from axisph.dump import read_dump
from axisph.runner import run_lammps
from axisph.thermo import thermo
from common import DATA, IMPACT, checked, head_commit
from scaling_limits import WORK_DSOS, dso_samples

RATE = 499    # perf samples per second of a busy process
NEIGHS = re.compile(r"Ave neighs/atom = (\S+)")
BUILDS = re.compile(r"Neighbor list builds = (\d+)")
COUNTS = re.compile(r"^(Nlocal|Nghost|Neighs):\s+(\S+) ave\s+(\S+) max\s+(\S+) min", re.MULTILINE)
TIMER = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|\s*([0-9.]+)\s*\|\s*([0-9.]+)"
                   r"\s*\|\s*([0-9.]+)", re.MULTILINE)


def sampled_run(variables: dict, cwd: Path) -> dict:
    """One 2-rank run of the deck under perf: timers of its last run, samples per symbol."""
    cwd.mkdir(parents=True, exist_ok=True)
    wrapper = cwd / "perf-rank.sh"
    wrapper.write_text(f'#!/bin/sh\nexec perf record -q -F {RATE} -o "perf.$PMI_RANK.data" '
                       '"$@"\n')
    wrapper.chmod(0o755)
    result = checked(run_lammps(IMPACT, variables, nprocs=2, cwd=cwd, wrapper=(str(wrapper),),
                                timeout=None), f"the {cwd.name} run")
    steps = sum(loop.steps for loop in result.loops)
    last = result.loops[-1]
    timers = {name: float(avg) for name, _, avg, _ in TIMER.findall(result.output)}  # last run
    ranks = []
    for rank in (0, 1):
        symbols = {}
        for words in dso_samples(cwd / f"perf.{rank}.data", "dso,symbol"):
            if len(words) >= 4 and any(n in words[1] for n in WORK_DSOS):
                name = " ".join(w for w in words[3:] if w != "-")
                symbols[name] = symbols.get(name, 0) + int(words[0]) / steps
        ranks.append(symbols)
    dts = thermo(result.output, ["f_sph[1]"])["f_sph[1]"]
    spacing = float(re.search(r"axisph impact: .* dx (\S+) t0", result.output).group(1))
    return {"steps": steps, "time_step_s": float(dts[-1]), "spacing_m": spacing, "loop_s": result.loop_time, "last_steps": last.steps,
            "last_s": last.seconds, "per_step_last_s": last.seconds / last.steps,
            "atoms": last.atoms, "timers_last_s": timers,
            "neighbours_per_atom": float(NEIGHS.findall(result.output)[-1]),
            "builds_per_step": int(BUILDS.findall(result.output)[-1]) / last.steps,
            "per_rank_ave_max_min": {name: [float(v) for v in values] for name, *values in
                                     COUNTS.findall(result.output)[-3:]},
            "samples_per_step": ranks}


def fast_particles(dump: Path, speed: float) -> list:
    """Per frame of a dump of the run: its time, the largest speed and the particles faster
    than ``speed`` and than 2000 m/s."""
    rows = []
    for frame in read_dump(dump):
        v = np.hypot(frame["vx"], frame["vy"])
        rows.append({"time_ns": 1e9 * float(frame.time), "largest_m_s": float(v.max()),
                     "above_half_skin": int((v > speed).sum()), "above_2000": int((v > 2000).sum())})
    return rows


def growth_rows(early: dict, late: dict, count: int = 12) -> list:
    """The functions whose samples per step (both ranks) grew most from early to late."""
    def total(run, name):
        return sum(r.get(name, 0.0) for r in run["samples_per_step"])
    names = set().union(*early["samples_per_step"], *late["samples_per_step"])
    rows = [{"symbol": n, "early": total(early, n), "late": total(late, n)} for n in names]
    rows.sort(key=lambda r: -(r["late"] - r["early"]))
    return rows[:count]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=8)
    parser.add_argument("--restart", type=Path, required=True,
                        help="a restart file of in.impact at this level (impact.restart.a/b)")
    parser.add_argument("--late-tend", type=float, required=True,
                        help="time after contact (s) to which the late run goes")
    parser.add_argument("--early-tend", type=float, default=0.05e-9)
    parser.add_argument("--skin", type=float, default=0.4, help="the deck's skin (spacings)")
    parser.add_argument("--dump", type=Path,
                        help="the dump of the run the restart file is from: its fast particles")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        early = sampled_run({"level": args.level, "tend": args.early_tend, "tdump": 1e-9,
                             "restart": 0, "dump": "impact.dump"}, work / "early")
        print(f"early: {early['per_step_last_s']:.3f} s per step", flush=True)
        (work / "late").mkdir()
        shutil.copy(args.restart, work / "late" / "impact.restart.a")
        late = sampled_run({"level": args.level, "resume": "a", "tend": args.late_tend,
                            "tdump": 1e-9, "restart": 0, "dump": "impact.dump"}, work / "late")
        print(f"late: {late['per_step_last_s']:.3f} s per step", flush=True)
    commit = head_commit()
    out = {"command": (f"python bench/step_cost_growth.py --level {args.level} --restart "
                       f"DIR/{args.restart.name} --late-tend {args.late_tend:g} --early-tend "
                       f"{args.early_tend:g}"),
           "commit": commit, "level": args.level, "rate_hz": RATE, "early": early, "late": late,
           "growth": growth_rows(early, late)}
    # a particle faster than this moves more than half the skin in one late step: the
    # neighbour lists are rebuilt every step
    out["half_skin_speed_m_s"] = 0.5 * args.skin * late["spacing_m"] / late["time_step_s"]
    if args.dump:
        out["command"] += f" --dump DIR/{args.dump.name}"
        out["fast_particles"] = fast_particles(args.dump, out["half_skin_speed_m_s"])
    path = DATA / f"step-cost-growth-level{args.level}.json"
    path.write_text(json.dumps(out, indent=1))
    for row in out["growth"]:
        print(f"{row['early']:8.1f} {row['late']:8.1f}  {row['symbol']}")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
