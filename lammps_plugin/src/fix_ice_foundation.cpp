// SPDX-License-Identifier: GPL-2.0-only
// icecspm: fix ice/foundation -- see fix_ice_foundation.h.

#include "fix_ice_foundation.h"

#include "atom_mass.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace icecspm {

namespace {
const char *const kStyle = "fix ice/foundation";
}

FixIceFoundation::FixIceFoundation(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg < 7)
    error->all(FLERR, "{} takes z_w rho_w g dx [ventilation a_v top-group] [weight yes|no], got {} "
               "argument(s)", kStyle, narg - 3);
  const double water_level = utils::numeric(FLERR, arg[3], false, lmp);
  const double water_density = utils::numeric(FLERR, arg[4], false, lmp);
  const double gravity = utils::numeric(FLERR, arg[5], false, lmp);
  const double spacing = utils::numeric(FLERR, arg[6], false, lmp);
  if (!std::isfinite(water_level))
    error->all(FLERR, 3, "{}: water level z_w must be a finite number, got {}", kStyle, arg[3]);
  if (!(water_density > 0.0) || water_density > 1.0e5)
    error->all(FLERR, 4, "{}: water density rho_w must be in (0, 1e5] kg/m^3, got {}", kStyle, arg[4]);
  if (!(gravity > 0.0) || gravity > 1.0e3)
    error->all(FLERR, 5, "{}: gravity g must be in (0, 1e3] m/s^2, got {}", kStyle, arg[5]);
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    error->all(FLERR, 6, "{}: particle spacing dx must be > 0, got {}", kStyle, arg[6]);

  double ventilation = 0.0;
  int iarg = 7;
  while (iarg < narg) {
    const std::string keyword = arg[iarg];
    if (keyword == "ventilation") {
      if (iarg + 2 >= narg) utils::missing_cmd_args(FLERR, std::string(kStyle) + " ventilation", error);
      ventilation = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(ventilation >= 0.0 && ventilation <= 1.0))
        error->all(FLERR, iarg + 1, "{}: ventilation a_v must be in [0, 1], got {}", kStyle, arg[iarg + 1]);
      const int top_group = group->find(arg[iarg + 2]);
      if (top_group < 0)
        error->all(FLERR, iarg + 2, "{}: ventilation top-surface group {} does not exist", kStyle,
                   arg[iarg + 2]);
      top_groupbit = group->bitmask[top_group];
      iarg += 3;
    } else if (keyword == "weight") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, std::string(kStyle) + " weight", error);
      apply_weight = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "{}: unknown keyword {} (accepted: ventilation, weight)", kStyle, keyword);
    }
  }
  vertical = domain->dimension - 1;
  foundation = IceFoundation::make(water_level, water_density, gravity, spacing, domain->dimension, ventilation);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = kTotals;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 0;
  dynamic_group_allow = 1;
}

int FixIceFoundation::setmask()
{
  return POST_FORCE;
}

void FixIceFoundation::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa; use run_style verlet", kStyle);
  if (!atom->rmass_flag) {
    for (int t = 1; t <= atom->ntypes; t++)
      if (!atom->mass_setflag[t]) error->all(FLERR, "{}: mass of atom type {} is not set", kStyle, t);
  }
}

void FixIceFoundation::setup(int vflag)
{
  post_force(vflag);
}

void FixIceFoundation::post_force(int /*vflag*/)
{
  double **x = atom->x;
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (double &total : local_totals) total = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double z = x[i][vertical];
    const bool top = (mask[i] & top_groupbit) != 0;
    const double lift = foundation.buoyancy(z);
    const double vent = top ? foundation.ventilation_force(z) : 0.0;
    const double mass = atom_mass(atom, i);
    const double weight = apply_weight ? mass * foundation.gravity : 0.0;
    f[i][vertical] += lift + vent - weight;
    local_totals[0] += lift;
    local_totals[1] += vent;
    local_totals[2] += weight;
    if (lift > 0.0) local_totals[3] += 1.0;
    local_totals[4] += foundation.potential(z, top) + weight * (z - foundation.water_level);
  }
  totals_current = false;
}

void FixIceFoundation::gather_totals()
{
  if (totals_current) return;
  MPI_Allreduce(local_totals, totals, kTotals, MPI_DOUBLE, MPI_SUM, world);
  totals_current = true;
}

double FixIceFoundation::compute_scalar()
{
  gather_totals();
  return totals[0] + totals[1] - totals[2];
}

double FixIceFoundation::compute_vector(int n)
{
  gather_totals();
  return totals[n];
}

}    // namespace icecspm
