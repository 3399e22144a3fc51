"""The peer estimators alone (RLS, EKF, Hunt-Crossley, naive), fed synthetic
samples through the ports they share with the paper's estimator."""

import numpy as np
import pytest

from systems.ekf_impedance_estimator import EkfImpedanceEstimator
from systems.hunt_crossley_estimator import HuntCrossleyEstimator
from systems.naive_impedance_estimator import NaiveImpedanceEstimator
from systems.rls_impedance_estimator import RlsImpedanceEstimator
from estimator_harness import FD, EstimatorHarness, state_is_healthy  # noqa: E402

K = np.array([1e4, 2e4, 5e4])
B = np.array([10.0, 10.0, 20.0])
PE = np.array([0.05, 0.01, 0.02])
DIR = np.array([1.0, 0.5, 0.3])  # per-axis scale of the motion
# Hunt-Crossley ground truth: F = k x^1.5 + lam x^1.5 x' (about 5-6 N at
# the settled depth, lam / k = 1 s/m, so damping is ~10% at 0.1 m/s).
KH, NH = np.array([5e5, 1e6, 3e6]), 1.5
LH = 1.0 * KH

ALL = [RlsImpedanceEstimator, EkfImpedanceEstimator, HuntCrossleyEstimator,
       NaiveImpedanceEstimator]
# Per class: (counters group, index of the rejected-sample counter).
# Each estimator's count of rejected samples: the entry of its counters group.
REJECTED = {RlsImpedanceEstimator: 3, EkfImpedanceEstimator: 3,
            HuntCrossleyEstimator: 3, NaiveImpedanceEstimator: 2}


def approach(n, dt=1e-3, depth=0.0, wobble=0.0):
    """n contact samples: the probe enters at 0.1 m/s (times DIR), depth
    (times DIR) past the surface at the first sample, decelerates,
    overshoots slightly and settles 0.5 mm (times DIR) deeper (critically
    damped, tau = 10 ms: p and p' are not affinely related, so k, b and
    p_e are identifiable). wobble (m) adds a 10 Hz sinusoid of that
    amplitude, ramped in over 20 ms, for sustained excitation."""
    t = np.arange(n) * dt
    d, tau, v0 = 5e-4, 0.01, 0.1
    c = v0 - d / tau
    e = np.exp(-t / tau)
    x = d + (-d + c * t) * e
    xd = (c - (-d + c * t) / tau) * e
    if wobble:
        w, ramp = 2 * np.pi * 10, 1 - np.exp(-t / 0.02)
        x = x + wobble * np.sin(w * t) * ramp
        xd = xd + wobble * (w * np.cos(w * t) * ramp + np.sin(w * t) * np.exp(-t / 0.02) / 0.02)
    return PE + np.outer(depth + x, DIR), np.outer(xd, DIR)


def kv_run(n, depth=0.0, wobble=0.0):
    p, v = approach(n, depth=depth, wobble=wobble)
    return K * (p - PE) + B * v, p, v


def hc_run(n, depth=0.0):
    p, v = approach(n, depth=depth)
    x = p - PE
    return KH * x ** NH + LH * x ** NH * v, p, v


class Harness(EstimatorHarness):
    def state(self):
        c = self.context
        return [c.get_discrete_state(i).value().copy()
                for i in range(c.num_discrete_state_groups())]


# -- common behaviour --------------------------------------------------------

@pytest.mark.parametrize("cls", ALL)
def test_no_estimate_before_contact(cls):
    h = Harness(cls)
    h.step([0, 0, 0], [0, 0, 0], [0.1, 0.1, 0.1], contact=0.0)
    np.testing.assert_array_equal(h.out("has_estimate"), [0, 0, 0])
    np.testing.assert_array_equal(h.out("stiffness"), [1000.0] * 3)
    # The first contact sample starts the estimate on every touching axis, but
    # the prior is no estimate: has_estimate rises with the first one drawn
    # from the data, and k has moved from the prior by then.
    f, p, v = kv_run(30, depth=1e-4)
    h.step(f[0], p[0], v[0])
    np.testing.assert_array_equal(h.out("has_estimate"), [0, 0, 0])
    for n in range(1, 30):
        h.step(f[n], p[n], v[n])
        has = h.out("has_estimate")
        assert np.all(h.out("stiffness")[has > 0.5] != 1000.0)
    np.testing.assert_array_equal(h.out("has_estimate"), [1, 1, 1])


@pytest.mark.parametrize("cls", ALL)
def test_axis_reading_zero_is_not_contact_data_for_that_axis(cls):
    h = Harness(cls)
    f, p, v = kv_run(30, depth=1e-4)
    f[:, 2] = 0.0  # z not touching while x and y press
    h.run(f, p, v)
    assert h.out("has_estimate")[2] == 0.0
    assert h.out("stiffness")[2] == 1000.0
    assert np.all(h.out("has_estimate")[:2] == 1.0)


@pytest.mark.parametrize("cls", ALL)
def test_non_finite_sample_changes_nothing_but_a_counter(cls):
    h = Harness(cls)
    f, p, v = kv_run(15, depth=1e-4)
    h.run(f, p, v)
    group, index = h.est._counters, REJECTED[cls]
    for bad in ([np.nan, 1.0, 1.0], [1.0, np.inf, 1.0]):
        before = h.state()
        h.step(bad, p[-1], v[-1])
        after = h.state()
        for i, (b, a) in enumerate(zip(before, after)):
            if i != group:
                np.testing.assert_array_equal(a, b)  # (NaN where b is NaN)
        assert after[group][index] == before[group][index] + 1
        np.testing.assert_array_equal(np.delete(after[group], index),
                                      np.delete(before[group], index))
    before = h.state()
    h.step(f[-1], [p[-1][0], np.nan, p[-1][2]], v[-1])  # a bad position too
    assert h.state()[group][index] == before[group][index] + 1


@pytest.mark.parametrize("cls", ALL)
def test_state_stays_finite_and_covariances_positive_definite_when_noisy(cls):
    h = Harness(cls)
    rng = np.random.default_rng(1)
    f, p, v = kv_run(300, depth=2e-4)
    f = f + rng.normal(scale=0.2, size=f.shape)  # 0.2 N force noise
    for n in range(len(f)):
        h.step(f[n], p[n], v[n])
        assert state_is_healthy(h.state())
        assert np.all(h.out("stiffness") > 0)
        if hasattr(h.est, "covariances"):
            for m in h.est.covariances(h.context):
                np.testing.assert_array_equal(m, m.T)
                assert np.all(np.linalg.eigvalsh(m) > 0)
    if cls is HuntCrossleyEstimator:
        n_exp = h.est.model(h.context)[:, 1]
        assert np.all((n_exp >= 0.5) & (n_exp <= 3.0))


@pytest.mark.parametrize("cls", [RlsImpedanceEstimator, EkfImpedanceEstimator,
                                 HuntCrossleyEstimator])
def test_holds_the_estimate_while_nothing_moves(cls):
    h = Harness(cls)
    f, p, v = kv_run(40, depth=1e-4)
    h.run(f, p, v)
    for _ in range(25):  # steady pressing
        h.step(f[-1], p[-1], np.zeros(3))
    before = h.state()
    # The force drifts while nothing moves: nothing to identify, so nothing
    # may drift with it (and no covariance may wind up).
    for n in range(200):
        h.step(f[-1] * (1 + 0.01 * n), p[-1], np.zeros(3))
    after = h.state()
    np.testing.assert_array_equal(after[0], before[0])  # the estimate
    if hasattr(h.est, "covariances"):
        np.testing.assert_array_equal(after[1 if cls is EkfImpedanceEstimator else 2],
                                      before[1 if cls is EkfImpedanceEstimator else 2])


def test_parameters_out_of_range_are_refused():
    z0 = [1000.0, 0.0]
    for bad in (0.0, 1.5, -0.5):
        with pytest.raises(ValueError, match="forgetting_factor"):
            RlsImpedanceEstimator(period=1e-3, z0=z0, forgetting_factor=bad)
    with pytest.raises(ValueError, match="initial_covariance"):
        RlsImpedanceEstimator(period=1e-3, z0=z0, initial_covariance=(1e10, -1.0, 1e2))
    with pytest.raises(ValueError, match="noise_variance"):
        RlsImpedanceEstimator(period=1e-3, z0=z0, noise_variance=0.0)
    with pytest.raises(ValueError, match="max_normalized_trace"):
        RlsImpedanceEstimator(period=1e-3, z0=z0, max_normalized_trace=1.0)
    with pytest.raises(ValueError, match="initial_covariance"):
        EkfImpedanceEstimator(period=1e-3, z0=z0, initial_covariance=(1e10, 1e4, -1e-4))
    with pytest.raises(ValueError, match="initial_covariance"):
        EkfImpedanceEstimator(period=1e-3, z0=z0, initial_covariance=(1e10, 1e4))
    with pytest.raises(ValueError, match="process_noise"):
        EkfImpedanceEstimator(period=1e-3, z0=z0, process_noise=(1.0, -1.0, 0.0))
    with pytest.raises(ValueError, match="noise_variance"):
        EkfImpedanceEstimator(period=1e-3, z0=z0, noise_variance=-0.01)
    with pytest.raises(ValueError, match="iterations"):
        EkfImpedanceEstimator(period=1e-3, z0=z0, iterations=0)
    with pytest.raises(ValueError, match="n_min"):
        HuntCrossleyEstimator(period=1e-3, z0=z0, n_min=2.0, n0=1.0)
    with pytest.raises(ValueError, match="window"):
        HuntCrossleyEstimator(period=1e-3, z0=z0, window=3)
    with pytest.raises(ValueError, match="max_surface_depth"):
        HuntCrossleyEstimator(period=1e-3, z0=z0, max_surface_depth=0.0)
    with pytest.raises(ValueError, match="min_penetration"):
        NaiveImpedanceEstimator(period=1e-3, z0=z0, min_penetration=0.0)
    for cls in ALL:
        with pytest.raises(ValueError, match="stiffness"):
            cls(period=1e-3, z0=[0.0, 0.0])
        with pytest.raises(ValueError, match="period"):
            cls(period=0.0, z0=z0)


# -- RLS -----------------------------------------------------------------------

@pytest.mark.parametrize("depth", [0.0, 1e-4])  # starts at / past the surface
def test_rls_recovers_kelvin_voigt(depth):
    h = Harness(RlsImpedanceEstimator)
    f, p, v = kv_run(150, depth=depth)
    h.run(f, p, v)
    # Noise-free, from z0 = [1000, 0] (10-50x too soft); the residual
    # error is the pull of the (weak) prior. Tolerances: k 1e-4 relative,
    # b 1e-3 relative, p_e 10 nm (measured: 4.5e-6, 5.2e-5, 0.8 nm).
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-4)
    np.testing.assert_allclose(h.out("damping"), B, rtol=1e-3)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-8)
    np.testing.assert_allclose(h.out("virtual_desired_position"), PE + FD / K, atol=1e-7)


def test_rls_forgetting_bounds_the_covariance_trace():
    h = Harness(RlsImpedanceEstimator, forgetting_factor=0.9)
    f, p, v = kv_run(40, depth=1e-4)
    h.run(f, p, v)
    prm = RlsImpedanceEstimator.P0K
    p0 = h.context.get_numeric_parameter(0).value()[prm:prm + 3]
    # Motion without new directions (velocity only): lambda = 0.9 would
    # inflate P by 10% a sample without the bound.
    for n in range(300):
        h.step(f[-1], p[-1], [1e-3 * (-1) ** n] * 3)
        for m in h.est.covariances(h.context):
            assert np.sum(np.diag(m) / p0) <= 3.0 * (1 + 1e-12)
            assert np.all(np.linalg.eigvalsh(m) > 0)


# -- EKF -----------------------------------------------------------------------

@pytest.mark.parametrize("depth", [0.0, 1e-4])
def test_ekf_recovers_kelvin_voigt_from_a_prior_within_a_factor_two(depth):
    h = Harness(EkfImpedanceEstimator, z0=[2.0 * K, 0.0])
    f, p, v = kv_run(2000, depth=depth, wobble=1e-4)  # 2 s, sustained excitation
    h.run(f, p, v)
    # Noise-free; the EKF converges slowly (its linearisation errors of the
    # first samples decay with the random walk). Tolerances: k 2%, b 10%,
    # p_e 3 um (measured: 0.9%, 3.7%, 1.5 um).
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=0.02)
    np.testing.assert_allclose(h.out("damping"), B, rtol=0.10)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=3e-6)


def test_ekf_misses_from_the_papers_prior():
    # z0 = [1000, 0] is 10-50x too soft: the first updates linearise
    # F = k (p - p_e) + b p' far from the truth, the covariance collapses
    # onto a wrong (k, p_e) pair that explains the force, and the filter
    # stays there (the known weakness of the EKF on this bilinear model).
    h = Harness(EkfImpedanceEstimator)
    f, p, v = kv_run(150, depth=1e-4)
    h.run(f, p, v)
    assert np.all(np.abs(h.out("stiffness") - K) / K > 0.5)
    assert np.all(np.abs(h.out("surface_position") - PE) > 1e-3)


# -- Hunt-Crossley -------------------------------------------------------------

@pytest.mark.parametrize("depth", [0.0, 1e-4])
def test_hunt_crossley_recovers_kelvin_voigt(depth):
    h = Harness(HuntCrossleyEstimator)
    f, p, v = kv_run(150, depth=depth)
    h.run(f, p, v)
    k, n, lam, b, pe = h.est.model(h.context).T
    # Noise-free Kelvin-Voigt: n = 1, lam = 0 with the viscous term.
    # Tolerances: n 1e-3, k and the stiffness output 1e-3 relative,
    # damping 1e-2 relative, p_e 0.1 um (measured: 1e-6, 6e-6, 5e-5, 1 nm).
    np.testing.assert_allclose(n, 1.0, atol=1e-3)
    np.testing.assert_allclose(k, K, rtol=1e-3)
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-3)
    np.testing.assert_allclose(h.out("damping"), B, rtol=1e-2)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)
    np.testing.assert_allclose(h.out("virtual_desired_position"), PE + FD / K, atol=1e-6)


@pytest.mark.parametrize("viscous", [True, False])
@pytest.mark.parametrize("depth", [0.0, 1e-4])
def test_hunt_crossley_recovers_hunt_crossley(depth, viscous):
    h = Harness(HuntCrossleyEstimator, viscous_damping=viscous)
    f, p, v = hc_run(150, depth=depth)
    h.run(f, p, v)
    k, n, lam, b, pe = h.est.model(h.context).T
    # Noise-free, n = 1.5. Tolerances: n 1e-3, k and lam 1e-2 relative,
    # b 0.01 N s/m, p_e 0.1 um (measured at worst: 6e-7, 4e-6, 6e-6,
    # 2e-6 N s/m, 1e-10 m).
    np.testing.assert_allclose(n, NH, atol=1e-3)
    np.testing.assert_allclose(k, KH, rtol=1e-2)
    np.testing.assert_allclose(lam, LH, rtol=1e-2)
    np.testing.assert_allclose(b, 0.0, atol=1e-2)
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-7)
    x = p[-1] - PE
    # The outputs linearise the law at the newest sample ...
    np.testing.assert_allclose(h.out("stiffness"), NH * KH * x ** (NH - 1), rtol=1e-2)
    np.testing.assert_allclose(h.out("damping"), LH * x ** NH, rtol=1e-2)
    # ... and p_fd is where the static force k x^n equals F_d.
    np.testing.assert_allclose(h.out("virtual_desired_position"),
                               PE + (FD / KH) ** (1 / NH), atol=1e-6)


def test_hunt_crossley_axis_pushing_the_other_way():
    h, g = Harness(HuntCrossleyEstimator), Harness(HuntCrossleyEstimator)
    f, p, v = hc_run(150, depth=1e-4)
    h.run(f, p, v)
    g.run(-f, -p, -v)  # the mirror image: surfaces at -PE, pushed in -x
    np.testing.assert_allclose(g.est.model(g.context)[:, :4],
                               h.est.model(h.context)[:, :4], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(g.out("surface_position"), -h.out("surface_position"),
                               atol=1e-12)
    np.testing.assert_allclose(g.out("stiffness"), h.out("stiffness"), rtol=1e-6)


# -- naive ---------------------------------------------------------------------

def test_naive_at_the_surface_finds_it():
    h = Harness(NaiveImpedanceEstimator)
    f, p, v = kv_run(150, depth=0.0)  # the first contact sample is at the surface
    h.run(f, p, v)
    np.testing.assert_array_equal(h.out("surface_position"), p[0])
    np.testing.assert_allclose(h.out("surface_position"), PE, atol=1e-15)
    # Settled (p' ~ 2e-7 m/s): force over penetration is k, to 1e-5.
    np.testing.assert_allclose(h.out("stiffness"), K, rtol=1e-5)
    np.testing.assert_array_equal(h.out("damping"), [0.0] * 3)  # b0


def test_naive_misses_the_surface_when_detection_is_past_it():
    h = Harness(NaiveImpedanceEstimator)
    f, p, v = kv_run(150, depth=1e-4)  # detected 0.1 mm past the surface
    h.run(f, p, v)
    pe, k = h.out("surface_position"), h.out("stiffness")
    np.testing.assert_array_equal(pe, p[0])  # the detection position ...
    np.testing.assert_allclose(pe - PE, 1e-4 * DIR, rtol=1e-9)  # ... is not the surface
    np.testing.assert_allclose(k, f[-1] / (p[-1] - p[0]), rtol=1e-12)
    # and the stiffness is overestimated by (true penetration) / (penetration
    # past detection) = 0.6 mm / 0.5 mm (settled, times DIR on both).
    np.testing.assert_allclose(k, 1.2 * K, rtol=1e-4)


def test_naive_holds_below_the_minimum_penetration():
    h = Harness(NaiveImpedanceEstimator, min_penetration=1e-4)
    f, p, v = kv_run(2)  # the second sample is < 0.1 mm past the first
    h.run(f, p, v)
    assert np.all(np.abs(p[-1] - p[0]) < 1e-4)
    np.testing.assert_array_equal(h.out("stiffness"), [1000.0] * 3)
    np.testing.assert_array_equal(h.out("has_estimate"), [0.0] * 3)
