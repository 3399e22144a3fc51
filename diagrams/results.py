"""Logs of a run turned into the results contract (summary.json) and figures."""

import numpy as np

from diagrams.scenario import AXES

# Tolerances of convergence_time_s (also the core tests' tolerances).
K_TOLERANCE = 0.01  # relative
B_TOLERANCE = 0.05  # relative, with an absolute floor of B_FLOOR
B_FLOOR = 1e-3  # N s/m
PE_TOLERANCE = 1e-4  # m
FORCE_BAND = 0.02  # relative band of force_settling_time_s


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
    return logs


def _first_time_after_which(time, ok):
    """The first time from which `ok` holds to the end; None if it fails last."""
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(time[0] if len(bad) == 0 else time[min(bad[-1] + 1, len(time) - 1)])


def summarize(scenario, name, logs, wall_time_s, axes=(0, 1, 2), truth=None):
    """The summary.json dictionary of a run (schema in the README), on the
    task axes `axes` (indices into x, y, z) with the environment's `truth`
    {k, b, p_e} given per reported axis (default: the scenario's
    environment section)."""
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
    sim_time = float(scenario.simulation_duration)
    final = {key: logs[key][-1, axes].tolist() for key in
             ("stiffness", "damping", "surface_position", "virtual_desired_position")}
    return {
        "scenario": name,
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
