"""The loop with every compiled system swapped in at once (the point-mass
plant, the sensor, the controller, the plane controller and the protective
stop's monitor) against the loop as built: every logged signal identical."""

import pytest

import diagrams.force_sensor as force_sensor
import diagrams.point_mass_station as point_mass_station
import diagrams.tasks as tasks
import systems.protective_stop as protective_stop
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems import compiled
from test_compiled_hybrid_controller import same_bits


def swap_in_compiled(monkeypatch):
    for module, name, system in (
            (point_mass_station, "PointMassPlant", compiled.PointMassPlant),
            (force_sensor, "make_force_sensor", compiled.make_force_sensor),
            (tasks, "make_hybrid_controller", compiled.make_hybrid_controller),
            (tasks, "PlaneHybridController", compiled.PlaneHybridController),
            (protective_stop, "ProtectiveStopMonitor", compiled.ProtectiveStopMonitor)):
        monkeypatch.setattr(module, name, system)


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{sensor: {noise_std: [0.1, 0.1, 0.1], seed: 1, lowpass_cutoff_hz: 50.0, "
                   "delay_samples: 2}, simulation_duration: 1.5}"),
    ("paper_sim2", "{controller: {gain_schedule: estimate}, simulation_duration: 1.0}"),
    ("ur10_aluminium_plate", "{simulation_duration: 1.0}"),
], ids=["sim1-noisy", "sim2-estimate", "ur10-plate"])
def test_the_compiled_loop_logs_what_the_loop_logs(monkeypatch, name, text):
    scenario = load_scenario(name, text)
    _, built, _ = simulate(scenario)
    swap_in_compiled(monkeypatch)
    _, swapped, _ = simulate(scenario)
    assert set(built) == set(swapped)
    for key in built:
        assert same_bits(built[key], swapped[key]), key
