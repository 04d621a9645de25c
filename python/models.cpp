// The models, the limits, the differential drive, the transforms of Section III and the tuner.
#include "bindings.hpp"

#include <unicycle_control/unicycle_control.hpp>

namespace unicycle_control::python {
namespace {

/// A const member function of one typed vector, as a method taking any array-like by name.
template <typename Class, typename Result, typename Argument>
auto vector_method(Result (Class::*method)(const Argument&) const noexcept, const char* name) {
  return [method, name](const Class& self, const py::object& value) {
    return to_array((self.*method)(vector_arg<Argument::RowsAtCompileTime>(value, name)));
  };
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<KinematicModeld> kinematic(
      m, "KinematicModel", "The kinematic unicycle (1): state (x, y, theta), input (v, omega).");
  kinematic.def(py::init<>())
      .def(py::pickle([](const KinematicModeld&) { return py::tuple(); },
                      [](const py::tuple&) { return KinematicModeld(); }))
      .def("__repr__", [](const KinematicModeld&) { return std::string("KinematicModel()"); })
      .def(
          "derivative",
          [](const KinematicModeld& model, const py::object& pose, const py::object& velocity) {
            return to_array(
                model.derivative(vector_arg<3>(pose, "pose"), vector_arg<2>(velocity, "velocity")));
          },
          py::arg("pose"), py::arg("velocity"), "d(x, y, theta)/dt for the input (v, omega).");
  // Sizes as class attributes (a static property cannot carry a docstring).
  kinematic.attr("state_size") = 3;
  kinematic.attr("input_size") = 2;

  py::class_<DynamicModeld> dynamic(m, "DynamicModel",
                                    "The dynamic unicycle (2): state (x, y, theta, v, omega), "
                                    "input (F, N), mass m and inertia I.");
  dynamic
      .def(py::init([](const DynamicModelParamsd& params) {
             return naming_path({{py::cast(params), "params"}},
                                [&] { return DynamicModeld(params); });
           }),
           py::arg("params") = DynamicModelParamsd{},
           "Raises InvalidParameter if m or I is not positive.")
      .def(
          "derivative",
          [](const DynamicModeld& model, const py::object& state, const py::object& wrench) {
            return to_array(
                model.derivative(vector_arg<5>(state, "state"), vector_arg<2>(wrench, "wrench")));
          },
          py::arg("state"), py::arg("wrench"), "d(x, y, theta, v, omega)/dt for the input (F, N).")
      .def_property_readonly("params", &DynamicModeld::params, "m and I (a copy)")
      .def("__repr__",
           [](const DynamicModeld& model) {
             return "DynamicModel(" + py::repr(py::cast(model.params())).cast<std::string>() + ")";
           })
      .def(py::pickle([](const DynamicModeld& model) { return py::make_tuple(model.params()); },
                      [](const py::tuple& state) {
                        return DynamicModeld(state[0].cast<DynamicModelParamsd>());
                      }));
  dynamic.attr("state_size") = 5;
  dynamic.attr("input_size") = 2;

  m.def(
      "limit",
      [](const py::object& velocity, const VelocityLimitsd& limits) {
        limits.validate();
        return to_array(limit(Velocityd(vector_arg<2>(velocity, "input")), limits));
      },
      py::arg("input"), py::arg("limits"), "(v, omega) within VelocityLimits (NaN becomes 0).");
  m.def(
      "limit",
      [](const py::object& wrench, const WrenchLimitsd& limits) {
        limits.validate();
        return to_array(limit(Wrenchd(vector_arg<2>(wrench, "input")), limits));
      },
      py::arg("input"), py::arg("limits"), "(F, N) within WrenchLimits (NaN becomes 0).");

  using DD = DifferentialDrived;
  py::class_<DD>(m, "DifferentialDrive",
                 "Wheel speeds and torques of a differential drive, to and from (v, omega) and "
                 "(F, N); entries are (left, right).")
      .def(py::init([](const DifferentialDriveParamsd& params) {
             return naming_path({{py::cast(params), "params"}}, [&] { return DD(params); });
           }),
           py::arg("params") = DifferentialDriveParamsd{},
           "Raises InvalidParameter if a field is not positive.")
      .def("wheel_speeds", vector_method(&DD::wheel_speeds, "velocity"), py::arg("velocity"),
           "(left, right) wheel speeds [rad/s] for (v, omega).")
      .def("velocity", vector_method(&DD::velocity, "speeds"), py::arg("speeds"),
           "(v, omega) of (left, right) wheel speeds.")
      .def("wheel_torques", vector_method(&DD::wheel_torques, "wrench"), py::arg("wrench"),
           "(left, right) wheel torques [N m] for (F, N).")
      .def("wrench", vector_method(&DD::wrench, "torques"), py::arg("torques"),
           "(F, N) of (left, right) wheel torques.")
      .def("limit_speeds", vector_method(&DD::limit_speeds, "speeds"), py::arg("speeds"),
           "Wheel speeds within max_wheel_speed (params.mode).")
      .def("limit_torques", vector_method(&DD::limit_torques, "torques"), py::arg("torques"),
           "Wheel torques within max_wheel_torque (params.mode).")
      .def("achievable_velocity", vector_method(&DD::achievable_velocity, "command"),
           py::arg("command"), "The (v, omega) the wheels can deliver of a command.")
      .def("achievable_wrench", vector_method(&DD::achievable_wrench, "command"),
           py::arg("command"), "The (F, N) the wheels can deliver of a command.")
      .def_property_readonly("params", &DD::params, "the geometry and limits (a copy)")
      .def(py::pickle(
          [](const DD& d) { return py::make_tuple(d.params()); },
          [](const py::tuple& state) { return DD(state[0].cast<DifferentialDriveParamsd>()); }))
      .def("__repr__", [](const DD& d) {
        return "DifferentialDrive(" + py::repr(py::cast(d.params())).cast<std::string>() + ")";
      });

  // Section III: the coordinates (3) and the inputs of the (double) integrator.
  m.def(
      "to_power_form",
      [](const py::object& pose) { return to_array(to_power_form(vector_arg<3>(pose, "pose"))); },
      py::arg("pose"), "z = (theta, x cos + y sin, x sin - y cos) of a pose.");
  m.def(
      "to_integrator",
      [](const py::object& pose) { return to_array(to_integrator(vector_arg<3>(pose, "pose"))); },
      py::arg("pose"), "The nonholonomic integrator's x = (x1, x2, x3) of a pose, (3).");
  m.def(
      "pose_from_integrator",
      [](const py::object& x) {
        return to_array(pose_from_integrator<double>(vector_arg<3>(x, "x")));
      },
      py::arg("x"), "The pose of integrator coordinates: the inverse of to_integrator().");
  m.def(
      "velocity_to_integrator_input",
      [](const py::object& pose, const py::object& velocity) {
        return to_array(velocity_to_integrator_input<double>(vector_arg<3>(pose, "pose"),
                                                             vector_arg<2>(velocity, "velocity")));
      },
      py::arg("pose"), py::arg("velocity"), "u = (u1, u2) of (v, omega) at a pose.");
  m.def(
      "integrator_input_to_velocity",
      [](const py::object& pose, const py::object& u) {
        return to_array(integrator_input_to_velocity<double>(vector_arg<3>(pose, "pose"),
                                                             vector_arg<2>(u, "u")));
      },
      py::arg("pose"), py::arg("u"), "(v, omega) of u at a pose: the inverse.");
  m.def(
      "to_double_integrator",
      [](const py::object& state) {
        return to_array(to_double_integrator<double>(vector_arg<5>(state, "state")));
      },
      py::arg("state"), "The extended double integrator's (x1, x2, x3, x1', x2') of a state.");
  m.def(
      "state_from_double_integrator",
      [](const py::object& rho) {
        return to_array(state_from_double_integrator<double>(vector_arg<5>(rho, "rho")));
      },
      py::arg("rho"), "The dynamic state of double-integrator coordinates: the inverse.");
  m.def(
      "wrench_to_integrator_input",
      [](const py::object& state, const py::object& wrench, const DynamicModelParamsd& model) {
        return to_array(wrench_to_integrator_input<double>(vector_arg<5>(state, "state"),
                                                           vector_arg<2>(wrench, "wrench"), model));
      },
      py::arg("state"), py::arg("wrench"), py::arg("model") = DynamicModelParamsd{},
      "u = (x1'', x2'') of (F, N) at a state.");
  m.def(
      "integrator_input_to_wrench",
      [](const py::object& state, const py::object& u, const DynamicModelParamsd& model) {
        return to_array(integrator_input_to_wrench<double>(vector_arg<5>(state, "state"),
                                                           vector_arg<2>(u, "u"), model));
      },
      py::arg("state"), py::arg("u"), py::arg("model") = DynamicModelParamsd{},
      "(F, N) of u at a state: the inverse.");
  m.def(
      "singularity_measure",
      [](const py::object& x) { return singularity_measure(vector_arg<3>(x, "x")); }, py::arg("x"),
      "eta = x3 / sqrt(x1^2 + x2^2) of integrator coordinates (+-inf on x1 = x2 = 0, x3 != 0; "
      "0 at the origin).");
  m.def(
      "wrap_angle", [](double angle) { return wrap_angle(angle); }, py::arg("angle"),
      "The angle [rad] wrapped into (-pi, pi].");

  m.def(
      "tune_practical",
      [](const KinematicRobotd& robot) {
        return naming_path({{py::cast(robot), "robot"}}, [&] { return tune_practical(robot); });
      },
      py::arg("robot"),
      "PracticalKinematicParams for a robot's |v|, |omega| and control period (every rate k "
      "with k T <= 0.5). Raises InvalidParameter for a bad robot.");
  m.def(
      "tune_practical",
      [](const DynamicRobotd& robot) {
        return naming_path({{py::cast(robot), "robot"}}, [&] { return tune_practical(robot); });
      },
      py::arg("robot"), "PracticalDynamicParams for a force-driven robot.");
  py::class_<ChannelFitd>(
      m, "ChannelFit",
      "One channel's fit: m dv/dt = F - d v - c sgn(v) (or I dw/dt = N - d w - c sgn(w)).")
      .def_readonly("inertia", &ChannelFitd::inertia, "m [kg] or I [kg m^2]")
      .def_readonly("drag", &ChannelFitd::drag, "d [N s/m] or [N m s/rad]")
      .def_readonly("coulomb", &ChannelFitd::coulomb, "Coulomb friction c (c sgn(v)) [N] or [N m]")
      .def_readonly("residual", &ChannelFitd::residual,
                    "RMS of the fit's error in the speed's step [m/s or rad/s]")
      .def("__repr__", [](const ChannelFitd& f) {
        return "ChannelFit(inertia=" + py::repr(py::float_(f.inertia)).cast<std::string>() +
               ", drag=" + py::repr(py::float_(f.drag)).cast<std::string>() +
               ", coulomb=" + py::repr(py::float_(f.coulomb)).cast<std::string>() +
               ", residual=" + py::repr(py::float_(f.residual)).cast<std::string>() + ")";
      });
  py::class_<DynamicsFitd>(m, "DynamicsFit", "What identify_dynamics() returns.")
      .def_readonly("linear", &DynamicsFitd::linear,
                    "m, the linear friction (viscous, Coulomb) and the residual in v")
      .def_readonly("angular", &DynamicsFitd::angular,
                    "I, the angular friction (viscous, Coulomb) and the residual in w")
      .def("model", &DynamicsFitd::model, "m and I as DynamicModelParams (for DynamicRobot.model)")
      .def("__repr__", [](const DynamicsFitd& f) {
        return "DynamicsFit(linear=" + py::repr(py::cast(f.linear)).cast<std::string>() +
               ", angular=" + py::repr(py::cast(f.angular)).cast<std::string>() + ")";
      });
  m.def(
      "identify_dynamics",
      [](const py::object& time, const py::object& force, const py::object& torque,
         const py::object& speed, const py::object& turn_rate) {
        ExcitationRecordd record;
        record.time = vector_arg<Eigen::Dynamic>(time, "time");
        record.force = vector_arg<Eigen::Dynamic>(force, "force");
        record.torque = vector_arg<Eigen::Dynamic>(torque, "torque");
        record.speed = vector_arg<Eigen::Dynamic>(speed, "speed");
        record.turn_rate = vector_arg<Eigen::Dynamic>(turn_rate, "turn_rate");
        return identify_dynamics(record);
      },
      py::arg("time"), py::arg("force"), py::arg("torque"), py::arg("speed"), py::arg("turn_rate"),
      "m, I and the friction (viscous and Coulomb) by least squares from a recorded excitation: at "
      "each sample "
      "time [s] the F [N] and N [N m] applied until the next sample and the measured v [m/s] "
      "and omega [rad/s] (1-D arrays of one length >= 3, time increasing). Raises "
      "InvalidParameter naming the field for a record it cannot fit.");
  m.def(
      "practical_loop_params", [] { return practical_loop_params<double>(); },
      "The ControlLoopParams the practical mode is run with: stop at the goal once the latest "
      "measurement and the mean of the last 3 are within 1 cm and 1 degree (and |v|, |omega| <= "
      "0.03 on a dynamic robot).");
}

}  // namespace unicycle_control::python
