// Enums, the exception, and every parameter struct, with the C++ field names and defaults.
#include "bindings.hpp"

#include <unicycle_control/unicycle_control.hpp>

namespace unicycle_control::python {

void bind_parameters(py::module_& m) {
  // InvalidParameter is a ValueError whose message is the C++ one; `field` names the field.
  static py::exception<InvalidParameter> invalid(m, "InvalidParameter", PyExc_ValueError);
  invalid.doc() =
      "A parameter out of its range (a ValueError). str(e) is the C++ message, e.field the "
      "field as C++ names it ('Struct::field'), e.path where it is in the arguments, in Python "
      "('PracticalDynamicParams.kinematic.invariant.k1'; 'Struct.field' where the field was not "
      "found in them).";
  // pybind11 takes a translator of exactly this by-value signature.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidParameter& e) {
      py::object error = py::handle(invalid.ptr())(e.what());
      error.attr("field") = e.field();
      const auto* at = dynamic_cast<const InvalidParameterAt*>(&e);
      std::string path = at ? at->path() : e.field();
      if (!at && path.find("::") != std::string::npos) path.replace(path.find("::"), 2, ".");
      error.attr("path") = path;
      PyErr_SetObject(invalid.ptr(), error.ptr());
    }
  });

  py::enum_<Law>(m, "Law", "The law of the switched controller that is acting.", py::arithmetic())
      .value("SINGULARITY", Law::kSingularity,
             "laws (7) and (9) (or the escape law): |eta| >= eta_bar")
      .value("INVARIANT", Law::kInvariant, "laws (6) and (8): |eta| < eta_bar");
  py::enum_<LoopStatus>(m, "LoopStatus", "What a ControlLoop update did.", py::arithmetic())
      .value("RUNNING", LoopStatus::kRunning, "a law's command is out")
      .value("GOAL_REACHED", LoopStatus::kGoalReached,
             "within tolerance now (or stopped there, with stop_at_goal)")
      .value("INVALID_MEASUREMENT", LoopStatus::kInvalidMeasurement,
             "the measurement or time was not finite: command zero")
      .value("SAFETY_STOP", LoopStatus::kSafetyStop,
             "the safety guard tripped: the controller's stop() until reset()");
  py::enum_<GoalUpdate>(m, "GoalUpdate", "What ControlLoop.update_goal did with an estimate.",
                        py::arithmetic())
      .value("UPDATED", GoalUpdate::kUpdated, "taken within the jump bounds: the run goes on")
      .value("RESTARTED", GoalUpdate::kRestarted,
             "taken beyond a jump bound: the loop was reset as by set_goal")
      .value("STALE", GoalUpdate::kStale, "stamped before the last estimate taken: ignored")
      .value("REJECTED", GoalUpdate::kRejected, "not finite: ignored");
  py::enum_<LimitMode>(m, "LimitMode", "How a pair of inputs is brought within its bounds.")
      .value("CLAMP", LimitMode::kClamp, "each input clamped on its own (actuator saturation)")
      .value("PRESERVE_DIRECTION", LimitMode::kPreserveDirection,
             "both scaled by one factor: the direction (curvature) is kept");

  py::module_ table1 = m.def_submodule("table1", "The paper's Table 1 (DeVon & Bretl 2007).");
  table1.attr("MASS") = table1::kMass;
  table1.attr("INERTIA") = table1::kInertia;
  table1.attr("KINEMATIC_K1") = table1::kKinematicK1;
  table1.attr("KINEMATIC_K2") = table1::kKinematicK2;
  table1.attr("KINEMATIC_KS") = table1::kKinematicKs;
  table1.attr("KINEMATIC_KP") = table1::kKinematicKp;
  table1.attr("DYNAMIC_K1") = table1::kDynamicK1;
  table1.attr("DYNAMIC_K2") = table1::kDynamicK2;
  table1.attr("DYNAMIC_K3") = table1::kDynamicK3;
  table1.attr("DYNAMIC_KS1") = table1::kDynamicKs1;
  table1.attr("DYNAMIC_KS2") = table1::kDynamicKs2;
  table1.attr("DYNAMIC_KD") = table1::kDynamicKd;
  table1.attr("VELOCITY_FEEDBACK_GAIN") = table1::kVelocityFeedbackGain;

  using DMP = DynamicModelParamsd;
  py::class_<DMP> dmp(m, "DynamicModelParams",
                      "Mass and inertia of the dynamic unicycle (Table 1).");
  def_fields(dmp, field<DMP>("mass", &DMP::mass, "m [kg], > 0"),
             field<DMP>("inertia", &DMP::inertia, "I [kg m^2] about the vertical axis, > 0"));

  using KIG = KinematicInvariantGainsd;
  py::class_<KIG> kig(m, "KinematicInvariantGains", "Gains of the kinematic invariant law (6).");
  def_fields(kig, field<KIG>("k1", &KIG::k1, "k1 [1/s], > 0: decay rate of r = sqrt(x1^2 + x2^2)"),
             field<KIG>("k2", &KIG::k2, "k2 [1/s], > 0: decay rate of x3"));
  using KSG = KinematicSingularityGainsd;
  py::class_<KSG> ksg(m, "KinematicSingularityGains",
                      "Gains of the kinematic singularity law (7).");
  def_fields(ksg, field<KSG>("ks", &KSG::ks, "ks [1/s], > 0: growth rate of x1, x2"),
             field<KSG>("kp", &KSG::kp, "kp [x-units/s], > 0: constant push off D_inf"));
  using DIG = DynamicInvariantGainsd;
  py::class_<DIG> dig(m, "DynamicInvariantGains", "Gains of the dynamic invariant law (8).");
  def_fields(dig, field<DIG>("k1", &DIG::k1, "k1 [1/s^2], > 0: stiffness of x1, x2"),
             field<DIG>("k2", &DIG::k2, "k2 [1/s], > 0: damping of x1, x2 and x3"),
             field<DIG>("k3", &DIG::k3, "k3 [1/s^2], > 0: stiffness of x3"));
  using DSG = DynamicSingularityGainsd;
  py::class_<DSG> dsg(m, "DynamicSingularityGains", "Gains of the dynamic singularity law (9).");
  def_fields(dsg, field<DSG>("ks1", &DSG::ks1, "ks1 [1/s^2], > 0: position feedback"),
             field<DSG>("ks2", &DSG::ks2, "ks2 [1/s], > 0: rate feedback"),
             field<DSG>("kd", &DSG::kd, "kd [x-units/s^2], > 0: constant push off G_inf"));

  constexpr const char* kEtaBar = "switching threshold eta_bar [-], > 0";
  constexpr const char* kHysteresis =
      "hysteresis h [-], >= 0: the invariant law is left at |eta| >= eta_bar + h (where the "
      "previous law is known); 0 is the paper's switch";
  using KCP = KinematicControllerParamsd;
  py::class_<KCP> kcp(m, "KinematicControllerParams",
                      "Gains and switch of the kinematic controller (laws (6), (7)).");
  def_fields(kcp, field<KCP>("invariant", &KCP::invariant, "law (6)'s gains"),
             field<KCP>("singularity", &KCP::singularity, "law (7)'s gains"),
             field<KCP>("eta_bar", &KCP::eta_bar, kEtaBar),
             field<KCP>("eta_hysteresis", &KCP::eta_hysteresis, kHysteresis));
  using DCP = DynamicControllerParamsd;
  py::class_<DCP> dcp(m, "DynamicControllerParams",
                      "Gains, switch and model of the dynamic controller (laws (8), (9)).");
  def_fields(
      dcp, field<DCP>("invariant", &DCP::invariant, "law (8)'s gains"),
      field<DCP>("singularity", &DCP::singularity, "law (9)'s gains"),
      field<DCP>("eta_bar", &DCP::eta_bar, kEtaBar),
      field<DCP>("eta_hysteresis", &DCP::eta_hysteresis, kHysteresis),
      field<DCP>("model", &DCP::model, "the controller's m and I (may differ from the plant's)"));

  using WL = WrenchLimitsd;
  py::class_<WL> wl(m, "WrenchLimits", "Bounds on (F, N).");
  def_fields(wl, field<WL>("max_force", &WL::max_force, "|F| bound [N], > 0"),
             field<WL>("max_torque", &WL::max_torque, "|N| bound [N m], > 0"),
             field<WL>("mode", &WL::mode, "clamp each input, or keep the direction"));
  using VL = VelocityLimitsd;
  py::class_<VL> vl(m, "VelocityLimits", "Bounds on (v, omega).");
  def_fields(vl, field<VL>("max_speed", &VL::max_speed, "|v| bound [m/s], > 0"),
             field<VL>("max_turn_rate", &VL::max_turn_rate, "|omega| bound [rad/s], > 0"),
             field<VL>("mode", &VL::mode, "clamp each input, or keep the direction"));

  using VTP = VelocityTrackingParamsd;
  py::class_<VTP> vtp(m, "VelocityTrackingParams",
                      "The kinematic controller on the dynamic robot (Section IV-A): "
                      "F = kF (v_ref - v), N = kN (omega_ref - omega).");
  def_fields(vtp, field<VTP>("controller", &VTP::controller, "the tracked kinematic controller"),
             field<VTP>("force_gain", &VTP::force_gain, "kF [N s/m], > 0"),
             field<VTP>("torque_gain", &VTP::torque_gain, "kN [N m s/rad], > 0"),
             field<VTP>("limits", &VTP::limits,
                        "None: unconstrained; WrenchLimits: the 'constrained kinematic' run"));

  using FIG = FlooredInvariantGainsd;
  py::class_<FIG> fig(m, "FlooredInvariantGains", "Gains of law (6) with a noise floor.");
  def_fields(fig, field<FIG>("k1", &FIG::k1, "k1 [1/s], > 0: decay rate of r"),
             field<FIG>("k2", &FIG::k2, "k2 [1/s], > 0: decay rate of x3 (where r >> r_f)"),
             field<FIG>("noise_floor", &FIG::noise_floor,
                        "r_f [-], >= 0: the singular term is x3 / (r^2 + r_f^2); 0 is law (6)"),
             field<FIG>("floor_eta", &FIG::floor_eta,
                        "eta_f [-], > 0: inside the floor r is pushed out towards |x3| / eta_f, "
                        "so the goal is the only rest point"),
             field<FIG>("drive_first", &FIG::drive_first,
                        "where the rest of the way is mostly driving, x3 decays at "
                        "k1 (r^2 + r_f^2) / x2^2 instead of k2: the heading is held on the line "
                        "through the goal; False: k2 everywhere"),
             field<FIG>("turn_threshold", &FIG::turn_threshold,
                        "delta [rad], > 0: driving first, a heading more than delta from the "
                        "nearer line through the goal is turned to it on the spot first"),
             field<FIG>("line_eta", &FIG::line_eta,
                        "eta_l [-], > 0: the bound on |eta| at the heading turned to"));
  using EG = EscapeGainsd;
  py::class_<EG> eg(m, "EscapeGains", "Gains of the bounded escape law (the practical mode).");
  def_fields(
      eg, field<EG>("rate", &EG::rate, "k_e [1/s], > 0: rate of approach to the exit point"),
      field<EG>("eta_exit", &EG::eta_exit, "eta_e [-], > 0, < eta_bar: |eta| at the exit point"),
      field<EG>("max_heading_change", &EG::max_heading_change,
                "a_max [rad], > 0: the most the exit point turns the robot"),
      field<EG>("turn_length", &EG::turn_length,
                "L [m], >= 0: turn on the spot to the line through the goal first where that "
                "costs less than the exit (a metre costs 1/L rad); 0: never"));
  using PKP = PracticalKinematicParamsd;
  py::class_<PKP> pkp(m, "PracticalKinematicParams",
                      "The practical kinematic controller (defaults: tune_practical() for |v| <= 1 "
                      "m/s, |omega| <= 2 rad/s at 100 Hz).");
  def_fields(pkp, field<PKP>("invariant", &PKP::invariant, "law (6) with a noise floor"),
             field<PKP>("singularity", &PKP::singularity, "the escape law's gains"),
             field<PKP>("eta_bar", &PKP::eta_bar, "eta_bar [-], > singularity.eta_exit"),
             field<PKP>("eta_hysteresis", &PKP::eta_hysteresis,
                        "h [-], >= 0: law (6) is left at |eta| >= eta_bar + h"),
             field<PKP>("max_speed", &PKP::max_speed, "|v| bound [m/s], > 0"),
             field<PKP>("max_turn_rate", &PKP::max_turn_rate, "|omega| bound [rad/s], > 0"));
  using PDP = PracticalDynamicParamsd;
  py::class_<PDP> pdp(m, "PracticalDynamicParams",
                      "The practical kinematic command tracked in force and torque.");
  def_fields(
      pdp, field<PDP>("kinematic", &PDP::kinematic, "the reference's gains, switch and bounds"),
      field<PDP>("model", &PDP::model, "the controller's m [kg] and I [kg m^2]"),
      field<PDP>("speed_bandwidth", &PDP::speed_bandwidth, "b_v [1/s], > 0: F = m b_v (v_ref - v)"),
      field<PDP>("turn_bandwidth", &PDP::turn_bandwidth,
                 "b_w [1/s], > 0: N = I b_w (omega_ref - omega)"),
      field<PDP>("max_force", &PDP::max_force, "|F| bound [N], > 0 (clamped)"),
      field<PDP>("max_torque", &PDP::max_torque, "|N| bound [N m], > 0 (clamped)"),
      field<PDP>("braking_fraction", &PDP::braking_fraction,
                 "beta [-], in (0, 1]: references low enough to stop with beta |F|/m, "
                 "beta |N|/I"),
      field<PDP>("outward_fraction", &PDP::outward_fraction,
                 "epsilon [-], in (0, 1]: moving away, references low enough to stop within "
                 "epsilon max(d, 1 m)"),
      field<PDP>("disturbance_bandwidth", &PDP::disturbance_bandwidth,
                 "b_d [1/s], >= 0: the disturbance observer, F - m dv/dt low-passed at b_d and "
                 "fed forward (a ControlLoop keeps the estimate); 0: off"));

  using GT = GoalToleranced;
  py::class_<GT> gt(m, "GoalTolerance", "When the goal counts as reached (all bounds at once).");
  def_fields(gt, field<GT>("position", &GT::position, "distance to the goal [m], > 0"),
             field<GT>("heading", &GT::heading, "|theta - theta_goal| wrapped [rad], > 0"),
             field<GT>("speed", &GT::speed, "|v| [m/s], > 0 (dynamic state only)"),
             field<GT>("turn_rate", &GT::turn_rate, "|omega| [rad/s], > 0 (dynamic state only)"),
             field<GT>("lateral", &GT::lateral,
                       "|y| in the goal's frame [m], > 0; inf (default): no bound of its own"));
  using SG = SafetyGuardd;
  py::class_<SG> sg(m, "SafetyGuard", "Bounds past which a ControlLoop stops the robot.");
  def_fields(sg,
             field<SG>("max_distance_ratio", &SG::max_distance_ratio,
                       "distance to the goal over max(start distance, 1 m) [-], >= 1"),
             field<SG>("max_heading_change", &SG::max_heading_change,
                       "|theta - theta at the start| [rad], > 0, counted continuously"));
  using CLP = ControlLoopParamsd;
  py::class_<CLP> clp(m, "ControlLoopParams", "Goal tolerance and stopping of a ControlLoop.");
  def_fields(clp, field<CLP>("tolerance", &CLP::tolerance, "when the goal counts as reached"),
             field<CLP>("stop_at_goal", &CLP::stop_at_goal,
                        "command the controller's stop() once the goal is reached"),
             field<CLP>("settle_updates", &CLP::settle_updates,
                        "the goal counts once the latest measurement and the mean of the last "
                        "settle_updates are within tolerance, 1..64"),
             field<CLP>("safety", &CLP::safety, "None (off) or the safety guard's bounds"),
             field<CLP>("goal_jump_distance", &CLP::goal_jump_distance,
                        "an update_goal moving the goal further [m] restarts the loop; inf: never"),
             field<CLP>("goal_jump_heading", &CLP::goal_jump_heading,
                        "the same for the goal's heading [rad]; inf: never"));

  using SO = SimulationOptionsd;
  py::class_<SO> so(m, "SimulationOptions", "Step and duration of simulate().");
  def_fields(so, field<SO>("dt", &SO::dt, "RK4 step [s], > 0"),
             field<SO>("duration", &SO::duration, "simulated time [s], > 0"));
  using SSO = SampledSimulationOptionsd;
  py::class_<SSO> sso(m, "SampledSimulationOptions", "Periods and duration of simulate_sampled().");
  def_fields(
      sso, field<SSO>("control_period", &SSO::control_period, "controller update period [s], > 0"),
      field<SSO>("physics_dt", &SSO::physics_dt,
                 "RK4 step of the model [s], > 0, <= control_period"),
      field<SSO>("duration", &SSO::duration, "simulated time [s], > 0"));

  using DDP = DifferentialDriveParamsd;
  py::class_<DDP> ddp(m, "DifferentialDriveParams", "Geometry and limits of a differential drive.");
  def_fields(
      ddp, field<DDP>("wheel_radius", &DDP::wheel_radius, "r [m], > 0"),
      field<DDP>("track_width", &DDP::track_width, "b [m], distance between the wheels, > 0"),
      field<DDP>("max_wheel_speed", &DDP::max_wheel_speed, "|wheel speed| bound [rad/s], > 0"),
      field<DDP>("max_wheel_torque", &DDP::max_wheel_torque, "|wheel torque| bound [N m], > 0"),
      field<DDP>("mode", &DDP::mode, "how both limits are applied"));

  using KR = KinematicRobotd;
  py::class_<KR> kr(m, "KinematicRobot", "What tune_practical() needs of a velocity-driven robot.");
  def_fields(
      kr, field<KR>("max_speed", &KR::max_speed, "|v| bound [m/s], > 0"),
      field<KR>("max_turn_rate", &KR::max_turn_rate, "|omega| bound [rad/s], > 0"),
      field<KR>("control_period", &KR::control_period, "T [s], > 0"),
      field<KR>("position_noise", &KR::position_noise,
                "sigma of the measured x and y [m], >= 0: raises the noise floor"),
      field<KR>("min_rate", &KR::min_rate, "the slowest rate k1 at least [1/s], > 0 (docking: 2)"));
  using DR = DynamicRobotd;
  py::class_<DR> dr(m, "DynamicRobot", "What tune_practical() needs of a force-driven robot.");
  def_fields(dr, field<DR>("model", &DR::model, "m [kg], I [kg m^2]"),
             field<DR>("max_force", &DR::max_force, "|F| bound [N], > 0"),
             field<DR>("max_torque", &DR::max_torque, "|N| bound [N m], > 0"),
             field<DR>("max_speed", &DR::max_speed, "|v| to keep to [m/s], > 0"),
             field<DR>("max_turn_rate", &DR::max_turn_rate, "|omega| to keep to [rad/s], > 0"),
             field<DR>("control_period", &DR::control_period, "T [s], > 0"),
             field<DR>("position_noise", &DR::position_noise,
                       "sigma of the measured x and y [m], >= 0: raises the noise floor"),
             field<DR>("min_rate", &DR::min_rate,
                       "the reference's slowest rate k1 at least [1/s], > 0 (docking: 2)"));
}

}  // namespace unicycle_control::python
