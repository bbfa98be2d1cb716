/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_contact.h"

using namespace LAMMPS_NS::Axisph;

void ContactPenalty::coeffs_to_local()
{
  unpack({&scale, &mu, &zeta});
  require(scale > 0.0, "stiffness", "> 0", scale);
  require(mu >= 0.0, "friction", ">= 0", mu);
  require(zeta >= 0.0 && zeta <= MAX_DAMPING, "damping", "in [0,0.5]", zeta);
}
