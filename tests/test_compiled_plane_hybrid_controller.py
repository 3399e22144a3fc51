"""The compiled plane controller (systems.compiled.PlaneHybridController)
against the Python PlaneHybridController it mirrors: every output the same
double, sample by sample on random inputs (both modes, explicit and
implicit damping), and over the tilted-plane tasks' closed loops."""

import numpy as np
import pytest

import campaigns.studies.tilted_plane as tilted_plane
import diagrams.tasks as tasks
from diagrams.scenario import load_scenario
from systems import compiled
from systems.plane_hybrid_controller import PlaneHybridController
from test_compiled_hybrid_controller import periodic_update, same_bits

GAINS = dict(mass=2.3, kp1=100.3, kd=10.3, kp2=5.1, bf=1.1, lam=1e4 + 0.3, bv_max=50.3)
INPUTS = (("measured_state", 6), ("measured_force", 3), ("contact", 1), ("desired_state", 9),
          ("desired_force", 3), ("surface_normal", 3), ("virtual_desired_position", 3),
          ("estimate_started", 3))
OPTIONS = {
    "force": {},
    "speed": {"period": 0.008, "initial_velocity": [0.1, 0.0, 0.03], "offset": 1e-3},
    "speed-implicit": {"period": 0.008, "implicit_damping": True},
}


def random_inputs(rng):
    """One sample of every input over six decades, NaN and inf readings and
    NaN p_fd mixed in, contact in 60 % of samples."""
    values = {}
    for name, size in INPUTS:
        x = rng.normal(size=size) * rng.choice([1e-3, 1.0, 1e3])
        if name == "contact":
            x = np.array([float(rng.random() < 0.6)])
        elif name == "estimate_started":
            x = (rng.random(3) < 0.7).astype(float)
        elif name in ("measured_force", "virtual_desired_position"):
            x[rng.random(3) < 0.1] = np.nan
            x[rng.random(3) < 0.03] = np.inf
        values[name] = x
    return values


@pytest.mark.parametrize("options", list(OPTIONS.values()), ids=list(OPTIONS))
def test_every_output_equals_the_python_controllers_bit_for_bit(options):
    rng = np.random.default_rng(1)
    options = {**GAINS, **options}
    python, cxx = PlaneHybridController(**options), compiled.PlaneHybridController(**options)
    contexts = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    ports = ("control_force", "mode") + (("velocity_command",) if python.period > 0 else ())
    for _ in range(600):
        values = random_inputs(rng)
        outputs = []
        for system, context in zip((python, cxx), contexts):
            for name, value in values.items():
                system.GetInputPort(name).FixValue(context, value)
            if system.period > 0:
                context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context))
            outputs.append([system.GetOutputPort(p).Eval(context).copy() for p in ports])
        for a, b in zip(*outputs):
            assert same_bits(a, b), (values, a, b)


@pytest.mark.parametrize("options", list(OPTIONS.values()), ids=list(OPTIONS))
def test_same_ports_state_events_and_attributes(options):
    python = PlaneHybridController(**GAINS, **options)
    cxx = compiled.PlaneHybridController(**GAINS, **options)
    for kind in ("input", "output"):
        count = getattr(python, f"num_{kind}_ports")()
        assert getattr(cxx, f"num_{kind}_ports")() == count
        for i in range(count):
            a, b = (getattr(s, f"get_{kind}_port")(i) for s in (python, cxx))
            assert (a.get_name(), a.size()) == (b.get_name(), b.size())
    pc, cc = python.CreateDefaultContext(), cxx.CreateDefaultContext()
    assert pc.num_discrete_state_groups() == cc.num_discrete_state_groups()
    if python.period > 0:
        assert same_bits(pc.get_discrete_state_vector().CopyToVector(),
                         cc.get_discrete_state_vector().CopyToVector())
    assert periodic_update(python) == periodic_update(cxx)
    for name in GAINS:
        assert getattr(cxx, name) == getattr(python, name)


def test_bad_options_are_refused_as_by_the_python_controller():
    with pytest.raises(ValueError, match="mass"):
        compiled.PlaneHybridController(**{**GAINS, "mass": 0.0})


SHORT = "{simulation_duration: 1.6, task: {settle_time: 0.3, slide_distance: 0.015}}"


@pytest.mark.parametrize("name, text, run", [
    ("point_mass_tilted_plane", SHORT, tilted_plane.run_task),
    ("ur10_tilted_plate", "{simulation_duration: 1.0}", tilted_plane.run_ur10_task),
], ids=["point-mass", "ur10"])
@pytest.mark.usefixtures("python_loop")
def test_closed_loop_logs_equal_the_python_controllers(monkeypatch, name, text, run):
    scenario = load_scenario(name, text)
    python = run(scenario, keep_logs=True)["logs"]
    monkeypatch.setattr(tasks, "PlaneHybridController", compiled.PlaneHybridController)
    cxx = run(scenario, keep_logs=True)["logs"]
    assert set(python) == set(cxx)
    for key in python:
        assert same_bits(python[key], cxx[key]), key
