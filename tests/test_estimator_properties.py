"""Property tests of the estimators' update (Hypothesis): any finite sample
sequence keeps the state finite and the inverse Hessian (or covariance)
symmetric positive definite, and a non-finite sample changes nothing but the
rejected-sample counter."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagrams import scenario as sc
from diagrams.estimators import make_estimator
from estimator_harness import state_is_healthy

FINITE = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False, allow_infinity=False)
SMALL = st.floats(min_value=-0.1, max_value=0.1, allow_nan=False, allow_infinity=False)
SAMPLE = st.tuples(st.lists(FINITE, min_size=3, max_size=3),   # force
                   st.lists(SMALL, min_size=3, max_size=3),    # position
                   st.lists(FINITE, min_size=3, max_size=3),   # velocity
                   st.booleans())                               # contact flag
# derandomize: the same examples every run, so CI never meets a new one by
# chance (raise max_examples locally to search harder).
SETTINGS = settings(max_examples=60, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


VARIANTS = {("bfgs", "windowed"): sc.BfgsWindowed, ("bfgs", "cumulative"): sc.BfgsCumulative,
            ("bfgs", "paper_literal"): sc.BfgsPaperLiteral, ("rls", "windowed"): sc.Rls,
            ("ekf", "windowed"): sc.Ekf, ("hunt_crossley", "windowed"): sc.HuntCrossley,
            ("naive", "windowed"): sc.Naive}


def make(kind, mode="windowed", **options):
    config = VARIANTS[kind, mode](period=1e-3, **options)
    est = make_estimator(config, 0.0, threshold=1.0)  # (beta for the scale-aware EKF)
    context = est.CreateDefaultContext()
    est.GetInputPort("desired_force").FixValue(context, np.array([10.0, 20.0, 50.0]))
    return est, context


def step(est, context, force, p, v, contact):
    est.GetInputPort("measured_force").FixValue(context, np.asarray(force, float))
    est.GetInputPort("contact").FixValue(context, [1.0 if contact else 0.0])
    est.GetInputPort("measured_state").FixValue(context, np.concatenate([p, v]))
    context.SetDiscreteState(est.EvalUniquePeriodicDiscreteUpdate(context))


def state(context):
    return [context.get_discrete_state(i).value().copy()
            for i in range(context.num_discrete_state_groups())]


def assert_healthy(est, context):
    assert state_is_healthy(state(context))
    assert np.all(est.GetOutputPort("stiffness").Eval(context) > 0)
    assert np.all(np.isfinite(est.GetOutputPort("virtual_desired_position").Eval(context)))


BFGS_VARIANTS = [("windowed", {}), ("paper_literal", {}),
                 ("windowed", {"anchor": "mean", "reject_repeated_readings": True})]


@SETTINGS
@given(st.lists(SAMPLE, min_size=1, max_size=40), st.sampled_from(BFGS_VARIANTS))
def test_bfgs_state_stays_finite_and_inverse_hessian_spd(samples, variant):
    est, context = make("bfgs", variant[0], **variant[1])
    for force, p, v, contact in samples:
        step(est, context, force, p, v, contact)
        assert_healthy(est, context)
        for h11, h12, h22 in context.get_discrete_state(est._inverse_hessian).value().reshape(3, 3):
            assert h11 > 0 and h11 * h22 - h12 * h12 > 0  # symmetric positive definite


@SETTINGS
@given(st.lists(SAMPLE, min_size=1, max_size=40), st.sampled_from(["rls", "ekf", "naive"]))
def test_peer_state_stays_finite(samples, kind):
    est, context = make(kind)
    for force, p, v, contact in samples:
        step(est, context, force, p, v, contact)
        assert_healthy(est, context)
        if hasattr(est, "covariances"):
            for P in est.covariances(context):
                assert np.allclose(P, P.T)
                assert np.all(np.linalg.eigvalsh(P) > 0)


@SETTINGS
@given(st.lists(SAMPLE, min_size=0, max_size=20), st.integers(0, 8),
       st.sampled_from([math.nan, math.inf, -math.inf]),
       st.sampled_from(["bfgs", "rls", "ekf", "naive", "hunt_crossley"]))
def test_a_non_finite_sample_changes_nothing_but_a_counter(samples, where, bad, kind):
    est, context = make(kind)
    for force, p, v, contact in samples:
        step(est, context, force, p, v, contact)
    before = state(context)
    force, p, v = [5.0, 5.0, 5.0], [0.01, 0.01, 0.01], [0.0, 0.0, 0.0]
    values = force + p + v
    values[where] = bad
    step(est, context, values[:3], values[3:6], values[6:], True)
    after = state(context)
    changed = [i for i, (a, b) in enumerate(zip(before, after))
               if not np.array_equal(a, b, equal_nan=True)]
    assert len(changed) <= 1
    for i in changed:  # the counters group: exactly one entry, up by one
        diff = np.flatnonzero(after[i] != before[i])
        assert len(diff) == 1 and after[i][diff[0]] == before[i][diff[0]] + 1
