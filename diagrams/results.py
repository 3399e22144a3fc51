"""Logs of a run turned into the results contract (summary.json) and figures."""

import warnings

import numpy as np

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


def collect_logs(station, context):
    """{name: samples x dims} of every logged signal on the loop's sample
    times, plus "time". The estimator's signals, piecewise constant between
    its updates, are held onto those times (exactly)."""
    from diagrams.contact_loop import ESTIMATE_LAYOUT
    loop = station.loop_logger.FindLog(context)
    time = loop.sample_times()
    logs = {"time": time}
    data, start = loop.data().T, 0
    for name, (system, port) in station.loop_logged.items():
        size = station.diagram.GetSubsystemByName(system).GetOutputPort(port).size()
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


def judge(scenario, logs, axes, detection, losses, failure=None):
    """(verdict, verdict_reason): how the run ended, one of VERDICTS, and a
    sentence with the numbers. `detection` is the index of the first contact
    sample (None: none), `losses` the contact losses per axis after it,
    `failure` (verdict, message) when the run could not go on."""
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
    if any(losses):
        return "bounced", "contact was lost after detection (" + ", ".join(
            f"{n} times on {a}" for n, a in zip(losses, names) if n) + ")"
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
        f"plus the sensor's noise, no contact loss after detection; {true_note}")


def _first_time_after_which(time, ok):
    """The first time from which `ok` holds to the end; None if it fails last."""
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(time[0] if len(bad) == 0 else time[min(bad[-1] + 1, len(time) - 1)])


def summarize(scenario, name, logs, wall_time_s, axes=(0, 1, 2), truth=None, failure=None):
    """The summary.json dictionary of a run (schema in the README), on the
    task axes `axes` (indices into x, y, z) with the environment's `truth`
    {k, b, p_e} given per reported axis (default: the scenario's
    environment section). `failure`: (verdict, message) of a run that could
    not go on (see `judge`)."""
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
        overshoot.append(float(max(0.0, after.max() - fd[i]) / abs(fd[i])) if fd[i] else 0.0)
        band = np.abs(f_true[:, i] - fd[i]) <= FORCE_BAND * abs(fd[i])
        settle.append(_first_time_after_which(t, band) if det is not None else None)
    losses = [0] * len(axes)  # per axis: a nonzero reading followed by a zero one
    if det is not None:
        touching = measured[det:][:, axes] != 0.0
        losses = np.count_nonzero(touching[:-1] & ~touching[1:], axis=0).tolist()
    verdict, reason = judge(scenario, logs, axes, det, losses, failure)
    tripped, when, limit, value = logs["protective_stop"]
    stop = None
    if tripped > 0.5:
        stop = {"limit": LIMITS[int(limit) - 1], "value": float(value),
                "time_s": float(when)}
    sim_time = max(float(t[-1]), stop["time_s"]) if stop else float(
        scenario.simulation_duration)
    final = {key: logs[key][-1, axes].tolist() for key in
             ("stiffness", "damping", "surface_position", "virtual_desired_position")}
    return {
        "scenario": name,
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
                     "has_estimate": has[-1].tolist()},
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


def write_figures(logs, summary, out_dir, zoom_s=0.06):
    """PNG figures showing what the paper's Figs. 3-5 and 6-8 (simulations)
    or 10-11 and 13-14 (experiments) show, on the summary's axes; the
    estimate figures zoom on [detection - zoom_s / 6, detection + zoom_s].
    Returns their paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = logs["time"]
    det = summary["detection_time_s"][0]
    names = summary["axes"]
    columns = [AXES.index(a) for a in names]
    n = len(names)
    has = logs["has_estimate"] > 0.5
    t0 = max(0.0, det - zoom_s / 6) if det is not None else 0.0
    zoom = (t >= t0) & (t <= (t0 + zoom_s if det is not None else t[-1]))
    truth = summary["truth"]
    paths = []

    def masked(key, i):
        return np.where(has[:, i], logs[key][:, i], np.nan)

    def save(fig, name, title):
        fig.suptitle(f"{summary['scenario']}: {title}")
        fig.tight_layout()
        paths.append(out_dir / name)
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)

    fig, axes = plt.subplots(2, n, figsize=(4.4 * n + 0.5, 6.5), sharex=True, squeeze=False)
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        for row, (key, sym, unit) in enumerate((("stiffness", "k", "N/m"),
                                                ("damping", "b", "N s/m"))):
            ax = axes[row, j]
            ax.plot(t[zoom], logs[key][zoom, i], label=f"estimated {sym}_{ax_name}")
            ax.axhline(truth[sym][j], color="k", ls="--", lw=0.8, label="true")
            if det is not None:
                ax.axvline(det, color="r", ls=":", lw=0.8, label="detection")
            ax.set_ylabel(f"{sym}_{ax_name} [{unit}]")
            ax.legend(fontsize=7)
        axes[1, j].set_xlabel("t [s]")
    save(fig, "estimates.png", f"stiffness and damping estimates ({summary['estimator']}, "
                               f"{summary['estimator_mode']})")

    fig, axes = plt.subplots(1, n, figsize=(4.4 * n + 0.5, 4), squeeze=False)
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        ax = axes[0, j]
        p = logs["state"][:, i]
        ax.plot(t[zoom], 1e3 * p[zoom], color="0.6", label=f"p_{ax_name}")
        ax.plot(t[zoom], 1e3 * masked("surface_position", i)[zoom], label="p_e estimated")
        ax.plot(t[zoom], 1e3 * masked("virtual_desired_position", i)[zoom],
                label="p_fd estimated")
        ax.axhline(1e3 * truth["p_e"][j], color="k", ls="--", lw=0.8, label="true p_e")
        ax.axhline(1e3 * truth["p_fd"][j], color="k", ls=":", lw=0.8, label="true p_fd")
        if det is not None:
            ax.plot([det], [1e3 * summary["detection_position"][j]], "rx", label="detection")
        lo = 1e3 * min(truth["p_e"][j], p[zoom].min()) - 0.5
        hi = 1e3 * max(truth["p_fd"][j], p[zoom].max()) + 0.5
        ax.set_ylim(lo, hi)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"{ax_name} [mm]")
        ax.legend(fontsize=7)
    save(fig, "surface_position.png", "surface position p_e and virtual desired position p_fd")

    fig, axes = plt.subplots(2, n, figsize=(4.4 * n + 0.5, 6.5), sharex=True, squeeze=False)
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        ax = axes[0, j]
        ax.plot(t, 1e3 * logs["state"][:, i], label=f"p_{ax_name}")
        ax.plot(t, 1e3 * masked("virtual_desired_position", i), "--", label="p_fd")
        ax.axhline(1e3 * truth["p_e"][j], color="k", ls=":", lw=0.8, label="surface")
        ax.set_ylabel(f"{ax_name} [mm]")
        ax.legend(fontsize=7)
        ax = axes[1, j]
        ax.plot(t, logs["true_force"][:, i], label=f"F_{ax_name} true")
        ax.plot(t, logs["measured_force"][:, i], ":", label="F measured")
        ax.axhline(summary["force_desired"][j], color="k", ls="--", lw=0.8, label="F_d")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"F_{ax_name} [N]")
        ax.legend(fontsize=7)
    save(fig, "tracking.png", "position and force tracking")
    return paths
