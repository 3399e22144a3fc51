"""A protective stop, like a robot controller's: it watches the measured force,
the tool's speed and how far the tool has gone past the surface, and when one
crosses its limit it takes the command away and ends the run."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.symbolic import (Variable, abs as sym_abs, if_then_else, logical_and, logical_not,
                              logical_or)
from pydrake.systems.framework import (BasicVector, Diagram, DiagramBuilder, EventStatus,
                                       LeafSystem, NumericParameterIndex)
from pydrake.systems.primitives import Multiplexer, SymbolicVectorSystem

# The limits, in the order they are checked; `limit` in the state is the
# 1-based index of the one that tripped (0: none).
LIMITS = ("max_force", "max_tip_speed", "max_penetration")
# The state as the status output reports it: [tripped, time, limit, value].
STATUS_SIZE = 4

_SCALARS = ["tripped", "trip_time", "limit", "value", "detected"]
_VECTORS = ["detection", "trip_command", "stop_command"]  # 3 each
MonitorState = namedview("MonitorState", _SCALARS + [
    f"{name}_{axis}" for name in _VECTORS for axis in "xyz"])
# The vector fields' slices of the state (the position at detection, the
# command at the trip, the stop's command).
DETECTION, TRIP_COMMAND, STOP_COMMAND = (
    slice(len(_SCALARS) + 3 * i, len(_SCALARS) + 3 * i + 3) for i in range(3))
_TRIPPED, _TRIP_TIME, _LIMIT, _VALUE, _DETECTED = (
    MonitorState.get_fields().index(name) for name in _SCALARS)
MonitorParameters = namedview("MonitorParameters", [
    "max_force", "max_tip_speed", "max_penetration", "deceleration"])
_LIMIT_INDICES = tuple(MonitorParameters.get_fields().index(name) for name in LIMITS)
_DECELERATION = MonitorParameters.get_fields().index("deceleration")


def penetration(position, surface, detected_at, has_estimate, axes):
    """How far past the surface the tool is, on the task axes (positive into
    it): past the estimated surface where there is an estimate, past the
    position at detection where there is none. None before detection."""
    if detected_at is None:
        return None
    depth = -math.inf
    for i in axes:
        ref = surface[i] if has_estimate[i] > 0.5 and math.isfinite(surface[i]) \
            else detected_at[i]
        depth = max(depth, position[i] - ref)
    return depth


def ramp_down(command, elapsed, deceleration):
    """The command of a stop that brings `command` (a velocity) to zero along
    its direction at `deceleration`, `elapsed` after the stop began; with
    deceleration 0 the command is removed at once."""
    size = math.sqrt(sum(c * c for c in command))
    if not deceleration > 0 or size == 0.0:
        return [0.0, 0.0, 0.0]
    factor = max(0.0, 1.0 - deceleration * elapsed / size)
    return [factor * c for c in command]


class ProtectiveStopMonitor(LeafSystem):
    """Checks the limits every `period` and latches the first one crossed.

    .. pydrake_system::

        name: ProtectiveStopMonitor
        input_ports:
        - measured_state
        - measured_force
        - contact
        - surface_position
        - has_estimate
        - command
        - alert
        output_ports:
        - enable
        - stop_command
        - status
        - monitor_state
        - limits

    measured_state (6) is [p, p'] in the task frame, measured_force (3) the
    sensor's reading (a NaN dropout is no information and trips nothing),
    contact (1) the sensor's flag, surface_position and has_estimate (3 each)
    the estimator's, command (3) what the controller commands. enable (1) is
    1 until a limit trips, then 0; stop_command (3) is 0 until then, and
    afterwards the stop's own command (`ramp_down` of the command at the
    trip). status (4) is [tripped, trip time, limit (1-based index into
    LIMITS), the value that crossed it]. The limits: the norm of the measured
    force above max_force (N), the norm of p' above max_tip_speed (m/s), the
    `penetration` above max_penetration (m) on the task `axes`. A limit of
    inf is off. When the stop is complete (at once with deceleration 0, or
    once the ramp reaches zero) the update asks the Simulator to end the run.

    alert (1): the checks run only on the samples where it is nonzero; 1
    always checks. `limit_alert` computes it in C++ (nonzero near a limit, at
    the first contact and after the trip), which is how `ProtectiveStop`
    wires it: the trip is the same, and the samples far from every limit
    cost no Python. monitor_state is the state (MonitorState), limits the
    parameters (MonitorParameters), both for `limit_alert` and the gate.
    """

    def __init__(self, max_force, max_tip_speed, max_penetration, period, offset=0.0,
                 axes=(0, 1, 2), deceleration=0.0):
        super().__init__()
        if not period > 0:
            raise ValueError("period must be > 0")
        # The task axes are the diagram's structure, fixed at construction.
        self._axes = sorted(set(axes))
        limits = self.DeclareNumericParameter(BasicVector(
            [max_force, max_tip_speed, max_penetration, deceleration]))
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._surface = self.DeclareVectorInputPort("surface_position", 3)
        self._has = self.DeclareVectorInputPort("has_estimate", 3)
        self._command = self.DeclareVectorInputPort("command", 3)
        self._alert = self.DeclareVectorInputPort("alert", 1)
        held = self.DeclareDiscreteState(len(MonitorState.get_fields()))
        self.DeclareStateOutputPort("monitor_state", held)
        self.period = float(period)
        self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._update)
        deps = {self.discrete_state_ticket(held)}
        self.DeclareVectorOutputPort(
            "enable", 1, lambda c, o: o.SetAtIndex(0, 1.0 - self._view(c).tripped),
            prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "stop_command", 3, lambda c, o: o.set_value(
                np.asarray(self._view(c))[STOP_COMMAND]), prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "status", STATUS_SIZE, lambda c, o: o.set_value(
                np.asarray(self._view(c))[:STATUS_SIZE]), prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "limits", len(MonitorParameters.get_fields()),
            lambda c, o: o.set_value(c.get_numeric_parameter(0).value()),
            prerequisites_of_calc={self.numeric_parameter_ticket(NumericParameterIndex(limits))})

    @property
    def axes(self):
        """The task axes the penetration is checked on."""
        return list(self._axes)

    @staticmethod
    def _view(context):
        return MonitorState(context.get_discrete_state(0).value())

    def _update(self, context, discrete_state):
        # Every sample of the run passes here: plain floats and the fields'
        # indices (a view's property per read costs more than the check).
        if self._alert.Eval(context)[0] == 0.0:  # far from every limit
            return EventStatus.Succeeded()
        x = discrete_state.get_mutable_value(0)
        prm = context.get_numeric_parameter(0).value().tolist()
        t = context.get_time()
        if x[_TRIPPED] > 0.5:
            stop = ramp_down(x[TRIP_COMMAND].tolist(), t - x[_TRIP_TIME], prm[_DECELERATION])
            x[STOP_COMMAND] = stop
            if not any(stop):
                return self._terminate(MonitorState(x))
            return EventStatus.Succeeded()
        p0, p1, p2, v0, v1, v2 = self._state.Eval(context).tolist()
        if not x[_DETECTED] > 0.5 and self._contact.Eval(context)[0] > 0.5:
            x[_DETECTED] = 1.0
            x[DETECTION] = (p0, p1, p2)
        f0, f1, f2 = self._force.Eval(context).tolist()
        force = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)  # NaN for a NaN dropout: no trip
        values = [force if force == force else None, math.sqrt(v0 * v0 + v1 * v1 + v2 * v2),
                  None]
        if x[_DETECTED] > 0.5:
            values[2] = penetration((p0, p1, p2), self._surface.Eval(context).tolist(),
                                    x[DETECTION].tolist(), self._has.Eval(context).tolist(),
                                    self._axes)
        for index, value in enumerate(values):
            if value is not None and value > prm[_LIMIT_INDICES[index]]:
                x[_TRIPPED], x[_TRIP_TIME], x[_LIMIT], x[_VALUE] = 1.0, t, index + 1.0, value
                trip_command = self._command.Eval(context).tolist()
                x[TRIP_COMMAND] = trip_command
                stop = ramp_down(trip_command, 0.0, prm[_DECELERATION])
                x[STOP_COMMAND] = stop
                if not any(stop):
                    return self._terminate(MonitorState(x))
                break
        return EventStatus.Succeeded()

    def _terminate(self, x):
        return EventStatus.ReachedTermination(
            self, f"protective stop: {LIMITS[int(x.limit) - 1]} crossed "
                  f"({x.value:.6g} at t = {x.trip_time:.6g} s)")


# How far below a limit `limit_alert` already calls the Python check: the
# alert's arithmetic (squared norms) rounds differently from the check's.
_ALERT_MARGIN = 1e-9


def limit_alert(axes):
    """alert = 1 where ProtectiveStopMonitor's check has something to do: a
    limit within _ALERT_MARGIN of being crossed (or a NaN in what it
    measures), the first contact not yet latched, or the stop tripped; 0
    elsewhere. Input [measured_state (6), measured_force (3), contact (1),
    surface_position (3), has_estimate (3), monitor_state, limits], as the
    monitor's ports. A SymbolicVectorSystem (C++)."""
    p = [Variable(f"p_{i}") for i in range(3)]
    v = [Variable(f"v_{i}") for i in range(3)]
    f = [Variable(f"f_{i}") for i in range(3)]
    contact = Variable("contact")
    surface = [Variable(f"surface_{i}") for i in range(3)]
    has = [Variable(f"has_{i}") for i in range(3)]
    x = [Variable(f"x_{name}") for name in MonitorState.get_fields()]
    prm = [Variable(f"limit_{name}") for name in MonitorParameters.get_fields()]

    def near(value, limit):  # not safely below the limit (NaN counts as near)
        return logical_not(value < limit * (1.0 - _ALERT_MARGIN))

    detected = x[_DETECTED] > 0.5
    force_sq = f[0] * f[0] + f[1] * f[1] + f[2] * f[2]
    speed_sq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    max_force, max_speed, max_depth = (prm[i] for i in _LIMIT_INDICES)
    checks = [x[_TRIPPED] > 0.5, logical_and(logical_not(detected), contact > 0.5),
              near(force_sq, max_force * max_force), near(speed_sq, max_speed * max_speed)]
    for i in axes:  # `penetration`, per axis
        ref = if_then_else(logical_and(has[i] > 0.5, sym_abs(surface[i]) < math.inf),
                           surface[i], x[DETECTION][i])
        checks.append(logical_and(detected, near(p[i] - ref, max_depth)))
    alert = checks[0]
    for check in checks[1:]:
        alert = logical_or(alert, check)
    return SymbolicVectorSystem(input=p + v + f + [contact] + surface + has + x + prm,
                                output=[if_then_else(alert, 1.0, 0.0)])


def command_gate():
    """command = (1 - tripped) * controller_command + stop_command: the
    controller's command passed through until the stop, the stop's own
    command after it. Input [controller_command (3), monitor_state]. A
    SymbolicVectorSystem (evaluated in C++ at whatever rate consumes it)."""
    u = [Variable(f"u_{i}") for i in range(3)]
    x = [Variable(f"x_{name}") for name in MonitorState.get_fields()]
    enable = 1.0 - x[_TRIPPED]
    stop = x[STOP_COMMAND]
    return SymbolicVectorSystem(input=u + x,
                                output=[enable * u[i] + stop[i] for i in range(3)])


class ProtectiveStop(Diagram):
    """`ProtectiveStopMonitor` with its `limit_alert`, and (with gate)
    `command_gate`: the controller's command in, the command the robot gets
    out.

    .. pydrake_system::

        name: ProtectiveStop
        input_ports:
        - measured_state
        - measured_force
        - contact
        - surface_position
        - has_estimate
        - command
        output_ports:
        - command
        - status

    Arguments: ProtectiveStopMonitor's; gate: without it there is no
    command output (a force command removed at the trip, where the run ends,
    goes to the plant ungated); monitor_type: the monitor's type, with
    ProtectiveStopMonitor's arguments (default this module's
    ProtectiveStopMonitor; systems.compiled.ProtectiveStopMonitor is its
    compiled twin)."""

    def __init__(self, max_force, max_tip_speed, max_penetration, period, offset=0.0,
                 axes=(0, 1, 2), deceleration=0.0, gate=True, monitor_type=None):
        Diagram.__init__(self)
        builder = DiagramBuilder()
        monitor_type = monitor_type or ProtectiveStopMonitor
        monitor = builder.AddNamedSystem("monitor", monitor_type(
            max_force, max_tip_speed, max_penetration, period, offset, axes, deceleration))
        watched = ("measured_state", "measured_force", "contact", "surface_position",
                   "has_estimate")
        alert = builder.AddNamedSystem("alert", limit_alert(monitor.axes))
        sizes = [monitor.GetInputPort(n).size() for n in watched] + [
            monitor.GetOutputPort(n).size() for n in ("monitor_state", "limits")]
        alert_inputs = builder.AddNamedSystem("alert_inputs", Multiplexer(sizes))
        for i, name in enumerate(watched):
            inner = builder.ExportInput(monitor.GetInputPort(name), name)
            builder.ConnectInput(inner, alert_inputs.get_input_port(i))
        builder.Connect(monitor.GetOutputPort("monitor_state"),
                        alert_inputs.get_input_port(len(watched)))
        builder.Connect(monitor.GetOutputPort("limits"),
                        alert_inputs.get_input_port(len(watched) + 1))
        builder.Connect(alert_inputs.get_output_port(), alert.get_input_port())
        builder.Connect(alert.get_output_port(), monitor.GetInputPort("alert"))
        command = builder.ExportInput(monitor.GetInputPort("command"), "command")
        if gate:
            gate = builder.AddNamedSystem("gate", command_gate())
            mux = builder.AddNamedSystem("gate_inputs", Multiplexer(
                [3, monitor.GetOutputPort("monitor_state").size()]))
            builder.ConnectInput(command, mux.get_input_port(0))
            builder.Connect(monitor.GetOutputPort("monitor_state"), mux.get_input_port(1))
            builder.Connect(mux.get_output_port(), gate.get_input_port())
            builder.ExportOutput(gate.get_output_port(), "command")
        builder.ExportOutput(monitor.GetOutputPort("status"), "status")
        builder.BuildInto(self)
        self.monitor = monitor
