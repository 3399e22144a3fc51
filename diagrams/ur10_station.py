"""The paper's experiments' robot (Section 5) as a station: a UR10 with a
wrist force sensor and a probe, in a MultibodyPlant with hydroelastic
contact, against an aluminium plate or a balloon whose position the
controller is not told; a Diagram holding the plant, the robot's sensors
and its own servo, with named ports (in the manner of the manipulation
course's MakeHardwareStation and Drake's examples/hardware_sim).

The station is the seam between the robot and the loop that runs it
(diagrams/loop.py: the task's estimator, controller and reference, the
protective stop, the desired force, the loggers), which sees only its
ports: it sends a task-frame speed (UR's speedl) to
`velocity_command` and reads `measured_state`, `measured_force` and
`contact`. A driver of the real arm (a speedl stream out, the joint state,
the tool's forward kinematics and the tared wrist sensor in) could stand in
for it with the same ports; the loop would not change. `true_force`,
`contact_results` and `query_object` are the simulation's own."""

import dataclasses as dc
from types import SimpleNamespace

import numpy as np
from pydrake.geometry import Box, Cylinder, Mesh, ProximityProperties, RoleAssign, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlantConfig
from pydrake.multibody.tree import JacobianWrtVariable, PdControllerGains
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from diagrams.controllers import approach_speed
from diagrams.force_sensor import scenario_force_sensor
from diagrams.hydroelastic_law import PointContactLaw, ball_press_law, face_side, press_law
from diagrams.implementations import compiled_station_systems
from diagrams.scenario import MODEL_FILE_SUFFIXES, PatchedPlate, PressAndSlide
from diagrams.surfaces import surface_rotation
from diagrams.tiled_plate import add_tiles, tiled_truth
from models import model_file, offline_parser
from systems import compiled
from systems.contact_force_on_body import ContactForceOnBody
from systems.cylinder_normal import CylinderNormal
from systems.gravity_compensation import GravityCompensation
from systems.speedl_differential_ik import SpeedlDifferentialIK, damped_pseudoinverse_solve
from systems.tared_wrist_force import TaredWristForce
from systems.tiled_plate_truth import TiledPlateTruth
from systems.tool_frame_state import ToolFrameState

# The task frame A: x along world x, z along world -z (down, into the
# surface), so positions and forces along A's z read like the paper's p and F.
R_AW = np.diag([1.0, -1.0, -1.0])
# What the loop logs of the UR10 station: name -> its output port.
LOGGED = {"state": "measured_state", "true_force": "true_force",
          "measured_force": "measured_force"}
# The station's own systems in Python (the references of systems.compiled's).
PYTHON_SYSTEMS = SimpleNamespace(
    TaredWristForce=TaredWristForce, ToolFrameState=ToolFrameState,
    SpeedlDifferentialIK=SpeedlDifferentialIK, GravityCompensation=GravityCompensation,
    ContactForceOnBody=ContactForceOnBody)
# The reference configuration: tool straight down (models/README.md).
Q_DOWN = np.array([0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0])


class ReachError(ValueError):
    """The scenario's surface lies out of the robot's reach."""


class ModelFileError(ValueError):
    """A model file does not parse, or lacks what the station needs."""


class ForceCapacityError(ReachError):
    """The desired force lies beyond what the environment model can hold
    (handled as ReachError: one line naming the field, exit code 2)."""


class StiffnessLimitError(ReachError):
    """The environment model is stiffer than the controller is told it can
    be (handled as ReachError: one line naming the field, exit code 2)."""


# The most of its capacity (the force at which the probe punches through)
# the desired force may ask: the press overshoots the desired force on
# contact (the plate's by 19 %, README) and the controller's damping acts
# only once the force is read, so half leaves room for the force to double.
CAPACITY_MARGIN = 0.5


def environment_file(name):
    """models/NAME.sdf for a model name, or NAME itself for a file path."""
    return name if name.endswith(MODEL_FILE_SUFFIXES) else model_file(name)


def add_model(parser, path, field):
    """The model instance of one file, or ModelFileError naming the field."""
    try:
        return parser.AddModels(path)[0]
    except (RuntimeError, IndexError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise ModelFileError(f"{field}: the model file {path} does not parse: {first}") \
            from None


def solve_start_configuration(plant, instance, tool_frame, p_WT, q_seed=Q_DOWN,
                              iterations=100, R_turn=None):
    """q with the tool frame at p_WT and oriented as at q_seed, turned by the
    world rotation R_turn if given (damped Newton steps on the tool's
    spatial Jacobian). Raises ReachError."""
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, instance, q_seed)
    R_target = tool_frame.CalcPoseInWorld(context).rotation()
    if R_turn is not None:
        R_target = R_turn.multiply(R_target)
    q = np.array(q_seed, float)
    for _ in range(iterations):
        plant.SetPositions(context, instance, q)
        X = tool_frame.CalcPoseInWorld(context)
        dp = np.asarray(p_WT) - X.translation()
        R_err = R_target.multiply(X.rotation().inverse()).ToAngleAxis()
        error = np.concatenate([R_err.angle() * R_err.axis(), dp])
        if np.linalg.norm(error) < 1e-10:
            return q
        J = plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kQDot, tool_frame, np.zeros(3),
            plant.world_frame(), plant.world_frame())
        q = q + damped_pseudoinverse_solve(J, error, 1e-3)
    raise ReachError(
        f"environment.surface_position: the tool cannot reach {np.round(p_WT, 4).tolist()} "
        f"(residual {np.linalg.norm(error):.3g}); keep the surface within about 1.2 m of "
        "the base and below the shoulder")


def press_law_of(plant, scene_graph, environment_body, tip_body):
    """The PressLaw (diagrams/hydroelastic_law.py) between the probe's flat
    pressing face (its only collision geometry: an open mesh of that face)
    and the environment's compliant body, pressed along z at its "surface"
    frame; with a ball-ended probe (its only collision geometry a sphere) the
    BallPressLaw, or the PointContactLaw against a body without a
    hydroelastic representation (Drake's fallback to point contact)."""
    inspector = scene_graph.model_inspector()
    (env_id,) = plant.GetCollisionGeometriesForBody(environment_body)
    (tip_id,) = plant.GetCollisionGeometriesForBody(tip_body)
    face = inspector.GetShape(tip_id)
    if isinstance(face, Sphere):
        if not inspector.GetProximityProperties(env_id).HasProperty("hydroelastic",
                                                                    "compliance_type"):
            k_env, k_tip = (inspector.GetProximityProperties(g).GetProperty(
                "material", "point_contact_stiffness") for g in (env_id, tip_id))
            return PointContactLaw(k_env * k_tip / (k_env + k_tip), face.radius())
        surface = plant.GetFrameByName("surface", environment_body.model_instance())
        p_GS = inspector.GetPoseInFrame(env_id).inverse() @ \
            surface.GetFixedPoseInBodyFrame().translation()
        E = inspector.GetProximityProperties(env_id).GetProperty("hydroelastic",
                                                                 "hydroelastic_modulus")
        return ball_press_law(inspector.GetShape(env_id), p_GS, E, face.radius())
    if not isinstance(face, Mesh):
        raise ValueError("the truth needs a probe whose collision geometry is its flat "
                         "pressing face, a mesh")
    surface = plant.GetFrameByName("surface", environment_body.model_instance())
    p_GS = inspector.GetPoseInFrame(env_id).inverse() @ \
        surface.GetFixedPoseInBodyFrame().translation()
    E = inspector.GetProximityProperties(env_id).GetProperty("hydroelastic",
                                                             "hydroelastic_modulus")
    return press_law(inspector.GetShape(env_id), p_GS, E, face)


def hydroelastic_truth(plant, scene_graph, environment_body, tip_body, approximation,
                       press_force):
    """The environment's Kelvin-Voigt law along the probe's axis at the
    steady press F = press_force, from Drake's hydroelastic force law F(x)
    (diagrams/hydroelastic_law.py), x_F its depth: k is the secant F / x_F,
    so that k and the true surface give the press where it is (x_F = F / k
    past the surface; the box's E A / H at every depth); the damping is the
    local one at the press: sap's tau F'(x_F) (each contact polygon's is tau
    times its stiffness; tau: the sum of both relaxation times), lagged's
    and similar's Hunt-Crossley F(x) (1 + d x') gives d press_force. Also
    the tangent stiffness F'(x_F) ("tangent") and the depth of the surface
    a Kelvin-Voigt law with that tangent through the press puts below the
    true one, x_F - F / F'(x_F) ("tangent_surface_depth"). The capacity is
    the most the body pushes back, F at the depth the law holds to: pressed
    harder, the probe goes through."""
    law = press_law_of(plant, scene_graph, environment_body, tip_body)
    inspector = scene_graph.model_inspector()
    env, tip = (inspector.GetProximityProperties(plant.GetCollisionGeometriesForBody(b)[0])
                for b in (environment_body, tip_body))
    capacity = law.capacity()
    x_F = law.depth_at(min(press_force, capacity))
    tangent = law.stiffness(x_F)
    if approximation == "sap":
        tau = sum(p.GetPropertyOrDefault("material", "relaxation_time", 0.1)
                  for p in (env, tip))
        b = tau * tangent
    else:
        d = env.GetPropertyOrDefault("material", "hunt_crossley_dissipation", 0.0)
        b = d * press_force
    return {"k": press_force / x_F if x_F > 0 else tangent, "b": b, "capacity": capacity,
            "law": law, "press_depth": x_F, "tangent": tangent,
            "tangent_surface_depth": x_F - press_force / tangent if tangent > 0 else 0.0}


def set_hydroelastic_modulus(plant, scene_graph, body, modulus):
    """Replace the modulus of a body's compliant-hydroelastic geometry."""
    inspector = scene_graph.model_inspector()
    for gid in plant.GetCollisionGeometriesForBody(body):
        props = ProximityProperties(inspector.GetProximityProperties(gid))
        props.UpdateProperty("hydroelastic", "hydroelastic_modulus", modulus)
        scene_graph.AssignRole(plant.get_source_id(), gid, props, RoleAssign.kReplace)


def set_environment_stiffness(plant, scene_graph, environment_body, tip_body, stiffness,
                              press_force):
    """Give the environment the (secant) stiffness k against the probe's
    face at the press F = press_force, the truth's k (before Finalize): the
    box's modulus becomes E = k H / A at any press."""
    law = press_law_of(plant, scene_graph, environment_body, tip_body)
    set_hydroelastic_modulus(plant, scene_graph, environment_body,
                             law.modulus_for_secant(stiffness, press_force))


def set_coulomb_friction(plant, scene_graph, body, mu):
    """Give a body's collision geometries Coulomb friction mu (static and
    dynamic; before Finalize). Drake combines two geometries' mu as
    2 mu_1 mu_2 / (mu_1 + mu_2): both at mu, the contact's is mu."""
    inspector = scene_graph.model_inspector()
    for gid in plant.GetCollisionGeometriesForBody(body):
        props = ProximityProperties(inspector.GetProximityProperties(gid))
        props.UpdateProperty("material", "coulomb_friction", CoulombFriction(mu, mu))
        scene_graph.AssignRole(plant.get_source_id(), gid, props, RoleAssign.kReplace)


def set_probe_face_side(plant, scene_graph, tip_body, side):
    """Scale the probe's square pressing face (its collision mesh, and the
    visual marking it, "tip_face_marker") to the side `side` (m), in its
    plane (before Finalize)."""
    inspector = scene_graph.model_inspector()
    (gid,) = plant.GetCollisionGeometriesForBody(tip_body)
    face = inspector.GetShape(gid)
    scale = side / face_side(face)[1]
    scene_graph.ChangeShape(plant.get_source_id(), gid, Mesh(
        face.source().path(), face.scale3() * [scale, scale, 1.0]))
    for vid in plant.GetVisualGeometriesForBody(tip_body):
        if inspector.GetName(vid).endswith("tip_face_marker"):
            marker = inspector.GetShape(vid)
            scene_graph.ChangeShape(plant.get_source_id(), vid,
                                    Box(side, side, marker.height()))


class Ur10Station(Diagram):
    """The UR10 (models/ur10.sdf) with the tool (models/tool.sdf: wrist
    sensor and probe) against the scenario's environment model, in a
    MultibodyPlant with hydroelastic contact, with the robot's sensors and
    servo, built from a UR10 scenario (its station, environment, task, controller and sensor
    sections): "plant" and "scene_graph"; "wrist_force" (TaredWristForce:
    the wrist's force on the probe, tared, in the task frame A);
    "force_sensor" (the thresholded sensor on that force); "tool_state"
    (ToolFrameState: the tip's [p, p'] in A); and the servo: "speedl"
    (SpeedlDifferentialIK: the speed command to joint setpoints every
    controller period), "gravity_compensation" and the plant's joint PD
    (station.joint_stiffness, joint_damping). With a Meshcat, also its
    visualizer and contact visualizer.

    The environment's "surface" frame is welded at environment.surface_position,
    turned by environment.rpy_deg about that point, and the arm starts with
    the tool turned by the same rotation, so that the probe's flat face is
    parallel to the surface; with station.probe_tip "ball" the tool is
    models/tool_ball.sdf and starts vertical (the ball's force follows the
    surface's normal). environment.friction, when set, becomes both the
    environment's and the probe's Coulomb friction (so the contact's).

    .. pydrake_system::

        name: Ur10Station
        input_ports:
        - velocity_command
        output_ports:
        - measured_state
        - measured_force
        - contact
        - true_force
        - arm_state
        - arm_desired_state
        - contact_results
        - query_object
        - body_poses

    Input port:
      velocity_command (3): the tool's speed in A (speedl's), sampled every
        controller period one plant step after the period starts (the
        computation's latency); its z component only, all three with
        a `!PressAndSlide` task (SpeedlSampler's translational mode).
    Output ports:
      measured_state (6): the tip's [p, p'] in A.
      measured_force (3), contact (1): the thresholded sensor's reading and
        whether it is above beta.
      true_force (3): the tared wrist force in A (what the sensor reads).
      arm_state (12): the arm's joint positions and velocities.
      arm_desired_state (12): the joint servo's setpoints.
      contact_results, query_object, body_poses: the plant's and the scene
        graph's.

    The samplers run at the control period from t = 0, on plant steps: the
    plant's step (an unrestricted update: its output ports are sampled)
    comes first, so a sample at t reads the force and the kinematics of the
    step ending at t + time_step, together. (Loggers, which publish before
    the updates, read the step ending at t: the tool's state and force are
    computed twice per period. Unsampled output ports would share them, but
    pair the state at t with the force of the step after it: measured, the
    plate's estimated b doubled.)

    Raises ReachError (the surface is out of reach), ModelFileError and
    ForceCapacityError. Attributes: plant, scene_graph, arm, tool; q0 (the
    start configuration: the tip start_gap above the surface), qdot0 (the
    start joint velocities: the approach speed, as speedl gives once it
    runs); start_tool_position (the tip's start position in A); axes ([2]:
    the task's z); truth (along z, as one-element lists: "k", "b" (the
    secant stiffness F_d / x_F and the damping at the press F_d, see
    hydroelastic_truth), "p_e" (the true surface, where the force
    vanishes), "capacity"; and "law": the force law's shape, E, A, the
    face's side, depth, H (box) or R (sphere), the press depth x_F, the
    tangent stiffness there and the tangent law's surface depth; with a
    turned surface or a `!PressAndSlide` task also "normal", the surface's unit
    normal in world, out of it, at the surface point); probe (the probe
    body); camera_target (world point to frame: the surface under the tip);
    cylinder_axis (a cylinder environment's axis in world, (point, unit
    direction), else None), cylinder_radius (m, else None) and p_probe_ball
    (a ball probe's centre on the probe body, else None): with both, the
    true normal under the probe is the cylinder's radius through the ball's
    centre (systems/cylinder_normal.py; `curved`). Beside the interface
    every station has (diagrams/stations.py): R_SW (the task frame A in
    world: R_AW), world_down_axes (["z"]: A's z points down), command
    ("velocity_command"), log_period (the controller's period), logged
    (LOGGED), surface_normal (the surface's unit normal in world at the
    surface point), add_truth_systems.
    """

    def __init__(self, scenario, meshcat=None):
        Diagram.__init__(self)
        u, m, cc = scenario.station, scenario.environment, scenario.controller
        plane = isinstance(scenario.task, PressAndSlide)
        if not cc.period > 0:
            raise ValueError("controller.period: must be > 0 on the UR10 (its control "
                             "period)")
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
            time_step=u.time_step, contact_model="hydroelastic_with_fallback",
            discrete_contact_approximation=u.contact_approximation), builder)
        parser = offline_parser(plant)
        arm = add_model(parser, model_file("ur10"), "models/ur10.sdf")
        tool_name = "tool" if u.probe_tip == "flat" else "tool_ball"
        tool = add_model(parser, model_file(tool_name), f"models/{tool_name}.sdf")
        env = add_model(parser, environment_file(m.model),
                        "environment.model")
        if not plant.HasFrameNamed("surface", env):
            raise ModelFileError(f"environment.model: {m.model} has no "
                                 "frame named 'surface' (the top of its compliant body)")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
        plant.WeldFrames(plant.GetFrameByName("flange", arm),
                         plant.GetFrameByName("sensor_frame", tool))
        # The surface frame turned by environment.rpy_deg about the surface point.
        tilted = any(a != 0 for a in m.rpy_deg)
        R_WS = surface_rotation(m) if tilted else None
        X_WS = RigidTransform(R_WS, np.asarray(m.surface_position, float)) if tilted \
            else RigidTransform(np.asarray(m.surface_position, float))
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("surface", env), X_WS)
        # (GetJointActuatorIndices(instance) is empty before Finalize: filter all.)
        arm_actuators = [i for i in plant.GetJointActuatorIndices()
                         if plant.get_joint_actuator(i).model_instance() == arm]
        for i, index in enumerate(arm_actuators):
            plant.get_mutable_joint_actuator(index).set_controller_gains(
                PdControllerGains(p=u.joint_stiffness[i], d=u.joint_damping[i]))
        env_body = plant.GetFrameByName("surface", env).body()
        probe = plant.GetBodyByName("probe", tool)
        if u.probe_face_side > 0:
            set_probe_face_side(plant, scene_graph, probe, u.probe_face_side)
        press_force = float(np.linalg.norm(cc.desired_force)) if plane else cc.desired_force[2]
        # A !PatchedPlate's tiles (diagrams/tiled_plate.py) replace the plate's box.
        tiles = add_tiles(plant, scene_graph, env_body, plant.GetFrameByName(
            "surface", env).GetFixedPoseInBodyFrame(), m, probe, press_force,
            u.contact_approximation) if isinstance(m, PatchedPlate) else None
        env_id = plant.GetCollisionGeometriesForBody(env_body)[0]
        if tiles is None and (m.modulus > 0 or m.stiffness > 0) and not \
                scene_graph.model_inspector().GetProximityProperties(env_id).HasProperty(
                    "hydroelastic", "compliance_type"):
            raise ModelFileError(
                f"environment.{'modulus' if m.modulus > 0 else 'stiffness'}"
                f": must be 0 with {m.model}, a point contact (no hydroelastic "
                "modulus)")
        if tiles is None and m.modulus > 0:
            set_hydroelastic_modulus(plant, scene_graph, env_body, m.modulus)
        elif tiles is None and m.stiffness > 0:  # (validation excludes both)
            set_environment_stiffness(plant, scene_graph, env_body, probe,
                                      m.stiffness, cc.desired_force[2])
        if m.friction > 0:
            for body in (env_body, probe):
                set_coulomb_friction(plant, scene_graph, body, m.friction)
        plant.Finalize()

        tip = plant.GetFrameByName("tip", tool)
        surface = np.asarray(m.surface_position, float)
        # The probe's flat face parallel to the surface (a rigid face meeting it
        # at an angle would touch on its rim, and Drake's hydroelastic force on a
        # rigid face is along the face's own normal, not the surface's); a ball
        # probe stays vertical (its force follows the surface's normal).
        q0 = solve_start_configuration(plant, arm, tip, surface + [0.0, 0.0, u.start_gap],
                                       R_turn=R_WS if u.probe_tip == "flat" else None)
        plant.SetDefaultPositions(arm, q0)
        # The arm starts moving at the approach speed (as speedl does once it runs).
        context = plant.CreateDefaultContext()
        J = plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kV, tip, np.zeros(3), plant.world_frame(),
            plant.world_frame())
        qdot0 = damped_pseudoinverse_solve(
            J, np.concatenate([np.zeros(3), R_AW.T @ [0.0, 0.0, approach_speed(scenario)]]),
            1e-6)
        truth = tiled_truth(tiles, press_force) if tiles is not None else hydroelastic_truth(
            plant, scene_graph, env_body, probe, u.contact_approximation, cc.desired_force[2])
        limit = CAPACITY_MARGIN * truth["capacity"]
        if not cc.desired_force[2] <= limit:
            raise ForceCapacityError(
                f"controller.desired_force[2]: must be at most {limit:.4g} N, half the "
                f"{m.model} model's capacity of {truth['capacity']:.4g} N (at "
                f"{1e3 * truth['law'].depth:.3g} mm deep; pressed harder the probe goes "
                f"through) (got {cc.desired_force[2]!r})")
        # The schedule's gains before an estimate, and the guarded approach,
        # assume no environment is stiffer than max_expected_stiffness.
        # (A relative 1e-9 for the modulus's round trip: k = (k H / A) A / H.)
        if (cc.gain_schedule == "estimate" or cc.guarded_approach) and \
                truth["tangent"] > cc.max_expected_stiffness * (1.0 + 1e-9):
            raise StiffnessLimitError(
                f"controller.max_expected_stiffness: must be at least the "
                f"{m.model} model's k = {truth['tangent']:.4g} N/m "
                f"(got {cc.max_expected_stiffness!r})")

        # The station's own systems: the compiled ones (systems.compiled) or
        # the Python systems they mirror (diagrams.implementations).
        own = compiled if compiled_station_systems(scenario) else PYTHON_SYSTEMS
        wrist = builder.AddNamedSystem("wrist_force", own.TaredWristForce(
            plant, plant.GetJointByName("probe_mount", tool), probe, R_AW))
        for name in ("reaction_forces", "body_poses", "body_spatial_velocities",
                     "body_spatial_accelerations"):
            builder.Connect(getattr(plant, f"get_{name}_output_port")(),
                            wrist.GetInputPort(name))
        tool_state = builder.AddNamedSystem("tool_state", own.ToolFrameState(
            plant, probe, tip.GetFixedPoseInBodyFrame().translation(), R_AW))
        builder.Connect(plant.get_body_poses_output_port(),
                        tool_state.GetInputPort("body_poses"))
        builder.Connect(plant.get_body_spatial_velocities_output_port(),
                        tool_state.GetInputPort("body_spatial_velocities"))
        sensor = builder.AddNamedSystem("force_sensor", scenario_force_sensor(
            scenario.sensor, scenario.simulation_duration))
        builder.Connect(wrist.GetOutputPort("force"), sensor.GetInputPort("force"))
        # The speed command reaches the joint servo one plant step after the
        # samplers' period starts (the computation's latency).
        speedl = builder.AddNamedSystem("speedl", own.SpeedlDifferentialIK(
            plant, arm, tip, R_AW, q0, period=cc.period, offset=u.time_step,
            hold_gain=u.hold_gain, qdot0=qdot0, translational=plane))
        gravity = builder.AddNamedSystem("gravity_compensation", own.GravityCompensation(
            plant, arm, q0, cc.period))
        builder.Connect(plant.get_state_output_port(arm), speedl.GetInputPort("robot_state"))
        builder.Connect(plant.get_state_output_port(arm),
                        gravity.GetInputPort("robot_state"))
        builder.Connect(speedl.GetOutputPort("desired_state"),
                        plant.get_desired_state_input_port(arm))
        builder.Connect(gravity.GetOutputPort("actuation"),
                        plant.get_actuation_input_port(arm))

        if meshcat is not None:
            from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams
            from pydrake.multibody.meshcat import ContactVisualizer, ContactVisualizerParams
            MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat,
                                           MeshcatVisualizerParams(publish_period=cc.period))
            ContactVisualizer.AddToBuilder(builder, plant, meshcat, ContactVisualizerParams(
                publish_period=cc.period, newtons_per_meter=200.0))

        builder.ExportInput(speedl.GetInputPort("velocity_command"), "velocity_command")
        builder.ExportOutput(tool_state.GetOutputPort("state"), "measured_state")
        for name in ("measured_force", "contact"):
            builder.ExportOutput(sensor.GetOutputPort(name), name)
        builder.ExportOutput(wrist.GetOutputPort("force"), "true_force")
        builder.ExportOutput(plant.get_state_output_port(arm), "arm_state")
        builder.ExportOutput(speedl.GetOutputPort("desired_state"), "arm_desired_state")
        builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
        builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
        builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
        builder.BuildInto(self)

        self.plant, self.scene_graph, self.arm, self.tool = plant, scene_graph, arm, tool
        self.q0, self.qdot0 = q0, qdot0
        self.own_systems = own
        self.start_tool_position = R_AW @ tip.CalcPoseInWorld(context).translation()
        self.axes = [2]
        law = truth["law"]
        self.truth = {"k": [truth["k"]], "b": [truth["b"]],
                      "p_e": [float((R_AW @ surface)[2])],
                      "capacity": [truth["capacity"]],
                      "law": {**law.truth_fields(),
                              **{key: truth[key] for key in (
                                  "press_depth", "tangent", "tangent_surface_depth")}}}
        if tilted or plane:  # the surface's unit normal (world, out of it)
            self.truth["normal"] = X_WS.rotation().matrix()[:, 2].tolist()
        self.probe = probe
        self.camera_target = surface.tolist()
        # On tiles, the field under the probe's face (its yaw in the plate's
        # frame at the start, held by speedl) and the plate's frame in A.
        self.stiffness_field, self.plane_axes, self.plane_point = None, None, None
        if tiles is not None:
            x_S = X_WS.rotation().inverse() @ probe.body_frame().CalcPoseInWorld(
                context).rotation().matrix()[:, 0]
            self.stiffness_field = dc.replace(tiles, face_yaw=float(np.arctan2(x_S[1],
                                                                               x_S[0])))
            self.plane_axes = R_AW @ X_WS.rotation().matrix()
            self.plane_point = R_AW @ surface
            self.X_WS, self.p_probe_face = X_WS, tip.GetFixedPoseInBodyFrame().translation()
        # A cylinder's axis (world: a point, the unit direction), whose radius
        # through the ball's centre is the true normal under a ball probe;
        # and the ball's centre on the probe body. None otherwise.
        self.cylinder_axis, self.cylinder_radius, self.p_probe_ball = None, None, None
        inspector = scene_graph.model_inspector()
        if isinstance(inspector.GetShape(env_id), Cylinder):
            env_surface = plant.GetFrameByName("surface", env)
            X_WG = X_WS @ env_surface.GetFixedPoseInBodyFrame().inverse() @ \
                inspector.GetPoseInFrame(env_id)
            self.cylinder_axis = (X_WG.translation().tolist(),
                                  X_WG.rotation().matrix()[:, 2].tolist())
            self.cylinder_radius = float(inspector.GetShape(env_id).radius())
        if u.probe_tip == "ball":
            self.p_probe_ball = plant.GetFrameByName("ball_centre", tool) \
                .GetFixedPoseInBodyFrame().translation().tolist()
        self.curved = self.cylinder_axis is not None and self.p_probe_ball is not None
        self.surface_normal = X_WS.rotation().matrix()[:, 2].tolist()
        self.R_SW = R_AW
        self.world_down_axes = ("z",)
        self.command = "velocity_command"
        self.log_period = cc.period
        self.logged = {name: ("station", port) for name, port in LOGGED.items()}

    def add_truth_systems(self, builder: DiagramBuilder) -> dict:
        """Add the systems beside this station (already in `builder`) that
        compute its truth for the logs, none of which feeds the loop, and
        return their signals {name: (system, port)}: the contact force on
        the probe from the plant's contact results ("contact_force_world",
        world) and the surface's unit normal ("contact_normal_world", world,
        out of it: the surface's; on a cylinder pressed with a ball probe
        the cylinder's normal through the ball's centre, CylinderNormal)."""
        force = builder.AddNamedSystem("contact_force", self.own_systems.ContactForceOnBody(
            self.plant, self.probe))
        builder.Connect(self.GetOutputPort("contact_results"),
                        force.GetInputPort("contact_results"))
        logged = {"contact_force_world": ("contact_force", "force")}
        if self.stiffness_field is not None:
            builder.AddNamedSystem("tiled_plate_truth", TiledPlateTruth(
                self.stiffness_field, int(self.probe.index()), self.p_probe_face, self.X_WS))
            builder.Connect(self.GetOutputPort("body_poses"),
                            builder.GetSubsystemByName("tiled_plate_truth").GetInputPort(
                                "body_poses"))
            logged.update({name: ("tiled_plate_truth", name) for name in (
                "stiffness_truth", "damping_truth", "surface_position_2d")})
        if self.curved:
            normal = builder.AddNamedSystem("contact_normal", CylinderNormal(
                self.plant, self.probe, self.p_probe_ball, *self.cylinder_axis))
            builder.Connect(self.GetOutputPort("body_poses"), normal.GetInputPort("body_poses"))
            return {**logged, "contact_normal_world": ("contact_normal", "normal")}
        builder.AddNamedSystem("contact_normal", ConstantVectorSource(
            np.asarray(self.surface_normal, float)))
        return {**logged, "contact_normal_world": ("contact_normal", "y0")}

    def true_contact_force(self, logs) -> np.ndarray:
        """The true contact force of the probe on the environment at every
        logged sample, in A (from contact_force_world, the environment's on
        the probe in world)."""
        return -np.asarray(logs["contact_force_world"], float) @ self.R_SW.T

    def true_normals(self, logs) -> np.ndarray:
        """The surface's true unit normal under the probe (world, out of it)
        at every logged sample (contact_normal_world)."""
        return np.asarray(logs["contact_normal_world"], float)

    def surface_offsets(self, normals) -> np.ndarray:
        """The offset n.p0 (m, world) of the surface's tangent plane with each
        unit normal (rows): the plane's through the surface point; on a
        cylinder the tangent plane's with that normal, n.a + R."""
        normals = np.asarray(normals, float)
        if self.curved:
            return normals @ np.asarray(self.cylinder_axis[0], float) + self.cylinder_radius
        return normals @ np.asarray(self.camera_target, float)

    def initialize(self, root_context: Context) -> None:
        """Set the arm's start velocities (qdot0) in a Context of any diagram
        holding this station (its root Context); its start configuration q0
        is the plant's default."""
        self.plant.SetVelocities(self.plant.GetMyMutableContextFromRoot(root_context),
                                 self.arm, self.qdot0)
