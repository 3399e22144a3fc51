// speedl's differential inverse kinematics, sampled every controller
// period, as a C++ LeafSystem. Its reference is
// systems/speedl_differential_ik.py's SpeedlSampler: the same ports,
// numeric parameter (SpeedlParameters), discrete state, periodic event and
// arithmetic, on its own plant Context; the kinematics are the plant's,
// the matrix products and the damped solve numpy's (numpy_linalg.h).
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "drake/math/rigid_transform.h"
#include "drake/multibody/plant/multibody_plant.h"
#include "drake/systems/framework/leaf_system.h"
#include "numpy_linalg.h"

namespace impedance {

class SpeedlSampler final : public drake::systems::LeafSystem<double> {
 public:
  // plant: finalized, kept by the caller; instance: the arm's model
  // instance; frame: the tool frame's index; R_AW: the task frame (row-major
  // 3 x 3); parameters: [hold_gain, damping]; columns: the arm's columns of
  // the plant's velocities; initial_state: [q0, qdot0, 0].
  SpeedlSampler(const drake::multibody::MultibodyPlant<double>* plant, int instance,
                int frame, const Eigen::VectorXd& R_AW, const Eigen::VectorXd& q0,
                double period, double offset, const Eigen::VectorXd& parameters,
                const Eigen::VectorXd& initial_state, const std::vector<int>& columns,
                bool translational, std::shared_ptr<const NumpyLinalg> linalg)
      : plant_(*plant), instance_(instance),
        frame_(plant->get_frame(drake::multibody::FrameIndex(frame))),
        scratch_(plant->CreateDefaultContext()), nq_(plant->num_positions(instance_)),
        R_AW_(R_AW), columns_(columns), translational_(translational),
        linalg_(std::move(linalg)) {
    if (R_AW.size() != 9 || parameters.size() != 2 || q0.size() != nq_ ||
        initial_state.size() != 2 * nq_ + 1 || static_cast<int>(columns.size()) != nq_) {
      throw std::invalid_argument(
          "SpeedlSampler: R_AW (9), parameters (2), q0 (nq), initial_state (2 nq + 1) and "
          "columns (nq)");
    }
    plant_.SetPositions(scratch_.get(), instance_, q0);
    X_WT0_ = frame_.CalcPoseInWorld(*scratch_);
    const Eigen::VectorXd upper = plant_.GetVelocityUpperLimits();
    vmax_.resize(nq_);
    for (int i = 0; i < nq_; ++i) vmax_[i] = upper[columns_[i]];
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(parameters));
    command_ = &this->DeclareVectorInputPort("velocity_command", 3);
    robot_state_ = &this->DeclareVectorInputPort("robot_state", 2 * nq_);
    const auto state = this->DeclareDiscreteState(initial_state);
    this->DeclarePeriodicDiscreteUpdateEvent(period, offset, &SpeedlSampler::Update);
    this->DeclareStateOutputPort("command", state);
  }

 private:
  // [q_n, qdot_n, t_n] <- [q_n + (t - t_n) qdot_n, qdot, t], qdot the damped
  // least-squares solution J^T (J J^T + damping^2 I)^-1 [w_W, v_W] scaled
  // into the joints' velocity limits.
  void Update(const drake::systems::Context<double>& context,
              drake::systems::DiscreteValues<double>* discrete_state) const {
    const auto& prm = context.get_numeric_parameter(0).value();
    const double gain = prm[0], damping = prm[1];
    const int nq = nq_;
    const Eigen::VectorXd x = discrete_state->get_value(0);
    const double t = context.get_time();
    Eigen::VectorXd next(2 * nq + 1);
    for (int i = 0; i < nq; ++i) next[i] = x[i] + (t - x[2 * nq]) * x[nq + i];
    const auto& measured = robot_state_->Eval(context);
    plant_.SetPositions(scratch_.get(), instance_, measured.head(nq));
    const drake::math::RigidTransform<double> X_WT = frame_.CalcPoseInWorld(*scratch_);
    const ArrayView R_AW = RowMajor(R_AW_.data(), 3, 3);
    const auto& command = command_->Eval(context);
    double V[6];  // [w_W, v_W]
    if (translational_) {  // every translation as commanded
      linalg_->MatVec(Transposed(R_AW), command.data(), V + 3);
    } else {
      // Approach along task z as commanded; hold the rest at the start pose.
      const Eigen::Vector3d offset = X_WT0_.translation() - X_WT.translation();
      double error_A[3];
      linalg_->MatVec(R_AW, offset.data(), error_A);
      error_A[2] = 0.0;
      const double v_A[3] = {0.0, 0.0, command[2]};
      double corrected[3];
      for (int i = 0; i < 3; ++i) corrected[i] = v_A[i] + gain * error_A[i];
      linalg_->MatVec(Transposed(R_AW), corrected, V + 3);
    }
    const drake::math::RotationMatrix<double> R_err =
        X_WT0_.rotation() * X_WT.rotation().inverse();
    const Eigen::AngleAxis<double> angle_axis = R_err.ToAngleAxis();
    const double turn = gain * angle_axis.angle();
    for (int i = 0; i < 3; ++i) V[i] = turn * angle_axis.axis()[i];
    Eigen::MatrixXd J_full(6, plant_.num_velocities());
    plant_.CalcJacobianSpatialVelocity(
        *scratch_, drake::multibody::JacobianWrtVariable::kV, frame_,
        Eigen::Vector3d::Zero(), plant_.world_frame(), plant_.world_frame(), &J_full);
    Eigen::MatrixXd J(6, nq);  // column-major, as numpy's J[:, columns]
    for (int j = 0; j < nq; ++j) J.col(j) = J_full.col(columns_[j]);
    std::vector<double> qdot(nq);
    DampedPseudoinverseSolve(ColumnMajor(J.data(), 6, nq), V, damping, qdot.data());
    double scale = std::abs(qdot[0]) / vmax_[0];
    for (int i = 1; i < nq; ++i) {  // numpy's max: NaN if any is
      const double s = std::abs(qdot[i]) / vmax_[i];
      if (std::isnan(scale) || std::isnan(s)) {
        scale = std::isnan(scale) ? scale : s;
      } else if (s > scale) {
        scale = s;
      }
    }
    for (int i = 0; i < nq; ++i) next[nq + i] = scale > 1.0 ? qdot[i] / scale : qdot[i];
    next[2 * nq] = t;
    discrete_state->set_value(0, next);
  }

  // systems.speedl_differential_ik.damped_pseudoinverse_solve: qdot =
  // J^T solve(J J^T + damping^2 I, V), J 6 x n.
  void DampedPseudoinverseSolve(const ArrayView& J, const double* V, double damping,
                                double* qdot) const {
    double JJt[36], A[36], y[6];
    linalg_->MatMat(J, Transposed(J), JJt);
    const double damping2 = std::pow(damping, 2.0);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) A[6 * i + j] = JJt[6 * i + j] + damping2 * (i == j ? 1.0 : 0.0);
    }
    linalg_->Solve(A, V, 6, y);
    linalg_->MatVec(Transposed(J), y, qdot);
  }

  const drake::multibody::MultibodyPlant<double>& plant_;
  const drake::multibody::ModelInstanceIndex instance_;
  const drake::multibody::Frame<double>& frame_;
  // A scratch plant Context for the kinematics; it holds nothing between calls.
  const std::unique_ptr<drake::systems::Context<double>> scratch_;
  const int nq_;
  const Eigen::VectorXd R_AW_;
  const std::vector<int> columns_;
  const bool translational_;
  const std::shared_ptr<const NumpyLinalg> linalg_;
  drake::math::RigidTransform<double> X_WT0_;
  Eigen::VectorXd vmax_;
  const drake::systems::InputPort<double>* command_{};
  const drake::systems::InputPort<double>* robot_state_{};
};

}  // namespace impedance
