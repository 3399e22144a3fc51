"""The estimators' settings chosen by measurement, on tuning environments
apart from the comparison's scenarios (campaigns/comparison.py).

What is tuned: what a user may choose without knowing the environment, the
settings of each estimator's update (EKF: process noise, measurement noise,
initial covariance, iterations, its iterated variant; RLS: forgetting factor,
initial covariance; Hunt-Crossley: window, iterations; the windowed BFGS:
window, epsilon). What is not: the prior z0 = [k0, b0] and the starting
surface each estimator takes from it at first contact (eq. 9), which stand
for what the user does not know, and the truth.

Scale-aware settings (`variant_fields`): covariances are given relative to
what the user knows, the prior stiffness k0 and the sensor threshold beta:
the initial standard deviation of k is `k_scale` k0, that of p_e
`p_e_scale` beta / k0 (the start from eq. 9 is off by about beta / k0 when
k0 is far below the truth), that of c = -k p_e (RLS) `c_scale` beta; the
EKF's process noise per sample is `process_scale` times its initial
covariance. b's initial standard deviation `b_std` is absolute (N s/m): b0
is usually 0. The result is a variant's own fields (diagrams/scenario.py),
so a tuned estimator is a scenario's `estimator:` section (`tuned_section`).

Tuning environments (TUNING_ENVIRONMENTS): the paper's two point-mass
families with other stiffnesses, dampings, surfaces and estimator periods
(none of sim 1's or sim 2's values, nor the comparison's 1 ms period),
noise-free, each recorded once in closed loop with the windowed BFGS (the
source the comparison's offline fit uses); every candidate is replayed on
the recorded logs (`replay`): the estimator alone (as the scenario builds
it, diagrams/estimators.py), its inputs fixed sample by sample at its own
period. The UR10 families are not among them: there the pairs the loop's
estimator takes lead the logged ones by about one plant step, and with the
sensor's low-pass that matters (RLS replayed on the plate's level-0 log
ends with b 6.8 % off; in the loop 0.06 %), so a replay would rank
settings on pairs no estimator in the loop sees.

The search (`tune`): a grid, not scipy.optimize: the settings span decades
(a log-spaced grid covers them evenly), some are integers (iterations,
window), and the error is not smooth in them (gates that hold or skip
samples, discarded steps), so a gradient or simplex search stalls on
plateaus; every point costs one replay per environment, and the grids
(GRIDS) are sized so that the whole search reruns in about ten minutes on
one core and is reproducible. The variant's defaults are a candidate too,
before the grid: a setting replaces them only where it scores better. Ties
(scores within TIE_SCORE) go to the first candidate: the defaults, then the
grid's order, which lists the cheaper values (fewer iterations, shorter
windows) first.

The error minimised (`score`): per environment and axis, the final error
of each quantity over its tolerance, the comparison's convergence band
(TOLERANCE: k 1 %, b 5 %, p_e 0.1 mm), the worst of the three (an axis is
as good as its worst quantity: k, b and p_e weigh the same at the edge of
their bands); then the mean over environments and axes of log10(1 + that),
so that one axis far off does not outweigh many near the band, and a
setting inside the band everywhere scores below log10(2) = 0.30.

`write_tuning` reruns the search and writes the chosen settings, with the
environments, the grids and each chosen setting's per-axis errors, as YAML
beside the campaigns' base scenarios (TUNING_PATH); scripts/tune_peers.py
is its command.
"""

from __future__ import annotations

import dataclasses as dc
import itertools
import math
import time
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np
import yaml

from diagrams.estimators import make_estimator
from diagrams.run import simulate
from diagrams.scenario import BfgsWindowed, Ekf, HuntCrossley, Rls, load_scenario
from diagrams.schema import check_fields, tag

TUNING_PATH = Path(__file__).with_name("peer_tuning.yaml")
# The comparison's convergence band: k (relative), b (relative), p_e (m).
TOLERANCE = (0.01, 0.05, 1e-4)
# Scores closer than this are a tie (an axis's error moving a few hundredths
# of the band on one environment).
TIE_SCORE = 1e-3
# An error that is not finite (a NaN estimate) counts as this many bands.
NOT_FINITE = 1e12


@dc.dataclass(frozen=True)
class Environment:
    """A tuning environment: a named scenario with overrides, and the
    estimator period the candidates are replayed at."""
    name: str
    base: str
    overrides: Mapping = dc.field(default_factory=dict)
    period: float = 1e-3


# Stiff (sim 1's family) and soft (sim 2's) point masses: other k, b, p_e
# and periods than the comparison's; the approach reaches every surface
# within the run.
TUNING_ENVIRONMENTS = (
    Environment("stiff_2ms", "paper_sim1", {
        "environment": {"stiffness": [3000.0, 7000.0, 30000.0], "damping": [5.0, 15.0, 30.0],
                        "surface_position": [0.03, 0.015, 0.012]}}, 2e-3),
    Environment("stiff_0.4ms", "paper_sim1", {
        "environment": {"stiffness": [15000.0, 4000.0, 80000.0], "damping": [25.0, 8.0, 12.0],
                        "surface_position": [0.04, 0.018, 0.015]}}, 4e-4),
    Environment("soft_0.5ms", "paper_sim2", {
        "environment": {"stiffness": [300.0, 800.0, 150.0], "damping": [5.0, 15.0, 30.0],
                        "surface_position": [0.04, 0.012, 0.025]}}, 5e-4),
    Environment("soft_0.3ms", "paper_sim2", {
        "environment": {"stiffness": [1000.0, 400.0, 60.0], "damping": [25.0, 6.0, 12.0],
                        "surface_position": [0.03, 0.017, 0.015]}}, 3e-4),
)
# Each run ends once every axis has settled on its surface.
TUNING_DURATION = 1.6


# -- the settings, relative to what the user knows --------------------------

# The estimators tuned, by the comparison's names, and their variants.
VARIANTS = {"ekf": Ekf, "rls": Rls, "hunt_crossley": HuntCrossley,
            "bfgs_windowed": BfgsWindowed}
# Per estimator: the grid of relative settings searched (`variant_fields`
# maps a point to the variant's fields).
GRIDS = {
    # A Kalman filter's estimate depends on P0 / R and Q / R only: R stays at
    # its default and P0 and Q are searched relative to it.
    "ekf": {"k_scale": [1.0, 10.0, 100.0, 1000.0], "b_std": [1.0, 10.0, 100.0],
            "p_e_scale": [0.3, 1.0, 3.0, 10.0, 30.0],
            "process_scale": [0.0, 1e-8, 1e-6, 1e-4, 1e-2], "iterations": [1, 10]},
    # So does RLS's.
    "rls": {"forgetting_factor": [0.98, 0.99, 0.995, 0.999, 1.0],
            "k_scale": [10.0, 100.0, 1000.0, 10000.0], "b_std": [10.0, 100.0, 1000.0],
            "c_scale": [10.0, 100.0, 1000.0]},
    "hunt_crossley": {"window": [60, 200, 400, 1000, 2000], "iterations": [1, 3]},
    "bfgs_windowed": {"window": [20, 50, 100, 200], "epsilon": [1e-3, 1e-4, 1e-6]},
}
# Fixed at every point of the search: Hunt-Crossley's gates on what enters
# its window are the comparison's point-mass ones (campaigns/comparison.py
# PEER_PARAMETERS). They are not searched: they decide which samples of the
# estimator's own loop enter the window, which a replay of another
# estimator's loop cannot rank (a coarser step scores as well here and
# starves a stiff axis that settles within a few samples in Hunt-Crossley's
# own loop).
FIXED = {"hunt_crossley": {"min_position_excitation": 1e-6, "min_position_step": 1e-7,
                           "min_samples": 5}}


def variant_fields(estimator: str, setting: Mapping, k0: float, beta: float) -> dict:
    """The variant's fields (beyond period, z0 and FIXED) of `estimator` (a
    key of VARIANTS) for a relative setting (a point of its grid), the prior
    stiffness k0 (N/m) and the sensor threshold beta (N); for setting None,
    none (the variant's defaults)."""
    if setting is None:
        return {}
    s = dict(setting)
    if estimator == "ekf":
        p0 = [(s["k_scale"] * k0) ** 2, float(s["b_std"]) ** 2,
              (s["p_e_scale"] * beta / k0) ** 2]
        return {"initial_covariance": p0,
                "process_noise": [s["process_scale"] * p for p in p0],
                "iterations": int(s["iterations"])}
    if estimator == "rls":
        return {"forgetting_factor": float(s["forgetting_factor"]),
                "initial_covariance": [(s["k_scale"] * k0) ** 2, float(s["b_std"]) ** 2,
                                       (s["c_scale"] * beta) ** 2]}
    if estimator in ("hunt_crossley", "bfgs_windowed"):
        return {key: (int(v) if key in ("window", "iterations") else float(v))
                for key, v in s.items()}
    raise ValueError(f"estimator: must be one of {sorted(VARIANTS)} (got {estimator!r})")


def variant(estimator: str, setting: Mapping | None, period: float, z0, beta: float,
            fixed: bool = True):
    """The `estimator:` variant of a relative setting at period and z0 (with
    FIXED's fields when `fixed`), its fields checked against the schema."""
    fields = variant_fields(estimator, setting, z0[0], beta)
    if fixed:
        fields.update(FIXED.get(estimator, {}))
    config = VARIANTS[estimator](period=float(period), z0=[float(z) for z in z0], **fields)
    check_fields(config)
    return config


def tuned_section(estimator: str, k0: float, beta: float,
                  path: str | Path = TUNING_PATH) -> dict:
    """The `estimator:` section (its tag and the tuned fields, as
    --scenario_text takes them) of the stored tuning of `estimator` for a
    scenario's prior stiffness k0 and sensor threshold beta; the variant's
    other fields stay as the scenario has them (all of them where the
    tuning kept the defaults)."""
    setting = load_tuning(path)[estimator]  # None: the defaults, the tag alone
    return {"_tag": tag(VARIANTS[estimator]), **variant_fields(estimator, setting, k0, beta)}


def grid_points(grid: Mapping[str, list]) -> list[dict]:
    """Every point of a grid, the last key varying fastest."""
    keys = list(grid)
    return [dict(zip(keys, values)) for values in itertools.product(*grid.values())]


# -- recording and replaying ------------------------------------------------

def record(env: Environment, duration: float = TUNING_DURATION) -> dict:
    """One closed-loop run of env with the windowed BFGS, noise-free: the
    samples a replay needs at the estimator's period, the truth, and what
    the user knows (z0, beta, F_d)."""
    over = dict(env.overrides)
    over.update(simulation_duration=duration,
                estimator={"_tag": "!BfgsWindowed", "period": env.period},
                sensor={"noise_std": [0.0] * 3, "bias_walk_std": [0.0] * 3})
    scenario = load_scenario(env.base, yaml.safe_dump(over, default_flow_style=True))
    station, logs, _ = simulate(scenario)
    t = np.asarray(logs["time"], float)
    step = max(int(round(env.period / (t[1] - t[0]))), 1)
    return {"name": env.name, "period": env.period,
            "force": np.asarray(logs["measured_force"], float)[::step],
            "state": np.asarray(logs["state"], float)[::step],
            "axes": list(station.axes),
            "truth": {key: np.asarray(station.truth[key], float) for key in ("k", "b", "p_e")},
            "z0": list(scenario.estimator.z0), "beta": float(scenario.sensor.threshold),
            "desired_force": list(scenario.controller.desired_force)}


def replay(estimator, force, state, desired_force=(0.0, 0.0, 0.0)):
    """The estimator system alone fed a recorded log sample by sample (force
    (N, 3), state (N, 6) at the estimator's period; contact where any axis
    reads nonzero); its final (k, b, p_e), 3 each."""
    c = estimator.CreateDefaultContext()
    estimator.GetInputPort("desired_force").FixValue(c, np.asarray(desired_force, float))
    ports = [estimator.GetInputPort(name) for name in
             ("measured_force", "contact", "measured_state")]
    touching = np.any(force != 0.0, axis=1).astype(float)
    for n in range(len(force)):
        ports[0].FixValue(c, force[n])
        ports[1].FixValue(c, touching[n:n + 1])
        ports[2].FixValue(c, state[n])
        c.SetDiscreteState(estimator.EvalUniquePeriodicDiscreteUpdate(c))
    e = estimator.GetOutputPort("estimate").Eval(c)
    return e[0:3].copy(), e[3:6].copy(), e[6:9].copy()


def normalized_errors(estimate, truth, axes) -> np.ndarray:
    """Per axis the worst of |k error| / 1 %, |b error| / 5 %, |p_e error| /
    0.1 mm (TOLERANCE): 1 is the edge of the convergence band."""
    k, b, pe = (np.asarray(v, float)[list(axes)] for v in estimate)
    kt, bt, pt = (np.asarray(truth[key], float)[list(axes)] for key in ("k", "b", "p_e"))
    with np.errstate(all="ignore"):
        e = np.vstack([np.abs(k - kt) / kt / TOLERANCE[0],
                       np.abs(b - bt) / np.abs(bt) / TOLERANCE[1],
                       np.abs(pe - pt) / TOLERANCE[2]])
    return np.where(np.isfinite(e), e, NOT_FINITE).max(axis=0)


def score(errors: Iterable[float]) -> float:
    """Mean of log10(1 + normalised error) over environments and axes."""
    return float(np.mean(np.log10(1.0 + np.asarray(list(errors), float))))


def evaluate(estimator: str, setting: Mapping | None, records: Iterable[Mapping]) -> dict:
    """The setting's score over the recorded environments (None: the
    variant's defaults), with each axis's normalised error per environment."""
    per_env = {}
    for rec in records:
        config = variant(estimator, setting, rec["period"], rec["z0"], rec["beta"])
        result = replay(make_estimator(config, threshold=rec["beta"]), rec["force"],
                        rec["state"], rec["desired_force"])
        per_env[rec["name"]] = normalized_errors(result, rec["truth"], rec["axes"]).tolist()
    return {"score": score(e for errs in per_env.values() for e in errs),
            "errors": per_env}


def tune(estimators: Iterable[str] = tuple(GRIDS),
         environments: Iterable[Environment] = TUNING_ENVIRONMENTS,
         grids: Mapping[str, Mapping] | None = None, records: Iterable[Mapping] | None = None,
         duration: float = TUNING_DURATION, progress=None) -> dict:
    """The grid search: per estimator the setting of least score over the
    environments (recorded here, or `records` already recorded from them),
    the variant's defaults (with FIXED) a candidate before the grid's
    points; within TIE_SCORE of the least the first candidate is taken
    (setting None: no grid point is better than the defaults, which stay).
    Returns per estimator the setting, its score and per-axis normalised
    errors, the same of the defaults, the grid searched, its size and the
    search's wall time. grids: per estimator a grid replacing GRIDS[estimator]."""
    records = list(records if records is not None else
                   (record(env, duration) for env in environments))
    grids = dict(GRIDS, **(grids or {}))
    out = {}
    for name in estimators:
        started = time.perf_counter()
        results = []
        for point in [None] + grid_points(grids[name]):  # the defaults first
            results.append((point, evaluate(name, point, records)))
            if progress is not None:
                progress.write(f"{name} {point or 'defaults'}: "
                               f"{results[-1][1]['score']:.4f}\n")
                progress.flush()
        least = min(result["score"] for _, result in results)
        point, result = next(r for r in results if r[1]["score"] <= least + TIE_SCORE)
        defaults = results[0][1]
        out[name] = {"setting": point, "score": result["score"], "errors": result["errors"],
                     "default_score": defaults["score"], "default_errors": defaults["errors"],
                     "grid": dict(grids[name]), "points": len(results) - 1,
                     "wall_time_s": time.perf_counter() - started}
    return out


def _plain(x):
    if isinstance(x, Mapping):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    return x


SCORE_TEXT = ("mean over environments and axes of log10(1 + the worst of |k err| / 1 %, "
              "|b err| / 5 %, |p_e err| / 0.1 mm); below 0.30: inside the band everywhere")


def write_tuning(path: str | Path = TUNING_PATH,
                 environments: Iterable[Environment] = TUNING_ENVIRONMENTS,
                 command: str = "", **kwargs) -> dict:
    """Rerun `tune` (kwargs as its) and write its result as YAML with the
    environments it was tuned on, what the score is and the command that
    wrote it; returns the result."""
    environments = list(environments)
    started = time.perf_counter()
    result = tune(environments=environments, **kwargs)
    doc = {"command": command, "score": SCORE_TEXT,
           "relative_settings": "variant_fields in campaigns/tuning.py maps each setting "
                                "to the estimator's fields from the scenario's k0 and beta",
           "wall_time_s": time.perf_counter() - started,
           "environments": [{"name": e.name, "base": e.base, "period": e.period,
                             "overrides": dict(e.overrides)} for e in environments],
           "estimators": result}
    Path(path).write_text(yaml.safe_dump(_plain(doc), sort_keys=False, width=100))
    return result


def load_tuning(path: str | Path = TUNING_PATH) -> dict:
    """{estimator: relative setting} from a written tuning (for
    variant_fields; None where the defaults stay)."""
    doc = yaml.safe_load(Path(path).read_text())
    return {name: entry["setting"] for name, entry in doc["estimators"].items()}
