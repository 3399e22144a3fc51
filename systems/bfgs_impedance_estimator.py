"""The paper's estimator (Section 3, Algorithm 1): BFGS with a Wolfe line
search on z = [k, b] per axis, and the surface position from eq. (9)."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector

from systems.bfgs import bfgs_minimize, is_positive_definite
from systems.impedance_estimator_base import (B_STD_X, B_X, HAS_X, K_STD_X, K_X, PE_STD_X,
                                              PE_X, ImpedanceEstimatorBase)
from systems.named_vectors import axis_fields, axis_slice, field_index, per_axis_view, vector

# The estimator's modes and the windowed mode's anchors (see the class).
MODES = ("windowed", "paper_literal")
ANCHORS = ("newest", "mean")

BfgsParameters = namedview("BfgsParameters", [
    "delta1", "delta2", "epsilon", "max_iterations", "min_position_excitation",
    "min_velocity_excitation", "min_decorrelation", "force_noise_std",
    "max_stiffness_error", "outlier_threshold", "max_consecutive_outliers",
    "anchor_mean", "reject_repeated_readings"])
# State group 1: B^-1 per axis, (h11, h12, h22).
InverseHessian, _H_AXIS = per_axis_view("InverseHessian", ("h11", "h12", "h22"))
# State group 3.
BfgsCounters = namedview("BfgsCounters", axis_fields("contact_samples") + [
    "fits", "iterations", "rejected", "outliers_in_a_row"])

# Indices and slices for the per-sample code (systems.named_vectors).
(_DELTA1, _DELTA2, _EPSILON, _MAX_ITERATIONS, _MIN_DP, _MIN_DV, _MIN_DECORRELATION,
 _NOISE_STD, _MAX_K_ERROR, _OUTLIER_THRESHOLD, _MAX_OUTLIERS, _ANCHOR_MEAN,
 _REJECT_REPEATED) = (field_index(BfgsParameters, name)
                      for name in BfgsParameters.get_fields())
_CONTACT_SAMPLES = axis_slice(BfgsCounters, "contact_samples")
_FITS, _ITERATIONS, _REJECTED, _OUTLIERS_IN_A_ROW = (
    field_index(BfgsCounters, name)
    for name in ("fits", "iterations", "rejected", "outliers_in_a_row"))
# The window's rows: the x row of F, p and p' (axis i's is that + i).
_F_ROW, _P_ROW, _V_ROW = 0, 3, 6


def surface_from_force(p, v, force, k, b):
    """Eq. (9): p_e = p - (F - b p') / k."""
    return p - (force - b * v) / k


def standard_errors(sigma2, n, a11, a12, a22, k, depth, v, anchor_samples):
    """Least-squares standard errors of (k, b, p_e) for the fit of
    F = k p + b p' + c with residual variance sigma2, where n A, A = [[a11,
    a12], [a12, a22]], is the sum of the outer products of the position and
    velocity differences to the anchor, and the anchor (depth p - p_e,
    velocity v) is the mean of anchor_samples samples. (k, b) have
    covariance sigma2 (n A)^-1; p_e = p - (F - b p') / k (eq. 9) at the anchor
    moves with its F (sigma2 / anchor_samples; about the means uncorrelated
    with the slopes), with k (by depth / k) and with b (by v / k)."""
    det = a11 * a22 - a12 * a12
    if not (n > 0 and det > 0 and k > 0):
        return math.nan, math.nan, math.nan
    s = sigma2 / (n * det)
    vk, vkb, vb = s * a22, -s * a12, s * a11
    gk, gb = depth / k, v / k
    vpe = sigma2 / (anchor_samples * k * k) + gk * gk * vk + 2.0 * gk * gb * vkb + gb * gb * vb
    return math.sqrt(vk), math.sqrt(vb), math.sqrt(max(vpe, 0.0))


class BfgsImpedanceEstimator(ImpedanceEstimatorBase):
    """Algorithm 1, started at the first contact sample, in one of two modes
    (MODES).

    .. pydrake_system::

        name: BfgsImpedanceEstimator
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

    Ports as ImpedanceEstimatorBase's.

    paper_literal: the cost of eq. (8) at the newest sample alone, with p_e
      moved by eq. (9) after every BFGS step (Algorithm 1's lines 6-7) and
      B^0 = I in physical units, as printed. One sample cannot separate k
      from p_e: this mode settles on a pair that explains the current force
      (docs/design.md, "Algorithm 1 as printed cannot identify k and p_e").
    windowed (default): eq. (8) averaged over the last `window` contact
      samples with p_e eliminated by eq. (9) at the newest sample N:
        r_i = (F_i - F_N) - k (p_i - p_N) - b (p'_i - p'_N),
        J(z) = mean_i r_i^2,
      a convex quadratic in z = [k, b] (docs/design.md, "The windowed
      cost"). With anchor (one of ANCHORS) "mean" the differences are taken
      to the window's mean instead of its newest sample, and eq. (9) is
      applied to the window's means: the least-squares fit of
      F = k p + b p' + c with an intercept, which does not carry the newest
      sample's noise into every residual and into p_e (its noise falls as
      1 / sqrt(window)). BFGS runs in variables scaled so that the Hessian
      has a unit diagonal (where B^0 = I is meaningful); B^-1 is kept in
      physical units in the state and carried from sample to sample. Then
      p_e follows from eq. (9) at sample N (or at the means). While the
      window cannot identify (k, b) (fewer than three samples, too little
      motion, position and velocity changes too nearly proportional, or a
      least-squares standard error of k above max_stiffness_error times k,
      with the residual noise taken as the fit's own and at least
      force_noise_std) the estimate is held.

    With reject_repeated_readings (windowed mode), a reading equal on every
    axis to the last one the window took is rejected (counted) as stale: a
    sensor that repeats its last sample pairs an old force with new
    kinematics; a noisy sensor never repeats itself exactly, and at rest a
    repeat carries nothing new.

    A sample whose force the current estimate misses by more than
    outlier_threshold on a touching axis is rejected as a spike (counted);
    after max_consecutive_outliers in a row the environment is taken to have
    changed and samples are accepted until the estimate explains them again.

    Both modes stop after max_iterations or when the gradient norm is at
    most epsilon: in the literal mode the gradient of eq. (11) in physical
    units, as printed; in the windowed mode the scaled gradient relative to
    its size at z = 0 (epsilon is then a relative tolerance, independent of
    how much the window moves). Both reject samples that are not finite and
    fits with k <= 0 (holding the previous estimate), and keep B^-1
    symmetric positive definite (the BFGS update is applied only when
    y's > 0).

    Discrete state groups beyond the base's estimate:
      1 inverse_hessian (9), InverseHessian: per axis (h11, h12, h22) of B^-1.
      2 window (9 * window): rows [F_xyz, p_xyz, p'_xyz] x sample, newest last.
      3 counters (7), BfgsCounters: [contact samples in the window per axis
        (3), fits, BFGS iterations of the last update (sum over axes),
        rejected samples (non-finite, outliers, fits with k <= 0), outliers
        in a row].
    Parameters (one vector), BfgsParameters: delta1, delta2, epsilon,
      max_iterations, min_position_excitation (m), min_velocity_excitation
      (m/s), min_decorrelation (1 - rho^2 of the position and velocity
      changes), force_noise_std (N), max_stiffness_error (relative),
      outlier_threshold (N, 0 = off), max_consecutive_outliers, anchor_mean
      (0 = newest, 1 = mean), reject_repeated_readings (0 or 1).
    """

    def __init__(self, period, z0, delta1=0.1, delta2=0.5, epsilon=1e-3,
                 mode="windowed", window=20, max_iterations=50,
                 min_position_excitation=1e-7, min_velocity_excitation=1e-5,
                 min_decorrelation=1e-6, force_noise_std=0.0, max_stiffness_error=0.05,
                 offset=0.0, outlier_threshold=0.0, max_consecutive_outliers=5,
                 anchor="newest", reject_repeated_readings=False):
        super().__init__(period, z0[0], z0[1], offset)
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}")
        if not 0 < delta1 <= delta2 < 1:
            raise ValueError("need 0 < delta1 <= delta2 < 1")
        self.mode = mode
        self._w = int(window) if mode == "windowed" else 1
        if self._w < 3 and mode == "windowed":
            raise ValueError("window must be >= 3")
        if anchor not in ANCHORS:
            raise ValueError(f"anchor must be one of {ANCHORS}")
        self.DeclareNumericParameter(BasicVector(vector(
            BfgsParameters, delta1=delta1, delta2=delta2, epsilon=epsilon,
            max_iterations=max_iterations, min_position_excitation=min_position_excitation,
            min_velocity_excitation=min_velocity_excitation,
            min_decorrelation=min_decorrelation, force_noise_std=force_noise_std,
            max_stiffness_error=max_stiffness_error, outlier_threshold=outlier_threshold,
            max_consecutive_outliers=max_consecutive_outliers,
            anchor_mean=float(anchor == "mean"),
            reject_repeated_readings=float(bool(reject_repeated_readings)))))
        self._inverse_hessian = int(self.DeclareDiscreteState(  # B^0 = I
            np.tile([1.0, 0.0, 1.0], 3)))
        self._window = int(self.DeclareDiscreteState(np.zeros(9 * self._w)))
        self._counters = int(self.DeclareDiscreteState(
            np.zeros(len(BfgsCounters.get_fields()))))
        # _valid[c]: which differences to the newest sample belong to the last
        # c samples (a constant table, not state).
        self._valid = np.arange(1 - self._w, 0)[None, :] >= 1 - np.arange(self._w + 1)[:, None]
        # _valid_all[c]: which samples of the window are the last c.
        self._valid_all = (np.arange(1 - self._w, 1)[None, :]
                           >= 1 - np.arange(self._w + 1)[:, None])

    # -- the periodic update -------------------------------------------------

    def _update(self, context, discrete_state):
        contact = self._contact.Eval(context)[0] > 0.5
        # discrete_state arrives holding the current state (Drake's contract).
        counters = discrete_state.value(self._counters)
        if not contact:
            if counters[_CONTACT_SAMPLES].any():  # contact lost: the windows start afresh
                cnt = counters.copy()
                cnt[_CONTACT_SAMPLES] = 0.0
                discrete_state.set_value(self._counters, cnt)
            return
        sample = self._finite_sample(context, discrete_state, self._counters, _REJECTED)
        if sample is None:
            return
        f, x, _ = sample
        prm = context.get_numeric_parameter(0).value().tolist()
        est = discrete_state.value(self._estimate).tolist()
        h = discrete_state.value(self._inverse_hessian).tolist()
        cnt = counters.tolist()
        p, v = x[:3], x[3:]
        # An axis whose reading is zero while another axis is in contact is
        # not touching its own surface: its sample is not contact data.
        touching = [fi != 0.0 for fi in f]
        if (prm[_REJECT_REPEATED] > 0.5 and self.mode == "windowed"
                and any(cnt[_CONTACT_SAMPLES])):
            window = discrete_state.get_vector(self._window)  # rows of w samples, newest last
            w = self._w
            if all(f[r] == window.GetAtIndex((_F_ROW + r) * w + w - 1) for r in range(3)):
                # a stale sample: the last reading again
                cnt[_REJECTED] += 1.0
                discrete_state.set_value(self._counters, np.array(cnt))
                return
        if self._is_outlier(prm, est, cnt, f, p, v, touching):
            if cnt[_OUTLIERS_IN_A_ROW] < prm[_MAX_OUTLIERS]:
                cnt[_REJECTED] += 1.0
                cnt[_OUTLIERS_IN_A_ROW] += 1.0
                discrete_state.set_value(self._counters, np.array(cnt))
                return
            # max_consecutive_outliers in a row: the environment changed;
            # accept samples until the estimate explains them again.
        else:
            cnt[_OUTLIERS_IN_A_ROW] = 0.0
        started = discrete_state.value(self._started).tolist()
        for i in range(3):
            if touching[i] and started[i] == 0.0:  # first contact: eq. (9) from z0
                est[PE_X + i] = surface_from_force(p[i], v[i], f[i], est[K_X + i],
                                                   est[B_X + i])
                started[i] = 1.0
        discrete_state.set_value(self._started, np.array(started))
        if self.mode == "windowed":
            iterations = self._update_windowed(context, discrete_state, prm, est, h, cnt,
                                               f, p, v, touching)
        else:
            iterations = self._update_literal(prm, est, h, cnt, f, p, v, touching)
        cnt[_ITERATIONS] = iterations
        self._store_estimate(context, discrete_state, est)
        discrete_state.set_value(self._inverse_hessian, np.array(h))
        discrete_state.set_value(self._counters, np.array(cnt))

    @staticmethod
    def _is_outlier(prm, est, cnt, f, p, v, touching):
        """A sample the current estimate (once fitted) misses by more than
        outlier_threshold on a touching axis."""
        threshold = prm[_OUTLIER_THRESHOLD]
        if not threshold > 0 or cnt[_FITS] == 0.0:
            return False
        return any(touching[i] and est[HAS_X + i] > 0.0
                   and abs(f[i] - est[K_X + i] * (p[i] - est[PE_X + i])
                           - est[B_X + i] * v[i]) > threshold
                   for i in range(3))

    def _update_literal(self, prm, est, h, cnt, f, p, v, touching):
        delta1, delta2, eps = prm[_DELTA1], prm[_DELTA2], prm[_EPSILON]
        max_it = int(prm[_MAX_ITERATIONS])
        total = 0
        for i in range(3):
            if not touching[i]:
                continue
            fi, pi, vi = f[i], p[i], v[i]
            pe = [est[PE_X + i]]

            def cost_at(p_e):
                dp = pi - p_e

                def cost(z):  # eq. (8) and its gradient, eq. (11)
                    r = fi - z[0] * dp - z[1] * vi
                    return r * r, (-2.0 * r * dp, -2.0 * r * vi)
                return cost

            def recost(z):  # Algorithm 1, lines 6-7
                if z[0] >= self.MIN_STIFFNESS:
                    pe[0] = surface_from_force(pi, vi, fi, z[0], z[1])
                return cost_at(pe[0])

            hi = tuple(h[_H_AXIS[i]])
            z, hi, it = bfgs_minimize(cost_at(pe[0]), (est[K_X + i], est[B_X + i]), hi,
                                      delta1, delta2, eps, max_it, recost=recost)
            total += it
            if not (z[0] >= self.MIN_STIFFNESS and all(map(math.isfinite, z + hi))):
                cnt[_REJECTED] += 1.0
                continue
            est[K_X + i], est[B_X + i], est[PE_X + i] = z[0], z[1], pe[0]
            est[HAS_X + i] = 1.0
            h[_H_AXIS[i]] = hi
        return total

    def _update_windowed(self, context, discrete_state, prm, est, h, cnt, fN, pN, vN,
                         touching):
        w = self._w
        window = discrete_state.value(self._window).reshape(9, w)
        new = np.empty((9, w))
        new[:, :-1] = window[:, 1:]
        new[:, -1] = fN + pN + vN  # the rows' order: F, p, p'
        discrete_state.set_value(self._window, new.reshape(-1))
        contact_samples = cnt[_CONTACT_SAMPLES]
        for i in range(3):  # per axis, how many of the newest samples are contact data
            contact_samples[i] = float(min(int(contact_samples[i]) + 1, w)) \
                if touching[i] else 0.0
        cnt[_CONTACT_SAMPLES] = contact_samples
        if max(contact_samples) < 3:
            return 0
        full = min(contact_samples) >= w
        rows = [int(c) for c in contact_samples] * 3  # each row's count of contact samples
        if prm[_ANCHOR_MEAN] > 0.5:  # anchor = mean: differences to the window's means
            if full:
                anchor = new.mean(axis=1)
                d = new - anchor[:, None]
            else:  # each axis's contact samples only
                valid = self._valid_all[rows]
                anchor = (new * valid).sum(axis=1) / np.maximum(rows, 1)
                d = (new - anchor[:, None]) * valid
        else:
            anchor = new[:, -1]
            d = new[:, :-1] - new[:, -1:]  # differences to the newest sample N
            if not full:  # keep each axis's contact samples only
                d *= self._valid[rows]
        fa, pa, va = anchor[_F_ROW:_F_ROW + 3], anchor[_P_ROW:_P_ROW + 3], \
            anchor[_V_ROW:_V_ROW + 3]
        # Gram matrix of the rows [dF_xyz, dp_xyz, dp'_xyz] (one BLAS call).
        gram = (d @ d.T).tolist()
        delta1, delta2, eps = prm[_DELTA1], prm[_DELTA2], prm[_EPSILON]
        max_it = int(prm[_MAX_ITERATIONS])
        min_dp, min_dv, min_decorr = prm[_MIN_DP] ** 2, prm[_MIN_DV] ** 2, \
            prm[_MIN_DECORRELATION]
        noise2, max_k_err = prm[_NOISE_STD] ** 2, prm[_MAX_K_ERROR]
        total = 0
        for i in range(3):
            n = contact_samples[i] - 1.0
            if n < 2.0:
                continue  # fewer than three contact samples: nothing to fit yet
            fi, pi, vi = gram[_F_ROW + i], gram[_P_ROW + i], gram[_V_ROW + i]
            c, g1, g2 = fi[_F_ROW + i] / n, fi[_P_ROW + i] / n, fi[_V_ROW + i] / n
            a11, a12, a22 = pi[_P_ROW + i] / n, pi[_V_ROW + i] / n, vi[_V_ROW + i] / n
            if a11 < min_dp or a22 < min_dv:
                continue  # too little motion in the window to identify (k, b): hold
            rho = a12 / math.sqrt(a11 * a22)
            if 1.0 - rho * rho < min_decorr:
                continue  # position and velocity changes nearly proportional: hold

            def cost(z):  # mean r_i^2 up to a constant, and its gradient
                k, b = z
                ak = a11 * k + a12 * b
                ab = a12 * k + a22 * b
                return (k * ak + b * ab - 2.0 * (g1 * k + g2 * b),
                        (2.0 * (ak - g1), 2.0 * (ab - g2)))

            s1, s2 = math.sqrt(2.0 * a11), math.sqrt(2.0 * a22)  # unit-diagonal Hessian
            hi = tuple(h[_H_AXIS[i]])
            hu = (hi[0] * s1 * s1, hi[1] * s1 * s2, hi[2] * s2 * s2)
            tr = hu[0] + hu[2]
            if cnt[_FITS] == 0.0 or not (is_positive_definite(hu) and tr < 1e3
                                         and (hu[0] * hu[2] - hu[1] ** 2) > 1e-3 * tr):
                hi = (1.0 / (s1 * s1), 0.0, 1.0 / (s2 * s2))  # B^0 = I, scaled
            # Stop when the scaled gradient is epsilon times its size at z = 0
            # (about 2 RMS(F_i - F_N)), times the scaled Hessian's smallest
            # eigenvalue 1 - |rho|: then epsilon bounds the relative error of z.
            tol = 2.0 * eps * math.sqrt(c) * (1.0 - abs(rho))
            z, hi, it = bfgs_minimize(cost, (est[K_X + i], est[B_X + i]), hi, delta1,
                                      delta2, tol, max_it, scale=(s1, s2))
            total += it
            if not (z[0] >= self.MIN_STIFFNESS and all(map(math.isfinite, z + hi))):
                cnt[_REJECTED] += 1.0
                continue
            # Least-squares standard error of k: hold unless the window pins k
            # down to max_stiffness_error. The residual noise is the fit's own
            # (with n - 2 degrees of freedom), at least force_noise_std.
            j_min = max(c + cost(z)[0], 0.0)
            sigma2 = max(j_min * n / (n - 2.0) if n > 2.0 else 0.0, noise2)
            var_k = sigma2 / (n * a11 * (1.0 - rho * rho))
            if var_k > (max_k_err * z[0]) ** 2:
                continue
            est[K_X + i], est[B_X + i] = z
            est[PE_X + i] = surface_from_force(pa[i], va[i], fa[i], z[0], z[1])  # eq. (9)
            est[HAS_X + i] = 1.0
            est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = standard_errors(
                sigma2, n, a11, a12, a22, z[0], pa[i] - est[PE_X + i], va[i],
                n + 1.0 if prm[_ANCHOR_MEAN] > 0.5 else 1.0)
            h[_H_AXIS[i]] = hi
            cnt[_FITS] += 1.0
        return total
