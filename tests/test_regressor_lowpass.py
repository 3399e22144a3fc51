"""The regressor low-pass in front of any estimator (systems/regressor_lowpass.py):
the paper's estimator's own filter, sample for sample and bit for bit, chosen
from the scenario (estimator.lowpass_cutoff_hz), and what it does for RLS and
the offline fit when the reading went through the sensor's low-pass."""

import math

import numpy as np
import pytest

from campaigns.comparison import offline_fit, run_errors, run_overrides
from diagrams.estimators import make_estimator
from diagrams.results import summarize
from diagrams.run import simulate
from diagrams.scenario import load_scenario, overridden
from systems.bfgs_estimator_base import BfgsEstimatorBase
from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator
from systems.impedance_fit import LOWPASS
from systems.regressor_lowpass import (RegressorLowpass, RegressorLowpassEstimator,
                                       lowpass_series)
from systems.rls_impedance_estimator import RlsImpedanceEstimator
from systems.thresholded_force_sensor import lowpass_coefficient

PERIOD, CUTOFF = 0.01, 50.0
FD = np.array([10.0, 20.0, 50.0])


def samples(n=60, seed=3):
    """(force, contact, state) rows: free motion, contact with a
    non-finite reading and a non-finite state among them, free motion again."""
    rng = np.random.default_rng(seed)
    state = rng.standard_normal((n, 6))
    contact = np.zeros(n)
    contact[10:45] = 1.0
    force = np.where(contact[:, None] > 0, 5.0 + rng.random((n, 3)), 0.0)
    force[20, 1] = math.nan  # a dropout read as NaN: the sample is rejected
    state[30, 4] = math.nan  # a non-finite state in contact
    state[50, 0] = math.nan  # and in free motion
    return force, contact, state


def feed(system, force, contact, state, read=None):
    """Fix the rows one by one on the system's ports and advance its state;
    read(context) before each update, if given, is collected."""
    context = system.CreateDefaultContext()
    system.GetInputPort("desired_force").FixValue(context, FD)
    out = []
    for f, c, x in zip(force, contact, state):
        system.GetInputPort("measured_force").FixValue(context, f)
        system.GetInputPort("contact").FixValue(context, [c])
        system.GetInputPort("measured_state").FixValue(context, x)
        if read is not None:
            out.append(read(context))
        context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context))
    return context, out


@pytest.mark.parametrize("mode", ["windowed", "cumulative"])
def test_the_stage_is_the_bfgs_estimators_own_filter_bit_for_bit(mode):
    """After every sample the stage's state equals the paper's estimator's
    filtered regressors (its state group 6) exactly, and at every sample
    the filter takes, the stage's output is the new filtered value: the
    same samples taken (free motion too; a rejected contact sample leaves
    both as they were) and the same floating-point operations."""
    force, contact, state = samples()
    stage = RegressorLowpass(PERIOD, CUTOFF)
    bfgs = BfgsImpedanceEstimator(PERIOD, [1000.0, 0.0], mode=mode, lowpass_cutoff_hz=CUTOFF)
    _, stage_rows = feed(stage, force, contact, state, lambda c: (
        stage.get_output_port().Eval(c).copy(), c.get_discrete_state(0).value().copy()))
    context, bfgs_rows = feed(bfgs, force, contact, state,
                              lambda c: c.get_discrete_state(bfgs._filtered).value().copy())
    bfgs_after = bfgs_rows[1:] + [context.get_discrete_state(bfgs._filtered).value().copy()]
    stage_after = [before for _, before in stage_rows[1:]]
    taken = 0
    for n in range(len(force) - 1):
        assert np.array_equal(stage_after[n], bfgs_after[n]), n
        if not np.array_equal(bfgs_after[n], bfgs_rows[n]):  # the sample was taken
            taken += 1
            assert np.array_equal(stage_rows[n][0], bfgs_after[n][:6]), n
    # every sample but the NaN reading (in contact) and the two NaN states
    assert taken == len(force) - 1 - 3


def test_a_peer_behind_the_stage_reads_the_filtered_state():
    """RegressorLowpassEstimator: the estimator's ports, its period, and the
    estimator inside fed the stage's output (the same as RLS fed the filtered
    rows directly)."""
    force, contact, state = samples()
    state = np.nan_to_num(state)
    force = np.nan_to_num(force, nan=5.0)
    wrapped = RegressorLowpassEstimator(RlsImpedanceEstimator(PERIOD, [1000.0, 0.0]), CUTOFF)
    inner = RlsImpedanceEstimator(PERIOD, [1000.0, 0.0])
    assert wrapped.period == PERIOD
    assert [wrapped.get_input_port(i).get_name() for i in range(wrapped.num_input_ports())] \
        == [inner.get_input_port(i).get_name() for i in range(inner.num_input_ports())]
    assert [wrapped.get_output_port(i).get_name()
            for i in range(wrapped.num_output_ports())] \
        == [inner.get_output_port(i).get_name() for i in range(inner.num_output_ports())]
    alpha = lowpass_coefficient(CUTOFF, PERIOD)
    filtered = np.column_stack([lowpass_series(state[:, j], alpha) for j in range(6)])
    a, _ = feed(wrapped, force, contact, state)
    b, _ = feed(inner, force, contact, filtered)
    assert np.array_equal(wrapped.GetOutputPort("estimate").Eval(a),
                          inner.GetOutputPort("estimate").Eval(b))


def test_the_scenario_selects_the_stage_for_a_peer_and_the_own_filter_for_bfgs():
    base = load_scenario("paper_sim1")
    rls = load_scenario("paper_sim1", "{estimator: !Rls {lowpass_cutoff_hz: 50.0}}")
    assert isinstance(make_estimator(rls.estimator), RegressorLowpassEstimator)
    plain = load_scenario("paper_sim1", "{estimator: !Rls {}}")
    assert isinstance(make_estimator(plain.estimator), RlsImpedanceEstimator)
    bfgs = make_estimator(load_scenario(
        "paper_sim1", "{estimator: {lowpass_cutoff_hz: 50.0}}").estimator)
    assert isinstance(bfgs, BfgsEstimatorBase)
    assert bfgs.CreateDefaultContext().get_numeric_parameter(0).GetAtIndex(LOWPASS) == \
        lowpass_coefficient(50.0, bfgs.period)
    assert base.estimator.lowpass_cutoff_hz == 0.0
    # a peer chosen on the plate keeps the scenario's cutoff (the field is shared)
    plate = load_scenario("ur10_aluminium_plate", "{estimator: !Ekf {}}")
    assert plate.estimator.lowpass_cutoff_hz == 50.0


def test_the_offline_fit_filters_with_the_same_arithmetic():
    """A Kelvin-Voigt force through the low-pass: the offline fit on the raw
    kinematics biases b, on the filtered ones recovers k, b and p_e; its filter
    is the stage's, bit for bit."""
    k, b, pe, dt = 9000.0, 20.0, 0.0, PERIOD
    t = np.arange(400) * dt
    p = 2e-3 + 1e-3 * np.sin(7.0 * t) + 5e-4 * np.sin(19.0 * t)
    v = 7e-3 * np.cos(7.0 * t) + 9.5e-3 * np.cos(19.0 * t)
    alpha = lowpass_coefficient(CUTOFF, dt)
    force = lowpass_series(k * (p - pe) + b * v, alpha)
    raw = offline_fit(force, p, v, 1000.0, 0.0)
    matched = offline_fit(force, p, v, 1000.0, 0.0, alpha)
    assert abs(raw["b"] - b) / b > 0.05
    assert abs(matched["k"] - k) / k < 1e-6 and abs(matched["b"] - b) / b < 1e-5
    assert abs(matched["p_e"] - pe) < 1e-9
    stage = RegressorLowpass(dt, CUTOFF)
    x = np.zeros((len(t), 6))
    x[:, 0], x[:, 3] = p, v
    _, y = feed(stage, np.ones((len(t), 3)), np.ones(len(t)), x,
                lambda c: stage.get_output_port().Eval(c).copy())
    y = np.array(y)
    assert np.array_equal(y[:, 0], lowpass_series(p, alpha))
    assert np.array_equal(y[:, 3], lowpass_series(v, alpha))


def plate_errors(cutoff_hz):
    """The final errors of RLS on the UR10 plate at level 0 (the comparison's
    run), its regressors through the 50 Hz filter or not."""
    name = "ur10_aluminium_plate"
    scenario = overridden(load_scenario(name, run_overrides(name, "rls", "0", 0)),
                          f"{{estimator: {{lowpass_cutoff_hz: {cutoff_hz!r}}}}}")
    station, logs, wall = simulate(scenario)
    s = summarize(scenario, name, logs, wall, station.axes, station.truth)
    return run_errors(s["estimate"], s["truth"])


def test_the_shared_lowpass_removes_the_plates_damping_bias_for_rls():
    """The plate's sensor low-passes the reading at 50 Hz (on at level 0):
    RLS on the raw kinematics ends with b 23 % off; behind the same filter
    on its regressors within 0.1 % (k within 0.05 %, p_e within 1 um)."""
    raw, filtered = plate_errors(0.0), plate_errors(50.0)
    assert raw["b_relative"][0] > 0.2
    assert filtered["b_relative"][0] < 1e-3
    assert filtered["k_relative"][0] < 5e-4
    assert filtered["p_e_m"][0] < 1e-6
