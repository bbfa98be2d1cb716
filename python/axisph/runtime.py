"""Load the axisph plugin into a LAMMPS instance from Python."""

from __future__ import annotations

import ctypes
import datetime
import importlib.metadata
import os
from pathlib import Path
from typing import Iterable, Optional

PLUGIN_NAME = "axisphplugin.so"
STYLES = (("pair", "axisph"), ("fix", "axisph"))


class AxisphLoadError(RuntimeError):
    """The plugin could not be found, is incompatible, or registered no styles."""


def plugin_dir() -> str:
    """Directory that holds the plugin library (the ``lammps.plugins`` entry point)."""
    return str(Path(__file__).resolve().parent)


def plugin_path() -> Path:
    """Path of the plugin library; ``AXISPH_PLUGIN`` overrides the installed one."""
    override = os.environ.get("AXISPH_PLUGIN")
    return Path(override) if override else Path(plugin_dir()) / PLUGIN_NAME


def _load_mpi() -> None:
    """Make the MPICH wheel's libmpi visible before liblammps is opened."""
    try:
        files = importlib.metadata.files("mpich") or []
    except importlib.metadata.PackageNotFoundError:
        return
    for f in files:
        if f.name == "libmpi.so.12":
            ctypes.CDLL(str(f.locate()), mode=ctypes.RTLD_GLOBAL)
            return


def _version_date(version_string: str) -> int:
    """``"22 Jul 2025"`` -> ``20250722``, the form ``lammps.version()`` returns."""
    date = datetime.datetime.strptime(version_string.strip(), "%d %b %Y")
    return int(date.strftime("%Y%m%d"))


def _compiled_version(path: Path) -> str:
    lib = ctypes.CDLL(str(path), mode=ctypes.RTLD_GLOBAL)
    try:
        func = lib.axisph_lammps_version
    except AttributeError as exc:
        raise AxisphLoadError(f"{path} is not an axisph plugin library") from exc
    func.restype = ctypes.c_char_p
    return func().decode()


def launch(
    cmdargs: Optional[Iterable[str]] = None,
    comm=None,
    path: Optional[os.PathLike] = None,
):
    """Create a ``lammps.lammps`` instance with the axisph styles loaded.

    Parameters
    ----------
    cmdargs
        LAMMPS command-line arguments; default ``["-nocite", "-log", "none"]``.
    comm
        Optional mpi4py communicator passed on to ``lammps.lammps``.
    path
        Plugin library to load instead of :func:`plugin_path`.

    Raises
    ------
    AxisphLoadError
        If the library is missing, was compiled for another LAMMPS release, or
        loading it did not register the pair and fix styles.
    """
    _load_mpi()
    import lammps

    lib = Path(path) if path is not None else plugin_path()
    if not lib.is_file():
        raise AxisphLoadError(f"axisph plugin library not found: {lib}")

    args = list(cmdargs) if cmdargs is not None else ["-nocite", "-log", "none"]
    lmp = lammps.lammps(cmdargs=args, comm=comm) if comm is not None else lammps.lammps(cmdargs=args)

    compiled = _compiled_version(lib)
    if _version_date(compiled) != lmp.version():
        lmp.close()
        raise AxisphLoadError(
            f"{lib} was compiled for LAMMPS {compiled}, but this LAMMPS is version "
            f"{lmp.version()}; rebuild axisph against it (pip install --force-reinstall .)"
        )

    lmp.command(f"plugin load {lib}")
    missing = [f"{kind} {name}" for kind, name in STYLES if not lmp.has_style(kind, name)]
    if missing:
        lmp.close()
        raise AxisphLoadError(f"loading {lib} did not register: {', '.join(missing)}")
    return lmp
