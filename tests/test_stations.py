"""The stations are sub-diagrams with named ports, and the loop stands outside
them, connected to those ports by name."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from diagrams.point_mass_station import PointMassStation
from diagrams.run import build_station
from diagrams.scenario import load_scenario
from diagrams.ur10_station import Ur10Station

LOOP = {"estimator", "controller", "desired_trajectory", "desired_force", "protective_stop"}


def port_names(system):
    return ([system.get_input_port(i).get_name() for i in range(system.num_input_ports())],
            [system.get_output_port(i).get_name() for i in range(system.num_output_ports())])


def subsystem_names(diagram):
    return {s.get_name() for s in diagram.GetSystems()}


def test_point_mass_station_ports():
    station = PointMassStation(load_scenario("paper_sim1"))
    assert port_names(station) == (
        ["control_force"], ["measured_state", "measured_force", "contact", "true_force"])
    assert subsystem_names(station) == {"plant", "force_sensor"}


def test_ur10_station_ports():
    station = Ur10Station(load_scenario("ur10_aluminium_plate"))
    assert port_names(station) == (
        ["velocity_command"],
        ["measured_state", "measured_force", "contact", "true_force", "arm_state",
         "arm_desired_state", "contact_results", "query_object", "body_poses"])
    assert {"plant", "scene_graph", "wrist_force", "tool_state", "force_sensor", "speedl",
            "gravity_compensation"} <= subsystem_names(station)
    assert station.GetOutputPort("arm_state").size() == 12


@pytest.mark.parametrize("name", ["paper_sim1", "ur10_aluminium_plate"])
def test_the_loop_stands_outside_the_station(name):
    loop = build_station(load_scenario(name))
    names = subsystem_names(loop.diagram)
    assert "station" in names and LOOP <= names
    assert not LOOP & subsystem_names(loop.station)
    assert loop.diagram.GetSubsystemByName("station") is loop.station


def test_point_mass_station_runs_alone():
    """What a driver standing in for the station would be asked: a force in,
    the state and the sensor's reading out."""
    scenario = load_scenario("paper_sim1")
    station = PointMassStation(scenario)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    station.initialize(context)
    assert station.GetOutputPort("contact").Eval(context)[0] == 0.0  # in free space
    station.GetInputPort("control_force").FixValue(context, [0.0, 0.0, 20.0])
    simulator.AdvanceTo(3.0)
    p = station.GetOutputPort("measured_state").Eval(context)[:3]
    assert p[2] > scenario.environment.surface_position[2]  # pressed into the surface
    assert station.GetOutputPort("contact").Eval(context)[0] == 1.0
    np.testing.assert_array_equal(station.GetOutputPort("measured_force").Eval(context),
                                  station.GetOutputPort("true_force").Eval(context))
    assert station.GetOutputPort("true_force").Eval(context)[2] == pytest.approx(20.0, rel=0.05)


def test_a_sampled_point_mass_controller_sends_the_station_a_force():
    """With controller.period > 0 the point-mass station still takes the
    controller's control_force (its velocity_command is the UR10's); the
    protective stop watches it (a force command is removed by ending the run
    at the trip, so it reaches the plant ungated)."""
    loop = build_station(load_scenario("paper_sim1", "{controller: {period: 2.0e-4}}"))
    stop = loop.diagram.GetSubsystemByName("protective_stop")
    controller = loop.diagram.GetSubsystemByName("controller")
    connections = loop.diagram.connection_map()
    force = (controller, controller.GetOutputPort("control_force").get_index())
    assert connections[(loop.station, loop.station.GetInputPort("control_force").get_index())] \
        == force
    assert connections[(stop, stop.GetInputPort("command").get_index())] == force


def test_the_ur10_speed_command_passes_the_protective_stop():
    loop = build_station(load_scenario("ur10_aluminium_plate"))
    stop = loop.diagram.GetSubsystemByName("protective_stop")
    controller = loop.diagram.GetSubsystemByName("controller")
    connections = loop.diagram.connection_map()
    assert connections[(loop.station,
                        loop.station.GetInputPort("velocity_command").get_index())] \
        == (stop, stop.GetOutputPort("command").get_index())
    assert connections[(stop, stop.GetInputPort("command").get_index())] \
        == (controller, controller.GetOutputPort("velocity_command").get_index())
