"""The loop's tasks: what a run regulates and in which frame. A task picks
the estimator, the controller and the reference (the desired state), says
which of the estimator's outputs the controller reads, what it logs beyond
the loop's signals, its truth, and how a run's logs read in its frame
(`frame_signals`), which the results, the verdict and the figures speak.

* AxisTask, the paper's: per axis of the station's diagonal environment
  (all three on the point mass, z on the UR10), the per-axis estimator and
  the hybrid controller switching each axis to force control at contact.
* PlaneTask: one plane of unknown orientation; the plane estimator (its
  normal n, k, b and offset along it) and the controller in its estimated
  frame (force along n, motion in the tangent plane), approaching, pressing
  for settle_time, then sliding (a `!PressAndSlide`: one line; a
  `!RasterScan`: a raster, its force modulated if asked, then the press
  held). Its one direction is "n", into the surface along the true normal.

The frame signals (`frame_signals`; samples x directions each):
task_force (the true force along each direction, into the surface),
task_contact (1 while the true contact force along it is positive),
task_force_measured (the reading along the loop's own directions: the
estimated normal on a plane), task_position (the tool's depth along each
direction), task_true_surface_position (the surface's, the same way), and
the estimate along each: task_stiffness, task_damping,
task_surface_position, task_virtual_desired_position, task_has_estimate and
the standard errors task_stiffness_std, task_damping_std,
task_surface_position_std; a plane task also estimated_normal and
true_normal (world), normal_error_deg (the angle between them) and
slide_progress (m: the distance slid in the tangent plane since the first
contact); on a raster also task_holding (1 over the held press after the
raster, unmodulated), task_overshoot_judged (1 on the samples whose peak
the overshoot verdict judges: the first press and the held press, not the
lines, where a point contact meets a step in k as a step in force) and, on
a plane whose coordinates the station knows, estimate_position_2d (the
estimate's position, estimate_position, in the plane's coordinates, m)."""

import dataclasses as dc
import math

import numpy as np
from pydrake.polynomial import Polynomial
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, MatrixGain, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from diagrams.controllers import approach_speed, schedule_model, schedule_options
from diagrams.estimators import make_estimator
from diagrams.force_sensor import VALID_PAST_END
from diagrams.implementations import compiled_estimators, compiled_systems
from diagrams.scenario import AXES, BfgsCumulative, PressAndSlide, RasterScan, Trajectory
from diagrams.schema import as_variant
from systems import compiled
from systems.contact_latch import ContactLatch
from systems.plane_hybrid_controller import (PlaneHybridController, SurfaceSlideReference,
                                             raster_path)
from systems.plane_impedance_estimator import PlaneImpedanceEstimator
from systems.symbolic_hybrid_controller import make_hybrid_controller

# The estimate's per-quantity outputs a frame reads, task key -> estimator port.
ESTIMATE_SIGNALS = {"task_stiffness": "stiffness", "task_damping": "damping",
                    "task_has_estimate": "has_estimate", "task_stiffness_std": "stiffness_std",
                    "task_damping_std": "damping_std"}


def desired_trajectory(polynomial, end_time: float) -> PiecewisePolynomial:
    """p_d(t) per axis from its polynomial coefficients, valid on [0, end_time]."""
    rows = np.array([[Polynomial(np.asarray(c, float))] for c in polynomial])
    return PiecewisePolynomial([rows], [0.0, float(end_time)])


def angle_deg(a, b) -> np.ndarray:
    """The angle between unit vectors (rows of a and b), degrees."""
    return np.degrees(np.arccos(np.minimum(1.0, np.abs(np.sum(np.atleast_2d(a) * np.atleast_2d(b),
                                                               axis=1)))))


def first_contact(logs):
    """The index of the first sample whose reading is nonzero (a NaN reading
    is no information), or None."""
    touching = np.flatnonzero(np.linalg.norm(np.nan_to_num(logs["measured_force"]), axis=1) > 0)
    return int(touching[0]) if touching.size else None


class AxisTask:
    """The paper's task on the station's axes (its `axes`): per axis the
    estimator of the scenario's estimator section and the hybrid controller
    of its controller section (eqs. 2-6), following the desired trajectory
    (`polynomial`, default the scenario's; on a station commanded by speed,
    the approach from its start along z at the approach speed), with
    `controller_options` over the controller's keywords. With
    controller.contact_switch `hold` a ContactLatch stands between the
    sensor's contact flag and the controller."""

    frame = "axes"
    force_from_reference = False

    def __init__(self, scenario, station, polynomial=None, controller_options=None):
        self.scenario = scenario
        self.axes = list(station.axes)
        self.directions = [AXES[i] for i in self.axes]
        self.truth = dict(station.truth)
        self.world_down = tuple(station.world_down_axes)
        self.controller_options = dict(controller_options or {})
        approach = scenario.task.approach
        self.polynomial = polynomial or (approach.polynomial if isinstance(
            approach, Trajectory) else None)
        if polynomial is None and station.command == "velocity_command":
            # Free motion: approach along z at the commanded speed from the start pose.
            p0, speed = station.start_tool_position, approach_speed(scenario)
            self.polynomial = [[p0[0]], [p0[1]], [p0[2], speed]]
            self.controller_options.setdefault("initial_velocity", [0.0, 0.0, speed])
        self.controller_fields = ("virtual_desired_position", "has_estimate", "stiffness",
                                  "damping")

    def make_estimator(self, offset):
        return make_estimator(self.scenario.estimator, offset,
                              use_compiled=compiled_estimators(self.scenario))

    def make_controller(self, offset):
        cc = self.scenario.controller
        make = (compiled.make_hybrid_controller if compiled_systems(self.scenario)
                else make_hybrid_controller)
        return make(
            mass=cc.mass, kp1=cc.kp1, kd=cc.kd, kp2=cc.kp2, bf=cc.bf,
            lam=cc.virtual_damping_gain, bv_max=cc.max_virtual_damping, period=cc.period,
            implicit_damping=cc.implicit_damping, offset=offset,
            **{**schedule_options(self.scenario), **self.controller_options})

    def make_reference(self):
        return TrajectorySource(desired_trajectory(
            self.polynomial, self.scenario.simulation_duration + VALID_PAST_END),
            output_derivative_order=2)

    def connect(self, builder: DiagramBuilder, loop, measured) -> None:
        """The task's own connections: the reference to the controller, and
        the contact flag (latched with contact_switch `hold`)."""
        contact = measured["contact"]
        if self.scenario.controller.contact_switch == "hold":
            latch = builder.AddNamedSystem("contact_latch",
                                           ContactLatch(schedule_model(self.scenario)[0]))
            for name, port in (("contact", contact),
                               ("measured_state", measured["measured_state"]),
                               ("desired_force", loop.desired_force.get_output_port())):
                builder.Connect(port, latch.GetInputPort(name))
            contact = latch.GetOutputPort("contact")
        builder.Connect(contact, loop.controller.GetInputPort("contact"))
        builder.Connect(loop.reference.get_output_port(),
                        loop.controller.GetInputPort("desired_state"))

    def logged(self, station) -> dict:
        """The task's signals beyond the loop's: none."""
        return {}

    def add_truth_systems(self, builder, station, estimator) -> dict:
        return {}

    def frame_signals(self, logs, station) -> dict:
        a = self.axes
        contact = station.true_contact_force(logs)[:, a]
        out = {"task_force": logs["true_force"][:, a], "task_contact": (contact > 0) * 1.0,
               "task_force_measured": logs["measured_force"][:, a],
               "task_position": logs["state"][:, a],
               "task_true_surface_position": np.tile(np.asarray(self.truth["p_e"], float),
                                                     (len(logs["time"]), 1)),
               "task_surface_position": logs["surface_position"][:, a],
               "task_surface_position_std": logs["surface_position_std"][:, a],
               "task_virtual_desired_position": logs["virtual_desired_position"][:, a]}
        for key, port in ESTIMATE_SIGNALS.items():
            out[key] = logs[port][:, a]
        return {key: np.array(value, float) for key, value in out.items()}

    def desired_force(self):
        return np.asarray(self.scenario.controller.desired_force, float)[self.axes]


@dc.dataclass
class PlaneTaskConfig:
    """The plane task in the station's frame: the approach from `start` at
    `approach_velocity`, the estimator's `initial_normal` (opposite the
    approach), the press for settle_time, the slide (slide_direction,
    projected on the estimated plane, slide_distance, slide_speed) and the
    plane estimator's own parameters (min_slide_speed, min_slide in m,
    max_normal_std in deg), and whether the reference holds the slide's end
    point once reached (SurfaceSlideReference's hold_end; the UR10's), and
    the estimator's forgetting_time (s; 0: none) and force_bias_std (N);
    on a raster its `path` (waypoints in the slide's tangent coordinates,
    raster_path; None: one line of slide_distance), the force modulation
    (force_amplitude N, force_frequency Hz) and whether the estimator holds
    the plane (hold_plane, a surface stated to be flat) and runs its change
    test."""
    start: list
    approach_velocity: list
    initial_normal: list
    settle_time: float
    slide_direction: list
    slide_distance: float
    slide_speed: float
    min_slide_speed: float
    min_slide: float
    max_normal_std: float
    hold_end: bool = False
    forgetting_time: float = 0.0
    force_bias_std: float = 0.0
    path: list | None = None
    force_amplitude: float = 0.0
    force_frequency: float = 1.0
    hold_plane: bool = False
    change_test: bool = False

    @property
    def slide_length(self) -> float:
        """The slide's length along its path (m)."""
        if self.path is None:
            return self.slide_distance
        # (Summed as the reference sums it.)
        return float(np.cumsum(np.linalg.norm(np.diff(np.asarray(self.path, float), axis=0),
                                              axis=1))[-1])


def plane_task_config(scenario, station) -> PlaneTaskConfig:
    """The scenario's plane task (its `!PressAndSlide` task and `!BfgsPlane`
    estimator) in the station's frame: on the point mass the world's; on
    the UR10 the task frame A (the station's R_SW) from the station's
    start, approaching along its z at the (guarded) approach speed and
    holding the slide's end point."""
    t, e = scenario.task, scenario.estimator
    start = list(station.start_tool_position)
    raster = {}
    if isinstance(t, RasterScan):
        raster = dict(path=raster_path(t.slide_distance, t.lines, t.line_spacing),
                      force_amplitude=t.force_amplitude, force_frequency=t.force_frequency,
                      hold_plane=t.flat_surface, change_test=e.change_test)
    if station.command == "control_force":
        return PlaneTaskConfig(start, [0.0, 0.0, -t.approach_speed], [0.0, 0.0, 1.0],
                               t.settle_time, list(t.slide_direction), t.slide_distance,
                               t.slide_speed, e.min_slide_speed, e.min_slide, e.max_normal_std,
                               forgetting_time=e.forgetting_time,
                               force_bias_std=e.force_bias_std, **raster)
    R = station.R_SW
    return PlaneTaskConfig(start, [0.0, 0.0, approach_speed(scenario)],
                           (R @ [0.0, 0.0, 1.0]).tolist(), t.settle_time,
                           (R @ t.slide_direction).tolist(), t.slide_distance, t.slide_speed,
                           e.min_slide_speed, e.min_slide, e.max_normal_std, hold_end=True,
                           forgetting_time=e.forgetting_time,
                           force_bias_std=e.force_bias_std, **raster)


def make_plane_estimator(estimator, config: PlaneTaskConfig, offset=0.0, use_compiled=False):
    """The plane estimator from a `!BfgsPlane` estimator and the plane task,
    started from the normal opposite the approach; with use_compiled the
    compiled one (systems.compiled)."""
    e, t = estimator, config
    system = compiled.PlaneImpedanceEstimator if use_compiled else PlaneImpedanceEstimator
    return system(
        period=e.period, z0=e.z0, initial_normal=t.initial_normal,
        min_slide_speed=t.min_slide_speed, min_slide=t.min_slide,
        max_normal_std=math.radians(t.max_normal_std), forgetting_time=t.forgetting_time,
        force_bias_std=t.force_bias_std, hold_plane=t.hold_plane,
        change_test=t.change_test, hold_normal_std=math.radians(e.hold_normal_std),
        change_samples=e.change_samples, change_false_alarm=e.change_false_alarm,
        delta1=e.delta1, delta2=e.delta2,
        epsilon=e.epsilon, max_iterations=e.max_iterations,
        min_position_excitation=e.min_position_excitation,
        min_velocity_excitation=e.min_velocity_excitation,
        min_decorrelation=e.min_decorrelation, force_noise_std=e.force_noise_std,
        max_stiffness_error=e.max_stiffness_error, offset=offset,
        lowpass_cutoff_hz=e.lowpass_cutoff_hz)


# The signals a plane task logs beyond the loop's: the normal's estimate.
PLANE_LOGGED = {
    "surface_normal": ("estimator", "surface_normal"),
    "surface_normal_std": ("estimator", "surface_normal_std"),
    "has_surface_normal": ("estimator", "has_surface_normal"),
}
# And on a raster: the distance along the path, the commanded force, where
# the estimate applies and whether the plane is held.
RASTER_LOGGED = {
    "path_progress": ("desired_trajectory", "path_progress"),
    "commanded_force": ("desired_trajectory", "desired_force"),
    "estimate_position": ("estimator", "estimate_position"),
    "has_held_plane": ("estimator", "has_held_plane"),
}


class PlaneTask:
    """The plane task (PlaneTaskConfig) around a station: the plane estimator,
    the controller in its estimated frame (on a station commanded by speed,
    its speed mode: speedl, 3-D translational), the approach / press / slide
    reference (SurfaceSlideReference) in the same frame.

    With `assumed_normal` (a unit 3-vector) the controller and the slide
    reference work in that fixed frame instead of the estimated one, the
    paper's axis-aligned assumption, and the paper's per-axis estimator
    (the plane estimator's fit as a `!BfgsCumulative`) runs beside it on
    the same signals, its stiffness logged as "axis_stiffness"."""

    frame = "plane"
    directions = ["n"]

    def __init__(self, scenario, station, assumed_normal=None, config=None):
        self.scenario = scenario
        self.config = config or plane_task_config(scenario, station)
        # With the estimate schedule the controller also reads the estimate.
        self.scheduled = scenario.controller.gain_schedule == "estimate"
        self.controller_fields = ("virtual_desired_position",) + (
            ("has_estimate", "stiffness", "damping") if self.scheduled else ())
        self.raster = self.config.path is not None
        # The reference commands the force (its modulation) on a raster.
        self.force_from_reference = self.raster
        self.assumed_normal = assumed_normal
        self.axes = list(station.axes)
        self.speed = station.command == "velocity_command"
        self.world_down = ("n",)
        self.R_SW = np.asarray(station.R_SW, float)
        truth = station.truth
        n = np.asarray(station.surface_normal, float)
        offset = station.surface_offsets(n[None, :])[0]
        self.truth = {**{key: value for key, value in truth.items() if key != "p_e"},
                      "k": [truth["k"][0]], "b": [truth["b"][0]], "p_e": [-float(offset)],
                      "normal": n.tolist()}

    def make_estimator(self, offset):
        return make_plane_estimator(self.scenario.estimator, self.config, offset,
                                    use_compiled=compiled_systems(self.scenario))

    def make_controller(self, offset):
        cc, t = self.scenario.controller, self.config
        controller_type = (compiled.PlaneHybridController if compiled_systems(self.scenario)
                           else PlaneHybridController)
        schedule = {}
        if self.scheduled:  # along the normal: the norm of F_d is its step
            options = schedule_options(self.scenario)
            schedule = {key: options[key] for key in (
                "gain_schedule", "damping_ratio", "target_bandwidth", "max_expected_stiffness",
                "schedule_period", "schedule_mode", "max_contact_speed")}
            schedule["force_step"] = float(np.linalg.norm(cc.desired_force))
        return controller_type(
            mass=cc.mass, kp1=cc.kp1[0], kd=cc.kd[0], kp2=cc.kp2[2], bf=cc.bf[2],
            lam=cc.virtual_damping_gain[2], bv_max=cc.max_virtual_damping[2],
            **(dict(period=cc.period, implicit_damping=cc.implicit_damping,
                    initial_velocity=t.approach_velocity, offset=offset) if self.speed
               else {}), **schedule)

    def make_reference(self):
        t = self.config
        return SurfaceSlideReference(
            start=t.start, approach_velocity=t.approach_velocity,
            settle_time=t.settle_time, slide_direction=t.slide_direction,
            slide_distance=t.slide_distance, slide_speed=t.slide_speed,
            period=self.scenario.estimator.period, hold_end=t.hold_end, path=t.path,
            desired_force=self.scenario.controller.desired_force,
            force_amplitude=t.force_amplitude, force_frequency=t.force_frequency)

    def connect(self, builder: DiagramBuilder, loop, measured) -> None:
        """The task's own connections: the contact flag to the controller,
        the reference's inputs and output, and the frame (the estimated
        normal, or the assumed one) to the controller and the reference."""
        builder.Connect(measured["contact"], loop.controller.GetInputPort("contact"))
        for name in ("contact", "measured_state"):
            builder.Connect(measured[name], loop.reference.GetInputPort(name))
        builder.Connect(loop.reference.GetOutputPort("desired_state"),
                        loop.controller.GetInputPort("desired_state"))
        frame = loop.estimator.GetOutputPort("surface_normal")
        if self.assumed_normal is not None:
            frame = builder.AddNamedSystem("assumed_normal", ConstantVectorSource(
                np.asarray(self.assumed_normal, float))).get_output_port()
            axis_estimator = builder.AddNamedSystem(
                "axis_estimator", make_estimator(
                    as_variant(self.scenario.estimator, BfgsCumulative), loop.offset,
                    use_compiled=compiled_estimators(self.scenario)))
            for name, port in measured.items():
                builder.Connect(port, axis_estimator.GetInputPort(name))
            builder.Connect(loop.desired_force.get_output_port(),
                            axis_estimator.GetInputPort("desired_force"))
        builder.Connect(frame, loop.controller.GetInputPort("surface_normal"))
        builder.Connect(frame, loop.reference.GetInputPort("surface_normal"))

    def logged(self, station) -> dict:
        """The normal's estimate; on a station whose frame is not the world's
        also the estimated normal turned to world ("surface_normal_world")."""
        logged = dict(PLANE_LOGGED)
        if self.raster:
            logged.update(RASTER_LOGGED)
        if self.assumed_normal is not None:
            logged["axis_stiffness"] = ("axis_estimator", "stiffness")
        if not np.array_equal(self.R_SW, np.eye(3)):
            logged["surface_normal_world"] = ("surface_normal_world", "y0")
        return logged

    def add_truth_systems(self, builder, station, estimator) -> dict:
        """The estimated normal turned from the station's frame to world, on
        a station whose frame is not the world's (it feeds nothing)."""
        if not np.array_equal(self.R_SW, np.eye(3)):
            world = builder.AddNamedSystem("surface_normal_world", MatrixGain(self.R_SW.T))
            builder.Connect(estimator.GetOutputPort("surface_normal"), world.get_input_port())
        return {}

    def frame_signals(self, logs, station) -> dict:
        n_w = station.true_normals(logs)
        d = -(n_w @ self.R_SW.T)  # into the surface, in the station's frame
        contact = station.true_contact_force(logs)
        fn = np.sum(contact * d, axis=1)[:, None]
        estimated = logs["surface_normal"]
        p = logs["state"][:, :3]

        def along(key):
            return np.sum(logs[key] * d, axis=1)[:, None]
        out = {"task_force": fn, "task_contact": (fn > 0) * 1.0,
               "task_force_measured": -np.sum(estimated * logs["measured_force"],
                                              axis=1)[:, None],
               "task_position": np.sum(p * d, axis=1)[:, None],
               "task_true_surface_position": -station.surface_offsets(n_w)[:, None],
               "task_surface_position": along("surface_position"),
               "task_virtual_desired_position": along("virtual_desired_position"),
               "task_surface_position_std": logs["surface_position_std"][:, :1]}
        for key, port in ESTIMATE_SIGNALS.items():
            out[key] = logs[port][:, :1]
        out["estimated_normal"] = estimated @ self.R_SW  # world
        out["normal_error_deg"] = angle_deg(out["estimated_normal"], n_w)[:, None]
        out["true_normal"] = n_w
        first = first_contact(logs)
        progress = np.zeros(len(logs["time"]))
        if first is not None:
            moved = p[first:] - p[first]
            normal = -d[first:]
            progress[first:] = np.linalg.norm(
                moved - normal * np.sum(moved * normal, axis=1)[:, None], axis=1)
        out["slide_progress"] = progress[:, None]
        if self.raster:
            s = logs["path_progress"][:, 0]
            nominal = np.all(logs["commanded_force"] == np.asarray(
                self.scenario.controller.desired_force, float), axis=1)
            holding = (s >= self.config.slide_length - 1e-12) & nominal
            out["task_holding"] = holding[:, None]
            out["task_overshoot_judged"] = ((s <= 0.0) & nominal | holding)[:, None]
            if getattr(station, "plane_axes", None) is not None:
                out["estimate_position_2d"] = (logs["estimate_position"]
                                               - station.plane_point) @ station.plane_axes[:, :2]
        return {key: np.array(value, float) for key, value in out.items()}

    def desired_force(self):
        return np.array([float(np.linalg.norm(self.scenario.controller.desired_force))])

    def slide_window(self, contact_time: float) -> tuple[float, float]:
        """[start, end] of the slide after the first contact at contact_time."""
        t = self.config
        start = contact_time + t.settle_time
        return start, start + t.slide_length / t.slide_speed


def make_task(scenario, station):
    """The scenario's task on `station`: the plane task for a
    `!PressAndSlide`, else the paper's per-axis task."""
    if isinstance(scenario.task, PressAndSlide):
        return PlaneTask(scenario, station)
    return AxisTask(scenario, station)
