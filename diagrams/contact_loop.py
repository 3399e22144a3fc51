"""The paper's loop around a station: the impedance estimator, the hybrid
controller, the protective stop, the desired trajectory and force, and the
loggers, connected to a station's exported ports by name. A station (a
Diagram: diagrams/point_mass_station.py, diagrams/ur10_station.py) holds
the plant, its sensors and, on the UR10, the robot's own servo; everything
here stands outside it and sees only its ports:

  inputs   control_force (3, a force command: the point mass) or
           velocity_command (3, a task-frame speed: the UR10's speedl)
  outputs  measured_state (6, [p, p']), measured_force (3), contact (1)

Also the station's thresholded force sensor, built from the scenario, which
both stations hold."""

import dataclasses as dc
from collections.abc import Mapping, Sequence

import numpy as np
from pydrake.polynomial import Polynomial
from pydrake.systems.framework import Diagram, DiagramBuilder, System
from pydrake.systems.primitives import (ConstantVectorSource, LogVectorOutput,
                                        Multiplexer, TrajectorySource, VectorLogSink)
from pydrake.trajectories import PiecewisePolynomial

from diagrams.estimators import add_estimate_fields, make_estimator
from systems.contact_latch import ContactLatch
from systems.impedance_estimator_base import ESTIMATE_PORTS
from systems.protective_stop import ProtectiveStop
from systems.symbolic_hybrid_controller import make_hybrid_controller
from systems.symbolic_force_sensor import make_force_sensor

# The estimator's "estimate" port, [k, b, p_e, p_fd, has, k_std, b_std,
# p_e_std] per axis, split under its ports' names.
ESTIMATE_LAYOUT = ESTIMATE_PORTS
# The loop's time-tabled sources (the desired trajectory, the sensor's
# draws) are valid this long past the scenario's duration (s).
VALID_PAST_END = 1.0


@dc.dataclass
class ContactLoop:
    """The loop's systems outside the station, added to a builder."""
    estimator: System
    controller: System
    trajectory: TrajectorySource
    desired_force: ConstantVectorSource
    protective_stop: Diagram


def scenario_force_sensor(scenario, offset: float = 0.0) -> System:
    """The thresholded force sensor the scenario's `sensor` section
    describes (make_force_sensor: evaluated in C++, its noise drawn for
    the whole run and a second more, VALID_PAST_END, unless `offset` is
    nonzero), sampling from `offset`: the robot's sensor, which a station
    holds. Input port `force`; outputs `measured_force`, `contact`."""
    sc = scenario.sensor
    return make_force_sensor(
        threshold=sc.threshold, duration=scenario.simulation_duration + VALID_PAST_END,
        noise_std=sc.noise_std, period=sc.period,
        lowpass_cutoff_hz=sc.lowpass_cutoff_hz, bias=sc.bias,
        bias_walk_std=sc.bias_walk_std, quantum=sc.quantum, range=sc.range,
        seed=sc.seed, offset=offset, spike_probability=sc.spike_probability,
        spike_magnitude=sc.spike_magnitude, dropout_probability=sc.dropout_probability,
        dropout_mode=sc.dropout_mode, delay_samples=sc.delay_samples)


def desired_trajectory(polynomial: Sequence[Sequence[float]],
                       end_time: float) -> PiecewisePolynomial:
    """p_d(t) per axis from its polynomial coefficients, valid on [0, end_time]."""
    rows = np.array([[Polynomial(np.asarray(c, float))] for c in polynomial])
    return PiecewisePolynomial([rows], [0.0, float(end_time)])


def schedule_options(scenario) -> dict:
    """The hybrid controller's gain-schedule and guarded-approach keywords from the
    scenario's controller section (the schedule's sampled loop from
    scenario.schedule_model; the guarded approach limits the motion branch's
    speed on the point mass; the UR10's approach speed is its own field)."""
    from diagrams.scenario import guarded_approach_speeds, schedule_model
    cc = scenario.controller
    period, mode, _, _ = schedule_model(scenario)
    guarded = cc.guarded_approach and scenario.station == "point_mass"
    return dict(gain_schedule=cc.gain_schedule, damping_ratio=cc.damping_ratio,
                target_bandwidth=cc.target_bandwidth,
                max_expected_stiffness=cc.max_expected_stiffness, schedule_period=period,
                schedule_mode=mode, max_approach_speed=guarded_approach_speeds(scenario)
                if guarded else [float("inf")] * 3, max_contact_speed=cc.max_contact_speed,
                force_step=cc.desired_force)


def add_contact_loop(builder: DiagramBuilder, scenario, station: Diagram,
                     polynomial: Sequence[Sequence[float]] | None = None,
                     offset: float = 0.0, controller_options: Mapping | None = None,
                     axes: Sequence[int] = (0, 1, 2)) -> ContactLoop:
    """Add the estimator and the controller (both on the station's
    measured_state, measured_force and contact outputs), the desired
    trajectory (`polynomial`, default the scenario's) and force, and the
    protective stop (watching the task `axes`) between the controller's
    command and the station's command input, and connect them. The station
    (already in `builder`) takes a velocity_command (the controller's speed
    mode: the stop ramps the command down) or else a control_force.
    Samplers start at `offset`. With controller.contact_switch `hold` a
    ContactLatch stands between the sensor's contact flag and the
    controller."""
    from diagrams.scenario import schedule_model
    cc = scenario.controller
    estimator = builder.AddNamedSystem("estimator",
                                       make_estimator(scenario.estimator, offset))
    controller = builder.AddNamedSystem("controller", make_hybrid_controller(
        mass=cc.mass, kp1=cc.kp1, kd=cc.kd, kp2=cc.kp2, bf=cc.bf,
        lam=cc.virtual_damping_gain, bv_max=cc.max_virtual_damping, period=cc.period,
        implicit_damping=cc.implicit_damping, offset=offset,
        **{**schedule_options(scenario), **(controller_options or {})}))
    trajectory = builder.AddNamedSystem("desired_trajectory", TrajectorySource(
        desired_trajectory(polynomial or scenario.desired_trajectory.polynomial,
                           scenario.simulation_duration + VALID_PAST_END),
        output_derivative_order=2))
    desired_force = builder.AddNamedSystem(
        "desired_force", ConstantVectorSource(np.asarray(cc.desired_force, float)))

    measured = {name: station.GetOutputPort(name)
                for name in ("measured_state", "measured_force", "contact")}
    for consumer in (estimator, controller):
        for name, port in measured.items():
            if not (consumer is controller and name == "contact"):
                builder.Connect(port, consumer.GetInputPort(name))
        builder.Connect(desired_force.get_output_port(), consumer.GetInputPort("desired_force"))
    contact = measured["contact"]
    if cc.contact_switch == "hold":  # the controller's switch held past the threshold
        latch = builder.AddNamedSystem("contact_latch",
                                       ContactLatch(schedule_model(scenario)[0]))
        for name, port in (("contact", contact), ("measured_state", measured["measured_state"]),
                           ("desired_force", desired_force.get_output_port())):
            builder.Connect(port, latch.GetInputPort(name))
        contact = latch.GetOutputPort("contact")
    builder.Connect(contact, controller.GetInputPort("contact"))
    builder.Connect(trajectory.get_output_port(), controller.GetInputPort("desired_state"))
    fields = add_estimate_fields(builder, estimator)
    for name in ("virtual_desired_position", "has_estimate", "stiffness", "damping"):
        builder.Connect(fields[name], controller.GetInputPort(name))
    builder.Connect(estimator.GetOutputPort("estimate_started"),
                    controller.GetInputPort("estimate_started"))
    safety = scenario.safety
    command = "velocity_command" if station.HasInputPort("velocity_command") \
        else "control_force"
    limits = dict(max_force=safety.max_force, max_tip_speed=safety.max_tip_speed,
                  max_penetration=safety.max_penetration,
                  period=safety.period or scenario.estimator.period, offset=offset, axes=axes)
    if command == "velocity_command":
        # The speed command ramps down after a trip: the stop gates it.
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(
            **limits, deceleration=safety.stop_deceleration))
        builder.Connect(stop.GetOutputPort("command"), station.GetInputPort(command))
    else:
        # The force command is removed at the trip, where the run ends: nothing
        # acts after it, so the command goes to the plant ungated (no system
        # on the per-step path).
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(**limits, gate=False))
        builder.Connect(controller.GetOutputPort(command), station.GetInputPort(command))
    for name, port in measured.items():
        builder.Connect(port, stop.GetInputPort(name))
    for name in ("surface_position", "has_estimate"):
        builder.Connect(fields[name], stop.GetInputPort(name))
    builder.Connect(controller.GetOutputPort(command), stop.GetInputPort("command"))
    return ContactLoop(estimator, controller, trajectory, desired_force, stop)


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
