// Explicit instantiation of every class template for float and double, so that every member
// compiles (members of class templates are otherwise only compiled when used).
#include "unicycle_control/unicycle_control.hpp"

namespace unicycle_control {

// S is a type used as a template argument, which cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define UNICYCLE_CONTROL_INSTANTIATE(S)                                             \
  template struct DynamicModelParams<S>;                                            \
  template class DynamicModel<S>;                                                   \
  template class KinematicModel<S>;                                                 \
  template struct HeadingTrig<S>;                                                   \
  template struct KinematicInvariantGains<S>;                                       \
  template struct KinematicSingularityGains<S>;                                     \
  template class KinematicInvariantLaw<S>;                                          \
  template class KinematicSingularityLaw<S>;                                        \
  template struct DynamicInvariantGains<S>;                                         \
  template struct DynamicSingularityGains<S>;                                       \
  template class DynamicInvariantLaw<S>;                                            \
  template class DynamicSingularityLaw<S>;                                          \
  template class SwitchedLaw<KinematicInvariantLaw<S>, KinematicSingularityLaw<S>>; \
  template class SwitchedLaw<DynamicInvariantLaw<S>, DynamicSingularityLaw<S>>;     \
  template struct KinematicControllerParams<S>;                                     \
  template class KinematicController<S>;                                            \
  template struct DynamicControllerParams<S>;                                       \
  template class DynamicController<S>;                                              \
  template struct WrenchLimits<S>;                                                  \
  template struct VelocityLimits<S>;                                                \
  template struct DifferentialDriveParams<S>;                                       \
  template class DifferentialDrive<S>;                                              \
  template class GoalFrame<S>;                                                      \
  template struct GoalTolerance<S>;                                                 \
  template struct ControlLoopParams<S>;                                             \
  template class ControlLoop<KinematicController<S>>;                               \
  template class ControlLoop<DynamicController<S>>;                                 \
  template class ControlLoop<TrackedKinematicController<S>>;                        \
  template class SwitchLog<S>;                                                      \
  template struct SampledSimulationOptions<S>;                                      \
  template struct VelocityFeedbackGains<S>;                                         \
  template struct VelocityTrackingParams<S>;                                        \
  template class TrackedKinematicController<S>;                                     \
  template struct SimulationOptions<S>;                                             \
  template struct Trajectory<DynamicState<S>, Wrench<S>>;                           \
  template struct Trajectory<Pose<S>, Velocity<S>>;                                 \
  template struct SafetyGuard<S>;                                                   \
  template struct FlooredInvariantGains<S>;                                         \
  template class FlooredInvariantLaw<S>;                                            \
  template struct EscapeGains<S>;                                                   \
  template class EscapeLaw<S>;                                                      \
  template struct PracticalKinematicParams<S>;                                      \
  template class PracticalKinematicController<S>;                                   \
  template struct PracticalDynamicParams<S>;                                        \
  template class PracticalDynamicController<S>;                                     \
  template class ControlLoop<PracticalKinematicController<S>>;                      \
  template class ControlLoop<PracticalDynamicController<S>>;                        \
  template struct KinematicRobot<S>;                                                \
  template struct DynamicRobot<S>;                                                  \
  template class GoalLatch<Pose<S>>;                                                \
  template class GoalLatch<DynamicState<S>>;                                        \
  template class HeadingUnwrapper<S>;                                               \
  template class SafetyMonitor<S>;                                                  \
  template class SafetyBrake<S>;

UNICYCLE_CONTROL_INSTANTIATE(float)
UNICYCLE_CONTROL_INSTANTIATE(double)

#undef UNICYCLE_CONTROL_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace unicycle_control
