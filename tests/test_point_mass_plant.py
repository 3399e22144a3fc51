"""The point-mass plant alone: eq. (1) with a unilateral Kelvin-Voigt surface."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from systems.point_mass_plant import PointMassPlant, kelvin_voigt_force


def test_kelvin_voigt_force_is_unilateral():
    assert kelvin_voigt_force(100.0, 10.0, 0.0, -0.01, 1.0) == 0.0  # outside
    assert kelvin_voigt_force(100.0, 10.0, 0.0, 0.01, 0.2) == pytest.approx(3.0)
    assert kelvin_voigt_force(100.0, 10.0, 0.0, 0.01, -1.0) == 0.0  # would pull


def simulate(force, t_end, **kwargs):
    builder = DiagramBuilder()
    plant = builder.AddSystem(PointMassPlant(**kwargs))
    src = builder.AddSystem(ConstantVectorSource(np.asarray(force, float)))
    builder.Connect(src.get_output_port(), plant.GetInputPort("control_force"))
    diagram = builder.Build()
    sim = Simulator(diagram)
    sim.AdvanceTo(t_end)
    ctx = plant.GetMyContextFromRoot(sim.get_context())
    return (plant.GetOutputPort("state").Eval(ctx),
            plant.GetOutputPort("contact_force").Eval(ctx))


def test_free_motion_under_constant_force():
    x, f = simulate([2.0, 0.0, -1.0], 0.5, stiffness=[1e4] * 3, damping=[0.0] * 3,
                    surface_position=[10.0] * 3, mass=2.0, time_step=1e-4, substeps=1)
    np.testing.assert_allclose(x[3:], [0.5, 0.0, -0.25], rtol=1e-9)  # v = F t / M
    np.testing.assert_allclose(x[:3], [0.125, 0.0, -0.0625], rtol=2e-3)  # F t^2 / 2M
    np.testing.assert_array_equal(f, [0.0, 0.0, 0.0])


def test_settles_where_the_surface_balances_the_push():
    k = np.array([1e3, 2e3, 5e3])
    pe = np.array([0.01, 0.02, 0.03])
    fc = np.array([5.0, 10.0, 20.0])
    x, f = simulate(fc, 5.0, stiffness=k, damping=[50.0] * 3, surface_position=pe,
                    mass=1.0, time_step=2e-4, substeps=2)
    np.testing.assert_allclose(x[:3], pe + fc / k, rtol=1e-6)
    np.testing.assert_allclose(f, fc, rtol=1e-6)


def test_bad_steps_are_refused():
    with pytest.raises(ValueError, match="time_step"):
        PointMassPlant([1.0] * 3, [0.0] * 3, [0.0] * 3, time_step=0.0)
