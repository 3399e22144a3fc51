"""speedl's differential IK alone on the UR10: the joint velocities it
commands realise the commanded tool twist (checked on the plant's own
Jacobian and by finite differences of the tool's pose), the held directions
are corrected at hold_gain, the joints' speed limits scale the command as a
whole, damped least squares at a singularity, and the joint command ramp
between updates."""

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.analysis import Simulator
from scipy.spatial.transform import Rotation

from systems.speedl_differential_ik import SpeedlDifferentialIK, SpeedlSampler
from ur10_arm import Q_DOWN, ur10_with_tool

R_AW = np.diag([1.0, -1.0, -1.0])  # the station's task frame: z down
# A generic configuration (the tool about straight down, no joint at a singularity).
Q0 = Q_DOWN + np.array([0.1, 0.2, -0.3, 0.1, 0.2, 0.1])
# The UR10's joint speed limits: 120 deg/s at the base and shoulder, 180 deg/s elsewhere.
V_MAX = np.radians([120.0, 120.0, 180.0, 180.0, 180.0, 180.0])
PERIOD = 0.008
EXACT = 1e-9  # a damping too small to bias the solution on a well-conditioned J


@pytest.fixture(scope="module")
def arm():
    plant, instance, tool = ur10_with_tool()
    return plant, instance, plant.GetFrameByName("tip", tool)


def commanded_qdot(arm, velocity_command, q=Q0, q0=Q0, context_setup=None, **options):
    """qdot_n after the sampler's first update (at t = 0), the arm measured at q."""
    plant, instance, tip = arm
    sampler = SpeedlSampler(plant, instance, tip, R_AW, q0, PERIOD, 0.0, **options)
    simulator = Simulator(sampler)
    context = simulator.get_mutable_context()
    sampler.GetInputPort("velocity_command").FixValue(context, velocity_command)
    sampler.GetInputPort("robot_state").FixValue(context, np.concatenate([q, np.zeros(6)]))
    if context_setup is not None:
        context_setup(context)
    simulator.AdvanceTo(PERIOD / 2)
    return sampler.GetOutputPort("command").Eval(context)[6:12].copy()


def jacobian(arm, q):
    """The tip's spatial-velocity Jacobian in world, [w; v] (6 x 6), w.r.t. q'."""
    plant, instance, tip = arm
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, instance, q)
    return plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kQDot, tip,
                                             np.zeros(3), plant.world_frame(),
                                             plant.world_frame())


def tip_pose(arm, q):
    plant, instance, tip = arm
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, instance, q)
    X = tip.CalcPoseInWorld(context)
    return X.rotation().matrix(), X.translation()


def twist_by_finite_differences(arm, q, qdot, h=1e-6):
    """[w; v] of the tip (world) moving along qdot, by central differences."""
    (R_minus, p_minus), (R_plus, p_plus) = (tip_pose(arm, q + s * h * qdot) for s in (-1, 1))
    w = Rotation.from_matrix(R_plus @ R_minus.T).as_rotvec() / (2 * h)
    return np.concatenate([w, (p_plus - p_minus) / (2 * h)])


def test_translational_mode_realises_the_commanded_velocity(arm):
    """J qdot = V exactly without damping; with the default damping d, to
    its bias of at most (d / sigma_min(J))^2 |V|."""
    v_A = np.array([0.05, -0.08, 0.1])
    twist = np.concatenate([np.zeros(3), R_AW.T @ v_A])  # the orientation held
    qdot = commanded_qdot(arm, v_A, translational=True, damping=EXACT)
    np.testing.assert_allclose(jacobian(arm, Q0) @ qdot, twist, atol=1e-12)
    np.testing.assert_allclose(twist_by_finite_differences(arm, Q0, qdot), twist, atol=1e-8)
    damped = commanded_qdot(arm, v_A, translational=True)
    sigma_min = np.linalg.svd(jacobian(arm, Q0), compute_uv=False)[-1]
    error = np.linalg.norm(jacobian(arm, Q0) @ damped - twist)
    assert 0.0 < error <= (1e-3 / sigma_min) ** 2 * np.linalg.norm(twist)


def test_only_the_approach_axis_is_executed_by_default(arm):
    qdot = commanded_qdot(arm, [0.2, -0.1, 0.05], damping=EXACT)
    np.testing.assert_array_equal(qdot, commanded_qdot(arm, [0.0, 0.0, 0.05], damping=EXACT))
    twist = np.concatenate([np.zeros(3), R_AW.T @ [0.0, 0.0, 0.05]])
    np.testing.assert_allclose(twist_by_finite_differences(arm, Q0, qdot), twist, atol=1e-8)
    # Down in the world: task z is world -z.
    assert twist_by_finite_differences(arm, Q0, qdot)[5] == pytest.approx(-0.05, abs=1e-8)


@pytest.mark.parametrize("translational", [False, True])
def test_the_held_directions_are_pulled_back_to_the_start_pose_at_hold_gain(arm,
                                                                            translational):
    """Away from the start pose, the commanded twist adds hold_gain times
    the pose error: the rotation back to the start orientation (always) and,
    without `translational`, the position error off the approach axis."""
    gain, v_z = 7.0, 0.03
    dq = np.random.default_rng(1).normal(0.0, 2e-3, 6)
    q = Q0 + dq
    qdot = commanded_qdot(arm, [0.0, 0.0, v_z], q=q, hold_gain=gain,
                          translational=translational, damping=EXACT)
    (R0, p0), (R, p) = tip_pose(arm, Q0), tip_pose(arm, q)
    w = gain * Rotation.from_matrix(R0 @ R.T).as_rotvec()
    held = np.diag([0.0, 0.0, 0.0] if translational else [1.0, 1.0, 0.0])
    v = R_AW.T @ (np.array([0.0, 0.0, v_z]) + gain * held @ R_AW @ (p0 - p))
    np.testing.assert_allclose(jacobian(arm, q) @ qdot, np.concatenate([w, v]), atol=1e-10)
    # Neither correction is negligible next to the tolerance.
    assert np.linalg.norm(w) > 1e-3
    assert translational or gain * np.linalg.norm(held @ R_AW @ (p0 - p)) > 1e-3


def test_joint_speed_limits_scale_the_whole_command(arm):
    """A command the joints cannot follow is scaled down as a whole: the
    fastest joint at its limit, the tool's twist still along the command."""
    v_A = np.array([0.0, 0.0, 20.0])
    qdot = commanded_qdot(arm, v_A, damping=EXACT)
    assert np.max(np.abs(qdot) / V_MAX) == pytest.approx(1.0, rel=1e-12)
    twist = jacobian(arm, Q0) @ qdot
    direction = np.concatenate([np.zeros(3), R_AW.T @ v_A / np.linalg.norm(v_A)])
    np.testing.assert_allclose(twist, np.linalg.norm(twist) * direction, atol=1e-8)
    assert np.linalg.norm(twist) < 20.0
    # Within the limits nothing is scaled.
    slow = commanded_qdot(arm, v_A / 1e3, damping=EXACT)
    assert np.max(np.abs(slow) / V_MAX) < 1.0
    np.testing.assert_allclose(jacobian(arm, Q0) @ slow, direction * 0.02, atol=1e-9)


@pytest.mark.parametrize("damping", [1e-3, 0.05])
def test_at_a_wrist_singularity_the_command_is_the_damped_least_squares_one(arm, damping):
    """wrist_2 at 0 (wrist_1 and wrist_3 aligned, J rank 5): the command is
    the minimiser of |J qdot - V|^2 + damping^2 |qdot|^2 (solved here as the
    stacked least-squares problem [J; damping I] qdot = [V; 0]), finite, at
    most |V| / (2 damping), the damping read from the Context."""
    q_singular = np.r_[Q_DOWN[:4], 0.0, 0.3]
    J = jacobian(arm, q_singular)
    assert np.linalg.svd(J, compute_uv=False)[-1] < 1e-12
    v_A = np.array([0.0, 0.0, 0.02])

    def set_damping(context):
        context.get_mutable_numeric_parameter(0).SetAtIndex(1, damping)

    qdot = commanded_qdot(arm, v_A, q=q_singular, q0=q_singular, context_setup=set_damping)
    V = np.concatenate([np.zeros(3), R_AW.T @ v_A])
    stacked = np.vstack([J, damping * np.eye(6)])
    want = np.linalg.lstsq(stacked, np.concatenate([V, np.zeros(6)]), rcond=None)[0]
    want /= max(1.0, np.max(np.abs(want) / V_MAX))
    assert np.all(np.isfinite(qdot))
    np.testing.assert_allclose(qdot, want, rtol=1e-8, atol=1e-12)
    assert np.linalg.norm(qdot) <= np.linalg.norm(V) / (2 * damping) + 1e-12


def test_the_joint_command_is_integrated_between_updates():
    """desired q(t) = q_n + (t - t_n) qdot_n, desired qdot = qdot_n; the
    update's q_n continues the command (not the measured q), t_n is the
    update's time; the first update at `offset`."""
    plant, instance, tool = ur10_with_tool()
    tip = plant.GetFrameByName("tip", tool)
    qdot0 = np.linspace(-0.1, 0.1, 6)
    offset = 0.002
    ik = SpeedlDifferentialIK(plant, instance, tip, R_AW, Q0, PERIOD, offset, qdot0=qdot0)
    simulator = Simulator(ik)
    context = simulator.get_mutable_context()
    ik.GetInputPort("velocity_command").FixValue(context, [0.0, 0.0, 0.05])
    measured = Q0 + 0.01  # the servo's lag: the measured q is not the command's
    ik.GetInputPort("robot_state").FixValue(context, np.concatenate([measured, np.zeros(6)]))
    simulator.AdvanceTo(0.001)  # before the first update: the initial command ramped
    np.testing.assert_allclose(ik.GetOutputPort("desired_state").Eval(context),
                               np.concatenate([Q0 + 0.001 * qdot0, qdot0]), atol=1e-15)
    simulator.AdvanceTo(0.005)
    sampler = ik.GetSubsystemByName("sampler")
    q_n, qdot_n, t_n = np.split(sampler.GetOutputPort("command").Eval(
        sampler.GetMyContextFromRoot(context)), [6, 12])
    assert t_n[0] == pytest.approx(offset, abs=1e-15)
    np.testing.assert_allclose(q_n, Q0 + offset * qdot0, atol=1e-15)
    assert not np.allclose(qdot_n, qdot0)
    np.testing.assert_allclose(ik.GetOutputPort("desired_state").Eval(context),
                               np.concatenate([q_n + (0.005 - offset) * qdot_n, qdot_n]),
                               atol=1e-15)
    simulator.AdvanceTo(offset + PERIOD + 1e-4)  # the second update, one period later
    _, _, t_next = np.split(sampler.GetOutputPort("command").Eval(
        sampler.GetMyContextFromRoot(context)), [6, 12])
    assert t_next[0] == pytest.approx(offset + PERIOD, abs=1e-15)
