"""The classic peer: recursive least squares with a forgetting factor on the
Kelvin-Voigt law written linearly, F = k p + b p' + c with c = -k p_e, the
standard on-line identification of a linear environment (the paper's
estimator with anchor "mean" fits the same model by batch least squares
over its window)."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector

from systems.impedance_estimator_base import (ImpedanceEstimatorBase, check_positive,
                                              check_positive_vector, virtual_desired_positions)
from systems.impedance_fit import (B_STD_X, B_X, HAS_X, K_STD_X, K_X, PE_STD_X, PE_X,
                                   SYM3_ENTRIES, sym3_is_positive_definite, sym3_matrices)
from systems.named_vectors import axis_fields, field_index, per_axis_view, vector

RlsParameters = namedview("RlsParameters", [
    "forgetting_factor", "noise_variance", "initial_covariance_k",
    "initial_covariance_b", "initial_covariance_c", "min_position_change",
    "min_velocity_change", "min_information", "max_normalized_trace"])
# State group 2: theta = [k, b, c] per axis; group 3: its covariance.
RlsTheta, _THETA_AXIS = per_axis_view("RlsTheta", ("k", "b", "c"))
RlsCovariance, _COV_AXIS = per_axis_view("RlsCovariance", SYM3_ENTRIES)
# State group 4: the first contact position and the last sample used.
RlsReference = namedview("RlsReference", axis_fields("p0", "p", "v"))
_P0_X, _P_X, _V_X = (field_index(RlsReference, f"{name}_x") for name in ("p0", "p", "v"))
# State group 5.
RlsCounters = namedview("RlsCounters", ["updates", "skipped", "discarded", "rejected"])
_UPDATES, _SKIPPED, _DISCARDED, _REJECTED = (
    field_index(RlsCounters, name) for name in RlsCounters.get_fields())


class RlsImpedanceEstimator(ImpedanceEstimatorBase):
    """Recursive least squares with exponential forgetting, per axis.

    .. pydrake_system::

        name: RlsImpedanceEstimator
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

    Model: F = k (p - p0) + b p' + c, linear in theta = [k, b, c] with the
      regressor phi = [p - p0, p', 1]. p0 is the axis's first contact
      position: measuring p from p0 is an exact reparametrisation of
      F = k p + b p' + c_abs (c_abs = c - k p0 = -k p_e) that keeps the
      regressor well conditioned however far the surface is from the
      origin. p_e = p0 - c / k (= -c_abs / k).
    Start: at the axis's first contact sample, theta = [k0, b0, c0] with
      c0 = F - k0 (p - p0) - b0 p' = F - b0 p' (the sample is explained
      exactly), P = diag(initial_covariance), and that sample is not used
      again as data.
    Update (covariance form, noise variance R; the usual RLS with P / R):
      P- = P / lambda                  (forgetting, trace bounded, below)
      g = P- phi, s = phi' g, K = g / (R + s)
      theta += K (F - phi' theta),  P = P- - g g' / (R + s).
    Anti-windup: a sample is skipped (theta, P untouched, not forgotten)
      when neither p nor p' moved by min_position_change / min_velocity_change
      since the last sample used (steady pressing carries no information
      about k, b and c separately), or when its information s / R is below
      min_information. Forgetting is limited so that the normalised trace
      sum_j P_jj / P0_jj never exceeds max_normalized_trace. P is stored as
      its upper triangle (symmetric by construction); an update whose P is
      not positive definite or not finite is discarded.
    Output: k, b, p_e from theta while k > 0; a theta with k <= 0 is kept
      as the least-squares state but not published (the estimate holds).

    Discrete state groups beyond the base's (0 the estimate, 1 the started axes):
      2 theta (9), RlsTheta: per axis [k, b, c] (c relative to p0, as above).
      3 covariance (18), RlsCovariance: per axis (P11, P12, P13, P22, P23,
        P33) of theta.
      4 reference (9), RlsReference: [p0 (3), p and p' of the last sample
        used (3 + 3)].
      5 counters (4), RlsCounters: [updates, samples skipped (no motion or
        no information), updates discarded or not published, rejected
        non-finite samples].
    Parameters (one vector), RlsParameters: forgetting_factor,
      noise_variance (N^2), initial_covariance (3: (N/m)^2, (N s/m)^2, N^2),
      min_position_change (m), min_velocity_change (m/s), min_information,
      max_normalized_trace.
    """

    (LAMBDA, R, P0K, P0B, P0C, MIN_DP, MIN_DV, MIN_INFO, MAX_TRACE) = (
        field_index(RlsParameters, name) for name in RlsParameters.get_fields())

    def __init__(self, period, z0, forgetting_factor=0.995, noise_variance=0.01,
                 initial_covariance=(1e12, 1e6, 1e4), min_position_change=1e-7,
                 min_velocity_change=1e-5, min_information=1e-9,
                 max_normalized_trace=3.0, offset=0.0):
        super().__init__(period, z0[0], z0[1], offset)
        if not 0.0 < float(forgetting_factor) <= 1.0:
            raise ValueError(
                f"forgetting_factor must be in (0, 1], got {forgetting_factor!r}")
        p0 = check_positive_vector("initial_covariance", initial_covariance)
        r = check_positive("noise_variance", noise_variance)
        min_dp = check_positive("min_position_change", min_position_change, True)
        min_dv = check_positive("min_velocity_change", min_velocity_change, True)
        min_info = check_positive("min_information", min_information, True)
        if not float(max_normalized_trace) >= 3.0:
            raise ValueError("max_normalized_trace must be >= 3 (the trace of "
                             f"P0 / P0), got {max_normalized_trace!r}")
        self.DeclareNumericParameter(BasicVector(vector(
            RlsParameters, forgetting_factor=forgetting_factor, noise_variance=r,
            initial_covariance_k=p0[0], initial_covariance_b=p0[1],
            initial_covariance_c=p0[2], min_position_change=min_dp,
            min_velocity_change=min_dv, min_information=min_info,
            max_normalized_trace=max_normalized_trace)))
        self._theta = int(self.DeclareDiscreteState(np.zeros(9)))
        self._covariance = int(self.DeclareDiscreteState(
            np.tile([p0[0], 0, 0, p0[1], 0, p0[2]], 3)))
        self._reference = int(self.DeclareDiscreteState(np.zeros(9)))
        self._counters = int(self.DeclareDiscreteState(np.zeros(4)))
        self._rejected = _REJECTED

    def covariances(self, context):
        """The three 3x3 covariances of theta = [k, b, c] in the context."""
        return sym3_matrices(context.get_discrete_state(self._covariance).value())

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        inv_lambda, r = 1.0 / prm[self.LAMBDA], prm[self.R]
        p0k, p0b, p0c = prm[self.P0K], prm[self.P0B], prm[self.P0C]
        min_dp, min_dv = prm[self.MIN_DP], prm[self.MIN_DV]
        min_s, max_tr = prm[self.MIN_INFO] * r, prm[self.MAX_TRACE]
        th = discrete_state.value(self._theta).tolist()
        cov = discrete_state.value(self._covariance).tolist()
        ref = discrete_state.value(self._reference).tolist()
        p, v = x[:3], x[3:]
        for i in range(3):
            fi = f[i]
            if fi == 0.0:  # this axis is not touching its surface
                continue
            pi, vi = p[i], v[i]
            j, q = _THETA_AXIS[i], _COV_AXIS[i]
            if started[i] == 0.0:  # first contact: theta0, P0 (see docstring)
                c0 = fi - est[B_X + i] * vi
                th[j] = est[K_X + i], est[B_X + i], c0
                cov[q] = p0k, 0.0, 0.0, p0b, 0.0, p0c
                ref[_P0_X + i], ref[_P_X + i], ref[_V_X + i] = pi, pi, vi
                est[PE_X + i] = pi - c0 / est[K_X + i]
                started[i] = 1.0
                continue
            if abs(pi - ref[_P_X + i]) < min_dp and abs(vi - ref[_V_X + i]) < min_dv:
                cnt[_SKIPPED] += 1.0  # no motion since the last sample used: hold
                continue
            p11, p12, p13, p22, p23, p33 = cov[q]
            tr = p11 / p0k + p22 / p0b + p33 / p0c
            a = inv_lambda if tr * inv_lambda <= max_tr else max(1.0, max_tr / tr)
            p11, p12, p13, p22, p23, p33 = (p11 * a, p12 * a, p13 * a, p22 * a,
                                            p23 * a, p33 * a)
            u = pi - ref[_P0_X + i]
            g1 = p11 * u + p12 * vi + p13
            g2 = p12 * u + p22 * vi + p23
            g3 = p13 * u + p23 * vi + p33
            s = u * g1 + vi * g2 + g3
            if not s > min_s:
                cnt[_SKIPPED] += 1.0  # the sample adds no information: hold
                continue
            k, b, c = th[j]
            inv_d = 1.0 / (r + s)
            e = (fi - (k * u + b * vi + c)) * inv_d
            k, b, c = k + g1 * e, b + g2 * e, c + g3 * e  # theta += K e
            new = (p11 - g1 * g1 * inv_d, p12 - g1 * g2 * inv_d,
                   p13 - g1 * g3 * inv_d, p22 - g2 * g2 * inv_d,
                   p23 - g2 * g3 * inv_d, p33 - g3 * g3 * inv_d)  # P- - g g'/(R + s)
            if not (math.isfinite(k + b + c) and all(map(math.isfinite, new))
                    and sym3_is_positive_definite(new)):
                cnt[_DISCARDED] += 1.0
                continue
            th[j] = k, b, c
            cov[q] = new
            ref[_P_X + i], ref[_V_X + i] = pi, vi
            cnt[_UPDATES] += 1.0
            p0 = ref[_P0_X + i]
            if k >= self.MIN_STIFFNESS and math.isfinite(p0 - c / k):
                est[K_X + i], est[B_X + i], est[PE_X + i] = k, b, p0 - c / k
                est[HAS_X + i] = 1.0
                # P is theta's covariance (R the force noise's variance); p_e =
                # p0 - c / k moves by -dc / k and by c dk / k^2.
                p11, p12, p13, p22, _, p33 = new
                gk, gc = c / (k * k), -1.0 / k
                est[K_STD_X + i], est[B_STD_X + i] = math.sqrt(p11), math.sqrt(p22)
                est[PE_STD_X + i] = math.sqrt(max(
                    gk * gk * p11 + 2.0 * gk * gc * p13 + gc * gc * p33, 0.0))
            else:
                cnt[_DISCARDED] += 1.0  # k <= 0 is not published: the estimate holds
        virtual_desired_positions(est, fd)
        discrete_state.set_value(self._theta, np.array(th))
        discrete_state.set_value(self._covariance, np.array(cov))
        discrete_state.set_value(self._reference, np.array(ref))
        return True
