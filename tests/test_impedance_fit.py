"""The fit core's functions alone, called on plain numbers: each against a
direct computation (numpy's least squares, sums over the samples)."""

import itertools
import math

import numpy as np
import pytest
from scipy.stats import chi2

from systems import _cumulative
from systems import impedance_fit as fit

PRM = [0.1, 0.5, 1e-3, 50.0, 1e-7, 1e-5, 1e-6, 0.0, 0.05, 0.0, 5.0, 0.0, 0.0, 0.0, 10.0, 0.0]
K, B, PE = 2e3, 15.0, 0.01


def kelvin_voigt(n, rng, sigma=0.1, k=K, b=B, pe=PE):
    """n samples (F, p, p') of a probe oscillating into a Kelvin-Voigt surface,
    the force with white noise sigma."""
    t = np.arange(n) * 1e-3
    p = pe + 1e-3 + 4e-4 * np.sin(25.0 * t) + 1e-4 * np.sin(70.0 * t + 1.0)
    v = 4e-4 * 25.0 * np.cos(25.0 * t) + 1e-4 * 70.0 * np.cos(70.0 * t + 1.0)
    f = k * (p - pe) + b * v + rng.normal(scale=sigma, size=n)
    return f, p, v


def statistics_of(f, p, v):
    stats = [0.0] * fit.STATISTICS_SIZE
    for sample in zip(f.tolist(), p.tolist(), v.tolist()):
        stats = fit.add_sample(stats, *sample)
    return stats


def moments(stats):
    """The least-squares cost's (a, g, c) from an axis's statistics."""
    n = stats[0]
    sff, sfp, sfv, spp, spv, svv = stats[4:10]
    return (spp / n, spv / n, svv / n), (sfp / n, sfv / n), sff / n


def test_eq_9_puts_the_surface_where_the_law_says():
    p, v, k, b = 0.3, -0.02, 5e3, 12.0
    force = k * (p - 0.298) + b * v
    assert fit.surface_from_force(p, v, force, k, b) == pytest.approx(0.298, abs=1e-15)


def test_statistics_are_the_samples_means_and_sums_of_products():
    rng = np.random.default_rng(0)
    f, p, v = kelvin_voigt(500, rng)
    stats = dict(zip(fit.STATISTICS, statistics_of(f, p, v)))
    assert stats["n"] == 500.0
    x = {"f": f, "p": p, "v": v}
    for a in "fpv":
        assert stats[f"mean_{a}"] == pytest.approx(x[a].mean(), rel=1e-12)
        assert stats[f"last_{a}"] == x[a][-1]
    for a, b in ("ff", "fp", "fv", "pp", "pv", "vv"):
        da, db = x[a] - x[a].mean(), x[b] - x[b].mean()
        assert stats[f"s_{a}{b}"] == pytest.approx(da @ db, rel=1e-9), a + b
        # The lag-one sums about the running means (the mean after each sample).
        count = np.arange(1, len(f) + 1)
        ma, mb = np.cumsum(x[a]) / count, np.cumsum(x[b]) / count
        lag = np.sum((x[a][1:] - ma[1:]) * (x[b][:-1] - mb[1:])
                     + (x[b][1:] - mb[1:]) * (x[a][:-1] - ma[1:])) / 2.0
        assert stats[f"l_{a}{b}"] == pytest.approx(lag, rel=1e-9, abs=1e-9 * abs(da @ db)), \
            a + b
    # The sample sets the test's and the fit's entries aside.
    assert stats["test_sum"] == stats["test_count"] == stats["residual_variance"] == 0.0


def test_a_restart_keeps_only_the_previous_sample():
    rng = np.random.default_rng(1)
    f, p, v = kelvin_voigt(60, rng)
    stats = statistics_of(f[:40], p[:40], v[:40])
    emptied = fit.restarted(stats)
    named = dict(zip(fit.STATISTICS, emptied))
    assert named["residual_variance"] == fit.AWAITING_FIT
    assert (named["last_f"], named["last_p"], named["last_v"]) == (f[39], p[39], v[39])
    again = emptied
    for sample in zip(f[40:].tolist(), p[40:].tolist(), v[40:].tolist()):
        again = fit.add_sample(again, *sample)
    fresh = statistics_of(f[40:], p[40:], v[40:])
    # The counts, means and sums of products are those of the later samples alone.
    np.testing.assert_allclose(again[:10], fresh[:10], rtol=1e-12)


def ols(f, p, v):
    """Numpy's least squares of F = k p + b p' + c: (k, b, c), the residual
    variance with n - 3 degrees of freedom and the coefficients' covariance."""
    x = np.column_stack([p, v, np.ones_like(p)])
    beta, rss, *_ = np.linalg.lstsq(x, f, rcond=None)
    sigma2 = rss[0] / (len(f) - 3)
    return beta, sigma2, sigma2 * np.linalg.inv(x.T @ x)


def test_standard_errors_are_least_squares_ones():
    rng = np.random.default_rng(2)
    f, p, v = kelvin_voigt(400, rng, sigma=0.5)
    (k, b, c), sigma2, cov = ols(f, p, v)
    stats = statistics_of(f, p, v)
    a, _, _ = moments(stats)
    n, mf, mp, mv = stats[:4]
    pe = fit.surface_from_force(mp, mv, mf, k, b)
    assert pe == pytest.approx(-c / k, rel=1e-9)  # eq. (9) at the means: the fit's surface
    se = fit.standard_errors(sigma2, n, *a, k, mp - pe, mv, n)
    gradient = np.array([c / k ** 2, 0.0, -1.0 / k])  # of p_e = -c / k in (k, b, c)
    np.testing.assert_allclose(se, [math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1]),
                                    math.sqrt(gradient @ cov @ gradient)], rtol=1e-6)
    rho = a[1] / math.sqrt(a[0] * a[2])
    assert fit.stiffness_variance(sigma2, n, a[0], rho) == pytest.approx(cov[0, 0], rel=1e-6)


def test_held_damping_standard_errors_are_those_of_k_alone():
    rng = np.random.default_rng(3)
    f, p, v = kelvin_voigt(300, rng, sigma=0.5)
    y = f - B * v  # b held at its true value: F - b p' = k p + c
    x = np.column_stack([p, np.ones_like(p)])
    (k, c), rss, *_ = np.linalg.lstsq(x, y, rcond=None)
    sigma2 = rss[0] / (len(y) - 2)
    cov = sigma2 * np.linalg.inv(x.T @ x)
    stats = statistics_of(f, p, v)
    a, _, _ = moments(stats)
    n, mf, mp, mv = stats[:4]
    pe = fit.surface_from_force(mp, mv, mf, k, B)
    se = fit.held_damping_standard_errors(sigma2, n, a[0], k, mp - pe, n)
    gradient = np.array([c / k ** 2, -1.0 / k])
    assert se[0] == pytest.approx(math.sqrt(cov[0, 0]), rel=1e-6)
    assert math.isnan(se[1])
    assert se[2] == pytest.approx(math.sqrt(gradient @ cov @ gradient), rel=1e-6)
    assert fit.stiffness_variance(sigma2, n, a[0], None) == pytest.approx(cov[0, 0], rel=1e-6)


def test_the_quadratic_fit_ends_at_the_least_squares_solution():
    rng = np.random.default_rng(4)
    f, p, v = kelvin_voigt(300, rng, sigma=0.3)
    (k, b, _), _, _ = ols(f, p, v)
    a, g, c = moments(statistics_of(f, p, v))
    result, iterations, rejected = fit.fit_quadratic(PRM, a, g, c, (1e3, 0.0), (1.0, 0.0, 1.0),
                                                     True, 1e-6)
    z, h, rho, cost = result
    assert rejected == 0 and iterations > 0
    assert z[0] == pytest.approx(k, rel=1e-3) and z[1] == pytest.approx(b, rel=1e-2)
    assert rho == pytest.approx(a[1] / math.sqrt(a[0] * a[2]))
    # J(z) = c - 2 g'z + z'A z, the mean squared residual about the means.
    residual = (f - f.mean()) - z[0] * (p - p.mean()) - z[1] * (v - v.mean())
    assert cost == pytest.approx(np.mean(residual ** 2), rel=1e-9)
    assert h[0] > 0.0 and h[0] * h[2] - h[1] * h[1] > 0.0  # B^-1 positive definite


def test_the_fit_refuses_what_the_data_cannot_identify():
    # No position excitation: nothing to fit.
    assert fit.fit_quadratic(PRM, (1e-16, 0.0, 1.0), (0.0, 0.0), 1.0, (1e3, 0.0),
                             (1.0, 0.0, 1.0), True, 1e-6) == (None, 0, 0)
    # Velocity proportional to position: b is not identifiable; before the
    # first fit k alone is fitted with b held, k = (g1 - a12 b) / a11.
    a, g, c = (1e-6, 2e-6, 4e-6), (3e-3, 6e-3), 10.0
    assert fit.fit_quadratic(PRM, a, g, c, (1e3, 5.0), (1.0, 0.0, 1.0), True,
                             1e-6) == (None, 0, 0)
    alone, iterations, rejected = fit.fit_quadratic(PRM, a, g, c, (1e3, 5.0), (1.0, 0.0, 1.0),
                                                    True, 1e-6, None, True)
    assert alone[0] == pytest.approx(((3e-3 - 2e-6 * 5.0) / 1e-6, 5.0))
    assert alone[2] is None and (iterations, rejected) == (0, 0)
    # A negative stiffness is rejected, and counted.
    assert fit.fit_quadratic(PRM, a, (-3e-3, -6e-3), c, (1e3, 5.0), (1.0, 0.0, 1.0), True,
                             1e-6, None, True) == (None, 0, 1)


def test_a_creep_fits_k_alone_where_b_explains_nothing():
    # p' = alpha - gamma p (a creep) plus a little velocity noise: the fit of
    # (k, b) cannot pin k down, k alone with b held can.
    rng = np.random.default_rng(5)
    n, gamma, b0 = 80, 1.2, 15.0
    t = np.arange(n) * 1e-2
    d = 4e-3 * (1.0 - np.exp(-gamma * t))
    p, v = PE + 5e-4 + d, gamma * (4e-3 - d) + rng.normal(scale=1e-6, size=n)
    f = K * (p - PE) + B * v + rng.normal(scale=0.15, size=n)
    a, g, c = moments(statistics_of(f, p, v))
    noise2 = 0.15 ** 2
    prm = list(PRM)
    prm[fit.MAX_K_ERROR] = 0.02
    held, rejected = fit.fit_held_damping(prm, a, g, c, b0, (1.0, 0.0, 1.0), float(n), 3.0,
                                          noise2, 1e-6)
    assert rejected == 0 and held[2] is None and held[0][1] == b0
    k_alone = np.polyfit(p, f - b0 * v, 1)[0]  # numpy's fit with b held
    assert held[0][0] == pytest.approx(k_alone, rel=1e-9)
    # With the data of a press, which identifies b, the (k, b) fit is the one.
    f2, p2, v2 = kelvin_voigt(300, rng)
    a2, g2, c2 = moments(statistics_of(f2, p2, v2))
    assert fit.fit_held_damping(prm, a2, g2, c2, b0, (1.0, 0.0, 1.0), 300.0, 3.0, 0.01,
                                1e-6) == (None, 0)


def change_statistics(rng, n=2000, sigma=0.2):
    """The statistics of n samples under the model and their fit's residual
    variance, as the cumulative update leaves them."""
    f, p, v = kelvin_voigt(n, rng, sigma=sigma)
    stats = statistics_of(f, p, v)
    stats[fit.STATISTICS.index("residual_variance")] = sigma ** 2
    return stats


@pytest.mark.parametrize("alpha", [0.05, 0.2])
def test_the_change_test_false_alarm_rate_is_its_own(alpha):
    """Under the model, with the true estimate, a test of 10 squared
    standardised residuals exceeds the chi-square quantile at alpha in a
    fraction alpha of the tests (less by the leverage, which is small here)."""
    rng = np.random.default_rng(6)
    sigma, samples = 0.2, 10
    stats = change_statistics(rng, sigma=sigma)
    threshold = chi2.isf(alpha, samples)
    f, p, v = kelvin_voigt(30000, rng, sigma=sigma)
    alarms = tests = 0
    test = fit.STATISTICS.index("test_sum")
    for sample in zip(f.tolist(), p.tolist(), v.tolist()):
        test_sum, test_count, changed = fit.change_test(stats, K, B, PE, *sample, 0.0, samples,
                                                        threshold)
        stats[test:test + 2] = test_sum, test_count
        if test_count == 0.0:
            tests += 1
            alarms += changed
    assert tests == 3000
    rate = alarms / tests
    assert abs(rate - alpha) < 4.0 * math.sqrt(alpha * (1.0 - alpha) / tests), rate


def test_the_change_test_standardises_by_the_least_squares_predictive_variance():
    rng = np.random.default_rng(11)
    f, p, v = kelvin_voigt(fit.MIN_TEST_DOF + 5, rng)
    stats = statistics_of(f, p, v)
    sigma2 = 0.04
    stats[fit.STATISTICS.index("residual_variance")] = sigma2
    # A new sample's prediction variance under the fit F = k p + b p' + c:
    # sigma^2 (1 + x0'(X'X)^-1 x0), x0 = [p, p', 1] (its leverage included).
    x = np.column_stack([p, v, np.ones_like(p)])
    sample = (3.0, PE + 2e-3, -0.05)  # far from the data: a large leverage
    x0 = np.array([sample[1], sample[2], 1.0])
    var = sigma2 * (1.0 + x0 @ np.linalg.solve(x.T @ x, x0))
    e = sample[0] - K * (sample[1] - PE) - B * sample[2]
    test_sum, test_count, changed = fit.change_test(stats, K, B, PE, *sample, 0.0, 10, 50.0)
    assert (test_count, changed) == (1.0, False)
    assert test_sum == pytest.approx(e * e / var, rel=1e-9)
    # The stated noise's variance is a floor on the residual variance.
    assert fit.change_test(stats, K, B, PE, *sample, 0.1, 10, 50.0)[0] == \
        pytest.approx(e * e / var * sigma2 / 0.1, rel=1e-9)


def test_the_change_test_detects_a_stiffer_surface_and_waits_for_its_dof():
    rng = np.random.default_rng(7)
    stats = change_statistics(rng)
    threshold = chi2.isf(1e-6, 10)
    f, p, v = kelvin_voigt(10, rng, sigma=0.2, k=2.0 * K)
    test = fit.STATISTICS.index("test_sum")
    for sample in zip(f.tolist(), p.tolist(), v.tolist()):
        result = fit.change_test(stats, K, B, PE, *sample, 0.0, 10, threshold)
        stats[test:test + 2] = result[:2]
    assert result == (0.0, 0.0, True)
    # Fewer samples than MIN_TEST_DOF + 3, or a restart awaiting its fit: no test.
    few = change_statistics(rng, n=fit.MIN_TEST_DOF + 2)
    awaiting = fit.restarted(stats)
    for quiet in (few, awaiting):
        assert fit.change_test(quiet, K, B, PE, f[0], p[0], v[0], 0.0, 1, 0.0) == \
            (0.0, 0.0, False)


def test_window_moments_are_the_differences_gram_matrix():
    rng = np.random.default_rng(8)
    w = 12
    window = rng.normal(size=(9, w))
    masks = fit.window_masks(w)
    for counts, anchor_mean in itertools.product(([12.0, 5.0, 8.0], [12.0] * 3),
                                                 (False, True)):
        anchor, gram = fit.window_moments(window, counts, anchor_mean, masks)
        rows = []
        for r in range(9):
            last = window[r, w - int(counts[r % 3]):]  # the row's axis's contact samples
            a = last.mean() if anchor_mean else last[-1]
            assert anchor[r] == pytest.approx(a, rel=1e-12)
            d = np.zeros(w) if anchor_mean else np.zeros(w - 1)
            diff = last - a if anchor_mean else last[:-1] - a
            d[len(d) - len(diff):] = diff
            rows.append(d)
        rows = np.array(rows)
        np.testing.assert_allclose(gram, rows @ rows.T, rtol=1e-12, atol=1e-14)


def test_the_windowed_update_recovers_an_exact_law():
    rng = np.random.default_rng(9)
    f, p, v = kelvin_voigt(20, rng, sigma=0.0)
    w = 20
    window = np.zeros((9, w))
    for r in range(3):  # every axis the same samples
        window[fit.F_ROW + r], window[fit.P_ROW + r], window[fit.V_ROW + r] = f, p, v
    est = [1e3] * 3 + [0.0] * 9 + [0.0] * 3 + [math.nan] * 9
    h, cnt = [1.0, 0.0, 1.0] * 3, [w - 1.0] * 3 + [0.0] * 5
    fit.windowed_update(PRM, est, h, cnt, window, [True] * 3, fit.window_masks(w), 1e-6)
    assert cnt[:3] == [20.0] * 3 and cnt[fit.FITS] == 3.0
    np.testing.assert_allclose(est[fit.K_X:fit.K_X + 3], K, rtol=1e-4)
    np.testing.assert_allclose(est[fit.B_X:fit.B_X + 3], B, rtol=1e-2)
    # (BFGS stops at a relative tolerance epsilon = 1e-3: p_e within 1e-4 of the depth.)
    np.testing.assert_allclose(est[fit.PE_X:fit.PE_X + 3], PE, atol=2e-7)


def test_the_paper_literal_update_explains_the_newest_sample():
    est = [1e3] * 3 + [0.0] * 3 + [0.0] * 3 + [0.0] * 15
    h = [1.0, 0.0, 1.0] * 3
    f, p, v = [5.0, 0.0, 2.0], [0.011, 0.0, 0.3], [0.01, 0.0, -0.02]
    iterations, rejected = fit.literal_update(PRM, est, h, f, p, v, [True, False, True], 1e-6)
    assert rejected == 0 and iterations > 0
    for i in (0, 2):  # eq. (8) at the sample: zero, with p_e from eq. (9)
        k, b, pe = est[fit.K_X + i], est[fit.B_X + i], est[fit.PE_X + i]
        assert f[i] - k * (p[i] - pe) - b * v[i] == pytest.approx(0.0, abs=1e-9)
        assert est[fit.HAS_X + i] == 1.0
    assert est[fit.K_X + 1] == 1e3 and est[fit.HAS_X + 1] == 0.0  # not touching: untouched


def test_the_outlier_test_and_the_lowpass():
    est = [1e3] * 3 + [0.0] * 3 + [0.0] * 3 + [0.0] * 3 + [1.0] * 3 + [0.0] * 9
    prm, cnt = list(PRM), [0.0] * 8
    prm[fit.OUTLIER_THRESHOLD] = 2.0
    p, v = [0.01] * 3, [0.0] * 3
    assert not fit.is_outlier(prm, est, cnt, [50.0] * 3, p, v, [True] * 3)  # no fit yet
    cnt[fit.FITS] = 1.0
    assert not fit.is_outlier(prm, est, cnt, [11.0] * 3, p, v, [True] * 3)  # 1 N off
    assert fit.is_outlier(prm, est, cnt, [10.0, 13.0, 10.0], p, v, [True] * 3)  # 3 N
    assert not fit.is_outlier(prm, est, cnt, [10.0, 13.0, 10.0], p, v, [True, False, True])
    y = fit.lowpass([0.0] * 7, [1.0] * 6, 0.9)
    assert y == [1.0] * 7  # started at the first sample
    y = fit.lowpass(y, [2.0] * 6, 0.9)
    assert y[:6] == pytest.approx([0.9 + 0.1 * 2.0] * 6) and y[6] == 1.0


def test_the_python_cumulative_update_is_the_compiled_one():
    rng = np.random.default_rng(10)
    f, p, v = kelvin_voigt(400, rng, sigma=0.2)
    prm = list(PRM)
    prm[fit.NOISE_STD], prm[fit.CHANGE_THRESHOLD] = 0.2, chi2.isf(1e-6, 10)
    lists = {}
    for name, update in (("python", fit.cumulative_update), ("compiled", _cumulative.update)):
        est = [1e3] * 3 + [0.0] * 12 + [math.nan] * 9
        h, cnt, stats = [1.0, 0.0, 1.0] * 3, [0.0] * 8, [0.0] * (3 * fit.STATISTICS_SIZE)
        for n in range(400):
            scale = 1.0 if n < 250 else 1.3  # a stiffer surface from sample 250
            update(prm, est, h, cnt, stats, [scale * f[n]] * 3, [p[n]] * 3, [v[n]] * 3,
                   [True, True, n % 7 != 0], 1e-6)
        lists[name] = (est, h, cnt, stats)
    assert lists["python"] == lists["compiled"]
    assert lists["python"][2][fit.RESTARTS] >= 2.0  # the change found on the two full axes
