// The position/force switching controller with virtual semi-active damping,
// eqs. (4)-(6), as a C++ LeafSystem. Its reference is
// systems/hybrid_controller.py's HybridController: the same ports, numeric
// parameters (ControllerParameters, ScheduleParameters), discrete state
// (ControllerState, with period > 0), periodic event and arithmetic, in the
// same order. With gain_schedule "estimate" the force branch's (k_p2, b_sem)
// come from the reference's own schedule (a Python function of the
// estimate), asked again only when an axis's estimate or the schedule's
// parameters change.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "drake/systems/framework/leaf_system.h"

namespace impedance {

inline const std::vector<std::string>& ControllerParameterFields() {
  static const std::vector<std::string> fields{
      "mass", "kp1_x", "kp1_y", "kp1_z", "kd_x", "kd_y", "kd_z", "kp2_x", "kp2_y", "kp2_z",
      "bf_x", "bf_y", "bf_z", "lam_x", "lam_y", "lam_z", "bv_max_x", "bv_max_y", "bv_max_z",
      "implicit_damping"};
  return fields;
}

inline const std::vector<std::string>& ScheduleParameterFields() {
  static const std::vector<std::string> fields{
      "damping_ratio", "target_bandwidth", "max_expected_stiffness", "schedule_period",
      "max_approach_speed_x", "max_approach_speed_y", "max_approach_speed_z",
      "max_contact_speed", "force_step_x", "force_step_y", "force_step_z"};
  return fields;
}

inline const std::vector<std::string>& ControllerStateFields() {
  static const std::vector<std::string> fields{
      "control_force_x", "control_force_y", "control_force_z", "mode",
      "velocity_command_x", "velocity_command_y", "velocity_command_z"};
  return fields;
}

// Eq. (4), motion branch, in its stable form:
// F_c = M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
inline double MotionControl(double mass, double kp1, double kd, double p, double v, double pd,
                            double vd, double ad) {
  return mass * ad - kp1 * (p - pd) - kd * (v - vd);
}

// Eq. (4)'s motion branch with its speed limited to v_max:
// v_ref = p'_d + (k_p1 / k_d) (p_d - p), clipped to F_c = -k_d (p' - sign(v_ref) v_max).
inline double GuardedMotionControl(double mass, double kp1, double kd, double p, double v,
                                   double pd, double vd, double ad, double v_max) {
  const double v_ref = vd + kp1 / kd * (pd - p);
  if (std::fabs(v_ref) <= v_max) return MotionControl(mass, kp1, kd, p, v, pd, vd, ad);
  return -kd * (v - std::copysign(v_max, v_ref));
}

// b_sem = b_f + b_v (eq. 5), b_v = min(lambda |p - p_fd|, b_v_max) (eq. 6);
// no p_fd (no estimate yet) means b_v_max.
inline double SemiActiveDamping(double bf, double lam, double bv_max, double p,
                                std::optional<double> pfd) {
  return bf + (pfd ? std::min(lam * std::fabs(p - *pfd), bv_max) : bv_max);
}

// Eq. (4), force branch: F_c = F_d + k_p2 (F_d - F) - b_sem p'.
inline double ForceControl(double fd, double force, double kp2, double b_sem, double v) {
  return fd + kp2 * (fd - force) - b_sem * v;
}

class HybridController final : public drake::systems::LeafSystem<double> {
 public:
  // (k_p2, b_sem) of one axis with gain_schedule "estimate": the
  // reference's axis_gains(schedule, mass, implicit, k, b, has, axis).
  using AxisGains = std::function<std::pair<double, double>(
      const std::vector<double>& schedule, double mass, bool implicit, double k, double b,
      double has, int axis)>;

  HybridController(const Eigen::VectorXd& gains, const Eigen::VectorXd& schedule,
                   double period, double offset, const Eigen::VectorXd& initial_state,
                   AxisGains axis_gains)
      : period_(period), estimate_(static_cast<bool>(axis_gains)),
        axis_gains_(std::move(axis_gains)) {
    if (gains.size() != kGains || schedule.size() != kSchedule) {
      throw std::invalid_argument(
          "gains and schedule must have 20 and 11 entries (ControllerParameters, "
          "ScheduleParameters)");
    }
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(gains));
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(schedule));
    state_ = &this->DeclareVectorInputPort("measured_state", 6);
    force_ = &this->DeclareVectorInputPort("measured_force", 3);
    contact_ = &this->DeclareVectorInputPort("contact", 1);
    desired_ = &this->DeclareVectorInputPort("desired_state", 9);
    fd_ = &this->DeclareVectorInputPort("desired_force", 3);
    pfd_ = &this->DeclareVectorInputPort("virtual_desired_position", 3);
    has_ = &this->DeclareVectorInputPort("has_estimate", 3);
    started_ = &this->DeclareVectorInputPort("estimate_started", 3);
    k_ = &this->DeclareVectorInputPort("stiffness", 3);
    b_ = &this->DeclareVectorInputPort("damping", 3);
    if (period_ > 0) {
      if (initial_state.size() != kState) {
        throw std::invalid_argument("initial_state must have 7 entries (ControllerState)");
      }
      const auto held = this->DeclareDiscreteState(initial_state);
      this->DeclarePeriodicDiscreteUpdateEvent(period_, offset, &HybridController::Sample);
      const std::set<drake::systems::DependencyTicket> deps{
          this->discrete_state_ticket(held)};
      this->DeclareVectorOutputPort(
          "control_force", 3,
          [](const drake::systems::Context<double>& c, drake::systems::BasicVector<double>* o) {
            o->SetFromVector(c.get_discrete_state(0).value().segment(kControlForce, 3));
          },
          deps);
      this->DeclareVectorOutputPort(
          "mode", 1,
          [](const drake::systems::Context<double>& c, drake::systems::BasicVector<double>* o) {
            (*o)[0] = c.get_discrete_state(0).value()[kMode];
          },
          deps);
      this->DeclareVectorOutputPort(
          "velocity_command", 3,
          [](const drake::systems::Context<double>& c, drake::systems::BasicVector<double>* o) {
            o->SetFromVector(c.get_discrete_state(0).value().segment(kVelocity, 3));
          },
          deps);
    } else {
      const std::set<drake::systems::DependencyTicket> deps{this->all_input_ports_ticket(),
                                                            this->all_parameters_ticket()};
      this->DeclareVectorOutputPort(
          "control_force", 3,
          [this](const drake::systems::Context<double>& c,
                 drake::systems::BasicVector<double>* o) {
            const Law law = Control(c);
            for (int i = 0; i < 3; ++i) (*o)[i] = law.fc[i];
          },
          deps);
      this->DeclareVectorOutputPort(
          "mode", 1,
          [this](const drake::systems::Context<double>& c,
                 drake::systems::BasicVector<double>* o) { (*o)[0] = Control(c).mode; },
          deps);
    }
  }

  double period() const { return period_; }

 private:
  enum : int { kMass = 0, kKp1 = 1, kKd = 4, kKp2 = 7, kBf = 10, kLam = 13, kBvMax = 16,
               kImplicit = 19, kGains = 20 };
  enum : int { kZeta = 0, kBandwidth = 1, kKMax = 2, kT = 3, kVMax = 4, kVContact = 7,
               kForceStep = 8, kSchedule = 11 };
  enum : int { kControlForce = 0, kMode = 3, kVelocity = 4, kState = 7 };

  struct Law {
    std::array<double, 3> fc;
    double mode;
    std::array<double, 3> b_sem;  // force control only
  };

  // (F_c, mode, b_sem) from the current inputs: eq. (4).
  Law Control(const drake::systems::Context<double>& context) const {
    const auto& x = state_->Eval(context);  // [p, p']
    const auto& prm = context.get_numeric_parameter(0).value();
    const double mass = prm[kMass];
    Law law{};
    if (!(contact_->Eval(context)[0] > 0.5)) {  // ||F|| = 0
      const auto& des = desired_->Eval(context);  // [p_d, p'_d, p''_d]
      const auto& schedule = context.get_numeric_parameter(1).value();
      for (int i = 0; i < 3; ++i) {
        const double v_max = schedule[kVMax + i];
        law.fc[i] = std::isinf(v_max)
                        ? MotionControl(mass, prm[kKp1 + i], prm[kKd + i], x[i], x[3 + i],
                                        des[i], des[3 + i], des[6 + i])
                        : GuardedMotionControl(mass, prm[kKp1 + i], prm[kKd + i], x[i],
                                               x[3 + i], des[i], des[3 + i], des[6 + i], v_max);
      }
      law.mode = 0.0;
      return law;
    }
    const auto& f = force_->Eval(context);
    const auto& fd = fd_->Eval(context);
    std::array<double, 3> kp2;
    if (estimate_) {
      const auto& sp = context.get_numeric_parameter(1).value();
      const std::vector<double> schedule(sp.data(), sp.data() + sp.size());
      const auto& k = k_->Eval(context);
      const auto& b = b_->Eval(context);
      const auto& has = has_->Eval(context);
      for (int i = 0; i < 3; ++i) {
        std::tie(kp2[i], law.b_sem[i]) =
            Gains(schedule, mass, prm[kImplicit] > 0.5, k[i], b[i], has[i], i);
      }
    } else {
      const auto& pfd = pfd_->Eval(context);
      const auto& started = started_->Eval(context);
      for (int i = 0; i < 3; ++i) {
        kp2[i] = prm[kKp2 + i];
        law.b_sem[i] = SemiActiveDamping(
            prm[kBf + i], prm[kLam + i], prm[kBvMax + i], x[i],
            started[i] > 0.5 && std::isfinite(pfd[i]) ? std::optional<double>(pfd[i])
                                                      : std::nullopt);
      }
    }
    for (int i = 0; i < 3; ++i) {
      law.fc[i] = ForceControl(fd[i], std::isfinite(f[i]) ? f[i] : fd[i], kp2[i],
                               law.b_sem[i], x[3 + i]);
    }
    law.mode = 1.0;
    return law;
  }

  // The schedule's (k_p2, b_sem) for one axis, asked of axis_gains_ only
  // when its arguments differ from the last ones.
  std::pair<double, double> Gains(const std::vector<double>& schedule, double mass,
                                  bool implicit, double k, double b, double has,
                                  int axis) const {
    Asked& last = asked_[axis];
    const bool has_estimate = has > 0.5;
    if (!(last.valid && last.schedule == schedule && last.mass == mass &&
          last.implicit == implicit && last.k == k && last.b == b &&
          last.has_estimate == has_estimate)) {
      last = {true, schedule, mass, implicit, k, b, has_estimate,
              axis_gains_(schedule, mass, implicit, k, b, has, axis)};
    }
    return last.gains;
  }

  drake::systems::EventStatus Sample(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    const Law law = Control(context);
    const auto& prm = context.get_numeric_parameter(0).value();
    const double mass = prm[kMass], dt = period_;
    const auto& fd = fd_->Eval(context);
    const auto& measured = force_->Eval(context);
    // A dropout (NaN reading) carries no information: in contact no force
    // error (F = F_d), in free motion no force (what the sensor read).
    std::array<double, 3> f;
    for (int i = 0; i < 3; ++i) {
      f[i] = std::isfinite(measured[i]) ? measured[i] : (law.mode != 0.0 ? fd[i] : 0.0);
    }
    const auto& held = context.get_discrete_state(0).value();
    auto y = next->get_mutable_value(0);
    for (int i = 0; i < 3; ++i) {
      const double v = held[kVelocity + i];
      if (law.mode != 0.0 && prm[kImplicit] > 0.5) {  // implicit damping: b_sem acts on v[n+1]
        y[kVelocity + i] =
            (v + dt * (law.fc[i] + law.b_sem[i] * state_->Eval(context)[3 + i] - f[i]) / mass) /
            (1.0 + dt * law.b_sem[i] / mass);
      } else {
        y[kVelocity + i] = v + dt * (law.fc[i] - f[i]) / mass;
      }
      y[kControlForce + i] = law.fc[i];
    }
    y[kMode] = law.mode;
    return drake::systems::EventStatus::Succeeded();
  }

  struct Asked {
    bool valid = false;
    std::vector<double> schedule;
    double mass = 0;
    bool implicit = false;
    double k = 0, b = 0;
    bool has_estimate = false;
    std::pair<double, double> gains;
  };

  double period_;
  bool estimate_;
  AxisGains axis_gains_;
  const drake::systems::InputPort<double>* state_{};
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::InputPort<double>* contact_{};
  const drake::systems::InputPort<double>* desired_{};
  const drake::systems::InputPort<double>* fd_{};
  const drake::systems::InputPort<double>* pfd_{};
  const drake::systems::InputPort<double>* has_{};
  const drake::systems::InputPort<double>* started_{};
  const drake::systems::InputPort<double>* k_{};
  const drake::systems::InputPort<double>* b_{};
  mutable std::array<Asked, 3> asked_{};
};

}  // namespace impedance
