"""The tilted plane: the plant's normal law and friction through its ports,
the plane estimator on a scripted motion, the closed loop through Drake's
Simulator over tilts, the paper's axis-aligned frame on the same plane, and
the scenario's checks."""

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from diagrams.scenario import ScenarioError, load_scenario
from campaigns.studies.tilted_plane import run_task
from systems.plane_impedance_estimator import PlaneImpedanceEstimator
from systems.tilted_plane_plant import TiltedPlanePlant, plane_normal
from tests.estimator_harness import FD, EstimatorHarness

K, B, MU = 1e4, 10.0, 0.3


def angle_deg(a, b):
    return math.degrees(math.acos(min(1.0, abs(float(np.dot(a, b)))
                                      / (np.linalg.norm(a) * np.linalg.norm(b)))))


def simulate_plant(normal, force, x0, v0, duration, damping=B, friction=MU):
    builder = DiagramBuilder()
    plant = builder.AddSystem(TiltedPlanePlant(normal, [0.0, 0.0, 0.0], K, damping, friction,
                                               1e-4, 1.0, x0, v0, 2e-4))
    source = builder.AddSystem(ConstantVectorSource(np.asarray(force, float)))
    builder.Connect(source.get_output_port(), plant.GetInputPort("control_force"))
    simulator = Simulator(builder.Build())
    plant.initialize_context(plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()))
    simulator.AdvanceTo(duration)
    context = plant.GetMyContextFromRoot(simulator.get_context())
    return (plant.GetOutputPort("state").Eval(context),
            plant.GetOutputPort("contact_force").Eval(context))


def test_plane_normal_is_the_rotations_z_axis():
    assert np.allclose(plane_normal(0, 0, 0), [0, 0, 1])
    assert np.allclose(plane_normal(0, 15, 0), [math.sin(math.radians(15)), 0,
                                                math.cos(math.radians(15))])
    assert angle_deg(plane_normal(20, -10, 40), [0, 0, 1]) == pytest.approx(22.2687, abs=1e-3)


def test_pressed_along_the_normal_it_rests_at_the_normal_laws_depth():
    n = plane_normal(10, 20, 30)
    # Critically damped (b = 2 sqrt(k M)) so that it comes to rest in 0.5 s.
    x, f = simulate_plant(n, -10.0 * n, n * 1e-3, [0, 0, 0], 0.5, damping=200.0)
    assert -n @ x[:3] == pytest.approx(10.0 / K, rel=1e-6)  # d = F / k
    assert np.allclose(f, -10.0 * n, atol=1e-6)  # F_e = -F_n n, no friction at rest


def test_sliding_friction_is_mu_times_the_normal_force_along_the_velocity():
    n = plane_normal(0, 15, 0)
    t = np.cross([0.0, 1.0, 0.0], n)
    x, f = simulate_plant(n, -10.0 * n + 5.0 * t, [0, 0, 0], [0, 0, 0], 0.5, damping=200.0)
    fn = -n @ f
    ft = f + fn * n
    v = x[3:]
    assert fn == pytest.approx(10.0, rel=1e-4)
    assert np.linalg.norm(ft) == pytest.approx(MU * fn, rel=1e-9)
    assert angle_deg(ft, v) < 1e-6 and ft @ v > 0  # on the surface: along the velocity
    assert abs(n @ v) < 1e-6 * np.linalg.norm(v)  # sliding in the plane
    assert np.linalg.norm(v) > 0.5  # (5 - 3) N on 1 kg for 0.5 s, less the start


def test_a_load_inside_the_friction_cone_holds_it_creeping_below_the_stiction_speed():
    n = plane_normal(0, 15, 0)
    # Straight down: tangential 10 sin 15 = 2.59 N < mu F_n = 2.90 N.
    x, f = simulate_plant(n, [0.0, 0.0, -10.0], n * -1e-3, [0, 0, 0], 1.0, damping=200.0)
    v_t = x[3:] - n * (n @ x[3:])
    assert np.linalg.norm(v_t) < 1e-4
    assert np.linalg.norm(f + n * (-n @ f)) <= MU * (-n @ f)


def test_without_friction_the_reading_is_along_the_normal_while_sliding():
    n = plane_normal(0, 25, 0)
    x, f = simulate_plant(n, [3.0, 0.0, -10.0], [0, 0, 0], [0, 0, 0], 0.3, damping=200.0,
                          friction=0.0)
    assert angle_deg(f, n) < 1e-9 and np.linalg.norm(x[3:]) > 0.1


def scripted_contact(n, tangent, k=K, b=B, mu=MU, beta=1.0, period=1e-3):
    """Samples (F_e, p, v, contact) of a scripted motion against the plane
    through the origin: approach along world down at 20 mm/s to 1 mm deep,
    hold for 0.2 s, slide along `tangent` at 20 mm/s for 0.5 s; F_e from the
    normal law and Coulomb friction (v_s = 1e-4 m/s)."""
    n, tangent = np.asarray(n, float), np.asarray(tangent, float)
    down = np.array([0.0, 0.0, -0.02])
    samples, p = [], n * 2e-4 - down * 0.0
    phases = [(down, None), (np.zeros(3), 0.2), (0.02 * tangent, 0.5)]
    for v, duration in phases:
        steps = int(round(duration / period)) if duration else 10**6
        for _ in range(steps):
            p = p + v * period
            d, dv = -n @ p, -n @ v
            fn = max(k * d + b * dv, 0.0) if d > 0 else 0.0
            vt = v - n * (n @ v)
            f = -fn * n + mu * fn * vt / max(np.linalg.norm(vt), 1e-4)
            contact = float(np.linalg.norm(f) > beta)
            samples.append((f * contact, p.copy(), v.copy(), contact))
            if duration is None and d >= 1e-3:
                break
    return samples


@pytest.mark.parametrize("rpy", [(0, 0, 0), (0, 15, 0), (0, 30, 0), (20, -10, 40)])
def test_the_estimator_finds_the_normal_k_and_the_plane_from_a_scripted_slide(rpy):
    n = plane_normal(*rpy)
    tangent = np.array([1.0, 0.0, 0.0]) - n * n[0]
    tangent /= np.linalg.norm(tangent)
    h = EstimatorHarness(PlaneImpedanceEstimator, z0=[1000.0, 0.0])
    samples = scripted_contact(n, tangent)
    slide = len(samples) - 500
    for i, (f, p, v, contact) in enumerate(samples):
        h.step(f, p, v, contact)
        if i == slide - 1:  # pressed and held, not slid: the reading's direction
            assert h.out("has_surface_normal")[0] == 0.0
            assert h.out("surface_normal_std")[0] == pytest.approx(math.pi / 2)
            assert angle_deg(h.out("surface_normal"), n) <= math.degrees(math.atan(MU)) + 0.1
    normal = h.out("surface_normal")
    assert np.linalg.norm(normal) == pytest.approx(1.0)
    assert normal @ n > 0  # out of the surface
    assert angle_deg(normal, n) < 1e-3
    assert h.out("surface_normal_std")[0] < math.radians(0.01)
    assert h.out("has_surface_normal")[0] == 1.0
    assert np.allclose(h.out("stiffness"), K, rtol=1e-3)
    assert np.allclose(h.out("damping"), B, rtol=1e-2)
    assert np.all(h.out("has_estimate") == 1.0) and np.all(h.out("estimate_started") == 1.0)
    pe = h.out("surface_position")
    assert abs(n @ pe) < 1e-6  # on the plane (1 um)
    assert np.linalg.norm(pe - (samples[-1][1] - n * (n @ samples[-1][1]))) < 1e-6
    assert np.allclose(h.out("virtual_desired_position"),
                       pe - n * np.linalg.norm(FD) / h.out("stiffness")[0])


def scripted_plane_run(samples, **parameters):
    h = EstimatorHarness(PlaneImpedanceEstimator, z0=[1000.0, 0.0], **parameters)
    for f, p, v, contact in samples:
        h.step(f, p, v, contact)
    return h


def downhill(n):
    tangent = np.array([1.0, 0.0, 0.0]) - n * n[0]
    return tangent / np.linalg.norm(tangent)


# A convex contact approximation's normal force per slip speed, mu k (dt +
# tau) (N s/m): the UR10's plate's in Drake's SAP.
SLIP_GAIN = 12.7


@pytest.mark.parametrize("rpy", [(0, 15, 0), (20, -10, 40)])
def test_a_normal_force_growing_with_the_slip_speed_biases_neither_the_normal_nor_b(rpy):
    # Unmodelled, its step at the slide's start reads as a deeper plane
    # along the slide (0.13 deg of tilt, 32 um of offset), and the approach's
    # slip (world down onto the tilted plane) as damping (-12 % of b).
    n = plane_normal(*rpy)
    samples = [(f - SLIP_GAIN * np.linalg.norm(v - n * (n @ v)) * contact * n, p, v, contact)
               for f, p, v, contact in scripted_contact(n, downhill(n))]
    h = scripted_plane_run(samples)
    assert h.out("has_surface_normal")[0] == 1.0
    assert angle_deg(h.out("surface_normal"), n) < 0.01
    assert np.allclose(h.out("stiffness"), K, rtol=1e-3)
    assert np.allclose(h.out("damping"), B, rtol=0.03)
    assert abs(n @ h.out("surface_position")) < 1e-6  # the law's plane at zero slip


def test_the_readings_stated_bias_is_in_the_normals_standard_error():
    # A constant bias across the slide turns every coplanarity row alike: the
    # residuals do not show it, force_bias_std states it.
    n = plane_normal(0, 15, 0)
    bias = np.array([0.0, 0.3, 0.0])
    samples = [(f + bias * contact, p, v, contact)
               for f, p, v, contact in scripted_contact(n, downhill(n))]
    gate = math.radians(5.0)
    unstated = scripted_plane_run(samples, max_normal_std=gate)
    error = angle_deg(unstated.out("surface_normal"), n)
    assert error > 10 * math.degrees(unstated.out("surface_normal_std")[0])
    stated = scripted_plane_run(samples, max_normal_std=gate, force_bias_std=0.3)
    assert math.degrees(stated.out("surface_normal_std")[0]) == pytest.approx(error, rel=0.05)
    assert angle_deg(stated.out("surface_normal"), n) == pytest.approx(error)
    # Unbiased readings: the stated bias alone sets the standard error.
    clean = scripted_plane_run(scripted_contact(n, downhill(n)), max_normal_std=gate,
                               force_bias_std=0.3)
    assert angle_deg(clean.out("surface_normal"), n) < 1e-3
    assert math.degrees(clean.out("surface_normal_std")[0]) == pytest.approx(error, rel=0.05)


def test_a_negative_force_bias_std_is_refused():
    with pytest.raises(ValueError, match="force_bias_std"):
        PlaneImpedanceEstimator(period=1e-3, z0=[1000.0, 0.0], force_bias_std=-0.1)


def test_a_slide_without_contact_data_changes_nothing():
    h = EstimatorHarness(PlaneImpedanceEstimator, z0=[1000.0, 0.0])
    h.step([0.0, 0.0, 0.0], [0.0, 0.0, 0.01], [0.02, 0.0, 0.0], contact=0.0)
    assert np.allclose(h.out("surface_normal"), [0, 0, 1])
    assert np.all(h.out("estimate_started") == 0.0) and np.all(h.out("has_estimate") == 0.0)
    h.step([np.nan, 0.0, -10.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    assert np.all(h.out("estimate_started") == 0.0)


# The named scenario, shortened: 0.3 s of press, 15 mm of slide.
SHORT = "{simulation_duration: 1.6, task: {settle_time: 0.3, slide_distance: 0.015}, environment: {%s}}"


@pytest.mark.parametrize("plane", [
    "roll: 0.0, pitch: 0.0", "pitch: 15.0", "pitch: 30.0",
    "roll: -20.0, pitch: 10.0, yaw: 60.0",
    "pitch: 30.0, friction: 0.0",  # no friction: the reading is along the normal
    "pitch: 20.0, stiffness: 1000.0"])  # soft: the press alone moves the contact point
def test_the_loop_finds_the_normal_presses_along_it_and_slides(plane):
    m = run_task(load_scenario("point_mass_tilted_plane", SHORT % plane))
    assert m["normal_error_deg"] < 1.0
    assert abs(m["k_error"]) < 0.05
    assert m["slide_force_max_error"] < 0.05
    assert m["contact_losses"] == 0
    assert m["slid_m"] == pytest.approx(0.015, abs=1e-3)


def test_in_the_axis_aligned_frame_the_per_axis_estimator_loses_k():
    s = load_scenario("point_mass_tilted_plane", SHORT % "pitch: 15.0")
    aligned = run_task(s, assumed_normal=[0.0, 0.0, 1.0])
    # The slide moves p_z with no change of F_z: k_z is driven far off.
    assert not 0.5 < aligned["axis_k"][2] / s.environment.stiffness < 2.0
    # F_z is regulated, not F_n: the normal force is off F_d by friction's share.
    assert abs(aligned["slide_force_mean"] / 10.0 - 1.0) > 0.02
    # The plane estimator beside it still finds the normal.
    assert aligned["normal_error_deg"] < 1.0


@pytest.mark.parametrize("text, field", [
    ("{environment: {roll: 25.0, pitch: 25.0}}", "environment.roll, environment.pitch: "
     "the tilt must be in [0, 30] deg"),
    ("{environment: {pitch: 35.0}}", "environment.pitch: must be a finite number in "
     "[-30, 30]"),
    ("{environment: {friction: -0.1}}", "environment.friction"),
    ("{task: {slide_direction: [0.0, 0.0, 1.0]}}", "task.slide_direction"),
    ("{estimator: !BfgsWindowed {}}", "estimator: must be !BfgsPlane with !PressAndSlide"),
    ("{controller: {gain_schedule: estimate}}", "controller.gain_schedule: must be 'paper'"),
    ("{controller: {period: 0.001}}", "controller.period: must be 0.0"),
])
def test_bad_tilted_plane_input_names_the_field(text, field):
    with pytest.raises(ScenarioError) as info:
        from diagrams.scenario import validate
        validate(load_scenario("point_mass_tilted_plane", text))
    assert str(info.value).startswith(field), str(info.value)
    assert "\n" not in str(info.value)


def test_the_tilted_plane_is_refused_on_the_ur10():
    with pytest.raises(ScenarioError) as info:
        from diagrams.scenario import validate
        validate(load_scenario("ur10_aluminium_plate", "{environment: {pitch: 10.0}}"))
    assert str(info.value).startswith("environment.pitch: unknown field of !SurfaceModel")


def test_with_sensor_noise_the_normal_error_is_within_its_standard_error():
    text = (SHORT % "pitch: 20.0")[:-1] + (", sensor: {noise_std: [0.2, 0.2, 0.2], seed: 3}, "
                                           "estimator: {force_noise_std: 0.2}}")
    s = load_scenario("point_mass_tilted_plane", text)
    assert s.sensor.noise_std == [0.2, 0.2, 0.2] and s.environment.pitch == 20.0
    m = run_task(s)
    assert 0.0 < m["normal_std_deg"] < 0.5
    assert m["normal_error_deg"] < 3.0 * m["normal_std_deg"]
    assert abs(m["k_error"]) < 0.05 and m["contact_losses"] == 0


def test_a_run_of_the_scenario_is_judged_along_the_estimated_normal():
    from diagrams.run import run
    # The last second begins after the slide's start (its first 3 % transient).
    text = (SHORT % "pitch: 25.0").replace("simulation_duration: 1.6", "simulation_duration: 2.0")
    scenario = load_scenario("point_mass_tilted_plane", text)
    summary = run(scenario, "point_mass_tilted_plane", progress=None)
    # The paper's fixed gains overshoot at first contact, named first...
    assert summary["verdict"] == "overshoot", summary["verdict_reason"]
    assert "so the loop's gains overshoot" in summary["verdict_reason"]
    # ... and with the overshoot accepted the run is judged on its force.
    scenario.verdict.max_overshoot = 1.0
    summary = run(scenario, "point_mass_tilted_plane", progress=None)
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert "along the estimated normal" in summary["verdict_reason"]
    plane = summary["tilted_plane"]
    assert plane["tilt_deg"] == pytest.approx(25.0)
    assert plane["normal_error_deg"] < 1.0 and plane["contact_losses"] == 0
    assert summary["truth"]["normal"] == pytest.approx(plane_normal(0, 25, 0).tolist())
    n = np.asarray(summary["estimate"]["normal"])
    assert np.linalg.norm(n) == pytest.approx(1.0)
    assert math.degrees(math.acos(min(1.0, n @ summary["truth"]["normal"]))) < 1.0
    assert 0.0 <= summary["estimate"]["normal_std"] < math.radians(1.0)  # noise-free: 0
    start, end = summary["tilted_plane"]["slide_time_s"]
    assert plane["contact_time_s"] < start < end <= 2.0


def fixed_controller(**inputs):
    """A PlaneHybridController with its inputs fixed (defaults: at rest at
    the origin, in contact, no estimate)."""
    from systems.plane_hybrid_controller import PlaneHybridController
    c = PlaneHybridController(mass=2.0, kp1=1000.0, kd=100.0, kp2=10.0, bf=1.0, lam=1e4,
                              bv_max=2000.0)
    context = c.CreateDefaultContext()
    values = {"measured_state": np.zeros(6), "measured_force": np.zeros(3), "contact": [1.0],
              "desired_state": np.zeros(9), "desired_force": [0.0, 0.0, 10.0],
              "surface_normal": [0.0, 0.0, 1.0], "virtual_desired_position": np.zeros(3),
              "estimate_started": np.zeros(3), **inputs}
    for name, value in values.items():
        c.GetInputPort(name).FixValue(context, np.asarray(value, float))
    return (c.GetOutputPort("control_force").Eval(context).copy(),
            c.GetOutputPort("mode").Eval(context)[0])


def test_the_controller_is_the_papers_force_branch_along_the_normal_and_pd_across_it():
    n = plane_normal(0, 20, 0)
    e = -n
    p, v = np.array([0.01, 0.0, -0.002]), np.array([0.02, 0.0, 0.001])
    pd, vd = np.array([0.015, 0.0, 0.0]), np.array([0.03, 0.0, 0.0])
    f = -9.0 * n + np.array([1.0, 0.5, 0.0])
    pfd = p + 0.001 * e
    fc, mode = fixed_controller(measured_state=np.concatenate([p, v]), measured_force=f,
                                desired_state=np.concatenate([pd, vd, np.zeros(3)]),
                                surface_normal=n, virtual_desired_position=pfd,
                                estimate_started=np.ones(3))
    assert mode == 1.0
    b_sem = 1.0 + min(1e4 * 0.001, 2000.0)  # eqs. (5), (6) along e
    assert e @ fc == pytest.approx(10.0 + 10.0 * (10.0 - e @ f) - b_sem * (e @ v))  # eq. (4)
    pd_term = -1000.0 * (p - pd) - 100.0 * (v - vd) + f  # + the tangential reading
    tangential = fc - n * (n @ fc)
    assert np.allclose(tangential, pd_term - n * (n @ pd_term))
    # Before the estimate has started, b_v is b_v_max.
    fc0, _ = fixed_controller(measured_state=np.concatenate([p, v]), measured_force=f,
                              surface_normal=n, desired_state=np.concatenate([pd, vd, np.zeros(3)]))
    assert e @ fc0 == pytest.approx(10.0 + 10.0 * (10.0 - e @ f) - 2001.0 * (e @ v))


def test_the_controller_moves_freely_before_contact_and_ignores_a_bad_reading():
    p, pd = np.array([0.0, 0.0, 0.01]), np.array([0.0, 0.0, 0.0])
    fc, mode = fixed_controller(contact=[0.0], measured_state=np.concatenate([p, np.zeros(3)]),
                                desired_state=np.concatenate([pd, [0.0, 0.0, -0.02],
                                                              [0.0, 0.0, 0.5]]))
    assert mode == 0.0
    assert np.allclose(fc, [0.0, 0.0, 2.0 * 0.5 - 1000.0 * 0.01 - 100.0 * 0.02])
    fc, _ = fixed_controller(measured_force=[np.nan, 0.0, -10.0])
    assert np.allclose(fc, [0.0, 0.0, -10.0])  # no force error, no feed-forward


def test_the_slide_reference_approaches_holds_then_slides_in_the_estimated_plane():
    from systems.plane_hybrid_controller import SurfaceSlideReference
    r = SurfaceSlideReference(start=[0.0, 0.0, 0.01], approach_velocity=[0.0, 0.0, -0.02],
                              settle_time=0.5, slide_direction=[1.0, 0.0, 0.0],
                              slide_distance=0.03, slide_speed=0.02, period=1e-3)
    context = r.CreateDefaultContext()
    n = plane_normal(0, 15, 0)
    r.GetInputPort("surface_normal").FixValue(context, n)
    r.GetInputPort("measured_state").FixValue(context, [0.001, 0.0, -0.002, 0, 0, 0])
    r.GetInputPort("contact").FixValue(context, [0.0])
    context.SetTime(0.2)
    assert np.allclose(r.GetOutputPort("desired_state").Eval(context),
                       [0, 0, 0.006, 0, 0, -0.02, 0, 0, 0])
    r.GetInputPort("contact").FixValue(context, [1.0])
    context.SetDiscreteState(r.EvalUniquePeriodicDiscreteUpdate(context))  # latched at 0.2 s
    anchor = np.array([0.001, 0.0, -0.002])
    t = r.tangent(n)
    assert abs(t @ n) < 1e-12 and t[0] > 0.9
    context.SetTime(0.6)  # settling
    assert np.allclose(r.GetOutputPort("desired_state").Eval(context)[:6],
                       np.concatenate([anchor, np.zeros(3)]))
    context.SetTime(1.2)  # 0.5 s into the slide: 10 mm
    assert np.allclose(r.GetOutputPort("desired_state").Eval(context)[:6],
                       np.concatenate([anchor + 0.01 * t, 0.02 * t]))
    context.SetTime(5.0)  # done: held at its end
    assert np.allclose(r.GetOutputPort("desired_state").Eval(context)[:6],
                       np.concatenate([anchor + 0.03 * t, np.zeros(3)]))


def test_random_contact_samples_keep_the_estimator_finite_and_the_normal_unit():
    rng = np.random.default_rng(7)
    h = EstimatorHarness(PlaneImpedanceEstimator, z0=[1000.0, 0.0])
    for _ in range(300):
        f = rng.normal(0.0, 10.0, 3)
        h.step(f, rng.normal(0.0, 0.01, 3), rng.normal(0.0, 0.05, 3),
               float(rng.random() < 0.8))
        normal = h.out("surface_normal")
        assert np.linalg.norm(normal) == pytest.approx(1.0)
        assert np.all(np.isfinite(h.out("stiffness"))) and h.out("stiffness")[0] > 0
        assert np.all(np.isfinite(h.out("virtual_desired_position")))
        assert 0.0 <= h.out("surface_normal_std")[0] <= math.pi / 2 or \
            h.out("has_surface_normal")[0] == 1.0


def test_a_tilted_plane_field_without_the_plane_names_itself():
    with pytest.raises(ScenarioError) as info:
        from diagrams.scenario import validate
        validate(load_scenario("paper_sim1", "{environment: {pitch: 10.0}}"))
    assert str(info.value).startswith("environment.pitch: unknown field of !Surfaces")


def test_the_papers_loop_on_a_tilted_plane_loses_k_and_beyond_the_friction_cone_slides_off():
    from campaigns.studies.tilted_plane import run_paper_loop
    text = "{simulation_duration: 1.5, environment: {pitch: %r}}"
    flat = run_paper_loop(load_scenario("point_mass_tilted_plane", text % 0.0))
    assert flat["has_z"] and flat["k_z"] == pytest.approx(1e4, rel=1e-3)
    assert flat["fn"] == pytest.approx(10.0, rel=1e-6)
    # 30 deg is outside the friction cone (16.7 deg): F_x regulated to 0 lets it slide.
    steep = run_paper_loop(load_scenario("point_mass_tilted_plane", text % 30.0))
    assert steep["drift_m"] > 0.03 and not steep["has_z"]
    assert steep["fn"] < 9.5  # F_z = F_d: the normal force is F_d cos(30) and friction's share
