/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   The sub-model table: one line per model, keyword -> slot -> creator.
   A new model is a class in the file of its slot and one line here.
------------------------------------------------------------------------- */

#include "axisph_registry.h"

#include "axisph_contact.h"
#include "axisph_contact_heat.h"
#include "axisph_eos.h"
#include "axisph_strength.h"
#include "axisph_viscosity.h"

using namespace LAMMPS_NS::Axisph;

namespace {

using Creator = SubModel *(*) ();

template <class T> SubModel *creator()
{
  return new T();
}

struct Entry {
  Slot slot;
  const char *keyword;
  Creator create;
};

const Entry TABLE[] = {
    {Slot::EOS, "mie", &creator<EOSMie>},
    {Slot::STRENGTH, "elastic", &creator<StrengthElastic>},
    {Slot::STRENGTH, "constant", &creator<StrengthConstant>},
    {Slot::STRENGTH, "johnson/cook", &creator<StrengthJohnsonCook>},
    {Slot::STRENGTH, "zerilli/armstrong", &creator<StrengthZerilliArmstrong>},
    {Slot::VISCOSITY, "balsara", &creator<ViscosityBalsara>},
    {Slot::VISCOSITY, "monaghan", &creator<ViscosityMonaghan>},
    {Slot::VISCOSITY, "cullen", &creator<ViscosityCullenDehnen>},
    {Slot::CONTACT_FORCE, "penalty", &creator<ContactPenalty>},
    {Slot::CONTACT_FORCE, "stress", &creator<ContactStress>},
    {Slot::CONTACT_HEAT, "harmonic", &creator<ContactHeatHarmonic>},
    {Slot::CONTACT_HEAT, "linear", &creator<ContactHeatLinear>},
};

}    // namespace

/* ---------------------------------------------------------------------- */

std::unique_ptr<SubModel> LAMMPS_NS::Axisph::create_sub_model(Slot slot, const std::string &keyword)
{
  for (const Entry &entry : TABLE)
    if (entry.slot == slot && keyword == entry.keyword)
      return std::unique_ptr<SubModel>(entry.create());
  return nullptr;
}

std::string LAMMPS_NS::Axisph::sub_model_keywords(Slot slot)
{
  std::string out;
  for (const Entry &entry : TABLE)
    if (entry.slot == slot) out += (out.empty() ? "" : ", ") + std::string(entry.keyword);
  return out;
}
