"""The paper's estimator as printed (Algorithm 1): eq. (8) at the newest
sample alone, p_e moved by eq. (9) after every BFGS step."""

from systems.bfgs_estimator_base import BfgsEstimatorBase
from systems.impedance_fit import REJECTED, literal_update


class PaperLiteralImpedanceEstimator(BfgsEstimatorBase):
    """Algorithm 1 as printed, per touching axis: BFGS with the Wolfe search
    (eqs. 19-22) on the cost of eq. (8) at the newest sample alone, its
    gradient eq. (11) in physical units, with p_e moved by eq. (9) after
    every step (lines 6-7) and B^0 = I in physical units
    (impedance_fit.literal_update). One sample cannot separate k from p_e:
    this mode settles on a pair that explains the current force
    (docs/design.md, "Algorithm 1 as printed cannot identify k and p_e").

    .. pydrake_system::

        name: PaperLiteralImpedanceEstimator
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
    the state groups and the parameters as BfgsEstimatorBase's. BFGS stops
    after max_iterations or when the gradient's norm is at most epsilon. The
    fit has no standard errors (NaN). Contact samples' p and p' do not pass
    through the regressors' low-pass (the filter still runs in free motion),
    and no reading is rejected as stale: the mode keeps no data.
    """

    filters_regressors = False

    def _fit(self, discrete_state, prm, est, h, cnt, f, p, v, touching):
        iterations, rejected = literal_update(prm, est, h, f, p, v, touching,
                                              self.MIN_STIFFNESS)
        cnt[REJECTED] += rejected
        return iterations
