"""A scenario's closed loop as one Drake diagram: its station (a sub-diagram
named "station": diagrams/point_mass_station.py or diagrams/ur10_station.py)
and, outside it, the loop of diagrams/contact_loop.py, connected to the
station's ports by name, and the loggers."""

import dataclasses as dc

import numpy as np
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.primitives import VectorLogSink

from diagrams.contact_loop import add_contact_loop, add_loggers
from diagrams.point_mass_station import PointMassStation
from diagrams.scenario import approach_speed
from diagrams.ur10_station import Ur10Station

# What every run logs: name -> (system name, output port name). The loop's
# signals are logged together (one multiplexed logger) every log_period on
# the point mass, every controller period on the UR10; the estimator's once
# per estimator period (they change no more often).
LOOP_LOGGED = {
    "point_mass": {
        "state": ("station", "measured_state"),
        "true_force": ("station", "true_force"),
        "measured_force": ("station", "measured_force"),
        "control_force": ("controller", "control_force"),
    },
    "ur10": {
        "state": ("station", "measured_state"),
        "true_force": ("station", "true_force"),
        "measured_force": ("station", "measured_force"),
        "control_force": ("controller", "control_force"),
        "velocity_command": ("controller", "velocity_command"),
    },
}


@dc.dataclass
class ClosedLoop:
    """A built diagram and what a run needs of it: its station (the
    sub-diagram "station"), the logger of its loop signals (`loop_logged`,
    multiplexed in that order, each also exported under its name), the
    logger of the estimator's estimate port, the task axes the results
    report and the environment's truth on them (the station's), and on the
    UR10 the arm's start configuration and the point the camera frames."""
    diagram: Diagram
    station: Diagram
    loop_logger: VectorLogSink
    estimate_logger: VectorLogSink
    loop_logged: dict
    axes: list
    truth: dict  # k, b, p_e: lists over `axes`
    q0: np.ndarray | None = None
    camera_target: list | None = None

    def initialize(self, root_context: Context) -> None:
        """Set the initial conditions in a Context of the diagram before it
        is simulated (the station's)."""
        self.station.initialize(root_context)


def build_closed_loop(scenario, meshcat=None) -> ClosedLoop:
    """The closed loop of the scenario's station: the station, the loop
    around it, its LOOP_LOGGED signals and the estimator's outputs logged and
    exported under their names. With a Meshcat the UR10 station is shown
    (its own visualizers). Raises the UR10 station's errors (ReachError,
    ModelFileError, ForceCapacityError)."""
    builder = DiagramBuilder()
    cc = scenario.controller
    if scenario.station == "ur10":
        station = builder.AddNamedSystem("station", Ur10Station(scenario, meshcat))
        if scenario.ur10.plane_loop:
            from diagrams.tilted_plane import add_plane_loop, add_ur10_truth_signals
            loop = add_plane_loop(builder, scenario, station)
            add_ur10_truth_signals(builder, station, loop.estimator)
        else:
            # Free motion: approach along z at the commanded speed from the start pose.
            p0, speed = station.start_tool_position, approach_speed(scenario)
            loop = add_contact_loop(
                builder, scenario, station, polynomial=[[p0[0]], [p0[1]], [p0[2], speed]],
                controller_options={"initial_velocity": [0.0, 0.0, speed]},
                axes=station.axes)
        log_period = cc.period
    else:
        station = builder.AddNamedSystem("station", PointMassStation(scenario))
        if scenario.tilted_plane.enabled:
            from diagrams.tilted_plane import add_plane_loop
            loop = add_plane_loop(builder, scenario, station)
        else:
            loop = add_contact_loop(builder, scenario, station, axes=station.axes)
        log_period = scenario.log_period
    logged = LOOP_LOGGED[scenario.station]
    if scenario.station == "point_mass" and scenario.tilted_plane.enabled:
        from diagrams.tilted_plane import PLANE_LOGGED
        logged = {**logged, **PLANE_LOGGED}
    elif scenario.station == "ur10" and scenario.ur10.plane_loop:
        from diagrams.tilted_plane import ur10_plane_logged
        logged = {**logged, **ur10_plane_logged(station)}
    loop_logger, estimate_logger = add_loggers(builder, logged, loop.estimator, log_period)
    return ClosedLoop(builder.Build(), station, loop_logger, estimate_logger, logged,
                      station.axes, station.truth, getattr(station, "q0", None),
                      getattr(station, "camera_target", None))
