"""A user's mistake: exit code 2 and one line naming the field, no traceback."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from diagrams.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]

BAD = [
    ("{foo: 1}", "foo"),
    ("{environment: {stifness: [1, 2, 3]}}", "environment.stifness"),
    ("{environment: {stiffness: abc}}", "environment.stiffness"),
    ("{environment: {stiffness: [1, 2, x]}}", "environment.stiffness[2]"),
    ("{environment: {stiffness: [1, 2]}}", "environment.stiffness"),
    ("{environment: {stiffness: [.nan, 2, 3]}}", "environment.stiffness[0]"),
    ("{environment: {stiffness: [-1, 2, 3]}}", "environment.stiffness[0]"),
    ("{environment: {damping: [1, .inf, 3]}}", "environment.damping[1]"),
    ("{sensor: {threshold: -1}}", "sensor.threshold"),
    ("{station: {mass: 0}}", "station.mass"),
    ("{controller: {mass: -2}}", "controller.mass"),
    ("{station: {time_step: 0}}", "station.time_step"),
    ("{estimator: {period: -0.001}}", "estimator.period"),
    ("{sensor: {period: 0}}", "sensor.period"),
    ("{estimator: {z0: [0, 0]}}", "estimator.z0[0]"),
    ("{estimator: {z0: [1000]}}", "estimator.z0"),
    ("{estimator: {mode: cumulative}}", "estimator.mode: unknown field of !BfgsCumulative"),
    ("{estimator: !BfgsWindowed {anchor: oldest}}", "estimator.anchor"),
    ("{estimator: {reject_repeated_readings: 3}}", "estimator.reject_repeated_readings"),
    ("{estimator: !Magic {}}", "estimator: unknown variant !Magic"),
    ("{estimator: {delta1: 0.7}}", "estimator.delta2"),
    ("{estimator: !BfgsWindowed {window: 2}}", "estimator.window"),
    ("{sensor: {delay_samples: 1.5}}", "sensor.delay_samples"),
    ("{simulation_duration: 0}", "simulation_duration"),
    ("{task: {approach: {polynomial: [[0, 1]]}}}", "task.approach.polynomial"),
    ("[1, 2", "scenario"),
    # Values that pass alone but cannot work.
    ("{estimator: {z0: [1.0e300, 0.0]}}", "estimator.z0[0]"),
    ("{estimator: {z0: [1000, 1.0e9]}}", "estimator.z0[1]"),
    ("{station: {mass: 1.0e-12}}", "station.mass"),
    ("{station: {time_step: 1.0e-9}}", "station.time_step"),
    ("{sensor: {threshold: 1.0e9}}", "sensor.threshold: must be below the desired force"),
    ("{sensor: {range: 20}}", "sensor.range"),
    ("{controller: {desired_force: [10, -20, 50]}}", "controller.desired_force[1]"),
    ("{log_period: 1.0e-6, simulation_duration: 100}", "log_period"),
    ("{safety: {max_force: 30}}", "safety.max_force: must be above"),
    ("{safety: {max_tip_speed: 0}}", "safety.max_tip_speed"),
    ("{safety: {max_penetration: -1}}", "safety.max_penetration"),
    ("{safety: {period: 1.0e-9}}", "safety.period"),
    ("{safety: {stop_deceleration: 0}}", "safety.stop_deceleration"),
    ("{station: {start_gap: 0.05}}", "station.start_gap: unknown field of !PointMass"),
    # Variants that do not go together.
    ("{station: !Ur10 {}}", "environment: must be !SurfaceModel on the !Ur10 station"),
    ("{environment: !TiltedPlane {}}", "task: must be !PressAndSlide on a !TiltedPlane"),
    ("{task: !PressAndSlide {}}", "estimator: must be !BfgsPlane with !PressAndSlide"),
    ("{task: {approach: !Straight {}}}", "task.approach: must be !Trajectory on the "
     "!PointMass station"),
    ("{task: !Slide {}}", "task: unknown variant !Slide (allowed: !Press, !PressAndSlide, "
                          "!RasterScan)"),
]

# Fields that cannot take effect on the UR10 station.
BAD_UR10 = [
    ("{environment: {stiffness: [1, 2, 3]}}", "environment.stiffness: must be a number"),
    ("{environment: !Surfaces {}}", "environment: must be !SurfaceModel on the !Ur10"),
    ("{station: {mass: 2.0}}", "station.mass: unknown field of !Ur10"),
    ("{task: {approach: !Trajectory {}}}", "task.approach: must be !Straight on the !Ur10"),
    ("{controller: {desired_force: [5, 0, 50]}}", "controller.desired_force[0]"),
    ("{controller: {desired_force: [0, 5, 50]}}", "controller.desired_force[1]"),
    ("{controller: {period: 0}}", "controller.period"),
    ("{environment: {rpy_deg: [0, 31, 0]}}", "environment.rpy_deg: the tilt"),
    ("{environment: {friction: 0.9}}", "environment.friction"),
    ("{station: {probe_tip: ball}, environment: {model: balloon}}",
     "station.probe_tip: the ball probe presses only"),
    ("{environment: {modulus: 1.0e6, stiffness: 1.0e4}}", "environment.stiffness: set it"),
]


@pytest.mark.parametrize("text,field", BAD_UR10)
def test_fields_that_cannot_apply_on_the_ur10_name_the_field(text, field):
    with pytest.raises(ScenarioError) as info:
        load_scenario("ur10_aluminium_plate", text)
    assert str(info.value).startswith(field), str(info.value)


@pytest.mark.parametrize("text,field", BAD)
def test_bad_override_names_the_field(text, field):
    with pytest.raises(ScenarioError) as info:
        load_scenario("paper_sim1", text)
    message = str(info.value)
    assert message.startswith(field), message
    assert "\n" not in message


@pytest.mark.parametrize("args", [
    ["paper_sim1", "--scenario_text", "{environment: {stiffness: [-5, 1, 1]}}"],
    ["paper_sim1", "--scenario_text", "{sensor: {threshold: -1}}"],
    ["no_such_scenario"],
])
def test_cli_exits_2_with_one_line(args, tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), *args,
                           "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("text, field", [
    ("{environment: {model: BAD}}", "environment.model: the model file"),
    ("{environment: {surface_position: [3.0, 0.0, 0.4]}}",
     "environment.surface_position: the tool cannot"),
])
def test_cli_model_errors_exit_2_with_one_line(text, field, tmp_path):
    bad = tmp_path / "bad.sdf"
    bad.write_text('<sdf version="1.7"><model name="x"><link name="a"><oops></model></sdf>')
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"),
                           "ur10_aluminium_plate", "--no-progress", "--scenario_text",
                           text.replace("BAD", str(bad))],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2
    lines = [l for l in proc.stderr.strip().splitlines() if not l.startswith("INFO")]
    assert len(lines) == 1 and lines[0].startswith(f"error: {field}"), proc.stderr


def test_a_solver_failure_exits_1_with_one_line_and_keeps_what_ran(tmp_path, monkeypatch,
                                                                  capsys):
    """Drake's Simulator stops (SAP can fail to converge, "The SAP solver
    failed to converge"; the failure is injected at t = 1.5 s, with Drake's
    message, so that the test does not depend on finding such a run): one
    line, exit 1, and what was simulated is written."""
    import runpy

    import diagrams.run

    class FailingSimulator(diagrams.run.Simulator):
        def AdvanceTo(self, t):
            if t > 1.5 + 1e-9:
                raise RuntimeError("The SAP solver failed to converge. Consider a smaller "
                                   "time step.\nDetails...")
            return super().AdvanceTo(t)

    monkeypatch.setattr(diagrams.run, "Simulator", FailingSimulator)
    main = runpy.run_path(str(ROOT / "scripts" / "simulate.py"))["main"]
    out = tmp_path / "out"
    assert main(["paper_sim1", "--no-progress", "--out", str(out)]) == 1
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0] == ("error: the simulation stopped at t = 1.5 s of 3 s: The SAP solver "
                        f"failed to converge; what ran is in {out}"), lines[0]
    assert captured.out.strip().splitlines()[-1] == "verdict: solver_failure"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sim_time_s"] == pytest.approx(1.5)
    assert summary["verdict"] == "solver_failure"
    assert summary["failure"] == lines[0][len("error: "):].split("; what ran")[0] + "."
    with np.load(out / "log.npz") as log:
        assert 1.49 < log["time"][-1] <= 1.5
