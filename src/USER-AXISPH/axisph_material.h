/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_MATERIAL_H
#define LMP_AXISPH_MATERIAL_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace Axisph {

// conductivity of a pair of particles of two different bodies (paper eqs. 17-19)
enum class InterfaceRule { HARMONIC, LINEAR };

// Fourier conduction with a constant conductivity (W/(m K))
struct Conduction {
  double lambda = 0.0;

  bool active() const { return lambda > 0.0; }
};

// one material: reference state, heat capacity and its physics slots
struct Material {
  double rho0 = 0.0;      // reference density
  double cv = 0.0;        // specific heat at constant volume
  double tref = 293.15;   // reference temperature T0 of the internal energy
  Conduction conduction;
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
const char *interface_rule_name(InterfaceRule rule);

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
