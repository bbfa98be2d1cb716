"""Print the build facts CMake needs about the installed LAMMPS wheel.

The wheel's own CMake package configuration points at a wrong prefix, so the
header directory, the MPI headers and the LAMMPS version string are located
through the installed Python distributions instead.  Output: one
``KEY=VALUE`` line per fact.
"""

import datetime
import importlib.metadata as md
import pathlib


def _dist_file(dist: str, suffix: str) -> pathlib.Path:
    for f in md.files(dist) or []:
        if str(f).endswith(suffix):
            return pathlib.Path(f.locate()).resolve()
    raise SystemExit(f"cannot find {suffix} in the installed '{dist}' distribution")


def main() -> None:
    pair_h = _dist_file("lammps", "include/lammps/pair.h")
    mpi_h = _dist_file("mpich", "include/mpi.h")
    version = md.version("lammps")
    year, month, day = (int(p) for p in version.split(".")[:3])
    # LAMMPS identifies itself by its release date, e.g. "22 Jul 2025"
    date = datetime.date(year, month, day)
    print(f"LAMMPS_INCLUDE_DIR={pair_h.parent}")
    print(f"MPI_INCLUDE_DIR={mpi_h.parent}")
    print(f"LAMMPS_PYPI_VERSION={version}")
    print(f"LAMMPS_VERSION_STRING={date.day} {date.strftime('%b')} {date.year}")


if __name__ == "__main__":
    main()
