"""The cylinder's normal under a point carried by a body, alone: unit,
perpendicular to the axis, out of it, and along the radius through the
point (the point minus its distance to the axis along the normal lies on
the axis), at random poses of a free body and random cylinders."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import DiagramBuilder

from systems.cylinder_normal import CylinderNormal

P_BC = np.array([0.01, -0.02, 0.15])  # the ball's centre on the body


def free_body():
    builder = DiagramBuilder()
    plant = builder.AddSystem(MultibodyPlant(0.0))
    body = plant.AddRigidBody("probe", SpatialInertia.SolidSphereWithMass(0.1, 0.01))
    plant.Finalize()
    return builder, plant, body


def normal_at(pose, axis_point, axis_direction):
    builder, plant, body = free_body()
    system = builder.AddSystem(CylinderNormal(plant, body, P_BC, axis_point, axis_direction))
    builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant.SetFreeBodyPose(plant.GetMyMutableContextFromRoot(context), body, pose)
    return system.GetOutputPort("normal").Eval(system.GetMyContextFromRoot(context)).copy()


vectors = st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3).map(np.array)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(rpy=vectors, position=vectors, axis_point=vectors, direction=vectors)
def test_the_normal_is_the_radius_through_the_point(rpy, position, axis_point, direction):
    if np.linalg.norm(direction) < 0.1:
        return
    pose = RigidTransform(RollPitchYaw(3.0 * rpy), position)
    p = pose @ P_BC
    a = direction / np.linalg.norm(direction)
    distance = np.linalg.norm(np.cross(p - axis_point, a))  # to the axis
    if distance < 1e-3:
        return  # on the axis the radius has no direction
    n = normal_at(pose, axis_point, direction)  # the axis direction as given, not unit
    assert np.linalg.norm(n) == pytest.approx(1.0, abs=1e-12)
    assert n @ a == pytest.approx(0.0, abs=1e-12)
    foot = p - distance * n  # out of the cylinder: the point is `distance` along n
    np.testing.assert_allclose(np.cross(foot - axis_point, a), 0.0, atol=1e-12)


def test_a_horizontal_cylinder_under_a_point_above_it():
    pose = RigidTransform([0.3, 5.0, 0.4] - P_BC)  # the ball's centre at (0.3, 5, 0.4)
    n = normal_at(pose, [0.0, 0.0, 0.0], [0.0, -2.0, 0.0])
    np.testing.assert_allclose(n, [0.6, 0.0, 0.8], atol=1e-15)


def test_the_axis_direction_must_be_a_nonzero_3_vector():
    builder, plant, body = free_body()
    for direction in ([0.0, 0.0, 0.0], [1.0, 0.0]):
        with pytest.raises(ValueError, match="axis_direction"):
            CylinderNormal(plant, body, P_BC, [0.0, 0.0, 0.0], direction)
