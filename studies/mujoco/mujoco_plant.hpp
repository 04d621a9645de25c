// The studies' MuJoCo plant: a differential-drive robot (diff_drive.xml, or any MJCF with the
// same names) stepped by MuJoCo, read and driven as a controller on a real base is: the chassis
// pose and body-frame (v, omega) from MuJoCo's state, (F, N) mapped to wheel torques by the
// library's DifferentialDrive, each wheel's motor limiting its own torque. Needs libmujoco-dev
// (MuJoCo's C API); the library does not.
#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "core/plant.hpp"
#include "core/robot.hpp"
#include "unicycle_control/differential_drive.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/identification.hpp"
#include "unicycle_control/state.hpp"

namespace studies::mujoco {

namespace uc = unicycle_control;

/// The robot's model, loaded once and shared read-only by every run's data.
class Model {
 public:
  /// Loads @p path; the names it needs: body "chassis" (a free joint), hinge joints "left" and
  /// "right" (axis +y: positive turns roll forwards), geoms "left_tyre" (cylinder: its radius
  /// is the wheel's), motors "left_motor" and "right_motor" (their ctrlrange the torque limit).
  explicit Model(const std::string& path) {
    char error[1000] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (model_ == nullptr) throw std::runtime_error("MuJoCo: cannot load " + path + ": " + error);
    const auto id = [&](int type, const char* name) {
      const int i = mj_name2id(model_, type, name);
      if (i < 0) throw std::runtime_error("MuJoCo: " + path + " has no " + name);
      return i;
    };
    chassis_ = id(mjOBJ_BODY, "chassis");
    base_qpos_ = model_->jnt_qposadr[model_->body_jntadr[chassis_]];
    base_dof_ = model_->jnt_dofadr[model_->body_jntadr[chassis_]];
    left_dof_ = model_->jnt_dofadr[id(mjOBJ_JOINT, "left")];
    right_dof_ = model_->jnt_dofadr[id(mjOBJ_JOINT, "right")];
    left_motor_ = id(mjOBJ_ACTUATOR, "left_motor");
    right_motor_ = id(mjOBJ_ACTUATOR, "right_motor");
    const int left_wheel = model_->jnt_bodyid[id(mjOBJ_JOINT, "left")];
    const int right_wheel = model_->jnt_bodyid[id(mjOBJ_JOINT, "right")];
    uc::DifferentialDriveParamsd d;
    d.wheel_radius = model_->geom_size[3 * id(mjOBJ_GEOM, "left_tyre")];
    d.track_width =
        std::abs(model_->body_pos[3 * left_wheel + 1] - model_->body_pos[3 * right_wheel + 1]);
    d.max_wheel_torque = model_->actuator_ctrlrange[2 * left_motor_ + 1];
    d.mode = uc::LimitMode::kClamp;  // each motor limits its own torque
    drive_ = uc::DifferentialDrived(d);
    axle_height_ = d.wheel_radius;
  }
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  ~Model() { mj_deleteModel(model_); }

  const mjModel* get() const { return model_; }
  const uc::DifferentialDrived& drive() const { return drive_; }
  /// The largest |F| and |N| the wheels can give: 2 tau / r and tau b / r.
  double max_force() const {
    return 2 * drive_.params().max_wheel_torque / drive_.params().wheel_radius;
  }
  double max_torque() const {
    return drive_.params().max_wheel_torque * drive_.params().track_width /
           drive_.params().wheel_radius;
  }
  /// The total mass of the robot's bodies, as a CAD model gives it (the wheels' spin inertia,
  /// which a rolling robot adds, not counted).
  double mass() const { return model_->body_subtreemass[chassis_]; }

  int chassis() const { return chassis_; }
  int base_qpos() const { return base_qpos_; }
  int base_dof() const { return base_dof_; }
  int left_dof() const { return left_dof_; }
  int right_dof() const { return right_dof_; }
  int left_motor() const { return left_motor_; }
  int right_motor() const { return right_motor_; }
  double axle_height() const { return axle_height_; }

 private:
  mjModel* model_ = nullptr;
  uc::DifferentialDrived drive_;
  int chassis_ = 0, base_qpos_ = 0, base_dof_ = 0, left_dof_ = 0, right_dof_ = 0;
  int left_motor_ = 0, right_motor_ = 0;
  double axle_height_ = 0.1;
};

/// One run's robot: its own mjData on the shared model.
class Plant : public ExternalPlant {
 public:
  explicit Plant(const Model& model) : model_(model), data_(mj_makeData(model.get())) {}
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;
  ~Plant() override { mj_deleteData(data_); }

  void reset(const uc::Posed& start) override {
    const mjModel* m = model_.get();
    mj_resetData(m, data_);
    double* q = data_->qpos + model_.base_qpos();
    q[0] = start[0];
    q[1] = start[1];
    q[2] = model_.axle_height();
    q[3] = std::cos(start[2] / 2);  // (w, x, y, z): a turn about the vertical
    q[4] = 0;
    q[5] = 0;
    q[6] = std::sin(start[2] / 2);
    mj_forward(m, data_);
    theta_ = start[2];
    slip_ = 0;
    steps_ = 0;
    saturated_ = 0;
  }

  uc::DynamicStated state() const override {
    const double* q = data_->qpos + model_.base_qpos();
    const double* dq = data_->qvel + model_.base_dof();
    // Free joint: qvel's linear part in the world frame, its angular part in the body's.
    const double yaw = heading();
    const double v = dq[0] * std::cos(yaw) + dq[1] * std::sin(yaw);
    return uc::DynamicStated(q[0], q[1], theta_ + uc::wrap_angle(yaw - theta_), v, dq[5]);
  }

  uc::Wrenchd step(const uc::Wrenchd& command, double duration) override {
    const mjModel* m = model_.get();
    const uc::WheelTorquesd wanted = model_.drive().wheel_torques(command);
    const uc::WheelTorquesd torques = model_.drive().limit_torques(wanted);
    ++steps_;
    if ((wanted - torques).cwiseAbs().maxCoeff() > 1e-12) ++saturated_;
    data_->ctrl[model_.left_motor()] = torques[uc::wheel_index::kLeft];
    data_->ctrl[model_.right_motor()] = torques[uc::wheel_index::kRight];
    const long n = std::max(1L, std::lround(duration / m->opt.timestep));
    for (long i = 0; i < n; ++i) {
      mj_step(m, data_);
      record_slip();
    }
    const double yaw = heading();
    theta_ += uc::wrap_angle(yaw - theta_);
    return model_.drive().wrench(torques);
  }

  double max_slip() const override { return slip_; }
  double saturated_share() const override {
    return steps_ > 0 ? static_cast<double>(saturated_) / static_cast<double>(steps_) : 0;
  }

 private:
  double heading() const {
    const double* q = data_->qpos + model_.base_qpos();
    return std::atan2(2 * (q[3] * q[6] + q[4] * q[5]), 1 - 2 * (q[5] * q[5] + q[6] * q[6]));
  }
  // Each wheel's slip: its centre's speed along the heading less r times its spin.
  void record_slip() {
    const uc::DynamicStated s = state();
    const double r = model_.drive().params().wheel_radius;
    const double half = model_.drive().params().track_width / 2;
    const double v = s[uc::state_index::kV], w = s[uc::state_index::kOmega];
    const double left = std::abs(v - w * half - r * data_->qvel[model_.left_dof()]);
    const double right = std::abs(v + w * half - r * data_->qvel[model_.right_dof()]);
    slip_ = std::max(slip_, std::max(left, right));
  }

  const Model& model_;
  mjData* data_;
  double theta_ = 0;  // the continuous heading
  double slip_ = 0;
  long steps_ = 0, saturated_ = 0;
};

class Factory : public PlantFactory {
 public:
  explicit Factory(const std::string& path) : model_(std::make_shared<Model>(path)), path_(path) {}
  std::unique_ptr<ExternalPlant> make() const override { return std::make_unique<Plant>(*model_); }
  std::string name() const override { return "mujoco:" + path_; }
  const Model& model() const { return *model_; }

 private:
  std::shared_ptr<Model> model_;
  std::string path_;
};

/// An excitation run as a user would make it on the robot: every 0.5 s a new target speed and
/// turn rate (seeded, within half the caps), tracked by a proportional law on the measured
/// speeds (F = m0 b (v* - v), N = I0 b (w* - w), b = 5 /s, within the wheels' limits), for
/// @p duration at the control @p period; the record identify_dynamics() takes.
inline uc::ExcitationRecordd excite(const Model& model, double speed_cap, double turn_cap,
                                    double duration, double period, unsigned seed) {
  Plant plant(model);
  plant.reset(uc::Posed::Zero());
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto n = static_cast<long>(std::lround(duration / period));
  uc::ExcitationRecordd r;
  r.time.resize(n);
  r.force.resize(n);
  r.torque.resize(n);
  r.speed.resize(n);
  r.turn_rate.resize(n);
  double target_v = 0, target_w = 0;
  const long every = std::max(1L, std::lround(0.5 / period));
  for (long k = 0; k < n; ++k) {
    if (k % every == 0) {
      target_v = 0.5 * speed_cap * unit(gen);
      target_w = 0.5 * turn_cap * unit(gen);
    }
    const uc::DynamicStated s = plant.state();
    // A rough guess of m and I (the chassis' mass, a 0.5 m radius of gyration): only the
    // excitation's gain, not the answer.
    const double m0 = model.mass(), i0 = 0.25 * model.mass();
    const uc::Wrenchd wanted(m0 * 5 * (target_v - s[uc::state_index::kV]),
                             i0 * 5 * (target_w - s[uc::state_index::kOmega]));
    const uc::Wrenchd applied = plant.step(wanted, period);
    r.time[k] = static_cast<double>(k) * period;
    r.force[k] = applied[uc::input_index::kLinear];
    r.torque[k] = applied[uc::input_index::kAngular];
    r.speed[k] = s[uc::state_index::kV];
    r.turn_rate[k] = s[uc::state_index::kOmega];
  }
  return r;
}

/// The MJCF file of a study's --plant value: "" for "model" (the library's dynamic unicycle),
/// @p default_file for "mujoco", FILE for "mujoco:FILE".
/// @throws std::invalid_argument for anything else
inline std::string plant_file(const std::string& plant, const std::string& default_file) {
  if (plant == "model") return "";
  if (plant == "mujoco") return default_file;
  if (plant.rfind("mujoco:", 0) == 0 && plant.size() > 7) return plant.substr(7);
  throw std::invalid_argument("--plant: model, mujoco or mujoco:FILE.xml, got " + plant);
}

/// What a study needs of the robot in @p file, as a user would find it: the F, N limits from the
/// wheels' torque limits (unless @p keep_limits), m and I identified by identify_dynamics() from
/// a 30 s excite() run at speeds within @p speed_cap, @p turn_cap (unless @p keep_mass,
/// @p keep_inertia), set in @p robot and printed. Returns the plant factory for its runs.
inline std::shared_ptr<Factory> configure(const std::string& file, studies::Robot& robot,
                                          bool keep_limits, bool keep_mass, bool keep_inertia,
                                          double speed_cap, double turn_cap) {
  auto factory = std::make_shared<Factory>(file);
  const Model& model = factory->model();
  if (!keep_limits) {
    robot.limit_a = model.max_force();
    robot.limit_b = model.max_torque();
  }
  if (!keep_mass || !keep_inertia) {
    const uc::DynamicsFitd fit =
        uc::identify_dynamics(excite(model, speed_cap, turn_cap, 30, 1 / robot.rate, 1));
    if (!keep_mass) robot.mass = fit.linear.inertia;
    if (!keep_inertia) robot.inertia = fit.angular.inertia;
    std::printf(
        "identified on %s: m %.4g kg (drag %.3g N s/m, Coulomb %.3g N, residual %.2g m/s), "
        "I %.4g kg m^2 (drag %.3g N m s/rad, Coulomb %.3g N m, residual %.2g rad/s)\n",
        file.c_str(), fit.linear.inertia, fit.linear.drag, fit.linear.coulomb, fit.linear.residual,
        fit.angular.inertia, fit.angular.drag, fit.angular.coulomb, fit.angular.residual);
  }
  return factory;
}

}  // namespace studies::mujoco
