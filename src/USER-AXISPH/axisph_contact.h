/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS

   Contact force between particles of two bodies.
------------------------------------------------------------------------- */

#ifndef LMP_AXISPH_CONTACT_H
#define LMP_AXISPH_CONTACT_H

#include "axisph_kernel.h"
#include "axisph_sub_model.h"

#include <cmath>

namespace LAMMPS_NS {
namespace Axisph {

// the largest share of the critical damping of a penalty contact (between bodies or with a
// wall): above it the coupled contact layers need a shorter step than the springs' limit
// gives (two Al blocks meeting at 20 m/s gain 2 % of their kinetic energy with 0.7 and
// 47 % with 1)
inline constexpr double MAX_DAMPING = 0.5;

// the contact step of an undamped spring shrinks by this factor with the damping zeta (the
// stability bound of the damped oscillator under the integration of fix axisph)
inline double damped_step_factor(double zeta)
{
  return sqrt(1.0 + zeta * zeta) - zeta;
}

// the contact between two bodies: the force between their particles and whether heat
// crosses the interface only where they touch
class ContactForce : public SubModel {
 public:
  // true if the pairs of the two bodies within the kernel support exchange the stress
  // terms of eq. 9 (the paper's form, eqs. 12-15)
  virtual bool kernel_stress() const { return false; }
  // true if heat crosses the interface only where the bodies touch
  virtual bool gated() const = 0;
};

// the paper's contact (eqs. 12-16): a pair of particles a, b of two bodies at
// r_a - r_b = (dr, dz) interacts through the stress sum of eq. 9 (force f on a) only
// while that force pushes them apart (eq. 15, no adhesion); the bodies' kinematics see
// only the normal part of the relative velocity, and the work of the force along the
// interface becomes heat, half to each side; it acts from the overlap of the kernels on,
// and the artificial viscosity acts between the bodies as within them
class ContactStress : public ContactForce {
 public:
  const char *keyword() const override { return "stress"; }
  bool kernel_stress() const override { return true; }
  bool gated() const override { return false; }

  static bool acts(double dr, double dz, double fr, double fz) { return dr * fr + dz * fz > 0.0; }
  // the normal part (kvr, kvz) of the relative velocity (dvr, dvz)
  static void normal_velocity(double dr, double dz, double dvr, double dvz, double &kvr,
                              double &kvz)
  {
    const double gsq = dr * dr + dz * dz;
    const double vn = (dvr * dr + dvz * dz) / gsq;
    kvr = vn * dr;
    kvz = vn * dz;
  }
  // the heat of each particle, per unit areas: half the work along the interface
  static double sliding_heat(double fr, double fz, double dvr, double dvz, double kvr,
                             double kvz)
  {
    return 0.5 * (fr * (dvr - kvr) + fz * (dvz - kvz));
  }
};

// penalty contact on the kernel scale: a particle a feels the other bodies through their
// share of its kernel sum, phi_a = D^2 sum_b w_ab over particles b of other bodies, with
// the reference area D^2 of a particle (D: the spacing), so that phi depends on positions
// only. On a flat interface of two lattices phi_a reaches phi_c when the particle
// surfaces touch (centres one spacing apart); beyond, psi_a = phi_a - phi_c > 0 measures
// the overlap. The stored energy U = sum_a kappa_a V_a psi_a^2 / 2, with the reference
// volume V_a = m_a / rho0_a (per radian in axisymmetric mode), gives the pair forces
//   f_a = -D^2 (kappa_a V_a psi_a + kappa_b V_b psi_b) grad_a w_ab = -f_b
// along the line of centres, exactly -grad U: no adhesion (psi >= 0), no friction,
// momentum conserved, and the reaction spread over the other body's particles within the
// support, so that one particle cannot push into the other body between two of its
// particles. The stiffness kappa_a = s M_a / (D^2 phi'^2) (M = K + 4 mu / 3 of the
// particle's material, phi' = d phi / dz on the flat interface) makes each contact layer
// as stiff as its material: the contact pressure of an approach delta of two surfaces is
// M* delta / D. Optional Coulomb friction: a tangential force of at most mu_f times the
// normal force of a pair against its sliding velocity, no larger than stops the sliding
// within the step; its work is heat, half to each particle. Optional damping of the
// overlap rate: kappa_a psi_a becomes kappa_a psi_a + c_a dpsi_a/dt (not below 0, no
// adhesion), c_a = 2 zeta sqrt(kappa_a rho0_a) / phi', the share zeta of the critical
// damping of a particle on its contact layer; particle a dissipates V_a c_a (dpsi_a/dt)^2
// (of the clamped force, never negative), which is its heat. With pair_style axisph
// ringarea the weight D^2 of a ring converged on the axis becomes its own A_b (pair_axisph.cpp,
// kernel_sums and penalty_pass).
class ContactPenalty : public ContactForce {
 public:
  const char *keyword() const override { return "penalty"; }
  bool gated() const override { return true; }
  std::vector<const char *> coeff_names() const override
  {
    return {"stiffness", "friction", "damping"};
  }
  int num_input_coeffs() const override { return 0; }
  std::vector<double> default_coeffs() const override { return {1.0, 0.0, 0.0}; }

  // phi_c and phi' of a flat interface for a kernel of smoothing length h and spacing D
  template <class Kernel> void calibrate(const Kernel &kernel, double spacing)
  {
    auto phi = [&](double z) {
      double sum = 0.0;
      const int n = static_cast<int>(kernel.cut / spacing) + 2;
      for (int k = 0; k <= n; k++)
        for (int m = -n; m <= n; m++) {
          const double dz = z + (k + 0.5) * spacing, dx = m * spacing;
          sum += kernel.value(sqrt(dx * dx + dz * dz)) * spacing * spacing;
        }
      return sum;
    };
    const double e = 1.0e-4 * spacing;
    phic = phi(0.5 * spacing);
    slope = (phi(0.5 * spacing + e) - phi(0.5 * spacing - e)) / (2.0 * e);
    d = spacing;
  }
  double threshold() const { return phic; }
  // kappa of a particle of longitudinal modulus m
  double kappa(double m) const { return scale * m / (d * d * slope * slope); }
  // squared frequency of a particle of density rho in the contact layer
  double omega2(double m, double rho) const { return 2.0 * scale * m / (rho * d * d); }
  double friction() const { return mu; }
  // c of a particle of stiffness kappa and reference density rho0
  double damping_coeff(double kappa, double rho0) const
  {
    return 2.0 * zeta * sqrt(kappa * rho0) / fabs(slope);
  }
  double step_factor() const { return damped_step_factor(zeta); }

 protected:
  void coeffs_to_local() override;

 private:
  double scale = 1.0, mu = 0.0, zeta = 0.0;
  double phic = 0.0, slope = 1.0, d = 1.0;
};

// penalty contact with a rigid plane wall, the counterpart of ContactPenalty for a body
// of infinite stiffness: a particle at distance d from the wall plane measures the wall
// by phi_w(d) = D sum_{k >= 0} P(d + (k + 1/2) D), the kernel sum of a half-lattice of
// rows behind the plane smeared along it, with the line integral P(y) of the kernel
// across y. It touches the wall at d = D / 2 (its surface on the plane); beyond, the
// overlap psi(d) = phi_w(d) - phi_w(D / 2) > 0 stores kappa V psi^2 / 2 (V: the
// particle's reference volume), with kappa = s M / (D^2 psi'(D/2)^2), so that the contact
// pressure of an approach delta is M delta / D, as between two bodies. Closer than
// d0 = D / 4 a barrier kappa V psi'(D/2)^2 d0^2 B(d / d0), B(x) = -(1 - x)^2 ln x, adds
// to it (B, B' and B'' vanish at x = 1 and B grows without bound as x -> 0), so that no
// finite energy takes a particle's centre to the plane. Optional damping of the overlap
// rate, as between bodies: kappa psi becomes kappa psi + c dpsi/dt (not below 0), with
// c = 2 zeta sqrt(kappa rho0) / |psi'(D/2)|, the share zeta of the critical damping of the
// particle on its spring.
class WallPenalty {
 public:
  void calibrate(const CubicSpline2D &kernel_of_pair, double spacing, double s)
  {
    kernel = kernel_of_pair;
    d = spacing;
    scale = s;
    double slope = 0.0;
    phi_touch = phi(0.5 * d, slope);
    slope_touch = slope;
  }

  // the distance beyond which a particle does not feel the wall
  double reach() const { return 0.5 * d; }
  // the distance from which the barrier acts
  double barrier_start() const { return BARRIER * d; }

  // energy, normal force and squared frequency bound of a particle of reference volume v,
  // longitudinal modulus m and density rho at distance dist > 0 from the plane
  // (and, for the damping, the penalty's kappa psi and the slope d psi / d dist)
  struct Contact {
    double energy, force, omega2, kappa_psi, slope;
  };
  Contact contact(double dist, double v, double m, double rho) const
  {
    double dpsi = 0.0;
    const double psi = overlap(dist, dpsi);
    const double stiff = kappa(m);
    const double k = stiff * v;
    Contact c{0.5 * k * psi * psi, -k * psi * dpsi, omega2(m, rho), stiff * psi, dpsi};
    const double d0 = barrier_start();
    if (dist < d0) {
      const double x = dist / d0, lx = log(x), u = 1.0 - x;
      const double scale_b = k * slope_touch * slope_touch * d0 * d0;
      c.energy += scale_b * -u * u * lx;
      c.force -= scale_b * (2.0 * u * lx - u * u / x) / d0;
      const double curvature = -2.0 * lx + 2.0 * u / x + (1.0 - x * x) / (x * x);
      c.omega2 += scale * m * curvature / (rho * d * d);
    }
    return c;
  }

  // the overlap psi at distance dist from the plane, and dpsi / d(dist)
  double overlap(double dist, double &dpsi) const
  {
    if (dist >= 0.5 * d) {
      dpsi = 0.0;
      return 0.0;
    }
    return phi(dist, dpsi) - phi_touch;
  }
  double kappa(double m) const { return scale * m / (d * d * slope_touch * slope_touch); }
  // c of a particle of longitudinal modulus m and reference density rho0 at damping zeta
  double damping_coeff(double zeta, double m, double rho0) const
  {
    return 2.0 * zeta * sqrt(kappa(m) * rho0) / fabs(slope_touch);
  }
  // squared frequency bound of a touching particle of density rho
  double omega2(double m, double rho) const { return 2.0 * scale * m / (rho * d * d); }

  // phi_w(dist) and its slope
  double phi(double dist, double &slope) const
  {
    double sum = 0.0;
    slope = 0.0;
    for (int k = 0;; k++) {
      const double y = dist + (k + 0.5) * d;
      if (y >= kernel.cut) break;
      double dp = 0.0;
      sum += line_integral(kernel, fabs(y), dp);
      slope += (y < 0.0 ? -dp : dp);
    }
    slope *= d;
    return d * sum;
  }

  // P(y) = int w(sqrt(x^2 + y^2)) dx over all x (y >= 0), and dP/dy, by Gauss-Legendre
  // quadrature on the pieces of the kernel (smooth in x within each)
  static double line_integral(const CubicSpline2D &kernel, double y, double &dp)
  {
    static constexpr int NGAUSS = 8;
    static constexpr double node[NGAUSS] = {-0.9602898564975363, -0.7966664774136267,
                                            -0.5255324099163290, -0.1834346424956498,
                                            0.1834346424956498,  0.5255324099163290,
                                            0.7966664774136267,  0.9602898564975363};
    static constexpr double weight[NGAUSS] = {0.1012285362903763, 0.2223810344533745,
                                              0.3137066243351514, 0.3626837833783620,
                                              0.3626837833783620, 0.3137066243351514,
                                              0.2223810344533745, 0.1012285362903763};
    dp = 0.0;
    if (y >= kernel.cut) return 0.0;
    const double h = 0.5 * kernel.cut;
    // the pieces r < h and h < r < 2h along x >= 0
    const double xin = (y < h) ? sqrt(h * h - y * y) : 0.0;
    const double xout = sqrt(kernel.cutsq - y * y);
    const double bounds[3] = {0.0, xin, xout};
    double sum = 0.0;
    for (int piece = 0; piece < 2; piece++) {
      const double a = bounds[piece], b = bounds[piece + 1];
      if (b <= a) continue;
      const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
      for (int k = 0; k < NGAUSS; k++) {
        const double x = mid + half * node[k];
        const double r = sqrt(x * x + y * y);
        sum += half * weight[k] * kernel.value(r);
        dp += half * weight[k] * kernel.dwdr_over_r(r) * y;
      }
    }
    dp *= 2.0;
    return 2.0 * sum;
  }

 private:
  static constexpr double BARRIER = 0.25;
  CubicSpline2D kernel;
  double d = 1.0, scale = 1.0;
  double phi_touch = 0.0, slope_touch = -1.0;
};

}    // namespace Axisph
}    // namespace LAMMPS_NS

#endif
