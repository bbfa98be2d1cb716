// The penalty contact against its potential, and the viscosity switch.

#include "check.h"

#include "axisph_contact.h"
#include "axisph_kernel.h"
#include "axisph_viscosity.h"

using namespace LAMMPS_NS::Axisph;

// the kernel penalty: on a flat interface the other body's share of the kernel sum reaches
// phi_c at touching and grows as the surfaces approach; kappa makes the contact layer as
// stiff as the material
TEST(penalty_calibration)
{
  LAMMPS_NS::Axisph::CubicSpline2D kernel;
  const double d = 0.25e-6;
  kernel.set(2.0 * d);
  ContactPenalty p;
  p.set_coeffs({});
  p.calibrate(kernel, d);
  CHECK(p.threshold() > 0.05 && p.threshold() < 0.5);
  // a second calibration at another scale: phi_c is scale free
  ContactPenalty q;
  q.set_coeffs({});
  LAMMPS_NS::Axisph::CubicSpline2D big;
  big.set(2.0 * 1e-3);
  q.calibrate(big, 1e-3);
  CHECK_NEAR(q.threshold(), p.threshold(), 1e-10);
  // the planar pressure of an approach 2 delta of two surfaces: 2 kappa D phi'^2 delta =
  // M delta / D per surface, so kappa D^2 phi'^2 = M
  const double m = 100e9;
  ContactPenalty stiff;
  stiff.set_coeffs({2.0, 0.0});
  stiff.calibrate(kernel, d);
  CHECK_NEAR(stiff.kappa(m), 2.0 * p.kappa(m), 1e-14);
  CHECK(p.friction() == 0.0);
}

TEST(penalty_rejects_bad_coefficients)
{
  ContactPenalty p;
  bool rejected = false;
  try {
    p.set_coeffs({0.0, 0.0});
  } catch (CoeffError &) {
    rejected = true;
  }
  CHECK(rejected);
}

// the wall penalty: the rows behind the plane and in front of it make up the whole kernel
// sum (partition of unity of the smeared lattice), no overlap before touching, a slope
// that is the derivative of the overlap, and the barrier close to the plane
TEST(wall_penalty)
{
  LAMMPS_NS::Axisph::CubicSpline2D kernel;
  const double d = 0.25e-6;
  kernel.set(2.0 * d);
  WallPenalty wall;
  wall.calibrate(kernel, d, 1.0);
  for (double dist : {0.0, 0.1 * d, 0.5 * d, 0.77 * d}) {
    // the rows in front of the plane: those behind it seen from the mirrored distance
    double s1 = 0.0, s2 = 0.0;
    const double behind = wall.phi(dist, s1), front = wall.phi(-dist, s2);
    CHECK_NEAR(behind + front, 1.0, 1e-4);
  }
  double dpsi = 1.0;
  CHECK(wall.overlap(0.5 * d, dpsi) == 0.0 && dpsi == 0.0);
  CHECK(wall.overlap(0.6 * d, dpsi) == 0.0);
  for (double dist : {0.45 * d, 0.3 * d, 0.05 * d}) {
    const double e = 1e-6 * d;
    double a = 0.0, b = 0.0;
    const double psi = wall.overlap(dist, dpsi);
    const double diff = (wall.overlap(dist + e, a) - wall.overlap(dist - e, b)) / (2.0 * e);
    CHECK(psi > 0.0 && dpsi < 0.0);
    CHECK_NEAR(dpsi, diff, 1e-6);
  }
  // the contact energy and force: the force is minus the energy's slope, the barrier joins
  // the penalty smoothly at d0 = D / 4 and grows without bound towards the plane
  const double v = d * d, mod = 100e9, rho = 2700.0;
  for (double dist : {0.4 * d, 0.26 * d, 0.24 * d, 0.1 * d, 0.01 * d}) {
    const double e = 1e-7 * d;
    const auto c = wall.contact(dist, v, mod, rho);
    const double slope = (wall.contact(dist + e, v, mod, rho).energy -
                          wall.contact(dist - e, v, mod, rho).energy) / (2.0 * e);
    CHECK_NEAR(c.force, -slope, 1e-5);
    CHECK(c.force > 0.0 && c.omega2 >= wall.omega2(mod, rho));
  }
  const auto above = wall.contact(0.25 * d * (1.0 + 1e-9), v, mod, rho);
  const auto below = wall.contact(0.25 * d * (1.0 - 1e-9), v, mod, rho);
  CHECK_NEAR(above.force, below.force, 1e-6);
  CHECK(wall.contact(1e-3 * d, v, mod, rho).force > 100.0 * wall.contact(0.25 * d, v, mod, rho).force);
  // the contact pressure of a small approach delta: kappa V psi'^2 delta per particle of
  // volume V = D^2 is M delta / D per area D
  const double m = 100e9, delta = 1e-4 * d;
  double slope = 0.0;
  const double psi = wall.overlap(0.5 * d - delta, slope);
  const double force = wall.kappa(m) * d * d * psi * -slope;
  CHECK_NEAR(force / d, m * delta / d, 1e-3);
}

// Balsara's switch: down to its floor in pure shear and rotation, on in compression
TEST(balsara_switch)
{
  ViscosityBalsara v;
  v.set_coeffs({1.0, 2.0, 0.01});
  const double c = 6000.0, h = 1e-6;
  CHECK(v.factor(0.0, 1e8, c, h) == 0.35);
  CHECK(v.factor(-1e8, 0.0, c, h) > 0.99);
  CHECK(v.factor(-1e6, 1e9, c, h) == 0.35);
  CHECK_NEAR(v.factor(-1e9, 1e9, c, h), 0.5, 1e-3);
  CHECK(v.set_option("fmin", 0.0) && !v.set_option("decay", 0.1));
  CHECK(v.factor(0.0, 1e8, c, h) == 0.0);
  ViscosityMonaghan paper;
  paper.set_coeffs({1.0, 2.0, 0.01});
  CHECK(paper.factor(0.0, 1e8, c, h) == 1.0);
  // Pi acts on approaching pairs only (a compression, like a pressure: < 0) and scales
  // with the switch; b at r_a - 1 um moving away from a (-10 m/s) does not approach
  const auto pair = v.with_length(h);
  CHECK(pair(1e-6, 0.0, -10.0, 0.0, c, 2700.0, 1.0) == 0.0);
  const double pi = pair(1e-6, 0.0, 10.0, 0.0, c, 2700.0, 1.0);
  CHECK(pi < 0.0);
  CHECK_NEAR(pair(1e-6, 0.0, 10.0, 0.0, c, 2700.0, 0.5), 0.5 * pi, 1e-14);
}

// Cullen and Dehnen's switch: on where the compression grows, off again in a steady
// compression (decay over h / (decay c)), never on in a shear that grows
TEST(cullen_dehnen_switch)
{
  ViscosityCullenDehnen v;
  v.set_coeffs({1.0, 2.0, 0.01});
  const double c = 6000.0, h = 1e-6, dt = 1e-11;
  double a = 0.0, last = 0.0;
  // the setup (dt = 0) records the divergence and leaves the share at its floor
  CHECK(v.switch_after_step(-1e8, 0.0, c, h, 0.0, a, last) == 0.05);
  CHECK(a == 0.0 && last == -1e8);
  // a steady compression does not switch it on
  CHECK(v.switch_after_step(-1e8, 0.0, c, h, dt, a, last) == 0.05);
  // a compression that grows by 1e8 / s in one step: A = 1e19 / s^2, (2h)^2 A = 4e7 m^2/s^2
  last = 0.0;
  const double xi = 1e8 / (1e8 + 1e-4 * c / h);
  const double on = v.switch_after_step(-1e8, 0.0, c, h, dt, a, last);
  CHECK_NEAR(on, xi * 4e7 / (c * c + 4e7), 1e-12);
  // then steady: decays as exp(-n dt decay c / h) towards 0
  double now = on;
  for (int n = 0; n < 100; n++) now = v.switch_after_step(-1e8, 0.0, c, h, dt, a, last);
  CHECK_NEAR(now, on * exp(-100 * dt * 0.05 * c / h), 1e-12);
  // a growing shear without compression: xi = 0
  double b = 0.0, lastb = 0.0;
  CHECK(v.switch_after_step(0.0, 1e9, c, h, dt, b, lastb) == 0.05 && b == 0.0);
  // options
  CHECK(v.set_option("fmin", 0.0) && v.set_option("decay", 0.2) && !v.set_option("x", 1.0));
  CHECK(v.switch_after_step(0.0, 1e9, c, h, dt, b, lastb) == 0.0);
  bool thrown = false;
  try {
    v.set_option("decay", 0.0);
  } catch (CoeffError &) {
    thrown = true;
  }
  CHECK(thrown);
}
