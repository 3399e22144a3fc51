// The paper's switching controller (eqs. 4-6) in the frame of an estimated
// surface, as a C++ LeafSystem. Its reference is
// systems/plane_hybrid_controller.py's PlaneHybridController: the same
// ports, discrete state (with period > 0), periodic event and arithmetic,
// in the same order (a dot product summed x, y, z).
#pragma once

#include <array>
#include <cfloat>
#include <cmath>
#include <set>

#include "drake/systems/framework/leaf_system.h"

#include "hybrid_controller.h"

namespace impedance {

class PlaneHybridController final : public drake::systems::LeafSystem<double> {
 public:
  struct Gains {
    double mass, kp1, kd, kp2, bf, lam, bv_max;
  };

  PlaneHybridController(const Gains& gains, double period, bool implicit_damping,
                        const std::array<double, 3>& initial_velocity, double offset)
      : g_(gains), period_(period), implicit_(implicit_damping) {
    state_ = &this->DeclareVectorInputPort("measured_state", 6);
    force_ = &this->DeclareVectorInputPort("measured_force", 3);
    contact_ = &this->DeclareVectorInputPort("contact", 1);
    desired_ = &this->DeclareVectorInputPort("desired_state", 9);
    fd_ = &this->DeclareVectorInputPort("desired_force", 3);
    normal_ = &this->DeclareVectorInputPort("surface_normal", 3);
    pfd_ = &this->DeclareVectorInputPort("virtual_desired_position", 3);
    started_ = &this->DeclareVectorInputPort("estimate_started", 3);
    using drake::systems::BasicVector;
    using drake::systems::Context;
    if (period_ > 0) {
      Eigen::VectorXd x0 = Eigen::VectorXd::Zero(7);
      for (int i = 0; i < 3; ++i) x0[4 + i] = initial_velocity[i];
      const auto held = this->DeclareDiscreteState(x0);
      this->DeclarePeriodicDiscreteUpdateEvent(period_, offset, &PlaneHybridController::Sample);
      const std::set<drake::systems::DependencyTicket> deps{this->discrete_state_ticket(held)};
      for (const auto& [name, start, size] :
           {std::tuple{"control_force", 0, 3}, std::tuple{"mode", 3, 1},
            std::tuple{"velocity_command", 4, 3}}) {
        this->DeclareVectorOutputPort(
            name, size,
            [start, size](const Context<double>& c, BasicVector<double>* o) {
              o->SetFromVector(c.get_discrete_state(0).value().segment(start, size));
            },
            deps);
      }
      return;
    }
    const std::set<drake::systems::DependencyTicket> deps{this->all_input_ports_ticket()};
    this->DeclareVectorOutputPort(
        "control_force", 3,
        [this](const Context<double>& c, BasicVector<double>* o) {
          const Law law = Control(c);
          for (int i = 0; i < 3; ++i) (*o)[i] = law.fc[i];
        },
        deps);
    this->DeclareVectorOutputPort(
        "mode", 1,
        [this](const Context<double>& c, BasicVector<double>* o) { (*o)[0] = Control(c).mode; },
        deps);
  }

 private:
  using Vector3 = std::array<double, 3>;

  static double Dot(const Vector3& a, const Vector3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  struct Law {
    Vector3 fc;
    double mode;
    Vector3 n;           // the unit normal (force control)
    double b_sem, fd;    // (force control)
  };

  // (F_c, mode) from the current inputs, and in contact (n, b_sem, F_d).
  Law Control(const drake::systems::Context<double>& context) const {
    const auto& x = state_->Eval(context);
    const auto& des = desired_->Eval(context);
    Law law{};
    // Eq. (4)'s motion branch per axis: M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
    Vector3 motion;
    for (int i = 0; i < 3; ++i) {
      motion[i] = MotionControl(g_.mass, g_.kp1, g_.kd, x[i], x[3 + i], des[i], des[3 + i],
                                des[6 + i]);
    }
    if (!(contact_->Eval(context)[0] > 0.5)) {
      law.fc = motion;
      law.mode = 0.0;
      return law;
    }
    const auto& normal = normal_->Eval(context);
    const double size =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    Vector3 n;
    for (int i = 0; i < 3; ++i) n[i] = normal[i] / size;
    const auto& fv = force_->Eval(context);
    const Vector3 f{fv[0], fv[1], fv[2]};
    const bool finite = std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2]);
    const auto& fdv = fd_->Eval(context);
    const double fd = std::sqrt(fdv[0] * fdv[0] + fdv[1] * fdv[1] + fdv[2] * fdv[2]);
    const auto& pv = pfd_->Eval(context);
    const Vector3 pfd{pv[0], pv[1], pv[2]};
    const bool known = started_->Eval(context)[0] > 0.5 && std::isfinite(pfd[0]) &&
                       std::isfinite(pfd[1]) && std::isfinite(pfd[2]);
    const auto into = [&n](const Vector3& a) { return -Dot(n, a); };  // e.a, e = -n
    const double b_sem =
        SemiActiveDamping(g_.bf, g_.lam, g_.bv_max, into({x[0], x[1], x[2]}),
                          known ? std::optional<double>(into(pfd)) : std::nullopt);
    const double fn = ForceControl(fd, finite ? into(f) : fd, g_.kp2, b_sem,
                                   into({x[3], x[4], x[5]}));
    if (finite) {
      for (int i = 0; i < 3; ++i) motion[i] = motion[i] + f[i];  // the tangential reading fed forward
    }
    const double along = -into(motion);  // n.(motion)
    for (int i = 0; i < 3; ++i) law.fc[i] = -n[i] * fn + motion[i] - along * n[i];
    law.mode = 1.0;
    law.n = n;
    law.b_sem = b_sem;
    law.fd = fd;
    return law;
  }

  // The speed mode's step: F_c, the mode and the new velocity command.
  drake::systems::EventStatus Sample(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    const Law law = Control(context);
    const double m = g_.mass, dt = period_;
    const auto& held = context.get_discrete_state(0).value();
    Vector3 v{held[4], held[5], held[6]};
    const auto& fv = force_->Eval(context);
    Vector3 f{fv[0], fv[1], fv[2]};
    if (law.mode == 0.0) {
      for (int i = 0; i < 3; ++i) {  // numpy's nan_to_num(f, nan=0.0)
        const double fi = std::isnan(f[i]) ? 0.0
                          : std::isinf(f[i]) ? std::copysign(DBL_MAX, f[i]) : f[i];
        v[i] = v[i] + dt * (law.fc[i] - fi) / m;
      }
    } else {
      const Vector3& n = law.n;
      if (!(std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2]))) {
        for (int i = 0; i < 3; ++i) f[i] = -n[i] * law.fd;  // no force error
      }
      const Vector3 e{-n[0], -n[1], -n[2]};
      Vector3 tangent;
      for (int i = 0; i < 3; ++i) tangent[i] = law.fc[i] - f[i];
      const double normal_part = Dot(n, tangent);
      for (int i = 0; i < 3; ++i) tangent[i] = tangent[i] - n[i] * normal_part;
      double ve;
      if (implicit_) {  // b_sem acts on the new velocity along e
        const auto& x = state_->Eval(context);
        const Vector3 speed{x[3], x[4], x[5]};
        ve = (Dot(e, v) + dt * (Dot(e, law.fc) + law.b_sem * Dot(e, speed) - Dot(e, f)) / m) /
             (1.0 + dt * law.b_sem / m);
      } else {
        ve = Dot(e, v) + dt * (Dot(e, law.fc) - Dot(e, f)) / m;
      }
      const double nv = Dot(n, v);
      for (int i = 0; i < 3; ++i) v[i] = e[i] * ve + (v[i] - n[i] * nv) + dt * tangent[i] / m;
    }
    auto y = next->get_mutable_value(0);
    for (int i = 0; i < 3; ++i) {
      y[i] = law.fc[i];
      y[4 + i] = v[i];
    }
    y[3] = law.mode;
    return drake::systems::EventStatus::Succeeded();
  }

  Gains g_;
  double period_;
  bool implicit_;
  const drake::systems::InputPort<double>* state_{};
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::InputPort<double>* contact_{};
  const drake::systems::InputPort<double>* desired_{};
  const drake::systems::InputPort<double>* fd_{};
  const drake::systems::InputPort<double>* normal_{};
  const drake::systems::InputPort<double>* pfd_{};
  const drake::systems::InputPort<double>* started_{};
};

}  // namespace impedance
