"""The plugin loads through lmp, the Python helper and mpirun, and refuses what it must."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

import axisph
from conftest import run_text

PLUGIN_LIST = "plugin list\n"


def test_lmp_autoloads_styles(tmp_path: Path) -> None:
    result = run_text(PLUGIN_LIST, tmp_path)
    assert result.returncode == 0, result.output
    assert "pair style plugin axisph" in result.output
    assert "fix style plugin axisph" in result.output


def test_plugin_info_carries_version(tmp_path: Path) -> None:
    result = run_text(f"plugin clear\nplugin load {axisph.plugin_path()}\n", tmp_path)
    assert result.returncode == 0, result.output
    assert f"axisph {axisph.__version__}" in result.output


MINIMAL_RUN = """
units si
dimension 2
atom_style atomic
boundary f f p
lattice sq 1e-6 origin 0.5 0.5 0
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
neighbor 1e-7 bin
fix sph all axisph axisymmetric 1e-6
pair_style axisph
pair_coeff 1 1 rho0 2700 cv 880 conduction 209
run 5
"""


def test_mpirun_two_ranks(tmp_path: Path) -> None:
    result = run_text(PLUGIN_LIST + MINIMAL_RUN, tmp_path, nprocs=2)
    assert result.returncode == 0, result.output
    assert "pair style plugin axisph" in result.output
    assert "Loop time of" in result.output and "on 2 procs for 5 steps" in result.output


def test_python_helper_registers_styles() -> None:
    lmp = axisph.launch(["-nocite", "-log", "none", "-screen", "none"])
    try:
        assert lmp.has_style("pair", "axisph")
        assert lmp.has_style("fix", "axisph")
    finally:
        lmp.close()


def test_missing_library_is_reported(tmp_path: Path) -> None:
    with pytest.raises(axisph.AxisphLoadError, match="not found"):
        axisph.launch(["-nocite", "-log", "none", "-screen", "none"],
                      path=tmp_path / "nothere" / "axisphplugin.so")


STUB = r"""
extern "C" const char *axisph_lammps_version() { return "2 Aug 2023"; }
extern "C" void lammpsplugin_init(void *, void *, void *) {}
"""


@pytest.mark.skipif(shutil.which("g++") is None, reason="needs a C++ compiler")
def test_other_lammps_version_is_refused(tmp_path: Path) -> None:
    src = tmp_path / "stub.cpp"
    src.write_text(STUB)
    lib = tmp_path / "axisphplugin.so"
    subprocess.run(["g++", "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    with pytest.raises(axisph.AxisphLoadError, match="compiled for LAMMPS 2 Aug 2023"):
        axisph.launch(["-nocite", "-log", "none", "-screen", "none"], path=lib)
