/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   The SPH sums of the paper's eqs. 8-10 and 12-19 over a half neighbour
   list; x is the radius r and y the axial coordinate z.  One call of
   compute() is one time step:

     kernel sums      areas S, Shepard sums W~ and W (eqs. 8, 16), the
                      gradient corrections L and the own-body velocity
                      gradients, which particles touch another body
     strain rates     eq. 9 (own body; the paper's contact adds its pairs)
     conduction       eq. 10 with the interface terms of eqs. 17-19
     state            fix axisph advances density, stress, temperature
     momentum         eq. 9 within each body, contact between bodies

   In axisymmetric mode a pair near the axis also interacts with the
   mirror image of its partner (axisph_mirror.h) in the radial velocity
   gradients and forces: the radial velocity is odd across the axis.  The
   axial ones use the particles only, so that the pair terms of the axial
   force are antisymmetric and an isolated body keeps its axial momentum.  The loops over the
   neighbours of one atom away from the axis are "omp simd" loops: the
   partners in one neighbour list are distinct atoms, so the scatter of a
   pair's terms to its partner never meets another lane's.
------------------------------------------------------------------------- */

#include "pair_axisph.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_axisph.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "axisph_contact.h"
#include "axisph_contact_heat.h"
#include "axisph_dispatch.h"
#include "axisph_mirror.h"
#include "axisph_registry.h"
#include "axisph_viscosity.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace Axisph;

static constexpr double DEFAULT_HFAC = 2.0;
static constexpr char DEFAULT_VISCOSITY[] = "balsara";
static constexpr double DEFAULT_ART_EPS = 0.3;
static constexpr double DEFAULT_ART_N = 4.0;
static constexpr double DEFAULT_ALPHA_U = 0.1;
// marks the artificial conductivity in the settings of a restart file
static constexpr int RESTART_FLOW_TAG = -20261218;
static constexpr int RESTART_RING_TAG = -20261225;
// smallest eigenvalue ratio of the moment matrix the gradient correction keeps
static constexpr double DEFAULT_QMIN = 0.2;
// a particle whose own-body Shepard sum falls below this share of a full kernel is eroded
static constexpr double DEFAULT_ERODE = FEW_NEIGHBOURS;
static constexpr char COEFF[] = "pair_coeff axisph";
// a particle touches another body when the other's share of its kernel sum is at least
// (1 - TOUCH_SLACK) of that of touching flat surfaces (the round-off of the sums aside)
static constexpr double TOUCH_SLACK = 1.0e-3;
// two atoms closer than this share of the spacing at the start of a run coincide
static constexpr double COINCIDENT = 1.0e-3;
// the smallest hfac: a kernel support of 1.5 spacings reaches the nearest neighbours
static constexpr double HFAC_MIN = 0.75;

// columns of wacc: Shepard sums over all bodies (W~) and the own body (W), the moment
// matrix M and the raw velocity gradients of the own body, the parts of M and of the
// axial velocity gradients from mirror images, the kernel sum of the own body's particles
// that touch another body, and that of the other bodies in reference areas (phi)
enum { ACC_WALL, ACC_WBODY, ACC_MRR, ACC_MZZ, ACC_MRZ, ACC_DUDZ, ACC_DVDR, ACC_DUDR, ACC_DVDZ,
       ACC_IMRR, ACC_IMZZ, ACC_IMRZ, ACC_IDUDZ, ACC_IDUDR, ACC_SPREAD, ACC_PHI, NACC };
// columns of shep: the gradient corrections of the radial (L, with mirror images) and the
// axial (U, without) velocity components, W~, the touching kernel sum, W, phi
enum { SH_LRR, SH_LZZ, SH_LRZ, SH_URR, SH_UZZ, SH_URZ, SH_WTILDE, SH_SPREAD, SH_WBODY, SH_PHI,
       NSHEP };
// columns of msum: velocity gradients (strain rates), the SPH force and heating sums
// (viscous heat, heat of the artificial conductivity, work of the artificial stress) and
// the contact forces, energy and stiffness (momentum)
enum { SUM_DUDZ, SUM_DVDR, SUM_DUDR, SUM_DVDZ, SUM_FZ, SUM_FR, SUM_VISC, SUM_FLOW, SUM_ART,
       SUM_SLIDE, SUM_PFZ, SUM_PFR, SUM_EPOT, SUM_STIFF, SUM_FRICTION, SUM_DAMP, NSUM };
// the momentum pass keeps the forces of the artificial stress and of the viscosity in the
// columns of the velocity gradients, which the strain rates have taken by then
enum { SUM_ARTFR = SUM_DUDZ, SUM_ARTFZ = SUM_DVDR, SUM_VISCFR = SUM_DUDR, SUM_VISCFZ = SUM_DVDZ };
// columns of pairdata: the stress the pair loops use (r-weighted in the axisymmetric
// form), the gradient corrections L and U, sound speed, density, area, radius, viscosity
// switch, Shepard sum W of the own body, pressure and temperature
enum { PD_SZZ, PD_SRR, PD_SZR, PD_LRR, PD_LZZ, PD_LRZ, PD_URR, PD_UZZ, PD_URZ, PD_C, PD_RHO,
       PD_VOL, PD_R, PD_F, PD_W, PD_P, PD_T, NPD };
// wacc and msum share their rows (msum is filled from wacc once wacc is no longer needed):
// rows of NWORK values
static constexpr int NWORK = NACC;
static_assert(NSUM <= NWORK, "the sums of msum fit in the rows of wacc");

/* ---------------------------------------------------------------------- */

PairAxisph::PairAxisph(LAMMPS *lmp) :
    Pair(lmp), fix(nullptr), halo(lmp, this), contact(nullptr), nmax(0), vol(nullptr),
    spread(nullptr), overlap(nullptr),
    wacc(nullptr), shep(nullptr), msum(nullptr), press(nullptr), rart(nullptr), pairdata(nullptr)
{
  single_enable = 0;
  restartinfo = 1;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;
  comm_forward = NSHEP;
  comm_reverse = NWORK;
  hfac = DEFAULT_HFAC;
  momentum_form = CONSERVATIVE;
  viscosity = create<Viscosity>(Slot::VISCOSITY, DEFAULT_VISCOSITY);
  viscosity->set_coeffs({});
  art_eps = DEFAULT_ART_EPS;
  alpha_u = DEFAULT_ALPHA_U;
  art_n = DEFAULT_ART_N;
  art_wref = 1.0;
  corr_qmin = DEFAULT_QMIN;
  erode = DEFAULT_ERODE;
  vector_loops = 1;
  default_rule = "harmonic";
  default_force = "penalty";
  axisym = 1;
  heat_flag = mech_flag = any_contact = kernel_contact = gated = static_positions = 0;
  spacing = touch_threshold = 0.0;
  weights_step = -1;
  natoms_checked = 0;
}

/* ---------------------------------------------------------------------- */

PairAxisph::~PairAxisph()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(contact);
  }
  destroy_work_arrays();
}

void PairAxisph::destroy_work_arrays()
{
  memory->destroy(vol);
  memory->destroy(spread);
  memory->destroy(overlap);
  memory->destroy(wacc);
  memory->destroy(shep);
  msum = nullptr;
  memory->destroy(press);
  memory->destroy(rart);
  memory->destroy(pairdata);
}

/* ---------------------------------------------------------------------- */

void PairAxisph::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(contact, n, n, "pair:contact");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      contact[i][j] = (i != j);
    }
  mat.assign(n, Material());
  contact_heat.assign(n, std::vector<std::shared_ptr<ContactHeat>>(n));
  contact_force.assign(n, std::vector<std::shared_ptr<ContactForce>>(n));
}

/* ----------------------------------------------------------------------
   pair_style axisph keyword value ...
------------------------------------------------------------------------- */

void PairAxisph::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto word = [&](int k) -> std::string {
      if (iarg + k >= narg) utils::missing_cmd_args(FLERR, "pair_style axisph " + key, error);
      return arg[iarg + k];
    };
    auto value = [&](int k) { return utils::numeric(FLERR, word(k), false, lmp); };
    auto form = [&]() {
      const std::string name = word(1);
      if (name != "conservative" && name != "shepard")
        error->all(FLERR, "Pair style axisph: {} must be conservative or shepard, got {}", key,
                   name);
      return name == "conservative";
    };

    if (key == "hfac") {
      hfac = value(1);
      if (!(hfac > 0.0) || !std::isfinite(hfac))
        error->all(FLERR, "Pair style axisph: hfac must be > 0, got {}", hfac);
      if (hfac < HFAC_MIN)
        error->all(FLERR, "Pair style axisph: hfac {} gives a kernel support 2h of {} spacings, "
                   "too short to reach the neighbours (hfac >= {})", hfac, 2.0 * hfac, HFAC_MIN);
      iarg += 2;
    } else if (key == "heatflux") {
      heat_settings.form = form() ? Conduction::CONSERVATIVE : Conduction::SHEPARD;
      iarg += 2;
    } else if (key == "momentum") {
      momentum_form = form() ? CONSERVATIVE : SHEPARD;
      iarg += 2;
    } else if (key == "eta") {
      heat_settings.eta = value(1);
      if (!(heat_settings.eta >= 0.0))
        error->all(FLERR, "Pair style axisph: eta must be >= 0, got {}", heat_settings.eta);
      iarg += 2;
    } else if (key == "etacorr") {
      heat_settings.moment_correction = utils::logical(FLERR, word(1), false, lmp) != 0;
      iarg += 2;
    } else if (key == "viscosity") {
      iarg = parse_viscosity(narg, arg, iarg);
    } else if (key == "artstress") {
      art_eps = value(1);
      art_n = value(2);
      if (!(art_eps >= 0.0) || !(art_n > 0.0))
        error->all(FLERR, "Pair style axisph: artstress needs eps >= 0 and n > 0, got {} {}",
                   art_eps, art_n);
      iarg += 3;
    } else if (key == "artcond") {
      alpha_u = value(1);
      if (!(alpha_u >= 0.0 && alpha_u <= 1.0))
        error->all(FLERR, "Pair style axisph: artcond needs 0 <= alpha_u <= 1, got {}", word(1));
      iarg += 2;
    } else if (key == "erode") {
      erode = value(1);
      if (!(erode >= 0.0 && erode < 1.0))
        error->all(FLERR, "Pair style axisph: erode needs 0 <= W < 1 (0: none), got {}", erode);
      iarg += 2;
    } else if (key == "correction") {
      corr_qmin = value(1);
      if (!(corr_qmin > 0.0 && corr_qmin <= 1.0))
        error->all(FLERR, "Pair style axisph: correction needs 0 < qmin <= 1, got {}",
                   corr_qmin);
      iarg += 2;
    } else if (key == "interface") {
      default_rule = word(1);
      if (!create_sub_model(Slot::CONTACT_HEAT, default_rule))
        error->all(FLERR, "{}: unknown interface conductivity rule {} (use {})", COEFF,
                   default_rule, sub_model_keywords(Slot::CONTACT_HEAT));
      iarg += 2;
    } else if (key == "ringarea") {
      ring_area = value(1);
      if (!(ring_area == 0.0 || ring_area >= 1.0))
        error->all(FLERR, "Pair style axisph: ringarea needs c >= 1 (0: off), got {}", word(1));
      iarg += 2;
    } else if (key == "loop") {
      const std::string name = word(1);
      if (name != "vector" && name != "scalar")
        error->all(FLERR, "Pair style axisph: loop must be vector or scalar, got {}", name);
      vector_loops = (name == "vector") ? 1 : 0;
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown pair_style axisph keyword: {}", key);
    }
  }
}

/* ----------------------------------------------------------------------
   viscosity [model] alpha beta eps [fmin value] [decay value], from
   arg[iarg]; returns the index after it
------------------------------------------------------------------------- */

int PairAxisph::parse_viscosity(int narg, char **arg, int iarg)
{
  auto value = [&](int k) {
    if (iarg + k >= narg) utils::missing_cmd_args(FLERR, "pair_style axisph viscosity", error);
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  };
  std::string model = (iarg + 1 < narg) ? arg[iarg + 1] : "";
  int first = 2;
  if (utils::is_double(model)) {
    model = DEFAULT_VISCOSITY;
    first = 1;
  }
  auto visc = create<Viscosity>(Slot::VISCOSITY, model);
  if (!visc)
    error->all(FLERR, "Pair style axisph: unknown viscosity {} (use {})", model,
               sub_model_keywords(Slot::VISCOSITY));
  const double a = value(first), b = value(first + 1), e = value(first + 2);
  iarg += first + 3;
  try {
    visc->set_coeffs({a, b, e});
  } catch (CoeffError &err) {
    error->all(FLERR, "Pair style axisph: viscosity needs alpha, beta >= 0 and eps > 0, "
               "got {} {} {} ({})", a, b, e, err.what());
  }
  while (iarg < narg && (strcmp(arg[iarg], "fmin") == 0 || strcmp(arg[iarg], "decay") == 0)) {
    const double option = value(1);
    try {
      if (!visc->set_option(arg[iarg], option))
        error->all(FLERR, "Pair style axisph: viscosity {} has no option {}", model, arg[iarg]);
    } catch (CoeffError &err) {
      error->all(FLERR, "Pair style axisph: viscosity {} {}: {}", arg[iarg], arg[iarg + 1],
                 err.what());
    }
    iarg += 2;
  }
  viscosity = std::move(visc);
  return iarg;
}

/* ----------------------------------------------------------------------
   pair_coeff I I material keywords
   pair_coeff I J contact [conductivity harmonic|linear]   (I != J, two bodies)
   pair_coeff I J same                                     (I != J, one body)
------------------------------------------------------------------------- */

void PairAxisph::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, COEFF, error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::string first = arg[2];
  int count = 0;

  if (first == "contact" || first == "same") {
    parse_contact(narg, arg, ilo, ihi, jlo, jhi, first == "contact");
    return;
  } else {
    Material m;
    parse_material(narg - 2, &arg[2], m);
    for (int i = ilo; i <= ihi; i++)
      if (i >= jlo && i <= jhi) {
        mat[i] = m;
        setflag[i][i] = 1;
        count++;
      }
  }

  if (count == 0)
    error->all(FLERR, "{}: no type pair {} {} to set (a material needs I = J)", COEFF, arg[0],
               arg[1]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J contact [penalty|stress] [stiffness s] [friction mu]
                          [damping zeta] [conductivity harmonic|linear]
   pair_coeff I J same
------------------------------------------------------------------------- */

void PairAxisph::parse_contact(int narg, char **arg, int ilo, int ihi, int jlo, int jhi,
                               bool is_contact)
{
  const std::string first = arg[2];
  std::string rule = default_rule, force_model = default_force;
  double stiffness = 1.0, friction = 0.0, damping = 0.0;
  bool penalty_options = false;
  int iarg = 3;
  auto value = [&](const char *what) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} {}", COEFF, what), error);
    return utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (is_contact && create_sub_model(Slot::CONTACT_FORCE, key)) {
      force_model = key;
      iarg += 1;
    } else if (is_contact && key == "conductivity") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_coeff axisph conductivity", error);
      rule = arg[iarg + 1];
      if (!create_sub_model(Slot::CONTACT_HEAT, rule))
        error->all(FLERR, "{}: unknown interface conductivity rule {} (use {})", COEFF, rule,
                   sub_model_keywords(Slot::CONTACT_HEAT));
      iarg += 2;
    } else if (is_contact && key == "stiffness") {
      stiffness = value("stiffness");
      penalty_options = true;
      iarg += 2;
    } else if (is_contact && key == "friction") {
      friction = value("friction");
      penalty_options = true;
      iarg += 2;
    } else if (is_contact && key == "damping") {
      damping = value("damping");
      penalty_options = true;
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown {} {} keyword: {}", COEFF, first, key);
    }
  }
  std::shared_ptr<ContactForce> force = create<ContactForce>(Slot::CONTACT_FORCE, force_model);
  if (auto *penalty = dynamic_cast<ContactPenalty *>(force.get())) {
    try {
      penalty->set_coeffs({stiffness, friction, damping});
    } catch (CoeffError &e) {
      error->all(FLERR, "{}: {}", COEFF, e.what());
    }
  } else if (penalty_options) {
    error->all(FLERR, "{}: stiffness, friction and damping need the penalty contact, got {}",
               COEFF, force_model);
  }
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      if (i == j)
        error->all(FLERR, "{} {}: needs two different types, got {} {}", COEFF, first, i, j);
      contact[i][j] = is_contact;
      contact_heat[i][j] = is_contact ? create<ContactHeat>(Slot::CONTACT_HEAT, rule) : nullptr;
      contact_force[i][j] = is_contact ? force : nullptr;
      setflag[i][j] = 1;
    }
}

/* ----------------------------------------------------------------------
   the sub-model of a slot named after keyword arg[iarg], with its
   coefficients; iarg moves past them
------------------------------------------------------------------------- */

std::unique_ptr<SubModel> PairAxisph::parse_sub_model(Slot slot, const char *what, int narg,
                                                      char **arg, int &iarg)
{
  const std::string key = arg[iarg];
  if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} {}", COEFF, key), error);
  std::unique_ptr<SubModel> model = create_sub_model(slot, arg[iarg + 1]);
  if (!model)
    error->all(FLERR, "{}: unknown {} {} (use {})", COEFF, what, arg[iarg + 1],
               sub_model_keywords(slot));
  const std::vector<const char *> names = model->coeff_names();
  std::vector<double> values;
  for (int k = 0; k < model->num_input_coeffs(); k++) {
    if (iarg + 2 + k >= narg)
      utils::missing_cmd_args(
          FLERR, fmt::format("{} {} ({} {})", COEFF, key, model->keyword(), names[k]), error);
    values.push_back(utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp));
  }
  try {
    model->set_coeffs(values);
  } catch (CoeffError &e) {
    error->all(FLERR, "{}: {}", COEFF, e.what());
  }
  iarg += 2 + model->num_input_coeffs();
  return model;
}

/* ----------------------------------------------------------------------
   the keywords of one material: rho0, cv, tref, conduction, shear, eos
   <model> <coeffs>, strength <model> <coeffs>, pmin P voids (the tensile
   cutoff of the equation of state)
------------------------------------------------------------------------- */

void PairAxisph::parse_material(int narg, char **arg, Material &m)
{
  bool have_rho0 = false, have_cv = false, have_pmin = false;
  double pmin = 0.0, voids = 0.0;

  int iarg = 0;
  auto number = [&](int k, const char *what) {
    if (iarg + k >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("{} {} ({})", COEFF, arg[iarg], what), error);
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "rho0") {
      m.rho0 = number(1, "density");
      have_rho0 = true;
      iarg += 2;
    } else if (key == "cv") {
      m.cv = number(1, "specific heat");
      have_cv = true;
      iarg += 2;
    } else if (key == "tref") {
      m.tref = number(1, "temperature");
      iarg += 2;
    } else if (key == "conduction") {
      m.conductivity = number(1, "conductivity");
      iarg += 2;
    } else if (key == "shear") {
      m.shear = number(1, "shear modulus");
      iarg += 2;
    } else if (key == "plasticheat") {
      m.plastic_heat = number(1, "share of the plastic work that heats");
      iarg += 2;
    } else if (key == "pmin") {
      pmin = number(1, "tensile cutoff");
      voids = number(2, "void volume of separation");
      have_pmin = true;
      iarg += 3;
    } else if (key == "eos") {
      auto model = parse_sub_model(Slot::EOS, "eos", narg, arg, iarg);
      m.eos.reset(dynamic_cast<EOS *>(model.release()));
    } else if (key == "strength") {
      auto model = parse_sub_model(Slot::STRENGTH, "strength model", narg, arg, iarg);
      m.strength.reset(dynamic_cast<Strength *>(model.release()));
    } else {
      error->all(FLERR, "Unknown {} keyword: {}", COEFF, key);
    }
  }

  if (!have_rho0) error->all(FLERR, "{}: material needs keyword rho0", COEFF);
  if (!have_cv) error->all(FLERR, "{}: material needs keyword cv", COEFF);
  try {
    if (have_pmin) {
      auto *mie = dynamic_cast<EOSMie *>(m.eos.get());
      if (!mie) throw CoeffError("pmin needs an equation of state (keyword eos)");
      mie->set_cutoff(pmin, voids);
    }
    m.finish();
  } catch (CoeffError &e) {
    error->all(FLERR, "{}: {}", COEFF, e.what());
  }
}

/* ---------------------------------------------------------------------- */

void PairAxisph::init_style()
{
  auto fixes = modify->get_fix_by_style("^axisph$");
  if (fixes.empty()) error->all(FLERR, "Pair style axisph requires fix axisph");
  fix = dynamic_cast<FixAxisph *>(fixes.front());
  if (!atom->rmass_flag) error->all(FLERR, "Pair style axisph requires per-atom masses");

  axisym = fix->axisymmetric() ? 1 : 0;
  kernel.set(hfac * fix->spacing());
  art_wref = kernel.value(fix->spacing());

  heat_flag = 0;
  int neos = 0;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (mat[i].conducts()) heat_flag = 1;
    if (mat[i].mechanical()) neos++;
  }
  if (neos > 0 && neos < atom->ntypes)
    error->all(FLERR, "Pair style axisph: {} of {} materials have an equation of state; "
               "give every material one (keyword eos) or none (heat only)", neos, atom->ntypes);
  mech_flag = (neos > 0) ? 1 : 0;

  // kernel sums can be kept between steps only if no fix moves atoms
  static_positions = mech_flag ? 0 : 1;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->time_integrate && ifix != fix) static_positions = 0;
  weights_step = -1;

  spacing = fix->spacing();
  setup_pairs_of_types();
  fix->attach(&mat, conduction.get(), kernel.h, any_damping != 0);
  nmax = 0;
  destroy_work_arrays();

  if (neighbor->skin > kernel.cut)
    error->warning(FLERR,
                   "Pair style axisph: neighbor skin {:.4g} exceeds the kernel support 2h = {:.4g}; "
                   "neighbour lists will be much larger than needed (set e.g. neighbor {:.3g} bin)",
                   neighbor->skin, kernel.cut, 0.1 * kernel.cut);

  neighbor->add_request(this);
}

/* ----------------------------------------------------------------------
   pairs of types without pair_coeff are two bodies in contact with the
   default models; the conduction operator
------------------------------------------------------------------------- */

void PairAxisph::setup_pairs_of_types()
{
  const int n = atom->ntypes;
  any_contact = kernel_contact = 0;
  std::vector<std::vector<const ContactHeat *>> rules(n + 1,
                                                      std::vector<const ContactHeat *>(n + 1));
  std::vector<std::vector<int>> gated_pairs(n + 1, std::vector<int>(n + 1, 0));
  penalty.assign(n + 1, std::vector<const ContactPenalty *>(n + 1, nullptr));
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++) {
      if (!setflag[i][j]) {
        contact[i][j] = 1;
        contact_heat[i][j] = create<ContactHeat>(Slot::CONTACT_HEAT, default_rule);
        contact_force[i][j] = create<ContactForce>(Slot::CONTACT_FORCE, default_force);
      }
      contact[j][i] = contact[i][j];
      contact_heat[j][i] = contact_heat[i][j];
      contact_force[j][i] = contact_force[i][j];
      if (!contact[i][j]) continue;
      any_contact = 1;
      if (contact_force[i][j]->kernel_stress()) kernel_contact = 1;
      rules[i][j] = rules[j][i] = contact_heat[i][j].get();
      auto *pen = dynamic_cast<ContactPenalty *>(contact_force[i][j].get());
      if (pen) pen->calibrate(kernel, spacing);
      penalty[i][j] = penalty[j][i] = pen;
      gated_pairs[i][j] = gated_pairs[j][i] = contact_force[i][j]->gated() ? 1 : 0;
    }
  gated = 0;
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++) gated |= gated_pairs[i][j];
  // the artificial conductivity of two types: the harmonic mean of their specific heats (of
  // one material its c_v, so that the flow is that of u = c_v T)
  flow_coeff.assign(n + 1, std::vector<double>(n + 1, 0.0));
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++)
      flow_coeff[i][j] = alpha_u * 2.0 * mat[i].cv * mat[j].cv / (mat[i].cv + mat[j].cv);
  // the stiffness kappa of each type in penalty contact, and the overlap threshold
  kappa.assign(n + 1, 0.0);
  damping.assign(n + 1, -1.0);
  any_damping = 0;
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++) {
      if (!penalty[i][j]) continue;
      const double k = penalty[i][j]->kappa(mat[i].modulus());
      if (kappa[i] > 0.0 && kappa[i] != k)
        error->all(FLERR, "Pair style axisph: the penalty contacts of type {} have different "
                   "stiffness factors; give them one", i);
      kappa[i] = k;
      const double c = penalty[i][j]->damping_coeff(k, mat[i].rho0);
      if (damping[i] >= 0.0 && damping[i] != c)
        error->all(FLERR, "Pair style axisph: the penalty contacts of type {} have different "
                   "damping; give them one", i);
      damping[i] = c;
      if (c > 0.0) any_damping = 1;
      touch_threshold = penalty[i][j]->threshold();
    }
  for (double &c : damping) c = std::max(c, 0.0);
  conduction.reset();
  if (!heat_flag) return;
  conduction = std::make_unique<Conduction>(lmp);
  conduction->init(heat_settings, mat, rules, gated_pairs, kernel, axisym);
}

/* ---------------------------------------------------------------------- */

double PairAxisph::init_one(int, int)
{
  return kernel.cut;
}

namespace {

// f^n of the artificial stress for an integer exponent 1 <= n <= MAX_ART_POWER, without
// branches
constexpr int MAX_ART_POWER = 8;
inline double art_power(double f, int n)
{
  double p = 1.0;
  for (int k = 0; k < MAX_ART_POWER; k++) p *= (k < n) ? f : 1.0;
  return p;
}

}    // namespace

/* ----------------------------------------------------------------------
   restart files: the settings, then each material and each pair of types
------------------------------------------------------------------------- */

namespace {

void write_string(FILE *fp, const std::string &s)
{
  const int n = static_cast<int>(s.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(s.data(), sizeof(char), n, fp);
}

void write_model(FILE *fp, const SubModel *model)
{
  write_string(fp, model ? model->keyword() : "");
  if (!model) return;
  const std::vector<double> &c = model->get_coeffs();
  const int n = static_cast<int>(c.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(c.data(), sizeof(double), n, fp);
}

// reads on rank 0 and broadcasts
class RestartReader {
 public:
  RestartReader(LAMMPS *lmp, FILE *fp) : lmp(lmp), fp(fp), me(lmp->comm->me) {}

  template <class T> T value()
  {
    T v{};
    if (me == 0) utils::sfread(FLERR, &v, sizeof(T), 1, fp, nullptr, lmp->error);
    MPI_Bcast(&v, sizeof(T), MPI_BYTE, 0, lmp->world);
    return v;
  }
  std::string string()
  {
    const int n = value<int>();
    std::string s(n, ' ');
    if (me == 0 && n > 0) utils::sfread(FLERR, &s[0], sizeof(char), n, fp, nullptr, lmp->error);
    MPI_Bcast(&s[0], n, MPI_CHAR, 0, lmp->world);
    return s;
  }
  // true if the next int is tag (and consumed), else the file is left where it was
  bool tagged(int tag)
  {
    int found = 0;
    if (me == 0) {
      int v = 0;
      const long at = ftell(fp);
      found = (fread(&v, sizeof(int), 1, fp) == 1 && v == tag) ? 1 : 0;
      if (!found) fseek(fp, at, SEEK_SET);
    }
    MPI_Bcast(&found, 1, MPI_INT, 0, lmp->world);
    return found != 0;
  }
  template <class T> std::shared_ptr<T> model(Slot slot)
  {
    const std::string keyword = string();
    if (keyword.empty()) return nullptr;
    std::shared_ptr<T> m = create<T>(slot, keyword);
    if (!m) lmp->error->all(FLERR, "Pair style axisph: restart file has unknown model {}", keyword);
    const int n = value<int>();
    std::vector<double> c(n);
    if (me == 0 && n > 0) utils::sfread(FLERR, c.data(), sizeof(double), n, fp, nullptr, lmp->error);
    MPI_Bcast(c.data(), n, MPI_DOUBLE, 0, lmp->world);
    try {
      m->set_coeffs(c);
    } catch (CoeffError &e) {
      lmp->error->all(FLERR, "Pair style axisph: restart file: {}", e.what());
    }
    return m;
  }

 private:
  LAMMPS *lmp;
  FILE *fp;
  int me;
};

}    // namespace

void PairAxisph::write_restart_settings(FILE *fp)
{
  const double reals[] = {hfac, heat_settings.eta, art_eps, art_n, corr_qmin, erode};
  const int ints[] = {momentum_form, heat_settings.form, heat_settings.moment_correction ? 1 : 0,
                      vector_loops};
  fwrite(reals, sizeof(double), 6, fp);
  fwrite(ints, sizeof(int), 4, fp);
  write_model(fp, viscosity.get());
  write_string(fp, default_force);
  write_string(fp, default_rule);
  // settings added later, each after its tag (files without it: what their runs had)
  fwrite(&RESTART_FLOW_TAG, sizeof(int), 1, fp);
  fwrite(&alpha_u, sizeof(double), 1, fp);
  fwrite(&RESTART_RING_TAG, sizeof(int), 1, fp);
  fwrite(&ring_area, sizeof(double), 1, fp);
}

void PairAxisph::read_restart_settings(FILE *fp)
{
  RestartReader read(lmp, fp);
  hfac = read.value<double>();
  heat_settings.eta = read.value<double>();
  art_eps = read.value<double>();
  art_n = read.value<double>();
  corr_qmin = read.value<double>();
  erode = read.value<double>();
  momentum_form = read.value<int>();
  heat_settings.form = static_cast<Conduction::Form>(read.value<int>());
  heat_settings.moment_correction = read.value<int>() != 0;
  vector_loops = read.value<int>();
  viscosity = read.model<Viscosity>(Slot::VISCOSITY);
  default_force = read.string();
  default_rule = read.string();
  alpha_u = read.tagged(RESTART_FLOW_TAG) ? read.value<double>() : 0.0;
  ring_area = read.tagged(RESTART_RING_TAG) ? read.value<double>() : 0.0;
}

void PairAxisph::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (!setflag[i][i]) continue;
    const Material &m = mat[i];
    const double base[] = {m.rho0, m.cv, m.tref, m.shear, m.conductivity};
    fwrite(base, sizeof(double), 5, fp);
    write_model(fp, m.eos.get());
    write_model(fp, m.strength.get());
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i + 1; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      fwrite(&contact[i][j], sizeof(int), 1, fp);
      write_model(fp, contact_heat[i][j].get());
      write_model(fp, contact_force[i][j].get());
    }
}

void PairAxisph::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  RestartReader read(lmp, fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    setflag[i][i] = read.value<int>();
    if (!setflag[i][i]) continue;
    Material &m = mat[i];
    m.rho0 = read.value<double>();
    m.cv = read.value<double>();
    m.tref = read.value<double>();
    m.shear = read.value<double>();
    m.conductivity = read.value<double>();
    m.eos = read.model<EOS>(Slot::EOS);
    m.strength = read.model<Strength>(Slot::STRENGTH);
    try {
      m.finish();
    } catch (CoeffError &e) {
      error->all(FLERR, "Pair style axisph: restart file: {}", e.what());
    }
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i + 1; j <= atom->ntypes; j++) {
      setflag[i][j] = read.value<int>();
      if (!setflag[i][j]) continue;
      contact[i][j] = read.value<int>();
      contact_heat[i][j] = read.model<ContactHeat>(Slot::CONTACT_HEAT);
      contact_force[i][j] = read.model<ContactForce>(Slot::CONTACT_FORCE);
    }
}

/* ---------------------------------------------------------------------- */

int PairAxisph::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  return halo.pack_forward(n, list, buf);
}

void PairAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  halo.unpack_forward(n, first, buf);
}

int PairAxisph::pack_reverse_comm(int n, int first, double *buf)
{
  return halo.pack_reverse(n, first, buf);
}

void PairAxisph::unpack_reverse_comm(int n, int *list, double *buf)
{
  halo.unpack_reverse(n, list, buf);
}

/* ---------------------------------------------------------------------- */

void PairAxisph::grow_work_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  destroy_work_arrays();
  memory->create(vol, nmax, "pair:vol");
  memory->create(spread, nmax, "pair:spread");
  memory->create(overlap, nmax, "pair:overlap");
  memory->create(wacc, nmax, NWORK, "pair:wacc");
  msum = wacc;
  memory->create(shep, nmax, NSHEP, "pair:shep");
  if (mech_flag) {
    memory->create(press, nmax, "pair:press");
    memory->create(rart, nmax, 3, "pair:rart");
    memory->create(pairdata, nmax, NPD, "pair:pairdata");
  }
  if (conduction) conduction->grow(nmax);
  weights_step = -1;
}

/* ----------------------------------------------------------------------
   one time step: the rates of the state of step n at the positions of step
   n+1 (the drift of fix axisph has moved the atoms), the new state, then
   the forces of that state; in the setup of a run only the rates and forces
------------------------------------------------------------------------- */

void PairAxisph::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_work_arrays();
  if (update->setupflag && atom->natoms > natoms_checked) check_coincident();
  if (!weights_current()) {
    // the kernel sums find the particles that touch another body and weigh those of the
    // last evaluation; at the start of a run they are found first
    if (gated && update->setupflag) {
      kernel_sums();
      halo.forward(fix->contact_state());
    }
    kernel_sums();
  }
  if (mech_flag) strain_rates();
  if (heat_flag) conduction_rates();
  if (!update->setupflag) fix->advance_state();
  if (mech_flag) momentum();
}

/* ----------------------------------------------------------------------
   at the start of the first run with new atoms: no two atoms at the same
   place (an atom created twice), which the sums would take as one particle of
   twice the mass.  Atoms read from a restart file are those the run wrote
   (fix axisph checks their checksum): fragments flying through each other
   may be at one place there, as they were in the run, which went on.
------------------------------------------------------------------------- */

void PairAxisph::check_coincident()
{
  natoms_checked = atom->natoms;
  if (fix->resumed_run()) return;
  double **x = atom->x;
  const double tiny = COINCIDENT * spacing;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dr = x[i][0] - x[j][0], dz = x[i][1] - x[j][1];
      if (dr * dr + dz * dz < tiny * tiny)
        error->one(FLERR, "Pair style axisph: atoms {} and {} are {:.3g} apart at ({}, {}), less "
                   "than {} spacings: an atom created twice?", atom->tag[i], atom->tag[j],
                   sqrt(dr * dr + dz * dz), x[i][0], x[i][1], COINCIDENT);
    }
  }
}

/* ----------------------------------------------------------------------
   the kernel sums depend on positions only: with nothing moving they stay
   valid until the neighbour lists (and so the ghost atoms) are rebuilt
------------------------------------------------------------------------- */

bool PairAxisph::weights_current() const
{
  return static_positions && weights_step >= 0 && neighbor->lastcall <= weights_step;
}

/* ----------------------------------------------------------------------
   the pair factor f^n of the artificial stress: by products for an integer
   exponent up to MAX_ART_POWER; the kernel sums store it for the branch-free
   momentum loop
------------------------------------------------------------------------- */

bool PairAxisph::art_integer_power() const
{
  return art_n == std::floor(art_n) && art_n <= MAX_ART_POWER;
}

bool PairAxisph::art_factor_cached() const
{
  return vector_loops && mech_flag && art_eps > 0.0 && art_integer_power();
}

/* ----------------------------------------------------------------------
   particle areas S_i, Shepard sums W~_i = sum_j w_ij S_j over all bodies
   and W_i over the own body, self term and mirror images included (eqs. 8,
   16); the moment matrix M_i = -sum_j S_j r_ij grad w_ij of the own body,
   inverted into the gradient correction L_i, and the raw velocity gradients
------------------------------------------------------------------------- */

void PairAxisph::kernel_sums()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double cut = kernel.cut;

  for (int i = 0; i < nall; i++) {
    vol[i] = rmass[i] / (rho[i] * (axisym ? x[i][0] : 1.0));
    for (int k = 0; k < NACC; k++) wacc[i][k] = 0.0;
  }
  contact_pairs.clear();
  // ringarea c: the weight A of a particle in the other bodies' overlap phi is D^2, or
  // m / (c rho0 r) (its area in the (r, z) plane at rho0, over c) where that exceeds D^2 (a
  // ring converged on the axis to less than 1/c of its start radius): A depends on the
  // positions only and is continuous
  if (gated && ring_area > 0.0) {
    const double d2 = spacing * spacing;
    ref_area.resize(nall);
    for (int i = 0; i < nall; i++) {
      const double own = rmass[i] / (mat[type[i]].rho0 * (axisym ? x[i][0] : 1.0));
      ref_area[i] = (own > ring_area * d2) ? own / ring_area : d2;
    }
  }

  // the pairs within the support, which all passes of the step use; a torn particle (its
  // matrix stretched below tear rho0, fix axisph torn erode; tear = 0: never) flies apart
  // from its body and from every other
  const double tear = fix->tear_ratio();
  if (tear > 0.0) {
    const double *temp = fix->temperature();
    apart.resize(nall);
    for (int i = 0; i < nall; i++) apart[i] = mat[type[i]].stretched_below(rho[i], temp[i], tear);
  }
  packed.build(list, x[0], kernel.cutsq, nlocal, tear > 0.0 ? apart.data() : nullptr);
  const Axisph::PairList &pairs = packed.pairs();
  const int inum = pairs.inum;
  const int *ilist = pairs.ilist;
  const int *numneigh = pairs.numneigh;
  int **firstneigh = pairs.firstneigh;
  const double w0 = kernel.value(0.0);

  bigint npairs = 0;
  for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
  geometry.resize(npairs);
  const bool art = art_factor_cached();
  art_factor.resize(art ? npairs : 0);
  bigint first_pair = 0;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double *geom = geometry.data() + first_pair;
    double *fn_of = art ? art_factor.data() + first_pair : nullptr;

    double sums[NACC];
    int ncontact;
    dispatch(
        [&](auto general, auto mech, auto gate, auto with_art) {
          weight_pairs<decltype(general)::value, decltype(mech)::value, decltype(gate)::value,
                       decltype(with_art)::value>(i, jnum, jlist, geom, fn_of, sums, ncontact);
        },
        axisym && xi < cut, mech_flag != 0, gated != 0, art);

    // the self term and the particle's own mirror image
    double wself = w0 * vol[i];
    if (axisym && 2.0 * xi < cut) {
      const auto [ws, fdrs] = kernel.eval(2.0 * xi);
      const double image_mrr = -vol[i] * fdrs * 4.0 * xi * xi;
      wself += ws * vol[i];
      sums[ACC_MRR] += image_mrr;
      sums[ACC_IMRR] += image_mrr;
      sums[ACC_DVDR] -= vol[i] * fdrs * 4.0 * xi * v[i][0];
    }
    sums[ACC_WALL] += wself;
    sums[ACC_WBODY] += wself;
    if (gated) sums[ACC_SPREAD] += wself * fix->contact_state()[i];
    for (int k = 0; k < NACC; k++) wacc[i][k] += sums[k];

    // the pairs of i with other bodies, for the contact passes
    if (ncontact && mech_flag) {
      const int *contact_i = contact[type[i]];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (geom[jj] != 0.0 && contact_i[type[j]]) contact_pairs.push_back({i, j, first_pair + jj});
      }
    }
    first_pair += jnum;
  }

  finish_kernel_sums();
  weights_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   the sums of owned atoms complete (ghost rows added): W~ and W for fix
   axisph, the gradient correction, the raw velocity gradients; what the
   pair loops need of the ghosts (L, W~) sent to them
------------------------------------------------------------------------- */

void PairAxisph::finish_kernel_sums()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const bool moments = mech_flag && momentum_form == CONSERVATIVE;
  if (force->newton_pair) halo.reverse(wacc[0], NACC);
  double *wtilde = fix->shepard_sum(), *wbody = fix->body_shepard_sum();
  double *touched = fix->contact_state();
  for (int i = 0; i < nlocal; i++) {
    const double *acc = wacc[i];
    double *sh = shep[i];
    wtilde[i] = sh[SH_WTILDE] = acc[ACC_WALL];
    wbody[i] = sh[SH_WBODY] = acc[ACC_WBODY];
    if (moments) {
      // L of the radial velocity (mirror images included), U of the axial one (without)
      sh[SH_LRR] = acc[ACC_MRR];
      sh[SH_LZZ] = acc[ACC_MZZ];
      sh[SH_LRZ] = acc[ACC_MRZ];
      invert_moments(sh + SH_LRR);
      sh[SH_URR] = acc[ACC_MRR] - acc[ACC_IMRR];
      sh[SH_UZZ] = acc[ACC_MZZ] - acc[ACC_IMZZ];
      sh[SH_URZ] = acc[ACC_MRZ] - acc[ACC_IMRZ];
      invert_moments(sh + SH_URR);
    }
    if (mech_flag) {
      // into the same row (msum is wacc): all of wacc's values are read first
      const double dudz = acc[ACC_DUDZ] - acc[ACC_IDUDZ], dvdr = acc[ACC_DVDR];
      const double dudr = acc[ACC_DUDR] - acc[ACC_IDUDR], dvdz = acc[ACC_DVDZ];
      msum[i][SUM_DUDZ] = dudz;
      msum[i][SUM_DVDR] = dvdr;
      msum[i][SUM_DUDR] = dudr;
      msum[i][SUM_DVDZ] = dvdz;
    }
    if (gated) {
      touched[i] = (acc[ACC_PHI] > (1.0 - TOUCH_SLACK) * touch_threshold) ? 1.0 : 0.0;
      sh[SH_SPREAD] = acc[ACC_SPREAD];
      sh[SH_PHI] = acc[ACC_PHI];
    }
  }
  if (moments)
    halo.forward(shep[0], NSHEP);
  else
    halo.forward(shep[0], NSHEP, SH_WTILDE, 4);
  for (int i = nlocal; i < nall; i++) wtilde[i] = shep[i][SH_WTILDE];
  if (gated)
    for (int i = 0; i < nall; i++) spread[i] = shep[i][SH_SPREAD];
}

namespace {

// the moment and velocity-gradient terms of atom i with a partner j, per unit area of j
// and kernel derivative c = (dw/dr)/r: m = -c r_ij r_ij, g = c (v_j - v_i) r_ij; j has the
// same terms but for the signs of the rz components of the mirror images (m2j, g2j, g3j);
// the parts of the mirror images in M and in the axial velocity gradients (im, ig) apart
struct MomentTerms {
  double m0, m1, m2, g0, g1, g2, g3;    // rr, zz, rz; du/dz, dv/dr, du/dr, dv/dz
  double m2j, g2j, g3j;
  double im0, im1, im2, im2j, ig0, ig2, ig2j;

  static MomentTerms direct(double c, double dr, double dz, double dvr, double dvz)
  {
    MomentTerms t{};
    t.m0 = -c * dr * dr;
    t.m1 = -c * dz * dz;
    t.m2 = t.m2j = -c * dr * dz;
    t.g0 = c * dvz * dz;
    t.g1 = c * dvr * dr;
    t.g2 = t.g2j = c * dvz * dr;
    t.g3 = t.g3j = c * dvr * dz;
    return t;
  }
  // the image of j at separation (sx, dz) with velocity difference (mvr, dvz); seen from
  // j the image of i lies at (sx, -dz) and moves with (mvr, -dvz)
  void add_image(double c, double sx, double dz, double mvr, double dvz)
  {
    im0 = -c * sx * sx;
    im1 = -c * dz * dz;
    im2 = -c * sx * dz;
    im2j = c * sx * dz;
    ig0 = c * dvz * dz;
    ig2 = c * dvz * sx;
    ig2j = -c * dvz * sx;
    m0 += im0;
    m1 += im1;
    m2 += im2;
    m2j += im2j;
    g0 += ig0;
    g1 += c * mvr * sx;
    g2 += ig2;
    g2j += ig2j;
    g3 += c * mvr * dz;
    g3j -= c * mvr * dz;
  }
  // the partner's share s of the direct terms into its row of the accumulators
  void scatter(double *row, double s) const
  {
    row[ACC_MRR] += s * m0;
    row[ACC_MZZ] += s * m1;
    row[ACC_MRZ] += s * m2j;
    row[ACC_DUDZ] += s * g0;
    row[ACC_DVDR] += s * g1;
    row[ACC_DUDR] += s * g2j;
    row[ACC_DVDZ] += s * g3j;
  }
  // and of the mirror-image terms
  void scatter_images(double *row, double s) const
  {
    row[ACC_IMRR] += s * im0;
    row[ACC_IMZZ] += s * im1;
    row[ACC_IMRZ] += s * im2j;
    row[ACC_IDUDZ] += s * ig0;
    row[ACC_IDUDR] += s * ig2j;
  }
};

}    // namespace

/* ----------------------------------------------------------------------
   the pairs of atom i for kernel_sums, each added to both atoms: into sums
   the terms of i (columns ACC_*), into wacc of the partners theirs, into
   fdr_of (dw/dr)/r of each listed pair (ART: into fn_of the pair factor
   f^n of the artificial stress, without the mirror image); ncontact
   counts the pairs with other bodies within the support
   GENERAL: with mirror images (i within the support of the axis)
   else without branches (vectorisable where the target scatters): a
     listed pair beyond the support has w = dw/dr = 0 and adds zeros
   GATE: the touching partners of other bodies and the kernel sum of the own
     body's particles that touched another body at the last evaluation
------------------------------------------------------------------------- */

template <bool GENERAL, bool MECH, bool GATE, bool ART>
void PairAxisph::weight_pairs(int i, int jnum, const int *jlist, double *fdr_of, double *fn_of,
                              double *sums, int &ncontact)
{
  const double *x = atom->x[0];
  const double *v = atom->v[0];
  const int *type = atom->type;
  const int *contact_i = contact[type[i]];
  const double *area = vol;
  const double *touched = GATE ? fix->contact_state() : nullptr;
  const double *patch = (GATE && ring_area > 0.0) ? ref_area.data() : nullptr;
  const double d2 = spacing * spacing;
  double *acc = wacc[0];
  const int nown = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const double cutsq = kernel.cutsq;
  const CubicSpline2D kern = kernel;
  const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
  const double si = area[i];
  const double ti = GATE ? touched[i] : 0.0;
  const double winv = 1.0 / art_wref;
  const int npow = static_cast<int>(art_n);

  double w_all = 0.0, w_own = 0.0, mrr = 0.0, mzz = 0.0, mrz = 0.0;
  double gzz = 0.0, grr = 0.0, gzr = 0.0, grz = 0.0;
  double imrr = 0.0, imzz = 0.0, imrz = 0.0, igzz = 0.0, igzr = 0.0;
  double spread = 0.0, phi = 0.0;
  int nother = 0;
#pragma omp simd reduction(+ : w_all, w_own, mrr, mzz, mrz, gzz, grr, gzr, grz, nother, spread, phi)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
    const double rsq = dr * dr + dz * dz;
    const double sj = area[j];
    const double own = (j < nown) ? 1.0 : 0.0;
    const int other = contact_i[type[j]];
    nother += (rsq < cutsq) ? other : 0;
    auto [w, fdr] = kern.eval(sqrt(rsq));
    fdr_of[jj] = fdr;
    if (ART) fn_of[jj] = art_power(w * winv, npow);
    const double same = other ? 0.0 : 1.0;

    MomentTerms t{};
    if (MECH) t = MomentTerms::direct(same * fdr, dr, dz, v[3 * j] - vri, v[3 * j + 1] - vzi);
    if (GENERAL) {
      // the mirror images of j seen by i and of i seen by j
      const MirrorImage image(xi, x[3 * j], dz);
      if (image.rsq < cutsq) {
        const auto [wm, fdrm] = kern.eval(sqrt(image.rsq));
        w += wm;
        if (MECH)
          t.add_image(same * fdrm, image.dr, dz, MirrorImage::dvr(vri, v[3 * j]),
                      v[3 * j + 1] - vzi);
      }
    }
    w_all += w * sj;
    w_own += same * w * sj;
    // the other bodies' share of the kernel sum, mirror images included (phi of the contact)
    const double wother = other ? w : 0.0;
    const int row = NACC * j;
    const double so = own * si;
    acc[row + ACC_WALL] += so * w;
    acc[row + ACC_WBODY] += so * same * w;
    if (GATE) {
      spread += same * w * sj * touched[j];
      phi += patch ? wother * patch[j] : wother;
      acc[row + ACC_SPREAD] += so * same * w * ti;
      acc[row + ACC_PHI] += own * wother * (patch ? patch[i] : d2);
    }
    if (MECH) {
      mrr += sj * t.m0;
      mzz += sj * t.m1;
      mrz += sj * t.m2;
      gzz += sj * t.g0;
      grr += sj * t.g1;
      gzr += sj * t.g2;
      grz += sj * t.g3;
      t.scatter(acc + row, so);
    }
    if (MECH && GENERAL) {
      imrr += sj * t.im0;
      imzz += sj * t.im1;
      imrz += sj * t.im2;
      igzz += sj * t.ig0;
      igzr += sj * t.ig2;
      t.scatter_images(acc + row, so);
    }
  }
  const double out[NACC] = {w_all, w_own, mrr,  mzz,  mrz,  gzz,    grr, gzr,
                            grz,   imrr,  imzz, imrz, igzz, igzr, spread, patch ? phi : phi * d2};
  for (int k = 0; k < NACC; k++) sums[k] = out[k];
  ncontact = nother;
}

/* ----------------------------------------------------------------------
   L = M^-1 in place, the kernel gradient correction from the moment matrix
   M = (rr, zz, rz); where its eigenvalues lam_min < qmin lam_max (a filament
   of one or two rows, an isolated particle) lam_min is raised to qmin lam_max,
   which bounds the correction without changing its principal directions
------------------------------------------------------------------------- */

void PairAxisph::invert_moments(double *l) const
{
  // l: (rr, zz, rz)
  enum { RR, ZZ, RZ };
  const double mean = 0.5 * (l[RR] + l[ZZ]), half = 0.5 * (l[RR] - l[ZZ]);
  const double rad = sqrt(half * half + l[RZ] * l[RZ]);
  const double big = mean + rad;
  if (!(big > 0.0)) {
    l[RR] = l[ZZ] = 1.0;
    l[RZ] = 0.0;
    return;
  }
  if (mean - rad >= corr_qmin * big) {
    const double det = l[RR] * l[ZZ] - l[RZ] * l[RZ];
    const double mrr = l[RR];
    l[RR] = l[ZZ] / det;
    l[ZZ] = mrr / det;
    l[RZ] = -l[RZ] / det;
    return;
  }
  // the inverse has eigenvalues 1 / big and 1 / (qmin big) along the same directions:
  // L = n1 n1 / big + n2 n2 / (qmin big) with n1 n1 = (I + R) / 2, n2 n2 = (I - R) / 2
  const double cos2 = (rad > 0.0) ? half / rad : 1.0;
  const double sin2 = (rad > 0.0) ? l[RZ] / rad : 0.0;
  const double inv1 = 1.0 / big, inv2 = 1.0 / (corr_qmin * big);
  l[RR] = 0.5 * ((1.0 + cos2) * inv1 + (1.0 - cos2) * inv2);
  l[ZZ] = 0.5 * ((1.0 - cos2) * inv1 + (1.0 + cos2) * inv2);
  l[RZ] = 0.5 * sin2 * (inv1 - inv2);
}

/* ----------------------------------------------------------------------
   areas, pressures and the per-atom data of the pair loops of owned and ghost
   atoms;
   with the artificial stress (Monaghan 2000, Gray, Monaghan and Swift 2001)
   R = -eps sig_k n_k n_k summed over the tensile principal stresses sig_k > 0
   of the (z, r) plane, stored as (zz, rr, zr)
------------------------------------------------------------------------- */

void PairAxisph::update_pairdata()
{
  double **x = atom->x;
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  const double *rho = fix->density();
  const double *temp = fix->temperature();
  const double *szz = fix->stress_zz();
  const double *srr = fix->stress_rr();
  const double *szr = fix->stress_zr();
  const double *switches = fix->viscosity_switch();
  const bool conserve = (momentum_form == CONSERVATIVE);
  const bool weighted = axisym;

  const double *rmass = atom->rmass;
  const double tear = fix->tear_ratio();
  for (int i = 0; i < nall; i++) {
    const Material &m = mat[type[i]];
    vol[i] = rmass[i] / (rho[i] * (axisym ? x[i][0] : 1.0));
    // an eroded or torn particle carries no stress (torn: only with torn erode, tear > 0)
    const bool torn = m.stretched_below(rho[i], temp[i], tear);
    const double keep = (shep[i][SH_WBODY] < erode || torn) ? 0.0 : 1.0;
    press[i] = keep * m.pressure(rho[i], temp[i]);
    double *row = pairdata[i];
    const double rw = keep * (weighted ? x[i][0] : 1.0);
    row[PD_SZZ] = rw * (szz[i] - press[i]);
    row[PD_SRR] = rw * (srr[i] - press[i]);
    row[PD_SZR] = rw * szr[i];
    row[PD_LRR] = conserve ? shep[i][SH_LRR] : 1.0;
    row[PD_LZZ] = conserve ? shep[i][SH_LZZ] : 1.0;
    row[PD_LRZ] = conserve ? shep[i][SH_LRZ] : 0.0;
    row[PD_URR] = conserve ? shep[i][SH_URR] : 1.0;
    row[PD_UZZ] = conserve ? shep[i][SH_UZZ] : 1.0;
    row[PD_URZ] = conserve ? shep[i][SH_URZ] : 0.0;
    row[PD_F] = switches[i];
    row[PD_W] = shep[i][SH_WBODY];
    row[PD_C] = m.sound_speed(rho[i], temp[i]);
    row[PD_RHO] = rho[i];
    row[PD_VOL] = vol[i];
    row[PD_R] = x[i][0];
    row[PD_P] = press[i];
    row[PD_T] = temp[i];
  }
  if (art_eps == 0.0) return;

  for (int i = 0; i < nall; i++) {
    const double a = szz[i] - press[i], b = srr[i] - press[i], c = szr[i];
    const double mean = 0.5 * (a + b), half = 0.5 * (a - b);
    const double rad = sqrt(half * half + c * c);
    const double r1 = -art_eps * std::max(mean + rad, 0.0);
    const double r2 = -art_eps * std::max(mean - rad, 0.0);
    // principal direction of sig_1 at angle phi from z: cos 2 phi = half / rad
    const double cos2 = (rad > 0.0) ? half / rad : 1.0;
    const double sin2 = (rad > 0.0) ? c / rad : 0.0;
    const double sum = 0.5 * (r1 + r2), diff = 0.5 * (r1 - r2);
    rart[i][0] = sum + diff * cos2;
    rart[i][1] = sum - diff * cos2;
    rart[i][2] = diff * sin2;
  }
}

/* ----------------------------------------------------------------------
   strain rates and spin of eq. 9 from the velocities of the state n: the raw
   velocity gradients of the own body from kernel_sums, corrected by L (radial
   velocity) and U (axial velocity); with the paper's contact the normal
   velocity differences of its contact pairs that push apart (eqs. 12-15,
   which test the stress of state n); the viscosity switch of each particle
------------------------------------------------------------------------- */

void PairAxisph::strain_rates()
{
  update_pairdata();
  const int inum = packed.pairs().inum;
  const int *ilist = packed.pairs().ilist;
  const bool conserve = (momentum_form == CONSERVATIVE);
  if (conserve) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      double *g = msum[i];
      const double *l = shep[i];
      const double zz = l[SH_URZ] * g[SUM_DUDR] + l[SH_UZZ] * g[SUM_DUDZ];
      const double rr = l[SH_LRR] * g[SUM_DVDR] + l[SH_LRZ] * g[SUM_DVDZ];
      const double zr = l[SH_URR] * g[SUM_DUDR] + l[SH_URZ] * g[SUM_DUDZ];
      const double rz = l[SH_LRZ] * g[SUM_DVDR] + l[SH_LZZ] * g[SUM_DVDZ];
      g[SUM_DUDZ] = zz;
      g[SUM_DVDR] = rr;
      g[SUM_DUDR] = zr;
      g[SUM_DVDZ] = rz;
    }
  }

  // contact pairs of the paper's form: ghost sums restart from zero, so that the reverse
  // communication adds only the contact terms
  if (kernel_contact) {
    const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
    for (int i = nlocal; i < nall; i++)
      for (int k = SUM_DUDZ; k <= SUM_DVDZ; k++) msum[i][k] = 0.0;
    dispatch(
        [&](auto axis, auto cons) {
          contact_pass<decltype(axis)::value, decltype(cons)::value, false>();
        },
        axisym != 0, conserve);
    if (force->newton_pair) halo.reverse(msum[0], NWORK, SUM_DUDZ, 4);
  }

  double **x = atom->x;
  double **v = atom->v;
  double **strain = fix->strain_rate();
  double *switches = fix->viscosity_switch();
  double **terms = fix->step_terms();
  const double *wbody = fix->body_shepard_sum();
  // a switch with memory advances once per step; the setup of a run records the divergence
  const double dt = update->setupflag ? 0.0 : update->dt;
  double *share = fix->viscosity_share();
  double *div_last = fix->divergence_last();
  const double *rho = fix->density();
  const double *temp = fix->temperature();
  const double tear = fix->tear_ratio();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *sum = msum[i];
    const double winv = conserve ? 1.0 : 1.0 / wbody[i];
    double *e = strain[i];
    e[FixAxisph::E_ZZ] = sum[SUM_DUDZ] * winv;
    e[FixAxisph::E_RR] = sum[SUM_DVDR] * winv;
    e[FixAxisph::E_TT] = axisym ? v[i][0] / x[i][0] : 0.0;
    e[FixAxisph::E_ZR] = 0.5 * (sum[SUM_DUDR] + sum[SUM_DVDZ]) * winv;
    e[FixAxisph::E_SPIN] = 0.5 * (sum[SUM_DUDR] - sum[SUM_DVDZ]) * winv;
    const double div = e[FixAxisph::E_ZZ] + e[FixAxisph::E_RR] + e[FixAxisph::E_TT];
    const double curl = 2.0 * e[FixAxisph::E_SPIN], c = pairdata[i][PD_C];
    switches[i] = viscosity->switch_after_step(div, curl, c, kernel.h, dt, share[i], div_last[i]);
    terms[i][FixAxisph::T_SIGNAL] = viscosity->signal_speed(switches[i], div, kernel.h);
    // 1: eroded (too few neighbours of its body), 2: torn (density below the fix's limit)
    const bool torn = mat[atom->type[i]].stretched_below(rho[i], temp[i], tear);
    terms[i][FixAxisph::T_ERODED] = torn ? 2.0 : (wbody[i] < erode) ? 1.0 : 0.0;
  }
  // the momentum pass of the setup reads the switches of the ghosts; in a step they come
  // with the new state
  if (update->setupflag) halo.forward(switches);
}

/* ----------------------------------------------------------------------
   dT/dt of eq. 10 at the temperatures of state n; the pair weights are kept
   for the stages of a super time step and, in a static scene, between steps
------------------------------------------------------------------------- */

void PairAxisph::conduction_rates()
{
  const double *rho = fix->density();
  const double *temp = fix->temperature();
  const double *wtilde = fix->shepard_sum();
  if (weights_step != update->ntimestep && static_positions) {
    conduction->apply(&packed.pairs(), wtilde, rho, temp, halo);
    return;
  }
  const bool store = static_positions || fix->super_stepping();
  conduction->compute(&packed.pairs(), geometry.data(), vol, wtilde, gated ? spread : nullptr,
                      rho, temp, store, halo);
}

/* ----------------------------------------------------------------------
   momentum of eq. 9 within each body and the contact between bodies, from
   the state fix axisph has just advanced
------------------------------------------------------------------------- */

void PairAxisph::momentum()
{
  update_pairdata();
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NSUM; k++) msum[i][k] = 0.0;

  const bool conserve = (momentum_form == CONSERVATIVE);
  dispatch(
      [&](auto axis, auto cons) {
        constexpr bool AXISYM = decltype(axis)::value, CONSERVE = decltype(cons)::value;
        if (kernel_contact) contact_pass<AXISYM, CONSERVE, true>();
        own_body_pass<AXISYM, CONSERVE>();
      },
      axisym != 0, conserve);
  if (any_contact) penalty_pass();

  // the force sums only, and the contact ones where bodies touch
  // (SUM_FLOW only with the artificial conductivity, SUM_ART with the artificial stress),
  // with the forces of the artificial stress and of the viscosity in the first columns
  if (force->newton_pair) {
    const int first = (art_eps > 0.0) ? int(SUM_ARTFR)
        : viscosity->acts()           ? int(SUM_VISCFR)
                                      : int(SUM_FZ);
    halo.reverse(msum[0], NWORK, first,
                 any_contact         ? NSUM - first
                     : art_eps > 0.0 ? SUM_ART + 1 - first
                     : alpha_u > 0.0 ? SUM_FLOW + 1 - first
                                     : SUM_VISC + 1 - first);
  }
  finish_forces();
}

/* ----------------------------------------------------------------------
   the terms of atom a with atom b, or with b's mirror image (IMAGE), from
   their rows of pairdata: the kernel gradients as a and b see them, the
   pair force per unit areas (r-weighted stresses and viscosity) and its
   viscous heat
   CONSERVE (corrected, energy-conserving): with g_a = L_a grad_a w the
     kernel gradient corrected by the inverse moment matrix of atom a (L for
     the radial force, U for the axial one),
       eps_a = sum_b S_b (v_b - v_a) g_a                  (exact for linear v)
       a_a = (1/(rho_a r_a)) sum_b S_b (r_a sig_a g_a + r_b sig_b g_b + rbar Pi gbar)
             - sig_tt,a / (rho_a r_a) e_r
     the force is the adjoint of the strain rate, so kinetic plus internal energy
     is conserved; a mirror image at -r_b carries -r_b and the reflected L and
     sig (odd extension of r sig), which keeps uniform states exact up to the
     axis; it adds to the radial force only, so that the axial pair terms are
     antisymmetric
   else (Shepard form): the gradient 2 grad w / (W_a + W_b) in the same
     r-weighted, antisymmetric pair force; the strain rate of the paper's
     eq. 9, divided by W_a (not exactly the adjoint of the force)
   ART adds the repulsion of tensile pairs fn (R_a g_a + R_b g_b) (artificial
   stress R of rows art, fn = f^n its pair factor; r-weighted like the
   stresses), whose work is kept apart from the heat (it can be negative)
------------------------------------------------------------------------- */

namespace {

struct PairTerms {
  double gar, gaz, gbr, gbz;    // L-corrected gradients (radial force, radial velocity)
  double uar, uaz, ubr, ubz;    // U-corrected gradients (axial force, axial velocity)
  double fr, fz, heat, art;    // force, viscous heating, work of the artificial stress
  double art_r, art_z;         // the artificial stress's part of the force
  double visc_r, visc_z;       // the viscosity's part of the force
};

template <bool AXISYM, bool CONSERVE, bool IMAGE, bool ART, bool SPLIT = true, bool VISC = true>
inline PairTerms pair_terms(const double *pd, const double *art, int a, int b, double dr,
                            double dz, double dvr, double dvz, double fdr, double fn,
                            const Viscosity::Pair &viscosity)
{
  // the rows as pd + NPD a + column, a form the compiler turns into gathers
  const int pa = NPD * a, pb = NPD * b;
  PairTerms t;
  const double wr = fdr * dr, wz = fdr * dz;
  if (CONSERVE) {
    // the gradients corrected by L and U of each atom; a mirror image has the reflected L
    const double lrz = IMAGE ? -pd[pb + PD_LRZ] : pd[pb + PD_LRZ];
    t.gar = pd[pa + PD_LRR] * wr + pd[pa + PD_LRZ] * wz;
    t.gaz = pd[pa + PD_LRZ] * wr + pd[pa + PD_LZZ] * wz;
    t.gbr = pd[pb + PD_LRR] * wr + lrz * wz;
    t.gbz = lrz * wr + pd[pb + PD_LZZ] * wz;
    if (SPLIT && !IMAGE) {
      t.uar = pd[pa + PD_URR] * wr + pd[pa + PD_URZ] * wz;
      t.uaz = pd[pa + PD_URZ] * wr + pd[pa + PD_UZZ] * wz;
      t.ubr = pd[pb + PD_URR] * wr + pd[pb + PD_URZ] * wz;
      t.ubz = pd[pb + PD_URZ] * wr + pd[pb + PD_UZZ] * wz;
    } else {
      t.uar = t.gar;
      t.uaz = t.gaz;
      t.ubr = t.gbr;
      t.ubz = t.gbz;
    }
  } else {
    // the Shepard-normalised gradient of the pair, 2 grad w / (W_a + W_b)
    const double c = 2.0 / (pd[pa + PD_W] + pd[pb + PD_W]);
    t.gar = t.gbr = t.uar = t.ubr = c * wr;
    t.gaz = t.gbz = t.uaz = t.ubz = c * wz;
  }
  // the (r-weighted) stress of b as a sees it: a mirror image has the reflected shear
  // stress and, in the r-weighted form, the radius -r_b
  const double flip = (IMAGE && AXISYM) ? -1.0 : 1.0;
  const double szz_b = flip * pd[pb + PD_SZZ], srr_b = flip * pd[pb + PD_SRR];
  const double szr_b = (IMAGE ? -flip : flip) * pd[pb + PD_SZR];
  const double ar = pd[pa + PD_SRR] * t.gar + pd[pa + PD_SZR] * t.gaz;
  const double az = pd[pa + PD_SZR] * t.uar + pd[pa + PD_SZZ] * t.uaz;
  const double br = srr_b * t.gbr + szr_b * t.gbz;
  const double bz = szr_b * t.ubr + szz_b * t.ubz;
  const double rbar = AXISYM ? 0.5 * (pd[pa + PD_R] + flip * pd[pb + PD_R]) : 1.0;
  const double pi = VISC ? rbar *
          viscosity(dr, dz, dvr, dvz, 0.5 * (pd[pa + PD_C] + pd[pb + PD_C]),
                    0.5 * (pd[pa + PD_RHO] + pd[pb + PD_RHO]),
                    0.5 * (pd[pa + PD_F] + pd[pb + PD_F]))
                        : 0.0;
  const double mgr = 0.5 * (t.gar + t.gbr), mgz = 0.5 * (t.uaz + t.ubz);
  t.visc_r = pi * mgr;
  t.visc_z = IMAGE ? 0.0 : pi * mgz;
  t.fr = ar + br + t.visc_r;
  t.fz = IMAGE ? 0.0 : az + bz + t.visc_z;
  t.heat = 0.5 * (dvr * t.visc_r + dvz * t.visc_z);
  t.art = t.art_r = t.art_z = 0.0;
  if (ART) {
    // R of b as a sees it: a mirror image has the reflected shear component and radius
    const int qa = 3 * a, qb = 3 * b;
    const double ra = AXISYM ? pd[pa + PD_R] : 1.0;
    const double rb = AXISYM ? flip * pd[pb + PD_R] : 1.0;
    const double rzr_b = IMAGE ? -art[qb + 2] : art[qb + 2];
    const double cr = art[qa + 1] * t.gar + art[qa + 2] * t.gaz;
    const double cz = art[qa + 2] * t.uar + art[qa] * t.uaz;
    const double er = art[qb + 1] * t.gbr + rzr_b * t.gbz;
    const double ez = rzr_b * t.ubr + art[qb] * t.ubz;
    const double tr = fn * (ra * cr + rb * er), tz = IMAGE ? 0.0 : fn * (ra * cz + rb * ez);
    t.fr += tr;
    t.fz += tz;
    t.art = 0.5 * (dvr * tr + dvz * tz);
    t.art_r = tr;
    t.art_z = tz;
  }
  return t;
}

// the heat per unit areas that flows from b to a by the artificial conductivity of
// Price (J. Comput. Phys. 227, 10040, 2008), alpha_u rbar rhobar v_sig cbar (T_b - T_a)
// |dw/dr|, with v_sig = sqrt(|p_a - p_b| / rhobar), coeff = alpha_u cbar of the two types
// (flow_coeff) and the pair's mean radius rbar in the axisymmetric form: antisymmetric, so
// heat is conserved; rhobar v_sig |r| as one root
template <bool AXISYM>
inline double artificial_flow(const double *pd, int a, int b, double rsq, double fdr,
                              double coeff)
{
  const int pa = NPD * a, pb = NPD * b;
  const double rhobar = 0.5 * (pd[pa + PD_RHO] + pd[pb + PD_RHO]);
  const double root = sqrt(fabs(pd[pa + PD_P] - pd[pb + PD_P]) * rhobar * rsq);
  const double rbar = AXISYM ? 0.5 * (pd[pa + PD_R] + pd[pb + PD_R]) : 1.0;
  return coeff * rbar * root * (pd[pa + PD_T] - pd[pb + PD_T]) * fdr;
}

}    // namespace

/* ----------------------------------------------------------------------
   the interaction of a with b (or b's image), added to both if both; a
   contact pair (the paper's form) interacts only while its force pushes the
   bodies apart (eq. 15), with the normal velocity difference in the
   kinematics and the work along the interface as heat; FORCES: the
   momentum sums, else the velocity gradients
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool FORCES>
inline void PairAxisph::interact(const PassData &pass, int a, int b, bool image, double dr,
                                 double dz, double dvr, double dvz, bool is_contact, bool both,
                                 double fdr)
{
  const double *pd = pass.pairdata;
  // the kernel value itself is needed by the artificial stress
  const bool art = FORCES && art_eps > 0.0 && !is_contact;
  double fn = 0.0;
  if (art) {
    const double f = kernel.value(sqrt(dr * dr + dz * dz)) / art_wref;
    fn = pass.art_npow ? art_power(f, pass.art_npow) : pow(f, art_n);
  }
  const double *r = art ? pass.art : nullptr;
  const Viscosity::Pair &visc = pass.viscosity;
  PairTerms t;
  if (image && art)
    t = pair_terms<AXISYM, CONSERVE, true, true>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, visc);
  else if (image)
    t = pair_terms<AXISYM, CONSERVE, true, false>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, visc);
  else if (art)
    t = pair_terms<AXISYM, CONSERVE, false, true>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, visc);
  else
    t = pair_terms<AXISYM, CONSERVE, false, false>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, visc);
  if (is_contact && !ContactStress::acts(dr, dz, t.fr, t.fz)) return;
  // within a body, between particles (not images)
  const double flow = (FORCES && !is_contact && !image && pass.alpha_u > 0.0)
      ? artificial_flow<AXISYM>(pd, a, b, dr * dr + dz * dz, fdr,
                                flow_coeff[atom->type[a]][atom->type[b]])
      : 0.0;

  double kvr = dvr, kvz = dvz, slide = 0.0;
  if (is_contact) {
    ContactStress::normal_velocity(dr, dz, dvr, dvz, kvr, kvz);
    slide = ContactStress::sliding_heat(t.fr, t.fz, dvr, dvz, kvr, kvz);
  }

  const bool own_b = both && (pass.newton_pair || b < pass.nlocal);
  double *suma = pass.sums + NWORK * a;
  double *sumb = pass.sums + NWORK * b;
  const double va = pd[NPD * a + PD_VOL], vb = pd[NPD * b + PD_VOL];
  if (!FORCES) {
    // the radial velocity with L, the axial one with U; images only in the radial one
    if (!image) suma[SUM_DUDZ] += vb * kvz * t.uaz;
    suma[SUM_DVDR] += vb * kvr * t.gar;
    if (!image) suma[SUM_DUDR] += vb * kvz * t.uar;
    suma[SUM_DVDZ] += vb * kvr * t.gaz;
    if (own_b) {
      sumb[SUM_DUDZ] += va * kvz * t.ubz;
      sumb[SUM_DVDR] += va * kvr * t.gbr;
      sumb[SUM_DUDR] += va * kvz * t.ubr;
      sumb[SUM_DVDZ] += va * kvr * t.gbz;
    }
    return;
  }
  suma[SUM_FZ] += vb * t.fz;
  suma[SUM_FR] += vb * t.fr;
  suma[SUM_VISC] += vb * t.heat;
  suma[SUM_VISCFR] += vb * t.visc_r;
  suma[SUM_VISCFZ] += vb * t.visc_z;
  suma[SUM_FLOW] += vb * flow;
  if (art) {
    suma[SUM_ART] += vb * t.art;
    suma[SUM_ARTFR] += vb * t.art_r;
    suma[SUM_ARTFZ] += vb * t.art_z;
  }
  if (is_contact) suma[SUM_SLIDE] += vb * slide;
  if (own_b) {
    sumb[SUM_FZ] -= va * t.fz;
    sumb[SUM_FR] -= va * t.fr;
    sumb[SUM_VISC] += va * t.heat;
    sumb[SUM_VISCFR] -= va * t.visc_r;
    sumb[SUM_VISCFZ] -= va * t.visc_z;
    sumb[SUM_FLOW] -= va * flow;
    if (art) {
      sumb[SUM_ART] += va * t.art;
      sumb[SUM_ARTFR] -= va * t.art_r;
      sumb[SUM_ARTFZ] -= va * t.art_z;
    }
    if (is_contact) sumb[SUM_SLIDE] += va * slide;
  }
}

PairAxisph::PassData PairAxisph::pass_data() const
{
  return {pairdata[0], art_eps > 0.0 ? rart[0] : nullptr, msum[0],
          viscosity->with_length(kernel.h), alpha_u, force->newton_pair, atom->nlocal,
          art_integer_power() ? static_cast<int>(art_n) : 0};
}

/* ----------------------------------------------------------------------
   the pairs of different bodies in contact of the paper's form (eqs. 12-15),
   recorded by kernel_sums with their kernel derivatives, and their mirror
   images
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool FORCES> void PairAxisph::contact_pass()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const PassData pass = pass_data();
  for (const ContactPair &c : contact_pairs) {
    const int i = c.i, j = c.j;
    if (!contact_force[type[i]][type[j]]->kernel_stress()) continue;
    const PassData &p = pass;
    const double dr = x[i][0] - x[j][0], dz = x[i][1] - x[j][1];
    const double dvz = v[j][1] - v[i][1];
    interact<AXISYM, CONSERVE, FORCES>(p, i, j, false, dr, dz, v[j][0] - v[i][0], dvz, true,
                                       true, geometry[c.pair]);
    if (!AXISYM) continue;
    const MirrorImage image(x[i][0], x[j][0], dz);
    if (image.rsq < kernel.cutsq) {
      const double fdrm = kernel.dwdr_over_r(sqrt(image.rsq));
      const double mvr = MirrorImage::dvr(v[i][0], v[j][0]);
      interact<AXISYM, CONSERVE, FORCES>(p, i, j, true, image.dr, dz, mvr, dvz, true, false,
                                         fdrm);
      if (force->newton_pair || j < nlocal)
        interact<AXISYM, CONSERVE, FORCES>(p, j, i, true, image.dr, -dz, mvr, -dvz, true, false,
                                           fdrm);
    }
  }
}

/* ----------------------------------------------------------------------
   penalty contact on the kernel scale (ContactPenalty): the overlap psi of
   each particle with the other bodies, its stored energy and contact
   frequency, then the pair forces (and friction) of the pairs of different
   bodies recorded by kernel_sums, added to both particles
------------------------------------------------------------------------- */

void PairAxisph::penalty_pass()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;

  // kappa V psi of owned and ghost atoms (plus V c dpsi/dt with damping, not below 0); the
  // energy, frequency and damping heat of the owned ones
  const double area = spacing * spacing;
  const double *patch = (ring_area > 0.0) ? ref_area.data() : nullptr;
  // kappa_i V_i psi_i A_j + kappa_j V_j psi_j A_i of the values o of the pair (A = D^2
  // without ringarea)
  auto pair_weight = [&](const double *o, int i, int j) {
    return patch ? o[i] * patch[j] + o[j] * patch[i] : area * (o[i] + o[j]);
  };
  if (any_damping) {
    overlap_rates();
    damped.assign(nall, 0.0);
    damp_force.assign(2 * nall, 0.0);
  }
  for (int i = 0; i < nall; i++) {
    const double psi = std::max(shep[i][SH_PHI] - touch_threshold, 0.0);
    const double ref = rmass[i] / mat[type[i]].rho0;
    overlap[i] = kappa[type[i]] * ref * psi;
    if (any_damping) {
      damped[i] = (psi > 0.0) ? std::max(ref * damping[type[i]] * psi_rate[i], -overlap[i]) : 0.0;
      overlap[i] += damped[i];
    }
    if (i >= nlocal || psi == 0.0) continue;
    msum[i][SUM_EPOT] += 0.5 * kappa[type[i]] * ref * psi * psi;
    if (any_damping) msum[i][SUM_DAMP] += damped[i] * psi_rate[i] / vol[i];
    const ContactPenalty *model = nullptr;
    for (int t = 1; t <= atom->ntypes && !model; t++) model = penalty[type[i]][t];
    if (model) {
      const double factor = model->step_factor();
      msum[i][SUM_STIFF] += model->omega2(mat[type[i]].modulus(), rho[i]) / (factor * factor);
    }
  }

  for (const ContactPair &c : contact_pairs) {
    const int i = c.i, j = c.j;
    const ContactPenalty *model = penalty[type[i]][type[j]];
    if (!model) continue;
    if (overlap[i] + overlap[j] == 0.0) continue;
    const double dr = x[i][0] - x[j][0], dz = x[i][1] - x[j][1];
    // f_i = -(kappa_i V_i psi_i A_j + kappa_j V_j psi_j A_i) grad_i w_ij, grad_i w = fdr r_ij,
    // A = D^2 but for the converged rings of ringarea
    const double weight = pair_weight(overlap, i, j);
    const double fn = -weight * geometry[c.pair];
    double fr = fn * dr, fz = fn * dz, heat = 0.0;
    if (model->friction() > 0.0) {
      const double r = sqrt(dr * dr + dz * dz), nr = dr / r, nz = dz / r;
      const double dvr = v[j][0] - v[i][0], dvz = v[j][1] - v[i][1];
      const double vn = dvr * nr + dvz * nz;
      const double tr = dvr - vn * nr, tz = dvz - vn * nz;
      const double vt = sqrt(tr * tr + tz * tz);
      if (vt > 0.0) {
        const double mred = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
        const double ft = std::min(model->friction() * fn * r, mred * vt / dt);
        fr += ft * tr / vt;
        fz += ft * tz / vt;
        heat = ft * vt;
      }
    }
    double *si = msum[i], *sj = msum[j];
    si[SUM_PFR] += fr;
    si[SUM_PFZ] += fz;
    si[SUM_FRICTION] += 0.5 * heat / vol[i];
    // the image of j seen by i and of i seen by j: phi depends on r_i + r_j and z_i - z_j
    double image_fdr = 0.0, image_dr = 0.0, ir = 0.0, iz = 0.0;
    if (axisym) {
      const MirrorImage image(x[i][0], x[j][0], dz);
      if (image.rsq < kernel.cutsq) {
        image_fdr = kernel.dwdr_over_r(sqrt(image.rsq));
        image_dr = image.dr;
        const double fm = -weight * image_fdr;
        ir = fm * image_dr;
        iz = fm * dz;
      }
    }
    // a converged ring's area m / (c rho0 r) falls as it moves out: dA_i / dr_i = -A_i / r_i
    // pushes it away from the axis by kappa_j V_j psi_j w_ij A_i / r_i (w with the image)
    double out_i = 0.0, out_j = 0.0;
    if (axisym && patch && (patch[i] > area || patch[j] > area)) {
      const double w = overlap_kernel(i, j);
      if (patch[i] > area) out_i = w * patch[i] / x[i][0];
      if (patch[j] > area) out_j = w * patch[j] / x[j][0];
    }
    si[SUM_PFR] += ir + overlap[j] * out_i;
    si[SUM_PFZ] += iz;
    const bool to_j = newton_pair || j < nlocal;
    if (any_damping) {
      // the damping part of the same forces, for the heat of fix axisph
      const double dw = pair_weight(damped.data(), i, j);
      const double dn = -dw * geometry[c.pair], dm = -dw * image_fdr;
      const double dfr = dn * dr, dfz = dn * dz, dir = dm * image_dr, diz = dm * dz;
      double *di = &damp_force[2 * i], *dj = &damp_force[2 * j];
      di[0] += dfr + dir + damped[j] * out_i;
      di[1] += dfz + diz;
      if (to_j) {
        dj[0] += dir - dfr + damped[i] * out_j;
        dj[1] -= dfz + diz;
      }
    }
    if (!to_j) continue;
    sj[SUM_PFR] += ir - fr + overlap[i] * out_j;
    sj[SUM_PFZ] -= fz + iz;
    sj[SUM_FRICTION] += 0.5 * heat / vol[j];
  }
  if (any_damping && newton_pair) halo.reverse(damp_force.data(), 2);
}

/* ----------------------------------------------------------------------
   the kernel of a pair in the overlap phi, w_ab plus that of b's mirror image
   (axisymmetric mode): with ringarea, w_ab A_a / r_a = -w_ab dA_a/dr_a is the
   part of the gradient of phi_b that comes from the area of a converged ring a
------------------------------------------------------------------------- */

double PairAxisph::overlap_kernel(int a, int b) const
{
  double **x = atom->x;
  const double dr = x[a][0] - x[b][0], dz = x[a][1] - x[b][1];
  double w = kernel.value(sqrt(dr * dr + dz * dz));
  const MirrorImage image(x[a][0], x[b][0], dz);
  if (image.rsq < kernel.cutsq) w += kernel.value(sqrt(image.rsq));
  return w;
}

/* ----------------------------------------------------------------------
   the rate dpsi/dt = dphi/dt of each particle's overlap with the other
   bodies, phi_a = sum_b A_b w_ab over the pairs of different bodies and their
   mirror images (A_b = D^2, or with ringarea that of a converged ring, which
   changes as -A_b v_r,b / r_b), for owned and ghost atoms
------------------------------------------------------------------------- */

void PairAxisph::overlap_rates()
{
  double **x = atom->x;
  double **v = atom->v;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double area = spacing * spacing;
  const double *patch = (ring_area > 0.0) ? ref_area.data() : nullptr;
  psi_rate.assign(nall, 0.0);
  for (const ContactPair &c : contact_pairs) {
    const int i = c.i, j = c.j;
    if (!penalty[atom->type[i]][atom->type[j]]) continue;
    const double dr = x[i][0] - x[j][0], dz = x[i][1] - x[j][1];
    const double dvz = v[i][1] - v[j][1];
    // d w_ij / dt = (dw/dr / r) r_ij . v_ij, and that of the image of j (r_i + r_j)
    double rate = geometry[c.pair] * (dr * (v[i][0] - v[j][0]) + dz * dvz);
    if (axisym) {
      const MirrorImage image(x[i][0], x[j][0], dz);
      if (image.rsq < kernel.cutsq)
        rate += kernel.dwdr_over_r(sqrt(image.rsq)) *
            (image.dr * (v[i][0] + v[j][0]) + dz * dvz);
    }
    // with ringarea the converged rings' areas change as -A v_r / r as well
    const double ai = patch ? patch[i] : area, aj = patch ? patch[j] : area;
    const double w = (axisym && patch && (ai > area || aj > area)) ? overlap_kernel(i, j) : 0.0;
    psi_rate[i] += aj * rate;
    if (aj > area) psi_rate[i] -= w * aj / x[j][0] * v[j][0];
    if (newton_pair || j < nlocal) {
      psi_rate[j] += ai * rate;
      if (ai > area) psi_rate[j] -= w * ai / x[i][0] * v[i][0];
    }
  }
  if (newton_pair) halo.reverse(psi_rate.data());
  halo.forward(psi_rate.data());
}

/* ----------------------------------------------------------------------
   the momentum sums of the pairs of one body: rows next to the axis (mirror
   images) pair by pair, the others in a branch-free loop
   (unless loop scalar, or the artificial stress has an exponent that is not
   a small integer); rows within two supports of the axis have partners whose
   corrections L and U differ (SPLIT)
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE> void PairAxisph::own_body_pass()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double cut = kernel.cut, cutsq_k = kernel.cutsq;
  const Axisph::PairList &pairs = packed.pairs();
  const int inum = pairs.inum;
  const int *ilist = pairs.ilist;
  const int *numneigh = pairs.numneigh;
  int **firstneigh = pairs.firstneigh;

  const double *geom = geometry.data();
  const double *fn_of = art_factor_cached() ? art_factor.data() : nullptr;
  const PassData pass = pass_data();
  const bool vectorise = vector_loops && (art_eps == 0.0 || fn_of != nullptr);
  const bool viscous = viscosity->acts();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *contact_i = contact[type[i]];
    const double xi = x[i][0], yi = x[i][1];
    const double vri = v[i][0], vzi = v[i][1];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *fdr_of = geom;
    const double *fn_i = fn_of;
    geom += jnum;
    if (fn_of) fn_of += jnum;

    if ((!AXISYM || xi >= cut) && vectorise) {
      dispatch(
          [&](auto art, auto split, auto flow, auto visc) {
            own_body_forces<AXISYM, CONSERVE, decltype(art)::value, decltype(split)::value,
                            decltype(flow)::value, decltype(visc)::value>(i, jnum, jlist,
                                                                          fdr_of, fn_i);
          },
          art_eps > 0.0, AXISYM && CONSERVE && xi < 2.0 * cut, alpha_u > 0.0, viscous);
      continue;
    }

    // the particle's own mirror image
    if (AXISYM && 2.0 * xi < cut)
      interact<AXISYM, CONSERVE, true>(pass, i, i, true, 2.0 * xi, 0.0, -2.0 * vri, 0.0, false,
                                       false, kernel.dwdr_over_r(2.0 * xi));

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dr = xi - x[j][0], dz = yi - x[j][1];
      if (dr * dr + dz * dz >= cutsq_k || contact_i[type[j]]) continue;
      const double dvz = v[j][1] - vzi;
      interact<AXISYM, CONSERVE, true>(pass, i, j, false, dr, dz, v[j][0] - vri, dvz, false,
                                       true, fdr_of[jj]);
      if (!AXISYM) continue;
      const MirrorImage image(xi, x[j][0], dz);
      if (image.rsq < cutsq_k) {
        const double fdrm = kernel.dwdr_over_r(sqrt(image.rsq));
        const double mvr = MirrorImage::dvr(vri, v[j][0]);
        interact<AXISYM, CONSERVE, true>(pass, i, j, true, image.dr, dz, mvr, dvz, false, false,
                                         fdrm);
        if (force->newton_pair || j < nlocal)
          interact<AXISYM, CONSERVE, true>(pass, j, i, true, image.dr, -dz, mvr, -dvz, false,
                                           false, fdrm);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   the momentum sums of atom i with the atoms of its own body (direct pairs;
   ART: with the artificial stress; SPLIT: with corrections U that differ
   from L; FLOW: with the artificial conductivity), added to both atoms,
   without branches, so that a compiler can vectorise the loop on a target
   with scatter stores (AVX-512; docs/performance.md); a listed pair beyond
   the support or with another body gets a zero kernel gradient and adds zeros
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool ART, bool SPLIT, bool FLOW, bool VISC>
void PairAxisph::own_body_forces(int i, int jnum, const int *jlist, const double *fdr_of,
                                 const double *fn_of)
{
  const double *x = atom->x[0];
  const double *v = atom->v[0];
  const int *type = atom->type;
  const int *contact_i = contact[type[i]];
  const double *flow_i = flow_coeff[type[i]].data();
  const double *pd = pairdata[0];
  const double *art = ART ? rart[0] : nullptr;
  double *sums = msum[0];
  const int nown = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const Viscosity::Pair visc = viscosity->with_length(kernel.h);
  const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
  const double va = pd[NPD * i + PD_VOL];

  double fz = 0.0, fr = 0.0, heat = 0.0, work = 0.0, gain = 0.0, afr = 0.0, afz = 0.0;
  double vfr = 0.0, vfz = 0.0;
#pragma omp simd reduction(+ : fz, fr, heat, work, gain, afr, afz, vfr, vfz)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
    const double dvr = v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
    const int jtype = type[j];
    const double fdr = contact_i[jtype] ? 0.0 : fdr_of[jj];
    // the pair factor f^n of the artificial stress, f = w / w(dx), stored by the kernel sums
    const double fn = ART ? fn_of[jj] : 0.0;
    const PairTerms t = pair_terms<AXISYM, CONSERVE, false, ART, SPLIT, VISC>(
        pd, art, i, j, dr, dz, dvr, dvz, fdr, fn, visc);
    const double vb = pd[NPD * j + PD_VOL];
    fz += vb * t.fz;
    fr += vb * t.fr;
    if (VISC) {
      heat += vb * t.heat;
      vfr += vb * t.visc_r;
      vfz += vb * t.visc_z;
    }
    if (ART) {
      work += vb * t.art;
      afr += vb * t.art_r;
      afz += vb * t.art_z;
    }
    const double flow =
        FLOW ? artificial_flow<AXISYM>(pd, i, j, dr * dr + dz * dz, fdr, flow_i[jtype]) : 0.0;
    if (FLOW) gain += vb * flow;
    const double so = (j < nown) ? va : 0.0;
    const int row = NWORK * j;
    sums[row + SUM_FZ] -= so * t.fz;
    sums[row + SUM_FR] -= so * t.fr;
    if (VISC) {
      sums[row + SUM_VISC] += so * t.heat;
      sums[row + SUM_VISCFR] -= so * t.visc_r;
      sums[row + SUM_VISCFZ] -= so * t.visc_z;
    }
    if (FLOW) sums[row + SUM_FLOW] -= so * flow;
    if (ART) {
      sums[row + SUM_ART] += so * t.art;
      sums[row + SUM_ARTFR] -= so * t.art_r;
      sums[row + SUM_ARTFZ] -= so * t.art_z;
    }
  }
  double *sum_i = sums + NWORK * i;
  sum_i[SUM_FZ] += fz;
  sum_i[SUM_FR] += fr;
  if (VISC) {
    sum_i[SUM_VISC] += heat;
    sum_i[SUM_VISCFR] += vfr;
    sum_i[SUM_VISCFZ] += vfz;
  }
  if (FLOW) sum_i[SUM_FLOW] += gain;
  if (ART) {
    sum_i[SUM_ART] += work;
    sum_i[SUM_ARTFR] += afr;
    sum_i[SUM_ARTFZ] += afz;
  }
}

/* ----------------------------------------------------------------------
   complete the force sums: the forces on the owned atoms (SPH accelerations
   times the mass plus contact forces) into f and into fix axisph, and their
   heating by the viscosity and the contact, the contact energy and stiffness
------------------------------------------------------------------------- */

void PairAxisph::finish_forces()
{
  double **x = atom->x;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const double *szz = fix->stress_zz();
  const double *srr = fix->stress_rr();
  double **terms = fix->step_terms();
  double **fpair = fix->pair_force();
  // the damping forces, written while some contact or wall is damped (0 here without a
  // damped contact between bodies; a damped wall adds its own)
  double **fdamp = fix->damping_on() ? fix->damping_force() : nullptr;
  const int inum = packed.pairs().inum;
  const int *ilist = packed.pairs().ilist;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *sum = msum[i];
    const double rr = 1.0 / (rho[i] * (axisym ? x[i][0] : 1.0));
    double *term = terms[i];
    term[FixAxisph::T_VISCOUS] = sum[SUM_VISC] * rr;
    term[FixAxisph::T_FLOW] = sum[SUM_FLOW] * rr;
    term[FixAxisph::T_ARTIFICIAL] = sum[SUM_ART] * rr;
    term[FixAxisph::T_ARTIFICIAL_FR] = art_eps > 0.0 ? rmass[i] * sum[SUM_ARTFR] * rr : 0.0;
    term[FixAxisph::T_ARTIFICIAL_FZ] = art_eps > 0.0 ? rmass[i] * sum[SUM_ARTFZ] * rr : 0.0;
    term[FixAxisph::T_VISCOUS_FR] = rmass[i] * sum[SUM_VISCFR] * rr;
    term[FixAxisph::T_VISCOUS_FZ] = rmass[i] * sum[SUM_VISCFZ] * rr;
    term[FixAxisph::T_SLIDING] = (sum[SUM_SLIDE] + sum[SUM_FRICTION]) * rr;
    term[FixAxisph::T_CONTACT_ENERGY] = sum[SUM_EPOT];
    term[FixAxisph::T_CONTACT_STIFFNESS] = sum[SUM_STIFF];
    term[FixAxisph::T_DAMPING] = any_damping ? sum[SUM_DAMP] * rr : 0.0;
    if (fdamp) {
      fdamp[i][0] = any_damping ? damp_force[2 * i] : 0.0;
      fdamp[i][1] = any_damping ? damp_force[2 * i + 1] : 0.0;
    }

    const double az = sum[SUM_FZ] * rr;
    double ar = sum[SUM_FR] * rr;
    // -sig_tt / (rho r); the other hoop terms are part of the r-weighted sum
    if (axisym) ar -= (-(szz[i] + srr[i]) - press[i]) * rr;
    fpair[i][0] = rmass[i] * ar + sum[SUM_PFR];
    fpair[i][1] = rmass[i] * az + sum[SUM_PFZ];
    f[i][0] += fpair[i][0];
    f[i][1] += fpair[i][1];
  }
}

/* ---------------------------------------------------------------------- */

double PairAxisph::memory_usage()
{
  const double per_atom = 1.0 + NWORK + NSHEP + (mech_flag ? 1.0 + 3.0 + NPD : 0.0);
  const double damping_arrays = psi_rate.capacity() + damped.capacity() + damp_force.capacity() +
      ref_area.capacity();
  return (per_atom * nmax + (double) (geometry.capacity() + art_factor.capacity()) +
          damping_arrays) * sizeof(double) +
      (double) contact_pairs.capacity() * sizeof(ContactPair) + packed.memory_usage();
}
