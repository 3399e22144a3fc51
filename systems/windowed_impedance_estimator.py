"""The paper's estimator in its windowed mode: eq. (8) over the last
`window` contact samples, p_e eliminated by eq. (9)."""

from systems.bfgs_estimator_base import BfgsEstimatorBase
from systems.impedance_fit import F_ROW, shift_window, window_masks, windowed_update


class WindowedImpedanceEstimator(BfgsEstimatorBase):
    """Eq. (8) averaged over the last `window` contact samples, with p_e
    eliminated by eq. (9) at the newest sample N:

        r_i = (F_i - F_N) - k (p_i - p_N) - b (p'_i - p'_N),
        J(z) = mean_i r_i^2,

    a convex quadratic in z = [k, b] (docs/design.md, "The windowed cost"),
    minimised every sample by BFGS with the Wolfe search from the last
    estimate (impedance_fit.windowed_update).

    .. pydrake_system::

        name: WindowedImpedanceEstimator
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

    Ports as ImpedanceEstimatorBase's; the per-sample steps around the fit,
    the state groups and the parameters as BfgsEstimatorBase's (the window,
    state group 3, holds `window` samples).

    With anchor (one of ANCHORS) "mean" the differences are taken to the
    window's mean instead of its newest sample, and eq. (9) is applied to
    the window's means: the least-squares fit of F = k p + b p' + c with an
    intercept, which does not carry the newest sample's noise into every
    residual and into p_e (its noise falls as 1 / sqrt(window)). BFGS runs
    in variables scaled so that the Hessian has a unit diagonal (where
    B^0 = I is meaningful); B^-1 is kept in physical units in the state and
    carried from sample to sample. It stops after max_iterations or when the
    scaled gradient is at most epsilon times its size at z = 0 (epsilon is a
    relative tolerance, independent of how much the window moves). While the
    window cannot identify (k, b) (fewer than three samples, too little
    motion, position and velocity changes too nearly proportional, or a
    least-squares standard error of k above max_stiffness_error times k,
    with the residual noise taken as the fit's own and at least
    force_noise_std) the estimate is held; before an axis's first fit, where
    the motion fixes k but not b, k alone is fitted with b held at the prior.
    A lost contact empties the axis's window.
    """

    def __init__(self, period, z0, window=20, **settings):
        if int(window) < 3:
            raise ValueError("window must be >= 3")
        super().__init__(period, z0, window_size=int(window), **settings)
        # The window's masks of the last c samples (constant tables, not state).
        self._masks = window_masks(self._w)

    def _last_reading(self, discrete_state):
        window = discrete_state.get_vector(self._window)  # rows of w samples, newest last
        w = self._w
        return [window.GetAtIndex((F_ROW + r) * w + w - 1) for r in range(3)]

    def _fit(self, discrete_state, prm, est, h, cnt, f, p, v, touching):
        window = shift_window(discrete_state.value(self._window).reshape(9, self._w),
                              f + p + v)  # the rows' order: F, p, p'
        discrete_state.set_value(self._window, window.reshape(-1))
        return windowed_update(prm, est, h, cnt, window, touching, self._masks,
                               self.MIN_STIFFNESS)

