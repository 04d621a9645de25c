// simulate() and simulate_sampled(), whose records come back as NumPy arrays filled in C++.
#include <cstdint>
#include <unicycle_control/unicycle_control.hpp>
#include <variant>
#include <vector>

#include <tuple>

#include "bindings.hpp"
#include "loops.hpp"

namespace unicycle_control::python {
namespace {

/// A run's records, one row per record, as arrays.
struct Trajectory {
  py::array_t<double> t;            // (N,)
  py::array_t<double> state;        // (N, 3) or (N, 5)
  py::array_t<double> command;      // (N, 2)
  py::array_t<double> applied;      // (N, 2)
  py::array_t<std::int8_t> law;     // (N,)
  py::array_t<std::int8_t> status;  // (N,)
};

template <typename State, typename Input>
Trajectory to_trajectory(const std::vector<Record<State, Input>>& records) {
  const auto n = static_cast<py::ssize_t>(records.size());
  constexpr py::ssize_t kStates = State::RowsAtCompileTime;
  Trajectory out{py::array_t<double>(n),
                 py::array_t<double>({n, kStates}),
                 py::array_t<double>({n, py::ssize_t{2}}),
                 py::array_t<double>({n, py::ssize_t{2}}),
                 py::array_t<std::int8_t>(n),
                 py::array_t<std::int8_t>(n)};
  auto t = out.t.mutable_unchecked<1>();
  auto state = out.state.mutable_unchecked<2>();
  auto command = out.command.mutable_unchecked<2>();
  auto applied = out.applied.mutable_unchecked<2>();
  auto law = out.law.mutable_unchecked<1>();
  auto status = out.status.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& r = records[static_cast<std::size_t>(i)];
    t(i) = r.t;
    for (py::ssize_t j = 0; j < kStates; ++j) state(i, j) = r.state[static_cast<int>(j)];
    for (py::ssize_t j = 0; j < 2; ++j) {
      command(i, j) = r.command[static_cast<int>(j)];
      applied(i, j) = r.applied[static_cast<int>(j)];
    }
    law(i) = static_cast<std::int8_t>(r.law);
    status(i) = static_cast<std::int8_t>(r.status);
  }
  return out;
}

constexpr const char* kSimulateDoc =
    "Simulates the closed loop in continuous time: the controller is evaluated at every RK4 "
    "stage, its law held over each step (DeVon & Bretl's experiments). Returns a Trajectory of "
    "round(duration / dt) + 1 records. Raises InvalidParameter for bad options.";

// The docstring on the first overload only: help() shows every signature, and the text once.
template <typename Model, typename Controller>
void def_simulate(py::module_& m, const char* doc = "") {
  using State = typename Model::State;
  using Input = typename Model::Input;
  m.def(
      "simulate",
      [](const Model& model, const Controller& controller, const py::object& initial,
         const SimulationOptionsd& options) {
        const State x0 = vector_arg<State::RowsAtCompileTime>(initial, "initial");
        std::vector<Record<State, Input>> records;
        {
          py::gil_scoped_release release;
          records = simulate(model, controller, x0, options).samples;
        }
        return to_trajectory(records);
      },
      py::arg("model"), py::arg("controller"), py::arg("initial"),
      py::arg("options") = SimulationOptionsd{}, doc);
}

template <typename Model>
const char* model_name() {
  return std::is_same_v<Model, KinematicModeld> ? "KinematicModel" : "DynamicModel";
}

template <typename Model>
void def_simulate_sampled(py::module_& m) {
  using State = typename Model::State;
  using Input = typename Model::Input;
  constexpr int kStates = State::RowsAtCompileTime;
  m.def(
      "simulate_sampled",
      [](const Model& model, AnyLoop& loop, const py::object& initial,
         const SampledSimulationOptionsd& options, const py::object& measure,
         const py::object& actuate) {
        // Hooks are checked before the run, by name: a string given as measure would otherwise
        // fail at the first update with "'str' object is not callable".
        for (const auto& [name, hook, signature] :
             {std::tuple{"measure", &measure, "measure(t, state) -> measured state"},
              std::tuple{"actuate", &actuate, "actuate(t, state, command) -> applied input"}}) {
          if (!hook->is_none() && !PyCallable_Check(hook->ptr())) {
            throw py::type_error(std::string("simulate_sampled(): ") + name +
                                 " must be callable, " + signature + ", or None; got " +
                                 py::str(py::type::of(*hook).attr("__name__")).cast<std::string>());
          }
        }
        return std::visit(
            [&](auto& any) -> Trajectory {
              using Loop = std::decay_t<decltype(any)>;
              if constexpr (!std::is_same_v<typename Loop::State, State>) {
                throw py::type_error(std::string("simulate_sampled(): the loop's controller acts "
                                                 "on a different state than a ") +
                                     model_name<Model>() + "'s");
              } else {
                const State x0 = vector_arg<kStates>(initial, "initial");
                std::vector<Record<State, Input>> records;
                if (measure.is_none() && actuate.is_none()) {
                  py::gil_scoped_release release;
                  records = simulate_sampled(model, any, x0, options);
                } else {
                  const auto measured = [&measure](double t, const State& s) -> State {
                    if (measure.is_none()) return s;
                    return vector_arg<kStates>(measure(t, to_array(s)), "measure's return value");
                  };
                  const auto applied = [&actuate](double t, const State& s,
                                                  const Input& command) -> Input {
                    if (actuate.is_none()) return command;
                    return vector_arg<2>(actuate(t, to_array(s), to_array(command)),
                                         "actuate's return value");
                  };
                  records = simulate_sampled(model, any, x0, options, measured, applied);
                }
                return to_trajectory(records);
              }
            },
            loop.loop);
      },
      py::arg("model"), py::arg("loop"), py::arg("initial"),
      py::arg("options") = SampledSimulationOptionsd{}, py::arg("measure") = py::none(),
      py::arg("actuate") = py::none(),
      "Simulates a ControlLoop at its control period, its command held between updates (zero-"
      "order hold) while RK4 steps the model at physics_dt. measure(t, state) -> measured state "
      "and actuate(t, state, command) -> applied input, if given, are called once per update "
      "(Python calls: slower than the default perfect measurement and ideal actuator). The loop "
      "keeps its state (switch_count, goal_reached, ...). Returns a Trajectory of one record "
      "per update.");
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory",
                         "The records of a run, as arrays with one row per record: the true "
                         "state at t, the command, what the actuator applied, the law (0 "
                         "SINGULARITY, 1 INVARIANT) and the ControlLoop status (0 RUNNING, ...).")
      .def_readonly("t", &Trajectory::t, "time [s], shape (N,)")
      .def_readonly("state", &Trajectory::state, "true state, shape (N, 3) or (N, 5)")
      .def_readonly("command", &Trajectory::command, "the controller's command, shape (N, 2)")
      .def_readonly("applied", &Trajectory::applied, "what reached the model, shape (N, 2)")
      .def_readonly("law", &Trajectory::law, "int(Law) per record, shape (N,)")
      .def_readonly("status", &Trajectory::status, "int(LoopStatus) per record, shape (N,)")
      .def_property_readonly(
          "switch_count",
          [](const Trajectory& tr) {
            const auto law = tr.law.unchecked<1>();
            int count = 0;
            for (py::ssize_t i = 1; i < law.shape(0); ++i) count += law(i) != law(i - 1) ? 1 : 0;
            return count;
          },
          "changes of law between consecutive records")
      .def_property_readonly(
          "switch_times",
          [](const Trajectory& tr) {
            const auto law = tr.law.unchecked<1>();
            const auto t = tr.t.unchecked<1>();
            std::vector<double> times;
            for (py::ssize_t i = 1; i < law.shape(0); ++i) {
              if (law(i) != law(i - 1)) times.push_back(t(i));
            }
            return py::array_t<double>(static_cast<py::ssize_t>(times.size()), times.data());
          },
          "t [s] of the first record of each new law")
      .def("__len__", [](const Trajectory& tr) { return tr.t.shape(0); })
      .def("__repr__",
           [](const py::object& self) {
             const auto& tr = self.cast<const Trajectory&>();
             const py::ssize_t n = tr.t.shape(0);
             const double end = n > 0 ? tr.t.unchecked<1>()(n - 1) : 0.0;
             return "Trajectory(" + std::to_string(n) + " records, t 0.." +
                    py::repr(py::float_(end)).cast<std::string>() + " s, state size " +
                    std::to_string(tr.state.ndim() == 2 ? tr.state.shape(1) : 0) +
                    ", switch_count=" + py::str(self.attr("switch_count")).cast<std::string>() +
                    ")";
           })
      .def(py::pickle(  // a worker process's result, back through multiprocessing
          [](const Trajectory& tr) {
            return py::make_tuple(tr.t, tr.state, tr.command, tr.applied, tr.law, tr.status);
          },
          [](const py::tuple& s) {
            return Trajectory{
                s[0].cast<py::array_t<double>>(),      s[1].cast<py::array_t<double>>(),
                s[2].cast<py::array_t<double>>(),      s[3].cast<py::array_t<double>>(),
                s[4].cast<py::array_t<std::int8_t>>(), s[5].cast<py::array_t<std::int8_t>>()};
          }));

  def_simulate<KinematicModeld, KinematicControllerd>(m, kSimulateDoc);
  def_simulate<KinematicModeld, PracticalKinematicControllerd>(m);
  def_simulate<DynamicModeld, DynamicControllerd>(m);
  def_simulate<DynamicModeld, TrackedKinematicControllerd>(m);
  def_simulate<DynamicModeld, PracticalDynamicControllerd>(m);
  def_simulate_sampled<KinematicModeld>(m);
  def_simulate_sampled<DynamicModeld>(m);
}

}  // namespace unicycle_control::python
