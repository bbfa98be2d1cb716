/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_material.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using namespace Axisph;

static constexpr char CMD[] = "pair_coeff axisph";
static constexpr int MAX_ITER = 50;
static constexpr double TOLERANCE = 1.0e-13;

/* ---------------------------------------------------------------------- */

double Strength::yield(double epsp, double epsdotp, double temp) const
{
  if (kind == ELASTIC) return std::numeric_limits<double>::max();
  if (kind == CONSTANT) return y0;

  // Johnson-Cook (eq. 3): no rate softening below epsdot0, no strength at or above Tm
  if (temp >= tmelt) return 0.0;
  const double hardening = a + ((epsp > 0.0) ? b * pow(epsp, n) : 0.0);
  const double rate = (epsdotp > epsdot0) ? 1.0 + c * log(epsdotp / epsdot0) : 1.0;
  const double thomol = (temp > troom) ? (temp - troom) / (tmelt - troom) : 0.0;
  return hardening * rate * (1.0 - pow(thomol, m));
}

/* ---------------------------------------------------------------------- */

double Material::sound_speed(double rho, double temp) const
{
  return sqrt((eos.bulk + 4.0 * shear / 3.0) / matrix_density(rho, temp));
}

/* ----------------------------------------------------------------------
   e(rho, T) = e_cold(max(rho, rho_cav(T))) + C_V (T - T0) = e, by fixed-point iteration:
   d e_cold / dT through the thermal expansion of the matrix is a small part of C_V
------------------------------------------------------------------------- */

double Material::temperature(double rho, double e, double temp) const
{
  for (int k = 0; k < MAX_ITER; k++) {
    const double next = tref + (e - cold_energy(matrix_density(rho, temp))) / cv;
    const bool done = fabs(next - temp) <= TOLERANCE * fabs(next);
    temp = next;
    if (done) break;
  }
  return temp;
}

/* ----------------------------------------------------------------------
   the step is split at the cavitation density rho_cav of the start
   temperature: above it the equation of state (its cold energy is a state
   function, the thermal pressure works on the temperature), below it the
   voids open or close against the pressure of the void law at the start of
   that part, and the temperature follows from the energy balance; unsplit, a
   step from a compressed state into cavitation would take the work of the
   compressed pressure over the whole volume change
------------------------------------------------------------------------- */

double Material::cavitated_temperature(double rho, double rho_new, double temp, double q) const
{
  const double rho_cav = cavitation_density(temp);
  if (rho >= rho_cav) {
    // voids open: the equation of state down to rho_cav, then the tension pmin
    const double t_cav = temp + eos.gamma * (temp - tref) * (rho_cav - rho) / rho;
    const double work = -eos.pmin * (1.0 / rho_new - 1.0 / rho_cav);
    return temperature(rho_new, energy(rho_cav, t_cav) + q + work, t_cav);
  }
  const double work = -pressure(rho, temp) * (1.0 / std::min(rho_new, rho_cav) - 1.0 / rho);
  if (rho_new < rho_cav) return temperature(rho_new, energy(rho, temp) + q + work, temp);
  // voids close: the void law up to rho_cav, then the equation of state
  const double t_cav = tref + (energy(rho, temp) + work - cold_energy(rho_cav)) / cv;
  return t_cav + eos.gamma * (t_cav - tref) * (rho_new - rho_cav) / rho_cav + q / cv;
}

/* ----------------------------------------------------------------------
   p(rho, T) = p:  Gamma C_V dT rho^2 + (K - p) rho - K rho0 = 0
------------------------------------------------------------------------- */

double Material::density_at_pressure(double p, double temp) const
{
  if (!eos.active) return rho0;
  const double a = eos.gamma * cv * (temp - tref);
  if (a == 0.0 && p == 0.0) return rho0;
  const double k = eos.bulk;
  const double b = k - p;
  return 2.0 * k * rho0 / (b + sqrt(std::max(b * b + 4.0 * a * k * rho0, 0.0)));
}

/* ---------------------------------------------------------------------- */

namespace {

// reads the numbers after keyword arg[iarg]
class Reader {
 public:
  Reader(LAMMPS *lmp, int narg, char **arg) : lmp(lmp), narg(narg), arg(arg) {}

  double value(int iarg, int k, const char *what) const
  {
    if (iarg + k >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("{} {} ({})", CMD, arg[iarg], what), lmp->error);
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  }

 private:
  LAMMPS *lmp;
  int narg;
  char **arg;
};

}    // namespace

/* ---------------------------------------------------------------------- */

Material Axisph::parse_material(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  const Reader read(lmp, narg, arg);
  Material mat;
  bool have_rho0 = false, have_cv = false, have_shear = false, have_pmin = false;

  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "rho0") {
      mat.rho0 = read.value(iarg, 1, "density");
      have_rho0 = true;
      iarg += 2;
    } else if (key == "cv") {
      mat.cv = read.value(iarg, 1, "specific heat");
      have_cv = true;
      iarg += 2;
    } else if (key == "tref") {
      mat.tref = read.value(iarg, 1, "temperature");
      iarg += 2;
    } else if (key == "conduction") {
      mat.conduction.lambda = read.value(iarg, 1, "conductivity");
      iarg += 2;
    } else if (key == "eos") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} eos", CMD), error);
      if (std::string(arg[iarg + 1]) != "mie")
        error->all(FLERR, "{}: unknown eos {} (use mie)", CMD, arg[iarg + 1]);
      mat.eos.active = true;
      mat.eos.bulk = read.value(iarg, 2, "bulk modulus K");
      mat.eos.gamma = read.value(iarg, 3, "Grueneisen coefficient");
      iarg += 4;
    } else if (key == "pmin") {
      mat.eos.pmin = read.value(iarg, 1, "tensile cutoff");
      mat.eos.voids = read.value(iarg, 2, "void volume of separation");
      have_pmin = true;
      iarg += 3;
    } else if (key == "shear") {
      mat.shear = read.value(iarg, 1, "shear modulus");
      have_shear = true;
      iarg += 2;
    } else if (key == "strength") {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, fmt::format("{} strength", CMD), error);
      const std::string model = arg[iarg + 1];
      if (model == "elastic") {
        mat.strength.kind = Strength::ELASTIC;
        iarg += 2;
      } else if (model == "constant") {
        mat.strength.kind = Strength::CONSTANT;
        mat.strength.y0 = read.value(iarg, 2, "yield stress");
        iarg += 3;
      } else if (model == "johnson/cook") {
        auto &s = mat.strength;
        s.kind = Strength::JOHNSON_COOK;
        s.a = read.value(iarg, 2, "johnson/cook A");
        s.b = read.value(iarg, 3, "johnson/cook B");
        s.n = read.value(iarg, 4, "johnson/cook n");
        s.c = read.value(iarg, 5, "johnson/cook C");
        s.m = read.value(iarg, 6, "johnson/cook m");
        s.tmelt = read.value(iarg, 7, "johnson/cook Tm");
        s.troom = read.value(iarg, 8, "johnson/cook Troom");
        s.epsdot0 = read.value(iarg, 9, "johnson/cook epsdot0");
        iarg += 10;
      } else {
        error->all(FLERR, "{}: unknown strength model {} (use elastic, constant or johnson/cook)",
                   CMD, model);
      }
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

  if (have_shear && !mat.eos.active)
    error->all(FLERR, "{}: shear needs an equation of state (keyword eos)", CMD);
  if (have_pmin && !mat.eos.active)
    error->all(FLERR, "{}: pmin needs an equation of state (keyword eos)", CMD);
  if (have_pmin && !(mat.eos.pmin <= 0.0 && std::isfinite(mat.eos.pmin)))
    error->all(FLERR, "{}: pmin must be a tension (<= 0), got {}", CMD, mat.eos.pmin);
  if (have_pmin && !(mat.eos.voids > 0.0 && std::isfinite(mat.eos.voids)))
    error->all(FLERR, "{}: pmin void volume must be > 0, got {}", CMD, mat.eos.voids);
  if (mat.eos.active) {
    if (mat.eos.bulk <= 0.0)
      error->all(FLERR, "{}: bulk modulus K must be > 0, got {}", CMD, mat.eos.bulk);
    if (mat.eos.gamma < 0.0)
      error->all(FLERR, "{}: Grueneisen coefficient must be >= 0, got {}", CMD, mat.eos.gamma);
    if (mat.shear < 0.0) error->all(FLERR, "{}: shear modulus must be >= 0, got {}", CMD, mat.shear);
    const double k = mat.eos.bulk, mu = mat.shear;
    const double poisson = (3.0 * k - 2.0 * mu) / (2.0 * (3.0 * k + mu));
    if (poisson < 0.0)
      error->all(FLERR, "{}: K = {} and mu = {} imply a Poisson ratio {:.3f} < 0", CMD, k, mu,
                 poisson);
  }
  if (mat.strength.kind != Strength::ELASTIC && !(mat.eos.active && mat.shear > 0.0))
    error->all(FLERR, "{}: a strength model needs eos and shear > 0", CMD);

  const auto &s = mat.strength;
  if (s.kind == Strength::CONSTANT && s.y0 < 0.0)
    error->all(FLERR, "{}: yield stress must be >= 0, got {}", CMD, s.y0);
  if (s.kind == Strength::JOHNSON_COOK) {
    if (s.a < 0.0 || s.b < 0.0 || s.c < 0.0)
      error->all(FLERR, "{}: johnson/cook A, B and C must be >= 0, got {} {} {}", CMD, s.a, s.b, s.c);
    if (s.n <= 0.0 || s.m <= 0.0)
      error->all(FLERR, "{}: johnson/cook n and m must be > 0, got {} {}", CMD, s.n, s.m);
    if (s.tmelt <= s.troom)
      error->all(FLERR, "{}: johnson/cook Tm = {} must exceed Troom = {}", CMD, s.tmelt, s.troom);
    if (s.epsdot0 <= 0.0)
      error->all(FLERR, "{}: johnson/cook epsdot0 must be > 0, got {}", CMD, s.epsdot0);
  }
  return mat;
}

/* ---------------------------------------------------------------------- */

InterfaceRule Axisph::parse_interface_rule(LAMMPS *lmp, const std::string &word)
{
  if (word == "harmonic") return InterfaceRule::HARMONIC;
  if (word == "linear") return InterfaceRule::LINEAR;
  lmp->error->all(FLERR, "{}: unknown interface conductivity rule {} (use harmonic or linear)",
                  CMD, word);
  return InterfaceRule::HARMONIC;
}
