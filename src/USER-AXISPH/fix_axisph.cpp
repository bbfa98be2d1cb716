/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Hub of the package: owns the per-atom SPH state (as custom per-atom
   properties of an internal fix property/atom), integrates it in time with
   the adaptive step of paper eq. 11, and keeps ghost copies current.
------------------------------------------------------------------------- */

#include "fix_axisph.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_axisph.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double TWO_PI = 6.28318530717958647692;
static constexpr double DEFAULT_KAPPA1 = 0.3;
static constexpr double DEFAULT_KAPPA2 = 0.1;
static constexpr double DEFAULT_TEMP = 293.15;

// per-atom custom properties of the state, in the order of the idx_* members
// columns of the per-atom output array
static constexpr int NPERATOM = 2;

static const char *const STATE_NAMES[] = {"rho", "temp", "szz", "srr", "szr", "epsp", "epsdotp"};

/* ---------------------------------------------------------------------- */

FixAxisph::FixAxisph(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), id_state(nullptr), peratom(nullptr)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix axisph", error);

  if (strcmp(arg[3], "axisymmetric") == 0)
    axisym = 1;
  else if (strcmp(arg[3], "planar") == 0)
    axisym = 0;
  else
    error->all(FLERR, "Fix axisph: geometry must be axisymmetric or planar, got {}", arg[3]);

  dx = utils::numeric(FLERR, arg[4], false, lmp);
  if (dx <= 0.0) error->all(FLERR, "Fix axisph: spacing must be > 0, got {}", arg[4]);

  kappa1 = DEFAULT_KAPPA1;
  kappa2 = DEFAULT_KAPPA2;
  dtmax = 0.0;
  temp_init = DEFAULT_TEMP;

  int iarg = 5;
  while (iarg < narg) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, std::string("fix axisph ") + arg[iarg], error);
    const std::string key = arg[iarg];
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (key == "kappa1") {
      if (value <= 0.0 || value > 1.0) error->all(FLERR, "Fix axisph: kappa1 must be in (0,1], got {}", value);
      kappa1 = value;
    } else if (key == "kappa2") {
      if (value <= 0.0 || value > 1.0) error->all(FLERR, "Fix axisph: kappa2 must be in (0,1], got {}", value);
      kappa2 = value;
    } else if (key == "dtmax") {
      if (value < 0.0) error->all(FLERR, "Fix axisph: dtmax must be >= 0, got {}", value);
      dtmax = value;
    } else if (key == "temp") {
      if (value <= 0.0) error->all(FLERR, "Fix axisph: temp must be > 0 K, got {}", value);
      temp_init = value;
    } else {
      error->all(FLERR, "Unknown fix axisph keyword: {}", key);
    }
    iarg += 2;
  }

  if (domain->dimension != 2)
    error->all(FLERR, "Fix axisph requires dimension 2 (x = r, y = z), this is dimension {}",
               domain->dimension);
  if (axisym && domain->xperiodic)
    error->all(FLERR, "Fix axisph axisymmetric: x is the radius and cannot be periodic");

  time_integrate = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
  comm_forward = 1;
  peratom_flag = 1;
  size_peratom_cols = NPERATOM;
  peratom_freq = 1;
  FixAxisph::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  tau1 = tau2 = 0.0;
  rate_max = 0.0;
  idx_rho = idx_temp = idx_szz = idx_srr = idx_szr = idx_epsp = idx_epsdotp = -1;
}

/* ---------------------------------------------------------------------- */

FixAxisph::~FixAxisph()
{
  if (modify->nfix) atom->delete_callback(id, Atom::GROW);
  if (id_state && modify->nfix) modify->delete_fix(id_state);
  delete[] id_state;
  memory->destroy(peratom);
}

/* ---------------------------------------------------------------------- */

int FixAxisph::setmask()
{
  return PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

/* ----------------------------------------------------------------------
   create the per-atom state; a fix of the same ID defined after read_restart
   gets the values back from the restart file
------------------------------------------------------------------------- */

void FixAxisph::post_constructor()
{
  if (modify->get_fix_by_style("^axisph$").size() > 1)
    error->all(FLERR, "Only one fix axisph may be defined");

  std::string cmd = fmt::format("{}_STATE all property/atom", id);
  for (const char *name : STATE_NAMES) {
    int flag, cols;
    if (atom->find_custom(name, flag, cols) >= 0)
      error->all(FLERR, "Fix axisph: per-atom property d_{} already exists", name);
    cmd += fmt::format(" d_{}", name);
  }
  if (!atom->rmass_flag) cmd += " rmass";
  cmd += " ghost yes";

  id_state = utils::strdup(std::string(id) + "_STATE");
  modify->add_fix(cmd);
  find_state();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::find_state()
{
  int *idx[] = {&idx_rho, &idx_temp, &idx_szz, &idx_srr, &idx_szr, &idx_epsp, &idx_epsdotp};
  int flag, cols;
  for (int m = 0; m < 7; m++) {
    *idx[m] = atom->find_custom(STATE_NAMES[m], flag, cols);
    if (*idx[m] < 0 || flag != 1 || cols != 0)
      error->all(FLERR, "Fix axisph: per-atom property d_{} is missing", STATE_NAMES[m]);
  }
}

double *FixAxisph::density() const
{
  return atom->dvector[idx_rho];
}

double *FixAxisph::temperature() const
{
  return atom->dvector[idx_temp];
}

/* ---------------------------------------------------------------------- */

void FixAxisph::init()
{
  pair = dynamic_cast<PairAxisph *>(force->pair_match("axisph", 1));
  if (!pair) error->all(FLERR, "Fix axisph requires pair_style axisph");
  if (!modify->get_fix_by_id(id_state))
    error->all(FLERR, "Fix axisph: internal fix {} was deleted", id_state);
  find_state();
  check_positions();
  init_state();
}

/* ----------------------------------------------------------------------
   give atoms created since the last run their reference state:
   density rho0 of their material, the default temperature, and the
   constant mass rho S (times r in axisymmetric mode, paper section 1)
------------------------------------------------------------------------- */

void FixAxisph::init_state()
{
  double *rho = density();
  double *temp = temperature();
  double *rmass = atom->rmass;
  double **x = atom->x;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double area = dx * dx;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const auto &mat = pair->material(type[i]);
    if (temp[i] == 0.0) temp[i] = temp_init;
    if (rho[i] == 0.0) rho[i] = mat.rho0;
    if (rmass[i] == 0.0) rmass[i] = rho[i] * area * (axisym ? x[i][0] : 1.0);
  }
  check_state();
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
   stop a run whose state left the physical range
------------------------------------------------------------------------- */

void FixAxisph::check_state()
{
  double *rho = density();
  double *temp = temperature();
  double *rmass = atom->rmass;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(temp[i]) || temp[i] <= 0.0)
      error->one(FLERR,
                 "Fix axisph: atom {} has temperature {} at step {} (t = {:.6g}); unstable "
                 "conduction step? lower kappa2 (now {})",
                 tag[i], temp[i], update->ntimestep, update->atime + (update->ntimestep - update->atimestep) * update->dt, kappa2);
    if (!std::isfinite(rho[i]) || rho[i] <= 0.0)
      error->one(FLERR, "Fix axisph: atom {} has density {} at step {}", tag[i], rho[i],
                 update->ntimestep);
    if (!(rmass[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has mass {} (must be > 0)", tag[i], rmass[i]);
  }
}

/* ---------------------------------------------------------------------- */

void FixAxisph::setup_pre_force(int)
{
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void FixAxisph::setup(int)
{
  update_timestep();
  check_conduction_step();
  fill_peratom();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::pre_force(int)
{
  comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   explicit update of the state with the rates of the pair style (eq. 9)
------------------------------------------------------------------------- */

void FixAxisph::final_integrate()
{
  const double dt = update->dt;
  double *temp = temperature();
  const double *dtemp = pair->temperature_rate();
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  if (pair->heat_active())
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) temp[i] += dt * dtemp[i];
}

/* ---------------------------------------------------------------------- */

void FixAxisph::end_of_step()
{
  check_state();
  update_timestep();
  if (pair->conduction_rate_step() == update->ntimestep) check_conduction_step();
  fill_peratom();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::fill_peratom()
{
  const double *dtemp = pair->temperature_rate();
  const double *wsum = pair->shepard_sum();
  const int nlocal = atom->nlocal;
  const bool heat = pair->heat_active();
  for (int i = 0; i < nlocal; i++) {
    peratom[i][0] = heat ? dtemp[i] : 0.0;
    peratom[i][1] = wsum[i];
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
  return (double) atom->nmax * NPERATOM * sizeof(double);
}

/* ----------------------------------------------------------------------
   the explicit conduction update T_i += dt sum_j a_ij (T_j - T_i) is
   unstable once dt sum_j a_ij > 2 for some atom (for the conservative form
   the largest eigenvalue is at least the largest diagonal entry); below 1 it
   also keeps a discrete maximum principle
------------------------------------------------------------------------- */

void FixAxisph::check_conduction_step()
{
  if (!pair->heat_active()) return;
  struct {
    double value;
    int rank;
  } in{pair->conduction_rate(), comm->me}, out{0.0, 0};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  rate_max = out.value;
  const double number = update->dt * rate_max;
  if (number <= 2.0) return;

  tagint tag = pair->conduction_rate_atom();
  MPI_Bcast(&tag, 1, MPI_LMP_TAGINT, out.rank, world);
  error->all(FLERR,
             "Fix axisph: unstable conduction step at atom {}, step {}: dt * (sum of its conduction "
             "weights) = {:.4g} > 2; lower kappa2 (now {}) below {:.4g} or dtmax",
             tag, update->ntimestep, number, kappa2, kappa2 * 2.0 / number);
}

/* ----------------------------------------------------------------------
   tau = min(tau_1, tau_2) of paper eq. 11, capped by dtmax
------------------------------------------------------------------------- */

void FixAxisph::update_timestep()
{
  const double h = pair->smoothing_length();
  double *rho = density();
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double big = std::numeric_limits<double>::max();

  double tau2_local = big;
  if (pair->heat_active()) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const auto &mat = pair->material(type[i]);
      if (mat.conduction.active())
        tau2_local = std::min(tau2_local, h * h * rho[i] * mat.cv / mat.conduction.lambda);
    }
  }
  double tau2_all;
  MPI_Allreduce(&tau2_local, &tau2_all, 1, MPI_DOUBLE, MPI_MIN, world);
  tau2 = (tau2_all < big) ? kappa2 * tau2_all : 0.0;
  tau1 = 0.0;

  double dt = big;
  if (tau2 > 0.0) dt = std::min(dt, tau2);
  if (dtmax > 0.0) dt = std::min(dt, dtmax);
  if (dt == big) {
    if (update->dt > 0.0) return;
    error->all(FLERR, "Fix axisph: no time step limit applies; set dtmax");
  }

  if (dt != update->dt) {
    update->update_time();
    update->dt = dt;
    update->dt_default = 0;
    if (force->pair) force->pair->reset_dt();
    for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  }
}

/* ---------------------------------------------------------------------- */

int FixAxisph::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "dtmax") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify axisph dtmax", error);
    const double value = utils::numeric(FLERR, arg[1], false, lmp);
    if (value < 0.0) error->all(FLERR, "Fix axisph: dtmax must be >= 0, got {}", value);
    dtmax = value;
    return 2;
  }
  return 0;
}

/* ----------------------------------------------------------------------
   global energies of the group; per radian masses are summed over 2 pi r
   ke = sum m v^2 / 2, ie = sum m e with e = C_V (T - T0), heat = sum m C_V T
------------------------------------------------------------------------- */

void FixAxisph::sum_energies(double &ke, double &ie, double &heat) const
{
  double *temp = temperature();
  double *rmass = atom->rmass;
  double **v = atom->v;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double local[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const auto &mat = pair->material(type[i]);
    local[0] += 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    local[1] += rmass[i] * mat.cv * (temp[i] - mat.tref);
    local[2] += rmass[i] * mat.cv * temp[i];
  }
  double all[3];
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double scale = axisym ? TWO_PI : 1.0;
  ke = scale * all[0];
  ie = scale * all[1];
  heat = scale * all[2];
}

/* ----------------------------------------------------------------------
   1 dt, 2 tau_1, 3 tau_2 (0 where not active), 4 kinetic, 5 internal,
   6 total energy, 7 heat content sum m C_V T, 8 conduction stability number
   dt max_i sum_j |a_ij| (unstable above 2)
------------------------------------------------------------------------- */

double FixAxisph::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 7) return update->dt * rate_max;
  if (n == 1) return tau1;
  if (n == 2) return tau2;
  double ke, ie, heat;
  sum_energies(ke, ie, heat);
  if (n == 3) return ke;
  if (n == 4) return ie;
  if (n == 5) return ke + ie;
  return heat;
}

/* ---------------------------------------------------------------------- */

int FixAxisph::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  double *temp = temperature();
  for (int i = 0; i < n; i++) buf[i] = temp[list[i]];
  return n;
}

void FixAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  double *temp = temperature();
  for (int i = 0; i < n; i++) temp[first + i] = buf[i];
}
