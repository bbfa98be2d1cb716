"""What the bench scripts share: paths of the repository, the short impact run, key-number
columns, building the plugin from a commit, and a check of a LAMMPS run.

The scripts run as ``python bench/NAME.py``, so this folder is on ``sys.path``.
"""

from __future__ import annotations

import contextlib
import subprocess
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path

from axisph.impact import HEADLINE
from axisph.runner import RunResult

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
IMPACT = EXAMPLES / "cold-spray-al-ti" / "in.impact"
IMPACT_RUN = EXAMPLES / "cold-spray-al-ti" / "run.py"
IMPACT_OUTPUT = EXAMPLES / "cold-spray-al-ti" / "output"
PLATE = EXAMPLES / "elastic-impact" / "in.plate_impact"
SPHERE = EXAMPLES / "elastic-impact" / "in.sphere_wall"
H1 = EXAMPLES / "heat-source" / "in.h1"
H1_PEER = EXAMPLES / "heat-source" / "in.h1_sphpeer"
H2 = EXAMPLES / "heat-source" / "in.h2"
H3 = EXAMPLES / "thermal-contact" / "in.h3"
DOCS = ROOT / "docs"
DATA = DOCS / "data"
FIGURES = DOCS / "figures"

# the impact to 2 ns after contact, without dumps or restart files in between: the scene
# of the throughput and scaling measurements
SHORT_IMPACT = {"tend": 2e-9, "tdump": 2e-9, "restart": 0}

# the key numbers that sum up an impact run, with the energy bookkeeping
SUMMARY = (*HEADLINE, "viscous_heat_of_KE0", "energy_error_of_KE0")


def head_commit() -> str:
    """The short hash of the repository's HEAD ('' outside a git checkout)."""
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                          capture_output=True, text=True, check=False).stdout.strip()


def checked(result: RunResult, what: str = "LAMMPS") -> RunResult:
    """``result``, or exit with the end of its output if the run failed."""
    if not result.ok:
        raise SystemExit(f"{what} failed:\n{result.output[-3000:]}")
    return result


def build(source: Path, where: Path, options: Sequence[str] = ()) -> Path:
    """Configure and build the plugin in ``source`` with CMake (Release) into ``where``."""
    subprocess.run(["cmake", "-S", str(source), "-B", str(where), "-DCMAKE_BUILD_TYPE=Release",
                    *options], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(where)], check=True, stdout=subprocess.DEVNULL)
    return where


@contextlib.contextmanager
def worktree(commit: str) -> Iterator[Path]:
    """A detached git worktree of ``commit`` in a temporary folder."""
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "src"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(src), commit],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            yield src
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(src)],
                           check=False)


def build_commit(commit: str, where: Path, options: Sequence[str] = ()) -> Path:
    """Build the plugin of ``commit`` into ``where``."""
    with worktree(commit) as src:
        return build(src, where, options)
