// Small 3x3 matrix for the hull's orientation (ship frame to world). Rows are stored, and a
// product m * v is evaluated as each row dotted with v, left to right: for a rotation about z
// alone this rounds exactly as rotate_z does (the zero entries add signed zeros), so a
// kinematic hull moved through a Mat3 gives the same bits as before the free hull existed.
#pragma once
#include <cmath>

#include "core/vec3.h"

namespace icedem {

struct Mat3 {
  Vec3 r0{1, 0, 0}, r1{0, 1, 0}, r2{0, 0, 1};  // rows
  Vec3 operator*(const Vec3& v) const { return {dot(r0, v), dot(r1, v), dot(r2, v)}; }
  Vec3 col(int k) const { return {r0[k], r1[k], r2[k]}; }
  Mat3 transposed() const { return {col(0), col(1), col(2)}; }
  Mat3 operator*(const Mat3& o) const {
    const Mat3 t = o.transposed();
    return {Vec3{dot(r0, t.r0), dot(r0, t.r1), dot(r0, t.r2)},
            Vec3{dot(r1, t.r0), dot(r1, t.r1), dot(r1, t.r2)},
            Vec3{dot(r2, t.r0), dot(r2, t.r1), dot(r2, t.r2)}};
  }
};

// M^T v without forming the transpose.
inline Vec3 transpose_times(const Mat3& m, const Vec3& v) {
  return {dot(m.col(0), v), dot(m.col(1), v), dot(m.col(2), v)};
}

// Rotation by `heading` (rad) about the vertical axis, counter-clockwise seen from above.
inline Mat3 rotation_z(double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {Vec3{c, -s, 0}, Vec3{s, c, 0}, Vec3{0, 0, 1}};
}

// Rotation by the vector `w` (axis times angle, rad): Rodrigues' formula.
inline Mat3 rotation_vector(const Vec3& w) {
  const double a = norm(w);
  if (a < 1e-300) return {};
  const Vec3 k = w / a;
  const double c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {Vec3{c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
          Vec3{t * k.y * k.x + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x},
          Vec3{t * k.z * k.x - s * k.y, t * k.z * k.y + s * k.x, c + t * k.z * k.z}};
}

// The nearest rotation to an almost-orthonormal m (Gram-Schmidt on the rows), so that
// rounding in a long run of small rotations does not shear the hull.
inline Mat3 orthonormalised(const Mat3& m) {
  const Vec3 a = m.r0 / norm(m.r0);
  Vec3 b = m.r1 - a * dot(a, m.r1);
  b = b / norm(b);
  return {a, b, cross(a, b)};
}

// Roll, pitch and yaw (rad) of a ship-to-world rotation R = Rz(yaw) Ry(pitch) Rx(roll), the
// usual order of ship motions. Pitch is positive bow down (a right-handed turn about the
// ship's y axis, which points to port); roll is positive starboard down.
struct Attitude {
  double roll = 0, pitch = 0, yaw = 0;
};
inline Attitude attitude(const Mat3& R) {
  Attitude a;
  a.pitch = std::asin(std::fmax(-1.0, std::fmin(1.0, -R.r2.x)));
  a.roll = std::atan2(R.r2.y, R.r2.z);
  a.yaw = std::atan2(R.r1.x, R.r0.x);
  return a;
}

}  // namespace icedem
