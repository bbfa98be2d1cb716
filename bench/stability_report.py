"""Assemble docs/stability.md from the results of the stability studies.

Reads docs/data/stability_map.json (bench/stability_map.py),
docs/data/axis_stagnation.json (bench/axis_stagnation.py),
docs/data/axis_heat.json, axis_heat_variants.json and axis_heat_variants_undamped.json
(bench/axis_heat.py),
docs/data/stiff_conduction.json (bench/stiff_conduction.py) and
docs/data/tensile.json (bench/tensile_study.py); counts the bad-input cases of
tests/test_errors.py.

    python bench/stability_report.py
"""

from __future__ import annotations

import argparse
import json
import re
import sys

from common import DATA, DOCS, ROOT

DOC = DOCS / "stability.md"


def load(name):
    path = DATA / name
    return json.loads(path.read_text()) if path.exists() else None


def fmt(x, spec=".3g"):
    return "-" if x is None else format(x, spec)


def map_section(data):
    if data is None:
        return ["(run `python bench/stability_map.py`)", ""]
    lines = [
        (f"Produced by `{data['command']}`: examples/stability-map/in.map, one parameter at a "
         "time around the paper's scene (Al on Ti, 550 m/s, 20 um, kappa1 = 0.3, kappa2 = 0.1), "
         f"level {data['level']}, 1 rank per run, the plate on a rigid frictionless base "
         "(fix axisph/wall), to 40 ns after contact (scaled with the "
         "diameter). 'Energy error' is fix axisph's energy drift over the run (kinetic, "
         "internal and contact energy against the work of other forces, the fragments "
         "removed on leaving the box included) relative to the kinetic energy at contact; 'embedded' the largest share of an atom's "
         "kernel sum that comes from the other body (about 0.5 at an interface, 1 inside); signs "
         "of trouble are listed in the order they appeared."),
        "",
        ("| pair | v (m/s) | D (um) | kappa1 | kappa2 | contact stiffness | contact damping | "
         "ringarea | result | reached (ns) | energy error | hottest (K) / T_m | embedded | "
         "wall (s) | first signs of trouble |"),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in data["runs"]:
        lines.append(
            f"| {r['pair']} | {r['v']:g} | {r['diameter'] * 1e6:g} | {r['kappa1']:g} | "
            f"{r['kappa2']:g} | {r.get('cstiff', 1.0):g} | {r.get('cdamp', 0.0):g} | "
            f"{r.get('ringarea', 0.0):g} | {r['status']} | "
            f"{fmt(r.get('t_end_ns'), '.1f')} | "
            f"{fmt(r.get('energy_error'), '+.4f')} | {fmt(r.get('tmax_K'), '.0f')} / "
            f"{fmt(r.get('tmax_over_tm'), '.2f')} | {fmt(r.get('embedded_max'), '.2f')} | "
            f"{r['wall']:.0f} | {r['trouble']} |")
    runs = data["runs"]
    done = [r for r in runs if r["status"] == "completed"]
    stopped = [r for r in runs if r["status"] != "completed"]
    dens = [r for r in stopped if "density" in (r.get("error") or "")]
    k1 = sorted(r["kappa1"] for r in done if r["pair"] == "AlTi" and r["v"] == 550.0
                and r["diameter"] == 20e-6)
    why = "; ".join(f"{r['pair']} {r['v']:g} m/s {r['diameter'] * 1e6:g} um kappa1 "
                    f"{r['kappa1']:g} kappa2 {r['kappa2']:g} stiffness {r.get('cstiff', 1.0):g}: "
                    f"{(r.get('error') or '').split('Fix axisph:')[-1].split('(src/')[0].strip()}"
                    for r in stopped)
    lines += [
        "",
        (f"Findings: {len(done)} of {len(runs)} runs reach the end. Explicit steps are stable up "
         f"to kappa1 = {max(k1):g} here (the default 0.3 leaves a margin); above it the density "
         "check stops the run, naming the atom "
         f"({len([r for r in dens if r['kappa1'] > max(k1)])} run(s)). kappa2 up to 0.4 is "
         "stable in this scene because the acoustic limit is far below the conduction limit "
         "at this size (the conduction check of the heat-only scenes still applies)."
         + (f" The runs that stop, with their messages: {why}." if stopped else "")
         + stiffer_remark(runs) + through_remark(runs)),
    ]
    lines += ["", "![stability map](figures/stability_map.png)", ""]
    return lines


def axis_section(data):
    """The particle's axis column at the centre of the impact (bench/axis_stagnation.py)."""
    if data is None:
        return ["(run `python bench/axis_stagnation.py`)", ""]
    lines = [
        (f"Produced by `{data['command']}`: examples/stability-map/in.map (Al on Ti, level "
         f"{data['level']}, the map's defaults), each speed to 5 ns after contact or its stop; "
         "the Al particles of the axis column at the interface (r < 1 um, within 1 um of the "
         "lowest Al particle there), frame by frame every 0.5 ns. The particle starts at "
         "473 K; the paper's Al melts at 903 K."),
        "",
        ("| v (m/s) | contact damping | pair style | stopped (ns) | T median (K) | T max (K) | "
         "spread of v_z (m/s) | fastest inward v_r (m/s) | smallest r (um) |"),
        "|---|---|---|---|---|---|---|---|---|",
    ]
    def span(rows, key):
        values = [row[key] for row in rows]
        return f"{min(values):.0f}-{max(values):.0f}"

    for r in data["runs"]:
        rows = r["rows"]
        lines.append(
            f"| {r['v']:g} | {r.get('damping', 0.0):g} | {r.get('variant', 'default')} | "
            f"{fmt(r['stopped_ns'], '.2f')} | "
            f"{span(rows, 'T_median_K')} | "
            f"{span(rows, 'T_max_K')} | {span(rows, 'vz_spread_m_s')} | "
            f"{min(row['vr_min_m_s'] for row in rows):.0f} | "
            f"{min(row['r_min_um'] for row in rows):.3f} |")
    plain = [r for r in data["runs"] if not r.get("damping")]
    slow = min(plain, key=lambda r: r["v"])
    fast = [r for r in plain if r["stopped_ns"] is not None]
    lines += [
        "",
        (f"Findings: at {slow['v']:g} m/s the column stays below "
         f"{max(row['T_max_K'] for row in slow['rows']):.0f} K and its axial velocities "
         f"scatter by at most {max(row['vz_spread_m_s'] for row in slow['rows']):.0f} m/s. "
         + " ".join(
             f"At {r['v']:g} m/s its median temperature is "
             f"{min(row['T_median_K'] for row in r['rows']):.0f}-"
             f"{max(row['T_median_K'] for row in r['rows']):.0f} K from the first frame on, "
             f"its axial velocities scatter by up to "
             f"{max(row['vz_spread_m_s'] for row in r['rows']):.0f} m/s and particles move "
             f"towards the axis at up to {-min(row['vr_min_m_s'] for row in r['rows']):.0f} "
             f"m/s, until the run stops at {r['stopped_ns']:.2f} ns."
             for r in fast)
         + " The Al at the centre of the impact, near its melting point and with little "
         "strength left, loses its lattice order next to the axis from the first nanosecond: "
         "its rings converge on the axis and pass into the Ti there (the stop of the map). "
         "A stiffer contact (above) holds the bodies apart longer." + damped_column(data)),
        "",
    ]
    variants = data.get("variants") or []
    if variants:
        lines += [
            ("The same two speeds to 40 ns with other settings of pair_style axisph "
             "(`--variants`): 'embedded' is the largest share of an atom's kernel sum from "
             "the other body during the run (the embed check stops a run above 0.85), "
             "'inside' the plate particles of the two columns next to the axis that lie "
             "above the particle's lowest atom there at the end."),
            "",
            ("| variant | v (m/s) | result | embedded (thermo rows) | inside at the end | "
             "energy drift (%) |"),
            "|---|---|---|---|---|---|",
        ]
        for r in variants:
            result = ("completed" if r["stopped_ns"] is None
                      else f"stopped at {r['stopped_ns']:.2f} ns")
            inside = "-" if r["axis_mixed"] is None else str(r["axis_mixed"])
            lines.append(f"| {r['variant']} | {r['v']:g} | {result} | "
                         f"{fmt(r['embedded_max'], '.3f')} | {inside} | "
                         f"{fmt(r['energy_drift_percent'], '+.3f')} |")
        done = [r for r in variants if r["stopped_ns"] is None]
        mixed = [r for r in done if r["axis_mixed"]]
        lines += [
            "",
            (f"Findings: {len(done)} of {len(variants)} of these runs reach 40 ns; in "
             f"{len(mixed)} of them plate particles end inside the particle on the axis "
             "all the same: the bodies pass into each other on the axis with other settings "
             "too, where the embed check does not trip; the default is the setting on which "
             "it trips." + apart_remark(variants, data.get("plate") or [])),
            "",
        ]
    lines += plate_section(data)
    lines += ringing_section(data)
    return lines


def ringing_section(data):
    """The first rows at the contact ring (bench/axis_stagnation.py --ringing)."""
    rings = data.get("ringing") or []
    if not rings:
        return []
    lines = [
        ("The first rows at the contact next to the axis (`--ringing`): the relative axial "
         "velocity of the particle's lowest row and the plate's top row within 4 spacings "
         "of the axis, over the first 1.5 ns after contact with a frame every step: its "
         "period (from the crossings of its running mean over one spring period) against "
         "that of a particle on the penalty contact's springs, 2 pi d / sqrt(2 s M / rho) "
         "(d the spacing, s the contact stiffness, M = K + 4 G / 3 of the Al), and its RMS "
         "about that mean."),
        "",
        ("| v (m/s) | kappa1 | contact stiffness | contact damping | period (ns) | "
         "spring period (ns) | RMS (m/s) | RMS / v |"),
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rings:
        lines.append(f"| {r['v']:g} | {r['kappa1']:g} | {r['stiffness']:g} | "
                     f"{r.get('damping', 0.0):g} | "
                     f"{fmt(r['period_ns'], '.3f')} | {r['contact_period_ns']:.3f} | "
                     f"{r['rms_m_s']:.0f} | {r['rms_m_s'] / r['v']:.2f} |")
    base = [r for r in rings if r["kappa1"] == 0.3 and r["stiffness"] == 1.0
            and not r.get("damping")]
    def change(kappa1, stiffness, key, damping=0.0):
        """The ratios of key in the runs of kappa1, stiffness and damping to the base
        runs."""
        ratios = [r[key] / b[key] for b in base for r in rings
                  if r["v"] == b["v"] and r["kappa1"] == kappa1 and r["stiffness"] == stiffness
                  and r.get("damping", 0.0) == damping and r[key] and b[key]]
        return f"{min(ratios):.2f}-{max(ratios):.2f}"
    spring_ratio = (min(r["contact_period_ns"] for r in rings)
                    / max(r["contact_period_ns"] for r in rings))
    period = sorted(r["period_ns"] for r in base)
    lines += [
        "",
        ("Findings: the two rows oscillate against each other from the contact on, by "
         + ", ".join(f"{r['rms_m_s']:.0f} m/s RMS at {r['v']:g} m/s" for r in base)
         + " (" + "-".join(f"{r['rms_m_s'] / r['v']:.2f}" for r in (base[0], base[-1]))
         + f" of the impact speed), with a period of {period[0]:.2f}-{period[-1]:.2f} ns, "
         "near that of the springs. A third of the step keeps the period (ratio "
         + change(0.1, 1.0, "period_ns") + ") and the RMS within "
         + change(0.1, 1.0, "rms_m_s") + " of it: a mode of the particles, not of the time "
         "integration. Twice the contact stiffness shortens the period to "
         + change(0.3, 2.0, "period_ns") + f" of it, against {spring_ratio:.2f} for the springs "
         "alone. The viscosity, which acts within a body, does not damp it"
         + damped_remark(rings, change) + "."),
        "",
    ]
    return lines


def damped_column(data) -> str:
    """The axis column with the contact damped (--damping), against the undamped runs."""
    default = data["runs"][0].get("variant")
    damped = [r for r in data["runs"] if r.get("damping") and r.get("variant") == default]
    if not damped:
        return " Nothing built yet treats the disorder itself."
    fast = [r for r in damped if r["v"] > min(x["v"] for x in damped)]
    others = [r for r in data["runs"] if r.get("damping") and r.get("variant") != default]
    stops = [r for r in fast if r["stopped_ns"] is not None]
    return (f" With the contact damped at {damped[0]['damping']:g} of critical (`--damping`) "
            + ("the faster runs do not stop within 5 ns" if not stops
               else "the faster runs still stop")
            + ", but the column keeps its disorder: "
            + "; ".join(f"at {r['v']:g} m/s its axial velocities scatter by up to "
                        f"{max(row['vz_spread_m_s'] for row in r['rows']):.0f} m/s, its "
                        f"median temperature is {min(row['T_median_K'] for row in r['rows']):.0f}"
                        f"-{max(row['T_median_K'] for row in r['rows']):.0f} K" for r in fast)
            + ". The damping calms the first rows at the contact (below), not the column "
            "above them; nothing built yet treats that disorder."
            + (f" With the other settings at {others[0]['v']:g} m/s (damped as well) the "
               "largest spread of v_z is "
               + ", ".join(f"{max(row['vz_spread_m_s'] for row in r['rows']):.0f} m/s with "
                           f"{r['variant']}" for r in sorted(
                               others, key=lambda r: max(x['vz_spread_m_s'] for x in r['rows'])))
               + f" (the default: {max(row['vz_spread_m_s'] for row in fast[0]['rows']):.0f}"
               " m/s): less viscosity and a wider kernel scatter the column more, the Shepard "
               "form of the momentum sums least, whose stress on the axis row is the one "
               "too low in the plate impact below." if others else ""))


def damped_remark(rings, change) -> str:
    """What the damped contact does to the ringing, if it was run."""
    zetas = sorted({r["damping"] for r in rings if r.get("damping")})
    if not zetas:
        return "; nothing else does across the interface"
    return "; the contact's damping does: " + ", ".join(
        f"at {z:g} of critical the RMS falls to {change(0.3, 1.0, 'rms_m_s', z)} of it"
        for z in zetas)


def held(runs) -> str:
    """The settings that ran to the end at the speeds and levels where some stopped."""
    stopped = {(r["level"], r["speed"]) for r in runs if r.get("stopped")}
    through = [r for r in runs if (r["level"], r["speed"]) in stopped and not r.get("stopped")]
    if not through:
        return ""
    return " (" + "; ".join(f"at level {r['level']} and {r['speed']:g} m/s the contact "
                            f"{r['stiffness']:g}, {r['damping']:g} ran to "
                            f"{r['t_ns']:.1f} ns" for r in through) + ")"


def axis_heat_section(data):
    """Where the heat of the axis column comes from (bench/axis_heat.py)."""
    if data is None:
        return ["(run `python bench/axis_heat.py`)", ""]
    lines = [
        (f"Produced by `{data['command']}`: examples/stability-map/in.map with the contact's "
         "stiffness and damping of each row (pair_coeff 1 2 contact stiffness S damping Z), "
         f"{1e9 * data['tend']:g} ns after contact or the run's last frame before it stopped; "
         "the Al particles within 1 um of the lowest Al particle of the axis column (r < 1 um) "
         "and of a ring further out (3 < r < 5 um): the median rise of their temperature over "
         "the start (473 K), the median heat of the artificial viscosity as a temperature "
         "(qvisc / c_v), the share of the viscosity in the heat of the region (sum of qvisc / "
         "c_v over the sum of the rises) and the median equivalent plastic strain."),
        "",
        ("| level | v (m/s) | contact S, Z | at (ns) | region | particles | T rise (K) | "
         "viscous heat (K) | viscous share | eps_p |"),
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for run in data["runs"]:
        when = f"{run['t_ns']:.1f}" + (" (stopped)" if run.get("stopped") else "")
        contact = f"{run['stiffness']:g}, {run['damping']:g}"
        for name, r in run["regions"].items():
            lines.append(f"| {run['level']} | {run['speed']:g} | {contact} | {when} | {name} | "
                         f"{r['particles']} | "
                         f"{r['rise_K']:.0f} | {r['viscous_K']:.0f} | "
                         f"{r['viscous_share']:.2f} | {r['epsp']:.2f} |")
    shares = [r["viscous_share"] for run in data["runs"] for r in run["regions"].values()]
    stops = []
    for run in data["runs"]:
        found = re.search(r"Fix axisph: (.*?\))", run.get("stopped", ""))
        if found:
            stops.append(f"level {run['level']} at {run['speed']:g} m/s with the contact "
                         f"{run['stiffness']:g}, {run['damping']:g} stopped ({found.group(1)})")

    first = (data["runs"][0]["stiffness"], data["runs"][0]["damping"])

    def medians(speed: float, region: str) -> str:
        rows = sorted((run["level"], run["regions"][region]) for run in data["runs"]
                      if run["speed"] == speed
                      and (run["stiffness"], run["damping"]) == first)
        return (", ".join(f"{r['viscous_K'] / r['rise_K']:.2f}" for _, r in rows)
                + f" at levels {', '.join(str(lv) for lv, _ in rows)}")

    axis, ring = list(data["runs"][0]["regions"])
    lines += ["", (f"Findings: the heat of the artificial viscosity summed over these Al "
                   f"particles next to the interface is {min(shares):.2f}-{max(shares):.2f} "
                   "times their summed temperature rise (the rest of the heating, plastic "
                   "work and compression, is offset by the cooling of the release), more "
                   "than the ratio of the medians: the hottest particles have the largest "
                   f"viscous share. At 550 m/s (contact {first[0]:g}, {first[1]:g}) the median "
                   "viscous heat over the median rise is "
                   f"{medians(550.0, ring)} in the ring, falling with the spacing, but "
                   f"{medians(550.0, axis)} on the axis, where it falls more slowly.")
              + "".join(f" The run at {s}." for s in stops)
              + (" A stiffer or damped contact that lets the runs at level 2 reach 40 ns "
                 "(the map above) does not hold the bodies apart on the axis at the finer "
                 "levels" + held(data["runs"]) + "." if stops else ""), ""]
    return lines


def axis_variants_section(data):
    """The same study at the finer levels with other pair styles (bench/axis_heat.py
    --variants)."""
    if data is None:
        return []
    runs = data["runs"]
    lines = [
        (f"The same at 1000 m/s at the finer levels with the pair styles of the variants above "
         f"and the contact of the rows (`{data['command']}`): when each run stopped, and the "
         "heat next to the interface "
         "(axis column, ring: median rise / median viscous heat in K) at its last frame."),
        "",
        "| level | pair style | contact S, Z | at (ns) | axis column (K) | ring (K) |",
        "|---|---|---|---|---|---|",
    ]
    for run in runs:
        when = f"{run['t_ns']:.1f}" + (" (stopped)" if run.get("stopped") else "")
        axis, ring = run["regions"].values()
        lines.append(f"| {run['level']} | {run['variant']} | {run['stiffness']:g}, "
                     f"{run['damping']:g} | {when} | {axis['rise_K']:.0f} / "
                     f"{axis['viscous_K']:.0f} | {ring['rise_K']:.0f} / "
                     f"{ring['viscous_K']:.0f} |")
    stopped = sorted({r["variant"] for r in runs if r.get("stopped")})
    through = sorted({r["variant"] for r in runs} - set(stopped))
    lines += ["", ("Findings: " + (", ".join(stopped) if stopped else "none")
                   + " stopped (the bodies pass through each other on the axis) at some of "
                   "these levels; " + (", ".join(through) if through else "none")
                   + f" ran the {1e9 * data['tend']:g} ns at each" + coolest(runs) + "."), ""]
    return lines


def coolest(runs) -> str:
    """The run through of each level whose axis column warmed least."""
    parts = []
    for level in sorted({r["level"] for r in runs}):
        done = [r for r in runs if r["level"] == level and not r.get("stopped")]
        if done:
            best = min(done, key=lambda r: next(iter(r["regions"].values()))["rise_K"])
            rise = next(iter(best["regions"].values()))["rise_K"]
            parts.append(f"{best['variant']} at level {level} ({rise:.0f} K)")
    return ("; the coolest axis column among them: " + ", ".join(parts)) if parts else ""


def plate_section(data):
    """The elastic plate impact with each setting of the variants: the stress next to the
    axis."""
    plate = data.get("plate") or []
    if not plate:
        return []
    rows = len(plate[0]["plateau_error"])
    lines = [
        (f"The cost of each setting where the impact's numbers are read, on the axis: the "
         f"symmetric elastic plate impact (examples/elastic-impact/in.plate_impact, 2 x "
         f"10 m/s, {data['plate_dx'] * 1e6:g} um), the stress plateau behind the wave on "
         f"each of the {rows} rows next to the axis against rho c_L v (mean over 0.7-1.3 ns; "
         "the test suite holds the default to 3 % on the axis row)."),
        "",
        "| variant | " + " | ".join(f"row {k + 1} (r = {k + 0.5:g} dx)" for k in range(rows))
        + " |",
        "|---|" + "---|" * rows,
    ]
    for r in plate:
        lines.append(f"| {r['variant']} | "
                     + " | ".join(f"{e:+.3f}" for e in r["plateau_error"]) + " |")
    worst = max(plate, key=lambda r: abs(r["plateau_error"][0]))
    within = [r["variant"] for r in plate if max(abs(e) for e in r["plateau_error"]) < 0.03]
    lines += [
        "",
        (f"Findings: {len(within)} of {len(plate)} settings give the plateau within 3 % on "
         f"every row; {worst['variant']} is {-100 * worst['plateau_error'][0]:.0f} % "
         f"{'low' if worst['plateau_error'][0] < 0 else 'high'} on the axis row and "
         f"{100 * abs(worst['plateau_error'][1]):.0f} % off on the next, and right from "
         "the third row on."),
        "",
    ]
    return lines


def apart_remark(variants, plate) -> str:
    """The settings that keep the bodies apart on the axis at every speed run, and what
    the elastic plate impact says of their stress on the axis."""
    names = dict.fromkeys(r["variant"] for r in variants)
    apart = [n for n in names if all(r["stopped_ns"] is None and r["axis_mixed"] == 0
                                     and r["embedded_max"] < 0.6
                                     for r in variants if r["variant"] == n)]
    if not apart:
        return " No setting tried keeps them apart at both speeds."
    axis_row = {r["variant"]: r["plateau_error"][0] for r in plate}
    wrong = [n for n in apart if abs(axis_row.get(n, 0.0)) > 0.03]
    verdict = (": but " + ", ".join(f"{n} gives the stress on the axis row "
                                    f"{100 * abs(axis_row[n]):.0f} % "
                                    f"{'low' if axis_row[n] < 0 else 'high'}" for n in wrong)
               + " in the elastic plate impact below, so it trades the stop for a wrong "
               "stress where the impact's numbers are read") if wrong else (
        ": a lead for the axis" if plate else ": a lead for the axis, not yet checked "
        "beyond these runs")
    return (" Only " + ", ".join(apart) + " keeps them apart at both speeds (its embedded "
            "share at most " + ", ".join(f"{r['embedded_max']:.2f}" for r in variants
                                         if r["variant"] in apart)
            + ", nothing inside at the end)" + verdict + ".")


def stiffer_remark(runs) -> str:
    """What the runs with a stiffer or damped penalty contact (pair_coeff 1 2 contact
    stiffness s, damping zeta) show against the same scene with the default contact."""
    def plain(r):
        return r.get("cstiff", 1.0) == 1.0 and not r.get("cdamp") and not r.get("ringarea")

    out = []
    for r in runs:
        if plain(r):
            continue
        same = [b for b in runs if plain(b) and all(
            b[k] == r[k] for k in ("pair", "v", "diameter", "kappa1", "kappa2"))]
        base = same[0]["status"] if same else "not run"
        mixed = (f", {r['axis_mixed']} plate particle(s) inside the particle on the axis at "
                 "the end" if r.get("axis_mixed") else ", the bodies apart on the axis")
        how = (f"damping {r['cdamp']:g}" if r.get("cdamp") else
               f"ringarea {r['ringarea']:g}" if r.get("ringarea") else
               f"stiffness {r['cstiff']:g}")
        out.append(f"{r['pair']} at {r['v']:g} m/s with {how}: "
                   f"{r['status']} at {fmt(r.get('t_end_ns'), '.1f')} ns, energy error "
                   f"{fmt(r.get('energy_error'), '+.4f')}{mixed} (default contact: {base})")
    return (" With a stiffer or damped penalty contact (`pair_coeff 1 2 contact stiffness s` "
            "or `damping zeta`) or with the converged rings' own areas in the overlap "
            "(`pair_style axisph ringarea c`): " + "; ".join(out) + "." if out else "")


def through_remark(runs) -> str:
    """The runs whose particle went through its plate (D/2 thick) to the rigid base."""
    through = [r for r in runs if r.get("through_plate")]
    if not through:
        return ""
    names = ", ".join(f"{r['pair']} at {r['v']:g} m/s, hottest {fmt(r.get('tmax_K'), '.0f')} K"
                      for r in through)
    return (f" In {len(through)} run(s) ({names}) the particle goes through the plate to "
            "within a kernel support of the rigid base: the film of plate squeezed under it "
            "can heat numerically, a plate too thin for that impact, not a failure of the "
            "run; a thicker plate is the cure (the scenes of axisph impact warn of it, "
            "docs/tutorial.md).")


def stiff_section(data):
    if data is None:
        return ["(run `python bench/stiff_conduction.py`)", ""]
    imp = data["impact"]
    lines = [
        (f"Produced by `{data['command']}`. The impact deck at level {imp['level']} with every "
         f"conductivity multiplied by {imp['condscale']:g}: the explicit conduction limit tau_2 "
         f"is {imp['step_ratio']:.1f} times below the acoustic limit tau_1 (the regime of a "
         "particle that size / 300 or of a much finer resolution). Error: difference to the "
         "explicit run with kappa2 = 0.025 at 10 ns (the frames land within one step of 10 ns, "
         "which is part of the difference)."),
        "",
        ("| scheme | kappa1 | kappa2 | steps | loop time (s) | RMS dT / largest change | "
         "max dT / largest change | RMS position / spacing |"),
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in imp["runs"]:
        if "failed" in r:
            lines.append(f"| {r['heat']} | {r['kappa1']} | {r['kappa2']} | failed: {r['failed']} "
                         "| | | | |")
            continue
        lines.append(
            f"| {r['label']} | {r['kappa1']} | {r['kappa2']} | {r['steps']} | {r['time']:.1f} | "
            f"{fmt(r.get('t_rms'))} | {fmt(r.get('t_max'))} | {fmt(r.get('pos_rms'))} |")
    h1 = data["h1"]
    lines += [
        "",
        (f"Heat only, the plane source H1 at {h1['dx'] * 1e6:g} um against its exact solution "
         "(the step of subcycle and rkl2 is 'stretch' times tau_2):"),
        "",
        "| scheme | kappa2 | stretch | steps | loop time (s) | L2 error 50 ns | L2 error 250 ns |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in h1["runs"]:
        if "failed" in r:
            lines.append(f"| {r['heat']} | {r['kappa2']} | {r['stretch']} | failed | | | |")
            continue
        lines.append(f"| {r['heat']} | {r['kappa2']} | {r['stretch']} | {r['steps']} | "
                     f"{r['time']:.2f} | {r['l2_50']:.3g} | {r['l2_250']:.3g} |")
    runs = {(r["heat"], r["kappa1"], r["kappa2"]): r for r in imp["runs"] if "time" in r}
    ex = runs.get(("explicit", 0.3, 0.1))
    sc = runs.get(("subcycle", 0.3, 0.1))
    rk = runs.get(("rkl2", 0.3, 0.1))
    if ex and sc and rk:
        lines += [
            "",
            (f"Findings: with the conduction limit {imp['step_ratio']:.0f} times below the "
             f"acoustic one, sub-cycling runs the impact {ex['time'] / sc['time']:.1f} times and "
             f"RKL2 {ex['time'] / rk['time']:.1f} times faster than explicit steps. Their "
             f"temperature differs from the reference by {100 * sc['t_rms']:.2f} % and "
             f"{100 * rk['t_rms']:.2f} % (RMS of the largest change) against "
             f"{100 * ex['t_rms']:.3f} % for the explicit run; halving kappa1 halves that "
             "difference, so it is the error of the 15 times longer mechanical step, not of the "
             "conduction stages. In the heat-only point-source test sub-cycling reproduces the "
             "explicit result; RKL2 needs no stability limit but resolves the initial spike "
             "poorly at 30 tau_2 per step (its 50 ns error), and converges to the explicit "
             "scheme's time-converged error, which is larger than that of explicit steps at "
             "kappa2 = 0.1: forward Euler's time error partly cancels the spatial error of "
             "the conduction sum there."),
        ]
    lines += ["", "![stiff conduction](figures/stiff_conduction.png)", ""]
    return lines


def tensile_section(data):
    if data is None:
        return ["(run `python bench/tensile_study.py`)", ""]
    lines = [(f"Produced by `{data['command']}`. 'Paired': the share of Al particles with a "
              "neighbour of the same body closer than 0.2 local spacings sqrt(S) "
              "(python/axisph/pairing.py)."), ""]
    sp = data["spall"]
    if "rows" in sp:
        worst = max(r["fraction"] for r in sp["rows"])
        closest = min(r["min_ratio"] for r in sp["rows"])
        lines += [(f"Spall (elastic plates at 2 x 300 m/s, {sp['dx'] * 1e6:g} um): the largest "
                   f"tension is {sp['max_tension_GPa']:.1f} GPa, the largest paired share "
                   f"{100 * worst:.2f} % and the closest neighbour {closest:.2f} local spacings."),
                  ""]
    lines += [("| artstress eps | paired at the end | closest | T_max r* 20 ns (C) | sig_zz 10 ns "
               "(GPa) | height (um) | radius (um) | eps_p layer | energy error | viscous heat |"),
              "|---|---|---|---|---|---|---|---|---|---|"]
    for run in data["impact"]:
        if "rows" not in run:
            lines.append(f"| {run['eps']:g} | failed: {run.get('failed')} |||||||||")
            continue
        last = run["rows"][-1]
        n = run["numbers"]
        lines.append(
            f"| {run['eps']:g} | {100 * last['fraction']:.2f} % | {last['min_ratio']:.3f} | "
            f"{n['T_max_rstar_20ns_C']:.1f} | {n['sig_zz_axis_interface_10ns_GPa']:.3f} | "
            f"{n['height_40ns_um']:.3f} | {n['splat_radius_40ns_um']:.2f} | "
            f"{n['epsp_layer_20ns']:.2f} | {n['energy_error_of_KE0']:+.4f} | "
            f"{n['viscous_heat_of_KE0']:.3f} |")
    plain = next((r for r in data["impact"] if r["eps"] == 0 and "rows" in r), None)
    if plain is not None:
        last = plain["rows"][-1]
        where = ""
        if "z_median" in last:
            where = (f" The paired particles sit in the interface shear band (median z = "
                     f"{last['z_median'] * 1e6:.2f} um above the plate, r = "
                     f"{last['r_median'] * 1e6:.1f} um); "
                     f"{100 * last.get('tension_fraction', 0.0):.0f} % of them are under tension "
                     "at the end.")
        first = plain["rows"][0]
        shear = (f" (median equivalent plastic strain {last['epsp_median']:.1f})"
                 if "epsp_median" in last else "")
        crowd = (f", so the median neighbour count within 2h rises from "
                 f"{first['neighbours_median']:.0f} to {last['neighbours_median']:.0f}"
                 if "neighbours_median" in last else "")
        lines += ["", "Findings: tension alone (the spall test) pairs no particles. In the "
                  "impact a few tenths of a percent of the Al particles pair up." + where
                  + " So this is not the tensile instability of a rebound or spall phase but "
                  "pairing in the intensely sheared layer" + shear + ", where the particle "
                  "areas shrink as the rings move outwards while h stays fixed" + crowd
                  + ". The artificial stress, which acts on tensile principal stresses "
                  "only, does not remove it and changes the key numbers by less than 1.5 %. It "
                  "is on by default (eps = 0.3) for another reason: without it the molten tip "
                  "of the rim jet clumps and blows up at level 4 (pair_style axisph doc). An "
                  "adaptive smoothing length (h following sqrt(S)) is the likely remedy of the "
                  "pairing in the shear band and is not built."]
    lines += ["", "![pairing](figures/tensile_pairing.png)", ""]
    return lines


def bad_input_count():
    sys.path.insert(0, str(ROOT / "tests"))
    import test_errors

    return len(test_errors.CASES)


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    data = load("stability_map.json")
    embedded_ok = max((r.get("embedded_max", 0.0) for r in (data or {}).get("runs", [])
                       if r["status"] == "completed"), default=float("nan"))
    lines = [
        "# Stability on stiff and extreme cases",
        "",
        ("Regenerate this page with the studies below (each writes its data file) "
         "and then `python bench/stability_report.py`."),
        "",
        "## Stability map",
        "",
    ]
    lines += map_section(load("stability_map.json"))
    lines += ["## The axis column at the centre of the impact", ""]
    lines += axis_section(load("axis_stagnation.json"))
    lines += ["### Where the heat next to the interface comes from", ""]
    lines += axis_heat_section(load("axis_heat.json"))
    lines += axis_variants_section(load("axis_heat_variants.json"))
    lines += axis_variants_section(load("axis_heat_variants_undamped.json"))
    lines += ["## Stiff conduction: sub-cycling and RKL2 super time steps", ""]
    lines += stiff_section(load("stiff_conduction.json"))
    lines += ["## Tensile instability", ""]
    lines += tensile_section(load("tensile.json"))
    lines += [
        "## Detection and bad input",
        "",
        ("Every run stops with one `ERROR:` line that names the atom, the step and the time "
         "when: a temperature becomes non-finite or non-positive; a density leaves *rhoratio* "
         "(default 0.5-2 rho0); a position or velocity becomes non-finite; an atom crosses the "
         "axis; an atom leaves a non-periodic box (checked after each drift, before LAMMPS "
         "would lose it); an atom gets more than *embed* (default 0.85) of its kernel sum from "
         "another body, i.e. it has passed into that body (at interfaces the share stays near "
         f"0.5: at most {embedded_ok:.2f} in the completed runs of the map; interface particles "
         "can come far closer than a spacing, so distance is no criterion); the "
         "explicit conduction step is unstable (with the largest stable kappa2)."),
        "",
        (f"`tests/test_errors.py` tries {bad_input_count()} distinct bad inputs (counted by "
         "`test_error_cases_are_distinct`), each expecting its own message."),
        "",
        ("Restart: `tests/test_mechanics_parallel.py` writes a restart file in the middle of an "
         "impact and continues on 1 and 2 ranks and from 2 ranks to 1 (bitwise on the same "
         "rank count, 4e-14 across); write_data / read_data keep the per-atom state (bitwise); "
         "`tests/test_impact.py` kills the impact deck at 5 ns and resumes it from its own "
         "restart files (`-var resume`) to the state of the uninterrupted run."),
        "",
    ]
    DOC.write_text("\n".join(lines))
    print(f"wrote {DOC}")


if __name__ == "__main__":
    main()
