// SPDX-License-Identifier: GPL-2.0-only
// icecspm: compute cspm/fragment/atom -- see compute_cspm_fragment_atom.h.

#include "compute_cspm_fragment_atom.h"

#include "pair_cspm_solid.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace icecspm {

ComputeCSPMFragmentAtom::ComputeCSPMFragmentAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "compute cspm/fragment/atom takes no arguments after the group, got {}", narg - 3);
  peratom_flag = 1;
  size_peratom_cols = 0;
}

ComputeCSPMFragmentAtom::~ComputeCSPMFragmentAtom()
{
  memory->destroy(labels);
}

void ComputeCSPMFragmentAtom::init()
{
  pair = dynamic_cast<PairCSPMSolid *>(force->pair_match("^cspm/solid$", 0));
  if (!pair) error->all(FLERR, "compute cspm/fragment/atom requires pair_style cspm/solid");
}

void ComputeCSPMFragmentAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax_alloc) {
    memory->destroy(labels);
    nmax_alloc = atom->nmax;
    memory->create(labels, nmax_alloc, "cspm/fragment/atom:labels");
    vector_atom = labels;
  }
  pair->fragment_labels(labels);
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(mask[i] & groupbit)) labels[i] = 0.0;
}

double ComputeCSPMFragmentAtom::memory_usage()
{
  return static_cast<double>(nmax_alloc) * sizeof(double);
}

}    // namespace icecspm
