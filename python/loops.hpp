// What controllers.cpp and simulation.cpp share: the Python ControlLoop (one class over the
// C++ loop of each controller) and the named tuples the calls return.
#pragma once

#include <unicycle_control/unicycle_control.hpp>
#include <variant>

#include "bindings.hpp"

namespace unicycle_control::python {

/// Python's ControlLoop: which C++ loop is decided by the controller parameters it was made with.
/// A struct around the variant: pybind11's stl.h would cast a bare variant as a Union of values.
struct AnyLoop {
  std::variant<ControlLoop<KinematicControllerd>, ControlLoop<DynamicControllerd>,
               ControlLoop<TrackedKinematicControllerd>, ControlLoop<PracticalKinematicControllerd>,
               ControlLoop<PracticalDynamicControllerd>>
      loop;
};

/// The namedtuple types, set once at import (a reference kept for the interpreter's life).
inline py::handle
    control_output_type;             // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
inline py::handle loop_output_type;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

inline py::object control_output(const py::array_t<double>& input, Law law) {
  return control_output_type(input, law);
}

inline py::object loop_output(const py::array_t<double>& command, Law law, LoopStatus status) {
  return loop_output_type(command, law, status);
}

}  // namespace unicycle_control::python
