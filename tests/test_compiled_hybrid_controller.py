"""The compiled controller (systems.compiled.HybridController) against the
Python HybridController it mirrors: every output the same double, sample by
sample on random inputs (both gain schedules, both modes) and over closed
loops."""

import math

import numpy as np
import pytest

import diagrams.tasks as tasks
from diagrams.run import simulate
from diagrams.scenario import load_scenario
from systems import compiled
from systems.hybrid_controller import HybridController
from test_symbolic_hybrid_controller import GAINS, random_inputs

OPTIONS = {
    "force": {},
    "guarded": {"max_approach_speed": [0.05, math.inf, 0.2]},
    "speed": {"period": 0.008, "initial_velocity": [0.1, 0.0, 0.03]},
    "speed-offset": {"period": 0.008, "offset": 1e-3},
    "speed-implicit": {"period": 0.008, "implicit_damping": True},
    "estimate": {"gain_schedule": "estimate", "schedule_period": 2e-4},
    "speed-estimate": {"period": 0.008, "implicit_damping": True, "gain_schedule": "estimate"},
    "estimate-contact-speed": {"gain_schedule": "estimate", "schedule_period": 2e-4,
                               "max_contact_speed": 0.05, "force_step": [10.0, 20.0, 50.0]},
}


def same_bits(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("options", list(OPTIONS.values()), ids=list(OPTIONS))
def test_every_output_equals_the_python_controllers_bit_for_bit(options):
    rng = np.random.default_rng(0)
    options = {**GAINS, **options}
    python, cxx = HybridController(**options), compiled.HybridController(**options)
    contexts = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    ports = ("control_force", "mode") + (("velocity_command",) if python.period > 0 else ())
    for _ in range(300):
        values = random_inputs(rng)
        outputs = []
        for system, context in zip((python, cxx), contexts):
            for name, value in values.items():
                system.GetInputPort(name).FixValue(context, value)
            if system.period > 0:
                context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context))
            outputs.append([system.GetOutputPort(p).Eval(context).copy() for p in ports]
                           + [context.get_discrete_state_vector().CopyToVector()
                              if system.period > 0 else np.zeros(0)])
        for a, b in zip(*outputs):
            assert same_bits(a, b), (a, b)


@pytest.mark.parametrize("period", [0.0, 0.008])
def test_same_ports_parameters_state_and_events(period):
    python = HybridController(period=period, offset=period / 4, **GAINS)
    cxx = compiled.HybridController(period=period, offset=period / 4, **GAINS)
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert pc.num_numeric_parameter_groups() == cc.num_numeric_parameter_groups() == 2
    for i in range(2):
        assert same_bits(pc.get_numeric_parameter(i).value(),
                         cc.get_numeric_parameter(i).value())
    assert pc.num_discrete_state_groups() == cc.num_discrete_state_groups() == (period > 0)
    if period > 0:
        assert same_bits(pc.get_discrete_state_vector().CopyToVector(),
                         cc.get_discrete_state_vector().CopyToVector())
    assert periodic_update(python) == periodic_update(cxx)


def periodic_update(system):
    """(period, offset) of a system's one periodic discrete update, or None."""
    event = system.GetUniquePeriodicDiscreteUpdateAttribute()
    return None if event is None else (event.period_sec(), event.offset_sec())


def test_bad_options_are_refused_as_by_the_python_controller():
    with pytest.raises(ValueError, match="mass"):
        compiled.HybridController(**{**GAINS, "mass": 0.0})
    with pytest.raises(ValueError, match="gain_schedule"):
        compiled.HybridController(**GAINS, gain_schedule="other")


@pytest.mark.parametrize("name, text", [
    ("paper_sim1", "{simulation_duration: 1.0}"),
    ("paper_sim1", "{controller: {gain_schedule: estimate}, simulation_duration: 1.0}"),
    ("paper_sim1", "{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3, "
                   "dropout_probability: 0.02, dropout_mode: nan}, simulation_duration: 1.0}"),
    ("ur10_aluminium_plate", "{simulation_duration: 1.5}"),
], ids=["sim1", "sim1-estimate", "sim1-noisy-nan-dropouts", "ur10-plate"])
@pytest.mark.usefixtures("python_loop")
def test_closed_loop_logs_equal_the_python_controllers(monkeypatch, name, text):
    """The loop with the compiled controller and with the Python one: every
    logged signal identical."""
    scenario = load_scenario(name, text)
    monkeypatch.setattr(tasks, "make_hybrid_controller",
                        lambda **options: HybridController(**options))
    _, python_logs, _ = simulate(scenario)
    monkeypatch.setattr(tasks, "make_hybrid_controller", compiled.HybridController)
    _, cxx_logs, _ = simulate(scenario)
    assert set(cxx_logs) == set(python_logs)
    for key in python_logs:
        assert same_bits(cxx_logs[key], python_logs[key]), key
