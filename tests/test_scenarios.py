"""Every named scenario loads and runs for a short duration; overrides apply."""

import dataclasses as dc

import pytest

from diagrams.results import summarize
from diagrams.run import run, simulate
from diagrams.scenario import VerdictConfig, load_scenario, scenario_names


@pytest.mark.parametrize("name", scenario_names())
def test_named_scenario_runs_briefly(name):
    s = run(load_scenario(name, "{simulation_duration: 0.05}"), name, progress=None)
    assert s["sim_time_s"] == 0.05


# How every named scenario ends, whole (docs/named_scenarios.md): settled,
# or with the paper's fixed gains their overshoot, never not_settled,
# no_contact or bounced.
EXPECTED_VERDICTS = {
    "paper_sim1": "overshoot", "paper_sim2": "settled", "ur10_aluminium_plate": "overshoot",
    "ur10_aluminium_plate_scheduled": "settled", "ur10_balloon": "settled",
    "ur10_balloon_linear": "settled", "ur10_aluminium_plate_lagged": "overshoot",
    "point_mass_tilted_plane": "overshoot", "ur10_tilted_plate": "overshoot",
    "ur10_curved_surface": "settled", "point_mass_stiffness_map": "settled",
    "ur10_stiffness_map": "settled"}


def test_every_named_scenario_has_its_expected_verdict():
    assert set(EXPECTED_VERDICTS) == set(scenario_names())


@pytest.mark.parametrize("name", scenario_names())
def test_named_scenario_ends_with_its_verdict(name):
    scenario = load_scenario(name)
    closed, logs, wall = simulate(scenario)
    s = summarize(scenario, name, logs, wall, closed.directions, closed.truth)
    assert s["verdict"] == EXPECTED_VERDICTS[name], s["verdict_reason"]
    if s["verdict"] == "overshoot":  # the paper's gains, and nothing else, is the cause
        assert scenario.controller.gain_schedule == "paper"
        assert "so the loop's gains overshoot" in s["verdict_reason"]
        # Accepting any overshoot, the same run is settled.
        wide = dc.replace(scenario, verdict=VerdictConfig(max_overshoot=100.0))
        again = summarize(wide, name, logs, wall, closed.directions, closed.truth)
        assert again["verdict"] == "settled", again["verdict_reason"]


def test_scenario_text_overrides_nested_fields_and_keeps_the_rest():
    s = load_scenario("paper_sim1", "{environment: {stiffness: [1.0, 2.0, 3.0]}}")
    assert s.environment.stiffness == [1.0, 2.0, 3.0]
    assert s.environment.damping == [10.0, 10.0, 20.0]
    assert s.controller.desired_force == [10.0, 20.0, 50.0]


def test_sim2_inherits_sim1_and_overrides_what_the_paper_changes():
    s1, s2 = load_scenario("paper_sim1"), load_scenario("paper_sim2")
    assert s2.environment.stiffness == [500.0, 200.0, 100.0]
    assert s2.controller.kp2 == [1000.0, 500.0, 2000.0]
    assert s2.sensor.threshold == 1.0 and s2.estimator.z0 == [100.0, 0.0]
    assert s2.controller.kp1 == s1.controller.kp1
    assert s2.task == s1.task


def test_scenario_file(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("simulation_duration: 0.02\nsensor: {threshold: 2.0}\n")
    s = load_scenario(str(path))
    assert s.sensor.threshold == 2.0 and s.simulation_duration == 0.02


def test_cli_writes_results(tmp_path):
    TEXT = "{simulation_duration: 1.05, verdict: {max_overshoot: 1.0}}"
    import json
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    proc = subprocess.run(
        [sys.executable, str(root / "scripts" / "simulate.py"), "paper_sim1",
         "--scenario_text", TEXT, "--out", str(tmp_path)],
        capture_output=True, text=True, cwd=root)
    # Contact at 1.0 s leaves too little of the run to judge the force: the
    # run completed without settling, exit 4, and says so last (the paper's
    # gains' overshoot accepted here, so that it is not the verdict).
    assert proc.returncode == 4, proc.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["scenario"] == "paper_sim1" and summary["sim_time_s"] == 1.05
    assert summary["scenario_source"] == "paper_sim1"
    assert summary["scenario_text"] == TEXT
    recorded = load_scenario(str(tmp_path / "scenario.yaml"))  # every field, resolved
    assert recorded == load_scenario("paper_sim1", TEXT)
    assert summary["verdict"] == "not_settled"
    assert "k   =" in proc.stdout
    assert proc.stdout.splitlines()[-1].startswith("verdict: not_settled: contact began")
    assert (tmp_path / "log.npz").exists() and (tmp_path / "tracking.png").exists()


def test_a_named_scenario_is_read_once_per_change_of_the_file_and_copied(monkeypatch, tmp_path):
    import diagrams.scenario as scenario
    first = load_scenario("paper_sim2")
    first.environment.stiffness[0] = -1.0  # a caller's change stays in its copy
    assert load_scenario("paper_sim2").environment.stiffness[0] == 500.0
    changed = tmp_path / "scenarios.yaml"
    changed.write_text(scenario.SCENARIOS_FILE.read_text().replace(
        "stiffness: [500.0, 200.0, 100.0]", "stiffness: [400.0, 200.0, 100.0]"))
    monkeypatch.setattr(scenario, "SCENARIOS_FILE", changed)
    assert load_scenario("paper_sim2").environment.stiffness[0] == 400.0


def test_overridden_copies_then_validates():
    from diagrams.scenario import ScenarioError, overridden
    s = load_scenario("paper_sim1")
    t = overridden(s, "{safety: {period: 1.0}}")
    assert t.safety.period == 1.0 and s.safety.period != 1.0
    assert t.environment == s.environment
    with pytest.raises(ScenarioError, match="safety.period"):
        overridden(s, "{safety: {period: 3.0}}")
