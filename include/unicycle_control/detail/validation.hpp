/// @file
/// @brief Parameter checks shared by the parameter structs' validate() members.
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <type_traits>

#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/error.hpp"

namespace unicycle_control::detail {

/// @brief A refusal's text, built without the heap: built without exceptions, the refusal path
/// stays in firmware. Text past kCapacity - 1 characters is cut.
class Text {
 public:
  static constexpr int kCapacity = 256;  ///< bytes, the terminating NUL included

  Text() noexcept { data_[0] = '\0'; }
  /// @param words The text's start.
  explicit Text(const char* words) noexcept : Text() { append(words); }

  /// @brief Appends @p words.
  Text& append(const char* words) noexcept {
    while (*words != '\0' && size_ < kCapacity - 1) {
      data_[size_++] = *words++;
    }
    data_[size_] = '\0';
    return *this;
  }

  /// @brief Appends @p number as `std::ostream` with precision 17 writes it (`%.17g`, `%lld`).
  template <typename Number>
  Text& value(const Number& number) {
    char digits[40];
    if constexpr (std::is_integral_v<Number>) {
      std::snprintf(digits, sizeof digits, "%lld", static_cast<long long>(number));
    } else if constexpr (std::is_floating_point_v<Number>) {
      std::snprintf(digits, sizeof digits, "%.17g", static_cast<double>(number));
    } else {  // a custom scalar (an autodiff type): its own operator<<
      std::ostringstream out;
      out.precision(17);
      out << number;
      return append(out.str().c_str());
    }
    return append(digits);
  }

  /// @brief The text, NUL-terminated.
  const char* c_str() const noexcept { return data_; }

 private:
  char data_[kCapacity];
  int size_ = 0;
};

/// @brief @p value formatted for a refusal's message.
template <typename Scalar>
Text format_value(const Scalar& value) {
  return Text().value(value);
}

/// @throws InvalidParameter unless @p value is finite and strictly positive.
template <typename Scalar>
void require_positive(const char* field, const Scalar& value) {
  if (!is_finite(value) || !(value > Scalar(0))) {
    reject(field, format_value(value).c_str(), "must be finite and > 0");
  }
}

/// @throws InvalidParameter unless @p value is strictly positive; +∞ (no bound) is allowed.
template <typename Scalar>
void require_positive_bound(const char* field, const Scalar& value) {
  if (!(value > Scalar(0))) {
    reject(field, format_value(value).c_str(), "must be > 0 (+inf: no bound)");
  }
}

/// @throws InvalidParameter unless @p value is finite and not negative.
template <typename Scalar>
void require_non_negative(const char* field, const Scalar& value) {
  if (!is_finite(value) || value < Scalar(0)) {
    reject(field, format_value(value).c_str(), "must be finite and >= 0");
  }
}

/// @throws InvalidParameter unless @p value is within [lo, hi] (and so finite).
template <typename Scalar>
void require_within(const char* field, const Scalar& value, const Scalar& lo, const Scalar& hi,
                    const char* what) {
  if (!(value >= lo && value <= hi)) {
    reject(field, format_value(value).c_str(), what);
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
    reject(step_field, format_value(step).c_str(),
           Text("with duration = ")
               .value(duration)
               .append(" gives ")
               .value(count)
               .append(" steps, more than the ")
               .value(max_count)
               .append(" allowed")
               .c_str());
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
