"""Why the EKF on x = [k, b, p_e] stops short on noise-free Kelvin-Voigt
data (docs/design.md, "The EKF's linearisation"): the filter's own
closed-loop run of a point-mass scenario with the comparison's settings
(campaigns/comparison.py, level 0), replayed on that run's samples (the
replay reproduces the loop's estimate exactly, which `ekf_trace` checks)
with the covariance and the linearisation's remainder traced per update;
and the final errors of other settings of the filter, each in its own
closed loop."""

from __future__ import annotations

import math

import numpy as np
import yaml

from campaigns import tuning
from campaigns.comparison import run_errors, run_overrides
from diagrams.estimators import make_estimator, scale_aware_scenario
from diagrams.results import summarize
from diagrams.run import simulate
from diagrams.scenario import load_scenario, overridden
from systems.ekf_impedance_estimator import EkfImpedanceEstimator


def comparison_run(scenario_name: str, estimator: str = "ekf", section: dict | None = None):
    """The comparison's level-0 run of `estimator` on the scenario, its
    estimator section overridden by `section` (variant fields); returns
    (scenario, closed loop, logs, summary), the scenario's scale-aware
    defaults filled."""
    scenario = load_scenario(scenario_name, run_overrides(scenario_name, estimator, "0", 0))
    if section:
        scenario = overridden(scenario, yaml.safe_dump({"estimator": section},
                                                        default_flow_style=True))
    scenario = scale_aware_scenario(scenario)
    station, logs, wall = simulate(scenario)
    return scenario, station, logs, summarize(scenario, scenario_name, logs, wall,
                                              station.axes, station.truth)


def ekf_trace(scenario_name: str, section: dict | None = None) -> dict:
    """The EKF of the comparison's run (with `section` over its fields)
    replayed on the run's samples: per axis the contact samples' rows
    (time after that axis's first contact sample, F, p - p_e, p', the
    estimate before and after the update, the remainder
    -(k - k_hat)(p_e - p_e_hat) of the linearisation at the estimate before
    it, the standard deviations of k and p_e after it), and a summary:
    the final errors and their normalised squared size (NEES, e' P^-1 e: 3
    on average for a consistent filter), the samples that moved the
    estimate and the last one that did, k_hat (p_ss - p_e_hat) at the
    settled press p_ss = p_e + F_d / k against F_d, and whether the replay
    ended where the loop did."""
    scenario, station, logs, summary = comparison_run(scenario_name, "ekf", section)
    estimator = make_estimator(scenario.estimator)
    if not isinstance(estimator, EkfImpedanceEstimator):
        raise ValueError(f"estimator: the trace replays a bare !Ekf (got {type(estimator)})")
    step = int(round(scenario.estimator.period / (logs["time"][1] - logs["time"][0])))
    t, force, state = logs["time"][::step], logs["measured_force"][::step], logs["state"][::step]
    fd = np.asarray(scenario.controller.desired_force, float)
    context = estimator.CreateDefaultContext()
    estimator.GetInputPort("desired_force").FixValue(context, fd)
    touching = np.any(force != 0.0, axis=1).astype(float)
    truth = {key: np.asarray(station.truth[key], float) for key in ("k", "b", "p_e")}
    rows = {i: [] for i in station.axes}
    for n in range(len(force)):
        before = estimator.GetOutputPort("estimate").Eval(context).copy()
        covariances_before = estimator.covariances(context)
        for name, value in (("measured_force", force[n]), ("contact", touching[n:n + 1]),
                            ("measured_state", state[n])):
            estimator.GetInputPort(name).FixValue(context, value)
        context.SetDiscreteState(estimator.EvalUniquePeriodicDiscreteUpdate(context))
        after = estimator.GetOutputPort("estimate").Eval(context).copy()
        covariances = estimator.covariances(context)
        for i in station.axes:
            if force[n, i] == 0.0:
                continue
            k, pe = truth["k"][i], truth["p_e"][i]
            started = bool(rows[i])  # the first contact sample only starts the filter
            rows[i].append({
                "t": float(t[n]), "force": float(force[n, i]), "depth": float(state[n, i] - pe),
                "truth_p_e": float(pe),
                "velocity": float(state[n, 3 + i]),
                "k_before": float(before[i]), "p_e_before": float(before[6 + i]),
                "remainder": (float(-(k - before[i]) * (pe - before[6 + i]))
                              if started else math.nan),
                "b_before": float(before[3 + i]),
                "k": float(after[i]), "b": float(after[3 + i]), "p_e": float(after[6 + i]),
                "k_std": float(math.sqrt(covariances[i][0, 0])),
                "p_e_std": float(math.sqrt(covariances[i][2, 2])),
                # an update changes the covariance; a skipped or discarded one does not
                "updated": started and not np.array_equal(covariances[i],
                                                          covariances_before[i])})
    final = estimator.GetOutputPort("estimate").Eval(context)
    out = {"scenario": scenario_name, "k0": scenario.estimator.z0[0],
           "beta": scenario.sensor.threshold, "axes": {}}
    for i in station.axes:
        r = rows[i]
        t0 = r[0]["t"]
        for row in r:
            row["t"] -= t0
        moved = [j for j in range(1, len(r)) if (r[j]["k"], r[j]["p_e"]) !=
                 (r[j - 1]["k"], r[j - 1]["p_e"])]
        error = np.array([final[i], final[3 + i], final[6 + i]]) - \
            np.array([truth["k"][i], truth["b"][i], truth["p_e"][i]])
        p_ss = truth["p_e"][i] + fd[i] / truth["k"][i]
        x_rows, remainders = rows_solution(r, scenario.estimator)
        out["axes"][i] = {
            "rows_solution": x_rows, "rms_remainder": remainders,
            "rms_force": float(np.sqrt(np.mean([row["force"] ** 2 for row in r
                                                if row["updated"]]))),
            "rows": r, "first_p_e_error": r[0]["p_e"] - truth["p_e"][i],
            "updates": len(moved), "last_update_s": r[moved[-1]]["t"] if moved else None,
            "nees": float(error @ np.linalg.solve(estimator.covariances(context)[i], error)),
            "settled_product": float(final[i] * (p_ss - final[6 + i])), "desired_force": fd[i],
            "errors": {"k_relative": abs(error[0]) / truth["k"][i],
                       "b_relative": abs(error[1]) / abs(truth["b"][i]), "p_e_m": abs(error[2])},
            "truth": {key: float(truth[key][i]) for key in truth}}
    out["matches_loop"] = bool(np.array_equal(
        np.concatenate([final[0:3], final[6:9]]),
        np.concatenate([summary["estimate"]["k"], summary["estimate"]["p_e"]])))
    return out


def rows_solution(rows, config):
    """The least-squares solution of the linear rows the filter took on one
    axis, each linearised where the estimate was before it, H_n = [p - p_e_hat,
    p', -k_hat] and y_n = F - h(x_hat) + H_n x_hat, with the filter's prior
    (the start x0 and diag(initial_covariance)): for a Kalman update of fixed
    rows without process noise this is the filter's estimate, whatever the
    order. Returns (that solution [k, b, p_e], the RMS of the remainders by
    which the truth misses the rows)."""
    start = rows[0]
    x0 = np.array([start["k"], start["b"], start["p_e"]])
    information = np.diag(1.0 / np.asarray(config.initial_covariance, float))
    gradient = information @ x0
    remainders = []
    for r in rows:
        if not r["updated"]:
            continue
        x_hat = np.array([r["k_before"], r["b_before"], r["p_e_before"]])
        h = np.array([r["depth"] + r["truth_p_e"] - x_hat[2], r["velocity"], -x_hat[0]])
        predicted = x_hat[0] * h[0] + x_hat[1] * r["velocity"]
        y = r["force"] - predicted + h @ x_hat
        information += np.outer(h, h) / config.noise_variance
        gradient += h * y / config.noise_variance
        remainders.append(r["remainder"])
    solution = np.linalg.solve(information, gradient)
    return solution.tolist(), float(np.sqrt(np.mean(np.square(remainders))))


def tuned_ekf(scenario_name: str, **change) -> dict:
    """The tuned EKF's fields (campaigns/peer_tuning.yaml) for the scenario,
    with `change` over its relative setting (variant_fields' keys)."""
    base = load_scenario(scenario_name)
    tuned = tuning.load_tuning()["ekf"]
    if tuned is None:
        raise ValueError("campaigns/peer_tuning.yaml: the EKF's tuning kept the defaults; "
                         "there is no tuned setting to change")
    setting = dict(tuned, **change)
    return tuning.variant_fields("ekf", setting, base.estimator.z0[0], base.sensor.threshold)


def settings_table(scenario_names=("paper_sim1", "paper_sim2")) -> list[dict]:
    """Per scenario, the final errors (per axis) of the EKF at the
    comparison's defaults, tuned, tuned and iterated, tuned with 30 beta / k0
    for p_e's initial deviation, tuned with process noise 1 % of P0 per
    sample, started from the true k of the x axis (z0 = [k_x, 0]: the
    unknown, as a diagnostic), and of RLS at its defaults from the
    comparison's prior: {scenario, setting, errors}."""
    rows = []
    for name in scenario_names:
        k_x = load_scenario(name).environment.stiffness[0]
        variants = {
            "EKF, the comparison's defaults": ("ekf", None),
            "EKF, tuned": ("ekf", tuned_ekf(name)),
            "EKF, tuned, iterated (10 iterations)": ("ekf", tuned_ekf(name, iterations=10)),
            "EKF, tuned, p_e deviation 30 beta / k0": ("ekf", tuned_ekf(name, p_e_scale=30.0)),
            "EKF, tuned, process noise 1e-2 P0": ("ekf", tuned_ekf(name, process_scale=1e-2)),
            "EKF, the comparison's defaults, z0 = [true k_x, 0]": ("ekf", {"z0": [k_x, 0.0]}),
            "RLS, the comparison's defaults": ("rls", None)}
        for label, (estimator, section) in variants.items():
            _, _, _, summary = comparison_run(name, estimator, section)
            rows.append({"scenario": name, "setting": label,
                         "errors": run_errors(summary["estimate"], summary["truth"])})
    return rows

