"""The two-body impact does not depend on the rank count, newton, or a restart."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axisph.dump import read_dump
from conftest import EXAMPLES, run_deck, run_text

SPHERE = EXAMPLES / "elastic-impact" / "in.sphere_wall"
COLUMNS = ("x", "y", "vx", "vy", "d_temp", "d_epsp")


def by_start(frames):
    """Frames reordered by the atoms' positions in the first frame (ids depend on ranks)."""
    first = frames[0]
    order = np.argsort(first["id"])
    key = np.lexsort((np.round(first["y"][order] * 1e12), np.round(first["x"][order] * 1e12)))
    ids = first["id"][order][key]
    out = []
    for f in frames:
        index = {int(i): k for k, i in enumerate(f["id"])}
        rows = np.array([index[int(i)] for i in ids])
        out.append({c: f[c][rows] for c in COLUMNS})
    return out


def worst(a, b):
    err = 0.0
    for fa, fb in zip(a, b):
        for c in COLUMNS:
            scale = max(np.max(np.abs(fa[c])), 1e-300)
            err = max(err, float(np.max(np.abs(fa[c] - fb[c])) / scale))
    return err


@pytest.mark.parametrize("nprocs,newton", [(2, "on"), (2, "off"), (1, "off")])
def test_impact_independent_of_ranks_and_newton(tmp_path: Path, nprocs: int, newton: str) -> None:
    common = dict(dx=0.5e-6, tend=6e-9, tdump=2e-9)
    run_deck(SPHERE, tmp_path, dump="ref.dump", **common)
    run_deck(SPHERE, tmp_path, nprocs=nprocs, dump="other.dump", newton=newton, **common)
    a = by_start(read_dump(tmp_path / "ref.dump"))
    b = by_start(read_dump(tmp_path / "other.dump"))
    assert len(a) == len(b) == 4
    # not bitwise: the summation order differs, and the switches of the model (eq. 15
    # contact gating, viscosity of approaching pairs only, yield) turn round-off into
    # O(1e-7) jumps that then grow (measured: 7.9e-5 of the field maximum after 6 ns)
    assert worst(a, b) < 1e-3


RESTART_VARIABLES = """
variable dx index 0.5e-6
variable kappa1 index 0.3
variable alpha index 1.0
variable temp index 293.15
variable strength index "johnson/cook 148.4e6 345.5e6 0.183 0.001 0.895 903 293.15 1.0"
"""


def test_impact_restart_continues(tmp_path: Path) -> None:
    deck = Path(SPHERE).read_text()
    head = deck.split("compute     zmin")[0]
    styles = "\n".join(line for line in head.splitlines()
                       if line.startswith(("fix         sph", "pair_style", "pair_coeff")))
    out = "dump d all custom 60 {name} id x y vx vy d_temp d_epsp\ndump_modify d format float %.15g\n"
    straight = head + "run 60\n" + out.format(name="straight.dump") + "run 60\n"
    first = head + "run 60\nwrite_restart half.restart\n"
    second = (RESTART_VARIABLES + "read_restart half.restart\nneighbor 0.1e-6 bin\n"
              "neigh_modify every 1 delay 0 check yes\n" + styles + "\n"
              + out.format(name="resumed.dump") + "run 60\n")
    for text, name in ((straight, "in.straight"), (first, "in.first"), (second, "in.second")):
        result = run_text(text, tmp_path, name=name)
        assert result.returncode == 0 and not result.error, result.output[-2000:]
    a = read_dump(tmp_path / "straight.dump")[-1]
    b = read_dump(tmp_path / "resumed.dump")[-1]
    assert a.step == b.step == 120
    assert np.array_equal(a["id"], b["id"])
    for c in ("x", "y", "vx", "vy", "d_temp", "d_epsp"):
        assert np.max(np.abs(a[c] - b[c])) <= 1e-9 * max(np.max(np.abs(a[c])), 1e-300)
