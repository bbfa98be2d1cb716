/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_viscosity.h"

#include <algorithm>

using namespace LAMMPS_NS::Axisph;

void Viscosity::check_alpha_beta_eps()
{
  require(alpha >= 0.0, "alpha", ">= 0", alpha);
  require(beta >= 0.0, "beta", ">= 0", beta);
  require(eps > 0.0, "eps", "> 0", eps);
}

void ViscosityMonaghan::coeffs_to_local()
{
  unpack({&alpha, &beta, &eps});
  check_alpha_beta_eps();
}

void ViscosityBalsara::coeffs_to_local()
{
  unpack({&alpha, &beta, &eps, &fmin});
  check_alpha_beta_eps();
  require(fmin >= 0.0 && fmin <= 1.0, "fmin", "in [0,1]", fmin);
}

bool ViscosityBalsara::set_option(const std::string &name, double value)
{
  if (name != "fmin") return false;
  set_coeffs({value}, 3);
  return true;
}

void ViscosityCullenDehnen::coeffs_to_local()
{
  unpack({&alpha, &beta, &eps, &fmin, &decay});
  check_alpha_beta_eps();
  require(fmin >= 0.0 && fmin <= 1.0, "fmin", "in [0,1]", fmin);
  require(decay > 0.0, "decay", "> 0", decay);
}

bool ViscosityCullenDehnen::set_option(const std::string &name, double value)
{
  if (name == "fmin")
    set_coeffs({value}, 3);
  else if (name == "decay")
    set_coeffs({value}, 4);
  else
    return false;
  return true;
}

double ViscosityCullenDehnen::switch_after_step(double div, double curl, double c, double h,
                                                double dt, double &a, double &div_last) const
{
  if (dt > 0.0) {
    const double growth = std::max(-(div - div_last) / dt, 0.0);
    const double support2 = 4.0 * h * h;
    const double local = factor(div, curl, c, h) * support2 * growth / (c * c + support2 * growth);
    a = (local >= a) ? local : local + (a - local) * exp(-dt * decay * c / h);
  }
  div_last = div;
  return std::max(a, fmin);
}
