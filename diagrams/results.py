"""Logs of a run turned into the results contract (summary.json): the
measures and the verdict, in the task's frame (diagrams/tasks.py: per axis,
or along the normal of a plane). One judge and one set of measures serve
every task; they read the frame signals (task_force, task_contact,
task_force_measured, ...) that collect_logs adds to the logs."""

import math
import os
import warnings

import numpy as np
from pydrake.systems.framework import Context

from diagrams.controllers import approach_speed, guarded_approach_speeds, schedule_model
from diagrams.estimators import NAMES
from diagrams.loop import ESTIMATE_LAYOUT, ClosedLoop
from diagrams.scenario import (AXES, PointMass, RasterScan, Straight,
                               raster_duration)
from diagrams.tasks import angle_deg, first_contact
from systems import gain_schedule as gs
from systems.protective_stop import LIMITS

# Tolerances of convergence_time_s (also the core tests' tolerances).
K_TOLERANCE = 0.01  # relative
B_TOLERANCE = 0.05  # relative, with an absolute floor of B_FLOOR
B_FLOOR = 1e-3  # N s/m
PE_TOLERANCE = 1e-4  # m
FORCE_BAND = 0.02  # relative band of force_settling_time_s and of the verdict
FORCE_FLOOR = 0.01  # N, the band's floor (an axis whose F_d is 0)
SETTLE_WINDOW = 1.0  # s: a settled run holds the band over the run's last second
# A contact is established once the reading's norm exceeds this many times
# beta: before that a noisy reading at a force still near beta falls back
# under it (first-touch chatter, reported).
ESTABLISHED = 2.0
# Every measured sample of that second lies within the band plus this many
# standard deviations of the sensor's noise (and half its quantum).
NOISE_SIGMAS = 5.0
# The plane measures' slide force is judged from this long after the slide
# starts (its start settling), s.
SLIDE_SETTLE = 0.2

# How a run can end (summary.json's "verdict") and the exit code
# scripts/simulate.py gives each.
VERDICTS = {
    "settled": 0,  # the task force within FORCE_BAND of F_d over the last second
    "not_settled": 4,  # the run completed, the force did not settle
    "bounced": 4,  # the true contact lost after the first contact
    "no_contact": 4,  # the sensor never read a force above beta
    "no_map": 4,  # a raster whose estimator published no estimate on its lines
    "overshoot": 4,  # the true task force peaked above verdict.max_overshoot
    "interrupted": 130,  # SIGINT or SIGTERM ended the run (exit 128 + the signal)
    "protective_stop": 3,  # a safety limit tripped and ended the run
    "diverged": 1,  # the loop's signals left every physical range
    "solver_failure": 1,  # Drake's Simulator stopped (the contact solver)
}
# The protective stop's limits (systems/protective_stop.py LIMITS), as a
# reason names them.
LIMIT_WORDS = {"max_force": ("the measured force's norm", "N"),
               "max_tip_speed": ("the tool's speed", "m/s"),
               "max_penetration": ("the penetration past the surface", "m")}


def collect_logs(closed: ClosedLoop, context: Context) -> dict[str, np.ndarray]:
    """{name: samples x dims} of every logged signal on the loop's sample
    times, plus "time", from a Context of the closed loop's diagram
    (diagrams.run.build_station's), and the task's frame signals
    (diagrams/tasks.py). The estimator's signals, piecewise constant between
    their updates, are held onto those times (exactly)."""
    loop = closed.loop_logger.FindLog(context)
    time = loop.sample_times()
    logs = {"time": time}
    data, start = loop.data().T, 0
    for name in closed.loop_logged:
        size = closed.diagram.GetOutputPort(name).size()  # exported under its name
        logs[name] = data[:, start:start + size].copy()
        start += size
    log = closed.estimate_logger.FindLog(context)
    # Logged at t_k before the update at t_k: held over (t_{k-1}, t_k].
    idx = np.minimum(np.searchsorted(log.sample_times(), time, side="left"),
                     log.num_samples() - 1)
    estimate = log.data().T[idx]
    for i, name in enumerate(ESTIMATE_LAYOUT):
        logs[name] = estimate[:, 3 * i:3 * i + 3].copy()
    stop = closed.diagram.GetSubsystemByName("protective_stop")
    # [tripped, time, limit (1-based), value] at the end: not a time series.
    logs["protective_stop"] = stop.GetOutputPort("status").Eval(
        stop.GetMyContextFromRoot(context)).copy()
    with np.errstate(all="ignore"):  # a diverged run's signals as they are
        logs.update(closed.task.frame_signals(logs, closed.station))
    return logs


def falling_edges(on, start=0):
    """Per column, how many times `on` (samples x columns, bool) goes from
    true to false from sample `start` on."""
    on = np.asarray(on, bool)[start:]
    return np.count_nonzero(on[:-1] & ~on[1:], axis=0).tolist()


def contact_counts(scenario, logs, detection):
    """(contact_losses, reading_drops, chatter) per task direction from the
    first contact sample `detection` (None: zeros): the true contact lost
    (task_contact back to 0), the thresholded reading back to zero (under
    beta), and of those drops the ones before the contact was established
    (the reading's norm past ESTABLISHED beta)."""
    m = logs["task_force"].shape[1]
    if detection is None:
        return [0] * m, [0] * m, [0] * m
    losses = falling_edges(logs["task_contact"] > 0.5, detection)
    reading = logs["task_force_measured"][detection:] != 0.0
    drops = falling_edges(reading)
    strong = np.linalg.norm(np.nan_to_num(logs["measured_force"][detection:]), axis=1) > (
        ESTABLISHED * scenario.sensor.threshold)
    established = int(np.argmax(strong)) if strong.any() else len(strong)
    chatter = falling_edges(reading[:established + 1]) if established else [0] * m
    return losses, drops, chatter


def judge(scenario, logs, names, detection, losses, failure=None, chatter=None, truth=None):
    """(verdict, verdict_reason): how the run ended, one of VERDICTS, and a
    sentence with the numbers, in the task's frame (its direction `names`).
    `detection` is the index of the first contact sample (None: none),
    `losses` the true contact losses per direction after it, `chatter` the
    reading's drops before the contact was established (ESTABLISHED,
    noted), `failure` (verdict, message) when the run could not go on. A
    settled run's reading along the loop's directions (task_force_measured:
    the estimated normal on a plane) averages within FORCE_BAND of F_d over
    the last SETTLE_WINDOW and every sample stays within the band plus
    NOISE_SIGMAS of the sensor's noise, and on a raster it is the held
    press (task_holding); a raster without an estimate while it scanned
    is "no_map". A run whose true task force peaked
    above F_d by more than verdict.max_overshoot is "overshoot" whatever its
    end (overshoot_reason: `truth`, the task's truth, gives the impact
    bound's k)."""
    chatter = chatter or [0] * len(losses)
    if failure is not None:
        return failure
    tripped, when, limit, value = logs["protective_stop"]
    if tripped > 0.5:
        name = LIMITS[int(limit) - 1]
        what, unit = LIMIT_WORDS[name]
        return "protective_stop", (
            f"{what} reached {value:.4g} {unit} at t = {when:.4g} s, past "
            f"safety.{name} = {getattr(scenario.safety, name):g} {unit}; the command was "
            "taken away and the run ended")
    t = logs["time"]
    if detection is None:
        return "no_contact", (
            f"the sensor never read a force above beta = {scenario.sensor.threshold:g} N "
            f"in {t[-1]:.4g} s" + guard_note(scenario, logs, names))
    if any(losses):
        return "bounced", "the true contact was lost after the first contact (" + ", ".join(
            f"{n} times along {a}" for n, a in zip(losses, names) if n) + ")"
    chatter_note = "" if not any(chatter) else (
        f" (at first touch the reading fell back under beta {sum(chatter)} times before it "
        f"exceeded {ESTABLISHED:g} beta)")
    over = overshoot_reason(scenario, logs, names, detection, truth)
    if over is not None:
        return "overshoot", over
    if t[-1] - t[detection] < SETTLE_WINDOW:
        return "not_settled", (
            f"contact began at t = {t[detection]:.4g} s, less than {SETTLE_WINDOW:g} s "
            f"before the end at {t[-1]:.4g} s: too late to judge the force"
            + guard_note(scenario, logs, names, detection))
    holding = logs.get("task_holding")
    progress = logs.get("path_progress")
    if holding is not None and progress is not None:
        scanned = progress[:, 0] > 0.0
        if scanned.any() and not np.any(logs["task_has_estimate"][scanned, 0] > 0.5):
            e = scenario.estimator
            return "no_map", (
                "the estimator published no estimate of k while the raster was scanned: "
                "no stiffness map (its first fit waits for k's standard error to reach "
                f"estimator.max_stiffness_error = {e.max_stiffness_error:g} of k at "
                f"estimator.force_noise_std = {e.force_noise_std:g} N)")
    if holding is not None and not np.all(holding[t >= t[-1] - SETTLE_WINDOW] > 0.5):
        held = t[holding[:, 0] > 0.5]
        when = (f"began at t = {held[0]:.4g} s, less than {SETTLE_WINDOW:g} s before the "
                f"end at {t[-1]:.4g} s" if held.size else
                f"had not begun by the end at {t[-1]:.4g} s")
        return "not_settled", (
            f"the raster's held press {when}: too late to judge a settled force "
            f"(simulation_duration >= {raster_duration(scenario):.4g} s holds it for "
            "task.hold_time)")
    # Judged on the measured force, as a robot would judge it: the loop
    # regulates what its sensor reads, and no controller can remove the
    # sensor's own bias (the true force's offset is reported beside it).
    last = t >= t[-1] - SETTLE_WINDOW
    fd = desired_force(scenario, names)
    band = np.maximum(FORCE_BAND * np.abs(fd), FORCE_FLOOR)
    sc = scenario.sensor
    allowance = band + NOISE_SIGMAS * noise_along(sc.noise_std, names) + sc.quantum / 2
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a direction of NaN readings only
        measured = logs["task_force_measured"][last]
        mean_error = np.abs(np.nanmean(measured, axis=0) - fd)
        sample_error = np.nanmax(np.abs(measured - fd), axis=0)
    true_error = np.abs(logs["task_force"][last].mean(axis=0) - fd)

    def pct(error, i):
        return f"{100 * error[i] / max(abs(fd[i]), FORCE_FLOOR):.3g} %"
    worst_true = int(np.argmax(true_error / band))
    true_note = (f"the true force averaged {true_error[worst_true]:.3g} N "
                 f"({pct(true_error, worst_true)}) off F_d along {names[worst_true]}"
                 + frame_note(logs))
    bad_mean = [i for i in range(len(names)) if not mean_error[i] <= band[i]]
    bad_sample = [i for i in range(len(names)) if not sample_error[i] <= allowance[i]]
    if bad_mean:
        i = bad_mean[0]
        return "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s the measured F_{names[i]}{_estimated(names)} "
            f"averaged {mean_error[i]:.3g} N ({pct(mean_error, i)}) off F_d = {fd[i]:g} N, outside "
            f"the {100 * FORCE_BAND:g} % band; {true_note}")
    if bad_sample:
        i = bad_sample[0]
        return "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s a measured F_{names[i]}{_estimated(names)} "
            f"sample was {sample_error[i]:.3g} N off F_d = {fd[i]:g} N, beyond the "
            f"{100 * FORCE_BAND:g} % band plus the sensor's noise ({allowance[i]:.3g} N); "
            f"{true_note}")
    worst = int(np.argmax(mean_error / band))
    where = ("along the estimated normal" if list(names) == ["n"] else "on every axis")
    return "settled", (
        f"over the last {SETTLE_WINDOW:g} s the measured force {where} averaged within "
        f"{100 * FORCE_BAND:g} % of F_d (worst {names[worst]}: "
        f"{mean_error[worst]:.3g} N, {pct(mean_error, worst)}) and stayed within the band "
        f"plus the sensor's noise, no contact loss{chatter_note}; {true_note}")


def judged_for_overshoot(logs, detection) -> np.ndarray:
    """The sample indices whose true task force the overshoot verdict
    judges: from the first contact on, where the task's
    task_overshoot_judged holds (a raster's first and held presses), if it
    logs one."""
    index = np.arange(detection if detection is not None else len(logs["time"]),
                      len(logs["time"]))
    judged = logs.get("task_overshoot_judged")
    return index if judged is None else index[judged[index, 0] > 0.5]


def overshoots(logs, fd, detection) -> list[float]:
    """Per task direction, the true task force's largest peak above F_d
    from the first contact on (judged_for_overshoot), a fraction of F_d (0
    where F_d is 0)."""
    f = logs["task_force"]
    judged = judged_for_overshoot(logs, detection)
    out = []
    for i in range(f.shape[1]):
        after = f[judged, i] if detection is not None and judged.size else np.zeros(1)
        with np.errstate(over="ignore"):  # a diverged run's overshoot is inf (null in JSON)
            out.append(float(max(0.0, after.max() - fd[i]) / abs(fd[i])) if fd[i] else 0.0)
    return out


def contact_speed(logs, detection) -> np.ndarray:
    """The task position's rate (m/s) over the logged step before the last
    sample that read no contact, per direction: the speed at which the
    surface was met (from the first reading on the force branch moves
    the probe)."""
    p, t = logs["task_position"], logs["time"]
    if detection is None or detection < 2:
        return np.zeros(p.shape[1])
    i = detection - 1
    return (p[i] - p[i - 1]) / (t[i] - t[i - 1])


def impact_bound(scenario, k, speed) -> float:
    """beta + k v (T + latency): the largest force at the first sample
    that reads contact (systems/gain_schedule.py impact_force_bound), T the
    slower of the sensor's and the loop's periods."""
    period, _, latency, _ = schedule_model(scenario)
    return gs.impact_force_bound(scenario.sensor.threshold, k, speed,
                                 max(period, scenario.sensor.period), latency * period)


def overshoot_reason(scenario, logs, names, detection, truth=None) -> str | None:
    """The overshoot verdict's sentence, or None when every direction's
    peak is within verdict.max_overshoot: the peak, the impact bound at
    the contact speed and the remedy (the guarded approach where the bound
    alone passes the accepted peak, else the estimate schedule)."""
    fd = desired_force(scenario, names)
    over = overshoots(logs, fd, detection)
    accepted = scenario.verdict.max_overshoot
    bad = [i for i, x in enumerate(over) if not x <= accepted]
    if not bad:
        return None
    i = max(bad, key=lambda j: over[j] if math.isfinite(over[j]) else math.inf)
    judged = judged_for_overshoot(logs, detection)
    f = logs["task_force"][judged, i]
    peak_at = logs["time"][judged[int(np.argmax(f))]]
    k = (np.asarray(truth["k"], float)[i] if truth is not None
         else float(np.max(logs["task_stiffness"][:, i])))
    v = abs(float(contact_speed(logs, detection)[i]))
    bound = impact_bound(scenario, k, v)
    c = scenario.controller
    if bound > (1.0 + accepted) * fd[i]:
        remedy = ("the impact alone passes the accepted peak: approach slower"
                  + ("" if c.guarded_approach else
                     " (controller.guarded_approach: true limits the approach speed to "
                     f"{1e3 * guarded_approach_speeds(scenario)[2 if len(names) == 1 else i]:.3g}"
                     " mm/s)"))
    elif c.gain_schedule == "paper":
        remedy = ("the impact bound is within it, so the loop's gains overshoot: "
                  "controller.gain_schedule: estimate sets them from the estimate")
    else:
        remedy = "the impact bound is within it, so the loop's gains overshoot"
    return (f"the true force along {names[i]} peaked at {float(np.max(f)):.4g} N at t = "
            f"{peak_at:.4g} s, {100 * over[i]:.3g} % over F_d = {fd[i]:g} N, beyond the "
            f"accepted {100 * accepted:g} % (verdict.max_overshoot); the impact bound "
            f"beta + k v (T + latency) at the contact speed {1e3 * v:.3g} mm/s is "
            f"{bound:.4g} N; {remedy}")


def guard_note(scenario, logs, names, detection=None) -> str:
    """What a run with the guarded approach adds to a no_contact or late
    not_settled reason: the speed the guard allowed, the distance travelled
    to the end (or to the contact) and, with verdict.max_surface_distance,
    the duration that distance needs at that speed."""
    c = scenario.controller
    if not c.guarded_approach:
        return ""
    speed = guarded_speed(scenario)
    p, t = logs["task_position"], logs["time"]
    end = len(t) - 1 if detection is None else detection
    travelled = float(np.linalg.norm(p[end] - p[0]))
    note = (f"; the guarded approach allowed {1e3 * speed:.3g} mm/s and the tool travelled "
            f"{1e3 * travelled:.3g} mm in {t[end] - t[0]:.3g} s")
    needed = approach_duration(scenario)
    if needed is not None:
        note += (f"; to cover verdict.max_surface_distance = "
                 f"{1e3 * scenario.verdict.max_surface_distance:g} mm and judge the force it "
                 f"needs simulation_duration >= {needed:.3g} s")
    else:
        note += ("; set verdict.max_surface_distance to be told the duration it needs")
    return note


def guard_line(scenario, name) -> str:
    """What a run with the guarded approach says when it starts: the speed
    the guard allows, and with verdict.max_surface_distance the duration the
    farthest surface needs."""
    line = f"{name}: the guarded approach moves at {1e3 * guarded_speed(scenario):.3g} mm/s"
    needed = approach_duration(scenario)
    if needed is not None:
        line += (f"; the farthest surface (verdict.max_surface_distance) needs "
                 f"simulation_duration >= {needed:.3g} s"
                 + (f", more than this run's {scenario.simulation_duration:g} s"
                    if needed > scenario.simulation_duration else ""))
    return line


def start_lines(scenario, name) -> list[str]:
    """What a run says when it starts: guard_line with the guarded
    approach, raster_line on a raster."""
    lines = [guard_line(scenario, name)] if scenario.controller.guarded_approach else []
    raster = raster_line(scenario, name)
    return lines + ([raster] if raster is not None else [])


def raster_line(scenario, name) -> str | None:
    """What a `!RasterScan` run on a plane says when it starts: how long its
    approach, raster and held press take against the run's duration (None
    for other tasks)."""
    t = scenario.task
    if not isinstance(t, RasterScan):
        return None
    needed = raster_duration(scenario)
    line = (f"{name}: the raster ({t.lines} lines of {1e3 * t.slide_distance:.4g} mm, "
            f"{1e3 * t.line_spacing:.3g} mm apart, at {1e3 * t.slide_speed:.3g} mm/s) and its "
            f"held press need simulation_duration >= {needed:.4g} s")
    if needed > scenario.simulation_duration:
        line += (f", more than this run's {scenario.simulation_duration:g} s: it ends before "
                 "the held press does")
    return line


def guarded_speed(scenario) -> float:
    """The approach speed the guarded approach allows (m/s): the UR10's
    approach speed, or on the point mass the slowest axis's limit among
    those that press."""
    if not isinstance(scenario.station, PointMass):
        return approach_speed(scenario)
    speeds = [v for v, f in zip(guarded_approach_speeds(scenario),
                                scenario.controller.desired_force) if f > 0]
    return min(speeds) if speeds else math.inf


def approach_duration(scenario) -> float | None:
    """With verdict.max_surface_distance stated, the simulated time a run
    needs to reach the farthest surface at its approach speed (guarded or
    not) and hold the force for the verdict's last SETTLE_WINDOW plus one
    more second to settle; None where the distance is not stated or the
    approach's speed is not one number (a point mass trajectory without the
    guard)."""
    distance = scenario.verdict.max_surface_distance
    if not distance > 0:
        return None
    if scenario.controller.guarded_approach:
        speed = guarded_speed(scenario)
    elif isinstance(scenario.station, PointMass):
        return None
    else:
        speed = approach_speed(scenario)
    return distance / speed + SETTLE_WINDOW + 1.0


def _estimated(names) -> str:
    """How a reason names the measured force along a plane's normal."""
    return " (along the estimated normal)" if list(names) == ["n"] else ""


def desired_force(scenario, names) -> np.ndarray:
    """F_d along the task's directions: per axis the controller's, along a
    plane's normal its norm."""
    fd = np.asarray(scenario.controller.desired_force, float)
    if list(names) == ["n"]:
        return np.array([float(np.linalg.norm(fd))])
    return fd[[AXES.index(a) for a in names]]


def noise_along(noise_std, names) -> np.ndarray:
    """The sensor's noise standard deviation along the task's directions
    (along a normal of unknown direction, its norm: the most it can be)."""
    noise = np.asarray(noise_std, float)
    if list(names) == ["n"]:
        return np.array([float(np.linalg.norm(noise))])
    return noise[[AXES.index(a) for a in names]]


def frame_note(logs) -> str:
    """What a plane task's verdict adds: the final normal's error."""
    if "normal_error_deg" not in logs:
        return ""
    return (f"; the normal {logs['normal_error_deg'][-1, 0]:.3g} deg from the truth (standard "
            f"error {math.degrees(logs['surface_normal_std'][-1, 0]):.3g} deg)")


def _nanmean(values) -> list:
    """The columns' means over their finite samples (NaN where none is)."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanmean(values, axis=0).tolist()


def _first_time_after_which(time, ok):
    """The first time from which `ok` holds to the end; None if it fails last."""
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(time[0] if len(bad) == 0 else time[min(bad[-1] + 1, len(time) - 1)])


def summarize(scenario, name: str, logs: dict, wall_time_s: float, axes=AXES,
              truth: dict | None = None, failure: tuple[str, str] | None = None,
              source: str | None = None, scenario_text: str | None = None) -> dict:
    """The summary.json dictionary of a run (schema in the README), along
    the task's directions `axes` (their names: "x", "y", "z", or "n" along a
    plane's normal, diagrams.loop.ClosedLoop.directions; per axis also their
    indices, ClosedLoop.axes) with the truth along them
    (`truth`, ClosedLoop.truth; default: the scenario's environment
    section). `failure`: (verdict, message) of a run that could not go on
    (see `judge`). `source` (the scenario's name or file as given, default
    `name`) and `scenario_text` (the overrides, or None) say where the
    scenario came from."""
    names = [AXES[a] if isinstance(a, int) else a for a in axes]
    if truth is None:
        env = scenario.environment
        truth = {"k": env.stiffness, "b": env.damping, "p_e": env.surface_position}
    t = logs["time"]
    k_true = np.asarray(truth["k"], float)
    b_true = np.asarray(truth["b"], float)
    pe_true = np.asarray(truth["p_e"], float)
    fd = desired_force(scenario, names)
    p = logs["task_position"]
    f_true = logs["task_force"]
    det = first_contact(logs)
    k, b, pe = (logs[key] for key in ("task_stiffness", "task_damping",
                                      "task_surface_position"))
    has = logs["task_has_estimate"] > 0.5
    conv, settle = [], []
    overshoot = overshoots(logs, fd, det)
    for i in range(len(names)):
        ok = (has[:, i] & (np.abs(k[:, i] - k_true[i]) <= K_TOLERANCE * k_true[i])
              & (np.abs(b[:, i] - b_true[i]) <= max(B_TOLERANCE * b_true[i], B_FLOOR))
              & (np.abs(pe[:, i] - pe_true[i]) <= PE_TOLERANCE))
        conv.append(_first_time_after_which(t, ok))
        band = np.abs(f_true[:, i] - fd[i]) <= FORCE_BAND * abs(fd[i])
        settle.append(_first_time_after_which(t, band) if det is not None else None)
    losses, drops, chatter = contact_counts(scenario, logs, det)
    verdict, reason = judge(scenario, logs, names, det, losses, failure, chatter, truth)
    tripped, when, limit, value = logs["protective_stop"]
    stop = None
    if tripped > 0.5:
        stop = {"limit": LIMITS[int(limit) - 1], "value": float(value),
                "time_s": float(when)}
    sim_time = max(float(t[-1]), stop["time_s"]) if stop else float(
        scenario.simulation_duration)
    final = {key: logs[f"task_{key}"][-1].tolist() for key in
             ("stiffness", "damping", "surface_position", "virtual_desired_position",
              "stiffness_std", "damping_std", "surface_position_std")}
    last = t >= t[-1] - SETTLE_WINDOW
    summary = {
        "scenario": name,
        "scenario_source": name if source is None else source,
        "scenario_text": scenario_text,
        "verdict": verdict,
        "verdict_reason": reason,
        "protective_stop": stop,
        "axes": names,
        "estimator": NAMES[type(scenario.estimator)][0],
        "estimator_mode": NAMES[type(scenario.estimator)][1],
        "sim_time_s": sim_time,
        "wall_time_s": wall_time_s,
        "realtime_factor": sim_time / wall_time_s if wall_time_s > 0 else None,
        "detection_time_s": [float(t[det]) if det is not None else None] * len(names),
        "detection_position": p[det].tolist() if det is not None else [None] * len(names),
        "estimate": {"k": final["stiffness"], "b": final["damping"],
                     "p_e": final["surface_position"],
                     "p_fd": final["virtual_desired_position"],
                     "has_estimate": has[-1].tolist(), "k_std": final["stiffness_std"],
                     "b_std": final["damping_std"], "p_e_std": final["surface_position_std"]},
        "truth": {"k": k_true.tolist(), "b": b_true.tolist(), "p_e": pe_true.tolist(),
                  "p_fd": (pe_true + fd / k_true).tolist(),
                  **{key: value for key, value in truth.items()
                     if key not in ("k", "b", "p_e")}},
        "convergence_time_s": conv,
        "force_desired": fd.tolist(),
        "force_final": f_true[-1].tolist(),
        "force_final_mean": f_true[last].mean(axis=0).tolist(),
        "force_measured_mean": _nanmean(logs["task_force_measured"][last]),
        "force_overshoot": overshoot,
        "force_settling_time_s": settle,
        "contact_losses": losses,
        "reading_drops": drops,
        "max_stiffness_estimate": k[has.any(axis=1)].max(axis=0).tolist()
        if has.any() else k_true.tolist(),
        "tolerances": {"k_relative": K_TOLERANCE, "b_relative": B_TOLERANCE,
                       "b_absolute_floor": B_FLOOR, "p_e_m": PE_TOLERANCE,
                       "force_band_relative": FORCE_BAND,
                       "max_overshoot": scenario.verdict.max_overshoot},
    }
    if names == ["n"]:
        summary["estimate"]["normal"] = logs["estimated_normal"][-1].tolist()
        summary["estimate"]["normal_std"] = float(logs["surface_normal_std"][-1, 0])
        summary["truth"]["normal"] = logs["true_normal"][-1].tolist()
        summary["station_frame"] = {
            "force_final": logs["true_force"][-1].tolist(),
            "detection_position": logs["state"][det, :3].tolist() if det is not None
            else [None] * 3,
            "surface_position": logs["surface_position"][-1].tolist()}
    return summary


def plane_measures(task, logs, truth) -> dict:
    """A plane task's measures from a run's frame signals: the surface's
    tilt, the final normal's angle to the truth (deg) and its standard error
    (deg), k's and b's relative errors; from the first contact: the contact time,
    the true normal force's largest relative deviation from F_d over the
    slide (from SLIDE_SETTLE after it starts to its end) and its mean, the
    contact losses along the normal, the distance slid (the slide's
    progress at the end), when the geometric normal was accepted after the
    contact; where the true normal turns (a curved surface) the angle it
    turned through over the slide and the estimate's worst and mean error
    over it."""
    n = logs["true_normal"]
    error = logs["normal_error_deg"][:, 0]
    out = {"tilt_deg": float(math.degrees(math.acos(min(1.0, n[-1][2])))),
           "normal_error_deg": float(error[-1]),
           "normal_std_deg": float(math.degrees(logs["surface_normal_std"][-1, 0])),
           "k_error": float(logs["task_stiffness"][-1, 0] / truth["k"][0] - 1.0),
           "b_error": float(logs["task_damping"][-1, 0] / truth["b"][0] - 1.0)
           if truth["b"][0] > 0 else math.nan}
    det = first_contact(logs)
    if det is None:
        return {**out, "contact": False}
    time, fn = logs["time"], logs["task_force"][:, 0]
    fd = float(np.linalg.norm(task.scenario.controller.desired_force))
    t_c = time[det]
    start, end = task.slide_window(t_c)
    sliding = (time >= start + SLIDE_SETTLE) & (time <= end)
    whole = (time >= start) & (time <= end)
    accepted = np.flatnonzero(logs["has_surface_normal"][:, 0] > 0.5)
    after = time >= t_c + 0.05
    out.update({
        "contact": True, "contact_time_s": float(t_c),
        "slide_force_max_error": float(np.max(np.abs(fn[sliding] / fd - 1.0)))
        if sliding.any() else math.nan,
        "slide_force_max_error_from_start": float(np.max(np.abs(fn[whole] / fd - 1.0)))
        if whole.any() else math.nan,
        "slide_force_mean": float(np.mean(fn[sliding])) if sliding.any() else math.nan,
        "contact_losses": int(np.sum(np.diff((fn[after] > 0).astype(int)) < 0)),
        "normal_accepted_after_s": float(time[accepted[0]] - t_c)
        if accepted.size else math.nan,
        "slid_m": float(logs["slide_progress"][-1, 0]),
        "slide_time_s": None if start > time[-1] else [float(start),
                                                       float(min(end, time[-1]))]})
    if np.ptp(n, axis=0).max() > 0:  # the true normal turns: a curved surface
        p = logs["state"][:, :3]
        out.update({
            "slid_m": float(np.linalg.norm(p[-1] - p[det])),
            "normal_turn_deg": float(angle_deg(n[whole][0], n[whole][-1])[0])
            if whole.any() else math.nan,
            "slide_normal_error_max_deg": float(np.max(error[whole])) if whole.any()
            else math.nan,
            "slide_normal_error_mean_deg": float(np.mean(error[whole])) if whole.any()
            else math.nan})
    return out


def _fmt(values, scale=1.0, digits=4):
    return "[" + ", ".join("-" if v is None else f"{scale * v:.{digits}g}" for v in values) + "]"


def report_lines(summary: dict, name: str, out_dir=None) -> list[str]:
    """What a run's command line prints of its summary before the verdict:
    the estimates beside the truth and the task force, in the task's frame."""
    est, truth, axes = summary["estimate"], summary["truth"], ", ".join(summary["axes"])
    along = " along the true normal n" if summary["axes"] == ["n"] else ""
    timing = summary.get("timing", {})
    times = (f"; results written in {timing['write_s']:.2f} s, the process took "
             f"{timing['process_s']:.2f} s" if timing.get("write_s") else
             f"; the process took {timing['process_s']:.2f} s" if timing else "")
    lines = [
        f"{name}: {summary['sim_time_s']:.2f} s simulated in {summary['wall_time_s']:.2f} s "
        f"({summary['realtime_factor']:.1f}x real time){times}",
        f"  estimator {summary['estimator']} ({summary['estimator_mode']})",
        f"  detection at t = {_fmt(summary['detection_time_s'][:1])} s, "
        f"p = {_fmt(summary['detection_position'], 1e3)} mm (along {axes}; "
        + ("the depth along the true normal, into the surface)" if axes == "n"
           else "the station's frame)"),
        f"  k   = {_fmt(est['k'])} N/m      (true {_fmt(truth['k'])})",
        f"  b   = {_fmt(est['b'])} N s/m    (true {_fmt(truth['b'])})",
        f"  p_e = {_fmt(est['p_e'], 1e3)} mm   (true {_fmt(truth['p_e'], 1e3)})",
        f"  p_fd= {_fmt(est['p_fd'], 1e3)} mm   (true {_fmt(truth['p_fd'], 1e3)})",
        f"  converged at t = {_fmt(summary['convergence_time_s'])} s; final task force"
        f"{along} {_fmt(summary['force_final_mean'])} N (the last second's mean; desired "
        f"{_fmt(summary['force_desired'])}), overshoot "
        f"{_fmt(summary['force_overshoot'], 100, 3)} %",
        f"  contact losses {summary['contact_losses']}, reading drops under beta "
        f"{summary['reading_drops']}"]
    plane = summary.get("tilted_plane")
    if plane and plane.get("contact"):
        lines.append(
            f"  normal {plane['normal_error_deg']:.3g} deg from the truth (standard error "
            f"{plane['normal_std_deg']:.3g} deg), slid {1e3 * plane['slid_m']:.1f} mm; the "
            f"station frame's final force {_fmt(summary['station_frame']['force_final'])} N")
    if out_dir:
        lines.append(f"  results: {os.path.join(out_dir, 'summary.json')}, scenario.yaml, "
                     "log.npz, " + ", ".join(summary["figures"] + [summary.get("replay")]
                                             * ("replay" in summary)))
    return lines


# The stiffness map's measures (stiffness_map_measures): k is judged more
# than a contact patch's radius from the patch's outline (the point mass's,
# m; a field's own contact_radius where it has one, the UR10 face's
# half-width), the force more than BOUNDARY_FORCE_BAND from it (a point contact meets
# a step in k as a step in force), both by the probe and by the estimate's
# position; k within MAP_K_TOLERANCE of the local truth, the truth within
# MAP_STD_SIGMAS standard errors.
CONTACT_RADIUS = 2e-3
BOUNDARY_FORCE_BAND = 5e-3
MAP_K_TOLERANCE = 0.10
MAP_STD_SIGMAS = 3.0
# The force along the lines is judged within this fraction of F_d beyond
# the commanded modulation's band, more than TURN_MARGIN from the lines' ends
# (the turns between lines).
MAP_FORCE_TOLERANCE = 0.05
TURN_MARGIN = 2e-3


def two_levels(k) -> tuple[float, float]:
    """The two levels of a map's k values (1-D): two-means clustering from
    the extremes, (the lower cluster's mean, the upper's)."""
    k = np.asarray(k, float)
    lo, hi = float(np.min(k)), float(np.max(k))
    for _ in range(50):
        split = 0.5 * (lo + hi)
        lower, upper = k[k <= split], k[k > split]
        if not (lower.size and upper.size):
            break
        new = float(lower.mean()), float(upper.mean())
        if new == (lo, hi):
            break
        lo, hi = new
    return lo, hi


def crossings(a, values, level) -> list[tuple[float, int]]:
    """Where `values` (along the line coordinate `a`, in the order sampled)
    crosses `level`, linearly interpolated: [(a, +1 rising or -1 falling)]."""
    above = np.asarray(values) > level
    out = []
    for i in np.flatnonzero(above[1:] != above[:-1]):
        v0, v1 = values[i] - level, values[i + 1] - level
        w = v0 / (v0 - v1) if v0 != v1 else 0.5
        out.append((float(a[i] + w * (a[i + 1] - a[i])), 1 if above[i + 1] else -1))
    return out


def raster_legs(path, progress) -> tuple[np.ndarray, np.ndarray]:
    """The raster's leg at each sample from the distance s along its path
    (waypoints, the reference's; `progress` its path_progress): the
    leg's index (lines are the even legs, the steps between them the odd
    ones), -1 before the raster and at or after its end; and the distance
    along the leg (m)."""
    path = np.asarray(path, float)
    starts = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    s = np.asarray(progress, float)
    leg = np.searchsorted(starts, s, side="right") - 1
    inside = (s > 0.0) & (s < starts[-1])
    return np.where(inside, leg, -1), np.where(inside, s - starts[np.clip(leg, 0, None)], 0.0)


def map_samples(path, logs) -> np.ndarray:
    """Which logged samples a raster's map is made of: those on its lines
    (raster_legs' even legs) with an estimate."""
    leg, _ = raster_legs(path, logs["path_progress"][:, 0])
    return (leg >= 0) & (leg % 2 == 0) & (logs["task_has_estimate"][:, 0] > 0.5)


def map_colour_range(k) -> list[float]:
    """The k range (N/m) a map's colours span: the map samples' two levels
    (two_levels of their estimates `k`: the base's and the patch's; the
    estimates a restart publishes on its way do not stretch it), widened to
    at least 1 % about their middle."""
    lo, hi = two_levels(k)
    middle, half = 0.5 * (lo + hi), max(0.5 * (hi - lo), 0.005 * abs(lo + hi) / 2.0)
    return [middle - half, middle + half]


def stiffness_map_measures(task, station, logs) -> dict:
    """A raster's stiffness map against the truth (a `!PatchedPlane`'s
    field, systems/stiffness_field.py), in the plane's coordinates (m), from
    the samples on the raster's lines with an estimate. Each estimate is
    placed at the estimate's position (the weighted mean contact position
    its fit holds, the estimator's estimate_position; estimate_position_2d).

    The located patch: the estimated map's two levels (two_levels: base
    and patch), the level halfway between them, and along each line its
    crossings; the true boundary along the same line where the truth under
    the probe crosses halfway between the base's and the patch's true k.
    Each true crossing is paired with the nearest estimated crossing of the
    same sense; patch_boundary_error_max_m is the largest distance (None
    when a true crossing has no estimated one). The located patch is the
    lines' intervals above the level, each a strip one line_spacing wide:
    its area and its centre (patch_centre_error_m against the truth's);
    across the lines its edges are known to half a spacing.

    colour_range_n_m: the k range the replay's path colours span
    (map_colour_range of the line samples' estimates).

    k_within_tolerance: the fraction of the line samples, probe and estimate
    both more than CONTACT_RADIUS from the patch's outline, whose k is
    within MAP_K_TOLERANCE of the truth at the estimate's position;
    std_coverage: the fraction whose truth is within MAP_STD_SIGMAS standard
    errors. The force: the true normal force over the line samples more
    than BOUNDARY_FORCE_BAND from the outline and TURN_MARGIN from the
    lines' ends, its mean against F_d and its
    extremes against the commanded band F_d +- force_amplitude widened by
    MAP_FORCE_TOLERANCE F_d, and outside_band_within_m: the largest distance
    from the outline of a line sample (away from the turns) whose force
    leaves that band."""
    field = station.stiffness_field
    cfg, scenario = task.config, task.scenario
    fd = float(np.linalg.norm(scenario.controller.desired_force))
    leg, into = raster_legs(cfg.path, logs["path_progress"][:, 0])
    on_line = map_samples(cfg.path, logs)
    probe = logs["surface_position_2d"]
    where = logs["estimate_position_2d"]
    k = logs["task_stiffness"][:, 0]
    k_std = logs["task_stiffness_std"][:, 0]
    k_true_probe = logs["stiffness_truth"][:, 0]
    k_true_where = field.at(where.T)[0] * np.ones(len(k))
    truth = field.truth_fields() if hasattr(field, "truth_fields") else {
        "stiffness": field.stiffness, "damping": field.damping,
        "patch_centre": list(field.patch_centre), "patch_size": list(field.patch_size),
        "patch_ratio": field.patch_ratio, "patch_damping_ratio": field.patch_damping_ratio,
        "bump_centre": list(field.bump_centre), "bump_width": field.bump_width,
        "bump_ratio": field.bump_ratio}
    out = {"truth": truth,
           "path": [list(map(float, point)) for point in cfg.path],
           "line_samples": int(np.count_nonzero(on_line)),
           "line_spacing_m": float(np.linalg.norm(np.subtract(cfg.path[2], cfg.path[1])))
           if len(cfg.path) > 2 else 0.0}
    if not on_line.any():
        return out
    # The speed in the plane (the probe's plane coordinates' rate).
    speed = np.linalg.norm(np.gradient(probe, logs["time"], axis=0), axis=1)[on_line]
    radius = getattr(field, "contact_radius", CONTACT_RADIUS)
    away = ((field.boundary_distance(probe) > radius)
            & (field.boundary_distance(where) > radius) & on_line)
    with np.errstate(divide="ignore", invalid="ignore"):  # (judged only away from the outline)
        error = np.abs(k - k_true_where) / k_true_where
    out.update({
        "scan_speed_m_s": float(np.median(speed)),
        "k_judged_samples": int(np.count_nonzero(away)),
        "k_within_tolerance": float(np.mean(error[away] <= MAP_K_TOLERANCE))
        if away.any() else None,
        "k_error_median": float(np.median(error[away])) if away.any() else None,
        "std_coverage": float(np.mean(np.abs(k - k_true_where)[away]
                                      <= MAP_STD_SIGMAS * k_std[away])) if away.any() else None,
        "k_tolerance": MAP_K_TOLERANCE, "contact_radius_m": radius,
        "colour_range_n_m": map_colour_range(k[on_line])})
    # The force along the lines, away from the outline.
    clear = (on_line & (field.boundary_distance(probe) > BOUNDARY_FORCE_BAND)
             & (into > TURN_MARGIN) & (into < cfg.slide_distance - TURN_MARGIN))
    amplitude = cfg.force_amplitude
    band = [fd - amplitude - MAP_FORCE_TOLERANCE * fd, fd + amplitude + MAP_FORCE_TOLERANCE * fd]
    if clear.any():
        fn = logs["task_force"][clear, 0]
        out["force"] = {"mean_n": float(fn.mean()), "mean_error": float(fn.mean() / fd - 1.0),
                        "extremes_n": [float(fn.min()), float(fn.max())], "band_n": band,
                        "within_band": bool(fn.min() >= band[0] and fn.max() <= band[1]),
                        "desired_n": fd, "amplitude_n": amplitude}
        # How far from the outline the force leaves the band (a face meets
        # a step in k over its width): the largest such distance.
        along = on_line & (into > TURN_MARGIN) & (into < cfg.slide_distance - TURN_MARGIN)
        fn_all = logs["task_force"][:, 0]
        outside = along & ((fn_all < band[0]) | (fn_all > band[1]))
        out["force"]["outside_band_within_m"] = (
            float(field.boundary_distance(probe)[outside].max()) if outside.any() else 0.0)
    # Each line's start and direction (plane coordinates), from the probe's path.
    lines = []
    for j in np.unique(leg[on_line]):
        rows = np.flatnonzero(on_line & (leg == j))
        start, end = probe[rows[0]], probe[rows[-1]]
        lines.append({"line": int(j // 2), "start_m": start.tolist(),
                      "direction": ((end - start) / np.linalg.norm(end - start)).tolist()})
    out["lines"] = lines
    if not field.has_patch:
        return out
    # The located patch, line by line.
    k_base, k_patch = two_levels(k[on_line])
    level = 0.5 * (k_base + k_patch)
    true_level = 0.5 * field.stiffness * (1.0 + field.patch_ratio)
    errors, located, strips = [], True, []
    for line in lines:
        rows = np.flatnonzero(on_line & (leg == 2 * line["line"]))
        start, u = np.asarray(line["start_m"]), np.asarray(line["direction"])
        a_est, a_true = (where[rows] - start) @ u, (probe[rows] - start) @ u
        found = crossings(a_est, k[rows], level)
        truth = crossings(a_true, k_true_probe[rows], true_level)
        line.update({"true_crossings_m": [a for a, _ in truth],
                     "crossings_m": [a for a, _ in found], "errors_m": []})
        for a, sense in truth:
            same = [b for b, other in found if other == sense]
            if not same:
                located = False
                line["errors_m"].append(None)
                continue
            line["errors_m"].append(float(min(abs(b - a) for b in same)))
            errors.append(line["errors_m"][-1])
        inside = k[rows[0]] > level
        a_in = float(a_est[0]) if inside else None
        for b, sense in found + [(float(a_est[-1]), -1)]:
            if sense > 0 and not inside:
                a_in, inside = b, True
            elif sense < 0 and inside:
                strips.append((start + u * 0.5 * (a_in + b), abs(b - a_in)))
                inside = False
    spacing = out["line_spacing_m"]
    true_centre = np.asarray(field.patch_centre, float)
    out.update({"k_base": k_base, "k_patch": k_patch, "level": level,
                "k_ratio": k_patch / k_base, "true_level": true_level,
                "located": bool(located and errors),
                "patch_boundary_error_max_m": float(max(errors)) if located and errors
                else None,
                "true_area_m2": float(np.prod(field.patch_size)),
                "true_centre_m": true_centre.tolist()})
    if strips:
        centres = np.array([c for c, _ in strips])
        lengths = np.array([length for _, length in strips])
        centre = (centres * lengths[:, None]).sum(axis=0) / lengths.sum()
        out.update({"area_m2": float(lengths.sum() * spacing), "centre_m": centre.tolist(),
                    "patch_centre_error_m": float(np.linalg.norm(centre - true_centre)),
                    "strips": [[*c.tolist(), float(length)] for c, length in strips]})
    return out
