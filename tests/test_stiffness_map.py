"""The stiffness map: the field's law and its truth through the plant's
ports, the raster reference and its force modulation, the held plane's fit
and its change test on scripted samples, the map's measures on a synthetic
map, the schema's new fields, and a raster over a 3x patch in the closed
loop against the issue's targets."""

import math

import numpy as np
import pytest
from pydrake.symbolic import Evaluate, Variable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from diagrams.results import crossings, raster_legs, two_levels
from diagrams.scenario import (PatchedPlane, RasterScan, ScenarioError, load_scenario,
                               overridden)
from systems.plane_hybrid_controller import SurfaceSlideReference, raster_path
from systems.plane_impedance_estimator import PlaneImpedanceEstimator
from systems.stiffness_field import StiffnessField
from systems.tilted_plane_plant import TiltedPlanePlant, plane_rotation
from tests.estimator_harness import EstimatorHarness

K, B = 1e4, 10.0
PATCH = StiffnessField(K, B, patch_centre=(0.004, 0.003), patch_size=(0.03, 0.024),
                       patch_ratio=3.0, patch_damping_ratio=3.0)


# -- the field ----------------------------------------------------------------

def test_the_field_is_the_base_outside_the_patch_and_ratio_times_it_inside():
    k, b = PATCH.at(np.array([[0.004, 0.019, 0.0195, -0.012], [0.003, 0.015, 0.0, 0.0]]))
    assert k.tolist() == [3 * K, 3 * K, K, K]  # the rectangle is closed: its edge is inside
    assert b.tolist() == [3 * B, 3 * B, B, B]
    assert PATCH.boundary_distance([[0.004, 0.003]])[0] == pytest.approx(0.012)
    assert PATCH.boundary_distance([[0.022, 0.018]])[0] == pytest.approx(math.hypot(3e-3, 3e-3))


def test_the_bump_peaks_at_its_ratio_and_falls_as_a_gaussian():
    bump = StiffnessField(K, B, bump_centre=(0.01, 0.0), bump_width=0.005, bump_ratio=2.0)
    k, _ = bump.at(np.array([[0.01, 0.015], [0.0, 0.0]]))
    assert k[0] == pytest.approx(2 * K)
    assert k[1] == pytest.approx(K * (1 + math.exp(-0.5)))
    assert bump.is_uniform is False and bump.has_patch is False


def test_the_symbolic_field_is_the_numeric_one():
    x, y = Variable("x"), Variable("y")
    field = StiffnessField(K, B, patch_centre=(0.0, 0.0), patch_size=(0.02, 0.01),
                           patch_ratio=10.0, bump_centre=(0.005, 0.0), bump_width=0.004,
                           bump_ratio=1.5)
    k, b = field.at([x, y])
    for point in ([0.0, 0.0], [0.009, 0.004], [0.012, 0.0], [-0.02, 0.03]):
        env = {x: point[0], y: point[1]}
        numeric = field.at(np.array(point))
        assert Evaluate([k], env)[0, 0] == pytest.approx(float(numeric[0]), rel=1e-12)
        assert Evaluate([b], env)[0, 0] == pytest.approx(float(numeric[1]), rel=1e-12)


def test_bad_field_parameters_are_refused():
    with pytest.raises(ValueError):
        StiffnessField(K, B, patch_ratio=0.0)
    with pytest.raises(ValueError):
        StiffnessField(-1.0, B)


# -- the plant ----------------------------------------------------------------

def pressed(field, rpy, point, duration=0.6):
    """The plant pressed along its normal with 10 N from `point` (world) to
    rest (critically damped); its state and truth outputs at the end."""
    R = plane_rotation(*rpy)
    n = R[:, 2]
    builder = DiagramBuilder()
    plant = builder.AddSystem(TiltedPlanePlant(n, [0.0, 0.0, 0.0], K, B, 0.3, 1e-4, 1.0,
                                               point, [0.0, 0.0, 0.0], 2e-4, field=field,
                                               axes=R))
    source = builder.AddSystem(ConstantVectorSource(-10.0 * n))
    builder.Connect(source.get_output_port(), plant.GetInputPort("control_force"))
    simulator = Simulator(builder.Build())
    plant.initialize_context(plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()))
    simulator.AdvanceTo(duration)
    context = plant.GetMyContextFromRoot(simulator.get_context())
    return n, R, {name: plant.GetOutputPort(name).Eval(context).copy() for name in (
        "state", "contact_force", "stiffness_truth", "damping_truth", "surface_position_2d")}


@pytest.mark.parametrize("inside", [True, False])
def test_the_plant_presses_with_k_at_the_contact_point_and_logs_it(inside):
    # Critically damped on the stiffer k (b = 2 sqrt(3 k M)): at rest in 0.6 s.
    field = StiffnessField(K, 350.0, patch_centre=(0.004, 0.003), patch_size=(0.03, 0.024),
                           patch_ratio=3.0, patch_damping_ratio=1.0)
    rpy = (5.0, 10.0, 20.0)
    R = plane_rotation(*rpy)
    s = np.array([0.004, 0.003]) if inside else np.array([-0.02, 0.0])
    n, R, out = pressed(field, rpy, R[:, :2] @ s)
    k = K * (3.0 if inside else 1.0)
    assert -n @ out["state"][:3] == pytest.approx(10.0 / k, rel=1e-5)  # d = F / k(s)
    assert out["stiffness_truth"][0] == k and out["damping_truth"][0] == 350.0
    assert np.allclose(out["surface_position_2d"], s, atol=1e-9)


def test_a_bump_steps_by_the_trapezoid_to_the_same_rest():
    field = StiffnessField(K, 250.0, bump_centre=(0.0, 0.0), bump_width=0.01, bump_ratio=1.5)
    n, _, out = pressed(field, (0.0, 0.0, 0.0), [0.0, 0.0, 0.0])
    assert -n @ out["state"][:3] == pytest.approx(10.0 / (1.5 * K), rel=1e-5)
    assert out["stiffness_truth"][0] == pytest.approx(1.5 * K)


# -- the raster reference -----------------------------------------------------

def test_the_raster_path_goes_forth_and_back_stepping_by_the_spacing():
    assert raster_path(0.06, 3, 0.01) == [(0.0, 0.0), (0.06, 0.0), (0.06, 0.01), (0.0, 0.01),
                                          (0.0, 0.02), (0.06, 0.02)]


def reference(**kw):
    r = SurfaceSlideReference(start=[0.0, 0.0, 0.01], approach_velocity=[0.0, 0.0, -0.01],
                              settle_time=0.5, slide_direction=[1.0, 0.0, 0.0],
                              slide_distance=0.0, slide_speed=0.01, period=1e-3,
                              path=raster_path(0.02, 2, 0.01), desired_force=[0.0, 0.0, 10.0],
                              **kw)
    context = r.CreateDefaultContext()
    r.GetInputPort("surface_normal").FixValue(context, [0.0, 0.0, 1.0])
    r.GetInputPort("measured_state").FixValue(context, [0.001, 0.002, 0.0, 0, 0, 0])
    r.GetInputPort("contact").FixValue(context, [1.0])
    context.SetTime(0.1)
    context.SetDiscreteState(r.EvalUniquePeriodicDiscreteUpdate(context))  # contact at 0.1 s
    return r, context


def test_the_reference_follows_the_raster_in_the_estimated_plane():
    r, context = reference()
    assert r.slide_distance == pytest.approx(0.05)  # two lines of 20 mm and a 10 mm step
    anchor = np.array([0.001, 0.002, 0.0])
    for t, where, velocity in ((0.5, [0, 0], [0, 0]), (1.6, [0.01, 0], [0.01, 0]),
                               (3.1, [0.02, 0.005], [0, 0.01]),
                               (4.1, [0.015, 0.01], [-0.01, 0]), (9.0, [0, 0.01], [0, 0])):
        context.SetTime(t)
        state = r.GetOutputPort("desired_state").Eval(context)
        assert np.allclose(state[:3], anchor + [*where, 0.0], atol=1e-12), t
        assert np.allclose(state[3:6], [*velocity, 0.0], atol=1e-12), t
        assert r.GetOutputPort("path_progress").Eval(context)[0] == pytest.approx(
            min(max(0.01 * (t - 0.6), 0.0), 0.05))


def test_the_force_is_modulated_over_whole_periods_covering_the_raster():
    r, context = reference(force_amplitude=2.0, force_frequency=3.1)
    assert r.modulation_time == pytest.approx(16 / 3.1)  # 5 s of raster: 15.5 periods
    for t, force in ((0.55, 10.0), (0.6 + 0.25 / 3.1, 12.0), (0.6 + 0.75 / 3.1, 8.0),
                     (5.7, 10.0 + 2.0 * math.sin(2 * math.pi * 3.1 * 5.1)), (5.8, 10.0)):
        context.SetTime(t)
        assert r.GetOutputPort("desired_force").Eval(context)[2] == pytest.approx(force), t


# -- the held plane's fit -----------------------------------------------------

def held_estimator(**kw):
    """The plane estimator with a held plane on the plane z = 0, after a
    press of 200 samples (its impact: the depth ringing to 1 mm) and a slide
    of 3 mm along x at k = K, mu 0.3, that accepts the normal."""
    h = EstimatorHarness(PlaneImpedanceEstimator, hold_plane=True, force_noise_std=0.01,
                         max_normal_std=math.radians(1.0), **kw)
    x = 0.0
    for i in range(200):  # the press: d = D (1 - exp(-t / tau) cos(w t))
        t, tau, w = 1e-3 * i, 0.03, 100.0
        d = 1e-3 * (1.0 - math.exp(-t / tau) * math.cos(w * t))
        v = 1e-3 * math.exp(-t / tau) * (math.cos(w * t) / tau + w * math.sin(w * t))
        h.step([0.0, 0.0, -(K * d + B * v)], [0.0, 0.0, -d], [0.0, 0.0, -v])
    for i in range(300):  # the slide, 10 mm/s
        x += 1e-5
        h.step([3.0, 0.0, -10.0], [x, 0.0, -1e-3], [0.01, 0.0, 0.0])
    assert h.out("has_held_plane")[0] == 1.0
    assert h.out("stiffness")[0] == pytest.approx(K, rel=1e-3)
    return h, x


def slide_over_a_step(h, x, samples=400, ratio=3.0):
    """Slide on at 10 mm/s over k = ratio K at the force's 10 N (its depth
    10 / (ratio K)); the k estimate per sample."""
    out = []
    for i in range(samples):
        x += 1e-5
        k = ratio * K
        h.step([3.0, 0.0, -10.0], [x, 0.0, -10.0 / k], [0.01, 0.0, 0.0])
        out.append(h.out("stiffness")[0])
    return np.array(out)


def test_with_forgetting_the_held_fit_follows_a_step_in_k():
    h, x = held_estimator(forgetting_time=0.02)
    k = slide_over_a_step(h, x)
    assert k[-1] == pytest.approx(3 * K, rel=1e-3)
    halfway = int(np.argmax(k > 2 * K))
    # A least-squares k weighs the softer, deeper samples more: halfway when
    # nine tenths of the weight is new, about 2.3 tau after the step.
    assert 20 < halfway < 80


def restart_count(h):
    """The estimator's restarts counter (BfgsCounters' restarts)."""
    return int(h.context.get_discrete_state(4).value()[7])


def test_the_change_test_restarts_the_held_fit_at_a_step_in_k():
    h, x = held_estimator(change_test=True)
    restarts = restart_count(h)
    k = slide_over_a_step(h, x)
    assert restart_count(h) == restarts + 1
    assert k[-1] == pytest.approx(3 * K, rel=1e-3)
    assert int(np.argmax(k > 2 * K)) < 15  # within a test's 10 samples, and the gate
    # The mean position of the samples since the restart, ten or so into the step.
    assert h.out("estimate_position")[0] == pytest.approx(x + 0.5 * (11 + k.size) * 1e-5,
                                                          abs=2e-5)


def test_the_change_test_needs_a_held_plane():
    with pytest.raises(ValueError):
        PlaneImpedanceEstimator(period=1e-3, z0=[1000.0, 0.0], change_test=True)


# -- the map's measures -------------------------------------------------------

def test_two_levels_and_the_crossings_locate_a_step():
    k = np.r_[np.full(50, 1e4), np.full(30, 3e4), np.full(20, 1e4)]
    lo, hi = two_levels(k + np.random.default_rng(0).normal(0.0, 100.0, k.size))
    assert lo == pytest.approx(1e4, rel=0.01) and hi == pytest.approx(3e4, rel=0.01)
    a = np.arange(k.size) * 1e-3
    assert crossings(a, k, 2e4) == [(pytest.approx(0.0495), 1), (pytest.approx(0.0795), -1)]


def test_raster_legs_tell_lines_from_steps():
    leg, into = raster_legs(raster_path(0.02, 2, 0.01), [0.0, 0.005, 0.025, 0.045, 0.05])
    assert leg.tolist() == [-1, 0, 1, 2, -1]
    assert into == pytest.approx([0.0, 0.005, 0.005, 0.015, 0.0])


# -- the schema ---------------------------------------------------------------

RASTER = "{simulation_duration: 40, environment: !PatchedPlane {}, task: !RasterScan {}}"


@pytest.mark.parametrize("text, field", [
    ("{environment: {patch_ratio: 0}}", "environment.patch_ratio"),
    ("{environment: {patch_size: [0.01]}}", "environment.patch_size"),
    ("{environment: {patch_centre: [0, .nan]}}", "environment.patch_centre[1]"),
    ("{environment: {bump_width: -1}}", "environment.bump_width"),
    ("{environment: {patch_damping_ratio: 1000}}", "environment.patch_damping_ratio"),
    ("{task: {lines: 0}}", "task.lines"),
    ("{task: {lines: 2.5}}", "task.lines"),
    ("{task: {hold_time: 0.5}}", "task.hold_time"),
    ("{task: {line_spacing: -0.01}}", "task.line_spacing"),
    ("{task: {force_frequency: 0}}", "task.force_frequency"),
    ("{task: {force_amplitude: 9.5}}", "task.force_amplitude: must be below"),
    ("{task: {flat_surface: 1}}", "task.flat_surface"),
    ("{task: {flat_surface: false}, estimator: {change_test: true}}",
     "estimator.change_test: needs task.flat_surface"),
    ("{estimator: {change_samples: 0}}", "estimator.change_samples"),
    ("{environment: {pitch: 40}}", "environment.pitch"),
])
def test_a_bad_stiffness_map_field_is_one_line_naming_it(text, field):
    base = load_scenario("point_mass_tilted_plane", RASTER)
    with pytest.raises(ScenarioError) as info:
        overridden(base, text)
    assert str(info.value).startswith(field) and "\n" not in str(info.value)


def test_an_untagged_override_keeps_the_patched_plane_and_the_raster():
    s = overridden(load_scenario("point_mass_tilted_plane", RASTER),
                   "{environment: {patch_ratio: 10}, task: {lines: 3}}")
    assert isinstance(s.environment, PatchedPlane) and s.environment.patch_ratio == 10
    assert isinstance(s.task, RasterScan) and s.task.lines == 3
    assert s.task.path_length == pytest.approx(3 * s.task.slide_distance + 2 * 0.01)


def test_a_patched_plate_takes_a_raster_only():
    with pytest.raises(ScenarioError) as info:
        load_scenario("ur10_stiffness_map", "{task: !Press {approach: !Straight {}}, "
                      "estimator: !BfgsCumulative {}}")
    assert str(info.value).startswith("task: must be !RasterScan on a !PatchedPlate")


# -- the closed loop ----------------------------------------------------------

# The named scenario on a shorter raster (three lines of 50 mm) over a 3x
# patch 20 x 20 mm whose edges lie on neither a line nor between two.
SHORT_MAP = ("{simulation_duration: 20.0, task: {lines: 3, slide_distance: 0.05}, "
             "environment: {patch_centre: [0.0, -0.006], patch_size: [0.02, 0.02]}}")


@pytest.fixture(scope="module")
def short_map(tmp_path_factory):
    from diagrams.run import run
    out = tmp_path_factory.mktemp("short_map")
    summary = run(load_scenario("point_mass_stiffness_map", SHORT_MAP), "short_map",
                  out_dir=out, progress=None)
    return summary, dict(np.load(out / "log.npz")), out


def test_the_map_locates_a_3x_patch_within_the_targets(short_map):
    summary, _, _ = short_map
    m = summary["stiffness_map"]
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert m["located"] and m["k_ratio"] == pytest.approx(3.0, rel=0.1)
    # Both lines that cross the patch, each boundary within 5 mm (the issue's
    # target; measured well under a millimetre).
    crossed = [line for line in m["lines"] if line["true_crossings_m"]]
    assert len(crossed) == 2 and all(len(line["errors_m"]) == 2 for line in crossed)
    assert m["patch_boundary_error_max_m"] <= 5e-3
    assert m["patch_centre_error_m"] <= 3e-3
    assert m["area_m2"] == pytest.approx(m["true_area_m2"], rel=0.1)
    assert m["k_within_tolerance"] >= 0.8 and m["std_coverage"] >= 0.9
    assert m["scan_speed_m_s"] >= 0.0099


def test_the_scan_holds_the_force_and_never_loses_contact(short_map):
    summary, _, _ = short_map
    force = summary["stiffness_map"]["force"]
    assert abs(force["mean_error"]) <= 0.05 and force["within_band"]
    assert summary["contact_losses"] == [0] and summary["protective_stop"] is None
    assert summary["force_overshoot"][0] <= summary["tolerances"]["max_overshoot"]


def test_the_log_carries_the_truth_under_the_probe_and_the_map_is_drawn(short_map):
    summary, logs, out = short_map
    truth = summary["stiffness_map"]["truth"]
    field = StiffnessField(**{k: tuple(v) if isinstance(v, list) else v
                              for k, v in truth.items()})
    k, b = field.at(logs["surface_position_2d"].T)
    # The plant's outputs are the field at the probe (up to the rectangle's
    # edge, where the symbolic and numeric test may round apart).
    away = field.boundary_distance(logs["surface_position_2d"]) > 1e-9
    assert np.array_equal(logs["stiffness_truth"][away, 0], k[away])
    assert np.array_equal(logs["damping_truth"][away, 0], b[away])
    assert (out / "stiffness_map.png").is_file() and "stiffness_map.png" in summary["figures"]


def test_the_verdict_judges_the_held_press_and_the_overshoot_off_the_lines(short_map):
    from diagrams.results import judge
    summary, logs, out = short_map
    on_lines = (logs["path_progress"][:, 0] > 0.0) & (logs["task_holding"][:, 0] < 0.5)
    # Entering the patch at the base's depth the force steps towards 3 F_d:
    # not an overshoot of the loop's, and not judged as one.
    assert logs["task_force"][on_lines, 0].max() > 2.0 * summary["force_desired"][0]
    assert summary["force_overshoot"][0] < 0.1
    # A run whose last second is not the held press is not settled.
    scenario = load_scenario(str(out / "scenario.yaml"))
    cut = {key: value for key, value in logs.items()}
    cut["task_holding"] = np.where(logs["time"][:, None] > logs["time"][-1] - 0.5, 0.0,
                                   logs["task_holding"])
    detection = int(np.flatnonzero(np.linalg.norm(logs["measured_force"], axis=1) > 0)[0])
    verdict, reason = judge(scenario, cut, ["n"], detection, [0])
    assert verdict == "not_settled" and "held press" in reason


def test_a_raster_without_an_estimate_while_it_scanned_is_no_map(short_map):
    """The held press may settle on the prior's k, but a raster is a map:
    without an estimate over its lines the run did not do what was asked."""
    from diagrams.results import VERDICTS, judge
    summary, logs, out = short_map
    scenario = load_scenario(str(out / "scenario.yaml"))
    detection = int(np.flatnonzero(np.linalg.norm(logs["measured_force"], axis=1) > 0)[0])
    assert judge(scenario, logs, ["n"], detection, [0])[0] == "settled"
    blind = dict(logs)
    scanned = logs["path_progress"][:, 0] > 0.0
    blind["task_has_estimate"] = np.where(scanned[:, None], 0.0, logs["task_has_estimate"])
    verdict, reason = judge(scenario, blind, ["n"], detection, [0])
    assert verdict == "no_map" and VERDICTS[verdict] == 4
    assert "estimator.max_stiffness_error" in reason
    # One estimated sample on the lines is enough for the press to be judged.
    blind["task_has_estimate"][np.flatnonzero(scanned)[-1], 0] = 1.0
    assert judge(scenario, blind, ["n"], detection, [0])[0] == "settled"


def test_a_raster_that_never_began_writes_no_map(tmp_path):
    from diagrams.run import run
    summary = run(load_scenario("point_mass_stiffness_map", "{simulation_duration: 0.3}"),
                  "early", out_dir=tmp_path, progress=None)
    assert summary["stiffness_map"]["line_samples"] == 0
    assert "stiffness_map.png" not in summary["figures"]
    assert not (tmp_path / "stiffness_map.png").exists()


def test_a_smooth_bump_is_mapped_within_ten_percent_of_the_local_truth(tmp_path):
    from diagrams.run import run
    text = ("{simulation_duration: 20.0, task: {lines: 3, slide_distance: 0.05}, environment: "
            "{patch_ratio: 1.0, bump_centre: [0.0, 0.0], bump_width: 0.006, bump_ratio: 2.0}}")
    summary = run(load_scenario("point_mass_stiffness_map", text), "bump", progress=None)
    m = summary["stiffness_map"]
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert m["k_within_tolerance"] >= 0.9 and m["std_coverage"] >= 0.9
    assert m["force"]["within_band"] and "located" not in m  # no patch to locate


def test_the_study_rows_fill_the_pages_columns(short_map):
    from campaigns.studies.stiffness_map import row_text
    summary, _, _ = short_map
    cells = row_text(summary).split(" | ")
    assert len(cells) == 15 and cells[-1] == summary["verdict"]
    # The force leaves its band only near the outline (a point probe meets
    # the step in k as a step in force).
    within = summary["stiffness_map"]["force"]["outside_band_within_m"]
    assert 0.0 <= within <= 0.005 and cells[10] == f"{1e3 * within:.2g}"
