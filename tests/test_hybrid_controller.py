"""The switching controller alone: eqs. (4)-(6)."""

import numpy as np
import pytest

from systems.hybrid_controller import HybridController

GAINS = dict(mass=2.0, kp1=[100.0, 200.0, 300.0], kd=[10.0, 20.0, 30.0],
             kp2=[5.0, 6.0, 7.0], bf=[1.0, 2.0, 3.0], lam=[1e4, 1e4, 1e4],
             bv_max=[50.0, 50.0, 50.0])


def control(state, force, desired=np.zeros(9), fd=(10.0, 10.0, 10.0),
            pfd=(0.0, 0.0, 0.0), has=(1.0, 1.0, 1.0), period=0.0):
    ctrl = HybridController(period=period, **GAINS)
    c = ctrl.CreateDefaultContext()
    contact = [1.0 if np.any(np.asarray(force) != 0) else 0.0]
    for name, value in (("measured_state", state), ("measured_force", force),
                        ("contact", contact),
                        ("desired_state", desired), ("desired_force", fd),
                        ("virtual_desired_position", pfd), ("has_estimate", has),
                        ("estimate_started", has)):
        ctrl.GetInputPort(name).FixValue(c, np.asarray(value, float))
    if period > 0:
        c.SetDiscreteState(ctrl.EvalUniquePeriodicDiscreteUpdate(c))
    return ctrl.GetOutputPort("control_force").Eval(c), ctrl.GetOutputPort("mode").Eval(c)[0]


def test_motion_branch_is_negative_feedback_on_the_tracking_error():
    p = np.array([0.1, 0.2, 0.3])
    v = np.array([1.0, 2.0, 3.0])
    desired = np.concatenate([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [4.0, 5.0, 6.0]])
    fc, mode = control(np.concatenate([p, v]), np.zeros(3), desired)
    expected = 2.0 * desired[6:] - np.array(GAINS["kp1"]) * p \
        - np.array(GAINS["kd"]) * (v - 0.5)
    np.testing.assert_allclose(fc, expected)
    assert mode == 0.0
    # Ahead of the desired position the command pulls back.
    assert np.all(control(np.r_[p, 0, 0, 0], np.zeros(3))[0] < 0)


def test_force_branch_with_virtual_semi_active_damping():
    p = np.array([0.0101, 0.02, 0.03])
    v = np.array([0.1, -0.1, 0.0])
    f = np.array([4.0, 2.0, 1.0])
    pfd = np.array([0.011, 0.02, 0.0])
    fc, mode = control(np.concatenate([p, v]), f, pfd=pfd)
    bv = np.minimum(1e4 * np.abs(p - pfd), 50.0)  # eq. (6), z saturates
    expected = 10.0 + np.array(GAINS["kp2"]) * (10.0 - f) - (np.array(GAINS["bf"]) + bv) * v
    np.testing.assert_allclose(fc, expected)
    assert mode == 1.0


def test_an_estimate_not_started_means_maximum_virtual_damping():
    v = np.array([0.1, 0.1, 0.1])
    fc, _ = control(np.r_[0.0, 0.0, 0.0, v], [6.0, 0.0, 0.0], pfd=[0.0, 0.0, 0.0],
                    has=[0.0, 1.0, 1.0])
    assert fc[0] == pytest.approx(10.0 + 5.0 * 4.0 - (1.0 + 50.0) * 0.1)
    assert fc[1] == pytest.approx(10.0 + 6.0 * 10.0 - 2.0 * 0.1)  # p = p_fd: b_v = 0


def test_sampled_controller_holds_its_command():
    fc, mode = control(np.zeros(6), [6.0, 0.0, 0.0], period=0.01)
    assert mode == 1.0
    assert fc[0] == pytest.approx(10.0 + 5.0 * 4.0)


def test_bad_gains_are_refused():
    with pytest.raises(ValueError, match="mass"):
        HybridController(**{**GAINS, "mass": 0.0})


def test_dropout_and_implausible_estimate_keep_the_command_finite_and_bounded():
    v = np.array([0.1, 0.1, 0.1])
    fc, mode = control(np.r_[0.0, 0.0, 0.0, v], [np.nan, 6.0, 6.0],
                       pfd=[np.inf, 1e9, 0.0], has=[1.0, 1.0, 1.0])
    assert np.all(np.isfinite(fc)) and mode == 1.0
    assert fc[0] == pytest.approx(10.0 - (1.0 + 50.0) * 0.1)  # no force error, b_v_max
    assert fc[1] == pytest.approx(10.0 + 6.0 * 4.0 - (2.0 + 50.0) * 0.1)  # b_v saturates


def test_a_dropout_in_free_motion_reads_no_force_in_the_speed_command():
    """Speed-control mode: a NaN reading while the contact flag is held at 0
    (free motion) integrates as F = 0, not as F = F_d (which would push the
    velocity command back by T F_d / M and make the robot back off)."""
    period = 0.01
    ctrl = HybridController(period=period, initial_velocity=[0.0, 0.0, 0.03], **GAINS)
    c = ctrl.CreateDefaultContext()
    desired = np.concatenate([[0.0, 0.0, 0.0], [0.0, 0.0, 0.03], [0.0, 0.0, 0.0]])
    for name, value in (("measured_state", np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.03]),
                        ("measured_force", [np.nan] * 3), ("contact", [0.0]),
                        ("desired_state", desired), ("desired_force", [10.0, 10.0, 50.0]),
                        ("virtual_desired_position", np.zeros(3)),
                        ("has_estimate", np.zeros(3)), ("estimate_started", np.zeros(3))):
        ctrl.GetInputPort(name).FixValue(c, np.asarray(value, float))
    c.SetDiscreteState(ctrl.EvalUniquePeriodicDiscreteUpdate(c))
    fc = ctrl.GetOutputPort("control_force").Eval(c)
    assert ctrl.GetOutputPort("mode").Eval(c)[0] == 0.0
    np.testing.assert_allclose(fc, 0.0, atol=1e-12)  # on the desired trajectory
    np.testing.assert_allclose(ctrl.GetOutputPort("velocity_command").Eval(c),
                               [0.0, 0.0, 0.03], atol=1e-12)


# -- the gain schedule -------------------------------------------------------

from systems import gain_schedule as gs  # noqa: E402
from systems.hybrid_controller import force_control, motion_control  # noqa: E402

SCHEDULE = dict(damping_ratio=1.0, max_expected_stiffness=1e6, schedule_period=2e-4)


def control_with(options, state, force, k=(2e4, 2e4, 2e4), b=(10.0, 10.0, 10.0),
                 has=(1.0, 1.0, 1.0), period=0.0, desired=np.zeros(9), connect_estimate=True):
    ctrl = HybridController(period=period, **GAINS, **options)
    c = ctrl.CreateDefaultContext()
    contact = [1.0 if np.any(np.asarray(force) != 0) else 0.0]
    values = [("measured_state", state), ("measured_force", force), ("contact", contact),
              ("desired_state", desired), ("desired_force", (10.0, 10.0, 10.0)),
              ("virtual_desired_position", (0.011, 0.02, 0.0)), ("has_estimate", has),
              ("estimate_started", (1.0, 1.0, 1.0))]
    if connect_estimate:
        values += [("stiffness", k), ("damping", b)]
    for name, value in values:
        ctrl.GetInputPort(name).FixValue(c, np.asarray(value, float))
    if period > 0:
        c.SetDiscreteState(ctrl.EvalUniquePeriodicDiscreteUpdate(c))
    return ctrl, c


def test_paper_schedule_is_unchanged_and_reads_no_estimate():
    """gain_schedule "paper": eqs. (4)-(6) exactly (==), whatever the new
    stiffness and damping inputs say, and they need not be connected."""
    state = np.array([0.0101, 0.02, 0.03, 0.1, -0.1, 0.02])
    f = np.array([4.0, 2.0, 1.0])
    outputs = []
    for options, connect in (({}, False), ({"gain_schedule": "paper"}, True)):
        for k in ((1.0, 1.0, 1.0), (1e9, 1e9, 1e9)):
            ctrl, c = control_with(options, state, f, k=k, connect_estimate=connect)
            outputs.append(ctrl.GetOutputPort("control_force").Eval(c))
    bv = np.minimum(1e4 * np.abs(state[:3] - [0.011, 0.02, 0.0]), 50.0)
    expected = [force_control(10.0, f[i], GAINS["kp2"][i], GAINS["bf"][i] + bv[i],
                              state[3 + i]) for i in range(3)]
    for out in outputs:
        assert out.tolist() == expected
    desired = np.r_[0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 4.0, 5.0, 6.0]
    ctrl, c = control_with({"gain_schedule": "paper"}, state, np.zeros(3), desired=desired)
    assert ctrl.GetOutputPort("control_force").Eval(c).tolist() == [
        motion_control(2.0, GAINS["kp1"][i], GAINS["kd"][i], state[i], state[3 + i],
                       desired[i], desired[3 + i], desired[6 + i]) for i in range(3)]


def test_estimate_schedule_uses_the_estimate_once_accepted():
    options = dict(gain_schedule="estimate", **SCHEDULE)
    state = np.array([0.0101, 0.02, 0.03, 0.1, -0.1, 0.02])
    f = np.array([4.0, 2.0, 1.0])
    k, b = (2e4, 1e9, 1000.0), (10.0, 10.0, 10.0)  # y: too stiff; z: not yet accepted
    ctrl, c = control_with(options, state, f, k=k, b=b, has=(1.0, 1.0, 0.0))
    fc = ctrl.GetOutputPort("control_force").Eval(c)
    w = gs.default_bandwidth(2e-4, 1.0)
    for i, (ki, accepted) in enumerate(((2e4, True), (1e9, True), (1000.0, False))):
        kp2, b_sem = gs.scheduled_gains(ki, b[i], accepted, 1e6, 2.0, 2e-4, 1.0, w)
        assert fc[i] == pytest.approx(force_control(10.0, f[i], kp2, b_sem, state[3 + i]))
    # No estimate yet: the stiffest expected surface on every axis.
    ctrl, c = control_with(options, state, f, has=(0.0, 0.0, 0.0))
    kp2, b_sem = gs.scheduled_gains(0.0, 0.0, False, 1e6, 2.0, 2e-4, 1.0, w)
    np.testing.assert_allclose(ctrl.GetOutputPort("control_force").Eval(c),
                               [force_control(10.0, f[i], kp2, b_sem, state[3 + i])
                                for i in range(3)])


def test_estimate_schedule_in_the_speed_mode_integrates_with_its_damping_implicit():
    period, mass = 0.01, 2.0
    options = dict(gain_schedule="estimate", damping_ratio=1.0, max_expected_stiffness=1e5,
                   implicit_damping=True, initial_velocity=[0.0, 0.0, 0.03])
    state = np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.03]
    f = np.array([0.0, 0.0, 6.0])
    k = (1e4, 1e4, 1e4)
    ctrl, c = control_with(options, state, f, k=k, b=(5.0, 5.0, 5.0), period=period)
    assert ctrl.schedule_mode == "speed" and ctrl.schedule_latency == 1
    w = gs.default_bandwidth(period, 1.0, "speed", 1, True)
    kp2, b_sem = gs.scheduled_gains(1e4, 5.0, True, 1e5, mass, period, 1.0, w, "speed", 1,
                                    True)
    v = (0.03 + period * (1.0 + kp2) * (10.0 - 6.0) / mass) / (1.0 + period * b_sem / mass)
    assert ctrl.GetOutputPort("velocity_command").Eval(c)[2] == pytest.approx(v)


def test_guarded_motion_branch_limits_the_speed():
    options = dict(max_approach_speed=[0.01, np.inf, 0.01])
    desired = np.r_[1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ctrl, c = control_with(options, np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], np.zeros(3),
                           desired=desired)
    fc = ctrl.GetOutputPort("control_force").Eval(c)
    assert fc[0] == pytest.approx(10.0 * 0.01)  # k_d (v_max - p'): towards v_max only
    assert fc[1] == pytest.approx(200.0)  # unguarded: eq. (4)
    assert fc[2] == pytest.approx(0.0)  # on its desired position


def test_bad_schedule_options_are_refused():
    with pytest.raises(ValueError, match="gain_schedule"):
        HybridController(**GAINS, gain_schedule="adaptive")
    with pytest.raises(ValueError, match="schedule_period"):
        HybridController(**GAINS, gain_schedule="estimate")
    with pytest.raises(ValueError, match="kd"):
        HybridController(**{**GAINS, "kd": [0.0, 1.0, 1.0]}, max_approach_speed=0.1)


def test_contact_latch_holds_past_the_detection_point_and_matches_its_reference():
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantVectorSource, VectorLogSink

    from systems.contact_latch import ContactLatch, contact_detected
    rng = np.random.default_rng(4)
    n, period = 400, 1e-3
    flag = (rng.random(n) < 0.3).astype(float)
    p = np.cumsum(rng.normal(0.0, 1e-4, (n, 3)), axis=0)
    fd = np.array([10.0, 20.0, 50.0])
    from pydrake.trajectories import PiecewisePolynomial
    from pydrake.systems.primitives import TrajectorySource
    times = np.arange(n) * period
    inputs = np.vstack([flag, p.T, np.zeros((3, n))])
    builder = DiagramBuilder()
    source = builder.AddSystem(TrajectorySource(PiecewisePolynomial.ZeroOrderHold(
        np.append(times, n * period), np.hstack([inputs, inputs[:, -1:]]))))
    latch = builder.AddSystem(ContactLatch(period))
    from pydrake.systems.primitives import Demultiplexer
    split = builder.AddSystem(Demultiplexer([1, 6]))
    builder.Connect(source.get_output_port(), split.get_input_port())
    builder.Connect(split.get_output_port(0), latch.GetInputPort("contact"))
    builder.Connect(split.get_output_port(1), latch.GetInputPort("measured_state"))
    force = builder.AddSystem(ConstantVectorSource(fd))
    builder.Connect(force.get_output_port(), latch.GetInputPort("desired_force"))
    log = builder.AddSystem(VectorLogSink(1, period))
    builder.Connect(latch.GetOutputPort("contact"), log.get_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    simulator.AdvanceTo((n - 1) * period + 1e-9)
    got = log.FindLog(simulator.get_context()).data()[0]
    want = contact_detected(flag, p, fd)
    np.testing.assert_array_equal(got[:n], want[:len(got[:n])])
    assert want.sum() > flag.sum()  # it held somewhere
    # Held only past the detection point along F_d.
    held = (want > 0.5) & (flag < 0.5)
    assert held.any()
