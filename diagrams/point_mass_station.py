"""The paper's simulated robot (Section 4) as a station: a Diagram holding
the point-mass plant and its thresholded force sensor, with named ports.

The station is the seam between the robot and the loop that runs it
(diagrams/loop.py: the task's estimator, controller and reference, the
protective stop, the desired force, the loggers), which sees only the ports
below. A driver of a real robot taking a force command and
reading back its state and a force sensor could stand in for it with the
same ports; the loop would not change. `true_force` is the simulation's
own: a real robot has no such output, and the loop does not read it (it is
logged)."""

import numpy as np
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from diagrams.force_sensor import scenario_force_sensor
from diagrams.implementations import compiled_systems
from diagrams.scenario import TiltedPlane
from diagrams.surfaces import plane_axes, plane_truth, stiffness_field
from systems import compiled
from systems.point_mass_plant import PointMassPlant
from systems.tilted_plane_plant import TiltedPlanePlant, plane_normal

# What the loop logs of the point-mass station: name -> its output port.
LOGGED = {"state": "measured_state", "true_force": "true_force",
          "measured_force": "measured_force"}
# What it logs beside them on a plane: the truth under the probe.
PLANE_LOGGED = ("stiffness_truth", "damping_truth", "surface_position_2d")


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
        - stiffness_truth
        - damping_truth
        - surface_position_2d

    Input port:
      control_force (3): F_c, held over each plant step.
    Output ports:
      measured_state (6): [p, p'] after the most recent step.
      measured_force (3): the sensor's reading (zero while the norm of the
        force is not above beta).
      contact (1): 1 while the sensor reads a force above beta, else 0.
      true_force (3): the environment's force F_e (what the sensor reads).
      stiffness_truth, damping_truth (1 each), surface_position_2d (2): on a
        plane (`!TiltedPlane`, `!PatchedPlane`) k and b at the point of the
        plane under the probe and that point's plane coordinates (m; the
        plant's); not on `!Surfaces`.
    The interface every station has (diagrams/stations.py): axes (the
      axes its environment acts on, all three); truth ({"k", "b", "p_e"}:
      lists over axes, the environment's; with the tilted plane also its
      "normal" and "below", diagrams.surfaces.plane_truth); q0 (the start
      position); start_tool_position (the same, where the tool starts in
      the station's frame); camera_target (the surface under the start);
      R_SW (the station's frame in world: the world's); world_down_axes
      (none); command (its command input, "control_force"); log_period
      (the scenario's); logged (LOGGED); surface_normal (the tilted plane's
      unit normal, else None); add_truth_systems, true_contact_force,
      true_normals, surface_offsets. Also plant, force_sensor; on a plane
      stiffness_field (systems/stiffness_field.py), plane_axes (its frame
      in world) and plane_point (its origin), else None.

    On a `!TiltedPlane` environment the plant is the TiltedPlanePlant
    instead (`tilted_plane_plant`). The plant and the sensor are the
    compiled systems (systems.compiled) unless the loop is built with the
    Python references (diagrams.implementations).
    """

    def __init__(self, scenario):
        Diagram.__init__(self)
        env, pm = scenario.environment, scenario.station
        builder = DiagramBuilder()
        plane = isinstance(env, TiltedPlane)
        tilted = tilted_plane_plant(env, pm) if plane else None
        use_compiled = compiled_systems(scenario)
        plant_type = compiled.PointMassPlant if use_compiled else PointMassPlant
        self.plant = builder.AddNamedSystem("plant", tilted or plant_type(
            stiffness=env.stiffness, damping=env.damping,
            surface_position=env.surface_position, mass=pm.mass,
            viscous_friction=pm.viscous_friction, initial_position=pm.initial_position,
            initial_velocity=pm.initial_velocity, time_step=pm.time_step))
        self.force_sensor = builder.AddNamedSystem("force_sensor", scenario_force_sensor(
            scenario.sensor, scenario.simulation_duration, use_compiled=use_compiled))
        builder.Connect(self.plant.GetOutputPort("contact_force"),
                        self.force_sensor.GetInputPort("force"))
        builder.ExportInput(self.plant.GetInputPort("control_force"), "control_force")
        builder.ExportOutput(self.plant.GetOutputPort("state"), "measured_state")
        for name in ("measured_force", "contact"):
            builder.ExportOutput(self.force_sensor.GetOutputPort(name), name)
        builder.ExportOutput(self.plant.GetOutputPort("contact_force"), "true_force")
        for name in PLANE_LOGGED if plane else ():
            builder.ExportOutput(self.plant.GetOutputPort(name), name)
        builder.BuildInto(self)
        self.axes = [0, 1, 2]
        if plane:
            truth = plane_truth(env, pm.initial_position)
            self.truth = {**truth, "p_e": truth["below"]}
        else:
            self.truth = {"k": list(env.stiffness), "b": list(env.damping),
                          "p_e": list(env.surface_position)}
        self.q0 = np.asarray(pm.initial_position, float)
        self.start_tool_position = self.q0.copy()
        self.camera_target = list(self.truth["p_e"])
        self.R_SW = np.eye(3)
        self.world_down_axes = ()
        self.command = "control_force"
        self.log_period = scenario.log_period
        self.logged = {name: ("station", port) for name, port in LOGGED.items()}
        self.logged.update({name: ("station", name) for name in PLANE_LOGGED if plane})
        self.stiffness_field = tilted.field if plane else None
        self.plane_axes = tilted.axes if plane else None
        self.surface_normal = self.truth.get("normal")
        self.plane_point = np.asarray(env.point, float) if plane else None

    def true_contact_force(self, logs) -> np.ndarray:
        """The true contact force on the environment at every logged sample
        (the station's frame): the plant's, true_force."""
        return np.asarray(logs["true_force"], float)

    def true_normals(self, logs) -> np.ndarray:
        """The tilted plane's unit normal (world, out of it) at every logged
        sample."""
        return np.tile(np.asarray(self.surface_normal, float), (len(logs["time"]), 1))

    def surface_offsets(self, normals) -> np.ndarray:
        """The tilted plane's offset n.p0 along each unit normal (rows)."""
        return np.asarray(normals, float) @ self.plane_point

    def add_truth_systems(self, builder: DiagramBuilder) -> dict:
        """The systems beside this station (in `builder`) that compute its
        truth for the logs, and their signals {name: (system, port)}: none,
        the plant's contact force is its true_force."""
        return {}

    def initialize(self, root_context: Context) -> None:
        """Set the plant's initial [p, p'] in a Context of any diagram
        holding this station (its root Context)."""
        self.plant.initialize_context(self.plant.GetMyMutableContextFromRoot(root_context))


def tilted_plane_plant(t, pm) -> TiltedPlanePlant:
    """The point mass (a `!PointMass` station `pm`) against a `!TiltedPlane`
    environment `t` (k and b over a `!PatchedPlane`)."""
    return TiltedPlanePlant(
        normal=plane_normal(t.roll, t.pitch, t.yaw), point=t.point, stiffness=t.stiffness,
        damping=t.damping, friction=t.friction, stiction_speed=t.stiction_speed,
        mass=pm.mass, initial_position=pm.initial_position,
        initial_velocity=pm.initial_velocity, time_step=pm.time_step,
        field=stiffness_field(t), axes=plane_axes(t))
