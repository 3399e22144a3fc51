"""The UR10's ball probe across a compliant cylinder (ur10_curved_surface):
the new fields' checks, the ball's force law against Drake's pressure field,
the cylinder's true normal, the estimator's forgetting, and a run meeting the
normal-force target over the slide while the normal under the probe turns
(the results' additions)."""

import json
import math

import numpy as np
import pytest

from diagrams.hydroelastic_law import BallPressLaw
from diagrams.run import run
from diagrams.scenario import ScenarioError, load_scenario
from systems.cylinder_normal import cylinder_normal
from systems.plane_impedance_estimator import PlaneImpedanceEstimator

NAME = "ur10_curved_surface"


@pytest.mark.parametrize("scenario, text, field", [
    (NAME, "{station: {probe_tip: cone}}", "station.probe_tip"),
    (NAME, "{estimator: {forgetting_time: 0.05}}", "estimator.forgetting_time"),  # < 10 periods
    (NAME, "{estimator: {forgetting_time: -1.0}}", "estimator.forgetting_time"),
    (NAME, "{station: {probe_tip: flat}}", "station.probe_tip"),  # a flat face on the cylinder
    (NAME, "{station: {probe_face_side: 0.05}}", "station.probe_face_side"),
    (NAME, "{environment: {model: balloon}}", "station.probe_tip"),
    (NAME, "{environment: {rpy_deg: [0.0, -31.0, 0.0]}}", "environment.rpy_deg"),
    ("ur10_aluminium_plate", "{estimator: {forgetting_time: 0.5}}", "estimator.forgetting_time"),
])
def test_the_curved_surface_fields_are_checked_and_named(scenario, text, field):
    with pytest.raises(ScenarioError) as info:
        load_scenario(scenario, text)
    message = str(info.value)
    assert message.startswith(field), message
    assert "\n" not in message


def test_the_ball_probe_is_valid_on_the_plate_and_the_defaults_keep_the_flat_probe():
    s = load_scenario("ur10_tilted_plate")
    assert s.station.probe_tip == "flat" and s.estimator.forgetting_time == 0.0
    load_scenario("ur10_tilted_plate", "{station: {probe_tip: ball}}")


def test_the_ball_law_on_a_flat_surface_is_the_caps_volume_and_the_cylinders_is_less():
    E, H, r = 5e5, 0.3, 0.1
    flat = BallPressLaw("ball_on_box", E, H, r, math.inf, r)
    # The cylinder's integral with a radius far larger than the ball's is the flat law.
    wide = BallPressLaw("ball_on_cylinder", E, H, r, 1e6, r)
    cylinder = BallPressLaw("ball_on_cylinder", E, H, r, 0.3, r)
    for x in (0.002, 0.01, 0.02):
        assert flat.force(x) == pytest.approx(E / H * math.pi * x * x * (r - x / 3))
        assert wide.force(x) == pytest.approx(flat.force(x), rel=1e-4)
        assert wide.stiffness(x) == pytest.approx(flat.stiffness(x), rel=1e-4)
        assert cylinder.force(x) < flat.force(x)
        # F' is the derivative of F.
        h = 1e-6
        assert cylinder.stiffness(x) == pytest.approx(
            (cylinder.force(x + h) - cylinder.force(x - h)) / (2 * h), rel=1e-3)


def test_drake_meets_the_ball_in_point_contact_along_the_cylinders_normal():
    """The models' ball and cylinder (no contact solver): the cylinder has no
    hydroelastic representation, so Drake meets the ball in point contact
    (no contact patch, whose inclined facets' friction would resist a motion
    along the normal), its penetration the ball's depth along the cylinder's
    radius through the ball's centre, wherever on the cylinder; the truth's
    law is the two point stiffnesses in series."""
    from pydrake.geometry import HydroelasticContactRepresentation
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
    from pydrake.systems.framework import DiagramBuilder

    from diagrams.ur10_station import press_law_of
    from models import model_file, offline_parser
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=1e-3, contact_model="hydroelastic_with_fallback"), builder)
    parser = offline_parser(plant)
    tool = parser.AddModels(model_file("tool_ball"))[0]
    drum = parser.AddModels(model_file("compliant_cylinder"))[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("cylinder", drum))
    probe = plant.GetBodyByName("probe", tool)
    plant.Finalize()
    law = press_law_of(plant, scene_graph, plant.GetBodyByName("cylinder", drum), probe)
    assert law.shape == "point" and law.k == pytest.approx(5e3 * 1e8 / (5e3 + 1e8))
    assert law.force(0.01) == pytest.approx(law.k * 0.01) and law.depth == 0.1
    diagram = builder.Build()
    context = plant.GetMyMutableContextFromRoot(diagram.CreateDefaultContext())
    p_PC = plant.GetFrameByName("ball_centre", tool).GetFixedPoseInBodyFrame().translation()
    x = law.depth_at(50.0)
    assert x == pytest.approx(50.0 / law.k)
    for angle in (0.0, 3.0, 10.0, 20.0):
        n = np.array([math.sin(math.radians(angle)), 0.0, math.cos(math.radians(angle))])
        centre = (0.3 + 0.1 - x) * n
        # The tool floats by its sensor body; the probe is 30 mm along its axis.
        plant.SetFreeBodyPose(context, plant.GetBodyByName("sensor", tool),
                              RigidTransform(centre - p_PC - [0.0, 0.0, 0.03]))
        query = plant.get_geometry_query_input_port().Eval(context)
        surfaces, (pair,) = query.ComputeContactSurfacesWithFallback(
            HydroelasticContactRepresentation.kPolygon)
        assert not surfaces
        assert pair.depth == pytest.approx(x, abs=1e-9), angle
        assert math.degrees(math.acos(min(1.0, abs(pair.nhat_BA_W @ n)))) < 1e-6, angle


def test_the_cylinders_normal_is_its_radius_through_the_point():
    n = cylinder_normal([0.3, 5.0, 0.4], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    assert n == pytest.approx([0.6, 0.0, 0.8])


def test_forgetting_bounds_the_estimators_weights_and_none_is_the_default():
    assert PlaneImpedanceEstimator(period=0.01, z0=[1000.0, 0.0]).forgetting == 1.0
    estimator = PlaneImpedanceEstimator(period=0.01, z0=[1000.0, 0.0], forgetting_time=0.2)
    assert estimator.forgetting == pytest.approx(math.exp(-0.05))
    with pytest.raises(ValueError):
        PlaneImpedanceEstimator(period=0.01, z0=[1000.0, 0.0], forgetting_time=-1.0)


@pytest.fixture(scope="module")
def curved_run(tmp_path_factory):
    """ur10_curved_surface: the press, the slide, at rest again."""
    out = tmp_path_factory.mktemp(NAME)
    s = load_scenario(NAME)
    summary = run(s, NAME, out_dir=out, progress=None)
    return s, summary, json.loads((out / "summary.json").read_text()), \
        dict(np.load(out / "log.npz"))


def test_the_normal_force_stays_within_10_percent_over_the_whole_slide(curved_run):
    s, summary, _, logs = curved_run
    m = summary["tilted_plane"]
    assert logs["protective_stop"][0] == 0.0
    assert m["normal_turn_deg"] > 10.0  # the normal under the probe turns
    start, end = summary["tilted_plane"]["slide_time_s"]
    assert end - start == pytest.approx(s.task.slide_distance / s.task.slide_speed)
    sliding = (logs["time"] >= start) & (logs["time"] <= end)
    assert sliding.sum() > 400
    fn = np.sum(logs["contact_force_world"] * logs["contact_normal_world"], axis=1)
    assert np.max(np.abs(fn[sliding] / 50.0 - 1.0)) < 0.10
    first = np.flatnonzero(fn > 0)[0]
    assert np.all(fn[first:] > 0) and m["contact_losses"] == 0  # no contact loss
    # The estimate tracks the turning normal over the slide.
    assert m["slide_normal_error_max_deg"] < 3.0
    assert m["slide_normal_error_mean_deg"] < 2.0
    assert m["slid_m"] == pytest.approx(0.10, abs=5e-3)


def test_the_results_carry_the_turning_normal(curved_run):
    s, summary, written, logs = curved_run
    samples = len(logs["time"])
    for key in ("contact_force_world", "contact_normal_world", "surface_normal_world",
                "surface_normal", "surface_normal_std", "has_surface_normal"):
        assert logs[key].shape[0] == samples, key
    normals = logs["contact_normal_world"]
    assert np.linalg.norm(normals, axis=1) == pytest.approx(np.ones(samples))
    # The truth's normal is the one under the probe at the run's end.
    assert written["truth"]["normal"] == pytest.approx(normals[-1].tolist())
    assert np.linalg.norm(written["estimate"]["normal"]) == pytest.approx(1.0)
    assert written["truth"]["law"]["shape"] == "point"
    assert written["truth"]["k"][0] == pytest.approx(
        50.0 / written["truth"]["law"]["press_depth"])
    # Before the slide the probe sits 7.5 deg before the top; after it, past the top.
    start, end = written["tilted_plane"]["slide_time_s"]
    tilt = np.degrees(np.arctan2(normals[:, 0], normals[:, 2]))
    assert tilt[np.searchsorted(logs["time"], start)] < -5.0
    assert tilt[-1] > 5.0


def test_at_rest_after_the_slide_the_force_holds_still_and_the_run_settles(curved_run):
    """No friction along the normal at rest (one contact point): the force
    loop does not hunt, and the verdict, judged over the last second, is
    settled; the point law's k is estimated within 5 %."""
    s, summary, _, logs = curved_run
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    rest = logs["time"] >= summary["tilted_plane"]["slide_time_s"][1] + 0.2
    assert rest.sum() >= 30
    fn = np.sum(logs["contact_force_world"] * logs["contact_normal_world"], axis=1)
    assert np.ptp(fn[rest]) < 2.0  # the sensor's noise; the facets' friction hunted 7 N
    assert summary["estimate"]["k"][0] == pytest.approx(summary["truth"]["k"][0], rel=0.05)


@pytest.mark.parametrize("text, field", [
    ("{environment: {modulus: 1.0e6}}", "environment.modulus"),
    ("{environment: {stiffness: 5000.0}}", "environment.stiffness"),
])
def test_the_point_contact_cylinder_has_no_modulus_to_set(text, field):
    from diagrams.ur10_station import ModelFileError, Ur10Station
    with pytest.raises(ModelFileError) as info:
        Ur10Station(load_scenario(NAME, text))
    assert str(info.value).startswith(field + ": must be 0"), str(info.value)
