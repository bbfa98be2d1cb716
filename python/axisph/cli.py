"""The ``axisph`` command.

    axisph impact --particle Cu --substrate Al --diameter 10e-6 --velocity 600 \\
                  --dx 0.5e-6 --time 30e-9 --np 2 --out cu-on-al
    axisph impact --particle 4340 --shape rod --diameter 6e-3 --length 20e-3 \\
                  --substrate wall --velocity 250 --cells 30 --time 60e-6 --out rod
    axisph export cu-on-al            (the dump as VTU files and a ParaView .pvd)
    axisph materials                  (the materials library)
    axisph trim-dump impact.dump 5000 (frames after step 5000 dropped, before a resume)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import materials
from .dump import read_dump, trim_dump
from .fields import QUANTITIES, field_figure, write_vtu_series
from .scene import ALIASES, PMIN, Particle, Plate, Scene, Wall, key_table


def _impact_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "impact", help="run a particle impact on a plate or a rigid wall",
        description="Write, run and sum up an axisymmetric impact: a sphere or rod of a "
        "library material hits a plate (on a rigid frictionless base) or a rigid wall. "
        "DIR gets in.scene (a LAMMPS deck you can run by hand), log.txt (growing as it "
        "runs), scene.dump, summary.json, figures (fields_*.png) and vtu/scene.pvd. The "
        "clock starts at the first contact. Materials: "
        + ", ".join(materials.names()) + "; short names: "
        + ", ".join(f"{k} = {v}" for k, v in ALIASES.items()) + ".")
    p.add_argument("--particle", required=True, help="material of the particle")
    p.add_argument("--substrate", required=True,
                   help="material of the plate, or 'wall' for a rigid frictionless wall")
    p.add_argument("--shape", choices=["sphere", "rod"], default="sphere")
    p.add_argument("--diameter", type=float, required=True, help="particle diameter (m)")
    p.add_argument("--length", type=float, help="rod length (m), for --shape rod")
    p.add_argument("--velocity", type=float, required=True, help="impact speed (m/s)")
    res = p.add_mutually_exclusive_group(required=True)
    res.add_argument("--dx", type=float, help="particle spacing (m)")
    res.add_argument("--cells", type=int, help="particles across the particle's diameter")
    p.add_argument("--time", type=float, required=True,
                   help="simulated time after the first contact (s)")
    p.add_argument("--dump-every", type=float, help="dump interval (s; default time / 4)")
    p.add_argument("--particle-temperature", type=float, default=293.15, help="(K)")
    p.add_argument("--substrate-temperature", type=float, default=293.15, help="(K)")
    p.add_argument("--plate-radius", type=float, help="(m; default 1.25 diameters)")
    p.add_argument("--plate-thickness", type=float,
                   help="(m; default 0.5 diameters, the paper's plate; 2 diameters under a "
                        "particle denser than the plate)")
    p.add_argument("--no-conduction", action="store_true", help="switch heat conduction off")
    p.add_argument("--tension", choices=["cutoff", "none"], default="cutoff",
                   help="cutoff (default): both materials cavitate below --pmin, a numerical "
                        "regularisation of tearing jets; none: any tension")
    p.add_argument("--pmin", type=float, default=PMIN,
                   help=f"tensile cutoff (Pa; default {PMIN:g})")
    p.add_argument("--outside", choices=["remove", "stop"], default="remove",
                   help="a fragment leaving the box is removed and counted (default) or stops "
                        "the run")
    p.add_argument("--contact-stiffness", type=float, default=1.0,
                   help="scale of the penalty contact's stiffness (default 1; above about "
                        "1000 m/s the default can let the bodies pass through each other on "
                        "the axis: docs/stability.md)")
    p.add_argument("--contact-damping", type=float, default=0.0,
                   help="share of critical damping of the penalty contact between the bodies "
                        "or with the rigid wall (0 to 0.5, default 0; 0.1 takes the ringing of "
                        "the first rows at the contact to a tenth: docs/stability.md)")
    p.add_argument("--pair-style", default="", help="extra pair_style axisph keywords")
    p.add_argument("--fix", default="", help="extra fix axisph keywords")
    p.add_argument("--np", type=int, default=1, help="MPI ranks")
    p.add_argument("--out", type=Path, required=True, help="output folder DIR")
    p.add_argument("--deck-only", action="store_true", help="write DIR/in.scene and stop")
    p.set_defaults(func=_impact)


def scene_of(args: argparse.Namespace) -> Scene:
    """The scene the arguments of ``axisph impact`` describe."""
    particle = Particle(args.particle, args.diameter, args.velocity, shape=args.shape,
                        length=args.length, temperature=args.particle_temperature)
    if args.substrate == "wall":
        target = Wall()
    else:
        target = Plate(args.substrate, radius=args.plate_radius, thickness=args.plate_thickness,
                       temperature=args.substrate_temperature)
    if args.cells is not None and args.cells < 1:
        raise ValueError(f"--cells must be at least 1, got {args.cells}")
    dx = args.dx if args.dx is not None else args.diameter / args.cells
    return Scene(particle, target, dx, args.time, conduction=not args.no_conduction,
                 dump_every=args.dump_every, pair_style=args.pair_style,
                 fix_keywords=args.fix, tension=args.tension, pmin=args.pmin,
                 outside=args.outside, contact_stiffness=args.contact_stiffness,
                 contact_damping=args.contact_damping)


def _impact(args: argparse.Namespace) -> int:
    try:
        if args.np < 1:
            raise ValueError(f"--np must be at least 1, got {args.np}")
        scene = scene_of(args)
    except (KeyError, ValueError) as err:
        print(f"axisph impact: {err}", file=sys.stderr)
        return 2
    if args.deck_only:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "in.scene").write_text(scene.deck())
        print(f"wrote {args.out / 'in.scene'}")
        return 0
    print(f"axisph impact: {args.out / 'in.scene'} on {args.np} rank(s)", flush=True)
    result = scene.run(args.out, nprocs=args.np, progress=lambda s: print(s, flush=True))
    if result.frames:
        for key in QUANTITIES:
            field_figure(result.frames, key, args.out / f"fields_{key}.png", scene.dx)
        write_vtu_series(result.frames, args.out / "vtu", "scene")
    print(key_table(result.summary))
    print(f"summary: {args.out / 'summary.json'}")
    return 0 if result.returncode == 0 and not result.summary.get("stop_reason") else 1


def _export(args: argparse.Namespace) -> int:
    dump = args.folder / args.dump
    if not dump.is_file():
        print(f"axisph export: no {dump}", file=sys.stderr)
        return 2
    pvd = write_vtu_series(read_dump(dump), args.folder / "vtu", dump.stem)
    print(f"wrote {pvd}")
    return 0


def _trim(args: argparse.Namespace) -> int:
    dropped = trim_dump(args.dump, args.step)
    print(f"axisph trim-dump: {dropped} frame(s) after step {args.step} dropped from "
          f"{args.dump}")
    return 0


def _materials(args: argparse.Namespace) -> int:
    for name in materials.names():
        m = materials.load(name)
        print(f"{name:12s} rho0 {m.rho0:7.0f}  K {m.bulk_modulus / 1e9:6.1f} GPa  "
              f"G {m.shear_modulus / 1e9:5.1f} GPa  Tm {m.melting_temperature:6.0f} K  "
              f"{m.description}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="axisph", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    _impact_parser(sub)
    e = sub.add_parser("export", help="write a dump as VTU files and a ParaView .pvd")
    e.add_argument("folder", type=Path)
    e.add_argument("--dump", default="scene.dump")
    e.set_defaults(func=_export)
    t = sub.add_parser("trim-dump", help="drop the frames of a dump after a time step (before "
                       "a run resumed from that step's restart file appends to it)")
    t.add_argument("dump", type=Path)
    t.add_argument("step", type=int)
    t.set_defaults(func=_trim)
    m = sub.add_parser("materials", help="list the materials library")
    m.set_defaults(func=_materials)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
