// The paper's estimator in its cumulative mode (eq. (8) over the whole
// contact from running statistics, with a change test) as a C++
// LeafSystem. Its reference is systems/cumulative_impedance_estimator.py's
// CumulativeImpedanceEstimator: the same ports, numeric parameter
// (BfgsParameters), discrete state groups, periodic event and per-sample
// steps (systems/impedance_estimator_base.py's template and
// systems/bfgs_estimator_base.py's steps around the fit), in the same order.
// The fit of each sample is cumulative.c's arithmetic, the C twin of
// systems/impedance_fit.py's cumulative_update, included here as it is.
#pragma once

#include <Python.h>
#include <errno.h>
#include <math.h>

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "drake/systems/framework/leaf_system.h"

namespace impedance {
namespace cumulative_c {
#define CUMULATIVE_ARITHMETIC_ONLY
#include "cumulative.c"
#undef CUMULATIVE_ARITHMETIC_ONLY
// The constants the plane estimator shares (the macros are undefined below).
inline constexpr double kMinGateDof = MIN_GATE_DOF;
inline constexpr double kAwaitingFit = AWAITING_FIT;
}  // namespace cumulative_c
#undef H_SIZE
#undef MIN_TEST_DOF
#undef AWAITING_FIT
#undef MIN_GATE_DOF
#undef NESTED_CHI2
#undef MAX_LAG_PRODUCT

// The exception Python's float arithmetic raises where the update's
// arithmetic failed (a float division by zero, math.sqrt of a negative
// number, x ** 2 overflowing, int() of a non-finite float): its type, its
// message, and for an overflow ERANGE (the message then strerror's). The
// bindings raise it as that Python exception.
class FloatError : public std::runtime_error {
 public:
  FloatError(PyObject* type, const char* message, bool erange)
      : std::runtime_error(message != nullptr ? message : ""), type_(type), erange_(erange) {}
  PyObject* type() const { return type_; }
  bool erange() const { return erange_; }

 private:
  PyObject* type_;
  bool erange_;
};

// Sets up the arithmetic (math.nan, math.hypot); with the GIL held, before
// the first system is made. Returns false with the Python error set.
inline bool InitializeCumulativeArithmetic() { return cumulative_c::cumulative_init() == 0; }

// The contact sample the estimators' update reads (the base's _read_sample):
// the force f, the state x = [p, p'] and the desired force fd from their
// ports; whether every entry is finite (else the sample changes nothing but
// the rejected counter).
inline bool ReadSample(const drake::systems::Context<double>& context,
                       const drake::systems::InputPort<double>& force_port,
                       const drake::systems::InputPort<double>& state_port,
                       const drake::systems::InputPort<double>& desired_port, double f[3],
                       double x[6], double fd[3]) {
  const auto& force = force_port.Eval(context);
  const auto& state = state_port.Eval(context);
  const auto& desired = desired_port.Eval(context);
  bool finite = true;
  for (int i = 0; i < 3; ++i) {
    f[i] = force[i];
    fd[i] = desired[i];
    finite = finite && std::isfinite(f[i]) && std::isfinite(fd[i]);
  }
  for (int j = 0; j < 6; ++j) {
    x[j] = state[j];
    finite = finite && std::isfinite(x[j]);
  }
  return finite;
}

class CumulativeImpedanceEstimator final : public drake::systems::LeafSystem<double> {
 public:
  // Samples every `period` from `offset`, starting from the prior
  // (initial_stiffness, initial_damping) per axis; parameters is the
  // default BfgsParameters vector; window_size sizes the (unused) window
  // group as the other modes' do; fits with k below min_stiffness are
  // rejected.
  CumulativeImpedanceEstimator(double period, double offset,
                               const Eigen::VectorXd& initial_stiffness,
                               const Eigen::VectorXd& initial_damping,
                               const Eigen::VectorXd& parameters, int window_size,
                               double min_stiffness)
      : period_(period), min_stiffness_(min_stiffness) {
    namespace c = cumulative_c;
    if (!(period > 0)) throw std::invalid_argument("period must be > 0");
    if (initial_stiffness.size() != 3 || initial_damping.size() != 3) {
      throw std::invalid_argument("initial_stiffness and initial_damping must have 3 entries");
    }
    if (!(initial_stiffness.array() > 0).all()) {
      throw std::invalid_argument("initial stiffness must be > 0");
    }
    if (parameters.size() != c::PRM_SIZE) {
      throw std::invalid_argument("parameters must have 16 entries (BfgsParameters)");
    }
    if (window_size < 1) throw std::invalid_argument("window_size must be >= 1");
    force_ = &this->DeclareVectorInputPort("measured_force", 3);
    contact_ = &this->DeclareVectorInputPort("contact", 1);
    state_ = &this->DeclareVectorInputPort("measured_state", 6);
    desired_force_ = &this->DeclareVectorInputPort("desired_force", 3);
    // Group 0, EstimateState: [k, b, p_e, p_fd, has_estimate, k_std, b_std,
    // p_e_std] per axis, the standard errors NaN (math.nan) until a fit.
    Eigen::VectorXd estimate = Eigen::VectorXd::Zero(c::EST_SIZE);
    estimate.segment<3>(c::K_X) = initial_stiffness;
    estimate.segment<3>(c::B_X) = initial_damping;
    estimate.tail(c::EST_SIZE - c::K_STD_X).setConstant(c::py_nan);
    const auto estimate_index = this->DeclareDiscreteState(estimate);
    this->DeclareStateOutputPort("estimate", estimate_index);
    const auto started = this->DeclareDiscreteState(3);
    this->DeclareStateOutputPort("estimate_started", started);
    // B^0 = I per axis, (h11, h12, h22).
    Eigen::VectorXd identity(9);
    identity << 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0;
    this->DeclareDiscreteState(identity);
    this->DeclareDiscreteState(9 * window_size);
    this->DeclareDiscreteState(static_cast<int>(c::CNT_SIZE));
    this->DeclareDiscreteState(3 * static_cast<int>(c::STATS_SIZE));
    this->DeclareDiscreteState(kFilteredSize);
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(parameters));
    const std::set<drake::systems::DependencyTicket> deps{
        this->discrete_state_ticket(estimate_index)};
    static const char* const names[] = {"stiffness", "damping", "surface_position",
                                        "virtual_desired_position", "has_estimate",
                                        "stiffness_std", "damping_std",
                                        "surface_position_std"};
    for (int q = 0; q < 8; ++q) {
      this->DeclareVectorOutputPort(
          names[q], 3,
          [q](const drake::systems::Context<double>& context,
              drake::systems::BasicVector<double>* out) {
            out->SetFromVector(context.get_discrete_state(kEstimate).value().segment<3>(3 * q));
          },
          deps);
    }
    this->DeclareVectorOutputPort(
        "estimate_std", 9,
        [](const drake::systems::Context<double>& context,
           drake::systems::BasicVector<double>* out) {
          out->SetFromVector(context.get_discrete_state(kEstimate).value().tail<9>());
        },
        deps);
    this->DeclarePeriodicDiscreteUpdateEvent(period, offset,
                                             &CumulativeImpedanceEstimator::Update);
  }

  double period() const { return period_; }
  double min_stiffness() const { return min_stiffness_; }

 private:
  // The discrete state groups.
  enum : int { kEstimate = 0, kStarted = 1, kInverseHessian = 2, kWindow = 3, kCounters = 4,
               kStatistics = 5, kFiltered = 6 };
  // The regressors' low-pass: [p (3), p' (3)] filtered, 1.0 once started.
  static constexpr int kFilteredSize = 7;

  // impedance_fit.lowpass on [p, p'] (x), its state updated; x becomes the
  // filtered [p, p'].
  static void Lowpass(Eigen::Ref<Eigen::VectorXd> filtered, double alpha, double x[6]) {
    if (filtered[6] == 0.0) {
      for (int j = 0; j < 6; ++j) filtered[j] = x[j];
    } else {
      for (int j = 0; j < 6; ++j) filtered[j] = alpha * filtered[j] + (1.0 - alpha) * x[j];
    }
    filtered[6] = 1.0;
    for (int j = 0; j < 6; ++j) x[j] = filtered[j];
  }

  // A period without contact: the contact sample counts start afresh, the
  // regressors' low-pass runs on.
  void FreeMotion(const drake::systems::Context<double>& context,
                  drake::systems::DiscreteValues<double>* next) const {
    namespace c = cumulative_c;
    auto cnt = next->get_mutable_value(kCounters);
    if (cnt[c::CONTACT_SAMPLES] != 0.0 || cnt[c::CONTACT_SAMPLES + 1] != 0.0 ||
        cnt[c::CONTACT_SAMPLES + 2] != 0.0) {
      for (int i = 0; i < 3; ++i) cnt[c::CONTACT_SAMPLES + i] = 0.0;
    }
    const double alpha = context.get_numeric_parameter(0).value()[c::LOWPASS];
    if (alpha > 0.0) {
      const auto& state = state_->Eval(context);
      double x[6];
      for (int j = 0; j < 6; ++j) {
        if (!std::isfinite(state[j])) return;
        x[j] = state[j];
      }
      Lowpass(next->get_mutable_value(kFiltered), alpha, x);
    }
  }

  // The sample (F, [p, p'], F_d), all finite, in contact; cnt the counters
  // (updated). Returns with next updated as the reference's
  // _contact_update and _update leave it.
  void ContactUpdate(const Eigen::VectorXd& prm, const double f[3], double x[6],
                     const double fd[3], double* cnt,
                     drake::systems::DiscreteValues<double>* next) const {
    namespace c = cumulative_c;
    if (prm[c::LOWPASS] > 0.0) Lowpass(next->get_mutable_value(kFiltered), prm[c::LOWPASS], x);
    const double* p = x;
    const double* v = x + 3;
    int touching[3];
    for (int i = 0; i < 3; ++i) touching[i] = f[i] != 0.0;
    double* stats = next->get_mutable_value(kStatistics).data();
    if (prm[c::REJECT_REPEATED] > 0.5 &&
        (cnt[c::CONTACT_SAMPLES] != 0.0 || cnt[c::CONTACT_SAMPLES + 1] != 0.0 ||
         cnt[c::CONTACT_SAMPLES + 2] != 0.0)) {
      bool repeated = true;  // the last F each axis's statistics took, again
      for (int r = 0; r < 3; ++r) repeated = repeated && f[r] == stats[c::STATS_SIZE * r + c::LAST_F];
      if (repeated) {
        cnt[c::REJECTED] += 1.0;
        return;
      }
    }
    double* est = next->get_mutable_value(kEstimate).data();
    if (IsOutlier(prm, est, cnt, f, p, v, touching)) {
      if (cnt[c::OUTLIERS_IN_A_ROW] < prm[c::MAX_OUTLIERS]) {
        cnt[c::REJECTED] += 1.0;
        cnt[c::OUTLIERS_IN_A_ROW] += 1.0;
        return;
      }
      // max_consecutive_outliers in a row: the environment changed; accept
      // samples until the estimate explains them again.
    } else {
      cnt[c::OUTLIERS_IN_A_ROW] = 0.0;
    }
    c::Ctx ctx = {nullptr, nullptr, 0, min_stiffness_};
    double* started = next->get_mutable_value(kStarted).data();
    for (int i = 0; i < 3; ++i) {  // impedance_fit.start_axes: eq. (9) from z0
      if (touching[i] && started[i] == 0.0) {
        est[c::PE_X + i] = p[i] - c::dv(&ctx, f[i] - est[c::B_X + i] * v[i], est[c::K_X + i]);
        started[i] = 1.0;
      }
    }
    double* h = next->get_mutable_value(kInverseHessian).data();
    const long total = c::update(&ctx, prm.data(), est, h, cnt, stats, f, p, v, touching);
    for (int i = 0; i < 3; ++i) {  // virtual_desired_positions: p_fd = p_e + F_d / k
      est[c::PFD_X + i] = est[c::PE_X + i] + c::dv(&ctx, fd[i], est[c::K_X + i]);
    }
    if (ctx.type != nullptr) throw FloatError(ctx.type, ctx.message, ctx.erange != 0);
    cnt[c::ITERATIONS] = static_cast<double>(total);
  }

  // impedance_fit.is_outlier.
  static bool IsOutlier(const Eigen::VectorXd& prm, const double* est, const double* cnt,
                        const double f[3], const double* p, const double* v,
                        const int touching[3]) {
    namespace c = cumulative_c;
    const double threshold = prm[c::OUTLIER_THRESHOLD];
    if (!(threshold > 0) || cnt[c::FITS] == 0.0) return false;
    for (int i = 0; i < 3; ++i) {
      if (touching[i] && est[c::HAS_X + i] > 0.0 &&
          std::fabs(f[i] - est[c::K_X + i] * (p[i] - est[c::PE_X + i]) -
                    est[c::B_X + i] * v[i]) > threshold) {
        return true;
      }
    }
    return false;
  }

  drake::systems::EventStatus Update(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    namespace c = cumulative_c;
    // next arrives holding the current state (Drake's contract).
    if (!(contact_->Eval(context)[0] > 0.5)) {
      FreeMotion(context, next);
      return drake::systems::EventStatus::Succeeded();
    }
    double f[3], x[6], fd[3];
    const bool finite = ReadSample(context, *force_, *state_, *desired_force_, f, x, fd);
    double* cnt = next->get_mutable_value(kCounters).data();
    if (!finite) {
      cnt[c::REJECTED] += 1.0;  // a bad sample changes nothing but that counter
    } else {
      ContactUpdate(context.get_numeric_parameter(0).value(), f, x, fd, cnt, next);
    }
    return drake::systems::EventStatus::Succeeded();
  }

  double period_, min_stiffness_;
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::InputPort<double>* contact_{};
  const drake::systems::InputPort<double>* state_{};
  const drake::systems::InputPort<double>* desired_force_{};
};

}  // namespace impedance
