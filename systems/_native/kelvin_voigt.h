// One axis of the point-mass plant (eqs. (1) and (2)) in plain C++ doubles:
// the unilateral Kelvin-Voigt force and the exact zero-order-hold step
// within a regime (free, or pressing). The arithmetic is
// systems/point_mass_plant.py's, in the order in which Drake evaluates that
// module's symbolic expressions (DrakeSum).
#pragma once

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <utility>

namespace impedance {

// c0 + t_1 c_1 + ... + t_n c_n as Drake evaluates a symbolic sum: its
// constant, then each term times its coefficient, in the sum's order
// (variables first, by creation: position, velocity, force; then compound
// terms). A term whose coefficient is 0 is not in the sum, and a lone term
// with no constant is the product alone.
inline double DrakeSum(double c0, std::initializer_list<std::pair<double, double>> terms) {
  int n = 0;
  for (const auto& term : terms) n += term.second != 0.0;
  double sum = c0;
  for (const auto& [t, c] : terms) {
    if (c == 0.0) continue;
    if (n == 1 && c0 == 0.0) return c == 1.0 ? t : t * c;
    sum = sum + t * c;
  }
  return sum;
}

// The penetration d = p - p_e, as Drake holds it: -p_e + p (p itself at p_e = 0).
inline double Penetration(double p, double pe) { return pe == 0.0 ? p : -pe + p; }

// k d + b v, the surface's force while pressing, with d = p - p_e.
inline double SpringDamper(double k, double b, double p, double pe, double v) {
  return pe == 0.0 ? DrakeSum(0.0, {{p, k}, {v, b}})
                   : DrakeSum(0.0, {{v, b}, {Penetration(p, pe), k}});
}

// Eq. (2), unilateral: F_e = k (p - p_e) + b p' while penetrating, never
// pulling.
inline double KelvinVoigtForce(double k, double b, double pe, double p, double v) {
  return Penetration(p, pe) > 0 ? std::max(SpringDamper(k, b, p, pe, v), 0.0) : 0.0;
}

// The exact zero-order-hold step of one regime, [d, v](h) = Phi [d, v] + gamma F
// (point_mass_plant.zoh_matrices, computed by the caller).
struct ZeroOrderHold {
  double m00, m01, m10, m11, g0, g1;
};

// c_d (p - p_e) + c_v v + c_F F, summed as Drake's symbolic sum of those
// terms is: p - p_e merged into the sum when its coefficient is 1 (or when
// p_e = 0, where it is p).
inline double LinearInState(double p, double pe, double v, double force, double cd,
                            double cv, double cf) {
  if (pe == 0.0) return DrakeSum(0.0, {{p, cd}, {v, cv}, {force, cf}});
  if (cd == 1.0) return DrakeSum(-pe, {{p, 1.0}, {v, cv}, {force, cf}});
  return DrakeSum(0.0, {{v, cv}, {force, cf}, {-pe + p, cd}});
}

class AxisStep {
 public:
  AxisStep() = default;
  AxisStep(double stiffness, double damping, const ZeroOrderHold& pressing,
           const ZeroOrderHold& free)
      : k_(stiffness), b_(damping), pressing_(pressing), free_(free) {}

  // The penetration d = p - p_e and the speed after one step from position
  // p (surface at pe), speed v, under the force held over the step, when
  // the step stays in one regime (point_mass_plant.axis_step's exact
  // step); nullopt when it enters or leaves contact.
  std::optional<std::pair<double, double>> Within(double p, double pe, double v,
                                                  double force) const {
    const ZeroOrderHold& z = Pressing(Penetration(p, pe), SpringDamper(k_, b_, p, pe, v))
                                 ? pressing_ : free_;
    const double d1 = LinearInState(p, pe, v, force, z.m00, z.m01, z.g0);
    const double v1 = LinearInState(p, pe, v, force, z.m10, z.m11, z.g1);
    const bool was_pressing = &z == &pressing_;
    // k d1 + b v1 (two terms: their order does not change the sum)
    if (Pressing(d1, DrakeSum(0.0, {{d1, k_}, {v1, b_}})) != was_pressing) return std::nullopt;
    return std::make_pair(d1, v1);
  }

 private:
  // Eq. (2)'s contact regime: inside the surface and pushed by it.
  static bool Pressing(double d, double spring_damper) { return d > 0 && spring_damper > 0; }

  double k_ = 0, b_ = 0;
  ZeroOrderHold pressing_{}, free_{};
};

}  // namespace impedance
