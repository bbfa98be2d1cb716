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
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair_axisph.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double TWO_PI = 6.28318530717958647692;
static constexpr double DEFAULT_KAPPA1 = 0.3;
static constexpr double DEFAULT_KAPPA2 = 0.1;
static constexpr double DEFAULT_TEMP = 293.15;
static constexpr double DEFAULT_RHO_LO = 0.5;
static constexpr double DEFAULT_RHO_HI = 2.0;
static constexpr double DEFAULT_EMBED_MAX = 0.85;

// per-atom custom properties of the state, in the order of the idx_* members
// values per atom of the forward communication with mechanics (rho, T, S, v)
static constexpr int NFORWARD = 7;

// columns of the per-atom output array
static constexpr int NPERATOM = 10;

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

  heat_scheme = EXPLICIT;
  embed_max = DEFAULT_EMBED_MAX;
  embedded = 0.0;
  rho_lo = DEFAULT_RHO_LO;
  rho_hi = DEFAULT_RHO_HI;
  motionbit = groupbit;

  int iarg = 5;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto value = [&](int k) {
      if (iarg + k >= narg) utils::missing_cmd_args(FLERR, "fix axisph " + key, error);
      return utils::numeric(FLERR, arg[iarg + k], false, lmp);
    };
    if (key == "kappa1" || key == "kappa2") {
      const double kappa = value(1);
      if (kappa <= 0.0 || kappa > 1.0)
        error->all(FLERR, "Fix axisph: {} must be in (0,1], got {}", key, kappa);
      (key == "kappa1" ? kappa1 : kappa2) = kappa;
      iarg += 2;
    } else if (key == "dtmax") {
      dtmax = value(1);
      if (dtmax < 0.0) error->all(FLERR, "Fix axisph: dtmax must be >= 0, got {}", dtmax);
      iarg += 2;
    } else if (key == "temp") {
      temp_init = value(1);
      if (temp_init <= 0.0) error->all(FLERR, "Fix axisph: temp must be > 0 K, got {}", temp_init);
      iarg += 2;
    } else if (key == "motion") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix axisph motion", error);
      if (strcmp(arg[iarg + 1], "none") == 0) {
        motionbit = 0;
      } else {
        const int igroup_motion = group->find(arg[iarg + 1]);
        if (igroup_motion < 0)
          error->all(FLERR, "Fix axisph: motion group {} does not exist", arg[iarg + 1]);
        motionbit = group->bitmask[igroup_motion];
      }
      iarg += 2;
    } else if (key == "embed") {
      embed_max = value(1);
      if (embed_max <= 0.5 || embed_max > 1.0)
        error->all(FLERR, "Fix axisph: embed must be in (0.5,1], got {}", embed_max);
      iarg += 2;
    } else if (key == "heat") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix axisph heat", error);
      if (strcmp(arg[iarg + 1], "explicit") == 0)
        heat_scheme = EXPLICIT;
      else if (strcmp(arg[iarg + 1], "subcycle") == 0)
        heat_scheme = SUBCYCLE;
      else if (strcmp(arg[iarg + 1], "rkl2") == 0)
        heat_scheme = RKL2;
      else
        error->all(FLERR, "Fix axisph: heat must be explicit, subcycle or rkl2, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "rhoratio") {
      rho_lo = value(1);
      rho_hi = value(2);
      if (rho_lo <= 0.0 || rho_lo >= 1.0 || rho_hi <= 1.0)
        error->all(FLERR, "Fix axisph: rhoratio needs 0 < lo < 1 < hi, got {} {}", rho_lo, rho_hi);
      iarg += 3;
    } else {
      error->all(FLERR, "Unknown fix axisph keyword: {}", key);
    }
  }

  if (domain->dimension != 2)
    error->all(FLERR, "Fix axisph requires dimension 2 (x = r, y = z), this is dimension {}",
               domain->dimension);
  if (axisym && domain->xperiodic)
    error->all(FLERR, "Fix axisph axisymmetric: x is the radius and cannot be periodic");

  time_integrate = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 12;
  global_freq = 1;
  extvector = 0;
  comm_forward = NFORWARD;
  peratom_flag = 1;
  size_peratom_cols = NPERATOM;
  peratom_freq = 1;
  FixAxisph::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  tau1 = tau2 = 0.0;
  rate_max = 0.0;
  nstages = 0;
  comm_temp_only = 0;
  heat_viscous = heat_sliding = 0.0;
  idx_rho = idx_temp = idx_szz = idx_srr = idx_szr = idx_epsp = idx_epsdotp = -1;
}

/* ---------------------------------------------------------------------- */

FixAxisph::~FixAxisph()
{
  if (modify->nfix) atom->delete_callback(id, Atom::GROW);
  if (id_state && modify->nfix && modify->get_fix_by_id(id_state)) modify->delete_fix(id_state);
  delete[] id_state;
  memory->destroy(peratom);
}

/* ----------------------------------------------------------------------
   the heat put in by the viscosity and the contact sliding so far goes into
   restart files, so that a resumed run continues the totals
------------------------------------------------------------------------- */

void FixAxisph::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[2] = {heat_viscous, heat_sliding};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 2, fp);
}

void FixAxisph::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  heat_viscous = list[0];
  heat_sliding = list[1];
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix axisph: heat of viscosity and sliding restored from the restart "
                        "file\n");
}

/* ---------------------------------------------------------------------- */

int FixAxisph::setmask()
{
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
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
    return;
  }

  std::string cmd = fmt::format("{} all property/atom", id_state);
  for (const char *name : STATE_NAMES) {
    int flag, cols;
    if (atom->find_custom(name, flag, cols) >= 0)
      error->all(FLERR, "Fix axisph: per-atom property d_{} already exists", name);
    cmd += fmt::format(" d_{}", name);
  }
  if (!atom->rmass_flag) cmd += " rmass";
  cmd += " ghost yes";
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

double *FixAxisph::stress_zz() const
{
  return atom->dvector[idx_szz];
}

double *FixAxisph::stress_rr() const
{
  return atom->dvector[idx_srr];
}

double *FixAxisph::stress_zr() const
{
  return atom->dvector[idx_szr];
}

double *FixAxisph::plastic_strain() const
{
  return atom->dvector[idx_epsp];
}

double *FixAxisph::plastic_rate() const
{
  return atom->dvector[idx_epsdotp];
}

/* ---------------------------------------------------------------------- */

void FixAxisph::init()
{
  pair = dynamic_cast<PairAxisph *>(force->pair_match("axisph", 1));
  if (!pair) error->all(FLERR, "Fix axisph requires pair_style axisph");
  if (!modify->get_fix_by_id(id_state))
    error->all(FLERR, "Fix axisph: internal fix {} was deleted", id_state);
  find_state();
  check_units();
  check_integrators();
  check_positions();
  init_state();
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
   a second time integrator on atoms this fix moves would move them twice
------------------------------------------------------------------------- */

void FixAxisph::check_integrators()
{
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
    if (rho[i] == 0.0) rho[i] = mat.zero_pressure_density(temp[i]);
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
  double **x = atom->x;
  double **v = atom->v;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool mech = pair->mechanics_active();
  const bigint step = update->ntimestep;
  const double now = update->atime + (step - update->atimestep) * update->dt;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(temp[i]) || temp[i] <= 0.0)
      error->one(FLERR,
                 "Fix axisph: atom {} has temperature {} at step {} (t = {:.6g}); the time step "
                 "is too large (kappa1 = {}, kappa2 = {})",
                 tag[i], temp[i], step, now, kappa1, kappa2);
    if (!(rmass[i] > 0.0))
      error->one(FLERR, "Fix axisph: atom {} has mass {} (must be > 0)", tag[i], rmass[i]);
    const auto &mat = pair->material(type[i]);
    const double ratio = mat.matrix_density(rho[i], temp[i]) / mat.rho0;
    if (!std::isfinite(rho[i]) || (mech && (ratio < rho_lo || ratio > rho_hi)) || rho[i] <= 0.0)
      error->one(FLERR,
                 "Fix axisph: atom {} has density {} = {:.4g} rho0 at step {} (t = {:.6g}), outside "
                 "rhoratio [{}, {}]: the run is unstable (lower kappa1 = {}) or over-compressed",
                 tag[i], rho[i], ratio, step, now, rho_lo, rho_hi, kappa1);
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

/* ---------------------------------------------------------------------- */

void FixAxisph::setup_pre_force(int)
{
  comm->forward_comm(this);
  pair->compute_rates();
}
/* ---------------------------------------------------------------------- */

void FixAxisph::setup(int)
{
  if (pair->mechanics_active()) check_contact();
  update_timestep();
  check_conduction_step();
  fill_peratom();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::pre_force(int)
{
  comm->forward_comm(this);
  pair->compute_rates();
  advance_state();
  if (pair->mechanics_active()) comm->forward_comm(this);
}
/* ----------------------------------------------------------------------
   explicit update of the state with the rates of the pair style (eq. 9)
------------------------------------------------------------------------- */

void FixAxisph::final_integrate()
{
  if (!pair->mechanics_active()) return;
  const double dt = update->dt;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *avheat = pair->viscous_heating();
  const double *slideheat = pair->sliding_heating();
  const int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double local[2] = {0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    add_heat(i, dt * (avheat[i] + slideheat[i]) / pair->material(type[i]).cv);
    local[0] += dt * atom->rmass[i] * avheat[i];
    local[1] += dt * atom->rmass[i] * slideheat[i];
    if (!(mask[i] & motionbit)) continue;
    const double dtfm = dt / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
  }
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  const double scale = axisym ? TWO_PI : 1.0;
  heat_viscous += scale * all[0];
  heat_sliding += scale * all[1];
}

/* ----------------------------------------------------------------------
   density, deviatoric stress and temperature from the rates of this step;
   with the drift before and the kick after, the scheme is symplectic Euler
   (x and the state advance with v^n, v with the forces of the new state)
------------------------------------------------------------------------- */

void FixAxisph::advance_state()
{
  const double dt = update->dt;
  const double *dtemp = pair->temperature_rate();
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool heat = pair->heat_active();
  const bool mech = pair->mechanics_active();

  if (heat && heat_scheme != EXPLICIT) {
    conduction_stages(mech);
    return;
  }
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (mech) update_mechanics(i, dt);
    if (heat) add_heat(i, dt * dtemp[i]);
  }
}

/* ----------------------------------------------------------------------
   a step whose conduction takes several stages of the conduction operator L
   with the pair weights of this step, so that tau_2 does not limit the step:
   - subcycle: n = ceil(dt / tau_2) explicit steps of dt / n
   - rkl2: the second-order Runge-Kutta-Legendre super time step (Meyer,
     Balsara, Aslam, J. Comput. Phys. 257, 2014) with s stages, s the
     smallest with dt <= dt_e (s^2 + s - 2) / 4, where dt_e = 1 / max_i
     sum_j |a_ij| is the Gershgorin bound of the explicit step
   The mechanics of the step (evaluated at T^n) adds its heating to the result.
------------------------------------------------------------------------- */

void FixAxisph::conduction_stages(bool mech)
{
  const double dt = update->dt;
  double *temp = temperature();
  const double *dtemp = pair->temperature_rate();
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  t0.resize(nlocal);
  l0.resize(nlocal);
  yprev.resize(nlocal);
  ycur.resize(nlocal);
  for (int i = 0; i < nlocal; i++) {
    t0[i] = temp[i];
    l0[i] = dtemp[i];
  }
  const double local = pair->conduction_rate();
  MPI_Allreduce(&local, &rate_max, 1, MPI_DOUBLE, MPI_MAX, world);

  // the conduction operator of the current ycur, into dtemp
  auto evaluate = [&]() {
    for (int i = 0; i < nlocal; i++) temp[i] = ycur[i];
    comm_temp_only = 1;
    comm->forward_comm(this, 1);
    comm_temp_only = 0;
    pair->conduction_stage();
  };

  if (heat_scheme == SUBCYCLE) {
    nstages = subcycles();
    const double h = dt / nstages;
    for (int i = 0; i < nlocal; i++)
      ycur[i] = t0[i] + ((mask[i] & groupbit) ? h * l0[i] : 0.0);
    for (int k = 1; k < nstages; k++) {
      evaluate();
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) ycur[i] += h * dtemp[i];
    }
    finish_stages(mech);
    return;
  }

  int s = static_cast<int>(ceil(sqrt(4.0 * dt * rate_max + 2.25) - 0.5));
  s = std::max(s, 2);
  nstages = s;

  auto b = [](int j) { return (j < 2) ? 1.0 / 3.0 : (j * j + j - 2.0) / (2.0 * j * (j + 1.0)); };
  const double w1 = 4.0 / (s * s + s - 2.0);

  // stage 1; yprev = Y_0 = T^n, ycur = Y_1
  for (int i = 0; i < nlocal; i++) {
    yprev[i] = t0[i];
    ycur[i] = t0[i] + ((mask[i] & groupbit) ? b(1) * w1 * dt * l0[i] : 0.0);
  }
  for (int j = 2; j <= s; j++) {
    evaluate();
    const double mu = (2.0 * j - 1.0) / j * b(j) / b(j - 1);
    const double nu = -(j - 1.0) / j * b(j) / b(j - 2);
    const double mubar = mu * w1;
    const double gbar = -(1.0 - b(j - 1)) * mubar;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double y = mu * ycur[i] + nu * yprev[i] + (1.0 - mu - nu) * t0[i] +
          mubar * dt * dtemp[i] + gbar * dt * l0[i];
      yprev[i] = ycur[i];
      ycur[i] = y;
    }
  }
  finish_stages(mech);
}

/* ----------------------------------------------------------------------
   the mechanics of the step reads T^n (and the stages used rho^n), then the
   conduction increment of the stages is added
------------------------------------------------------------------------- */

void FixAxisph::finish_stages(bool mech)
{
  double *temp = temperature();
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) temp[i] = t0[i];
  if (mech)
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) update_mechanics(i, update->dt);
  for (int i = 0; i < nlocal; i++) add_heat(i, ycur[i] - t0[i]);
}

/* ----------------------------------------------------------------------
   heat dq = C_V dT into atom i; in a cavitated atom it also expands the
   matrix (its cavitation density falls with T), which takes part of dq
------------------------------------------------------------------------- */

void FixAxisph::add_heat(int i, double dtemp)
{
  double &t = temperature()[i];
  const double rho = density()[i];
  const auto &mat = pair->material(atom->type[i]);
  if (rho < mat.cavitation_density(t))
    t = mat.temperature(rho, mat.energy(rho, t) + mat.cv * dtemp, t + dtemp);
  else
    t += dtemp;
}

/* ----------------------------------------------------------------------
   density, deviatoric stress (Jaumann rate, eq. 1), radial return to the
   yield surface (eq. 2) and mechanical heating (eq. 9) of atom i
------------------------------------------------------------------------- */

void FixAxisph::update_mechanics(int i, double dt)
{
  const auto &mat = pair->material(atom->type[i]);
  double &rho = density()[i];
  double &temp = temperature()[i];
  double &szz = stress_zz()[i];
  double &srr = stress_rr()[i];
  double &szr = stress_zr()[i];
  double &epsp = plastic_strain()[i];
  double &epsdotp = plastic_rate()[i];
  const double *e = pair->strain_rate()[i];
  const double ezz = e[0], err = e[1], ett = e[2], ezr = e[3], wzr = e[4];
  const double div = ezz + err + ett;
  const double mu = mat.shear;
  const double szz0 = szz, srr0 = srr, szr0 = szr;
  const double rho_cav = mat.cavitation_density(temp);
  // continuity, except that a separated particle does not expand further: its neighbours
  // move away from a fragment, not from a matrix with growing voids (p = 0, no work)
  double rho_new = rho * (1.0 - dt * div);
  const double rho_sep = mat.separation_density(temp);
  if (rho_new < rho_sep) rho_new = std::max(rho_new, std::min(rho, rho_sep));

  if (mu > 0.0) {
    // Jaumann rate (eq. 1): the spin term as the exact rotation by omega_zr dt, which
    // keeps the invariants, then the elastic increment 2 mu dt (eps - tr(eps)/3)
    const double c = cos(wzr * dt), sn = sin(wzr * dt);
    const double cc = c * c, ss = sn * sn, cs = c * sn;
    szz = cc * szz0 + 2.0 * cs * szr0 + ss * srr0 + 2.0 * mu * dt * (ezz - div / 3.0);
    srr = ss * szz0 - 2.0 * cs * szr0 + cc * srr0 + 2.0 * mu * dt * (err - div / 3.0);
    szr = cs * (srr0 - szz0) + (cc - ss) * szr0 + 2.0 * mu * dt * ezr;

    const double stt = -(szz + srr);
    const double sigeq = sqrt(1.5 * (szz * szz + srr * srr + stt * stt + 2.0 * szr * szr));
    const double yield = (rho_new < rho_cav) ? 0.0 : mat.strength.yield(epsp, epsdotp, temp);
    if (sigeq > yield) {
      const double scale = (sigeq > 0.0) ? yield / sigeq : 0.0;
      szz *= scale;
      srr *= scale;
      szr *= scale;
      const double deps = (sigeq - yield) / (3.0 * mu);
      epsp += deps;
      epsdotp = deps / dt;
    } else {
      epsdotp = 0.0;
    }
  }

  // heating by the thermal pressure and the deviatoric stress power, with the
  // stress averaged over the step (exact work for elastic loading); the viscous
  // heating is added with the forces:  C_V dT/dt = p_T rho_dot / rho^2 + S : eps_dot / rho
  const double mzz = 0.5 * (szz + szz0), mrr = 0.5 * (srr + srr0), mzr = 0.5 * (szr + szr0);
  const double power = mzz * ezz + mrr * err - (mzz + mrr) * ett + 2.0 * mzr * ezr;
  if (rho >= rho_cav && rho_new >= rho_cav) {
    temp += dt * (power / (rho * mat.cv) - mat.eos.gamma * (temp - mat.tref) * div);
  } else {
    temp = mat.cavitated_temperature(rho, rho_new, temp, dt * power / rho);
  }
  rho = rho_new;
}

/* ---------------------------------------------------------------------- */

void FixAxisph::initial_integrate(int)
{
  if (!pair->mechanics_active()) return;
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
  if (pair->mechanics_active()) check_box();
}

/* ----------------------------------------------------------------------
   an atom about to leave a non-periodic box would be lost without a trace
------------------------------------------------------------------------- */

void FixAxisph::check_box()
{
  double **x = atom->x;
  double **v = atom->v;
  tagint *tag = atom->tag;
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 2; d++) {
      if (domain->periodicity[d]) continue;
      if (x[i][d] < lo[d] || x[i][d] >= hi[d])
        error->one(FLERR,
                   "Fix axisph: atom {} left the box at step {} (t = {:.6g}): r = {:.6g}, "
                   "z = {:.6g}, v = ({:.6g}, {:.6g}); enlarge the box or check the run",
                   tag[i], update->ntimestep, current_time(), x[i][0], x[i][1], v[i][0], v[i][1]);
    }
}

/* ----------------------------------------------------------------------
   an atom that passed into another body has most of its kernel sum from
   that body (all but its own term w(0) S, a share of 0.89 at h = 2
   spacings); at an interface the share of the other bodies stays near one
   half, with transients to 0.78 where the interface rolls up (impact, level 6)
------------------------------------------------------------------------- */

void FixAxisph::check_contact()
{
  const double *wsum = pair->shepard_sum();
  const double *wbody = pair->body_shepard_sum();
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  struct {
    double value;
    int rank;
  } in{0.0, comm->me}, out{0.0, 0};
  tagint worst = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(wsum[i] > 0.0)) continue;
    const double share = 1.0 - wbody[i] / wsum[i];
    if (share > in.value) {
      in.value = share;
      worst = tag[i];
    }
  }
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  embedded = out.value;
  if (embedded <= embed_max) return;
  MPI_Bcast(&worst, 1, MPI_LMP_TAGINT, out.rank, world);
  error->all(FLERR,
             "Fix axisph: atom {} is inside another body at step {} (t = {:.6g}): {:.3g} of its "
             "kernel sum comes from other bodies (embed limit {}); the bodies pass through each "
             "other (lower kappa1, now {}, or raise the resolution)",
             worst, update->ntimestep, current_time(), embedded, embed_max, kappa1);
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
  if (pair->mechanics_active()) check_contact();
  // a heat-only scene keeps its step: density and conductivity do not change
  if (pair->mechanics_active()) update_timestep();
  if (pair->conduction_rate_step() == update->ntimestep) check_conduction_step();
  fill_peratom();
}

/* ---------------------------------------------------------------------- */

void FixAxisph::fill_peratom()
{
  const double *dtemp = pair->temperature_rate();
  const double *wsum = pair->shepard_sum();
  const double *rho = density();
  const double *temp = temperature();
  const double *szz = stress_zz();
  const double *srr = stress_rr();
  const double *szr = stress_zr();
  const double *epsp = plastic_strain();
  const double *epsdotp = plastic_rate();
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool heat = pair->heat_active();
  const bool mech = pair->mechanics_active();

  for (int i = 0; i < nlocal; i++) {
    const auto &mat = pair->material(type[i]);
    double *out = peratom[i];
    out[0] = heat ? dtemp[i] : 0.0;
    out[1] = wsum[i];
    out[8] = mat.energy(rho[i], temp[i]);
    if (!mech) {
      // no stress in a heat-only scene
      out[2] = out[3] = out[4] = out[5] = out[6] = out[7] = out[9] = 0.0;
      continue;
    }
    const double p = mat.pressure(rho[i], temp[i]);
    const double stt = -(szz[i] + srr[i]);
    out[2] = p;
    out[3] = szz[i] - p;
    out[4] = srr[i] - p;
    out[5] = stt - p;
    out[6] = szr[i];
    out[7] = sqrt(1.5 * (szz[i] * szz[i] + srr[i] * srr[i] + stt * stt + 2.0 * szr[i] * szr[i]));
    const bool strong = (mat.strength.kind != Axisph::Strength::ELASTIC) &&
        !(rho[i] < mat.cavitation_density(temp[i]));
    out[9] = strong ? mat.strength.yield(epsp[i], epsdotp[i], temp[i]) : 0.0;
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

int FixAxisph::subcycles() const
{
  if (tau2 <= 0.0) return 1;
  return std::max(1, static_cast<int>(ceil(update->dt / tau2 * (1.0 - 1.0e-12))));
}

/* ---------------------------------------------------------------------- */

void FixAxisph::check_conduction_step()
{
  if (!pair->heat_active() || heat_scheme == RKL2) return;
  struct {
    double value;
    int rank;
  } in{pair->conduction_rate(), comm->me}, out{0.0, 0};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  rate_max = out.value;
  const double step = update->dt / (heat_scheme == SUBCYCLE ? subcycles() : 1);
  const double number = step * rate_max;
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
  const double *temp = temperature();
  double **v = atom->v;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double big = std::numeric_limits<double>::max();
  const bool mech = pair->mechanics_active();

  double local[2] = {big, big};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const auto &mat = pair->material(type[i]);
    if (mech) {
      const double speed = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1]);
      local[0] = std::min(local[0], h / (speed + mat.sound_speed(rho[i], temp[i])));
    }
    if (pair->heat_active() && mat.conduction.active())
      local[1] = std::min(local[1], h * h * rho[i] * mat.cv / mat.conduction.lambda);
  }
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MIN, world);
  tau1 = (all[0] < big) ? kappa1 * all[0] : 0.0;
  tau2 = (all[1] < big) ? kappa2 * all[1] : 0.0;

  double dt = big;
  if (tau1 > 0.0) dt = std::min(dt, tau1);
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
   ke = sum m v^2 / 2, ie = sum m e with e = e_cold + C_V (T - T0), heat = sum m C_V T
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
    local[1] += rmass[i] * mat.energy(density()[i], temp[i]);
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
   dt max_i sum_j |a_ij| (unstable above 2), 9 heat put in by the artificial
   viscosity and 10 by the contact force along interfaces since the fix was defined,
   11 conduction stages of the last step (0 with heat explicit), 12 largest share
   of an atom's kernel sum that comes from other bodies
------------------------------------------------------------------------- */

double FixAxisph::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 7) return update->dt / (heat_scheme == SUBCYCLE ? subcycles() : 1) * rate_max;
  if (n == 8) return heat_viscous;
  if (n == 9) return heat_sliding;
  if (n == 10) return nstages;
  if (n == 11) return embedded;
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
  if (!pair->mechanics_active() || comm_temp_only) {
    for (int i = 0; i < n; i++) buf[i] = temp[list[i]];
    return n;
  }
  double *rho = density(), *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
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
  }
  return m;
}

void FixAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  double *temp = temperature();
  if (!pair->mechanics_active() || comm_temp_only) {
    for (int i = 0; i < n; i++) temp[first + i] = buf[i];
    return;
  }
  double *rho = density(), *szz = stress_zz(), *srr = stress_rr(), *szr = stress_zr();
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
  }
}
