"""The energy of two elastic blocks that bounce without viscosity, with and without the
artificial stress, at three time steps.

    python bench/artstress_energy.py

The blocks of tests/test_contact_axis.py (two Al blocks of 20 x 20 particles, 0.5 um, one
at 20 m/s onto the other at rest, planar, at the reference temperature, no viscosity) to
143 ns, with pair_style axisph's default artificial stress (artstress 0.3 4) and without
it (artstress 0 4), at kappa1 = 0.3, 0.15 and 0.075: the change of kinetic plus internal
energy over the initial kinetic energy. Without viscosity the blocks keep vibrating after
they part: the check that the work of the artificial stress is booked over each kick with
the mean of the velocities before and after it (booked with those before alone, it drifts
at first order in the step). Prints a table and writes docs/data/artstress_energy.json.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from axisph.runner import run_lammps
from axisph.thermo import thermo_tables
from common import DATA, ROOT, head_commit

sys.path.insert(0, str(ROOT / "tests"))
from test_contact_axis import BLOCKS

MATERIAL = "rho0 2700 cv 880 eos mie 73e9 2.0 shear 24.8e9"
STEPS = 3000    # at kappa1 = 0.3: 143 ns
KAPPA1 = (0.3, 0.15, 0.075)
ART = {"artstress 0.3 4 (default)": "artstress 0.3 4", "artstress 0 4": "artstress 0 4"}


def drift(art: str, kappa1: float) -> float:
    """The energy change of the run over its initial kinetic energy."""
    text = BLOCKS.format(pair=f"viscosity monaghan 0 0 0.01 {art}", material=MATERIAL,
                         v=20.0, steps=round(STEPS * 0.3 / kappa1))
    text = text.replace("temp 400", f"temp 293.15 energy 1 kappa1 {kappa1:g}").replace(
        "f_sph[6] f_sph[13]", "f_sph[6] f_sph[13] f_sph[4]")
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "in.blocks"
        deck.write_text(text)
        result = run_lammps(deck, nprocs=1, cwd=Path(tmp))
        assert result.returncode == 0, result.output[-2000:]
    table = thermo_tables(result.output)[-1]
    energy = table["f_sph[6]"]
    return float((energy[-1] - energy[0]) / table["f_sph[4]"][0])


def main() -> None:
    rows = [{"artstress": name, "kappa1": k, "energy_change": drift(art, k)}
            for name, art in ART.items() for k in KAPPA1]
    print("| artificial stress | kappa1 | energy change / KE0 |\n|---|---|---|")
    for r in rows:
        print(f"| {r['artstress']} | {r['kappa1']:g} | {100 * r['energy_change']:+.2f} % |")
    out = DATA / "artstress_energy.json"
    out.write_text(json.dumps({"command": "python bench/artstress_energy.py",
                               "commit": head_commit(), "rows": rows}, indent=1) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
