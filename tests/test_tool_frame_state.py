"""The tool frame's [p, p'] alone on the UR10: against MultibodyPlant's own
kinematics of the point (its position, and its velocity by the Jacobian and
by finite differences of the position) at random configurations and
speeds, in a task frame set in the Context."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder
from scipy.spatial.transform import Rotation

from systems.tool_frame_state import ToolFrameParameters, ToolFrameState
from ur10_arm import Q_DOWN, ur10_with_tool

R_AW = np.diag([1.0, -1.0, -1.0])


@pytest.fixture(scope="module")
def tool_state():
    builder = DiagramBuilder()
    plant, arm, tool = ur10_with_tool(builder=builder)
    probe = plant.GetBodyByName("probe", tool)
    p_BT = plant.GetFrameByName("tip", tool).GetFixedPoseInBodyFrame().translation()
    system = builder.AddSystem(ToolFrameState(plant, probe, p_BT, R_AW))
    builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(),
                    system.GetInputPort("body_spatial_velocities"))
    return builder.Build(), plant, tool, system


def point_position(plant, context, frame, p_BT, q):
    plant.SetPositions(context, q)
    return plant.CalcPointsPositions(context, frame, p_BT, plant.world_frame())[:, 0]


def test_the_tip_of_the_station_s_tool(tool_state):
    """At the reference configuration the tip points straight down: its
    velocity along task z is down in the world (models/README.md)."""
    diagram, plant, tool, system = tool_state
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, Q_DOWN)
    tip = plant.GetFrameByName("tip", tool)
    J = plant.CalcJacobianTranslationalVelocity(plant_context, JacobianWrtVariable.kV, tip,
                                                np.zeros(3), plant.world_frame(),
                                                plant.world_frame())
    v = np.linalg.lstsq(J, [0.0, 0.0, -0.1], rcond=None)[0]  # world down at 0.1 m/s
    plant.SetVelocities(plant_context, v)
    state = system.GetOutputPort("state").Eval(system.GetMyContextFromRoot(context))
    np.testing.assert_allclose(state[:3], R_AW @ tip.CalcPoseInWorld(plant_context)
                               .translation(), atol=1e-14)
    np.testing.assert_allclose(state[3:], [0.0, 0.0, 0.1], atol=1e-12)


@settings(max_examples=15, deadline=None, derandomize=True)
@given(q=st.lists(st.floats(-np.pi, np.pi), min_size=6, max_size=6),
       v=st.lists(st.floats(-2.0, 2.0), min_size=6, max_size=6),
       p_BT=st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3),
       rotation=st.integers(0, 2 ** 31))
def test_position_and_velocity_of_any_point_in_any_task_frame(tool_state, q, v, p_BT,
                                                              rotation):
    diagram, plant, tool, system = tool_state
    q, v, p_BT = (np.asarray(x, float) for x in (q, v, p_BT))
    R = Rotation.random(random_state=rotation).as_matrix()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, q)
    plant.SetVelocities(plant_context, v)
    system_context = system.GetMyMutableContextFromRoot(context)
    system_context.get_mutable_numeric_parameter(0).SetFromVector(
        np.concatenate([p_BT, R.reshape(-1)]))
    assert ToolFrameParameters(system_context.get_numeric_parameter(0).value()).p_BT_z == \
        p_BT[2]
    state = system.GetOutputPort("state").Eval(system_context)

    scratch = plant.CreateDefaultContext()
    frame = plant.GetBodyByName("probe", tool).body_frame()
    p_WT = point_position(plant, scratch, frame, p_BT, q)
    np.testing.assert_allclose(state[:3], R @ p_WT, atol=1e-12)
    plant.SetPositions(scratch, q)
    J = plant.CalcJacobianTranslationalVelocity(scratch, JacobianWrtVariable.kQDot, frame,
                                                p_BT, plant.world_frame(), plant.world_frame())
    np.testing.assert_allclose(state[3:], R @ J @ v, atol=1e-12)
    h = 1e-6  # qdot = v for the arm's revolute joints
    v_fd = (point_position(plant, scratch, frame, p_BT, q + h * v)
            - point_position(plant, scratch, frame, p_BT, q - h * v)) / (2 * h)
    np.testing.assert_allclose(state[3:], R @ v_fd, atol=1e-7)
