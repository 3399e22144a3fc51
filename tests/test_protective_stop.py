"""The protective stop alone, through its ports: each limit trips above its
threshold and not at it, the first limit in LIMITS order wins, the trip is
latched with the limit, value and time it reports, and the command is taken
away (at once, or the speed command ramped to zero at the stated rate)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydrake.systems.analysis import Simulator

from systems.protective_stop import LIMITS, ProtectiveStop, ProtectiveStopMonitor

PERIOD = 1e-3
MAX_FORCE, MAX_SPEED, MAX_DEPTH = 100.0, 1.0, 0.01
QUIET = {"measured_state": [0.0] * 6, "measured_force": [0.0, 0.0, 20.0], "contact": [1.0],
         "surface_position": [0.0, 0.0, 0.0], "has_estimate": [0.0, 0.0, 1.0],
         "command": [0.3, 0.0, 0.4]}


def reading(limit, value):
    """Inputs (on top of QUIET) that put `limit`'s measured value at `value`
    exactly: one axis each, the penetration past an estimated surface at 0."""
    if limit == "max_force":
        return {"measured_force": [0.0, 0.0, value]}
    if limit == "max_tip_speed":
        return {"measured_state": [0.0, 0.0, 0.0, 0.0, 0.0, value]}
    return {"measured_state": [0.0, 0.0, value, 0.0, 0.0, 0.0]}


def fix(system, context, **inputs):
    for name, value in inputs.items():
        system.GetInputPort(name).FixValue(context, np.asarray(value, float))


def stop_and_simulator(deceleration=0.0, **limits):
    stop = ProtectiveStop(limits.get("max_force", MAX_FORCE),
                          limits.get("max_tip_speed", MAX_SPEED),
                          limits.get("max_penetration", MAX_DEPTH), PERIOD,
                          deceleration=deceleration)
    simulator = Simulator(stop)
    fix(stop, simulator.get_mutable_context(), **QUIET)
    return stop, simulator


def status(stop, context):
    return stop.GetOutputPort("status").Eval(context).copy()


@pytest.mark.parametrize("limit", LIMITS)
def test_each_limit_trips_above_its_threshold_not_at_it(limit):
    threshold = {"max_force": MAX_FORCE, "max_tip_speed": MAX_SPEED,
                 "max_penetration": MAX_DEPTH}[limit]
    stop, simulator = stop_and_simulator()
    context = simulator.get_mutable_context()
    fix(stop, context, **reading(limit, threshold))
    result = simulator.AdvanceTo(0.0105)  # eleven samples at the limit
    assert result.reason() == result.ReturnReason.kReachedBoundaryTime
    np.testing.assert_array_equal(status(stop, context), [0.0, 0.0, 0.0, 0.0])
    above = math.nextafter(threshold, math.inf)
    fix(stop, context, **reading(limit, above))
    result = simulator.AdvanceTo(1.0)
    assert result.reason() == result.ReturnReason.kReachedTerminationCondition
    assert f"protective stop: {limit} crossed" in result.FormatMessage()
    tripped, when, which, value = status(stop, context)
    # The first sample after the crossing, at t = 11 ms.
    assert tripped == 1.0 and when == pytest.approx(0.011, abs=1e-12)
    assert LIMITS[int(which) - 1] == limit and value == above
    assert context.get_time() == pytest.approx(0.011, abs=1e-12)  # the run ends there


def test_the_force_limit_is_on_the_norm_and_a_limit_of_inf_is_off():
    stop, simulator = stop_and_simulator(max_tip_speed=math.inf)
    context = simulator.get_mutable_context()
    fix(stop, context, measured_force=[30.0, 40.0, 90.0],  # norm 103, no axis above 100
        measured_state=[0.0, 0.0, 0.0, 0.0, 0.0, 1e6])  # the speed limit is off
    simulator.AdvanceTo(0.01)
    np.testing.assert_allclose(status(stop, context), [1.0, 0.0, 1.0, math.sqrt(10600.0)],
                               rtol=1e-15)


@pytest.mark.parametrize("over, expected", [
    (("max_force", "max_tip_speed", "max_penetration"), "max_force"),
    (("max_tip_speed", "max_penetration"), "max_tip_speed")])
def test_the_first_limit_in_order_is_the_one_reported(over, expected):
    stop, simulator = stop_and_simulator()
    context = simulator.get_mutable_context()
    values = {"max_force": 2 * MAX_FORCE, "max_tip_speed": 2 * MAX_SPEED,
              "max_penetration": 2 * MAX_DEPTH}
    state = np.zeros(6)
    for limit in over:
        inputs = reading(limit, values[limit])
        if "measured_state" in inputs:
            state += inputs["measured_state"]
        else:
            fix(stop, context, **inputs)
    fix(stop, context, measured_state=state)
    simulator.AdvanceTo(0.01)
    assert status(stop, context)[2:].tolist() == [LIMITS.index(expected) + 1.0,
                                                  values[expected]]


def test_penetration_is_measured_from_the_first_contact_without_an_estimate():
    """No estimate: the depth is past the position at the first contact,
    latched there; before any contact nothing is deep, however far."""
    stop, simulator = stop_and_simulator()
    context = simulator.get_mutable_context()
    fix(stop, context, contact=[0.0], has_estimate=[0.0, 0.0, 0.0],
        measured_state=[0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    simulator.AdvanceTo(0.0055)
    assert status(stop, context)[0] == 0.0  # a metre down, but never in contact
    fix(stop, context, contact=[1.0], measured_state=[0.0, 0.0, 0.1, 0.0, 0.0, 0.0])
    simulator.AdvanceTo(0.0105)  # detected at z = 0.1
    fix(stop, context, contact=[0.0], measured_state=[0.0, 0.0, 0.105, 0.0, 0.0, 0.0])
    simulator.AdvanceTo(0.0155)
    fix(stop, context, contact=[1.0], measured_state=[0.0, 0.0, 0.109, 0.0, 0.0, 0.0])
    simulator.AdvanceTo(0.0205)  # a second contact deeper: 9 mm past the first, no trip
    assert status(stop, context)[0] == 0.0
    fix(stop, context, measured_state=[0.0, 0.0, 0.1105, 0.0, 0.0, 0.0])
    simulator.AdvanceTo(1.0)
    np.testing.assert_allclose(status(stop, context), [1.0, 0.021, 3.0, 0.0105], atol=1e-12)


def test_the_monitor_checks_only_where_the_alert_is_nonzero():
    monitor = ProtectiveStopMonitor(MAX_FORCE, MAX_SPEED, MAX_DEPTH, PERIOD)
    simulator = Simulator(monitor)
    context = simulator.get_mutable_context()
    fix(monitor, context, **{**QUIET, **reading("max_force", 2 * MAX_FORCE)}, alert=[0.0])
    simulator.AdvanceTo(0.0105)
    assert monitor.GetOutputPort("enable").Eval(context)[0] == 1.0
    fix(monitor, context, alert=[1.0])
    simulator.AdvanceTo(1.0)
    assert monitor.GetOutputPort("status").Eval(context)[:3].tolist() == pytest.approx(
        [1.0, 0.011, 1.0], abs=1e-12)
    assert monitor.GetOutputPort("enable").Eval(context)[0] == 0.0


def test_the_speed_command_ramps_to_zero_at_the_deceleration_and_the_trip_is_latched():
    """The UR10's stop (speedl): before the trip the controller's command
    passes the gate unchanged; from the trip, the command at the trip
    along its direction, its size falling by `deceleration` per second at
    each sample; the run ends at the sample it reaches zero. The status
    keeps the first trip, whatever the inputs do after it."""
    deceleration, command = 10.0, np.array([0.3, 0.0, 0.4])  # |command| 0.5 m/s
    stop, simulator = stop_and_simulator(deceleration=deceleration)
    context = simulator.get_mutable_context()
    fix(stop, context, command=command)
    simulator.AdvanceTo(0.0205)
    np.testing.assert_array_equal(stop.GetOutputPort("command").Eval(context), command)
    fix(stop, context, **reading("max_tip_speed", 1.5))
    simulator.AdvanceTo(0.0215)  # tripped at the sample t = 21 ms
    trip = status(stop, context)
    np.testing.assert_allclose(trip, [1.0, 0.021, 2.0, 1.5], atol=1e-12)
    np.testing.assert_allclose(stop.GetOutputPort("command").Eval(context), command,
                               atol=1e-12)
    # Back below every limit, a new command, then another limit crossed: none
    # of it reaches the status or the stop's command.
    fix(stop, context, measured_state=np.zeros(6), command=[-1.0, 2.0, 0.0])
    sizes = []
    for n in range(1, 60):
        if n == 10:
            fix(stop, context, **reading("max_force", 5 * MAX_FORCE))
        result = simulator.AdvanceTo(0.0215 + n * PERIOD)
        if result.reason() == result.ReturnReason.kReachedTerminationCondition:
            break
        out = stop.GetOutputPort("command").Eval(context)
        size = np.linalg.norm(out)
        np.testing.assert_allclose(out, size / 0.5 * command, atol=1e-12)  # its direction
        assert size == pytest.approx(0.5 - deceleration * n * PERIOD, abs=1e-12)
        sizes.append(size)
        np.testing.assert_array_equal(status(stop, context), trip)
    # 0.5 m/s at 10 m/s^2: zero 50 ms after the trip, where the run ends.
    assert len(sizes) == 49 and context.get_time() == pytest.approx(0.071, abs=1e-12)
    np.testing.assert_array_equal(status(stop, context), trip)


def test_a_stop_without_deceleration_removes_the_command_at_the_trip():
    stop, simulator = stop_and_simulator()
    context = simulator.get_mutable_context()
    fix(stop, context, **reading("max_force", 2 * MAX_FORCE))
    simulator.AdvanceTo(1.0)
    np.testing.assert_array_equal(stop.GetOutputPort("command").Eval(context), 0.0)
    assert stop.monitor.GetOutputPort("enable").Eval(
        stop.monitor.GetMyContextFromRoot(context))[0] == 0.0


_STOP = ProtectiveStop(MAX_FORCE, MAX_SPEED, MAX_DEPTH, PERIOD)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(limit=st.sampled_from(LIMITS), threshold=st.floats(1e-3, 1e3),
       ulps=st.integers(-3, 3))
def test_a_limit_set_in_the_context_trips_exactly_when_crossed(limit, threshold, ulps):
    """The limits are the monitor's parameters, read from the Context (by
    both the check and the compiled alert): values within a few ulps of a
    threshold trip iff above it."""
    simulator = Simulator(_STOP)
    context = simulator.get_mutable_context()
    fix(_STOP, context, **{**QUIET, "measured_force": [0.0, 0.0, 0.0]})
    monitor_context = _STOP.monitor.GetMyMutableContextFromRoot(context)
    limits = monitor_context.get_mutable_numeric_parameter(0)
    limits.SetAtIndex(LIMITS.index(limit), threshold)
    value = threshold
    for _ in range(abs(ulps)):
        value = math.nextafter(value, math.inf if ulps > 0 else 0.0)
    fix(_STOP, context, **reading(limit, value))
    simulator.AdvanceTo(0.0035)
    tripped = status(_STOP, context)
    assert tripped[0] == (1.0 if ulps > 0 else 0.0)
    if ulps > 0:
        assert tripped[2:].tolist() == [LIMITS.index(limit) + 1.0, value]
