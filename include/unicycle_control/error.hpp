/// @file
/// @brief The library's exception type for invalid parameters.
#pragma once

#include <stdexcept>
#include <string>

namespace unicycle_control {

/// @brief Thrown when a parameter struct holds a value outside its valid range.
///
/// The message names the offending field (as `Struct::field`) and its value, e.g.
/// `unicycle_control: KinematicInvariantGains::k1 = -1 is invalid (must be finite and > 0)`.
class InvalidParameter : public std::invalid_argument {
 public:
  /// @param field Qualified field name, e.g. "DynamicModelParams::mass".
  /// @param value The rejected value, already formatted.
  /// @param requirement What a valid value satisfies, e.g. "must be finite and > 0".
  InvalidParameter(const std::string& field, const std::string& value,
                   const std::string& requirement)
      : std::invalid_argument("unicycle_control: " + field + " = " + value + " is invalid (" +
                              requirement + ")"),
        field_(field) {}

  /// @brief The qualified name of the rejected field.
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace unicycle_control
