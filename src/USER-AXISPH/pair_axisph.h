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

#include "axisph_conduction.h"
#include "axisph_halo.h"
#include "axisph_kernel.h"
#include "axisph_material.h"
#include "axisph_pair_list.h"
#include "axisph_viscosity.h"

#include <memory>
#include <vector>

namespace LAMMPS_NS {
namespace Axisph {
class ContactForce;
class ContactHeat;
class ContactPenalty;
}    // namespace Axisph

class PairAxisph : public Pair {
 public:
  PairAxisph(class LAMMPS *);
  ~PairAxisph() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // forms of the momentum sum (eq. 9)
  enum Form { CONSERVATIVE, SHEPARD };

 private:
  class FixAxisph *fix;
  Axisph::Halo halo;
  Axisph::CubicSpline2D kernel;

  // pair_style settings
  double hfac;      // h / particle spacing
  int momentum_form;
  Axisph::Conduction::Settings heat_settings;
  std::shared_ptr<Axisph::Viscosity> viscosity;
  double art_eps, art_n;    // artificial stress factor and exponent (0: none)
  double alpha_u;           // artificial conductivity (0: none)
  double ring_area = 0.0;   // ringarea c: weights m / (c rho0 r) above D^2 in phi (0: none)
  double corr_qmin;         // smallest eigenvalue ratio of M kept by the gradient correction
  double erode;             // own-body Shepard sum below which a particle is eroded
  int vector_loops;         // 0 = every pair one by one (keyword loop scalar)
  std::string default_rule;     // interface conductivity of contact pairs without one
  std::string default_force;    // contact force of contact pairs without one

  // pair_coeff: materials (index: atom type) and, for pairs of types, contact
  std::vector<Axisph::Material> mat;
  int **contact;    // 1 if the two types are different bodies
  std::vector<std::vector<std::shared_ptr<Axisph::ContactHeat>>> contact_heat;
  std::vector<std::vector<std::shared_ptr<Axisph::ContactForce>>> contact_force;
  std::vector<std::vector<const Axisph::ContactPenalty *>> penalty;    // or nullptr
  std::vector<double> kappa;    // penalty stiffness of each type
  std::vector<double> damping;  // penalty damping coefficient c of each type
  // alpha_u times the harmonic mean of the specific heats of two types (artificial conductivity)
  std::vector<std::vector<double>> flow_coeff;
  double touch_threshold;       // share phi_c of other bodies in the kernel sum of contact

  // derived in init_style
  int axisym;
  int heat_flag;           // 1 if any material conducts heat
  int mech_flag;           // 1 if the materials have an equation of state: stresses and motion
  int any_contact;         // 1 if some pair of types is in contact (two or more bodies)
  int any_damping;         // 1 if some penalty contact is damped
  int kernel_contact;      // 1 if some contact acts through the kernel sums
  int gated;               // 1 if some bodies interact only where they touch
  int static_positions;    // 1 if nothing moves atoms: kernel sums are kept between steps
  double art_wref;         // kernel value at one spacing, the scale of f = w / w(dx)
  double spacing;          // particle spacing: particles of two bodies touch at this distance
  bigint weights_step;     // step at which the kernel sums were last computed
  bigint natoms_checked;   // atoms at the last check for coincident atoms
  std::unique_ptr<Axisph::Conduction> conduction;

  // work arrays of owned and ghost atoms
  int nmax;
  double *vol;        // particle area S = m / (rho r) in the (r, z) plane
  double *spread;     // kernel sum of the own body's particles that touch another body
  double *overlap;    // kappa V psi of the penalty contact (plus its damping part)
  double **wacc;      // the sums of kernel_sums (ACC_*)
  double **shep;      // what ghosts need of them: gradient corrections L, W~ (SH_*)
  double **msum;      // raw sums of the mechanics passes (SUM_*), in the rows of wacc
  double *press;      // pressure
  double **rart;      // artificial stress (zz, rr, zr)
  double **pairdata;  // per-atom data of the momentum pair loop (PD_*)
  Axisph::PackedPairs packed;      // the listed pairs within the support, built by kernel_sums
  std::vector<double> geometry;    // (dw/dr)/r of each packed pair
  std::vector<double> art_factor;  // f^n of the artificial stress of each packed pair
  std::vector<unsigned char> apart;    // 1: a torn particle (torn erode), in no pair
  // pairs of different bodies in the neighbour list, with their index into geometry
  struct ContactPair {
    int i, j;
    bigint pair;
  };
  std::vector<ContactPair> contact_pairs;
  std::vector<double> ref_area;    // each particle's weight in the overlap phi (ringarea)
  std::vector<double> psi_rate;    // d psi / dt of the damped penalty contact
  std::vector<double> damped;      // its damping part V c dpsi/dt of kappa V psi
  std::vector<double> damp_force;  // the damping part of the contact force (r, z)

  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  void parse_material(int narg, char **arg, Axisph::Material &m);
  std::unique_ptr<Axisph::SubModel> parse_sub_model(Axisph::Slot slot, const char *what,
                                                    int narg, char **arg, int &iarg);
  int parse_viscosity(int narg, char **arg, int iarg);
  void parse_contact(int narg, char **arg, int ilo, int ihi, int jlo, int jhi, bool is_contact);
  void setup_pairs_of_types();

  void check_coincident();

  // the passes of one step, in order
  bool weights_current() const;
  void kernel_sums();
  void finish_kernel_sums();
  bool art_integer_power() const;
  bool art_factor_cached() const;
  template <bool GENERAL, bool MECH, bool GATE, bool ART>
  void weight_pairs(int i, int jnum, const int *jlist, double *fdr_of, double *fn_of,
                    double *sums, int &ncontact);
  void invert_moments(double *l) const;
  void update_pairdata();
  void strain_rates();
  void conduction_rates();
  void momentum();
  void penalty_pass();
  void overlap_rates();

  // the arrays and settings of a pass over the pairs
  struct PassData {
    const double *pairdata, *art;
    double *sums;
    Axisph::Viscosity::Pair viscosity;
    double alpha_u;
    int newton_pair, nlocal;
    int art_npow;    // the integer exponent of the artificial stress, 0: pow()
  };
  PassData pass_data() const;
  template <bool AXISYM, bool CONSERVE, bool FORCES> void contact_pass();
  template <bool AXISYM, bool CONSERVE> void own_body_pass();
  template <bool AXISYM, bool CONSERVE, bool FORCES>
  void interact(const PassData &pass, int a, int b, bool image, double dr, double dz,
                double dvr, double dvz, bool is_contact, bool both, double fdr);
  template <bool AXISYM, bool CONSERVE, bool ART, bool SPLIT, bool FLOW, bool VISC>
  void own_body_forces(int i, int jnum, const int *jlist, const double *fdr_of,
                       const double *fn_of);
  void finish_forces();
  // w_ab plus the kernel of b's mirror image, the weight of a pair in phi (axisymmetric)
  double overlap_kernel(int a, int b) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
