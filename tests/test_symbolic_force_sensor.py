"""The C++-evaluated noisy sensor against the Python ThresholdedForceSensor
it replaces in the loop: the same readings bit for bit, every stage."""

import numpy as np
import pytest
from pydrake.symbolic import Variable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput, Multiplexer, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

import diagrams.force_sensor as force_sensor
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems.symbolic_force_sensor import SymbolicForceSensor, make_force_sensor, round_half_even
from systems.thresholded_force_sensor import ThresholdedForceSensor, block_draws, sample_draws

DURATION = 0.1


@pytest.mark.parametrize("seed", [0, 3, 2 ** 32 - 1, 2 ** 33])
def test_block_draws_are_sample_draws(seed):
    np.testing.assert_array_equal(
        block_draws(seed, 5, 200), np.array([sample_draws(seed, n) for n in range(5, 205)]))


def test_round_half_even_is_pythons_round():
    y = Variable("y")
    e = round_half_even(y)
    for value in (0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 0.49999999999999994, 2.4, -2.6, 7.0, 1e6 + 0.5):
        assert e.Evaluate({y: value}) == round(value), value


def readings(sensor, period, log_period):
    """The sensor's [measured_force, contact] logged every log_period over
    DURATION for a force ramping through the threshold on every axis."""
    t = np.linspace(0.0, DURATION + 0.05, 40)
    force = np.random.default_rng(1).normal(size=(3, t.size)) * 4.0
    builder = DiagramBuilder()
    source = builder.AddSystem(TrajectorySource(PiecewisePolynomial.FirstOrderHold(t, force)))
    sensor = builder.AddSystem(sensor)
    builder.Connect(source.get_output_port(), sensor.GetInputPort("force"))
    mux = builder.AddSystem(Multiplexer([3, 1]))
    builder.Connect(sensor.GetOutputPort("measured_force"), mux.get_input_port(0))
    builder.Connect(sensor.GetOutputPort("contact"), mux.get_input_port(1))
    logger = LogVectorOutput(mux.get_output_port(), builder, log_period)
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    simulator.AdvanceTo(DURATION)
    return logger.FindLog(simulator.get_context()).data()


STAGES = {
    "noise": dict(noise_std=[0.15, 0.15, 0.15]),
    "lowpass": dict(noise_std=[0.15, 0.2, 0.15], lowpass_cutoff_hz=50.0),
    "bias-walk": dict(noise_std=[0.1] * 3, bias=[0.3, -0.2, 0.1], bias_walk_std=[0.1, 0.2, 0.3]),
    "quantum-range": dict(noise_std=[0.1] * 3, quantum=0.01, range=5.0),
    "spikes": dict(noise_std=[0.1] * 3, spike_probability=0.05, spike_magnitude=3.0),
    "nan-dropouts": dict(noise_std=[0.1] * 3, dropout_probability=0.1, dropout_mode="nan"),
    "stale-dropouts": dict(dropout_probability=0.1, dropout_mode="stale"),
    "delay": dict(noise_std=[0.1] * 3, delay_samples=3),
    "ur10-like": dict(noise_std=[0.035, 0.035, 0.15], lowpass_cutoff_hz=50.0,
                      bias_walk_std=[0.1] * 3, quantum=0.01, range=200.0,
                      dropout_probability=0.02, spike_probability=0.01, spike_magnitude=2.0,
                      delay_samples=2),
}


@pytest.mark.parametrize("stage", list(STAGES))
@pytest.mark.parametrize("period, log_period", [(2e-4, 2e-4), (1e-3, 3e-4)],
                         ids=["at-its-samples", "between-samples"])
def test_readings_equal_the_python_sensors_bit_for_bit(stage, period, log_period):
    """Logged at the sensor's samples and between them (where the state
    already holds the next sample's index)."""
    settings = dict(STAGES[stage], seed=7, period=period)
    python = readings(ThresholdedForceSensor(2.0, **settings), period, log_period)
    cxx = readings(SymbolicForceSensor(2.0, DURATION, **settings), period, log_period)
    assert python.shape == cxx.shape
    np.testing.assert_array_equal(python, cxx)


@pytest.mark.usefixtures("python_loop")
def test_noisy_closed_loop_logs_equal_the_python_sensors(monkeypatch):
    scenario = load_scenario("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3, "
                             "dropout_probability: 0.02, dropout_mode: nan}, "
                             "simulation_duration: 1.0}")
    _, cxx_logs, _ = simulate(scenario)
    monkeypatch.setattr(force_sensor, "make_force_sensor",
                        lambda threshold, duration, **settings: make_force_sensor(
                            threshold, **settings))
    _, python_logs, _ = simulate(scenario)
    for key in python_logs:
        np.testing.assert_array_equal(np.asarray(cxx_logs[key]), np.asarray(python_logs[key]),
                                      err_msg=key)


def test_make_force_sensor_picks_the_cxx_one_given_the_duration():
    assert isinstance(make_force_sensor(5.0, duration=1.0, noise_std=[0.1] * 3),
                      SymbolicForceSensor)
    assert isinstance(make_force_sensor(5.0, noise_std=[0.1] * 3), ThresholdedForceSensor)
    assert isinstance(make_force_sensor(5.0, duration=1.0, noise_std=[0.1] * 3, offset=1e-3),
                      ThresholdedForceSensor)
    with pytest.raises(ValueError, match="duration"):
        SymbolicForceSensor(5.0, 0.0, noise_std=[0.1] * 3)
