// The Python module unicycle_control: the C++ library's models, controllers, control loop and
// simulations in double precision, with NumPy arrays for every vector.
#include <unicycle_control/version.hpp>

#include <string>

#include "bindings.hpp"

PYBIND11_MODULE(unicycle_control, m) {
  namespace ucpy = unicycle_control::python;
  m.doc() =
      "DeVon & Bretl (IROS 2007) unicycle controllers: the kinematic and dynamic models, the "
      "transforms into the nonholonomic integrator and its extended double integrator, the "
      "paper's invariant-manifold and singularity controllers switched on eta, a practical mode "
      "for limited sampled robots, a control loop, and RK4 simulation returning NumPy arrays. "
      "Vectors are 1-D float arrays (any array-like of real numbers is accepted): a pose (x, y, "
      "theta), a dynamic state (x, y, theta, v, omega), an input (v, omega) or (F, N).";
  // Every vector comes and goes as a NumPy array: without NumPy, fail here, saying so, rather
  // than at the first call with a bare ModuleNotFoundError.
  try {
    pybind11::module_::import("numpy");
  } catch (pybind11::error_already_set& e) {
    throw pybind11::import_error(
        std::string("unicycle_control needs NumPy, which this interpreter (") +
        pybind11::str(pybind11::module_::import("sys").attr("executable")).cast<std::string>() +
        ") cannot import: " + e.what() +
        ". Install it (Debian: apt-get install python3-numpy) "
        "or use an interpreter that has it.");
  }
  m.attr("__version__") = UNICYCLE_CONTROL_VERSION_STRING;
  ucpy::bind_parameters(m);
  ucpy::bind_models(m);
  ucpy::bind_controllers(m);
  ucpy::bind_simulation(m);
}
