"""The UR10 station's compiled systems (systems.compiled: the tool frame's
state, the tared wrist force, speedl's sampler, the gravity compensation,
the contact force on the probe) against the Python systems they mirror, fed
the same inputs: the plant's outputs along a run of the station with the
Python systems (the approach, the contact and the press), every output and
update the same to the bit; speedl's sampler also with the translational
mode, random commands, a random hold gain and damping, and at a wrist
singularity."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from diagrams.implementations import python_references
from diagrams.scenario import load_scenario
from diagrams.ur10_station import R_AW, Ur10Station
from systems import _drake_systems, compiled
from systems.contact_force_on_body import ContactForceOnBody
from systems.gravity_compensation import GravityCompensation
from systems.speedl_differential_ik import SpeedlSampler
from systems.tared_wrist_force import TaredWristForce
from systems.tool_frame_state import ToolFrameState
from test_compiled_hybrid_controller import same_bits

PLANT_PORTS = ("reaction_forces", "body_poses", "body_spatial_velocities",
               "body_spatial_accelerations", "contact_results")


@pytest.fixture(scope="module")
def run():
    """The plate station (Python systems) pressing at -0.05 m/s along task z:
    its plant, tool, q0 and, every 2 ms over 0.6 s, the plant's outputs and
    the arm's state (abstract values copied)."""
    with python_references():
        station = Ur10Station(load_scenario("ur10_aluminium_plate"))
    builder = DiagramBuilder()
    builder.AddSystem(station)
    command = builder.AddSystem(ConstantVectorSource([0.0, 0.0, 0.05]))
    builder.Connect(command.get_output_port(), station.GetInputPort("velocity_command"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    station.initialize(simulator.get_mutable_context())
    plant = station.plant
    samples = []
    for t in np.arange(0.002, 0.6, 0.002):
        simulator.AdvanceTo(t)
        context = plant.GetMyContextFromRoot(simulator.get_context())
        outputs = {name: getattr(plant, f"get_{name}_output_port")().Eval(context)
                   for name in PLANT_PORTS}
        copied = {name: plant.GetOutputPort(name).Allocate() for name in PLANT_PORTS}
        for name, value in outputs.items():
            copied[name].set_value(value)
        samples.append((t, copied,
                        plant.get_state_output_port(station.arm).Eval(context).copy()))
    contact = [s for s in samples
               if s[1]["contact_results"].get_value().num_hydroelastic_contacts()]
    assert len(contact) > 20 and len(contact) < len(samples)  # approach and press
    return station, samples


def outputs(system, port, inputs, samples):
    context = system.CreateDefaultContext()
    values = []
    for _, copied, _ in samples:
        for name in inputs:
            system.GetInputPort(name).FixValue(context, copied[name].get_value())
        values.append(system.GetOutputPort(port).Eval(context).copy())
    return np.array(values)


def test_the_compiled_systems_are_compiled(run):
    station, _ = run
    plant, tool = station.plant, station.tool
    probe = plant.GetBodyByName("probe", tool)
    for system in (compiled.ToolFrameState(plant, probe, np.zeros(3), R_AW),
                   compiled.ContactForceOnBody(plant, probe),
                   compiled.GravityCompensation(plant, station.arm, station.q0, 0.002)):
        assert type(system).__module__ == _drake_systems.__name__


def test_the_tool_frame_state_is_the_python_one(run):
    station, samples = run
    plant, tool = station.plant, station.tool
    probe = plant.GetBodyByName("probe", tool)
    p_BT = plant.GetFrameByName("tip", tool).GetFixedPoseInBodyFrame().translation()
    R = np.array([[0.0, 0.6, -0.8], [1.0, 0.0, 0.0], [0.0, -0.8, -0.6]])
    for p, R_AW_case in ((p_BT, R_AW), ([0.01, -0.02, 0.3], R)):
        python, cxx = (outputs(kind(plant, probe, p, R_AW_case), "state",
                               ("body_poses", "body_spatial_velocities"), samples)
                       for kind in (ToolFrameState, compiled.ToolFrameState))
        assert same_bits(python, cxx)
        assert np.ptp(python[:, 5]) > 0.01  # it moved


def test_the_tared_wrist_force_is_the_python_one(run):
    station, samples = run
    plant, tool = station.plant, station.tool
    probe = plant.GetBodyByName("probe", tool)
    weld = plant.GetJointByName("probe_mount", tool)
    inputs = PLANT_PORTS[:4]
    for R, g in ((R_AW, (0.0, 0.0, -9.81)), (np.eye(3)[[2, 0, 1]], (0.3, -0.1, -9.7))):
        python, cxx = (outputs(kind(plant, weld, probe, R, g), "force", inputs, samples)
                       for kind in (TaredWristForce, compiled.TaredWristForce))
        assert same_bits(python, cxx)
        assert np.abs(python).max() > 5.0  # it pressed
    # Before the plant's first step its sampled outputs read zero: so does
    # the force (and not the tool's weight).
    fresh = plant.CreateDefaultContext()
    unstepped = [(0.0, {name: plant.GetOutputPort(name).Eval(fresh) for name in inputs},
                  None)]
    for name in inputs:
        unstepped[0][1][name] = type("Held", (), {"get_value": lambda self, v=unstepped[0][1][
            name]: v})()
    for kind in (TaredWristForce, compiled.TaredWristForce):
        force = outputs(kind(plant, weld, probe, R_AW), "force", inputs, unstepped)
        assert same_bits(force, np.zeros((1, 3)))


def test_the_contact_force_is_the_python_one(run):
    station, samples = run
    plant = station.plant
    probe = plant.GetBodyByName("probe", station.tool)
    env = plant.GetBodyByName("plate") if plant.HasBodyNamed("plate") else None
    bodies = [probe] + ([env] if env is not None else [])
    for body in bodies:
        python, cxx = (outputs(kind(plant, body), "force", ("contact_results",), samples)
                       for kind in (ContactForceOnBody, compiled.ContactForceOnBody))
        assert same_bits(python, cxx)
        assert np.abs(python).max() > 5.0


def updates(system, samples, set_inputs):
    context = system.CreateDefaultContext()
    values = []
    for n, (t, _, arm_state) in enumerate(samples):
        context.SetTime(t)
        set_inputs(system, context, n, arm_state)
        values.append(system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(0)
                      .value().copy())
        context.SetDiscreteState(0, values[-1])
    return np.array(values)


def test_the_gravity_compensation_is_the_python_one(run):
    station, samples = run
    plant, arm = station.plant, station.arm

    def set_inputs(system, context, n, arm_state):
        system.GetInputPort("robot_state").FixValue(context, arm_state)

    python, cxx = (updates(kind(plant, arm, station.q0, 0.002), samples, set_inputs)
                   for kind in (GravityCompensation, compiled.GravityCompensation))
    assert same_bits(python, cxx)
    assert same_bits(GravityCompensation(plant, arm, station.q0, 0.002).CreateDefaultContext()
                     .get_discrete_state(0).value(),
                     compiled.GravityCompensation(plant, arm, station.q0, 0.002)
                     .CreateDefaultContext().get_discrete_state(0).value())


@pytest.mark.parametrize("translational", [False, True], ids=["approach", "translational"])
@pytest.mark.parametrize("settings", [
    dict(), dict(hold_gain=37.5, damping=0.02), dict(hold_gain=0.3, damping=1e-5)],
    ids=["defaults", "stiff-hold", "light-damping"])
def test_speedl_s_sampler_is_the_python_one(run, translational, settings):
    station, samples = run
    plant, arm, tool = station.plant, station.arm, station.tool
    tip = plant.GetFrameByName("tip", tool)
    rng = np.random.default_rng(len(settings) + 2 * translational)
    commands = rng.normal(scale=0.2, size=(len(samples), 3))
    commands[::5] *= 30.0  # beyond the joints' limits: scaled down
    qdot0 = rng.normal(size=6)

    def set_inputs(system, context, n, arm_state):
        system.GetInputPort("velocity_command").FixValue(context, commands[n])
        system.GetInputPort("robot_state").FixValue(context, arm_state)

    python, cxx = (updates(kind(plant, arm, tip, R_AW, station.q0, 0.002, 0.0005,
                                qdot0=qdot0, translational=translational, **settings),
                           samples, set_inputs)
                   for kind in (SpeedlSampler, compiled.SpeedlSampler))
    assert same_bits(python, cxx)
    limits = plant.GetVelocityUpperLimits()
    assert (np.abs(python[:, 6:12]) / limits).max() > 0.999  # some were scaled down


def test_speedl_s_sampler_at_a_wrist_singularity_is_the_python_one(run):
    """Wrist 2 at zero: J J^T is singular but for the damping."""
    station, _ = run
    plant, arm, tool = station.plant, station.arm, station.tool
    tip = plant.GetFrameByName("tip", tool)
    q = np.array(station.q0)
    q[4] = 0.0
    samples = [(0.002 * n, None, np.concatenate([q + 1e-4 * n, np.zeros(6)]))
               for n in range(1, 30)]

    def set_inputs(system, context, n, arm_state):
        system.GetInputPort("velocity_command").FixValue(context, [0.01, -0.02, 0.05])
        system.GetInputPort("robot_state").FixValue(context, arm_state)

    python, cxx = (updates(kind(plant, arm, tip, R_AW, station.q0, 0.002, 0.0, damping=1e-3),
                           samples, set_inputs)
                   for kind in (SpeedlSampler, compiled.SpeedlSampler))
    assert same_bits(python, cxx)
