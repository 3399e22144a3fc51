// One axis of the point-mass plant (eqs. (1) and (2)), in plain C++ doubles:
// the unilateral Kelvin-Voigt force and the plant's step, free or pressing,
// split where the step enters or leaves contact. The arithmetic is
// systems/point_mass_plant.py's, in the order in which Drake evaluates that
// module's symbolic expressions: a sum is its constant plus its terms, each
// term times its coefficient, variables first (position, velocity, force),
// a term whose coefficient is 1 merged into the sum and one whose
// coefficient is 0 dropped.
#pragma once

#include <algorithm>
#include <utility>

namespace impedance {

// Eq. (2), unilateral: F_e = k (p - p_e) + b p' while penetrating, never
// pulling.
inline double KelvinVoigtForce(double stiffness, double damping, double surface_position,
                               double p, double v) {
  const double d = -surface_position + p;
  return d > 0 ? std::max(v * damping + d * stiffness, 0.0) : 0.0;
}

// The exact zero-order-hold step of one regime, [d, v](h) = Phi [d, v] + gamma F
// (point_mass_plant.zoh_matrices, computed by the caller).
struct ZeroOrderHold {
  double m00, m01, m10, m11, g0, g1;
};

// c_d (p - p_e) + c_v v + c_F F, summed as Drake's symbolic sum of those
// terms is evaluated.
inline double LinearInState(double p, double pe, double v, double force, double cd,
                            double cv, double cf) {
  double sum;
  if (cd == 1.0) {  // p - p_e merged: -p_e + p + c_v v + c_F F
    sum = -pe + p;
    if (cv != 0.0) sum = sum + v * cv;
    if (cf != 0.0) sum = sum + force * cf;
    return sum;
  }
  sum = 0.0;
  if (cv != 0.0) sum = sum + v * cv;
  if (cf != 0.0) sum = sum + force * cf;
  if (cd != 0.0) sum = sum + (-pe + p) * cd;
  return sum;
}

class AxisStep {
 public:
  AxisStep() = default;
  AxisStep(double stiffness, double damping, double friction, double mass, double h,
           const ZeroOrderHold& pressing, const ZeroOrderHold& free)
      : k_(stiffness), b_(damping), c_(friction), bc_(damping + friction), mass_(mass),
        h_(h), pressing_(pressing), free_(free) {}

  // [d, v] after one step from position p (surface at pe), speed v, under
  // the force held over the step; d is the penetration p - pe.
  std::pair<double, double> operator()(double p, double pe, double v, double force) const {
    const double d = -pe + p;
    const double f0 = v * b_ + d * k_;
    const double dp = LinearInState(p, pe, v, force, pressing_.m00, pressing_.m01,
                                    pressing_.g0);
    const double vp = LinearInState(p, pe, v, force, pressing_.m10, pressing_.m11,
                                    pressing_.g1);
    const double df = LinearInState(p, pe, v, force, free_.m00, free_.m01, free_.g0);
    const double vf = LinearInState(p, pe, v, force, free_.m10, free_.m11, free_.g1);
    if (Pressing(d, v)) {
      if (Pressing(dp, vp)) return {dp, vp};
      // Leaving: pressing for s h, free for the rest.
      const double s = Crossing(f0, std::min(dp * k_ + vp * b_, 0.0));
      const auto [dm, vm] = Trapezoid(d, v, force, k_, bc_, s * h_);
      return Trapezoid(dm, vm, force, 0.0, c_, (1.0 - s) * h_);
    }
    if (!Pressing(df, vf)) return {df, vf};
    // Entering: free for s h, pressing for the rest.
    const double s = d > 0 ? Crossing(f0, df * k_ + vf * b_) : Crossing(d, df);
    const auto [dm, vm] = Trapezoid(d, v, force, 0.0, c_, s * h_);
    return Trapezoid(dm, vm, force, k_, bc_, (1.0 - s) * h_);
  }

 private:
  bool Pressing(double d, double v) const { return d > 0 && v * b_ + d * k_ > 0; }

  static double Crossing(double g0, double g1) {
    return std::min(std::max(g0 / (g0 - g1), 0.0), 1.0);
  }

  std::pair<double, double> Trapezoid(double d, double v, double force, double k, double b,
                                      double h) const {
    const double a = 0.5 * h / mass_;
    const double r0 = d + 0.5 * h * v;
    const double r1 = v + a * (2.0 * force - k * d - b * v);
    const double det = 1.0 + a * b + 0.5 * h * a * k;
    return {((1.0 + a * b) * r0 + 0.5 * h * r1) / det, (r1 - a * k * r0) / det};
  }

  double k_ = 0, b_ = 0, c_ = 0, bc_ = 0, mass_ = 1, h_ = 0;
  ZeroOrderHold pressing_{}, free_{};
};

}  // namespace impedance
