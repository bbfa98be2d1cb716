"""axisph: axisymmetric elastic-plastic SPH with heat conduction for LAMMPS.

The package carries the compiled LAMMPS plugin ``axisphplugin.so`` and the
Python helpers that drive it: :func:`launch` returns a ``lammps.lammps``
instance with the plugin loaded and checked.
"""

from ._version import __version__
from .runtime import AxisphLoadError, launch, plugin_dir, plugin_path

__all__ = ["__version__", "AxisphLoadError", "launch", "plugin_dir", "plugin_path"]
