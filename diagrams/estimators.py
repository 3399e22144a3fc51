"""The estimators a scenario can name, each made from an EstimatorConfig.

Every estimator is an ImpedanceEstimatorBase: the same ports, so any of them
drops in where the paper's estimator stands."""

from systems.bfgs_impedance_estimator import BfgsImpedanceEstimator


def _bfgs(config, offset=0.0):
    return BfgsImpedanceEstimator(offset=offset,
        
        period=config.period, z0=config.z0, delta1=config.delta1,
        delta2=config.delta2, epsilon=config.epsilon, mode=config.mode,
        window=config.window, max_iterations=config.max_iterations,
        min_position_excitation=config.min_position_excitation,
        min_velocity_excitation=config.min_velocity_excitation,
        min_decorrelation=config.min_decorrelation,
        force_noise_std=config.force_noise_std,
        max_stiffness_error=config.max_stiffness_error)


ESTIMATORS = {"bfgs": _bfgs}


def make_estimator(config, offset=0.0):
    """The estimator system a scenario's `estimator:` section describes,
    sampling at `offset` past multiples of its period."""
    return ESTIMATORS[config.type](config, offset)
