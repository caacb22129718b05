#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Static breaking length and force of the level-ice case (paper Eqs. 6-7, Table 1) beside
the paper's printed 3.93 m / "103 N", with the horizontal force on the slope (Eqs. 1-2).

    python analysis/breaking_length.py [--sigma-f PA] [--mu MU ...] [--thickness M]
"""

from __future__ import annotations

import argparse

from icecspm import analytic
from icecspm.paper import BREAKING_NOTE, LEVEL_ICE, TABLE1


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sigma-f", type=float, default=1.0e6,
                   help="flexural strength [Pa] for Eq. 6 (default 1 MPa, the value that "
                   "reproduces the paper's 103 with l = 3.54 m)")
    p.add_argument("--mu", type=float, nargs="+", default=[0.0, 0.05, 0.1, 0.15],
                   help="hull-ice friction coefficients for F_h/F_v (default 0 0.05 0.1 0.15)")
    p.add_argument("--thickness", type=float, default=TABLE1.ice_thickness,
                   help=f"ice thickness [m] (default Table 1: {TABLE1.ice_thickness})")
    a = p.parse_args(argv)
    t = TABLE1
    print(f"Table 1: E = {t.E:.3g} Pa, nu = {t.nu}, h = {a.thickness} m, rho_w = {t.rho_water} "
          f"kg/m^3, g = {analytic.G_GRAVITY}; per metre width, k = rho_w g b")
    print(f"sigma_f = {a.sigma_f / 1e6:.3g} MPa\n")
    print(f"{'modulus':<12}{'l [m]':>9}{'1/lambda':>10}{'L_B Eq.7 [m]':>14}"
          f"{'F_v Eq.6 [kN/m]':>17}")
    refs = [analytic.level_ice_breaking(t.E, t.nu, a.thickness, t.rho_water, a.sigma_f,
                                        plate=pl) for pl in (False, True)]
    for r in refs:
        print(f"{r.modulus:<12}{r.l:>9.3f}{r.inv_lambda:>10.3f}{r.breaking_length:>14.3f}"
              f"{r.breaking_force / 1e3:>17.2f}")
    print(f"{'paper':<12}{'':>9}{'':>10}{LEVEL_ICE.breaking_length_analytic:>14.3f}"
          f"{LEVEL_ICE.vertical_force_printed:>17}")
    # the reading of physics.md §6.3: the l that gives the printed length (x* = 1.1107 l)
    l_fit = LEVEL_ICE.breaking_length_analytic / analytic.breaking_length(1.0, 1.0)
    print(f"{'l from 3.93':<12}{l_fit:>9.3f}{'':>10}{LEVEL_ICE.breaking_length_analytic:>14.3f}"
          f"{analytic.breaking_force(a.sigma_f, a.thickness, l_fit) / 1e3:>17.2f}")
    print(f"(paper SPH: {LEVEL_ICE.breaking_length_sph_foundation} m elastic foundation, "
          f"{LEVEL_ICE.breaking_length_sph_water} m SPH water)\n")
    print(f"Horizontal force on the {t.slope_angle_deg:g} deg slope, F_h = F_v (sin a + mu cos a)"
          "/(cos a - mu sin a):")
    print(f"{'mu':>6}{'F_h/F_v':>10}" + "".join(f"{'F_h ' + r.modulus + ' [kN/m]':>22}"
                                              for r in refs))
    for mu in a.mu:
        ratio = analytic.slope_force_ratio(t.slope_angle_deg, mu)
        print(f"{mu:>6.3g}{ratio:>10.3f}" + "".join(f"{ratio * r.breaking_force / 1e3:>22.2f}"
                                                   for r in refs))
    print("\nNote: " + BREAKING_NOTE)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
