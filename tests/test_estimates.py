"""System tests of what the estimates are worth through Drake's Simulator:
the UR10 plate's damping with the sensor's low-pass modelled, the standard
errors and has_estimate in the results, Hunt-Crossley contact, and the
cumulative cost against the window under noise."""

import numpy as np
import pytest

from diagrams.results import summarize
from diagrams.run import simulate
from diagrams.scenario import load_scenario

# Every imperfection of the UR10 sensor off but its low-pass.
FILTER_ONLY = ("noise_std: [0, 0, 0], bias_walk_std: [0, 0, 0], quantum: 0.0, "
               "lowpass_cutoff_hz: {hz}")

# The BFGS variants by mode.
TAGS = {"windowed": "!BfgsWindowed", "cumulative": "!BfgsCumulative"}


def final(name, text=None):
    scenario = load_scenario(name, text)
    station, logs, wall = simulate(scenario)
    return summarize(scenario, name, logs, wall, station.axes, station.truth), logs


def relative(summary, key):
    return (np.array(summary["estimate"][key]) - summary["truth"][key]) / summary["truth"][key]


def test_plate_estimate_with_its_standard_errors():
    s, logs = final("ur10_aluminium_plate")
    assert s["estimate"]["has_estimate"] == [True]
    assert abs(relative(s, "k")[0]) < 0.02
    assert abs(relative(s, "b")[0]) < 0.10  # unfiltered regressors: 25 % low
    k_std = s["estimate"]["k_std"][0]
    assert 0.0 < k_std < 0.05 * s["estimate"]["k"][0]
    # has_estimate rises with the first accepted fit: the prior is never published as one.
    has = logs["has_estimate"][:, 2] > 0.5
    assert has.any() and np.all(logs["stiffness"][has, 2] != 1000.0)
    assert np.all(np.isnan(logs["stiffness_std"][~has, 2]))


def test_plate_estimates_over_seeds_within_target_and_their_standard_errors():
    """The plate's whole-contact fit over sensor seeds 0-3 at the scenario's
    noise: b within 5 % (median), k within 2 %, the truth within three
    standard errors on every run (docs/design.md measures 16 seeds)."""
    k_err, b_err = [], []
    for seed in range(4):
        s, _ = final("ur10_aluminium_plate", "{sensor: {seed: %d}}" % seed)
        est, truth = s["estimate"], s["truth"]
        for key in ("k", "b", "p_e"):
            assert abs(est[key][0] - truth[key][0]) <= 3.0 * est[key + "_std"][0], (seed, key)
        k_err.append(abs(relative(s, "k")[0]))
        b_err.append(abs(relative(s, "b")[0]))
    assert np.median(b_err) < 0.05 and np.median(k_err) < 0.02, (b_err, k_err)
    assert max(k_err) < 0.02


def test_regressors_through_the_sensors_lowpass_remove_the_damping_bias():
    """Noise-free with a 20 Hz sensor filter: b 164 % off with the regressors
    unfiltered, within 2 % with them through the same filter."""
    sensor = FILTER_ONLY.format(hz=20.0)
    plain, _ = final("ur10_aluminium_plate", "{sensor: {%s}, estimator: !BfgsCumulative {"
                     "lowpass_cutoff_hz: 0.0}}" % sensor)
    matched, _ = final("ur10_aluminium_plate", "{sensor: {%s}, estimator: !BfgsCumulative {"
                       "lowpass_cutoff_hz: 20.0}}" % sensor)
    assert abs(relative(plain, "b")[0]) > 0.5
    assert abs(relative(matched, "b")[0]) < 0.02
    assert abs(relative(matched, "k")[0]) < 0.005


@pytest.mark.parametrize("name, mode", [("ur10_aluminium_plate_lagged", "windowed"),
                                        ("ur10_aluminium_plate_lagged", "cumulative"),
                                        ("ur10_balloon_linear", "cumulative")])
def test_hunt_crossley_contact_accepts_fits_within_15_percent(name, mode):
    """Under the lagged approximation (F = k x (1 + d x')) the Kelvin-Voigt
    fit is accepted and ends within 15 % on k; on the balloon the 20-sample
    window never passes its gate (it holds the prior), the whole contact
    does."""
    s, _ = final(name, "{estimator: %s {}, station: {contact_approximation: lagged}}"
                 % TAGS[mode])
    assert s["estimate"]["has_estimate"] == [True]
    assert abs(relative(s, "k")[0]) < 0.15


def test_cumulative_beats_the_window_on_noisy_sim1():
    text = ("{sensor: {noise_std: [0.15, 0.15, 0.15], seed: 3}, estimator: %s {}, "
            "simulation_duration: 2.0, safety: {max_force: 1.0e9, max_tip_speed: 100, "
            "max_penetration: 10}}")
    errors = {mode: np.abs(relative(final("paper_sim1", text % TAGS[mode])[0], "k"))
              for mode in ("windowed", "cumulative")}
    # The window ends on whatever its last accepted 20 samples said (y: 5.8 %).
    assert errors["cumulative"].max() < 0.25 * errors["windowed"].max()
    assert np.all(errors["cumulative"] < 0.01)
