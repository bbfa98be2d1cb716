"""Throughput, scaling, memory and cost growth of axisph against LAMMPS's SPH styles.

One command measures, back to back in one session:

* a square lattice (n x n, spacing 0.4 um, Al, support radius 4 spacings,
  the same neighbour count for every style) with a small acoustic
  perturbation: axisph heat-only, mechanics-only (Johnson-Cook, lambda = 0)
  and full (with conduction); LAMMPS's smd/ulsph (MACHDYN, linear-plastic)
  and sph/heatconduction; on 1 and 2 MPI ranks;
* the cold-spray impact (in.impact, full physics with contact) at one level
  for a short time on 1 and 2 ranks (strong scaling);
* the paper's finest level 8 for a few steps after contact (best of the repeats): time per step,
  the resulting estimate of the 40 ns run, LAMMPS's memory per rank and the
  peak resident memory;
* cost growth over the ladder from the runs of bench/impact_ladder.py.

Writes docs/performance.md and docs/figures/perf_*.png.

    python bench/performance.py [--n 200] [--steps 100] [--level 5] [--repeat 2]
"""

from __future__ import annotations

import argparse
import json
import re
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from axisph.materials import load, number, pair_coeff_keywords
from axisph.runner import parse_loops, run_lammps
from axisph.thermo import thermo
from common import DATA, DOCS, FIGURES, IMPACT, IMPACT_OUTPUT, SHORT_IMPACT, checked

LADDER = IMPACT_OUTPUT
DOC = DOCS / "performance.md"
AL = load("Al-paper")

LATTICE = """
units si
dimension 2
lattice sq 0.4e-6 origin 0.5 0.5 0.0
region box block 0 {n} 0 {n} -0.5 0.5
"""
PERTURB = """
variable vz atom 1.0*sin(2*PI*y/20e-6)
velocity all set 0 v_vz 0 units box
"""
AXISPH_HEAT = LATTICE + """
boundary f f p
atom_style atomic
create_box 1 box
create_atoms 1 box
neighbor 0.08e-6 bin
fix sph all axisph axisymmetric 0.4e-6 dtmax 5e-10
pair_style axisph
pair_coeff 1 1 """ + pair_coeff_keywords(AL, mechanics=False) + """
variable t atom 293.15+100*exp(-((x-40e-6)^2+(y-40e-6)^2)/1e-10)
set group all d_temp v_t
run 0
run {steps}
"""
AXISPH_MECH = LATTICE + """
boundary f f p
atom_style atomic
create_box 1 box
create_atoms 1 box
neighbor 0.08e-6 bin
neigh_modify every 1 delay 0 check yes
fix sph all axisph axisymmetric 0.4e-6 dtmax 5e-12
pair_style axisph
pair_coeff 1 1 {material}
""" + PERTURB + """
run 0
run {steps}
"""


def axisph_heat(n: int, steps: int) -> str:
    """The lattice of n x n Al particles, heat only: a hot spot conducts."""
    return AXISPH_HEAT.format(n=n, steps=steps)


def axisph_mech(n: int, steps: int, conduction: bool) -> str:
    """The lattice of n x n Al particles with Johnson-Cook mechanics and a small acoustic
    perturbation, with or without conduction."""
    return AXISPH_MECH.format(n=n, steps=steps,
                              material=pair_coeff_keywords(AL, conduction=conduction))


SPH_HEAT = LATTICE + f"""
boundary f f p
atom_style sph
create_box 1 box
create_atoms 1 box
neighbor 0.08e-6 bin
mass 1 $({number(AL.rho0)}*0.4e-6*0.4e-6)
set group all sph/rho {number(AL.rho0)}
set group all sph/e 293.15
pair_style sph/heatconduction
pair_coeff 1 1 8.8e-5 1.6e-6
fix integrate all sph/stationary
timestep 5e-10
run 0
run {{steps}}
"""
SMD = LATTICE + """
boundary sm sm p
atom_style smd
atom_modify map array
comm_modify vel yes
newton off
create_box 1 box
create_atoms 1 box
set group all volume $(0.4e-6^2)
set group all smd/mass/density """ + number(AL.rho0) + """
set group all diameter 1.6e-6
neighbor 0.08e-6 bin
neigh_modify every 1 delay 0 check yes
""" + PERTURB + """
{style}
fix int all {integrate}
timestep 5e-12
run 0
run {steps}
"""
# smd/tlsph in 2d stops with "Atoms have moved too far apart" as soon as any particle
# moves on this lattice (the MACHDYN strip example scaled to it runs only at rest), so it
# runs the lattice at rest: its cost per step does not depend on the motion
SMD_REST = SMD.replace(PERTURB, "\ngroup tlsph type 1\n")
# MACHDYN's own Al-like models: Young's modulus 73 GPa and nu 0.33 (tlsph), sound speed
# 5200 m/s (ulsph), linear plastic from the Johnson-Cook A of Al-paper
TLSPH = ("pair_style smd/tlsph\n"
         f"pair_coeff 1 1 *COMMON {number(AL.rho0)} 73e9 0.33 1.0 0.0 10.0 {number(AL.cv)} "
         f"*STRENGTH_LINEAR_PLASTIC {number(AL.johnson_cook.A)} 0 *EOS_LINEAR *END")
ULSPH = ("pair_style smd/ulsph *DENSITY_CONTINUITY *VELOCITY_GRADIENT *GRADIENT_CORRECTION\n"
         f"pair_coeff 1 1 *COMMON {number(AL.rho0)} 5200 1.0 {number(AL.cv)} 0 *EOS_LINEAR "
         f"*STRENGTH_LINEAR_PLASTIC {number(AL.shear_modulus)} {number(AL.johnson_cook.A)} 0 "
         "*END")
NEIGHS = re.compile(r"Ave neighs/atom = ([0-9.eE+-]+)")
MEMORY = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| (\S+) "
                    r"Mbytes")
RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")


def lattice_run(text: str, work: Path, nprocs: int, repeat: int):
    deck = work / "in.lattice"
    deck.write_text(text)
    best, neighs = None, None
    for _ in range(repeat):
        res = checked(run_lammps(deck, nprocs=nprocs, cwd=work), text)
        last = res.loops[-1]
        neighs = float(NEIGHS.findall(res.output)[-1])
        if best is None or last.seconds < best[0]:
            best = (last.seconds, last.steps, last.atoms)
    seconds, steps, atoms = best
    return {"seconds": seconds, "steps": steps, "atoms": atoms, "neighs": neighs,
            "rate": atoms * steps / seconds / nprocs}


def lattice_table(n: int, steps: int, repeat: int, work: Path):
    cases = [
        ("axisph heat only", axisph_heat(n, steps * 5)),
        ("sph/heatconduction (heat only)", SPH_HEAT.format(n=n, steps=steps * 5)),
        ("axisph mechanics only (Johnson-Cook, lambda = 0)", axisph_mech(n, steps, False)),
        ("axisph full (Johnson-Cook + conduction)", axisph_mech(n, steps, True)),
        ("smd/ulsph (MACHDYN, linear plastic)",
         SMD.format(n=n, steps=steps, style=ULSPH, integrate="smd/integrate_ulsph")),
        ("smd/tlsph (MACHDYN, linear plastic, lattice at rest)",
         SMD_REST.format(n=n, steps=max(steps // 5, 10), style=TLSPH,
                         integrate="smd/integrate_tlsph")),
    ]
    rows = []
    for name, text in cases:
        row = {"name": name}
        for nprocs in (1, 2):
            row[nprocs] = lattice_run(text, work, nprocs, repeat)
        rows.append(row)
        print(f"{name}: {row[1]['rate'] / 1e6:.3f} M/s/core (1 rank), "
              f"{row[2]['rate'] / 1e6:.3f} (2 ranks)", flush=True)
    return rows


def impact_scaling(level: int, work: Path):
    out = {}
    for nprocs in (1, 2):
        res = checked(run_lammps(IMPACT, dict(SHORT_IMPACT, level=level, dump="impact.dump"),
                                 nprocs=nprocs, cwd=work), "the impact")
        loops = res.loops
        seconds = res.loop_time
        steps = sum(loop.steps for loop in loops)
        atoms = loops[-1].atoms
        out[nprocs] = {"seconds": seconds, "steps": steps, "atoms": atoms,
                       "rate": atoms * steps / seconds / nprocs}
        print(f"impact level {level}, {nprocs} rank(s): {out[nprocs]['rate'] / 1e6:.3f} M/s/core",
              flush=True)
    out["efficiency"] = out[1]["seconds"] / (2.0 * out[2]["seconds"])
    return out


def level8(work: Path, nprocs: int = 2, repeat: int = 1):
    """A few steps of level 8 after contact: time per step (the best of ``repeat`` runs),
    memory (each rank under /usr/bin/time -v for its peak resident memory)."""
    runs = [_level8_once(work, nprocs) for _ in range(repeat)]
    return min(runs, key=lambda r: r["per_step"])


def _level8_once(work: Path, nprocs: int):
    res = run_lammps(IMPACT, {"level": 8, "tend": 0.05e-9, "tdump": 1e-9, "restart": 0,
                              "dump": "impact.dump"}, nprocs=nprocs, cwd=work,
                     wrapper=["/usr/bin/time", "-v"])
    checked(res, "level 8")
    last = res.loops[-1]
    memory = MEMORY.findall(res.output)
    rss = [int(kb) for kb in RSS.findall(res.output)]
    dts = thermo(res.output, ["f_sph[1]"])["f_sph[1]"]
    per_step = last.seconds / last.steps
    t0 = float(re.search(r"t0 (\S+)", res.output).group(1))
    dt = float(np.mean(dts[-5:]))
    est_steps = (t0 + 40e-9) / dt
    return {"atoms": last.atoms, "per_step": per_step, "dt": dt, "estimated_steps": est_steps,
            "estimated_wall": per_step * est_steps, "memory_rank_mb": float(memory[-1][1]),
            "peak_rss_mb": max(rss) / 1024.0 if rss else float("nan"),
            "nprocs": nprocs, "bytes_per_particle": float(memory[-1][0]) * nprocs * 2 ** 20
            / last.atoms}


def ladder():
    """The ladder runs (with conduction) found in the example's output folder; levels
    whose output is not here keep the rows saved in docs/data/performance.json."""
    saved_path = DATA / "performance.json"
    saved = json.loads(saved_path.read_text())["ladder"] if saved_path.exists() else []
    found = {r["level"]: {**r, "saved": True} for r in saved}
    for r in _ladder_outputs():
        found[r["level"]] = r
    return [found[k] for k in sorted(found)]


def _ladder_outputs():
    rows = []
    for path in sorted(LADDER.glob("M2-level[0-9]/key_numbers.json")):
        info = json.loads(path.read_text())
        if info.get("stopped"):
            continue    # a run that did not reach 40 ns (level 8: docs/data/level8-full-run.json)
        log = (path.parent / "log.txt").read_text()
        loops = parse_loops(log)
        steps = sum(loop.steps for loop in loops)
        seconds = sum(loop.seconds for loop in loops)
        # the first loop runs to the contact; the steps after it cost more as the particle
        # flattens and the neighbour lists grow
        growth = (loops[-1].seconds / loops[-1].steps) / (loops[0].seconds / loops[0].steps)
        rows.append({"level": info["level"], "n": info["n"], "wall": info["wall"], "steps": steps,
                     "seconds": seconds, "per_step": seconds / steps, "nprocs": info["nprocs"],
                     "growth": growth, "saved": False, "commit": info.get("commit", ""),
                     "resumed": bool(info.get("resumed")), "shares": timing_shares(log)})
    return rows


TIMING = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|.*\|\s*([0-9.]+)\s*$",
                    re.MULTILINE)


def timing_shares(log: str) -> dict:
    """Percent of the loop time per LAMMPS timer category in the last run of a log."""
    shares = {}
    for name, percent in TIMING.findall(log):
        shares[name] = float(percent)    # the later runs overwrite the earlier ones
    return shares


def growth_after_contact(rows):
    """Mean cost of a step after contact over a step before it, levels 5-7."""
    fine = [r["growth"] for r in rows if 5 <= r["level"] <= 7]
    return float(np.mean(fine)) if fine else 1.0


def plot_growth(rows, l8):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    n = np.array([r["n"] for r in rows], dtype=float)
    per = np.array([r["per_step"] for r in rows])
    axes[0].loglog(n, per, "o-", label="measured, 40 ns runs (2 ranks)")
    if l8:
        axes[0].loglog([l8["atoms"]], [l8["per_step"]], "s", label="level 8, first steps")
    axes[0].loglog(n, per[-1] * n / n[-1], "k--", lw=0.8, label="linear in n")
    axes[0].set_xlabel("particles")
    axes[0].set_ylabel("time per step (s)")
    axes[0].legend(fontsize=8)
    axes[0].grid(True, which="both", alpha=0.3)
    levels = [r["level"] for r in rows]
    axes[1].semilogy(levels, [r["wall"] for r in rows], "o-", label="measured")
    if l8 and not any(r["level"] == 8 for r in rows):
        axes[1].semilogy([8], [growth_after_contact(rows) * l8["estimated_wall"]], "s",
                         label="level 8, estimated")
    axes[1].set_xlabel("level")
    axes[1].set_ylabel("wall time of the 40 ns run (s)")
    axes[1].legend(fontsize=8)
    axes[1].grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    FIGURES.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURES / "perf_cost_growth.png", dpi=120)
    plt.close(fig)


def scaling_limits_path(level: int) -> Path:
    name = "scaling-limits.json" if level == 5 else f"scaling-limits-level{level}.json"
    return DATA / name


def median_efficiency(d: dict) -> float:
    """The parallel efficiency of the median lone and median 2-rank run of the repeats."""
    return float(np.median(d["runs"]["alone"]) / (2.0 * np.median(d["runs"]["ranks2"])))


def scaling_limits_lines(level: int) -> list:
    """What bench/scaling_limits.py found keeps 2 ranks below full efficiency."""
    path = scaling_limits_path(level)
    if not path.exists():
        return []
    d = json.loads(path.read_text())
    ranks2 = d["runs"]["ranks2"]
    text = (
        f"What the efficiency is made of at level {d['level']} ({d['atoms']} particles; "
        f"`{d['command']}`, a run of its own; best of the "
        f"repeats): level {d['level']} alone on 1 rank {d['alone']:.2f} s; two independent "
        f"1-rank runs at the same time {d['beside']:.2f} s each, so that a core running beside "
        f"another works at {d['machine']:.2f} of its lone speed, without any communication "
        f"or shared work (the two cores share memory bandwidth and caches); on 2 ranks "
        f"{d['ranks2']:.2f} s: efficiency {d['efficiency']:.2f} = {d['machine']:.2f} "
        f"(machine) x {d['rest']:.2f} (unequal work of the ranks, communication, waiting). "
        f"The 2-rank runs of the repeats took {min(ranks2):.1f} to {max(ranks2):.1f} s; "
        f"the median runs give {median_efficiency(d):.2f}.")
    earlier = path.with_name(path.stem + "-earlier.json")
    if earlier.exists():
        e = json.loads(earlier.read_text())
        text += (
            f" An earlier run of `{e['command']}` (kept as docs/data/{earlier.name}) gave "
            f"{e['efficiency']:.2f} (1 rank alone {min(e['runs']['alone']):.1f} s, 2 ranks "
            f"{min(e['runs']['ranks2']):.1f} to {max(e['runs']['ranks2']):.1f} s): on this "
            "shared machine the efficiency of one run of the script is known to about 0.1.")
    if "ranks2_time" in d:
        timed = d["runs"]["ranks2_time"]
        text += (
            f" With the balance weighted by each rank's measured time (`-var weight time`, "
            f"runs alternating with the others) 2 ranks took {min(timed):.1f} to "
            f"{max(timed):.1f} s: efficiency {d['efficiency_time']:.2f}; against the 2-rank "
            "run just before it in each repeat, "
            + ", ".join(f"{a / b:.2f}" for a, b in zip(ranks2, timed))
            + " times as fast.")
    if d.get("rank_work"):
        busy = [r["work_samples"] for r in d["rank_work"]]
        text += (
            f" Sampled rank by rank with perf (samples in the plugin, LAMMPS and libm: work, "
            f"not waiting), the ranks do {busy[0]} and {busy[1]} samples of work: the busier "
            f"rank sets the pace, a work balance of {d['work_balance']:.2f}"
            + (" (the recursive bisection splits the atoms evenly, not the work)"
               if d["work_balance"] < 0.97 else
               ": the rest is what a 2-rank run does beyond the lone run's work (the "
               "exchanges of ghost data within each step, the ghost atoms' per-atom updates, "
               "the waiting at each exchange)")
            + "; the functions whose samples differ most between the ranks (rank 0 / rank 1): "
            + "; ".join(f"{x['symbol']} {x['rank0']} / {x['rank1']}" for x in d["differences"])
            + f". For 90 % efficiency the rest would have to reach "
            f"{0.9 / d['machine']:.2f}.")
    return [text, ""]


def redesign_lines() -> list:
    """The timing of the sub-model redesign against the build before it: alternating
    rounds of the lattice decks (docs/data/compare-builds-redesign.json)."""
    path = DATA / "compare-builds-redesign.json"
    if not path.exists():
        return []
    c = json.loads(path.read_text())
    base, head = c["builds"]["base"], c["builds"]["redesign"]
    t = c["loop_seconds"]
    lines = [f"## The sub-model redesign ({head}) against the build before it ({base})", "",
             (f"{c['command']}; ratio = loop time of {base} / loop time of {head} within a "
              "round (above 1: the redesign is faster)."), "",
             "| lattice deck | rounds | median ratio | smallest ratio | largest ratio |",
             "|---|---|---|---|---|"]
    for scene, label in (("mech", "full physics"), ("heat", "heat only")):
        ratio = np.array(t[f"base {scene}"]) / np.array(t[f"{head[:4]} {scene}"])
        lines.append(f"| {label} | {len(ratio)} | {np.median(ratio):.3f} | {ratio.min():.3f} | "
                     f"{ratio.max():.3f} |")
    calls = c.get("callgrind_instructions", {})
    if calls:
        lines += ["", "Instructions (callgrind, heat-only lattice): " + "; ".join(
            f"{k}: {v:.4g}" for k, v in calls.items()) + "."]
    return lines + [""]


HISTORY = DOCS / "level8-runs.md"
# the level-8 runs of docs/data/level8-full-run.json, in the order they were made
HISTORY_RUNS = (
    (None, "from the start, the paper's model (no tensile cutoff)"),
    ("resumed_artstress", "resumed at step 5000 with the artificial stress 0.3"),
    ("resumed_pmin_constant", "resumed at step 5000, tensile cutoff -2 GPa held in the voids"),
    ("resumed_pmin", "resumed at step 5000, tensile cutoff with the separation law"),
    ("full_pmin_unsplit", "from the start, tensile cutoff, step into cavitation not split"),
    ("full_pmin", "from the start, tensile cutoff, step into cavitation split"),
)


def history_table(run: dict) -> list:
    """One row per level-8 run: its setting, build, the time it reached and how it ended."""
    rows = ["| run | commit | reached (ns after contact) | end |", "|---|---|---|---|"]

    def row(what, entry):
        reached = entry.get("time_after_contact_ns", entry.get("reached_ns", float("nan")))
        end = entry.get("stopped") or ("reached 40 ns" if reached >= 40.0 else
                                       entry.get("ended", "").split(":")[0])
        commit = str(entry.get("commit", "")).split(" ")[0]
        rows.append(f"| {what} | {commit} | {reached:.1f} | {end} |")

    for key, what in HISTORY_RUNS:
        entry = run if key is None else run.get(key)
        if entry:
            row(what, entry)
    for again in run.get("full_pmin_resumed", []):
        row(f"the last one resumed at step {again['first_step']} with {again['change']}", again)
    return rows


def write_history(run: dict) -> None:
    """docs/level8-runs.md: the runs of level 8 that led to the present defaults."""
    lines = [
        "# Level 8: the runs before the defaults",
        "",
        ("Each run of the paper's finest level (368 196 particles, 2 ranks) that stopped, or "
         "that needed a setting the deck's defaults now include. The run at the present "
         "defaults, which reaches 40 ns, is on [performance.md](performance.md); the key "
         "numbers on [results-impact.md](results-impact.md)."),
        "",
    ] + history_table(run) + [""]
    per_step = run["wall_s"] / (run["steps_to_contact"] + run["steps_after_contact"])
    steps40 = 40e-9 / run["time_step_s"]
    lines += [
        (f"The full run (`{run['command']}`, commit {run['commit']}, {run['date']}) "
         f"stopped after {run['wall_s'] / 60:.1f} minutes, at "
         f"{run['time_after_contact_ns']:.1f} ns after contact (step "
         f"{run['steps_after_contact']} after contact), on the density check: "
         f"'{run['stopped']}'. In the last dump before (20 ns) that atom is "
         f"{run['atom_at_20ns']}. Up to there a step cost {per_step:.3f} s on "
         f"average; the 40 ns (about {steps40:.0f} steps of {run['time_step_s']:.3g} s) "
         f"would take about {per_step * steps40 / 60:.0f} minutes at that cost. The "
         "jet is the one of the level-7 run (236 particles beyond the plate rim at 40 ns, "
         "docs/results-impact.md) and of the sphere on a rigid wall at 0.1 um "
         "(docs/verification-mechanics.md); at level 8 its tip thins until a particle "
         "separates."),
        "",
    ]
    if "resumed" in run:
        lines += [run["resumed"] + ": the density check caught a real instability of "
                  "the jet tip, not a state that a wider check would let pass. "
                  + run.get("resumed_qmin", "") + ".", ""]
    art = run.get("resumed_artstress")
    if art:
        lines += [
            (f"Resumed from the same restart file with the artificial stress "
             f"(`{art['command']}`, commit {art['commit']}): it passes the first stop "
             f"and reaches {art['time_after_contact_ns']:.1f} ns, steps "
             f"{art['first_step']} to {art['last_step']} in {art['wall_s'] / 60:.1f} "
             f"minutes ({art['wall_s'] / (art['last_step'] - art['first_step']):.3f} s "
             f"per step; {art['loop']}), where it stops: '{art['stopped']}'. "
             f"{art['note']}"),
            "",
        ]
        if "per_step_vector_s" in art:
            lines += [
                (f"The cost per step at level 8 from the same restart file, 2 ranks "
                 f"(`{art['per_step_command']}`, commit {art['per_step_commit']}): "
                 f"{art['per_step_vector_s']:.3f} s with the artificial stress in the "
                 f"branch-free loop, {art['per_step_plain_s']:.3f} s without it."),
                "",
            ]
    for key in ("resumed_pmin_constant", "resumed_pmin"):
        cut = run.get(key)
        if cut:
            lines += [
                (f"Resumed from the same restart file with the tensile cutoff "
                 f"(`{cut['command']}`, commit {cut['commit']}; {cut['model']}): steps "
                 f"{cut['first_step']} to {cut['last_step']}, "
                 f"{cut['time_after_contact_ns']:.1f} ns after contact: {cut['ended']}. "
                 f"{cut['note']}"),
                "",
            ]
    first, whole = run.get("full_pmin_unsplit"), run.get("full_pmin")
    if first:
        lines += [
            (f"Run from the start with the tensile cutoff (`{first['command']}`, commit "
             f"{first['commit']}): stopped after {first['wall_s'] / 60:.1f} minutes at "
             f"step {first['stopped_step']}, {first['time_after_contact_ns']:.2f} ns "
             f"after contact: '{first['stopped']}'. {first['note']}"),
            "",
        ]
    if whole:
        lines += [
            (f"Run from the start with the step into cavitation split "
             f"(`{whole['command']}`, commit {whole['commit']}; wall time by "
             f"/usr/bin/time): {whole['ended']}. {whole['note']}"),
            "",
        ]
    for again in run.get("full_pmin_resumed", []):
        lines += [
            (f"Resumed from that run's restart file at step {again['first_step']} with "
             f"{again['change']} (`{again['command']}`, commit {again['commit']}): "
             f"{again['ended']}"),
            "",
        ]
    lines += [("Written by `python bench/performance.py` (or `--from-json`) from "
               "docs/data/level8-full-run.json."), ""]
    HISTORY.write_text("\n".join(lines))


def defaults_run_lines(now) -> list:
    """The level-8 run at the deck's defaults: from the start, and its resumed part."""
    if not now:
        return []
    lines = [(f"Run from the start at the deck's defaults (`{now['command']}`, commit "
              f"{now['commit']}): {now['ended']}. {now['note']}")]
    again = now.get("resumed")
    if again:
        lines[0] += (f" Resumed from its restart file at step {again['first_step']} "
                     f"(`{again['command']}`, commit {again['commit']}): {again['ended']}")
    return lines + [""]


def level8_wall(rows) -> tuple:
    """Wall time of level 8 to 40 ns at the deck's defaults and how it was obtained: the
    run from the start and its resumed part, or the ladder's level-8 row."""
    full = DATA / "level8-full-run.json"
    now = json.loads(full.read_text()).get("full_defaults", {}) if full.exists() else {}
    again = now.get("resumed", {})
    if again.get("reached_ns", 0.0) >= 40.0:
        return (now["wall_to_restart_s"] + again["wall_s"],
                (f"from the start to step {again['first_step']} "
                 f"({now['wall_to_restart_s'] / 60:.0f} min, commit {now['commit']}), resumed "
                 f"from its restart file there to 40 ns ({again['wall_s'] / 60:.0f} min, "
                 f"commit {again['commit']})"),
                f"`{now['command']}`, then the same with `--resume a`")
    measured8 = next((r for r in rows if r["level"] == 8), None)
    if measured8:
        return measured8["wall"], "one run from the start", measured8.get("commit", "")
    return float("nan"), "no run at the defaults reached 40 ns", ""


def performance_goals(bench, lattice, s, l8, rows) -> list:
    """The goal table: goal, measured value, its share of the goal (1 or more: met), the
    command that measured it."""
    ul = next(r for r in lattice if r["name"].startswith("smd/ulsph"))
    heat_peer = next(r for r in lattice if r["name"].startswith("sph/heat"))
    full = next(r for r in lattice if r["name"].startswith("axisph full"))
    mech = next(r for r in lattice if r["name"].startswith("axisph mechanics"))
    heat = next(r for r in lattice if r["name"].startswith("axisph heat"))
    coarse = [r for r in rows if r["level"] <= 7]
    ladder_wall = sum(r["wall"] for r in coarse)
    l8_wall, l8_how, l8_command = level8_wall(rows)
    level6_path = scaling_limits_path(6)
    level6 = json.loads(level6_path.read_text()) if level6_path.exists() else None
    this = f"`{bench}`"
    goals = [
        ("full physics >= 2.0 M particle-steps/s/core (impact level 5, 1 rank)",
         f"{s[1]['rate'] / 1e6:.2f} M", s[1]["rate"] / 2e6, this),
        ("full physics >= 3 x smd/ulsph (lattice, 1 rank)",
         f"{full[1]['rate'] / ul[1]['rate']:.2f} x", full[1]["rate"] / ul[1]["rate"] / 3.0, this),
        ("heat only >= 3 x sph/heatconduction (lattice, 1 rank)",
         f"{heat[1]['rate'] / heat_peer[1]['rate']:.2f} x",
         heat[1]["rate"] / heat_peer[1]["rate"] / 3.0, this),
        ("mechanics only >= 1.2 x the full rate (lattice, 1 rank)",
         f"{mech[1]['rate'] / full[1]['rate']:.2f} x", mech[1]["rate"] / full[1]["rate"] / 1.2,
         this),
    ]
    if level6:
        goals.append((
            "2 ranks >= 0.90 parallel efficiency (impact level 6)",
            (f"{level6['efficiency']:.2f} (best of {len(level6['runs']['alone'])}; median "
             f"{median_efficiency(level6):.2f}; the machine's two-busy-core factor "
             f"{level6['machine']:.2f})"), level6["efficiency"] / 0.9, f"`{level6['command']}`"))
    goals.append(("2 ranks >= 0.90 parallel efficiency (impact level 5)",
                  f"{s['efficiency']:.2f}", s["efficiency"] / 0.9, this))
    if l8:
        goals.append(("memory <= 1.5 kB per particle (level 8)",
                      (f"{l8['bytes_per_particle']:.0f} bytes (largest process "
                       f"{l8['peak_rss_mb']:.0f} MB resident)"),
                      1536.0 / l8["bytes_per_particle"], this))
    goals += [
        ("level 8 to 40 ns at the defaults in < 30 min (2 ranks, a full run)",
         f"{l8_wall / 60:.0f} min: {l8_how}", 1800.0 / l8_wall, l8_command),
        ("the ladder 1-8 with conduction in < 60 min",
         (f"{(ladder_wall + l8_wall) / 60:.0f} min (levels 1-{coarse[-1]['level']}: "
          f"{ladder_wall / 60:.0f} min)"), 3600.0 / (ladder_wall + l8_wall),
         "`python bench/impact_ladder.py` (table below)"),
    ]
    lines = ["| goal | measured | share of the goal | | command |", "|---|---|---|---|---|"]
    for goal, measured, share, command in goals:
        lines.append(f"| {goal} | {measured} | {share:.2f} | {'met' if share >= 1.0 else 'missed'}"
                     f" | {command} |")
    return lines + ["", ("Share of the goal: the measured value over the goal (the goal over "
                         "the measured value for times and memory); 1 or more meets it.")]


def step_growth_lines(level: int = 8) -> list:
    """Where a step's cost grows from just after contact to late in the run
    (docs/data/step-cost-growth-level<L>.json of bench/step_cost_growth.py)."""
    path = DATA / f"step-cost-growth-level{level}.json"
    if not path.exists():
        return []
    d = json.loads(path.read_text())
    early, late = d["early"], d["late"]

    def per_step(run, name):
        return run["timers_last_s"].get(name, 0.0) / run["last_steps"]

    def work(run):
        return [sum(r.values()) / d["rate_hz"] for r in run["samples_per_step"]]

    lines = [
        f"### Why a level-{level} step costs more late in the run",
        "",
        (f"`{d['command']}` (commit {d['commit']}; early: the first steps from the start, "
         "late: steps resumed from the restart file; both on 2 ranks, perf samples of each "
         "rank in the plugin, LAMMPS and libm):"),
        "",
        "| | early | late | late / early |",
        "|---|---|---|---|",
    ]
    rows = [("time per step of the last run (s)", early["per_step_last_s"],
             late["per_step_last_s"])]
    rows += [(f"{name} per step (s)", per_step(early, name), per_step(late, name))
             for name in ("Pair", "Neigh", "Comm", "Modify")]
    rows += [("atoms", early["atoms"], late["atoms"]),
             ("neighbours per atom (half list)", early["neighbours_per_atom"],
              late["neighbours_per_atom"]),
             ("neighbour-list builds per step", early["builds_per_step"],
              late["builds_per_step"])]
    for name in ("Nghost", "Neighs"):
        if name in early["per_rank_ave_max_min"] and name in late["per_rank_ave_max_min"]:
            rows.append((f"{name} per rank, largest / average",
                         early["per_rank_ave_max_min"][name][1]
                         / early["per_rank_ave_max_min"][name][0],
                         late["per_rank_ave_max_min"][name][1]
                         / late["per_rank_ave_max_min"][name][0]))
    we, wl = work(early), work(late)
    rows += [("work per step, rank 0 / rank 1 (s)", f"{we[0]:.3f} / {we[1]:.3f}",
              f"{wl[0]:.3f} / {wl[1]:.3f}")]
    for label, a, b in rows:
        if isinstance(a, str):
            lines.append(f"| {label} | {a} | {b} | |")
        else:
            lines.append(f"| {label} | {a:.4g} | {b:.4g} | {b / a:.2f} |" if a else
                         f"| {label} | {a:.4g} | {b:.4g} | |")
    def seconds(run, *parts):
        """Samples per step in functions whose name holds one of ``parts``, as seconds per
        step of one rank."""
        return sum(v for r in run["samples_per_step"] for k, v in r.items()
                   if any(part in k for part in parts)) / d["rate_hz"] / 2.0

    builds = ("NPairBin", "PackedPairs::build")
    loops = ("weight_pairs", "own_body_forces", "Conduction::", "contact_forces")
    fast = d.get("fast_particles", [])
    flying = max(fast, key=lambda f: f["above_2000"]) if fast else None
    times = ", ".join(f"{f['time_ns']:.0f}" for f in fast
                      if flying and f["above_2000"] == flying["above_2000"])
    lines += ["", (
        f"A late step costs {late['per_step_last_s'] / early['per_step_last_s']:.2f} times an "
        f"early one. The neighbour lists are rebuilt {late['builds_per_step']:.2f} times per "
        f"step late against {early['builds_per_step']:.2f} early: a list lasts until some "
        f"particle has moved half the skin, which takes one step at "
        f"{d['half_skin_speed_m_s']:.0f} m/s"
        + (f"; at {times} ns "
           f"{flying['above_2000']} particles fly faster than 2000 m/s (the fastest at "
           f"{max(f['largest_m_s'] for f in fast):.0f} m/s, {flying['above_half_skin']} "
           "above the half-skin speed): fragments thrown off the jet, flying free at constant "
           "speed until they leave the box" if flying else "")
        + f". The list builds (neighbour bins and the packed pair list) take "
        f"{seconds(late, *builds):.3f} s of a late step on each rank against "
        f"{seconds(early, *builds):.3f} s early. The pair loops take "
        f"{seconds(late, *loops):.3f} s against {seconds(early, *loops):.3f} s: the "
        f"neighbours per atom grow from {early['neighbours_per_atom']:.1f} to "
        f"{late['neighbours_per_atom']:.1f}, because particles that move outwards pack "
        "closer in the (r, z) plane (a ring's area there is m / (rho r)) while the support "
        "stays 2h. The ranks hold the same number of atoms (recursive bisection by atoms) "
        f"but not the same work late ({wl[0]:.3f} and {wl[1]:.3f} s per step): the step "
        "waits for the busier one.")]
    lines += ["", ("The functions whose samples per step grew most (CPU seconds per step of "
                   "the two ranks together):"), "",
              "| function | early (s per step) | late (s per step) |", "|---|---|---|"]
    for r in d["growth"][:8]:
        lines.append(f"| {r['symbol']} | {r['early'] / d['rate_hz']:.4f} | "
                     f"{r['late'] / d['rate_hz']:.4f} |")
    return lines + [""]


def write_doc(args, lattice, scaling, l8, rows):
    ul = next(r for r in lattice if r["name"].startswith("smd/ulsph"))
    heat_peer = next(r for r in lattice if r["name"].startswith("sph/heat"))
    bench = (f"python bench/performance.py --n {args.n} --steps {args.steps} --level "
             f"{args.level} --repeat {args.repeat}")
    lines = [
        (f"The lattice and impact rows below are one run of `{bench}` on this 2-core machine; "
         "throughput is particle-steps per second per core, best of "
         f"{args.repeat} repeats."),
        "",
        f"## Lattice scene ({args.n} x {args.n} particles, support radius 4 spacings)",
        "",
        ("| style | neighbours/atom | 1 rank (M/s/core) | 2 ranks (M/s/core) | parallel efficiency "
         "| vs smd/ulsph | vs sph/heatconduction |"),
        "|---|---|---|---|---|---|---|",
    ]
    for r in lattice:
        eff = r[2]["rate"] / r[1]["rate"]
        lines.append(
            f"| {r['name']} | {r[1]['neighs']:.1f} | {r[1]['rate'] / 1e6:.3f} | "
            f"{r[2]['rate'] / 1e6:.3f} | {eff:.2f} | {r[1]['rate'] / ul[1]['rate']:.2f} | "
            f"{r[1]['rate'] / heat_peer[1]['rate']:.2f} |")
    s = scaling
    lines += [
        "",
        ("MACHDYN runs with newton off (its requirement); its kernel diameter is set so that "
         "the neighbour count per atom is the same as ours. smd/tlsph runs the lattice at rest: "
         "with any initial velocity it stops in its first steps with 'Atoms have moved too far "
         "apart' (also the MACHDYN strip-pull example scaled to this lattice), and its cost per "
         "step does not depend on the motion; it runs a fifth of the steps of the others."),
        "",
        (f"## Cold-spray impact, level {args.level} (full physics with contact, 2 ns after "
         "contact)"),
        "",
        "| ranks | particles | steps | loop time (s) | M particle-steps/s/core |",
        "|---|---|---|---|---|",
        (f"| 1 | {s[1]['atoms']} | {s[1]['steps']} | {s[1]['seconds']:.1f} | "
         f"{s[1]['rate'] / 1e6:.3f} |"),
        (f"| 2 | {s[2]['atoms']} | {s[2]['steps']} | {s[2]['seconds']:.1f} | "
         f"{s[2]['rate'] / 1e6:.3f} |"),
        "",
        f"Parallel efficiency on 2 ranks: {s['efficiency']:.2f}.",
        "",
    ]
    lines += scaling_limits_lines(5) + scaling_limits_lines(6)
    measured8 = next((r for r in rows if r["level"] == 8), None)
    growth = growth_after_contact(rows)
    if l8:
        lines += [
            "## Level 8 (the paper's finest, 368 178 particles in the paper)",
            "",
            (f"{l8['atoms']} particles on {l8['nprocs']} ranks: {l8['per_step']:.3f} s per step "
             f"in the first steps (this run), time step {l8['dt']:.3g} s, so the 40 ns run "
             f"takes about {l8['estimated_steps']:.0f} steps: {l8['estimated_wall'] / 60:.0f} "
             "minutes at the first steps' cost (the levels 5-7 grow to "
             f"{growth:.2f} times that cost after contact; level 8 more, the run below)."),
            "",
        ]
        full = DATA / "level8-full-run.json"
        run = json.loads(full.read_text()) if full.exists() else {}
        lines += defaults_run_lines(run.get("full_defaults"))
        lines += step_growth_lines()
        if run:
            write_history(run)
            lines += [("The runs before these defaults, each stopped or changed by a setting "
                       "the defaults have since taken over: [level8-runs.md](level8-runs.md)."),
                      ""]
        if measured8 and not run.get("full_defaults"):
            lines += [
                ("The full run (`python examples/cold-spray-al-ti/run.py --level 8 --np 2`, "
                 f"{'an earlier build' if measured8['saved'] else 'the build measured here'}): "
                 f"{measured8['steps']} steps in {measured8['wall'] / 60:.1f} minutes "
                 f"({1e3 * measured8['per_step']:.0f} ms per step on average)."),
                "",
            ]
        lines += [
            (f"Memory: LAMMPS counts {l8['bytes_per_particle']:.0f} bytes per particle "
             f"({l8['bytes_per_particle'] * l8['atoms'] / l8['nprocs'] / 2 ** 20:.0f} MB per "
             f"rank on average, {l8['memory_rank_mb']:.0f} MB on the largest rank); the "
             f"largest process peaked at {l8['peak_rss_mb']:.0f} MB resident: far below the "
             "24 GB here."),
            "",
        ]
    goal_lines = performance_goals(bench, lattice, s, l8, rows)
    lines += [
        "",
        ("Contact costs a single body nothing by construction: the strain rates of pairs of "
         "one body are summed with the kernel sums, and the contact pairs (recorded while the "
         "kernel sums run) have passes of their own, skipped when no two types are in contact."),
        "",
        ("How the pair loops are built: three passes over the half neighbour list per step "
         "(kernel sums with the moment matrices and velocity gradients; conduction; momentum), "
         "each an `omp simd` loop over the neighbours of one atom (no threads), written "
         "without branches (a listed pair beyond the support has a zero kernel, a pair with "
         "another body a zero gradient in the momentum pass), the reductions of atom i in "
         "locals and the partner's sums scattered by index, so that a compiler can vectorise "
         "it on a target with scatter stores (AVX-512). Atoms within the support of the axis, "
         "whose pairs have mirror images, take their pairs one by one (and every atom with "
         "`loop scalar`, the reference the branch-free loop is tested against); the contact "
         "pairs go through their own loop. The kernel derivative of each listed pair is "
         "cached by the first pass for the other two. On this machine (AVX2; GCC 12.2 with "
         "-march=native) the loops are not vectorised: GCC reports 'unsupported emulated "
         "scatter' for the partner's sums (AVX2 gathers but does not scatter), and the "
         "disassembly of the momentum and kernel-sum loops has scalar arithmetic only (4 to 9 "
         "of about 400 instructions on 256-bit registers; the same in the build of 297001d "
         "of the comparison below: its speed-up came from the branch-free loops, not from "
         "vectors). Tried and not kept: each loop split into a vector loop "
         "that writes one atom's pair terms to a buffer and a scalar loop that scatters them, "
         "compiled with -fno-trapping-math (so that the selects are if-converted) and the "
         "artificial stress's power without selects: the loops vectorise (emulated gathers, "
         "or hardware gathers with -mtune-ctrl=use_gather_4parts,use_gather), and the level-5 "
         "impact (2 ns after contact, 1 rank, 4 rounds alternating with the unsplit build) "
         "took 33.7, 32.4, 32.6, 35.6 s against 35.6, 37.6, 32.9, 30.5 s: no gain beyond the "
         "spread of repeats (the same binary took 30.5 to 47.6 s within 20 minutes on this "
         "shared machine). The loops wait on their 20 to 30 gathered values per pair and the "
         "scatters, not on arithmetic. On an AVX-512 machine of the same kind (AMD EPYC, GCC "
         "12.2, -march=native) the conduction loop and the momentum loop without the "
         "artificial stress vectorise with hardware gathers and scatters (zmm registers in the "
         "disassembly); a branch-free power of the artificial stress that lets the default "
         "momentum loop vectorise too gave the level-4 impact (2 ns after contact, 1 rank, 2 "
         "rounds alternating) 7.92 and 7.53 s against 7.44 and 8.18 s: no gain there either. "
         "Profile of the level-5 impact on 1 rank (6a5ad78; "
         "`perf record -F 999 lmp -in examples/cold-spray-al-ti/in.impact -var level 5 -var "
         "tend 2e-9 -var tdump 2e-9`, `perf report --sort symbol`): momentum pass 31 % "
         "(own-body loop 30 %), kernel-sum pass 25 %, conduction pass 7 %, the cavitation "
         "density of the tensile cutoff (a square root, taken several times per atom and step) "
         "6 %, neighbour-list builds and the packed pair list 6 %, the per-atom updates "
         "(pressure, Jaumann rate and return map, Johnson-Cook, time step) together about "
         "10 %."),
        "",
    ]
    lines += [
        ("Not built: an /omp variant (the half-list loops scatter into both atoms of a pair; "
         "threads would need per-thread force arrays or a full list, and 2 MPI ranks already "
         "share this machine's 2 cores). The plugin is compiled for the build machine's CPU "
         "(-march=native, CMake option AXISPH_NATIVE). The parallel efficiency varies between "
         "runs of this script by about 0.1 on this machine, single timings by up to 30 %: the "
         "throughputs are the best of the repeats."),
        "",
    ]
    for compare in sorted(DATA.glob("compare-builds*.json")):
        c = json.loads(compare.read_text())
        if "rows" not in c:
            continue    # alternating-round timings of another layout (developer guide)
        ranks = c.get("ranks", 1)
        lines += [
            f"## This build against {c['base']}: {COMPARE_TITLES.get(c['base'], '')}",
            "",
            (f"`{c['command']}` (the working tree at {c['head']} against {c['base']}, runs "
             f"alternating between the two builds, best of {c['repeat']}, {ranks} "
             f"rank{'s' if ranks > 1 else ''}):"),
            "",
            f"| scene | loop time {c['base']} (s) | loop time {c['head']} (s) | speed-up |",
            "|---|---|---|---|",
        ]
        lines += [f"| {r['scene']} | {r['base']:.3f} | {r['head']:.3f} | "
                  f"{r['base'] / r['head']:.2f} |" for r in c["rows"]]
        lines += ["", COMPARE_NOTES.get((c["base"], ranks), ""), ""]
    lines += redesign_lines()
    lines += [
        "## Cost growth over the ladder",
        "",
        "| level | particles | ranks | steps | loop time (s) | time per step (ms) | build |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['level']} | {r['n']} | {r.get('nprocs', 2)} | {r['steps']}"
                     + (" (resumed part)" if r.get("resumed") else "")
                     + f" | {r['seconds']:.0f} | {1e3 * r['per_step']:.1f} | "
                     f"{r.get('commit') or 'earlier, before the branch-free loops'} |")
    lines += [
        "",
        "(The 40 ns runs of `python examples/cold-spray-al-ti/run.py --level L --np N` "
        "(bench/impact_ladder.py runs them all), with conduction; a resumed run's log holds "
        "the part after its restart file, its wall time in the goal table both parts; runs "
        "that shared the machine with others (the ladder's levels 1-5 beside a level-7 run, "
        "docs/impact-ladder.md) took 1.2 to 1.4 times their time alone"
        + ("; rows without a commit are kept from docs/data/performance.json: they were "
           "measured with builds before the branch-free pair loops and are as measured then"
           if any(not r.get("commit") for r in rows) else "")
        + ("; the level-7 run shared the machine with other jobs for part of its 51 "
           "minutes, which raises its time per step" if any(
               r["level"] == 7 and not r.get("commit") for r in rows) else "") + ".)",
        "",
    ]
    timed = [r for r in rows if r.get("shares")]
    if timed:
        r = max(timed, key=lambda r: r["level"])
        sh = r["shares"]
        lines += [
            (f"Where the time goes, level {r['level']} on {r['nprocs']} ranks (LAMMPS's timing "
             f"breakdown of that run): Pair {sh.get('Pair', 0):.1f} % (the pair passes: "
             f"kernel sums, strain rates, conduction, momentum), Modify "
             f"{sh.get('Modify', 0):.1f} % (fix axisph: the state update, checks and time "
             f"step), Neigh "
             f"{sh.get('Neigh', 0):.1f} %, Comm {sh.get('Comm', 0):.1f} %, Output "
             f"{sh.get('Output', 0):.1f} %, Other {sh.get('Other', 0):.1f} %: communication "
             "is not what keeps the parallel efficiency below 1."),
            "",
        ]
    lines += [
        "![cost growth](figures/perf_cost_growth.png)",
        "",
    ]
    DOC.write_text("\n".join(["# Performance", ""] + goal_lines + [""] + lines))


# what each saved comparison of two builds (docs/data/compare-builds*.json) measured
COMPARE_TITLES = {
    "a52f3fa": "the build before the artificial stress's work over the kick",
    "3707695": "the build before the stored pair factor of the artificial stress",
    "5a0e9de": "the build before the branch-free pair loops",
    "a555195": "the build before the branch-free artificial stress and the smaller reverse "
               "communication",
}
COMPARE_NOTES = {
    ("a52f3fa", 1): (
        "The artificial stress's force kept per atom (two more sums per pair in the momentum "
        "loop, four more columns in its reverse communication) for its work over the kick: "
        "the default impact runs 0.97 times as fast in this run, 0.93 and 0.86 in two "
        "earlier ones of the same command, within this machine's spread (the unchanged "
        "heat-only scene moved by 0.73 to 1.01 in them)."),
    ("3707695", 1): (
        "The stored pair factor of the artificial stress (the momentum loop no longer "
        "evaluates the kernel again) changes the default impact by 1.03, within the spread "
        "of this machine: the scenes whose code did not change moved by 0.80 to 1.09 in the "
        "same run (other jobs shared the machine). No gain is measurable at this size."),
    ("a555195", 2): (
        "The smaller reverse communication (3 or 5 of the 9 momentum columns instead of 9) "
        "changes nothing measurable on 2 ranks (impact 1.01); with the artificial stress in "
        "the branch-free loop the impact with artstress 0.3 runs 1.37 times faster; the "
        "lattice ratios (0.95 full physics, 1.30 heat only) are the machine's noise: their "
        "code paths did not change."),
    ("5a0e9de", 1): (
        "The heat-only scene does not move, so its steps reuse stored pair weights "
        "(unchanged). At level 8 on 2 ranks the first steps cost 0.200 s against 0.218 s "
        "with the earlier build (this page's earlier run, in the history of "
        "docs/data/performance.json): a problem of that size waits on memory more than "
        "on the arithmetic the branch-free loops save."),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200)
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--level", type=int, default=5)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--no-level8", action="store_true")
    parser.add_argument("--from-json", action="store_true",
                        help="rewrite the page from docs/data/performance.json, do not run")
    args = parser.parse_args()
    if args.from_json:
        saved = json.loads((DATA / "performance.json").read_text())
        args.n, args.steps, args.level, args.repeat = (saved["args"][k] for k in
                                                       ("n", "steps", "level", "repeat"))
        lattice = [{**r, 1: r["1"], 2: r["2"]} for r in saved["lattice"]]
        scaling = {**saved["scaling"], 1: saved["scaling"]["1"], 2: saved["scaling"]["2"]}
        rows = ladder()
        plot_growth(rows, saved["level8"])
        write_doc(args, lattice, scaling, saved["level8"], rows)
        # the ladder rows found in the output folder are kept for later rewrites
        saved["ladder"] = rows
        (DATA / "performance.json").write_text(
            json.dumps(saved, indent=1, default=str))
        print(f"wrote {DOC}")
        return
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        lattice = lattice_table(args.n, args.steps, args.repeat, work)
        scaling = impact_scaling(args.level, work)
        l8 = None if args.no_level8 else level8(work, repeat=args.repeat)
    rows = ladder()
    # the measurements first: a page that fails to render can be rewritten with --from-json
    DATA.mkdir(parents=True, exist_ok=True)
    (DATA / "performance.json").write_text(json.dumps(
        {"args": {"n": args.n, "steps": args.steps, "level": args.level, "repeat": args.repeat},
         "lattice": lattice, "scaling": scaling, "level8": l8, "ladder": rows}, indent=1,
        default=str))
    plot_growth(rows, l8)
    write_doc(args, lattice, scaling, l8, rows)
    print(f"wrote {DOC}")


if __name__ == "__main__":
    main()
