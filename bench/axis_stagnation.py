"""The particle's axis column at the centre of the impact, at 550, 1000 and 1500 m/s.

    python bench/axis_stagnation.py [--speeds 550 1000 1500] [--tend 5e-9] [--level 2]
                                    [--variants] [--ringing] [--damping ZETA]

Runs examples/stability-map/in.map (Al on Ti, the map's defaults) at each speed to --tend
after contact, or to its stop, with a dump every 0.5 ns, and follows the Al particles of
the axis column at the interface (r < 1 um, within 1 um of the lowest Al particle there):
their temperatures, the spread of their axial velocities, their fastest inward radial
velocity and the smallest radius any of them reaches. The runs that stop on the embed check
(docs/stability.md) show where the column goes before. --variants also runs 1000 and
1500 m/s to 40 ns with other settings of pair_style axisph (VARIANTS): whether each
stops, the largest share of an atom's kernel sum from the other body (the embed check
stops a run above 0.85) and the plate particles inside the particle on the axis at the
end, and runs the symmetric elastic plate impact (examples/elastic-impact/in.plate_impact,
2 x 10 m/s, 0.25 um) with each setting: the stress plateau behind the wave on the three
rows next to the axis against rho c_L v, the cost of each setting where the impact's
numbers are read. --ringing also follows the relative axial velocity of the two first rows
at the contact next to the axis over the first 1.5 ns of each speed, with a frame every
step, at kappa1 = 0.3 and 0.1 and with contact stiffness 2: its period against that of
the penalty contact's springs, 2 pi d / sqrt(2 s M / rho) (d the spacing, s the stiffness,
M = K + 4 G / 3 of the particle's Al), and its RMS about its running mean. --damping ZETA
runs the axis column, the variants and the ringing once more with the contact damped at
ZETA of critical (in.map's -var cdamp ZETA), and with --variants the column at 1000 m/s
with each variant and the damped contact.
Writes docs/data/axis_stagnation.json for bench/stability_report.py.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
from axisph.dump import read_dump
from axisph.materials import load
from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, EXAMPLES, PLATE, ROOT
from stability_map import axis_mixing, spacing_of

sys.path.insert(0, str(ROOT / "tests"))
from test_mechanics import AL_RHO, C_L, wave_front

DECK = EXAMPLES / "stability-map" / "in.map"
COLUMN = 1e-6
AL = 1
# the pair style of in.map and the variants run against it
PAIR_STYLE = "pair_style  axisph viscosity 1.0 2.0 0.01"
DEFAULT = "default (Balsara switch, h = 2 dx)"
VARIANTS = {
    DEFAULT: PAIR_STYLE,
    "no switch (viscosity monaghan)": "pair_style  axisph viscosity monaghan 1.0 2.0 0.01",
    "Cullen-Dehnen switch": "pair_style  axisph viscosity cullen 1.0 2.0 0.01",
    "viscosity alpha 2, beta 4": "pair_style  axisph viscosity 2.0 4.0 0.01",
    "momentum shepard": PAIR_STYLE + " momentum shepard",
    "h = 1.6 dx": PAIR_STYLE + " hfac 1.6",
    "h = 2.5 dx": PAIR_STYLE + " hfac 2.5",
    "ringarea 1.5": PAIR_STYLE + " ringarea 1.5",
}


def interface_band(frame, rlo: float, rhi: float) -> np.ndarray:
    """The Al particles at rlo <= r < rhi within COLUMN of the lowest Al particle there."""
    x, y = frame["x"], frame["y"]
    near = (frame["type"] == AL) & (x >= rlo) & (x < rhi)
    return near & (y < y[near].min() + COLUMN)


def column_rows(dump: Path) -> list[dict]:
    rows = []
    for frame in read_dump(dump)[1:]:
        x = frame["x"]
        sel = interface_band(frame, 0.0, COLUMN)
        temp = frame["d_temp"][sel]
        rows.append({
            "t_ns": 1e9 * frame.time,
            "particles": int(sel.sum()),
            "T_max_K": float(temp.max()),
            "T_median_K": float(np.median(temp)),
            "vz_spread_m_s": float(frame["vy"][sel].std()),
            "vr_min_m_s": float(frame["vx"][sel].min()),
            "r_min_um": float(1e6 * x[sel].min()),
        })
    return rows


def stop_of(output: str) -> tuple[str, float | None]:
    """The error line of a run and the time (ns) it names, if it stopped."""
    error = next((ln for ln in output.splitlines() if ln.startswith("ERROR")), "")
    stop = re.search(r"\(t = (\S+?)\)", error)
    return error, 1e9 * float(stop.group(1)) if stop else None


# the name of a variant with the contact damped (in.map's cdamp)
DAMPED = "contact damping {:g}"


def run(speed: float, tend: float, level: int, damping: float = 0.0,
        name: str | None = None) -> dict:
    """The axis column of in.map at ``speed``, with the contact damped and the pair style
    of VARIANTS[name] if given."""
    text = DECK.read_text()
    if name is not None:
        assert PAIR_STYLE + "\n" in text, "in.map's pair style changed"
        text = text.replace(PAIR_STYLE + "\n", VARIANTS[name] + "\n")
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.map"
        deck.write_text(text)
        result = run_lammps(deck, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": tend, "tdump": 0.5e-9,
                                       "level": level, "cdamp": damping})
        error, stopped = stop_of(result.output)
        return {"v": speed, "damping": damping, "variant": name or DEFAULT,
                "stopped_ns": stopped, "error": error,
                "rows": column_rows(Path(tmp) / "map.dump")}


def variant(name: str, speed: float, level: int, damping: float = 0.0) -> dict:
    """in.map at ``speed`` to 40 ns with the pair style of VARIANTS[name] (the default
    under a name of DAMPED) and the contact damped at ``damping``."""
    text = DECK.read_text()
    assert PAIR_STYLE + "\n" in text, "in.map's pair style changed"
    if name in VARIANTS:
        text = text.replace(PAIR_STYLE + "\n", VARIANTS[name] + "\n")
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.map"
        deck.write_text(text)
        result = run_lammps(deck, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": 40e-9, "level": level,
                                       "cdamp": damping})
        _, stopped = stop_of(result.output)
        tables = [t for t in thermo_tables(result.output) if "f_sph[12]" in t]
        embedded = max(float(np.max(t["f_sph[12]"])) for t in tables) if tables else None
        drift = re.findall(r"drift \S+ \((\S+) % of the reference", result.output)
        mixed = (axis_mixing(Path(tmp) / "map.dump", spacing_of(result.output))
                 if stopped is None else None)
        return {"variant": name, "v": speed, "stopped_ns": stopped, "embedded_max": embedded,
                "energy_drift_percent": float(drift[-1]) if drift else None,
                "axis_mixed": mixed}


# the pair style of in.plate_impact (its viscosity switch a variable, balsara by default)
PLATE_STYLE = "pair_style  axisph viscosity ${visc} 1.0 2.0 0.01"
PLATE_DX = 0.25e-6
PLATE_ROWS = 3


def plate_rows(name: str) -> dict:
    """The plateau of -sig_zz behind the wave of the elastic plate impact on each of the
    rows next to the axis, relative to rho c_L v, with the pair style of VARIANTS[name]."""
    text = PLATE.read_text()
    assert PLATE_STYLE + "\n" in text, "in.plate_impact's pair style changed"
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.plate_impact"
        deck.write_text(text.replace(PLATE_STYLE + "\n", VARIANTS[name] + "\n"))
        result = run_lammps(deck, cwd=Path(tmp), variables={"dx": PLATE_DX, "dump": "p.dump"})
        assert result.ok, result.error
        frames = [f for f in read_dump(Path(tmp) / "p.dump") if 0.7e-9 < f.time < 1.3e-9]
    plateau = AL_RHO * C_L * 10.0
    errors = [float(np.mean([wave_front(f, (k + 0.5) * PLATE_DX, PLATE_DX, plateau)[1]
                             for f in frames])) / plateau - 1.0 for k in range(PLATE_ROWS)]
    return {"variant": name, "plateau_error": errors}


RING_ROWS = 4.0      # the first rows within this many spacings of the axis
RING_TIME = 1.5e-9
RING_SKIP = 0.1e-9   # the first approach of the rows, before they ring


def contact_period(dx: float, stiffness: float = 1.0) -> float:
    """The period 2 pi / omega of a particle on the penalty contact's springs
    (ContactPenalty::omega2) for the particle's Al."""
    al = load("Al-paper")
    modulus = al.longitudinal_modulus
    return 2.0 * np.pi * dx / np.sqrt(2.0 * stiffness * modulus / al.rho0)


def every_step(deck: str) -> str:
    """The deck with its dump written every step instead of every tdump of time."""
    line = "every/time ${tdump} "
    assert line in deck, "the deck's dump_modify line changed"
    return deck.replace(line, "")


def ringing(speed: float, kappa1: float, level: int, stiffness: float = 1.0,
            damping: float = 0.0) -> dict:
    """The relative axial velocity of the first Al and Ti rows next to the axis after
    contact: its period (twice the mean time between crossings of its running mean over
    one contact period) and its RMS about that mean."""
    with tempfile.TemporaryDirectory() as tmp:
        # a frame every step: LAMMPS writes a dump every/time irregularly, and then not at
        # all, once its interval is shorter than the step
        deck = Path(tmp) / "in.map"
        deck.write_text(every_step(DECK.read_text()))
        result = run_lammps(deck, nprocs=1, cwd=Path(tmp),
                            variables={"v": speed, "tend": RING_TIME, "kappa1": kappa1,
                                       "level": level, "cstiff": stiffness, "cdamp": damping})
        assert result.returncode == 0, result.output[-2000:]
        dx = spacing_of(result.output)
        frames = read_dump(Path(tmp) / "map.dump")
    first = frames[0]
    rows = {}
    for kind, lowest in ((AL, True), (2, False)):
        sel = (first["type"] == kind) & (first["x"] < RING_ROWS * dx)
        y = first["y"][sel]
        edge = (y < y.min() + 0.5 * dx) if lowest else (y > y.max() - 0.5 * dx)
        rows[kind] = first["id"][sel][edge]
    t = np.array([f.time for f in frames])
    rel = np.array([f["vy"][np.isin(f["id"], rows[AL])].mean()
                    - f["vy"][np.isin(f["id"], rows[2])].mean() for f in frames])
    period = contact_period(dx, stiffness)
    width = max(3, round(period / np.median(np.diff(t))) | 1)
    kept = t > RING_SKIP
    mean = np.convolve(rel, np.ones(width) / width, mode="same")
    core = kept & (np.arange(len(t)) >= width) & (np.arange(len(t)) < len(t) - width)
    dev = (rel - mean)[core]
    crossings = t[core][np.nonzero(np.diff(np.sign(dev)) != 0)[0]]
    return {"v": speed, "kappa1": kappa1, "stiffness": stiffness, "damping": damping,
            "rows": [int(rows[AL].size), int(rows[2].size)],
            "period_ns": 2e9 * float(np.mean(np.diff(crossings))) if crossings.size > 2
            else None,
            "contact_period_ns": 1e9 * period, "rms_m_s": float(np.sqrt(np.mean(dev ** 2))),
            "frames": len(t)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+", default=[550.0, 1000.0, 1500.0])
    parser.add_argument("--tend", type=float, default=5e-9)
    parser.add_argument("--level", type=int, default=2)
    parser.add_argument("--variants", action="store_true")
    parser.add_argument("--ringing", action="store_true")
    parser.add_argument("--damping", type=float, default=0.0)
    args = parser.parse_args()
    dampings = [0.0] + ([args.damping] if args.damping else [])
    runs = [run(v, args.tend, args.level, z) for z in dampings for v in args.speeds]
    # with the damped contact the runs go on: the column at 1000 m/s with each variant
    if args.damping and args.variants:
        runs += [run(1000.0, args.tend, args.level, args.damping, name)
                 for name in VARIANTS if name != DEFAULT]
    names = [(name, 0.0) for name in VARIANTS] + (
        [(DAMPED.format(args.damping), args.damping)] if args.damping else [])
    variants = [variant(name, v, args.level, z) for v in (1000.0, 1500.0) for name, z in names
                ] if args.variants else []
    # the damping acts between bodies; the two halves of the plate impact are one body
    plate = [plate_rows(name) for name in VARIANTS] if args.variants else []
    settings = [(0.3, 1.0, 0.0), (0.1, 1.0, 0.0), (0.3, 2.0, 0.0)]
    settings += [(0.3, 1.0, args.damping)] if args.damping else []
    rings = [ringing(v, k, args.level, c, z) for v in args.speeds
             for k, c, z in settings] if args.ringing else []
    command = ("python bench/axis_stagnation.py --speeds "
               + " ".join(f"{v:g}" for v in args.speeds) + f" --tend {args.tend:g} "
               f"--level {args.level}" + (" --variants" if args.variants else "")
               + (" --ringing" if args.ringing else "")
               + (f" --damping {args.damping:g}" if args.damping else ""))
    out = DATA / "axis_stagnation.json"
    out.write_text(json.dumps({"command": command, "level": args.level, "runs": runs,
                               "variants": variants, "plate": plate,
                               "plate_dx": PLATE_DX, "ringing": rings}, indent=1))
    for r in variants:
        print(f"{r['v']:6g} m/s {r['variant']:36s} stopped {r['stopped_ns']} embedded "
              f"{r['embedded_max']} mixed {r['axis_mixed']} drift {r['energy_drift_percent']}")
    for r in plate:
        print(f"plate impact {r['variant']:36s} plateau error by row "
              + " ".join(f"{e:+.4f}" for e in r["plateau_error"]))
    for r in rings:
        print(f"ringing {r['v']:6g} m/s kappa1 {r['kappa1']} stiffness {r['stiffness']}: "
              f"period {r['period_ns']} ns "
              f"(contact springs {r['contact_period_ns']:.3f} ns), RMS {r['rms_m_s']:.0f} m/s")
    for r in runs:
        for row in r["rows"]:
            print(f"{r['v']:6g} m/s {row['t_ns']:5.2f} ns  T max {row['T_max_K']:6.0f} K  "
                  f"median {row['T_median_K']:6.0f} K  vz spread {row['vz_spread_m_s']:5.0f}  "
                  f"vr min {row['vr_min_m_s']:6.0f}  r min {row['r_min_um']:.3f} um")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
