#pragma once
// Small fixed-size vector Vec<D> (D = 2 or 3) and the spin algebra that lets one
// contact law serve both dimensions: in 2D a spin is a scalar about z.
#include <array>
#include <cmath>
#include <type_traits>

namespace tdem {

template <int D>
struct Vec {
  static_assert(D == 2 || D == 3, "thermodem supports D = 2 and D = 3");
  std::array<double, D> c{};

  constexpr double& operator[](int i) { return c[i]; }
  constexpr double operator[](int i) const { return c[i]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] += o.c[i];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] -= o.c[i];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int i = 0; i < D; ++i) c[i] *= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
  friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
  friend constexpr Vec operator/(Vec a, double s) { return a *= (1.0 / s); }
  friend constexpr Vec operator-(Vec a) { return a *= -1.0; }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}
template <int D>
inline double norm(const Vec<D>& a) {
  return std::sqrt(dot(a, a));
}
template <int D>
constexpr double norm2(const Vec<D>& a) {
  return dot(a, a);
}

/// Angular quantities (spin, torque): a 3-vector in 3D, the z component in 2D.
template <int D>
using Spin = std::conditional_t<D == 3, Vec3, double>;

constexpr double spin_dot(double a, double b) { return a * b; }
constexpr double spin_dot(const Vec3& a, const Vec3& b) { return dot(a, b); }
inline double spin_norm(double a) { return std::abs(a); }
inline double spin_norm(const Vec3& a) { return norm(a); }

/// w x r for a spin w and an in-plane vector r.
constexpr Vec2 cross(double w, const Vec2& r) { return Vec2{{-w * r[1], w * r[0]}}; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
/// r x F for two in-plane vectors: the z component.
constexpr double cross(const Vec2& r, const Vec2& f) { return r[0] * f[1] - r[1] * f[0]; }

}  // namespace tdem
