"""The compiled protective-stop monitor (systems.compiled.ProtectiveStopMonitor)
against the Python ProtectiveStopMonitor it mirrors: the same state to the
bit after every sample, the same trip, ramp and termination message, on
signals at the limits, and over the runs that trip."""

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

import systems.protective_stop as protective_stop
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems import compiled
from systems.protective_stop import ProtectiveStop, ProtectiveStopMonitor
from test_compiled_hybrid_controller import periodic_update, same_bits

LIMITS = (100.0, 1.0, 0.01)


def random_inputs(rng):
    """Signals at the limits to the last digits, NaN dropouts, surfaces with
    and without an estimate, contact or not, alert or not."""
    near = lambda limit: limit * (1.0 + rng.choice([-1e-12, 0.0, 1e-12, -1e-3, 1e-3]))
    force = rng.normal(size=3)
    force *= near(LIMITS[0]) / np.linalg.norm(force)
    if rng.random() < 0.2:
        force[:] = math.nan
    speed = rng.normal(size=3)
    speed *= near(LIMITS[1]) / np.linalg.norm(speed)
    surface = rng.choice([0.02, math.nan, math.inf], size=3)
    has = rng.integers(0, 2, size=3).astype(float)
    position = np.where(has > 0.5, surface, 0.0) + near(LIMITS[2])
    position[~np.isfinite(position)] = near(LIMITS[2])
    return {"measured_state": np.concatenate([position, speed]), "measured_force": force,
            "contact": [float(rng.random() < 0.5)], "surface_position": surface,
            "has_estimate": has, "command": rng.normal(size=3),
            "alert": [float(rng.random() < 0.8)]}


@pytest.mark.parametrize("deceleration, axes", [(0.0, (0, 1, 2)), (10.0, (2,)),
                                                (3.0, (0, 2))])
def test_every_sample_equals_the_python_monitors_bit_for_bit(deceleration, axes):
    rng = np.random.default_rng(int(deceleration))
    trips = 0
    for _ in range(60):
        systems = (ProtectiveStopMonitor(*LIMITS, period=1e-3, axes=axes,
                                         deceleration=deceleration),
                   compiled.ProtectiveStopMonitor(*LIMITS, period=1e-3, axes=axes,
                                                  deceleration=deceleration))
        contexts = [s.CreateDefaultContext() for s in systems]
        for sample in range(8):
            values = random_inputs(rng)
            for system, context in zip(systems, contexts):
                for name, value in values.items():
                    system.GetInputPort(name).FixValue(context, value)
                context.SetTime(sample * 1e-3)
                context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context))
            states = [c.get_discrete_state_vector().CopyToVector() for c in contexts]
            assert same_bits(*states), values
            for name in ("enable", "stop_command", "status", "monitor_state", "limits"):
                assert same_bits(*(s.GetOutputPort(name).Eval(c)
                                   for s, c in zip(systems, contexts))), name
        trips += states[0][0] == 1.0
    assert trips > 10  # the trips and the ramps were exercised


@pytest.mark.parametrize("deceleration", [0.0, 200.0])
def test_the_stop_ends_the_run_with_the_python_monitors_message(deceleration):
    reports = []
    for monitor_type in (ProtectiveStopMonitor, compiled.ProtectiveStopMonitor):
        monitor = monitor_type(*LIMITS, period=1e-3, deceleration=deceleration)
        context = monitor.CreateDefaultContext()
        for name, value in (("measured_state", [0, 0, 0, 0, 0, 0]),
                            ("measured_force", [0, 0, 150.0]), ("contact", [1.0]),
                            ("surface_position", [0, 0, 0.02]), ("has_estimate", [0, 0, 1]),
                            ("command", [1.0, 2.0, 3.0]), ("alert", [1.0])):
            monitor.GetInputPort(name).FixValue(context, value)
        status = Simulator(monitor, context).AdvanceTo(1.0)
        assert status.reason() == status.ReturnReason.kReachedTerminationCondition
        reports.append((status.FormatMessage().split("with message: ")[1], context.get_time(),
                        context.get_discrete_state_vector().CopyToVector()))
    assert reports[0][:2] == reports[1][:2]
    assert same_bits(reports[0][2], reports[1][2])


def test_same_ports_parameters_state_events_and_attributes():
    python = ProtectiveStopMonitor(*LIMITS, period=2e-3, offset=1e-3, axes=(2, 0))
    cxx = compiled.ProtectiveStopMonitor(*LIMITS, period=2e-3, offset=1e-3, axes=(2, 0))
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert same_bits(pc.get_numeric_parameter(0).value(), cc.get_numeric_parameter(0).value())
    assert same_bits(pc.get_discrete_state_vector().CopyToVector(),
                     cc.get_discrete_state_vector().CopyToVector())
    assert periodic_update(python) == periodic_update(cxx)
    assert (list(cxx.axes), cxx.period) == (python.axes, python.period)


def test_bad_periods_are_refused_as_by_the_python_monitor():
    with pytest.raises(ValueError, match="period"):
        compiled.ProtectiveStopMonitor(*LIMITS, period=0.0)


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{safety: {max_force: 56}, simulation_duration: 1.5}"),
    ("ur10_aluminium_plate", "{safety: {max_force: 55}, simulation_duration: 1.5}"),
], ids=["sim1-force-stop", "ur10-ramped-stop"])
@pytest.mark.usefixtures("python_loop")
def test_runs_that_trip_end_as_with_the_python_monitor(monkeypatch, name, text):
    """ProtectiveStop built with the compiled monitor: the same logs and the
    same stop."""
    scenario = load_scenario(name, text)
    runs = []
    for monitor in (ProtectiveStopMonitor, compiled.ProtectiveStopMonitor):
        monkeypatch.setattr(protective_stop, "ProtectiveStopMonitor", monitor)
        built = ProtectiveStop(*LIMITS, period=1e-3).monitor
        assert isinstance(built, ProtectiveStopMonitor) == (monitor is ProtectiveStopMonitor)
        runs.append(simulate(scenario)[1])
    assert set(runs[0]) == set(runs[1])
    for key in runs[0]:
        assert same_bits(runs[0][key], runs[1][key]), key
    assert runs[0]["protective_stop"][0] == 1.0  # it tripped
