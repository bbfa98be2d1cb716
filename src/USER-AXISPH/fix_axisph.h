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

#include "axisph_halo.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace Axisph {
class Conduction;
struct Material;
}    // namespace Axisph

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
  void pre_exchange() override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void post_run() override;
  int modify_param(int, char **) override;
  double compute_vector(int) override;
  void grow_arrays(int) override;
  double memory_usage() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // per-atom state owned by this fix, valid for owned and ghost atoms
  double *density() const { return custom(idx_rho); }
  double *temperature() const { return custom(idx_temp); }
  double *stress_zz() const { return custom(idx_szz); }
  double *stress_rr() const { return custom(idx_srr); }
  double *stress_zr() const { return custom(idx_szr); }
  double *plastic_strain() const { return custom(idx_epsp); }
  double *plastic_rate() const { return custom(idx_epsdotp); }
  // 1 where a particle touched another body at the last evaluation of the kernel sums
  double *contact_state() const { return custom(idx_contact); }

  bool axisymmetric() const { return axisym; }
  // true from read_restart to the end of the setup of the next run, if no atoms were added
  bool resumed_run() const;
  double spacing() const { return dx; }
  // true if the conduction of a step takes several stages with the weights of the step
  bool super_stepping() const { return heat_scheme != EXPLICIT; }

  // the rates of a step, written by pair axisph for owned atoms (rows of atom->nmax):
  // strain rates and spin (eq. 9); the heating by the viscosity and by the contact, the
  // heat of the artificial conductivity (last column), the
  // stored energy and the squared frequency of the contacts of an atom, the signal speed
  // of its viscosity, 1 if it is eroded (2: torn), the work of the artificial stress, the
  // heat of the artificial conductivity and of the damping, the forces of the artificial
  // stress and of the viscosity; the force pair axisph puts on it; Shepard sums W~ over all bodies (also ghosts) and W over the own one; the
  // viscosity switch (also ghosts)
  enum { E_ZZ, E_RR, E_TT, E_ZR, E_SPIN, NSTRAIN };
  enum { T_VISCOUS, T_SLIDING, T_CONTACT_ENERGY, T_CONTACT_STIFFNESS, T_SIGNAL, T_ERODED,
         T_ARTIFICIAL, T_FLOW, T_DAMPING, T_ARTIFICIAL_FR, T_ARTIFICIAL_FZ, T_VISCOUS_FR,
         T_VISCOUS_FZ, NTERMS };
  double **strain_rate() const { return strain; }
  double **step_terms() const { return terms; }
  double **pair_force() const { return fpair; }
  // the damping part of the contact forces of pair axisph and of the walls (owned atoms),
  // present while some contact is damped; a damped wall asks for it at each init
  double **damping_force() const { return fdamp; }
  bool damping_on() const { return damped; }
  void request_damping();
  double *shepard_sum() const { return wtilde; }
  double *body_shepard_sum() const { return wbody; }
  double *viscosity_switch() const { return fswitch; }
  // memory of a viscosity switch that has one (owned atoms): its share and the velocity
  // divergence of the last step
  double *viscosity_share() const { return custom(idx_valpha); }
  double *divergence_last() const { return custom(idx_vdiv); }

  // the materials (index: atom type), the conduction operator (nullptr without
  // conduction) and the smoothing length of pair axisph, set by its init_style
  void attach(const std::vector<Axisph::Material> *materials, Axisph::Conduction *conduction,
              double h, bool damped);
  const std::vector<Axisph::Material> *materials() const { return mat; }
  double smoothing_length() const { return h; }
  double acoustic_factor() const { return kappa1; }
  // the density ratio below which a particle is torn and carries no stress (0: never)
  double tear_ratio() const { return tear_erode ? rho_lo : 0.0; }
  bool mechanical() const { return mech; }
  // density, stress and temperature of the owned atoms from the rates of the step, and
  // their ghost copies (called by pair axisph between the rates and the forces)
  void advance_state();

 private:
  Axisph::Halo halo;
  char *id_state;    // ID of the internal fix property/atom holding the state
  int axisym;        // 1 = axisymmetric (x = r, y = z), 0 = planar
  double dx;         // lattice spacing, sets the particle area and h
  double kappa1, kappa2, dtmax;
  double rho_lo, rho_hi;    // allowed range of rho / rho0
  bool tear_erode;          // below rho_lo a particle is torn and carries no stress
  bool remove_outside;      // atoms leaving the box are removed (keyword outside), not an error
  // what the atoms removed at the box (outside remove) carried away: count, mass, kinetic
  // and total energy
  double removed[4];
  int motionbit;            // atoms whose positions and velocities the fix integrates
  double temp_init;         // temperature given to atoms without one
  enum { EXPLICIT, SUBCYCLE, RKL2 };
  int heat_scheme;          // conduction integration: keyword heat
  double embed_max;    // largest allowed share of an atom's kernel sum from other bodies
  int idx_rho, idx_temp, idx_szz, idx_srr, idx_szr, idx_epsp, idx_epsdotp, idx_contact,
      idx_estore, idx_rhostart, idx_valpha, idx_vdiv, idx_qvisc, idx_qart;

  // attached by pair axisph
  const std::vector<Axisph::Material> *mat;
  Axisph::Conduction *conduction;    // nullptr without conduction
  double h;                          // smoothing length
  bool mech;                         // the materials have stresses and move
  bool damped;                       // some contact is damped (T_DAMPING, fdamp)

  int nmax_step;
  double **strain, **terms, **fpair, **fdamp, *wtilde, *wbody, *fswitch;
  double **peratom;    // per-atom output (P_*)

  double tau1, tau2;
  double dt_set;         // the step the fix set last
  double speed_start;    // the largest speed at the start of the run
  double rate_max;    // largest conduction rate of an atom, see check_conduction_step()
  double heat_viscous, heat_sliding;    // heat from the viscosity and the contact sliding
  double embedded;                      // largest share of other bodies, last step
  double eroded;                        // number of eroded particles, last step
  double torn;                          // of them torn (below rho_lo)
  double tau_contact;                   // time step limit of the contact stiffness
  bool resumed;                         // read from a restart file, no run since
  bigint natoms_restart;                // atoms when the restart record was read
  bool has_step;                        // the fix has set the time step (or its file had)
  bool checksum_due;                    // a restart checksum waits for the state
  std::set<std::string> short_dumps;    // dumps warned of an interval below the step
  uint64_t checksum_file;               // checksum of the state the restart file holds
  // energy watchdog: total energy at the start of the run, work of other forces since,
  // the largest kinetic energy, the energy scale the drift is measured against
  double energy_tol;
  double energy0, work_other, kinetic_max, energy_scale, drift;
  bigint drift_step;
  // the energies at the positions of the last kick's step (the step of the kick, -1
  // before the first of a run): the kinetic energy with the mean of the velocities before
  // and after it; the heat (and stored work) and the work of other forces that kick gave,
  // of which the state at the positions holds half
  double kinetic_kick, kick_heat, kick_work;
  bigint kinetic_kick_step;
  bool kicked() const;
  double work_at_step() const;

  double *custom(int index) const;
  void parse_keyword(int narg, char **arg, int &iarg);
  void find_state();
  uint64_t state_checksum() const;
  void check_restart_state();
  void init_state();
  void grow_step_arrays();
  void check_units();
  void check_integrators();
  void check_positions();
  void check_state();
  void check_input_state();
  void check_kernel_sums();
  double sound_speed_max() const;
  std::string temperature_cause(int i) const;
  void check_box();
  bool outside_box(const double *x) const;
  double internal_energy(int i) const;
  void check_contact();
  std::string axis_convergence(tagint);
  double current_time() const;
  void update_timestep();
  void check_dump_intervals();
  struct KickScales {
    double damping, viscous;
  };
  KickScales kick_scales() const;
  void check_conduction_step();
  void fill_peratom();
  void start_state();
  struct Energies {
    double kinetic, internal, contact, heat;
    double total() const { return kinetic + internal + contact; }
  };
  Energies sum_energies() const;
  // the sums of the last output step, for the vector elements read in one thermo line
  Energies energies_cached;
  bigint energies_step;
  void check_energy(bool force);
};

}    // namespace LAMMPS_NS

#endif
#endif
