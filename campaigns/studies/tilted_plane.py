"""The tilted plane's study: the plane task over its tilt, in the estimated
frame and in the paper's axis-aligned one, on the point mass
(`point_mass_tilted_plane`), the UR10 on a tilted plate
(`ur10_tilted_plate`) and across a curved surface (`ur10_curved_surface`);
the paper's loop as it stands against the same plane. Functions that
scripts/tilted_plane_study.py (docs/tilted_plane.md) and the tests call."""

import dataclasses as dc
import math
import os
from pathlib import Path

import matplotlib
import numpy as np

from campaigns.provenance import page_header
from diagrams.loop import assemble
from diagrams.results import plane_measures
from diagrams.run import simulate
from diagrams.scenario import BfgsCumulative, Press, Trajectory, load_scenario, validate
from diagrams.schema import as_variant
from diagrams.stations import make_station
from diagrams.tasks import AxisTask, PlaneTask, first_contact

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCENARIO = "point_mass_tilted_plane"
UP = [0.0, 0.0, 1.0]
FIGURE = "tilted_plane.png"


# The noisy column's sensor: white noise per axis (N), stated to the estimator.
NOISE = 0.2


def run_task(scenario, assumed_normal=None, keep_logs=False) -> dict:
    """Simulate a point-mass tilted-plane scenario (validated) and return
    its plane measures (diagrams.results.plane_measures), with the frame
    the controller used: the estimate, or `assumed_normal` (PlaneTask),
    then also the paper's per-axis estimator's final stiffness ("axis_k")
    and the frame's angle to the truth ("frame_error_deg"); with keep_logs
    the run's logs and the task's truth too ("logs", "truth")."""
    validate(scenario)
    station = make_station(scenario)
    closed = assemble(scenario, station, PlaneTask(scenario, station,
                                                   assumed_normal=assumed_normal))
    _, logs, _ = simulate(scenario, closed=closed)
    measures = plane_measures(closed.task, logs, closed.truth)
    if keep_logs:
        measures["logs"], measures["truth"] = logs, closed.truth
    if assumed_normal is not None:
        n, frame = np.asarray(closed.truth["normal"]), np.asarray(assumed_normal, float)
        measures["frame_error_deg"] = float(math.degrees(math.acos(min(1.0, abs(
            frame @ n) / np.linalg.norm(frame)))))
        measures["axis_k"] = logs["axis_stiffness"][-1].tolist()
    else:
        measures["frame_error_deg"] = measures["normal_error_deg"]
    return measures


def run_ur10_task(scenario, keep_logs=False) -> dict:
    """Simulate a UR10 plane-task scenario (a `!PressAndSlide`; validated) and
    return its plane measures, with whether the protective stop tripped
    ("protective_stop"); with keep_logs also the run's logs ("logs") and the
    task's truth ("truth")."""
    validate(scenario)
    closed, logs, _ = simulate(scenario)
    measures = plane_measures(closed.task, logs, closed.truth)
    measures["protective_stop"] = bool(logs["protective_stop"][0] > 0.5)
    if keep_logs:
        measures["logs"], measures["truth"] = logs, closed.truth
    return measures


def run_paper_loop(scenario) -> dict:
    """The paper's loop as it stands (the per-axis task, diagrams/tasks.py
    AxisTask: the per-axis estimator, the hybrid controller switching all
    three axes to force control at contact, F_d = controller.desired_force
    per axis) against the scenario's tilted plane, mirrored into the paper's
    convention (the plane ahead along +z, RollPitchYaw(180 + roll, pitch,
    yaw): its normal is minus the scenario's; approached along +z at
    approach_speed from plant.initial_position mirrored). No slide: the
    paper's task is the press. Returns the true normal force's mean over the
    last second ("fn"), how far the contact point has moved in the plane
    since the first contact ("drift_m"), the final speed, and the
    estimator's final stiffness on z and whether it has an estimate there."""
    t, pm, speed = scenario.environment, scenario.station, scenario.task.approach_speed
    start = [pm.initial_position[0], pm.initial_position[1], -pm.initial_position[2]]
    polynomial = [[start[0]], [start[1]], [start[2], speed]]
    mirrored = dc.replace(
        scenario, environment=dc.replace(t, roll=180.0 + t.roll),
        station=dc.replace(pm, initial_position=start, initial_velocity=[0.0, 0.0, speed]),
        task=Press(approach=Trajectory(polynomial=polynomial)),
        estimator=as_variant(scenario.estimator, BfgsCumulative))
    station = make_station(mirrored)
    task = AxisTask(mirrored, station, polynomial=polynomial)
    _, logs, _ = simulate(mirrored, closed=assemble(mirrored, station, task))
    n = np.asarray(station.truth["normal"])
    time, p = logs["time"], logs["state"][:, :3]
    first = first_contact(logs)
    last = time >= time[-1] - 1.0
    moved = p[-1] - p[first] if first is not None else np.zeros(3)
    return {"fn": float(np.mean(-(logs["true_force"][last] @ n))),
            "drift_m": float(np.linalg.norm(moved - n * (n @ moved))),
            "speed": float(np.linalg.norm(logs["state"][-1, 3:])),
            "k_z": float(logs["stiffness"][-1, 2]), "has_z": bool(logs["has_estimate"][-1, 2])}


def rows(tilts):
    """One table row per tilt: the estimated frame noise-free and with
    sensor noise, then the axis-aligned frame downhill and uphill."""
    out = []
    noisy = (f"sensor: {{noise_std: [{NOISE!r}, {NOISE!r}, {NOISE!r}]}}, "
             f"estimator: {{force_noise_std: {NOISE!r}}}, ")
    for tilt in tilts:
        cells = [f"{tilt:g}"]
        for label, frame, direction, extra in (
                ("estimated", None, 1.0, ""), ("estimated, noisy", None, 1.0, noisy),
                ("world up, downhill", UP, 1.0, ""), ("world up, uphill", UP, -1.0, "")):
            s = load_scenario(SCENARIO, f"{{{extra}environment: {{pitch: {tilt!r}}}, task: "
                                        f"{{slide_direction: [{direction!r}, 0.0, 0.0]}}}}")
            m = run_task(s, assumed_normal=frame)
            text = (f"{m['slide_force_max_error']:.2%}, {m['slide_force_mean']:.3f} N, "
                    f"{m['contact_losses']}, {1e3 * m['slid_m']:.1f} mm")
            if frame is None:
                text = (f"{m['normal_error_deg']:.2g} deg (std {m['normal_std_deg']:.2g}, "
                        f"at {m['normal_accepted_after_s']:.3f} s), {m['k_error']:+.3%}, "
                        + text)
            else:
                text += f", k_z {m['axis_k'][2]:.4g} N/m"
            cells.append(text)
            print(f"tilt {tilt:g} {label}: {text}", flush=True)
        m = run_paper_loop(load_scenario(SCENARIO, f"{{environment: {{pitch: {tilt!r}}}}}"))
        text = (f"{m['fn']:.3f} N, drift {1e3 * m['drift_m']:.3g} mm, speed "
                f"{1e3 * m['speed']:.3g} mm/s, k_z {m['k_z']:.4g} N/m"
                + ("" if m["has_z"] else " (prior)"))
        cells.append(text)
        print(f"tilt {tilt:g} the paper's loop: {text}", flush=True)
        out.append(cells)
    return out


UR10_SCENARIO = "ur10_tilted_plate"
# The UR10's slide headings (deg): with the plate pitched, 0 is downhill
# (the normal leans toward +x), 180 uphill, 90 across the slope.
UR10_HEADINGS = (0.0, 180.0, 90.0)
# The UR10's tilts on the page (deg), and its figure.
UR10_TILTS = (0.0, 10.0, 20.0, 30.0)
UR10_FIGURE = "ur10_tilted_plate.png"


def ur10_rows(tilts, headings=UR10_HEADINGS):
    """One table row per (tilt, heading) of ur10_tilted_plate, the plate
    pitched by the tilt: the normal's error and standard error, k's error,
    the true normal force's worst deviation over the slide (from its start,
    and from 0.2 s after it as on the point mass), its mean, the contact
    losses, the distance slid, when the geometric normal was accepted."""
    out = []
    for tilt in tilts:
        for heading in headings:
            h = math.radians(heading)
            s = load_scenario(UR10_SCENARIO, f"{{environment: {{rpy_deg: [0.0, {tilt!r}, 0.0]}}, "
                                             f"task: {{slide_direction: [{math.cos(h)!r}, "
                                             f"{math.sin(h)!r}, 0.0]}}}}")
            m = run_ur10_task(s)
            if not m["contact"]:
                cells = [f"{tilt:g}", f"{heading:g}", "no contact"]
            else:
                cells = [f"{tilt:g}", f"{heading:g}", f"{m['normal_error_deg']:.2g} deg",
                         f"{m['normal_std_deg']:.2g} deg", f"{m['k_error']:+.2%}",
                         f"{m['slide_force_max_error_from_start']:.2%}",
                         f"{m['slide_force_max_error']:.2%}",
                         f"{m['slide_force_mean']:.2f} N", f"{m['contact_losses']}",
                         f"{1e3 * m['slid_m']:.1f} mm",
                         f"{m['normal_accepted_after_s']:.2f} s",
                         "yes" if m["protective_stop"] else "no"]
            print(" | ".join(cells), flush=True)
            out.append(cells)
    return out


UR10_HEADER = ("| tilt [deg] | heading [deg] | normal error | its std | k error | slide force "
               "worst (from the start) | worst (from +0.2 s) | mean | losses | slid | normal "
               "accepted after contact | stop |\n|---|---|---|---|---|---|---|---|---|---|---|"
               "---|")


CURVED_SCENARIO = "ur10_curved_surface"
# The estimator's forgetting times on the curved surface's table (s; 0: none).
CURVED_FORGETTING = (0.2, 0.1, 0.5, 0.0)
CURVED_FIGURE = "ur10_curved_surface.png"
CURVED_HEADER = ("| forgetting time [s] | normal turned over the slide | normal error over the "
                 "slide: worst, mean | at the end (its std) | normal accepted after contact | "
                 "slide force worst (from the start) | worst (from +0.2 s) | mean | losses | "
                 "slid (chord) | k at the end (truth's secant, tangent) | stop |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|")


def curved_rows(forgetting=CURVED_FORGETTING):
    """One table row per forgetting time of ur10_curved_surface: the angle
    the true normal turned through over the slide, the estimated normal's
    error against the true one under the probe over the slide and at the
    end, the true normal force's worst deviation over the slide (from its
    start and from 0.2 s after it), its mean, the contact losses, the
    distance slid, k at the end and whether the protective stop tripped."""
    out = []
    for tau in forgetting:
        s = load_scenario(CURVED_SCENARIO, f"{{estimator: {{forgetting_time: {tau!r}}}}}")
        m = run_ur10_task(s, keep_logs=True)
        law = m["truth"]["law"]
        if not m["contact"]:
            cells = [f"{tau:g}", "no contact"]
        else:
            k = m["logs"]["stiffness"][-1, 0]
            cells = [f"{tau:g}", f"{m['normal_turn_deg']:.3g} deg",
                     f"{m['slide_normal_error_max_deg']:.2g}, "
                     f"{m['slide_normal_error_mean_deg']:.2g} deg",
                     f"{m['normal_error_deg']:.2g} deg ({m['normal_std_deg']:.2g})",
                     f"{m['normal_accepted_after_s']:.2f} s",
                     f"{m['slide_force_max_error_from_start']:.2%}",
                     f"{m['slide_force_max_error']:.2%}", f"{m['slide_force_mean']:.2f} N",
                     f"{m['contact_losses']}", f"{1e3 * m['slid_m']:.1f} mm",
                     f"{k:.4g} N/m ({m['truth']['k'][0]:.4g}, {law['tangent']:.4g})",
                     "yes" if m["protective_stop"] else "no"]
        print(" | ".join(cells), flush=True)
        out.append(cells)
    return out


def _plot_case(top, bottom, t, error, std, normal_force, tangential, fd, slide, title,
               band=None, floor=1e-6):
    """One case's column: the estimated normal's error and its standard error
    (deg, log scale) on `top`, the true normal and tangential force on
    `bottom` (F_d dotted, F_d +- band dashed), the slide [start, end] in grey."""
    top.semilogy(t, np.maximum(error, floor), label="estimated normal's error")
    top.semilogy(t, np.maximum(std, floor), "--", label="its standard error")
    top.set_ylabel("deg")
    top.set_title(title, fontsize=9)
    bottom.plot(t, normal_force, label="true normal force")
    bottom.plot(t, tangential, label="true tangential (friction) force")
    bottom.axhline(fd, color="k", lw=0.6, ls=":", label="F_d")
    for level in ((1.0 - band) * fd, (1.0 + band) * fd) if band else ():
        bottom.axhline(level, color="k", lw=0.6, ls="--")
    for x in slide:
        top.axvline(x, color="0.6", lw=0.6)
        bottom.axvline(x, color="0.6", lw=0.6)
    bottom.set_xlabel("t [s] (grey: the slide" + (f"; dashed: F_d +- {band:.0%})" if band
                                                  else ")"))
    bottom.set_ylabel("N")
    bottom.legend(fontsize=7)


def _slide(m, settle_time, distance, speed):
    start = m["contact_time_s"] + settle_time
    return start, start + distance / speed


def curved_figure(path):
    """The estimated normal's error against the true normal under the probe
    and its standard error, the true normal's tilt, and the true normal and
    tangential force on the probe, against time, on ur10_curved_surface."""
    s = load_scenario(CURVED_SCENARIO)
    m = run_ur10_task(s, keep_logs=True)
    logs = m["logs"]
    t, normals, force = logs["time"], logs["contact_normal_world"], logs["contact_force_world"]
    error = logs["normal_error_deg"][:, 0]
    fn = logs["task_force"][:, 0]
    tangential = np.linalg.norm(force - fn[:, None] * normals, axis=1)
    on = t >= m["contact_time_s"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    u, env, est = s.task, s.environment, s.estimator
    _plot_case(top, bottom, t[on], error[on], np.degrees(logs["surface_normal_std"][on, 0]),
               fn[on], tangential[on], float(np.linalg.norm(s.controller.desired_force)),
               _slide(m, u.settle_time, u.slide_distance, u.slide_speed),
               f"UR10, ball probe across a compliant cylinder ({m['truth']['law']['shape']} "
               f"contact, k {m['truth']['k'][0]:g} N/m), mu {env.friction:g}, forgetting "
               f"{est.forgetting_time:g} s", band=0.1, floor=1e-3)
    top.set_ylim(1e-2, 1e2)
    tilt = top.twinx()
    tilt.plot(t[on], np.degrees(np.arctan2(normals[on, 0], normals[on, 2])), color="0.5",
              lw=0.8, label="true normal's angle from world up (right)")
    tilt.set_ylabel("true normal's angle [deg]")
    top.legend(fontsize=7, loc="upper right")
    tilt.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def curved_section(table, figure_path, doc):
    """The page's section on ur10_curved_surface (lines)."""
    s = load_scenario(CURVED_SCENARIO)
    u, env, est = s.task, s.environment, s.estimator
    return [
        "", "## The UR10 across a curved surface", "",
        f"`{CURVED_SCENARIO}` (docs/design.md, \"A curved surface\"): the ball-ended probe "
        f"(models/tool_ball.sdf) across a compliant horizontal cylinder "
        f"(models/compliant_cylinder.sdf), mu {env.friction:g}, F_d = "
        f"{max(s.controller.desired_force):g} N; after the press ({u.settle_time:g} s) a "
        f"{1e3 * u.slide_distance:g} mm slide at {u.slide_speed:g} m/s across the axis, over "
        "the top; the scenario's sensor. The normal's error is against the true normal under "
        "the probe (the cylinder's radius through the ball's centre) at each sample; the "
        "slide force: the true normal force's worst deviation from F_d over the slide from "
        "its start, and from 0.2 s after it; losses: contact losses after the first contact; "
        "stop: the protective stop tripped. The forgetting time: the estimator's moments' "
        f"(the scenario's {est.forgetting_time:g} s; 0: none).", "", CURVED_HEADER,
        *("| " + " | ".join(r) + " |" for r in table),
        "", "The normal's error and the true force's components against time on the curved "
        "surface:", "",
        f"![UR10 curved surface]({os.path.relpath(figure_path, Path(doc).parent)})"]


def ur10_figure(path, tilts=(15.0, 30.0)):
    """The estimated normal's error and its standard error, and the true
    normal and tangential force on the probe, against time, one column per
    tilt of ur10_tilted_plate (heading 0, downhill)."""
    fig, axes = plt.subplots(2, len(tilts), figsize=(5.5 * len(tilts), 6), sharex="col",
                             squeeze=False)
    for j, tilt in enumerate(tilts):
        s = load_scenario(UR10_SCENARIO, f"{{environment: {{rpy_deg: [0.0, {tilt!r}, 0.0]}}}}")
        m = run_ur10_task(s, keep_logs=True)
        logs = m["logs"]
        n = np.asarray(m["truth"]["normal"])
        fn = logs["task_force"][:, 0]
        on = logs["time"] >= m["contact_time_s"]
        top, bottom = axes[0, j], axes[1, j]
        u, env, est = s.task, s.environment, s.estimator
        _plot_case(top, bottom, logs["time"][on], logs["normal_error_deg"][on, 0],
                   np.degrees(logs["surface_normal_std"][on, 0]), fn[on],
                   np.linalg.norm(logs["contact_force_world"] - fn[:, None] * n, axis=1)[on],
                   float(np.linalg.norm(s.controller.desired_force)),
                   _slide(m, u.settle_time, u.slide_distance, u.slide_speed),
                   f"UR10, plate pitched {tilt:g} deg, mu {env.friction:g}", band=0.05)
        top.axhline(1.0, color="r", lw=0.8, label="1 deg")
        top.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def honesty(seeds, tilt=15.0):
    """(RMS normal error, mean standard error, RMS k error, mean k standard
    error relative) over sensor-noise seeds at one tilt, noisy as NOISE."""
    errors, stds = [], []
    for seed in range(seeds):
        s = load_scenario(SCENARIO, f"{{sensor: {{noise_std: [{NOISE!r}, {NOISE!r}, "
                                    f"{NOISE!r}], seed: {seed}}}, estimator: "
                                    f"{{force_noise_std: {NOISE!r}}}, environment: "
                                    f"{{pitch: {tilt!r}}}}}")
        m = run_task(s)
        errors.append(m["normal_error_deg"])
        stds.append(m["normal_std_deg"])
        print(f"seed {seed}: normal error {m['normal_error_deg']:.3g} deg, standard error "
              f"{m['normal_std_deg']:.3g} deg, k error {m['k_error']:+.3%}", flush=True)
    rms = math.sqrt(sum(e * e for e in errors) / len(errors))
    return rms, sum(stds) / len(stds)


def ur10_honesty(seeds, scenario=UR10_SCENARIO, text=""):
    """The final normal's error against its standard error, and k's and b's
    errors against theirs, over the sensor seeds 0 .. seeds - 1 of a UR10
    plane scenario (`text`: more overrides, the inner text of a YAML flow
    mapping), one line per seed printed, then the summary line. Returns the
    normal's RMS and median error and mean standard error (deg) and the
    ratio of the latter to the RMS error ("normal_rms_deg",
    "normal_median_deg", "normal_std_deg", "std_ratio"); for q in k, b: the
    relative error's mean, median, RMS and worst ("q_mean", "q_median",
    "q_rms", "q_worst") and the mean relative standard error ("q_std"); the
    seeds whose protective stop tripped ("stopped")."""
    runs = []
    for seed in range(seeds):
        s = load_scenario(scenario, f"{{sensor: {{seed: {seed}}}{', ' if text else ''}{text}}}")
        m = run_ur10_task(s, keep_logs=True)
        logs, truth = m.pop("logs"), m.pop("truth")
        m["k_std"] = float(logs["task_stiffness_std"][-1, 0] / truth["k"][0])
        m["b_std"] = float(logs["task_damping_std"][-1, 0] / truth["b"][0])
        runs.append(m)
        print(f"seed {seed}: normal error {m['normal_error_deg']:.3g} deg, standard error "
              f"{m['normal_std_deg']:.3g} deg; k error {m['k_error']:+.2%} (std "
              f"{m['k_std']:.2%}), b error {m['b_error']:+.2%} (std {m['b_std']:.2%})"
              + ("; protective stop" if m["protective_stop"] else ""), flush=True)
    errors = np.array([m["normal_error_deg"] for m in runs])
    out = {"normal_rms_deg": float(np.sqrt(np.mean(errors ** 2))),
           "normal_median_deg": float(np.median(errors)),
           "normal_std_deg": float(np.mean([m["normal_std_deg"] for m in runs])),
           "stopped": [seed for seed, m in enumerate(runs) if m["protective_stop"]]}
    out["std_ratio"] = out["normal_std_deg"] / out["normal_rms_deg"]
    for q in ("k", "b"):
        e = np.array([m[f"{q}_error"] for m in runs])
        out.update({f"{q}_mean": float(np.mean(e)), f"{q}_median": float(np.median(e)),
                    f"{q}_rms": float(np.sqrt(np.mean(e ** 2))),
                    f"{q}_worst": float(e[np.argmax(np.abs(e))]),
                    f"{q}_std": float(np.mean([m[f"{q}_std"] for m in runs]))})
    print(f"{scenario}, sensor seeds 0-{seeds - 1}: normal error RMS "
          f"{out['normal_rms_deg']:.3g} deg (median {out['normal_median_deg']:.3g}), mean "
          f"standard error {out['normal_std_deg']:.3g} deg (ratio {out['std_ratio']:.2f}); "
          + "; ".join(f"{q} error mean {out[q + '_mean']:+.2%}, median {out[q + '_median']:+.2%}"
                      f", RMS {out[q + '_rms']:.2%}, worst {out[q + '_worst']:+.2%} (mean std "
                      f"{out[q + '_std']:.2%})" for q in ("b", "k"))
          + (f"; protective stop on seeds {out['stopped']}" if out["stopped"] else ""),
          flush=True)
    return out


def figure(path, cases):
    """The normal's error and the true force's components against time, one
    column per case (label, scenario text) of point_mass_tilted_plane."""
    fig, axes = plt.subplots(2, len(cases), figsize=(5.5 * len(cases), 6), sharex="col",
                             squeeze=False)
    for j, (label, text) in enumerate(cases):
        s = load_scenario(SCENARIO, text)
        m = run_task(s, keep_logs=True)
        logs, n = m["logs"], np.asarray(m["truth"]["normal"])
        force = logs["true_force"]
        fn = logs["task_force"][:, 0]
        on = logs["time"] >= m["contact_time_s"]
        top, bottom = axes[0, j], axes[1, j]
        p = s.task
        _plot_case(top, bottom, logs["time"][on], logs["normal_error_deg"][on, 0],
                   np.degrees(logs["surface_normal_std"][on, 0]), fn[on],
                   np.linalg.norm(force + fn[:, None] * n, axis=1)[on],
                   float(np.linalg.norm(s.controller.desired_force)),
                   _slide(m, p.settle_time, p.slide_distance, p.slide_speed), label)
        top.axhline(1.0, color="r", lw=0.8, label="1 deg")
        top.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def page(doc, figures, command, wall_time_s, table, seeds, rms, std, ur10_table,
         curved_table) -> str:
    """The results page (Markdown) at `doc` from the study's tables (rows,
    ur10_rows, curved_rows) and the honesty figures (rms, std over `seeds`),
    its figures in `figures`; `command` and wall_time_s are its header's."""
    s = load_scenario(SCENARIO)
    env, t = s.environment, s.task
    lines = page_header("The tilted plane: finding the normal, pressing along it, "
                        "sliding", command, wall_time_s)
    lines += [
        f"`{SCENARIO}`: k = {env.stiffness:g} N/m, b = {env.damping:g} N s/m, mu = "
        f"{env.friction:g}, the plane pitched by the tilt; approach along world down at "
        f"{t.approach_speed:g} m/s, press with F_d = "
        f"{max(s.controller.desired_force):g} N for {t.settle_time:g} s, slide "
        f"{1e3 * t.slide_distance:g} mm at {t.slide_speed:g} m/s along world x projected "
        "on the controller's plane. The loop is never told the tilt. Slide force: the "
        "true normal force's worst deviation from F_d and its mean from 0.2 s after "
        "the slide starts to its end; losses: contact losses after the first contact.",
        "",
        "Estimated frame: the plane estimator and the controller in its frame "
        "(docs/design.md, \"A tilted plane\"). World up: the same controller with its "
        "frame fixed to world up, the paper's axis-aligned assumption, the paper's "
        "per-axis cumulative BFGS beside it (its z stiffness; the prior is 1000 N/m). "
        "The paper's loop: the per-axis task (diagrams/tasks.py AxisTask) as it stands "
        "(the per-axis estimator, the hybrid controller switching all three axes to force control at contact, F_d "
        "= [0, 0, 10] N) on the plane mirrored into its convention (ahead along +z), "
        "pressing for the whole run; drift: the contact point's motion in the plane since "
        "the first contact; speed: at the run's end.",
        "",
        f"Noisy: the sensor's white noise {NOISE:g} N per axis (seed 0), stated to the "
        "estimator (force_noise_std). The normal's time: when the geometric estimate "
        "was accepted, after the first contact (the slide starts at "
        f"{t.settle_time:g} s).",
        "",
        "| tilt [deg] | estimated frame: normal error (std, at), k error, slide force "
        "worst, mean, losses, slid | estimated frame, noisy: the same | world up, "
        "downhill: slide force worst, mean, losses, slid, k_z | world up, uphill: the "
        "same | the paper's loop, press only: normal force (last 1 s), drift, final "
        "speed, k_z |",
        "|---|---|---|---|---|---|"]
    lines += ["| " + " | ".join(r) + " |" for r in table]
    if seeds > 0:
        lines += ["", f"The normal's standard error against its error, {seeds} "
                  f"sensor-noise seeds ({NOISE:g} N) at 15 deg: RMS error {rms:.3g} deg, "
                  f"mean standard error {std:.3g} deg (ratio {rms / std:.2f})."]
    lines += ["", "The estimated normal's error and the true force's components against "
              "time, from the first contact (the slide between the grey lines):", "",
              f"![tilted plane]({os.path.relpath(Path(figures) / FIGURE, Path(doc).parent)})"]
    if ur10_table:
        u = load_scenario(UR10_SCENARIO).task
        env = load_scenario(UR10_SCENARIO).environment
        lines += [
            "", "## The UR10 on a tilted plate", "",
            f"`{UR10_SCENARIO}` (docs/design.md, \"The tilted plate on the UR10\"): the "
            f"aluminium plate pitched by the tilt, mu {env.friction:g}, F_d = "
            f"{max(load_scenario(UR10_SCENARIO).controller.desired_force):g} N; after "
            f"the press ({u.settle_time:g} s) a {1e3 * u.slide_distance:g} mm slide at "
            f"{u.slide_speed:g} m/s with heading 0 (downhill), 180 (uphill) and 90 (across "
            "the slope); the scenario's sensor (noise, bias walk, low-pass, 100 Hz). The "
            "normal's error at the run's end; the slide force: the true normal force's "
            "worst deviation from F_d over the slide from its start, and from 0.2 s after "
            "it; losses: contact losses after the first contact; stop: the protective "
            "stop tripped.", "", UR10_HEADER]
        lines += ["| " + " | ".join(r) + " |" for r in ur10_table]
        lines += ["", "The normal's error and the true force's components against time "
                  "on the UR10, downhill, at 15 and 30 deg:", "",
                  f"![UR10 tilted plate]"
                  f"({os.path.relpath(Path(figures) / UR10_FIGURE, Path(doc).parent)})"]
    if curved_table:
        lines += curved_section(curved_table, Path(figures) / CURVED_FIGURE, doc)
    return "\n".join(lines) + "\n"


def write_figures(figures, ur10=True, curved=True):
    """The page's figures in `figures`: the point mass's cases (figure), and
    with ur10 and curved the UR10's (ur10_figure, curved_figure)."""
    Path(figures).mkdir(parents=True, exist_ok=True)
    figure(Path(figures) / FIGURE, [
        ("15 deg, sensor noise 0.2 N", f"{{sensor: {{noise_std: [{NOISE!r}, {NOISE!r}, "
         f"{NOISE!r}]}}, estimator: {{force_noise_std: {NOISE!r}}}, environment: "
         "{pitch: 15.0}}"),
        ("30 deg, noise-free", "{environment: {pitch: 30.0}}")])
    if ur10:
        ur10_figure(Path(figures) / UR10_FIGURE)
    if curved:
        curved_figure(Path(figures) / CURVED_FIGURE)
