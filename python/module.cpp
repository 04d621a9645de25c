// The Python module unicycle_control: the C++ library's models, controllers, control loop and
// simulations in double precision, with NumPy arrays for every vector.
#include <unicycle_control/version.hpp>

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
  m.attr("__version__") = UNICYCLE_CONTROL_VERSION_STRING;
  ucpy::bind_parameters(m);
  ucpy::bind_models(m);
  ucpy::bind_controllers(m);
  ucpy::bind_simulation(m);
}
