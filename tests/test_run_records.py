"""A run with an output folder records its scenario (scenario.yaml reruns it
bit for bit), and its figures can be read: titles and legends inside the
figure, every series inside its axes, p_fd only once k is fitted, the whole
run and its first contact, the UR10's task z plotted as a world height."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from diagrams.figures import figures
from diagrams.run import run, scenario_name, write_scenario
from diagrams.scenario import Ur10, load_scenario

ROOT = Path(__file__).resolve().parents[1]
TEXT = "{simulation_duration: 1.1, sensor: {noise_std: [0.1, 0.2, 0.3], seed: 4}}"


def simulate_cli(*args):
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), *args,
                           "--no-progress"], capture_output=True, text=True, cwd=ROOT,
                          timeout=300)


def test_a_run_reruns_bit_for_bit_from_its_scenario_yaml(tmp_path):
    first, again = tmp_path / "first", tmp_path / "again"
    proc = simulate_cli("paper_sim1", "--scenario_text", TEXT, "--out", str(first))
    assert proc.returncode == 4, proc.stderr  # contact at 1.0 s: too late to judge
    recorded = first / "scenario.yaml"
    proc = simulate_cli(str(recorded), "--out", str(again))
    assert proc.returncode == 4, proc.stderr
    assert proc.stdout.startswith("paper_sim1: ")  # the original name, not "scenario"
    with np.load(first / "log.npz") as a, np.load(again / "log.npz") as b:
        assert a.files == b.files
        for key in a.files:
            np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    one = json.loads((first / "summary.json").read_text())
    two = json.loads((again / "summary.json").read_text())
    assert (one["scenario"], one["scenario_source"], one["scenario_text"]) == (
        "paper_sim1", "paper_sim1", TEXT)
    assert (two["scenario"], two["scenario_source"], two["scenario_text"]) == (
        "paper_sim1", str(recorded), None)
    # The rerun records the same scenario, field for field.
    body = [line for line in recorded.read_text().splitlines() if not line.startswith("#")]
    assert body == [line for line in (again / "scenario.yaml").read_text().splitlines()
                    if not line.startswith("#")]
    assert load_scenario(str(recorded)) == load_scenario("paper_sim1", TEXT)


def test_scenario_yaml_holds_every_field_exactly(tmp_path):
    scenario = load_scenario("ur10_balloon")
    scenario.sensor.noise_std = [0.1 + 0.2, 1 / 3, math.pi * 1e-300]
    scenario.controller.desired_force = [0, 0, 7]  # integers from Python
    path = write_scenario(tmp_path / "s.yaml", scenario, "my run",
                          source="ur10_balloon", scenario_text="{a: 1}\n# not a comment")
    assert load_scenario(str(path)) == scenario
    assert scenario_name(str(path)) == "my run"
    text = path.read_text()
    for field in ("simulation_duration:", "threshold:", "stop_deceleration:", "hold_gain:",
                  "speed:", "station: !Ur10", "task: !Press", "estimator: !BfgsCumulative"):
        assert field in text  # defaults too: every field, every variant's tag
    plain = tmp_path / "mine.yaml"
    plain.write_text("simulation_duration: 0.02\n")
    assert scenario_name(str(plain)) == "mine"
    assert scenario_name("paper_sim2") == "paper_sim2"


def test_a_failed_run_records_its_scenario(tmp_path):
    text = "{safety: {max_penetration: 0.001}}"
    summary = run(load_scenario("paper_sim1", text), "paper_sim1", tmp_path, progress=None,
                  source="paper_sim1", scenario_text=text)
    assert summary["verdict"] == "protective_stop"
    assert load_scenario(str(tmp_path / "scenario.yaml")) == load_scenario("paper_sim1", text)


# -- figures -----------------------------------------------------------------------

RUNS = {  # key: (scenario, overrides)
    "sim1": ("paper_sim1", "{simulation_duration: 1.6}"),
    "stop": ("paper_sim1", "{safety: {max_penetration: 0.001}}"),
    "plate": ("ur10_aluminium_plate", "{simulation_duration: 1.5}"),
    "plane": ("point_mass_tilted_plane", "{simulation_duration: 1.5}"),
}


@pytest.fixture(scope="module", params=list(RUNS))
def drawn(request, tmp_path_factory):
    name, text = RUNS[request.param]
    out = tmp_path_factory.mktemp(request.param)
    scenario = load_scenario(name, text)
    summary = run(scenario, name, out, progress=None)
    plane = {"normal.png"} if request.param == "plane" else set()
    assert set(summary["figures"]) == {"estimates.png", "surface_position.png",
                                       "tracking.png"} | plane
    summary = json.loads((out / "summary.json").read_text())
    with np.load(out / "log.npz") as log:
        logs = {key: log[key] for key in log.files}
    down = ("z",) if isinstance(scenario.station, Ur10) else ("n",) if plane else ()
    figs = figures(logs, summary, max(0.06, 100 * scenario.estimator.period), down)
    for fig in figs.values():
        fig.canvas.draw()
    yield request.param, logs, summary, figs
    import matplotlib.pyplot as plt
    for fig in figs.values():
        plt.close(fig)


def inside(extent, box, slack=1.0):
    return (extent.x0 >= box.x0 - slack and extent.y0 >= box.y0 - slack
            and extent.x1 <= box.x1 + slack and extent.y1 <= box.y1 + slack)


def test_titles_and_legends_lie_inside_the_figure(drawn):
    _, _, summary, figs = drawn
    for name, fig in figs.items():
        renderer = fig.canvas.get_renderer()
        title = fig._suptitle
        assert title is not None and title.get_text().replace("\n", " ").startswith(
            summary["scenario"])
        assert inside(title.get_window_extent(renderer), fig.bbox), name
        for legend in fig.legends:
            assert inside(legend.get_window_extent(renderer), fig.bbox), name
        for ax in fig.axes:
            assert inside(ax.get_tightbbox(renderer), fig.bbox, slack=2.0), name


def test_every_series_lies_inside_its_axes(drawn):
    _, _, _, figs = drawn
    for name, fig in figs.items():
        for ax in fig.axes:
            lo, hi = ax.get_ylim()
            for line in ax.get_lines():
                if line.get_transform() is ax.get_xaxis_transform(which="grid"):
                    continue  # a vertical line: its y spans the axes
                y = np.asarray(line.get_ydata(), float)
                y = y[np.isfinite(y)]
                assert np.all((y >= lo) & (y <= hi)), (name, ax.get_title(), line.get_label())


def test_the_whole_run_and_the_first_contact_are_shown(drawn):
    _, logs, summary, figs = drawn
    for name in ("estimates.png", "surface_position.png"):
        titles = [ax.get_title() for ax in figs[name].axes]
        assert any(t.endswith("whole run") for t in titles)
        assert any(t.endswith("first contact") for t in titles)
        whole = next(ax for ax in figs[name].axes if ax.get_title().endswith("whole run"))
        x = np.concatenate([np.asarray(line.get_xdata(), float)
                            for line in whole.get_lines() if len(line.get_xdata()) > 2])
        assert x.min() == logs["time"][0] and x.max() == logs["time"][-1]


def test_p_fd_is_drawn_only_once_k_is_fitted(drawn):
    _, logs, summary, figs = drawn
    k, t = logs["task_stiffness"], logs["time"]
    for name in ("surface_position.png", "tracking.png"):
        for ax in figs[name].axes:
            axis = ax.get_subplotspec().colspan.start
            fitted = np.flatnonzero(k[:, axis] != k[0, axis])  # the prior held until then
            for line in ax.get_lines():
                if line.get_label().startswith("p_fd"):
                    x = np.asarray(line.get_xdata(), float)
                    shown = x[np.isfinite(np.asarray(line.get_ydata(), float))]
                    if len(shown):
                        assert len(fitted) and shown[0] >= t[fitted[0]], name


def test_the_ur10_task_z_is_plotted_as_a_world_height(drawn):
    which, logs, summary, figs = drawn
    ax = figs["tracking.png"].axes[0]
    if which == "plane":
        assert ax.get_ylabel() == "height along n [mm]"
        return
    if which != "plate":
        assert ax.get_ylabel() == "x [mm]"
        return
    assert ax.get_ylabel() == "tip height, world z [mm]"
    tool = next(line for line in ax.get_lines() if line.get_label() == "p, the tool")
    np.testing.assert_array_equal(tool.get_ydata(), -1e3 * logs["state"][:, 2])
    # Pressing into the plate goes down the page: the tool ends below where it started.
    y = np.asarray(tool.get_ydata())
    assert y[-1] < y[0]
    assert -1e3 * summary["truth"]["p_e"][0] == pytest.approx(420.0)
