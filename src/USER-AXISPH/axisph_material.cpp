/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_material.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace Axisph;

static constexpr char CMD[] = "pair_coeff axisph";

/* ---------------------------------------------------------------------- */

static double next_value(LAMMPS *lmp, int narg, char **arg, int iarg)
{
  if (iarg + 1 >= narg)
    utils::missing_cmd_args(FLERR, fmt::format("{} {}", CMD, arg[iarg]), lmp->error);
  return utils::numeric(FLERR, arg[iarg + 1], false, lmp);
}

/* ---------------------------------------------------------------------- */

Material Axisph::parse_material(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  Material mat;
  bool have_rho0 = false, have_cv = false;

  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "rho0") {
      mat.rho0 = next_value(lmp, narg, arg, iarg);
      have_rho0 = true;
      iarg += 2;
    } else if (key == "cv") {
      mat.cv = next_value(lmp, narg, arg, iarg);
      have_cv = true;
      iarg += 2;
    } else if (key == "tref") {
      mat.tref = next_value(lmp, narg, arg, iarg);
      iarg += 2;
    } else if (key == "conduction") {
      mat.conduction.lambda = next_value(lmp, narg, arg, iarg);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown {} keyword: {}", CMD, key);
    }
  }

  if (!have_rho0) error->all(FLERR, "{}: material needs keyword rho0", CMD);
  if (!have_cv) error->all(FLERR, "{}: material needs keyword cv", CMD);
  if (mat.rho0 <= 0.0) error->all(FLERR, "{}: rho0 must be > 0, got {}", CMD, mat.rho0);
  if (mat.cv <= 0.0) error->all(FLERR, "{}: cv must be > 0, got {}", CMD, mat.cv);
  if (mat.tref <= 0.0) error->all(FLERR, "{}: tref must be > 0 K, got {}", CMD, mat.tref);
  if (mat.conduction.lambda < 0.0)
    error->all(FLERR, "{}: conduction must be >= 0, got {}", CMD, mat.conduction.lambda);
  return mat;
}

/* ---------------------------------------------------------------------- */

InterfaceRule Axisph::parse_interface_rule(LAMMPS *lmp, const std::string &word)
{
  Error *error = lmp->error;
  if (word == "harmonic") return InterfaceRule::HARMONIC;
  if (word == "linear") return InterfaceRule::LINEAR;
  error->all(FLERR, "{}: unknown interface conductivity rule {} (use harmonic or linear)", CMD,
             word);
  return InterfaceRule::HARMONIC;
}

const char *Axisph::interface_rule_name(InterfaceRule rule)
{
  return (rule == InterfaceRule::LINEAR) ? "linear" : "harmonic";
}
