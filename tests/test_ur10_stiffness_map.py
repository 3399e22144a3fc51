"""The UR10's stiffness map: the tiled plate's law against SceneGraph's
hydroelastic contact surfaces (a rigid face pressed into compliant tiles),
the truth the station logs against the field at the face's position, the
`!PatchedPlate`'s bad values, and a shortened ur10_stiffness_map run in the
closed loop."""

import os

import numpy as np
import pytest
from pydrake.geometry import (AddCompliantHydroelasticProperties, AddRigidHydroelasticProperties,
                              Box, Mesh, ProximityProperties)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import DiagramBuilder

from diagrams.run import simulate
from diagrams.scenario import PLATE_TOP, ScenarioError, load_scenario
from models import model_file
from systems.tiled_plate_field import TiledPlateField

SIDE = np.sqrt(np.pi) * 0.01  # the tool's face
T, K0, RATIO, F_D = 0.02, 1e4, 3.0, 20.0
FIELD = TiledPlateField(stiffness=K0, layer_thickness=T, face_side=SIDE, press_force=F_D,
                        patch_centre=(0.05, 0.0), patch_size=(0.04, 0.04), patch_ratio=RATIO,
                        plate_centre=(0.03, 0.0), plate_size=(0.2, 0.2))


def pressed_force(field, s, depth):
    """SceneGraph's (MultibodyPlant's, continuous) hydroelastic force on a
    rigid face (the tool's tip_face.obj) a depth below the tiles' flush
    tops, its centre at the plate coordinates s."""
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=0.0, contact_model="hydroelastic_with_fallback",
        contact_surface_representation="polygon"), builder)
    plate = plant.AddRigidBody("plate", SpatialInertia.SolidBoxWithMass(1.0, 0.1, 0.1, 0.1))
    plant.WeldFrames(plant.world_frame(), plate.body_frame())
    for i, (x0, x1, y0, y1, ratio) in enumerate(field.tiles()):
        props = ProximityProperties()
        AddCompliantHydroelasticProperties(0.01, ratio * field.base_modulus, props)
        plant.RegisterCollisionGeometry(plate, RigidTransform(
            [(x0 + x1) / 2, (y0 + y1) / 2, -field.layer_thickness / 2]),
            Box(x1 - x0, y1 - y0, field.layer_thickness), f"tile_{i}", props)
    probe = plant.AddRigidBody("probe", SpatialInertia.SolidBoxWithMass(0.1, 0.01, 0.01, 0.01))
    props = ProximityProperties()
    AddRigidHydroelasticProperties(props)
    plant.RegisterCollisionGeometry(probe, RigidTransform(), Mesh(os.path.join(
        os.path.dirname(model_file("tool")), "tip_face.obj")), "face", props)
    plant.Finalize()
    diagram = builder.Build()
    context = plant.GetMyMutableContextFromRoot(diagram.CreateDefaultContext())
    plant.SetFreeBodyPose(context, probe, RigidTransform(RotationMatrix.MakeXRotation(np.pi),
                                                         [s[0], s[1], -depth]))
    results = plant.get_contact_results_output_port().Eval(context)
    return -sum(results.hydroelastic_contact_info(i).F_Ac_W().translational()[2]
                for i in range(results.num_hydroelastic_contacts()))


@pytest.mark.parametrize("s", [(-0.01, 0.0), (0.05, 0.0), (0.03, 0.0), (0.025, 0.004),
                               (0.07, 0.02), (0.04, -0.016)])
def test_the_tiles_law_is_scene_graphs_and_the_area_blend_away_from_a_seam(s):
    press = FIELD.press(np.array(s))
    depth = float(press["depth"][0])
    force = pressed_force(FIELD, s, depth)
    assert force / depth == pytest.approx(press["k"][0], rel=5e-3)
    clear = float(FIELD.boundary_distance([s])[0]) > SIDE / np.sqrt(2) + depth
    if clear:
        assert press["k"][0] == pytest.approx(FIELD.area_blend([s])[0], rel=1e-9)
    else:  # the groove: within the press depth of a seam the pressure falls to 0
        assert press["k"][0] < FIELD.area_blend([s])[0]


def test_the_face_spanning_the_seam_feels_the_blend_less_its_groove():
    # Half the face on the patch: the blend (1 + r) / 2 k0, less the groove,
    # about depth / side of it.
    press = FIELD.press(np.array([0.03, 0.0]))
    blend = FIELD.area_blend([[0.03, 0.0]])[0]
    assert blend == pytest.approx(0.5 * (1 + RATIO) * K0, rel=1e-3)
    groove = 1.0 - press["k"][0] / blend
    assert 0.3 * press["depth"][0] / SIDE < groove < 1.5 * press["depth"][0] / SIDE


@pytest.mark.parametrize("text, field", [
    ("{environment: {patch_size: [0.01, 0.04]}}", "environment.patch_size[0]"),
    ("{environment: {patch_centre: [0.32, 0.0]}}", "environment.patch_centre[0]"),
    ("{environment: {patch_centre: [0.0, -0.22]}}", "environment.patch_centre[1]"),
    ("{environment: {model: balloon}}", "environment.model"),
    ("{environment: {modulus: 1.0e6}}", "environment.stiffness"),
    ("{environment: {stiffness: 100.0}}", "environment.stiffness"),
    ("{environment: {layer_thickness: 0.5}}", "environment.layer_thickness"),
])
def test_bad_patched_plate_values_name_their_field(text, field):
    with pytest.raises(ScenarioError) as e:
        load_scenario("ur10_stiffness_map", text)
    assert str(e.value).startswith(field) and "\n" not in str(e.value)


def test_the_plate_top_is_the_model_files():
    text = open(model_file("aluminium_plate")).read()
    assert "<size>0.5 0.5 0.2</size>" in text and "-0.08 -0.02 0.52" in text
    assert np.allclose(PLATE_TOP, ((-0.25 + 0.08, 0.25 + 0.08), (-0.25 + 0.02, 0.25 + 0.02)))


@pytest.fixture(scope="module")
def short_run():
    """ur10_stiffness_map shortened to its first line, over the patch."""
    scenario = load_scenario("ur10_stiffness_map", "{simulation_duration: 8.0, task: {lines: 1,"
                             " hold_time: 1.0}}")
    closed, logs, wall = simulate(scenario)
    return scenario, closed, logs


def test_the_logged_truth_is_the_field_at_the_face(short_run):
    scenario, closed, logs = short_run
    field = closed.station.stiffness_field
    rows = np.linspace(0, len(logs["time"]) - 1, 25).astype(int)
    k, b = field.at(logs["surface_position_2d"][rows].T)
    assert np.allclose(logs["stiffness_truth"][rows, 0], k, rtol=1e-12)
    assert np.allclose(logs["damping_truth"][rows, 0], b, rtol=1e-12)
    # The face's centre is the tip's: its plate coordinates from the measured state.
    p = logs["state"][rows, :3]
    s = (p - closed.station.plane_point) @ closed.station.plane_axes[:, :2]
    assert np.allclose(s, logs["surface_position_2d"][rows], atol=1e-3)


def test_a_short_raster_finds_the_patch(short_run):
    from diagrams.results import stiffness_map_measures
    scenario, closed, logs = short_run
    m = stiffness_map_measures(closed.task, closed.station, logs)
    assert m["k_ratio"] > 2.0
    assert m["lines"][0]["true_crossings_m"] and all(
        e is not None and e < 0.01 for e in m["lines"][0]["errors_m"])
