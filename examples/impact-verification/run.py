"""Case M1 (paper section 4.2): the Al-on-Ti impact at 0 C with constant yield
(Al 0.3 GPa, Ti 1 GPa) and no conduction, at level 1 by default.

    python examples/impact-verification/run.py [--level 1] [--np 1]

Runs ../cold-spray-al-ti/in.impact with case M1, writes u(z) and T(z) on the axis at
the paper's times (10, 20, 40 ns; T at 20 ns) and compares the peak axial stress on the
axis in the first nanoseconds with the 1d impedance match of an Al slab on Ti, and the
energy bookkeeping (kinetic + internal, viscous heat).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from axisph.dump import read_dump  # noqa: E402
from axisph.impact import frame_at, parse_log  # noqa: E402
from axisph.runner import run_lammps  # noqa: E402

HERE = Path(__file__).resolve().parent
DECK = HERE.parent / "cold-spray-al-ti" / "in.impact"


def impedance(rho: float, modulus: float) -> float:
    return rho * np.sqrt(modulus / rho)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=1)
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--out", type=Path, default=HERE / "output")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    res = run_lammps(DECK, dict(level=args.level, case="M1", conduction="no", tdump=1e-9,
                                dump="m1.dump"), nprocs=args.np, cwd=args.out)
    if res.returncode != 0 or res.error:
        raise SystemExit(res.output[-3000:])
    log = parse_log(res.output)
    frames = read_dump(args.out / "m1.dump")
    dx = log["dx"]

    # 1d estimates of the first axial stress at the contact: elastic (longitudinal
    # impedances) and bulk (both materials flowing plastically)
    v = 550.0
    z_al_l, z_ti_l = impedance(2700, 73e9 + 4 * 24.8e9 / 3), impedance(4500, 103e9 + 4 * 39.2e9 / 3)
    z_al_b, z_ti_b = impedance(2700, 73e9), impedance(4500, 103e9)
    elastic = z_al_l * z_ti_l / (z_al_l + z_ti_l) * v
    bulk = z_al_b * z_ti_b / (z_al_b + z_ti_b) * v
    peak = 0.0
    for f in frames:
        if f.time <= 3e-9:
            axis = f["x"] < 1.5 * dx
            peak = max(peak, float(-f["f_sph[4]"][axis].min()))
    thermo = log["thermo"]
    ke0 = thermo.kinetic[0]
    print(f"M1 level {args.level}: {log['n_al']} Al + {log['n_ti']} Ti particles")
    print(f"peak axial compression on the axis, first 3 ns: {peak / 1e9:.2f} GPa; 1d impedance "
          f"match: {bulk / 1e9:.2f} GPa (bulk) to {elastic / 1e9:.2f} GPa (elastic)")
    print(f"energy: kinetic {thermo.kinetic[0]:.4g} -> {thermo.kinetic[-1]:.4g}, total change "
          f"{(thermo.total[-1] - thermo.total[0]) / ke0:+.4f} of the initial kinetic energy")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for t in (10, 20, 40):
        f = frame_at(frames, t * 1e-9)
        axis = f["x"] < dx
        order = np.argsort(f["y"][axis])
        axes[0].plot(f["y"][axis][order] * 1e6, f["vy"][axis][order], ".-", ms=3, label=f"{t} ns")
    f = frame_at(frames, 20e-9)
    axis = f["x"] < dx
    order = np.argsort(f["y"][axis])
    axes[1].plot(f["y"][axis][order] * 1e6, f["d_temp"][axis][order] - 273.15, "r.-", ms=3)
    axes[0].set_xlabel("z (um), on the axis")
    axes[0].set_ylabel("u (m/s)")
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("z (um), on the axis")
    axes[1].set_ylabel("T (C) at 20 ns")
    fig.suptitle(f"M1 (constant yield, no conduction), level {args.level} (paper Figs. 4-5)")
    fig.tight_layout()
    fig.savefig(args.out / "m1_axis.png", dpi=120)
    print(f"figure written to {args.out / 'm1_axis.png'}")


if __name__ == "__main__":
    main()
