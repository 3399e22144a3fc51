"""A scenario's closed loop as one Drake diagram: its station (a sub-diagram
named "station", diagrams/stations.py) and, outside it, the loop its task
picks (diagrams/tasks.py: the estimator, the controller and the reference),
the desired force and the protective stop, connected to the station's
ports by name, and the loggers. One function assembles it for every
station and task (`add_loop`); `build_closed_loop` builds a scenario's."""

import dataclasses as dc
from collections.abc import Mapping

import numpy as np
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, System
from pydrake.systems.primitives import (ConstantVectorSource, LogVectorOutput, Multiplexer,
                                        VectorLogSink)

from diagrams.estimators import add_estimate_fields, scale_aware_scenario
from diagrams.implementations import compiled_systems
from diagrams.stations import make_station
from diagrams.tasks import make_task
from systems import compiled
from systems.impedance_estimator_base import ESTIMATE_PORTS
from systems.protective_stop import ProtectiveStop

# The estimator's "estimate" port, [k, b, p_e, p_fd, has, k_std, b_std,
# p_e_std] per axis, split under its ports' names.
ESTIMATE_LAYOUT = ESTIMATE_PORTS
# The measured signals every station gives the loop.
MEASURED = ("measured_state", "measured_force", "contact")


@dc.dataclass
class ContactLoop:
    """The loop's systems outside the station, added to a builder, and the
    signals it logs ({name: (system name, output port name)})."""
    estimator: System
    controller: System
    reference: System
    desired_force: ConstantVectorSource
    protective_stop: Diagram
    logged: dict
    offset: float = 0.0


def add_loop(builder: DiagramBuilder, scenario, station: Diagram, task,
             offset: float = 0.0) -> ContactLoop:
    """Add and connect the task's loop around `station` (already in
    `builder`): the task's estimator, controller and reference, the desired
    force (controller.desired_force; the reference's where the task's
    reference commands it, force_from_reference), and the protective stop
    (the safety section, watching the station's axes); samplers start at
    `offset`. The station takes its `command`: a velocity_command (the
    controller's speed mode) passes through the stop, which ramps it down
    after a trip; a control_force goes to the plant ungated (the trip ends
    the run: nothing acts after it, and no system stands on the per-step
    path). The loop logs the station's signals, the controller's
    command(s), the task's and the station's truth signals (their systems
    added here). The estimator, the controller and the stop's monitor are
    the compiled systems where diagrams.implementations says so."""
    estimator = builder.AddNamedSystem("estimator", task.make_estimator(offset))
    controller = builder.AddNamedSystem("controller", task.make_controller(offset))
    reference = builder.AddNamedSystem("desired_trajectory", task.make_reference())
    desired_force = builder.AddNamedSystem("desired_force", ConstantVectorSource(
        np.asarray(scenario.controller.desired_force, float)))
    # F_d as the estimator and the controller take it: the reference's where
    # it commands the force (a modulation), else the constant.
    force = (reference.GetOutputPort("desired_force") if task.force_from_reference
             else desired_force.get_output_port())
    measured = {name: station.GetOutputPort(name) for name in MEASURED}
    for name, port in measured.items():
        builder.Connect(port, estimator.GetInputPort(name))
    for name in ("measured_state", "measured_force"):
        builder.Connect(measured[name], controller.GetInputPort(name))
    for consumer in (estimator, controller):
        builder.Connect(force, consumer.GetInputPort("desired_force"))
    fields = add_estimate_fields(builder, estimator)
    for name in task.controller_fields:
        builder.Connect(fields[name], controller.GetInputPort(name))
    builder.Connect(estimator.GetOutputPort("estimate_started"),
                    controller.GetInputPort("estimate_started"))
    loop = ContactLoop(estimator, controller, reference, desired_force, None, {}, offset)
    task.connect(builder, loop, measured)

    safety, command = scenario.safety, station.command
    limits = dict(max_force=safety.max_force, max_tip_speed=safety.max_tip_speed,
                  max_penetration=safety.max_penetration,
                  period=safety.period or scenario.estimator.period, offset=offset,
                  axes=station.axes)
    if compiled_systems(scenario):
        limits["monitor_type"] = compiled.ProtectiveStopMonitor
    if command == "velocity_command":
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(
            **limits, deceleration=safety.stop_deceleration))
        builder.Connect(stop.GetOutputPort("command"), station.GetInputPort(command))
    else:
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(**limits, gate=False))
        builder.Connect(controller.GetOutputPort(command), station.GetInputPort(command))
    for name, port in measured.items():
        builder.Connect(port, stop.GetInputPort(name))
    for name in ("surface_position", "has_estimate"):
        builder.Connect(fields[name], stop.GetInputPort(name))
    builder.Connect(controller.GetOutputPort(command), stop.GetInputPort("command"))
    loop.protective_stop = stop

    commands = {"control_force": ("controller", "control_force")}
    if command == "velocity_command":
        commands["velocity_command"] = ("controller", "velocity_command")
    loop.logged = {**station.logged, **commands, **task.logged(station),
                   **task.add_truth_systems(builder, station, estimator),
                   **station.add_truth_systems(builder)}
    return loop


def add_loggers(builder: DiagramBuilder, loop_logged: Mapping[str, tuple[str, str]],
                estimator: System, log_period: float) -> tuple[VectorLogSink, VectorLogSink]:
    """Export and log the `loop_logged` signals ({name: (system, port)},
    system a name in `builder`, e.g. "station"), multiplexed, every
    log_period, and the estimator's outputs once per estimator period.
    Returns (loop_logger, estimate_logger)."""
    def export(name, system, port):
        out = builder.GetSubsystemByName(system).GetOutputPort(port)
        builder.ExportOutput(out, name)
        return out

    loop = [export(name, *where) for name, where in loop_logged.items()]
    mux = builder.AddNamedSystem("log.loop_signals", Multiplexer([o.size() for o in loop]))
    for i, out in enumerate(loop):
        builder.Connect(out, mux.get_input_port(i))
    loop_logger = LogVectorOutput(mux.get_output_port(), builder, log_period)
    loop_logger.set_name("log.loop")
    for name in ESTIMATE_LAYOUT:
        export(name, "estimator", name)
    estimate_logger = LogVectorOutput(export("estimate", "estimator", "estimate"),
                                      builder, estimator.period)
    estimate_logger.set_name("log.estimate")
    return loop_logger, estimate_logger


@dc.dataclass
class ClosedLoop:
    """A built diagram and what a run needs of it: its station (the
    sub-diagram "station", with the interface of diagrams/stations.py), its
    task (diagrams/tasks.py), the logger of its loop signals
    (`loop_logged`, multiplexed in that order, each also exported under its
    name), the logger of the estimator's estimate port; `axes` (indices
    into x, y, z) are the station's, `directions` (their names, or "n"
    along a plane's normal) and `truth` (along them) the task's: what
    diagrams.results.summarize reports."""
    diagram: Diagram
    station: Diagram
    task: object
    loop_logger: VectorLogSink
    estimate_logger: VectorLogSink
    loop_logged: dict

    @property
    def axes(self) -> list:
        return list(self.station.axes)

    @property
    def directions(self) -> list:
        return list(self.task.directions)

    @property
    def truth(self) -> dict:
        return self.task.truth

    def initialize(self, root_context: Context) -> None:
        """Set the initial conditions in a Context of the diagram before it
        is simulated (the station's)."""
        self.station.initialize(root_context)


def assemble(scenario, station, task) -> ClosedLoop:
    """The closed loop of `task` around `station` (not yet in a builder):
    the loop (add_loop), its signals and the estimator's logged."""
    builder = DiagramBuilder()
    builder.AddNamedSystem("station", station)
    loop = add_loop(builder, scenario, station, task)
    loggers = add_loggers(builder, loop.logged, loop.estimator, station.log_period)
    return ClosedLoop(builder.Build(), station, task, *loggers, loop.logged)


def build_closed_loop(scenario, meshcat=None) -> ClosedLoop:
    """The closed loop of the scenario: its station (with a Meshcat, shown
    there: the UR10) and its task (diagrams.tasks.make_task), the
    estimator's scale-aware defaults filled from the scenario's k0 and
    sensor threshold (diagrams.estimators.scale_aware_scenario). Raises the
    UR10 station's errors (ReachError, ModelFileError, ForceCapacityError)."""
    scenario = scale_aware_scenario(scenario)
    station = make_station(scenario, meshcat)
    return assemble(scenario, station, make_task(scenario, station))
