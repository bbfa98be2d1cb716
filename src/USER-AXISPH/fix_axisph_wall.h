/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(axisph/wall,FixAxisphWall);
// clang-format on
#else

#ifndef LMP_FIX_AXISPH_WALL_H
#define LMP_FIX_AXISPH_WALL_H

#include "fix.h"

#include "axisph_contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixAxisph;

class FixAxisphWall : public Fix {
 public:
  FixAxisphWall(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

 private:
  // one plane: the face (0 = xhi, 1 = ylo, 2 = yhi, 3 = xlo) and its position (or the
  // box edge)
  struct Plane {
    int face;
    bool edge;
    double coord;
  };
  std::vector<Plane> planes;
  double stiffness, damping;
  FixAxisph *fix;
  Axisph::WallPenalty wall;
  std::vector<double> damping_of;    // c of the damping of each atom type (with damping)
  double energy, forces[4];

  double position(const Plane &plane) const;
  void check_sides();
};

}    // namespace LAMMPS_NS

#endif
#endif
