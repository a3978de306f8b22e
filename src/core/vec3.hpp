#pragma once
// A 3-vector of doubles with the arithmetic the force loop needs. Plain aggregate, no hidden
// state, so arrays of it are dense and trivially copyable.
#include <cmath>

#include "core/kernel.hpp"

namespace spreadsim {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  SPREADSIM_HOST_DEVICE constexpr Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  SPREADSIM_HOST_DEVICE constexpr Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  SPREADSIM_HOST_DEVICE constexpr Vec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  SPREADSIM_HOST_DEVICE constexpr double operator[](int axis) const {
    return axis == 0 ? x : (axis == 1 ? y : z);
  }
  SPREADSIM_HOST_DEVICE constexpr double& operator[](int axis) {
    return axis == 0 ? x : (axis == 1 ? y : z);
  }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

SPREADSIM_HOST_DEVICE constexpr Vec3 operator+(Vec3 a, const Vec3& b) {
  return a += b;
}
SPREADSIM_HOST_DEVICE constexpr Vec3 operator-(Vec3 a, const Vec3& b) {
  return a -= b;
}
SPREADSIM_HOST_DEVICE constexpr Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
SPREADSIM_HOST_DEVICE constexpr Vec3 operator*(Vec3 a, double s) {
  return a *= s;
}
SPREADSIM_HOST_DEVICE constexpr Vec3 operator*(double s, Vec3 a) {
  return a *= s;
}
SPREADSIM_HOST_DEVICE constexpr double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
SPREADSIM_HOST_DEVICE constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
SPREADSIM_HOST_DEVICE constexpr double norm_squared(const Vec3& a) {
  return dot(a, a);
}
SPREADSIM_HOST_DEVICE inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

}  // namespace spreadsim
