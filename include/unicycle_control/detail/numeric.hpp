/// @file
/// @brief Numeric helpers that keep working under -ffast-math and for custom scalars.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace unicycle_control::detail {

/// @brief True when @p value is neither NaN nor ±Inf.
///
/// For float and double the test reads the exponent bits, so it stays correct when the user
/// compiles with -ffast-math (where std::isfinite may be folded to `true`). Other scalar types
/// fall back to an ADL call of isfinite.
template <typename Scalar>
bool is_finite(const Scalar& value) noexcept {
  if constexpr (std::is_same_v<Scalar, double>) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return (bits & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL;
  } else if constexpr (std::is_same_v<Scalar, float>) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return (bits & 0x7f800000U) != 0x7f800000U;
  } else {
    using std::isfinite;
    return isfinite(value);
  }
}

/// @brief True when @p value is NaN; like is_finite(), correct under -ffast-math too.
template <typename Scalar>
bool is_nan(const Scalar& value) noexcept {
  if constexpr (std::is_same_v<Scalar, double>) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return (bits & 0x7fffffffffffffffULL) > 0x7ff0000000000000ULL;
  } else if constexpr (std::is_same_v<Scalar, float>) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return (bits & 0x7fffffffU) > 0x7f800000U;
  } else {
    using std::isnan;
    return isnan(value);
  }
}

/// @brief Largest |η| the invariant-manifold laws act on; beyond it the state is numerically on
/// the singular set (r below one rounding unit of |x3|), and the singular term saturates here.
template <typename Scalar>
Scalar eta_saturation() noexcept {
  return Scalar(1) / std::numeric_limits<Scalar>::epsilon();
}

/// @brief The bounded factors of the singular term x3 / r² · (x1, x2) of laws (6) and (8).
///
/// x3 / r² · x2 = η · (x2 / r) with |x2 / r| ≤ 1 (equations.md, note 7), so the term is computed
/// as a saturated η times a unit vector, never as a division that can overflow. Exactly on
/// r = 0 the unit vector is undefined and taken as zero.
template <typename Scalar>
struct SingularTerm {
  Scalar eta;  ///< η = x3 / r, saturated to ±eta_saturation()
  Scalar e1;   ///< x1 / r (0 when r = 0)
  Scalar e2;   ///< x2 / r (0 when r = 0)
};

template <typename Scalar>
SingularTerm<Scalar> singular_term(const Scalar& x1, const Scalar& x2, const Scalar& x3) noexcept {
  using std::abs;
  using std::sqrt;
  const Scalar r2 = x1 * x1 + x2 * x2;
  if (!(r2 > Scalar(0))) {
    return {Scalar(0), Scalar(0), Scalar(0)};
  }
  const Scalar r = sqrt(r2);
  const auto cap = eta_saturation<Scalar>();
  // |x3| > cap * r cannot overflow: r <= sqrt(max) and cap is far below sqrt(max).
  Scalar eta = cap;
  if (abs(x3) <= cap * r) {
    eta = x3 / r;
  } else if (x3 < Scalar(0)) {
    eta = -cap;
  }
  return {eta, x1 / r, x2 / r};
}

}  // namespace unicycle_control::detail
