"""The estimators a scenario can name, each made from an EstimatorConfig.

Every estimator is an ImpedanceEstimatorBase: the same ports, so any of them
drops in where the paper's estimator stands. `bfgs` takes the config's named
fields; the peers take `period`, `z0` and the config's `parameters` mapping
as keyword arguments (their constructors document them)."""

from pydrake.systems.primitives import Demultiplexer

from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator
from systems.ekf_impedance_estimator import EkfImpedanceEstimator
from systems.hunt_crossley_estimator import HuntCrossleyEstimator
from systems.impedance_estimator_base import ESTIMATE_PORTS
from systems.naive_impedance_estimator import NaiveImpedanceEstimator
from systems.rls_impedance_estimator import RlsImpedanceEstimator


def _bfgs(config, offset):
    return BfgsImpedanceEstimator(
        period=config.period, z0=config.z0, delta1=config.delta1,
        delta2=config.delta2, epsilon=config.epsilon, mode=config.mode,
        window=config.window, max_iterations=config.max_iterations,
        min_position_excitation=config.min_position_excitation,
        min_velocity_excitation=config.min_velocity_excitation,
        min_decorrelation=config.min_decorrelation,
        force_noise_std=config.force_noise_std,
        max_stiffness_error=config.max_stiffness_error, offset=offset,
        outlier_threshold=config.outlier_threshold,
        max_consecutive_outliers=config.max_consecutive_outliers,
        anchor=config.anchor, reject_repeated_readings=config.reject_repeated_readings,
        lowpass_cutoff_hz=config.lowpass_cutoff_hz, change_samples=config.change_samples,
        change_false_alarm=config.change_false_alarm)


def _peer(cls):
    def make(config, offset):
        return cls(period=config.period, z0=config.z0, offset=offset,
                   **dict(config.parameters))
    return make


ESTIMATORS = {
    "bfgs": _bfgs,
    "rls": _peer(RlsImpedanceEstimator),
    "ekf": _peer(EkfImpedanceEstimator),
    "hunt_crossley": _peer(HuntCrossleyEstimator),
    "naive": _peer(NaiveImpedanceEstimator),
}


def make_estimator(config, offset=0.0):
    """The estimator system a scenario's `estimator:` section describes,
    sampling at `offset` past multiples of its period."""
    return ESTIMATORS[config.type](config, offset)


def add_estimate_fields(builder, estimator, name="estimate_fields"):
    """The estimator's per-quantity outputs (ESTIMATE_PORTS: stiffness,
    damping, ..., 3 each) as the outputs of a Demultiplexer on its `estimate`
    state port, {port name: output port}: the same values as the estimator's
    own ports, computed in C++ (the estimator's own are Python calls, one per
    port each time its state changes)."""
    split = builder.AddNamedSystem(name, Demultiplexer([3] * len(ESTIMATE_PORTS)))
    builder.Connect(estimator.GetOutputPort("estimate"), split.get_input_port())
    return {port: split.get_output_port(i) for i, port in enumerate(ESTIMATE_PORTS)}
