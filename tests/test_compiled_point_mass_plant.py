"""The compiled point-mass plant (systems.compiled.PointMassPlant) against
the symbolic PointMassPlant it mirrors: every step the same doubles, in each
regime and across contact, and over closed loops; and the speed benchmark's
plain C++ loop against the same loop in Python floats."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput

import diagrams.point_mass_station as point_mass_station
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems import compiled
from systems.point_mass_plant import PointMassPlant
from test_compiled_hybrid_controller import same_bits

SURFACES = [
    dict(stiffness=[5e4, 1e4, 500.0], damping=[20.0, 10.0, 10.0],
         surface_position=[0.001, 0.002, 0.0005], mass=1.0),
    dict(stiffness=[1e3, 2.3e4, 7.7e3], damping=[0.0, 3.3, 41.0],
         surface_position=[0.0, -0.013, 0.07], mass=2.7, viscous_friction=[0.0, 1.3, 0.2],
         time_step=1e-3),
]


@pytest.mark.parametrize("surface", range(len(SURFACES)))
def test_every_step_equals_the_symbolic_plants_bit_for_bit(surface):
    """From random states near the surfaces (inside, outside, pushed and
    pulled) under random forces: the same next state and contact force."""
    rng = np.random.default_rng(surface)
    kwargs = SURFACES[surface]
    python, cxx = PointMassPlant(**kwargs), compiled.PointMassPlant(**kwargs)
    point_mass = python.GetSubsystemByName("point_mass")
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    inner = python.GetMutableSubsystemContext(point_mass, pc)
    pe = np.asarray(kwargs["surface_position"])
    crossings = 0
    for _ in range(1500):
        d = rng.normal(0.0, 1e-3, 3) * rng.choice([1.0, 1e-2], 3)
        x = np.concatenate([pe + d, rng.normal(0.0, 0.2, 3)])
        force = rng.normal(0.0, 20.0, 3)
        inner.SetDiscreteState(x)
        cc.SetDiscreteState(x)
        python.get_input_port(0).FixValue(pc, force)
        cxx.get_input_port(0).FixValue(cc, force)
        a = point_mass.EvalUniquePeriodicDiscreteUpdate(inner).value()
        b = cxx.EvalUniquePeriodicDiscreteUpdate(cc).value()
        assert same_bits(a, b), (x, force)
        assert same_bits(python.GetOutputPort("contact_force").Eval(pc),
                         cxx.GetOutputPort("contact_force").Eval(cc))
        crossings += np.any((d > 0) != (a[:3] - pe > 0))
    assert crossings > 20  # the steps that enter or leave contact were exercised


def log(plant, force, t_end):
    builder = DiagramBuilder()
    plant = builder.AddSystem(plant)
    source = builder.AddSystem(ConstantVectorSource(np.asarray(force, float)))
    builder.Connect(source.get_output_port(), plant.GetInputPort("control_force"))
    loggers = [LogVectorOutput(plant.GetOutputPort(name), builder, 2e-4)
               for name in ("state", "contact_force")]
    simulator = Simulator(builder.Build())
    plant.initialize_context(plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()))
    simulator.AdvanceTo(t_end)
    return [logger.FindLog(simulator.get_context()).data() for logger in loggers]


def test_a_push_into_the_surfaces_and_back_is_the_symbolic_plants():
    kwargs = dict(SURFACES[0], initial_velocity=[0.1, 0.05, 0.02],
                  initial_position=[-0.001, 0.0, 0.0])
    for force in ([50.0, 10.0, 2.0], [-3.0, -1.0, -0.5]):
        for a, b in zip(log(PointMassPlant(**kwargs), force, 0.2),
                        log(compiled.PointMassPlant(**kwargs), force, 0.2)):
            assert same_bits(a, b)


def test_same_ports_events_and_attributes():
    python, cxx = PointMassPlant(**SURFACES[1]), compiled.PointMassPlant(**SURFACES[1])
    for kind in ("Input", "Output"):
        count = getattr(python, f"num_{kind.lower()}_ports")()
        assert getattr(cxx, f"num_{kind.lower()}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind.lower()}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    event = cxx.GetUniquePeriodicDiscreteUpdateAttribute()
    assert (event.period_sec(), event.offset_sec()) == (1e-3, 0.0)
    for name in ("stiffness", "damping", "surface_position", "viscous_friction"):
        assert list(getattr(cxx, name)) == getattr(python, name)
    assert (cxx.mass, cxx.time_step) == (python.mass, python.time_step)
    assert same_bits(cxx.initial_state, python.initial_state)


def test_bad_steps_are_refused_as_by_the_symbolic_plant():
    with pytest.raises(ValueError, match="time_step"):
        compiled.PointMassPlant([1.0] * 3, [0.0] * 3, [0.0] * 3, time_step=0.0)
    with pytest.raises(ValueError, match="mass"):
        compiled.PointMassPlant([1.0] * 3, [0.0] * 3, [0.0] * 3, mass=-1.0)


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{simulation_duration: 1.0}"),
    ("paper_sim2", "{simulation_duration: 1.0}"),
    ("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3, "
                   "dropout_probability: 0.02, dropout_mode: nan}, simulation_duration: 1.0}"),
], ids=["sim1", "sim2", "sim1-noisy-nan-dropouts"])
@pytest.mark.usefixtures("python_loop")
def test_closed_loop_logs_equal_the_symbolic_plants(monkeypatch, name, text):
    scenario = load_scenario(name, text)
    _, python_logs, _ = simulate(scenario)
    monkeypatch.setattr(point_mass_station, "PointMassPlant", compiled.PointMassPlant)
    _, cxx_logs, _ = simulate(scenario)
    assert set(cxx_logs) == set(python_logs)
    for key in python_logs:
        assert same_bits(cxx_logs[key], python_logs[key]), key


def python_float_loop(scenario):
    """numpy_reference_loop's equations in plain Python floats, axis by
    axis, the squared norm summed x, y, z: the final [p, p']."""
    env, pm, cc, sc = (scenario.environment, scenario.station, scenario.controller,
                       scenario.sensor)
    k, b, pe, kp1, kd, kp2, bf, lam, bvmax, fd = (
        np.broadcast_to(np.asarray(x, float), (3,)).tolist() for x in (
            env.stiffness, env.damping, env.surface_position, cc.kp1, cc.kd, cc.kp2, cc.bf,
            cc.virtual_damping_gain, cc.max_virtual_damping, cc.desired_force))
    poly = [[float(a) for a in row] for row in scenario.task.approach.polynomial]
    dt, mass = pm.time_step, pm.mass
    p, v = [float(x) for x in pm.initial_position], [float(x) for x in pm.initial_velocity]
    pfd = [pe[i] + fd[i] / k[i] for i in range(3)]
    for n in range(int(round(scenario.simulation_duration / dt))):
        t = n * dt
        f = [max(k[i] * (p[i] - pe[i]) + b[i] * v[i], 0.0) if p[i] > pe[i] else 0.0
             for i in range(3)]
        free = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] <= sc.threshold ** 2
        for i in range(3):
            if free:
                c = [0.0] * (max(3, max(map(len, poly))) - len(poly[i])) + poly[i][::-1]
                pd = vd = ad = 0.0
                degree = len(c)
                pd, vd, ad = c[0], c[0] * (degree - 1), c[0] * (degree - 1) * (degree - 2)
                for j in range(1, degree):
                    pd = pd * t + c[j]
                    if j < degree - 1:
                        vd = vd * t + c[j] * (degree - 1 - j)
                    if j < degree - 2:
                        ad = ad * t + c[j] * (degree - 1 - j) * (degree - 2 - j)
                fc = mass * ad - kp1[i] * (p[i] - pd) - kd[i] * (v[i] - vd)
            else:
                fc = fd[i] + kp2[i] * (fd[i] - f[i]) - (
                    bf[i] + min(lam[i] * abs(p[i] - pfd[i]), bvmax[i])) * v[i]
            v[i] = v[i] + dt * (fc - f[i]) / mass
            p[i] = p[i] + dt * v[i]
    return np.array(p + v)


@pytest.mark.parametrize("name", ["paper_sim1", "paper_sim2"])
def test_the_plain_loop_is_the_same_loop_in_python_floats(name):
    scenario = load_scenario(name, "{simulation_duration: 1.0}")
    wall, state = compiled.reference_loop_run(scenario)
    assert wall > 0 and np.all(np.isfinite(state))
    assert same_bits(state, python_float_loop(scenario))
    # It pressed on a surface: the loop ran its force branch.
    assert np.any(state[:3] > np.asarray(scenario.environment.surface_position))
