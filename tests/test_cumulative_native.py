"""The cumulative mode's compiled update (systems/_native/cumulative.c) against
the Python one it is built from: every output and every state group the
same to the bit, sample by sample, on synthetic presses and on a recorded
run's samples."""

import math

import numpy as np
import pytest

from estimator_harness import EstimatorHarness
from systems import _cumulative
from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator

K, B, PE = np.array([1e3, 2e3, 5e3]), np.array([5.0, 10.0, 20.0]), np.array([0.1, -0.2, 0.3])
OUTPUTS = ("estimate", "estimate_std", "has_estimate", "estimate_started")


class Pair:
    """The same estimator twice, compiled and Python, stepped together."""

    def __init__(self, **kwargs):
        kwargs.setdefault("mode", "cumulative")
        self.native = EstimatorHarness(BfgsImpedanceEstimator, **kwargs)
        self.python = EstimatorHarness(BfgsImpedanceEstimator, **kwargs)
        self.python.est.cumulative_native = False
        assert self.native.est.cumulative_native

    def step(self, f, p, v, contact=1.0):
        for h in (self.native, self.python):
            h.step(f, p, v, contact)
        self.assert_identical()

    def run(self, f, p, v, contact=None):
        for n in range(len(f)):
            self.step(f[n], p[n], v[n], 1.0 if contact is None else contact[n])

    def assert_identical(self):
        a, b = self.native, self.python
        for i in range(a.context.num_discrete_state_groups()):
            x = a.context.get_discrete_state(i).value()
            y = b.context.get_discrete_state(i).value()
            assert x.tobytes() == y.tobytes(), (i, x, y)
        for name in OUTPUTS:
            assert a.out(name).tobytes() == b.out(name).tobytes(), name


def press(n, rng, sigma, dt=1e-3, k=K, pe=PE, rho=0.0):
    """A probe pressing and oscillating into the surfaces, F = k (p - p_e) +
    b p' plus noise of standard deviation sigma (AR(1), lag-one rho)."""
    t = np.arange(n) * dt
    depth = 1e-3 * (1.0 - np.exp(-t / 0.05))[:, None] + 2e-4 * np.sin(40.0 * t)[:, None]
    p = pe + depth * [1.0, 0.5, 0.3]
    v = np.gradient(p, dt, axis=0)
    e = np.zeros_like(p)
    w = rng.normal(scale=sigma, size=p.shape)
    e[0] = w[0]
    for i in range(1, n):
        e[i] = rho * e[i - 1] + math.sqrt(1.0 - rho * rho) * w[i]
    return k * (p - pe) + B * v + e, p, v


@pytest.mark.parametrize("sigma, stated", [(0.0, 0.0), (0.1, 0.1), (0.1, 0.0), (2.0, 0.1)])
def test_presses_and_a_change_of_surface(sigma, stated):
    """Noise-free and noisy presses, the noise stated or not (the held-damping
    first fit, the gate, the fit), then a surface twice as stiff (the change
    test's restart)."""
    rng = np.random.default_rng(3)
    pair = Pair(force_noise_std=stated, max_stiffness_error=0.05)
    pair.run(*press(300, rng, sigma))
    pair.run(*press(300, rng, sigma, k=2.0 * K))
    if 0.0 < sigma < 1.0:
        assert np.all(pair.native.out("has_estimate") == 1.0)


def test_coloured_noise_a_lost_contact_and_an_axis_reading_zero():
    rng = np.random.default_rng(5)
    f, p, v = press(400, rng, 0.2, rho=0.8)
    contact = np.ones(len(f))
    contact[150:170] = 0.0  # a lost contact
    f[150:170] = 0.0
    f[250:260, 1] = 0.0  # y reads zero while x and z touch
    pair = Pair(force_noise_std=0.2, max_stiffness_error=0.2, outlier_threshold=5.0,
                reject_repeated_readings=True)
    pair.run(f, p, v, contact)


def test_creeps_fit_k_alone():
    """A creep p' = alpha - gamma p (b not identifiable: k alone), noise-free
    and noisy, then a deceleration that identifies b."""
    for sigma, stated in ((0.0, 0.0), (0.15, 0.15)):
        rng = np.random.default_rng(7)
        pair = Pair(force_noise_std=stated, max_stiffness_error=0.02)
        gamma, n = 1.2, 80
        t = np.arange(n) * 1e-2
        d = 4e-3 * (1.0 - np.exp(-gamma * t))[:, None] * np.ones(3)
        p, v = PE + 5e-4 + d, gamma * (4e-3 - d)
        f = K * (p - PE) + B * v + sigma * rng.normal(size=(n, 3))
        pair.run(f, p, v)
        pair.run(*press(200, rng, sigma, pe=PE))


def test_the_regressors_lowpass_and_odd_parameters():
    rng = np.random.default_rng(11)
    for kwargs in ({"lowpass_cutoff_hz": 50.0, "force_noise_std": 0.1},
                   {"epsilon": 1e-9, "max_iterations": 3, "change_samples": 1},
                   {"min_position_excitation": 0.0, "min_velocity_excitation": 0.0,
                    "min_decorrelation": 0.0, "max_stiffness_error": 10.0},
                   {"z0": [1e-3, -50.0], "delta1": 1e-4, "delta2": 0.9}):
        pair = Pair(**kwargs)
        pair.run(*press(250, rng, 0.05))


def test_a_recorded_run():
    """The samples of a run of paper_sim1 with a noisy sensor, fed to the
    scenario's estimator, compiled and Python."""
    from diagrams.estimators import make_estimator
    from diagrams.run import simulate
    from diagrams.scenario import BfgsCumulative, load_scenario
    scenario = load_scenario("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3}, "
                             "simulation_duration: 1.2}")
    assert isinstance(scenario.estimator, BfgsCumulative)
    _, logs, _ = simulate(scenario)
    step = max(1, int(round(scenario.estimator.period / scenario.log_period)))
    force, state = logs["measured_force"][::step], logs["state"][::step]
    contact = (np.linalg.norm(force, axis=1) > 0).astype(float)
    first = int(np.argmax(contact > 0))
    pair = Pair.__new__(Pair)
    pair.native, pair.python = (EstimatorHarness.__new__(EstimatorHarness) for _ in range(2))
    for h, native in ((pair.native, True), (pair.python, False)):
        h.est = make_estimator(scenario.estimator)
        h.est.cumulative_native = native
        h.context = h.est.CreateDefaultContext()
        h.est.GetInputPort("desired_force").FixValue(
            h.context, np.asarray(scenario.controller.desired_force, float))
    pair.run(force[first:], state[first:, :3], state[first:, 3:], contact[first:])
    assert np.all(pair.native.out("has_estimate") == 1.0)  # (from t = 1.006 s)


def test_where_python_raises_so_does_the_compiled_update():
    """A float division by zero (a zero sample count on a touching axis's
    statistics) raises the same error, and changes nothing."""
    prm = [0.1, 0.5, 1e-3, 50.0, 1e-7, 1e-5, 1e-6, 0.0, 0.05, 0.0, 5.0, 0.0, 0.0, 0.0, 10.0,
           50.0]
    est = [1e3] * 3 + [0.0] * 21
    h, cnt = [1.0, 0.0, 1.0] * 3, [0.0] * 8
    stats = [0.0] * 66
    stats[0] = -1.0  # n = -1: the sample makes it 0
    before = (list(est), list(h), list(cnt), list(stats))
    with pytest.raises(ZeroDivisionError):
        _cumulative.update(prm, est, h, cnt, stats, [1.0] * 3, [0.0] * 3, [0.0] * 3,
                           [True] * 3, 1e-6)
    assert (est, h, cnt, stats) == before
    with pytest.raises(TypeError):
        _cumulative.update(prm, est, h, cnt, stats[:10], [1.0] * 3, [0.0] * 3, [0.0] * 3,
                           [True] * 3, 1e-6)
