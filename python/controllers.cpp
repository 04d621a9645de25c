// The switched controllers (the paper's three and the practical mode's two) and ControlLoop.
#include "bindings.hpp"

#include <optional>
#include <type_traits>
#include <unicycle_control/unicycle_control.hpp>
#include <variant>

#include "loops.hpp"

namespace unicycle_control::python {
namespace {

template <typename Controller>
constexpr int kStateSize = Controller::State::RowsAtCompileTime;

template <typename Controller>
typename Controller::State state_arg(const py::object& value, const char* name) {
  return vector_arg<kStateSize<Controller>>(value, name);
}

template <typename Controller>
py::class_<Controller> bind_controller(py::module_& m, const char* name, const char* doc) {
  using Params = typename Controller::Params;
  py::class_<Controller> cls(m, name, doc);
  cls.def(py::init([](const Params& params) {
            return naming_path({{py::cast(params), "params"}},
                               [&params] { return Controller(params); });
          }),
          py::arg("params") = Params{},
          "Raises InvalidParameter (a ValueError) naming the first invalid field.")
      .def(
          "compute",
          [](const Controller& c, const py::object& state, std::optional<Law> previous) {
            const auto s = state_arg<Controller>(state, "state");
            const auto out = previous ? c.compute(s, *previous) : c.compute(s);
            return control_output(to_array(out.input), out.law);
          },
          py::arg("state"), py::arg("previous") = py::none(),
          "ControlOutput(input, law) at a state relative to the goal (the origin). With the "
          "previous law, the switch applies eta_hysteresis.")
      .def(
          "command",
          [](const Controller& c, const py::object& state, Law law) {
            return to_array(c.command(state_arg<Controller>(state, "state"), law));
          },
          py::arg("state"), py::arg("law"), "The input of one law, whatever eta says.")
      .def(
          "select_law",
          [](const Controller& c, const py::object& state, std::optional<Law> previous) {
            const auto s = state_arg<Controller>(state, "state");
            return previous ? c.select_law(s, *previous) : c.select_law(s);
          },
          py::arg("state"), py::arg("previous") = py::none(),
          "The law the switch picks at a state: memoryless, or with the hysteresis after the "
          "previous law.")
      .def(
          "stop",
          [](const Controller& c, const py::object& state) {
            return to_array(c.stop(state_arg<Controller>(state, "state")));
          },
          py::arg("state"),
          "The command that stops the robot (zero, or braking for the practical dynamic one).")
      .def(
          "start_heading",
          [](const Controller& c, const py::object& state) {
            return c.start_heading(state_arg<Controller>(state, "state"));
          },
          py::arg("state"), "The heading a ControlLoop starts from (theta, or theta -+ 2 pi).")
      .def(
          "stopping_state",
          [](const Controller& c, const py::object& state) {
            return to_array(c.stopping_state(state_arg<Controller>(state, "state")));
          },
          py::arg("state"),
          "Where stop() brings the robot to rest (the state itself, or with the braking distance "
          "and turn added for the practical dynamic one); the goal latch judges this.")
      .def(
          "__call__",
          [](const Controller& c, const py::object& state) {
            return to_array(c(state_arg<Controller>(state, "state")));
          },
          py::arg("state"), "compute(state).input")
      .def_property_readonly(
          // A lambda, not &Controller::params: that is SwitchedController's, a type Python
          // does not know.
          "params", [](const Controller& c) { return c.params(); }, "the parameters (a copy)")
      .def(py::pickle([](const Controller& c) { return py::make_tuple(c.params()); },
                      [](const py::tuple& state) {
                        return Controller(state[0].cast<typename Controller::Params>());
                      }))
      .def("__repr__", [name](const Controller& c) {
        return std::string(name) + "(" +
               py::repr(py::cast(c.params())).template cast<std::string>() + ")";
      });
  // Sizes as class attributes (a static property cannot carry a docstring).
  cls.attr("state_size") = kStateSize<Controller>;
  cls.attr("input_size") = 2;
  return cls;
}

/// A getter of the Python ControlLoop: f applied to whichever C++ loop it holds.
template <typename F>
auto on_loop(F f) {
  return [f](const AnyLoop& l) { return std::visit(f, l.loop); };
}

template <typename Controller>
AnyLoop make_loop(const typename Controller::Params& params, const ControlLoopParamsd& loop,
                  const std::optional<typename Controller::Limits>& limits) {
  return naming_path(
      {{py::cast(params), "controller"}, {py::cast(loop), "params"}, {py::cast(limits), "limits"}},
      [&] {
        return AnyLoop{decltype(AnyLoop::loop)(std::in_place_type<ControlLoop<Controller>>, params,
                                               loop, limits)};
      });
}

template <typename Controller>
void def_loop_init(py::class_<AnyLoop>& cls) {
  cls.def(py::init(&make_loop<Controller>), py::arg("controller"),
          py::arg("params") = ControlLoopParamsd{}, py::arg("limits") = py::none());
}

}  // namespace

void bind_controllers(py::module_& m) {
  const py::object namedtuple = py::module_::import("collections").attr("namedtuple");
  py::object output = namedtuple("ControlOutput", "input law");
  output.attr("__doc__") = "A controller's input and the law that produced it.";
  output.attr("__module__") = "unicycle_control";
  m.attr("ControlOutput") = output;
  control_output_type = output.release();
  py::object loop_tuple = namedtuple("LoopOutput", "command law status");
  loop_tuple.attr("__doc__") =
      "A ControlLoop update: the command to hold, the law, the LoopStatus.";
  loop_tuple.attr("__module__") = "unicycle_control";
  m.attr("LoopOutput") = loop_tuple;
  loop_output_type = loop_tuple.release();

  bind_controller<KinematicControllerd>(m, "KinematicController",
                                        "The paper's kinematic controller: laws (6) and (7), "
                                        "switched on eta, commanding (v, omega).");
  bind_controller<DynamicControllerd>(
      m, "DynamicController",
      "The paper's dynamic controller: laws (8) and (9) on the extended double integrator, "
      "commanding (F, N).");
  bind_controller<TrackedKinematicControllerd>(
      m, "TrackedKinematicController",
      "The kinematic controller's (v, omega) tracked in (F, N) by velocity feedback "
      "(Section IV-A; with limits, the 'constrained kinematic' run).");
  bind_controller<PracticalKinematicControllerd>(
      m, "PracticalKinematicController",
      "The practical mode for limited, sampled robots: law (6) with a noise floor, the bounded "
      "escape law, (v, omega) scaled into the robot's limits along its direction.");
  auto practical_dynamic = bind_controller<PracticalDynamicControllerd>(
      m, "PracticalDynamicController",
      "The practical kinematic command tracked in (F, N) with the model's m and I, braking "
      "bounds on the reference.");
  {
    using PDC = PracticalDynamicControllerd;
    practical_dynamic
        .def(
            "reference",
            [](const PDC& c, const py::object& state, std::optional<Law> previous) {
              const auto s = state_arg<PDC>(state, "state");
              const auto out = previous ? c.reference(s, *previous) : c.reference(s);
              return control_output(to_array(out.input), out.law);
            },
            py::arg("state"), py::arg("previous") = py::none(),
            "ControlOutput((v_ref, omega_ref), law): the velocity compute() tracks.")
        .def(
            "track",
            [](const PDC& c, const py::object& state, const py::object& reference,
               const py::object& disturbance) {
              return to_array(c.track(state_arg<PDC>(state, "state"),
                                      vector_arg<2>(reference, "reference"),
                                      vector_arg<2>(disturbance, "disturbance")));
            },
            py::arg("state"), py::arg("reference"), py::arg("disturbance") = py::make_tuple(0, 0),
            "(F, N) = (m b_v (v_ref - v), I b_w (omega_ref - omega)) + disturbance, clamped.");
  }

  py::class_<AnyLoop> loop(
      m, "ControlLoop",
      "A controller run at a fixed rate: goal pose, goal tolerance, held law (hysteresis), "
      "switch log, input limits and the safety guard. ControlLoop(controller_params, params, "
      "limits): the controller is chosen by the type of its params (KinematicControllerParams, "
      "DynamicControllerParams, VelocityTrackingParams, PracticalKinematicParams, "
      "PracticalDynamicParams); limits are VelocityLimits or WrenchLimits to match, or None.");
  def_loop_init<KinematicControllerd>(loop);
  def_loop_init<DynamicControllerd>(loop);
  def_loop_init<TrackedKinematicControllerd>(loop);
  def_loop_init<PracticalKinematicControllerd>(loop);
  def_loop_init<PracticalDynamicControllerd>(loop);
  loop.def(
          "set_goal",
          [](AnyLoop& l, const py::object& goal) {
            const Posed pose = vector_arg<3>(goal, "goal");
            return std::visit([&](auto& any) { return any.set_goal(pose); }, l.loop);
          },
          py::arg("goal"), "Sets the goal pose (x, y, theta) and resets; False if not finite.")
      .def(
          "update_goal",
          [](AnyLoop& l, const py::object& goal, const std::optional<double>& stamp) {
            const Posed pose = vector_arg<3>(goal, "goal");
            return std::visit(
                [&](auto& any) {
                  return stamp ? any.update_goal(pose, *stamp) : any.update_goal(pose);
                },
                l.loop);
          },
          py::arg("goal"), py::arg("stamp") = py::none(),
          "Takes a new estimate of the goal during the run without restarting it (unless it "
          "moved beyond ControlLoopParams.goal_jump_distance / goal_jump_heading); with a stamp "
          "[s], one older than the last stamped estimate is ignored. Returns a GoalUpdate.")
      .def(
          "is_jump",
          [](const AnyLoop& l, const py::object& goal) {
            const Posed pose = vector_arg<3>(goal, "goal");
            return std::visit([&](const auto& any) { return any.is_jump(pose); }, l.loop);
          },
          py::arg("goal"),
          "Whether update_goal(goal) would restart the manoeuvre: beyond "
          "ControlLoopParams.goal_jump_distance or goal_jump_heading.")
      .def(
          "reset", [](AnyLoop& l) { std::visit([](auto& any) { any.reset(); }, l.loop); },
          "Forgets the run (law, switch log, goal reached, safety stop); keeps the goal.")
      .def(
          "update",
          [](AnyLoop& l, double t, const py::object& measured) {
            return std::visit(
                [&](auto& any) {
                  using Loop = std::decay_t<decltype(any)>;
                  constexpr int kSize = Loop::State::RowsAtCompileTime;
                  const auto out = any.update(t, vector_arg<kSize>(measured, "measured"));
                  return loop_output(to_array(out.command), out.law, out.status);
                },
                l.loop);
          },
          py::arg("t"), py::arg("measured"),
          "LoopOutput(command, law, status) for the measured state at time t [s]. A non-finite "
          "t or measurement commands zero with status INVALID_MEASUREMENT.")
      .def_property_readonly("command",
                             on_loop([](const auto& any) { return to_array(any.command()); }),
                             "the last command")
      .def_property_readonly("law", on_loop([](const auto& a) { return a.law(); }),
                             "the active law")
      .def_property_readonly("status", on_loop([](const auto& a) { return a.status(); }),
                             "the last update's status")
      .def_property_readonly("goal_reached",
                             on_loop([](const auto& a) { return a.goal_reached(); }),
                             "the goal has counted as reached since the last reset")
      .def_property_readonly("safety_stopped",
                             on_loop([](const auto& a) { return a.safety_stopped(); }),
                             "the safety guard has tripped since the last reset")
      .def_property_readonly("switch_count",
                             on_loop([](const auto& a) { return a.switch_count(); }),
                             "switches of law since the last reset")
      .def_property_readonly(
          "disturbance",
          [](const AnyLoop& l) -> py::object {
            return std::visit(
                [](const auto& a) -> py::object {
                  using Loop = std::decay_t<decltype(a)>;
                  if constexpr (std::is_same_v<typename Loop::Disturbance, DisturbanceEstimated>) {
                    return to_array(a.disturbance().wrench);
                  } else {
                    return py::none();
                  }
                },
                l.loop);
          },
          "the disturbance estimate (F_d, N_d) of a PracticalDynamicParams loop (zero while "
          "its disturbance_bandwidth is 0), None for the others")
      .def_property_readonly(
          "switch_times",
          [](const AnyLoop& l) {
            return std::visit(
                [](const auto& a) {
                  const auto& log = a.switch_log();
                  py::array_t<double> times(log.size());
                  auto view = times.mutable_unchecked<1>();
                  for (int i = 0; i < log.size(); ++i) view(i) = log[i];
                  return times;
                },
                l.loop);
          },
          "the times [s] of the last (up to 32) switches, oldest first")
      .def_property_readonly("goal", on_loop([](const auto& a) { return to_array(a.goal()); }),
                             "the goal pose")
      .def_property_readonly("controller",
                             on_loop([](const auto& a) { return py::cast(a.controller()); }),
                             "the controller (a copy)")
      .def_property_readonly("params", on_loop([](const auto& a) { return a.params(); }),
                             "the loop's parameters (a copy)")
      .def_property_readonly(
          "state_size",
          [](const AnyLoop& l) {
            return std::visit(
                [](const auto& a) {
                  return static_cast<int>(std::decay_t<decltype(a)>::State::RowsAtCompileTime);
                },
                l.loop);
          },
          "3 (pose) or 5 (dynamic state)")
      .def("__repr__",
           [](const AnyLoop& l) {
             return std::visit(
                 [](const auto& a) {
                   const auto g = a.goal();
                   return "ControlLoop(" +
                          py::str(py::type::of(py::cast(a.controller())).attr("__name__"))
                              .cast<std::string>() +
                          ", goal=(" + py::repr(py::float_(g[0])).cast<std::string>() + ", " +
                          py::repr(py::float_(g[1])).cast<std::string>() + ", " +
                          py::repr(py::float_(g[2])).cast<std::string>() +
                          "), law=" + py::str(py::cast(a.law())).cast<std::string>() +
                          ", status=" + py::str(py::cast(a.status())).cast<std::string>() +
                          ", switch_count=" + std::to_string(a.switch_count()) + ")";
                 },
                 l.loop);
           })
      // The run state (the heading unwound so far, the goal latch's window, the safety
      // monitor's reference) is C++ state with no Python form; say so, and what to send instead.
      .def("__reduce__", [](const AnyLoop&) -> py::object {
        throw py::type_error(
            "a ControlLoop does not pickle: its run state (the unwound heading, the goal latch's "
            "window, the safety monitor) lives in C++. Send loop.controller.params, loop.params "
            "and loop.goal instead, and build ControlLoop(controller_params, params) there, then "
            "set_goal(goal)");
      });
}

}  // namespace unicycle_control::python
