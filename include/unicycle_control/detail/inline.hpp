/// @file
/// @brief UNICYCLE_CONTROL_INLINE: force-inlines the small functions of the control and step path.
///
/// Inlined into one loop, the stages of an RK4 step keep most of their 2-, 3- and 5-element
/// vectors in registers instead of passing them through memory between calls (README,
/// Performance: 0.94x instead of 1.04x odeint's step).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define UNICYCLE_CONTROL_INLINE inline __attribute__((always_inline))
#else
#define UNICYCLE_CONTROL_INLINE inline
#endif
