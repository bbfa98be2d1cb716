"""Half against full neighbour list for the kernel-sum and momentum passes, on one core.

    python bench/loop_layouts.py [--n 200] [--repeat 50]

Compiles bench/loop_layouts.cpp with the plugin's flags (-O3 -march=native -fopenmp-simd
-fno-math-errno; the compiler of $CXX, else c++) and runs it: the passes of
PairAxisph::weight_pairs (nine sums per atom) and PairAxisph::own_body_forces (three sums,
more arithmetic) on an n x n lattice (support 4 spacings, skin 0.2), each with the half list
and scattered partner sums (the plugin's layout), with a full list (no scatters, twice the
pairs) and with the half list without the partner's sums (the bound were the scatters
free). Checks that the half and full lists give the same sums. Writes
docs/data/loop-layouts.json, which bench/performance.py puts on docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "bench" / "loop_layouts.cpp"
OUT = ROOT / "docs" / "data" / "loop-layouts.json"
PASSES = ("kernel_sums", "momentum")
FLAGS = ["-std=c++17", "-O3", "-march=native", "-fopenmp-simd", "-fno-math-errno"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=50)
    args = parser.parse_args()

    compiler = os.environ.get("CXX") or shutil.which("c++") or "g++"
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "loop_layouts"
        subprocess.run([compiler, *FLAGS, str(SOURCE), "-o", str(exe)], check=True)
        run = subprocess.run([str(exe), str(args.n), str(args.repeat)], check=True,
                             capture_output=True, text=True)
    result = json.loads(run.stdout)
    for name in PASSES:
        if result[name]["max_deviation"] > 1e-12:
            raise SystemExit(f"{name}: half and full lists disagree, relative deviation "
                             f"{result[name]['max_deviation']:.3e}")
    version = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout
    result.update(
        command=f"python bench/loop_layouts.py --n {args.n} --repeat {args.repeat}",
        compiler=version.splitlines()[0], flags=" ".join(FLAGS))
    natoms = result["atoms"]
    for name in PASSES:
        times = result[name]
        times["full_vs_half"] = times["half_s"] / times["full_s"]
        times["nostore_vs_half"] = times["half_s"] / times["nostore_s"]
        for layout in ("half", "full", "nostore"):
            seconds = times[f"{layout}_s"]
            print(f"{name:12s} {layout:8s} {seconds * 1e3:8.3f} ms per pass, "
                  f"{natoms / seconds / 1e6:6.2f} M atoms/s")
        print(f"{name}: full list {times['full_vs_half']:.2f} x the half list's speed; half "
              f"list without scatters {times['nostore_vs_half']:.2f} x")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
