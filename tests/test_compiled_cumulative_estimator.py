"""The compiled cumulative estimator (systems.compiled.CumulativeImpedanceEstimator)
against the Python CumulativeImpedanceEstimator it mirrors: every state group
and every output the same to the bit after every sample, on synthetic presses
(its arithmetic the Python's, impedance_fit.cumulative_update, not the C
twin it shares with the compiled system), on bad samples and where the
arithmetic raises; and over closed loops, every logged signal identical."""

import math

import numpy as np
import pytest

import diagrams.estimators as estimators
from diagrams.implementations import python_references
from diagrams.run import simulate
from diagrams.scenario import BfgsCumulative, load_scenario
from estimator_harness import EstimatorHarness
from systems import compiled
from systems.cumulative_impedance_estimator import CumulativeImpedanceEstimator
from test_compiled_hybrid_controller import periodic_update, same_bits
from test_cumulative_native import K, PE, press

OUTPUTS = ("estimate", "estimate_started", "stiffness", "damping", "surface_position",
           "virtual_desired_position", "has_estimate", "stiffness_std", "damping_std",
           "surface_position_std", "estimate_std")


class Pair:
    """The estimator twice, compiled and Python (its pure-Python arithmetic),
    stepped together and compared after every sample."""

    def __init__(self, **kwargs):
        self.compiled = EstimatorHarness(compiled.CumulativeImpedanceEstimator, **kwargs)
        self.python = EstimatorHarness(CumulativeImpedanceEstimator, **kwargs)
        self.python.est.cumulative_native = False

    def step(self, f, p, v, contact=1.0):
        for h in (self.compiled, self.python):
            h.step(f, p, v, contact)
        self.assert_identical()

    def run(self, f, p, v, contact=None):
        for n in range(len(f)):
            self.step(f[n], p[n], v[n], 1.0 if contact is None else contact[n])

    def assert_identical(self):
        a, b = self.compiled.context, self.python.context
        assert a.num_discrete_state_groups() == b.num_discrete_state_groups()
        for i in range(a.num_discrete_state_groups()):
            x, y = a.get_discrete_state(i).value(), b.get_discrete_state(i).value()
            assert same_bits(x, y), (i, x, y)
        for name in OUTPUTS:
            assert same_bits(self.compiled.out(name), self.python.out(name)), name


def test_same_ports_parameters_state_and_events():
    settings = {"force_noise_std": 0.1, "lowpass_cutoff_hz": 30.0, "anchor": "mean",
                "change_samples": 7, "offset": 1e-4}
    python = CumulativeImpedanceEstimator(2e-4, [500.0, 3.0], **settings)
    cxx = compiled.CumulativeImpedanceEstimator(2e-4, [500.0, 3.0], **settings)
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert pc.num_numeric_parameter_groups() == cc.num_numeric_parameter_groups() == 1
    assert same_bits(pc.get_numeric_parameter(0).value(), cc.get_numeric_parameter(0).value())
    assert pc.num_discrete_state_groups() == cc.num_discrete_state_groups() == 7
    for i in range(7):
        assert same_bits(pc.get_discrete_state(i).value(), cc.get_discrete_state(i).value()), i
    assert periodic_update(python) == periodic_update(cxx) == (2e-4, 1e-4)
    assert cxx.period == python.period
    assert cxx.min_stiffness == python.MIN_STIFFNESS


def test_bad_arguments_are_refused_as_by_the_python_estimator():
    with pytest.raises(ValueError, match="period"):
        compiled.CumulativeImpedanceEstimator(0.0, [1000.0, 0.0])
    with pytest.raises(ValueError, match="initial stiffness"):
        compiled.CumulativeImpedanceEstimator(1e-3, [0.0, 0.0])
    with pytest.raises(ValueError, match="change_samples"):
        compiled.CumulativeImpedanceEstimator(1e-3, [1000.0, 0.0], change_samples=0)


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
        assert np.all(pair.compiled.out("has_estimate") == 1.0)
        counters = pair.compiled.context.get_discrete_state(4).value()
        assert counters[7] > 0  # restarts: the change test fired


def test_lost_contacts_outliers_stale_and_bad_samples():
    """Coloured noise, a lost contact (free motion with the regressors'
    low-pass), an axis reading zero, spikes (rejected, then accepted after
    max_consecutive_outliers), repeated readings and samples that are not
    finite."""
    rng = np.random.default_rng(5)
    f, p, v = press(400, rng, 0.2, rho=0.8)
    contact = np.ones(len(f))
    contact[150:170] = 0.0
    f[150:170] = 0.0
    p[160, 0] = math.nan  # a free-motion sample the low-pass skips
    f[250:260, 1] = 0.0  # y reads zero while x and z touch
    f[300:303] += 40.0  # spikes
    f[320:330] += 40.0  # a change: accepted after five
    f[340] = f[339]  # a stale reading
    f[350, 2] = math.nan  # a sample that is not finite
    p[355, 1] = math.inf
    contact[360] = math.nan  # no contact flag: free motion
    pair = Pair(force_noise_std=0.2, max_stiffness_error=0.2, outlier_threshold=5.0,
                reject_repeated_readings=True, lowpass_cutoff_hz=80.0)
    pair.run(f, p, v, contact)
    counters = pair.compiled.context.get_discrete_state(4).value()
    assert counters[5] >= 10  # rejected: spikes, the stale reading, bad samples


def test_creeps_fit_k_alone():
    """A creep p' = alpha - gamma p (b not identifiable: k alone), noise-free
    and noisy, then a press that identifies b."""
    for sigma, stated in ((0.0, 0.0), (0.15, 0.15)):
        rng = np.random.default_rng(7)
        pair = Pair(force_noise_std=stated, max_stiffness_error=0.02)
        gamma, n = 1.2, 80
        t = np.arange(n) * 1e-2
        d = 4e-3 * (1.0 - np.exp(-gamma * t))[:, None] * np.ones(3)
        p, v = PE + 5e-4 + d, gamma * (4e-3 - d)
        f = K * (p - PE) + 5.0 * v + sigma * rng.normal(size=(n, 3))
        pair.run(f, p, v)
        pair.run(*press(200, rng, sigma))


@pytest.mark.parametrize("settings", [
    {"lowpass_cutoff_hz": 50.0, "force_noise_std": 0.1},
    {"epsilon": 1e-9, "max_iterations": 3, "change_samples": 1},
    {"min_position_excitation": 0.0, "min_velocity_excitation": 0.0, "min_decorrelation": 0.0,
     "max_stiffness_error": 10.0},
    {"z0": [1e-3, -50.0], "delta1": 1e-4, "delta2": 0.9},
], ids=["lowpass", "few-iterations", "no-excitation-limits", "odd-prior"])
def test_the_regressors_lowpass_and_odd_parameters(settings):
    pair = Pair(**settings)
    pair.run(*press(250, np.random.default_rng(11), 0.05))


def all_state(context):
    return np.concatenate([context.get_discrete_state(i).value()
                           for i in range(context.num_discrete_state_groups())])


@pytest.mark.parametrize("group, entry, value, settings, error", [
    (5, 0, -1.0, {}, ZeroDivisionError),  # n = -1: the sample makes it 0
    (0, 2, 0.0, {}, ZeroDivisionError),  # k = 0 at the first contact sample
    (4, 0, 0.0, {"force_noise_std": 1e200}, OverflowError),  # noise_std ** 2
    (4, 0, 0.0, {"max_iterations": math.nan}, ValueError),  # int(nan), at the first BFGS fit
    (4, 0, 0.0, {"max_iterations": math.inf}, OverflowError),
], ids=["zero-samples", "zero-stiffness", "overflow", "nan-iterations", "inf-iterations"])
def test_where_python_raises_so_does_the_compiled_estimator(group, entry, value, settings,
                                                            error):
    """The same exception at the same sample, with the same message, and no
    state changed by that sample."""
    pair = Pair(**settings)
    f, p, v = press(100, np.random.default_rng(13), 0.0)
    errors = []
    for h in (pair.compiled, pair.python):
        x = h.context.get_discrete_state(group).value().copy()
        x[entry] = value
        h.context.SetDiscreteState(group, x)
        for n in range(len(f)):
            before = all_state(h.context)
            try:
                h.step(f[n], p[n], v[n])
            except error as raised:
                errors.append((n, type(raised), str(raised)))
                break
        assert same_bits(all_state(h.context), before)
    assert len(errors) == 2 and errors[0] == errors[1], errors


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{}"),
    ("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3}, "
                   "estimator: {force_noise_std: 0.15}}"),
    ("paper_sim1", "{sensor: {noise_std: [0.1, 0.1, 0.1], seed: 1, dropout_probability: 0.02, "
                   "spike_probability: 0.005, spike_magnitude: 1.0}, estimator: "
                   "{force_noise_std: 0.1, outlier_threshold: 0.6, "
                   "reject_repeated_readings: true}, simulation_duration: 2.0}"),
    ("paper_sim1", "{sensor: {noise_std: [0.1, 0.1, 0.1], seed: 1, lowpass_cutoff_hz: 500.0}, "
                   "estimator: {force_noise_std: 0.1, lowpass_cutoff_hz: 500.0}, "
                   "simulation_duration: 2.0}"),
], ids=["sim1", "sim1-noisy", "sim1-faults", "sim1-lowpass"])
def test_closed_loop_logs_equal_the_python_estimators(monkeypatch, name, text):
    """The reference loop (diagrams.implementations.python_references) with
    the Python estimator and with the compiled one: every logged signal
    identical, the estimator's outputs among them."""
    scenario = load_scenario(name, text)
    assert isinstance(scenario.estimator, BfgsCumulative)
    with python_references():
        _, python_logs, _ = simulate(scenario)
        monkeypatch.setitem(estimators.SYSTEMS, BfgsCumulative, lambda **kw:
                            compiled.BfgsImpedanceEstimator(mode="cumulative", **kw))
        _, cxx_logs, _ = simulate(scenario)
    assert set(cxx_logs) == set(python_logs)
    for key in python_logs:
        assert same_bits(cxx_logs[key], python_logs[key]), key
    assert np.all(python_logs["has_estimate"][-1] == 1.0)  # it fitted on every axis
