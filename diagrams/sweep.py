"""Monte Carlo robustness campaigns: the point-mass loop ("point_mass", the
default) and the UR10 pressing the plate under sensor faults ("ur10_faults",
below `UR10_BASE_TEXT`). A campaign (`Campaign`, `CAMPAIGNS`) is what differs
between them: its base scenario and base text, its draws, the scenario
overrides of a trial's draws, its evaluation and tolerances, and what its
summary adds; the machinery (trial records, atomic writes, resume, the
manifest, progress, the summary, local processes or Dask) is shared.

The point-mass campaign. Every trial draws its own environment and sensor from its own seed and runs
the whole diagram (plant, thresholded sensor, estimator, controller) through
`diagrams.run.simulate`; its scenario is the base scenario (`BASE_SCENARIO`
overridden by `BASE_TEXT`) overridden by the trial's draws, built with
`load_scenario` so it is validated like any user's.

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
b = 0 a relative error means nothing, and the estimator's b is good to
about 1 N s/m (p99) under this noise.

Why the p_e noise term. The estimator (anchor: mean) takes p_e from eq. (9)
at its window's means, and on a soft surface pressed F_d / k deep (0.4 m
at k = 100 N/m, F_d = 40 N) it extrapolates its window's line from there
to the surface, which scales the k error by that depth; the k error is a
noise_std / k multiple and vanishes without noise. (Anchored on the newest
sample, whose single noisy force also entered p_e, 6 of 500 trials failed
this tolerance.) The summary also counts the trials that pass with
1 noise_std / k and with 0.5 mm flat.

The ur10_faults campaign (`UR10_BASE_TEXT`, `UR10_RANGES`, measured with
the plate at both ends of its stiffness range, one fault at a time): per
trial, seeded, the plate's modulus log-uniform in [1.0e6, 2.21e6] Pa (k =
E A / H = 6.3e3 to 1.4e4 N/m, the range scripts/stiffness_range.py measured
to settle); the sensor's noise 0.5 to 3 x the scenario's (3 x still settles
at both ends: final force within 4.9 %, k within 1.2 %), with the
estimator's force_noise_std scaled alike; a constant bias of +-0.5 N per
axis (the loop regulates the measured force, so a bias moves the true one
by as much: at -2 N it ended 2.6-3.1 N off, beyond the 2.5 N allowed, at
-1 N 1.6-1.8 N off, leaving little margin for noise and walk; a re-tared
sensor is good to tenths of a newton); a bias walk of 0 to 0.3 N/sqrt(s)
(3 x the scenario's; 0.5 alone ended 1.8 N off); and one fault, equally
likely: none; dropouts, stale or NaN, 1-5 % (see UR10_RANGES); spikes of
1.5-2 N on every axis with probability 1-3 % and the estimator's
outlier_threshold at 1 N (a spike of 5 N in free motion has a norm of
8.7 N > beta: a false detection and a contact loss, measured on seeds 2
and 3, and 10 N spikes left k 16 % off at the stiff end; below beta /
sqrt(3) with the bias and noise a spike cannot be taken for contact);
saturation at 75-200 N (the stiff plate's impact peaks at about 67 N:
clipped at 55 N its k ended 12.5 % off, at 60 N 6.9 %). No sensor delay:
one sample (10 ms) of it makes the loop bounce (UR10_EXCLUDED). Success
(UR10_TOLERANCES, the issue's acceptance figures): k within 10 %, p_e within
1 mm, the true force at the end within 5 % of F_d = 50 N, no contact loss
after detection, no non-finite logged value but the NaN readings asked for,
no exception.

The campaign (`run_sweep`) writes DIR/trials/NNNNN.json as each trial
finishes (atomically: a temporary file, then os.replace), skips trials whose
file exists (so rerunning an interrupted command resumes it), and writes
DIR/summary.json at the end (and, with complete = false, when interrupted).
Trials run in local processes (concurrent.futures.ProcessPoolExecutor,
spawned) or, given a scheduler address, on a Dask distributed cluster
(imported only then; its workers need this project importable).
"""

import collections
import dataclasses as dc
import functools
import json
import math
import os
import re
import sys
import time
import traceback
from pathlib import Path

import numpy as np

# -- the campaign's definition ----------------------------------------------

BASE_SCENARIO = "paper_sim1"

# Overrides of BASE_SCENARIO shared by every trial (the trial's draws are
# applied on top). Why these numbers: see the module docstring of
# scripts/sweep.py and the comments here.
BASE_TEXT = """\
# The sweep's base: paper_sim1 with gains and estimator settings that keep
# the loop stable and the estimates honest on k in [1e2, 1e5] N/m, b in
# [0, 50] N s/m, noise_std in [0, 0.2] N, at the 0.2 ms loop period (M = 1).
# Each trial overrides environment, sensor threshold/noise/seed, the start
# velocity and the desired trajectory (diagrams/sweep.py trial_overrides).
# 2 s, contact at 0.4 s: the slowest surface (k = 100, b = 50) settles
# with tau = (b + bf / (1 + kp2)) / k = 0.67 s; at 2 s its force is 3.5 %
# short of F_d.
simulation_duration: 2.0
log_period: 2.0e-4
environment:
  surface_position: [0.04, 0.04, 0.04]  # trials add up to +-2 cm per axis
plant:
  mass: 1.0
  viscous_friction: [0.0, 0.0, 0.0]
  time_step: 2.0e-4
  initial_position: [0.0, 0.0, 0.0]
sensor:
  period: 2.0e-4
estimator:
  type: bfgs
  mode: windowed
  period: 1.0e-3
  z0: [1000.0, 0.0]
  epsilon: 1.0e-3
  # 300 samples (0.3 s): long enough to span much of a soft surface's
  # approach, short enough that a stiff surface's ringing is not drowned
  # by samples at rest. Measured on 200 trials (anchor newest): 600 left
  # 17 axes' k more than 5 % off, stiff ones among them; 20 to 100 left
  # soft surfaces' k that far off on 5-30 % of their axes.
  window: 300
  # Differences and eq. (9) to the window's means (a fit with an
  # intercept): anchored on the newest sample, its noise entered every
  # residual and p_e (on 500 trials, 6 failed at 3 noise_std / k; with
  # the mean, those 6 pass).
  anchor: mean
  max_iterations: 50
  # Hold fits on windows that cannot identify (k, b): position changes
  # below 0.1 mm or velocity changes below 2 cm/s RMS (the noise-driven
  # jitter at rest is about 1 um and 1 mm/s; a window holding only the tail
  # of a stiff surface's ringing let fits 6 % off through), or position
  # and velocity changes correlated beyond |rho| = 0.95 (a soft surface's
  # overdamped creep, where k and b trade off: with the default 1e-6 even
  # a nearly noise-free (0.5 mN) soft fit ended 4 % off).
  min_position_excitation: 1.0e-4
  min_velocity_excitation: 2.0e-2
  min_decorrelation: 0.1
  max_stiffness_error: 0.02
controller:
  period: 0.0
  mass: 1.0
  kp1: [2000.0, 2000.0, 2000.0]
  kd: [100.0, 100.0, 100.0]
  # (1 + kp2) k T^2 / M = 0.12 at k = 1e5 (< 4);
  # ((1 + kp2) b + bf + bv_max) T / M = 0.6 at b = 50 (< 2).
  kp2: [29.0, 29.0, 29.0]
  # The zero-order hold costs about kp2 k T / 2 = 290 N s/m of damping at
  # k = 1e5; bf = 500 keeps a stiff, undamped surface from ringing up
  # (bf = 50 lost contact at k = 6.7e4, b = 4).
  bf: [500.0, 500.0, 500.0]
  # lambda = 1e4 slowed soft surfaces (4 of 200 trials' final force off).
  virtual_damping_gain: [2000.0, 2000.0, 2000.0]
  max_virtual_damping: [1000.0, 1000.0, 1000.0]
  # 40 N: the force range a fit sees is what identifies k against the
  # noise (at 20 N, 4 of 60 trials ended with k more than 5 % off; at 40,
  # none). beta <= 5 N stays far below it.
  desired_force: [40.0, 40.0, 40.0]
"""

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

SWEEP_VERSION = 1
DEFAULT_CAMPAIGN = "point_mass"  # (CAMPAIGNS, at the end of this module)


# -- one trial ----------------------------------------------------------------

def trial_seed(seed, index):
    """The seed of trial `index` of a campaign seeded with `seed`: a 32-bit
    integer (it is also the sensor's seed) from numpy's SeedSequence."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1)[0])


def draw_trial(seed):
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


def _base_scenario(base, base_text):
    from diagrams.scenario import load_scenario
    return load_scenario(base, base_text)


def trial_overrides(params, base_scenario, seed):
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
    p0 = np.asarray(base_scenario.plant.initial_position, float)
    surface = np.asarray(base_scenario.environment.surface_position, float) \
        + np.asarray(params["surface_offset"], float)
    arrival = CONTACT_TIME - 0.5 * base_scenario.plant.time_step
    v = (surface - p0) / arrival
    return {
        "environment": {"stiffness": params["stiffness"], "damping": params["damping"],
                        "surface_position": surface.tolist()},
        "plant": {"initial_velocity": v.tolist()},
        "sensor": {"threshold": params["threshold"], "noise_std": params["noise_std"],
                   "seed": int(seed)},
        "estimator": {"force_noise_std": float(min(params["noise_std"]))},
        "desired_trajectory": {"polynomial": [[float(a), float(b)] for a, b in zip(p0, v)]},
    }


def _merge(base, over):
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(out[key], value) if isinstance(value, dict) and isinstance(
            out.get(key), dict) else value
    return out


def trial_scenario_text(seed, base=BASE_SCENARIO, base_text=BASE_TEXT,
                        campaign=DEFAULT_CAMPAIGN):
    """The YAML overriding `base` for the trial with this seed: the base text
    with the trial's draws merged in (campaign: see resolve_base)."""
    import yaml  # pyyaml ships with drake
    c = get_campaign(campaign)
    base, base_text = resolve_base(c, base, base_text)
    base_scenario = _base_scenario(base, base_text)
    over = c.overrides(c.draw(seed), base_scenario, seed)
    merged = _merge(yaml.safe_load(base_text) or {}, over)
    return yaml.safe_dump(merged, default_flow_style=None, sort_keys=False)


def trial_scenario(seed, base=BASE_SCENARIO, base_text=BASE_TEXT, campaign=DEFAULT_CAMPAIGN):
    """The validated Scenario of the trial with this seed."""
    from diagrams.scenario import load_scenario
    base, base_text = resolve_base(campaign, base, base_text)
    return load_scenario(base, trial_scenario_text(seed, base, base_text, campaign))


def _finite(x):
    return None if x is None or not math.isfinite(x) else float(x)


def _final_errors(summary):
    """Per-axis errors of a run's final values (numpy arrays; NaN where the
    estimate is not finite)."""
    est, truth = summary["estimate"], summary["truth"]
    k, kt = np.asarray(est["k"], float), np.asarray(truth["k"], float)
    b, bt = np.asarray(est["b"], float), np.asarray(truth["b"], float)
    pe, pet = np.asarray(est["p_e"], float), np.asarray(truth["p_e"], float)
    f = np.asarray(summary["force_final"], float)
    fd = np.asarray(summary["force_desired"], float)
    with np.errstate(all="ignore"):
        return {
            "k_relative": np.abs(k - kt) / kt,
            "b_relative": np.abs(b - bt) / np.maximum(bt, 1e-12),
            "b_abs": np.abs(b - bt),
            "p_e_m": np.abs(pe - pet),
            "force_relative": np.abs(f - fd) / np.abs(fd),
        }


def _non_finite(logs, allowed=()):
    """The logged signals (except `allowed`) holding a NaN or infinity."""
    return sorted(key for key, value in logs.items()
                  if key not in allowed and not np.all(np.isfinite(value)))


def _judge(errors, limits, nan_signals, axes="xyz"):
    """(errors, limits, nan_signals, reasons) as JSON-able lists: a reason
    for every error above its limit (NaN fails) and for non-finite logs."""
    reasons = []
    for name, limit in limits.items():
        bad = ~(errors[name] <= limit)  # NaN fails
        for i in np.flatnonzero(bad):
            reasons.append(f"{name}[{axes[i]}] {errors[name][i]:.4g} > {limit[i]:.4g}")
    if nan_signals:
        reasons.insert(0, "non-finite values in " + ", ".join(nan_signals))
    return ({key: [_finite(v) for v in value] for key, value in errors.items()},
            {key: value.tolist() for key, value in limits.items()}, nan_signals, reasons)


def evaluate(summary, logs, noise_std, tolerances=TOLERANCES):
    """Per-axis errors of a run's summary, NaN checks and success."""
    errors = _final_errors(summary)
    kt = np.asarray(summary["truth"]["k"], float)
    fd = np.asarray(summary["force_desired"], float)
    sigma = np.asarray(noise_std, float)
    limits = {
        "k_relative": np.full(3, tolerances["k_relative"]),
        "p_e_m": tolerances["p_e_m"] + tolerances["p_e_noise_sigmas"] * sigma / kt,
        "force_relative": tolerances["force_relative"]
        + tolerances["force_noise_sigmas"] * sigma / np.abs(fd),
    }
    return _judge(errors, limits, _non_finite(logs))


# -- the UR10 campaign (--campaign ur10_faults) --------------------------------

UR10_BASE_SCENARIO = "ur10_aluminium_plate"

# Overrides of UR10_BASE_SCENARIO shared by every trial: none but the
# simulated time (the scenario's own 4 s; scripts/sweep.py --duration
# replaces it). Each trial overrides the plate's modulus, the sensor's seed,
# noise, bias, bias walk and one fault, and the estimator's force_noise_std
# (and outlier_threshold with spikes): ur10_overrides.
UR10_BASE_TEXT = """\
# The UR10 campaign's base: ur10_aluminium_plate as it stands (experiment 1:
# F_d = 50 N, beta = 5 N, the 0.01 s speed loop, the OptoForce-like sensor
# with its noise, 50 Hz low-pass, 0.01 N counts, bias walk and 200 N range).
# Detection at about 0.36 s; 4 s leave 3.6 s of pressing.
simulation_duration: 4.0
"""

# k = E A / H on the plate (A = pi 0.01^2 m^2, H = 50 mm: k / E = 6.28e-3 m).
UR10_FAULTS = ("none", "dropouts_stale", "dropouts_nan", "spikes", "saturation")
UR10_RANGES = {
    "environment_modulus": {
        "law": "log-uniform", "low": 1.0e6, "high": 2.21e6, "unit": "Pa",
        "note": "k = E A / H = 6283 to 13886 N/m: the lowest and highest stiffness at which "
                "scripts/stiffness_range.py measured the loop to settle (README: 6.3e3-1.4e4 "
                "N/m); its next point, 2.06e4 N/m, rings by 8 %"},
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
    "fault": {"law": "choice", "values": list(UR10_FAULTS), "note": "equally likely"},
    "dropout_probability": {
        "law": "uniform", "low": 0.01, "high": 0.05, "unit": "per sample",
        "note": "with the dropouts_stale and dropouts_nan faults; measured alone (plate, "
                "8 seeds): stale at 1, 2 and 5 % and NaN at 10 % all pass. Known failures "
                "within this range: a stale sample among the impact's first few samples "
                "(the only ones that move enough to identify k) can leave the fit held at "
                "z0 or 2 x off (seeds 1992941588, 4231186750); a NaN reading in free motion "
                "just before contact makes the speed-mode controller retract (it takes "
                "the NaN as F_d), a contact loss (seed 3083628165)"},
    "spike_probability": {"law": "uniform", "low": 0.01, "high": 0.03, "unit": "per sample",
                          "note": "with the spikes fault"},
    "spike_magnitude": {
        "law": "uniform", "low": 1.5, "high": 2.0, "unit": "N",
        "note": "with the spikes fault, on every axis; the estimator's outlier_threshold is "
                "then UR10_OUTLIER_THRESHOLD (1 N)"},
    "range": {"law": "uniform", "low": 75.0, "high": 200.0, "unit": "N",
              "note": "with the saturation fault: 1.5 to 4 F_d (the HEX-70's 200 N)"},
}
UR10_OUTLIER_THRESHOLD = 1.0  # N
UR10_EXCLUDED = {
    "delay_samples": "not drawn: one sample (10 ms) of sensor delay makes the 0.01 s speed "
                     "loop bounce at both ends of the stiffness range (13 and 21 contact "
                     "losses, the force ends at 0 N; 2 samples: 8 and 7), so no delay "
                     "above 0 can be expected to work",
}

UR10_TOLERANCES = {
    "k_relative": 0.10,
    "p_e_m": 1e-3,
    "force_relative": 0.05,  # the true force at the end, of F_d = 50 N
    "contact_losses": 0,  # after detection
    "b_in_success": False,
}

UR10_TOLERANCES_NOTE = (
    "on the task z axis, on the final values: |k - k_true| <= 10 % k_true; |p_e - p_e_true| "
    "<= 1 mm; |F_final - F_d| <= 5 % F_d (the true force at the end); no contact loss after "
    "detection; no non-finite logged value (measured_force aside with NaN dropouts, whose NaN "
    "readings were asked for); no exception. b is reported, not judged.")

# The failure criteria of a UR10 trial, in the order its reasons list them.
UR10_CRITERIA = ("non-finite", "no contact detected", "k_relative", "p_e_m", "force_relative",
                 "contact_losses")


def draw_ur10_trial(seed):
    """The random parameters of the ur10_faults trial with this seed. Every
    fault's own parameters are drawn (in one order) and only the drawn
    fault's are kept, so the draws of one field do not depend on the fault."""
    rng = np.random.default_rng(int(seed))
    r = UR10_RANGES
    e = r["environment_modulus"]
    params = {
        "environment_modulus": math.exp(rng.uniform(math.log(e["low"]), math.log(e["high"]))),
        "noise_scale": rng.uniform(r["noise_scale"]["low"], r["noise_scale"]["high"]),
        "bias": rng.uniform(r["bias"]["low"], r["bias"]["high"], 3).tolist(),
        "bias_walk_std": rng.uniform(r["bias_walk_std"]["low"], r["bias_walk_std"]["high"]),
        "fault": UR10_FAULTS[int(rng.integers(len(UR10_FAULTS)))],
    }
    extra = {key: rng.uniform(r[key]["low"], r[key]["high"]) for key in
             ("dropout_probability", "spike_probability", "spike_magnitude", "range")}
    own = {"dropouts_stale": ("dropout_probability",),
           "dropouts_nan": ("dropout_probability",),
           "spikes": ("spike_probability", "spike_magnitude"),
           "saturation": ("range",)}.get(params["fault"], ())
    params.update({key: extra[key] for key in own})
    return params


def ur10_overrides(params, base_scenario, seed):
    """The ur10_faults trial's fields over the base scenario, as a nested
    dict: the plate's modulus, the sensor's seed, noise (a multiple of the
    base's, and the estimator's force_noise_std with it), bias, bias walk
    and the trial's one fault."""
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
        estimator["outlier_threshold"] = UR10_OUTLIER_THRESHOLD
    elif fault == "saturation":
        sensor["range"] = params["range"]
    return {"ur10": {"environment_modulus": params["environment_modulus"]},
            "sensor": sensor, "estimator": estimator}


def evaluate_ur10(summary, logs, params, tolerances=UR10_TOLERANCES):
    """(errors, limits, nan_signals, reasons) of a ur10_faults trial on its
    task axes: UR10_TOLERANCES_NOTE. NaN readings are allowed only where the
    trial asked for NaN dropouts."""
    errors = _final_errors(summary)
    errors["contact_losses"] = np.asarray(summary["contact_losses_after_detection"], float)
    n = len(errors["contact_losses"])
    limits = {key: np.full(n, float(tolerances[key]))
              for key in ("k_relative", "p_e_m", "force_relative", "contact_losses")}
    allowed = ("measured_force",) if params.get("fault") == "dropouts_nan" else ()
    errors, limits, nan_signals, reasons = _judge(errors, limits, _non_finite(logs, allowed),
                                                  axes="".join(summary["axes"]))
    if any(t is None for t in summary["detection_time_s"]):
        reasons.insert(1 if nan_signals else 0, "no contact detected")
    return errors, limits, nan_signals, reasons


def _ur10_extras(records):
    by_fault = {}
    for fault in UR10_FAULTS:
        mine = [r for r in records if (r.get("params") or {}).get("fault") == fault]
        c = _count(mine)
        by_fault[fault] = {"trials": c["done"], "succeeded": c["succeeded"],
                           "failed": c["failed"], "crashes": c["crashes"]}
    criteria = {}
    for criterion in UR10_CRITERIA:
        criteria[criterion] = sum(
            1 for r in records if r["status"] == "failed"
            and any(why.startswith(criterion) for why in r.get("reasons", [])))
    return {"by_fault": by_fault, "failures_by_criterion": criteria,
            "outlier_threshold_with_spikes": UR10_OUTLIER_THRESHOLD,
            "not_drawn": UR10_EXCLUDED}


# -- campaigns ------------------------------------------------------------------

@dc.dataclass(frozen=True)
class Campaign:
    """What differs between campaigns; the machinery below is shared.
    draw(seed) -> params; overrides(params, base_scenario, seed) -> nested
    dict over the base; evaluate(summary, logs, scenario, params) ->
    (errors, limits, nan_signals, reasons); summary_extras(records) -> dict
    added to summary.json."""
    name: str
    base: str
    base_text: str
    ranges: dict
    tolerances: dict
    tolerances_note: str
    draw: object
    overrides: object
    evaluate: object
    summary_extras: object
    description: str


class SweepError(ValueError):
    """A campaign that cannot start as asked (one line, names the option)."""


def get_campaign(campaign):
    """The Campaign named `campaign` (or `campaign` itself)."""
    if isinstance(campaign, Campaign):
        return campaign
    try:
        return CAMPAIGNS[campaign]
    except KeyError:
        raise SweepError(f"--campaign: must be one of {', '.join(CAMPAIGNS)} "
                         f"(got {campaign!r})") from None


def resolve_base(campaign, base=None, base_text=None):
    """(base, base_text) of a campaign: None, or the point-mass defaults of
    the older signatures, mean the campaign's own."""
    c = get_campaign(campaign)
    if base is None or (base == BASE_SCENARIO and c.name != DEFAULT_CAMPAIGN):
        base = c.base
    if base_text is None or (base_text == BASE_TEXT and c.name != DEFAULT_CAMPAIGN):
        base_text = c.base_text
    return base, base_text


def with_duration(base_text, duration):
    """The base text with its simulated time replaced by `duration` s."""
    line = f"simulation_duration: {float(duration)!r}"
    text, n = re.subn(r"(?m)^simulation_duration:.*$", line, base_text)
    return text if n else base_text.rstrip("\n") + "\n" + line + "\n"


# -- one trial, run -------------------------------------------------------------

def run_trial(seed, base=BASE_SCENARIO, base_text=BASE_TEXT, index=None,
              campaign=DEFAULT_CAMPAIGN):
    """Simulate the trial with this seed; returns its result record (a
    JSON-able dict). Never raises: an exception (a bad campaign name too)
    is a crash record with its one-line error."""
    started = time.perf_counter()
    record = {"index": index, "seed": int(seed), "base": base,
              "params": None, "status": "crash"}
    if campaign != DEFAULT_CAMPAIGN:
        record["campaign"] = campaign if isinstance(campaign, str) else campaign.name
    try:
        from diagrams.run import SimulationError, simulate
        from diagrams.results import summarize
        c = get_campaign(campaign)
        base, base_text = resolve_base(c, base, base_text)
        record["base"] = base
        record["params"] = c.draw(seed)
        scenario = trial_scenario(seed, base, base_text, c)
        try:
            station, logs, wall = simulate(scenario, progress=None)
        except SimulationError as e:  # the run's verdict, kept with the crash
            record["verdict"] = e.verdict
            raise
        summary = summarize(scenario, f"sweep_{seed}", logs, wall, station.axes, station.truth)
        errors, limits, nan_signals, reasons = c.evaluate(summary, logs, scenario,
                                                          record["params"])
        record.update({
            "status": "ok" if not reasons else "failed",
            "success": not reasons,
            "verdict": summary["verdict"],
            "nan": bool(nan_signals),
            "reasons": reasons,
            "errors": errors,
            "limits": limits,
            "truth": summary["truth"],
            "estimate": summary["estimate"],
            "force_final": summary["force_final"],
            "force_desired": summary["force_desired"],
            "detection_time_s": summary["detection_time_s"][0],
            "contact_losses_after_detection": summary["contact_losses_after_detection"],
            "force_overshoot": summary["force_overshoot"],
            "sim_wall_time_s": wall,
        })
    except Exception as e:  # noqa: BLE001 - a crash is a result
        record.update({"status": "crash", "success": False, "nan": False,
                       "error": one_line_error(e),
                       "traceback": traceback.format_exc(limit=8)})
    record["wall_time_s"] = time.perf_counter() - started
    return record


COMPARED_FIELDS = ("status", "params", "errors", "estimate", "force_final", "reasons", "error")


def _close(a, b, rtol):
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], rtol) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_close(x, y, rtol) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        if a is None or b is None or isinstance(a, (bool, str)) or isinstance(b, (bool, str)):
            return False
        return (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=rtol,
                                                                  abs_tol=1e-15)
    return a == b


def records_match(a, b, rtol=1e-9):
    """Whether two results of one trial agree (COMPARED_FIELDS, numbers to
    rtol: reruns agree to about 1e-15, not bit for bit, because BLAS
    reductions depend on memory alignment)."""
    return all(_close(a.get(k), b.get(k), rtol) for k in COMPARED_FIELDS)


def one_line_error(e):
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


# -- results on disk ------------------------------------------------------------

def trial_path(out_dir, index):
    return Path(out_dir) / "trials" / f"{index:05d}.json"


def write_json_atomic(path, data):
    """Write JSON to path via a temporary file in the same directory and
    os.replace, so a reader (or an interrupted run) never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, allow_nan=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def read_trial(out_dir, index):
    """The recorded result of trial `index`, or None (missing or unreadable:
    a file cut short is treated as not written)."""
    try:
        with open(trial_path(out_dir, index)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _manifest(seed, base, base_text, campaign=DEFAULT_CAMPAIGN):
    m = {"version": SWEEP_VERSION, "seed": int(seed), "base": base, "base_text": base_text}
    c = get_campaign(campaign)
    if c.name != DEFAULT_CAMPAIGN:  # point-mass manifests as they always were
        m.update({"campaign": c.name, "ranges": c.ranges})
    return m


def manifest_campaign(manifest):
    """The campaign a sweep.json describes (point_mass if it does not say)."""
    return manifest.get("campaign", DEFAULT_CAMPAIGN)


def _same_campaign(have, want):
    """Same campaign, version, seed, base, ranges and base settings
    (comments and layout of the base text aside)."""
    import yaml
    try:
        return (manifest_campaign(have) == manifest_campaign(want)
                and have["version"] == want["version"] and have["seed"] == want["seed"]
                and have["base"] == want["base"]
                and have.get("ranges") == want.get("ranges")
                and yaml.safe_load(have["base_text"]) == yaml.safe_load(want["base_text"]))
    except (KeyError, TypeError, AttributeError, yaml.YAMLError):
        return False


def check_manifest(out_dir, seed, base, base_text, campaign=DEFAULT_CAMPAIGN):
    """DIR/sweep.json records what a campaign directory holds; resuming it
    as another campaign, or with another seed, base or ranges, would mix
    two campaigns."""
    path = Path(out_dir) / "sweep.json"
    want = _manifest(seed, base, base_text, campaign)
    if path.exists():
        try:
            have = json.loads(path.read_text())
        except ValueError:
            have = None
        if isinstance(have, dict) and manifest_campaign(have) != manifest_campaign(want):
            raise SweepError(f"--campaign: {out_dir} holds a {manifest_campaign(have)} "
                             f"campaign, not {manifest_campaign(want)} ({path}); use another "
                             "--out or remove it")
        if not _same_campaign(have, want):
            if isinstance(have, dict) and have.get("seed") != want["seed"]:
                what = "seed"
            elif isinstance(have, dict) and have.get("ranges") != want.get("ranges"):
                what = "set of ranges"
            else:
                what = "base scenario"
            raise SweepError(f"--out: {out_dir} holds a campaign with another {what} "
                             f"({path}); use another --out or remove it")
    else:
        write_json_atomic(path, want)


def read_manifest(out_dir):
    try:
        return json.loads((Path(out_dir) / "sweep.json").read_text())
    except (OSError, ValueError):
        return None


# -- the campaign's progress and summary -----------------------------------------

def _progress_line(done, total, counts, record, stream):
    if stream is None:
        return
    status = record["status"]
    if status == "crash":
        detail = record.get("error", "")
    else:
        e = record["errors"]

        def worst(key):
            return max((v for v in e[key] if v is not None), default=float("nan"))
        detail = (f"k {100 * worst('k_relative'):.2f} %, p_e {1e3 * worst('p_e_m'):.3f} mm, "
                  f"F {100 * worst('force_relative'):.2f} %")
        if status == "failed":
            detail += " | " + "; ".join(record["reasons"][:2])
    stream.write(f"[{done}/{total}] trial {record['index']:05d} seed {record['seed']}: "
                 f"{status} ({detail}) {record['wall_time_s']:.1f} s | done {counts['done']}, "
                 f"succeeded {counts['succeeded']}, failed {counts['failed']}, "
                 f"crashed {counts['crashes']}\n")
    stream.flush()


def _count(records):
    c = {"done": 0, "succeeded": 0, "failed": 0, "crashes": 0}
    for r in records:
        c["done"] += 1
        if r["status"] == "crash":
            c["crashes"] += 1
        elif r.get("success"):
            c["succeeded"] += 1
        else:
            c["failed"] += 1
    return c


def _percentiles(values):
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], float)
    if v.size == 0:
        return {"median": None, "p90": None, "p99": None, "max": None, "n": 0}
    p = np.percentile(v, [50, 90, 99])
    return {"median": float(p[0]), "p90": float(p[1]), "p99": float(p[2]),
            "max": float(v.max()), "n": int(v.size)}


def _passes_with(record, p_e_noise_sigmas=None, p_e_floor=None):
    """Whether a non-crashed point-mass record passes with another p_e
    tolerance (the other criteria unchanged)."""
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


TOLERANCES_NOTE = (
    "per axis, on the final values: |k - k_true| <= 5 % k_true; |p_e - p_e_true| <= 0.5 mm "
    "+ 3 noise_std / k_true; |F_final - F_d| <= 5 % F_d + 3 noise_std (the true force at the "
    "end); no non-finite logged value; no exception. b is reported, not judged. The p_e noise "
    "term: eq. (9) at the window's means extrapolates the window's fit from there to the "
    "surface, on a soft surface over most of the F_d / k press, which scales the k error (a "
    "noise_std / k multiple) by that depth. success_with_stricter_p_e gives the counts at "
    "1 noise_std / k and at 0.5 mm flat.")


def _point_mass_extras(records):
    return {
        "success_with_stricter_p_e": {
            "p_e 0.5 mm + 1 noise_std / k": sum(_passes_with(r, p_e_noise_sigmas=1.0)
                                                for r in records),
            "p_e 0.5 mm": sum(_passes_with(r, p_e_noise_sigmas=0.0) for r in records),
        },
        "contact_time_s": CONTACT_TIME,
    }


ERROR_KEYS = ("k_relative", "b_relative", "b_abs", "p_e_m", "force_relative")


def count_verdicts(records):
    """{verdict: trials} over the records, most frequent first; a record
    with no verdict (a crash before or outside the simulation) counts as
    "crash"."""
    counts = collections.Counter(r.get("verdict") or "crash" for r in records)
    return dict(counts.most_common())


def summarize_sweep(records, seed, trials, base, base_text, wall_time_s, ran, workers,
                    scheduler, previous=None, campaign=DEFAULT_CAMPAIGN):
    """The campaign's summary.json dictionary from its trial records.
    previous: the summary an earlier invocation of the same campaign wrote
    (its wall time is carried into campaign_wall_time_s)."""
    c = get_campaign(campaign)
    counts = _count(records)
    errors = {}
    for key in ERROR_KEYS:
        errors[key] = _percentiles(v for r in records if r["status"] != "crash"
                                   for v in r["errors"][key])
    failed = [r for r in records if r["status"] != "ok"]
    before = 0.0
    if previous:
        before = previous.get("campaign_wall_time_s", previous.get("wall_time_s")) or 0.0
    extras = c.summary_extras(records)
    return {
        "campaign": c.name,
        "trials": trials,
        "recorded": counts["done"],
        "complete": counts["done"] == trials,
        "succeeded": counts["succeeded"],
        "failed": counts["failed"],
        "crashes": counts["crashes"],
        "nan_count": sum(1 for r in records if r.get("nan")),
        "verdicts": count_verdicts(records),
        "success_rate": counts["succeeded"] / trials if trials else None,
        "error_percentiles": errors,
        "error_percentiles_note": "over every axis of every trial that did not crash; "
                                  "k, b, force relative to the truth (b: to max(b, 1e-12), "
                                  "so b_abs in N s/m is the useful one near b = 0); p_e in m",
        "tolerances": c.tolerances,
        "tolerances_note": c.tolerances_note,
        **{key: value for key, value in extras.items() if key != "contact_time_s"},
        "ranges": c.ranges,
        "failure_seeds": [r["seed"] for r in failed],
        "failures": [{"index": r["index"], "seed": r["seed"], "status": r["status"],
                      "why": r.get("error") or "; ".join(r.get("reasons", []))}
                     for r in failed],
        "seed": int(seed),
        "base": base,
        "base_text": base_text,
        **({"contact_time_s": extras["contact_time_s"]} if "contact_time_s" in extras else {}),
        "wall_time_s": wall_time_s,
        "campaign_wall_time_s": before + wall_time_s,
        "invocations": (previous.get("invocations", 1) if previous else 0) + 1,
        "ran_this_invocation": ran,
        "resumed": counts["done"] - ran,
        "trial_wall_time_s": _percentiles(r["wall_time_s"] for r in records),
        "workers": workers,
        "scheduler": scheduler,
        "rerun": "scripts/sweep.py --rerun SEED --out DIR"
        + ("" if c.name == DEFAULT_CAMPAIGN else f" --campaign {c.name}"),
    }


def run_sweep(trials, seed, out_dir, workers=None, scheduler=None, base=BASE_SCENARIO,
              base_text=BASE_TEXT, progress=sys.stderr, trial_fn=run_trial,
              campaign=DEFAULT_CAMPAIGN):
    """Run (or resume) a campaign of `trials` trials into out_dir; returns
    its summary (also written to out_dir/summary.json; an interrupted run
    writes one with complete = false before it re-raises).

    workers: local processes (default os.cpu_count()); scheduler: a Dask
    scheduler address, which replaces the local processes. trial_fn(seed,
    base, base_text, index) -> record is what runs (a module-level function,
    so that it pickles; the default, run_trial, runs the campaign's trial).
    campaign: a name in CAMPAIGNS; base and base_text: see resolve_base.
    A directory holding another campaign raises SweepError."""
    started = time.perf_counter()
    c = get_campaign(campaign)
    base, base_text = resolve_base(c, base, base_text)
    if trial_fn is run_trial and c.name != DEFAULT_CAMPAIGN:
        trial_fn = functools.partial(run_trial, campaign=c.name)
    out = Path(out_dir)
    _base_scenario(base, base_text)  # a bad base fails here, once
    # An unreachable scheduler fails here, before anything is written.
    client = _connect(scheduler) if scheduler else None
    try:
        return _sweep(trials, seed, out, workers, scheduler, client, base, base_text,
                      progress, trial_fn, started, c.name)
    finally:
        if client is not None:
            client.close()


def _sweep(trials, seed, out, workers, scheduler, client, base, base_text, progress,
           trial_fn, started, campaign=DEFAULT_CAMPAIGN):
    out.mkdir(parents=True, exist_ok=True)
    check_manifest(out, seed, base, base_text, campaign)
    try:
        previous = json.loads((out / "summary.json").read_text())
    except (OSError, ValueError):
        previous = None
    records, pending = {}, []
    for i in range(trials):
        r = read_trial(out, i)
        if r is not None and r.get("seed") == trial_seed(seed, i):
            records[i] = r
        else:
            pending.append(i)
    counts = _count(records.values())
    if progress is not None and records:
        progress.write(f"resuming: {len(records)} of {trials} trials already in "
                       f"{out / 'trials'}\n")
    workers = workers or os.cpu_count() or 1
    ran = 0

    def finished(i, record):
        nonlocal ran, counts
        record["index"] = i
        write_json_atomic(trial_path(out, i), record)
        records[i] = record
        ran += 1
        counts = _count(records.values())
        _progress_line(len(records), trials, counts, record, progress)

    def crashed(i, e):
        rec = {"index": i, "seed": trial_seed(seed, i), "base": base, "params": None,
               "status": "crash", "success": False, "nan": False,
               "error": one_line_error(e), "wall_time_s": 0.0}
        if campaign != DEFAULT_CAMPAIGN:
            rec["campaign"] = campaign
        finished(i, rec)

    def summary():
        done = [records[i] for i in sorted(records)]
        result = summarize_sweep(done, seed, trials, base, base_text,
                                 time.perf_counter() - started, ran,
                                 None if scheduler else workers, scheduler, previous,
                                 campaign)
        write_json_atomic(out / "summary.json", result)
        return result

    try:
        if pending and scheduler:
            _run_dask(client, pending, seed, base, base_text, trial_fn, finished, crashed)
        elif pending:
            _run_local(min(workers, len(pending)), pending, seed, base, base_text, trial_fn,
                       finished, crashed)
    except BaseException:
        summary()  # what finished, with complete = false
        raise
    return summary()


def _run_local(workers, pending, seed, base, base_text, trial_fn, finished, crashed):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    # spawn: a fresh interpreter per worker (pydrake is not fork-safe).
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as ex:
        futures = {ex.submit(trial_fn, trial_seed(seed, i), base, base_text, i): i
                   for i in pending}
        try:
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    record = fut.result()
                except BrokenProcessPool:
                    raise
                except Exception as e:  # noqa: BLE001 - the trial function raised
                    crashed(i, e)
                    continue
                finished(i, record)
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise


def _connect(address):
    """A Dask client on the scheduler at address (dask imported only here)."""
    from dask.distributed import Client
    try:
        return Client(address)
    except (OSError, ValueError, TypeError) as e:  # refused, timed out, malformed
        raise SweepError(f"--scheduler: cannot reach {address}: "
                         + " ".join(str(e).split())) from None


def _run_dask(client, pending, seed, base, base_text, trial_fn, finished, crashed):
    from dask.distributed import as_completed
    futures = {}
    for i in pending:
        fut = client.submit(trial_fn, trial_seed(seed, i), base, base_text, i, pure=False)
        futures[fut] = i
    try:
        for fut in as_completed(list(futures)):
            i = futures[fut]
            if fut.status == "error":
                crashed(i, fut.exception())
                continue
            try:
                record = fut.result()
            except Exception as e:  # noqa: BLE001 - the trial function raised
                crashed(i, e)
                continue
            finished(i, record)
    except BaseException:
        client.cancel(list(futures))
        raise


def report(summary):
    """A few lines for the terminal."""
    e = summary["error_percentiles"]

    def row(key, scale, unit):
        p = e[key]
        if p["n"] == 0:
            return f"  {key:15s} -"
        return (f"  {key:15s} median {scale * p['median']:.4g}, p90 {scale * p['p90']:.4g}, "
                f"p99 {scale * p['p99']:.4g}, max {scale * p['max']:.4g} {unit}")
    partial = "" if summary["complete"] else f" (only {summary['recorded']} recorded)"
    name = summary.get("campaign", DEFAULT_CAMPAIGN)
    which = "" if name == DEFAULT_CAMPAIGN else f"campaign {name}, "
    lines = [
        f"sweep: {summary['trials']} trials ({which}seed {summary['seed']}, "
        f"base {summary['base']}): "
        f"{summary['succeeded']} succeeded, {summary['failed']} failed, "
        f"{summary['crashes']} crashed, {summary['nan_count']} with NaN{partial}; "
        f"{summary['campaign_wall_time_s']:.1f} s wall ({summary['ran_this_invocation']} run "
        f"in this invocation, {summary['wall_time_s']:.1f} s; {summary['resumed']} resumed)",
        "  errors over all axes:",
        row("k_relative", 100, "%"), row("b_relative", 100, "%"), row("b_abs", 1, "N s/m"),
        row("p_e_m", 1e3, "mm"), row("force_relative", 100, "%"),
    ]
    if summary.get("verdicts"):
        lines.insert(1, "  verdicts: " + ", ".join(
            f"{verdict} {n}" for verdict, n in summary["verdicts"].items()))
    if "success_with_stricter_p_e" in summary:
        lines.append("  passing with a stricter p_e tolerance: " + ", ".join(
            f"{what}: {n}" for what, n in summary["success_with_stricter_p_e"].items()))
    if "by_fault" in summary:
        lines.append("  per fault (succeeded/trials): " + ", ".join(
            f"{fault} {c['succeeded']}/{c['trials']}" for fault, c in summary["by_fault"].items()))
        lines.append("  failures caught by: " + ", ".join(
            f"{what} {n}" for what, n in summary["failures_by_criterion"].items()))
    if summary["failure_seeds"]:
        shown = ", ".join(str(s) for s in summary["failure_seeds"][:10])
        more = len(summary["failure_seeds"]) - 10
        rerun = "scripts/sweep.py --rerun SEED" + (
            "" if name == DEFAULT_CAMPAIGN else f" --campaign {name}")
        lines.append(f"  failure seeds: {shown}{f' (+{more} more)' if more > 0 else ''}"
                     f"  (rerun one: {rerun})")
    return "\n".join(lines)


def _evaluate_point_mass(summary, logs, scenario, params):
    return evaluate(summary, logs, scenario.sensor.noise_std)


def _evaluate_ur10(summary, logs, scenario, params):
    return evaluate_ur10(summary, logs, params)


def _campaigns():
    return {
        DEFAULT_CAMPAIGN: Campaign(
            DEFAULT_CAMPAIGN, BASE_SCENARIO, BASE_TEXT, RANGES, TOLERANCES, TOLERANCES_NOTE,
            draw_trial, trial_overrides, _evaluate_point_mass, _point_mass_extras,
            "the point-mass loop: random environments, noise and beta"),
        "ur10_faults": Campaign(
            "ur10_faults", UR10_BASE_SCENARIO, UR10_BASE_TEXT, UR10_RANGES, UR10_TOLERANCES,
            UR10_TOLERANCES_NOTE, draw_ur10_trial, ur10_overrides, _evaluate_ur10,
            _ur10_extras, "the UR10 pressing the plate: random stiffness, noise, bias and "
            "one sensor fault"),
    }


CAMPAIGNS = _campaigns()
