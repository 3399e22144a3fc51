"""The gain schedule: gains, sampled-data stability conditions, impact bound,
and the scheduled controller in the closed loop."""

import math

import numpy as np
import pytest

from campaigns.studies.gain_schedule import contact_loop_matrix
from diagrams.run import build_station, run, simulate
from diagrams.controllers import approach_speed, guarded_approach_speeds
from diagrams.scenario import ScenarioError, load_scenario
from diagrams.ur10_station import StiffnessLimitError
from systems import gain_schedule as gs

M, T = 1.0, 2e-4


def spectral_radius(*args, **kw):
    return float(np.max(np.abs(gs.closed_loop_eigenvalues(*args, **kw))))


@pytest.mark.parametrize("k", [1e2, 1e4, 1e6])
def test_design_places_the_continuous_loop_at_w_and_zeta(k):
    w, zeta, b = 1500.0, 0.8, 5.0
    kp2, b_sem = gs.design_gains(k, b, M, w, zeta)
    assert 1.0 + kp2 == pytest.approx(M * w ** 2 / k)
    stiffness, damping = (1.0 + kp2) * k, (1.0 + kp2) * b + b_sem
    if b_sem > 0:  # M s^2 + damping s + stiffness = M (s^2 + 2 zeta w s + w^2)
        assert damping == pytest.approx(2 * zeta * w * M)
    assert stiffness == pytest.approx(M * w ** 2)


def test_stiff_surface_gets_a_force_gain_below_one():
    kp2, b_sem = gs.design_gains(1e7, 0.0, M, 1000.0, 1.0)
    assert -1.0 < kp2 < 0.0 and b_sem == pytest.approx(2000.0)


def test_drake_linearize_agrees_with_the_closed_loop_eigenvalues():
    k, b, pe, fd = 2e4, 10.0, 0.01, 20.0
    kp2, b_sem = gs.design_gains(k, b, M, 2000.0, 1.0)
    A = contact_loop_matrix(k, b, M, T, kp2, b_sem, fd, pe, tolerance=1e-9)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(A)),
                               np.sort_complex(gs.closed_loop_eigenvalues(k, b, M, T, kp2,
                                                                          b_sem)),
                               atol=1e-9)


@pytest.mark.parametrize("mode, latency, implicit", [
    ("force", 0, False), ("force", 1, False), ("speed", 0, False), ("speed", 0, True),
    ("speed", 1, False), ("speed", 1, True)])
@pytest.mark.parametrize("zeta", [0.7, 1.0, 1.5])
def test_max_bandwidth_is_where_the_exact_loop_turns_unstable(mode, latency, implicit, zeta):
    """Inside the unit circle at 0.9 of max_bandwidth, outside at 1.2 of it,
    for surfaces from 1e2 to 1e6 N/m (the force mode's conditions are the
    small-step reading of its exact zero-order hold)."""
    w_max = gs.max_bandwidth(T, zeta, mode, latency, implicit)
    for k in (1e2, 1e4, 1e6):
        for factor, stable in ((0.9, True), (1.2, False)):
            kp2, b_sem = gs.design_gains(k, 0.0, M, factor * w_max, zeta)
            rho = spectral_radius(k, 0.0, M, T, kp2, b_sem, mode, latency, implicit)
            assert (rho < 1.0) == stable, (k, factor, rho)


def test_closed_form_conditions():
    # force, latency 0: stable iff c_x < 2 and a < 2 c_x
    for a, c, stable in ((0.5, 1.0, True), (2.5, 1.0, False), (0.5, 2.1, False),
                         (1.9, 1.0, True)):
        assert gs.jury_stable(gs.characteristic_polynomial(a, c, 0.0, 0, "force")) == stable
    # speed, implicit, latency 1, no explicit damping: stable iff a < c_i
    for a, ci in ((0.5, 0.6), (0.7, 0.6), (3.0, 3.5), (3.6, 3.5)):
        assert gs.jury_stable(gs.characteristic_polynomial(a, 0.0, ci, 1, "speed")) == (a < ci)
    # speed, latency 0: stable iff c_x < 2 + c_i and a + 2 c_x < 4 + 2 c_i
    for a, cx, ci in ((1.0, 1.0, 0.0), (2.5, 1.0, 0.0), (5.0, 0.5, 1.0), (6.5, 0.5, 1.0)):
        p = gs.characteristic_polynomial(a, cx, ci, 0, "speed")
        assert gs.jury_stable(p) == (cx < 2 + ci and a + 2 * cx < 4 + 2 * ci)


def test_jury_agrees_with_the_exact_speed_mode_eigenvalues():
    """The speed mode's polynomials are exact: Jury's test and the
    eigenvalues of closed_loop_matrix agree on random loops."""
    rng = np.random.default_rng(3)
    T_speed, M_speed = 0.01, 10.0
    for _ in range(400):
        k, b = 10 ** rng.uniform(2, 5), rng.uniform(0, 50)
        kp2, b_sem = rng.uniform(-0.99, 20), rng.uniform(0, 5e3)
        for latency in (0, 1):
            for implicit in (False, True):
                terms = gs.loop_terms(k, b, M_speed, T_speed, kp2, b_sem, implicit)
                rho = spectral_radius(k, b, M_speed, T_speed, kp2, b_sem, "speed", latency,
                                      implicit)
                if abs(rho - 1.0) > 1e-6:
                    assert gs.jury_stable(gs.characteristic_polynomial(
                        *terms, latency, "speed")) == (rho < 1.0)


def test_limited_gains_stay_stable_for_a_stiffer_surface_than_designed_for():
    k = 1e4
    for mode, latency, implicit, period in (("force", 0, False, T), ("speed", 1, True, 0.01)):
        w = 3.0 * gs.max_bandwidth(period, 1.0, mode, latency, implicit)  # asked too much
        kp2, b_sem = gs.design_gains(k, 0.0, M, w, 1.0)
        assert spectral_radius(k, 0.0, M, period, kp2, b_sem, mode, latency, implicit) > 1
        kp2, b_sem = gs.limit_gains(k, 0.0, M, period, kp2, b_sem, mode, latency, implicit)
        for true_k in (k, k / gs.STABILITY_MARGIN * 0.999):
            assert spectral_radius(true_k, 0.0, M, period, kp2, b_sem, mode, latency,
                                   implicit) < 1.0


def test_scheduled_gains_before_and_after_an_estimate():
    w, k_max = gs.default_bandwidth(T, 1.0), 1e6
    assert w == pytest.approx(0.5 / T)
    before = gs.scheduled_gains(1000.0, 0.0, False, k_max, M, T, 1.0, w)
    w0 = math.sqrt(k_max / M)  # the stiffest surface at its own frequency
    assert before == pytest.approx((0.0, 2.0 * w0 * M))
    after = gs.scheduled_gains(2e4, 10.0, True, k_max, M, T, 1.0, w)
    wb = min(w, 2e4 / 10.0)  # the force's zero at -k / b
    assert after == pytest.approx(gs.design_gains(2e4, 10.0, M, wb, 1.0))
    # An estimate stiffer than allowed is taken as max_expected_stiffness.
    assert gs.scheduled_gains(1e9, 0.0, True, k_max, M, T, 1.0, w) == pytest.approx(
        gs.design_gains(k_max, 0.0, M, w, 1.0))
    # Not finite: as before an estimate.
    assert gs.scheduled_gains(math.nan, 0.0, True, k_max, M, T, 1.0, w) == before


@pytest.mark.parametrize("zeta", [0.6, 1.0, 2.0])
def test_braking_time_is_the_travel_per_unit_speed(zeta):
    w = 800.0
    lam = np.roots([1.0, 2 * zeta * w, w * w])
    t = np.linspace(0, 20 / w, 200001)
    if zeta == 1.0:
        x = t * np.exp(-w * t)
    elif zeta < 1.0:
        wd = w * math.sqrt(1 - zeta ** 2)
        x = np.exp(-zeta * w * t) * np.sin(wd * t) / wd
    else:
        x = (np.exp(lam[1] * t) - np.exp(lam[0] * t)) / (lam[1] - lam[0])
    assert gs.braking_time(w, zeta) == pytest.approx(float(np.max(x.real)), rel=1e-6)


def test_guarded_speed_meets_the_impact_bound():
    v = gs.guarded_approach_speed(50.0, 5.0, 2e5, T, 0.0, 0.1, braking=1e-4)
    assert gs.impact_force_bound(5.0, 2e5, v, T, 0.0, 1e-4) == pytest.approx(45.0)
    assert gs.guarded_approach_speed(5.0, 5.0, 2e5, T) == 0.0


@pytest.mark.parametrize("text, field", [
    ("{controller: {gain_schedule: fancy}}", "controller.gain_schedule"),
    ("{controller: {damping_ratio: 0.0}}", "controller.damping_ratio"),
    ("{controller: {target_bandwidth: 1.0e5}}", "controller.target_bandwidth"),
    ("{controller: {max_expected_stiffness: -1.0}}", "controller.max_expected_stiffness"),
    ("{controller: {gain_schedule: estimate, max_expected_stiffness: 1.0e4}}",
     "controller.max_expected_stiffness"),
    ("{controller: {guarded_approach_margin: 1.0}}", "controller.guarded_approach_margin"),
    ("{controller: {guarded_approach: true, desired_force: [5.0, 20.0, 50.0]}}",
     "controller.guarded_approach_margin"),
    ("{controller: {guarded_approach: true, max_expected_stiffness: 1.0e8}, "
     "environment: {stiffness: [1.0e4, 1.0e4, 1.0e4]}}", None),
])
def test_bad_schedule_settings_are_refused_in_one_line(text, field):
    if field is None:
        load_scenario("paper_sim1", text)  # slow, but allowed
        return
    with pytest.raises(ScenarioError) as e:
        load_scenario("paper_sim1", text)
    assert str(e.value).startswith(field + ":") and "\n" not in str(e.value)


def test_guarded_approach_on_the_ur10_limits_its_approach_speed():
    plain = load_scenario("ur10_aluminium_plate")
    assert approach_speed(plain) == plain.task.approach_speed
    guarded = load_scenario("ur10_aluminium_plate", "{controller: {guarded_approach: true}}")
    limit = guarded_approach_speeds(guarded)[2]
    assert 0 < limit < guarded.task.approach_speed and approach_speed(guarded) == limit
    # The arm approaches at it (the tool's speed along the task z in free motion).
    short = load_scenario("ur10_aluminium_plate", "{controller: {guarded_approach: true}, "
                          "simulation_duration: 0.1}")
    _, logs, _ = simulate(short)
    np.testing.assert_allclose(logs["state"][2:, 5], limit, rtol=0.02)


def run_point_mass(text):
    scenario = load_scenario("paper_sim1", text)
    _, logs, _ = simulate(scenario)
    fd = np.asarray(scenario.controller.desired_force)
    reading = logs["measured_force"]
    touching = reading != 0.0
    first = int(np.argmax(touching.any(axis=1)))
    losses = np.count_nonzero(touching[first:-1] & ~touching[first + 1:], axis=0)
    f = logs["true_force"]
    return fd, f, losses, logs


@pytest.mark.parametrize("text", [
    # stiff: sim 1 at 2e5 N/m (the paper's gains bounce here)
    "{simulation_duration: 1.1, controller: {gain_schedule: estimate}, "
    "environment: {stiffness: [2.0e5, 2.0e5, 2.0e5]}}",
    # soft: 2000 N/m, F_d = 5 N, beta = 1 N, stiffest expected 1e4 N/m
    "{simulation_duration: 1.2, controller: {gain_schedule: estimate, "
    "desired_force: [5.0, 5.0, 5.0], max_expected_stiffness: 1.0e4}, "
    "sensor: {threshold: 1.0}, environment: {stiffness: [2000.0, 2000.0, 2000.0]}}",
])
def test_scheduled_point_mass_settles_without_losing_contact(text):
    fd, f, losses, logs = run_point_mass(text)
    assert losses.tolist() == [0, 0, 0]
    np.testing.assert_allclose(f[-1], fd, rtol=0.02)
    last = logs["time"] >= logs["time"][-1] - 0.05
    assert np.all(np.abs(f[last] - fd) <= 0.02 * fd)


@pytest.mark.parametrize("name, text, overshoot", [
    # Stiff for the 0.01 s speed loop: the plate at 1.5e4 N/m (the paper's gains
    # leave it near their stability edge), the schedule told it may meet 2e4.
    ("ur10_aluminium_plate", "{environment: {stiffness: 1.5e4}, controller: "
     "{gain_schedule: estimate, max_expected_stiffness: 2.0e4}}", 0.05),
    # Soft: the linear balloon (314 N/m) with a prior of 1e3 N/m.
    ("ur10_balloon_linear", "{controller: {gain_schedule: estimate, max_expected_stiffness: 1.0e3}}",
     0.05),
])
def test_scheduled_ur10_settles_without_losing_contact(name, text, overshoot):
    summary = run(load_scenario(name, text), name, progress=None)
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert summary["reading_drops"] == [0]
    assert summary["force_overshoot"][0] <= overshoot


def test_a_ur10_environment_stiffer_than_the_schedule_expects_is_refused():
    scenario = load_scenario("ur10_aluminium_plate", "{controller: {gain_schedule: estimate, "
                             "max_expected_stiffness: 1.0e3}}")
    with pytest.raises(StiffnessLimitError, match=r"^controller\.max_expected_stiffness: must "
                       r"be at least the aluminium_plate model's k = 9425 N/m"):
        build_station(scenario)
    # A plate set to exactly the stiffest expected is accepted (the modulus's
    # round trip k -> E -> k is not exact).
    for k in (3.0e3, 1.0e5, 1.0e6):
        build_station(load_scenario("ur10_aluminium_plate", "{controller: {gain_schedule: "
                                    f"estimate, max_expected_stiffness: {k!r}}}, environment: "
                                    f"{{stiffness: {k!r}}}}}"))


@pytest.mark.parametrize("zeta", [0.7, 1.0, 1.5])
def test_speed_limited_bandwidth_caps_the_step_response_peak_speed(zeta):
    k, step, v_max = 1e3, 50.0, 0.25
    w = gs.speed_limited_bandwidth(2500.0, k, step, v_max, zeta)
    assert w < 2500.0
    # The designed loop M x'' + 2 zeta w M x' + M w^2 x = M w^2 (step / k):
    # its peak speed, integrated finely, is v_max.
    lam = np.roots([1.0, 2 * zeta * w, w * w])
    t = np.linspace(0, 20 / w, 200001)
    if zeta == 1.0:
        h = t * np.exp(-w * t)
    else:
        h = ((np.exp(lam[1] * t) - np.exp(lam[0] * t)) / (lam[1] - lam[0])).real
    assert float(np.max(step / k * w * w * h)) == pytest.approx(v_max, rel=1e-6)
    # Off without a step or a limit, and never raised.
    assert gs.speed_limited_bandwidth(2500.0, k, 0.0, v_max, zeta) == 2500.0
    assert gs.speed_limited_bandwidth(2500.0, k, step, math.inf, zeta) == 2500.0
    assert gs.speed_limited_bandwidth(10.0, k, step, v_max, zeta) == 10.0


def test_scheduled_gains_with_an_estimate_respect_the_contact_speed():
    k, k_max, w = 1e3, 1e6, gs.default_bandwidth(T, 1.0)
    free = gs.scheduled_gains(k, 0.0, True, k_max, M, T, 1.0, w)
    limited = gs.scheduled_gains(k, 0.0, True, k_max, M, T, 1.0, w, force_step=50.0,
                                 max_speed=0.25)
    w_lim = gs.speed_limited_bandwidth(w, k, 50.0, 0.25, 1.0)
    assert limited == pytest.approx(gs.design_gains(k, 0.0, M, w_lim, 1.0))
    assert limited[0] < free[0]
    # Before an estimate the limit does not apply (the k_max gains).
    assert gs.scheduled_gains(k, 0.0, False, k_max, M, T, 1.0, w, force_step=50.0,
                              max_speed=0.25) == gs.scheduled_gains(k, 0.0, False, k_max, M,
                                                                    T, 1.0, w)


def test_an_undamped_soft_surface_settles_at_the_contact_speed():
    # 1e3 N/m, b = 0: at the force loop's full bandwidth the first fit's gains
    # would drive the probe past the protective stop's 5 m/s.
    fd, f, losses, logs = run_point_mass(
        "{simulation_duration: 2.0, controller: {gain_schedule: estimate}, "
        "environment: {stiffness: [1.0e3, 1.0e3, 1.0e3], damping: [0.0, 0.0, 0.0]}}")
    assert logs["time"][-1] == pytest.approx(2.0)  # no protective stop
    speed = np.abs(logs["state"][:, 3:])
    contact = int(np.argmax(np.abs(logs["true_force"]).sum(axis=1) > 0))
    assert speed[contact + 50:].max() <= 0.25 * 1.05
    last = logs["time"] >= logs["time"][-1] - 0.05
    assert np.all(np.abs(f[last] - fd) <= 0.02 * fd)
    assert losses.tolist() == [0, 0, 0]


@pytest.mark.parametrize("switch, drops", [("flag", 13), ("hold", 1)])
def test_contact_switch_on_a_soft_damped_surface(switch, drops):
    # 1e3 N/m, 25 N s/m: the damping part of the force at detection vanishes
    # under braking and the reading falls under beta with the probe inside.
    fd, f, losses, logs = run_point_mass(
        "{simulation_duration: 1.5, controller: {gain_schedule: estimate, "
        f"contact_switch: {switch}}}, "
        "environment: {stiffness: [1.0e3, 1.0e3, 1.0e3], damping: [25.0, 25.0, 25.0]}}")
    for i in range(3):  # the probe never leaves a surface it touched
        assert np.all(f[int(np.argmax(f[:, i] > 0.0)):, i] > 0.0)
    assert losses.tolist() == [drops] * 3
    np.testing.assert_allclose(logs["stiffness"][-1], 1e3, rtol=1e-3)
    np.testing.assert_allclose(f[-1, :2], fd[:2], rtol=0.02)
