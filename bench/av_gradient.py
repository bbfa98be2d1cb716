"""The artificial viscosity along the corrected or the raw kernel gradient.

With the corrected gradient L g (the default), a pair's viscous heat
0.5 Pi (dv . L g) can be negative where L is far from isotropic (few or
one-sided neighbours), i.e. the viscosity can feed kinetic energy; along the
raw gradient every pair's heat is >= 0. Runs the Al sphere on a rigid wall at
550 m/s (in.sphere_wall, 40 ns, 2 ranks) at several spacings and the
cold-spray impact at one level with both, and writes docs/av-gradient.md.

    python bench/av_gradient.py [--spacings 1 0.5 0.25 0.1] [--level 3] [--np 2]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from axisph.dump import read_dump
from axisph.impact import key_numbers, parse_log
from axisph.runner import run_lammps

ROOT = Path(__file__).resolve().parents[1]
SPHERE = ROOT / "examples" / "elastic-impact" / "in.sphere_wall"
IMPACT = ROOT / "examples" / "cold-spray-al-ti" / "in.impact"
DOC = ROOT / "docs" / "av-gradient.md"
KEYS = ("T_max_rstar_20ns_C", "sig_zz_axis_interface_10ns_GPa", "height_40ns_um",
        "splat_radius_p99_40ns_um", "energy_error_of_KE0", "viscous_heat_of_KE0")


def sphere(work: Path, dx: float, gradient: str, nprocs: int):
    res = run_lammps(SPHERE, dict(dx=dx, avgradient=gradient, dump="sphere.dump"),
                     nprocs=nprocs, cwd=work)
    if res.returncode != 0 or res.error:
        msg = (res.error or "stopped").split("Fix axisph:")[-1].split("(src/")[0].strip()
        return dict(error=msg, time=res.loop_time)
    rows = [line.split() for line in res.output.splitlines()
            if line.strip() and line.split()[0].isdigit() and len(line.split()) == 9]
    ke0, e0 = float(rows[0][3]), float(rows[0][5])
    final = [x for x in res.output.splitlines() if x.startswith("final:")][-1].split()
    return dict(energy_error=(float(final[6]) - e0) / ke0, viscous=float(final[8]) / ke0,
                height=float(final[2]), time=res.loop_time)


def impact(work: Path, level: int, gradient: str, nprocs: int):
    run_dir = work / f"impact-{gradient}"
    run_dir.mkdir()
    res = run_lammps(IMPACT, dict(level=level, avgradient=gradient, restart=0,
                                  dump="impact.dump"), nprocs=nprocs, cwd=run_dir)
    if res.returncode != 0 or res.error:
        return dict(error=res.error or "stopped")
    numbers = key_numbers(read_dump(run_dir / "impact.dump"), parse_log(res.output))
    return {k: float(numbers[k]) for k in KEYS}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spacings", type=float, nargs="+", default=[1.0, 0.5, 0.25, 0.1])
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--np", type=int, default=2)
    args = parser.parse_args()
    lines = [
        "# Artificial viscosity: corrected or raw gradient",
        "",
        f"Produced by `python bench/av_gradient.py --spacings "
        f"{' '.join(f'{s:g}' for s in args.spacings)} --level {args.level} --np {args.np}`.",
        "With `pair_style axisph avgradient corrected` (default) the viscosity acts along the "
        "mean corrected kernel gradient; where the correction matrix is far from isotropic a "
        "pair's viscous heat can be negative, so the viscosity can feed kinetic energy. With "
        "`avgradient raw` it acts along the raw kernel gradient and every pair's heat is "
        ">= 0. Both conserve kinetic plus internal energy by construction.",
        "",
        "## Al sphere on a rigid wall at 550 m/s (40 ns)",
        "",
        "| spacing (um) | gradient | energy error | viscous heat / KE0 | final height (um) | "
        "loop (s) |",
        "|---|---|---|---|---|---|",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for dx in args.spacings:
            for gradient in ("corrected", "raw"):
                r = sphere(work, dx * 1e-6, gradient, args.np)
                if "error" in r:
                    lines.append(f"| {dx:g} | {gradient} | stopped: {r['error']} | | | "
                                 f"{r['time']:.1f} |")
                else:
                    lines.append(f"| {dx:g} | {gradient} | {r['energy_error']:+.4f} | "
                                 f"{r['viscous']:.4f} | {r['height'] * 1e6:.3f} | "
                                 f"{r['time']:.1f} |")
                print(lines[-1], flush=True)
        lines += ["", f"## Cold-spray impact, level {args.level}", "",
                  "| gradient | " + " | ".join(KEYS) + " |", "|---|" + "---|" * len(KEYS)]
        for gradient in ("corrected", "raw"):
            r = impact(work, args.level, gradient, args.np)
            if "error" in r:
                lines.append(f"| {gradient} | stopped: {r['error']} |")
            else:
                lines.append(f"| {gradient} | " + " | ".join(f"{r[k]:.4g}" for k in KEYS) + " |")
            print(lines[-1], flush=True)
    lines.append("")
    DOC.write_text("\n".join(lines))
    print(f"wrote {DOC}")


if __name__ == "__main__":
    main()
