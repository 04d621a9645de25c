/// @file
/// @brief UNICYCLE_CONTROL_INLINE: force-inlines the small functions of the control and step path.
///
/// Inlined into one loop, the stages of an RK4 step keep most of their 2-, 3- and 5-element
/// vectors in registers instead of passing them through memory between calls
/// (docs/performance.md, "What made the step fast": the closed loop's right-hand side is a class,
/// as GCC kept a lambda out of line).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define UNICYCLE_CONTROL_INLINE inline __attribute__((always_inline))
#else
#define UNICYCLE_CONTROL_INLINE inline
#endif
