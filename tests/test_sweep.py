"""The Monte Carlo campaigns (campaigns/runner.py, campaigns/point_mass.py,
campaigns/ur10_faults.py, scripts/sweep.py): per-trial files and summary
counts, resume, crash isolation, the Dask path, rerunning one trial by its
seed, the manifest, bad input; the ur10_faults campaign's draws, evaluation
and a tiny campaign through the script with its results page. Short trials
(the point-mass base with a shorter simulated time) keep it fast."""

import collections
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from campaigns import point_mass, runner, ur10_faults
from diagrams.scenario import Ur10

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "sweep.py"

# The point-mass base, cut to 0.5 s (contact at 0.4 s): every trial still
# touches, detects and estimates, in a fifth of the time.
SHORT = point_mass.BASE_TEXT.replace("simulation_duration: 2.0", "simulation_duration: 0.5")
assert SHORT != point_mass.BASE_TEXT


def short_trial(seed, base, base_text, index):
    """The real trial on the short base (module level, so that it pickles)."""
    return runner.run_trial(seed, base, SHORT, index)


CRASH_INDEX = 1


def crashing_trial(seed, base, base_text, index):
    """Raises for one trial; the others run as usual."""
    if index == CRASH_INDEX:
        raise RuntimeError("injected failure\nwith a second line")
    return short_trial(seed, base, base_text, index)


def test_trial_seeds_are_deterministic_and_distinct():
    seeds = [runner.trial_seed(7, i) for i in range(100)]
    assert seeds == [runner.trial_seed(7, i) for i in range(100)]
    assert len(set(seeds)) == 100 and all(0 <= s < 2 ** 32 for s in seeds)
    assert runner.trial_seed(8, 0) != runner.trial_seed(7, 0)


def test_trial_scenario_is_validated_and_in_range():
    seed = runner.trial_seed(3, 0)
    s = runner.trial_scenario(seed)
    p = point_mass.draw_trial(seed)
    assert s.environment.stiffness == pytest.approx(p["stiffness"])
    assert all(1e2 <= k <= 1e5 for k in s.environment.stiffness)
    assert all(0 <= b <= 50 for b in s.environment.damping)
    assert all(abs(x - 0.04) <= 0.02 for x in s.environment.surface_position)
    assert all(0 <= n <= point_mass.NOISE_MAX for n in s.sensor.noise_std)
    assert s.sensor.threshold >= max(1.0, point_mass.BETA_NOISE_RATIO * max(s.sensor.noise_std))
    assert s.sensor.seed == seed
    assert s.controller.kp2 == [29.0] * 3  # the base's gains, not paper_sim1's
    # Every axis reaches its own surface at the same time.
    arrival = [(pe - c[0]) / c[1] for pe, c in
               zip(s.environment.surface_position, s.task.approach.polynomial)]
    assert arrival == pytest.approx([point_mass.CONTACT_TIME - 1e-4] * 3)


def test_small_sweep_writes_trials_and_summary(tmp_path):
    out = tmp_path / "sweep"
    summary = runner.run_campaign(4, 11, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=short_trial)
    files = sorted(p.name for p in (out / "trials").iterdir())
    assert files == [f"{i:05d}.json" for i in range(4)]
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == json.loads(json.dumps(summary))
    assert summary["trials"] == 4 and summary["recorded"] == 4
    assert summary["succeeded"] + summary["failed"] + summary["crashes"] == 4
    assert summary["crashes"] == 0 and summary["nan_count"] == 0
    assert summary["ran_this_invocation"] == 4 and summary["resumed"] == 0
    verdicts = collections.Counter(
        json.loads(p.read_text())["verdict"] for p in (out / "trials").iterdir())
    assert summary["verdicts"] == dict(verdicts) and sum(verdicts.values()) == 4
    assert "verdicts: " in runner.report(summary)
    for key in ("k_relative", "b_relative", "p_e_m", "force_relative"):
        p = summary["error_percentiles"][key]
        assert p["n"] == 12 and p["median"] <= p["p90"] <= p["p99"] <= p["max"]
    assert summary["base_text"] == SHORT and summary["tolerances"] == point_mass.TOLERANCES
    records = [json.loads((out / "trials" / f).read_text()) for f in files]
    assert [r["seed"] for r in records] == [runner.trial_seed(11, i) for i in range(4)]
    failed = [r["seed"] for r in records if r["status"] != "ok"]
    assert summary["failure_seeds"] == failed
    assert not list((out / "trials").glob(".*tmp"))  # no temporary files left


def test_resume_runs_only_missing_trials(tmp_path):
    out = tmp_path / "sweep"
    first = runner.run_campaign(3, 5, out, workers=2, base_text=SHORT, progress=None,
                            trial_fn=short_trial)
    assert first["ran_this_invocation"] == 3
    mtimes = {p.name: p.stat().st_mtime_ns for p in (out / "trials").iterdir()}
    second = runner.run_campaign(5, 5, out, workers=2, base_text=SHORT, progress=None,
                             trial_fn=short_trial)
    assert second["ran_this_invocation"] == 2 and second["resumed"] == 3
    assert second["recorded"] == 5
    after = {p.name: p.stat().st_mtime_ns for p in (out / "trials").iterdir()}
    assert set(after) == {f"{i:05d}.json" for i in range(5)}
    assert all(after[name] == t for name, t in mtimes.items())  # untouched
    # A third run has nothing to do.
    third = runner.run_campaign(5, 5, out, workers=1, base_text=SHORT, progress=None,
                            trial_fn=short_trial)
    assert third["ran_this_invocation"] == 0
    # Another seed in the same directory is refused, not mixed in.
    with pytest.raises(runner.SweepError, match="--out"):
        runner.run_campaign(5, 6, out, workers=1, base_text=SHORT, progress=None,
                        trial_fn=short_trial)


def test_a_crash_is_recorded_and_loses_nothing(tmp_path):
    out = tmp_path / "sweep"
    summary = runner.run_campaign(3, 2, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=crashing_trial)
    assert summary["recorded"] == 3 and summary["crashes"] == 1
    crash = json.loads((out / "trials" / f"{CRASH_INDEX:05d}.json").read_text())
    assert crash["status"] == "crash"
    assert crash["error"] == "RuntimeError: injected failure with a second line"
    assert runner.trial_seed(2, CRASH_INDEX) in summary["failure_seeds"]
    others = [json.loads((out / "trials" / f"{i:05d}.json").read_text()) for i in (0, 2)]
    assert all(r["status"] in ("ok", "failed") and "errors" in r for r in others)


def interrupted_trial(seed, base, base_text, index):
    """Stands for Ctrl-C arriving during trial 2."""
    if index == 2:
        raise KeyboardInterrupt
    return short_trial(seed, base, base_text, index)


def test_an_interrupted_sweep_keeps_what_finished_and_resumes(tmp_path):
    out = tmp_path / "sweep"
    with pytest.raises(KeyboardInterrupt):
        runner.run_campaign(4, 8, out, workers=1, base_text=SHORT, progress=None,
                        trial_fn=interrupted_trial)
    partial = json.loads((out / "summary.json").read_text())
    kept = sorted(p.name for p in (out / "trials").iterdir())
    assert not partial["complete"] and partial["recorded"] == len(kept) >= 2
    assert {"00000.json", "00001.json"} <= set(kept) and "00002.json" not in kept
    resumed = runner.run_campaign(4, 8, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=short_trial)
    assert resumed["complete"] and resumed["recorded"] == 4
    assert resumed["ran_this_invocation"] == 4 - len(kept)
    assert resumed["invocations"] == 2
    assert resumed["campaign_wall_time_s"] > resumed["wall_time_s"]


def test_a_trial_that_raises_inside_is_a_crash_record():
    # run_trial itself never raises: a base that fails validation is a crash.
    record = runner.run_trial(123, "paper_sim1", "controller: {kp2: [-1.0, 0.0, 0.0]}")
    assert record["status"] == "crash" and not record["success"]
    assert record["error"].startswith("ScenarioError: controller.kp2[0]")
    assert "\n" not in record["error"]


def test_dask_path(tmp_path):
    distributed = pytest.importorskip(
        "dask.distributed", reason="dask[distributed] is not installed (the sweep's "
                                   "--scheduler path needs it)")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        summary = runner.run_campaign(2, 9, tmp_path / "dask", scheduler=cluster.scheduler_address,
                                  base_text=SHORT, progress=None, trial_fn=short_trial)
    assert summary["recorded"] == 2 and summary["crashes"] == 0
    assert summary["scheduler"] == cluster.scheduler_address
    local = runner.run_campaign(2, 9, tmp_path / "local", workers=1, base_text=SHORT,
                            progress=None, trial_fn=short_trial)
    for i in range(2):
        a = json.loads((tmp_path / "dask" / "trials" / f"{i:05d}.json").read_text())
        b = json.loads((tmp_path / "local" / "trials" / f"{i:05d}.json").read_text())
        assert runner.records_match(a, b)
    assert local["succeeded"] == summary["succeeded"]


def test_rerun_one_seed_reproduces_the_recorded_result(tmp_path):
    out = tmp_path / "sweep"
    runner.run_campaign(1, 4, out, workers=1, base_text=SHORT, progress=None,
                    trial_fn=short_trial)
    recorded = json.loads((out / "trials" / "00000.json").read_text())
    again = runner.run_trial(recorded["seed"], recorded["base"], SHORT, 0)
    assert again["params"] == recorded["params"]  # the draws: exactly
    assert again["status"] == recorded["status"] and again["reasons"] == recorded["reasons"]
    assert runner.records_match(again, recorded)
    changed = json.loads(json.dumps(again))
    changed["estimate"]["k"][0] *= 1.001
    assert not runner.records_match(changed, recorded)


def _cli(*args, timeout=120):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True,
                          text=True, timeout=timeout, env=env, cwd=ROOT)


@pytest.mark.parametrize("args, flag", [
    (["--trials", "0", "--seed", "1", "--out", "x"], "--trials"),
    (["--trials", "-3", "--seed", "1", "--out", "x"], "--trials"),
    (["--trials", "2", "--seed", "-1", "--out", "x"], "--seed"),
    (["--trials", "2", "--seed", "1", "--out", "x", "--workers", "0"], "--workers"),
    (["--trials", "2", "--seed", "1", "--out", "x", "--base", "nonexistent"], "--base"),
    (["--rerun", "-5"], "--rerun"),
    (["--trials", "many", "--seed", "1", "--out", "x"], "argument --trials"),
    (["--trials", "2", "--seed", "1", "--out", "x", "--campaign", "bogus"], "--campaign"),
    (["--trials", "2", "--seed", "1", "--out", "x", "--campaign", "ur10_faults",
      "--duration", "0"], "--duration"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, args, flag):
    args = [str(tmp_path / a) if a == "x" else a for a in args]
    r = _cli(*args, timeout=60)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {flag}"), r.stderr
    assert not (tmp_path / "x").exists()


def test_scheduler_without_dask_is_one_line(tmp_path):
    # dask hidden (an import of it fails), whether or not it is installed.
    hide = ("import runpy, sys; sys.modules['dask'] = None; "
            "sys.modules['dask.distributed'] = None; sys.argv = sys.argv[1:]; "
            "runpy.run_path(sys.argv[0], run_name='__main__')")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-c", hide, str(SCRIPT), "--trials", "1", "--seed", "1",
                        "--out", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:1"],
                       capture_output=True, text=True, timeout=60, env=env, cwd=ROOT)
    assert r.returncode == 2
    assert r.stderr.strip() == ("error: --scheduler: dask.distributed is not installed "
                                "(pip install 'dask[distributed]')")
    assert not (tmp_path / "o").exists()


def test_cli_rerun_against_a_recorded_campaign(tmp_path):
    out = tmp_path / "sweep"
    runner.run_campaign(1, 21, out, workers=1, base_text=SHORT, progress=None,
                    trial_fn=short_trial)
    recorded = json.loads((out / "trials" / "00000.json").read_text())
    # --rerun takes the campaign's base (sweep.json) and compares.
    r = _cli("--rerun", str(recorded["seed"]), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "trial 00000; reproduced" in r.stderr, r.stderr
    printed = json.loads(r.stdout)
    assert printed["seed"] == recorded["seed"] and runner.records_match(printed, recorded)


# -- the ur10_faults campaign -------------------------------------------------

def test_ur10_draws_are_reproducible_in_range_and_reach_the_scenario():
    r = ur10_faults.RANGES
    faults = set()
    for i in range(200):
        seed = runner.trial_seed(13, i)
        p = ur10_faults.draw_trial(seed)
        assert p == ur10_faults.draw_trial(seed)  # a pure function of the seed
        faults.add(p["fault"])
        e = r["environment_modulus"]
        assert e["low"] <= p["environment_modulus"] <= e["high"]
        assert r["noise_scale"]["low"] <= p["noise_scale"] <= r["noise_scale"]["high"]
        assert all(abs(b) <= r["bias"]["high"] for b in p["bias"])
        assert 0 <= p["bias_walk_std"] <= r["bias_walk_std"]["high"]
        own = {"dropouts_stale": {"dropout_probability"}, "dropouts_nan": {"dropout_probability"},
               "spikes": {"spike_probability", "spike_magnitude"},
               "saturation": {"range"}}.get(p["fault"], set())
        assert set(p) == {"environment_modulus", "noise_scale", "bias", "bias_walk_std",
                          "fault"} | own
        for key in own:
            assert r[key]["low"] <= p[key] <= r[key]["high"]
    assert faults == set(ur10_faults.FAULTS)
    assert ur10_faults.draw_trial(1) != ur10_faults.draw_trial(2)
    # The derived stiffness is where the loop settles (6.3e3-1.4e4 N/m).
    a_over_h = 3.14159265e-4 / 0.1
    assert 6.2e3 <= e["low"] * a_over_h and e["high"] * a_over_h <= 1.4e4
    # The draws reach the validated scenario.
    seen = set()
    for i in range(20):
        seed = runner.trial_seed(5, i)
        p = ur10_faults.draw_trial(seed)
        sc = runner.trial_scenario(seed, campaign="ur10_faults")
        assert isinstance(sc.station, Ur10) and sc.environment.model == "aluminium_plate"
        assert sc.environment.modulus == pytest.approx(p["environment_modulus"])
        assert sc.sensor.seed == seed and sc.sensor.bias == pytest.approx(p["bias"])
        assert sc.sensor.noise_std == pytest.approx([p["noise_scale"] * n
                                                     for n in (0.035, 0.035, 0.15)])
        assert sc.estimator.force_noise_std == pytest.approx(0.15 * p["noise_scale"])
        assert sc.sensor.delay_samples == 0
        nan = p["fault"] == "dropouts_nan"
        dropouts = p["fault"] in ("dropouts_stale", "dropouts_nan")
        assert (sc.sensor.dropout_probability > 0) == dropouts
        assert dropouts <= (sc.sensor.dropout_mode == ("nan" if nan else "stale"))
        assert (sc.sensor.spike_probability > 0) == (p["fault"] == "spikes")
        assert (sc.estimator.outlier_threshold > 0) == (p["fault"] == "spikes")
        assert sc.sensor.range == (p["range"] if p["fault"] == "saturation" else 200.0)
        assert sc.simulation_duration == 4.0
        seen.add(p["fault"])
    assert seen == set(ur10_faults.FAULTS)


def _ur10_summary(k=9425.0, p_e=-0.42, force=50.0, losses=0, detection=0.36):
    return {"axes": ["z"], "estimate": {"k": [k], "b": [18.0], "p_e": [p_e]},
            "truth": {"k": [9425.0], "b": [18.85], "p_e": [-0.42]},
            "force_final": [force], "force_desired": [50.0],
            "reading_drops": [losses], "detection_time_s": [detection]}


def _ur10_logs(nan_reading=False):
    measured = np.ones((5, 3))
    if nan_reading:
        measured[2] = np.nan
    return {"time": np.arange(5.0), "measured_force": measured, "stiffness": np.ones((5, 3))}


def test_ur10_evaluation_judges_each_criterion():
    none = {"fault": "none"}
    ok = ur10_faults.evaluate(_ur10_summary(k=9425 * 1.09, p_e=-0.4209, force=52.4),
                             _ur10_logs(), none)
    assert ok[3] == [] and ok[2] == []
    assert ok[1]["k_relative"] == [0.10] and ok[1]["p_e_m"] == [1e-3]
    cases = [
        (_ur10_summary(k=9425 * 1.15), none, "k_relative[z] 0.15 > 0.1"),
        (_ur10_summary(k=9425 * 0.85), none, "k_relative[z] 0.15 > 0.1"),
        (_ur10_summary(k=float("nan")), none, "k_relative[z] nan > 0.1"),
        (_ur10_summary(p_e=-0.4215), none, "p_e_m[z]"),
        (_ur10_summary(force=47.0), none, "force_relative[z] 0.06 > 0.05"),
        (_ur10_summary(losses=1), none, "contact_losses[z] 1 > 0"),
        (_ur10_summary(detection=None), none, "no contact detected"),
    ]
    for summary, params, why in cases:
        errors, limits, nan, reasons = ur10_faults.evaluate(summary, _ur10_logs(), params)
        assert any(r.startswith(why) for r in reasons), (why, reasons)
    # NaN readings pass only where they were asked for.
    asked = ur10_faults.evaluate(_ur10_summary(), _ur10_logs(True), {"fault": "dropouts_nan"})
    assert asked[2] == [] and asked[3] == []
    unasked = ur10_faults.evaluate(_ur10_summary(), _ur10_logs(True),
                                  {"fault": "dropouts_stale"})
    assert unasked[2] == ["measured_force"]
    assert unasked[3][0] == "non-finite values in measured_force"
    logs = _ur10_logs(True)
    logs["stiffness"][1, 2] = np.inf
    assert ur10_faults.evaluate(_ur10_summary(), logs, {"fault": "dropouts_nan"})[2] == \
        ["stiffness"]


def test_ur10_summary_counts_a_trial_whose_k_is_off_as_failed():
    def record(i, k, fault):
        errors, limits, nan, reasons = ur10_faults.evaluate(_ur10_summary(k=k), _ur10_logs(),
                                                           {"fault": fault})
        return {"index": i, "seed": 100 + i, "campaign": "ur10_faults",
                "params": {"fault": fault}, "status": "ok" if not reasons else "failed",
                "success": not reasons, "nan": bool(nan), "reasons": reasons,
                "errors": errors, "limits": limits, "wall_time_s": 1.0}
    records = [record(0, 9425.0, "none"), record(1, 9425.0 * 1.2, "dropouts_stale"),
               record(2, 9425.0 * 1.01, "spikes")]
    summary = runner.summarize(records, 1, 3, ur10_faults.BASE_SCENARIO,
                                    ur10_faults.BASE_TEXT, 1.0, 3, 2, None,
                                    campaign="ur10_faults")
    assert summary["campaign"] == "ur10_faults"
    assert (summary["succeeded"], summary["failed"], summary["crashes"]) == (2, 1, 0)
    assert summary["failure_seeds"] == [101]
    assert summary["failures"][0]["why"].startswith("k_relative[z] 0.2 > 0.1")
    assert summary["by_fault"]["dropouts_stale"] == {"trials": 1, "succeeded": 0,
                                                     "failed": 1, "crashes": 0}
    assert summary["failures_by_criterion"]["k_relative"] == 1
    assert summary["tolerances"] == ur10_faults.TOLERANCES
    assert summary["ranges"] == ur10_faults.RANGES
    assert "--campaign ur10_faults" in summary["rerun"]
    assert "success_with_stricter_p_e" not in summary and "contact_time_s" not in summary
    assert "ur10_faults" in runner.report(summary)


def test_campaign_names_and_defaults():
    assert runner.resolve_base("point_mass") == (point_mass.BASE_SCENARIO,
                                                point_mass.BASE_TEXT)
    assert runner.resolve_base("ur10_faults") == (ur10_faults.BASE_SCENARIO,
                                                 ur10_faults.BASE_TEXT)
    # No base given means the campaign's own; a base given is kept.
    assert runner.resolve_base("ur10_faults", None, None) == \
        (ur10_faults.BASE_SCENARIO, ur10_faults.BASE_TEXT)
    assert runner.resolve_base("ur10_faults", "ur10_balloon") == \
        ("ur10_balloon", ur10_faults.BASE_TEXT)
    assert runner.run_trial(7, campaign="ur10_faults", base_text="bad: [")["base"] == \
        ur10_faults.BASE_SCENARIO
    # The base texts are the YAML files beside the campaigns' modules.
    for module in (point_mass, ur10_faults):
        assert runner.get_campaign(module.NAME) is module.CAMPAIGN
        assert module.BASE_TEXT == Path(module.__file__).with_suffix(".yaml").read_text()
    assert [c.name for c in runner.campaigns()] == ["point_mass", "ur10_faults"]
    with pytest.raises(runner.SweepError, match="^--campaign: must be one of point_mass, "):
        runner.get_campaign("bogus")
    record = runner.run_trial(7, campaign="bogus")
    assert record["status"] == "crash" and record["error"].startswith("SweepError: --campaign")
    text = runner.with_duration(ur10_faults.BASE_TEXT, 1.5)
    assert "simulation_duration: 1.5" in text and "4.0" not in text


def test_tiny_ur10_campaign_through_the_script(tmp_path):
    out = tmp_path / "ur10"
    # Seed 5: trial 0 has spikes, trial 1 NaN dropouts; 1.5 s simulated
    # (detection at about 0.36 s).
    page = tmp_path / "docs" / "campaigns.md"
    args = ("--campaign", "ur10_faults", "--trials", "2", "--seed", "5", "--out", str(out),
            "--workers", "2", "--duration", "1.5", "--doc", str(page))
    r = _cli(*args, timeout=180)
    assert r.returncode == 0, r.stderr
    assert "campaign ur10_faults" in r.stdout
    summary = json.loads((out / "summary.json").read_text())
    # The results page: the command, the commit, the date, the summary's numbers.
    text = page.read_text()
    assert text.startswith("# Monte Carlo campaign `ur10_faults`\n")
    header = text.splitlines()[2]
    assert header.startswith(f"Generated by `scripts/sweep.py {' '.join(args)}` at ")
    # The commit as git describes it (outside a checkout: unknown), and today.
    assert re.search(r"` at (commit \S+( with uncommitted changes)?|an unknown commit) on "
                     r"\d{4}-\d\d-\d\d \d\d:\d\d UTC;", header), header
    assert f"**{summary['succeeded']} of 2 succeeded" in text
    assert "| spikes | 1 |" in text and "| dropouts_nan | 1 |" in text
    assert "| k_relative | % |" in text and summary["tolerances_note"][1:] in text
    assert "simulation_duration: 1.5" in text
    assert summary["campaign"] == "ur10_faults" and summary["base"] == "ur10_aluminium_plate"
    assert summary["recorded"] == 2 and summary["crashes"] == 0
    assert summary["nan_count"] == 0  # the NaN readings were asked for
    assert "simulation_duration: 1.5" in summary["base_text"]
    assert summary["by_fault"]["spikes"]["trials"] == 1
    assert summary["by_fault"]["dropouts_nan"]["trials"] == 1
    records = [json.loads((out / "trials" / f"{i:05d}.json").read_text()) for i in range(2)]
    assert [rec["campaign"] for rec in records] == ["ur10_faults"] * 2
    assert [rec["params"]["fault"] for rec in records] == ["spikes", "dropouts_nan"]
    for rec in records:
        assert rec["status"] in ("ok", "failed") and len(rec["errors"]["k_relative"]) == 1
        assert rec["params"] == ur10_faults.draw_trial(rec["seed"])
        assert rec["truth"]["k"][0] == pytest.approx(
            rec["params"]["environment_modulus"] * 3.14159265e-4 / 0.1, rel=1e-4)
    assert json.loads((out / "sweep.json").read_text())["campaign"] == "ur10_faults"
    # Resuming it as another campaign is refused with one line.
    r = _cli("--trials", "2", "--seed", "5", "--out", str(out), timeout=60)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        f"error: --campaign: {out} holds a ur10_faults campaign, not point_mass "
        f"({out / 'sweep.json'}); use another --out or remove it"]
    # --rerun takes the directory's campaign and base, and reproduces.
    r = _cli("--rerun", str(records[1]["seed"]), "--out", str(out), timeout=120)
    assert r.returncode == 0, r.stderr
    assert "trial 00001; reproduced" in r.stderr
    r = _cli("--rerun", str(records[1]["seed"]), "--out", str(out), "--campaign",
             "point_mass", timeout=60)
    assert r.returncode == 2 and r.stderr.strip() == (
        f"error: --campaign: {out} holds a ur10_faults campaign, not point_mass")


def test_results_page_states_the_commit_and_uncommitted_changes(tmp_path):
    def git(*args):
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args],
                       cwd=tmp_path, check=True, capture_output=True)
    git("init", "-q")
    (tmp_path / "f.txt").write_text("a\n")
    git("add", "f.txt")
    git("commit", "-q", "-m", "one")
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tmp_path,
                          capture_output=True, text=True, check=True).stdout.strip()
    assert runner.describe_commit(tmp_path) == f"commit {head}"
    (tmp_path / "f.txt").write_text("b\n")
    assert runner.describe_commit(tmp_path) == f"commit {head} with uncommitted changes"
    assert runner.describe_commit(tmp_path / "nowhere") == "an unknown commit"
    # The page of a point-mass summary, every number from it.
    record = {"index": 0, "seed": 42, "status": "failed", "success": False, "nan": False,
              "reasons": ["k_relative[x] 0.06 > 0.05"], "verdict": "settled",
              "params": {"noise_std": [0.1] * 3}, "truth": {"k": [1e3] * 3},
              "force_desired": [40.0] * 3, "wall_time_s": 1.5,
              "errors": {"k_relative": [0.06, 0.01, 0.01], "b_relative": [0.1] * 3,
                         "b_abs": [0.5] * 3, "p_e_m": [1e-4] * 3,
                         "force_relative": [0.01] * 3}}
    summary = runner.summarize([record], 3, 1, "paper_sim1", SHORT, 2.0, 1, 2, None)
    text = runner.report_markdown(summary, "scripts/sweep.py --trials 1", "commit abc",
                                  "2026-01-01 00:00 UTC")
    assert "Generated by `scripts/sweep.py --trials 1` at commit abc on 2026-01-01 00:00 " \
           "UTC;" in text
    assert "**0 of 1 succeeded (0.0 %), 1 failed, 0 crashed, 0 with NaN**" in text
    assert "| k_relative | % | 1 | 5 | 5.9 | 6 | 3 |" in text
    assert "| 0 | 42 | failed | k_relative[x] 0.06 > 0.05 |" in text
    assert "| stiffness | log-uniform | 100 to 100000 | N/m |" in text
    assert "Passing with a stricter p_e tolerance" in text


def test_manifest_refuses_other_ranges_but_not_other_notes(tmp_path):
    c = ur10_faults.CAMPAIGN
    runner.check_manifest(tmp_path, 1, c.base, c.base_text, c)
    path = tmp_path / "sweep.json"
    manifest = json.loads(path.read_text())
    assert manifest["campaign"] == "ur10_faults" and manifest["ranges"] == c.ranges
    manifest["ranges"]["bias"]["note"] = "reworded"
    path.write_text(json.dumps(manifest))
    runner.check_manifest(tmp_path, 1, c.base, c.base_text, c)  # the same draws
    manifest["ranges"]["bias"]["high"] = 0.6
    path.write_text(json.dumps(manifest))
    with pytest.raises(runner.SweepError, match="another set of ranges"):
        runner.check_manifest(tmp_path, 1, c.base, c.base_text, c)
    # The point-mass manifest: no campaign or ranges; comments of the base aside.
    pm = tmp_path / "pm"
    runner.check_manifest(pm, 1, "paper_sim1", SHORT)
    assert set(json.loads((pm / "sweep.json").read_text())) == {"version", "seed", "base",
                                                                "base_text"}
    runner.check_manifest(pm, 1, "paper_sim1", "# another comment\n" + SHORT)
    with pytest.raises(runner.SweepError, match="another base scenario"):
        runner.check_manifest(pm, 1, "paper_sim1", SHORT.replace("window: 300", "window: 200"))
