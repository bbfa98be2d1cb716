"""Conduction integrated by sub-cycling or by RKL2 super time steps (fix axisph heat)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from axisph.dump import read_dump
from axisph.materials import load
from axisph.runner import RunResult
from axisph.thermo import thermo
from conftest import EXAMPLES, preamble, run_deck, run_text

IMPACT = EXAMPLES / "cold-spray-al-ti" / "in.impact"
AL = load("Al-paper")
RHO, CV, LAMBDA = AL.rho0, AL.cv, AL.conductivity
N, DX, TEND, AMP = 50, 0.4e-6, 100e-9, 100.0

# the slowest cosine mode of a bar with adiabatic walls half a spacing outside
# its end particles decays as exp(-D (pi/L)^2 t)
MODE = """
fix sph all axisph planar {dx} heat {heat}
pair_style axisph
pair_coeff 1 1 rho0 {rho} cv {cv} conduction {lam}
variable tmode atom 293.15+{amp}*cos(PI*(x+{half})/{length})
set group all d_temp v_tmode
run 0
variable nstep equal ceil({tend}/({stretch}*f_sph[3]))
fix_modify sph dtmax $({tend}/v_nstep)
thermo_style custom step time f_sph[7] f_sph[11]
thermo_modify format float %.15g
thermo 1
dump d all custom ${{nstep}} mode.dump id x y d_temp
dump_modify d format float %.15g
run ${{nstep}}
"""


def run_mode(tmp_path: Path, heat: str, stretch: float):
    head = preamble(DX, (-0.5, N - 0.5, -0.5, 3.5), skin=0.2 * DX, map_array=True, origin=None)
    text = head + MODE.format(dx=DX, heat=heat, rho=RHO, cv=CV, lam=LAMBDA, amp=AMP,
                              half=0.5 * DX, length=N * DX, tend=TEND, stretch=stretch)
    result = run_text(text, tmp_path, name=f"in.mode_{heat}_{stretch}")
    assert result.returncode == 0 and not result.error, result.output[-2000:]
    # the rows of the timed run (run 0 prints the default columns)
    rows = thermo(result.output, ["Step", "Time", "f_sph[7]", "f_sph[11]"])
    last = read_dump(tmp_path / "mode.dump")[-1]
    c = np.cos(np.pi * (last["x"] + 0.5 * DX) / (N * DX))
    amplitude = float(np.sum((last["d_temp"] - 293.15) * c) / np.sum(c * c))
    heat_content = [float(v) for v in rows["f_sph[7]"]]
    stages = [float(v) for v in rows["f_sph[11]"]]
    return amplitude, heat_content, stages, len(stages) - 1


@pytest.mark.parametrize("heat,stretch", [("explicit", 1), ("subcycle", 30), ("rkl2", 10),
                                          ("rkl2", 100)])
def test_mode_decay(tmp_path: Path, heat: str, stretch: float) -> None:
    amplitude, heat_content, stages, steps = run_mode(tmp_path, heat, stretch)
    exact = AMP * math.exp(-LAMBDA / (RHO * CV) * (math.pi / (N * DX)) ** 2 * TEND)
    # the spatial error of the discrete operator for this mode is 0.24 %; the time
    # integration adds less than 0.05 % of the amplitude even at 100 conduction limits
    assert abs(amplitude - exact) < 0.004 * AMP
    # every scheme keeps the heat content to round-off
    assert max(heat_content) - min(heat_content) < 1e-12 * heat_content[0]
    tau2 = 0.1 * (2.0 * DX) ** 2 * RHO * CV / LAMBDA    # kappa2 h^2 rho C_V / lambda
    explicit_steps = math.ceil(TEND / tau2)
    if heat == "explicit":
        assert max(stages) == 0 and steps == explicit_steps
    else:
        assert steps == math.ceil(TEND / (stretch * tau2))
        if heat == "subcycle":
            # substeps no longer than tau_2
            assert min(stages[1:]) * steps >= explicit_steps
        else:
            # stages s with (s^2 + s - 2) / 4 >= dt max_i sum_j |a_ij|: far fewer
            assert 2 <= max(stages) < 2.0 * math.sqrt(stretch) + 2


def test_super_steps_agree_with_explicit_steps(tmp_path: Path) -> None:
    explicit, *_ = run_mode(tmp_path, "explicit", 1)
    subcycle, *_ = run_mode(tmp_path, "subcycle", 30)
    rkl2, *_ = run_mode(tmp_path, "rkl2", 100)
    assert abs(subcycle - explicit) < 1e-4 * AMP
    assert abs(rkl2 - explicit) < 5e-4 * AMP


def steps_of(result: RunResult) -> int:
    return sum(loop.steps for loop in result.loops)


def test_stiff_impact_without_the_conduction_limit(tmp_path: Path) -> None:
    """With conductivities x 300, tau_2 is 15 times below tau_1 at level 1: sub-cycling and
    RKL2 take the mechanical step and give the temperatures of the explicit run. The
    artificial stress is off: the test compares the conduction steps, and with it the
    mechanics' own dependence on the step adds to the difference (rkl2: rms 1.01 % of
    the rise)."""
    frames, steps = {}, {}
    for heat in ("explicit", "subcycle", "rkl2"):
        work = tmp_path / heat
        work.mkdir()
        result = run_deck(IMPACT, work, level=1, condscale=300, heat=heat, artstress=0,
                          tend=3e-9, tdump=3e-9, restart=0, dump="impact.dump")
        frames[heat] = read_dump(work / "impact.dump")[-1]
        steps[heat] = steps_of(result)
    ref = frames["explicit"]
    iref = np.argsort(ref["id"])
    rise = np.max(np.abs(ref["d_temp"] - 273.15))
    for heat in ("subcycle", "rkl2"):
        assert steps[heat] * 10 < steps["explicit"]
        f = frames[heat]
        i = np.argsort(f["id"])
        # the frames land within one step of 3 ns: part of the difference is that offset
        rms = np.sqrt(np.mean((f["d_temp"][i] - ref["d_temp"][iref]) ** 2))
        assert rms < 0.01 * rise, heat
