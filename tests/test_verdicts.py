"""Every run ends with a verdict: the rule on synthetic logs, each verdict and
its exit code through scripts/simulate.py, the protective stop, and fuzzing
over the schema's ranges (no accepted input ends in a traceback or loses what
ran)."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagrams.results import (FORCE_BAND, FORCE_FLOOR, NOISE_SIGMAS, SETTLE_WINDOW, VERDICTS,
                              judge)
from diagrams.run import SimulationError, run
from diagrams.scenario import PER_AXIS_ESTIMATORS, ScenarioError, load_scenario
from diagrams.schema import tag
from systems.protective_stop import (LIMITS, ProtectiveStopMonitor, penetration,
                                     ramp_down)

ROOT = Path(__file__).resolve().parents[1]
WIDE = "safety: {max_force: 1.0e9, max_tip_speed: 100, max_penetration: 10}"

# The per-axis estimators a fuzzed press may name, by their tags.
PER_AXIS_TAGS = [tag(v) for v in PER_AXIS_ESTIMATORS]


def cli(scenario, text, out):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), scenario,
                           "--no-progress", "--scenario_text", text, "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc, json.loads((out / "summary.json").read_text())


# -- the rule --------------------------------------------------------------------

def synthetic_logs(force, dt=1e-3, stop=(0.0, 0.0, 0.0, 0.0)):
    """Logs of a 1-axis run (task z) whose measured and true force is `force`."""
    force = np.asarray(force, float)
    f = np.zeros((len(force), 3))
    f[:, 2] = force
    return {"time": dt * np.arange(len(force)), "measured_force": f, "true_force": f.copy(),
            "task_force_measured": f[:, 2:].copy(), "task_force": f[:, 2:].copy(),
            "protective_stop": np.asarray(stop, float)}


@pytest.fixture(scope="module")
def plate():
    return load_scenario("ur10_aluminium_plate", "{sensor: {noise_std: [0, 0, 0], quantum: 0}}")


def test_judge_settled_within_the_band_over_the_last_second(plate):
    force = np.r_[np.zeros(100), np.full(1500, 50.0 * (1 + 0.9 * FORCE_BAND))]
    verdict, reason = judge(plate, synthetic_logs(force), ["z"], 100, [0])
    assert verdict == "settled", reason


def test_judge_not_settled_outside_the_band(plate):
    force = np.r_[np.zeros(100), np.full(1500, 50.0 * (1 + 1.1 * FORCE_BAND))]
    verdict, reason = judge(plate, synthetic_logs(force), ["z"], 100, [0])
    assert verdict == "not_settled" and "averaged 1.1 N (2.2 %) off F_d = 50 N" in reason


def test_judge_not_settled_by_one_sample_beyond_band_and_noise(plate):
    force = np.r_[np.zeros(100), np.full(1500, 50.0)]
    force[-10] = 50.0 * (1 + 1.5 * FORCE_BAND)  # noise-free sensor: no allowance
    verdict, reason = judge(plate, synthetic_logs(force), ["z"], 100, [0])
    assert verdict == "not_settled" and "sample" in reason


def test_judge_allows_the_sensors_stated_noise():
    noisy = load_scenario("ur10_aluminium_plate", "{sensor: {noise_std: [0, 0, 0.15]}}")
    force = np.r_[np.zeros(100), np.full(1500, 50.0)]
    force[-10] = 50.0 + 0.9 * (FORCE_BAND * 50.0 + NOISE_SIGMAS * 0.15)
    assert judge(noisy, synthetic_logs(force), ["z"], 100, [0])[0] == "settled"


def test_judge_too_short_a_contact_is_not_settled(plate):
    force = np.r_[np.zeros(100), np.full(int(SETTLE_WINDOW * 1000) - 10, 50.0)]
    verdict, reason = judge(plate, synthetic_logs(force), ["z"], 100, [0])
    assert verdict == "not_settled" and "too late to judge" in reason


def test_judge_order_failure_stop_no_contact_bounce(plate):
    force = np.r_[np.zeros(100), np.full(1500, 50.0)]
    logs = synthetic_logs(force, stop=(1.0, 0.5, 1.0, 190.0))
    assert judge(plate, logs, ["z"], 100, [0], failure=("diverged", "x"))[0] == "diverged"
    verdict, reason = judge(plate, logs, ["z"], 100, [0])
    assert verdict == "protective_stop"
    assert "190 N at t = 0.5 s, past safety.max_force = 180 N" in reason
    logs = synthetic_logs(force)
    assert judge(plate, logs, ["z"], None, [0])[0] == "no_contact"
    verdict, reason = judge(plate, logs, ["z"], 100, [3])
    assert verdict == "bounced" and "3 times along z" in reason


def test_first_touch_chatter_is_no_bounce(plate):
    """Readings that fall back under beta before the contact is established
    (the reading above ESTABLISHED beta) while the true contact holds are
    reported, not judged a bounce; a true contact loss is."""
    force = np.r_[np.zeros(100), np.full(1500, 50.0)]
    logs = synthetic_logs(force)
    verdict, reason = judge(plate, logs, ["z"], 100, [0], chatter=[2])
    assert verdict == "settled" and "fell back under beta 2 times" in reason
    assert judge(plate, logs, ["z"], 100, [1], chatter=[2])[0] == "bounced"


def test_every_verdict_has_an_exit_code():
    assert set(VERDICTS) == {"settled", "not_settled", "overshoot", "bounced", "no_contact",
                             "no_map", "protective_stop", "diverged", "solver_failure",
                             "interrupted"}
    assert VERDICTS["settled"] == 0 and VERDICTS["protective_stop"] == 3
    assert {VERDICTS[v] for v in ("not_settled", "overshoot", "bounced", "no_contact",
                                  "no_map")} == {4}
    assert VERDICTS["interrupted"] == 130  # SIGINT's; SIGTERM's 143 (SimulationError.exit_code)
    assert {VERDICTS[v] for v in ("diverged", "solver_failure")} == {1}


# -- the protective stop's pieces ------------------------------------------------

def test_ramp_down_keeps_the_direction_and_reaches_zero():
    assert ramp_down([0.3, 0.0, 0.4], 0.0, 10.0) == pytest.approx([0.3, 0.0, 0.4])
    assert ramp_down([0.3, 0.0, 0.4], 0.025, 10.0) == pytest.approx([0.15, 0.0, 0.2])
    assert ramp_down([0.3, 0.0, 0.4], 0.05, 10.0) == [0.0, 0.0, 0.0]
    assert ramp_down([0.3, 0.0, 0.4], 0.0, 0.0) == [0.0, 0.0, 0.0]  # removed at once


def test_penetration_past_the_estimate_else_past_detection():
    p = [0.06, 0.02, 0.03]
    assert penetration(p, [0.05] * 3, None, [1, 1, 1], [0, 1, 2]) is None
    assert penetration(p, [0.05, 0.05, 0.05], [0.0] * 3, [1, 1, 1], [0, 1, 2]) == \
        pytest.approx(0.01)
    assert penetration(p, [0.05, 0.05, 0.05], [0.0, 0.0, 0.0], [1, 1, 0], [0, 1, 2]) == \
        pytest.approx(0.03)  # z has no estimate: past its detection
    assert penetration(p, [0.05, 0.05, math.nan], [0.0] * 3, [1, 1, 1], [2]) == \
        pytest.approx(0.03)


@pytest.mark.parametrize("limit", LIMITS)
def test_the_monitor_latches_the_first_limit_and_ends_the_run(limit):
    from pydrake.systems.analysis import Simulator
    monitor = ProtectiveStopMonitor(100.0, 1.0, 0.01, period=1e-3)
    context = monitor.CreateDefaultContext()
    state = {"max_force": [0, 0, 0, 0, 0, 0], "max_tip_speed": [0, 0, 0, 0, 0, 2.0],
             "max_penetration": [0, 0, 0.05, 0, 0, 0]}[limit]
    force = [0, 0, 150.0] if limit == "max_force" else [0, 0, 20.0]
    for name, value in (("measured_state", state), ("measured_force", force),
                        ("contact", [1.0]), ("surface_position", [0, 0, 0.02]),
                        ("has_estimate", [0, 0, 1]), ("command", [1.0, 2.0, 3.0]),
                        ("alert", [1.0])):
        monitor.GetInputPort(name).FixValue(context, value)
    simulator = Simulator(monitor, context)
    status = simulator.AdvanceTo(1.0)
    assert status.reason() == status.ReturnReason.kReachedTerminationCondition
    assert f"protective stop: {limit} crossed" in status.FormatMessage()
    tripped, when, which, value = monitor.GetOutputPort("status").Eval(context)
    assert tripped == 1.0 and when == 0.0 and LIMITS[int(which) - 1] == limit
    assert value == pytest.approx({"max_force": 150.0, "max_tip_speed": 2.0,
                                   "max_penetration": 0.03}[limit])
    assert monitor.GetOutputPort("enable").Eval(context)[0] == 0.0
    np.testing.assert_array_equal(monitor.GetOutputPort("stop_command").Eval(context), 0.0)


def test_the_monitor_passes_nan_readings_and_quiet_signals():
    from pydrake.systems.analysis import Simulator
    monitor = ProtectiveStopMonitor(100.0, 1.0, 0.01, period=1e-3)
    context = monitor.CreateDefaultContext()
    for name, value in (("measured_state", [0, 0, 0.021, 0, 0, 0.5]),
                        ("measured_force", [math.nan] * 3), ("contact", [1.0]),
                        ("surface_position", [0, 0, 0.02]), ("has_estimate", [0, 0, 1]),
                        ("command", [1.0, 2.0, 3.0]), ("alert", [1.0])):
        monitor.GetInputPort(name).FixValue(context, value)
    status = Simulator(monitor, context).AdvanceTo(0.1)
    assert status.reason() == status.ReturnReason.kReachedBoundaryTime
    assert monitor.GetOutputPort("enable").Eval(context)[0] == 1.0


# -- every verdict through the CLI -------------------------------------------------

@pytest.mark.parametrize("text, verdict, code, reason", [
    ("{simulation_duration: 2.1, controller: {gain_schedule: estimate}}", "settled", 0,
     "averaged within 2 % of F_d"),
    ("{simulation_duration: 2.1}", "overshoot", 4, "40.4 % over F_d = 20 N"),
    ("{task: {approach: {polynomial: [[0.0], [0.0], [0.0]]}}, simulation_duration: 0.5}",
     "no_contact", 4, "never read a force above beta = 5 N"),
    ("{environment: {stiffness: [2.0e5, 2.0e5, 2.0e5]}, simulation_duration: 1.5, "
     + WIDE + "}", "bounced", 4, "the true contact was lost after the first contact"),
    ("{safety: {max_penetration: 0.001}}", "protective_stop", 3,
     "past safety.max_penetration = 0.001 m"),
    ("{controller: {kd: [1.0e5, 1.0e5, 1.0e5]}, " + WIDE + "}", "diverged", 1,
     "the loop diverged"),
])
def test_verdict_and_exit_code(text, verdict, code, reason, tmp_path):
    proc, summary = cli("paper_sim1", text, tmp_path / "out")
    assert proc.returncode == code, proc.stderr
    assert summary["verdict"] == verdict and reason in summary["verdict_reason"], summary
    last = proc.stdout.strip().splitlines()[-1]
    assert last.startswith(f"verdict: {verdict}")
    with np.load(tmp_path / "out" / "log.npz") as log:  # what ran is kept
        assert len(log["time"]) > 1
    assert (tmp_path / "out" / "tracking.png").exists()


def test_protective_stop_ends_the_run_at_the_trip(tmp_path):
    proc, summary = cli("paper_sim1", "{safety: {max_force: 56}}", tmp_path / "out")
    assert proc.returncode == 3
    stop = summary["protective_stop"]
    assert stop["limit"] == "max_force" and stop["value"] > 56.0
    assert 1.0 < stop["time_s"] < 1.1 and summary["sim_time_s"] == pytest.approx(
        stop["time_s"], abs=1e-3)  # the force command was removed and the run ended
    with np.load(tmp_path / "out" / "log.npz") as log:
        assert log["time"][-1] <= stop["time_s"] + 1e-9
        np.testing.assert_array_equal(log["protective_stop"][:3], [1.0, stop["time_s"], 1.0])


def test_ur10_protective_stop_ramps_the_speed_command_down(tmp_path):
    """The UR10's stop is speedl's: the velocity command at the trip ramped to
    zero at safety.stop_deceleration, then the run ends."""
    proc, summary = cli("ur10_aluminium_plate", "{safety: {max_force: 55}}",
                        tmp_path / "out")
    assert proc.returncode == 3, proc.stderr
    stop = summary["protective_stop"]
    assert stop["limit"] == "max_force"
    # A command of at most 0.25 m/s ramps down at 10 m/s^2 within 25 ms.
    assert stop["time_s"] < summary["sim_time_s"] <= stop["time_s"] + 0.03
    assert (tmp_path / "out" / "replay.html").exists()


# -- fuzzing over the schema's ranges --------------------------------------------

def log_uniform(lo, hi):
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: float(10 ** e))


def three(strategy):
    return st.lists(strategy, min_size=3, max_size=3)


@st.composite
def point_mass_overrides(draw):
    """A scenario_text for paper_sim1 drawn from the schema's ranges, kept
    short (at most a few thousand steps of the fastest sampler)."""
    fd = draw(three(st.floats(0.0, 100.0)))
    step = draw(log_uniform(1e-5, 1e-2))
    periods = {name: draw(st.one_of(st.just(step), log_uniform(step, 1e-2)))
               for name in ("sensor", "estimator")}
    fastest = min(step, *periods.values())
    over = {
        "simulation_duration": draw(st.floats(0.01, 1.0)) * min(1.5, 3000 * fastest),
        "log_period": step,
        "environment": {"stiffness": draw(three(log_uniform(1.0, 1e7))),
                        "damping": draw(three(st.floats(0.0, 1e3))),
                        "surface_position": draw(three(st.floats(-0.05, 0.05)))},
        "plant": {"mass": draw(log_uniform(1e-2, 1e4)),
                  "viscous_friction": draw(three(st.floats(0.0, 100.0))),
                  "initial_position": draw(three(st.floats(-0.05, 0.05))),
                  "initial_velocity": draw(three(st.floats(-1.0, 1.0))),
                  "time_step": step},
        "sensor": {"threshold": draw(st.floats(0.0, 0.99)) * math.sqrt(sum(f * f for f in fd)),
                   "noise_std": draw(three(st.floats(0.0, 5.0))),
                   "period": periods["sensor"],
                   "seed": draw(st.integers(0, 2**32 - 1)),
                   "lowpass_cutoff_hz": draw(st.floats(0.0, 0.5)) / periods["sensor"],
                   "bias": draw(three(st.floats(-5.0, 5.0))),
                   "bias_walk_std": draw(three(st.floats(0.0, 1.0))),
                   "quantum": draw(st.floats(0.0, 1.0)),
                   "range": draw(st.one_of(st.just(0.0), st.floats(101.0, 1e4))),
                   "spike_probability": draw(st.floats(0.0, 0.1)),
                   "spike_magnitude": draw(st.floats(0.0, 100.0)),
                   "dropout_probability": draw(st.floats(0.0, 0.5)),
                   "dropout_mode": draw(st.sampled_from(["stale", "nan"])),
                   "delay_samples": draw(st.integers(0, 20))},
        "estimator": {"_tag": draw(st.sampled_from(PER_AXIS_TAGS)),
                      "period": periods["estimator"],
                      "z0": [draw(log_uniform(1.0, 1e8)), draw(st.floats(0.0, 1e6))]},
        "controller": {"period": draw(st.one_of(st.just(0.0), log_uniform(1e-4, 1e-2))),
                       "mass": draw(log_uniform(1e-2, 1e3)),
                       "kp1": draw(three(log_uniform(1.0, 1e5))),
                       "kd": draw(three(log_uniform(1.0, 1e4))),
                       "kp2": draw(three(log_uniform(1e-2, 1e4))),
                       "bf": draw(three(log_uniform(1e-2, 1e4))),
                       "virtual_damping_gain": draw(three(log_uniform(1.0, 1e6))),
                       "max_virtual_damping": draw(three(log_uniform(1.0, 1e4))),
                       "desired_force": fd,
                       "implicit_damping": draw(st.booleans())},
        "task": {"approach": {"polynomial": [draw(st.lists(st.floats(-1.0, 1.0),
                                                             min_size=1, max_size=3))
                                               for _ in range(3)]}},
        "safety": {"max_force": draw(log_uniform(101.0 * math.sqrt(3), 1e9)),
                   "max_tip_speed": draw(log_uniform(0.01, 100.0)),
                   "max_penetration": draw(log_uniform(1e-4, 10.0))},
    }
    if over["estimator"]["_tag"] == "!BfgsWindowed":
        over["estimator"].update(anchor=draw(st.sampled_from(["newest", "mean"])),
                                 window=draw(st.integers(3, 60)))
    return json.dumps(over)  # JSON is YAML


@settings(max_examples=30, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(text=point_mass_overrides())
def test_no_accepted_point_mass_input_crashes_or_loses_what_ran(text, tmp_path_factory):
    check_accepted_input("paper_sim1", text, tmp_path_factory.mktemp("fuzz"))


@st.composite
def ur10_overrides(draw):
    fd = draw(st.floats(1.0, 150.0))
    return json.dumps({
        "simulation_duration": draw(st.floats(0.05, 0.6)),
        "sensor": {"threshold": draw(st.floats(0.0, 0.99)) * fd,
                   "noise_std": draw(three(st.floats(0.0, 2.0))),
                   "seed": draw(st.integers(0, 1000)),
                   "dropout_probability": draw(st.floats(0.0, 0.5)),
                   "dropout_mode": draw(st.sampled_from(["stale", "nan"]))},
        "estimator": {"_tag": draw(st.sampled_from(PER_AXIS_TAGS))},
        "controller": {"desired_force": [0.0, 0.0, fd],
                       "kp2": draw(three(log_uniform(1e-2, 1e3))),
                       "bf": draw(three(log_uniform(1.0, 1e4)))},
        "task": {"approach": {"speed": draw(log_uniform(1e-3, 0.3))}},
        "station": {"start_gap": draw(st.floats(0.0, 0.02))},
    })


@settings(max_examples=6, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(text=ur10_overrides())
def test_no_accepted_ur10_input_crashes_or_loses_what_ran(text, tmp_path_factory):
    check_accepted_input("ur10_aluminium_plate", text, tmp_path_factory.mktemp("fuzz"))


def check_accepted_input(name, text, out):
    """Refused with a one-line ScenarioError, or run to a verdict with its
    results written (a run that could not go on included)."""
    try:
        scenario = load_scenario(name, text)
    except ScenarioError as e:
        assert "\n" not in str(e)
        return
    from diagrams.ur10_station import ModelFileError, ReachError
    try:
        summary = run(scenario, name, out, progress=None)
    except SimulationError as e:
        assert e.verdict in ("diverged", "solver_failure"), e
        summary = json.loads((out / "summary.json").read_text())
        assert summary["verdict"] == e.verdict
    except (ReachError, ModelFileError, ScenarioError) as e:  # refused by the station
        assert "\n" not in str(e)
        return
    assert summary["verdict"] in VERDICTS
    written = json.loads((out / "summary.json").read_text())
    assert written["verdict"] == summary["verdict"]
    with np.load(out / "log.npz") as log:
        assert len(log["time"]) >= 1
    check_verdict_agrees_with_its_numbers(scenario, written)


def check_verdict_agrees_with_its_numbers(scenario, summary):
    """The verdict says what the summary's own numbers say: settled, the
    measured task force's last-second mean within the band of F_d along
    every direction, no contact loss and a contact a second before the end;
    bounced, a contact loss; not settled, none; no contact, no detection; a
    protective stop, its record; a failure, its message."""
    verdict, losses = summary["verdict"], summary["contact_losses"]
    detected = summary["detection_time_s"][0] is not None
    if verdict in ("diverged", "solver_failure"):
        assert summary["failure"]
        return
    if verdict == "protective_stop":
        assert summary["protective_stop"] is not None
        return
    assert summary["protective_stop"] is None
    if verdict == "no_contact":
        assert not detected and sum(losses) == 0
        return
    assert detected
    if verdict == "bounced":
        assert sum(losses) > 0
        return
    assert sum(losses) == 0
    if verdict == "settled":
        assert summary["sim_time_s"] - summary["detection_time_s"][0] >= SETTLE_WINDOW
        for mean, fd in zip(summary["force_measured_mean"], summary["force_desired"]):
            assert abs(mean - fd) <= max(FORCE_BAND * abs(fd), FORCE_FLOOR) * (1 + 1e-9), \
                (mean, fd)


def _stop_status(system, inputs, alert=None):
    from pydrake.systems.analysis import Simulator
    context = system.CreateDefaultContext()
    for name, value in inputs.items():
        system.GetInputPort(name).FixValue(context, value)
    if alert is not None:
        system.GetInputPort("alert").FixValue(context, [alert])
    status = Simulator(system, context).AdvanceTo(0.01)
    return status.reason(), system.GetOutputPort("status").Eval(context).copy()


@pytest.mark.parametrize("case", range(40))
def test_the_compiled_alert_trips_the_stop_exactly_where_the_monitor_alone_does(case):
    """ProtectiveStop (the monitor checked only where limit_alert says) and
    the monitor checking every sample trip on the same sample with the same
    status, on signals at the limits to the last digits, NaN dropouts and
    surfaces with and without an estimate."""
    from systems.protective_stop import ProtectiveStop
    rng = np.random.default_rng(case)
    limits = (100.0, 1.0, 0.01)
    near = lambda limit: limit * (1.0 + rng.choice([-1e-12, 0.0, 1e-12, -1e-3, 1e-3]))
    force = rng.normal(size=3)
    force *= near(limits[0]) / np.linalg.norm(force)
    if rng.random() < 0.2:
        force[:] = math.nan
    speed = rng.normal(size=3)
    speed *= near(limits[1]) / np.linalg.norm(speed)
    surface = rng.choice([0.02, math.nan, math.inf], size=3)
    has = rng.integers(0, 2, size=3).astype(float)
    position = np.where(has > 0.5, surface, 0.0) + near(limits[2])
    position[~np.isfinite(position)] = near(limits[2])
    inputs = {"measured_state": np.concatenate([position, speed]), "measured_force": force,
              "contact": [float(rng.integers(0, 2))], "surface_position": surface,
              "has_estimate": has, "command": [1.0, 2.0, 3.0]}
    alone = _stop_status(ProtectiveStopMonitor(*limits, period=1e-3), inputs, alert=1.0)
    wired = _stop_status(ProtectiveStop(*limits, period=1e-3, gate=False), inputs)
    assert alone[0] == wired[0]
    np.testing.assert_array_equal(alone[1], wired[1])
