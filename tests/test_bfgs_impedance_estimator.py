"""The paper's estimator alone, fed Kelvin-Voigt samples through its ports."""

import numpy as np
import pytest

from estimator_harness import FD, EstimatorHarness
from systems import impedance_fit
from systems.bfgs_estimator_base import BfgsCounters, InverseHessian
from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator
from systems.cumulative_impedance_estimator import CumulativeImpedanceEstimator
from systems.named_vectors import axis_slice, field_index

CONTACT_SAMPLES = axis_slice(BfgsCounters, "contact_samples")

K = np.array([1e4, 2e4, 5e4])
B = np.array([10.0, 10.0, 20.0])
PE = np.array([0.05, 0.01, 0.02])


def kv_samples(n, dt=1e-3, depth=0.0):
    """n contact samples of a probe decelerating into the surfaces."""
    t = np.arange(n) * dt
    p = PE + depth + np.outer(0.1 * t - 4.0 * t ** 2, [1.0, 0.5, 0.3])
    v = np.outer(0.1 - 8.0 * t, [1.0, 0.5, 0.3])
    f = K * (p - PE) + B * v
    return f, p, v


class Harness(EstimatorHarness):
    def __init__(self, **kwargs):
        super().__init__(BfgsImpedanceEstimator, **kwargs)

    def inverse_hessians(self):
        h = InverseHessian(
            self.context.get_discrete_state(self.est._inverse_hessian).value())
        return [np.array([[getattr(h, f"h11_{a}"), getattr(h, f"h12_{a}")],
                          [getattr(h, f"h12_{a}"), getattr(h, f"h22_{a}")]]) for a in "xyz"]

    def counters(self):
        return BfgsCounters(self.context.get_discrete_state(self.est._counters).value().copy())


def test_no_estimate_before_contact():
    h = Harness()
    h.step([0, 0, 0], [0, 0, 0], [0.1, 0.1, 0.1], contact=0.0)
    np.testing.assert_array_equal(h.out("has_estimate"), [0, 0, 0])
    np.testing.assert_array_equal(h.out("stiffness"), [1000.0] * 3)


def test_windowed_recovers_truth_exactly_two_samples_after_detection():
    h = Harness()
    f, p, v = kv_samples(3, depth=1e-4)  # detected past the surface
    for n in range(3):
        h.step(f[n], p[n], v[n])
        # No estimate (the prior) until a fit is accepted at the third sample.
        assert np.all(h.out("has_estimate") == float(n == 2))
        if n < 2:
            np.testing.assert_array_equal(h.out("stiffness"), [1000.0] * 3)
            assert np.all(np.isnan(h.out("estimate_std")))
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
    np.testing.assert_allclose(h.out("damping"), B, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)
    np.testing.assert_allclose(h.out("virtual_desired_position"), PE + FD / K, atol=1e-6)
    # Stays there while more exact samples come in.
    f, p, v = kv_samples(30, depth=1e-4)
    for n in range(3, 30):
        h.step(f[n], p[n], v[n])
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)


def test_mean_anchor_recovers_truth_exactly_and_with_a_partial_window():
    h = Harness(anchor="mean")
    f, p, v = kv_samples(30, depth=1e-4)
    f[:4, 1] = 0.0  # y touches 4 samples later: its window is partial
    for n in range(30):
        h.step(f[n], p[n], v[n])
    np.testing.assert_array_equal(h.counters()[CONTACT_SAMPLES], [20, 20, 20])
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
    np.testing.assert_allclose(h.out("damping"), B, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)


def test_mean_anchor_takes_p_e_from_the_window_not_the_newest_noisy_sample():
    """Noise on the newest sample moves the newest-anchored p_e by about
    noise / k; the mean-anchored p_e averages it over the window."""
    t = np.arange(60) * 1e-3  # pressing 0.3 mm deep, oscillating +-0.2 mm
    p = PE + 3e-4 + np.outer(2e-4 * np.sin(300.0 * t), [1.0, 1.0, 1.0])
    v = np.outer(6e-2 * np.cos(300.0 * t), [1.0, 1.0, 1.0])
    f = K * (p - PE) + B * v
    squared = {"newest": 0.0, "mean": 0.0}
    for seed in range(5):
        noisy = f + np.random.default_rng(seed).normal(scale=0.2, size=f.shape)
        for anchor in squared:
            h = Harness(anchor=anchor, window=40)
            for n in range(60):
                h.step(noisy[n], p[n], v[n])
                if n >= 45:
                    squared[anchor] += np.square(h.out("surface_position") - PE)
    # Measured: RMS ratios 0.49, 0.32, 0.33 (x, y, z).
    assert np.all(squared["mean"] < 0.6 ** 2 * squared["newest"]), squared


@pytest.mark.parametrize("mode", ["windowed", "paper_literal"])
def test_inverse_hessian_stays_symmetric_positive_definite(mode):
    h = Harness(mode=mode)
    rng = np.random.default_rng(1)
    f, p, v = kv_samples(60, depth=2e-4)
    f = f + rng.normal(scale=0.2, size=f.shape)  # noisy force
    for n in range(60):
        h.step(f[n], p[n], v[n])
        for m in h.inverse_hessians():
            assert np.all(np.linalg.eigvalsh(m) > 0)
        assert np.all(h.out("stiffness") > 0)
        assert np.all(np.isfinite(h.out("surface_position")))


def test_holds_the_estimate_while_the_window_holds_no_motion():
    h = Harness()
    f, p, v = kv_samples(10, depth=1e-4)
    for n in range(10):
        h.step(f[n], p[n], v[n])
    for _ in range(25):  # the window (20) fills with steady pressing
        h.step(f[-1], p[-1], np.zeros(3))
    k, pe = h.out("stiffness").copy(), h.out("surface_position").copy()
    # The force drifts while nothing moves: nothing to identify, so nothing
    # may drift with it.
    for n in range(40):
        h.step(f[-1] * (1 + 0.01 * n), p[-1], np.zeros(3))
    np.testing.assert_array_equal(h.out("stiffness"), k)
    np.testing.assert_array_equal(h.out("surface_position"), pe)


def test_non_finite_sample_changes_nothing_but_a_counter():
    h = Harness()
    f, p, v = kv_samples(5, depth=1e-4)
    for n in range(5):
        h.step(f[n], p[n], v[n])
    groups = h.context.num_discrete_state_groups()
    before = [h.context.get_discrete_state(i).value().copy() for i in range(groups)]
    h.step([np.nan, 1.0, 1.0], p[-1], v[-1])
    after = [h.context.get_discrete_state(i).value() for i in range(groups)]
    counters = h.est._counters
    for i in range(groups):
        if i != counters:
            np.testing.assert_array_equal(before[i], after[i])
    a, b = BfgsCounters(after[counters]), BfgsCounters(before[counters])
    assert a.rejected == b.rejected + 1
    for name in BfgsCounters.get_fields():
        if name != "rejected":
            assert getattr(a, name) == getattr(b, name), name


def test_axis_reading_zero_is_not_contact_data_for_that_axis():
    h = Harness()
    f, p, v = kv_samples(5, depth=1e-4)
    f[:, 2] = 0.0  # z not touching while x and y press
    for n in range(5):
        h.step(f[n], p[n], v[n])
    assert h.out("has_estimate")[2] == 0.0
    assert h.out("stiffness")[2] == 1000.0
    np.testing.assert_allclose(h.out("stiffness")[:2], K[:2], rtol=1e-3)


def test_paper_literal_explains_the_current_sample_but_misses_the_truth():
    h = Harness(mode="paper_literal")
    f, p, v = kv_samples(20, depth=3e-4)
    for n in range(20):
        h.step(f[n], p[n], v[n])
    k, b, pe = h.out("stiffness"), h.out("damping"), h.out("surface_position")
    # Eq. (8) is zero at the newest sample ...
    np.testing.assert_allclose(f[-1] - k * (p[-1] - pe) - b * v[-1], 0.0, atol=1e-6)
    # ... with a pair that is not the true one.
    assert np.all(np.abs(k - K) / K > 0.5)


def test_parameters_out_of_range_are_refused():
    with pytest.raises(ValueError, match="delta1"):
        BfgsImpedanceEstimator(period=1e-3, z0=[1000, 0], delta1=0.6, delta2=0.5)
    with pytest.raises(ValueError, match="stiffness"):
        BfgsImpedanceEstimator(period=1e-3, z0=[0, 0])
    with pytest.raises(ValueError, match="mode"):
        BfgsImpedanceEstimator(period=1e-3, z0=[1000, 0], mode="nope")
    with pytest.raises(ValueError, match="anchor"):
        BfgsImpedanceEstimator(period=1e-3, z0=[1000, 0], anchor="oldest")


def test_spikes_are_rejected_and_counted():
    h = Harness(outlier_threshold=2.0)
    f, p, v = kv_samples(40, depth=1e-4)
    for n in range(10):
        h.step(f[n], p[n], v[n])
    k = h.out("stiffness").copy()
    for n in range(10, 40):
        spike = 30.0 if n % 7 == 0 else 0.0
        h.step(f[n] + spike, p[n], v[n])
    assert h.counters().rejected == sum(1 for n in range(10, 40) if n % 7 == 0)
    np.testing.assert_allclose(h.out("stiffness"), k, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)


def test_a_lasting_change_is_accepted_after_max_consecutive_outliers():
    h = Harness(outlier_threshold=2.0, max_consecutive_outliers=3)
    f, p, v = kv_samples(40, depth=1e-4)
    for n in range(10):
        h.step(f[n], p[n], v[n])
    for n in range(10, 20):  # the surface moved 1 mm: a lasting offset
        h.step(f[n] + K * 1e-3, p[n], v[n])
    # Three rejected, then the other seven entered the windows (10 + 7).
    np.testing.assert_array_equal(h.counters()[CONTACT_SAMPLES], [17, 17, 17])


@pytest.mark.parametrize("reject", [True, False])
def test_a_repeated_reading_is_rejected_as_stale_by_the_whole_contact_fit(reject):
    h = Harness(mode="cumulative", reject_repeated_readings=reject)
    f, p, v = kv_samples(40, depth=1e-4)
    for n in range(20):
        h.step(f[n], p[n], v[n])
    statistics = h.context.get_discrete_state(h.est._statistics).value().copy()
    h.step(f[19], p[20], v[20])  # the sensor repeats its last sample; the motion is new
    after = h.context.get_discrete_state(h.est._statistics).value()
    assert h.counters().rejected == float(reject)
    assert np.array_equal(after, statistics) == reject
    for n in range(21, 40):
        h.step(f[n], p[n], v[n])
    if reject:  # the stale pair never entered the fit: noise-free, it is exact
        np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-4)
        np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)
    else:
        assert np.abs(h.out("stiffness") / K - 1.0).max() > 1e-3


@pytest.mark.parametrize("reject", [True, False])
def test_a_repeated_reading_is_rejected_as_stale_when_asked(reject):
    h = Harness(reject_repeated_readings=reject)
    f, p, v = kv_samples(12, depth=1e-4)
    for n in range(6):
        h.step(f[n], p[n], v[n])
    window = h.context.get_discrete_state(h.est._window).value().copy()
    h.step(f[5], p[6], v[6])  # the sensor repeats its last sample; the motion is new
    counters = h.counters()
    if reject:
        assert counters.rejected == 1.0
        np.testing.assert_array_equal(h.context.get_discrete_state(h.est._window).value(), window)
    else:
        assert counters.rejected == 0.0
        assert not np.array_equal(h.context.get_discrete_state(h.est._window).value(), window)
    for n in range(7, 12):
        h.step(f[n], p[n], v[n])
    if reject:  # the stale pair never entered the fit
        np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
        np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)


# -- the cumulative mode -------------------------------------------------------

def noisy_press(n, rng, sigma=0.1, dt=1e-3, k=K, pe=PE):
    """n contact samples of a probe pressing and oscillating into the
    surfaces, F = k (p - p_e) + b p' plus white noise."""
    t = np.arange(n) * dt
    depth = 1e-3 * (1.0 - np.exp(-t / 0.05))[:, None] + 2e-4 * np.sin(40.0 * t)[:, None]
    p = pe + depth * [1.0, 0.5, 0.3]
    v = np.gradient(p, dt, axis=0)
    f = k * (p - pe) + B * v + rng.normal(scale=sigma, size=p.shape)
    return f, p, v


def test_cumulative_recovers_truth_exactly_and_keeps_o1_state():
    h = Harness(mode="cumulative")
    f, p, v = kv_samples(300, depth=1e-4)
    sizes = [h.context.get_discrete_state(i).size()
             for i in range(h.context.num_discrete_state_groups())]
    for n in range(300):
        h.step(f[n], p[n], v[n])
        # The first fit, no noise stated, waits for 10 degrees of freedom of
        # its residual variance: 13 samples; noise-free, it is exact.
        assert np.all(h.out("has_estimate") == float(n >= 12)), n
        if n == 12:
            np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
    # (BFGS stops at a relative tolerance epsilon = 1e-3.)
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-4)
    np.testing.assert_allclose(h.out("damping"), B, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-6)
    assert sizes == [h.context.get_discrete_state(i).size()
                     for i in range(h.context.num_discrete_state_groups())]


def test_cumulative_uses_the_whole_contact_and_beats_the_window():
    """With noise, the whole contact's fit is several times closer than the
    20-sample window's, and its standard error is honest: over seeds the
    truth lies within 3 standard errors about as often as a Gaussian says."""
    errors, inside = {"windowed": [], "cumulative": []}, []
    for seed in range(20):
        rng = np.random.default_rng(seed)
        f, p, v = noisy_press(400, rng)
        for mode in errors:
            h = Harness(mode=mode, force_noise_std=0.1, max_stiffness_error=0.2)
            h.run(f, p, v)
            k = h.out("stiffness")
            errors[mode].append(np.abs(k - K) / K)
            if mode == "cumulative":
                inside.append(np.abs(k - K) <= 3.0 * h.out("stiffness_std"))
    med = {mode: np.median(e) for mode, e in errors.items()}
    assert med["cumulative"] < 0.25 * med["windowed"], med
    assert np.mean(inside) >= 0.95  # 60 axis-runs; 0.997 expected


def coloured_press(n, rng, sigma=0.1, rho=0.8):
    """noisy_press's samples with AR(1) force noise of lag-one correlation
    rho (stationary standard deviation sigma) in place of white noise."""
    f, p, v = noisy_press(n, rng, sigma=0.0)
    e = np.empty_like(f)
    e[0] = rng.normal(scale=sigma, size=3)
    for i in range(1, n):
        e[i] = rho * e[i - 1] + rng.normal(scale=sigma * np.sqrt(1.0 - rho * rho), size=3)
    return f + e, p, v


@pytest.mark.parametrize("inflated", [True, False])
def test_cumulative_standard_errors_are_honest_under_coloured_noise(inflated, monkeypatch):
    """With serially correlated noise the least-squares (iid) standard errors
    are too small: the truth lay within three of them in 41 to 50 of 60
    axis-runs (k, b, p_e). Inflated by the residuals' and regressors' own
    lag-one correlations (eq. 8's fit, Bartlett's AR(1) factor) it lies within
    three in at least 57 of 60 (0.997 expected)."""
    if not inflated:  # (the Python update: the compiled one has no such switch)
        monkeypatch.setattr(CumulativeImpedanceEstimator, "cumulative_native", False)
        monkeypatch.setattr(impedance_fit, "lag_one_inflation",
                            lambda *args: (1.0, 1.0, 1.0))
    inside = []
    for seed in range(20):
        f, p, v = coloured_press(400, np.random.default_rng(seed))
        h = Harness(mode="cumulative", force_noise_std=0.1, max_stiffness_error=0.2)
        h.run(f, p, v)
        inside += [np.abs(h.out("stiffness") - K) <= 3.0 * h.out("stiffness_std"),
                   np.abs(h.out("damping") - B) <= 3.0 * h.out("damping_std"),
                   np.abs(h.out("surface_position") - PE)
                   <= 3.0 * h.out("surface_position_std")]
    coverage = np.mean(inside, axis=1).reshape(20, 3).mean(axis=0)  # k, b, p_e
    if inflated:
        assert np.all(coverage >= 0.95), coverage
    else:
        assert np.all(coverage < 0.9), coverage


def test_lag_one_inflation_is_one_for_white_residuals_and_grows_with_correlation():
    rng = np.random.default_rng(0)
    n = 20000
    p = np.cumsum(rng.normal(size=n)) * 1e-3  # a regressor correlated in time
    v = rng.normal(size=n) * 1e-2

    def factors(noise):
        f = 1e3 * p + 5.0 * v + noise
        d = [x - x.mean() for x in (f, p, v)]
        s = [d[i] @ d[j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
        lag = [(d[i][1:] @ d[j][:-1] + d[j][1:] @ d[i][:-1]) / 2.0
               for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
        return impedance_fit.lag_one_inflation(1e3, 5.0, s, lag)

    white = factors(rng.normal(size=n))
    np.testing.assert_allclose(white, 1.0, atol=0.05)
    e = np.zeros(n)
    w = rng.normal(size=n)
    for i in range(1, n):
        e[i] = 0.5 * e[i - 1] + w[i]
    fk, fb, fm = factors(e)
    # AR(1) residuals (0.5): the mean's variance grows by (1 + 0.5) / (1 - 0.5) = 3;
    # k's regressor is a random walk (lag-one correlation near 1), b's white.
    assert 2.5 < fm < 3.5 and 2.5 < fk < 3.5 and fb < 1.1


@pytest.mark.parametrize("mode", ["windowed", "cumulative"])
def test_fits_the_gate_must_reject_are_skipped_without_changing_anything(mode, monkeypatch):
    """A fit whose least-squares solution fails the standard-error gate by a
    factor of 4 in variance is not iterated: on axes the gate rejects (y: no
    spring at all, pure noise) and passes (x, z) every output and state group
    but the iteration count is what the iterated fits give."""
    rng = np.random.default_rng(4)
    f, p, v = noisy_press(300, rng)
    f[:, 1] = rng.normal(scale=0.1, size=len(f)) + 1.0  # y: a force no spring explains

    def run(skip):
        monkeypatch.setattr(CumulativeImpedanceEstimator, "cumulative_native", False)
        if not skip:  # the fits without the gate's skip (argument 8)
            original = impedance_fit.fit_quadratic
            monkeypatch.setattr(impedance_fit, "fit_quadratic",
                                lambda *args: original(*args[:8], None, *args[9:]))
        h = Harness(mode=mode, force_noise_std=0.1, max_stiffness_error=0.05)
        h.run(f, p, v)
        monkeypatch.undo()
        states = [h.context.get_discrete_state(i).value().copy()
                  for i in range(h.context.num_discrete_state_groups())]
        return h, states

    (h_skip, skipped), (h_full, full) = run(True), run(False)
    assert h_skip.out("has_estimate")[1] == 0.0 and h_skip.out("has_estimate")[0] == 1.0
    counters = h_skip.est._counters
    iterations = field_index(BfgsCounters, "iterations")
    for i, (a, b) in enumerate(zip(skipped, full)):
        if i == counters:
            a, b = np.delete(a, iterations), np.delete(b, iterations)
        np.testing.assert_array_equal(a, b)


def test_cumulative_restarts_when_the_environment_changes():
    rng = np.random.default_rng(1)
    h = Harness(mode="cumulative", force_noise_std=0.1)
    f, p, v = noisy_press(400, rng)
    h.run(f, p, v)
    assert h.counters().restarts == 0.0  # no false alarm while the model holds
    f, p, v = noisy_press(400, rng, k=2.0 * K)  # twice as stiff, same surface
    h.run(f, p, v)
    assert h.counters().restarts >= 1.0
    np.testing.assert_allclose(h.out("stiffness"), 2.0 * K, rtol=0.02)


def test_regressors_through_the_sensors_lowpass_remove_the_damping_bias():
    """A force through a first-order low-pass, paired with unfiltered
    kinematics, biases b; with the filter's cutoff the estimator passes p and
    p' through the same filter and recovers k and b."""
    from systems.thresholded_force_sensor import lowpass_coefficient
    rng = np.random.default_rng(0)
    f, p, v = noisy_press(400, rng, sigma=0.0)
    alpha = lowpass_coefficient(50.0, 1e-3)
    filtered = np.empty_like(f)
    filtered[0] = f[0]
    for n in range(1, len(f)):
        filtered[n] = alpha * filtered[n - 1] + (1.0 - alpha) * f[n]
    for mode in ("windowed", "cumulative"):
        plain = Harness(mode=mode)
        plain.run(filtered, p, v)
        assert np.all(np.abs(plain.out("damping") - B) > 0.05 * B)  # biased
        matched = Harness(mode=mode, lowpass_cutoff_hz=50.0)
        matched.run(filtered, p, v)
        np.testing.assert_allclose(matched.out("damping"), B, rtol=0.01)
        np.testing.assert_allclose(matched.out("stiffness"), K, rtol=0.01)


def test_cumulative_keeps_its_statistics_across_a_lost_contact():
    """Bouncing on a surface, two samples per touch: the whole contact's
    statistics gather across the touches and fit (at the 13th contact
    sample); a window restarts at every touch and never fits."""
    f, p, v = kv_samples(21, depth=1e-4)
    for mode, fitted in (("cumulative", True), ("windowed", False)):
        h = Harness(mode=mode)
        for n in range(21):
            if n % 3 == 2:
                h.step([0, 0, 0], p[n], v[n], contact=0.0)
            else:
                h.step(f[n], p[n], v[n])
        assert np.all(h.out("has_estimate") == float(fitted)), mode
        if fitted:
            np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)


@pytest.mark.parametrize("mode", ["windowed", "cumulative"])
def test_a_creep_fits_k_alone_until_the_motion_identifies_b(mode):
    # A loop creeping into the surfaces moves as p' = alpha - gamma p: any
    # (k, b) with k - b gamma fixed fits, so b is held at the prior (0).
    h = Harness(mode=mode)
    gamma, n = 2.0, 60
    t = np.arange(n) * 1e-3
    d = 1e-3 * (1.0 - np.exp(-gamma * t))[:, None] * np.array([1.0, 0.5, 0.3])
    p, v = PE + 1e-4 + d, gamma * (1e-3 * np.array([1.0, 0.5, 0.3]) - d)
    f = K * (p - PE) + B * v
    for i in range(n):
        h.step(f[i], p[i], v[i])
    assert np.all(h.out("has_estimate") == 1.0)
    np.testing.assert_array_equal(h.out("damping"), 0.0)
    # k - b gamma is what the creep shows: k is off by b gamma / k.
    np.testing.assert_allclose(h.out("stiffness"), K - B * gamma, rtol=1e-6)
    assert np.all(np.isnan(h.out("damping_std")))
    # Motion that separates them: a deceleration; then (k, b) are both fitted.
    f2, p2, v2 = kv_samples(60, depth=2e-3)
    for i in range(60):
        h.step(f2[i], p2[i], v2[i])
    if mode == "windowed":
        np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
        np.testing.assert_allclose(h.out("damping"), B, rtol=1e-2)
    else:  # both fits share the cumulative cost: the creep's samples stay in it
        assert np.all(h.out("damping") > 0.5 * B)
    assert np.all(np.isfinite(h.out("damping_std")))


def test_a_noisy_creep_gives_k_with_b_held_when_b_explains_nothing():
    # The UR10's case: a loop creeping at mm/s into a 1e4 N/m plate, read at
    # 100 Hz with 0.15 N noise. The (k, b) fit cannot pin k down (p' follows p);
    # adding b does not lower the cost significantly, so k alone is fitted.
    rng = np.random.default_rng(7)
    k, b, gamma, n = 1e4, 20.0, 1.2, 60
    est = EstimatorHarness(BfgsImpedanceEstimator, force_noise_std=0.15,
                           max_stiffness_error=0.02)
    t = np.arange(n) * 1e-2
    d = 4e-3 * (1.0 - np.exp(-gamma * t))[:, None] * np.ones(3)
    p, v = PE + 5e-4 + d, gamma * (4e-3 - d)
    f = k * (p - PE) + b * v + rng.normal(0.0, 0.15, (n, 3))
    for i in range(n):
        est.step(f[i], p[i], v[i])
    assert np.all(est.out("has_estimate") == 1.0)
    np.testing.assert_array_equal(est.out("damping"), 0.0)
    # Within its standard error (the window's first passage of the gate).
    error = np.abs(est.out("stiffness") - (k - b * gamma))
    assert np.all(error <= 4.0 * est.out("stiffness_std")), (error, est.out("stiffness_std"))
    np.testing.assert_allclose(est.out("stiffness"), k - b * gamma, rtol=0.1)
    assert np.all(np.isnan(est.out("damping_std")))


@pytest.mark.parametrize("native", [True, False])
def test_a_restart_keeps_the_estimate_until_a_new_fit_passes_the_gate(native, monkeypatch):
    # A drifting force at rest (a sensor bias walk) fails the change test: the
    # statistics restart, but the data since then (little motion) cannot pin k
    # down, so the estimate from the press stays published.
    monkeypatch.setattr(CumulativeImpedanceEstimator, "cumulative_native", native)
    rng = np.random.default_rng(2)
    h = Harness(mode="cumulative", force_noise_std=0.1, max_stiffness_error=0.02)
    f, p, v = noisy_press(400, rng)
    h.run(f, p, v)
    k = h.out("stiffness").copy()
    np.testing.assert_allclose(k, K, rtol=0.02)
    drift = np.linspace(0.0, 3.0, 600)[:, None] * np.ones(3)  # N, at rest
    rest = f[-1] + drift + rng.normal(scale=0.1, size=drift.shape)
    # (The loop holds the probe with a little motion, enough to fit on.)
    h.run(rest, p[-1] + rng.normal(scale=2e-6, size=drift.shape),
          rng.normal(scale=2e-4, size=drift.shape))
    assert h.counters().restarts >= 1.0
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=0.01)
