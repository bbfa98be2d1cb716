"""Key numbers of the Al-on-Ti impact (cases M1 and M2) from its dumps and log, and
what the paper reports for them."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .dump import Frame
from .thermo import Thermo

T_C = 273.15
R_STAR = 9e-6
AL, TI = 1, 2

# rows of the plate per level of examples/cold-spray-al-ti/in.impact: the spacing is
# 10 um / rows
PLATE_ROWS = {1: 25, 2: 38, 3: 50, 4: 75, 5: 100, 6: 150, 7: 200, 8: 300}


def spacing(level: int) -> float:
    """Particle spacing of the impact deck at a level of the paper's ladder (m)."""
    return 10e-6 / PLATE_ROWS[level]


def frame_at(frames: list[Frame], t: float) -> Frame:
    """The dump frame closest in time to t."""
    return min(frames, key=lambda f: abs(f.time - t))


def axis_column(frame: Frame, dx: float) -> np.ndarray:
    """Atoms closer to the axis than dx."""
    return frame["x"] < dx


def interface_height(frame: Frame, r: float, dx: float) -> float:
    """Height of the plate surface at radius r: the highest Ti particle there."""
    sel = (frame["type"] == TI) & (np.abs(frame["x"] - r) < dx)
    return float(frame["y"][sel].max())


@dataclass
class KeyNumbers:
    """The quantities the paper reports for the impact, with their definitions."""

    values: dict[str, float] = field(default_factory=dict)

    def __getitem__(self, key: str) -> float:
        return self.values[key]


def _at_r_star(f20: Frame, dx: float) -> dict[str, float]:
    """The hottest Al at r* and the thickness of its hot layer, at 20 ns."""
    out: dict[str, float] = {}
    al = f20["type"] == AL
    section = al & (np.abs(f20["x"] - R_STAR) < 0.75 * dx)
    temp = f20["d_temp"][section]
    out["T_max_rstar_20ns_C"] = float(temp.max() - T_C)
    bulk = float(np.median(temp))
    hot = temp > bulk + 0.5 * (temp.max() - bulk)
    z = f20["y"][section][hot]
    out["hot_layer_nm"] = float((z.max() - z.min() + dx) * 1e9)
    out["T_max_al_20ns_C"] = float(f20["d_temp"][al].max() - T_C)
    return out


def _interface_layer(f20: Frame, dx: float, fix: str) -> dict[str, float]:
    """Plastic strain and von Mises stress of the Al layer next to the interface (5 < r <
    13 um, 1 um thick) against the rest of the particle, at 20 ns."""
    al = f20["type"] == AL
    r, zz = f20["x"], f20["y"]
    band = al & (r > 5e-6) & (r < 13e-6)
    layer = np.zeros_like(band)
    for k in np.where(band)[0]:
        column = al & (np.abs(r - r[k]) < 0.5 * dx)
        layer[k] = zz[k] - zz[column].min() < 1e-6
    rest = al & ~layer
    von_mises = f20[f"f_{fix}[8]"]
    return {"epsp_layer_20ns": float(np.mean(f20["d_epsp"][layer])),
            "epsp_layer_p95_20ns": float(np.percentile(f20["d_epsp"][layer], 95.0)),
            "epsp_layer_max_20ns": float(np.max(f20["d_epsp"][layer])),
            "epsp_rest_20ns": float(np.mean(f20["d_epsp"][rest])),
            "vm_layer_over_rest_20ns": float(np.mean(von_mises[layer])
                                             / np.mean(von_mises[rest]))}


def _interface_stress(f10: Frame, dx: float, fix: str) -> float:
    """Mean sig_zz (GPa) on the axis within 1.5 spacings of the plate surface."""
    ax = axis_column(f10, 1.5 * dx)
    zi = interface_height(f10, 0.5 * dx, dx)
    near = ax & (np.abs(f10["y"] - zi) < 1.5 * dx)
    return float(np.mean(f10[f"f_{fix}[4]"][near]) / 1e9)


# the window of the time-averaged axial stress at the interface (s after contact)
STRESS_WINDOW = (8e-9, 12e-9)


def _windowed_interface_stress(axis: list[Frame], dx: float, fix: str, t0: float) -> float:
    """Mean over the frames of the axis dump within STRESS_WINDOW of the interface sig_zz
    (GPa) of :func:`_interface_stress`; NaN if the window holds fewer than three frames."""
    # a frame is written at the first step at or after its time: a tenth of a ns of slack
    lo, hi = t0 + STRESS_WINDOW[0] - 1e-10, t0 + STRESS_WINDOW[1] + 1e-10
    values = [_interface_stress(f, dx, fix) for f in axis if lo <= f.time <= hi]
    return float(np.mean(values)) if len(values) >= 3 else float("nan")


def _plastic_flow_stops(thermo: Thermo, t0: float) -> float:
    """The time (ns) after which the mean plastic strain rate of Al stays below 2 % of
    its peak."""
    rel = thermo.time - t0
    peak = thermo.rate_mean.max()
    after = np.where(thermo.rate_mean > 0.02 * peak)[0]
    return float(rel[after[-1]] * 1e9) if after.size else float("nan")


def _at_40ns(first: Frame, last: Frame, dx: float) -> dict[str, float]:
    """Heating and plastic strain of the plate, shape of the splat and interpenetration."""
    out: dict[str, float] = {}
    ti = last["type"] == TI
    al_last = last["type"] == AL
    # heating of the plate over its initial temperature (the median at first contact)
    t_ti0 = float(np.median(first["d_temp"][first["type"] == TI]))
    out["ti_heating_max_K"] = float(last["d_temp"][ti].max() - t_ti0)
    out["ti_heating_p99_K"] = float(np.percentile(last["d_temp"][ti], 99.0) - t_ti0)
    out["ti_epsp_max"] = float(last["d_epsp"][ti].max())
    # the height of the bell on the axis (the top of the axis column over the lowest Al),
    # which fragments flung off the rim do not change
    top = al_last & (last["x"] < 2.0 * dx)
    out["height_40ns_um"] = float((last["y"][top].max() - last["y"][al_last].min()) * 1e6)
    out["splat_radius_40ns_um"] = float(last["x"][al_last].max() * 1e6)
    # the radius without the fastest edge jet (a few tenths of a percent of the particles
    # leave the rim radially at the finest levels)
    out["splat_radius_p99_40ns_um"] = float(np.percentile(last["x"][al_last], 99.0) * 1e6)
    out["jet_particles_40ns"] = float(np.sum(last["x"][al_last] > last["x"][ti].max()))

    # interpenetration: Al below the local plate surface, in spacings
    depth = 0.0
    for k in np.where(al_last)[0]:
        sel = ti & (np.abs(last["x"] - last["x"][k]) < dx)
        if sel.any():
            depth = max(depth, float(last["y"][sel].max() - last["y"][k]))
    out["max_penetration_dx"] = depth / dx
    return out


def key_numbers(frames: list[Frame], log: dict[str, object], fix: str = "sph",
                axis: list[Frame] | None = None) -> KeyNumbers:
    """Evaluate the key numbers at the paper's times after first contact t0.

    Parameters
    ----------
    frames
        The frames of the impact dump (``id type x y ... f_<fix>[4] ... f_<fix>[8]``).
    log
        :func:`axisph.thermo.parse_log` of the run.
    fix
        ID of fix axisph in the deck, whose per-atom output columns the dump holds.
    axis
        The frames of the axis dump (``<dump>.axis``: the axis column every 0.5 ns), for
        the time-averaged stress at the interface; without them that number is NaN.

    Returns
    -------
    KeyNumbers
        The numbers of :data:`KEY_NUMBERS`; of a run that stopped before 40 ns only
        those up to 20 ns and the energy change up to the stop.
    """
    dx, t0 = log["dx"], log["t0"]
    thermo: Thermo = log["thermo"]
    f20 = frame_at(frames, t0 + 20e-9)
    out = _at_r_star(f20, dx)
    out["sig_zz_axis_interface_10ns_GPa"] = _interface_stress(frame_at(frames, t0 + 10e-9),
                                                              dx, fix)
    out["sig_zz_axis_interface_8_12ns_GPa"] = (
        _windowed_interface_stress(axis, dx, fix, t0) if axis else float("nan"))
    last = frames[-1]
    stopped = last.time < t0 + 39.9e-9
    # of a run that stopped early the end of the plastic flow is not known
    if not stopped:
        out["plastic_flow_stops_ns"] = _plastic_flow_stops(thermo, t0)
    out.update(_interface_layer(f20, dx, fix))
    ke0 = thermo.kinetic[0]
    out["energy_error_of_KE0"] = float((thermo.total[-1] - thermo.total[0]) / ke0)
    out["t_end_ns"] = float((last.time - t0) * 1e9)
    if stopped:
        return KeyNumbers(out)
    out.update(_at_40ns(frames[0], last, dx))
    # heat put in by the artificial viscosity and by sliding at the interface, over the
    # kinetic energy at first contact (the rest is plastic work and stored energy)
    out["viscous_heat_of_KE0"] = log["viscous_share"]
    out["sliding_heat_of_KE0"] = log["sliding_share"]
    return KeyNumbers(out)


class KeyNumber(NamedTuple):
    """What a key number is, what the paper reports for it ("-" or "": nothing), and
    whether the results pages show it."""

    label: str
    paper: str
    shown: bool = True


KEY_NUMBERS: dict[str, KeyNumber] = {
    "T_max_rstar_20ns_C": KeyNumber("max T in Al at r* = 9 um, 20 ns (C)",
                                    "~400 (local layer up to ~420; ~600 without conduction)"),
    "hot_layer_nm": KeyNumber("thickness of the hot layer (nm)", "< 400"),
    "sig_zz_axis_interface_8_12ns_GPa": KeyNumber(
        "sig_zz on the axis at the interface, mean over 8-12 ns (GPa)", "~ -1.6 (at 10 ns)"),
    "sig_zz_axis_interface_10ns_GPa": KeyNumber(
        "sig_zz on the axis at the interface, 10 ns (GPa)", "~ -1.6"),
    "plastic_flow_stops_ns": KeyNumber("plastic flow in the particle stops (ns)", "~30"),
    "epsp_layer_20ns": KeyNumber("eq. plastic strain, layer dz ~ 1 um, 5 < r < 13 um, 20 ns",
                                 "~10"),
    "epsp_layer_p95_20ns": KeyNumber("eq. plastic strain of that layer, 95th percentile",
                                     "", shown=False),
    "epsp_layer_max_20ns": KeyNumber("eq. plastic strain of that layer, largest", "",
                                     shown=False),
    "epsp_rest_20ns": KeyNumber("eq. plastic strain, rest of the particle, 20 ns",
                                "an order lower"),
    "vm_layer_over_rest_20ns": KeyNumber("von Mises stress, layer / rest, 20 ns",
                                         "~0.5 (halved by softening)"),
    "ti_heating_max_K": KeyNumber("largest heating of Ti at 40 ns (K)", "practically none"),
    "ti_heating_p99_K": KeyNumber("99th percentile of the Ti heating at 40 ns (K)",
                                  "practically none"),
    "ti_epsp_max": KeyNumber("largest eq. plastic strain in Ti", "practically none"),
    "height_40ns_um": KeyNumber("particle height on the axis at 40 ns (um)", "(bell shape)"),
    "splat_radius_40ns_um": KeyNumber("particle radius at 40 ns (um), largest", ""),
    "splat_radius_p99_40ns_um": KeyNumber("particle radius at 40 ns (um), 99th percentile", ""),
    "jet_particles_40ns": KeyNumber("Al particles beyond the plate rim at 40 ns (edge jet)", ""),
    "max_penetration_dx": KeyNumber(
        "largest Al penetration below the plate surface (spacings)", "-"),
    "energy_error_of_KE0": KeyNumber("energy change over 40 ns / initial kinetic energy", "-"),
    "viscous_heat_of_KE0": KeyNumber(
        "heat from the artificial viscosity / initial kinetic energy", "-"),
    "sliding_heat_of_KE0": KeyNumber("heat from sliding at the interface / initial kinetic "
                                     "energy", "-", shown=False),
    "T_max_al_20ns_C": KeyNumber("max T in Al, 20 ns (C)", "", shown=False),
    "t_end_ns": KeyNumber("time of the last dump after contact (ns)", "", shown=False),
}

# the numbers of a complete run that the results pages show, in their order
SHOWN = tuple(k for k, v in KEY_NUMBERS.items() if v.shown)

# the paper's statement of each key number it reports
PAPER: dict[str, str] = {k: v.paper for k, v in KEY_NUMBERS.items() if v.paper not in ("", "-")}

# the four numbers that sum up a run: hottest Al at r*, axial stress (the mean over the
# window of the axis dump), shape at 40 ns
HEADLINE = ("T_max_rstar_20ns_C", "sig_zz_axis_interface_8_12ns_GPa", "height_40ns_um",
            "splat_radius_40ns_um")


def paper_gap(key: str, value: float) -> float | None:
    """How far ``value`` is from the paper's number for ``key`` (relative), or None where
    the paper gives no number: "~X" compares with X, "< X" counts only a value above X."""
    statement = PAPER.get(key, "")
    found = re.match(r"\s*(~|<)\s*(-?[0-9.]+)", statement)
    if found is None:
        return None
    bound = float(found.group(2))
    if found.group(1) == "<":
        return max(value / bound - 1.0, 0.0)
    return value / bound - 1.0


def shown(key: str, value: float) -> tuple[str, float]:
    """The definition (with unit) of a key number and its value as the tables show it:
    shares of the initial kinetic energy in per cent."""
    meta = KEY_NUMBERS.get(key)
    label = meta.label if meta else key
    if key.endswith("_of_KE0"):
        return label + " (%)", 100.0 * value
    return label, value


def key_table(values: dict[str, float], flag: float = 0.2) -> list[str]:
    """The key numbers as table rows: definition and unit, value (shares in per cent), the
    paper's statement, and a flag where the value differs from the paper's number by more
    than ``flag``."""
    rows = [f"{'quantity':64s} {'axisph':>10s}   paper"]
    for key, value in values.items():
        label, display = shown(key, value)
        gap = paper_gap(key, value)
        mark = f"   <- {100 * gap:+.0f} % from the paper" if gap is not None and abs(gap) > flag \
            else ""
        rows.append(f"{label:64s} {display:10.4g}   {PAPER.get(key, '')}{mark}")
    return rows

