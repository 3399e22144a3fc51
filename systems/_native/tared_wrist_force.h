// The tared wrist force, as a C++ LeafSystem. Its reference is
// systems/tared_wrist_force.py's TaredWristForce: the same ports, numeric
// parameter (WristForceParameters) and arithmetic, its matrix products
// numpy's (numpy_linalg.h).
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "drake/math/rigid_transform.h"
#include "drake/multibody/math/spatial_acceleration.h"
#include "drake/multibody/math/spatial_force.h"
#include "drake/multibody/math/spatial_velocity.h"
#include "drake/systems/framework/leaf_system.h"
#include "numpy_linalg.h"
#include "tool_frame_state.h"

namespace impedance {

class TaredWristForce final : public drake::systems::LeafSystem<double> {
 public:
  // joint: the weld's index; body: the tool body B's; R_BJc: the weld's
  // child frame's orientation in B; parameters: the default
  // WristForceParameters vector [m, r_B (3), g_W (3), R_AW (9, row-major)].
  TaredWristForce(int joint, int body, const Eigen::Matrix3d& R_BJc,
                  const Eigen::VectorXd& parameters,
                  std::shared_ptr<const NumpyLinalg> linalg)
      : joint_(joint), body_(body), R_BJc_(R_BJc), linalg_(std::move(linalg)) {
    if (parameters.size() != 16) {
      throw std::invalid_argument("parameters must have 16 entries (WristForceParameters)");
    }
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(parameters));
    reactions_ = &this->DeclareAbstractInputPort(
        "reaction_forces", drake::Value<std::vector<drake::multibody::SpatialForce<double>>>());
    poses_ = &this->DeclareAbstractInputPort(
        "body_poses", drake::Value<std::vector<drake::math::RigidTransform<double>>>());
    velocities_ = &this->DeclareAbstractInputPort(
        "body_spatial_velocities",
        drake::Value<std::vector<drake::multibody::SpatialVelocity<double>>>());
    accelerations_ = &this->DeclareAbstractInputPort(
        "body_spatial_accelerations",
        drake::Value<std::vector<drake::multibody::SpatialAcceleration<double>>>());
    // A function of the inputs and parameters only (not of time).
    this->DeclareVectorOutputPort(
        "force", 3, &TaredWristForce::Calc,
        {this->all_input_ports_ticket(), this->all_parameters_ticket()});
  }

 private:
  // F = -R_AW F_environment, F_environment = m (a_Bcm - g) - F_joint, with
  // a_Bcm = a_WB + alpha_WB x r_W + w_WB x (w_WB x r_W), r_W = R_WB r_B and
  // F_joint = R_WB R_BJc f_Jc; zero until the plant's first step.
  void Calc(const drake::systems::Context<double>& context,
            drake::systems::BasicVector<double>* output) const {
    const auto& reactions =
        reactions_->Eval<std::vector<drake::multibody::SpatialForce<double>>>(context);
    const Eigen::Vector3d f_Jc = reactions.at(joint_).translational();
    bool measured = (f_Jc.array() != 0.0).any();
    for (const auto& f : reactions) {
      if (measured) break;
      measured = (f.translational().array() != 0.0).any();
    }
    if (!measured) {
      // A discrete plant's sampled outputs read zero until its first step.
      output->SetZero();
      return;
    }
    const auto& prm = context.get_numeric_parameter(0).value();
    const double m = prm[kMass];
    const Eigen::Vector3d g = prm.segment<3>(kGravity);
    const auto& X_WB = poses_->Eval<std::vector<drake::math::RigidTransform<double>>>(
        context).at(body_);
    const auto& V_WB = velocities_->Eval<
        std::vector<drake::multibody::SpatialVelocity<double>>>(context).at(body_);
    const auto& A_WB = accelerations_->Eval<
        std::vector<drake::multibody::SpatialAcceleration<double>>>(context).at(body_);
    const ArrayView R_WB = ColumnMajor(X_WB.rotation().matrix().data(), 3, 3);
    Eigen::Vector3d r_W;
    linalg_->MatVec(R_WB, prm.data() + kCom, r_W.data());
    const Eigen::Vector3d w = V_WB.rotational();
    const Eigen::Vector3d a_cm =
        A_WB.translational() + Cross(A_WB.rotational(), r_W) + Cross(w, Cross(w, r_W));
    double R_WJc[9];  // (R_WB @ R_BJc), row-major as numpy allocates it
    linalg_->MatMat(R_WB, ColumnMajor(R_BJc_.data(), 3, 3), R_WJc);
    Eigen::Vector3d f_joint;
    linalg_->MatVec(RowMajor(R_WJc, 3, 3), f_Jc.data(), f_joint.data());
    const Eigen::Vector3d f_environment = m * (a_cm - g) - f_joint;
    Eigen::Vector3d f_A;
    linalg_->MatVec(RowMajor(prm.data() + kRotation, 3, 3), f_environment.data(), f_A.data());
    output->SetFromVector(-f_A);
  }

  enum : int { kMass = 0, kCom = 1, kGravity = 4, kRotation = 7 };
  const int joint_, body_;
  const Eigen::Matrix3d R_BJc_;
  const std::shared_ptr<const NumpyLinalg> linalg_;
  const drake::systems::InputPort<double>* reactions_{};
  const drake::systems::InputPort<double>* poses_{};
  const drake::systems::InputPort<double>* velocities_{};
  const drake::systems::InputPort<double>* accelerations_{};
};

}  // namespace impedance
