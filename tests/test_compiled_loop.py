"""The loop with the compiled systems (systems.compiled), which a point-mass
station's loop and the UR10 station run by default, against the loop with
the Python reference systems they mirror (diagrams.implementations): every
logged signal identical, on every point-mass named scenario and the UR10
plates (their log.npz), and with every compiled loop system swapped in at
once into the reference loop, the UR10's too."""

import numpy as np
import pytest

import diagrams.estimators as estimators
import diagrams.force_sensor as force_sensor
import diagrams.point_mass_station as point_mass_station
import diagrams.tasks as tasks
import systems.protective_stop as protective_stop
from diagrams.implementations import log_differences, python_references
from diagrams.run import build_station, simulate
from diagrams.scenario import BfgsCumulative, load_scenario
from scripts.check_compiled_logs import point_mass_names, run_both
from systems import _drake_systems, compiled
from test_compiled_hybrid_controller import same_bits

def swap_in_compiled(monkeypatch):
    for module, name, system in (
            (point_mass_station, "PointMassPlant", compiled.PointMassPlant),
            (force_sensor, "make_force_sensor", compiled.make_force_sensor),
            (tasks, "make_hybrid_controller", compiled.make_hybrid_controller),
            (tasks, "PlaneHybridController", compiled.PlaneHybridController),
            (protective_stop, "ProtectiveStopMonitor", compiled.ProtectiveStopMonitor)):
        monkeypatch.setattr(module, name, system)
    monkeypatch.setitem(estimators.SYSTEMS, BfgsCumulative,
                        lambda **kw: compiled.BfgsImpedanceEstimator(mode="cumulative", **kw))


@pytest.mark.usefixtures("python_loop")
@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{sensor: {noise_std: [0.1, 0.1, 0.1], seed: 1, lowpass_cutoff_hz: 50.0, "
                   "delay_samples: 2}, simulation_duration: 1.5}"),
    ("paper_sim2", "{controller: {gain_schedule: estimate}, simulation_duration: 1.0}"),
    ("ur10_aluminium_plate", "{simulation_duration: 1.0}"),
], ids=["sim1-noisy", "sim2-estimate", "ur10-plate"])
def test_the_compiled_systems_swapped_in_log_what_the_reference_loop_logs(monkeypatch, name,
                                                                          text):
    scenario = load_scenario(name, text)
    _, built, _ = simulate(scenario)
    swap_in_compiled(monkeypatch)
    _, swapped, _ = simulate(scenario)
    assert set(built) == set(swapped)
    for key in built:
        assert same_bits(built[key], swapped[key]), key


def system(diagram, path):
    for name in path.split("/"):
        diagram = diagram.GetSubsystemByName(name)
    return diagram


def is_compiled(s):
    return type(s).__module__ == _drake_systems.__name__


@pytest.mark.parametrize("name", ["paper_sim1", "point_mass_tilted_plane",
                                  "ur10_aluminium_plate", "ur10_tilted_plate"])
def test_a_point_mass_loop_runs_the_compiled_systems_by_default(name):
    """The plant (not the tilted plane's), the sensor, the controller, the
    stop's monitor and the estimator (the cumulative one, the plane one) on
    the point-mass station; on the UR10 the station's own systems and the
    cumulative estimator (its loop's sensor, controller, monitor and plane
    estimator as they were)."""
    scenario = load_scenario(name)
    point_mass = name.startswith(("paper", "point_mass"))
    ur10 = not point_mass
    expected = {"estimator": point_mass or name == "ur10_aluminium_plate",
                "controller": point_mass,
                "protective_stop/monitor": point_mass,
                "station/plant": name == "paper_sim1", "station/force_sensor": point_mass}
    if ur10:
        expected.update({f"station/{path}": True for path in (
            "wrist_force", "tool_state", "speedl/sampler", "gravity_compensation")})
        expected["contact_force"] = True
    default = build_station(scenario).diagram
    with python_references():
        reference = build_station(scenario).diagram
    for path, compiled_here in expected.items():
        assert is_compiled(system(default, path)) == compiled_here, path
        assert not is_compiled(system(reference, path)), path


def test_every_point_mass_named_scenario_writes_the_reference_loops_log(tmp_path):
    """log.npz (every logged signal and the control mode) of each point-mass
    named scenario, cut to 1.2 s (contact and the first fits; the tilted
    plane's approach, press and the geometric normal's acceptance), with the
    compiled systems and with the Python ones (scripts/check_compiled_logs.py
    runs them whole): on a plane task until the geometric normal is accepted,
    from which the plane fit's normal is the same to rounding only
    (tests/test_compiled_plane_estimator.py)."""
    names = point_mass_names()
    assert {"paper_sim1", "paper_sim2", "point_mass_tilted_plane"} <= set(names)
    for name in names:
        scenario = load_scenario(name, "{simulation_duration: 1.2}")
        logs, _ = run_both(name, scenario, tmp_path / name)
        end = accepted_normal(logs["python"])
        assert not log_differences(*({key: log[key][:end] for key in log}
                                     for log in (logs["compiled"], logs["python"]))), name
        assert logs["python"]["time"][-1] > 1.19  # it ran to the end


@pytest.mark.parametrize("name, text", [
    ("ur10_aluminium_plate", "{}"),
    ("ur10_tilted_plate", "{simulation_duration: 2.0}"),
], ids=["plate", "tilted-plate-2s"])
def test_the_ur10_plates_write_the_reference_loops_log(tmp_path, name, text):
    """log.npz of the UR10 plate (whole) and tilted plate (its approach,
    contact and the start of the slide) with the station's compiled systems
    and with the Python ones."""
    scenario = load_scenario(name, text)
    logs, _ = run_both(name, scenario, tmp_path / name)
    assert not log_differences(logs["compiled"], logs["python"]), name
    assert logs["python"]["time"][-1] > scenario.simulation_duration - 0.01
    assert np.abs(logs["python"]["true_force"]).max() > 5.0  # it pressed


def accepted_normal(log):
    """The first sample of a plane task's log with the geometric normal
    accepted (its length if none; None without a plane task)."""
    if "has_surface_normal" not in log:
        return None
    accepted = log["has_surface_normal"][:, 0] > 0.5
    return int(np.argmax(accepted)) if accepted.any() else len(accepted)


def test_log_differences_say_where_logs_differ():
    a = {"x": np.array([0.0, 1.0, np.nan]), "y": np.zeros(2), "only_a": np.zeros(1)}
    b = {"x": np.array([-0.0, 1.0, np.nan]), "y": np.zeros(3)}
    lines = log_differences(a, b)
    assert lines[0] == "only_a: only in the first"
    assert lines[1].startswith("x: 1 of 3 entries differ, the first at flat index 0")
    assert lines[2].startswith("y: shape (2,)")
    assert log_differences(a, dict(a)) == []
