"""The paper's simulated robot (Section 4) as a station: a Diagram holding
the point-mass plant and its thresholded force sensor, with named ports.

The station is the seam between the robot and the loop that runs it
(diagrams/contact_loop.py: the estimator, the hybrid controller, the
protective stop, the desired trajectory and force, the loggers), which sees
only the ports below. A driver of a real robot taking a force command and
reading back its state and a force sensor could stand in for it with the
same ports; the loop would not change. `true_force` is the simulation's
own: a real robot has no such output, and the loop does not read it (it is
logged)."""

from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from diagrams.contact_loop import scenario_force_sensor
from systems.point_mass_plant import PointMassPlant
from systems.tilted_plane_plant import TiltedPlanePlant, plane_normal


class PointMassStation(Diagram):
    """The point-mass plant ("plant", PointMassPlant, eq. 1 of the paper)
    and the thresholded force sensor ("force_sensor") reading its contact
    force, built from a point-mass scenario's environment, plant and sensor
    sections.

    .. pydrake_system::

        name: PointMassStation
        input_ports:
        - control_force
        output_ports:
        - measured_state
        - measured_force
        - contact
        - true_force

    Input port:
      control_force (3): F_c, held over each plant step.
    Output ports:
      measured_state (6): [p, p'] after the most recent step.
      measured_force (3): the sensor's reading (zero while the norm of the
        force is not above beta).
      contact (1): 1 while the sensor reads a force above beta, else 0.
      true_force (3): the environment's force F_e (what the sensor reads).
    Attributes: plant, force_sensor; axes (the task axes, all three);
      truth ({"k", "b", "p_e"}: lists over axes, the environment's).

    With tilted_plane.enabled the plant is the TiltedPlanePlant instead
    (`tilted_plane_plant`; its truth diagrams.tilted_plane.plane_truth's).
    """

    def __init__(self, scenario):
        Diagram.__init__(self)
        env, pm = scenario.environment, scenario.plant
        builder = DiagramBuilder()
        tilted = tilted_plane_plant(scenario) if scenario.tilted_plane.enabled else None
        self.plant = builder.AddNamedSystem("plant", tilted or PointMassPlant(
            stiffness=env.stiffness, damping=env.damping,
            surface_position=env.surface_position, mass=pm.mass,
            viscous_friction=pm.viscous_friction, initial_position=pm.initial_position,
            initial_velocity=pm.initial_velocity, time_step=pm.time_step))
        self.force_sensor = builder.AddNamedSystem("force_sensor",
                                                   scenario_force_sensor(scenario))
        builder.Connect(self.plant.GetOutputPort("contact_force"),
                        self.force_sensor.GetInputPort("force"))
        builder.ExportInput(self.plant.GetInputPort("control_force"), "control_force")
        builder.ExportOutput(self.plant.GetOutputPort("state"), "measured_state")
        for name in ("measured_force", "contact"):
            builder.ExportOutput(self.force_sensor.GetOutputPort(name), name)
        builder.ExportOutput(self.plant.GetOutputPort("contact_force"), "true_force")
        builder.BuildInto(self)
        self.axes = [0, 1, 2]
        self.truth = {"k": list(env.stiffness), "b": list(env.damping),
                      "p_e": list(env.surface_position)}
        if scenario.tilted_plane.enabled:
            from diagrams.tilted_plane import plane_truth
            self.truth = plane_truth(scenario)

    def initialize(self, root_context: Context) -> None:
        """Set the plant's initial [p, p'] in a Context of any diagram
        holding this station (its root Context)."""
        self.plant.initialize_context(self.plant.GetMyMutableContextFromRoot(root_context))


def tilted_plane_plant(scenario) -> TiltedPlanePlant:
    """The point mass against the scenario's tilted plane (its tilted_plane
    and plant sections)."""
    t, pm = scenario.tilted_plane, scenario.plant
    return TiltedPlanePlant(
        normal=plane_normal(t.roll, t.pitch, t.yaw), point=t.point, stiffness=t.stiffness,
        damping=t.damping, friction=t.friction, stiction_speed=t.stiction_speed,
        mass=pm.mass, initial_position=pm.initial_position,
        initial_velocity=pm.initial_velocity, time_step=pm.time_step)
