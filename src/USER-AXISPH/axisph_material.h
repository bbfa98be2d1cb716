/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   A material: reference state, heat capacity, conductivity, shear modulus,
   and its equation of state and strength sub-models; the constitutive
   update of one particle over a time step (paper eqs. 1, 2, 9).
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_MATERIAL_H
#define LMP_AXISPH_MATERIAL_H

#include "axisph_eos.h"
#include "axisph_strength.h"

#include <cmath>
#include <memory>

namespace LAMMPS_NS {
namespace Axisph {

// a particle whose Shepard sum over its own body is below this has too few neighbours to
// measure a strain (about 1 in the bulk, 0.5 at a flat surface, 0.1 alone): the default of
// pair axisph erode, and a lone fragment for fix axisph
constexpr double FEW_NEIGHBOURS = 0.2;

// the state of one particle that the constitutive update changes
struct ParticleState {
  double rho, temp;
  Deviator s;
  double epsp, epsdotp;    // equivalent plastic strain and its rate
  double estore = 0.0;     // specific energy of cold work, the plastic work not turned to heat
};

// strain rates eps_zz, eps_rr, eps_tt, eps_zr and spin omega_zr of a particle (eq. 9)
struct StrainRate {
  double zz, rr, tt, zr, spin;
  double divergence() const { return zz + rr + tt; }
};

struct Material {
  double rho0 = 0.0;          // reference density
  double cv = 0.0;            // specific heat at constant volume
  double tref = 293.15;       // reference temperature T0 of the internal energy
  double shear = 0.0;         // shear modulus mu
  double conductivity = 0.0;  // Fourier conductivity lambda
  double plastic_heat = 1.0;  // share of the plastic work that becomes heat (Taylor-Quinney)
  std::shared_ptr<EOS> eos;              // none: heat only (no stress, no motion)
  std::shared_ptr<Strength> strength;    // yield stress of the deviator

  // checks the combination and binds the sub-models to the reference state; throws
  // CoeffError
  void finish();

  bool mechanical() const { return eos != nullptr; }
  bool conducts() const { return conductivity > 0.0; }

  double pressure(double rho, double temp) const { return eos ? eos->pressure(rho, temp) : 0.0; }
  // specific internal energy e = e_cold + C_V (T - T0) of the equation of state
  double energy(double rho, double temp) const
  {
    return eos ? eos->energy(rho, temp) : cv * (temp - tref);
  }
  // specific elastic energy of the deviatoric stress, S:S / (4 mu rho)
  double elastic_energy(const Deviator &s, double rho) const;
  // all of the specific internal energy of a particle: the equation of state's, the
  // elastic energy of its deviator and its cold work
  double total_energy(const ParticleState &p) const
  {
    return energy(p.rho, p.temp) + elastic_energy(p.s, p.rho) + p.estore;
  }
  // the longitudinal modulus K + 4 mu / 3
  double modulus() const { return longitudinal_modulus; }
  // true if the equation of state has a tensile cutoff
  bool has_cutoff() const { return cavitating; }
  // longitudinal sound speed sqrt((K + 4 mu / 3) / rho_matrix)
  double sound_speed(double rho, double temp) const
  {
    return sqrt(longitudinal_modulus / matrix_density(rho, temp));
  }
  double zero_pressure_density(double temp) const
  {
    return eos ? eos->zero_pressure_density(temp) : rho0;
  }
  double cavitation_density(double temp) const
  {
    return cavitating ? eos->cavitation_density(temp) : 0.0;
  }
  double matrix_density(double rho, double temp) const
  {
    return cavitating ? eos->matrix_density(rho, temp) : rho;
  }
  // true if the matrix is stretched below ratio rho0 (torn, for fix axisph's rhoratio lo)
  // (ratio 0: never, without the cavitation density's root)
  bool stretched_below(double rho, double temp, double ratio) const
  {
    return ratio > 0.0 && matrix_density(rho, temp) < ratio * rho0;
  }
  // the yield stress of the state, 0 for a cavitated matrix
  double yield(const ParticleState &p) const;

  // density, deviatoric stress and temperature of one particle after a step dt with the
  // strain rates e: continuity, Jaumann rate and radial return, heating by the plastic
  // work and the thermal pressure
  void advance(ParticleState &p, const StrainRate &e, double dt) const;
  // the temperature after heat C_V dT; in a cavitated particle it also expands the matrix
  double heated(double rho, double temp, double dtemp) const;

 private:
  // set by finish() for the per-atom functions
  bool cavitating = false;              // the equation of state has a tensile cutoff
  double longitudinal_modulus = 0.0;    // K + 4 mu / 3
};

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
