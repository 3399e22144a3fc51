"""System tests of the experiments' station: a UR10 in a MultibodyPlant with
hydroelastic contact, through Drake's Simulator."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from campaigns.studies.replay_image import chromium
from campaigns.studies.replay_image import screenshot as render
from diagrams.results import summarize
from diagrams.run import run, simulate, start_meshcat
from diagrams.scenario import ScenarioError, load_scenario
from diagrams.ur10_station import ReachError, Ur10Station

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    out = tmp_path_factory.mktemp("ur10_plate")
    summary = run(load_scenario("ur10_aluminium_plate"), "ur10_aluminium_plate", out,
                  progress=None)
    return summary, np.load(out / "log.npz"), out


@pytest.fixture(scope="module")
def balloon():
    scenario = load_scenario("ur10_balloon")
    station, logs, wall = simulate(scenario)  # (no files, no replay)
    return summarize(scenario, "ur10_balloon", logs, wall, station.axes, station.truth), logs


@pytest.fixture(scope="module")
def balloon_linear():
    return run(load_scenario("ur10_balloon_linear"), "ur10_balloon_linear", progress=None)


def test_plate_truth_is_the_hydroelastic_law(plate):
    truth = plate[0]["truth"]
    law = truth["law"]
    assert truth["k"][0] == pytest.approx(law["E"] * law["A"] / law["H"])
    assert truth["b"][0] == pytest.approx(0.002 * truth["k"][0])  # sap: tau k
    assert truth["p_e"][0] == pytest.approx(-0.42)  # the surface, task z = -world z
    # The 100 mm deep law: the plate pushes back up to k H before the probe
    # punches through, and that is at least 300 N.
    assert law["H"] == pytest.approx(0.1) and law["depth"] == pytest.approx(0.1)
    assert truth["capacity"][0] == pytest.approx(truth["k"][0] * law["H"])
    assert truth["capacity"][0] >= 300.0


def test_plate_lateral_force_stays_small(plate):
    # Only the probe's face touches: no side walls inside the plate, so the
    # true task x and y force is the face's friction at most (mu F = 0.5 N).
    s, log, _ = plate
    last = log["time"] >= log["time"][-1] - 2.0
    assert np.all(np.std(log["true_force"][last, :2], axis=0) <= 0.5)
    assert np.std(log["true_force"][last, 2]) <= 0.5


def test_plate_identifies_k_and_the_surface(plate):
    s = plate[0]
    assert s["axes"] == ["z"]
    assert s["estimate"]["k"][0] == pytest.approx(s["truth"]["k"][0], rel=0.10)
    assert s["estimate"]["p_e"][0] == pytest.approx(s["truth"]["p_e"][0], abs=1e-3)


def test_plate_force_within_5_percent_2_s_after_detection_and_no_bounce(plate):
    s, log, _ = plate
    det = s["detection_time_s"][0]
    after = log["time"] >= det + 2.0
    assert after.any()
    np.testing.assert_allclose(log["true_force"][after, 2], 50.0, rtol=0.05)
    assert s["reading_drops"] == [0]


def test_linear_balloon_is_detected_at_its_surface_and_settles(balloon_linear):
    s = balloon_linear
    assert s["force_final"][0] == pytest.approx(10.0, rel=0.05)
    assert s["reading_drops"] == [0]
    assert s["verdict"] == "settled", s["verdict_reason"]
    # The damping force at first touch (20.7 N s/m x 0.03 m/s = 0.62 N) is
    # above beta = 0.5 N: detection is within a millimetre of the surface.
    assert s["detection_position"][0] == pytest.approx(s["truth"]["p_e"][0], abs=1e-3)


def test_balloon_is_detected_past_its_surface_and_settles_at_10_newtons(balloon):
    s, log = balloon
    assert s["truth"]["law"]["shape"] == "sphere"
    assert s["force_final"][0] == pytest.approx(10.0, rel=0.05)
    # No force and no damping at first touch: the noisy sensor crosses beta
    # millimetres past the surface (task z is down), before the law's 0.5 N
    # at 10 mm.
    past = s["detection_position"][0] - s["truth"]["p_e"][0]
    assert 1e-3 < past < 0.012
    # The contact flag drops only while the true force is still about beta
    # (noise around the threshold), never once the press has built up.
    det = int(np.argmax(log["measured_force"][:, 2] != 0.0))
    touching = log["measured_force"][det:, 2] != 0.0
    lost = np.flatnonzero(touching[:-1] & ~touching[1:]) + det + 1
    assert len(lost) == s["reading_drops"][0]
    assert np.all(log["true_force"][lost, 2] < 1.0)


def test_desired_force_beyond_half_the_capacity_is_refused():
    scenario = load_scenario("ur10_aluminium_plate")
    scenario.controller.desired_force = [0.0, 0.0, 480.0]  # capacity 942 N
    with pytest.raises(ReachError, match=r"controller.desired_force\[2\]: must be at most "
                                         r"471.2 N, half the aluminium_plate model's "
                                         r"capacity of 942.5 N"):
        Ur10Station(scenario)
    scenario.controller.desired_force = [0.0, 0.0, 470.0]
    assert Ur10Station(scenario).truth["capacity"][0] == pytest.approx(942.48, abs=0.01)


def test_desired_force_beyond_the_balloon_is_refused_with_one_line():
    r = subprocess.run([sys.executable, str(ROOT / "scripts/simulate.py"),
                        "ur10_balloon", "--no-progress", "--scenario_text",
                        "{controller: {desired_force: [0, 0, 20]}}"],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 2
    assert r.stdout == ""
    (line,) = r.stderr.strip().splitlines()
    assert line.startswith("error: controller.desired_force[2]: must be at most 13.91 N")


@pytest.mark.parametrize("name, stiffness", [("ur10_aluminium_plate", 1.2e4),
                                             ("ur10_balloon_linear", 500.0),
                                             ("ur10_balloon", 300.0)])
def test_environment_stiffness_sets_k(name, stiffness):
    station = Ur10Station(load_scenario(
        name, f"{{environment: {{stiffness: {stiffness}}}}}"))
    truth = station.truth
    law = truth["law"]
    # The modulus is derived from the geometry (tests/test_calibration.py
    # measures the k it gives by pressing): the secant F_d / x_F.
    assert truth["k"][0] == pytest.approx(stiffness, rel=1e-9)
    assert law["press_depth"] == pytest.approx(10.0 / stiffness if "balloon" in name
                                               else 50.0 / stiffness, rel=1e-9)
    if law["shape"] == "box":
        assert law["E"] == pytest.approx(stiffness * law["H"] / law["A"], rel=1e-12)
        assert truth["capacity"][0] == pytest.approx(stiffness * law["H"])
    else:  # F(R) = pi E R^2 / 3 under a face covering the sphere
        assert truth["capacity"][0] == pytest.approx(np.pi * law["E"] * law["R"]**2 / 3,
                                                     rel=1e-4)


@pytest.mark.parametrize("text, message", [
    ("{environment: {stiffness: 1.0e4, modulus: 1.0e6}}",
     "environment.stiffness: set it or environment.modulus, not both"),
    ("{environment: {stiffness: -1.0}}",
     r"environment.stiffness: must be a finite number in \[0, 1e\+07\]"),
    ("{environment: {stiffness: 2500.0}}",
     r"environment.stiffness: must be 0 \(keep the model's\) or in \[3000, 1e\+07\] "
     r"N/m on the aluminium_plate"),
])
def test_environment_stiffness_is_validated(text, message):
    with pytest.raises(ScenarioError, match=message):
        load_scenario("ur10_aluminium_plate", text)
    # The balloon has no lower bound but zero.
    load_scenario("ur10_balloon", "{environment: {stiffness: 100.0}}")


def test_surface_out_of_reach_is_refused():
    with pytest.raises(ReachError, match="environment.surface_position"):
        run(load_scenario("ur10_aluminium_plate",
                          "{environment: {surface_position: [3.0, 0.0, 0.4]}, "
                          "simulation_duration: 0.01}"), progress=None)


def screenshot(html, png, tmp_path):
    del tmp_path  # the renderer makes its own browser profile
    from matplotlib.image import imread
    return imread(render(html, png))[..., :3]


@pytest.mark.skipif(chromium() is None, reason="needs Debian's chromium-headless-shell "
                    "(.ci/run installs it)")
def test_replay_shows_the_robot(plate, tmp_path):
    _, _, out = plate
    summary = json.loads((out / "summary.json").read_text())
    assert summary["replay"] == "replay.html"
    empty = tmp_path / "empty.html"
    empty.write_text(start_meshcat().StaticHtml())
    robot = screenshot(out / "replay.html", tmp_path / "robot.png", tmp_path)
    blank = screenshot(empty, tmp_path / "empty.png", tmp_path)
    changed = np.abs(robot - blank).max(axis=2) > 0.1
    assert changed.mean() > 0.05, f"only {changed.mean():.1%} of the pixels differ"


def meshcat_cli(*args, stdin=subprocess.DEVNULL):
    return subprocess.Popen(
        [sys.executable, str(ROOT / "scripts/simulate.py"), "ur10_balloon",
         "--meshcat", "--no-progress", "--scenario_text", "{simulation_duration: 0.3}", *args],
        stdin=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)


def test_meshcat_without_out_keeps_a_replay_and_does_not_wait_without_a_terminal():
    proc = meshcat_cli()
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == 4, err  # 0.3 s: the tip is still above the balloon
    assert "Traceback" not in err
    line = next(line for line in out.splitlines() if "replay.html go to" in line)
    kept = Path(line.split(" go to ", 1)[1].strip())
    try:
        assert (kept / "replay.html").is_file() and (kept / "scenario.yaml").is_file()
        assert json.loads((kept / "summary.json").read_text())["replay"] == "replay.html"
        assert "not waiting" in err and "press Enter" not in out
    finally:
        shutil.rmtree(kept, ignore_errors=True)


def test_meshcat_prompt_ends_quietly_at_end_of_input(tmp_path):
    import os
    import pty
    master, slave = pty.openpty()  # a terminal on stdin: the run waits for Enter
    try:
        proc = meshcat_cli("--out", str(tmp_path), stdin=slave)
        os.close(slave)
        os.write(master, b"\x04")  # Ctrl-D: end of input
        out, err = proc.communicate(timeout=180)
    finally:
        os.close(master)
    assert proc.returncode == 4, err
    assert "press Enter to quit" in out and "Traceback" not in err
    assert out.splitlines()[-1].startswith("verdict: no_contact")
    assert (tmp_path / "replay.html").is_file()


def test_both_experiments_settle(plate, balloon):
    # The plate's force settles; with the paper's fixed gains it peaks 19 %
    # over F_d first, which its verdict names.
    assert plate[0]["verdict"] == "overshoot", plate[0]["verdict_reason"]
    assert plate[0]["force_settling_time_s"][0] is not None
    # The balloon's force settles; its verdict counts the flag's drops
    # around beta just after detection (above).
    assert balloon[0]["force_settling_time_s"][0] is not None
