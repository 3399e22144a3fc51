"""The paper's estimator (Section 3, Algorithm 1): BFGS with a Wolfe line
search on z = [k, b] per axis, and the surface position from eq. (9)."""

import math

import numpy as np
from pydrake.common.containers import namedview
from scipy.stats import chi2
from pydrake.systems.framework import BasicVector

from systems import _cumulative
from systems.bfgs import bfgs_minimize, bfgs_minimize_quadratic
from systems.impedance_estimator_base import (B_STD_X, B_X, HAS_X, K_STD_X, K_X, PE_STD_X,
                                              PE_X, EstimateState, ImpedanceEstimatorBase)
from systems.named_vectors import axis_fields, axis_slice, field_index, per_axis_view, vector
from systems.thresholded_force_sensor import lowpass_coefficient

# The estimator's modes and the windowed mode's anchors (see the class).
MODES = ("windowed", "paper_literal", "cumulative")
ANCHORS = ("newest", "mean")

BfgsParameters = namedview("BfgsParameters", [
    "delta1", "delta2", "epsilon", "max_iterations", "min_position_excitation",
    "min_velocity_excitation", "min_decorrelation", "force_noise_std",
    "max_stiffness_error", "outlier_threshold", "max_consecutive_outliers",
    "anchor_mean", "reject_repeated_readings", "regressor_lowpass", "change_samples",
    "change_threshold"])
# State group 1: B^-1 per axis, (h11, h12, h22).
InverseHessian, _H_AXIS = per_axis_view("InverseHessian", ("h11", "h12", "h22"))
# State group 3.
BfgsCounters = namedview("BfgsCounters", axis_fields("contact_samples") + [
    "fits", "iterations", "rejected", "outliers_in_a_row", "restarts"])
# The cumulative mode's sufficient statistics per axis (state group 5): the
# number of contact samples, the means of F, p, p' and the sums of products
# of their deviations from the means (Welford), the change test's running
# sum of squared standardised residuals and its count, the residual
# variance of the last accepted fit, the previous sample (F, p, p') and the
# symmetrised lag-one sums of products of deviations l_xy = sum_t ((x_t -
# x_m)(y_{t-1} - y_m) + (y_t - y_m)(x_{t-1} - x_m)) / 2 (x, y in F, p, p'),
# from which the residuals' and the regressors' serial correlations follow
# (lag_one_inflation).
ContactStatistics, _STATS_AXIS = per_axis_view("ContactStatistics", (
    "n", "mean_f", "mean_p", "mean_v", "s_ff", "s_fp", "s_fv", "s_pp", "s_pv", "s_vv",
    "test_sum", "test_count", "residual_variance", "last_f", "last_p", "last_v",
    "l_ff", "l_fp", "l_fv", "l_pp", "l_pv", "l_vv"))
_STATS_SIZE = len(ContactStatistics.get_fields()) // 3
# The change test waits for this many degrees of freedom of the residual
# variance (its relative standard error sqrt(2 / dof), 26 %, is then small
# next to the chi-square threshold's margin).
_MIN_TEST_DOF = 30
# The cumulative mode's first fit, without a stated noise, waits for this
# many degrees of freedom of its residual variance.
_MIN_GATE_DOF = 10
# The residual variance's value after a restart until a fit passes the gate
# (the change test pauses, the published estimate stays).
_AWAITING_FIT = -1.0
# Before an axis's first accepted fit, a fit of k alone (b held) is taken
# when adding b does not lower the cost significantly: n (J_k - J_kb) /
# sigma^2 below the chi-square (1 dof) quantile at 1e-3 (_fit_k_alone).
_NESTED_CHI2 = 10.83
# The regressors' low-pass state (group 6): [p (3), p' (3)] filtered.
_FILTERED_P, _FILTERED_V = 0, 3

# Indices and slices for the per-sample code (systems.named_vectors).
(_DELTA1, _DELTA2, _EPSILON, _MAX_ITERATIONS, _MIN_DP, _MIN_DV, _MIN_DECORRELATION,
 _NOISE_STD, _MAX_K_ERROR, _OUTLIER_THRESHOLD, _MAX_OUTLIERS, _ANCHOR_MEAN,
 _REJECT_REPEATED, _LOWPASS, _CHANGE_SAMPLES, _CHANGE_THRESHOLD) = (
    field_index(BfgsParameters, name) for name in BfgsParameters.get_fields())
_CONTACT_SAMPLES = axis_slice(BfgsCounters, "contact_samples")
_FITS, _ITERATIONS, _REJECTED, _OUTLIERS_IN_A_ROW, _RESTARTS = (
    field_index(BfgsCounters, name)
    for name in ("fits", "iterations", "rejected", "outliers_in_a_row", "restarts"))
(_N, _MEAN_F, _MEAN_P, _MEAN_V, _S_FF, _S_FP, _S_FV, _S_PP, _S_PV, _S_VV, _TEST_SUM,
 _TEST_COUNT, _RESIDUAL_VARIANCE) = range(13)  # within an axis's statistics
_LAST = 13  # within an axis's statistics: the previous sample (F, p, p')
# The largest product of lag-one correlations the inflation uses: a factor
# (1 + r) / (1 - r) of at most 99 on a variance.
_MAX_LAG_PRODUCT = 0.98
# The window's rows: the x row of F, p and p' (axis i's is that + i).
_F_ROW, _P_ROW, _V_ROW = 0, 3, 6

# The compiled cumulative update (systems/_native/cumulative.c) holds these
# layouts and constants as its own.
if (tuple(axis_fields(*_cumulative.ESTIMATE)) != tuple(EstimateState.get_fields())
        or _cumulative.PARAMETERS != tuple(BfgsParameters.get_fields())
        or _cumulative.COUNTERS != tuple(BfgsCounters.get_fields())
        or _cumulative.STATISTICS != tuple(
            name[:-2] for name in ContactStatistics.get_fields()[_STATS_AXIS[0]])
        or _cumulative.CONSTANTS != (_MIN_TEST_DOF, _MIN_GATE_DOF, _NESTED_CHI2,
                                     _MAX_LAG_PRODUCT, _AWAITING_FIT)):
    raise ImportError("systems._cumulative was built for another state layout: rebuild it "
                      "(pip install -e .)")


def surface_from_force(p, v, force, k, b):
    """Eq. (9): p_e = p - (F - b p') / k."""
    return p - (force - b * v) / k


def lag_one_inflation(k, b, s, lag):
    """Factors on the least-squares variances of k, b and the mean force for
    serially correlated residuals, from the data's own lag-one correlations.

    s = (s_ff, s_fp, s_fv, s_pp, s_pv, s_vv) are the sums of products of the
    deviations of F, p, p' from their means; lag = (l_ff, l_fp, l_fv, l_pp,
    l_pv, l_vv) the symmetrised lag-one sums l_xy = sum_t ((x_t - x_m)(y_{t-1}
    - y_m) + (y_t - y_m)(x_{t-1} - x_m)) / 2. The residual r = F - k p - b p'
    - c has lag-one correlation rho_r = w'L w / w'S w, w = (1, -k, -b); the
    regressor of k
    with p' partialled out, p - (s_pv / s_vv) p', has rho_p, and that of b,
    p' - (s_pv / s_pp) p, rho_v. For AR(1) residuals and regressors the
    variance of a slope grows by (1 + rho_r rho_x) / (1 - rho_r rho_x) and
    that of the mean by (1 + rho_r) / (1 - rho_r) (Bartlett's correction);
    each factor is at least 1 (white residuals: the iid variances), with
    the products of correlations capped at _MAX_LAG_PRODUCT."""
    sff, sfp, sfv, spp, spv, svv = s
    lff, lfp, lfv, lpp, lpv, lvv = lag
    r0 = sff - 2.0 * (k * sfp + b * sfv) + k * k * spp + 2.0 * k * b * spv + b * b * svv
    if not (r0 > 0.0 and spp > 0.0 and svv > 0.0):
        return 1.0, 1.0, 1.0
    rho_r = (lff - 2.0 * (k * lfp + b * lfv) + k * k * lpp + 2.0 * k * b * lpv
             + b * b * lvv) / r0
    bp, bv = spv / svv, spv / spp
    xp0, xv0 = spp - bp * spv, svv - bv * spv
    rho_p = (lpp - 2.0 * bp * lpv + bp * bp * lvv) / xp0 if xp0 > 0.0 else 0.0
    rho_v = (lvv - 2.0 * bv * lpv + bv * bv * lpp) / xv0 if xv0 > 0.0 else 0.0
    # (Plain comparisons rather than min and max: this runs every sample.)
    rho_p = -1.0 if rho_p < -1.0 else (1.0 if rho_p > 1.0 else rho_p)
    rho_v = -1.0 if rho_v < -1.0 else (1.0 if rho_v > 1.0 else rho_v)
    cap = _MAX_LAG_PRODUCT
    pk, pb, pm = rho_p * rho_r, rho_v * rho_r, rho_r
    pk, pb, pm = (cap if pk > cap else pk), (cap if pb > cap else pb), (cap if pm > cap else pm)
    fk, fb, fm = (1.0 + pk) / (1.0 - pk), (1.0 + pb) / (1.0 - pb), (1.0 + pm) / (1.0 - pm)
    return (fk if fk > 1.0 else 1.0), (fb if fb > 1.0 else 1.0), (fm if fm > 1.0 else 1.0)


def standard_errors(sigma2, n, a11, a12, a22, k, depth, v, anchor_samples,
                    inflation=(1.0, 1.0, 1.0)):
    """Least-squares standard errors of (k, b, p_e) for the fit of
    F = k p + b p' + c with residual variance sigma2, where n A, A = [[a11,
    a12], [a12, a22]], is the sum of the outer products of the position and
    velocity differences to the anchor, and the anchor (depth p - p_e,
    velocity v) is the mean of anchor_samples samples. (k, b) have
    covariance sigma2 (n A)^-1; p_e = p - (F - b p') / k (eq. 9) at the anchor
    moves with its F (sigma2 / anchor_samples; about the means uncorrelated
    with the slopes), with k (by depth / k) and with b (by v / k).
    inflation = (f_k, f_b, f_m) multiplies the variances of k, b and the
    anchor's F (lag_one_inflation; their covariance by sqrt(f_k f_b))."""
    det = a11 * a22 - a12 * a12
    if not (n > 0 and det > 0 and k > 0):
        return math.nan, math.nan, math.nan
    s = sigma2 / (n * det)
    fk, fb, fm = inflation
    vk, vkb, vb = s * a22 * fk, -s * a12 * math.sqrt(fk * fb), s * a11 * fb
    gk, gb = depth / k, v / k
    vpe = (sigma2 * fm / (anchor_samples * k * k) + gk * gk * vk + 2.0 * gk * gb * vkb
           + gb * gb * vb)
    return math.sqrt(vk), math.sqrt(vb), math.sqrt(max(vpe, 0.0))


def held_damping_standard_errors(sigma2, n, a11, k, depth, anchor_samples,
                                 inflation=(1.0, 1.0, 1.0)):
    """standard_errors of a fit of k alone, b held (not identified: NaN):
    k has variance sigma2 / (n a11), p_e (eq. 9) that of its F and of k;
    inflation = (f_k, f_b, f_m) as in standard_errors (f_b unused)."""
    if not (n > 0 and a11 > 0 and k > 0):
        return math.nan, math.nan, math.nan
    vk = sigma2 / (n * a11) * inflation[0]
    gk = depth / k
    return math.sqrt(vk), math.nan, math.sqrt(
        sigma2 * inflation[2] / (anchor_samples * k * k) + gk * gk * vk)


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
        - stiffness_std
        - damping_std
        - surface_position_std
        - estimate_std
        - estimate_started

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

    With reject_repeated_readings (windowed and cumulative modes), a reading
    equal on every axis to the last one the window (the statistics) took is
    rejected (counted) as stale: a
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

    # The cumulative mode's per-sample arithmetic (_update_cumulative, its
    # fits, standard errors and eq. 9) runs in systems/_native/cumulative.c,
    # the same arithmetic to the bit; False runs this module's Python, the
    # reference it is tested against.
    cumulative_native = True

    def __init__(self, period, z0, delta1=0.1, delta2=0.5, epsilon=1e-3,
                 mode="windowed", window=20, max_iterations=50,
                 min_position_excitation=1e-7, min_velocity_excitation=1e-5,
                 min_decorrelation=1e-6, force_noise_std=0.0, max_stiffness_error=0.05,
                 offset=0.0, outlier_threshold=0.0, max_consecutive_outliers=5,
                 anchor="newest", reject_repeated_readings=False, lowpass_cutoff_hz=0.0,
                 change_samples=10, change_false_alarm=1e-6):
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
        if not lowpass_cutoff_hz >= 0:
            raise ValueError("lowpass_cutoff_hz must be >= 0 (0: off)")
        if not (int(change_samples) >= 1 and 0 < change_false_alarm < 1):
            raise ValueError("need change_samples >= 1 and 0 < change_false_alarm < 1")
        self.DeclareNumericParameter(BasicVector(vector(
            BfgsParameters, delta1=delta1, delta2=delta2, epsilon=epsilon,
            max_iterations=max_iterations, min_position_excitation=min_position_excitation,
            min_velocity_excitation=min_velocity_excitation,
            min_decorrelation=min_decorrelation, force_noise_std=force_noise_std,
            max_stiffness_error=max_stiffness_error, outlier_threshold=outlier_threshold,
            max_consecutive_outliers=max_consecutive_outliers,
            anchor_mean=float(anchor == "mean"),
            reject_repeated_readings=float(bool(reject_repeated_readings)),
            regressor_lowpass=lowpass_coefficient(lowpass_cutoff_hz, self.period),
            change_samples=int(change_samples),
            # The change test's threshold: the sum of change_samples squared
            # standardised residuals exceeds it with probability
            # change_false_alarm while the model holds (chi-square).
            change_threshold=chi2.isf(change_false_alarm, int(change_samples)))))
        self._inverse_hessian = int(self.DeclareDiscreteState(  # B^0 = I
            np.tile([1.0, 0.0, 1.0], 3)))
        self._window = int(self.DeclareDiscreteState(np.zeros(9 * self._w)))
        self._counters = int(self.DeclareDiscreteState(
            np.zeros(len(BfgsCounters.get_fields()))))
        self._statistics = int(self.DeclareDiscreteState(
            np.zeros(len(ContactStatistics.get_fields()))))
        # The filtered regressors [p (3), p' (3)] and 1.0 once started.
        self._filtered = int(self.DeclareDiscreteState(np.zeros(7)))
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
        if not contact:  # (the path most samples take: as little as it can)
            if counters[_CONTACT_SAMPLES].any():  # contact lost: the windows start afresh
                cnt = counters.copy()
                cnt[_CONTACT_SAMPLES] = 0.0
                discrete_state.set_value(self._counters, cnt)
            alpha = context.get_numeric_parameter(0).GetAtIndex(_LOWPASS)
            if alpha > 0.0:
                x = self._measured_state.Eval(context).tolist()
                if all(map(math.isfinite, x)):
                    self._lowpass(discrete_state, alpha, x)
            return
        prm = context.get_numeric_parameter(0).value().tolist()
        sample = self._finite_sample(context, discrete_state, self._counters, _REJECTED)
        if sample is None:
            return
        f, x, fd = sample
        if prm[_LOWPASS] > 0.0 and self.mode != "paper_literal":
            # The reading went through the sensor's low-pass: so do its
            # regressors, F = k H(p) + b H(p') + c for a linear H.
            x = self._lowpass(discrete_state, prm[_LOWPASS], x)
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
        elif (prm[_REJECT_REPEATED] > 0.5 and self.mode == "cumulative"
              and any(cnt[_CONTACT_SAMPLES])):
            stats = discrete_state.get_vector(self._statistics)  # the last F each axis took
            if all(f[r] == stats.GetAtIndex(_STATS_SIZE * r + _LAST) for r in range(3)):
                cnt[_REJECTED] += 1.0  # a stale sample: the last reading again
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
        newly_started = False  # an axis starts at this sample: the state changes
        for i in range(3):
            if touching[i] and started[i] == 0.0:  # first contact: eq. (9) from z0
                est[PE_X + i] = surface_from_force(p[i], v[i], f[i], est[K_X + i],
                                                   est[B_X + i])
                started[i] = 1.0
                newly_started = True
        if newly_started:
            discrete_state.set_value(self._started, np.array(started))
        if self.mode == "windowed":
            iterations = self._update_windowed(context, discrete_state, prm, est, h, cnt,
                                               f, p, v, touching)
        elif self.mode == "cumulative":
            iterations = self._update_cumulative(discrete_state, prm, est, h, cnt, f, p, v,
                                                 touching)
        else:
            iterations = self._update_literal(prm, est, h, cnt, f, p, v, touching)
        cnt[_ITERATIONS] = iterations
        self._store_estimate(context, discrete_state, est, fd)
        discrete_state.set_value(self._inverse_hessian, np.array(h))
        discrete_state.set_value(self._counters, np.array(cnt))

    def _lowpass(self, discrete_state, alpha, x):
        """The regressors [p, p'] through the sensor's first-order low-pass,
        y[n] = alpha y[n-1] + (1 - alpha) x[n] (started at the first sample);
        updates the filter's state and returns y[n] as a list."""
        y = discrete_state.value(self._filtered).tolist()
        if y[6] == 0.0:
            y = list(x) + [1.0]
        else:
            y = [alpha * y[j] + (1.0 - alpha) * x[j] for j in range(6)] + [1.0]
        discrete_state.set_value(self._filtered, np.array(y))
        return y[:6]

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

    def _fit_quadratic(self, prm, a, g, c, z0, h0, fresh, cnt, gate=None, first=False):
        """BFGS with the Wolfe search on the least-squares cost of the
        differences (eq. 8),
            J(z) = c - 2 g'z + z'A z,   A = [[a11, a12], [a12, a22]],
        the mean squared residual of r_i = dF_i - k dp_i - b dp'_i (c: the mean
        dF_i^2; g: the means of dF_i dp_i and dF_i dp'_i; A: those of the
        position and velocity differences), from z0 and B^-1 = h0 (B^0 = I in
        the scaled variables when `fresh` or when h0 is no longer a sensible
        start). Returns (fit, BFGS iterations): fit is None when the data cannot
        identify z (min_position_excitation, min_velocity_excitation,
        min_decorrelation) or the fit is rejected (k below MIN_STIFFNESS or not
        finite: counted in cnt), else (z, B^-1, rho, J(z)), rho the
        correlation of the position and velocity differences. gate = (n,
        dof, noise2, max_k_err), when given, is the caller's standard-error
        gate on the fit (below).

        `first` (no fit accepted yet on the axis): where the positions vary
        but the velocities do not vary apart from them, k alone is fitted
        with b held at z0's, and rho is None (_fit_held_damping: where they
        vary apart only a little). A loop creeping into a soft
        surface moves as p' = alpha - gamma p, so F = k p + b p' + c fits any
        (k, b) with k - b gamma fixed: b is not identifiable, but with b held
        at b_0 the fit's k is off by (b - b_0) gamma only, small while the
        creep is slow; the first fit unlocks the schedule's gains, whose
        faster motion then identifies b."""
        a11, a12, a22 = a
        g1, g2 = g
        if a11 < prm[_MIN_DP] ** 2:
            return None, 0
        rho = a12 / math.sqrt(a11 * a22) if a22 > 0.0 else 1.0
        if a22 < prm[_MIN_DV] ** 2 or 1.0 - rho * rho < prm[_MIN_DECORRELATION]:
            if not first:
                return None, 0
            return self._fit_k_alone(a, g, c, z0[1], h0, cnt), 0

        if gate is not None:
            # The caller keeps the fit only if sigma2 / (n a11 (1 - rho^2)) <=
            # (max_k_err k)^2, sigma2 at least noise2 and J n / (n - dof). BFGS
            # ends within epsilon (relative) of the least-squares solution z*
            # (J* its cost): where z* fails that gate by a factor of 4 in
            # variance, no BFGS iterate would pass it, and none is run.
            n, dof, noise2, max_k_err = gate
            det = a11 * a22 - a12 * a12
            ks = (a22 * g1 - a12 * g2) / det
            j_star = c - (g1 * ks + (a11 * g2 - a12 * g1) / det * g2)
            sigma2 = max(noise2, j_star * n / (n - dof) if n > dof else 0.0)
            if sigma2 / (n * a11 * (1.0 - rho * rho)) > 4.0 * (max_k_err * ks) ** 2:
                if ks < 0.5 * self.MIN_STIFFNESS:
                    cnt[_REJECTED] += 1.0  # as the fit, k below MIN_STIFFNESS, would be
                    return None, 0
                if ks > 2.0 * self.MIN_STIFFNESS:
                    return None, 0
        s1, s2 = math.sqrt(2.0 * a11), math.sqrt(2.0 * a22)  # unit-diagonal Hessian
        hi = tuple(h0)
        hu = (hi[0] * s1 * s1, hi[1] * s1 * s2, hi[2] * s2 * s2)
        tr = hu[0] + hu[2]
        if fresh or not (hu[0] > 0.0 and hu[0] * hu[2] - hu[1] * hu[1] > 0.0  # B^-1 > 0
                         and tr < 1e3 and (hu[0] * hu[2] - hu[1] ** 2) > 1e-3 * tr):
            hi = (1.0 / (s1 * s1), 0.0, 1.0 / (s2 * s2))  # B^0 = I, scaled
        # Stop when the scaled gradient is epsilon times its size at z = 0
        # (about 2 RMS(dF_i)), times the scaled Hessian's smallest eigenvalue
        # 1 - |rho|: then epsilon bounds the relative error of z.
        tol = 2.0 * prm[_EPSILON] * math.sqrt(c) * (1.0 - abs(rho))
        # (J(z) - c and its gradient inlined: bfgs_minimize's arithmetic.)
        z, hi, it, j = bfgs_minimize_quadratic(a, g, z0, hi, prm[_DELTA1], prm[_DELTA2], tol,
                                               int(prm[_MAX_ITERATIONS]), scale=(s1, s2))
        if not (z[0] >= self.MIN_STIFFNESS and all(map(math.isfinite, z + hi))):
            cnt[_REJECTED] += 1.0
            return None, it
        return (z, hi, rho, max(c + j, 0.0)), it

    def _fit_k_alone(self, a, g, c, b, h0, cnt):
        """_fit_quadratic's fit with b held: the minimum of J(k, b) in k,
        k = (g1 - a12 b) / a11 (a parabola: closed form), as the same tuple
        with rho None, or None (rejected, counted in cnt)."""
        (a11, a12, a22), (g1, g2) = a, g
        k = (g1 - a12 * b) / a11
        if not (k >= self.MIN_STIFFNESS and math.isfinite(k)):
            cnt[_REJECTED] += 1.0
            return None
        j_min = c - 2.0 * (g1 * k + g2 * b) + a11 * k * k + 2.0 * a12 * k * b + a22 * b * b
        return (k, b), tuple(h0), None, max(j_min, 0.0)

    def _fit_held_damping(self, prm, a, g, c, b, h0, cnt, n, dof, noise2):
        """Before an axis's first accepted fit: the fit of k alone with b held
        at b (_fit_k_alone), where the data fix k but not b. That is, the
        least-squares (k, b) fails the standard-error gate (the caller's:
        sigma^2 / (n a11 (1 - rho^2)) <= (max_k_err k)^2, sigma^2 its residual
        variance with n - dof degrees of freedom, at least noise2), adding b
        does not lower the cost significantly (n (J_k - J_kb) / sigma^2 below
        _NESTED_CHI2, J_kb the cost's exact minimum c - g'A^-1 g), and k alone
        passes the gate (sigma_k^2 / (n a11), dof - 1). Decided on the exact
        least-squares solutions, whatever BFGS would do; else None."""
        (a11, a12, a22), (g1, g2) = a, g
        det = a11 * a22 - a12 * a12
        if not (a11 >= prm[_MIN_DP] ** 2 and det > 0.0 and n > dof):
            return None
        max_k_err = prm[_MAX_K_ERROR]
        ks = (a22 * g1 - a12 * g2) / det
        j_kb = max(c - (a22 * g1 * g1 - 2.0 * a12 * g1 * g2 + a11 * g2 * g2) / det, 0.0)
        sigma2 = max(j_kb * n / (n - dof), noise2)
        if sigma2 * a22 / (n * det) <= (max_k_err * ks) ** 2:
            return None  # the fit of (k, b) can pass: it is the one to make
        alone = self._fit_k_alone(a, g, c, b, h0, cnt)
        if alone is None or n * (alone[3] - j_kb) > _NESTED_CHI2 * sigma2:
            return None
        sigma2_k = max(alone[3] * n / (n - dof + 1.0), noise2)
        return alone if sigma2_k / (n * a11) <= (max_k_err * alone[0][0]) ** 2 else None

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
        noise2, max_k_err = prm[_NOISE_STD] ** 2, prm[_MAX_K_ERROR]
        total = 0
        for i in range(3):
            n = contact_samples[i] - 1.0
            if n < 2.0:
                continue  # fewer than three contact samples: nothing to fit yet
            fi, pi, vi = gram[_F_ROW + i], gram[_P_ROW + i], gram[_V_ROW + i]
            c, g1, g2 = fi[_F_ROW + i] / n, fi[_P_ROW + i] / n, fi[_V_ROW + i] / n
            a11, a12, a22 = pi[_P_ROW + i] / n, pi[_V_ROW + i] / n, vi[_V_ROW + i] / n
            first = est[HAS_X + i] == 0.0
            fit, it = (self._fit_held_damping(prm, (a11, a12, a22), (g1, g2), c, est[B_X + i],
                                              h[_H_AXIS[i]], cnt, n, 2.0, noise2)
                       if first else None), 0
            if fit is None:
                fit, it = self._fit_quadratic(prm, (a11, a12, a22), (g1, g2), c,
                                              (est[K_X + i], est[B_X + i]), h[_H_AXIS[i]],
                                              cnt[_FITS] == 0.0, cnt,
                                              (n, 2.0, noise2, max_k_err), first)
            total += it
            if fit is None:
                continue  # nothing to identify z from, or a fit rejected: hold
            z, hi, rho, j_min = fit
            # Least-squares standard error of k: hold unless the window pins k
            # down to max_stiffness_error. The residual noise is the fit's own
            # (with n - 2 degrees of freedom; n - 1 with b held), at least
            # force_noise_std.
            dof = 2.0 if rho is not None else 1.0
            sigma2 = max(j_min * n / (n - dof) if n > dof else 0.0, noise2)
            var_k = sigma2 / (n * a11 * (1.0 if rho is None else 1.0 - rho * rho))
            if var_k > (max_k_err * z[0]) ** 2:
                continue
            est[K_X + i], est[B_X + i] = z
            est[PE_X + i] = surface_from_force(pa[i], va[i], fa[i], z[0], z[1])  # eq. (9)
            est[HAS_X + i] = 1.0
            # (No residual degrees of freedom and no stated noise: unknown.)
            anchored = n + 1.0 if prm[_ANCHOR_MEAN] > 0.5 else 1.0
            sigma2 = sigma2 if n > dof or noise2 > 0.0 else math.nan
            est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = standard_errors(
                sigma2, n, a11, a12, a22, z[0], pa[i] - est[PE_X + i], va[i], anchored) \
                if rho is not None else held_damping_standard_errors(
                    sigma2, n, a11, z[0], pa[i] - est[PE_X + i], anchored)
            h[_H_AXIS[i]] = hi
            cnt[_FITS] += 1.0
        return total

    def _update_cumulative(self, discrete_state, prm, est, h, cnt, f, p, v, touching):
        """Eq. (8) over every contact sample since the first contact (or since
        the last restart; a contact lost and found again keeps them): the
        least-squares cost of F = k p + b p' + c,
            J(z) = mean_i (F_i - F_m - k (p_i - p_m) - b (p'_i - p'_m))^2,
        (means m over the samples), built from running sufficient statistics
        (ContactStatistics, Welford's update: O(1) per sample), minimised by
        BFGS with the Wolfe search from the last estimate; p_e from eq. (9)
        at the means. Before a sample enters, the change test standardises
        its residual under the current estimate by its predictive standard
        deviation (the last fit's residual variance, at least
        force_noise_std^2, times 1 + the sample's leverage), and sums the
        squares over change_samples samples: a sum above change_threshold
        (chi-square) means the environment changed, and the statistics
        restart from that sample. The test starts once the residual variance
        has _MIN_TEST_DOF degrees of freedom.

        With cumulative_native (the default) the arithmetic below runs
        compiled, all three axes in one call, bit for bit the same."""
        stats = discrete_state.value(self._statistics).tolist()
        if self.cumulative_native:
            total = _cumulative.update(prm, est, h, cnt, stats, f, p, v, touching,
                                       self.MIN_STIFFNESS)
            discrete_state.set_value(self._statistics, np.array(stats))
            return total
        noise2, max_k_err = prm[_NOISE_STD] ** 2, prm[_MAX_K_ERROR]
        change_samples, change_threshold = prm[_CHANGE_SAMPLES], prm[_CHANGE_THRESHOLD]
        samples = _CONTACT_SAMPLES.start
        total = 0
        for i in range(3):
            o = _STATS_SIZE * i
            if not touching[i]:
                # Contact lost: the statistics stay (the surface is the one they
                # describe until the change test says otherwise).
                cnt[samples + i] = 0.0
                continue
            has = est[HAS_X + i] > 0.0
            fi, pi, vi = f[i], p[i], v[i]
            # The axis's statistics as locals (ContactStatistics' order).
            (n, mf, mp, mv, sff, sfp, sfv, spp, spv, svv, test_sum, test_count,
             res_var, lf, lp, lv, lff, lfp, lfv, lpp, lpv, lvv) = stats[o:o + _STATS_SIZE]
            # (Not while a restart awaits its first gated fit: the published
            # estimate is the old environment's.)
            if has and res_var >= 0.0 and n >= 3.0 + _MIN_TEST_DOF:  # the change test
                # The residual's predictive variance: sigma^2 (1 + 1/n + d'(n A)^-1 d),
                # d the sample's distance from the means (its leverage).
                d1, d2 = pi - mp, vi - mv
                det = spp * svv - spv * spv
                var = max(res_var, noise2) * (
                    1.0 + 1.0 / n + (svv * d1 * d1 - 2.0 * spv * d1 * d2 + spp * d2 * d2)
                    / det) if det > 0.0 else 0.0
                e = fi - est[K_X + i] * (pi - est[PE_X + i]) - est[B_X + i] * vi
                if var > 0.0:
                    test_sum += e * e / var
                    test_count += 1.0
                if test_count >= change_samples:
                    if test_sum > change_threshold:  # restart
                        n = mf = mp = mv = sff = sfp = sfv = spp = spv = svv = 0.0
                        lff = lfp = lfv = lpp = lpv = lvv = 0.0
                        res_var = _AWAITING_FIT
                        cnt[_RESTARTS] += 1.0
                    test_sum = test_count = 0.0
            # Welford: the means and the sums of products of deviations.
            n += 1.0  # (after a restart, 1)
            df, dp, dv = fi - mf, pi - mp, vi - mv
            mf, mp, mv = mf + df / n, mp + dp / n, mv + dv / n
            ef, ep, ev = fi - mf, pi - mp, vi - mv
            sff += df * ef
            sfp += df * ep
            sfv += df * ev
            spp += dp * ep
            spv += dp * ev
            svv += dv * ev
            if n > 1.0:  # the lag-one sums, about the current means
                lf, lp, lv = lf - mf, lp - mp, lv - mv
                lff += ef * lf
                lfp += 0.5 * (ef * lp + ep * lf)
                lfv += 0.5 * (ef * lv + ev * lf)
                lpp += ep * lp
                lpv += 0.5 * (ep * lv + ev * lp)
                lvv += ev * lv
            stats[o:o + _STATS_SIZE] = (n, mf, mp, mv, sff, sfp, sfv, spp, spv, svv, test_sum,
                                        test_count, res_var, fi, pi, vi, lff, lfp, lfv, lpp,
                                        lpv, lvv)
            cnt[samples + i] = n
            if n < 3.0:
                continue  # fewer than three contact samples: nothing to fit yet
            c, g1, g2 = sff / n, sfp / n, sfv / n
            a11, a12, a22 = spp / n, spv / n, svv / n
            fit, it = (self._fit_held_damping(prm, (a11, a12, a22), (g1, g2), c, est[B_X + i],
                                              h[_H_AXIS[i]], cnt, n, 3.0, noise2)
                       if not has and (noise2 > 0.0 or n >= 3.0 + _MIN_GATE_DOF)
                       else None), 0
            if fit is None:
                fit, it = self._fit_quadratic(prm, (a11, a12, a22), (g1, g2), c,
                                              (est[K_X + i], est[B_X + i]), h[_H_AXIS[i]],
                                              not has, cnt,
                                              None if has or noise2 == 0.0
                                              else (n, 3.0, noise2, max_k_err), not has)
            total += it
            if fit is None:
                continue  # nothing to identify z from, or a fit rejected: hold
            z, hi, rho, j_min = fit
            # The residual variance with n - 3 degrees of freedom (k, b, c; n - 2
            # with b held); with none left, only the stated noise (NaN: unknown).
            dof = 3.0 if rho is not None else 2.0
            residual = j_min * n / (n - dof) if n > dof else math.nan
            sigma2 = max(residual, noise2) if n > dof else (noise2 or math.nan)
            # The first fit waits until k is pinned down to max_stiffness_error,
            # judged with the stated noise or else with a residual variance of
            # _MIN_GATE_DOF degrees of freedom at least (from fewer, three noisy
            # samples fit exactly and look certain); so does the first after a
            # restart, which holds less data than the estimate it would replace.
            if (not has or res_var < 0.0) and (
                    (noise2 == 0.0 and n < 3.0 + _MIN_GATE_DOF)
                    or sigma2 / (n * a11 * (1.0 if rho is None else 1.0 - rho * rho))
                    > (max_k_err * z[0]) ** 2):
                continue
            # Once accepted, every fit is published: it holds all the data the
            # earlier ones held, and more.
            est[K_X + i], est[B_X + i] = z
            est[PE_X + i] = surface_from_force(mp, mv, mf, z[0], z[1])  # eq. (9)
            est[HAS_X + i] = 1.0
            # Serially correlated residuals (the loop feeds the sensor's noise
            # and bias walk back into the regressors) hold fewer independent
            # samples than n: the variances grow by their lag-one factors.
            inflation = lag_one_inflation(z[0], z[1], (sff, sfp, sfv, spp, spv, svv),
                                          (lff, lfp, lfv, lpp, lpv, lvv))
            est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = standard_errors(
                sigma2, n, a11, a12, a22, z[0], mp - est[PE_X + i], mv, n, inflation) \
                if rho is not None else held_damping_standard_errors(
                    sigma2, n, a11, z[0], mp - est[PE_X + i], n, inflation)
            stats[o + _RESIDUAL_VARIANCE] = residual if n > dof else 0.0
            h[_H_AXIS[i]] = hi
            cnt[_FITS] += 1.0
        discrete_state.set_value(self._statistics, np.array(stats))
        return total
