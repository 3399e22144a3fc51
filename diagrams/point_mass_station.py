"""The paper's simulation loop (Section 4) as one Drake diagram: point-mass
plant, thresholded force sensor, impedance estimator and hybrid controller."""

import dataclasses as dc

from pydrake.systems.framework import DiagramBuilder

from diagrams.contact_loop import add_contact_loop, add_loggers
from systems.point_mass_plant import PointMassPlant

# What every run logs: name -> (system name, output port name). The loop's
# signals are logged together (one multiplexed logger) every log_period, the
# estimator's once per estimator period (they change no more often).
LOOP_LOGGED = {
    "state": ("plant", "state"),
    "true_force": ("plant", "contact_force"),
    "measured_force": ("force_sensor", "measured_force"),
    "control_force": ("controller", "control_force"),
}


@dc.dataclass
class Station:
    """A built diagram, the logger of its loop signals (`loop_logged`,
    multiplexed in that order), the logger of the estimator's estimate port,
    the axes the results report, the environment's truth on them, and
    initialize(root_context), which sets the initial conditions in a
    Context of the diagram before it is simulated."""
    diagram: object
    loop_logger: object
    estimate_logger: object
    loop_logged: dict
    axes: list
    truth: dict  # k, b, p_e: lists over `axes`
    initialize: object


def build_point_mass_station(scenario):
    """The closed loop of a point-mass scenario, its LOOP_LOGGED signals and
    the estimator's outputs logged and exported under their names."""
    builder = DiagramBuilder()
    env, pm = scenario.environment, scenario.plant
    plant = builder.AddNamedSystem("plant", PointMassPlant(
        stiffness=env.stiffness, damping=env.damping,
        surface_position=env.surface_position, mass=pm.mass,
        viscous_friction=pm.viscous_friction, initial_position=pm.initial_position,
        initial_velocity=pm.initial_velocity, time_step=pm.time_step))
    loop = add_contact_loop(builder, scenario, plant.GetOutputPort("state"),
                            plant.GetOutputPort("contact_force"))
    builder.Connect(loop.command, plant.GetInputPort("control_force"))
    loop_logger, estimate_logger = add_loggers(builder, LOOP_LOGGED, loop.estimator,
                                               scenario.log_period)
    truth = {"k": list(env.stiffness), "b": list(env.damping),
             "p_e": list(env.surface_position)}
    diagram = builder.Build()

    def initialize(root_context):
        plant.initialize_context(plant.GetMyMutableContextFromRoot(root_context))

    return Station(diagram, loop_logger, estimate_logger, LOOP_LOGGED, [0, 1, 2], truth,
                   initialize)
