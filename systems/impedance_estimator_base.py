"""The port interface every environment-impedance estimator shares, so that a
peer estimator drops in where the paper's estimator stands."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import LeafSystem

from systems.impedance_fit import ESTIMATE, K_X, PE_X, PFD_X
from systems.named_vectors import axis_fields, axis_slice

# Discrete state group 0 of every estimator: the published estimate (its
# quantities' x entries K_X, B_X, ... are those of systems.impedance_fit,
# where the per-sample code works on the estimate as a list).
EstimateState = namedview("EstimateState", axis_fields(*ESTIMATE))
# The output ports that publish slices of the estimate, in EstimateState's order.
ESTIMATE_PORTS = ("stiffness", "damping", "surface_position", "virtual_desired_position",
                  "has_estimate", "stiffness_std", "damping_std", "surface_position_std")


def virtual_desired_positions(est, fd):
    """p_fd = p_e + F_d / k per axis (Section 2), into est (EstimateState
    as a list), fd the sample's F_d."""
    for i in range(3):
        est[PFD_X + i] = est[PE_X + i] + fd[i] / est[K_X + i]


def check_positive_vector(name, value, size=3):
    """value as a tuple of `size` floats, each finite and > 0."""
    v = np.asarray(value, float).reshape(-1)
    if v.shape != (size,) or not np.all(np.isfinite(v)) or not np.all(v > 0):
        raise ValueError(f"{name} must be {size} finite values > 0, got {value!r}")
    return tuple(v.tolist())


def check_positive(name, value, allow_zero=False):
    """value as a finite float > 0 (>= 0 with allow_zero)."""
    value = float(value)
    ok = value >= 0.0 if allow_zero else value > 0.0
    if not (ok and math.isfinite(value)):
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'}, got {value!r}")
    return value


class ImpedanceEstimatorBase(LeafSystem):
    """Samples force and kinematics every `period` and estimates, per axis,
    the Kelvin-Voigt stiffness k, damping b and surface position p_e.

    .. pydrake_system::

        name: ImpedanceEstimatorBase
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

    Input ports: measured_force (3), the thresholded sensor's reading;
    contact (1), the sensor's contact flag (1.0 while ||F|| > beta);
    measured_state (6), [p, p'] of the end effector; desired_force (3),
    F_d, for the virtual desired position.

    Output ports (from the discrete state, so they change once a period):
    stiffness (3), damping (3), surface_position (3),
    virtual_desired_position (3): p_fd = p_e + F_d / k (Section 2), with F_d
    sampled with the estimate; has_estimate (3): 1.0 on an axis once an
    estimate drawn from its contact data has been accepted, never for the
    prior. Before that, stiffness and damping hold the prior and
    surface_position and virtual_desired_position carry no information (0,
    or the estimator's starting point).
    stiffness_std, damping_std, surface_position_std (3 each): the standard
    errors of k, b and p_e, from the fit's own residuals (NaN where the
    estimator has none); estimate_std (9): the three together.
    estimate (24): all of the above, EstimateState (for logging).
    estimate_started (3): 1.0 on an axis once its first contact sample has
    started the estimator (from then on surface_position and
    virtual_desired_position hold at least the estimator's starting point,
    e.g. eq. (9) with the prior z0, which the paper's eq. (6) uses before
    any fit; has_estimate says when they are drawn from the data).

    Discrete state group 0 is the estimate, EstimateState: [k (3), b (3),
    p_e (3), p_fd (3), has_estimate (3), k_std (3), b_std (3), p_e_std (3)];
    group 1 (3) marks the axes whose contact has started (the estimator's
    own, e.g. the prior's p_e taken at first contact).

    Every period, `_update` runs the per-sample template: without contact
    (the contact flag not above 0.5) `_free_motion`; with contact the
    sample (F, [p, p'], F_d) is read, and if any of it is not finite entry
    `_rejected` of the counters' state group `_counters` (which the subclass
    declares) is incremented and nothing else changes; else
    `_contact_update(discrete_state, prm, est, started, cnt, f, x, fd)`
    runs on the parameters, the estimate, the started flags and the counters
    as lists, updating them and the subclass's own groups, and returns
    whether the estimate is to be written (False: the sample was refused,
    the estimate stays as it was); then the template writes the estimate,
    the started flags where they changed, and the counters. A subclass
    fills est's p_fd (virtual_desired_positions for p_e + F_d / k) and keeps
    k >= MIN_STIFFNESS (a smaller k is no stiffness: F_d / k overflows p_fd).
    """

    MIN_STIFFNESS = 1e-6  # N/m
    K, B, PE, PFD, HAS, K_STD, B_STD, PE_STD = (
        axis_slice(EstimateState, name) for name in ESTIMATE)

    def __init__(self, period, initial_stiffness, initial_damping, offset=0.0):
        super().__init__()
        if not period > 0:
            raise ValueError("period must be > 0")
        k0 = np.broadcast_to(np.asarray(initial_stiffness, float), (3,))
        b0 = np.broadcast_to(np.asarray(initial_damping, float), (3,))
        if not np.all(k0 > 0):
            raise ValueError("initial stiffness must be > 0")
        self.period = float(period)
        self._measured_force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._measured_state = self.DeclareVectorInputPort("measured_state", 6)
        self._desired_force = self.DeclareVectorInputPort("desired_force", 3)
        estimate = self.DeclareDiscreteState(np.concatenate(
            [k0, b0, np.zeros(9), np.full(9, np.nan)]))
        self.DeclareStateOutputPort("estimate", estimate)
        self._estimate = int(estimate)  # as an int, which pybind passes fastest
        started = self.DeclareDiscreteState(np.zeros(3))
        self._started = int(started)
        self.DeclareStateOutputPort("estimate_started", started)
        xd = {self.discrete_state_ticket(estimate)}
        for name, sl in zip(ESTIMATE_PORTS, (self.K, self.B, self.PE, self.PFD, self.HAS,
                                             self.K_STD, self.B_STD, self.PE_STD)):
            self.DeclareVectorOutputPort(
                name, 3, lambda c, o, sl=sl: o.set_value(
                    c.get_discrete_state(self._estimate).value()[sl]),
                prerequisites_of_calc=xd)
        self.DeclareVectorOutputPort(
            "estimate_std", 9, lambda c, o: o.set_value(
                c.get_discrete_state(self._estimate).value()[self.K_STD.start:]),
            prerequisites_of_calc=xd)
        self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._update)
        # The subclass's counters group and its entry for rejected samples.
        self._counters = self._rejected = None

    def _update(self, context, discrete_state):
        # discrete_state arrives holding the current state (Drake's contract).
        if not self._contact.Eval(context)[0] > 0.5:
            self._free_motion(context, discrete_state)
            return
        f = self._measured_force.Eval(context).tolist()
        x = self._measured_state.Eval(context).tolist()
        fd = self._desired_force.Eval(context).tolist()
        cnt = discrete_state.value(self._counters).tolist()
        if not all(map(math.isfinite, f + x + fd)):
            cnt[self._rejected] += 1.0  # a bad sample changes nothing but that counter
        else:
            prm = context.get_numeric_parameter(0).value().tolist()
            est = discrete_state.value(self._estimate).tolist()
            started = discrete_state.value(self._started).tolist()
            before = list(started)
            if self._contact_update(discrete_state, prm, est, started, cnt, f, x, fd):
                if started != before:  # an axis started at this sample
                    discrete_state.set_value(self._started, np.array(started))
                discrete_state.set_value(self._estimate, np.array(est))
        discrete_state.set_value(self._counters, np.array(cnt))

    def _free_motion(self, context, discrete_state):
        """A period without contact: nothing changes (a subclass may override)."""

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        raise NotImplementedError
