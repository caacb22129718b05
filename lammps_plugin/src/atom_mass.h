// SPDX-License-Identifier: GPL-2.0-only
// icecspm: the mass of a local atom, per-atom (rmass) or per-type, as every icecspm style uses it.

#ifndef ICECSPM_ATOM_MASS_H
#define ICECSPM_ATOM_MASS_H

#include "atom.h"

namespace icecspm {

inline double atom_mass(const LAMMPS_NS::Atom *atom, int i)
{
  return atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
}

}    // namespace icecspm

#endif
