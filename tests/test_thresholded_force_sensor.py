"""The thresholded sensor alone: the paper's ||F|| > beta criterion."""

import numpy as np
import pytest

from systems.symbolic_force_sensor import make_force_sensor
from systems.thresholded_force_sensor import IdealThresholdedForceSensor, ThresholdedForceSensor

# Both implementations of the noise-free sensor: the Python LeafSystem and
# its C++-evaluated twin, which make_force_sensor picks when nothing but a
# constant bias is on.
SENSORS = [ThresholdedForceSensor, IdealThresholdedForceSensor]


def read(force, threshold=5.0, sensor_class=ThresholdedForceSensor, **kwargs):
    sensor = sensor_class(threshold, **kwargs)
    context = sensor.CreateDefaultContext()
    sensor.GetInputPort("force").FixValue(context, np.asarray(force, float))
    return (sensor.GetOutputPort("measured_force").Eval(context),
            sensor.GetOutputPort("contact").Eval(context)[0])


@pytest.mark.parametrize("sensor_class", SENSORS)
def test_reading_exactly_at_beta_is_zero_on_every_axis(sensor_class):
    f, contact = read([3.0, 4.0, 0.0], sensor_class=sensor_class)  # norm exactly 5 = beta
    np.testing.assert_array_equal(f, [0.0, 0.0, 0.0])
    assert contact == 0.0


@pytest.mark.parametrize("sensor_class", SENSORS)
def test_reading_just_above_beta_passes_unchanged(sensor_class):
    f, contact = read([3.0, 4.0 + 1e-9, 0.0], sensor_class=sensor_class)
    np.testing.assert_array_equal(f, [3.0, 4.0 + 1e-9, 0.0])
    assert contact == 1.0


@pytest.mark.parametrize("sensor_class", SENSORS)
def test_criterion_is_the_norm_over_all_axes(sensor_class):
    # No axis alone exceeds beta = 5, the norm (about 5.2) does.
    f, contact = read([3.0, 3.0, 3.0], sensor_class=sensor_class)
    np.testing.assert_array_equal(f, [3.0, 3.0, 3.0])
    assert contact == 1.0


@pytest.mark.parametrize("sensor_class", SENSORS)
def test_zero_threshold_reports_any_nonzero_force(sensor_class):
    assert read([0.0, 0.0, 1e-12], threshold=0.0, sensor_class=sensor_class)[1] == 1.0
    assert read([0.0, 0.0, 0.0], threshold=0.0, sensor_class=sensor_class)[1] == 0.0


@pytest.mark.parametrize("sensor_class", SENSORS)
def test_negative_threshold_is_refused(sensor_class):
    with pytest.raises(ValueError, match="threshold"):
        sensor_class(-1.0)


def test_the_ideal_sensor_reads_what_the_python_one_reads():
    # Random forces around beta (and at it), with a constant bias.
    rng = np.random.default_rng(7)
    bias = [0.3, -0.2, 0.1]
    forces = np.concatenate([rng.normal(0.0, 3.0, (300, 3)), [[3.0, 4.0, 0.0]],
                             [[3.0 - bias[0], 4.0 - bias[1], -bias[2]]]])
    for f in forces:
        python = read(f, sensor_class=ThresholdedForceSensor, bias=bias)
        ideal = read(f, sensor_class=IdealThresholdedForceSensor, bias=bias)
        np.testing.assert_array_equal(ideal[0], python[0])
        assert ideal[1] == python[1]


def test_make_force_sensor_picks_the_ideal_one_only_when_nothing_but_bias_is_on():
    assert isinstance(make_force_sensor(5.0, bias=[0.1, 0.0, 0.0]), IdealThresholdedForceSensor)
    for stage in ({"noise_std": [0.0, 0.0, 0.1]}, {"quantum": 0.01}, {"range": 100.0},
                  {"lowpass_cutoff_hz": 15.0}, {"dropout_probability": 0.01},
                  {"delay_samples": 1}, {"bias_walk_std": [0.1, 0.0, 0.0]},
                  {"spike_probability": 0.01, "spike_magnitude": 2.0}):
        assert isinstance(make_force_sensor(5.0, **stage), ThresholdedForceSensor), stage
    with pytest.raises(ValueError, match="period"):  # validated whichever is built
        make_force_sensor(5.0, period=0.0)


def simulate_sensor(force, t_end, period=0.01, seed=3, **kwargs):
    """The sensor sampled at its period on a constant force."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput
    builder = DiagramBuilder()
    sensor = builder.AddSystem(ThresholdedForceSensor(period=period, seed=seed, **kwargs))
    src = builder.AddSystem(ConstantVectorSource(np.asarray(force, float)))
    builder.Connect(src.get_output_port(), sensor.GetInputPort("force"))
    log = LogVectorOutput(sensor.GetOutputPort("measured_force"), builder, period)
    sim = Simulator(builder.Build())
    sim.AdvanceTo(t_end)
    return log.FindLog(sim.get_context()).data().T


def test_noise_is_reproducible_per_seed_and_below_beta_reads_zero():
    a = simulate_sensor([20.0, 0.0, 0.0], 1.0, seed=5, threshold=0.0, noise_std=(0.1, 0, 0))
    b = simulate_sensor([20.0, 0.0, 0.0], 1.0, seed=5, threshold=0.0, noise_std=(0.1, 0, 0))
    c = simulate_sensor([20.0, 0.0, 0.0], 1.0, seed=6, threshold=0.0, noise_std=(0.1, 0, 0))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    quiet = simulate_sensor([0.0, 0.0, 0.0], 1.0, threshold=5.0, noise_std=(1.0, 1.0, 1.0))
    assert np.count_nonzero(quiet) < 0.05 * quiet.size  # norm of 3 sigma-1 draws rarely > 5


def test_white_noise_has_the_configured_sigma():
    y = simulate_sensor([20.0, 0.0, 0.0], 20.0, threshold=0.0, noise_std=(0.1, 0.2, 0.0))
    assert np.std(y[:, 0]) == pytest.approx(0.1, rel=0.05)
    assert np.std(y[:, 1]) == pytest.approx(0.2, rel=0.05)
    assert np.mean(y[:, 0]) == pytest.approx(20.0, abs=0.01)


def test_lowpass_filter_reduces_the_noise_as_a_first_order_filter():
    period, cutoff = 0.01, 1.5
    y = simulate_sensor([20.0, 0.0, 0.0], 60.0, threshold=0.0, noise_std=(1.0, 0, 0),
                        lowpass_cutoff_hz=cutoff)
    a = np.exp(-2 * np.pi * cutoff * period)
    # Variance of a first-order filter driven by white noise: (1-a)^2 / (1-a^2).
    expected = np.sqrt((1 - a) ** 2 / (1 - a * a))
    assert np.std(y[100:, 0]) == pytest.approx(expected, rel=0.1)
    assert np.corrcoef(y[100:-1, 0], y[101:, 0])[0, 1] == pytest.approx(a, abs=0.03)


def test_quantisation_saturation_and_bias():
    y = simulate_sensor([1.234, -250.0, 0.0], 0.1, threshold=0.0, quantum=0.1,
                        range=200.0, bias=(0.5, 0.0, 0.0))
    np.testing.assert_allclose(y[-1], [1.7, -200.0, 0.0], atol=1e-12)


def test_bias_random_walk_grows_like_the_square_root_of_time():
    ends = [simulate_sensor([0.0, 0.0, 0.0], 10.0, seed=s, threshold=0.0,
                            bias_walk_std=(0.5, 0.0, 0.0))[-1, 0] for s in range(40)]
    assert np.std(ends) == pytest.approx(0.5 * np.sqrt(10.0), rel=0.3)


def test_pure_delay_reports_the_reading_of_d_samples_before():
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import LogVectorOutput, Sine
    builder = DiagramBuilder()
    sensor = builder.AddSystem(ThresholdedForceSensor(0.0, period=0.01, delay_samples=3))
    ramp = builder.AddSystem(Sine(10.0, 1.0, 0.0, 3))
    builder.Connect(ramp.get_output_port(0), sensor.GetInputPort("force"))
    truth = LogVectorOutput(ramp.get_output_port(0), builder, 0.01)
    seen = LogVectorOutput(sensor.GetOutputPort("measured_force"), builder, 0.01)
    sim = Simulator(builder.Build())
    sim.AdvanceTo(1.0)
    u = truth.FindLog(sim.get_context()).data().T
    y = seen.FindLog(sim.get_context()).data().T
    np.testing.assert_allclose(y[10:], u[7:-3], atol=1e-12)


def test_spikes_hit_at_the_configured_rate_and_size():
    y = simulate_sensor([20.0, 0.0, 0.0], 50.0, threshold=0.0, spike_probability=0.02,
                        spike_magnitude=30.0)
    spikes = np.abs(y[:, 0] - 20.0) > 1.0
    assert spikes.mean() == pytest.approx(0.02, abs=0.006)
    np.testing.assert_allclose(np.abs(y[spikes, 0] - 20.0), 30.0)


@pytest.mark.parametrize("mode", ["stale", "nan"])
def test_dropouts_repeat_the_last_reading_or_read_nan_with_contact_held(mode):
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput
    builder = DiagramBuilder()
    sensor = builder.AddSystem(ThresholdedForceSensor(
        1.0, period=0.01, noise_std=(0.1, 0.1, 0.1), dropout_probability=0.2,
        dropout_mode=mode, seed=4))
    force = builder.AddSystem(ConstantVectorSource([10.0, 10.0, 10.0]))
    builder.Connect(force.get_output_port(), sensor.GetInputPort("force"))
    y = LogVectorOutput(sensor.GetOutputPort("measured_force"), builder, 0.01)
    c = LogVectorOutput(sensor.GetOutputPort("contact"), builder, 0.01)
    sim = Simulator(builder.Build())
    sim.AdvanceTo(5.0)
    y = y.FindLog(sim.get_context()).data().T
    contact = c.FindLog(sim.get_context()).data().T[:, 0]
    assert np.all(contact[1:] == 1.0)  # held through dropouts
    if mode == "nan":
        dropped = np.isnan(y[:, 0])
    else:
        dropped = np.r_[False, np.all(y[1:] == y[:-1], axis=1)]
    assert dropped.mean() == pytest.approx(0.2, abs=0.06)
