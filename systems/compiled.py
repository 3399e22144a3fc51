"""The loop's systems compiled in C++ (systems/_native/, the module
systems._drake_systems built against the installed drake wheel by
setup.py), each with the ports, state, parameters and periodic events of the
Python system it mirrors, which is its reference (tests/test_compiled_*.py).
The point-mass loop builds them (diagrams/implementations.py); elsewhere one
line swaps one in, e.g. `from systems.compiled import PointMassPlant`.

Drake's C++ ABI is that of one commit: importing this module checks that
the installed drake is the one the module's headers came from and refuses
with one line naming both otherwise.
"""

import importlib
import time
from pathlib import Path

import numpy as np
import pydrake
from pydrake.symbolic import Variable

import systems.bfgs_impedance_estimator as bfgs
import systems.contact_force_on_body as contact_force_on_body
import systems.cumulative_impedance_estimator as cumulative
import systems.gravity_compensation as gravity_compensation
import systems.hybrid_controller as hybrid
import systems.plane_hybrid_controller as plane
import systems.plane_impedance_estimator as plane_estimator
import systems.point_mass_plant as point_mass_plant
import systems.speedl_differential_ik as speedl
import systems.tared_wrist_force as tared_wrist_force
import systems.thresholded_force_sensor as thresholded
import systems.tool_frame_state as tool_frame_state
from systems.impedance_fit import (AWAITING_FIT, COUNTERS, ESTIMATE, MAX_LAG_PRODUCT,
                                   MIN_GATE_DOF, MIN_TEST_DOF, NESTED_CHI2, PARAMETERS,
                                   STATISTICS)
from systems.named_vectors import AXES
from systems.protective_stop import MonitorParameters, MonitorState
from systems.protective_stop import ProtectiveStopMonitor as _PythonMonitor

HEADERS_VERSION = (Path(__file__).resolve().parent / "_native" / "third_party" / "drake"
                   / "VERSION.TXT")
INSTALLED_VERSION = Path(pydrake.__file__).parent / "doc" / "drake" / "VERSION.TXT"
REBUILD = "rebuild (pip install --no-build-isolation -e .)"


def drake_version(path):
    """'version commit' from a Drake VERSION.TXT."""
    return " ".join(Path(path).read_text().split()[:2])


def drake_mismatch(installed=INSTALLED_VERSION, headers=HEADERS_VERSION):
    """The one line refusing the compiled systems when the installed drake
    (its VERSION.TXT) is not the one their headers came from, else None."""
    installed, headers = drake_version(installed), drake_version(headers)
    if installed == headers:
        return None
    return (f"systems.compiled: the installed drake is {installed} but the compiled systems' "
            f"headers are {headers}: install the drake the headers name, or refresh them "
            f"(systems/_native/vendor.sh) and {REBUILD}")


if drake_mismatch() is not None:
    raise ImportError(drake_mismatch())
try:
    _native = importlib.import_module("systems._drake_systems")
except ImportError as error:
    raise ImportError(f"systems.compiled: systems._drake_systems does not load against drake "
                      f"{drake_version(INSTALLED_VERSION)} ({error}): {REBUILD}") from None
if _native.DRAKE_HEADERS_VERSION != drake_version(INSTALLED_VERSION):
    raise ImportError(f"systems.compiled: systems._drake_systems was built against drake "
                      f"{_native.DRAKE_HEADERS_VERSION} but the installed drake is "
                      f"{drake_version(INSTALLED_VERSION)}: {REBUILD}")
reference_loop = _native.reference_loop
# Samples of draws handed to a compiled sensor at a time.
DRAW_BLOCK = 2048
# The compiled systems' vectors are their references' namedviews, field for field.
for _fields, _view in ((_native.SENSOR_PARAMETER_FIELDS, thresholded.SensorParameters),
                       (_native.SENSOR_STATE_FIELDS, thresholded.SensorState),
                       (_native.CONTROLLER_PARAMETER_FIELDS, hybrid.ControllerParameters),
                       (_native.SCHEDULE_PARAMETER_FIELDS, hybrid.ScheduleParameters),
                       (_native.CONTROLLER_STATE_FIELDS, hybrid.ControllerState),
                       (_native.MONITOR_STATE_FIELDS, MonitorState),
                       (_native.MONITOR_PARAMETER_FIELDS, MonitorParameters)):
    if list(_fields) != list(_view.get_fields()):
        raise ImportError(f"systems.compiled: the compiled {_view.__name__} fields are not "
                          f"the Python system's: rebuild systems._drake_systems")
# The compiled estimator's arithmetic (cumulative.c) holds impedance_fit's
# layouts and constants as its own.
if ((_native.cumulative.ESTIMATE, _native.cumulative.PARAMETERS, _native.cumulative.COUNTERS,
     _native.cumulative.STATISTICS, _native.cumulative.CONSTANTS)
        != (ESTIMATE, PARAMETERS, COUNTERS, STATISTICS,
            (MIN_TEST_DOF, MIN_GATE_DOF, NESTED_CHI2, MAX_LAG_PRODUCT, AWAITING_FIT))):
    raise ImportError("systems.compiled: the compiled cumulative estimator's layouts are not "
                      "systems.impedance_fit's: rebuild systems._drake_systems")


def PointMassPlant(*args, **kwargs):  # noqa: N802
    """systems.point_mass_plant.PointMassPlant (same arguments, validated by
    it; ports control_force in, state and contact_force out; the same
    initialize_context and attributes) as one C++ LeafSystem: the discrete
    state [p, p'] (6) advanced every time_step by the same axis steps, from
    the same zero-order-hold matrices (zoh_matrices) and, for the steps that
    enter or leave contact, the same expressions (axis_step).

    .. pydrake_system::

        name: PointMassPlant
        input_ports:
        - control_force
        output_ports:
        - state
        - contact_force
    """
    reference = point_mass_plant.PointMassPlant(*args, **kwargs)
    k, b, pe, c = (reference.stiffness, reference.damping, reference.surface_position,
                   reference.viscous_friction)
    mass, h = reference.mass, reference.time_step
    variables = [[Variable(f"{q}_{axis}") for q in ("p", "v", "F_c")] for axis in AXES]
    steps = [point_mass_plant.axis_step(p - pe[i], v, f, k[i], b[i], c[i], mass, h)
             for i, (p, v, f) in enumerate(variables)]
    plant = _native.PointMassPlant(
        k, b, pe, mass, c, reference.initial_state[:3].tolist(),
        reference.initial_state[3:].tolist(), h,
        [point_mass_plant.zoh_matrices(k[i], b[i] + c[i], mass, h) for i in range(3)],
        [point_mass_plant.zoh_matrices(0.0, c[i], mass, h) for i in range(3)],
        variables, [[pe[i] + d1, v1] for i, (d1, v1) in enumerate(steps)])
    plant.initial_state = reference.initial_state
    return plant


def ThresholdedForceSensor(threshold, **settings):  # noqa: N802
    """systems.thresholded_force_sensor.ThresholdedForceSensor (same
    arguments, validated by it; ports force in, measured_force and contact
    out; the same SensorParameters parameter, SensorState state and delay
    line, periodic and initialisation events) as one C++ LeafSystem. The
    draws are sample_draws', handed over DRAW_BLOCK samples at a time
    (block_draws).

    .. pydrake_system::

        name: ThresholdedForceSensor
        input_ports:
        - force
        output_ports:
        - measured_force
        - contact
    """
    reference = thresholded.ThresholdedForceSensor(threshold, **settings)
    period = reference.period
    return _native.ThresholdedForceSensor(
        reference.CreateDefaultContext().get_numeric_parameter(0).value(), period,
        float(settings.get("offset", 0.0)),
        thresholded.lowpass_coefficient(settings.get("lowpass_cutoff_hz", 0.0), period),
        int(settings.get("delay_samples", 0)), settings.get("dropout_mode", "stale") == "nan",
        reference.stateful, _draws, DRAW_BLOCK)


def _draws(seed, start, count):
    return thresholded.block_draws(int(seed), start, count)


def HybridController(**options):  # noqa: N802
    """systems.hybrid_controller.HybridController (same keyword arguments,
    validated by it; the same ports, ControllerParameters and
    ScheduleParameters parameters, ControllerState state and periodic event
    with period > 0) as one C++ LeafSystem. With gain_schedule "estimate"
    the force branch's gains are the reference's axis_gains, asked only
    when an axis's estimate changes. The reference's gain_schedule,
    schedule_mode and schedule_latency are attributes.

    .. pydrake_system::

        name: HybridController
        input_ports:
        - measured_state
        - measured_force
        - contact
        - desired_state
        - desired_force
        - virtual_desired_position
        - has_estimate
        - estimate_started
        - stiffness
        - damping
        output_ports:
        - control_force
        - mode
        - velocity_command

    (velocity_command with period > 0 only.)
    """
    reference = hybrid.HybridController(**options)
    context = reference.CreateDefaultContext()
    initial = (context.get_discrete_state(0).value() if reference.period > 0
               else np.zeros(0))
    system = _native.HybridController(
        context.get_numeric_parameter(0).value(), context.get_numeric_parameter(1).value(),
        reference.period, float(options.get("offset", 0.0)), initial,
        reference.axis_gains if reference.gain_schedule == "estimate" else None)
    system.gain_schedule = reference.gain_schedule
    system.schedule_mode = reference.schedule_mode
    system.schedule_latency = reference.schedule_latency
    return system


def PlaneHybridController(**options):  # noqa: N802
    """systems.plane_hybrid_controller.PlaneHybridController (same keyword
    arguments, validated by it; the same ports, discrete state and periodic
    event with period > 0, the same attributes) as one C++ LeafSystem.

    .. pydrake_system::

        name: PlaneHybridController
        input_ports:
        - measured_state
        - measured_force
        - contact
        - desired_state
        - desired_force
        - surface_normal
        - virtual_desired_position
        - estimate_started
        output_ports:
        - control_force
        - mode
        - velocity_command

    (velocity_command with period > 0 only.)
    """
    reference = plane.PlaneHybridController(**options)
    initial = (reference.CreateDefaultContext().get_discrete_state(0).value()[4:7].tolist()
               if reference.period > 0 else [0.0] * 3)
    system = _native.PlaneHybridController(
        reference.mass, reference.kp1, reference.kd, reference.kp2, reference.bf,
        reference.lam, reference.bv_max, reference.period, reference.implicit_damping,
        initial, float(options.get("offset", 0.0)))
    for name in ("mass", "kp1", "kd", "kp2", "bf", "lam", "bv_max", "period",
                 "implicit_damping"):
        setattr(system, name, getattr(reference, name))
    return system


def ProtectiveStopMonitor(max_force, max_tip_speed, max_penetration, period,  # noqa: N802
                          offset=0.0, axes=(0, 1, 2), deceleration=0.0):
    """systems.protective_stop.ProtectiveStopMonitor (same arguments,
    validated by it; the same ports, MonitorParameters parameter,
    MonitorState state, periodic event and termination message; axes and
    period attributes) as one C++ LeafSystem: ProtectiveStop builds it when
    it is that module's ProtectiveStopMonitor.

    .. pydrake_system::

        name: ProtectiveStopMonitor
        input_ports:
        - measured_state
        - measured_force
        - contact
        - surface_position
        - has_estimate
        - command
        - alert
        output_ports:
        - enable
        - stop_command
        - status
        - monitor_state
        - limits
    """
    reference = _PythonMonitor(
        max_force, max_tip_speed, max_penetration, period, offset, axes, deceleration)
    system = _native.ProtectiveStopMonitor(
        reference.CreateDefaultContext().get_numeric_parameter(0).value(), reference.period,
        float(offset), reference.axes)
    system.period = reference.period
    return system


def CumulativeImpedanceEstimator(period, z0, **settings):  # noqa: N802
    """systems.cumulative_impedance_estimator.CumulativeImpedanceEstimator
    (same arguments, validated by it; the same ports, BfgsParameters
    parameter, discrete state groups and periodic event; the period
    attribute) as one C++ LeafSystem: the per-sample steps of
    ImpedanceEstimatorBase and BfgsEstimatorBase around the fit, and the fit
    itself in the arithmetic of systems/_native/cumulative.c (that of
    impedance_fit.cumulative_update). Where the Python arithmetic raises (a
    float division by zero, ...) the update raises the same exception.

    .. pydrake_system::

        name: CumulativeImpedanceEstimator
        input_ports:
        - measured_force
        - contact
        - measured_state
        - desired_force
        output_ports:
        - estimate
        - estimate_started
        - stiffness
        - damping
        - surface_position
        - virtual_desired_position
        - has_estimate
        - stiffness_std
        - damping_std
        - surface_position_std
        - estimate_std
    """
    reference = cumulative.CumulativeImpedanceEstimator(period, z0, **settings)
    context = reference.CreateDefaultContext()
    estimate = context.get_discrete_state(0).value()
    system = _native.CumulativeImpedanceEstimator(
        period=reference.period, offset=float(settings.get("offset", 0.0)),
        initial_stiffness=estimate[reference.K], initial_damping=estimate[reference.B],
        parameters=context.get_numeric_parameter(0).value(),
        window_size=context.get_discrete_state(3).size() // 9,
        min_stiffness=reference.MIN_STIFFNESS)
    system.period = reference.period
    return system


def BfgsImpedanceEstimator(period, z0, mode="windowed", window=20, **settings):  # noqa: N802
    """systems.bfgs_impedance_estimator.BfgsImpedanceEstimator's face (the
    same arguments): the cumulative mode compiled
    (CumulativeImpedanceEstimator), the other modes their Python systems."""
    if mode == "cumulative":
        return CumulativeImpedanceEstimator(period, z0, **settings)
    return bfgs.BfgsImpedanceEstimator(period, z0, mode=mode, window=window, **settings)


def reference_loop_run(scenario):
    """The speed benchmark's point-mass loop (numpy_reference_loop's
    equations and order: the plant, the thresholded sensor, the controller
    with the true p_fd, no estimator) over the scenario's duration as the
    plain C++ loop reference_loop: the physical limit of those equations.
    Returns (wall time in s, the final [p, p'])."""
    env, pm, cc, sc = (scenario.environment, scenario.station, scenario.controller,
                       scenario.sensor)
    gains = [np.broadcast_to(np.asarray(x, float), (3,)).tolist() for x in (
        env.stiffness, env.damping, env.surface_position, cc.kp1, cc.kd, cc.kp2, cc.bf,
        cc.virtual_damping_gain, cc.max_virtual_damping, cc.desired_force)]
    degree = max([3] + [len(c) for c in scenario.task.approach.polynomial])
    # Coefficients per axis, highest power first, of p_d and its derivatives.
    c = np.zeros((3, degree))
    for i, row in enumerate(scenario.task.approach.polynomial):
        c[i, degree - len(row):] = np.asarray(row, float)[::-1]
    powers = np.arange(degree - 1, -1, -1.0)
    c1 = (c * powers)[:, :-1]
    c2 = (c1 * powers[1:])[:, :-1]
    steps = int(round(scenario.simulation_duration / pm.time_step))
    started = time.perf_counter()
    state = reference_loop(gains, c, c1, c2, pm.time_step, pm.mass, sc.threshold, steps,
                           list(map(float, pm.initial_position)),
                           list(map(float, pm.initial_velocity)))
    return time.perf_counter() - started, np.array(state)


def make_force_sensor(threshold, duration=None, **settings):
    """thresholded_force_sensor.make_force_sensor's face (the same
    arguments) for the compiled sensor, whatever its stages: it draws its
    noise as it goes, so the run's `duration` is not needed."""
    return ThresholdedForceSensor(threshold, **settings)


# symbolic_hybrid_controller.make_hybrid_controller's face: the compiled
# controller takes every option, a nonzero offset too.
make_hybrid_controller = HybridController


def numpy_blas_library():
    """The path of the BLAS library numpy has loaded, scipy-openblas64 (the
    UR10 systems' matrix products and solves are numpy's: numpy_linalg.h)."""
    blas = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
    if blas.get("name") != "scipy-openblas" or "USE64BITINT" not in blas.get(
            "openblas configuration", ""):
        raise ImportError(f"systems.compiled: numpy's BLAS is {blas.get('name')!r}, not "
                          "scipy-openblas64, whose calls the compiled UR10 systems make")
    with open("/proc/self/maps") as maps:
        paths = {line.split()[-1] for line in maps if "libscipy_openblas64_" in line}
    if len(paths) != 1:
        raise ImportError("systems.compiled: numpy's scipy-openblas64 library is not loaded "
                          "once (/proc/self/maps)")
    return paths.pop()


_linalg = []


def numpy_linalg():
    """The one NumpyLinalg of the process: numpy's BLAS and LAPACK calls."""
    if not _linalg:
        _linalg.append(_native.NumpyLinalg(numpy_blas_library()))
    return _linalg[0]


def ToolFrameState(plant, body, p_BT, R_AW):  # noqa: N802
    """systems.tool_frame_state.ToolFrameState (same arguments; the same
    ports and ToolFrameParameters parameter) as one C++ LeafSystem, its
    matrix products numpy's.

    .. pydrake_system::

        name: ToolFrameState
        input_ports:
        - body_poses
        - body_spatial_velocities
        output_ports:
        - state
    """
    reference = tool_frame_state.ToolFrameState(plant, body, p_BT, R_AW)
    return _native.ToolFrameState(
        int(body.index()), reference.CreateDefaultContext().get_numeric_parameter(0).value(),
        numpy_linalg())


def TaredWristForce(plant, weld, tool_body, R_AW, gravity=(0.0, 0.0, -9.81)):  # noqa: N802
    """systems.tared_wrist_force.TaredWristForce (same arguments, validated
    by it; the same ports and WristForceParameters parameter) as one C++
    LeafSystem, its matrix products numpy's.

    .. pydrake_system::

        name: TaredWristForce
        input_ports:
        - reaction_forces
        - body_poses
        - body_spatial_velocities
        - body_spatial_accelerations
        output_ports:
        - force
    """
    reference = tared_wrist_force.TaredWristForce(plant, weld, tool_body, R_AW, gravity)
    return _native.TaredWristForce(
        int(weld.index()), int(tool_body.index()),
        weld.frame_on_child().GetFixedPoseInBodyFrame().rotation().matrix(),
        reference.CreateDefaultContext().get_numeric_parameter(0).value(), numpy_linalg())


def SpeedlSampler(plant, model_instance, tool_frame, R_AW, q0, period, offset,  # noqa: N802
                  hold_gain=10.0, damping=1e-3, qdot0=None, translational=False):
    """systems.speedl_differential_ik.SpeedlSampler (same arguments; the same
    ports, SpeedlParameters parameter, discrete state and periodic event) as
    one C++ LeafSystem on its own Context of `plant` (kept alive with it),
    the kinematics the plant's, the matrix products and the damped solve
    numpy's.

    .. pydrake_system::

        name: SpeedlSampler
        input_ports:
        - velocity_command
        - robot_state
        output_ports:
        - command
    """
    reference = speedl.SpeedlSampler(plant, model_instance, tool_frame, R_AW, q0, period,
                                     offset, hold_gain, damping, qdot0, translational)
    context = reference.CreateDefaultContext()
    columns = [plant.get_joint(j).velocity_start()
               for j in plant.GetJointIndices(model_instance)
               if plant.get_joint(j).num_velocities() == 1]
    return _native.SpeedlSampler(
        plant, int(model_instance), int(tool_frame.index()),
        np.asarray(R_AW, float).reshape(-1), np.asarray(q0, float), period, offset,
        context.get_numeric_parameter(0).value(), context.get_discrete_state(0).value(),
        columns, bool(translational), numpy_linalg())


def SpeedlDifferentialIK(*args, **kwargs):  # noqa: N802
    """systems.speedl_differential_ik.SpeedlDifferentialIK (same arguments)
    with the compiled SpeedlSampler."""
    return speedl.SpeedlDifferentialIK(*args, sampler_type=SpeedlSampler, **kwargs)


def GravityCompensation(plant, model_instance, q0, period, offset=0.0):  # noqa: N802
    """systems.gravity_compensation.GravityCompensation (same arguments; the
    same ports, discrete state and periodic event) as one C++ LeafSystem on
    its own Context of `plant` (kept alive with it).

    .. pydrake_system::

        name: GravityCompensation
        input_ports:
        - robot_state
        output_ports:
        - actuation
    """
    gravity_compensation.GravityCompensation(plant, model_instance, q0, period, offset)
    return _native.GravityCompensation(plant, int(model_instance), np.asarray(q0, float),
                                       period, offset)


def ContactForceOnBody(plant, body):  # noqa: N802
    """systems.contact_force_on_body.ContactForceOnBody (same arguments; the
    same ports) as one C++ LeafSystem.

    .. pydrake_system::

        name: ContactForceOnBody
        input_ports:
        - contact_results
        output_ports:
        - force
    """
    contact_force_on_body.ContactForceOnBody(plant, body)
    return _native.ContactForceOnBody(int(body.index()),
                                      list(plant.GetCollisionGeometriesForBody(body)))


def _plane_layout_mismatch():
    """The plane statistics' layout and the method's constants the compiled
    plane estimator holds, against systems.plane_impedance_estimator's: the
    names that differ (impedance_fit's constants it shares are cumulative.c's,
    checked above)."""
    layout = getattr(_native, "PLANE_LAYOUT", None)
    if layout is None:  # a build of older sources
        return ["PLANE_LAYOUT"]
    expected = {name: (value.start if isinstance(value, slice) else value)
                for name, value in vars(plane_estimator).items()
                if name in dict(layout)}
    return sorted(name for name, value in layout if expected.get(name) != value)


if _plane_layout_mismatch():
    raise ImportError(f"systems.compiled: the compiled plane estimator's layout differs from "
                      f"systems.plane_impedance_estimator's in {_plane_layout_mismatch()}: "
                      f"rebuild systems._drake_systems")


def PlaneImpedanceEstimator(period, z0, **settings):  # noqa: N802
    """systems.plane_impedance_estimator.PlaneImpedanceEstimator (same
    arguments, validated by it; the same ports, BfgsParameters parameter,
    discrete state groups, the plane statistics among them, and periodic
    event; its period, forgetting, impact_samples and settings as
    attributes) as one C++ LeafSystem (systems/_native/plane_impedance_estimator.h):
    the per-sample steps, the moments, the coplanarity rows, the Gauss-Newton
    plane fit, the fits along the normal in the arithmetic of
    systems/_native/cumulative.c, the held plane and its change test, the
    slip speed. The same doubles but where numpy's pseudo-inverse,
    inverse, eigenvalues and matrix-vector products of nine entries are
    summed in LAPACK's and OpenBLAS's own orders (the header says where).

    .. pydrake_system::

        name: PlaneImpedanceEstimator
        input_ports:
        - measured_force
        - contact
        - measured_state
        - desired_force
        output_ports:
        - estimate
        - estimate_started
        - stiffness
        - damping
        - surface_position
        - virtual_desired_position
        - has_estimate
        - stiffness_std
        - damping_std
        - surface_position_std
        - estimate_std
        - surface_normal
        - surface_normal_std
        - has_surface_normal
        - estimate_position
        - has_held_plane
    """
    reference = plane_estimator.PlaneImpedanceEstimator(period, z0, **settings)
    context = reference.CreateDefaultContext()
    estimate = context.get_discrete_state(0).value()
    plane = context.get_discrete_state(reference._plane).value()
    normal = plane_estimator._NORMAL
    system = _native.PlaneImpedanceEstimator(
        period=reference.period, offset=float(settings.get("offset", 0.0)),
        initial_stiffness=estimate[reference.K], initial_damping=estimate[reference.B],
        parameters=context.get_numeric_parameter(0).value(),
        window_size=context.get_discrete_state(3).size() // 9,
        min_stiffness=reference.MIN_STIFFNESS,
        initial_normal=np.asarray(settings.get("initial_normal", plane[normal]), float).tolist(),
        min_slide_speed=reference.min_slide_speed, min_slide=reference.min_slide,
        max_normal_std=reference.max_normal_std,
        forgetting_time=float(settings.get("forgetting_time", 0.0)),
        force_bias_std=reference.force_bias_std, hold_plane=reference.hold_plane,
        change_test=reference.change_test, hold_normal_std=reference.hold_normal_std)
    for name in ("period", "min_slide_speed", "min_slide", "max_normal_std", "force_bias_std",
                 "hold_plane", "change_test"):
        setattr(system, name, getattr(reference, name))
    return system
