"""The estimators' tuning (campaigns/tuning.py) in a tiny version, the stored
tuning (campaigns/peer_tuning.yaml) in step with the code, and its command
(scripts/tune_peers.py)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from campaigns import comparison, tuning
from diagrams.estimators import make_estimator
from diagrams.scenario import load_scenario, overridden

ROOT = Path(__file__).resolve().parents[1]
TINY_ENV = tuning.Environment("stiff_tiny", "paper_sim1", {
    "environment": {"stiffness": [15000.0, 4000.0, 80000.0], "damping": [25.0, 8.0, 12.0],
                    "surface_position": [0.04, 0.018, 0.015]}}, 4e-4)
TINY_GRIDS = {"rls": {"forgetting_factor": [0.98, 1.0], "k_scale": [1000.0],
                      "b_std": [1000.0], "c_scale": [20.0]}}


@pytest.fixture(scope="module")
def tiny_record():
    return tuning.record(TINY_ENV, duration=1.3)


def test_tiny_tuning_picks_the_least_score_and_writes_it(tiny_record, tmp_path):
    path = tmp_path / "peer_tuning.yaml"
    result = tuning.write_tuning(path, environments=[TINY_ENV], estimators=["rls"],
                                 grids=TINY_GRIDS, records=[tiny_record], command="tiny")
    candidates = [None] + tuning.grid_points(TINY_GRIDS["rls"])  # the defaults first
    scores = [tuning.evaluate("rls", p, [tiny_record])["score"] for p in candidates]
    best = result["rls"]
    assert best["points"] == 2
    # the first candidate within TIE_SCORE of the least
    first = next(i for i, s in enumerate(scores) if s <= min(scores) + tuning.TIE_SCORE)
    assert best["setting"] == candidates[first] and best["score"] == scores[first]
    assert best["score"] <= best["default_score"] == scores[0]
    # Noise-free, RLS's model holds: the chosen setting ends inside the
    # convergence band on every axis of the environment.
    assert max(best["errors"]["stiff_tiny"]) < 1.0
    assert tuning.load_tuning(path) == {"rls": best["setting"]}
    doc = yaml.safe_load(path.read_text())
    assert doc["command"] == "tiny" and doc["environments"][0]["name"] == "stiff_tiny"


def test_the_score_ranks_a_prior_held_estimate_worse(tiny_record):
    truth = tiny_record["truth"]
    exact = tuning.normalized_errors((truth["k"], truth["b"], truth["p_e"]), truth, [0, 1, 2])
    assert np.all(exact == 0.0)
    prior = tuning.normalized_errors(
        (np.full(3, 1000.0), np.zeros(3), truth["p_e"] - 5e-3), truth, [0, 1, 2])
    assert np.all(prior > 10.0)
    assert tuning.score(prior) > tuning.score(exact) == 0.0
    nan = tuning.normalized_errors((np.full(3, np.nan), truth["b"], truth["p_e"]), truth,
                                   [0, 1, 2])
    assert np.all(nan == tuning.NOT_FINITE)
    # the band's edge in one quantity scores log10(2), whatever the quantity
    for j, tol in enumerate(tuning.TOLERANCE):
        edge = [truth["k"].copy(), truth["b"].copy(), truth["p_e"].copy()]
        edge[j] = edge[j] + (tol * edge[j] if j < 2 else tol)
        assert tuning.score(tuning.normalized_errors(edge, truth, [0])) == \
            pytest.approx(np.log10(2.0))


def test_variant_fields_scale_with_the_prior_and_the_threshold():
    fields = tuning.variant_fields("ekf", {"k_scale": 10.0, "b_std": 5.0, "p_e_scale": 2.0,
                                           "process_scale": 1e-3, "iterations": 3},
                                   k0=100.0, beta=1.0)
    assert fields["initial_covariance"] == pytest.approx([1e6, 25.0, (2.0 * 1.0 / 100.0) ** 2])
    assert fields["process_noise"] == pytest.approx(
        [1e-3 * p for p in fields["initial_covariance"]])
    assert fields["iterations"] == 3 and isinstance(fields["iterations"], int)
    rls = tuning.variant_fields("rls", {"forgetting_factor": 0.99, "k_scale": 10.0,
                                        "b_std": 3.0, "c_scale": 4.0}, k0=50.0, beta=0.5)
    assert rls == {"forgetting_factor": 0.99, "initial_covariance": [250000.0, 9.0, 4.0]}
    assert tuning.variant_fields("ekf", None, 1.0, 1.0) == {}
    for name, grid in tuning.GRIDS.items():  # the grids' corners are valid variants
        for point in (tuning.grid_points(grid)[0], tuning.grid_points(grid)[-1]):
            make_estimator(tuning.variant(name, point, 1e-3, [1000.0, 0.0], 5.0))
    with pytest.raises(ValueError, match="^estimator: must be one of"):
        tuning.variant_fields("kalman", {}, 1.0, 1.0)


def test_the_tuning_environments_are_apart_from_the_reported_scenarios():
    """No tuning environment shares a stiffness, damping, surface or estimator
    period with a scenario the comparison reports (nor its 1 ms period)."""
    reported = [load_scenario(name) for name in comparison.SCENARIOS]
    periods = {comparison.WINDOWED_PERIOD} | {s.estimator.period for s in reported}
    point_mass = [s.environment for s in reported if hasattr(s.environment, "damping")
                  and isinstance(s.environment.damping, list)]
    for env in tuning.TUNING_ENVIRONMENTS:
        assert env.period not in periods, env.name
        e = env.overrides["environment"]
        for other in point_mass:
            for key in ("stiffness", "surface_position"):
                assert not set(e[key]) & set(getattr(other, key)), (env.name, key)
        assert not set(e["damping"]) & {10.0, 20.0}, env.name


def test_the_fixed_gates_are_the_comparisons():
    assert tuning.FIXED["hunt_crossley"] == \
        comparison.PEER_PARAMETERS[("hunt_crossley", "PointMass")]


def test_the_stored_tuning_is_the_codes_and_loads_into_every_scenario():
    """campaigns/peer_tuning.yaml was written by the current environments and
    grids, and each tuned section loads (validated) into every reported
    scenario as that scenario's estimator."""
    doc = yaml.safe_load(tuning.TUNING_PATH.read_text())
    assert [e["name"] for e in doc["environments"]] == \
        [e.name for e in tuning.TUNING_ENVIRONMENTS]
    for stored, env in zip(doc["environments"], tuning.TUNING_ENVIRONMENTS):
        assert stored["overrides"] == env.overrides and stored["period"] == env.period
    assert set(doc["estimators"]) == set(tuning.GRIDS)
    for name, entry in doc["estimators"].items():
        assert entry["grid"] == tuning.GRIDS[name], name
        assert entry["setting"] is None or \
            entry["setting"] in tuning.grid_points(tuning.GRIDS[name]), name
        assert entry["score"] <= entry["default_score"], name
    for scenario_name in comparison.SCENARIOS:
        base = load_scenario(scenario_name)
        for name in tuning.GRIDS:
            section = tuning.tuned_section(name, base.estimator.z0[0], base.sensor.threshold)
            scenario = overridden(base, yaml.safe_dump({"estimator": section}))
            assert type(scenario.estimator) is tuning.VARIANTS[name]


@pytest.mark.parametrize("args, start", [
    (["--estimators", "kalman"], "error: --estimators: unknown value 'kalman'"),
    (["--out", "/no/such/dir/t.yaml"], "error: --out: no such directory"),
])
def test_the_command_refuses_bad_input_in_one_line(args, start):
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "tune_peers.py"), *args],
                         capture_output=True, text=True, cwd=ROOT,
                         env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert run.returncode == 2
    assert run.stderr.startswith(start) and run.stderr.count("\n") == 1, run.stderr


def test_the_comparisons_tuned_entries_take_the_stored_settings():
    stored = tuning.load_tuning()
    section = comparison.estimator_section("hunt_crossley_tuned", "paper_sim1", "0")
    assert section["_tag"] == "!HuntCrossley" and section["period"] == comparison.WINDOWED_PERIOD
    assert {key: section[key] for key in stored["hunt_crossley"]} == stored["hunt_crossley"]
    assert {key: section[key] for key in tuning.FIXED["hunt_crossley"]} == \
        tuning.FIXED["hunt_crossley"]
    base = load_scenario("ur10_aluminium_plate")
    ekf = comparison.estimator_section("ekf_tuned", "ur10_aluminium_plate", "0")
    assert ekf == tuning.tuned_section("ekf", base.estimator.z0[0], base.sensor.threshold)
    text = comparison.run_overrides("ur10_aluminium_plate", "ekf_tuned", "0", 0)
    scenario = load_scenario("ur10_aluminium_plate", text)
    assert scenario.estimator.initial_covariance == ekf["initial_covariance"]
    assert scenario.estimator.lowpass_cutoff_hz == 50.0  # the scenario's, kept
