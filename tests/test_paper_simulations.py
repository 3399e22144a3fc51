"""System tests: the paper's simulations 1 and 2 through Drake's Simulator."""

import json

import numpy as np
import pytest

from diagrams.results import B_TOLERANCE, K_TOLERANCE, PE_TOLERANCE
from diagrams.run import run
from diagrams.scenario import load_scenario


@pytest.fixture(scope="module")
def sim1(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper_sim1")
    return run(load_scenario("paper_sim1"), "paper_sim1", out, progress=None), out


@pytest.fixture(scope="module")
def sim2():
    return run(load_scenario("paper_sim2"), "paper_sim2", progress=None)


def assert_identified_within_20_ms_of_detection(summary):
    est, truth = summary["estimate"], summary["truth"]
    np.testing.assert_allclose(est["k"], truth["k"], rtol=K_TOLERANCE)
    np.testing.assert_allclose(est["b"], truth["b"], rtol=B_TOLERANCE)
    np.testing.assert_allclose(est["p_e"], truth["p_e"], atol=PE_TOLERANCE)
    for conv, det in zip(summary["convergence_time_s"], summary["detection_time_s"]):
        assert conv is not None and det is not None
        assert conv - det <= 0.020


def test_sim1_identifies_k_b_and_the_surface(sim1):
    assert_identified_within_20_ms_of_detection(sim1[0])


def test_sim1_virtual_desired_position(sim1):
    np.testing.assert_allclose(sim1[0]["estimate"]["p_fd"], [0.051, 0.011, 0.021], atol=1e-5)


def test_sim1_forces_settle_at_the_desired_force(sim1):
    s = sim1[0]
    np.testing.assert_allclose(s["force_final"], s["force_desired"], rtol=0.02)
    assert all(t is not None for t in s["force_settling_time_s"])
    assert s["reading_drops"] == [0, 0, 0]


def test_sim1_detects_contact_past_the_surface(sim1):
    s = sim1[0]
    # The damping force at contact, 1.095 N, is below beta = 5 N.
    assert all(d > pe + 1e-5 for d, pe in zip(s["detection_position"], s["truth"]["p_e"]))


def test_sim2_identifies_k_b_and_the_surface(sim2):
    assert_identified_within_20_ms_of_detection(sim2)


def test_sim2_detects_contact_at_the_surface(sim2):
    np.testing.assert_allclose(sim2["detection_position"], sim2["truth"]["p_e"], atol=1e-4)
    np.testing.assert_allclose(sim2["force_final"], sim2["force_desired"], rtol=0.02)
    assert sim2["reading_drops"] == [0, 0, 0]


def test_sim2_stiffness_estimate_of_z_never_exceeds_100_04(sim2):
    assert sim2["max_stiffness_estimate"][2] <= 100.04


def test_results_contract_is_written(sim1):
    _, out = sim1
    summary = json.loads((out / "summary.json").read_text())
    for key in ("scenario", "axes", "sim_time_s", "wall_time_s", "realtime_factor",
                "detection_time_s", "detection_position", "estimate", "truth",
                "convergence_time_s", "force_final", "force_overshoot", "estimator_mode"):
        assert key in summary, key
    assert set(summary["estimate"]) >= {"k", "b", "p_e", "p_fd"}
    assert set(summary["truth"]) >= {"k", "b", "p_e"}
    log = np.load(out / "log.npz")
    n = len(log["time"])
    for key in ("state", "true_force", "measured_force", "stiffness", "damping",
                "surface_position", "virtual_desired_position", "control_mode"):
        assert len(log[key]) == n and np.all(np.isfinite(log[key])), key
    for name in summary["figures"]:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paper_literal_mode_runs_and_misses_the_truth():
    s = run(load_scenario("paper_sim1", "{estimator: !BfgsPaperLiteral {}}"),
            "paper_sim1_literal", progress=None)
    assert s["estimator_mode"] == "paper_literal"
    assert all(np.isfinite(s["estimate"]["k"]))
    # One sample cannot separate k from p_e: stiffness stays far from the truth.
    assert all(abs(k - t) / t > 0.5 for k, t in zip(s["estimate"]["k"], s["truth"]["k"]))
    assert all(c is None for c in s["convergence_time_s"])


def test_both_simulations_settle(sim1, sim2):
    # Sim 1's force settles; the paper's fixed gains overshoot on x and y
    # (docs/design.md), which its verdict names.
    assert sim1[0]["verdict"] == "overshoot", sim1[0]["verdict_reason"]
    assert "so the loop's gains overshoot" in sim1[0]["verdict_reason"]
    assert all(t is not None for t in sim1[0]["force_settling_time_s"])
    assert sim2["verdict"] == "settled", sim2["verdict_reason"]
    assert sim1[0]["protective_stop"] is None and sim2["protective_stop"] is None
