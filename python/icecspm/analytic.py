# SPDX-License-Identifier: GPL-2.0-only
"""Analytic references: quintic kernel, elastic moduli and wave speeds, plate and bar modes.

Everything here is pure numpy/scipy and is the *independent* side of every validation row:
the numbers are computed from a case's own input parameters, never typed in.
Formulas and provenance: ``shared/spec/physics.md`` §1 (kernel), §3.2-3.3 (moduli, 2D),
§3.8 (time step), §9.1 (cantilever plate), §9.3 (wave speeds).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from .errors import IcecspmError

__all__ = [
    "quintic_alpha",
    "quintic_w",
    "quintic_dwdr",
    "bulk_modulus",
    "shear_modulus",
    "bulk_modulus_plane_stress",
    "p_wave_modulus",
    "c_bar",
    "c_strip",
    "c_p",
    "c_s",
    "c0",
    "stable_dt",
    "cantilever_kl",
    "cantilever_omega",
    "cantilever_period",
    "cantilever_mode_shape",
    "cantilever_velocity",
    "free_free_bar_period",
    "free_free_bar_mode",
]

#: Support of the quintic spline in units of h (physics.md §1.1).
QUINTIC_SUPPORT = 3.0


# --------------------------------------------------------------------------- kernel (§1)
def quintic_alpha(dim: int, h: float) -> float:
    """Normalisation constant alpha_d of the quintic spline (physics.md §1.2).

    1D: 1/(120 h); 2D: 7/(478 pi h^2); 3D: 1/(120 pi h^3).
    """
    if h <= 0:
        raise IcecspmError(f"h must be > 0, got {h}")
    if dim == 1:
        return 1.0 / (120.0 * h)
    if dim == 2:
        return 7.0 / (478.0 * math.pi * h * h)
    if dim == 3:
        return 1.0 / (120.0 * math.pi * h**3)
    raise IcecspmError(f"dim must be 1, 2 or 3, got {dim}")


def _pos(a):
    return np.where(a > 0.0, a, 0.0)


def quintic_w(r, h: float, dim: int):
    """Quintic spline W(r, h) (physics.md §1.1, paper Eq. 11); support 3h; r may be signed."""
    q = np.abs(np.asarray(r, dtype=float)) / h
    w = _pos(3.0 - q) ** 5 - 6.0 * _pos(2.0 - q) ** 5 + 15.0 * _pos(1.0 - q) ** 5
    return quintic_alpha(dim, h) * w


def quintic_dwdr(r, h: float, dim: int):
    """dW/dr of the quintic spline at distance |r| (physics.md §1.1)."""
    q = np.abs(np.asarray(r, dtype=float)) / h
    d = -5.0 * _pos(3.0 - q) ** 4 + 30.0 * _pos(2.0 - q) ** 4 - 75.0 * _pos(1.0 - q) ** 4
    return quintic_alpha(dim, h) / h * d


# --------------------------------------------------------------------------- moduli (§3.2-3.3)
def _check_material(E: float, nu: float, rho: float | None = None) -> None:
    if not E > 0:
        raise IcecspmError(f"E must be > 0 Pa, got {E}")
    if not -1.0 < nu < 0.5:
        raise IcecspmError(f"nu must be in (-1, 0.5), got {nu}")
    if rho is not None and not rho > 0:
        raise IcecspmError(f"rho must be > 0 kg/m^3, got {rho}")


def bulk_modulus(E: float, nu: float) -> float:
    """K = E / (3 (1 - 2 nu))."""
    _check_material(E, nu)
    return E / (3.0 * (1.0 - 2.0 * nu))


def shear_modulus(E: float, nu: float) -> float:
    """G = E / (2 (1 + nu))."""
    _check_material(E, nu)
    return E / (2.0 * (1.0 + nu))


def bulk_modulus_plane_stress(E: float, nu: float) -> float:
    """2D-effective bulk modulus of plane stress, K2D = E / (2 (1 - nu)) (physics.md §3.3)."""
    _check_material(E, nu)
    return E / (2.0 * (1.0 - nu))


def p_wave_modulus(E: float, nu: float) -> float:
    """M = K + 4G/3 = E (1 - nu) / ((1 + nu)(1 - 2 nu)) (3D and plane strain)."""
    return bulk_modulus(E, nu) + 4.0 * shear_modulus(E, nu) / 3.0


def c_bar(E: float, nu: float, rho: float) -> float:
    """Thin bar (uniaxial stress) speed sqrt(E/rho); nu only validated."""
    _check_material(E, nu, rho)
    return math.sqrt(E / rho)


def c_strip(E: float, nu: float, rho: float) -> float:
    """Plate / plane-strain strip speed sqrt(E / (rho (1 - nu^2)))."""
    _check_material(E, nu, rho)
    return math.sqrt(E / (rho * (1.0 - nu * nu)))


def c_p(E: float, nu: float, rho: float) -> float:
    """Longitudinal (uniaxial strain) speed sqrt((K + 4G/3)/rho)."""
    _check_material(E, nu, rho)
    return math.sqrt(p_wave_modulus(E, nu) / rho)


def c_s(E: float, nu: float, rho: float) -> float:
    """Shear wave speed sqrt(G/rho)."""
    _check_material(E, nu, rho)
    return math.sqrt(shear_modulus(E, nu) / rho)


def c0(E: float, nu: float, rho: float) -> float:
    """EOS sound speed sqrt(K/rho0) (physics.md §3.2)."""
    _check_material(E, nu, rho)
    return math.sqrt(bulk_modulus(E, nu) / rho)


def stable_dt(
    h: float,
    E: float,
    nu: float,
    rho: float,
    alpha: float,
    beta: float = 0.0,
    vmax: float = 0.0,
    phimax: float = 0.0,
    cfl: float = 0.25,
) -> float:
    """Stable time step as ``fix cspm/solid`` estimates it (docs/dev/style-syntax.md):

    C h / (c_p + |v| + 0.6 (alpha c0 + beta max|phi|)), C = ``cfl`` (default 0.25).
    """
    if h <= 0 or cfl <= 0:
        raise IcecspmError("h and cfl must be > 0")
    denom = c_p(E, nu, rho) + vmax + 0.6 * (alpha * c0(E, nu, rho) + beta * phimax)
    return cfl * h / denom


# --------------------------------------------------------------------------- plate (§9.1)
def cantilever_kl(mode: int = 1) -> float:
    """Root of cos(kL) cosh(kL) = -1 (clamped-free beam); mode 1 -> 1.8751040687."""
    if mode < 1:
        raise IcecspmError(f"mode must be >= 1, got {mode}")
    # roots lie near (2n - 1) pi / 2; bracket each within +-pi/2 of it
    centre = (2 * mode - 1) * math.pi / 2.0
    f = lambda z: math.cos(z) * math.cosh(z) + 1.0  # noqa: E731
    return brentq(f, max(centre - 1.0, 0.1), centre + 1.0, xtol=1e-14, rtol=1e-15)


def cantilever_omega(
    E: float, nu: float, rho: float, L: float, H: float, plane_strain: bool = True
) -> float:
    """Angular frequency of the fundamental cantilever mode (physics.md §9.1).

    omega^2 = E' H^2 k^4 / (12 rho), k = kL/L, E' = E/(1 - nu^2) in plane strain, E otherwise.
    """
    _check_material(E, nu, rho)
    if L <= 0 or H <= 0:
        raise IcecspmError(f"L and H must be > 0, got L={L}, H={H}")
    k = cantilever_kl() / L
    e_eff = E / (1.0 - nu * nu) if plane_strain else E
    return math.sqrt(e_eff * H * H * k**4 / (12.0 * rho))


def cantilever_period(
    E: float, nu: float, rho: float, L: float, H: float, plane_strain: bool = True
) -> float:
    """T = 2 pi / omega; 0.2540 s for Gray et al.'s plate in plane strain."""
    return 2.0 * math.pi / cantilever_omega(E, nu, rho, L, H, plane_strain)


def cantilever_mode_shape(x, L: float):
    """F(x) = (cos kL + cosh kL)(cosh kx - cos kx) + (sin kL - sinh kL)(sinh kx - sin kx)."""
    kl = cantilever_kl()
    k = kl / L
    x = np.asarray(x, dtype=float)
    a = math.cos(kl) + math.cosh(kl)
    b = math.sin(kl) - math.sinh(kl)
    return a * (np.cosh(k * x) - np.cos(k * x)) + b * (np.sinh(k * x) - np.sin(k * x))


def cantilever_velocity(x, L: float, vf: float, c0_value: float):
    """Initial v_y(x) = V_f c0 F(x)/F(L) for x > 0 (free part), 0 for x <= 0 (clamp)."""
    x = np.asarray(x, dtype=float)
    f = cantilever_mode_shape(x, L) / float(cantilever_mode_shape(L, L))
    return np.where(x > 0.0, vf * c0_value * f, 0.0)


# --------------------------------------------------------------------------- bar (§9.3)
def free_free_bar_period(L: float, c: float) -> float:
    """Fundamental period of a free-free bar of length L and wave speed c: 2L/c."""
    if L <= 0 or c <= 0:
        raise IcecspmError(f"L and c must be > 0, got L={L}, c={c}")
    return 2.0 * L / c


def free_free_bar_mode(x, L: float):
    """Fundamental free-free mode shape cos(pi x / L), x from the left end."""
    return np.cos(np.pi * np.asarray(x, dtype=float) / L)
