"""A run a user can trust from start to end: what can be refused is refused
before the simulation, a signal keeps what ran, the verdict looks at the
overshoot and names its cause, the guarded approach says why it is slow,
the run's three times are printed and recorded, and a campaign's
interrupted trial runs again on resume."""

import json
import os
import re
import runpy
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from campaigns import point_mass, runner
from diagrams.figures import envelope
from diagrams.results import VERDICTS
from diagrams.run import SimulationError, catch_interrupts, check_out_dir, OutDirError, run
from diagrams.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "simulate.py"


@pytest.fixture(scope="module")
def main():
    return runpy.run_path(str(SCRIPT))["main"]


# -- checks before the simulation ----------------------------------------------

@pytest.mark.parametrize("where, why", [
    ("afile", "exists and is not a directory"),
    ("afile/sub", "Not a directory"),
    ("/proc/no_such_dir", "cannot write results"),
])
def test_out_is_refused_before_the_simulation(main, capsys, tmp_path, where, why):
    (tmp_path / "afile").write_text("")
    out = tmp_path / where
    started = time.perf_counter()
    # paper_sim2 simulates for many seconds: a refusal that came after it would take them.
    assert main(["paper_sim2", "--no-progress", "--out", str(out)]) == 2
    assert time.perf_counter() - started < 5.0
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: --out: ") and why in lines[0], lines
    assert "simulated" not in captured.out


def test_check_out_dir_makes_a_writable_directory(tmp_path):
    out = check_out_dir(tmp_path / "a" / "b")
    assert out.is_dir() and list(out.iterdir()) == []
    (tmp_path / "f").write_text("x")
    with pytest.raises(OutDirError, match="--out: .* exists and is not a directory"):
        check_out_dir(tmp_path / "f")


# -- interrupts ----------------------------------------------------------------

@pytest.mark.parametrize("signum, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_ends_the_run_and_keeps_what_ran(tmp_path, signum, code):
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    # A child of this process inherits SIG_IGN for SIGINT when pytest runs in a
    # shell's background job: the default handler is restored in the child.
    proc = subprocess.Popen(
        [sys.executable, "-c", "import runpy, signal, sys; "
         "signal.signal(signal.SIGINT, signal.default_int_handler); "
         f"sys.argv = ['simulate.py', 'paper_sim2', '--out', {str(out)!r}]; "
         f"runpy.run_path({str(SCRIPT)!r}, run_name='__main__')"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
    # The progress writes a line per 10 % when stderr is not a terminal.
    line = proc.stderr.readline()
    while line and "%" not in line:
        line = proc.stderr.readline()
    assert "%" in line, "no progress line"
    proc.send_signal(signum)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == code, (stdout, stderr)
    assert "Traceback" not in stderr, stderr
    name = signal.Signals(signum).name
    assert f"{name} interrupted it; what ran is in {out}" in stderr
    assert stdout.strip().splitlines()[-1] == "verdict: interrupted"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["verdict"] == "interrupted" and summary["interrupted_by"] == name
    assert 0 < summary["sim_time_s"] < 3.0
    assert set(summary["timing"]) == {"simulation_s", "write_s", "process_s"}
    log = np.load(out / "log.npz")
    assert log["time"][-1] == pytest.approx(summary["sim_time_s"], abs=1e-3)
    assert (out / "tracking.png").exists() and (out / "scenario.yaml").exists()


def test_interrupts_are_caught_only_inside_the_block():
    before = signal.getsignal(signal.SIGTERM)
    with catch_interrupts() as interrupts:
        os.kill(os.getpid(), signal.SIGTERM)
        assert interrupts.signum == signal.SIGTERM and interrupts.name == "SIGTERM"
        with pytest.raises(KeyboardInterrupt):  # a second signal stops at once
            os.kill(os.getpid(), signal.SIGTERM)
    assert signal.getsignal(signal.SIGTERM) is before


def test_an_interrupted_run_exits_with_the_signals_code():
    assert VERDICTS["interrupted"] == 130
    e = SimulationError("x", None, {}, 0.0, 0.0, "interrupted", signal.SIGTERM)
    assert e.exit_code == 143
    assert SimulationError("x", None, {}, 0.0, 0.0, "diverged").exit_code == 1


# -- the overshoot verdict -------------------------------------------------------

def test_the_papers_gains_overshoot_and_the_reason_names_the_gains():
    scenario = load_scenario("paper_sim1", "{simulation_duration: 1.1}")
    summary = run(scenario, progress=None)
    assert summary["verdict"] == "overshoot" and VERDICTS["overshoot"] == 4
    reason = summary["verdict_reason"]
    assert "along y peaked at" in reason and "40.4 % over F_d = 20 N" in reason, reason
    assert "accepted 10 % (verdict.max_overshoot)" in reason
    assert "gain_schedule: estimate" in reason and "guarded_approach" not in reason
    assert summary["tolerances"]["max_overshoot"] == 0.1
    # Accepted as large, the same run is judged on its force alone (too short to settle).
    wide = run(load_scenario("paper_sim1", "{simulation_duration: 1.1, verdict: "
                                           "{max_overshoot: 0.5}}"), progress=None)
    assert wide["verdict"] == "not_settled" and wide["force_overshoot"] == \
        summary["force_overshoot"]


def test_an_impact_overshoot_names_the_guarded_approach():
    text = ("{simulation_duration: 0.6, environment: {stiffness: 8.0e5}, controller: "
            "{gain_schedule: estimate, max_expected_stiffness: 1.0e6}}")
    summary = run(load_scenario("ur10_aluminium_plate", text), progress=None)
    assert summary["verdict"] == "overshoot", summary["verdict_reason"]
    reason = summary["verdict_reason"]
    assert summary["force_overshoot"][0] > 1.0
    # beta + k v (T + latency) = 5 + 8e5 v (0.01 + 0.01) N at the 30 mm/s approach.
    found = re.search(r"at the contact speed ([\d.]+) mm/s is ([\d.]+) N", reason)
    v, bound = float(found.group(1)) * 1e-3, float(found.group(2))
    assert v == pytest.approx(0.03, rel=0.01), reason
    assert bound == pytest.approx(5.0 + 8e5 * v * 0.02, rel=1e-2)
    assert "the impact alone passes the accepted peak" in reason
    assert "controller.guarded_approach: true limits the approach speed to 1.58 mm/s" in reason


# -- the guarded approach explains itself -----------------------------------------

def test_a_guarded_approach_without_contact_says_why(main, capsys):
    text = ("{simulation_duration: 0.5, environment: {stiffness: 8.0e5}, controller: "
            "{gain_schedule: estimate, max_expected_stiffness: 1.0e6, guarded_approach: true}, "
            "verdict: {max_surface_distance: 0.02}}")
    assert main(["ur10_aluminium_plate", "--no-progress", "--scenario_text", text]) == 4
    out = capsys.readouterr().out.splitlines()
    assert out[0] == ("ur10_aluminium_plate: the guarded approach moves at 1.58 mm/s; the "
                      "farthest surface (verdict.max_surface_distance) needs "
                      "simulation_duration >= 14.6 s, more than this run's 0.5 s"), out[0]
    verdict = out[-1]
    assert verdict.startswith("verdict: no_contact: ")
    assert "the guarded approach allowed 1.58 mm/s and the tool travelled 0.7" in verdict
    assert "needs simulation_duration >= 14.6 s" in verdict


# -- timing ----------------------------------------------------------------------

def test_the_three_times_are_printed_and_recorded(main, capsys, tmp_path):
    out = tmp_path / "out"
    assert main(["paper_sim1", "--no-progress", "--out", str(out), "--scenario_text",
                 "{simulation_duration: 0.5}"]) == 4
    first = capsys.readouterr().out.splitlines()[0]
    timing = json.loads((out / "summary.json").read_text())["timing"]
    assert 0 < timing["simulation_s"] and 0 < timing["write_s"]
    assert timing["process_s"] > timing["simulation_s"] + timing["write_s"]
    assert f"simulated in {timing['simulation_s']:.2f} s" in first
    assert f"results written in {timing['write_s']:.2f} s" in first
    assert "the process took" in first


def test_the_envelope_keeps_every_extreme_and_short_series():
    rng = np.random.default_rng(3)
    t = np.arange(15001) * 2e-4
    y = rng.normal(size=t.size)
    y[[7, 7001, 14999]] = [40.0, -30.0, 50.0]
    y[100:900] = np.nan
    x, e = envelope(t, y)
    assert len(e) <= 2100 and np.all(np.diff(x) >= 0)
    assert np.nanmax(e) == 50.0 and np.nanmin(e) == -30.0 and 40.0 in e
    assert np.isnan(e).any()  # the gap stays a gap
    assert set(e[np.isfinite(e)]) <= set(y[np.isfinite(y)])
    short_x, short_y = envelope(t[:500], y[:500])
    assert np.array_equal(short_x, t[:500]) and np.array_equal(short_y, y[:500], equal_nan=True)


# -- campaigns -------------------------------------------------------------------

# The point-mass campaign's base cut to 0.5 s (contact at 0.4 s), and one
# long enough that a signal 3 s into its process comes while it simulates.
SHORT = point_mass.BASE_TEXT.replace("simulation_duration: 2.0", "simulation_duration: 0.5")
LONG = point_mass.BASE_TEXT.replace("simulation_duration: 2.0", "simulation_duration: 30.0")
assert SHORT != point_mass.BASE_TEXT != LONG


def signalled_trial(seed, base, base_text, index):
    """Trial 1 is ended by a SIGTERM that arrives while it simulates (from a
    timer in its own process); the others run as usual on the short base."""
    if index == 1:
        import threading
        threading.Timer(3.0, os.kill, (os.getpid(), signal.SIGTERM)).start()
        return runner.run_trial(seed, base, LONG, index)
    return runner.run_trial(seed, base, SHORT, index)


def short_trial(seed, base, base_text, index):
    return runner.run_trial(seed, base, SHORT, index)


def test_an_interrupted_trial_is_recorded_and_runs_again_on_resume(tmp_path):
    out = tmp_path / "sweep"
    first = runner.run_campaign(3, 5, out, workers=1, progress=None, trial_fn=signalled_trial)
    record = json.loads((out / "trials" / "00001.json").read_text())
    assert record["status"] == "interrupted" and record["verdict"] == "interrupted"
    assert "SIGTERM interrupted it" in record["error"]
    assert not first["complete"] and first["recorded"] == 2
    assert first["interrupted"] == [record["seed"]]
    again = runner.run_campaign(3, 5, out, workers=1, progress=None,
                                trial_fn=short_trial)
    assert again["complete"] and again["ran_this_invocation"] == 1
    assert json.loads((out / "trials" / "00001.json").read_text())["status"] != "interrupted"

