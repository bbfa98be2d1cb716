"""Sensitivity of the M2 impact's key numbers to the numerical parameters.

Runs examples/cold-spray-al-ti/run.py at one level for the artificial viscosity alpha
(beta = 2 alpha), h / spacing, the interface conductivity rule, kappa1 halved and without
the deck's tensile cutoff, and writes docs/impact-sensitivity.md.

    python bench/impact_sensitivity.py [--level 3] [--np 2] [--only 1 2]
"""

from __future__ import annotations

import argparse
import datetime
import json
import subprocess
import sys
from pathlib import Path

from axisph.dump import read_dump
from axisph.impact import key_numbers
from axisph.thermo import parse_log
from common import DOCS, IMPACT_OUTPUT, IMPACT_RUN, ROOT, SUMMARY

RUN = IMPACT_RUN
OUT = IMPACT_OUTPUT
CASES = [("reference", []), ("alpha = 0.5", ["alpha=0.5"]), ("alpha = 2", ["alpha=2.0"]),
         ("h = 1.6 spacings", ["hfac=1.6"]), ("h = 1.3 spacings", ["hfac=1.3"]),
         ("linear interface rule", ["rule=linear"]), ("kappa1 = 0.15", ["kappa1=0.15"]),
         ("no tensile cutoff (the paper's model)", ["tension=none"])]
# the quantities a run that stops early still gives, with the time they need
EARLY = {"T_max_rstar_20ns_C": 20e-9, "sig_zz_axis_interface_10ns_GPa": 10e-9}
KEYS = (*SUMMARY, "wall")


def shown(path: Path) -> str:
    """A path as the page shows it: relative to the repository where it is inside."""
    path = path.resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def run_time(path: Path) -> str:
    """When a row was run: the modification time of the file its numbers come from."""
    return datetime.datetime.fromtimestamp(path.stat().st_mtime).strftime("%Y-%m-%d %H:%M")


def early_numbers(out: Path) -> dict:
    """The key numbers at 10 and 20 ns of a run that stopped early, as far as it got."""
    log_file, dump_file = out / "log.txt", out / "impact.dump"
    if not (log_file.is_file() and dump_file.is_file()):
        return {}
    log = parse_log(log_file.read_text())
    frames = read_dump(dump_file)
    reached = {k: t for k, t in EARLY.items() if frames[-1].time >= t * (1.0 - 1e-6)}
    if not reached:
        return {}
    numbers = key_numbers(frames, log).values
    return dict({k: numbers[k] for k in reached}, run=run_time(log_file))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--only", type=int, nargs="*",
                        help="run only these cases (indices into the list); the others are "
                             "taken from earlier runs where they exist")
    parser.add_argument("--doc", type=Path, default=DOCS / "impact-sensitivity.md")
    parser.add_argument("--notes", type=Path,
                        help="text appended to the page (the discussion of the table)")
    args = parser.parse_args()
    rows = []
    for index, (name, variables) in enumerate(CASES):
        out = OUT / f"sensitivity-level{args.level}-{index}"
        saved = out / "key_numbers.json"
        if index == 0 and not saved.is_file():
            # the reference is the ladder run of this level
            saved = OUT / f"M2-level{args.level}" / "key_numbers.json"
        if args.only is not None and index not in args.only:
            if saved.is_file():
                rows.append((name, dict(json.loads(saved.read_text()), run=run_time(saved)), ""))
            elif (out / "log.txt").is_file():
                errors = [line for line in (out / "log.txt").read_text().splitlines()
                          if "ERROR" in line]
                rows.append((name, early_numbers(out) or None,
                             errors[0] if errors else "not run yet"))
            else:
                rows.append((name, None, "not run yet"))
            continue
        cmd = [sys.executable, str(RUN), "--level", str(args.level), "--np", str(args.np),
               "--out", str(out)]
        for v in variables:
            cmd += ["--var", v]
        result = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if result.returncode != 0:
            text = result.stdout + result.stderr
            errors = [line for line in text.splitlines() if "ERROR" in line]
            rows.append((name, early_numbers(out) or None,
                         errors[0] if errors else text[-300:]))
            print(name, rows[-1][2], rows[-1][1], flush=True)
            continue
        saved = out / "key_numbers.json"
        rows.append((name, dict(json.loads(saved.read_text()), run=run_time(saved)), ""))
        print(name, {k: rows[-1][1][k] for k in KEYS}, flush=True)
    lines = ["# Sensitivity of the impact to the numerical parameters", "",
             f"`python bench/impact_sensitivity.py --level {args.level} --np {args.np}"
             # an empty --only only rewrites the page: the command shown reruns every case
             + (f" --only {' '.join(map(str, args.only))}" if args.only else "")
             + (f" --notes {shown(args.notes)}" if args.notes is not None else "")
             + f" --doc {shown(args.doc)}` (case M2, "
             f"level {args.level}; a level-6 run costs about 10 min on 2 cores here).",
             "", "| variant | " + " | ".join(KEYS) + " | run |", "|" + "---|" * (len(KEYS) + 2)]
    for name, data, err in rows:
        if data is None:
            last = err.strip().splitlines()[-1] if err.strip() else ""
            lines.append(f"| {name} | {last if last == 'not run yet' else 'stopped: ' + last} |")
        else:
            lines.append(f"| {name} | " + " | ".join(
                f"{data[k]:.4g}" if k in data else "stopped" for k in KEYS)
                + f" | {data.get('run', '')} |")
    lines.append("")
    stopped = [(name, err) for name, _, err in rows if err and err != "not run yet"]
    for name, err in stopped:
        lines.append(f"{name} stopped before 40 ns: `{err.strip().splitlines()[-1]}`; the values "
                     "it reached by 10 or 20 ns are from its dump.")
    if stopped:
        lines.append("")
    if args.notes is not None:
        lines += [args.notes.read_text().rstrip(), ""]
    args.doc.write_text("\n".join(lines))
    print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
