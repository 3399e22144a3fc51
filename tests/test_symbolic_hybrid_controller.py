"""The C++-evaluated controller against the Python HybridController it
replaces in the loop: bit for bit, sample by sample and over short runs."""

import math

import numpy as np
import pytest

import diagrams.tasks as tasks
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems.hybrid_controller import HybridController
from systems.symbolic_hybrid_controller import (INPUTS, SymbolicHybridController,
                                                make_hybrid_controller)

# Gains with no special values (0, 1), so that a sum evaluated in another
# order would round differently somewhere in the samples below.
GAINS = dict(mass=2.3, kp1=[100.3, 200.7, 300.1], kd=[10.3, 20.1, 30.7],
             kp2=[5.1, 0.63, 7.7], bf=[1.1, 2.3, 3.7], lam=[1e4 + 0.3, 3e3, 1e4],
             bv_max=[50.3, 50.0, 47.0])


def random_inputs(rng):
    """One sample of every input, over six decades, with NaN readings and
    NaN virtual desired positions mixed in, contact in 60 % of samples."""
    values = {}
    for name, size in INPUTS:
        x = rng.normal(size=size) * rng.choice([1e-3, 1.0, 1e3])
        if name == "contact":
            x = np.array([float(rng.random() < 0.6)])
        elif name in ("has_estimate", "estimate_started"):
            x = (rng.random(3) < 0.7).astype(float)
        elif name in ("measured_force", "virtual_desired_position"):
            x[rng.random(3) < 0.1] = np.nan
        elif name == "stiffness":
            x = np.abs(x) * 1e3
        elif name == "damping":
            x = np.abs(x)
        values[name] = x
    return values


@pytest.mark.parametrize("options", [
    {},
    {"max_approach_speed": [0.05, math.inf, 0.2]},
    {"period": 0.008, "initial_velocity": [0.1, 0.0, 0.03]},
    {"period": 0.008, "implicit_damping": True},
    {"gain_schedule": "estimate", "schedule_period": 2e-4},
    {"period": 0.008, "implicit_damping": True, "gain_schedule": "estimate"},
    {"gain_schedule": "estimate", "schedule_period": 2e-4, "max_contact_speed": 0.05,
     "force_step": [10.0, 20.0, 50.0]},
], ids=["force", "guarded", "speed", "speed-implicit", "estimate", "speed-estimate",
        "estimate-contact-speed"])
def test_every_output_equals_the_python_controllers_bit_for_bit(options):
    """Random inputs, sample after sample (the speed mode's state carried
    on): F_c, mode and the velocity command are the same doubles."""
    rng = np.random.default_rng(0)
    options = {**GAINS, **options}
    python, cxx = HybridController(**options), SymbolicHybridController(**options)
    contexts = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    ports = ("control_force", "mode") + (("velocity_command",) if python.period > 0 else ())
    samples = 200 if options.get("gain_schedule") == "estimate" else 600
    for _ in range(samples):
        values = random_inputs(rng)
        outputs = []
        for system, context in zip((python, cxx), contexts):
            for name, value in values.items():
                system.GetInputPort(name).FixValue(context, value)
            if system.period > 0:
                context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context))
            outputs.append([system.GetOutputPort(p).Eval(context).copy() for p in ports])
        for a, b in zip(*outputs):
            np.testing.assert_array_equal(a, b)


def test_same_ports_as_the_python_controller():
    for period in (0.0, 0.008):
        python = HybridController(period=period, **GAINS)
        cxx = SymbolicHybridController(period=period, **GAINS)
        for kind in ("Input", "Output"):
            count = getattr(python, f"num_{kind.lower()}_ports")()
            assert getattr(cxx, f"num_{kind.lower()}_ports")() == count
            for i in range(count):
                a = getattr(python, f"get_{kind.lower()}_port")(i)
                b = getattr(cxx, f"Get{kind}Port")(a.get_name())
                assert b.size() == a.size(), a.get_name()


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{simulation_duration: 1.0}"),
    ("paper_sim1", "{controller: {gain_schedule: estimate}, simulation_duration: 1.0}"),
    ("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3, "
                   "dropout_probability: 0.02, dropout_mode: nan}, simulation_duration: 1.0}"),
    ("ur10_aluminium_plate", "{simulation_duration: 1.5}"),
], ids=["sim1", "sim1-estimate", "sim1-noisy-nan-dropouts", "ur10-plate"])
@pytest.mark.usefixtures("python_loop")
def test_closed_loop_logs_equal_the_python_controllers(monkeypatch, name, text):
    """The loop as built (the C++ controller) and the same loop with the
    Python HybridController: every logged signal identical."""
    scenario = load_scenario(name, text)
    _, cxx_logs, _ = simulate(scenario)
    monkeypatch.setattr(tasks, "make_hybrid_controller",
                        lambda **options: HybridController(**options))
    _, python_logs, _ = simulate(scenario)
    assert set(cxx_logs) == set(python_logs)
    for key in python_logs:
        np.testing.assert_array_equal(np.asarray(cxx_logs[key]), np.asarray(python_logs[key]),
                                      err_msg=key)


def test_a_nonzero_offset_keeps_the_python_controller():
    assert isinstance(make_hybrid_controller(**GAINS, offset=1e-3), HybridController)
    assert isinstance(make_hybrid_controller(**GAINS), SymbolicHybridController)
    with pytest.raises(ValueError, match="offset"):
        SymbolicHybridController(**GAINS, period=0.008, offset=1e-3)


def test_bad_gains_are_refused_as_by_the_python_controller():
    with pytest.raises(ValueError, match="mass"):
        SymbolicHybridController(**{**GAINS, "mass": 0.0})
