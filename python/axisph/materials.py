"""The material library: data/materials.json, each number with its source.

``load("Al-paper")`` and ``load("Ti-paper")`` are the materials of Kiselev, Kiselev &
Vorozhtsov 2022; :func:`pair_coeff_keywords` writes a material as the keywords of
``pair_coeff I I`` of pair_style axisph.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass
from importlib import resources

# the numbers of a material, each stored as {"value": ..., "source": ...}
QUANTITIES = ("rho0", "bulk_modulus", "shear_modulus", "gruneisen", "cv", "conductivity",
              "melting_temperature", "troom")
JOHNSON_COOK = ("A", "B", "n", "C", "m", "Tm", "Troom", "epsdot0")


@dataclass(frozen=True)
class JohnsonCook:
    """Johnson-Cook yield stress (A + B eps^n)(1 + C ln(epsdot / epsdot0))(1 - T*^m),
    T* = (T - Troom) / (Tm - Troom); stresses in Pa, temperatures in K, rates in 1/s."""

    A: float
    B: float
    n: float
    C: float
    m: float
    Tm: float
    Troom: float
    epsdot0: float

    def values(self) -> tuple[float, ...]:
        """The parameters in the order of ``strength johnson/cook``."""
        return tuple(getattr(self, name) for name in JOHNSON_COOK)


@dataclass(frozen=True)
class Material:
    """One material of the library (SI units: kg/m^3, Pa, J/kg/K, W/m/K, K).

    ``sources`` names the source of every number: one entry per quantity and one,
    ``johnson_cook``, for the Johnson-Cook set.
    """

    name: str
    description: str
    rho0: float
    bulk_modulus: float
    shear_modulus: float
    gruneisen: float
    cv: float
    conductivity: float
    melting_temperature: float
    troom: float
    johnson_cook: JohnsonCook
    sources: dict[str, str]

    @property
    def poisson_ratio(self) -> float:
        """nu = (3K - 2G) / (2 (3K + G))."""
        k, g = self.bulk_modulus, self.shear_modulus
        return (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g))

    @property
    def diffusivity(self) -> float:
        """Thermal diffusivity lambda / (rho0 cv) in m^2/s."""
        return self.conductivity / (self.rho0 * self.cv)

    @property
    def longitudinal_modulus(self) -> float:
        """M = K + 4G/3, the modulus of uniaxial strain, in Pa."""
        return self.bulk_modulus + 4.0 * self.shear_modulus / 3.0

    @property
    def longitudinal_speed(self) -> float:
        """Speed of a longitudinal elastic wave, sqrt(M / rho0), in m/s."""
        return math.sqrt(self.longitudinal_modulus / self.rho0)


@functools.cache
def _library() -> dict[str, dict]:
    text = (resources.files("axisph") / "data" / "materials.json").read_text()
    return json.loads(text)["materials"]


def names() -> list[str]:
    """The names of the materials of the library, in its order."""
    return list(_library())


def _value(entry: dict, name: str, key: str) -> tuple[float, str]:
    item = entry.get(key)
    if not isinstance(item, dict) or "value" not in item or not item.get("source"):
        raise ValueError(f"material {name}: {key} needs a value and a source")
    return float(item["value"]), str(item["source"])


@functools.cache
def load(name: str) -> Material:
    """The material ``name`` of the library.

    Raises
    ------
    KeyError
        If the library has no such material.
    ValueError
        If a number of it has no value or no source.
    """
    library = _library()
    if name not in library:
        raise KeyError(f"no material {name!r} in the library (materials: {', '.join(library)})")
    entry = library[name]
    values, sources = {}, {}
    for key in QUANTITIES:
        values[key], sources[key] = _value(entry, name, key)
    jc = entry.get("johnson_cook", {})
    missing = [key for key in JOHNSON_COOK if key not in jc]
    if missing or not jc.get("source"):
        raise ValueError(f"material {name}: johnson_cook needs {', '.join(JOHNSON_COOK)} "
                         "and a source")
    sources["johnson_cook"] = str(jc["source"])
    return Material(name=name, description=str(entry.get("description", "")),
                    johnson_cook=JohnsonCook(**{key: float(jc[key]) for key in JOHNSON_COOK}),
                    sources=sources, **values)


def number(x: float) -> str:
    """``x`` as a short input number that reads back to the same double: 73e9, 148.4e6,
    0.183, 293.15."""
    if x == 0.0 or 1e-3 <= abs(x) < 1e5:
        text = f"{x:.15g}"
    else:
        exponent = 3 * math.floor(math.log10(abs(x)) / 3)
        text = f"{x / 10.0 ** exponent:.15g}e{exponent}"
    return text if float(text) == x else repr(x)


def pair_coeff_keywords(material: str | Material, conduction: bool = True,
                        mechanics: bool = True, yield_stress: float | None = None,
                        elastic: bool = False) -> str:
    """The keywords of ``pair_coeff I I`` of pair_style axisph for a material.

    Parameters
    ----------
    material
        A :class:`Material` or the name of one in the library.
    conduction
        With the material's conductivity; False writes ``conduction 0``.
    mechanics
        With the equation of state, the shear modulus and a strength model; False
        gives a heat-only material (``rho0``, ``cv``, ``conduction``).
    yield_stress
        A constant yield stress (``strength constant``) instead of Johnson-Cook.
    elastic
        No strength model (elastic).

    Returns
    -------
    str
        For example ``rho0 2700 cv 880 conduction 209 eos mie 73e9 2 shear 24.8e9
        strength johnson/cook 148.4e6 345.5e6 0.183 0.001 0.895 903 293.15 1``.
    """
    if elastic and yield_stress is not None:
        raise ValueError("a constant yield stress and elastic exclude each other")
    m = load(material) if isinstance(material, str) else material
    words = ["rho0", number(m.rho0), "cv", number(m.cv), "conduction",
             number(m.conductivity) if conduction else "0"]
    if mechanics:
        words += ["eos", "mie", number(m.bulk_modulus), number(m.gruneisen),
                  "shear", number(m.shear_modulus)]
        if yield_stress is not None:
            words += ["strength", "constant", number(yield_stress)]
        elif not elastic:
            words += ["strength", "johnson/cook", *map(number, m.johnson_cook.values())]
    return " ".join(words)

