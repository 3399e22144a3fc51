"""The thresholded sensor alone: the paper's ||F|| > beta criterion."""

import numpy as np
import pytest

from systems.thresholded_force_sensor import ThresholdedForceSensor


def read(force, threshold=5.0, noise=None, noise_std=(0.0, 0.0, 0.0)):
    sensor = ThresholdedForceSensor(threshold, noise_std)
    context = sensor.CreateDefaultContext()
    sensor.GetInputPort("force").FixValue(context, np.asarray(force, float))
    if noise is not None:
        sensor.GetInputPort("noise").FixValue(context, np.asarray(noise, float))
    return (sensor.GetOutputPort("measured_force").Eval(context),
            sensor.GetOutputPort("contact").Eval(context)[0])


def test_reading_exactly_at_beta_is_zero_on_every_axis():
    f, contact = read([3.0, 4.0, 0.0])  # norm exactly 5 = beta
    np.testing.assert_array_equal(f, [0.0, 0.0, 0.0])
    assert contact == 0.0


def test_reading_just_above_beta_passes_unchanged():
    f, contact = read([3.0, 4.0 + 1e-9, 0.0])
    np.testing.assert_array_equal(f, [3.0, 4.0 + 1e-9, 0.0])
    assert contact == 1.0


def test_criterion_is_the_norm_over_all_axes():
    # No axis alone exceeds beta = 5, the norm (about 5.2) does.
    f, contact = read([3.0, 3.0, 3.0])
    np.testing.assert_array_equal(f, [3.0, 3.0, 3.0])
    assert contact == 1.0


def test_zero_threshold_reports_any_nonzero_force():
    assert read([0.0, 0.0, 1e-12], threshold=0.0)[1] == 1.0
    assert read([0.0, 0.0, 0.0], threshold=0.0)[1] == 0.0


def test_noise_is_scaled_per_axis_before_the_threshold():
    f, contact = read([10.0, 0.0, 0.0], noise=[1.0, -2.0, 0.5], noise_std=(0.1, 0.2, 0.0))
    np.testing.assert_allclose(f, [10.1, -0.4, 0.0])
    # Noise alone below beta reads zero.
    f, contact = read([0.0, 0.0, 0.0], noise=[1.0, 1.0, 1.0], noise_std=(1.0, 1.0, 1.0))
    np.testing.assert_array_equal(f, [0.0, 0.0, 0.0])
    assert contact == 0.0


def test_negative_threshold_is_refused():
    with pytest.raises(ValueError, match="threshold"):
        ThresholdedForceSensor(-1.0)
