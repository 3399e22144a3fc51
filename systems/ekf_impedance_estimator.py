"""A peer estimator: an extended Kalman filter on x = [k, b, p_e] per axis,
the approach of Verscheure et al. (ICRA 2008)."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector

from systems.impedance_estimator_base import (ImpedanceEstimatorBase, check_positive,
                                              check_positive_vector, virtual_desired_positions)
from systems.impedance_fit import (B_STD_X, B_X, HAS_X, K_STD_X, K_X, PE_STD_X, PE_X,
                                   SYM3_ENTRIES, sym3_is_positive_definite, sym3_matrices)
from systems.named_vectors import axis_fields, field_index, per_axis_view, vector

EkfParameters = namedview("EkfParameters", [
    "process_noise_k", "process_noise_b", "process_noise_p_e", "noise_variance",
    "initial_covariance_k", "initial_covariance_b", "initial_covariance_p_e",
    "min_position_change", "min_velocity_change", "max_normalized_trace", "iterations"])
_Q_K, _Q_B, _Q_PE, _P0_K, _P0_B, _P0_PE = (
    field_index(EkfParameters, name) for name in (
        "process_noise_k", "process_noise_b", "process_noise_p_e",
        "initial_covariance_k", "initial_covariance_b", "initial_covariance_p_e"))
# State group 2: the covariance of x = [k, b, p_e] per axis.
EkfCovariance, _COV_AXIS = per_axis_view("EkfCovariance", SYM3_ENTRIES)
# State group 3: p and p' of the last sample used.
EkfLastUsed = namedview("EkfLastUsed", axis_fields("p", "v"))
_P_X, _V_X = (field_index(EkfLastUsed, f"{name}_x") for name in ("p", "v"))
# State group 4.
EkfCounters = namedview("EkfCounters", ["updates", "skipped", "discarded", "rejected"])
_UPDATES, _SKIPPED, _DISCARDED, _REJECTED = (
    field_index(EkfCounters, name) for name in EkfCounters.get_fields())


class EkfImpedanceEstimator(ImpedanceEstimatorBase):
    """An extended Kalman filter per axis on x = [k, b, p_e].

    .. pydrake_system::

        name: EkfImpedanceEstimator
        input_ports:
        - measured_force
        - contact
        - measured_state
        - desired_force
        output_ports:
        - estimate
        - stiffness
        - damping
        - surface_position
        - virtual_desired_position
        - has_estimate
        - stiffness_std
        - damping_std
        - surface_position_std
        - estimate_std
        - estimate_started

    Ports as ImpedanceEstimatorBase's.

    Process model: a random walk, x+ = x + w, w ~ N(0, diag(process_noise))
      per sample used.
    Measurement model: F = h(x) = k (p - p_e) + b p' + v, v ~ N(0, R), with
      the Jacobian H = [p - p_e, p', -k].
    Start: at the axis's first contact sample x = [k0, b0, p_e0] with p_e0
      from eq. (9), p_e0 = p - (F - b0 p') / k0, and P = diag(
      initial_covariance); that sample is not used again as data.
    Step: P- = P + Q (trace bounded, below); S = H P- H' + R; K = P- H' / S;
      x+ = x + K (F - h(x)); Joseph form P = (I - K H) P- (I - K H)' + K R K'
      (stored as its upper triangle, so symmetric by construction). With
      iterations > 1 it is the iterated EKF: the measurement is relinearised
      about the updated x (Gauss-Newton on the same prior and sample).
    Anti-windup: a sample is skipped altogether (neither prediction nor
      update, so the random walk cannot inflate P) when neither p nor p'
      moved by min_position_change / min_velocity_change since the last
      sample used: steady pressing cannot separate k from p_e. Q is added
      only as far as the normalised trace sum_j P_jj / P0_jj stays at most
      max_normalized_trace. A step whose x has k <= 0, or whose x or P is not
      finite, or whose P is not positive definite, is discarded (the
      estimate holds).

    Discrete state groups beyond the base's (0 the estimate, which holds x,
    1 the started axes):
      2 covariance (18), EkfCovariance: per axis (P11, P12, P13, P22, P23,
        P33) of x.
      3 last_used (6), EkfLastUsed: p and p' of the last sample used (3 + 3).
      4 counters (4), EkfCounters: [updates, samples skipped for no motion,
        steps discarded, rejected non-finite samples].
    Parameters (one vector), EkfParameters: process_noise (3: (N/m)^2,
      (N s/m)^2, m^2 per sample), noise_variance R (N^2), initial_covariance
      (3), min_position_change (m), min_velocity_change (m/s),
      max_normalized_trace, iterations.
    """

    # The first index of process_noise and of initial_covariance, and the
    # scalars' indices, in EkfParameters.
    Q0, R, P0, MIN_DP, MIN_DV, MAX_TRACE, ITERATIONS = (
        field_index(EkfParameters, name) for name in (
            "process_noise_k", "noise_variance", "initial_covariance_k",
            "min_position_change", "min_velocity_change", "max_normalized_trace",
            "iterations"))

    def __init__(self, period, z0, process_noise=(1e2, 1e-2, 1e-13),
                 noise_variance=0.01, initial_covariance=(1e10, 1e4, 1e-4),
                 min_position_change=1e-7, min_velocity_change=1e-5,
                 max_normalized_trace=3.0, iterations=1, offset=0.0):
        super().__init__(period, z0[0], z0[1], offset)
        q = np.asarray(process_noise, float).reshape(-1)
        if q.shape != (3,) or not np.all(np.isfinite(q)) or not np.all(q >= 0):
            raise ValueError(
                f"process_noise must be 3 finite values >= 0, got {process_noise!r}")
        r = check_positive("noise_variance", noise_variance)
        p0 = check_positive_vector("initial_covariance", initial_covariance)
        min_dp = check_positive("min_position_change", min_position_change, True)
        min_dv = check_positive("min_velocity_change", min_velocity_change, True)
        if not float(max_normalized_trace) >= 3.0:
            raise ValueError("max_normalized_trace must be >= 3 (the trace of "
                             f"P0 / P0), got {max_normalized_trace!r}")
        if int(iterations) != iterations or not 1 <= iterations <= 20:
            raise ValueError(f"iterations must be an integer in [1, 20], got {iterations!r}")
        self.DeclareNumericParameter(BasicVector(vector(
            EkfParameters, process_noise_k=q[0], process_noise_b=q[1],
            process_noise_p_e=q[2], noise_variance=r, initial_covariance_k=p0[0],
            initial_covariance_b=p0[1], initial_covariance_p_e=p0[2],
            min_position_change=min_dp, min_velocity_change=min_dv,
            max_normalized_trace=max_normalized_trace, iterations=iterations)))
        self._covariance = int(self.DeclareDiscreteState(
            np.tile([p0[0], 0, 0, p0[1], 0, p0[2]], 3)))
        self._last_used = int(self.DeclareDiscreteState(np.zeros(6)))
        self._counters = int(self.DeclareDiscreteState(np.zeros(4)))
        self._rejected = _REJECTED

    def covariances(self, context):
        """The three 3x3 covariances of x = [k, b, p_e] in the context."""
        return sym3_matrices(context.get_discrete_state(self._covariance).value())

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        q1, q2, q3, r = prm[_Q_K], prm[_Q_B], prm[_Q_PE], prm[self.R]
        p01, p02, p03 = prm[_P0_K], prm[_P0_B], prm[_P0_PE]
        min_dp, min_dv = prm[self.MIN_DP], prm[self.MIN_DV]
        max_tr, iterations = prm[self.MAX_TRACE], int(prm[self.ITERATIONS])
        tr_q = q1 / p01 + q2 / p02 + q3 / p03
        cov = discrete_state.value(self._covariance).tolist()
        last = discrete_state.value(self._last_used).tolist()
        p, v = x[:3], x[3:]
        for i in range(3):
            fi = f[i]
            if fi == 0.0:  # this axis is not touching its surface
                continue
            pi, vi = p[i], v[i]
            q = _COV_AXIS[i]
            if started[i] == 0.0:  # first contact: x0 with eq. (9), P0
                est[PE_X + i] = pi - (fi - est[B_X + i] * vi) / est[K_X + i]
                started[i] = 1.0
                cov[q] = p01, 0.0, 0.0, p02, 0.0, p03
                last[_P_X + i], last[_V_X + i] = pi, vi
                continue
            if abs(pi - last[_P_X + i]) < min_dp and abs(vi - last[_V_X + i]) < min_dv:
                cnt[_SKIPPED] += 1.0  # no motion since the last sample used: hold
                continue
            # Prediction, random walk: P- = P + a Q, a <= 1 bounding the trace.
            a11, a12, a13, a22, a23, a33 = cov[q]
            tr = a11 / p01 + a22 / p02 + a33 / p03
            if tr + tr_q <= max_tr:
                a = 1.0
            else:
                a = max(0.0, (max_tr - tr) / tr_q) if tr_q > 0.0 else 0.0
            a11, a22, a33 = a11 + a * q1, a22 + a * q2, a33 + a * q3
            k0, b0, pe0 = est[K_X + i], est[B_X + i], est[PE_X + i]
            k, b, pe = k0, b0, pe0
            for _ in range(iterations):  # iterated EKF; one pass is the EKF
                h1, h2, h3 = pi - pe, vi, -k  # H at the linearisation point
                g1 = a11 * h1 + a12 * h2 + a13 * h3  # P- H'
                g2 = a12 * h1 + a22 * h2 + a23 * h3
                g3 = a13 * h1 + a23 * h2 + a33 * h3
                s = h1 * g1 + h2 * g2 + h3 * g3 + r  # S = H P- H' + R
                c1, c2, c3 = g1 / s, g2 / s, g3 / s  # Kalman gain K
                # innovation about the linearisation point (x0 - x_j term of
                # the iterated EKF vanishes in the first pass)
                e = (fi - (k * (pi - pe) + b * vi)
                     - (h1 * (k0 - k) + h2 * (b0 - b) + h3 * (pe0 - pe)))
                k, b, pe = k0 + c1 * e, b0 + c2 * e, pe0 + c3 * e
            # Joseph form: P = A P- A' + R K K', A = I - K H.
            m11, m12, m13 = 1.0 - c1 * h1, -c1 * h2, -c1 * h3
            m21, m22, m23 = -c2 * h1, 1.0 - c2 * h2, -c2 * h3
            m31, m32, m33 = -c3 * h1, -c3 * h2, 1.0 - c3 * h3
            n11 = m11 * a11 + m12 * a12 + m13 * a13  # N = A P-
            n12 = m11 * a12 + m12 * a22 + m13 * a23
            n13 = m11 * a13 + m12 * a23 + m13 * a33
            n21 = m21 * a11 + m22 * a12 + m23 * a13
            n22 = m21 * a12 + m22 * a22 + m23 * a23
            n23 = m21 * a13 + m22 * a23 + m23 * a33
            n31 = m31 * a11 + m32 * a12 + m33 * a13
            n32 = m31 * a12 + m32 * a22 + m33 * a23
            n33 = m31 * a13 + m32 * a23 + m33 * a33
            new = (n11 * m11 + n12 * m12 + n13 * m13 + r * c1 * c1,
                   n11 * m21 + n12 * m22 + n13 * m23 + r * c1 * c2,
                   n11 * m31 + n12 * m32 + n13 * m33 + r * c1 * c3,
                   n21 * m21 + n22 * m22 + n23 * m23 + r * c2 * c2,
                   n21 * m31 + n22 * m32 + n23 * m33 + r * c2 * c3,
                   n31 * m31 + n32 * m32 + n33 * m33 + r * c3 * c3)
            if not (k >= self.MIN_STIFFNESS and math.isfinite(k + b + pe)
                    and all(map(math.isfinite, new)) and sym3_is_positive_definite(new)):
                cnt[_DISCARDED] += 1.0  # discarded: x and P hold
                continue
            est[K_X + i], est[B_X + i], est[PE_X + i] = k, b, pe
            est[HAS_X + i] = 1.0
            # P is x's covariance (R the force noise's variance).
            est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = (
                math.sqrt(new[0]), math.sqrt(new[3]), math.sqrt(new[5]))
            cov[q] = new
            last[_P_X + i], last[_V_X + i] = pi, vi
            cnt[_UPDATES] += 1.0
        virtual_desired_positions(est, fd)
        discrete_state.set_value(self._covariance, np.array(cov))
        discrete_state.set_value(self._last_used, np.array(last))
        return True
