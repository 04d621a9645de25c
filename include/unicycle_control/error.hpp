/// @file
/// @brief How the library refuses an invalid parameter: the InvalidParameter exception, or,
/// built without exceptions, a replaceable handler.
///
/// `UNICYCLE_CONTROL_NO_EXCEPTIONS` is 1 when the compiler has exceptions off (`-fno-exceptions`)
/// and 0 otherwise; define it to 1 yourself to take the handler path with exceptions on. With 0,
/// a refused field throws InvalidParameter. With 1, it calls the handler installed by
/// set_invalid_parameter_handler() with the same field, value and requirement the exception would
/// carry, and the default handler writes the exception's message to stderr and calls
/// std::abort(). A handler must not return (reset the board, enter a safe state, longjmp); if it
/// does, the library calls std::abort(), since the object being built has no valid state.
#pragma once

#include <stdexcept>
#include <string>

#if !defined(UNICYCLE_CONTROL_NO_EXCEPTIONS)
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
/// @brief 1: refusals go to the handler; 0: they throw InvalidParameter (see the file's comment).
#define UNICYCLE_CONTROL_NO_EXCEPTIONS 0
#else
/// @brief 1: refusals go to the handler; 0: they throw InvalidParameter (see the file's comment).
#define UNICYCLE_CONTROL_NO_EXCEPTIONS 1
#endif
#endif

#if UNICYCLE_CONTROL_NO_EXCEPTIONS
#include <atomic>
#include <cstdio>
#include <cstdlib>
#endif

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

#if UNICYCLE_CONTROL_NO_EXCEPTIONS

/// @brief What the library calls, built without exceptions, where it would throw
/// InvalidParameter: the same field ("Struct::field"), value (formatted) and requirement.
/// It must not return.
using InvalidParameterHandler = void (*)(const char* field, const char* value,
                                         const char* requirement);

/// @brief The handler used until another is set: InvalidParameter's message on stderr, then
/// std::abort().
[[noreturn]] inline void default_invalid_parameter_handler(const char* field, const char* value,
                                                           const char* requirement) noexcept {
  std::fprintf(stderr, "unicycle_control: %s = %s is invalid (%s)\n", field, value, requirement);
  std::abort();
}

namespace detail {
inline std::atomic<InvalidParameterHandler> invalid_parameter_handler{nullptr};
}  // namespace detail

/// @brief Installs @p handler for every later refusal, in every thread.
/// @param handler The new handler; nullptr restores default_invalid_parameter_handler().
/// @return The handler it replaces (nullptr for the default).
inline InvalidParameterHandler set_invalid_parameter_handler(
    InvalidParameterHandler handler) noexcept {
  return detail::invalid_parameter_handler.exchange(handler);
}

#endif

namespace detail {

/// @brief The one way out of the library for a refused parameter (see the file's comment).
/// @throws InvalidParameter built from the three parts, when exceptions are on.
[[noreturn]] inline void reject(const char* field, const char* value, const char* requirement) {
#if UNICYCLE_CONTROL_NO_EXCEPTIONS
  if (const InvalidParameterHandler handler = invalid_parameter_handler.load()) {
    handler(field, value, requirement);
  } else {
    default_invalid_parameter_handler(field, value, requirement);
  }
  std::abort();  // a handler that returned: the object being built has no valid state
#else
  throw InvalidParameter(field, value, requirement);
#endif
}

}  // namespace detail

}  // namespace unicycle_control
