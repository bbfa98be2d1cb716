/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   SPH sums of the paper's eqs. 8-10 and 17-19 over a half neighbour list.
   x is the radius r and y the axial coordinate z.  In axisymmetric mode
   every pair near the axis also interacts with the mirror image of its
   partner across r = 0, which removes the kernel deficiency there.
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

using namespace LAMMPS_NS;
using namespace Axisph;

// regularisation of the conduction sum: r^2 + eta h^2 (eq. 10)
static constexpr double DEFAULT_ETA = 0.01;
static constexpr double DEFAULT_HFAC = 2.0;

/* ---------------------------------------------------------------------- */

PairAxisph::PairAxisph(LAMMPS *lmp) :
    Pair(lmp), fix(nullptr), contact(nullptr), linear(nullptr), lam(nullptr), nmax(0),
    vol(nullptr), wsum(nullptr), qdot(nullptr), qrate(nullptr), dtemp(nullptr), comm_array(nullptr)
{
  single_enable = 0;
  restartinfo = 0;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;
  comm_forward = 1;
  comm_reverse = 1;
  hfac = DEFAULT_HFAC;
  eta = DEFAULT_ETA;
  eta_correct = 1;
  gscale = 1.0;
  heat_form = CONSERVATIVE;
  default_rule = InterfaceRule::HARMONIC;
  heat_flag = 0;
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
  memory->destroy(vol);
  memory->destroy(wsum);
  memory->destroy(qdot);
  memory->destroy(qrate);
  memory->destroy(dtemp);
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
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, std::string("pair_style axisph ") + arg[iarg], error);
    const std::string key = arg[iarg];
    if (key == "hfac") {
      hfac = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (hfac <= 0.0) error->all(FLERR, "Pair style axisph: hfac must be > 0, got {}", hfac);
    } else if (key == "heatflux") {
      const std::string form = arg[iarg + 1];
      if (form == "conservative")
        heat_form = CONSERVATIVE;
      else if (form == "shepard")
        heat_form = SHEPARD;
      else
        error->all(FLERR, "Pair style axisph: heatflux must be conservative or shepard, got {}",
                   form);
    } else if (key == "eta") {
      eta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (eta < 0.0) error->all(FLERR, "Pair style axisph: eta must be >= 0, got {}", eta);
    } else if (key == "etacorr") {
      eta_correct = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "interface") {
      default_rule = parse_interface_rule(lmp, arg[iarg + 1]);
    } else {
      error->all(FLERR, "Unknown pair_style axisph keyword: {}", key);
    }
    iarg += 2;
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

  heat_flag = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    if (mat[i].conduction.active()) heat_flag = 1;

  // kernel sums can be kept between steps only if no fix moves atoms
  static_positions = 1;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->time_integrate && ifix != fix) static_positions = 0;
  weights_step = -1;

  if (neighbor->skin > kernel.cut)
    error->warning(FLERR,
                   "Pair style axisph: neighbor skin {:.4g} exceeds the kernel support 2h = {:.4g}; "
                   "neighbour lists will be much larger than needed (set e.g. neighbor {:.3g} bin)",
                   neighbor->skin, kernel.cut, 0.1 * kernel.cut);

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
  memory->destroy(vol);
  memory->destroy(wsum);
  memory->destroy(qdot);
  memory->destroy(qrate);
  memory->destroy(dtemp);
  memory->create(vol, nmax, "pair:vol");
  memory->create(wsum, nmax, "pair:wsum");
  memory->create(qdot, nmax, "pair:qdot");
  memory->create(qrate, nmax, "pair:qrate");
  memory->create(dtemp, nmax, "pair:dtemp");
  weights_step = -1;
}

/* ---------------------------------------------------------------------- */

void PairAxisph::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_work_arrays();
  if (!weights_current()) compute_weights();

  if (!heat_flag) return;

  // the conduction rates depend on positions only: evaluate them with the kernel sums
  const int rate = (weights_step == update->ntimestep) ? 1 : 0;
  const int form = 4 * axisym + 2 * (heat_form == CONSERVATIVE) + rate;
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
  const double *rmass = atom->rmass;
  const double *rho = fix->density();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double cut = kernel.cut, cutsq_k = kernel.cutsq;

  for (int i = 0; i < nall; i++) {
    vol[i] = rmass[i] / (rho[i] * (axisym ? x[i][0] : 1.0));
    wsum[i] = 0.0;
  }

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double w0 = kernel.value(0.0);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1];
    double wi = w0 * vol[i];
    if (axisym && 2.0 * xi < cut) wi += kernel.value(2.0 * xi) * vol[i];

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double rsq = delx * delx + dely * dely;
      if (rsq >= cutsq_k) continue;
      double w = kernel.value(sqrt(rsq));
      if (axisym) {
        const double sx = xi + x[j][0];
        const double rsqm = sx * sx + dely * dely;
        if (rsqm < cutsq_k) w += kernel.value(sqrt(rsqm));
      }
      wi += w * vol[j];
      if (newton_pair || j < nlocal) wsum[j] += w * vol[i];
    }
    wsum[i] += wi;
  }

  if (newton_pair) communicate(wsum, true);
  communicate(wsum, false);
  weights_step = update->ntimestep;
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

template <int AXISYM, int CONSERVE, int RATE> void PairAxisph::compute_heat()
{
  double **x = atom->x;
  const int *type = atom->type;
  const double *temp = fix->temperature();
  const double *rho = fix->density();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double cut = kernel.cut, cutsq_k = kernel.cutsq;
  const double etah2 = eta * kernel.h * kernel.h;
  const double gs = -2.0 * gscale;

  for (int i = 0; i < nall; i++) qdot[i] = 0.0;
  if (RATE)
    for (int i = 0; i < nall; i++) qrate[i] = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1];
    const double ti = temp[i];
    const double *lam_i = lam[itype];
    const int *linear_i = linear[itype];
    double qi = 0.0, ri = 0.0;

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double xj = x[j][0];
      const double delx = xi - xj;
      const double dely = yi - x[j][1];
      const double rsq = delx * delx + dely * dely;
      if (rsq >= cutsq_k) continue;
      const int jtype = type[j];

      // weights of the direct pair and, next to the axis, of the partner's mirror image
      const double r = sqrt(rsq);
      const double fdr = kernel.dwdr_over_r(r);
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
      if (AXISYM) {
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
        const double c = 2.0 / (wsum[i] + wsum[j]);
        gi *= c;
        gj *= c;
      }

      double li = lam_i[jtype], lj = li;
      if (linear_i[jtype]) {
        const double lami = mat[itype].conduction.lambda, lamj = mat[jtype].conduction.lambda;
        li = interface_conductivity(InterfaceRule::LINEAR, lami, lamj, r, cut);
        lj = interface_conductivity(InterfaceRule::LINEAR, lamj, lami, r, cut);
      }

      const double ai = li * vol[j] * gi, aj = lj * vol[i] * gj;
      const double dtij = temp[j] - ti;
      qi += ai * dtij;
      if (newton_pair || j < nlocal) qdot[j] -= aj * dtij;
      if (RATE) {
        ri += fabs(ai);
        if (newton_pair || j < nlocal) qrate[j] += fabs(aj);
      }
    }
    qdot[i] += qi;
    if (RATE) qrate[i] += ri;
  }

  if (newton_pair) {
    communicate(qdot, true);
    if (RATE) communicate(qrate, true);
  }

  // dT_i/dt = q_i / (rho_i C_V); the rate of atom i is the sum of its weights, scaled alike
  rate_max = 0.0;
  rate_tag = 0;
  const tagint *tag = atom->tag;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    double scale = 1.0 / (rho[i] * mat[type[i]].cv);
    if (CONSERVE && AXISYM) scale /= x[i][0];
    if (!CONSERVE) scale /= wsum[i];
    dtemp[i] = qdot[i] * scale;
    if (RATE) {
      qrate[i] *= scale;
      if (qrate[i] > rate_max) {
        rate_max = qrate[i];
        rate_tag = tag[i];
      }
    }
  }
  if (RATE) rate_step = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void PairAxisph::communicate(double *array, bool reverse)
{
  comm_array = array;
  if (reverse)
    comm->reverse_comm(this);
  else
    comm->forward_comm(this);
  comm_array = nullptr;
}

int PairAxisph::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int i = 0; i < n; i++) buf[i] = comm_array[list[i]];
  return n;
}

void PairAxisph::unpack_forward_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) comm_array[first + i] = buf[i];
}

int PairAxisph::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) buf[i] = comm_array[first + i];
  return n;
}

void PairAxisph::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; i++) comm_array[list[i]] += buf[i];
}

/* ---------------------------------------------------------------------- */

double PairAxisph::memory_usage()
{
  return 5.0 * nmax * sizeof(double);
}
