"""Resolution ladder of the Al-on-Ti impact (paper Fig. 6) with error against run time.

Runs examples/cold-spray-al-ti/run.py for levels 1..N (with and without conduction),
collects the key numbers, their differences to the finest level run, and writes
docs/impact-ladder.md with an error-against-run-time plot.

    python bench/impact_ladder.py [--levels 1 2 3 4 5] [--np 2] [--nocond-levels 1 2 3]
                                  [--reference-levels 6 7 8] [--reanalyze] [--note TEXT]

--reference-levels adds finer levels that are not run here: their key numbers come from
their output folders or the records of docs/data/results-M2-level<L>.json (written by
bench/impact_results.py); the finest level of all is the reference of the differences.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from axisph.dump import read_dump
from axisph.impact import HEADLINE, SHOWN, key_numbers, shown
from axisph.thermo import parse_log
from common import DATA, DOCS, IMPACT_OUTPUT, IMPACT_RUN, head_commit

# the headline numbers, the splat radius without the fastest edge jet
QUANTITIES = (*HEADLINE[:3], "splat_radius_p99_40ns_um")
# the columns of the tables: the numbers of the results pages but one
COLUMNS = ("n", "wall", *(k for k in SHOWN if k != "epsp_rest_20ns"))


def run(level: int, conduction: str, nprocs: int, reanalyze: bool = False) -> dict:
    tag = f"M2-level{level}" + ("" if conduction == "yes" else "-nocond")
    out = IMPACT_OUTPUT / tag
    if not reanalyze:
        subprocess.run([sys.executable, str(IMPACT_RUN), "--level", str(level), "--conduction",
                        conduction, "--np", str(nprocs), "--out", str(out)], check=True)
        return json.loads((out / "key_numbers.json").read_text())
    # recompute the key numbers from the saved dump and log of an earlier run
    saved = json.loads((out / "key_numbers.json").read_text())
    log = parse_log((out / "log.txt").read_text())
    saved.update(key_numbers(read_dump(out / "impact.dump"), log,
                             axis=read_dump(out / "impact.dump.axis")).values)
    (out / "key_numbers.json").write_text(json.dumps(saved, indent=1))
    return saved


def recorded(level: int) -> dict:
    """The key numbers of an earlier run of a level with conduction: its output folder, else
    its record in docs/data."""
    for path in (IMPACT_OUTPUT / f"M2-level{level}" / "key_numbers.json",
                 DATA / f"results-M2-level{level}.json"):
        if path.is_file():
            return json.loads(path.read_text())
    raise SystemExit(f"--reference-levels: no record of level {level} ({path})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    parser.add_argument("--nocond-levels", type=int, nargs="*", default=[1, 2, 3])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--doc", type=Path, default=DOCS / "impact-ladder.md")
    parser.add_argument("--reanalyze", action="store_true",
                        help="recompute the key numbers from the saved dumps, do not run")
    parser.add_argument("--reference-levels", type=int, nargs="*", default=[],
                        help="finer levels taken from their records, not run")
    parser.add_argument("--note", action="append", default=[],
                        help="a line for the page's 'How these were made' list")
    args = parser.parse_args()

    rows = [run(level, "yes", args.np, args.reanalyze) for level in args.levels]
    rows += [recorded(level) for level in args.reference_levels]
    nocond = [run(level, "no", args.np, args.reanalyze) for level in args.nocond_levels]
    finest = rows[-1]

    figs = args.doc.parent / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for q in QUANTITIES:
        pts = [(r["wall"], abs(r[q] - finest[q]) / abs(finest[q])) for r in rows[:-1]]
        ax.loglog([p[0] for p in pts], [max(p[1], 1e-4) for p in pts], "o-",
                  label=shown(q, 0.0)[0])
    ax.set_xlabel(f"wall time (s), {args.np} ranks")
    ax.set_ylabel(f"relative difference to level {finest['level']}")
    ax.set_title("M2 impact: error against run time")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(figs / "impact_error_time.png", dpi=120)
    plt.close(fig)

    commit = head_commit()
    command = (f"python bench/impact_ladder.py --levels {' '.join(map(str, args.levels))} "
               f"--nocond-levels {' '.join(map(str, args.nocond_levels))} --np {args.np}"
               + (f" --reference-levels {' '.join(map(str, args.reference_levels))}"
                  if args.reference_levels else ""))
    keys = COLUMNS
    heads = [{"n": "particles", "wall": "wall time (s)"}.get(k) or shown(k, 0.0)[0]
             for k in keys] + ["ranks", "commit"]

    def cells(r: dict) -> str:
        return " | ".join([f"{r[k]:.4g}" if k in ("n", "wall") else f"{shown(k, r[k])[1]:.4g}"
                           for k in keys] + [str(r.get("nprocs", "")), r.get("commit", "")])

    lines = [
        "# Al-on-Ti impact: the resolution ladder",
        "",
        (f"Produced by `{command}` (each level is "
         "`python examples/cold-spray-al-ti/run.py --level L`"
         + (f"; levels {', '.join(map(str, args.reference_levels))} from the runs of "
            "docs/results-impact.md" if args.reference_levels else "")
         + "). Case M2: Al at 200 C, Ti at 0 C, Johnson-Cook, conduction; times from first "
         "contact. Definitions of the quantities are in `python/axisph/impact.py`."),
        "",
        "## With conduction",
        "",
        "| level | " + " | ".join(heads) + " |",
        "|" + "---|" * (len(heads) + 1),
    ]
    for r in rows:
        lines.append(f"| {r['level']} | {cells(r)} |")
    lines += ["", f"Differences to level {finest['level']} (relative):", "",
              "| level | " + " | ".join(shown(q, 0.0)[0] for q in QUANTITIES) + " |",
              "|" + "---|" * (len(QUANTITIES) + 1)]
    for r in rows[:-1]:
        lines.append(f"| {r['level']} | " + " | ".join(
            f"{(r[q] - finest[q]) / abs(finest[q]):+.3f}" for q in QUANTITIES) + " |")
    lines += ["", "![error against run time](figures/impact_error_time.png)", "",
              "## Without conduction (the paper's curve 9)", "",
              "| level | " + " | ".join(heads) + " |", "|" + "---|" * (len(heads) + 1)]
    for r in nocond:
        lines.append(f"| {r['level']} | {cells(r)} |")
    lines += ["", "## How these were made", "",
              f"- `{command}` at commit {commit} (the runs' own commits in the tables)"]
    lines += [f"- {note}" for note in args.note]
    lines.append("")
    args.doc.write_text("\n".join(lines))
    print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
