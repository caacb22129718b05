// SPDX-License-Identifier: GPL-2.0-only
// icecspm: registers every style of the plugin with LAMMPS. Refuses to register (with a clear
// log line) when loaded into a LAMMPS other than the one it was compiled for, since LAMMPS
// itself performs no ABI check.

#include "plugin_abi.h"

#include "compute_cspm_atom.h"
#include "compute_cspm_fragment_atom.h"
#include "fix_cspm_clamp.h"
#include "fix_cspm_solid.h"
#include "fix_ice_damping.h"
#include "fix_ice_foundation.h"
#include "pair_cspm_contact.h"
#include "pair_cspm_solid.h"
#include "pair_cspm_water.h"

#include "lammps.h"
#include "utils.h"

#include <cstring>

#ifndef ICECSPM_LAMMPS_VERSION
#define ICECSPM_LAMMPS_VERSION "22 Jul 2025"
#endif

namespace icecspm {
namespace {

void *create_pair_cspm_solid(void *lmp)
{
  return new PairCSPMSolid(static_cast<LAMMPS_NS::LAMMPS *>(lmp));
}

void *create_pair_cspm_water(void *lmp)
{
  return new PairCSPMWater(static_cast<LAMMPS_NS::LAMMPS *>(lmp));
}

void *create_pair_cspm_contact(void *lmp)
{
  return new PairCSPMContact(static_cast<LAMMPS_NS::LAMMPS *>(lmp));
}

void *create_fix_cspm_solid(void *lmp, int narg, char **arg)
{
  return new FixCSPMSolid(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

void *create_fix_cspm_clamp(void *lmp, int narg, char **arg)
{
  return new FixCSPMClamp(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

void *create_fix_ice_foundation(void *lmp, int narg, char **arg)
{
  return new FixIceFoundation(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

void *create_fix_ice_damping(void *lmp, int narg, char **arg)
{
  return new FixIceDamping(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

void *create_compute_cspm_atom(void *lmp, int narg, char **arg)
{
  return new ComputeCSPMAtom(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

void *create_compute_cspm_fragment_atom(void *lmp, int narg, char **arg)
{
  return new ComputeCSPMFragmentAtom(static_cast<LAMMPS_NS::LAMMPS *>(lmp), narg, arg);
}

}    // namespace
}    // namespace icecspm

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto *instance = static_cast<LAMMPS_NS::LAMMPS *>(lmp);
  if (std::strcmp(instance->version, ICECSPM_LAMMPS_VERSION) != 0) {
    LAMMPS_NS::utils::logmesg(instance,
                              "icecspm: ERROR: plugin compiled for LAMMPS " ICECSPM_LAMMPS_VERSION
                              " but loaded into LAMMPS {}; no icecspm style registered "
                              "(reinstall icecspm against this LAMMPS)\n",
                              instance->version);
    return;
  }
  auto reg = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  lammpsplugin_t plugin;
  plugin.version = ICECSPM_LAMMPS_VERSION;
  plugin.author = "icecspm developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "cspm/solid";
  plugin.info = "CSPM-corrected solid SPH (icecspm)";
  plugin.creator.v1 = &icecspm::create_pair_cspm_solid;
  reg(&plugin, lmp);

  plugin.name = "cspm/water";
  plugin.info = "weakly compressible SPH water, Tait EOS, quintic kernel (icecspm)";
  plugin.creator.v1 = &icecspm::create_pair_cspm_water;
  reg(&plugin, lmp);

  plugin.name = "cspm/contact";
  plugin.info = "repulsive Lennard-Jones-type boundary force of Monaghan 1994 (icecspm)";
  plugin.creator.v1 = &icecspm::create_pair_cspm_contact;
  reg(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "cspm/solid";
  plugin.info = "state and time integration of the CSPM solid (icecspm)";
  plugin.creator.v2 = &icecspm::create_fix_cspm_solid;
  reg(&plugin, lmp);

  plugin.name = "cspm/clamp";
  plugin.info = "no-slip mirror clamp: mirrored v-hat behind a clamp face (icecspm)";
  plugin.creator.v2 = &icecspm::create_fix_cspm_clamp;
  reg(&plugin, lmp);

  plugin.name = "ice/foundation";
  plugin.info = "buoyancy of floating ice with ventilation, paper Eqs. 22-23 (icecspm)";
  plugin.creator.v2 = &icecspm::create_fix_ice_foundation;
  reg(&plugin, lmp);

  plugin.name = "ice/damping";
  plugin.info = "absorbing zone: ramped velocity damping (icecspm)";
  plugin.creator.v2 = &icecspm::create_fix_ice_damping;
  reg(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "cspm/atom";
  plugin.info = "per-atom damage, integrity, von Mises and principal stress (icecspm)";
  plugin.creator.v2 = &icecspm::create_compute_cspm_atom;
  reg(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "cspm/fragment/atom";
  plugin.info = "fragment ID through intact bonds (icecspm)";
  plugin.creator.v2 = &icecspm::create_compute_cspm_fragment_atom;
  reg(&plugin, lmp);
}
