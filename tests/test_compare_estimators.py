"""The estimator comparison (campaigns/comparison.py, scripts/compare_estimators.py):
the CI-size configuration end to end through the script, resume, the offline
L-BFGS-B reference on a noise-free Kelvin-Voigt log, bad input (exit 2, one
line), and peer parameters out of range through the scenario layer."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from campaigns import comparison
from diagrams.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "compare_estimators.py"


def run_script(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=300)


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    out = tmp_path_factory.mktemp("comparison")
    proc = run_script("--small", "--out", str(out), "--no-progress")
    assert proc.returncode == 0, proc.stderr
    return out, proc


def test_small_configuration_end_to_end(small):
    out, proc = small
    records = [json.loads(p.read_text()) for p in sorted((out / "runs").rglob("*.json"))]
    n_est = len(comparison.ESTIMATORS) - 1  # the offline reference rides in bfgs runs
    # per online estimator: noise 0 once, sigma over 2 seeds, one us/update
    assert len(records) == n_est * (1 + 2 + 1)
    assert all(r["status"] == "ok" for r in records), [r.get("error") for r in records]
    runs = {(r["task"]["estimator"], r["task"]["noise"], r["task"]["seed"]): r
            for r in records if r["task"]["kind"] == "run"}
    assert set(runs) == {(e, n, s) for e in comparison.ESTIMATORS if e != "offline_lbfgsb"
                         for n, s in (("0", 0), ("sigma", 0), ("sigma", 1))}
    # Noise-free sim 1: the windowed BFGS converges on every axis within a few
    # samples of detection (2.2 ms measured), and so does the offline fit
    # (k 1e-4, b 1e-3 relative, p_e 1 um; measured 3e-8, 3e-7, 3e-10 m).
    bfgs = runs[("bfgs_windowed", "0", 0)]
    assert all(t is not None and 0 < t < 0.01 for t in bfgs["convergence_after_detection_s"])
    ref = bfgs["offline"]["errors"]
    assert max(ref["k_relative"]) < 1e-4 and max(ref["b_relative"]) < 1e-3
    assert max(ref["p_e_m"]) < 1e-6
    # The two noisy seeds differ; the literal mode does not converge.
    a, b = runs[("rls", "sigma", 0)], runs[("rls", "sigma", 1)]
    assert a["estimate"]["k"] != b["estimate"]["k"]
    assert runs[("bfgs_paper_literal", "0", 0)]["convergence_after_detection_s"] == [None] * 3
    cost = [r for r in records if r["task"]["kind"] == "cost"]
    assert all(r["median_us"] > 0 and r["updates"] > 10 for r in cost)
    # Every run has its verdict (1.1 s leave too little contact to judge the
    # force; the paper's gains overshoot first, where an estimate lets them).
    assert {r["verdict"] for r in runs.values()} <= {"not_settled", "overshoot", "bounced"}
    rows = comparison.aggregate(records)
    assert sum(rows[("paper_sim1", "rls", "sigma")]["verdicts"].values()) == 2

    table = (out / "estimator_comparison.md").read_text()
    assert "## paper_sim1" in table and "What was run" in table
    assert "over 2 seeds" in table and "Wall time:" in table
    untuned = set(comparison.TUNED.values())
    for name, (label, _) in comparison.ESTIMATORS.items():
        # noise 0, sigma and the summary, which shows a tuned peer in place of
        # its defaults; a tuned peer also in the level-0 targets' table
        expected = 2 if name in untuned else 3 + (name in comparison.TARGET_PEERS)
        assert table.count(f"| {label} |") == expected, label
        if name != comparison.OFFLINE and name not in untuned:
            assert f"| online / offline, k: {label} |" in table, label
    assert "## Summary at noise σ" in table
    # The claims written from the numbers: the whole-contact fit against the
    # offline fit and the peers at sigma, the tuned peers' level-0 targets.
    assert "**The whole-contact fit against the offline fit, at σ.**" in table
    assert "## Level 0: the tuned peers against k within 1 % and p_e within 0.1 mm" in table
    target_rows = [line for line in table.splitlines() if line.startswith(
        tuple(f"| {comparison.ESTIMATORS[e][0]} | yes" for e in comparison.TARGET_PEERS)
        + tuple(f"| {comparison.ESTIMATORS[e][0]} | no" for e in comparison.TARGET_PEERS))]
    assert len(target_rows) == len(comparison.TARGET_PEERS)
    assert "at level 0 it converged on" in table
    for name in ("comparison_errors.png", "comparison_convergence.png"):
        assert (out / "figures" / name).stat().st_size > 10_000
        assert f"figures/{name}" in table
    tasks = n_est * (1 + 2 + 1)
    assert f"{tasks} tasks ({tasks} run now, 0 resumed)" in proc.stdout


def test_rerun_resumes_and_drops_records_of_another_task(small):
    out, _ = small
    # A record of the same path but another task (another configuration)
    # is not taken: that one task runs again, the others are resumed.
    path = out / "runs" / "paper_sim1" / "naive" / "0" / "seed_000.json"
    record = json.loads(path.read_text())
    record["task"]["text"] = "{simulation_duration: 9.0}"
    path.write_text(json.dumps(record))
    proc = run_script("--small", "--out", str(out), "--no-progress",
                      "--estimators", "naive")
    assert proc.returncode == 0, proc.stderr
    assert "4 tasks (1 run now, 3 resumed)" in proc.stdout
    assert json.loads(path.read_text())["task"]["text"] != "{simulation_duration: 9.0}"


def kelvin_voigt_log(k, b, pe, n=3000, dt=2e-4, before=200):
    """A noise-free contact log: `before` free-motion samples reading zero,
    then a probe entering 0.2 mm past the surface and settling in a damped
    oscillation (p and p' not affinely related, so k, b, p_e identifiable)."""
    t = np.arange(n) * dt
    w, tau = 2 * np.pi * 40, 0.01
    x = 2e-4 + 1e-3 * (1 - np.exp(-t / tau) * np.cos(w * t))
    v = 1e-3 * np.exp(-t / tau) * (np.cos(w * t) / tau + w * np.sin(w * t))
    p = np.concatenate([pe - 1e-3 + np.zeros(before), pe + x])
    v = np.concatenate([np.zeros(before), v])
    f = np.where(p > pe, k * (p - pe) + b * v, 0.0)
    return f, p, v


@pytest.mark.parametrize("k,b,pe,k0", [(1e4, 10.0, 0.05, 1000.0), (5e4, 20.0, 0.02, 1000.0),
                                       (100.0, 20.0, -0.42, 50.0)])
def test_offline_reference_recovers_noise_free_kelvin_voigt(k, b, pe, k0):
    f, p, v = kelvin_voigt_log(k, b, pe)
    fit = comparison.offline_fit(f, p, v, k0, 0.0)
    assert fit["samples"] == 3000  # the zero readings are not contact data
    # From the estimators' prior (10-50x too soft, b0 = 0) and p_e at the
    # first contact sample (0.2 mm off). Tolerances: k and b 1e-5
    # relative, p_e 1 nm (measured at worst: 9e-8, 5e-7, 1.1e-10 m).
    assert abs(fit["k"] - k) <= 1e-5 * k
    assert abs(fit["b"] - b) <= 1e-5 * b
    assert abs(fit["p_e"] - pe) <= 1e-9


def test_offline_reference_needs_contact_data():
    assert comparison.offline_fit(np.zeros(10), np.zeros(10), np.zeros(10), 1e3, 0.0) is None


@pytest.mark.parametrize("args,start", [
    (["--estimators", "bfgs_windowed", "magic"], "error: --estimators: unknown value 'magic' "
                                                  "(allowed: bfgs_windowed, "),
    (["--scenarios", "paper_sim3"], "error: --scenarios: unknown value 'paper_sim3' "
                                    "(allowed: paper_sim1, "),
    (["--seeds", "0"], "error: --seeds: must be an integer >= 1"),
    (["--seeds", "two"], "error: argument --seeds: invalid int value"),
    (["--noise", "3sigma"], "error: --noise: unknown value '3sigma' (allowed: 0, sigma, 5sigma)"),
    (["--seeds-for", "paper_sim2=0"], "error: --seeds-for: paper_sim2=0: must be"),
    (["--workers", "0"], "error: --workers: must be an integer >= 1"),
])
def test_bad_input_exits_2_with_one_line(args, start, tmp_path):
    proc = run_script(*args, "--out", str(tmp_path / "out"))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(start), proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "out").exists()


# Not covered by tests/test_bad_input.py (which has the unknown estimator variant)
# or tests/test_peer_estimators.py (which calls the constructors): the peers'
# ranges through the scenario layer.
@pytest.mark.parametrize("text,start", [
    ("{estimator: !Rls {forgetting_factor: 0.0}}",
     "estimator.forgetting_factor: must be a finite number in (0, 1]"),
    ("{estimator: !Rls {forgetting_factor: 1.5}}",
     "estimator.forgetting_factor: must be a finite number in (0, 1]"),
    ("{estimator: !Rls {initial_covariance: [-1.0, 1.0, 1.0]}}",
     "estimator.initial_covariance[0]: must be a finite number in (0, inf)"),
    ("{estimator: !Ekf {noise_variance: -0.01}}",
     "estimator.noise_variance: must be a finite number in (0, inf)"),
    ("{estimator: !Rls {forgetting: 0.9}}",
     "estimator.forgetting: unknown field of !Rls"),
])
def test_peer_parameters_out_of_range_name_the_field(text, start):
    with pytest.raises(ScenarioError) as info:
        load_scenario("paper_sim1", text)
    assert str(info.value).startswith(start), str(info.value)
    assert "\n" not in str(info.value)


def _row(k_median, k_max=None, pe_max=0.0):
    st = {"median": k_median, "p90": k_median, "max": k_max if k_max is not None else k_median,
          "n": 1, "of": 1}
    return {"k_relative": st, "p_e_m": dict(st, median=pe_max, p90=pe_max, max=pe_max)}


def test_the_claims_follow_the_numbers():
    """Where a tuned peer beats the whole-contact fit, the page says so;
    where the whole-contact fit is within the offline fit's error, too; the
    level-0 verdict is the worst axis against the band."""
    config = {"scenarios": ["paper_sim1", "paper_sim2"], "noise": ["0", "sigma"],
              "estimators": ["bfgs_cumulative", "rls", "rls_tuned", "offline_lbfgsb"]}
    rows = {("paper_sim1", "bfgs_cumulative", "sigma"): _row(0.002),
            ("paper_sim1", "rls_tuned", "sigma"): _row(0.001),
            ("paper_sim1", "offline_lbfgsb", "sigma"): _row(0.004),
            ("paper_sim2", "bfgs_cumulative", "sigma"): _row(0.006),
            ("paper_sim2", "rls_tuned", "sigma"): _row(0.1),
            ("paper_sim2", "offline_lbfgsb", "sigma"): _row(0.005),
            ("paper_sim1", "rls_tuned", "0"): _row(1e-4, 0.009, 5e-5),
            ("paper_sim2", "rls_tuned", "0"): _row(1e-4, 0.02, 5e-5)}
    text = "\n".join(comparison.offline_claim_markdown(rows, config))
    assert "`paper_sim1` 0.5, `paper_sim2` 1.2" in text
    assert "within the offline fit's error on `paper_sim1`; farther on `paper_sim2`" in text
    assert "on `paper_sim1` RLS with forgetting, tuned (0.1 % against 0.2 %)" in text
    assert "paper_sim2` RLS" not in text
    table = "\n".join(comparison.targets_markdown(rows, config))
    assert "| RLS with forgetting, tuned | yes: 0.9 ; 0.05 | no: 2 ; 0.05 |" in table
