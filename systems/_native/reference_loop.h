// The point-mass loop of the speed benchmark (the plant, the thresholded
// sensor and the hybrid controller with the true p_fd, no estimator) as a
// plain loop over doubles: what the same equations cost with nothing around
// them. The equations and their order are numpy_reference_loop's: the
// contact force of eq. (2), the sensor's threshold on its squared norm, the
// controller's free-space law (p_d and its derivatives by Horner) or its
// force law with the virtual damping, and the plant integrated
// semi-implicitly.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace impedance {

struct LoopGains {
  double k[3], b[3], pe[3], kp1[3], kd[3], kp2[3], bf[3], lam[3], bvmax[3], fd[3];
};

// Advances p and v (3 each) by `steps` steps of dt. c, c1, c2 hold per axis
// (row-major, `degree` columns, highest power first) the coefficients of
// p_d, p'_d and p''_d, zero-padded as numpy_reference_loop pads them.
inline void RunReferenceLoop(const LoopGains& g, const double* c, const double* c1,
                             const double* c2, int degree, double dt, double mass,
                             double beta, long steps, double* p, double* v) {
  double pfd[3];
  for (int i = 0; i < 3; ++i) pfd[i] = g.pe[i] + g.fd[i] / g.k[i];
  const double beta2 = beta * beta;
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    double f[3];
    for (int i = 0; i < 3; ++i) {
      f[i] = p[i] > g.pe[i] ? std::max(g.k[i] * (p[i] - g.pe[i]) + g.b[i] * v[i], 0.0) : 0.0;
    }
    const bool free = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] <= beta2;
    for (int i = 0; i < 3; ++i) {
      double fc;
      if (free) {
        const double* ci = c + i * degree;
        const double* c1i = c1 + i * (degree - 1);
        const double* c2i = c2 + i * (degree - 2);
        double pd = ci[0], vd = c1i[0], ad = c2i[0];
        for (int j = 1; j < degree; ++j) {
          pd = pd * t + ci[j];
          if (j < degree - 1) vd = vd * t + c1i[j];
          if (j < degree - 2) ad = ad * t + c2i[j];
        }
        fc = mass * ad - g.kp1[i] * (p[i] - pd) - g.kd[i] * (v[i] - vd);
      } else {
        fc = g.fd[i] + g.kp2[i] * (g.fd[i] - f[i]) -
             (g.bf[i] + std::min(g.lam[i] * std::fabs(p[i] - pfd[i]), g.bvmax[i])) * v[i];
      }
      v[i] = v[i] + dt * (fc - f[i]) / mass;
      p[i] = p[i] + dt * v[i];
    }
  }
}

}  // namespace impedance
