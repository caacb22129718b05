# SPDX-License-Identifier: GPL-2.0-only
"""Numbers printed in the paper ("A Correct Smoothed Particle Method to Model Structure-Ice
Interaction"), as printed, for comparisons and reports.

Source: shared/data/paper_reference.json (a test checks these against it).  Several printed
values are inconsistent with the paper's own parameters (physics.md §6.3, §10): they are
kept as printed here and flagged where they are used, never "corrected" in place.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["SOURCE", "Table1", "TABLE1", "LevelIceResults", "LEVEL_ICE", "ImmersionTest",
           "IMMERSION_TEST", "IMMERSION_PAPER_EF", "IMMERSION_PAPER_SPH_WATER",
           "ThreePointBending", "THREE_POINT_BENDING", "BREAKING_NOTE"]

SOURCE = "paper, via shared/data/paper_reference.json"


@dataclass(frozen=True)
class Table1:
    """Level ice against a 25 deg slope (paper Table 1), SI units; 2D per metre width."""

    slope_angle_deg: float = 25.0
    slope_speed: float = 3.0
    ice_thickness: float = 1.0
    ice_length: float = 100.0
    damping_zone: float = 10.0
    a_v: float = 1.0
    E: float = 4.0e9
    nu: float = 0.3
    rho_ice: float = 917.0
    rho_water: float = 1025.0


TABLE1 = Table1()


@dataclass(frozen=True)
class LevelIceResults:
    """Paper §5.1.2 as printed."""

    breaking_length_analytic: float = 3.93
    vertical_force_printed: str = "103 N"
    breaking_length_sph_foundation: float = 3.90
    breaking_length_sph_water: float = 3.95


LEVEL_ICE = LevelIceResults()

BREAKING_NOTE = (
    "physics.md §6.3: 3.93 m and '103 N' do not follow from Table 1 (which gives 14.99 m, "
    "15.35 m with E/(1-nu^2)); both are reproduced by l = (EI/k)^(1/4) = 3.538 m with "
    "sigma_f = 1.00 MPa, giving 3.93 m and 103.3 kN/m, so '103 N' is very probably 103 kN per "
    "metre and the paper's parameters behind it are unknown. Report 3.90/3.93 m only as "
    "'paper value, parameters unknown'.")


@dataclass(frozen=True)
class ImmersionTest:
    """Immersion (submersion) resistance of the bow at 0.4 m/s (paper §5.2) [N]."""

    label: str
    mean_resistance: float
    pt1: float
    pt2: float
    segment_ratio: float
    speed: float = 0.4


IMMERSION_TEST = ImmersionTest("Puntigliano (1995) test", 43.80, 11.505, 7.58, 1.83)
IMMERSION_PAPER_EF = ImmersionTest("paper, elastic foundation", 38.78, 9.54, 6.23, 2.16)
IMMERSION_PAPER_SPH_WATER = ImmersionTest("paper, SPH water", 47.15, 12.27, 8.14, 1.81)


@dataclass(frozen=True)
class ThreePointBending:
    """Three-point bending of fresh-water ice (paper §4); span not printed (0.60 m assumed,
    physics.md §7.3)."""

    length: float = 0.650
    width: float = 0.070
    thickness: float = 0.070
    span_assumed: float = 0.60
    indenter_speed: float = 0.763e-3
    E: float = 6.81e9
    nu: float = 0.33
    rho: float = 896.977
    sigma_t: float = 2.4e6
    sigma_c: float = 4.0e6
    strength_experiment: float = 2.50e6
    strength_sph: tuple[tuple[str, float], ...] = (("SPH1", 2.39e6), ("SPH2", 2.41e6),
                                                   ("SPH3", 2.42e6))


THREE_POINT_BENDING = ThreePointBending()
