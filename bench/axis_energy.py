"""The energy error of an inviscid elastic body with a compressed ring, away from the axis
and at it, against the time step and the spacing.

    python bench/axis_energy.py

The body of tests/test_contact_axis.py (COMPRESSED: an Al disc or sphere of radius 8 um,
elastic, without viscosity, a ring of it at 1.85 % compression, 5 ns): in planar mode (a
disc, ring at x = 2-4 um), in axisymmetric mode off the axis (a torus around r = 20 um,
ring at r = 19-21 um, no atom within the support of the axis) and at the axis (a sphere,
ring at r = 2-4 um), at several kappa1 and spacings. The drift is fix axisph's energy
change over its reference energy (here the ring's stored energy). A scheme that conserves
energy but for its time integration drifts less with shorter steps; what stays as the step
shrinks is an error of the spatial scheme: the script extrapolates the drift of each body
and spacing linearly in kappa1 to 0 from its two shortest steps. Prints the tables and
writes docs/data/axis_energy.json and docs/verification-energy.md.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, DOCS, ROOT, checked, head_commit

sys.path.insert(0, str(ROOT / "tests"))
from test_contact_axis import COMPRESSED

MATERIAL = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9 strength elastic"
PLACES = {
    "planar disc": ("planar", {"xlo": -15e-6, "centre": 0.0, "inner": 2e-6, "outer": 4e-6}),
    "torus off the axis": ("axisymmetric",
                           {"xlo": 0.0, "centre": 20e-6, "inner": 19e-6, "outer": 21e-6}),
    "sphere at the axis": ("axisymmetric",
                           {"xlo": 0.0, "centre": 0.0, "inner": 2e-6, "outer": 4e-6}),
}
RUNS = [(place, 0.5e-6, k) for place in PLACES for k in (0.3, 0.075, 0.01875)] + [
    ("sphere at the axis", dx, k) for dx in (0.25e-6, 0.125e-6) for k in (0.075, 0.0375)]
DURATION_STEPS = 100    # at kappa1 = 0.3 and 0.5 um: 5 ns


def drift(place: str, dx: float, kappa1: float) -> float:
    geometry, where = PLACES[place]
    steps = round(DURATION_STEPS * 0.3 / kappa1 * 0.5e-6 / dx)
    text = COMPRESSED.format(geometry=geometry, kappa1=kappa1, steps=steps, dx=repr(dx),
                             skin=repr(dx / 5), material=MATERIAL, **where)
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.ring"
        deck.write_text(text)
        result = checked(run_lammps(deck, nprocs=1, cwd=Path(tmp), timeout=3600))
    return float(thermo_tables(result.output)[-1]["f_sph[15]"][-1])


PAGE_HEAD = """# Energy of an inviscid body, away from the axis and at it

| body | dx (um) | drift at kappa1 -> 0 (% of the ring's stored energy) |
|---|---|---|
"""

PAGE_METHOD = """
An elastic Al body (radius 8 um; rho0 2700, K = 73 GPa, Gamma = 2, mu = 24.8 GPa, at its
reference temperature) with a ring of it compressed by 1.85 % (about 1.3 GPa), without
any viscosity, for 5 ns: a planar disc (ring at x = 2-4 um), a torus off the axis in
axisymmetric mode (around r = 20 um, ring at r = 19-21 um: no particle within the support
of the axis) and a sphere at the axis (ring at r = 2-4 um, whose waves converge on the
axis). The drift is fix axisph's change of kinetic plus internal energy (at the positions
of each step, docs/fix_axisph.rst) over its reference energy, here the ring's stored energy. The first table is extrapolated linearly in kappa1
to 0 from the two shortest steps of each body and spacing; the runs:

| body | dx (um) | kappa1 | drift (%) |
|---|---|---|---|
"""

PAGE_TAIL = """
Away from the axis the scheme conserves energy: only the time integration changes it, and
shorter steps remove the drift. At the axis a part stays however short the step: the mirror
images (a particle's image at -r with -r_b sigma_b, the odd image of r sigma, and the odd
image -v_r of the radial velocity) make the force exact for uniform states and the strain
rate exact for linear velocities up to the axis, but the force is then not the exact adjoint
of the strain rate there (the adjoint of the odd image of r sigma has the even image of
v_r; the even image of r sigma, which would make it the adjoint, does not keep a uniform
state at rest next to the axis). The error lives in the layer within the support of the axis; it is {coarse} of the
ring's energy at 0.5 um, where the ring's inner edge lies within that support at the start,
and {fine} at 0.25 and 0.125 um. Test:
`tests/test_contact_axis.py::test_inviscid_energy_error_away_from_the_axis_is_that_of_the_time_step`
(the disc and the torus).

## How these were made

- `python bench/axis_energy.py` (1 core, about 45 s)
"""


def write_page(rows: list[dict], limits: list[dict]) -> None:
    lines = [PAGE_HEAD]
    lines += [f"| {r['body']} | {r['dx'] * 1e6:g} | {100 * r['limit']:+.2f} |\n" for r in limits]
    lines.append(PAGE_METHOD)
    lines += [f"| {r['body']} | {r['dx'] * 1e6:g} | {r['kappa1']:g} | {100 * r['drift']:+.3f} |\n"
              for r in rows]
    sphere = {r["dx"]: r["limit"] for r in limits if r["body"] == "sphere at the axis"}
    fine = [f"{100 * sphere[dx]:+.2f} %" for dx in sorted(sphere, reverse=True)[1:]]
    lines.append(PAGE_TAIL.format(coarse=f"{100 * sphere[max(sphere)]:+.2f} %",
                                  fine=", ".join(fine)))
    (DOCS / "verification-energy.md").write_text("".join(lines))


def main() -> None:
    rows = []
    for place, dx, kappa1 in RUNS:
        rows.append({"body": place, "dx": dx, "kappa1": kappa1,
                     "drift": drift(place, dx, kappa1)})
        print(place, dx, kappa1, f"{100 * rows[-1]['drift']:+.3f} %", flush=True)
    limits = []
    for place, dx in dict.fromkeys((r["body"], r["dx"]) for r in rows):
        (k1, d1), (k2, d2) = sorted((r["kappa1"], r["drift"]) for r in rows
                                    if r["body"] == place and r["dx"] == dx)[:2]
        limits.append({"body": place, "dx": dx, "limit": d1 - k1 * (d2 - d1) / (k2 - k1)})
    write_page(rows, limits)
    DATA.mkdir(parents=True, exist_ok=True)
    (DATA / "axis_energy.json").write_text(json.dumps(
        {"command": "python bench/axis_energy.py", "commit": head_commit(), "rows": rows,
         "limits": limits},
        indent=1) + "\n")


if __name__ == "__main__":
    main()
