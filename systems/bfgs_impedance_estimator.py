"""The paper's estimator (Section 3, Algorithm 1): BFGS with a Wolfe line
search on z = [k, b] per axis, and the surface position from eq. (9), in
one of three modes (MODES), each its own system; BfgsImpedanceEstimator
makes the one a mode names."""

from systems.bfgs_estimator_base import ANCHORS  # noqa: F401 (public here)
from systems.cumulative_impedance_estimator import CumulativeImpedanceEstimator
from systems.paper_literal_impedance_estimator import PaperLiteralImpedanceEstimator
from systems.windowed_impedance_estimator import WindowedImpedanceEstimator

# The modes: the last `window` contact samples (systems/windowed_impedance_estimator.py),
# Algorithm 1 as printed (systems/paper_literal_impedance_estimator.py), the
# whole contact (systems/cumulative_impedance_estimator.py).
MODES = ("windowed", "paper_literal", "cumulative")


def BfgsImpedanceEstimator(period, z0, mode="windowed", window=20, **settings):  # noqa: N802
    """The paper's estimator in `mode` (one of MODES): a
    WindowedImpedanceEstimator of `window` samples, a
    PaperLiteralImpedanceEstimator or a CumulativeImpedanceEstimator (`window`
    is the windowed mode's only), sampling every `period` from the prior
    z0 = [k0, b0]; `settings` are BfgsEstimatorBase's keyword arguments."""
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}")
    if mode == "windowed":
        return WindowedImpedanceEstimator(period, z0, window=window, **settings)
    if mode == "paper_literal":
        return PaperLiteralImpedanceEstimator(period, z0, **settings)
    return CumulativeImpedanceEstimator(period, z0, **settings)
