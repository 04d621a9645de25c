// The contract suite's list of controllers: the finite-output sweep, the property tests, the fuzz
// harness and the allocation test each run over this list, so a new controller is in all of
// them by being added here (with its name).
#pragma once

#include <tuple>

#include "unicycle_control/unicycle_control.hpp"

namespace contract {

namespace uc = unicycle_control;

/// One controller of the list: its type and a name for messages.
template <typename C>
struct Entry {
  using Controller = C;
  const char* name;
};

/// Every controller of the library, paper and practical, kinematic and dynamic.
template <typename S>
auto controllers() {
  return std::make_tuple(Entry<uc::KinematicController<S>>{"paper kinematic"},
                         Entry<uc::DynamicController<S>>{"paper dynamic"},
                         Entry<uc::TrackedKinematicController<S>>{"paper tracked kinematic"},
                         Entry<uc::PracticalKinematicController<S>>{"practical kinematic"},
                         Entry<uc::PracticalDynamicController<S>>{"practical dynamic"});
}

inline constexpr int kControllerCount = 5;

/// Calls @p f(entry) for every controller of the list.
template <typename S, typename F>
void for_each_controller(F&& f) {
  std::apply([&](auto... entry) { (f(entry), ...); }, controllers<S>());
}

/// The controller's state from a dynamic state: the pose for a kinematic controller.
template <typename C, typename S>
typename C::State state_for(const uc::DynamicState<S>& s) {
  if constexpr (C::State::RowsAtCompileTime == 3) {
    return typename C::State(s.template head<3>());
  } else {
    return s;
  }
}

}  // namespace contract
