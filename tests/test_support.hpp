// Shared helpers for the unit tests: pi, per-scalar tolerances and seeded random states.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

#include <Eigen/Core>

namespace test_support {

/// The tests' pi and degree, in double (the library itself uses EIGEN_PI).
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180;

/// Tolerance for results of a few dozen operations on O(1) values.
template <typename Scalar>
Scalar tight() {
  return std::is_same_v<Scalar, float> ? Scalar(2e-5) : Scalar(1e-12);
}

/// A reproducible generator: every test seeds its own.
inline std::mt19937_64 rng(std::uint64_t seed) { return std::mt19937_64(seed); }

template <typename Vector>
Vector uniform(std::mt19937_64& gen, double lo, double hi) {
  using Scalar = typename Vector::Scalar;
  std::uniform_real_distribution<double> dist(lo, hi);
  Vector v;
  for (int i = 0; i < v.size(); ++i) v[i] = Scalar(dist(gen));
  return v;
}

}  // namespace test_support
