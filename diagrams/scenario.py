"""The scenario schema, in the style of Drake's examples/hardware_sim: a
`Scenario` of config structs whose variants are tagged unions (the station,
the environment, the task, the estimator), loaded with yaml_load_typed from
a named scenario or a file, then overridden by a --scenario_text YAML
string (diagrams/schema.py: an override that leaves out a variant's tag
keeps the current variant; changing the variant takes its tag).

Each builder reads only its own section. `validate` checks every field's
range and the few choices that must agree across sections (which
environment a station carries, which task an environment takes, which
estimator a task's frame needs), raising ScenarioError with one line
naming the field. What follows from several sections (the gain schedule's
stable bandwidths, the guarded approach's speed, a surface's tilt) lives
beside the code that uses it (diagrams/controllers.py, diagrams/surfaces.py)
and is read from there."""

import copy
import dataclasses as dc
import math
import os
import typing
from pathlib import Path

from diagrams.schema import (CUSTOM, NONNEGATIVE, POSITIVE, UNIT_INTERVAL, Allowed,
                             SchemaError, check_fields, check_number, check_vector, field, load,
                             parse, schema_rows, tag)
from diagrams.schema import sections  # noqa: F401  (the scenario's structs, for its users)
from systems.bfgs_impedance_estimator import ANCHORS
from systems.hybrid_controller import GAIN_SCHEDULES
from systems.thresholded_force_sensor import DROPOUT_MODES
from diagrams.controllers import guarded_approach_speeds, max_target_bandwidth
from diagrams.surfaces import (plane_tilt, plane_truth, slides_along_plane, surface_normal,
                               surface_tilt)

SCENARIOS_FILE = Path(__file__).with_name("scenarios.yaml")
AXES = ("x", "y", "z")
# Sampling periods: below a microsecond a run would take days.
PERIOD = Allowed(lo=1e-6, hi=1.0)
# The most samples a run may log (a sample holds a few dozen numbers).
MAX_LOG_SAMPLES = 5_000_000
# The steepest surface the plane task takes (deg), as far as its tests and
# docs/tilted_plane.md go.
MAX_TILT = 30.0



class ScenarioError(SchemaError):
    """A scenario a user gave is malformed or out of range: one line,
    starting with the field's path."""


def _as_scenario_error(call, *args):
    """call(*args), its SchemaError raised as a ScenarioError (one line)."""
    try:
        return call(*args)
    except ScenarioError:
        raise
    except SchemaError as e:
        raise ScenarioError(str(e)) from None

CONTACT_SWITCHES = ("flag", "hold")
# The largest force overshoot a run is accepted with, a fraction of F_d: a
# second-order force loop designed at a damping ratio of 0.6 peaks
# exp(-pi 0.6 / 0.8) = 9.5 % over a step, so 10 % accepts a well-damped
# design and refuses the paper's fixed gains' 13-40 % (docs/design.md).
DEFAULT_MAX_OVERSHOOT = 0.1
ENVIRONMENT_MODELS = ("aluminium_plate", "balloon", "balloon_box", "compliant_cylinder")
PROBE_TIPS = ("flat", "ball")  # models/tool.sdf, models/tool_ball.sdf
MODEL_FILE_SUFFIXES = (".sdf", ".urdf", ".xml")  # a SurfaceModel's model as a file
CONTACT_APPROXIMATIONS = ("sap", "lagged", "similar")  # Drake's discrete ones with hydroelastic
# The environment models a probe tip can press (the others' force law is not
# derived: a flat face cannot follow the cylinder's curve, and a ball on the
# balloon's sphere is not modelled).
PROBE_TIP_MODELS = {"flat": ("aluminium_plate", "balloon", "balloon_box"),
                    "ball": ("aluminium_plate", "balloon_box", "compliant_cylinder")}
# A SurfaceModel's friction, when set (0 keeps the models' friction).
SURFACE_FRICTION = (0.2, 0.5)
# The UR10's press-and-slide: its approach speed (as a `!Straight` one's),
# the slide's length and speed (m, m/s) within the arm's reach from the
# named plate's start and speedl's range.
UR10_MAX_APPROACH_SPEED = 0.5
UR10_MAX_SLIDE = 0.2
UR10_MAX_SLIDE_SPEED = 0.1
# A plane estimator's forgetting time, when set: at least this many periods.
MIN_FORGETTING_PERIODS = 10
# The aluminium plate's compliant layer (H = 100 mm, the tool's face A = pi
# 1e-4 m^2) carries k H before the probe punches through: at least 300 N
# from k = 3000 N/m, E = k H / A (tests/test_models.py ties these to the file).
PLATE_MIN_STIFFNESS = 3000.0
PLATE_MIN_MODULUS = PLATE_MIN_STIFFNESS * 0.1 / (math.pi * 1e-4)
# The aluminium plate's top in its surface frame's coordinates ([x_lo, x_hi],
# [y_lo, y_hi], m; models/aluminium_plate.sdf: a 0.5 m square whose centre
# is 80 mm and 20 mm off the surface point): where a `!PatchedPlate`'s
# tiles lie (tests/test_ur10_stiffness_map.py ties it to the file).
PLATE_TOP = ((-0.17, 0.33), (-0.23, 0.27))


# -- the station: what moves ------------------------------------------------

@dc.dataclass
class PointMass:
    """Eq. (1): the end effector as a point mass on three axes, the
    paper's simulations."""
    # What the controller commands at a period > 0 (diagrams/controllers.py).
    command: typing.ClassVar[str] = "force"
    # Lighter than 10 g, the sampled loops' gains are far out of their range.
    mass: float = field(1.0, "M of eq. (1)", "kg", Allowed(1e-2, 1e4))
    viscous_friction: list[float] = field([0.0] * 3, "b per axis (the paper's is 0)",
                                          "N s/m", NONNEGATIVE, 3)
    initial_position: list[float] = field([0.0] * 3, "p(0)", "m", Allowed(-10.0, 10.0), 3)
    initial_velocity: list[float] = field([0.0] * 3, "p'(0)", "m/s", Allowed(-10.0, 10.0), 3)
    time_step: float = field(2e-4, "the plant's step; it samples the controller every step",
                             "s", Allowed(1e-6, 0.1))


@dc.dataclass
class Ur10:
    """The experiments' station: a UR10 with a wrist sensor and a probe, in
    a MultibodyPlant with hydroelastic contact, driven through speedl. Its
    environment is a `SurfaceModel`; it is never told where the surface is
    (the start pose is placed from the truth, start_gap above it)."""
    # What the controller commands (speedl's velocity).
    command: typing.ClassVar[str] = "speed"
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
    start_gap: float = field(0.01, "the tip starts this far above the surface", "m",
                             Allowed(0.0, 0.5))
    probe_tip: str = field("flat", "the probe's end: flat (models/tool.sdf, its square "
                           "face, mounted parallel to the surface frame) or ball "
                           "(models/tool_ball.sdf, a 20 mm radius ball, vertical)", "",
                           Allowed(choices=PROBE_TIPS))
    probe_face_side: float = field(0.0, "the side of the flat probe's square pressing face "
                                   "(0: the tool model's, sqrt(pi) x 10 mm)", "m",
                                   Allowed(0.0, 1.0))


# -- the environment: what it touches, unknown to the loop ------------------

@dc.dataclass
class Surfaces:
    """Per axis, a Kelvin-Voigt surface (eq. 2) against the point mass:
    the paper's diagonal environment."""
    stiffness: list[float] = field([1e4] * 3, "k_e per axis", "N/m", POSITIVE, 3)
    damping: list[float] = field([10.0] * 3, "b_e per axis", "N s/m", NONNEGATIVE, 3)
    surface_position: list[float] = field([0.05] * 3, "p_e per axis", "m",
                                          Allowed(-10.0, 10.0), 3)


@dc.dataclass
class TiltedPlane:
    """One tilted Kelvin-Voigt plane with Coulomb friction against the point
    mass (systems/tilted_plane_plant.py): k_e = k n n', b_e = b n n'."""
    roll: float = field(0.0, "the plane's roll; the tilt, the normal's angle from world up, "
                        "at most 30 deg", "deg", Allowed(-30.0, 30.0))
    pitch: float = field(15.0, "the plane's pitch (RollPitchYaw: the normal is its z axis)",
                         "deg", Allowed(-30.0, 30.0))
    yaw: float = field(0.0, "the plane's yaw", "deg", Allowed(-180.0, 180.0))
    point: list[float] = field([0.0, 0.0, 0.0], "a point of the plane", "m",
                               Allowed(-10.0, 10.0), 3)
    stiffness: float = field(1e4, "k of k_e = k n n'", "N/m", Allowed(0.0, 1e8, lo_open=True))
    damping: float = field(10.0, "b of b_e = b n n'", "N s/m", Allowed(0.0, 1e6))
    friction: float = field(0.3, "Coulomb's mu", "", Allowed(0.0, 1.0))
    stiction_speed: float = field(1e-4, "below it the friction is viscous, mu F_n / v_s "
                                  "(regularised stiction)", "m/s",
                                  Allowed(0.0, 1e-2, lo_open=True))


@dc.dataclass
class PatchedPlane(TiltedPlane):
    """A `!TiltedPlane` whose k and b vary over it (systems/stiffness_field.py):
    a rectangular patch `patch_ratio` times stiffer than the base (the
    plane's stiffness and damping) and a smooth bump, both placed in the
    plane's own coordinates (m along its frame's x and y axes, the
    RollPitchYaw's, from `point`); the plant takes k and b at the contact
    point, and the run logs them (stiffness_truth, damping_truth) and the
    probe's plane coordinates (surface_position_2d) every sample."""
    patch_centre: list[float] = field([0.0, 0.0], "the patch's centre, plane coordinates",
                                      "m", Allowed(-10.0, 10.0), 2)
    patch_size: list[float] = field([0.03, 0.024], "the patch's sides along the plane's x "
                                    "and y", "m", Allowed(0.0, 1.0), 2)
    patch_ratio: float = field(3.0, "k in the patch over the base's k (1: no patch)", "",
                               Allowed(0.1, 100.0))
    patch_damping_ratio: float = field(0.0, "b in the patch over the base's b (0: "
                                       "patch_ratio's, one time constant b / k)", "",
                                       Allowed(0.0, 100.0))
    bump_centre: list[float] = field([0.0, 0.0], "the bump's centre, plane coordinates",
                                     "m", Allowed(-10.0, 10.0), 2)
    bump_width: float = field(0.0, "the bump's Gaussian width sigma (0: no bump)", "m",
                              Allowed(0.0, 1.0))
    bump_ratio: float = field(1.0, "k and b at the bump's centre over the base's there (1: "
                              "no bump)", "", Allowed(0.1, 100.0))


@dc.dataclass
class SurfaceModel:
    """An environment model in the UR10's MultibodyPlant (models/), its
    truth from the hydroelastic model (k = E A / H, b = tau k)."""
    model: str = field("aluminium_plate", "one of `aluminium_plate`, `balloon` (a sphere), "
                       "`balloon_box`, `compliant_cylinder` (a horizontal drum, with the ball "
                       "probe), or a model file's path")
    surface_position: list[float] = field([-0.688, -0.164, 0.49], "the surface point, world",
                                          "m", Allowed(-3.0, 3.0), 3)
    rpy_deg: list[float] = field([0.0, 0.0, 0.0], "[roll, pitch, yaw] of the surface frame "
                                 "(RollPitchYaw, about the surface point; the tilt, its z "
                                 "axis's angle from world up, at most 30 deg)", "deg",
                                 Allowed(-180.0, 180.0), 3)
    modulus: float = field(0.0, "replaces the model's hydroelastic modulus (0: keep; on the "
                           "plate at least 9.55e5)", "Pa", Allowed(0.0, 1e12))
    stiffness: float = field(0.0, "sets the tangent stiffness at the press F_d through the "
                             "modulus (a box's k = E A / H; 0: keep; on the plate at least "
                             "3000); exclusive with modulus", "N/m", Allowed(0.0, 1e7))
    friction: float = field(0.0, "Coulomb's mu between the probe and the model (both "
                            "geometries'; 0: the models')", "", CUSTOM)


@dc.dataclass
class PatchedPlate(SurfaceModel):
    """A `!SurfaceModel` plate whose top is a layer of compliant tiles
    (systems/tiled_plate_field.py): side-by-side hydroelastic boxes of
    thickness layer_thickness, their tops flush at the surface, a rectangular
    patch of them `patch_ratio` times stiffer (its modulus) set in the base
    (the other tiles, cut by the patch's edges, out to the plate's), placed
    in the plate's coordinates (m along the surface frame's x and y from the
    surface point); `stiffness` sets the base's k against the probe's face
    at the press F_d. The run logs the truth under the probe face
    (stiffness_truth, damping_truth: the tiles' law under the face's
    footprint) and the face's plate coordinates (surface_position_2d) every
    sample."""
    stiffness: float = field(1e4, "the base's k against the probe's face at the press F_d "
                             "(its modulus E = k H / A, H half the layer's thickness; at "
                             "least 3000)", "N/m", Allowed(0.0, 1e7))
    patch_centre: list[float] = field([0.05, 0.01], "the patch's centre, plate coordinates",
                                      "m", Allowed(-0.2, 0.2), 2)
    patch_size: list[float] = field([0.04, 0.044], "the patch's sides along the plate's x "
                                    "and y; each at least layer_thickness", "m",
                                    Allowed(0.0, 0.4), 2)
    patch_ratio: float = field(3.0, "k (the modulus) in the patch over the base's", "",
                               Allowed(0.1, 100.0))
    layer_thickness: float = field(0.02, "the tiles' thickness T (k = 2 E A / T); every "
                                   "tile at least T wide", "m", Allowed(0.005, 0.2))


# -- the task: what the loop is asked to do, and in which frame -------------

@dc.dataclass
class Trajectory:
    """The free-motion desired trajectory, per world axis a polynomial in
    time: p_d(t) = c0 + c1 t + c2 t^2 + ... (the paper's simulations)."""
    polynomial: list[list[float]] = field(
        [[0.0, 0.05], [0.0, 0.05], [0.0, 0.05]],
        "per axis the coefficients [c0, c1, c2, ...] of p_d(t), each in [-1e3, 1e3]",
        "m, m/s, ...")


@dc.dataclass
class Straight:
    """A straight approach along world down from the start pose at a
    constant speed (the UR10's), limited by controller.guarded_approach."""
    speed: float = field(0.03, "the free-motion speed toward the surface", "m/s",
                         Allowed(0.0, 0.5, lo_open=True))


@dc.dataclass
class Press:
    """Press with controller.desired_force per task axis, the paper's task:
    the task frame is the world's axes (on the UR10 its z axis, world
    down), one estimate per axis."""
    approach: typing.Union[Trajectory, Straight] = field(
        Trajectory(), "the free motion toward the surface: `!Trajectory` on the point mass, "
        "`!Straight` on the UR10")

    @property
    def approach_speed(self) -> float | None:
        """A straight approach's speed (None for a trajectory)."""
        return self.approach.speed if isinstance(self.approach, Straight) else None


@dc.dataclass
class PressAndSlide:
    """Approach along world down, press with the norm of
    controller.desired_force along the estimated normal for settle_time,
    then slide in the estimated plane: the task frame is the estimated
    normal and tangent plane, estimated online by a `!BfgsPlane`
    estimator. The controller's motion and tangential gains are
    controller.kp1[0], kd[0]; its force branch's kp2[2], bf[2],
    virtual_damping_gain[2], max_virtual_damping[2]."""
    approach_speed: float = field(0.02, "along world down until contact", "m/s",
                                  Allowed(0.0, 1.0, lo_open=True))
    settle_time: float = field(0.5, "the press before the slide, from contact", "s",
                               Allowed(0.0, 100.0))
    slide_direction: list[float] = field([1.0, 0.0, 0.0], "world; the slide goes along its "
                                         "projection on the estimated plane (within 60 deg "
                                         "of the plane)", "", Allowed(-1.0, 1.0), 3)
    slide_distance: float = field(0.03, "how far the slide goes", "m", Allowed(0.0, 1.0))
    slide_speed: float = field(0.02, "the slide's speed", "m/s", Allowed(0.0, 1.0, lo_open=True))


@dc.dataclass
class RasterScan(PressAndSlide):
    """A press-and-slide whose slide is a raster over a rectangle of the
    surface, started at the first contact: after the first press
    (settle_time), `lines` lines of slide_distance along the estimated
    plane's direction nearest slide_direction, t, alternately forth and
    back, each next line line_spacing further along n x t (n the estimated
    normal), all at slide_speed; then the press held for hold_time at the
    raster's end. Over the lines the commanded normal force is modulated,
    |F_d| + force_amplitude sin(2 pi force_frequency t'), t' from the first
    line's start, so that k and the surface's position are separable; with
    flat_surface the surface is stated to be flat, and the estimator holds
    its plane (normal and offset) from the moment the geometric normal is
    accepted on, fitting k and b along it (docs/design.md, "A stiffness
    map")."""
    slide_direction: list[float] = field([1.0, 0.0, 0.0], "world; the lines go along its "
                                         "projection on the estimated plane (within 60 deg "
                                         "of the plane)", "", Allowed(-1.0, 1.0), 3)
    slide_distance: float = field(0.06, "each line's length", "m", Allowed(0.0, 1.0))
    slide_speed: float = field(0.01, "the speed along the lines and between them", "m/s",
                               Allowed(0.0, 1.0, lo_open=True))
    lines: int = field(5, "the raster's lines", "", Allowed(1, 1000, integer=True))
    line_spacing: float = field(0.01, "between neighbouring lines, along n x t", "m",
                                Allowed(0.0, 1.0))
    hold_time: float = field(1.5, "the press held at the raster's end, at the unmodulated "
                             "force: at least the verdict's 1 s (it lasts to the run's end)",
                             "s", Allowed(1.0, 100.0))
    force_amplitude: float = field(0.0, "the modulation's amplitude over the lines (0: "
                                   "none); below |F_d| - sensor.threshold", "N",
                                   Allowed(0.0, 1e4))
    force_frequency: float = field(5.0, "the modulation's frequency", "Hz",
                                   Allowed(0.0, 1000.0, lo_open=True))
    flat_surface: bool = field(True, "the surface is stated to be flat: the estimator holds "
                               "its plane (normal and offset) once the geometric normal is "
                               "accepted, and fits k and b along it")

    @property
    def path_length(self) -> float:
        """The raster's length, its lines and the steps between them (m)."""
        return self.lines * self.slide_distance + (self.lines - 1) * self.line_spacing


# -- the estimator: one variant per estimator, each with its own fields -----

@dc.dataclass
class _Sampled:
    period: float = field(1e-3, "the sampling period", "s", PERIOD)
    z0: list[float] = field([1000.0, 0.0], "the initial guess [k0, b0]: k0 in (0, 1e8] N/m, "
                            "b0 in [0, 1e6] N s/m", "", CUSTOM, 2)
    lowpass_cutoff_hz: float = field(0.0, "the first-order low-pass the force reading went "
                                     "through, if known (the sensor's lowpass_cutoff_hz): "
                                     "position and velocity pass through the same filter, "
                                     "the BFGS variants' own, the others' a stage in front "
                                     "of them (systems/regressor_lowpass.py) (0: off)", "Hz",
                                     Allowed(0.0, 1e6))


@dc.dataclass
class _Bfgs(_Sampled):
    delta1: float = field(0.1, "eq. (21)", "", Allowed(0.0, 1.0, lo_open=True, hi_open=True))
    delta2: float = field(0.5, "eq. (22); in [delta1, 1)", "")
    epsilon: float = field(1e-3, "gradient tolerance (relative in the windowed and "
                           "cumulative fits)", "", POSITIVE)
    max_iterations: int = field(50, "BFGS iterations per sample and axis", "",
                                Allowed(1, 10000, integer=True))


@dc.dataclass
class _Fit(_Bfgs):
    min_position_excitation: float = field(1e-7, "RMS of position changes in the fit", "m",
                                           NONNEGATIVE)
    min_velocity_excitation: float = field(1e-5, "RMS of velocity changes in the fit",
                                           "m/s", NONNEGATIVE)
    min_decorrelation: float = field(1e-6, "1 - rho^2 of position and velocity changes", "",
                                     UNIT_INTERVAL)
    force_noise_std: float = field(0.0, "the least residual noise assumed in a fit", "N",
                                   NONNEGATIVE)
    max_stiffness_error: float = field(0.05, "hold fits whose k standard error is larger "
                                       "(relative)", "", POSITIVE)


@dc.dataclass
class _GatedFit(_Fit):
    outlier_threshold: float = field(0.0, "reject samples the estimate misses by more (0: "
                                     "off)", "N", NONNEGATIVE)
    max_consecutive_outliers: int = field(5, "then accept: the environment changed", "",
                                          Allowed(0, 10000, integer=True))
    reject_repeated_readings: bool = field(False, "a reading repeated exactly is stale: "
                                           "reject it")


@dc.dataclass
class BfgsWindowed(_GatedFit):
    """The paper's BFGS on eq. (8) averaged over the last `window` contact
    samples, p_e by eq. (9) (systems/bfgs_impedance_estimator.py)."""
    window: int = field(20, "contact samples in the windowed cost", "",
                        Allowed(3, 10000, integer=True))
    anchor: str = field("newest", "what the cost's differences and eq. (9) are taken to: "
                        "the newest sample, or the window's means", "",
                        Allowed(choices=ANCHORS))


@dc.dataclass
class BfgsCumulative(_GatedFit):
    """The paper's BFGS on the whole contact's cost from running sufficient
    statistics, restarted by a change test."""
    change_samples: int = field(10, "the change test: samples per test", "",
                                Allowed(1, 10000, integer=True))
    change_false_alarm: float = field(1e-6, "the change test: the probability that a test "
                                      "restarts the statistics while the model holds", "",
                                      Allowed(0.0, 1.0, lo_open=True, hi_open=True))


@dc.dataclass
class BfgsPaperLiteral(_GatedFit):
    """Algorithm 1 as printed: eq. (8) at the newest sample alone, p_e moved
    by eq. (9) after every step (docs/design.md)."""


@dc.dataclass
class BfgsPlane(_Fit):
    """The plane estimator (systems/plane_impedance_estimator.py): the
    surface's normal from the contact points and the force, k and b by the
    whole contact's fit along it; the estimator of a `!PressAndSlide` task."""
    min_slide_speed: float = field(1e-3, "the speed from which a contact sample constrains "
                                   "the normal", "m/s", Allowed(0.0, 1.0, lo_open=True))
    min_slide: float = field(5e-4, "the contact points' spread from which their direction "
                             "is a tangent", "m", Allowed(0.0, 1.0, lo_open=True))
    max_normal_std: float = field(0.2, "the angular standard error at which the geometric "
                                  "normal replaces the force's direction", "deg",
                                  Allowed(0.0, 10.0, lo_open=True))
    forgetting_time: float = field(0.0, "the time constant of the exponential forgetting of "
                                   "its moments, so that it tracks a turning normal or a "
                                   "changing k (0: none; else at least 10 periods)", "s",
                                   Allowed(0.0, 100.0))
    force_bias_std: float = field(0.0, "the reading's bias per axis (the sensor's offset "
                                  "and bias walk over the contact), counted in the normal's "
                                  "standard error (0: none)", "N", Allowed(0.0, 10.0))
    hold_normal_std: float = field(0.0, "with a held plane (`!RasterScan.flat_surface`): "
                                   "the angular standard error at which the plane is held "
                                   "(0: max_normal_std's, when the normal is accepted)", "deg",
                                   Allowed(0.0, 10.0))
    change_test: bool = field(False, "with a held plane (`!RasterScan.flat_surface`): "
                              "restart the fit of k and b where its residuals say they "
                              "changed")
    change_samples: int = field(10, "the change test: samples per test", "",
                                Allowed(1, 10000, integer=True))
    change_false_alarm: float = field(1e-6, "the change test: the probability that a test "
                                      "restarts the fit while the model holds", "",
                                      Allowed(0.0, 1.0, lo_open=True, hi_open=True))


@dc.dataclass
class Rls(_Sampled):
    """Recursive least squares on F = k p + b p' + c with forgetting
    (systems/rls_impedance_estimator.py). Its defaults are absolute: the
    tuning (campaigns/tuning.py) found no initial covariance relative to k0
    and beta, and no other forgetting factor, that does better on its
    tuning environments (campaigns/peer_tuning.yaml keeps these)."""
    forgetting_factor: float = field(0.995, "lambda", "",
                                     Allowed(0.0, 1.0, lo_open=True))
    noise_variance: float = field(0.01, "the force noise's variance", "N^2", POSITIVE)
    initial_covariance: list[float] = field([1e12, 1e6, 1e4], "P(0)'s diagonal for [k, b, c]",
                                            "", POSITIVE, 3)
    min_position_change: float = field(1e-7, "the least position change of an update", "m",
                                       NONNEGATIVE)
    min_velocity_change: float = field(1e-5, "the least velocity change of an update", "m/s",
                                       NONNEGATIVE)
    min_information: float = field(1e-9, "the least information an estimate needs", "",
                                   NONNEGATIVE)
    max_normalized_trace: float = field(3.0, "covariance reset above this normalised trace",
                                        "", POSITIVE)


@dc.dataclass
class Ekf(_Sampled):
    """An extended Kalman filter on [k, b, p_e] (systems/ekf_impedance_estimator.py).

    Scale-aware defaults: initial_covariance and process_noise, when unset
    (null, their default), follow what the user knows, the prior stiffness
    k0 = z0[0] and the sensor threshold beta (`scale_aware`): P(0) =
    diag((K_SCALE k0)^2, B_STD^2, (P_E_SCALE beta / k0)^2) (the start
    from eq. (9) is off by about beta / k0 in p_e when k0 is far below the
    truth) and Q = PROCESS_SCALE P(0) per sample: the setting
    campaigns/tuning.py chose on its tuning environments
    (campaigns/peer_tuning.yaml; tests/test_tuning.py holds them equal).
    With k0 = 1000 N/m and beta = 5 N that is P(0) = [1e10, 1, 2.5e-5],
    with k0 = 100 N/m and beta = 1 N [1e8, 1, 1e-4]. ABSOLUTE are the
    values the system's constructor takes when given none, the same
    numbers at every scale. p_e's standard deviation is at least
    MIN_P_E_STD (m): with beta = 0, or a beta far below k0 times it, the
    first reading marks the surface to within a sample's travel, not
    exactly."""
    K_SCALE, B_STD, P_E_SCALE, PROCESS_SCALE = 100.0, 1.0, 1.0, 1e-6
    MIN_P_E_STD = 1e-6
    ABSOLUTE = {"process_noise": [1e2, 1e-2, 1e-13], "initial_covariance": [1e10, 1e4, 1e-4]}
    process_noise: typing.Optional[list[float]] = field(
        None, "Q's diagonal for [k, b, p_e] (null: scale-aware, 1e-6 times P(0))",
        "", NONNEGATIVE, 3)
    noise_variance: float = field(0.01, "the force noise's variance", "N^2", POSITIVE)
    initial_covariance: typing.Optional[list[float]] = field(
        None, "P(0)'s diagonal for [k, b, p_e] (null: scale-aware, [(100 k0)^2, 1, "
        "(beta / k0)^2] from z0's k0 and sensor.threshold beta)", "", POSITIVE, 3)
    min_position_change: float = field(1e-7, "the least position change of an update", "m",
                                       NONNEGATIVE)
    min_velocity_change: float = field(1e-5, "the least velocity change of an update", "m/s",
                                       NONNEGATIVE)
    max_normalized_trace: float = field(3.0, "covariance reset above this normalised trace",
                                        "", POSITIVE)
    iterations: int = field(1, "measurement-update iterations (1: the EKF; more: iterated)",
                            "", Allowed(1, 50, integer=True))

    def scale_aware(self, threshold: float) -> "Ekf":
        """This variant with its unset initial_covariance and process_noise
        at the scale-aware defaults for its k0 and the sensor threshold
        beta = threshold (N); the fields set stay as they are."""
        k0, beta = float(self.z0[0]), float(threshold)
        if not (k0 > 0.0 and beta >= 0.0 and math.isfinite(k0) and math.isfinite(beta)):
            raise ScenarioError(f"sensor.threshold: the EKF's scale-aware defaults need "
                                f"k0 > 0 and beta >= 0 (got k0 = {k0!r}, beta = {beta!r})")
        p0 = self.initial_covariance or [
            (self.K_SCALE * k0) ** 2, self.B_STD ** 2,
            max(self.P_E_SCALE * beta / k0, self.MIN_P_E_STD) ** 2]
        q = self.process_noise or [self.PROCESS_SCALE * p for p in p0]
        return dc.replace(self, initial_covariance=[float(p) for p in p0],
                          process_noise=[float(x) for x in q])


@dc.dataclass
class HuntCrossley(_Sampled):
    """A windowed Gauss-Newton fit of the Hunt-Crossley model F = k x^n (1 +
    d x') with p_e unknown (systems/hunt_crossley_estimator.py)."""
    n0: float = field(1.0, "the exponent's initial guess", "", CUSTOM)
    window: int = field(60, "contact samples in the fit", "", Allowed(5, 100000, integer=True))
    iterations: int = field(1, "Gauss-Newton iterations per sample", "",
                            Allowed(1, 50, integer=True))
    n_min: float = field(0.5, "the exponent's least value", "", CUSTOM)
    n_max: float = field(3.0, "the exponent's largest value", "", CUSTOM)
    max_surface_depth: float = field(0.05, "how far behind the first reading p_e may lie",
                                     "m", POSITIVE)
    min_position_excitation: float = field(1e-5, "the window's least position span", "m",
                                           NONNEGATIVE)
    min_samples: int = field(10, "contact samples before the first fit", "",
                             Allowed(1, 100000, integer=True))
    min_position_step: float = field(1e-6, "the least position change of a sample", "m",
                                     NONNEGATIVE)
    viscous_damping: bool = field(True, "the damping term b x' (Kelvin-Voigt-like) instead "
                                  "of Hunt-Crossley's k d x^n x'")


@dc.dataclass
class Naive(_Sampled):
    """k from the force and the penetration past the first reading, no
    model of beta (systems/naive_impedance_estimator.py)."""
    min_penetration: float = field(1e-4, "the least penetration of an estimate", "m",
                                   POSITIVE)


PER_AXIS_ESTIMATORS = (BfgsWindowed, BfgsCumulative, BfgsPaperLiteral, Rls, Ekf,
                       HuntCrossley, Naive)
Estimator = typing.Union[BfgsWindowed, BfgsCumulative, BfgsPaperLiteral, BfgsPlane, Rls,
                         Ekf, HuntCrossley, Naive]


# -- the sensor, the controller, the protective stop ------------------------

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
    desired_force: list[float] = field([10.0] * 3, "F_d per task axis (a plane task presses "
                                       "with its norm along the estimated normal)", "N",
                                       Allowed(0.0, 1e4), 3)
    implicit_damping: bool = field(False, "speed-control mode (period > 0) only: b_sem "
                                   "acts on the new velocity")
    gain_schedule: str = field("paper", "paper: the fixed k_p2, b_f, b_v above; estimate: "
                               "k_p2 and b_sem from the estimator's (k, b) "
                               "(docs/controller.md)", "", Allowed(choices=GAIN_SCHEDULES))
    damping_ratio: float = field(1.0, "zeta of the scheduled contact loop", "",
                                 Allowed(0.1, 10.0))
    target_bandwidth: float = field(0.0, "w of the scheduled loop; 0: half the largest "
                                    "stable one at the period (0.35 of it in the speed "
                                    "mode), at most 0.8 of it", "rad/s", NONNEGATIVE)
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
class SafetyConfig:
    """The protective stop (systems/protective_stop.py): when one limit is
    crossed the command is taken away (the force command at once; the UR10's
    speed command ramped down at stop_deceleration) and the run ends with
    the verdict protective_stop. The defaults are far above what the
    point-mass scenarios reach (docs/scenarios.md); the UR10 scenarios set
    limits of their own."""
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
class VerdictConfig:
    """What the run's verdict accepts (diagrams/results.py judge) beyond
    the settled force band, and what the run is told to expect."""
    max_overshoot: float = field(
        DEFAULT_MAX_OVERSHOOT, "the largest peak of the true task force above F_d, a "
        "fraction of F_d, that a run may have; a larger one is the verdict overshoot "
        "(docs/design.md, \"How a run is judged\")", "", Allowed(0.0, 100.0))
    max_surface_distance: float = field(
        0.0, "the farthest the surface may lie from the start along the approach; 0: not "
        "stated. With it the run says, when it starts and in a no_contact reason, how long "
        "the approach takes at its (guarded) speed", "m", Allowed(0.0, 10.0))


@dc.dataclass
class Scenario:
    """Everything one run needs; diagrams/scenarios.yaml has examples."""
    simulation_duration: float = field(3.0, "simulated time", "s",
                                       Allowed(0.0, 3600.0, lo_open=True))
    log_period: float = field(2e-4, "the loop's logging period; at most "
                              f"{MAX_LOG_SAMPLES:.0e} samples a run", "s", PERIOD)
    station: typing.Union[PointMass, Ur10] = field(PointMass(), "what moves: the point mass "
                                                   "of the simulations or the UR10 of the "
                                                   "experiments")
    environment: typing.Union[Surfaces, TiltedPlane, PatchedPlane, SurfaceModel,
                              PatchedPlate] = field(
        Surfaces(), "what it touches, unknown to the loop: `!Surfaces`, `!TiltedPlane` or "
        "`!PatchedPlane` for the point mass, `!SurfaceModel` or `!PatchedPlate` for the UR10")
    task: typing.Union[Press, PressAndSlide, RasterScan] = field(
        Press(), "what the loop does, and its frame: `!Press` per axis, `!PressAndSlide` "
        "and `!RasterScan` along the estimated normal")
    sensor: SensorConfig = dc.field(default_factory=SensorConfig)
    estimator: Estimator = field(BfgsWindowed(), "one of the estimators, each with its own "
                                 "fields; every one shares the estimator ports")
    controller: ControllerConfig = dc.field(default_factory=ControllerConfig)
    safety: SafetyConfig = dc.field(default_factory=SafetyConfig)
    verdict: VerdictConfig = dc.field(default_factory=VerdictConfig)


def is_plane_task(s: Scenario) -> bool:
    """Whether the scenario's task works in the estimated normal's frame."""
    return isinstance(s.task, PressAndSlide)


# -- the schema page --------------------------------------------------------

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
        "The station, the environment, the task and the estimator are variants chosen by a",
        "YAML tag, e.g. `task: !PressAndSlide {slide_distance: 0.05}`; an override without",
        "the tag keeps the variant it overrides (`{task: {slide_distance: 0.05}}`), and a",
        "variant's fields are written under its tag (`task: !PressAndSlide.slide_speed`",
        "below). Every field is checked against the values below; a bad one exits with",
        "code 2 and one line naming the field and its range. Checks that involve several",
        "sections are listed after the table.",
        "",
        "| field | default | unit | allowed | meaning |",
        "|---|---|---|---|---|",
    ]
    for path, default, unit, allowed, doc in schema_rows(Scenario):
        lines.append(f"| `{path}` | `{cell(default)}` | {cell(unit)} | {cell(allowed)} | "
                     f"{cell(doc)} |")
    lines += ["", "Checks across sections:", ""]
    lines += [f"* {line}" for line in CROSS_SECTION_CHECKS]
    return "\n".join(lines) + "\n"


# What `validate` checks beyond each field's own values (the schema page
# lists these).
CROSS_SECTION_CHECKS = (
    "The station carries its environments: `!PointMass` with `!Surfaces`, "
    "`!TiltedPlane` or `!PatchedPlane`, `!Ur10` with `!SurfaceModel` or `!PatchedPlate`.",
    "The task and its frame: `!TiltedPlane` and `!PatchedPlane` take `!PressAndSlide` or "
    "`!RasterScan`, `!PatchedPlate` `!RasterScan`; `!Surfaces` takes "
    "`!Press` with a `!Trajectory` approach, the UR10's `!Press` a `!Straight` one; "
    "`!PressAndSlide` and `!RasterScan` take the `!BfgsPlane` estimator, `!Press` any other.",
    "`sensor.lowpass_cutoff_hz` at most Nyquist, 0.5 / `sensor.period`.",
    "`sensor.threshold` below the norm of `controller.desired_force` (or contact at F_d is "
    "never detected); `sensor.range`, when set, above every desired force component; "
    "`safety.max_force` above the desired force's norm.",
    "`estimator.z0`: k0 in (0, 1e8] N/m, b0 in [0, 1e6] N s/m; `estimator.delta2` in "
    "[`delta1`, 1); a peer's own ranges checked by its constructor.",
    f"`log_period` at least `simulation_duration` / {MAX_LOG_SAMPLES:.0e}.",
    "`safety.period` 0 or at least 1e-6 s.",
    "`controller.target_bandwidth` at most 0.8 of the largest stable bandwidth at the loop's "
    "period; `controller.max_expected_stiffness` at least every `!Surfaces` stiffness with "
    "the `estimate` schedule or the guarded approach (on the UR10 the model's k, checked when "
    "the station is built; the guarded approach limits the UR10's approach speed there, "
    "docs/controller.md).",
    "On the `!Ur10` station: the x and y components of `controller.desired_force` 0 with "
    "`!Press` (the loop is 1-D along the task z axis), `controller.period` > 0, a "
    "`!PressAndSlide`'s approach_speed at most 0.5 m/s, slide_distance at most 0.2 m and "
    "slide_speed at most 0.1 m/s, "
    "`station.hold_gain` at most 1 / `controller.period`; `!SurfaceModel`'s `modulus` and "
    "`stiffness` not both, a desired force at most half the model's capacity (checked when "
    "the station is built).",
    "`!TiltedPlane` and `!SurfaceModel`: the tilt (the normal's angle from world up) at most "
    "30 deg; `!SurfaceModel.friction` 0 (the models') or in [0.2, 0.5].",
    "`!PatchedPlate`: on the `aluminium_plate`, `modulus` 0, `stiffness` at least 3000 "
    "N/m, each patch side at least `layer_thickness`, the patch on the plate's top with a "
    "base tile at least `layer_thickness` wide on either side.",
    "`!RasterScan`: `force_amplitude` below |F_d| - "
    "`sensor.threshold`; `estimator.change_test` with `flat_surface` only. A run shorter "
    "than the approach (from the start down to the plane at `approach_speed`), "
    "`settle_time`, the raster at `slide_speed` and `hold_time` ends before its held press "
    "does: `scripts/simulate.py` says so when it starts, and the verdict is not_settled "
    "unless the last second is held.",
    "`!PressAndSlide` (and `!RasterScan`): `slide_direction` within 60 deg of the plane; "
    "no guarded approach; on the point mass `controller.gain_schedule` paper and "
    "`controller.period` 0, on the UR10 `controller.contact_switch` flag; "
    "`!BfgsPlane.forgetting_time` 0 or at least 10 `estimator.period`s.",
    "`station.probe_tip`: flat on `aluminium_plate`, `balloon` or `balloon_box`; ball on "
    "`aluminium_plate`, `balloon_box` or `compliant_cylinder`, with `probe_face_side` 0.",
)


# -- loading ----------------------------------------------------------------

_scenarios_cache = {}


def _scenarios_file() -> dict:
    """scenarios.yaml's parsed entries, read once per change of the file
    (callers copy what they change)."""
    st = SCENARIOS_FILE.stat()
    key = (str(SCENARIOS_FILE), st.st_mtime_ns, st.st_size)
    if _scenarios_cache.get("key") != key:
        _scenarios_cache.update(key=key, data=parse(SCENARIOS_FILE.read_text()), named={})
    return _scenarios_cache["data"]


def scenario_names() -> list[str]:
    """The named scenarios in diagrams/scenarios.yaml."""
    return [k for k in _scenarios_file() if not k.startswith(".")]


def _named(name, inheriting=()):
    """The named scenario of scenarios.yaml. An entry with `base: OTHER`
    is OTHER with the entry's fields overriding it (nested partial
    overrides keep the other fields, and an untagged variant its variant,
    as --scenario_text does). Each call returns its own copy."""
    entries = _scenarios_file()
    named = _scenarios_cache["named"]
    if name not in named:
        entry = copy.deepcopy(entries[name])
        base = entry.pop("base", None) if isinstance(entry, dict) else None
        defaults = None
        if base is not None:
            if base not in scenario_names() or base in inheriting:
                raise ScenarioError(f"{name}.base: must name another scenario of "
                                    f"{SCENARIOS_FILE.name}, without a cycle (got {base!r})")
            defaults = _named(base, inheriting + (name,))
        named[name] = _as_scenario_error(load, Scenario, entry, defaults)
    return copy.deepcopy(named[name])


def load_scenario(scenario: str, scenario_text: str | None = None) -> Scenario:
    """A Scenario from a name in scenarios.yaml or a path to a YAML file,
    overridden by the YAML string scenario_text, then validated."""
    if os.path.isfile(scenario):
        try:
            text = Path(scenario).read_text()
        except (OSError, UnicodeDecodeError) as e:
            raise ScenarioError(f"scenario: cannot read {scenario!r}: {e}") from None
        result = _as_scenario_error(lambda: load(Scenario, parse(text)))
    elif scenario in scenario_names():
        result = _named(scenario)
    else:
        raise ScenarioError(
            f"scenario: '{scenario}' is neither a file nor one of {scenario_names()}")
    return overridden(result, scenario_text)


def overridden(scenario: Scenario, scenario_text: str | None) -> Scenario:
    """A copy of scenario overridden by the YAML string scenario_text (nested
    partial overrides keep the other fields, an untagged variant keeps its
    variant), validated."""
    result = _as_scenario_error(lambda: load(Scenario, parse(scenario_text), scenario)) \
        if scenario_text else copy.deepcopy(scenario)
    validate(result)
    return result


# -- validation -------------------------------------------------------------

def _requires(path, value, allowed, because):
    if not isinstance(value, allowed):
        names = " or ".join(tag(a) for a in (allowed if isinstance(allowed, tuple)
                                             else (allowed,)))
        raise ScenarioError(f"{path}: must be {names} {because} (got {tag(value)})")


def _check_combination(s: Scenario) -> None:
    """The variants that go together: the station's environments, the task
    each environment takes, the estimator each task's frame needs."""
    if isinstance(s.station, PointMass):
        _requires("environment", s.environment, (Surfaces, TiltedPlane),
                  "on the !PointMass station")
    else:
        _requires("environment", s.environment, SurfaceModel, "on the !Ur10 station")
    if isinstance(s.environment, TiltedPlane):
        _requires("task", s.task, PressAndSlide, f"on a {tag(s.environment)}")  # or a RasterScan
    if isinstance(s.task, Press):
        approach = Trajectory if isinstance(s.station, PointMass) else Straight
        _requires("task.approach", s.task.approach, approach,
                  f"on the {tag(s.station)} station")
        _requires("estimator", s.estimator, PER_AXIS_ESTIMATORS,
                  "with !Press (a per-axis estimator)")
    else:
        _requires("estimator", s.estimator, BfgsPlane,
                  "with !PressAndSlide (the normal is estimated)")
    if isinstance(s.environment, PatchedPlate):
        _requires("task", s.task, RasterScan, "on a !PatchedPlate")


def _check_estimator(s: Scenario) -> None:
    e = s.estimator
    check_vector("estimator.z0", e.z0, n=2, lo=0.0, hi=1e8)
    # The initial guess [k0, b0]: within what any environment here can be.
    check_number("estimator.z0[0]", e.z0[0], lo=0.0, lo_open=True, hi=1e8)
    check_number("estimator.z0[1]", e.z0[1], lo=0.0, hi=1e6)
    if isinstance(e, _Bfgs):
        check_number("estimator.delta2", e.delta2, lo=e.delta1, hi=1.0, hi_open=True)
    if isinstance(e, HuntCrossley) and not 0.0 < e.n_min <= e.n0 <= e.n_max < math.inf:
        raise ScenarioError(f"estimator.n0: need 0 < n_min <= n0 <= n_max (got {e.n_min!r}, "
                            f"{e.n0!r}, {e.n_max!r})")
    if isinstance(e, BfgsPlane):
        least = MIN_FORGETTING_PERIODS * e.period
        if e.forgetting_time != 0 and e.forgetting_time < least:
            raise ScenarioError(f"estimator.forgetting_time: must be 0 (none) or at least "
                                f"{least:g} s, {MIN_FORGETTING_PERIODS} estimator periods "
                                f"(got {e.forgetting_time!r})")


def _check_trajectory(t: Trajectory) -> None:
    poly = t.polynomial
    if not isinstance(poly, list) or len(poly) != 3:
        raise ScenarioError("task.approach.polynomial: must be 3 lists of coefficients, one "
                            f"per axis (got {poly!r})")
    for i, coeffs in enumerate(poly):
        check_vector(f"task.approach.polynomial[{i}]", coeffs,
                     n=len(coeffs) if isinstance(coeffs, list) and coeffs else 1,
                     lo=-1e3, hi=1e3)


def _check_reachable(s: Scenario) -> None:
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
    if s.simulation_duration / s.log_period > MAX_LOG_SAMPLES:
        raise ScenarioError(
            f"log_period: must be at least simulation_duration / {MAX_LOG_SAMPLES:.0e} = "
            f"{s.simulation_duration / MAX_LOG_SAMPLES:g} s (got {s.log_period!r})")


def _check_gain_schedule(s: Scenario) -> None:
    """The controller's gain schedule and guarded approach
    (diagrams/controllers.py, systems/gain_schedule.py)."""
    c = s.controller
    check_number("controller.target_bandwidth", c.target_bandwidth, lo=0.0,
                 hi=max_target_bandwidth(s))
    per_axis = isinstance(s.environment, Surfaces)
    if per_axis and (c.gain_schedule == "estimate" or c.guarded_approach):
        for i, k in enumerate(s.environment.stiffness):
            if k > c.max_expected_stiffness:
                raise ScenarioError(
                    f"controller.max_expected_stiffness: must be at least the stiffest "
                    f"environment, environment.stiffness[{i}] = {k:g} N/m "
                    f"(got {c.max_expected_stiffness!r})")
    if not c.guarded_approach:
        return
    speeds = guarded_approach_speeds(s)
    point_mass = isinstance(s.station, PointMass)
    for i in (range(3) if point_mass else (2,)):
        if c.desired_force[i] > 0 and not speeds[i] > 0:
            raise ScenarioError(
                f"controller.guarded_approach_margin: (1 - margin) desired_force[{i}] "
                f"must exceed sensor.threshold = {s.sensor.threshold:g} N for a guarded "
                f"approach (got {c.guarded_approach_margin!r})")
        if point_mass and c.desired_force[i] > 0 and not c.kd[i] > 0:
            raise ScenarioError(f"controller.kd[{i}]: must be a finite number in (0, inf) "
                                f"for a guarded approach (got {c.kd[i]!r})")


def _check_ur10(s: Scenario) -> None:
    u, c = s.station, s.controller
    if isinstance(s.task, Press):
        for i in (0, 1):
            if c.desired_force[i] != 0:
                raise ScenarioError(
                    f"controller.desired_force[{i}]: the ur10 loop presses along the task z "
                    f"axis only; must be 0 (got {c.desired_force[i]!r})")
    if not c.period > 0:
        raise ScenarioError("controller.period: must be in (0, 1] on the !Ur10 station "
                            f"(its control period; got {c.period!r})")
    check_number("station.hold_gain", u.hold_gain, lo=0.0, hi=1.0 / c.period)
    if isinstance(s.task, PressAndSlide):  # what the arm reaches and speedl follows
        t = s.task
        check_number("task.approach_speed", t.approach_speed, lo=0.0, lo_open=True,
                     hi=UR10_MAX_APPROACH_SPEED)
        check_number("task.slide_distance", t.slide_distance, lo=0.0, hi=UR10_MAX_SLIDE)
        check_number("task.slide_speed", t.slide_speed, lo=0.0, lo_open=True,
                     hi=UR10_MAX_SLIDE_SPEED)
    m = s.environment
    if m.model.endswith(MODEL_FILE_SUFFIXES):
        if not os.path.isfile(m.model):
            raise ScenarioError(f"environment.model: no such model file {m.model!r}")
    elif m.model not in ENVIRONMENT_MODELS:
        raise ScenarioError(f"environment.model: must be one of {list(ENVIRONMENT_MODELS)} "
                            f"or a path to a model file (got {m.model!r})")
    models = PROBE_TIP_MODELS[u.probe_tip]
    if m.model in ENVIRONMENT_MODELS and m.model not in models:
        raise ScenarioError(f"station.probe_tip: the {u.probe_tip} probe presses only "
                            f"{', '.join(models)} (got {m.model!r})")
    if u.probe_tip == "ball" and u.probe_face_side != 0:
        raise ScenarioError("station.probe_face_side: must be 0 with probe_tip ball (the "
                            f"ball has no face; got {u.probe_face_side!r})")
    tilt = surface_tilt(m)
    if tilt > MAX_TILT:
        raise ScenarioError(f"environment.rpy_deg: the tilt (the surface's normal from world "
                            f"up) must be in [0, {MAX_TILT:g}] deg (got {tilt:.4g} from "
                            f"{m.rpy_deg!r})")
    lo, hi = SURFACE_FRICTION
    if m.friction != 0 and not lo <= m.friction <= hi:
        raise ScenarioError(f"environment.friction: must be 0 (the models') or in "
                            f"[{lo:g}, {hi:g}] (got {m.friction!r})")
    plate = m.model == "aluminium_plate"
    for path, x, hi, lo, unit in (
            ("environment.modulus", m.modulus, 1e12, PLATE_MIN_MODULUS, "Pa"),
            ("environment.stiffness", m.stiffness, 1e7, PLATE_MIN_STIFFNESS, "N/m")):
        if plate and 0 < x < lo:
            raise ScenarioError(f"{path}: must be 0 (keep the model's) or in [{lo:g}, {hi:g}] "
                                f"{unit} on the aluminium_plate, whose 100 mm layer then "
                                f"carries at least 300 N (got {x!r})")
    if m.modulus > 0 and m.stiffness > 0:
        raise ScenarioError("environment.stiffness: set it or environment.modulus, not both "
                            f"(got {m.stiffness!r} and {m.modulus!r})")
    if isinstance(m, PatchedPlate):
        _check_patched_plate(m)


def _check_patched_plate(m: PatchedPlate) -> None:
    """The tiles: on the aluminium plate, the patch on its top, every tile at
    least as wide as the layer is thick (the box's pressure then grows over
    half the layer, k = 2 E A / T)."""
    if m.model != "aluminium_plate":
        raise ScenarioError("environment.model: must be aluminium_plate on a !PatchedPlate "
                            f"(its top becomes the tiles; got {m.model!r})")
    if m.modulus != 0:
        raise ScenarioError("environment.modulus: must be 0 on a !PatchedPlate (stiffness "
                            f"sets the base's; got {m.modulus!r})")
    check_number("environment.stiffness", m.stiffness, lo=PLATE_MIN_STIFFNESS, hi=1e7)
    T = m.layer_thickness
    for i, axis in enumerate("xy"):
        (lo, hi), c, w = PLATE_TOP[i], m.patch_centre[i], m.patch_size[i]
        if not w >= T:
            raise ScenarioError(f"environment.patch_size[{i}]: must be at least "
                                f"layer_thickness = {T:g} m (every tile at least as wide as "
                                f"the layer is thick; got {w!r})")
        least, most = lo + T + w / 2, hi - T - w / 2
        if not least <= c <= most:
            raise ScenarioError(
                f"environment.patch_centre[{i}]: must be in [{least:.4g}, {most:.4g}] m, the "
                f"patch on the plate's top ({axis} in [{lo:g}, {hi:g}] m) with a base tile at "
                f"least layer_thickness wide on either side (got {c!r})")


def _check_plane_task(s: Scenario) -> None:
    """The plane task: its slide and the loop it runs (the paper's fixed
    gains, no guarded approach; at period 0 on the point mass)."""
    t, c = s.task, s.controller
    if isinstance(s.environment, TiltedPlane):
        e = s.environment
        tilt = plane_tilt(e)
        if tilt > MAX_TILT:
            raise ScenarioError(f"environment.roll, environment.pitch: the tilt must be in "
                                f"[0, {MAX_TILT:g}] deg (got {tilt:.4g})")
    if not slides_along_plane(t.slide_direction, surface_normal(s.environment)):
        raise ScenarioError("task.slide_direction: must be within 60 deg of the plane "
                            f"(got {t.slide_direction!r})")
    needs = [("controller.guarded_approach", c.guarded_approach, False)]
    if isinstance(s.station, PointMass):
        needs += [("controller.period", c.period, 0.0),
                  ("controller.gain_schedule", c.gain_schedule, "paper")]
    else:
        needs.append(("controller.contact_switch", c.contact_switch, "flag"))
    for path, value, need in needs:
        if value != need:
            raise ScenarioError(f"{path}: must be {need!r} with !PressAndSlide "
                                f"(got {value!r})")
    if isinstance(t, RasterScan):
        _check_raster_scan(s)


def _check_raster_scan(s: Scenario) -> None:
    """The raster's modulation within what the sensor reads, the change test
    with a held plane."""
    t = s.task
    fd = math.sqrt(sum(f * f for f in s.controller.desired_force))
    most = fd - s.sensor.threshold
    if not t.force_amplitude < most:
        raise ScenarioError(f"task.force_amplitude: must be below |F_d| - sensor.threshold = "
                            f"{most:g} N, or the modulated force falls under beta "
                            f"(got {t.force_amplitude!r})")
    if s.estimator.change_test and not t.flat_surface:
        raise ScenarioError("estimator.change_test: needs task.flat_surface true (the test "
                            "restarts the fit along a held plane)")


def raster_duration(s: Scenario) -> float:
    """The simulated time a `!RasterScan` on a plane needs: the approach
    from the start down to the plane at approach_speed, the first press
    (settle_time), the raster at slide_speed and the held press (hold_time).
    A shorter run ends before its held press does (the verdict says so).
    On the UR10 the approach is the start gap's (station.start_gap)."""
    t = s.task
    if isinstance(s.station, Ur10):
        gap = s.station.start_gap
    else:
        start = s.station.initial_position
        gap = max(start[2] - plane_truth(s.environment, start)["below"][2], 0.0)
    return gap / t.approach_speed + t.settle_time + t.path_length / t.slide_speed + \
        t.hold_time


def validate(s: Scenario) -> None:
    """Raise ScenarioError naming the first field out of its range: each
    field against the `Allowed` of its schema entry, then the variants that
    must go together, then the checks that involve several sections."""
    _as_scenario_error(_validate, s)


def _validate(s: Scenario) -> None:
    check_fields(s)
    if 0 < s.safety.period < PERIOD.lo:
        raise ScenarioError(f"safety.period: must be 0 or in [{PERIOD.lo:g}, 1] "
                            f"(got {s.safety.period!r})")
    r = s.sensor
    check_number("sensor.lowpass_cutoff_hz", r.lowpass_cutoff_hz, lo=0.0,
                 hi=0.5 / r.period)  # up to Nyquist
    _check_combination(s)
    _check_estimator(s)
    _check_gain_schedule(s)
    if isinstance(s.task, Press) and isinstance(s.task.approach, Trajectory):
        _check_trajectory(s.task.approach)
    if isinstance(s.station, Ur10):
        _check_ur10(s)
    if isinstance(s.task, PressAndSlide):
        _check_plane_task(s)
    _check_reachable(s)

