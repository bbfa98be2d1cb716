"""Hertz's elastic impact of a sphere on a half-space (or of two spheres).

With the effective modulus ``1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2``, the effective radius
``R`` and mass ``m`` and the approach speed ``v``, the contact force is
``F = (4/3) E* sqrt(R) delta^(3/2)`` at the approach ``delta`` of the two bodies; the
largest approach, force and contact radius are

    delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5)
    F_max = (4/3) E* sqrt(R) delta_max^(3/2),   a_max = sqrt(R delta_max)

and the force history follows from ``m delta'' = -F(delta)``: in units of ``delta_max`` and
``delta_max / v`` it is ``x'' = -(5/4) x^(3/2)``, ``x(0) = 0``, ``x'(0) = 1``, with
``F / F_max = x^(3/2)``. The whole contact lasts ``2 int_0^1 dx / sqrt(1 - x^(5/2))
= 2.9432`` of ``delta_max / v`` (Johnson, Contact Mechanics, 1985, section 11.4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate


def effective_modulus(e1: float, nu1: float, e2: float | None = None,
                      nu2: float | None = None) -> float:
    """E* of two elastic bodies; a rigid second body when ``e2`` is None."""
    compliance = (1.0 - nu1 ** 2) / e1
    if e2 is not None:
        compliance += (1.0 - nu2 ** 2) / e2
    return 1.0 / compliance


def youngs_modulus(bulk: float, shear: float) -> float:
    """E = 9 K G / (3 K + G)."""
    return 9.0 * bulk * shear / (3.0 * bulk + shear)


def poisson_ratio(bulk: float, shear: float) -> float:
    """nu = (3 K - 2 G) / (2 (3 K + G))."""
    return (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear))


def duration_share(level: float) -> float:
    """The time during which ``F >= level F_max``, in units of ``delta_max / v``."""
    x0 = level ** (2.0 / 3.0)
    # x = 1 - u^2 removes the square-root singularity at x = 1
    def integrand(u: float) -> float:
        return 2.0 * u / math.sqrt(1.0 - (1.0 - u * u) ** 2.5) if u > 0.0 else 2.0 / math.sqrt(2.5)
    value, _ = integrate.quad(integrand, 0.0, math.sqrt(1.0 - x0), epsabs=1e-13, epsrel=1e-12)
    return 2.0 * value


@dataclass(frozen=True)
class Hertz:
    """The impact of effective modulus, radius and mass at the approach speed."""

    modulus: float
    radius: float
    mass: float
    speed: float

    @property
    def delta_max(self) -> float:
        """Largest approach of the two bodies."""
        return (15.0 * self.mass * self.speed ** 2
                / (16.0 * self.modulus * math.sqrt(self.radius))) ** 0.4

    @property
    def force_max(self) -> float:
        """Largest contact force."""
        return 4.0 / 3.0 * self.modulus * math.sqrt(self.radius) * self.delta_max ** 1.5

    @property
    def contact_radius(self) -> float:
        """Largest radius of the contact area."""
        return math.sqrt(self.radius * self.delta_max)

    @property
    def peak_pressure(self) -> float:
        """Largest contact pressure, 3 F_max / (2 pi a_max^2) = (2 / pi) E* a_max / R."""
        return 1.5 * self.force_max / (math.pi * self.contact_radius ** 2)

    def history(self, points: int = 200) -> tuple[np.ndarray, np.ndarray]:
        """Times from the first touch and contact forces over the whole contact."""
        def rhs(_tau: float, y: np.ndarray) -> list[float]:
            return [y[1], -1.25 * max(y[0], 0.0) ** 1.5]
        tau = np.linspace(0.0, duration_share(0.0), points)
        sol = integrate.solve_ivp(rhs, (0.0, tau[-1]), [0.0, 1.0], t_eval=tau, rtol=1e-10,
                                  atol=1e-12)
        x = np.clip(sol.y[0], 0.0, None)
        return tau * self.delta_max / self.speed, self.force_max * x ** 1.5

    def duration(self, level: float = 0.0) -> float:
        """Time during which the force is at least ``level`` of its largest value (0: the
        whole contact, 2.9432 delta_max / v)."""
        return duration_share(level) * self.delta_max / self.speed


def sneddon_ratio(contact_ratio: float) -> float:
    """The force of a rigid sphere of radius R indenting an elastic half-space with the
    contact radius a = ``contact_ratio`` R (Sneddon's exact solution for the spherical
    gap) over Hertz's force (the paraboloidal gap) at the same approach. With
    ``A = ln((R + a) / (R - a))``: ``delta = a A / 2`` and
    ``F = (E* / 2) ((a^2 + R^2) A - 2 a R)`` (Sneddon, Int. J. Eng. Sci. 3, 1965, 47);
    the ratio tends to 1 as a / R -> 0, with a deviation of order (a / R)^2."""
    a = contact_ratio
    log = math.log((1.0 + a) / (1.0 - a))
    delta = 0.5 * a * log
    return 0.5 * ((1.0 + a * a) * log - 2.0 * a) / (4.0 / 3.0 * delta ** 1.5)

