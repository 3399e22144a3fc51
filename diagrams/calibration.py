"""Calibration of the experiments' contact: the probe on a vertical guide,
pressed into an environment model with known forces and driven at known
speeds, its contact force read from the plant's hydroelastic contact results,
and k and b fitted. It confirms the truth that ur10_station.hydroelastic_truth
derives from the force law."""

import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import FixedOffsetFrame, PdControllerGains, PrismaticJoint
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from diagrams.ur10_station import hydroelastic_truth, set_environment_stiffness
from models import model_file, offline_parser

ENVIRONMENT_BODY = {"aluminium_plate": "plate", "balloon": "balloon"}


@dc.dataclass
class ProbeRig:
    """The tool on a prismatic guide whose position is the tip's depth below
    the environment's surface (0 = touching, positive = pressing)."""
    diagram: object
    plant: object
    scene_graph: object
    tool: object
    environment: object
    slider: object


def probe_rig(environment_model, approximation="sap", time_step=1e-3, added_mass=0.0,
              drive=None, stiffness=None):
    """A ProbeRig. `drive`: None (the guide is free: gravity presses), a force
    (N, along the depth, applied by the guide's actuator), or (depth0, speed,
    stiffness, damping): a PD servo driving the depth along depth0 + speed t.
    `stiffness` (N/m): set the environment's k as ur10.environment_stiffness
    does."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=time_step, contact_model="hydroelastic",
        discrete_contact_approximation=approximation), builder)
    parser = offline_parser(plant)
    tool = parser.AddModels(model_file("tool"))[0]
    env = parser.AddModels(model_file(environment_model))[0]
    plant.WeldFrames(plant.world_frame(),
                     plant.GetFrameByName(ENVIRONMENT_BODY[environment_model], env))
    p_S = plant.GetFrameByName("surface", env).GetFixedPoseInBodyFrame().translation()
    X_ST = _tip_in_sensor_frame()
    # Guide frame G: z down, origin where the sensor frame sits when the tip
    # touches the surface frame's point.
    guide = plant.AddFrame(FixedOffsetFrame(
        "guide", plant.world_frame(),
        RigidTransform(RotationMatrix.MakeXRotation(np.pi), [p_S[0], p_S[1], p_S[2] + X_ST])))
    slider = plant.AddJoint(PrismaticJoint(
        "guide_slider", guide, plant.GetFrameByName("sensor_frame", tool), [0, 0, 1]))
    actuator = plant.AddJointActuator("guide_actuator", slider)
    if added_mass:
        from pydrake.multibody.tree import SpatialInertia
        weight = plant.AddRigidBody("added_mass", tool, SpatialInertia.SolidCylinderWithMass(
            added_mass, 0.03, 0.03, [0, 0, 1]))
        plant.WeldFrames(plant.GetBodyByName("sensor", tool).body_frame(),
                         weight.body_frame(), RigidTransform([0, 0, -0.015]))
    if isinstance(drive, tuple):
        actuator.set_controller_gains(PdControllerGains(p=drive[2], d=drive[3]))
    if stiffness:
        set_environment_stiffness(
            plant, scene_graph, plant.GetBodyByName(ENVIRONMENT_BODY[environment_model], env),
            plant.GetBodyByName("probe", tool), stiffness)
    plant.Finalize()
    force = drive if isinstance(drive, (int, float)) else 0.0
    source = builder.AddSystem(ConstantVectorSource([float(force)]))
    builder.Connect(source.get_output_port(), plant.get_actuation_input_port(tool))
    if isinstance(drive, tuple):
        from pydrake.systems.primitives import TrajectorySource
        from pydrake.trajectories import PiecewisePolynomial
        ramp = PiecewisePolynomial.FirstOrderHold(
            [0.0, 100.0], np.array([[drive[0], drive[0] + 100.0 * drive[1]],
                                    [drive[1], drive[1]]]))
        desired = builder.AddSystem(TrajectorySource(ramp))
        builder.Connect(desired.get_output_port(), plant.get_desired_state_input_port(tool))
    return ProbeRig(builder.Build(), plant, scene_graph, tool, env, slider)


def _tip_in_sensor_frame():
    """Distance from the tool's sensor frame to its tip along the tool's z
    (from a plant holding the tool alone)."""
    from pydrake.multibody.plant import MultibodyPlant
    plant = MultibodyPlant(0.0)
    tool = offline_parser(plant).AddModels(model_file("tool"))[0]
    plant.Finalize()
    context = plant.CreateDefaultContext()
    return plant.GetFrameByName("tip", tool).CalcPose(
        context, plant.GetFrameByName("sensor_frame", tool)).translation()[2]


def contact_force_on_tool(rig, context):
    """The environment's normal force on the tool (N, positive pushing it out)."""
    plant, inspector = rig.plant, rig.scene_graph.model_inspector()
    results = plant.get_contact_results_output_port().Eval(context)
    total = 0.0
    for i in range(results.num_hydroelastic_contacts()):
        info = results.hydroelastic_contact_info(i)
        f = info.F_Ac_W().translational()[2]
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(info.contact_surface().id_M()))
        total += f if body.model_instance() == rig.tool else -f
    return total


def run_rig(rig, t_end, initial_depth=-1e-3, initial_rate=0.0):
    """(time, depth, depth rate, contact force) sampled every plant step."""
    simulator = Simulator(rig.diagram)
    context = rig.plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    rig.slider.set_translation(context, initial_depth)
    rig.slider.set_translation_rate(context, initial_rate)
    step = rig.plant.time_step()
    rows = []
    for n in range(1, int(round(t_end / step)) + 1):
        simulator.AdvanceTo(n * step)
        rows.append((n * step, rig.slider.get_translation(context),
                     rig.slider.get_translation_rate(context),
                     contact_force_on_tool(rig, context)))
    return np.array(rows).T


def calibrate(environment_model, forces, speeds, approximation="sap", stiffness=None):
    """Fit k from the settled depths under known forces, and b from the force
    at known pressing speeds (F - k x = b v), the environment's k set to
    `stiffness` if given. Returns a dict with the fits, the raw points and
    the truth of the force law."""
    depths = []
    for force in forces:
        rig = probe_rig(environment_model, approximation, drive=float(force),
                        stiffness=stiffness)
        _, x, v, f = run_rig(rig, 1.5)
        depths.append((x[-1], f[-1]))
    x_static, f_static = np.array(depths).T
    k = float(np.linalg.lstsq(x_static[:, None], f_static, rcond=None)[0][0])
    residual = []
    for speed in speeds:
        rig = probe_rig(environment_model, approximation,
                        drive=(-1e-3, speed, 1e6, 2e3), stiffness=stiffness)
        t, x, v, f = run_rig(rig, 1e-3 / speed + 0.004 / speed, initial_depth=-1e-3,
                             initial_rate=speed)
        pressing = (x > 5e-4) & (np.abs(v - speed) < 0.05 * speed)
        residual.append(np.column_stack([v[pressing], f[pressing] - k * x[pressing]]))
    vr = np.concatenate(residual)
    b = float(np.linalg.lstsq(vr[:, :1], vr[:, 1], rcond=None)[0][0])
    rig = probe_rig(environment_model, approximation, stiffness=stiffness)
    truth = hydroelastic_truth(
        rig.plant, rig.scene_graph,
        rig.plant.GetBodyByName(ENVIRONMENT_BODY[environment_model], rig.environment),
        rig.plant.GetBodyByName("probe", rig.tool), approximation, max(forces))
    return {"k": k, "b": b, "truth": truth,
            "static": {"force": f_static.tolist(), "depth": x_static.tolist()}}
