"""What the paper's estimator (Section 3, Algorithm 1) shares across its
modes (systems/windowed_impedance_estimator.py,
systems/paper_literal_impedance_estimator.py,
systems/cumulative_impedance_estimator.py): its parameters, its state
layout and the per-sample steps around the fit (systems/impedance_fit.py)."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector
from scipy.stats import chi2

from systems.impedance_estimator_base import ImpedanceEstimatorBase, virtual_desired_positions
from systems.impedance_fit import (CONTACT_SAMPLES_X, COUNTERS, ITERATIONS, LOWPASS,
                                   MAX_OUTLIERS, OUTLIERS_IN_A_ROW, PARAMETERS, REJECT_REPEATED,
                                   REJECTED, STATISTICS, is_outlier, lowpass, start_axes)
from systems.named_vectors import per_axis_view, vector
from systems.thresholded_force_sensor import lowpass_coefficient

# The windowed mode's anchors: the newest sample, or the window's means.
ANCHORS = ("newest", "mean")

BfgsParameters = namedview("BfgsParameters", PARAMETERS)
# State group 2: B^-1 per axis, (h11, h12, h22).
InverseHessian, _ = per_axis_view("InverseHessian", ("h11", "h12", "h22"))
# State group 4.
BfgsCounters = namedview("BfgsCounters", COUNTERS)
# State group 5: the cumulative mode's statistics per axis
# (systems.impedance_fit.STATISTICS).
ContactStatistics, _ = per_axis_view("ContactStatistics", STATISTICS)
# State group 6: the regressors' low-pass, [p (3), p' (3)] filtered and 1.0
# once started.
FILTERED_SIZE = 7

_CONTACT_SAMPLES = slice(CONTACT_SAMPLES_X, CONTACT_SAMPLES_X + 3)


class BfgsEstimatorBase(ImpedanceEstimatorBase):
    """Algorithm 1 per axis, started at the first contact sample; a mode
    (a subclass) supplies the fit, `_fit`, and the last reading its data
    took, `_last_reading`.

    .. pydrake_system::

        name: BfgsEstimatorBase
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

    Every contact sample, before the fit: with lowpass_cutoff_hz (and
    `filters_regressors`) p and p' pass through the sensor's first-order
    low-pass, as the reading did, so that F = k H(p) + b H(p') + c holds for
    the linear filter H (the filter runs in free motion too). With
    reject_repeated_readings a reading equal on every axis to the last one
    the mode's data took is rejected (counted) as stale: a sensor that
    repeats its last sample pairs an old force with new kinematics; a noisy
    sensor never repeats itself exactly, and at rest a repeat carries nothing
    new. A sample whose force the current estimate misses by more than
    outlier_threshold on a touching axis is rejected as a spike (counted);
    after max_consecutive_outliers in a row the environment is taken to have
    changed and samples are accepted until the estimate explains them again.
    An axis whose reading is zero while another is in contact is not
    touching its own surface: its sample is not contact data. At an axis's
    first contact sample p_e follows from eq. (9) with the prior z0. Every
    mode rejects samples that are not finite and fits with k below
    MIN_STIFFNESS (holding the previous estimate), and keeps B^-1 symmetric
    positive definite (the BFGS update is applied only when y's > 0).

    Discrete state groups beyond the base's (the same in every mode, so that
    a logged state reads the same whatever the mode):
      2 inverse_hessian (9), InverseHessian: per axis (h11, h12, h22) of B^-1.
      3 window (9 * window; 9 outside the windowed mode): rows [F_xyz,
        p_xyz, p'_xyz] x sample, newest last.
      4 counters (8), BfgsCounters: [contact samples per axis (3; in the
        window, or in the statistics), fits, BFGS iterations of the last
        update (sum over axes), rejected samples and fits (non-finite,
        stale, outliers, fits with k below MIN_STIFFNESS), outliers in a
        row, restarts].
      5 statistics (66), ContactStatistics: the cumulative mode's, per axis.
      6 filtered (7): the regressors' low-pass, [p (3), p' (3), started].
    Parameters (one vector, the same in every mode), BfgsParameters: delta1,
      delta2, epsilon, max_iterations, min_position_excitation (m),
      min_velocity_excitation (m/s), min_decorrelation (1 - rho^2 of the
      position and velocity changes), force_noise_std (N),
      max_stiffness_error (relative), outlier_threshold (N, 0 = off),
      max_consecutive_outliers, anchor_mean (0 = newest, 1 = mean),
      reject_repeated_readings (0 or 1), regressor_lowpass (the filter's
      alpha, 0 = off), change_samples, change_threshold (the chi-square
      quantile of change_samples degrees of freedom at change_false_alarm).
    """

    # Whether contact samples' p and p' pass through the low-pass.
    filters_regressors = True

    def __init__(self, period, z0, delta1=0.1, delta2=0.5, epsilon=1e-3, max_iterations=50,
                 min_position_excitation=1e-7, min_velocity_excitation=1e-5,
                 min_decorrelation=1e-6, force_noise_std=0.0, max_stiffness_error=0.05,
                 offset=0.0, outlier_threshold=0.0, max_consecutive_outliers=5,
                 anchor="newest", reject_repeated_readings=False, lowpass_cutoff_hz=0.0,
                 change_samples=10, change_false_alarm=1e-6, window_size=1):
        super().__init__(period, z0[0], z0[1], offset)
        if not 0 < delta1 <= delta2 < 1:
            raise ValueError("need 0 < delta1 <= delta2 < 1")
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
        self._w = int(window_size)
        self._inverse_hessian = int(self.DeclareDiscreteState(  # B^0 = I
            np.tile([1.0, 0.0, 1.0], 3)))
        self._window = int(self.DeclareDiscreteState(np.zeros(9 * self._w)))
        self._counters = int(self.DeclareDiscreteState(np.zeros(len(COUNTERS))))
        self._rejected = REJECTED
        self._statistics = int(self.DeclareDiscreteState(
            np.zeros(len(ContactStatistics.get_fields()))))
        self._filtered = int(self.DeclareDiscreteState(np.zeros(FILTERED_SIZE)))

    def _free_motion(self, context, discrete_state):
        counters = discrete_state.value(self._counters)
        if counters[_CONTACT_SAMPLES].any():  # contact lost: the windows start afresh
            cnt = counters.copy()
            cnt[_CONTACT_SAMPLES] = 0.0
            discrete_state.set_value(self._counters, cnt)
        self._filter_free_motion(context, discrete_state)

    def _filter_free_motion(self, context, discrete_state):
        """The regressors' low-pass runs in free motion too."""
        alpha = context.get_numeric_parameter(0).GetAtIndex(LOWPASS)
        if alpha > 0.0:
            x = self._measured_state.Eval(context).tolist()
            if all(map(math.isfinite, x)):
                self._lowpass(discrete_state, alpha, x)

    def _lowpass(self, discrete_state, alpha, x):
        """[p, p'] through the low-pass (impedance_fit.lowpass), its state
        updated; returns the filtered [p, p'] as a list."""
        y = lowpass(discrete_state.value(self._filtered).tolist(), x, alpha)
        discrete_state.set_value(self._filtered, np.array(y))
        return y[:6]

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        if prm[LOWPASS] > 0.0 and self.filters_regressors:
            x = self._lowpass(discrete_state, prm[LOWPASS], x)
        p, v = x[:3], x[3:]
        touching = [fi != 0.0 for fi in f]
        if prm[REJECT_REPEATED] > 0.5 and any(cnt[_CONTACT_SAMPLES]):
            last = self._last_reading(discrete_state)
            if last is not None and all(f[r] == last[r] for r in range(3)):
                cnt[REJECTED] += 1.0  # a stale sample: the last reading again
                return False
        if is_outlier(prm, est, cnt, f, p, v, touching):
            if cnt[OUTLIERS_IN_A_ROW] < prm[MAX_OUTLIERS]:
                cnt[REJECTED] += 1.0
                cnt[OUTLIERS_IN_A_ROW] += 1.0
                return False
            # max_consecutive_outliers in a row: the environment changed;
            # accept samples until the estimate explains them again.
        else:
            cnt[OUTLIERS_IN_A_ROW] = 0.0
        start_axes(est, started, f, p, v, touching)  # eq. (9) from z0
        h = discrete_state.value(self._inverse_hessian).tolist()
        cnt[ITERATIONS] = self._fit(discrete_state, prm, est, h, cnt, f, p, v, touching)
        virtual_desired_positions(est, fd)
        discrete_state.set_value(self._inverse_hessian, np.array(h))
        return True

    def _last_reading(self, discrete_state):
        """The reading (F, 3) the mode's data took last, for the stale test;
        None: the mode keeps none."""
        return None

    def _fit(self, discrete_state, prm, est, h, cnt, f, p, v, touching):
        """The mode's fit of this sample: updates est (k, b, p_e, has and the
        standard errors), h (B^-1 per axis), cnt and the mode's own state;
        returns the BFGS iterations."""
        raise NotImplementedError
