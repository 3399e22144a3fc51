"""The estimators a scenario can name, each made from an EstimatorConfig.

Every estimator is an ImpedanceEstimatorBase: the same ports, so any of them
drops in where the paper's estimator stands. `bfgs` takes the config's named
fields; the peers take `period`, `z0` and the config's `parameters` mapping
as keyword arguments (their constructors document them)."""

from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator
from systems.ekf_impedance_estimator import EkfImpedanceEstimator
from systems.hunt_crossley_estimator import HuntCrossleyEstimator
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
