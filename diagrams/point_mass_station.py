"""The paper's simulation loop (Section 4) as one Drake diagram: point-mass
plant, thresholded force sensor, impedance estimator and hybrid controller."""

import dataclasses as dc

import numpy as np
from pydrake.polynomial import Polynomial
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import (ConstantVectorSource, LogVectorOutput,
                                        Multiplexer, TrajectorySource)
from pydrake.trajectories import PiecewisePolynomial

from diagrams.estimators import make_estimator
from systems.hybrid_controller import HybridController
from systems.point_mass_plant import PointMassPlant
from systems.thresholded_force_sensor import ThresholdedForceSensor

# What every run logs: name -> (system name, output port name). The loop's
# signals are logged together (one multiplexed logger) every log_period, the
# estimator's once per estimator period (they change no more often).
LOOP_LOGGED = {
    "state": ("plant", "state"),
    "true_force": ("plant", "contact_force"),
    "measured_force": ("force_sensor", "measured_force"),
    "control_force": ("controller", "control_force"),
}
# The estimator's "estimate" port, [k, b, p_e, p_fd, has] per axis, split.
ESTIMATE_LAYOUT = ("stiffness", "damping", "surface_position",
                   "virtual_desired_position", "has_estimate")


@dc.dataclass
class Station:
    """A built diagram, the logger of its loop signals (`loop_logged`,
    multiplexed in that order), the logger of the estimator's estimate port,
    the axes the results report and the environment's truth on them."""
    diagram: object
    loop_logger: object
    estimate_logger: object
    loop_logged: dict
    axes: list
    truth: dict  # k, b, p_e: lists over `axes`


def desired_trajectory(polynomial, end_time):
    """p_d(t) per axis from its polynomial coefficients, valid on [0, end_time]."""
    rows = np.array([[Polynomial(np.asarray(c, float))] for c in polynomial])
    return PiecewisePolynomial([rows], [0.0, float(end_time)])


def build_point_mass_station(scenario):
    """The closed loop of a point-mass scenario, its LOOP_LOGGED signals and
    the estimator's outputs logged and exported under their names."""
    builder = DiagramBuilder()
    env, pm, sc = scenario.environment, scenario.plant, scenario.sensor
    plant = builder.AddNamedSystem("plant", PointMassPlant(
        stiffness=env.stiffness, damping=env.damping,
        surface_position=env.surface_position, mass=pm.mass,
        viscous_friction=pm.viscous_friction, initial_position=pm.initial_position,
        initial_velocity=pm.initial_velocity, time_step=pm.time_step,
        substeps=pm.substeps))
    sensor = builder.AddNamedSystem("force_sensor", ThresholdedForceSensor(
        threshold=sc.threshold, noise_std=sc.noise_std, period=sc.period,
        lowpass_cutoff_hz=sc.lowpass_cutoff_hz, bias=sc.bias,
        bias_walk_std=sc.bias_walk_std, quantum=sc.quantum, range=sc.range,
        seed=sc.seed, spike_probability=sc.spike_probability,
        spike_magnitude=sc.spike_magnitude, dropout_probability=sc.dropout_probability,
        dropout_mode=sc.dropout_mode, delay_samples=sc.delay_samples))
    estimator = builder.AddNamedSystem("estimator", make_estimator(scenario.estimator))
    cc = scenario.controller
    controller = builder.AddNamedSystem("controller", HybridController(
        mass=cc.mass, kp1=cc.kp1, kd=cc.kd, kp2=cc.kp2, bf=cc.bf,
        lam=cc.virtual_damping_gain, bv_max=cc.max_virtual_damping, period=cc.period))
    trajectory = builder.AddNamedSystem("desired_trajectory", TrajectorySource(
        desired_trajectory(scenario.desired_trajectory.polynomial,
                           scenario.simulation_duration + 1.0),
        output_derivative_order=2))
    desired_force = builder.AddNamedSystem(
        "desired_force", ConstantVectorSource(np.asarray(cc.desired_force, float)))

    builder.Connect(plant.GetOutputPort("contact_force"), sensor.GetInputPort("force"))
    for name in ("measured_force", "contact"):
        builder.Connect(sensor.GetOutputPort(name), estimator.GetInputPort(name))
    builder.Connect(plant.GetOutputPort("state"), estimator.GetInputPort("measured_state"))
    builder.Connect(desired_force.get_output_port(), estimator.GetInputPort("desired_force"))
    builder.Connect(plant.GetOutputPort("state"), controller.GetInputPort("measured_state"))
    for name in ("measured_force", "contact"):
        builder.Connect(sensor.GetOutputPort(name), controller.GetInputPort(name))
    builder.Connect(trajectory.get_output_port(), controller.GetInputPort("desired_state"))
    builder.Connect(desired_force.get_output_port(), controller.GetInputPort("desired_force"))
    for name in ("virtual_desired_position", "has_estimate"):
        builder.Connect(estimator.GetOutputPort(name), controller.GetInputPort(name))
    builder.Connect(controller.GetOutputPort("control_force"),
                    plant.GetInputPort("control_force"))

    def export(name, system, port):
        out = builder.GetSubsystemByName(system).GetOutputPort(port)
        builder.ExportOutput(out, name)
        return out

    loop = [export(name, *where) for name, where in LOOP_LOGGED.items()]
    mux = builder.AddNamedSystem("log.loop_signals", Multiplexer([o.size() for o in loop]))
    for i, out in enumerate(loop):
        builder.Connect(out, mux.get_input_port(i))
    loop_logger = LogVectorOutput(mux.get_output_port(), builder, scenario.log_period)
    loop_logger.set_name("log.loop")
    for name in ESTIMATE_LAYOUT:
        export(name, "estimator", name)
    estimate_logger = LogVectorOutput(export("estimate", "estimator", "estimate"),
                                      builder, estimator.period)
    estimate_logger.set_name("log.estimate")
    truth = {"k": list(env.stiffness), "b": list(env.damping),
             "p_e": list(env.surface_position)}
    return Station(builder.Build(), loop_logger, estimate_logger, LOOP_LOGGED, [0, 1, 2],
                   truth)
