"""The point-mass plant alone: eq. (1) with a unilateral Kelvin-Voigt surface."""

import numpy as np
import pytest
from pydrake.symbolic import Variable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from systems.point_mass_plant import PointMassPlant, kelvin_voigt_force


def test_kelvin_voigt_force_is_unilateral():
    p, v = Variable("p"), Variable("v")
    force = kelvin_voigt_force(100.0, 10.0, 0.0, p, v)

    def at(pv, vv):
        return force.Evaluate({p: pv, v: vv})
    assert at(-0.01, 1.0) == 0.0  # outside
    assert at(0.01, 0.2) == pytest.approx(3.0)
    assert at(0.01, -1.0) == 0.0  # would pull


def simulate(force, t_end, **kwargs):
    builder = DiagramBuilder()
    plant = builder.AddSystem(PointMassPlant(**kwargs))
    src = builder.AddSystem(ConstantVectorSource(np.asarray(force, float)))
    builder.Connect(src.get_output_port(), plant.GetInputPort("control_force"))
    diagram = builder.Build()
    sim = Simulator(diagram)
    plant.initialize_context(plant.GetMyMutableContextFromRoot(sim.get_mutable_context()))
    sim.AdvanceTo(t_end)
    ctx = plant.GetMyContextFromRoot(sim.get_context())
    return (plant.GetOutputPort("state").Eval(ctx),
            plant.GetOutputPort("contact_force").Eval(ctx))


def test_free_motion_under_constant_force():
    x, f = simulate([2.0, 0.0, -1.0], 0.5, stiffness=[1e4] * 3, damping=[0.0] * 3,
                    surface_position=[10.0] * 3, mass=2.0, time_step=1e-4)
    np.testing.assert_allclose(x[3:], [0.5, 0.0, -0.25], rtol=1e-9)  # v = F t / M
    np.testing.assert_allclose(x[:3], [0.125, 0.0, -0.0625], rtol=2e-3)  # F t^2 / 2M
    np.testing.assert_array_equal(f, [0.0, 0.0, 0.0])


def test_settles_where_the_surface_balances_the_push():
    k = np.array([1e3, 2e3, 5e3])
    pe = np.array([0.01, 0.02, 0.03])
    fc = np.array([5.0, 10.0, 20.0])
    x, f = simulate(fc, 5.0, stiffness=k, damping=[50.0] * 3, surface_position=pe,
                    mass=1.0, time_step=2e-4)
    np.testing.assert_allclose(x[:3], pe + fc / k, rtol=1e-6)
    np.testing.assert_allclose(f, fc, rtol=1e-6)


def test_bad_steps_are_refused():
    with pytest.raises(ValueError, match="time_step"):
        PointMassPlant([1.0] * 3, [0.0] * 3, [0.0] * 3, time_step=0.0)


def test_exact_within_a_regime_and_accurate_across_contact():
    # A constant push from free flight into the surfaces and to rest: the 0.2 ms
    # plant matches a 2 us reference (the crossing step is split where it
    # crosses).
    kw = dict(stiffness=[5e4, 1e4, 500.0], damping=[20.0, 10.0, 10.0],
              surface_position=[0.001, 0.002, 0.0005], mass=1.0,
              initial_velocity=[0.1, 0.05, 0.02])
    coarse = simulate([50.0, 10.0, 2.0], 0.05, time_step=2e-4, **kw)
    fine = simulate([50.0, 10.0, 2.0], 0.05, time_step=2e-6, **kw)
    np.testing.assert_allclose(coarse[0][:3], fine[0][:3], atol=1e-6)  # 1 um
    np.testing.assert_allclose(coarse[1], fine[1], rtol=1e-3, atol=0.05)


def test_zoh_matrices_solve_the_spring_damper_exactly():
    from scipy.integrate import solve_ivp

    from systems.point_mass_plant import zoh_matrices
    k, b, m, t, fc = 2e4, 15.0, 1.5, 2e-4, 30.0
    m00, m01, m10, m11, g0, g1 = zoh_matrices(k, b, m, t)
    x0 = np.array([1e-3, -0.05])
    ref = solve_ivp(lambda _, x: [x[1], (fc - k * x[0] - b * x[1]) / m], (0, t), x0,
                    rtol=1e-12, atol=1e-15).y[:, -1]
    np.testing.assert_allclose([m00 * x0[0] + m01 * x0[1] + g0 * fc,
                                m10 * x0[0] + m11 * x0[1] + g1 * fc], ref, rtol=1e-8)


def test_trapezoid_step_is_second_order():
    # The rule integrates the parts of a step split at a contact crossing:
    # its one-step error is O(h^3), halving h divides it by 8.
    from systems.point_mass_plant import exact_step, trapezoid_step
    k, b, m, fc, x0 = 5e4, 20.0, 1.0, 30.0, (1e-3, -0.05)
    errors = []
    for h in (2e-4, 1e-4):
        exact = np.array(exact_step(*x0, fc, k, b, m, h))
        errors.append(np.abs(np.array(trapezoid_step(*x0, fc, k, b, m, h)) - exact).max())
    assert 7.0 < errors[0] / errors[1] < 9.0
    # and it is exact at rest
    np.testing.assert_allclose(trapezoid_step(fc / k, 0.0, fc, k, b, m, 1e-3), (fc / k, 0.0),
                               atol=1e-15)


def test_a_lone_step_into_contact_is_split_at_the_crossing():
    # One 1 ms step from 0.1 mm outside at 0.2 m/s (crossing at 0.5 ms): the
    # split step's velocity is a hundredth, its position half as far from
    # the exact solution as those of the unsplit ones (free, or pressing,
    # throughout).
    from scipy.integrate import solve_ivp

    from systems.point_mass_plant import axis_step, exact_step
    k, b, m, h, d0, v0 = 5e4, 20.0, 1.0, 1e-3, -1e-4, 0.2

    def rhs(_, x):
        f = max(k * x[0] + b * x[1], 0.0) if x[0] > 0 else 0.0
        return [x[1], -f / m]
    ref = solve_ivp(rhs, (0, h), [d0, v0], rtol=1e-11, atol=1e-14, max_step=1e-6).y[:, -1]
    d, v = Variable("d"), Variable("v")
    step = [e.Evaluate({d: d0, v: v0}) for e in axis_step(d, v, 0.0, k, b, 0.0, m, h)]
    split_error = np.abs(np.array(step) - ref)
    for kk in (0.0, k):
        whole_error = np.abs(np.array(exact_step(d0, v0, 0.0, kk, b if kk else 0.0, m, h))
                             - ref)
        assert np.all(split_error < [0.5, 0.01] * whole_error), (split_error, whole_error)
