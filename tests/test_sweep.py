"""The Monte Carlo campaign (diagrams/sweep.py, scripts/sweep.py): per-trial
files and summary counts, resume, crash isolation, the Dask path, rerunning
one trial by its seed, bad input. Short trials (the sweep's base with a
shorter simulated time) keep it fast."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from diagrams import sweep

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "sweep.py"

# The sweep's base, cut to 0.5 s (contact at 0.4 s): every trial still
# touches, detects and estimates, in a fifth of the time.
SHORT = sweep.BASE_TEXT.replace("simulation_duration: 2.0", "simulation_duration: 0.5")
assert SHORT != sweep.BASE_TEXT


def short_trial(seed, base, base_text, index):
    """The real trial on the short base (module level, so that it pickles)."""
    return sweep.run_trial(seed, base, SHORT, index)


CRASH_INDEX = 1


def crashing_trial(seed, base, base_text, index):
    """Raises for one trial; the others run as usual."""
    if index == CRASH_INDEX:
        raise RuntimeError("injected failure\nwith a second line")
    return short_trial(seed, base, base_text, index)


def test_trial_seeds_are_deterministic_and_distinct():
    seeds = [sweep.trial_seed(7, i) for i in range(100)]
    assert seeds == [sweep.trial_seed(7, i) for i in range(100)]
    assert len(set(seeds)) == 100 and all(0 <= s < 2 ** 32 for s in seeds)
    assert sweep.trial_seed(8, 0) != sweep.trial_seed(7, 0)


def test_trial_scenario_is_validated_and_in_range():
    seed = sweep.trial_seed(3, 0)
    s = sweep.trial_scenario(seed)
    p = sweep.draw_trial(seed)
    assert s.environment.stiffness == pytest.approx(p["stiffness"])
    assert all(1e2 <= k <= 1e5 for k in s.environment.stiffness)
    assert all(0 <= b <= 50 for b in s.environment.damping)
    assert all(abs(x - 0.04) <= 0.02 for x in s.environment.surface_position)
    assert all(0 <= n <= sweep.NOISE_MAX for n in s.sensor.noise_std)
    assert s.sensor.threshold >= max(1.0, sweep.BETA_NOISE_RATIO * max(s.sensor.noise_std))
    assert s.sensor.seed == seed
    assert s.controller.kp2 == [29.0] * 3  # the base's gains, not paper_sim1's
    # Every axis reaches its own surface at the same time.
    arrival = [(pe - c[0]) / c[1] for pe, c in
               zip(s.environment.surface_position, s.desired_trajectory.polynomial)]
    assert arrival == pytest.approx([sweep.CONTACT_TIME - 1e-4] * 3)


def test_small_sweep_writes_trials_and_summary(tmp_path):
    out = tmp_path / "sweep"
    summary = sweep.run_sweep(4, 11, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=short_trial)
    files = sorted(p.name for p in (out / "trials").iterdir())
    assert files == [f"{i:05d}.json" for i in range(4)]
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == json.loads(json.dumps(summary))
    assert summary["trials"] == 4 and summary["recorded"] == 4
    assert summary["succeeded"] + summary["failed"] + summary["crashes"] == 4
    assert summary["crashes"] == 0 and summary["nan_count"] == 0
    assert summary["ran_this_invocation"] == 4 and summary["resumed"] == 0
    for key in ("k_relative", "b_relative", "p_e_m", "force_relative"):
        p = summary["error_percentiles"][key]
        assert p["n"] == 12 and p["median"] <= p["p90"] <= p["p99"] <= p["max"]
    assert summary["base_text"] == SHORT and summary["tolerances"] == sweep.TOLERANCES
    records = [json.loads((out / "trials" / f).read_text()) for f in files]
    assert [r["seed"] for r in records] == [sweep.trial_seed(11, i) for i in range(4)]
    failed = [r["seed"] for r in records if r["status"] != "ok"]
    assert summary["failure_seeds"] == failed
    assert not list((out / "trials").glob(".*tmp"))  # no temporary files left


def test_resume_runs_only_missing_trials(tmp_path):
    out = tmp_path / "sweep"
    first = sweep.run_sweep(3, 5, out, workers=2, base_text=SHORT, progress=None,
                            trial_fn=short_trial)
    assert first["ran_this_invocation"] == 3
    mtimes = {p.name: p.stat().st_mtime_ns for p in (out / "trials").iterdir()}
    second = sweep.run_sweep(5, 5, out, workers=2, base_text=SHORT, progress=None,
                             trial_fn=short_trial)
    assert second["ran_this_invocation"] == 2 and second["resumed"] == 3
    assert second["recorded"] == 5
    after = {p.name: p.stat().st_mtime_ns for p in (out / "trials").iterdir()}
    assert set(after) == {f"{i:05d}.json" for i in range(5)}
    assert all(after[name] == t for name, t in mtimes.items())  # untouched
    # A third run has nothing to do.
    third = sweep.run_sweep(5, 5, out, workers=1, base_text=SHORT, progress=None,
                            trial_fn=short_trial)
    assert third["ran_this_invocation"] == 0
    # Another seed in the same directory is refused, not mixed in.
    with pytest.raises(sweep.SweepError, match="--out"):
        sweep.run_sweep(5, 6, out, workers=1, base_text=SHORT, progress=None,
                        trial_fn=short_trial)


def test_a_crash_is_recorded_and_loses_nothing(tmp_path):
    out = tmp_path / "sweep"
    summary = sweep.run_sweep(3, 2, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=crashing_trial)
    assert summary["recorded"] == 3 and summary["crashes"] == 1
    crash = json.loads((out / "trials" / f"{CRASH_INDEX:05d}.json").read_text())
    assert crash["status"] == "crash"
    assert crash["error"] == "RuntimeError: injected failure with a second line"
    assert sweep.trial_seed(2, CRASH_INDEX) in summary["failure_seeds"]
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
        sweep.run_sweep(4, 8, out, workers=1, base_text=SHORT, progress=None,
                        trial_fn=interrupted_trial)
    partial = json.loads((out / "summary.json").read_text())
    kept = sorted(p.name for p in (out / "trials").iterdir())
    assert not partial["complete"] and partial["recorded"] == len(kept) >= 2
    assert {"00000.json", "00001.json"} <= set(kept) and "00002.json" not in kept
    resumed = sweep.run_sweep(4, 8, out, workers=2, base_text=SHORT, progress=None,
                              trial_fn=short_trial)
    assert resumed["complete"] and resumed["recorded"] == 4
    assert resumed["ran_this_invocation"] == 4 - len(kept)
    assert resumed["invocations"] == 2
    assert resumed["campaign_wall_time_s"] > resumed["wall_time_s"]


def test_a_trial_that_raises_inside_is_a_crash_record():
    # run_trial itself never raises: a base that fails validation is a crash.
    record = sweep.run_trial(123, "paper_sim1", "controller: {kp2: [-1.0, 0.0, 0.0]}")
    assert record["status"] == "crash" and not record["success"]
    assert record["error"].startswith("ScenarioError: controller.kp2[0]")
    assert "\n" not in record["error"]


def test_dask_path(tmp_path):
    distributed = pytest.importorskip(
        "dask.distributed", reason="dask[distributed] is not installed (the sweep's "
                                   "--scheduler path needs it)")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        summary = sweep.run_sweep(2, 9, tmp_path / "dask", scheduler=cluster.scheduler_address,
                                  base_text=SHORT, progress=None, trial_fn=short_trial)
    assert summary["recorded"] == 2 and summary["crashes"] == 0
    assert summary["scheduler"] == cluster.scheduler_address
    local = sweep.run_sweep(2, 9, tmp_path / "local", workers=1, base_text=SHORT,
                            progress=None, trial_fn=short_trial)
    for i in range(2):
        a = json.loads((tmp_path / "dask" / "trials" / f"{i:05d}.json").read_text())
        b = json.loads((tmp_path / "local" / "trials" / f"{i:05d}.json").read_text())
        assert sweep.records_match(a, b)
    assert local["succeeded"] == summary["succeeded"]


def test_rerun_one_seed_reproduces_the_recorded_result(tmp_path):
    out = tmp_path / "sweep"
    sweep.run_sweep(1, 4, out, workers=1, base_text=SHORT, progress=None,
                    trial_fn=short_trial)
    recorded = json.loads((out / "trials" / "00000.json").read_text())
    again = sweep.run_trial(recorded["seed"], recorded["base"], SHORT, 0)
    assert again["params"] == recorded["params"]  # the draws: exactly
    assert again["status"] == recorded["status"] and again["reasons"] == recorded["reasons"]
    assert sweep.records_match(again, recorded)
    changed = json.loads(json.dumps(again))
    changed["estimate"]["k"][0] *= 1.001
    assert not sweep.records_match(changed, recorded)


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
    sweep.run_sweep(1, 21, out, workers=1, base_text=SHORT, progress=None,
                    trial_fn=short_trial)
    recorded = json.loads((out / "trials" / "00000.json").read_text())
    # --rerun takes the campaign's base (sweep.json) and compares.
    r = _cli("--rerun", str(recorded["seed"]), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "trial 00000; reproduced" in r.stderr, r.stderr
    printed = json.loads(r.stdout)
    assert printed["seed"] == recorded["seed"] and sweep.records_match(printed, recorded)
