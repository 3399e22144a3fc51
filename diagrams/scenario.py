"""Scenario schema, in the style of Drake's examples/hardware_sim: dataclasses
of config structs, loaded with yaml_load_typed from a named scenario or a
file, then overridden by a --scenario_text YAML string.

Every field a user can set is checked by `validate`, which raises
ScenarioError with one line naming the field and its allowed range."""

import dataclasses as dc
import math
import os
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed

SCENARIOS_FILE = Path(__file__).with_name("scenarios.yaml")
AXES = ("x", "y", "z")


class ScenarioError(ValueError):
    """A scenario a user gave is malformed or out of range."""


def _three(value=0.0):
    return dc.field(default_factory=lambda: [value] * 3)


@dc.dataclass
class EnvironmentConfig:
    """Per axis, a Kelvin-Voigt surface (eq. 2), unknown to the controller."""
    stiffness: list[float] = dc.field(default_factory=lambda: [1e4] * 3)  # k_e, N/m
    damping: list[float] = _three(10.0)  # b_e, N s/m
    surface_position: list[float] = _three(0.05)  # p_e, m


@dc.dataclass
class PointMassConfig:
    """Eq. (1): the end effector as a point mass on three axes."""
    mass: float = 1.0  # kg
    viscous_friction: list[float] = _three(0.0)  # b, N s/m (the paper's is 0)
    initial_position: list[float] = _three(0.0)  # m
    initial_velocity: list[float] = _three(0.0)  # m/s
    time_step: float = 2e-4  # s: the plant samples the controller every step


@dc.dataclass
class SensorConfig:
    """The thresholded force sensor and its imperfections (0 = off)."""
    threshold: float = 5.0  # beta, N
    noise_std: list[float] = _three(0.0)  # N, one sigma of white noise per axis
    period: float = 2e-4  # s, the sensor's sampling period
    seed: int = 0
    lowpass_cutoff_hz: float = 0.0  # first-order low-pass, Hz
    bias: list[float] = _three(0.0)  # N, constant offset
    bias_walk_std: list[float] = _three(0.0)  # N/sqrt(s), bias random walk
    quantum: float = 0.0  # N, quantisation step
    range: float = 0.0  # N, saturation at +-range
    spike_probability: float = 0.0  # per sample
    spike_magnitude: float = 0.0  # N, added to every axis with a random sign
    dropout_probability: float = 0.0  # per sample
    dropout_mode: str = "stale"  # a dropped sample repeats the last one, or "nan"
    delay_samples: int = 0  # pure delay, in sensor periods


@dc.dataclass
class EstimatorConfig:
    """The environment-impedance estimator (Section 3)."""
    type: str = "bfgs"
    mode: str = "windowed"  # or "paper_literal" (Algorithm 1 as printed)
    period: float = 1e-3  # s
    z0: list[float] = dc.field(default_factory=lambda: [1000.0, 0.0])  # [k0, b0]
    delta1: float = 0.1  # eq. (21)
    delta2: float = 0.5  # eq. (22)
    epsilon: float = 1e-3  # gradient tolerance (N in the windowed mode)
    window: int = 20  # contact samples in the windowed cost
    # What the windowed cost's differences and eq. (9) are taken to: "newest"
    # (the newest sample, REFERENCE.md section 2) or "mean" (the window's means).
    anchor: str = "newest"
    reject_repeated_readings: bool = False  # a reading repeated exactly is stale: reject it
    max_iterations: int = 50  # BFGS iterations per sample and axis
    min_position_excitation: float = 1e-7  # m, RMS of position changes in the window
    min_velocity_excitation: float = 1e-5  # m/s, RMS of velocity changes in the window
    min_decorrelation: float = 1e-6  # 1 - rho^2 of position and velocity changes
    force_noise_std: float = 0.0  # N, the least residual noise assumed in a fit
    max_stiffness_error: float = 0.05  # hold fits whose k standard error is larger
    outlier_threshold: float = 0.0  # N: reject samples the estimate misses by more (0: off)
    max_consecutive_outliers: int = 5  # then accept: the environment changed
    # The peer estimators' (type != bfgs) keyword arguments, by name.
    parameters: dict[str, float] = dc.field(default_factory=dict)


@dc.dataclass
class ControllerConfig:
    """The switching controller, eqs. (4)-(6)."""
    period: float = 0.0  # s; 0 = sampled by the plant every step, no latency
    mass: float = 1.0  # M, kg
    kp1: list[float] = _three(1000.0)  # motion stiffness, N/m
    kd: list[float] = _three(100.0)  # motion damping, N s/m
    kp2: list[float] = _three(10.0)  # force gain, 1
    bf: list[float] = _three(1.0)  # fixed damping b_f, N s/m
    virtual_damping_gain: list[float] = _three(1e4)  # lambda, N s/m^2
    max_virtual_damping: list[float] = _three(2000.0)  # b_v_max, N s/m
    desired_force: list[float] = _three(10.0)  # F_d, N
    implicit_damping: bool = False  # speed-control mode (period > 0) only


@dc.dataclass
class TrajectoryConfig:
    """The free-motion desired trajectory, per axis a polynomial in time:
    p_d(t) = c0 + c1 t + c2 t^2 + ..."""
    polynomial: list[list[float]] = dc.field(
        default_factory=lambda: [[0.0, 0.05], [0.0, 0.05], [0.0, 0.05]])


@dc.dataclass
class Ur10Config:
    """The experiments' station: a UR10 with a wrist sensor and a probe
    against an environment model, in a MultibodyPlant with hydroelastic
    contact. The controller works along the task frame's z axis (world -z,
    down); it is never told where the surface is."""
    environment_model: str = "aluminium_plate"  # "balloon", or a model file's path
    surface_position: list[float] = dc.field(
        default_factory=lambda: [-0.688, -0.164, 0.49])  # m, world, the truth
    start_gap: float = 0.01  # m, the tip starts this far above the surface
    approach_speed: float = 0.03  # m/s
    time_step: float = 2.5e-3  # s, the plant's (and the joint servo's) step
    contact_approximation: str = "sap"  # sap (Kelvin-Voigt), lagged or similar
    joint_stiffness: list[float] = dc.field(
        default_factory=lambda: [1e6, 1e6, 5e5, 2e4, 2e4, 2e4])  # N m/rad
    joint_damping: list[float] = dc.field(
        default_factory=lambda: [3000.0, 3000.0, 1500.0, 60.0, 60.0, 60.0])  # N m s/rad
    hold_gain: float = 10.0  # 1/s, the five held directions of the speed command
    environment_modulus: float = 0.0  # Pa, replaces the model's hydroelastic modulus (0: keep)


@dc.dataclass
class Scenario:
    """Everything one run needs; see diagrams/scenarios.yaml for examples."""
    station: str = "point_mass"  # or "ur10"
    simulation_duration: float = 3.0  # s
    log_period: float = 2e-4  # s
    environment: EnvironmentConfig = dc.field(default_factory=EnvironmentConfig)
    plant: PointMassConfig = dc.field(default_factory=PointMassConfig)
    sensor: SensorConfig = dc.field(default_factory=SensorConfig)
    estimator: EstimatorConfig = dc.field(default_factory=EstimatorConfig)
    controller: ControllerConfig = dc.field(default_factory=ControllerConfig)
    desired_trajectory: TrajectoryConfig = dc.field(default_factory=TrajectoryConfig)
    ur10: Ur10Config = dc.field(default_factory=Ur10Config)


def scenario_names():
    """The named scenarios in diagrams/scenarios.yaml."""
    import yaml  # pyyaml ships with drake
    with open(SCENARIOS_FILE) as f:
        return [k for k in yaml.safe_load(f) if not k.startswith(".")]


def _check_shape(data, schema, path):
    """Unknown keys and wrong types in raw YAML data, named by their path
    (yaml_load_typed's own messages do not always name the field)."""
    where = path or "scenario"
    if dc.is_dataclass(schema):
        if not isinstance(data, dict):
            raise ScenarioError(f"{where}: must be a mapping of fields (got {data!r})")
        fields = {f.name: f.type for f in dc.fields(schema)}
        for key, value in data.items():
            if key not in fields:
                raise ScenarioError(f"{path + '.' if path else ''}{key}: unknown field "
                                    f"(allowed: {', '.join(fields)})")
            _check_shape(value, fields[key], f"{path + '.' if path else ''}{key}")
    elif getattr(schema, "__origin__", None) is dict:
        if not isinstance(data, dict):
            raise ScenarioError(f"{where}: must be a mapping (got {data!r})")
        for key, item in data.items():
            _check_shape(item, schema.__args__[1], f"{path}.{key}")
    elif getattr(schema, "__origin__", None) is list:
        if not isinstance(data, list):
            raise ScenarioError(f"{where}: must be a list (got {data!r})")
        for i, item in enumerate(data):
            _check_shape(item, schema.__args__[0], f"{path}[{i}]")
    elif schema is float:
        if isinstance(data, str):  # PyYAML reads 1e-5 as a string, Drake as a number
            try:
                float(data)
                return
            except ValueError:
                pass
        if isinstance(data, bool) or not isinstance(data, (int, float)):
            raise ScenarioError(f"{where}: must be a number (got {data!r})")
    elif schema is int:
        if isinstance(data, bool) or not isinstance(data, int):
            raise ScenarioError(f"{where}: must be an integer (got {data!r})")
    elif schema is bool and not isinstance(data, bool):
        raise ScenarioError(f"{where}: must be true or false (got {data!r})")
    elif schema is str and not isinstance(data, str):
        raise ScenarioError(f"{where}: must be a string (got {data!r})")


def _load(text, child_name=None, defaults=None):
    import yaml  # pyyaml ships with drake
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ScenarioError("scenario: not valid YAML: " + " ".join(str(e).split())) from None
    if child_name is not None:
        data = data[child_name]
    _check_shape(data if data is not None else {}, Scenario, "")
    try:
        return yaml_load_typed(schema=Scenario, data=text, child_name=child_name,
                               defaults=defaults if defaults is not None else Scenario())
    except (RuntimeError, ValueError, TypeError) as e:
        raise ScenarioError("scenario: " + " ".join(str(e).split())) from None


def load_scenario(scenario, scenario_text=None):
    """A Scenario from a name in scenarios.yaml or a path to a YAML file,
    overridden by the YAML string scenario_text, then validated."""
    if os.path.isfile(scenario):
        result = _load(Path(scenario).read_text())
    elif scenario in scenario_names():
        result = _load(SCENARIOS_FILE.read_text(), child_name=scenario)
    else:
        raise ScenarioError(
            f"scenario: '{scenario}' is neither a file nor one of {scenario_names()}")
    if scenario_text:
        result = _load(scenario_text, defaults=result)
    validate(result)
    return result


# -- validation -------------------------------------------------------------

def _check_number(path, x, lo=-math.inf, hi=math.inf, lo_open=False, hi_open=False,
                  integer=False):
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ScenarioError(f"{path}: must be a number (got {x!r})")
    lo_ok = x > lo if lo_open else x >= lo
    hi_ok = x < hi if hi_open else x <= hi
    if not (math.isfinite(x) and lo_ok and hi_ok) or (integer and x != int(x)):
        rng = (f"{'(' if lo_open or lo == -math.inf else '['}{lo:g}, "
               f"{hi:g}{')' if hi_open or hi == math.inf else ']'}")
        kind = "an integer" if integer else "a finite number"
        raise ScenarioError(f"{path}: must be {kind} in {rng} (got {x!r})")


def _check_vector(path, xs, n=3, **kw):
    if not isinstance(xs, list) or len(xs) != n:
        raise ScenarioError(f"{path}: must be a list of {n} numbers (got {xs!r})")
    for i, x in enumerate(xs):
        _check_number(f"{path}[{i}]", x, **kw)


POSITIVE = dict(lo=0.0, lo_open=True)
NONNEGATIVE = dict(lo=0.0)
PERIOD = dict(lo=0.0, lo_open=True, hi=1.0)


def validate(s: Scenario):
    """Raise ScenarioError naming the first field out of its range."""
    if s.station not in ("point_mass", "ur10"):
        raise ScenarioError(f"station: must be one of ['point_mass', 'ur10'] "
                            f"(got {s.station!r})")
    _check_number("simulation_duration", s.simulation_duration, lo=0.0, lo_open=True,
                  hi=3600.0)
    _check_number("log_period", s.log_period, **PERIOD)
    e = s.environment
    _check_vector("environment.stiffness", e.stiffness, **POSITIVE)
    _check_vector("environment.damping", e.damping, **NONNEGATIVE)
    _check_vector("environment.surface_position", e.surface_position, lo=-10.0, hi=10.0)
    p = s.plant
    _check_number("plant.mass", p.mass, **POSITIVE)
    _check_vector("plant.viscous_friction", p.viscous_friction, **NONNEGATIVE)
    _check_vector("plant.initial_position", p.initial_position, lo=-10.0, hi=10.0)
    _check_vector("plant.initial_velocity", p.initial_velocity, lo=-10.0, hi=10.0)
    _check_number("plant.time_step", p.time_step, lo=0.0, lo_open=True, hi=0.1)
    r = s.sensor
    _check_number("sensor.threshold", r.threshold, **NONNEGATIVE)
    _check_vector("sensor.noise_std", r.noise_std, **NONNEGATIVE)
    _check_number("sensor.period", r.period, **PERIOD)
    _check_number("sensor.seed", r.seed, lo=0, hi=2**32 - 1, integer=True)
    _check_number("sensor.lowpass_cutoff_hz", r.lowpass_cutoff_hz, lo=0.0,
                  hi=0.5 / r.period)  # up to Nyquist
    _check_vector("sensor.bias", r.bias, lo=-1e4, hi=1e4)
    _check_vector("sensor.bias_walk_std", r.bias_walk_std, **NONNEGATIVE)
    _check_number("sensor.quantum", r.quantum, lo=0.0, hi=1e3)
    _check_number("sensor.range", r.range, **NONNEGATIVE)
    _check_number("sensor.spike_probability", r.spike_probability, lo=0.0, hi=1.0)
    _check_number("sensor.spike_magnitude", r.spike_magnitude, lo=0.0, hi=1e4)
    _check_number("sensor.dropout_probability", r.dropout_probability, lo=0.0, hi=1.0)
    if r.dropout_mode not in ("stale", "nan"):
        raise ScenarioError(f"sensor.dropout_mode: must be one of ['stale', 'nan'] "
                            f"(got {r.dropout_mode!r})")
    _check_number("sensor.delay_samples", r.delay_samples, lo=0, hi=1000, integer=True)
    t = s.estimator
    from diagrams.estimators import ESTIMATORS, make_estimator
    if t.type not in ESTIMATORS:
        raise ScenarioError(f"estimator.type: must be one of {sorted(ESTIMATORS)} "
                            f"(got {t.type!r})")
    if t.mode not in ("windowed", "paper_literal"):
        raise ScenarioError("estimator.mode: must be one of ['windowed', "
                            f"'paper_literal'] (got {t.mode!r})")
    if t.anchor not in ("newest", "mean"):
        raise ScenarioError("estimator.anchor: must be one of ['newest', 'mean'] "
                            f"(got {t.anchor!r})")
    _check_number("estimator.period", t.period, **PERIOD)
    _check_vector("estimator.z0", t.z0, n=2, lo=0.0)
    if not t.z0[0] > 0:
        raise ScenarioError(f"estimator.z0[0]: the initial stiffness must be > 0 "
                            f"(got {t.z0[0]!r})")
    _check_number("estimator.delta1", t.delta1, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    _check_number("estimator.delta2", t.delta2, lo=t.delta1, hi=1.0, hi_open=True)
    _check_number("estimator.epsilon", t.epsilon, **POSITIVE)
    _check_number("estimator.window", t.window, lo=3, hi=10000, integer=True)
    _check_number("estimator.max_iterations", t.max_iterations, lo=1, hi=10000,
                  integer=True)
    _check_number("estimator.min_position_excitation", t.min_position_excitation,
                  **NONNEGATIVE)
    _check_number("estimator.min_velocity_excitation", t.min_velocity_excitation,
                  **NONNEGATIVE)
    _check_number("estimator.min_decorrelation", t.min_decorrelation, lo=0.0, hi=1.0)
    _check_number("estimator.force_noise_std", t.force_noise_std, **NONNEGATIVE)
    _check_number("estimator.max_stiffness_error", t.max_stiffness_error, **POSITIVE)
    _check_number("estimator.outlier_threshold", t.outlier_threshold, **NONNEGATIVE)
    _check_number("estimator.max_consecutive_outliers", t.max_consecutive_outliers, lo=0,
                  hi=10000, integer=True)
    if t.type == "bfgs" and t.parameters:
        raise ScenarioError("estimator.parameters: only the peer estimators take "
                            f"parameters; bfgs has named fields (got {sorted(t.parameters)})")
    for key, value in t.parameters.items():
        _check_number(f"estimator.parameters.{key}", value)
    try:  # the constructors check their own ranges
        make_estimator(t)
    except TypeError as e:
        raise ScenarioError(f"estimator.parameters: {e}") from None
    except ValueError as e:
        raise ScenarioError(f"estimator.parameters ({t.type}): {e}") from None
    c = s.controller
    _check_number("controller.period", c.period, lo=0.0, hi=1.0)
    _check_number("controller.mass", c.mass, **POSITIVE)
    for name in ("kp1", "kd", "kp2", "bf", "virtual_damping_gain",
                 "max_virtual_damping"):
        _check_vector(f"controller.{name}", getattr(c, name), **NONNEGATIVE)
    _check_vector("controller.desired_force", c.desired_force, lo=-1e4, hi=1e4)
    poly = s.desired_trajectory.polynomial
    if not isinstance(poly, list) or len(poly) != 3:
        raise ScenarioError("desired_trajectory.polynomial: must be 3 lists of "
                            f"coefficients, one per axis (got {poly!r})")
    for i, coeffs in enumerate(poly):
        _check_vector(f"desired_trajectory.polynomial[{i}]", coeffs,
                      n=len(coeffs) if isinstance(coeffs, list) and coeffs else 1,
                      lo=-1e3, hi=1e3)
    u = s.ur10
    models = ("aluminium_plate", "balloon")
    if u.environment_model.endswith((".sdf", ".urdf", ".xml")):
        if not os.path.isfile(u.environment_model):
            raise ScenarioError(f"ur10.environment_model: no such model file "
                                f"{u.environment_model!r}")
    elif u.environment_model not in models:
        raise ScenarioError(f"ur10.environment_model: must be one of {list(models)} "
                            f"or a path to a model file (got {u.environment_model!r})")
    _check_vector("ur10.surface_position", u.surface_position, lo=-3.0, hi=3.0)
    _check_number("ur10.start_gap", u.start_gap, lo=0.0, hi=0.5)
    _check_number("ur10.approach_speed", u.approach_speed, lo=0.0, lo_open=True, hi=0.5)
    _check_number("ur10.time_step", u.time_step, lo=0.0, lo_open=True, hi=0.01)
    approximations = ("sap", "lagged", "similar")
    if u.contact_approximation not in approximations:
        raise ScenarioError(f"ur10.contact_approximation: must be one of "
                            f"{list(approximations)} (got {u.contact_approximation!r})")
    _check_vector("ur10.joint_stiffness", u.joint_stiffness, n=6, **POSITIVE)
    _check_vector("ur10.joint_damping", u.joint_damping, n=6, **NONNEGATIVE)
    _check_number("ur10.environment_modulus", u.environment_modulus, lo=0.0, hi=1e12)
    _check_number("ur10.hold_gain", u.hold_gain, lo=0.0, hi=1.0 / s.controller.period
                  if s.controller.period > 0 else 1e3)
