"""The estimator system a scenario's `estimator:` variant names, made from
that variant's own fields.

Every estimator is an ImpedanceEstimatorBase (a peer behind the regressor
low-pass, a Diagram with its ports): the same ports, so any of them drops in
where the paper's estimator stands. Each variant's fields are its
system's keyword arguments (their constructors document them); the plane
estimator (`!BfgsPlane`) is the plane task's (diagrams/tasks.py).

A variant with scale-aware defaults (a `scale_aware(threshold)` method: the
EKF's covariances, diagrams/scenario.py `Ekf`) leaves them unset in the
scenario; `scale_aware_scenario` fills them from the scenario's k0 and
sensor threshold where the loop is built (diagrams/run.py build_station),
and `make_estimator` from its `threshold` argument."""

import copy
import dataclasses as dc

from pydrake.systems.primitives import Demultiplexer

from diagrams.scenario import (BfgsCumulative, BfgsPaperLiteral, BfgsPlane, BfgsWindowed,
                               Ekf, HuntCrossley, Naive, Rls)
from systems import compiled
from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator
from systems.ekf_impedance_estimator import EkfImpedanceEstimator
from systems.hunt_crossley_estimator import HuntCrossleyEstimator
from systems.impedance_estimator_base import ESTIMATE_PORTS
from systems.naive_impedance_estimator import NaiveImpedanceEstimator
from systems.regressor_lowpass import RegressorLowpassEstimator
from systems.rls_impedance_estimator import RlsImpedanceEstimator

# Each per-axis variant's system (the BFGS variants: the paper's estimator in
# that mode).
SYSTEMS = {
    BfgsWindowed: lambda **kw: BfgsImpedanceEstimator(mode="windowed", **kw),
    BfgsCumulative: lambda **kw: BfgsImpedanceEstimator(mode="cumulative", **kw),
    BfgsPaperLiteral: lambda **kw: BfgsImpedanceEstimator(mode="paper_literal", **kw),
    Rls: RlsImpedanceEstimator,
    Ekf: EkfImpedanceEstimator,
    HuntCrossley: HuntCrossleyEstimator,
    Naive: NaiveImpedanceEstimator,
}

# The variants whose system is compiled (systems.compiled), when the loop
# runs the compiled systems (diagrams.implementations).
COMPILED_SYSTEMS = {
    BfgsCumulative: lambda **kw: compiled.BfgsImpedanceEstimator(mode="cumulative", **kw),
}


# What results call each variant's estimator and its mode (None for a peer).
NAMES = {BfgsWindowed: ("bfgs", "windowed"), BfgsCumulative: ("bfgs", "cumulative"),
         BfgsPaperLiteral: ("bfgs", "paper_literal"), BfgsPlane: ("bfgs", "plane"),
         Rls: ("rls", None), Ekf: ("ekf", None), HuntCrossley: ("hunt_crossley", None),
         Naive: ("naive", None)}


# The variants whose system filters its own regressors (lowpass_cutoff_hz is
# one of its keyword arguments); the others' go through a RegressorLowpass.
FILTERS_ITSELF = (BfgsWindowed, BfgsCumulative, BfgsPaperLiteral)


def scale_aware(config, threshold):
    """The variant with its unset scale-aware fields filled for the sensor
    threshold beta = threshold (N) and its own k0 (the variant itself when
    it has none)."""
    return config.scale_aware(threshold) if hasattr(config, "scale_aware") else config


def scale_aware_scenario(scenario):
    """The scenario with its estimator's scale-aware defaults filled from
    its k0 and sensor.threshold (a copy; the scenario itself when there is
    nothing to fill)."""
    estimator = scale_aware(scenario.estimator, scenario.sensor.threshold)
    if estimator is scenario.estimator:
        return scenario
    filled = copy.copy(scenario)
    filled.estimator = estimator
    return filled


def make_estimator(config, offset=0.0, use_compiled=False, threshold=None):
    """The estimator system a per-axis `estimator:` variant describes,
    sampling at `offset` past multiples of its period; with use_compiled the
    compiled one where there is one (COMPILED_SYSTEMS). A peer's
    lowpass_cutoff_hz > 0 puts a RegressorLowpass in front of it
    (RegressorLowpassEstimator: the same filter as the paper's estimator's
    own, on the same samples). Unset scale-aware fields are filled for the
    sensor threshold `threshold` (N; `scale_aware`); with none given they
    must be set (ValueError naming the field)."""
    if threshold is not None:
        config = scale_aware(config, threshold)
    kwargs = {f.name: getattr(config, f.name) for f in dc.fields(config)}
    unset = [name for name, value in kwargs.items() if value is None]
    if unset:
        raise ValueError(f"estimator.{unset[0]}: unset (its default is scale-aware): "
                         "give it, or the sensor threshold (make_estimator's threshold, "
                         "scale_aware_scenario)")
    systems = {**SYSTEMS, **COMPILED_SYSTEMS} if use_compiled else SYSTEMS
    if type(config) in FILTERS_ITSELF:
        return systems[type(config)](offset=offset, **kwargs)
    cutoff_hz = kwargs.pop("lowpass_cutoff_hz")
    estimator = systems[type(config)](offset=offset, **kwargs)
    if cutoff_hz > 0:
        return RegressorLowpassEstimator(estimator, cutoff_hz, offset)
    return estimator


def add_estimate_fields(builder, estimator, name="estimate_fields"):
    """The estimator's per-quantity outputs (ESTIMATE_PORTS: stiffness,
    damping, ..., 3 each) as the outputs of a Demultiplexer on its `estimate`
    state port, {port name: output port}: the same values as the estimator's
    own ports, computed in C++ (the estimator's own are Python calls, one per
    port each time its state changes)."""
    split = builder.AddNamedSystem(name, Demultiplexer([3] * len(ESTIMATE_PORTS)))
    builder.Connect(estimator.GetOutputPort("estimate"), split.get_input_port())
    return {port: split.get_output_port(i) for i, port in enumerate(ESTIMATE_PORTS)}
