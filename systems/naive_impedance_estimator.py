"""The baseline the paper argues against: the surface is where contact was
detected, and the stiffness is force over penetration from there."""

import math

import numpy as np
from pydrake.systems.framework import BasicVector

from systems.impedance_estimator_base import ImpedanceEstimatorBase


class NaiveImpedanceEstimator(ImpedanceEstimatorBase):
    """Detection position as surface, static force over penetration as k.

    Per axis: p_e = p at the axis's first contact sample (the detection
    position, never revised); then k = F / (p - p_e) while |p - p_e| is at
    least min_penetration and the ratio is positive and finite (otherwise k
    holds); b stays at its prior b0. Because contact is detected only once
    ||F|| > beta, the detection position lies past the true surface whenever
    the force at the surface is below beta: p_e is then wrong by the
    penetration at detection, and k = F / (p - p_e) overestimates the
    stiffness accordingly. During motion the damping force b p' is also
    read as stiffness.

    Discrete state groups beyond the base's estimate:
      1 counters (3): [stiffness updates, samples held below
        min_penetration (or with k <= 0), rejected non-finite samples].
    Parameters (one vector): min_penetration (m).
    """

    def __init__(self, period, z0, min_penetration=1e-4, offset=0.0):
        super().__init__(period, z0[0], z0[1], offset)
        if not 0.0 < float(min_penetration) < math.inf:
            raise ValueError(f"min_penetration must be > 0, got {min_penetration!r}")
        self.DeclareNumericParameter(BasicVector(np.array([min_penetration], float)))
        self.DeclareDiscreteState(np.zeros(3))

    def _update(self, context, discrete_state):
        if not self._contact.Eval(context)[0] > 0.5:
            return
        sample = self._finite_sample(context, discrete_state, 1, 2)
        if sample is None:
            return
        f, x, fd = sample
        cnt = discrete_state.value(1).tolist()
        min_pen = context.get_numeric_parameter(0).GetAtIndex(0)
        est = discrete_state.value(0).tolist()
        for i in range(3):
            if f[i] == 0.0:  # this axis is not touching its surface
                continue
            if est[12 + i] == 0.0:  # first detection: the surface is here
                est[6 + i], est[12 + i] = x[i], 1.0
                continue
            d = x[i] - est[6 + i]
            k = f[i] / d if abs(d) >= min_pen else 0.0  # k = F / (p - p_e)
            if self.MIN_STIFFNESS <= k < math.inf:
                est[i] = k
                cnt[0] += 1.0
            else:
                cnt[1] += 1.0
        self._store_estimate(context, discrete_state, est)
        discrete_state.set_value(1, np.array(cnt))
