// No heap allocation on the control and step path: malloc itself is counted (Eigen calls
// std::malloc directly, so replacing operator new would miss it). Built as its own executable,
// never under a sanitizer or valgrind, which replace malloc themselves.
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdlib>
#include <limits>

#include "controller_list.hpp"
#include "unicycle_control/unicycle_control.hpp"

// glibc's own allocator entry points, which the replacements below forward to.
// NOLINTBEGIN(bugprone-reserved-identifier, readability-identifier-naming)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
}
// NOLINTEND(bugprone-reserved-identifier, readability-identifier-naming)

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace {

template <typename F>
long allocations_during(F&& body) {
  g_allocations = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_allocations;
}

void* volatile g_escape = nullptr;

}  // namespace

using namespace unicycle_control;

TEST_CASE("the allocation counter sees malloc and operator new", "[allocation]") {
  // Positive controls: the pointers escape through a volatile, so they cannot be elided.
  CHECK(allocations_during([] { g_escape = std::malloc(64); }) == 1);
  std::free(g_escape);
  CHECK(allocations_during([] {
          Eigen::VectorXd v(100);
          g_escape = v.data();
        }) == 1);
}

TEMPLATE_TEST_CASE("control loop update allocates nothing", "[allocation]", float, double) {
  using S = TestType;
  ControlLoop<DynamicController<S>> loop({}, {}, WrenchLimits<S>{});
  ControlLoop<KinematicController<S>> kinematic;
  const DifferentialDrive<S> drive;
  const DynamicModel<S> model;
  DynamicState<S> state;
  state << S(0), S(2), S(0), S(0), S(0);
  Pose<S> pose(S(0), S(2), S(0));
  const S dt = S(1e-3);
  S checksum = S(0);
  const long count = allocations_during([&] {
    for (int k = 0; k < 100000; ++k) {
      const S t = S(k) * dt;
      const auto out = loop.update(t, state);
      const Wrench<S> applied = drive.achievable_wrench(out.command);
      state = rk4_step([&](S, const DynamicState<S>& s) { return model.derivative(s, applied); }, t,
                       state, dt);
      const auto kin = kinematic.update(t, pose);
      pose = rk4_step(
          [&](S, const Pose<S>& p) { return KinematicModel<S>{}.derivative(p, kin.command); }, t,
          pose, dt);
      checksum += out.command.sum() + kin.command.sum();
    }
    DynamicState<S> bad = state;
    bad[0] = std::numeric_limits<S>::quiet_NaN();
    checksum += loop.update(S(100), bad).command.sum();
  });
  CHECK(count == 0);
  CHECK(std::isfinite(checksum));
  CHECK(loop.switch_count() >= 1);  // the loop really ran through the parking manoeuvre
}

TEMPLATE_TEST_CASE("every controller's compute and loop update allocate nothing", "[allocation]",
                   float, double) {
  // Every controller of the contract list (tests/controller_list.hpp), over states that take
  // both laws, the singular set and a safety stop.
  using S = TestType;
  int covered = 0;
  contract::for_each_controller<S>([&](auto entry) {
    using C = typename decltype(entry)::Controller;
    const C controller;
    ControlLoopParams<S> lp;
    lp.stop_at_goal = true;
    lp.safety = SafetyGuard<S>{};
    ControlLoop<C> loop(typename C::Params{}, lp);
    S checksum = S(0);
    const long count = allocations_during([&] {
      for (int k = 0; k < 20000; ++k) {
        DynamicState<S> s;
        const S a = S(k % 200) * S(0.05) - S(5);
        s << a, S(k % 7) - S(3), S(k % 13) * S(0.5) - S(3), S(k % 5) * S(0.1), S(0);
        if (k % 50 == 0) s.template head<3>().setZero();  // the goal and D∞
        if (k % 50 == 1) s << S(0), S(0.3), S(0), S(0), S(0);
        const auto state = contract::state_for<C>(s);
        checksum += controller(state).sum() + controller.stop(state).sum();
        checksum += loop.update(S(k) * S(0.01), state).command.sum();
        if (k % 1000 == 999) loop.reset();
      }
    });
    INFO(entry.name);
    CHECK(count == 0);
    CHECK(std::isfinite(checksum));
    ++covered;
  });
  CHECK(covered == contract::kControllerCount);
}

TEMPLATE_TEST_CASE("control and RK4 step paths allocate nothing", "[allocation]", float, double) {
  using S = TestType;
  const DynamicModel<S> model;
  const DynamicController<S> dynamic;
  VelocityTrackingParams<S> tracking;
  tracking.limits = WrenchLimits<S>{};
  const TrackedKinematicController<S> tracked(tracking);
  const KinematicController<S> kinematic;
  DynamicState<S> a, b;
  a << S(0), S(2), S(0), S(0), S(0);
  b = a;
  Pose<S> pose(S(0), S(2), S(0));
  const S dt = S(1e-3);
  S checksum = S(0);
  const long count = allocations_during([&] {
    for (int k = 0; k < 100000; ++k) {
      const S t = S(k) * dt;
      a = closed_loop_step(model, dynamic, a, t, dt).next;
      b = closed_loop_step(model, tracked, b, t, dt).next;
      pose = closed_loop_step(KinematicModel<S>{}, kinematic, pose, t, dt).next;
      checksum += dynamic(a).sum() + tracked(b).sum() + kinematic(pose).sum();
    }
  });
  CHECK(count == 0);
  CHECK(std::isfinite(checksum));
  CHECK(a.norm() < S(0.1));  // the loop really ran: 100 s of parking
}
