// SPDX-License-Identifier: GPL-2.0-only
// icecspm: mathematical constants (own namespace; LAMMPS's math_const.h is not shipped).
#ifndef ICECSPM_MATH_CONSTANTS_H
#define ICECSPM_MATH_CONSTANTS_H
namespace icecspm {
constexpr double kPi = 3.14159265358979323846;
}
#endif
