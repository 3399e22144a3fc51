"""An estimator alone, its input ports fixed sample by sample (shared by the
estimator tests)."""

import numpy as np

from systems.impedance_estimator_base import ImpedanceEstimatorBase

FD = np.array([10.0, 20.0, 50.0])


class EstimatorHarness:
    def __init__(self, cls, **kwargs):
        kwargs.setdefault("z0", [1000.0, 0.0])
        self.est = cls(period=1e-3, **kwargs)
        self.context = self.est.CreateDefaultContext()
        self.est.GetInputPort("desired_force").FixValue(self.context, FD)

    def step(self, f, p, v, contact=1.0):
        c = self.context
        self.est.GetInputPort("measured_force").FixValue(c, np.asarray(f, float))
        self.est.GetInputPort("contact").FixValue(c, [contact])
        self.est.GetInputPort("measured_state").FixValue(c, np.concatenate([p, v]))
        c.SetDiscreteState(self.est.EvalUniquePeriodicDiscreteUpdate(c))

    def run(self, f, p, v):
        for n in range(len(f)):
            self.step(f[n], p[n], v[n])

    def out(self, name):
        return self.est.GetOutputPort(name).Eval(self.context).copy()


def state_is_healthy(states):
    """Every discrete state group finite (`states` in group order), but the
    estimate's standard errors, which are NaN where there are none (and
    otherwise finite and >= 0)."""
    std = states[0][ImpedanceEstimatorBase.K_STD.start:]
    return (all(np.all(np.isfinite(s)) for s in states[1:])
            and np.all(np.isfinite(states[0][:ImpedanceEstimatorBase.K_STD.start]))
            and np.all(np.isnan(std) | (std >= 0.0)))
