/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_material.h"

#include <cmath>

using namespace LAMMPS_NS::Axisph;

/* ---------------------------------------------------------------------- */

void Material::finish()
{
  auto require = [](bool ok, const std::string &what, double value) {
    if (!ok) throw CoeffError(what + ", got " + number(value));
  };
  require(rho0 > 0.0 && std::isfinite(rho0), "rho0 must be > 0", rho0);
  require(cv > 0.0 && std::isfinite(cv), "cv must be > 0", cv);
  require(tref > 0.0 && std::isfinite(tref), "tref must be > 0 K", tref);
  require(conductivity >= 0.0 && std::isfinite(conductivity), "conduction must be >= 0",
          conductivity);
  require(shear >= 0.0 && std::isfinite(shear), "shear modulus must be >= 0", shear);
  require(plastic_heat >= 0.0 && plastic_heat <= 1.0, "plasticheat must be in [0,1]", plastic_heat);
  if (!strength) strength = std::make_shared<StrengthElastic>();
  cavitating = eos && eos->cavitates();
  longitudinal_modulus = (eos ? eos->bulk_modulus() : 0.0) + 4.0 * shear / 3.0;
  if (!eos) {
    if (shear > 0.0) throw CoeffError("shear needs an equation of state (keyword eos)");
    if (strength->plastic()) throw CoeffError("a strength model needs eos and shear > 0");
    return;
  }
  eos->bind(rho0, cv, tref);
  const double k = eos->bulk_modulus(), mu = shear;
  const double poisson = (3.0 * k - 2.0 * mu) / (2.0 * (3.0 * k + mu));
  if (poisson < 0.0)
    throw CoeffError("K = " + number(k) + " and mu = " + number(mu) + " imply a Poisson ratio " +
                     number(poisson) + " < 0");
  if (strength->plastic() && !(shear > 0.0))
    throw CoeffError("a strength model needs eos and shear > 0");
}

/* ---------------------------------------------------------------------- */

double Material::yield(const ParticleState &p) const
{
  if (!strength->plastic() || p.rho < cavitation_density(p.temp)) return 0.0;
  return strength->yield(p.epsp, p.epsdotp, p.temp);
}

double Material::elastic_energy(const Deviator &s, double rho) const
{
  if (!(shear > 0.0)) return 0.0;
  const double tt = -(s.zz + s.rr);
  return (s.zz * s.zz + s.rr * s.rr + tt * tt + 2.0 * s.zr * s.zr) / (4.0 * shear * rho);
}

/* ----------------------------------------------------------------------
   continuity rho_dot = -rho div v, except that a separated particle does not
   expand further (its neighbours move away from a fragment, not from a
   matrix with growing voids); the Jaumann rate (eq. 1) with the spin term as
   the exact rotation by omega_zr dt, which keeps the invariants, then the
   elastic increment 2 mu dt (eps - tr(eps)/3) and the radial return (eq. 2)
   to the yield stress of the state at the start of the step (0 in a cavitated
   matrix). The work of the deviatoric stress over the step (with the stress
   averaged over it: exact for elastic loading) that the elastic energy
   S:S / (4 mu rho) does not store is the plastic work; the share plastic_heat
   of it heats, the rest is stored as cold work. The thermal pressure works on
   the temperature: C_V dT = -p_T d(1/rho) from the thermal part of the EOS.
------------------------------------------------------------------------- */

void Material::advance(ParticleState &p, const StrainRate &e, double dt) const
{
  const double div = e.divergence();
  const double mu = shear;
  const Deviator s0 = p.s;
  const double rho_cav = cavitation_density(p.temp);
  double rho_new = p.rho * (1.0 - dt * div);
  const double rho_sep = cavitating ? eos->separation_of(rho_cav) : 0.0;
  if (rho_new < rho_sep) rho_new = std::max(rho_new, std::min(p.rho, rho_sep));

  Deviator rotated = s0;
  if (mu > 0.0) {
    const double c = cos(e.spin * dt), sn = sin(e.spin * dt);
    const double cc = c * c, ss = sn * sn, cs = c * sn;
    rotated.zz = cc * s0.zz + 2.0 * cs * s0.zr + ss * s0.rr;
    rotated.rr = ss * s0.zz - 2.0 * cs * s0.zr + cc * s0.rr;
    rotated.zr = cs * (s0.rr - s0.zz) + (cc - ss) * s0.zr;
    p.s.zz = rotated.zz + 2.0 * mu * dt * (e.zz - div / 3.0);
    p.s.rr = rotated.rr + 2.0 * mu * dt * (e.rr - div / 3.0);
    p.s.zr = rotated.zr + 2.0 * mu * dt * e.zr;

    const double yield = (rho_new < rho_cav) ? 0.0 : strength->yield(p.epsp, p.epsdotp, p.temp);
    const double deps = radial_return(p.s, yield, mu);
    p.epsp += deps;
    p.epsdotp = deps / dt;
  }

  const double mzz = 0.5 * (p.s.zz + rotated.zz), mrr = 0.5 * (p.s.rr + rotated.rr);
  const double mzr = 0.5 * (p.s.zr + rotated.zr);
  const double power = mzz * e.zz + mrr * e.rr - (mzz + mrr) * e.tt + 2.0 * mzr * e.zr;
  const double plastic =
      dt * power / p.rho - (elastic_energy(p.s, rho_new) - elastic_energy(s0, p.rho));
  const double heat = plastic_heat * plastic;
  p.estore += plastic - heat;
  if (p.rho >= rho_cav && rho_new >= rho_cav)
    p.temp += heat / cv - dt * eos->compression_heating(p.temp) * div;
  else
    p.temp = eos->cavitated_temperature(p.rho, rho_new, p.temp, heat);
  p.rho = rho_new;
}

/* ---------------------------------------------------------------------- */

double Material::heated(double rho, double temp, double dtemp) const
{
  if (rho < cavitation_density(temp))
    return eos->temperature(rho, energy(rho, temp) + cv * dtemp, temp + dtemp);
  return temp + dtemp;
}
