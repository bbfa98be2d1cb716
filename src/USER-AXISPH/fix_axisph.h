/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(axisph,FixAxisph);
// clang-format on
#else

#ifndef LMP_FIX_AXISPH_H
#define LMP_FIX_AXISPH_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixAxisph : public Fix {
 public:
  FixAxisph(class LAMMPS *, int, char **);
  ~FixAxisph() override;
  int setmask() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void post_constructor() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_integrate() override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  int modify_param(int, char **) override;
  double compute_vector(int) override;
  void grow_arrays(int) override;
  double memory_usage() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // per-atom state owned by this fix, valid for owned and ghost atoms
  double *density() const;
  double *temperature() const;
  double *stress_zz() const;
  double *stress_rr() const;
  double *stress_zr() const;
  double *plastic_strain() const;
  double *plastic_rate() const;

  bool axisymmetric() const { return axisym; }
  double spacing() const { return dx; }
  bool super_stepping() const { return heat_scheme != EXPLICIT; }
  bool heat_schemeping() const { return heat_scheme != 0; }

 private:
  class PairAxisph *pair;
  char *id_state;    // ID of the internal fix property/atom holding the state
  int axisym;        // 1 = axisymmetric (x = r, y = z), 0 = planar
  double dx;         // lattice spacing, sets the particle area and h
  double kappa1, kappa2, dtmax;
  double rho_lo, rho_hi;    // allowed range of rho / rho0
  int motionbit;            // atoms whose positions and velocities the fix integrates
  double temp_init;    // temperature given to atoms without one
  int idx_rho, idx_temp, idx_szz, idx_srr, idx_szr, idx_epsp, idx_epsdotp;
  double tau1, tau2;
  double **peratom;    // per-atom output: dT/dt, W~
  double rate_max;    // largest conduction rate of an atom, see check_conduction_step()
  double heat_viscous, heat_sliding;    // heat from the viscosity and the contact sliding
  enum { EXPLICIT, SUBCYCLE, RKL2 };
  int heat_scheme;        // conduction integration: keyword heat
  int nstages;           // conduction stages of the last step
  double embed_max;    // largest allowed share of an atom's kernel sum from other bodies
  double embedded;     // that share, largest over the atoms, of the last step
  int comm_temp_only;    // 1 while a forward communication moves only the temperature
  std::vector<double> t0, l0, yprev, ycur;    // conduction stages of owned atoms

  void find_state();
  void init_state();
  void check_units();
  void check_integrators();
  void check_positions();
  void check_state();
  void check_box();
  void check_contact();
  double current_time() const;
  void update_timestep();
  void check_conduction_step();
  int subcycles() const;
  void fill_peratom();
  void advance_state();
  void conduction_stages(bool mech);
  void finish_stages(bool mech);
  void add_heat(int i, double dtemp);
  void update_mechanics(int i, double dt);
  void sum_energies(double &, double &, double &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
