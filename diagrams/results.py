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
    from diagrams.point_mass_station import ESTIMATE_LAYOUT, LOOP_LOGGED
    loop = station.loop_logger.FindLog(context)
    time = loop.sample_times()
    logs = {"time": time}
    data, start = loop.data().T, 0
    for name, (system, port) in LOOP_LOGGED.items():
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


def summarize(scenario, name, logs, wall_time_s):
    """The summary.json dictionary of a run (schema in the README)."""
    t = logs["time"]
    env, cc = scenario.environment, scenario.controller
    k_true = np.asarray(env.stiffness, float)
    b_true = np.asarray(env.damping, float)
    pe_true = np.asarray(env.surface_position, float)
    fd = np.asarray(cc.desired_force, float)
    p = logs["state"][:, :3]
    f_true = logs["true_force"]
    in_contact = np.linalg.norm(logs["measured_force"], axis=1) > 0.0
    detected = np.flatnonzero(in_contact)
    det = int(detected[0]) if len(detected) else None
    k, b, pe = logs["stiffness"], logs["damping"], logs["surface_position"]
    has = logs["has_estimate"] > 0.5
    conv, overshoot, settle = [], [], []
    for i in range(3):
        ok = (has[:, i] & (np.abs(k[:, i] - k_true[i]) <= K_TOLERANCE * k_true[i])
              & (np.abs(b[:, i] - b_true[i]) <= max(B_TOLERANCE * b_true[i], B_FLOOR))
              & (np.abs(pe[:, i] - pe_true[i]) <= PE_TOLERANCE))
        conv.append(_first_time_after_which(t, ok))
        after = f_true[det:, i] if det is not None else np.zeros(1)
        overshoot.append(float(max(0.0, after.max() - fd[i]) / abs(fd[i])) if fd[i] else 0.0)
        band = np.abs(f_true[:, i] - fd[i]) <= FORCE_BAND * abs(fd[i])
        settle.append(_first_time_after_which(t, band) if det is not None else None)
    losses = [0, 0, 0]  # per axis: a nonzero reading followed by a zero one
    if det is not None:
        touching = logs["measured_force"][det:] != 0.0
        losses = np.count_nonzero(touching[:-1] & ~touching[1:], axis=0).tolist()
    sim_time = float(scenario.simulation_duration)
    final = {key: logs[key][-1].tolist() for key in
             ("stiffness", "damping", "surface_position", "virtual_desired_position")}
    return {
        "scenario": name,
        "axes": list(AXES),
        "estimator": scenario.estimator.type,
        "estimator_mode": scenario.estimator.mode,
        "sim_time_s": sim_time,
        "wall_time_s": wall_time_s,
        "realtime_factor": sim_time / wall_time_s if wall_time_s > 0 else None,
        "detection_time_s": [float(t[det]) if det is not None else None] * 3,
        "detection_position": p[det].tolist() if det is not None else [None] * 3,
        "estimate": {"k": final["stiffness"], "b": final["damping"],
                     "p_e": final["surface_position"],
                     "p_fd": final["virtual_desired_position"],
                     "has_estimate": has[-1].tolist()},
        "truth": {"k": k_true.tolist(), "b": b_true.tolist(), "p_e": pe_true.tolist(),
                  "p_fd": (pe_true + fd / k_true).tolist()},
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


def write_figures(logs, summary, out_dir):
    """PNG figures showing what the paper's Figs. 3-5 (sim 1) and 6-8 (sim 2)
    show. Returns their paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = logs["time"]
    det = summary["detection_time_s"][0]
    has = logs["has_estimate"] > 0.5
    t0 = max(0.0, det - 0.01) if det is not None else 0.0
    zoom = (t >= t0) & (t <= (t0 + 0.06 if det is not None else t[-1]))
    paths = []

    def masked(x, i):
        return np.where(has[:, i], x[:, i], np.nan)

    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex=True)
    for i, ax_name in enumerate(AXES):
        for row, (key, sym, truth) in enumerate(
                (("stiffness", "k", "k"), ("damping", "b", "b"))):
            ax = axes[row, i]
            ax.plot(t[zoom], logs[key][zoom, i], label=f"estimated {sym}_{ax_name}")
            ax.axhline(summary["truth"][truth][i], color="k", ls="--", lw=0.8, label="true")
            if det is not None:
                ax.axvline(det, color="r", ls=":", lw=0.8, label="detection")
            ax.set_ylabel(f"{sym}_{ax_name} [{'N/m' if sym == 'k' else 'N s/m'}]")
            ax.legend(fontsize=7)
        axes[1, i].set_xlabel("t [s]")
    fig.suptitle(f"{summary['scenario']}: stiffness and damping estimates "
                 f"({summary['estimator']}, {summary['estimator_mode']})")
    fig.tight_layout()
    paths.append(out_dir / "estimates.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    p = logs["state"][:, :3]
    for i, ax_name in enumerate(AXES):
        ax = axes[i]
        ax.plot(t[zoom], 1e3 * p[zoom, i], color="0.6", label=f"p_{ax_name}")
        ax.plot(t[zoom], 1e3 * masked(logs["surface_position"], i)[zoom], label="p_e estimated")
        ax.plot(t[zoom], 1e3 * masked(logs["virtual_desired_position"], i)[zoom],
                label="p_fd estimated")
        ax.axhline(1e3 * summary["truth"]["p_e"][i], color="k", ls="--", lw=0.8, label="true p_e")
        ax.axhline(1e3 * summary["truth"]["p_fd"][i], color="k", ls=":", lw=0.8,
                   label="true p_fd")
        if det is not None:
            ax.plot([det], [1e3 * summary["detection_position"][i]], "rx", label="detection")
        lo = 1e3 * min(summary["truth"]["p_e"][i], p[zoom, i].min()) - 0.5
        hi = 1e3 * max(summary["truth"]["p_fd"][i], p[zoom, i].max()) + 0.5
        ax.set_ylim(lo, hi)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"{ax_name} [mm]")
        ax.legend(fontsize=7)
    fig.suptitle(f"{summary['scenario']}: surface position p_e and virtual desired "
                 "position p_fd")
    fig.tight_layout()
    paths.append(out_dir / "surface_position.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex=True)
    for i, ax_name in enumerate(AXES):
        ax = axes[0, i]
        ax.plot(t, 1e3 * p[:, i], label=f"p_{ax_name}")
        ax.plot(t, 1e3 * masked(logs["virtual_desired_position"], i), "--", label="p_fd")
        ax.axhline(1e3 * summary["truth"]["p_e"][i], color="k", ls=":", lw=0.8,
                   label="surface")
        ax.set_ylabel(f"{ax_name} [mm]")
        ax.legend(fontsize=7)
        ax = axes[1, i]
        ax.plot(t, logs["true_force"][:, i], label=f"F_{ax_name} true")
        ax.plot(t, logs["measured_force"][:, i], ":", label="F measured")
        ax.axhline(summary["force_desired"][i], color="k", ls="--", lw=0.8, label="F_d")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"F_{ax_name} [N]")
        ax.legend(fontsize=7)
    fig.suptitle(f"{summary['scenario']}: position and force tracking")
    fig.tight_layout()
    paths.append(out_dir / "tracking.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)
    return paths
