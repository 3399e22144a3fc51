"""Scenario schema, in the style of Drake's examples/hardware_sim: dataclasses
of config structs, loaded with yaml_load_typed from a named scenario or a
file, then overridden by a --scenario_text YAML string.

Every field a user can set is checked by `validate`, which raises
ScenarioError with one line naming the field and its allowed range."""

import copy
import dataclasses as dc
import math
import os
from pathlib import Path

import yaml  # pyyaml ships with drake
from pydrake.common.yaml import yaml_load_typed

from diagrams.controllers import guarded_approach_speeds, max_target_bandwidth
from diagrams.estimators import ESTIMATORS, make_estimator
from diagrams.surfaces import plane_tilt, slides_along_plane, surface_tilt
from systems.bfgs_impedance_estimator import ANCHORS as BFGS_ANCHORS
from systems.bfgs_impedance_estimator import MODES as BFGS_MODES
from systems.hybrid_controller import GAIN_SCHEDULES
from systems.thresholded_force_sensor import DROPOUT_MODES

CONTACT_SWITCHES = ("flag", "hold")

SCENARIOS_FILE = Path(__file__).with_name("scenarios.yaml")
AXES = ("x", "y", "z")


class ScenarioError(ValueError):
    """A scenario a user gave is malformed or out of range."""


@dc.dataclass(frozen=True)
class Allowed:
    """The values a field may take: a number range (open or closed ends,
    integers only) or a set of choices. Read by `validate` and by the schema
    table (`schema_rows`), so a range is written once."""
    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False
    choices: tuple = ()

    def text(self) -> str:
        if self.choices:
            return "one of " + ", ".join(f"`{c}`" for c in self.choices)
        def number(x):
            return str(int(x)) if self.integer and math.isfinite(x) else f"{x:g}"
        lo = "(" if self.lo_open or self.lo == -math.inf else "["
        hi = ")" if self.hi_open or self.hi == math.inf else "]"
        kind = "integer in " if self.integer else ""
        return f"{kind}{lo}{number(self.lo)}, {number(self.hi)}{hi}"


POSITIVE = Allowed(lo=0.0, lo_open=True)
NONNEGATIVE = Allowed(lo=0.0)
# Sampling periods: below a microsecond a run would take days.
PERIOD = Allowed(lo=1e-6, hi=1.0)
UNIT_INTERVAL = Allowed(lo=0.0, hi=1.0)
# The most samples a run may log (a sample holds a few dozen numbers).
MAX_LOG_SAMPLES = 5_000_000
# A check written out in `validate` (the table prints the field's doc).
CUSTOM = None


def field(default, doc, unit="", allowed=CUSTOM, size=None):
    """A schema field: its default, what it means, its unit, the values it
    may take (`Allowed`, or CUSTOM) and, for a list, its length."""
    metadata = {"doc": doc, "unit": unit, "allowed": allowed, "size": size}
    if isinstance(default, (list, dict)):
        return dc.field(default_factory=lambda: copy.deepcopy(default), metadata=metadata)
    return dc.field(default=default, metadata=metadata)


STATIONS = ("point_mass", "ur10")
ENVIRONMENT_MODELS = ("aluminium_plate", "balloon", "balloon_box", "compliant_cylinder")
PROBE_TIPS = ("flat", "ball")  # ur10.probe_tip: models/tool.sdf, models/tool_ball.sdf
MODEL_FILE_SUFFIXES = (".sdf", ".urdf", ".xml")  # ur10.environment_model as a file
CONTACT_APPROXIMATIONS = ("sap", "lagged", "similar")  # Drake's discrete ones with hydroelastic


@dc.dataclass
class EnvironmentConfig:
    """Per axis, a Kelvin-Voigt surface (eq. 2), unknown to the controller."""
    stiffness: list[float] = field([1e4] * 3, "k_e per axis", "N/m", POSITIVE, 3)
    damping: list[float] = field([10.0] * 3, "b_e per axis", "N s/m", NONNEGATIVE, 3)
    surface_position: list[float] = field([0.05] * 3, "p_e per axis", "m",
                                          Allowed(-10.0, 10.0), 3)


@dc.dataclass
class PointMassConfig:
    """Eq. (1): the end effector as a point mass on three axes."""
    # Lighter than 10 g, the sampled loops' gains are far out of their range.
    mass: float = field(1.0, "M of eq. (1)", "kg", Allowed(1e-2, 1e4))
    viscous_friction: list[float] = field([0.0] * 3, "b per axis (the paper's is 0)",
                                          "N s/m", NONNEGATIVE, 3)
    initial_position: list[float] = field([0.0] * 3, "p(0)", "m", Allowed(-10.0, 10.0), 3)
    initial_velocity: list[float] = field([0.0] * 3, "p'(0)", "m/s", Allowed(-10.0, 10.0), 3)
    time_step: float = field(2e-4, "the plant's step; it samples the controller every step",
                             "s", Allowed(1e-6, 0.1))


@dc.dataclass
class SensorConfig:
    """The thresholded force sensor and its imperfections (0 = off)."""
    threshold: float = field(5.0, "beta: every axis reads 0 while the norm is not above it; "
                             "below the norm of controller.desired_force", "N", NONNEGATIVE)
    noise_std: list[float] = field([0.0] * 3, "white noise, one sigma per axis", "N",
                                   NONNEGATIVE, 3)
    period: float = field(2e-4, "the sampling period", "s", PERIOD)
    seed: int = field(0, "the noise's seed (counter-based draws)", "",
                      Allowed(0, 2**32 - 1, integer=True))
    lowpass_cutoff_hz: float = field(0.0, "first-order low-pass cutoff, up to Nyquist",
                                     "Hz", NONNEGATIVE)
    bias: list[float] = field([0.0] * 3, "constant offset", "N", Allowed(-1e4, 1e4), 3)
    bias_walk_std: list[float] = field([0.0] * 3, "bias random walk", "N/sqrt(s)",
                                       NONNEGATIVE, 3)
    quantum: float = field(0.0, "quantisation step", "N", Allowed(0.0, 1e3))
    range: float = field(0.0, "saturation at +-range; above every desired force component",
                         "N", NONNEGATIVE)
    spike_probability: float = field(0.0, "per sample", "", UNIT_INTERVAL)
    spike_magnitude: float = field(0.0, "added to every axis with a random sign", "N",
                                   Allowed(0.0, 1e4))
    dropout_probability: float = field(0.0, "per sample", "", UNIT_INTERVAL)
    dropout_mode: str = field("stale", "a dropped sample repeats the last one (stale) or "
                              "reads NaN", "", Allowed(choices=DROPOUT_MODES))
    delay_samples: int = field(0, "pure delay, in sensor periods", "",
                               Allowed(0, 1000, integer=True))


@dc.dataclass
class EstimatorConfig:
    """The environment-impedance estimator (Section 3)."""
    type: str = field("bfgs", "the estimator (diagrams/estimators.py)", "",
                      Allowed(choices=tuple(ESTIMATORS)))
    mode: str = field("windowed", "windowed (the last `window` contact samples), cumulative "
                      "(every contact sample since contact began, restarted by a change "
                      "test), or Algorithm 1 as printed (docs/design.md)",
                      "", Allowed(choices=BFGS_MODES))
    period: float = field(1e-3, "the sampling period", "s", PERIOD)
    z0: list[float] = field([1000.0, 0.0], "the initial guess [k0, b0]: k0 in (0, 1e8] N/m, "
                            "b0 in [0, 1e6] N s/m", "", CUSTOM, 2)
    delta1: float = field(0.1, "eq. (21)", "", Allowed(0.0, 1.0, lo_open=True, hi_open=True))
    delta2: float = field(0.5, "eq. (22); in [delta1, 1)", "")
    epsilon: float = field(1e-3, "gradient tolerance (N in the windowed mode)", "", POSITIVE)
    window: int = field(20, "contact samples in the windowed cost", "",
                        Allowed(3, 10000, integer=True))
    anchor: str = field("newest", "what the windowed cost's differences and eq. (9) are "
                        "taken to: the newest sample, or the window's means", "",
                        Allowed(choices=BFGS_ANCHORS))
    reject_repeated_readings: bool = field(False, "a reading repeated exactly is stale: "
                                           "reject it")
    max_iterations: int = field(50, "BFGS iterations per sample and axis", "",
                                Allowed(1, 10000, integer=True))
    min_position_excitation: float = field(1e-7, "RMS of position changes in the window",
                                           "m", NONNEGATIVE)
    min_velocity_excitation: float = field(1e-5, "RMS of velocity changes in the window",
                                           "m/s", NONNEGATIVE)
    min_decorrelation: float = field(1e-6, "1 - rho^2 of position and velocity changes", "",
                                     UNIT_INTERVAL)
    force_noise_std: float = field(0.0, "the least residual noise assumed in a fit", "N",
                                   NONNEGATIVE)
    max_stiffness_error: float = field(0.05, "hold fits whose k standard error is larger "
                                       "(relative)", "", POSITIVE)
    outlier_threshold: float = field(0.0, "reject samples the estimate misses by more (0: "
                                     "off)", "N", NONNEGATIVE)
    max_consecutive_outliers: int = field(5, "then accept: the environment changed", "",
                                          Allowed(0, 10000, integer=True))
    lowpass_cutoff_hz: float = field(0.0, "the first-order low-pass the force reading went "
                                     "through, if known (the sensor's "
                                     "lowpass_cutoff_hz): the windowed and cumulative "
                                     "modes pass position and velocity through the same "
                                     "filter (0: off)", "Hz", Allowed(0.0, 1e6))
    change_samples: int = field(10, "the cumulative mode's change test: samples per test",
                                "", Allowed(1, 10000, integer=True))
    change_false_alarm: float = field(1e-6, "the cumulative mode's change test: the "
                                      "probability that a test restarts the statistics "
                                      "while the model holds", "",
                                      Allowed(0.0, 1.0, lo_open=True, hi_open=True))
    parameters: dict[str, float] = field({}, "the peer estimators' (type != bfgs) keyword "
                                         "arguments, by name")


@dc.dataclass
class ControllerConfig:
    """The switching controller, eqs. (4)-(6)."""
    period: float = field(0.0, "0: sampled by the plant every step, no latency; > 0: the "
                          "speed-control mode's period", "s", UNIT_INTERVAL)
    mass: float = field(1.0, "M", "kg", POSITIVE)
    kp1: list[float] = field([1000.0] * 3, "motion stiffness", "N/m", NONNEGATIVE, 3)
    kd: list[float] = field([100.0] * 3, "motion damping", "N s/m", NONNEGATIVE, 3)
    kp2: list[float] = field([10.0] * 3, "force gain", "", NONNEGATIVE, 3)
    bf: list[float] = field([1.0] * 3, "fixed damping b_f", "N s/m", NONNEGATIVE, 3)
    virtual_damping_gain: list[float] = field([1e4] * 3, "lambda of eq. (6)", "N s/m^2",
                                              NONNEGATIVE, 3)
    max_virtual_damping: list[float] = field([2000.0] * 3, "b_v_max of eq. (6)", "N s/m",
                                             NONNEGATIVE, 3)
    # The surfaces push, never pull: a negative desired force cannot be reached.
    desired_force: list[float] = field([10.0] * 3, "F_d", "N", Allowed(0.0, 1e4), 3)
    implicit_damping: bool = field(False, "speed-control mode (period > 0) only: b_sem "
                                   "acts on the new velocity")
    gain_schedule: str = field("paper", "paper: the fixed k_p2, b_f, b_v above; estimate: "
                               "k_p2 and b_sem from the estimator's (k, b) "
                               "(docs/controller.md)", "", Allowed(choices=GAIN_SCHEDULES))
    damping_ratio: float = field(1.0, "zeta of the scheduled contact loop", "",
                                 Allowed(0.1, 10.0))
    target_bandwidth: float = field(0.0, "w of the scheduled loop; 0: half the largest "
                                    "stable one at the period (0.35 of it in the speed "
                                    "mode), at most 0.8 of it", "rad/s",
                                    NONNEGATIVE)
    max_expected_stiffness: float = field(1e6, "the stiffest environment allowed (the "
                                          "gains before an estimate); at least the "
                                          "environment's", "N/m",
                                          Allowed(0.0, 1e9, lo_open=True))
    guarded_approach: bool = field(False, "limit the free-motion approach speed so that "
                                   "the impact bound beta + k_max v (T + latency) stays "
                                   "below (1 - margin) F_d")
    guarded_approach_margin: float = field(0.1, "fraction of F_d", "",
                                           Allowed(0.0, 1.0, hi_open=True))
    max_contact_speed: float = field(0.25, "with gain_schedule estimate: the scheduled "
                                     "loop's bandwidth limited so that a step of F_d "
                                     "moves the probe at most this fast", "m/s",
                                     Allowed(0.0, 100.0, lo_open=True))
    contact_switch: str = field("flag", "flag: force control while the sensor reads "
                                "contact (the paper's switch); hold: also, after a "
                                "detection, while the probe stays at or past the "
                                "detection point (docs/controller.md)", "",
                                Allowed(choices=CONTACT_SWITCHES))


@dc.dataclass
class TrajectoryConfig:
    """The free-motion desired trajectory, per axis a polynomial in time:
    p_d(t) = c0 + c1 t + c2 t^2 + ..."""
    polynomial: list[list[float]] = field(
        [[0.0, 0.05], [0.0, 0.05], [0.0, 0.05]],
        "per axis the coefficients [c0, c1, c2, ...] of p_d(t) = c0 + c1 t + c2 t^2 + ..., "
        "each in [-1e3, 1e3]", "m, m/s, ...")


@dc.dataclass
class SafetyConfig:
    """The protective stop (systems/protective_stop.py): when one limit is
    crossed the command is taken away (the force command at once; the UR10's
    speed command ramped down at stop_deceleration) and the run ends with
    the verdict protective_stop. The defaults never trip on the named
    scenarios: the point mass under the paper's gains peaks at 59 N and
    1.9 m/s on sim 1 (the force branch's first sample pushes hard); the
    UR10 scenarios set limits of their own."""
    max_force: float = field(500.0, "on the norm of the measured force; above the desired "
                             "force's norm", "N", Allowed(0.0, 1e9, lo_open=True))
    max_tip_speed: float = field(5.0, "on the norm of the tool's velocity", "m/s",
                                 Allowed(0.0, 100.0, lo_open=True))
    # A soft point-mass surface (100 N/m) pressed with 50 N is 0.5 m deep.
    max_penetration: float = field(1.0, "past the estimated surface (before an estimate: "
                                   "past detection)", "m", Allowed(0.0, 10.0, lo_open=True))
    period: float = field(0.0, "how often the limits are checked; 0: the estimator's "
                          "period, else in [1e-6, 1]", "s", UNIT_INTERVAL)
    stop_deceleration: float = field(10.0, "the speed command's ramp to zero (speed mode)",
                                     "m/s^2", Allowed(0.0, 1e3, lo_open=True))


@dc.dataclass
class Ur10Config:
    """The experiments' station: a UR10 with a wrist sensor and a probe
    against an environment model, in a MultibodyPlant with hydroelastic
    contact. The controller works along the task frame's z axis (world -z,
    down); it is never told where the surface is."""
    environment_model: str = field("aluminium_plate", "one of `aluminium_plate`, `balloon` "
                                   "(a sphere), `balloon_box`, `compliant_cylinder` (a "
                                   "horizontal drum, with the ball probe), or a model file's "
                                   "path")
    surface_position: list[float] = field([-0.688, -0.164, 0.49], "the surface, world "
                                          "(the truth)", "m", Allowed(-3.0, 3.0), 3)
    start_gap: float = field(0.01, "the tip starts this far above the surface", "m",
                             Allowed(0.0, 0.5))
    approach_speed: float = field(0.03, "the free-motion speed toward the surface", "m/s",
                                  Allowed(0.0, 0.5, lo_open=True))
    time_step: float = field(2.5e-3, "the plant's (and the joint servo's) step", "s",
                             Allowed(0.0, 0.01, lo_open=True))
    contact_approximation: str = field("sap", "Drake's discrete contact approximation: sap "
                                       "(Kelvin-Voigt), lagged or similar (Hunt-Crossley)",
                                       "", Allowed(choices=CONTACT_APPROXIMATIONS))
    joint_stiffness: list[float] = field([1e6, 1e6, 5e5, 2e4, 2e4, 2e4], "the joint "
                                         "servo's", "N m/rad", POSITIVE, 6)
    joint_damping: list[float] = field([3000.0, 3000.0, 1500.0, 60.0, 60.0, 60.0],
                                       "the joint servo's", "N m s/rad", NONNEGATIVE, 6)
    hold_gain: float = field(10.0, "the five held directions of the speed command; at most "
                             "1 / controller.period", "1/s", NONNEGATIVE)
    environment_modulus: float = field(0.0, "replaces the model's hydroelastic modulus (0: "
                                       "keep; on the plate at least 9.55e5)", "Pa",
                                       Allowed(0.0, 1e12))
    environment_stiffness: float = field(0.0, "sets the environment's tangent stiffness at "
                                         "the press F_d through its modulus (a box's k = "
                                         "E A / H; 0: keep; on the plate at least 3000); "
                                         "exclusive with environment_modulus",
                                         "N/m", Allowed(0.0, 1e7))
    probe_face_side: float = field(0.0, "the side of the probe's square pressing face "
                                   "(0: the tool model's, sqrt(pi) x 10 mm)", "m",
                                   Allowed(0.0, 1.0))
    probe_tip: str = field("flat", "the probe's end: flat (models/tool.sdf, its square "
                           "face) or ball (models/tool_ball.sdf, a 20 mm radius ball)", "",
                           Allowed(choices=PROBE_TIPS))
    surface_rpy_deg: list[float] = field([0.0, 0.0, 0.0], "[roll, pitch, yaw] of the "
                                         "surface frame (RollPitchYaw, about the surface "
                                         "point; the tilt, its z axis's angle from world "
                                         "up, at most 30 deg); the probe's flat face is "
                                         "mounted parallel to it (a ball probe stays "
                                         "vertical); the loop is not told",
                                         "deg", Allowed(-180.0, 180.0), 3)
    surface_friction: float = field(0.0, "Coulomb's mu between the probe and the "
                                    "environment (both geometries' friction; 0: the "
                                    "models')", "", CUSTOM)
    plane_loop: bool = field(False, "run the plane task (diagrams/tasks.py PlaneTask): the "
                             "plane estimator, the controller in its estimated frame, "
                             "speedl in 3-D translation; approach along world down, press "
                             "with |controller.desired_force| along the estimated normal for "
                             "settle_time, then slide in the estimated plane")
    settle_time: float = field(1.0, "the plane task's press before the slide, from contact",
                               "s", Allowed(0.0, 100.0))
    slide_distance: float = field(0.10, "the plane task's slide", "m", Allowed(0.0, 0.2))
    slide_speed: float = field(0.02, "the plane task's slide speed", "m/s",
                               Allowed(0.0, 0.1, lo_open=True))
    slide_heading_deg: float = field(0.0, "the plane task's slide heading: world [cos h, "
                                     "sin h, 0] projected on the estimated plane", "deg",
                                     Allowed(-180.0, 180.0))
    max_normal_std: float = field(0.5, "the plane task's estimator: the angular standard "
                                  "error at which the geometric normal replaces the force's "
                                  "direction (tilted_plane.max_normal_std's, at the UR10's "
                                  "100 Hz)", "deg", Allowed(0.0, 10.0, lo_open=True))
    forgetting_time: float = field(0.0, "the plane task's estimator: the time constant of "
                                   "the exponential forgetting of its moments, so that it "
                                   "tracks a turning normal (0: none, the whole contact "
                                   "weighs equally; else at least 10 estimator periods)", "s",
                                   Allowed(0.0, 100.0))


@dc.dataclass
class TiltedPlaneConfig:
    """The point mass against one tilted plane with friction
    (systems/tilted_plane_plant.py) instead of the per-axis surfaces: the
    plane estimator (systems/plane_impedance_estimator.py) and the
    controller in its estimated frame (systems/plane_hybrid_controller.py),
    neither told the tilt. The task: approach along world down at
    approach_speed from plant.initial_position, press with the norm of
    controller.desired_force along the estimated normal for settle_time,
    then slide. The controller's motion and tangential gains are
    controller.kp1[0], kd[0], its force branch's kp2[2], bf[2],
    virtual_damping_gain[2], max_virtual_damping[2]; the estimator is
    estimator's (bfgs, cumulative)."""
    enabled: bool = field(False, "use the tilted plane on the point_mass station (the "
                          "environment section is then unused)")
    roll: float = field(0.0, "the plane's roll; the tilt, the normal's angle from world up, "
                        "at most 30 deg", "deg", Allowed(-30.0, 30.0))
    pitch: float = field(15.0, "the plane's pitch (RollPitchYaw: the normal is its z axis)",
                         "deg", Allowed(-30.0, 30.0))
    yaw: float = field(0.0, "the plane's yaw", "deg", Allowed(-180.0, 180.0))
    point: list[float] = field([0.0, 0.0, 0.0], "a point of the plane (the truth)", "m",
                               Allowed(-10.0, 10.0), 3)
    stiffness: float = field(1e4, "k of k_e = k n n'", "N/m", Allowed(0.0, 1e8, lo_open=True))
    damping: float = field(10.0, "b of b_e = b n n'", "N s/m", Allowed(0.0, 1e6))
    friction: float = field(0.3, "Coulomb's mu", "", Allowed(0.0, 1.0))
    stiction_speed: float = field(1e-4, "below it the friction is viscous, mu F_n / v_s "
                                  "(regularised stiction)", "m/s",
                                  Allowed(0.0, 1e-2, lo_open=True))
    approach_speed: float = field(0.02, "along world down until contact", "m/s",
                                  Allowed(0.0, 1.0, lo_open=True))
    settle_time: float = field(0.5, "the press before the slide, from contact", "s",
                               Allowed(0.0, 100.0))
    slide_direction: list[float] = field([1.0, 0.0, 0.0], "world; the slide goes along its "
                                         "projection on the estimated plane (within 60 deg "
                                         "of the plane)", "", Allowed(-1.0, 1.0), 3)
    slide_distance: float = field(0.03, "how far the slide goes", "m", Allowed(0.0, 1.0))
    slide_speed: float = field(0.02, "the slide's speed", "m/s", Allowed(0.0, 1.0, lo_open=True))
    min_slide_speed: float = field(1e-3, "the estimator's: the speed from which a contact "
                                   "sample constrains the normal", "m/s",
                                   Allowed(0.0, 1.0, lo_open=True))
    min_slide: float = field(5e-4, "the estimator's: the contact points' spread from which "
                             "their direction is a tangent", "m", Allowed(0.0, 1.0, lo_open=True))
    max_normal_std: float = field(0.2, "the estimator's: the angular standard error at "
                                  "which the geometric normal replaces the force's direction",
                                  "deg", Allowed(0.0, 10.0, lo_open=True))


@dc.dataclass
class Scenario:
    """Everything one run needs; see diagrams/scenarios.yaml for examples."""
    station: str = field("point_mass", "point_mass (the simulations) or ur10 (the "
                         "experiments)", "", Allowed(choices=STATIONS))
    simulation_duration: float = field(3.0, "simulated time", "s",
                                       Allowed(0.0, 3600.0, lo_open=True))
    log_period: float = field(2e-4, "the loop's logging period; at most "
                              f"{MAX_LOG_SAMPLES:.0e} samples a run", "s", PERIOD)
    environment: EnvironmentConfig = dc.field(default_factory=EnvironmentConfig)
    plant: PointMassConfig = dc.field(default_factory=PointMassConfig)
    sensor: SensorConfig = dc.field(default_factory=SensorConfig)
    estimator: EstimatorConfig = dc.field(default_factory=EstimatorConfig)
    controller: ControllerConfig = dc.field(default_factory=ControllerConfig)
    desired_trajectory: TrajectoryConfig = dc.field(default_factory=TrajectoryConfig)
    ur10: Ur10Config = dc.field(default_factory=Ur10Config)
    safety: SafetyConfig = dc.field(default_factory=SafetyConfig)
    tilted_plane: TiltedPlaneConfig = dc.field(default_factory=TiltedPlaneConfig)


def sections(s: Scenario):  # -> Iterator[tuple[str, object]]
    """(name, config) of the scenario's top level ("") and its sections, in
    schema order."""
    yield "", s
    for f in dc.fields(s):
        if dc.is_dataclass(f.type):
            yield f.name, getattr(s, f.name)


def schema_rows():
    """The schema table: (field path, default, unit, allowed, meaning) for
    every field, in schema order (docs/scenarios.md is generated from it)."""
    for section, config in sections(Scenario()):
        for f in dc.fields(config):
            if dc.is_dataclass(f.type):
                continue
            allowed = f.metadata.get("allowed")
            size = f.metadata.get("size")
            text = "" if allowed is None else allowed.text()
            if size and allowed is not None:
                text = f"{size} x {text}"
            yield (f"{section}.{f.name}" if section else f.name, getattr(config, f.name),
                   f.metadata.get("unit", ""), text, f.metadata.get("doc", ""))


def schema_markdown() -> str:
    """docs/scenarios.md: the schema table, generated from `schema_rows`."""
    def cell(x):
        return str(x).replace("|", "\\|")
    lines = [
        "# Scenario fields",
        "",
        "Generated from the schema (`diagrams/scenario.py`) by `scripts/scenario_schema.py`;",
        "a test keeps it in step with the code. Do not edit by hand.",
        "",
        "A scenario is the dataclass `Scenario`, loaded from a named entry of",
        "`diagrams/scenarios.yaml` or a YAML file with Drake's `yaml_load_typed`, then",
        "overridden by `--scenario_text` (nested partial overrides keep the other fields).",
        "Every field is checked against the values below; a bad one exits with code 2 and",
        "one line naming the field and its range. Checks that involve several fields are",
        "listed after the table.",
        "",
        "| field | default | unit | allowed | meaning |",
        "|---|---|---|---|---|",
    ]
    for path, default, unit, allowed, doc in schema_rows():
        lines.append(f"| `{path}` | `{cell(default)}` | {cell(unit)} | {cell(allowed)} | "
                     f"{cell(doc)} |")
    lines += ["", "Checks across fields:", ""]
    lines += [f"* {line}" for line in CROSS_FIELD_CHECKS]
    return "\n".join(lines) + "\n"


# What `validate` checks beyond each field's own values (the schema page
# lists these).
CROSS_FIELD_CHECKS = (
    "`sensor.lowpass_cutoff_hz` at most Nyquist, 0.5 / `sensor.period`.",
    "`sensor.threshold` below the norm of `controller.desired_force` (or contact at F_d is "
    "never detected); `sensor.range`, when set, above every desired force component; "
    "`safety.max_force` above the desired force's norm.",
    "`estimator.z0`: k0 in (0, 1e8] N/m, b0 in [0, 1e6] N s/m; `estimator.delta2` in "
    "[`delta1`, 1); `estimator.parameters` only for the peers, each checked by its "
    "estimator's constructor.",
    f"`log_period` at least `simulation_duration` / {MAX_LOG_SAMPLES:.0e}.",
    "`safety.period` 0 or at least 1e-6 s.",
    "`controller.target_bandwidth` at most 0.8 of the largest stable bandwidth at the loop's "
    "period; `controller.max_expected_stiffness` at least every `environment.stiffness` "
    "with the `estimate` schedule or the guarded approach (on the UR10 the model's k, "
    "checked when the station is built; the guarded approach limits "
    "`ur10.approach_speed` there, docs/controller.md).",
    "On the `ur10` station: no `environment`, `plant` or `desired_trajectory` field (the "
    "environment is the model, the plant the arm, the approach `ur10.approach_speed`), the "
    "x and y components of `controller.desired_force` 0 (the loop is 1-D along the task z "
    "axis), `controller.period` > 0, `ur10.hold_gain` at most 1 / `controller.period`, "
    "`ur10.environment_modulus` and `ur10.environment_stiffness` not both, and a desired "
    "force at most half the environment model's capacity (checked when the station is "
    "built). On the `point_mass` station: no `ur10` field.",
    "`tilted_plane`: its fields only with `tilted_plane.enabled` and on the `point_mass` "
    "station; the tilt (the normal's angle from world up) at most 30 deg; "
    "`tilted_plane.slide_direction` within 60 deg of the plane; `controller.period` 0, "
    "`controller.gain_schedule` paper, no guarded approach, `estimator.type` bfgs and "
    "`estimator.mode` cumulative.",
    "`ur10.surface_rpy_deg`: the tilt (the surface frame's z axis's angle from world up) at "
    "most 30 deg; `ur10.surface_friction` 0 (the models') or in [0.2, 0.5]; "
    "`ur10.settle_time`, `ur10.slide_distance`, `ur10.slide_speed`, "
    "`ur10.slide_heading_deg`, `ur10.max_normal_std` and `ur10.forgetting_time` only with "
    "`ur10.plane_loop`, which takes "
    "`controller.gain_schedule` paper, no guarded approach, `controller.contact_switch` "
    "flag, `estimator.type` bfgs and `estimator.mode` cumulative (any heading is within 30 deg "
    "of the plate's plane); `ur10.forgetting_time` 0 or at least 10 `estimator.period`s.",
    "`ur10.probe_tip`: flat on `aluminium_plate`, `balloon` or `balloon_box`; ball on "
    "`aluminium_plate`, `balloon_box` or `compliant_cylinder`, with `ur10.probe_face_side` "
    "0.",
)


def parse_yaml(text):
    """YAML text as Python data (safe), parsed by libyaml where pyyaml has
    it: the pure-Python parser cost a short run a fifth of its time."""
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


_scenarios_cache = {}


def _scenarios_file() -> tuple[str, dict]:
    """scenarios.yaml's text and its parsed entries, read once per change of
    the file (callers copy what they change)."""
    st = SCENARIOS_FILE.stat()
    key = (str(SCENARIOS_FILE), st.st_mtime_ns, st.st_size)
    if _scenarios_cache.get("key") != key:
        text = SCENARIOS_FILE.read_text()
        _scenarios_cache.update(key=key, text=text, data=parse_yaml(text), named={})
    return _scenarios_cache["text"], _scenarios_cache["data"]


def scenario_names() -> list[str]:
    """The named scenarios in diagrams/scenarios.yaml."""
    return [k for k in _scenarios_file()[1] if not k.startswith(".")]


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


def _load(text, child_name=None, defaults=None, data=None):
    """A Scenario from YAML text (its entry child_name), over defaults;
    data: the text already parsed."""
    if data is None:
        try:
            data = parse_yaml(text)
        except yaml.YAMLError as e:
            raise ScenarioError("scenario: not valid YAML: " + " ".join(str(e).split())) \
                from None
    if child_name is not None:
        data = data[child_name]
    _check_shape(data if data is not None else {}, Scenario, "")
    try:
        return yaml_load_typed(schema=Scenario, data=text, child_name=child_name,
                               defaults=defaults if defaults is not None else Scenario())
    except (RuntimeError, ValueError, TypeError) as e:
        raise ScenarioError("scenario: " + " ".join(str(e).split())) from None


def _named(name, inheriting=()):
    """The named scenario of scenarios.yaml. An entry with `base: OTHER`
    is OTHER with the entry's fields overriding it (nested partial
    overrides keep the other fields, as --scenario_text does). Loaded once
    per change of the file; each call returns its own copy."""
    _scenarios_file()
    named = _scenarios_cache["named"]
    if name not in named:
        named[name] = _load_named(name, inheriting)
    return copy.deepcopy(named[name])


def _load_named(name, inheriting):
    text, entries = _scenarios_file()
    entry = entries[name]
    base = entry.get("base") if isinstance(entry, dict) else None
    if base is None:
        return _load(text, child_name=name, data=entries)
    if base not in scenario_names() or base in inheriting:
        raise ScenarioError(f"{name}.base: must name another scenario of "
                            f"{SCENARIOS_FILE.name}, without a cycle (got {base!r})")
    body = {key: value for key, value in entry.items() if key != "base"}
    return _load(yaml.safe_dump(body), defaults=_named(base, inheriting + (name,)))


def load_scenario(scenario: str, scenario_text: str | None = None) -> "Scenario":
    """A Scenario from a name in scenarios.yaml or a path to a YAML file,
    overridden by the YAML string scenario_text, then validated."""
    if os.path.isfile(scenario):
        result = _load(Path(scenario).read_text())
    elif scenario in scenario_names():
        result = _named(scenario)
    else:
        raise ScenarioError(
            f"scenario: '{scenario}' is neither a file nor one of {scenario_names()}")
    return overridden(result, scenario_text)


def overridden(scenario: "Scenario", scenario_text: str | None) -> "Scenario":
    """A copy of scenario overridden by the YAML string scenario_text (nested
    partial overrides keep the other fields), validated."""
    result = _load(scenario_text, defaults=copy.deepcopy(scenario)) if scenario_text \
        else scenario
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


def _check_allowed(path, x, allowed):
    """One value against its Allowed."""
    if allowed.choices:
        if x not in allowed.choices:
            raise ScenarioError(f"{path}: must be one of {list(allowed.choices)} (got {x!r})")
        return
    _check_number(path, x, lo=allowed.lo, hi=allowed.hi, lo_open=allowed.lo_open,
                  hi_open=allowed.hi_open, integer=allowed.integer)


def _check_fields(s):
    """Every field with an `Allowed` in its metadata, in schema order."""
    for section, config in sections(s):
        for f in dc.fields(config):
            allowed = f.metadata.get("allowed")
            if allowed is None:
                continue
            path = f"{section}.{f.name}" if section else f.name
            value, size = getattr(config, f.name), f.metadata["size"]
            if size is None:
                _check_allowed(path, value, allowed)
                continue
            if not isinstance(value, list) or len(value) != size:
                raise ScenarioError(f"{path}: must be a list of {size} numbers (got {value!r})")
            for i, x in enumerate(value):
                _check_allowed(f"{path}[{i}]", x, allowed)


def _check_vector(path, xs, n=3, **kw):
    if not isinstance(xs, list) or len(xs) != n:
        raise ScenarioError(f"{path}: must be a list of {n} numbers (got {xs!r})")
    for i, x in enumerate(xs):
        _check_number(f"{path}[{i}]", x, **kw)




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
    c = s.controller
    _check_number("controller.target_bandwidth", c.target_bandwidth, lo=0.0,
                  hi=max_target_bandwidth(s))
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


# The steepest plane the tilted-plane task takes (deg), as far as its tests
# and docs/tilted_plane.md go.
MAX_TILT = 30.0


def _check_tilted_plane(s):
    """The tilted plane: its tilt, its slide direction, and the loop it
    runs (the point mass, the paper's fixed gains at period 0, the
    cumulative BFGS)."""
    t = s.tilted_plane
    if t == TiltedPlaneConfig():
        return
    if s.station != "point_mass":
        raise ScenarioError("tilted_plane: has no effect on the ur10 station; remove it")
    if not t.enabled:
        unused = _default_fields(t, TiltedPlaneConfig())
        raise ScenarioError(f"tilted_plane.{unused[0]}: has no effect unless "
                            "tilted_plane.enabled is true; remove it (or enable the plane)")
    tilt = plane_tilt(t)
    if tilt > MAX_TILT:
        raise ScenarioError(f"tilted_plane.roll, tilted_plane.pitch: the tilt must be in "
                            f"[0, {MAX_TILT:g}] deg (got {tilt:.4g})")
    if not slides_along_plane(t):
        raise ScenarioError("tilted_plane.slide_direction: must be within 60 deg of the plane "
                            f"(got {t.slide_direction!r})")
    c, e = s.controller, s.estimator
    for path, value, need in (("controller.period", c.period, 0.0),
                              ("controller.gain_schedule", c.gain_schedule, "paper"),
                              ("controller.guarded_approach", c.guarded_approach, False),
                              ("estimator.type", e.type, "bfgs"),
                              ("estimator.mode", e.mode, "cumulative")):
        if value != need:
            raise ScenarioError(f"{path}: must be {need!r} with tilted_plane.enabled "
                                f"(got {value!r})")


# The plane task's fields on the UR10 (inert unless ur10.plane_loop is true).
UR10_PLANE_FIELDS = ("settle_time", "slide_distance", "slide_speed", "slide_heading_deg",
                     "max_normal_std", "forgetting_time")
# The environment models a probe tip can press (the others' force law is not
# derived: a flat face cannot follow the cylinder's curve, and a ball on the
# balloon's sphere is not modelled).
PROBE_TIP_MODELS = {"flat": ("aluminium_plate", "balloon", "balloon_box"),
                    "ball": ("aluminium_plate", "balloon_box", "compliant_cylinder")}
# ur10.forgetting_time, when set: at least this many estimator periods.
MIN_FORGETTING_PERIODS = 10
# ur10.surface_friction's range, when set (0 keeps the models' friction).
SURFACE_FRICTION = (0.2, 0.5)


def plane_task(s: Scenario) -> bool:
    """Whether the scenario runs the plane task (diagrams/tasks.py PlaneTask):
    the point mass's tilted_plane.enabled or the UR10's ur10.plane_loop."""
    return s.tilted_plane.enabled if s.station == "point_mass" else s.ur10.plane_loop


def _check_ur10_surface(s):
    """The UR10's surface pose and friction, and the plane task's loop."""
    u = s.ur10
    tilt = surface_tilt(u)
    if tilt > MAX_TILT:
        raise ScenarioError(f"ur10.surface_rpy_deg: the tilt (the surface's normal from "
                            f"world up) must be in [0, {MAX_TILT:g}] deg (got {tilt:.4g} "
                            f"from {u.surface_rpy_deg!r})")
    lo, hi = SURFACE_FRICTION
    if u.surface_friction != 0 and not lo <= u.surface_friction <= hi:
        raise ScenarioError(f"ur10.surface_friction: must be 0 (the models') or in "
                            f"[{lo:g}, {hi:g}] (got {u.surface_friction!r})")
    models = PROBE_TIP_MODELS[u.probe_tip]
    if not u.environment_model.endswith(MODEL_FILE_SUFFIXES) and \
            u.environment_model in ENVIRONMENT_MODELS and u.environment_model not in models:
        raise ScenarioError(f"ur10.probe_tip: the {u.probe_tip} probe presses only "
                            f"{', '.join(models)} (got {u.environment_model!r})")
    if u.probe_tip == "ball" and u.probe_face_side != 0:
        raise ScenarioError("ur10.probe_face_side: must be 0 with ur10.probe_tip ball (the "
                            f"ball has no face; got {u.probe_face_side!r})")
    least = MIN_FORGETTING_PERIODS * s.estimator.period
    if u.forgetting_time != 0 and u.forgetting_time < least:
        raise ScenarioError(f"ur10.forgetting_time: must be 0 (none) or at least {least:g} s, "
                            f"{MIN_FORGETTING_PERIODS} estimator periods (got "
                            f"{u.forgetting_time!r})")
    if not u.plane_loop:
        defaults = Ur10Config()
        for name in UR10_PLANE_FIELDS:
            if getattr(u, name) != getattr(defaults, name):
                raise ScenarioError(f"ur10.{name}: has no effect unless ur10.plane_loop is "
                                    "true; remove it (or set ur10.plane_loop)")
        return
    c, e = s.controller, s.estimator
    for path, value, need in (("controller.gain_schedule", c.gain_schedule, "paper"),
                              ("controller.guarded_approach", c.guarded_approach, False),
                              ("controller.contact_switch", c.contact_switch, "flag"),
                              ("estimator.type", e.type, "bfgs"),
                              ("estimator.mode", e.mode, "cumulative")):
        if value != need:
            raise ScenarioError(f"{path}: must be {need!r} with ur10.plane_loop "
                                f"(got {value!r})")


def validate(s: Scenario) -> None:
    """Raise ScenarioError naming the first field out of its range: each
    field against the `Allowed` of its schema entry, then the checks that
    involve several fields."""
    _check_fields(s)
    if 0 < s.safety.period < PERIOD.lo:
        raise ScenarioError(f"safety.period: must be 0 or in [{PERIOD.lo:g}, 1] "
                            f"(got {s.safety.period!r})")
    r = s.sensor
    _check_number("sensor.lowpass_cutoff_hz", r.lowpass_cutoff_hz, lo=0.0,
                  hi=0.5 / r.period)  # up to Nyquist
    t = s.estimator
    _check_vector("estimator.z0", t.z0, n=2, lo=0.0, hi=1e8)
    # The initial guess [k0, b0]: within what any environment here can be.
    _check_number("estimator.z0[0]", t.z0[0], lo=0.0, lo_open=True, hi=1e8)
    _check_number("estimator.z0[1]", t.z0[1], lo=0.0, hi=1e6)
    _check_number("estimator.delta2", t.delta2, lo=t.delta1, hi=1.0, hi_open=True)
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
    _check_tilted_plane(s)
    if s.station == "ur10":
        _check_ur10_surface(s)
    _check_reachable(s)
    u = s.ur10
    if u.environment_model.endswith(MODEL_FILE_SUFFIXES):
        if not os.path.isfile(u.environment_model):
            raise ScenarioError(f"ur10.environment_model: no such model file "
                                f"{u.environment_model!r}")
    elif u.environment_model not in ENVIRONMENT_MODELS:
        raise ScenarioError(f"ur10.environment_model: must be one of "
                            f"{list(ENVIRONMENT_MODELS)} or a path to a model file "
                            f"(got {u.environment_model!r})")
    # The plate's compliant layer (H = 100 mm, tip face A = pi 1e-4 m^2) carries
    # k H before the probe punches through: at least 300 N from k = 3000 N/m,
    # E = k H / A = 9.55e5 Pa (tests/test_models.py ties these to the file).
    plate = u.environment_model == "aluminium_plate"
    for path, x, hi, lo, unit in (
            ("ur10.environment_modulus", u.environment_modulus, 1e12,
             3000.0 * 0.1 / (math.pi * 1e-4), "Pa"),
            ("ur10.environment_stiffness", u.environment_stiffness, 1e7, 3000.0, "N/m")):
        if plate and 0 < x < lo:
            raise ScenarioError(f"{path}: must be 0 (keep the model's) or in [{lo:g}, {hi:g}] "
                                f"{unit} on the aluminium_plate, whose 100 mm layer then "
                                f"carries at least 300 N (got {x!r})")
    if u.environment_modulus > 0 and u.environment_stiffness > 0:
        raise ScenarioError("ur10.environment_stiffness: set it or ur10.environment_modulus, "
                            f"not both (got {u.environment_stiffness!r} and "
                            f"{u.environment_modulus!r})")
    _check_number("ur10.hold_gain", u.hold_gain, lo=0.0, hi=1.0 / s.controller.period
                  if s.controller.period > 0 else 1e3)
