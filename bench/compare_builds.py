"""Time two builds of the plugin against each other, alternating runs in one session.

    python bench/compare_builds.py --base COMMIT [--level 4] [--repeat 3] [--n 200] [--np 1]
                                   [--json FILE]

Builds COMMIT (a git worktree in a temporary folder) and the working tree with CMake
(Release, the same options as pip install), then runs, alternating between the two
builds, the cold-spray impact (in.impact at the level given, 2 ns after contact, with
and without the artificial stress) and the lattice scenes of bench/performance.py (full physics
and heat only), all on --np ranks.
Prints the best loop time of each scene and build and their ratio (and writes them to
FILE; docs/data/compare-builds*.json are shown on docs/performance.md); the machine's noise
(up to 30 % for single runs here) is why the runs alternate and the best is kept.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from axisph.runner import run_lammps
from common import IMPACT, ROOT, SHORT_IMPACT, build, build_commit, checked, head_commit
from performance import axisph_heat, axisph_mech


def loop_time(deck: Path, variables: dict, build_dir: Path, nprocs: int, cwd: Path) -> float:
    """The loop time of the last run of a deck with the plugin of ``build_dir``."""
    result = checked(run_lammps(deck, variables, nprocs=nprocs, cwd=cwd, plugin=build_dir),
                     deck.name)
    return result.loops[-1].seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", required=True, help="commit to compare the working tree with")
    parser.add_argument("--level", type=int, default=4)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--n", type=int, default=200)
    parser.add_argument("--np", type=int, default=1, help="MPI ranks of every run")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        builds = {args.base: build_commit(args.base, work / "build-base"),
                  "working tree": build(ROOT, work / "build-head")}
        impact = dict(SHORT_IMPACT, level=args.level)
        scenes = {
            f"impact level {args.level}, 2 ns": (IMPACT, impact),
            f"impact level {args.level}, 2 ns, artstress 0": (
                IMPACT, dict(impact, artstress=0)),
            f"lattice {args.n}^2, full physics": (axisph_mech(args.n, 100, True), {}),
            f"lattice {args.n}^2, heat only": (axisph_heat(args.n, 100), {}),
        }
        # each scene in a folder of its own per build, runs alternating between the builds
        runs = {}
        for scene, (deck, variables) in scenes.items():
            for name, where in builds.items():
                run = work / f"run-{len(runs)}"
                run.mkdir()
                if isinstance(deck, Path):
                    path = deck
                else:
                    path = run / "in.scene"
                    path.write_text(deck)
                runs[(scene, name)] = (path, variables, where, run)
        times = {key: [] for key in runs}
        for _ in range(args.repeat):
            for key, (path, variables, where, run) in runs.items():
                times[key].append(loop_time(path, variables, where, args.np, run))
                print(f"{key[0]:34s} {key[1]:14s} {times[key][-1]:8.3f} s", flush=True)

    print()
    print(f"{'scene':34s} {'base ' + args.base:>16s} {'working tree':>14s} {'ratio':>7s}")
    rows = []
    for scene in scenes:
        a, b = min(times[(scene, args.base)]), min(times[(scene, "working tree")])
        print(f"{scene:34s} {a:14.3f} s {b:12.3f} s {a / b:7.2f}")
        rows.append({"scene": scene, "base": a, "head": b})
    if args.json:
        head = head_commit()
        command = (f"python bench/compare_builds.py --base {args.base} --level {args.level} "
                   f"--repeat {args.repeat} --n {args.n} --np {args.np}")
        args.json.write_text(json.dumps({"command": command, "base": args.base, "ranks": args.np,
                                         "head": head, "repeat": args.repeat, "rows": rows},
                                        indent=1))


if __name__ == "__main__":
    main()
