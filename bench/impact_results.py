"""Side-by-side table of the M2 impact against the paper, from the runs of
examples/cold-spray-al-ti/run.py (key_numbers.json in examples/cold-spray-al-ti/output/),
with the differences to the paper. Keeps each run's key numbers in
docs/data/results-M2-level<L>.json (the page is rebuilt from those records where a run's
output folder is gone), copies the finest level's figures into docs/figures/ and writes
docs/results-impact.md.

    python bench/impact_results.py [--levels 6 7 8] [--nocond-levels 6]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
from pathlib import Path

from axisph.impact import KEY_NUMBERS, SHOWN, paper_gap, shown
from common import DATA, DOCS, IMPACT_OUTPUT, ROOT

OUT = IMPACT_OUTPUT
# (key, label, the paper's statement) of the rows of the tables
ROWS = [(key, KEY_NUMBERS[key].label, KEY_NUMBERS[key].paper) for key in SHOWN]


def load(tag: str):
    """The key numbers of run ``tag``: from its output folder (and then kept as the record
    in docs/data), else from the record."""
    path, record = OUT / tag / "key_numbers.json", DATA / f"results-{tag}.json"
    if path.is_file():
        record.write_text(path.read_text())
    return json.loads(record.read_text()) if record.is_file() else None


def same_source(commits) -> str:
    """A remark if the recorded commits have the same plugin, package and deck sources."""
    known = sorted({c for c in commits if c and not c.endswith("-modified")})
    if len(known) < 2:
        return ""
    paths = ["src", "python", "examples/cold-spray-al-ti"]
    same = all(subprocess.run(["git", "-C", str(ROOT), "diff", "--quiet", known[0], c, "--",
                               *paths], check=False).returncode == 0 for c in known[1:])
    return (f" ({', '.join(known)} differ only outside {', '.join(paths)})" if same else "")


def stop_reason(d: dict) -> str:
    """The stop message of a run without its 'ERROR on proc N: Fix axisph: ' prefix."""
    text = d.get("stopped", "")
    return text.split("Fix axisph: ", 1)[-1].split(" (src/")[0] if text else "-"


def cell(key: str, value: float, conduction: bool = True, unit: str = "") -> str:
    """A value as the table shows it, flagged where it is more than 20 % from the paper
    (the temperature at r* of a run without conduction against the paper's ~600 C)."""
    _, display = shown(key, value)
    gap = paper_gap(key, value)
    if key == "T_max_rstar_20ns_C" and not conduction:
        gap = value / 600.0 - 1.0
    flag = f" ({100 * gap:+.0f} %)" if gap is not None and abs(gap) > 0.2 else ""
    return f"{display:.4g}{unit}{flag}"


# the diffusivity of the paper's Al (conductivity / (rho c_v)): the distance heat spreads in
# 20 ns, sqrt(kappa t), sets a floor to the thickness of a hot layer made before then
AL_DIFFUSIVITY = 209.0 / (2700.0 * 880.0)


def differences(cols, finest: str, fine: dict) -> list[str]:
    """The bullets of the differences to the paper, from the numbers of the runs."""
    with_cond = [(name, d) for name, d in cols if "no conduction" not in name]
    nocond = [(name, d) for name, d in cols if "no conduction" in name]

    def values(key, unit="", runs=with_cond):
        return ", ".join(f"{cell(key, d[key], 'no conduction' not in name, unit)} ({name})"
                         for name, d in runs if key in d) or "-"

    spread = 1e9 * (AL_DIFFUSIVITY * 20e-9) ** 0.5
    lines = [
        (r"- **Temperature at r\* = 9 um, 20 ns:** " + values("T_max_rstar_20ns_C", " C")
         + " against the paper's ~400 C. The ladder page shows it falling with the spacing; "
         "the heat of the artificial viscosity (" + values("viscous_heat_of_KE0", " %")
         + " of the impact energy) is the main numerical heat, and it falls as h falls."),
        ("- **Thickness of the hot layer:** " + values("hot_layer_nm", " nm") + " against "
         f"the paper's < 400 nm. In 20 ns heat spreads sqrt(kappa t) = {spread:.0f} nm in the "
         "paper's Al (kappa = lambda / (rho C_V)), so a layer heated in the first "
         "nanoseconds is thicker than 400 nm at 20 ns with the paper's conductivity; the "
         "paper does not say how it measured its layer (ours: where the excess over the "
         "start temperature is above half its largest value, python/axisph/impact.py)."),
        ("- **Axial stress at the interface:** "
         + values("sig_zz_axis_interface_8_12ns_GPa", " GPa") + " (mean over 8-12 ns of the "
         "axis particles within 1.5 spacings of the plate surface) against the paper's "
         "~ -1.6 GPa at 10 ns. The value at one instant scatters ("
         + values("sig_zz_axis_interface_10ns_GPa", " GPa") + " at 10 ns): the interface "
         "stress oscillates in time, as the paper reports too."),
        ("- **Plastic strain of the interface layer:** mean " + values("epsp_layer_20ns")
         + " against the paper's ~10; its 95th percentile and largest value are higher "
         f"({fine['epsp_layer_p95_20ns']:.3g} and {fine['epsp_layer_max_20ns']:.3g} at "
         f"{finest}). The shear band is a few spacings wide at these resolutions, so its "
         "strain is spread over a thicker layer than in the paper; the rest of the particle ("
         + values("epsp_rest_20ns") + ") is an order lower, as in the paper."),
        ("- **Heating of the plate:** largest " + values("ti_heating_max_K", " K")
         + ", 99th percentile " + values("ti_heating_p99_K", " K")
         + " against 'practically none'. Al at "
         "200 C on Ti at 0 C has a contact temperature 151 K above the Ti's (harmonic "
         "interface rule); with conduction the Ti surface layer must warm."),
        ("- **End of the plastic flow:** " + values("plastic_flow_stops_ns", " ns")
         + " against the paper's ~30 ns: the time after which the mean plastic strain rate "
         "of the Al stays below 2 % of its peak; a value at the end of the run means that "
         "the particle still flows at 40 ns (the rim spreads)."),
        ("- **Energy:** kinetic plus internal energy changes by "
         + values("energy_error_of_KE0", " %") + " of the impact energy over 40 ns (the "
         "thermo totals: atoms that leave the box take their energy with them; fix axisph's "
         "balance, printed at the end of a run, keeps it)."),
    ]
    if nocond:
        lines.append(r"- **Without conduction:** temperature at r\* "
                     + values("T_max_rstar_20ns_C", " C", nocond) + " against the paper's "
                     "~600 C; largest plate heating " + values("ti_heating_max_K", " K", nocond)
                     + ": without conduction the heat of the first particle layers at the "
                     "interface has nowhere to go.")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[6, 7])
    parser.add_argument("--nocond-levels", type=int, nargs="*", default=[6])
    parser.add_argument("--doc", type=Path, default=DOCS / "results-impact.md")
    parser.add_argument("--note", action="append", default=[],
                        help="a line of run history for 'How these were made'")
    args = parser.parse_args()
    cols = [(f"level {lv}", load(f"M2-level{lv}")) for lv in args.levels]
    cols += [(f"level {lv} no conduction", load(f"M2-level{lv}-nocond"))
             for lv in args.nocond_levels]
    missing = [name for name, d in cols if d is None]
    if missing:
        raise SystemExit(f"no key_numbers.json for {', '.join(missing)} in {OUT}: run "
                         "examples/cold-spray-al-ti/run.py for them first")
    finest = max(args.levels)
    runs = dict(zip(args.levels, (d for _, d in cols)))
    fine = runs[finest]
    # the figures of the finest run that reached 40 ns (their last panels are at 40 ns)
    complete = [lv for lv, d in runs.items()
                if not d.get("stopped") and d.get("t_end_ns", 0.0) >= 39.9]
    pictured = max(complete) if complete else finest

    figs = args.doc.parent / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    for name in ("fig6_profiles", "fig7_stress", "fig8_temperature", "fig9_plastic"):
        made = OUT / f"M2-level{pictured}" / f"{name}.png"
        if made.is_file():
            shutil.copy(made, figs / f"impact_{name}.png")
        else:
            print(f"no {made}: {figs / ('impact_' + name + '.png')} kept")

    command = ("python bench/impact_results.py --levels " + " ".join(map(str, args.levels))
               + " --nocond-levels " + " ".join(map(str, args.nocond_levels)))
    lines = [
        "# The cold-spray impact (case M2) next to the paper",
        "",
        "| quantity | paper | " + " | ".join(name for name, _ in cols) + " |",
        "|---|---|" + "---|" * len(cols),
    ]
    for key, label, paper in ROWS:
        label, _ = shown(key, 0.0)
        lines.append(f"| {label} | {paper} | "
                     + " | ".join(cell(key, d[key], "no conduction" not in name)
                                  if key in d else "-" for name, d in cols) + " |")
    lines += [
        "",
        ("In brackets: the difference from the paper's number where it is more than 20 %. "
        "Every run at the defaults of the deck `examples/cold-spray-al-ti/in.impact` "
        "(the tensile cutoff pmin = -2 GPa of both materials, fragments that leave the box "
        "removed and counted, the artificial conductivity 0.1 of pair_style axisph), each "
        "until 40 ns after the first contact or its stop (below). The quantities are defined in `python/axisph/impact.py` "
        "(KEY_NUMBERS); the paper shows its figures at level 8 and calls level 7 converged."),
        "",
        "| run | particles | last dump (ns) | stopped on | wall time (s) | ranks |",
        "|---|---|---|---|---|---|",
    ]
    lines += [f"| {name} | {d['n']} | {d['t_end_ns']:.1f} | {stop_reason(d)} | "
              f"{d['wall']:.0f} | {d['nprocs']} |".replace("| nan |", "| - |")
              for name, d in cols]
    stopped = [name for name, d in cols if d.get("stopped")]
    if stopped:
        lines += ["", ("A run that stopped before 40 ns has no 40 ns numbers ('-'); its energy "
                       "change and viscous heat are up to its last thermo row.")]
    lines += [
        "",
        "## Where we differ from the paper, and the likely causes",
        "",
        *differences(cols, f"level {finest}", fine),
        "",
        *([] if 8 in args.levels else [
            "## Level 8",
            "",
            ("Level 8 (368 196 particles) is not in this table: it needs about two hours "
             "on 2 ranks here (docs/performance.md)."),
            "",
        ]),
        f"## Figures (level {pictured})",
        "",
        "![u(z) on the axis and T(z) at r*](figures/impact_fig6_profiles.png)",
        "![sig_zz](figures/impact_fig7_stress.png)",
        "![temperature](figures/impact_fig8_temperature.png)",
        "![plastic strain and von Mises stress](figures/impact_fig9_plastic.png)",
        "",
        "## How these were made",
        "",
        ("- each run: `python examples/cold-spray-al-ti/run.py --level L [--conduction no] "
        "--np 2` (its key_numbers.json in examples/cold-spray-al-ti/output/)"),
        f"- this page: `{command}`",
        "- commits of the runs: " + ", ".join(f"{d.get('commit') or 'unrecorded'} ({name})"
                                              for name, d in cols)
        + same_source([d.get("commit", "") for _, d in cols]),
        *[f"- {note}" for note in args.note],
        "",
    ]
    args.doc.write_text("\n".join(lines))
    print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
