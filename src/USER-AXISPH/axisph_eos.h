/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Equations of state p(rho, T) and the cold energy that goes with them,
   with an optional tensile cutoff (cavitation).
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_EOS_H
#define LMP_AXISPH_EOS_H

#include "axisph_sub_model.h"

#include <algorithm>

namespace LAMMPS_NS {
namespace Axisph {

class EOS : public SubModel {
 public:
  // the material's reference density rho0, heat capacity C_V and reference temperature T0
  void bind(double rho0_, double cv_, double tref_)
  {
    rho0 = rho0_;
    cv = cv_;
    tref = tref_;
  }

  virtual double pressure(double rho, double temp) const = 0;
  // specific cold energy e_c(rho); the internal energy is e_c + C_V (T - T0)
  virtual double cold_energy(double rho) const = 0;
  virtual double bulk_modulus() const = 0;
  // (rho / T) dT/drho at constant entropy times T: the temperature rise of a relative
  // compression drho / rho in the thermal part of the equation of state
  virtual double compression_heating(double temp) const = 0;
  // density of pressure p at temperature T
  virtual double density_at_pressure(double p, double temp) const = 0;

  // cavitation: below the cavitation density the matrix keeps that density and voids open
  virtual bool cavitates() const { return false; }
  virtual double cavitation_density(double /*temp*/) const { return 0.0; }
  // below the separation density the voids carry no tension: a separated particle
  double separation_density(double temp) const
  {
    return separation_of(cavitation_density(temp));
  }
  // the separation density of the temperature whose cavitation density is rho_cav
  virtual double separation_of(double /*rho_cav*/) const { return 0.0; }
  // temperature after a step from rho to rho_new (temp at its start) that starts or ends
  // below the cavitation density, with the heat q per mass of the deviatoric stress
  virtual double cavitated_temperature(double rho, double rho_new, double temp, double q) const;

  double matrix_density(double rho, double temp) const
  {
    return cavitates() ? std::max(rho, cavitation_density(temp)) : rho;
  }
  // density of zero pressure at temperature T (thermal expansion)
  double zero_pressure_density(double temp) const { return density_at_pressure(0.0, temp); }
  // specific internal energy of the matrix
  double energy(double rho, double temp) const
  {
    return cold_energy(matrix_density(rho, temp)) + cv * (temp - tref);
  }
  // temperature of specific energy e at density rho (the iteration starts at temp)
  double temperature(double rho, double e, double temp) const;

 protected:
  double rho0 = 0.0, cv = 0.0, tref = 0.0;
};

// cold + thermal equation of state (paper section 1):
//   p = K (1 - rho0/rho) + Gamma rho C_V (T - T0),  e_c = K/(2 rho0) (1 - rho0/rho)^2;
// with a tensile cutoff pmin the material cavitates where this p would fall below pmin, and
// the tension falls linearly to 0 as the voids grow to the share `voids` of the matrix
class EOSMie : public EOS {
 public:
  const char *keyword() const override { return "mie"; }
  std::vector<const char *> coeff_names() const override
  {
    return {"bulk modulus K", "Grueneisen coefficient", "pmin", "void volume of separation"};
  }
  int num_input_coeffs() const override { return 2; }
  std::vector<double> default_coeffs() const override;

  double pressure(double rho, double temp) const override
  {
    const double p = bulk * (1.0 - rho0 / rho) + gamma * rho * cv * (temp - tref);
    if (p >= pmin) return p;
    const double opened = cavitation_density(temp) / rho - 1.0;
    return pmin * std::max(1.0 - opened / voids, 0.0);
  }
  double cold_energy(double rho) const override
  {
    const double s = 1.0 - rho0 / rho;
    return 0.5 * bulk / rho0 * s * s;
  }
  double bulk_modulus() const override { return bulk; }
  double compression_heating(double temp) const override { return gamma * (temp - tref); }
  double density_at_pressure(double p, double temp) const override;

  bool cavitates() const override { return cutoff; }
  double cavitation_density(double temp) const override
  {
    return cutoff ? density_at_pressure(pmin, temp) : 0.0;
  }
  double separation_of(double rho_cav) const override
  {
    return cutoff ? rho_cav / (1.0 + voids) : 0.0;
  }
  double cavitated_temperature(double rho, double rho_new, double temp, double q) const override;

  // the tensile cutoff: pmin <= 0 and the void share at which the tension is gone
  void set_cutoff(double pmin_, double voids_) { set_coeffs({pmin_, voids_}, 2); }

 protected:
  void coeffs_to_local() override;

 private:
  double bulk = 0.0, gamma = 0.0;
  double pmin = 0.0, voids = 0.0;
  bool cutoff = false;
};

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
