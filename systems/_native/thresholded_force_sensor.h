// The thresholded force sensor with a real sensor's stages (Section 2 of the
// paper; docs/design.md, "The sensor model") as a C++ LeafSystem. Its
// reference is systems/thresholded_force_sensor.py's ThresholdedForceSensor:
// the same ports, numeric parameter, discrete state, events and arithmetic,
// in the same order. The seeded draws stay numpy's (sample_draws): a Python
// function hands them over in blocks of samples, kept per seed.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <stdexcept>
#include <vector>

#include "drake/systems/framework/leaf_system.h"

namespace impedance {

// SensorParameters' fields, in order.
inline const std::vector<std::string>& SensorParameterFields() {
  static const std::vector<std::string> fields{
      "threshold", "noise_std_x", "noise_std_y", "noise_std_z", "bias_x", "bias_y", "bias_z",
      "bias_walk_std_x", "bias_walk_std_y", "bias_walk_std_z", "quantum", "range", "seed",
      "spike_probability", "spike_magnitude", "dropout_probability"};
  return fields;
}

// SensorState's fields, in order; the delay line follows them.
inline const std::vector<std::string>& SensorStateFields() {
  static const std::vector<std::string> fields{
      "filter_x", "filter_y", "filter_z", "walk_x", "walk_y", "walk_z", "index",
      "noise_draw_x", "noise_draw_y", "noise_draw_z", "walk_draw_x", "walk_draw_y",
      "walk_draw_z", "dropout_draw", "spike_draw", "spike_sign_draw", "last_x", "last_y",
      "last_z", "last_contact"};
  return fields;
}

class ThresholdedForceSensor final : public drake::systems::LeafSystem<double> {
 public:
  // A block of sample_draws(seed, n) for n in [start, start + count), one
  // row of 9 per sample.
  using Draws = std::function<Eigen::MatrixXd(double seed, long start, long count)>;

  // parameters: the default SensorParameters vector; alpha the low-pass
  // coefficient (0: none); stateful whether any stage has state (else no
  // state and no event).
  ThresholdedForceSensor(const Eigen::VectorXd& parameters, double period, double offset,
                         double alpha, int delay_samples, bool nan_dropouts, bool stateful,
                         Draws draws, long block)
      : period_(period), alpha_(alpha), delay_(delay_samples), nan_dropouts_(nan_dropouts),
        stateful_(stateful), draws_(std::move(draws)), block_(block) {
    if (parameters.size() != kParameters) {
      throw std::invalid_argument("parameters must have 16 entries (SensorParameters)");
    }
    if (block_ < 1) throw std::invalid_argument("block must be >= 1");
    this->DeclareNumericParameter(drake::systems::BasicVector<double>(parameters));
    force_ = &this->DeclareVectorInputPort("force", 3);
    if (stateful_) {
      this->DeclareDiscreteState(Eigen::VectorXd::Zero(kDelay + 3 * delay_));
      this->DeclarePeriodicDiscreteUpdateEvent(period_, offset, &ThresholdedForceSensor::Sample);
      this->DeclareInitializationDiscreteUpdateEvent(&ThresholdedForceSensor::Start);
    }
    const std::set<drake::systems::DependencyTicket> deps{
        this->all_input_ports_ticket(), this->all_parameters_ticket(), this->xd_ticket()};
    reading_ = &this->DeclareVectorOutputPort("measured_force", 3,
                                              &ThresholdedForceSensor::CalcForce, deps);
    this->DeclareVectorOutputPort("contact", 1, &ThresholdedForceSensor::CalcContact, deps);
  }

  double period() const { return period_; }
  bool stateful() const { return stateful_; }

 private:
  // SensorParameters' and SensorState's entries.
  enum : int { kThreshold = 0, kNoiseStd = 1, kBias = 4, kBiasWalkStd = 7, kQuantum = 10,
               kRange = 11, kSeed = 12, kSpikeProbability = 13, kSpikeMagnitude = 14,
               kDropoutProbability = 15, kParameters = 16 };
  enum : int { kFilter = 0, kWalk = 3, kIndex = 6, kDraws = 7, kNoiseDraw = 0, kWalkDraw = 3,
               kDropoutDraw = 6, kSpikeDraw = 7, kSpikeSignDraw = 8, kLast = 16,
               kLastContact = 19, kDelay = 20 };
  using Vector3 = std::array<double, 3>;

  // The paper's criterion: every axis reads zero while ||F|| <= beta.
  static std::pair<Vector3, bool> Thresholded(const Vector3& f, double threshold) {
    const double norm = std::pow(f[0] * f[0] + f[1] * f[1] + f[2] * f[2], 0.5);
    if (norm > threshold) return {f, true};
    return {{0.0, 0.0, 0.0}, false};
  }

  // Row `index` of sample_draws(seed, index), from the kept blocks.
  const double* DrawRow(double seed, double index) const {
    auto& rows = kept_[seed];
    const long n = static_cast<long>(index);
    while (static_cast<long>(rows.size()) <= n) {
      const long start = static_cast<long>(rows.size());
      const Eigen::MatrixXd block = draws_(seed, start, block_);
      if (block.rows() != block_ || block.cols() != 9) {
        throw std::runtime_error("the draws must be a (block, 9) array");
      }
      for (long r = 0; r < block_; ++r) {
        rows.push_back({block(r, 0), block(r, 1), block(r, 2), block(r, 3), block(r, 4),
                        block(r, 5), block(r, 6), block(r, 7), block(r, 8)});
      }
    }
    return rows[n].data();
  }

  // r[n], the current sample before delay, dropout and threshold; x is the
  // state (nullptr: stateless); the new filter output goes to lowpassed.
  Vector3 Raw(const drake::systems::Context<double>& context, const Eigen::VectorXd& prm,
              const double* x, Vector3* lowpassed) const {
    const auto& u = force_->Eval(context);
    Vector3 f{u[0], u[1], u[2]};
    Vector3 bias{prm[kBias], prm[kBias + 1], prm[kBias + 2]};
    if (x != nullptr) {
      const double a = alpha_;
      const double* draws = x + kDraws;
      for (int i = 0; i < 3; ++i) {
        f[i] = a * x[kFilter + i] +
               (1.0 - a) * (f[i] + prm[kNoiseStd + i] * draws[kNoiseDraw + i]);
      }
      *lowpassed = f;
      for (int i = 0; i < 3; ++i) bias[i] = bias[i] + x[kWalk + i];
    }
    const double quantum = prm[kQuantum], limit = prm[kRange];
    if (bias[0] != 0.0 || bias[1] != 0.0 || bias[2] != 0.0) {
      for (int i = 0; i < 3; ++i) f[i] = f[i] + bias[i];
    }
    if (quantum > 0) {  // round half to even, as Python's round
      for (double& fi : f) {
        const double steps = std::nearbyint(fi / quantum);
        fi = quantum * (steps == 0.0 ? 0.0 : steps);  // Python's round gives the int 0, unsigned
      }
    }
    if (limit > 0) {
      for (double& fi : f) fi = std::min(std::max(fi, -limit), limit);
    }
    if (x != nullptr && x[kDraws + kSpikeDraw] < prm[kSpikeProbability]) {
      // a spike on every axis
      const double jump = x[kDraws + kSpikeSignDraw] < 0.5 ? prm[kSpikeMagnitude]
                                                           : -prm[kSpikeMagnitude];
      for (double& fi : f) fi = fi + jump;
    }
    return f;
  }

  // (reading, in contact) at the current sample; raw, when given, is this
  // sample's Raw.
  std::pair<Vector3, bool> Read(const drake::systems::Context<double>& context,
                                const Eigen::VectorXd& prm, const double* x,
                                const Vector3* raw) const {
    if (!stateful_) return Thresholded(Raw(context, prm, nullptr, nullptr), prm[kThreshold]);
    Vector3 f;
    if (delay_ > 0) {
      f = {x[kDelay], x[kDelay + 1], x[kDelay + 2]};  // the oldest reading in the line
    } else if (raw != nullptr) {
      f = *raw;
    } else {
      Vector3 unused;
      f = Raw(context, prm, x, &unused);
    }
    if (x[kDraws + kDropoutDraw] < prm[kDropoutProbability]) {  // a dropout
      if (nan_dropouts_) return {{NAN, NAN, NAN}, x[kLastContact] > 0.5};
      return {{x[kLast], x[kLast + 1], x[kLast + 2]}, x[kLastContact] > 0.5};
    }
    return Thresholded(f, prm[kThreshold]);
  }

  // Sample 0's draws; the filter starts settled on the first reading and
  // the delay line full of it.
  drake::systems::EventStatus Start(const drake::systems::Context<double>& context,
                                    drake::systems::DiscreteValues<double>* next) const {
    const Eigen::VectorXd& prm = context.get_numeric_parameter(0).value();
    const auto& u = force_->Eval(context);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kDelay + 3 * delay_);
    const double* draws = DrawRow(prm[kSeed], 0.0);
    for (int i = 0; i < 3; ++i) x[kFilter + i] = u[i];
    for (int j = 0; j < 9; ++j) x[kDraws + j] = draws[j];
    for (int k = 0; k < delay_; ++k) {
      for (int i = 0; i < 3; ++i) x[kDelay + 3 * k + i] = u[i];
    }
    next->set_value(0, x);
    return drake::systems::EventStatus::Succeeded();
  }

  drake::systems::EventStatus Sample(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    const Eigen::VectorXd& prm = context.get_numeric_parameter(0).value();
    const Eigen::VectorXd x = context.get_discrete_state(0).value();
    Vector3 lowpassed;
    const Vector3 raw = Raw(context, prm, x.data(), &lowpassed);
    auto [reading, contact] = Read(context, prm, x.data(), &raw);
    const double root = std::sqrt(period_);
    Eigen::VectorXd y(x.size());
    for (int i = 0; i < 3; ++i) {
      y[kFilter + i] = lowpassed[i];
      y[kWalk + i] = x[kWalk + i] + prm[kBiasWalkStd + i] * root * x[kDraws + kWalkDraw + i];
    }
    const double index = x[kIndex] + 1.0;
    y[kIndex] = index;
    const double* draws = DrawRow(prm[kSeed], index);
    for (int j = 0; j < 9; ++j) y[kDraws + j] = draws[j];
    if (!(std::isfinite(reading[0]) && std::isfinite(reading[1]) &&
          std::isfinite(reading[2]))) {  // a NaN dropout: keep the last output
      reading = {x[kLast], x[kLast + 1], x[kLast + 2]};
    }
    for (int i = 0; i < 3; ++i) y[kLast + i] = reading[i];
    y[kLastContact] = contact ? 1.0 : 0.0;
    for (int k = 0; k + 1 < delay_; ++k) {  // the line shifted, this sample's raw appended
      for (int i = 0; i < 3; ++i) y[kDelay + 3 * k + i] = x[kDelay + 3 * (k + 1) + i];
    }
    if (delay_ > 0) {
      for (int i = 0; i < 3; ++i) y[kDelay + 3 * (delay_ - 1) + i] = raw[i];
    }
    next->set_value(0, y);
    return drake::systems::EventStatus::Succeeded();
  }

  void CalcForce(const drake::systems::Context<double>& context,
                 drake::systems::BasicVector<double>* out) const {
    const Eigen::VectorXd& prm = context.get_numeric_parameter(0).value();
    const double* x = stateful_ ? context.get_discrete_state(0).value().data() : nullptr;
    const Vector3 f = Read(context, prm, x, nullptr).first;
    for (int i = 0; i < 3; ++i) (*out)[i] = f[i];
  }

  // From the (cached) reading: a thresholded reading is nonzero exactly while
  // in contact; a NaN dropout holds the last contact flag.
  void CalcContact(const drake::systems::Context<double>& context,
                   drake::systems::BasicVector<double>* out) const {
    const auto& f = reading_->Eval(context);
    bool contact;
    if (std::isnan(f[0])) {
      contact = context.get_discrete_state(0).value()[kLastContact] > 0.5;
    } else {
      contact = f[0] != 0.0 || f[1] != 0.0 || f[2] != 0.0;
    }
    (*out)[0] = contact ? 1.0 : 0.0;
  }

  double period_, alpha_;
  int delay_;
  bool nan_dropouts_, stateful_;
  Draws draws_;
  long block_;
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::OutputPort<double>* reading_{};
  mutable std::map<double, std::vector<std::array<double, 9>>> kept_;
};

}  // namespace impedance
