// The tool point's position and velocity in the task frame, as a C++
// LeafSystem. Its reference is systems/tool_frame_state.py's
// ToolFrameState: the same ports, numeric parameter (ToolFrameParameters)
// and arithmetic, its matrix products numpy's (numpy_linalg.h).
#pragma once

#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "drake/math/rigid_transform.h"
#include "drake/multibody/math/spatial_velocity.h"
#include "drake/systems/framework/leaf_system.h"
#include "numpy_linalg.h"

namespace impedance {

// a x b for 3-vectors, as systems.tared_wrist_force.cross writes it.
inline Eigen::Vector3d Cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

class ToolFrameState final : public drake::systems::LeafSystem<double> {
 public:
  // body: the index of body B; parameters: the default ToolFrameParameters
  // vector [p_BT (3), R_AW (9, row-major)].
  ToolFrameState(int body, const Eigen::VectorXd& parameters,
                 std::shared_ptr<const NumpyLinalg> linalg)
      : body_(body), linalg_(std::move(linalg)) {
    if (parameters.size() != 12) {
      throw std::invalid_argument("parameters must have 12 entries (ToolFrameParameters)");
    }
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(parameters));
    poses_ = &this->DeclareAbstractInputPort(
        "body_poses", drake::Value<std::vector<drake::math::RigidTransform<double>>>());
    velocities_ = &this->DeclareAbstractInputPort(
        "body_spatial_velocities",
        drake::Value<std::vector<drake::multibody::SpatialVelocity<double>>>());
    // A function of the inputs and parameters only (not of time).
    this->DeclareVectorOutputPort(
        "state", 6, &ToolFrameState::Calc,
        {this->all_input_ports_ticket(), this->all_parameters_ticket()});
  }

 private:
  // p = R_AW p_WT, p' = R_AW v_WT with p_WT = p_WB + R_WB p_BT and
  // v_WT = v_WB + w_WB x (R_WB p_BT).
  void Calc(const drake::systems::Context<double>& context,
            drake::systems::BasicVector<double>* output) const {
    const auto& prm = context.get_numeric_parameter(0).value();
    const double* p_BT = prm.data();
    const ArrayView R_AW = RowMajor(prm.data() + 3, 3, 3);
    const auto& X_WB = poses_->Eval<std::vector<drake::math::RigidTransform<double>>>(
        context).at(body_);
    const auto& V_WB = velocities_->Eval<
        std::vector<drake::multibody::SpatialVelocity<double>>>(context).at(body_);
    Eigen::Vector3d r_W;
    linalg_->MatVec(ColumnMajor(X_WB.rotation().matrix().data(), 3, 3), p_BT, r_W.data());
    const Eigen::Vector3d p_WT = X_WB.translation() + r_W;
    const Eigen::Vector3d v_WT = V_WB.translational() + Cross(V_WB.rotational(), r_W);
    auto y = output->get_mutable_value();
    linalg_->MatVec(R_AW, p_WT.data(), y.data());
    linalg_->MatVec(R_AW, v_WT.data(), y.data() + 3);
  }

  const int body_;
  const std::shared_ptr<const NumpyLinalg> linalg_;
  const drake::systems::InputPort<double>* poses_{};
  const drake::systems::InputPort<double>* velocities_{};
};

}  // namespace impedance
