/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Heat conduction (paper eq. 10, interface eqs. 17-19): the pair weights
   of the conduction operator dT_i/dt = sum_j a_ij (T_j - T_i) over the
   neighbour list (the stencil), the rates they give, the stability number
   of an explicit step, and the stages of one time step (explicit,
   sub-cycled, or an RKL2 super time step).
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_CONDUCTION_H
#define LMP_AXISPH_CONDUCTION_H

#include "pointers.h"

#include "axisph_kernel.h"
#include "axisph_pair_list.h"

#include <vector>

namespace LAMMPS_NS {

namespace Axisph {
class ContactHeat;
class Halo;
struct Material;

class Conduction : protected Pointers {
 public:
  // CONSERVATIVE: pair terms antisymmetric, heat conserved to round-off; SHEPARD: the
  // paper's sum, divided by the Shepard sum W~ of the atom
  enum Form { CONSERVATIVE, SHEPARD };
  enum Scheme { EXPLICIT, SUBCYCLE, RKL2 };

  struct Settings {
    Form form = CONSERVATIVE;
    double eta = 0.01;           // regularisation r^2 + eta h^2 of eq. 10
    bool moment_correction = true;    // divide the weight by its second moment
  };

  explicit Conduction(LAMMPS *lmp);
  ~Conduction() override;
  Conduction(const Conduction &) = delete;
  Conduction &operator=(const Conduction &) = delete;

  // the materials (index: atom type), the interface rule of each pair of types (nullptr:
  // one body), which interfaces conduct only where the bodies touch, the kernel and the
  // geometry
  void init(const Settings &settings, const std::vector<Material> &materials,
            const std::vector<std::vector<const ContactHeat *>> &interfaces,
            const std::vector<std::vector<int>> &gated, const CubicSpline2D &kernel,
            bool axisym);
  void grow(int nmax);

  // pair weights of the current positions and the rates dT/dt at the temperatures temp
  // (owned and ghost atoms, like the area S and the Shepard sum W~; fdr: (dw/dr)/r of
  // each listed pair); a gated interface pair conducts if both particles have touching
  // particles of their own body within the support, spread > 0; store: keep the weights
  void compute(const PairList *list, const double *fdr, const double *area, const double *wtilde,
               const double *spread, const double *rho, const double *temp, bool store,
               Halo &halo);
  // the rates at the temperatures temp with the stored weights
  void apply(const PairList *list, const double *wtilde, const double *rho, const double *temp,
             Halo &halo);
  // dT/dt of owned atoms, from the last compute or apply
  const double *rate() const { return dtemp; }

  // largest sum_j |a_ij| of an owned atom over all ranks, with the tag of that atom, as
  // of the last compute (an explicit step of dt is stable for dt times it <= 2)
  double largest_rate(tagint &atom) const;
  // the step of the last compute
  bigint rate_step() const { return last_compute; }
  // number of explicit sub-steps of dt that keeps each within the step limit tau2
  static int subcycles(double dt, double tau2);

  // the conduction increments dT of owned atoms (those in groupbit) over one step dt,
  // from the rates of the last compute at T^n, with its neighbour list; the stages
  // evaluate the operator at their temperatures (written into temp, which halo sends to
  // the ghosts), and temp is T^n again on return
  void step(Scheme scheme, double dt, double tau2, double *temp, int groupbit,
            const double *wtilde, const double *rho, Halo &halo);
  const std::vector<double> &increment() const { return ycur; }
  int stages() const { return nstages; }

 private:
  Settings set;
  CubicSpline2D kern;
  bool axisym = true;
  double gscale = 1.0;    // 1 / second moment of the weight, or 1
  const std::vector<Material> *mats = nullptr;
  std::vector<std::vector<double>> lam;      // pair conductivity independent of distance
  std::vector<std::vector<const ContactHeat *>> rules;    // distance-dependent rules
  std::vector<std::vector<double>> gate;                  // 1: conducts where bodies touch
  bool any_rule = false;
  bool any_gate = false;

  int nmax = 0;
  double **q = nullptr;       // conduction sums and sums of the absolute weights
  double *dtemp = nullptr;    // dT/dt of owned atoms
  bigint last_compute = -1;
  std::vector<double> stencil;    // pair weights (a_ij, a_ji) in neighbour-list order
  const PairList *list = nullptr;    // the pairs of the last compute
  double rate_local = 0.0;        // largest scaled sum of |a_ij| of an owned atom
  tagint rate_tag = 0;
  std::vector<double> t0, l0, yprev, ycur;    // stages of owned atoms
  int nstages = 0;

  // the arrays of one atom's pairs: its neighbours, their (dw/dr)/r, the stencil rows
  struct PairArrays {
    const int *jlist;
    int jnum;
    const double *fdr;
    double *weights;
    const double *area, *wtilde, *spread, *temp;
  };
  template <bool AXISYM, bool CONSERVE, bool STORE, bool GATE>
  void pair_weights(const PairList *list, const double *fdr, const PairArrays &arrays);
  template <bool AXISYM, bool CONSERVE, bool STORE, bool GATE, bool GENERAL>
  void atom_weights(int i, const PairArrays &in);
  // what the weight of a pair needs besides its geometry: the kernel, eta h^2, -2 / moment
  struct WeightGeometry {
    CubicSpline2D kernel;
    double etah2, gs;
  };
  template <bool AXISYM, bool CONSERVE, bool GENERAL>
  static void geometric_weights(const WeightGeometry &w, double xi, double xj, double delx,
                                double dely, double rsq, double fd, double &gi, double &gj);
  void apply_stencil(const PairList *list, const double *temp);
  void finish(const PairList *list, const double *wtilde, const double *rho, bool with_rate,
              Halo &halo);
};

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
