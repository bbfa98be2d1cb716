"""The viscosity switch: Balsara's (the default) against Cullen and Dehnen's.

Runs the M2 impact (examples/cold-spray-al-ti/in.impact) at the given levels with each
switch, and the elastic plate impact at 10 m/s (examples/elastic-impact/in.plate_impact,
axisymmetric, 0.25 um), and writes docs/viscosity-switch.md: the viscous heat (its total,
its share in the 1 % of the Al particles that hold most, the largest rise it gives one
particle), the energy change, how far each run got and why it stopped, the key numbers,
the plateau of the elastic wave against rho c_L v, and the wall time of each run.

    python bench/viscosity_switch.py [--levels 1 2 3] [--jobs 2] [--from-json]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from axisph.dump import read_dump
from axisph.impact import key_numbers
from axisph.materials import load
from axisph.runner import run_lammps
from axisph.thermo import parse_log, thermo
from common import DATA, DOCS, IMPACT, IMPACT_OUTPUT, PLATE, ROOT

sys.path.insert(0, str(ROOT / "tests"))
from test_mechanics import AL_RHO, C_L, wave_front

SWITCHES = ("balsara", "cullen")
SHOWN = ("T_max_rstar_20ns_C", "sig_zz_axis_interface_8_12ns_GPa", "epsp_layer_20ns",
         "height_40ns_um", "jet_particles_40ns")


def impact(level: int, switch: str) -> dict:
    """One impact run: the viscous heat and energy change over the kinetic energy at
    contact (at 40 ns, or where the run stopped), the time reached, the stop, key numbers."""
    out = IMPACT_OUTPUT / f"switch-{switch}-level{level}"
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    result = run_lammps(IMPACT, cwd=out, log=out / "log.txt",
                        variables={"level": level, "visc": switch, "restart": 0})
    wall = time.perf_counter() - start
    log = parse_log(result.output)
    ke0 = float(log["thermo"].kinetic[0])
    table = thermo(result.output, ("Time", "f_sph[6]", "f_sph[9]"))
    after = table["Time"] >= 0.0
    energy = table["f_sph[6]"][after]
    row = {"level": level, "switch": switch, "wall_s": wall,
           "reached_ns": 1e9 * float(table["Time"][-1]),
           "viscous_of_KE0": float(table["f_sph[9]"][-1]) / ke0,
           "energy_change_of_KE0": float(energy[-1] - energy[0]) / ke0,
           "stop": next((line.split("ERROR")[-1].strip(": ")[:160]
                         for line in result.output.splitlines() if "ERROR" in line), "")}
    frames = read_dump(out / "impact.dump")
    numbers = key_numbers(frames, log, axis=read_dump(out / "impact.dump.axis")).values
    # where the viscous heat is: the share of it in the 1 % of the Al particles that hold
    # most, and the largest temperature rise it gives one particle (q / C_V), last frame
    last = frames[-1]
    al = last["type"] == 1
    heat = (last["x"] * last["d_rho"] * last["d_qvisc"])[al]
    top = np.sort(heat)[::-1][:max(1, al.sum() // 100)]
    row["visc_top1pct_share"] = float(top.sum() / heat.sum())
    row["visc_dT_max_K"] = float(last["d_qvisc"][al].max() / load("Al-paper").cv)
    row.update({k: numbers[k] for k in SHOWN if k in numbers})
    return row


def plate(switch: str) -> dict:
    """The elastic plate impact at 10 m/s: the mean -sig_zz behind the front (the test's
    wave_front), 0.7-1.3 ns, over rho c_L v, and the largest deviation of a particle of
    that band of the column next to the axis."""
    dx, column = 0.25e-6, 0.125e-6
    plateau = AL_RHO * C_L * 10.0
    with tempfile.TemporaryDirectory() as tmp:
        result = run_lammps(PLATE, cwd=Path(tmp),
                            variables={"visc": switch, "v": 10.0, "dx": dx})
        if not result.ok:
            return {"switch": switch, "stop": result.output[-300:]}
        frames = read_dump(Path(tmp) / "plate.dump")
    means, worst = [], 0.0
    for f in frames:
        if not 0.7e-9 < f.time < 1.3e-9:
            continue
        front, level = wave_front(f, column, dx, plateau)
        means.append(level / plateau)
        z, s = f["y"], -f["f_sph[4]"] / plateau
        band = (np.abs(f["x"] - column) < 0.6 * dx) & (z > 1e-6) & (z < front - 1.5e-6)
        worst = max(worst, float(np.max(np.abs(s[band] - 1.0))))
    return {"switch": switch, "plateau_mean": float(np.mean(means)), "plateau_worst": worst}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--jobs", type=int, default=2, help="single-rank runs at a time")
    parser.add_argument("--json", type=Path, default=DATA / "viscosity-switch.json")
    parser.add_argument("--doc", type=Path, default=DOCS / "viscosity-switch.md")
    parser.add_argument("--from-json", action="store_true",
                        help="do not run: write the page from the data of --json")
    args = parser.parse_args()
    if args.from_json:
        data = json.loads(args.json.read_text())
        impacts, plates = data["impacts"], data["plates"]
        args.levels = sorted({r["level"] for r in impacts})
    else:
        with ThreadPoolExecutor(args.jobs) as pool:
            impacts = list(pool.map(lambda job: impact(*job),
                                    [(lv, sw) for lv in args.levels for sw in SWITCHES]))
            plates = list(pool.map(plate, SWITCHES))
        args.json.write_text(json.dumps({"impacts": impacts, "plates": plates}, indent=1))

    lines = ["# Viscosity switch: Balsara against Cullen and Dehnen", "",
             "| level | switch | viscous heat / KE0 | in 1 % of Al | largest dT (K) | "
             "energy change / KE0 | reached (ns) | "
             + " | ".join(SHOWN) + " | wall (s) | stop |",
             "|" + "---|" * (len(SHOWN) + 9)]
    for r in impacts:
        lines.append(f"| {r['level']} | {r['switch']} | {100 * r['viscous_of_KE0']:.1f} % | "
                     f"{100 * r['visc_top1pct_share']:.0f} % | {r['visc_dT_max_K']:.0f} | "
                     f"{100 * r['energy_change_of_KE0']:+.2f} % | {r['reached_ns']:.1f} | "
                     + " | ".join(f"{r[k]:.4g}" if k in r else "-" for k in SHOWN)
                     + f" | {r['wall_s']:.0f} | {r['stop'] or '-'} |")
    lines += ["", ("Elastic plate impact at 10 m/s (axisymmetric, 0.25 um): mean -sig_zz behind "
              "the front over rho c_L v, 0.7-1.3 ns, and the largest deviation of a particle "
              "of the column next to the axis."), "",
              "| switch | mean / rho c_L v | largest deviation |", "|---|---|---|"]
    for p in plates:
        if "plateau_mean" in p:
            lines.append(f"| {p['switch']} | {p['plateau_mean']:.4f} | "
                         f"{100 * p['plateau_worst']:.1f} % |")
        else:
            lines.append(f"| {p['switch']} | stopped | {p['stop']} |")
    notes = DOCS / "viscosity-switch-notes.md"
    if notes.is_file():
        lines += ["", notes.read_text().rstrip()]
    lines += ["", "## How these were made", "",
              (f"`python bench/viscosity_switch.py --levels {' '.join(map(str, args.levels))} "
              f"--jobs {args.jobs}` (one rank per run; data in "
              f"`{args.json.relative_to(DOCS.parent)}`). Case M2, defaults of the deck but "
              "the switch (`-var visc`), restart files off."), ""]
    args.doc.write_text("\n".join(lines))
    print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
