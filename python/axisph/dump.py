"""Read LAMMPS text dumps written by ``dump custom``."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Union

import numpy as np


@dataclass
class Frame:
    """One snapshot: columns sorted by atom id."""

    step: int
    time: float
    box: np.ndarray
    columns: Dict[str, np.ndarray] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]


def read_dump(path: Union[str, Path]) -> List[Frame]:
    """Return every frame of a text dump, each sorted by the ``id`` column.

    Parameters
    ----------
    path
        Dump file written by ``dump custom`` (``dump_modify time yes`` adds the
        simulated time; without it ``time`` is NaN).
    """
    frames: List[Frame] = []
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    step, time, box = 0, float("nan"), np.zeros((3, 2))
    while i < len(lines):
        item = lines[i]
        if item.startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            i += 2
        elif item.startswith("ITEM: TIME"):
            time = float(lines[i + 1])
            i += 2
        elif item.startswith("ITEM: NUMBER OF ATOMS"):
            natoms = int(lines[i + 1])
            i += 2
        elif item.startswith("ITEM: BOX BOUNDS"):
            box = np.array([[float(v) for v in lines[i + 1 + k].split()[:2]] for k in range(3)])
            i += 4
        elif item.startswith("ITEM: ATOMS"):
            names = item.split()[2:]
            rows = [lines[i + 1 + k].split() for k in range(natoms)]
            data = np.array(rows, dtype=float).reshape(natoms, len(names))
            i += 1 + natoms
            cols = {name: data[:, c] for c, name in enumerate(names)}
            if "id" in cols:
                order = np.argsort(cols["id"])
                cols = {k: v[order] for k, v in cols.items()}
                cols["id"] = cols["id"].astype(np.int64)
            frames.append(Frame(step=step, time=time, box=box, columns=cols))
            time = float("nan")
        else:
            i += 1
    return frames
