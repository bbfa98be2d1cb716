/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Artificial viscosity Pi_ab of a pair of particles of one body (paper
   eq. 10) and the per-particle switch that scales it.
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_VISCOSITY_H
#define LMP_AXISPH_VISCOSITY_H

#include "axisph_sub_model.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace Axisph {

// Balsara's factor (J. Comput. Phys. 121, 357, 1995) |div v| / (|div v| + |curl v| +
// 1e-4 c / h): 0 in pure shear and rigid rotation, 1 in pure compression or expansion
inline double balsara_factor(double div, double curl, double c, double h)
{
  return fabs(div) / (fabs(div) + fabs(curl) + 1.0e-4 * c / h);
}

// Monaghan's viscosity: for particles a, b at r_a - r_b = (dr, dz) with v_b - v_a =
// (dvr, dvz), mu = h (v_ba . r_ba) / (r^2 + eps h^2) and, for approaching pairs only,
// Pi = f_ab (alpha cbar mu - beta mu^2) rhobar with the pair's mean sound speed and
// density and the mean switch f_ab = (f_a + f_b) / 2 of the two particles
class Viscosity : public SubModel {
 public:
  std::vector<double> default_coeffs() const override { return {1.0, 2.0, 0.01, 0.35}; }

  // the coefficients with the smoothing length, for the pair loops
  struct Pair {
    double alpha, beta, eps, h;

    double operator()(double dr, double dz, double dvr, double dvz, double cbar, double rhobar,
                      double fbar) const
    {
      const double vdotr = -(dvr * dr + dvz * dz);
      const double mu = h * vdotr / (dr * dr + dz * dz + eps * h * h);
      return (vdotr < 0.0) ? fbar * (alpha * cbar * mu - beta * mu * mu) * rhobar : 0.0;
    }
  };
  Pair with_length(double h) const { return {alpha, beta, eps, h}; }
  // false with alpha = beta = 0: the pair loops leave the viscosity out
  bool acts() const { return alpha > 0.0 || beta > 0.0; }

  // the switch f of a particle with velocity divergence div and curl |curl| (sound speed c,
  // smoothing length h): 1 for the paper's form
  virtual double factor(double div, double curl, double c, double h) const = 0;
  // the switch after a step dt; a switch with a memory (the per-particle share a and the
  // divergence of the last step) updates it, dt = 0 (the setup of a run) records div only;
  // one without is factor()
  virtual double switch_after_step(double div, double curl, double c, double h,
                                   double /*dt*/, double & /*a*/, double & /*div_last*/) const
  {
    return factor(div, curl, c, h);
  }
  // set the option name (fmin, decay) to value; false if the model has no such option
  virtual bool set_option(const std::string & /*name*/, double /*value*/) { return false; }
  // the speed its viscosity adds to the signal speed of the time step, for a particle of
  // switch f compressed at the rate -div
  double signal_speed(double f, double div, double h) const
  {
    return (div < 0.0) ? f * beta * h * -div : 0.0;
  }

 protected:
  double alpha = 1.0, beta = 2.0, eps = 0.01;
  void check_alpha_beta_eps();
};

// the paper's form: the viscosity acts wherever a pair approaches
class ViscosityMonaghan : public Viscosity {
 public:
  const char *keyword() const override { return "monaghan"; }
  std::vector<const char *> coeff_names() const override { return {"alpha", "beta", "eps"}; }
  int num_input_coeffs() const override { return 3; }
  std::vector<double> default_coeffs() const override { return {1.0, 2.0, 0.01}; }
  double factor(double, double, double, double) const override { return 1.0; }

 protected:
  void coeffs_to_local() override;
};

// Balsara's switch (J. Comput. Phys. 121, 357, 1995) f = |div v| / (|div v| + |curl v| +
// 1e-4 c / h), not below the floor fmin: down to fmin in pure shear and rigid rotation
// (div v = 0), 1 in pure compression or expansion
class ViscosityBalsara : public Viscosity {
 public:
  const char *keyword() const override { return "balsara"; }
  std::vector<const char *> coeff_names() const override
  {
    return {"alpha", "beta", "eps", "fmin"};
  }
  int num_input_coeffs() const override { return 3; }
  double factor(double div, double curl, double c, double h) const override
  {
    const double f = balsara_factor(div, curl, c, h);
    return (f < fmin) ? fmin : f;
  }
  bool set_option(const std::string &name, double value) override;

 protected:
  void coeffs_to_local() override;

 private:
  double fmin = 0.35;
};

// Cullen and Dehnen's switch (Mon. Not. R. Astron. Soc. 408, 669, 2010): a particle's
// share a of the viscosity rises at once to a_loc = xi H^2 A / (c^2 + H^2 A), with A =
// max(-d(div v)/dt, 0) the rate at which its compression grows (from the divergence of the
// last step), H = 2h the kernel support and xi Balsara's factor without floor as the
// shear limiter; below a_loc it decays towards it over the time h / (decay c).  The
// viscosity acts with max(a, fmin): fully in a shock as it forms, then hardly in a steady
// compression, a resolved wave, shear or rotation
class ViscosityCullenDehnen : public Viscosity {
 public:
  const char *keyword() const override { return "cullen"; }
  std::vector<const char *> coeff_names() const override
  {
    return {"alpha", "beta", "eps", "fmin", "decay"};
  }
  int num_input_coeffs() const override { return 3; }
  std::vector<double> default_coeffs() const override { return {1.0, 2.0, 0.01, 0.05, 0.05}; }
  double factor(double div, double curl, double c, double h) const override
  {
    return balsara_factor(div, curl, c, h);
  }
  double switch_after_step(double div, double curl, double c, double h, double dt, double &a,
                           double &div_last) const override;
  bool set_option(const std::string &name, double value) override;

 protected:
  void coeffs_to_local() override;

 private:
  double fmin = 0.05, decay = 0.05;
};

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
