/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_contact.h"

using namespace LAMMPS_NS::Axisph;

// above this share of the critical damping the coupled contact layers need a shorter step
// than the springs' limit gives (two Al blocks meeting at 20 m/s gain 2 % of their kinetic
// energy with 0.7 and 47 % with 1)
static constexpr double MAX_DAMPING = 0.5;

void ContactPenalty::coeffs_to_local()
{
  unpack({&scale, &mu, &zeta});
  require(scale > 0.0, "stiffness", "> 0", scale);
  require(mu >= 0.0, "friction", ">= 0", mu);
  require(zeta >= 0.0 && zeta <= MAX_DAMPING, "damping", "in [0,0.5]", zeta);
}
