/// @file
/// @brief Parameter checks shared by the parameter structs' validate() members.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/error.hpp"

namespace unicycle_control::detail {

template <typename Scalar>
std::string format_value(const Scalar& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

/// @throws InvalidParameter unless @p value is finite and strictly positive.
template <typename Scalar>
void require_positive(const char* field, const Scalar& value) {
  if (!is_finite(value) || !(value > Scalar(0))) {
    throw InvalidParameter(field, format_value(value), "must be finite and > 0");
  }
}

/// @throws InvalidParameter unless @p value is strictly positive; +∞ (no bound) is allowed.
template <typename Scalar>
void require_positive_bound(const char* field, const Scalar& value) {
  if (!(value > Scalar(0))) {
    throw InvalidParameter(field, format_value(value), "must be > 0 (+inf: no bound)");
  }
}

/// @throws InvalidParameter unless @p value is finite and not negative.
template <typename Scalar>
void require_non_negative(const char* field, const Scalar& value) {
  if (!is_finite(value) || value < Scalar(0)) {
    throw InvalidParameter(field, format_value(value), "must be finite and >= 0");
  }
}

/// @throws InvalidParameter unless @p value is within [lo, hi] (and so finite).
template <typename Scalar>
void require_within(const char* field, const Scalar& value, const Scalar& lo, const Scalar& hi,
                    const char* what) {
  if (!(value >= lo && value <= hi)) {
    throw InvalidParameter(field, format_value(value), what);
  }
}

/// @brief round(duration / step) as a count, refused when above @p max_count (or not finite):
/// no float-to-integer conversion out of range, no allocation sized from unchecked input.
/// @throws InvalidParameter naming @p step_field, its value, the duration and the count.
template <typename Scalar>
long checked_step_count(const char* step_field, const Scalar& step, const Scalar& duration,
                        double max_count) {
  using std::round;
  const Scalar count = round(duration / step);
  if (!(static_cast<double>(count) <= max_count)) {
    throw InvalidParameter(step_field, format_value(step),
                           "with duration = " + format_value(duration) + " gives " +
                               format_value(count) + " steps, more than the " +
                               format_value(max_count) + " allowed");
  }
  return static_cast<long>(count);
}

/// @brief @p params after `params.validate()`: how every constructor checks its parameters,
/// in its member initialiser, before anything is built from them.
/// @throws InvalidParameter from validate().
template <typename Params>
const Params& validated(const Params& params) {
  params.validate();
  return params;
}

}  // namespace unicycle_control::detail
