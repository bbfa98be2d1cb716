/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Rigid frictionless plane walls in penalty contact with the particles of
   fix axisph (Axisph::WallPenalty), optionally damped.
------------------------------------------------------------------------- */

#include "fix_axisph_wall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_axisph.h"
#include "modify.h"
#include "update.h"

#include "axisph_material.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double TWO_PI = 6.28318530717958647692;
static const char *const FACES[] = {"xhi", "ylo", "yhi", "xlo"};
enum { XHI, YLO, YHI, XLO };

/* ----------------------------------------------------------------------
   fix ID group axisph/wall face coord [face coord ...] [stiffness s] [damping zeta]
------------------------------------------------------------------------- */

FixAxisphWall::FixAxisphWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), stiffness(1.0), damping(0.0), fix(nullptr), energy(0.0),
    forces{0.0, 0.0, 0.0, 0.0}
{
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix axisph/wall " + key, error);
    int face = -1;
    for (int k = 0; k < 4; k++)
      if (key == FACES[k]) face = k;
    if (face >= 0) {
      for (const Plane &p : planes)
        if (p.face == face) error->all(FLERR, "Fix axisph/wall: face {} given twice", key);
      const bool edge = strcmp(arg[iarg + 1], "EDGE") == 0;
      const double coord = edge ? 0.0 : utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      planes.push_back({face, edge, coord});
    } else if (key == "stiffness") {
      stiffness = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(stiffness > 0.0) || !std::isfinite(stiffness))
        error->all(FLERR, "Fix axisph/wall: stiffness must be > 0, got {}", arg[iarg + 1]);
    } else if (key == "damping") {
      damping = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(damping >= 0.0 && damping <= Axisph::MAX_DAMPING))
        error->all(FLERR, "Fix axisph/wall: damping must be in [0,{}], got {}",
                   Axisph::MAX_DAMPING, arg[iarg + 1]);
    } else {
      error->all(FLERR,
                 "Unknown fix axisph/wall keyword: {} (faces xlo xhi ylo yhi, stiffness, "
                 "damping)",
                 key);
    }
    iarg += 2;
  }
  if (planes.empty()) error->all(FLERR, "Fix axisph/wall needs at least one face (ylo, yhi, ...)");
  if (domain->dimension != 2) error->all(FLERR, "Fix axisph/wall requires dimension 2");
  for (const Plane &p : planes) {
    const int dim = (p.face == YLO || p.face == YHI) ? 1 : 0;
    if (domain->periodicity[dim])
      error->all(FLERR, "Fix axisph/wall: face {} of a periodic dimension", FACES[p.face]);
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = static_cast<int>(planes.size());
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
}

/* ---------------------------------------------------------------------- */

int FixAxisphWall::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixAxisphWall::init()
{
  auto fixes = modify->get_fix_by_style("^axisph$");
  if (fixes.empty()) error->all(FLERR, "Fix axisph/wall requires fix axisph");
  fix = dynamic_cast<FixAxisph *>(fixes.front());
  if (!fix->materials() || !fix->mechanical())
    error->all(FLERR, "Fix axisph/wall needs materials with an equation of state (eos): a "
               "heat-only scene has no forces");
  for (const Plane &p : planes)
    if (fix->axisymmetric() && (p.face == XLO || p.face == XHI))
      error->all(FLERR, "Fix axisph/wall: face {} is a cylinder in axisymmetric mode; only "
                 "ylo and yhi (planes of constant z) are supported", FACES[p.face]);

  Axisph::CubicSpline2D kernel;
  kernel.set(fix->smoothing_length());
  wall.calibrate(kernel, fix->spacing(), stiffness);
  damping_of.assign(atom->ntypes + 1, 0.0);
  if (damping > 0.0) {
    fix->request_damping();
    const std::vector<Axisph::Material> &mat = *fix->materials();
    for (int t = 1; t <= atom->ntypes; t++)
      damping_of[t] = wall.damping_coeff(damping, mat[t].modulus(), mat[t].rho0);
  }
}

/* ----------------------------------------------------------------------
   no atom may start behind a wall
------------------------------------------------------------------------- */

void FixAxisphWall::setup(int vflag)
{
  check_sides();
  post_force(vflag);
}

void FixAxisphWall::check_sides()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  for (const Plane &p : planes) {
    const double c = position(p);
    const int dim = (p.face == YLO || p.face == YHI) ? 1 : 0;
    const double sign = (p.face == YLO || p.face == XLO) ? 1.0 : -1.0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && sign * (x[i][dim] - c) < 0.0)
        error->one(FLERR, "Fix axisph/wall: atom {} starts behind the {} wall at {} ({} = {})",
                   atom->tag[i], FACES[p.face], c, dim ? "y" : "x", x[i][dim]);
  }
}

double FixAxisphWall::position(const Plane &p) const
{
  if (!p.edge) return p.coord;
  switch (p.face) {
    case XLO:
      return domain->boxlo[0];
    case XHI:
      return domain->boxhi[0];
    case YLO:
      return domain->boxlo[1];
    default:
      return domain->boxhi[1];
  }
}

/* ----------------------------------------------------------------------
   the normal force of each wall on each atom in reach (penalty and
   barrier, Axisph::WallPenalty), its energy, and the squared frequency of
   its spring into fix axisph's time step (shortened by the damping);
   with damping, the penalty's kappa psi becomes kappa psi + c dpsi/dt, not
   below 0, with dpsi/dt = psi' v_n: its part of the force is dissipative
   and internal to the scene, so it joins pair axisph's force and its
   damping force in fix axisph (the heat equals its work over the kick, not
   a work of another fix), with the dissipation (kappa psi + c dpsi/dt -
   kappa psi) V dpsi/dt >= 0 per unit mass as T_DAMPING
------------------------------------------------------------------------- */

void FixAxisphWall::post_force(int)
{
  double **x = atom->x;
  double **f = atom->f;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const int *type = atom->type;
  const int *mask = atom->mask;
  double **terms = fix->step_terms();
  double **fpair = fix->pair_force();
  double **fdamp = fix->damping_force();
  const std::vector<Axisph::Material> &mat = *fix->materials();
  const double step_factor = Axisph::damped_step_factor(damping);

  energy = 0.0;
  for (double &force : forces) force = 0.0;
  for (std::size_t n = 0; n < planes.size(); n++) {
    const Plane &p = planes[n];
    const double c = position(p);
    const int dim = (p.face == YLO || p.face == YHI) ? 1 : 0;
    const double sign = (p.face == YLO || p.face == XLO) ? 1.0 : -1.0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double dist = sign * (x[i][dim] - c);
      if (dist >= wall.reach()) continue;
      if (dist <= 0.0)
        error->one(FLERR,
                   "Fix axisph/wall: atom {} reached the {} wall at {} ({} = {}, velocity {}) at "
                   "step {}: its time step was too long for the wall's barrier (lower kappa1 = "
                   "{} of fix axisph)",
                   atom->tag[i], FACES[p.face], c, dim ? "y" : "x", x[i][dim], v[i][dim],
                   update->ntimestep, fix->acoustic_factor());
      const Axisph::Material &m = mat[type[i]];
      const double volume = rmass[i] / m.rho0;
      const auto contact = wall.contact(dist, volume, m.modulus(), rho[i]);
      f[i][dim] += sign * contact.force;
      forces[n] += contact.force;
      energy += contact.energy;
      if (damping > 0.0 && contact.kappa_psi > 0.0) {
        const double kpsi = contact.kappa_psi;
        const double rate = contact.slope * sign * v[i][dim];
        const double extra = std::max(kpsi + damping_of[type[i]] * rate, 0.0) - kpsi;
        const double fd = -extra * volume * contact.slope;
        f[i][dim] += sign * fd;
        fpair[i][dim] += sign * fd;
        fdamp[i][dim] += sign * fd;
        forces[n] += fd;
        terms[i][FixAxisph::T_DAMPING] += extra * volume * rate / rmass[i];
      }
      terms[i][FixAxisph::T_CONTACT_STIFFNESS] +=
          contact.omega2 / (step_factor * step_factor);
    }
  }
}

/* ----------------------------------------------------------------------
   energy stored in the walls (over 2 pi r in axisymmetric mode)
------------------------------------------------------------------------- */

double FixAxisphWall::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&energy, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all * (fix && fix->axisymmetric() ? TWO_PI : 1.0);
}

/* ----------------------------------------------------------------------
   the force the atoms put on wall n along its outward normal
------------------------------------------------------------------------- */

double FixAxisphWall::compute_vector(int n)
{
  double all = 0.0;
  MPI_Allreduce(&forces[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all * (fix && fix->axisymmetric() ? TWO_PI : 1.0);
}
