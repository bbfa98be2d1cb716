/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Coefficient handling common to all sub-models.
------------------------------------------------------------------------- */

#include "axisph_sub_model.h"

#include <cmath>
#include <iomanip>
#include <sstream>

using namespace LAMMPS_NS::Axisph;

/* ---------------------------------------------------------------------- */

void SubModel::set_coeffs(const std::vector<double> &values, std::size_t first)
{
  const std::vector<const char *> names = coeff_names();
  if (coeffs.size() != names.size()) coeffs = default_coeffs();
  if (first + values.size() > coeffs.size())
    throw CoeffError(std::string(keyword()) + ": too many coefficients");
  for (std::size_t k = 0; k < values.size(); k++) {
    if (std::isnan(values[k]))
      fail(std::string(names[first + k]) + " is NaN");
    coeffs[first + k] = values[k];
  }
  coeffs_to_local();
}

void SubModel::require(bool ok, const std::string &what, const std::string &condition,
                       double value) const
{
  if (!ok) fail(what + " must be " + condition + ", got " + number(value));
}

void SubModel::unpack(std::initializer_list<double *> members) const
{
  const std::vector<const char *> names = coeff_names();
  std::size_t k = 0;
  for (double *member : members) {
    require(std::isfinite(coeffs[k]), names[k], "finite", coeffs[k]);
    *member = coeffs[k++];
  }
}

void SubModel::fail(const std::string &message) const
{
  throw CoeffError(std::string(keyword()) + ": " + message);
}

std::string LAMMPS_NS::Axisph::number(double value)
{
  std::ostringstream out;
  out << std::setprecision(15) << value;
  return out.str();
}

