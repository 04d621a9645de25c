// Nav2's docking server (opennav_docking) written again from navigation2 at commit
// a3a97043ee93d92fe8d70ec56d183933169beb1c (2026-08-21):
//   nav2_docking/opennav_docking/src/docking_server.cpp   dockRobot: initial perception, the
//        approach loop (approachDock: the refined pose each cycle, projected 0.25 m past the
//        dock, backward docking, the docked check, its timeout), retries (resetApproach to the
//        staging pose, max_retries)
//   nav2_docking/opennav_docking/src/controller.cpp       the graceful law's docking parameters
//   nav2_docking/opennav_docking/src/simple_charging_dock.cpp  isDocked (docking_threshold),
//        getStagingPose (staging_x_offset), getRefinedPose (detection timeout, the pose filter)
//   nav2_docking/opennav_docking/src/pose_filter.cpp      the detection's low-pass filter
//   nav2_docking/opennav_docking/src/parameter_handler.cpp  the server's defaults
//   nav2_graceful_controller/src/smooth_control_law.cpp   the law, backwards too (graceful.hpp)
// A baseline of the docking study, not part of the library's API. Left out: navigating to the
// staging pose (the study's starts are staging poses; navigate_to_staging_pose is the caller's),
// rotate_to_dock (off by default), collision checking (no obstacles), charging (a non-charging
// dock: waitForCharge returns at once), and the detection's frame offsets (the study's
// perception reports the dock's pose itself: external_detection_translation 0).
#pragma once

#include <algorithm>
#include <cmath>

#include "graceful.hpp"
#include "loop_output.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/state.hpp"

namespace baselines {

/// The defaults of the docking server, its controller and the simple charging dock.
struct OpennavDockingParams {
  // parameter_handler.cpp
  double initial_perception_timeout = 5.0;  // [s]
  double dock_approach_timeout = 30.0;      // [s]
  double undock_linear_tolerance = 0.05;    // [m] (resetApproach's staging check)
  double undock_angular_tolerance = 0.05;   // [rad]
  int max_retries = 3;
  // controller.cpp: the graceful law's docking parameters
  double k_phi = 3.0;
  double k_delta = 2.0;
  double beta = 0.4;
  double lambda = 2.0;
  double v_linear_min = 0.1;      // [m/s]
  double v_linear_max = 0.25;     // [m/s]
  double v_angular_max = 0.75;    // [rad/s]
  double slowdown_radius = 0.25;  // [m]
  double deceleration_max = 2.5;  // [m/s^2]
  // simple_charging_dock.cpp
  double docking_threshold = 0.05;          // [m]: isDocked without stall detection
  double staging_x_offset = -0.7;           // [m]
  double staging_yaw_offset = 0.0;          // [rad]
  double filter_coef = 0.1;                 // the pose filter's
  double external_detection_timeout = 1.0;  // [s]
  // docking_server.cpp, approachDock: hard-coded
  double backward_projection = 0.25;  // [m] past the dock
  bool dock_backwards = false;        // dock_direction "forward" (the dock plugin's default)

  /// The graceful law with these parameters (SmoothControlLaw's constructor in controller.cpp).
  GracefulParams law() const {
    GracefulParams p;
    p.k_phi = k_phi;
    p.k_delta = k_delta;
    p.beta = beta;
    p.lambda = lambda;
    p.v_linear_min = v_linear_min;
    p.v_linear_max = v_linear_max;
    p.v_angular_max = v_angular_max;
    p.slowdown_radius = slowdown_radius;
    p.deceleration_max = deceleration_max;
    return p;
  }
};

/// PoseFilter: a first-order low-pass of the detected pose (position by coef, orientation by a
/// slerp of coef, which for a yaw is the shortest way round), restarted when the measurement is
/// more than the timeout newer than the filtered pose.
class OpennavPoseFilter {
 public:
  OpennavPoseFilter(double coef, double timeout) : coef_(coef), timeout_(timeout) {}
  uc::Posed update(const uc::Posed& measured, double stamp) {
    if (coef_ <= 0.0) return measured;
    if (!started_ || stamp - stamp_ > timeout_) {
      pose_ = measured;
    } else {
      pose_[0] = (1 - coef_) * pose_[0] + coef_ * measured[0];
      pose_[1] = (1 - coef_) * pose_[1] + coef_ * measured[1];
      pose_[2] = uc::wrap_angle(pose_[2] + coef_ * uc::wrap_angle(measured[2] - pose_[2]));
    }
    started_ = true;
    stamp_ = stamp;
    return pose_;
  }

 private:
  double coef_, timeout_;
  bool started_ = false;
  double stamp_ = 0;
  uc::Posed pose_ = uc::Posed::Zero();
};

/// Why an opennav_docking run ended without docking (DockRobot's error codes).
enum class OpennavFailure { kNone, kFailedToDetectDock, kFailedToControl };

/// DockingServer::dockRobot as a control loop on the pose: the latest detection (pose, stamp) is
/// given with perceive(); update() is one cycle of the server's loop at controller_frequency.
class OpennavDockingLoop {
 public:
  using State = uc::Posed;
  using Input = uc::Velocityd;
  using Output = LoopOutput<Input>;

  /// @param dock the dock's pose in the dock database (the staging pose is computed from it)
  OpennavDockingLoop(const OpennavDockingParams& params, const uc::Posed& dock)
      : params_(params),
        law_(params.law()),
        filter_(params.filter_coef, params.external_detection_timeout) {
    // SimpleChargingDock::getStagingPose
    const double yaw = dock[2];
    staging_ = uc::Posed(dock[0] + std::cos(yaw) * params_.staging_x_offset,
                         dock[1] + std::sin(yaw) * params_.staging_x_offset,
                         yaw + params_.staging_yaw_offset);
  }

  /// The detector's latest message: the dock's pose in the fixed frame, made at @p stamp.
  void perceive(const uc::Posed& detected, double stamp) {
    detected_ = detected;
    detected_stamp_ = stamp;
    has_detection_ = true;
  }

  Output update(double t, const State& robot) {
    const Input zero = Input::Zero();
    switch (phase_) {
      case Phase::kInitialPerception:
        if (!started_) {
          started_ = true;
          phase_start_ = t;
        }
        if (refined_pose(t)) {  // doInitialPerception succeeded
          phase_ = Phase::kApproach;
          phase_start_ = t;
          return update(t, robot);
        }
        if (t - phase_start_ > params_.initial_perception_timeout) {
          return fail(OpennavFailure::kFailedToDetectDock);
        }
        return {zero, uc::Law::kInvariant, uc::LoopStatus::kRunning};
      case Phase::kApproach: {
        if (is_docked(robot)) {  // approachDock returns true; waitForCharge: not a charger
          phase_ = Phase::kDocked;
          return {zero, uc::Law::kInvariant, uc::LoopStatus::kGoalReached};
        }
        if (!refined_pose(t)) return retry(t, OpennavFailure::kFailedToDetectDock);
        // the target projected past the dock, in the robot's frame; turned when backwards
        const double yaw = dock_pose_[2];
        const uc::Posed projected(dock_pose_[0] + std::cos(yaw) * params_.backward_projection,
                                  dock_pose_[1] + std::sin(yaw) * params_.backward_projection, yaw);
        uc::Posed target = in_robot_frame(projected, robot);
        if (params_.dock_backwards) target[2] = uc::wrap_angle(target[2] + EIGEN_PI);
        const Input cmd =
            graceful_velocity(law_, target, uc::Posed::Zero(), params_.dock_backwards);
        if (t - phase_start_ > params_.dock_approach_timeout) {
          return retry(t, OpennavFailure::kFailedToControl);
        }
        return {cmd, uc::Law::kInvariant, uc::LoopStatus::kRunning};
      }
      case Phase::kReset: {  // resetApproach: getCommandToPose(staging, ..., !backward)
        const double dist = std::hypot(robot[0] - staging_[0], robot[1] - staging_[1]);
        const double yaw = uc::wrap_angle(staging_[2] - robot[2]);
        if (dist < params_.undock_linear_tolerance &&
            std::abs(yaw) < params_.undock_angular_tolerance) {
          phase_ = Phase::kApproach;  // "attempting docking again"
          phase_start_ = t;
          return update(t, robot);
        }
        if (t - phase_start_ > params_.dock_approach_timeout) {
          return fail(OpennavFailure::kFailedToControl);  // thrown outside the retry block
        }
        const Input cmd = graceful_velocity(law_, in_robot_frame(staging_, robot),
                                            uc::Posed::Zero(), !params_.dock_backwards);
        return {cmd, uc::Law::kInvariant, uc::LoopStatus::kRunning};
      }
      case Phase::kDocked:
        return {zero, uc::Law::kInvariant, uc::LoopStatus::kGoalReached};
      case Phase::kFailed:
        break;
    }
    return {zero, uc::Law::kInvariant, uc::LoopStatus::kSafetyStop};
  }

  bool docked() const { return phase_ == Phase::kDocked; }
  OpennavFailure failure() const { return failure_; }
  int retries() const { return retries_; }
  const OpennavDockingParams& params() const { return params_; }
  const uc::Posed& staging_pose() const { return staging_; }

 private:
  enum class Phase { kInitialPerception, kApproach, kReset, kDocked, kFailed };

  // SimpleChargingDock::getRefinedPose: the latest detection, if not too old, filtered.
  bool refined_pose(double t) {
    if (!has_detection_) return false;
    if (t - detected_stamp_ > params_.external_detection_timeout) return false;
    dock_pose_ = filter_.update(detected_, detected_stamp_);
    has_dock_pose_ = true;
    return true;
  }
  // SimpleChargingDock::isDocked (no stall detection): within docking_threshold of the dock pose
  bool is_docked(const State& robot) const {
    if (!has_dock_pose_) return false;
    return std::hypot(robot[0] - dock_pose_[0], robot[1] - dock_pose_[1]) <
           params_.docking_threshold;
  }
  static uc::Posed in_robot_frame(const uc::Posed& pose, const State& robot) {
    const double c = std::cos(robot[2]), s = std::sin(robot[2]);
    const double dx = pose[0] - robot[0], dy = pose[1] - robot[1];
    return {c * dx + s * dy, -s * dx + c * dy, uc::wrap_angle(pose[2] - robot[2])};
  }
  // A DockingException in the approach: retried from the staging pose up to max_retries.
  Output retry(double t, OpennavFailure why) {
    if (++retries_ > params_.max_retries) return fail(why);
    phase_ = Phase::kReset;
    phase_start_ = t;
    return {Input::Zero(), uc::Law::kInvariant, uc::LoopStatus::kRunning};
  }
  Output fail(OpennavFailure why) {
    phase_ = Phase::kFailed;
    failure_ = why;
    return {Input::Zero(), uc::Law::kInvariant, uc::LoopStatus::kSafetyStop};
  }

  OpennavDockingParams params_;
  GracefulParams law_;
  OpennavPoseFilter filter_;
  uc::Posed staging_;
  Phase phase_ = Phase::kInitialPerception;
  bool started_ = false;
  double phase_start_ = 0;
  bool has_detection_ = false;
  uc::Posed detected_ = uc::Posed::Zero();
  double detected_stamp_ = 0;
  bool has_dock_pose_ = false;
  uc::Posed dock_pose_ = uc::Posed::Zero();
  int retries_ = 0;
  OpennavFailure failure_ = OpennavFailure::kNone;
};

}  // namespace baselines
