"""The point-mass campaign ("point_mass", the default): random environments,
noise and thresholds on the point-mass loop (plant, thresholded sensor,
estimator, controller). The base is paper_sim1 overridden by
campaigns/point_mass.yaml (gains and estimator settings that keep the 0.2 ms
loop stable over the ranges, with the reasons in its comments).

Per trial, from `numpy.random.default_rng(trial_seed)`, on each of the three
axes independently (`RANGES`):
  stiffness k        log-uniform in [1e2, 1e5] N/m
  damping b          uniform in [0, 50] N s/m
  surface position   the base's (40 mm) plus a uniform offset in [-2, 2] cm
  noise_std          uniform in [0, 0.2] N
and once per trial the threshold beta, uniform in [max(1, 10 x the largest
noise_std), 5] N (so free motion never reads contact: the norm of three
axes' noise would have to reach 10 sigma), and the sensor seed = the trial
seed. The estimator's force_noise_std is the trial's smallest noise_std
(the fit's own residual takes over where it is larger). The desired
trajectory is placed per trial so that every axis reaches its own surface
in the same plant step (see `trial_overrides`).

A trial succeeds when (TOLERANCES; per axis, on the final values):
  |k - k_true| <= 5 % of k_true,
  |p_e - p_e_true| <= 0.5 mm + 3 noise_std / k_true,
  |F - F_d| <= 5 % of F_d + 3 noise_std (the true force at the end),
no logged signal is NaN or infinite, and nothing raised (a trial that
raises is a crash, recorded with its one-line error). The damping b is
reported (error percentiles, relative and in N s/m) but not judged: near
b = 0 a relative error means nothing.

Why the p_e noise term. The estimator (anchor: mean) takes p_e from eq. (9)
at its window's means, and on a soft surface pressed F_d / k deep (0.4 m
at k = 100 N/m, F_d = 40 N) it extrapolates its window's line from there
to the surface, which scales the k error by that depth; the k error is a
noise_std / k multiple and vanishes without noise. The summary also counts
the trials that pass with 1 noise_std / k and with 0.5 mm flat.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from campaigns.runner import Campaign, final_errors, judge, non_finite_signals, read_base_text

NAME = "point_mass"
BASE_SCENARIO = "paper_sim1"
# Overrides of BASE_SCENARIO shared by every trial (the trial's draws are
# applied on top).
BASE_TEXT = read_base_text(__file__)

# Every axis reaches its surface at CONTACT_TIME - half a plant step.
CONTACT_TIME = 0.4  # s

NOISE_MAX = 0.2  # N
BETA_NOISE_RATIO = 10.0  # beta >= this x the largest noise_std (per axis)
RANGES = {
    "stiffness": {"law": "log-uniform", "low": 1e2, "high": 1e5, "unit": "N/m"},
    "damping": {"law": "uniform", "low": 0.0, "high": 50.0, "unit": "N s/m"},
    "surface_offset": {"law": "uniform", "low": -0.02, "high": 0.02, "unit": "m"},
    "noise_std": {"law": "uniform", "low": 0.0, "high": NOISE_MAX, "unit": "N"},
    "threshold": {"law": "uniform", "low": 1.0, "high": 5.0, "unit": "N",
                  "note": f"low raised to {BETA_NOISE_RATIO:g} x the largest noise_std"},
}

TOLERANCES = {
    "k_relative": 0.05,
    "p_e_m": 5e-4,
    "p_e_noise_sigmas": 3.0,  # plus this many noise_std / k_true (see above)
    "force_relative": 0.05,
    "force_noise_sigmas": 3.0,  # plus this many noise_std
    "b_in_success": False,
}

TOLERANCES_NOTE = (
    "per axis, on the final values: |k - k_true| <= 5 % k_true; |p_e - p_e_true| <= 0.5 mm "
    "+ 3 noise_std / k_true; |F_final - F_d| <= 5 % F_d + 3 noise_std (the true force at the "
    "end); no non-finite logged value; no exception. b is reported, not judged. The p_e noise "
    "term: eq. (9) at the window's means extrapolates the window's fit from there to the "
    "surface, on a soft surface over most of the F_d / k press, which scales the k error (a "
    "noise_std / k multiple) by that depth. success_with_stricter_p_e gives the counts at "
    "1 noise_std / k and at 0.5 mm flat.")


def draw_trial(seed: int) -> dict:
    """The random parameters of the trial with this seed (lists per axis)."""
    rng = np.random.default_rng(int(seed))
    r = RANGES
    k = np.exp(rng.uniform(math.log(r["stiffness"]["low"]), math.log(r["stiffness"]["high"]), 3))
    b = rng.uniform(r["damping"]["low"], r["damping"]["high"], 3)
    offset = rng.uniform(r["surface_offset"]["low"], r["surface_offset"]["high"], 3)
    noise = rng.uniform(r["noise_std"]["low"], r["noise_std"]["high"], 3)
    beta_low = max(r["threshold"]["low"], BETA_NOISE_RATIO * float(noise.max()))
    beta = beta_low + (r["threshold"]["high"] - beta_low) * rng.random()
    return {"stiffness": k.tolist(), "damping": b.tolist(), "surface_offset": offset.tolist(),
            "noise_std": noise.tolist(), "threshold": float(beta)}


def trial_overrides(params: dict, base_scenario: Any, seed: int) -> dict:
    """The trial's fields over the base scenario, as a nested dict.

    The desired trajectory p_d = p_0 + v t is a ramp from the start position
    that reaches every axis's surface at the same instant, half a plant step
    before CONTACT_TIME, with the start velocity on it (so the motion branch
    tracks it exactly). Why: detection is on the norm of the force, and the
    estimator takes every nonzero reading as contact data; with noise an
    axis that has not touched its own surface yet reads nonzero (noise)
    once another axis is detected, and those samples are not Kelvin-Voigt
    data. Arriving together, every axis touches before the first detection.
    """
    p0 = np.asarray(base_scenario.station.initial_position, float)
    surface = np.asarray(base_scenario.environment.surface_position, float) \
        + np.asarray(params["surface_offset"], float)
    arrival = CONTACT_TIME - 0.5 * base_scenario.station.time_step
    v = (surface - p0) / arrival
    return {
        "environment": {"stiffness": params["stiffness"], "damping": params["damping"],
                        "surface_position": surface.tolist()},
        "station": {"initial_velocity": v.tolist()},
        "sensor": {"threshold": params["threshold"], "noise_std": params["noise_std"],
                   "seed": int(seed)},
        "estimator": {"force_noise_std": float(min(params["noise_std"]))},
        "task": {"approach": {"polynomial": [[float(a), float(b)] for a, b in zip(p0, v)]}},
    }


def evaluate(summary: dict, logs: dict, noise_std, tolerances: dict = TOLERANCES) -> tuple:
    """Per-axis errors of a run's summary, NaN checks and success:
    (errors, limits, nan_signals, reasons), see campaigns.runner.judge."""
    errors = final_errors(summary)
    kt = np.asarray(summary["truth"]["k"], float)
    fd = np.asarray(summary["force_desired"], float)
    sigma = np.asarray(noise_std, float)
    limits = {
        "k_relative": np.full(3, tolerances["k_relative"]),
        "p_e_m": tolerances["p_e_m"] + tolerances["p_e_noise_sigmas"] * sigma / kt,
        "force_relative": tolerances["force_relative"]
        + tolerances["force_noise_sigmas"] * sigma / np.abs(fd),
    }
    return judge(errors, limits, non_finite_signals(logs))


def _evaluate_trial(summary, logs, scenario, params):
    return evaluate(summary, logs, scenario.sensor.noise_std)


def passes_with(record: dict, p_e_noise_sigmas: float | None = None,
                p_e_floor: float | None = None) -> bool:
    """Whether a non-crashed record passes with another p_e tolerance (the
    other criteria unchanged)."""
    if record["status"] == "crash" or record.get("nan"):
        return False
    t = dict(TOLERANCES)
    if p_e_noise_sigmas is not None:
        t["p_e_noise_sigmas"] = p_e_noise_sigmas
    if p_e_floor is not None:
        t["p_e_m"] = p_e_floor
    e, sigma, k = record["errors"], record["params"]["noise_std"], record["truth"]["k"]
    fd = record["force_desired"]
    for i in range(3):
        checks = (
            (e["k_relative"][i], t["k_relative"]),
            (e["p_e_m"][i], t["p_e_m"] + t["p_e_noise_sigmas"] * sigma[i] / k[i]),
            (e["force_relative"][i],
             t["force_relative"] + t["force_noise_sigmas"] * sigma[i] / abs(fd[i])),
        )
        if any(v is None or not v <= limit for v, limit in checks):
            return False
    return True


def summary_extras(records: list[dict]) -> dict:
    """The counts of trials passing with a stricter p_e tolerance."""
    return {
        "success_with_stricter_p_e": {
            "p_e 0.5 mm + 1 noise_std / k": sum(passes_with(r, p_e_noise_sigmas=1.0)
                                                for r in records),
            "p_e 0.5 mm": sum(passes_with(r, p_e_noise_sigmas=0.0) for r in records),
        },
    }


CAMPAIGN = Campaign(
    NAME, BASE_SCENARIO, BASE_TEXT, RANGES, TOLERANCES, TOLERANCES_NOTE, draw_trial,
    trial_overrides, _evaluate_trial, summary_extras,
    "the point-mass loop: random environments, noise and beta",
    settings={"contact_time_s": CONTACT_TIME})
