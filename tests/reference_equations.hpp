// The paper's equations written a second time, directly from docs/derivations.md, in plain double
// arithmetic on std::array: no library code, no Eigen, no shared helpers. Tests compare the
// library against these, so a wrong sign, gain or term in either shows as a mismatch.
#pragma once

#include <array>
#include <cmath>

namespace reference {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using Vec5 = std::array<double, 5>;

// (2): z1 = θ, z2 = x cos θ + y sin θ, z3 = x sin θ − y cos θ.
inline Vec3 power_form(double x, double y, double theta) {
  return {theta, x * std::cos(theta) + y * std::sin(theta),
          x * std::sin(theta) - y * std::cos(theta)};
}

// (3): x1 = z1, x2 = z2, x3 = −2 z3 + z1 z2.
inline Vec3 integrator(double x, double y, double theta) {
  const Vec3 z = power_form(x, y, theta);
  return {z[0], z[1], -2.0 * z[2] + z[0] * z[1]};
}

// ρ = (x1, x2, x3, ẋ1, ẋ2) with ẋ1 = ω, ẋ2 = v − ω z3.
inline Vec5 double_integrator(const Vec5& s) {
  const Vec3 z = power_form(s[0], s[1], s[2]);
  const Vec3 x = integrator(s[0], s[1], s[2]);
  return {x[0], x[1], x[2], s[4], s[3] - s[4] * z[2]};
}

// η = x3 / √(x1² + x2²); ±∞ on the singular set r = 0, x3 ≠ 0 (no division by zero there), and
// 0 at the origin, where the controllers act with the invariant law.
inline double eta(double x1, double x2, double x3) {
  const double r = std::hypot(x1, x2);
  if (r == 0) return x3 == 0 ? 0.0 : std::copysign(HUGE_VAL, x3);
  return x3 / r;
}

// Law (6).
inline Vec2 law6(double k1, double k2, const Vec3& x) {
  const double r2 = x[0] * x[0] + x[1] * x[1];
  return {-k1 * x[0] + k2 * x[2] / r2 * x[1], -k1 * x[1] - k2 * x[2] / r2 * x[0]};
}

// Law (7).
inline Vec2 law7(double ks, double kp, const Vec3& x) { return {ks * x[0] + kp, ks * x[1] + kp}; }

// Law (8) on ρ.
inline Vec2 law8(double k1, double k2, double k3, const Vec5& p) {
  const double r2 = p[0] * p[0] + p[1] * p[1];
  return {-k1 * p[0] - k2 * p[3] + k3 * p[2] / r2 * p[1],
          -k1 * p[1] - k2 * p[4] - k3 * p[2] / r2 * p[0]};
}

// Law (9) on ρ.
inline Vec2 law9(double ks1, double ks2, double kd, const Vec5& p) {
  return {ks2 * p[3] + ks1 * p[0] + kd, ks2 * p[4] + ks1 * p[1] + kd};
}

// Inverse input map of (4): ω = u1, v = u2 + z3 u1. Returns (v, ω).
inline Vec2 velocity(const Vec3& z, const Vec2& u) { return {u[1] + z[2] * u[0], u[0]}; }

// Inverse input map of (5): N = I u1, F = m (u2 + u1 z3 + ω² z2). Returns (F, N).
inline Vec2 wrench(const Vec3& z, double omega, double m, double inertia, const Vec2& u) {
  return {m * (u[1] + u[0] * z[2] + omega * omega * z[1]), inertia * u[0]};
}

// The switched kinematic controller at a pose off the singular set: (v, ω) and whether the
// singularity law (7) acted (|η| ≥ η̄).
struct KinematicGains {
  double k1, k2, ks, kp, eta_bar;
};
inline Vec2 kinematic_controller(const KinematicGains& g, double x, double y, double theta,
                                 bool* singular = nullptr) {
  const Vec3 z = power_form(x, y, theta);
  const Vec3 xi = integrator(x, y, theta);
  const bool s = std::abs(eta(xi[0], xi[1], xi[2])) >= g.eta_bar;
  if (singular) *singular = s;
  return velocity(z, s ? law7(g.ks, g.kp, xi) : law6(g.k1, g.k2, xi));
}

// The switched dynamic controller at a state (x, y, θ, v, ω) off the singular set: (F, N).
struct DynamicGains {
  double k1, k2, k3, ks1, ks2, kd, eta_bar, m, inertia;
};
inline Vec2 dynamic_controller(const DynamicGains& g, const Vec5& s, bool* singular = nullptr) {
  const Vec3 z = power_form(s[0], s[1], s[2]);
  const Vec5 p = double_integrator(s);
  const bool sing = std::abs(eta(p[0], p[1], p[2])) >= g.eta_bar;
  if (singular) *singular = sing;
  return wrench(z, s[4], g.m, g.inertia,
                sing ? law9(g.ks1, g.ks2, g.kd, p) : law8(g.k1, g.k2, g.k3, p));
}

}  // namespace reference
