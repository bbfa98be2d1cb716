/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_MATERIAL_H
#define LMP_AXISPH_MATERIAL_H

#include <algorithm>
#include <limits>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace Axisph {

// conductivity of a pair of particles of two different bodies (paper eqs. 17-19)
enum class InterfaceRule { HARMONIC, LINEAR };

// Fourier conduction with a constant conductivity
struct Conduction {
  double lambda = 0.0;

  bool active() const { return lambda > 0.0; }
};

// cold + thermal equation of state (paper section 1):
// p = K (1 - rho0/rho) + Gamma rho C_V (T - T0),  e_cold = K/(2 rho0) (1 - rho0/rho)^2;
// with a tensile cutoff pmin the material cavitates where this p would fall below pmin
struct EquationOfState {
  bool active = false;
  double bulk = 0.0;     // bulk modulus K
  double gamma = 0.0;    // Grueneisen coefficient
  double pmin = -std::numeric_limits<double>::infinity();    // tensile cutoff
  double voids = 0.0;    // void volume, per matrix volume, at which the tension is gone

  bool cutoff() const { return pmin > -std::numeric_limits<double>::infinity(); }
};

// yield stress of the deviatoric stress (paper eq. 3, or a constant)
struct Strength {
  enum Kind { ELASTIC, CONSTANT, JOHNSON_COOK };
  Kind kind = ELASTIC;
  double y0 = 0.0;                               // constant yield stress
  double a = 0.0, b = 0.0, n = 1.0, c = 0.0;     // Johnson-Cook A, B, n, C
  double m = 1.0, tmelt = 0.0, troom = 293.15;   // thermal softening
  double epsdot0 = 1.0;                          // reference plastic strain rate

  // Y(eps_p, epsdot_p, T); a huge value for ELASTIC
  double yield(double epsp, double epsdotp, double temp) const;
};

// one material: reference state, heat capacity and its physics slots
struct Material {
  double rho0 = 0.0;      // reference density
  double cv = 0.0;        // specific heat at constant volume
  double tref = 293.15;   // reference temperature T0 of the internal energy
  double shear = 0.0;     // shear modulus mu
  Conduction conduction;
  EquationOfState eos;
  Strength strength;

  // pressure at density rho: the equation of state, or in a cavitated particle the
  // tension pmin, which falls linearly to 0 as the voids grow to eos.voids of the matrix
  double pressure(double rho, double temp) const
  {
    const double p = eos.bulk * (1.0 - rho0 / rho) + eos.gamma * rho * cv * (temp - tref);
    if (p >= eos.pmin) return p;
    const double voids = cavitation_density(temp) / rho - 1.0;
    return eos.pmin * std::max(1.0 - voids / eos.voids, 0.0);
  }
  double cold_energy(double rho) const
  {
    const double s = 1.0 - rho0 / rho;
    return 0.5 * eos.bulk / rho0 * s * s;
  }
  // specific internal energy e = e_cold + C_V (T - T0), e_cold of the matrix
  double energy(double rho, double temp) const
  {
    return (eos.active ? cold_energy(matrix_density(rho, temp)) : 0.0) + cv * (temp - tref);
  }
  // temperature of specific energy e at density rho (start the iteration at temp)
  double temperature(double rho, double e, double temp) const;
  // temperature after a step from rho to rho_new (temp at its start) that starts or ends
  // below the cavitation density, with the heat q per mass of the deviatoric stress
  double cavitated_temperature(double rho, double rho_new, double temp, double q) const;
  // density at which the equation of state gives pressure p at temperature T
  double density_at_pressure(double p, double temp) const;
  // density of zero pressure at temperature T (thermal expansion of the cold + thermal EOS)
  double zero_pressure_density(double temp) const { return density_at_pressure(0.0, temp); }
  // below the cavitation density voids open: the matrix keeps this density and carries
  // no deviatoric stress (0 without a cutoff)
  double cavitation_density(double temp) const
  {
    return eos.cutoff() ? density_at_pressure(eos.pmin, temp) : 0.0;
  }
  // below the separation density the voids have taken all tension (p = 0): a separated
  // particle, a fragment whose bulk density no longer measures its matrix
  double separation_density(double temp) const
  {
    return eos.cutoff() ? cavitation_density(temp) / (1.0 + eos.voids) : 0.0;
  }
  double matrix_density(double rho, double temp) const
  {
    return eos.cutoff() ? std::max(rho, cavitation_density(temp)) : rho;
  }
  // longitudinal sound speed sqrt((K + 4 mu / 3) / rho_matrix)
  double sound_speed(double rho, double temp) const;
};

// parse the "keyword value ..." list of a pair_coeff I I line into a material
Material parse_material(LAMMPS *lmp, int narg, char **arg);

// conductivity seen by particle i (conductivity li) from particle j (lj) of another body
inline double interface_conductivity(InterfaceRule rule, double li, double lj, double r, double cut)
{
  if (rule == InterfaceRule::LINEAR) return li + (lj - li) * r / cut;
  const double sum = li + lj;
  return (sum > 0.0) ? 2.0 * li * lj / sum : 0.0;
}

InterfaceRule parse_interface_rule(LAMMPS *lmp, const std::string &word);

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
