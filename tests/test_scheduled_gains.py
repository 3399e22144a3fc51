"""ScheduledGains alone (the per-axis schedule laid out on its port and
computed only when the estimate changes), and properties of the schedule it
applies (systems/gain_schedule.py) beyond tests/test_gain_schedule.py's:
the gains keep the exact sampled loop stable for random surfaces, before
and after an estimate, and the force zero's bandwidth bound."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from systems import gain_schedule as gs
from systems.scheduled_gains import ScheduledGains

M = 1.0
SETTINGS = settings(max_examples=40, deadline=None, derandomize=True)


class Recorder:
    """A per-axis schedule that records its calls: (k_p2, b_sem) = (k + axis, -b)."""

    def __init__(self):
        self.calls = []

    def __call__(self, k, b, has, axis):
        self.calls.append((k, b, has, axis))
        return k + axis, -b


def scheduled(gains_of, k, b, has):
    system = ScheduledGains(gains_of)
    context = system.CreateDefaultContext()
    for name, value in (("stiffness", k), ("damping", b), ("has_estimate", has)):
        system.GetInputPort(name).FixValue(context, value)
    return system, context


def test_each_axis_is_scheduled_on_its_own_estimate_and_laid_out_kp2_then_b_sem():
    schedule = Recorder()
    system, context = scheduled(schedule, [10.0, 20.0, 30.0], [1.0, 2.0, 3.0], [1.0, 0.0, 1.0])
    gains = system.GetOutputPort("gains").Eval(context)
    np.testing.assert_array_equal(gains, [10.0, 21.0, 32.0, -1.0, -2.0, -3.0])
    assert sorted(schedule.calls, key=lambda c: c[3]) == [
        (10.0, 1.0, 1.0, 0), (20.0, 2.0, 0.0, 1), (30.0, 3.0, 1.0, 2)]
    assert all(type(x) is float for call in schedule.calls for x in call[:3])


def test_the_gains_are_computed_once_per_estimate():
    """Cached on the inputs alone: a consumer evaluating every plant step
    (the time advancing, the estimate held) reuses them; a new estimate
    recomputes them."""
    schedule = Recorder()
    system, context = scheduled(schedule, [10.0, 20.0, 30.0], [1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    port = system.GetOutputPort("gains")
    for n in range(5):
        context.SetTime(n * 1e-4)
        port.Eval(context)
    assert len(schedule.calls) == 3
    system.GetInputPort("damping").FixValue(context, [1.0, 2.5, 3.0])
    np.testing.assert_array_equal(port.Eval(context)[3:], [-1.0, -2.5, -3.0])
    assert len(schedule.calls) == 6


def test_with_the_schedule_an_axis_without_an_estimate_gets_the_stiffest_surface_s_gains():
    T, k_max, zeta = 2e-4, 1e6, 1.0
    w = gs.default_bandwidth(T, zeta)

    def gains_of(k, b, has, axis):
        return gs.scheduled_gains(k, b, has > 0.5, k_max, M, T, zeta, w)

    system, context = scheduled(gains_of, [2e4, 2e4, 5e3], [10.0, 10.0, 0.0], [1.0, 0.0, 1.0])
    kp2, b_sem = np.split(system.GetOutputPort("gains").Eval(context), 2)
    w0 = math.sqrt(k_max / M)  # before an estimate: k_max at its own frequency, 1 + k_p2 = 1
    assert (kp2[1], b_sem[1]) == pytest.approx((0.0, 2.0 * zeta * w0 * M))
    # With an estimate the loop (L) gets stiffness M wb^2, wb the bandwidth
    # the force's zero at -k / b allows.
    for i, (k, b) in ((0, (2e4, 10.0)), (2, (5e3, 0.0))):
        wb = min(w, k / b) if b > 0 else w
        assert (1.0 + kp2[i]) * k == pytest.approx(M * wb ** 2)
        assert (1.0 + kp2[i]) * b + b_sem[i] == pytest.approx(2 * zeta * wb * M)


def spectral_radius(k, b, period, kp2, b_sem, mode, latency, implicit):
    return float(np.max(np.abs(gs.closed_loop_eigenvalues(k, b, M, period, kp2, b_sem,
                                                          mode, latency, implicit))))


LOOPS = [("force", 0, False, 2e-4), ("force", 1, False, 2e-4), ("speed", 0, False, 0.008),
         ("speed", 0, True, 0.008), ("speed", 1, False, 0.008), ("speed", 1, True, 0.008)]


@SETTINGS
@given(loop=st.sampled_from(LOOPS), log_k=st.floats(2.0, 6.0), b=st.floats(0.0, 20.0),
       zeta=st.floats(0.6, 1.5), ask=st.floats(0.2, 0.8))
def test_scheduled_gains_keep_the_exact_loop_stable_up_to_the_margin(loop, log_k, b, zeta,
                                                                     ask):
    """With an estimate (k, b), at any bandwidth a scenario may ask (at
    most 0.8 of the largest stable one), the exact discrete loop is stable
    on the surface estimated and on one up to 1 / STABILITY_MARGIN times
    stiffer."""
    mode, latency, implicit, period = loop
    k, k_max = 10.0 ** log_k, 1e7
    w = ask * gs.max_bandwidth(period, zeta, mode, latency, implicit)
    kp2, b_sem = gs.scheduled_gains(k, b, True, k_max, M, period, zeta, w, mode, latency,
                                    implicit)
    assert 1.0 + kp2 > 0.0 and b_sem >= 0.0
    for true_k in (k, 0.999 * k / gs.STABILITY_MARGIN):
        assert spectral_radius(true_k, b, period, kp2, b_sem, mode, latency, implicit) < 1.0


@SETTINGS
@given(loop=st.sampled_from(LOOPS), log_k=st.floats(1.0, 7.0), zeta=st.floats(0.6, 1.5))
def test_before_an_estimate_every_surface_up_to_the_stiffest_is_stable(loop, log_k, zeta):
    """The gains before an estimate (designed for max_stiffness) do not
    stiffen the loop (1 + k_p2 <= 1), damp at most 2 zeta sqrt(M k_max), and
    keep the exact loop stable on any undamped surface up to max_stiffness
    (the impact on an unknown surface is safe)."""
    mode, latency, implicit, period = loop
    k_max = 1e7
    w = gs.default_bandwidth(period, zeta, mode, latency, implicit)
    kp2, b_sem = gs.scheduled_gains(math.nan, math.nan, False, k_max, M, period, zeta, w,
                                    mode, latency, implicit)
    assert 1.0 + kp2 <= 1.0 + 1e-12
    assert b_sem <= 2 * zeta * math.sqrt(M * k_max) * (1 + 1e-12)
    k = min(10.0 ** log_k, k_max)
    assert spectral_radius(k, 0.0, period, kp2, b_sem, mode, latency, implicit) < 1.0


@pytest.mark.parametrize("ratio, overshoots", [(0.5, False), (0.95, False), (1.2, True),
                                               (2.0, True)])
def test_force_bandwidth_is_where_the_contact_force_starts_to_overshoot(ratio, overshoots):
    """A critically damped loop (double pole at -w) stepping the
    penetration x to x_f: the force k x + b x' overshoots k x_f iff
    w > k / b; force_bandwidth caps w there."""
    k, b = 2e4, 10.0
    w = ratio * k / b
    t = np.linspace(0.0, 30.0 / w, 300001)
    x = 1.0 - np.exp(-w * t) * (1.0 + w * t)  # x_f = 1
    xdot = w * w * t * np.exp(-w * t)
    force = k * x + b * xdot
    assert (force.max() > k * (1.0 + 1e-6)) == overshoots
    assert gs.force_bandwidth(w, k, b) == (k / b if overshoots else w)
    assert gs.force_bandwidth(w, k, 0.0) == w  # no damping: no zero


CONJUGATE_PAIR = st.tuples(st.floats(0.0, 1.5), st.floats(0.0, math.pi)).map(
    lambda p: [p[0] * complex(math.cos(p[1]), math.sin(p[1])),
               p[0] * complex(math.cos(p[1]), -math.sin(p[1]))])
REAL_PAIR = st.lists(st.floats(-1.5, 1.5), min_size=2, max_size=2)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(pair=st.one_of(CONJUGATE_PAIR, REAL_PAIR),
       extra=st.lists(st.floats(-1.5, 1.5), max_size=1), scale=st.floats(0.1, 10.0))
def test_jury_test_agrees_with_the_roots(pair, extra, scale):
    """Polynomials of degree 2 and 3 built from their roots: jury_stable
    iff every root is strictly inside the unit circle."""
    roots = list(pair) + extra
    moduli = np.abs(roots)
    if np.any(np.abs(moduli - 1.0) < 1e-6):
        return  # on the circle: either answer is rounding
    coefficients = scale * np.real(np.poly(roots))
    assert gs.jury_stable(coefficients) == bool(np.all(moduli < 1.0))


def meets_the_conditions(k, b, mass, period, kp2, b_sem, mode, latency, implicit=False):
    """limit_gains's contract: 1 + k_p2 > 0 and the conditions hold with the
    stiffness term 1 / margin larger."""
    a, c_x, c_i = gs.loop_terms(k, b, mass, period, kp2, b_sem, implicit)
    return 1.0 + kp2 > 0.0 and gs.jury_stable(gs.characteristic_polynomial(
        a / gs.STABILITY_MARGIN, c_x, c_i, latency, mode))


@pytest.mark.parametrize("mode, latency, period, feasible", [
    ("force", 0, 2e-4, (7000.0, 2400.0)), ("speed", 1, 0.008, (0.3, 72.0))])
def test_limited_gains_meet_their_conditions_on_a_damped_surface(mode, latency, period,
                                                                feasible):
    """Asked twice the largest stable bandwidth on a slightly damped
    surface, where gains meeting the conditions exist (`feasible`: 1 + k_p2
    and b_sem that meet them), limit_gains returns such gains: the damping
    term at margin times the latency's damping bound and the largest
    1 + k_p2 that holds there."""
    k, b, zeta = 1e4, 1.0, 1.0
    assert meets_the_conditions(k, b, M, period, feasible[0] - 1.0, feasible[1], mode, latency)
    w = 2.0 * gs.max_bandwidth(period, zeta, mode, latency)
    kp2, b_sem = gs.limit_gains(k, b, M, period, *gs.design_gains(k, b, M, w, zeta), mode,
                                latency)
    assert meets_the_conditions(k, b, M, period, kp2, b_sem, mode, latency)
    bound = gs.STABILITY_MARGIN * gs.DAMPING_BOUND[latency]
    assert gs.loop_terms(k, b, M, period, kp2, b_sem)[1] == pytest.approx(bound)
    larger = 1.001 * (1.0 + kp2)
    assert not meets_the_conditions(k, b, M, period, larger - 1.0,
                                    bound * M / period - larger * b, mode, latency)


def bisected_at_the_designed_damping(k, b, mass, period, kp2, b_sem, mode, latency, implicit,
                                     margin=gs.STABILITY_MARGIN):
    """limit_gains's first step alone, as a reference: b_sem reduced once to
    c_x <= margin 2, then 1 + k_p2 bisected at that b_sem."""
    T, M = float(period), float(mass)
    implicit = implicit and mode == "speed"
    a, c_x, c_i = gs.loop_terms(k, b, M, T, kp2, b_sem, implicit)
    if not implicit and c_x > margin * 2.0:
        b_sem = max(0.0, margin * 2.0 * M / T - (1.0 + kp2) * b)

    def polynomial(one_plus_kp2):
        a, c_x, c_i = gs.loop_terms(k, b, M, T, one_plus_kp2 - 1.0, b_sem, implicit)
        return gs.characteristic_polynomial(a / margin, c_x, c_i, latency, mode)

    if not gs.jury_stable(polynomial(1.0 + kp2)):
        kp2 = gs._largest_stable(polynomial, 1.0 + kp2) - 1.0
    return kp2, b_sem


# The sampled loops a scenario schedules (diagrams.scenario.schedule_model):
# the point mass at period 0 and > 0, the UR10's speed mode with either damping.
SCENARIO_LOOPS = [("force", 0, False), ("force", 1, False), ("speed", 1, False),
                  ("speed", 1, True)]


@settings(max_examples=400, deadline=None, derandomize=True)
@given(loop=st.sampled_from(SCENARIO_LOOPS), log_period=st.floats(-6.0, 0.0),
       log_mass=st.floats(-2.0, 4.0), zeta=st.floats(0.1, 10.0),
       log_k=st.floats(-2.0, 9.0), b=st.one_of(st.just(0.0), st.floats(1e-3, 1e5)),
       ask=st.one_of(st.floats(1e-3, 0.8), st.floats(0.8, 4.0)))
def test_limited_gains_that_met_the_conditions_at_the_designed_damping_are_kept(
        loop, log_period, log_mass, zeta, log_k, b, ask):
    """Over the schema's range (a target bandwidth up to 0.8 of the largest
    stable one, at least 1e-3 of it so that the loop's terms stay above the
    Jury test's rounding; any surface) and beyond it (asked up to 4 times
    the largest): where 1 + k_p2 bisected at the designed b_sem meets the
    conditions, limit_gains returns exactly those gains; it meets them
    everywhere."""
    mode, latency, implicit = loop
    period, mass, k = 10.0 ** log_period, 10.0 ** log_mass, 10.0 ** log_k
    w = ask * gs.max_bandwidth(period, zeta, mode, latency, implicit)
    designed = gs.design_gains(k, b, mass, w, zeta)
    kept = bisected_at_the_designed_damping(k, b, mass, period, *designed, mode, latency,
                                            implicit)
    limited = gs.limit_gains(k, b, mass, period, *designed, mode, latency, implicit)
    if meets_the_conditions(k, b, mass, period, *kept, mode, latency, implicit):
        assert limited == kept
    assert meets_the_conditions(k, b, mass, period, *limited, mode, latency, implicit)


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="latency"):
        gs.characteristic_polynomial(0.1, 0.1, latency=2)
    with pytest.raises(ValueError, match="mode"):
        gs.characteristic_polynomial(0.1, 0.1, mode="torque")
    with pytest.raises(ValueError, match="mode"):
        gs.closed_loop_matrix(1e3, 0.0, M, 1e-3, 0.0, 1.0, mode="torque")
    with pytest.raises(ValueError, match="degree"):
        gs.jury_stable([1.0, 0.5])
