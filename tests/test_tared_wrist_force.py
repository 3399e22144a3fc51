"""The tared wrist force alone on the UR10 and its tool: the tool's weight
and inertia are taken out of the weld's reaction (free motion reads zero,
in any configuration, speed and acceleration), the environment's force on
the probe comes out as the probe's force on the environment in the task
frame, and a discrete plant reads zero until its first step."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from scipy.spatial.transform import Rotation

from systems.tared_wrist_force import TaredWristForce, WristForceParameters
from ur10_arm import Q_DOWN, ur10_with_tool

R_AW = np.diag([1.0, -1.0, -1.0])
G = 9.81
# models/tool.sdf's probe: 0.12 kg, its centre of mass 41.5 mm along its axis.
PROBE_MASS, PROBE_COM = 0.12, [0.0, 0.0, 0.0415]


def wrist_on_ur10(time_step=0.0, R_AW=R_AW):
    builder = DiagramBuilder()
    plant, arm, tool = ur10_with_tool(time_step, builder)
    probe = plant.GetBodyByName("probe", tool)
    wrist = builder.AddSystem(TaredWristForce(plant, plant.GetJointByName("probe_mount", tool),
                                              probe, R_AW))
    for name in ("reaction_forces", "body_poses", "body_spatial_velocities",
                 "body_spatial_accelerations"):
        builder.Connect(getattr(plant, f"get_{name}_output_port")(), wrist.GetInputPort(name))
    return builder.Build(), plant, arm, tool, wrist


def push(plant, tool, force_W, torque_W=(0.0, 0.0, 0.0)):
    """The environment's force (and torque) on the probe, at its tip (world)."""
    probe = plant.GetBodyByName("probe", tool)
    applied = ExternallyAppliedSpatialForce()
    applied.body_index = probe.index()
    applied.p_BoBq_B = plant.GetFrameByName("tip", tool).GetFixedPoseInBodyFrame().translation()
    applied.F_Bq_W = SpatialForce(np.asarray(torque_W, float), np.asarray(force_W, float))
    return [applied]


def arm_contexts(diagram, plant, wrist, q, v, u, applied):
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, q)
    plant.SetVelocities(plant_context, v)
    plant.get_actuation_input_port().FixValue(plant_context, u)
    plant.get_applied_spatial_force_input_port().FixValue(plant_context, applied)
    return context, plant_context, wrist.GetMyContextFromRoot(context)


@pytest.fixture(scope="module")
def continuous():
    return wrist_on_ur10()


def test_the_parameters_are_the_probe_s_mass_and_centre_of_mass(continuous):
    diagram, plant, arm, tool, wrist = continuous
    prm = WristForceParameters(wrist.CreateDefaultContext().get_numeric_parameter(0).value())
    assert prm.mass == pytest.approx(PROBE_MASS)  # the weld's child only, not the sensor
    assert [prm.com_x, prm.com_y, prm.com_z] == pytest.approx(PROBE_COM)
    assert [prm.gravity_x, prm.gravity_y, prm.gravity_z] == [0.0, 0.0, -G]
    with pytest.raises(ValueError, match="child body"):
        TaredWristForce(plant, plant.GetJointByName("probe_mount", tool),
                        plant.GetBodyByName("sensor", tool), R_AW)


states = st.tuples(*(st.floats(-1.0, 1.0) for _ in range(18)))


@settings(max_examples=12, deadline=None, derandomize=True)
@given(state=states)
def test_a_tool_in_free_motion_reads_zero(continuous, state):
    """No environment: whatever the arm does (configuration, speed, torques
    accelerating it), the weld carries only the probe's weight and inertia,
    and the tared force is zero."""
    diagram, plant, arm, tool, wrist = continuous
    q, v, u = (np.asarray(state[6 * i:6 * i + 6]) for i in range(3))
    q = Q_DOWN + q
    v, u = 2.0 * v, 50.0 * u
    context, plant_context, wrist_context = arm_contexts(diagram, plant, wrist, q, v, u, [])
    np.testing.assert_allclose(wrist.GetOutputPort("force").Eval(wrist_context), 0.0,
                               atol=1e-9)


@settings(max_examples=12, deadline=None, derandomize=True)
@given(state=states, force=st.tuples(*(st.floats(-100.0, 100.0) for _ in range(6))),
       rotation=st.integers(0, 2 ** 31))
def test_the_environment_force_is_read_in_the_task_frame(continuous, state, force, rotation):
    """The environment pushes the probe with F (and a torque): the output is
    the probe's force on the environment, -F, in the task frame A, for any
    rotation R_AW (the parameter, set in the Context) and any motion."""
    diagram, plant, arm, tool, wrist = continuous
    R = Rotation.random(random_state=rotation).as_matrix()
    q, v, u = (np.asarray(state[6 * i:6 * i + 6]) for i in range(3))
    F, torque = np.asarray(force[:3]), 0.1 * np.asarray(force[3:])
    context, _, _ = arm_contexts(diagram, plant, wrist, Q_DOWN + q, 2.0 * v, 50.0 * u,
                                 push(plant, tool, F, torque))
    wrist_context = wrist.GetMyMutableContextFromRoot(context)
    prm = wrist_context.get_mutable_numeric_parameter(0)
    prm.SetFromVector(np.concatenate([prm.value()[:-9], R.reshape(-1)]))
    np.testing.assert_allclose(wrist.GetOutputPort("force").Eval(wrist_context), -R @ F,
                               atol=1e-8)


def test_the_tare_is_the_probe_held_still():
    """The arm at rest against gravity, the probe pressed: the weld's
    reaction is the press plus the probe's weight; the tared reading is the
    press alone, positive along task z when the probe presses down."""
    diagram, plant, arm, tool, wrist = wrist_on_ur10()
    scratch = plant.CreateDefaultContext()
    plant.SetPositions(scratch, Q_DOWN)
    F = np.array([0.0, 0.0, 30.0])  # the surface pushes the probe up (world z)
    tip = plant.GetFrameByName("tip", tool)
    J = plant.CalcJacobianTranslationalVelocity(scratch, JacobianWrtVariable.kV, tip,
                                                np.zeros(3), plant.world_frame(),
                                                plant.world_frame())
    hold = -plant.CalcGravityGeneralizedForces(scratch) - J.T @ F
    context, plant_context, wrist_context = arm_contexts(
        diagram, plant, wrist, Q_DOWN, np.zeros(6), hold, push(plant, tool, F))
    vdot = plant.EvalTimeDerivatives(plant_context).CopyToVector()[6:]
    np.testing.assert_allclose(vdot, 0.0, atol=1e-9)  # held still
    np.testing.assert_allclose(wrist.GetOutputPort("force").Eval(wrist_context),
                               [0.0, 0.0, 30.0], atol=1e-9)
    mount = plant.GetJointByName("probe_mount", tool)
    raw = plant.get_reaction_forces_output_port().Eval(plant_context)[mount.index()]
    X_WB = plant.GetBodyByName("probe", tool).body_frame().CalcPoseInWorld(plant_context)
    R_WJc = X_WB.rotation() @ mount.frame_on_child().GetFixedPoseInBodyFrame().rotation()
    # The weld holds the probe against the press and its weight.
    np.testing.assert_allclose(R_WJc @ raw.translational(), -F + [0.0, 0.0, PROBE_MASS * G],
                               atol=1e-9)


def test_a_discrete_plant_reads_zero_until_its_first_step_then_the_force():
    """Before the first step the sampled outputs are zero: no reading. After
    it, -F in A, to the step's own inconsistency: the reaction is the
    step's, the probe's pose the one after it, turned by at most |w| h."""
    time_step = 1e-3
    diagram, plant, arm, tool, wrist = wrist_on_ur10(time_step)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, Q_DOWN)
    plant.get_actuation_input_port().FixValue(plant_context, np.zeros(6))
    F = np.array([5.0, -3.0, 40.0])
    plant.get_applied_spatial_force_input_port().FixValue(plant_context, push(plant, tool, F))
    force = wrist.GetOutputPort("force")
    wrist_context = wrist.GetMyContextFromRoot(context)
    np.testing.assert_array_equal(force.Eval(wrist_context), 0.0)
    probe = plant.GetBodyByName("probe", tool).index()
    for n in range(1, 6):  # falling under gravity and the push, unheld
        simulator.AdvanceTo(n * time_step)
        w = plant.get_body_spatial_velocities_output_port().Eval(plant_context)[
            probe].rotational()
        assert np.linalg.norm(w) > 0.0
        error = np.linalg.norm(force.Eval(wrist_context) + R_AW @ F)
        assert error <= np.linalg.norm(F) * np.linalg.norm(w) * time_step
