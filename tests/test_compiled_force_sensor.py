"""The compiled sensor (systems.compiled.ThresholdedForceSensor) against the
Python ThresholdedForceSensor it mirrors: the same readings to the bit,
every stage, logged at its samples and between them, and over closed loops."""

import numpy as np
import pytest

import diagrams.force_sensor as force_sensor
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems import compiled
from systems.thresholded_force_sensor import ThresholdedForceSensor
from test_compiled_hybrid_controller import periodic_update, same_bits
from test_symbolic_force_sensor import STAGES, readings

STATELESS = {
    "threshold-only": {},
    "bias-quantum-range": dict(bias=[0.3, -0.2, 0.1], quantum=0.01, range=5.0),
}


@pytest.mark.parametrize("stage", list(STAGES) + list(STATELESS))
@pytest.mark.parametrize("period, log_period", [(2e-4, 2e-4), (1e-3, 3e-4)],
                         ids=["at-its-samples", "between-samples"])
def test_readings_equal_the_python_sensors_bit_for_bit(stage, period, log_period):
    settings = dict({**STAGES, **STATELESS}[stage], seed=7, period=period)
    python = readings(ThresholdedForceSensor(2.0, **settings), period, log_period)
    cxx = readings(compiled.ThresholdedForceSensor(2.0, **settings), period, log_period)
    assert same_bits(python, cxx)


def test_an_offset_and_draws_past_a_block_are_the_python_sensors():
    settings = dict(STAGES["ur10-like"], seed=11, period=2e-5, offset=7e-5)
    assert 0.1 / 2e-5 > compiled.DRAW_BLOCK  # the run needs a second block of draws
    python = readings(ThresholdedForceSensor(2.0, **settings), 2e-5, 1e-4)
    cxx = readings(compiled.ThresholdedForceSensor(2.0, **settings), 2e-5, 1e-4)
    assert same_bits(python, cxx)


@pytest.mark.parametrize("stage", ["ur10-like", "threshold-only"])
def test_same_ports_parameters_state_and_events(stage):
    settings = dict({**STAGES, **STATELESS}[stage], seed=5, offset=1e-4)
    python = ThresholdedForceSensor(3.0, **settings)
    cxx = compiled.ThresholdedForceSensor(3.0, **settings)
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert same_bits(pc.get_numeric_parameter(0).value(), cc.get_numeric_parameter(0).value())
    assert pc.num_discrete_state_groups() == cc.num_discrete_state_groups()
    if python.stateful:
        assert pc.get_discrete_state_vector().size() == cc.get_discrete_state_vector().size()
    assert periodic_update(python) == periodic_update(cxx)
    assert cxx.stateful == python.stateful


def test_bad_settings_are_refused_as_by_the_python_sensor():
    with pytest.raises(ValueError, match="period"):
        compiled.ThresholdedForceSensor(2.0, period=0.0)
    with pytest.raises(ValueError, match="dropout_mode"):
        compiled.ThresholdedForceSensor(2.0, dropout_mode="zero")


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3, "
                   "dropout_probability: 0.02, dropout_mode: nan}, simulation_duration: 1.0}"),
    ("ur10_aluminium_plate", "{simulation_duration: 1.0}"),
], ids=["sim1-noisy-nan-dropouts", "ur10-plate"])
@pytest.mark.usefixtures("python_loop")
def test_closed_loop_logs_equal_the_python_sensors(monkeypatch, name, text):
    scenario = load_scenario(name, text)
    logs = []
    for sensor in (ThresholdedForceSensor, compiled.ThresholdedForceSensor):
        monkeypatch.setattr(force_sensor, "make_force_sensor",
                            lambda threshold, duration, sensor=sensor, **settings:
                            sensor(threshold, **settings))
        logs.append(simulate(scenario)[1])
    assert set(logs[0]) == set(logs[1])
    for key in logs[0]:
        assert same_bits(logs[0][key], logs[1][key]), key
