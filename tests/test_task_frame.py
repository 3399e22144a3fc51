"""Every run reports in its task's frame: the CLI lines, summary.json and the
figures of a plane task speak of the force along the true and the
estimated normal, the depth along it and the normal's error; contact
losses (the true force back to zero) apart from the reading's drops under
beta; and the loop is one for every station and task."""

import ast
import json
import subprocess
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest

from diagrams.figures import envelope, figures
from diagrams.loop import build_closed_loop
from diagrams.results import FORCE_BAND
from diagrams.scenario import Ur10, load_scenario
from diagrams.stations import make_station
from diagrams.tasks import AxisTask, PlaneTask, make_task

ROOT = Path(__file__).resolve().parents[1]

# Plane runs at tilts no test or page tunes for: the plate rolled and
# pitched, the point mass's plane rolled, pitched and yawed. The plane task
# runs the paper's fixed gains, whose first-contact overshoot is accepted
# here: what these judge is the force the run ends with.
ACCEPT = "verdict: {max_overshoot: 1.0}"
HELD_OUT = {
    "plate": ("ur10_tilted_plate", "{environment: {rpy_deg: [-12, 18, 0]}, " + ACCEPT + "}"),
    "plane": ("point_mass_tilted_plane",
              "{environment: {roll: -20, pitch: 10, yaw: 30}, " + ACCEPT + "}"),
}


def cli(name, text, out):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), name,
                           "--no-progress", "--scenario_text", text, "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc


@pytest.fixture(scope="module", params=list(HELD_OUT))
def held_out(request, tmp_path_factory):
    name, text = HELD_OUT[request.param]
    out = tmp_path_factory.mktemp(request.param)
    proc = cli(name, text, out)
    summary = json.loads((out / "summary.json").read_text())
    with np.load(out / "log.npz") as log:
        logs = {key: log[key] for key in log.files}
    return proc, summary, logs, out


def test_a_settled_plane_run_reports_its_final_task_force_within_the_band(held_out):
    proc, summary, logs, _ = held_out
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert summary["axes"] == ["n"]
    fd = summary["force_desired"][0]
    assert fd == pytest.approx(np.linalg.norm(load_scenario(
        summary["scenario"]).controller.desired_force))
    final = summary["force_final_mean"][0]
    assert abs(final - fd) <= FORCE_BAND * fd
    # The last second's mean of the true force along the true normal.
    t, n = logs["time"], logs["true_normal"]
    last = t >= t[-1] - 1.0
    if "contact_force_world" in logs:  # the UR10: the surface's force on the probe
        fn = np.sum(logs["contact_force_world"] * n, axis=1)
    else:  # the point mass: the mass's force on the plane
        fn = -np.sum(logs["true_force"] * n, axis=1)
    assert final == pytest.approx(fn[last].mean(), rel=1e-12)
    line = next(x for x in proc.stdout.splitlines() if "final task force" in x)
    assert "along the true normal n" in line
    printed = float(line.split("along the true normal n [")[1].split("]")[0])
    assert abs(printed - fd) <= FORCE_BAND * fd
    assert summary["contact_losses"] == [0] and summary["tilted_plane"]["contact_losses"] == 0


def test_a_plane_runs_figures_show_the_normal_force_and_the_normals_error(held_out):
    _, summary, logs, out = held_out
    assert {"tracking.png", "normal.png"} <= set(summary["figures"])
    assert all((out / name).exists() for name in summary["figures"])
    figs = figures(logs, summary, world_down_axes=("n",))
    try:
        force = figs["tracking.png"].axes[1]
        assert force.get_ylabel().startswith("F_n")
        lines = {line.get_label(): line for line in force.get_lines()}
        t = logs["time"]
        np.testing.assert_array_equal(lines["F true, along the true n"].get_ydata(),
                                      envelope(t, logs["task_force"][:, 0])[1])
        np.testing.assert_array_equal(lines["F measured, along the estimated n"].get_ydata(),
                                      envelope(t, logs["task_force_measured"][:, 0])[1])
        error = figs["normal.png"].axes[0]
        drawn = next(line for line in error.get_lines()
                     if line.get_label() == "the estimated normal's error")
        np.testing.assert_array_equal(drawn.get_ydata(),
                                      envelope(t, logs["normal_error_deg"][:, 0])[1])
        assert logs["normal_error_deg"][-1, 0] == pytest.approx(
            summary["tilted_plane"]["normal_error_deg"])
        progress = figs["normal.png"].axes[1]
        assert progress.get_ylabel() == "slide progress [mm]"
    finally:
        for fig in figs.values():
            plt.close(fig)
    # The true surface along the normal does not move as the contact point slides.
    pe = logs["task_true_surface_position"][:, 0]
    assert np.ptp(pe) < 1e-12 and pe[0] == pytest.approx(summary["truth"]["p_e"][0])
    assert logs["slide_progress"][-1, 0] > 0.02


def test_a_soft_contact_drops_its_reading_without_losing_contact(tmp_path):
    text = ("{environment: {stiffness: [150, 400, 900], damping: [2, 30, 5]}, "
            "controller: {gain_schedule: estimate}}")
    cli("paper_sim1", text, tmp_path)
    summary = json.loads((tmp_path / "summary.json").read_text())
    with np.load(tmp_path / "log.npz") as log:
        force, measured = log["true_force"], log["measured_force"]
    first = int(np.argmax(np.linalg.norm(measured, axis=1) > 0))
    assert np.all(force[first:] > 0)  # the true force never returns to zero
    assert summary["contact_losses"] == [0, 0, 0]
    assert all(d > 0 for d in summary["reading_drops"])
    assert summary["verdict"] != "bounced"


@pytest.mark.parametrize("name", ["paper_sim1", "point_mass_tilted_plane",
                                  "ur10_aluminium_plate", "ur10_tilted_plate"])
def test_one_loop_for_every_station_and_task(name):
    """The same systems, named alike, around every station; the task decides
    the frame and the logged signals."""
    scenario = load_scenario(name)
    station = make_station(scenario)
    task = make_task(scenario, station)
    plane = name in ("point_mass_tilted_plane", "ur10_tilted_plate")
    assert isinstance(task, PlaneTask if plane else AxisTask)
    closed = build_closed_loop(scenario)
    for system in ("station", "estimator", "controller", "desired_trajectory",
                   "desired_force", "protective_stop"):
        closed.diagram.GetSubsystemByName(system)
    assert closed.directions == (["n"] if plane else [["x", "y", "z"], ["z"]][
        isinstance(scenario.station, Ur10)])
    assert ("surface_normal" in closed.loop_logged) == plane
    for attribute in ("q0", "camera_target", "truth", "axes", "R_SW", "command",
                      "log_period", "logged", "world_down_axes", "start_tool_position"):
        assert getattr(closed.station, attribute) is not None, attribute


def test_simulate_writes_the_diagrams_graphviz_without_simulating(tmp_path):
    dot = tmp_path / "loop.dot"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), "paper_sim1",
                           "--graphviz", str(dot)], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    text = dot.read_text()
    assert text.startswith("digraph") and "protective_stop" in text and "estimator" in text
    assert "verdict" not in proc.stdout
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), "paper_sim1",
                           "--graphviz", str(tmp_path / "no" / "such" / "dir.dot")],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1 and "--graphviz" in proc.stderr


def _project_imports(path):
    """The project modules (diagrams, campaigns, systems, models) a file
    imports anywhere in it."""
    tree = ast.parse(path.read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            found |= {node.module, *(f"{node.module}.{a.name}" for a in node.names)}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
    return {name for name in found if name.split(".")[0] in FLOORS}


FLOORS = {"systems": 0, "models": 0, "diagrams": 1, "campaigns": 2}


def test_no_import_circle_and_no_floor_imports_a_higher_one():
    modules = {}
    for floor in FLOORS:
        for path in (ROOT / floor).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            modules[name.removesuffix(".__init__")] = path
    graph = {name: {m for m in _project_imports(path) if m in modules and m != name}
             for name, path in modules.items()}
    for name, deps in graph.items():
        for dep in deps:
            assert FLOORS[dep.split(".")[0]] <= FLOORS[name.split(".")[0]], (name, dep)
    done, path = set(), []

    def visit(name):
        assert name not in path or name.startswith("systems."), path + [name]
        if name in done or name in path:
            return
        path.append(name)
        for dep in sorted(graph[name]):
            visit(dep)
        path.pop()
        done.add(name)
    for name in sorted(graph):
        if not name.startswith("systems."):
            visit(name)


def test_the_scenario_schema_imports_no_system_but_its_constants():
    imported = _project_imports(ROOT / "diagrams" / "scenario.py")
    systems = {name for name in imported if name.startswith("systems.")}
    assert systems <= {"systems.bfgs_impedance_estimator",
                       "systems.bfgs_impedance_estimator.ANCHORS",
                       "systems.bfgs_impedance_estimator.MODES", "systems.hybrid_controller",
                       "systems.hybrid_controller.GAIN_SCHEDULES",
                       "systems.thresholded_force_sensor",
                       "systems.thresholded_force_sensor.DROPOUT_MODES"}, systems
