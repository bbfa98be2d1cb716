"""Sensitivity of the M2 impact's key numbers to the numerical parameters.

Runs examples/cold-spray-al-ti/run.py at one level for the artificial viscosity alpha
(beta = 2 alpha), h / spacing, the interface conductivity rule and kappa1 halved, and
writes docs/impact-sensitivity.md.

    python bench/impact_sensitivity.py [--level 3] [--np 2] [--only 1 2]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUN = ROOT / "examples" / "cold-spray-al-ti" / "run.py"
OUT = ROOT / "examples" / "cold-spray-al-ti" / "output"
CASES = [("reference", []), ("alpha = 0.5", ["alpha=0.5"]), ("alpha = 2", ["alpha=2.0"]),
         ("h = 1.6 spacings", ["hfac=1.6"]), ("h = 1.3 spacings", ["hfac=1.3"]),
         ("linear interface rule", ["rule=linear"]), ("kappa1 = 0.15", ["kappa1=0.15"])]
KEYS = ("T_max_rstar_20ns_C", "sig_zz_axis_interface_10ns_GPa", "height_40ns_um",
        "splat_radius_40ns_um", "viscous_heat_of_KE0", "energy_error_of_KE0", "wall")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--only", type=int, nargs="*",
                        help="run only these cases (indices into the list); the others are "
                             "taken from earlier runs where they exist")
    parser.add_argument("--doc", type=Path, default=ROOT / "docs" / "impact-sensitivity.md")
    args = parser.parse_args()
    rows = []
    for index, (name, variables) in enumerate(CASES):
        out = OUT / f"sensitivity-level{args.level}-{index}"
        saved = out / "key_numbers.json"
        if index == 0 and not saved.is_file():
            # the reference is the ladder run of this level
            saved = OUT / f"M2-level{args.level}" / "key_numbers.json"
        if args.only is not None and index not in args.only:
            rows.append((name, json.loads(saved.read_text()) if saved.is_file() else None,
                         "" if saved.is_file() else "not run yet"))
            continue
        cmd = [sys.executable, str(RUN), "--level", str(args.level), "--np", str(args.np),
               "--out", str(out)]
        for v in variables:
            cmd += ["--var", v]
        result = subprocess.run(cmd, capture_output=True, text=True)
        if result.returncode != 0:
            text = result.stdout + result.stderr
            errors = [line for line in text.splitlines() if "ERROR" in line]
            rows.append((name, None, errors[0] if errors else text[-300:]))
            continue
        rows.append((name, json.loads((out / "key_numbers.json").read_text()), ""))
        print(name, {k: rows[-1][1][k] for k in KEYS}, flush=True)
    lines = ["# Sensitivity of the impact to the numerical parameters", "",
             f"`python bench/impact_sensitivity.py --level {args.level} --np {args.np}"
             + (f" --only {' '.join(map(str, args.only))}" if args.only is not None else "")
             + f"` (case M2, "
             f"level {args.level}; the issue asks for level 6, which costs 15 min a run here).",
             "", "| variant | " + " | ".join(KEYS) + " |", "|" + "---|" * (len(KEYS) + 1)]
    for name, data, err in rows:
        if data is None:
            last = err.strip().splitlines()[-1] if err.strip() else ""
            lines.append(f"| {name} | {last if last == 'not run yet' else 'stopped: ' + last} |")
        else:
            lines.append(f"| {name} | " + " | ".join(f"{data[k]:.4g}" for k in KEYS) + " |")
    lines.append("")
    args.doc.write_text("\n".join(lines))
    print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
