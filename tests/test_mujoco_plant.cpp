// The studies' MuJoCo plant (studies/mujoco): the state it reports against its own pose (the
// speeds are the pose's rates, the heading continuous through turns), the wheels' torque limits
// as DifferentialDrive computes them, and identification on it against the rolling robot's
// mass and inertia computed from the model's bodies (wheel spin included).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "mujoco/mujoco_plant.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/identification.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"

using namespace unicycle_control;

namespace {

const studies::mujoco::Model& model() {
  static const studies::mujoco::Model m(UNICYCLE_CONTROL_STUDIES_MJCF);
  return m;
}

constexpr double kPi = 3.14159265358979323846;

// The inertia about the world's vertical through the axle's centre of body @p b, from the model's
// principal inertia, its frame and its centre of mass (the chassis' own frame is the robot's).
double vertical_inertia(const mjModel* m, int b) {
  const double* q = m->body_iquat + 4 * b;  // (w, x, y, z)
  // Row z of the rotation: z' components of the principal axes.
  const double rz[3] = {2 * (q[1] * q[3] - q[0] * q[2]), 2 * (q[2] * q[3] + q[0] * q[1]),
                        1 - 2 * (q[1] * q[1] + q[2] * q[2])};
  double izz = 0;
  for (int k = 0; k < 3; ++k) izz += m->body_inertia[3 * b + k] * rz[k] * rz[k];
  double x = m->body_ipos[3 * b], y = m->body_ipos[3 * b + 1];
  if (m->body_parentid[b] != 0) {  // a wheel: its frame offset from the chassis'
    x += m->body_pos[3 * b];
    y += m->body_pos[3 * b + 1];
  }
  return izz + m->body_mass[b] * (x * x + y * y);
}

}  // namespace

TEST_CASE("mujoco plant starts at rest where it was reset") {
  studies::mujoco::Plant plant(model());
  plant.reset(Posed(1.0, -2.0, 2.5));
  const DynamicStated s = plant.state();
  CHECK(s[state_index::kX] == Approx(1.0).margin(1e-9));
  CHECK(s[state_index::kY] == Approx(-2.0).margin(1e-9));
  CHECK(s[state_index::kTheta] == Approx(2.5).margin(1e-9));
  CHECK(s[state_index::kV] == Approx(0).margin(1e-9));
  CHECK(s[state_index::kOmega] == Approx(0).margin(1e-9));
}

TEST_CASE("mujoco plant speeds are its pose rates and its heading is continuous") {
  studies::mujoco::Plant plant(model());
  plant.reset(Posed(0, 0, 3.0));  // turning left from near pi: through the wrap
  const double dt = 0.001;        // MuJoCo's own step: the endpoints' mean is the step's mean speed
  DynamicStated before = plant.state();
  double turned = 0;
  for (int k = 0; k < 4000; ++k) {
    plant.step(Wrenchd(3.0, 2.0), dt);
    const DynamicStated after = plant.state();
    const double dx = after[0] - before[0], dy = after[1] - before[1];
    const double mean_heading = (after[2] + before[2]) / 2;
    const double v = (after[3] + before[3]) / 2, w = (after[4] + before[4]) / 2;
    if (k > 100) {  // past the first contact transients
      CHECK((dx * std::cos(mean_heading) + dy * std::sin(mean_heading)) / dt ==
            Approx(v).epsilon(0.05).margin(2e-3));
      CHECK((after[2] - before[2]) / dt == Approx(w).epsilon(0.05).margin(2e-3));
      CHECK(std::abs(after[2] - before[2]) < 0.1);  // no 2 pi jump
    }
    turned += after[2] - before[2];
    before = after;
  }
  CHECK(before[2] > kPi);  // the heading went past pi without wrapping
  CHECK(before[2] == Approx(3.0 + turned).margin(1e-9));
}

TEST_CASE("mujoco plant limits each wheel's torque") {
  studies::mujoco::Plant plant(model());
  plant.reset(Posed::Zero());
  const DifferentialDrived& drive = model().drive();
  const double tau = drive.params().max_wheel_torque, r = drive.params().wheel_radius;
  // Within the limits: as commanded.
  const Wrenchd small(5.0, 1.0);
  const Wrenchd given = plant.step(small, 0.01);
  CHECK(given[0] == Approx(5.0).margin(1e-9));
  CHECK(given[1] == Approx(1.0).margin(1e-9));
  CHECK(plant.saturated_share() == 0);
  // Far beyond: each wheel at its own limit, both forwards.
  const Wrenchd huge = plant.step(Wrenchd(1000.0, 1.0), 0.01);
  CHECK(huge[0] == Approx(2 * tau / r).margin(1e-9));
  CHECK(huge[1] == Approx(0).margin(1e-9));
  CHECK(plant.saturated_share() == Approx(0.5).margin(1e-12));
  CHECK(model().max_force() == Approx(2 * tau / r).margin(1e-12));
  CHECK(model().max_torque() == Approx(tau * drive.params().track_width / r).margin(1e-12));
}

TEST_CASE("identification on the mujoco plant gives the rolling robot's mass and inertia") {
  const mjModel* m = model().get();
  const int chassis = model().chassis();
  const double r = model().drive().params().wheel_radius;
  const double half_track = model().drive().params().track_width / 2;
  // Rolling: each wheel spins at v / r and at ω b / (2 r), its spin inertia J adding J / r² to
  // the mass and J (b / 2r)² to the inertia.
  double mass = 0, inertia = 0;
  for (int b = 1; b < m->nbody; ++b) {
    mass += m->body_mass[b];
    inertia += vertical_inertia(m, b);
    if (b != chassis) {
      // a disc's largest principal moment is about its spin axis
      const double j = std::max(
          {m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]});
      mass += j / (r * r);
      inertia += j * (half_track / r) * (half_track / r);
    }
  }
  // The same from MuJoCo's own mass matrix M at rest: the rolling motion's (v, omega) map J to
  // the joints' velocities (the free joint's linear part along x, its angular part about z, each
  // wheel at (v -+ omega b / 2) / r), the effective values J^T M J.
  mjData* data = mj_makeData(m);
  mj_forward(m, data);
  std::vector<double> full(static_cast<std::size_t>(m->nv * m->nv));
  mj_fullM(m, full.data(), data->qM);
  std::vector<double> jv(static_cast<std::size_t>(m->nv)), jw(jv.size());
  jv[static_cast<std::size_t>(model().base_dof())] = 1;
  jw[static_cast<std::size_t>(model().base_dof() + 5)] = 1;
  const auto left = static_cast<std::size_t>(model().left_dof());
  const auto right = static_cast<std::size_t>(model().right_dof());
  jv[left] = jv[right] = 1 / r;
  jw[left] = -half_track / r;
  jw[right] = half_track / r;
  const auto quadratic = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) sum += a[i] * full[i * a.size() + j] * b[j];
    return sum;
  };
  CHECK(quadratic(jv, jv) == Approx(mass).epsilon(1e-9));
  CHECK(quadratic(jw, jw) == Approx(inertia).epsilon(1e-9));
  CHECK(quadratic(jv, jw) == Approx(0).margin(1e-9));
  mj_deleteData(data);
  const DynamicsFitd fit =
      identify_dynamics(studies::mujoco::excite(model(), 1.0, 2.0, 30, 0.01, 1));
  CHECK(fit.linear.inertia == Approx(mass).epsilon(0.03));
  // The wheels' scrub and the caster's side friction while turning depend on v and omega
  // together: what the Coulomb term does not take reads partly as inertia, so looser (4 %).
  CHECK(fit.angular.inertia == Approx(inertia).epsilon(0.05));
  CHECK(fit.linear.drag > 0);  // the caster's friction
  CHECK(fit.linear.residual < 0.01);
  CHECK(fit.angular.residual < 0.02);
}

TEST_CASE("the practical mode on the mujoco plant with identified m and I holds near the goal") {
  DynamicRobotd robot;
  robot.model = identify_dynamics(studies::mujoco::excite(model(), 1.0, 2.0, 30, 0.01, 2)).model();
  robot.max_force = model().max_force();
  robot.max_torque = model().max_torque();
  robot.control_period = 0.01;
  ControlLoop<PracticalDynamicControllerd> loop(tune_practical(robot),
                                                practical_loop_params<double>());
  studies::mujoco::Plant plant(model());
  for (const Posed& start : {Posed(3, 2, 1), Posed(-2, 0.5, -2), Posed(0, 0.3, 0)}) {
    plant.reset(start);
    loop.reset();
    for (int k = 0; k < 4000; ++k) {
      const auto out = loop.update(0.01 * k, plant.state());
      plant.step(out.command, 0.01);
    }
    const DynamicStated end = plant.state();
    CHECK(std::hypot(end[0], end[1]) < 0.02);
    CHECK(std::abs(wrap_angle(end[2])) < 3 * kPi / 180);
  }
}
