/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(axisph,PairAxisph);
// clang-format on
#else

#ifndef LMP_PAIR_AXISPH_H
#define LMP_PAIR_AXISPH_H

#include "pair.h"

#include "axisph_kernel.h"
#include "axisph_material.h"

#include <vector>

namespace LAMMPS_NS {

class PairAxisph : public Pair {
 public:
  PairAxisph(class LAMMPS *);
  ~PairAxisph() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  const Axisph::Material &material(int type) const { return mat[type]; }
  double smoothing_length() const { return kernel.h; }
  bool heat_active() const { return heat_flag != 0; }
  const double *temperature_rate() const { return dtemp; }
  const double *shepard_sum() const { return wsum; }

  // largest conduction rate sum_j |a_ij| of an owned atom (dT_i/dt = sum_j a_ij (T_j - T_i))
  // and its tag, as of the last step the kernel sums were evaluated
  double conduction_rate() const { return rate_max; }
  tagint conduction_rate_atom() const { return rate_tag; }
  bigint conduction_rate_step() const { return rate_step; }

  // normalisation of the conduction sum (eq. 10)
  enum HeatForm { CONSERVATIVE, SHEPARD };

 private:
  class FixAxisph *fix;
  Axisph::CubicSpline2D kernel;
  double hfac;      // h / particle spacing
  double eta;       // regularisation r^2 + eta h^2 of eq. 10
  int eta_correct;  // 1 = divide the conduction weight by its second moment
  double gscale;    // that factor, or 1
  int heat_form;
  Axisph::InterfaceRule default_rule;
  std::vector<Axisph::Material> mat;
  int **contact;    // 1 if the two types are different bodies
  int **linear;     // 1 if their interface conductivity follows the linear rule
  double **lam;     // pair conductivity where it does not depend on distance
  int heat_flag;    // 1 if any material conducts heat
  int axisym;
  int static_positions;    // 1 if nothing moves atoms: kernel sums are kept between steps
  bigint weights_step;     // step at which the kernel sums were last computed
  bigint rate_step;        // step at which rate_max was last computed
  double rate_max;
  tagint rate_tag;

  int nmax;
  double *vol;      // particle area S = m / (rho r) in the (r, z) plane
  double *wsum;     // Shepard sum W~ over own body and contact partners (eqs. 8, 16)
  double *qdot;     // conduction sum of eq. 10
  double *qrate;    // sum of the absolute conduction weights of an atom
  double *dtemp;    // dT/dt of owned atoms
  double *comm_array;    // array moved by the next forward or reverse communication

  void allocate();
  void grow_work_arrays();
  bool weights_current() const;
  void compute_weights();
  template <int AXISYM, int CONSERVE, int RATE> void compute_heat();
  void communicate(double *array, bool reverse);
};

}    // namespace LAMMPS_NS

#endif
#endif
