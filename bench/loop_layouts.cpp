// Two pair passes of pair_style axisph in three loop layouts, timed on one core.
//
//   half:    the plugin's layout: each pair once (half list), the partner's sums
//            scattered by index
//   full:    each atom sums its own pairs (full list): no scatters, twice the pairs
//   nostore: the half list without the partner's sums (a wrong result): the cost of the
//            pass were the scatters free, a bound for any reordering of the stores
//
// Square lattice of n x n particles (spacing 1, a small jitter), cubic spline of
// h = 2 (support 4), neighbour lists with a skin of 0.2, atoms in row order (as LAMMPS's
// spatial sort leaves them). Each pass sums W, W of its own body, the moment matrix (3) and
// the raw velocity gradient (4) of every atom and stores (dw/dr)/r of each listed pair, as
// PairAxisph::weight_pairs does for atoms away from the axis (nine sums per atom). The
// momentum pass has the arithmetic of PairAxisph::own_body_forces (corrected gradients of
// both atoms, stresses of both, the artificial viscosity) on a row of 12 per-atom values
// and three sums per atom (two force components, the viscous heat). Prints one JSON object.
//
// Built and run by bench/loop_layouts.py with the plugin's compiler flags.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr int NSUM = 9;

struct Kernel {
  double hinv = 0.5;
  double norm = 10.0 / (7.0 * M_PI) * 0.25;
  double cutsq = 16.0;

  void eval(double r, double &w, double &fdr) const
  {
    const double nu = r * hinv;
    const double c = norm * hinv * hinv;
    const double s = (nu < 2.0) ? 2.0 - nu : 0.0;
    const double w_inner = norm * (1.0 - nu * nu * (1.5 - 0.75 * nu));
    const double f_inner = c * (-3.0 + 2.25 * nu);
    w = (nu < 1.0) ? w_inner : 0.25 * norm * s * s * s;
    fdr = (nu < 1.0) ? f_inner : -0.75 * c * s * s / nu;
  }
};

struct Lattice {
  int natoms = 0;
  std::vector<double> x, v, area;
  std::vector<int> type;
  int contact[3][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}};
};

struct NeighList {
  std::vector<int> first, num, pairs;
  long npairs() const { return static_cast<long>(pairs.size()); }
};

Lattice make_lattice(int n)
{
  Lattice lat;
  lat.natoms = n * n;
  lat.x.resize(3 * lat.natoms);
  lat.v.resize(3 * lat.natoms);
  lat.area.resize(lat.natoms);
  lat.type.assign(lat.natoms, 1);
  for (int row = 0; row < n; row++)
    for (int col = 0; col < n; col++) {
      const int k = row * n + col;
      lat.x[3 * k] = col + 0.5 + 1.0e-3 * ((7 * k) % 13);
      lat.x[3 * k + 1] = row + 1.0e-3 * ((5 * k) % 11);
      lat.v[3 * k] = 0.01 * std::sin(k);
      lat.v[3 * k + 1] = 0.02 * std::cos(k);
      lat.area[k] = 1.0 + 0.01 * (k % 3);
      if (row < n / 2) lat.type[k] = 2;
    }
  return lat;
}

// binned list within cutoff `reach`; full = every partner, else each pair once (j > i)
NeighList build(const Lattice &lat, double reach, bool full)
{
  double xmax = 0.0, ymax = 0.0;
  for (int i = 0; i < lat.natoms; i++) {
    xmax = std::max(xmax, lat.x[3 * i]);
    ymax = std::max(ymax, lat.x[3 * i + 1]);
  }
  const int nbx = static_cast<int>(xmax / reach) + 1, nby = static_cast<int>(ymax / reach) + 1;
  std::vector<std::vector<int>> bins(nbx * nby);
  for (int i = 0; i < lat.natoms; i++)
    bins[static_cast<int>(lat.x[3 * i + 1] / reach) * nbx + static_cast<int>(lat.x[3 * i] / reach)]
        .push_back(i);

  NeighList list;
  list.first.resize(lat.natoms);
  list.num.resize(lat.natoms);
  const double reachsq = reach * reach;
  for (int i = 0; i < lat.natoms; i++) {
    const int bx = static_cast<int>(lat.x[3 * i] / reach);
    const int by = static_cast<int>(lat.x[3 * i + 1] / reach);
    list.first[i] = static_cast<int>(list.pairs.size());
    for (int dy = -1; dy <= 1; dy++)
      for (int dx = -1; dx <= 1; dx++) {
        const int cx = bx + dx, cy = by + dy;
        if (cx < 0 || cy < 0 || cx >= nbx || cy >= nby) continue;
        for (const int j : bins[cy * nbx + cx]) {
          if (j == i || (!full && j < i)) continue;
          const double ddx = lat.x[3 * i] - lat.x[3 * j], ddy = lat.x[3 * i + 1] - lat.x[3 * j + 1];
          if (ddx * ddx + ddy * ddy < reachsq) list.pairs.push_back(j);
        }
      }
    list.num[i] = static_cast<int>(list.pairs.size()) - list.first[i];
  }
  return list;
}

// STORE = 1: the partner's sums too (half list); FULL = 1: the self term added (full list)
template <int STORE, int FULL>
void kernel_sums(const Lattice &lat, const NeighList &list, const Kernel &kern,
                 std::vector<double> &sums, std::vector<double> &fdr_of)
{
  const double *x = lat.x.data();
  const double *v = lat.v.data();
  const double *area = lat.area.data();
  const int *type = lat.type.data();
  double *acc = sums.data();
  std::fill(sums.begin(), sums.end(), 0.0);
  double w0, f0;
  kern.eval(1.0e-300, w0, f0);

  for (int i = 0; i < lat.natoms; i++) {
    const int *jlist = list.pairs.data() + list.first[i];
    double *fdr_i = fdr_of.data() + list.first[i];
    const int jnum = list.num[i];
    const int *contact_i = lat.contact[type[i]];
    const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
    const double si = area[i];
    double w_all = 0.0, w_own = 0.0, mrr = 0.0, mzz = 0.0, mrz = 0.0;
    double gzz = 0.0, grr = 0.0, gzr = 0.0, grz = 0.0;
#pragma omp simd reduction(+ : w_all, w_own, mrr, mzz, mrz, gzz, grr, gzr, grz)
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj];
      const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
      const double sj = area[j];
      const double same = contact_i[type[j]] ? 0.0 : 1.0;
      double w, fdr;
      kern.eval(std::sqrt(dr * dr + dz * dz), w, fdr);
      fdr_i[jj] = fdr;
      const double dvr = v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
      const double c = same * fdr;
      const double m0 = -c * dr * dr, m1 = -c * dz * dz, m2 = -c * dr * dz;
      const double g0 = c * dvz * dz, g1 = c * dvr * dr, g2 = c * dvz * dr, g3 = c * dvr * dz;
      w_all += w * sj;
      w_own += same * w * sj;
      mrr += sj * m0;
      mzz += sj * m1;
      mrz += sj * m2;
      gzz += sj * g0;
      grr += sj * g1;
      gzr += sj * g2;
      grz += sj * g3;
      if (STORE) {
        double *row = acc + NSUM * j;
        row[0] += si * w;
        row[1] += si * same * w;
        row[2] += si * m0;
        row[3] += si * m1;
        row[4] += si * m2;
        row[5] += si * g0;
        row[6] += si * g1;
        row[7] += si * g2;
        row[8] += si * g3;
      }
    }
    double *row = acc + NSUM * i;
    const double self = FULL ? w0 * si : 0.0;
    row[0] += w_all + self;
    row[1] += w_own + self;
    row[2] += mrr;
    row[3] += mzz;
    row[4] += mrz;
    row[5] += gzz;
    row[6] += grr;
    row[7] += gzr;
    row[8] += grz;
  }
  if (!FULL)
    for (int i = 0; i < lat.natoms; i++) {
      acc[NSUM * i] += w0 * area[i];
      acc[NSUM * i + 1] += w0 * area[i];
    }
}

// per-atom row of the momentum pass: L (3), stress (3), radius, sound speed, density, area
constexpr int NPD = 12;
constexpr int NFORCE = 3;

std::vector<double> momentum_rows(const Lattice &lat)
{
  std::vector<double> pd(NPD * lat.natoms);
  for (int i = 0; i < lat.natoms; i++) {
    double *row = pd.data() + NPD * i;
    row[0] = 1.0 + 0.01 * (i % 5);
    row[1] = 1.0 - 0.01 * (i % 7);
    row[2] = 0.001 * (i % 3);
    row[3] = -1.0 - 0.1 * std::sin(i);
    row[4] = -0.9 + 0.1 * std::cos(i);
    row[5] = 0.05 * std::sin(2.0 * i);
    row[6] = lat.x[3 * i];
    row[7] = 5.0;
    row[8] = 1.0 + 0.001 * (i % 11);
    row[9] = lat.area[i];
  }
  return pd;
}

template <int STORE>
void momentum_sums(const Lattice &lat, const NeighList &list, const std::vector<double> &pdv,
                   const std::vector<double> &fdr_of, std::vector<double> &sums)
{
  const double *x = lat.x.data();
  const double *v = lat.v.data();
  const double *pd = pdv.data();
  const int *type = lat.type.data();
  double *acc = sums.data();
  std::fill(sums.begin(), sums.end(), 0.0);
  const double alpha = 1.0, beta = 2.0, eps = 0.01, h = 2.0;

  for (int i = 0; i < lat.natoms; i++) {
    const int *jlist = list.pairs.data() + list.first[i];
    const double *fdr_i = fdr_of.data() + list.first[i];
    const int jnum = list.num[i];
    const int *contact_i = lat.contact[type[i]];
    const double xi = x[3 * i], yi = x[3 * i + 1], vri = v[3 * i], vzi = v[3 * i + 1];
    const int pa = NPD * i;
    const double va = pd[pa + 9];
    double fz = 0.0, fr = 0.0, heat = 0.0;
#pragma omp simd reduction(+ : fz, fr, heat)
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj];
      const int pb = NPD * j;
      const double dr = xi - x[3 * j], dz = yi - x[3 * j + 1];
      const double dvr = v[3 * j] - vri, dvz = v[3 * j + 1] - vzi;
      const double fdr = contact_i[type[j]] ? 0.0 : fdr_i[jj];
      const double wr = fdr * dr, wz = fdr * dz;
      const double gar = pd[pa] * wr + pd[pa + 2] * wz, gaz = pd[pa + 2] * wr + pd[pa + 1] * wz;
      const double gbr = pd[pb] * wr + pd[pb + 2] * wz, gbz = pd[pb + 2] * wr + pd[pb + 1] * wz;
      const double ar = pd[pa + 4] * gar + pd[pa + 5] * gaz, az = pd[pa + 5] * gar + pd[pa + 3] * gaz;
      const double br = pd[pb + 4] * gbr + pd[pb + 5] * gbz, bz = pd[pb + 5] * gbr + pd[pb + 3] * gbz;
      const double rbar = 0.5 * (pd[pa + 6] + pd[pb + 6]);
      const double c = 0.5 * (pd[pa + 7] + pd[pb + 7]), rho = 0.5 * (pd[pa + 8] + pd[pb + 8]);
      const double vdotr = dvr * dr + dvz * dz;
      const double mu = (vdotr < 0.0) ? h * vdotr / (dr * dr + dz * dz + eps * h * h) : 0.0;
      const double pi = rbar * (-alpha * c * mu + beta * mu * mu) / rho;
      const double mgr = 0.5 * (gar + gbr), mgz = 0.5 * (gaz + gbz);
      const double tr = ar + br + pi * mgr, tz = az + bz + pi * mgz;
      const double th = 0.5 * pi * (dvr * mgr + dvz * mgz);
      const double vb = pd[pb + 9];
      fz += vb * tz;
      fr += vb * tr;
      heat += vb * th;
      if (STORE) {
        double *row = acc + NFORCE * j;
        row[0] -= va * tz;
        row[1] -= va * tr;
        row[2] += va * th;
      }
    }
    double *row = acc + NFORCE * i;
    row[0] += fz;
    row[1] += fr;
    row[2] += heat;
  }
}

template <typename Pass> double best_time(int repeat, Pass pass)
{
  double best = 1.0e30;
  for (int k = 0; k < repeat; k++) {
    const auto start = std::chrono::steady_clock::now();
    pass();
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(stop - start).count());
  }
  return best;
}

}    // namespace

int main(int argc, char **argv)
{
  const int n = (argc > 1) ? std::atoi(argv[1]) : 200;
  const int repeat = (argc > 2) ? std::atoi(argv[2]) : 50;
  if (n < 10 || repeat < 1) {
    std::fprintf(stderr, "usage: loop_layouts [n >= 10] [repeat >= 1]\n");
    return 1;
  }
  const Lattice lat = make_lattice(n);
  const Kernel kern;
  const double reach = 4.2;
  const NeighList half = build(lat, reach, false), full = build(lat, reach, true);

  std::vector<double> sums_half(NSUM * lat.natoms), sums_full(NSUM * lat.natoms);
  std::vector<double> sums_bound(NSUM * lat.natoms);
  std::vector<double> fdr_half(half.npairs()), fdr_full(full.npairs());

  const auto t_half = [&] { kernel_sums<1, 0>(lat, half, kern, sums_half, fdr_half); };
  const auto t_full = [&] { kernel_sums<0, 1>(lat, full, kern, sums_full, fdr_full); };
  const auto t_bound = [&] { kernel_sums<0, 0>(lat, half, kern, sums_bound, fdr_half); };
  t_half();
  t_full();
  double deviation = 0.0, scale = 0.0;
  for (int k = 0; k < NSUM * lat.natoms; k++) {
    deviation = std::max(deviation, std::fabs(sums_half[k] - sums_full[k]));
    scale = std::max(scale, std::fabs(sums_full[k]));
  }

  const std::vector<double> pd = momentum_rows(lat);
  std::vector<double> force_half(NFORCE * lat.natoms), force_full(NFORCE * lat.natoms);
  std::vector<double> force_bound(NFORCE * lat.natoms);
  const auto m_half = [&] { momentum_sums<1>(lat, half, pd, fdr_half, force_half); };
  const auto m_full = [&] { momentum_sums<0>(lat, full, pd, fdr_full, force_full); };
  const auto m_bound = [&] { momentum_sums<0>(lat, half, pd, fdr_half, force_bound); };
  m_half();
  m_full();
  double force_deviation = 0.0, force_scale = 0.0;
  for (int k = 0; k < NFORCE * lat.natoms; k++) {
    force_deviation = std::max(force_deviation, std::fabs(force_half[k] - force_full[k]));
    force_scale = std::max(force_scale, std::fabs(force_full[k]));
  }

  // interleaved, so that a slow spell of the machine hits all layouts alike
  double best[6] = {1.0e30, 1.0e30, 1.0e30, 1.0e30, 1.0e30, 1.0e30};
  for (int k = 0; k < 5; k++) {
    best[0] = std::min(best[0], best_time(repeat, t_half));
    best[1] = std::min(best[1], best_time(repeat, t_full));
    best[2] = std::min(best[2], best_time(repeat, t_bound));
    best[3] = std::min(best[3], best_time(repeat, m_half));
    best[4] = std::min(best[4], best_time(repeat, m_full));
    best[5] = std::min(best[5], best_time(repeat, m_bound));
  }
  std::printf("{\"atoms\": %d, \"pairs_half\": %ld, \"pairs_full\": %ld, "
              "\"kernel_sums\": {\"half_s\": %.6e, \"full_s\": %.6e, \"nostore_s\": %.6e, "
              "\"max_deviation\": %.3e}, "
              "\"momentum\": {\"half_s\": %.6e, \"full_s\": %.6e, \"nostore_s\": %.6e, "
              "\"max_deviation\": %.3e}}\n",
              lat.natoms, half.npairs(), full.npairs(), best[0], best[1], best[2],
              deviation / scale, best[3], best[4], best[5], force_deviation / force_scale);
  return 0;
}
