"""A force sensor that reads zero below a threshold beta (Section 2 of the
paper), with the imperfections of a real one (REFERENCE.md section 5)."""

import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


def thresholded_reading(force, threshold):
    """The paper's criterion: all axes read zero while ||F|| <= beta.

    Returns (reading, in_contact). A reading exactly at beta is not above it
    and so reads zero."""
    norm = (force[0] * force[0] + force[1] * force[1] + force[2] * force[2]) ** 0.5
    if norm > threshold:
        return force, True
    return [0.0, 0.0, 0.0], False


def lowpass_coefficient(cutoff_hz, period):
    """alpha of the first-order filter y[n] = alpha y[n-1] + (1 - alpha) u[n]
    with the given -3 dB cutoff (exact discretisation); 0 = no filter."""
    return math.exp(-2.0 * math.pi * cutoff_hz * period) if cutoff_hz > 0 else 0.0


def unit_gaussians(seed, index):
    """Six unit Gaussians for sample `index` of a sensor seeded with `seed`:
    a pure function of both (counter-based), so the noise is reproducible and
    its whole state is the sample index in the Context."""
    return np.random.default_rng((int(seed), int(index))).standard_normal(6).tolist()


class ThresholdedForceSensor(LeafSystem):
    """The measured force, as a real sensor reports it, every `period`:

      y[n] = threshold_beta(saturate(quantise(lowpass(u[n] + sigma w[n]) + bias[n])))

    white noise sigma w, a first-order low-pass filter, a bias (constant
    plus a random walk, bias[n+1] = bias[n] + sigma_b sqrt(period) w_b[n]),
    quantisation to `quantum`, saturation at +-`range`, then the threshold:
    every axis reads zero while the norm is not above beta. Each stage is off
    at its default (0). w and w_b are seeded unit Gaussians drawn per sample
    (`unit_gaussians`). (Drake's RandomSource is not used: it updates before
    discrete updates at the same instant, so a logger and an estimator
    sampling at t_n would see different noise.)

    The output at t_n is a function of the input at t_n and of the state, so
    a consumer sampling it at t_n reads the sample taken at t_n with no
    latency; consumers must sample it at its period. With every stateful
    stage off (noise, filter, bias walk) the sensor has no state and
    declares no event (in the point-mass simulations the plant, which
    samples it every step, sets the rate).

    Input ports:
      force (3): the true force.
    Output ports:
      measured_force (3), contact (1): 1.0 while the norm is above beta.
    Parameters (one vector): threshold beta (1), noise_std sigma (3),
      bias (3), bias_walk_std sigma_b (3, N/sqrt(s)), quantum (1), range (1),
      seed (1).
    Discrete state (only with a stateful stage on): [filter output y[n-1]
      (3), walking bias (3), sample index n (1), w[n] (3), w_b[n] (3)].
    """

    def __init__(self, threshold, noise_std=(0.0, 0.0, 0.0), period=1e-3,
                 lowpass_cutoff_hz=0.0, bias=(0.0, 0.0, 0.0),
                 bias_walk_std=(0.0, 0.0, 0.0), quantum=0.0, range=0.0, seed=0,
                 offset=0.0):
        super().__init__()
        if not threshold >= 0:
            raise ValueError("threshold must be >= 0")
        if not period > 0:
            raise ValueError("period must be > 0")
        if not (lowpass_cutoff_hz >= 0 and quantum >= 0 and range >= 0):
            raise ValueError("lowpass_cutoff_hz, quantum and range must be >= 0")
        self.period = float(period)
        self._alpha = lowpass_coefficient(lowpass_cutoff_hz, period)
        self.DeclareNumericParameter(BasicVector(np.concatenate(
            [[threshold], noise_std, bias, bias_walk_std, [quantum, range, seed]]
        ).astype(float)))
        self._force = self.DeclareVectorInputPort("force", 3)
        self._stateful = (self._alpha > 0 or any(s > 0 for s in noise_std)
                          or any(s > 0 for s in bias_walk_std))
        if self._stateful:
            self.DeclareDiscreteState(np.zeros(13))
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._sample)
            self.DeclareInitializationDiscreteUpdateEvent(self._start)
        deps = {self.all_input_ports_ticket(), self.all_parameters_ticket(),
                self.xd_ticket()}
        self.DeclareVectorOutputPort("measured_force", 3, self._calc_force,
                                     prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort("contact", 1, self._calc_contact,
                                     prerequisites_of_calc=deps)

    def _filtered(self, context, prm):
        """(lowpass(u + sigma w), bias) at the current sample."""
        f = self._force.Eval(context).tolist()
        bias = prm[4:7]
        if self._stateful:
            x = context.get_discrete_state(0).value().tolist()
            a = self._alpha
            f = [a * x[i] + (1.0 - a) * (f[i] + prm[1 + i] * x[7 + i]) for i in range(3)]
            bias = [bias[i] + x[3 + i] for i in range(3)]
        return f, bias

    def _read(self, context):
        prm = context.get_numeric_parameter(0).value().tolist()
        f, bias = self._filtered(context, prm)
        quantum, limit = prm[10], prm[11]
        if bias[0] or bias[1] or bias[2]:
            f = [f[i] + bias[i] for i in range(3)]
        if quantum > 0:
            f = [quantum * round(fi / quantum) for fi in f]
        if limit > 0:
            f = [min(max(fi, -limit), limit) for fi in f]
        return thresholded_reading(f, prm[0])

    def _start(self, context, discrete_state):
        # Sample 0's noise; the filter starts settled on the first reading.
        prm = context.get_numeric_parameter(0).value().tolist()
        w = unit_gaussians(prm[12], 0)
        f = self._force.Eval(context).tolist()
        discrete_state.set_value(0, np.array(
            [f[i] + prm[1 + i] * w[i] for i in range(3)] + [0.0] * 3 + [0.0] + w))

    def _sample(self, context, discrete_state):
        prm = context.get_numeric_parameter(0).value().tolist()
        f, _ = self._filtered(context, prm)
        x = discrete_state.value(0).tolist()
        root = math.sqrt(self.period)
        walk = [x[3 + i] + prm[7 + i] * root * x[10 + i] for i in range(3)]
        index = x[6] + 1.0
        discrete_state.set_value(0, np.array(
            f + walk + [index] + unit_gaussians(prm[12], index)))

    def _calc_force(self, context, output):
        output.set_value(self._read(context)[0])

    def _calc_contact(self, context, output):
        output.SetAtIndex(0, 1.0 if self._read(context)[1] else 0.0)
