// The protective stop's monitor, as a C++ LeafSystem: checks the measured
// force, the tool's speed and the penetration past the surface every period
// and latches the first limit crossed. Its reference is
// systems/protective_stop.py's ProtectiveStopMonitor: the same ports,
// numeric parameter (MonitorParameters), discrete state (MonitorState),
// periodic event, arithmetic and termination.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "drake/systems/framework/leaf_system.h"

namespace impedance {

inline const std::vector<std::string>& MonitorStateFields() {
  static const std::vector<std::string> fields{
      "tripped", "trip_time", "limit", "value", "detected", "detection_x", "detection_y",
      "detection_z", "trip_command_x", "trip_command_y", "trip_command_z", "stop_command_x",
      "stop_command_y", "stop_command_z"};
  return fields;
}

inline const std::vector<std::string>& MonitorParameterFields() {
  static const std::vector<std::string> fields{"max_force", "max_tip_speed",
                                               "max_penetration", "deceleration"};
  return fields;
}

// The command of a stop that brings `command` (a velocity) to zero along
// its direction at `deceleration`, `elapsed` after the stop began; with
// deceleration 0 the command is removed at once.
inline std::array<double, 3> RampDown(const std::array<double, 3>& command, double elapsed,
                                      double deceleration) {
  const double size = std::sqrt(command[0] * command[0] + command[1] * command[1] +
                                command[2] * command[2]);
  if (!(deceleration > 0) || size == 0.0) return {0.0, 0.0, 0.0};
  const double ramp = 1.0 - deceleration * elapsed / size;
  const double factor = ramp > 0.0 ? ramp : 0.0;
  return {factor * command[0], factor * command[1], factor * command[2]};
}

class ProtectiveStopMonitor final : public drake::systems::LeafSystem<double> {
 public:
  ProtectiveStopMonitor(const Eigen::VectorXd& limits, double period, double offset,
                        const std::vector<int>& axes)
      : axes_(axes) {
    if (limits.size() != 4) throw std::invalid_argument("limits must have 4 entries");
    for (const int i : axes_) {
      if (i < 0 || i > 2) throw std::invalid_argument("axes must be in {0, 1, 2}");
    }
    limits_ = this->DeclareNumericParameter(drake::systems::BasicVector<double>(limits));
    state_ = &this->DeclareVectorInputPort("measured_state", 6);
    force_ = &this->DeclareVectorInputPort("measured_force", 3);
    contact_ = &this->DeclareVectorInputPort("contact", 1);
    surface_ = &this->DeclareVectorInputPort("surface_position", 3);
    has_ = &this->DeclareVectorInputPort("has_estimate", 3);
    command_ = &this->DeclareVectorInputPort("command", 3);
    alert_ = &this->DeclareVectorInputPort("alert", 1);
    const auto held = this->DeclareDiscreteState(kStateSize);
    this->DeclareStateOutputPort("monitor_state", held);
    this->DeclarePeriodicDiscreteUpdateEvent(period, offset, &ProtectiveStopMonitor::Update);
    using drake::systems::BasicVector;
    using drake::systems::Context;
    const std::set<drake::systems::DependencyTicket> deps{this->discrete_state_ticket(held)};
    this->DeclareVectorOutputPort(
        "enable", 1,
        [](const Context<double>& c, BasicVector<double>* o) {
          (*o)[0] = 1.0 - c.get_discrete_state(0).value()[kTripped];
        },
        deps);
    this->DeclareVectorOutputPort(
        "stop_command", 3,
        [](const Context<double>& c, BasicVector<double>* o) {
          o->SetFromVector(c.get_discrete_state(0).value().segment(kStopCommand, 3));
        },
        deps);
    this->DeclareVectorOutputPort(
        "status", 4,
        [](const Context<double>& c, BasicVector<double>* o) {
          o->SetFromVector(c.get_discrete_state(0).value().head(4));
        },
        deps);
    this->DeclareVectorOutputPort(
        "limits", 4,
        [](const Context<double>& c, BasicVector<double>* o) {
          o->SetFromVector(c.get_numeric_parameter(0).value());
        },
        {this->numeric_parameter_ticket(drake::systems::NumericParameterIndex(limits_))});
  }

  const std::vector<int>& axes() const { return axes_; }

 private:
  // MonitorState's and MonitorParameters' entries.
  enum : int { kTripped = 0, kTripTime = 1, kLimit = 2, kValue = 3, kDetected = 4,
               kDetection = 5, kTripCommand = 8, kStopCommand = 11, kStateSize = 14 };
  enum : int { kDeceleration = 3 };

  // How far past the surface the tool is on the task axes (positive into
  // it): past the estimated surface where there is an estimate, past the
  // position at detection where there is none.
  double Penetration(const std::array<double, 3>& position, const Eigen::VectorXd& surface,
                     const double* detected_at, const Eigen::VectorXd& has) const {
    double depth = -std::numeric_limits<double>::infinity();
    for (const int i : axes_) {
      const double ref =
          has[i] > 0.5 && std::isfinite(surface[i]) ? surface[i] : detected_at[i];
      const double past = position[i] - ref;
      if (past > depth) depth = past;  // Python's max: a NaN never replaces
    }
    return depth;
  }

  template <typename State>
  drake::systems::EventStatus Terminate(const State& x) const {
    static const char* const names[] = {"max_force", "max_tip_speed", "max_penetration"};
    char message[160];
    std::snprintf(message, sizeof(message), "protective stop: %s crossed (%.6g at t = %.6g s)",
                  names[static_cast<int>(x[kLimit]) - 1], x[kValue], x[kTripTime]);
    return drake::systems::EventStatus::ReachedTermination(this, message);
  }

  static bool Any(const std::array<double, 3>& v) {
    return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0;
  }

  drake::systems::EventStatus Update(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    if (alert_->Eval(context)[0] == 0.0) {  // far from every limit
      return drake::systems::EventStatus::Succeeded();
    }
    auto x = next->get_mutable_value(0);
    const auto& prm = context.get_numeric_parameter(0).value();
    const double t = context.get_time();
    if (x[kTripped] > 0.5) {
      const auto stop = RampDown({x[kTripCommand], x[kTripCommand + 1], x[kTripCommand + 2]},
                                 t - x[kTripTime], prm[kDeceleration]);
      for (int i = 0; i < 3; ++i) x[kStopCommand + i] = stop[i];
      if (!Any(stop)) return Terminate(x);
      return drake::systems::EventStatus::Succeeded();
    }
    const auto& s = state_->Eval(context);
    const std::array<double, 3> p{s[0], s[1], s[2]};
    if (!(x[kDetected] > 0.5) && contact_->Eval(context)[0] > 0.5) {
      x[kDetected] = 1.0;
      for (int i = 0; i < 3; ++i) x[kDetection + i] = p[i];
    }
    const auto& f = force_->Eval(context);
    const double force = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    // A NaN force (a dropout) trips nothing; the penetration counts from detection.
    std::array<std::optional<double>, 3> values{
        force == force ? std::optional<double>(force) : std::nullopt,
        std::sqrt(s[3] * s[3] + s[4] * s[4] + s[5] * s[5]), std::nullopt};
    if (x[kDetected] > 0.5) {
      const double detected_at[3] = {x[kDetection], x[kDetection + 1], x[kDetection + 2]};
      values[2] = Penetration(p, surface_->Eval(context), detected_at, has_->Eval(context));
    }
    for (int index = 0; index < 3; ++index) {
      if (values[index] && *values[index] > prm[index]) {
        x[kTripped] = 1.0;
        x[kTripTime] = t;
        x[kLimit] = index + 1.0;
        x[kValue] = *values[index];
        const auto& command = command_->Eval(context);
        const std::array<double, 3> trip{command[0], command[1], command[2]};
        for (int i = 0; i < 3; ++i) x[kTripCommand + i] = trip[i];
        const auto stop = RampDown(trip, 0.0, prm[kDeceleration]);
        for (int i = 0; i < 3; ++i) x[kStopCommand + i] = stop[i];
        if (!Any(stop)) return Terminate(x);
        break;
      }
    }
    return drake::systems::EventStatus::Succeeded();
  }

  std::vector<int> axes_;
  int limits_{};
  const drake::systems::InputPort<double>* state_{};
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::InputPort<double>* contact_{};
  const drake::systems::InputPort<double>* surface_{};
  const drake::systems::InputPort<double>* has_{};
  const drake::systems::InputPort<double>* command_{};
  const drake::systems::InputPort<double>* alert_{};
};

}  // namespace impedance
