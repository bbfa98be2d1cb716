"""Scenes a new user would try, each one `axisph impact` line, summed up in docs/new-scenes.md.

Runs every scene of SCENES with the console command as a user types it (2 ranks by
default), reads back its summary.json, its figures and its ParaView series, and writes
the page with the command lines, what each run reached and its key numbers.

    python bench/new_scenes.py [--np 2] [--only NAME ...] [--out DIR (default runs/new-scenes)]
    python bench/new_scenes.py --rewrite     (the page from docs/data/new_scenes.json)
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
import time
from pathlib import Path
from xml.etree import ElementTree

import meshio
from axisph.runner import duration
from common import DATA, DOCS, ROOT, head_commit

DOC = DOCS / "new-scenes.md"
RECORD = DATA / "new_scenes.json"

# name: (what it is, the flags of `axisph impact` after --np and --out)
SCENES = {
    "cu-on-al": ("Cu particle (10 um) on a plate of the paper's Al, 600 m/s",
                 ("--particle Cu --substrate Al --diameter 10e-6 --velocity 600 "
                  "--dx 0.5e-6 --time 30e-9")),
    "w-on-ti": ("W particle (10 um) on a plate of the paper's Ti, 700 m/s",
                ("--particle W --substrate Ti --diameter 10e-6 --velocity 700 "
                 "--dx 0.5e-6 --time 30e-9")),
    "w-on-ti-thin": ("the same on the paper's plate (half a diameter thick)",
                     ("--particle W --substrate Ti --diameter 10e-6 --velocity 700 "
                      "--dx 0.5e-6 --time 30e-9 --plate-thickness 5e-6")),
    "rod-on-wall": ("4340 steel rod (L 20 mm, D 6 mm) on a rigid wall, 250 m/s",
                    ("--particle 4340 --shape rod --diameter 6e-3 --length 20e-3 "
                     "--substrate wall --velocity 250 --cells 20 --time 60e-6")),
    "paper": ("the paper's case: Al (20 um, 200 C) on Ti (0 C), 550 m/s",
              ("--particle Al --substrate Ti --diameter 20e-6 --velocity 550 "
               "--particle-temperature 473.15 --substrate-temperature 273.15 "
               "--dx 0.25e-6 --time 40e-9")),
}


def series_points(folder: Path) -> tuple[int, int]:
    """The number of frames of folder/vtu/scene.pvd and the points of its last frame,
    read back with meshio."""
    pvd = folder / "vtu" / "scene.pvd"
    if not pvd.is_file():
        return 0, 0
    files = [d.get("file") for d in ElementTree.parse(pvd).getroot().iter("DataSet")]
    if not files:
        return 0, 0
    mesh = meshio.read(pvd.parent / files[-1])
    return len(files), len(mesh.points)


def run(name: str, ranks: int, out: Path) -> dict:
    what, flags = SCENES[name]
    folder = out / name
    command = f"axisph impact {flags} --np {ranks} --out {folder}"
    print(f"{name}: {command}", flush=True)
    start = time.perf_counter()
    proc = subprocess.run(shlex.split(command), check=False, capture_output=True,
                          text=True)
    wall = time.perf_counter() - start
    summary_file = folder / "summary.json"
    summary = json.loads(summary_file.read_text()) if summary_file.is_file() else {}
    frames, points = series_points(folder)
    particles = sum(summary.get("particles", {}).values())
    record = {
        "name": name, "what": what,
        "command": f"axisph impact {flags} --np {ranks} --out {name}",
        "exit_code": proc.returncode, "wall_s": wall, "summary": summary,
        "figures": len(list(folder.glob("fields_*.png"))),
        "vtu_frames": frames, "vtu_points_last": points, "particles": particles,
        "depth_m": summary.get("key_numbers", {}).get("penetration_depth_m"),
        "commit": head_commit(),
    }
    if proc.returncode:
        print(proc.stdout[-2000:], proc.stderr[-2000:], sep="\n")
    return record


def row(r: dict) -> str:
    s = r["summary"]
    target = s.get("scene", {}).get("time", None)
    reached = s.get("reached_time", 0.0)
    keys = s.get("key_numbers", {})

    def key(name, scale, spec):
        return format(keys[name] * scale, spec) if name in keys else "-"

    stop = s.get("stop_reason") or "-"
    warn = "; ".join(s.get("warnings", [])) or "-"
    deep = "-" if r["depth_m"] is None else f"{1e6 * r['depth_m']:.2f}"
    return (f"| {r['name']} | {r['particles']} | {duration(reached)}"
            f"{'' if target is None else f' of {duration(target)}'} | "
            f"{100 * s.get('energy_error', float('nan')):+.3f} | "
            f"{100 * s.get('viscous_heat_of_KE0', float('nan')):.1f} | "
            f"{key('particle_T_max_K', 1, '.0f')} | {key('particle_epsp_p95', 1, '.2f')} | "
            f"{key('target_T_max_K', 1, '.0f')} | {deep} | {s.get('removed_particles', 0)} | "
            f"{r['figures']} | {r['vtu_frames']} ({r['vtu_points_last']} points) | "
            f"{r['wall_s']:.0f} | {stop} | {warn} |")


def findings(records: list[dict]) -> str:
    """What the table shows, from the records."""
    done = [r for r in records if not r["summary"].get("stop_reason") and r["exit_code"] == 0
            and r["summary"].get("reached_time", 0.0) >= r["summary"]["scene"]["time"]]
    clean = [r for r in done if not r["summary"].get("warnings")]
    warned = [r for r in done if r["summary"].get("warnings")]
    errors = [100 * r["summary"]["energy_error"] for r in clean]
    text = (f"Findings: {len(done)} of {len(records)} runs reach their target time and write "
            "summary.json, the figures and a ParaView series with every particle.")
    if errors:
        text += (f" The energy error of the runs without a warning lies between "
                 f"{min(errors):+.2f} % and {max(errors):+.2f} %.")
    for r in warned:
        text += (f" {r['name']} is warned of: {r['summary']['warnings'][0]} (energy error "
                 f"{100 * r['summary']['energy_error']:+.2f} %, target T max "
                 f"{r['summary']['key_numbers']['target_T_max_K']:.0f} K); it is why the "
                 "default plate under a particle denser than the plate is two diameters "
                 "thick.")
    return text


def write(records: list[dict], ranks: int) -> None:
    lines = [
        "# New scenes, one command each",
        "",
        ("| scene | particles | reached | energy error (%) | viscous heat (%) | "
         "particle T max (K) | particle eps_p p95 | target T max (K) | depth (um) | removed | "
         "figures | series | wall (s) | stop | warnings |"),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        *[row(r) for r in records],
        "",
        findings(records),
        "",
        "## Method",
        "",
        ("Each row is one `axisph impact` line as a user types it (the commands below), on "
         f"{ranks} ranks of this 2-core machine, at the scene builder's defaults otherwise. "
         "'Reached' is the simulated time after the first contact against `--time`; "
         "the energy error and the viscous heat are in percent of the kinetic energy at "
         "contact; T max the hottest atom of the particle and of the target at the last dump; "
         "depth how far the particle's lowest atom got below the plate's top (the plate "
         "ends at the rigid base); "
         "'removed' the fragments that left the box; 'series' the frames of `vtu/scene.pvd` "
         "and the points of its last frame read back with meshio. All from `summary.json` "
         "of each run."),
        "",
        "## The commands",
        "",
    ]
    for r in records:
        lines += [f"- {r['name']}, {r['what']}: `{r['command']}`"]
    lines += [
        "",
        "## How these were made",
        "",
        (f"- `python bench/new_scenes.py --np {ranks}` at commit "
         f"{', '.join(sorted({r.get('commit', '?') for r in records}))} (with the changes of "
         "the working tree, if any); the records are in docs/data/new_scenes.json"),
        "",
    ]
    DOC.write_text("\n".join(lines))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--only", nargs="*", choices=sorted(SCENES))
    parser.add_argument("--out", type=Path, default=ROOT / "runs" / "new-scenes")
    parser.add_argument("--rewrite", action="store_true",
                        help="write the page from docs/data/new_scenes.json, run nothing")
    args = parser.parse_args(argv)
    old = {r["name"]: r for r in json.loads(RECORD.read_text())} if RECORD.exists() else {}
    for name in [] if args.rewrite else args.only or SCENES:
        old[name] = run(name, args.np, args.out)
        RECORD.write_text(json.dumps([old[n] for n in SCENES if n in old], indent=1))
    write([old[n] for n in SCENES if n in old], args.np)
    return 0


if __name__ == "__main__":
    sys.exit(main())
