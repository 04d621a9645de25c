/// @file
/// @brief UNICYCLE_CONTROL_INLINE: force-inlines the small functions of the control and step path.
///
/// Inlined into one loop, the stages of an RK4 step keep their 2- and 5-element vectors in
/// registers; left as calls, each vector built one coefficient at a time is stored and read back
/// as a 16-byte packet, a store-to-load forwarding stall on x86 (see README, Performance).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define UNICYCLE_CONTROL_INLINE inline __attribute__((always_inline))
#else
#define UNICYCLE_CONTROL_INLINE inline
#endif
