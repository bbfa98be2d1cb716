"""Where the heat of the particle's axis column comes from: the Al particles of the axis
column at the interface against those of a ring further out, their heating and the part
of it the artificial viscosity gave, at three speeds.

    python bench/axis_heat.py [--speeds 550 1000 1500] [--levels 2] [--tend 3e-9]
                              [--contacts 1:0.1] [--variants NAME ...]

examples/stability-map/in.map (Al on Ti, at each level, the map's defaults) to --tend after
contact, with each contact of --contacts (STIFFNESS:DAMPING, in.map's cstiff and cdamp; the
default damps the contact at 0.1 of critical, which lets the faster runs at level 2 go on);
a run that stops is shown at its last frame. --variants: the pair styles of
bench/axis_stagnation.py (VARIANTS, by name) run in place of in.map's, each at every level,
speed and contact given (without it, in.map's own). At the
end: the axis column (Al within 1 um of the axis and of the lowest Al particle there) and
the ring (Al at r = 3-5 um within 1 um of the lowest Al particle there): the median rise of
the temperature over the start (473.15 K), the median heat of the viscosity as a
temperature (qvisc / c_v), the share of the viscosity in the heat of the region (the sum of
qvisc / c_v over the sum of the rises), and the median equivalent plastic strain. Writes
docs/data/axis_heat.json (shown on docs/stability.md by bench/stability_report.py).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
from axis_stagnation import DECK, DEFAULT, PAIR_STYLE, VARIANTS, interface_band
from axisph.dump import read_dump
from axisph.runner import run_lammps
from common import DATA, checked, head_commit

START, CV = 473.15, 880.0    # the particle's start temperature and specific heat (in.map)
REGIONS = {"axis column (r < 1 um)": (0.0, 1e-6), "ring (3 < r < 5 um)": (3e-6, 5e-6)}


def region_row(frame, rlo: float, rhi: float) -> dict:
    sel = interface_band(frame, rlo, rhi)
    rise = frame["d_temp"][sel] - START
    viscous = frame["d_qvisc"][sel] / CV
    return {"particles": int(sel.sum()), "rise_K": float(np.median(rise)),
            "viscous_K": float(np.median(viscous)),
            "viscous_share": float(np.sum(viscous) / np.sum(rise)),
            "epsp": float(np.median(frame["d_epsp"][sel]))}


def run(speed: float, level: int, tend: float, stiffness: float, damping: float,
        variant: str = DEFAULT) -> dict:
    """The regions at the end, or at the last frame before the run stopped (its error line
    kept), with the pair style of VARIANTS[variant]."""
    text = DECK.read_text()
    assert PAIR_STYLE + "\n" in text, "in.map's pair style changed"
    text = text.replace(PAIR_STYLE + "\n", VARIANTS[variant] + "\n")
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.map"
        deck.write_text(text)
        result = run_lammps(deck, cwd=Path(tmp), timeout=None, variables={
            "v": speed, "level": level, "tend": tend, "tdump": 0.5e-9, "cstiff": stiffness,
            "cdamp": damping,
            "dump": "map.dump"})
        frames = read_dump(Path(tmp) / "map.dump") if (Path(tmp) / "map.dump").exists() else []
        if len(frames) < 2:
            checked(result)
            raise SystemExit(f"{speed:g} m/s, level {level}: no frame after the contact")
        frame = frames[-1]
    stop = next((ln for ln in (result.error or "").splitlines() if ln.startswith("ERROR")), "")
    return {"speed": speed, "level": level, "stiffness": stiffness, "damping": damping,
            "variant": variant,
            "t_ns": 1e9 * frame.time,
            "stopped": stop if not result.ok else "",
            "regions": {name: region_row(frame, *span) for name, span in REGIONS.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+", default=[550.0, 1000.0, 1500.0])
    parser.add_argument("--levels", type=int, nargs="+", default=[2])
    parser.add_argument("--tend", type=float, default=3e-9)
    parser.add_argument("--contacts", nargs="+", default=["1:0.1"])
    parser.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=[DEFAULT])
    parser.add_argument("--json", type=Path, default=DATA / "axis_heat.json")
    args = parser.parse_args()
    command = ("python bench/axis_heat.py --speeds " + " ".join(f"{s:g}" for s in args.speeds)
               + " --levels " + " ".join(map(str, args.levels))
               + f" --tend {args.tend:g} --contacts " + " ".join(args.contacts)
               + ("" if args.variants == [DEFAULT] else
                  " --variants " + " ".join(f"'{v}'" for v in args.variants))
               + ("" if args.json == DATA / "axis_heat.json" else f" --json {args.json}"))
    contacts = [tuple(float(v) for v in c.split(":")) for c in args.contacts]
    runs = []
    for level in args.levels:
        for speed in args.speeds:
            for stiffness, damping in contacts:
                for variant in args.variants:
                    runs.append(run(speed, level, args.tend, stiffness, damping, variant))
                    report(runs[-1])
    args.json.write_text(json.dumps(
        {"command": command, "commit": head_commit(), "tend": args.tend, "runs": runs},
        indent=1) + "\n")


def report(run: dict) -> None:
    for name, r in run["regions"].items():
        print(f"level {run['level']} {run['speed']:g} m/s stiffness {run['stiffness']:g} "
              f"damping {run['damping']:g} {run['variant']} {name}: at {run['t_ns']:.1f} ns rise "
              f"{r['rise_K']:.0f} K, viscous {r['viscous_K']:.0f} K, share "
              f"{r['viscous_share']:.2f}, eps_p {r['epsp']:.2f}", flush=True)


if __name__ == "__main__":
    main()
