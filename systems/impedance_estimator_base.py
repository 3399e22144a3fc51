"""The port interface every environment-impedance estimator shares, so that a
peer estimator drops in where the paper's estimator stands."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import LeafSystem

from systems.named_vectors import axis_fields, axis_slice, field_index

# Discrete state group 0 of every estimator: the published estimate.
EstimateState = namedview("EstimateState", axis_fields(
    "k", "b", "p_e", "p_fd", "has_estimate", "k_std", "b_std", "p_e_std"))
# The index of each quantity's x entry (axis i's is that + i), for the
# per-sample loops, which work on the estimate as a list.
K_X, B_X, PE_X, PFD_X, HAS_X, K_STD_X, B_STD_X, PE_STD_X = (
    field_index(EstimateState, f"{name}_x") for name in
    ("k", "b", "p_e", "p_fd", "has_estimate", "k_std", "b_std", "p_e_std"))
# The output ports that publish slices of the estimate, in EstimateState's order.
ESTIMATE_PORTS = ("stiffness", "damping", "surface_position", "virtual_desired_position",
                  "has_estimate", "stiffness_std", "damping_std", "surface_position_std")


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
    own, e.g. the prior's p_e taken at first contact; `_started`).
    Subclasses declare further groups and implement `_update(context,
    discrete_state)`, called every period, which ends with
    `_store_estimate`. Subclasses keep k >= MIN_STIFFNESS (a smaller k is no
    stiffness: F_d / k overflows p_fd).
    """

    MIN_STIFFNESS = 1e-6  # N/m
    K, B, PE, PFD, HAS, K_STD, B_STD, PE_STD = (
        axis_slice(EstimateState, name) for name in
        ("k", "b", "p_e", "p_fd", "has_estimate", "k_std", "b_std", "p_e_std"))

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

    def _finite_sample(self, context, discrete_state, counters, rejected):
        """The sample (F, [p, p'], F_d) as lists, or None if any of it is not
        finite, in which case entry `rejected` of state group `counters` is
        incremented: a bad sample changes nothing but that counter."""
        f = self._measured_force.Eval(context).tolist()
        x = self._measured_state.Eval(context).tolist()
        fd = self._desired_force.Eval(context).tolist()
        if all(map(math.isfinite, f + x + fd)):
            return f, x, fd
        cnt = discrete_state.value(counters).copy()
        cnt[rejected] += 1.0
        discrete_state.set_value(counters, cnt)
        return None

    def _store_estimate(self, context, discrete_state, est, fd=None):
        """Write est, EstimateState as a list, with its p_fd computed (fd:
        the sample's F_d as a list, when already evaluated)."""
        if fd is None:
            fd = self._desired_force.Eval(context).tolist()
        for i in range(3):
            est[PFD_X + i] = est[PE_X + i] + fd[i] / est[K_X + i]  # p_fd = p_e + F_d / k
        discrete_state.set_value(self._estimate, np.array(est))

    def _update(self, context, discrete_state):
        raise NotImplementedError
