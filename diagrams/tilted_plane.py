"""The plane task's loop around a station (a point-mass scenario with
tilted_plane.enabled, a UR10 scenario with ur10.plane_loop): the plane
estimator, the controller in its estimated frame, the approach / press /
slide reference, the desired force and the protective stop, connected to
the station's ports by name; and the task's own measures (the normal's
error, k's, the normal force while sliding).

The loop works in the station's frame (the point mass's world; the UR10's
task frame A, z down): the approach along world down, the initial normal
world up and the slide direction are expressed there. On the UR10 the
controller runs in its speed mode (speedl, 3-D translational) and the
truth's signals are logged beside it: the contact force on the probe and
the plate's normal (world), and the estimated normal in world."""

import dataclasses as dc
import math

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, MatrixGain

from diagrams.contact_loop import ContactLoop
from diagrams.estimators import add_estimate_fields, make_estimator
from systems.contact_force_on_body import ContactForceOnBody
from systems.cylinder_normal import CylinderNormal
from systems.plane_hybrid_controller import PlaneHybridController, SurfaceSlideReference
from systems.plane_impedance_estimator import PlaneImpedanceEstimator
from systems.protective_stop import ProtectiveStop
from systems.tilted_plane_plant import plane_normal

# The loop signals a tilted-plane run logs beyond the point mass's
# (diagrams/closed_loop.py LOOP_LOGGED): the normal's estimate.
PLANE_LOGGED = {
    "surface_normal": ("estimator", "surface_normal"),
    "surface_normal_std": ("estimator", "surface_normal_std"),
    "has_surface_normal": ("estimator", "has_surface_normal"),
}
# A UR10 plane run logs also (add_ur10_truth_signals): the estimated normal
# in world, the true contact force on the probe (world) and the plate's
# normal (world, out of it).
UR10_PLANE_LOGGED = {
    **PLANE_LOGGED,
    "surface_normal_world": ("surface_normal_world", "y0"),
    "contact_force_world": ("contact_force", "force"),
    "contact_normal_world": ("contact_normal", "y0"),
}


@dc.dataclass
class PlaneTask:
    """The plane task in the station's frame: the approach from `start` at
    `approach_velocity`, the estimator's `initial_normal` (opposite the
    approach), the press for settle_time, the slide (slide_direction,
    projected on the estimated plane, slide_distance, slide_speed) and the
    plane estimator's own parameters (min_slide_speed, min_slide in m,
    max_normal_std in deg), and whether the reference holds the slide's end
    point once reached (SurfaceSlideReference's hold_end; the UR10's), and
    the estimator's forgetting_time (s; 0: none)."""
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


def plane_task(scenario, station=None) -> PlaneTask:
    """The scenario's plane task: its tilted_plane section on the point mass;
    on the UR10 its ur10 section in the task frame A (`station`, a
    Ur10Station, gives the start), with the estimator's min_slide_speed and
    min_slide at the tilted_plane section's defaults."""
    from diagrams.scenario import TiltedPlaneConfig, approach_speed, slide_heading
    if scenario.station == "point_mass":
        t = scenario.tilted_plane
        return PlaneTask(scenario.plant.initial_position, [0.0, 0.0, -t.approach_speed],
                         [0.0, 0.0, 1.0], t.settle_time, t.slide_direction, t.slide_distance,
                         t.slide_speed, t.min_slide_speed, t.min_slide, t.max_normal_std)
    from diagrams.ur10_station import R_AW
    u, t = scenario.ur10, TiltedPlaneConfig()
    start = station.start_tool_position.tolist() if station is not None else None
    return PlaneTask(start, [0.0, 0.0, approach_speed(scenario)],
                     (R_AW @ [0.0, 0.0, 1.0]).tolist(), u.settle_time,
                     (R_AW @ slide_heading(u)).tolist(), u.slide_distance, u.slide_speed,
                     t.min_slide_speed, t.min_slide, u.max_normal_std, hold_end=True,
                     forgetting_time=u.forgetting_time)


def make_plane_estimator(scenario, offset=0.0, task=None):
    """The plane estimator from the scenario's estimator section and its
    plane task (`task`, default plane_task(scenario)), started from the
    normal opposite the approach (world up)."""
    e, t = scenario.estimator, task or plane_task(scenario)
    return PlaneImpedanceEstimator(
        period=e.period, z0=e.z0, initial_normal=t.initial_normal,
        min_slide_speed=t.min_slide_speed, min_slide=t.min_slide,
        max_normal_std=math.radians(t.max_normal_std), forgetting_time=t.forgetting_time,
        delta1=e.delta1, delta2=e.delta2,
        epsilon=e.epsilon, max_iterations=e.max_iterations,
        min_position_excitation=e.min_position_excitation,
        min_velocity_excitation=e.min_velocity_excitation,
        min_decorrelation=e.min_decorrelation, force_noise_std=e.force_noise_std,
        max_stiffness_error=e.max_stiffness_error, offset=offset,
        lowpass_cutoff_hz=e.lowpass_cutoff_hz)


def add_plane_loop(builder: DiagramBuilder, scenario, station, offset=0.0,
                   assumed_normal=None) -> ContactLoop:
    """Add and connect the plane task's loop around `station` (already in
    `builder`: a point-mass station with the tilted plane, whose
    control_force input the controller drives, or a UR10 station, whose
    velocity_command the controller's speed mode drives through the
    protective stop, which ramps it down after a trip).

    With `assumed_normal` (a unit 3-vector) the controller and the slide
    reference work in that fixed frame instead of the estimated one, the
    paper's axis-aligned assumption, and the paper's per-axis estimator
    (the scenario's estimator section, diagrams.estimators) runs beside the
    plane estimator on the same signals, its stiffness exported as
    "axis_stiffness"."""
    cc = scenario.controller
    t = plane_task(scenario, station)
    speed = station.HasInputPort("velocity_command")
    estimator = builder.AddNamedSystem("estimator",
                                       make_plane_estimator(scenario, offset, t))
    controller = builder.AddNamedSystem("controller", PlaneHybridController(
        mass=cc.mass, kp1=cc.kp1[0], kd=cc.kd[0], kp2=cc.kp2[2], bf=cc.bf[2],
        lam=cc.virtual_damping_gain[2], bv_max=cc.max_virtual_damping[2],
        **(dict(period=cc.period, implicit_damping=cc.implicit_damping,
                initial_velocity=t.approach_velocity, offset=offset) if speed else {})))
    reference = builder.AddNamedSystem("desired_trajectory", SurfaceSlideReference(
        start=t.start, approach_velocity=t.approach_velocity,
        settle_time=t.settle_time, slide_direction=t.slide_direction,
        slide_distance=t.slide_distance, slide_speed=t.slide_speed,
        period=scenario.estimator.period, hold_end=t.hold_end))
    desired_force = builder.AddNamedSystem(
        "desired_force", ConstantVectorSource(np.asarray(cc.desired_force, float)))
    measured = {name: station.GetOutputPort(name)
                for name in ("measured_state", "measured_force", "contact")}
    for name, port in measured.items():
        builder.Connect(port, estimator.GetInputPort(name))
        builder.Connect(port, controller.GetInputPort(name))
    for name in ("contact", "measured_state"):
        builder.Connect(measured[name], reference.GetInputPort(name))
    for consumer in (estimator, controller):
        builder.Connect(desired_force.get_output_port(), consumer.GetInputPort("desired_force"))
    builder.Connect(reference.GetOutputPort("desired_state"),
                    controller.GetInputPort("desired_state"))
    fields = add_estimate_fields(builder, estimator)
    builder.Connect(fields["virtual_desired_position"],
                    controller.GetInputPort("virtual_desired_position"))
    builder.Connect(estimator.GetOutputPort("estimate_started"),
                    controller.GetInputPort("estimate_started"))
    frame = estimator.GetOutputPort("surface_normal")
    if assumed_normal is not None:
        frame = builder.AddNamedSystem("assumed_normal", ConstantVectorSource(
            np.asarray(assumed_normal, float))).get_output_port()
        axis_estimator = builder.AddNamedSystem(
            "axis_estimator", make_estimator(scenario.estimator, offset))
        for name, port in measured.items():
            builder.Connect(port, axis_estimator.GetInputPort(name))
        builder.Connect(desired_force.get_output_port(),
                        axis_estimator.GetInputPort("desired_force"))
        builder.ExportOutput(axis_estimator.GetOutputPort("stiffness"), "axis_stiffness")
    builder.Connect(frame, controller.GetInputPort("surface_normal"))
    builder.Connect(frame, reference.GetInputPort("surface_normal"))
    safety = scenario.safety
    limits = dict(max_force=safety.max_force, max_tip_speed=safety.max_tip_speed,
                  max_penetration=safety.max_penetration,
                  period=safety.period or scenario.estimator.period, offset=offset,
                  axes=station.axes)
    command = "velocity_command" if speed else "control_force"
    if speed:  # the stop gates the speed command (diagrams/contact_loop.py)
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(
            **limits, deceleration=safety.stop_deceleration))
        builder.Connect(stop.GetOutputPort("command"), station.GetInputPort(command))
    else:
        builder.Connect(controller.GetOutputPort(command), station.GetInputPort(command))
        stop = builder.AddNamedSystem("protective_stop", ProtectiveStop(**limits, gate=False))
    for name, port in measured.items():
        builder.Connect(port, stop.GetInputPort(name))
    for name in ("surface_position", "has_estimate"):
        builder.Connect(fields[name], stop.GetInputPort(name))
    builder.Connect(controller.GetOutputPort(command), stop.GetInputPort("command"))
    return ContactLoop(estimator, controller, reference, desired_force, stop)


def curved(station) -> bool:
    """Whether a UR10 station presses a cylinder with a ball probe, whose
    true normal under the probe turns (add_ur10_truth_signals)."""
    return getattr(station, "cylinder_axis", None) is not None and \
        getattr(station, "p_probe_ball", None) is not None


def ur10_plane_logged(station) -> dict:
    """UR10_PLANE_LOGGED for `station`: on a cylinder pressed with a ball
    probe its contact_normal_world is the CylinderNormal's output."""
    if curved(station):
        return {**UR10_PLANE_LOGGED, "contact_normal_world": ("contact_normal", "normal")}
    return UR10_PLANE_LOGGED


def add_ur10_truth_signals(builder: DiagramBuilder, station, estimator) -> None:
    """The systems UR10_PLANE_LOGGED reads beside a UR10 plane loop: the
    contact force on the probe from the plant's contact results
    ("contact_force", world), the surface's normal ("contact_normal", world:
    the plate's, the station's truth; on a cylinder pressed with a ball probe
    the cylinder's normal through the ball's centre, CylinderNormal, from the
    geometry) and the estimated normal turned from the task frame to world
    ("surface_normal_world"). None of them feeds the loop."""
    from diagrams.ur10_station import R_AW
    force = builder.AddNamedSystem("contact_force", ContactForceOnBody(
        station.plant, station.probe))
    builder.Connect(station.GetOutputPort("contact_results"),
                    force.GetInputPort("contact_results"))
    if curved(station):
        normal = builder.AddNamedSystem("contact_normal", CylinderNormal(
            station.plant, station.probe, station.p_probe_ball, *station.cylinder_axis))
        builder.Connect(station.GetOutputPort("body_poses"), normal.GetInputPort("body_poses"))
    else:
        builder.AddNamedSystem("contact_normal", ConstantVectorSource(
            np.asarray(station.truth["normal"], float)))
    world = builder.AddNamedSystem("surface_normal_world", MatrixGain(R_AW.T))
    builder.Connect(estimator.GetOutputPort("surface_normal"), world.get_input_port())


# The estimate drawn in a recording (draw_plane_estimate): the normal's
# arrow length and radius, the tangent plane's side and thickness (m).
DRAWN_NORMAL = (0.08, 0.002)
DRAWN_PLANE = (0.08, 0.001)


def draw_plane_estimate(meshcat, logs) -> None:
    """Add the estimated normal (a red rod along it from the tool's tip) and
    tangent plane (a translucent blue square through the tip) to the
    Meshcat's recording, at every logged sample of a UR10 plane run (logs
    of UR10_PLANE_LOGGED: the tip's state in the task frame, the normal in
    world), shown from the first contact on. Call after the recording
    stops and before it is published."""
    from pydrake.geometry import Box, Cylinder, Rgba
    from pydrake.math import RigidTransform, RotationMatrix

    from diagrams.ur10_station import R_AW
    length, radius = DRAWN_NORMAL
    side, thickness = DRAWN_PLANE
    normal_path, plane_path = "/drake/plane_estimate/normal", "/drake/plane_estimate/plane"
    meshcat.SetObject(normal_path, Cylinder(radius, length), Rgba(0.85, 0.1, 0.1, 1.0))
    meshcat.SetObject(plane_path, Box(side, side, thickness), Rgba(0.1, 0.4, 0.9, 0.35))
    animation = meshcat.get_mutable_recording()
    touching = np.flatnonzero(np.linalg.norm(np.nan_to_num(logs["measured_force"]), axis=1) > 0)
    first = touching[0] if touching.size else len(logs["time"])
    for path in (normal_path, plane_path):
        animation.SetProperty(animation.frame(0.0), path, "visible", False)
    for k in range(first, len(logs["time"])):
        frame = animation.frame(float(logs["time"][k]))
        n = logs["surface_normal_world"][k]
        tip = R_AW.T @ logs["state"][k, :3]
        R = RotationMatrix.MakeFromOneVector(n, 2)
        animation.SetTransform(frame, plane_path, RigidTransform(R, tip))
        animation.SetTransform(frame, normal_path, RigidTransform(R, tip + 0.5 * length * n))
        if k == first:
            for path in (normal_path, plane_path):
                animation.SetProperty(frame, path, "visible", True)


def plane_truth(scenario) -> dict:
    """The tilted plane's truth: k, b (per axis, equal), the normal, the
    point where the approach line meets the plane (as p_e), the tilt."""
    t = scenario.tilted_plane
    n = plane_normal(t.roll, t.pitch, t.yaw)
    start = np.asarray(scenario.plant.initial_position, float)
    below = start + np.array([0.0, 0.0, 1.0]) * (n @ (np.asarray(t.point) - start)) / n[2]
    return {"k": [t.stiffness] * 3, "b": [t.damping] * 3, "p_e": below.tolist(),
            "normal": n.tolist()}


def turning_normal(logs) -> bool:
    """Whether a UR10 plane run's true normal under the probe changes over
    the run (a curved surface: contact_normal_world from CylinderNormal)."""
    normals = logs.get("contact_normal_world")
    return normals is not None and len(normals) > 0 and bool(np.ptp(normals, axis=0).max() > 0)


def true_normal_force(logs, truth) -> np.ndarray:
    """The true normal force on the probe at every sample of a UR10 plane
    run: the contact force along the true normal, the station's (a plate's)
    or, on a curved surface, the sample's contact_normal_world."""
    if turning_normal(logs):
        return np.sum(logs["contact_force_world"] * logs["contact_normal_world"], axis=1)
    return logs["contact_force_world"] @ np.asarray(truth["normal"], float)


def angle_deg(a, b) -> np.ndarray:
    """The angle between unit vectors (rows of a and b), degrees."""
    return np.degrees(np.arccos(np.minimum(1.0, np.abs(np.sum(np.atleast_2d(a) * np.atleast_2d(b),
                                                               axis=1)))))


def curved_measures(scenario, logs, truth) -> dict:
    """plane_measures on a curved surface (turning_normal), against the
    true normal under the probe at each sample: its tilt and the estimate's
    error at the run's end, the true normal force over the slide and the
    contact losses as plane_measures, the angle the true normal turned
    through over the slide ("normal_turn_deg"), the estimate's worst and mean
    error over the slide ("slide_normal_error_max_deg", "..._mean_deg"),
    the chord from the first contact point to the last ("slid_m") and k's
    error against the truth's (secant) k."""
    t = plane_task(scenario)
    normals, estimated = logs["contact_normal_world"], logs["surface_normal_world"]
    fn = true_normal_force(logs, truth)
    fd = float(np.linalg.norm(scenario.controller.desired_force))
    time, state = logs["time"], logs["state"]
    error = angle_deg(estimated, normals)
    out = {"tilt_deg": float(math.degrees(math.acos(min(1.0, normals[-1][2])))),
           "normal_error_deg": float(error[-1]),
           "normal_std_deg": float(math.degrees(logs["surface_normal_std"][-1, 0])),
           "k_error": float(logs["stiffness"][-1, 0] / truth["k"][0] - 1.0)}
    touching = np.flatnonzero(np.linalg.norm(logs["measured_force"], axis=1) > 0)
    if touching.size == 0:
        return {**out, "contact": False}
    t_c = time[touching[0]]
    start = t_c + t.settle_time
    end = start + t.slide_distance / t.slide_speed
    whole = (time >= start) & (time <= end)
    out.update({
        **_slide_measures(time, fn, fd, t_c, start, end, logs["has_surface_normal"]),
        "slid_m": float(np.linalg.norm(state[-1, :3] - state[touching[0], :3])),
        "normal_turn_deg": float(angle_deg(normals[whole][0], normals[whole][-1])[0])
        if whole.any() else math.nan,
        "slide_normal_error_max_deg": float(np.max(error[whole])) if whole.any() else math.nan,
        "slide_normal_error_mean_deg": float(np.mean(error[whole])) if whole.any()
        else math.nan})
    return out


def plane_measures(scenario, logs, truth=None) -> dict:
    """The task's measures from a run's logs (diagrams.results.collect_logs,
    with PLANE_LOGGED, on the UR10 UR10_PLANE_LOGGED): the final normal's
    angle to the truth (deg) and its standard error (deg), k's relative
    error, the true normal force's largest relative deviation from F_d over
    the slide (from the time the slide starts plus 0.2 s, settling its start,
    to its end), its mean, the contact losses after the first contact (true
    normal force 0), the distance slid along the plane and the time the
    geometric normal was accepted after contact. On the UR10 the truth is
    the station's (`truth`: its "k" and "normal"), the true force the plant's
    contact force on the probe and the normal the estimate in world; on a
    curved surface (turning_normal) curved_measures."""
    if scenario.station != "point_mass" and turning_normal(logs):
        return curved_measures(scenario, logs, truth)
    t = plane_task(scenario)
    if scenario.station == "point_mass":
        truth = plane_truth(scenario)
        n = np.asarray(truth["normal"])
        fn = -(logs["true_force"] @ n)  # F_e = -(F_n n + f)
        estimated, k_true, n_frame = logs["surface_normal"], scenario.tilted_plane.stiffness, n
    else:
        from diagrams.ur10_station import R_AW
        n = np.asarray(truth["normal"], float)
        fn = logs["contact_force_world"] @ n  # the plate's force on the probe, along n
        estimated, k_true = logs["surface_normal_world"], truth["k"][0]
        n_frame = R_AW @ n  # the logged state is in the task frame
    fd = float(np.linalg.norm(scenario.controller.desired_force))
    time, state = logs["time"], logs["state"]
    touching = np.flatnonzero(np.linalg.norm(logs["measured_force"], axis=1) > 0)
    out = {"tilt_deg": float(math.degrees(math.acos(min(1.0, n[2]))))}
    final = estimated[-1]
    out["normal_error_deg"] = float(math.degrees(math.acos(min(1.0, abs(final @ n)))))
    out["normal_std_deg"] = float(math.degrees(logs["surface_normal_std"][-1, 0]))
    k = logs["stiffness"][-1, 0]
    out["k_error"] = float(k / k_true - 1.0)
    if touching.size == 0:
        return {**out, "contact": False}
    n = n_frame
    t_c = time[touching[0]]
    start = t_c + t.settle_time
    end = start + t.slide_distance / t.slide_speed
    moved = state[-1, :3] - state[touching[0], :3]
    out.update({
        **_slide_measures(time, fn, fd, t_c, start, end, logs["has_surface_normal"]),
        "slid_m": float(np.linalg.norm(moved - n * (n @ moved)))})
    return out


def _slide_measures(time, fn, fd, t_c, start, end, has_surface_normal) -> dict:
    """The measures every plane task shares, from the first contact at t_c
    and the slide [start, end]: the true normal force fn's worst relative
    deviation from fd and its mean from start + 0.2 s to end, the contact
    losses (fn to 0) from t_c + 0.05 s, when the geometric normal was
    accepted after t_c."""
    sliding = (time >= start + 0.2) & (time <= end)
    after = time >= t_c + 0.05
    accepted = np.flatnonzero(has_surface_normal[:, 0] > 0.5)
    return {
        "contact": True, "contact_time_s": float(t_c),
        "slide_force_max_error": float(np.max(np.abs(fn[sliding] / fd - 1.0)))
        if sliding.any() else math.nan,
        "slide_force_mean": float(np.mean(fn[sliding])) if sliding.any() else math.nan,
        "contact_losses": int(np.sum(np.diff((fn[after] > 0).astype(int)) < 0)),
        "normal_accepted_after_s": float(time[accepted[0]] - t_c)
        if accepted.size else math.nan}


def _simulate(builder, station, loop, logged, scenario):
    """Log `logged` and the estimator (add_loggers), build, simulate the
    scenario's duration from its initial state; (closed loop, final context,
    logs)."""
    from pydrake.systems.analysis import Simulator

    from diagrams.closed_loop import ClosedLoop
    from diagrams.contact_loop import add_loggers
    from diagrams.results import collect_logs
    loggers = add_loggers(builder, logged, loop.estimator, scenario.log_period)
    closed = ClosedLoop(builder.Build(), station, *loggers, logged, station.axes,
                        station.truth)
    simulator = Simulator(closed.diagram)
    closed.initialize(simulator.get_mutable_context())
    simulator.AdvanceTo(scenario.simulation_duration)
    context = simulator.get_context()
    return closed, context, collect_logs(closed, context)


def run_task(scenario, assumed_normal=None, keep_logs=False) -> dict:
    """Simulate the tilted-plane scenario (validated) and return
    plane_measures, with the frame the controller used: the estimate, or
    `assumed_normal` (add_plane_loop), then also the paper's per-axis
    estimator's final stiffness ("axis_k") and the frame's angle to the
    truth ("frame_error_deg"); with keep_logs the run's logs too ("logs")."""
    from diagrams.closed_loop import LOOP_LOGGED
    from diagrams.point_mass_station import PointMassStation
    from diagrams.scenario import validate
    validate(scenario)
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", PointMassStation(scenario))
    loop = add_plane_loop(builder, scenario, station, assumed_normal=assumed_normal)
    closed, context, logs = _simulate(builder, station, loop,
                                      {**LOOP_LOGGED["point_mass"], **PLANE_LOGGED}, scenario)
    measures = plane_measures(scenario, logs)
    if keep_logs:
        measures["logs"] = logs
    if assumed_normal is not None:
        n, frame = np.asarray(station.truth["normal"]), np.asarray(assumed_normal, float)
        measures["frame_error_deg"] = float(math.degrees(math.acos(min(1.0, abs(
            frame @ n) / np.linalg.norm(frame)))))
        measures["axis_k"] = closed.diagram.GetOutputPort("axis_stiffness").Eval(
            context).tolist()
    else:
        measures["frame_error_deg"] = measures["normal_error_deg"]
    return measures


def run_ur10_task(scenario, keep_logs=False) -> dict:
    """Simulate a UR10 plane-task scenario (ur10.plane_loop; validated) and
    return plane_measures, with the true normal force's worst relative
    deviation from F_d over the whole slide, from its first sample
    ("slide_force_max_error_from_start") and whether the protective stop
    tripped ("protective_stop"); with keep_logs also the run's logs ("logs")
    and the station's truth ("truth")."""
    from diagrams.run import simulate
    from diagrams.scenario import validate
    validate(scenario)
    station, logs, _ = simulate(scenario)
    measures = plane_measures(scenario, logs, station.truth)
    t = plane_task(scenario)
    fd = float(np.linalg.norm(scenario.controller.desired_force))
    fn = true_normal_force(logs, station.truth)
    if measures["contact"]:
        start = measures["contact_time_s"] + t.settle_time
        sliding = (logs["time"] >= start) & (
            logs["time"] <= start + t.slide_distance / t.slide_speed)
        measures["slide_force_max_error_from_start"] = float(
            np.max(np.abs(fn[sliding] / fd - 1.0))) if sliding.any() else math.nan
    measures["protective_stop"] = bool(logs["protective_stop"][0] > 0.5)
    if keep_logs:
        measures["logs"], measures["truth"] = logs, station.truth
    return measures


def judge_plane(scenario, logs, summary) -> dict:
    """The verdict of a plane-task run, judged like diagrams.results.judge
    but along the normal the loop estimated, what it regulates: over the
    last SETTLE_WINDOW the measured normal force -n.F (n the estimate at
    each sample) averages within FORCE_BAND of |F_d| and every sample stays
    within that band plus NOISE_SIGMAS of the sensor's noise; no contact
    loss after the first contact. A run that the generic judge ended
    otherwise (protective_stop, no_contact, a failure, too little contact)
    keeps that verdict. Returns {"verdict", "verdict_reason",
    "tilted_plane": plane_measures, "estimate": the summary's with the final
    estimated normal ("normal", unit, world, out of the surface) and its
    standard error ("normal_std", rad), "slide_time_s": [start, end] of the
    slide in the run (None if it did not start)}."""
    from diagrams.results import FORCE_BAND, NOISE_SIGMAS, SETTLE_WINDOW
    world = logs["surface_normal_world" if scenario.station == "ur10" else "surface_normal"]
    out = {"verdict": summary["verdict"], "verdict_reason": summary["verdict_reason"],
           "tilted_plane": plane_measures(scenario, logs, summary["truth"]),
           "estimate": {**summary["estimate"], "normal": world[-1].tolist(),
                        "normal_std": float(logs["surface_normal_std"][-1, 0])}}
    if scenario.station != "point_mass" and turning_normal(logs):
        out["truth"] = {**summary["truth"],
                        "normal": logs["contact_normal_world"][-1].tolist()}
    t = logs["time"]
    p = plane_task(scenario)
    start = out["tilted_plane"].get("contact_time_s", math.inf) + p.settle_time
    out["slide_time_s"] = None if start > t[-1] else [
        float(start), float(min(start + p.slide_distance / p.slide_speed, t[-1]))]
    reading = np.nan_to_num(logs["measured_force"])
    touching = np.flatnonzero(np.linalg.norm(reading, axis=1) > 0)
    if summary["verdict"] not in ("settled", "not_settled", "bounced") or not len(touching) \
            or t[-1] - t[touching[0]] < SETTLE_WINDOW:
        return out
    lost = np.linalg.norm(reading[touching[0]:], axis=1) == 0.0
    losses = int(np.count_nonzero(~lost[:-1] & lost[1:]))
    if losses:
        out["verdict"], out["verdict_reason"] = "bounced", (
            f"contact was lost {losses} times after the first contact")
        return out
    fd = float(np.linalg.norm(scenario.controller.desired_force))
    last = t >= t[-1] - SETTLE_WINDOW
    fn = -np.sum(logs["surface_normal"][last] * reading[last], axis=1)
    band = FORCE_BAND * fd
    allowance = band + NOISE_SIGMAS * float(np.linalg.norm(scenario.sensor.noise_std))
    mean_error, sample_error = abs(fn.mean() - fd), float(np.max(np.abs(fn - fd)))
    m = out["tilted_plane"]
    note = (f"the normal {m['normal_error_deg']:.3g} deg from the truth (standard error "
            f"{m['normal_std_deg']:.3g} deg), the true normal force over the slide within "
            f"{100 * m['slide_force_max_error']:.3g} % of F_d")
    if mean_error > band:
        out["verdict"], out["verdict_reason"] = "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s the measured force along the estimated "
            f"normal averaged {mean_error:.3g} N off F_d = {fd:g} N, outside the "
            f"{100 * FORCE_BAND:g} % band; {note}")
    elif sample_error > allowance:
        out["verdict"], out["verdict_reason"] = "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s a measured sample along the estimated normal "
            f"was {sample_error:.3g} N off F_d = {fd:g} N, beyond the band plus the sensor's "
            f"noise ({allowance:.3g} N); {note}")
    else:
        out["verdict"], out["verdict_reason"] = "settled", (
            f"over the last {SETTLE_WINDOW:g} s the measured force along the estimated normal "
            f"averaged within {100 * FORCE_BAND:g} % of F_d = {fd:g} N ({mean_error:.3g} N) "
            f"and stayed within the band plus the sensor's noise, no contact loss; {note}")
    return out


def run_paper_loop(scenario) -> dict:
    """The paper's loop as it stands (diagrams/contact_loop.py: the per-axis
    estimator, the hybrid controller switching all three axes to force
    control at contact, F_d = controller.desired_force per axis) against the
    scenario's tilted plane, mirrored into the paper's convention (the plane
    ahead along +z, RollPitchYaw(180 + roll, pitch, yaw): its normal is minus
    the scenario's; approached along +z at approach_speed from
    plant.initial_position mirrored). No slide: the paper's task is the
    press. Returns the true normal force's mean over the last second ("fn"),
    how far the contact point has moved in the plane since the first contact
    ("drift_m"), the final speed, and the estimator's final stiffness on z
    and whether it has an estimate there."""
    import dataclasses as dc

    from diagrams.closed_loop import LOOP_LOGGED
    from diagrams.contact_loop import add_contact_loop
    from diagrams.point_mass_station import PointMassStation
    t, pm = scenario.tilted_plane, scenario.plant
    start = [pm.initial_position[0], pm.initial_position[1], -pm.initial_position[2]]
    mirrored = dc.replace(
        scenario, tilted_plane=dc.replace(t, roll=180.0 + t.roll),
        plant=dc.replace(pm, initial_position=start,
                         initial_velocity=[0.0, 0.0, t.approach_speed]))
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", PointMassStation(mirrored))
    loop = add_contact_loop(builder, mirrored, station,
                            polynomial=[[start[0]], [start[1]], [start[2], t.approach_speed]])
    _, _, logs = _simulate(builder, station, loop, LOOP_LOGGED["point_mass"], scenario)
    n = np.asarray(station.truth["normal"])
    time, p = logs["time"], logs["state"][:, :3]
    touching = np.flatnonzero(np.linalg.norm(logs["measured_force"], axis=1) > 0)
    last = time >= time[-1] - 1.0
    moved = p[-1] - p[touching[0]] if touching.size else np.zeros(3)
    return {"fn": float(np.mean(-(logs["true_force"][last] @ n))),
            "drift_m": float(np.linalg.norm(moved - n * (n @ moved))),
            "speed": float(np.linalg.norm(logs["state"][-1, 3:])),
            "k_z": float(logs["stiffness"][-1, 2]), "has_z": bool(logs["has_estimate"][-1, 2])}
