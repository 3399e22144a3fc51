"""The robot and environment model files in models/ (see models/README.md).

Checks that every SDF parses into a hydroelastic SAP plant, that the UR10
matches its standard DH kinematics and published limits and masses, that the
contact geometries carry the intended hydroelastic properties, and that a flat
probe pressed into the plate or the balloon feels k = E A / H and b = tau k.
"""

import re
from pathlib import Path

import numpy as np
import pytest

from campaigns.studies.calibration import probe_rig, run_rig
from diagrams.scenario import ScenarioError, load_scenario
from diagrams.ur10_station import hydroelastic_truth, press_law_of
from models import offline_parser
from pydrake.geometry import (Box, Cylinder, HydroelasticContactRepresentation, Mesh,
                              ReadObjToTriangleSurfaceMesh, Role, Sphere)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

MODELS = Path(__file__).resolve().parents[1] / "models"
GRAVITY = 9.81  # Drake's default

# The standard DH parameters of the UR10 (CB3), as models/README.md lists them.
DH_D = [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922]
DH_A = [0.0, -0.612, -0.5723, 0.0, 0.0, 0.0]
DH_ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]
LINKS = ["base_link", "shoulder_link", "upper_arm_link", "forearm_link",
         "wrist_1_link", "wrist_2_link", "wrist_3_link"]
JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
          "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
MASSES = [4.0, 7.1, 12.7, 4.27, 2.0, 2.0, 0.365]
# Centres of mass of links 1..6 in DH frames 1..6 (the base's is not published).
COMS = [[0.021, 0, 0.027], [0.38, 0, 0.158], [0.24, 0, 0.068],
        [0, 0.007, 0.018], [0, 0.007, 0.018], [0, 0, -0.026]]
VELOCITY_LIMITS = np.radians([120, 120, 180, 180, 180, 180])
EFFORT_LIMITS = [330, 330, 150, 56, 56, 56]
POSITION_LIMITS = [2 * np.pi, 2 * np.pi, np.pi, 2 * np.pi, 2 * np.pi, 2 * np.pi]
HOME = [0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0]  # tool pointing down

# The chosen ground truth (models/README.md).
TIP_RADIUS = 0.01
TIP_AREA = np.pi * TIP_RADIUS**2
TIP_FROM_SENSOR_FRAME = 0.136
SENSOR_MASS, PROBE_MASS = 0.25, 0.12
ENVIRONMENTS = {
    # model file: (body, collision, E [Pa], relaxation time [s], k, b)
    "aluminium_plate": ("plate", "plate_collision", 3.0e6, 0.002, 9.42e3, 18.8),
    "balloon_box": ("balloon", "balloon_collision", 1.0e5, 0.066, 314.0, 20.7),
}
# Where "surface" sits on the top face: (x, y) off its centre [m], and how deep
# the tip may go with the law intact, kept clear of every edge [m]: H.
SURFACE_OFFSET = {"aluminium_plate": ((-0.08, -0.02), 0.1),
                  "balloon_box": ((-0.03, 0.0), 0.1)}
# The balloon: a compliant sphere (radius [m], E [Pa], relaxation time [s],
# Hunt-Crossley dissipation [s/m]), pressed at its top with a face this wide.
BALLOON = {"radius": 0.125, "E": 1.7e3, "tau": 0.066, "d": 2.0}
BALLOON_FACE_SIDE = 0.25
# The plate carries k H before the probe punches through: at least this much
# at every stiffness it can be given (diagrams/scenario.py's lower bound).
PLATE_MIN_CAPACITY = 300.0  # N
PLATE_MIN_STIFFNESS = 3000.0  # N/m


def dh_forward_kinematics(q, upto=6):
    """T_0i = prod_j Rz(theta_j) Tz(d_j) Tx(a_j) Rx(alpha_j), as a 4x4 matrix."""
    T = np.eye(4)
    for j in range(upto):
        ct, st = np.cos(q[j]), np.sin(q[j])
        ca, sa = np.cos(DH_ALPHA[j]), np.sin(DH_ALPHA[j])
        T = T @ np.array([[ct, -st * ca, st * sa, DH_A[j] * ct],
                          [st, ct * ca, -ct * sa, DH_A[j] * st],
                          [0.0, sa, ca, DH_D[j]],
                          [0.0, 0.0, 0.0, 1.0]])
    return T


def sap_config():
    return MultibodyPlantConfig(time_step=1e-3, contact_model="hydroelastic",
                                discrete_contact_approximation="sap")


def make_plant(*names):
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(sap_config(), builder)
    parser = offline_parser(plant)
    instances = [parser.AddModels(MODELS / f"{name}.sdf")[0] for name in names]
    return builder, plant, scene_graph, instances


@pytest.fixture(scope="module")
def ur10():
    builder, plant, scene_graph, (arm,) = make_plant("ur10")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    plant.Finalize()
    diagram = builder.Build()
    return plant, scene_graph, arm, diagram.CreateDefaultContext()


# --- every file -----------------------------------------------------------


@pytest.mark.parametrize("name, frames", [
    ("ur10", ["base_link", "flange"]),
    ("tool", ["sensor_frame", "tip"]),
    ("aluminium_plate", ["surface"]),
    ("balloon", ["surface"]),
    ("balloon_box", ["surface"]),
    ("tool_ball", ["sensor_frame", "tip", "ball_centre"]),
    ("compliant_cylinder", ["surface"]),
])
def test_each_model_parses_and_is_left_free(name, frames):
    _, plant, _, (instance,) = make_plant(name)
    plant.Finalize()
    assert plant.GetModelInstanceName(instance) == name
    for frame in frames:
        assert plant.HasFrameNamed(frame, instance)
    # Nothing is welded inside a file: each model's root body floats until the
    # user welds it.
    floating = [plant.get_body(b).name() for b in plant.GetBodyIndices(instance)
                if plant.get_body(b).is_floating_base_body()]
    assert len(floating) == 1


@pytest.mark.parametrize("name", ["ur10", "tool", "aluminium_plate", "balloon",
                                  "balloon_box", "tool_ball", "compliant_cylinder"])
def test_model_files_need_nothing_from_outside(name):
    text = (MODELS / f"{name}.sdf").read_text()
    for forbidden in ("package://", "model://", "http", "<include", "file://"):
        assert forbidden not in text
    # The one mesh (the tool's pressing face) is a file beside the model,
    # named relative to it.
    uris = re.findall(r"<uri>(.*?)</uri>", text)
    assert uris == (["tip_face.obj"] if name == "tool" else [])
    for uri in uris:
        assert (MODELS / uri).is_file()


@pytest.mark.parametrize("name", ["ur10", "tool", "aluminium_plate", "balloon",
                                  "balloon_box", "tool_ball", "compliant_cylinder"])
def test_every_link_has_a_primitive_visual_and_valid_inertia(name):
    _, plant, scene_graph, (instance,) = make_plant(name)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    context = plant.CreateDefaultContext()
    for index in plant.GetBodyIndices(instance):
        body = plant.get_body(index)
        visuals = inspector.GetGeometries(
            plant.GetBodyFrameIdOrThrow(index), Role.kIllustration)
        assert visuals, body.name()
        for geometry in visuals:
            assert isinstance(inspector.GetShape(geometry), (Box, Cylinder, Sphere))
        assert body.CalcSpatialInertiaInBodyFrame(context).IsPhysicallyValid()


# --- UR10 ----------------------------------------------------------------


def test_ur10_joints_and_limits(ur10):
    plant, _, arm, _ = ur10
    assert plant.num_positions(arm) == 6
    for j, name in enumerate(JOINTS):
        joint = plant.GetJointByName(name, arm)
        assert joint.type_name() == "revolute"
        assert joint.parent_body().name() == LINKS[j]
        assert joint.child_body().name() == LINKS[j + 1]
        np.testing.assert_allclose(joint.position_upper_limits(), [POSITION_LIMITS[j]])
        np.testing.assert_allclose(joint.position_lower_limits(), [-POSITION_LIMITS[j]])
        np.testing.assert_allclose(joint.velocity_upper_limits(), [VELOCITY_LIMITS[j]])
        np.testing.assert_allclose(joint.velocity_lower_limits(), [-VELOCITY_LIMITS[j]])
        actuator = plant.GetJointActuatorByName(name, arm)
        assert actuator.joint().name() == name
        assert actuator.effort_limit() == pytest.approx(EFFORT_LIMITS[j])


def test_ur10_link_masses(ur10):
    plant, _, arm, root_context = ur10
    context = plant.GetMyContextFromRoot(root_context)
    for name, mass in zip(LINKS, MASSES):
        assert plant.GetBodyByName(name, arm).default_mass() == pytest.approx(mass)
    assert plant.CalcTotalMass(context, [arm]) == pytest.approx(sum(MASSES))
    assert sum(MASSES) == pytest.approx(32.435)


def random_configurations(count=5, seed=20211):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-np.pi, np.pi, 6) for _ in range(count)]


@pytest.mark.parametrize("q", [np.zeros(6)] + random_configurations(),
                         ids=["zero"] + [f"random{i}" for i in range(5)])
def test_flange_matches_dh_forward_kinematics(ur10, q):
    plant, _, arm, root_context = ur10
    context = plant.GetMyMutableContextFromRoot(root_context.Clone())
    plant.SetPositions(context, arm, q)
    X_WF = plant.GetFrameByName("flange", arm).CalcPoseInWorld(context).GetAsMatrix4()
    T = dh_forward_kinematics(q)
    np.testing.assert_allclose(X_WF[:3, 3], T[:3, 3], rtol=0, atol=1e-9)
    np.testing.assert_allclose(X_WF[:3, :3], T[:3, :3], rtol=0, atol=1e-9)


def test_zero_configuration_is_the_stretched_dh_pose(ur10):
    # With every angle zero the UR10 lies stretched along -x with the flange
    # at (a2 + a3, -(d4 + d6), d1 - d5), pointing along -y.
    plant, _, arm, root_context = ur10
    context = plant.GetMyMutableContextFromRoot(root_context.Clone())
    plant.SetPositions(context, arm, np.zeros(6))
    X_WF = plant.GetFrameByName("flange", arm).CalcPoseInWorld(context)
    np.testing.assert_allclose(X_WF.translation(), [-1.1843, -0.256141, 0.0116], atol=1e-12)
    np.testing.assert_allclose(X_WF.rotation().col(2), [0, -1, 0], atol=1e-12)


@pytest.mark.parametrize("q", [np.zeros(6)] + random_configurations(2, seed=7),
                         ids=["zero", "random0", "random1"])
def test_centres_of_mass_sit_where_the_dh_frames_put_them(ur10, q):
    plant, _, arm, root_context = ur10
    context = plant.GetMyMutableContextFromRoot(root_context.Clone())
    plant.SetPositions(context, arm, q)
    for i, com in enumerate(COMS, start=1):
        body = plant.GetBodyByName(LINKS[i], arm)
        p_BBcm = body.CalcCenterOfMassInBodyFrame(context)
        p_WBcm = plant.EvalBodyPoseInWorld(context, body) @ p_BBcm
        expected = dh_forward_kinematics(q, upto=i) @ np.append(com, 1.0)
        np.testing.assert_allclose(p_WBcm, expected[:3], atol=1e-9)


def test_ur10_arm_has_no_collision_geometry(ur10):
    plant, scene_graph, arm, _ = ur10
    inspector = scene_graph.model_inspector()
    for index in plant.GetBodyIndices(arm):
        assert not inspector.GetGeometries(
            plant.GetBodyFrameIdOrThrow(index), Role.kProximity)


# --- tool ----------------------------------------------------------------


def only_proximity_geometry(plant, scene_graph, body):
    (geometry,) = scene_graph.model_inspector().GetGeometries(
        plant.GetBodyFrameIdOrThrow(body.index()), Role.kProximity)
    return geometry


def test_tool_frames_masses_and_tip_properties():
    _, plant, scene_graph, (tool,) = make_plant("tool")
    plant.Finalize()
    context = plant.CreateDefaultContext()
    assert plant.GetBodyByName("sensor", tool).default_mass() == pytest.approx(SENSOR_MASS)
    assert plant.GetBodyByName("probe", tool).default_mass() == pytest.approx(PROBE_MASS)
    assert plant.GetJointByName("probe_mount", tool).type_name() == "weld"

    sensor_frame = plant.GetFrameByName("sensor_frame", tool)
    tip = plant.GetFrameByName("tip", tool)
    X_ST = tip.CalcPose(context, sensor_frame)
    np.testing.assert_allclose(X_ST.translation(), [0, 0, TIP_FROM_SENSOR_FRAME], atol=1e-12)
    np.testing.assert_allclose(X_ST.rotation().matrix(), np.eye(3), atol=1e-12)

    # The only collision geometry is the tip's flat face: an open mesh of two
    # triangles centred on the tip frame, in its xy plane, normals along its z
    # (out of the tip), with the area of a 10 mm radius disc.
    probe = plant.GetBodyByName("probe", tool)
    inspector = scene_graph.model_inspector()
    geometry = only_proximity_geometry(plant, scene_graph, probe)
    face = inspector.GetShape(geometry)
    assert isinstance(face, Mesh)
    mesh = ReadObjToTriangleSurfaceMesh(face.source().path(), face.scale3())
    assert mesh.num_triangles() == 2
    assert mesh.total_area() == pytest.approx(TIP_AREA, rel=1e-9)
    X_TG = tip.GetFixedPoseInBodyFrame().inverse() @ inspector.GetPoseInFrame(geometry)
    vertices = np.array([X_TG @ mesh.vertex(i) for i in range(mesh.num_vertices())])
    np.testing.assert_allclose(vertices[:, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(vertices.mean(axis=0), [0, 0, 0], atol=1e-12)
    for i in range(mesh.num_triangles()):
        np.testing.assert_allclose(X_TG.rotation() @ mesh.face_normal(i), [0, 0, 1],
                                   atol=1e-12)

    props = inspector.GetProximityProperties(geometry)
    assert props.HasProperty("hydroelastic", "compliance_type")
    # Rigid hydroelastic geometry carries no modulus (rigidity itself is
    # confirmed by the contact surface test below).
    assert not props.HasProperty("hydroelastic", "hydroelastic_modulus")
    assert props.GetProperty("hydroelastic", "margin") == pytest.approx(1e-4)
    assert props.GetProperty("material", "relaxation_time") == 0.0
    friction = props.GetProperty("material", "coulomb_friction")
    assert friction.static_friction() <= 0.01
    assert friction.dynamic_friction() <= 0.01


def test_tool_weld_reaction_is_the_tool_weight():
    """The wrist sensor reading of an idle arm is the weight to be tared."""
    builder, plant, _, (arm, tool) = make_plant("ur10", "tool")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    weld = plant.WeldFrames(plant.GetFrameByName("flange", arm),
                            plant.GetFrameByName("sensor_frame", tool))
    plant.Finalize()
    simulator = Simulator(builder.Build())
    context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    plant.SetPositions(context, arm, HOME)
    for joint in plant.GetJointIndices(arm):
        plant.get_joint(joint).Lock(context)
    simulator.AdvanceTo(0.005)
    wrench = plant.get_reaction_forces_output_port().Eval(context)[int(weld.index())]
    # Force on the tool at sensor_frame, expressed in it; z points down at HOME.
    weight = (SENSOR_MASS + PROBE_MASS) * GRAVITY
    np.testing.assert_allclose(wrench.translational(), [0, 0, -weight], atol=1e-6)
    np.testing.assert_allclose(wrench.rotational(), [0, 0, 0], atol=1e-6)


# --- plate and balloon ---------------------------------------------------


@pytest.mark.parametrize("name", ENVIRONMENTS)
def test_environment_is_compliant_with_the_chosen_modulus(name):
    body_name, collision, modulus, tau, k_doc, b_doc = ENVIRONMENTS[name]
    _, plant, scene_graph, (instance,) = make_plant(name)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    body = plant.GetBodyByName(body_name, instance)
    geometry = only_proximity_geometry(plant, scene_graph, body)
    assert inspector.GetName(geometry) == f"{name}::{collision}"
    props = inspector.GetProximityProperties(geometry)
    assert props.GetProperty("hydroelastic", "hydroelastic_modulus") == modulus
    assert props.HasProperty("hydroelastic", "resolution_hint")
    assert props.GetProperty("material", "relaxation_time") == tau
    friction = props.GetProperty("material", "coulomb_friction")
    assert friction.static_friction() <= 0.01

    box = inspector.GetShape(geometry)
    assert isinstance(box, Box)
    H = min(box.size()) / 2
    k = modulus * TIP_AREA / H
    assert k == pytest.approx(k_doc, rel=2e-3)
    assert tau * k == pytest.approx(b_doc, rel=3e-3)

    # "surface" is the documented point of the box's top face (off its centre,
    # where Drake's box mesh has a vertex shared by many tetrahedra), z up,
    # with the tip's half-width plus its deepest press clear of every edge.
    X_BG = inspector.GetPoseInFrame(geometry)
    X_BS = plant.GetFrameByName("surface", instance).GetFixedPoseInBodyFrame()
    (x, y), depth = SURFACE_OFFSET[name]
    offset = np.array([x, y, box.size()[2] / 2])
    np.testing.assert_allclose(X_BS.translation(), X_BG @ offset, atol=1e-12)
    np.testing.assert_allclose(X_BS.rotation().matrix(), np.eye(3), atol=1e-12)
    half_width = np.sqrt(TIP_AREA) / 2
    assert np.all(np.abs(offset[:2]) + half_width + depth < box.size()[:2] / 2)


def test_balloon_is_a_compliant_sphere_pressed_at_its_top():
    """The balloon's one collision geometry is the documented compliant
    sphere, "surface" its top point, z up; under the 0.25 m face its law
    puts 0.5 N about a centimetre deep and 10 N within half its capacity."""
    rig = probe_rig("balloon", face_side=BALLOON_FACE_SIDE)
    plant, inspector = rig.plant, rig.scene_graph.model_inspector()
    body = plant.GetBodyByName("balloon", rig.environment)
    geometry = only_proximity_geometry(plant, rig.scene_graph, body)
    sphere = inspector.GetShape(geometry)
    assert isinstance(sphere, Sphere) and sphere.radius() == BALLOON["radius"]
    props = inspector.GetProximityProperties(geometry)
    assert props.GetProperty("hydroelastic", "hydroelastic_modulus") == BALLOON["E"]
    assert props.GetProperty("material", "relaxation_time") == BALLOON["tau"]
    assert props.GetProperty("material", "hunt_crossley_dissipation") == BALLOON["d"]
    X_BS = plant.GetFrameByName("surface", rig.environment).GetFixedPoseInBodyFrame()
    np.testing.assert_allclose(
        inspector.GetPoseInFrame(geometry).inverse() @ X_BS.translation(),
        [0, 0, BALLOON["radius"]], atol=1e-12)
    np.testing.assert_allclose(X_BS.rotation().matrix(), np.eye(3), atol=1e-12)
    truth = hydroelastic_truth(plant, rig.scene_graph, body,
                               plant.GetBodyByName("probe", rig.tool), "sap", 10.0)
    law = truth["law"]
    assert law.depth_at(0.5) == pytest.approx(0.010, abs=5e-4)
    assert law.depth_at(10.0) == pytest.approx(0.0506, abs=5e-4)
    assert 10.0 <= 0.5 * truth["capacity"]
    assert truth["capacity"] == pytest.approx(27.8, abs=0.05)
    assert truth["k"] == pytest.approx(197.4, abs=0.05)  # the secant at 10 N
    assert truth["tangent"] == pytest.approx(321.8, abs=0.05)
    assert truth["b"] == pytest.approx(21.2, abs=0.05)  # sap: tau F'(x_F)
    assert truth["tangent_surface_depth"] == pytest.approx(0.0196, abs=5e-5)
    # The face covers the contact patch (radius sqrt(2 R x - x^2)) at any depth.
    assert BALLOON_FACE_SIDE / 2 >= BALLOON["radius"]


def test_documented_truth_is_in_the_intended_ranges():
    # (The files are tied to these numbers by the test above.)
    k_plate = ENVIRONMENTS["aluminium_plate"][4]
    assert 5e3 <= k_plate <= 1e4  # where the 0.01 s loop settles (scripts/stiffness_range.py)
    _, _, _, _, k_balloon, b_balloon = ENVIRONMENTS["balloon_box"]
    assert 100 <= k_balloon <= 1000
    assert 0.03 * b_balloon == pytest.approx(0.621, rel=0.01)  # experiment 2's first force


def normal_force_from_pressure(surface):
    """Integral of the pressure over the contact surface: the elastic force
    with no damping (the force on geometry M, along the face normals)."""
    mesh, field = surface.poly_mesh_W(), surface.poly_e_MN()
    force = np.zeros(3)
    for face in range(mesh.num_faces()):
        centroid = mesh.element_centroid(face)
        force += field.EvaluateCartesian(face, centroid) * mesh.area(face) \
            * mesh.face_normal(face)
    return force


def test_arm_with_tool_presses_plate_statically():
    """UR10 + tool on its flange + plate placed under the tip with a known
    penetration: the one contact is tip-on-plate, the tip is the rigid side,
    and the pressure integrates to E A / H times the depth."""
    depth = 0.002
    builder, plant, scene_graph, (arm, tool, plate) = make_plant(
        "ur10", "tool", "aluminium_plate")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    plant.WeldFrames(plant.GetFrameByName("flange", arm),
                     plant.GetFrameByName("sensor_frame", tool))
    # Where the tip is at HOME, from DH alone: flange + 0.136 m along its z.
    T = dh_forward_kinematics(HOME)
    p_WTip = T[:3, 3] + TIP_FROM_SENSOR_FRAME * T[:3, 2]
    np.testing.assert_allclose(T[:3, 2], [0, 0, -1], atol=1e-12)
    X_PS = plant.GetFrameByName("surface", plate).GetFixedPoseInBodyFrame()
    X_WS = RigidTransform(p_WTip + [0, 0, depth])
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("plate", plate),
                     X_WS @ X_PS.inverse())
    plant.Finalize()
    diagram = builder.Build()
    root = diagram.CreateDefaultContext()
    context = plant.GetMyMutableContextFromRoot(root)
    plant.SetPositions(context, arm, HOME)
    np.testing.assert_allclose(
        plant.GetFrameByName("tip", tool).CalcPoseInWorld(context).translation(),
        p_WTip, atol=1e-9)

    query = scene_graph.get_query_output_port().Eval(scene_graph.GetMyContextFromRoot(root))
    surfaces = query.ComputeContactSurfaces(HydroelasticContactRepresentation.kPolygon)
    assert len(surfaces) == 1
    (surface,) = surfaces
    inspector = scene_graph.model_inspector()
    tip_id = only_proximity_geometry(plant, scene_graph, plant.GetBodyByName("probe", tool))
    plate_id = only_proximity_geometry(plant, scene_graph, plant.GetBodyByName("plate", plate))
    assert {surface.id_M(), surface.id_N()} == {tip_id, plate_id}
    # Rigid against compliant: only the compliant side has a pressure gradient.
    plate_is_M = surface.id_M() == plate_id
    assert surface.HasGradE_M() == plate_is_M
    assert surface.HasGradE_N() != plate_is_M
    force_on_M = normal_force_from_pressure(surface)
    force_on_tip = -force_on_M if plate_is_M else force_on_M
    E = ENVIRONMENTS["aluminium_plate"][2]
    H = min(inspector.GetShape(plate_id).size()) / 2
    expected = E * TIP_AREA / H * depth
    assert force_on_tip[2] == pytest.approx(expected, rel=0.1)
    # The face alone: the pressure integral is the law itself.
    assert force_on_tip[2] == pytest.approx(expected, rel=1e-6)
    np.testing.assert_allclose(force_on_tip[:2], [0, 0], atol=1e-6 * expected)


def press_free_probe(name, added_mass, t_end=1.5):
    """The tool alone, tip down, on a frictionless vertical guide above the
    environment's surface, pressed by gravity (plus an added mass) and let
    settle under SAP (campaigns.studies.calibration's rig). Returns time histories of
    depth, depth rate and the contact force on the tool, and the pressing
    weight."""
    rig = probe_rig(name, "sap", added_mass=added_mass)
    context = rig.plant.CreateDefaultContext()
    weight = rig.plant.CalcTotalMass(context, [rig.tool]) * GRAVITY
    _, depth, rate, force = run_rig(rig, t_end, initial_depth=0.0)
    return depth, rate, force, weight


@pytest.mark.parametrize("name, added_mass", [("aluminium_plate", 2.0), ("balloon_box", 0.0)])
def test_flat_tip_feels_kelvin_voigt_with_k_equal_EA_over_H(name, added_mass):
    _, _, E, tau, _, _ = ENVIRONMENTS[name]
    H = 0.1
    k = E * TIP_AREA / H
    depth, rate, force, weight = press_free_probe(name, added_mass)
    # Settled: the contact carries the weight, at the depth k predicts.
    assert abs(rate[-1]) < 1e-4
    assert force[-1] == pytest.approx(weight, rel=0.01)
    assert force[-1] == pytest.approx(k * depth[-1], rel=0.1)
    assert depth[-1] == pytest.approx(weight / k, rel=0.1)
    # Over the whole transient the force is linear Kelvin-Voigt with b = tau k
    # (SAP, the tip adding no relaxation time).
    touching = depth > 0
    A = np.column_stack([depth[touching], rate[touching]])
    k_fit, b_fit = np.linalg.lstsq(A, force[touching], rcond=None)[0]
    assert k_fit == pytest.approx(k, rel=0.05)
    assert b_fit == pytest.approx(tau * k, rel=0.1)


def test_plate_carries_300_newtons_at_every_settable_stiffness():
    """The plate pushes back at most k times the depth its law holds to
    (H = 100 mm): at the lowest stiffness the scenario accepts that is still
    300 N, and the scenario's bounds on the modulus and the stiffness are
    the same k."""
    _, plant, scene_graph, (tool, plate) = make_plant("tool", "aluminium_plate")
    plant.Finalize()
    law = press_law_of(plant, scene_graph, plant.GetBodyByName("plate", plate),
                       plant.GetBodyByName("probe", tool))
    assert law.size == pytest.approx(0.1) and law.depth == pytest.approx(law.size)
    assert law.A == pytest.approx(TIP_AREA, rel=1e-9)
    assert PLATE_MIN_STIFFNESS * law.depth >= PLATE_MIN_CAPACITY
    # The probe's 100 mm rod is as long as the deepest press: nothing but the
    # face reaches the plate before it punches through.
    assert law.depth <= 0.1 + 1e-12
    modulus_bound = PLATE_MIN_STIFFNESS * law.size / law.A
    for field, bound in (("stiffness", PLATE_MIN_STIFFNESS), ("modulus", modulus_bound)):
        load_scenario("ur10_aluminium_plate", f"{{environment: {{{field}: {bound * 1.0001}}}}}")
        with pytest.raises(ScenarioError, match=f"environment.{field}: .*300 N"):
            load_scenario("ur10_aluminium_plate", f"{{environment: {{{field}: {bound * 0.9999}}}}}")


def test_plate_holds_300_newtons_and_gives_way_past_its_capacity():
    """Pressed with 300 N (the guide's drive, with the tool's weight) the
    probe settles at F / k, inside the 100 mm layer; pressed with more than
    k H it goes through."""
    k, H = ENVIRONMENTS["aluminium_plate"][2] * TIP_AREA / 0.1, 0.1
    rig = probe_rig("aluminium_plate", "sap", drive=300.0)
    _, depth, rate, force = run_rig(rig, 1.0, initial_depth=0.0)
    assert abs(rate[-1]) < 1e-4
    assert force[-1] == pytest.approx(300.0, rel=1e-3)
    assert depth[-1] == pytest.approx(300.0 / k, rel=1e-3)
    assert depth.max() < H
    rig = probe_rig("aluminium_plate", "sap", drive=1.2 * k * H)
    _, depth, _, force = run_rig(rig, 0.3, initial_depth=0.0)
    assert depth[-1] > H and force[-1] == 0.0
