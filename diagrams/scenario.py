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
    # "paper": the fixed k_p2, b_f, b_v above; "estimate": k_p2 and b_sem
    # scheduled on the estimator's (k, b) (systems/gain_schedule.py).
    gain_schedule: str = "paper"
    damping_ratio: float = 1.0  # zeta of the scheduled contact loop
    target_bandwidth: float = 0.0  # w, rad/s; 0 = half the largest stable one at the period
    max_expected_stiffness: float = 1e6  # N/m: the stiffest environment allowed
    # Limit the free-motion approach speed so that the impact bound
    # beta + k_max v (T + latency) stays below (1 - margin) F_d.
    guarded_approach: bool = False
    guarded_approach_margin: float = 0.1  # fraction of F_d


@dc.dataclass
class TrajectoryConfig:
    """The free-motion desired trajectory, per axis a polynomial in time:
    p_d(t) = c0 + c1 t + c2 t^2 + ..."""
    polynomial: list[list[float]] = dc.field(
        default_factory=lambda: [[0.0, 0.05], [0.0, 0.05], [0.0, 0.05]])


@dc.dataclass
class SafetyConfig:
    """The protective stop (systems/protective_stop.py): when one limit is
    crossed the command is taken away (the force command at once; the UR10's
    speed command ramped down at stop_deceleration) and the run ends with
    the verdict protective_stop. The defaults never trip on the named
    scenarios."""
    # The point mass under the paper's gains peaks at 59 N and 1.9 m/s on
    # sim 1 (the force branch's first sample pushes hard); the UR10
    # scenarios set limits of their own.
    max_force: float = 500.0  # N, on the norm of the measured force
    max_tip_speed: float = 5.0  # m/s, the norm of the tool's velocity
    max_penetration: float = 0.1  # m past the estimated surface (before an estimate: past detection)
    period: float = 0.0  # s, how often the limits are checked; 0: the estimator's period
    stop_deceleration: float = 10.0  # m/s^2, the speed command's ramp to zero (speed mode)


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
    # N/m, sets the environment's k = E A / H through E = k H / A (0: keep);
    # exclusive with environment_modulus
    environment_stiffness: float = 0.0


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
    safety: SafetyConfig = dc.field(default_factory=SafetyConfig)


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
# Sampling periods: below a microsecond a run would take days.
PERIOD = dict(lo=1e-6, hi=1.0)
# The most samples a run may log (a sample holds a few dozen numbers).
MAX_LOG_SAMPLES = 5_000_000


def _default_fields(config, defaults):
    """The names of the fields of `config` that differ from `defaults`."""
    return [f.name for f in dc.fields(config)
            if getattr(config, f.name) != getattr(defaults, f.name)]


def _check_station_fields(s):
    """Fields that cannot take effect on the scenario's station are errors:
    the UR10's environment is its model, its plant the arm, its trajectory
    the approach, and its loop 1-D along the task z axis; the point mass has
    no ur10 section."""
    if s.station == "ur10":
        unused = [(section, name) for section, config, cls in (
            ("environment", s.environment, EnvironmentConfig),
            ("plant", s.plant, PointMassConfig),
            ("desired_trajectory", s.desired_trajectory, TrajectoryConfig))
            for name in _default_fields(config, cls())]
        if unused:
            section, name = unused[0]
            raise ScenarioError(
                f"{section}.{name}: has no effect on the ur10 station (its environment is "
                "ur10.environment_model, its plant the arm, its approach "
                "ur10.approach_speed); remove it")
        for i in (0, 1):
            if s.controller.desired_force[i] != 0:
                raise ScenarioError(
                    f"controller.desired_force[{i}]: the ur10 loop presses along the task z "
                    f"axis only; must be 0 (got {s.controller.desired_force[i]!r})")
        if not s.controller.period > 0:
            raise ScenarioError("controller.period: must be in (0, 1] on the ur10 station "
                                f"(its control period; got {s.controller.period!r})")
    else:
        unused = _default_fields(s.ur10, Ur10Config())
        if unused:
            raise ScenarioError(f"ur10.{unused[0]}: has no effect on the point_mass "
                                "station; remove it (or set station: ur10)")


def _check_reachable(s):
    """Values that each pass their own range but cannot work together: a
    desired force the sensor can never report, a threshold it never crosses,
    a force limit it is already past, a log too long to hold."""
    fd = [abs(f) for f in s.controller.desired_force]
    norm = math.sqrt(sum(f * f for f in fd))
    if not s.sensor.threshold < norm:
        raise ScenarioError(
            f"sensor.threshold: must be below the desired force's norm |F_d| = {norm:g} N, "
            f"or contact at F_d is never detected (got {s.sensor.threshold!r})")
    if s.sensor.range > 0 and max(fd) >= s.sensor.range:
        raise ScenarioError(
            f"sensor.range: must exceed every desired force component ({max(fd):g} N), "
            f"or the sensor saturates below F_d (got {s.sensor.range!r})")
    if not s.safety.max_force > norm:
        raise ScenarioError(
            f"safety.max_force: must be above the desired force's norm |F_d| = {norm:g} N "
            f"(got {s.safety.max_force!r})")
    samples = s.simulation_duration / s.log_period
    if samples > MAX_LOG_SAMPLES:
        raise ScenarioError(
            f"log_period: must be at least simulation_duration / {MAX_LOG_SAMPLES:.0e} = "
            f"{s.simulation_duration / MAX_LOG_SAMPLES:g} s (got {s.log_period!r})")


def _check_gain_schedule(s):
    """The controller's gain schedule and guarded approach (systems/gain_schedule.py)."""
    from systems import gain_schedule as gs
    c = s.controller
    if c.gain_schedule not in ("paper", "estimate"):
        raise ScenarioError("controller.gain_schedule: must be one of ['paper', "
                            f"'estimate'] (got {c.gain_schedule!r})")
    _check_number("controller.damping_ratio", c.damping_ratio, lo=0.1, hi=10.0)
    _check_number("controller.max_expected_stiffness", c.max_expected_stiffness,
                  lo=0.0, lo_open=True, hi=1e9)
    _check_number("controller.guarded_approach_margin", c.guarded_approach_margin,
                  lo=0.0, hi=1.0, hi_open=True)
    period, mode, latency, implicit = schedule_model(s)
    w_max = gs.max_bandwidth(period, c.damping_ratio, mode, latency, implicit)
    _check_number("controller.target_bandwidth", c.target_bandwidth, lo=0.0,
                  hi=gs.STABILITY_MARGIN * w_max)
    if s.station == "point_mass" and (c.gain_schedule == "estimate" or c.guarded_approach):
        for i, k in enumerate(s.environment.stiffness):
            if k > c.max_expected_stiffness:
                raise ScenarioError(
                    f"controller.max_expected_stiffness: must be at least the stiffest "
                    f"environment, environment.stiffness[{i}] = {k:g} N/m "
                    f"(got {c.max_expected_stiffness!r})")
    if not c.guarded_approach:
        return
    speeds = guarded_approach_speeds(s)
    for i in (range(3) if s.station == "point_mass" else (2,)):
        if c.desired_force[i] > 0 and not speeds[i] > 0:
            raise ScenarioError(
                f"controller.guarded_approach_margin: (1 - margin) desired_force[{i}] "
                f"must exceed sensor.threshold = {s.sensor.threshold:g} N for a guarded "
                f"approach (got {c.guarded_approach_margin!r})")
        if s.station == "point_mass" and c.desired_force[i] > 0 and not c.kd[i] > 0:
            raise ScenarioError(f"controller.kd[{i}]: must be a finite number in (0, inf) "
                                f"for a guarded approach (got {c.kd[i]!r})")
    if s.station == "ur10" and s.ur10.approach_speed > speeds[2]:
        raise ScenarioError(
            f"ur10.approach_speed: must be a finite number in (0, {speeds[2]:.4g}] with "
            f"the guarded approach (the impact bound at controller.max_expected_stiffness) "
            f"(got {s.ur10.approach_speed!r})")


def schedule_model(s):
    """(T, mode, latency, implicit) of the sampled contact loop the gain
    schedule is designed for: period 0 is the plant's step, a force command
    with no latency; period > 0 is one period of latency, on the UR10 the
    speed-control mode's velocity command."""
    c = s.controller
    if c.period > 0:
        return (c.period, "speed" if s.station == "ur10" else "force", 1,
                bool(c.implicit_damping))
    return s.plant.time_step, "force", 0, False


def guarded_approach_speeds(s):
    """Per axis, the approach speed that keeps the impact bound
    beta + k_max v (T + latency + t_b) at most (1 - margin) F_d (inf where
    F_d = 0: no contact is sought); T is the slower of the sensor's and the
    schedule's sampling periods, the latency one controller period when
    period > 0, t_b the braking time of the loop before an estimate (with
    gain_schedule "paper" 0: the bound at the first reading)."""
    from systems import gain_schedule as gs
    c = s.controller
    period, mode, latency, implicit = schedule_model(s)
    T = max(period, s.sensor.period)
    braking = 0.0
    if c.gain_schedule == "estimate":
        w = c.target_bandwidth or gs.default_bandwidth(period, c.damping_ratio, mode,
                                                       latency, implicit)
        braking = gs.braking_time(gs.pre_estimate_bandwidth(
            w, c.max_expected_stiffness, c.mass), c.damping_ratio)
    return [gs.guarded_approach_speed(fd, s.sensor.threshold, c.max_expected_stiffness, T,
                                      latency * period, c.guarded_approach_margin, braking)
            if fd > 0 else math.inf for fd in c.desired_force]


def validate(s: Scenario):
    """Raise ScenarioError naming the first field out of its range."""
    if s.station not in ("point_mass", "ur10"):
        raise ScenarioError(f"station: must be one of ['point_mass', 'ur10'] "
                            f"(got {s.station!r})")
    _check_number("simulation_duration", s.simulation_duration, lo=0.0, lo_open=True,
                  hi=3600.0)
    _check_number("log_period", s.log_period, **PERIOD)
    f = s.safety
    _check_number("safety.max_force", f.max_force, lo=0.0, lo_open=True, hi=1e9)
    _check_number("safety.max_tip_speed", f.max_tip_speed, lo=0.0, lo_open=True, hi=100.0)
    _check_number("safety.max_penetration", f.max_penetration, lo=0.0, lo_open=True,
                  hi=10.0)
    _check_number("safety.period", f.period, lo=0.0, hi=1.0)
    if 0 < f.period < PERIOD["lo"]:
        raise ScenarioError(f"safety.period: must be 0 or in [{PERIOD['lo']:g}, 1] "
                            f"(got {f.period!r})")
    _check_number("safety.stop_deceleration", f.stop_deceleration, lo=0.0, lo_open=True,
                  hi=1e3)
    e = s.environment
    _check_vector("environment.stiffness", e.stiffness, **POSITIVE)
    _check_vector("environment.damping", e.damping, **NONNEGATIVE)
    _check_vector("environment.surface_position", e.surface_position, lo=-10.0, hi=10.0)
    p = s.plant
    # Lighter than 10 g, the sampled loops' gains are far out of their range.
    _check_number("plant.mass", p.mass, lo=1e-2, hi=1e4)
    _check_vector("plant.viscous_friction", p.viscous_friction, **NONNEGATIVE)
    _check_vector("plant.initial_position", p.initial_position, lo=-10.0, hi=10.0)
    _check_vector("plant.initial_velocity", p.initial_velocity, lo=-10.0, hi=10.0)
    _check_number("plant.time_step", p.time_step, lo=PERIOD["lo"], hi=0.1)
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
    # The initial guess [k0, b0]: within what any environment here can be.
    _check_vector("estimator.z0", t.z0, n=2, lo=0.0, hi=1e8)
    _check_number("estimator.z0[0]", t.z0[0], lo=0.0, lo_open=True, hi=1e8)
    _check_number("estimator.z0[1]", t.z0[1], lo=0.0, hi=1e6)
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
    # The surfaces push, never pull: a negative desired force cannot be reached.
    _check_vector("controller.desired_force", c.desired_force, lo=0.0, hi=1e4)
    _check_gain_schedule(s)
    poly = s.desired_trajectory.polynomial
    if not isinstance(poly, list) or len(poly) != 3:
        raise ScenarioError("desired_trajectory.polynomial: must be 3 lists of "
                            f"coefficients, one per axis (got {poly!r})")
    for i, coeffs in enumerate(poly):
        _check_vector(f"desired_trajectory.polynomial[{i}]", coeffs,
                      n=len(coeffs) if isinstance(coeffs, list) and coeffs else 1,
                      lo=-1e3, hi=1e3)
    _check_station_fields(s)
    _check_reachable(s)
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
    # The plate's compliant layer (H = 50 mm, tip face A = pi 1e-4 m^2) carries
    # k H before the probe punches through: at least 300 N from k = 6000 N/m,
    # E = k H / A = 9.55e5 Pa (tests/test_models.py ties these to the file).
    plate = u.environment_model == "aluminium_plate"
    for path, x, hi, lo, unit in (
            ("ur10.environment_modulus", u.environment_modulus, 1e12,
             6000.0 * 0.05 / (math.pi * 1e-4), "Pa"),
            ("ur10.environment_stiffness", u.environment_stiffness, 1e7, 6000.0, "N/m")):
        _check_number(path, x, lo=0.0, hi=hi)
        if plate and 0 < x < lo:
            raise ScenarioError(f"{path}: must be 0 (keep the model's) or in [{lo:g}, {hi:g}] "
                                f"{unit} on the aluminium_plate, whose 50 mm layer then "
                                f"carries at least 300 N (got {x!r})")
    if u.environment_modulus > 0 and u.environment_stiffness > 0:
        raise ScenarioError("ur10.environment_stiffness: set it or ur10.environment_modulus, "
                            f"not both (got {u.environment_stiffness!r} and "
                            f"{u.environment_modulus!r})")
    _check_number("ur10.hold_gain", u.hold_gain, lo=0.0, hi=1.0 / s.controller.period
                  if s.controller.period > 0 else 1e3)
