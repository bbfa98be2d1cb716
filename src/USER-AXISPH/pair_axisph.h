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
  void compute_rates();
  void conduction_stage();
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
  bool mechanics_active() const { return mech_flag != 0; }
  // strain rates eps_zz, eps_rr, eps_tt, eps_zr and spin omega_zr of owned atoms (eq. 9)
  double **strain_rate() const { return strain; }
  // specific heating rates of owned atoms by the artificial viscosity and by the
  // contact force along the interface
  const double *viscous_heating() const { return avheat; }
  const double *sliding_heating() const { return slideheat; }
  const double *shepard_sum() const { return wsum; }
  // Shepard sum W over the own body of owned atoms (shepard_sum adds the contact partners)
  const double *body_shepard_sum() const { return wbody; }

  // largest conduction rate sum_j |a_ij| of an owned atom (dT_i/dt = sum_j a_ij (T_j - T_i))
  // and its tag, as of the last step the kernel sums were evaluated
  double conduction_rate() const { return rate_max; }
  tagint conduction_rate_atom() const { return rate_tag; }

  bigint conduction_rate_step() const { return rate_step; }

  // forms of the conduction sum (eq. 10) and of the momentum sum (eq. 9)
  enum HeatForm { CONSERVATIVE, SHEPARD };

 private:
  class FixAxisph *fix;
  Axisph::CubicSpline2D kernel;
  double hfac;      // h / particle spacing
  double eta;       // regularisation r^2 + eta h^2 of eq. 10
  int eta_correct;  // 1 = divide the conduction weight by its second moment
  double gscale;    // that factor, or 1
  int heat_form;
  int momentum_form;    // CONSERVATIVE or SHEPARD form of eq. 9
  Axisph::InterfaceRule default_rule;
  std::vector<Axisph::Material> mat;
  int **contact;    // 1 if the two types are different bodies
  int **linear;     // 1 if their interface conductivity follows the linear rule
  double **lam;     // pair conductivity where it does not depend on distance
  int heat_flag;    // 1 if any material conducts heat
  int mech_flag;    // 1 if the materials have an equation of state: stresses and motion
  double av_alpha, av_beta, av_eps;    // artificial viscosity of eq. 10
  double art_eps, art_n;    // artificial stress factor and exponent (0: none)
  double art_wref;          // kernel value at one spacing, the scale of f = w / w(dx)
  double corr_qmin;         // smallest eigenvalue ratio of M kept by the gradient correction
  int vector_loops;         // 0 = every pair one by one (keyword loop scalar)
  int axisym;
  int static_positions;    // 1 if nothing moves atoms: kernel sums are kept between steps
  bigint weights_step;     // step at which the kernel sums were last computed
  bigint rate_step;        // step at which rate_max was last computed
  double rate_max;
  tagint rate_tag;

  int nmax;
  double *vol;      // particle area S = m / (rho r) in the (r, z) plane
  double *wsum;     // Shepard sum over own body and every contact partner (eqs. 8, 16)
  double *wbody;    // Shepard sum W over the own body
  double **wacc;    // the sums of compute_weights of owned and ghost atoms, one row each
  double *qdot;     // conduction sum of eq. 10
  double *qrate;    // sum of the absolute conduction weights of an atom
  double *dtemp;    // dT/dt of owned atoms
  double *press;    // pressure of owned and ghost atoms
  double *csound;   // longitudinal sound speed of owned and ghost atoms
  // raw sums: du/dz, dv/dr, du/dr, dv/dz (0-3), f_z, f_r, viscous heating (4-6), contact
  // Shepard sum and sliding heating (7-8)
  double **msum;
  double **strain;  // strain rates and spin of owned atoms
  double *avheat;   // viscous heating of owned atoms
  double *slideheat;    // heating of owned atoms by the contact force along the interface
  double **lmat;    // kernel gradient correction L = M^-1 (rr, zz, rz) of owned and ghost atoms
  double **rart;    // artificial stress (zz, rr, zr) of owned and ghost atoms
  double **pairdata;    // per-atom data of the momentum pair loop, one row each (PD_*)
  std::vector<double> stencil;    // pair conduction weights (a_ij, a_ji) in neighbour-list order
  std::vector<double> geometry;   // (dw/dr)/r of each listed pair, see compute_weights
  // pairs of different bodies in the neighbour list, with their index into geometry
  struct ContactPair {
    int i, j;
    bigint pair;
  };
  std::vector<ContactPair> contact_pairs;
  int any_contact;    // 1 if some pair of types is in contact (two or more bodies)
  double *comm_array;    // array moved by the next forward or reverse communication
  int comm_stride;       // its values per atom
  int comm_first, comm_count;    // the columns of a row that are moved

  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  bool weights_current() const;
  void compute_weights();
  template <int GENERAL, int MECH>
  void weight_pairs(int i, int jnum, const int *jlist, double *fdr_of, double *sums, int &ncontact);
  void invert_moments(double *l) const;
  template <int AXISYM, int CONSERVE, int STORE> void compute_heat();
  void apply_stencil();
  void finish_heat(bool with_rate = true);
  void update_pressure();
  void artificial_stress();
  void compute_kinematics();
  void compute_forces();
  template <int AXISYM, int CONSERVE, int FORCES> void mechanics_pairs();
  template <int AXISYM, int CONSERVE, int ART>
  void own_body_forces(int i, int jnum, const int *jlist, const double *fdr_of);
  void finish_forces();
  void communicate(double *array, bool reverse, int stride = 1, int first = 0, int count = -1);
};

}    // namespace LAMMPS_NS

#endif
#endif
