#pragma once
// Small 3D helpers for skeletons (BVH, glTF): vectors, rotation matrices and quaternions. Y is up.
#include <array>
#include <cmath>

namespace fuzzygait::motion {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
  constexpr Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double length() const { return std::sqrt(x * x + y * y + z * z); }
};

constexpr double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Row-major 3x3 rotation; m * v rotates v.
struct Mat3 {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  constexpr double operator()(int r, int c) const { return m[static_cast<std::size_t>(3 * r + c)]; }
  Mat3 operator*(const Mat3& o) const {
    Mat3 out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        double s = 0.0;
        for (int k = 0; k < 3; ++k) s += (*this)(r, k) * o(k, c);
        out.m[static_cast<std::size_t>(3 * r + c)] = s;
      }
    }
    return out;
  }
  constexpr Vec3 operator*(Vec3 v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
};

// Right-handed rotation by `rad` about axis 0 = X, 1 = Y, 2 = Z.
inline Mat3 axis_rotation(int axis, double rad) {
  const double c = std::cos(rad), s = std::sin(rad);
  if (axis == 0) return {{1, 0, 0, 0, c, -s, 0, s, c}};
  if (axis == 1) return {{c, 0, s, 0, 1, 0, -s, 0, c}};
  return {{c, -s, 0, s, c, 0, 0, 0, 1}};
}

// Unit quaternion (w, x, y, z), as glTF stores rotations (there: x, y, z, w).
struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

inline Quat quat_about_axis(int axis, double rad) {
  const double s = std::sin(0.5 * rad);
  Quat q{std::cos(0.5 * rad), 0.0, 0.0, 0.0};
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

inline Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// v turned by the unit quaternion q: v + w t + (q's vector) x t, t = 2 (q's vector) x v.
inline Vec3 rotate(const Quat& q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

inline Mat3 to_matrix(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
           1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
           1 - 2 * (x * x + y * y)}};
}

// The unit quaternion of a rotation matrix (Shepperd's method: the largest of w, x, y, z found first, so
// no division is by a small number), with w >= 0.
inline Quat quat_from_matrix(const Mat3& r) {
  const double trace = r(0, 0) + r(1, 1) + r(2, 2);
  Quat q;
  if (trace >= r(0, 0) && trace >= r(1, 1) && trace >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s};
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2));
    q = {(r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s};
  } else if (r(1, 1) >= r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 - r(0, 0) + r(1, 1) - r(2, 2));
    q = {(r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 - r(0, 0) - r(1, 1) + r(2, 2));
    q = {(r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s};
  }
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return q;
}

// Euler angles (radians) for BVH's "Zrotation Xrotation Yrotation": R = Rz(z) Rx(x) Ry(y).
struct EulerZxy {
  double z = 0.0, x = 0.0, y = 0.0;
};
// The same in degrees, as a BVH file writes them.
struct EulerZxyDeg {
  double z = 0.0, x = 0.0, y = 0.0;
};
inline EulerZxy to_euler_zxy(const Mat3& r) {
  // R(2,1) = sin x; R(0,1) = -sin z cos x; R(1,1) = cos z cos x; R(2,0) = -cos x sin y; R(2,2) = cos x cos y.
  EulerZxy e;
  e.x = std::asin(std::fmax(-1.0, std::fmin(1.0, r(2, 1))));
  e.z = std::atan2(-r(0, 1), r(1, 1));
  e.y = std::atan2(-r(2, 0), r(2, 2));
  return e;
}

}  // namespace fuzzygait::motion
