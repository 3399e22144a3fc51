"""The UR10 against a tilted hydroelastic plate with friction: the plane
task's scenario fields, the speed mode of the plane controller, speedl's
3-D translation, and a short run of ur10_tilted_plate (the normal, k and the
normal force along the slide against the truth; the results' additions)."""

import base64
import json
import math
import re

import numpy as np
import pytest

from diagrams.implementations import python_references
from diagrams.run import run
from diagrams.scenario import PressAndSlide, ScenarioError, load_scenario
from systems.plane_hybrid_controller import PlaneHybridController

NAME = "ur10_tilted_plate"


@pytest.mark.parametrize("text, field", [
    ("{environment: {rpy_deg: [0.0, 31.0, 0.0]}}", "environment.rpy_deg"),
    ("{environment: {rpy_deg: [25.0, 25.0, 0.0]}}", "environment.rpy_deg"),  # 35 deg
    ("{environment: {friction: 0.6}}", "environment.friction"),
    ("{environment: {friction: 0.1}}", "environment.friction"),
    ("{task: {slide_speed: 0.0}}", "task.slide_speed"),
    ("{task: {slide_distance: 0.5}}", "task.slide_distance"),
    ("{estimator: !Rls {}}", "estimator: must be !BfgsPlane with !PressAndSlide"),
    ("{estimator: {force_bias_std: -0.1}}", "estimator.force_bias_std"),
    ("{estimator: {force_bias_std: 11.0}}", "estimator.force_bias_std"),
])
def test_the_tilted_plate_fields_are_checked_and_named(text, field):
    with pytest.raises(ScenarioError) as info:
        load_scenario(NAME, text)
    message = str(info.value)
    assert message.startswith(field), message
    assert "\n" not in message


def test_the_slide_fields_need_the_slide_task_and_a_tilt_up_to_30_deg_is_valid():
    with pytest.raises(ScenarioError) as info:
        load_scenario("ur10_aluminium_plate", "{task: {slide_distance: 0.05}}")
    assert str(info.value).startswith("task.slide_distance"), str(info.value)
    assert "unknown field of !Press" in str(info.value)
    s = load_scenario(NAME, "{environment: {rpy_deg: [0.0, 30.0, 0.0]}}")
    assert isinstance(s.task, PressAndSlide) and s.environment.rpy_deg == [0.0, 30.0, 0.0]
    # The tilted plate with the paper's 1-D loop is a valid scenario too.
    load_scenario("ur10_aluminium_plate", "{environment: {rpy_deg: [0.0, 15.0, 0.0], "
                  "friction: 0.3}}")


def test_the_plates_estimator_states_the_sensors_bias_and_the_curved_surfaces_does_not():
    from diagrams.stations import make_station
    from diagrams.tasks import make_plane_estimator, plane_task_config
    for name, bias in ((NAME, 0.2), ("ur10_curved_surface", 0.0)):
        s = load_scenario(name)
        assert s.estimator.force_bias_std == bias
        config = plane_task_config(s, make_station(s))
        assert make_plane_estimator(s.estimator, config).force_bias_std == bias


def _controller_context(controller, normal, force, velocity=(0.0, 0.0, 0.0), contact=1.0):
    context = controller.CreateDefaultContext()
    values = {"measured_state": np.concatenate([[0.0, 0.0, 0.0], velocity]),
              "measured_force": force, "contact": [contact], "desired_state": np.zeros(9),
              "desired_force": [0.0, 0.0, 50.0], "surface_normal": normal,
              "virtual_desired_position": [0.0, 0.0, 0.0], "estimate_started": [1.0] * 3}
    for name, value in values.items():
        controller.GetInputPort(name).FixValue(context, np.asarray(value, float))
    return context


def test_the_speed_mode_integrates_the_normal_force_law_and_ignores_the_friction():
    tilt = math.radians(20.0)
    n = np.array([math.sin(tilt), 0.0, math.cos(tilt)])
    t = np.array([math.cos(tilt), 0.0, -math.sin(tilt)])
    kw = dict(mass=10.0, kp1=1000.0, kd=200.0, kp2=10.0, bf=400.0, lam=0.0, bv_max=0.0,
              period=0.01, implicit_damping=True)
    controller = PlaneHybridController(**kw)
    v = 0.003 * -n  # moving into the surface
    commands = []
    for friction in (0.0, 15.0):
        # The reading: 40 N into the surface and the friction along the tangent.
        reading = -40.0 * n + friction * t
        context = _controller_context(controller, n, reading, v)
        state = context.get_mutable_discrete_state()
        controller._sample(context, state)
        commands.append(state.get_vector(0).CopyToVector()[4:7])
    # Along e = -n: (F_d + k_p2 (F_d - e.F) - e.F) / (M / T + b) with the
    # implicit damping b = b_f; tangential: no motion error, no command.
    fe = 40.0
    expected = 0.01 * (50.0 + 10.0 * (50.0 - fe) - fe) / 10.0 / (1.0 + 0.01 * 400.0 / 10.0)
    for command in commands:
        assert -(command @ n) == pytest.approx(expected, rel=1e-12)
        assert np.linalg.norm(command - (command @ n) * n) < 1e-12
    # In free motion the command integrates the motion law from initial_velocity.
    free = PlaneHybridController(**{**kw, "initial_velocity": (0.0, 0.0, 0.03)})
    context = _controller_context(free, n, np.zeros(3), (0.0, 0.0, 0.03), contact=0.0)
    assert free.GetOutputPort("velocity_command").Eval(context).tolist() == [0.0, 0.0, 0.03]
    state = context.get_mutable_discrete_state()
    free._sample(context, state)
    assert state.get_vector(0).CopyToVector()[4:7] == pytest.approx(
        [0.0, 0.0, 0.03 - 0.01 * 200.0 * 0.03 / 10.0], abs=1e-15)


def test_speedl_executes_all_three_translations_only_when_asked():
    from diagrams.ur10_station import R_AW, Ur10Station
    s = load_scenario(NAME)
    with python_references():  # (the reference sampler's update; the compiled one is its twin)
        station = Ur10Station(s)
    sampler = station.GetSubsystemByName("speedl").GetSubsystemByName("sampler")
    assert sampler._translational
    plant, arm = station.plant, station.arm
    context = sampler.CreateDefaultContext()
    nq = plant.num_positions(arm)
    sampler.GetInputPort("robot_state").FixValue(context, np.concatenate(
        [station.q0, np.zeros(nq)]))
    command = np.array([0.01, -0.02, 0.005])
    sampler.GetInputPort("velocity_command").FixValue(context, command)
    state = context.get_mutable_discrete_state()
    sampler._update(context, state)
    qdot = state.get_vector(0).CopyToVector()[nq:2 * nq]
    scratch = plant.CreateDefaultContext()
    plant.SetPositions(scratch, arm, station.q0)
    tip = plant.GetFrameByName("tip", station.tool)
    from pydrake.multibody.tree import JacobianWrtVariable
    J = plant.CalcJacobianSpatialVelocity(scratch, JacobianWrtVariable.kV, tip, np.zeros(3),
                                          plant.world_frame(), plant.world_frame())
    V = J @ qdot
    assert np.linalg.norm(V[:3]) < 1e-5  # orientation held
    assert R_AW @ V[3:] == pytest.approx(command, abs=1e-5)


@pytest.fixture(scope="module")
def tilted_run(tmp_path_factory):
    """A short ur10_tilted_plate run (15 deg, mu 0.3): a 30 mm slide."""
    out = tmp_path_factory.mktemp("ur10_tilted_plate")
    # The paper's fixed gains' first-contact overshoot (13 %) accepted: what
    # these judge is the force along the normal over the slide and at the end.
    s = load_scenario(NAME, "{simulation_duration: 3.0, task: {slide_distance: 0.03}, "
                            "verdict: {max_overshoot: 0.5}}")
    summary = run(s, NAME, out_dir=out, progress=None)
    return s, summary, json.loads((out / "summary.json").read_text()), \
        dict(np.load(out / "log.npz")), out


def test_the_normal_k_b_and_the_normal_force_meet_the_targets(tilted_run):
    s, summary, _, logs, _ = tilted_run
    m = summary["tilted_plane"]
    assert summary["verdict"] == "settled", summary["verdict_reason"]
    assert m["tilt_deg"] == pytest.approx(15.0)
    assert m["normal_error_deg"] < 1.0
    assert abs(m["k_error"]) < 0.05
    # The slip speed's share of the normal force out of b, the sensor's bias
    # in the normal's standard error.
    assert abs(m["b_error"]) < 0.05
    assert m["normal_error_deg"] < 2.0 * m["normal_std_deg"]
    assert m["contact_losses"] == 0
    assert m["slid_m"] == pytest.approx(0.03, abs=1e-3)
    # The true normal force over the whole slide, from its first sample.
    n = np.asarray(summary["truth"]["normal"])
    fn = logs["contact_force_world"] @ n
    start, end = summary["tilted_plane"]["slide_time_s"]
    sliding = (logs["time"] >= start) & (logs["time"] <= end)
    assert sliding.sum() > 100
    assert np.max(np.abs(fn[sliding] / 50.0 - 1.0)) < 0.05
    # ... and no contact loss from the first contact to the end.
    first = np.flatnonzero(fn > 0)[0]
    assert np.all(fn[first:] > 0)


def test_the_results_carry_the_normals_and_the_true_contact_force(tilted_run):
    from diagrams.ur10_station import R_AW
    s, summary, written, logs, out = tilted_run
    n_true = np.asarray(written["truth"]["normal"])
    assert n_true == pytest.approx([math.sin(math.radians(15.0)), 0.0,
                                    math.cos(math.radians(15.0))])
    estimate = np.asarray(written["estimate"]["normal"])
    assert np.linalg.norm(estimate) == pytest.approx(1.0)
    assert 0 < written["estimate"]["normal_std"] < math.radians(1.0)
    start, end = written["tilted_plane"]["slide_time_s"]
    assert end - start == pytest.approx(s.task.slide_distance / s.task.slide_speed)
    samples = len(logs["time"])
    for key in ("contact_force_world", "contact_normal_world", "surface_normal_world",
                "surface_normal", "surface_normal_std", "has_surface_normal"):
        assert logs[key].shape[0] == samples, key
    assert np.all(logs["contact_normal_world"] == n_true)
    assert logs["surface_normal_world"][-1] == pytest.approx(estimate)
    # The plate's force on the tool is minus what the tared wrist sensor reads
    # (the tool's force on the plate, task frame), out of contact zero.
    wrist = logs["true_force"]
    plate = -(logs["contact_force_world"] @ R_AW.T)
    assert np.max(np.linalg.norm(wrist - plate, axis=1)[logs["time"] > 1.0]) < 0.01
    assert np.all(logs["contact_force_world"][logs["time"] < 0.2] == 0.0)
    # The replay draws the estimated normal and tangent plane at the tool
    # (its messages are embedded base64-encoded).
    replay = (out / "replay.html").read_text()
    messages = b"".join(base64.b64decode(m) for m in re.findall(r"base64,([A-Za-z0-9+/=]+)",
                                                                  replay))
    assert b"/drake/plane_estimate/normal" in messages
    assert b"/drake/plane_estimate/plane" in messages


def test_the_reference_holds_the_end_of_the_slide_only_with_hold_end():
    from systems.plane_hybrid_controller import SurfaceSlideReference
    ends = []
    for hold in (False, True):
        reference = SurfaceSlideReference(
            start=[0.0, 0.0, 0.0], approach_velocity=[0.0, 0.0, 0.01], settle_time=0.1,
            slide_direction=[1.0, 0.0, 0.0], slide_distance=0.01, slide_speed=0.1,
            period=0.01, hold_end=hold)
        context = reference.CreateDefaultContext()
        reference.GetInputPort("contact").FixValue(context, [1.0])
        reference.GetInputPort("measured_state").FixValue(context, np.zeros(6))
        normal = reference.GetInputPort("surface_normal")
        normal.FixValue(context, [0.0, 0.0, -1.0])
        for time in (0.0, 0.3):  # the contact, then a sample past the slide's end
            context.SetTime(time)
            state = context.get_discrete_state().Clone()
            reference._update(context, state)  # the periodic update's handler
            context.SetDiscreteState(state)
        before = reference.GetOutputPort("desired_state").Eval(context)[:3].copy()
        tilt = math.radians(10.0)
        normal.FixValue(context, [-math.sin(tilt), 0.0, -math.cos(tilt)])
        after = reference.GetOutputPort("desired_state").Eval(context)[:3]
        assert before == pytest.approx([0.01, 0.0, 0.0])
        ends.append(np.linalg.norm(after - before))
    assert ends[0] > 1e-4  # read live: the end point turns with the normal
    assert ends[1] == 0.0


def test_the_honesty_study_sums_up_the_seeds(capsys):
    from campaigns.studies.tilted_plane import ur10_honesty
    out = ur10_honesty(2, text="simulation_duration: 3.0, task: {slide_distance: 0.03}")
    printed = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in printed[:2]] == ["seed 0", "seed 1"]
    assert printed[2].startswith(f"{NAME}, sensor seeds 0-1: normal error RMS")
    assert out["std_ratio"] == pytest.approx(out["normal_std_deg"] / out["normal_rms_deg"])
    assert 0.5 < out["std_ratio"] < 4.0 and out["stopped"] == []
    assert abs(out["b_mean"]) < 0.05 and 0.0 < out["b_std"] < 0.1
