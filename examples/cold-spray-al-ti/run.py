"""Run the Al-on-Ti impact (cases M1, M2) and report the paper's key numbers and figures.

    python examples/cold-spray-al-ti/run.py [--level 3] [--case M2] [--conduction yes]
                                            [--np 2] [--out DIR] [--var NAME=VALUE]
                                            [--resume a|b] [--analyse]

Writes the dumps, the figures (paper Figs. 6-9 as PNG) and key_numbers.txt to DIR
(default examples/cold-spray-al-ti/output/<case>-level<level>[-nocond]). --analyse
evaluates the dump and log already in DIR without running; of a run that stopped after
20 ns it gives the numbers up to 20 ns and the energy change up to the stop. --resume
continues a stopped run in DIR from its restart file impact.restart.a (or .b), with the
variables given (e.g. --var artstress=0.3): its log is appended to log.txt and its dump
frames replace those of impact.dump from the restart file's time on. As it runs it prints
every 30 s the simulated time after contact, its share of the end time and the time left.
"""

from __future__ import annotations

import argparse
import json
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.dump import merge_resumed_dump, read_dump
from axisph.impact import AL, R_STAR, T_C, frame_at, key_numbers, key_table
from axisph.runner import Progress, run_lammps
from axisph.thermo import parse_log

HERE = Path(__file__).resolve().parent
RESUMED = "run.py: resumed from impact.restart."
RESUMED_DUMP = "impact.resumed.dump"    # the dump of a resumed run, merged into impact.dump


def field(ax, frame, values, title, cmap="viridis", label="", limits=None, centred=False):
    """A scatter map of one frame; ``limits`` shares a colour range between panels, and a
    signed quantity (``centred``) gets a diverging map with white at zero."""
    lo, hi = limits if limits is not None else (np.min(values), np.max(values))
    if centred:
        hi = max(abs(lo), abs(hi))
        lo = -hi
    sc = ax.scatter(frame["x"] * 1e6, frame["y"] * 1e6, c=values, s=2, cmap=cmap,
                    vmin=lo, vmax=hi, linewidths=0)
    plt.colorbar(sc, ax=ax, label=label)
    ax.set_aspect("equal")
    # the axes hold the bodies as they are in this frame
    ax.set_xlim(0, 1.02 * np.max(frame["x"]) * 1e6)
    ax.set_ylim(np.min(frame["y"]) * 1e6 - 0.5, np.max(frame["y"]) * 1e6 + 0.5)
    ax.set_xlabel("r (um)")
    ax.set_ylabel("z (um)")
    ax.set_title(title, fontsize=9)


def figures(frames, log, out: Path, tag: str) -> None:
    dx, t0 = log["dx"], log["t0"]
    at = {t: frame_at(frames, t0 + t * 1e-9) for t in (10, 20, 30, 40)}

    def when(t: int) -> str:
        """The time of the frame shown for t ns (earlier for a run that stopped before)."""
        return f"{(at[t].time - t0) * 1e9:.0f} ns"

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for t in (10, 20, 40):
        f = at[t]
        axis = f["x"] < dx
        order = np.argsort(f["y"][axis])
        axes[0].plot(f["y"][axis][order] * 1e6, f["vy"][axis][order], ".-", ms=3, label=when(t))
    axes[0].set_xlabel("z (um), on the axis")
    axes[0].set_ylabel("u = v_z (m/s)")
    axes[0].legend(fontsize=8)
    f = at[20]
    sec = (f["type"] == AL) & (np.abs(f["x"] - R_STAR) < 0.75 * dx)
    order = np.argsort(f["y"][sec])
    axes[1].plot(f["y"][sec][order] * 1e6, f["d_temp"][sec][order] - T_C, "r.-", ms=3)
    axes[1].set_xlabel("z (um), section r* = 9 um, Al")
    axes[1].set_ylabel("T (C) at 20 ns")
    fig.suptitle(f"{tag}: axial velocity on the axis, temperature at r* (paper Fig. 6)")
    fig.tight_layout()
    fig.savefig(out / "fig6_profiles.png", dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for t in (10, 20, 30):
        f = at[t]
        axis = f["x"] < dx
        order = np.argsort(f["y"][axis])
        axes[0].plot(f["y"][axis][order] * 1e6, f["f_sph[4]"][axis][order] / 1e9, ".-", ms=3,
                     label=when(t))
    axes[0].set_xlabel("z (um), on the axis")
    axes[0].set_ylabel("sig_zz (GPa)")
    axes[0].legend(fontsize=8)
    field(axes[1], at[10], at[10]["f_sph[4]"] / 1e9, "sig_zz at 10 ns", "RdBu_r", "GPa",
          centred=True)
    fig.suptitle(f"{tag}: axial stress (paper Fig. 7)")
    fig.tight_layout()
    fig.savefig(out / "fig7_stress.png", dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    # one colour range for the three panels
    shared = (min(np.min(at[t]["d_temp"]) for t in (10, 20, 40)) - T_C,
              max(np.max(at[t]["d_temp"]) for t in (10, 20, 40)) - T_C)
    for ax, t in zip(axes, (10, 20, 40)):
        field(ax, at[t], at[t]["d_temp"] - T_C, f"T at {when(t)}", "inferno", "C", limits=shared)
    fig.suptitle(f"{tag}: temperature (paper Fig. 8)")
    fig.tight_layout()
    fig.savefig(out / "fig8_temperature.png", dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    field(axes[0], at[20], np.log10(np.maximum(at[20]["d_epsp"], 1e-3)),
          "equivalent plastic strain (log10) at 20 ns", "magma", "log10 eps_p")
    field(axes[1], at[20], at[20]["f_sph[8]"] / 1e9, "von Mises stress at 20 ns", "viridis", "GPa")
    fig.suptitle(f"{tag}: plastic strain and von Mises stress (paper Fig. 9)")
    fig.tight_layout()
    fig.savefig(out / "fig9_plastic.png", dpi=120)
    plt.close(fig)


def source_commit() -> str:
    """The commit of this checkout ('-modified' with uncommitted changes), or ''."""
    try:
        head = subprocess.run(["git", "-C", str(HERE), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(HERE), "status", "--porcelain", "--",
                                "../../src", "../../python", "."], capture_output=True,
                               text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""
    return head + ("-modified" if dirty else "")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--case", default="M2", choices=("M1", "M2"))
    parser.add_argument("--conduction", default="yes", choices=("yes", "no"))
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="extra deck variable (e.g. alpha=2)")
    parser.add_argument("--resume", choices=("a", "b"),
                        help="continue the run in DIR from impact.restart.a or .b")
    parser.add_argument("--analyse", action="store_true",
                        help="do not run: evaluate the dump and log.txt already in DIR")
    args = parser.parse_args()
    if not 1 <= args.level <= 8:
        parser.error(f"--level must be 1 to 8, got {args.level}")
    if args.np < 1:
        parser.error(f"--np must be at least 1, got {args.np}")
    if any("=" not in item for item in args.var):
        parser.error("--var takes NAME=VALUE")
    tag = f"{args.case}-level{args.level}" + ("" if args.conduction == "yes" else "-nocond")
    out = args.out or HERE / "output" / tag
    out.mkdir(parents=True, exist_ok=True)

    variables = {"level": args.level, "case": args.case, "conduction": args.conduction,
                 "dump": "impact.dump"}
    variables.update(dict(item.split("=", 1) for item in args.var))
    # the commit that ran the deck (of an evaluation without a run: as recorded before)
    commit = source_commit()
    if args.analyse and (out / "key_numbers.json").exists():
        commit = json.loads((out / "key_numbers.json").read_text()).get("commit", "")
    earlier = ""
    if args.resume:
        restart = out / f"impact.restart.{args.resume}"
        if not restart.exists() or not (out / "log.txt").exists():
            raise SystemExit(f"--resume {args.resume}: no {restart.name} and log.txt in {out}")
        variables["resume"] = args.resume
        variables["dump"] = RESUMED_DUMP
        (out / RESUMED_DUMP).unlink(missing_ok=True)
        (out / f"{RESUMED_DUMP}.axis").unlink(missing_ok=True)
        earlier = (out / "log.txt").read_text()
    stopped = ""
    if args.analyse:
        output, wall = (out / "log.txt").read_text(), float("nan")
        # of a resumed run only the errors of its last part count
        last_part = output.split(RESUMED)[-1]
        errors = [line for line in last_part.splitlines() if line.startswith("ERROR")]
        stopped = errors[0] if errors else ""
    else:
        # log.txt: the earlier parts of a resumed run, then this run's output as it comes
        with open(out / "log.txt", "w") as log_file:
            log_file.write(earlier + (f"{RESUMED}{args.resume} with {' '.join(args.var)}\n"
                                      if earlier else ""))
            # progress on the terminal: from the first contact, or at once when resumed
            progress = Progress(float(variables.get("tend", 40e-9)),
                                lambda text: print(text, flush=True),
                                start=None if args.resume else "axisph contact:", every=30.0)
            result = run_lammps(HERE / "in.impact", variables, nprocs=args.np, cwd=out,
                                timeout=None, log=log_file, on_line=progress)
        if args.resume and (out / RESUMED_DUMP).exists():
            # the frames from the restart file's time (this run's first thermo row) on
            # come from this run
            t_restart = float(parse_log(result.output)["thermo"].time[0])
            merge_resumed_dump(out / "impact.dump", out / RESUMED_DUMP, t_restart)
            if (out / f"{RESUMED_DUMP}.axis").exists():
                merge_resumed_dump(out / "impact.dump.axis", out / f"{RESUMED_DUMP}.axis",
                                   t_restart)
        if result.returncode != 0 or result.error:
            raise SystemExit(f"the impact run failed after {result.wall:.1f} s:\n"
                             f"{result.output[-3000:]}\n(evaluate what it reached with "
                             "--analyse)")
        output, wall = (out / "log.txt").read_text(), result.wall
    log = parse_log(output)
    frames = read_dump(out / "impact.dump")
    if frames[-1].time < log["t0"] + 19.9e-9:
        raise SystemExit("the run did not reach 20 ns after contact: no key numbers")
    # the axis column every 0.5 ns (runs of earlier versions of the deck have none)
    axis_dump = out / "impact.dump.axis"
    numbers = key_numbers(frames, log, axis=read_dump(axis_dump) if axis_dump.exists() else None)
    if not stopped:
        figures(frames, log, out, tag)

    resumed = [line for line in output.splitlines() if line.startswith(RESUMED)]
    lines = [(f"{tag}: {log['n_al']} Al + {log['n_ti']} Ti particles, spacing "
              f"{log['dx'] * 1e6:.4g} um, {args.np} rank(s), wall time {wall:.1f} s")]
    if stopped:
        lines.insert(1, f"stopped: {stopped}")
    for line in resumed:
        lines.insert(1, line + " (the wall time is that of the last part)")
    lines += key_table(numbers.values)
    text = "\n".join(lines)
    print(text)
    (out / "key_numbers.txt").write_text(text + "\n")
    (out / "key_numbers.json").write_text(json.dumps(
        dict(numbers.values, wall=wall, level=args.level, case=args.case, stopped=stopped,
             conduction=args.conduction, n=log["n_al"] + log["n_ti"], nprocs=args.np,
             resumed=resumed, commit=commit), indent=1))
    if not stopped:
        print(f"figures written to {out}")


if __name__ == "__main__":
    main()
