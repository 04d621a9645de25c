// The studies' core (studies/core): the start families, the definition of "reached", the noise
// and delay hooks, the time bound and the controller registry, each against what its comment
// promises. Not library code; these tests keep the studies' figures meaning what the docs say.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "core/hooks.hpp"
#include "core/outcome.hpp"
#include "core/registry.hpp"
#include "core/robot.hpp"
#include "core/starts.hpp"

namespace uc = unicycle_control;
using studies::kPi;

TEST_CASE("every start family draws inside its documented range", "[studies]") {
  for (const std::string& name : studies::StartFamily::names()) {
    const studies::StartFamily family = studies::StartFamily::named(name);
    const double r0 = family.radius_min, r1 = family.radius_max;
    const double median = std::sqrt((r0 * r0 + r1 * r1) / 2);  // area-uniform: half inside
    long inside = 0, negative = 0;
    const long n = 4000;
    for (long k = 0; k < n; ++k) {
      std::mt19937_64 gen = studies::run_generator(11, k);
      const uc::Posed p = family.draw(gen);
      const double r = std::hypot(p[0], p[1]);
      if (name == "lateral") {
        REQUIRE(p[0] == 0.0);
        REQUIRE(p[2] == 0.0);
        REQUIRE(std::abs(p[1]) >= r0);
        REQUIRE(std::abs(p[1]) <= r1);
        negative += p[1] < 0 ? 1 : 0;
        continue;
      }
      REQUIRE(r >= r0 * (1 - 1e-12));
      REQUIRE(r <= r1 * (1 + 1e-12));
      REQUIRE(std::abs(p[2]) <= kPi);
      if (name == "away") REQUIRE(std::abs(uc::wrap_angle(p[2] - kPi)) <= kPi / 4 + 1e-12);
      inside += r < median ? 1 : 0;
    }
    INFO(name);
    if (name == "lateral") {
      CHECK(std::abs(static_cast<double>(negative) / n - 0.5) < 0.04);  // both sides
    } else {
      CHECK(std::abs(static_cast<double>(inside) / n - 0.5) < 0.04);  // 5 sigma of 4000 draws
    }
  }
  // The documented ranges themselves.
  CHECK(studies::StartFamily::named("near").radius_min == 0.02);
  CHECK(studies::StartFamily::named("far").radius_max == 50.0);
  CHECK(studies::StartFamily::named("disc").radius_max == 10.0);
}

TEST_CASE("robustness' disc start is the disc family's draw to rounding", "[studies]") {
  const studies::StartFamily disc = studies::StartFamily::named("disc");
  for (long k = 0; k < 200; ++k) {
    std::mt19937_64 a = studies::run_generator(5, k), b = studies::run_generator(5, k);
    const uc::Posed p = studies::disc_start(a, 10.0), q = disc.draw(b);
    REQUIRE((p - q).cwiseAbs().maxCoeff() < 1e-13);
    REQUIRE(a() == b());  // the same number of draws: the streams continue alike
  }
}

TEST_CASE("a run's generator depends on the seed and the index alone", "[studies]") {
  std::mt19937_64 a = studies::run_generator(3, 17), b = studies::run_generator(3, 17);
  std::mt19937_64 c = studies::run_generator(3, 18), d = studies::run_generator(4, 17);
  const auto first = a();
  CHECK(first == b());
  CHECK(first != c());
  CHECK(first != d());
}

TEST_CASE("sweep's square and grid starts cover the square and the headings", "[studies]") {
  for (long k = 0; k < 500; ++k) {
    std::mt19937_64 gen = studies::run_generator(2, k);
    const uc::Posed p = studies::square_start(gen, 4.0);
    REQUIRE(std::abs(p[0]) <= 4.0);
    REQUIRE(std::abs(p[1]) <= 4.0);
    REQUIRE(p[2] >= -kPi);
    REQUIRE(p[2] < kPi);
  }
  // 3 x 2 positions on [-1, 1]^2, x fastest, then 4 headings from -pi by pi/2.
  CHECK(studies::grid_start(0, 3, 2, 4, 1.0) == uc::Posed(-1.0, -1.0, -kPi));
  CHECK(studies::grid_start(1, 3, 2, 4, 1.0) == uc::Posed(0.0, -1.0, -kPi));
  CHECK(studies::grid_start(5, 3, 2, 4, 1.0) == uc::Posed(1.0, 1.0, -kPi));
  CHECK(studies::grid_start(6, 3, 2, 4, 1.0).isApprox(uc::Posed(-1.0, -1.0, -kPi / 2), 1e-15));
  CHECK(studies::grid_start(0, 1, 1, 1, 5.0) == uc::Posed::Zero());
}

TEST_CASE("reached means inside the tolerance from some time on to the end", "[studies]") {
  const uc::Posed in(0.005, 0.0, 0.0), out(0.05, 0.0, 0.0), turned(0.0, 0.0, 0.1);
  studies::Reach reach;
  reach.observe(0.0, out);
  reach.observe(1.0, in);
  reach.observe(2.0, turned);  // 1 cm but not 1 degree: out
  reach.observe(3.0, in);
  reach.observe(4.0, in);
  CHECK(reach.finish(in));
  CHECK(reach.time() == 3.0);  // the start of the final stay

  studies::Reach left;
  left.observe(0.0, in);
  CHECK_FALSE(left.finish(out));  // the end counts
  CHECK(left.time() == -1.0);

  studies::Reach never;
  never.observe(0.0, out);
  CHECK_FALSE(never.finish(in));  // inside only after the last sample is not a stay
}

TEST_CASE("the delay hook hands each command on the given number of periods late", "[studies]") {
  studies::Delay<uc::Wrenchd> two(2);
  CHECK(two(uc::Wrenchd(1, 2)).isZero(0.0));
  CHECK(two(uc::Wrenchd(3, 4)).isZero(0.0));
  CHECK(two(uc::Wrenchd(5, 6)) == uc::Wrenchd(1, 2));
  CHECK(two(uc::Wrenchd(7, 8)) == uc::Wrenchd(3, 4));
  studies::Delay<uc::Velocityd> none(0);
  CHECK(none(uc::Velocityd(0.5, -1)) == uc::Velocityd(0.5, -1));
}

TEST_CASE("the noise hook perturbs x, y and theta by the given sigmas and nothing else",
          "[studies]") {
  std::mt19937_64 gen(9), copy(9);
  studies::PoseNoise quiet(gen, 0.0, 0.0);
  const uc::DynamicStated s(1, 2, 3, 4, 5);
  CHECK(quiet(0.0, s) == s);
  CHECK(gen() == copy());  // a noise-free run draws nothing

  studies::PoseNoise noisy(gen, 0.02, 0.1);
  double sx = 0, sy = 0, sth = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const uc::DynamicStated m = noisy(0.0, s);
    REQUIRE(m[3] == 4);
    REQUIRE(m[4] == 5);
    sx += (m[0] - 1) * (m[0] - 1);
    sy += (m[1] - 2) * (m[1] - 2);
    sth += (m[2] - 3) * (m[2] - 3);
  }
  CHECK(std::sqrt(sx / n) == Approx(0.02).epsilon(0.03));  // 3 % is 6 sigma of 20000 draws
  CHECK(std::sqrt(sy / n) == Approx(0.02).epsilon(0.03));
  CHECK(std::sqrt(sth / n) == Approx(0.1).epsilon(0.03));
}

TEST_CASE("the time bound is rotate, drive, rotate within the limits", "[studies]") {
  studies::Robot kinematic;  // |v| <= 1, |omega| <= 2
  // Behind the goal facing it: drive 2 m at 1 m/s.
  CHECK(studies::time_bound(kinematic, uc::Posed(-2, 0, 0)) == Approx(2.0).margin(1e-12));
  // Facing away: turn round and drive, or drive backwards and turn round.
  CHECK(studies::time_bound(kinematic, uc::Posed(-2, 0, kPi)) ==
        Approx(2.0 + kPi / 2).margin(1e-12));
  // Beside it at its heading: turn pi/2 at 2 rad/s, drive 1 m, turn back.
  CHECK(studies::time_bound(kinematic, uc::Posed(0, 1, 0)) ==
        Approx(kPi / 4 + 1.0 + kPi / 4).margin(1e-12));
  // At the goal's position, turned: a rotation.
  CHECK(studies::time_bound(kinematic, uc::Posed(0, 0, 1.0)) == Approx(0.5).margin(1e-12));

  studies::Robot force;  // F/m = 2 m/s^2 to a 1 m/s cap; N/I = 20/15
  force.drive = studies::Drive::kForce;
  force.limit_a = 20;
  force.limit_b = 20;
  // 2 m: accelerate 0.5 m, cruise 1 m, brake 0.5 m = 2.5 s; 0.2 m: bang-bang 2 sqrt(0.1).
  CHECK(studies::time_bound(force, uc::Posed(-2, 0, 0)) == Approx(2.5).margin(1e-12));
  CHECK(studies::time_bound(force, uc::Posed(-0.2, 0, 0)) ==
        Approx(2 * std::sqrt(0.1)).margin(1e-12));
}

TEST_CASE("the outcome recorder measures excursion, winding, switches and the commands",
          "[studies]") {
  const uc::Posed start(2, 0, 0);
  studies::OutcomeRecorder rec(start, 30.0, 1.0, 2.0);
  using R = uc::Record<uc::Posed, uc::Velocityd>;
  const auto record = [](double t, const uc::Posed& p, uc::Law law) {
    return R{t, p, uc::Velocityd::Zero(), uc::Velocityd(0.5, -1.5), law, uc::LoopStatus::kRunning};
  };
  rec.command(uc::Velocityd(0.5, 3.0));  // 1.5 times the turn bound
  rec.observe(record(0.0, start, uc::Law::kSingularity));
  rec.observe(record(1.0, uc::Posed(3, 0, 3 * kPi), uc::Law::kInvariant));  // out to 3 m, 1.5 turns
  rec.observe(record(25.0, uc::Posed(0.001, 0, 0.0), uc::Law::kInvariant));
  const studies::Outcome r = rec.finish(uc::Posed(0.001, 0, 0.0));
  CHECK(r.reached);
  CHECK(r.reach_time == 25.0);
  CHECK(r.excursion == Approx(1.5).margin(1e-12));
  CHECK(r.winding == Approx(1.5).margin(1e-12));
  CHECK(r.switches == 1);
  CHECK(r.turn_rate == 1.5);  // the applied turn rate on the kinematic robot
  CHECK(r.command_ratio == Approx(1.5).margin(1e-12));
  CHECK(r.held);
  CHECK(r.cause.empty());

  studies::OutcomeRecorder far(start, 30.0, 1.0, 2.0);
  far.observe(record(0.0, uc::Posed(5, 0, 0), uc::Law::kInvariant));
  const studies::Outcome miss = far.finish(uc::Posed(5, 0, 0));
  CHECK_FALSE(miss.reached);
  CHECK(miss.cause == "excursion");  // 5 m from a 2 m start
}

TEST_CASE("every registered controller runs on its drive and the practical ones reach the goal",
          "[studies]") {
  for (const studies::Drive drive : {studies::Drive::kVelocity, studies::Drive::kForce}) {
    std::set<std::string> names;
    studies::Robot robot;
    robot.drive = drive;
    if (drive == studies::Drive::kForce) robot.limit_a = robot.limit_b = 20;
    studies::Scenario scenario;
    for (const studies::Controller* c : studies::controllers(drive)) {
      INFO(c->name << " on the " << studies::drive_name(drive) << " robot");
      REQUIRE(c->drive == drive);
      REQUIRE(names.insert(c->name).second);  // unique per drive
      studies::Path path;
      const studies::Outcome r = c->run(scenario, robot, uc::Posed(1.0, 0.5, 0.3), 0, &path);
      CHECK(std::isfinite(r.final_error));
      CHECK_FALSE(path.empty());
      if (std::string(c->name) == "practical") {
        CHECK(r.reached);
        CHECK(r.command_ratio <= 1.0);
      }
    }
    CHECK(names.count("practical") == 1);
    CHECK(names.count("graceful") == 1);
  }
}
