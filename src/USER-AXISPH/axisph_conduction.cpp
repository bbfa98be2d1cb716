/* ----------------------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#include "axisph_conduction.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include "axisph_contact_heat.h"
#include "axisph_dispatch.h"
#include "axisph_halo.h"
#include "axisph_material.h"
#include "axisph_mirror.h"

#include <cmath>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Axisph;

// columns of q: the conduction sum and the sum of the absolute weights
enum { Q_SUM, Q_RATE, NQ };

/* ---------------------------------------------------------------------- */

Conduction::Conduction(LAMMPS *lmp) : Pointers(lmp) {}

Conduction::~Conduction()
{
  memory->destroy(q);
  memory->destroy(dtemp);
}

/* ---------------------------------------------------------------------- */

void Conduction::init(const Settings &settings, const std::vector<Material> &materials,
                      const std::vector<std::vector<const ContactHeat *>> &interfaces,
                      const std::vector<std::vector<int>> &gated, const CubicSpline2D &kernel,
                      bool axisymmetric)
{
  set = settings;
  kern = kernel;
  axisym = axisymmetric;
  mats = &materials;
  gscale = set.moment_correction ? 1.0 / kern.conduction_moment(set.eta) : 1.0;

  const int n = static_cast<int>(materials.size());
  lam.assign(n, std::vector<double>(n, 0.0));
  rules.assign(n, std::vector<const ContactHeat *>(n, nullptr));
  gate.assign(n, std::vector<double>(n, 0.0));
  any_rule = any_gate = false;
  const ContactHeatHarmonic harmonic;
  for (int i = 1; i < n; i++)
    for (int j = 1; j < n; j++) {
      const double li = materials[i].conductivity, lj = materials[j].conductivity;
      const ContactHeat *rule = interfaces[i][j];
      if (i == j)
        lam[i][j] = li;
      else if (rule && !rule->distance_dependent())
        lam[i][j] = rule->conductivity(li, lj, 0.0, kern.cut);
      else
        lam[i][j] = harmonic.conductivity(li, lj, 0.0, kern.cut);
      if (i != j && rule && rule->distance_dependent()) {
        rules[i][j] = rule;
        any_rule = true;
      }
      if (i != j && gated[i][j]) {
        gate[i][j] = 1.0;
        any_gate = true;
      }
    }
}

/* ---------------------------------------------------------------------- */

void Conduction::grow(int n)
{
  if (n <= nmax) return;
  nmax = n;
  memory->destroy(q);
  memory->destroy(dtemp);
  memory->create(q, nmax, NQ, "axisph:conduction_sums");
  memory->create(dtemp, nmax, "axisph:dtemp");
}

/* ---------------------------------------------------------------------- */

void Conduction::compute(const PairList *neighbors, const double *fdr, const double *area,
                         const double *wtilde, const double *spread, const double *rho,
                         const double *temp, bool store, Halo &halo)
{
  list = neighbors;
  const bool conserve = (set.form == CONSERVATIVE);
  const PairArrays arrays{nullptr, 0, nullptr, nullptr, area, wtilde, spread, temp};
  dispatch(
      [&](auto axis, auto cons, auto keep, auto gated) {
        pair_weights<decltype(axis)::value, decltype(cons)::value, decltype(keep)::value,
                     decltype(gated)::value>(list, fdr, arrays);
      },
      axisym, conserve, store, any_gate && spread);
  last_compute = update->ntimestep;
  finish(list, wtilde, rho, true, halo);
}

void Conduction::apply(const PairList *neighbors, const double *wtilde, const double *rho,
                       const double *temp, Halo &halo)
{
  list = neighbors;
  apply_stencil(list, temp);
  finish(list, wtilde, rho, false, halo);
}

/* ----------------------------------------------------------------------
   the pair weights of eq. 10 (interface eqs. 17-19) and the conduction sums
   CONSERVE: q_i = (1/r_i) sum_j lam S_j rbar_ij (T_j - T_i) g_ij 2/(W~_i + W~_j)
     with rbar_ij the radius at the middle of the pair, (r_i + r_j)/2 for the direct
     pair and |r_i - r_j|/2 for the mirror image: the pair terms are antisymmetric
     and the total heat sum_i m_i C_V T_i is conserved to round-off
   else: q_i = (1/W~_i) sum_j lam S_j (T_j - T_i) [g_ij + (1/r_i) dw_ji/dr_i]
     as printed in the paper
   g_ij = 2 (r_ji . grad_i w_ji) / (r_ji^2 + eta h^2), divided by its second moment
   (conduction_moment) unless etacorr no, so that the effective conductivity is lam;
   fdr: (dw/dr)/r of each listed pair (0 beyond the support)
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool STORE, bool GATE>
void Conduction::pair_weights(const PairList *list, const double *fdr, const PairArrays &arrays)
{
  const double *x = atom->x[0];
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) q[i][Q_SUM] = q[i][Q_RATE] = 0.0;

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

  // GENERAL: with mirror images (atoms within the support of the axis) or
  // distance-dependent conductivities, else a branch-free loop
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int jnum = numneigh[i];
    PairArrays in = arrays;
    in.jlist = firstneigh[i];
    in.jnum = jnum;
    in.fdr = fdr;
    in.weights = weights;
    if ((AXISYM && x[3 * i] < kern.cut) || any_rule)
      atom_weights<AXISYM, CONSERVE, STORE, GATE, true>(i, in);
    else
      atom_weights<AXISYM, CONSERVE, STORE, GATE, false>(i, in);
    fdr += jnum;
    if (STORE) weights += 2 * jnum;
  }
}

/* ----------------------------------------------------------------------
   the conduction weights (a_ij, a_ji) of atom i with its listed partners,
   their sums into q of both atoms, and the weights into the stencil (STORE);
   a listed pair outside the support has fdr = 0 and adds zeros, which keeps
   the loop free of branches
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool STORE, bool GATE, bool GENERAL>
void Conduction::atom_weights(int i, const PairArrays &in)
{
  const double *xf = atom->x[0];
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double cut = kern.cut;
  const std::vector<Material> &mat = *mats;
  const int itype = type[i];
  const double xi = xf[3 * i], yi = xf[3 * i + 1];
  const double *temp = in.temp, *area = in.area, *wtilde = in.wtilde, *fdr = in.fdr;
  const int *jlist = in.jlist;
  const int jnum = in.jnum;
  double *weights = in.weights;
  const double ti = temp[i];
  const double *lam_i = lam[itype].data();
  const double *gate_i = gate[itype].data();
  const double *spread = in.spread;
  const bool touching_i = GATE && spread[i] > 0.0;
  const ContactHeat *const *rule_i = rules[itype].data();
  double *qf = q[0];
  const WeightGeometry geometry{kern, set.eta * kern.h * kern.h, -2.0 * gscale};
  double qi = 0.0, ri = 0.0;

#pragma omp simd reduction(+ : qi, ri) if (!GENERAL)
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double xj = xf[3 * j];
    const double delx = xi - xj;
    const double dely = yi - xf[3 * j + 1];
    const double rsq = delx * delx + dely * dely;
    const int jtype = type[j];
    double gi, gj;
    geometric_weights<AXISYM, CONSERVE, GENERAL>(geometry, xi, xj, delx, dely, rsq, fdr[jj], gi,
                                                 gj);
    if (CONSERVE) {
      const double c = 2.0 / (wtilde[i] + wtilde[j]);
      gi *= c;
      gj *= c;
    }
    if (GATE) {
      // an interface pair conducts only where both bodies touch
      const double open = (gate_i[jtype] == 0.0 || (touching_i && spread[j] > 0.0)) ? 1.0 : 0.0;
      gi *= open;
      gj *= open;
    }

    double li = lam_i[jtype], lj = li;
    if (GENERAL && rule_i[jtype]) {
      const double lami = mat[itype].conductivity, lamj = mat[jtype].conductivity;
      const double r = sqrt(rsq);
      li = rule_i[jtype]->conductivity(lami, lamj, r, cut);
      lj = rule_i[jtype]->conductivity(lamj, lami, r, cut);
    }

    const double ai = li * area[j] * gi, aj = lj * area[i] * gj;
    const double dtij = temp[j] - ti;
    qi += ai * dtij;
    ri += fabs(ai);
    if (newton_pair || j < nlocal) {
      qf[NQ * j + Q_SUM] -= aj * dtij;
      qf[NQ * j + Q_RATE] += fabs(aj);
    }
    if (STORE) {
      weights[2 * jj] = ai;
      weights[2 * jj + 1] = aj;
    }
  }
  q[i][Q_SUM] += qi;
  q[i][Q_RATE] += ri;
}

/* ----------------------------------------------------------------------
   the weights of a pair per conductivity and area, before the Shepard
   factor: g of the direct pair and, next to the axis (GENERAL), of the
   partner's mirror image, with the radius weights of the form
------------------------------------------------------------------------- */

template <bool AXISYM, bool CONSERVE, bool GENERAL>
inline void Conduction::geometric_weights(const WeightGeometry &w, double xi, double xj,
                                          double delx, double dely, double rsq, double fd,
                                          double &gi, double &gj)
{
  const double g = w.gs * fd * rsq / (rsq + w.etah2);
  gi = gj = g;
  if (!CONSERVE && AXISYM) {
    gi += fd * delx / xi;
    gj -= fd * delx / xj;
  }
  if (CONSERVE && AXISYM) {
    gi *= 0.5 * (xi + xj);
    gj = gi;
  }
  if (!(GENERAL && AXISYM)) return;
  const MirrorImage image(xi, xj, dely);
  if (image.rsq >= w.kernel.cutsq) return;
  const double fdrm = w.kernel.dwdr_over_r(sqrt(image.rsq));
  const double gm = w.gs * fdrm * image.rsq / (image.rsq + w.etah2);
  if (CONSERVE) {
    // radius at the midpoint of the segment to the mirror image
    const double gmr = gm * 0.5 * fabs(delx);
    gi += gmr;
    gj += gmr;
  } else {
    gi += gm + fdrm * image.dr / xi;
    gj += gm + fdrm * image.dr / xj;
  }
}

/* ---------------------------------------------------------------------- */

void Conduction::apply_stencil(const PairList *list, const double *temp)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  for (int i = 0; i < nall; i++) q[i][Q_SUM] = 0.0;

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
      if (newton_pair || j < nlocal) q[j][Q_SUM] -= weight[1] * dtij;
    }
    q[i][Q_SUM] += qi;
  }
}

/* ----------------------------------------------------------------------
   dT_i/dt = q_i / (rho_i C_V) (divided by r_i or W~_i, see pair_weights);
   with_rate: the largest rate sum_j |a_ij| of an owned atom, scaled alike
------------------------------------------------------------------------- */

void Conduction::finish(const PairList *list, const double *wtilde, const double *rho,
                        bool with_rate, Halo &halo)
{
  const double *const *x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const std::vector<Material> &mat = *mats;

  if (force->newton_pair) halo.reverse(q[0], NQ, Q_SUM, with_rate ? 2 : 1);
  if (with_rate) {
    rate_local = 0.0;
    rate_tag = 0;
  }
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    double scale = 1.0 / (rho[i] * mat[type[i]].cv);
    if (set.form == CONSERVATIVE && axisym) scale /= x[i][0];
    if (set.form == SHEPARD) scale /= wtilde[i];
    dtemp[i] = q[i][Q_SUM] * scale;
    if (with_rate && q[i][Q_RATE] * scale > rate_local) {
      rate_local = q[i][Q_RATE] * scale;
      rate_tag = tag[i];
    }
  }
}

/* ---------------------------------------------------------------------- */

double Conduction::largest_rate(tagint &atom_tag) const
{
  struct {
    double value;
    int rank;
  } in{rate_local, comm->me}, out{0.0, 0};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  atom_tag = rate_tag;
  MPI_Bcast(&atom_tag, 1, MPI_LMP_TAGINT, out.rank, world);
  return out.value;
}

int Conduction::subcycles(double dt, double tau2)
{
  if (tau2 <= 0.0) return 1;
  return std::max(1, static_cast<int>(ceil(dt / tau2 * (1.0 - 1.0e-12))));
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   subcycle: n = ceil(dt / tau_2) explicit steps of dt / n
   rkl2: the second-order Runge-Kutta-Legendre super time step (Meyer,
     Balsara, Aslam, J. Comput. Phys. 257, 2014) with s stages, s the
     smallest with dt <= dt_e (s^2 + s - 2) / 4, where dt_e = 1 / max_i
     sum_j |a_ij| is the Gershgorin bound of the explicit step
------------------------------------------------------------------------- */

void Conduction::step(Scheme scheme, double dt, double tau2, double *temp, int groupbit,
                      const double *wtilde, const double *rho, Halo &halo)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  ycur.resize(nlocal);
  if (scheme == EXPLICIT) {
    nstages = 0;
    for (int i = 0; i < nlocal; i++) ycur[i] = (mask[i] & groupbit) ? dt * dtemp[i] : 0.0;
    return;
  }

  t0.resize(nlocal);
  l0.resize(nlocal);
  yprev.resize(nlocal);
  for (int i = 0; i < nlocal; i++) {
    t0[i] = temp[i];
    l0[i] = dtemp[i];
  }
  // the operator at the temperatures ycur, into dtemp
  auto evaluate = [&]() {
    for (int i = 0; i < nlocal; i++) temp[i] = ycur[i];
    halo.forward(temp);
    apply(list, wtilde, rho, temp, halo);
  };

  if (scheme == SUBCYCLE) {
    nstages = subcycles(dt, tau2);
    const double h = dt / nstages;
    for (int i = 0; i < nlocal; i++) ycur[i] = t0[i] + ((mask[i] & groupbit) ? h * l0[i] : 0.0);
    for (int k = 1; k < nstages; k++) {
      evaluate();
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) ycur[i] += h * dtemp[i];
    }
  } else {
    tagint unused;
    const double rate_max = largest_rate(unused);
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
  }
  for (int i = 0; i < nlocal; i++) {
    ycur[i] -= t0[i];
    temp[i] = t0[i];
  }
}

