"""What every station shares: the paper's loop of thresholded sensor,
impedance estimator and hybrid controller, built from a scenario, wired to a
plant's kinematics and force, and logged."""

import dataclasses as dc

import numpy as np
from pydrake.polynomial import Polynomial
from pydrake.systems.primitives import (ConstantVectorSource, LogVectorOutput,
                                        Multiplexer, TrajectorySource)
from pydrake.trajectories import PiecewisePolynomial

from diagrams.estimators import make_estimator
from systems.hybrid_controller import HybridController
from systems.protective_stop import ProtectiveStop
from systems.thresholded_force_sensor import make_force_sensor

# The estimator's "estimate" port, [k, b, p_e, p_fd, has] per axis, split.
ESTIMATE_LAYOUT = ("stiffness", "damping", "surface_position",
                   "virtual_desired_position", "has_estimate")


@dc.dataclass
class ContactLoop:
    """The loop's systems, added to a builder."""
    sensor: object
    estimator: object
    controller: object
    trajectory: object
    desired_force: object
    protective_stop: object
    command: object  # output port: the command the plant (or the robot's servo) gets


def desired_trajectory(polynomial, end_time):
    """p_d(t) per axis from its polynomial coefficients, valid on [0, end_time]."""
    rows = np.array([[Polynomial(np.asarray(c, float))] for c in polynomial])
    return PiecewisePolynomial([rows], [0.0, float(end_time)])


def schedule_options(scenario):
    """HybridController's gain-schedule and guarded-approach keywords from the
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
                if guarded else [float("inf")] * 3, prior_stiffness=scenario.estimator.z0[0])


def add_contact_loop(builder, scenario, kinematics, force, polynomial=None, offset=0.0,
                     controller_options=None, axes=(0, 1, 2)):
    """Add the sensor (on `force`, a plant's true-force output port), the
    estimator and the controller (both on `kinematics`, a [p, p'] output
    port), the desired trajectory (`polynomial`, default the scenario's) and
    force, and the protective stop (watching the task `axes`) between the
    controller's command and `ContactLoop.command`, and connect them.
    Samplers start at `offset`. Returns a ContactLoop; its command output is
    left for the caller."""
    sc, cc = scenario.sensor, scenario.controller
    sensor = builder.AddNamedSystem("force_sensor", make_force_sensor(
        threshold=sc.threshold, noise_std=sc.noise_std, period=sc.period,
        lowpass_cutoff_hz=sc.lowpass_cutoff_hz, bias=sc.bias,
        bias_walk_std=sc.bias_walk_std, quantum=sc.quantum, range=sc.range,
        seed=sc.seed, offset=offset, spike_probability=sc.spike_probability,
        spike_magnitude=sc.spike_magnitude, dropout_probability=sc.dropout_probability,
        dropout_mode=sc.dropout_mode, delay_samples=sc.delay_samples))
    estimator = builder.AddNamedSystem("estimator",
                                       make_estimator(scenario.estimator, offset))
    controller = builder.AddNamedSystem("controller", HybridController(
        mass=cc.mass, kp1=cc.kp1, kd=cc.kd, kp2=cc.kp2, bf=cc.bf,
        lam=cc.virtual_damping_gain, bv_max=cc.max_virtual_damping, period=cc.period,
        implicit_damping=cc.implicit_damping, offset=offset,
        **{**schedule_options(scenario), **(controller_options or {})}))
    trajectory = builder.AddNamedSystem("desired_trajectory", TrajectorySource(
        desired_trajectory(polynomial or scenario.desired_trajectory.polynomial,
                           scenario.simulation_duration + 1.0), output_derivative_order=2))
    desired_force = builder.AddNamedSystem(
        "desired_force", ConstantVectorSource(np.asarray(cc.desired_force, float)))

    builder.Connect(force, sensor.GetInputPort("force"))
    for consumer in (estimator, controller):
        for name in ("measured_force", "contact"):
            builder.Connect(sensor.GetOutputPort(name), consumer.GetInputPort(name))
        builder.Connect(kinematics, consumer.GetInputPort("measured_state"))
        builder.Connect(desired_force.get_output_port(), consumer.GetInputPort("desired_force"))
    builder.Connect(trajectory.get_output_port(), controller.GetInputPort("desired_state"))
    for name in ("virtual_desired_position", "has_estimate", "stiffness", "damping"):
        builder.Connect(estimator.GetOutputPort(name), controller.GetInputPort(name))
    safety = scenario.safety
    speed_mode = cc.period > 0  # the command is a velocity: the stop ramps it down
    stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(
        max_force=safety.max_force, max_tip_speed=safety.max_tip_speed,
        max_penetration=safety.max_penetration,
        period=safety.period or scenario.estimator.period, offset=offset, axes=axes,
        deceleration=safety.stop_deceleration if speed_mode else 0.0))
    for name in ("measured_force", "contact"):
        builder.Connect(sensor.GetOutputPort(name), stop.GetInputPort(name))
    builder.Connect(kinematics, stop.GetInputPort("measured_state"))
    for name in ("surface_position", "has_estimate"):
        builder.Connect(estimator.GetOutputPort(name), stop.GetInputPort(name))
    builder.Connect(controller.GetOutputPort(
        "velocity_command" if speed_mode else "control_force"), stop.GetInputPort("command"))
    return ContactLoop(sensor, estimator, controller, trajectory, desired_force, stop,
                       stop.GetOutputPort("command"))


def add_loggers(builder, loop_logged, estimator, log_period):
    """Export and log the `loop_logged` signals ({name: (system, port)}),
    multiplexed, every log_period, and the estimator's outputs once per
    estimator period. Returns (loop_logger, estimate_logger)."""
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
