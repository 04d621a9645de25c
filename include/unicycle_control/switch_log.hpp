/// @file
/// @brief A fixed-capacity record of law switches for a control loop: allocation-free.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <array>

namespace unicycle_control {

/// @brief Counts every switch and keeps the times of the most recent @p Capacity of them.
template <typename Scalar, int Capacity = 32>
class SwitchLog {
  static_assert(Capacity > 0, "SwitchLog: Capacity must be positive");

 public:
  /// @brief Records a switch at time @p t [s].
  void record(const Scalar& t) noexcept {
    times_[static_cast<std::size_t>(count_ % Capacity)] = t;
    ++count_;
  }

  /// @brief Forgets every switch.
  void clear() noexcept { count_ = 0; }

  /// @brief The number of switches since the last clear().
  long count() const noexcept { return count_; }

  /// @brief How many switch times are kept: min(count(), Capacity).
  int size() const noexcept { return count_ < Capacity ? static_cast<int>(count_) : Capacity; }

  /// @brief The @p i-th kept switch time, oldest first (0 ≤ i < size()).
  Scalar operator[](int i) const noexcept {
    const long first = count_ > Capacity ? count_ - Capacity : 0;
    return times_[static_cast<std::size_t>((first + i) % Capacity)];
  }

  /// @brief The capacity, as a value.
  static constexpr int capacity() noexcept { return Capacity; }

 private:
  std::array<Scalar, static_cast<std::size_t>(Capacity)> times_{};
  long count_ = 0;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(SwitchLog);

}  // namespace unicycle_control
