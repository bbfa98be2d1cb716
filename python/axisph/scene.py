"""Impact scenes in a few lines: a particle (sphere or rod) of a library material hits a
plate or a rigid wall; the scene writes a readable LAMMPS deck, runs it with live progress
and sums it up.

    from axisph.scene import Particle, Plate, Scene
    scene = Scene(Particle("OFHC-Cu", diameter=10e-6, velocity=600.0),
                  Plate("Al6061-T6"), dx=0.5e-6, time=30e-9)
    result = scene.run("cu-on-al", nprocs=2)
    print(result.summary["energy_error"], result.summary["key_numbers"])

The clock is reset to zero at the first geometric contact; ``time`` is counted from it.
``axisph impact ...`` (:mod:`axisph.cli`) is the same from the command line.
"""

from __future__ import annotations

import json
import math
import re
import time as clock
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import materials
from .dump import Frame, read_dump
from .impact import axis_column
from .runner import Progress, duration, run_lammps
from .thermo import thermo_tables

# short names of the library's materials for the command line
ALIASES = {"Al": "Al-paper", "Ti": "Ti-paper", "Cu": "OFHC-Cu", "steel": "AISI4340",
           "4340": "AISI4340", "6061": "Al6061-T6", "42CrMo4": "42CrMo4", "W": "W", "Ni": "Ni",
           "CP-Ti": "CP-Ti"}
PARTICLE, TARGET = 1, 2
# default plate thickness in particle diameters: the paper's, and that under a particle
# denser than the plate
PAPER_PLATE, DENSE_PLATE = 0.5, 2.0
# the kernel support 2 h in spacings (h = 2 dx, pair_style axisph's default hfac): the gap
# between the bodies at the start, and the reach of a particle
SUPPORT = 4.0
# the fewest particles across the particle's diameter: one kernel support
MIN_CELLS = int(SUPPORT)
# the neighbour skin in spacings: a list lasts several steps
SKIN = 0.4
# dump columns under the names the scene's dumps give them (dump_modify colname)
FIX_COLUMNS = {3: "pressure", 4: "sig_zz", 5: "sig_rr", 6: "sig_tt", 7: "sig_zr",
               8: "von_mises", 9: "energy", 10: "yield"}
STATE_COLUMNS = ("d_rho", "d_temp", "d_epsp", "d_epsdotp", "d_qvisc")


def material_name(name: str) -> str:
    """The library name of a material given by its library name or a short alias."""
    if name in materials.names():
        return name
    if name in ALIASES:
        return ALIASES[name]
    raise KeyError(f"no material {name!r}: use one of {', '.join(materials.names())} or "
                   f"{', '.join(ALIASES)}")


@dataclass
class Particle:
    """The impacting body: a sphere of ``diameter`` or a rod (cylinder) of ``diameter``
    and ``length``, moving along -z at ``velocity`` (m/s) from ``temperature`` (K)."""

    material: str
    diameter: float
    velocity: float
    shape: str = "sphere"
    length: float | None = None
    temperature: float = 293.15

    def __post_init__(self) -> None:
        self.material = material_name(self.material)
        if self.shape not in ("sphere", "rod"):
            raise ValueError(f"shape must be sphere or rod, got {self.shape!r}")
        if self.shape == "rod" and not (self.length and self.length > 0.0):
            raise ValueError("a rod needs a length > 0")
        if not all(x > 0.0 and math.isfinite(x)
                   for x in (self.diameter, self.velocity, self.temperature)):
            raise ValueError("diameter, velocity and temperature must be > 0")
        _below_melting(self.material, self.temperature, "particle")

    @property
    def height(self) -> float:
        return self.diameter if self.shape == "sphere" else float(self.length)


@dataclass
class Plate:
    """The target plate, on a rigid frictionless base (fix axisph/wall); the radius
    defaults to 1.25 particle diameters, the thickness to 0.5 diameters (the paper's
    plate) for a particle no denser than the plate and to 2 diameters for a denser one,
    which goes deeper (a 10 um W particle at 700 m/s 7.7 um into Ti, through the paper's
    plate to its base)."""

    material: str
    radius: float | None = None
    thickness: float | None = None
    temperature: float = 293.15

    def __post_init__(self) -> None:
        self.material = material_name(self.material)
        for name in ("radius", "thickness"):
            value = getattr(self, name)
            if value is not None and not (value > 0.0 and math.isfinite(value)):
                raise ValueError(f"the plate {name} must be > 0, got {value!r}")
        if not (self.temperature > 0.0 and math.isfinite(self.temperature)):
            raise ValueError(f"the plate temperature must be > 0, got {self.temperature!r}")
        _below_melting(self.material, self.temperature, "plate")


def _below_melting(material: str, temperature: float, body: str) -> None:
    """A body must start solid: the strength and equation of state are those of a solid."""
    melting = materials.load(material).melting_temperature
    if temperature >= melting:
        raise ValueError(f"the {body} temperature {temperature:g} K is at or above the melting "
                         f"point of {material}, {melting:g} K")


@dataclass
class Wall:
    """A rigid frictionless wall (fix axisph/wall) as the target."""


# the numerical tensile cutoff of in.impact: below pmin (Pa) a material cavitates and its
# tension falls to 0 as the voids grow to ``voids`` of the matrix (pair_coeff ... pmin)
PMIN, VOIDS = -2.0e9, 0.1


@dataclass
class Scene:
    """A particle hitting a plate or a wall, at spacing ``dx``, for ``time`` after the first
    contact; dumps every ``dump_every`` (default a quarter of ``time``).

    ``tension``: "cutoff" (default, as in.impact) lets both materials cavitate below
    ``pmin`` (a numerical regularisation of the jet's tearing, not a spall strength);
    "none" gives them any tension. ``outside``: "remove" (default) removes and counts the
    fragments that leave the box (their energy stays in the balance), "stop" stops the run.
    ``contact_stiffness``: the scale of the penalty contact's stiffness (``pair_coeff 1 2
    contact stiffness``); above about 1000 m/s the default 1 can let the bodies pass through
    each other on the axis (docs/stability.md); 2 keeps Al and Ti apart at 1000 m/s with
    38 spacings across a 20 um particle, not with 75 or 100.
    ``contact_damping``: the share of critical damping of the penalty contact between the
    two bodies (``pair_coeff 1 2 contact damping``, 0 to 0.5, default 0), or of the rigid
    wall the particle hits (``fix axisph/wall ... damping``): 0.1 takes the ringing of the
    first rows at the contact to a tenth. The base under a plate is not damped.
    """

    particle: Particle
    target: Plate | Wall
    dx: float
    time: float
    conduction: bool = True
    dump_every: float | None = None
    pair_style: str = ""
    fix_keywords: str = ""
    tension: str = "cutoff"
    pmin: float = PMIN
    voids: float = VOIDS
    outside: str = "remove"
    contact_stiffness: float = 1.0
    contact_damping: float = 0.0

    def __post_init__(self) -> None:
        if not (self.dx > 0.0 and math.isfinite(self.dx)):
            raise ValueError(f"the spacing dx must be > 0, got {self.dx!r}")
        if self.particle.diameter / self.dx < MIN_CELLS - 1e-9:
            raise ValueError(f"the spacing dx {self.dx:g} m gives "
                             f"{self.particle.diameter / self.dx:.3g} particles across the "
                             f"{self.particle.diameter:g} m particle; at least {MIN_CELLS} are "
                             "needed")
        if not (self.time > 0.0 and math.isfinite(self.time)):
            raise ValueError(f"the time after contact must be > 0, got {self.time!r}")
        if self.dump_every is not None and not (self.dump_every > 0.0
                                                and math.isfinite(self.dump_every)):
            raise ValueError(f"the dump interval must be > 0, got {self.dump_every!r}")
        if not (self.contact_stiffness > 0.0 and math.isfinite(self.contact_stiffness)):
            raise ValueError(f"the contact stiffness must be > 0, got {self.contact_stiffness!r}")
        if not 0.0 <= self.contact_damping <= 0.5:
            raise ValueError(f"the contact damping must be in [0, 0.5], got "
                             f"{self.contact_damping!r}")
        if self.tension not in ("cutoff", "none"):
            raise ValueError(f"tension must be cutoff or none, got {self.tension!r}")
        if self.outside not in ("remove", "stop"):
            raise ValueError(f"outside must be remove or stop, got {self.outside!r}")
        if self.tension == "cutoff" and not (self.pmin <= 0.0 and self.voids > 0.0):
            raise ValueError(f"the tensile cutoff needs pmin <= 0 and voids > 0, got pmin "
                             f"{self.pmin!r}, voids {self.voids!r}")

    @classmethod
    def with_resolution(cls, particle: Particle, target: Plate | Wall, cells: int,
                        time: float, **keywords) -> Scene:
        """The scene with ``cells`` particles across the particle's diameter."""
        return cls(particle, target, particle.diameter / cells, time, **keywords)

    @property
    def plate(self) -> Plate | None:
        return self.target if isinstance(self.target, Plate) else None

    def plate_size(self) -> tuple[float, float]:
        """Radius and thickness of the plate, rounded to whole spacings."""
        d = self.particle.diameter
        radius = self.plate.radius or 1.25 * d
        denser = (materials.load(self.particle.material).rho0
                  > materials.load(self.plate.material).rho0)
        thickness = self.plate.thickness or (DENSE_PLATE if denser else PAPER_PLATE) * d
        return (math.ceil(radius / self.dx - 1e-9) * self.dx,
                math.ceil(thickness / self.dx - 1e-9) * self.dx)

    def deck(self) -> str:
        """The LAMMPS input of the scene."""
        return _deck(self)

    def run(self, out: str | Path, nprocs: int = 1,
            progress: Callable[[str], None] | None = None, timeout: float | None = None
            ) -> ImpactResult:
        """Write ``out/in.scene``, run it (``out/log.txt`` grows as it runs) and write
        ``out/summary.json``; ``progress`` receives a line of simulated time, share of the
        target time and estimated time left now and then."""
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "in.scene").write_text(self.deck())
        watcher = Progress(self.time, progress, start="axisph scene: contact")
        start = clock.perf_counter()
        result = run_lammps("in.scene", nprocs=nprocs, cwd=out, log=out / "log.txt",
                            on_line=watcher, timeout=timeout)
        wall = clock.perf_counter() - start
        summary = summarise(self, result.output, out / "scene.dump", wall)
        (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
        frames = read_dump(out / "scene.dump") if (out / "scene.dump").is_file() else []
        return ImpactResult(out, result.returncode, summary, frames, result.output)


@dataclass
class ImpactResult:
    """What a scene's run left: its folder, exit status, summary, dump frames, output."""

    folder: Path
    returncode: int
    summary: dict
    frames: list[Frame] = field(repr=False)
    output: str = field(repr=False)

    @property
    def thermo(self) -> dict[str, np.ndarray]:
        """The thermo table of the run after the first contact."""
        tables = thermo_tables(self.output)
        return tables[-1] if tables else {}


DECK = """# {title}
# written by axisph.scene; run with: lmp -in in.scene  (or mpirun -np N lmp -in in.scene)
# axisymmetric: x = r, y = z; the particle moves along -z; the clock is reset at the
# first geometric contact, t0 = gap / v

variable dx    equal {dx!r}
variable v     equal {v!r}
variable gap   equal {gap!r}       # 2 h between the particle's and the target's surfaces
variable tend  equal {tend!r}      # simulated time after the first contact
variable tdump equal {tdump!r}

units       si
dimension   2
atom_style  atomic
boundary    f f p
atom_modify map array
comm_style  tiled

lattice     sq ${{dx}} origin 0.5 0.5 0.0
region      box block 0 {xcells} {ylo} {ycells} -0.5 0.5
create_box  2 box
{particle_region}
{target_region}{coarse_split}create_atoms 1 region particle
{target_atoms}
group       particle type 1
group       target type 2
neighbor    $({skin}*v_dx) bin   # skin {skin} dx: a list lasts several steps
neigh_modify every 1 delay 0 check yes

fix         sph all axisph axisymmetric ${{dx}} outside {outside} {fix_keywords}
pair_style  axisph {pair_style}
# {particle_name}
pair_coeff  1 1 {particle_coeff}
# {target_name}
pair_coeff  2 2 {target_coeff}
pair_coeff  1 2 contact stiffness {stiffness!r}{damping}
set         group particle d_temp {t_particle!r}
{target_temperature}
velocity    particle set 0 -${{v}} 0 units box
balance     1.0 rcb
fix         balance all balance 200 1.1 rcb
# the rigid frictionless base under the plate (for the particle too, should it get
# through), or the wall the particle hits
fix         base all axisph/wall ylo {wall_at}{wall_damping}

compute     state all property/atom d_temp d_epsp
compute     tmax all reduce max c_state[1]
compute     kep particle ke/atom
compute     kepart particle reduce sum c_kep
variable    ke_particle equal 2*PI*c_kepart
thermo_style custom step time f_sph[1] f_sph[4] f_sph[6] f_sph[9] f_sph[15] f_sph[17] &
            c_tmax v_ke_particle
thermo_modify format float %.10g flush yes{lost}
thermo      {nthermo}
print       "axisph scene: dx ${{dx}} particle $(count(particle)) target $(count(target)) t0 $(v_gap/v_v)"

variable    done equal time>=v_gap/v_v
fix         stop all halt 1 v_done > 0 error continue
run         100000000
unfix       stop
reset_timestep 0 time 0.0
print       "axisph scene: contact, kinetic $(f_sph[4])"
dump        d all custom 1 scene.dump id type x y vx vy d_rho d_temp d_epsp d_epsdotp d_qvisc &
            f_sph[3] f_sph[4] f_sph[5] f_sph[6] f_sph[7] f_sph[8]
dump_modify d time yes every/time ${{tdump}} first yes format float %.10g &
            colname f_sph[3] pressure colname f_sph[4] sig_zz colname f_sph[5] sig_rr &
            colname f_sph[6] sig_tt colname f_sph[7] sig_zr colname f_sph[8] von_mises
variable    done equal time>=v_tend+0.1*v_tdump
fix         stop all halt 1 v_done > 0 error continue
run         100000000
print       "axisph scene: done at $(time)"
"""

# above this many particles the deck splits the box among the ranks by recursive bisection
# of a copy of the bodies at 8 times the spacing before it creates the atoms, so that each
# rank creates (and allocates room for) its share only; balance needs per-type masses (fix
# axisph gives the atoms their own) and a neighbour and ghost cutoff before the pair style
COARSE_SPLIT_ATOMS = 50000
COARSE_SPLIT = """# the ranks split the box on a copy of the bodies at 8 spacings first: each
# then creates (and allocates room for) its share of the atoms only
mass        * 1.0
neighbor    $({skin}*v_dx) bin
comm_modify cutoff $({support:g}*v_dx)
lattice     sq $(8*v_dx) origin 0.5 0.5 0.0
create_atoms 1 region particle
{target_atoms}balance     1.0 rcb
delete_atoms group all
comm_modify cutoff 0.0
lattice     sq ${{dx}} origin 0.5 0.5 0.0
"""


def _deck(scene: Scene) -> str:
    p, dx = scene.particle, scene.dx
    gap = SUPPORT * dx
    radius = 0.5 * p.diameter
    if p.shape == "sphere":
        centre = radius + gap
        region = f"region      particle sphere 0 {centre!r} 0 {radius!r} units box"
    else:
        region = (f"region      particle block 0 {radius!r} {gap!r} {gap + p.height!r} "
                  "-0.5 0.5 units box")
    plate = scene.plate
    conduction = scene.conduction
    pmat = materials.load(p.material)
    cutoff = (f" pmin {scene.pmin!r} {scene.voids!r}" if scene.tension == "cutoff" else "")
    if plate:
        pr, pt = scene.plate_size()
        tmat = materials.load(plate.material)
        rows = round(pt / dx)
        target_region = f"region      plate block 0 {round(pr / dx)} -{rows} 0 -0.5 0.5\n"
        target_atoms = "create_atoms 2 region plate"
        target_temperature = f"set         group target d_temp {plate.temperature!r}"
        width = max(pr, 2.5 * p.diameter)
        ylo, wall_at = f"-{rows}", "EDGE"
        target_name = tmat.description
        target_coeff = materials.pair_coeff_keywords(tmat, conduction=conduction) + cutoff
    else:
        # the wall at z = 0 under an empty target type (the same material as the particle)
        target_region, target_atoms, target_temperature = "", "", ""
        width = 2.5 * p.diameter if p.shape == "sphere" else 3.0 * p.diameter
        ylo, wall_at = "-4", "0.0"
        target_name = "(no target atoms: the particle hits the rigid wall at z = 0)"
        target_coeff = materials.pair_coeff_keywords(pmat, conduction=conduction) + cutoff
    top = gap + p.height + 0.25 * p.height + 8 * dx
    # the particles of the bodies, roughly: large scenes split the box among the ranks on
    # a coarse copy first
    area = (math.pi / 8.0 * p.diameter ** 2 if p.shape == "sphere" else radius * p.height)
    if plate:
        area += pr * pt
    coarse_split = ""
    if area / dx ** 2 > COARSE_SPLIT_ATOMS:
        coarse_split = COARSE_SPLIT.format(
            target_atoms=f"{target_atoms}\n" if target_atoms else "", skin=SKIN,
            support=SUPPORT)
    tdump = scene.dump_every or scene.time / 4.0
    steps_per_line = 20 if (width / dx) * (top / dx) < 2e5 else 50
    target = "a plate of " + plate.material if plate else "a rigid wall"
    return DECK.format(
        title=f"{p.material} {p.shape} (D = {p.diameter:g} m) at {p.velocity:g} m/s on "
              f"{target}, dx = {dx:g} m", skin=SKIN,
        dx=dx, v=p.velocity, gap=gap, tend=scene.time, tdump=tdump,
        xcells=math.ceil(width / dx) + 4, ylo=ylo, ycells=math.ceil(top / dx),
        particle_region=region, target_region=target_region, coarse_split=coarse_split,
        target_atoms=target_atoms, fix_keywords=scene.fix_keywords,
        pair_style=scene.pair_style, particle_name=pmat.description,
        particle_coeff=materials.pair_coeff_keywords(pmat, conduction=conduction) + cutoff,
        target_name=target_name, target_coeff=target_coeff, t_particle=p.temperature,
        target_temperature=target_temperature, wall_at=wall_at,
        nthermo=steps_per_line, outside=scene.outside, stiffness=scene.contact_stiffness,
        damping=f" damping {scene.contact_damping!r}" if scene.contact_damping else "",
        wall_damping=(f" damping {scene.contact_damping!r}"
                      if scene.contact_damping and not plate else ""),
        lost=" lost ignore" if scene.outside == "remove" else "")


ENERGY = re.compile(r"Fix axisph energy: change (\S+) less work of other forces (\S+) = drift "
                    r"(\S+)")
REMOVED = re.compile(r"Fix axisph: (\d+) atoms left the box in this run and were removed "
                     r"\(outside remove\): mass (\S+), kinetic energy (\S+), total energy "
                     r"(\S+?),? \(")


def summarise(scene: Scene, output: str, dump: Path, wall: float) -> dict:
    """The summary of a run: where it got to, why it stopped, its energy bookkeeping,
    particle counts and the key numbers of the last dump frame."""
    info = re.search(r"axisph scene: dx (\S+) particle (\d+) target (\d+) t0 (\S+)", output)
    error = next((ln.strip() for ln in output.splitlines() if "ERROR" in ln), None)
    tables = thermo_tables(output)
    contact = "axisph scene: contact" in output
    summary: dict = {
        "scene": _describe(scene),
        "particles": {"particle": int(info.group(2)), "target": int(info.group(3))}
        if info else {},
        "wall_time_s": wall,
        "stop_reason": error or ("" if "axisph scene: done" in output else "did not finish"),
        "reached_time": 0.0,
    }
    if not (tables and contact):
        return summary
    after = tables[-1]
    ke0 = float(after["f_sph[4]"][0])
    # the contact run's closing energy line; a run stopped by an error has none, and its
    # last thermo row gives the drift over the watchdog's reference (the largest kinetic
    # energy so far, that at contact for an impact)
    drifts = ENERGY.findall(output.split("axisph scene: contact", 1)[1])
    # the time the run got to: that of its last line, of its error or of its last thermo row
    done = re.search(r"axisph scene: done at (\S+)", output)
    stopped = re.search(r"\(t = (\S+?)\)", error or "")
    summary["reached_time"] = float(done.group(1) if done else stopped.group(1) if stopped
                                    else after["Time"][-1])
    summary["kinetic_energy_at_contact"] = ke0
    summary["energy_error"] = (float(drifts[-1][2]) / ke0 if drifts
                               else float(after["f_sph[15]"][-1]))
    summary["viscous_heat_of_KE0"] = float((after["f_sph[9]"][-1] - after["f_sph[9]"][0]) / ke0)
    summary["eroded_particles"] = int(after["f_sph[17]"][-1])
    # fragments that left the box (outside remove), counted over the contact run; their
    # energy is in the balance of energy_error
    removed = REMOVED.findall(output.split("axisph scene: contact", 1)[1])
    summary["removed_particles"] = int(removed[-1][0]) if removed else 0
    summary["removed_energy_of_KE0"] = float(removed[-1][3]) / ke0 if removed else 0.0
    kp = after["v_ke_particle"]
    moving = np.nonzero(kp > 0.02 * kp[0])[0]
    summary["flow_stops_s"] = (float(after["Time"][moving[-1]])
                               if moving.size and moving[-1] < len(kp) - 1 else None)
    if dump.is_file():
        frames = read_dump(dump)
        if frames:
            summary["key_numbers"] = key_numbers(frames[-1], scene)
            summary["key_numbers"]["time_s"] = frames[-1].time
            depth = penetration_depth(frames)
            if depth is not None:
                summary["key_numbers"]["penetration_depth_m"] = depth
            summary["warnings"] = warnings(frames, scene)
    return summary


def warnings(frames: list[Frame], scene: Scene) -> list[str]:
    """What the dump frames show of a scene that does not model what it claims: a particle
    that has gone through its plate to the rigid base squeezes the plate's remainder into a
    film that heats numerically."""
    out = []
    if not scene.plate:
        return out
    _, thickness = scene.plate_size()
    for frame in frames:
        part = frame["type"] == PARTICLE
        gap = float(frame["y"][part].min()) + thickness
        if gap < SUPPORT * scene.dx:
            out.append(f"at {duration(frame.time)} the particle's lowest atom is "
                       f"{gap / scene.dx:.1f} spacings above the rigid base under the "
                       f"{1e6 * thickness:g} um plate (within a kernel support): the particle "
                       "has gone through the plate, and the film of plate left under it "
                       "heats numerically; give a thicker plate (--plate-thickness)")
            break
    return out


def penetration_depth(frames: list[Frame]) -> float | None:
    """How far the particle's lowest atom got below the plate's highest atom of the first
    frame, the largest over the frames (m); None without a plate."""
    plate = frames[0]["type"] == TARGET
    if not plate.any():
        return None
    top = float(frames[0]["y"][plate].max())
    return max(top - float(f["y"][f["type"] == PARTICLE].min()) for f in frames)


def key_numbers(frame: Frame, scene: Scene) -> dict[str, float]:
    """Shape, temperatures and plastic strain of one dump frame (SI units: m, K)."""
    dx = scene.dx
    part = frame["type"] == PARTICLE
    r, z, temp, epsp = frame["x"], frame["y"], frame["d_temp"], frame["d_epsp"]
    out = {
        "particle_height_m": float(z[part].max() - z[part].min() + dx),
        "particle_radius_max_m": float(r[part].max() + 0.5 * dx),
        "particle_radius_p99_m": float(np.percentile(r[part], 99.0) + 0.5 * dx),
        "particle_T_max_K": float(temp[part].max()),
        "particle_T_p95_K": float(np.percentile(temp[part], 95.0)),
        "particle_epsp_mean": float(epsp[part].mean()),
        "particle_epsp_p95": float(np.percentile(epsp[part], 95.0)),
        "particle_epsp_max": float(epsp[part].max()),
    }
    # the axial stress at the contact on the axis: the particle's axis column (r < 1.5 dx)
    # within 2 spacings of its lowest point
    column = part & axis_column(frame, 1.5 * dx)
    if "sig_zz" in frame.columns and column.any():
        bottom = column & (z < z[column].min() + 2.0 * dx)
        out["interface_sig_zz_axis_Pa"] = float(frame["sig_zz"][bottom].mean())
    target = frame["type"] == TARGET
    if target.any():
        out.update({
            "target_T_max_K": float(temp[target].max()),
            "target_heating_p99_K": float(np.percentile(temp[target], 99.0)
                                          - scene.target.temperature),
            "target_epsp_max": float(epsp[target].max()),
            "jet_particles": int(np.sum(r[part] > r[target].max())),
        })
    return out


KEY_LABELS = {
    "particle_height_m": ("particle height", "um", 1e6),
    "particle_radius_max_m": ("particle radius, largest", "um", 1e6),
    "particle_radius_p99_m": ("particle radius, 99th percentile", "um", 1e6),
    "particle_T_max_K": ("particle temperature, largest", "K", 1.0),
    "particle_T_p95_K": ("particle temperature, 95th percentile", "K", 1.0),
    "particle_epsp_mean": ("particle eq. plastic strain, mean", "", 1.0),
    "particle_epsp_p95": ("particle eq. plastic strain, 95th percentile", "", 1.0),
    "particle_epsp_max": ("particle eq. plastic strain, largest", "", 1.0),
    "interface_sig_zz_axis_Pa": ("axial stress on the axis at the contact", "GPa", 1e-9),
    "target_T_max_K": ("target temperature, largest", "K", 1.0),
    "target_heating_p99_K": ("target heating, 99th percentile", "K", 1.0),
    "target_epsp_max": ("target eq. plastic strain, largest", "", 1.0),
    "jet_particles": ("particle atoms beyond the plate's rim", "", 1.0),
    "penetration_depth_m": ("particle depth below the plate's top, largest", "um", 1e6),
}


def key_table(summary: dict) -> str:
    """The key numbers of a summary as a text table with units and definitions."""
    lines = [f"reached {duration(summary.get('reached_time', 0.0))} after contact"
             + (f" (stopped: {summary['stop_reason']})" if summary.get("stop_reason") else "")]
    if "energy_error" in summary:
        lines.append(f"energy error: {100 * summary['energy_error']:.3f} % of the kinetic "
                     "energy at contact")
    if summary.get("removed_particles"):
        lines.append(f"fragments that left the box and were removed: "
                     f"{summary['removed_particles']} "
                     f"({100 * summary['removed_energy_of_KE0']:.3f} % of that energy)")
    if "viscous_heat_of_KE0" in summary:
        lines.append(f"heat of the artificial viscosity: "
                     f"{100 * summary['viscous_heat_of_KE0']:.1f} % of it")
    lines += [f"WARNING: {text}" for text in summary.get("warnings", [])]
    for key, value in summary.get("key_numbers", {}).items():
        if key in KEY_LABELS:
            label, unit, scale = KEY_LABELS[key]
            lines.append(f"{label:48s} {value * scale:12.4g} {unit}")
    return "\n".join(lines)


def _describe(scene: Scene) -> dict:
    data = asdict(scene)
    data["target"] = {"kind": "plate", **asdict(scene.target)} if scene.plate else {
        "kind": "wall"}
    return data
