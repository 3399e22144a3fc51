"""Logs of a run turned into the results contract (summary.json) and figures."""

import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pydrake.systems.framework import Context

from diagrams.closed_loop import ClosedLoop
from diagrams.scenario import AXES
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
# under it (first-touch chatter, reported), which is no bounce.
ESTABLISHED = 2.0
# Every measured sample of that second lies within the band plus this many
# standard deviations of the sensor's noise (and half its quantum).
NOISE_SIGMAS = 5.0

# How a run can end (summary.json's "verdict") and the exit code
# scripts/simulate.py gives each.
VERDICTS = {
    "settled": 0,  # every force axis within FORCE_BAND of F_d over the last second
    "not_settled": 4,  # the run completed, the force did not settle
    "bounced": 4,  # contact lost after detection
    "no_contact": 4,  # the sensor never read a force above beta
    "protective_stop": 3,  # a safety limit tripped and ended the run
    "diverged": 1,  # the loop's signals left every physical range
    "solver_failure": 1,  # Drake's Simulator stopped (the contact solver)
}
# The protective stop's limits (systems/protective_stop.py LIMITS), as a
# reason names them.
LIMIT_WORDS = {"max_force": ("the measured force's norm", "N"),
               "max_tip_speed": ("the tool's speed", "m/s"),
               "max_penetration": ("the penetration past the surface", "m")}


def collect_logs(station: ClosedLoop, context: Context) -> dict[str, np.ndarray]:
    """{name: samples x dims} of every logged signal on the loop's sample
    times, plus "time", from a Context of the closed loop's diagram
    (`station`, diagrams.run.build_station's). The estimator's signals,
    piecewise constant between their updates, are held onto those times
    (exactly)."""
    from diagrams.contact_loop import ESTIMATE_LAYOUT
    loop = station.loop_logger.FindLog(context)
    time = loop.sample_times()
    logs = {"time": time}
    data, start = loop.data().T, 0
    for name in station.loop_logged:
        size = station.diagram.GetOutputPort(name).size()  # exported under its name
        logs[name] = data[:, start:start + size].copy()
        start += size
    log = station.estimate_logger.FindLog(context)
    # Logged at t_k before the update at t_k: held over (t_{k-1}, t_k].
    idx = np.minimum(np.searchsorted(log.sample_times(), time, side="left"),
                     log.num_samples() - 1)
    estimate = log.data().T[idx]
    for i, name in enumerate(ESTIMATE_LAYOUT):
        logs[name] = estimate[:, 3 * i:3 * i + 3].copy()
    stop = station.diagram.GetSubsystemByName("protective_stop")
    # [tripped, time, limit (1-based), value] at the end: not a time series.
    logs["protective_stop"] = stop.GetOutputPort("status").Eval(
        stop.GetMyContextFromRoot(context)).copy()
    return logs


def judge(scenario, logs, axes, detection, losses, failure=None, chatter=None):
    """(verdict, verdict_reason): how the run ended, one of VERDICTS, and a
    sentence with the numbers. `detection` is the index of the first contact
    sample (None: none), `losses` the contact losses per axis after it,
    `chatter` those of them before the contact was established (ESTABLISHED),
    `failure` (verdict, message) when the run could not go on."""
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
            f"in {t[-1]:.4g} s")
    names = [AXES[i] for i in axes]
    bounces = [n - c for n, c in zip(losses, chatter)]
    if any(bounces):
        return "bounced", "contact was lost after it was established (" + ", ".join(
            f"{n} times on {a}" for n, a in zip(bounces, names) if n) + ")"
    chatter_note = "" if not any(chatter) else (
        f" (at first touch the reading fell back under beta {sum(chatter)} times before it "
        f"exceeded {ESTABLISHED:g} beta)")
    if t[-1] - t[detection] < SETTLE_WINDOW:
        return "not_settled", (
            f"contact began at t = {t[detection]:.4g} s, less than {SETTLE_WINDOW:g} s "
            f"before the end at {t[-1]:.4g} s: too late to judge the force")
    # Judged on the measured force, as a robot would judge it: the loop
    # regulates what its sensor reads, and no controller can remove the
    # sensor's own bias (the true force's offset is reported beside it).
    last = t >= t[-1] - SETTLE_WINDOW
    fd = np.asarray(scenario.controller.desired_force, float)[axes]
    band = np.maximum(FORCE_BAND * np.abs(fd), FORCE_FLOOR)
    sc = scenario.sensor
    allowance = band + NOISE_SIGMAS * np.asarray(sc.noise_std, float)[axes] + sc.quantum / 2
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an axis of NaN readings only
        measured = logs["measured_force"][last][:, axes]
        mean_error = np.abs(np.nanmean(measured, axis=0) - fd)
        sample_error = np.nanmax(np.abs(measured - fd), axis=0)
    true_error = np.abs(logs["true_force"][last][:, axes].mean(axis=0) - fd)

    def pct(error, i):
        return f"{100 * error[i] / max(abs(fd[i]), FORCE_FLOOR):.3g} %"
    worst_true = int(np.argmax(true_error / band))
    true_note = (f"the true force averaged {true_error[worst_true]:.3g} N "
                 f"({pct(true_error, worst_true)}) off F_d on {names[worst_true]}")
    bad_mean = [i for i in range(len(axes)) if not mean_error[i] <= band[i]]
    bad_sample = [i for i in range(len(axes)) if not sample_error[i] <= allowance[i]]
    if bad_mean:
        i = bad_mean[0]
        return "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s the measured F_{names[i]} averaged "
            f"{mean_error[i]:.3g} N ({pct(mean_error, i)}) off F_d = {fd[i]:g} N, outside "
            f"the {100 * FORCE_BAND:g} % band; {true_note}")
    if bad_sample:
        i = bad_sample[0]
        return "not_settled", (
            f"over the last {SETTLE_WINDOW:g} s a measured F_{names[i]} sample was "
            f"{sample_error[i]:.3g} N off F_d = {fd[i]:g} N, beyond the "
            f"{100 * FORCE_BAND:g} % band plus the sensor's noise ({allowance[i]:.3g} N)")
    worst = int(np.argmax(mean_error / band))
    return "settled", (
        f"over the last {SETTLE_WINDOW:g} s the measured force averaged within "
        f"{100 * FORCE_BAND:g} % of F_d on every axis (worst {names[worst]}: "
        f"{mean_error[worst]:.3g} N, {pct(mean_error, worst)}) and stayed within the band "
        f"plus the sensor's noise, no contact loss once established{chatter_note}; "
        f"{true_note}")


def _first_time_after_which(time, ok):
    """The first time from which `ok` holds to the end; None if it fails last."""
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(time[0] if len(bad) == 0 else time[min(bad[-1] + 1, len(time) - 1)])


def summarize(scenario, name: str, logs: dict, wall_time_s: float, axes=(0, 1, 2),
              truth: dict | None = None, failure: tuple[str, str] | None = None,
              source: str | None = None, scenario_text: str | None = None) -> dict:
    """The summary.json dictionary of a run (schema in the README), on the
    task axes `axes` (indices into x, y, z) with the environment's `truth`
    {k, b, p_e} given per reported axis (default: the scenario's
    environment section). `failure`: (verdict, message) of a run that could
    not go on (see `judge`). `source` (the scenario's name or file as given,
    default `name`) and `scenario_text` (the overrides, or None) say where
    the scenario came from."""
    axes = list(axes)
    if truth is None:
        env = scenario.environment
        truth = {"k": env.stiffness, "b": env.damping, "p_e": env.surface_position}
    t = logs["time"]
    k_true = np.asarray(truth["k"], float)
    b_true = np.asarray(truth["b"], float)
    pe_true = np.asarray(truth["p_e"], float)
    fd = np.asarray(scenario.controller.desired_force, float)[axes]
    p = logs["state"][:, axes]
    f_true = logs["true_force"][:, axes]
    measured = logs["measured_force"]
    # A NaN reading (a sensor dropout) is no information: not a detection.
    in_contact = np.linalg.norm(np.nan_to_num(measured), axis=1) > 0.0
    detected = np.flatnonzero(in_contact)
    det = int(detected[0]) if len(detected) else None
    k, b, pe = (logs[key][:, axes] for key in ("stiffness", "damping", "surface_position"))
    has = logs["has_estimate"][:, axes] > 0.5
    conv, overshoot, settle = [], [], []
    for i in range(len(axes)):
        ok = (has[:, i] & (np.abs(k[:, i] - k_true[i]) <= K_TOLERANCE * k_true[i])
              & (np.abs(b[:, i] - b_true[i]) <= max(B_TOLERANCE * b_true[i], B_FLOOR))
              & (np.abs(pe[:, i] - pe_true[i]) <= PE_TOLERANCE))
        conv.append(_first_time_after_which(t, ok))
        after = f_true[det:, i] if det is not None else np.zeros(1)
        with np.errstate(over="ignore"):  # a diverged run's overshoot is inf (null in JSON)
            overshoot.append(float(max(0.0, after.max() - fd[i]) / abs(fd[i])) if fd[i]
                             else 0.0)
        band = np.abs(f_true[:, i] - fd[i]) <= FORCE_BAND * abs(fd[i])
        settle.append(_first_time_after_which(t, band) if det is not None else None)
    losses = [0] * len(axes)  # per axis: a nonzero reading followed by a zero one
    chatter = [0] * len(axes)  # those before the contact was established
    if det is not None:
        touching = measured[det:][:, axes] != 0.0
        lost = touching[:-1] & ~touching[1:]
        losses = np.count_nonzero(lost, axis=0).tolist()
        strong = np.linalg.norm(np.nan_to_num(measured[det:]), axis=1) > (
            ESTABLISHED * scenario.sensor.threshold)
        established = int(np.argmax(strong)) if strong.any() else len(strong)
        chatter = np.count_nonzero(lost[:established], axis=0).tolist()
    verdict, reason = judge(scenario, logs, axes, det, losses, failure, chatter)
    tripped, when, limit, value = logs["protective_stop"]
    stop = None
    if tripped > 0.5:
        stop = {"limit": LIMITS[int(limit) - 1], "value": float(value),
                "time_s": float(when)}
    sim_time = max(float(t[-1]), stop["time_s"]) if stop else float(
        scenario.simulation_duration)
    final = {key: logs[key][-1, axes].tolist() for key in
             ("stiffness", "damping", "surface_position", "virtual_desired_position",
              "stiffness_std", "damping_std", "surface_position_std")}
    return {
        "scenario": name,
        "scenario_source": name if source is None else source,
        "scenario_text": scenario_text,
        "verdict": verdict,
        "verdict_reason": reason,
        "protective_stop": stop,
        "axes": [AXES[i] for i in axes],
        "estimator": scenario.estimator.type,
        "estimator_mode": scenario.estimator.mode,
        "sim_time_s": sim_time,
        "wall_time_s": wall_time_s,
        "realtime_factor": sim_time / wall_time_s if wall_time_s > 0 else None,
        "detection_time_s": [float(t[det]) if det is not None else None] * len(axes),
        "detection_position": p[det].tolist() if det is not None else [None] * len(axes),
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
        "force_overshoot": overshoot,
        "force_settling_time_s": settle,
        "contact_losses_after_detection": losses,
        "max_stiffness_estimate": k[has.any(axis=1)].max(axis=0).tolist()
        if has.any() else k_true.tolist(),
        "tolerances": {"k_relative": K_TOLERANCE, "b_relative": B_TOLERANCE,
                       "b_absolute_floor": B_FLOOR, "p_e_m": PE_TOLERANCE,
                       "force_band_relative": FORCE_BAND},
    }


# Figure sizes: inches per task-axis column and per row of panels.
FIGURE_COLUMN_WIDTH = 4.6
FIGURE_ROW_HEIGHT = 2.4


def _fit_title(fig, text: str) -> None:
    """The figure's title, wrapped onto as many lines as keep it inside the
    figure's width (measured on the renderer)."""
    import textwrap
    renderer = fig.canvas.get_renderer()
    title = fig.suptitle(text)
    width = len(text)
    while width > 12:
        extent = title.get_window_extent(renderer=renderer)
        if extent.width <= 0.96 * fig.bbox.width:
            return
        width = max(12, int(width * 0.96 * fig.bbox.width / extent.width) - 1)
        title.set_text(textwrap.fill(text, width))


def _finite(values, where=None):
    """The values with every non-finite one, and every one where `where` is
    false, as NaN (not drawn); and whether a value was non-finite."""
    values = np.asarray(values, float)
    bad = ~np.isfinite(values)
    shown = ~bad if where is None else ~bad & where
    return np.where(shown, values, np.nan), bool(bad.any())


def figures(logs: dict, summary: dict, zoom_s: float = 0.06,
            world_down_axes: Sequence[str] = ()) -> dict[str, "matplotlib.figure.Figure"]:
    """{file name: matplotlib Figure} of write_figures, drawn but not saved."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    t = logs["time"]
    det = summary["detection_time_s"][0]
    names = summary["axes"]
    columns = [AXES.index(a) for a in names]
    n = len(names)
    has = logs["has_estimate"] > 0.5
    # p_fd = p_e + F_d / k means something once an estimate is accepted (has).
    if det is not None:
        t0 = max(float(t[0]), det - zoom_s / 6)
        zoom = (t >= t0) & (t <= t0 + zoom_s)
        window = (t0, min(t0 + zoom_s, float(t[-1])))
    else:
        zoom, window = None, None
    truth = summary["truth"]
    out, noted = {}, set()

    def down(ax_name):
        return ax_name in world_down_axes

    def position(ax_name, values):
        """mm, a world height on a world-down axis (pressing reads as down)."""
        return (-1e3 if down(ax_name) else 1e3) * np.asarray(values, float)

    def position_label(ax_name):
        return (f"tip height, world {ax_name} [mm]" if down(ax_name)
                else f"{ax_name} [mm]")

    def force_label(ax_name):
        return f"F_{ax_name}, pushing down [N]" if down(ax_name) else f"F_{ax_name} [N]"

    def plot(ax, x, y, *args, where=None, **kw):
        """y where `where` holds; a note on the axes when a sample is not finite."""
        y, clipped = _finite(y, where)
        ax.plot(x, y, *args, **kw)
        if clipped and ax not in noted:
            ax.text(0.01, 0.02, "non-finite samples (NaN readings, divergence) not drawn",
                    transform=ax.transAxes, fontsize=7, color="r")
            noted.add(ax)

    def mark_window(ax):
        if window is not None:
            ax.axvspan(*window, color="0.85", lw=0, label="zoomed below")

    def no_contact(ax):
        ax.text(0.5, 0.5, "no contact: nothing to zoom on", transform=ax.transAxes,
                ha="center", va="center", fontsize=9)
        ax.set_axis_off()

    def legend(fig):
        """One legend for the figure, below its panels (the panels stay clear);
        at most 5 time ticks a panel (their labels do not run together)."""
        entries = {}
        for ax in fig.axes:
            ax.xaxis.set_major_locator(MaxNLocator(5))
            for handle, label in zip(*ax.get_legend_handles_labels()):
                entries.setdefault(label, handle)
        if entries:
            fig.legend(entries.values(), entries.keys(), loc="outside lower center",
                       ncols=min(len(entries), 4 if n == 1 else 8), fontsize=8)

    def mark_stop(ax, zoomed=False):
        """The protective stop's time (in a zoomed panel, if within its window)."""
        stop = summary.get("protective_stop")
        if stop and not (zoomed and not window[0] <= stop["time_s"] <= window[1]):
            ax.axvline(stop["time_s"], color="m", ls="-.", lw=0.8,
                       label=f"protective stop ({stop['limit']})")

    def new(rows, title):
        fig, axes = plt.subplots(rows, n, figsize=(FIGURE_COLUMN_WIDTH * n + 0.6,
                                                   FIGURE_ROW_HEIGHT * rows + 0.9),
                                 squeeze=False, layout="constrained")
        _fit_title(fig, f"{summary['scenario']}: {title}")
        return fig, axes

    fig, axes = new(4, f"stiffness and damping estimates ({summary['estimator']}, "
                       f"{summary['estimator_mode']}): the whole run, and zoomed on the "
                       "first contact")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        for pair, (key, sym, unit) in enumerate((("stiffness", "k", "N/m"),
                                                 ("damping", "b", "N s/m"))):
            for row, part in ((2 * pair, None), (2 * pair + 1, zoom)):
                ax = axes[row, j]
                if row % 2 and part is None:
                    no_contact(ax)
                    continue
                sel = slice(None) if part is None else part
                if part is None:
                    mark_window(ax)
                plot(ax, t[sel], logs[key][sel, i], label="estimated")
                ax.axhline(truth[sym][j], color="k", ls="--", lw=0.8, label="true")
                if det is not None:
                    ax.axvline(det, color="r", ls=":", lw=0.8, label="detection")
                mark_stop(ax, part is not None)
                ax.set_title(f"{sym}_{ax_name}: " + ("whole run" if part is None
                                                     else "first contact"), fontsize=9)
                ax.set_ylabel(f"{sym}_{ax_name} [{unit}]")
                ax.set_xlabel("t [s]")
    legend(fig)
    out["estimates.png"] = fig

    fig, axes = new(2, "surface position p_e and virtual desired position p_fd: the whole "
                       "run, and zoomed on the first contact")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        p = logs["state"][:, i]
        pe, pfd = logs["surface_position"][:, i], logs["virtual_desired_position"][:, i]
        for row, part in ((0, None), (1, zoom)):
            ax = axes[row, j]
            if row and part is None:
                no_contact(ax)
                continue
            sel = slice(None) if part is None else part
            if part is None:
                mark_window(ax)
            plot(ax, t[sel], position(ax_name, p[sel]), color="0.6", label="p, the tool")
            plot(ax, t[sel], position(ax_name, pe[sel]), where=has[sel, i],
                 label="p_e estimated")
            plot(ax, t[sel], position(ax_name, pfd[sel]), where=has[sel, i],
                 label="p_fd (once k is fitted)")
            ax.axhline(position(ax_name, truth["p_e"][j]), color="k", ls="--", lw=0.8,
                       label="true p_e")
            ax.axhline(position(ax_name, truth["p_fd"][j]), color="k", ls=":", lw=0.8,
                       label="true p_fd")
            if det is not None:
                ax.plot([det], [position(ax_name, summary["detection_position"][j])], "rx",
                        label="detection")
            mark_stop(ax, part is not None)
            ax.set_title(f"{ax_name}: " + ("whole run" if part is None
                                           else "first contact"), fontsize=9)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(position_label(ax_name))
    legend(fig)
    out["surface_position.png"] = fig

    fig, axes = new(2, "position and force tracking")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        ax = axes[0, j]
        plot(ax, t, position(ax_name, logs["state"][:, i]), label="p, the tool")
        plot(ax, t, position(ax_name, logs["virtual_desired_position"][:, i]), "--",
             where=has[:, i], label="p_fd (once k is fitted)")
        ax.axhline(position(ax_name, truth["p_e"][j]), color="k", ls=":", lw=0.8,
                   label="surface")
        ax.set_ylabel(position_label(ax_name))
        ax.set_xlabel("t [s]")
        mark_stop(ax)
        ax = axes[1, j]
        plot(ax, t, logs["true_force"][:, i], color="C2", label="F true")
        plot(ax, t, logs["measured_force"][:, i], ":", color="0.25", label="F measured")
        ax.axhline(summary["force_desired"][j], color="k", ls="--", lw=0.8, label="F_d")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(force_label(ax_name))
        mark_stop(ax)
    legend(fig)
    out["tracking.png"] = fig
    return out


def write_figures(logs: dict, summary: dict, out_dir: str | Path, zoom_s: float = 0.06,
                  world_down_axes: Sequence[str] = ()) -> list[Path]:
    """PNG figures showing what the paper's Figs. 3-5 and 6-8 (simulations)
    or 10-11 and 13-14 (experiments) show, on the summary's axes: the
    estimates and the surface position over the whole run and zoomed on
    [detection - zoom_s / 6, detection + zoom_s], the tracking over the whole
    run. p_fd is drawn once k is fitted. The axes named in world_down_axes
    point down in the world (the UR10's task z): their positions are plotted
    as world heights, so that pressing reads as down. Returns their paths."""
    import matplotlib.pyplot as plt
    paths = []
    for name, fig in figures(logs, summary, zoom_s, world_down_axes).items():
        paths.append(Path(out_dir) / name)
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)
    return paths
