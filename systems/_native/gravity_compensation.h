// The arm servo's gravity feed-forward, as a C++ LeafSystem. Its reference
// is systems/gravity_compensation.py's GravityCompensation: the same ports,
// discrete state and periodic event, -tau_g(q) from the plant on its own
// plant Context.
#pragma once

#include <memory>
#include <stdexcept>

#include "drake/multibody/plant/multibody_plant.h"
#include "drake/systems/framework/leaf_system.h"

namespace impedance {

class GravityCompensation final : public drake::systems::LeafSystem<double> {
 public:
  // plant: finalized, kept by the caller; instance: the arm's model instance.
  GravityCompensation(const drake::multibody::MultibodyPlant<double>* plant, int instance,
                      const Eigen::VectorXd& q0, double period, double offset)
      : plant_(*plant), instance_(instance), scratch_(plant->CreateDefaultContext()),
        nq_(plant->num_positions(instance_)) {
    if (q0.size() != nq_) throw std::invalid_argument("q0 must have nq entries");
    robot_state_ = &this->DeclareVectorInputPort("robot_state", 2 * nq_);
    const auto held = this->DeclareDiscreteState(Torques(q0));
    this->DeclarePeriodicDiscreteUpdateEvent(period, offset, &GravityCompensation::Update);
    this->DeclareStateOutputPort("actuation", held);
  }

 private:
  // The torques that hold the arm at q: -tau_g(q), the arm's entries.
  Eigen::VectorXd Torques(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    plant_.SetPositions(scratch_.get(), instance_, q);
    const Eigen::VectorXd tau_g = plant_.CalcGravityGeneralizedForces(*scratch_);
    return -plant_.GetVelocitiesFromArray(instance_, tau_g);
  }

  void Update(const drake::systems::Context<double>& context,
              drake::systems::DiscreteValues<double>* discrete_state) const {
    discrete_state->set_value(0, Torques(robot_state_->Eval(context).head(nq_)));
  }

  const drake::multibody::MultibodyPlant<double>& plant_;
  const drake::multibody::ModelInstanceIndex instance_;
  // A scratch plant Context for tau_g; it holds nothing between calls.
  const std::unique_ptr<drake::systems::Context<double>> scratch_;
  const int nq_;
  const drake::systems::InputPort<double>* robot_state_{};
};

}  // namespace impedance
