"""The estimators side by side: the paper's BFGS in both modes,
its peers and an offline L-BFGS-B reference, on the same scenarios, noise
levels and seeds.

What runs. For every scenario, estimator and noise level, the scenario with
its `estimator:` and `sensor:` sections overridden (`run_overrides`) runs
through `diagrams.run.simulate` and `diagrams.results.summarize`; each run's
record (`run_task`) keeps, per task axis: the convergence time after
detection (summary's convergence_time_s minus the detection time; None =
never within k 1 %, b 5 %, p_e 0.1 mm to the end of the run), the final
relative errors of k and b, the absolute error of p_e, and the closed
loop's force overshoot and settling time after detection (2 % band) with
that estimator feeding p_fd. The estimator's microseconds per update are
measured once per estimator and scenario (`cost` tasks, through
`campaigns.studies.benchmarks.estimator_update_cost`), not per seed.

Noise levels (NOISE_LEVELS): "0" is the sensor without any random element
(white noise and bias random walk off): deterministic, run once. "sigma"
is the scenario's sensor as configured, with white noise noise_std = sigma
(the UR10 scenarios' own [0.035, 0.035, 0.15] N; the paper's simulations,
noise-free in the paper, get PAPER_SIM_SIGMA = 0.15 N on every axis, the
experiments' force-axis value) and, on the UR10, its bias random walk.
"5sigma" is five times that white noise (the bias walk as configured). The
seeds are the sensor's seed (scenario.sensor.seed = 0 .. seeds - 1).

Estimator settings (ESTIMATORS, `estimator_section`): the scenario's own
estimator section (its z0 and period, and for bfgs its named fields, e.g.
the UR10's force_noise_std; on the point mass every estimator but the
cumulative BFGS samples every WINDOWED_PERIOD), the peers at their defaults, and nothing
retuned per noise level (telling sim 1's windowed BFGS the noise,
force_noise_std = 0.15 N, holds its z axis at the prior). Every estimator
keeps the scenario's estimator.lowpass_cutoff_hz (the UR10 scenarios' 50
Hz, the sensor's low-pass): the BFGS variants filter their regressors
themselves, the peers behind the same filter (systems/regressor_lowpass.py),
so that each is compared on the same data. Hunt-Crossley on
the point-mass scenarios gets smaller excitation thresholds (its defaults
hold sim 1's z axis, which settles within a few samples at 50000 N/m, at
the prior). The EKF keeps the scenario's prior z0 (the paper's): from it
the filter does not converge on the simulations, whatever its settings
(docs/design.md, "The EKF's linearisation"); that is reported, not tuned
away with the truth. The `*_tuned` entries (TUNED) take the settings
campaigns/tuning.py chose on tuning environments apart from these
scenarios (campaigns/peer_tuning.yaml, scaled to each scenario's k0 and
beta); the others are the same estimators at their defaults.

The offline reference (`offline_fit`) has no closed loop: it fits k, b,
p_e of F = k (p - p_e) + b p' with scipy.optimize.minimize(method=
"L-BFGS-B") over the whole contact log (every sample on which the sensor
reads nonzero on that axis) of the bfgs-windowed run of the same scenario,
noise level and seed, its kinematics through the run's regressor low-pass;
its record rides in that run's record. (On the UR10 the log is not the
estimator's samples: the pairs the estimator takes lead the logged ones by
about one plant step, docs/design.md.)

The campaign (`run_comparison`) writes OUT/runs/.../*.json as each task
finishes, atomically, skips tasks whose record exists for the same task
and the same named scenario as loaded (so an interrupted campaign resumes;
the code's version is recorded, in OUT/campaign.json and the table, but a
code change does not invalidate records: use a fresh OUT), runs tasks in
spawned local processes (campaigns.runner.run_jobs), and aggregates
(`aggregate`): median and 90th percentile over seeds and task axes, into a
Markdown table (`markdown`) and figures (`write_figures`); `compare` does
all of it.
"""

from __future__ import annotations


import hashlib
import json
import math
import os
import sys
import time
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterable, Mapping, TextIO

import numpy as np

from campaigns import tuning
from campaigns.studies.benchmarks import estimator_update_cost
from diagrams.results import summarize
from diagrams.run import SimulationError, simulate
from diagrams.scenario import Ekf, PointMass, Ur10, load_scenario
from campaigns.runner import (code_version, count_verdicts, non_finite_signals,
                              one_line_error, read_json, run_jobs, write_json_atomic,
                              write_text_atomic)
from systems.regressor_lowpass import lowpass_series
from systems.thresholded_force_sensor import lowpass_coefficient

SCENARIOS = ("paper_sim1", "paper_sim2", "ur10_aluminium_plate", "ur10_balloon",
             "ur10_balloon_linear", "ur10_aluminium_plate_lagged")

# name: (label, estimator section overrides common to every scenario)
ESTIMATORS = {
    "bfgs_windowed": ("BFGS windowed", {"_tag": "!BfgsWindowed"}),
    "bfgs_windowed_mean": ("BFGS windowed, anchor mean (fit with an intercept)",
                           {"_tag": "!BfgsWindowed", "anchor": "mean"}),
    "bfgs_cumulative": ("BFGS cumulative (whole contact; every scenario's default)",
                        {"_tag": "!BfgsCumulative"}),
    "bfgs_paper_literal": ("BFGS paper_literal (Algorithm 1 as printed)",
                           {"_tag": "!BfgsPaperLiteral"}),
    "rls": ("RLS with forgetting", {"_tag": "!Rls"}),
    # The EKF's previous defaults: the absolute covariances its system's
    # constructor takes (the variant's own defaults are scale-aware, the
    # tuned entry's values).
    "ekf": ("EKF on [k, b, p_e], previous (absolute) defaults",
            {"_tag": "!Ekf", **Ekf.ABSOLUTE}),
    "hunt_crossley": ("Hunt-Crossley (windowed, p_e unknown)", {"_tag": "!HuntCrossley"}),
    "naive": ("naive (p_e = detection position)", {"_tag": "!Naive"}),
    "bfgs_windowed_tuned": ("BFGS windowed, tuned", {"_tag": "!BfgsWindowed"}),
    "rls_tuned": ("RLS with forgetting, tuned", {"_tag": "!Rls"}),
    "ekf_tuned": ("EKF on [k, b, p_e], tuned", {"_tag": "!Ekf"}),
    "hunt_crossley_tuned": ("Hunt-Crossley, tuned", {"_tag": "!HuntCrossley"}),
    "offline_lbfgsb": ("offline L-BFGS-B over the whole log (no loop)", None),
}
# The tuned entries: the estimator whose stored tuning (campaigns/tuning.py,
# campaigns/peer_tuning.yaml) each takes, scaled to the scenario's k0 and beta.
TUNED = {"bfgs_windowed_tuned": "bfgs_windowed", "rls_tuned": "rls", "ekf_tuned": "ekf",
         "hunt_crossley_tuned": "hunt_crossley"}
OFFLINE = "offline_lbfgsb"
OFFLINE_SOURCE = "bfgs_windowed"  # whose run's log the offline reference fits
# The point-mass estimators' period, but the cumulative BFGS's (the scenario's).
WINDOWED_PERIOD = 1e-3
# The summary's "online / offline" rows: every online estimator's median
# final k error over the offline fit's.
RATIO_ROWS = tuple(e for e in ESTIMATORS if e != OFFLINE)

# Peer parameters per (estimator, station) where the defaults do not suit.
PEER_PARAMETERS = {
    # Sim 1's z axis (50000 N/m) moves about 1 mm in all and settles within
    # a few samples: with the defaults (1e-5 m span, 1e-6 m steps, 10
    # samples) the fit never starts on that axis (k held at the prior).
    ("hunt_crossley", "PointMass"): {"min_position_excitation": 1e-6,
                                      "min_position_step": 1e-7, "min_samples": 5},
}

NOISE_LEVELS = {"0": 0.0, "sigma": 1.0, "5sigma": 5.0}
PAPER_SIM_SIGMA = 0.15  # N, every axis of the point-mass scenarios at level "sigma"

SMALL = {  # the CI-size configuration (--small)
    "scenarios": ["paper_sim1"], "seeds": 2, "noise": ["0", "sigma"],
    "scenario_text": {"simulation_duration": 1.1},
}

COMPARISON_VERSION = 1

# The protective stop's limits in every run (see run_overrides).
WIDE_SAFETY = {"max_force": 1.0e6, "max_tip_speed": 100.0, "max_penetration": 10.0}


# -- tasks ------------------------------------------------------------------

@lru_cache(maxsize=None)
def _base(scenario_name):
    return load_scenario(scenario_name)


def sensor_sigma(scenario_name: str) -> list[float]:
    """The white-noise sigma (N, per axis) of level "sigma"."""
    s = _base(scenario_name)
    if isinstance(s.station, Ur10):
        return [float(x) for x in s.sensor.noise_std]
    return [PAPER_SIM_SIGMA] * 3


@lru_cache(maxsize=None)
def _tuned(estimator, k0, beta):
    return tuning.tuned_section(TUNED[estimator], k0, beta)


def estimator_section(estimator: str, scenario_name: str, noise: str) -> dict:
    """The `estimator:` overrides of one entry on one scenario and level."""
    del noise  # no estimator is retuned per noise level (see the module docstring)
    section = dict(ESTIMATORS[estimator][1])
    if estimator in TUNED:
        base = _base(scenario_name)
        section.update(_tuned(estimator, base.estimator.z0[0], base.sensor.threshold))
    if isinstance(_base(scenario_name).station, PointMass) and \
            section["_tag"] != "!BfgsCumulative":
        # The paper scenarios' cumulative BFGS samples every reading (sim 1) or
        # every fifth (sim 2); the others sample every WINDOWED_PERIOD (their
        # per-update cost at sim 2's 20 us would set its run's length).
        section["period"] = WINDOWED_PERIOD
    section.update(PEER_PARAMETERS.get(
        (TUNED.get(estimator, estimator), type(_base(scenario_name).station).__name__), {}))
    return section


def sensor_section(scenario_name: str, noise: str, seed: int) -> dict:
    level = NOISE_LEVELS[noise]
    section = {"noise_std": [level * s for s in sensor_sigma(scenario_name)],
               "seed": int(seed)}
    if level == 0:
        section["bias_walk_std"] = [0.0, 0.0, 0.0]  # no random element at all
    return section


def run_overrides(scenario_name: str, estimator: str, noise: str, seed: int,
                  extra: Mapping | None = None) -> str:
    """The scenario_text (one-line YAML) of one run."""
    import yaml
    over = dict(extra or {})
    # The comparison measures the estimators over whole runs: at 5 sigma the
    # paper's force gains (k_p2 up to 2000) throw the point mass about faster
    # than the protective stop's defaults allow, so the stop is set wide.
    over.setdefault("safety", WIDE_SAFETY)
    over["estimator"] = estimator_section(estimator, scenario_name, noise)
    over["sensor"] = sensor_section(scenario_name, noise, seed)
    return yaml.safe_dump(over, default_flow_style=True, width=100000).strip()


def seeds_of(noise: str, seeds: int) -> list[int]:
    return [0] if NOISE_LEVELS[noise] == 0 else list(range(seeds))


def cost_noise(noises: Iterable[str]) -> str:
    """The level the us/update is measured at: the lowest nonzero one asked
    for (the update cost depends on the noise), else 0."""
    nonzero = [n for n in noises if NOISE_LEVELS[n] > 0]
    return min(nonzero, key=NOISE_LEVELS.get) if nonzero else "0"


def seeds_for(seeds: int | Mapping[str, int], scenario: str) -> int:
    """seeds: an int, or {scenario: int} (with "default")."""
    return seeds if isinstance(seeds, int) else seeds.get(scenario, seeds["default"])


def make_tasks(scenarios: Iterable[str], estimators: Iterable[str], noises: Iterable[str],
               seeds: int | Mapping[str, int], extra: Mapping | None = None) -> list[dict]:
    """Every task of a campaign, as JSON-able dicts with their record path.
    seeds: per noisy level, an int or {scenario: int, "default": int}."""
    online = [e for e in estimators if e != OFFLINE]
    if OFFLINE in estimators and OFFLINE_SOURCE not in online:
        online.append(OFFLINE_SOURCE)  # its runs carry the offline fits
    tasks = []
    for sc in scenarios:
        # The named scenario as loaded (scenarios.yaml and the schema's
        # defaults): a record of an older version of it is not reused.
        base = hashlib.sha256(repr(_base(sc)).encode()).hexdigest()[:16]
        for est in online:
            for noise in noises:
                for seed in seeds_of(noise, seeds_for(seeds, sc)):
                    tasks.append({
                        "kind": "run", "scenario": sc, "base": base, "estimator": est,
                        "noise": noise,
                        "seed": seed, "offline": est == OFFLINE_SOURCE and OFFLINE in estimators,
                        "text": run_overrides(sc, est, noise, seed, extra),
                        "path": f"runs/{sc}/{est}/{noise}/seed_{seed:03d}.json"})
            noise = cost_noise(noises)
            tasks.append({"kind": "cost", "scenario": sc, "base": base, "estimator": est,
                          "noise": noise,
                          "seed": 0, "offline": False,
                          "text": run_overrides(sc, est, noise, 0, extra),
                          "path": f"runs/{sc}/{est}/cost.json"})
    # The slow ones first, so that the pool's tail is short.
    slow = {"paper_sim2": 0, "ur10_balloon": 1}
    tasks.sort(key=lambda t: (slow.get(t["scenario"], 2), t["kind"] != "cost"))
    return tasks


# -- one task ------------------------------------------------------------------

def _f(x):
    return None if x is None or not math.isfinite(x) else float(x)


def _after(t, t0):
    return None if t is None or t0 is None else float(t - t0)


def run_errors(estimate: Mapping, truth: Mapping) -> dict[str, list]:
    """Per axis: |k - k_true| / k_true, |b - b_true| / b_true, |p_e - p_e_true| (m)."""
    k, b, pe = (np.asarray(estimate[key], float) for key in ("k", "b", "p_e"))
    kt, bt, pet = (np.asarray(truth[key], float) for key in ("k", "b", "p_e"))
    with np.errstate(all="ignore"):
        return {"k_relative": [_f(v) for v in np.abs(k - kt) / kt],
                "b_relative": [_f(v) for v in np.abs(b - bt) / np.maximum(np.abs(bt), 1e-12)],
                "p_e_m": [_f(v) for v in np.abs(pe - pet)]}


def offline_fit(force: Any, position: Any, velocity: Any, k0: float, b0: float,
                lowpass_alpha: float = 0.0) -> dict | None:
    """Fit F = k (p - p_e) + b p' by L-BFGS-B over every sample where the
    force reads nonzero (and finite). Returns {k, b, p_e, samples, success,
    message, iterations, rms_residual, wall_time_s}, or None with fewer
    than three samples.

    With lowpass_alpha > 0 (the filter's coefficient at the log's period,
    lowpass_coefficient) position and velocity first pass through the
    regressor low-pass the online estimators use (lowpass_series, over the
    whole log: free motion too, every sample whose force, position and
    velocity are finite), so that a force read through the sensor's
    low-pass is fitted against the same filter of the kinematics.

    Start: the online estimators' prior (k0, b0) and p_e at the first
    contact sample (what they know at detection). Variables: k, b and
    d = p_e - p_first (p_first: the first contact sample's position), each
    scaled by the square root of its diagonal of the cost's Hessian at the
    start (k by the RMS of p - p_first, b by the RMS of p', d by k0): they
    differ by orders of magnitude. Bounds: k >= 1e-6 k0, b >= 0. The cost
    is half the sum of squared residuals over the sum of squared forces;
    it and its gradient are evaluated from the log's moments (sums of
    products of F, p - p_first, p' and 1), which is the same sum of squares
    at a cost independent of the log's length (sim 2 logs 150000 samples)."""
    from scipy.optimize import minimize
    f, p, v = (np.asarray(a, float) for a in (force, position, velocity))
    if lowpass_alpha > 0.0:
        finite = np.isfinite(f) & np.isfinite(p) & np.isfinite(v)
        p, v = (lowpass_series(a, lowpass_alpha, finite) for a in (p, v))
    use = (f != 0.0) & np.isfinite(f) & np.isfinite(p) & np.isfinite(v)
    f, p, v = f[use], p[use], v[use]
    if len(f) < 3:
        return None
    started = time.perf_counter()
    p_first = p[0]
    u = np.column_stack([p - p_first, v, np.ones(len(f))])
    # F ~ u . theta with theta = (k, b, -k d).
    norm = float(np.dot(f, f)) or 1.0
    suu, suf = u.T @ u / norm, u.T @ f / norm
    s = np.array([1.0 / max(math.sqrt(suu[0, 0]), 1e-300),
                  1.0 / max(math.sqrt(suu[1, 1]), 1e-300),
                  1.0 / max(float(k0) * math.sqrt(suu[2, 2]), 1e-300)])  # (k, b, d) = s x

    def cost(x):
        k, b, d = s * x
        theta = np.array([k, b, -k * d])
        g = suu @ theta - suf  # d cost / d theta
        j = 0.5 - theta @ suf + 0.5 * theta @ suu @ theta
        return j, s * np.array([g[0] - d * g[2], g[1], -k * g[2]])

    x0 = np.array([k0, b0, 0.0]) / s
    res = minimize(cost, x0, jac=True, method="L-BFGS-B",
                   bounds=[(1e-6 * k0 / s[0], None), (0.0, None), (None, None)],
                   options={"maxiter": 20000, "maxfun": 40000, "ftol": 1e-15,
                            "gtol": 1e-10, "maxcor": 20})
    k, b, d = s * res.x
    r = f - k * (p - p_first - d) - b * v
    return {"k": float(k), "b": float(b), "p_e": float(p_first + d), "samples": int(len(f)),
            "success": bool(res.success), "message": str(res.message),
            "iterations": int(res.nit), "rms_residual": float(math.sqrt(np.mean(r ** 2))),
            "scaled_gradient_norm": float(np.linalg.norm(res.jac)),
            "wall_time_s": time.perf_counter() - started}


def offline_reference(logs: Mapping, axes: Iterable[int], scenario: Any) -> dict:
    """offline_fit on each task axis of a run's log, its kinematics through
    the run's estimator's regressor low-pass (estimator.lowpass_cutoff_hz,
    at the log's period) when it has one."""
    fits = []
    n = logs["state"].shape[1] // 2
    alpha = lowpass_coefficient(scenario.estimator.lowpass_cutoff_hz, scenario.log_period)
    for i in axes:
        fits.append(offline_fit(logs["measured_force"][:, i], logs["state"][:, i],
                                logs["state"][:, n + i], scenario.estimator.z0[0],
                                scenario.estimator.z0[1], alpha))
    if any(fit is None for fit in fits):
        return {"status": "no contact data", "fits": fits}
    return {"status": "ok", "fits": fits,
            "estimate": {key: [fit[key] for fit in fits] for key in ("k", "b", "p_e")},
            "wall_time_s": sum(fit["wall_time_s"] for fit in fits)}


def run_task(task: Mapping) -> dict:
    """Run one task; returns its record (JSON-able; never raises: an
    exception is a crash record with its one-line error)."""
    started = time.perf_counter()
    record = {"task": task, "status": "crash"}
    try:
        scenario = load_scenario(task["scenario"], task["text"])
        if task["kind"] == "cost":
            record.update(estimator_update_cost(scenario))
            record["status"] = "ok"
        else:
            record.update(_run(scenario, task))
    except Exception as e:  # noqa: BLE001 - a crash is a result
        record.update({"status": "crash", "error": one_line_error(e)})
        if isinstance(e, VerdictError):
            record["verdict"] = e.verdict
    record["wall_time_s"] = time.perf_counter() - started
    return record


class VerdictError(RuntimeError):
    """A run that could not go on (diverged, solver failure), with its verdict."""

    def __init__(self, verdict: str, message: str):
        super().__init__(message)
        self.verdict = verdict


def _run(scenario, task):
    try:
        station, logs, wall = simulate(scenario)
    except SimulationError as e:  # a crash record that keeps the run's verdict
        raise VerdictError(e.verdict, str(e)) from None
    s = summarize(scenario, task["scenario"], logs, wall, station.axes, station.truth)
    det = s["detection_time_s"][0]
    finite = not non_finite_signals(logs, ["measured_force"])  # NaN readings: dropouts
    out = {
        "status": "ok" if finite else "non-finite",
        "verdict": s["verdict"],
        "axes": s["axes"],
        "detection_time_s": det,
        "truth": {key: s["truth"][key] for key in ("k", "b", "p_e")},
        "estimate": s["estimate"],
        "errors": run_errors(s["estimate"], s["truth"]),
        "convergence_after_detection_s": [_after(c, det) for c in s["convergence_time_s"]],
        "force_overshoot": s["force_overshoot"],
        "settling_after_detection_s": [_after(c, det) for c in s["force_settling_time_s"]],
        "force_final": s["force_final"],
        "force_desired": s["force_desired"],
        "reading_drops": s["reading_drops"],
        "sim_wall_time_s": wall,
    }
    if task.get("offline"):
        ref = offline_reference(logs, station.axes, scenario)
        if ref["status"] == "ok":
            ref["errors"] = run_errors(ref["estimate"], s["truth"])
        out["offline"] = ref
    return out


# -- the campaign ------------------------------------------------------------------

def read_record(out: str | os.PathLike, task: Mapping) -> dict | None:
    """The recorded result of this very task, or None (missing, unreadable
    or of another task: another configuration in the same directory)."""
    record = read_json(Path(out) / task["path"])
    return record if isinstance(record, dict) and record.get("task") == task else None


def _describe(record):
    t = record["task"]
    head = f"{t['scenario']} {t['estimator']} noise {t['noise']} seed {t['seed']}"
    if t["kind"] == "cost":
        head = f"{t['scenario']} {t['estimator']} us/update"
        if record["status"] == "ok":
            return f"{head}: {record['median_us']:.1f} us median"
    if record["status"] == "crash":
        return f"{head}: crash ({record.get('error')})"
    if t["kind"] == "run":
        e = record["errors"]

        def worst(key):
            return max((x for x in e[key] if x is not None), default=float("nan"))
        return (f"{head}: {record['status']} (k {100 * worst('k_relative'):.2f} %, "
                f"b {100 * worst('b_relative'):.1f} %, p_e {1e3 * worst('p_e_m'):.3f} mm)")
    return f"{head}: {record['status']}"


def run_comparison(out_dir: str | os.PathLike, scenarios: Iterable[str] = SCENARIOS,
                   estimators: Iterable[str] = tuple(ESTIMATORS),
                   noises: Iterable[str] = tuple(NOISE_LEVELS),
                   seeds: int | Mapping[str, int] = 20, workers: int = 2,
                   extra: Mapping | None = None, progress: TextIO | None = sys.stderr
                   ) -> tuple[list[dict], dict]:
    """Run (or resume) the campaign into out_dir; returns (records, info)."""
    started = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tasks = make_tasks(scenarios, estimators, noises, seeds, extra)
    tasks_path = out / "tasks.json"
    write_json_atomic(tasks_path, {"version": COMPARISON_VERSION, "tasks": tasks})
    records, pending = {}, []
    for i, task in enumerate(tasks):
        r = read_record(out, task)
        if r is not None:
            records[i] = r
        else:
            pending.append(i)
    if progress is not None and records:
        progress.write(f"resuming: {len(records)} of {len(tasks)} tasks already in {out}\n")
    resumed = len(records)

    def finished(i, record):
        write_json_atomic(out / tasks[i]["path"], record)
        records[i] = record
        if progress is not None:
            done, ran = len(records), len(records) - resumed
            elapsed = time.perf_counter() - started
            eta = elapsed / ran * (len(tasks) - done) if ran else 0.0
            progress.write(f"[{done}/{len(tasks)}] {_describe(record)} "
                           f"{record['wall_time_s']:.1f} s | elapsed {elapsed:.0f} s, "
                           f"eta {eta:.0f} s\n")
            progress.flush()

    def crashed(i, e):
        finished(i, {"task": tasks[i], "status": "crash", "error": one_line_error(e),
                     "wall_time_s": 0.0})

    digest = hashlib.sha256(json.dumps(tasks, sort_keys=True).encode()).hexdigest()
    previous = read_json(out / "campaign.json")
    # Earlier invocations whose records this one reuses (an interrupted
    # campaign, or one extended with more seeds): their wall times count.
    code = code_version()
    history = []
    if previous and resumed:
        history = previous.get("invocations") or [
            {key: previous.get(key) for key in ("date", "tasks", "ran", "resumed",
                                                 "wall_time_s", "complete")}]

    def info(complete):
        wall = time.perf_counter() - started
        now = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "code": code,
               "tasks": len(tasks),
               "ran": len(records) - resumed, "resumed": resumed, "wall_time_s": wall,
               "complete": complete, "workers": workers}
        result = dict(now, recorded=len(records), digest=digest,
                      invocations=history + [now],
                      campaign_wall_time_s=sum(h["wall_time_s"] for h in history) + wall)
        write_json_atomic(out / "campaign.json", result)
        return result

    try:
        run_jobs(run_task, {i: (tasks[i],) for i in pending}, finished, crashed, workers)
    except BaseException:
        info(False)  # the wall time so far, carried into the resumed run
        raise
    return [records[i] for i in range(len(tasks))], info(True)


# -- aggregation -----------------------------------------------------------------

def _stats(values):
    """median and p90 of values where None is "never" (+inf): a percentile
    that falls on a never is None; n counts the finite ones."""
    v = np.array([math.inf if x is None else x for x in values], float)
    if v.size == 0:
        return {"median": None, "p90": None, "max": None, "n": 0, "of": 0}
    big = np.where(np.isinf(v), 1e300, v)
    med, p90, top = np.percentile(big, [50, 90, 100])
    return {"median": None if med >= 1e299 else float(med),
            "p90": None if p90 >= 1e299 else float(p90),
            "max": None if top >= 1e299 else float(top),
            "n": int(np.isfinite(v).sum()), "of": int(v.size)}


def aggregate(records: Iterable[Mapping]) -> dict[tuple, dict]:
    """{(scenario, estimator, noise): row}, rows with the pooled statistics
    over seeds and task axes, the us/update per (scenario, estimator)."""
    runs, costs = {}, {}
    for r in records:
        t = r["task"]
        if t["kind"] == "cost":
            costs[(t["scenario"], t["estimator"])] = r
            continue
        runs.setdefault((t["scenario"], t["estimator"], t["noise"]), []).append(r)
        if t.get("offline"):
            runs.setdefault((t["scenario"], OFFLINE, t["noise"]), []).append(r)
    rows = {}
    for (sc, est, noise), group in runs.items():
        ok = [r for r in group if r["status"] != "crash"]
        row = {"runs": len(group), "crashes": len(group) - len(ok),
               "non_finite": sum(r["status"] == "non-finite" for r in ok)}
        if est == OFFLINE:
            fits = [r["offline"] for r in ok if r.get("offline", {}).get("status") == "ok"]
            row["fit_failures"] = len(ok) - len(fits)
            for key in ("k_relative", "b_relative", "p_e_m"):
                row[key] = _stats([x for f in fits for x in f["errors"][key]])
            row["fit_wall_time_s"] = _stats([f["wall_time_s"] for f in fits])
            row["lbfgsb_fits"] = sum(len(f["fits"]) for f in fits)
            row["lbfgsb_not_converged"] = sum(not fit["success"] for f in fits
                                              for fit in f["fits"])
        else:
            row["verdicts"] = count_verdicts(group)
            for key in ("k_relative", "b_relative", "p_e_m"):
                row[key] = _stats([x for r in ok for x in r["errors"][key]])
            for key in ("convergence_after_detection_s", "force_overshoot",
                        "settling_after_detection_s"):
                row[key] = _stats([x for r in ok for x in r[key]])
            row["contact_losses"] = sum(sum(r["reading_drops"]) for r in ok)
            row["k_within_3_std"] = _coverage(ok)
            cost = costs.get((sc, est))
            row["us_per_update"] = ({"median": cost["median_us"], "p90": cost["p90_us"],
                                     "noise": cost["task"]["noise"]}
                                    if cost and cost["status"] == "ok" else None)
        rows[(sc, est, noise)] = row
    return rows


def _coverage(records: Iterable[Mapping]) -> dict:
    """How often the truth lies within three of the estimator's own standard
    errors of its final k: {"inside", "of"} over the records' axes that
    report one (a Gaussian error puts 99.7 % inside)."""
    inside = of = 0
    for r in records:
        stds = r["estimate"].get("k_std") or []
        for k, kt, std in zip(r["estimate"]["k"], r["truth"]["k"], stds):
            if std is None or not math.isfinite(std):
                continue
            of += 1
            inside += abs(k - kt) <= 3.0 * std
    return {"inside": inside, "of": of}


# -- the table -------------------------------------------------------------------

NOISE_LABELS = {"0": "0", "sigma": "σ", "5sigma": "5σ"}


def _pair(st, scale, digits=3, never="never"):
    if st is None or st["of"] == 0:
        return "-"

    def one(x):
        return never if x is None else f"{scale * x:.{digits}g}"
    return f"{one(st['median'])} / {one(st['p90'])}"


def _flow(data):
    import yaml
    return yaml.safe_dump(data, default_flow_style=True, width=100000).strip()


def _sigma_text(sc):
    s = sensor_sigma(sc)
    return (f"{s[0]:g} N per axis" if len(set(s)) == 1
            else "[" + ", ".join(f"{x:g}" for x in s) + "] N (x, y, z)")


def summary_markdown(rows: Mapping, config: Mapping, noise: str = "sigma") -> list[str]:
    """The summary: per estimator (rows) and scenario (columns), the final k
    error in % and p_e error in mm at one noise level, median / p90, and
    each online estimator's median k error over the offline fit's. An
    estimator run both at its defaults and tuned appears tuned (each
    scenario's own table has both)."""
    if noise not in config["noise"]:
        return []
    estimators = [e for e in config["estimators"]
                  if not any(TUNED[t] == e for t in TUNED if t in config["estimators"])]
    scenarios = [sc for sc in config["scenarios"]
                 if any((sc, e, noise) in rows for e in estimators)]
    lines = [f"## Summary at noise {NOISE_LABELS[noise]}: k error [%] ; p_e error [mm] "
             "(median / p90 over seeds and axes)", "",
             "| estimator | " + " | ".join(f"`{sc}`" for sc in scenarios) + " |",
             "|---|" + "---|" * len(scenarios)]
    for est in estimators:
        cells = []
        for sc in scenarios:
            row = rows.get((sc, est, noise))
            cells.append("-" if row is None else
                         f"{_pair(row['k_relative'], 100, 2)} ; {_pair(row['p_e_m'], 1e3, 2)}")
        lines.append(f"| {ESTIMATORS[est][0]} | " + " | ".join(cells) + " |")
    for est in (e for e in RATIO_ROWS if e in estimators):
        if OFFLINE not in config["estimators"]:
            break
        cells = []
        for sc in scenarios:
            ratio = _ratio(rows, sc, est, noise)
            cells.append("-" if ratio is None else f"{ratio:.2g}")
        lines.append(f"| online / offline, k: {ESTIMATORS[est][0]} | " + " | ".join(cells)
                     + " |")
    return lines + [""]


# The level-0 targets (`targets_markdown`): the scenarios, and per tuned
# peer the models it holds (a scenario's contact law: Kelvin-Voigt on the
# point mass, the plate and the linear balloon).
TARGET_SCENARIOS = ("paper_sim1", "paper_sim2", "ur10_aluminium_plate", "ur10_balloon_linear")
TARGET_K, TARGET_P_E = 0.01, 1e-4  # relative, m
TARGET_PEERS = ("rls_tuned", "ekf_tuned", "hunt_crossley_tuned")
WHOLE_CONTACT = "bfgs_cumulative"


def _worst(row, key):
    st = row.get(key) if row else None
    return None if not st or st["of"] == 0 else (st["max"] if st["max"] is not None
                                                   else math.inf)


def targets_markdown(rows: Mapping, config: Mapping) -> list[str]:
    """The level-0 targets, from the rows: per target scenario run, each
    tuned peer's worst axis against k within 1 % and p_e within 0.1 mm
    (all of them Kelvin-Voigt environments, the class RLS and the EKF
    model and Hunt-Crossley contains), with its worst k and p_e errors."""
    scenarios = [sc for sc in TARGET_SCENARIOS if sc in config["scenarios"]]
    peers = [e for e in TARGET_PEERS if e in config["estimators"]]
    if "0" not in config["noise"] or not scenarios or not peers:
        return []
    lines = [f"## Level 0: the tuned peers against k within {100 * TARGET_K:g} % and p_e "
             f"within {1e3 * TARGET_P_E:g} mm", "",
             "Worst axis of the level-0 run: k error [%] ; p_e error [mm]; *yes* where both "
             "are within the band (every environment here is Kelvin-Voigt, the model RLS and "
             "the EKF fit and Hunt-Crossley's with n = 1). docs/design.md (\"The tuned peers "
             "at level 0\") gives the measured reason of each *no*.", "",
             "| estimator | " + " | ".join(f"`{sc}`" for sc in scenarios) + " |",
             "|---|" + "---|" * len(scenarios)]
    for est in peers:
        cells = []
        for sc in scenarios:
            row = rows.get((sc, est, "0"))
            k, pe = _worst(row, "k_relative"), _worst(row, "p_e_m")
            if k is None or pe is None:
                cells.append("-")
                continue
            ok = k <= TARGET_K and pe <= TARGET_P_E
            cells.append(f"{'yes' if ok else 'no'}: {100 * k:.3g} ; {1e3 * pe:.3g}")
        lines.append(f"| {ESTIMATORS[est][0]} | " + " | ".join(cells) + " |")
    return lines + [""]


def _ratio(rows, sc, est, noise):
    online, offline = rows.get((sc, est, noise)), rows.get((sc, OFFLINE, noise))
    if online and offline and online["k_relative"] and offline["k_relative"]:
        a, b = online["k_relative"]["median"], offline["k_relative"]["median"]
        return a / b if a is not None and b else None
    return None


def offline_claim_markdown(rows: Mapping, config: Mapping, noise: str = "sigma") -> list[str]:
    """What the summary's ratios say of the whole-contact BFGS fit against
    the offline fit and against the tuned peers at one noise level, written
    from the rows: where its median k error is within the offline fit's,
    and which estimator matches or beats it (a median k error at most its)."""
    if noise not in config["noise"] or OFFLINE not in config["estimators"] \
            or WHOLE_CONTACT not in config["estimators"]:
        return []
    scenarios = [sc for sc in config["scenarios"] if _ratio(rows, sc, WHOLE_CONTACT, noise)]
    if not scenarios:
        return []
    summary = [e for e in config["estimators"]
               if e not in (OFFLINE, WHOLE_CONTACT)
               and not any(TUNED[t] == e for t in TUNED if t in config["estimators"])]
    within = [sc for sc in scenarios if _ratio(rows, sc, WHOLE_CONTACT, noise) <= 1.0]
    beyond = [sc for sc in scenarios if sc not in within]
    label = ESTIMATORS[WHOLE_CONTACT][0].split(" (")[0]
    text = (f"**The whole-contact fit against the offline fit, at {NOISE_LABELS[noise]}.** "
            f"{label}'s median final k error over the offline fit's (the summary's ratio): "
            + ", ".join(f"`{sc}` {_ratio(rows, sc, WHOLE_CONTACT, noise):.2g}"
                        for sc in scenarios) + ". ")
    text += ((f"It ends within the offline fit's error on "
              + ", ".join(f"`{sc}`" for sc in within) + "" if within else
              "It ends within the offline fit's error on none")
             + ((("; farther on " if within else ", farther on every one: ")
                 + ", ".join(f"`{sc}`" for sc in beyond)) if beyond else "") + ". ")
    rivals = []
    for sc in scenarios:
        own = rows[(sc, WHOLE_CONTACT, noise)]["k_relative"]["median"]
        better = [e for e in summary if rows.get((sc, e, noise))
                  and rows[(sc, e, noise)]["k_relative"]["median"] is not None
                  and rows[(sc, e, noise)]["k_relative"]["median"] <= own]
        if better:
            rivals.append(f"on `{sc}` " + ", ".join(
                f"{ESTIMATORS[e][0]} ({100 * rows[(sc, e, noise)]['k_relative']['median']:.2g} "
                f"% against {100 * own:.2g} %)" for e in better))
    text += ("Online estimators whose median k error matches or beats it: "
             + "; ".join(rivals) + "." if rivals else
             "No other online estimator, tuned peers included, matches or beats its median "
             "k error on any of these scenarios.")
    return [text, ""]


def _ekf_converged_text(rows, config):
    """How many task axes the EKF rows converged on at level 0, from the rows."""
    ekf = [e for e in ("ekf", "ekf_tuned") if e in config["estimators"]]
    got = {e: [rows[(sc, e, "0")]["convergence_after_detection_s"] for sc in
               config["scenarios"] if (sc, e, "0") in rows] for e in ekf}
    got = {e: v for e, v in got.items() if v}
    if not got:
        return ""
    return ": at level 0 it converged on " + ", ".join(
        f"{sum(c['n'] for c in v)} of {sum(c['of'] for c in v)} task axes "
        f"({'tuned' if e in TUNED else 'previous defaults'})"
        for e, v in got.items())


def markdown(rows: Mapping, config: Mapping, info: Mapping, command: str) -> str:
    """The Markdown document of a campaign's aggregate (every number from
    the records)."""
    lines = ["# Estimators side by side", "",
             f"Generated by `{command}`; every number below is measured by that command "
             "(campaigns/comparison.py describes the runs).", ""]
    seeds = config["seeds"]
    per = sorted({seeds_for(seeds, sc) for sc in config["scenarios"]}, reverse=True)
    if len(per) == 1:
        n = per[0]
        seed_text = f"{n} seed{'s' if n != 1 else ''} (sensor seeds 0..{n - 1})"
    else:
        seed_text = "; ".join(f"`{sc}` {seeds_for(seeds, sc)} seeds"
                              for sc in config["scenarios"]) + " (sensor seeds 0..N-1)"
    lines += [
        "**What was run.** Scenarios: " + ", ".join(f"`{s}`" for s in config["scenarios"])
        + (f" (overridden by `{_flow(config['scenario_text'])}`)"
           if config.get("scenario_text") else "")
        + ". Noise levels: " + ", ".join(NOISE_LABELS[n] for n in config["noise"])
        + f"; level 0 once (deterministic: white noise and bias walk off), the others over "
        f"{seed_text} each. "
        "σ is the sensor's white noise: " + "; ".join(
            f"`{sc}` {_sigma_text(sc)}" for sc in config["scenarios"])
        + " (the paper's simulations are noise-free; they get the experiments' force-axis "
        f"{PAPER_SIM_SIGMA:g} N on every axis)."
        + (" At σ the UR10 sensor is the scenario's own (with its bias random walk); at 5σ "
           "its white noise is five times as large. Its deterministic imperfections "
           "(low-pass, quantum, range) are on at every level."
           if any(isinstance(_base(sc).station, Ur10) for sc in config["scenarios"]) else "")
        + " The bfgs estimator runs with its defaults for options the scenarios do not set.",
        "",
        f"Wall time: {info['campaign_wall_time_s']:.0f} s for {info['tasks']} tasks "
        f"({info['runs']} closed-loop runs and {info['cost_tasks']} us/update measurements) "
        f"on {info['workers']} worker processes"
        + ("" if len(info["invocations"]) < 2 else ", over {} invocations of the command "
           "({})".format(len(info["invocations"]), "; ".join(
               f"{h['date']}: {h['ran']} tasks run, {h['resumed']} reused, "
               f"code {h.get('code')}, "
               f"{h['wall_time_s']:.0f} s" for h in info["invocations"])))
        + ("" if not info["invocations"][0].get("resumed") else
           " ({} of the tasks reused from interrupted invocations before them, whose time is "
           "not counted)".format(info["invocations"][0]["resumed"]))
        + "; code: commit " + ", ".join(dict.fromkeys(
            h.get("code") or "unknown" for h in info["invocations"] if h.get("ran")
        ) or [info.get("code") or "unknown"]) + f"; generated {info['date']}.",
        "",
        "**Columns.** Statistics are *median / 90th percentile* over seeds and task axes "
        "(x, y, z on the simulations; the task z axis on the UR10), on the final values "
        "of the run. *converged*: axes whose estimate ends within k 1 %, b 5 % and p_e "
        "0.1 mm of the truth and stays there; *t_conv*: the time after detection from "
        "which it stays there (`never` where the percentile falls on an axis that did not "
        "converge). *overshoot* (% of F_d) and *settling* (into the 2 % band, after "
        "detection) are the closed loop's when that estimator feeds p_fd. *k within 3 s.e.*: "
        "the axes whose final k is within three of the estimator's own standard errors of "
        "the truth, of those that report one (99.7 % for an honest Gaussian error). "
        "*us/update*: one "
        "3-axis update of the estimator alone on a run's contact samples (median, p90; "
        "measured once per estimator and scenario, on the seed-0 run at the noise level "
        "named in parentheses; the machine is shared, so these vary by up to 50 %). "
        "The offline L-BFGS-B reference has no closed loop: it fits k, b, p_e on the log "
        "of the bfgs-windowed run of the same scenario, noise and seed, so its t_conv, "
        "overshoot and settling are n/a; its last column is its fit's wall time per run.",
        "",
        "**Estimator settings.** Each scenario's own estimator section (z0, period; for "
        "bfgs its named fields, e.g. the UR10's force_noise_std 0.15 N), the same at every "
        "noise level. The untuned peers at their previous defaults: the variants' own "
        "defaults, but the EKF's covariances, whose variant defaults are now scale-aware "
        "(the tuned row's values, diagrams/scenario.py `Ekf`), given as the absolute "
        + ", ".join(f"{k} = {v}" for k, v in Ekf.ABSOLUTE.items())
        + "; Hunt-Crossley on the simulations with "
        + ", ".join(f"{k} = {v:g}" for k, v in PEER_PARAMETERS[
            ("hunt_crossley", "PointMass")].items())
        + "; everything else at its default. Every estimator (the offline fit too) takes "
        "the scenario's `estimator.lowpass_cutoff_hz` (the UR10's 50 Hz, the sensor's "
        "low-pass): the BFGS rows filter their own regressors, the peers' pass through the "
        "same filter (`systems/regressor_lowpass.py`). The *tuned* rows take the settings "
        "`scripts/tune_peers.py` chose by a grid search on tuning environments apart from "
        "these scenarios (`campaigns/peer_tuning.yaml`, `campaigns/tuning.py`), scaled to "
        "each scenario's k0 and beta: "
        + "; ".join(f"{ESTIMATORS[t][0]}: " + (_flow(tuning.load_tuning()[TUNED[t]])
                                               if tuning.load_tuning()[TUNED[t]]
                                               else "its defaults (no grid point scored "
                                                    "better)")
                    for t in TUNED if t in config["estimators"])
        + ". The EKF starts from the scenario's prior z0 ("
        + ", ".join(f"`{sc}` {_base(sc).estimator.z0}" for sc in config["scenarios"])
        + "), not from the truth" + _ekf_converged_text(rows, config)
        + " (docs/design.md, \"The EKF's linearisation\": its first updates are linearised "
        "where the neglected term exceeds the force, and the settled press then constrains "
        "only k (p - p_e) = F_d).", ""]
    lines += summary_markdown(rows, config)
    lines += offline_claim_markdown(rows, config)
    lines += targets_markdown(rows, config)
    for sc in config["scenarios"]:
        lines += [f"## {sc}", "",
                  "| noise | estimator | runs | converged | t_conv [ms] | k error [%] | "
                  "b error [%] | p_e error [mm] | k within 3 s.e. | overshoot [%] | "
                  "settling [ms] | us/update |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for noise in config["noise"]:
            for est in config["estimators"]:
                row = rows.get((sc, est, noise))
                if row is None:
                    continue
                unsettled = [f"{n} {v.replace('_', ' ')}" for v, n in
                             row.get("verdicts", {}).items() if v != "settled"]
                runs = f"{row['runs']}" + (f" ({', '.join(unsettled)})" if unsettled else "")
                errs = [_pair(row[k], s) for k, s in (("k_relative", 100),
                                                       ("b_relative", 100), ("p_e_m", 1e3))]
                if est == OFFLINE:
                    fit = row["fit_wall_time_s"]
                    note = "" if not row["lbfgsb_not_converged"] else (
                        f" ({row['lbfgsb_not_converged']} of {row['lbfgsb_fits']} axis fits "
                        "ended on the line search's stop, not the convergence test)")
                    cells = ["n/a", "n/a", *errs, "n/a", "n/a", "n/a",
                             f"n/a; fit {_pair(fit, 1e3)} ms{note}"]
                else:
                    c = row["convergence_after_detection_s"]
                    us = row["us_per_update"]
                    cover = row.get("k_within_3_std") or {"of": 0}
                    cells = [f"{c['n']}/{c['of']}", _pair(c, 1e3), *errs,
                             f"{cover['inside']}/{cover['of']}" if cover["of"] else "-",
                             _pair(row["force_overshoot"], 100),
                             _pair(row["settling_after_detection_s"], 1e3),
                             f"{us['median']:.0f} / {us['p90']:.0f} "
                             f"({NOISE_LABELS[us['noise']]})" if us else "-"]
                lines.append(f"| {NOISE_LABELS[noise]} | {ESTIMATORS[est][0]} | {runs} | "
                             + " | ".join(cells) + " |")
        lines.append("")
    if info.get("figures"):
        lines += ["## Figures", ""] + [f"![{Path(p).stem}]({p})" for p in info["figures"]]
        lines.append("")
    return "\n".join(lines)


# -- figures ----------------------------------------------------------------------

def write_figures(rows: Mapping, config: Mapping, fig_dir: str | os.PathLike) -> list[Path]:
    """comparison_errors.png (k, b, p_e errors) and comparison_convergence.png
    (t_conv, overshoot, settling): per scenario, per estimator, per noise
    level, the median as a marker and the 90th percentile as the bar's end.
    Returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig_dir = Path(fig_dir)
    fig_dir.mkdir(parents=True, exist_ok=True)
    scen, ests, noises = config["scenarios"], config["estimators"], config["noise"]
    colors = {"0": "tab:blue", "sigma": "tab:orange", "5sigma": "tab:red"}
    paths = []

    def panel(ax, key, scale, entries, floor):
        for j, noise in enumerate(noises):
            xs, med, p90, never = [], [], [], []
            for i, est in enumerate(entries):
                row = rows.get((sc, est, noise))
                st = row.get(key) if row else None
                if not st or st["of"] == 0:
                    continue
                x = i + (j - (len(noises) - 1) / 2) * 0.25
                if st["median"] is None:
                    never.append(x)
                    continue
                xs.append(x)
                med.append(max(scale * st["median"], floor))
                p90.append(max(scale * st["p90"], floor) if st["p90"] is not None else np.nan)
            ax.vlines(xs, med, [p if np.isfinite(p) else m for p, m in zip(p90, med)],
                      color=colors[noise], lw=2)
            ax.plot(xs, med, "o", color=colors[noise], ms=4,
                    label=f"noise {NOISE_LABELS[noise]}")
            ax.plot(xs, [p for p in p90], "_", color=colors[noise], ms=8)
            if never:
                ax.plot(never, [floor] * len(never), "x", color=colors[noise], ms=7)
        ax.set_yscale("log")
        ax.set_xticks(range(len(entries)))
        ax.set_xticklabels(entries, rotation=60, ha="right", fontsize=7)
        ax.grid(True, which="major", axis="y", alpha=0.3)

    for name, metrics, entries in (
            ("comparison_errors.png", (("k_relative", 100, "k error [%]", 1e-4),
                                       ("b_relative", 100, "b error [%]", 1e-3),
                                       ("p_e_m", 1e3, "p_e error [mm]", 1e-6)), ests),
            ("comparison_convergence.png",
             (("convergence_after_detection_s", 1e3, "t_conv after detection [ms]", 1e-1),
              ("force_overshoot", 100, "force overshoot [%]", 1e-2),
              ("settling_after_detection_s", 1e3, "settling after detection [ms]", 1e-1)),
             [e for e in ests if e != OFFLINE])):
        if not entries:
            continue
        fig, axes = plt.subplots(len(metrics), len(scen), squeeze=False,
                                 figsize=(3.2 * len(scen) + 1.0, 3.1 * len(metrics) + 0.8))
        for c, sc in enumerate(scen):
            for r, (key, scale, label, floor) in enumerate(metrics):
                ax = axes[r, c]
                panel(ax, key, scale, entries, floor)
                if r == 0:
                    ax.set_title(sc, fontsize=9)
                if c == 0:
                    ax.set_ylabel(label)
                if r < len(metrics) - 1:
                    ax.set_xticklabels([])
        handles, labels = axes[0, 0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper right", fontsize=8)
        fig.suptitle("median (dot) to 90th percentile (bar) over seeds and axes\n"
                     "x: median never reached; values below the axis floor drawn at it",
                     fontsize=8)
        fig.tight_layout(rect=(0, 0, 0.9 if len(scen) > 1 else 0.75, 0.94))
        paths.append(fig_dir / name)
        fig.savefig(paths[-1], dpi=100)
        plt.close(fig)
    return paths


def report(records: list[dict], config: Mapping, info: Mapping,
           doc_path: str | os.PathLike, command: str) -> tuple[str, dict]:
    """Aggregate, write the figures beside doc_path (figures/) and the
    Markdown table at doc_path. Returns (the Markdown text, the rows)."""
    doc_path = Path(doc_path)
    rows = aggregate(records)
    figures = write_figures(rows, config, doc_path.parent / "figures")
    info = dict(info)
    info["figures"] = [os.path.relpath(p, doc_path.parent) for p in figures]
    info["runs"] = sum(r["task"]["kind"] == "run" for r in records)
    info["cost_tasks"] = sum(r["task"]["kind"] == "cost" for r in records)
    text = markdown(rows, config, info, command)
    write_text_atomic(doc_path, text)
    return text, rows


def compare(out_dir: str | os.PathLike, doc_path: str | os.PathLike, command: str,
            scenarios: Iterable[str] = SCENARIOS, estimators: Iterable[str] = tuple(ESTIMATORS),
            noises: Iterable[str] = tuple(NOISE_LEVELS), seeds: int | Mapping[str, int] = 20,
            workers: int = 2, extra: Mapping | None = None,
            progress: TextIO | None = sys.stderr) -> tuple[list[dict], dict]:
    """Run (or resume) the comparison into out_dir and write its table at
    doc_path (and its figures beside it); returns (records, info). The
    scenarios, estimators and noise levels are taken in their canonical
    orders (the table follows them), repeats dropped."""
    scenarios = [s for s in SCENARIOS if s in scenarios]
    estimators = [e for e in ESTIMATORS if e in estimators]
    noises = [n for n in NOISE_LEVELS if n in noises]
    records, info = run_comparison(out_dir, scenarios, estimators, noises, seeds, workers,
                                   extra, progress)
    config = {"scenarios": scenarios, "estimators": estimators, "noise": noises,
              "seeds": seeds, "scenario_text": extra}
    report(records, config, info, doc_path, command)
    return records, info


# -- k error against time after detection ------------------------------------------

def k_error_trace(scenario_name: str, estimator: str, noise: str, seed: int) -> dict:
    """One run of the comparison's settings: the time after detection (s)
    and per task axis the relative k error |k - k_true| / k_true on the
    estimator's samples, NaN while no estimate is accepted."""
    scenario = load_scenario(scenario_name, run_overrides(scenario_name, estimator, noise,
                                                          seed))
    station, logs, _ = simulate(scenario)
    axes, truth = station.axes, np.asarray(station.truth["k"], float)
    reading = np.nan_to_num(logs["measured_force"])
    detected = np.flatnonzero(np.linalg.norm(reading, axis=1) > 0.0)
    if not len(detected):
        return {"t": [], "k_relative": []}
    det = int(detected[0])
    k = logs["stiffness"][det:, axes]
    has = logs["has_estimate"][det:, axes] > 0.5
    error = np.where(has, np.abs(k - truth) / truth, np.nan)
    return {"t": (logs["time"][det:] - logs["time"][det]).tolist(),
            "k_relative": error.T.tolist()}


def plot_k_error_traces(traces: Mapping[str, list[dict]], scenario_name: str, noise: str,
                        path: str | os.PathLike) -> Path:
    """Per estimator, the median over seeds and axes of the relative k error
    against time after detection, the band between the 10th and 90th
    percentiles shaded (log scale). `traces` maps an estimator to its runs'
    k_error_trace dicts."""
    import warnings

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for (est, runs), color in zip(traces.items(), ("tab:red", "tab:blue", "tab:green")):
        runs = [r for r in runs if r["t"]]
        if not runs:
            continue
        n = min(len(r["t"]) for r in runs)
        t = np.asarray(runs[0]["t"][:n])
        errors = np.array([axis[:n] for r in runs for axis in r["k_relative"]], float)
        with warnings.catch_warnings():  # all-NaN slices: the times before any estimate
            warnings.simplefilter("ignore", RuntimeWarning)
            lo, med, hi = np.nanpercentile(100.0 * errors, [10, 50, 90], axis=0)
        ax.plot(1e3 * t, med, color=color, label=f"{ESTIMATORS[est][0]} (median)")
        ax.fill_between(1e3 * t, lo, hi, color=color, alpha=0.2, lw=0)
    ax.set_yscale("log")
    ax.set_xscale("symlog", linthresh=10.0)
    ax.set_xlim(left=0.0)
    ax.set_xlabel("time after detection [ms]")
    ax.set_ylabel("|k - k_true| / k_true [%]")
    ax.set_title(f"{scenario_name}, noise {NOISE_LABELS[noise]}: {len(runs)} seeds x axes "
                 "(band: 10th-90th percentile)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

