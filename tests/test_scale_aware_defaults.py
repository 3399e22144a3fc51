"""A peer chosen by name takes the scale-aware defaults the tuning chose
(diagrams/scenario.py `Ekf`, diagrams/estimators.py `scale_aware`): its
covariances from the scenario's k0 and sensor threshold, the stored
tuning's (campaigns/peer_tuning.yaml); the comparison's untuned rows keep
the previous absolute values."""

import inspect

import numpy as np
import pytest

from campaigns import comparison, tuning
from diagrams.estimators import make_estimator, scale_aware, scale_aware_scenario
from diagrams.results import summarize
from diagrams.run import simulate
from diagrams.scenario import Ekf, ScenarioError, load_scenario
from systems.ekf_impedance_estimator import EkfImpedanceEstimator


def test_the_variants_scale_aware_constants_are_the_stored_tuning():
    stored = tuning.load_tuning()["ekf"]
    assert (Ekf.K_SCALE, Ekf.B_STD, Ekf.P_E_SCALE, Ekf.PROCESS_SCALE) == (
        stored["k_scale"], stored["b_std"], stored["p_e_scale"], stored["process_scale"])
    assert stored["iterations"] == Ekf().iterations


def test_the_absolute_values_are_the_systems_constructor_defaults():
    signature = inspect.signature(EkfImpedanceEstimator.__init__).parameters
    for name, value in Ekf.ABSOLUTE.items():
        assert list(signature[name].default) == value, name
    section = comparison.estimator_section("ekf", "paper_sim2", "0")
    assert {key: section[key] for key in Ekf.ABSOLUTE} == Ekf.ABSOLUTE


@pytest.mark.parametrize("name, k0, beta", [("paper_sim1", 1000.0, 5.0),
                                            ("paper_sim2", 100.0, 1.0)])
def test_a_peer_by_name_gets_its_scenarios_scaled_settings(name, k0, beta):
    scenario = load_scenario(name, "{estimator: !Ekf {}}")
    assert scenario.estimator.initial_covariance is None  # unset: scale-aware
    filled = scale_aware_scenario(scenario).estimator
    p0 = [(100.0 * k0) ** 2, 1.0, (beta / k0) ** 2]
    assert filled.initial_covariance == pytest.approx(p0, rel=1e-12)
    assert filled.process_noise == pytest.approx([1e-6 * p for p in p0], rel=1e-12)
    tuned = tuning.tuned_section("ekf", k0, beta)
    assert filled.initial_covariance == pytest.approx(tuned["initial_covariance"], rel=1e-12)
    assert filled.process_noise == pytest.approx(tuned["process_noise"], rel=1e-12)
    # A field set stays; the other follows it.
    given = scale_aware(load_scenario(name, "{estimator: !Ekf {initial_covariance: "
                                            "[1.0, 2.0, 3.0]}}").estimator, beta)
    assert given.initial_covariance == [1.0, 2.0, 3.0]
    assert given.process_noise == pytest.approx([1e-6, 2e-6, 3e-6])


def test_an_unfilled_scale_aware_field_is_named():
    with pytest.raises(ValueError, match=r"^estimator\.process_noise: unset"):
        make_estimator(Ekf())
    assert isinstance(make_estimator(Ekf(), threshold=5.0), EkfImpedanceEstimator)
    with pytest.raises(ScenarioError, match=r"^sensor\.threshold: "):
        Ekf().scale_aware(-1.0)
    # An ideal sensor (beta = 0) marks the surface at its first reading: p_e's
    # prior standard deviation is the floor, not zero.
    ideal = Ekf().scale_aware(0.0)
    assert ideal.initial_covariance[2] == Ekf.MIN_P_E_STD ** 2 > 0.0
    assert ideal.process_noise[2] == Ekf.PROCESS_SCALE * Ekf.MIN_P_E_STD ** 2


def _final(name, estimator):
    if estimator == "by_name":  # the tuned entry's run with the variant's own defaults
        scenario = load_scenario(name, comparison.run_overrides(name, "ekf_tuned", "0", 0))
        scenario.estimator = Ekf(period=scenario.estimator.period, z0=scenario.estimator.z0,
                                 lowpass_cutoff_hz=scenario.estimator.lowpass_cutoff_hz)
    else:
        scenario = load_scenario(name, comparison.run_overrides(name, estimator, "0", 0))
    station, logs, wall = simulate(scenario)
    s = summarize(scenario, name, logs, wall, station.axes, station.truth)
    return np.array([s["estimate"][key] for key in ("k", "b", "p_e")])


@pytest.mark.parametrize("name", ["paper_sim1", "paper_sim2"])
def test_a_peer_by_name_runs_as_the_tuned_entry_does(name):
    """Level 0: `!Ekf {}` ends where the comparison's tuned EKF ends, and
    not where the previous absolute defaults do."""
    by_name, tuned, absolute = (_final(name, e) for e in ("by_name", "ekf_tuned", "ekf"))
    np.testing.assert_array_equal(by_name, tuned)
    assert not np.array_equal(by_name, absolute)
