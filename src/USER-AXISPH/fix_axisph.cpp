/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Hub of the package: owns the per-atom SPH state (as custom per-atom
   properties of an internal fix property/atom), integrates it in time with
   the adaptive step of paper eq. 11, checks it, keeps ghost copies current
   and reports energies.  The materials and the conduction operator are
   looked up from pair axisph, which computes the rates of each step and
   calls advance_state() between its rate and force passes.
------------------------------------------------------------------------- */

#include "fix_axisph.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "library.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include "axisph_conduction.h"
#include "axisph_material.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using Axisph::Material;

static constexpr double TWO_PI = 6.28318530717958647692;
static constexpr double DEFAULT_KAPPA1 = 0.3;
static constexpr double DEFAULT_KAPPA2 = 0.1;
static constexpr double DEFAULT_TEMP = 293.15;
static constexpr double DEFAULT_RHO_LO = 0.5;
static constexpr double DEFAULT_RHO_HI = 2.0;
static constexpr double DEFAULT_EMBED_MAX = 0.85;
// a particle of this many spacings squared of area m / (rho r) next to the axis marks rings
// that converged on it
static constexpr double CONVERGED_AREA = 2.0;
static constexpr double DEFAULT_ENERGY_TOL = 0.05;
// the energy watchdog sums the energies every ENERGY_EVERY steps
static constexpr int ENERGY_EVERY = 10;
// the reference energy of the watchdog is at least this share of the total energy
static constexpr double ENERGY_ROUNDOFF = 1.0e-9;
// the time step limit of a contact spring of frequency omega: CONTACT_STEP / omega
static constexpr double CONTACT_STEP = 1.2;
// the time step limit of an acceleration a: FORCE_STEP sqrt(h / a)
static constexpr double FORCE_STEP = 0.25;

// per-atom custom properties of the state, in the order of the idx_* members: density,
// temperature, deviatoric stress, equivalent plastic strain and its rate, contact with
// another body, cold work, the density the fix assigned (0 once a run has started), the
// memory of the viscosity switch (its share and the velocity divergence of the last step),
// the heat per unit mass the artificial viscosity has put in, the work per unit mass of
// the artificial stress (stored: it is no heat)
static const char *const STATE_NAMES[] = {"rho",     "temp",    "szz",      "srr",
                                          "szr",     "epsp",    "epsdotp",  "contact",
                                          "estore",  "rhostart", "valpha",  "vdiv",
                                          "qvisc",   "qart"};
static constexpr int NSTATE = sizeof(STATE_NAMES) / sizeof(STATE_NAMES[0]);
// values per atom of the forward communication with mechanics (rho, T, S, v, contact,
// viscosity switch)
static constexpr int NFORWARD = 9;
// the Shepard sum W~ of a particle inside a body is about 1; beyond these bounds the
// particles do not match the spacing at the start of a run
static constexpr double SHEPARD_MAX = 1.3;
// an atom this many times faster than any at the start of the run has blown up, unless it
// flies alone (own-body Shepard sum below Axisph::FEW_NEIGHBOURS): a fragment
static constexpr double RUNAWAY = 3.0;
// the global restart record: a tag, the heat of the viscosity and of the sliding, the
// geometry, the spacing, the two halves of the state checksum, whether a step was set
static constexpr int NRESTART = 9;
static constexpr double RESTART_TAG = -20261217.0;
// the files of the version before, without the simulated time, are read as well
static constexpr double RESTART_TAG_NO_TIME = -20261219.0;

// columns of the per-atom output array (f_ID[1] ... f_ID[12])
enum { P_DTEMP, P_WTILDE, P_PRESS, P_SZZ, P_SRR, P_STT, P_SZR, P_VM, P_ENERGY, P_YIELD,
       P_DTLIMIT, P_DTKIND, NPERATOM };
// which of an atom's limits is its step limit (column P_DTKIND)
enum { LIMIT_NONE, LIMIT_SIGNAL, LIMIT_FORCE, LIMIT_CONTACT, LIMIT_CONDUCTION };
// elements of the global vector (f_ID[1] ... f_ID[12])
enum { V_DT, V_TAU1, V_TAU2, V_KINETIC, V_INTERNAL, V_TOTAL, V_HEAT, V_CONDUCTION, V_VISCOUS,
       V_SLIDING, V_STAGES, V_EMBED, V_CONTACT, V_WORK, V_DRIFT, V_TAUC, V_ERODED, V_TORN,
       NVECTOR };

/* ---------------------------------------------------------------------- */

FixAxisph::FixAxisph(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), halo(lmp, this), id_state(nullptr), mat(nullptr),
    conduction(nullptr), h(0.0), mech(false), damped(false), nmax_step(0), strain(nullptr),
    terms(nullptr), fpair(nullptr), fdamp(nullptr), wtilde(nullptr), wbody(nullptr),
    fswitch(nullptr), peratom(nullptr)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix axisph", error);

  if (strcmp(arg[3], "axisymmetric") == 0)
    axisym = 1;
  else if (strcmp(arg[3], "planar") == 0)
    axisym = 0;
  else
    error->all(FLERR, "Fix axisph: geometry must be axisymmetric or planar, got {}", arg[3]);

  dx = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(dx > 0.0) || !std::isfinite(dx))
    error->all(FLERR, "Fix axisph: spacing must be > 0, got {}", arg[4]);

  kappa1 = DEFAULT_KAPPA1;
  kappa2 = DEFAULT_KAPPA2;
  dtmax = 0.0;
  temp_init = DEFAULT_TEMP;
  heat_scheme = EXPLICIT;
  embed_max = DEFAULT_EMBED_MAX;
  rho_lo = DEFAULT_RHO_LO;
  rho_hi = DEFAULT_RHO_HI;
  tear_erode = false;
  remove_outside = false;
  energy_tol = DEFAULT_ENERGY_TOL;
  motionbit = groupbit;
  int iarg = 5;
  while (iarg < narg) parse_keyword(narg, arg, iarg);

  if (domain->dimension != 2)
    error->all(FLERR, "Fix axisph requires dimension 2 (x = r, y = z), this is dimension {}",
               domain->dimension);
  if (axisym && domain->xperiodic)
    error->all(FLERR, "Fix axisph axisymmetric: x is the radius and cannot be periodic");
  if (domain->triclinic)
    error->all(FLERR, "Fix axisph requires an orthogonal box, this box is triclinic");
  for (int dim = 0; dim < 2; dim++)
    for (int side = 0; side < 2; side++)
      if (domain->boundary[dim][side] >= 2)
        error->all(FLERR, "Fix axisph requires fixed (f) or periodic (p) boundaries in x and y; "
                   "the {} boundary of {} is shrink-wrapped", side ? "upper" : "lower",
                   dim ? "y" : "x");

  time_integrate = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = 0;
  comm_forward = NFORWARD;
  comm_reverse = 2;
  peratom_flag = 1;
  size_peratom_cols = NPERATOM;
  peratom_freq = 1;
  FixAxisph::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  tau1 = tau2 = 0.0;
  rate_max = 0.0;
  embedded = 0.0;
  heat_viscous = heat_sliding = 0.0;
  tau_contact = eroded = torn = 0.0;
  for (double &r : removed) r = 0.0;
  // atoms leaving the box (outside remove) are removed at a reneighbouring step
  force_reneighbor = 1;
  next_reneighbor = -1;
  resumed = has_step = false;
  natoms_restart = 0;
  checksum_due = false;
  checksum_file = 0;
  energy0 = work_other = kinetic_max = energy_scale = drift = 0.0;
  kinetic_kick = kick_heat = kick_work = 0.0;
  drift_step = kinetic_kick_step = -1;
  energies_step = -1;
  dt_set = speed_start = 0.0;
  idx_rho = idx_temp = idx_szz = idx_srr = idx_szr = idx_epsp = idx_epsdotp = -1;
  idx_contact = idx_estore = idx_rhostart = idx_valpha = idx_vdiv = idx_qvisc = idx_qart = -1;
}

/* ----------------------------------------------------------------------
   one optional keyword of the fix command at arg[iarg]; advances iarg
------------------------------------------------------------------------- */

void FixAxisph::parse_keyword(int narg, char **arg, int &iarg)
{
  const std::string key = arg[iarg];
  auto word = [&](int k) -> std::string {
    if (iarg + k >= narg) utils::missing_cmd_args(FLERR, "fix axisph " + key, error);
    return arg[iarg + k];
  };
  auto value = [&](int k) { return utils::numeric(FLERR, word(k), false, lmp); };

  if (key == "kappa1" || key == "kappa2") {
    const double kappa = value(1);
    if (!(kappa > 0.0 && kappa <= 1.0))
      error->all(FLERR, "Fix axisph: {} must be in (0,1], got {}", key, kappa);
    (key == "kappa1" ? kappa1 : kappa2) = kappa;
    iarg += 2;
  } else if (key == "dtmax") {
    dtmax = value(1);
    if (!(dtmax >= 0.0) || !std::isfinite(dtmax))
      error->all(FLERR, "Fix axisph: dtmax must be >= 0, got {}", dtmax);
    iarg += 2;
  } else if (key == "temp") {
    temp_init = value(1);
    if (!(temp_init > 0.0) || !std::isfinite(temp_init))
      error->all(FLERR, "Fix axisph: temp must be > 0 K, got {}", temp_init);
    iarg += 2;
  } else if (key == "motion") {
    const std::string name = word(1);
    if (name == "none") {
      motionbit = 0;
    } else {
      const int igroup_motion = group->find(name);
      if (igroup_motion < 0) error->all(FLERR, "Fix axisph: motion group {} does not exist", name);
      motionbit = group->bitmask[igroup_motion];
    }
    iarg += 2;
  } else if (key == "embed") {
    embed_max = value(1);
    if (!(embed_max > 0.5 && embed_max <= 1.0))
      error->all(FLERR, "Fix axisph: embed must be in (0.5,1], got {}", embed_max);
    iarg += 2;
  } else if (key == "heat") {
    const std::string name = word(1);
    if (name == "explicit")
      heat_scheme = EXPLICIT;
    else if (name == "subcycle")
      heat_scheme = SUBCYCLE;
    else if (name == "rkl2")
      heat_scheme = RKL2;
    else
      error->all(FLERR, "Fix axisph: heat must be explicit, subcycle or rkl2, got {}", name);
    iarg += 2;
  } else if (key == "energy") {
    energy_tol = value(1);
    if (!(energy_tol >= 0.0) || !std::isfinite(energy_tol))
      error->all(FLERR, "Fix axisph: energy tolerance must be >= 0 (0: no check), got {}",
                 energy_tol);
    iarg += 2;
  } else if (key == "rhoratio") {
    rho_lo = value(1);
    rho_hi = value(2);
    if (!(rho_lo > 0.0 && rho_lo < 1.0 && rho_hi > 1.0))
      error->all(FLERR, "Fix axisph: rhoratio needs 0 < lo < 1 < hi, got {} {}", rho_lo, rho_hi);
    iarg += 3;
  } else if (key == "torn") {
    const std::string name = word(1);
    if (name != "erode" && name != "stop")
      error->all(FLERR, "Fix axisph: torn must be erode or stop, got {}", name);
    tear_erode = (name == "erode");
    iarg += 2;
  } else if (key == "outside") {
    const std::string name = word(1);
    if (name != "remove" && name != "stop")
      error->all(FLERR, "Fix axisph: outside must be remove or stop, got {}", name);
    remove_outside = (name == "remove");
    iarg += 2;
  } else {
    error->all(FLERR, "Unknown fix axisph keyword: {}", key);
  }
}

/* ---------------------------------------------------------------------- */

FixAxisph::~FixAxisph()
{
  // the state stays with the atoms (fix ID_STATE): a fix axisph of the same ID defined
  // again continues with it
  if (modify->nfix) atom->delete_callback(id, Atom::GROW);
  delete[] id_state;
  memory->destroy(peratom);
  memory->destroy(strain);
  memory->destroy(terms);
  memory->destroy(fpair);
  memory->destroy(fdamp);
  memory->destroy(wtilde);
  memory->destroy(wbody);
  memory->destroy(fswitch);
}

/* ----------------------------------------------------------------------
   restart record: the heat put in by the viscosity and the contact sliding so
   far (a resumed run continues the totals), the geometry and spacing (checked
   on reading) and a checksum of the per-atom state, whose halves are stored
   as two doubles (exact below 2^53)
------------------------------------------------------------------------- */

void FixAxisph::write_restart(FILE *fp)
{
  const uint64_t sum = state_checksum();
  if (comm->me != 0) return;
  const double list[NRESTART] = {RESTART_TAG, heat_viscous, heat_sliding,
                                 static_cast<double>(axisym), dx,
                                 static_cast<double>(sum >> 32),
                                 static_cast<double>(sum & 0xffffffffu),
                                 static_cast<double>(has_step), current_time()};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), NRESTART, fp);
}

void FixAxisph::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  if (list[0] != RESTART_TAG && list[0] != RESTART_TAG_NO_TIME)
    error->all(FLERR, "Fix axisph: the restart file was written by an older version of "
               "fix axisph, whose per-atom state has other values; start the run again");
  const int file_axisym = static_cast<int>(list[3]);
  if (file_axisym != axisym || fabs(list[4] - dx) > 1e-9 * dx)
    error->all(FLERR, "Fix axisph: the restart file was written with geometry {} and spacing "
               "{}; this fix has geometry {} and spacing {}: masses and areas would not match",
               file_axisym ? "axisymmetric" : "planar", list[4],
               axisym ? "axisymmetric" : "planar", dx);
  heat_viscous = list[1];
  heat_sliding = list[2];
  resumed = true;
  natoms_restart = atom->natoms;
  has_step = list[7] != 0.0;
  // the simulated time: LAMMPS's restart header keeps the time of the last change of the
  // step, not of the step written, when the step stayed the same since
  if (list[0] == RESTART_TAG) {
    update->atime = list[8];
    update->atimestep = update->ntimestep;
  }
  checksum_file = (static_cast<uint64_t>(list[5]) << 32) | static_cast<uint64_t>(list[6]);
  checksum_due = true;
  if (idx_rho >= 0) check_restart_state();
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix axisph: heat of viscosity and sliding restored from the restart "
                        "file\n");
}

/* ---------------------------------------------------------------------- */

bool FixAxisph::resumed_run() const
{
  return resumed && atom->natoms == natoms_restart;
}

/* ----------------------------------------------------------------------
   order-independent checksum of the per-atom state and masses: the XOR over
   the atoms of a hash of each atom's tag and the bit patterns of its values,
   so that a restart file read on any number of ranks gives the same number
------------------------------------------------------------------------- */

static uint64_t mix(uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

static uint64_t bits(double value)
{
  uint64_t out;
  memcpy(&out, &value, sizeof(out));
  return out;
}

uint64_t FixAxisph::state_checksum() const
{
  // every property of the state, by its name (the order of STATE_NAMES)
  int index[NSTATE];
  for (int m = 0; m < NSTATE; m++) {
    int flag, cols;
    index[m] = atom->find_custom(STATE_NAMES[m], flag, cols);
  }
  uint64_t mine = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    uint64_t h = mix(static_cast<uint64_t>(atom->tag[i]));
    for (int m : index) h = mix(h ^ bits(custom(m)[i]));
    mine ^= mix(h ^ bits(atom->rmass[i]));
  }
  uint64_t all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_BXOR, world);
  return all;
}

/* ----------------------------------------------------------------------
   the state read back from a restart file against the checksum written with
   it: a damaged file (or atoms created or deleted between read_restart and
   this fix) stops here rather than running from a wrong state
------------------------------------------------------------------------- */

void FixAxisph::check_restart_state()
{
  checksum_due = false;
  const uint64_t now = state_checksum();
  if (now != checksum_file)
    error->all(FLERR, "Fix axisph: the per-atom state read from the restart file does not "
               "match the checksum written with it (checksum {:016x}, file {:016x}): the file "
               "is damaged, or atoms were created or deleted between read_restart and this "
               "fix", now, checksum_file);
}

/* ---------------------------------------------------------------------- */

int FixAxisph::setmask()
{
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_EXCHANGE | PRE_FORCE | FINAL_INTEGRATE |
      END_OF_STEP;
}

/* ----------------------------------------------------------------------
   create the per-atom state; a fix of the same ID defined after read_restart
   gets the values back from the restart file.  A fix property/atom with the
   ID <id>_STATE defined before read_data (to read the section write_data
   wrote) is adopted instead of creating a new one.
------------------------------------------------------------------------- */

void FixAxisph::post_constructor()
{
  if (modify->get_fix_by_style("^axisph$").size() > 1)
    error->all(FLERR, "Only one fix axisph may be defined");

  // masses are per atom (rmass); a per-type mass of 1 for types without one
  // lets read_data accept the Masses section that write_data writes

  if (atom->mass)
    for (int itype = 1; itype <= atom->ntypes; itype++)
      if (!atom->mass_setflag[itype]) atom->set_mass(FLERR, itype, 1.0);

  id_state = utils::strdup(std::string(id) + "_STATE");
  Fix *existing = modify->get_fix_by_id(id_state);
  if (existing) {
    if (strcmp(existing->style, "property/atom") != 0)
      error->all(FLERR, "Fix axisph: fix {} exists and is not a fix property/atom", id_state);
    if (!atom->rmass_flag)
      error->all(FLERR, "Fix axisph: fix {} must define rmass", id_state);
    if (existing->comm_border == 0)
      error->all(FLERR, "Fix axisph: fix {} must be defined with 'ghost yes'", id_state);
    find_state();
    if (checksum_due) check_restart_state();
    return;
  }

  std::string cmd = fmt::format("{} all property/atom", id_state);
  for (const char *name : STATE_NAMES) {
    int flag, cols;
    if (atom->find_custom(name, flag, cols) >= 0) {
      for (auto *other : modify->get_fix_by_style("^property/atom$"))
        if (utils::strmatch(other->id, "_STATE$"))
          error->all(FLERR, "Fix axisph: the atoms carry the state of an earlier fix axisph "
                     "(fix {}); define fix axisph with ID {} to continue with it, or unfix {} "
                     "first", other->id, std::string(other->id).substr(0, strlen(other->id) - 6),
                     other->id);
      error->all(FLERR, "Fix axisph: per-atom property d_{} already exists", name);
    }
    cmd += fmt::format(" d_{}", name);
  }
  if (!atom->rmass_flag) cmd += " rmass";
  cmd += " ghost yes";
  modify->add_fix(cmd);
  find_state();
  if (checksum_due) check_restart_state();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::find_state()
{
  int *idx[] = {&idx_rho,     &idx_temp,    &idx_szz,    &idx_srr,      &idx_szr,
                &idx_epsp,    &idx_epsdotp, &idx_contact, &idx_estore,  &idx_rhostart,
                &idx_valpha,  &idx_vdiv,    &idx_qvisc,   &idx_qart};
  static_assert(sizeof(idx) / sizeof(idx[0]) == NSTATE, "an index for every state name");
  int flag, cols;
  for (int m = 0; m < NSTATE; m++) {
    *idx[m] = atom->find_custom(STATE_NAMES[m], flag, cols);
    if (*idx[m] < 0 || flag != 1 || cols != 0)
      error->all(FLERR, "Fix axisph: per-atom property d_{} is missing", STATE_NAMES[m]);
  }
}

double *FixAxisph::custom(int index) const
{
  return atom->dvector[index];
}

/* ----------------------------------------------------------------------
   pair axisph, initialised before the fixes, has attached its materials,
   conduction operator and smoothing length
------------------------------------------------------------------------- */

void FixAxisph::init()
{
  if (update->whichflag == 2)
    error->all(FLERR, "Fix axisph does not support minimize: an SPH body has no potential "
               "energy to minimise; use run (the state starts at zero pressure)");
  // a run measures its kinetic energy from the velocities as they are until its first
  // kick (a velocity command may have set them since the last one)
  kinetic_kick_step = -1;
  if (!force->pair_match("axisph", 1) || !mat)
    error->all(FLERR, "Fix axisph requires pair_style axisph");
  if (group->count(igroup) != atom->natoms)
    error->all(FLERR, "Fix axisph: its group {} has {} of the {} atoms; pair_style axisph "
               "acts on every atom, so the group must be all (use the motion keyword to hold "
               "atoms)", group->names[igroup], group->count(igroup), atom->natoms);
  if (!modify->get_fix_by_id(id_state))
    error->all(FLERR, "Fix axisph: internal fix {} was deleted", id_state);
  find_state();
  check_units();
  check_integrators();
  check_positions();
  init_state();
  check_input_state();
}

void FixAxisph::attach(const std::vector<Material> *materials, Axisph::Conduction *cond,
                       double smoothing_length, bool damped_contact)
{
  mat = materials;
  conduction = cond;
  h = smoothing_length;
  mech = (*mat)[1].mechanical();
  damped = false;
  if (damped_contact) request_damping();
}

// a contact damped from now on: the step arrays grow again, with the damping forces
void FixAxisph::request_damping()
{
  if (!damped) nmax_step = 0;
  damped = true;
}

/* ----------------------------------------------------------------------
   the integration and the material models take F = m a and energies in
   the units of the pair coefficients: no conversion factors
------------------------------------------------------------------------- */

void FixAxisph::check_units()
{
  if (force->ftm2v != 1.0 || force->mvv2e != 1.0)
    error->all(FLERR, "Fix axisph requires a units style without force or energy conversion "
               "factors (si, cgs, micro, nano), got units {}", update->unit_style);
}

/* ----------------------------------------------------------------------
   a second time integrator on atoms this fix moves would move them twice;
   fix deform moves them (remap x) or changes their velocities (remap v)
   outside the integration, whose densities and strain rates follow the
   atoms' own motion: a box compressed by 10 % left a lattice stress-free
------------------------------------------------------------------------- */

void FixAxisph::check_integrators()
{
  for (auto *other : modify->get_fix_by_style("^deform"))
    error->all(FLERR, "Fix axisph does not support fix {} ({}): the density and the strain "
               "rates follow the atoms' own motion, which a deforming box bypasses; give the "
               "bodies their velocities instead in a box that holds them", other->id,
               other->style);
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (auto *other : modify->get_fix_list()) {
    if (other == this || !other->time_integrate) continue;
    int mine = 0;
    for (int i = 0; i < nlocal; i++)
      if ((mask[i] & motionbit) && (mask[i] & other->groupbit)) mine = 1;
    int any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR, "Fix axisph integrates the atoms of its motion group, and fix {} ({}) "
                 "integrates some of them too; exclude them with the motion keyword", other->id,
                 other->style);
  }
}

/* ----------------------------------------------------------------------
   give atoms created since the last run their reference state: the default
   temperature, the density of zero pressure at their temperature (thermal
   expansion, MODEL.md section 6) and the constant mass rho S (times r in
   axisymmetric mode, paper section 1); the density is marked as assigned,
   so that the first run that advances time can set it again from the
   temperatures of its start (start_state)
------------------------------------------------------------------------- */

void FixAxisph::init_state()
{
  double *rho = density();
  double *temp = temperature();
  double *rhostart = custom(idx_rhostart);
  double *rmass = atom->rmass;
  double **x = atom->x;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double area = dx * dx;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const Material &m = (*mat)[type[i]];
    if (temp[i] == 0.0) temp[i] = temp_init;
    if (rho[i] == 0.0) rho[i] = rhostart[i] = m.zero_pressure_density(temp[i]);
    if (rmass[i] == 0.0) rmass[i] = rho[i] * area * (axisym ? x[i][0] : 1.0);
  }
}

/* ----------------------------------------------------------------------
   at the setup of a run: atoms whose density (and mass) the fix assigned and
   nothing has changed since get the zero-pressure density of their present
   temperature, so that a deck may set temperatures after commands that
   initialise LAMMPS (balance, run 0); a run that advances time fixes them
------------------------------------------------------------------------- */

void FixAxisph::start_state()
{
  double *rho = density();
  double *temp = temperature();
  double *rhostart = custom(idx_rhostart);
  double *rmass = atom->rmass;
  double **x = atom->x;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double area = dx * dx;
  const bool advancing = update->nsteps > 0;

  for (int i = 0; i < nlocal; i++) {
    if (!(rhostart[i] > 0.0)) continue;
    if (rho[i] == rhostart[i]) {
      const double rw = axisym ? x[i][0] : 1.0;
      const double start = (*mat)[type[i]].zero_pressure_density(temp[i]);
      if (rmass[i] == rho[i] * area * rw) rmass[i] = start * area * rw;
      rho[i] = start;
    }
    rhostart[i] = advancing ? 0.0 : rho[i];
  }
}

/* ---------------------------------------------------------------------- */

void FixAxisph::check_positions()
{
  if (!axisym) return;
  double **x = atom->x;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int bad = 0;
  tagint badtag = 0;
  double badx = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (!(x[i][0] > 0.0)) {
      bad = 1;
      badtag = tag[i];
      badx = x[i][0];
      break;
    }
  if (bad) error->one(FLERR, "Fix axisph axisymmetric: atom {} has r = x = {} (must be > 0)", badtag, badx);
}

/* ----------------------------------------------------------------------
   values given with set or read from a file, checked before every run: a
   finite positive temperature and density, a finite non-negative plastic
   strain, finite stresses; a note for atoms that start without strength
------------------------------------------------------------------------- */

void FixAxisph::check_input_state()
{
  const double *rho = density(), *temp = temperature(), *epsp = plastic_strain();
  const double *stress[3] = {stress_zz(), stress_rr(), stress_zr()};
  static const char *const names[3] = {"d_szz", "d_srr", "d_szr"};
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  int soft = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!std::isfinite(temp[i]) || !(temp[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has d_temp = {} (must be finite and > 0)", tag[i],
                 temp[i]);
    if (!std::isfinite(rho[i]) || !(rho[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has d_rho = {} (must be finite and > 0)", tag[i],
                 rho[i]);
    if (!std::isfinite(epsp[i]) || !(epsp[i] >= 0.0))
      error->one(FLERR, "Fix axisph: atom {} has d_epsp = {} (must be finite and >= 0)", tag[i],
                 epsp[i]);
    if (!std::isfinite(atom->rmass[i]) || !(atom->rmass[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has mass {} (must be finite and > 0)", tag[i],
                 atom->rmass[i]);
    const Material &m = (*mat)[type[i]];
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(stress[k][i]) || (mech && fabs(stress[k][i]) > m.modulus()))
        error->one(FLERR, "Fix axisph: atom {} has {} = {} (must be finite and below the "
                   "modulus K + 4 mu / 3 = {} of its material)", tag[i], names[k], stress[k][i],
                   m.modulus());
    if (mech && m.strength && m.strength->plastic() && m.strength->yield(0.0, 0.0, temp[i]) <= 0.0)
      soft = std::max(soft, type[i]);
  }
  int worst = 0;
  MPI_Allreduce(&soft, &worst, 1, MPI_INT, MPI_MAX, world);
  if (worst && comm->me == 0)
    error->warning(FLERR, "Fix axisph: atoms of type {} start at a temperature where their "
                   "yield stress is 0 (at or above the melting point): they flow as a liquid",
                   worst);
}

/* ----------------------------------------------------------------------
   the Shepard sums W~ of the first evaluation of a run: about 1 inside a
   body whatever its shape, so a larger one means particles whose masses,
   densities or spacing disagree with the fix's spacing (duplicated atoms, an
   atom style's own masses, a wrong spacing); a sum is never below the
   particle's own term dx^2 W(0), and only reaches it when the particle has
   no neighbour in its kernel, so a largest sum at that floor means a spacing
   far below the particles' (or masses far too small for it)
------------------------------------------------------------------------- */

void FixAxisph::check_kernel_sums()
{
  struct {
    double value;
    int rank;
  } mine{0.0, comm->me}, top;
  int worst = -1;
  for (int i = 0; i < atom->nlocal; i++)
    if (wtilde[i] > mine.value) {
      mine.value = wtilde[i];
      worst = i;
    }
  MPI_Allreduce(&mine, &top, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  tagint id = (comm->me == top.rank && worst >= 0) ? atom->tag[worst] : 0;
  MPI_Bcast(&id, 1, MPI_LMP_TAGINT, top.rank, world);
  if (top.value > SHEPARD_MAX)
    error->all(FLERR, "Fix axisph: atom {} has the Shepard sum {:.4g} (about 1 inside a body): "
               "the particles' masses or densities do not match the spacing {} of fix axisph "
               "(duplicated or overlapping atoms, masses of the atom style or of set?)",
               id, top.value, dx);
  Axisph::CubicSpline2D kernel;
  kernel.set(h);
  const double own = dx * dx * kernel.norm;
  if (atom->natoms > 1 && top.value < 1.01 * own)
    error->all(FLERR, "Fix axisph: the largest Shepard sum is {:.4g}, that of a particle without "
               "neighbours: the spacing {} of fix axisph does not match the particles' spacing",
               top.value, dx);
}

/* ----------------------------------------------------------------------
   the largest sound speed of the atoms (0 in a heat-only scene)
------------------------------------------------------------------------- */

double FixAxisph::sound_speed_max() const
{
  double c = 0.0;
  if (mech)
    for (int i = 0; i < atom->nlocal; i++)
      c = std::max(c, (*mat)[atom->type[i]].sound_speed(density()[i], temperature()[i]));
  double all = 0.0;
  MPI_Allreduce(&c, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}

/* ----------------------------------------------------------------------
   the cause of a temperature that left the physical range, where it can be
   known: a time step set by another command, or the step factors
------------------------------------------------------------------------- */

std::string FixAxisph::temperature_cause(int i) const
{
  if (dt_set > 0.0 && update->dt != dt_set)
    return fmt::format("the time step {} is not the {} fix axisph set: another command "
                       "changed it (fix dt/reset?)", update->dt, dt_set);
  const Material &m = (*mat)[atom->type[i]];
  return fmt::format("the time step is too large for the material of type {} (cv {}, "
                     "conduction {}, reference temperature {}; kappa1 = {}, kappa2 = {})",
                     atom->type[i], m.cv, m.conductivity, m.tref, kappa1, kappa2);
}

/* ----------------------------------------------------------------------
   stop a run whose state left the physical range
------------------------------------------------------------------------- */

void FixAxisph::check_state()
{
  double *rho = density();
  double *temp = temperature();
  double *rmass = atom->rmass;
  double **x = atom->x;
  double **v = atom->v;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bigint step = update->ntimestep;
  const double now = update->atime + (step - update->atimestep) * update->dt;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(temp[i]) || temp[i] <= 0.0)
      error->one(FLERR, "Fix axisph: atom {} has temperature {} at step {} (t = {:.6g}): {}",
                 tag[i], temp[i], step, now, temperature_cause(i));
    if (!(rmass[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has mass {} (must be > 0)", tag[i], rmass[i]);
    const Material &m = (*mat)[type[i]];
    const double ratio = m.matrix_density(rho[i], temp[i]) / m.rho0;
    const bool low = ratio < rho_lo && !(tear_erode && rho[i] > 0.0);
    if (!std::isfinite(rho[i]) || (mech && (low || ratio > rho_hi)) || rho[i] <= 0.0)
      error->one(FLERR,
                 "Fix axisph: atom {} has density {} = {:.4g} rho0 at step {} (t = {:.6g}), outside "
                 "rhoratio [{}, {}]: {}",
                 tag[i], rho[i], ratio, step, now, rho_lo, rho_hi,
                 ratio < rho_lo ? (m.has_cutoff() ? "its matrix is stretched that far (lower kappa1)"
                                                 : "the material is torn apart (spall or a "
                                                   "stretched jet): without a tensile cutoff "
                                                   "(pmin of pair_coeff) it carries any tension; "
                                                   "torn erode lets it go on without stress")
                                : "it is compressed beyond the range (check the equation of "
                                  "state or lower kappa1)");
    if (!mech) continue;
    if (!std::isfinite(v[i][0]) || !std::isfinite(v[i][1]) || !std::isfinite(x[i][0]) ||
        !std::isfinite(x[i][1]))
      error->one(FLERR, "Fix axisph: atom {} has a non-finite position or velocity at step {} "
                 "(t = {:.6g}); lower kappa1 (now {})", tag[i], step, now, kappa1);
    if (axisym && x[i][0] <= 0.0)
      error->one(FLERR, "Fix axisph: atom {} crossed the axis (r = {}) at step {} (t = {:.6g})",
                 tag[i], x[i][0], step, now);
  }
}

/* ----------------------------------------------------------------------
   before the forces of a step: the step's rate arrays, and the ghost copies
   of the state and velocities (changed by the last step's kick and heating)
------------------------------------------------------------------------- */

void FixAxisph::setup_pre_force(int)
{
  start_state();
  grow_step_arrays();
  comm->forward_comm(this);
}

void FixAxisph::pre_force(int)
{
  grow_step_arrays();
  comm->forward_comm(this);
}

void FixAxisph::grow_step_arrays()
{
  if (atom->nmax <= nmax_step) return;
  nmax_step = atom->nmax;
  memory->grow(strain, nmax_step, NSTRAIN, "axisph:strain");
  memory->grow(terms, nmax_step, NTERMS, "axisph:terms");
  memory->grow(fpair, nmax_step, 2, "axisph:fpair");
  if (damped) memory->grow(fdamp, nmax_step, 2, "axisph:fdamp");
  memory->grow(wtilde, nmax_step, "axisph:wtilde");
  memory->grow(wbody, nmax_step, "axisph:wbody");
  memory->grow(fswitch, nmax_step, "axisph:switch");
}

/* ---------------------------------------------------------------------- */

void FixAxisph::setup(int)
{
  check_kernel_sums();
  dt_set = 0.0;
  if (mech) check_contact();
  // a run resumed from a restart file takes the step the file holds (its limits depend on
  // the rates of the step before), unless the file was written before any step was set
  for (int i = 0; i < atom->nlocal; i++) peratom[i][P_DTLIMIT] = peratom[i][P_DTKIND] = 0.0;
  if (!resumed || !has_step) update_timestep();
  check_dump_intervals();
  resumed = false;
  if (conduction && conduction->rate_step() == update->ntimestep) check_conduction_step();
  fill_peratom();

  speed_start = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    speed_start = std::max(speed_start, sqrt(atom->v[i][0] * atom->v[i][0] +
                                             atom->v[i][1] * atom->v[i][1]));
  MPI_Allreduce(MPI_IN_PLACE, &speed_start, 1, MPI_DOUBLE, MPI_MAX, world);
  speed_start = std::max(speed_start, 1.0e-3 * sound_speed_max());

  // the energy watchdog measures from here: the drift of kinetic plus internal (plus
  // contact) energy, less the work of other forces, against the largest kinetic energy,
  // the elastic energy stored at the start, or the heat that would even out the
  // temperatures, whichever is largest
  const Energies e = sum_energies();
  energy0 = e.total();
  work_other = drift = 0.0;
  for (double &r : removed) r = 0.0;
  kinetic_max = e.kinetic;
  double spread[2] = {0.0, 0.0}, all[2];
  const double *temp = temperature();
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      spread[0] += atom->rmass[i] * (*mat)[atom->type[i]].cv;
      spread[1] += atom->rmass[i] * (*mat)[atom->type[i]].cv * temp[i];
    }
  MPI_Allreduce(spread, all, 2, MPI_DOUBLE, MPI_SUM, world);
  const double tmean = (all[0] > 0.0) ? all[1] / all[0] : 0.0;
  const double *rho = density(), *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
  double local[2] = {0.0, 0.0}, scales[2];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const Material &m = (*mat)[atom->type[i]];
    local[0] += atom->rmass[i] * m.cv * fabs(temp[i] - tmean);
    const double cold = m.energy(rho[i], temp[i]) - m.cv * (temp[i] - m.tref);
    local[1] += atom->rmass[i] * (cold + m.elastic_energy({szz[i], srr[i], szr[i]}, rho[i]));
  }
  MPI_Allreduce(local, scales, 2, MPI_DOUBLE, MPI_SUM, world);
  energy_scale = std::max(scales[0], scales[1]) * (axisym ? TWO_PI : 1.0);
  // not below the round-off of the energy sums
  energy_scale = std::max(energy_scale, ENERGY_ROUNDOFF * (fabs(e.kinetic) + fabs(e.internal)));
}

/* ----------------------------------------------------------------------
   the state of step n+1 from the rates of step n (eqs. 1, 2, 9, 10): with
   the drift before and the kick after, the scheme is symplectic Euler (x and
   the state advance with v^n, v with the forces of the new state); the
   mechanics reads T^n, the conduction increment of the step is added after
------------------------------------------------------------------------- */

void FixAxisph::advance_state()
{
  const double dt = update->dt;
  double *rho = density(), *temp = temperature();
  double *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
  double *epsp = plastic_strain(), *epsdotp = plastic_rate();
  double *estore = custom(idx_estore);
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (conduction) {
    const auto scheme = static_cast<Axisph::Conduction::Scheme>(heat_scheme);
    conduction->step(scheme, dt, tau2, temp, groupbit, wtilde, rho, halo);
  }

  double nerode = 0.0, ntorn = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const Material &m = (*mat)[type[i]];
    if (mech && terms[i][T_ERODED] > 0.0) {
      // an eroded particle (too few neighbours of its body to measure its strain, or torn)
      // keeps its density; its deviatoric stress is released into heat
      const Axisph::Deviator s{szz[i], srr[i], szr[i]};
      temp[i] = m.heated(rho[i], temp[i], m.elastic_energy(s, rho[i]) / m.cv);
      szz[i] = srr[i] = szr[i] = 0.0;
      epsdotp[i] = 0.0;
      nerode += 1.0;
      if (terms[i][T_ERODED] > 1.0) ntorn += 1.0;
    } else if (mech) {
      Axisph::ParticleState p{rho[i],  temp[i],    {szz[i], srr[i], szr[i]},
                              epsp[i], epsdotp[i], estore[i]};
      const double *e = strain[i];
      m.advance(p, {e[E_ZZ], e[E_RR], e[E_TT], e[E_ZR], e[E_SPIN]}, dt);
      estore[i] = p.estore;
      rho[i] = p.rho;
      temp[i] = p.temp;
      szz[i] = p.s.zz;
      srr[i] = p.s.rr;
      szr[i] = p.s.zr;
      epsp[i] = p.epsp;
      epsdotp[i] = p.epsdotp;
    }
    if (conduction) temp[i] = m.heated(rho[i], temp[i], conduction->increment()[i]);
  }
  MPI_Allreduce(&nerode, &eroded, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&ntorn, &torn, 1, MPI_DOUBLE, MPI_SUM, world);
  if (mech) comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   the kick v += dt f / m with the forces of the new state, and the heat of
   the viscosity and the contact sliding; the work of the forces that other
   fixes add, f - (force of pair axisph), over the step, sum dt f v_mean.
   The positions moved with the velocities before the kick and the next
   drift takes those after it, so the velocity at the positions of this step
   is their mean v_mean (the leapfrog's velocity at the full step): the
   kinetic energy sum m v_mean^2 / 2 is the one that belongs to the state
   of the step; sum m v^2 / 2 of either velocity is off by O(dt). The heat
   and the work of other forces over the kick, taken with v_mean as well,
   belong half to the state of this step and half to that of the next
------------------------------------------------------------------------- */

void FixAxisph::final_integrate()
{
  if (!mech) return;
  const double dt = update->dt;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  double *rho = density(), *temp = temperature(), *qvisc = custom(idx_qvisc);
  double *qart = custom(idx_qart);
  const int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double scale = axisym ? TWO_PI : 1.0;

  const KickScales scale_of = kick_scales();
  const double damping = scale_of.damping;
  double local[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const Material &m = (*mat)[type[i]];
    const double *term = terms[i];
    const double viscous = dt * scale_of.viscous * term[T_VISCOUS];
    const double sliding = term[T_SLIDING] + damping * term[T_DAMPING];
    local[4] += rmass[i] * (viscous + dt * (sliding + term[T_ARTIFICIAL]));
    temp[i] = m.heated(rho[i], temp[i], (viscous + dt * (sliding + term[T_FLOW])) / m.cv);
    local[0] += rmass[i] * viscous;
    qvisc[i] += viscous;
    qart[i] += dt * term[T_ARTIFICIAL];
    local[1] += dt * rmass[i] * sliding;
    if (!(mask[i] & motionbit)) {
      // an atom another fix moves works on the others through the forces of this pair style
      local[2] -= dt * (fpair[i][0] * v[i][0] + fpair[i][1] * v[i][1]);
      continue;
    }
    const double vr = v[i][0], vz = v[i][1];
    const double dtfm = dt / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    // the pair style booked the work of the artificial stress with the velocities before
    // the kick; over the kick it is its force times their mean (kept, not heat)
    const double stored =
        0.5 * dtfm * dtfm * (term[T_ARTIFICIAL_FR] * f[i][0] + term[T_ARTIFICIAL_FZ] * f[i][1]);
    qart[i] -= stored;
    local[4] -= rmass[i] * stored;
    local[2] += 0.5 * dt * ((f[i][0] - fpair[i][0]) * (vr + v[i][0]) +
                            (f[i][1] - fpair[i][1]) * (vz + v[i][1]));
    const double ur = 0.5 * (vr + v[i][0]), uz = 0.5 * (vz + v[i][1]);
    local[3] += 0.5 * rmass[i] * (ur * ur + uz * uz);
  }
  double all[5];
  MPI_Allreduce(local, all, 5, MPI_DOUBLE, MPI_SUM, world);
  heat_viscous += scale * all[0];
  heat_sliding += scale * all[1];
  work_other += scale * all[2];
  kinetic_kick = scale * all[3];
  kick_heat = scale * all[4];
  kick_work = scale * all[2];
  kinetic_kick_step = update->ntimestep;
}

bool FixAxisph::kicked() const
{
  return kinetic_kick_step == update->ntimestep;
}

// the work of other forces up to the positions of this step
double FixAxisph::work_at_step() const
{
  return kicked() ? work_other - 0.5 * kick_work : work_other;
}

/* ----------------------------------------------------------------------
   the scales of the damping heat and of the viscous heat of the step. Pair
   axisph (and the damped walls) give each particle its dissipation from the
   velocities before the kick (never negative); the work of the damping and
   of the viscous forces over the kick, with the mean of the velocities
   before and after it, is what the kinetic energy loses, and its share of
   the given heat scales each particle's heat, so that the heat is that work
   exactly and no particle is cooled (0 if the forces did no negative work)
------------------------------------------------------------------------- */

FixAxisph::KickScales FixAxisph::kick_scales() const
{
  const double dt = update->dt;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double local[4] = {0.0, 0.0, 0.0, 0.0}, all[4];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *term = terms[i];
    const double kick = (mask[i] & motionbit) ? 0.5 * dt / rmass[i] : 0.0;
    local[0] += rmass[i] * term[T_VISCOUS];
    local[1] -= term[T_VISCOUS_FR] * (v[i][0] + kick * f[i][0]) +
        term[T_VISCOUS_FZ] * (v[i][1] + kick * f[i][1]);
    if (!damped) continue;
    local[2] += rmass[i] * term[T_DAMPING];
    for (int k = 0; k < 2; k++) local[3] -= fdamp[i][k] * (v[i][k] + kick * f[i][k]);
  }
  MPI_Allreduce(local, all, 4, MPI_DOUBLE, MPI_SUM, world);
  auto share = [](double given, double work) {
    return (given <= 0.0 || work <= 0.0) ? 0.0 : work / given;
  };
  return {share(all[2], all[3]), all[0] > 0.0 ? share(all[0], all[1]) : 1.0};
}

/* ---------------------------------------------------------------------- */

void FixAxisph::initial_integrate(int)
{
  if (!mech) return;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit & motionbit) {
      x[i][0] += dt * v[i][0];
      x[i][1] += dt * v[i][1];
    }
}

/* ---------------------------------------------------------------------- */

void FixAxisph::post_integrate()
{
  if (mech) check_box();
}

/* ----------------------------------------------------------------------
   an atom about to leave a non-periodic box would be lost without a trace
------------------------------------------------------------------------- */

// true if the position x lies beyond a fixed boundary of the box
bool FixAxisph::outside_box(const double *x) const
{
  for (int d = 0; d < 2; d++)
    if (!domain->periodicity[d] && (x[d] < domain->boxlo[d] || x[d] >= domain->boxhi[d]))
      return true;
  return false;
}

void FixAxisph::check_box()
{
  double **x = atom->x;
  double **v = atom->v;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int leaving = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!outside_box(x[i])) continue;
    // much faster than anything at the start and still among its neighbours: a particle
    // that blew up, not a fragment of a jet
    const double speed = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    const bool runaway = speed > RUNAWAY * std::max(speed_start, 1.0) &&
        wbody[i] >= Axisph::FEW_NEIGHBOURS;
    if (remove_outside && !runaway) {
      leaving = 1;
      continue;
    }
    error->one(FLERR,
                   "Fix axisph: atom {} left the box at step {} (t = {:.6g}): r = {:.6g}, "
                   "z = {:.6g}, v = ({:.6g}, {:.6g}); {}",
                   tag[i], update->ntimestep, current_time(), x[i][0], x[i][1], v[i][0], v[i][1],
                   runaway ? fmt::format("{:.3g} times the largest speed at the start: the "
                                         "run is unstable there (lower kappa1 = {})",
                                         speed / std::max(speed_start, 1.0), kappa1)
                           : std::string("a jet or a fragment leaves: enlarge the box, or "
                                         "remove such atoms (keyword outside remove)"));
  }
  if (!remove_outside) return;
  // the step's neighbour decision must be the same on all ranks
  int any = 0;
  MPI_Allreduce(&leaving, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) next_reneighbor = update->ntimestep;
}

/* ----------------------------------------------------------------------
   outside remove: at the reneighbouring step check_box asked for, LAMMPS's
   exchange drops the atoms outside a fixed boundary (thermo_modify lost
   ignore lets it); before it, what they carry is counted and kept in the
   energy balance
------------------------------------------------------------------------- */

void FixAxisph::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  next_reneighbor = -1;
  double **v = atom->v;
  double gone[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!outside_box(atom->x[i])) continue;
    const double mass = atom->rmass[i];
    const double ke = 0.5 * mass * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    gone[0] += 1.0;
    gone[1] += mass;
    gone[2] += ke;
    gone[3] += ke + mass * internal_energy(i);
  }
  double all[4];
  MPI_Allreduce(gone, all, 4, MPI_DOUBLE, MPI_SUM, world);
  if (all[0] == 0.0) return;
  const double scale = axisym ? TWO_PI : 1.0;
  removed[0] += all[0];
  for (int k = 1; k < 4; k++) removed[k] += scale * all[k];
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix axisph: {} atoms left the box at step {} (t = {:.6g}) and are "
                   "removed (LAMMPS drops them; without thermo_modify lost ignore it stops on "
                   "'Lost atoms')\n", static_cast<bigint>(all[0]), update->ntimestep,
                   current_time());
}

/* ----------------------------------------------------------------------
   an atom that passed into another body gets from that body nearly a full
   kernel sum (all but its own term w(0) S: 0.89 at h = 2 spacings); at an
   interface the other bodies give about one half. The part of the sum is
   measured against the atom's own total where that is a full sum or more
   (compressed), against a full sum (1) where it is less: a lone particle
   flung off a body onto another (a jet particle skimming over the plate)
   has little more than its own term from its body, so its share of its
   total is high although the other body fills only half its support
------------------------------------------------------------------------- */

void FixAxisph::check_contact()
{
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  struct {
    double value;
    int rank;
  } in{0.0, comm->me}, out{0.0, 0};
  tagint worst = 0;
  for (int i = 0; i < nlocal; i++) {
    const double share = (wtilde[i] - wbody[i]) / std::max(wtilde[i], 1.0);
    if (share > in.value) {
      in.value = share;
      worst = tag[i];
    }
  }
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  embedded = out.value;
  if (embedded <= embed_max) return;
  MPI_Bcast(&worst, 1, MPI_LMP_TAGINT, out.rank, world);
  const std::string cause = axis_convergence(worst);
  error->all(FLERR,
             "Fix axisph: atom {} is inside another body at step {} (t = {:.6g}): the other "
             "bodies give it {:.3g} of its kernel sum or of a full one, whichever is larger "
             "(embed limit {}; about 0.5 at an interface, 0.89 inside another body); {}",
             worst, update->ntimestep, current_time(), embedded, embed_max,
             cause.empty() ? fmt::format("the bodies pass through each other: the contact is "
                                         "too soft for this impact (raise the stiffness of "
                                         "pair_coeff I J contact) or the step too long (lower "
                                         "kappa1, now {})", kappa1)
                           : cause);
}

/* ----------------------------------------------------------------------
   why an atom got inside another body, if it lies next to the axis of an
   axisymmetric scene where rings converged: a ring that moves from r0 to r
   keeps its mass m ~ rho0 r0 D^2, so its area m / (rho r) in the (r, z)
   plane grows to about r0 / r spacings squared, more than the kernel
   support there can hold; empty if that is not the case
------------------------------------------------------------------------- */

std::string FixAxisph::axis_convergence(tagint worst)
{
  if (!axisym) return {};
  double **x = atom->x;
  const double *rho = density();
  const int nlocal = atom->nlocal;
  double where[2] = {0.0, 0.0}, found[2];
  for (int i = 0; i < nlocal; i++)
    if (atom->tag[i] == worst) {
      where[0] = x[i][0];
      where[1] = x[i][1];
    }
  MPI_Allreduce(where, found, 2, MPI_DOUBLE, MPI_SUM, world);
  const double support = 2.0 * h;
  if (found[0] >= support) return {};
  // the largest area, in spacings squared, of a particle within the support of the atom
  double area = 0.0;
  for (int k = 0; k < nlocal; k++) {
    if (!(atom->mask[k] & groupbit)) continue;
    const double dr = x[k][0] - found[0], dz = x[k][1] - found[1];
    if (dr * dr + dz * dz >= support * support || x[k][0] <= 0.0) continue;
    area = std::max(area, atom->rmass[k] / (rho[k] * x[k][0] * dx * dx));
  }
  MPI_Allreduce(MPI_IN_PLACE, &area, 1, MPI_DOUBLE, MPI_MAX, world);
  if (area < CONVERGED_AREA) return {};
  return fmt::format("it lies {:.3g} spacings from the axis, where rings have converged: a "
                     "particle within its support has the area m / (rho r) of {:.3g} "
                     "spacings squared (1 in a lattice), more than the (r, z) plane there "
                     "can hold; the bodies pass through each other on the axis (a stiffer "
                     "or damped penalty contact, pair_coeff I J contact stiffness 2 or "
                     "damping 0.1, keeps them apart longer)", found[0] / dx, area);
}

/* ---------------------------------------------------------------------- */

double FixAxisph::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ---------------------------------------------------------------------- */

void FixAxisph::end_of_step()
{
  check_state();
  check_energy(false);
  if (mech) check_contact();
  // a heat-only scene keeps its step: density and conductivity do not change
  if (mech) update_timestep();
  check_dump_intervals();
  if (conduction && conduction->rate_step() == update->ntimestep) check_conduction_step();
  fill_peratom();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::fill_peratom()
{
  energies_step = -1;
  const double *rho = density();
  const double *temp = temperature();
  const double *szz = stress_zz();
  const double *srr = stress_rr();
  const double *szr = stress_zr();
  const double *epsp = plastic_strain();
  const double *epsdotp = plastic_rate();
  const int *type = atom->type;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    const Material &m = (*mat)[type[i]];
    double *out = peratom[i];
    out[P_DTEMP] = conduction ? conduction->rate()[i] : 0.0;
    out[P_WTILDE] = wtilde[i];
    out[P_ENERGY] =
        m.total_energy({rho[i], temp[i], {szz[i], srr[i], szr[i]}, epsp[i], epsdotp[i],
                        custom(idx_estore)[i]});
    if (!mech) {
      // no stress in a heat-only scene
      out[P_PRESS] = out[P_SZZ] = out[P_SRR] = out[P_STT] = out[P_SZR] = out[P_VM] = 0.0;
      out[P_YIELD] = 0.0;
      continue;
    }
    const double p = m.pressure(rho[i], temp[i]);
    const Axisph::Deviator s{szz[i], srr[i], szr[i]};
    out[P_PRESS] = p;
    out[P_SZZ] = s.zz - p;
    out[P_SRR] = s.rr - p;
    out[P_STT] = -(s.zz + s.rr) - p;
    out[P_SZR] = s.zr;
    out[P_VM] = s.von_mises();
    out[P_YIELD] = m.yield({rho[i], temp[i], s, epsp[i], epsdotp[i]});
  }
}

/* ---------------------------------------------------------------------- */

void FixAxisph::grow_arrays(int nmax)
{
  memory->grow(peratom, nmax, NPERATOM, "fix_axisph:peratom");
  array_atom = peratom;
}

double FixAxisph::memory_usage()
{
  return (double) atom->nmax * NPERATOM * sizeof(double) +
      (double) nmax_step * (NSTRAIN + NTERMS + 5 + (damped ? 2 : 0)) * sizeof(double);
}

/* ----------------------------------------------------------------------
   the explicit conduction update T_i += dt sum_j a_ij (T_j - T_i) is
   unstable once dt sum_j a_ij > 2 for some atom (for the conservative form
   the largest eigenvalue is at least the largest diagonal entry); below 1 it
   also keeps a discrete maximum principle
------------------------------------------------------------------------- */

void FixAxisph::check_conduction_step()
{
  tagint tag;
  rate_max = conduction->largest_rate(tag);
  if (heat_scheme == RKL2) return;
  const double step =
      update->dt / (heat_scheme == SUBCYCLE ? Axisph::Conduction::subcycles(update->dt, tau2) : 1);
  const double number = step * rate_max;
  if (number <= 2.0) return;
  error->all(FLERR,
             "Fix axisph: unstable conduction step at atom {}, step {}: dt * (sum of its conduction "
             "weights) = {:.4g} > 2; lower kappa2 (now {}) below {:.4g} or dtmax",
             tag, update->ntimestep, number, kappa2, kappa2 * 2.0 / number);
}

/* ----------------------------------------------------------------------
   tau = min(tau_1, tau_2) of paper eq. 11, capped by dtmax
------------------------------------------------------------------------- */

// the limit dt of kind into limit = (its step, its kind) if it is the first or shorter
static void keep_shorter(double *limit, double dt, int kind)
{
  if (limit[1] == LIMIT_NONE || dt < limit[0]) {
    limit[0] = dt;
    limit[1] = kind;
  }
}

void FixAxisph::update_timestep()
{
  double *rho = density();
  const double *temp = temperature();
  double **v = atom->v;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double big = std::numeric_limits<double>::max();

  // tau_1 with the signal speed |v| + c plus that of the viscosity (eq. 11); the contacts
  // of an atom, sum_j k_ij (1/m_i + 1/m_j) = omega^2 (a bound of the squared frequency of
  // its contact springs), limit the step to 0.6 of the stability limit 2 / omega
  // each atom's own limit and its kind go to the per-atom array (the distribution of
  // the limits: which atoms set the step)
  double local[3] = {big, big, big};
  double **f = atom->f;
  const bool conduction_limits = !mech || heat_scheme == EXPLICIT;
  for (int i = 0; i < nlocal; i++) {
    double *limit = peratom[i] + P_DTLIMIT;
    limit[0] = 0.0;
    limit[1] = LIMIT_NONE;
    if (!(mask[i] & groupbit)) continue;
    const Material &m = (*mat)[type[i]];
    // a torn particle (torn erode) is in no pair: it flies freely and limits nothing
    if (tear_erode && m.stretched_below(rho[i], temp[i], rho_lo)) continue;
    // a particle alone (no neighbour of any body: its Shepard sum is about its own term)
    // flies freely, and the signal speed of its flight limits nothing
    const bool alone = wtilde[i] < Axisph::FEW_NEIGHBOURS;
    if (mech && !alone) {
      const double speed = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1]);
      const double signal = speed + m.sound_speed(rho[i], temp[i]) + terms[i][T_SIGNAL];
      local[0] = std::min(local[0], h / signal);
      keep_shorter(limit, kappa1 * h / signal, LIMIT_SIGNAL);
      // the force criterion (Monaghan 1992): a particle moves at most a small part of h
      // under its acceleration a within a step, dt <= (FORCE_STEP / kappa1) sqrt(h / a)
      const double accel = sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1]) / atom->rmass[i];
      if (accel > 0.0) {
        const double root = sqrt(h / accel);
        local[0] = std::min(local[0], FORCE_STEP / kappa1 * root);
        keep_shorter(limit, FORCE_STEP * root, LIMIT_FORCE);
      }
      const double omega2 = terms[i][T_CONTACT_STIFFNESS];
      if (omega2 > 0.0) {
        const double springs = CONTACT_STEP / sqrt(omega2);
        local[2] = std::min(local[2], springs);
        keep_shorter(limit, springs, LIMIT_CONTACT);
      }
    }
    if (conduction && m.conducts()) {
      const double diffusion = h * h * rho[i] * m.cv / m.conductivity;
      local[1] = std::min(local[1], diffusion);
      if (conduction_limits) keep_shorter(limit, kappa2 * diffusion, LIMIT_CONDUCTION);
    }
  }
  double all[3];
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_MIN, world);
  tau1 = (all[0] < big) ? kappa1 * all[0] : 0.0;
  tau2 = (all[1] < big) ? kappa2 * all[1] : 0.0;
  tau_contact = (all[2] < big) ? all[2] : 0.0;

  double dt = big;
  if (tau1 > 0.0) dt = std::min(dt, tau1);
  if (tau_contact > 0.0) dt = std::min(dt, tau_contact);
  // with conduction stages tau_2 does not limit the step, unless nothing else does
  const bool tau2_limits = (heat_scheme == EXPLICIT) ||
      (tau1 == 0.0 && dtmax == 0.0 && update->dt_default);
  if (tau2 > 0.0 && tau2_limits) dt = std::min(dt, tau2);
  if (dtmax > 0.0) dt = std::min(dt, dtmax);
  if (dt == big) {
    // keep a step set with the timestep command
    if (!update->dt_default) return;
    error->all(FLERR, "Fix axisph: no time step limit applies (no mechanics, no conduction); "
               "set dtmax or use the timestep command");
  }

  dt_set = dt;
  has_step = true;
  if (dt != update->dt) {
    update->update_time();
    update->dt = dt;
    update->dt_default = 0;
    if (force->pair) force->pair->reset_dt();
    for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
    // dumps written every/time reschedule their next step with the new dt
    output->reset_dt();
  }
}

/* ----------------------------------------------------------------------
   LAMMPS schedules a dump written every/time from the step: with an
   interval below the step it writes the dump at irregular steps and, once
   the step changes, can stop writing it; say so once for each such dump
------------------------------------------------------------------------- */

void FixAxisph::check_dump_intervals()
{
  for (int i = 0; i < output->ndump; i++) {
    const double every = output->every_time_dump[i];
    if (!output->mode_dump[i] || every <= 0.0 || every >= update->dt) continue;
    // the dump class is not among the headers of the LAMMPS wheel; the library names it
    char id[256] = "";
    lammps_id_name(lmp, "dump", i, id, sizeof(id));
    if (!short_dumps.insert(id).second) continue;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix axisph: dump {} is written every {:.6g} of simulated time, less "
                     "than the step {:.6g} at step {}: LAMMPS writes such a dump at "
                     "irregular steps and can stop writing it when the step changes; use "
                     "dump_modify every/time with an interval of at least the step, or a "
                     "dump every N steps",
                     id, every, update->dt, update->ntimestep);
  }
}

/* ---------------------------------------------------------------------- */

int FixAxisph::modify_param(int narg, char **arg)
{
  static const char *const keywords[] = {"kappa1", "kappa2", "dtmax", "temp", "motion",
                                         "embed", "heat", "energy", "rhoratio", "torn",
                                         "outside"};
  for (const char *key : keywords)
    if (strcmp(arg[0], key) == 0) {
      int iarg = 0;
      parse_keyword(narg, arg, iarg);
      return iarg;
    }
  return 0;
}

/* ----------------------------------------------------------------------
   global energies of the group; per radian masses are summed over 2 pi r:
   kinetic sum m v^2 / 2 (of the atoms this fix moves; after a kick of this
   run, with the mean velocity of that kick), internal sum m e with
   e = e_cold + C_V (T - T0) +
   the elastic energy of the deviator + cold work, the stored energy of the
   contacts, heat content sum m C_V T
------------------------------------------------------------------------- */

// the specific internal energy of atom i, with the work stored by the artificial stress
double FixAxisph::internal_energy(int i) const
{
  const Axisph::ParticleState p{density()[i],
                                temperature()[i],
                                {stress_zz()[i], stress_rr()[i], stress_zr()[i]},
                                plastic_strain()[i],
                                plastic_rate()[i],
                                custom(idx_estore)[i]};
  return (*mat)[atom->type[i]].total_energy(p) + custom(idx_qart)[i];
}

FixAxisph::Energies FixAxisph::sum_energies() const
{
  const double *temp = temperature();
  double *rmass = atom->rmass;
  double **v = atom->v;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool kick = kicked();
  double local[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if ((mask[i] & motionbit) && !kick)
      local[0] += 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    local[1] += rmass[i] * internal_energy(i);
    if (mech) local[2] += terms[i][T_CONTACT_ENERGY];
    local[3] += rmass[i] * (*mat)[type[i]].cv * temp[i];
  }
  double all[4];
  MPI_Allreduce(local, all, 4, MPI_DOUBLE, MPI_SUM, world);
  const double scale = axisym ? TWO_PI : 1.0;
  return {kick ? kinetic_kick : scale * all[0], scale * all[1] - (kick ? 0.5 * kick_heat : 0.0),
          scale * all[2], scale * all[3]};
}

/* ----------------------------------------------------------------------
   the energy watchdog, every ENERGY_EVERY steps (force: now): stop a run
   whose energy drift exceeds energy_tol of the reference
------------------------------------------------------------------------- */

void FixAxisph::check_energy(bool force_now)
{
  if (!force_now && update->ntimestep % ENERGY_EVERY) return;
  const Energies e = sum_energies();
  kinetic_max = std::max(kinetic_max, e.kinetic);
  drift = e.total() + removed[3] - energy0 - work_at_step();
  drift_step = update->ntimestep;
  const double reference = std::max(kinetic_max, energy_scale);
  if (energy_tol == 0.0 || !(reference > 0.0)) return;
  if (fabs(drift) <= energy_tol * reference && std::isfinite(drift)) return;
  error->all(FLERR,
             "Fix axisph: energy drift {:.4g} at step {} (t = {:.6g}) is {:.3g} % of the reference "
             "energy {:.4g} (largest kinetic, stored elastic or heat spread), above the tolerance "
             "{:.3g} % (keyword energy): the run is unstable or its step too large (kappa1 = {})",
             drift, update->ntimestep, current_time(), 100.0 * drift / reference, reference,
             100.0 * energy_tol, kappa1);
}

/* ----------------------------------------------------------------------
   every run reports its energy change
------------------------------------------------------------------------- */

void FixAxisph::post_run()
{
  check_energy(true);
  // the torn particles' share of the mass and of the kinetic energy
  double share[4] = {0.0, 0.0, 0.0, 0.0}, all[4];
  if (torn > 0.0) {
    double **v = atom->v;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit)) continue;
      const double m = atom->rmass[i];
      const double ke = 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
      const bool is_torn = terms[i][T_ERODED] > 1.0;
      share[0] += m;
      share[1] += is_torn ? m : 0.0;
      share[2] += ke;
      share[3] += is_torn ? ke : 0.0;
    }
  }
  MPI_Allreduce(share, all, 4, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const double reference = std::max(kinetic_max, energy_scale);
  utils::logmesg(lmp,
                 "Fix axisph energy: change {:.6g} less work of other forces {:.6g} = drift "
                 "{:.6g} ({:.4g} % of the reference energy {:.6g})\n",
                 drift + work_at_step(), work_at_step(), drift,
                 reference > 0.0 ? 100.0 * drift / reference : 0.0, reference);
  if (removed[0] > 0.0)
    utils::logmesg(lmp, "Fix axisph: {} atoms left the box in this run and were removed "
                   "(outside remove): mass {:.6g}, kinetic energy {:.6g}, total energy {:.6g} "
                   "({:.4g} % of the reference energy; in the balance above)\n",
                   static_cast<bigint>(removed[0]), removed[1], removed[2], removed[3],
                   reference > 0.0 ? 100.0 * removed[3] / reference : 0.0);
  if (torn > 0.0)
    utils::logmesg(lmp, "Fix axisph: {} particles torn at the end of the run (density below {} "
                   "rho0), free fragments without stress: {:.4g} % of the mass, {:.4g} % of the "
                   "kinetic energy\n", static_cast<bigint>(torn), rho_lo,
                   100.0 * all[1] / all[0], all[2] > 0.0 ? 100.0 * all[3] / all[2] : 0.0);
}

/* ----------------------------------------------------------------------
   1 dt, 2 tau_1, 3 tau_2 (0 where not active), 4 kinetic, 5 internal,
   6 total energy, 7 heat content sum m C_V T, 8 conduction stability number
   dt max_i sum_j |a_ij| (unstable above 2), 9 heat put in by the artificial
   viscosity and 10 by the contact force along interfaces since the fix was defined,
   11 conduction stages of the last step (0 with heat explicit), 12 largest share
   of an atom's kernel sum that comes from other bodies, 13 energy stored in
   contacts, 14 work of the forces of other fixes in this run, 15 energy drift
   of this run over its reference energy (see check_energy), 16 time step
   limit of the contact stiffness (0 without contact), 17 number of eroded particles
   (torn ones included), 18 number of torn particles
------------------------------------------------------------------------- */

double FixAxisph::compute_vector(int n)
{
  switch (n) {
    case V_DT:
      return update->dt;
    case V_TAU1:
      return tau1;
    case V_TAU2:
      return tau2;
    case V_CONDUCTION:
      return update->dt /
          (heat_scheme == SUBCYCLE ? Axisph::Conduction::subcycles(update->dt, tau2) : 1) *
          rate_max;
    case V_VISCOUS:
      return heat_viscous;
    case V_SLIDING:
      return heat_sliding;
    case V_STAGES:
      return conduction ? conduction->stages() : 0;
    case V_EMBED:
      return embedded;
    case V_WORK:
      return work_at_step();
    case V_DRIFT: {
      const double reference = std::max(kinetic_max, energy_scale);
      return reference > 0.0 ? drift / reference : 0.0;
    }
    case V_TAUC:
      return tau_contact;
    case V_ERODED:
      return eroded;
    case V_TORN:
      return torn;
    default:
      break;
  }
  if (energies_step != update->ntimestep || update->whichflag == 0) {
    energies_cached = sum_energies();
    energies_step = update->ntimestep;
  }
  const Energies &e = energies_cached;
  if (n == V_KINETIC) return e.kinetic;
  if (n == V_INTERNAL) return e.internal;
  if (n == V_CONTACT) return e.contact;
  if (n == V_TOTAL) return e.total();
  return e.heat;
}

/* ----------------------------------------------------------------------
   forward communication of the state and velocities (rho, T, S, v), or, in
   a heat-only scene, the temperature; the halo's exchanges otherwise
------------------------------------------------------------------------- */

int FixAxisph::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (halo.active()) return halo.pack_forward(n, list, buf);
  double *temp = temperature();
  if (!mech) {
    for (int i = 0; i < n; i++) buf[i] = temp[list[i]];
    return n;
  }
  double *rho = density(), *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
  double *touched = contact_state();
  double **v = atom->v;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    buf[m++] = rho[i];
    buf[m++] = temp[i];
    buf[m++] = szz[i];
    buf[m++] = srr[i];
    buf[m++] = szr[i];
    buf[m++] = v[i][0];
    buf[m++] = v[i][1];
    buf[m++] = touched[i];
    buf[m++] = fswitch[i];
  }
  return m;
}

void FixAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  if (halo.active()) {
    halo.unpack_forward(n, first, buf);
    return;
  }
  double *temp = temperature();
  if (!mech) {
    for (int i = 0; i < n; i++) temp[first + i] = buf[i];
    return;
  }
  double *rho = density(), *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
  double *touched = contact_state();
  double **v = atom->v;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    rho[i] = buf[m++];
    temp[i] = buf[m++];
    szz[i] = buf[m++];
    srr[i] = buf[m++];
    szr[i] = buf[m++];
    v[i][0] = buf[m++];
    v[i][1] = buf[m++];
    touched[i] = buf[m++];
    fswitch[i] = buf[m++];
  }
}

int FixAxisph::pack_reverse_comm(int n, int first, double *buf)
{
  return halo.pack_reverse(n, first, buf);
}

void FixAxisph::unpack_reverse_comm(int n, int *list, double *buf)
{
  halo.unpack_reverse(n, list, buf);
}
