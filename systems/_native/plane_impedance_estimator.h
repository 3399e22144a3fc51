// The estimator for a contact on one plane of unknown orientation (its
// normal, and along it the Kelvin-Voigt k, b and the plane's offset) as a
// C++ LeafSystem. Its reference is systems/plane_impedance_estimator.py's
// PlaneImpedanceEstimator: the same ports, numeric parameter
// (BfgsParameters), discrete state groups (BfgsEstimatorBase's and the
// plane statistics, laid out as PlaneLayout says), periodic event and
// per-sample steps (ImpedanceEstimatorBase's template, the plane's
// _contact_update), in the same order. The fits along the normal are
// cumulative.c's (fit_quadratic with its Wolfe search, the standard errors),
// through cumulative_impedance_estimator.h.
//
// The arithmetic is the Python's, expression by expression, where numpy's
// results can be reproduced:
//  * elementwise array arithmetic, dot products of three entries and a
//    3-vector times a 3 x 3 block (numpy sums them in order, x, y, z) and
//    the norm of a 3-vector (the square root of that dot product): the same
//    doubles;
//  * numpy's matrix products of matrices (the Gauss-Newton normal matrix
//    J M2 J', the tangent plane's spread, the bias tilt's map) go to
//    OpenBLAS's dgemm, whose x86-64 kernels (those the numpy wheel's
//    OpenBLAS picks on a processor with FMA) accumulate each entry as a
//    chain of fused multiply-adds in the order of the inner index, from
//    zero: MatMul does so (std::fma);
//  * numpy's matrix-vector products of nine entries (the Gauss-Newton
//    gradient, the residual's g0' M2), the pseudo-inverse (an SVD), the
//    inverse (an LU factorisation) and the eigenvalues (a tridiagonal
//    reduction) go to OpenBLAS's dgemv and LAPACK, whose blocked kernels
//    sum in an order of their own: here they are summed in order and
//    Eigen's JacobiSVD, PartialPivLU and SelfAdjointEigenSolver (on the
//    lower triangle, as eigvalsh) stand in, the same to rounding. They move
//    the plane fit (its normal, alpha, beta, the normal's standard error)
//    by a few ulps per sample, not the fits along a normal that was not
//    moved by them: until the geometric normal is accepted the published
//    estimate is the Python's to the bit (tests/test_compiled_plane_estimator.py
//    states the tolerances beyond).
// Where the Python raises (a float division by zero, math.sqrt of a
// negative number, x ** 2 overflowing) the update raises the same
// exception (FloatError) and changes nothing; where the Python's numpy
// floats give inf or NaN in the shared fit arithmetic, that raises too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "drake/systems/framework/leaf_system.h"

#include "cumulative_impedance_estimator.h"

namespace impedance {

// The plane statistics' layout (systems/plane_impedance_estimator.py's
// _N ... _IMPACT, checked by systems/compiled.py against the Python's) and
// the constants of the method.
struct PlaneLayout {
  static constexpr int kN = 0, kMean = 1, kM2 = 10, kNu = 91, kCu = 92, kNormal = 101,
                       kNormalStd = 104, kHasNormal = 105, kAlpha = 106, kBeta = 107,
                       kFit = 108, kSSum = 111, kSY = 112, kSSq = 121, kW = 122,
                       kCount = 131, kHeld = 132, kHeldOffset = 133, kTestSum = 134,
                       kTestCount = 135, kResidualVariance = 136, kHeldPoint = 137,
                       kHeldOffsetStd = 140, kImpact = 141;
  // IMPACT_TIME (s), GAUSS_NEWTON_STEPS, NO_BOUND (rad).
  static constexpr double kImpactTime = 0.1;
  static constexpr int kGaussNewtonSteps = 5;
  static constexpr double kNoBound = M_PI / 2.0;
};

// The layout and the constants by the Python's names, for the Python face's
// check.
inline std::vector<std::pair<std::string, double>> PlaneLayoutFields() {
  using L = PlaneLayout;
  return {{"_N", L::kN}, {"_MEAN", L::kMean}, {"_M2", L::kM2}, {"_NU", L::kNu},
          {"_CU", L::kCu}, {"_NORMAL", L::kNormal}, {"_NORMAL_STD", L::kNormalStd},
          {"_HAS_NORMAL", L::kHasNormal}, {"_ALPHA", L::kAlpha}, {"_BETA", L::kBeta},
          {"_FIT", L::kFit}, {"_S_SUM", L::kSSum}, {"_S_Y", L::kSY}, {"_S_SQ", L::kSSq},
          {"_W", L::kW}, {"_COUNT", L::kCount}, {"_HELD", L::kHeld},
          {"_HELD_OFFSET", L::kHeldOffset}, {"_TEST_SUM", L::kTestSum},
          {"_TEST_COUNT", L::kTestCount}, {"_RESIDUAL_VARIANCE", L::kResidualVariance},
          {"_HELD_POINT", L::kHeldPoint}, {"_HELD_OFFSET_STD", L::kHeldOffsetStd},
          {"_IMPACT", L::kImpact}, {"IMPACT_TIME", L::kImpactTime},
          {"GAUSS_NEWTON_STEPS", L::kGaussNewtonSteps}, {"NO_BOUND", L::kNoBound}};
}

class PlaneImpedanceEstimator final : public drake::systems::LeafSystem<double> {
 public:
  // The reference's constructor arguments beyond BfgsEstimatorBase's, as it
  // keeps them: initial_normal (unit), forgetting (lambda = exp(-period /
  // forgetting_time), 1.0 without), hold_normal_std (max_normal_std for 0).
  struct Settings {
    std::array<double, 3> initial_normal;
    double min_slide_speed, min_slide, max_normal_std, forgetting_time, force_bias_std;
    bool hold_plane, change_test;
    double hold_normal_std;
  };

  // Samples every `period` from `offset`, starting from the prior
  // (initial_stiffness, initial_damping) per axis; parameters is the
  // default BfgsParameters vector; window_size sizes the (unused) window
  // group as BfgsEstimatorBase does; fits with k below min_stiffness are
  // rejected.
  PlaneImpedanceEstimator(double period, double offset, const Eigen::VectorXd& initial_stiffness,
                          const Eigen::VectorXd& initial_damping,
                          const Eigen::VectorXd& parameters, int window_size,
                          double min_stiffness, const Settings& settings)
      : period_(period), min_stiffness_(min_stiffness), s_(settings) {
    namespace c = cumulative_c;
    using L = PlaneLayout;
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
    if (!(s_.forgetting_time >= 0)) throw std::invalid_argument("forgetting_time must be >= 0");
    if (!(s_.force_bias_std >= 0)) throw std::invalid_argument("force_bias_std must be >= 0");
    if (!(s_.min_slide_speed > 0 && s_.min_slide > 0 && s_.max_normal_std > 0)) {
      throw std::invalid_argument("min_slide_speed, min_slide and max_normal_std must be > 0");
    }
    if (s_.change_test && !s_.hold_plane) {
      throw std::invalid_argument("change_test needs hold_plane");
    }
    if (!(s_.hold_normal_std >= 0)) {
      throw std::invalid_argument("hold_normal_std must be >= 0 (0: max_normal_std)");
    }
    const auto& n0 = s_.initial_normal;
    const double size = std::sqrt(n0[0] * n0[0] + n0[1] * n0[1] + n0[2] * n0[2]);
    if (!(size > 0)) throw std::invalid_argument("initial_normal must be a nonzero 3-vector");
    forgetting_ = s_.forgetting_time > 0 ? std::exp(-period / s_.forgetting_time) : 1.0;
    if (s_.hold_normal_std == 0.0) s_.hold_normal_std = s_.max_normal_std;
    impact_samples_ = std::max(1, static_cast<int>(std::ceil(L::kImpactTime / period - 1e-9)));

    force_ = &this->DeclareVectorInputPort("measured_force", 3);
    contact_ = &this->DeclareVectorInputPort("contact", 1);
    state_ = &this->DeclareVectorInputPort("measured_state", 6);
    desired_force_ = &this->DeclareVectorInputPort("desired_force", 3);
    // Group 0, EstimateState, the standard errors NaN until a fit.
    Eigen::VectorXd estimate = Eigen::VectorXd::Zero(c::EST_SIZE);
    estimate.segment<3>(c::K_X) = initial_stiffness;
    estimate.segment<3>(c::B_X) = initial_damping;
    estimate.tail(c::EST_SIZE - c::K_STD_X).setConstant(c::py_nan);
    const auto estimate_index = this->DeclareDiscreteState(estimate);
    this->DeclareStateOutputPort("estimate", estimate_index);
    const auto started = this->DeclareDiscreteState(3);
    this->DeclareStateOutputPort("estimate_started", started);
    Eigen::VectorXd identity(9);  // B^0 = I per axis, (h11, h12, h22)
    identity << 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0;
    this->DeclareDiscreteState(identity);
    this->DeclareDiscreteState(9 * window_size);
    this->DeclareDiscreteState(static_cast<int>(c::CNT_SIZE));
    this->DeclareDiscreteState(3 * static_cast<int>(c::STATS_SIZE));
    this->DeclareDiscreteState(kFilteredSize);
    // Group 7, the plane statistics.
    Eigen::VectorXd plane = Eigen::VectorXd::Zero(L::kImpact + 9 * impact_samples_);
    for (int i = 0; i < 3; ++i) plane[L::kNormal + i] = n0[i] / size;
    plane[L::kNormalStd] = L::kNoBound;
    plane[L::kAlpha] = -1.0 / initial_stiffness[0];
    plane[L::kBeta] = initial_damping[0] / initial_stiffness[0];
    const auto plane_index = this->DeclareDiscreteState(plane);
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
    const std::set<drake::systems::DependencyTicket> plane_deps{
        this->discrete_state_ticket(plane_index)};
    static const std::array<std::pair<const char*, std::pair<int, int>>, 5> plane_ports{{
        {"surface_normal", {L::kNormal, 3}},
        {"surface_normal_std", {L::kNormalStd, 1}},
        {"has_surface_normal", {L::kHasNormal, 1}},
        {"estimate_position", {L::kMean + 3, 3}},
        {"has_held_plane", {L::kHeld, 1}},
    }};
    for (const auto& [name, slice] : plane_ports) {
      const auto [start, count] = slice;
      this->DeclareVectorOutputPort(
          name, count,
          [start, count](const drake::systems::Context<double>& context,
                         drake::systems::BasicVector<double>* out) {
            out->SetFromVector(context.get_discrete_state(kPlane).value().segment(start, count));
          },
          plane_deps);
    }
    this->DeclarePeriodicDiscreteUpdateEvent(period, offset, &PlaneImpedanceEstimator::Update);
  }

  double period() const { return period_; }
  double min_stiffness() const { return min_stiffness_; }
  double forgetting() const { return forgetting_; }
  int impact_samples() const { return impact_samples_; }
  const Settings& settings() const { return s_; }

 private:
  using Ctx = cumulative_c::Ctx;
  // The discrete state groups.
  enum : int { kEstimate = 0, kStarted = 1, kInverseHessian = 2, kWindow = 3, kCounters = 4,
               kStatistics = 5, kFiltered = 6, kPlane = 7 };
  static constexpr int kFilteredSize = 7;

  // -- numpy's arithmetic on small arrays -------------------------------------

  // a @ b of three entries (numpy sums in order).
  static double Dot3(const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  // C (n x m) = A (n x k) @ B (k x m), row-major with row strides lda, ldb:
  // numpy's matmul of matrices (OpenBLAS's dgemm: each entry a chain of fused
  // multiply-adds over the inner index, from zero).
  static void MatMul(int n, int k, int m, const double* a, int lda, const double* b, int ldb,
                     double* out) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) {
        double sum = 0.0;
        for (int l = 0; l < k; ++l) sum = std::fma(a[i * lda + l], b[l * ldb + j], sum);
        out[i * m + j] = sum;
      }
    }
  }

  // y (n) = A (n x k, row stride lda) @ x, summed in order.
  static void MatVec(int n, int k, const double* a, int lda, const double* x, double* out) {
    for (int i = 0; i < n; ++i) {
      double sum = a[i * lda] * x[0];
      for (int l = 1; l < k; ++l) sum = sum + a[i * lda + l] * x[l];
      out[i] = sum;
    }
  }

  // The 4 x 4 inverse of the scaled normal matrix (numpy's inv: LU with
  // partial pivoting).
  static Eigen::Matrix4d Inverse(const Eigen::Matrix4d& a) {
    return Eigen::PartialPivLU<Eigen::Matrix4d>(a).inverse();
  }

  // The smallest or largest eigenvalue of the symmetric matrix given by a's
  // lower triangle (numpy's eigvalsh, UPLO "L").
  template <int Size>
  static double Eigenvalue(const Eigen::Matrix<double, Size, Size>& a, bool largest) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Size, Size>> solver(
        a, Eigen::EigenvaluesOnly);
    return largest ? solver.eigenvalues()[Size - 1] : solver.eigenvalues()[0];
  }

  // numpy's pinv(a, rcond): the SVD's singular values above rcond times the
  // largest inverted, the others dropped.
  static Eigen::Matrix4d PseudoInverse(const Eigen::Matrix4d& a, double rcond) {
    Eigen::JacobiSVD<Eigen::Matrix4d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector4d& s = svd.singularValues();
    const double cutoff = rcond * s.maxCoeff();
    Eigen::Vector4d inverse;
    for (int i = 0; i < 4; ++i) inverse[i] = s[i] > cutoff ? 1.0 / s[i] : 0.0;
    return svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose();
  }

  // -- the method's pieces (the Python module's functions and methods) --------

  // tangent_basis: two unit vectors completing the unit normal to a
  // right-handed frame, basis[i][r] the i entry of the r-th.
  static void TangentBasis(Ctx* x, const double* normal, double basis[3][2]) {
    namespace c = cumulative_c;
    const double nx = normal[0], ny = normal[1], nz = normal[2];
    double e1[3];
    if (std::fabs(nx) < 0.9) {  // e1 = n x [1, 0, 0]
      e1[0] = 0.0, e1[1] = nz, e1[2] = -ny;
    } else {  // e1 = n x [0, 1, 0]
      e1[0] = -nz, e1[1] = 0.0, e1[2] = nx;
    }
    const double size = std::sqrt(c::p2(x, e1[0]) + c::p2(x, e1[1]) + c::p2(x, e1[2]));
    const double a = c::dv(x, e1[0], size), b = c::dv(x, e1[1], size),
                 cc = c::dv(x, e1[2], size);
    basis[0][0] = a, basis[0][1] = ny * cc - nz * b;
    basis[1][0] = b, basis[1][1] = nz * a - nx * cc;
    basis[2][0] = cc, basis[2][1] = nx * b - ny * a;
  }

  // The Gauss-Newton Jacobian rows of (two tilts, alpha, beta) at the fit:
  // [alpha e, e, beta e] per tangent vector e, [n, 0, 0], [0, 0, n]; and
  // g0 = [alpha n, n, beta n].
  static void Jacobian(const double* fit, const double basis[3][2], double alpha, double beta,
                       double jac[4][9], double g0[9]) {
    for (int i = 0; i < 3; ++i) {
      for (int r = 0; r < 2; ++r) {
        jac[r][i] = alpha * basis[i][r];
        jac[r][3 + i] = basis[i][r];
        jac[r][6 + i] = beta * basis[i][r];
      }
      jac[2][i] = fit[i], jac[2][3 + i] = 0.0, jac[2][6 + i] = 0.0;
      jac[3][i] = 0.0, jac[3][3 + i] = 0.0, jac[3][6 + i] = fit[i];
      g0[i] = alpha * fit[i], g0[3 + i] = fit[i], g0[6 + i] = beta * fit[i];
    }
  }

  // hessian = jac @ m2 @ jac' with hessian[:2, :2] += weight B' rows B, and
  // jm = jac @ m2 (for the gradient); wbt_rows = (weight B') @ rows.
  static void NormalMatrix(const double jac[4][9], const double* m2, const double basis[3][2],
                           const double* rows, double weight, double jm[36],
                           double hessian[16], double wbt_rows[6]) {
    double jac_t[9][4], wbt[2][3], correction[4];
    for (int r = 0; r < 4; ++r) {
      for (int l = 0; l < 9; ++l) jac_t[l][r] = jac[r][l];
    }
    MatMul(4, 9, 9, &jac[0][0], 9, m2, 9, jm);
    MatMul(4, 9, 4, jm, 9, &jac_t[0][0], 4, hessian);
    for (int r = 0; r < 2; ++r) {
      for (int i = 0; i < 3; ++i) wbt[r][i] = weight * basis[i][r];
    }
    MatMul(2, 3, 3, &wbt[0][0], 3, rows, 3, wbt_rows);
    MatMul(2, 3, 2, wbt_rows, 3, &basis[0][0], 2, correction);
    hessian[0] += correction[0], hessian[1] += correction[1];
    hessian[4] += correction[2], hessian[5] += correction[3];
  }

  // _projected: (s_ff, s_fp, s_fv, s_pp, s_pv, s_vv), n' (block r, c of m2) n.
  static void Projected(const double* normal, const double* m2, double s[6]) {
    static constexpr int blocks[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int q = 0; q < 6; ++q) {
      const double* block = m2 + 27 * blocks[q][0] + 3 * blocks[q][1];
      double t[3];
      for (int j = 0; j < 3; ++j) {
        t[j] = normal[0] * block[j] + normal[1] * block[9 + j] + normal[2] * block[18 + j];
      }
      s[q] = Dot3(t, normal);
    }
  }

  // surface_from_force at the means along the normal, zero slip
  // (_surface_depth); slip: y's regression d on s and s's mean, or null.
  static double SurfaceDepth(const double* normal, const double* mean, double k, double b,
                             const double* slip_d, double slip_mean) {
    double force = -Dot3(normal, mean);
    if (slip_d != nullptr) {
      force -= (-Dot3(normal, slip_d) + k * Dot3(normal, slip_d + 3) +
                b * Dot3(normal, slip_d + 6)) * slip_mean;
    }
    const double p = -Dot3(normal, mean + 3), v = -Dot3(normal, mean + 6);
    return p - (force - b * v) / k;
  }

  // _held_moments: a = (E[X X], E[X X'], E[X' X']), g = (E[F_n X], E[F_n X']),
  // *c = E[F_n F_n] about X = 0.
  static void HeldMoments(const double* normal, double offset, double n, const double* mean,
                          const double* m2, double a[3], double g[2], double* c) {
    double s[6];
    Projected(normal, m2, s);
    const double mf = -Dot3(normal, mean), mx = offset - Dot3(normal, mean + 3),
                 mv = -Dot3(normal, mean + 6);
    a[0] = s[3] / n + mx * mx, a[1] = s[4] / n + mx * mv, a[2] = s[5] / n + mv * mv;
    g[0] = s[1] / n + mf * mx, g[1] = s[2] / n + mf * mv;
    *c = s[0] / n + mf * mf;
  }

  // _add_slip: the sample y = [F, p, v]'s slip speed along `normal` into the
  // slip sums, weighted.
  static void AddSlip(double* plane, const double* y, const double* normal, double weight) {
    using L = PlaneLayout;
    const double v_n = Dot3(normal, y + 6);
    const double s = std::sqrt(cumulative_c::py_max(Dot3(y + 6, y + 6) - v_n * v_n, 0.0));
    plane[L::kSSum] += weight * s;
    const double ws = weight * s;
    for (int j = 0; j < 9; ++j) plane[L::kSY + j] += ws * y[j];
    plane[L::kSSq] += weight * s * s;
  }

  // _partial_slip: m2 with s partialled out into `partialled`, d = y's
  // regression on s and *s_mean; false (nothing written) while s does not vary.
  static bool PartialSlip(const double* plane, double n, const double* mean, const double* m2,
                          double partialled[81], double d[9], double* s_mean) {
    using L = PlaneLayout;
    const double s_ss = plane[L::kSSq] - std::pow(plane[L::kSSum], 2.0) / n;
    if (!(s_ss > 1e-12 * plane[L::kSSq])) return false;
    double cross[9];
    for (int j = 0; j < 9; ++j) cross[j] = plane[L::kSY + j] - plane[L::kSSum] * mean[j];
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < 9; ++j) partialled[9 * i + j] = m2[9 * i + j] - cross[i] * cross[j] / s_ss;
    }
    for (int j = 0; j < 9; ++j) d[j] = cross[j] / s_ss;
    *s_mean = plane[L::kSSum] / n;
    return true;
  }

  // angular_standard_error: sqrt(sigma2 trace((H^-1) on the tilts)), inf
  // while H is singular.
  static double AngularStandardError(Ctx* x, const Eigen::Matrix4d& hessian, double sigma2) {
    Eigen::Vector4d scale;
    for (int i = 0; i < 4; ++i) {
      const double h = hessian(i, i);
      scale[i] = std::sqrt(std::isnan(h) ? h : cumulative_c::py_max(h, 0.0));
      if (!(scale[i] > 0.0)) return HUGE_VAL;
    }
    Eigen::Matrix4d scaled;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) scaled(i, j) = hessian(i, j) / (scale[i] * scale[j]);
    }
    if (Eigenvalue<4>(scaled, false) < 1e-10) return HUGE_VAL;
    const Eigen::Matrix4d inverse = Inverse(scaled);
    const double c00 = inverse(0, 0) / (scale[0] * scale[0]);
    const double c11 = inverse(1, 1) / (scale[1] * scale[1]);
    return cumulative_c::sq(x, cumulative_c::py_max(sigma2, 0.0) * (c00 + c11));
  }

  // _bias_tilt: the RMS angle by which a unit bias per axis of the reading
  // turns the fitted normal (rows_by_velocity: l^2 B' W, 2 x 3).
  static double BiasTilt(const Eigen::Matrix4d& hessian, const double rows_by_velocity[6],
                         const double* normal) {
    const double x0 = normal[0], x1 = normal[1], x2 = normal[2];
    const double cross[9] = {0.0, -x2, x1, x2, 0.0, -x0, -x1, x0, 0.0};  // [n]x
    Eigen::Vector4d scale;
    for (int i = 0; i < 4; ++i) scale[i] = std::sqrt(hessian(i, i));
    Eigen::Matrix4d scaled;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) scaled(i, j) = hessian(i, j) / (scale[i] * scale[j]);
    }
    const Eigen::Matrix4d inverse = Inverse(scaled);
    double covariance[4];  // (H^-1) on the tilts, row-major
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) covariance[2 * i + j] = inverse(i, j) / (scale[i] * scale[j]);
    }
    double map[6], shift[6];
    MatMul(2, 2, 3, covariance, 2, rows_by_velocity, 3, map);
    MatMul(2, 3, 3, map, 3, cross, 3, shift);
    double sum = 0.0;
    for (int j = 0; j < 6; ++j) sum += shift[j] * shift[j];
    return std::sqrt(sum);
  }

  // -- the update ------------------------------------------------------------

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

  // A period without contact: the regressors' low-pass runs on (the moments
  // and the counts stay).
  void FreeMotion(const drake::systems::Context<double>& context,
                  drake::systems::DiscreteValues<double>* next) const {
    const double alpha = context.get_numeric_parameter(0).value()[cumulative_c::LOWPASS];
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

  // _changed: the change test on the sample y before it enters (its sum and
  // count updated in plane).
  bool Changed(const double* prm, double* plane, const double* est, const double* y,
               Ctx* x) const {
    namespace c = cumulative_c;
    using L = PlaneLayout;
    const double n = plane[L::kN];
    const double res_var = plane[L::kResidualVariance];
    if (!(res_var >= 0.0 && n >= 3.0)) return false;
    const double* normal = plane + L::kNormal;
    const double offset = plane[L::kHeldOffset];
    const double fn = -Dot3(normal, y), xx = offset - Dot3(normal, y + 3),
                 v = -Dot3(normal, y + 6);
    double a[3], g[2], cc;
    HeldMoments(normal, offset, n, plane + L::kMean, plane + L::kM2, a, g, &cc);
    const double variance =
        c::py_max(res_var, c::p2(x, prm[c::NOISE_STD])) * (1.0 + xx * xx / (n * a[0]));
    const double e = fn - est[c::K_X] * xx - est[c::B_X] * v;
    if (variance > 0.0) {
      plane[L::kTestSum] += e * e / variance;
      plane[L::kTestCount] += 1.0;
    }
    if (plane[L::kTestCount] < prm[c::CHANGE_SAMPLES]) return false;
    const bool changed = plane[L::kTestSum] > prm[c::CHANGE_THRESHOLD];
    plane[L::kTestSum] = plane[L::kTestCount] = 0.0;
    return changed;
  }

  // _fit_along: the cumulative fit of F_n = k x + b x' + c along `normal`;
  // returns the BFGS iterations.
  long FitAlong(Ctx* x, const double* prm, const double* normal, double n, const double* mean,
                const double* m2, double* est, double* h, double* cnt) const {
    namespace c = cumulative_c;
    if (n < 3.0) return 0;
    double s[6];
    Projected(normal, m2, s);
    const double cc = s[0] / n;
    const double g[2] = {s[1] / n, s[2] / n};
    const double a[3] = {s[3] / n, s[4] / n, s[5] / n};
    const double noise2 = c::p2(x, prm[c::NOISE_STD]), max_k_err = prm[c::MAX_K_ERROR];
    c::Fit fit;
    long it = 0;
    const bool fresh = est[c::HAS_X] == 0.0;
    if (!c::fit_quadratic(x, prm, a, g, cc, est[c::K_X], est[c::B_X], h, fresh, cnt, 0, n,
                          3.0, noise2, max_k_err, 0, &fit, &it)) {
      return it;
    }
    const double residual = n > 3.0 ? fit.j * n / (n - 3.0) : c::py_nan;
    const double sigma2 =
        n > 3.0 ? c::py_max(residual, noise2) : (noise2 != 0.0 ? noise2 : c::py_nan);
    if (fresh && ((noise2 == 0.0 && n < 3.0 + cumulative_c::kMinGateDof) ||
                  c::stiffness_variance(sigma2, n, a[0], &fit) > c::p2(x, max_k_err * fit.k))) {
      return it;
    }
    est[c::K_X] = fit.k;
    est[c::B_X] = fit.b;
    est[c::HAS_X] = 1.0;
    const double mp = -Dot3(normal, mean + 3), mv = -Dot3(normal, mean + 6);
    const double xe = SurfaceDepth(normal, mean, fit.k, fit.b, nullptr, 0.0);
    const double ones[3] = {1.0, 1.0, 1.0};
    double se[3];
    c::standard_errors(x, sigma2, n, a[0], a[1], a[2], fit.k, mp - xe, mv, n, ones, se);
    est[c::K_STD_X] = se[0], est[c::B_STD_X] = se[1], est[c::PE_STD_X] = se[2];
    h[0] = fit.h[0], h[1] = fit.h[1], h[2] = fit.h[2];
    cnt[c::FITS] += 1.0;
    return it;
  }

  // _fit_held: the fit of F_n = k X + b X' along the held plane; returns the
  // BFGS iterations.
  long FitHeld(Ctx* x, const double* prm, double* plane, double n, const double* mean,
               const double* m2, double* est, double* h, double* cnt) const {
    namespace c = cumulative_c;
    using L = PlaneLayout;
    if (n < 2.0) return 0;
    const double* normal = plane + L::kNormal;
    const double offset = plane[L::kHeldOffset];
    double a[3], g[2], cc;
    HeldMoments(normal, offset, n, mean, m2, a, g, &cc);
    const double noise2 = c::p2(x, prm[c::NOISE_STD]), max_k_err = prm[c::MAX_K_ERROR];
    c::Fit fit;
    long it = 0;
    if (!c::fit_quadratic(x, prm, a, g, cc, est[c::K_X], est[c::B_X], h, 0, cnt, 0, n, 0.0,
                          noise2, max_k_err, 1, &fit, &it)) {
      return it;
    }
    // b >= 0 (a passive surface): k alone with b = 0 (a rejection counted).
    if (fit.b < 0.0 && !c::fit_k_alone(x, a, g, cc, 0.0, h, cnt, &fit)) return it;
    const double dof = fit.has_rho ? 2.0 : 1.0;
    const double residual = n > dof ? fit.j * n / (n - dof) : c::py_nan;
    const double sigma2 =
        n > dof ? c::py_max(residual, noise2) : (noise2 != 0.0 ? noise2 : c::py_nan);
    if (plane[L::kResidualVariance] < 0.0 &&
        ((noise2 == 0.0 && n < dof + cumulative_c::kMinGateDof) ||
         !(c::stiffness_variance(sigma2, n, a[0], &fit) <= c::p2(x, max_k_err * fit.k)))) {
      return it;
    }
    est[c::K_X] = fit.k;
    est[c::B_X] = fit.b;
    const double mx = offset - Dot3(normal, mean + 3), mv = -Dot3(normal, mean + 6);
    const double ones[3] = {1.0, 1.0, 1.0};
    double se[3];
    c::fit_standard_errors(x, &fit, sigma2, n, a, fit.k, mx, mv, n, ones, se);
    const double k_std = se[0];
    est[c::B_STD_X] = se[1];
    // The held plane's error at the fit's mean contact position moves X by
    // delta: its offset's standard error and its normal's times the distance
    // r from the hold's mean contact point; k = F_n / X by k delta / X.
    double r[3];
    for (int i = 0; i < 3; ++i) r[i] = mean[3 + i] - plane[L::kHeldPoint + i];
    const double distance =
        std::sqrt(c::py_max(Dot3(r, r) - std::pow(Dot3(normal, r), 2.0), 0.0));
    const double delta =
        c::py_hypot2(x, plane[L::kHeldOffsetStd], distance * plane[L::kNormalStd]);
    est[c::K_STD_X] = mx > 0.0 ? c::py_hypot2(x, k_std, fit.k * delta / mx) : k_std;
    est[c::PE_STD_X] = delta;
    plane[L::kResidualVariance] = n > dof ? residual : 0.0;
    h[0] = fit.h[0], h[1] = fit.h[1], h[2] = fit.h[2];
    cnt[c::FITS] += 1.0;
    return it;
  }

  // _update_normal: Gauss-Newton on the plane fit from the last fit, its
  // angular standard error, and the geometric normal published once
  // accepted.
  void UpdateNormal(Ctx* x, double* plane, const double* mean, const double* m2) const {
    namespace c = cumulative_c;
    using L = PlaneLayout;
    const double count = plane[L::kN];
    if (count < 5.0) return;
    double fit[3] = {plane[L::kFit], plane[L::kFit + 1], plane[L::kFit + 2]};
    if (fit[0] == 0.0 && fit[1] == 0.0 && fit[2] == 0.0) {
      for (int i = 0; i < 3; ++i) fit[i] = plane[L::kNormal + i];
    }
    double alpha = plane[L::kAlpha], beta = plane[L::kBeta];
    const double* rows = plane + L::kCu;
    const double weight = c::p2(x, s_.min_slide);  // a row's sine as a residual of min_slide
    double basis[3][2], jac[4][9], g0[9], jm[36], hessian[16], wbt_rows[6];
    for (int iteration = 0; iteration < L::kGaussNewtonSteps; ++iteration) {
      TangentBasis(x, fit, basis);
      Jacobian(fit, basis, alpha, beta, jac, g0);
      NormalMatrix(jac, m2, basis, rows, weight, jm, hessian, wbt_rows);
      double gradient[4], correction[2];
      MatVec(4, 9, jm, 9, g0, gradient);
      MatVec(2, 3, wbt_rows, 3, fit, correction);
      gradient[0] += correction[0], gradient[1] += correction[1];
      double scale[4];
      bool positive = true;
      for (int i = 0; i < 4; ++i) {
        scale[i] = std::sqrt(hessian[5 * i]);
        positive = positive && scale[i] > 0.0;
      }
      if (!positive) break;
      Eigen::Matrix4d scaled;
      Eigen::Vector4d scaled_gradient;
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) scaled(i, j) = hessian[4 * i + j] / (scale[i] * scale[j]);
        scaled_gradient[i] = gradient[i] / scale[i];
      }
      const Eigen::Matrix4d pinv = PseudoInverse(scaled, 1e-10);
      double step[4];
      for (int i = 0; i < 4; ++i) {
        double sum = -pinv(i, 0) * scaled_gradient[0];
        for (int j = 1; j < 4; ++j) sum = sum + -pinv(i, j) * scaled_gradient[j];
        step[i] = sum / scale[i];
      }
      double moved[3];
      MatVec(3, 2, &basis[0][0], 2, step, moved);
      for (int i = 0; i < 3; ++i) fit[i] = fit[i] + moved[i];
      const double size = std::sqrt(Dot3(fit, fit));
      for (int i = 0; i < 3; ++i) fit[i] /= size;
      alpha = alpha + step[2];
      beta = beta + step[3];
      if (std::fabs(step[0]) < 1e-12 && std::fabs(step[1]) < 1e-12) break;
    }
    if (Dot3(fit, mean) > 0.0) {  // out of the surface: against the reading
      for (int i = 0; i < 3; ++i) fit[i] = -fit[i];
    }
    for (int i = 0; i < 3; ++i) plane[L::kFit + i] = fit[i];
    plane[L::kAlpha] = alpha;
    plane[L::kBeta] = beta;
    // The angular standard error: sigma^2 (H^-1) on the two tilts, sigma^2
    // the residual sum over count - 4 degrees of freedom.
    TangentBasis(x, fit, basis);
    Jacobian(fit, basis, alpha, beta, jac, g0);
    NormalMatrix(jac, m2, basis, rows, weight, jm, hessian, wbt_rows);
    double g0_m2[9], weighted[3], weighted_rows[3];
    for (int j = 0; j < 9; ++j) {
      double sum = g0[0] * m2[j];
      for (int l = 1; l < 9; ++l) sum = sum + g0[l] * m2[9 * l + j];
      g0_m2[j] = sum;
    }
    for (int i = 0; i < 3; ++i) weighted[i] = weight * fit[i];
    for (int j = 0; j < 3; ++j) {
      weighted_rows[j] = weighted[0] * rows[j] + weighted[1] * rows[3 + j] +
                         weighted[2] * rows[6 + j];
    }
    double g0_m2_g0 = g0_m2[0] * g0[0];
    for (int l = 1; l < 9; ++l) g0_m2_g0 = g0_m2_g0 + g0_m2[l] * g0[l];
    const double residual = c::py_max(g0_m2_g0 + Dot3(weighted_rows, fit), 0.0);
    Eigen::Matrix4d h;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) h(i, j) = hessian[4 * i + j];
    }
    double std_error = AngularStandardError(x, h, residual / (count - 4.0));
    if (s_.force_bias_std > 0.0 && plane[L::kNu] > 0.0 && std::isfinite(std_error)) {
      double wbt[2][3], rows_by_velocity[6];
      for (int r = 0; r < 2; ++r) {
        for (int i = 0; i < 3; ++i) wbt[r][i] = weight * basis[i][r];
      }
      MatMul(2, 3, 3, &wbt[0][0], 3, plane + L::kW, 3, rows_by_velocity);
      std_error = c::py_hypot2(x, std_error,
                               s_.force_bias_std * BiasTilt(h, rows_by_velocity, fit));
    }
    // The contact points' spread in the tangent plane: the largest
    // eigenvalue of T (A M2 A') T / count, A = [alpha I, I, beta I].
    double a[27], a_t[27], a_m2[27], moments[9], tangent[9], left[9], spread_matrix[9];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 9; ++j) {
        const double unit = j % 3 == i ? 1.0 : 0.0;
        a[9 * i + j] = j < 3 ? alpha * unit : (j < 6 ? unit : beta * unit);
        a_t[3 * j + i] = a[9 * i + j];
      }
    }
    MatMul(3, 9, 9, a, 9, m2, 9, a_m2);
    MatMul(3, 9, 3, a_m2, 9, a_t, 3, moments);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) tangent[3 * i + j] = (i == j ? 1.0 : 0.0) - fit[i] * fit[j];
    }
    MatMul(3, 3, 3, tangent, 3, moments, 3, left);
    MatMul(3, 3, 3, left, 3, tangent, 3, spread_matrix);
    const double spread =
        Eigenvalue<3>(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                          spread_matrix), true) / count;
    if (plane[L::kHasNormal] > 0.5 ||
        (alpha < 0.0 && std_error <= s_.max_normal_std && spread >= c::p2(x, s_.min_slide))) {
      if (plane[L::kHasNormal] < 0.5) {  // the impact's slip speeds, along the fit
        const int kept = std::min(static_cast<int>(plane[L::kCount]), impact_samples_);
        for (int i = 0; i < kept; ++i) {
          AddSlip(plane, plane + L::kImpact + 9 * i, fit,
                  std::pow(forgetting_, plane[L::kCount] - 1.0 - i));
        }
      }
      for (int i = 0; i < 3; ++i) plane[L::kNormal + i] = fit[i];
      plane[L::kNormalStd] = std_error;
      plane[L::kHasNormal] = 1.0;
    }
  }

  // _contact_update on the finite sample (F, [p, p'], F_d).
  void ContactUpdate(Ctx* x, const double* prm, const double f[3], double xs[6],
                     const double fd[3], double* est, double* started, double* cnt,
                     drake::systems::DiscreteValues<double>* next) const {
    namespace c = cumulative_c;
    using L = PlaneLayout;
    if (prm[c::LOWPASS] > 0.0) {
      // The reading went through the sensor's low-pass: so do [p, p'].
      Lowpass(next->get_mutable_value(kFiltered), prm[c::LOWPASS], xs);
    }
    double* plane = next->get_mutable_value(kPlane).data();
    double* h = next->get_mutable_value(kInverseHessian).data();
    double y[9];  // [F, p, v]
    for (int i = 0; i < 3; ++i) y[i] = f[i];
    for (int j = 0; j < 6; ++j) y[3 + j] = xs[j];
    const bool held = plane[L::kHeld] > 0.5;
    if (held && s_.change_test && est[c::HAS_X] > 0.0 && Changed(prm, plane, est, y, x)) {
      plane[L::kN] = 0.0;
      for (int j = 0; j < 9; ++j) plane[L::kMean + j] = 0.0, plane[L::kSY + j] = 0.0;
      for (int j = 0; j < 81; ++j) plane[L::kM2 + j] = 0.0;
      plane[L::kSSum] = plane[L::kSSq] = 0.0;
      plane[L::kResidualVariance] = cumulative_c::kAwaitingFit;
      cnt[c::RESTARTS] += 1.0;
    }
    // With hold_plane the forgetting starts once the plane is held.
    const double lam = held || !s_.hold_plane ? forgetting_ : 1.0;
    // Welford on [F, p, v], weighted: W+ = lam W + 1, M2+ = lam M2 + dev (y - mean+)'.
    const double n = lam * plane[L::kN] + 1.0;
    double dev[9], mean[9], after[9];
    for (int j = 0; j < 9; ++j) {
      dev[j] = y[j] - plane[L::kMean + j];
      mean[j] = plane[L::kMean + j] + dev[j] / n;
      after[j] = y[j] - mean[j];
    }
    double* m2_state = plane + L::kM2;
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < 9; ++j) m2_state[9 * i + j] = lam * m2_state[9 * i + j] + dev[i] * after[j];
    }
    plane[L::kNu] *= lam;
    for (int j = 0; j < 9; ++j) plane[L::kCu + j] *= lam, plane[L::kW + j] *= lam;
    plane[L::kN] = n;
    for (int j = 0; j < 9; ++j) plane[L::kMean + j] = mean[j];
    // The slip speed's sums, along the published normal (the impact's
    // samples kept until the geometric normal).
    plane[L::kSSum] *= lam;
    for (int j = 0; j < 9; ++j) plane[L::kSY + j] *= lam;
    plane[L::kSSq] *= lam;
    const int kept = static_cast<int>(plane[L::kCount]);
    if (plane[L::kHasNormal] > 0.5 || kept >= impact_samples_) {
      AddSlip(plane, y, plane + L::kNormal, 1.0);
    } else {
      for (int j = 0; j < 9; ++j) plane[L::kImpact + 9 * kept + j] = y[j];
    }
    plane[L::kCount] += 1.0;
    // With the geometric normal accepted both fits take s as a regressor
    // (the plane fit only without forgetting; the held fit never).
    double partialled[81], slip_d[9], slip_mean = 0.0;
    bool slip = false;
    const double* m2 = m2_state;
    const double* m2_plane = m2_state;
    if (plane[L::kHasNormal] > 0.5 && !held) {
      slip = PartialSlip(plane, n, mean, m2_state, partialled, slip_d, &slip_mean);
      if (slip) {
        m2 = partialled;
        if (forgetting_ == 1.0) m2_plane = partialled;
      }
    }
    cnt[c::CONTACT_SAMPLES] = n;
    const double* p = y + 3;
    const double f0 = f[0], f1 = f[1], f2 = f[2], v0 = xs[3], v1 = xs[4], v2 = xs[5];
    const double speed = std::sqrt(v0 * v0 + v1 * v1 + v2 * v2);
    const double size = std::sqrt(f0 * f0 + f1 * f1 + f2 * f2);
    if (speed > s_.min_slide_speed && size > 0.0) {
      const double scale = 1.0 / (size * speed);  // u = F x v / (|F| |v|): n.u = 0
      const double u[3] = {(f1 * v2 - f2 * v1) * scale, (f2 * v0 - f0 * v2) * scale,
                           (f0 * v1 - f1 * v0) * scale};
      plane[L::kNu] += 1.0;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          plane[L::kCu + 3 * i + j] += u[i] * u[j];
          plane[L::kW + 3 * i + j] += u[i] * xs[3 + j] * scale;
        }
      }
    }
    if (started[0] == 0.0) started[0] = started[1] = started[2] = 1.0;
    const bool has_normal = plane[L::kHasNormal] > 0.5;
    const double reading = std::sqrt(Dot3(mean, mean));
    if (!has_normal && reading > 0.0) {  // the mean reading's direction
      for (int i = 0; i < 3; ++i) plane[L::kNormal + i] = -mean[i] / reading;
    }
    long iterations = 0;
    double offset;
    const double* normal = plane + L::kNormal;
    if (held) {
      iterations = FitHeld(x, prm, plane, n, mean, m2_state, est, h, cnt);
      offset = plane[L::kHeldOffset];
    } else {
      iterations = FitAlong(x, prm, normal, n, mean, m2, est, h, cnt);
      UpdateNormal(x, plane, mean, m2_plane);
      const bool hold = s_.hold_plane && plane[L::kHasNormal] > 0.5 && est[c::HAS_X] > 0.0 &&
                        plane[L::kNormalStd] <= s_.hold_normal_std;
      if (hold) {  // the fit along the normal the plane is held with
        if (!slip) {
          slip = PartialSlip(plane, n, mean, m2, partialled, slip_d, &slip_mean);
          if (slip) m2 = partialled;
        }
        iterations += FitAlong(x, prm, normal, n, mean, m2, est, h, cnt);
      }
      // The plane's offset c = n.p0 (the law's at s = 0).
      offset = -SurfaceDepth(normal, mean, est[c::K_X], est[c::B_X], slip ? slip_d : nullptr,
                             slip_mean);
      if (hold) {  // held: the fit along it waits for the gate, as after a restart
        plane[L::kHeld] = 1.0;
        plane[L::kHeldOffset] = offset;
        plane[L::kResidualVariance] = cumulative_c::kAwaitingFit;
        for (int i = 0; i < 3; ++i) plane[L::kHeldPoint + i] = mean[3 + i];
        plane[L::kHeldOffsetStd] = est[c::PE_STD_X];
      }
    }
    const double along = Dot3(normal, p) - offset;
    for (int i = 0; i < 3; ++i) {
      est[c::PE_X + i] = p[i] - normal[i] * along;
      if (i > 0) {
        for (int q : {c::K_X, c::B_X, c::HAS_X, c::K_STD_X, c::B_STD_X}) est[q + i] = est[q];
      }
      est[c::PE_STD_X + i] = est[c::PE_STD_X];
    }
    const double fn = std::sqrt(fd[0] * fd[0] + fd[1] * fd[1] + fd[2] * fd[2]);
    for (int i = 0; i < 3; ++i) {  // p_fd = p_e - n |F_d| / k
      est[c::PFD_X + i] = est[c::PE_X + i] - normal[i] * fn / est[c::K_X];
    }
    cnt[c::ITERATIONS] = static_cast<double>(iterations);
  }

  drake::systems::EventStatus Update(const drake::systems::Context<double>& context,
                                     drake::systems::DiscreteValues<double>* next) const {
    namespace c = cumulative_c;
    // next arrives holding the current state (Drake's contract).
    if (!(contact_->Eval(context)[0] > 0.5)) {
      FreeMotion(context, next);
      return drake::systems::EventStatus::Succeeded();
    }
    double f[3], xs[6], fd[3];
    const bool finite = ReadSample(context, *force_, *state_, *desired_force_, f, xs, fd);
    double* cnt = next->get_mutable_value(kCounters).data();
    if (!finite) {
      cnt[c::REJECTED] += 1.0;  // a bad sample changes nothing but that counter
      return drake::systems::EventStatus::Succeeded();
    }
    Ctx x = {nullptr, nullptr, 0, min_stiffness_};
    ContactUpdate(&x, context.get_numeric_parameter(0).value().data(), f, xs, fd,
                  next->get_mutable_value(kEstimate).data(),
                  next->get_mutable_value(kStarted).data(), cnt, next);
    if (x.type != nullptr) throw FloatError(x.type, x.message, x.erange != 0);
    return drake::systems::EventStatus::Succeeded();
  }

  double period_, min_stiffness_, forgetting_{1.0};
  int impact_samples_{1};
  Settings s_;
  const drake::systems::InputPort<double>* force_{};
  const drake::systems::InputPort<double>* contact_{};
  const drake::systems::InputPort<double>* state_{};
  const drake::systems::InputPort<double>* desired_force_{};
};

}  // namespace impedance
