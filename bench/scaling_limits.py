"""What keeps 2 ranks of the cold-spray impact below full parallel efficiency.

    python bench/scaling_limits.py [--level 5] [--repeat 3] [--no-perf] [--weight]

Runs the impact (in.impact, 2 ns after contact, as bench/performance.py does) at one level,
the three kinds of run alternating, --repeat times:

* one run on 1 rank, alone on the machine;
* two independent 1-rank runs at the same time: each core busy, no communication and no
  sharing of work, so that their slowdown against the lone run is the machine's own
  (shared memory bandwidth, caches, clock);
* one run on 2 ranks;
* with --weight, one more run on 2 ranks with the deck's time-weighted balance (-var weight
  time: each rank's atoms weighted by its measured pair and neighbour time).

The parallel efficiency t1 / (2 t2) is then the product of the machine factor t1 / t1'
(t1' the time of a run beside another) and the rest, t1' / (2 t2): the unequal work of the
ranks, communication and waiting. With perf on the machine (and not --no-perf) one more
2-rank run is sampled rank by rank, and the samples in the plugin, LAMMPS and libm (the
work, not the waiting in MPI) give the share of the work each rank does.

Loop times are the sums of the deck's two runs (approach and impact); the best of the
repeats is kept. Writes docs/data/scaling-limits.json (level 5) or
docs/data/scaling-limits-level<L>.json (other levels), which bench/performance.py puts on
docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from axisph.runner import lmp_executable

ROOT = Path(__file__).resolve().parents[1]
IMPACT = ROOT / "examples" / "cold-spray-al-ti" / "in.impact"


def output(level: int) -> Path:
    name = "scaling-limits.json" if level == 5 else f"scaling-limits-level{level}.json"
    return ROOT / "docs" / "data" / name


LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
WORK_DSOS = ("axisphplugin", "liblammps", "libm.so")


def command(level: int, nprocs: int, wrap: list | None = None, weight: str = "none") -> list:
    cmd = [shutil.which("mpirun") or "mpirun", "-np", str(nprocs)] if nprocs > 1 else []
    cmd += (wrap or []) + [lmp_executable(), "-nocite", "-log", "none", "-in", str(IMPACT)]
    for name, value in dict(level=level, tend=2e-9, tdump=2e-9, restart=0,
                            dump="impact.dump", weight=weight).items():
        cmd += ["-var", name, str(value)]
    return cmd


def start(cmd: list, cwd: Path) -> subprocess.Popen:
    cwd.mkdir(parents=True, exist_ok=True)
    return subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=dict(os.environ, OMP_NUM_THREADS="1"),
                            stdin=subprocess.DEVNULL)


def loop_time(proc: subprocess.Popen) -> tuple[float, int]:
    out, _ = proc.communicate(timeout=3600)
    loops = LOOP.findall(out)
    if proc.returncode != 0 or not loops:
        raise SystemExit(out[-2000:])
    return sum(float(x[0]) for x in loops), int(loops[-1][3])


def rank_work(level: int, work: Path) -> list:
    """perf samples in the plugin, LAMMPS and libm of each rank of a 2-rank run."""
    work.mkdir(parents=True, exist_ok=True)
    wrapper = work / "perf-rank.sh"
    wrapper.write_text('#!/bin/sh\nexec perf record -q -F 499 -o "perf.$PMI_RANK.data" "$@"\n')
    wrapper.chmod(0o755)
    loop_time(start(command(level, 2, [str(wrapper)]), work))
    shares = []
    for rank in (0, 1):
        report = subprocess.run(["perf", "report", "-i", str(work / f"perf.{rank}.data"),
                                 "--sort", "dso", "-F", "sample,dso", "--stdio"],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                check=True).stdout
        busy = total = 0
        for line in report.splitlines():
            words = line.split()
            if len(words) < 2 or not words[0].isdigit():
                continue
            total += int(words[0])
            if any(name in words[1] for name in WORK_DSOS):
                busy += int(words[0])
        symbols = {}
        report = subprocess.run(["perf", "report", "-i", str(work / f"perf.{rank}.data"),
                                 "--sort", "dso,symbol", "-F", "sample,dso,symbol", "--stdio"],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                check=True).stdout
        for line in report.splitlines():
            words = line.split()
            if len(words) >= 4 and words[0].isdigit() and any(n in words[1] for n in WORK_DSOS):
                name = " ".join(w for w in words[3:] if w != "-")
                symbols[name] = symbols.get(name, 0) + int(words[0])
        shares.append(dict(rank=rank, work_samples=busy, all_samples=total, symbols=symbols))
    return shares


def largest_differences(shares: list, count: int = 5) -> list:
    """The functions whose samples differ most between the two ranks."""
    a, b = shares[0]["symbols"], shares[1]["symbols"]
    names = sorted(set(a) | set(b), key=lambda n: -abs(a.get(n, 0) - b.get(n, 0)))
    return [dict(symbol=n, rank0=a.get(n, 0), rank1=b.get(n, 0)) for n in names[:count]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=5)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--no-perf", action="store_true")
    parser.add_argument("--weight", action="store_true",
                        help="also 2-rank runs with the time-weighted balance")
    args = parser.parse_args()

    runs = dict(alone=[], beside=[], ranks2=[])
    if args.weight:
        runs["ranks2_time"] = []
    atoms = 0
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for k in range(args.repeat):
            seconds, atoms = loop_time(start(command(args.level, 1), work / f"alone{k}"))
            runs["alone"].append(seconds)
            pair = [start(command(args.level, 1), work / f"beside{k}-{n}") for n in (0, 1)]
            runs["beside"].append([loop_time(p)[0] for p in pair])
            runs["ranks2"].append(loop_time(start(command(args.level, 2), work / f"two{k}"))[0])
            if args.weight:
                weighted = start(command(args.level, 2, weight="time"), work / f"time{k}")
                runs["ranks2_time"].append(loop_time(weighted)[0])
            print(f"repeat {k + 1}: alone {runs['alone'][-1]:.2f} s, two at once "
                  f"{runs['beside'][-1][0]:.2f} / {runs['beside'][-1][1]:.2f} s, 2 ranks "
                  f"{runs['ranks2'][-1]:.2f} s"
                  + (f", 2 ranks weighted by time {runs['ranks2_time'][-1]:.2f} s"
                     if args.weight else ""), flush=True)
        shares = None
        if not args.no_perf and shutil.which("perf"):
            shares = rank_work(args.level, work / "perf")

    t1 = min(runs["alone"])
    t1b = min(sum(pair) / 2.0 for pair in runs["beside"])
    t2 = min(runs["ranks2"])
    result = dict(
        command=f"python bench/scaling_limits.py --level {args.level} --repeat {args.repeat}"
                + (" --no-perf" if args.no_perf else "") + (" --weight" if args.weight else ""),
        level=args.level, atoms=atoms, runs=runs, alone=t1, beside=t1b, ranks2=t2,
        efficiency=t1 / (2.0 * t2), machine=t1 / t1b, rest=t1b / (2.0 * t2), rank_work=shares)
    if args.weight:
        result["ranks2_time"] = min(runs["ranks2_time"])
        result["efficiency_time"] = t1 / (2.0 * result["ranks2_time"])
    if shares:
        busy = [s["work_samples"] for s in shares]
        result["work_balance"] = (sum(busy) / len(busy)) / max(busy)
        result["differences"] = largest_differences(shares)
        for rank in shares:
            del rank["symbols"]
    if args.weight:
        print(f"efficiency with the time-weighted balance {result['efficiency_time']:.3f}")
    print(f"efficiency {result['efficiency']:.3f} = machine {result['machine']:.3f} x rest "
          f"{result['rest']:.3f}" + (f"; work balance of the ranks {result['work_balance']:.3f}"
                                     if shares else ""))
    out = output(args.level)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
