"""Shared helpers of the axisph test suite."""

from __future__ import annotations

from pathlib import Path

import pytest

from axisph.runner import RunResult, run_lammps

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
REFERENCE = Path(__file__).resolve().parent / "reference"


def run_deck(deck: Path, tmp_path: Path, nprocs: int = 1, **variables) -> RunResult:
    """Run a deck in ``tmp_path`` and fail the test with LAMMPS's output if it errs."""
    result = run_lammps(deck, variables, nprocs=nprocs, cwd=tmp_path)
    if result.returncode != 0 or result.error:
        pytest.fail(f"{deck.name} failed:\n{result.output[-3000:]}")
    return result


def run_text(text: str, tmp_path: Path, nprocs: int = 1, name: str = "in.test") -> RunResult:
    """Write an input script to ``tmp_path`` and run it (errors are returned, not raised)."""
    deck = tmp_path / name
    deck.write_text(text)
    return run_lammps(deck, nprocs=nprocs, cwd=tmp_path, timeout=300)


@pytest.fixture
def examples() -> Path:
    return EXAMPLES
