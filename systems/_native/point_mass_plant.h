// The paper's simulation plant, eq. (1): a point mass on three uncoupled
// axes, each pressing on its own unilateral Kelvin-Voigt surface (eq. (2)),
// as a C++ LeafSystem. Its reference is systems/point_mass_plant.py, a
// SymbolicVectorSystem of the same equations, and the two agree to the bit:
// a step within a regime is the exact zero-order-hold step in plain
// doubles, summed in the order Drake evaluates the reference's expressions
// (kelvin_voigt.h); a step that enters or leaves contact (split where it
// crosses, a few steps a contact) is the reference's own expression,
// evaluated by Drake: its sums, flattened and ordered by Drake's symbolic
// simplifier, have an order that depends on the parameters' values.
#pragma once

#include <array>
#include <vector>

#include "drake/common/symbolic/expression.h"
#include "drake/systems/framework/leaf_system.h"

#include "kelvin_voigt.h"

namespace impedance {

// One axis's step as the reference's expressions: the next position and
// speed in terms of the position, speed and force variables.
struct AxisExpressions {
  drake::symbolic::Variable position, velocity, force;
  drake::symbolic::Expression next_position, next_velocity;
};

class PointMassPlant final : public drake::systems::LeafSystem<double> {
 public:
  PointMassPlant(const std::array<double, 3>& stiffness, const std::array<double, 3>& damping,
                 const std::array<double, 3>& surface_position, double mass,
                 const std::array<double, 3>& viscous_friction,
                 const std::array<double, 3>& initial_position,
                 const std::array<double, 3>& initial_velocity, double time_step,
                 const std::array<ZeroOrderHold, 3>& pressing,
                 const std::array<ZeroOrderHold, 3>& free,
                 const std::array<AxisExpressions, 3>& crossing)
      : time_step_(time_step), mass_(mass), stiffness_(stiffness), damping_(damping),
        surface_position_(surface_position), viscous_friction_(viscous_friction),
        crossing_(crossing) {
    if (!(time_step > 0)) throw std::invalid_argument("time_step must be > 0");
    if (!(mass > 0)) throw std::invalid_argument("mass must be > 0");
    for (int i = 0; i < 3; ++i) {
      axes_[i] = AxisStep(stiffness[i], damping[i], pressing[i], free[i]);
      initial_state_[i] = initial_position[i];
      initial_state_[3 + i] = initial_velocity[i];
    }
    this->DeclareVectorInputPort("control_force", 3);
    state_index_ = this->DeclareDiscreteState(6);
    this->DeclarePeriodicDiscreteUpdateEvent(time_step, 0.0, &PointMassPlant::Step);
    this->DeclareVectorOutputPort("state", 6, &PointMassPlant::CalcState,
                                  {this->xd_ticket()});
    this->DeclareVectorOutputPort("contact_force", 3, &PointMassPlant::CalcContactForce,
                                  {this->xd_ticket()});
  }

  // Sets the initial [p, p'] in this plant's Context.
  void initialize_context(drake::systems::Context<double>* context) const {
    context->get_mutable_discrete_state(state_index_)
        .SetFromVector(Eigen::Map<const Eigen::VectorXd>(initial_state_.data(), 6));
  }

  double time_step() const { return time_step_; }
  double mass() const { return mass_; }
  const std::array<double, 3>& stiffness() const { return stiffness_; }
  const std::array<double, 3>& damping() const { return damping_; }
  const std::array<double, 3>& surface_position() const { return surface_position_; }
  const std::array<double, 3>& viscous_friction() const { return viscous_friction_; }

 private:
  drake::systems::EventStatus Step(const drake::systems::Context<double>& context,
                                   drake::systems::DiscreteValues<double>* next) const {
    const auto& x = context.get_discrete_state(state_index_).value();
    const auto& u = this->get_input_port(0).Eval(context);
    auto out = next->get_mutable_value(state_index_);
    for (int i = 0; i < 3; ++i) {
      const double pe = surface_position_[i];
      if (const auto within = axes_[i].Within(x[i], pe, x[3 + i], u[i])) {
        out[i] = DrakeSum(pe, {{within->first, 1.0}});  // p_e + d
        out[3 + i] = within->second;
      } else {
        const AxisExpressions& e = crossing_[i];
        const drake::symbolic::Environment env{
            {e.position, x[i]}, {e.velocity, x[3 + i]}, {e.force, u[i]}};
        out[i] = e.next_position.Evaluate(env);
        out[3 + i] = e.next_velocity.Evaluate(env);
      }
    }
    return drake::systems::EventStatus::Succeeded();
  }

  void CalcState(const drake::systems::Context<double>& context,
                 drake::systems::BasicVector<double>* out) const {
    out->SetFromVector(context.get_discrete_state(state_index_).value());
  }

  void CalcContactForce(const drake::systems::Context<double>& context,
                        drake::systems::BasicVector<double>* out) const {
    const auto& x = context.get_discrete_state(state_index_).value();
    for (int i = 0; i < 3; ++i) {
      (*out)[i] = KelvinVoigtForce(stiffness_[i], damping_[i], surface_position_[i], x[i],
                                   x[3 + i]);
    }
  }

  double time_step_, mass_;
  std::array<double, 3> stiffness_, damping_, surface_position_, viscous_friction_;
  std::array<double, 6> initial_state_{};
  std::array<AxisStep, 3> axes_{};
  std::array<AxisExpressions, 3> crossing_;
  drake::systems::DiscreteStateIndex state_index_;
};

}  // namespace impedance
