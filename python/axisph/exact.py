"""Exact solutions of the heat-conduction verification cases H1-H3."""

from __future__ import annotations

import numpy as np
from scipy.special import erf, i0e


def diffusivity(conductivity: float, density: float, heat_capacity: float) -> float:
    """kappa = lambda / (rho c)."""
    return conductivity / (density * heat_capacity)


def neumann_1d(x: np.ndarray, x0: float, kt: float, lo: float | None = None,
               hi: float | None = None, nimages: int = 8) -> np.ndarray:
    """1d heat kernel of a unit source at ``x0`` at ``kappa t = kt``.

    With walls ``lo`` and ``hi`` (both given) the walls are adiabatic and the
    kernel is the sum over mirror images of the source (method of images).
    """
    x = np.asarray(x, dtype=float)
    width = 4.0 * kt
    norm = 1.0 / np.sqrt(np.pi * width)
    if lo is None or hi is None:
        return norm * np.exp(-((x - x0) ** 2) / width)
    length = hi - lo
    total = np.zeros_like(x)
    for n in range(-nimages, nimages + 1):
        shift = 2.0 * n * length
        total += np.exp(-((x - x0 - shift) ** 2) / width)
        total += np.exp(-((x - (2.0 * lo - x0) - shift) ** 2) / width)
    return norm * total


def plane_source(x, y, x0, y0, strength, kt, box=None):
    """H1: temperature rise of an instantaneous plane source (paper eq. 21).

    Parameters
    ----------
    strength
        Q / (rho c) in K m^2.
    box
        ``((xlo, xhi), (ylo, yhi))`` adiabatic walls, or None for free space.
    """
    if box is None:
        return strength * neumann_1d(x, x0, kt) * neumann_1d(y, y0, kt)
    (xlo, xhi), (ylo, yhi) = box
    return strength * neumann_1d(x, x0, kt, xlo, xhi) * neumann_1d(y, y0, kt, ylo, yhi)


def ring_source(r, z, r0, z0, strength, kt, zwalls=None):
    """H2: temperature rise of an instantaneous ring source of radius ``r0``.

    ``strength`` is Q / (rho c) in K m^3 over the full revolution.  For
    ``r0 -> 0`` this is the point source Q3 / (4 pi kappa t)^(3/2) exp(-d^2 / 4 kappa t).
    ``zwalls = (zlo, zhi)`` adds adiabatic walls in z by images.
    """
    r = np.asarray(r, dtype=float)
    width = 4.0 * kt
    arg = 2.0 * r * r0 / width
    # exp(-(r^2 + r0^2)/4kt) I0(r r0 / 2kt), with the scaled Bessel function for range
    radial = np.exp(-((r - r0) ** 2) / width) * i0e(arg) / (np.pi * width)
    if zwalls is None:
        axial = neumann_1d(z, z0, kt)
    else:
        axial = neumann_1d(z, z0, kt, zwalls[0], zwalls[1])
    return strength * radial * axial


def effusivity(conductivity: float, density: float, heat_capacity: float) -> float:
    """e = sqrt(lambda rho c)."""
    return float(np.sqrt(conductivity * density * heat_capacity))


def contact_temperature(t1: float, e1: float, t2: float, e2: float) -> float:
    """Interface temperature of two semi-infinite bodies brought into contact."""
    return (e1 * t1 + e2 * t2) / (e1 + e2)


def two_body(z, t, z_interface, upper, lower):
    """H3: temperature of two semi-infinite bodies in contact at ``z_interface``.

    ``upper`` and ``lower`` are ``(T_initial, conductivity, density, heat_capacity)``
    of the bodies at z > z_interface and z < z_interface.
    """
    z = np.asarray(z, dtype=float)
    tu, lu, ru, cu = upper
    tl, ll, rl, cl = lower
    ti = contact_temperature(tu, effusivity(lu, ru, cu), tl, effusivity(ll, rl, cl))
    d = z - z_interface
    ku, kl = diffusivity(lu, ru, cu), diffusivity(ll, rl, cl)
    above = ti + (tu - ti) * erf(np.abs(d) / (2.0 * np.sqrt(ku * t)))
    below = ti + (tl - ti) * erf(np.abs(d) / (2.0 * np.sqrt(kl * t)))
    return np.where(d > 0.0, above, below)
