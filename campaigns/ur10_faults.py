"""The UR10 campaign under sensor faults ("ur10_faults"):
ur10_aluminium_plate (its base text, campaigns/ur10_faults.yaml, changes
nothing but the simulated time) with, per trial, seeded:

* the plate's modulus log-uniform in [2.0e6, 4.42e6] Pa (k = E A / H = 6.3e3
  to 1.4e4 N/m: the range in which scripts/stiffness_range.py finds the
  0.01 s speed loop to settle);
* the sensor's noise 0.5 to 3 x the scenario's, with the estimator's
  force_noise_std scaled alike (as a user who knows the sensor's noise
  would set it);
* a constant bias of +-0.5 N per axis: the loop regulates the measured
  force, so a bias moves the true force by as much, and a larger one would
  leave little of the 5 % allowance to noise and walk (a re-tared sensor is
  good to tenths of a newton);
* a bias walk of 0 to 0.3 N/sqrt(s) (3 x the scenario's), for the same
  reason;
* one fault, equally likely: none; dropouts, stale or NaN, 1-5 %; spikes of
  1.5-2 N on every axis with probability 1-3 %, with the estimator's
  outlier_threshold at 1 N (below beta / sqrt(3), with the bias and noise,
  a spike cannot be taken for contact in free motion; a larger spike's
  norm passes beta and reads as a detection); saturation at 75-200 N (above
  the stiff plate's impact peak, whose clipping would leave k off).

No sensor delay is drawn: one sample (10 ms) of it makes the speed loop
bounce at both ends of the stiffness range (EXCLUDED). Success
(TOLERANCES, the acceptance figures of the UR10 experiment): k within
10 %, p_e within 1 mm, the true force at the end within 5 % of F_d = 50 N,
no contact loss after detection, no non-finite logged value but the NaN
readings asked for, no exception.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from campaigns.runner import (Campaign, count_records, final_errors, judge,
                              non_finite_signals, read_base_text)

NAME = "ur10_faults"
BASE_SCENARIO = "ur10_aluminium_plate"
# Overrides of BASE_SCENARIO shared by every trial: none but the simulated
# time (scripts/sweep.py --duration replaces it).
BASE_TEXT = read_base_text(__file__)

# k = E A / H on the plate (A = pi 0.01^2 m^2, H = 100 mm: k / E = 3.14e-3 m).
FAULTS = ("none", "dropouts_stale", "dropouts_nan", "spikes", "saturation")
RANGES = {
    "environment_modulus": {
        "law": "log-uniform", "low": 2.0e6, "high": 4.42e6, "unit": "Pa",
        "note": "k = E A / H = 6283 to 13886 N/m: the lowest and highest stiffness at which "
                "scripts/stiffness_range.py finds the loop to settle; above it the loop "
                "rings"},
    "noise_scale": {
        "law": "uniform", "low": 0.5, "high": 3.0, "unit": "x",
        "note": "times the scenario's noise_std (0.035, 0.035, 0.15 N) and the estimator's "
                "force_noise_std (0.15 N), as a user who knows the sensor's noise would set it"},
    "bias": {
        "law": "uniform", "low": -0.5, "high": 0.5, "unit": "N", "note": "per axis, constant",
    },
    "bias_walk_std": {
        "law": "uniform", "low": 0.0, "high": 0.3, "unit": "N/sqrt(s)",
        "note": "one value on all axes (the scenario's: 0.1)"},
    "fault": {"law": "choice", "values": list(FAULTS), "note": "equally likely"},
    "dropout_probability": {
        "law": "uniform", "low": 0.01, "high": 0.05, "unit": "per sample",
        "note": "with the dropouts_stale and dropouts_nan faults; a stale sample among the "
                "impact's first few samples (the only ones that move enough to identify k) "
                "is the hard case"},
    "spike_probability": {"law": "uniform", "low": 0.01, "high": 0.03, "unit": "per sample",
                          "note": "with the spikes fault"},
    "spike_magnitude": {
        "law": "uniform", "low": 1.5, "high": 2.0, "unit": "N",
        "note": "with the spikes fault, on every axis; the estimator's outlier_threshold is "
                "then OUTLIER_THRESHOLD (1 N)"},
    "range": {"law": "uniform", "low": 75.0, "high": 200.0, "unit": "N",
              "note": "with the saturation fault: 1.5 to 4 F_d (the HEX-70's 200 N)"},
}
OUTLIER_THRESHOLD = 1.0  # N
EXCLUDED = {
    "delay_samples": "not drawn: one sample (10 ms) of sensor delay makes the 0.01 s speed "
                     "loop bounce at both ends of the stiffness range (contact losses, the "
                     "force ends at 0 N), so no delay above 0 can be expected to work",
}

TOLERANCES = {
    "k_relative": 0.10,
    "p_e_m": 1e-3,
    "force_relative": 0.05,  # the true force at the end, of F_d = 50 N
    "contact_losses": 0,  # after detection
    "b_in_success": False,
}

TOLERANCES_NOTE = (
    "on the task z axis, on the final values: |k - k_true| <= 10 % k_true; |p_e - p_e_true| "
    "<= 1 mm; |F_final - F_d| <= 5 % F_d (the true force at the end); no contact loss after "
    "detection; no non-finite logged value (measured_force aside with NaN dropouts, whose NaN "
    "readings were asked for); no exception. b is reported, not judged.")

# The failure criteria of a trial, in the order its reasons list them.
CRITERIA = ("non-finite", "no contact detected", "k_relative", "p_e_m", "force_relative",
            "contact_losses")


def draw_trial(seed: int) -> dict:
    """The random parameters of the trial with this seed. Every fault's own
    parameters are drawn (in one order) and only the drawn fault's are
    kept, so the draws of one field do not depend on the fault."""
    rng = np.random.default_rng(int(seed))
    r = RANGES
    e = r["environment_modulus"]
    params = {
        "environment_modulus": math.exp(rng.uniform(math.log(e["low"]), math.log(e["high"]))),
        "noise_scale": rng.uniform(r["noise_scale"]["low"], r["noise_scale"]["high"]),
        "bias": rng.uniform(r["bias"]["low"], r["bias"]["high"], 3).tolist(),
        "bias_walk_std": rng.uniform(r["bias_walk_std"]["low"], r["bias_walk_std"]["high"]),
        "fault": FAULTS[int(rng.integers(len(FAULTS)))],
    }
    extra = {key: rng.uniform(r[key]["low"], r[key]["high"]) for key in
             ("dropout_probability", "spike_probability", "spike_magnitude", "range")}
    own = {"dropouts_stale": ("dropout_probability",),
           "dropouts_nan": ("dropout_probability",),
           "spikes": ("spike_probability", "spike_magnitude"),
           "saturation": ("range",)}.get(params["fault"], ())
    params.update({key: extra[key] for key in own})
    return params


def trial_overrides(params: dict, base_scenario: Any, seed: int) -> dict:
    """The trial's fields over the base scenario, as a nested dict: the
    plate's modulus, the sensor's seed, noise (a multiple of the base's, and
    the estimator's force_noise_std with it), bias, bias walk and the
    trial's one fault."""
    scale = params["noise_scale"]
    sensor = {"seed": int(seed),
              "noise_std": [scale * n for n in base_scenario.sensor.noise_std],
              "bias": list(params["bias"]),
              "bias_walk_std": [params["bias_walk_std"]] * 3}
    estimator = {"force_noise_std": scale * base_scenario.estimator.force_noise_std}
    fault = params["fault"]
    if fault in ("dropouts_stale", "dropouts_nan"):
        sensor["dropout_probability"] = params["dropout_probability"]
        sensor["dropout_mode"] = "nan" if fault == "dropouts_nan" else "stale"
    elif fault == "spikes":
        sensor["spike_probability"] = params["spike_probability"]
        sensor["spike_magnitude"] = params["spike_magnitude"]
        estimator["outlier_threshold"] = OUTLIER_THRESHOLD
    elif fault == "saturation":
        sensor["range"] = params["range"]
    return {"environment": {"modulus": params["environment_modulus"]},
            "sensor": sensor, "estimator": estimator}


def evaluate(summary: dict, logs: dict, params: dict, tolerances: dict = TOLERANCES) -> tuple:
    """(errors, limits, nan_signals, reasons) of a trial on its task axes:
    TOLERANCES_NOTE. NaN readings are allowed only where the trial asked
    for NaN dropouts (the reading and the reading along the task's axes,
    task_force_measured)."""
    errors = final_errors(summary)
    errors["contact_losses"] = np.asarray(summary["reading_drops"], float)
    n = len(errors["contact_losses"])
    limits = {key: np.full(n, float(tolerances[key]))
              for key in ("k_relative", "p_e_m", "force_relative", "contact_losses")}
    allowed = ("measured_force", "task_force_measured") \
        if params.get("fault") == "dropouts_nan" else ()
    errors, limits, nan_signals, reasons = judge(
        errors, limits, non_finite_signals(logs, allowed), axes="".join(summary["axes"]))
    if any(t is None for t in summary["detection_time_s"]):
        reasons.insert(1 if nan_signals else 0, "no contact detected")
    return errors, limits, nan_signals, reasons


def _evaluate_trial(summary, logs, scenario, params):
    return evaluate(summary, logs, params)


def summary_extras(records: list[dict]) -> dict:
    """The counts per fault and per failure criterion, and the campaign's
    fixed choices."""
    by_fault = {}
    for fault in FAULTS:
        mine = [r for r in records if (r.get("params") or {}).get("fault") == fault]
        c = count_records(mine)
        by_fault[fault] = {"trials": c["done"], "succeeded": c["succeeded"],
                           "failed": c["failed"], "crashes": c["crashes"]}
    criteria = {}
    for criterion in CRITERIA:
        criteria[criterion] = sum(
            1 for r in records if r["status"] == "failed"
            and any(why.startswith(criterion) for why in r.get("reasons", [])))
    return {"by_fault": by_fault, "failures_by_criterion": criteria,
            "outlier_threshold_with_spikes": OUTLIER_THRESHOLD,
            "not_drawn": EXCLUDED}


CAMPAIGN = Campaign(
    NAME, BASE_SCENARIO, BASE_TEXT, RANGES, TOLERANCES, TOLERANCES_NOTE, draw_trial,
    trial_overrides, _evaluate_trial, summary_extras,
    "the UR10 pressing the plate: random stiffness, noise, bias and one sensor fault")
