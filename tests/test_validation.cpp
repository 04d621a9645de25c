// Parameter validation: every field x {NaN, +Inf, -Inf, 0, negative} throws InvalidParameter
// naming the field and the value; Table 1 is accepted; sufficient conditions are reported.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/differential_drive.hpp"
#include "unicycle_control/docking_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/static_pose_filter.hpp"
#include "unicycle_control/sufficient_conditions.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

template <typename S>
struct Field {
  std::string name;                       // as it must appear in the message
  std::function<void(S)> construct_with;  // builds the owning object with the field set
};

template <typename S>
std::vector<Field<S>> all_fields() {
  std::vector<Field<S>> fields;
  const auto kin = [](auto setter) {
    return [setter](S value) {
      KinematicControllerParams<S> p;
      setter(p, value);
      KinematicController<S> c(p);
    };
  };
  const auto dyn = [](auto setter) {
    return [setter](S value) {
      DynamicControllerParams<S> p;
      setter(p, value);
      DynamicController<S> c(p);
    };
  };
  const auto tracked = [](auto setter) {
    return [setter](S value) {
      VelocityTrackingParams<S> p;
      p.limits = WrenchLimits<S>{};
      setter(p, value);
      TrackedKinematicController<S> c(p);
    };
  };
  using KP = KinematicControllerParams<S>;
  using DP = DynamicControllerParams<S>;
  using TP = VelocityTrackingParams<S>;
  fields.push_back({"KinematicInvariantGains::k1", kin([](KP& p, S v) { p.invariant.k1 = v; })});
  fields.push_back({"KinematicInvariantGains::k2", kin([](KP& p, S v) { p.invariant.k2 = v; })});
  fields.push_back(
      {"KinematicSingularityGains::ks", kin([](KP& p, S v) { p.singularity.ks = v; })});
  fields.push_back(
      {"KinematicSingularityGains::kp", kin([](KP& p, S v) { p.singularity.kp = v; })});
  fields.push_back({"KinematicControllerParams::eta_bar", kin([](KP& p, S v) { p.eta_bar = v; })});
  fields.push_back({"DynamicInvariantGains::k1", dyn([](DP& p, S v) { p.invariant.k1 = v; })});
  fields.push_back({"DynamicInvariantGains::k2", dyn([](DP& p, S v) { p.invariant.k2 = v; })});
  fields.push_back({"DynamicInvariantGains::k3", dyn([](DP& p, S v) { p.invariant.k3 = v; })});
  fields.push_back(
      {"DynamicSingularityGains::ks1", dyn([](DP& p, S v) { p.singularity.ks1 = v; })});
  fields.push_back(
      {"DynamicSingularityGains::ks2", dyn([](DP& p, S v) { p.singularity.ks2 = v; })});
  fields.push_back({"DynamicSingularityGains::kd", dyn([](DP& p, S v) { p.singularity.kd = v; })});
  fields.push_back({"DynamicControllerParams::eta_bar", dyn([](DP& p, S v) { p.eta_bar = v; })});
  fields.push_back({"DynamicModelParams::mass", dyn([](DP& p, S v) { p.model.mass = v; })});
  fields.push_back({"DynamicModelParams::inertia", dyn([](DP& p, S v) { p.model.inertia = v; })});
  fields.push_back({"DynamicModelParams::mass", [](S v) {
                      DynamicModelParams<S> p;
                      p.mass = v;
                      DynamicModel<S> m(p);
                    }});
  fields.push_back({"DynamicModelParams::inertia", [](S v) {
                      DynamicModelParams<S> p;
                      p.inertia = v;
                      DynamicModel<S> m(p);
                    }});
  fields.push_back(
      {"VelocityTrackingParams::force_gain", tracked([](TP& p, S v) { p.force_gain = v; })});
  fields.push_back(
      {"VelocityTrackingParams::torque_gain", tracked([](TP& p, S v) { p.torque_gain = v; })});
  fields.push_back(
      {"WrenchLimits::max_force", tracked([](TP& p, S v) { p.limits->max_force = v; })});
  fields.push_back(
      {"WrenchLimits::max_torque", tracked([](TP& p, S v) { p.limits->max_torque = v; })});
  const auto drive = [](auto setter) {
    return [setter](S value) {
      DifferentialDriveParams<S> p;
      setter(p, value);
      DifferentialDrive<S> d(p);
    };
  };
  using DD = DifferentialDriveParams<S>;
  fields.push_back(
      {"DifferentialDriveParams::wheel_radius", drive([](DD& p, S v) { p.wheel_radius = v; })});
  fields.push_back(
      {"DifferentialDriveParams::track_width", drive([](DD& p, S v) { p.track_width = v; })});
  fields.push_back({"DifferentialDriveParams::max_wheel_speed",
                    drive([](DD& p, S v) { p.max_wheel_speed = v; })});
  fields.push_back({"DifferentialDriveParams::max_wheel_torque",
                    drive([](DD& p, S v) { p.max_wheel_torque = v; })});
  const auto loop = [](auto setter) {
    return [setter](S value) {
      ControlLoopParams<S> p;
      std::optional<VelocityLimits<S>> limits = VelocityLimits<S>{};
      setter(p, *limits, value);
      ControlLoop<KinematicController<S>> l({}, p, limits);
    };
  };
  using LP = ControlLoopParams<S>;
  using VL = VelocityLimits<S>;
  fields.push_back(
      {"GoalTolerance::position", loop([](LP& p, VL&, S v) { p.tolerance.position = v; })});
  fields.push_back(
      {"GoalTolerance::heading", loop([](LP& p, VL&, S v) { p.tolerance.heading = v; })});
  fields.push_back({"GoalTolerance::speed", loop([](LP& p, VL&, S v) { p.tolerance.speed = v; })});
  fields.push_back(
      {"GoalTolerance::turn_rate", loop([](LP& p, VL&, S v) { p.tolerance.turn_rate = v; })});
  fields.push_back({"VelocityLimits::max_speed", loop([](LP&, VL& l, S v) { l.max_speed = v; })});
  fields.push_back(
      {"VelocityLimits::max_turn_rate", loop([](LP&, VL& l, S v) { l.max_turn_rate = v; })});
  const auto sampled = [](auto setter) {
    return [setter](S value) {
      SampledSimulationOptions<S> o;
      o.control_period = S(1e30);  // so that any valid physics_dt fits under it
      setter(o, value);
      o.validate();
    };
  };
  using SO = SampledSimulationOptions<S>;
  fields.push_back({"SampledSimulationOptions::control_period", [](S v) {
                      SampledSimulationOptions<S> o;
                      o.physics_dt = std::numeric_limits<S>::denorm_min();
                      o.control_period = v;
                      o.validate();
                    }});
  fields.push_back(
      {"SampledSimulationOptions::physics_dt", sampled([](SO& o, S v) { o.physics_dt = v; })});
  fields.push_back(
      {"SampledSimulationOptions::duration", sampled([](SO& o, S v) { o.duration = v; })});
  fields.push_back({"SimulationOptions::dt", [](S v) {
                      SimulationOptions<S> o;
                      o.dt = v;
                      o.validate();
                    }});
  fields.push_back({"SimulationOptions::duration", [](S v) {
                      SimulationOptions<S> o;
                      o.duration = v;
                      o.validate();
                    }});
  const auto practical = [](auto setter) {
    return [setter](S value) {
      PracticalKinematicParams<S> p;
      setter(p, value);
      PracticalKinematicController<S> c(p);
    };
  };
  using PK = PracticalKinematicParams<S>;
  fields.push_back(
      {"FlooredInvariantGains::k1", practical([](PK& p, S v) { p.invariant.k1 = v; })});
  fields.push_back(
      {"FlooredInvariantGains::k2", practical([](PK& p, S v) { p.invariant.k2 = v; })});
  fields.push_back({"FlooredInvariantGains::floor_eta",
                    practical([](PK& p, S v) { p.invariant.floor_eta = v; })});
  fields.push_back({"FlooredInvariantGains::turn_threshold",
                    practical([](PK& p, S v) { p.invariant.turn_threshold = v; })});
  fields.push_back(
      {"FlooredInvariantGains::line_eta", practical([](PK& p, S v) { p.invariant.line_eta = v; })});
  fields.push_back({"EscapeGains::rate", practical([](PK& p, S v) { p.singularity.rate = v; })});
  fields.push_back(
      {"EscapeGains::eta_exit", practical([](PK& p, S v) { p.singularity.eta_exit = v; })});
  fields.push_back({"EscapeGains::max_heading_change",
                    practical([](PK& p, S v) { p.singularity.max_heading_change = v; })});
  fields.push_back(
      {"PracticalKinematicParams::eta_bar", practical([](PK& p, S v) { p.eta_bar = v; })});
  fields.push_back(
      {"PracticalKinematicParams::max_speed", practical([](PK& p, S v) { p.max_speed = v; })});
  fields.push_back({"PracticalKinematicParams::max_turn_rate",
                    practical([](PK& p, S v) { p.max_turn_rate = v; })});
  const auto practical_dynamic = [](auto setter) {
    return [setter](S value) {
      PracticalDynamicParams<S> p;
      setter(p, value);
      PracticalDynamicController<S> c(p);
    };
  };
  using PD = PracticalDynamicParams<S>;
  fields.push_back({"PracticalDynamicParams::speed_bandwidth",
                    practical_dynamic([](PD& p, S v) { p.speed_bandwidth = v; })});
  fields.push_back({"PracticalDynamicParams::turn_bandwidth",
                    practical_dynamic([](PD& p, S v) { p.turn_bandwidth = v; })});
  fields.push_back({"PracticalDynamicParams::max_force",
                    practical_dynamic([](PD& p, S v) { p.max_force = v; })});
  fields.push_back({"PracticalDynamicParams::max_torque",
                    practical_dynamic([](PD& p, S v) { p.max_torque = v; })});
  fields.push_back({"PracticalDynamicParams::braking_fraction",
                    practical_dynamic([](PD& p, S v) { p.braking_fraction = v; })});
  fields.push_back({"PracticalDynamicParams::outward_fraction",
                    practical_dynamic([](PD& p, S v) { p.outward_fraction = v; })});
  fields.push_back(
      {"DynamicModelParams::mass", practical_dynamic([](PD& p, S v) { p.model.mass = v; })});
  fields.push_back({"PracticalKinematicParams::max_speed",
                    practical_dynamic([](PD& p, S v) { p.kinematic.max_speed = v; })});
  const auto kinematic_robot = [](auto setter) {
    return [setter](S value) {
      KinematicRobot<S> r;
      setter(r, value);
      tune_practical(r);
    };
  };
  using KR = KinematicRobot<S>;
  fields.push_back(
      {"KinematicRobot::max_speed", kinematic_robot([](KR& r, S v) { r.max_speed = v; })});
  fields.push_back(
      {"KinematicRobot::max_turn_rate", kinematic_robot([](KR& r, S v) { r.max_turn_rate = v; })});
  fields.push_back({"KinematicRobot::control_period",
                    kinematic_robot([](KR& r, S v) { r.control_period = v; })});
  const auto dynamic_robot = [](auto setter) {
    return [setter](S value) {
      DynamicRobot<S> r;
      setter(r, value);
      tune_practical(r);
    };
  };
  using DR = DynamicRobot<S>;
  fields.push_back({"DynamicRobot::max_force", dynamic_robot([](DR& r, S v) { r.max_force = v; })});
  fields.push_back(
      {"DynamicRobot::max_torque", dynamic_robot([](DR& r, S v) { r.max_torque = v; })});
  fields.push_back({"DynamicRobot::max_speed", dynamic_robot([](DR& r, S v) { r.max_speed = v; })});
  fields.push_back(
      {"DynamicRobot::max_turn_rate", dynamic_robot([](DR& r, S v) { r.max_turn_rate = v; })});
  fields.push_back(
      {"DynamicRobot::control_period", dynamic_robot([](DR& r, S v) { r.control_period = v; })});
  fields.push_back(
      {"DynamicModelParams::inertia", dynamic_robot([](DR& r, S v) { r.model.inertia = v; })});
  // The robots' own validate(), alone: tune_practical()'s range check names the same field and
  // value, so through the tuner a validate() that forgot a field would go unseen.
  const auto robot_alone = [](auto robot, auto setter) {
    return [robot, setter](S value) mutable {
      setter(robot, value);
      robot.validate();
    };
  };
  fields.push_back(
      {"KinematicRobot::max_speed", robot_alone(KR{}, [](KR& r, S v) { r.max_speed = v; })});
  fields.push_back({"KinematicRobot::max_turn_rate",
                    robot_alone(KR{}, [](KR& r, S v) { r.max_turn_rate = v; })});
  fields.push_back({"KinematicRobot::control_period",
                    robot_alone(KR{}, [](KR& r, S v) { r.control_period = v; })});
  fields.push_back(
      {"DynamicRobot::max_force", robot_alone(DR{}, [](DR& r, S v) { r.max_force = v; })});
  fields.push_back(
      {"DynamicRobot::max_torque", robot_alone(DR{}, [](DR& r, S v) { r.max_torque = v; })});
  fields.push_back(
      {"DynamicRobot::max_speed", robot_alone(DR{}, [](DR& r, S v) { r.max_speed = v; })});
  fields.push_back(
      {"DynamicRobot::max_turn_rate", robot_alone(DR{}, [](DR& r, S v) { r.max_turn_rate = v; })});
  fields.push_back({"DynamicRobot::control_period",
                    robot_alone(DR{}, [](DR& r, S v) { r.control_period = v; })});
  fields.push_back(
      {"DynamicModelParams::mass", robot_alone(DR{}, [](DR& r, S v) { r.model.mass = v; })});
  using VF = VelocityFeedbackGains<S>;
  fields.push_back({"VelocityFeedbackGains::force_gain",
                    robot_alone(VF{}, [](VF& g, S v) { g.force_gain = v; })});
  fields.push_back({"VelocityFeedbackGains::torque_gain",
                    robot_alone(VF{}, [](VF& g, S v) { g.torque_gain = v; })});
  fields.push_back({"SafetyGuard::max_distance_ratio", loop([](LP& p, VL&, S v) {
                      p.safety = SafetyGuard<S>{};
                      p.safety->max_distance_ratio = v;
                    })});
  fields.push_back({"SafetyGuard::max_heading_change", loop([](LP& p, VL&, S v) {
                      p.safety = SafetyGuard<S>{};
                      p.safety->max_heading_change = v;
                    })});
  return fields;
}

}  // namespace

TEMPLATE_TEST_CASE("every parameter rejects non-finite zero and negative values", "[validation]",
                   float, double) {
  using S = TestType;
  const std::vector<std::pair<S, std::string>> bad = {{std::numeric_limits<S>::quiet_NaN(), "nan"},
                                                      {std::numeric_limits<S>::infinity(), "inf"},
                                                      {-std::numeric_limits<S>::infinity(), "-inf"},
                                                      {S(0), "= 0 "},
                                                      {S(-0.0), "= -0 "},
                                                      {S(-2.5), "-2.5"}};
  const auto fields = all_fields<S>();
  // The table covers every parameter struct of the library.
  std::set<std::string> structs;
  for (const auto& field : fields) structs.insert(field.name.substr(0, field.name.find("::")));
  CHECK(structs == std::set<std::string>{"KinematicInvariantGains",
                                         "KinematicSingularityGains",
                                         "DynamicInvariantGains",
                                         "DynamicSingularityGains",
                                         "KinematicControllerParams",
                                         "DynamicControllerParams",
                                         "DynamicModelParams",
                                         "VelocityTrackingParams",
                                         "VelocityFeedbackGains",
                                         "WrenchLimits",
                                         "VelocityLimits",
                                         "DifferentialDriveParams",
                                         "GoalTolerance",
                                         "SampledSimulationOptions",
                                         "SimulationOptions",
                                         "FlooredInvariantGains",
                                         "EscapeGains",
                                         "PracticalKinematicParams",
                                         "PracticalDynamicParams",
                                         "KinematicRobot",
                                         "DynamicRobot",
                                         "SafetyGuard"});
  for (const auto& field : fields) {
    for (const auto& [value, text] : bad) {
      INFO(field.name << " = " << text);
      bool threw = false;
      try {
        field.construct_with(value);
      } catch (const InvalidParameter& e) {
        threw = true;
        const std::string what = e.what();
        CHECK(what.find(field.name) != std::string::npos);
        CHECK(what.find(text) != std::string::npos);
        CHECK(e.field() == field.name);
      }
      CHECK(threw);
    }
    // The boundary: 0 is rejected above; the smallest and the largest positive values are valid,
    // except where another field bounds this one (tested with the practical mode).
    const std::set<std::string> below_another{
        "PracticalKinematicParams::eta_bar",
        "SafetyGuard::max_distance_ratio"};  // >= 1 (the safety guard's own test)
    const std::set<std::string> above_another{
        "SampledSimulationOptions::physics_dt",      // ≤ control_period
        "EscapeGains::eta_exit",                     // < eta_bar
        "PracticalDynamicParams::braking_fraction",  // ≤ 1
        "PracticalDynamicParams::outward_fraction",  // ≤ 1
        "KinematicRobot::control_period",            // the tuner's gains 0.5 / (3 T) > 0
        "DynamicRobot::control_period"};
    // The robots' fields go through tune_practical(), which takes only TunerRange (tested with
    // the practical mode); the model's inertia is set through it here too.
    const bool tuned = field.name.rfind("KinematicRobot::", 0) == 0 ||
                       field.name.rfind("DynamicRobot::", 0) == 0 ||
                       field.name == "DynamicModelParams::inertia";
    if (below_another.count(field.name) == 0 && !tuned) {
      CHECK_NOTHROW(field.construct_with(std::numeric_limits<S>::denorm_min()));
    }
    if (above_another.count(field.name) == 0 && !tuned) {
      CHECK_NOTHROW(field.construct_with(std::numeric_limits<S>::max()));
    }
  }
}

TEMPLATE_TEST_CASE("eta hysteresis accepts zero and rejects negative and non-finite values",
                   "[validation]", float, double) {
  using S = TestType;
  // The hysteresis belongs to each controller's switch; the tracked controller's is its
  // kinematic controller's.
  const auto kinematic = [](S h) {
    KinematicControllerParams<S> p;
    p.eta_hysteresis = h;
    ControlLoop<KinematicController<S>> loop(p);
  };
  const auto dynamic = [](S h) {
    DynamicControllerParams<S> p;
    p.eta_hysteresis = h;
    ControlLoop<DynamicController<S>> loop(p);
  };
  const auto tracked = [](S h) {
    VelocityTrackingParams<S> p;
    p.controller.eta_hysteresis = h;
    ControlLoop<TrackedKinematicController<S>> loop(p);
  };
  for (S ok : {S(0), S(-0.0), std::numeric_limits<S>::max()}) {  // 0: the paper's switch
    CHECK_NOTHROW(kinematic(ok));
    CHECK_NOTHROW(dynamic(ok));
    CHECK_NOTHROW(tracked(ok));
  }
  for (S bad : {-std::numeric_limits<S>::denorm_min(), S(-1), std::numeric_limits<S>::quiet_NaN(),
                std::numeric_limits<S>::infinity(), -std::numeric_limits<S>::infinity()}) {
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(kinematic(bad), Contains("KinematicControllerParams::eta_hysteresis"));
    CHECK_THROWS_WITH(dynamic(bad), Contains("DynamicControllerParams::eta_hysteresis"));
    CHECK_THROWS_WITH(tracked(bad), Contains("KinematicControllerParams::eta_hysteresis"));
  }
}

TEMPLATE_TEST_CASE("practical hysteresis and noise floor accept zero and reject the rest",
                   "[validation]", float, double) {
  using S = TestType;
  const auto hysteresis = [](S h) {
    PracticalKinematicParams<S> p;
    p.eta_hysteresis = h;
    PracticalKinematicController<S> c(p);
  };
  const auto floor = [](S f) {
    PracticalDynamicParams<S> p;
    p.kinematic.invariant.noise_floor = f;
    PracticalDynamicController<S> c(p);
  };
  for (S ok : {S(0), S(-0.0), std::numeric_limits<S>::max()}) {
    CHECK_NOTHROW(hysteresis(ok));
    CHECK_NOTHROW(floor(ok));
  }
  for (S bad : {-std::numeric_limits<S>::denorm_min(), S(-1), std::numeric_limits<S>::quiet_NaN(),
                std::numeric_limits<S>::infinity()}) {
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(hysteresis(bad), Contains("PracticalKinematicParams::eta_hysteresis"));
    CHECK_THROWS_WITH(floor(bad), Contains("FlooredInvariantGains::noise_floor"));
  }
}

TEST_CASE("physics step may equal but not exceed the control period", "[validation]") {
  SampledSimulationOptions<double> o;
  o.control_period = 0.01;
  o.physics_dt = 0.01;
  CHECK_NOTHROW(o.validate());
  o.physics_dt = std::nextafter(0.01, 1.0);
  CHECK_THROWS_WITH(o.validate(),
                    Catch::Matchers::Contains("SampledSimulationOptions::physics_dt") &&
                        Catch::Matchers::Contains("control_period"));
}

TEST_CASE("InvalidParameter is an invalid_argument", "[validation]") {
  KinematicControllerParamsd p;
  p.invariant.k1 = -1;
  CHECK_THROWS_AS(KinematicControllerd(p), std::invalid_argument);
  CHECK_THROWS_WITH(KinematicControllerd(p),
                    "unicycle_control: KinematicInvariantGains::k1 = -1 is invalid (must be finite "
                    "and > 0)");
}

TEST_CASE("Table 1 is accepted and its violated sufficient conditions reported", "[validation]") {
  const KinematicControllerParamsd kin;
  const DynamicControllerParamsd dyn;
  CHECK_NOTHROW(KinematicControllerd(kin));
  CHECK_NOTHROW(DynamicControllerd(dyn));
  // Kinematic: k2 = 0.9 > k1 = 0.6 holds.
  CHECK(violated_conditions(kin).empty());
  // Dynamic: k2^2/4 = 0.140625 < k1 = k3 = 0.25 and ks2^2/4 = 0.04 < ks1 = 0.3
  // (docs/derivations.md, note 2).
  const std::vector<SufficientCondition> expected = {
      SufficientCondition::kDynamicK1BelowQuarterK2Sq,
      SufficientCondition::kDynamicK3BelowQuarterK2Sq,
      SufficientCondition::kDynamicKs1BelowQuarterKs2Sq};
  CHECK(violated_conditions(dyn) == expected);
  CHECK(std::string(to_string(expected[0])) == "k2^2/4 > k1 (Prop. 3.4)");
}

TEST_CASE("gains meeting every condition report none and the k2 gt k1 boundary counts",
          "[validation]") {
  DynamicControllerParamsd dyn;
  dyn.invariant = {1.0, 3.0, 1.0};     // 9/4 > 1
  dyn.singularity = {0.03, 0.4, 0.5};  // 0.04 > 0.03
  CHECK(violated_conditions(dyn).empty());
  KinematicControllerParamsd kin;
  kin.invariant.k2 = kin.invariant.k1;  // k2 = k1: Prop. 3.2 needs strict
  CHECK(violated_conditions(kin) ==
        std::vector<SufficientCondition>{SufficientCondition::kKinematicK2GreaterThanK1});
}

TEST_CASE("Table 1 values are reachable by name and are the defaults", "[validation]") {
  CHECK(table1::kMass == 10.0);
  CHECK(table1::kInertia == 15.0);
  const KinematicControllerParamsd kin;
  CHECK(kin.invariant.k1 == 0.6);
  CHECK(kin.invariant.k2 == 0.9);
  CHECK(kin.singularity.ks == 2.0);
  CHECK(kin.singularity.kp == 0.9);
  const DynamicControllerParamsd dyn;
  CHECK(dyn.invariant.k1 == 0.25);
  CHECK(dyn.invariant.k2 == 0.75);
  CHECK(dyn.invariant.k3 == 0.25);
  CHECK(dyn.singularity.ks1 == 0.3);
  CHECK(dyn.singularity.ks2 == 0.4);
  CHECK(dyn.singularity.kd == 0.5);
  CHECK(VelocityTrackingParamsd{}.force_gain == 200.0);
}

TEST_CASE("documented defaults of every parameter struct", "[validation]") {
  // The values the headers' and README's documentation promise (Table 1 is checked above).
  const PracticalKinematicParamsd practical;  // tune_practical() of the default robot
  CHECK(practical.invariant.k1 == 2.0);
  CHECK(practical.invariant.k2 == 6.0);
  CHECK(practical.invariant.noise_floor == 0.1);
  CHECK(practical.singularity.rate == 6.0);
  CHECK(practical.singularity.eta_exit == 2.0);
  CHECK(practical.singularity.max_heading_change == 3.141592653589793 / 2);
  CHECK(practical.eta_bar == 4.0);
  CHECK(practical.eta_hysteresis == 2.0);
  CHECK(practical.max_speed == 1.0);
  CHECK(practical.max_turn_rate == 2.0);
  const PracticalDynamicParamsd practical_dynamic;
  CHECK(practical_dynamic.speed_bandwidth == 10.0);
  CHECK(practical_dynamic.turn_bandwidth == 10.0);
  CHECK(practical_dynamic.max_force == 20.0);
  CHECK(practical_dynamic.max_torque == 20.0);
  CHECK(practical_dynamic.braking_fraction == 0.5);
  CHECK(practical_dynamic.model.mass == table1::kMass);
  const SafetyGuardd guard;  // 3 x the start distance, 2 turns
  CHECK(guard.max_distance_ratio == 3.0);
  CHECK(guard.max_heading_change == 4 * 3.141592653589793);
  const ControlLoopParamsd loop_params;
  CHECK(loop_params.settle_updates == 1);
  CHECK_FALSE(loop_params.safety.has_value());
  CHECK_FALSE(loop_params.stop_at_goal);
  const DifferentialDriveParamsd drive;
  CHECK(drive.wheel_radius == 0.1);
  CHECK(drive.track_width == 0.5);
  CHECK(drive.max_wheel_speed == 20.0);
  CHECK(drive.max_wheel_torque == 5.0);
  CHECK(drive.mode == LimitMode::kPreserveDirection);
  const WrenchLimitsd wrench;  // the range of the paper's Fig. 3
  CHECK(wrench.max_force == 50.0);
  CHECK(wrench.max_torque == 50.0);
  CHECK(wrench.mode == LimitMode::kClamp);
  const VelocityLimitsd velocity;
  CHECK(velocity.max_speed == 1.0);
  CHECK(velocity.max_turn_rate == 1.0);
  CHECK(velocity.mode == LimitMode::kClamp);
  const ControlLoopParams<double> loop;
  CHECK_FALSE(loop.stop_at_goal);
  CHECK(KinematicControllerParamsd{}.eta_hysteresis == 0.0);  // the paper's memoryless switch
  CHECK(DynamicControllerParamsd{}.eta_hysteresis == 0.0);
  const SimulationOptions<double> sim;
  CHECK(sim.dt == 1e-3);
  CHECK(sim.duration == 20.0);
  const SampledSimulationOptions<double> sampled;
  CHECK(sampled.control_period == 0.01);
  CHECK(sampled.physics_dt == 1e-3);
  CHECK(sampled.duration == 30.0);
  CHECK(kDefaultEtaBar == 3.0);
  CHECK(KinematicControllerParamsd{}.eta_bar == 3.0);
  CHECK(DynamicControllerParamsd{}.eta_bar == 3.0);
  CHECK(VelocityTrackingParamsd{}.torque_gain == 200.0);
  CHECK_FALSE(VelocityTrackingParamsd{}.limits.has_value());
  CHECK(DynamicModelParamsd{}.mass == 10.0);
  CHECK(DynamicModelParamsd{}.inertia == 15.0);
  CHECK(HeadingTrigd::kMaxSeriesStep == 1.0 / 32);
  CHECK(HeadingTrigd::kMaxShortSeriesStep == 1.0 / 256);
  const double pi = 3.141592653589793;
  CHECK(practical.invariant.floor_eta == 1.0);
  CHECK(practical.invariant.drive_first);
  CHECK(practical.invariant.turn_threshold == 0.25);
  CHECK(practical.invariant.line_eta == practical.singularity.eta_exit);  // "the escape's η_e"
  const KinematicRobotd robot;
  // "The tuner takes L = v_max / ω_max."
  CHECK(practical.singularity.turn_length == robot.max_speed / robot.max_turn_rate);
  CHECK(robot.max_speed == 1.0);
  CHECK(robot.max_turn_rate == 2.0);
  CHECK(robot.control_period == 0.01);
  CHECK(robot.position_noise == 0.0);
  CHECK(robot.min_rate == 1.0);
  const DynamicRobotd dynamic_robot;
  CHECK(dynamic_robot.max_force == 20.0);
  CHECK(dynamic_robot.max_torque == 20.0);
  CHECK(dynamic_robot.max_speed == 1.0);
  CHECK(dynamic_robot.max_turn_rate == 2.0);
  CHECK(dynamic_robot.control_period == 0.01);
  CHECK(dynamic_robot.position_noise == 0.0);
  CHECK(dynamic_robot.min_rate == 1.0);
  CHECK(practical_dynamic.outward_fraction == 0.05);
  CHECK(practical_dynamic.disturbance_bandwidth == 0.0);  // the observer off
  CHECK(practical_dynamic.model.inertia == table1::kInertia);
  CHECK(loop_params.goal_jump_distance == std::numeric_limits<double>::infinity());
  CHECK(loop_params.goal_jump_heading == std::numeric_limits<double>::infinity());
  CHECK(StaticPoseFilterParamsd{}.restart_sigmas == 6.0);
  // docs/docking.md, "The tuning", and the fields' comments.
  const DockingParamsd docking;
  CHECK(docking.direction == DockDirection::kForward);
  CHECK(docking.filter.restart_sigmas == 6.0);
  CHECK(docking.approach_distance == 0.6);
  CHECK(docking.axis_lateral == 0.005);
  CHECK(docking.axis_heading == pi / 180);  // 1°
  CHECK(docking.freeze_distance == 0.1);
  CHECK(docking.contact_speed == 0.6 * 0.05);  // 60 % of the 0.05 m/s a dock is met at
  CHECK(docking.insertion_rate == 2.0);
  CHECK(docking.freeze_sigma_ratio == 0.15);
  CHECK(docking.max_freeze_wait == 5.0);
}

TEST_CASE("error messages print the value with the 17 digits that round-trip a double",
          "[validation]") {
  for (const double value : {-0.1, -2.0 / 3.0, -1e-300, -123456.789}) {
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.17g", value);
    KinematicControllerParamsd p;
    p.eta_bar = value;
    try {
      KinematicControllerd c(p);
      FAIL("no exception for eta_bar = " << value);
    } catch (const InvalidParameter& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find(std::string("KinematicControllerParams::eta_bar = ") + expected + " ") !=
            std::string::npos);
      CHECK(std::strtod(expected, nullptr) == value);
    }
  }
}

TEST_CASE("refusal text formats values as an ostream of precision 17 and cuts at its capacity",
          "[validation]") {
  // Text replaced std::ostringstream (precision 17) so that firmware built without exceptions
  // keeps no iostreams: the stream is the truth it must match.
  const auto stream = [](const auto& value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (const double value : {0.0, -0.0, 1.0, -0.1, 1e-300, 4.9e-324, 123456.789, 1e17, inf, -inf,
                             std::numeric_limits<double>::quiet_NaN()}) {
    CHECK(std::string(detail::format_value(value).c_str()) == stream(value));
    CHECK(std::string(detail::format_value(static_cast<float>(value)).c_str()) ==
          stream(static_cast<float>(value)));
  }
  for (const long value : {0L, -1L, 65L, 9007199254740993L}) {
    CHECK(std::string(detail::format_value(value).c_str()) == stream(value));
  }
  CHECK(std::string(detail::format_value(-7).c_str()) == "-7");
  CHECK(std::string(detail::Text("a").append("b").value(2.5).append("c").c_str()) == "ab2.5c");

  const std::string long_words(300, 'x');
  detail::Text text("12");
  text.append(long_words.c_str()).append("never");
  const std::string cut = text.c_str();
  CHECK(cut.size() == static_cast<std::size_t>(detail::Text::kCapacity - 1));
  CHECK(cut == "12" + long_words.substr(0, detail::Text::kCapacity - 3));
  detail::Text exact;
  const std::string fits(detail::Text::kCapacity - 1, 'y');
  exact.append(fits.c_str());
  CHECK(std::string(exact.c_str()) == fits);
  // "256 bytes, the terminating NUL included": a refusal keeps its first 255 characters.
  CHECK(cut.size() == 255);
}

TEST_CASE("an empty refusal text is the empty string whatever its memory held", "[validation]") {
  alignas(detail::Text) unsigned char memory[sizeof(detail::Text)];
  std::memset(memory, 'x', sizeof memory);
  const detail::Text* text = new (memory) detail::Text();
  CHECK(std::string(text->c_str()).empty());
  text->~Text();
}

TEST_CASE("a step count equal to its bound is allowed and one above it is refused",
          "[validation]") {
  // round(duration / step) "refused when above max_count": 5 / 0.5 = 10 exactly.
  CHECK(detail::checked_step_count("f", 0.5, 5.0, 10.0) == 10);
  CHECK(detail::checked_step_count("f", 0.5, 5.2, 10.0) == 10);  // rounds to 10
  CHECK_THROWS_WITH(detail::checked_step_count("f", 0.5, 5.5, 10.0),
                    Catch::Matchers::Contains("f = 0.5") &&
                        Catch::Matchers::Contains("gives 11 steps, more than the 10 allowed"));
}

TEST_CASE("each params struct's own validate checks its nested fields", "[validation]") {
  // validate() is public: a caller checking parameters before building anything relies on it,
  // not on the constructors that happen to check again.
  const auto names = [](auto params, const char* field) {
    try {
      params.validate();
    } catch (const InvalidParameter& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  KinematicControllerParamsd k;
  k.invariant.k2 = -1;
  CHECK(names(k, "KinematicInvariantGains::k2"));
  k = {};
  k.singularity.kp = 0;
  CHECK(names(k, "KinematicSingularityGains::kp"));
  DynamicControllerParamsd d;
  d.invariant.k3 = -1;
  CHECK(names(d, "DynamicInvariantGains::k3"));
  d = {};
  d.singularity.kd = 0;
  CHECK(names(d, "DynamicSingularityGains::kd"));
  d = {};
  d.model.inertia = 0;
  CHECK(names(d, "DynamicModelParams::inertia"));
  VelocityTrackingParamsd t;
  t.controller.eta_bar = 0;
  CHECK(names(t, "KinematicControllerParams::eta_bar"));
  t = {};
  t.limits = WrenchLimitsd{1, -1};
  CHECK(names(t, "WrenchLimits::max_torque"));
  ControlLoopParams<double> l;
  l.tolerance.turn_rate = 0;
  CHECK(names(l, "GoalTolerance::turn_rate"));
  l = {};
  l.safety = SafetyGuardd{3, -1};
  CHECK(names(l, "SafetyGuard::max_heading_change"));
  l.goal_jump_distance = -1;  // invalid too, but after the guard: the first invalid field named
  CHECK(names(l, "SafetyGuard::max_heading_change"));
  CHECK_NOTHROW(KinematicControllerParamsd{}.validate());
  CHECK_NOTHROW(DynamicControllerParamsd{}.validate());
  CHECK_NOTHROW(VelocityTrackingParamsd{}.validate());
}

TEMPLATE_TEST_CASE("bounds that may be infinite reject nan zero and negative values by name",
                   "[validation]", float, double) {
  // +inf means "no bound" for these; everything else not > 0 is refused, naming the field.
  using S = TestType;
  const auto loop_with = [](auto setter) {
    return [setter](S v) {
      ControlLoopParams<S> p;
      setter(p, v);
      ControlLoop<KinematicController<S>> l({}, p);
    };
  };
  const std::vector<std::pair<std::string, std::function<void(S)>>> fields = {
      {"GoalTolerance::lateral",
       loop_with([](ControlLoopParams<S>& p, S v) { p.tolerance.lateral = v; })},
      {"ControlLoopParams::goal_jump_distance",
       loop_with([](ControlLoopParams<S>& p, S v) { p.goal_jump_distance = v; })},
      {"ControlLoopParams::goal_jump_heading",
       loop_with([](ControlLoopParams<S>& p, S v) { p.goal_jump_heading = v; })},
      {"DockingParams::contact_speed",
       [](S v) {
         DockingParams<S> d;
         d.contact_speed = v;
         DockingLoop<KinematicController<S>> l({}, {}, d);
       }},
      {"DockingParams::freeze_sigma_ratio",
       [](S v) {
         DockingParams<S> d;
         d.freeze_sigma_ratio = v;
         DockingLoop<KinematicController<S>> l({}, {}, d);
       }},
      {"StaticPoseFilterParams::restart_sigmas", [](S v) {
         StaticPoseFilterParams<S> p;
         p.restart_sigmas = v;
         StaticPoseFilter<S> f(p);
       }}};
  const S inf = std::numeric_limits<S>::infinity();
  for (const auto& [name, construct] : fields) {
    for (const S bad : {std::numeric_limits<S>::quiet_NaN(), -inf, S(0), S(-0.0), S(-2.5)}) {
      INFO(name << " = " << bad);
      bool threw = false;
      try {
        construct(bad);
      } catch (const InvalidParameter& e) {
        threw = true;
        CHECK(e.field() == name);
      }
      CHECK(threw);
    }
    CHECK_NOTHROW(construct(inf));
    CHECK_NOTHROW(construct(std::numeric_limits<S>::denorm_min()));
  }
}

TEMPLATE_TEST_CASE("docking parameters reject bad values by name", "[validation]", float, double) {
  using S = TestType;
  using Loop = DockingLoop<KinematicController<S>>;
  const std::vector<std::pair<std::string, std::function<void(DockingParams<S>&, S)>>> fields = {
      {"DockingParams::approach_distance",
       [](DockingParams<S>& d, S v) { d.approach_distance = v; }},
      {"DockingParams::axis_lateral", [](DockingParams<S>& d, S v) { d.axis_lateral = v; }},
      {"DockingParams::axis_heading", [](DockingParams<S>& d, S v) { d.axis_heading = v; }},
      {"DockingParams::freeze_distance", [](DockingParams<S>& d, S v) { d.freeze_distance = v; }},
      {"DockingParams::insertion_rate", [](DockingParams<S>& d, S v) { d.insertion_rate = v; }},
      {"DockingParams::max_freeze_wait", [](DockingParams<S>& d, S v) { d.max_freeze_wait = v; }}};
  const S inf = std::numeric_limits<S>::infinity();
  for (const auto& [name, set] : fields) {
    const bool zero_ok =
        name == "DockingParams::freeze_distance" || name == "DockingParams::max_freeze_wait";
    for (const S bad : {std::numeric_limits<S>::quiet_NaN(), inf, -inf, S(-2.5)}) {
      DockingParams<S> d;
      set(d, bad);
      INFO(name << " = " << bad);
      CHECK_THROWS_WITH(Loop({}, {}, d), Catch::Contains(name));
    }
    DockingParams<S> d;
    set(d, S(0));
    if (zero_ok) {
      CHECK_NOTHROW(Loop({}, {}, d));
    } else {
      CHECK_THROWS_WITH(Loop({}, {}, d), Catch::Contains(name));
    }
  }
}
