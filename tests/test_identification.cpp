// identify_dynamics: m, I and the linear drags recovered from a plant whose response is known in
// closed form (m v̇ = F − d v with F held over each interval: v relaxes exponentially to F / d),
// with equal and with jittered sample intervals, with measurement noise (the residual then the
// noise's √2 σ), zero drag; records that cannot be fitted refused with the field named.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "unicycle_control/error.hpp"
#include "unicycle_control/identification.hpp"
#include "unicycle_control/practical_tuning.hpp"

using namespace unicycle_control;

namespace {

// The plant's true values, all different from each other.
struct Plant {
  double mass = 14.0, linear_drag = 0.6, inertia = 0.79, angular_drag = 0.3;
  double linear_coulomb = 0, angular_coulomb = 0;  // [N], [N m]
};

// The record rounded to float, field by field.
ExcitationRecordf to_float(const ExcitationRecordd& r) {
  ExcitationRecordf f;
  f.time = r.time.cast<float>();
  f.force = r.force.cast<float>();
  f.torque = r.torque.cast<float>();
  f.speed = r.speed.cast<float>();
  f.turn_rate = r.turn_rate.cast<float>();
  return f;
}

// One channel's exact step: inertia · ẋ = u − drag · x over dt with u held.
double exact_step(double x, double u, double inertia, double drag, double dt) {
  if (drag == 0) return x + u * dt / inertia;
  const double rest = u / drag;
  return rest + (x - rest) * std::exp(-drag / inertia * dt);
}

// With Coulomb friction c sgn(x) as well: exact steps of 1/200 of dt with the sign held, a step
// that would cross zero stopping there, held at rest while |u| <= c (stiction).
double coulomb_step(double x, double u, double inertia, double drag, double coulomb, double dt) {
  if (coulomb == 0) return exact_step(x, u, inertia, drag, dt);
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double direction = x != 0 ? (x > 0 ? 1.0 : -1.0) : (u > 0 ? 1.0 : -1.0);
    if (x == 0 && std::abs(u) <= coulomb) continue;
    const double next = exact_step(x, u - coulomb * direction, inertia, drag, dt / n);
    x = x != 0 && next * x < 0 ? 0 : next;
  }
  return x;
}

struct RecordOptions {
  int samples = 3000;
  double period = 0.01;
  double jitter = 0;       // each interval period · (1 ± jitter), uniform
  double speed_noise = 0;  // σ of v [m/s]
  double turn_noise = 0;   // σ of ω [rad/s]
  unsigned seed = 11;
};

// Piecewise-constant commands (a new random level every 0.4 s, |F| ≤ 20 N, |N| ≤ 4 N m) on the
// exact plant, the speeds measured with Gaussian noise.
ExcitationRecordd record(const Plant& plant, const RecordOptions& o) {
  std::mt19937 gen(o.seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::normal_distribution<double> normal(0, 1);
  ExcitationRecordd r;
  r.time.resize(o.samples);
  r.force.resize(o.samples);
  r.torque.resize(o.samples);
  r.speed.resize(o.samples);
  r.turn_rate.resize(o.samples);
  double t = 0, v = 0, w = 0, force = 0, torque = 0, next_level = 0;
  for (int k = 0; k < o.samples; ++k) {
    if (t >= next_level) {
      force = 20 * unit(gen);
      torque = 4 * unit(gen);
      next_level += 0.4;
    }
    r.time[k] = t;
    r.force[k] = force;
    r.torque[k] = torque;
    r.speed[k] = v + o.speed_noise * normal(gen);
    r.turn_rate[k] = w + o.turn_noise * normal(gen);
    const double dt = o.period * (1 + o.jitter * unit(gen));
    v = coulomb_step(v, force, plant.mass, plant.linear_drag, plant.linear_coulomb, dt);
    w = coulomb_step(w, torque, plant.inertia, plant.angular_drag, plant.angular_coulomb, dt);
    t += dt;
  }
  return r;
}

void require_recovers(const DynamicsFitd& fit, const Plant& plant, double rel, double drag_abs) {
  CHECK(fit.linear.inertia == Approx(plant.mass).epsilon(rel).margin(0));
  CHECK(fit.angular.inertia == Approx(plant.inertia).epsilon(rel).margin(0));
  CHECK(fit.linear.drag == Approx(plant.linear_drag).epsilon(0).margin(drag_abs));
  CHECK(fit.angular.drag == Approx(plant.angular_drag).epsilon(0).margin(drag_abs));
  CHECK(fit.linear.coulomb == Approx(plant.linear_coulomb).epsilon(0).margin(drag_abs));
  CHECK(fit.angular.coulomb == Approx(plant.angular_coulomb).epsilon(0).margin(drag_abs));
}

std::string field_of(const ExcitationRecordd& r) {
  try {
    identify_dynamics(r);
  } catch (const InvalidParameter& e) {
    return e.field();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("identify dynamics recovers m I and the drags from an exact plant") {
  const Plant plant;
  const DynamicsFitd fit = identify_dynamics(record(plant, {}));
  // The trapezoid's error is O((d/m dt)^2) relative: far below these bounds.
  require_recovers(fit, plant, 1e-5, 1e-5);
  CHECK(fit.linear.residual < 1e-6);
  CHECK(fit.angular.residual < 1e-6);
  CHECK(fit.model().mass == fit.linear.inertia);
  CHECK(fit.model().inertia == fit.angular.inertia);
}

TEST_CASE("identify dynamics separates coulomb friction from viscous drag") {
  // A caster or a gearbox: friction of constant size against the motion, besides the drag.
  // Only the intervals in which the speed reverses or sticks break the model: they are few.
  Plant plant;
  plant.linear_coulomb = 1.5;
  plant.angular_coulomb = 0.2;
  const DynamicsFitd fit = identify_dynamics(record(plant, {}));
  require_recovers(fit, plant, 2e-3, 0.02);
  CHECK(fit.linear.residual < 1e-3);
  CHECK(fit.angular.residual < 1e-3);
}

TEST_CASE("identify dynamics takes unequal sample intervals") {
  const Plant plant;
  RecordOptions o;
  o.jitter = 0.5;
  require_recovers(identify_dynamics(record(plant, o)), plant, 1e-5, 1e-5);
}

TEST_CASE("identify dynamics finds zero drag where there is none") {
  Plant plant;
  plant.linear_drag = 0;
  plant.angular_drag = 0;
  const DynamicsFitd fit = identify_dynamics(record(plant, {}));
  require_recovers(fit, plant, 1e-9, 1e-9);
}

TEST_CASE("identify dynamics with measurement noise is close and its residual is the noise") {
  const Plant plant;
  RecordOptions o;
  o.samples = 6000;
  o.speed_noise = 0.002;
  o.turn_noise = 0.004;
  for (unsigned seed : {3u, 17u, 2026u}) {
    o.seed = seed;
    const DynamicsFitd fit = identify_dynamics(record(plant, o));
    require_recovers(fit, plant, 0.005, 0.01);
    // The step v_k+1 − v_k carries two independent noises: √2 σ.
    CHECK(fit.linear.residual == Approx(std::sqrt(2.0) * o.speed_noise).epsilon(0.1));
    CHECK(fit.angular.residual == Approx(std::sqrt(2.0) * o.turn_noise).epsilon(0.1));
  }
}

TEST_CASE("identify dynamics scales with the command") {
  // Twice the mass and drag under twice the force give the same speeds: the fit doubles.
  Plant plant, heavy;
  heavy.mass = 2 * plant.mass;
  heavy.linear_drag = 2 * plant.linear_drag;
  ExcitationRecordd r = record(plant, {});
  r.force *= 2;
  const DynamicsFitd fit = identify_dynamics(r);
  CHECK(fit.linear.inertia == Approx(heavy.mass).epsilon(1e-5).margin(0));
  CHECK(fit.linear.drag == Approx(heavy.linear_drag).epsilon(1e-5).margin(0));
  CHECK(fit.angular.inertia == Approx(plant.inertia).epsilon(1e-5).margin(0));
}

TEST_CASE("identify dynamics feeds tune practical") {
  const Plant plant;
  DynamicRobotd robot;
  robot.model = identify_dynamics(record(plant, {})).model();
  robot.max_force = 30;
  robot.max_torque = 4;
  const PracticalDynamicParamsd p = tune_practical(robot);
  CHECK(p.model.mass == Approx(plant.mass).epsilon(1e-5).margin(0));
  CHECK(p.model.inertia == Approx(plant.inertia).epsilon(1e-5).margin(0));
}

TEST_CASE("identify dynamics in float") {
  RecordOptions o;
  o.samples = 800;
  const ExcitationRecordd r = record(Plant{}, o);
  const ExcitationRecordf f = to_float(r);
  const DynamicsFitf fit = identify_dynamics(f);
  CHECK(fit.linear.inertia == Approx(14.0).epsilon(1e-2).margin(0));
  CHECK(fit.angular.inertia == Approx(0.79).epsilon(1e-2).margin(0));
}

TEST_CASE("identify dynamics refuses a record it cannot fit and names the field") {
  const ExcitationRecordd good = record(Plant{}, {});
  {
    ExcitationRecordd r = good;  // 2 intervals cannot determine 3 parameters
    r.time.conservativeResize(3);
    r.force.conservativeResize(3);
    r.torque.conservativeResize(3);
    r.speed.conservativeResize(3);
    r.turn_rate.conservativeResize(3);
    CHECK(field_of(r) == "ExcitationRecord::time");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("(3 samples)") &&
                                                Catch::Contains("needs at least 4 samples"));
  }
  {
    ExcitationRecordd r = good;
    r.speed.conservativeResize(good.speed.size() - 1);
    CHECK(field_of(r) == "ExcitationRecord::speed");
  }
  {
    ExcitationRecordd r = good;
    r.turn_rate[5] = std::nan("");
    CHECK(field_of(r) == "ExcitationRecord::turn_rate");
  }
  {
    ExcitationRecordd r = good;  // every field is checked, from its first sample
    r.force[0] = std::nan("");
    CHECK(field_of(r) == "ExcitationRecord::force");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("must be finite (sample 0)"));
  }
  {
    ExcitationRecordd r = good;
    r.torque[9] = std::numeric_limits<double>::infinity();
    CHECK(field_of(r) == "ExcitationRecord::torque");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("must be finite (sample 9)"));
  }
  {
    ExcitationRecordd r = good;
    r.force.conservativeResize(good.force.size() + 1);
    r.force[good.force.size()] = 0;
    CHECK(field_of(r) == "ExcitationRecord::force");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("must have as many samples as time"));
  }
  {
    ExcitationRecordd r = good;  // refused as not finite, before its order is looked at
    r.time[3] = std::nan("");
    CHECK(field_of(r) == "ExcitationRecord::time");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("must be finite (sample 3)"));
  }
  {
    ExcitationRecordd r = good;  // the first interval is checked too
    r.time[1] = r.time[0];
    CHECK(field_of(r) == "ExcitationRecord::time");
    CHECK_THROWS_WITH(identify_dynamics(r), Catch::Contains("(sample 1)"));
  }
  {
    ExcitationRecordd r = good;
    r.time[7] = r.time[6];
    CHECK(field_of(r) == "ExcitationRecord::time");
    r.time[7] = r.time[6] - 0.004;  // going back: its own time and the one before it differ
    // the message names the sample, its time, and the time of the one before it to exceed
    std::ostringstream own, before;
    own.precision(17);
    before.precision(17);
    own << r.time[7];
    before << r.time[6];
    CHECK_THROWS_WITH(identify_dynamics(r),
                      Catch::Contains("ExcitationRecord::time = " + own.str() +
                                      " is invalid (must be > the sample before it, " +
                                      before.str() + " (sample 7))"));
  }
  {
    ExcitationRecordd r = good;  // no force: the linear channel is not excited
    r.force.setZero();
    r.speed.setZero();
    CHECK(field_of(r) == "ExcitationRecord::force");
  }
  {
    ExcitationRecordd r = good;  // the speed going against the torque: I < 0
    r.turn_rate = -r.turn_rate;
    CHECK(field_of(r) == "ExcitationRecord::torque");
  }
  CHECK(field_of(good) == "(accepted)");
}

namespace {

// The fitted model's own values, all different from each other.
struct FitModel {
  double m = 7.5, d = 0.9, c = 1.25, inertia = 0.6, d_w = 0.35, c_w = 0.2;
};

// One step of the model identify_dynamics() fits, Δv = a F Δt − b v̄ Δt − e sgn(v̄) Δt (v̄ the
// interval's mean speed), solved for the next speed: exactly what it fits, so the fit comes back
// to rounding. At rest with no input the robot stays at rest (v̄ = 0, no friction).
double model_step(double x, double u, double mass, double drag, double coulomb, double dt) {
  const auto next = [&](double sign) {
    // x' (1 + b dt / 2) = x (1 − b dt / 2) + (u − coulomb sgn) dt / mass, b = drag / mass
    const double b = drag / mass;
    return (x * (1 - b * dt / 2) + (u - coulomb * sign) * dt / mass) / (1 + b * dt / 2);
  };
  if (x == 0 && u == 0) return 0;
  const double sign = x + next(1.0) > 0 ? 1.0 : -1.0;
  const double after = next(sign);
  REQUIRE((x + after > 0 ? 1.0 : -1.0) == sign);  // the sign of the mean speed assumed
  return after;
}

// A record of the model from v0, ω0 under the inputs held over each interval.
ExcitationRecordd model_record(const FitModel& p, const Eigen::VectorXd& time,
                               const Eigen::VectorXd& force, const Eigen::VectorXd& torque,
                               double v0, double w0) {
  ExcitationRecordd r;
  r.time = time;
  r.force = force;
  r.torque = torque;
  r.speed.resize(time.size());
  r.turn_rate.resize(time.size());
  r.speed[0] = v0;
  r.turn_rate[0] = w0;
  for (Eigen::Index k = 0; k + 1 < time.size(); ++k) {
    const double dt = time[k + 1] - time[k];
    r.speed[k + 1] = model_step(r.speed[k], force[k], p.m, p.d, p.c, dt);
    r.turn_rate[k + 1] = model_step(r.turn_rate[k], torque[k], p.inertia, p.d_w, p.c_w, dt);
  }
  return r;
}

void require_fits(const DynamicsFitd& fit, const FitModel& p) {
  CHECK(fit.linear.inertia == Approx(p.m).epsilon(1e-9));
  CHECK(fit.linear.drag == Approx(p.d).epsilon(1e-9));
  CHECK(fit.linear.coulomb == Approx(p.c).epsilon(1e-9));
  CHECK(fit.angular.inertia == Approx(p.inertia).epsilon(1e-9));
  CHECK(fit.angular.drag == Approx(p.d_w).epsilon(1e-9));
  CHECK(fit.angular.coulomb == Approx(p.c_w).epsilon(1e-9));
}

}  // namespace

TEST_CASE("identify dynamics fits the fewest samples there can be, every interval counted") {
  // Four samples, three intervals: three equations in a, b, e for each channel, so m = 1 / a,
  // d = b / a, c = e / a come back to rounding, and only if every interval is used. Moving
  // forwards and turning left throughout.
  const FitModel p;
  require_fits(identify_dynamics(model_record(p, Eigen::Vector4d(0, 0.1, 0.25, 0.3),
                                              Eigen::Vector4d(12, 3, 8, 0),
                                              Eigen::Vector4d(2, 0.5, 3, 0), 0.5, 0.8)),
               p);
}

TEST_CASE("identify dynamics counts an interval at rest as free of friction") {
  // A record that starts at rest with no input, as most do: there v̄ = 0 and sgn(0) = 0, so the
  // model says Δv = 0 whatever the friction; counting such an interval as moving either way
  // would pull c towards 0 and the fit off the model.
  const FitModel p;
  Eigen::VectorXd time(6), force(6), torque(6);
  time << 0, 0.05, 0.15, 0.25, 0.4, 0.45;
  force << 0, 0, 12, 3, 8, 0;
  torque << 0, 0, 2, 0.5, 3, 0;
  const ExcitationRecordd r = model_record(p, time, force, torque, 0, 0);
  REQUIRE(r.speed[2] == 0);  // two intervals at rest
  REQUIRE(r.turn_rate[2] == 0);
  REQUIRE(r.speed[3] > 0);
  require_fits(identify_dynamics(r), p);
}

TEST_CASE("identify dynamics says a channel that never moves is not excited") {
  // Force applied, the speed zero throughout (a robot held against a wall): two of the three
  // columns are zero, which the column scaling must leave zero rather than divide by.
  ExcitationRecordd r = record(Plant{}, {});
  r.speed.setZero();
  try {
    identify_dynamics(r);
    FAIL("a record with no motion was fitted");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "ExcitationRecord::force");
    CHECK_THAT(e.what(), Catch::Contains("does not excite the channel"));
  }
}

TEST_CASE("a fit not yet made reads zero in every field", "[identification]") {
  // ChannelFit and DynamicsFit are plain results: default-constructed, as a caller declares
  // one before assigning identify_dynamics() to it, every number is zero (not a stale value).
  const ChannelFitd channel;
  CHECK(channel.inertia == 0);
  CHECK(channel.drag == 0);
  CHECK(channel.coulomb == 0);
  CHECK(channel.residual == 0);
  const DynamicsFitf fit;
  for (const ChannelFitf& c : {fit.linear, fit.angular}) {
    CHECK(c.inertia == 0);
    CHECK(c.drag == 0);
    CHECK(c.coulomb == 0);
    CHECK(c.residual == 0);
  }
}

TEST_CASE("identify dynamics fits a heavy robot whose columns differ by orders of magnitude") {
  // A 1500 kg base pushed with up to 3000 N: F Δt is about a thousand times v Δt and sgn(v) Δt.
  // The columns are scaled to unit norm before the QR; without that the fit is lost in float
  // and judged not excited in double.
  FitModel p;
  p.m = 1500;
  p.d = 40;
  p.c = 120;
  p.inertia = 900;
  p.d_w = 60;
  p.c_w = 30;
  const int n = 400;
  Eigen::VectorXd time(n), force(n), torque(n);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < n; ++k) {
    time[k] = 0.02 * k;
    force[k] = k % 40 == 0 ? 3000 * unit(gen) : force[k - 1];
    torque[k] = k % 40 == 0 ? 1500 * unit(gen) : torque[k - 1];
  }
  const ExcitationRecordd r = model_record(p, time, force, torque, 0.5, 0.3);
  require_fits(identify_dynamics(r), p);
  const ExcitationRecordf f = to_float(r);
  const DynamicsFitf fit = identify_dynamics(f);
  CHECK(fit.linear.inertia == Approx(p.m).epsilon(1e-4).margin(0));
  CHECK(fit.linear.drag == Approx(p.d).epsilon(1e-4).margin(0));
  CHECK(fit.linear.coulomb == Approx(p.c).epsilon(1e-4).margin(0));
  CHECK(fit.angular.inertia == Approx(p.inertia).epsilon(1e-4).margin(0));
  CHECK(fit.angular.drag == Approx(p.d_w).epsilon(1e-4).margin(0));
  CHECK(fit.angular.coulomb == Approx(p.c_w).epsilon(1e-4).margin(0));
}

TEST_CASE("identify dynamics refusing a negative inertia prints the one over inertia it found") {
  // The model's record with ω negated: the ω and sgn(ω) columns change sign with the steps, so
  // the fit is (−a, b, e): 1 / inertia = −1 / I, printed in the message.
  const FitModel p;
  ExcitationRecordd r =
      model_record(p, Eigen::Vector4d(0, 0.1, 0.25, 0.3), Eigen::Vector4d(12, 3, 8, 0),
                   Eigen::Vector4d(2, 0.5, 3, 0), 0.5, 0.8);
  r.turn_rate = -r.turn_rate;
  try {
    identify_dynamics(r);
    FAIL("a negative inertia was accepted");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "ExcitationRecord::torque");
    const std::string what = e.what();
    const std::string key = "1 / inertia = ";
    const auto at = what.find(key);
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(what.substr(at + key.size())) == Approx(-1 / p.inertia).epsilon(1e-9));
  }
}
