// The refusal path of the library built without exceptions (UNICYCLE_CONTROL_NO_EXCEPTIONS=1;
// the compiler's exceptions stay on here so that a test's handler can leave by throwing): the
// handler is given the three parts InvalidParameter would carry; with none installed the
// default prints InvalidParameter's message on stderr and aborts (run in a forked child).
// tests/no_exceptions/check.py runs the same built with -fno-exceptions, outside Catch2.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <string>

#include "unicycle_control/error.hpp"
#include "unicycle_control/kinematic_controller.hpp"

using namespace unicycle_control;

namespace {

struct Refused {
  std::string field, value, requirement;
};

void throw_refused(const char* field, const char* value, const char* requirement) {
  throw Refused{field, value, requirement};
}

// A handler that breaks its contract (it must not return).
void return_anyway(const char* /*field*/, const char* /*value*/, const char* /*requirement*/) {}

// The way a child forked to run @p body ended: its wait status.
template <typename Body>
int status_of_child(Body body) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {                 // never returns to Catch2: _exit(0) says body came back
    std::signal(SIGABRT, SIG_DFL);  // not Catch2's handler, which would report a failure too
    body();
    _exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  return status;
}

KinematicControllerParamsd negative_k1() {
  KinematicControllerParamsd p;
  p.invariant.k1 = -1.5;
  return p;
}

}  // namespace

static_assert(UNICYCLE_CONTROL_NO_EXCEPTIONS, "this unit tests the build without exceptions");

TEST_CASE("without exceptions a refusal reaches the handler as field value and requirement",
          "[no-exceptions]") {
  const InvalidParameterHandler previous = set_invalid_parameter_handler(&throw_refused);
  CHECK(previous == nullptr);  // the default until one is set
  try {
    const KinematicControllerd controller(negative_k1());
    FAIL("no refusal");
  } catch (const Refused& refused) {
    CHECK(refused.field == "KinematicInvariantGains::k1");
    CHECK(refused.value == "-1.5");
    CHECK(refused.requirement == "must be finite and > 0");
  }
  CHECK(set_invalid_parameter_handler(previous) == &throw_refused);
}

TEST_CASE("without exceptions the default handler prints the message and aborts",
          "[no-exceptions]") {
  int pipe_fds[2];
  REQUIRE(pipe(pipe_fds) == 0);
  const int status = status_of_child([&pipe_fds] {
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    set_invalid_parameter_handler(nullptr);
    const KinematicControllerd controller(negative_k1());
  });
  close(pipe_fds[1]);
  std::string written;
  char buffer[256];
  ssize_t n = 0;
  while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0) {
    written.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGABRT);
  CHECK(
      written ==
      "unicycle_control: KinematicInvariantGains::k1 = -1.5 is invalid (must be finite and > 0)\n");
}

TEST_CASE("without exceptions a handler that returns is followed by an abort", "[no-exceptions]") {
  // The object being built has no valid state to go on with (run in a forked child).
  const int status = status_of_child([] {
    set_invalid_parameter_handler(&return_anyway);
    const KinematicControllerd controller(negative_k1());
  });
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGABRT);
}
