"""Calibration of the experiments' contact: the probe on a vertical guide,
pressed into an environment model with known forces and driven at known
speeds, its contact force read from the plant's hydroelastic contact results:
the settled depths against the force law F(x) of diagrams/hydroelastic_law.py,
the tangent stiffness at the largest force, and the damping fitted. It
confirms the truth that ur10_station.hydroelastic_truth derives from the law."""

import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import (FixedOffsetFrame, PdControllerGains, PrismaticJoint,
                                   SpatialInertia)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from diagrams.ur10_station import (hydroelastic_truth, set_environment_stiffness,
                                   set_probe_face_side)
from models import model_file, offline_parser

ENVIRONMENT_BODY = {"aluminium_plate": "plate", "balloon": "balloon", "balloon_box": "balloon"}
# The tangent stiffness: presses this fraction above and below the force.
TANGENT_STEP = 0.05
# A press has settled when the depth rate is below this (m/s); it is run
# for the first of these times (s) after which it has.
SETTLED_SPEED = 1e-5
SETTLE_TIMES = (1.5, 6.0)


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
              drive=None, stiffness=None, face_side=0.0, press_force=0.0):
    """A ProbeRig. `drive`: None (the guide is free: gravity presses), a force
    (N: the guide's actuator adds to the tool's weight what makes the
    settled contact force this), or (depth0, speed, stiffness, damping): a
    PD servo driving the depth along depth0 + speed t. `stiffness` (N/m):
    set the environment's (secant) k at `press_force` as
    environment.stiffness does; `face_side` (m): the probe's face, as
    station.probe_face_side sets it (0: the tool model's)."""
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
        weight = plant.AddRigidBody("added_mass", tool, SpatialInertia.SolidCylinderWithMass(
            added_mass, 0.03, 0.03, [0, 0, 1]))
        plant.WeldFrames(plant.GetBodyByName("sensor", tool).body_frame(),
                         weight.body_frame(), RigidTransform([0, 0, -0.015]))
    if isinstance(drive, tuple):
        actuator.set_controller_gains(PdControllerGains(p=drive[2], d=drive[3]))
    probe = plant.GetBodyByName("probe", tool)
    if face_side:
        set_probe_face_side(plant, scene_graph, probe, face_side)
    if stiffness:
        set_environment_stiffness(
            plant, scene_graph, plant.GetBodyByName(ENVIRONMENT_BODY[environment_model], env),
            probe, stiffness, press_force)
    plant.Finalize()
    force = 0.0
    if isinstance(drive, (int, float)):
        weight = plant.CalcTotalMass(plant.CreateDefaultContext(), [tool]) * \
            -plant.gravity_field().gravity_vector()[2]
        force = drive - weight
    source = builder.AddSystem(ConstantVectorSource([float(force)]))
    builder.Connect(source.get_output_port(), plant.get_actuation_input_port(tool))
    if isinstance(drive, tuple):
        ramp = PiecewisePolynomial.FirstOrderHold(
            [0.0, 100.0], np.array([[drive[0], drive[0] + 100.0 * drive[1]],
                                    [drive[1], drive[1]]]))
        desired = builder.AddSystem(TrajectorySource(ramp))
        builder.Connect(desired.get_output_port(), plant.get_desired_state_input_port(tool))
    return ProbeRig(builder.Build(), plant, scene_graph, tool, env, slider)


def _tip_in_sensor_frame():
    """Distance from the tool's sensor frame to its tip along the tool's z
    (from a plant holding the tool alone)."""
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


def calibrate(environment_model, forces, speeds, approximation="sap", stiffness=None,
              face_side=0.0):
    """Press with known forces (the settled depths x_i against the law:
    `law_error`, the largest |F(x_i) / f_i - 1|; the secant k = F / x at
    the largest force F), measure the tangent stiffness at F (presses at
    F (1 -+ TANGENT_STEP): dF / dx, "tangent"), and fit the damping from
    the force at known pressing speeds over the deeper 40 % of the press:
    F - F(x) = tau F'(x) v (sap, b = tau F'(x_F)) or d F(x) v
    (Hunt-Crossley, b = d F), beside a static c F(x). `stiffness`: the
    environment's (secant) k at F; `face_side`: the probe's face (0: the
    tool model's). Returns a dict with the fits, the raw points and the
    truth of the law."""
    press = max(forces)
    options = {"stiffness": stiffness, "face_side": face_side, "press_force": press}
    rig = probe_rig(environment_model, approximation, **options)
    truth = hydroelastic_truth(
        rig.plant, rig.scene_graph,
        rig.plant.GetBodyByName(ENVIRONMENT_BODY[environment_model], rig.environment),
        rig.plant.GetBodyByName("probe", rig.tool), approximation, press)
    law = truth["law"]

    def settle(force):
        # Hunt-Crossley damping is light at light presses (d F): let it ring down.
        for t_end in SETTLE_TIMES:
            rig = probe_rig(environment_model, approximation, drive=float(force), **options)
            _, x, v, f = run_rig(rig, t_end)
            if abs(v[-1]) < SETTLED_SPEED:
                break
        return x[-1], f[-1]

    x_static, f_static = np.array([settle(force) for force in forces]).T
    law_error = max(abs(law.force(x) / f - 1.0) for x, f in zip(x_static, f_static))
    (x_lo, f_lo), (x_hi, f_hi) = (settle(press * (1.0 + s * TANGENT_STEP)) for s in (-1, 1))
    tangent = float((f_hi - f_lo) / (x_hi - x_lo))
    k = float(f_static[np.argmax(f_static)] / x_static[np.argmax(f_static)])
    x_press = law.depth_at(press)
    rows = []
    for speed in speeds:
        start = 0.6 * x_press - 1e-3
        rig = probe_rig(environment_model, approximation,
                        drive=(start, speed, 1e6, 2e3), **options)
        t, x, v, f = run_rig(rig, (x_press - start) / speed, initial_depth=start,
                             initial_rate=speed)
        pressing = (x > start + 1e-3) & (np.abs(v - speed) < 0.05 * speed)
        shape = [law.stiffness(xi) if approximation == "sap" else law.force(xi)
                 for xi in x[pressing]]
        elastic = np.array([law.force(xi) for xi in x[pressing]])
        rows.append(np.column_stack([v[pressing] * shape, f[pressing] - elastic, elastic]))
    rows = np.concatenate(rows)
    # F - F(x) = dissipation x (the speed term) + scale x F(x): the second
    # column takes the mesh's small departure from the law (static, so it
    # does not grow with the speed), which the speeds tell apart.
    dissipation = float(np.linalg.lstsq(rows[:, [0, 2]], rows[:, 1], rcond=None)[0][0])
    b = dissipation * (truth["tangent"] if approximation == "sap" else press)
    return {"k": k, "tangent": tangent, "b": b, "law_error": law_error, "dissipation": dissipation,
            "truth": truth, "static": {"force": f_static.tolist(), "depth": x_static.tolist()}}


# model: (forces N, speeds m/s, the probe's face side m, as the scenario sets it)
CASES = {"aluminium_plate": ([10.0, 30.0, 50.0], [0.01, 0.03, 0.05], 0.0),
         "balloon_box": ([2.0, 5.0, 10.0], [0.01, 0.03, 0.05], 0.0),
         "balloon": ([0.5, 2.0, 5.0, 10.0], [0.01, 0.03, 0.05], 0.25)}
TABLE_HEADER = (f"{'environment':<16} {'law err':>8} {'k fitted':>9} {'k truth':>9} "
                f"{'tangent':>9} {'truth':>9} {'b fitted':>9} {'b truth':>8}   "
                "(forces N; speeds m/s; depths at the forces mm)")


def calibration_rows(models=tuple(CASES), approximation="sap"):
    """One line per environment model (CASES) as it is calibrated: the law's
    error, the fitted secant k, tangent and damping b beside the law's
    truth, and the settled depths at the forces."""
    for name in models:
        forces, speeds, face = CASES[name]
        r = calibrate(name, forces, speeds, approximation, face_side=face)
        t = r["truth"]
        depths = ", ".join(f"{1e3 * x:.2f}" for x in r["static"]["depth"])
        yield (f"{name:<16} {100 * r['law_error']:7.2f}% {r['k']:9.1f} {t['k']:9.1f} "
               f"{r['tangent']:9.1f} {t['tangent']:9.1f} {r['b']:9.2f} {t['b']:8.2f}   "
               f"({forces}; {speeds}; {depths})")
