"""The sensor's low-pass applied to an estimator's regressors, as a stage in
front of any estimator: it gives every estimator the filtered [p, p'] that
the paper's estimator filters for itself (its lowpass_cutoff_hz,
systems/bfgs_estimator_base.py), sample for sample and bit for bit."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem

from systems.impedance_fit import lowpass
from systems.named_vectors import axis_fields
from systems.thresholded_force_sensor import lowpass_coefficient

# The filter's state: y (6) and 1.0 once started, the layout of the paper's
# estimator's own filter (BfgsEstimatorBase's state group 6).
RegressorLowpassState = namedview("RegressorLowpassState",
                                  axis_fields("p", "v") + ["started"])
# The estimator ports the stage reads, beyond measured_state, to take the
# samples the paper's estimator takes.
PASSED_THROUGH = ("measured_force", "contact", "desired_force")


class RegressorLowpass(LeafSystem):
    """The first-order low-pass y[n] = alpha y[n-1] + (1 - alpha) x[n] of
    measured_state, sampled every `period` at `offset`, alpha from the -3 dB
    cutoff as the sensor's (lowpass_coefficient), y = x at the first sample
    taken (systems.impedance_fit.lowpass, the function the paper's
    estimator filters with). A force that went through the sensor's
    low-pass H pairs with H(p) and H(p'): F = k H(p) + b H(p') + c holds for
    the linear H, while raw kinematics against the lagged force bias b low
    (docs/design.md).

    .. pydrake_system::

        name: RegressorLowpass
        input_ports:
        - measured_state
        - measured_force
        - contact
        - desired_force
        output_ports:
        - filtered_state

    measured_state (6), [p, p']; measured_force (3), contact (1) and
    desired_force (3) as an estimator's (ImpedanceEstimatorBase). The
    samples taken are those the paper's estimator filters: without contact
    (contact not above 0.5) every sample whose [p, p'] is finite; in contact
    every sample whose reading, [p, p'] and desired force are all finite
    (the estimators reject the others).

    filtered_state (6): y[n] at the sample instants, computed from the
    inputs (direct feedthrough) and the state y[n-1], so that an estimator
    sampling at the same period and offset reads the y[n] of its own sample;
    at a sample not taken, measured_state as it is.

    Discrete state, RegressorLowpassState: y (6) and started (1).
    """

    def __init__(self, period, cutoff_hz, offset=0.0):
        super().__init__()
        if not (period > 0 and math.isfinite(period)):
            raise ValueError(f"period must be a finite number > 0, got {period!r}")
        if not (cutoff_hz > 0 and math.isfinite(cutoff_hz)):
            raise ValueError(f"cutoff_hz must be a finite number > 0, got {cutoff_hz!r}")
        self.period = float(period)
        self.alpha = lowpass_coefficient(cutoff_hz, period)
        self._state_in = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._desired_force = self.DeclareVectorInputPort("desired_force", 3)
        self._filtered = int(self.DeclareDiscreteState(
            np.zeros(len(RegressorLowpassState.get_fields()))))
        self.DeclareVectorOutputPort("filtered_state", 6, self._calc_filtered)
        self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._update)

    def _next(self, context):
        """(the sample's [p, p'], the filter's new state or None when the
        sample is not taken)."""
        x = self._state_in.Eval(context).tolist()
        if self._contact.Eval(context)[0] > 0.5:
            taken = x + self._force.Eval(context).tolist() \
                + self._desired_force.Eval(context).tolist()
        else:
            taken = x
        if not all(map(math.isfinite, taken)):
            return x, None
        return x, lowpass(context.get_discrete_state(self._filtered).value().tolist(), x,
                          self.alpha)

    def _calc_filtered(self, context, output):
        x, y = self._next(context)
        output.set_value(x if y is None else y[:6])

    def _update(self, context, discrete_state):
        _, y = self._next(context)
        if y is not None:  # a sample not taken leaves the filter as it was
            discrete_state.set_value(self._filtered, np.array(y))


class RegressorLowpassEstimator(Diagram):
    """An estimator (an ImpedanceEstimatorBase) behind a RegressorLowpass at
    the estimator's period and `offset`: the estimator's ports under their
    names, measured_state entering the filter and the filter's output
    entering the estimator. `estimator` and `lowpass` are the two systems
    and `period` the estimator's.

    .. pydrake_system::

        name: RegressorLowpassEstimator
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
    """

    def __init__(self, estimator, cutoff_hz, offset=0.0):
        super().__init__()
        builder = DiagramBuilder()
        self.estimator = builder.AddNamedSystem("estimator", estimator)
        self.lowpass = builder.AddNamedSystem(
            "regressor_lowpass", RegressorLowpass(estimator.period, cutoff_hz, offset))
        builder.Connect(self.lowpass.GetOutputPort("filtered_state"),
                        estimator.GetInputPort("measured_state"))
        for i in range(estimator.num_input_ports()):  # in the estimator's order
            name = estimator.get_input_port(i).get_name()
            if name == "measured_state":
                builder.ExportInput(self.lowpass.GetInputPort(name), name)
            else:
                builder.ExportInput(estimator.get_input_port(i), name)
                if name in PASSED_THROUGH:
                    builder.ConnectInput(name, self.lowpass.GetInputPort(name))
        for i in range(estimator.num_output_ports()):
            port = estimator.get_output_port(i)
            builder.ExportOutput(port, port.get_name())
        builder.BuildInto(self)
        self.period = estimator.period


def lowpass_series(x, alpha, taken=None):
    """The same filter on one recorded series x (N,) of positions or
    velocities: y[n] = alpha y[n-1] + (1 - alpha) x[n] over the samples
    `taken` (a boolean (N,); default the finite ones), y = x at the first;
    a sample not taken keeps its own value and leaves the filter as it was.
    The arithmetic is RegressorLowpass's, entry by entry (the same floats)."""
    x = np.asarray(x, float)
    taken = np.isfinite(x) if taken is None else np.asarray(taken, bool)
    y = x.copy()
    a, one_minus_a = float(alpha), 1.0 - float(alpha)
    state = None
    for n, xn in enumerate(x.tolist()):
        if not taken[n]:
            continue
        state = xn if state is None else a * state + one_minus_a * xn
        y[n] = state
    return y
