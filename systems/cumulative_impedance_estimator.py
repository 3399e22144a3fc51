"""The paper's estimator in its cumulative mode: eq. (8) over the whole
contact from running statistics, with a change test."""

import numpy as np

from systems import _cumulative
from systems.bfgs_estimator_base import BfgsEstimatorBase
from systems.impedance_fit import (AWAITING_FIT, COUNTERS, ESTIMATE, LAST_F, MAX_LAG_PRODUCT,
                                   MIN_GATE_DOF, MIN_TEST_DOF, NESTED_CHI2, PARAMETERS,
                                   STATISTICS, STATISTICS_SIZE, cumulative_update)

# The compiled update (systems/_native/cumulative.c) holds these layouts and
# constants as its own.
if (_cumulative.ESTIMATE != ESTIMATE or _cumulative.PARAMETERS != PARAMETERS
        or _cumulative.COUNTERS != COUNTERS or _cumulative.STATISTICS != STATISTICS
        or _cumulative.CONSTANTS != (MIN_TEST_DOF, MIN_GATE_DOF, NESTED_CHI2,
                                     MAX_LAG_PRODUCT, AWAITING_FIT)):
    raise ImportError("systems._cumulative was built for another state layout: rebuild it "
                      "(pip install -e .)")


class CumulativeImpedanceEstimator(BfgsEstimatorBase):
    """Eq. (8) over every contact sample since the first contact (or since
    the last restart; a contact lost and found again keeps them): the
    least-squares cost of F = k p + b p' + c,

        J(z) = mean_i (F_i - F_m - k (p_i - p_m) - b (p'_i - p'_m))^2,

    (means m over the samples), built from running sufficient statistics
    (Welford's update: O(1) per sample), minimised by BFGS with the Wolfe
    search from the last estimate; p_e from eq. (9) at the means
    (impedance_fit.cumulative_update).

    .. pydrake_system::

        name: CumulativeImpedanceEstimator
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
    the state groups and the parameters as BfgsEstimatorBase's (the
    statistics, state group 5, are this mode's).

    Before a sample enters, the change test standardises its residual under
    the current estimate by its predictive standard deviation (the last
    fit's residual variance, at least force_noise_std^2, times 1 + the
    sample's leverage), and sums the squares over change_samples samples: a
    sum above change_threshold (chi-square) means the environment changed,
    and the statistics restart from that sample (counted). The test starts
    once the residual variance has MIN_TEST_DOF degrees of freedom. The first
    fit, and the first after a restart, waits until k is pinned down to
    max_stiffness_error (with the stated noise, or else with a residual
    variance of MIN_GATE_DOF degrees of freedom at least); after a restart
    the published estimate stays until then. The standard errors grow by
    the data's lag-one correlations (serially correlated residuals hold
    fewer independent samples).
    """

    # The per-sample arithmetic (impedance_fit.cumulative_update) runs in
    # systems/_native/cumulative.c, the same arithmetic to the bit; False
    # runs the Python, the reference it is tested against.
    cumulative_native = True

    def _last_reading(self, discrete_state):
        stats = discrete_state.get_vector(self._statistics)  # the last F each axis took
        return [stats.GetAtIndex(STATISTICS_SIZE * r + LAST_F) for r in range(3)]

    def _fit(self, discrete_state, prm, est, h, cnt, f, p, v, touching):
        stats = discrete_state.value(self._statistics).tolist()
        update = _cumulative.update if self.cumulative_native else cumulative_update
        total = update(prm, est, h, cnt, stats, f, p, v, touching, self.MIN_STIFFNESS)
        discrete_state.set_value(self._statistics, np.array(stats))
        return total
