"""Case M1 (paper section 4.2): the Al-on-Ti impact at 0 C with constant yield
(Al 0.3 GPa, Ti 1 GPa) and no conduction.

    python examples/impact-verification/run.py [--levels 1] [--np 1] [--doc FILE]

Runs ../cold-spray-al-ti/in.impact with case M1 at each level twice: to 3 ns with dumps
every 0.05 ns, for the axial stress on the axis in the first nanoseconds, which is set
against the 1d impedance match of Al on Ti with the two materials' own stress-strain laws;
and to 40 ns, for u(z) on the axis at the paper's times (10, 20, 40 ns), T(z) at 20 ns and
the energy bookkeeping (kinetic + internal, the heat of the artificial viscosity). With
--doc it writes a page with the table and the figure (docs/figures/m1_axis.png).
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.dump import read_dump
from axisph.impact import frame_at
from axisph.impedance import impedance_match
from axisph.runner import run_lammps
from axisph.thermo import parse_log

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
DECK = HERE.parent / "cold-spray-al-ti" / "in.impact"
def early_peak(level: int, nprocs: int, out: Path, **variables):
    """The first 3 ns of case M1 (dumps every 0.05 ns): the spacing, the largest axial
    compression of a particle on the axis (r < 1.5 dx) and its time, and the run."""
    out.mkdir(parents=True, exist_ok=True)
    early = run_lammps(DECK, {"level": level, "case": "M1", "conduction": "no", "tend": 3e-9,
                              "tdump": 0.05e-9, "dump": "early.dump", "restart": 0,
                              **variables}, nprocs=nprocs, cwd=out)
    if early.returncode != 0 or early.error:
        raise SystemExit(early.output[-3000:])
    dx = parse_log(early.output)["dx"]
    peak, peak_time = 0.0, 0.0
    for f in read_dump(out / "early.dump"):
        axis = f["x"] < 1.5 * dx
        compression = float(-f["f_sph[4]"][axis].min())
        if compression > peak:
            peak, peak_time = compression, f.time
    return dx, peak, peak_time, early


# the contact variants of the first 3 ns at level 1: (label, in.impact variables)
CONTACT_VARIANTS = [("penalty, stiffness 0.5", {"cstiff": 0.5}),
                    ("penalty, stiffness 2", {"cstiff": 2.0}),
                    ("penalty, damping 0.1", {"cdamp": 0.1}),
                    ("penalty, damping 0.3", {"cdamp": 0.3}),
                    ("the paper's contact (contact stress)", {"contact": "stress"})]


def contact_study(nprocs: int, out: Path) -> list:
    """The peak axial compression on the axis at level 1 with the contact variants."""
    rows = []
    for k, (label, variables) in enumerate(CONTACT_VARIANTS):
        _, peak, peak_time, _ = early_peak(1, nprocs, out / f"contact{k}", **variables)
        rows.append({"label": label, "variables": variables, "peak": peak,
                     "peak_time": peak_time})
    return rows


def run_level(level: int, nprocs: int, out: Path) -> dict:
    dx, peak, peak_time, early = early_peak(level, nprocs, out)

    full = run_lammps(DECK, {"level": level, "case": "M1", "conduction": "no", "tdump": 10e-9,
                             "dump": "m1.dump", "restart": 0}, nprocs=nprocs, cwd=out)
    if full.returncode != 0 or full.error:
        raise SystemExit(full.output[-3000:])
    log = parse_log(full.output)
    thermo = log["thermo"]
    ke0 = thermo.kinetic[0]
    return {"level": level, "dx": dx, "n": log["n_al"] + log["n_ti"], "peak": peak,
            "peak_time": peak_time, "energy": (thermo.total[-1] - thermo.total[0]) / ke0,
            "viscous": log["viscous_share"], "rebound": thermo.kinetic[-1] / ke0,
            "wall": early.wall + full.wall, "frames": read_dump(out / "m1.dump")}


def axis_profile(frame, dx: float, column: str):
    axis = frame["x"] < dx
    order = np.argsort(frame["y"][axis])
    return frame["y"][axis][order] * 1e6, frame[column][axis][order]


def figure(results, path: Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    styles = ["-", "--", ":", "-."]
    for res, style in zip(results, styles):
        for t, colour in zip((10, 20, 40), ("C0", "C1", "C2")):
            z, u = axis_profile(frame_at(res["frames"], t * 1e-9), res["dx"], "vy")
            axes[0].plot(z, u, style, color=colour, lw=1,
                         label=f"{t} ns, level {res['level']}")
        z, temp = axis_profile(frame_at(res["frames"], 20e-9), res["dx"], "d_temp")
        axes[1].plot(z, temp - 273.15, style, color="C3", lw=1, label=f"level {res['level']}")
    axes[0].set_xlabel("z (um), on the axis")
    axes[0].set_ylabel("u (m/s)")
    axes[0].legend(fontsize=7)
    axes[1].set_xlabel("z (um), on the axis")
    axes[1].set_ylabel("T (C) at 20 ns")
    axes[1].legend(fontsize=7)
    fig.suptitle("M1 (constant yield, no conduction): u(z) and T(z) on the axis "
                 "(paper Figs. 4-5)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def page(results, match: float, command: str, contact: list) -> str:
    lines = [
        "# Case M1: the impact verification without conduction", "",
        (f"`{command}` (Al sphere of 20 um at 550 m/s on Ti, both at 0 C, constant yield "
         "Al 0.3 GPa and Ti 1 GPa, no conduction; paper section 4.2). The paper compares "
         "with a Lagrangian finite-difference code whose curves are not in the copy we "
         "have, so the checks here are independent of it."), "",
        "## Axial stress on the axis against the 1d impedance match", "",
        ("When the sphere touches the plate the material on the axis is first in uniaxial "
         "strain. With the deck's laws (cold pressure K (1 - rho0/rho), linear in the "
         "Lagrangian strain; shear modulus mu; constant Y) each side carries an elastic "
         "precursor to its Hugoniot elastic limit (Al 0.641 GPa, Ti 1.98 GPa) and a "
         "plastic wave of impedance rho sqrt(K/rho); matching stress and velocity at the "
         f"interface gives sig_zz = -{match / 1e9:.3f} GPa (the thermal pressure of the "
         "plastic work, about 1 %, left out). On a sphere this state lasts only while the "
         "edge of the contact runs ahead of the waves (about R v / (2 c^2) = 0.1 ns)."
         + overshoot(results, match, contact)), "",
        ("| level | spacing (um) | particles | peak -sig_zz on the axis, first 3 ns (GPa) "
         "| at (ns) | of the 1d value | energy change / KE0 at 40 ns | viscous heat / KE0 "
         "| KE at 40 ns / KE0 | wall (s) |"),
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(
            f"| {r['level']} | {r['dx'] * 1e6:.3f} | {r['n']} | {r['peak'] / 1e9:.3f} | "
            f"{r['peak_time'] * 1e9:.2f} | {r['peak'] / match:.3f} | {r['energy']:+.4f} | "
            f"{r['viscous']:.3f} | {r['rebound']:.4f} | {r['wall']:.0f} |")
    lines += [
        "", ("Energy: the change of kinetic + internal energy (summed over 2 pi r) from "
             "first contact to 40 ns, relative to the kinetic energy at contact; the heat of "
             "the artificial viscosity is part of the internal energy."), "",
        "## Profiles on the axis", "",
        "![u(z) and T(z) on the axis](figures/m1_axis.png)", "",
        ("The temperature on the axis has two peaks: a spike of one or two particle rows at "
         "the interface (z = 0), where the viscosity heats the rows that the contact stops "
         "and that the ringing above compresses and releases, which conduction would spread "
         "(case M2); and the plastically deformed zone of the Al above it, which cools with "
         "resolution as the viscous share of the table falls."), "",
    ]
    return "\n".join(lines)


def overshoot(results: list, match: float, contact: list) -> str:
    """What the peaks of the table (and of the contact variants at level 1) say against the
    1d value."""
    ratios = [r["peak"] / match for r in results]
    if max(ratios) <= 1.05:
        return (" The SPH front needs 2h to form, so the peak on the axis stays below the 1d "
                "value at coarse spacings and approaches it as h falls (the dumps of the first "
                "3 ns are 0.05 ns apart, so the sampled peak can miss the true one by a "
                "little).")
    return (f" The peak of a single particle on the axis is {min(ratios):.2f}-"
            f"{max(ratios):.2f} times the 1d value, and it does not approach it as h falls: "
            "the first particle rows at the interface ring after the step of the contact. "
            "The penalty contact (the default of pair_coeff I J contact) is a spring between "
            "the touching rows, undamped by default, and the viscosity acts inside each body "
            "only; the overshoot of a step-loaded undamped spring does not depend on its "
            "stiffness. At level 1 the peak is "
            + "; ".join(f"{r['peak'] / 1e9:.2f} GPa ({r['peak'] / match:.2f} of the 1d "
                        f"value) with {r['label']}" for r in contact)
            + " (the same 3 ns runs, `-var cstiff S`, `-var cdamp ZETA` or `-var contact "
            "stress` of in.impact). "
            "The axial stress at the interface that the M2 results page reports is a mean "
            "over 8-12 ns.")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[1])
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--out", type=Path, default=HERE / "output")
    parser.add_argument("--doc", type=Path, help="write the results page here")
    args = parser.parse_args()
    match = impedance_match()
    results = []
    for level in args.levels:
        res = run_level(level, args.np, args.out / f"level{level}")
        results.append(res)
        print(f"M1 level {level}: {res['n']} particles, peak axial compression on the axis "
              f"{res['peak'] / 1e9:.3f} GPa at {res['peak_time'] * 1e9:.2f} ns "
              f"({res['peak'] / match:.3f} of the 1d impedance match {match / 1e9:.3f} GPa); "
              f"energy change {res['energy']:+.4f} of KE0, viscous heat {res['viscous']:.3f}",
              flush=True)
    contact = contact_study(args.np, args.out)
    for r in contact:
        print(f"M1 level 1, {r['label']}: peak {r['peak'] / 1e9:.3f} GPa "
              f"({r['peak'] / match:.3f} of the 1d value)", flush=True)
    figure(results, args.out / "m1_axis.png")
    print(f"figure written to {args.out / 'm1_axis.png'}")
    if args.doc is not None:
        shutil.copy(args.out / "m1_axis.png", args.doc.parent / "figures" / "m1_axis.png")
        command = ("python examples/impact-verification/run.py --levels "
                   + " ".join(map(str, args.levels)) + f" --np {args.np} --doc "
                   + str(args.doc.resolve().relative_to(ROOT)))
        args.doc.write_text(page(results, match, command, contact))
        print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
