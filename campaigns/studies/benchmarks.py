"""Speed measurements behind the speed study (campaigns/studies/speed.py):
figures, not timed tests."""

import cProfile
import pstats
import statistics
import time
from collections import defaultdict

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import LogVectorOutput, Multiplexer

from diagrams.implementations import python_references
from diagrams.run import simulate
from diagrams.scenario import overridden
from systems.point_mass_plant import PointMassPlant
from systems.thresholded_force_sensor import IdealThresholdedForceSensor


def realtime_factor(scenario, repeats=5):
    """Median over `repeats` runs of simulated time / wall time."""
    walls = [simulate(scenario)[2] for _ in range(repeats)]
    wall = statistics.median(walls)
    return {"median_wall_time_s": wall,
            "realtime_factor": scenario.simulation_duration / wall,
            "wall_times_s": walls}


def compiled_against_python(scenario, repeats=5):
    """The scenario's loop with the compiled systems (the default on the
    point mass and the UR10 station) and with the Python reference systems
    (diagrams.implementations.python_references), their runs interleaved:
    per implementation the median wall time, the real-time factor, the
    microseconds per plant step (time_step) and the estimator's cost per
    update (estimator_update_cost)."""
    walls = {"compiled": [], "python": []}
    for _ in range(repeats):
        walls["compiled"].append(simulate(scenario)[2])
        with python_references():
            walls["python"].append(simulate(scenario)[2])
    steps = int(round(scenario.simulation_duration / scenario.station.time_step))
    results = {}
    for which, times in walls.items():
        wall = statistics.median(times)
        if which == "python":
            with python_references():
                cost = estimator_update_cost(scenario)
        else:
            cost = estimator_update_cost(scenario)
        results[which] = {"median_wall_time_s": wall,
                          "realtime_factor": scenario.simulation_duration / wall,
                          "us_per_step": 1e6 * wall / steps, "steps": steps,
                          "wall_times_s": times, "estimator_update": cost}
    return results


def loop_bounds(scenario, repeats=5):
    """What bounds a loop: the median real-time factors of the scenario
    with the protective stop's check sampled once a second (safety.period =
    1 s, its largest), and with the estimator's update sampled once a
    second too (what remains is the plant, the sensor, the controller, the
    stop's alert, the loggers and the Simulator). The two variants' loops
    do less (no stop; no estimate, p_fd from the prior), not the same run
    faster: they are bounds on what removing each part can give, not
    results."""
    once = 1.0
    variants = {"without the stop's check": overridden(
                    scenario, f"{{safety: {{period: {once!r}}}}}"),
                "without the check and the estimator": overridden(
                    scenario, f"{{safety: {{period: {once!r}}}, estimator: {{period: {once!r}}}}}")}
    return {name: realtime_factor(s, repeats)["realtime_factor"] for name, s in variants.items()}


def estimator_update_cost(scenario, repeats=3):
    """Microseconds per estimator update on the contact samples of a run of
    the scenario, the loop's estimator (on a plane task the plane estimator)
    alone with its inputs fixed sample by sample.
    Returns the median and 90th percentile over updates (median of repeats)."""
    loop, logs, _ = simulate(scenario)
    # The loop's own estimator (on a plane task the plane estimator), alone.
    estimator = loop.diagram.GetSubsystemByName("estimator")
    period = scenario.estimator.period
    step = max(1, int(round(period / scenario.log_period)))
    t = logs["time"][::step]
    force = logs["measured_force"][::step]
    state = logs["state"][::step]
    contact = (np.linalg.norm(force, axis=1) > 0).astype(float)
    first = int(np.argmax(contact > 0))
    fd = np.asarray(scenario.controller.desired_force, float)
    per_update = []
    for _ in range(repeats):
        context = estimator.CreateDefaultContext()
        estimator.GetInputPort("desired_force").FixValue(context, fd)
        ports = [estimator.GetInputPort(n) for n in
                 ("measured_force", "contact", "measured_state")]
        times = []
        for n in range(first, len(t)):
            ports[0].FixValue(context, force[n])
            ports[1].FixValue(context, contact[n:n + 1])
            ports[2].FixValue(context, state[n])
            started = time.perf_counter()
            values = estimator.EvalUniquePeriodicDiscreteUpdate(context)
            times.append(time.perf_counter() - started)
            context.SetDiscreteState(values)
        per_update.append(times)
    runs = np.median(np.array(per_update), axis=0) * 1e6
    return {"median_us": float(np.median(runs)), "p90_us": float(np.percentile(runs, 90)),
            "updates": len(runs)}


def time_by_file(scenario):
    """Share of a profiled run's time spent in each project file's Python code
    (own time), and in Drake's C++ plus everything else."""
    profile = cProfile.Profile()
    profile.enable()
    simulate(scenario)
    profile.disable()
    stats = pstats.Stats(profile).stats
    total = sum(v[2] for v in stats.values())
    shares = defaultdict(float)
    for (filename, _, _), v in stats.items():
        key = filename.split("/")[-2] + "/" + filename.split("/")[-1] \
            if "/systems/" in filename else "drake C++, pybind and the rest"
        shares[key] += v[2] / total
    return dict(sorted(shares.items(), key=lambda kv: -kv[1]))


def numpy_reference_loop(scenario):
    """Wall time of the same point-mass loop (plant, thresholded sensor,
    controller with the true p_fd, no estimator) written as a tight numpy
    loop over 3-vectors: one vectorised contact force per step, the desired
    trajectory's p_d, p'_d, p''_d evaluated inline from their coefficients
    (Horner, all axes at once), the plant integrated semi-implicitly. The
    reference the Drake diagrams are measured against in the same run (the
    machines are shared and their speed varies)."""
    env, pm, cc, sc = (scenario.environment, scenario.station, scenario.controller,
                       scenario.sensor)
    k, b, pe = (np.asarray(x, float) for x in (env.stiffness, env.damping,
                                               env.surface_position))
    kp1, kd, kp2, bf, lam, bvmax, fd = (np.asarray(x, float) for x in (
        cc.kp1, cc.kd, cc.kp2, cc.bf, cc.virtual_damping_gain, cc.max_virtual_damping,
        cc.desired_force))
    degree = max([3] + [len(c) for c in scenario.task.approach.polynomial])
    # Coefficients per axis, highest power first, of p_d and its derivatives.
    c = np.zeros((3, degree))
    for i, row in enumerate(scenario.task.approach.polynomial):
        c[i, degree - len(row):] = np.asarray(row, float)[::-1]
    powers = np.arange(degree - 1, -1, -1.0)
    c1 = (c * powers)[:, :-1]
    c2 = (c1 * powers[1:])[:, :-1]
    dt, mass = pm.time_step, pm.mass
    p = np.asarray(pm.initial_position, float)
    v = np.asarray(pm.initial_velocity, float)
    pfd = pe + fd / k
    beta2 = sc.threshold ** 2
    steps = int(round(scenario.simulation_duration / dt))
    started = time.perf_counter()
    for n in range(steps):
        t = n * dt
        f = np.where(p > pe, np.maximum(k * (p - pe) + b * v, 0.0), 0.0)
        if f @ f <= beta2:
            pd, vd, ad = c[:, 0].copy(), c1[:, 0].copy(), c2[:, 0].copy()
            for j in range(1, degree):
                pd = pd * t + c[:, j]
                if j < degree - 1:
                    vd = vd * t + c1[:, j]
                if j < degree - 2:
                    ad = ad * t + c2[:, j]
            fc = mass * ad - kp1 * (p - pd) - kd * (v - vd)
        else:
            fc = fd + kp2 * (fd - f) - (bf + np.minimum(lam * np.abs(p - pfd), bvmax)) * v
        v = v + dt * (fc - f) / mass
        p = p + dt * v
    return time.perf_counter() - started


class _IdleController(LeafSystem):
    """The controller's shape with nothing computed: one 3-vector output, a
    Python calc that reads every input (sizes `inputs`)."""

    def __init__(self, inputs):
        super().__init__()
        self._in = [self.DeclareVectorInputPort(f"u{i}", n) for i, n in enumerate(inputs)]
        self.DeclareVectorOutputPort("y", 3, self._calc,
                                     prerequisites_of_calc={self.all_input_ports_ticket()})

    def _calc(self, context, output):
        values = [port.Eval(context).tolist() for port in self._in]
        output.set_value(np.array(values[0][:3]))


def python_loop_floor(time_step=2e-4, duration=3.0, repeats=5):
    """Real-time factor (median of `repeats`) of a diagram with the point-mass
    loop's shape and a do-nothing Python controller: the point-mass plant and
    the noise-free sensor (both C++) every time_step, a controller that is a
    Python calc reading its inputs, a multiplexed logger every step. The
    most a loop with a Python controller can reach on this machine at this
    moment."""
    builder = DiagramBuilder()
    plant = builder.AddSystem(PointMassPlant([1e4] * 3, [10.0] * 3, [0.05] * 3,
                                             time_step=time_step))
    sensor = builder.AddSystem(IdealThresholdedForceSensor(5.0))
    controller = builder.AddSystem(_IdleController([6, 3, 1]))
    builder.Connect(plant.GetOutputPort("contact_force"), sensor.get_input_port(0))
    builder.Connect(plant.GetOutputPort("state"), controller.get_input_port(0))
    for j in range(2):
        builder.Connect(sensor.get_output_port(j), controller.get_input_port(1 + j))
    builder.Connect(controller.get_output_port(0), plant.get_input_port(0))
    mux = builder.AddSystem(Multiplexer([6, 3, 3, 3]))
    for j, port in enumerate((plant.GetOutputPort("state"), plant.GetOutputPort("contact_force"),
                              sensor.get_output_port(0), controller.get_output_port(0))):
        builder.Connect(port, mux.get_input_port(j))
    LogVectorOutput(mux.get_output_port(), builder, time_step)
    diagram = builder.Build()
    walls = []
    for _ in range(repeats):
        simulator = Simulator(diagram)
        simulator.Initialize()
        started = time.perf_counter()
        simulator.AdvanceTo(duration)
        walls.append(time.perf_counter() - started)
    wall = statistics.median(walls)
    return {"median_wall_time_s": wall, "realtime_factor": duration / wall,
            "us_per_step": 1e6 * wall * time_step / duration}
