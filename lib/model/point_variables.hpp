#pragma once
#include <array>

#include "model/jet.hpp"

namespace activesurf {

// Small 3-vector arithmetic over any scalar (double or Taylor2), for the densities.
template <typename T>
using Vec3 = std::array<T, 3>;

template <typename T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The geometric quantities at one quadrature point that the densities depend on; each is a
// linear combination of control positions X_a (slots 0-5) or velocities V_a (slots 6-8)
// with the shape rows of box_spline.hpp:
//   slot 0 x = sum B_a X_a,  1 e_1,  2 e_2,  3 d_1 e_1,  4 d_1 e_2,  5 d_2 e_2,
//   slot 6 v = sum B_a V_a,  7 d_1 v,  8 d_2 v.
// Only the slots a term declares active (element_integrator.hpp) are filled.
template <typename T, int Slots = 9>
struct PointVariables {
  std::array<Vec3<T>, Slots> slot;
  const Vec3<T>& x() const { return slot[0]; }
  const Vec3<T>& e1() const { return slot[1]; }
  const Vec3<T>& e2() const { return slot[2]; }
  const Vec3<T>& e11() const { return slot[3]; }
  const Vec3<T>& e12() const { return slot[4]; }
  const Vec3<T>& e22() const { return slot[5]; }
  const Vec3<T>& v() const { return slot[6]; }
  const Vec3<T>& v1() const { return slot[7]; }
  const Vec3<T>& v2() const { return slot[8]; }
};

// Shape row feeding each slot (rows 0-5 of the shape matrix; velocity slots reuse 0-2).
constexpr int shape_row_of_slot(int slot) { return slot < 6 ? slot : slot - 6; }

}  // namespace activesurf
