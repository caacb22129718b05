// SPDX-License-Identifier: GPL-2.0-only
// icecspm: pair_style cspm/contact -- see pair_cspm_contact.h for the force law.

#include "pair_cspm_contact.h"

#include "atom_mass.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

using namespace LAMMPS_NS;

namespace icecspm {

namespace {
const char *const kStyle = "pair_style cspm/contact";
constexpr double kMaxExponent = 32.0;
// indices of the pair_style arguments (named: a literal 0 would be ambiguous in error->all)
constexpr int kArgStrength = 0, kArgRange = 1, kArgExponent1 = 2, kArgExponent2 = 3;
constexpr int kRestartTag = 0x43535043;    // "CSPC"
constexpr int kRestartVersion = 1;
constexpr int kRestartReals = 4;
}    // namespace

PairCSPMContact::PairCSPMContact(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  restartinfo = 1;
  one_coeff = 0;
  manybody_flag = 0;
}

PairCSPMContact::~PairCSPMContact()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairCSPMContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "cspm/contact:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "cspm/contact:cutsq");
  ntypes_alloc = n;
  laws.assign(static_cast<std::size_t>(n + 1) * (n + 1), RepulsiveLJ());
}

/* ---------------------------------------------------------------------------------------------
   pair_style cspm/contact D r0 [p1 p2]
------------------------------------------------------------------------------------------------ */

void PairCSPMContact::settings(int narg, char **arg)
{
  if (narg != 2 && narg != 4)
    error->all(FLERR, "{} takes D r0 [p1 p2] (2 or 4 arguments), got {}", kStyle, narg);
  const double D = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(D > 0.0) || !std::isfinite(D))
    error->all(FLERR, kArgStrength, "{}: strength D must be > 0 m^2/s^2, got {}", kStyle, arg[0]);
  const double r0 = utils::numeric(FLERR, arg[1], false, lmp);
  if (!(r0 > 0.0) || !std::isfinite(r0))
    error->all(FLERR, kArgRange, "{}: range r0 must be > 0 m, got {}", kStyle, arg[1]);
  double p1 = 12.0, p2 = 4.0;
  if (narg == 4) {
    p1 = utils::numeric(FLERR, arg[2], false, lmp);
    p2 = utils::numeric(FLERR, arg[3], false, lmp);
    if (!(p2 > 0.0) || p2 > kMaxExponent)
      error->all(FLERR, kArgExponent2, "{}: exponent p2 must be in (0, {}], got {}", kStyle, kMaxExponent, arg[3]);
    if (!(p1 > p2) || p1 > kMaxExponent)
      error->all(FLERR, kArgExponent1, "{}: exponent p1 must be in (p2, {}] = ({}, {}] (repulsive below r0), got {}",
                 kStyle, kMaxExponent, p2, kMaxExponent, arg[2]);
  }
  global_strength = D;
  global_range = r0;
  exponent1 = p1;
  exponent2 = p2;
  // pairs already given keep their own D and r0 but take the new exponents
  if (allocated)
    for (auto &l : laws) l.set(l.strength(), l.range(), p1, p2);
}

/* ---------------------------------------------------------------------------------------------
   pair_coeff I J [D r0]
------------------------------------------------------------------------------------------------ */

void PairCSPMContact::coeff(int narg, char **arg)
{
  if (narg != 2 && narg != 4)
    error->all(FLERR, "pair_coeff for cspm/contact takes I J [D r0] (2 or 4 arguments), got {}", narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  double D = global_strength, r0 = global_range;
  if (narg == 4) {
    D = utils::numeric(FLERR, arg[2], false, lmp);
    r0 = utils::numeric(FLERR, arg[3], false, lmp);
    if (!(D > 0.0) || !std::isfinite(D))
      error->all(FLERR, 2, "pair_coeff cspm/contact: strength D must be > 0 m^2/s^2, got {}", arg[2]);
    if (!(r0 > 0.0) || !std::isfinite(r0))
      error->all(FLERR, 3, "pair_coeff cspm/contact: range r0 must be > 0 m, got {}", arg[3]);
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      law(i, j).set(D, r0, exponent1, exponent2);
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "pair_coeff cspm/contact {} {}: no type pair I <= J in these ranges", arg[0], arg[1]);
}

void PairCSPMContact::init_style()
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) continue;
      for (int t : {i, j})
        if (!atom->rmass_flag && (!atom->mass_setflag || !atom->mass_setflag[t]))
          error->all(FLERR, "{}: mass of atom type {} is not set (the contact force scales with "
                     "the masses)", kStyle, t);
    }
  neighbor->add_request(this);    // half list
}

double PairCSPMContact::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "{}: no pair_coeff for atom types {} {} (pair_coeff I J [D r0]; there is "
               "no mixing)", kStyle, i, j);
  law(j, i) = law(i, j);
  return law(i, j).range();
}

void PairCSPMContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special = force->special_lj;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double mi = atom_mass(atom, i);
    double fxi = 0.0, fyi = 0.0, fzi = 0.0;
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int jraw = jlist[jj];
      const int j = jraw & NEIGHMASK;
      const int jtype = type[j];
      const double delx = xi - x[j][0], dely = yi - x[j][1], delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      if (rsq >= cutsq[itype][jtype]) continue;
      const double factor = special[sbmask(jraw)];
      double f_over_r, phi;
      law(itype, jtype).force_and_potential(std::sqrt(rsq), f_over_r, phi);
      const double mass = harmonic_mean_mass(mi, atom_mass(atom, j));
      const double fpair = factor * mass * f_over_r;
      fxi += delx * fpair;
      fyi += dely * fpair;
      fzi += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag)
        ev_tally(i, j, nlocal, newton_pair, eflag ? factor * mass * phi : 0.0, 0.0, fpair, delx, dely,
                 delz);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    f[i][2] += fzi;
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

double PairCSPMContact::single(int i, int j, int itype, int jtype, double rsq, double,
                               double factor_lj, double &fforce)
{
  double f_over_r, phi;
  law(itype, jtype).force_and_potential(std::sqrt(rsq), f_over_r, phi);
  const double mass = harmonic_mean_mass(atom_mass(atom, i), atom_mass(atom, j));
  fforce = factor_lj * mass * f_over_r;
  return factor_lj * mass * phi;
}

/* ---------------------------------------------------------------------------------------------
   restart: the settings and every type pair's D and r0
------------------------------------------------------------------------------------------------ */

void PairCSPMContact::write_restart_settings(FILE *fp)
{
  const int header[3] = {kRestartTag, kRestartVersion, kRestartReals};
  const double reals[kRestartReals] = {global_strength, global_range, exponent1, exponent2};
  fwrite(header, sizeof(int), 3, fp);
  fwrite(reals, sizeof(double), kRestartReals, fp);
}

void PairCSPMContact::read_restart_settings(FILE *fp)
{
  int header[3] = {0, 0, 0};
  if (comm->me == 0) utils::sfread(FLERR, header, sizeof(int), 3, fp, nullptr, error);
  MPI_Bcast(header, 3, MPI_INT, 0, world);
  if (header[0] != kRestartTag || header[1] != kRestartVersion || header[2] != kRestartReals)
    error->all(FLERR, "{}: the restart file's settings are not cspm/contact format version {} "
               "(tag {:#x}, version {}): rerun the input deck from its start", kStyle,
               kRestartVersion, header[0], header[1]);
  double reals[kRestartReals];
  if (comm->me == 0) utils::sfread(FLERR, reals, sizeof(double), kRestartReals, fp, nullptr, error);
  MPI_Bcast(reals, kRestartReals, MPI_DOUBLE, 0, world);
  global_strength = reals[0];
  global_range = reals[1];
  exponent1 = reals[2];
  exponent2 = reals[3];
}

void PairCSPMContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double values[2] = {law(i, j).strength(), law(i, j).range()};
        fwrite(values, sizeof(double), 2, fp);
      }
    }
}

void PairCSPMContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double values[2];
      if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 2, fp, nullptr, error);
      MPI_Bcast(values, 2, MPI_DOUBLE, 0, world);
      law(i, j).set(values[0], values[1], exponent1, exponent2);
    }
}

}    // namespace icecspm
