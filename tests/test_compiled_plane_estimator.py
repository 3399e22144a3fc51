"""The compiled plane estimator (systems.compiled.PlaneImpedanceEstimator)
against the Python PlaneImpedanceEstimator it mirrors, both stepped on the
same samples (scripted presses and slides, and the samples of a recorded
closed-loop run), every state group and output compared after every sample;
and the closed loop on the tilted plane with one and with the other.

Until the geometric normal is accepted everything published and every state
entry is the same to the bit but the plane fit's normal, alpha and beta,
which numpy's pseudo-inverse (an SVD in LAPACK) moves: the compiled one is
Eigen's, the same to rounding (systems/_native/plane_impedance_estimator.h).
From then on the fits are made along a normal the two hold to rounding, so
that all that follows from it agrees to rounding, relative to each
quantity's size: RTOL for the estimate, the plane's moments and the
normal, STD_RTOL for the standard errors, which are differences of
nearly equal sums (residual variances) and lose the digits their
cancellation takes; on noise-free samples the residuals are rounding
itself, and two roundings agree only to their order: NOISE_FREE_STD_RTOL,
and the normal's standard error, a square root of such a residual, to
NORMAL_STD_ATOL (a millionth of max_normal_std's 0.2 degrees)."""

import math

import numpy as np
import pytest

from diagrams.implementations import python_references
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from estimator_harness import EstimatorHarness
from systems import compiled
import systems.plane_impedance_estimator as plane
from test_compiled_hybrid_controller import periodic_update, same_bits

OUTPUTS = ("estimate", "estimate_started", "stiffness", "damping", "surface_position",
           "virtual_desired_position", "has_estimate", "stiffness_std", "damping_std",
           "surface_position_std", "estimate_std", "surface_normal", "surface_normal_std",
           "has_surface_normal", "estimate_position", "has_held_plane")
# The plane group's entries the pseudo-inverse moves before the normal is accepted.
PLANE_FIT = np.r_[plane._ALPHA, plane._BETA, np.arange(plane._FIT.start, plane._FIT.stop)]
RTOL = 1e-9
STD_RTOL = 1e-5
NOISE_FREE_STD_RTOL = 1e-2
NORMAL_STD_ATOL = 3.5e-9
# The standard errors' entries in the estimate (k_std, b_std, p_e_std).
ESTIMATE_STD = np.arange(15, 24)
K = 1e4


class Pair:
    """The estimator twice, compiled and Python, stepped together."""

    def __init__(self, std_rtol=STD_RTOL, std_atol=0.0, **kwargs):
        self.std_rtol, self.std_atol = std_rtol, std_atol
        self.compiled = EstimatorHarness(compiled.PlaneImpedanceEstimator, **kwargs)
        self.python = EstimatorHarness(plane.PlaneImpedanceEstimator, **kwargs)
        self.accepted = None  # the first sample with the geometric normal
        self.samples = 0

    def step(self, f, p, v, contact=1.0):
        for h in (self.compiled, self.python):
            h.step(f, p, v, contact)
        if self.accepted is None and self.python.out("has_surface_normal")[0] == 1.0:
            self.accepted = self.samples
        self.samples += 1
        self.compare()

    def run(self, f, p, v, contact=None):
        for n in range(len(f)):
            self.step(f[n], p[n], v[n], 1.0 if contact is None else contact[n])

    def compare(self):
        a, b = self.compiled.context, self.python.context
        if self.accepted is None:  # to the bit, but the plane fit's normal, alpha and beta
            for i in range(a.num_discrete_state_groups()):
                x, y = a.get_discrete_state(i).value(), b.get_discrete_state(i).value()
                if i == 7:
                    x, y = np.delete(x, PLANE_FIT), np.delete(y, PLANE_FIT)
                assert same_bits(x, y), (self.samples, i)
            for name in OUTPUTS:
                assert same_bits(self.compiled.out(name), self.python.out(name)), name
            return
        for i in range(a.num_discrete_state_groups()):
            x, y = a.get_discrete_state(i).value(), b.get_discrete_state(i).value()
            if i == 4:  # the counters: the same fits, iterations and restarts
                assert same_bits(x, y), (self.samples, x, y)
                continue
            std = np.zeros(len(y), bool)
            if i == 0:
                std[ESTIMATE_STD] = True
            if i == 7:
                std[plane._NORMAL_STD] = std[plane._HELD_OFFSET_STD] = True
                std[plane._RESIDUAL_VARIANCE] = std[plane._TEST_SUM] = True
            assert_close(x[~std], y[~std], RTOL, (self.samples, i))
            assert_close(x[std], y[std], self.std_rtol, (self.samples, i),
                         self.std_atol if i == 7 else 0.0)


def assert_close(x, y, rtol, where, atol=0.0):
    """x within rtol of y relative to y's largest entry, and atol (NaN where
    y has NaN, the same infinities)."""
    assert np.array_equal(np.isnan(x), np.isnan(y)), where
    finite = np.isfinite(y)
    assert np.array_equal(x[~finite & ~np.isnan(y)], y[~finite & ~np.isnan(y)]), where
    if finite.any():
        scale = np.max(np.abs(y[finite]))
        error = np.max(np.abs(x[finite] - y[finite]))
        assert error <= rtol * scale + atol, (where, error, scale)


def test_same_ports_parameters_state_and_events():
    settings = {"initial_normal": (0.1, 0.0, 2.0), "force_noise_std": 0.1,
                "lowpass_cutoff_hz": 30.0, "forgetting_time": 0.05, "force_bias_std": 0.02,
                "hold_plane": True, "change_test": True, "hold_normal_std": 0.01,
                "change_samples": 7, "offset": 1e-4}
    python = plane.PlaneImpedanceEstimator(2e-4, [500.0, 3.0], **settings)
    cxx = compiled.PlaneImpedanceEstimator(2e-4, [500.0, 3.0], **settings)
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert pc.num_numeric_parameter_groups() == cc.num_numeric_parameter_groups() == 1
    assert same_bits(pc.get_numeric_parameter(0).value(), cc.get_numeric_parameter(0).value())
    assert pc.num_discrete_state_groups() == cc.num_discrete_state_groups() == 8
    for i in range(8):
        assert same_bits(pc.get_discrete_state(i).value(), cc.get_discrete_state(i).value()), i
    assert periodic_update(python) == periodic_update(cxx) == (2e-4, 1e-4)
    for name in ("period", "forgetting", "impact_samples", "hold_normal_std",
                 "force_bias_std", "min_slide", "hold_plane", "change_test"):
        assert getattr(cxx, name) == getattr(python, name), name
    assert cxx.min_stiffness == python.MIN_STIFFNESS


def test_bad_arguments_are_refused_as_by_the_python_estimator():
    for settings, match in (({"forgetting_time": -1.0}, "forgetting_time"),
                            ({"change_test": True}, "change_test"),
                            ({"initial_normal": (0.0, 0.0, 0.0)}, "initial_normal"),
                            ({"min_slide": 0.0}, "min_slide")):
        with pytest.raises(ValueError, match=match):
            compiled.PlaneImpedanceEstimator(1e-3, [1000.0, 0.0], **settings)


def press_and_slide(rng, normal, sigma, k=K, b=10.0, mu=0.3, press=300, slide=600,
                    speed=0.01, step_at=None, ratio=3.0):
    """Samples of a press along -normal ringing to 1 mm, then a slide along a
    tangent at `speed` with friction mu (the reading F = -F_n n + mu F_n t);
    with step_at the slide's k changes by `ratio` there. Noise sigma on F."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    t = np.cross(n, [0.0, 1.0, 0.0])
    t /= np.linalg.norm(t)
    f, p, v = [], [], []
    for i in range(press):
        s, tau, w = 1e-3 * i, 0.03, 100.0
        d = 1e-3 * (1.0 - math.exp(-s / tau) * math.cos(w * s))
        dv = 1e-3 * math.exp(-s / tau) * (math.cos(w * s) / tau + w * math.sin(w * s))
        fn = k * d + b * dv
        f.append(-fn * n), p.append(-d * n), v.append(-dv * n)
    x = 0.0
    for i in range(slide):
        x += speed * 1e-3
        kk = k * ratio if step_at is not None and i >= step_at else k
        d = 10.0 / kk
        fn = kk * d
        f.append(-fn * n + mu * fn * t), p.append(-d * n + x * t), v.append(speed * t)
    f = np.array(f) + sigma * rng.normal(size=(len(f), 3))
    return f, np.array(p), np.array(v)


@pytest.mark.parametrize("normal, sigma, settings", [
    ((0.0, 0.0, 1.0), 0.0, {}),
    ((0.26, -0.1, 0.96), 0.05, {"force_noise_std": 0.05, "max_normal_std": 0.05}),
    ((0.26, 0.0, 0.96), 0.05, {"force_noise_std": 0.05, "max_normal_std": 0.05,
                                "force_bias_std": 0.02, "lowpass_cutoff_hz": 80.0}),
    ((0.1, 0.2, 0.97), 0.05, {"force_noise_std": 0.05, "max_normal_std": 0.05,
                               "forgetting_time": 0.1}),
], ids=["flat", "tilted-noisy", "bias-lowpass", "forgetting"])
def test_presses_and_slides(normal, sigma, settings):
    pair = Pair(*((STD_RTOL,) if sigma > 0 else (NOISE_FREE_STD_RTOL, NORMAL_STD_ATOL)), **settings)
    pair.run(*press_and_slide(np.random.default_rng(3), normal, sigma))
    assert pair.accepted is not None  # the geometric normal, compared beyond it


@pytest.mark.parametrize("settings", [
    {"forgetting_time": 0.02},
    {"change_test": True},
], ids=["forgetting", "change-test"])
def test_the_held_plane_over_a_step_in_k(settings):
    """The held fit (hold_plane) and, with the change test, its restart at a
    stiffer patch; a lost contact and samples that are not finite."""
    pair = Pair(hold_plane=True, force_noise_std=0.01, max_normal_std=math.radians(1.0),
                **settings)
    f, p, v = press_and_slide(np.random.default_rng(5), (0.17, 0.0, 0.98), 0.01, slide=900,
                              step_at=500)
    contact = np.ones(len(f))
    contact[350:360] = 0.0
    f[370, 1] = math.nan
    pair.run(f, p, v, contact)
    assert pair.python.out("has_held_plane")[0] == 1.0
    if settings.get("change_test"):
        assert pair.python.context.get_discrete_state(4).value()[7] >= 1  # a restart


@pytest.fixture(scope="module")
def tilted_plane_run():
    """The reference loop's run of the tilted plane, cut to 1.5 s (the
    press, the slide's start and the geometric normal's acceptance), and
    the same run with the compiled estimator."""
    scenario = load_scenario("point_mass_tilted_plane", "{simulation_duration: 1.5}")
    with python_references():
        _, python_logs, _ = simulate(scenario)
    _, compiled_logs, _ = simulate(scenario)
    return python_logs, compiled_logs


def test_the_samples_of_a_recorded_run(tilted_plane_run):
    """The estimator's ports fixed from the recorded run's log, sample by
    sample."""
    logs, _ = tilted_plane_run
    f, x = logs["measured_force"], logs["state"]
    contact = (np.linalg.norm(f, axis=1) > 0).astype(float)
    pair = Pair(NOISE_FREE_STD_RTOL, NORMAL_STD_ATOL)
    pair.run(f, x[:, :3], x[:, 3:], contact)
    assert pair.accepted is not None


def test_the_closed_loop_logs_the_reference_loops_until_the_normal_is_accepted(
        tilted_plane_run):
    """The tilted plane's loop with the compiled estimator (the default) and
    the Python one: every logged signal the same to the bit until the
    geometric normal is accepted, then within rounding: RTOL of each
    signal's size (STD_RTOL for the standard errors, the normal's among
    them, and the normal's angle to the truth, which measure rounding in
    this noise-free run)."""
    python_logs, compiled_logs = tilted_plane_run
    assert set(compiled_logs) == set(python_logs)
    accepted = int(np.argmax(python_logs["has_surface_normal"][:, 0] > 0.5))
    assert 0 < accepted
    assert same_bits(compiled_logs["has_surface_normal"], python_logs["has_surface_normal"])
    for key, y in python_logs.items():
        x = compiled_logs[key]
        assert same_bits(x[:accepted], y[:accepted]), key
        rtol = STD_RTOL if key.endswith(("_std", "normal_error_deg")) else RTOL
        assert_close(np.asarray(x, float), np.asarray(y, float), rtol, key)
