#!/usr/bin/env python3
"""Microseconds per step of the point-mass loop (plant, thresholded sensor,
hybrid controller with the true p_fd, no estimator: numpy_reference_loop's
loop) five ways, medians of interleaved repeats in one run: the compiled
LeafSystems (systems.compiled), the Python LeafSystems they mirror (the
sensor and the controller; the plant is the symbolic one), the symbolic
systems evaluated in C++ that the loop runs by default, the plain C++ loop
(systems.compiled.reference_loop_run) and the numpy loop.

  python scripts/compiled_speed.py [SCENARIO] [--duration S] [--repeats N]

Every Drake variant's final state is checked equal to the compiled one's.
"""

import argparse
import os
import statistics
import sys
import time

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

import numpy as np  # noqa: E402
from pydrake.systems.analysis import Simulator  # noqa: E402
from pydrake.systems.framework import DiagramBuilder  # noqa: E402
from pydrake.systems.primitives import ConstantVectorSource, TrajectorySource  # noqa: E402

from diagrams.benchmarks import numpy_reference_loop  # noqa: E402
from diagrams.tasks import desired_trajectory  # noqa: E402
from diagrams.scenario import PointMass, ScenarioError, load_scenario  # noqa: E402
from systems import compiled  # noqa: E402
from systems.hybrid_controller import HybridController  # noqa: E402
from systems.point_mass_plant import PointMassPlant  # noqa: E402
from systems.symbolic_hybrid_controller import SymbolicHybridController  # noqa: E402
from systems.thresholded_force_sensor import (IdealThresholdedForceSensor,  # noqa: E402
                                              ThresholdedForceSensor)

VARIANTS = {
    "compiled LeafSystems": (compiled.PointMassPlant, compiled.ThresholdedForceSensor,
                             compiled.HybridController),
    "Python LeafSystems": (PointMassPlant, ThresholdedForceSensor, HybridController),
    "symbolic systems": (PointMassPlant, IdealThresholdedForceSensor, SymbolicHybridController),
}


def loop(scenario, plant_type, sensor_type, controller_type):
    """The diagram of the loop and its plant."""
    env, pm, cc, sc = (scenario.environment, scenario.station, scenario.controller,
                       scenario.sensor)
    builder = DiagramBuilder()
    plant = builder.AddSystem(plant_type(
        env.stiffness, env.damping, env.surface_position, mass=pm.mass,
        initial_position=pm.initial_position, initial_velocity=pm.initial_velocity,
        time_step=pm.time_step))
    sensor = builder.AddSystem(sensor_type(sc.threshold))
    controller = builder.AddSystem(controller_type(
        mass=cc.mass, kp1=cc.kp1, kd=cc.kd, kp2=cc.kp2, bf=cc.bf, lam=cc.virtual_damping_gain,
        bv_max=cc.max_virtual_damping))
    k, pe, fd = (np.broadcast_to(np.asarray(x, float), (3,))
                 for x in (env.stiffness, env.surface_position, cc.desired_force))
    constants = {"desired_force": fd, "virtual_desired_position": pe + fd / k,
                 "has_estimate": np.ones(3), "estimate_started": np.ones(3),
                 "stiffness": k, "damping": np.broadcast_to(np.asarray(env.damping, float), (3,))}
    for name, value in constants.items():
        source = builder.AddSystem(ConstantVectorSource(np.array(value)))
        builder.Connect(source.get_output_port(), controller.GetInputPort(name))
    trajectory = builder.AddSystem(TrajectorySource(desired_trajectory(
        scenario.task.approach.polynomial, scenario.simulation_duration + 1.0),
        output_derivative_order=2))
    builder.Connect(trajectory.get_output_port(), controller.GetInputPort("desired_state"))
    builder.Connect(plant.GetOutputPort("contact_force"), sensor.GetInputPort("force"))
    builder.Connect(plant.GetOutputPort("state"), controller.GetInputPort("measured_state"))
    builder.Connect(sensor.GetOutputPort("measured_force"),
                    controller.GetInputPort("measured_force"))
    builder.Connect(sensor.GetOutputPort("contact"), controller.GetInputPort("contact"))
    builder.Connect(controller.GetOutputPort("control_force"),
                    plant.GetInputPort("control_force"))
    return builder.Build(), plant


def drake_run(scenario, types):
    """(wall time of AdvanceTo, the final [p, p'])."""
    diagram, plant = loop(scenario, *types)
    simulator = Simulator(diagram)
    plant.initialize_context(plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()))
    simulator.Initialize()
    started = time.perf_counter()
    simulator.AdvanceTo(scenario.simulation_duration)
    wall = time.perf_counter() - started
    return wall, plant.GetOutputPort("state").Eval(
        plant.GetMyContextFromRoot(simulator.get_context())).copy()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="paper_sim1")
    parser.add_argument("--duration", type=float, default=3.0)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    if not args.duration > 0:
        parser.exit(2, "compiled_speed.py: --duration must be > 0\n")
    if not args.repeats >= 1:
        parser.exit(2, "compiled_speed.py: --repeats must be >= 1\n")
    try:
        scenario = load_scenario(args.scenario, f"{{simulation_duration: {args.duration}}}")
    except ScenarioError as error:
        parser.exit(2, f"compiled_speed.py: {error}\n")
    if not isinstance(scenario.station, PointMass):
        parser.exit(2, f"compiled_speed.py: scenario must be a point-mass one "
                       f"(got {args.scenario!r}, station {scenario.station})\n")
    steps = int(round(scenario.simulation_duration / scenario.station.time_step))
    walls = {name: [] for name in (*VARIANTS, "plain C++ loop", "numpy loop")}
    finals = {}
    for _ in range(args.repeats):
        for name, types in VARIANTS.items():
            wall, finals[name] = drake_run(scenario, types)
            walls[name].append(wall)
        walls["plain C++ loop"].append(compiled.reference_loop_run(scenario)[0])
        walls["numpy loop"].append(numpy_reference_loop(scenario))
    reference = finals["compiled LeafSystems"]
    for name, final in finals.items():
        if not np.array_equal(final, reference):
            print(f"compiled_speed.py: {name}'s final state differs from the compiled one's",
                  file=sys.stderr)
            return 1
    print(f"{args.scenario}, {steps} steps of {scenario.station.time_step * 1e3:g} ms, "
          f"median of {args.repeats}, microseconds per step:")
    for name, values in walls.items():
        print(f"  {name:22s} {1e6 * statistics.median(values) / steps:8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
