"""Gravity compensation alone on the UR10: its torques hold the arm at rest
(the plant's forward dynamics give zero acceleration, and a simulated arm
at rest stays there), they are -CalcGravityGeneralizedForces, and they are
sampled and held."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from systems.gravity_compensation import GravityCompensation
from ur10_arm import Q_DOWN, ur10_with_tool

PERIOD = 0.008
CONFIGURATIONS = [Q_DOWN, Q_DOWN + [0.3, 0.4, -0.6, 0.2, 0.5, -0.7],
                  np.array([1.0, -0.8, 1.9, -2.5, 0.4, 3.0])]


@pytest.fixture(scope="module")
def arm():
    return ur10_with_tool()


def compensation(plant, instance, q, state):
    """The held torques after the sampler's first update, the arm measured
    at `state`."""
    system = GravityCompensation(plant, instance, q, PERIOD)
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    system.GetInputPort("robot_state").FixValue(context, state)
    simulator.AdvanceTo(PERIOD / 2)
    return system.GetOutputPort("actuation").Eval(context).copy()


@pytest.mark.parametrize("q", CONFIGURATIONS)
def test_the_torques_hold_the_arm_at_rest(arm, q):
    plant, instance, tool = arm
    u = compensation(plant, instance, Q_DOWN, np.concatenate([q, np.zeros(6)]))
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, instance, q)
    plant.get_actuation_input_port(instance).FixValue(context, u)
    vdot = plant.EvalTimeDerivatives(context).CopyToVector()[6:]
    np.testing.assert_allclose(vdot, 0.0, atol=1e-9)
    # Without them it falls; the opposite sign falls twice as fast.
    plant.get_actuation_input_port(instance).FixValue(context, np.zeros(6))
    falling = plant.EvalTimeDerivatives(context).CopyToVector()[6:]
    assert np.linalg.norm(falling) > 1.0
    plant.get_actuation_input_port(instance).FixValue(context, -u)
    np.testing.assert_allclose(plant.EvalTimeDerivatives(context).CopyToVector()[6:],
                               2 * falling, rtol=1e-9, atol=1e-9)
    # As documented: -tau_g(q), whatever the arm's speed.
    np.testing.assert_allclose(u, -plant.CalcGravityGeneralizedForces(context), rtol=1e-12)
    moving = compensation(plant, instance, Q_DOWN, np.concatenate([q, np.full(6, 1.5)]))
    np.testing.assert_array_equal(moving, u)


def test_the_torques_start_at_q0_and_are_held_between_samples(arm):
    plant, instance, tool = arm
    q0, q1, q2 = CONFIGURATIONS
    system = GravityCompensation(plant, instance, q0, PERIOD, offset=0.002)
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    port = system.GetInputPort("robot_state")
    port.FixValue(context, np.concatenate([q1, np.zeros(6)]))
    actuation = system.GetOutputPort("actuation")
    at = [compensation(plant, instance, Q_DOWN, np.concatenate([q, np.zeros(6)]))
          for q in (q0, q1, q2)]
    np.testing.assert_array_equal(actuation.Eval(context), at[0])
    simulator.AdvanceTo(0.001)  # before the first sample, at the offset
    np.testing.assert_array_equal(actuation.Eval(context), at[0])
    simulator.AdvanceTo(0.003)
    np.testing.assert_array_equal(actuation.Eval(context), at[1])
    port.FixValue(context, np.concatenate([q2, np.zeros(6)]))
    simulator.AdvanceTo(0.002 + PERIOD - 1e-4)  # held until the next sample
    np.testing.assert_array_equal(actuation.Eval(context), at[1])
    simulator.AdvanceTo(0.002 + PERIOD + 1e-4)
    np.testing.assert_array_equal(actuation.Eval(context), at[2])


def test_a_compensated_arm_at_rest_stays_at_rest():
    """A discrete plant (the station's kind), no servo but the compensation,
    released at rest in a pose where gravity pulls hard: it does not move."""
    builder = DiagramBuilder()
    plant, instance, tool = ur10_with_tool(1e-3, builder)
    q = CONFIGURATIONS[1]
    gravity = builder.AddSystem(GravityCompensation(plant, instance, q, 1e-3))
    builder.Connect(plant.get_state_output_port(instance), gravity.GetInputPort("robot_state"))
    builder.Connect(gravity.GetOutputPort("actuation"), plant.get_actuation_input_port(instance))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    plant_context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    plant.SetPositions(plant_context, instance, q)
    simulator.AdvanceTo(0.5)
    np.testing.assert_allclose(plant.GetPositions(plant_context, instance), q, atol=1e-9)
    np.testing.assert_allclose(plant.GetVelocities(plant_context, instance), 0.0, atol=1e-9)
