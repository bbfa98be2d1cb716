/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   SPH sums of the paper's eqs. 8-10 and 17-19 over a half neighbour list.
   x is the radius r and y the axial coordinate z.  In axisymmetric mode
   every pair near the axis also interacts with the mirror image of its
   partner across r = 0, which removes the kernel deficiency there.

   The loops over the neighbours of one atom are "omp simd" loops: the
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

#include <cmath>
#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace Axisph;

// regularisation of the conduction sum: r^2 + eta h^2 (eq. 10)
static constexpr double DEFAULT_ETA = 0.01;
static constexpr double DEFAULT_HFAC = 2.0;
static constexpr double DEFAULT_AV_ALPHA = 1.0;
static constexpr double DEFAULT_AV_BETA = 2.0;
static constexpr double DEFAULT_AV_EPS = 0.01;
static constexpr int NSUM = 9;    // columns of msum
static constexpr int NACC = 9;    // columns of wacc
// columns of pairdata: the stress the pair loops use (r-weighted in the axisymmetric
// conservative form), the gradient correction, sound speed, density, area, radius
enum { PD_SIG = 0, PD_L = 3, PD_C = 6, PD_RHO = 7, PD_VOL = 8, PD_R = 9, NPD = 10 };
static constexpr double DEFAULT_ART_N = 4.0;
// smallest eigenvalue ratio of the moment matrix the gradient correction keeps
static constexpr double DEFAULT_QMIN = 0.0025;
// cached per listed pair: (dw/dr)/r (0 beyond the support); mirror images, rare, are
// evaluated where they are needed
static constexpr int NGEOM = 1;

/* ---------------------------------------------------------------------- */

PairAxisph::PairAxisph(LAMMPS *lmp) :
    Pair(lmp), fix(nullptr), contact(nullptr), linear(nullptr), lam(nullptr), nmax(0),
    vol(nullptr), wsum(nullptr), wbody(nullptr), wacc(nullptr), qdot(nullptr), qrate(nullptr),
    dtemp(nullptr), press(nullptr), csound(nullptr), msum(nullptr), strain(nullptr),
    avheat(nullptr), slideheat(nullptr), lmat(nullptr), rart(nullptr), pairdata(nullptr),
    comm_array(nullptr), comm_stride(1), comm_first(0), comm_count(1)
{
  single_enable = 0;
  restartinfo = 0;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;
  comm_forward = 3;
  comm_reverse = NSUM;
  hfac = DEFAULT_HFAC;
  eta = DEFAULT_ETA;
  eta_correct = 1;
  gscale = 1.0;
  heat_form = CONSERVATIVE;
  momentum_form = CONSERVATIVE;
  default_rule = InterfaceRule::HARMONIC;
  heat_flag = 0;
  mech_flag = 0;
  av_alpha = DEFAULT_AV_ALPHA;
  av_beta = DEFAULT_AV_BETA;
  av_eps = DEFAULT_AV_EPS;
  art_eps = 0.0;
  art_n = DEFAULT_ART_N;
  art_wref = 1.0;
  corr_qmin = DEFAULT_QMIN;
  vector_loops = 1;
  any_contact = 0;
  axisym = 1;
  static_positions = 0;
  weights_step = -1;
  rate_step = -1;
  rate_max = 0.0;
  rate_tag = 0;
}

/* ---------------------------------------------------------------------- */

PairAxisph::~PairAxisph()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(contact);
    memory->destroy(linear);
    memory->destroy(lam);
  }
  destroy_work_arrays();
}

/* ---------------------------------------------------------------------- */

void PairAxisph::destroy_work_arrays()
{
  memory->destroy(vol);
  memory->destroy(wsum);
  memory->destroy(wbody);
  memory->destroy(wacc);
  memory->destroy(pairdata);
  memory->destroy(qdot);
  memory->destroy(qrate);
  memory->destroy(dtemp);
  memory->destroy(press);
  memory->destroy(csound);
  memory->destroy(msum);
  memory->destroy(strain);
  memory->destroy(avheat);
  memory->destroy(slideheat);
  memory->destroy(lmat);
  memory->destroy(rart);
}

/* ---------------------------------------------------------------------- */

void PairAxisph::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(contact, n, n, "pair:contact");
  memory->create(linear, n, n, "pair:linear");
  memory->create(lam, n, n, "pair:lam");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      contact[i][j] = (i != j);
      linear[i][j] = 0;
      lam[i][j] = 0.0;
    }
  mat.assign(n, Material());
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
      if (name == "conservative") return CONSERVATIVE;
      if (name != "shepard")
        error->all(FLERR, "Pair style axisph: {} must be conservative or shepard, got {}", key,
                   name);
      return SHEPARD;
    };

    if (key == "hfac") {
      hfac = value(1);
      if (hfac <= 0.0) error->all(FLERR, "Pair style axisph: hfac must be > 0, got {}", hfac);
      iarg += 2;
    } else if (key == "heatflux") {
      heat_form = form();
      iarg += 2;
    } else if (key == "momentum") {
      momentum_form = form();
      iarg += 2;
    } else if (key == "eta") {
      eta = value(1);
      if (eta < 0.0) error->all(FLERR, "Pair style axisph: eta must be >= 0, got {}", eta);
      iarg += 2;
    } else if (key == "etacorr") {
      eta_correct = utils::logical(FLERR, word(1), false, lmp);
      iarg += 2;
    } else if (key == "viscosity") {
      av_alpha = value(1);
      av_beta = value(2);
      av_eps = value(3);
      if (av_alpha < 0.0 || av_beta < 0.0 || av_eps <= 0.0)
        error->all(FLERR,
                   "Pair style axisph: viscosity needs alpha, beta >= 0 and eps > 0, got {} {} {}",
                   av_alpha, av_beta, av_eps);
      iarg += 4;
    } else if (key == "artstress") {
      art_eps = value(1);
      art_n = value(2);
      if (art_eps < 0.0 || art_n <= 0.0)
        error->all(FLERR, "Pair style axisph: artstress needs eps >= 0 and n > 0, got {} {}",
                   art_eps, art_n);
      iarg += 3;
    } else if (key == "correction") {
      corr_qmin = value(1);
      if (corr_qmin <= 0.0 || corr_qmin > 1.0)
        error->all(FLERR, "Pair style axisph: correction needs 0 < qmin <= 1, got {}",
                   corr_qmin);
      iarg += 2;
    } else if (key == "interface") {
      default_rule = parse_interface_rule(lmp, word(1));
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
   pair_coeff I I material keywords
   pair_coeff I J contact [conductivity harmonic|linear]   (I != J, two bodies)
   pair_coeff I J same                                     (I != J, one body)
------------------------------------------------------------------------- */

void PairAxisph::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff axisph", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::string first = arg[2];
  int count = 0;

  if (first == "contact" || first == "same") {
    const int is_contact = (first == "contact");
    InterfaceRule rule = default_rule;
    int iarg = 3;
    while (iarg < narg) {
      if (is_contact && strcmp(arg[iarg], "conductivity") == 0) {
        if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_coeff axisph conductivity", error);
        rule = parse_interface_rule(lmp, arg[iarg + 1]);
        iarg += 2;
      } else {
        error->all(FLERR, "Unknown pair_coeff axisph {} keyword: {}", first, arg[iarg]);
      }
    }
    for (int i = ilo; i <= ihi; i++)
      for (int j = std::max(jlo, i); j <= jhi; j++) {
        if (i == j)
          error->all(FLERR, "pair_coeff axisph {}: needs two different types, got {} {}", first,
                     i, j);
        contact[i][j] = is_contact;
        linear[i][j] = is_contact && (rule == InterfaceRule::LINEAR);
        setflag[i][j] = 1;
        count++;
      }
  } else {
    const Material m = parse_material(lmp, narg - 2, &arg[2]);
    for (int i = ilo; i <= ihi; i++)
      if (i >= jlo && i <= jhi) {
        mat[i] = m;
        setflag[i][i] = 1;
        count++;
      }
  }

  if (count == 0)
    error->all(FLERR, "pair_coeff axisph: no type pair {} {} to set (a material needs I = J)",
               arg[0], arg[1]);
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
  gscale = eta_correct ? 1.0 / kernel.conduction_moment(eta) : 1.0;
  art_wref = kernel.value(fix->spacing());

  heat_flag = 0;
  int neos = 0;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (mat[i].conduction.active()) heat_flag = 1;
    if (mat[i].eos.active) neos++;
  }
  if (neos > 0 && neos < atom->ntypes)
    error->all(FLERR, "Pair style axisph: {} of {} materials have an equation of state; "
               "give every material one (keyword eos) or none (heat only)", neos, atom->ntypes);
  const int mech_was = mech_flag;
  mech_flag = (neos > 0) ? 1 : 0;
  if (mech_flag != mech_was) nmax = 0;

  // kernel sums can be kept between steps only if no fix moves atoms
  static_positions = mech_flag ? 0 : 1;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->time_integrate && ifix != fix) static_positions = 0;
  weights_step = -1;
  any_contact = 0;    // set by init_one

  if (neighbor->skin > kernel.cut)
    error->warning(FLERR,
                   "Pair style axisph: neighbor skin {:.4g} exceeds the kernel support 2h = {:.4g}; "
                   "neighbour lists will be much larger than needed (set e.g. neighbor {:.3g} bin)",
                   neighbor->skin, kernel.cut, 0.05 * kernel.cut);

  neighbor->add_request(this);
}

/* ---------------------------------------------------------------------- */

double PairAxisph::init_one(int i, int j)
{
  if (i != j && !setflag[i][j]) {
    contact[i][j] = 1;
    linear[i][j] = (default_rule == InterfaceRule::LINEAR);
  }
  contact[j][i] = contact[i][j];
  if (contact[i][j]) any_contact = 1;
  linear[j][i] = linear[i][j];

  const double li = mat[i].conduction.lambda, lj = mat[j].conduction.lambda;
  lam[i][j] = lam[j][i] = (i == j) ? li : interface_conductivity(InterfaceRule::HARMONIC, li, lj, 0.0, 1.0);
  return kernel.cut;
}

/* ---------------------------------------------------------------------- */

void PairAxisph::grow_work_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  destroy_work_arrays();
  memory->create(vol, nmax, "pair:vol");
  memory->create(wsum, nmax, "pair:wsum");
  memory->create(wbody, nmax, "pair:wbody");
  memory->create(wacc, nmax, NACC, "pair:wacc");
  memory->create(qdot, nmax, "pair:qdot");
  memory->create(qrate, nmax, "pair:qrate");
  memory->create(dtemp, nmax, "pair:dtemp");
  if (mech_flag) {
    memory->create(press, nmax, "pair:press");
    memory->create(csound, nmax, "pair:csound");
    memory->create(msum, nmax, NSUM, "pair:msum");
    memory->create(strain, nmax, 5, "pair:strain");
    memory->create(avheat, nmax, "pair:avheat");
    memory->create(slideheat, nmax, "pair:slideheat");
    memory->create(lmat, nmax, 3, "pair:lmat");
    memory->create(rart, nmax, 3, "pair:rart");
    memory->create(pairdata, nmax, NPD, "pair:pairdata");
  }
  weights_step = -1;
}

/* ---------------------------------------------------------------------- */

void PairAxisph::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (mech_flag) compute_forces();
}

/* ----------------------------------------------------------------------
   the rates that change the state: kernel sums, strain rates and spin
   (mechanics) and the conduction sums; called by fix axisph before forces
------------------------------------------------------------------------- */

void PairAxisph::compute_rates()
{
  grow_work_arrays();
  if (!weights_current()) compute_weights();
  if (mech_flag) compute_kinematics();
  if (!heat_flag) return;

  // in a static scene the conduction weights are kept with the kernel sums; super
  // time steps keep them for the stages of the step
  const int store = static_positions || fix->super_stepping();
  if (weights_step != update->ntimestep && static_positions) {
    apply_stencil();
  } else {
    const int form = 4 * axisym + 2 * (heat_form == CONSERVATIVE) + store;
    switch (form) {
      case 0: compute_heat<0, 0, 0>(); break;
      case 1: compute_heat<0, 0, 1>(); break;
      case 2: compute_heat<0, 1, 0>(); break;
      case 3: compute_heat<0, 1, 1>(); break;
      case 4: compute_heat<1, 0, 0>(); break;
      case 5: compute_heat<1, 0, 1>(); break;
      case 6: compute_heat<1, 1, 0>(); break;
      default: compute_heat<1, 1, 1>(); break;
    }
  }
  finish_heat();
}

/* ----------------------------------------------------------------------
   artificial viscosity of eq. 10 for particles a, b at r_a - r_b = (dr, dz)
   with velocity difference v_b - v_a = (dvr, dvz): nonzero for approaching pairs
------------------------------------------------------------------------- */

namespace {
struct Viscosity {
  double alpha, beta, eps, h;

  double operator()(double dr, double dz, double dvr, double dvz, double cbar,
                    double rhobar) const
  {
    const double vdotr = -(dvr * dr + dvz * dz);
    const double mu = h * vdotr / (dr * dr + dz * dz + eps * h * h);
    return (vdotr < 0.0) ? (alpha * cbar * mu - beta * mu * mu) * rhobar : 0.0;
  }
};

// the momentum terms of atom a with atom b, or with b's mirror image (IMAGE), from
// their rows of pairdata (PD_*): the kernel gradients as a and b see them, the pair
// force per unit areas (r-weighted stresses and viscosity) and its viscous heat
struct PairForce {
  double gar, gaz, gbr, gbz, fr, fz, heat;
};

// f^n of the artificial stress for an integer exponent 1 <= n <= MAX_ART_POWER, without
// branches
static constexpr int MAX_ART_POWER = 8;
inline double art_power(double f, int n)
{
  double p = 1.0;
  for (int k = 0; k < MAX_ART_POWER; k++) p *= (k < n) ? f : 1.0;
  return p;
}

// ART = 1 adds the repulsion of tensile pairs fn (R_a g_a + R_b g_b) (artificial stress
// R of rows art, fn = f^n its pair factor; r-weighted like the stresses), whose work is
// heat like the viscosity's
template <int AXISYM, int CONSERVE, int IMAGE, int ART>
inline PairForce pair_force(const double *pd, const double *art, int a, int b, double dr,
                            double dz, double dvr, double dvz, double fdr, double fn,
                            const Viscosity &viscosity)
{
  // the rows as pd + NPD a + column, a form the compiler turns into gathers
  const int pa = NPD * a, pb = NPD * b;
  PairForce t;
  const double wr = fdr * dr, wz = fdr * dz;
  if (CONSERVE) {
    // the gradients corrected by L of each atom; a mirror image has the reflected L
    const double lrz = IMAGE ? -pd[pb + PD_L + 2] : pd[pb + PD_L + 2];
    t.gar = pd[pa + PD_L] * wr + pd[pa + PD_L + 2] * wz;
    t.gaz = pd[pa + PD_L + 2] * wr + pd[pa + PD_L + 1] * wz;
    t.gbr = pd[pb + PD_L] * wr + lrz * wz;
    t.gbz = lrz * wr + pd[pb + PD_L + 1] * wz;
  } else {
    t.gar = t.gbr = wr;
    t.gaz = t.gbz = wz;
  }
  // the (r-weighted) stress of b as a sees it: a mirror image has the reflected shear
  // stress and, in the r-weighted form, the radius -r_b
  const double flip = (IMAGE && CONSERVE && AXISYM) ? -1.0 : 1.0;
  const double szz_b = flip * pd[pb + PD_SIG], srr_b = flip * pd[pb + PD_SIG + 1];
  const double szr_b = (IMAGE ? -flip : flip) * pd[pb + PD_SIG + 2];
  const double ar = pd[pa + PD_SIG + 1] * t.gar + pd[pa + PD_SIG + 2] * t.gaz;
  const double az = pd[pa + PD_SIG + 2] * t.gar + pd[pa + PD_SIG] * t.gaz;
  const double br = srr_b * t.gbr + szr_b * t.gbz;
  const double bz = szr_b * t.gbr + szz_b * t.gbz;
  const double rbar = (CONSERVE && AXISYM) ? 0.5 * (pd[pa + PD_R] + pd[pb + PD_R]) : 1.0;
  const double pi = rbar *
      viscosity(dr, dz, dvr, dvz, 0.5 * (pd[pa + PD_C] + pd[pb + PD_C]),
                0.5 * (pd[pa + PD_RHO] + pd[pb + PD_RHO]));
  const double mgr = 0.5 * (t.gar + t.gbr), mgz = 0.5 * (t.gaz + t.gbz);
  t.fr = ar + br + pi * mgr;
  t.fz = az + bz + pi * mgz;
  t.heat = 0.5 * pi * (dvr * mgr + dvz * mgz);
  if (ART) {
    // R of b as a sees it: a mirror image has the reflected shear component and radius
    const int qa = 3 * a, qb = 3 * b;
    const double ra = (CONSERVE && AXISYM) ? pd[pa + PD_R] : 1.0;
    const double rb = (CONSERVE && AXISYM) ? flip * pd[pb + PD_R] : 1.0;
    const double rzr_b = IMAGE ? -art[qb + 2] : art[qb + 2];
    const double cr = art[qa + 1] * t.gar + art[qa + 2] * t.gaz;
    const double cz = art[qa + 2] * t.gar + art[qa] * t.gaz;
    const double er = art[qb + 1] * t.gbr + rzr_b * t.gbz;
    const double ez = rzr_b * t.gbr + art[qb] * t.gbz;
    const double tr = fn * (ra * cr + rb * er), tz = fn * (ra * cz + rb * ez);
    t.fr += tr;
    t.fz += tz;
    t.heat += 0.5 * (dvr * tr + dvz * tz);
  }
  return t;
}
}    // namespace

/* ----------------------------------------------------------------------
   areas, pressures and sound speeds of owned and ghost atoms
------------------------------------------------------------------------- */

void PairAxisph::update_pressure()
{
  double **x = atom->x;
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const double *temp = fix->temperature();

  const double *szz = fix->stress_zz();
  const double *srr = fix->stress_rr();
  const double *szr = fix->stress_zr();
  const bool conserve = (momentum_form == CONSERVATIVE);
  const bool weighted = conserve && axisym;
  for (int i = 0; i < nall; i++) {
    const Material &m = mat[type[i]];
    vol[i] = rmass[i] / (rho[i] * (axisym ? x[i][0] : 1.0));
    press[i] = m.pressure(rho[i], temp[i]);
    csound[i] = m.sound_speed(rho[i], temp[i]);

    double *row = pairdata[i];
    const double rw = weighted ? x[i][0] : 1.0;
    row[PD_SIG] = rw * (szz[i] - press[i]);
    row[PD_SIG + 1] = rw * (srr[i] - press[i]);
    row[PD_SIG + 2] = rw * szr[i];
    row[PD_L] = conserve ? lmat[i][0] : 1.0;
    row[PD_L + 1] = conserve ? lmat[i][1] : 1.0;
    row[PD_L + 2] = conserve ? lmat[i][2] : 0.0;
    row[PD_C] = csound[i];
    row[PD_RHO] = rho[i];
    row[PD_VOL] = vol[i];
    row[PD_R] = x[i][0];
  }
  if (art_eps > 0.0) artificial_stress();
}

/* ----------------------------------------------------------------------
   artificial stress of owned and ghost atoms (Monaghan 2000, Gray, Monaghan
   and Swift 2001): R = -eps sig_k n_k n_k summed over the tensile principal
   stresses sig_k > 0 of the (z, r) plane, stored as (zz, rr, zr)
------------------------------------------------------------------------- */

void PairAxisph::artificial_stress()
{
  const double *szz = fix->stress_zz();
  const double *srr = fix->stress_rr();
  const double *szr = fix->stress_zr();
  const int nall = atom->nlocal + atom->nghost;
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
   strain rates and spin of eq. 9 from the current velocities
------------------------------------------------------------------------- */

void PairAxisph::compute_kinematics()
{
  update_pressure();

  // the raw velocity gradients of the own body from compute_weights, corrected by L
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const bool conserve = (momentum_form == CONSERVATIVE);
  if (conserve) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      double *g = msum[i];
      const double *l = lmat[i];
      const double zz = l[2] * g[2] + l[1] * g[0], rr = l[0] * g[1] + l[2] * g[3];
      const double zr = l[0] * g[2] + l[2] * g[0], rz = l[2] * g[1] + l[1] * g[3];
      g[0] = zz;
      g[1] = rr;
      g[2] = zr;
      g[3] = rz;
    }
  }

  // contact pairs: ghost sums restart from zero, so that the reverse communication
  // adds only the contact terms
  if (any_contact) {
    const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
    for (int i = nlocal; i < nall; i++) msum[i][0] = msum[i][1] = msum[i][2] = msum[i][3] = 0.0;
    const int form = 2 * axisym + conserve;
    if (form == 0) mechanics_pairs<0, 0, 0>();
    else if (form == 1) mechanics_pairs<0, 1, 0>();
    else if (form == 2) mechanics_pairs<1, 0, 0>();
    else mechanics_pairs<1, 1, 0>();
    if (force->newton_pair) communicate(msum[0], true, NSUM, 0, 4);
  }

  double **x = atom->x;
  double **v = atom->v;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *sum = msum[i];
    const double winv = conserve ? 1.0 : 1.0 / wbody[i];
    strain[i][0] = sum[0] * winv;
    strain[i][1] = sum[1] * winv;
    strain[i][2] = axisym ? v[i][0] / x[i][0] : 0.0;
    strain[i][3] = 0.5 * (sum[2] + sum[3]) * winv;
    strain[i][4] = 0.5 * (sum[2] - sum[3]) * winv;
  }
}

/* ----------------------------------------------------------------------
   momentum of eq. 9 with the contact rules of eqs. 12-16, from the state
   the fix has just advanced
------------------------------------------------------------------------- */

void PairAxisph::compute_forces()
{
  update_pressure();
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NSUM; k++) msum[i][k] = 0.0;

  const int form = 2 * axisym + (momentum_form == CONSERVATIVE);
  if (form == 0) mechanics_pairs<0, 0, 1>();
  else if (form == 1) mechanics_pairs<0, 1, 1>();
  else if (form == 2) mechanics_pairs<1, 0, 1>();
  else mechanics_pairs<1, 1, 1>();

  // the force sums only: columns 4-6, and 7-8 where bodies touch
  if (force->newton_pair) communicate(msum[0], true, NSUM, 4, any_contact ? 5 : 3);
  finish_forces();
}

/* ----------------------------------------------------------------------
   CONSERVE = 1 (corrected, energy-conserving): with g_a = L_a grad_a w the
     kernel gradient corrected by the inverse moment matrix L_a of atom a,
       eps_a = sum_b S_b (v_b - v_a) g_a                  (exact for linear v)
       a_a = (1/(rho_a r_a)) sum_b S_b (r_a sig_a g_a + r_b sig_b g_b + rbar Pi gbar)
             - sig_tt,a / (rho_a r_a) e_r
     the force is the adjoint of the strain rate, so kinetic plus internal energy
     is conserved; a mirror image at -r_b carries -r_b and the reflected L and
     sig (odd extension of r sig), which keeps uniform states exact up to the axis
   CONSERVE = 0: the paper's eq. 9 with grad w, sig_a + sig_b; the sums are
     divided by W_a (W~_a for the force) afterwards and the hoop terms added
------------------------------------------------------------------------- */

template <int AXISYM, int CONSERVE, int FORCES> void PairAxisph::mechanics_pairs()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cut = kernel.cut, cutsq_k = kernel.cutsq;
  const Viscosity viscosity{av_alpha, av_beta, av_eps, kernel.h};

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // the interaction of a with b (or b's image), to both if both; a contact pair that
  // does not push the bodies apart does not interact (eq. 15)
  auto interact = [&](int a, int b, int image, double dr, double dz, double dvr, double dvz,
                      int is_contact, bool both, double fdr) {
    const double *pa = pairdata[a], *pb = pairdata[b];
    // the kernel value itself is needed by contact pairs (eq. 16) and the artificial stress
    const bool art = FORCES && art_eps > 0.0 && !is_contact;
    const double w = (is_contact || art) ? kernel.value(sqrt(dr * dr + dz * dz)) : 0.0;
    const double fn = art ? pow(w / art_wref, art_n) : 0.0;
    const double *pd = pairdata[0], *r = art ? rart[0] : nullptr;
    PairForce t;
    if (image && art)
      t = pair_force<AXISYM, CONSERVE, 1, 1>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, viscosity);
    else if (image)
      t = pair_force<AXISYM, CONSERVE, 1, 0>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, viscosity);
    else if (art)
      t = pair_force<AXISYM, CONSERVE, 0, 1>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, viscosity);
    else
      t = pair_force<AXISYM, CONSERVE, 0, 0>(pd, r, a, b, dr, dz, dvr, dvz, fdr, fn, viscosity);
    const double fr = t.fr, fz = t.fz, heat = t.heat;
    if (is_contact && dr * fr + dz * fz <= 0.0) return;

    // kinematics: own body in full, a compressed contact pair along its line only
    double kvr = dvr, kvz = dvz, slide = 0.0;
    if (is_contact) {
      const double gsq = dr * dr + dz * dz;
      const double vn = (dvr * dr + dvz * dz) / gsq;
      kvr = vn * dr;
      kvz = vn * dz;
      // the work of the contact force along the interface becomes heat, half to each side
      slide = 0.5 * (fr * (dvr - kvr) + fz * (dvz - kvz));
    }

    const bool own_b = both && (newton_pair || b < nlocal);
    double *suma = msum[a];
    double *sumb = msum[b];
    const double va = pa[PD_VOL], vb = pb[PD_VOL];
    if constexpr (!FORCES) {
      suma[0] += vb * kvz * t.gaz;
      suma[1] += vb * kvr * t.gar;
      suma[2] += vb * kvz * t.gar;
      suma[3] += vb * kvr * t.gaz;
      if (own_b) {
        sumb[0] += va * kvz * t.gbz;
        sumb[1] += va * kvr * t.gbr;
        sumb[2] += va * kvz * t.gbr;
        sumb[3] += va * kvr * t.gbz;
      }
      return;
    }
    suma[4] += vb * fz;
    suma[5] += vb * fr;
    suma[6] += vb * heat;
    if (is_contact) {
      suma[7] += vb * w;
      suma[8] += vb * slide;
    }
    if (own_b) {
      sumb[4] -= va * fz;
      sumb[5] -= va * fr;
      sumb[6] += va * heat;
      if (is_contact) {
        sumb[7] += va * w;
        sumb[8] += va * slide;
      }
    }
  };

  // the pairs of different bodies, recorded by compute_weights, with kernel derivatives
  // from there: the kinematics of the pairs of one body come with the kernel sums
  for (const ContactPair &c : contact_pairs) {
    const int i = c.i, j = c.j;
    const double dr = x[i][0] - x[j][0], dz = x[i][1] - x[j][1];
    const double dvz = v[j][1] - v[i][1];
    interact(i, j, 0, dr, dz, v[j][0] - v[i][0], dvz, 1, true, geometry[c.pair]);
    const double sx = x[i][0] + x[j][0];
    if (AXISYM && sx * sx + dz * dz < cutsq_k) {
      const double fdrm = kernel.dwdr_over_r(sqrt(sx * sx + dz * dz));
      const double mvr = -v[j][0] - v[i][0];
      interact(i, j, 1, sx, dz, mvr, dvz, 1, false, fdrm);
      if (newton_pair || j < nlocal) interact(j, i, 1, sx, -dz, mvr, -dvz, 1, false, fdrm);
    }
  }
  if constexpr (!FORCES) return;

  // the pairs of one body: rows next to the axis (mirror images) pair by pair, the others
  // in a loop the compiler vectorises (unless loop scalar, or the artificial stress has an
  // exponent that is not a small integer)
  const double *geom = geometry.data();
  const bool vectorise = vector_loops &&
      (art_eps == 0.0 || (art_n == std::floor(art_n) && art_n <= MAX_ART_POWER));
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *contact_i = contact[type[i]];
    const double xi = x[i][0], yi = x[i][1];
    const double vri = v[i][0], vzi = v[i][1];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *fdr_of = geom;
    geom += NGEOM * jnum;

    if ((!AXISYM || xi >= cut) && vectorise) {
      if (art_eps > 0.0) own_body_forces<AXISYM, CONSERVE, 1>(i, jnum, jlist, fdr_of);
      else own_body_forces<AXISYM, CONSERVE, 0>(i, jnum, jlist, fdr_of);
      continue;
    }

    // the particle's own mirror image
    if (AXISYM && 2.0 * xi < cut)
      interact(i, i, 1, 2.0 * xi, 0.0, -2.0 * vri, 0.0, 0, false, kernel.dwdr_over_r(2.0 * xi));

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double xj = x[j][0];
      const double dr = xi - xj, dz = yi - x[j][1];
      if (dr * dr + dz * dz >= cutsq_k || contact_i[type[j]]) continue;
      const double dvz = v[j][1] - vzi;
      interact(i, j, 0, dr, dz, v[j][0] - vri, dvz, 0, true, fdr_of[NGEOM * jj]);

      // mirror images: of j seen by i and of i seen by j, with v_r reversed
      if (AXISYM) {
        const double sx = xi + xj;
        const double rsqm = sx * sx + dz * dz;
        if (rsqm < cutsq_k) {
          const double fdrm = kernel.dwdr_over_r(sqrt(rsqm));
          const double mvr = -v[j][0] - vri;
          interact(i, j, 1, sx, dz, mvr, dvz, 0, false, fdrm);
          if (newton_pair || j < nlocal) interact(j, i, 1, sx, -dz, mvr, -dvz, 0, false, fdrm);
        }
      }
    }
  }
}

/* ----------------------------------------------------------------------
   the momentum sums of atom i with the atoms of its own body (direct pairs;
   ART = 1: with the artificial stress), added to both atoms: the body of
   mechanics_pairs for the atoms away from the axis, without branches, so
   that the compiler vectorises it; a listed pair beyond the support or with
   another body gets a zero kernel gradient and adds zeros
------------------------------------------------------------------------- */

template <int AXISYM, int CONSERVE, int ART>
void PairAxisph::own_body_forces(int i, int jnum, const int *jlist, const double *fdr_of)
{
  const double *x = atom->x[0];
  const double *v = atom->v[0];
  const int *type = atom->type;
  const int *contact_i = contact[type[i]];
  const double *pd = pairdata[0];
  const double *art = ART ? rart[0] : nullptr;
  double *sums = msum[0];
  const int nown = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const Viscosity viscosity{av_alpha, av_beta, av_eps, kernel.h};
  const CubicSpline2D kern = kernel;
  const double winv = 1.0 / art_wref;
  const int npow = static_cast<int>(art_n);
  const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
  const double va = pd[NPD * i + PD_VOL];

  double fz = 0.0, fr = 0.0, heat = 0.0;
#pragma omp simd reduction(+ : fz, fr, heat)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
    const double dvr = v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
    const double fdr = contact_i[type[j]] ? 0.0 : fdr_of[NGEOM * jj];
    // the pair factor f^n of the artificial stress, f = w / w(dx); zero beyond the support
    const double fn = ART ? art_power(kern.eval(sqrt(dr * dr + dz * dz)).w * winv, npow) : 0.0;
    const PairForce t =
        pair_force<AXISYM, CONSERVE, 0, ART>(pd, art, i, j, dr, dz, dvr, dvz, fdr, fn, viscosity);
    const double vb = pd[NPD * j + PD_VOL];
    fz += vb * t.fz;
    fr += vb * t.fr;
    heat += vb * t.heat;
    const double so = (j < nown) ? va : 0.0;
    const int row = NSUM * j;
    sums[row + 4] -= so * t.fz;
    sums[row + 5] -= so * t.fr;
    sums[row + 6] += so * t.heat;
  }
  double *sum_i = sums + NSUM * i;
  sum_i[4] += fz;
  sum_i[5] += fr;
  sum_i[6] += heat;
}

/* ----------------------------------------------------------------------
   complete the force sums: accelerations (stored as forces in f) and the
   viscous heating of the owned atoms
------------------------------------------------------------------------- */

void PairAxisph::finish_forces()
{
  double **x = atom->x;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const double *szz = fix->stress_zz();
  const double *srr = fix->stress_rr();
  const double *szr = fix->stress_zr();
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const bool conserve = (momentum_form == CONSERVATIVE);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *sum = msum[i];
    const double rr = 1.0 / (rho[i] * (axisym ? x[i][0] : 1.0));
    const double fscale = conserve ? rr : 1.0 / ((wbody[i] + sum[7]) * rho[i]);
    avheat[i] = sum[6] * fscale;
    slideheat[i] = sum[8] * fscale;

    double az = sum[4] * fscale;
    double ar = sum[5] * fscale;
    if (axisym) {
      const double stt = -(szz[i] + srr[i]);
      if (conserve) {
        // -sig_tt / (rho r); the other hoop terms are part of the r-weighted sum
        ar -= (stt - press[i]) * rr;
      } else {
        // sig_zr / (rho r) and (sig_rr - sig_tt) / (rho r) (eq. 9)
        az += szr[i] * rr;
        ar += (srr[i] - stt) * rr;
      }
    }
    f[i][0] += rmass[i] * ar;
    f[i][1] += rmass[i] * az;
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
   particle areas S_i and Shepard sums W~_i = sum_j w_ij S_j, self term and
   mirror images included (eqs. 8, 16)
------------------------------------------------------------------------- */

void PairAxisph::compute_weights()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double cut = kernel.cut;

  const bool moments = mech_flag && momentum_form == CONSERVATIVE;
  const bool kinematics = mech_flag;
  // the sums of an atom side by side, so that a pair updates one row of its partner:
  // W~, W, M (rr, zz, rz), the raw velocity gradient (4)
  for (int i = 0; i < nall; i++) {
    vol[i] = rmass[i] / (rho[i] * (axisym ? x[i][0] : 1.0));
    for (int k = 0; k < NACC; k++) wacc[i][k] = 0.0;
  }
  contact_pairs.clear();

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double w0 = kernel.value(0.0);

  // (dw/dr)/r of every listed pair, for the later passes of this step
  bigint npairs = 0;
  for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
  geometry.resize(NGEOM * npairs);
  bigint first_pair = 0;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double *geom = geometry.data() + NGEOM * first_pair;

    double sums[NACC];
    int ncontact;
    if (axisym && xi < cut) {
      if (mech_flag) weight_pairs<1, 1>(i, jnum, jlist, geom, sums, ncontact);
      else weight_pairs<1, 0>(i, jnum, jlist, geom, sums, ncontact);
    } else {
      if (mech_flag) weight_pairs<0, 1>(i, jnum, jlist, geom, sums, ncontact);
      else weight_pairs<0, 0>(i, jnum, jlist, geom, sums, ncontact);
    }

    // the self term and the particle's own mirror image
    double wself = w0 * vol[i];
    if (axisym && 2.0 * xi < cut) {
      const auto [ws, fdrs] = kernel.eval(2.0 * xi);
      wself += ws * vol[i];
      sums[2] -= vol[i] * fdrs * 4.0 * xi * xi;
      sums[6] -= vol[i] * fdrs * 4.0 * xi * v[i][0];
    }
    sums[0] += wself;
    sums[1] += wself;
    const int ncols = mech_flag ? NACC : 2;
    for (int k = 0; k < ncols; k++) wacc[i][k] += sums[k];

    // the pairs of i with other bodies, for the contact passes
    if (ncontact && mech_flag) {
      const int *contact_i = contact[type[i]];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (geom[NGEOM * jj] != 0.0 && contact_i[type[j]])
          contact_pairs.push_back({i, j, first_pair + jj});
      }
    }
    first_pair += jnum;
  }

  if (newton_pair) communicate(wacc[0], true, NACC);
  for (int i = 0; i < nlocal; i++) {
    const double *acc = wacc[i];
    wsum[i] = acc[0];
    wbody[i] = acc[1];
    if (moments)
      for (int k = 0; k < 3; k++) lmat[i][k] = acc[2 + k];
    if (kinematics)
      for (int k = 0; k < 4; k++) msum[i][k] = acc[5 + k];
  }
  communicate(wsum, false);
  if (moments) {
    for (int ii = 0; ii < inum; ii++) invert_moments(lmat[ilist[ii]]);
    communicate(lmat[0], false, 3);
  }
  weights_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   the pairs of atom i for compute_weights, each added to both atoms: into
   sums the W~, W, M and raw velocity gradient terms of i (NACC columns of
   wacc), into wacc of the partners theirs, into fdr_of (dw/dr)/r of each
   listed pair; ncontact counts the pairs with other bodies within the support
   GENERAL = 1: with mirror images (i within the support of the axis)
   GENERAL = 0: without branches, so that the compiler vectorises the loop: a
     listed pair beyond the support has w = dw/dr = 0 and adds zeros
------------------------------------------------------------------------- */

template <int GENERAL, int MECH>
void PairAxisph::weight_pairs(int i, int jnum, const int *jlist, double *fdr_of, double *sums,
                              int &ncontact)
{
  const double *x = atom->x[0];
  const double *v = atom->v[0];
  const int *type = atom->type;
  const int *contact_i = contact[type[i]];
  const double *area = vol;
  double *acc = wacc[0];
  const int nown = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  const double cutsq = kernel.cutsq;
  const CubicSpline2D kern = kernel;
  const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
  const double si = area[i];

  double w_all = 0.0, w_own = 0.0, mrr = 0.0, mzz = 0.0, mrz = 0.0;
  double gzz = 0.0, grr = 0.0, gzr = 0.0, grz = 0.0;
  int nother = 0;
#pragma omp simd reduction(+ : w_all, w_own, mrr, mzz, mrz, gzz, grr, gzr, grz, nother)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
    const double rsq = dr * dr + dz * dz;
    const double sj = area[j];
    const double own = (j < nown) ? 1.0 : 0.0;
    const int other = contact_i[type[j]];
    nother += (rsq < cutsq) ? other : 0;
    auto [w, fdr] = kern.eval(sqrt(rsq));
    fdr_of[NGEOM * jj] = fdr;
    const double same = other ? 0.0 : 1.0;

    // the moment and gradient terms of i per unit area of j; j has the same terms but
    // for the signs of the rz components of the mirror images (m2j, g2j, g3j)
    double m0 = 0.0, m1 = 0.0, m2 = 0.0, g0 = 0.0, g1 = 0.0, g2 = 0.0, g3 = 0.0;
    double m2j = 0.0, g2j = 0.0, g3j = 0.0;
    if (MECH) {
      const double dvr = v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
      const double c = same * fdr;
      m0 = -c * dr * dr;
      m1 = -c * dz * dz;
      m2 = m2j = -c * dr * dz;
      g0 = c * dvz * dz;
      g1 = c * dvr * dr;
      g2 = g2j = c * dvz * dr;
      g3 = g3j = c * dvr * dz;
    }
    if (GENERAL) {
      // the mirror images of j seen by i and of i seen by j, with v_r reversed: seen
      // from j the image lies at (sx, -dz) and moves with (mvr, -dvz)
      const double sx = xi + x[3 * j];
      const double rsqm = sx * sx + dz * dz;
      if (rsqm < cutsq) {
        const auto [wm, fdrm] = kern.eval(sqrt(rsqm));
        w += wm;
        if (MECH) {
          const double mvr = -v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
          const double c = same * fdrm;
          m0 -= c * sx * sx;
          m1 -= c * dz * dz;
          m2 -= c * sx * dz;
          m2j += c * sx * dz;
          g0 += c * dvz * dz;
          g1 += c * mvr * sx;
          g2 += c * dvz * sx;
          g2j -= c * dvz * sx;
          g3 += c * mvr * dz;
          g3j -= c * mvr * dz;
        }
      }
    }
    w_all += w * sj;
    w_own += same * w * sj;
    const int row = NACC * j;
    const double so = own * si;
    acc[row + 0] += so * w;
    acc[row + 1] += so * same * w;
    if (MECH) {
      mrr += sj * m0;
      mzz += sj * m1;
      mrz += sj * m2;
      gzz += sj * g0;
      grr += sj * g1;
      gzr += sj * g2;
      grz += sj * g3;
      acc[row + 2] += so * m0;
      acc[row + 3] += so * m1;
      acc[row + 4] += so * m2j;
      acc[row + 5] += so * g0;
      acc[row + 6] += so * g1;
      acc[row + 7] += so * g2j;
      acc[row + 8] += so * g3j;
    }
  }
  sums[0] = w_all;
  sums[1] = w_own;
  sums[2] = mrr;
  sums[3] = mzz;
  sums[4] = mrz;
  sums[5] = gzz;
  sums[6] = grr;
  sums[7] = gzr;
  sums[8] = grz;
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
  const double mean = 0.5 * (l[0] + l[1]), half = 0.5 * (l[0] - l[1]);
  const double rad = sqrt(half * half + l[2] * l[2]);
  const double big = mean + rad;
  if (!(big > 0.0)) {
    l[0] = l[1] = 1.0;
    l[2] = 0.0;
    return;
  }
  if (mean - rad >= corr_qmin * big) {
    const double det = l[0] * l[1] - l[2] * l[2];
    const double mrr = l[0];
    l[0] = l[1] / det;
    l[1] = mrr / det;
    l[2] = -l[2] / det;
    return;
  }
  // the inverse has eigenvalues 1 / big and 1 / (qmin big) along the same directions:
  // L = n1 n1 / big + n2 n2 / (qmin big) with n1 n1 = (I + R) / 2, n2 n2 = (I - R) / 2
  const double cos2 = (rad > 0.0) ? half / rad : 1.0;
  const double sin2 = (rad > 0.0) ? l[2] / rad : 0.0;
  const double inv1 = 1.0 / big, inv2 = 1.0 / (corr_qmin * big);
  l[0] = 0.5 * ((1.0 + cos2) * inv1 + (1.0 - cos2) * inv2);
  l[1] = 0.5 * ((1.0 - cos2) * inv1 + (1.0 + cos2) * inv2);
  l[2] = 0.5 * sin2 * (inv1 - inv2);
}

/* ----------------------------------------------------------------------
   conduction (eq. 10, interface eqs. 17-19), dT/dt of owned atoms
   CONSERVE = 1: q_i = (1/r_i) sum_j lam S_j rbar_ij (T_j - T_i) g_ij 2/(W~_i + W~_j)
     with rbar_ij the radius at the middle of the pair, (r_i + r_j)/2 for the direct
     pair and |r_i - r_j|/2 for the mirror image: the pair terms are antisymmetric
     and the total heat sum_i m_i C_V T_i is conserved to round-off
   CONSERVE = 0: q_i = (1/W~_i) sum_j lam S_j (T_j - T_i) [g_ij + (1/r_i) dw_ji/dr_i]
     as printed in the paper
   g_ij = 2 (r_ji . grad_i w_ji) / (r_ji^2 + eta h^2), divided by its second moment
   (conduction_moment) unless etacorr no, so that the effective conductivity is lam
------------------------------------------------------------------------- */

template <int AXISYM, int CONSERVE, int STORE> void PairAxisph::compute_heat()
{
  double **x = atom->x;
  const int *type = atom->type;
  const double *temp = fix->temperature();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double cut = kernel.cut, cutsq_k = kernel.cutsq;
  const double etah2 = eta * kernel.h * kernel.h;
  const double gs = -2.0 * gscale;

  for (int i = 0; i < nall; i++) qdot[i] = qrate[i] = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  if (STORE) {
    bigint npairs = 0;
    for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
    stencil.assign(2 * npairs, 0.0);
  }
  double *weights = stencil.data();
  const double *geometry_i = geometry.data();
  const double *xf = (nall > 0) ? x[0] : nullptr;
  const double *area = vol, *wtilde = wsum;
  double *q = qdot, *qr = qrate;
  bool any_linear = false;
  for (int a = 1; a <= atom->ntypes; a++)
    for (int b = 1; b <= atom->ntypes; b++) any_linear = any_linear || linear[a][b];

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = xf[3 * i], yi = xf[3 * i + 1];
    const double ti = temp[i];
    const double *lam_i = lam[itype];
    const int *linear_i = linear[itype];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *geom = geometry_i;
    double *weight = weights;
    geometry_i += NGEOM * jnum;
    if (STORE) weights += 2 * jnum;
    double qi = 0.0, ri = 0.0;

    // the pairs of atom i; GENERAL: with mirror images (atoms within the support of the
    // axis) or distance-dependent conductivities, else a loop the compiler vectorises
    auto pairs = [&](auto general) {
      constexpr bool GENERAL = decltype(general)::value;
#pragma omp simd reduction(+ : qi, ri) if (!GENERAL)
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double xj = xf[3 * j];
        const double delx = xi - xj;
        const double dely = yi - xf[3 * j + 1];
        const double rsq = delx * delx + dely * dely;
        const int jtype = type[j];

        // weights of the direct pair and, next to the axis, of the partner's mirror image
        // (kernel derivatives from compute_weights of this step, 0 beyond the support: a
        // listed pair outside it adds zeros, which keeps the loop free of branches)
        const double fdr = geom[NGEOM * jj];
        const double g = gs * fdr * rsq / (rsq + etah2);
        double gi = g, gj = g;
        if (!CONSERVE && AXISYM) {
          gi += fdr * delx / xi;
          gj -= fdr * delx / xj;
        }
        if (CONSERVE && AXISYM) {
          gi *= 0.5 * (xi + xj);
          gj = gi;
        }
        if (GENERAL && AXISYM) {
          const double sx = xi + xj;
          const double rsqm = sx * sx + dely * dely;
          if (rsqm < cutsq_k) {
            const double fdrm = kernel.dwdr_over_r(sqrt(rsqm));
            const double gm = gs * fdrm * rsqm / (rsqm + etah2);
            if (CONSERVE) {
              // radius at the midpoint of the segment to the mirror image
              const double gmr = gm * 0.5 * fabs(delx);
              gi += gmr;
              gj += gmr;
            } else {
              gi += gm + fdrm * sx / xi;
              gj += gm + fdrm * sx / xj;
            }
          }
        }
        if (CONSERVE) {
          const double c = 2.0 / (wtilde[i] + wtilde[j]);
          gi *= c;
          gj *= c;
        }

        double li = lam_i[jtype], lj = li;
        if (GENERAL && linear_i[jtype]) {
          const double lami = mat[itype].conduction.lambda, lamj = mat[jtype].conduction.lambda;
          const double r = sqrt(rsq);
          li = interface_conductivity(InterfaceRule::LINEAR, lami, lamj, r, cut);
          lj = interface_conductivity(InterfaceRule::LINEAR, lamj, lami, r, cut);
        }

        const double ai = li * area[j] * gi, aj = lj * area[i] * gj;
        const double dtij = temp[j] - ti;
        qi += ai * dtij;
        ri += fabs(ai);
        if (newton_pair || j < nlocal) {
          q[j] -= aj * dtij;
          qr[j] += fabs(aj);
        }
        if (STORE) {
          weight[2 * jj] = ai;
          weight[2 * jj + 1] = aj;
        }
      }
    };
    if ((AXISYM && xi < cut) || any_linear)
      pairs(std::true_type());
    else
      pairs(std::false_type());
    qdot[i] += qi;
    qrate[i] += ri;
  }
  rate_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   conduction sums with the pair weights stored by compute_heat<..., 1>
------------------------------------------------------------------------- */

void PairAxisph::apply_stencil()
{
  const double *temp = fix->temperature();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  for (int i = 0; i < nall; i++) qdot[i] = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double *weight = stencil.data();

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double ti = temp[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double qi = 0.0;
    for (int jj = 0; jj < jnum; jj++, weight += 2) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dtij = temp[j] - ti;
      qi += weight[0] * dtij;
      if (newton_pair || j < nlocal) qdot[j] -= weight[1] * dtij;
    }
    qdot[i] += qi;
  }
}

/* ----------------------------------------------------------------------
   dT/dt of owned atoms for the current temperatures (owned and ghost) with
   the pair weights of this step: a stage of a super time step
------------------------------------------------------------------------- */

void PairAxisph::conduction_stage()
{
  apply_stencil();
  finish_heat(false);
}

/* ----------------------------------------------------------------------
   complete the conduction sums: dT_i/dt = q_i / (rho_i C_V); the rate of
   atom i, sum_j |a_ij|, is scaled alike where it was evaluated
------------------------------------------------------------------------- */

void PairAxisph::finish_heat(bool with_rate)
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double *rho = fix->density();
  const bool rate = with_rate && (rate_step == update->ntimestep);

  if (force->newton_pair) {
    communicate(qdot, true);
    if (rate) communicate(qrate, true);
  }

  if (rate) {
    rate_max = 0.0;
    rate_tag = 0;
  }
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    double scale = 1.0 / (rho[i] * mat[type[i]].cv);
    if (heat_form == CONSERVATIVE && axisym) scale /= x[i][0];
    if (heat_form == SHEPARD) scale /= wsum[i];
    dtemp[i] = qdot[i] * scale;
    if (rate && qrate[i] * scale > rate_max) {
      rate_max = qrate[i] * scale;
      rate_tag = tag[i];
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairAxisph::communicate(double *array, bool reverse, int stride, int first, int count)
{
  comm_array = array;
  comm_stride = stride;
  comm_first = first;
  comm_count = (count < 0) ? stride - first : count;
  if (reverse)
    comm->reverse_comm(this, comm_count);
  else
    comm->forward_comm(this, comm_count);
  comm_array = nullptr;
}

int PairAxisph::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const double *row = comm_array + comm_stride * list[i] + comm_first;
    for (int k = 0; k < comm_count; k++) buf[m++] = row[k];
  }
  return m;
}

void PairAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *row = comm_array + comm_stride * i + comm_first;
    for (int k = 0; k < comm_count; k++) row[k] = buf[m++];
  }
}

int PairAxisph::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    const double *row = comm_array + comm_stride * i + comm_first;
    for (int k = 0; k < comm_count; k++) buf[m++] = row[k];
  }
  return m;
}

void PairAxisph::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    double *row = comm_array + comm_stride * list[i] + comm_first;
    for (int k = 0; k < comm_count; k++) row[k] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double PairAxisph::memory_usage()
{
  const double per_atom = 6.0 + NACC + (mech_flag ? 4.0 + NSUM + 5.0 + 3.0 + 3.0 + NPD : 0.0);
  return (per_atom * nmax + (double) stencil.capacity() + (double) geometry.capacity()) *
      sizeof(double) + (double) contact_pairs.capacity() * sizeof(ContactPair);
}
