"""Run LAMMPS input decks with the axisph plugin through the ``lmp`` executable."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Optional, Sequence, Union

PathLike = Union[str, os.PathLike]


@dataclass
class RunResult:
    """Outcome of one LAMMPS run."""

    returncode: int
    output: str
    wall: float
    loop_time: float

    @property
    def error(self) -> Optional[str]:
        """The first ``ERROR`` line LAMMPS printed, or None."""
        for line in self.output.splitlines():
            if "ERROR" in line:
                return line.strip()
        return None


def lmp_executable() -> str:
    """The wheel's ``lmp`` launcher (it sets the plugin and MPI library paths)."""
    exe = shutil.which("lmp")
    if exe is None:
        raise FileNotFoundError("lmp not found on PATH: pip install 'lammps[mpi]'")
    return exe


def run_lammps(
    deck: PathLike,
    variables: Optional[Dict[str, object]] = None,
    nprocs: int = 1,
    cwd: Optional[PathLike] = None,
    extra_args: Sequence[str] = (),
    timeout: float = 3600.0,
) -> RunResult:
    """Run ``lmp -in deck -var name value ...``, serially or under ``mpirun -np``.

    Parameters
    ----------
    deck
        Input script; relative paths are taken from ``cwd``.
    variables
        Index-style variables passed with ``-var``.
    nprocs
        Number of MPI ranks (MPICH ``mpirun`` from the ``mpich`` wheel).

    Returns
    -------
    RunResult
        Return code, combined output, wall time and the summed LAMMPS loop time.
    """
    cmd = []
    if nprocs > 1:
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            raise FileNotFoundError("mpirun not found on PATH: pip install 'lammps[mpi]'")
        cmd += [mpirun, "-np", str(nprocs)]
    # LAMMPS reads its input while it runs: run a private copy, so that editing the
    # deck meanwhile cannot change a run in progress
    workdir = Path(cwd or ".").resolve()
    source = workdir / deck
    with tempfile.NamedTemporaryFile("w", prefix=f".{source.name}.", dir=workdir,
                                     delete=False) as copy:
        copy.write(source.read_text())
    cmd += [lmp_executable(), "-nocite", "-log", "none", "-in", copy.name]
    for name, value in (variables or {}).items():
        cmd += ["-var", name, str(value)]
    cmd += list(extra_args)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    start = time.perf_counter()
    try:
        proc = subprocess.run(
            cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            env=env, timeout=timeout, stdin=subprocess.DEVNULL,
        )
    finally:
        os.unlink(copy.name)
    wall = time.perf_counter() - start
    loops = [float(m) for m in re.findall(r"Loop time of ([0-9.eE+-]+) on", proc.stdout)]
    return RunResult(proc.returncode, proc.stdout, wall, sum(loops))

