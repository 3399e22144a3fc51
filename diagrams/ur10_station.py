"""The paper's experiments (Section 5) as one Drake diagram: a UR10 with a
wrist force sensor and a probe, in a MultibodyPlant with hydroelastic
contact, against an aluminium plate or a balloon whose position the
controller is not told."""

import dataclasses as dc

import numpy as np
from pydrake.geometry import (Box, Mesh, ProximityProperties, ReadObjToTriangleSurfaceMesh,
                              RoleAssign)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import JacobianWrtVariable, PdControllerGains
from pydrake.systems.framework import DiagramBuilder

from diagrams.contact_loop import add_contact_loop, add_loggers
from diagrams.point_mass_station import Station
from models import model_file, offline_parser
from systems.gravity_compensation import GravityCompensation
from systems.speedl_differential_ik import SpeedlDifferentialIK, damped_pseudoinverse_solve
from systems.tared_wrist_force import TaredWristForce
from systems.tool_frame_state import ToolFrameState

# The task frame A: x along world x, z along world -z (down, into the
# surface), so positions and forces along A's z read like the paper's p and F.
R_AW = np.diag([1.0, -1.0, -1.0])
# The reference configuration: tool straight down (models/README.md).
Q_DOWN = np.array([0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0])
# What the loop logs, multiplexed, every controller period.
LOOP_LOGGED = {
    "state": ("tool_state", "state"),
    "true_force": ("wrist_force", "force"),
    "measured_force": ("force_sensor", "measured_force"),
    "control_force": ("controller", "control_force"),
    "velocity_command": ("controller", "velocity_command"),
}


class ReachError(ValueError):
    """The scenario's surface lies out of the robot's reach."""


class ModelFileError(ValueError):
    """A model file does not parse, or lacks what the station needs."""


class ForceCapacityError(ReachError):
    """The desired force lies beyond what the environment model can hold
    (handled as ReachError: one line naming the field, exit code 2)."""


# The most of its capacity (the force at which the probe punches through)
# the desired force may ask: the press overshoots the desired force on
# contact (the plate's by 19 %, README) and the controller's damping acts
# only once the force is read, so half leaves room for the force to double.
CAPACITY_MARGIN = 0.5


def environment_file(name):
    """models/NAME.sdf for a model name, or NAME itself for a file path."""
    return name if name.endswith((".sdf", ".urdf", ".xml")) else model_file(name)


def add_model(parser, path, field):
    """The model instance of one file, or ModelFileError naming the field."""
    try:
        return parser.AddModels(path)[0]
    except (RuntimeError, IndexError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise ModelFileError(f"{field}: the model file {path} does not parse: {first}") \
            from None


@dc.dataclass
class Ur10Station(Station):
    """A Station (the truth along the task z axis; initialize sets the arm's
    start velocity) with the arm's start configuration."""
    q0: np.ndarray
    camera_target: list  # world point to frame: the surface under the tip


def solve_start_configuration(plant, instance, tool_frame, p_WT, q_seed=Q_DOWN,
                              iterations=100):
    """q with the tool frame at p_WT and oriented as at q_seed (damped
    Newton steps on the tool's spatial Jacobian). Raises ReachError."""
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, instance, q_seed)
    R_target = tool_frame.CalcPoseInWorld(context).rotation()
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
        f"ur10.surface_position: the tool cannot reach {np.round(p_WT, 4).tolist()} "
        f"(residual {np.linalg.norm(error):.3g}); keep the surface within about 1.2 m of "
        "the base and below the shoulder")


def flat_punch_law(plant, scene_graph, environment_body, tip_body):
    """The geometry of the hydroelastic force law between the probe's flat
    pressing face (its only collision geometry: an open mesh of that face)
    and the environment's compliant box, pressed along the box's z at its
    "surface" frame: the modulus E, the box's smallest half-dimension H, the
    face's area A, and the depth to which the pressure under the face rises
    linearly (H, or less where the face is nearer a side of the box than H:
    the pressure field is based on the distance to the nearest face)."""
    inspector = scene_graph.model_inspector()

    def proximity(body):
        (gid,) = [g for g in plant.GetCollisionGeometriesForBody(body)]
        return gid, inspector.GetProximityProperties(gid)

    env_id, env = proximity(environment_body)
    tip_id, tip = proximity(tip_body)
    box, face = inspector.GetShape(env_id), inspector.GetShape(tip_id)
    if not (isinstance(box, Box) and isinstance(face, Mesh)):
        raise ValueError("the truth needs a compliant box and a probe whose collision "
                         "geometry is its flat pressing face, a mesh")
    mesh = ReadObjToTriangleSurfaceMesh(face.source().path(), face.scale3())
    A = mesh.total_area()
    centre = np.mean([mesh.vertex(i) for i in range(mesh.num_vertices())], axis=0)
    radius = max(np.linalg.norm(mesh.vertex(i) - centre) for i in range(mesh.num_vertices()))
    H = min(box.size()) / 2
    surface = plant.GetFrameByName("surface", environment_body.model_instance())
    X_BG = inspector.GetPoseInFrame(env_id)
    p_GS = X_BG.inverse() @ surface.GetFixedPoseInBodyFrame().translation()
    side = min(box.width() / 2 - abs(p_GS[0]), box.depth() / 2 - abs(p_GS[1])) - radius
    E = env.GetProperty("hydroelastic", "hydroelastic_modulus")
    return {"E": E, "H": H, "A": A, "depth": max(0.0, min(H, side)), "env": env, "tip": tip}


def hydroelastic_truth(plant, scene_graph, environment_body, tip_body, approximation,
                       press_force):
    """The environment's stiffness and damping along the probe's axis, from
    the hydroelastic force law (REFERENCE.md section 3): a rigid flat face of
    area A pressed into a compliant box of modulus E and smallest
    half-dimension H gives k = E A / H; sap adds b = tau k (tau: the sum of
    both relaxation times); lagged/similar give Hunt-Crossley damping
    F = k x (1 + d x'), reported as its effective value d k x at the
    steady press F = press_force. The capacity is the most the box pushes
    back, k times the depth the law holds to (E A at H): pressed harder,
    the probe goes through."""
    law = flat_punch_law(plant, scene_graph, environment_body, tip_body)
    env, tip = law["env"], law["tip"]
    k = law["E"] * law["A"] / law["H"]
    if approximation == "sap":
        tau = sum(p.GetPropertyOrDefault("material", "relaxation_time", 0.1)
                  for p in (env, tip))
        b = tau * k
    else:
        d = env.GetPropertyOrDefault("material", "hunt_crossley_dissipation", 0.0)
        b = d * press_force
    return {"k": k, "b": b, "E": law["E"], "H": law["H"], "A": law["A"],
            "depth": law["depth"], "capacity": k * law["depth"]}


def set_hydroelastic_modulus(plant, scene_graph, body, modulus):
    """Replace the modulus of a body's compliant-hydroelastic geometry."""
    inspector = scene_graph.model_inspector()
    for gid in plant.GetCollisionGeometriesForBody(body):
        props = ProximityProperties(inspector.GetProximityProperties(gid))
        props.UpdateProperty("hydroelastic", "hydroelastic_modulus", modulus)
        scene_graph.AssignRole(plant.get_source_id(), gid, props, RoleAssign.kReplace)


def set_environment_stiffness(plant, scene_graph, environment_body, tip_body, stiffness):
    """Give the environment the stiffness k against the probe's face: its
    modulus becomes E = k H / A (before Finalize)."""
    law = flat_punch_law(plant, scene_graph, environment_body, tip_body)
    set_hydroelastic_modulus(plant, scene_graph, environment_body,
                             stiffness * law["H"] / law["A"])


def build_ur10_station(scenario, meshcat=None):
    """The closed loop of a UR10 scenario, logged every controller period."""
    u, cc = scenario.ur10, scenario.controller
    if not cc.period > 0:
        raise ValueError("controller.period: must be > 0 on the UR10 (its control period)")
    # The samplers run at the control period from t = 0, on plant steps: the
    # plant's step (an unrestricted update: its output ports are sampled)
    # comes first, so a sample at t reads the force and the kinematics of the
    # step ending at t + time_step, together. (The loggers, which publish
    # before the updates, read the step ending at t: the tool's state and
    # force are computed twice per period. Unsampled output ports would
    # share them, but pair the state at t with the force of the step after
    # it: measured, the plate's estimated b doubled.) The speed command
    # reaches the joint servo one plant step later (the computation's
    # latency).
    sample = u.time_step
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=u.time_step, contact_model="hydroelastic",
        discrete_contact_approximation=u.contact_approximation), builder)
    parser = offline_parser(plant)
    arm = add_model(parser, model_file("ur10"), "models/ur10.sdf")
    tool = add_model(parser, model_file("tool"), "models/tool.sdf")
    env = add_model(parser, environment_file(u.environment_model), "ur10.environment_model")
    if not plant.HasFrameNamed("surface", env):
        raise ModelFileError(f"ur10.environment_model: {u.environment_model} has no frame "
                             "named 'surface' (the top of its compliant body)")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    plant.WeldFrames(plant.GetFrameByName("flange", arm),
                     plant.GetFrameByName("sensor_frame", tool))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("surface", env),
                     RigidTransform(np.asarray(u.surface_position, float)))
    # (GetJointActuatorIndices(instance) is empty before Finalize: filter all.)
    arm_actuators = [i for i in plant.GetJointActuatorIndices()
                     if plant.get_joint_actuator(i).model_instance() == arm]
    for i, index in enumerate(arm_actuators):
        plant.get_mutable_joint_actuator(index).set_controller_gains(
            PdControllerGains(p=u.joint_stiffness[i], d=u.joint_damping[i]))
    env_body = plant.GetFrameByName("surface", env).body()
    probe = plant.GetBodyByName("probe", tool)
    if u.environment_modulus > 0:
        set_hydroelastic_modulus(plant, scene_graph, env_body, u.environment_modulus)
    elif u.environment_stiffness > 0:  # (validation excludes both)
        set_environment_stiffness(plant, scene_graph, env_body, probe, u.environment_stiffness)
    plant.Finalize()

    tip = plant.GetFrameByName("tip", tool)
    surface = np.asarray(u.surface_position, float)
    q0 = solve_start_configuration(plant, arm, tip, surface + [0.0, 0.0, u.start_gap])
    plant.SetDefaultPositions(arm, q0)
    # The arm starts moving at the approach speed (as speedl does once it runs).
    context = plant.CreateDefaultContext()
    J = plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, tip, np.zeros(3), plant.world_frame(),
        plant.world_frame())
    qdot0 = damped_pseudoinverse_solve(
        J, np.concatenate([np.zeros(3), R_AW.T @ [0.0, 0.0, u.approach_speed]]), 1e-6)
    truth = hydroelastic_truth(plant, scene_graph, env_body, probe,
                               u.contact_approximation, cc.desired_force[2])
    limit = CAPACITY_MARGIN * truth["capacity"]
    if not cc.desired_force[2] <= limit:
        raise ForceCapacityError(
            f"controller.desired_force[2]: must be at most {limit:.4g} N, half the "
            f"{u.environment_model} model's capacity of {truth['capacity']:.4g} N (k = "
            f"{truth['k']:.4g} N/m to {1e3 * truth['depth']:.3g} mm deep; pressed harder the "
            f"probe goes through) (got {cc.desired_force[2]!r})")
    truth = {"k": [truth["k"]], "b": [truth["b"]], "p_e": [float((R_AW @ surface)[2])],
             "capacity": [truth["capacity"]],
             "law": {key: truth[key] for key in ("E", "H", "A", "depth")}}

    wrist = builder.AddNamedSystem("wrist_force", TaredWristForce(
        plant, plant.GetJointByName("probe_mount", tool), probe, R_AW))
    for name in ("reaction_forces", "body_poses", "body_spatial_velocities",
                 "body_spatial_accelerations"):
        builder.Connect(getattr(plant, f"get_{name}_output_port")(),
                        wrist.GetInputPort(name))
    tool_state = builder.AddNamedSystem("tool_state", ToolFrameState(
        plant, probe, tip.GetFixedPoseInBodyFrame().translation(), R_AW))
    builder.Connect(plant.get_body_poses_output_port(), tool_state.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(),
                    tool_state.GetInputPort("body_spatial_velocities"))
    # Free motion: approach along z at the commanded speed from the start pose.
    p0 = R_AW @ tip.CalcPoseInWorld(context).translation()
    loop = add_contact_loop(
        builder, scenario, tool_state.GetOutputPort("state"), wrist.GetOutputPort("force"),
        polynomial=[[p0[0]], [p0[1]], [p0[2], u.approach_speed]], offset=0.0,
        controller_options={"initial_velocity": [0.0, 0.0, u.approach_speed]}, axes=[2])
    speedl = builder.AddNamedSystem("speedl", SpeedlDifferentialIK(
        plant, arm, tip, R_AW, q0, period=cc.period, offset=sample,
        hold_gain=u.hold_gain, qdot0=qdot0))
    gravity = builder.AddNamedSystem("gravity_compensation", GravityCompensation(
        plant, arm, q0, cc.period))
    builder.Connect(loop.command, speedl.GetInputPort("velocity_command"))
    builder.Connect(plant.get_state_output_port(arm), speedl.GetInputPort("robot_state"))
    builder.Connect(plant.get_state_output_port(arm), gravity.GetInputPort("robot_state"))
    builder.Connect(speedl.GetOutputPort("desired_state"),
                    plant.get_desired_state_input_port(arm))
    builder.Connect(gravity.GetOutputPort("actuation"), plant.get_actuation_input_port(arm))

    if meshcat is not None:
        from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams
        from pydrake.multibody.meshcat import ContactVisualizer, ContactVisualizerParams
        MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat,
                                       MeshcatVisualizerParams(publish_period=cc.period))
        ContactVisualizer.AddToBuilder(builder, plant, meshcat, ContactVisualizerParams(
            publish_period=cc.period, newtons_per_meter=200.0))

    loop_logger, estimate_logger = add_loggers(builder, LOOP_LOGGED, loop.estimator,
                                               cc.period)
    diagram = builder.Build()

    def initialize(root_context):
        plant.SetVelocities(plant.GetMyMutableContextFromRoot(root_context), arm, qdot0)

    return Ur10Station(diagram, loop_logger, estimate_logger, LOOP_LOGGED, [2], truth,
                       initialize, q0, surface.tolist())
