"""The baseline the paper argues against: the surface is where contact was
detected, and the stiffness is force over penetration from there."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector

from systems.impedance_estimator_base import ImpedanceEstimatorBase, virtual_desired_positions
from systems.impedance_fit import HAS_X, K_X, PE_X
from systems.named_vectors import field_index, vector

NaiveParameters = namedview("NaiveParameters", ["min_penetration"])
# State group 2.
NaiveCounters = namedview("NaiveCounters", ["updates", "held", "rejected"])
_MIN_PENETRATION = field_index(NaiveParameters, "min_penetration")
_UPDATES, _HELD, _REJECTED = (field_index(NaiveCounters, name)
                              for name in NaiveCounters.get_fields())


class NaiveImpedanceEstimator(ImpedanceEstimatorBase):
    """Detection position as surface, static force over penetration as k.

    .. pydrake_system::

        name: NaiveImpedanceEstimator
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

    Per axis: p_e = p at the axis's first contact sample (the detection
    position, never revised); then k = F / (p - p_e) while |p - p_e| is at
    least min_penetration and the ratio is positive and finite (otherwise k
    holds); b stays at its prior b0. Because contact is detected only once
    ||F|| > beta, the detection position lies past the true surface whenever
    the force at the surface is below beta: p_e is then wrong by the
    penetration at detection, and k = F / (p - p_e) overestimates the
    stiffness accordingly. During motion the damping force b p' is also
    read as stiffness.

    Discrete state groups beyond the base's (0 the estimate, 1 the started axes):
      2 counters (3), NaiveCounters: [stiffness updates, samples held below
        min_penetration (or with k <= 0), rejected non-finite samples].
    Parameters (one vector), NaiveParameters: min_penetration (m).
    """

    def __init__(self, period, z0, min_penetration=1e-4, offset=0.0):
        super().__init__(period, z0[0], z0[1], offset)
        if not 0.0 < float(min_penetration) < math.inf:
            raise ValueError(f"min_penetration must be > 0, got {min_penetration!r}")
        self.DeclareNumericParameter(BasicVector(vector(
            NaiveParameters, min_penetration=min_penetration)))
        self._counters = int(self.DeclareDiscreteState(
            np.zeros(len(NaiveCounters.get_fields()))))
        self._rejected = _REJECTED

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        min_pen = prm[_MIN_PENETRATION]
        p = x[:3]
        for i in range(3):
            if f[i] == 0.0:  # this axis is not touching its surface
                continue
            if started[i] == 0.0:  # first detection: the surface is here
                est[PE_X + i], started[i] = p[i], 1.0
                continue
            d = p[i] - est[PE_X + i]
            k = f[i] / d if abs(d) >= min_pen else 0.0  # k = F / (p - p_e)
            if self.MIN_STIFFNESS <= k < math.inf:
                est[K_X + i], est[HAS_X + i] = k, 1.0
                cnt[_UPDATES] += 1.0
            else:
                cnt[_HELD] += 1.0
        virtual_desired_positions(est, fd)
        return True
