/// @file
/// @brief Numeric helpers that keep working under -ffast-math and for custom scalars.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control::detail {

/// @brief True when @p value is neither NaN nor ±Inf.
///
/// For float and double the test reads the exponent bits, so it stays correct when the user
/// compiles with -ffast-math (where std::isfinite may be folded to `true`). Other scalar types
/// (Eigen::AutoDiffScalar, which has no isfinite) use x − x == 0, false for ±Inf and NaN.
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
    const Scalar zero = value - value;
    return zero == zero;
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
    return value != value;  // NOLINT(misc-redundant-expression): true only for NaN
  }
}

/// @brief Largest |η| the invariant-manifold laws act on; beyond it the state is numerically on
/// the singular set (r below one rounding unit of |x3|), and the singular term saturates here.
template <typename Scalar>
Scalar eta_saturation() noexcept {
  return Scalar(1) / std::numeric_limits<Scalar>::epsilon();
}

/// @brief The singular term (x3 / r²) · (x1, x2) of laws (6) and (8), bounded and finite.
///
/// |(x3 / r²) x_i| ≤ |x3| / r = |η| (docs/derivations.md, note 7). Where |η| ≤ 1/ε (tested as
/// (ε x3)² ≤ r², no square root, no overflow) it is computed with one division; beyond that the
/// state is numerically on the singular set (r below one rounding unit of |x3|) and η saturates at
/// ±1/ε. Where r² is below the smallest normal number, 1/r² could overflow: the term is dropped
/// there, as exactly at r = 0, where the law is undefined.
template <typename Scalar>
struct SingularTerm {
  Scalar t1;  ///< (x3 / r²) x1
  Scalar t2;  ///< (x3 / r²) x2
};

template <typename Scalar>
UNICYCLE_CONTROL_INLINE SingularTerm<Scalar> singular_term(const Scalar& x1, const Scalar& x2,
                                                           const Scalar& x3) noexcept {
  using std::sqrt;
  const Scalar r2 = x1 * x1 + x2 * x2;
  if (!(r2 >= std::numeric_limits<Scalar>::min())) {
    return {Scalar(0), Scalar(0)};
  }
  const Scalar scaled = x3 * std::numeric_limits<Scalar>::epsilon();
  if (scaled * scaled <= r2) {
    const Scalar q = x3 / r2;  // |q x_i| <= |x3| / r <= cap
    return {q * x1, q * x2};
  }
  const auto cap = eta_saturation<Scalar>();
  const Scalar q = (x3 > Scalar(0) ? cap : -cap) / sqrt(r2);  // η = ±cap, times x_i / r
  return {q * x1, q * x2};
}

}  // namespace unicycle_control::detail
